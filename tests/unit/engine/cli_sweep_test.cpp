// `claydem sweep` end to end on this machine (issue 11): a two-run sweep of the checkpoint
// tests' 24-platelet scenario runs each run exactly as `claydem run` would, skips finished
// runs, is interrupted by SIGTERM (runs checkpoint, exit 130) and resumed to the same files as
// an uninterrupted sweep; a failing run is reported and left alone unless --retry-failed; bad
// input is refused with the sweep file's line and nothing written. The same sweep through a
// real Slurm is tests/sweep/test_sweep_slurm.sh.
#include <gtest/gtest.h>

#include "engine/sweep/sweep_folder.hpp"
#include "support/checkpoint/run_folder.hpp"

namespace claydem {
namespace {

using namespace testing_support;
namespace sw = engine::sweep;

fs::path writeSweep(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

std::string sweepText(const std::string& base, const std::string& extra = "") {
  return "base: " + base +
         "\n"
         "grid: {box.seed: [7, 9]}\n"
         "runs: [{sedimentation.max_steps: 8000}]\n"
         "summary: {stresses: [10 kPa]}\n"
         "local: {jobs: 2, threads: 1}\n" +
         extra;
}

std::vector<std::vector<std::string>> csvRows(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(slurp(file));
  std::string line;
  while (std::getline(in, line)) rows.push_back(splitCells(line));
  return rows;
}

std::string cell(const std::vector<std::vector<std::string>>& rows, std::size_t row,
                 const std::string& column) {
  for (std::size_t c = 0; c < rows.at(0).size(); ++c)
    if (rows[0][c] == column) return rows.at(row).at(c);
  ADD_FAILURE() << "no column " << column;
  return {};
}

TEST(CliSweep, LocalRunsSkipInterruptResumeAndSummary) {
  const fs::path dir = freshDir("sweep_local");
  const fs::path sweep = writeSweep(dir, "seeds.yaml", sweepText(kCheckpointFixtures + "run.yaml"));
  const fs::path ref = dir / "ref";
  ASSERT_EQ(runCli({"sweep", sweep.string(), "--out", ref.string()}, dir / "ref.log"), 0)
      << slurp(dir / "ref.log");
  const auto rows = csvRows(ref / "summary.csv");
  ASSERT_EQ(rows.size(), 3u) << slurp(ref / "summary.csv");
  EXPECT_EQ(cell(rows, 1, "run"), "max_steps-8000_seed-7");
  EXPECT_EQ(cell(rows, 2, "box.seed"), "9");
  EXPECT_EQ(cell(rows, 1, "state"), "finished");
  EXPECT_EQ(cell(rows, 2, "state"), "finished");
  EXPECT_EQ(cell(rows, 1, "levels"), "3");
  EXPECT_FALSE(cell(rows, 1, "e_10kPa").empty());
  EXPECT_NE(cell(rows, 1, "e_sedimentation"), cell(rows, 2, "e_sedimentation"));  // two seeds
  const std::string seed7 = "max_steps-8000_seed-7";
  const std::string summary7 = slurp(ref / "runs" / seed7 / "summary.json");
  EXPECT_NE(summary7.find("\"e_sedimentation\": " + cell(rows, 1, "e_sedimentation") + ","),
            std::string::npos);

  // The sweep's run is the run `claydem run` makes of the same input.
  const fs::path direct = dir / "direct";
  ASSERT_EQ(runCli({"run", (ref / "inputs" / (seed7 + ".yaml")).string(), "--out", direct.string(),
                    "--threads", "1", "--quiet"},
                   dir / "direct.log"),
            0);
  expectSameRun(direct, ref / "runs" / seed7);

  // Again: both finished, nothing run (the task records keep attempt 1).
  ASSERT_EQ(runCli({"sweep", sweep.string(), "--out", ref.string()}, dir / "again.log"), 0);
  EXPECT_NE(slurp(dir / "again.log").find("2 finished; 0 to run"), std::string::npos)
      << slurp(dir / "again.log");
  EXPECT_EQ(sw::readTaskRecord((ref / "tasks" / (seed7 + ".json")).string())->attempt, 1);

  // Interrupted: SIGTERM to the sweep reaches its run, which checkpoints and exits 130.
  const fs::path cut = dir / "cut";
  const pid_t pid =
      spawnCli({"sweep", sweep.string(), "--out", cut.string(), "--jobs", "1"}, dir / "cut.log");
  ASSERT_TRUE(waitForFile(pid, cut / "runs" / seed7 / "states" / "sedimentation_00000500.csv"));
  ::kill(pid, SIGTERM);
  ASSERT_EQ(waitFor(pid), 130) << slurp(dir / "cut.log");
  const auto record = sw::readTaskRecord((cut / "tasks" / (seed7 + ".json")).string());
  ASSERT_TRUE(record);
  EXPECT_EQ(record->state, "exited");
  EXPECT_EQ(record->exitStatus, 130);
  EXPECT_FALSE(fs::exists(cut / "tasks" / "max_steps-8000_seed-9.json"));  // never started
  ASSERT_EQ(runCli({"sweep", "--status", cut.string()}, dir / "status.log"), 0);
  const std::string status = slurp(dir / "status.log");
  EXPECT_NE(status.find(seed7 + "  interrupted"), std::string::npos) << status;
  EXPECT_NE(status.find("max_steps-8000_seed-9  pending"), std::string::npos) << status;
  EXPECT_EQ(cell(csvRows(cut / "summary.csv"), 1, "state"), "interrupted");

  // One run at a time: seed-9 starts only after seed-7 has ended and summary.csv was rewritten.
  const pid_t again =
      spawnCli({"sweep", sweep.string(), "--out", cut.string(), "--jobs", "1"}, dir / "resume.log");
  ASSERT_TRUE(waitForFile(again, cut / "tasks" / "max_steps-8000_seed-9.json"));
  EXPECT_EQ(cell(csvRows(cut / "summary.csv"), 1, "state"), "finished");
  ASSERT_EQ(waitFor(again), 0) << slurp(dir / "resume.log");
  const auto resumed = sw::readTaskRecord((cut / "tasks" / (seed7 + ".json")).string());
  EXPECT_EQ(resumed->attempt, 2);
  EXPECT_TRUE(resumed->resumed);
  EXPECT_EQ(resumed->exitStatus, 0);
  expectSameRun(ref / "runs" / seed7, cut / "runs" / seed7);
  expectSameRun(ref / "runs" / "max_steps-8000_seed-9", cut / "runs" / "max_steps-8000_seed-9");
  // Every attempt is in the run's log.
  const std::string log = slurp(cut / "logs" / (seed7 + ".log"));
  EXPECT_NE(log.find("attempt 1, fresh"), std::string::npos) << log;
  EXPECT_NE(log.find("attempt 2, resumed"), std::string::npos) << log;
  fs::remove_all(dir);
}

TEST(CliSweep, FailedRunsAreReportedAndRetriedOnlyWhenAsked) {
  const fs::path dir = freshDir("sweep_failed");
  // guard.yaml's overlap guard trips in sedimentation: claydem run exits 3.
  const fs::path sweep = writeSweep(dir, "guard.yaml",
                                    "base: " + kCheckpointFixtures +
                                        "guard.yaml\n"
                                        "grid: {box.seed: [7]}\n");
  const fs::path out = dir / "out";
  EXPECT_EQ(runCli({"sweep", sweep.string(), "--out", out.string()}, dir / "1.log"), 1);
  EXPECT_NE(slurp(dir / "1.log").find("seed-7 FAILED"), std::string::npos) << slurp(dir / "1.log");
  const auto rows = csvRows(out / "summary.csv");
  EXPECT_EQ(cell(rows, 1, "state"), "failed");
  EXPECT_EQ(cell(rows, 1, "exit_status"), "3");
  EXPECT_EQ(runCli({"sweep", sweep.string(), "--out", out.string()}, dir / "2.log"), 1);
  EXPECT_NE(slurp(dir / "2.log").find("1 failed (--retry-failed runs them); 0 to run"),
            std::string::npos)
      << slurp(dir / "2.log");
  EXPECT_EQ(sw::readTaskRecord((out / "tasks/seed-7.json").string())->attempt, 1);
  EXPECT_EQ(
      runCli({"sweep", sweep.string(), "--out", out.string(), "--retry-failed"}, dir / "3.log"), 1);
  EXPECT_EQ(sw::readTaskRecord((out / "tasks/seed-7.json").string())->attempt, 2);
  fs::remove_all(dir);
}

TEST(CliSweep, BadInputIsRefusedWithItsLineAndNothingWritten) {
  const fs::path dir = freshDir("sweep_bad");
  const std::string base = kCheckpointFixtures + "run.yaml";
  const fs::path bad = writeSweep(
      dir, "bad.yaml", "base: " + base + "\ngrid:\n  medium.concentration: [0.1, -1 mol/L]\n");
  const fs::path out = dir / "out";
  EXPECT_EQ(runCli({"sweep", bad.string(), "--out", out.string()}, dir / "bad.log"), 2);
  const std::string errors = slurp(dir / "bad.log");
  EXPECT_NE(errors.find("bad.yaml:3:"), std::string::npos) << errors;
  EXPECT_NE(errors.find("medium.concentration"), std::string::npos) << errors;
  EXPECT_FALSE(fs::exists(out));

  // A dry run lists the runs and writes nothing.
  const fs::path good = writeSweep(dir, "good.yaml", sweepText(base));
  EXPECT_EQ(runCli({"sweep", good.string(), "--out", out.string(), "--dry-run"}, dir / "dry.log"),
            0);
  EXPECT_NE(slurp(dir / "dry.log")
                .find("max_steps-8000_seed-9: sedimentation.max_steps=8000 "
                      "box.seed=9"),
            std::string::npos)
      << slurp(dir / "dry.log");
  EXPECT_FALSE(fs::exists(out));

  // A folder holding another sweep's runs with different inputs is refused.
  const fs::path first = writeSweep(dir, "first.yaml",
                                    "base: " + base +
                                        "\nname: same\ngrid: {box.seed: [7]}\n"
                                        "runs: [{sedimentation.max_steps: 10}]\n");
  ASSERT_EQ(runCli({"sweep", first.string(), "--out", out.string()}, dir / "first.log"), 0)
      << slurp(dir / "first.log");
  const auto before = rawFiles(out / "inputs");
  // An input edited by hand (or a changed base) no longer matches the sweep: refused.
  std::string text = slurp(out / "inputs" / "max_steps-10_seed-7.yaml");
  std::ofstream(out / "inputs" / "max_steps-10_seed-7.yaml") << text << "# edited\n";
  EXPECT_EQ(runCli({"sweep", first.string(), "--out", out.string()}, dir / "edited.log"), 2);
  EXPECT_NE(slurp(dir / "edited.log").find("differs"), std::string::npos)
      << slurp(dir / "edited.log");
  std::ofstream(out / "inputs" / "max_steps-10_seed-7.yaml") << text;
  EXPECT_EQ(rawFiles(out / "inputs"), before);

  // Usage errors and folders that are not sweeps.
  EXPECT_EQ(runCli({"sweep", "--status", dir.string()}, dir / "s.log"), 2);
  EXPECT_NE(slurp(dir / "s.log").find("not a sweep plan"), std::string::npos)
      << slurp(dir / "s.log");
  EXPECT_EQ(runCli({"sweep", "--task", out.string(), "nosuch"}, dir / "t.log"), 2);
  EXPECT_NE(slurp(dir / "t.log").find("has no run 'nosuch'"), std::string::npos);
  EXPECT_EQ(runCli({"sweep", good.string(), "--out", out.string(), "--slurm", "--jobs", "2"},
                   dir / "u.log"),
            2);
  EXPECT_EQ(runCli({"sweep", good.string(), "--out", out.string(), "--bogus"}, dir / "v.log"), 2);
  EXPECT_EQ(runCli({"sweep", good.string()}, dir / "w.log"), 2);
  fs::remove_all(dir);
}

// The sweeps shipped in scenarios/sweeps expand and check (a dry run writes nothing).
TEST(CliSweep, ShippedSweepsAreValid) {
  const fs::path dir = freshDir("sweep_shipped");
  fs::create_directories(dir);
  const auto sweeps = filesIn(fs::path(CLAYDEM_SOURCE_DIR) / "scenarios/sweeps", ".yaml");
  ASSERT_GE(sweeps.size(), 2u);
  for (const fs::path& sweep : sweeps) {
    EXPECT_EQ(runCli({"sweep", sweep.string(), "--out", (dir / "out").string(), "--dry-run"},
                     dir / "dry.log"),
              0)
        << sweep << "\n"
        << slurp(dir / "dry.log");
    EXPECT_EQ(
        runCli({"sweep", sweep.string(), "--out", (dir / "out").string(), "--slurm", "--dry-run"},
               dir / "dry.log"),
        0);
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace claydem
