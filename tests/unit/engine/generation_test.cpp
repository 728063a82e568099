// engine/protocol/generation: the initial cloud of SPEC 10 (paper 2.5). Reproducible from
// the seed, the requested void ratio exactly, no platelet closer than minGap to another (brute
// force over all pairs with the exact prism GJK) or to a wall, uniform template and
// orientation draws, a clear failure when the request is impossible, and fast enough for
// the paper's assemblies.
#include "engine/protocol/generation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "geometry/prism_distance.hpp"
#include "geometry/templates.hpp"

namespace claydem::engine {
namespace {

const std::vector<geometry::Prism>& templates() {
  static const std::vector<geometry::Prism> t = geometry::paperTemplates();
  return t;
}

bool bitwiseEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool bitwiseEqual(const Configuration& a, const Configuration& b) {
  if (a.size() != b.size() || a.templateIds != b.templateIds) return false;
  for (int k = 0; k < 3; ++k) {
    if (!bitwiseEqual(a.box.lower[k], b.box.lower[k])) return false;
    if (!bitwiseEqual(a.box.upper[k], b.box.upper[k])) return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (!bitwiseEqual(a.positions[i][k], b.positions[i][k])) return false;
    }
    for (int k = 0; k < 4; ++k) {
      if (!bitwiseEqual(a.orientations[i].coeffs()[k], b.orientations[i].coeffs()[k])) return false;
    }
  }
  return true;
}

Configuration generate(const GenerationParams& params) {
  Result<Configuration> result = generateAssembly(templates(), params);
  EXPECT_TRUE(result.ok()) << result.error();
  return std::move(result).value();
}

TEST(RandomTest, UniformIsInHalfOpenUnitInterval) {
  Random random(7);
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = random.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(RandomTest, SameSeedSameStreamDifferentSeedDifferent) {
  Random a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(RandomTest, BelowNeverReturnsNAndCoversTheRange) {
  Random random(3);
  for (int n : {1, 2, 3, 7, 9, 1000, 2147483647}) {
    std::vector<int> seen(std::min(n, 1000), 0);
    for (int i = 0; i < 20000; ++i) {
      const int k = random.below(n);
      ASSERT_GE(k, 0);
      ASSERT_LT(k, n);
      if (k < static_cast<int>(seen.size())) seen[k] = 1;
    }
    if (n <= 9) {
      for (int k = 0; k < n; ++k) EXPECT_TRUE(seen[k]) << "n = " << n << ", k = " << k;
    }
  }
  EXPECT_THROW(random.below(0), std::invalid_argument);
}

// Chi-square over 9 bins (8 degrees of freedom): mean 8, standard deviation 4; 40 is far
// beyond the 99.999 % quantile (~37).
TEST(RandomTest, BelowIsUniform) {
  Random random(11);
  const int bins = 9, draws = 90000;
  std::vector<int> count(bins, 0);
  for (int i = 0; i < draws; ++i) ++count[random.below(bins)];
  double chi2 = 0;
  const double expected = static_cast<double>(draws) / bins;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 40.0);
}

// Haar measure: the normal n = R e_z is uniform on the sphere, so <n_z^2> = 1/3 and <n> = 0;
// also the quaternions are unit with w >= 0.
TEST(RandomTest, OrientationsAreUniformUnitAndCanonical) {
  Random random(5);
  const int n = 20000;
  double nz2 = 0;
  Vec3 mean = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Quat q = random.orientation();
    ASSERT_NEAR(q.norm(), 1.0, 1e-14);
    ASSERT_GE(q.w(), 0.0);
    const Vec3 normal = q * Vec3::UnitZ();
    nz2 += normal.z() * normal.z();
    mean += normal;
  }
  EXPECT_NEAR(nz2 / n, 1.0 / 3.0, 0.01);
  EXPECT_LT((mean / n).norm(), 0.03);
}

TEST(GenerationTest, AutomaticLateralSizeIsThreeLargestDiameters) {
  double largest = 0;
  for (const auto& prism : templates()) {
    for (const Vec2& v : prism.polygon().vertices()) largest = std::max(largest, v.norm());
  }
  EXPECT_DOUBLE_EQ(automaticLateralSize(templates()), 6.0 * largest);
  // Area 0.64 um^2 at aspect ratio 1.4: the long half-axis is ~540 nm.
  EXPECT_GT(automaticLateralSize(templates()), 3000.0);
  EXPECT_LT(automaticLateralSize(templates()), 3500.0);
}

TEST(GenerationTest, SameSeedIsBitwiseIdenticalDifferentSeedDiffers) {
  GenerationParams params;
  params.count = 300;
  params.seed = 17;
  const Configuration a = generate(params);
  const Configuration b = generate(params);
  EXPECT_TRUE(bitwiseEqual(a, b));
  params.seed = 18;
  const Configuration c = generate(params);
  EXPECT_FALSE(bitwiseEqual(a, c));
  EXPECT_NE(a.positions[0], c.positions[0]);
}

TEST(GenerationTest, BoxHasTheRequestedVoidRatio) {
  for (double e : {21.0, 15.0, 40.0}) {
    GenerationParams params;
    params.count = 200;
    params.voidRatio = e;
    params.seed = 2;
    const Configuration config = generate(params);
    double solid = 0;
    for (int id : config.templateIds) {
      solid += templates()[id].polygon().area() * templates()[id].thickness();
    }
    const double voidRatio = (config.box.volume() - solid) / solid;
    EXPECT_NEAR(voidRatio, e, 1e-12 * e);
    EXPECT_EQ(config.box.lower, Vec3::Zero());
    EXPECT_DOUBLE_EQ(config.box.size().x(), automaticLateralSize(templates()));
    EXPECT_DOUBLE_EQ(config.box.size().y(), config.box.size().x());
  }
}

TEST(GenerationTest, ExplicitLateralSizeIsUsed) {
  GenerationParams params;
  params.count = 100;
  params.lateralSize = 4000;
  const Configuration config = generate(params);
  EXPECT_EQ(config.box.size().x(), 4000.0);
  EXPECT_EQ(config.box.size().y(), 4000.0);
}

// Every pair, exactly: no neighbour search in the test.
TEST(GenerationTest, NoPlateletCloserThanMinGapToAnotherOrToAWall) {
  GenerationParams params;
  params.count = 300;
  params.seed = 9;
  const Configuration config = generate(params);
  ASSERT_EQ(config.size(), 300u);
  ASSERT_EQ(config.templateIds.size(), 300u);
  ASSERT_EQ(config.orientations.size(), 300u);
  const double gap = params.minGap;
  int closePairs = 0;  // pairs whose bounding spheres overlap: the exact test mattered
  double smallest = 1e300;
  for (std::size_t i = 0; i < config.size(); ++i) {
    const auto& pi = templates()[config.templateIds[i]];
    EXPECT_NEAR(config.orientations[i].norm(), 1.0, 1e-14);
    for (const Vec3& v : pi.vertices()) {
      const Vec3 w = config.pose(i).toWorld(v);
      EXPECT_TRUE((w.array() >= gap).all()) << "platelet " << i;
      EXPECT_TRUE(((config.box.upper - w).array() >= gap).all()) << "platelet " << i;
    }
    for (std::size_t j = i + 1; j < config.size(); ++j) {
      const auto& pj = templates()[config.templateIds[j]];
      const geometry::PrismGjkResult r = geometry::prismGjk(pi, config.pose(i), pj, config.pose(j));
      ASSERT_EQ(r.status, geometry::PrismGjkStatus::kSeparated) << i << " " << j;
      EXPECT_GE(r.points.distance, gap) << i << " " << j;
      smallest = std::min(smallest, r.points.distance);
      if ((config.positions[i] - config.positions[j]).norm() <
          pi.boundingRadius() + pj.boundingRadius()) {
        ++closePairs;
      }
    }
  }
  EXPECT_GT(closePairs, 0);
  EXPECT_LT(smallest, 10 * gap);  // the cloud is dense enough for neighbours to come close
}

// box.lateral: periodic: centroids anywhere in the cell along x and y, the floor and top
// gaps kept, and no platelet closer than minGap to any periodic image of another (brute force
// over the nine lateral images); platelets do cross the cell's sides (the check is not
// vacuous), and the draws are those of the walled cloud (same templates, same orientations).
TEST(GenerationTest, PeriodicCloudHasNoOverlapAcrossTheBoundary) {
  GenerationParams params;
  params.count = 200;
  params.seed = 4;
  params.voidRatio = 12.0;
  params.periodic = true;
  const Configuration config = generate(params);
  ASSERT_EQ(config.size(), 200u);
  EXPECT_TRUE(config.box.periodic);
  const double gap = params.minGap;
  const Vec3 size = config.box.size();
  int straddling = 0, closeAcross = 0;
  for (std::size_t i = 0; i < config.size(); ++i) {
    const auto& pi = templates()[config.templateIds[i]];
    const Vec3& x = config.positions[i];
    EXPECT_TRUE(x.x() >= 0 && x.x() < size.x() && x.y() >= 0 && x.y() < size.y()) << i;
    bool crosses = false;
    for (const Vec3& v : pi.vertices()) {
      const Vec3 w = config.pose(i).toWorld(v);
      EXPECT_GE(w.z(), gap) << "platelet " << i;
      EXPECT_GE(size.z() - w.z(), gap) << "platelet " << i;
      crosses = crosses || w.x() < 0 || w.x() > size.x() || w.y() < 0 || w.y() > size.y();
    }
    straddling += crosses ? 1 : 0;
    for (std::size_t j = i + 1; j < config.size(); ++j) {
      const auto& pj = templates()[config.templateIds[j]];
      for (int sx = -1; sx <= 1; ++sx) {
        for (int sy = -1; sy <= 1; ++sy) {
          Pose image = config.pose(j);
          image.position += Vec3(sx * size.x(), sy * size.y(), 0.0);
          if ((image.position - x).norm() > pi.boundingRadius() + pj.boundingRadius() + gap)
            continue;
          if (sx != 0 || sy != 0) ++closeAcross;
          const geometry::PrismGjkResult r = geometry::prismGjk(pi, config.pose(i), pj, image);
          ASSERT_EQ(r.status, geometry::PrismGjkStatus::kSeparated) << i << " " << j;
          EXPECT_GE(r.points.distance, gap) << i << " " << j << " image " << sx << " " << sy;
        }
      }
    }
  }
  EXPECT_GT(straddling, 10);
  EXPECT_GT(closeAcross, 10);
  GenerationParams walled = params;
  walled.periodic = false;
  const Configuration w = generate(walled);
  EXPECT_EQ(w.templateIds, config.templateIds);
  EXPECT_FALSE(w.box.periodic);
}

TEST(GenerationTest, APeriodicCellNarrowerThanAPlateletFails) {
  GenerationParams params;
  params.count = 3;
  params.periodic = true;
  params.lateralSize = 900.0;  // below two bounding radii plus the gap
  const Result<Configuration> r = generateAssembly(templates(), params);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("periodic"), std::string::npos) << r.error();
}

TEST(GenerationTest, TemplatesAreDrawnRoughlyUniformly) {
  GenerationParams params;
  params.count = 4500;
  params.seed = 4;
  // Only the template draws matter here; a wide, tall box makes the insertion cheap.
  params.voidRatio = 200;
  const Configuration config = generate(params);
  std::vector<int> count(templates().size(), 0);
  for (int id : config.templateIds) ++count[id];
  const double expected =
      static_cast<double>(params.count) / static_cast<double>(templates().size());
  double chi2 = 0;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 40.0);  // 8 degrees of freedom
}

TEST(GenerationTest, ImpossibleRequestFailsWithAMessage) {
  GenerationParams params;
  params.count = 100;
  params.voidRatio = 0.1;
  params.maxAttemptsPerPlatelet = 2000;
  const Result<Configuration> result = generateAssembly(templates(), params);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().find("could not place platelet"), std::string::npos) << result.error();
  EXPECT_NE(result.error().find("void ratio 0.1"), std::string::npos) << result.error();
  EXPECT_NE(result.error().find("larger lateral size"), std::string::npos) << result.error();
}

TEST(GenerationTest, BadParametersFailWithTheValue) {
  GenerationParams params;
  params.count = 0;
  Result<Configuration> result = generateAssembly(templates(), params);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().find("got 0"), std::string::npos) << result.error();
  params = {};
  params.voidRatio = -1;
  result = generateAssembly(templates(), params);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().find("got -1"), std::string::npos) << result.error();
  result = generateAssembly({}, GenerationParams{});
  EXPECT_FALSE(result.ok());
}

// 2000 platelets are placed (its speed is measured in tools/bench, BM_Generate: speed targets
// are benchmarks, never timed tests).
TEST(GenerationTest, TwoThousandPlateletsArePlaced) {
  GenerationParams params;
  params.count = 2000;
  const Configuration config = generate(params);
  EXPECT_EQ(config.size(), 2000u);
  EXPECT_EQ(config.positions.size(), 2000u);
  EXPECT_EQ(config.orientations.size(), 2000u);
}

}  // namespace
}  // namespace claydem::engine

namespace claydem::engine {
namespace {

// Custom template sets draw template k with probability w_k / sum w (issue 12); a bad weight
// list is refused; without weights the paper's uniform draw is unchanged.
TEST(GenerationTest, WeightedTemplateDraws) {
  GenerationParams params;
  params.count = 400;
  params.voidRatio = 60.0;
  params.seed = 3;
  params.templateWeights.assign(templates().size(), 1.0);
  params.templateWeights[2] = 9.0 * static_cast<double>(templates().size() - 1);  // 90 % of draws
  const Configuration config = generate(params);
  int twos = 0;
  for (int id : config.templateIds) twos += id == 2 ? 1 : 0;
  // Binomial(400, 0.9): mean 360, sd 6; 5 sd either side.
  EXPECT_GT(twos, 330);
  EXPECT_LT(twos, 390);
  EXPECT_TRUE(bitwiseEqual(generate(params).positions[7][0], config.positions[7][0]));

  params.templateWeights = {1.0, 2.0};
  EXPECT_NE(generateAssembly(templates(), params).error().find("2 weights for 9 templates"),
            std::string::npos);
  params.templateWeights.assign(templates().size(), 1.0);
  params.templateWeights[0] = 0.0;
  EXPECT_NE(generateAssembly(templates(), params).error().find("weights must be > 0"),
            std::string::npos);
}

}  // namespace
}  // namespace claydem::engine
