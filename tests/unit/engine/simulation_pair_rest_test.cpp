// Two parallel platelets released a few nm apart come to rest where the pair curve of
// `claydem pair` (the same static pair law) crosses zero with a restoring slope; at low
// salinity they are pushed beyond the cut-off (issue 3). Table 1 medium, SI Debye length,
// no walls, no gravity.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/rest_criteria.hpp"
#include "engine/core/simulation.hpp"
#include "geometry/prism_distance.hpp"
#include "geometry/templates.hpp"

namespace claydem::engine {
namespace {

constexpr int kTemplate = 0;

Configuration parallelPair(double gap) {
  Configuration c;
  c.templateIds = {kTemplate, kTemplate};
  const Quat spin(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  c.positions = {Vec3(0, 0, 40.0 + gap), Vec3::Zero()};
  c.orientations = {spin, spin};
  return c;
}

// The static pair law's net normal force on the upper platelet at a given gap [pN].
double pairCurve(const std::vector<geometry::Prism>& prisms, const physics::Medium& medium,
                 const physics::InteractionParams& params, double gap) {
  const Configuration c = parallelPair(gap);
  const physics::PlacedPrism p1{&prisms[kTemplate], c.pose(0)};
  const physics::PlacedPrism p2{&prisms[kTemplate], c.pose(1)};
  const geometry::ClosestPoints closest =
      geometry::prismClosestPoints(*p1.prism, p1.pose, *p2.prism, p2.pose);
  return physics::evaluatePairStatic(p1, p2, closest, medium, params).force1.z();
}

// The gap in [lo, hi] where the curve crosses zero from repulsive (below) to attractive.
double restoringZero(const std::vector<geometry::Prism>& prisms, const physics::Medium& medium,
                     const physics::InteractionParams& params, double lo, double hi) {
  EXPECT_GT(pairCurve(prisms, medium, params, lo), 0.0);
  EXPECT_LT(pairCurve(prisms, medium, params, hi), 0.0);
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (pairCurve(prisms, medium, params, mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct Released {
  double gap = 0;
  int steps = 0;
  double ratio = 0;
};

Released release(double molPerLitre, double startGap, int maxSteps) {
  SimulationParams params;
  params.medium = physics::MediumParams::paperTable1(molPerLitre);
  params.walls = false;
  params.integrator.gravity = 0;
  Simulation sim(geometry::paperTemplates(), parallelPair(startGap), params);
  Released r;
  for (r.steps = 0; r.steps < maxSteps; ++r.steps) {
    sim.step();
    if (r.steps > 10 && sim.stats().maxForceRatio < 1e-10 &&
        sim.stats().maxDisplacement < RestCriteria{}.maxStep)
      break;
  }
  const Configuration& c = sim.configuration();
  r.gap = (c.positions[0] - c.positions[1]).z() - 40.0;
  r.ratio = sim.stats().maxForceRatio;
  // Parallel platelets stay parallel and aligned: the forces are along z only. Sliding is a
  // mode that nothing resists, so the round-off of the 1e4-1e5 pN normal forces moves them
  // along it, at the block masses' soft-mode floor by ~1e-8 nm (1e-11 of their size).
  EXPECT_NEAR(c.normal(0).dot(c.normal(1)), 1.0, 1e-12);
  EXPECT_NEAR((c.positions[0] - c.positions[1]).head<2>().norm(), 0.0, 1e-6);
  return r;
}

TEST(SimulationPairRest, HighSalinityRestsAtThePairCurvesZero) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  const physics::Medium medium(physics::MediumParams::paperTable1(0.64));
  const double expected = restoringZero(prisms, medium, {}, 1.0, 3.0);
  EXPECT_NEAR(expected, 1.5, 0.1);
  const Released r = release(0.64, 4.0, 20000);
  EXPECT_LT(r.steps, 20000) << "ratio " << r.ratio;
  EXPECT_NEAR(r.gap, expected, 1e-6);
}

TEST(SimulationPairRest, SeawaterRestsAtThePairCurvesZero) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  const physics::Medium medium(physics::MediumParams::paperTable1(0.16));
  const double expected = restoringZero(prisms, medium, {}, 3.0, 7.0);
  EXPECT_NEAR(expected, 4.7, 0.2);
  const Released r = release(0.16, 2.0, 20000);
  EXPECT_LT(r.steps, 20000) << "ratio " << r.ratio;
  EXPECT_NEAR(r.gap, expected, 1e-6);
}

TEST(SimulationPairRest, LowSalinityPushesThemBeyondTheCutoff) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  const physics::Medium medium(physics::MediumParams::paperTable1(0.02));
  // Repulsive everywhere inside the cut-off: no zero to rest at.
  for (double gap = 1.0; gap < 10.0; gap += 0.25) {
    EXPECT_GT(pairCurve(prisms, medium, {}, gap), 0.0) << gap;
  }
  const Released r = release(0.02, 3.0, 3000);
  EXPECT_GT(r.gap, 10.0);
}

}  // namespace
}  // namespace claydem::engine
