// GoogleTest checks shared by the distance tests (Bullet adapter and prism GJK): properties
// every ClosestPoints result must have, whichever algorithm produced it.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "geometry/bullet_hull.hpp"
#include "support/prism_reference.hpp"

namespace claydem::testing {

// Closest points must lie on the solids (boundary) to within this [nm].
inline constexpr double kOnSolidTolerance = 1e-8;

// Unit normal, points on both solids, and pointOn1 - pointOn2 = distance * normal.
inline void expectConsistent(const geometry::ClosestPoints& r, const geometry::Prism& p1,
                             const Pose& pose1, const geometry::Prism& p2, const Pose& pose2,
                             const std::string& what) {
  ASSERT_TRUE(r.valid) << what;
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12) << what;
  EXPECT_NEAR(signedDistanceToPrism(p1, pose1, r.pointOn1), 0.0, kOnSolidTolerance) << what;
  EXPECT_NEAR(signedDistanceToPrism(p2, pose2, r.pointOn2), 0.0, kOnSolidTolerance) << what;
  EXPECT_LT((r.pointOn1 - r.pointOn2 - r.distance * r.normal).norm(), kOnSolidTolerance) << what;
}

}  // namespace claydem::testing
