// The integrators: one step of motion from the loads gathered for it (docs/engine.md,
// "Integrators" and "Relaxation"). Each reads the step through a StepView and writes only
// the configuration, the body motion and its per-body report, body by body (any thread
// count gives the same bits); the FIRE relaxation also reads and updates one global state.
//
//  - integrateDynamic: true masses, no damping, leapfrog (validation, SPEC 10);
//  - relaxBlock: each body's mass is a 6x6 matrix, its
//    true inertia plus s dt^2 times the stiffness of what acts on it, mode by mode
//    (block_mass.hpp), with QuickMin per body in the mass-normalised coordinates; with a
//    FireState it is FIRE 2.0 instead;
//  - relaxDensityScaling: PFC's density scaling, a scalar mass per body;
//  - relaxCapped: the default (per-axis masses, caps, contacts about to form).
// docs/engine.md, "Relaxation", compares the four on the same inputs.
#pragma once

#include <vector>

#include "engine/assembly/configuration.hpp"
#include "engine/core/body_state.hpp"
#include "engine/core/pair_records.hpp"
#include "engine/core/platelet_library.hpp"
#include "engine/core/simulation_params.hpp"
#include "engine/core/wall_contacts.hpp"
#include "engine/core/walls.hpp"
#include "physics/laws/wall_contact.hpp"
#include "physics/stiffness_patch.hpp"

namespace claydem::engine {

// One step as the integrators see it.
struct StepView {
  const PlateletLibrary& library;
  const SimulationParams& params;
  const std::vector<physics::WallContactParams>& wallContact;  // per template
  const Box& box;
  double dt;  // [ns]
  const BodyLoads& loads;
  const std::vector<PairRecord>& pairs;
  const std::vector<PairResult>& pairOut;
  // Pair k's closest points and stiffness patch, for the block relaxations only (empty for
  // the others).
  const std::vector<PairBlockInput>& pairBlock;
  const std::vector<int>& bodyPairStart;  // CSR: body i's pairs are bodyPairs[start[i]..start[i+1])
  const std::vector<int>& bodyPairs;      // k * 2 + (0: the body is pair k's body 1, 1: body 2)
  const WallContacts& wallOut;
};

// FIRE 2.0's global state (Guenole et al. 2020, Algorithm 2), saved in checkpoints.
struct FireState {
  double timeScale = 1.0;  // FIRE's dt over the simulation's dt
  double mixing = 0.25;    // alpha
  long long positive = 0;  // consecutive steps with P > 0
  long long negative = 0;  // consecutive steps with P <= 0
  long long steps = 0;     // steps since the start (the initial delay)
};

void integrateDynamic(const StepView& view, Configuration& config, BodyMotion& motion,
                      BodyStepReport& report);
void relaxCapped(const StepView& view, Configuration& config, BodyMotion& motion,
                 BodyStepReport& report);
void relaxDensityScaling(const StepView& view, Configuration& config, BodyMotion& motion,
                         BodyStepReport& report);
// fire == nullptr: QuickMin per body; otherwise FIRE 2.0 with that state.
void relaxBlock(const StepView& view, Configuration& config, BodyMotion& motion,
                BodyStepReport& report, FireState* fire);

}  // namespace claydem::engine
