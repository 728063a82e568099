// Cost of one engine step on settled assemblies (issues 3 and 12): time per step and per
// interacting pair per step, for 500 to 128,000 platelets on 1 and 2 threads, with the heap
// each platelet takes and the share of each stage of the step (Simulation::stageSeconds: the
// serial fraction). Targets (issue 12): the settled 500-platelet step in at most 1 ms on 2
// threads and 2 us per interacting pair on one; the cost per platelet at 32k and 128k within
// 1.2x of that at 500; at most 4 KiB per platelet. Google Benchmark; never run by ctest.
//
// The assembly is a state file (SPEC 12) of a settled paper run: $CLAYDEM_BENCH_STATE, else
// scenarios/bench/settled-500.csv in the source tree; or any bed, with its own templates and
// physics, given by a scenario file $CLAYDEM_BENCH_SCENARIO (scenarios/bench/
// octagon-mechanical.yaml with the state octagon-mechanical-500.csv: the mechanical-only
// bed). Larger assemblies tile it laterally, 2x2 to 16x16: copies shifted by the box's
// lateral size, the box extended to hold them, the template ids kept. Every copy lies inside
// its own original walls, so copies cannot overlap; across the former inner walls they now
// interact with each other instead of with a wall.
//
// Each tile count's Simulation (paper Table 1 at 0.16 mol/L, quasi-static) is built once and
// warmed up by kWarmUpSteps steps (pair lists built, GJK caches warm), and its state is then
// saved (Simulation::saveState, the checkpoints' exact bits). Every run, 1 or 2 threads and
// every repetition, restores that state and times the same fixed number of steps from it
// (stepsTimed): the same work whatever the thread count (a step's result does not depend on
// it, SPEC 10). A "settled" bed still moves: timing for a fixed time from a shared, evolving
// simulation measured the 2-thread runs on a later, more relaxed bed (2026-12-25: 330
// contact pairs against 520 for the 1-thread runs before them). Each run first takes
// kRewarmSteps untimed steps at its own thread count (OpenMP's thread team).
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/checkpoint/byte_stream.hpp"
#include "engine/config/scenario_config.hpp"
#include "engine/core/simulation.hpp"
#include "engine/output/state_files.hpp"
#include "engine/protocol/generation.hpp"
#include "engine/protocol/run_protocol.hpp"
#include "geometry/templates.hpp"
#include "physics/medium.hpp"

#ifndef CLAYDEM_SOURCE_DIR
#define CLAYDEM_SOURCE_DIR "."
#endif

namespace claydem {
namespace {

constexpr int kWarmUpSteps = 30;
constexpr int kRewarmSteps = 2;

// Steps timed per run: about a second on one thread of the 2-core AMD EPYC, at least three.
int stepsTimed(int tiles) { return std::max(3, 240 / (tiles * tiles)); }

std::string statePath() {
  const char* env = std::getenv("CLAYDEM_BENCH_STATE");
  if (env != nullptr && *env != '\0') return env;
  return std::string(CLAYDEM_SOURCE_DIR) + "/scenarios/bench/settled-500.csv";
}

// The bed: its templates, its settled state and the Simulation's parameters. With
// $CLAYDEM_BENCH_SCENARIO, a scenario file giving the templates (e.g. custom ones) and the
// medium, interaction and integrator (a mechanical-only bed is `interaction.dlvo_scale: 0`),
// and the state of its box.initial_state, else of $CLAYDEM_BENCH_STATE; otherwise the paper bed
// (statePath) with paper Table 1.
struct Bed {
  std::vector<geometry::Prism> templates;
  engine::Configuration state;
  engine::SimulationParams params;
};

const Bed& bed() {
  static const Bed b = [] {
    Bed out;
    const char* scenario = std::getenv("CLAYDEM_BENCH_SCENARIO");
    if (scenario != nullptr && *scenario != '\0') {
      engine::Diagnostics diagnostics(scenario);
      const auto config = engine::loadScenarioConfig(scenario, diagnostics);
      if (!config) throw std::runtime_error("bench_engine: " + diagnostics.format());
      const char* given = std::getenv("CLAYDEM_BENCH_STATE");
      const std::string path = !config->box.initialState.empty() ? config->box.initialState
                               : given != nullptr                ? std::string(given)
                                                                 : std::string();
      if (path.empty())
        throw std::runtime_error(std::string("bench_engine: ") + scenario +
                                 " names no box.initial_state and CLAYDEM_BENCH_STATE is not set");
      Result<engine::Configuration> state = engine::readStateFile(path);
      if (!state) throw std::runtime_error("bench_engine: " + state.error());
      out.templates = engine::plateletTemplates(config->platelets);
      out.state = std::move(state).value();
      out.params = engine::simulationParams(*config);
      return out;
    }
    const std::string path = statePath();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("bench_engine: cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    Result<engine::Configuration> parsed = engine::parseStateCsv(text.str());
    if (!parsed) throw std::runtime_error("bench_engine: " + path + ": " + parsed.error());
    out.templates = geometry::paperTemplates();
    out.state = std::move(parsed).value();
    out.params.medium = physics::MediumParams::paperTable1(0.16);  // paper Table 1, quasi-static
    return out;
  }();
  return b;
}

// tiles x tiles lateral copies of `base`, shifted by the box's lateral size.
engine::Configuration tiled(const engine::Configuration& base, int tiles) {
  const Vec3 size = base.box.size();
  engine::Configuration out;
  out.box = base.box;
  out.box.upper.x() = base.box.lower.x() + tiles * size.x();
  out.box.upper.y() = base.box.lower.y() + tiles * size.y();
  for (int a = 0; a < tiles; ++a) {
    for (int b = 0; b < tiles; ++b) {
      const Vec3 shift(a * size.x(), b * size.y(), 0.0);
      for (std::size_t i = 0; i < base.size(); ++i) {
        out.templateIds.push_back(base.templateIds[i]);
        out.positions.push_back(base.positions[i] + shift);
        out.orientations.push_back(base.orientations[i]);
      }
    }
  }
  return out;
}

// Bytes of heap in use (glibc's allocator: small blocks and mmap'd ones).
double heapBytes() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks) + static_cast<double>(info.hblkhd);
}

struct WarmSimulation {
  std::unique_ptr<engine::Simulation> sim;
  std::string warmState;       // saveState() after the warm-up: where every run starts
  double heapPerPlatelet = 0;  // heap grown by building it and its warm-up, per platelet [B]
};

WarmSimulation& warmSimulation(int tiles) {
  static std::map<int, WarmSimulation> cache;
  WarmSimulation& warm = cache[tiles];
  if (!warm.sim) {
    bed();  // the shared bed is not counted
    const double before = heapBytes();
    warm.sim = std::make_unique<engine::Simulation>(bed().templates, tiled(bed().state, tiles),
                                                    bed().params);
    for (int s = 0; s < kWarmUpSteps; ++s) warm.sim->step(0.0);
    warm.heapPerPlatelet =
        (heapBytes() - before) / static_cast<double>(warm.sim->configuration().size());
    engine::checkpoint::ByteWriter out;
    warm.sim->saveState(out);
    warm.warmState = out.take();
  }
  return warm;
}

void BM_EngineStep(benchmark::State& state) {
  const int tiles = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  WarmSimulation* warm = nullptr;
  try {
    warm = &warmSimulation(tiles);
  } catch (const std::exception& err) {
    state.SkipWithError(err.what());
    return;
  }
  engine::Simulation& sim = *warm->sim;
  try {
    engine::checkpoint::ByteReader in(warm->warmState, "the benchmark's warm state");
    sim.restoreState(in);
  } catch (const std::exception& err) {
    state.SkipWithError(err.what());
    return;
  }
  for (int s = 0; s < kRewarmSteps; ++s) sim.step(0.0);
  sim.resetStageSeconds();

  using Clock = std::chrono::steady_clock;
  double interacting = 0, evaluated = 0, candidate = 0, contact = 0, rebuilds = 0, moved = 0;
  std::vector<double> stepSeconds;
  stepSeconds.reserve(static_cast<std::size_t>(state.max_iterations));
  const Clock::time_point start = Clock::now();
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    sim.step(0.0);
    stepSeconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    const engine::StepStats& st = sim.stats();
    interacting += st.interactingPairs;
    evaluated += st.evaluatedPairs;
    candidate += st.candidatePairs;
    contact += st.contactPairs;
    rebuilds += st.rebuilt ? 1 : 0;
    moved = std::max(moved, st.maxDisplacement);
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  // The median step: robust against the other processes of a shared machine, and it leaves
  // out the occasional step that rebuilds the pair lists.
  const auto middle = stepSeconds.begin() + static_cast<std::ptrdiff_t>(stepSeconds.size() / 2);
  std::nth_element(stepSeconds.begin(), middle, stepSeconds.end());
  const double medianStep = stepSeconds.empty() ? 0 : *middle;

  const double steps = static_cast<double>(state.iterations());
  const double n = static_cast<double>(sim.configuration().size());
  state.counters["platelets"] = n;
  state.counters["threads"] = threads;
  state.counters["interacting_pairs"] = interacting / steps;
  state.counters["evaluated_pairs"] = evaluated / steps;
  state.counters["candidate_pairs"] = candidate / steps;
  state.counters["contact_pairs"] = contact / steps;
  state.counters["rebuild_fraction"] = rebuilds / steps;
  state.counters["max_displacement_nm"] = moved;  // largest body displacement in one step
  state.counters["median_step_ms"] = 1e3 * medianStep;
  state.counters["us_per_interacting_pair"] = interacting > 0 ? 1e6 * seconds / interacting : 0;
  state.counters["ns_per_platelet"] = 1e9 * seconds / (steps * n);
  state.counters["heap_bytes_per_platelet"] = warm->heapPerPlatelet;
  // Where the step's time went (Simulation::stageSeconds), as fractions of it.
  const engine::StageSeconds& t = sim.stageSeconds();
  const double total = t.total() > 0 ? t.total() : 1.0;
  state.counters["boxes_share"] = t.boxes / total;
  state.counters["rebuild_share"] = t.rebuild / total;
  state.counters["lists_share"] = t.lists / total;
  state.counters["serial_share"] = t.serial() / total;
  state.counters["refits_per_step"] =
      t.steps > 0 ? static_cast<double>(t.refits) / static_cast<double>(t.steps) : 0.0;
  state.counters["pairs_share"] = t.pairs / total;
  state.counters["loads_share"] = t.loads / total;
  state.counters["motion_share"] = t.motion / total;
  state.counters["statistics_share"] = t.statistics / total;
  state.SetLabel(std::to_string(static_cast<int>(n)) + " platelets, " + std::to_string(threads) +
                 (threads == 1 ? " thread" : " threads"));
}
// One family per tile count, for its own fixed number of steps (stepsTimed).
const bool kEngineStepRegistered = [] {
  for (const int tiles : {1, 2, 4, 8, 16}) {
    benchmark::RegisterBenchmark("BM_EngineStep", BM_EngineStep)
        ->ArgsProduct({{tiles}, {1, 2}})
        ->ArgNames({"tiles", "threads"})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(stepsTimed(tiles));
  }
  return true;
}();

// Generation of the initial cloud (engine/protocol/generation.hpp; paper 2.5): random
// sequential insertion of N platelets at e = 21 with the default 20 nm minimum gap. It was a
// timed unit test (< 5 s for 2000) until a loaded CI machine ran it in 6.4 s under ASan;
// speed targets live here (~0.05 s for 2000 in Release, 2026-12-17).
void BM_Generate(benchmark::State& state) {
  const std::vector<geometry::Prism> templates = geometry::paperTemplates();
  engine::GenerationParams params;
  params.count = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Result<engine::Configuration> config = engine::generateAssembly(templates, params);
    if (!config.ok()) {
      state.SkipWithError(config.error().c_str());
      return;
    }
    benchmark::DoNotOptimize(config.value().positions.data());
  }
  state.SetLabel(std::to_string(params.count) + " platelets");
}
BENCHMARK(BM_Generate)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace claydem

BENCHMARK_MAIN();
