// The `medium:` and `interaction:` sections (SPEC 12): reading with validation, and the
// resolved description written to a run folder.
//
// The description is exact: every quantity is written in a readable unit ("0.16 mol/L",
// "73 deg") with the fewest digits that read back to the same double, so reading the
// description gives bitwise the same parameters. Rejected option: writing internal units
// only ("1.274 rad"), exact but unreadable next to the paper's tables.
#include "engine/config/config_sections.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <utility>

#include "physics/unit_parse.hpp"
#include "physics/units.hpp"

namespace claydem::engine {
namespace {

using physics::Dimension;

constexpr double kRightAngle = 90.0 * units::kDegree;
constexpr double kAngleSlack = 1e-12;  // [rad]: "90 deg" may round a little above pi/2
constexpr std::string_view kNever = "never";

// The YAML keywords of the enumerations are their physics::toString names; these lists say
// which values exist.
constexpr physics::DebyeConvention kDebyeConventions[] = {physics::DebyeConvention::Si,
                                                          physics::DebyeConvention::PaperEq3};
constexpr physics::Integration kIntegrations[] = {physics::Integration::Exact,
                                                  physics::Integration::Bands};
constexpr physics::ContactRadius kContactRadii[] = {physics::ContactRadius::EqualVolumeSphere,
                                                    physics::ContactRadius::HalfThickness,
                                                    physics::ContactRadius::EqualAreaDisc};
constexpr physics::ContactPoint kContactPoints[] = {physics::ContactPoint::Region,
                                                    physics::ContactPoint::ClosestPoints};

template <class Enum, size_t N>
Enum valueOf(const Enum (&values)[N], std::string_view name, Enum fallback) {
  for (const Enum value : values) {
    if (physics::toString(value) == name) return value;
  }
  return fallback;
}

// Shortest decimal text of `value` that reads back to the same double.
std::string shortest(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

struct UnitChoice {
  double value;           // internal units per 1 of this unit
  std::string_view name;  // "deg"
};

using ReadsBack = std::function<bool(const std::string&)>;

// Up to this many significant digits, the first unit listed is kept ("1e-19 J" rather than
// "100 zJ"); beyond, a unit with a shorter exact text is preferred ("22.1 zJ" rather than
// "2.2100000000000002e-20 J").
constexpr int kReadableDigits = 6;

// The text of `internal` in `unit` with the fewest significant digits that reads back to
// the same value, and that digit count; nullopt if no text in this unit is exact.
std::optional<std::pair<std::string, int>> exactIn(double internal, UnitChoice unit,
                                                   const ReadsBack& readsBack) {
  const double inUnit = internal / unit.value;
  std::string suffix(1, ' ');
  suffix += unit.name;
  char buffer[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, inUnit);
    // Re-printed in the shortest form: "200" rather than "%.1g"'s "2e+02".
    const std::string text = shortest(std::strtod(buffer, nullptr)) + suffix;
    if (readsBack(text)) return std::pair{text, digits};
  }
  // The nearest doubles may read back where inUnit itself does not (unit value rounding).
  double down = inUnit, up = inUnit;
  for (int step = 0; step < 4; ++step) {
    down = std::nextafter(down, -INFINITY);
    up = std::nextafter(up, INFINITY);
    for (double candidate : {down, up}) {
      const std::string text = shortest(candidate) + suffix;
      if (readsBack(text)) return std::pair{text, 17};
    }
  }
  return std::nullopt;
}

// "<number> <unit>" that reads back exactly, in the first listed unit unless it needs more
// than kReadableDigits digits and another unit needs fewer. If no unit is exact (possible
// only when no unit has the value 1 internal unit) the first unit with 17 digits is used.
std::string exactText(double internal, std::initializer_list<UnitChoice> choices,
                      const ReadsBack& readsBack) {
  std::optional<std::pair<std::string, int>> best;
  for (const UnitChoice& unit : choices) {
    std::optional<std::pair<std::string, int>> text = exactIn(internal, unit, readsBack);
    if (!text) continue;
    if (text->second <= kReadableDigits) return text->first;
    if (!best || text->second < best->second) best = std::move(text);
  }
  if (best) return best->first;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", internal / choices.begin()->value);
  return std::string(buffer) + " " + std::string(choices.begin()->name);
}

std::string quantityText(double internal, Dimension dimension,
                         std::initializer_list<UnitChoice> choices) {
  return exactText(internal, choices, [&](const std::string& text) {
    const Result<double> parsed = physics::parseQuantity(text, dimension);
    return parsed.ok() && parsed.value() == internal;
  });
}

std::string angleText(double radians) {
  return quantityText(radians, Dimension::Angle, {{units::kDegree, "deg"}, {1.0, "rad"}});
}

std::string concentrationText(double ionDensity) {
  return exactText(
      ionDensity, {{units::ionDensityFromMolPerLitre(1.0), "mol/L"}}, [&](const std::string& text) {
        const Result<double> parsed = physics::parseQuantity(text, Dimension::Concentration);
        return parsed.ok() && units::ionDensityFromMolPerLitre(parsed.value()) == ionDensity;
      });
}

// Readers that add a range check to the plain readers. Each returns the value read (or the
// fallback) and records a diagnostic at the value if it is out of range.
class SectionReader {
 public:
  SectionReader(const YAML::Node& map, std::string path, Diagnostics& diagnostics)
      : map_(map), path_(std::move(path)), diagnostics_(diagnostics) {}

  // `value` is > 0 (strict) or >= 0.
  void positive(std::string_view key, Dimension dimension, double& io, bool strict = true) {
    const std::optional<double> value = diagnostics_.quantity(map_, key, path_, dimension, io);
    if (!value) return;
    if (strict ? !(*value > 0) : !(*value >= 0)) {
      diagnostics_.rejectValue(map_, key, path_, strict ? "must be > 0" : "must be >= 0",
                               physics::describeExpected(dimension));
      return;
    }
    io = *value;
  }

  // An angle in [0, 90 deg].
  void acuteAngle(std::string_view key, double& io) {
    const std::optional<double> value =
        diagnostics_.quantity(map_, key, path_, Dimension::Angle, io);
    if (!value) return;
    if (!inAcuteRange(*value)) {
      diagnostics_.rejectValue(map_, key, path_, "must be between 0 and 90 deg",
                               physics::describeExpected(Dimension::Angle));
      return;
    }
    io = *value;
  }

  static bool inAcuteRange(double angle) {
    return angle >= 0 && angle <= kRightAngle + kAngleSlack;
  }

 private:
  const YAML::Node& map_;
  std::string path_;
  Diagnostics& diagnostics_;
};

// Absent, empty or a map: a section whose keys can be read (checkKeys reports any other node).
bool isMapOrAbsent(const YAML::Node& node) {
  return !node.IsDefined() || node.IsNull() || node.IsMap();
}

bool isNever(const YAML::Node& node) {
  return node.IsDefined() && node.IsScalar() && node.Scalar() == kNever;
}

}  // namespace

physics::MediumParams readMedium(const YAML::Node& node, const std::string& path,
                                 Diagnostics& diagnostics) {
  physics::MediumParams params = physics::MediumParams::paperTable1(0.16);
  diagnostics.checkKeys(node, path,
                        {"temperature", "concentration", "valence", "relative_permittivity",
                         "surface_potential", "hamaker", "debye_convention"});
  if (!isMapOrAbsent(node)) return params;
  SectionReader reader(node, path, diagnostics);
  const size_t errorsBefore = diagnostics.items().size();

  reader.positive("temperature", Dimension::Temperature, params.temperature);

  double molPerLitre = params.ionDensity / units::ionDensityFromMolPerLitre(1.0);
  const std::optional<double> concentration =
      diagnostics.quantity(node, "concentration", path, Dimension::Concentration, molPerLitre);
  if (concentration && !(*concentration > 0)) {
    diagnostics.rejectValue(node, "concentration", path, "must be > 0",
                            physics::describeExpected(Dimension::Concentration));
  } else if (concentration && findKey(node, "concentration").IsDefined()) {
    params.ionDensity = units::ionDensityFromMolPerLitre(*concentration);
  }

  reader.positive("valence", Dimension::Dimensionless, params.valence);
  reader.positive("relative_permittivity", Dimension::Dimensionless, params.relativePermittivity);
  reader.positive("surface_potential", Dimension::Potential, params.surfacePotential, false);
  reader.positive("hamaker", Dimension::Energy, params.hamaker);

  if (const std::optional<std::string> convention =
          diagnostics.choice(node, "debye_convention", path, {"si", "paper_eq3"},
                             std::string(physics::toString(params.debyeConvention)))) {
    params.debyeConvention = valueOf(kDebyeConventions, *convention, params.debyeConvention);
  }

  // physics::Medium tabulates the Poisson-Boltzmann solution up to phi0 = 40.
  if (diagnostics.items().size() == errorsBefore) {
    const double phi0 = params.valence * units::kElementaryChargeSI * params.surfacePotential /
                        (units::kBoltzmannSI * params.temperature);
    if (phi0 > 40.0) {
      char detail[128];
      std::snprintf(detail, sizeof detail,
                    "too large: phi0 = v e psi0 / (k T) = %.4g exceeds 40 at this temperature "
                    "and valence",
                    phi0);
      const YAML::Node where = findKey(node, "surface_potential").IsDefined()
                                   ? findKey(node, "surface_potential")
                                   : node;
      diagnostics.add(where, joinKeyPath(path, "surface_potential"), detail);
    }
  }
  return params;
}

physics::InteractionParams readInteraction(const YAML::Node& node, const std::string& path,
                                           Diagnostics& diagnostics) {
  physics::InteractionParams params;
  diagnostics.checkKeys(
      node, path,
      {"integration", "bands", "cutoff", "mechanical_gap", "vdw_switch_angle", "skip_dl_above",
       "skip_vdw_between", "parallel_tolerance", "dlvo_scale", "contact"});
  if (!isMapOrAbsent(node)) return params;
  SectionReader reader(node, path, diagnostics);

  if (const std::optional<std::string> integration =
          diagnostics.choice(node, "integration", path, {"exact", "bands"},
                             std::string(physics::toString(params.integration)))) {
    params.integration = valueOf(kIntegrations, *integration, params.integration);
  }
  if (const std::optional<long long> bands =
          diagnostics.integer(node, "bands", path, params.bands)) {
    if (*bands < 1 || *bands > 4096) {
      diagnostics.rejectValue(node, "bands", path, "must be between 1 and 4096",
                              "an integer, e.g. \"8\"");
    } else {
      params.bands = static_cast<int>(*bands);
    }
  }
  reader.positive("cutoff", Dimension::Length, params.cutoff);
  reader.positive("mechanical_gap", Dimension::Length, params.mechanicalGap, false);
  reader.acuteAngle("vdw_switch_angle", params.vdwSwitchAngle);

  const YAML::Node skipDl = findKey(node, "skip_dl_above");
  if (skipDl.IsDefined() && !isNever(skipDl)) {
    reader.acuteAngle("skip_dl_above", params.skipDoubleLayerAbove);
  }

  const YAML::Node skipVdw = findKey(node, "skip_vdw_between");
  const std::string skipVdwPath = joinKeyPath(path, "skip_vdw_between");
  const std::string skipVdwExpected = "a list of two angles, e.g. [10 deg, 80 deg], or never";
  if (skipVdw.IsDefined() && !isNever(skipVdw)) {
    if (!skipVdw.IsSequence() || skipVdw.size() != 2) {
      diagnostics.rejectNode(skipVdw, skipVdwPath, "must be a list of two angles", skipVdwExpected);
    } else {
      std::optional<double> bounds[2];
      for (size_t i = 0; i < 2; ++i) {
        const std::string elementPath = skipVdwPath + "[" + std::to_string(i) + "]";
        bounds[i] = diagnostics.quantityOf(skipVdw[i], elementPath, Dimension::Angle);
        if (bounds[i] && !SectionReader::inAcuteRange(*bounds[i])) {
          diagnostics.rejectNode(skipVdw[i], elementPath, "must be between 0 and 90 deg",
                                 physics::describeExpected(Dimension::Angle));
          bounds[i].reset();
        }
      }
      if (bounds[0] && bounds[1]) {
        if (*bounds[0] > *bounds[1]) {
          diagnostics.add(skipVdw, skipVdwPath,
                          "the first angle must not exceed the second, got [\"" +
                              skipVdw[0].Scalar() + "\", \"" + skipVdw[1].Scalar() + "\"]",
                          skipVdwExpected);
        } else {
          params.skipVdwFrom = *bounds[0];
          params.skipVdwTo = *bounds[1];
        }
      }
    }
  }

  reader.acuteAngle("parallel_tolerance", params.parallelTolerance);
  reader.positive("dlvo_scale", Dimension::Dimensionless, params.dlvoScale, false);

  const YAML::Node contact = findKey(node, "contact");
  const std::string contactPath = joinKeyPath(path, "contact");
  diagnostics.checkKeys(contact, contactPath,
                        {"modulus", "normal_stiffness", "stiffness_ratio", "friction",
                         "rolling_friction", "radius", "point"});
  if (isMapOrAbsent(contact)) {
    SectionReader contactReader(contact, contactPath, diagnostics);
    contactReader.positive("modulus", Dimension::Pressure, params.contactModulus);
    if (findKey(contact, "normal_stiffness").IsDefined()) {
      contactReader.positive("normal_stiffness", Dimension::Stiffness, params.normalStiffness);
    }
    contactReader.positive("stiffness_ratio", Dimension::Dimensionless, params.stiffnessRatio);
    contactReader.positive("friction", Dimension::Dimensionless, params.friction, false);
    contactReader.positive("rolling_friction", Dimension::Dimensionless, params.rollingFriction,
                           false);
    if (const std::optional<std::string> radius =
            diagnostics.choice(contact, "radius", contactPath,
                               {"equal_volume_sphere", "half_thickness", "equal_area_disc"},
                               std::string(physics::toString(params.contactRadius)))) {
      params.contactRadius = valueOf(kContactRadii, *radius, params.contactRadius);
    }
    if (const std::optional<std::string> point =
            diagnostics.choice(contact, "point", contactPath, {"region", "closest_points"},
                               std::string(physics::toString(params.contactPoint)))) {
      params.contactPoint = valueOf(kContactPoints, *point, params.contactPoint);
    }
  }
  return params;
}

YAML::Node describeMedium(const physics::MediumParams& params) {
  YAML::Node node(YAML::NodeType::Map);
  node["temperature"] = quantityText(params.temperature, Dimension::Temperature, {{1.0, "K"}});
  node["concentration"] = concentrationText(params.ionDensity);
  node["valence"] = shortest(params.valence);
  node["relative_permittivity"] = shortest(params.relativePermittivity);
  node["surface_potential"] =
      quantityText(params.surfacePotential, Dimension::Potential, {{1e-3, "mV"}, {1.0, "V"}});
  node["hamaker"] =
      quantityText(params.hamaker, Dimension::Energy, {{units::kJoule, "J"}, {1.0, "zJ"}});
  node["debye_convention"] = std::string(physics::toString(params.debyeConvention));
  return node;
}

YAML::Node describeInteraction(const physics::InteractionParams& params) {
  YAML::Node node(YAML::NodeType::Map);
  node["integration"] = std::string(physics::toString(params.integration));
  node["bands"] = std::to_string(params.bands);
  node["cutoff"] = quantityText(params.cutoff, Dimension::Length, {{1.0, "nm"}});
  node["mechanical_gap"] = quantityText(params.mechanicalGap, Dimension::Length, {{1.0, "nm"}});
  node["vdw_switch_angle"] = angleText(params.vdwSwitchAngle);
  node["skip_dl_above"] = params.skipDoubleLayerAbove < 0 ? std::string(kNever)
                                                          : angleText(params.skipDoubleLayerAbove);
  if (params.skipVdwFrom < 0 || params.skipVdwTo < 0) {
    node["skip_vdw_between"] = std::string(kNever);
  } else {
    YAML::Node range(YAML::NodeType::Sequence);
    range.push_back(angleText(params.skipVdwFrom));
    range.push_back(angleText(params.skipVdwTo));
    range.SetStyle(YAML::EmitterStyle::Flow);
    node["skip_vdw_between"] = range;
  }
  node["parallel_tolerance"] = angleText(params.parallelTolerance);
  node["dlvo_scale"] = shortest(params.dlvoScale);

  YAML::Node contact(YAML::NodeType::Map);
  contact["modulus"] = quantityText(params.contactModulus, Dimension::Pressure, {{1.0, "MPa"}});
  if (params.normalStiffness > 0) {
    contact["normal_stiffness"] = quantityText(params.normalStiffness, Dimension::Stiffness,
                                               {{units::kNewtonPerMetre, "N/m"}, {1.0, "pN/nm"}});
  }
  contact["stiffness_ratio"] = shortest(params.stiffnessRatio);
  contact["friction"] = shortest(params.friction);
  contact["rolling_friction"] = shortest(params.rollingFriction);
  contact["radius"] = std::string(physics::toString(params.contactRadius));
  contact["point"] = std::string(physics::toString(params.contactPoint));
  node["contact"] = contact;
  return node;
}

std::optional<geometry::Prism> readPrismNode(const YAML::Node& node, const std::string& path,
                                             Diagnostics& diagnostics) {
  double unitValue = units::kMetre;  // a bare number means SI (SPEC 1)
  bool unitOk = true;
  const YAML::Node unitNode = findKey(node, "polygon_unit");
  if (unitNode.IsDefined()) {
    const Result<double> unit = unitNode.IsScalar()
                                    ? physics::lengthUnitFactor(unitNode.Scalar())
                                    : Result<double>::failure("must be a unit name, e.g. \"um\"");
    if (unit) {
      unitValue = unit.value();
    } else {
      diagnostics.add(unitNode, joinKeyPath(path, "polygon_unit"), unit.error());
      unitOk = false;
    }
  }

  const std::string polygonPath = joinKeyPath(path, "polygon");
  const std::string polygonExpected = "a list of [x, y] vertices, e.g. [[0, 0], [1, 0], [0, 1]]";
  std::optional<geometry::ConvexPolygon> polygon;
  const YAML::Node polygonNode = findKey(node, "polygon");
  if (!polygonNode.IsDefined()) {
    diagnostics.missing(node, "polygon", path, polygonExpected);
  } else if (!polygonNode.IsSequence()) {
    diagnostics.rejectNode(polygonNode, polygonPath, "must be a list of vertices", polygonExpected);
  } else {
    std::vector<Vec2> vertices;
    bool verticesOk = true;
    for (size_t i = 0; i < polygonNode.size(); ++i) {
      const YAML::Node vertex = polygonNode[i];
      const std::string vertexPath = polygonPath + "[" + std::to_string(i) + "]";
      if (!vertex.IsSequence() || vertex.size() != 2) {
        diagnostics.rejectNode(vertex, vertexPath, "must be a vertex [x, y]", polygonExpected);
        verticesOk = false;
        continue;
      }
      Vec2 point;
      for (int axis = 0; axis < 2; ++axis) {
        const std::optional<double> coordinate = diagnostics.quantityOf(
            vertex[static_cast<size_t>(axis)], vertexPath + "[" + std::to_string(axis) + "]",
            Dimension::Length, unitValue);
        if (coordinate) {
          point[axis] = *coordinate;
        } else {
          verticesOk = false;
        }
      }
      vertices.push_back(point);
    }
    if (verticesOk && unitOk) {
      Result<geometry::ConvexPolygon> created =
          geometry::ConvexPolygon::create(std::move(vertices));
      if (created) {
        polygon = std::move(created).value();
      } else {
        diagnostics.add(polygonNode, polygonPath, created.error(),
                        "a strictly convex polygon, vertices in order");
      }
    }
  }

  const std::optional<double> thickness =
      diagnostics.quantity(node, "thickness", path, Dimension::Length, std::nullopt);
  if (!thickness) return std::nullopt;
  const YAML::Node thicknessNode = findKey(node, "thickness");
  const std::string thicknessPath = joinKeyPath(path, "thickness");
  if (!(*thickness > 0)) {
    // Also reported when the polygon is bad, so both problems show at once.
    diagnostics.rejectNode(thicknessNode, thicknessPath, "must be > 0",
                           physics::describeExpected(Dimension::Length));
    return std::nullopt;
  }
  if (!polygon) return std::nullopt;
  Result<geometry::Prism> prism = geometry::Prism::create(*polygon, *thickness);
  if (!prism) {
    diagnostics.add(thicknessNode, thicknessPath, prism.error(),
                    physics::describeExpected(Dimension::Length));
    return std::nullopt;
  }
  return std::move(prism).value();
}

}  // namespace claydem::engine
