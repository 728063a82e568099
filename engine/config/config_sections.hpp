// The `medium:` and `interaction:` sections, shared by `claydem pair` and `claydem run`
// (SPEC 12). Keys, units and defaults are in their tables (config_sections.cpp) and listed in
// docs/input-reference.md (checked against the tables by a test).
//
// medium:
//   temperature: 293 K              concentration: 0.16 mol/L     valence: 1
//   relative_permittivity: 80.1      surface_potential: 200 mV     hamaker: 1e-19 J
//   debye_convention: si | paper_eq3
// interaction:
//   integration: exact | bands       bands: 8                      cutoff: 10 nm
//   mechanical_gap: 0.9 nm           vdw_switch_angle: 73 deg
//   skip_dl_above: 10 deg            (absent or `never`: never skip)
//   skip_vdw_between: [10 deg, 80 deg]  (absent or `never`: never skip)
//   parallel_tolerance: 0.5 deg
//   dlvo_scale: 1                    (a study knob; 0: no double layer, no van der Waals)
//   colloid_forces: printed | energy_gradient   (a study option)
//   contact:
//     modulus: 10 MPa   normal_stiffness: 60 N/m (overrides modulus)   stiffness_ratio: 2
//     friction: 0.5     rolling_friction: 0.15
//     radius: equal_volume_sphere | half_thickness | equal_area_disc
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "engine/config/key_table.hpp"
#include "engine/config/yaml_diagnostics.hpp"
#include "geometry/prism.hpp"
#include "physics/medium.hpp"
#include "physics/pair_interaction.hpp"

namespace claydem::engine {

// The key tables of the two sections (key_table.hpp); interaction.contact is a nested table.
const KeyTable<physics::MediumParams>& mediumKeys();
const KeyTable<physics::InteractionParams>& interactionKeys();

// Reads `node` (may be undefined: all defaults) into the params; reports problems to
// `diagnostics` under the key path `path` ("medium", "interaction").
physics::MediumParams readMedium(const YAML::Node& node, const std::string& path,
                                 Diagnostics& diagnostics);
physics::InteractionParams readInteraction(const YAML::Node& node, const std::string& path,
                                           Diagnostics& diagnostics);

// A platelet shape from a map {polygon: [[x, y], ...], polygon_unit: um, thickness: 40 nm}
// (`claydem pair`'s platelet_1 and platelet_2, a run's custom platelets.templates): the
// polygon in polygon_unit (bare numbers SI), strictly convex, its vertices in order, checked
// by the geometry layer so that a bad polygon is reported at the polygon node, and the
// thickness > 0. The caller checks the map's keys.
std::optional<geometry::Prism> readPrismNode(const YAML::Node& node, const std::string& path,
                                             Diagnostics& diagnostics);

// The resolved sections with every default and unit, for the run folder's record.
YAML::Node describeMedium(const physics::MediumParams& params);
YAML::Node describeInteraction(const physics::InteractionParams& params);

}  // namespace claydem::engine
