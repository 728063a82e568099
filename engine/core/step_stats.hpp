// What one step did, reduced over the bodies in body order (so bitwise equal for any thread
// count): the unbalanced-force ratios of SPEC 10, motion, the walls' loads, pair counts.
#pragma once

#include <vector>

#include "engine/core/body_state.hpp"
#include "engine/core/walls.hpp"

namespace claydem::engine {

struct StepStats {
  // SPEC 10 (engine/core/rest_criteria.hpp).
  double meanForceRatio = 0;  // sum_i |F_i| / sum_i S_i
  double maxForceRatio = 0;   // max_i max(|F_i|, |M_i|/R_b) / mean_i S_i
  int maxForceBody = -1;      // the body of that maximum
  // Diagnostic (the first version's criterion): max_i max(|F_i|, |M_i|/R_b) / S_i.
  double maxBodyRatio = 0;
  int maxBodyRatioBody = -1;
  double maxDisplacement = 0;  // largest point displacement of a body this step [nm]
  int maxDisplacementBody = -1;
  int unsupportedBodies = 0;  // platelets whose cluster nothing carries (engine/core/clusters.hpp)
  double kineticEnergy = 0;   // with the true masses [zJ]
  double inertiaRatio = 1;    // mean scaled / true translational mass (quasi-static)
  double maxInertiaRatio = 1;
  PerWall<double> wallForce;    // normal force the platelets exert on each wall [pN]
  double topWallStiffness = 0;  // sum of K_n of the top-wall contacts [pN/nm]
  double topWallClearance = 0;  // lowest gap between any platelet and the top wall [nm]
  int candidatePairs = 0, evaluatedPairs = 0, interactingPairs = 0, contactPairs = 0;
  bool rebuilt = false;
};

// Wall-clock seconds spent in each stage of Simulation::step() since construction or the
// last resetStageSeconds(), for the benchmarks (the serial fraction of a step, issue 12).
// Not part of the simulation's state: never checkpointed, never read by the physics.
struct StageSeconds {
  double boxes = 0;    // broad phase: which bodies moved, their new boxes (parallel)
  double rebuild = 0;  // broad phase: tree, candidate pairs, merge (serial)
  double lists = 0;  // the refitted boxes' queries, the CSR lists, the interacting pairs (parallel)
  double pairs = 0;  // narrow phase and pair law (parallel)
  double loads = 0;  // per-body loads: pairs, walls, gravity (parallel)
  double motion = 0;                  // the integrator (parallel)
  double statistics = 0;              // StepStats, the rebuild trigger, the clusters and their fall
  long long steps = 0, rebuilds = 0;  // steps, and steps that refitted any box
  long long refits = 0;               // boxes refitted, summed over the steps

  double total() const { return boxes + rebuild + lists + pairs + loads + motion + statistics; }
  double serial() const { return rebuild + statistics; }
};

}  // namespace claydem::engine
