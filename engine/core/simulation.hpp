// The simulation state and one step of the pipeline (SPEC 9, 10; docs/engine.md):
//
//   broad phase (AABB tree, boxes inflated by (cut-off + skin)/2, rebuilt only when some
//   body has travelled more than skin/2)  ->  narrow phase per candidate (skipped while a
//   conservative bound keeps the pair beyond the cut-off; otherwise the prism GJK,
//   warm-started from the pair's cache)  ->  pair law (physics::evaluatePairStep, with the
//   pair's contact history)  ->  gather per body in a fixed order (CSR lists sorted by pair
//   index) plus walls and gravity  ->  integrate.
//
// Every parallel loop writes only its own slots and every sum runs in a fixed order, so the
// result is bitwise identical for any number of OpenMP threads (SPEC 10).
//
// Two integrators:
//  - dynamic: true masses and the full inertia tensor, no damping; leapfrog for the centroid
//    and for the world angular momentum (which makes linear and angular momentum exact to
//    round-off when forces and torques balance pairwise); for validation.
//  - quasi-static: PFC's local non-viscous damping and per-body inertia scaling, mass
//    per axis a, m_i,a = max(m_true, s (k_i + w_i,a) dt^2), and a scalar rotational inertia
//    max(I_max, s (k_i + sum_a w_i,a) R_b^2 dt^2), k_i the sum of the body's pair
//    stiffnesses (which include the DLVO stiffness), w_i,a that of its walls normal to axis
//    a, s = stiffness_safety; plus a per-body displacement cap from its clearance
//    (docs/engine.md).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/assembly/configuration.hpp"
#include "engine/config/scenario_config.hpp"
#include "engine/core/platelet_library.hpp"
#include "engine/observe/observables.hpp"
#include "geometry/aabb_tree.hpp"
#include "geometry/prism_distance.hpp"
#include "physics/laws/wall_contact.hpp"
#include "physics/medium.hpp"
#include "physics/pair_interaction.hpp"

namespace claydem::engine {

namespace checkpoint {
class ByteWriter;
class ByteReader;
}  // namespace checkpoint

struct SimulationParams {
  physics::MediumParams medium;
  physics::InteractionParams interaction;
  IntegratorConfig integrator;
  double buoyantDensity = 1650e-6;   // [ag/nm^3]
  double inertialDensity = 1650e-6;  // [ag/nm^3]
  double wallFriction = 0;
  bool walls = true;  // false: an unbounded cloud (the dynamic-mode tests)
};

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
  double theta = 0;
  double distanceBound = 0;   // a lower bound on d_n now [nm]
  double stiffness = 0;       // [pN/nm]
  double overlap = 0;         // u_n [nm] (contact only)
  double forceMagnitude = 0;  // |F1| [pN]
  Vec3 force1 = Vec3::Zero(), torque1 = Vec3::Zero(), torque2 = Vec3::Zero();
};

struct StepStats {
  double meanForceRatio = 0;  // sum |F_net| / sum (force scale), SPEC 10
  double maxForceRatio = 0;   // largest per-body ratio
  int maxRatioBody = -1;
  double maxDisplacement = 0;  // largest point displacement of a body this step [nm]
  bool everyBodyInteracts = false;
  int isolatedBodies = 0;
  double kineticEnergy = 0;  // with the true masses [zJ]
  double inertiaRatio = 1;   // mean scaled / true mass (quasi-static)
  double maxInertiaRatio = 1;
  std::array<double, 6> wallForce{};  // normal force the platelets exert on each wall [pN]
  double topWallStiffness = 0;        // sum of K_n of the top-wall contacts [pN/nm]
  double topWallClearance = 0;        // lowest gap between any platelet and the top wall [nm]
  double highestPoint = 0;            // highest platelet vertex [nm]
  int candidatePairs = 0, evaluatedPairs = 0, interactingPairs = 0, contactPairs = 0;
  bool rebuilt = false;
};

class Simulation {
 public:
  Simulation(std::vector<geometry::Prism> templates, Configuration initial,
             const SimulationParams& params);

  // One step: forces at the current state, then the integrator. The top wall moves by
  // `topWallStep` [nm] (negative: down) after the forces of this step are computed.
  void step(double topWallStep = 0.0);

  const Configuration& configuration() const { return config_; }
  const PlateletLibrary& library() const { return library_; }
  const physics::Medium& medium() const { return medium_; }
  const SimulationParams& params() const { return params_; }
  double timeStep() const { return dt_; }
  long long stepCount() const { return steps_; }
  const StepStats& stats() const { return stats_; }

  // Velocities (world frame): the centroid [nm/ns] and the angular velocity [rad/ns].
  std::vector<Vec3>& velocities() { return velocity_; }
  std::vector<Vec3>& angularVelocities() { return angularVelocity_; }
  // Sets the angular velocity and the matching angular momentum (dynamic mode).
  void setAngularVelocity(std::size_t body, const Vec3& omega);

  // The pairs and wall contacts of the last step, for the observables.
  std::vector<PairSample> pairSamples() const;
  std::vector<WallSample> wallSamples() const;
  const std::vector<PairRecord>& pairRecords() const { return pairs_; }
  const std::vector<PairResult>& pairResults() const { return pairOut_; }

  // Guards (engine/core/guards.cpp)
  // Read-only views of the body velocities and of the last step's wall contacts, per body
  // and wall (xmin, xmax, ymin, ymax, zmin, zmax; all default when walls are off).
  const std::vector<Vec3>& velocities() const { return velocity_; }
  const std::vector<Vec3>& angularVelocities() const { return angularVelocity_; }
  const std::vector<std::array<physics::WallContactForce, 6>>& wallContacts() const {
    return wallOut_;
  }

  // Dynamic-mode invariants (true masses).
  Vec3 linearMomentum() const;
  Vec3 angularMomentum() const;  // about the origin
  // Kinetic energy at the last step, the mean of the half-step values around it [zJ].
  double kineticEnergy() const { return kineticEnergy_; }
  // Elastic energy of the mechanical contacts: sum K_n u^2/2 + |F_s|^2/(2 K_s) +
  // |M_r|^2/(2 K_r) [zJ] (DLVO has no potential here: the energy test switches it off).
  double contactEnergy() const;

  const Box& box() const { return config_.box; }
  // Places the top wall (its inner face) at height z [nm], e.g. just above the bed before
  // compression starts.
  void setTopWall(double z) { config_.box.upper.z() = z; }
  // Highest point of any platelet [nm].
  double highestPoint() const;

  // Checkpoints (docs/checkpoints.md): the complete dynamic state, doubles as their exact
  // bits, so that a restored simulation continues bit for bit. Saved: the configuration and
  // box (the moved top wall included), dt and the step count, every per-body array of the
  // integrator (velocities, angular momenta, last displacements and rotations, travel
  // counters, scaled inertia, wall contact histories and outputs), the pair records (pair
  // list, contact histories, GJK warm-start simplices, last distances and travel counters),
  // the last step's pair results and statistics (the servo and the records read them), the
  // CSR lists, the rebuild flag and the kinetic-energy bookkeeping. Not saved: the AABB
  // tree. It is read only inside rebuildPairs(), which first sets every leaf's box, and
  // overlappingPairs() returns the pairs of intersecting boxes sorted by (i, j), so the
  // pair list does not depend on the tree's shape (checkpoint_simulation_test checks a
  // restored run against an uninterrupted one across rebuilds).
  // restoreState() needs a Simulation built from the same templates and parameters (any
  // initial configuration, e.g. an empty one) and throws checkpoint::CheckpointError on a
  // payload that does not fit them.
  void saveState(checkpoint::ByteWriter& out) const;
  void restoreState(checkpoint::ByteReader& in);

 private:
  void rebuildPairs();
  void computePairs();
  void integrateBodies(double topWallStep);
  physics::WallPlane wallPlane(int wall) const;

  PlateletLibrary library_;
  Configuration config_;
  SimulationParams params_;
  physics::Medium medium_;
  double dt_ = 0;
  long long steps_ = 0;

  // Hot body state (SoA).
  std::vector<Vec3> velocity_, angularVelocity_, angularMomentum_;
  std::vector<Vec3> lastDisplacement_, lastRotation_;
  std::vector<double> travel_, travelAtRebuild_;
  std::vector<Vec3> scaledMass_;       // quasi-static translational mass per axis, last step
  std::vector<double> scaledInertia_;  // quasi-static rotational inertia of the last step
  std::vector<std::array<physics::WallContactHistory, 6>> wallHistory_;
  std::vector<std::array<physics::WallContactForce, 6>> wallOut_;

  // Pairs in (i, j) order and each body's pairs as (k, sign) sorted by k (CSR).
  std::vector<PairRecord> pairs_;
  std::vector<PairResult> pairOut_;
  std::vector<int> bodyPairStart_;
  std::vector<int> bodyPairs_;  // k * 2 + (0: body is 1, 1: body is 2)
  geometry::AabbTree tree_;
  bool needRebuild_ = true;

  std::vector<physics::WallContactParams> wallContact_;  // per template
  StepStats stats_;
  double kineticEnergy_ = 0;
  double lastHalfKinetic_ = -1;
};

}  // namespace claydem::engine
