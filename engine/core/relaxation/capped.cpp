// The default quasi-static relaxation (`integrator.relaxation: capped`; docs/engine.md,
// "Integrators", and the comparison under "Relaxation"). PFC's local damping with inertia scaling
// per axis, m_a = max(m, s (k + w_a) dt^2), and a scalar rotational inertia
// max(I_max, s (k + sum_a w_a) R_b^2 dt^2), where k sums the body's pair stiffnesses and w_a
// its walls normal to axis a, both counting contacts about to form; momentum carried across
// a growing mass; a displacement cap from the clearance; and the approach-only cap towards
// walls it does not touch.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/relaxation/motion_common.hpp"
#include "engine/core/relaxation/relaxation.hpp"

namespace claydem::engine {

void relaxCapped(const StepView& view, Configuration& config, BodyMotion& motion,
                 BodyStepReport& report) {
  const IntegratorConfig& ic = view.params.integrator;
  const double dt = view.dt;
  const double dm = view.params.interaction.mechanicalGap;
  const long long n = static_cast<long long>(config.size());
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const PlateletTemplate& tmpl = view.library[config.templateIds[i]];
    const Vec3 c = config.positions[i];
    const Vec3& force = view.loads.force[i];
    const Vec3& torque = view.loads.torque[i];
    const double stiffness = view.loads.pairStiffness[i];
    const Vec3& wallStiffness = view.loads.wallStiffness[i];
    Vec3& v = motion.velocity[i];
    Vec3& omega = motion.angularVelocity[i];

    const double s = ic.stiffnessSafety;
    Vec3 mass;
    for (int a = 0; a < 3; ++a)
      mass[a] = std::max(tmpl.mass, s * (stiffness + wallStiffness[a]) * dt * dt);
    // A wall contact also resists turning, whatever its normal.
    const double turning = stiffness + wallStiffness.sum();
    const double inertia = std::max(
        tmpl.maxInertia, s * turning * tmpl.boundingRadius * tmpl.boundingRadius * dt * dt);
    report.massRatio[i] = mass.sum() / (3.0 * tmpl.mass);
    // When the scaled inertia grows, carry momentum rather than velocity across the change;
    // when it shrinks keep the velocity. Kinetic energy never grows.
    for (int a = 0; a < 3; ++a) v[a] *= std::min(1.0, motion.scaledMass[i][a] / mass[a]);
    omega *= std::min(1.0, motion.scaledInertia[i] / inertia);
    motion.scaledMass[i] = mass;
    motion.scaledInertia[i] = inertia;
    Vec3 fd, md;
    for (int a = 0; a < 3; ++a) {
      fd[a] = force[a] - ic.localDamping * std::abs(force[a]) * motion::sign(v[a]);
      md[a] = torque[a] - ic.localDamping * std::abs(torque[a]) * motion::sign(omega[a]);
    }
    v += fd.cwiseQuotient(mass) * dt;
    omega += md / inertia * dt;
    // No point of the body moves more than `cap`.
    motion::capStep(
        motion::clearanceCap(view.loads.clearance[i], dm, ic.nearStepFraction * dm, ic.freeStep),
        dt, tmpl.boundingRadius, v, omega);
    // Approach to a wall the body does not touch yet: the largest approach of any vertex is
    // at most half the remaining gap to d_m plus the spring compression that balances the
    // load pushing the body, max(|F|, |M|/R_b) / K_n. First the translation towards the
    // wall is slowed, then, if turning alone still brings a vertex too close, the rotation.
    if (view.params.walls) {
      thread_local std::vector<Vec3> world;
      const Mat3 rot = config.orientations[i].toRotationMatrix();
      const std::vector<Vec3>& body = tmpl.prism->vertices();
      world.resize(body.size());
      for (std::size_t k = 0; k < body.size(); ++k) world[k] = c + rot * body[k];
      const double load = std::max(force.norm(), torque.norm() / tmpl.boundingRadius);
      const double landing =
          load / view.wallContact[static_cast<std::size_t>(config.templateIds[i])].normalStiffness;
      for (const Wall w : kWalls) {
        if (view.wallOut.contact(i, w)) continue;
        const double gap = view.wallOut.gap(i, w);
        if (gap > dm + ic.freeStep + 2.0 * tmpl.boundingRadius) continue;  // far away
        const double allowed = 0.5 * std::max(gap - dm, 0.0) + landing;
        const Vec3 inward = wallPlane(view.box, w).normal;
        const double translation = -inward.dot(v) * dt;
        double rotation = -std::numeric_limits<double>::infinity();
        for (const Vec3& x : world)
          rotation = std::max(rotation, -inward.dot(omega.cross(x - c)) * dt);
        if (translation + rotation <= allowed) continue;
        if (rotation <= allowed) {
          v += inward * ((translation - (allowed - rotation)) / dt);
        } else {
          if (translation > 0) v += inward * (translation / dt);
          omega *= (allowed - std::min(translation, 0.0)) / rotation;
        }
      }
    }
    report.kinetic[i] =
        motion::trueKineticEnergy(tmpl.mass, tmpl.inertia, config.orientations[i], v, omega);
    motion::advance(i, v * dt, omega * dt, tmpl.boundingRadius, config.positions[i],
                    config.orientations[i], motion, report);
  }
}

}  // namespace claydem::engine
