// The pair list of a simulation: one record per candidate pair (i < j), kept across steps in
// (i, j) order, and what each pair produced in the current step.
#pragma once

#include <limits>

#include "geometry/prism_distance.hpp"
#include "geometry/types.hpp"
#include "physics/pair_interaction.hpp"

namespace claydem::engine {

// Per-pair record, kept across steps in (i, j) order.
struct PairRecord {
  int body1 = 0, body2 = 0;         // body1 < body2; n_c points from 2 towards 1
  geometry::PrismGjkCache gjk;      // warm start of the exact distance
  physics::ContactHistory history;  // shear force and rolling moment (SPEC 8)
  double distance = 0;              // last exact net distance d_n [nm]
  double travel1 = 0, travel2 = 0;  // the bodies' travel counters at that time [nm]
  bool known = false;               // `distance` has been computed
};

// What one pair produced this step.
struct PairResult {
  bool evaluated = false;    // forces computed (within the cut-off or in contact)
  bool interacting = false;  // non-zero DL, vdW or contact force
  bool contact = false;
  bool failed = false;  // the distance could not be computed (GJK/EPA): the step throws
  // n_z of the unit normal from body 2 towards body 1 where the distance was computed this
  // step (NaN where only the bound is known), for the fall of floating clusters (clusters.hpp).
  // A float in what would otherwise be padding: the record's size does not change.
  float normalZ = std::numeric_limits<float>::quiet_NaN();
  double theta = 0;
  double distanceBound = 0;   // a lower bound on d_n now [nm]
  double stiffness = 0;       // normal stiffness estimate [pN/nm] (PairStepForces)
  double overlap = 0;         // u_n [nm] (contact only)
  double forceMagnitude = 0;  // |F_dl| + |F_vdw| + |F_contact| [pN]
  Vec3 force1 = Vec3::Zero(), torque1 = Vec3::Zero(), torque2 = Vec3::Zero();
};

// What the block relaxations (block, fire) read of an evaluated pair besides its result,
// kept beside the results only by them (about 300 bytes a pair, and most candidate pairs are
// never evaluated): the closest points (each on its body's surface) and the unit normal from
// body 2 towards body 1, for the approach limiter; the stiffness patch, for the block masses
// (physics/stiffness_patch.hpp).
struct PairBlockInput {
  Vec3 pointOn1 = Vec3::Zero(), pointOn2 = Vec3::Zero(), normal = Vec3::UnitZ();
  physics::StiffnessPatch patch;
  // Periodic: the shift of body 2's image the pair was evaluated with (the points and the
  // patch lie beside body 1; body 2 sees them shifted back by it). Zero otherwise.
  Vec3 image2 = Vec3::Zero();
};

}  // namespace claydem::engine
