// Clusters of platelets, and the fall of those that nothing carries (SPEC 10: "nothing falls";
// docs/engine.md, "Floating flocs").
//
// Platelets linked by interacting pairs (any double-layer, van der Waals or contact force)
// form a cluster. A cluster is carried when one of its platelets touches something that can
// hold weight: the floor, or a side wall with friction (a frictionless side wall pushes only
// sideways, the top wall only down). A cluster that nothing carries is falling, however
// balanced each of its platelets is: the pair forces inside it cancel, so its net force is
// its weight (plus the sideways pushes of frictionless walls and the top wall's push down).
//
// Inertia scaling cannot let it fall. Each platelet's scaled mass counts the stiffness of the
// bonds inside the cluster (~1e5 pN/nm), and its weight (4e-4 pN) then moves it ~1e-9 nm per
// step: a floc that formed in the water hangs there for good, and the per-platelet "supported"
// test of the first version counted it as at rest. The rigid translation of a floating
// cluster is a mode that nothing inside it resists (the null space of its stiffness, as a
// floating subdomain's in FETI), so it is moved as a whole: down, by half its clearance to
// anything outside it beyond d_m (the floor, platelets of other clusters) plus the overlap
// that its weight would press into a contact, and at most the free step.
#pragma once

#include <utility>
#include <vector>

#include "engine/core/body_state.hpp"
#include "engine/core/pair_records.hpp"
#include "engine/core/platelet_library.hpp"
#include "engine/core/wall_contacts.hpp"
#include "engine/core/walls.hpp"
#include "physics/laws/wall_contact.hpp"

namespace claydem::engine {

struct Clusters {
  // Per body: the smallest body index of its cluster (its label, the same for any thread
  // count and any order of the pairs).
  std::vector<int> root;
  // Per body, valid at roots: the cluster is carried (touches the floor, or a side wall with
  // friction).
  std::vector<unsigned char> carried;
  // Per body, valid at roots: the cluster's weight [pN] and the softest wall contact of its
  // platelets, K_n [pN/nm].
  std::vector<double> weight, wallStiffness;
  int floating = 0;        // clusters that nothing carries
  int floatingBodies = 0;  // the platelets in them
};

// The interacting pairs (pairs[k] with results[k].interacting) as (body1, body2), in blocks
// whose concatenation is in pair order: what the labelling reads, 8 bytes a link instead of a
// 256-byte record and result for every candidate pair (most of which do not interact).
using Links = std::vector<std::vector<std::pair<int, int>>>;
// OpenMP, one block of pairs per thread; `links` keeps its capacity from step to step.
void interactingLinks(const std::vector<PairRecord>& pairs, const std::vector<PairResult>& results,
                      Links& links);

// Labels the clusters of the interacting pairs `links` (interactingLinks) and marks
// the carried ones from the bodies' wall contacts. A cluster whose lowest platelet is within
// W / K_n of touching the floor (W the cluster's weight, K_n the softest contact of its
// platelets with a wall) also counts as carried: at that depth a contact would carry no more
// than its weight, and the floor contact of a bed pressed by its weight alone opens and closes
// at that scale from one step to the next. wallReach: the gap within which wallOut holds the
// exact gap (beyond it a lower bound, evaluateBodyWalls). O(links + bodies), serial.
void labelClusters(const Links& links, const WallContacts& wallOut,
                   const std::vector<int>& templateIds, const PlateletLibrary& library,
                   const std::vector<physics::WallContactParams>& wallContact, double mechanicalGap,
                   double wallReach, bool sideWallsCarry, Clusters& out);

// What the fall of the floating clusters needs of the step just taken.
struct ClusterFallInput {
  const std::vector<PairRecord>& pairs;
  const std::vector<PairResult>& results;  // distanceBound: d_n (or a lower bound) before the step
  const WallContacts& wallOut;             // the floor's gap before it
  const std::vector<int>& templateIds;
  const PlateletLibrary& library;         // the pairs' contact stiffness K_n [pN/nm]
  const std::vector<double>& stepLength;  // per body: the largest point displacement of the
                                          // step just taken [nm]
  double mechanicalGap;                   // d_m [nm]
  double freeStep;                        // [nm]
};

// Moves every floating cluster down (along -z) as a rigid body, after the relaxation's step:
// by 0.5 max(c - d_m, 0) + W / K_n, at most the free step, where c is the cluster's
// clearance (the least of its platelets' gaps to the floor, each less what the step just taken
// can have dropped a point of it, -dz + |dtheta| R_b, and of what its pairs to platelets of
// other clusters allow, each less the step lengths of its two ends) and W / K_n
// the overlap at which a contact carries the cluster's weight W. A pair whose distance d was
// computed this step allows a fall of (d - d_m) / n_z (n the unit normal from the other
// platelet towards the falling one: the distance stays above its tangent as one convex body
// translates past another), without limit when n_z <= 0, a neighbour beside or above it. The
// positions, the last displacements (so that the contact springs see the move), the travel
// counters and the step lengths get the fall; a lone floating platelet's velocity and spin,
// which no force damps, are removed (the fall is its motion).
void fallFloatingClusters(const Clusters& clusters, const ClusterFallInput& in,
                          std::vector<Vec3>& positions, BodyMotion& motion,
                          std::vector<double>& stepLength);

}  // namespace claydem::engine
