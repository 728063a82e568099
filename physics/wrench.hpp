// A force with its moment about a stated reference point: what every interaction part
// returns for platelet 1. Platelet 2 receives the opposite force along the same line of
// action, so linear and angular momentum balance to round-off.
#pragma once

#include "geometry/types.hpp"

namespace claydem::physics {

struct Wrench {
  Vec3 force = Vec3::Zero();      // on platelet 1 [pN]
  Vec3 moment = Vec3::Zero();     // about `reference` [pN nm]
  Vec3 reference = Vec3::Zero();  // world point [nm]

  // Moment of this wrench about another point.
  Vec3 momentAbout(const Vec3& point) const { return moment + (reference - point).cross(force); }
};

}  // namespace claydem::physics
