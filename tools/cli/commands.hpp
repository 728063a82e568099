// Subcommands of the `claydem` command line. Each returns the process exit status
// (docs/checkpoints.md lists them with what to do next):
//   0 success (also: resuming a finished run)
//   1 runtime failure
//   2 bad input or usage, a refused run folder or checkpoint (nothing written)
//   3 a run guard tripped (the last good state is the checkpoint)
//   4 the run folder cannot be written (full disk, no permission; the message names the path)
//   130 interrupted by SIGINT or SIGTERM (a checkpoint was written; resume with --resume)
#pragma once

#include <string>
#include <vector>

namespace claydem::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitGuard = 3;
inline constexpr int kExitOutput = 4;
inline constexpr int kExitInterrupted = 130;

int pairCommand(const std::vector<std::string>& args);
int runCommand(const std::vector<std::string>& args);
int statusCommand(const std::vector<std::string>& args);
int sweepCommand(const std::vector<std::string>& args);

}  // namespace claydem::cli
