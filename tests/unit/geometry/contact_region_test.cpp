// The contact region of two inflated prisms (geometry/contact_region): exact slabs and
// wedges, symmetry under swapping the prisms, a brute-force grid quadrature of random
// overlaps, and continuity where GJK's witness points jump. Lengths in nm.
#include "geometry/contact_region.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "geometry/prism_distance.hpp"
#include "support/prism_reference.hpp"

namespace claydem::geometry {
namespace {

using testing::axisAngle;
using testing::octagonPrism;
using testing::randomRotation;

constexpr double kInflation = 0.45;  // d_m / 2 for the paper's d_m = 0.9 nm

Prism squarePrism(double side, double thickness) {
  const double h = 0.5 * side;
  return Prism::create(ConvexPolygon::create({{-h, -h}, {h, -h}, {h, h}, {-h, h}}).value(),
                       thickness)
      .value();
}

// Is x inside the prism inflated by `by` (facets and edges moved out by it)?
bool insideInflated(const Prism& prism, const Pose& pose, double by, const Vec3& x) {
  const Vec3 local = pose.orientation.inverse() * (x - pose.position);
  if (std::abs(local.z()) > 0.5 * prism.thickness() + by) return false;
  const std::vector<Vec2>& v = prism.polygon().vertices();
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];
    const Vec2 normal = Vec2(e.y(), -e.x()).normalized();
    if (normal.dot(Vec2(local.x(), local.y()) - v[i]) > by) return false;
  }
  return true;
}

TEST(ContactRegion, ParallelFacetsGiveTheSlabOverTheirOverlap) {
  // Two 100 nm squares, 40 nm thick, one on the other at a gap of 0.5 nm, offset by (30, 20):
  // the inflated solids overlap in a box 70.9 x 80.9 x (2 * 0.45 - 0.5) nm centred on the
  // facets' overlap, half-way between the facets.
  const Prism square = squarePrism(100, 40);
  const double gap = 0.5;
  const Pose lower{};
  const Pose upper{Vec3(30, 20, 40 + gap), Quat::Identity()};
  const ContactRegion r = contactRegion(square, upper, square, lower, kInflation, true);
  ASSERT_TRUE(r.valid);
  const double thickness = 2 * kInflation - gap;
  EXPECT_NEAR(r.volume, 70.9 * 80.9 * thickness, 1e-9 * r.volume);
  EXPECT_NEAR(r.centroid.x(), 15.0, 1e-9);
  EXPECT_NEAR(r.centroid.y(), 10.0, 1e-9);
  EXPECT_NEAR(r.centroid.z(), 20 + 0.5 * gap, 1e-9);
  // A box's covariance is diag(a^2, b^2, c^2) / 12.
  const Vec3 side(70.9, 80.9, thickness);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double expected = i == j ? side[i] * side[i] / 12.0 : 0.0;
      EXPECT_NEAR(r.spread(i, j), expected, 1e-9 * side.squaredNorm()) << i << j;
    }
  }
}

// Coincident planes: two equal squares stacked exactly, or turned by 90 deg or by 1e-13 rad
// about their common axis, so that each lateral plane of one contains (to round-off) a lateral
// face of the other. The clip then meets vertices on its plane and faces in it, where the
// cap's crossings may not chain (geometry/contact_region.cpp falls back to ordering them by
// angle); the region is still the box (100 + 2 by)^2 x (2 by - gap) half-way between the
// facets.
TEST(ContactRegion, CoincidentLateralPlanesGiveTheExactBox) {
  const Prism square = squarePrism(100, 40);
  const double gap = 0.5;
  const Pose lower{};
  for (double turn : {0.0, 1e-13, -1e-13, std::numbers::pi / 2, std::numbers::pi}) {
    const Pose upper{Vec3(0, 0, 40 + gap), Quat(Eigen::AngleAxisd(turn, Vec3::UnitZ()))};
    for (bool swapped : {false, true}) {
      const ContactRegion r = swapped
                                  ? contactRegion(square, lower, square, upper, kInflation, true)
                                  : contactRegion(square, upper, square, lower, kInflation, true);
      ASSERT_TRUE(r.valid) << turn;
      const double side = 100 + 2 * kInflation;
      EXPECT_NEAR(r.volume, side * side * (2 * kInflation - gap), 1e-9 * r.volume) << turn;
      EXPECT_NEAR((r.centroid - Vec3(0, 0, 20 + 0.5 * gap)).norm(), 0.0, 1e-9) << turn;
      EXPECT_NEAR(r.spread(0, 0), side * side / 12.0, 1e-9 * side * side) << turn;
    }
  }
}

TEST(ContactRegion, AnEdgeOnAFaceGivesTheWedgeAlongTheEdge) {
  // A square prism turned 45 deg about x rests its lowest edge (along x) on a flat one, 1 nm
  // deep into the inflated facet. The inflated cross-section there is a right-angled corner
  // pointing down: a triangle of height p and area p^2. Along x the edge spans the overlap
  // of the two inflated squares' x ranges, [-30.45, 50.45].
  const Prism square = squarePrism(100, 40);
  const double w = 100 + 2 * kInflation, h = 40 + 2 * kInflation, p = 1.0;
  const double halfExtent = (w + h) / (2 * std::numbers::sqrt2);
  const double lowest = 20 + kInflation - p;
  const Pose standing{Vec3(20, 0, lowest + halfExtent),
                      axisAngle(Vec3::UnitX(), std::numbers::pi / 4)};
  const ContactRegion r = contactRegion(square, standing, square, Pose{}, kInflation);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.volume, p * p * 80.9, 1e-9 * r.volume);
  EXPECT_NEAR(r.centroid.x(), 10.0, 1e-8);
  EXPECT_NEAR(r.centroid.y(), (h - w) / (2 * std::numbers::sqrt2), 1e-8);
  EXPECT_NEAR(r.centroid.z(), lowest + 2 * p / 3, 1e-8);
}

TEST(ContactRegion, InflatedPrismsThatDoNotMeetHaveNoRegion) {
  const Prism square = squarePrism(100, 40);
  const Pose lower{};
  EXPECT_FALSE(contactRegion(square, Pose{Vec3(0, 0, 40 + 0.9001), Quat::Identity()}, square, lower,
                             kInflation)
                   .valid);
  EXPECT_FALSE(
      contactRegion(square, Pose{Vec3(0, 0, 300), Quat::Identity()}, square, lower, kInflation)
          .valid);
  const ContactRegion touching = contactRegion(
      square, Pose{Vec3(0, 0, 40 + 0.8999), Quat::Identity()}, square, lower, kInflation);
  ASSERT_TRUE(touching.valid);
  EXPECT_NEAR(touching.volume, 100.9 * 100.9 * 1e-4, 1e-6 * touching.volume);
}

// Random poses of two octagonal platelets whose inflated solids overlap, as in a loaded bed
// (overlaps of a few nm) and deeper.
struct RandomPair {
  Prism a, b;
  Pose poseA, poseB;
};

RandomPair randomOverlappingPair(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomPair pair{octagonPrism(120, 40), octagonPrism(90, 30), Pose{}, Pose{}};
  for (;;) {
    pair.poseA = Pose{Vec3(40 * u(rng), 40 * u(rng), 40 * u(rng)), randomRotation(rng)};
    pair.poseB = Pose{Vec3(40 * u(rng), 40 * u(rng), 40 * u(rng)), randomRotation(rng)};
    if (contactRegion(pair.a, pair.poseA, pair.b, pair.poseB, kInflation).valid) return pair;
  }
}

TEST(ContactRegion, SwappingThePrismsGivesTheSameRegion) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomPair p = randomOverlappingPair(rng);
    const ContactRegion ab = contactRegion(p.a, p.poseA, p.b, p.poseB, kInflation);
    const ContactRegion ba = contactRegion(p.b, p.poseB, p.a, p.poseA, kInflation);
    ASSERT_TRUE(ba.valid) << "trial " << trial;
    EXPECT_NEAR(ab.volume, ba.volume, 1e-9 * ab.volume) << "trial " << trial;
    EXPECT_LT((ab.centroid - ba.centroid).norm(), 1e-8) << "trial " << trial;
  }
}

TEST(ContactRegion, AgreesWithGridQuadratureOfRandomOverlaps) {
  // Midpoint rule on a grid over the inflated a's bounding box, in world coordinates; its
  // error is of order (surface / volume) x spacing. 160^3 cells.
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    const RandomPair p = randomOverlappingPair(rng);
    const ContactRegion r = contactRegion(p.a, p.poseA, p.b, p.poseB, kInflation, true);
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (const Vec3& v : p.a.vertices()) {
      const Vec3 x = p.poseA.toWorld(v);
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    lo -= Vec3::Constant(2 * kInflation);
    hi += Vec3::Constant(2 * kInflation);
    const int cells = 160;
    const Vec3 spacing = (hi - lo) / cells;
    const double cell = spacing.prod();
    double volume = 0;
    Vec3 moment = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    for (int i = 0; i < cells; ++i)
      for (int j = 0; j < cells; ++j)
        for (int k = 0; k < cells; ++k) {
          const Vec3 x = lo + spacing.cwiseProduct(Vec3(i + 0.5, j + 0.5, k + 0.5));
          if (insideInflated(p.a, p.poseA, kInflation, x) &&
              insideInflated(p.b, p.poseB, kInflation, x)) {
            volume += cell;
            moment += cell * x;
            second += cell * x * x.transpose();
          }
        }
    ASSERT_GT(volume, 0) << "trial " << trial;
    EXPECT_NEAR(r.volume, volume, 0.02 * volume) << "trial " << trial;
    EXPECT_LT((r.centroid - moment / volume).norm(), 0.01 * std::cbrt(volume) + 2 * spacing.norm())
        << "trial " << trial;
    const Vec3 mean = moment / volume;
    const Mat3 spread = second / volume - mean * mean.transpose();
    EXPECT_LT((r.spread - spread).norm(), 0.05 * spread.norm() + 4 * spacing.squaredNorm())
        << "trial " << trial;
  }
}

TEST(ContactRegion, MovesContinuouslyWhereTheClosestPointsJump) {
  // A square platelet tilted by 1.4 deg about x over a flat one, its lowest edge 1.3 nm deep
  // (as in a loaded bed), and turned by -eps or +eps about y: the corner at one end of that
  // edge or the other becomes the deepest point, and the exact closest points jump by the
  // edge length. The region's centroid moves by O(eps): the depth along the edge varies by
  // +-eps L / 2, which moves the centroid of the wedge (weights ~ depth^2) by about
  // 2 eps <x^2> / p = eps L^2 / (6 p) each way: L^2 / (3 p) = 0.16 nm per microradian between
  // -eps and +eps here (0.11 measured: the wedge is cut short at the corners).
  const Prism square = squarePrism(800, 40);
  const double tilt = 1.4 * std::numbers::pi / 180, depth = 1.3;
  const Pose flat{};
  auto tilted = [&](double turn) {
    const Quat q = axisAngle(Vec3::UnitY(), turn) * axisAngle(Vec3::UnitX(), tilt);
    Pose pose{Vec3(50, 60, 0), q};
    double lowest = INFINITY;
    for (const Vec3& v : square.vertices()) lowest = std::min(lowest, pose.toWorld(v).z());
    pose.position.z() += (20 + kInflation - depth) - lowest;
    return pose;
  };
  auto shift = [&](double eps) {
    const ContactRegion rm = contactRegion(square, tilted(-eps), square, flat, kInflation);
    const ContactRegion rp = contactRegion(square, tilted(eps), square, flat, kInflation);
    EXPECT_TRUE(rm.valid && rp.valid);
    return (rm.centroid - rp.centroid).norm();
  };
  const double estimate = 800.0 * 800.0 / (3 * depth);  // [nm per rad]
  for (double eps : {1e-6, 1e-7, 1e-8}) {
    EXPECT_LT(shift(eps), 2 * estimate * eps) << "eps " << eps;
    EXPECT_GT(shift(eps), 0.25 * estimate * eps) << "eps " << eps;  // it does move, linearly
  }

  const double eps = 1e-7;
  const Pose minus = tilted(-eps), plus = tilted(eps);
  const ClosestPoints cm = prismClosestPoints(square, minus, square, flat);
  const ClosestPoints cp = prismClosestPoints(square, plus, square, flat);
  ASSERT_TRUE(cm.valid && cp.valid);
  // The test's premise: the witness points themselves are at opposite ends of the edge.
  EXPECT_GT((cm.pointOn1 - cp.pointOn1).norm(), 300.0);
}

}  // namespace
}  // namespace claydem::geometry
