// Input of `claydem pair` (SPEC 12): two platelets, the spin of platelet 1, a lateral offset
// and a (theta, gap) sweep, plus the shared `medium:` and `interaction:` sections. Every
// problem in the file is collected before giving up.
#include "engine/config/pair_config.hpp"

#include <string>
#include <utility>
#include <vector>

#include "engine/config/config_sections.hpp"
#include "engine/config/key_table.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

using physics::Dimension;

// The sections of a pair file, in the order they are read.
constexpr std::string_view kSections[] = {"pair", "medium", "interaction"};

// A bound on {from, to, count}, so that a typo cannot allocate gigabytes.
constexpr long long kMaxSweepCount = 1000000;

// A platelet: its polygon (in polygon_unit) and thickness (readPrismNode).
std::optional<geometry::Prism> readPlatelet(const YAML::Node& pair, std::string_view key,
                                            Diagnostics& diagnostics) {
  const std::string path = joinKeyPath("pair", key);
  const YAML::Node node = findKey(pair, key);
  if (!node.IsDefined()) {
    diagnostics.missing(pair, key, "pair", "a map with keys polygon, polygon_unit, thickness");
    return std::nullopt;
  }
  if (!node.IsMap()) {
    diagnostics.rejectNode(node, path, "must be a map",
                           "a map with keys polygon, polygon_unit, thickness");
    return std::nullopt;
  }
  diagnostics.checkKeys(node, path, {"polygon", "polygon_unit", "thickness"});

  return readPrismNode(node, path, diagnostics);
}

// theta_deg or gap_nm: a list, or {from, to, count} with both ends included. Values are
// spaced in the key's own unit (degrees, nanometres), so that {from: 0, to: 90, count: 91}
// gives exactly the values of the list [0, 1, ..., 90].
std::optional<std::vector<double>> readSweep(const YAML::Node& pair, std::string_view key,
                                             Dimension dimension, double keyUnit,
                                             Diagnostics& diagnostics, bool (*inRange)(double),
                                             const char* rangeText) {
  const std::string path = joinKeyPath("pair", key);
  const std::string unitName = dimension == Dimension::Angle ? "deg" : "nm";
  const std::string expected =
      "a list of numbers in " + unitName + ", e.g. [1, 2, 5], or " + "{from: 1, to: 10, count: 10}";
  const YAML::Node node = findKey(pair, key);
  if (!node.IsDefined()) {
    diagnostics.missing(pair, key, "pair", expected);
    return std::nullopt;
  }

  // One value in the key's unit; a bare number is taken as is (no rounding through radians).
  const auto readValue = [&](const YAML::Node& valueNode,
                             const std::string& valuePath) -> std::optional<double> {
    const std::optional<double> internal =
        diagnostics.quantityOf(valueNode, valuePath, dimension, keyUnit);
    if (!internal) return std::nullopt;
    if (!inRange(*internal)) {
      diagnostics.rejectNode(valueNode, valuePath, rangeText, expected);
      return std::nullopt;
    }
    const Result<double> bare =
        physics::parseQuantity(valueNode.Scalar(), Dimension::Dimensionless);
    return bare ? bare.value() : *internal / keyUnit;
  };

  std::vector<double> values;
  bool ok = true;
  if (node.IsSequence()) {
    if (node.size() == 0) {
      diagnostics.rejectNode(node, path, "must not be empty", expected);
      return std::nullopt;
    }
    for (size_t i = 0; i < node.size(); ++i) {
      const std::optional<double> value = readValue(node[i], path + "[" + std::to_string(i) + "]");
      if (value) {
        values.push_back(*value * keyUnit);
      } else {
        ok = false;
      }
    }
  } else if (node.IsMap()) {
    if (!diagnostics.checkKeys(node, path, {"from", "to", "count"})) ok = false;
    std::optional<double> ends[2];
    const char* endKeys[2] = {"from", "to"};
    for (int i = 0; i < 2; ++i) {
      const YAML::Node end = findKey(node, endKeys[i]);
      if (!end.IsDefined()) {
        diagnostics.missing(node, endKeys[i], path, expected);
      } else {
        ends[i] = readValue(end, joinKeyPath(path, endKeys[i]));
      }
    }
    const std::optional<long long> count = diagnostics.integer(node, "count", path, std::nullopt);
    if (count && (*count < 1 || *count > kMaxSweepCount)) {
      diagnostics.rejectValue(node, "count", path,
                              "must be between 1 and " + std::to_string(kMaxSweepCount),
                              "an integer, e.g. \"10\"");
      ok = false;
    }
    if (!ends[0] || !ends[1] || !count || !ok) return std::nullopt;
    const long long n = *count;
    for (long long i = 0; i < n; ++i) {
      const double value = n == 1 ? *ends[0]
                           : i == n - 1
                               ? *ends[1]
                               : *ends[0] + (*ends[1] - *ends[0]) * static_cast<double>(i) /
                                                static_cast<double>(n - 1);
      values.push_back(value * keyUnit);
    }
  } else {
    diagnostics.rejectNode(node, path, "must be a list or a {from, to, count} map", expected);
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  return values;
}

bool acuteDegrees(double theta) { return theta >= 0 && theta <= 90.0 * units::kDegree + 1e-12; }
bool anyFinite(double) { return true; }

}  // namespace

std::optional<PairSweepConfig> loadPairConfig(const std::string& path, Diagnostics& diagnostics) {
  const size_t errorsBefore = diagnostics.items().size();
  const std::optional<YAML::Node> loaded = loadYamlFile(path, diagnostics);
  if (!loaded) return std::nullopt;
  const YAML::Node& root = *loaded;
  if (!root.IsMap()) {
    diagnostics.rejectNode(root, "", "the file must be a map with keys " + joinKeyNames(kSections),
                           "a pair sweep file (SPEC 12)");
    return std::nullopt;
  }
  diagnostics.checkKeys(root, "", kSections);

  PairSweepConfig config;
  config.sourceFile = path;

  const YAML::Node pair = findKey(root, "pair");
  if (!pair.IsDefined()) {
    diagnostics.missing(root, "pair", "", "a map with platelet_1, platelet_2, theta_deg, gap_nm");
  } else if (!pair.IsMap()) {
    diagnostics.rejectNode(pair, "pair", "must be a map",
                           "a map with platelet_1, platelet_2, theta_deg, gap_nm");
  } else {
    diagnostics.checkKeys(pair, "pair",
                          {"platelet_1", "platelet_2", "spin_1", "offset", "theta_deg", "gap_nm"});
    config.platelet1 = readPlatelet(pair, "platelet_1", diagnostics);
    config.platelet2 = readPlatelet(pair, "platelet_2", diagnostics);
    if (const std::optional<double> spin =
            diagnostics.quantity(pair, "spin_1", "pair", Dimension::Angle, 0.0)) {
      config.spin1 = *spin;
    }

    const YAML::Node offset = findKey(pair, "offset");
    if (offset.IsDefined()) {
      const std::string offsetExpected = "[x, y] in um, e.g. [0.1, 0]";
      if (!offset.IsSequence() || offset.size() != 2) {
        diagnostics.rejectNode(offset, "pair.offset", "must be a list of two numbers",
                               offsetExpected);
      } else {
        for (int axis = 0; axis < 2; ++axis) {
          const std::optional<double> value = diagnostics.quantityOf(
              offset[static_cast<size_t>(axis)], "pair.offset[" + std::to_string(axis) + "]",
              Dimension::Length, units::kMicrometre);
          if (value) config.offset[axis] = *value;
        }
      }
    }

    if (auto thetas = readSweep(pair, "theta_deg", Dimension::Angle, units::kDegree, diagnostics,
                                acuteDegrees, "must be between 0 and 90 deg")) {
      config.thetas = std::move(*thetas);
    }
    if (auto gaps = readSweep(pair, "gap_nm", Dimension::Length, units::kNanometre, diagnostics,
                              anyFinite, "")) {
      config.gaps = std::move(*gaps);
    }
  }

  config.medium = readMedium(findKey(root, "medium"), "medium", diagnostics);
  config.interaction = readInteraction(findKey(root, "interaction"), "interaction", diagnostics);

  if (diagnostics.items().size() != errorsBefore) return std::nullopt;
  return config;
}

}  // namespace claydem::engine
