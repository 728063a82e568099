// `claydem run SCENARIO.yaml --out DIR [--threads N] [--force]` (SPEC 12).
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/config/scenario_config.hpp"
#include "engine/protocol/run_protocol.hpp"
#include "tools/cli/commands.hpp"

namespace claydem::cli {

namespace {

constexpr const char* kRunUsage =
    "usage: claydem run SCENARIO.yaml --out DIR [--threads N] [--force] [--quiet]\n";

}  // namespace

int runCommand(const std::vector<std::string>& args) {
  std::string input, outDir;
  int threads = 0;
  bool force = false, quiet = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::fputs(kRunUsage, stdout);
      return kExitOk;
    }
    if ((a == "--out" || a == "--threads") && i + 1 >= args.size()) {
      std::fprintf(stderr, "claydem run: %s needs a value\n%s", a.c_str(), kRunUsage);
      return kExitBadInput;
    }
    if (a == "--out") {
      outDir = args[++i];
    } else if (a == "--threads") {
      const std::string& value = args[++i];
      try {
        size_t used = 0;
        threads = std::stoi(value, &used);
        if (used != value.size() || threads < 1) throw std::invalid_argument(value);
      } catch (const std::exception&) {
        std::fprintf(stderr, "claydem run: --threads needs a positive integer, got '%s'\n",
                     value.c_str());
        return kExitBadInput;
      }
    } else if (a == "--force") {
      force = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--resume") {
      std::fputs("claydem run: --resume is not available yet (checkpoints come with issue 4)\n",
                 stderr);
      return kExitBadInput;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "claydem run: unknown option '%s'\n%s", a.c_str(), kRunUsage);
      return kExitBadInput;
    } else if (input.empty()) {
      input = a;
    } else {
      std::fprintf(stderr, "claydem run: unexpected argument '%s'\n%s", a.c_str(), kRunUsage);
      return kExitBadInput;
    }
  }
  if (input.empty() || outDir.empty()) {
    std::fputs(kRunUsage, stderr);
    return kExitBadInput;
  }

  engine::Diagnostics diagnostics(input);
  const auto config = engine::loadScenarioConfig(input, diagnostics);
  if (!config) {
    std::fputs(diagnostics.format().c_str(), stderr);
    return kExitBadInput;
  }
  // Never overwrite another run's results by accident.
  std::error_code ec;
  if (!force && (std::filesystem::exists(outDir + "/summary.json", ec) ||
                 std::filesystem::exists(outDir + "/resolved.yaml", ec))) {
    std::fprintf(stderr, "claydem run: %s already holds a run; use --force to overwrite it\n",
                 outDir.c_str());
    return kExitBadInput;
  }
  engine::RunOptions options;
  options.outDir = outDir;
  options.threads = threads;
  options.progress = !quiet && isatty(STDERR_FILENO);
  try {
    engine::runScenario(*config, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "claydem run: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace claydem::cli
