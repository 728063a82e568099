// Generation of the initial cloud (paper 2.5, SPEC 10): N platelets drawn uniformly from the
// templates, at uniformly random positions and uniformly random orientations (Haar measure
// on SO(3)), without overlap, in a slender box at the given initial void ratio.
//
// Deterministic from the seed on every platform: the generator (xoshiro256**) and its
// conversions to doubles are our own, not std:: distributions (whose results are
// implementation-defined).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/assembly/configuration.hpp"
#include "geometry/prism.hpp"
#include "geometry/result.hpp"

namespace claydem::engine {

struct GenerationParams {
  int count = 500;
  double voidRatio = 21.0;  // e = (V_box - V_solid) / V_solid of the generated box
  double lateralSize = 0;   // square cross-section side [nm]; 0: automatic
  std::uint64_t seed = 1;
  double minGap = 20.0;  // smallest solid-solid and solid-wall distance [nm]
  // box.lateral: periodic: no side walls; centroids uniform over the cell in x and y, gaps
  // to every periodic image of the platelets already placed.
  bool periodic = false;
  int maxAttemptsPerPlatelet = 20000;
  // Draw weights, one per template (a custom platelets.templates); empty: every template
  // equally likely, drawn as always (so that a seed's paper cloud does not change).
  std::vector<double> templateWeights;
};

// Automatic lateral size: 3 times the largest template diameter (twice the largest
// in-plane vertex distance from the centroid), so the box is a few platelets wide.
double automaticLateralSize(const std::vector<geometry::Prism>& templates);

// The box spans [0, L] x [0, L] x [0, H] with H from the void ratio, given the drawn
// templates' total volume. Fails with a clear message if the platelets cannot be placed
// (too dense, box too narrow for a platelet).
Result<Configuration> generateAssembly(const std::vector<geometry::Prism>& templates,
                                       const GenerationParams& params);

// The random generator, exposed for tests and for checkpointing (issue 4).
class Random {
 public:
  explicit Random(std::uint64_t seed);
  std::uint64_t next();  // xoshiro256**
  double uniform();      // [0, 1), 53 random bits
  int below(int n);      // uniform integer in [0, n), unbiased
  Quat orientation();    // uniform on SO(3) (Shoemake's method)
  std::array<std::uint64_t, 4> state() const { return s_; }

 private:
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace claydem::engine
