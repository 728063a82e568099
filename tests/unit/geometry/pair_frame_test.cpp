// The pair's mid-plane frame (SPEC 3, paper Figure 1): orientation rules, the bisecting
// mid-plane, h(x) against the facet planes, and the facing facets' overlap.
#include "geometry/pair_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/pair_sweep.hpp"
#include "physics/units.hpp"
#include "support/platelets.hpp"

namespace claydem::geometry {
namespace {

constexpr double kDeg = units::kDegree;

// Plane through a facet of a placed prism, from its world vertices: normal . r = offset.
struct Plane {
  Vec3 normal;
  double offset;
};
Plane facetPlane(const Prism& prism, const Pose& pose, bool top) {
  const int n = prism.edgeCount();
  const auto& v = prism.vertices();
  const Vec3 a = pose.toWorld(v[top ? n : 0]), b = pose.toWorld(v[top ? n + 1 : 1]),
             c = pose.toWorld(v[top ? n + 2 : 2]);
  const Vec3 normal = (b - a).cross(c - a).normalized();
  return {normal, normal.dot(a)};
}

double zLineHit(const Plane& p, const Vec3& point, const Vec3& direction) {
  return (p.offset - p.normal.dot(point)) / p.normal.dot(direction);
}

TEST(PairFrame, PairSweepGeometryHasTheDocumentedAxes) {
  const Prism a = testing::plateletB(), b = testing::plateletC();
  for (double theta : {0.0, 10.0, 45.0, 89.0, 90.0}) {
    const Pose p1 = engine::platelet1Pose(a, theta * kDeg, 17 * kDeg, Vec2(30, -20), 1.5);
    const Pose p2 = engine::platelet2Pose(b);
    const PairFrame f = computePairFrame(a, p1, b, p2);
    const double t = theta * kDeg;
    EXPECT_NEAR(f.theta, t, 1e-12);
    EXPECT_NEAR((f.n1 - Vec3(std::sin(t), 0, std::cos(t))).norm(), 0, 1e-12);
    EXPECT_NEAR((f.n2 - Vec3::UnitZ()).norm(), 0, 1e-12);
    EXPECT_NEAR((f.z - Vec3(std::sin(t / 2), 0, std::cos(t / 2))).norm(), 0, 1e-12);
    if (theta > 0) {
      EXPECT_NEAR((f.y - Vec3::UnitY()).norm(), 0, 1e-12);
    }
    EXPECT_NEAR(f.x.cross(f.y).dot(f.z), 1.0, 1e-12);
    EXPECT_NEAR(f.cosHalf, std::cos(t / 2), 1e-12);
    EXPECT_FALSE(f.facet1IsTop);
    EXPECT_TRUE(f.facet2IsTop);
    EXPECT_NEAR(f.plane2, 0.0, 1e-12);  // platelet 2's upper facet lies in z = 0
    // h decreases towards +x, where platelet 1's lowest vertex is.
    if (theta > 0) {
      EXPECT_LT(f.hSlope, 0);
    }
  }
}

TEST(PairFrame, MidPlaneBisectsAndGapMatchesFacetPlanes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), unit(-1, 1);
  const Prism a = testing::plateletA(), b = testing::plateletB();
  for (int trial = 0; trial < 50; ++trial) {
    Pose p1, p2;
    p1.orientation =
        Quat(Eigen::AngleAxisd(angle(rng), Vec3(unit(rng), unit(rng), unit(rng)).normalized()));
    p2.orientation =
        Quat(Eigen::AngleAxisd(angle(rng), Vec3(unit(rng), unit(rng), unit(rng)).normalized()));
    p1.position = Vec3(100 * unit(rng), 100 * unit(rng), 300 + 100 * unit(rng));
    p2.position = Vec3(100 * unit(rng), 100 * unit(rng), 100 * unit(rng));
    const PairFrame f = computePairFrame(a, p1, b, p2);
    EXPECT_GE(f.n1.dot(f.n2), -1e-15);
    EXPECT_GE(f.z.dot(p1.position - p2.position), 0);
    EXPECT_NEAR(f.y.dot(f.z), 0, 1e-12);
    EXPECT_NEAR(f.y.dot(f.n1), 0, 1e-12);
    const Plane q1 = facetPlane(a, p1, f.facet1IsTop), q2 = facetPlane(b, p2, f.facet2IsTop);
    // The facing facets: platelet 1's on its -n1 side, platelet 2's on its +n2 side, with
    // n1 and n2 oriented towards +z.
    const int n1 = a.edgeCount(), n2 = b.edgeCount();
    EXPECT_NEAR(f.n1.dot(p1.toWorld(a.vertices()[f.facet1IsTop ? n1 : 0]) - p1.position),
                -0.5 * a.thickness(), 1e-9);
    EXPECT_NEAR(f.n2.dot(p2.toWorld(b.vertices()[f.facet2IsTop ? n2 : 0]) - p2.position),
                0.5 * b.thickness(), 1e-9);
    for (int k = 0; k < 5; ++k) {
      const double x = 300 * unit(rng), y = 300 * unit(rng);
      const Vec3 p = f.toWorld(x, y);
      const double s1 = zLineHit(q1, p, f.z), s2 = zLineHit(q2, p, f.z);
      EXPECT_NEAR(s1 - s2, f.gapAt(x), 1e-9 * (1 + std::abs(s1 - s2)));
      EXPECT_NEAR(s1 + s2, 0, 1e-9 * (1 + std::abs(s1)));  // the mid-plane bisects
    }
  }
}

TEST(PairFrame, FacingFacetsAreTheInnerOnes) {
  const Prism a = testing::plateletA(), b = testing::plateletB();
  // Platelet 1 turned upside down (body z pointing down): its facing facet is its body top.
  Pose p1 = engine::platelet1Pose(a, 0.0, 0.0, Vec2::Zero(), 2.0);
  p1.orientation = Quat(Eigen::AngleAxisd(M_PI, Vec3::UnitX()));
  const Pose p2 = engine::platelet2Pose(b);
  const PairFrame f = computePairFrame(a, p1, b, p2);
  EXPECT_TRUE(f.facet1IsTop);
  EXPECT_TRUE(f.facet2IsTop);
  EXPECT_NEAR(f.gapAt(0), 2.0, 1e-9);
  EXPECT_NEAR(f.hSlope, 0, 1e-12);
  // Platelet 2 below platelet 1 seen from the other side: swap roles keeps h.
  const PairFrame g = computePairFrame(b, p2, a, p1);
  EXPECT_NEAR(g.gapAt(0), 2.0, 1e-9);
  EXPECT_LT(g.z.z(), 0);
}

TEST(PairFrame, InclinedGapIsTheLowestVertexHeightAlongZ) {
  const Prism a = testing::plateletB(), b = testing::plateletA();
  const double theta = 20 * kDeg, gap = 1.3;
  const Pose p1 = engine::platelet1Pose(a, theta, 0.3, Vec2(250, 260), gap);
  const Pose p2 = engine::platelet2Pose(b);
  const PairFrame f = computePairFrame(a, p1, b, p2);
  // The lowest vertex of platelet 1 is at height gap above z = 0; along the mid-plane normal
  // the distance from it to the plane z = 0 is gap / cos(theta / 2).
  Vec3 lowest = Vec3::Constant(1e300);
  for (const Vec3& v : a.vertices()) {
    const Vec3 w = p1.toWorld(v);
    if (w.z() < lowest.z()) lowest = w;
  }
  EXPECT_NEAR(lowest.z(), gap, 1e-9);
  const double xl = (lowest - f.origin).dot(f.x);
  EXPECT_NEAR(f.gapAt(xl), gap / std::cos(theta / 2), 1e-9);
  ASSERT_FALSE(f.overlap.empty());
}

}  // namespace
}  // namespace claydem::geometry
