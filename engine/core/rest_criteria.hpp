// SPEC 10's rest criteria (revised 2026-12-18), one definition for sedimentation and for
// every load level. With S_i the sum of the magnitudes of every part acting on body i
// (pair parts, walls, weight), F_i its unbalanced force, M_i its moment and R_b its
// bounding radius:
//   - mean ratio  sum_i |F_i| / sum_i S_i                            < mean_force_ratio
//     (PFC's ratio-average);
//   - max ratio   max_i max(|F_i|, |M_i| / R_b) / mean_i S_i          < max_force_ratio
//     (PFC's ratio: the worst body against the *average* force scale, so that a platelet
//     held by little more than its weight, 1e-9 of a bond, cannot block rest);
//   - nothing falls: every platelet is supported (its cluster of interacting pairs rests on
//     the floor or a side wall with friction: engine/core/clusters.hpp), and
//     no point of any platelet moved more than max_step in the last step;
//   - under load also |<p_top> - target| / target < stress_tolerance, <p_top> the top wall's
//     stress averaged over the check window (not the last step).
// A verdict says which criteria failed and by how much, for the log, the CSVs and
// summary.json.
#pragma once

#include <optional>
#include <string>

namespace claydem::engine {

struct StepStats;

struct RestCriteria {
  double meanForceRatio = 1e-5;
  double maxForceRatio = 1e-3;
  double maxStep = 1e-3;          // [nm]
  double stressTolerance = 0.02;  // compression only
};

// The top wall's stress over a check window, against its target [MPa].
struct StressWindow {
  double target = 0;
  double meanTop = 0;  // <p_top> over the window
};

struct RestVerdict {
  bool atRest = false;
  std::string failed;  // empty at rest; otherwise "mean ratio 3.1e-04 > 1e-05; 2 unsupported"
};

RestVerdict checkRest(const RestCriteria& criteria, const StepStats& stats,
                      const std::optional<StressWindow>& stress = std::nullopt);

}  // namespace claydem::engine
