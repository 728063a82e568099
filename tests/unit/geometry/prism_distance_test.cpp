// Prism-specialised GJK (geometry/prism_distance) against exact analytic configurations,
// the independent brute force and Bullet's GJK on thousands of random near pairs
// (tests/support/prism_reference.hpp). Lengths in nm.
#include "geometry/prism_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "geometry/templates.hpp"
#include "support/closest_points_checks.hpp"
#include "support/prism_reference.hpp"

namespace claydem::geometry {
namespace {

using testing::AnalyticCase;
using testing::analyticCases;
using testing::axisAngle;
using testing::bruteForceDistance;
using testing::octagonPrism;
using testing::PairKind;
using testing::scientific;
using testing::signedDistanceToPrism;

// Required: 1e-6 nm. The GJK stops once its certified bounds are within 1e-9 nm, and is
// typically exact to ~1e-12 nm (rounding of ~1e3 nm coordinates).
constexpr double kDistanceTolerance = 1e-8;

using testing::expectConsistent;
using testing::kOnSolidTolerance;

// "pair k kind K": which random pair a failure is about.
std::string describe(std::size_t k, const testing::RandomPair& c) {
  return "pair " + std::to_string(k) + " kind " + std::to_string(static_cast<int>(c.kind));
}

std::vector<Prism> templateSet() {
  // The paper's nine templates at two sizes: ~950 nm wide x 40 nm and ~530 nm x 60 nm.
  std::vector<Prism> prisms = paperTemplates();
  for (const Prism& p : paperTemplates({0.2e6, 60.0})) prisms.push_back(p);
  return prisms;
}

TEST(PrismDistance, AnalyticDistancesAreExact) {
  double worst = 0, worstCertificate = 0;
  int maxIterations = 0;
  for (const AnalyticCase& c : analyticCases()) {
    const PrismGjkResult g = prismGjk(c.prism1, c.pose1, c.prism2, c.pose2);
    ASSERT_EQ(g.status, PrismGjkStatus::kSeparated) << c.name;
    const ClosestPoints& r = g.points;
    expectConsistent(r, c.prism1, c.pose1, c.prism2, c.pose2, c.name);
    EXPECT_NEAR(r.distance, c.distance, kDistanceTolerance) << c.name;
    EXPECT_LT((r.normal - c.normal).norm(), 1e-9) << c.name;
    EXPECT_LE(g.lowerBound, r.distance) << c.name;
    EXPECT_LE(r.distance - g.lowerBound, kPrismDistanceAccuracy) << c.name;
    if (c.uniquePoints) {
      EXPECT_LT((r.pointOn1 - c.pointOn1).norm(), 1e-6) << c.name;
      EXPECT_LT((r.pointOn2 - c.pointOn2).norm(), 1e-6) << c.name;
    }
    worst = std::max(worst, std::abs(r.distance - c.distance));
    maxIterations = std::max(maxIterations, g.iterations);
    worstCertificate = std::max(worstCertificate, r.distance - g.lowerBound);
  }
  RecordProperty("worst_distance_error_nm", scientific(worst));
  RecordProperty("worst_certificate_gap_nm", scientific(worstCertificate));
  RecordProperty("max_iterations", maxIterations);
}

// Thousands of random near pairs (gaps 0.5-10 nm): arbitrary orientations, near-parallel,
// exactly parallel and exactly perpendicular platelets, against the brute force and Bullet.
TEST(PrismDistance, RandomNearPairsMatchBruteForceAndBullet) {
  const std::vector<Prism> prisms = templateSet();
  std::vector<ConvexHull> hulls;
  for (const Prism& p : prisms) hulls.emplace_back(p);

  const auto pairs = testing::randomNearPairs(prisms, 4000, 7);
  double worstRef = 0, worstBullet = 0, worstNormal = 0, worstCertificate = 0;
  int bulletInvalid = 0;
  long long iterations = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto& c = pairs[k];
    const Prism& p1 = prisms[c.prism1];
    const Prism& p2 = prisms[c.prism2];
    const std::string what = describe(k, c);
    const auto ref = bruteForceDistance(p1, c.pose1, p2, c.pose2);
    ASSERT_NEAR(ref.distance, c.distance, 1e-9) << what;  // generator self-check

    const PrismGjkResult g = prismGjk(p1, c.pose1, p2, c.pose2);
    ASSERT_EQ(g.status, PrismGjkStatus::kSeparated) << what;
    expectConsistent(g.points, p1, c.pose1, p2, c.pose2, what);
    EXPECT_NEAR(g.points.distance, ref.distance, kDistanceTolerance) << what;
    EXPECT_LT((g.points.normal - ref.normal()).norm(), 1e-8) << what;
    worstRef = std::max(worstRef, std::abs(g.points.distance - ref.distance));
    worstNormal = std::max(worstNormal, (g.points.normal - ref.normal()).norm());
    EXPECT_LE(g.lowerBound, ref.distance + 1e-12) << what;  // the bound is a true bound
    worstCertificate = std::max(worstCertificate, g.points.distance - g.lowerBound);
    iterations += g.iterations;

    const ClosestPoints b = closestPoints(hulls[c.prism1], c.pose1, hulls[c.prism2], c.pose2);
    if (!b.valid) {
      ++bulletInvalid;
      continue;
    }
    EXPECT_NEAR(g.points.distance, b.distance, kDistanceTolerance) << what;
    EXPECT_LT((g.points.normal - b.normal).norm(), 1e-8) << what;
    worstBullet = std::max(worstBullet, std::abs(g.points.distance - b.distance));
  }
  // The checked Bullet adapter may refuse a query, but not often.
  EXPECT_LE(bulletInvalid, 4);
  RecordProperty("worst_error_vs_brute_force_nm", scientific(worstRef));
  RecordProperty("worst_error_vs_bullet_nm", scientific(worstBullet));
  RecordProperty("worst_normal_error", scientific(worstNormal));
  RecordProperty("bullet_invalid", bulletInvalid);
  RecordProperty("worst_certificate_gap_nm", scientific(worstCertificate));
  RecordProperty("mean_iterations",
                 scientific(static_cast<double>(iterations) / static_cast<double>(pairs.size())));
}

// A DEM step later: prism 1 turned by 0.01 deg about a random axis and moved by 0.05 nm
// (at most ~0.13 nm at the rim, so a 0.5 nm gap stays open).
Pose nextStep(const Pose& pose, std::mt19937_64& rng) {
  Pose p = pose;
  p.orientation =
      (axisAngle(testing::randomUnitVector(rng), 0.01 * std::numbers::pi / 180) * pose.orientation)
          .normalized();
  p.position += 0.05 * testing::randomUnitVector(rng);
  return p;
}

// The simplex cache (the last query's closest features) changes the path, not the answer,
// and cuts the search to about one support query.
TEST(PrismDistance, SimplexCacheGivesSameAnswerInFewerIterations) {
  const std::vector<Prism> prisms = templateSet();
  const auto pairs = testing::randomNearPairs(prisms, 1000, 11);
  std::mt19937_64 rng(5);
  long long cold = 0, warm = 0;
  for (const auto& c : pairs) {
    const Prism& p1 = prisms[c.prism1];
    const Prism& p2 = prisms[c.prism2];
    PrismGjkCache cache;
    ASSERT_EQ(prismGjk(p1, c.pose1, p2, c.pose2, &cache).status, PrismGjkStatus::kSeparated);
    ASSERT_GT(cache.count, 0);
    ASSERT_LE(cache.count, 3);
    const Pose moved = nextStep(c.pose1, rng);
    const PrismGjkResult g0 = prismGjk(p1, moved, p2, c.pose2);
    const PrismGjkResult g1 = prismGjk(p1, moved, p2, c.pose2, &cache);
    ASSERT_EQ(g0.status, PrismGjkStatus::kSeparated);
    ASSERT_EQ(g1.status, PrismGjkStatus::kSeparated);
    EXPECT_NEAR(g1.points.distance, g0.points.distance, 1e-10);
    EXPECT_LT((g1.points.normal - g0.points.normal).norm(), 1e-9);
    cold += g0.iterations;
    warm += g1.iterations;
  }
  EXPECT_LT(2 * warm, cold);
  RecordProperty("mean_iterations_cold",
                 scientific(static_cast<double>(cold) / static_cast<double>(pairs.size())));
  RecordProperty("mean_iterations_warm",
                 scientific(static_cast<double>(warm) / static_cast<double>(pairs.size())));
}

// A cache that does not fit (ids out of range) is ignored; one from another pair (valid
// ids, wrong features) only costs iterations. Either way the answer is the cold one.
TEST(PrismDistance, ForeignCacheDoesNotChangeTheAnswer) {
  const std::vector<Prism> prisms = templateSet();
  const auto pairs = testing::randomNearPairs(prisms, 200, 13);
  for (std::size_t k = 0; k + 1 < pairs.size(); ++k) {
    const auto& c = pairs[k];
    const Prism& p1 = prisms[c.prism1];
    const Prism& p2 = prisms[c.prism2];
    const PrismGjkResult g0 = prismGjk(p1, c.pose1, p2, c.pose2);
    ASSERT_EQ(g0.status, PrismGjkStatus::kSeparated);

    PrismGjkCache foreign;  // the next pair's closest features
    const auto& d = pairs[k + 1];
    prismGjk(prisms[d.prism1], d.pose1, prisms[d.prism2], d.pose2, &foreign);
    const PrismGjkResult g1 = prismGjk(p1, c.pose1, p2, c.pose2, &foreign);
    ASSERT_EQ(g1.status, PrismGjkStatus::kSeparated);
    EXPECT_NEAR(g1.points.distance, g0.points.distance, 1e-10);

    PrismGjkCache garbage;
    garbage.count = 3;
    garbage.idA = {0, 99, -1, 0};
    garbage.idB = {1, 2, 3, 0};
    const PrismGjkResult g2 = prismGjk(p1, c.pose1, p2, c.pose2, &garbage);
    ASSERT_EQ(g2.status, PrismGjkStatus::kSeparated);
    EXPECT_EQ(g2.iterations, g0.iterations);  // ignored: the cold path exactly
    EXPECT_EQ(g2.points.distance, g0.points.distance);
    EXPECT_GT(garbage.count, 0);  // refilled
  }
}

// Overlap: the prism GJK declines (kTouching) and prismClosestPoints returns the penetration
// depth. Prism 1 sunk by delta into prism 2 with the facets stacked: depth delta along +z.
TEST(PrismDistance, OverlapGivesThePenetrationDepth) {
  const Prism lower = octagonPrism(450, 40);
  const Prism upper = octagonPrism(400, 50, 0.3);
  const ConvexHull h1(upper), h2(lower);
  for (double delta : {0.05, 0.5, 2.0}) {
    Pose pose1, pose2;
    pose1.position = Vec3(60, -35, 0.5 * (40 + 50) - delta);
    pose1.orientation = axisAngle(Vec3::UnitZ(), 0.4);
    EXPECT_EQ(prismGjk(upper, pose1, lower, pose2).status, PrismGjkStatus::kTouching);
    for (const ClosestPoints& r : {prismClosestPoints(h1, pose1, h2, pose2),
                                   prismClosestPoints(upper, pose1, lower, pose2)}) {
      ASSERT_TRUE(r.valid) << delta;
      EXPECT_NEAR(r.distance, -delta, 1e-6) << delta;
      EXPECT_LT((r.normal - Vec3::UnitZ()).norm(), 1e-6) << delta;
    }
  }
}

// The separating axes against Bullet's EPA and against the definition of the penetration
// depth, on overlapping pairs of all four kinds (arbitrary, near-parallel, parallel and
// perpendicular) from 1e-3 to 20 nm deep: the random near pairs above, prism 1 then moved
// by its gap plus delta against the closest-point direction N (so that it overlaps by delta
// along N, and the penetration depth is at most delta). Checked for each:
// - the depth is at most delta, and agrees with EPA's (EPA converges to ~1e-7 nm), and so
//   does the normal;
// - it is a translation that separates: prism 1 moved by depth + eps along the normal is
//   exactly eps from prism 2 (the prism GJK, certified), moved by depth - eps it overlaps;
// - pointOn1 - pointOn2 = distance * normal, and the points are swapped with the bodies;
// - prismOverlapPoints (for pairs known to overlap) gives the same bits and empties the cache
//   as the prism GJK's failed attempt does.
TEST(PrismDistance, SeparatingAxesGiveEpaPenetrationDepths) {
  const std::vector<Prism> prisms = templateSet();
  std::vector<ConvexHull> hulls;
  for (const Prism& p : prisms) hulls.emplace_back(p);
  const auto pairs = testing::randomNearPairs(prisms, 2000, 11);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> logDelta(-3.0, std::log10(20.0));
  constexpr double kEps = 0.01;  // nm
  double worstEpa = 0, worstTranslation = 0, worstNormal = 0;
  int compared = 0, bulletInvalid = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto& c = pairs[k];
    const Prism& p1 = prisms[c.prism1];
    const Prism& p2 = prisms[c.prism2];
    const std::string what = describe(k, c);
    const Vec3 closest = bruteForceDistance(p1, c.pose1, p2, c.pose2).normal();
    const double delta = std::pow(10.0, logDelta(rng));
    Pose pose1 = c.pose1;
    pose1.position -= (c.distance + delta) * closest;

    ASSERT_EQ(prismGjk(p1, pose1, p2, c.pose2).status, PrismGjkStatus::kTouching) << what;
    // A cache warm from the separated pose, as in a pair that has just come into overlap.
    PrismGjkCache warm;
    ASSERT_EQ(prismGjk(p1, c.pose1, p2, c.pose2, &warm).status, PrismGjkStatus::kSeparated);
    PrismGjkCache viaGjk = warm, skipped = warm;
    const ClosestPoints sat =
        prismClosestPoints(hulls[c.prism1], pose1, hulls[c.prism2], c.pose2, &viaGjk);
    ASSERT_TRUE(sat.valid) << what;
    // Known to overlap: the same answer and cache without the GJK's attempt, bit for bit.
    const ClosestPoints known =
        prismOverlapPoints(hulls[c.prism1], pose1, hulls[c.prism2], c.pose2, &skipped);
    EXPECT_EQ(known.distance, sat.distance) << what;
    EXPECT_EQ(known.normal, sat.normal) << what;
    EXPECT_EQ(known.pointOn1, sat.pointOn1) << what;
    EXPECT_EQ(known.pointOn2, sat.pointOn2) << what;
    EXPECT_EQ(skipped.count, 0) << what;
    EXPECT_EQ(viaGjk.count, 0) << what;
    EXPECT_LE(-sat.distance, delta + 1e-9) << what;
    EXPECT_NEAR(sat.normal.norm(), 1.0, 1e-12) << what;
    EXPECT_LT((sat.pointOn1 - sat.pointOn2 - sat.distance * sat.normal).norm(), 1e-9) << what;

    const ClosestPoints swapped = prismSeparatingAxis(p2, c.pose2, p1, pose1);
    ASSERT_TRUE(swapped.valid) << what;
    EXPECT_NEAR(swapped.distance, sat.distance, 1e-9) << what;

    for (const double eps : {kEps, -kEps}) {
      Pose moved = pose1;
      moved.position += (eps - sat.distance) * sat.normal;
      const PrismGjkResult g = prismGjk(p1, moved, p2, c.pose2);
      if (eps > 0) {
        ASSERT_EQ(g.status, PrismGjkStatus::kSeparated) << what;
        EXPECT_NEAR(g.points.distance, eps, 1e-8) << what;
        worstTranslation = std::max(worstTranslation, std::abs(g.points.distance - eps));
      } else {
        EXPECT_EQ(g.status, PrismGjkStatus::kTouching) << what;
      }
    }

    const ClosestPoints epa = closestPoints(hulls[c.prism1], pose1, hulls[c.prism2], c.pose2);
    if (!epa.valid) {
      ++bulletInvalid;
      continue;
    }
    ++compared;
    EXPECT_NEAR(sat.distance, epa.distance, 1e-6) << what;
    EXPECT_LT((sat.normal - epa.normal).norm(), 1e-8) << what;
    worstEpa = std::max(worstEpa, std::abs(sat.distance - epa.distance));
    worstNormal = std::max(worstNormal, (sat.normal - epa.normal).norm());
  }
  EXPECT_GE(compared, 1900);
  RecordProperty("worst_depth_difference_vs_epa_nm", scientific(worstEpa));
  RecordProperty("worst_translation_error_nm", scientific(worstTranslation));
  RecordProperty("worst_normal_difference_vs_epa", scientific(worstNormal));
  RecordProperty("bullet_invalid", bulletInvalid);
}

// Facets in contact (distance exactly 0): below kPrismTouchDistance, so handed to Bullet,
// whose answer must be zero.
TEST(PrismDistance, TouchingFacetsGiveZeroDistance) {
  const Prism lower = octagonPrism(450, 40);
  const Prism upper = octagonPrism(400, 50, 0.3);
  Pose pose1, pose2;
  pose1.position = Vec3(60, -35, 0.5 * (40 + 50));
  EXPECT_EQ(prismGjk(upper, pose1, lower, pose2).status, PrismGjkStatus::kTouching);
  const ClosestPoints r = prismClosestPoints(upper, pose1, lower, pose2);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.distance, 0.0, 1e-9);
}

// Platelets far apart (distance 800 nm, beyond any cut-off): still exact.
TEST(PrismDistance, DistantPairIsExact) {
  const Prism a = octagonPrism(450, 40);
  const Prism b = octagonPrism(300, 60, 0.2);
  Pose pa, pb;
  pb.orientation = axisAngle(Vec3(1, 2, 3), 0.9);
  pb.position = Vec3(900, 500, 300);
  const auto ref = bruteForceDistance(b, pb, a, pa);
  ASSERT_GT(ref.distance, 100.0);
  const PrismGjkResult g = prismGjk(b, pb, a, pa);
  ASSERT_EQ(g.status, PrismGjkStatus::kSeparated);
  EXPECT_NEAR(g.points.distance, ref.distance, 1e-9);
  EXPECT_LT((g.points.normal - ref.normal()).norm(), 1e-9);
}

// Swapping the bodies flips the normal and swaps the points (normal from body 2 to 1).
TEST(PrismDistance, SwappingBodiesFlipsTheNormal) {
  const Prism a = octagonPrism(450, 40);
  const Prism b = octagonPrism(300, 60, 0.2);
  Pose pa, pb;
  pb.orientation = axisAngle(Vec3(1, 1, 0), 5 * std::numbers::pi / 180);
  pb.position =
      Vec3(40, 10, 23) - pb.orientation * testing::lowestVertex(b, pb.orientation, Vec3::UnitZ());
  const PrismGjkResult ba = prismGjk(b, pb, a, pa);  // b above a: normal up
  const PrismGjkResult ab = prismGjk(a, pa, b, pb);
  ASSERT_EQ(ba.status, PrismGjkStatus::kSeparated);
  ASSERT_EQ(ab.status, PrismGjkStatus::kSeparated);
  EXPECT_NEAR(ba.points.distance, 3.0, kDistanceTolerance);
  EXPECT_NEAR(ab.points.distance, 3.0, kDistanceTolerance);
  EXPECT_LT((ba.points.normal - Vec3::UnitZ()).norm(), 1e-9);
  EXPECT_LT((ab.points.normal + Vec3::UnitZ()).norm(), 1e-9);
  EXPECT_LT((ba.points.pointOn1 - Vec3(40, 10, 23)).norm(), 1e-6);
  EXPECT_LT((ba.points.pointOn2 - Vec3(40, 10, 20)).norm(), 1e-6);
  EXPECT_LT((ab.points.pointOn1 - ba.points.pointOn2).norm(), 1e-6);
  EXPECT_LT((ab.points.pointOn2 - ba.points.pointOn1).norm(), 1e-6);
}

// Non-finite input is refused, not answered.
TEST(PrismDistance, NonFinitePoseIsNotAnswered) {
  const Prism a = octagonPrism(450, 40);
  Pose pa, pb;
  pb.position = Vec3(0, 0, std::nan(""));
  EXPECT_EQ(prismGjk(a, pa, a, pb).status, PrismGjkStatus::kNotConverged);
  EXPECT_FALSE(prismClosestPoints(a, pa, a, pb).valid);
}

}  // namespace
}  // namespace claydem::geometry
