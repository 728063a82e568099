// Is the pair law the gradient of an energy? SPEC 4 applies the double-layer pressure along the
// mid-plane normal over the overlap I of the projected facets and nothing else, as the paper
// does (Eq. 1-5). An energy E = integral over I of W(h) dA (W the energy per area of two
// parallel plates) would also push along the plates wherever sliding changes I, with
// F_x = -W(h) dA/dx; the law has no such part. So where sliding changes the overlap, the law's
// force has a curl and no potential exists: dF_z/dx = P(h) dA/dx while dF_x/dz = 0. Where the
// overlap is complete (a small platelet over a large one) sliding does not change it and the
// force is conservative. These tests pin both, exactly where the geometry allows (docs/engine.md,
// "An implicit step, and what keeps the DLVO bed creeping"): a quasi-static relaxation of a bed
// held by these forces has no energy to descend, and FIRE, which descends one, ends in a cycle
// there.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/bullet_hull.hpp"
#include "physics/pair_interaction.hpp"
#include "physics/units.hpp"
#include "support/platelets.hpp"

namespace claydem::physics {
namespace {

constexpr double kSide = 500.0;  // the large square's side [nm]
constexpr double kThick = 60.0;  // [nm]

geometry::Prism square(double sideUm) {
  const double s = 0.5 * sideUm;
  return testing::makePrism({{-s, -s}, {s, -s}, {s, s}, {-s, s}}, kThick);
}

// Platelet 1 parallel above platelet 2, its centroid offset by (dx, dy) and at gap h.
Pose above(double dx, double dy, double gap) {
  Pose p;
  p.position = Vec3(dx, dy, 0.5 * kThick + gap);
  return p;
}

struct Pair {
  geometry::Prism p1, p2;
  geometry::ConvexHull h1{p1}, h2{p2};
  Medium medium{MediumParams::paperTable1(0.16)};
  InteractionParams params;

  Pair(double side1Um, double side2Um) : p1(square(side1Um)), p2(square(side2Um)) {}

  // The double-layer force on platelet 1 [pN].
  Vec3 doubleLayer(const Vec3& offset, double gap) const {
    const Pose pose1 = above(offset.x(), offset.y(), gap + offset.z());
    Pose pose2;
    pose2.position = Vec3(0, 0, -0.5 * kThick);
    const geometry::ClosestPoints cp = geometry::closestPoints(h1, pose1, h2, pose2);
    EXPECT_TRUE(cp.valid);
    return evaluatePairStatic({&p1, pose1}, {&p2, pose2}, cp, medium, params).doubleLayer.force;
  }

  // J_ab = dF_a / dx_b by central differences of platelet 1's position [pN/nm].
  Mat3 jacobian(const Vec3& at, double gap, double step) const {
    Mat3 j;
    for (int b = 0; b < 3; ++b) {
      Vec3 d = Vec3::Zero();
      d[b] = step;
      j.col(b) = (doubleLayer(at + d, gap) - doubleLayer(at - d, gap)) / (2 * step);
    }
    return j;
  }
};

TEST(PairConservation, DoubleLayerActsAlongTheNormalInProportionToTheOverlapArea) {
  // Two 0.5 um squares, platelet 1 slid by dx along x: I is a (500 - dx) x 500 nm rectangle.
  const Pair pair(kSide / 1000, kSide / 1000);
  for (const double gap : {2.0, 4.0}) {
    const Vec3 ref = pair.doubleLayer(Vec3(100, 0, 0), gap);
    ASSERT_GT(ref.z(), 0) << "gap " << gap;
    for (const double dx : {50.0, 100.0, 250.0}) {
      const Vec3 f = pair.doubleLayer(Vec3(dx, 0, 0), gap);
      // No part along the plates, whatever sliding does to the energy.
      EXPECT_LE(std::hypot(f.x(), f.y()), 1e-12 * f.z()) << "gap " << gap << ", dx " << dx;
      // F_z = P(h) A exactly: the area ratio of the two rectangles.
      EXPECT_NEAR(f.z() / ref.z(), (kSide - dx) / (kSide - 100.0), 1e-9)
          << "gap " << gap << ", dx " << dx;
    }
  }
}

TEST(PairConservation, PartialOverlapHasTheCurlOfTheMissingSlidingForce) {
  // Where the law has no potential: dF_z/dx = F_z (dA/dx) / A = -F_z / (500 - dx) against
  // dF_x/dz = 0. A force derived from an energy would have both equal (to P(h) dA/dx, with
  // F_x = -W(h) dA/dx), its Jacobian symmetric.
  const Pair pair(kSide / 1000, kSide / 1000);
  const double dx = 100.0, gap = 3.0;
  const Vec3 f = pair.doubleLayer(Vec3(dx, 0, 0), gap);
  for (const double step : {1e-2, 1e-3}) {
    const Mat3 j = pair.jacobian(Vec3(dx, 0, 0), gap, step);
    EXPECT_NEAR(j(2, 0), -f.z() / (kSide - dx), 1e-6 * f.z() / (kSide - dx)) << "step " << step;
    EXPECT_LE(std::abs(j(0, 2)), 1e-9 * std::abs(j(2, 2))) << "step " << step;
    // The curl about y, dF_x/dz - dF_z/dx, against the normal stiffness dF_z/dz ~ kappa F_z:
    // ~ 1 / (kappa (500 - dx)) = 3e-3 here, but as large as the whole Jacobian at inclined
    // pairs, where I is a sliver along an edge (docs/engine.md).
    EXPECT_GT(std::abs(j(0, 2) - j(2, 0)), 1e-4 * std::abs(j(2, 2))) << "step " << step;
  }
}

TEST(PairConservation, CompleteOverlapIsConservative) {
  // A 0.3 um square well inside a 0.5 um one: sliding leaves I, and so the force, unchanged.
  const Pair pair(0.3, kSide / 1000);
  const Mat3 j = pair.jacobian(Vec3(40, -30, 0), 3.0, 1e-3);
  ASSERT_GT(std::abs(j(2, 2)), 0);
  EXPECT_LE((j - j.transpose()).norm(), 1e-9 * j.norm());
}

TEST(PairConservation, AnInclinedPlateletIsPushedAlongItsPlaneByHalfTheWedgeGradient) {
  // A 0.3 um square tilted by theta about y over a 0.5 um one, slid within its own plane (along
  // t = R x): both facet planes stay, and the overlap I (the small square's projection) moves
  // along the wedge, where the gap h grows with x at dh/dx = 2 tan(theta / 2). The Derjaguin
  // energy E = integral over I of W(h) dA then falls as the platelet slides towards the wide
  // end, at dE/ds = cos(theta / 2) integral of W'(h) dh/dx dA = -2 sin(theta / 2) |F| (W' = -P),
  // so a conservative force would push it along t by 2 sin(theta / 2) |F|. The law's force is
  // along the mid-plane normal, theta / 2 from the platelet's own: its part along t is
  // sin(theta / 2) |F|, half of that, towards the same wide end. Inclined platelets of a bed are
  // squeezed out of such wedges, in either description, by forces ~1e-2 of the double layer's
  // and against no stiffness but the wedge's: the slow lateral drifts of docs/engine.md.
  const Pair pair(0.3, kSide / 1000);
  Pose pose2;
  pose2.position = Vec3(0, 0, -0.5 * kThick);
  for (const double theta : {1.0 * units::kDegree, 5.0 * units::kDegree}) {
    const Quat tilt(Eigen::AngleAxisd(theta, Vec3::UnitY()));
    const Vec3 along = tilt * Vec3::UnitX();
    const double lowest = 0.5 * kThick * std::cos(theta) + 150.0 * std::sin(theta);
    auto force = [&](double slide) {
      Pose pose1;
      pose1.orientation = tilt;
      pose1.position = Vec3(0, 0, 3.0 + lowest) + slide * along;
      const geometry::ClosestPoints cp = geometry::closestPoints(pair.h1, pose1, pair.h2, pose2);
      EXPECT_TRUE(cp.valid);
      return evaluatePairStatic({&pair.p1, pose1}, {&pair.p2, pose2}, cp, pair.medium, pair.params)
          .doubleLayer.force;
    };
    const std::string where = "theta " + std::to_string(theta / units::kDegree);
    const Vec3 f = force(0);
    ASSERT_GT(f.norm(), 0) << where;
    // Along the platelet's plane by sin(theta / 2) |F|. Rotating by +theta about y lifts the
    // +x end: the wide end of the wedge is towards -x, i.e. -t.
    EXPECT_NEAR(f.dot(along), -f.norm() * std::sin(0.5 * theta), 1e-9 * f.norm()) << where;
    // Sliding towards the wide end lowers the repulsion, as the energy's slope says.
    EXPECT_LT(force(-20.0).norm(), f.norm()) << where;
    EXPECT_GT(force(20.0).norm(), f.norm()) << where;
  }
}

}  // namespace
}  // namespace claydem::physics
