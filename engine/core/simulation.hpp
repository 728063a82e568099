// The simulation state and one step of the pipeline (SPEC 9, 10; docs/engine.md), in stages:
//
//   1. pairs      broad phase (AABB tree, boxes inflated by (cut-off + skin)/2; a body's box
//                 is computed again only once some point of it has moved more than skin/2,
//                 and then only its pairs are looked up again), narrow phase per candidate
//                 (skipped while a conservative bound keeps the pair beyond the cut-off;
//                 otherwise the prism GJK, warm-started), and the pair law
//                 (physics::evaluatePairStep with the pair's contact history);
//   2. loads      per body, in a fixed order: its pairs (CSR lists sorted by pair index), its
//                 wall contacts (walls.hpp), gravity -> BodyLoads (body_state.hpp);
//   3. motion     one integrator (relaxation/relaxation.hpp): dynamic, or one of the
//                 quasi-static relaxations (capped by default);
//   4. statistics StepStats reduced in body order (step_stats.hpp) and the top wall's move.
//
// Every parallel loop writes only its own slots and every sum runs in a fixed order, so the
// result is bitwise identical for any number of OpenMP threads (SPEC 10).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/assembly/configuration.hpp"
#include "engine/config/scenario_config.hpp"
#include "engine/core/body_state.hpp"
#include "engine/core/clusters.hpp"
#include "engine/core/pair_records.hpp"
#include "engine/core/platelet_library.hpp"
#include "engine/core/relaxation/relaxation.hpp"
#include "engine/core/simulation_params.hpp"
#include "engine/core/step_stats.hpp"
#include "engine/core/wall_contacts.hpp"
#include "engine/core/walls.hpp"
#include "engine/observe/observables.hpp"
#include "geometry/aabb_tree.hpp"
#include "physics/laws/wall_contact.hpp"
#include "physics/medium.hpp"

namespace claydem::engine {

namespace checkpoint {
class ByteWriter;
class ByteReader;
}  // namespace checkpoint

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
  // Time per stage of step() (benchmarks only).
  const StageSeconds& stageSeconds() const { return stageSeconds_; }
  void resetStageSeconds() { stageSeconds_ = StageSeconds{}; }

  // Velocities (world frame): the centroid [nm/ns] and the angular velocity [rad/ns].
  std::vector<Vec3>& velocities() { return motion_.velocity; }
  std::vector<Vec3>& angularVelocities() { return motion_.angularVelocity; }
  // Sets the angular velocity and the matching angular momentum (dynamic mode).
  void setAngularVelocity(std::size_t body, const Vec3& omega);

  // The pairs and wall contacts of the last step, for the observables.
  std::vector<PairSample> pairSamples() const;
  std::vector<WallSample> wallSamples() const;
  const std::vector<PairRecord>& pairRecords() const { return pairs_; }
  const std::vector<PairResult>& pairResults() const { return pairOut_; }
  // CSR: body i's pairs are bodyPairs()[bodyPairStart()[i] .. bodyPairStart()[i + 1]), each
  // 2k (the body is pair k's body 1) or 2k + 1 (its body 2), in increasing k.
  const std::vector<int>& bodyPairStart() const { return bodyPairStart_; }
  const std::vector<int>& bodyPairs() const { return bodyPairs_; }

  // Guards (engine/core/guards.cpp)
  // Read-only views of the body velocities and of the last step's wall contacts (those
  // within reach; none when walls are off).
  const std::vector<Vec3>& velocities() const { return motion_.velocity; }
  const std::vector<Vec3>& angularVelocities() const { return motion_.angularVelocity; }
  const WallContacts& wallContacts() const { return walls_; }
  // What acted on each body in the last step (forces, torques, force scales, support).
  const BodyLoads& loads() const { return loads_; }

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
  // FIRE's global state (integrator.relaxation: fire).
  const FireState& fireState() const { return fire_; }

  // Checkpoints (docs/checkpoints.md): the complete dynamic state, doubles as their exact
  // bits, so that a restored simulation continues bit for bit. Saved: the configuration and
  // box (the moved top wall included), dt and the step count, every per-body array of the
  // integrator (velocities, angular momenta, last displacements and rotations, travel
  // counters, the poses of the broad-phase boxes, scaled and block masses, FIRE's state,
  // wall contact histories and outputs), the pair records (pair list, contact histories,
  // GJK warm-start simplices, last distances and travel counters), the last step's pair
  // results and statistics (the servo and the records read them), the CSR lists, the rebuild
  // flag and the kinetic-energy bookkeeping. Not saved: the AABB tree. Restoring sets every
  // leaf to the box at its saved pose (boxAt, the same bits), and both queries return
  // intersecting boxes in sorted order, so the pair list does not depend on the tree's shape
  // (checkpoint_simulation_test checks a restored run against an uninterrupted one across
  // refits).
  // restoreState() needs a Simulation built from the same templates and parameters (any
  // initial configuration, e.g. an empty one) and throws checkpoint::CheckpointError on a
  // payload that does not fit them.
  void saveState(checkpoint::ByteWriter& out) const;
  void restoreState(checkpoint::ByteReader& in);

 private:
  // Periodic (params.periodic): throws std::invalid_argument unless the cell is wider than
  // periodicMinimumWidth (engine/assembly/configuration.hpp).
  void checkPeriodicCell() const;
  // Only the block relaxations (block, fire) read stiffness patches and block masses.
  bool usesPatches() const;
  // The stages of step(). The broad phase: findRefits() lists the bodies whose box must be
  // computed again (all at the first step; then those with a point moved more than skin/2
  // since their box was computed, movedSinceBox), refitBoxes() computes them at the bodies'
  // poses now, rebuildPairs() updates the tree and the pair list: every pair of intersecting
  // boxes, the refitted bodies' changed pairs edited in (all merged after a full rebuild),
  // the old records kept (histories and caches survive).
  double movedSinceBox(std::size_t body) const;  // bound on any point's displacement [nm]
  geometry::Aabb boxAt(std::size_t body) const;  // the box at motion_.boxPosition/Orientation
  void findRefits();
  void refitBoxes();
  void rebuildPairs();
  // The new list from all candidates (sorted), merging the old records in.
  void mergePairList(const std::vector<std::pair<int, int>>& candidates);
  // The list edited in place: the refitted bodies' pairs `before` replaced by `after`.
  void editPairList(const std::vector<std::pair<int, int>>& before,
                    const std::vector<std::pair<int, int>>& after);
  // Every body whose box (or, periodic, one of its images) intersects `box`, sorted.
  void overlappingImages(const geometry::Aabb& box, std::vector<int>& out) const;
  // The results' sizes and the CSR lists, after the pair list changed.
  void indexPairs();
  // Periodic: what to add to body 2's centroid x2 for its image nearest body 1's x1 (zero
  // otherwise).
  Vec3 imageShift(const Vec3& x1, const Vec3& x2) const {
    return config_.box.minimumImage(x2 - x1) - (x2 - x1);
  }
  void computePairs();
  void gatherLoads();
  // With walls and gravity: "supported" is a property of a platelet's cluster, which must rest
  // on the floor or a side wall with friction (engine/core/clusters.hpp), and the quasi-static
  // relaxations move the clusters that nothing carries down as rigid bodies
  // (integrator.cluster_fall).
  bool clustersCarry() const;
  double wallReach() const;  // walls are evaluated exactly within this gap [nm]
  void markCarriedClusters();
  void moveBodies();
  void reduceStatistics(double topWallStep);

  PlateletLibrary library_;
  Configuration config_;
  SimulationParams params_;
  physics::Medium medium_;
  double dt_ = 0;
  long long steps_ = 0;

  // Per-body state (SoA).
  BodyMotion motion_;
  BodyLoads loads_;
  BodyStepReport report_;
  FireState fire_;
  WallContacts walls_;  // the contacts with the walls within reach

  // Pairs in (i, j) order and each body's pairs as (k, sign) sorted by k (CSR).
  std::vector<PairRecord> pairs_;
  std::vector<PairResult> pairOut_;
  std::vector<PairBlockInput> pairBlock_;  // per pair, if usesPatches(); else empty
  std::array<int, 3> pairCounts_{};        // this step's evaluated, interacting, contact pairs
  std::vector<int> bodyPairStart_;
  std::vector<int> bodyPairs_;   // k * 2 + (0: body is 1, 1: body is 2)
  std::vector<int> blockSlots_;  // indexPairs(): per thread block and body, its next slot
  Links links_;                  // this step's interacting pairs (interactingLinks)
  geometry::AabbTree tree_;
  std::vector<geometry::Aabb> boxes_;     // each body's box in the tree
  std::vector<int> refit_;                // this step's bodies to refit, in increasing order
  std::vector<unsigned char> movedFlag_;  // per body: in refit_ (incremental refits only)
  bool needRebuild_ = true;

  Clusters clusters_;  // this step's clusters of interacting pairs (clustersCarry())
  std::vector<physics::WallContactParams> wallContact_;  // per template
  StepStats stats_;
  StageSeconds stageSeconds_;
  double kineticEnergy_ = 0;
  double lastHalfKinetic_ = -1;
};

}  // namespace claydem::engine
