// platelets.population (issue 13): reading with validation, every problem reported at its
// key with file and line, and the draw of the templates into the scenario's custom shapes.
// Lengths are read into nm; a bare number is SI (metres), as everywhere in the input.
#include "engine/config/population_config.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "engine/config/exact_text.hpp"
#include "physics/unit_parse.hpp"

namespace claydem::engine {
namespace {

using physics::Dimension;

const std::string kPath = "platelets.population";
constexpr long long kMaxTemplates = 1000;
constexpr std::size_t kMaxTableRows = 1000;

const std::string kDiameterExpected =
    "{distribution: lognormal, median: 0.9 um, sigma_ln: 0.5, min: 0.1 um, max: 4 um} or "
    "{distribution: table, diameters: [0.5 um, 1 um], fractions: [0.4, 0.6]}";

// A quantity of `map` checked by `inRange`; nullopt (after a report) if absent and required,
// malformed or out of range.
std::optional<double> checked(const YAML::Node& map, std::string_view key, const std::string& path,
                              Dimension dimension, std::optional<double> fallback,
                              bool (*inRange)(double), std::string_view requirement,
                              Diagnostics& diagnostics) {
  const std::optional<double> value = diagnostics.quantity(map, key, path, dimension, fallback);
  if (!value || !findKey(map, key).IsDefined()) return value;
  if (!inRange(*value)) {
    diagnostics.rejectValue(map, key, path, requirement, physics::describeExpected(dimension));
    return std::nullopt;
  }
  return value;
}

// Three significant digits, for messages.
std::string shortText(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

bool positive(double x) { return std::isfinite(x) && x > 0; }
bool nonNegative(double x) { return std::isfinite(x) && x >= 0; }
bool finite(double x) { return std::isfinite(x); }

// The bounds of a range key of platelets.population.
struct RangeRule {
  double low, high;      // every value in [low, high]
  bool integral;         // integers only
  std::string expected;  // "a range [min, max] of ..."
};

std::optional<double> rangeValue(const YAML::Node& element, const std::string& path,
                                 const RangeRule& rule, Diagnostics& diagnostics) {
  const auto value = diagnostics.quantityOf(element, path, Dimension::Dimensionless);
  if (value && !(*value >= rule.low && *value <= rule.high &&
                 (!rule.integral || std::floor(*value) == *value))) {
    diagnostics.rejectNode(element, path,
                           std::string(rule.integral ? "must be an integer" : "must be a number") +
                               " from " + shortText(rule.low) + " to " + shortText(rule.high),
                           rule.expected);
    return std::nullopt;
  }
  return value;
}

// A range [min, max] given as a list of two values or as one value (min = max); nullopt
// after a report, also of max < min.
std::optional<std::pair<double, double>> readRange(const YAML::Node& map, std::string_view key,
                                                   const RangeRule& rule,
                                                   Diagnostics& diagnostics) {
  const YAML::Node node = findKey(map, key);
  const std::string path = joinKeyPath(kPath, key);
  if (node.IsScalar()) {
    const std::optional<double> value = rangeValue(node, path, rule, diagnostics);
    if (!value) return std::nullopt;
    return std::pair{*value, *value};
  }
  if (!node.IsSequence() || node.size() != 2) {
    diagnostics.rejectNode(node, path, "must be a range [min, max] or one value", rule.expected);
    return std::nullopt;
  }
  const std::optional<double> low = rangeValue(node[0], path + "[0]", rule, diagnostics);
  const std::optional<double> high = rangeValue(node[1], path + "[1]", rule, diagnostics);
  if (!low || !high) return std::nullopt;
  if (*high < *low) {
    diagnostics.rejectNode(node, path, "must have min <= max", rule.expected);
    return std::nullopt;
  }
  return std::pair{*low, *high};
}

// vertices, for random_convex only (read after shape).
void readVertices(SectionReader& reader, geometry::PopulationSpec& spec) {
  const YAML::Node& population = reader.map();
  Diagnostics& diagnostics = reader.diagnostics();
  if (!findKey(population, "vertices").IsDefined()) return;
  if (spec.shape != geometry::PopulationShape::RandomConvex) {
    diagnostics.rejectValue(population, "vertices", kPath,
                            "applies to shape: random_convex only (an octagon has 8 vertices)",
                            "no vertices with shape: octagon");
    return;
  }
  const RangeRule rule{3, geometry::kMaxPopulationVertices, true,
                       "a range [min, max] of integers from 3 to " +
                           std::to_string(geometry::kMaxPopulationVertices) + ", e.g. [6, 12]"};
  if (const auto vertices = readRange(population, "vertices", rule, diagnostics)) {
    spec.minVertices = static_cast<int>(vertices->first);
    spec.maxVertices = static_cast<int>(vertices->second);
  }
}

// A list of values of one dimension, each checked by `inRange`.
std::optional<std::vector<double>> readList(const YAML::Node& map, std::string_view key,
                                            const std::string& path, Dimension dimension,
                                            bool (*inRange)(double), std::string_view requirement,
                                            Diagnostics& diagnostics) {
  const YAML::Node node = findKey(map, key);
  const std::string keyPath = joinKeyPath(path, key);
  if (!node.IsDefined()) {
    diagnostics.missing(map, key, path, kDiameterExpected);
    return std::nullopt;
  }
  if (!node.IsSequence() || node.size() == 0 || node.size() > kMaxTableRows) {
    diagnostics.rejectNode(node, keyPath,
                           "must be a list of 1 to " + std::to_string(kMaxTableRows) + " values",
                           kDiameterExpected);
    return std::nullopt;
  }
  std::vector<double> values;
  bool ok = true;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string elementPath = keyPath + "[" + std::to_string(i) + "]";
    const std::optional<double> value = diagnostics.quantityOf(node[i], elementPath, dimension);
    if (value && !inRange(*value)) {
      diagnostics.rejectNode(node[i], elementPath, requirement,
                             physics::describeExpected(dimension));
    }
    ok = ok && value && inRange(*value);
    values.push_back(value.value_or(0));
  }
  if (!ok) return std::nullopt;
  return values;
}

bool readLogNormal(const YAML::Node& node, const std::string& path,
                   geometry::DiameterDistribution& d, Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, path, {"distribution", "median", "sigma_ln", "min", "max"});
  const auto median = checked(node, "median", path, Dimension::Length, std::nullopt, positive,
                              "must be > 0", diagnostics);
  const auto sigma = checked(node, "sigma_ln", path, Dimension::Dimensionless, std::nullopt,
                             nonNegative, "must be >= 0", diagnostics);
  const auto min = checked(node, "min", path, Dimension::Length, std::nullopt, positive,
                           "must be > 0", diagnostics);
  const auto max = checked(node, "max", path, Dimension::Length, std::nullopt, positive,
                           "must be > 0", diagnostics);
  if (!median || !sigma || !min || !max) return false;
  if (*max < *min) {
    diagnostics.rejectValue(node, "max", path, "must be >= min", "a length >= min");
    return false;
  }
  d.median = *median, d.sigmaLn = *sigma, d.min = *min, d.max = *max;
  const double mass = geometry::logNormalMassWithin(d);
  if (!(mass >= geometry::kMinTruncatedMass)) {
    diagnostics.add(
        node, path,
        "[min, max] keeps " + shortText(mass) +
            " of the log-normal, too little to draw from by rejection",
        "a range holding at least " + shortText(geometry::kMinTruncatedMass) + " of it");
    return false;
  }
  return true;
}

bool readTable(const YAML::Node& node, const std::string& path, geometry::DiameterDistribution& d,
               Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, path, {"distribution", "diameters", "fractions"});
  const auto diameters =
      readList(node, "diameters", path, Dimension::Length, positive, "must be > 0", diagnostics);
  const auto fractions = readList(node, "fractions", path, Dimension::Dimensionless, positive,
                                  "must be > 0", diagnostics);
  if (!diameters || !fractions) return false;
  for (std::size_t k = 1; k < diameters->size(); ++k) {
    if (!((*diameters)[k] > (*diameters)[k - 1])) {
      diagnostics.rejectNode(findKey(node, "diameters")[k],
                             path + ".diameters[" + std::to_string(k) + "]",
                             "must be larger than the diameter before (strictly increasing)",
                             "distinct diameters in increasing order");
      return false;
    }
  }
  if (diameters->size() != fractions->size()) {
    diagnostics.rejectValue(
        node, "fractions", path,
        "must have one fraction per diameter (" + std::to_string(diameters->size()) + ")",
        kDiameterExpected);
    return false;
  }
  d.diameters = *diameters;
  d.fractions = *fractions;
  return true;
}

bool readDiameter(const YAML::Node& population, geometry::DiameterDistribution& d,
                  Diagnostics& diagnostics) {
  const YAML::Node node = findKey(population, "diameter");
  const std::string path = kPath + ".diameter";
  if (!node.IsDefined()) {
    diagnostics.missing(population, "diameter", kPath, kDiameterExpected);
    return false;
  }
  if (!node.IsMap()) {
    diagnostics.rejectNode(node, path, "must be a map", kDiameterExpected);
    return false;
  }
  const std::optional<std::string> law =
      diagnostics.choice(node, "distribution", path, {"lognormal", "table"}, std::nullopt);
  if (!law) {
    diagnostics.checkKeys(
        node, path, {"distribution", "median", "sigma_ln", "min", "max", "diameters", "fractions"});
    return false;
  }
  if (*law == toString(geometry::DiameterLaw::Table)) {
    d.law = geometry::DiameterLaw::Table;
    return readTable(node, path, d, diagnostics);
  }
  d.law = geometry::DiameterLaw::LogNormal;
  return readLogNormal(node, path, d, diagnostics);
}

bool readThickness(const YAML::Node& population, geometry::ThicknessLaw& t,
                   Diagnostics& diagnostics) {
  const YAML::Node node = findKey(population, "thickness");
  if (!node.IsDefined() || node.IsScalar()) {
    t.powerLaw = false;
    const auto fixed = checked(population, "thickness", kPath, Dimension::Length, t.reference,
                               positive, "must be > 0", diagnostics);
    if (fixed) t.reference = *fixed;
    return fixed.has_value();
  }
  const std::string path = kPath + ".thickness";
  if (!diagnostics.checkKeys(node, path, {"reference_thickness", "reference_diameter", "exponent"}))
    return false;
  t.powerLaw = true;
  const auto reference = checked(node, "reference_thickness", path, Dimension::Length, std::nullopt,
                                 positive, "must be > 0", diagnostics);
  const auto diameter = checked(node, "reference_diameter", path, Dimension::Length, std::nullopt,
                                positive, "must be > 0", diagnostics);
  const auto exponent = checked(node, "exponent", path, Dimension::Dimensionless, std::nullopt,
                                finite, "must be a finite number", diagnostics);
  if (!reference || !diameter || !exponent) return false;
  t.reference = *reference, t.referenceDiameter = *diameter, t.exponent = *exponent;
  return true;
}

YAML::Node flowList(std::initializer_list<std::string> items) {
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (const std::string& item : items) list.push_back(item);
  return list;
}

// The diameter distribution as readDiameter reads it, every length exact in nm or um.
YAML::Node describeDiameter(const geometry::PopulationSpec& spec) {
  const geometry::DiameterDistribution& d = spec.diameter;
  YAML::Node diameter(YAML::NodeType::Map);
  diameter.SetStyle(YAML::EmitterStyle::Flow);
  diameter["distribution"] = std::string(toString(d.law));
  if (d.law == geometry::DiameterLaw::LogNormal) {
    diameter["median"] = lengthText(d.median);
    diameter["sigma_ln"] = shortestText(d.sigmaLn);
    diameter["min"] = lengthText(d.min);
    diameter["max"] = lengthText(d.max);
  } else {
    YAML::Node diameters = flowList({}), fractions = flowList({});
    for (const double value : d.diameters) diameters.push_back(lengthText(value));
    for (const double value : d.fractions) fractions.push_back(shortestText(value));
    diameter["diameters"] = diameters;
    diameter["fractions"] = fractions;
  }
  return diameter;
}

YAML::Node describeThickness(const geometry::PopulationSpec& spec) {
  const geometry::ThicknessLaw& t = spec.thickness;
  if (!t.powerLaw) return YAML::Node(lengthText(t.reference));
  YAML::Node law(YAML::NodeType::Map);
  law.SetStyle(YAML::EmitterStyle::Flow);
  law["reference_thickness"] = lengthText(t.reference);
  law["reference_diameter"] = lengthText(t.referenceDiameter);
  law["exponent"] = shortestText(t.exponent);
  return law;
}

constexpr geometry::PopulationShape kShapes[] = {geometry::PopulationShape::Octagon,
                                                 geometry::PopulationShape::RandomConvex};
constexpr std::string_view kShapeNames[] = {"octagon", "random_convex"};

}  // namespace

const char* toString(geometry::DiameterLaw law) {
  return law == geometry::DiameterLaw::Table ? "table" : "lognormal";
}

const char* toString(geometry::PopulationShape shape) {
  return shape == geometry::PopulationShape::RandomConvex ? "random_convex" : "octagon";
}

const KeyTable<geometry::PopulationSpec>& populationKeys() {
  using S = geometry::PopulationSpec;
  static const KeyTable<S> table = {
      customKey<S>(
          "diameter",
          [](SectionReader& reader, S& spec) {
            readDiameter(reader.map(), spec.diameter, reader.diagnostics());
          },
          describeDiameter, "the number distribution of the equal-area diameter")
          .documentedAs("required"),
      customKey<S>(
          "aspect_ratio",
          [](SectionReader& reader, S& spec) {
            if (!reader.find("aspect_ratio").IsDefined()) return;
            const RangeRule rule{1, geometry::kMaxAspectRatio, false,
                                 "a range [min, max] of numbers from 1 to " +
                                     std::to_string(geometry::kMaxAspectRatio) +
                                     ", e.g. [1.0, 1.4]"};
            if (const auto aspect =
                    readRange(reader.map(), "aspect_ratio", rule, reader.diagnostics()))
              std::tie(spec.minAspectRatio, spec.maxAspectRatio) = *aspect;
          },
          [](const S& spec) {
            return flowList({shortestText(spec.minAspectRatio), shortestText(spec.maxAspectRatio)});
          },
          "the range [min, max] of the aspect ratio s")
          .documentedAs("[1.0, 1.4]"),
      customKey<S>(
          "thickness",
          [](SectionReader& reader, S& spec) {
            readThickness(reader.map(), spec.thickness, reader.diagnostics());
          },
          describeThickness, "a length, or a power law of the diameter")
          .documentedAs("40 nm"),
      choiceKey<S>("shape", &S::shape, kShapes, kShapeNames, "octagon or random_convex"),
      customKey<S>(
          "vertices", readVertices,
          [](const S& spec) {
            return flowList({std::to_string(spec.minVertices), std::to_string(spec.maxVertices)});
          },
          "random_convex only: the range [min, max] of the vertex count")
          .writtenWhen(
              [](const S& spec) { return spec.shape == geometry::PopulationShape::RandomConvex; })
          .documentedAs("[6, 12]"),
      integerKey<S>("templates", &S::templateCount, 1, kMaxTemplates,
                    "how many distinct templates are drawn"),
      integerKey<S>("seed", &S::seed, 0, std::numeric_limits<long long>::max(),
                    "the seed of the draw")
          .documentedAs("box.seed"),
  };
  return table;
}

YAML::Node describePopulation(const geometry::PopulationSpec& spec) {
  return describeSection(populationKeys(), spec);
}

std::optional<geometry::PopulationSpec> readPopulation(const YAML::Node& node,
                                                       Diagnostics& diagnostics) {
  if (!node.IsMap()) {
    diagnostics.rejectNode(node, kPath, "must be a map",
                           "a map with keys " + joinKeyNames(keyNames(populationKeys())));
    return std::nullopt;
  }
  const std::size_t errorsBefore = diagnostics.items().size();
  geometry::PopulationSpec spec;
  readSection(populationKeys(), node, kPath, spec, diagnostics);
  if (diagnostics.items().size() != errorsBefore) return std::nullopt;
  return spec;
}

void resolvePopulation(const YAML::Node& platelets, ScenarioConfig& config,
                       Diagnostics& diagnostics) {
  std::optional<geometry::PopulationSpec>& spec = config.platelets.population;
  if (!spec) return;
  const YAML::Node node = findKey(platelets, "population");
  if (!findKey(node, "seed").IsDefined()) spec->seed = config.box.seed;
  const Result<std::vector<geometry::PopulationTemplate>> drawn = geometry::drawPopulation(*spec);
  if (!drawn) {
    diagnostics.add(node, kPath, drawn.error());
    return;
  }
  config.platelets.shapes.clear();
  for (const geometry::PopulationTemplate& t : drawn.value()) {
    config.platelets.shapes.push_back(TemplateShape{t.polygon.vertices(), t.thickness, 1.0});
  }
}

}  // namespace claydem::engine
