// The command line shared by the subcommands: `INPUT --out DIR [--threads N]` plus a set of
// boolean flags and options with a value. Usage errors are printed to stderr (help to
// stdout) here, once.
#pragma once

#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace claydem::cli {

struct CommandLine {
  std::string input;
  std::string outDir;
  int threads = 0;                            // 0: not given
  std::set<std::string> flags;                // the boolean flags that were given, e.g. "--force"
  std::map<std::string, std::string> values;  // options with a value, e.g. "--checkpoint"
  bool has(std::string_view flag) const { return flags.count(std::string(flag)) > 0; }
  std::string value(std::string_view option) const {
    const auto it = values.find(std::string(option));
    return it == values.end() ? std::string() : it->second;
  }
};

struct CommandSyntax {
  const char* command;                                        // "run", for messages
  const char* usage;                                          // printed on -h and on a usage error
  std::initializer_list<std::string_view> flags;              // boolean flags
  std::initializer_list<std::string_view> valueOptions = {};  // options taking a value
  bool outRequired = true;                                    // --out DIR must be given
};

// On -h/--help prints the usage to stdout and sets `status` to kExitOk; on a usage error
// prints the reason and the usage to stderr and sets `status` to kExitBadInput. Both return
// nullopt; otherwise the parsed line (the input present, and --out if required).
std::optional<CommandLine> parseCommandLine(const std::vector<std::string>& args,
                                            const CommandSyntax& syntax, int& status);

// The former signature: --out required, no value options.
std::optional<CommandLine> parseCommandLine(const std::vector<std::string>& args,
                                            const char* command, const char* usage,
                                            std::initializer_list<std::string_view> flags,
                                            int& status);

}  // namespace claydem::cli
