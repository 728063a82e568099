// One platelet dropped on the floor comes to rest flat, at half its thickness plus the
// contact offset d_m above the floor, with no lateral drift and no spin (issue 3, SPEC 9).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/simulation.hpp"
#include "geometry/templates.hpp"

namespace claydem::engine {
namespace {

Configuration onePlatelet(double height, const Quat& orientation) {
  Configuration c;
  c.templateIds = {3};
  c.positions = {Vec3(1500.0, 1400.0, height)};
  c.orientations = {orientation};
  c.box.lower = Vec3::Zero();
  c.box.upper = Vec3(3000.0, 3000.0, 2000.0);
  return c;
}

TEST(SimulationRest, PlateletDroppedOnTheFloorRestsFlat) {
  SimulationParams params;
  // Dropped face down, spun about the vertical: it must land on its whole facet and stay
  // there. (A tilted platelet pivots onto its face only as fast as gravity, 1e-9 of the
  // contact stiffness per step, can turn it under inertia scaling: see docs/engine.md.)
  const Quat spin(Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
  Simulation sim(geometry::paperTemplates(), onePlatelet(600.0, spin), params);
  const Vec3 start = sim.configuration().positions[0];
  int steps = 0;
  for (; steps < 20000; ++steps) {
    sim.step();
    if (steps > 100 && sim.stats().maxForceRatio < 1e-6 && sim.stats().maxDisplacement < 1e-9)
      break;
  }
  const Configuration& c = sim.configuration();
  const double t = 40.0;
  const double dm = params.interaction.mechanicalGap;
  EXPECT_LT(steps, 2000);
  // Resting height: t/2 + d_m minus the spring's compression W / K_n (1e-7 nm here).
  EXPECT_NEAR(c.positions[0].z(), 0.5 * t + dm, 1e-6) << "after " << steps << " steps";
  EXPECT_NEAR(std::abs(c.normal(0).z()), 1.0, 1e-12);
  // A frictionless floor pushes only along z: no lateral drift, no spin about z.
  EXPECT_EQ(c.positions[0].x(), start.x());
  EXPECT_EQ(c.positions[0].y(), start.y());
  EXPECT_LT(sim.angularVelocities()[0].norm(), 1e-15);
  EXPECT_LT(Quat(spin.inverse() * c.orientations[0]).vec().norm(), 1e-12);
  EXPECT_LT(sim.velocities()[0].norm(), 1e-12);
}

}  // namespace
}  // namespace claydem::engine
