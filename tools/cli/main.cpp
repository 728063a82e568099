// claydem: discrete-element simulation of clay platelets (see README.md).
#include <cstdio>
#include <string>
#include <vector>

#include "tools/cli/commands.hpp"

namespace {

constexpr const char* kUsage =
    "usage: claydem <command> [options]\n"
    "\n"
    "commands:\n"
    "  pair PAIR.yaml --out DIR [--threads N]\n"
    "        sweep a two-platelet configuration over angle and gap; writes DIR/pair.csv\n"
    "        (forces and torques, SI), DIR/pair_details.csv (net distance, vdW scheme)\n"
    "        and DIR/resolved.yaml (every parameter with its unit)\n"
    "\n"
    "  run SCENARIO.yaml --out DIR [--threads N] [--force] [--quiet]\n"
    "        generate a cloud of platelets, let it settle under gravity, compress it\n"
    "        one-dimensionally; writes the observables, states and plots data to DIR,\n"
    "        with checkpoints (DIR/checkpoint.bin)\n"
    "  run --resume DIR [--checkpoint FILE] [--threads N] [--quiet]\n"
    "  run SCENARIO.yaml --out DIR --resume [--checkpoint FILE]\n"
    "        continue an interrupted run from its checkpoint (bit for bit)\n"
    "\n"
    "  status DIR\n"
    "        stage, load level, steps and checkpoints of a run folder\n"
    "\n"
    "  sweep SWEEP.yaml --out DIR [--jobs N] [--threads N] [--slurm] [--retry-failed]\n"
    "  sweep --status DIR\n"
    "        a base scenario with a grid or list of overrides: one run folder each, run\n"
    "        locally or as a Slurm job array; DIR/summary.csv gathers their numbers\n"
    "        (docs/sweeps.md)\n"
    "\n"
    "options:\n"
    "  -h, --help     show this help\n"
    "  --version      print the version\n"
    "\n"
    "Exit status: 0 success, 1 runtime failure, 2 bad input or refused run folder or\n"
    "checkpoint (nothing written), 3 a run guard tripped, 4 cannot write the run folder,\n"
    "130 interrupted by SIGINT/SIGTERM (checkpoint written; see docs/checkpoints.md).\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(kUsage, stderr);
    return claydem::cli::kExitBadInput;
  }
  const std::string command = args.front();
  if (command == "-h" || command == "--help" || command == "help") {
    std::fputs(kUsage, stdout);
    return claydem::cli::kExitOk;
  }
  if (command == "--version") {
    std::printf("claydem %s\n", CLAYDEM_VERSION);
    return claydem::cli::kExitOk;
  }
  args.erase(args.begin());
  if (command == "pair") return claydem::cli::pairCommand(args);
  if (command == "run") return claydem::cli::runCommand(args);
  if (command == "status") return claydem::cli::statusCommand(args);
  if (command == "sweep") return claydem::cli::sweepCommand(args);
  std::fprintf(stderr, "claydem: unknown command '%s'\n\n%s", command.c_str(), kUsage);
  return claydem::cli::kExitBadInput;
}
