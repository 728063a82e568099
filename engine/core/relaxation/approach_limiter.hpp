// How fast a body may approach what it does not touch yet (docs/engine.md, "Relaxation").
//
// With masses that follow the stiffness mode by mode, a body is light along any direction in
// which nothing resists it yet, and a contact that forms within one step would meet it at
// full speed: a stiff spring (600 N/m) closing on a light body chatters in and out. Counting
// the contact's spring in the mass before it forms (the capped scheme) freezes the last
// nanometre of any approach driven by a weak load: under its own weight a platelet then
// moved ~1e-10 nm per step a step short of whatever it approached.
//
// Instead, each vertex of the body that is beyond d_m from a separating plane (a wall, or
// the plane through a neighbour's closest point normal to the pair) may approach that plane
// per step by at most
//     share * (0.9 (g_k - d_m) + load / K_n),
// g_k its distance to the plane, load = max(|F|, |M| / R_b) the load pushing the body and
// K_n the contact's stiffness: the gap beyond d_m shrinks geometrically until it is within
// the spring compression that carries the load, so the contact forms at its equilibrium
// overlap. share = 1/2 for a pair (both bodies move) and for the moving top wall, 1 for the
// other walls. The whole twist (v, omega) is scaled, so that its screw axis stays put: a
// body turning about a contact pivot keeps the pivot on the contact.
#pragma once

#include <vector>

#include "geometry/types.hpp"

namespace claydem::engine {

struct ApproachPlane {
  Vec3 normal = Vec3::UnitZ();  // unit, pointing towards the body
  Vec3 point = Vec3::Zero();    // a point of the plane [nm]
  double share = 1.0;           // the body's share of the allowed approach
  double landing = 0.0;         // load / K_n [nm]
};

// Limits the body's velocity v [nm/ns] and angular velocity omega [rad/ns] for a step dt
// so that no vertex (world positions `vertices`, centroid `centroid`) farther than `gap`
// (d_m) from a plane approaches it by more than its allowance. Two passes over the planes,
// in their order (a later plane's correction can only slow the earlier ones' approach,
// except through a rotation that was moving a vertex away).
void limitApproach(const std::vector<ApproachPlane>& planes, const std::vector<Vec3>& vertices,
                   const Vec3& centroid, double gap, double dt, Vec3& v, Vec3& omega);

}  // namespace claydem::engine
