// Platelet-wall contact (SPEC 9): mechanical only, from the same cut-off gap d_m as
// platelet pairs, with optional Coulomb friction (default 0: a lubricated oedometer).
//
// A platelet lying on a wall touches it over a whole face, where "the closest point" is
// arbitrary. The law therefore uses every penetrating vertex: with u_k = d_m - (n.x_k - c)
// for the vertices k with u_k > 0, the normal force is K_n max_k u_k along the wall's
// inward normal n, applied at the penetration-weighted centroid sum u_k x_k / sum u_k.
// A platelet lying flat (all facet vertices equally deep) is pushed through the facet's
// centroid, so it rests flat without spurious spin; a tilted one is pushed at its deepest
// corner, which rights it. K_n = 2 E R with R the platelet's contact radius (R2 -> inf).
#pragma once

#include <vector>

#include "geometry/types.hpp"

namespace claydem::physics {

// Inside the box: normal.x >= offset; normal is the unit inward normal.
struct WallPlane {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0;  // [nm]
  double distance(const Vec3& x) const { return normal.dot(x) - offset; }
};

struct WallContactParams {
  double normalStiffness = 0;  // K_n [pN/nm]
  double shearStiffness = 0;   // K_s [pN/nm]
  double friction = 0;         // mu; 0: frictionless
  double gap = 0.9;            // d_m [nm]
};

struct WallContactHistory {
  Vec3 shearForce = Vec3::Zero();  // on the body, tangent to the wall [pN]
};

struct WallContactForce {
  bool contact = false;
  Vec3 force = Vec3::Zero();  // on the body [pN]
  Vec3 point = Vec3::Zero();  // point of application [nm]
  double overlap = 0;         // max_k u_k [nm]
  double gap = 0;             // min_k (n.x_k - c): the lowest vertex's distance [nm]
};

// worldVertices: the platelet's vertices in the world frame. displacement: the body's
// motion at the contact point this step (for the shear spring) [nm].
WallContactForce evaluateWallContact(const std::vector<Vec3>& worldVertices, const WallPlane& wall,
                                     const WallContactParams& params, const Vec3& pointDisplacement,
                                     WallContactHistory& history);

}  // namespace claydem::physics
