// The run guards (engine/core/guards.hpp, docs/guards.md): each kind of violation is found,
// named (bodies, pair, wall, step) with its value and limit, thresholds are exclusive ("more
// than"), the first violation follows the documented order, and `enabled: false` passes
// everything. Small assemblies of the paper's octagon (40 nm) and of a 32 nm octagon, so that
// a limit `fraction * 32` is exact in binary and can be hit exactly.
#include "engine/core/guards.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "engine/core/rest_criteria.hpp"
#include "engine/core/simulation.hpp"
#include "geometry/templates.hpp"

namespace claydem::engine {
namespace {

constexpr int kOctagon40 = 0;  // the paper's regular octagon, 40 nm thick
constexpr int kOctagon32 = 9;  // the same octagon, 32 nm thick
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<geometry::Prism> templates() {
  std::vector<geometry::Prism> all = geometry::paperTemplates();
  for (geometry::Prism& p : geometry::paperTemplates({0.64e6, 32.0})) all.push_back(std::move(p));
  return all;
}

double thicknessOf(int id) { return id == kOctagon32 ? 32.0 : 40.0; }

// Platelets lying flat (normal +z), spun about z so that no edge is aligned with a wall, in a
// 3000 x 3000 x 2000 nm box.
struct Placement {
  int id = kOctagon40;
  Vec3 position = Vec3::Zero();
};
Configuration assembly(const std::vector<Placement>& bodies) {
  Configuration c;
  const Quat spin(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  for (const Placement& b : bodies) {
    c.templateIds.push_back(b.id);
    c.positions.push_back(b.position);
    c.orientations.push_back(spin);
  }
  c.box.lower = Vec3::Zero();
  c.box.upper = Vec3(3000.0, 3000.0, 2000.0);
  return c;
}

SimulationParams withoutGravity(bool walls) {
  SimulationParams p;
  p.medium = physics::MediumParams::paperTable1(0.16);
  p.integrator.gravity = 0;
  p.walls = walls;
  return p;
}

// Two flat platelets above each other at (x, y), the lower one centred at height z, their
// facing facets `gap` apart (negative: the solids overlap by -gap).
std::vector<Placement> stacked(double x, double y, double z, int lower, int upper, double gap) {
  const double rise = 0.5 * (thicknessOf(lower) + thicknessOf(upper)) + gap;
  return {{lower, Vec3(x, y, z)}, {upper, Vec3(x + 60.0, y - 40.0, z + rise)}};
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

GuardParams withFraction(double fraction) {
  GuardParams g;
  g.maxOverlapFraction = fraction;
  return g;
}

TEST(Guards, KindNames) {
  EXPECT_STREQ(toString(GuardKind::NonFinite), "non-finite");
  EXPECT_STREQ(toString(GuardKind::DeepOverlap), "deep overlap");
  EXPECT_STREQ(toString(GuardKind::LeftBox), "left the box");
}

// A pair released 2 nm apart in seawater (no walls, no gravity) settles at the pair curve's
// zero, 4.7 nm (simulation_pair_rest_test); a platelet dropped 10 nm onto the floor comes to
// rest on it. No guard trips at any step on the way, with the default thresholds.
TEST(Guards, SettlingPairPassesEveryStep) {
  Simulation sim(templates(),
                 assembly(stacked(1500.0, 1500.0, 1000.0, kOctagon40, kOctagon40, 2.0)),
                 withoutGravity(false));
  int steps = 0;
  for (; steps < 20000; ++steps) {
    sim.step();
    const std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
    ASSERT_FALSE(v.has_value()) << v->message;
    if (steps > 10 && sim.stats().maxForceRatio < 1e-10 &&
        sim.stats().maxDisplacement < RestCriteria{}.maxStep)
      break;
  }
  EXPECT_LT(steps, 20000);
  const Configuration& c = sim.configuration();
  EXPECT_NEAR((c.positions[1] - c.positions[0]).z() - 40.0, 4.7, 0.2);
  ASSERT_EQ(sim.pairResults().size(), 1u);
  EXPECT_TRUE(sim.pairResults()[0].interacting);
}

TEST(Guards, PlateletLandingOnTheFloorPassesEveryStep) {
  SimulationParams params;
  Simulation sim(templates(), assembly({{kOctagon40, Vec3(1500.0, 1500.0, 20.0 + 0.9 + 10.0)}}),
                 params);
  int steps = 0;
  for (; steps < 20000; ++steps) {
    sim.step();
    const std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
    ASSERT_FALSE(v.has_value()) << v->message;
    if (steps > 100 && sim.stats().maxForceRatio < 1e-6 && sim.stats().maxDisplacement < 1e-9)
      break;
  }
  EXPECT_LT(steps, 20000);
  EXPECT_TRUE(sim.wallContacts().contact(0, Wall::Floor));
  EXPECT_GT(sim.wallContacts().at(0, Wall::Floor).overlap, 0.0);
}

// Two platelets placed 19.5 nm into each other: u_n = d_m - d_n = 0.9 + 19.5 = 20.4 nm, more
// than half of 40 nm.
TEST(Guards, DeepPairOverlapNamesThePairAndTheStep) {
  Simulation sim(templates(),
                 assembly(stacked(1500.0, 1500.0, 1000.0, kOctagon40, kOctagon40, -19.5)),
                 withoutGravity(true));
  EXPECT_FALSE(checkGuards(sim, GuardParams{}).has_value());  // no forces computed yet
  sim.step();
  ASSERT_EQ(sim.pairResults().size(), 1u);
  const PairResult& r = sim.pairResults()[0];
  ASSERT_TRUE(r.contact);
  EXPECT_NEAR(r.overlap, 20.4, 1e-9);
  const std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::DeepOverlap);
  EXPECT_EQ(v->step, 1);
  EXPECT_EQ(v->body1, 0);
  EXPECT_EQ(v->body2, 1);
  EXPECT_EQ(v->wall, -1);
  EXPECT_EQ(v->value, r.overlap);
  EXPECT_EQ(v->limit, 20.0);
  const std::string prefix = "deep overlap: step 1: pair (0, 1): overlap 20.4";
  EXPECT_EQ(v->message.substr(0, prefix.size()), prefix) << v->message;
  const std::string suffix =
      " nm exceeds the limit 20 nm (0.5 of the thinner platelet's thickness 40 nm)";
  EXPECT_TRUE(endsWith(v->message, suffix)) << v->message;

  sim.step();  // pushed apart by at most 0.09 nm per step: still too deep, now at step 2
  const std::optional<GuardViolation> later = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(later->step, 2);
  EXPECT_EQ(later->message.substr(0, 28), "deep overlap: step 2: pair (");
}

// The limit is `fraction` times the thinner platelet's thickness, and the overlap must exceed
// it: equal passes, one ulp less trips. With the 32 nm platelet, fraction * 32 is exact.
TEST(Guards, PairOverlapLimitIsExclusiveAndUsesTheThinnerPlatelet) {
  Simulation sim(templates(),
                 assembly(stacked(1500.0, 1500.0, 1000.0, kOctagon40, kOctagon32, -3.0)),
                 withoutGravity(false));
  sim.step();
  ASSERT_EQ(sim.pairResults().size(), 1u);
  const double u = sim.pairResults()[0].overlap;
  EXPECT_NEAR(u, 3.9, 1e-9);
  const double atLimit = u / 32.0;
  ASSERT_EQ(atLimit * 32.0, u);
  EXPECT_FALSE(checkGuards(sim, withFraction(atLimit)).has_value());
  EXPECT_FALSE(checkGuards(sim, withFraction(std::nextafter(atLimit, 1.0))).has_value());
  const std::optional<GuardViolation> v =
      checkGuards(sim, withFraction(std::nextafter(atLimit, 0.0)));
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::DeepOverlap);
  EXPECT_EQ(v->body1, 0);
  EXPECT_EQ(v->body2, 1);
  EXPECT_EQ(v->value, u);
  EXPECT_EQ(v->limit, std::nextafter(atLimit, 0.0) * 32.0);
  EXPECT_NE(v->message.find("of the thinner platelet's thickness 32 nm)"), std::string::npos)
      << v->message;
  // The default (half of 32 nm) is far above 3.9 nm.
  EXPECT_FALSE(checkGuards(sim, GuardParams{}).has_value());
}

// A 32 nm platelet pressed 2.5 nm into the floor: the wall overlap is 2.5 + d_m = 3.4 nm.
TEST(Guards, WallOverlapLimitIsExclusiveAndNamesTheWall) {
  Simulation sim(templates(), assembly({{kOctagon32, Vec3(1500.0, 1500.0, 16.0 - 2.5)}}),
                 withoutGravity(true));
  sim.step();
  const physics::WallContactForce floor = sim.wallContacts().at(0, Wall::Floor);
  ASSERT_TRUE(floor.contact);
  EXPECT_NEAR(floor.overlap, 3.4, 1e-9);
  const double atLimit = floor.overlap / 32.0;
  ASSERT_EQ(atLimit * 32.0, floor.overlap);
  EXPECT_FALSE(checkGuards(sim, withFraction(atLimit)).has_value());
  const std::optional<GuardViolation> v =
      checkGuards(sim, withFraction(std::nextafter(atLimit, 0.0)));
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::DeepOverlap);
  EXPECT_EQ(v->step, 1);
  EXPECT_EQ(v->body1, 0);
  EXPECT_EQ(v->body2, -1);
  EXPECT_EQ(v->wall, 4);
  EXPECT_EQ(v->value, floor.overlap);
  const std::string prefix = "deep overlap: step 1: platelet 0 and wall zmin: overlap 3.4";
  EXPECT_EQ(v->message.substr(0, prefix.size()), prefix) << v->message;
  EXPECT_NE(v->message.find("of the platelet's thickness 32 nm)"), std::string::npos) << v->message;
}

// A centroid beyond each of the six inner faces by 7.5 nm; exact values, so exact messages.
TEST(Guards, LeftTheBoxNamesThePlateletAndTheWall) {
  const char* names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  const Vec3 upper(3000.0, 3000.0, 2000.0);
  for (int w = 0; w < 6; ++w) {
    const int axis = w / 2;
    Vec3 x(1500.0, 1500.0, 1000.0);
    x[axis] = w % 2 == 0 ? -7.5 : upper[axis] + 7.5;
    Simulation sim(templates(),
                   assembly({{kOctagon40, Vec3(500.0, 500.0, 500.0)}, {kOctagon40, x}}),
                   withoutGravity(true));
    const std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
    ASSERT_TRUE(v.has_value()) << names[w];
    EXPECT_EQ(v->kind, GuardKind::LeftBox);
    EXPECT_EQ(v->step, 0);
    EXPECT_EQ(v->body1, 1);
    EXPECT_EQ(v->body2, -1);
    EXPECT_EQ(v->wall, w);
    EXPECT_EQ(v->value, 7.5);
    EXPECT_EQ(v->limit, 0.0);
    const std::string coordinate = std::string(1, "xyz"[axis]) + " = " +
                                   (w % 2 == 0  ? "-7.5"
                                    : axis == 2 ? "2007.5"
                                                : "3007.5");
    const std::string face = w % 2 == 0 ? "0" : axis == 2 ? "2000" : "3000";
    EXPECT_EQ(v->message, std::string("left the box: step 0: platelet 1: centroid 7.5 nm beyond "
                                      "wall ") +
                              names[w] + " (" + coordinate + " nm, inner face at " + face +
                              " nm, tolerance 0 nm)");
  }
}

// box_tolerance is exclusive too: 0.25 nm beyond the face passes with a tolerance of
// 0.25 nm and trips with one ulp less.
TEST(Guards, BoxToleranceIsExclusive) {
  Simulation sim(templates(), assembly({{kOctagon40, Vec3(3000.25, 1500.0, 1000.0)}}),
                 withoutGravity(true));
  GuardParams g;
  g.boxTolerance = 0.25;
  EXPECT_FALSE(checkGuards(sim, g).has_value());
  g.boxTolerance = std::nextafter(0.25, 1.0);
  EXPECT_FALSE(checkGuards(sim, g).has_value());
  g.boxTolerance = std::nextafter(0.25, 0.0);
  const std::optional<GuardViolation> v = checkGuards(sim, g);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::LeftBox);
  EXPECT_EQ(v->wall, 1);
  EXPECT_EQ(v->value, 0.25);
  EXPECT_EQ(v->limit, std::nextafter(0.25, 0.0));
}

// A platelet placed with its centroid 20 nm below the floor, stepped once. With the default
// fraction it is first a deep overlap with the floor (0.9 + 20 + 20 nm of a 40 nm platelet:
// any centroid outside the box is); with the overlap check relaxed it has left the box. With
// no neighbour its displacement cap is the free step (5 nm): it ends the step 15 nm below.
TEST(Guards, PlateletBelowTheFloorLeftTheBox) {
  Simulation sim(templates(), assembly({{kOctagon40, Vec3(1500.0, 1500.0, -20.0)}}),
                 withoutGravity(true));
  sim.step();
  const std::optional<GuardViolation> deep = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(deep.has_value());
  EXPECT_EQ(deep->kind, GuardKind::DeepOverlap);
  EXPECT_EQ(deep->wall, 4);
  EXPECT_NEAR(deep->value, 40.9, 1e-9);

  const std::optional<GuardViolation> v = checkGuards(sim, withFraction(100.0));
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::LeftBox);
  EXPECT_EQ(v->step, 1);
  EXPECT_EQ(v->body1, 0);
  EXPECT_EQ(v->wall, 4);
  const double z = sim.configuration().positions[0].z();
  EXPECT_NEAR(z, -15.0, 1e-9);
  EXPECT_EQ(v->value, -z);
  const std::string prefix = "left the box: step 1: platelet 0: centroid 15";
  EXPECT_EQ(v->message.substr(0, prefix.size()), prefix) << v->message;
  EXPECT_NE(v->message.find(" nm beyond wall zmin (z = -15"), std::string::npos) << v->message;
  EXPECT_TRUE(endsWith(v->message, " nm, inner face at 0 nm, tolerance 0 nm)")) << v->message;
}

// Without walls there is no box: nothing can leave it and there are no wall contacts.
TEST(Guards, NoWallsNoBoxChecks) {
  Simulation sim(templates(), assembly({{kOctagon40, Vec3(-1e5, 5e5, -3e4)}}),
                 withoutGravity(false));
  sim.step();
  EXPECT_FALSE(checkGuards(sim, GuardParams{}).has_value());
}

TEST(Guards, NaNVelocityNamesThePlatelet) {
  Simulation sim(templates(),
                 assembly({{kOctagon40, Vec3(500.0, 500.0, 500.0)},
                           {kOctagon40, Vec3(1500.0, 1500.0, 500.0)},
                           {kOctagon40, Vec3(2500.0, 2500.0, 500.0)}}),
                 withoutGravity(true));
  sim.step();
  EXPECT_FALSE(checkGuards(sim, GuardParams{}).has_value());
  sim.velocities()[1].y() = kNaN;
  const std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::NonFinite);
  EXPECT_EQ(v->step, 1);
  EXPECT_EQ(v->body1, 1);
  EXPECT_EQ(v->body2, -1);
  EXPECT_EQ(v->wall, -1);
  EXPECT_EQ(v->message, "non-finite: step 1: platelet 1: velocity = (0, nan, 0) nm/ns");

  // An infinite angular velocity of body 0 comes first (body order)...
  sim.angularVelocities()[0].x() = kInf;
  EXPECT_EQ(checkGuards(sim, GuardParams{})->message,
            "non-finite: step 1: platelet 0: angular velocity = (inf, 0, 0) rad/ns");
  // ... but within a body the velocity is checked before the angular velocity.
  sim.velocities()[0].z() = -kInf;
  EXPECT_EQ(checkGuards(sim, GuardParams{})->message,
            "non-finite: step 1: platelet 0: velocity = (0, 0, -inf) nm/ns");
}

TEST(Guards, NonFinitePositionAndOrientation) {
  Configuration c = assembly(
      {{kOctagon40, Vec3(500.0, 500.0, 500.0)}, {kOctagon40, Vec3(1500.0, 1500.0, 500.0)}});
  c.positions[1].x() = kNaN;
  c.orientations[0] = Quat(1.0, 0.0, kInf, 0.0);
  Simulation sim(templates(), c, withoutGravity(true));
  const std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::NonFinite);
  EXPECT_EQ(v->body1, 0);
  EXPECT_EQ(v->message,
            "non-finite: step 0: platelet 0: orientation (w, x, y, z) = (1, 0, inf, 0)");
}

// A NaN contact modulus makes K_n NaN, so the mechanical force of a pair in contact is NaN:
// the pair is named (both bodies), before the NaN state it leads to.
TEST(Guards, NonFinitePairForceNamesBothBodies) {
  SimulationParams params = withoutGravity(false);
  params.interaction.contactModulus = kNaN;
  std::vector<Placement> bodies = {{kOctagon40, Vec3(-3000.0, 0.0, 0.0)}};
  for (const Placement& p : stacked(0.0, 0.0, 0.0, kOctagon40, kOctagon40, 0.5))
    bodies.push_back(p);  // 0.4 nm inside d_m
  Simulation sim(templates(), assembly(bodies), params);
  sim.step();
  ASSERT_EQ(sim.pairResults().size(), 1u);
  EXPECT_EQ(sim.pairRecords()[0].body1, 1);
  EXPECT_EQ(sim.pairRecords()[0].body2, 2);
  EXPECT_TRUE(sim.pairResults()[0].contact);
  EXPECT_FALSE(sim.velocities()[1].allFinite());  // the NaN has reached the state
  const std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::NonFinite);
  EXPECT_EQ(v->step, 1);
  EXPECT_EQ(v->body1, 1);
  EXPECT_EQ(v->body2, 2);
  EXPECT_EQ(v->wall, -1);
  const std::string prefix = "non-finite: step 1: pair (1, 2): force on platelet 1 = (";
  EXPECT_EQ(v->message.substr(0, prefix.size()), prefix) << v->message;
  EXPECT_NE(v->message.find("nan"), std::string::npos) << v->message;
  EXPECT_TRUE(endsWith(v->message, ") pN")) << v->message;
}

// A NaN contact modulus makes the floor's K_n NaN: the wall contact force is named.
TEST(Guards, NonFiniteWallForceNamesTheWall) {
  SimulationParams params = withoutGravity(true);
  params.interaction.contactModulus = kNaN;
  Simulation sim(templates(),
                 assembly({{kOctagon40, Vec3(500.0, 500.0, 500.0)},
                           {kOctagon40, Vec3(1500.0, 1500.0, 20.0 + 0.9 - 1.0)}}),
                 params);
  sim.step();
  const std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::NonFinite);
  EXPECT_EQ(v->body1, 1);
  EXPECT_EQ(v->wall, 4);
  EXPECT_EQ(v->message,
            "non-finite: step 1: platelet 1 on wall zmin: contact force = (nan, nan, nan) pN");
}

// Several violations at once; the first in the documented order is reported: kind order
// (non-finite, deep overlap, left the box), then pairs in (i, j) order before wall contacts,
// then bodies in index order, whatever the magnitudes.
TEST(Guards, FirstViolationFollowsTheDocumentedOrder) {
  std::vector<Placement> bodies = stacked(800.0, 800.0, 1000.0, kOctagon40, kOctagon40, -19.5);
  for (const Placement& p : stacked(2000.0, 2000.0, 1000.0, kOctagon40, kOctagon40, -25.0))
    bodies.push_back(p);                                        // a deeper pair (2, 3)
  bodies.push_back({kOctagon40, Vec3(1500.0, 600.0, -10.0)});   // 4: below the floor
  bodies.push_back({kOctagon40, Vec3(1500.0, 2500.0, -15.0)});  // 5: further below
  Simulation sim(templates(), assembly(bodies), withoutGravity(true));
  sim.step();
  ASSERT_EQ(sim.pairResults().size(), 2u);

  std::optional<GuardViolation> v = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::DeepOverlap);
  EXPECT_EQ(v->body1, 0);  // pair (0, 1), though (2, 3) and the walls overlap more
  EXPECT_EQ(v->body2, 1);
  EXPECT_NEAR(v->value, 20.4, 1e-9);

  // Pair limit above both pairs (fraction 0.7 of 40 nm = 28 nm > 25.9): the walls' turn.
  v = checkGuards(sim, withFraction(0.7));
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::DeepOverlap);
  EXPECT_EQ(v->body1, 4);  // body 4 before body 5, though 5 is deeper
  EXPECT_EQ(v->wall, 4);

  v = checkGuards(sim, withFraction(100.0));
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::LeftBox);
  EXPECT_EQ(v->body1, 4);
  EXPECT_EQ(v->wall, 4);

  // A non-finite velocity comes before everything, and the lower body first.
  sim.velocities()[5].x() = kNaN;
  sim.angularVelocities()[3].z() = kNaN;
  v = checkGuards(sim, GuardParams{});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->kind, GuardKind::NonFinite);
  EXPECT_EQ(v->body1, 3);

  GuardParams off;
  off.enabled = false;
  EXPECT_FALSE(checkGuards(sim, off).has_value());
}

// Disabled guards pass every kind of violation.
TEST(Guards, DisabledPassesEverything) {
  Configuration c = assembly(stacked(1500.0, 1500.0, 1000.0, kOctagon40, kOctagon40, -19.5));
  c.positions.push_back(Vec3(1500.0, 1500.0, 3000.0));  // above the top wall
  c.templateIds.push_back(kOctagon40);
  c.orientations.push_back(Quat::Identity());
  Simulation sim(templates(), c, withoutGravity(true));
  sim.step();
  sim.velocities()[2].x() = kNaN;
  GuardParams off;
  off.enabled = false;
  EXPECT_FALSE(checkGuards(sim, off).has_value());
  EXPECT_TRUE(checkGuards(sim, GuardParams{}).has_value());
}

}  // namespace
}  // namespace claydem::engine
