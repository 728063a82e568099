// How stiffly an interaction resists the motion of the bodies it acts on, as the quasi-static
// relaxation's block inertia scaling needs it (docs/engine.md, "Relaxation"). An interaction
// pushes along `normal` with stiffness `normal` over a region centred on `point` whose extent
// is `spread`; a sticking contact also resists sliding (`shear`) and rolling (`rolling`).
// Relative to a body with centroid c this is the 6x6 stiffness (translation, rotation)
//
//   k_n J J^T + 3 k_n [0, 0; 0, [n]x S [n]x^T] + k_s sum_t J_t J_t^T + k_r [0, 0; 0, P_t],
//   J = (n, (p - c) x n), J_t = (t, (p - c) x t) for the two tangents t, P_t = I - n n^T,
//
// where the tilt term is what a normal stiffness spread uniformly over the region resists
// when the body tips about p (3 S: the region's half-length squared along each direction,
// the largest lever). A point contact therefore leaves tipping about it free, an edge lying
// on a face resists tipping across the edge but not about it, and a face-to-face contact
// resists both. (engine/core/relaxation/block_mass.cpp assembles it.)
#pragma once

#include "geometry/types.hpp"

namespace claydem::physics {

struct StiffnessPatch {
  Vec3 point = Vec3::Zero();       // where the stiffness acts [nm]
  Vec3 direction = Vec3::UnitZ();  // unit normal n (from body 2 towards body 1)
  Mat3 spread = Mat3::Zero();      // covariance of the region about `point` [nm^2]
  double normal = 0;               // k_n, normal stiffness [pN/nm]
  double shear = 0;                // k_s of a sticking contact, else 0 [pN/nm]
  double rolling = 0;              // k_r of a contact below its rolling cap, else 0 [pN nm/rad]
};

}  // namespace claydem::physics
