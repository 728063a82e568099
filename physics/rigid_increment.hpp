// The motion of material points of a rigid body over one step, exactly: a body whose
// centroid moved by d and which turned by the rotation vector theta (about its centroid)
// moved the material point now at p by
//     d + (I - R(theta)^T) (p - c),   c the centroid now,
// which is d + theta x (p - c) to first order. The first-order form is off by
// |theta|^2 |p - c| / 2: for a platelet turning 2e-3 rad per step about a contact corner,
// 2e-3 nm of spurious slip per step, 600 pN on a 3e5 pN/nm shear spring against a weight
// of 4e-4 pN. The contact springs load from the exact increments (SPEC 8).
#pragma once

#include <cmath>

#include "geometry/types.hpp"

namespace claydem::physics {

// R(theta) for a rotation vector [rad].
inline Mat3 rotationOf(const Vec3& theta) {
  const double angle = theta.norm();
  if (!(angle > 0)) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
}

// The displacement over the step of the material point now at `point` [nm], for a body with
// centroid `centroid` now that moved by `displacement` and turned by `rotation`.
inline Vec3 pointIncrement(const Vec3& displacement, const Vec3& rotation, const Vec3& centroid,
                           const Vec3& point) {
  const Vec3 r = point - centroid;
  return displacement + r - rotationOf(rotation).transpose() * r;
}

// The rotation vector of R(theta1) R(theta2)^T: body 1's turn relative to body 2 [rad]
// (theta1 - theta2 to first order, exact for any pair of turns).
inline Vec3 relativeRotation(const Vec3& rotation1, const Vec3& rotation2) {
  const Eigen::AngleAxisd relative(rotationOf(rotation1) * rotationOf(rotation2).transpose());
  return relative.angle() * relative.axis();
}

}  // namespace claydem::physics
