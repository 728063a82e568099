// Bullet adapter (geometry/bullet_hull): GJK distances and EPA depths between platelets
// against configurations with exactly known answers (tests/support/prism_reference.hpp)
// and against an independent brute-force distance. Lengths in nm.
#include "geometry/bullet_hull.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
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
using testing::scientific;
using testing::signedDistanceToPrism;

constexpr double kPi = std::numbers::pi;
// Accepted distance error for separated prisms: far below the 1e-3 nm requirement; the
// double-precision GJK is exact up to rounding of ~1e3 nm coordinates.
constexpr double kDistanceTolerance = 1e-9;

using testing::expectConsistent;
using testing::kOnSolidTolerance;

TEST(BulletHull, AnalyticDistancesAreExact) {
  const std::vector<AnalyticCase> cases = analyticCases();
  ASSERT_GT(cases.size(), 600u);
  double worst = 0;
  for (const AnalyticCase& c : cases) {
    const ConvexHull h1(c.prism1), h2(c.prism2);
    const ClosestPoints r = closestPoints(h1, c.pose1, h2, c.pose2);
    expectConsistent(r, c.prism1, c.pose1, c.prism2, c.pose2, c.name);
    EXPECT_NEAR(r.distance, c.distance, kDistanceTolerance) << c.name;
    EXPECT_LT((r.normal - c.normal).norm(), 1e-9) << c.name;
    if (c.uniquePoints) {
      EXPECT_LT((r.pointOn1 - c.pointOn1).norm(), 1e-6) << c.name;
      EXPECT_LT((r.pointOn2 - c.pointOn2).norm(), 1e-6) << c.name;
    }
    worst = std::max(worst, std::abs(r.distance - c.distance));
  }
  RecordProperty("worst_distance_error_nm", scientific(worst));
}

// The brute force itself must reproduce the analytic cases, or the random comparison
// below would prove nothing.
TEST(BulletHull, BruteForceReferenceReproducesAnalyticCases) {
  for (const AnalyticCase& c : analyticCases()) {
    const auto ref = bruteForceDistance(c.prism1, c.pose1, c.prism2, c.pose2);
    EXPECT_NEAR(ref.distance, c.distance, 1e-9) << c.name;
    EXPECT_LT((ref.normal() - c.normal).norm(), 1e-9) << c.name;
  }
}

TEST(BulletHull, RandomPosesMatchBruteForce) {
  std::vector<Prism> prisms = paperTemplates();
  for (const Prism& p : paperTemplates({0.2e6, 60.0})) prisms.push_back(p);
  std::vector<ConvexHull> hulls;
  for (const Prism& p : prisms) hulls.emplace_back(p);

  const auto pairs = testing::randomNearPairs(prisms, 400, 20240601);
  double worst = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto& c = pairs[k];
    const Prism& p1 = prisms[c.prism1];
    const Prism& p2 = prisms[c.prism2];
    const auto ref = bruteForceDistance(p1, c.pose1, p2, c.pose2);
    ASSERT_NEAR(ref.distance, c.distance, 1e-9) << "pair " << k;  // generator self-check
    const ClosestPoints r = closestPoints(hulls[c.prism1], c.pose1, hulls[c.prism2], c.pose2);
    const std::string what = "pair " + std::to_string(k);
    expectConsistent(r, p1, c.pose1, p2, c.pose2, what);
    EXPECT_NEAR(r.distance, ref.distance, kDistanceTolerance) << what;
    EXPECT_LT((r.normal - ref.normal()).norm(), 1e-8) << what;
    worst = std::max(worst, std::abs(r.distance - ref.distance));
  }
  RecordProperty("worst_distance_error_nm", scientific(worst));
}

// Overlap: prism 1 sunk by delta into prism 2. With the facets stacked and laterally
// overlapping by hundreds of nm, the minimum translation that separates them is delta
// along +z, so EPA must return distance = -delta and normal +z.
TEST(BulletHull, PenetrationDepthOfStackedPrisms) {
  const Prism lower = octagonPrism(450, 40);
  const Prism upper = octagonPrism(400, 50, 0.3);
  const ConvexHull h1(upper), h2(lower);
  double worst = 0;
  for (double delta : {0.05, 0.5, 2.0, 5.0}) {
    Pose pose1, pose2;
    pose1.position = Vec3(60, -35, 0.5 * (40 + 50) - delta);
    pose1.orientation = axisAngle(Vec3::UnitZ(), 0.4);
    const ClosestPoints r = closestPoints(h1, pose1, h2, pose2);
    ASSERT_TRUE(r.valid) << delta;
    EXPECT_NEAR(r.distance, -delta, 1e-6) << delta;
    EXPECT_LT((r.normal - Vec3::UnitZ()).norm(), 1e-6) << delta;
    EXPECT_LT((r.pointOn1 - r.pointOn2 - r.distance * r.normal).norm(), 1e-6) << delta;
    worst = std::max(worst, std::abs(r.distance + delta));
  }
  RecordProperty("worst_depth_error_nm", scientific(worst));
}

// Overlap by a vertex: a tilted prism whose lowest vertex is delta below the top facet of
// a flat one, far from its edges. Any translation shorter than delta leaves the vertex
// inside prism 2, and delta along +z separates them: depth delta, normal +z.
TEST(BulletHull, PenetrationDepthOfTiltedVertex) {
  const Prism lower = octagonPrism(450, 40);
  const Prism upper = octagonPrism(400, 50, 0.0);
  const ConvexHull h1(upper), h2(lower);
  double worst = 0;
  for (double delta : {0.1, 1.0, 3.0}) {
    const Quat q = axisAngle(Vec3(0.2, 1, 0), 10 * kPi / 180);
    const Vec3 low = q * testing::lowestVertex(upper, q, Vec3::UnitZ());
    Pose pose1, pose2;
    pose1.orientation = q;
    pose1.position = Vec3(50, 20, 20 - delta) - low;
    const ClosestPoints r = closestPoints(h1, pose1, h2, pose2);
    ASSERT_TRUE(r.valid) << delta;
    EXPECT_NEAR(r.distance, -delta, 1e-6) << delta;
    EXPECT_LT((r.normal - Vec3::UnitZ()).norm(), 1e-6) << delta;
    worst = std::max(worst, std::abs(r.distance + delta));
  }
  RecordProperty("worst_depth_error_nm", scientific(worst));
}

// Swapping the bodies flips the normal (it always points from body 2 to body 1) and swaps
// the points; the distance is unchanged.
TEST(BulletHull, NormalPointsFromBodyTwoToBodyOne) {
  const Prism a = octagonPrism(450, 40);
  const Prism b = octagonPrism(300, 60, 0.2);
  const ConvexHull ha(a), hb(b);
  Pose pa, pb;
  pb.orientation = axisAngle(Vec3(1, 1, 0), 5 * kPi / 180);
  // b's lowest vertex (unique for this tilt) 3 nm above a point of a's top facet z = 20.
  pb.position =
      Vec3(40, 10, 23) - pb.orientation * testing::lowestVertex(b, pb.orientation, Vec3::UnitZ());

  const ClosestPoints ab = closestPoints(ha, pa, hb, pb);  // b is above a
  const ClosestPoints ba = closestPoints(hb, pb, ha, pa);
  ASSERT_TRUE(ab.valid);
  ASSERT_TRUE(ba.valid);
  EXPECT_GT(ba.normal.z(), 0.99);  // from a (body 2, below) up to b (body 1)
  EXPECT_LT(ab.normal.z(), -0.99);
  EXPECT_NEAR(ab.distance, ba.distance, 1e-12);
  EXPECT_LT((ab.normal + ba.normal).norm(), 1e-12);
  EXPECT_LT((ab.pointOn1 - ba.pointOn2).norm(), 1e-9);
  EXPECT_LT((ab.pointOn2 - ba.pointOn1).norm(), 1e-9);
  // The lowest vertex of the tilted b is the unique closest point: its height above a's
  // top facet is the distance.
  EXPECT_NEAR(ba.distance, 3.0, kDistanceTolerance);
  EXPECT_LT((ba.pointOn1 - Vec3(40, 10, 23)).norm(), 1e-6);
  EXPECT_LT((ba.pointOn2 - Vec3(40, 10, 20)).norm(), 1e-6);
}

// The hull keeps the prism it was built from, and moving the hull keeps it usable.
TEST(BulletHull, HullRefersToItsPrismAndIsMovable) {
  const Prism p = octagonPrism(450, 40);
  ConvexHull h(p);
  EXPECT_EQ(&h.prism(), &p);
  ConvexHull moved(std::move(h));
  EXPECT_EQ(&moved.prism(), &p);
  Pose pose1;
  pose1.position = Vec3(0, 0, 40 + 1.5);
  const ClosestPoints r = closestPoints(moved, pose1, moved, Pose{});
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.distance, 1.5, kDistanceTolerance);
}

}  // namespace
}  // namespace claydem::geometry
