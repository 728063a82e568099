// Intersection of two convex polygons in a plane (SPEC 3: the overlap I of the facing
// facets' projections). Allocation-free: polygons live in fixed-capacity arrays, since this
// runs once per interacting pair per step.
#pragma once

#include <array>

#include "geometry/types.hpp"

namespace claydem::geometry {

// Largest vertex count of a platelet polygon; the intersection of two such polygons has at
// most twice as many vertices.
inline constexpr int kMaxPolygonVertices = 64;

struct SmallPolygon {
  static constexpr int kCapacity = 2 * kMaxPolygonVertices;
  std::array<Vec2, kCapacity> vertices;
  int size = 0;

  void push(const Vec2& v) { vertices[size++] = v; }
  const Vec2& operator[](int i) const { return vertices[i]; }
  Vec2& operator[](int i) { return vertices[i]; }
  bool empty() const { return size < 3; }
};

// Twice the signed area (positive for counter-clockwise).
double signedDoubleArea(const SmallPolygon& polygon);
double area(const SmallPolygon& polygon);
// Area centroid; the vertex mean for a degenerate polygon.
Vec2 centroid(const SmallPolygon& polygon);

// The spread of a polygon: its area, area centroid and covariance about the centroid,
// (1/A) int (x - c)(x - c)^T dA [length^2]. Zero covariance for a degenerate polygon.
struct PolygonSpread {
  double area = 0;
  Vec2 centroid = Vec2::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
};
PolygonSpread polygonSpread(const SmallPolygon& polygon);

// Reverses a clockwise polygon so that it is counter-clockwise.
void makeCounterClockwise(SmallPolygon& polygon);

// The intersection of two counter-clockwise convex polygons (Sutherland-Hodgman: the
// subject clipped by each edge of the convex clip polygon), counter-clockwise, with
// repeated and collinear vertices removed. Empty (size < 3) if the overlap has no area.
SmallPolygon intersectConvex(const SmallPolygon& subject, const SmallPolygon& clip);
// The same, written into `out` (must not alias the inputs); avoids copying the arrays.
void intersectConvex(const SmallPolygon& subject, const SmallPolygon& clip, SmallPolygon& out);

}  // namespace claydem::geometry
