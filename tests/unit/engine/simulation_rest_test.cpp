// One platelet dropped on the floor comes to rest flat, at half its thickness plus the
// contact offset d_m above the floor, with no lateral drift and no spin (issue 3, SPEC 9).
// A platelet beside a side wall, pushed by the top wall, passes the load on to the floor;
// one that falls beside a side wall falls as fast as one far from it.
#include <gtest/gtest.h>

#include <algorithm>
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

// A tilted platelet just off a side wall (gap d_m + 1e-6 nm, not touching) is pushed down
// onto the floor by the top wall, a load-controlled piston that then stops. Righting the
// platelet widens its footprint towards the side wall. The wall-approach cap once scaled
// every such motion to the spring compression under the platelet's weight (~1e-7 nm), so
// the platelet stayed where it was and carried the whole top-wall load without passing it
// on: the quick and paper runs' p_bottom ~ 1e-3 kPa under 1 MPa (here the platelet stayed
// 34 nm above the floor with 60 nN on it). Now the cap uses the load pushing the body, and
// the floor carries what the top wall applies.
TEST(SimulationRest, TopWallLoadReachesTheFloorThroughAPlateletBesideASideWall) {
  SimulationParams params;
  params.interaction.normalStiffness = 600e3;  // 600 N/m [pN/nm], as the scenarios use
  params.integrator.nearStepFraction = 1.0;
  const double dm = params.interaction.mechanicalGap;
  const Quat tilt(Eigen::AngleAxisd(3.0 * M_PI / 180.0, Vec3::UnitY()));
  Configuration c = onePlatelet(0.0, tilt);
  const std::vector<geometry::Prism> templates = geometry::paperTemplates();
  const std::vector<Vec3>& body = templates[3].vertices();
  double minX = 1e300, minZ = 1e300, maxZ = -1e300;
  for (const Vec3& v : body) {
    const Vec3 x = tilt * v;
    minX = std::min(minX, x.x());
    minZ = std::min(minZ, x.z());
    maxZ = std::max(maxZ, x.z());
  }
  c.positions[0] = Vec3(dm + 1e-6 - minX, 1400.0, 10.0 + dm - minZ);
  c.box.upper.z() = c.positions[0].z() + maxZ + dm + 0.5;  // 0.5 nm from touching
  Simulation sim(templates, c, params);
  // A load-controlled piston: 4000 steps of moving down by 0.05 nm whenever it presses with
  // less than 20 nN; then held still for 3000 steps.
  for (int k = 0; k < 4000; ++k) sim.step(sim.stats().wallForce[Wall::Top] < 2e4 ? -0.05 : 0.0);
  for (int k = 0; k < 3000; ++k) sim.step();
  const double top = sim.stats().wallForce[Wall::Top], floor = sim.stats().wallForce[Wall::Floor];
  EXPECT_GT(top, 2e4) << "the top wall must press the platelet [pN]";
  EXPECT_NEAR(floor, top, 1e-3 * top) << "the floor must carry the top wall's load";
  EXPECT_NEAR(std::abs(sim.configuration().normal(0).z()), 1.0, 1e-6) << "pressed flat";
  EXPECT_LT(sim.stats().maxForceRatio, 1e-3);
}

// The inertia scaling of the translation is per axis: a side wall within reach of touching
// (its K_n counted in the x mass, "contacts about to form") must not make the platelet
// heavy along z, where the frictionless wall does not resist. With one scalar mass, a
// platelet 0.1 nm from a side wall fell ~1e5 times slower than a free one (in the paper
// run, 63 of 500 platelets were that close to a side wall at the end of sedimentation).
TEST(SimulationRest, APlateletBesideASideWallFallsLikeAFreeOne) {
  SimulationParams params;
  params.integrator.nearStepFraction = 1.0;  // as the scenarios: contacts within 1.8 nm
  const double dm = params.interaction.mechanicalGap;
  const Quat flat = Quat::Identity();
  double minX = 1e300;
  const std::vector<geometry::Prism> templates = geometry::paperTemplates();
  for (const Vec3& v : templates[3].vertices()) minX = std::min(minX, v.x());
  Configuration beside = onePlatelet(1000.0, flat), free = onePlatelet(1000.0, flat);
  beside.positions[0].x() = dm + 0.1 - minX;  // 0.1 nm from touching the x = 0 wall
  Simulation a(templates, beside, params);
  Simulation b(templates, free, params);
  for (int k = 0; k < 300; ++k) {
    a.step();
    b.step();
  }
  EXPECT_LT(b.configuration().positions[0].z(), 1000.0 - 100.0) << "the free one falls";
  EXPECT_EQ(a.configuration().positions[0].z(), b.configuration().positions[0].z());
  EXPECT_EQ(a.configuration().positions[0].x(), beside.positions[0].x()) << "no push in x";
  EXPECT_GT(a.stats().inertiaRatio, 1.0) << "the x mass is scaled for the side wall";
}

}  // namespace
}  // namespace claydem::engine
