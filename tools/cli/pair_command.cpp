// `claydem pair PAIR.yaml --out DIR [--threads N]` (SPEC 12).
#include <omp.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "engine/config/config_sections.hpp"
#include "engine/config/pair_config.hpp"
#include "engine/output/atomic_file.hpp"
#include "engine/pair_sweep.hpp"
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
  std::string input, outDir;
  int threads = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::fputs(kPairUsage, stdout);
      return kExitOk;
    }
    if ((a == "--out" || a == "--threads") && i + 1 >= args.size()) {
      std::fprintf(stderr, "claydem pair: %s needs a value\n%s", a.c_str(), kPairUsage);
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
        std::fprintf(stderr, "claydem pair: --threads needs a positive integer, got '%s'\n",
                     value.c_str());
        return kExitBadInput;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "claydem pair: unknown option '%s'\n%s", a.c_str(), kPairUsage);
      return kExitBadInput;
    } else if (input.empty()) {
      input = a;
    } else {
      std::fprintf(stderr, "claydem pair: unexpected argument '%s'\n%s", a.c_str(), kPairUsage);
      return kExitBadInput;
    }
  }
  if (input.empty() || outDir.empty()) {
    std::fputs(kPairUsage, stderr);
    return kExitBadInput;
  }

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
