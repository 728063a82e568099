// Right prisms (SPEC 2): a convex polygon in the body x-y plane, extruded along body z
// from -t/2 to +t/2, and the exact mass properties of that solid per unit density.
//
// Inertia tensor about the centroid, I = integral of (|r|^2 1 - r r^T) dV. The prism is the
// product of the polygon (area A, central second moments Sxx = int x^2 dA, Syy, Sxy) and
// the interval [-t/2, t/2] (int dz = t, int z dz = 0, int z^2 dz = t^3/12), so
//   Ixx = t Syy + A t^3/12,  Iyy = t Sxx + A t^3/12,  Izz = t (Sxx + Syy),
//   Ixy = -t Sxy,  Ixz = Iyz = 0 (odd in z).
// Lengths nm, volume nm^3, inertia per unit density nm^5.
#include "geometry/prism.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace claydem::geometry {

Result<Prism> Prism::create(const ConvexPolygon& polygon, double thickness) {
  if (!(std::isfinite(thickness) && thickness > 0)) {
    char buf[32] = {};
    const auto res = std::to_chars(buf, buf + sizeof buf, thickness);
    return Result<Prism>::failure("prism thickness must be finite and > 0, got " +
                                  std::string(buf, res.ptr) + " nm");
  }
  return Result<Prism>::success(Prism(polygon.recentred(), thickness));
}

Prism::Prism(ConvexPolygon polygon, double thickness)
    : polygon_(std::move(polygon)), thickness_(thickness) {
  const int n = polygon_.size();
  const double half = 0.5 * thickness_;
  vertices_.reserve(2 * n);
  for (const Vec2& p : polygon_.vertices()) vertices_.emplace_back(p.x(), p.y(), -half);
  for (const Vec2& p : polygon_.vertices()) vertices_.emplace_back(p.x(), p.y(), half);

  const double area = polygon_.area();
  const AreaMoments s = polygon_.centralMoments();
  const double t = thickness_;
  const double zz = area * t * t * t / 12.0;  // int z^2 dV
  mass_.volume = area * t;
  mass_.centroid = Vec3::Zero();
  mass_.inertia = Mat3::Zero();
  mass_.inertia(0, 0) = t * s.yy + zz;
  mass_.inertia(1, 1) = t * s.xx + zz;
  mass_.inertia(2, 2) = t * (s.xx + s.yy);
  mass_.inertia(0, 1) = mass_.inertia(1, 0) = -t * s.xy;
}

double Prism::equalVolumeSphereRadius() const {
  return std::cbrt(3.0 * mass_.volume / (4.0 * std::numbers::pi));
}

double Prism::equalAreaDiscRadius() const { return std::sqrt(polygon_.area() / std::numbers::pi); }

double Prism::boundingRadius() const {
  double r2 = 0;
  for (const Vec3& v : vertices_) r2 = std::max(r2, v.squaredNorm());
  return std::sqrt(r2);
}

}  // namespace claydem::geometry
