// platelets.population (issue 13): a size distribution from which the scenario's templates
// are drawn (geometry/population.hpp), instead of the paper's nine octagons or a list of
// custom shapes. Keys, units and defaults are in docs/input-reference.md:
//
// population:
//   diameter: {distribution: lognormal, median: 0.9 um, sigma_ln: 0.5, min: 0.1 um, max: 4 um}
//          or {distribution: table, diameters: [0.2 um, 1 um], fractions: [0.3, 0.7]}
//   aspect_ratio: [1.0, 1.4]        (or one number)
//   thickness: 40 nm                (or {reference_thickness: 40 nm,
//                                        reference_diameter: 0.9 um, exponent: 1})
//   shape: octagon | random_convex  vertices: [6, 12] (random_convex only; or one integer)
//   templates: 64                   seed: box.seed (an integer >= 0)
//
// The loader resolves a population into the custom shapes (PlateletsConfig::shapes, each of
// weight 1), so that generation, templates.json and box.initial_state see a custom set;
// resolved.yaml keeps the population, which draws the same shapes again.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>

#include "engine/config/key_table.hpp"
#include "engine/config/scenario_config.hpp"
#include "engine/config/yaml_diagnostics.hpp"
#include "geometry/population.hpp"

namespace claydem::engine {

// The YAML words of the distributions and shapes ("lognormal", "random_convex", ...).
const char* toString(geometry::DiameterLaw law);
const char* toString(geometry::PopulationShape shape);

// The key table of platelets.population (key_table.hpp); diameter, aspect_ratio, thickness
// and vertices are custom rows.
const KeyTable<geometry::PopulationSpec>& populationKeys();

// platelets.population as readPopulation reads it, every length exact in nm or um.
YAML::Node describePopulation(const geometry::PopulationSpec& spec);

// Reads the map platelets.population; nullopt after reporting every problem with its line.
// An absent seed is left at its default: resolvePopulation gives it box.seed.
std::optional<geometry::PopulationSpec> readPopulation(const YAML::Node& node,
                                                       Diagnostics& diagnostics);

// Draws config.platelets.population's templates into config.platelets.shapes, each of weight
// 1 (every platelet draws one of them with equal probability), once box.seed is known.
// `platelets` is the platelets: node (for the position of a problem).
void resolvePopulation(const YAML::Node& platelets, ScenarioConfig& config,
                       Diagnostics& diagnostics);

}  // namespace claydem::engine
