// Checkpoints and --resume end to end (issue 4, docs/checkpoints.md), on the 24-platelet
// run of tests/support/checkpoint/run.yaml (a checkpoint every 40 steps):
//  - kill test: the run is killed with SIGKILL at seeded random moments (during
//    sedimentation and during compression), resumed each time until it finishes, and every
//    output file equals the uninterrupted run's, byte for byte, with only the wall-clock
//    fields masked; resuming the finished run changes nothing;
//  - SIGTERM and SIGINT: the run writes a checkpoint, says how to resume, exits with 130;
//  - a corrupt or truncated checkpoint is refused (exit 2, nothing changed), and the
//    previous one, named in the message, resumes to the same results;
//  - a folder holding a run is refused without --resume/--force; a resume with another
//    scenario is refused;
//  - a full disk (RLIMIT_FSIZE) is reported at once with the path, exit 4, and no file is
//    replaced by a half-written one;
//  - a guard that trips stops the run with exit 3 after writing the last good checkpoint
//    (the in-memory snapshot), keeping the records written so far; relaxing the guard and
//    resuming gives the unguarded run's files.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "support/checkpoint/run_folder.hpp"

namespace claydem {
namespace {

using namespace testing_support;

const std::string kRun = kCheckpointFixtures + "run.yaml";

std::string stageOf(const fs::path& checkpoint) {
  // The meta text follows the 32-byte header: "stage: ..." on its own line.
  const std::string head = slurp(checkpoint).substr(0, 600);
  const std::size_t at = head.find("\nstage: ");
  if (at == std::string::npos) return "?";
  return head.substr(at + 8, head.find('\n', at + 8) - (at + 8));
}

class CliResume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = freshDir("resume_reference");
    const auto start = std::chrono::steady_clock::now();
    ASSERT_EQ(runCli({"run", kRun, "--out", reference_.string(), "--threads", "1", "--quiet"},
                     fs::temp_directory_path() / "claydem_resume_reference.log"),
              0);
    referenceSeconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  static void TearDownTestSuite() { fs::remove_all(reference_); }

  void SetUp() override {
    dir_ = freshDir(std::string("resume_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
    log_ = dir_.string() + ".log";
    fs::remove(log_);
  }
  void TearDown() override {
    if (!HasFailure()) {
      fs::remove_all(dir_);
      fs::remove(log_);
    } else {
      std::fprintf(stderr, "log of the failed test:\n%s\n", slurp(log_).c_str());
    }
  }
  std::vector<std::string> resumeArgs() const {
    return {"run", "--resume", dir_.string(), "--threads", "1", "--quiet"};
  }
  // A run interrupted by SIGTERM during sedimentation (after step 500).
  void interruptedRun() {
    const pid_t pid =
        spawnCli({"run", kRun, "--out", dir_.string(), "--threads", "1", "--quiet"}, log_);
    ASSERT_TRUE(waitForFile(pid, dir_ / "states/sedimentation_00000500.csv"));
    ::kill(pid, SIGTERM);
    ASSERT_EQ(waitFor(pid), 130);
  }

  static fs::path reference_;
  static double referenceSeconds_;  // wall time of the whole reference run
  fs::path dir_, log_;
};
fs::path CliResume::reference_;
double CliResume::referenceSeconds_ = 0;

TEST_F(CliResume, KilledAtRandomMomentsAndResumedGivesTheSameFiles) {
  std::mt19937 random(20261214);  // seeded: the same moments on every run of the test
  // "Any" moment: a fraction of the reference run's wall time, so that on a fast machine
  // as on a loaded one the kill falls inside the resumed run (which has at least two thirds
  // of the run left) rather than after its end (fixed delays of 50-400 ms outlasted the
  // whole 0.2 s run on a quiet machine).
  std::uniform_int_distribution<int> shortDelay(0, 30);
  std::uniform_real_distribution<double> anyFraction(0.05, 0.5);
  struct Kill {
    const char* waitFor;  // a file that must exist first ("" : none)
    bool compression;     // then wait until the checkpoint is in compression
    bool anyDelay;        // then a delay from anyDelay instead of shortDelay
    const char* stage;    // where the kill must land ("" : anywhere)
  };
  const Kill kills[] = {
      {"states/sedimentation_00000500.csv", false, false, "sedimentation"},
      {"", false, true, ""},
      // After the end-of-sedimentation checkpoint, within level 1 (300 steps).
      {"states/sedimentation.csv", true, false, "compression"},
      {"states/compression_01_10kPa.csv", false, false, ""},
  };
  bool first = true;
  int landed = 0;
  for (const Kill& k : kills) {
    const std::vector<std::string> args =
        first ? std::vector<std::string>{"run",       kRun, "--out",  dir_.string(),
                                         "--threads", "1",  "--quiet"}
              : resumeArgs();
    first = false;
    const pid_t pid = spawnCli(args, log_);
    if (*k.waitFor) {
      ASSERT_TRUE(waitForFile(pid, dir_ / k.waitFor)) << k.waitFor;
    }
    if (k.compression) {
      const auto start = std::chrono::steady_clock::now();
      while (stageOf(dir_ / "checkpoint.bin") != "compression" &&
             std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      }
    }
    if (k.anyDelay) {
      std::this_thread::sleep_for(
          std::chrono::duration<double>(anyFraction(random) * referenceSeconds_));
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(shortDelay(random)));
    }
    ::kill(pid, SIGKILL);
    const int status = waitFor(pid);
    if (status == 1000 + SIGKILL) {
      ++landed;
      if (*k.stage) {
        EXPECT_EQ(stageOf(dir_ / "checkpoint.bin"), k.stage) << k.waitFor;
      }
    } else {
      EXPECT_EQ(status, 0) << "the run ended before the kill, so it must have finished";
      EXPECT_FALSE(*k.stage) << "the kill after " << k.waitFor << " came too late";
    }
  }
  EXPECT_GE(landed, 3);
  ASSERT_EQ(runCli(resumeArgs(), log_), 0);
  EXPECT_NE(slurp(log_).find("resumed from " + dir_.string() + "/checkpoint.bin at step"),
            std::string::npos);
  expectSameRun(reference_, dir_);
  for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos)
        << entry.path() << ": a temporary file of a killed run was left";
  }

  // A finished run: resuming says so and changes nothing.
  const auto before = rawFiles(dir_);
  fs::remove(log_);
  EXPECT_EQ(runCli(resumeArgs(), log_), 0);
  EXPECT_NE(slurp(log_).find("has finished already"), std::string::npos) << slurp(log_);
  EXPECT_TRUE(rawFiles(dir_) == before);
}

TEST_F(CliResume, SigtermAndSigintWriteACheckpointAndExit130) {
  interruptedRun();
  const std::string log = slurp(log_);
  EXPECT_NE(log.find("interrupted at step"), std::string::npos) << log;
  EXPECT_NE(log.find("resume with: claydem run --resume " + dir_.string()), std::string::npos);
  EXPECT_EQ(stageOf(dir_ / "checkpoint.bin"), "sedimentation");
  EXPECT_FALSE(fs::exists(dir_ / "summary.json"));

  // Resumed, then interrupted again with SIGINT during compression.
  const pid_t pid = spawnCli(resumeArgs(), log_);
  ASSERT_TRUE(waitForFile(pid, dir_ / "states/compression_00_1kPa.csv"));
  ::kill(pid, SIGINT);
  const int status = waitFor(pid);
  if (status == 130) {
    EXPECT_EQ(stageOf(dir_ / "checkpoint.bin"), "compression");
  } else {
    EXPECT_EQ(status, 0) << "finished before the signal arrived";
  }
  ASSERT_EQ(runCli(resumeArgs(), log_), 0);
  expectSameRun(reference_, dir_);
}

TEST_F(CliResume, CorruptOrTruncatedCheckpointIsRefusedAndThePreviousOneResumes) {
  interruptedRun();
  const fs::path latest = dir_ / "checkpoint.bin";
  const fs::path previous = dir_ / "checkpoint.prev.bin";
  ASSERT_TRUE(fs::exists(previous));
  const std::string good = slurp(latest);

  // A flipped byte in the payload.
  std::string bad = good;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x01);
  std::ofstream(latest, std::ios::binary) << bad;
  auto before = rawFiles(dir_);
  fs::remove(log_);
  EXPECT_EQ(runCli(resumeArgs(), log_), 2);
  std::string log = slurp(log_);
  EXPECT_NE(log.find(latest.string() + ": payload checksum mismatch"), std::string::npos) << log;
  EXPECT_NE(
      log.find("claydem run --resume " + dir_.string() + " --checkpoint " + previous.string()),
      std::string::npos)
      << log;
  EXPECT_TRUE(rawFiles(dir_) == before) << "a refused resume must not change anything";

  // Truncated.
  std::ofstream(latest, std::ios::binary) << good.substr(0, good.size() - 100);
  before = rawFiles(dir_);
  fs::remove(log_);
  EXPECT_EQ(runCli(resumeArgs(), log_), 2);
  log = slurp(log_);
  EXPECT_NE(log.find(latest.string() + ": truncated"), std::string::npos) << log;
  EXPECT_TRUE(rawFiles(dir_) == before);

  // The previous checkpoint, as the message says, resumes to the same results.
  std::vector<std::string> args = resumeArgs();
  args.push_back("--checkpoint");
  args.push_back(previous.string());
  ASSERT_EQ(runCli(args, log_), 0);
  expectSameRun(reference_, dir_);
  EXPECT_TRUE(fs::exists(dir_ / "checkpoint.corrupt.bin")) << "moved aside, not deleted";
}

TEST_F(CliResume, OccupiedFolderAndForeignScenarioAreRefused) {
  interruptedRun();
  const auto before = rawFiles(dir_);
  // Without --resume or --force.
  EXPECT_EQ(runCli({"run", kRun, "--out", dir_.string(), "--quiet"}, log_), 2);
  EXPECT_NE(slurp(log_).find("already holds a run"), std::string::npos);
  // Another scenario.
  fs::remove(log_);
  EXPECT_EQ(runCli({"run", kCheckpointFixtures + "other_seed.yaml", "--out", dir_.string(),
                    "--resume", "--quiet"},
                   log_),
            2);
  EXPECT_NE(slurp(log_).find("belongs to another scenario"), std::string::npos) << slurp(log_);
  // Not a run folder; --resume with --force.
  const fs::path empty = dir_.string() + "_empty";
  fs::create_directories(empty);
  EXPECT_EQ(runCli({"run", "--resume", empty.string()}, log_), 2);
  EXPECT_EQ(runCli({"run", "--resume", (dir_ / "nothing").string()}, log_), 2);
  EXPECT_EQ(runCli({"run", "--resume", dir_.string(), "--force"}, log_), 2);
  fs::remove_all(empty);
  EXPECT_TRUE(rawFiles(dir_) == before);
  // The run's own scenario file with --resume works.
  EXPECT_EQ(
      runCli({"run", kRun, "--out", dir_.string(), "--resume", "--threads", "1", "--quiet"}, log_),
      0);
  expectSameRun(reference_, dir_);
}

TEST_F(CliResume, FullDiskIsReportedAtOnceAndNothingIsHalfWritten) {
  interruptedRun();
  const auto before = rawFiles(dir_);
  // 16 kB: the state CSVs fit, a checkpoint (~50 kB) does not.
  fs::remove(log_);
  const int status = waitFor(spawnCli(resumeArgs(), log_, 16 * 1024));
  EXPECT_EQ(status, 4);
  const std::string log = slurp(log_);
  EXPECT_NE(log.find("cannot write " + dir_.string() + "/checkpoint.bin: File too large"),
            std::string::npos)
      << log;
  // Every file is as it was, or (written before the failure) complete, equal to the finished
  // run's; the checkpoints are untouched; no temporary is left.
  const auto after = rawFiles(dir_);
  const auto afterMasked = runFiles(dir_);
  const auto finishedMasked = runFiles(reference_);
  for (const auto& [name, content] : after) {
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
    const bool unchanged = before.count(name) && before.at(name) == content;
    const bool complete = afterMasked.count(name) && finishedMasked.count(name) &&
                          afterMasked.at(name) == finishedMasked.at(name);
    EXPECT_TRUE(unchanged || complete) << name << " was replaced by an incomplete file";
  }
  EXPECT_TRUE(after.at("checkpoint.bin") == before.at("checkpoint.bin"));
  EXPECT_TRUE(after.at("checkpoint.prev.bin") == before.at("checkpoint.prev.bin"));
  // With space again, the run resumes and finishes as if nothing happened.
  ASSERT_EQ(runCli(resumeArgs(), log_), 0);
  expectSameRun(reference_, dir_);
}

TEST_F(CliResume, UnwritableFolderIsReported) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  interruptedRun();
  fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
  const int status = runCli(resumeArgs(), log_);
  fs::permissions(dir_, fs::perms::owner_all);
  EXPECT_EQ(status, 4);
  EXPECT_NE(slurp(log_).find("Permission denied"), std::string::npos);
}

// The step of the checkpoint's meta ("step: N").
long long checkpointStep(const fs::path& checkpoint) {
  const std::string meta = slurp(checkpoint).substr(0, 600);
  const std::size_t at = meta.find("\nstep: ");
  return at == std::string::npos ? -1 : std::stoll(meta.substr(at + 7));
}

TEST_F(CliResume, GuardViolationStopsAfterWritingTheLastGoodCheckpoint) {
  const int status = runCli({"run", kCheckpointFixtures + "guard.yaml", "--out", dir_.string(),
                             "--threads", "1", "--quiet"},
                            log_);
  EXPECT_EQ(status, 3);
  const std::string log = slurp(log_);
  const std::size_t at = log.find("guard: deep overlap: step ");
  ASSERT_NE(at, std::string::npos) << log;
  const long long violationStep = std::stoll(log.substr(at + 26));
  EXPECT_NE(log.find("exceeds the limit 4e-08 nm (1e-09 of the"), std::string::npos) << log;
  // The checkpoint is the in-memory snapshot of the last multiple of check_every (10) before
  // the violation, at which the guards passed; the only periodic checkpoint before it is the
  // one at the start (every 1000 steps), which is kept as the previous one.
  ASSERT_GT(violationStep, 10) << "the first contact comes later than the first snapshot";
  ASSERT_LT(violationStep, 1000);
  const long long saved = checkpointStep(dir_ / "checkpoint.bin");
  EXPECT_EQ(saved, (violationStep - 1) / 10 * 10);
  EXPECT_EQ(checkpointStep(dir_ / "checkpoint.prev.bin"), 0);
  EXPECT_NE(log.find("last good state (step " + std::to_string(saved)), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "summary.json"));

  // The records so far are valid, and resuming with the guard off (guards: is not part of
  // the fingerprint) finishes with the files of an uninterrupted run without the guard.
  const fs::path unguarded = dir_.string() + "_unguarded";
  fs::remove_all(unguarded);
  ASSERT_EQ(runCli({"run", kCheckpointFixtures + "guard_off.yaml", "--out", unguarded.string(),
                    "--threads", "1", "--quiet"},
                   log_),
            0);
  const std::string rows = maskCsv(slurp(dir_ / "sedimentation.csv"));
  EXPECT_EQ(maskCsv(slurp(unguarded / "sedimentation.csv")).substr(0, rows.size()), rows);
  ASSERT_EQ(runCli({"run", kCheckpointFixtures + "guard_off.yaml", "--out", dir_.string(),
                    "--resume", "--threads", "1", "--quiet"},
                   log_),
            0);
  auto expected = runFiles(unguarded);
  auto actual = runFiles(dir_);
  expected.erase("resolved.yaml");  // the guard run's, written at its start
  actual.erase("resolved.yaml");
  EXPECT_TRUE(expected == actual);
  fs::remove_all(unguarded);
}

}  // namespace
}  // namespace claydem
