// The protocol of `claydem run` (paper 2.5; SPEC 10-12): generate the cloud, let it settle
// under gravity until at rest, then compress it one-dimensionally with the top wall
// (stress-controlled load steps, each relaxed to equilibrium, or strain-controlled), and
// record the observables of SPEC 11 along the way in the run folder of SPEC 12.
//
// Checkpoints, resume, signals and guards (issue 4; docs/checkpoints.md): the protocol is
// a state machine whose whole position (stage, load level, step within the level, counters,
// the recorder's rows, the accumulated wall-clock time) is saved with the simulation's
// state, so a run resumed from any checkpoint writes the same files, byte for byte, as an
// uninterrupted one (wall-clock columns apart).
#pragma once

#include <csignal>
#include <cstdint>
#include <string>

#include "engine/config/scenario_config.hpp"
#include "engine/core/simulation.hpp"

namespace claydem::engine {

struct RunOptions {
  std::string outDir;
  int threads = 0;        // 0: OpenMP's default
  bool progress = false;  // a live progress line (a terminal) instead of periodic log lines
  bool resume = false;    // continue from the run folder's checkpoint
  // resume: the checkpoint to read; empty: DIR/checkpoint.bin (docs/checkpoints.md).
  std::string checkpointFile;
  // Set (to non-zero) by a signal handler: the run finishes the current step, writes a
  // checkpoint and returns RunEnd::Interrupted. May be null.
  const volatile std::sig_atomic_t* stopRequested = nullptr;
};

enum class RunEnd {
  Finished,         // every stage done, summary.json written
  AlreadyFinished,  // resume of a finished run: nothing was done
  Interrupted,      // stopped on request after writing a checkpoint
  GuardViolation,   // a guard tripped; the last good state was written as the checkpoint
};

struct RunOutcome {
  RunEnd end = RunEnd::Finished;
  std::string message;      // Interrupted / GuardViolation: what happened and how to go on
  bool settled = false;     // sedimentation met its rest criteria
  int levelsConverged = 0;  // compression levels that met the equilibrium criteria
  int levels = 0;
  double voidRatioAfterSedimentation = 0;
};

// Runs (or resumes) the whole protocol. Throws checkpoint::CheckpointError when a resume is
// impossible (no, corrupt or foreign checkpoint; nothing is written then), OutputError when
// the run folder cannot be written, std::runtime_error on other failures (with the step and
// bodies concerned). Outputs are written atomically as they are produced, so an interrupted
// run keeps every finished record.
RunOutcome runScenario(const ScenarioConfig& config, const RunOptions& options);

// The Simulation's parameters of a scenario: medium, interaction, integrator, densities, wall
// friction (also the benchmark's, for a bed given by a scenario).
SimulationParams simulationParams(const ScenarioConfig& config);

// The fingerprint stored in every checkpoint: FNV-1a 64 of the resolved configuration
// (describeScenario) without the sections that cannot change the results (`checkpoint:`,
// `guards:`, `output.log_interval`). A resume with a different fingerprint is refused.
std::uint64_t scenarioFingerprint(const ScenarioConfig& config);

}  // namespace claydem::engine
