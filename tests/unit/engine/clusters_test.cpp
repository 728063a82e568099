// Clusters of interacting platelets, and the fall of those that nothing carries
// (engine/core/clusters.hpp): a floc bonded in the water used to hang there, counted as at
// rest because a pair force acted on each of its platelets.
#include "engine/core/clusters.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/checkpoint/byte_stream.hpp"
#include "engine/core/rest_criteria.hpp"
#include "engine/core/simulation.hpp"
#include "geometry/templates.hpp"
#include "support/simulation_checks.hpp"

namespace claydem::engine {
namespace {

PairRecord record(int a, int b) {
  PairRecord r;
  r.body1 = a;
  r.body2 = b;
  return r;
}

PairResult result(bool interacting) {
  PairResult r;
  r.evaluated = interacting;
  r.interacting = interacting;
  return r;
}

constexpr double kKn = 6e5;  // contact stiffness [pN/nm], 600 N/m

// Bodies 0-1 and 2-3-4 (octagons) linked by interacting pairs (1-2 is a candidate without
// force); body 4 on the floor, body 0 against a side wall, the others far from any wall.
struct Chain {
  std::vector<PairRecord> pairs = {record(0, 1), record(1, 2), record(2, 3), record(3, 4)};
  std::vector<PairResult> results = {result(true), result(false), result(true), result(true)};
  std::vector<PerWall<physics::WallContactForce>> walls{5};
  std::vector<int> templateIds = std::vector<int>(5, 0);
  PlateletLibrary library{geometry::paperTemplates(), 1650e-6, 1650e-6, 9.81e-9,
                          physics::ContactRadius::EqualVolumeSphere};
  std::vector<physics::WallContactParams> wallContact =
      std::vector<physics::WallContactParams>(9, physics::WallContactParams{kKn, kKn / 2, 0, 0.9});
  Chain() {
    for (auto& w : walls) w[Wall::Floor].gap = 1000.0;
    walls[4][Wall::Floor].contact = true;
    walls[4][Wall::Floor].gap = 0.8;
    walls[0][Wall::XMin].contact = true;
  }
  Clusters label(bool sideWallsCarry) const {
    Clusters out;
    WallContacts contacts;  // every wall of every body as evaluated
    contacts.restore(std::vector<PerWall<physics::WallContactHistory>>(walls.size()), walls);
    Links links;
    interactingLinks(pairs, results, links);
    labelClusters(links, contacts, templateIds, library, wallContact, 0.9, 1.8, sideWallsCarry,
                  out);
    return out;
  }
};

TEST(Clusters, LabelsAreTheSmallestIndexAndTheFloorCarries) {
  Chain c;
  const Clusters out = c.label(false);
  EXPECT_EQ(out.root, (std::vector<int>{0, 0, 2, 2, 2}));
  EXPECT_FALSE(out.carried[0]) << "a frictionless side wall pushes only sideways";
  EXPECT_TRUE(out.carried[2]);
  EXPECT_EQ(out.floating, 1);
  EXPECT_EQ(out.floatingBodies, 2);
  // The same links listed in another order give the same labels.
  std::reverse(c.pairs.begin(), c.pairs.end());
  std::reverse(c.results.begin(), c.results.end());
  EXPECT_EQ(c.label(false).root, out.root);
}

TEST(Clusters, ASideWallCarriesOnlyWithFrictionAndTheTopWallNever) {
  Chain c;
  EXPECT_TRUE(c.label(true).carried[0]);
  EXPECT_EQ(c.label(true).floating, 0);
  c.walls[0][Wall::XMin].contact = false;
  c.walls[0][Wall::Top].contact = true;
  EXPECT_FALSE(c.label(true).carried[0]);
  EXPECT_EQ(c.label(true).floatingBodies, 2);
}

// Within the overlap at which a floor contact would carry the cluster's weight, W / K_n, a
// cluster counts as on the floor; beyond it, it is falling.
TEST(Clusters, WithinItsWeightsOverlapOfTheFloorAClusterIsCarried) {
  Chain c;
  const double landing = 3.0 * c.library[0].weight / kKn;  // bodies 2-4 [nm]
  c.walls[4][Wall::Floor].contact = false;
  c.walls[4][Wall::Floor].gap = 0.9 + 0.5 * landing;
  EXPECT_TRUE(c.label(false).carried[2]);
  c.walls[4][Wall::Floor].gap = 0.9 + 2.0 * landing;
  EXPECT_FALSE(c.label(false).carried[2]);
  EXPECT_EQ(c.label(false).floatingBodies, 5);
}

// The links are the interacting pairs in pair order, whatever the number of threads (one
// block of pairs each).
TEST(Clusters, TheLinksAreTheInteractingPairsInOrderForAnyThreadCount) {
  std::vector<PairRecord> pairs;
  std::vector<PairResult> results;
  std::vector<std::pair<int, int>> expected;
  for (int k = 0; k < 1000; ++k) {
    pairs.push_back(record(k % 37, 40 + k));
    const bool interacting = (k * 7919) % 5 == 0;
    results.push_back(result(interacting));
    if (interacting) expected.emplace_back(k % 37, 40 + k);
  }
  const int before = omp_get_max_threads();
  Links links = {{{-1, -1}}};  // replaced, not appended to
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    interactingLinks(pairs, results, links);
    std::vector<std::pair<int, int>> joined;
    for (const auto& block : links) joined.insert(joined.end(), block.begin(), block.end());
    EXPECT_EQ(joined, expected) << threads << " threads";
  }
  omp_set_num_threads(before);
}

constexpr int kOctagon = 0;  // the regular octagon, 0.64 um^2, 40 nm thick
constexpr double kDm = 0.9;  // d_m [nm]
constexpr double kThickness = 40.0;
constexpr double kBondGap = 4.474;  // [nm]

// Two flat octagons bonded face to face (offset by 150 nm) in the secondary minimum of their
// double-layer repulsion and van der Waals attraction, 4.47 nm apart at 0.16 mol/L, the lower
// one's bottom face `height` above the floor; optionally a third lying on the floor under them.
Configuration floc(double height, bool withBase) {
  Configuration c;
  const auto add = [&c](double x, double bottom) {
    c.templateIds.push_back(kOctagon);
    c.positions.push_back(Vec3(x, 2000.0, bottom + 0.5 * kThickness));
    c.orientations.push_back(Quat::Identity());
  };
  if (withBase) add(2000.0, kDm);
  add(2000.0, height);
  add(2150.0, height + kThickness + kBondGap);
  c.box.lower = Vec3::Zero();
  c.box.upper = Vec3(4000.0, 4000.0, 4000.0);
  return c;
}

SimulationParams colloids(bool fall) {
  SimulationParams p;                   // Table 1 at 0.16 mol/L
  p.interaction.normalStiffness = 6e5;  // 600 N/m, as the scenarios
  p.integrator.clusterFall = fall;
  return p;
}

using testing_support::lowestPoint;

double deepestPairOverlap(const Simulation& sim) {
  double deepest = 0;
  for (const PairResult& r : sim.pairResults()) deepest = std::max(deepest, r.overlap);
  return deepest;
}

// The control: without the fall the floc's inertia, scaled by its bond, keeps it in the water
// (it moves ~1e-9 nm per step), and the criteria now say it is not supported.
TEST(ClusterFall, WithoutItAFlocHangsInTheWaterAndIsNotSupported) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms, floc(1500.0, false), colloids(false));
  const auto middle = [&sim] {
    return 0.5 * (sim.configuration().positions[0] + sim.configuration().positions[1]).z();
  };
  const double start = middle();
  for (int s = 0; s < 2000; ++s) sim.step();
  // Its two platelets settle into their minimum (~0.1 nm), the floc as a whole sinks by
  // ~2e-3 nm: 1.5 um would take ~1e9 steps.
  EXPECT_NEAR(middle(), start, 0.01);
  EXPECT_EQ(sim.stats().unsupportedBodies, 2);
  const RestVerdict v = checkRest(RestCriteria{}, sim.stats());
  EXPECT_FALSE(v.atRest);
  EXPECT_NE(v.failed.find("2 unsupported"), std::string::npos) << v.failed;
}

// With it the floc falls as one, lands on the floor without being driven into it, keeps its
// bond, and rests.
TEST(ClusterFall, AFlocInTheWaterLandsOnTheFloorAndRests) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms, floc(1500.0, false), colloids(true));
  const double bond = (sim.configuration().positions[1] - sim.configuration().positions[0]).z();
  double closest = 1e300;
  long long steps = -1;
  for (long long s = 1; s <= 20000 && steps < 0; ++s) {
    sim.step();
    closest = std::min(closest, lowestPoint(sim, 0));
    if (s == 100) {
      EXPECT_EQ(sim.stats().unsupportedBodies, 2) << "falling";
    }
    if (s % 50 == 0 && checkRest(RestCriteria{}, sim.stats()).atRest) steps = s;
  }
  ASSERT_GT(steps, 0) << checkRest(RestCriteria{}, sim.stats()).failed;
  EXPECT_TRUE(sim.wallContacts().contact(0, Wall::Floor));
  EXPECT_EQ(sim.stats().unsupportedBodies, 0);
  EXPECT_NEAR(lowestPoint(sim, 0), kDm, 1e-6) << "on the floor, pressed by its weight only";
  EXPECT_GT(closest, kDm - 1e-6) << "never driven into the floor";
  const double bondAfter =
      (sim.configuration().positions[1] - sim.configuration().positions[0]).z();
  EXPECT_NEAR(bondAfter, bond, 0.2) << "the floc fell as one";
}

// A floc falling onto a platelet that lies on the floor lands on it: the pair contact it
// makes is no deeper than its weight presses.
TEST(ClusterFall, AFlocLandsOnAPlateletOnTheFloor) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms, floc(kDm + kThickness + 300.0, true), colloids(true));
  double deepest = 0;
  long long steps = -1;
  for (long long s = 1; s <= 20000 && steps < 0; ++s) {
    sim.step();
    deepest = std::max(deepest, deepestPairOverlap(sim));
    if (s % 50 == 0 && checkRest(RestCriteria{}, sim.stats()).atRest) steps = s;
  }
  ASSERT_GT(steps, 0) << checkRest(RestCriteria{}, sim.stats()).failed;
  EXPECT_EQ(sim.stats().unsupportedBodies, 0);
  EXPECT_LT(lowestPoint(sim, 1), kDm + kThickness + 10.0) << "it came down to the base";
  EXPECT_GT(lowestPoint(sim, 1), kDm + kThickness) << "on top of it, not through it";
  EXPECT_LT(deepest, 0.1) << "nm: no hammer blow";
}

// A flat octagon lying on the floor and another level with it, `height` above the floor, their
// facing edges `gap` apart: side by side the two do not interact (their facets' projections do
// not overlap, and no part of either is within d_m of the other), so the second falls alone.
Configuration besideANeighbour(double height, double gap) {
  Configuration c;
  const double apothem = 475.68284600108848 * std::cos(std::numbers::pi / 8);  // [nm]
  const Vec3 across(std::cos(std::numbers::pi / 8), std::sin(std::numbers::pi / 8), 0.0);
  const Vec3 base(1500.0, 1500.0, kDm + 0.5 * kThickness);
  for (const Vec3& x :
       {base, Vec3(base + (2 * apothem + gap) * across + Vec3(0, 0, height - kDm))}) {
    c.templateIds.push_back(kOctagon);
    c.positions.push_back(x);
    c.orientations.push_back(Quat::Identity());
  }
  c.box.lower = Vec3::Zero();
  c.box.upper = Vec3(4000.0, 4000.0, 4000.0);
  return c;
}

// A neighbour beside a falling platelet does not bound its fall, one below it does: the
// distance to it, as the platelet falls, stays above its tangent gap - n_z t (convexity), and
// n_z = 0 here. Before, every neighbour within reach bounded the fall by its distance, and a
// platelet 0.95 nm beside another fell by half of the 0.05 nm beyond d_m per step.
TEST(ClusterFall, ANeighbourBesideTheFallDoesNotHoldItUp) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms, besideANeighbour(20.0, 0.95), colloids(true));
  sim.step();
  ASSERT_EQ(sim.stats().unsupportedBodies, 1) << "it is falling, alone";
  ASSERT_FALSE(sim.pairResults().empty());
  EXPECT_FALSE(sim.pairResults()[0].interacting) << "not linked to the one beside it";
  long long landed = -1;
  for (long long s = 2; s <= 200 && landed < 0; ++s) {
    sim.step();
    if (sim.stats().unsupportedBodies == 0) landed = s;
  }
  EXPECT_GT(landed, 0) << "still falling after 200 steps, " << lowestPoint(sim, 1) << " nm up";
  EXPECT_GT(lowestPoint(sim, 1), kDm - 1e-6) << "not into the floor";
  EXPECT_LT(lowestPoint(sim, 1), kDm + 1e-6);
}

// The fall is a floating cluster's rigid motion; a velocity of that mode left over from the
// relaxation is removed, not kept to coast on. Measured on the quick scenario before: lone
// platelets within reach of a neighbour (so made heavy by the contact about to form) coasted at
// a constant 5.8e-8 nm/ns, 2.6e-3 nm per step, for 15,000 steps, upwards against their weight,
// and hovered above the floor while the fall kept halving their clearance.
TEST(ClusterFall, AFloatingPlateletDoesNotCoastUpwards) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms, besideANeighbour(20.0, 0.95), colloids(true));
  sim.velocities()[1] = Vec3(0, 0, 5.8e-8);  // [nm/ns]
  const double start = lowestPoint(sim, 1);
  sim.step();
  EXPECT_LT(lowestPoint(sim, 1), start) << "the first step already falls";
  EXPECT_EQ(sim.velocities()[1].z(), 0.0) << "no velocity of the fall's mode is kept";
  long long landed = -1;
  for (long long s = 2; s <= 200 && landed < 0; ++s) {
    sim.step();
    if (sim.stats().unsupportedBodies == 0) landed = s;
  }
  EXPECT_GT(landed, 0) << "still up after 200 steps, " << lowestPoint(sim, 1) << " nm";
}

// A platelet drifting sideways just above the floor lands: only a step's drop can close the
// floor's gap, at most -dz + |dtheta| R_b for a body whose centroid moved by dz and that turned
// by dtheta. Before, the fall's clearance was the gap less the whole step, so a bonded gel whose
// lowest platelet drifted sideways by 7e-5 nm per step, a drift that nothing damps (local
// damping scales with |F|, and in a balanced floc |F| is small), hovered 1e-6 to 1.4e-4 nm
// beyond d_m for good and counted as unsupported (the quick scenario's sediment, docs/engine.md
// "What the sediment's residual is made of"). Here the drift is imposed at every step.
TEST(ClusterFall, APlateletDriftingSidewaysLandsOnTheFloor) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Configuration c;
  c.templateIds = {kOctagon};
  c.positions = {Vec3(2000.0, 2000.0, kDm + 1e-3 + 0.5 * kThickness)};
  c.orientations = {Quat::Identity()};
  c.box.lower = Vec3::Zero();
  c.box.upper = Vec3(4000.0, 4000.0, 4000.0);
  // As the scenarios: the floor within two in-contact steps counts its K_n in the platelet's
  // mass, so that its weight alone moves it by ~1e-9 nm per step and only the fall lands it.
  SimulationParams params = colloids(true);
  params.integrator.nearStepFraction = 1.0;
  Simulation sim(prisms, c, params);
  const double drift = 2e-3 / sim.timeStep();  // 2e-3 nm per step [nm/ns]
  long long landed = -1;
  for (long long s = 1; s <= 200 && landed < 0; ++s) {
    sim.velocities()[0] = Vec3(drift, 0, 0);
    sim.step();
    if (sim.stats().unsupportedBodies == 0) landed = s;
  }
  EXPECT_GT(landed, 0) << "still hovering after 200 steps, " << lowestPoint(sim, 0) - kDm
                       << " nm beyond d_m";
  EXPECT_GT(lowestPoint(sim, 0), kDm - 1e-6) << "not into the floor";
  EXPECT_LT(lowestPoint(sim, 0), kDm + 1e-6);
}

std::string savedState(const Simulation& sim) {
  checkpoint::ByteWriter out;
  sim.saveState(out);
  return out.take();
}

// Three flocs falling side by side in a periodic cell, one across its side, onto a platelet on
// the floor: bit for bit the same on 1 and 2 threads and after a checkpoint restore in mid-fall.
TEST(ClusterFall, FallingFlocsAreBitwiseTheSameOnAnyThreadCountAndAfterARestore) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Configuration start;
  const auto add = [&start](double x, double y, double bottom) {
    start.templateIds.push_back(kOctagon);
    start.positions.push_back(Vec3(x, y, bottom + 0.5 * kThickness));
    start.orientations.push_back(Quat::Identity());
  };
  add(1500.0, 1500.0, kDm);
  for (const double x : {300.0, 1500.0, 2700.0}) {  // the first and the last straddle x = 0
    add(x, 1500.0, 200.0 + x / 10.0);
    add(x + 150.0, 1500.0, 200.0 + x / 10.0 + kThickness + kBondGap);
  }
  start.box.lower = Vec3::Zero();
  start.box.upper = Vec3(3000.0, 3000.0, 3000.0);
  start.box.periodic = true;
  SimulationParams params = colloids(true);
  params.periodic = true;
  constexpr int kSteps = 400, kSaveAt = 150;
  omp_set_num_threads(2);
  Simulation sim(prisms, start, params);
  std::string saved;
  int falling = 0;
  for (int s = 0; s < kSteps; ++s) {
    if (s == kSaveAt) saved = savedState(sim);
    sim.step();
    if (s == kSaveAt) falling = sim.stats().unsupportedBodies;
  }
  EXPECT_GT(falling, 0) << "not vacuous: flocs were falling at the checkpoint";
  EXPECT_LT(lowestPoint(sim, 1), 200.0 + 30.0 - 100.0) << "and they came down";
  omp_set_num_threads(1);
  Simulation serial(prisms, start, params);
  for (int s = 0; s < kSteps; ++s) serial.step();
  EXPECT_TRUE(savedState(serial) == savedState(sim)) << "1 and 2 threads differ";
  Simulation restored(prisms, Configuration{}, params);
  checkpoint::ByteReader in(saved, "checkpoint");
  restored.restoreState(in);
  in.expectEnd();
  for (int s = kSaveAt; s < kSteps; ++s) restored.step();
  EXPECT_TRUE(savedState(restored) == savedState(sim)) << "the restored run diverged";
}

}  // namespace
}  // namespace claydem::engine
