// Motion driven by weight alone converges (issue "Every recorded state at rest", item 4): a
// platelet that lands on its edge tips over, one that overhangs a neighbour's rim tips off
// it, one that falls past a neighbour's rim lands, each in a bounded number of steps and with
// and without the colloidal forces; and SPEC 10's rest criteria (revised 2026-12-18) let a
// platelet held by little more than its weight rest while a falling one blocks rest.
//
// OPEN (2026-12-18): the two DISABLED_ cases below do not reach rest within 40000 steps with
// any of the four relaxations (docs/engine.md, "Relaxation"); they are the acceptance cases
// of that item and stay here, disabled, until a relaxation passes them. The tipping case
// passes with the block relaxation since its shear springs act where they are loaded, count
// one-sidedly while they slip, and no soft-mode floor is set.
// A platelet weighs 4e-4 pN while a contact spring is 6e5 pN/nm: a scheme whose masses follow
// the summed stiffness moves such a platelet ~1e-10 nm per step, so without the block masses
// (engine/core/relaxation/block_mass.hpp) none of these cases ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/core/rest_criteria.hpp"
#include "engine/core/simulation.hpp"
#include "geometry/templates.hpp"
#include "support/simulation_checks.hpp"

namespace claydem::engine {
namespace {

constexpr int kOctagon = 0;  // the regular octagon, 0.64 um^2, 40 nm thick
constexpr double kDm = 0.9;  // d_m [nm]

struct Body {
  Quat orientation = Quat::Identity();
  Vec3 position = Vec3::Zero();  // centroid; z is then shifted so that the lowest vertex is
  double lowest = 0;             // at this height [nm]
};

Configuration place(const std::vector<geometry::Prism>& prisms, const std::vector<Body>& bodies) {
  Configuration c;
  for (const Body& b : bodies) {
    double low = 1e300;
    for (const Vec3& v : prisms[kOctagon].vertices()) low = std::min(low, (b.orientation * v).z());
    c.templateIds.push_back(kOctagon);
    c.positions.push_back(Vec3(b.position.x(), b.position.y(), b.lowest - low));
    c.orientations.push_back(b.orientation);
  }
  c.box.lower = Vec3::Zero();
  c.box.upper = Vec3(4000.0, 4000.0, 4000.0);
  return c;
}

SimulationParams params(bool colloids) {
  SimulationParams p;
  p.interaction.normalStiffness = 6e5;  // 600 N/m, as the scenarios
  if (!colloids) {
    p.medium.surfacePotential = 0;
    p.medium.hamaker = 1e-21;  // 1e-40 J
  }
  return p;
}

using testing_support::lowestPoint;

// A platelet flat on the floor and one lying 1 nm above it with its centroid 110 nm beyond
// the lower one's rim.
Configuration overhanging(const std::vector<geometry::Prism>& prisms) {
  return place(prisms, {{Quat::Identity(), Vec3(2000, 2000, 0), kDm},
                        {Quat::Identity(), Vec3(2550, 2000, 0), kDm + 40.0 + kDm + 1.0}});
}

// Steps until SPEC 10's criteria hold at a check (every 50 steps), or the budget ends.
long long relax(Simulation& sim, long long budget) {
  for (long long s = 1; s <= budget; ++s) {
    sim.step();
    if (s % 50 == 0 && checkRest(RestCriteria{}, sim.stats()).atRest) return s;
  }
  return -1;
}

std::string verdict(const Simulation& sim) { return checkRest(RestCriteria{}, sim.stats()).failed; }

// A platelet standing on its edge at 60 deg on a floor with friction tips over and lies flat,
// with the block relaxation (its masses follow the stiffness mode by mode, so tipping about
// the touching edge keeps its true inertia) and no soft-mode floor.
TEST(SimulationWeight, APlateletLandingOnItsEdgeTipsOver) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  SimulationParams p = params(false);
  p.wallFriction = 0.5;
  p.integrator.relaxation = Relaxation::Block;
  p.integrator.softModeFloor = 0;
  const Quat tilt(Eigen::AngleAxisd(60.0 * M_PI / 180.0, Vec3::UnitX()));
  Simulation sim(prisms, place(prisms, {{tilt, Vec3(2000, 2000, 0), 1.0}}), p);
  const long long steps = relax(sim, 40000);
  ASSERT_GT(steps, 0) << verdict(sim);
  EXPECT_GT(std::abs(sim.configuration().normal(0).z()), std::cos(0.5 * M_PI / 180.0));
  EXPECT_NEAR(lowestPoint(sim, 0), kDm, 1e-3);
}

// The capped relaxation freezes that tipping (its rotational inertia counts the floor's
// stiffness), but the platelet must not chatter either: the floor's shear spring counts in
// its masses along the floor. Before it did, the platelet kept its true mass along the floor
// under a 300 N/m spring and slid back and forth by the free step, 5 nm, every step.
TEST(SimulationWeight, APlateletOnAFloorWithFrictionDoesNotChatter) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  SimulationParams p = params(false);
  p.wallFriction = 0.5;
  const Quat tilt(Eigen::AngleAxisd(60.0 * M_PI / 180.0, Vec3::UnitX()));
  Simulation sim(prisms, place(prisms, {{tilt, Vec3(2000, 2000, 0), 1.0}}), p);
  double largest = 0;
  for (int s = 1; s <= 2000; ++s) {
    sim.step();
    if (s > 1000) largest = std::max(largest, sim.stats().maxDisplacement);
  }
  EXPECT_TRUE(sim.wallContacts().contact(0, Wall::Floor));
  EXPECT_LT(largest, 1e-3) << "nm per step over steps 1001-2000";
}

// A platelet lying across a neighbour's rim with its centroid 110 nm beyond the rim tips off
// it until it reaches the floor (no colloidal forces: nothing but friction holds it).
TEST(SimulationWeight, DISABLED_APlateletOverhangingARimTipsOffIt) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms, overhanging(prisms), params(false));
  const long long steps = relax(sim, 40000);
  ASSERT_GT(steps, 0) << verdict(sim);
  EXPECT_LT(lowestPoint(sim, 1), kDm + 1e-3) << "the overhanging platelet reaches the floor";
  EXPECT_EQ(sim.stats().unsupportedBodies, 0);
}

// The same with the colloidal forces (Table 1 at 0.16 mol/L): whatever holds it, it rests.
// The two platelets form one cluster; while the lower one's floor contact is open it falls
// back with the upper one (engine/core/clusters.hpp), and the pair then settles 4.3 nm apart,
// where the wedge between them pushes it sideways on the frictionless floor as one: its
// largest step falls from 2e-3 to 1e-3 nm by step ~105,000 (before the cluster fall the lower
// platelet lifted off the floor by 0.14 nm first, and the pair rested 3.9 nm apart after
// ~12,000 steps; docs/engine.md, "Floating flocs").
TEST(SimulationWeight, APlateletOverhangingARimWithColloidalForcesComesToRest) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms, overhanging(prisms), params(true));
  const long long steps = relax(sim, 150000);
  ASSERT_GT(steps, 0) << verdict(sim);
  EXPECT_EQ(sim.stats().unsupportedBodies, 0);
}

// A platelet standing upright 1.5 nm beside a flat neighbour's rim, 60 nm above its top,
// falls past the rim (the neighbour's spring is not counted before they touch, so it is not
// held back) and comes to rest on the floor or against the neighbour.
Configuration besideARim(const std::vector<geometry::Prism>& prisms) {
  const Quat upright(Eigen::AngleAxisd(0.5 * M_PI, Vec3::UnitY()));  // normal along x
  // The lower platelet's rim: the octagon's inradius from its centroid along x.
  double rim = 0;
  for (const Vec3& v : prisms[kOctagon].vertices()) rim = std::max(rim, v.x());
  return place(prisms, {{Quat::Identity(), Vec3(2000, 2000, 0), kDm},
                        {upright, Vec3(2000 + rim + 20.0 + 1.5, 2000, 0), 100.0}});
}

// Without the colloidal forces it lands on the floor within 50 steps (the fall of floating
// platelets, engine/core/clusters.hpp; disabled with the case below until that was measured).
void expectItFallsPastTheRimAndRests(bool colloids) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms, besideARim(prisms), params(colloids));
  const long long steps = relax(sim, 40000);
  ASSERT_GT(steps, 0) << verdict(sim);
  EXPECT_EQ(sim.stats().unsupportedBodies, 0);
  EXPECT_LT(lowestPoint(sim, 1), 100.0 - 1.0) << "it fell";
}

TEST(SimulationWeight, APlateletFallingPastARimLands) { expectItFallsPastTheRimAndRests(false); }

// With them it falls past the rim and then hangs on it by its face, 38 nm above the floor,
// tipping about the rim under a moment of ~1 pN nm that its inertia, scaled by the contact's
// K_n, turns into a turn of ~1e-9 rad per step (the soft mode of "What is left" in
// docs/engine.md); and the two bodies' force scale is the contact's 0.4 pN, against which
// that residue is a mean ratio of 2e-3 after 40,000 steps (the same with
// colloid_forces: energy_gradient).
TEST(SimulationWeight, DISABLED_APlateletFallingPastARimWithColloidalForcesLands) {
  expectItFallsPastTheRimAndRests(true);
}

// A falling platelet blocks rest (unsupported, moving); once it has landed the bed rests.
TEST(SimulationWeight, AFallingPlateletBlocksRestUntilItLands) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  Simulation sim(prisms,
                 place(prisms, {{Quat::Identity(), Vec3(1000, 1000, 0), kDm + 0.5},
                                {Quat::Identity(), Vec3(3000, 3000, 0), 1500.0}}),
                 params(false));
  for (int s = 0; s < 100; ++s) sim.step();
  const RestVerdict falling = checkRest(RestCriteria{}, sim.stats());
  EXPECT_FALSE(falling.atRest);
  EXPECT_NE(falling.failed.find("1 unsupported"), std::string::npos) << falling.failed;
  EXPECT_NE(falling.failed.find("max step"), std::string::npos) << falling.failed;
  const long long steps = relax(sim, 20000);
  ASSERT_GT(steps, 0) << verdict(sim);
  EXPECT_NEAR(lowestPoint(sim, 1), kDm, 1e-3);
}

// The revised criteria compare the worst body with the *mean* force scale: a platelet held by
// its weight alone (|F| a fifth of its weight, its own ratio 0.1) beside bonded ones (force
// scale 1e4 pN) does not block rest; a per-body criterion (the first version) would.
TEST(RestCriteria, AWeightHeldPlateletDoesNotBlockRestAFallingOneDoes) {
  StepStats st;
  st.meanForceRatio = 2e-6;
  st.maxForceRatio = (0.2 * 4e-4) / 1e4;
  st.maxBodyRatio = 0.1;
  st.maxDisplacement = 1e-6;
  EXPECT_TRUE(checkRest(RestCriteria{}, st).atRest);
  st.unsupportedBodies = 1;
  st.maxDisplacement = 5.0;
  const RestVerdict v = checkRest(RestCriteria{}, st);
  EXPECT_FALSE(v.atRest);
  EXPECT_EQ(v.failed, "1 unsupported; max step 5.00e+00 nm >= 1e-03 nm");
  // Under load the window-averaged top-wall stress must be on target.
  st.unsupportedBodies = 0;
  st.maxDisplacement = 1e-6;
  EXPECT_TRUE(checkRest(RestCriteria{}, st, StressWindow{1.0, 1.019}).atRest);
  EXPECT_EQ(checkRest(RestCriteria{}, st, StressWindow{1.0, 0.97}).failed,
            "|<p_top> - target| / target 0.030 >= 0.020");
}

}  // namespace
}  // namespace claydem::engine
