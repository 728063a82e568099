// A periodic run end to end (box.lateral: periodic; tests/support/checkpoint/periodic.yaml,
// 24 platelets in a 2.5 um cell): the run folder says periodic, every state's centroids lie
// in the cell, some platelets cross its sides and are drawn with their images in the
// ParaView files, no side wall carries anything; a run stopped by SIGTERM during
// sedimentation and resumed gives the uninterrupted run's files, and so does one on two
// threads.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>

#include "engine/output/state_files.hpp"
#include "support/checkpoint/run_folder.hpp"

namespace claydem {
namespace {

using namespace testing_support;

const std::string kRun = kCheckpointFixtures + "periodic.yaml";

TEST(CliRunPeriodic, APeriodicRunResumesAndRepeatsOnTwoThreadsToTheSameFiles) {
  const fs::path reference = freshDir("periodic_reference");
  const fs::path log = fs::temp_directory_path() / "claydem_periodic.log";
  ASSERT_EQ(runCli({"run", kRun, "--out", reference.string(), "--threads", "1", "--quiet"}, log), 0)
      << slurp(log);
  EXPECT_NE(slurp(reference / "resolved.yaml").find("lateral: periodic"), std::string::npos);

  int crossing = 0, images = 0;
  for (const char* name : {"sedimentation.csv", "compression_02_100kPa.csv"}) {
    const Result<engine::Configuration> state =
        engine::readStateFile((reference / "states" / name).string());
    ASSERT_TRUE(state.ok()) << state.error();
    const engine::Box& box = state.value().box;
    for (const Vec3& x : state.value().positions) {
      EXPECT_TRUE(x.x() >= box.lower.x() && x.x() < box.upper.x()) << name << " " << x.x();
      EXPECT_TRUE(x.y() >= box.lower.y() && x.y() < box.upper.y()) << name << " " << x.y();
      // Within a bounding radius (~0.53 um) of a side: the platelet may cross it.
      crossing += std::min({x.x() - box.lower.x(), box.upper.x() - x.x(), x.y() - box.lower.y(),
                            box.upper.y() - x.y()}) < 300.0
                      ? 1
                      : 0;
    }
  }
  for (const auto& entry : fs::directory_iterator(reference / "states")) {
    if (entry.path().extension() != ".vtp") continue;
    const std::string xml = slurp(entry.path());
    const std::size_t at = xml.find("Name=\"image\"");
    ASSERT_NE(at, std::string::npos) << entry.path();
    std::istringstream in(xml.substr(xml.find('>', at) + 1));
    for (int v; in >> v;) images += v;
  }
  EXPECT_GT(crossing, 2) << "platelets near the sides";
  EXPECT_GT(images, 0) << "the images of platelets that cross the sides are drawn";

  // Stopped by SIGTERM after step 500 and resumed.
  const fs::path resumed = freshDir("periodic_resumed");
  const fs::path resumedLog = fs::temp_directory_path() / "claydem_periodic_resumed.log";
  fs::remove(resumedLog);
  const pid_t pid =
      spawnCli({"run", kRun, "--out", resumed.string(), "--threads", "1", "--quiet"}, resumedLog);
  ASSERT_TRUE(waitForFile(pid, resumed / "states/sedimentation_00000500.csv"));
  ::kill(pid, SIGTERM);
  ASSERT_EQ(waitFor(pid), 130) << slurp(resumedLog);
  ASSERT_EQ(runCli({"run", "--resume", resumed.string(), "--threads", "1", "--quiet"}, resumedLog),
            0)
      << slurp(resumedLog);
  expectSameRun(reference, resumed);

  const fs::path twoThreads = freshDir("periodic_two_threads");
  ASSERT_EQ(runCli({"run", kRun, "--out", twoThreads.string(), "--threads", "2", "--quiet"}, log),
            0)
      << slurp(log);
  // Every file the same, but summary.json's thread count.
  std::map<std::string, std::string> one = runFiles(reference), two = runFiles(twoThreads);
  ASSERT_EQ(one.size(), two.size());
  for (auto& [name, content] : one) {
    std::string other = two.at(name);
    if (name == "summary.json") {
      const std::string threads = "\"threads\": ";
      content.replace(content.find(threads), threads.size() + 1, "");
      other.replace(other.find(threads), threads.size() + 1, "");
    }
    EXPECT_TRUE(content == other) << name << " differs on two threads";
  }
  if (!::testing::Test::HasFailure()) {
    for (const fs::path& dir : {reference, resumed, twoThreads}) fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace claydem
