#include "engine/core/relaxation/approach_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace claydem::engine {
namespace {

// The allowed approach of a vertex at distance g from the plane.
double allowance(const ApproachPlane& plane, double g, double gap) {
  return plane.share * (0.9 * (g - gap) + plane.landing);
}

void limitOne(const ApproachPlane& plane, const std::vector<Vec3>& vertices, const Vec3& c,
              double gap, double dt, Vec3& v, Vec3& omega) {
  const Vec3& n = plane.normal;
  // Approach of vertex k this step: t + r_k, t = -n . v dt, and r_k the turn's part,
  // -n . (omega x (x_k - c)) dt to first order plus (|omega| dt)^2 |x_k - c| / 2, a bound on
  // the second-order part of the screw motion (motion_common.hpp).
  const double t = -n.dot(v) * dt;
  const double turn2 = omega.squaredNorm() * dt * dt;
  auto rotation = [&](const Vec3& x) {
    return -n.dot(omega.cross(x - c)) * dt + 0.5 * turn2 * (x - c).norm();
  };
  double excess = -std::numeric_limits<double>::infinity();
  for (const Vec3& x : vertices) {
    const double g = n.dot(x - plane.point);
    if (g < gap) continue;  // touching already: the contact's stiffness holds it
    excess = std::max(excess, t + rotation(x) - allowance(plane, g, gap));
  }
  if (!(excess > 0)) return;
  // Scale the whole twist, so that the screw axis stays where it is: a body turning about a
  // contact it touches keeps its pivot on the contact (slowing the translation alone would
  // lift the pivot off it). Scaling (v, omega) by s <= 1 scales every first-order approach
  // by s and the second-order part by s^2 <= s.
  double scale = 1.0;
  for (const Vec3& x : vertices) {
    const double g = n.dot(x - plane.point);
    if (g < gap) continue;
    const double approach = t + rotation(x);
    const double allowed = allowance(plane, g, gap);
    if (approach > allowed) scale = std::min(scale, std::max(0.0, allowed) / approach);
  }
  v *= scale;
  omega *= scale;
}

}  // namespace

void limitApproach(const std::vector<ApproachPlane>& planes, const std::vector<Vec3>& vertices,
                   const Vec3& centroid, double gap, double dt, Vec3& v, Vec3& omega) {
  for (int pass = 0; pass < 2; ++pass) {
    for (const ApproachPlane& p : planes) limitOne(p, vertices, centroid, gap, dt, v, omega);
  }
}

}  // namespace claydem::engine
