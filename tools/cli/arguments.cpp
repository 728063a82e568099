#include "tools/cli/arguments.hpp"

#include <cstdio>
#include <exception>
#include <stdexcept>

#include "tools/cli/commands.hpp"

namespace claydem::cli {

std::optional<CommandLine> parseCommandLine(const std::vector<std::string>& args,
                                            const CommandSyntax& syntax, int& status) {
  CommandLine line;
  status = kExitBadInput;
  const char* command = syntax.command;
  const char* usage = syntax.usage;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::fputs(usage, stdout);
      status = kExitOk;
      return std::nullopt;
    }
    bool takesValue = a == "--out" || a == "--threads";
    for (std::string_view o : syntax.valueOptions) takesValue = takesValue || a == o;
    if (takesValue && i + 1 >= args.size()) {
      std::fprintf(stderr, "claydem %s: %s needs a value\n%s", command, a.c_str(), usage);
      return std::nullopt;
    }
    bool isFlag = false;
    for (std::string_view f : syntax.flags) isFlag = isFlag || a == f;
    if (a == "--out") {
      line.outDir = args[++i];
    } else if (a == "--threads") {
      const std::string& value = args[++i];
      try {
        size_t used = 0;
        line.threads = std::stoi(value, &used);
        if (used != value.size() || line.threads < 1) throw std::invalid_argument(value);
      } catch (const std::exception&) {
        std::fprintf(stderr, "claydem %s: --threads needs a positive integer, got '%s'\n", command,
                     value.c_str());
        return std::nullopt;
      }
    } else if (takesValue) {
      line.values[a] = args[++i];
    } else if (isFlag) {
      line.flags.insert(a);
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "claydem %s: unknown option '%s'\n%s", command, a.c_str(), usage);
      return std::nullopt;
    } else if (line.input.empty()) {
      line.input = a;
    } else {
      std::fprintf(stderr, "claydem %s: unexpected argument '%s'\n%s", command, a.c_str(), usage);
      return std::nullopt;
    }
  }
  if (line.input.empty() || (syntax.outRequired && line.outDir.empty())) {
    std::fputs(usage, stderr);
    return std::nullopt;
  }
  status = kExitOk;
  return line;
}

std::optional<CommandLine> parseCommandLine(const std::vector<std::string>& args,
                                            const char* command, const char* usage,
                                            std::initializer_list<std::string_view> flags,
                                            int& status) {
  return parseCommandLine(args, CommandSyntax{command, usage, flags, {}, true}, status);
}

}  // namespace claydem::cli
