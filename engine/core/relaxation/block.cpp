// The block relaxations (`integrator.relaxation: block`, the default, and `fire`;
// docs/engine.md, "Relaxation").
//
// Each body's mass is the 6x6 matrix M = M_true + s dt^2 K, K the stiffness of what acts on
// it (block_mass.hpp), so every mode is as heavy as its stiffness needs for a stable step
// and no heavier: a mode that nothing resists (tipping about a corner, sliding once friction
// slips) keeps the true inertia and moves at the rate its load gives. With the Cholesky
// factor M = L L^T the motion is written in mass-normalised coordinates u = L^T w
// (w = (v, omega)), where the kinetic energy is |u|^2 / 2 and du/dt = g = L^-1 f:
//  - block: QuickMin per body (Jonsson, Mills, Jacobsen 1998, in "Classical and Quantum
//    Dynamics in Condensed Phase Simulations"; LAMMPS min_style quickmin): u <- (u . g^) g^
//    if u . g > 0, else 0, then u += dt g. Momentum along the load is kept (free fall and
//    tipping accelerate), everything else is quenched;
//  - fire: FIRE 2.0 (Guenole et al. 2020, Comput. Mater. Sci. 175, 109584, Algorithm 2 with
//    semi-implicit Euler; Bitzek et al. 2006, PRL 97, 170201) on all bodies at once, with
//    P = sum g . u, the velocity mixing u <- (1 - a) u + a |u| g / |g| over the whole
//    assembly, and a restart (u = 0, half a step back) when P <= 0. Velocity restarts do not
//    touch the contact histories: the springs load from the displacement actually made.
// Across a change of mass the body keeps its momentum M_old w or its velocity w, whichever
// has the lower kinetic energy under the new mass, and never more kinetic energy than before
// (a body entering a stiffer region slows down, one leaving it does not speed up). Then the
// step is capped (no point moves more than near_step_fraction d_m per step while the body
// touches anything, free_step otherwise) and each approach towards what it does not touch
// yet is limited (approach_limiter.hpp).
#include <omp.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/relaxation/block_mass.hpp"
#include "engine/core/relaxation/body_approach.hpp"
#include "engine/core/relaxation/motion_common.hpp"
#include "engine/core/relaxation/relaxation.hpp"

namespace claydem::engine {
namespace {

// FIRE 2.0's parameters (Guenole et al. 2020, Table 1), with the time step bounds relative
// to the simulation's step: the block masses make dt itself the stable step of the stiffest
// mode to within omega dt <= sqrt(2 / s), so FIRE may grow it only a little.
constexpr int kFireDelay = 20;          // N_delay
constexpr double kFireIncrease = 1.1;   // f_inc
constexpr double kFireDecrease = 0.5;   // f_dec
constexpr double kFireMixing = 0.25;    // alpha_start
constexpr double kFireMixDecay = 0.99;  // f_alpha
constexpr double kFireMaxScale = 1.5;   // dt_max / dt
constexpr double kFireMinScale = 0.02;  // dt_min / dt

// The body's stiffness from its pairs, in increasing pair index.
Mat6 bodyStiffness(const StepView& view, std::size_t i, const Vec3& centroid) {
  Mat6 k = Mat6::Zero();
  const Vec3& load = view.loads.force[i];
  for (int e = view.bodyPairStart[i]; e < view.bodyPairStart[i + 1]; ++e) {
    const int entry = view.bodyPairs[static_cast<std::size_t>(e)];
    const PairResult& r = view.pairOut[static_cast<std::size_t>(entry >> 1)];
    if (!r.evaluated) continue;
    // The patch lies beside body 1; body 2 is seen at its image there (periodic).
    const PairBlockInput& block = view.pairBlock[static_cast<std::size_t>(entry >> 1)];
    const bool second = (entry & 1) != 0;
    addStiffnessPatch(k, block.patch, second ? Vec3(centroid + block.image2) : centroid, load,
                      second ? -1.0 : 1.0);
  }
  return k;
}

}  // namespace

void relaxBlock(const StepView& view, Configuration& config, BodyMotion& motion,
                BodyStepReport& report, FireState* fire) {
  const IntegratorConfig& ic = view.params.integrator;
  const double dt = view.dt;
  const double dm = view.params.interaction.mechanicalGap;
  const std::size_t n = config.size();
  const long long count = static_cast<long long>(n);
  std::vector<Vec6> g(n), u(n);
  std::vector<double> power(n, 0.0), uu(n, 0.0), ug(n, 0.0), gg(n, 0.0);

  // Pass 1: masses, the velocity carried across their change, mass-normalised coordinates.
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const int templateId = config.templateIds[i];
    const PlateletTemplate& tmpl = view.library[templateId];
    const Vec3& c = config.positions[i];
    Mat6 k = bodyStiffness(view, i, c);
    if (view.params.walls) {
      const physics::WallContactParams& wp = view.wallContact[static_cast<std::size_t>(templateId)];
      view.wallOut.forEachNear(i, [&](Wall w, const physics::WallContactForce& f) {
        if (f.contact)
          addStiffnessPatch(k, wallPatch(f, wallPlane(view.box, w).normal, wp), c,
                            view.loads.force[i]);
      });
    }
    // The floor: no mode lighter than soft_mode_floor times the mean stiffness.
    const double floor = ic.softModeFloor;
    k.topLeftCorner<3, 3>().diagonal().array() += floor * k.topLeftCorner<3, 3>().trace() / 3.0;
    k.bottomRightCorner<3, 3>().diagonal().array() +=
        floor * k.bottomRightCorner<3, 3>().trace() / 3.0;
    const Mat6 mass = trueInertia(tmpl.mass, tmpl.inertia, config.orientations[i]) +
                      (ic.stiffnessSafety * dt * dt) * k;
    Vec6 w;
    w.head<3>() = motion.velocity[i];
    w.tail<3>() = motion.angularVelocity[i];
    const Mat6& old = motion.blockMass[i];
    if (old(0, 0) > 0 && !w.isZero()) {
      const Eigen::LDLT<Mat6> solver(mass);
      const Vec6 carried = solver.solve(old * w);  // momentum kept
      const double before = w.dot(old * w);
      const double keptVelocity = w.dot(mass * w);
      const double keptMomentum = carried.dot(mass * carried);
      if (keptVelocity < 0.5 * before) {
        // The body has lost stiffness (a contact opened): it does not carry the stiff mode's
        // velocity into the light one, or it would bounce off what it just left.
        w.setZero();
      } else {
        double energy = keptVelocity;
        if (keptMomentum < keptVelocity && std::isfinite(keptMomentum)) {
          w = carried;
          energy = keptMomentum;
        }
        if (energy > before && energy > 0) w *= std::sqrt(before / energy);
      }
    }
    motion.blockMass[i] = mass;
    report.massRatio[i] = mass.topLeftCorner<3, 3>().trace() / (3.0 * tmpl.mass);
    const Eigen::LLT<Mat6> llt(mass);
    Vec6 f;
    f.head<3>() = view.loads.force[i];
    f.tail<3>() = view.loads.torque[i];
    g[i] = llt.matrixL().solve(f);
    u[i] = llt.matrixU() * w;
    power[i] = g[i].dot(u[i]);
    uu[i] = u[i].squaredNorm();
    ug[i] = u[i].dot(g[i]);
    gg[i] = g[i].squaredNorm();
  }

  // FIRE's global decisions, from sums in body order.
  double stepScale = 1.0, mixing = 0.0, mixFactor = 0.0;
  bool restart = false;
  if (fire) {
    double p = 0, sumUU = 0, sumUG = 0, sumGG = 0;
    for (std::size_t i = 0; i < n; ++i) {
      p += power[i];
      sumUU += uu[i];
      sumUG += ug[i];
      sumGG += gg[i];
    }
    if (p > 0) {
      ++fire->positive;
      fire->negative = 0;
      if (fire->positive > kFireDelay) {
        fire->timeScale = std::min(fire->timeScale * kFireIncrease, kFireMaxScale);
        fire->mixing *= kFireMixDecay;
      }
    } else {
      fire->positive = 0;
      ++fire->negative;
      if (fire->steps >= kFireDelay) {
        if (fire->timeScale * kFireDecrease >= kFireMinScale) fire->timeScale *= kFireDecrease;
        fire->mixing = kFireMixing;
      }
      restart = true;
    }
    ++fire->steps;
    stepScale = fire->timeScale;
    mixing = fire->mixing;
    const double h = stepScale * dt;
    // |u'| with u' = (restart ? 0 : u) + h g, over the whole assembly.
    const double norm2 = restart ? h * h * sumGG : sumUU + 2.0 * h * sumUG + h * h * sumGG;
    mixFactor = sumGG > 0 ? mixing * std::sqrt(std::max(norm2, 0.0) / sumGG) : 0.0;
  }
  const double h = stepScale * dt;

  // Pass 2: the velocity update, the caps and the approach limiter, the step.
#pragma omp parallel for schedule(static)
  for (long long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const int templateId = config.templateIds[i];
    const PlateletTemplate& tmpl = view.library[templateId];
    const Eigen::LLT<Mat6> llt(motion.blockMass[i]);
    Vec6 ui = u[i];
    Vec6 back = Vec6::Zero();
    if (fire) {
      if (restart) {
        back = -0.5 * h * llt.matrixU().solve(ui);  // x <- x - h v / 2
        ui.setZero();
      }
      ui += h * g[i];
      ui = (1.0 - mixing) * ui + mixFactor * g[i];
    } else {
      // QuickMin (Jonsson, Mills and Jacobsen 1998) per body in the normalised coordinates:
      // keep only the velocity along the load, and none if it opposes the load, then
      // accelerate. A mode the load keeps pushing (a fall, a tip, a slide) gathers speed; a
      // stiff mode stops where its force turns, instead of coasting through the zero of its
      // force (local damping acts only while there is a force) and off a contact it holds.
      const double along = ui.dot(g[i]);
      const double g2 = g[i].squaredNorm();
      ui = along > 0 && g2 > 0 ? Vec6((along / g2) * g[i]) : Vec6::Zero();
      ui += dt * g[i];
    }
    const Vec6 w = llt.matrixU().solve(ui);
    Vec3 v = w.head<3>();
    Vec3 omega = w.tail<3>();

    // Safety cap on the step.
    const double cap = view.loads.inContact[i]
                           ? ic.nearStepFraction * dm
                           : motion::clearanceCap(view.loads.farClearance[i], dm,
                                                  ic.nearStepFraction * dm, ic.freeStep);
    motion::capStep(cap, h, tmpl.boundingRadius, v, omega);

    // Approach limiter: walls within reach and the evaluated pairs.
    limitBodyApproach(view, config, i, h, v, omega);

    motion.velocity[i] = v;
    motion.angularVelocity[i] = omega;
    report.kinetic[i] =
        motion::trueKineticEnergy(tmpl.mass, tmpl.inertia, config.orientations[i], v, omega);
    motion::advanceScrew(i, v * h + back.head<3>(), omega * h + back.tail<3>(), tmpl.boundingRadius,
                         config.positions[i], config.orientations[i], motion, report);
  }
}

}  // namespace claydem::engine
