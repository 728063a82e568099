// `claydem pair` end to end (SPEC 12): the CSV's columns and rows match the library, bad
// input exits with status 2 and writes nothing.
#include <gtest/gtest.h>
#include <omp.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/config/pair_config.hpp"
#include "engine/pair_sweep.hpp"

namespace claydem {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string err;
};

CliRun runCli(const std::string& args) {
  const fs::path errFile =
      fs::temp_directory_path() / ("claydem_cli_err_" + std::to_string(::getpid()));
  const std::string command =
      std::string(CLAYDEM_CLI_PATH) + " " + args + " 2> " + errFile.string() + " > /dev/null";
  const int raw = std::system(command.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(errFile);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  fs::remove(errFile);
  return r;
}

fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("claydem_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

const std::string kInput = std::string(CLAYDEM_SOURCE_DIR) + "/tests/support/pair/cli_small.yaml";

TEST(CliPair, WritesTheSpecColumnsAndTheLibraryValues) {
  const fs::path out = freshDir("ok");
  const CliRun r = runCli("pair " + kInput + " --out " + out.string() + " --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = readCsv(out / "pair.csv");
  ASSERT_EQ(rows.size(), 1u + 3 * 4);
  const std::vector<std::string> header = {"theta_deg", "gap_nm", "F_dl_N", "F_vdw_N", "F_mech_N",
                                           "F_net_N",   "F1x_N",  "F1y_N",  "F1z_N",   "M1x_Nm",
                                           "M1y_Nm",    "M1z_Nm", "F2x_N",  "F2y_N",   "F2z_N",
                                           "M2x_Nm",    "M2y_Nm", "M2z_Nm"};
  EXPECT_EQ(rows[0], header);

  engine::Diagnostics diagnostics(kInput);
  const auto config = engine::loadPairConfig(kInput, diagnostics);
  ASSERT_TRUE(config) << diagnostics.format();
  omp_set_num_threads(1);  // the CLI ran with 2 threads: the bytes must not depend on it
  const auto expected = engine::runPairSweep(*config);
  const auto csv = engine::pairSweepCsv(expected);
  std::ifstream in(out / "pair.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), csv);  // identical bytes with 2 threads in the CLI and 1 here
  // theta-major, gap-minor; theta 80 deg uses the cuboid and is attractive at 0.5 nm.
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(rows[1][1], "0.5");
  EXPECT_EQ(rows[2][1], "1");
  EXPECT_EQ(rows[9][0], "80");
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size());
    const double net = std::stod(rows[i][5]);
    EXPECT_NEAR(net, std::stod(rows[i][2]) + std::stod(rows[i][3]) + std::stod(rows[i][4]),
                1e-9 * std::abs(net) + 1e-30);
    EXPECT_EQ(std::stod(rows[i][8]), net);
    EXPECT_NEAR(std::stod(rows[i][14]), -net, 1e-12 * std::abs(net) + 1e-30);
  }
  EXPECT_TRUE(fs::exists(out / "resolved.yaml"));
  const auto details = readCsv(out / "pair_details.csv");
  ASSERT_EQ(details.size(), rows.size());
  EXPECT_EQ(details[0], (std::vector<std::string>{"theta_deg", "gap_nm", "net_distance_nm",
                                                  "pair_theta_deg", "vdw_scheme"}));
  for (size_t i = 1; i < details.size(); ++i) {
    EXPECT_EQ(details[i][0], rows[i][0]);
    EXPECT_EQ(details[i][4], std::stod(details[i][0]) > 73 ? "cuboid" : "midplane");
    // The net distance is never below the gap (the lowest vertex is `gap` above the plane).
    EXPECT_GE(std::stod(details[i][2]), std::stod(details[i][1]) - 1e-9);
  }
  fs::remove_all(out);
}

TEST(CliPair, BadInputExitsWithTwoAndWritesNothing) {
  const fs::path dir = freshDir("bad");
  fs::create_directories(dir);
  const fs::path input = dir / "bad.yaml";
  {
    std::ofstream f(input);
    f << "pair:\n"
         "  platelet_1: {polygon: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]], polygon_unit: um, "
         "thickness: -0.06 um}\n"
         "  platelet_2: {polygon: [[0, 0], [1, 0], [0, 1]], polygon_unit: um, thikness: 0.06 um}\n"
         "  theta_deg: [0]\n"
         "  gap_nm: [1]\n";
  }
  const fs::path out = dir / "out";
  const CliRun r = runCli("pair " + input.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(r.err.find(input.string() + ":2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("thikness"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'thickness'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("convex"), std::string::npos) << r.err;
  EXPECT_EQ(runCli("pair " + input.string()).status, 2);  // no --out
  EXPECT_EQ(runCli("frobnicate").status, 2);
  EXPECT_EQ(runCli("--version").status, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace claydem
