// `claydem run` (SPEC 12; issue 4, docs/checkpoints.md):
//   claydem run SCENARIO.yaml --out DIR [--threads N] [--force] [--quiet]
//   claydem run SCENARIO.yaml --out DIR --resume [--checkpoint FILE] [--threads N] [--quiet]
//   claydem run --resume DIR [--checkpoint FILE] [--threads N] [--quiet]
// The last form takes the scenario from DIR/resolved.yaml (written at the start of every run).
// SIGINT and SIGTERM only set a flag: the run finishes its step, writes a checkpoint and exits
// with status 130.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/checkpoint/byte_stream.hpp"
#include "engine/config/scenario_config.hpp"
#include "engine/output/atomic_file.hpp"
#include "engine/protocol/run_protocol.hpp"
#include "tools/cli/arguments.hpp"
#include "tools/cli/commands.hpp"

namespace claydem::cli {

namespace {

constexpr const char* kRunUsage =
    "usage: claydem run SCENARIO.yaml --out DIR [--threads N] [--force] [--quiet]\n"
    "       claydem run SCENARIO.yaml --out DIR --resume [--checkpoint FILE] [--threads N]\n"
    "       claydem run --resume DIR [--checkpoint FILE] [--threads N] [--quiet]\n";

volatile std::sig_atomic_t gStopRequested = 0;

extern "C" void requestStop(int) { gStopRequested = 1; }

// SA_RESTART: a write interrupted by the signal is restarted, so the flag is the only effect.
void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = requestStop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
  int status = kExitOk;
  const std::optional<CommandLine> line = parseCommandLine(
      args,
      CommandSyntax{"run", kRunUsage, {"--force", "--quiet", "--resume"}, {"--checkpoint"}, false},
      status);
  if (!line) return status;
  const bool resume = line->has("--resume");
  const bool force = line->has("--force");
  const bool quiet = line->has("--quiet");
  std::string input = line->input;
  std::string outDir = line->outDir;
  if (outDir.empty()) {
    if (!resume) {
      std::fputs(kRunUsage, stderr);
      return kExitBadInput;
    }
    // claydem run --resume DIR: the scenario is the run's own resolved.yaml.
    outDir = input;
    input = outDir + "/resolved.yaml";
  }
  if (resume && force) {
    std::fputs("claydem run: --resume continues a run and --force starts it again; give one\n",
               stderr);
    return kExitBadInput;
  }
  if (!line->value("--checkpoint").empty() && !resume) {
    std::fputs("claydem run: --checkpoint FILE needs --resume\n", stderr);
    return kExitBadInput;
  }
  std::error_code ec;
  if (resume && !std::filesystem::is_directory(outDir, ec)) {
    std::fprintf(stderr, "claydem run: %s is not a run folder: nothing to resume\n",
                 outDir.c_str());
    return kExitBadInput;
  }
  if (resume && !std::filesystem::exists(input, ec)) {
    std::fprintf(stderr, "claydem run: %s does not exist: %s is not a run folder\n", input.c_str(),
                 outDir.c_str());
    return kExitBadInput;
  }

  engine::Diagnostics diagnostics(input);
  const auto config = engine::loadScenarioConfig(input, diagnostics);
  if (!config) {
    std::fputs(diagnostics.format().c_str(), stderr);
    return kExitBadInput;
  }
  // Never overwrite another run's results by accident.
  if (!resume && !force) {
    for (const char* marker : {"summary.json", "resolved.yaml", "checkpoint.bin"}) {
      if (std::filesystem::exists(outDir + "/" + marker, ec)) {
        std::fprintf(stderr,
                     "claydem run: %s already holds a run (%s); use --resume to continue it or "
                     "--force to overwrite it\n",
                     outDir.c_str(), marker);
        return kExitBadInput;
      }
    }
  }
  engine::RunOptions options;
  options.outDir = outDir;
  options.threads = line->threads;
  options.progress = !quiet && isatty(STDERR_FILENO);
  options.resume = resume;
  options.checkpointFile = line->value("--checkpoint");
  options.stopRequested = &gStopRequested;
  installStopHandlers();
  try {
    const engine::RunOutcome outcome = engine::runScenario(*config, options);
    switch (outcome.end) {
      case engine::RunEnd::Finished:
        return kExitOk;
      case engine::RunEnd::AlreadyFinished:
        std::fprintf(stderr, "%s\n", outcome.message.c_str());
        return kExitOk;
      case engine::RunEnd::Interrupted:
        std::fprintf(stderr, "\nclaydem run: %s\n", outcome.message.c_str());
        return kExitInterrupted;
      case engine::RunEnd::GuardViolation:
        std::fprintf(stderr, "\nclaydem run: %s\n", outcome.message.c_str());
        return kExitGuard;
    }
  } catch (const engine::checkpoint::CheckpointError& e) {
    std::fprintf(stderr, "claydem run: %s\n", e.what());
    return kExitBadInput;
  } catch (const engine::OutputError& e) {
    std::fprintf(stderr, "\nclaydem run: %s\n", e.what());
    return kExitOutput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nclaydem run: %s\n", e.what());
    return kExitFailure;
  }
  return kExitFailure;
}

}  // namespace claydem::cli
