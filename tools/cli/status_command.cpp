// `claydem status DIR` (issue 4, docs/checkpoints.md): what a run folder holds. Prints the
// scenario, whether the run finished (summary.json), its stage, load level and step from the
// newest valid checkpoint, and each checkpoint file with its step, the time it was written
// and whether it is valid (checksums and lengths, as a resume checks them). Reads only.
// Exit status: 0 (also for a finished run), 1 if the latest checkpoint is invalid, 2 if DIR
// is not a run folder.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/checkpoint/checkpoint.hpp"
#include "tools/cli/arguments.hpp"
#include "tools/cli/commands.hpp"

namespace claydem::cli {

namespace {

constexpr const char* kStatusUsage = "usage: claydem status DIR\n";

namespace fs = std::filesystem;
namespace ck = engine::checkpoint;

struct CheckpointStatus {
  std::string path;
  bool exists = false;
  std::optional<ck::CheckpointData> data;  // set when valid
  std::string error;
};

CheckpointStatus inspect(const std::string& path) {
  CheckpointStatus s;
  s.path = path;
  std::error_code ec;
  s.exists = fs::exists(path, ec);
  if (!s.exists) return s;
  try {
    s.data = ck::readCheckpoint(path);
  } catch (const ck::CheckpointError& e) {
    s.error = e.what();
  }
  return s;
}

std::string field(const ck::CheckpointData& d, const char* key) {
  return ck::metaValue(d.meta, key).value_or("?");
}

void printCheckpoint(const char* label, const CheckpointStatus& s) {
  if (!s.exists) {
    std::printf("%-20s %s: none\n", label, s.path.c_str());
    return;
  }
  if (s.data) {
    std::printf("%-20s %s: valid, step %s, written %s (%s)\n", label, s.path.c_str(),
                field(*s.data, "step").c_str(), field(*s.data, "written").c_str(),
                field(*s.data, "reason").c_str());
  } else {
    std::printf("%-20s %s: INVALID: %s\n", label, s.path.c_str(), s.error.c_str());
  }
}

// scenario.name from resolved.yaml, without a YAML parser: the line "  name: NAME" after
// "scenario:" (describeScenario writes it first).
std::string scenarioName(const std::string& dir) {
  std::FILE* f = std::fopen((dir + "/resolved.yaml").c_str(), "r");
  if (f == nullptr) return "?";
  char buffer[512];
  std::string name = "?";
  bool inScenario = false;
  while (std::fgets(buffer, sizeof buffer, f) != nullptr) {
    std::string line(buffer);
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (line == "scenario:") {
      inScenario = true;
    } else if (inScenario && line.rfind("  name: ", 0) == 0) {
      name = line.substr(8);
      break;
    } else if (!line.empty() && line[0] != ' ') {
      inScenario = false;
    }
  }
  std::fclose(f);
  return name;
}

}  // namespace

int statusCommand(const std::vector<std::string>& args) {
  int status = kExitOk;
  const std::optional<CommandLine> line =
      parseCommandLine(args, CommandSyntax{"status", kStatusUsage, {}, {}, false}, status);
  if (!line) return status;
  const std::string dir = line->input;
  std::error_code ec;
  const CheckpointStatus latest = inspect(dir + "/" + ck::kLatestName);
  const CheckpointStatus previous = inspect(dir + "/" + ck::kPreviousName);
  const bool resolved = fs::exists(dir + "/resolved.yaml", ec);
  if (!fs::is_directory(dir, ec) || (!resolved && !latest.exists && !previous.exists)) {
    std::fprintf(stderr,
                 "claydem status: %s is not a run folder (no resolved.yaml, no checkpoint)\n",
                 dir.c_str());
    return kExitBadInput;
  }
  const bool finished = fs::exists(dir + "/summary.json", ec);
  std::printf("%-20s %s\n", "run folder:", dir.c_str());
  std::printf("%-20s %s\n", "scenario:", scenarioName(dir).c_str());
  std::printf("%-20s %s\n", "finished:", finished ? "yes (summary.json)" : "no");
  const CheckpointStatus& newest = latest.data ? latest : previous;
  if (newest.data) {
    std::printf("%-20s %s\n", "stage:", field(*newest.data, "stage").c_str());
    std::printf("%-20s %s\n", "load level:", field(*newest.data, "level").c_str());
    std::printf("%-20s %s\n", "steps:", field(*newest.data, "step").c_str());
  } else {
    std::printf("%-20s %s\n", "stage:", "unknown (no valid checkpoint)");
  }
  printCheckpoint("last checkpoint:", latest);
  printCheckpoint("previous checkpoint:", previous);
  if (latest.exists && !latest.data) {
    if (previous.data) {
      std::printf("resume from the previous one with: claydem run --resume %s --checkpoint %s\n",
                  dir.c_str(), previous.path.c_str());
    }
    return kExitFailure;
  }
  if (!finished && (latest.data || previous.data))
    std::printf("resume with: claydem run --resume %s\n", dir.c_str());
  return kExitOk;
}

}  // namespace claydem::cli
