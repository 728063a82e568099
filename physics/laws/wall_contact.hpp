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
  // Spread of the penetrating vertices about `point`, sum_k u_k (x_k - p)(x_k - p)^T / sum u_k
  // [nm^2]: how far the contact extends, which sets how stiffly it resists tilting
  // (the block inertia scaling, docs/engine.md).
  Mat3 spread = Mat3::Zero();
  Vec3 deepest = Vec3::Zero();  // the deepest vertex, where max_k u_k is measured [nm]
  bool sliding = false;         // the Coulomb cap was active (no shear stiffness then)
};

// The body's motion over the last step, for the shear spring: its centroid now [nm], the
// centroid's displacement [nm] and its turn [rad] (physics/rigid_increment.hpp).
struct BodyStep {
  Vec3 centroid = Vec3::Zero();
  Vec3 displacement = Vec3::Zero();
  Vec3 rotation = Vec3::Zero();
};

// worldVertices: the platelet's vertices in the world frame.
WallContactForce evaluateWallContact(const std::vector<Vec3>& worldVertices, const WallPlane& wall,
                                     const WallContactParams& params, const BodyStep& lastStep,
                                     WallContactHistory& history);

}  // namespace claydem::physics
