// Shared pieces of the weight-driven and cluster tests (simulation_weight_test, clusters_test).
#pragma once

#include <algorithm>
#include <cstddef>

#include "engine/core/simulation.hpp"

namespace claydem::testing_support {

// The height of platelet i's lowest vertex now [nm].
inline double lowestPoint(const engine::Simulation& sim, std::size_t i) {
  const engine::Configuration& c = sim.configuration();
  double low = 1e300;
  for (const Vec3& v : sim.library()[c.templateIds[i]].prism->vertices())
    low = std::min(low, c.pose(i).toWorld(v).z());
  return low;
}

}  // namespace claydem::testing_support
