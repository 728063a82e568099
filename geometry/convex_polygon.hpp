// Strictly convex planar polygons: the planar shape of a clay platelet (SPEC 2).
// Vertices are stored counter-clockwise; lengths in nm (internal unit).
#pragma once

#include <vector>

#include "geometry/result.hpp"
#include "geometry/types.hpp"

namespace claydem::geometry {

// Second moments of area about the polygon's own centroid [nm^4].
struct AreaMoments {
  double xx = 0;  // integral of x^2 dA
  double yy = 0;  // integral of y^2 dA
  double xy = 0;  // integral of x y dA
};

class ConvexPolygon {
 public:
  // Validates and orients counter-clockwise. Refuses (with a message naming the vertex):
  // fewer than 3 vertices, repeated vertices, a non-finite coordinate, collinear
  // consecutive vertices or a reflex angle (not strictly convex), non-positive area.
  // Clockwise input is accepted and reversed.
  static Result<ConvexPolygon> create(std::vector<Vec2> vertices);

  const std::vector<Vec2>& vertices() const { return vertices_; }
  int size() const { return static_cast<int>(vertices_.size()); }
  double area() const { return area_; }               // [nm^2]
  const Vec2& centroid() const { return centroid_; }  // area centroid [nm]
  AreaMoments centralMoments() const;                 // about centroid()
  double perimeter() const;
  double meanEdgeLength() const { return perimeter() / size(); }

  // The same polygon translated so that its area centroid is at the origin.
  ConvexPolygon recentred() const;
  // Scaled about the origin by (sx, sy); stays convex for positive factors.
  ConvexPolygon scaled(double sx, double sy) const;

 private:
  explicit ConvexPolygon(std::vector<Vec2> vertices);
  std::vector<Vec2> vertices_;
  double area_ = 0;
  Vec2 centroid_ = Vec2::Zero();
};

}  // namespace claydem::geometry
