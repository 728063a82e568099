// A platelet: a right prism, its convex polygon extruded along the polygon normal by the
// thickness t (SPEC 2). Body frame: polygon in the x-y plane with its area centroid at the
// origin, extrusion along body z from -t/2 to +t/2, so the body z axis is the platelet
// normal n and the origin is the centroid. Lengths in nm.
#pragma once

#include <vector>

#include "geometry/convex_polygon.hpp"
#include "geometry/result.hpp"
#include "geometry/types.hpp"

namespace claydem::geometry {

// Mass properties of the exact prism for unit density; multiply by a density for mass
// and inertia.
struct MassProperties {
  double volume = 0;             // A t [nm^3]
  Vec3 centroid = Vec3::Zero();  // body frame; zero by construction [nm]
  Mat3 inertia = Mat3::Zero();   // inertia tensor about the centroid per unit density [nm^5]
};

class Prism {
 public:
  // Re-centres the polygon on its area centroid. Refuses a non-finite or non-positive
  // thickness with a message carrying the value.
  static Result<Prism> create(const ConvexPolygon& polygon, double thickness);

  const ConvexPolygon& polygon() const { return polygon_; }  // centred, body frame
  double thickness() const { return thickness_; }            // t [nm]
  int edgeCount() const { return polygon_.size(); }

  // 2n body-frame vertices: the bottom facet (z = -t/2) in polygon order, then the top
  // facet (z = +t/2) in the same order; vertex i and i + n share a lateral edge.
  const std::vector<Vec3>& vertices() const { return vertices_; }
  const MassProperties& massProperties() const { return mass_; }

  // Characteristic radii (SPEC 8, the radius R_k of the contact stiffness).
  double equalVolumeSphereRadius() const;  // (3 V / 4 pi)^(1/3): 183 nm for the paper's platelets
  double halfThickness() const { return 0.5 * thickness_; }
  double equalAreaDiscRadius() const;  // sqrt(A / pi)
  // Radius of the smallest origin-centred sphere containing the prism (a cheap bound).
  double boundingRadius() const;

 private:
  Prism(ConvexPolygon polygon, double thickness);
  ConvexPolygon polygon_;
  double thickness_ = 0;
  std::vector<Vec3> vertices_;
  MassProperties mass_;
};

}  // namespace claydem::geometry
