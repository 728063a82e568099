#include "physics/laws/wall_contact.hpp"

#include <algorithm>
#include <limits>

#include "physics/rigid_increment.hpp"

namespace claydem::physics {

WallContactForce evaluateWallContact(const std::vector<Vec3>& worldVertices, const WallPlane& wall,
                                     const WallContactParams& params, const BodyStep& lastStep,
                                     WallContactHistory& history) {
  WallContactForce out;
  out.gap = std::numeric_limits<double>::infinity();
  double weight = 0;
  Vec3 weighted = Vec3::Zero();
  for (const Vec3& x : worldVertices) {
    const double d = wall.distance(x);
    out.gap = std::min(out.gap, d);
    const double u = params.gap - d;
    if (u > 0) {
      if (u > out.overlap) out.deepest = x;
      out.overlap = std::max(out.overlap, u);
      weight += u;
      weighted += u * x;
    }
  }
  if (!(weight > 0)) {
    history = WallContactHistory{};
    return out;
  }
  out.contact = true;
  out.point = weighted / weight;
  for (const Vec3& x : worldVertices) {
    const double u = params.gap - wall.distance(x);
    if (u > 0) out.spread += (u / weight) * (x - out.point) * (x - out.point).transpose();
  }
  const double normalForce = params.normalStiffness * out.overlap;
  out.force = normalForce * wall.normal;
  if (params.friction > 0) {
    // Incremental shear spring tangent to the wall with the Coulomb cap (SPEC 8, 9).
    const Vec3& n = wall.normal;
    Vec3 shear = history.shearForce - n * n.dot(history.shearForce);
    const Vec3 moved =
        pointIncrement(lastStep.displacement, lastStep.rotation, lastStep.centroid, out.point);
    const Vec3 slip = moved - n * n.dot(moved);
    shear -= params.shearStiffness * slip;
    const double cap = params.friction * normalForce;
    const double magnitude = shear.norm();
    if (magnitude > cap && magnitude > 0) {
      shear *= cap / magnitude;
      out.sliding = true;
    }
    history.shearForce = shear;
    out.force += shear;
  } else {
    history = WallContactHistory{};
  }
  return out;
}

}  // namespace claydem::physics
