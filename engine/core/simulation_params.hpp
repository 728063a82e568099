// Everything a Simulation is built from besides its templates and initial configuration.
#pragma once

#include "engine/config/scenario_config.hpp"
#include "physics/medium.hpp"
#include "physics/pair_interaction.hpp"

namespace claydem::engine {

struct SimulationParams {
  physics::MediumParams medium;
  physics::InteractionParams interaction;
  IntegratorConfig integrator;
  double buoyantDensity = 1650e-6;   // [ag/nm^3]
  double inertialDensity = 1650e-6;  // [ag/nm^3]
  double wallFriction = 0;
  bool walls = true;  // false: an unbounded cloud (the dynamic-mode tests)
  // box.lateral: periodic: no side walls, x and y periodic (Box::periodic); needs walls.
  bool periodic = false;
};

}  // namespace claydem::engine
