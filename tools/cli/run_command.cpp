// `claydem run SCENARIO.yaml --out DIR [--threads N] [--force]` (SPEC 12).
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/config/scenario_config.hpp"
#include "engine/protocol/run_protocol.hpp"
#include "tools/cli/arguments.hpp"
#include "tools/cli/commands.hpp"

namespace claydem::cli {

namespace {

constexpr const char* kRunUsage =
    "usage: claydem run SCENARIO.yaml --out DIR [--threads N] [--force] [--quiet]\n";

}  // namespace

int runCommand(const std::vector<std::string>& args) {
  int status = kExitOk;
  const std::optional<CommandLine> line =
      parseCommandLine(args, "run", kRunUsage, {"--force", "--quiet", "--resume"}, status);
  if (!line) return status;
  if (line->has("--resume")) {
    std::fputs("claydem run: --resume is not available yet (checkpoints come with issue 4)\n",
               stderr);
    return kExitBadInput;
  }
  const std::string& input = line->input;
  const std::string& outDir = line->outDir;
  const bool force = line->has("--force");
  const bool quiet = line->has("--quiet");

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
  options.threads = line->threads;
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
