// PFC-style density scaling (`integrator.relaxation: density_scaling`), for the comparison
// of docs/engine.md ("Relaxation"): one global step, a scalar mass per body from its summed
// stiffness, m = max(m_true, s k dt^2) and I = max(I_max, s k R_b^2 dt^2) with k the sum of its
// pair stiffnesses and wall K_n in contact (PFC: Itasca, "Density scaling"), PFC's local
// damping, momentum carried across a growing mass, and only the safety cap on the step
// (no point moves more than max(0.5 (clearance - d_m), near_step_fraction d_m), at most
// free_step): no contacts about to form, no per-axis masses, no approach limiter.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "engine/core/relaxation/motion_common.hpp"
#include "engine/core/relaxation/relaxation.hpp"

namespace claydem::engine {

void relaxDensityScaling(const StepView& view, Configuration& config, BodyMotion& motion,
                         BodyStepReport& report) {
  const IntegratorConfig& ic = view.params.integrator;
  const double dt = view.dt;
  const double dm = view.params.interaction.mechanicalGap;
  const long long n = static_cast<long long>(config.size());
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const PlateletTemplate& tmpl = view.library[config.templateIds[i]];
    double k = 0;
    for (int e = view.bodyPairStart[i]; e < view.bodyPairStart[i + 1]; ++e) {
      const PairResult& r = view.pairOut[static_cast<std::size_t>(view.bodyPairs[e] >> 1)];
      if (r.evaluated) k += r.stiffness;
    }
    const double wallK =
        view.wallContact[static_cast<std::size_t>(config.templateIds[i])].normalStiffness;
    for (const Wall w : kWalls) k += view.wallOut.contact(i, w) ? wallK : 0.0;
    const double s = ic.stiffnessSafety;
    const double mass = std::max(tmpl.mass, s * k * dt * dt);
    const double inertia =
        std::max(tmpl.maxInertia, s * k * tmpl.boundingRadius * tmpl.boundingRadius * dt * dt);
    report.massRatio[i] = mass / tmpl.mass;
    Vec3& v = motion.velocity[i];
    Vec3& omega = motion.angularVelocity[i];
    v *= std::min(1.0, motion.scaledMass[i].x() / mass);
    omega *= std::min(1.0, motion.scaledInertia[i] / inertia);
    motion.scaledMass[i] = Vec3::Constant(mass);
    motion.scaledInertia[i] = inertia;
    const Vec3& force = view.loads.force[i];
    const Vec3& torque = view.loads.torque[i];
    for (int a = 0; a < 3; ++a) {
      v[a] += (force[a] - ic.localDamping * std::abs(force[a]) * motion::sign(v[a])) / mass * dt;
      omega[a] += (torque[a] - ic.localDamping * std::abs(torque[a]) * motion::sign(omega[a])) /
                  inertia * dt;
    }
    motion::capStep(
        motion::clearanceCap(view.loads.clearance[i], dm, ic.nearStepFraction * dm, ic.freeStep),
        dt, tmpl.boundingRadius, v, omega);
    report.kinetic[i] =
        motion::trueKineticEnergy(tmpl.mass, tmpl.inertia, config.orientations[i], v, omega);
    motion::advance(i, v * dt, omega * dt, tmpl.boundingRadius, config.positions[i],
                    config.orientations[i], motion, report);
  }
}

}  // namespace claydem::engine
