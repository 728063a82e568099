// Cost of one pair evaluation and of each kernel alone (issue: at most 2 us for a full
// near-pair evaluation on one core). Google Benchmark; never run by ctest.
//
// The pairs are two of the paper's templates (octagons of 0.64 um^2, 40 nm thick) at the
// DEM's Table 1 medium: a near face-to-face pair (theta = 3 deg, d_n = 2 nm), an exactly
// parallel one (d_n = 1.5 nm), an edge-to-face one (theta = 80 deg, cuboid scheme), a
// contact pair (parallel, d_n = 0.5 nm < d_m: the contact region and the normal force) and an
// overlapping contact pair (parallel, 5 nm deep, d_n = -5 nm: the penetration depth from the
// separating axes, as for a face-to-face van der Waals bond of ~3 µN at K_n = 600 N/m, the
// kind that is a third of the loaded paper bed's evaluated pairs).
#include <benchmark/benchmark.h>

#include "engine/pair_sweep.hpp"
#include "geometry/bands.hpp"
#include "geometry/bullet_hull.hpp"
#include "geometry/pair_frame.hpp"
#include "geometry/prism_distance.hpp"
#include "geometry/templates.hpp"
#include "physics/laws/double_layer.hpp"
#include "physics/laws/van_der_waals_cuboid.hpp"
#include "physics/laws/van_der_waals_midplane.hpp"
#include "physics/pair_interaction.hpp"
#include "physics/units.hpp"

namespace claydem {
namespace {

// The benchmark's pairs, by index (the `pair` argument): theta [deg], gap d_n [nm], label.
struct PairCase {
  double thetaDeg, gap;
  const char* label;
};
constexpr PairCase kPairs[] = {{3.0, 2.0, "theta 3 deg, 2 nm"},
                               {0.0, 1.5, "parallel, 1.5 nm"},
                               {80.0, 2.0, "theta 80 deg, 2 nm"},
                               {0.0, 0.5, "parallel, 0.5 nm (contact)"},
                               {0.0, -5.0, "parallel, 5 nm deep (overlapping contact)"}};

struct Scene {
  std::vector<geometry::Prism> templates = geometry::paperTemplates();
  const geometry::Prism& p1 = templates[3];
  const geometry::Prism& p2 = templates[6];
  geometry::ConvexHull h1{p1};
  geometry::ConvexHull h2{p2};
  physics::Medium medium{physics::MediumParams::paperTable1(0.16)};
  Pose pose1, pose2;

  explicit Scene(const PairCase& c) {
    pose1 = engine::platelet1Pose(p1, c.thetaDeg * units::kDegree, 0.3, Vec2(60, -40), c.gap);
    pose2 = engine::platelet2Pose(p2);
  }
};

Scene& scene(int which) {
  static Scene scenes[] = {Scene(kPairs[0]), Scene(kPairs[1]), Scene(kPairs[2]), Scene(kPairs[3]),
                           Scene(kPairs[4])};
  return scenes[which];
}

void setLabel(benchmark::State& state, int which) { state.SetLabel(kPairs[which].label); }

void BM_FullPairEvaluation(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  physics::InteractionParams params;
  params.integration =
      state.range(1) == 0 ? physics::Integration::Exact : physics::Integration::Bands;
  params.bands = 8;
  for (auto _ : state) {
    const geometry::ClosestPoints cp = geometry::prismClosestPoints(s.h1, s.pose1, s.h2, s.pose2);
    auto f = physics::evaluatePairStatic({&s.p1, s.pose1}, {&s.p2, s.pose2}, cp, s.medium, params);
    benchmark::DoNotOptimize(f);
  }
  setLabel(state, static_cast<int>(state.range(0)));
  state.counters["bands"] = static_cast<double>(state.range(1) == 0 ? 0 : 8);
}
BENCHMARK(BM_FullPairEvaluation)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})
    ->ArgNames({"pair", "bands8"});

// As in a time step of the engine: the pair's history keeps the previous step's closest
// features (PrismGjkCache), so the distance query is warm-started.
void BM_FullPairEvaluationWarm(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  physics::InteractionParams params;
  params.integration =
      state.range(1) == 0 ? physics::Integration::Exact : physics::Integration::Bands;
  geometry::PrismGjkCache cache;
  for (auto _ : state) {
    const geometry::ClosestPoints cp =
        geometry::prismClosestPoints(s.h1, s.pose1, s.h2, s.pose2, &cache);
    auto f = physics::evaluatePairStatic({&s.p1, s.pose1}, {&s.p2, s.pose2}, cp, s.medium, params);
    benchmark::DoNotOptimize(f);
  }
  setLabel(state, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_FullPairEvaluationWarm)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})
    ->ArgNames({"pair", "bands8"});

// The overlapping pair's depth alone: the separating axes (what prismClosestPoints uses) and
// Bullet's GJK/EPA (what it used before 2026-12-25).
void BM_OverlapSeparatingAxis(benchmark::State& state) {
  Scene& s = scene(4);
  for (auto _ : state) {
    benchmark::DoNotOptimize(geometry::prismSeparatingAxis(s.p1, s.pose1, s.p2, s.pose2));
  }
  setLabel(state, 4);
}
BENCHMARK(BM_OverlapSeparatingAxis);

void BM_OverlapBulletEpa(benchmark::State& state) {
  Scene& s = scene(4);
  for (auto _ : state)
    benchmark::DoNotOptimize(geometry::closestPoints(s.h1, s.pose1, s.h2, s.pose2));
  setLabel(state, 4);
}
BENCHMARK(BM_OverlapBulletEpa);

void BM_FullPairEvaluationBulletGjk(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  physics::InteractionParams params;
  for (auto _ : state) {
    const geometry::ClosestPoints cp = geometry::closestPoints(s.h1, s.pose1, s.h2, s.pose2);
    auto f = physics::evaluatePairStatic({&s.p1, s.pose1}, {&s.p2, s.pose2}, cp, s.medium, params);
    benchmark::DoNotOptimize(f);
  }
  setLabel(state, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_FullPairEvaluationBulletGjk)->Arg(0)->ArgName("pair");

void BM_DistanceBulletGjk(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(geometry::closestPoints(s.h1, s.pose1, s.h2, s.pose2));
  setLabel(state, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_DistanceBulletGjk)->DenseRange(0, 2)->ArgName("pair");

void BM_DistancePrismWarm(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  geometry::PrismGjkCache cache;
  for (auto _ : state) {
    benchmark::DoNotOptimize(geometry::prismClosestPoints(s.h1, s.pose1, s.h2, s.pose2, &cache));
  }
  setLabel(state, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_DistancePrismWarm)->DenseRange(0, 2)->ArgName("pair");

void BM_DistancePrism(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(geometry::prismClosestPoints(s.h1, s.pose1, s.h2, s.pose2));
  setLabel(state, static_cast<int>(state.range(0)));
}
BENCHMARK(BM_DistancePrism)->DenseRange(0, 2)->ArgName("pair");

void BM_FrameAndClip(benchmark::State& state) {
  Scene& s = scene(0);
  for (auto _ : state) {
    auto f = geometry::computePairFrame(s.p1, s.pose1, s.p2, s.pose2);
    auto pieces = geometry::chordPieces(f.overlap);
    benchmark::DoNotOptimize(pieces);
  }
}
BENCHMARK(BM_FrameAndClip);

template <int Kernel>
void BM_Kernel(benchmark::State& state) {
  Scene& s = scene(0);
  const auto frame = geometry::computePairFrame(s.p1, s.pose1, s.p2, s.pose2);
  const auto pieces = geometry::chordPieces(frame.overlap);
  const physics::DoubleLayerLadder dl(s.medium);
  const physics::VanDerWaalsSlabLadder vdw(s.medium.params().hamaker, s.p2.thickness());
  for (auto _ : state) {
    physics::Wrench w;
    if constexpr (Kernel == 0) w = physics::doubleLayerExact(frame, pieces, dl, 0);
    if constexpr (Kernel == 1) w = physics::doubleLayerBands(frame, pieces, 8, dl, 0);
    if constexpr (Kernel == 2)
      w = physics::vanDerWaalsExact(frame, pieces, vdw, s.p1.thickness(), 0);
    if constexpr (Kernel == 3)
      w = physics::vanDerWaalsBands(frame, pieces, 8, vdw, s.p1.thickness(), 0);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_Kernel<0>)->Name("BM_DoubleLayerExact");
BENCHMARK(BM_Kernel<1>)->Name("BM_DoubleLayerBands8");
BENCHMARK(BM_Kernel<2>)->Name("BM_VanDerWaalsExact");
BENCHMARK(BM_Kernel<3>)->Name("BM_VanDerWaalsBands8");

void BM_VanDerWaalsCuboid(benchmark::State& state) {
  Scene& s = scene(2);
  const physics::VanDerWaalsSlabLadder vdw(s.medium.params().hamaker, s.p2.thickness());
  physics::SlabPlane plane;
  plane.normal = Vec3::UnitZ();
  plane.offset = 0;
  plane.thickness = s.p2.thickness();
  for (auto _ : state)
    benchmark::DoNotOptimize(physics::vanDerWaalsCuboid(s.p1, s.pose1, plane, vdw, 0));
}
BENCHMARK(BM_VanDerWaalsCuboid);

void BM_ContactLaw(benchmark::State& state) {
  const physics::ContactParams params =
      physics::contactParamsFromModulus(10.0, 2.0, 90.0, 0.5, 0.15);
  physics::ContactHistory history;
  physics::ContactKinematics k;
  k.overlap = 0.1;
  k.normal = Vec3(0.1, 0.2, 1.0).normalized();
  k.shearIncrement = Vec3(1e-4, -2e-4, 0);
  k.rotationIncrement = Vec3(1e-6, 2e-6, 0);
  for (auto _ : state) benchmark::DoNotOptimize(physics::evaluateContact(params, k, history));
}
BENCHMARK(BM_ContactLaw);

}  // namespace
}  // namespace claydem

BENCHMARK_MAIN();
