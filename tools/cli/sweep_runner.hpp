// Running the runs of a sweep as child processes (`claydem run`), locally with a limit on
// concurrent runs, or one at a time as a Slurm array task. Each attempt is recorded in
// DIR/tasks/RUN.json when it starts and when it ends, and its output appended to
// DIR/logs/RUN.log. SIGINT and SIGTERM are passed on to the runs, which write a checkpoint and
// exit with status 130; no new run is started after one.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/sweep/sweep_folder.hpp"

namespace claydem::cli {

// The path of the running claydem binary (for the runs and for job scripts).
std::string selfPath();

// Installs the handlers that forward SIGINT and SIGTERM to the running children.
void installSweepSignalHandlers();
bool sweepStopRequested();

// Runs `run` of the sweep in `folder` to its end (fresh, or resumed from its checkpoint) with
// `threads` OpenMP threads; returns claydem run's exit status (128 + signal if it was killed).
// `slot` (0 <= slot < kMaxSlots) holds the child's pid while it runs, for the signal handler.
inline constexpr int kMaxSlots = 4096;
int runOne(const engine::sweep::SweepFolder& folder, const std::string& run, int threads, int slot,
           bool quietLog);

// Runs `runs` with at most `jobs` at once; prints a line when each starts and ends, and calls
// `afterEach` (one call at a time) when one has ended, e.g. to rewrite summary.csv. Returns
// how many ended with a non-zero status other than 130.
int runLocally(const engine::sweep::SweepFolder& folder, const std::vector<std::string>& runs,
               int jobs, int threads, const std::function<void()>& afterEach = {});

// Runs a command (no shell) and captures its standard output; returns its exit status, or
// -1 if it could not be started (`output` then holds the reason).
int capture(const std::vector<std::string>& argv, std::string& output, std::string& errors);

}  // namespace claydem::cli
