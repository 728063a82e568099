// The `checkpoint:` and `guards:` sections of a scenario (issue 4): defaults, every key,
// `none`, errors with position and expectation, the exact description in resolved.yaml
// (reading it back gives the same values), and the fingerprint a resume checks: it changes
// with anything that changes the results and not with these two sections or the log
// interval.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/config/scenario_config.hpp"
#include "engine/protocol/run_protocol.hpp"

namespace claydem::engine {
namespace {

class CheckpointConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("claydem_checkpoint_config_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::optional<ScenarioConfig> load(const std::string& text, const std::string& name = "s.yaml") {
    const std::string path = (folder_ / name).string();
    std::ofstream(path) << text;
    Diagnostics diagnostics(name);
    std::optional<ScenarioConfig> config = loadScenarioConfig(path, diagnostics);
    errors = diagnostics.format();
    return config;
  }

  std::filesystem::path folder_;
  std::string errors;
};

TEST_F(CheckpointConfig, Defaults) {
  const std::optional<ScenarioConfig> c = load("");
  ASSERT_TRUE(c) << errors;
  EXPECT_TRUE(c->checkpoint.enabled);
  EXPECT_EQ(c->checkpoint.everySteps, 10000);
  EXPECT_EQ(c->checkpoint.everyWallTime, 600.0);
  const GuardParams defaults;
  EXPECT_TRUE(c->guards.enabled);
  EXPECT_EQ(c->guards.maxOverlapFraction, defaults.maxOverlapFraction);
  EXPECT_EQ(c->guards.boxTolerance, defaults.boxTolerance);
  const YAML::Node d = describeScenario(*c);
  EXPECT_EQ(d["checkpoint"]["enabled"].Scalar(), "true");
  EXPECT_EQ(d["checkpoint"]["every_steps"].Scalar(), "10000");
  EXPECT_EQ(d["checkpoint"]["every_wall_time"].Scalar(), "10 min");
  EXPECT_EQ(d["guards"]["enabled"].Scalar(), "true");
  EXPECT_EQ(d["guards"]["max_overlap_fraction"].Scalar(), "0.5");
  EXPECT_EQ(d["guards"]["box_tolerance"].Scalar(), "0 nm");
}

TEST_F(CheckpointConfig, EveryKeyAndNone) {
  std::optional<ScenarioConfig> c = load(
      "checkpoint: {every_steps: 250, every_wall_time: 90 s}\n"
      "guards: {enabled: false, max_overlap_fraction: 0.2, box_tolerance: 1.5 nm}\n");
  ASSERT_TRUE(c) << errors;
  EXPECT_EQ(c->checkpoint.everySteps, 250);
  EXPECT_EQ(c->checkpoint.everyWallTime, 90.0);
  EXPECT_FALSE(c->guards.enabled);
  EXPECT_EQ(c->guards.maxOverlapFraction, 0.2);
  EXPECT_EQ(c->guards.boxTolerance, 1.5);
  EXPECT_EQ(describeScenario(*c)["checkpoint"]["every_wall_time"].Scalar(), "90 s");

  c = load("checkpoint: none\n");
  ASSERT_TRUE(c) << errors;
  EXPECT_FALSE(c->checkpoint.enabled);
  EXPECT_EQ(describeScenario(*c)["checkpoint"]["enabled"].Scalar(), "false");

  c = load("checkpoint: {every_steps: none, every_wall_time: 2 h}\n");
  ASSERT_TRUE(c) << errors;
  EXPECT_EQ(c->checkpoint.everySteps, 0);
  EXPECT_EQ(c->checkpoint.everyWallTime, 7200.0);
  EXPECT_EQ(describeScenario(*c)["checkpoint"]["every_steps"].Scalar(), "none");
  EXPECT_EQ(describeScenario(*c)["checkpoint"]["every_wall_time"].Scalar(), "2 h");
}

TEST_F(CheckpointConfig, Errors) {
  EXPECT_FALSE(load("checkpoint: {every_step: 5}\n"));
  EXPECT_NE(errors.find("s.yaml:1:14: checkpoint.every_step: unknown key"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("every_steps"), std::string::npos) << "the nearest key is suggested";
  EXPECT_FALSE(load("checkpoint: {every_steps: 0}\n"));
  EXPECT_NE(errors.find("checkpoint.every_steps: must be >= 1"), std::string::npos) << errors;
  EXPECT_FALSE(load("checkpoint: {every_wall_time: -3 s}\n"));
  EXPECT_NE(errors.find("checkpoint.every_wall_time: must be > 0"), std::string::npos) << errors;
  EXPECT_FALSE(load("checkpoint: often\n"));
  EXPECT_NE(errors.find("checkpoint: must be a map of keys or none"), std::string::npos) << errors;
  EXPECT_FALSE(load("guards: {max_overlap_fraction: 0, box_tolerance: -1 nm, enabled: 3}\n"));
  EXPECT_NE(errors.find("guards.max_overlap_fraction: must be > 0"), std::string::npos) << errors;
  EXPECT_NE(errors.find("guards.box_tolerance: must be >= 0"), std::string::npos) << errors;
  EXPECT_NE(errors.find("guards.enabled: must be true or false"), std::string::npos) << errors;
}

TEST_F(CheckpointConfig, DescriptionReadsBackExactly) {
  ScenarioConfig config;
  config.name = "x";
  config.checkpoint.enabled = false;
  config.checkpoint.everySteps = 123;
  config.checkpoint.everyWallTime = 1.0 / 3.0;
  config.guards.enabled = false;
  config.guards.maxOverlapFraction = 1.0 / 7.0;
  config.guards.boxTolerance = 2.0 / 3.0;
  YAML::Emitter emitter;
  emitter << describeScenario(config);
  const std::optional<ScenarioConfig> back = load(emitter.c_str(), "resolved.yaml");
  ASSERT_TRUE(back) << errors << emitter.c_str();
  EXPECT_EQ(back->checkpoint.enabled, false);
  EXPECT_EQ(back->checkpoint.everySteps, 123);
  EXPECT_EQ(back->checkpoint.everyWallTime, 1.0 / 3.0);
  EXPECT_EQ(back->guards.enabled, false);
  EXPECT_EQ(back->guards.maxOverlapFraction, 1.0 / 7.0);
  EXPECT_EQ(back->guards.boxTolerance, 2.0 / 3.0);
}

TEST_F(CheckpointConfig, FingerprintCoversWhatChangesTheResults) {
  const std::optional<ScenarioConfig> base = load("box: {seed: 3}\n");
  ASSERT_TRUE(base) << errors;
  const std::uint64_t print = scenarioFingerprint(*base);
  EXPECT_EQ(scenarioFingerprint(*base), print);
  // Not part of it: checkpoints, guards, the log interval.
  for (const char* same :
       {"box: {seed: 3}\ncheckpoint: {every_steps: 5}\n", "box: {seed: 3}\ncheckpoint: none\n",
        "box: {seed: 3}\nguards: {max_overlap_fraction: 0.01}\n",
        "box: {seed: 3}\noutput: {log_interval: 1 s}\n"}) {
    const std::optional<ScenarioConfig> c = load(same);
    ASSERT_TRUE(c) << errors;
    EXPECT_EQ(scenarioFingerprint(*c), print) << same;
  }
  // Part of it: everything else.
  for (const char* other : {"box: {seed: 4}\n", "box: {seed: 3}\nscenario: {name: other}\n",
                            "box: {seed: 3}\nmedium: {concentration: 0.02 mol/L}\n",
                            "box: {seed: 3}\ncompression: {max_steps_per_level: 7}\n",
                            "box: {seed: 3}\noutput: {paraview: false}\n"}) {
    const std::optional<ScenarioConfig> c = load(other);
    ASSERT_TRUE(c) << errors;
    EXPECT_NE(scenarioFingerprint(*c), print) << other;
  }
}

}  // namespace
}  // namespace claydem::engine
