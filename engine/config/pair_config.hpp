// Input of `claydem pair PAIR.yaml --out DIR` (SPEC 12): two platelets, a spin of
// platelet 1, a lateral offset and a sweep over (theta, gap), plus the shared `medium:`
// and `interaction:` sections.
//
// pair:
//   platelet_1: {polygon: [[x, y], ...], polygon_unit: um, thickness: "0.06 um"}
//   platelet_2: {polygon: ..., polygon_unit: um, thickness: ...}
//   spin_1: "17 deg"          (default 0 deg)
//   offset: [x, y]            (bare numbers in um; default [0, 0])
//   theta_deg: [0, 5, 10] or {from: 0, to: 90, count: 91}   (inclusive)
//   gap_nm: [1.0] or {from: 0.5, to: 10, count: 20}
// polygon_unit defaults to m (a bare number means SI); thickness is a length.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/config/yaml_diagnostics.hpp"
#include "geometry/prism.hpp"
#include "physics/medium.hpp"
#include "physics/pair_interaction.hpp"

namespace claydem::engine {

struct PairSweepConfig {
  std::string sourceFile;
  std::optional<geometry::Prism> platelet1,
      platelet2;               // validated, re-centred on their area centroids
  double spin1 = 0;            // [rad]
  Vec2 offset = Vec2::Zero();  // [nm]
  std::vector<double> thetas;  // [rad], in input order
  std::vector<double> gaps;    // [nm], in input order
  physics::MediumParams medium;
  physics::InteractionParams interaction;
};

// Loads and validates; on failure `diagnostics` holds every problem found and the result
// is nullopt.
std::optional<PairSweepConfig> loadPairConfig(const std::string& path, Diagnostics& diagnostics);

}  // namespace claydem::engine
