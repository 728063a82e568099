// Dynamic mode (issue 3): without walls, gravity or damping, a cloud of interacting platelets
// conserves linear and angular momentum to round-off, and energy to a stated tolerance that
// shrinks with the step.
//
// The cloud: a loose pile of 16 paper templates, each dropped from above onto the ones
// already placed until its smallest gap to them is a drawn 1-3 nm (inside the 10 nm cut-off,
// outside the mechanical gap d_m = 0.9 nm), tilted by 2-8 degrees about a random horizontal
// axis and spun about its normal. Neighbours in height order move towards and away from each
// other alternately, plus random velocities and spins, so pairs collide during the runs.
// Everything comes from a fixed-seed std::mt19937_64 (whose output the standard fixes),
// mapped to [0, 1) here rather than by a library distribution.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "engine/core/simulation.hpp"
#include "geometry/prism_distance.hpp"
#include "geometry/templates.hpp"

namespace claydem::engine {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;
constexpr int kPlatelets = 16;
constexpr std::uint64_t kSeed = 20240611;

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  Vec3 inCube() { return Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)); }

 private:
  std::mt19937_64 engine_;
};

// Exact net distance between two placed prisms; -1 if they touch or overlap.
double gap(const geometry::Prism& a, const Pose& pa, const geometry::Prism& b, const Pose& pb) {
  const geometry::PrismGjkResult r = geometry::prismGjk(a, pa, b, pb);
  return r.status == geometry::PrismGjkStatus::kSeparated ? r.points.distance : -1.0;
}

const geometry::Prism& prismOf(const std::vector<geometry::Prism>& prisms, const Configuration& c,
                               std::size_t i) {
  return prisms[static_cast<std::size_t>(c.templateIds[i])];
}

// Smallest gap between a trial pose of platelet k and platelets 0 .. k-1.
double gapToPile(const std::vector<geometry::Prism>& prisms, const Configuration& c, std::size_t k,
                 const Pose& pose) {
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < k; ++j) {
    smallest =
        std::min(smallest, gap(prismOf(prisms, c, k), pose, prismOf(prisms, c, j), c.pose(j)));
  }
  return smallest;
}

struct Cloud {
  Configuration config;
  std::vector<Vec3> velocity, angularVelocity;  // [nm/ns], [rad/ns]
};

Cloud makeCloud(const std::vector<geometry::Prism>& prisms, std::uint64_t seed) {
  Random rng(seed);
  Cloud cloud;
  Configuration& c = cloud.config;
  // Off the origin, so that the orbital part x x m v of the angular momentum matters.
  const Vec3 offset(300.0, -200.0, 100.0);
  for (std::size_t k = 0; k < kPlatelets; ++k) {
    c.templateIds.push_back(static_cast<int>(k % prisms.size()));
    const double spin = rng.uniform(0.0, 2.0 * kPi);
    const double azimuth = rng.uniform(0.0, 2.0 * kPi);
    const double tilt = rng.uniform(2.0, 8.0) * kDegree;
    const Vec3 axis(std::cos(azimuth), std::sin(azimuth), 0.0);
    c.orientations.push_back(
        (Quat(Eigen::AngleAxisd(tilt, axis)) * Quat(Eigen::AngleAxisd(spin, Vec3::UnitZ())))
            .normalized());
    // Lateral position uniform in a disc of radius 650 nm (the platelets are ~950 nm wide).
    const double r = 650.0 * std::sqrt(rng.uniform());
    const double phi = rng.uniform(0.0, 2.0 * kPi);
    const Vec3 x = offset + Vec3(r * std::cos(phi), r * std::sin(phi), 0.0);
    const double target = rng.uniform(1.0, 3.0);
    c.positions.push_back(x);
    if (k == 0) continue;
    // Drop from well above the pile in 4 nm steps (a tenth of the thickness, so no platelet
    // is jumped over) until the gap falls below the target, then bisect.
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < k; ++j) top = std::max(top, c.positions[j].z());
    auto gapAt = [&](double z) {
      return gapToPile(prisms, c, k, Pose{Vec3(x.x(), x.y(), z), c.orientations[k]});
    };
    double hi = top + 300.0;
    EXPECT_GT(gapAt(hi), target);
    double lo = hi;
    while (gapAt(lo) >= target) {
      hi = lo;
      lo -= 4.0;
    }
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (gapAt(mid) >= target ? hi : lo) = mid;
    }
    c.positions[k].z() = hi;
  }
  // Velocities: in height order, platelets 0 and 1 approach at 2 x 0.1 nm/ns, 1 and 2
  // separate, 2 and 3 approach, ...; plus random parts of up to 0.02 nm/ns per component and
  // random spins of up to 5e-5 rad/ns per component (edge speeds ~0.02 nm/ns).
  std::vector<std::size_t> order(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return c.positions[i].z() < c.positions[j].z(); });
  cloud.velocity.assign(c.size(), Vec3::Zero());
  cloud.angularVelocity.assign(c.size(), Vec3::Zero());
  for (std::size_t rank = 0; rank < c.size(); ++rank) {
    const std::size_t i = order[rank];
    cloud.velocity[i] = Vec3(0, 0, rank % 2 == 0 ? 0.1 : -0.1) + 0.02 * rng.inCube();
    cloud.angularVelocity[i] = 5e-5 * rng.inCube();
  }
  return cloud;
}

// The cloud's velocities (taken as the half step before the first step).
void setMotion(Simulation& sim, const Cloud& cloud) {
  for (std::size_t i = 0; i < cloud.config.size(); ++i) {
    sim.velocities()[i] = cloud.velocity[i];
    sim.setAngularVelocity(i, cloud.angularVelocity[i]);
  }
}

SimulationParams dynamicParams(double dt) {
  SimulationParams params;  // default medium (Table 1, 0.16 mol/L) and interaction
  params.walls = false;
  params.integrator.gravity = 0;
  params.integrator.mode = IntegratorMode::Dynamic;
  params.integrator.timeStep = dt;
  return params;
}

TEST(SimulationDynamic, CloudIsOverlapFreeAndClose) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  const Cloud cloud = makeCloud(prisms, kSeed);
  const Configuration& c = cloud.config;
  int nearPairs = 0;
  double smallest = std::numeric_limits<double>::infinity();
  double smallestTheta = kPi;
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (std::size_t j = i + 1; j < c.size(); ++j) {
      const geometry::Prism& a = prismOf(prisms, c, i);
      const geometry::Prism& b = prismOf(prisms, c, j);
      const geometry::PrismGjkResult r = geometry::prismGjk(a, c.pose(i), b, c.pose(j));
      ASSERT_EQ(r.status, geometry::PrismGjkStatus::kSeparated) << i << " " << j;
      const geometry::ClosestPoints p = geometry::prismClosestPoints(a, c.pose(i), b, c.pose(j));
      ASSERT_TRUE(p.valid);
      EXPECT_NEAR(p.distance, r.points.distance, 1e-6);
      smallest = std::min(smallest, p.distance);
      if (p.distance < 10.0) {
        ++nearPairs;
        const double cosTheta = std::min(1.0, std::abs(c.normal(i).dot(c.normal(j))));
        smallestTheta = std::min(smallestTheta, std::acos(cosTheta));
      }
    }
  }
  std::printf(
      "cloud: %zu platelets, %d pairs within the cut-off, smallest gap %.3g nm, smallest "
      "angle within the cut-off %.3g deg\n",
      c.size(), nearPairs, smallest, smallestTheta / kDegree);
  EXPECT_GT(smallest, 0.99);
  EXPECT_GE(nearPairs, kPlatelets - 1);  // every platelet landed within the cut-off
  // Well away from the near-parallel contact rule (below 0.5 deg the contact normal and point
  // come from the mid-plane, not from the distance gradient).
  EXPECT_GT(smallestTheta, 2.0 * physics::InteractionParams{}.parallelTolerance);
  // A platelet's mass is ~4.2e4 ag (0.64 um^2 x 40 nm x 1650 kg/m^3).
  const Simulation sim(prisms, c, dynamicParams(0.1));
  EXPECT_NEAR(sim.library()[0].mass, 0.64e6 * 40.0 * 1650e-6, 1e-3);
}

// The natural scales of the two momenta: sum |m v| and sum |x x m v| + |L_i| (true masses,
// L_i = R I R^T omega).
struct MomentumScales {
  double linear = 0, angular = 0;
};

MomentumScales scales(Simulation& sim) {
  MomentumScales s;
  const Configuration& c = sim.configuration();
  for (std::size_t i = 0; i < c.size(); ++i) {
    const PlateletTemplate& t = sim.library()[c.templateIds[i]];
    const Vec3 mv = t.mass * sim.velocities()[i];
    const Mat3 r = c.orientations[i].toRotationMatrix();
    const Vec3 spin = r * t.inertia * r.transpose() * sim.angularVelocities()[i];
    s.linear += mv.norm();
    s.angular += c.positions[i].cross(mv).norm() + spin.norm();
  }
  return s;
}

// Full physics (double layer, van der Waals, friction and rolling resistance): every pair
// force and couple balances, so P and L about the origin change only by round-off.
TEST(SimulationDynamic, ConservesLinearAndAngularMomentumToRoundOff) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  const Cloud cloud = makeCloud(prisms, kSeed);
  Simulation sim(prisms, cloud.config, dynamicParams(0.1));
  setMotion(sim, cloud);
  const Vec3 p0 = sim.linearMomentum();
  const Vec3 l0 = sim.angularMomentum();
  MomentumScales scale = scales(sim);
  double worstP = 0, worstL = 0;
  int maxInteracting = 0, maxContacts = 0, slidingSteps = 0;
  constexpr int kSteps = 600;  // 60 ns
  for (int s = 0; s < kSteps; ++s) {
    sim.step();
    maxInteracting = std::max(maxInteracting, sim.stats().interactingPairs);
    maxContacts = std::max(maxContacts, sim.stats().contactPairs);
    for (const PairRecord& r : sim.pairRecords()) {
      slidingSteps += r.history.shearForce.norm() > 0 ? 1 : 0;
    }
    const MomentumScales now = scales(sim);
    scale.linear = std::max(scale.linear, now.linear);
    scale.angular = std::max(scale.angular, now.angular);
    worstP = std::max(worstP, (sim.linearMomentum() - p0).norm());
    worstL = std::max(worstL, (sim.angularMomentum() - l0).norm());
  }
  // The forces did change the motion (not a vacuous pass): the largest change of a body's
  // momentum, relative to the mean |m v|.
  double largestChange = 0;
  for (std::size_t i = 0; i < cloud.config.size(); ++i) {
    const double m = sim.library()[cloud.config.templateIds[i]].mass;
    largestChange = std::max(largestChange, m * (sim.velocities()[i] - cloud.velocity[i]).norm());
  }
  largestChange /= scale.linear / kPlatelets;
  std::printf(
      "momentum: %d steps, up to %d interacting and %d contact pairs (%d pair-steps with "
      "a shear force); largest body momentum change %.3g x mean |m v|; |dP| / sum|m v| "
      "= %.3g, |dL| / (sum |x x m v| + |L_i|) = %.3g\n",
      kSteps, maxInteracting, maxContacts, slidingSteps, largestChange, worstP / scale.linear,
      worstL / scale.angular);
  EXPECT_GE(maxInteracting, kPlatelets - 1);
  EXPECT_GT(maxContacts, 0);
  EXPECT_GT(slidingSteps, 0);
  EXPECT_GT(largestChange, 0.5);
  EXPECT_LT(worstP, 1e-12 * scale.linear);
  EXPECT_LT(worstL, 1e-12 * scale.angular);
}

struct EnergyRun {
  double maxError = 0;  // max |E - E0| / E0
  double e0 = 0;        // [zJ]
  int maxContacts = 0;
  int collisions = 0;  // contact onsets
  double maxOverlap = 0, minTheta = kPi;
  double seconds = 0;
};

// Contact only: no double layer (psi0 = 0), no van der Waals (skipped at every angle), no
// friction or rolling resistance (no shear or rolling springs), so the only force is the
// conservative normal spring, energy K_n u^2 / 2, and E = K + U is conserved by the exact
// motion.
EnergyRun energyRun(const std::vector<geometry::Prism>& prisms, const Cloud& cloud, double dt,
                    double duration) {
  SimulationParams params = dynamicParams(dt);
  params.medium.surfacePotential = 0;
  params.interaction.skipVdwFrom = 0;
  params.interaction.skipVdwTo = 0.5 * kPi;
  params.interaction.friction = 0;
  params.interaction.rollingFriction = 0;
  // The contact force is the gradient of K_n u_n^2 / 2 only when it acts on the line through
  // the closest points (SPEC 8 literally). The default point, the centroid of the inflated
  // overlap, is continuous but not conservative, like SPEC 8's centroid of I for near-parallel
  // facets (docs/physics.md, "Contact point").
  params.interaction.contactPoint = physics::ContactPoint::ClosestPoints;
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(prisms, cloud.config, params);
  setMotion(sim, cloud);
  EnergyRun run;
  std::set<std::pair<int, int>> wasTouching;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int s = 0; s < steps; ++s) {
    sim.step();
    // No colloidal force is left: every interacting pair is a mechanical contact.
    EXPECT_EQ(sim.stats().interactingPairs, sim.stats().contactPairs) << "step " << s;
    run.maxContacts = std::max(run.maxContacts, sim.stats().contactPairs);
    std::set<std::pair<int, int>> touching;
    for (std::size_t k = 0; k < sim.pairResults().size(); ++k) {
      const PairResult& r = sim.pairResults()[k];
      if (!r.contact) continue;
      const std::pair<int, int> ids(sim.pairRecords()[k].body1, sim.pairRecords()[k].body2);
      touching.insert(ids);
      run.collisions += wasTouching.count(ids) ? 0 : 1;
      run.maxOverlap = std::max(run.maxOverlap, r.overlap);
      run.minTheta = std::min(run.minTheta, r.theta);
    }
    wasTouching = std::move(touching);
    // After step n: the kinetic energy at t_n (the mean of the half steps around it) and
    // the contact energy at the positions x_n the forces were computed from.
    const double e = sim.kineticEnergy() + sim.contactEnergy();
    if (s == 0) run.e0 = e;
    run.maxError = std::max(run.maxError, std::abs(e - run.e0) / run.e0);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

// Measured (seed 20240611, 60 ns, 8 collisions, up to 5 simultaneous contacts): max
// |E - E0| / E0 = 2.9e-4, 1.0e-4, 2.7e-5 at dt = 0.2, 0.1, 0.05 ns: second order, the
// leapfrog's bounded error during the collisions (once they are over, the error left is
// smaller still). The contact period of an edge-on-face hit is ~10 ns, so even
// dt = 0.2 ns resolves it by ~50 steps (a collision lasts ~25 steps).
TEST(SimulationDynamic, ConservesEnergyToAToleranceThatShrinksWithTheStep) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  const Cloud cloud = makeCloud(prisms, kSeed);
  constexpr double kDuration = 60.0;  // [ns]: the collisions happen in the first ~25 ns
  const double steps[] = {0.2, 0.1, 0.05};
  std::vector<EnergyRun> runs;
  for (const double dt : steps) {
    runs.push_back(energyRun(prisms, cloud, dt, kDuration));
    const EnergyRun& r = runs.back();
    std::printf(
        "energy: dt %.3g ns: max |E - E0| / E0 = %.3g (E0 = %.6g zJ; %d collisions, up to "
        "%d contacts, max overlap %.3g nm, min angle in contact %.3g deg; %.2f s)\n",
        dt, r.maxError, r.e0, r.collisions, r.maxContacts, r.maxOverlap, r.minTheta / kDegree,
        r.seconds);
    // The runs exercise collisions, all in the regime where the contact is a gradient of
    // K_n u^2 / 2: net distance positive (u_n < d_m, no EPA) and not near-parallel.
    EXPECT_GE(r.collisions, 5) << dt;
    EXPECT_GE(r.maxContacts, 2) << dt;
    EXPECT_LT(r.maxOverlap, physics::InteractionParams{}.mechanicalGap) << dt;
    EXPECT_GT(r.minTheta, physics::InteractionParams{}.parallelTolerance) << dt;
    // The stated tolerance: |E - E0| / E0 <= 0.025 (dt / ns)^2.
    EXPECT_LT(r.maxError, 0.025 * dt * dt) << dt;
  }
  // Each halving of the step cuts the error by at least 2 (second order gives ~4).
  EXPECT_LT(runs[1].maxError, 0.5 * runs[0].maxError);
  EXPECT_LT(runs[2].maxError, 0.5 * runs[1].maxError);
}

// One free platelet tumbling fast (an elongated template, |omega| = 0.022 rad/ns, no
// neighbours): L is exact and the kinetic energy is conserved to second order in the step,
// because omega is evaluated at the half-step orientation exp(omega dt / 2) q. Measured over
// 200 ns: 7.9e-7, 1.9e-7, 4.8e-8 at dt = 0.4, 0.2, 0.1 ns. (With omega from the start-of-step
// orientation, explicit Lie-Euler, the drift was first order: 2.3e-3, 1.1e-3, 5.7e-4.)
TEST(SimulationDynamic, FreeRotationEnergyDriftShrinksWithTheStep) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Configuration c;
  c.templateIds = {4};  // aspect ratio 1.4: three different principal moments
  c.positions = {Vec3(100.0, -50.0, 20.0)};
  c.orientations = {Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()))};
  const Vec3 omega = 0.01 * Vec3(1.0, 0.3, 2.0);  // [rad/ns]
  constexpr double kDuration = 200.0;             // [ns]
  std::vector<double> drift;
  for (const double dt : {0.4, 0.2, 0.1}) {
    Simulation sim(prisms, c, dynamicParams(dt));
    sim.setAngularVelocity(0, omega);
    sim.velocities()[0] = Vec3(0.01, 0.02, -0.03);
    const Vec3 l0 = sim.angularMomentum();
    double e0 = 0, worst = 0, worstL = 0;
    const int steps = static_cast<int>(std::lround(kDuration / dt));
    for (int s = 0; s < steps; ++s) {
      sim.step();
      if (s == 0) e0 = sim.kineticEnergy();
      worst = std::max(worst, std::abs(sim.kineticEnergy() - e0) / e0);
      worstL = std::max(worstL, (sim.angularMomentum() - l0).norm() / l0.norm());
    }
    std::printf("free rotation: dt %.3g ns: max |K - K0| / K0 = %.3g, |dL| / |L| = %.3g\n", dt,
                worst, worstL);
    EXPECT_LT(worstL, 1e-12) << dt;
    // The stated tolerance for this run: 1e-5 (dt / ns)^2, second order.
    EXPECT_LT(worst, 1e-5 * dt * dt) << dt;
    drift.push_back(worst);
  }
  // Each halving of the step cuts the drift by ~4 (second order).
  EXPECT_LT(drift[1], 0.35 * drift[0]);
  EXPECT_LT(drift[2], 0.35 * drift[1]);
}

}  // namespace
}  // namespace claydem::engine
