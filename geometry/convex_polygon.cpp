// Strictly convex planar polygons (SPEC 2): validation, orientation and the exact area
// integrals (area, centroid, second moments) of the platelet's planar shape.
//
// Area integrals use the triangle fan from the origin: each edge (p_i, p_{i+1}) and the
// origin span a signed triangle of doubled area c_i = p_i x p_{i+1}; integrating the
// monomials 1, x, x^2, xy, y^2 exactly over each triangle and summing gives the polygon's
// integrals (Green's theorem). Lengths in nm, areas in nm^2, second moments in nm^4.
#include "geometry/convex_polygon.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace claydem::geometry {
namespace {

// Relative tolerance of the degeneracy checks: two vertices closer than kRelTol times the
// polygon's size are "repeated", and a vertex whose turn has |sin| <= kRelTol is
// "collinear". Far above double rounding (1e-16), far below any physical platelet shape.
constexpr double kRelTol = 1e-12;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Shortest round-trip decimal form of a coordinate, so that messages show "0.4", not
// "0.40000000000000002".
std::string formatNumber(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

std::string formatVertex(int index, const Vec2& p) {
  return "vertex " + std::to_string(index) + " (" + formatNumber(p.x()) + ", " +
         formatNumber(p.y()) + ")";
}

// Doubled signed area (> 0 counter-clockwise), accumulated relative to vertex 0 so that a
// polygon far from the origin does not lose digits to cancellation.
double doubledSignedArea(const std::vector<Vec2>& v) {
  const int n = static_cast<int>(v.size());
  double sum = 0;
  for (int i = 1; i + 1 < n; ++i) sum += cross(v[i] - v[0], v[i + 1] - v[0]);
  return sum;
}

}  // namespace

Result<ConvexPolygon> ConvexPolygon::create(std::vector<Vec2> vertices) {
  const int n = static_cast<int>(vertices.size());
  if (n < 3) {
    return Result<ConvexPolygon>::failure("polygon needs at least 3 vertices, got " +
                                          std::to_string(n));
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(vertices[i].x()) || !std::isfinite(vertices[i].y())) {
      return Result<ConvexPolygon>::failure("polygon has a non-finite coordinate at " +
                                            formatVertex(i, vertices[i]));
    }
  }

  // Size scale: the bounding-box diagonal.
  Vec2 lo = vertices[0];
  Vec2 hi = vertices[0];
  for (const Vec2& p : vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double size = (hi - lo).norm();
  for (int j = 1; j < n; ++j) {
    for (int i = 0; i < j; ++i) {
      if ((vertices[j] - vertices[i]).norm() <= kRelTol * size) {
        return Result<ConvexPolygon>::failure("polygon " + formatVertex(j, vertices[j]) +
                                              " repeats " + formatVertex(i, vertices[i]));
      }
    }
  }

  // Turn at vertex i: cross product of the incoming and outgoing edges. Zero (relative to
  // the edge lengths) means collinear neighbours; the orientation is the sign of the
  // signed area, or of the first turn if the area vanishes (a symmetric bow-tie).
  auto turn = [&](int i) {
    const Vec2 in = vertices[i] - vertices[(i + n - 1) % n];
    const Vec2 out = vertices[(i + 1) % n] - vertices[i];
    return std::pair{cross(in, out), in.norm() * out.norm()};
  };
  for (int i = 0; i < n; ++i) {
    const auto [c, scale] = turn(i);
    if (std::abs(c) <= kRelTol * scale) {
      return Result<ConvexPolygon>::failure(
          "polygon has collinear consecutive vertices at " + formatVertex(i, vertices[i]) +
          " (neighbours " + formatVertex((i + n - 1) % n, vertices[(i + n - 1) % n]) + " and " +
          formatVertex((i + 1) % n, vertices[(i + 1) % n]) + ")");
    }
  }
  const double area2 = doubledSignedArea(vertices);
  const double orientation =
      area2 != 0 ? std::copysign(1.0, area2) : std::copysign(1.0, turn(0).first);
  for (int i = 0; i < n; ++i) {
    if (turn(i).first * orientation < 0) {
      return Result<ConvexPolygon>::failure("polygon is not strictly convex at " +
                                            formatVertex(i, vertices[i]));
    }
  }

  // All turns have one sign, but a star (pentagram) does too: a convex polygon turns by
  // exactly 2 pi in total, a polygon winding k times by 2 pi k. Each exterior angle is in
  // (0, pi), so the first vertex where the running sum passes 2 pi (with slack far above
  // rounding) is where the boundary starts its second lap.
  double turning = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 in = vertices[i] - vertices[(i + n - 1) % n];
    const Vec2 out = vertices[(i + 1) % n] - vertices[i];
    turning += std::atan2(std::abs(cross(in, out)), in.dot(out));
    if (turning > 2 * std::numbers::pi * (1 + 1e-9)) {
      return Result<ConvexPolygon>::failure(
          "polygon is not strictly convex at " + formatVertex(i, vertices[i]) +
          ": its boundary winds more than once around the interior (self-intersecting)");
    }
  }

  if (!(std::abs(area2) > 0)) {
    return Result<ConvexPolygon>::failure("polygon has non-positive area " +
                                          formatNumber(0.5 * std::abs(area2)));
  }
  if (orientation < 0) std::reverse(vertices.begin(), vertices.end());
  return Result<ConvexPolygon>::success(ConvexPolygon(std::move(vertices)));
}

ConvexPolygon::ConvexPolygon(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  // Shoelace area and centroid about vertex 0 (the fan from p_0 has n - 2 triangles), then
  // shifted back: keeps full relative precision for polygons far from the origin.
  const int n = size();
  const Vec2& o = vertices_[0];
  double area2 = 0;
  Vec2 firstMoment6 = Vec2::Zero();  // 6 * integral of (p - o) dA
  for (int i = 1; i + 1 < n; ++i) {
    const Vec2 a = vertices_[i] - o;
    const Vec2 b = vertices_[i + 1] - o;
    const double c = cross(a, b);
    area2 += c;
    firstMoment6 += c * (a + b);  // triangle (0, a, b): centroid (a + b) / 3, area c / 2
  }
  area_ = 0.5 * area2;
  centroid_ = o + firstMoment6 / (3.0 * area2);
}

AreaMoments ConvexPolygon::centralMoments() const {
  // Fan from the centroid: triangle (0, a, b) of doubled area c has
  //   int x^2 dA = c (a_x^2 + a_x b_x + b_x^2) / 12,
  //   int x y dA = c (2 a_x a_y + a_x b_y + b_x a_y + 2 b_x b_y) / 24.
  const int n = size();
  AreaMoments m;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = vertices_[i] - centroid_;
    const Vec2 b = vertices_[(i + 1) % n] - centroid_;
    const double c = cross(a, b);
    m.xx += c * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x());
    m.yy += c * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y());
    m.xy += c * (2 * a.x() * a.y() + a.x() * b.y() + b.x() * a.y() + 2 * b.x() * b.y());
  }
  m.xx /= 12.0;
  m.yy /= 12.0;
  m.xy /= 24.0;
  return m;
}

double ConvexPolygon::perimeter() const {
  const int n = size();
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += (vertices_[(i + 1) % n] - vertices_[i]).norm();
  return sum;
}

ConvexPolygon ConvexPolygon::recentred() const {
  std::vector<Vec2> shifted(vertices_);
  for (Vec2& p : shifted) p -= centroid_;
  return ConvexPolygon(std::move(shifted));
}

ConvexPolygon ConvexPolygon::scaled(double sx, double sy) const {
  if (!(std::isfinite(sx) && std::isfinite(sy) && sx != 0 && sy != 0)) {
    throw std::invalid_argument(
        "ConvexPolygon::scaled: factors must be finite and non-zero, got (" + formatNumber(sx) +
        ", " + formatNumber(sy) + ")");
  }
  std::vector<Vec2> out(vertices_);
  for (Vec2& p : out) p = Vec2(sx * p.x(), sy * p.y());
  // A reflection (sx sy < 0) reverses the orientation; restore counter-clockwise order.
  if (sx * sy < 0) std::reverse(out.begin(), out.end());
  return ConvexPolygon(std::move(out));
}

}  // namespace claydem::geometry
