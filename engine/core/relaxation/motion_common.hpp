// Small pieces shared by the integrators.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/core/body_state.hpp"
#include "geometry/types.hpp"

namespace claydem::engine::motion {

inline double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// q <- exp(theta) q for a rotation vector theta [rad], renormalised.
inline Quat rotated(const Quat& q, const Vec3& theta) {
  const double angle = theta.norm();
  if (!(angle > 0)) return q;
  Quat out = Quat(Eigen::AngleAxisd(angle, theta / angle)) * q;
  out.normalize();
  return out;
}

// The displacement cap of a body whose nearest neighbour is at least `clearance` away (a
// certified bound): half the gap beyond d_m, at least `floor`, at most `freeStep` [nm].
inline double clearanceCap(double clearance, double gap, double floor, double freeStep) {
  return std::clamp(0.5 * (clearance - gap), floor, freeStep);
}

// Scales (v, omega) so that no point of a body of bounding radius R moves more than `cap`
// in a step dt: |v| dt + |omega| R dt <= cap.
inline void capStep(double cap, double dt, double radius, Vec3& v, Vec3& omega) {
  const double move = (v.norm() + omega.norm() * radius) * dt;
  if (move > cap) {
    v *= cap / move;
    omega *= cap / move;
  }
}

// The finite rigid motion of a twist (v dt, omega dt) as a screw (Chasles): a turn by
// |omega| dt about the axis through a = c + (omega x v) / |omega|^2 along omega, plus the
// translation along that axis. The first-order step c += v dt, q <- exp(omega dt) q moves
// every point off the instantaneous axis by O(|omega dt|^2 r): a platelet tipping about a
// contact corner at 2e-3 rad per step drove the corner 2e-3 nm into the face each step, a
// force of ~1e6 times its weight on a 600 N/m contact. The screw leaves the axis fixed, so
// the pivot of a mode that nothing resists does not move. Returns the centroid displacement.
inline Vec3 screwDisplacement(const Vec3& step, const Vec3& turn) {
  const double angle2 = turn.squaredNorm();
  if (!(angle2 > 1e-300)) return step;
  // The axis point relative to the centroid, and the translation along the axis.
  const Vec3 a = turn.cross(step) / angle2;
  const Vec3 along = turn * (turn.dot(step) / angle2);
  const Eigen::AngleAxisd r(std::sqrt(angle2), turn / std::sqrt(angle2));
  return a + r * (-a) + along;
}

// Moves body i by `step` [nm] and turns it by `turn` [rad], and records the step: the last
// displacement and rotation (the contact springs' increments next step), the travel
// counter (the broad phase's and the narrow phase's bounds) and the largest point
// displacement |step| + |turn| R_b.
inline void advance(std::size_t i, const Vec3& step, const Vec3& turn, double boundingRadius,
                    Vec3& position, Quat& orientation, BodyMotion& motion, BodyStepReport& report) {
  position += step;
  orientation = rotated(orientation, turn);
  motion.lastDisplacement[i] = step;
  motion.lastRotation[i] = turn;
  report.displacement[i] = step.norm() + turn.norm() * boundingRadius;
  motion.travel[i] += report.displacement[i];
}

// The same with the step taken as a screw motion (screwDisplacement): the relaxations.
inline void advanceScrew(std::size_t i, const Vec3& step, const Vec3& turn, double boundingRadius,
                         Vec3& position, Quat& orientation, BodyMotion& motion,
                         BodyStepReport& report) {
  advance(i, screwDisplacement(step, turn), turn, boundingRadius, position, orientation, motion,
          report);
}

// Kinetic energy with the true mass and the world inertia tensor [zJ].
inline double trueKineticEnergy(double mass, const Mat3& bodyInertia, const Quat& q, const Vec3& v,
                                const Vec3& omega) {
  const Mat3 r = q.toRotationMatrix();
  return 0.5 * (mass * v.squaredNorm() + omega.dot(r * bodyInertia * r.transpose() * omega));
}

}  // namespace claydem::engine::motion
