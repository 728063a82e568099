// Shared pieces of the broad-phase tests (simulation_broad_phase_test, simulation_periodic_test):
// free-flight parameters, flying platelets, and the check that a pair is listed and evaluated.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <vector>

#include "engine/core/simulation.hpp"

namespace claydem::testing_support {

// Pair (i, j), i < j, is in the last step's list and was evaluated (its forces computed).
inline ::testing::AssertionResult listedAndEvaluated(const engine::Simulation& sim, int i, int j) {
  const std::vector<engine::PairRecord>& pairs = sim.pairRecords();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (pairs[k].body1 != i || pairs[k].body2 != j) continue;
    if (sim.pairResults()[k].evaluated) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "pair (" << i << ", " << j << ") within the cut-off was not evaluated";
  }
  return ::testing::AssertionFailure()
         << "pair (" << i << ", " << j << ") within the cut-off is missing from the list";
}

// Free flight for the broad-phase tests: dynamic mode (true masses), no gravity, no double
// layer, no van der Waals (skipped at every angle): only contacts act. dt = 0.1 ns.
inline engine::SimulationParams freeFlightParams() {
  engine::SimulationParams p;
  p.integrator.gravity = 0;
  p.integrator.mode = engine::IntegratorMode::Dynamic;
  p.integrator.timeStep = 0.1;  // [ns]
  p.medium.surfacePotential = 0;
  p.interaction.skipVdwFrom = 0;
  p.interaction.skipVdwTo = 0.5 * 3.14159265358979323846;
  return p;
}

// Appends a nearly flat platelet (tilted by up to 0.01 rad about a random horizontal axis,
// turned at random about z) at centroid x, with a random velocity of up to `lateral` per
// horizontal component and `vertical` along z [nm/ns] and a small random spin [rad/ns].
inline void addFlyingPlatelet(engine::Configuration& c, int templateId, const Vec3& x,
                              std::mt19937_64& rng, double lateral, double vertical,
                              std::vector<Vec3>& velocity, std::vector<Vec3>& spin) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  c.templateIds.push_back(templateId);
  c.positions.push_back(x);
  const Vec3 axis(u(rng), u(rng), 0.0);
  c.orientations.push_back(Quat(Eigen::AngleAxisd(0.01 * u(rng), axis.normalized())) *
                           Quat(Eigen::AngleAxisd(3.0 * u(rng), Vec3::UnitZ())));
  velocity.emplace_back(lateral * u(rng), lateral * u(rng), vertical * u(rng));
  spin.emplace_back(1e-5 * u(rng), 1e-5 * u(rng), 2e-4 * u(rng));
}

}  // namespace claydem::testing_support
