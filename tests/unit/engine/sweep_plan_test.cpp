// claydem sweep's plan (issue 11): the expansion of a grid and a list of overrides into runs,
// their names and scenarios, the errors at the sweep file's lines, the folder's run states,
// the summary table, the Slurm job script and the parsing of squeue.
#include "engine/sweep/sweep_plan.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/config/scenario_config.hpp"
#include "engine/sweep/sweep_folder.hpp"
#include "engine/sweep/sweep_slurm.hpp"
#include "engine/sweep/sweep_summary.hpp"

namespace claydem::engine::sweep {
namespace {

namespace fs = std::filesystem;

const std::string kBase =
    "# base\n"
    "platelets: {count: 20}\n"
    "box: {initial_void_ratio: 12.0, seed: 7, lateral_size: 2.5 um}\n"
    "medium: {concentration: 0.16 mol/L}\n"
    "sedimentation: {max_steps: 400}\n"
    "compression:\n"
    "  levels: [1 kPa, 10 kPa]\n"
    "  max_steps_per_level: 100\n";

class SweepPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("claydem_sweep_plan_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "scenarios");
    write("scenarios/base.yaml", kBase);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::optional<SweepPlan> load(const std::string& sweepText, std::string& errors) {
    write("sweep.yaml", sweepText);
    Diagnostics diagnostics((dir_ / "sweep.yaml").string());
    std::optional<SweepPlan> plan = loadSweepPlan((dir_ / "sweep.yaml").string(), diagnostics);
    errors = diagnostics.format();
    return plan;
  }

  fs::path dir_;
};

TEST_F(SweepPlanTest, GridTimesListInOrderWithNamesAndScenarios) {
  std::string errors;
  const auto plan = load(
      "base: scenarios/base.yaml\n"
      "name: salinity\n"
      "grid:\n"
      "  medium.concentration: [0.02 mol/L, 0.64 mol/L]\n"
      "  box.seed: [1, 2, 3]\n"
      "runs:\n"
      "  - {name: small, platelets.count: 16}\n"
      "  - {interaction.dlvo_scale: 0}\n"
      "summary: {stresses: [10 kPa, 1 MPa]}\n"
      "local: {jobs: 3, threads: 2}\n",
      errors);
  ASSERT_TRUE(plan) << errors;
  EXPECT_EQ(plan->name, "salinity");
  EXPECT_EQ(plan->basePath, (dir_ / "scenarios/base.yaml").lexically_normal().string());
  ASSERT_EQ(plan->runs.size(), 12u);
  // The list is the outer loop; in the grid the first key varies slowest.
  EXPECT_EQ(plan->runs[0].name, "small_concentration-0.02mol-L_seed-1");
  EXPECT_EQ(plan->runs[1].name, "small_concentration-0.02mol-L_seed-2");
  EXPECT_EQ(plan->runs[3].name, "small_concentration-0.64mol-L_seed-1");
  EXPECT_EQ(plan->runs[6].name, "dlvo_scale-0_concentration-0.02mol-L_seed-1");
  EXPECT_EQ(plan->runs[11].name, "dlvo_scale-0_concentration-0.64mol-L_seed-3");
  EXPECT_EQ(plan->keys, (std::vector<std::string>{"platelets.count", "interaction.dlvo_scale",
                                                  "medium.concentration", "box.seed"}));
  EXPECT_EQ(plan->stressesKPa, (std::vector<double>{10.0, 1000.0}));
  EXPECT_EQ(plan->jobs, 3);
  EXPECT_EQ(plan->threads, 2);
  // Override lines point into the sweep file.
  EXPECT_EQ(plan->runs[4].overrides[1].key, "medium.concentration");
  EXPECT_EQ(plan->runs[4].overrides[1].line, 4);

  // Each scenario is the base with its overrides (a missing section made) and its name.
  const YAML::Node root = YAML::Load(plan->runs[4].scenarioText);
  Diagnostics d("inputs");
  const auto config = scenarioConfigFromYaml(root, plan->basePath, d);
  ASSERT_TRUE(config) << d.format();
  EXPECT_EQ(config->name, "small_concentration-0.64mol-L_seed-2");
  EXPECT_EQ(config->platelets.count, 16);
  EXPECT_EQ(config->box.seed, 2u);
  EXPECT_NEAR(config->medium.ionDensity / units::ionDensityFromMolPerLitre(0.64), 1.0, 1e-12);
  EXPECT_EQ(config->compression.levels.size(), 2u);  // untouched keys stay the base's
  const YAML::Node other = YAML::Load(plan->runs[6].scenarioText);
  EXPECT_EQ(other["interaction"]["dlvo_scale"].as<std::string>(), "0");
  // The header says where it came from.
  EXPECT_NE(plan->runs[6].scenarioText.find("# with interaction.dlvo_scale = 0"),
            std::string::npos);
}

TEST_F(SweepPlanTest, SetAppliesToEveryRunOutsideNamesAndColumns) {
  std::string errors;
  auto plan = load(
      "base: scenarios/base.yaml\n"
      "set: {compression: none, sedimentation.max_steps: 123}\n"
      "grid: {box.seed: [1, 2]}\n",
      errors);
  ASSERT_TRUE(plan) << errors;
  ASSERT_EQ(plan->runs.size(), 2u);
  EXPECT_EQ(plan->runs[1].name, "seed-2");
  EXPECT_EQ(plan->keys, std::vector<std::string>{"box.seed"});
  for (const SweepRun& run : plan->runs) {
    Diagnostics d("inputs");
    const auto config = scenarioConfigFromYaml(YAML::Load(run.scenarioText), plan->basePath, d);
    ASSERT_TRUE(config) << d.format();
    EXPECT_EQ(config->sedimentation.maxSteps, 123);
    EXPECT_FALSE(config->compression.enabled);
  }
  EXPECT_NE(plan->runs[0].scenarioText.find("sedimentation.max_steps = 123 (set: every run)"),
            std::string::npos);
  // plan.yaml keeps only the varied values.
  const SweepFolder folder{(dir_ / "out").string()};
  ASSERT_EQ(preparePlan(*plan, folder, "t"), "");
  std::string error;
  EXPECT_EQ(readFolderPlan(folder, error)->runs[0].values.size(), 1u);

  plan = load("base: scenarios/base.yaml\nset: {box.seed: 3}\ngrid: {box.seed: [1, 2]}\n", errors);
  EXPECT_NE(errors.find("sweep.yaml:2:7: set.box.seed: is also varied in grid or runs"),
            std::string::npos)
      << errors;
  plan = load("base: scenarios/base.yaml\nset: {sedimentation.max_steps: -1}\n", errors);
  EXPECT_NE(errors.find("sweep.yaml:2:32: sedimentation.max_steps: must be >= 1"),
            std::string::npos)
      << errors;
}

TEST_F(SweepPlanTest, NoOverridesGivesTheBaseAndListValuesNameByPosition) {
  std::string errors;
  auto plan = load("base: scenarios/base.yaml\n", errors);
  ASSERT_TRUE(plan) << errors;
  ASSERT_EQ(plan->runs.size(), 1u);
  EXPECT_EQ(plan->runs[0].name, "base");
  EXPECT_EQ(plan->jobs, 0);  // cores / threads
  plan = load(
      "base: scenarios/base.yaml\n"
      "grid:\n"
      "  compression.levels: [[1 kPa, 2 kPa], [5 kPa]]\n",
      errors);
  ASSERT_TRUE(plan) << errors;
  ASSERT_EQ(plan->runs.size(), 2u);
  EXPECT_EQ(plan->runs[0].name, "levels-v1");
  EXPECT_EQ(plan->runs[1].name, "levels-v2");
  EXPECT_EQ(plan->runs[0].overrides[0].text, "[1 kPa, 2 kPa]");
}

TEST_F(SweepPlanTest, RelativeInitialStateFollowsTheFileThatNamesIt) {
  // A state of the base's 20 platelets, beside the base: written by a run of the engine's
  // own state writer is not needed here; the path is what is checked, so a missing file
  // must be reported with its absolute path at the base's line.
  write("scenarios/base.yaml", kBase + "output: {paraview: false}\n");
  std::string errors;
  const auto plan = load(
      "base: scenarios/base.yaml\n"
      "runs:\n"
      "  - {box.initial_state: states/missing.csv}\n",
      errors);
  ASSERT_FALSE(plan);
  // Relative to the sweep file (which set it), reported at the override's line.
  EXPECT_NE(errors.find("sweep.yaml:3:"), std::string::npos) << errors;
  EXPECT_NE(errors.find((dir_ / "states/missing.csv").string()), std::string::npos) << errors;
}

TEST_F(SweepPlanTest, ErrorsNameTheSweepFileLineAndKey) {
  std::string errors;
  // An unknown key inside a section, a bad value in two of four runs, a bad section.
  auto plan = load(
      "base: scenarios/base.yaml\n"
      "grid:\n"
      "  medium.concentraton: [0.1 mol/L]\n"
      "  box.seed: [1, 2]\n"
      "  sedimentation.max_steps: [10, -5]\n",
      errors);
  ASSERT_FALSE(plan);
  EXPECT_NE(errors.find("sweep.yaml:3:25: medium.concentraton: unknown key"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("concentration"), std::string::npos) << errors;  // the suggestion
  EXPECT_NE(errors.find("sweep.yaml:5:33: sedimentation.max_steps"), std::string::npos) << errors;
  EXPECT_NE(errors.find("and 1 more"), std::string::npos) << errors;

  plan = load("base: scenarios/base.yaml\ngrid: {medum.seed: [1]}\n", errors);
  ASSERT_FALSE(plan);
  EXPECT_NE(errors.find("sweep.yaml:2:8: grid: 'medum.seed': a scenario has no section"),
            std::string::npos)
      << errors;
  plan = load("base: scenarios/base.yaml\ngrid: {box.seed: []}\n", errors);
  EXPECT_NE(errors.find("must be a non-empty list"), std::string::npos) << errors;
  plan = load("base: scenarios/base.yaml\ngrid: {box.seed: [1]}\nruns: [{box.seed: 2}]\n", errors);
  EXPECT_NE(errors.find("is also a grid key"), std::string::npos) << errors;
  plan = load("base: scenarios/base.yaml\nruns: [{name: a, box.seed: 1}, {name: a, box.seed: 2}]\n",
              errors);
  EXPECT_NE(errors.find("two runs are both named 'a'"), std::string::npos) << errors;
  plan = load("grid: {box.seed: [1]}\nlocal: {jobz: 2}\n", errors);
  EXPECT_NE(errors.find("missing required key 'base'"), std::string::npos) << errors;
  EXPECT_NE(errors.find("local.jobz"), std::string::npos) << errors;
  plan = load("base: scenarios/base.yaml\nslurm: {options: [account=x]}\n", errors);
  EXPECT_NE(errors.find("slurm.options[0]"), std::string::npos) << errors;
  plan = load("base: scenarios/base.yaml\nsummary: {stresses: [10 m]}\n", errors);
  EXPECT_NE(errors.find("summary.stresses[0]"), std::string::npos) << errors;

  // The base's own errors come with the base's file and line.
  write("scenarios/bad.yaml", "platelets: {count: -3}\n");
  plan = load("base: scenarios/bad.yaml\n", errors);
  ASSERT_FALSE(plan);
  EXPECT_NE(errors.find("sweep.yaml:1:7: base: the base scenario is not valid"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("bad.yaml:1:"), std::string::npos) << errors;
  plan = load("base: scenarios/none.yaml\n", errors);
  EXPECT_NE(errors.find("cannot open the file"), std::string::npos) << errors;
}

TEST_F(SweepPlanTest, FolderRefusesAChangedSweepAndReadsItsPlanBack) {
  std::string errors;
  const auto plan =
      load("base: scenarios/base.yaml\ngrid: {box.seed: [1, 2]}\nsummary: {stresses: [10 kPa]}\n",
           errors);
  ASSERT_TRUE(plan) << errors;
  const SweepFolder folder{(dir_ / "out").string()};
  EXPECT_EQ(preparePlan(*plan, folder, "text"), "");
  EXPECT_EQ(preparePlan(*plan, folder, "text"), "");  // again: the same sweep
  std::string error;
  const auto back = readFolderPlan(folder, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->name, "sweep");
  ASSERT_EQ(back->runs.size(), 2u);
  EXPECT_EQ(back->runs[1].name, "seed-2");
  EXPECT_EQ(back->runs[1].values[0], (std::pair<std::string, std::string>{"box.seed", "2"}));
  EXPECT_EQ(back->stressesKPa, std::vector<double>{10.0});
  EXPECT_TRUE(fs::exists(folder.input("seed-1")));

  // A changed base changes the runs' inputs: refused, nothing rewritten.
  write("scenarios/base.yaml", kBase + "rest: {check_every: 25}\n");
  const auto changed = load("base: scenarios/base.yaml\ngrid: {box.seed: [1, 2]}\n", errors);
  ASSERT_TRUE(changed) << errors;
  const std::string before = [&] {
    std::ifstream in(folder.input("seed-1"));
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  EXPECT_NE(preparePlan(*changed, folder, "text").find("differs"), std::string::npos);
  std::ifstream in(folder.input("seed-1"));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), before);

  // A folder holding something else is refused.
  fs::create_directories(dir_ / "other");
  std::ofstream(dir_ / "other/file") << "x";
  EXPECT_NE(preparePlan(*plan, SweepFolder{(dir_ / "other").string()}, "t").find("no sweep"),
            std::string::npos);
}

TEST_F(SweepPlanTest, RunStatesFromFolderCheckpointAndTaskRecord) {
  const SweepFolder folder{(dir_ / "out").string()};
  fs::create_directories(folder.runDir("a"));
  fs::create_directories(dir_ / "out/tasks");
  EXPECT_EQ(inspectRun(folder, "a", nullptr).state, RunState::Pending);

  std::ofstream(folder.runDir("a") + "/checkpoint.bin") << "x";
  EXPECT_EQ(inspectRun(folder, "a", nullptr).state, RunState::Interrupted);

  TaskRecord r;
  r.state = "running";
  r.host = hostName();
  r.pid = ::getpid();  // alive
  writeTaskRecord(folder.task("a"), r);
  EXPECT_EQ(inspectRun(folder, "a", nullptr).state, RunState::Running);
  // Under Slurm the queue decides: not queued means the task died.
  r.slurmJob = "12_3";
  writeTaskRecord(folder.task("a"), r);
  const std::set<std::string> queued{"12_3"}, empty;
  EXPECT_EQ(inspectRun(folder, "a", &queued).state, RunState::Running);
  EXPECT_EQ(inspectRun(folder, "a", &empty).state, RunState::Interrupted);

  r.state = "exited";
  r.exitStatus = 3;
  r.attempt = 2;
  writeTaskRecord(folder.task("a"), r);
  const RunStatus failed = inspectRun(folder, "a", nullptr);
  EXPECT_EQ(failed.state, RunState::Failed);
  EXPECT_EQ(failed.exitStatus, 3);
  EXPECT_EQ(failed.attempts, 2);
  EXPECT_NE(failed.detail.find("guard"), std::string::npos);
  r.exitStatus = 130;
  writeTaskRecord(folder.task("a"), r);
  EXPECT_EQ(inspectRun(folder, "a", nullptr).state, RunState::Interrupted);
  r.exitStatus = 0;  // exit 0 and no summary.json: not finished
  writeTaskRecord(folder.task("a"), r);
  EXPECT_EQ(inspectRun(folder, "a", nullptr).state, RunState::Failed);

  std::ofstream(folder.runDir("a") + "/summary.json") << "{}";
  EXPECT_EQ(inspectRun(folder, "a", nullptr).state, RunState::Finished);
  const auto back = readTaskRecord(folder.task("a"));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->slurmJob, "12_3");
  EXPECT_EQ(back->attempt, 2);
}

TEST_F(SweepPlanTest, SummaryTableFromRunFolders) {
  FolderPlan plan;
  plan.name = "s";
  plan.keys = {"box.seed"};
  plan.stressesKPa = {10, 1000};
  plan.runs = {{"done", {{"box.seed", "1"}}},
               {"sed-only", {{"box.seed", "2"}}},
               {"waiting", {{"box.seed", "3, with a comma"}}}};
  const SweepFolder folder{(dir_ / "out").string()};
  fs::create_directories(folder.runDir("done"));
  fs::create_directories(folder.runDir("sed-only"));
  std::ofstream(folder.runDir("done") + "/summary.json")
      << "{\"e_sedimentation\": 15.5, \"sedimentation_at_rest\": false, \"sedimentation_steps\": "
         "400, \"compression_levels\": 2, \"compression_levels_converged\": 1, "
         "\"compression_index_Cc\": null, \"steps\": 600, \"wall_time_s\": 1.5, \"threads\": 2, "
         "\"levels\": [{\"target_kPa\": 10, \"e\": 12.5, \"CN\": 3.1, \"IF\": 0.4, "
         "\"converged\": false}, {\"target_kPa\": 1000, \"e\": 4.25, \"CN\": 5.5, \"IF\": 0.8, "
         "\"converged\": true}]}\n";
  std::ofstream(folder.runDir("done") + "/sedimentation.csv")
      << "state,e,CN,CN_contact,IF\na,1,2.5,1,0.3\n"
      << "b,1,2.75,1.5,0.35\n";
  std::ofstream(folder.runDir("sed-only") + "/summary.json")
      << "{\"e_sedimentation\": 9, \"sedimentation_at_rest\": true, \"compression_levels\": 0, "
         "\"levels\": []}\n";
  std::ofstream(folder.runDir("sed-only") + "/sedimentation.csv") << "CN,IF\n4,0.5\n";
  const SummaryTable t = gatherSummary(plan, folder, nullptr);
  EXPECT_EQ(t.finished, 2);
  EXPECT_EQ(t.unfinished, 1);
  auto cell = [&](std::size_t row, const std::string& column) {
    for (std::size_t c = 0; c < t.header.size(); ++c)
      if (t.header[c] == column) return t.rows[row][c];
    ADD_FAILURE() << "no column " << column;
    return std::string();
  };
  EXPECT_EQ(cell(0, "box.seed"), "1");
  EXPECT_EQ(cell(0, "e_sedimentation"), "15.5");
  EXPECT_EQ(cell(0, "sedimentation_at_rest"), "0");
  EXPECT_EQ(cell(0, "CN_sedimentation"), "2.75");  // the last row
  EXPECT_EQ(cell(0, "CN_contact_sedimentation"), "1.5");
  EXPECT_EQ(cell(0, "e_10kPa"), "12.5");
  EXPECT_EQ(cell(0, "at_rest_10kPa"), "0");
  EXPECT_EQ(cell(0, "e_1MPa"), "4.25");
  EXPECT_EQ(cell(0, "at_rest_1MPa"), "1");
  EXPECT_EQ(cell(0, "Cc"), "");  // null: no converged levels above 100 kPa
  EXPECT_EQ(cell(0, "final_state"), "1000 kPa");
  EXPECT_EQ(cell(0, "CN_final"), "5.5");
  EXPECT_EQ(cell(0, "wall_time_s"), "1.5");
  EXPECT_EQ(cell(1, "final_state"), "sedimentation");
  EXPECT_EQ(cell(1, "final_at_rest"), "1");
  EXPECT_EQ(cell(1, "IF_final"), "0.5");
  EXPECT_EQ(cell(2, "state"), "pending");
  EXPECT_EQ(cell(2, "e_sedimentation"), "");
  const std::string csv = toCsv(t);
  EXPECT_NE(csv.find(",\"3, with a comma\","), std::string::npos) << csv;
  EXPECT_EQ(stressLabel(562.341), "562.341kPa");
  EXPECT_EQ(stressLabel(10000), "10MPa");
}

// The sweep reuses the base's parsed tree for every run: reading a scenario must not change
// it (the level-order check once assigned through a node handle and turned [1 kPa, 10 kPa,
// 100 kPa] into three aliases of one level).
TEST(ScenarioReader, LeavesTheParsedTreeAlone) {
  const YAML::Node root =
      YAML::Load("platelets: {count: 20}\ncompression: {levels: [1 kPa, 10 kPa, 5 kPa]}\n");
  YAML::Emitter before;
  before << root;
  Diagnostics d("base.yaml");
  EXPECT_FALSE(scenarioConfigFromYaml(root, "base.yaml", d));
  YAML::Emitter after;
  after << root;
  EXPECT_EQ(std::string(after.c_str()), std::string(before.c_str()));
  EXPECT_NE(d.format().find("must be greater than the previous level \"10 kPa\", got \"5 kPa\""),
            std::string::npos)
      << d.format();
}

TEST(SweepSlurm, JobScriptAndQueue) {
  SlurmOptions o;
  o.partition = "debug";
  o.time = "01:00:00";
  o.cpusPerTask = 2;
  o.memory = "4G";
  o.maxConcurrent = 3;
  o.options = {"--account=clay"};
  const std::string s =
      jobScript("salinity", o, "/data/my sweep", "/opt/claydem", {"seed-1", "seed-2"});
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* line :
       {"#SBATCH --job-name=claydem-salinity\n", "#SBATCH --array=0-1%3\n",
        "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=debug\n", "#SBATCH --time=01:00:00\n",
        "#SBATCH --mem=4G\n", "#SBATCH --account=clay\n", "runs=(seed-1 seed-2)\n",
        "exec /opt/claydem sweep --task '/data/my sweep' \"${runs[$SLURM_ARRAY_TASK_ID]}\" "
        "--threads \"${SLURM_CPUS_PER_TASK:-2}\"\n"})
    EXPECT_NE(s.find(line), std::string::npos) << line << "\n" << s;
  // Every #SBATCH line comes before the first command.
  EXPECT_LT(s.rfind("#SBATCH"), s.find("set -euo"));
  EXPECT_EQ(shellWord("it's"), "'it'\\''s'");

  const auto q =
      parseSqueue("12_0 RUNNING\n12_1 PENDING\n12_[2-4] PENDING\nnoise\n7_3 COMPLETING\n");
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.at("12_0"), "RUNNING");
  EXPECT_EQ(q.at("7_3"), "COMPLETING");
  EXPECT_EQ(q.count("12_[2-4]"), 0u);
}

TEST(SweepNames, FragmentsOfValues) {
  EXPECT_EQ(nameFragment("0.16 mol/L"), "0.16mol-L");
  EXPECT_EQ(nameFragment("1e-9"), "1e-9");
  EXPECT_EQ(nameFragment("\"quoted\" (x)"), "quotedx");
  EXPECT_EQ(nameFragment("()"), "");
}

}  // namespace
}  // namespace claydem::engine::sweep
