// The protocol of `claydem run` (paper 2.5; SPEC 10-12): generate the cloud, let it settle
// under gravity until at rest, then compress it one-dimensionally with the top wall
// (stress-controlled load steps, each relaxed to equilibrium, or strain-controlled), and
// record the observables of SPEC 11 along the way in the run folder of SPEC 12.
#pragma once

#include <string>

#include "engine/config/scenario_config.hpp"

namespace claydem::engine {

struct RunOptions {
  std::string outDir;
  int threads = 0;        // 0: OpenMP's default
  bool progress = false;  // a live progress line (a terminal) instead of periodic log lines
};

struct RunOutcome {
  bool settled = false;     // sedimentation met its rest criteria
  int levelsConverged = 0;  // compression levels that met the equilibrium criteria
  int levels = 0;
  double voidRatioAfterSedimentation = 0;
};

// Runs the whole protocol; throws std::runtime_error on a failure (with the step and bodies
// concerned). Outputs are written atomically as they are produced, so an interrupted run
// keeps every finished record.
RunOutcome runScenario(const ScenarioConfig& config, const RunOptions& options);

}  // namespace claydem::engine
