// Replays inputs through the property of the fuzz_pair_kernels fuzzer
// (tools/fuzz/pair_kernel_check.hpp): the committed seed placements and every input saved
// under tests/support/fuzz/pair_kernels/. Each decodes into two platelets, poses, a medium and
// interaction options; invalid ones must be refused cleanly, valid ones must give finite
// forces that balance linear and angular momentum.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "engine/config/pair_config.hpp"
#include "support/files.hpp"
#include "tools/fuzz/pair_kernel_check.hpp"

namespace claydem::fuzz {
namespace {

using testing_support::filesIn;
using testing_support::readFile;

const std::filesystem::path kSource = CLAYDEM_SOURCE_DIR;

// The seeds must reach the laws as make_kernel_seeds.py intends: if the decoder and the
// generator drift apart, fuzzing would start from refused inputs.
TEST(FuzzRegressionKernels, SeedPlacementsHoldAndReachTheLaws) {
  const std::vector<std::filesystem::path> seeds =
      filesIn(kSource / "tools/fuzz/corpus/pair_kernels");
  ASSERT_EQ(seeds.size(), 10u);
  int evaluated = 0, overlaps = 0, contacts = 0, cuboids = 0, parallel = 0, perpendicular = 0;
  for (const std::filesystem::path& seed : seeds) {
    KernelReach reach;
    EXPECT_EQ(checkPairKernels(readFile(seed), &reach), "") << seed;
    EXPECT_TRUE(reach.evaluated) << seed;
    evaluated += reach.evaluated;
    overlaps += reach.overlap;
    contacts += reach.contact;
    cuboids += reach.cuboid;
    parallel += reach.evaluated && reach.theta == 0;
    perpendicular += reach.evaluated && std::abs(reach.theta - std::numbers::pi / 2) < 1e-12;
    const std::string name = seed.stem().string();
    // d_m and the cut-off are encoded as 16-bit log-scale fractions: within 1e-4 relative.
    if (name == "parallel_at_contact") {
      EXPECT_NEAR(reach.distance, 0.9, 1e-4);
    }
    if (name == "parallel_at_cutoff") {
      EXPECT_NEAR(reach.distance, 10.0, 1e-3);
    }
  }
  EXPECT_EQ(evaluated, 10);
  EXPECT_GE(overlaps, 2);  // parallel_overlap, same_centroid
  EXPECT_GE(contacts, 4);
  EXPECT_GE(cuboids, 1);
  EXPECT_GE(parallel, 3);
  EXPECT_GE(perpendicular, 1);
}

TEST(FuzzRegressionKernels, SavedFuzzInputsHold) {
  const std::vector<std::filesystem::path> saved =
      filesIn(kSource / "tests/support/fuzz/pair_kernels");
  EXPECT_GE(saved.size(), 1u);
  for (const std::filesystem::path& input : saved) {
    EXPECT_EQ(checkPairKernels(readFile(input)), "") << input;
  }
}

// Finding 1 (docs/hardening.md): two octagons, exactly perpendicular, placed by bisection at
// net distance 0. The prism GJK reports touching, Bullet's EPA fails, and the
// separating-axis fallback returns support vertices ~130 nm apart as pointOn1/pointOn2, so
// pointOn1 - pointOn2 != d n, and the contact point (their midpoint, pair_interaction.cpp)
// lies far from where the platelets touch. Forces stay finite and balanced (the fuzzer
// checks that for this path too). Fixed: the fallback now returns the support features'
// centroids at a common lateral position, so pointOn1 - pointOn2 = d n.
TEST(FuzzRegressionKernels, SeparatingAxisFallbackGivesClosestPoints) {
  KernelReach reach;
  const std::string input =
      readFile(kSource / "tests/support/fuzz/pair_kernels/separating_axis_points_apart.bin");
  EXPECT_EQ(checkPairKernels(input, &reach), "");
  ASSERT_TRUE(reach.evaluated);
  EXPECT_TRUE(reach.pointsConsistent) << "separating-axis fallback: " << reach.separatingAxis;
}

// Finding 2 (docs/hardening.md): `interaction.mechanical_gap: 0 nm` is accepted (the loader
// requires >= 0), but then an overlapping pair has h = max(d_n, d_m) = 0 in evaluatePairStep's
// stiffness estimate, 0 * (2 / h) = NaN, and a NaN stiffness gives a NaN time step. Either
// the loader refuses d_m = 0 or the stiffness stays finite. Fixed: h has the floor
// kMinSeparation (physics/laws/separation_floor.hpp), d_m = 0 stays a valid input.
TEST(FuzzRegressionKernels, ZeroMechanicalGapGivesFiniteStiffnessOrIsRefused) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("claydem_zero_gap_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << "pair:\n"
                         "  platelet_1: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]], "
                         "polygon_unit: um, thickness: 40 nm}\n"
                         "  platelet_2: {polygon: [[0, 0], [1, 0], [1, 1], [0, 1]], "
                         "polygon_unit: um, thickness: 40 nm}\n"
                         "  theta_deg: [0]\n"
                         "  gap_nm: [1]\n"
                         "interaction: {mechanical_gap: 0 nm}\n";
  engine::Diagnostics diagnostics(file.string());
  const std::optional<engine::PairSweepConfig> config =
      engine::loadPairConfig(file.string(), diagnostics);
  std::filesystem::remove(file);
  if (!config) {
    EXPECT_NE(diagnostics.format().find("mechanical_gap"), std::string::npos);
    return;
  }
  const geometry::Prism& p = *config->platelet1;
  const geometry::ConvexHull hull(p);
  Pose pose1, pose2;
  pose1.position = Vec3(100, 50, 10);  // 30 nm of overlap across the facets
  const geometry::ClosestPoints cp = geometry::prismClosestPoints(hull, pose1, hull, pose2);
  ASSERT_TRUE(cp.valid);
  ASSERT_LT(cp.distance, 0);
  const physics::Medium medium(config->medium);
  physics::ContactHistory history;
  const physics::PairStepForces f = physics::evaluatePairStep(
      {&p, pose1}, {&p, pose2}, cp, medium, config->interaction,
      physics::pairContactParams(config->interaction, p, p), physics::PairMotion{}, history);
  EXPECT_TRUE(std::isfinite(f.stiffness)) << f.stiffness;
  EXPECT_TRUE(f.force1.allFinite());
}

TEST(FuzzKernelDecoder, ReadsPastTheEndAsZerosAndHitsRangeEnds) {
  ByteReader in(std::string_view("\xff\xff\x00\x00", 4));
  EXPECT_EQ(in.range(2.0, 5.0), 5.0);
  EXPECT_EQ(in.range(2.0, 5.0), 2.0);
  EXPECT_EQ(in.u8(), 0);
  EXPECT_EQ(in.raw(), 0.0);
  // Empty input: every field zero, the raw-coordinate polygon of zeros is refused cleanly.
  EXPECT_EQ(checkPairKernels(""), "");
}

}  // namespace
}  // namespace claydem::fuzz
