// The 6x6 stiffness of what acts on one body (physics/stiffness_patch.hpp), the block
// preconditioner of the block and FIRE relaxations. Assembled per body from its pairs'
// patches (in increasing pair index) and its wall contacts, each taken with the other body
// held fixed (a block-Jacobi preconditioner of the assembly's stiffness).
//
// Why it is stable: each pair's stiffness couples two bodies through a positive
// semi-definite 12x12 term whose diagonal blocks are what each body receives here, and
// [A, -B; -B^T, C] <= 2 [A, 0; 0, C] for such a term; so the assembly's stiffness K obeys
// K <= 2 D with D = blockdiag(K_i). With masses M_i = s dt^2 K_i (+ the true inertia) the
// largest eigenvalue of M^-1 K is at most 2 / (s dt^2): omega dt <= sqrt(2 / s), which is
// 1 for the default s = 2 (explicit stability needs < 2). Unlike a scalar mass from the
// summed stiffness, a mode that nothing resists keeps its true inertia, so weight alone
// tips a platelet off an edge or slides it down a neighbour at the rate gravity gives.
#pragma once

#include <vector>

#include "engine/core/body_state.hpp"
#include "physics/laws/wall_contact.hpp"
#include "physics/stiffness_patch.hpp"

namespace claydem::engine {

// Adds a patch acting on a body with centroid `centroid` to its 6x6 stiffness `K`
// (translation, rotation about the centroid). The sign of the patch's normal is irrelevant.
// `load` is the net force on the body [pN] and `side` +1 if it is the patch's body 1 (or
// a wall's body), -1 if body 2: a slipping shear spring (patch.slip) is left out while the
// load drives the body on along its slip, as the one-sided tangent of a Coulomb slider.
void addStiffnessPatch(Mat6& K, const physics::StiffnessPatch& patch, const Vec3& centroid,
                       const Vec3& load = Vec3::Zero(), double side = 1.0);

// The patch of a wall contact: the wall's normal at the deepest vertex (where the overlap is
// measured), spread over the penetrating vertices, with the shear spring (if the wall has
// friction) at the penetration centroid, where it is loaded, and its slip direction.
physics::StiffnessPatch wallPatch(const physics::WallContactForce& contact, const Vec3& normal,
                                  const physics::WallContactParams& params);

// The true 6x6 inertia of a body: m I and the world inertia tensor R I_body R^T.
Mat6 trueInertia(double mass, const Mat3& bodyInertia, const Quat& orientation);

}  // namespace claydem::engine
