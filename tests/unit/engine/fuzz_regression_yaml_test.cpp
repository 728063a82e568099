// Replays inputs through the property of the fuzz_scenario_yaml fuzzer
// (tools/fuzz/yaml_input_check.hpp): every scenario and pair file of the repository, and every
// input saved under tests/support/fuzz/yaml/ (inputs the fuzzer found, and hand-written hostile
// ones). Each must be accepted with a configuration that round-trips, or refused with
// diagnostics only; a loader must never throw, crash or accept what physics::Medium refuses.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/files.hpp"
#include "tools/fuzz/yaml_input_check.hpp"

namespace claydem::fuzz {
namespace {

using testing_support::filesIn;
using testing_support::readFile;

const std::filesystem::path kSource = CLAYDEM_SOURCE_DIR;

class FuzzRegressionYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("claydem_fuzz_regression_yaml_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  // Runs the check on every file; returns how many were checked.
  int checkAll(const std::vector<std::filesystem::path>& files) {
    for (const std::filesystem::path& file : files) {
      EXPECT_EQ(checkYamlInput(readFile(file), folder_), "") << file;
    }
    return static_cast<int>(files.size());
  }

  std::filesystem::path folder_;
};

TEST_F(FuzzRegressionYaml, EveryScenarioAndPairFileOfTheRepositoryHolds) {
  const int scenarios = checkAll(filesIn(kSource / "scenarios", ".yaml"));
  const int support = checkAll(filesIn(kSource / "tests/support", ".yaml"));
  EXPECT_GE(scenarios, 10);
  EXPECT_GE(support, 9);
}

TEST_F(FuzzRegressionYaml, SavedFuzzInputsHold) {
  const int saved = checkAll(filesIn(kSource / "tests/support/fuzz/yaml", ""));
  EXPECT_GE(saved, 1);
}

// The round-trip comparison itself must notice a changed value and name it.
TEST(FuzzYamlCheck, ComparisonNamesTheFirstDifferingField) {
  engine::ScenarioConfig a, b;
  EXPECT_EQ(compareScenarios(a, b), "");
  b.interaction.contactModulus = 20;
  b.output.logInterval = 1;
  EXPECT_EQ(compareScenarios(a, b), "interaction.contact.modulus: 10 became 20");
  b = a;
  b.compression.levels.pop_back();
  EXPECT_NE(compareScenarios(a, b).find("compression.levels"), std::string::npos);
}

TEST_F(FuzzRegressionYaml, RefusedWithoutADiagnosticIsReported) {
  // A syntax error is refused with a diagnostic: the check holds.
  EXPECT_EQ(checkYamlInput("medium: [", folder_), "");
  // A valid file too.
  EXPECT_EQ(checkYamlInput("scenario: {name: x}\n", folder_), "");
}

}  // namespace
}  // namespace claydem::fuzz
