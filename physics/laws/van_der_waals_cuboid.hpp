// Van der Waals attraction at large inclination: the edge-to-face cuboid (paper Eq. 12,
// Figure 7; SPEC 6).
//
// z = n2, the normal of platelet 2's facing facet pointing to platelet 1. E is the vertex
// of platelet 1 nearest to that plane; EA the lateral (extrusion) edge through E (length
// t1 along n1). Of the two lateral faces sharing EA, EABF is the one whose outward normal
// is closest to -n2. The thin cuboid EABF-IJKL extrudes that face into the platelet (along
// its inward normal) by L = the mean edge length of platelet 1's polygon. The force on
// platelet 1 is the integral of f(h) (physics/laws/van_der_waals_slab.hpp) over the cuboid,
// along -n2, with h a point's distance to the plane plus the cut-off shift delta (SPEC 7).
#pragma once

#include "geometry/prism.hpp"
#include "geometry/types.hpp"
#include "physics/laws/van_der_waals_slab.hpp"
#include "physics/wrench.hpp"

namespace claydem::physics {

// The infinite slab 2': its upper plane normal . r = offset, thickness below it.
struct SlabPlane {
  Vec3 normal = Vec3::UnitZ();  // unit, from platelet 2 towards platelet 1
  double offset = 0;            // [nm]
  double thickness = 0;         // t2 [nm]

  double distance(const Vec3& point) const { return normal.dot(point) - offset; }
};

// A parallelepiped: corner + a e1 + b e2 + c e3 for a, b, c in [0, 1].
struct Parallelepiped {
  Vec3 corner = Vec3::Zero();
  Vec3 edge1 = Vec3::Zero(), edge2 = Vec3::Zero(), edge3 = Vec3::Zero();  // [nm]
};

// The cuboid EABF-IJKL of platelet 1 for the given plane: corner E, edge1 = EA, edge2 = EF,
// edge3 = EI.
Parallelepiped edgeToFaceCuboid(const geometry::Prism& prism1, const Pose& pose1,
                                const SlabPlane& plane);

// The integral of f(h + shift) over the parallelepiped, directed along -plane.normal, with
// its exact moment (reference point: the corner). Accurate (< 1e-9 relative) for every
// orientation, including edges exactly parallel to the plane, where the printed closed
// form divides by zero.
Wrench parallelepipedAttraction(const Parallelepiped& box, const SlabPlane& plane,
                                const VanDerWaalsSlabLadder& ladder, double shift);

// The energy of the same parallelepiped in the slab's field [pN nm = zJ]: the integral of
// u(h + shift) = -T_1(h + shift) over it (the same nested closed forms one level up, T_4 the
// deepest). Moving the box away from the plane by s adds s to every h, so -dE/ds is exactly
// parallelepipedAttraction's force.
double parallelepipedEnergy(const Parallelepiped& box, const SlabPlane& plane,
                            const VanDerWaalsSlabLadder& ladder, double shift);

// The part of the cuboid that lies over platelet 2's facet (docs/physics.md, "Cuboid
// footprint"): the area fraction of the near face EABF, projected orthogonally on platelet 2's
// facet plane, that falls inside platelet 2's polygon, in [0, 1]. SPEC 6's slab 2' is
// infinite, so a platelet standing beside platelet 2's rim would be pulled towards a plane
// that is not there; the engine multiplies the cuboid's wrench by this fraction. It is 1
// whenever the face lies over the facet (every configuration of the paper's figures) and
// falls continuously to 0 as the face moves past the rim. A face seen edge-on (zero projected
// area, impossible above the switch angle) counts as 1, SPEC 6 as written.
double cuboidFootprintFraction(const Parallelepiped& box, const geometry::Prism& prism2,
                               const Pose& pose2);

// SPEC 6 end to end: edgeToFaceCuboid then parallelepipedAttraction.
Wrench vanDerWaalsCuboid(const geometry::Prism& prism1, const Pose& pose1, const SlabPlane& plane,
                         const VanDerWaalsSlabLadder& ladder, double shift);

}  // namespace claydem::physics
