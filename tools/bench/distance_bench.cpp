// Closest-point queries between two platelets (SPEC 14): Bullet's btGjkPairDetector (through
// the checked adapter geometry/bullet_hull) against the prism-specialised GJK
// (geometry/prism_distance), cold and warm-started from the previous step's simplex cache.
//
// Scene: the paper's nine octagonal templates (0.64 um^2, 40 nm thick), 1024 random pairs
// at gaps uniform in 0.5-10 nm per configuration kind (tests/support/prism_reference.hpp,
// the same generator as the unit tests). One benchmark iteration is one query; the pair
// cycles through the set so that branch history and caches see a realistic mix.
//
// Medians: run with --benchmark_repetitions=N (the registered default is 9 repetitions,
// aggregates only), e.g.
//   bench_distance --benchmark_format=csv
#include <benchmark/benchmark.h>

#include <array>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/bullet_hull.hpp"
#include "geometry/prism_distance.hpp"
#include "geometry/templates.hpp"
#include "tests/support/prism_reference.hpp"

namespace {

using claydem::Vec3;
using namespace claydem::geometry;
using claydem::testing::PairKind;
using claydem::testing::RandomPair;

constexpr int kPairs = 1024;
constexpr int kKinds = 4;  // PairKind values; index kKinds = all kinds mixed

struct Scene {
  std::vector<Prism> prisms = paperTemplates();
  std::vector<ConvexHull> hulls;
  // Per kind (and mixed): the pairs, and a warm-start cache per pair: the closest
  // features found one DEM step earlier (prism 1 turned by 0.01 deg and moved 0.05 nm).
  std::array<std::vector<RandomPair>, kKinds + 1> pairs;
  std::array<std::vector<PrismGjkCache>, kKinds + 1> caches;

  Scene() {
    for (const Prism& p : prisms) hulls.emplace_back(p);
    const auto all = claydem::testing::randomNearPairs(prisms, kKinds * kPairs, 2024);
    pairs[kKinds] = all;
    for (const RandomPair& c : all) pairs[static_cast<int>(c.kind)].push_back(c);
    std::mt19937_64 rng(99);
    for (int k = 0; k <= kKinds; ++k) {
      for (const RandomPair& c : pairs[k]) {
        claydem::Pose before = c.pose1;
        before.orientation = (claydem::testing::axisAngle(claydem::testing::randomUnitVector(rng),
                                                          0.01 * std::numbers::pi / 180) *
                              c.pose1.orientation)
                                 .normalized();
        before.position += 0.05 * claydem::testing::randomUnitVector(rng);
        PrismGjkCache cache;
        prismGjk(prisms[c.prism1], before, prisms[c.prism2], c.pose2, &cache);
        caches[k].push_back(cache);
      }
    }
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_BulletGjk(benchmark::State& state) {
  const Scene& s = scene();
  const auto& pairs = s.pairs[state.range(0)];
  std::size_t k = 0;
  for (auto _ : state) {
    const RandomPair& c = pairs[k];
    ClosestPoints r = closestPoints(s.hulls[c.prism1], c.pose1, s.hulls[c.prism2], c.pose2);
    benchmark::DoNotOptimize(r);
    k = (k + 1) % pairs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PrismGjk(benchmark::State& state) {
  const Scene& s = scene();
  const auto& pairs = s.pairs[state.range(0)];
  std::size_t k = 0;
  for (auto _ : state) {
    const RandomPair& c = pairs[k];
    PrismGjkResult r = prismGjk(s.prisms[c.prism1], c.pose1, s.prisms[c.prism2], c.pose2);
    benchmark::DoNotOptimize(r);
    k = (k + 1) % pairs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PrismGjkWarm(benchmark::State& state) {
  const Scene& s = scene();
  const auto& pairs = s.pairs[state.range(0)];
  const auto& caches = s.caches[state.range(0)];
  std::size_t k = 0;
  for (auto _ : state) {
    const RandomPair& c = pairs[k];
    PrismGjkCache cache = caches[k];  // as read from the pair history
    PrismGjkResult r = prismGjk(s.prisms[c.prism1], c.pose1, s.prisms[c.prism2], c.pose2, &cache);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(cache);
    k = (k + 1) % pairs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

// Arguments: configuration kind 0 random orientations, 1 near-parallel (tilt <= 10 deg),
// 2 exactly parallel, 3 perpendicular, 4 all mixed.
void kinds(benchmark::internal::Benchmark* b) {
  b->ArgName("kind");
  for (int k = 0; k <= kKinds; ++k) b->Arg(k);
  b->Repetitions(9)->ReportAggregatesOnly(true);
}

BENCHMARK(BM_BulletGjk)->Apply(kinds);
BENCHMARK(BM_PrismGjk)->Apply(kinds);
BENCHMARK(BM_PrismGjkWarm)->Apply(kinds);

}  // namespace

BENCHMARK_MAIN();
