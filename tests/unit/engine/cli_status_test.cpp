// `claydem status DIR` (issue 4): the stage, load level, steps and checkpoints of an
// interrupted run, of a run with a corrupt checkpoint (exit 1) and of a finished run; exit
// 2 for a folder that is not a run folder.
#include <gtest/gtest.h>

#include "support/checkpoint/run_folder.hpp"

namespace claydem {
namespace {

using namespace testing_support;

std::string statusOf(const fs::path& dir, int& exitStatus) {
  const fs::path log = dir.string() + ".status.log";
  fs::remove(log);
  exitStatus = runCli({"status", dir.string()}, log);
  const std::string out = slurp(log);
  fs::remove(log);
  return out;
}

// One line "label   value" of the status output.
std::string lineOf(const std::string& out, const std::string& label) {
  const std::size_t at = out.find(label);
  if (at == std::string::npos) return "";
  std::string line = out.substr(at + label.size(), out.find('\n', at) - at - label.size());
  const std::size_t start = line.find_first_not_of(' ');
  return start == std::string::npos ? "" : line.substr(start);
}

TEST(CliStatus, InterruptedCorruptAndFinishedRuns) {
  const fs::path dir = freshDir("status_run");
  const fs::path log = dir.string() + ".log";
  const pid_t pid = spawnCli(
      {"run", kCheckpointFixtures + "run.yaml", "--out", dir.string(), "--threads", "1", "--quiet"},
      log);
  ASSERT_TRUE(waitForFile(pid, dir / "states/sedimentation_00000500.csv"));
  ::kill(pid, SIGTERM);
  ASSERT_EQ(waitFor(pid), 130);

  int status = -1;
  std::string out = statusOf(dir, status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(lineOf(out, "scenario:"), "checkpointed");
  EXPECT_EQ(lineOf(out, "finished:"), "no");
  EXPECT_EQ(lineOf(out, "stage:"), "sedimentation");
  const long long steps = std::stoll(lineOf(out, "steps:"));
  EXPECT_GE(steps, 500);
  EXPECT_LT(steps, 1500);
  EXPECT_EQ(
      lineOf(out, "load level:").rfind("-, step " + std::to_string(steps) + " of sedimentation", 0),
      0u)
      << out;
  const std::string last = lineOf(out, "last checkpoint:");
  EXPECT_EQ(last.rfind((dir / "checkpoint.bin").string() + ": valid, step " +
                           std::to_string(steps) + ", written 20",
                       0),
            0u)
      << out;
  EXPECT_NE(last.find("(interrupted)"), std::string::npos) << out;
  EXPECT_NE(lineOf(out, "previous checkpoint:").find(": valid, step "), std::string::npos);
  EXPECT_NE(out.find("resume with: claydem run --resume " + dir.string()), std::string::npos);

  // A corrupt latest checkpoint: INVALID, exit 1, and the way out.
  const fs::path latest = dir / "checkpoint.bin";
  const std::string good = slurp(latest);
  std::string bad = good;
  bad[bad.size() - 1] = static_cast<char>(bad.back() ^ 0x40);
  std::ofstream(latest, std::ios::binary) << bad;
  out = statusOf(dir, status);
  EXPECT_EQ(status, 1) << out;
  EXPECT_NE(lineOf(out, "last checkpoint:")
                .find("INVALID: " + latest.string() + ": payload checksum mismatch"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("--checkpoint " + (dir / "checkpoint.prev.bin").string()), std::string::npos);
  std::ofstream(latest, std::ios::binary) << good;

  // Finished.
  ASSERT_EQ(runCli({"run", "--resume", dir.string(), "--threads", "1", "--quiet"}, log), 0);
  out = statusOf(dir, status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(lineOf(out, "finished:"), "yes (summary.json)");
  EXPECT_EQ(lineOf(out, "stage:"), "finished");
  EXPECT_NE(lineOf(out, "last checkpoint:").find("(finished)"), std::string::npos) << out;
  EXPECT_EQ(out.find("resume with"), std::string::npos);
  fs::remove_all(dir);
  fs::remove(log);
}

TEST(CliStatus, NotARunFolder) {
  const fs::path dir = freshDir("status_empty");
  fs::create_directories(dir);
  int status = -1;
  std::string out = statusOf(dir, status);
  EXPECT_EQ(status, 2);
  EXPECT_NE(out.find("is not a run folder"), std::string::npos) << out;
  out = statusOf(dir / "missing", status);
  EXPECT_EQ(status, 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace claydem
