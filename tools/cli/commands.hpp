// Subcommands of the `claydem` command line. Each returns the process exit status:
// 0 success, 1 runtime failure, 2 bad input or usage (nothing written).
#pragma once

#include <string>
#include <vector>

namespace claydem::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

int pairCommand(const std::vector<std::string>& args);
int runCommand(const std::vector<std::string>& args);

}  // namespace claydem::cli
