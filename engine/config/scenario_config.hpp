// Input of `claydem run SCENARIO.yaml` (SPEC 1, 9-12): the platelets and the box, the
// shared `medium:` and `interaction:` sections, the integrator and the two stages of the
// protocol (sedimentation, then one-dimensional compression). Every key, its unit, range and
// default are in one table per section (scenario_config.cpp, key_table.hpp), and listed in
// docs/input-reference.md (checked against the tables by a test); every artificial parameter of the
// quasi-static scheme is a key here with a documented default (docs/engine.md). Every
// section and every key may be omitted (an empty file is the paper's scenario).
//
// scenario:      {name: quickstart}                       (default: the file's stem)
// platelets:     {count: 500, templates: paper, area_um2: 0.64 (bare number in um^2),
//                 thickness: 40 nm, buoyant_density: 1650 kg/m^3,
//                 inertial_density: 1650 kg/m^3}
//                templates may instead be a list of custom shapes (then no area_um2 or
//                thickness): [{polygon: [[x, y], ...], polygon_unit: nm, thickness: 40 nm,
//                weight: 1}, ...]
//                or, instead of templates, area_um2 and thickness, a size distribution
//                (engine/config/population_config.hpp):
//                population: {diameter: {distribution: lognormal, median: 0.9 um,
//                             sigma_ln: 0.5, min: 0.1 um, max: 4 um}
//                             | {distribution: table, diameters: [0.5 um, 1 um],
//                                fractions: [0.4, 0.6]},
//                             aspect_ratio: [1.0, 1.4],
//                             thickness: 40 nm | {reference_thickness: 40 nm,
//                                reference_diameter: 0.9 um, exponent: 1},
//                             shape: octagon | random_convex, vertices: [6, 12],
//                             templates: 64, seed: box.seed}
// box:           {initial_void_ratio: 21.0, lateral_size: auto | "2.4 um", seed: 1,
//                 min_initial_gap: 20 nm, wall_friction: 0, lateral: walls | periodic,
//                 initial_state: none | run/states/sedimentation.csv}
// medium, interaction: as for `claydem pair` (engine/config/config_sections.hpp)
// integrator:    {mode: quasi_static | dynamic, relaxation: capped | block | fire |
//                 density_scaling, local_damping: 0.7, time_step: auto | "5 us", skin: 20 nm,
//                 free_step: 5 nm, near_step_fraction: 0.1, gravity: 9.81 m/s^2,
//                 stiffness_safety: 2.0, soft_mode_floor: 0, cluster_fall: true}
// rest:          {mean_force_ratio: 1e-5, max_force_ratio: 1e-3, max_step: 1e-3 nm,
//                 check_every: 50}                      (SPEC 10, revised 2026-12-18)
// sedimentation: {enabled: true, max_steps: 400000, record_every: 2000}
// compression:   none, or {enabled: true, control: stress | strain,
//                 levels: {from: 1 kPa, to: 10 MPa, per_decade: 4} or a list of pressures,
//                 stress_tolerance: 0.02, servo_gain: 0.5, max_steps_per_level: 100000,
//                 strain_per_step: 2e-6, final_strain: 0.5, record_strain: 0.01,
//                 final_stress: none | "5 MPa"}
// output:        {states: true, paraview: true, log_interval: "10 s"}
// checkpoint:    none, or {enabled: true, every_steps: 10000 | none,
//                 every_wall_time: "10 min" | none}            (docs/checkpoints.md)
// guards:        {enabled: true, max_overlap_fraction: 0.5, box_tolerance: 0 nm}
//
// Defaults are written as the loader computes them (number times unit factor), so that an
// omitted key and the same value written out give bitwise the same double.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/config/key_table.hpp"
#include "engine/config/yaml_diagnostics.hpp"
#include "engine/core/guards.hpp"
#include "geometry/population.hpp"
#include "geometry/prism.hpp"
#include "physics/medium.hpp"
#include "physics/pair_interaction.hpp"
#include "physics/units.hpp"

namespace claydem::engine {

// One template of a custom set (platelets.templates given as a list, issue 12): a strictly
// convex polygon [nm] in the platelet's plane (the prism centres it), a thickness [nm], and
// the template's draw weight (> 0; generation draws template k with probability w_k / sum w).
struct TemplateShape {
  std::vector<Vec2> polygon;  // as given, in order [nm]
  double thickness = 40.0;    // [nm]
  double weight = 1.0;
};

struct PlateletsConfig {
  int count = 500;                    // N_p (paper: 500), 1 .. 1e6
  std::string templates = "paper";    // "paper" (SPEC 2: 9 octagons) or "custom" (`shapes`)
  std::vector<TemplateShape> shapes;  // the custom set; empty for "paper"
  // platelets.population (issue 13): the size distribution the custom set was drawn from
  // (templates "custom", `shapes` its draw, each of weight 1); resolved.yaml writes this
  // instead of the shapes. Its seed is resolved (box.seed when not given).
  std::optional<geometry::PopulationSpec> population;
  // Planar area of every template [nm^2] (paper 2.4: 0.64 um^2).
  double area = 0.64 * (units::kMicrometre * units::kMicrometre);
  double thickness = 40.0;  // [nm] (0.04 um)
  // For the weight [ag/nm^3] (1650 kg/m^3 "considering buoyancy", paper 2.5).
  double buoyantDensity = 1650 * units::kKgPerM3;
  double inertialDensity = 1650 * units::kKgPerM3;  // for the true inertia [ag/nm^3]
};

struct BoxConfig {
  double initialVoidRatio = 21.0;  // e of the generated cloud (paper 2.5)
  double lateralSize = 0;          // square cross-section side [nm]; 0: automatic (docs/engine.md)
  unsigned long long seed = 1;     // random generator seed for positions, orientations, templates
  double minInitialGap = 20.0;     // smallest solid-solid and solid-wall gap at generation [nm]
  double wallFriction = 0.0;       // platelet-wall Coulomb friction (SPEC 9: 0, lubricated)
  // box.lateral: false (`walls`, the default): four side walls; true (`periodic`): x and y
  // periodic, walls only at the floor and the top (docs/engine.md, "Periodic lateral
  // boundaries"). The cell must be wider than periodicMinimumWidth.
  bool periodic = false;
  // A state file of SPEC 12 (states/NAME.csv of a run) to start from instead of a generated
  // cloud: its platelets, orientations and walls. Empty: generate. Stored as an absolute path
  // (a relative one is relative to the scenario file's folder); checked when the scenario is
  // loaded (readable, well formed, template ids and templates.json matching the scenario's
  // templates, platelets.count equal to its rows). The generation keys above are then unused.
  std::string initialState;
};

enum class IntegratorMode { QuasiStatic, Dynamic };
const char* toString(IntegratorMode mode);

// How the quasi-static mode relaxes the bed to rest (docs/engine.md, "Relaxation", with the
// measured comparison of the four).
enum class Relaxation {
  Capped,          // per-axis scalar masses from the summed stiffness, contacts about to
                   // form, clearance caps and the wall-approach cap (default)
  Block,           // a 6x6 mass per body from its interactions' stiffness mode by mode (soft
                   // modes keep their true inertia), QuickMin, screw steps, approach limiter
  Fire,            // FIRE 2.0 (Guenole et al. 2020) with the same 6x6 masses and limiter
  DensityScaling,  // PFC: a scalar mass per body from its summed stiffness, local damping,
                   // one global step, a safety cap only
};
const char* toString(Relaxation relaxation);

struct IntegratorConfig {
  IntegratorMode mode = IntegratorMode::QuasiStatic;
  Relaxation relaxation = Relaxation::Capped;
  double localDamping = 0.7;      // alpha of PFC's local non-viscous damping (SPEC 10)
  double timeStep = 0;            // [ns]; 0: automatic rule (docs/engine.md)
  double skin = 20.0;             // broad-phase skin beyond the cut-off [nm]
  double freeStep = 5.0;          // largest displacement per step of a body with no
                                  // neighbour within cut-off + skin [nm]
  double nearStepFraction = 0.1;  // largest displacement per step of an interacting body
                                  // (block, fire: of a body in contact), as a fraction of
                                  // the mechanical gap d_m
  // [nm/ns^2] (9.81 m/s^2), along -z; >= 0.
  double gravity = 9.81 * (units::kMetre / (units::kSecond * units::kSecond));
  double stiffnessSafety = 2.0;  // scaled mass = safety * (sum of stiffnesses) * dt^2
  // Block relaxations: no mode of a body's mass is lighter than this fraction of its mean
  // stiffness (times s dt^2). Meant against round-off in forces 1e8 times a platelet's weight
  // driving a mode that nothing resists; at 1e-6 it made a platelet tipping on an edge 3.6e4
  // times heavier than it is, and with the shear springs fixed the DLVO bed relaxes better
  // without it (docs/engine.md, "Relaxation", 2026-12-18): 0 by default.
  double softModeFloor = 0.0;
  // Quasi-static: move clusters that nothing carries (a floc in the water) down as rigid
  // bodies, which their inertia scaling keeps from falling (engine/core/clusters.hpp).
  bool clusterFall = true;
};

// SPEC 10's rest criteria (revised 2026-12-18), shared by sedimentation and every load
// level (engine/core/rest_criteria.hpp).
struct RestConfig {
  double meanForceRatio = 1e-5;  // sum_i |F_i| / sum_i S_i below this (PFC's ratio-average)
  double maxForceRatio = 1e-3;   // max_i max(|F_i|, |M_i|/R_b) / mean_i S_i below this
  double maxStep = 1e-3;         // largest point displacement per step at rest [nm]
  int checkEvery = 50;           // steps between checks; p_top is averaged over them
};

struct SedimentationConfig {
  long long maxSteps = 400000;  // the stage stops (and says so) after this many steps
  int recordEvery = 2000;       // steps between rows of sedimentation.csv
  bool enabled = true;          // false: no sedimentation step (with box.initial_state); the
                                // stage's record is the initial state, marked not at rest
};

enum class CompressionControl { Stress, Strain };
const char* toString(CompressionControl control);

// Compression levels [MPa] from `from` to `to`, `perDecade` per decade: from * 10^(k /
// perDecade) for k = 0, 1, ... below `to`, then `to` itself (so both ends are levels; if `to`
// is not on the grid, the last step is shorter). Decade points of a power-of-ten `from` are
// the exact powers of ten (1 kPa .. 10 MPa at 4 per decade: 17 levels, 10^(-3 + k/4) MPa).
// Empty unless 0 < from <= to and perDecade >= 1.
std::vector<double> defaultCompressionLevels(double from = 1e-3, double to = 10.0,
                                             int perDecade = 4);

struct CompressionConfig {
  CompressionControl control = CompressionControl::Stress;
  // Stress control: the target vertical stresses [MPa], strictly increasing, > 0; default
  // 1 kPa .. 10 MPa, 4 per decade.
  std::vector<double> levels = defaultCompressionLevels();
  double stressTolerance = 0.02;        // |<p_top> - target| / target at equilibrium, <p_top> the
                                        // mean over the last rest.check_every steps
  double servoGain = 0.5;               // fraction of the stress error corrected per step (docs)
  double servoIntegralGain = 0.1;       // fraction of it added to the wall's follow rate per step
  long long maxStepsPerLevel = 100000;  // a level stops (and says so) after this many steps
  double strainPerStep = 2e-6;          // strain control: top-wall strain increment per step
  double finalStrain = 0.5;             // strain control: stop at this vertical strain
  double recordStrain = 0.01;           // strain control: record a state every this much strain
  double finalStress = 0;               // strain control: also stop at this stress [MPa]; 0: none
  bool enabled = true;                  // `compression: none` (or enabled: false) skips the stage
};

struct OutputConfig {
  bool states = true;         // states/*.csv (SPEC 12)
  bool paraview = true;       // ParaView files of the platelets
  double logInterval = 10.0;  // wall-clock seconds between log lines when not on a
                              // terminal (SI seconds, not internal ns)
};

// Periodic checkpoints (docs/checkpoints.md): one is written after every `everySteps` steps
// or `everyWallTime` wall-clock seconds since the last one, whichever comes first, plus at
// the start, at the end of sedimentation and of each load level, on SIGINT/SIGTERM and at the
// end. They do not change the results.
struct CheckpointConfig {
  bool enabled = true;           // false (or `checkpoint: none`): no checkpoint at all
  long long everySteps = 10000;  // steps between periodic checkpoints; 0: no step trigger
  double everyWallTime = 600.0;  // wall-clock seconds (SI) between them; 0: no time trigger
};

// The templates: the nine of paper 2.4 (SPEC 2) at the configured area and thickness, or the
// custom shapes (centred prisms, in their order).
std::vector<geometry::Prism> plateletTemplates(const PlateletsConfig& platelets);

struct ScenarioConfig {
  std::string sourceFile;
  std::string name;  // scenario.name, default: the file's stem
  PlateletsConfig platelets;
  BoxConfig box;
  physics::MediumParams medium;
  physics::InteractionParams interaction;
  IntegratorConfig integrator;
  RestConfig rest;
  SedimentationConfig sedimentation;
  CompressionConfig compression;
  OutputConfig output;
  CheckpointConfig checkpoint;
  GuardParams guards;  // engine/core/guards.hpp
};

// The draw weights of the templates: empty for the paper's set (drawn uniformly, as
// always), one per shape for a custom set.
std::vector<double> templateWeights(const PlateletsConfig& platelets);

// Loads and validates; on failure `diagnostics` holds every problem found and the result is
// nullopt.
std::optional<ScenarioConfig> loadScenarioConfig(const std::string& path, Diagnostics& diagnostics);
// The same for a scenario already parsed (claydem sweep checks every expanded run in memory):
// `path` names the file for the scenario's default name and for relative paths in it.
std::optional<ScenarioConfig> scenarioConfigFromYaml(const YAML::Node& root,
                                                     const std::string& path,
                                                     Diagnostics& diagnostics);

// The resolved configuration with every default and unit (written to the run folder as
// resolved.yaml; loadScenarioConfig reads it back to the same values).
YAML::Node describeScenario(const ScenarioConfig& config);

// The sections of a scenario file in order, each with its documented keys (from the key
// tables; docs/input-reference.md is checked against them).
std::vector<SectionDoc> scenarioSectionDocs();

}  // namespace claydem::engine
