// Where the mechanical contact between two platelets acts (SPEC 8): the centroid of the
// region where the two prisms, each inflated by half the mechanical cut-off gap d_m, overlap.
//
// GJK's closest points (and EPA's witness points) are unique only for strictly convex
// shapes. For prisms they are arbitrary along an edge lying on a face and over two nearly
// parallel facets, and jump between the ends of that edge or the corners of those facets
// from one step to the next: in a loaded bed the contact point of a 1 µN contact jumped by
// 200-400 nm, a torque jump of 1e8 pN nm, and the bodies never came to rest
// (docs/engine.md, "Contact points"). The overlap of the inflated solids moves continuously
// with the poses: it is a thin slab over the facets' overlap I for parallel facets (its
// centroid is then the centroid of I on the mid-plane, SPEC 8's rule), a wedge along an
// edge lying on a face, and a small corner for a vertex. Its centroid weights every part
// of the contact by how deep it is.
#pragma once

#include "geometry/prism.hpp"
#include "geometry/types.hpp"

namespace claydem::geometry {

struct ContactRegion {
  bool valid = false;            // false: the inflated prisms do not overlap with volume > 0
  double volume = 0;             // of the overlap of the inflated prisms [nm^3]
  Vec3 centroid = Vec3::Zero();  // its centroid, world frame [nm]
  // Its covariance about the centroid, (1/V) int (x - c)(x - c)^T dV, world frame [nm^2]:
  // how far the contact extends in each direction (a sliver along an edge lying on a face
  // is long along the edge and thin across it).
  Mat3 spread = Mat3::Zero();
};

// Each prism is inflated by `inflation` [nm] (>= 0): its facets move out by it and its
// polygon's edges move out by it (sharp corners, not the rounded Minkowski sum: the region
// is for the contact point only, the overlap u_n comes from the exact distance). The spread is
// computed only `withSpread` (zero otherwise): the block relaxations need it, the force does
// not. Allocation free after the first call on a thread.
ContactRegion contactRegion(const Prism& a, const Pose& poseA, const Prism& b, const Pose& poseB,
                            double inflation, bool withSpread = false);

}  // namespace claydem::geometry
