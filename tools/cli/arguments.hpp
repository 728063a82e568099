// The command line shared by the subcommands: `INPUT --out DIR [--threads N]` plus a set of
// boolean flags. Usage errors are printed to stderr (help to stdout) here, once.
#pragma once

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace claydem::cli {

struct CommandLine {
  std::string input;
  std::string outDir;
  int threads = 0;              // 0: not given
  std::set<std::string> flags;  // the boolean flags that were given, e.g. "--force"
  bool has(std::string_view flag) const { return flags.count(std::string(flag)) > 0; }
};

// On -h/--help prints `usage` to stdout and sets `status` to kExitOk; on a usage error
// prints the reason and `usage` to stderr and sets `status` to kExitBadInput. Both return
// nullopt; otherwise the parsed line (input and --out both present).
std::optional<CommandLine> parseCommandLine(const std::vector<std::string>& args,
                                            const char* command, const char* usage,
                                            std::initializer_list<std::string_view> flags,
                                            int& status);

}  // namespace claydem::cli
