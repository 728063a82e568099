// The broad phase with per-body refits (engine/core/simulation.*): a body's box is computed
// again only once some point of it has moved more than skin/2 since, and only its pairs are
// looked up again. Checked step by step on a lattice of platelets in free flight, against
// brute force: every pair within the cut-off at the start of a step is in that step's list
// and was evaluated, the list is strictly sorted, and the refits were incremental (not the
// whole assembly each time), so the check is not vacuous.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "engine/core/simulation.hpp"
#include "geometry/prism_distance.hpp"
#include "geometry/templates.hpp"
#include "support/pair_list_checks.hpp"

namespace claydem::engine {
namespace {

// 3 x 3 x 3 platelets, nearly flat, 600 nm apart laterally (the platelets are ~950 nm wide,
// so neighbours overlap in plan) and 25 nm apart vertically beyond their thickness, each
// with a random velocity of up to 1.5 nm/ns per component and a small spin: over the run
// pairs come within the 10 nm cut-off and leave it again.
Configuration lattice(const std::vector<geometry::Prism>& prisms, std::vector<Vec3>& velocity,
                      std::vector<Vec3>& spin) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration c;
  double thickness = 0;
  for (const geometry::Prism& p : prisms) thickness = std::max(thickness, p.thickness());
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      for (int k = 0; k < 3; ++k) {
        Vec3 x;
        x.x() = 600.0 * a + 40.0 * u(rng);  // one draw per statement: a fixed order
        x.y() = 600.0 * b + 40.0 * u(rng);
        x.z() = (thickness + 25.0) * k;
        testing_support::addFlyingPlatelet(c, static_cast<int>(c.size() % prisms.size()), x, rng,
                                           1.5, 1.5, velocity, spin);
      }
    }
  }
  return c;
}

TEST(SimulationBroadPhase, EveryPairWithinTheCutOffIsEvaluatedWithIncrementalRefits) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  std::vector<Vec3> velocity, spin;
  const Configuration start = lattice(prisms, velocity, spin);
  SimulationParams params = testing_support::freeFlightParams();  // ~0.3 nm per step
  params.walls = false;
  Simulation sim(prisms, start, params);
  for (std::size_t i = 0; i < start.size(); ++i) {
    sim.velocities()[i] = velocity[i];
    sim.setAngularVelocity(i, spin[i]);
  }
  const double cutoff = params.interaction.cutoff;
  const std::size_t n = start.size();
  std::set<std::pair<int, int>> everNear;
  int nearPairSteps = 0;
  constexpr int kSteps = 1500;
  for (int s = 0; s < kSteps; ++s) {
    const Configuration before = sim.configuration();
    sim.step();
    const std::vector<PairRecord>& pairs = sim.pairRecords();
    for (std::size_t k = 1; k < pairs.size(); ++k) {
      ASSERT_LT(std::make_pair(pairs[k - 1].body1, pairs[k - 1].body2),
                std::make_pair(pairs[k].body1, pairs[k].body2))
          << "step " << s << ": the pair list is strictly sorted";
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const geometry::PrismGjkResult r = geometry::prismGjk(
            prisms[static_cast<std::size_t>(before.templateIds[i])], before.pose(i),
            prisms[static_cast<std::size_t>(before.templateIds[j])], before.pose(j));
        const bool near =
            r.status != geometry::PrismGjkStatus::kSeparated || r.points.distance < cutoff;
        if (!near) continue;
        ++nearPairSteps;
        everNear.emplace(static_cast<int>(i), static_cast<int>(j));
        ASSERT_TRUE(
            testing_support::listedAndEvaluated(sim, static_cast<int>(i), static_cast<int>(j)))
            << "step " << s;
      }
    }
  }
  // Not vacuous: pairs did come near, bodies were refitted many times, and one at a time.
  const StageSeconds& t = sim.stageSeconds();
  EXPECT_GT(everNear.size(), 20u);
  EXPECT_GT(nearPairSteps, 2000);
  EXPECT_GT(t.rebuilds, 20);
  EXPECT_GT(t.refits, 3 * static_cast<long long>(n));
  EXPECT_LT(t.refits, t.rebuilds * static_cast<long long>(n) / 4)
      << "refits are per body, not of the whole assembly";
}

// The per-body CSR lists (built in one block of pairs per thread) against brute force, step by
// step as the list changes, and the same for 1 and 3 threads.
TEST(SimulationBroadPhase, EachBodysPairListIsItsPairsInIncreasingOrderForAnyThreadCount) {
  const std::vector<geometry::Prism> prisms = geometry::paperTemplates();
  std::vector<Vec3> velocity, spin;
  const Configuration start = lattice(prisms, velocity, spin);
  SimulationParams params = testing_support::freeFlightParams();
  params.walls = false;
  const int threadsBefore = omp_get_max_threads();
  std::vector<std::vector<int>> lists[2];
  int changes = 0;
  for (int run = 0; run < 2; ++run) {
    omp_set_num_threads(run == 0 ? 1 : 3);
    Simulation sim(prisms, start, params);
    for (std::size_t i = 0; i < start.size(); ++i) {
      sim.velocities()[i] = velocity[i];
      sim.setAngularVelocity(i, spin[i]);
    }
    std::size_t lastCount = 0;
    for (int s = 0; s < 300; ++s) {
      sim.step();
      const std::vector<PairRecord>& pairs = sim.pairRecords();
      if (run == 0 && pairs.size() != lastCount) ++changes;
      lastCount = pairs.size();
      std::vector<std::vector<int>> expected(start.size());
      for (std::size_t k = 0; k < pairs.size(); ++k) {
        expected[static_cast<std::size_t>(pairs[k].body1)].push_back(static_cast<int>(2 * k));
        expected[static_cast<std::size_t>(pairs[k].body2)].push_back(static_cast<int>(2 * k + 1));
      }
      const std::vector<int>& first = sim.bodyPairStart();
      ASSERT_EQ(first.size(), start.size() + 1);
      for (std::size_t i = 0; i < start.size(); ++i) {
        const std::vector<int> got(sim.bodyPairs().begin() + first[i],
                                   sim.bodyPairs().begin() + first[i + 1]);
        ASSERT_EQ(got, expected[i]) << "body " << i << ", step " << s;
      }
      if (s % 50 == 49) lists[run].push_back(sim.bodyPairs());
    }
  }
  omp_set_num_threads(threadsBefore);
  EXPECT_GT(changes, 5) << "the list changed as pairs came and went";
  EXPECT_EQ(lists[0], lists[1]);
}

}  // namespace
}  // namespace claydem::engine
