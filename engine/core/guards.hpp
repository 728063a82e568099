// Run guards (issue 4): checks made after a step that stop a run before it gives a silently
// wrong result. Each check names what it found (the bodies, the pair, the step) so that the
// protocol can write the last good checkpoint and stop with that message (docs/guards.md).
//
//  - non-finite: a NaN or infinite force, torque, position, orientation or velocity;
//  - deep overlap: a pair (or a platelet and a wall) overlapping by more than
//    `maxOverlapFraction` of the thinner platelet's thickness;
//  - left the box: a platelet's centroid outside the walls' inner faces by more than
//    `boxTolerance` (a platelet pushed through a wall).
//
// Called after Simulation::step(): the pair and wall results are those of the forces of that
// step (computed at its start), the positions, orientations and velocities those at its end.
// Wall checks (wall contacts, left the box) run only when the simulation has walls.
//
// Units: lengths in nm (physics/units.hpp).
#pragma once

#include <optional>
#include <string>

namespace claydem::engine {

class Simulation;

// YAML: the `guards:` section (enabled, max_overlap_fraction, box_tolerance).
struct GuardParams {
  bool enabled = true;
  double maxOverlapFraction = 0.5;  // of the thinner platelet's thickness; > 0
  double boxTolerance = 0.0;        // [nm] beyond the walls' inner faces; >= 0
};

enum class GuardKind { NonFinite, DeepOverlap, LeftBox };
// "non-finite", "deep overlap", "left the box".
const char* toString(GuardKind kind);

struct GuardViolation {
  GuardKind kind = GuardKind::NonFinite;
  long long step = 0;   // Simulation::stepCount() when found
  int body1 = -1;       // the body concerned (or the pair's first body)
  int body2 = -1;       // the pair's second body; -1 for a single body or a wall
  int wall = -1;        // 0..5 (xmin, xmax, ymin, ymax, zmin, zmax) for a wall; else -1
  double value = 0;     // deep overlap: the overlap u_n; left the box: the distance beyond
                        // the wall's inner face [nm]; non-finite: 0
  double limit = 0;     // the threshold `value` exceeded [nm]; non-finite: 0
  std::string message;  // one line naming the kind, the bodies or pair, the step and values
};

// Checks the state and the forces of the last step. Returns the first violation in a fixed
// order, so the message is the same for any number of threads; nullopt if every check
// passes or the guards are disabled. The order: kind (non-finite, then deep overlap, then
// left the box); within a kind, pairs in pair-list order (sorted by (i, j)), then wall
// contacts by body and wall (xmin..zmax), then body states by body (position, orientation,
// velocity, angular velocity). O(N + pairs); allocates only to build a violation's message.
std::optional<GuardViolation> checkGuards(const Simulation& simulation, const GuardParams& params);

}  // namespace claydem::engine
