// Basic linear-algebra aliases shared by every layer. Lengths are in the internal unit
// (nanometres, physics/units.hpp); Eigen is the only linear-algebra dependency.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace claydem {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// Rigid placement of a body: x_world = position + orientation * x_body.
struct Pose {
  Vec3 position = Vec3::Zero();         // centroid in the world frame [nm]
  Quat orientation = Quat::Identity();  // unit quaternion, body -> world

  Vec3 toWorld(const Vec3& body) const { return position + orientation * body; }
  Vec3 toWorldDirection(const Vec3& body) const { return orientation * body; }
};

}  // namespace claydem
