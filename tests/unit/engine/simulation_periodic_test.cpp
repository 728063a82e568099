// Periodic lateral boundaries (box.lateral: periodic; engine/assembly/configuration.hpp,
// engine/core/simulation.*): x and y are periodic, the floor and the top wall stay.
//  - Box::minimumImage and Box::wrap against hand-computed values;
//  - a pair straddling the boundary gives the same forces and torques, to round-off, as the
//    same pair shifted inside the cell (across x, across y, across the corner; apart, and in
//    mechanical contact), and the same branch vector for the contact stress;
//  - the broad phase across the boundary: in free flight through the boundaries every pair
//    within the cut-off of any image is in the list and evaluated (brute force over all nine
//    lateral images), only one image of a pair is ever within reach, centroids stay in the
//    cell, and the run is bitwise the same on 1 and 2 threads and after a checkpoint restore;
//  - a cell narrower than the width rule is refused.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "engine/checkpoint/byte_stream.hpp"
#include "engine/core/simulation.hpp"
#include "geometry/prism_distance.hpp"
#include "geometry/templates.hpp"
#include "support/pair_list_checks.hpp"

namespace claydem::engine {
namespace {

const std::vector<geometry::Prism>& templates() {
  static const std::vector<geometry::Prism> t = geometry::paperTemplates();
  return t;
}

Box periodicBox(double lateral, double height) {
  Box box;
  box.lower = Vec3::Zero();
  box.upper = Vec3(lateral, lateral, height);
  box.periodic = true;
  return box;
}

TEST(PeriodicBox, MinimumImageAndWrap) {
  const Box box = periodicBox(3000.0, 500.0);
  EXPECT_EQ(box.minimumImage(Vec3(2900.0, -2000.0, 4000.0)), Vec3(-100.0, 1000.0, 4000.0));
  EXPECT_EQ(box.minimumImage(Vec3(100.0, -100.0, 0.0)), Vec3(100.0, -100.0, 0.0));
  EXPECT_EQ(box.minimumImage(Vec3(6100.0, 0.0, 0.0)), Vec3(100.0, 0.0, 0.0));
  Vec3 x(3000.0, -0.5, 700.0);
  EXPECT_TRUE(box.wrap(x));
  EXPECT_EQ(x, Vec3(0.0, 2999.5, 700.0)) << "the cell is [lower, upper); z is not periodic";
  Vec3 inside(10.0, 2999.0, -5.0);
  EXPECT_FALSE(box.wrap(inside));
  // Round-off: just below lower wraps to lower, never to upper.
  Vec3 tiny(-1e-300, 0.0, 0.0);
  EXPECT_TRUE(box.wrap(tiny));
  EXPECT_GE(tiny.x(), 0.0);
  EXPECT_LT(tiny.x(), 3000.0);
  Box walls = box;
  walls.periodic = false;
  EXPECT_EQ(walls.minimumImage(Vec3(2900.0, 0.0, 0.0)), Vec3(2900.0, 0.0, 0.0));
}

SimulationParams staticParams() {
  SimulationParams p;
  p.periodic = true;
  p.integrator.gravity = 0;  // the pair alone acts
  return p;
}

// Two octagons, body 2 flat, body 1 tilted by 3 degrees about y, body 1's lowest point
// `gap` above body 2's top face, 400 nm apart in x and 150 nm in y (overlapping in plan).
// `at` is body 1's centroid in x and y; body 2's is wrapped into the cell.
Configuration pairAt(const Vec2& at, double gap, const Box& box) {
  const geometry::Prism& prism = templates()[0];
  Configuration c;
  c.box = box;
  c.templateIds = {0, 0};
  const Quat tilt(Eigen::AngleAxisd(3.0 * std::numbers::pi / 180.0, Vec3::UnitY()));
  c.orientations = {tilt, Quat::Identity()};
  const double z2 = 0.5 * box.height();
  c.positions = {Vec3(at.x(), at.y(), z2 + 200.0), Vec3(at.x() + 400.0, at.y() + 150.0, z2)};
  // Lower body 1 until the gap is `gap`: the closest points are a vertex of body 1 over the
  // top face of body 2, so the distance falls one for one with the height.
  for (int k = 0; k < 3; ++k) {
    const geometry::ClosestPoints d =
        geometry::prismClosestPoints(prism, c.pose(0), prism, c.pose(1));
    c.positions[0].z() -= d.distance - gap;
  }
  for (Vec3& x : c.positions) box.wrap(x);
  return c;
}

TEST(SimulationPeriodic, AStraddlingPairGivesTheSameWrenchAsTheSamePairInside) {
  const double lateral = 3000.0;
  const Box box = periodicBox(lateral, 2000.0);
  const SimulationParams params = staticParams();
  // Body 1 near the x = L face (body 2's centroid lies across it), near y = L, and near the
  // corner; the reference pair sits in the middle of the cell.
  const std::vector<Vec2> straddling = {Vec2(lateral - 150.0, 1200.0), Vec2(1200.0, lateral - 60.0),
                                        Vec2(lateral - 150.0, lateral - 60.0)};
  for (const double gap : {3.0, 0.6}) {  // the double layer and van der Waals; then a contact
    Simulation inside(templates(), pairAt(Vec2(1200.0, 1200.0), gap, box), params);
    inside.step();
    ASSERT_EQ(inside.stats().evaluatedPairs, 1);
    const Vec3 f = inside.loads().force[0];
    ASSERT_GT(f.norm(), 1.0) << "the pair acts [pN]";
    EXPECT_EQ(inside.stats().contactPairs, gap < 0.9 ? 1 : 0);
    const double forceScale = f.norm();
    const double torqueScale = inside.loads().torque[0].norm() + forceScale * 500.0;
    for (const Vec2& at : straddling) {
      const Configuration start = pairAt(at, gap, box);
      const Vec3 raw = start.positions[1] - start.positions[0];
      ASSERT_GT(std::max(std::abs(raw.x()), std::abs(raw.y())), 0.5 * lateral)
          << "body 2's centroid lies across the boundary";
      Simulation across(templates(), start, params);
      across.step();
      ASSERT_EQ(across.stats().evaluatedPairs, 1) << "at " << at.transpose();
      EXPECT_EQ(across.stats().contactPairs, inside.stats().contactPairs);
      for (int b = 0; b < 2; ++b) {
        const std::size_t i = static_cast<std::size_t>(b);
        EXPECT_LT((across.loads().force[i] - inside.loads().force[i]).norm(), 1e-9 * forceScale)
            << "body " << b << " at " << at.transpose() << ", gap " << gap;
        EXPECT_LT((across.loads().torque[i] - inside.loads().torque[i]).norm(), 1e-9 * torqueScale)
            << "body " << b << " at " << at.transpose() << ", gap " << gap;
      }
      const std::vector<PairSample> a = across.pairSamples(), r = inside.pairSamples();
      ASSERT_EQ(a.size(), 1u);
      ASSERT_EQ(r.size(), 1u);
      EXPECT_LT((a[0].branch - r[0].branch).norm(), 1e-9) << "the branch across the boundary";
      EXPECT_LT((a[0].force1 - r[0].force1).norm(), 1e-9 * forceScale);
    }
  }
}

TEST(SimulationPeriodic, ACellNarrowerThanTheWidthRuleIsRefused) {
  const Box box = periodicBox(2000.0, 2000.0);  // the paper's templates need ~2.2 um
  EXPECT_THROW(Simulation(templates(), pairAt(Vec2(1000.0, 1000.0), 3.0, box), staticParams()),
               std::invalid_argument);
}

// 5 x 5 x 2 nearly flat platelets 600 nm apart in a 3000 nm cell (so the lattice tiles the
// period and neighbours overlap in plan across the boundaries too), in free flight with
// random velocities of up to 2 nm/ns per component: over the run platelets cross the cell's
// sides and pairs come within the cut-off and leave it, across the boundaries as inside.
Configuration lattice(std::vector<Vec3>& velocity, std::vector<Vec3>& spin) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration c;
  c.box = periodicBox(3000.0, 1000.0);
  const std::vector<geometry::Prism>& prisms = templates();
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 5; ++b) {
      for (int k = 0; k < 2; ++k) {
        Vec3 x;
        x.x() = 600.0 * a + 40.0 * u(rng) + 30.0;  // one draw per statement: a fixed order
        x.y() = 600.0 * b + 40.0 * u(rng) + 30.0;
        x.z() = 400.0 + 65.0 * k;
        c.box.wrap(x);
        testing_support::addFlyingPlatelet(c, static_cast<int>(c.size() % prisms.size()), x, rng,
                                           2.0, 0.5, velocity, spin);
      }
    }
  }
  return c;
}

SimulationParams flightParams() {
  SimulationParams p = testing_support::freeFlightParams();  // dt 0.1 ns: ~0.35 nm per step
  p.periodic = true;
  return p;
}

std::string savedState(const Simulation& sim) {
  checkpoint::ByteWriter out;
  sim.saveState(out);
  return out.take();
}

TEST(SimulationPeriodic, EveryPairNearAnyImageIsEvaluatedAndRunsAreReproducible) {
  std::vector<Vec3> velocity, spin;
  const Configuration start = lattice(velocity, spin);
  const SimulationParams params = flightParams();
  const auto launch = [&](Simulation& sim) {
    for (std::size_t i = 0; i < start.size(); ++i) {
      sim.velocities()[i] = velocity[i];
      sim.setAngularVelocity(i, spin[i]);
    }
  };
  omp_set_num_threads(2);
  Simulation sim(templates(), start, params);
  launch(sim);
  const std::vector<geometry::Prism>& prisms = templates();
  const Box& box = start.box;
  const double cutoff = params.interaction.cutoff;
  const double reach = 2.0 * 560.0 + cutoff;  // bounding spheres (R_b < 560 nm) within cut-off
  const std::size_t n = start.size();
  std::set<std::pair<int, int>> nearAcross;
  int nearPairSteps = 0, wraps = 0;
  constexpr int kSteps = 1000, kSaveAt = 400;
  std::string saved;
  for (int s = 0; s < kSteps; ++s) {
    if (s == kSaveAt) saved = savedState(sim);
    const Configuration before = sim.configuration();
    sim.step();
    const Configuration& after = sim.configuration();
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_GE(after.positions[i].x(), 0.0);
      ASSERT_LT(after.positions[i].x(), 3000.0);
      ASSERT_GE(after.positions[i].y(), 0.0);
      ASSERT_LT(after.positions[i].y(), 3000.0);
      const Vec3 moved = after.positions[i] - before.positions[i];
      if (std::max(std::abs(moved.x()), std::abs(moved.y())) > 1000.0) ++wraps;
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const Vec3 raw = before.positions[j] - before.positions[i];
        int near = 0;
        bool nearImageIsMinimum = false;
        for (int sx = -1; sx <= 1; ++sx) {
          for (int sy = -1; sy <= 1; ++sy) {
            const Vec3 shift(3000.0 * sx, 3000.0 * sy, 0.0);
            if ((raw + shift).norm() > reach) continue;
            Pose pose2 = before.pose(j);
            pose2.position += shift;
            const geometry::PrismGjkResult r = geometry::prismGjk(
                prisms[static_cast<std::size_t>(before.templateIds[i])], before.pose(i),
                prisms[static_cast<std::size_t>(before.templateIds[j])], pose2);
            if (r.status == geometry::PrismGjkStatus::kSeparated && r.points.distance >= cutoff)
              continue;
            ++near;
            nearImageIsMinimum = (raw + shift - box.minimumImage(raw)).norm() < 1e-6;
            if (sx != 0 || sy != 0) nearAcross.emplace(static_cast<int>(i), static_cast<int>(j));
          }
        }
        if (near == 0) continue;
        ASSERT_EQ(near, 1) << "step " << s << ": one image of (" << i << ", " << j << ")";
        ASSERT_TRUE(nearImageIsMinimum) << "the image within reach is the nearest one";
        ++nearPairSteps;
        ASSERT_TRUE(
            testing_support::listedAndEvaluated(sim, static_cast<int>(i), static_cast<int>(j)))
            << "step " << s;
      }
    }
  }
  // Not vacuous: platelets crossed the cell's sides, and pairs came near across them.
  EXPECT_GT(wraps, 5);
  EXPECT_GT(nearAcross.size(), 5u);
  EXPECT_GT(nearPairSteps, 2000);
  EXPECT_GT(sim.stageSeconds().rebuilds, 20);

  // The same run on one thread, and from the checkpoint at step 400 on one thread: bit for bit.
  omp_set_num_threads(1);
  Simulation serial(templates(), start, params);
  launch(serial);
  for (int s = 0; s < kSteps; ++s) serial.step();
  EXPECT_EQ(serial.configuration().positions, sim.configuration().positions);
  EXPECT_TRUE(savedState(serial) == savedState(sim)) << "1 and 2 threads differ";
  Simulation restored(templates(), Configuration{}, params);
  checkpoint::ByteReader in(saved, "checkpoint");
  restored.restoreState(in);
  in.expectEnd();
  for (int s = kSaveAt; s < kSteps; ++s) restored.step();
  EXPECT_EQ(restored.configuration().positions, sim.configuration().positions);
  EXPECT_TRUE(savedState(restored) == savedState(sim)) << "the restored run diverged";
}

}  // namespace
}  // namespace claydem::engine
