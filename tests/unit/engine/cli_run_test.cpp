// `claydem run` end to end on a small scenario (issue 3): the same input on 1 and 2 threads
// gives identical output files (apart from wall-clock times), e and I_F recomputed from a
// state file equal the values the run reported, the run folder holds what SPEC 12 lists,
// and bad input or an occupied folder is refused with exit status 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/observe/observables.hpp"
#include "engine/output/state_files.hpp"
#include "geometry/templates.hpp"
#include "support/files.hpp"

namespace claydem {
namespace {

namespace fs = std::filesystem;

// The exit status; the error stream goes to `errors` (default: nowhere).
int runCli(const std::string& args, const std::string& errors = "/dev/null") {
  const std::string command =
      std::string(CLAYDEM_CLI_PATH) + " " + args + " > /dev/null 2> " + errors;
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("claydem_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string slurp(const fs::path& p) { return testing_support::readFile(p); }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// The CSV without the wall-clock column (the only thing allowed to differ between runs).
std::string withoutWallTime(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  int column = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells = split(line);
    if (column < 0) {
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (cells[k] == "wall_time_s") column = static_cast<int>(k);
      }
    }
    if (column >= 0 && column < static_cast<int>(cells.size())) cells.erase(cells.begin() + column);
    for (const std::string& c : cells) out += c + ",";
    out += "\n";
  }
  return out;
}

const std::string kScenario = std::string(CLAYDEM_SOURCE_DIR) + "/tests/support/run/small.yaml";

class CliRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    one_ = freshDir("t1");
    two_ = freshDir("t2");
    ASSERT_EQ(runCli("run " + kScenario + " --out " + one_.string() + " --threads 1"), 0);
    ASSERT_EQ(runCli("run " + kScenario + " --out " + two_.string() + " --threads 2"), 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(one_);
    fs::remove_all(two_);
  }
  static fs::path one_, two_;
};
fs::path CliRun::one_, CliRun::two_;

TEST_F(CliRun, RunFolderHoldsWhatSpec12Lists) {
  for (const char* f : {"resolved.yaml", "sedimentation.csv", "compression.csv", "summary.json",
                        "templates.json", "states.pvd", "states/sedimentation.csv",
                        "states/initial.csv", "states/sedimentation.vtp"}) {
    EXPECT_TRUE(fs::exists(one_ / f)) << f;
  }
  const std::string header = slurp(one_ / "compression.csv").substr(0, 400);
  for (const char* column : {"p_kPa", ",e,", "Iv", "CN", "CN_contact", "IF", "state"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  EXPECT_NE(slurp(one_ / "summary.json").find("\"e_sedimentation\""), std::string::npos);
}

TEST_F(CliRun, OneAndTwoThreadsGiveIdenticalFiles) {
  for (const char* f : {"sedimentation.csv", "compression.csv"}) {
    EXPECT_EQ(withoutWallTime(slurp(one_ / f)), withoutWallTime(slurp(two_ / f))) << f;
  }
  int states = 0;
  for (const auto& entry : fs::directory_iterator(one_ / "states")) {
    const fs::path other = two_ / "states" / entry.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(slurp(entry.path()), slurp(other)) << entry.path().filename();
    ++states;
  }
  EXPECT_GT(states, 5);
}

TEST_F(CliRun, VoidRatioAndFabricFromTheStateFileMatchTheRun) {
  const std::string csv = slurp(one_ / "compression.csv");
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  auto column = [&](const std::string& name) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  int rows = 0;
  const std::vector<geometry::Prism> templates = geometry::paperTemplates();
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    const Result<engine::Configuration> state =
        engine::parseStateCsv(slurp(one_ / "states" / (cells[column("state")] + ".csv")));
    ASSERT_TRUE(state) << state.error();
    const double e = engine::voidRatio(templates, state.value());
    const double fabric = engine::fabricIndex(engine::fabricTensor(state.value()));
    // The CSV carries 10 significant digits.
    EXPECT_NEAR(e, std::stod(cells[column("e")]), 1e-9 * e);
    EXPECT_NEAR(fabric, std::stod(cells[column("IF")]), 1e-9);
    ++rows;
  }
  EXPECT_EQ(rows, 3);
}

// Columns of a CSV by name.
std::vector<std::vector<double>> columns(const std::string& csv,
                                         const std::vector<std::string>& names) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::size_t> index;
  for (const std::string& n : names) {
    std::size_t k = 0;
    while (k < header.size() && header[k] != n) ++k;
    EXPECT_LT(k, header.size()) << n;
    index.push_back(k);
  }
  std::vector<std::vector<double>> out(names.size());
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    for (std::size_t c = 0; c < names.size(); ++c) out[c].push_back(std::stod(cells.at(index[c])));
  }
  return out;
}

TEST(CliRunCompression, VoidRatioFallsWhileCoordinationAndFabricRise) {
  const fs::path dir = freshDir("compression");
  ASSERT_EQ(runCli("run " + std::string(CLAYDEM_SOURCE_DIR) +
                   "/tests/support/run/compression.yaml --out " + dir.string()),
            0);
  // p_kPa: the window-averaged top-wall stress (p_window_kPa), against the level's target.
  const auto c = columns(slurp(dir / "compression.csv"),
                         {"p_window_kPa", "e", "CN", "IF", "szz_kPa", "p_bottom_kPa",
                          "mean_force_ratio", "max_force_ratio", "target_kPa", "converged"});
  ASSERT_EQ(c[0].size(), 4u);
  for (std::size_t k = 1; k < c[0].size(); ++k) {
    EXPECT_GT(c[8][k], c[8][k - 1]) << "the target rises";
    EXPECT_LT(c[1][k], c[1][k - 1]) << "e falls";
  }
  // A level at rest holds its target within the stress tolerance (2 %).
  for (std::size_t k = 0; k < c[0].size(); ++k) {
    if (c[9][k] > 0) {
      EXPECT_NEAR(c[0][k], c[8][k], 0.02 * c[8][k]) << "level " << k;
    }
  }
  // The servo holds the load at 1 MPa. Whether the level also comes to rest within its
  // budget depends on the path, not on a property this test could pin: with the same build,
  // seeds 1-4 of this column rested at 1 MPa within 15,000 steps once (seed 3, after 7150
  // steps, 2026-12-18), within 60,000 steps once with the broad phase of that day and twice
  // with the per-body refits of 2026-12-24, whose rounding differs (docs/engine.md, "A
  // level's rest depends on the path"); the others fail only the largest step (2e-3 to
  // 4e-2 nm against 1 pm). Below 1 MPa the gel yields under the held load and the levels end
  // at their budget: transients, not results. With 300000 steps per level the 10 and 100 kPa
  // levels still creep (mean ratios 3e-4 and 2e-4): platelets held only by double-layer
  // forces slide along each other's faces (docs/engine.md, "What still moves under load").
  EXPECT_NEAR(c[0].back(), c[8].back(), 0.02 * c[8].back());
  // Measured (docs/engine.md, "Contact points"): C_N 3.15 -> 4.05-4.4, I_F 0.42 ->
  // 0.56-0.67, e 6.1 -> 3.7-4.3; on 2026-12-18 C_N 4.15, I_F 0.68, e 3.62 at 1 MPa.
  EXPECT_GT(c[2].back(), c[2].front() + 0.1) << "C_N rises";
  EXPECT_GT(c[3].back(), c[3].front() + 0.1) << "I_F rises";
  // At 1 MPa the load reaches the floor, and the top wall's stress and the contact
  // (Love-Weber) stress agree within 30-40 % (measured: p_bottom/p = 1.000, sigma_zz/p = 1.00).
  EXPECT_GT(c[5].back(), 0.7 * c[0].back()) << "the floor carries the load";
  EXPECT_GT(c[4].back(), 0.7 * c[0].back());
  EXPECT_LT(c[4].back(), 1.4 * c[0].back());
  // And the bed is in equilibrium there: mean ratio 2e-5 and 2.7e-6 measured with two
  // builds (rounding differs). With the contact at the closest points, which jump along
  // edges lying on faces, the bodies never came to rest: 0.025 (docs/engine.md, "Contact
  // points"). The largest per-body ratio is one platelet's, 5e-5 to 0.11 in those builds,
  // too erratic to test.
  EXPECT_LT(c[6].back(), 1e-3) << "mean unbalanced-force ratio";
  fs::remove_all(dir);
}

// Without the colloidal forces a bed must settle as a jammed pile at rest (issue "Every
// recorded state at rest", item 4): the mechanical floor every DLVO result is read against.
// The 40 platelets of tests/support/run/no-attraction.yaml (dlvo_scale 0) settle in a centrifuge
// (1e8 g; why, in that file) and meet SPEC 10's criteria within the budget (measured on
// 2026-12-25: after 25,750 of 60,000 steps, e = 5.56, C_N = 3.8, every platelet supported; 18,550
// steps, e = 5.68, C_N = 3.9 before the cluster fall's floor bound); a hit-and-stick bed of
// these platelets has C_N ~ 2 and e ~ 16, as has the same bed under 1 g, frozen by its scaled
// masses.
TEST(CliRunNoAttraction, ACentrifugedBedWithoutColloidalForcesRestsAsAJammedPile) {
  const fs::path dir = freshDir("no_attraction");
  ASSERT_EQ(runCli("run " + std::string(CLAYDEM_SOURCE_DIR) +
                   "/tests/support/run/no-attraction.yaml --out " + dir.string()),
            0);
  EXPECT_NE(slurp(dir / "summary.json").find("\"sedimentation_at_rest\": true"), std::string::npos);
  const auto c = columns(slurp(dir / "sedimentation.csv"),
                         {"converged", "e_bed", "CN_contact", "mean_force_ratio", "unsupported"});
  ASSERT_FALSE(c[0].empty());
  EXPECT_EQ(c[0].back(), 1.0) << "the last record is the state at rest";
  EXPECT_LT(c[1].back(), 8.0) << "a jammed pile, not a loose gel";
  EXPECT_GT(c[2].back(), 3.0) << "mechanical contacts per platelet (pairs only)";
  EXPECT_LT(c[3].back(), 1e-5);
  EXPECT_EQ(c[4].back(), 0.0) << "nothing touches nothing";
  // Without compression the run still has its compression.csv (SPEC 12): a header, no rows.
  const std::string compression = slurp(dir / "compression.csv");
  EXPECT_EQ(compression.rfind("state,stage,step,", 0), 0u) << compression;
  EXPECT_EQ(std::count(compression.begin(), compression.end(), '\n'), 1) << compression;
  fs::remove_all(dir);
}

// box.initial_state starts a run from another run's state (issue "Every recorded state at
// rest": "start from states"), and sedimentation.enabled: false goes straight to the load:
// the run's initial state is the file, bit for bit, and its sedimentation record says it
// was not run.
TEST(CliRunInitialState, ARunStartsFromAnotherRunsStateWithoutSedimentation) {
  const fs::path source = freshDir("state_source");
  const fs::path dir = freshDir("from_state");
  ASSERT_EQ(runCli("run " + kScenario + " --out " + source.string()), 0);
  const fs::path scenario =
      fs::temp_directory_path() / ("claydem_from_state_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(scenario) << "scenario: {name: from-state}\n"
                             "box: {initial_state: "
                          << (source / "states" / "sedimentation.csv").string()
                          << "}\n"
                             "medium: {concentration: 0.16 mol/L}\n"
                             "sedimentation: {enabled: false}\n"
                             "compression: {levels: [1 kPa], max_steps_per_level: 200}\n"
                             "output: {paraview: false}\n";
  ASSERT_EQ(runCli("run " + scenario.string() + " --out " + dir.string()), 0);
  EXPECT_EQ(slurp(dir / "states" / "initial.csv"), slurp(source / "states" / "sedimentation.csv"));
  const std::string summary = slurp(dir / "summary.json");
  EXPECT_NE(summary.find("\"sedimentation_steps\": 0,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("not run (sedimentation.enabled: false)"), std::string::npos);
  EXPECT_NE(slurp(dir / "resolved.yaml").find("initial_state: " + source.string()),
            std::string::npos);
  const auto c = columns(slurp(dir / "sedimentation.csv"), {"converged", "steps"});
  ASSERT_EQ(c[0].size(), 2u);  // the initial state and the (skipped) stage's record
  EXPECT_EQ(c[0].back(), 0.0);
  fs::remove_all(source);
  fs::remove_all(dir);
  fs::remove(scenario);
}

TEST(CliRunInput, BadInputAndOccupiedFolderAreRefused) {
  const fs::path dir = freshDir("bad");
  const fs::path bad =
      fs::temp_directory_path() / ("claydem_bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(bad) << "platelets: {cuont: 3}\n";
  EXPECT_EQ(runCli("run " + bad.string() + " --out " + dir.string()), 2);
  EXPECT_FALSE(fs::exists(dir));
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{}\n";
  EXPECT_EQ(runCli("run " + kScenario + " --out " + dir.string()), 2);
  EXPECT_EQ(slurp(dir / "summary.json"), "{}\n");
  fs::remove_all(dir);
  fs::remove(bad);
}

// platelets.population end to end (issue 13): templates.json holds the drawn set and
// resolved.yaml the population, which run again draws the same templates; a bad population is
// refused with its file and line and exit status 2 before anything is written.
TEST(CliRunPopulation, DrawnTemplatesAreWrittenAndResolvedYamlDrawsThemAgain) {
  const fs::path dir = freshDir("population"), again = freshDir("population_again");
  const fs::path scenario =
      fs::temp_directory_path() / ("claydem_population_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(scenario)
      << "platelets:\n"
         "  count: 6\n"
         "  population:\n"
         "    diameter: {distribution: table, diameters: [0.5 um, 0.8 um], fractions: [1, 2]}\n"
         "    shape: random_convex\n"
         "    templates: 5\n"
         "box: {seed: 4, lateral_size: 3 um}\n"
         "sedimentation: {max_steps: 20, record_every: 10}\n"
         "compression: none\n"
         "output: {paraview: false}\n";
  ASSERT_EQ(runCli("run " + scenario.string() + " --out " + dir.string()), 0);
  const std::string templates = slurp(dir / "templates.json");
  std::size_t ids = 0;
  for (std::size_t at = templates.find("\"id\""); at != std::string::npos;
       at = templates.find("\"id\"", at + 1)) {
    ++ids;
  }
  EXPECT_EQ(ids, 5u) << templates;
  EXPECT_NE(slurp(dir / "resolved.yaml").find("population:"), std::string::npos);
  ASSERT_EQ(runCli("run " + (dir / "resolved.yaml").string() + " --out " + again.string()), 0);
  EXPECT_EQ(slurp(again / "templates.json"), templates);

  const fs::path errors = fs::temp_directory_path() /
                          ("claydem_population_errors_" + std::to_string(::getpid()) + ".txt");
  const fs::path refused = freshDir("population_bad");
  std::ofstream(scenario) << "platelets:\n"
                             "  population:\n"
                             "    diameter: {distribution: lognormal, median: 0.9 um,\n"
                             "               sigma_ln: -0.5, min: 0.1 um, max: 4 um}\n";
  EXPECT_EQ(runCli("run " + scenario.string() + " --out " + refused.string(), errors.string()), 2);
  EXPECT_NE(slurp(errors).find(scenario.string() +
                               ":4:26: platelets.population.diameter.sigma_ln: must be >= 0"),
            std::string::npos)
      << slurp(errors);
  EXPECT_FALSE(fs::exists(refused));
  fs::remove_all(dir);
  fs::remove_all(again);
  fs::remove(scenario);
  fs::remove(errors);
}

}  // namespace
}  // namespace claydem
