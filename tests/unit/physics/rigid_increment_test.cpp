// Exact material-point increments of a rigid step (physics/rigid_increment.hpp): the pivot
// of a turn does not move, the first-order form is recovered for small turns, and relative
// rotations compose exactly.
#include "physics/rigid_increment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace claydem::physics {
namespace {

// A body turned by theta about the pivot p: its centroid moved from c0 to p + R (c0 - p).
TEST(RigidIncrement, ThePivotOfATurnDoesNotMove) {
  const Vec3 pivot(300.0, -200.0, 15.0);
  const Vec3 c0(10.0, 20.0, 30.0);
  const Vec3 theta(0.02, -0.05, 0.3);
  const Vec3 c1 = pivot + rotationOf(theta) * (c0 - pivot);
  EXPECT_LT(pointIncrement(c1 - c0, theta, c1, pivot).norm(), 1e-12);
  // Any other material point moved by R (x0 - p) + p - x0.
  const Vec3 x0(-50.0, 80.0, 10.0);
  const Vec3 x1 = pivot + rotationOf(theta) * (x0 - pivot);
  EXPECT_LT((pointIncrement(c1 - c0, theta, c1, x1) - (x1 - x0)).norm(), 1e-12);
}

TEST(RigidIncrement, SmallTurnsGiveTheFirstOrderFormToSecondOrder) {
  const Vec3 d(0.1, -0.2, 0.05), r(400.0, 100.0, -20.0), axis = Vec3(1, 2, 3).normalized();
  for (const double angle : {1e-3, 1e-4}) {
    const Vec3 theta = angle * axis;
    const Vec3 exact = pointIncrement(d, theta, Vec3::Zero(), r);
    const Vec3 linear = d + theta.cross(r);
    // The difference is |theta|^2 |r| / 2 at most.
    EXPECT_LT((exact - linear).norm(), 0.5 * angle * angle * r.norm() * (1 + 1e-6));
    EXPECT_GT((exact - linear).norm(), 0.1 * angle * angle * r.norm());
  }
}

TEST(RigidIncrement, RelativeRotationComposesExactly) {
  const Vec3 a(0.1, -0.3, 0.2), b(-0.05, 0.02, 0.4);
  EXPECT_LT(relativeRotation(a, a).norm(), 1e-15);
  EXPECT_LT((relativeRotation(a, Vec3::Zero()) - a).norm(), 1e-15);
  // R(rel) R(b) = R(a).
  const Mat3 composed = rotationOf(relativeRotation(a, b)) * rotationOf(b);
  EXPECT_LT((composed - rotationOf(a)).norm(), 1e-14);
}

}  // namespace
}  // namespace claydem::physics
