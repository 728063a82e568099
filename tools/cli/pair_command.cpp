// `claydem pair PAIR.yaml --out DIR [--threads N]` (SPEC 12).
#include <omp.h>

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "engine/config/config_sections.hpp"
#include "engine/config/pair_config.hpp"
#include "engine/output/atomic_file.hpp"
#include "engine/pair_sweep.hpp"
#include "tools/cli/arguments.hpp"
#include "tools/cli/commands.hpp"

namespace claydem::cli {

namespace {

constexpr const char* kPairUsage = "usage: claydem pair PAIR.yaml --out DIR [--threads N]\n";

std::string resolvedPairYaml(const engine::PairSweepConfig& config) {
  YAML::Node root;
  root["source"] = config.sourceFile;
  root["medium"] = engine::describeMedium(config.medium);
  root["interaction"] = engine::describeInteraction(config.interaction);
  YAML::Emitter emitter;
  emitter << root;
  return std::string(emitter.c_str()) + "\n";
}

}  // namespace

int pairCommand(const std::vector<std::string>& args) {
  int status = kExitOk;
  const std::optional<CommandLine> line = parseCommandLine(args, "pair", kPairUsage, {}, status);
  if (!line) return status;
  const std::string& input = line->input;
  const std::string& outDir = line->outDir;
  const int threads = line->threads;

  engine::Diagnostics diagnostics(input);
  const auto config = engine::loadPairConfig(input, diagnostics);
  if (!config) {
    std::fputs(diagnostics.format().c_str(), stderr);
    return kExitBadInput;
  }
  if (threads > 0) omp_set_num_threads(threads);

  try {
    const auto rows = engine::runPairSweep(*config);
    engine::ensureDirectory(outDir);
    engine::writeFileAtomically(outDir + "/pair.csv", engine::pairSweepCsv(rows));
    engine::writeFileAtomically(outDir + "/pair_details.csv", engine::pairSweepDetailsCsv(rows));
    engine::writeFileAtomically(outDir + "/resolved.yaml", resolvedPairYaml(*config));
    std::printf("claydem pair: %zu rows -> %s/pair.csv\n", rows.size(), outDir.c_str());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", input.c_str(), e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "claydem pair: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace claydem::cli
