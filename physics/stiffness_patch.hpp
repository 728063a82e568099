// How stiffly an interaction resists the motion of the bodies it acts on, as the quasi-static
// relaxation's block inertia scaling needs it (docs/engine.md, "Relaxation"). An interaction
// pushes along `normal` with stiffness `normal` over a region centred on `point` whose extent
// is `spread`; a contact also resists sliding (`shear`, at its own point `shearPoint`, one-sided
// while it slips) and rolling below its cap (`rolling`), and any force turning round an edge
// resists sliding past it (`geometric`). Relative to a body with centroid c this is the 6x6
// stiffness (translation, rotation)
//
//   k_n J J^T + 3 k_n [0, 0; 0, [n]x S [n]x^T] + k_g sum_t J_t J_t^T + k_s sum_t J'_t J'_t^T
//     + k_r [0, 0; 0, P_t],
//   J = (n, (p - c) x n), J_t = (t, (p - c) x t), J'_t = (t, (p_s - c) x t) for the two
//   tangents t, P_t = I - n n^T,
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
  // Where the shear spring acts: the point whose increment loads it (a contact's force point,
  // the region's centroid or the wall's penetration centroid), not where the overlap is
  // measured. A shear spring placed at the deepest vertex of a platelet lying flat on a
  // floor left the spin about that corner free while the friction, applied at the face's
  // centre, drove it: the platelet spun at the step cap for ever (2026-12-18).
  Vec3 shearPoint = Vec3::Zero();  // [nm]
  double shear = 0;                // k_s of a contact's shear spring [pN/nm]
  // While the shear spring is at its Coulomb cap: the unit direction in which body 1 slides
  // relative to body 2 (against the friction on body 1); zero while it sticks. The spring's
  // tangent stiffness is then one-sided, as in elasto-plasticity: none while the load keeps
  // the slip going, k_s once the slip would reverse (the spring unloads elastically). The
  // block mass chooses from the body's load (block_mass.hpp).
  Vec3 slip = Vec3::Zero();
  double rolling = 0;  // k_r of a contact below its rolling cap, else 0 [pN nm/rad]
  // Geometric stiffness |F| / d across the normal at `point`, whatever the friction does: a
  // force pulled round a corner or an edge turns as the bodies slide past each other [pN/nm].
  double geometric = 0;
};

}  // namespace claydem::physics
