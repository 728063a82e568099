// The dynamic integrator (validation, SPEC 10): true masses, full inertia tensor, no damping.
// Leapfrog on the centroid velocity and on the world angular momentum L; omega = R I^-1 R^T L
// at the half-step orientation, q <- exp(omega dt) q. Linear and angular momentum are then
// exact to round-off when forces balance pairwise along one line, and the energy of a
// tumbling body is conserved to second order (docs/engine.md).
#include <omp.h>

#include "engine/core/relaxation/motion_common.hpp"
#include "engine/core/relaxation/relaxation.hpp"

namespace claydem::engine {

void integrateDynamic(const StepView& view, Configuration& config, BodyMotion& motion,
                      BodyStepReport& report) {
  const double dt = view.dt;
  const long long n = static_cast<long long>(config.size());
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const PlateletTemplate& tmpl = view.library[config.templateIds[i]];
    const Vec3& force = view.loads.force[i];
    const Vec3& torque = view.loads.torque[i];
    Vec3& v = motion.velocity[i];
    Vec3& omega = motion.angularVelocity[i];
    Vec3& momentum = motion.angularMomentum[i];
    const Quat& q = config.orientations[i];
    const double before = tmpl.mass * v.squaredNorm() + omega.dot(momentum);
    v += force / tmpl.mass * dt;
    momentum += torque * dt;
    // omega from L at the half-step orientation: second-order accurate for a tumbling body
    // (the start-of-step orientation drifts the energy to first order).
    const Mat3 rot = q.toRotationMatrix();
    const Vec3 start = rot * tmpl.inverseInertia * rot.transpose() * momentum;
    const Mat3 half = motion::rotated(q, 0.5 * dt * start).toRotationMatrix();
    omega = half * tmpl.inverseInertia * half.transpose() * momentum;
    const double after = tmpl.mass * v.squaredNorm() + omega.dot(momentum);
    report.kinetic[i] = 0.25 * (before + after);
    report.massRatio[i] = 1.0;
    motion::advance(i, v * dt, omega * dt, tmpl.boundingRadius, config.positions[i],
                    config.orientations[i], motion, report);
  }
}

}  // namespace claydem::engine
