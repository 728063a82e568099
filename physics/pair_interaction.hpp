// The total interaction between two platelets (SPEC 3-8): double-layer repulsion and van
// der Waals attraction over the facing facets' overlap, the edge-to-face van der Waals
// cuboid at large angles, the range limits and the mechanical cut-off gap, and the normal
// part of the mechanical contact. This is the one seam where interaction laws are composed.
//
// Every part returns a Wrench (force on platelet 1 and its moment about a stated reference
// point); platelet 2 receives the opposite force along the same line of action, so linear
// and angular momentum balance to round-off.
#pragma once

#include "geometry/bullet_hull.hpp"
#include "geometry/prism.hpp"
#include "geometry/types.hpp"
#include "physics/laws/rolling_contact.hpp"
#include "physics/medium.hpp"
#include "physics/stiffness_patch.hpp"
#include "physics/wrench.hpp"

namespace claydem::physics {

// Where the mechanical contact force acts (docs/physics.md, "Contact point").
enum class ContactPoint {
  Region,         // centroid of the overlap of the prisms inflated by d_m / 2 (default)
  ClosestPoints,  // SPEC 8 literally: midpoint of the closest points, centroid of I below
                  // parallel_tolerance. The force is then the gradient of K_n u_n^2 / 2 away
                  // from the parallel rule (energy tests), but the point jumps along an edge
                  // lying on a face.
};
const char* toString(ContactPoint point);

// How the colloidal forces follow from the laws (docs/physics.md, "Forces from the energy").
enum class ColloidForces {
  Printed,         // SPEC 4-6 as written (default): the double-layer pressure along the
                   // mid-plane normal, van der Waals along -n2, each over I or the cuboid
  EnergyGradient,  // a study option: minus the gradient, over platelet 1's six rigid
                   // motions, of the energy of the same parts (Derjaguin's for the double
                   // layer, Hamaker's for van der Waals). It equals Printed along the shift
                   // of SPEC 7 and adds what sliding and turning do to I and h: a field with
                   // a potential, which the printed one has not (docs/engine.md)
};
const char* toString(ColloidForces forces);

enum class Integration {
  Exact,  // the N_x -> infinity limit of the band scheme, closed forms per piece (default)
  Bands,  // the paper's N_x equal bands (paper Eq. 1, 9)
};
const char* toString(Integration integration);

struct InteractionParams {
  Integration integration = Integration::Exact;
  int bands = 8;               // N_x for Integration::Bands (paper: 8), 1..4096
  double cutoff = 10.0;        // no DLVO force beyond this net distance [nm]
  double mechanicalGap = 0.9;  // d_m [nm] (paper Table 1: 0.9 nm; Fig. 9: 1.0 nm)
  double vdwSwitchAngle = 73.0 * 0.017453292519943295;  // cuboid scheme above this theta [rad]
  double skipDoubleLayerAbove = -1;  // skip DL for theta above this [rad]; < 0: never (default)
  double skipVdwFrom = -1;           // skip vdW for theta in [from, to] [rad]; < 0: never
  double skipVdwTo = -1;
  double parallelTolerance =
      0.5 * 0.017453292519943295;  // below this theta the contact uses the mid-plane
                                   // normal (and, with ClosestPoints, the centroid of I) [rad]
  // Multiplies the double-layer and van der Waals wrenches (so also their stiffness), >= 0: a
  // study knob for the colloidal force against the weight and the contact (issue "Reproduce the
  // paper"), never a physical default. 0 switches both off: a mechanical-only bed, whose pairs
  // within the cut-off are still evaluated for their distance but carry no colloidal force.
  double dlvoScale = 1.0;
  ColloidForces colloidForces = ColloidForces::Printed;  // EnergyGradient: exact integration only
  // Mechanical contact: K_n from the modulus (or given directly), SPEC 8.
  double contactModulus = 10.0;   // E [MPa] (Table 1: 10 MPa)
  double normalStiffness = 0;     // K_n [pN/nm]; > 0 overrides the modulus (Fig. 9: 60 N/m)
  double stiffnessRatio = 2.0;    // xi_k = K_n / K_s (Table 1: 2.0)
  double friction = 0.5;          // mu (Table 1)
  double rollingFriction = 0.15;  // mu_r (Table 1)
  ContactRadius contactRadius = ContactRadius::EqualVolumeSphere;
  ContactPoint contactPoint = ContactPoint::Region;
};

struct PlacedPrism {
  const geometry::Prism* prism = nullptr;
  Pose pose;
};

struct PairForces {
  Wrench doubleLayer, vanDerWaals, mechanical;  // parts, each on platelet 1
  double theta = 0;                             // acute angle between the normals [rad]
  double netDistance = 0;                       // d_n [nm] (negative: overlap)
  bool vdwCuboid = false;                       // theta is in the large-angle scheme's range
  // Totals: force on each platelet and torque about its own centroid.
  Vec3 force1 = Vec3::Zero(), torque1 = Vec3::Zero();
  Vec3 force2 = Vec3::Zero(), torque2 = Vec3::Zero();
};

// Contact parameters of a pair from the interaction settings and the two prisms (Eq. 16).
ContactParams pairContactParams(const InteractionParams& params, const geometry::Prism& prism1,
                                const geometry::Prism& prism2);

// The relative motion of the two bodies over the last step, for the incremental shear and
// rolling springs (SPEC 8): centroid displacements [nm] and rotation vectors [rad].
struct PairMotion {
  Vec3 displacement1 = Vec3::Zero(), rotation1 = Vec3::Zero();
  Vec3 displacement2 = Vec3::Zero(), rotation2 = Vec3::Zero();
};

// One step of a pair in a simulation: everything of PairForces, with the full contact law
// (shear and rolling springs with their caps, history updated), plus what the integrator
// needs for its stable step.
struct PairStepForces : PairForces {
  // Estimated normal stiffness |dF/dd| [pN/nm]: K_n in contact plus the DLVO stiffness,
  // |F_dl| max(kappa, 2/h) + 3 |F_vdw| / h at h = max(d_n, d_m) (the double-layer force
  // decays no faster than exp(-kappa h) or 1/h^2, the slab vdW force as 1/h^3).
  double stiffness = 0;
  bool contact = false;      // u_n > 0
  bool interacting = false;  // a non-zero DL, vdW or contact force (SPEC 11)
  // The same stiffness with where and how it acts (physics/stiffness_patch.hpp): in contact
  // the contact region with its shear and rolling springs while they stick; otherwise the
  // facets' overlap I on the mid-plane (or the closest points when I is empty).
  StiffnessPatch patch;
};

// A static snapshot (SPEC 12): DLVO parts plus the normal contact force K_n (d_m - d_n) n_c.
PairForces evaluatePairStatic(const PlacedPrism& platelet1, const PlacedPrism& platelet2,
                              const geometry::ClosestPoints& closest, const Medium& medium,
                              const InteractionParams& params);

// One step: the DLVO parts as in evaluatePairStatic and the full rolling-resistance law with
// the pair's history (created on first touch, cleared on separation). `contact` comes from
// pairContactParams (computed once per template pair by the caller). The stiffness patch is
// filled only `withPatch` (the block relaxations; it costs the regions' second moments).
PairStepForces evaluatePairStep(const PlacedPrism& platelet1, const PlacedPrism& platelet2,
                                const geometry::ClosestPoints& closest, const Medium& medium,
                                const InteractionParams& params, const ContactParams& contact,
                                const PairMotion& motion, ContactHistory& history,
                                bool withPatch = false);

}  // namespace claydem::physics
