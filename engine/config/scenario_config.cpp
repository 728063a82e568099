// Input of `claydem run` (SPEC 1, 9-12): reading with validation, the resolved description
// written to a run folder, and the default compression levels. Every problem in the file is
// collected before giving up; a rejected value leaves the default in place so that later
// checks still run.
//
// The description is exact, as for the `medium:` and `interaction:` sections
// (config_sections.cpp): each quantity is written in a readable unit with the fewest digits
// that read back to the same double, so loading resolved.yaml gives bitwise the same
// configuration.
#include "engine/config/scenario_config.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string_view>
#include <utility>

#include "engine/config/config_sections.hpp"
#include "engine/config/population_config.hpp"
#include "engine/output/state_files.hpp"
#include "engine/protocol/generation.hpp"
#include "geometry/templates.hpp"

namespace claydem::engine {
namespace {

using physics::Dimension;

constexpr std::string_view kAuto = "auto";
constexpr std::string_view kNone = "none";
constexpr long long kMaxCount = 1000000;  // platelets.count: a typo cannot allocate gigabytes
constexpr long long kMaxLevels = 10000;   // compression levels from a {from, to, per_decade}
constexpr long long kMaxPerDecade = 1000;
constexpr double kSquareMicrometre = units::kMicrometre * units::kMicrometre;  // [nm^2]

constexpr IntegratorMode kModes[] = {IntegratorMode::QuasiStatic, IntegratorMode::Dynamic};
constexpr Relaxation kRelaxations[] = {Relaxation::Capped, Relaxation::Block, Relaxation::Fire,
                                       Relaxation::DensityScaling};
constexpr CompressionControl kControls[] = {CompressionControl::Stress, CompressionControl::Strain};

template <class Enum, size_t N>
Enum valueOf(const Enum (&values)[N], std::string_view name, Enum fallback) {
  for (const Enum value : values) {
    if (toString(value) == name) return value;
  }
  return fallback;
}

// ---------------------------------------------------------------------------------------
// Exact text of a value.

// Shortest decimal text of `value` that reads back to the same double.
std::string shortest(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

struct UnitChoice {
  double value;           // internal units per 1 of this unit
  std::string_view name;  // "nm"; empty for a bare number
};

using ReadsBack = std::function<bool(const std::string&)>;

struct ExactText {
  std::string text;
  int digits = 17;        // significant digits of the number
  bool readable = false;  // the number lies in [1, 1000)
};

// The text of `internal` in `unit` with the fewest significant digits that reads back to
// the same value; nullopt if no text in this unit is exact.
std::optional<ExactText> exactIn(double internal, UnitChoice unit, const ReadsBack& readsBack) {
  const double inUnit = internal / unit.value;
  const std::string suffix = unit.name.empty() ? std::string() : " " + std::string(unit.name);
  const bool readable = std::abs(inUnit) >= 1 && std::abs(inUnit) < 1000;
  char buffer[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, inUnit);
    // Re-printed in the shortest form: "200" rather than "%.1g"'s "2e+02".
    const std::string text = shortest(std::strtod(buffer, nullptr)) + suffix;
    if (readsBack(text)) return ExactText{text, digits, readable};
  }
  // The nearest doubles may read back where inUnit itself does not (unit value rounding).
  double down = inUnit, up = inUnit;
  for (int step = 0; step < 4; ++step) {
    down = std::nextafter(down, -INFINITY);
    up = std::nextafter(up, INFINITY);
    for (const double candidate : {down, up}) {
      const std::string text = shortest(candidate) + suffix;
      if (readsBack(text)) return ExactText{text, 17, readable};
    }
  }
  return std::nullopt;
}

// "<number> <unit>" that reads back exactly, in the unit needing the fewest digits; on a
// tie, the unit whose number lies in [1, 1000) ("2.4 um" rather than "2400 nm", "40 nm"
// rather than "0.04 um"), then the first listed.
std::string exactText(double internal, std::initializer_list<UnitChoice> choices,
                      const ReadsBack& readsBack) {
  std::optional<ExactText> best;
  for (const UnitChoice& unit : choices) {
    std::optional<ExactText> text = exactIn(internal, unit, readsBack);
    if (!text) continue;
    if (!best || text->digits < best->digits ||
        (text->digits == best->digits && text->readable && !best->readable)) {
      best = std::move(text);
    }
  }
  if (best) return best->text;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", internal / choices.begin()->value);
  const UnitChoice& first = *choices.begin();
  return first.name.empty() ? std::string(buffer)
                            : std::string(buffer) + " " + std::string(first.name);
}

// As the loader reads it: parseQuantity(text) == internal. The preferred units first; where
// none of them can hold the value exactly (a unit factor's rounding skips some doubles), any
// other unit of the dimension: a value given as "1.75 g/cm^3" is written back exactly even
// though 1750 kg/m^3 reads back one ulp off.
std::string quantityText(double internal, Dimension dimension,
                         std::initializer_list<UnitChoice> choices) {
  const ReadsBack readsBack = [&](const std::string& text) {
    const Result<double> parsed = physics::parseQuantity(text, dimension);
    return parsed.ok() && parsed.value() == internal;
  };
  for (const UnitChoice& unit : choices) {
    if (exactIn(internal, unit, readsBack)) return exactText(internal, choices, readsBack);
  }
  for (const auto& [name, factor] : physics::unitsOf(dimension)) {
    if (std::optional<ExactText> text = exactIn(internal, {factor, name}, readsBack))
      return text->text;
  }
  return exactText(internal, choices, readsBack);
}

std::string lengthText(double nm) {
  return quantityText(nm, Dimension::Length,
                      {{units::kNanometre, "nm"}, {units::kMicrometre, "um"}, {1e-3, "pm"}});
}

std::string pressureText(double mpa) {
  return quantityText(mpa, Dimension::Pressure, {{1.0, "MPa"}, {1e-3, "kPa"}, {1e-6, "Pa"}});
}

// A compression level in kPa (the unit of compression.csv's p_kPa), in MPa if no kPa text
// reads back exactly.
std::string levelText(double mpa) {
  const ReadsBack readsBack = [&](const std::string& text) {
    const Result<double> parsed = physics::parseQuantity(text, Dimension::Pressure);
    return parsed.ok() && parsed.value() == mpa;
  };
  if (std::optional<ExactText> kpa = exactIn(mpa, {1e-3, "kPa"}, readsBack)) return kpa->text;
  return exactText(mpa, {{1.0, "MPa"}}, readsBack);
}

// ---------------------------------------------------------------------------------------
// Reading.

bool isMapOrAbsent(const YAML::Node& node) {
  return !node.IsDefined() || node.IsNull() || node.IsMap();
}

bool isWord(const YAML::Node& node, std::string_view word) {
  return node.IsDefined() && node.IsScalar() && node.Scalar() == word;
}

bool positive(double x) { return x > 0; }
bool nonNegative(double x) { return x >= 0; }
bool unitInterval(double x) { return x >= 0 && x <= 1; }  // [0, 1]
bool belowOne(double x) { return x >= 0 && x < 1; }       // [0, 1)
bool upToOne(double x) { return x > 0 && x <= 1; }        // (0, 1]
bool openUnit(double x) { return x > 0 && x < 1; }        // (0, 1)

// Readers with a range check on top of Diagnostics'. Each leaves `io` unchanged (the
// default) when the key is absent or the value is rejected.
class SectionReader {
 public:
  SectionReader(const YAML::Node& map, std::string path, Diagnostics& diagnostics)
      : map_(map), path_(std::move(path)), diagnostics_(diagnostics) {}

  const std::string& path() const { return path_; }
  YAML::Node find(std::string_view key) const { return findKey(map_, key); }

  // A quantity (bare: SI, or `bareUnitFactor` internal units as in physics::parseQuantity)
  // or a bare number for Dimension::Dimensionless, checked by `inRange`.
  void quantity(std::string_view key, Dimension dimension, double& io, bool (*inRange)(double),
                std::string_view requirement, double bareUnitFactor = 0.0) {
    const std::optional<double> value =
        diagnostics_.quantity(map_, key, path_, dimension, io, bareUnitFactor);
    if (!value) return;
    if (!inRange(*value)) {
      diagnostics_.rejectValue(map_, key, path_, requirement, physics::describeExpected(dimension));
      return;
    }
    io = *value;
  }

  // A time > 0 kept in SI seconds (wall-clock durations, not simulated time).
  void seconds(std::string_view key, double& io) {
    if (!find(key).IsDefined()) return;
    const std::optional<double> value =
        diagnostics_.quantity(map_, key, path_, Dimension::Time, std::nullopt);
    if (!value) return;
    if (!(*value > 0)) {
      diagnostics_.rejectValue(map_, key, path_, "must be > 0",
                               physics::describeExpected(Dimension::Time));
      return;
    }
    io = *value / units::kSecond;
  }

  // `auto` (stored as 0) or a quantity > 0.
  void autoOrPositive(std::string_view key, Dimension dimension, double& io) {
    const YAML::Node node = find(key);
    if (!node.IsDefined()) return;
    if (isWord(node, kAuto)) {
      io = 0;
      return;
    }
    const std::optional<double> value = diagnostics_.quantity(map_, key, path_, dimension, io);
    if (!value) return;
    if (!(*value > 0)) {
      diagnostics_.rejectValue(map_, key, path_, "must be > 0 or auto",
                               physics::describeExpected(dimension) + ", or auto");
      return;
    }
    io = *value;
  }

  template <class Int>
  void integer(std::string_view key, Int& io, long long low, long long high, const char* example) {
    const std::optional<long long> value =
        diagnostics_.integer(map_, key, path_, static_cast<long long>(io));
    if (!value) return;
    if (*value < low || *value > high) {
      const std::string requirement =
          high == std::numeric_limits<long long>::max()
              ? "must be >= " + std::to_string(low)
              : "must be between " + std::to_string(low) + " and " + std::to_string(high);
      diagnostics_.rejectValue(map_, key, path_, requirement,
                               std::string("an integer, e.g. \"") + example + "\"");
      return;
    }
    io = static_cast<Int>(*value);
  }

  void flag(std::string_view key, bool& io) {
    const YAML::Node node = find(key);
    if (!node.IsDefined()) return;
    static constexpr std::string_view kTrue[] = {"true", "True", "TRUE"};
    static constexpr std::string_view kFalse[] = {"false", "False", "FALSE"};
    if (node.IsScalar()) {
      for (const std::string_view word : kTrue) {
        if (node.Scalar() == word) {
          io = true;
          return;
        }
      }
      for (const std::string_view word : kFalse) {
        if (node.Scalar() == word) {
          io = false;
          return;
        }
      }
    }
    diagnostics_.rejectNode(node, joinKeyPath(path_, key), "must be true or false",
                            "true or false");
  }

  template <class Enum, size_t N>
  void choice(std::string_view key, Enum& io, const Enum (&values)[N],
              std::initializer_list<std::string_view> names) {
    if (const std::optional<std::string> name =
            diagnostics_.choice(map_, key, path_, names, std::string(toString(io)))) {
      io = valueOf(values, *name, io);
    }
  }

 private:
  const YAML::Node& map_;
  std::string path_;
  Diagnostics& diagnostics_;
};

// A run's name goes into summary.json, resolved.yaml and log lines: it must be text that
// round-trips through them, i.e. valid UTF-8 without control characters.
bool isPrintableUtf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    int extra = 0;
    std::uint32_t code = 0;
    if (lead < 0x80) {
      if (lead < 0x20 || lead == 0x7f) return false;
      ++i;
      continue;
    } else if ((lead & 0xe0) == 0xc0) {
      extra = 1, code = lead & 0x1fu;
    } else if ((lead & 0xf0) == 0xe0) {
      extra = 2, code = lead & 0x0fu;
    } else if ((lead & 0xf8) == 0xf0) {
      extra = 3, code = lead & 0x07u;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(extra) >= text.size()) return false;  // truncated
    for (int k = 1; k <= extra; ++k) {
      const auto c = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      if ((c & 0xc0) != 0x80) return false;
      code = (code << 6) | (c & 0x3fu);
    }
    // Overlong forms, surrogates, values beyond U+10FFFF and C1 controls are refused.
    static constexpr std::uint32_t kMinimum[4] = {0, 0x80, 0x800, 0x10000};
    if (code < kMinimum[extra] || (code >= 0xd800 && code <= 0xdfff) || code > 0x10ffff ||
        (code >= 0x80 && code < 0xa0)) {
      return false;
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

void readScenario(const YAML::Node& node, ScenarioConfig& config, Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, "scenario", {"name"});
  const YAML::Node name = findKey(node, "name");
  if (!name.IsDefined()) return;
  if (!name.IsScalar() || name.Scalar().empty()) {
    diagnostics.rejectNode(name, "scenario.name", "must be a non-empty name",
                           "a name, e.g. quickstart");
    return;
  }
  if (!isPrintableUtf8(name.Scalar())) {
    diagnostics.rejectNode(name, "scenario.name",
                           "must be printable text (valid UTF-8, no control characters)",
                           "a name, e.g. quickstart");
    return;
  }
  config.name = name.Scalar();
}

// platelets.templates as a list: each entry a shape of readPrismNode and a draw weight.
constexpr long long kMaxTemplates = 1000;

void readTemplateShapes(const YAML::Node& list, PlateletsConfig& platelets,
                        Diagnostics& diagnostics) {
  const std::string expected =
      "paper, or a list of {polygon: [[x, y], ...], polygon_unit: nm, thickness: 40 nm, "
      "weight: 1}";
  platelets.templates = "custom";
  if (list.size() == 0 || static_cast<long long>(list.size()) > kMaxTemplates) {
    diagnostics.rejectNode(list, "platelets.templates",
                           "must list 1 to " + std::to_string(kMaxTemplates) + " templates",
                           expected);
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node entry = list[i];
    const std::string path = "platelets.templates[" + std::to_string(i) + "]";
    if (!entry.IsMap()) {
      diagnostics.rejectNode(entry, path, "must be a map", expected);
      continue;
    }
    diagnostics.checkKeys(entry, path, {"polygon", "polygon_unit", "thickness", "weight"});
    const std::optional<geometry::Prism> prism = readPrismNode(entry, path, diagnostics);
    const std::optional<double> weight = diagnostics.number(entry, "weight", path, 1.0);
    if (weight && !(std::isfinite(*weight) && *weight > 0)) {
      diagnostics.rejectValue(entry, "weight", path, "must be a number > 0", "e.g. 1");
      continue;
    }
    if (!prism || !weight) continue;
    TemplateShape shape;
    // The vertices as given (in nm): plateletTemplates rebuilds the same prism from them, and
    // resolved.yaml writes them back exactly.
    const YAML::Node unitNode = findKey(entry, "polygon_unit");
    const double unit =
        unitNode.IsDefined() ? physics::lengthUnitFactor(unitNode.Scalar()).value() : units::kMetre;
    for (const YAML::Node& vertex : findKey(entry, "polygon")) {
      shape.polygon.emplace_back(
          physics::parseQuantity(vertex[0].Scalar(), Dimension::Length, unit).value(),
          physics::parseQuantity(vertex[1].Scalar(), Dimension::Length, unit).value());
    }
    shape.thickness = prism->thickness();
    shape.weight = *weight;
    platelets.shapes.push_back(std::move(shape));
  }
}

void readPlatelets(const YAML::Node& node, PlateletsConfig& platelets, Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, "platelets",
                        {"count", "templates", "population", "area_um2", "thickness",
                         "buoyant_density", "inertial_density"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "platelets", diagnostics);
  reader.integer("count", platelets.count, 1, kMaxCount, "500");
  const YAML::Node templates = findKey(node, "templates");
  if (const YAML::Node population = findKey(node, "population"); population.IsDefined()) {
    // Drawn into `shapes` once box.seed is known (resolvePopulation).
    platelets.templates = "custom";
    platelets.population = readPopulation(population, diagnostics);
    for (const char* key : {"templates", "area_um2", "thickness"}) {
      if (findKey(node, key).IsDefined()) {
        diagnostics.rejectValue(node, key, "platelets",
                                "cannot be given with platelets.population, which draws its "
                                "own templates with their sizes",
                                "templates, area_um2 and thickness, or population");
      }
    }
  } else if (templates.IsSequence()) {
    readTemplateShapes(templates, platelets, diagnostics);
    // The custom shapes carry their own sizes: the paper set's keys would silently do nothing.
    for (const char* key : {"area_um2", "thickness"}) {
      if (findKey(node, key).IsDefined()) {
        diagnostics.rejectValue(node, key, "platelets",
                                "sizes the paper's templates only; custom templates give "
                                "their own polygon and thickness",
                                "no such key with a list of templates");
      }
    }
  } else if (const std::optional<std::string> set = diagnostics.choice(
                 node, "templates", "platelets", {"paper"}, platelets.templates)) {
    platelets.templates = *set;
  }
  reader.quantity("area_um2", Dimension::Dimensionless, platelets.area, positive, "must be > 0",
                  kSquareMicrometre);
  reader.quantity("thickness", Dimension::Length, platelets.thickness, positive, "must be > 0");
  reader.quantity("buoyant_density", Dimension::Density, platelets.buoyantDensity, positive,
                  "must be > 0");
  reader.quantity("inertial_density", Dimension::Density, platelets.inertialDensity, positive,
                  "must be > 0");
}

void readBox(const YAML::Node& node, BoxConfig& box, Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, "box",
                        {"initial_void_ratio", "lateral_size", "lateral", "seed", "min_initial_gap",
                         "wall_friction", "initial_state"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "box", diagnostics);
  reader.quantity("initial_void_ratio", Dimension::Dimensionless, box.initialVoidRatio, positive,
                  "must be > 0");
  reader.autoOrPositive("lateral_size", Dimension::Length, box.lateralSize);
  reader.integer("seed", box.seed, 0, std::numeric_limits<long long>::max(), "1");
  reader.quantity("min_initial_gap", Dimension::Length, box.minInitialGap, nonNegative,
                  "must be >= 0");
  reader.quantity("wall_friction", Dimension::Dimensionless, box.wallFriction, nonNegative,
                  "must be >= 0");
  if (const std::optional<std::string> lateral =
          diagnostics.choice(node, "lateral", "box", {"walls", "periodic"}, "walls")) {
    box.periodic = *lateral == "periodic";
  }
}

// box.lateral: periodic needs a cell wider than periodicMinimumWidth (engine/assembly): the
// generated box (lateral_size, or automatic) or the state's. Reported at the key.
void checkPeriodicWidth(const YAML::Node& box, const ScenarioConfig& config,
                        Diagnostics& diagnostics) {
  if (!config.box.periodic) return;
  const std::vector<geometry::Prism> templates = plateletTemplates(config.platelets);
  double largestRadius = 0;
  for (const geometry::Prism& prism : templates)
    largestRadius = std::max(largestRadius, prism.boundingRadius());
  const double needed =
      periodicMinimumWidth(largestRadius, config.interaction.cutoff, config.integrator.skin);
  double width =
      config.box.lateralSize > 0 ? config.box.lateralSize : automaticLateralSize(templates);
  std::string what = config.box.lateralSize > 0 ? "box.lateral_size" : "the automatic lateral size";
  if (!config.box.initialState.empty()) {
    const Result<Configuration> state = readStateFile(config.box.initialState);
    if (!state) return;  // reported by readInitialState
    width = std::min(state.value().box.size().x(), state.value().box.size().y());
    what = "the box of box.initial_state";
  }
  if (width > needed) return;
  std::ostringstream message;
  message << "periodic needs a cell wider than 4 R_b + 2 cut-off + 4 skin = " << needed / 1000.0
          << " um (R_b = " << largestRadius / 1000.0 << " um, the largest bounding radius), but "
          << what << " is " << width / 1000.0 << " um";
  diagnostics.rejectValue(box, "lateral", "box", message.str(),
                          "walls, or a larger box.lateral_size");
}

// box.initial_state: a state file of SPEC 12 to start from, checked here so that a bad one is
// refused with the key's file:line before anything is written. A relative path is relative to
// the scenario file's folder; the resolved scenario keeps the absolute one.
void readInitialState(const YAML::Node& platelets, const YAML::Node& box,
                      const std::string& scenarioPath, ScenarioConfig& config,
                      Diagnostics& diagnostics) {
  const YAML::Node node = findKey(box, "initial_state");
  if (!node.IsDefined() || isWord(node, kNone)) return;
  const std::string key = "box.initial_state";
  const std::string expected =
      "none, or a state file of a run, e.g. \"run/states/sedimentation.csv\"";
  if (!node.IsScalar() || node.Scalar().empty()) {
    diagnostics.rejectNode(node, key, "must be a file name", expected);
    return;
  }
  namespace fs = std::filesystem;
  fs::path file(node.Scalar());
  if (file.is_relative()) file = fs::path(scenarioPath).parent_path() / file;
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec);
  file = (ec ? file : absolute).lexically_normal();
  const Result<Configuration> state = readStateFile(file.string());
  if (!state) {
    diagnostics.add(node, key, state.error(), expected);
    return;
  }
  const std::vector<geometry::Prism> templates = plateletTemplates(config.platelets);
  const std::vector<int>& ids = state.value().templateIds;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (static_cast<std::size_t>(ids[k]) >= templates.size()) {
      diagnostics.add(node, key,
                      file.string() + ": platelet " + std::to_string(k) + " has template " +
                          std::to_string(ids[k]) + ", but the scenario has " +
                          std::to_string(templates.size()) + " templates",
                      expected);
      return;
    }
  }
  // A run writes templates.json beside its states/ folder: the state's templates must be the
  // scenario's (the same platelets.area_um2 and thickness), or its platelets change shape.
  for (const fs::path& json : {file.parent_path() / "templates.json",
                               file.parent_path().parent_path() / "templates.json"}) {
    const Result<std::string> text = readRunFile(json.string());
    if (!text) continue;
    if (text.value() != templatesJson(templates)) {
      diagnostics.add(node, key,
                      "the state's run has other templates (" + json.string() +
                          ") than this scenario: give platelets.templates, area_um2 and "
                          "thickness (or population) as in that run",
                      expected);
      return;
    }
    break;
  }
  const int count = static_cast<int>(ids.size());
  const YAML::Node given = findKey(platelets, "count");
  if (given.IsDefined() && config.platelets.count != count) {
    diagnostics.rejectNode(
        given, "platelets.count",
        "must be the " + std::to_string(count) + " platelets of box.initial_state " + file.string(),
        "that count, or no count");
    return;
  }
  config.platelets.count = count;
  config.box.initialState = file.string();
}

void readIntegrator(const YAML::Node& node, IntegratorConfig& integrator,
                    Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, "integrator",
                        {"mode", "relaxation", "local_damping", "time_step", "skin", "free_step",
                         "near_step_fraction", "gravity", "stiffness_safety", "soft_mode_floor"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "integrator", diagnostics);
  reader.choice("mode", integrator.mode, kModes, {"quasi_static", "dynamic"});
  reader.choice("relaxation", integrator.relaxation, kRelaxations,
                {"capped", "block", "fire", "density_scaling"});
  reader.quantity("local_damping", Dimension::Dimensionless, integrator.localDamping, belowOne,
                  "must be in [0, 1)");
  reader.autoOrPositive("time_step", Dimension::Time, integrator.timeStep);
  reader.quantity("skin", Dimension::Length, integrator.skin, positive, "must be > 0");
  reader.quantity("free_step", Dimension::Length, integrator.freeStep, positive, "must be > 0");
  reader.quantity("near_step_fraction", Dimension::Dimensionless, integrator.nearStepFraction,
                  upToOne, "must be in (0, 1]");
  reader.quantity("gravity", Dimension::Acceleration, integrator.gravity, nonNegative,
                  "must be >= 0");
  reader.quantity("stiffness_safety", Dimension::Dimensionless, integrator.stiffnessSafety,
                  positive, "must be > 0");
  reader.quantity("soft_mode_floor", Dimension::Dimensionless, integrator.softModeFloor,
                  nonNegative, "must be >= 0");
}

void readRest(const YAML::Node& node, RestConfig& rest, Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, "rest",
                        {"mean_force_ratio", "max_force_ratio", "max_step", "check_every"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "rest", diagnostics);
  reader.quantity("mean_force_ratio", Dimension::Dimensionless, rest.meanForceRatio, positive,
                  "must be > 0");
  reader.quantity("max_force_ratio", Dimension::Dimensionless, rest.maxForceRatio, positive,
                  "must be > 0");
  reader.quantity("max_step", Dimension::Length, rest.maxStep, positive, "must be > 0");
  reader.integer("check_every", rest.checkEvery, 1, std::numeric_limits<int>::max(), "50");
}

void readSedimentation(const YAML::Node& node, SedimentationConfig& sedimentation,
                       Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, "sedimentation", {"enabled", "max_steps", "record_every"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "sedimentation", diagnostics);
  reader.flag("enabled", sedimentation.enabled);
  const long long kMaxLong = std::numeric_limits<long long>::max();
  const long long kMaxInt = std::numeric_limits<int>::max();
  reader.integer("max_steps", sedimentation.maxSteps, 1, kMaxLong, "400000");
  reader.integer("record_every", sedimentation.recordEvery, 1, kMaxInt, "2000");
}

const char* const kLevelsExpected =
    "a list of increasing pressures, e.g. [10 kPa, 100 kPa, 1 MPa], or "
    "{from: 1 kPa, to: 10 MPa, per_decade: 4}";

// compression.levels: a list of strictly increasing pressures > 0, or {from, to, per_decade}
// (each defaulting to 1 kPa, 10 MPa, 4). nullopt after reporting a problem.
std::optional<std::vector<double>> readLevels(const YAML::Node& node, Diagnostics& diagnostics) {
  const std::string path = "compression.levels";
  if (node.IsSequence()) {
    if (node.size() == 0) {
      diagnostics.rejectNode(node, path, "must not be empty", kLevelsExpected);
      return std::nullopt;
    }
    std::vector<double> levels;
    bool ok = true;
    std::optional<double> previous;  // the last valid level, for the order check
    YAML::Node previousNode;
    for (size_t i = 0; i < node.size(); ++i) {
      const std::string elementPath = path + "[" + std::to_string(i) + "]";
      const std::optional<double> level =
          diagnostics.quantityOf(node[i], elementPath, Dimension::Pressure);
      if (!level) {
        ok = false;
        continue;
      }
      if (!(*level > 0)) {
        diagnostics.rejectNode(node[i], elementPath, "must be > 0",
                               physics::describeExpected(Dimension::Pressure));
        ok = false;
        continue;
      }
      if (previous && !(*level > *previous)) {
        diagnostics.rejectNode(
            node[i], elementPath,
            "must be greater than the previous level \"" + previousNode.Scalar() + "\"",
            "strictly increasing levels");
        ok = false;
      }
      previous = *level;
      previousNode.reset(node[i]);
      levels.push_back(*level);
    }
    if (!ok) return std::nullopt;
    return levels;
  }
  if (!node.IsMap()) {
    diagnostics.rejectNode(node, path, "must be a list of pressures or a map", kLevelsExpected);
    return std::nullopt;
  }
  const size_t errorsBefore = diagnostics.items().size();
  diagnostics.checkKeys(node, path, {"from", "to", "per_decade"});
  double from = 1e-3, to = 10.0;
  long long perDecade = 4;
  SectionReader reader(node, path, diagnostics);
  reader.quantity("from", Dimension::Pressure, from, positive, "must be > 0");
  reader.quantity("to", Dimension::Pressure, to, positive, "must be > 0");
  reader.integer("per_decade", perDecade, 1, kMaxPerDecade, "4");
  if (diagnostics.items().size() != errorsBefore) return std::nullopt;
  if (!(from < to)) {
    const YAML::Node where = reader.find("to").IsDefined() ? reader.find("to") : node;
    diagnostics.add(where, joinKeyPath(path, "to"),
                    "must be greater than from, got from = " + pressureText(from) +
                        ", to = " + pressureText(to),
                    kLevelsExpected);
    return std::nullopt;
  }
  const double steps = std::log10(to / from) * static_cast<double>(perDecade);
  if (steps + 1 > static_cast<double>(kMaxLevels)) {
    diagnostics.add(node, path, "gives more than " + std::to_string(kMaxLevels) + " levels",
                    "fewer levels per decade or a narrower range");
    return std::nullopt;
  }
  return defaultCompressionLevels(from, to, static_cast<int>(perDecade));
}

void readCompression(const YAML::Node& node, CompressionConfig& compression,
                     Diagnostics& diagnostics) {
  if (isWord(node, kNone)) {
    compression.enabled = false;
    return;
  }
  if (node.IsDefined() && node.IsScalar()) {
    diagnostics.rejectNode(node, "compression", "must be a map of keys or none",
                           "none, or keys enabled, control, levels, ...");
    return;
  }
  diagnostics.checkKeys(
      node, "compression",
      {"enabled", "control", "levels", "stress_tolerance", "servo_gain", "servo_integral_gain",
       "max_steps_per_level", "strain_per_step", "final_strain", "record_strain", "final_stress"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "compression", diagnostics);
  reader.flag("enabled", compression.enabled);
  reader.choice("control", compression.control, kControls, {"stress", "strain"});
  const YAML::Node levels = findKey(node, "levels");
  if (levels.IsDefined()) {
    if (std::optional<std::vector<double>> read = readLevels(levels, diagnostics)) {
      compression.levels = std::move(*read);
    }
  }
  reader.quantity("stress_tolerance", Dimension::Dimensionless, compression.stressTolerance,
                  positive, "must be > 0");
  reader.quantity("servo_gain", Dimension::Dimensionless, compression.servoGain, upToOne,
                  "must be in (0, 1]");
  reader.quantity("servo_integral_gain", Dimension::Dimensionless, compression.servoIntegralGain,
                  unitInterval, "must be in [0, 1]");
  reader.integer("max_steps_per_level", compression.maxStepsPerLevel, 1,
                 std::numeric_limits<long long>::max(), "100000");
  reader.quantity("strain_per_step", Dimension::Dimensionless, compression.strainPerStep, openUnit,
                  "must be in (0, 1)");
  reader.quantity("final_strain", Dimension::Dimensionless, compression.finalStrain, openUnit,
                  "must be in (0, 1)");
  reader.quantity("record_strain", Dimension::Dimensionless, compression.recordStrain, positive,
                  "must be > 0");
  if (isWord(findKey(node, "final_stress"), kNone)) {
    compression.finalStress = 0;
  } else {
    reader.quantity("final_stress", Dimension::Pressure, compression.finalStress, nonNegative,
                    "must be >= 0 (0 or none: no stress limit)");
  }
}

void readOutput(const YAML::Node& node, OutputConfig& output, Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, "output", {"states", "paraview", "log_interval"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "output", diagnostics);
  reader.flag("states", output.states);
  reader.flag("paraview", output.paraview);
  // Wall-clock seconds, kept in SI.
  reader.seconds("log_interval", output.logInterval);
}

void readCheckpoint(const YAML::Node& node, CheckpointConfig& checkpoint,
                    Diagnostics& diagnostics) {
  if (isWord(node, kNone)) {
    checkpoint.enabled = false;
    return;
  }
  if (node.IsDefined() && node.IsScalar()) {
    diagnostics.rejectNode(node, "checkpoint", "must be a map of keys or none",
                           "none, or keys enabled, every_steps, every_wall_time");
    return;
  }
  diagnostics.checkKeys(node, "checkpoint", {"enabled", "every_steps", "every_wall_time"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "checkpoint", diagnostics);
  reader.flag("enabled", checkpoint.enabled);
  if (isWord(findKey(node, "every_steps"), kNone)) {
    checkpoint.everySteps = 0;
  } else {
    reader.integer("every_steps", checkpoint.everySteps, 1, std::numeric_limits<long long>::max(),
                   "10000");
  }
  // Wall-clock seconds, kept in SI.
  if (isWord(findKey(node, "every_wall_time"), kNone)) {
    checkpoint.everyWallTime = 0;
  } else {
    reader.seconds("every_wall_time", checkpoint.everyWallTime);
  }
}

void readGuards(const YAML::Node& node, GuardParams& guards, Diagnostics& diagnostics) {
  diagnostics.checkKeys(node, "guards", {"enabled", "max_overlap_fraction", "box_tolerance"});
  if (!isMapOrAbsent(node)) return;
  SectionReader reader(node, "guards", diagnostics);
  reader.flag("enabled", guards.enabled);
  reader.quantity("max_overlap_fraction", Dimension::Dimensionless, guards.maxOverlapFraction,
                  positive, "must be > 0");
  reader.quantity("box_tolerance", Dimension::Length, guards.boxTolerance, nonNegative,
                  "must be >= 0");
}

// Wall-clock seconds as "10 s", "2 min", ... reading back exactly.
std::string wallTimeText(double seconds) {
  return exactText(seconds, {{60.0, "min"}, {3600.0, "h"}, {1.0, "s"}, {1e-3, "ms"}},
                   [&](const std::string& text) {
                     const Result<double> parsed = physics::parseQuantity(text, Dimension::Time);
                     return parsed.ok() && parsed.value() / units::kSecond == seconds;
                   });
}

// platelets.population as population_config.cpp reads it, every length exact in nm or um.
YAML::Node describePopulation(const geometry::PopulationSpec& spec) {
  const auto flowList = [](std::initializer_list<std::string> items) {
    YAML::Node list(YAML::NodeType::Sequence);
    list.SetStyle(YAML::EmitterStyle::Flow);
    for (const std::string& item : items) list.push_back(item);
    return list;
  };
  YAML::Node node(YAML::NodeType::Map);
  const geometry::DiameterDistribution& d = spec.diameter;
  YAML::Node diameter(YAML::NodeType::Map);
  diameter.SetStyle(YAML::EmitterStyle::Flow);
  diameter["distribution"] = std::string(toString(d.law));
  if (d.law == geometry::DiameterLaw::LogNormal) {
    diameter["median"] = lengthText(d.median);
    diameter["sigma_ln"] = shortest(d.sigmaLn);
    diameter["min"] = lengthText(d.min);
    diameter["max"] = lengthText(d.max);
  } else {
    YAML::Node diameters = flowList({}), fractions = flowList({});
    for (const double value : d.diameters) diameters.push_back(lengthText(value));
    for (const double value : d.fractions) fractions.push_back(shortest(value));
    diameter["diameters"] = diameters;
    diameter["fractions"] = fractions;
  }
  node["diameter"] = diameter;
  node["aspect_ratio"] = flowList({shortest(spec.minAspectRatio), shortest(spec.maxAspectRatio)});
  const geometry::ThicknessLaw& t = spec.thickness;
  if (t.powerLaw) {
    YAML::Node law(YAML::NodeType::Map);
    law.SetStyle(YAML::EmitterStyle::Flow);
    law["reference_thickness"] = lengthText(t.reference);
    law["reference_diameter"] = lengthText(t.referenceDiameter);
    law["exponent"] = shortest(t.exponent);
    node["thickness"] = law;
  } else {
    node["thickness"] = lengthText(t.reference);
  }
  node["shape"] = std::string(toString(spec.shape));
  if (spec.shape == geometry::PopulationShape::RandomConvex) {
    node["vertices"] =
        flowList({std::to_string(spec.minVertices), std::to_string(spec.maxVertices)});
  }
  node["templates"] = std::to_string(spec.templateCount);
  node["seed"] = std::to_string(spec.seed);
  return node;
}

}  // namespace

const char* toString(IntegratorMode mode) {
  switch (mode) {
    case IntegratorMode::QuasiStatic:
      return "quasi_static";
    case IntegratorMode::Dynamic:
      return "dynamic";
  }
  return "unknown";
}

const char* toString(Relaxation relaxation) {
  switch (relaxation) {
    case Relaxation::Block:
      return "block";
    case Relaxation::Fire:
      return "fire";
    case Relaxation::DensityScaling:
      return "density_scaling";
    case Relaxation::Capped:
      return "capped";
  }
  return "unknown";
}

const char* toString(CompressionControl control) {
  switch (control) {
    case CompressionControl::Stress:
      return "stress";
    case CompressionControl::Strain:
      return "strain";
  }
  return "unknown";
}

std::vector<double> defaultCompressionLevels(double from, double to, int perDecade) {
  std::vector<double> levels;
  if (!(from > 0) || !(to >= from) || !std::isfinite(to) || perDecade < 1) return levels;
  // Steps of a full 1/perDecade decade that stay below `to` (with a slack of 1e-6 step so that a
  // `to` on the grid is not doubled by round-off), then `to` itself.
  const double steps = std::log10(to / from) * perDecade;
  const long long below = static_cast<long long>(std::ceil(steps - 1e-6));
  // A power-of-ten `from` gives exact powers of ten at the decade points.
  const double fromDecade = std::round(std::log10(from));
  const bool fromIsDecade = std::pow(10.0, fromDecade) == from;
  for (long long k = 0; k < below; ++k) {
    if (fromIsDecade && k % perDecade == 0) {
      levels.push_back(std::pow(10.0, fromDecade + static_cast<double>(k / perDecade)));
    } else {
      levels.push_back(from * std::pow(10.0, static_cast<double>(k) / perDecade));
    }
  }
  levels.push_back(to);
  return levels;
}

std::optional<ScenarioConfig> loadScenarioConfig(const std::string& path,
                                                 Diagnostics& diagnostics) {
  const std::optional<YAML::Node> loaded = loadYamlFile(path, diagnostics);
  if (!loaded) return std::nullopt;
  return scenarioConfigFromYaml(*loaded, path, diagnostics);
}

std::optional<ScenarioConfig> scenarioConfigFromYaml(const YAML::Node& root,
                                                     const std::string& path,
                                                     Diagnostics& diagnostics) {
  const size_t errorsBefore = diagnostics.items().size();
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    diagnostics.rejectNode(
        root, "",
        "the file must be a map with keys scenario, platelets, box, medium, "
        "interaction, integrator, rest, sedimentation, compression, output, checkpoint, "
        "guards",
        "a scenario file (docs/input-reference.md)");
    return std::nullopt;
  }
  diagnostics.checkKeys(root, "",
                        {"scenario", "platelets", "box", "medium", "interaction", "integrator",
                         "rest", "sedimentation", "compression", "output", "checkpoint", "guards"});

  ScenarioConfig config;
  config.sourceFile = path;
  config.name = std::filesystem::path(path).stem().string();
  readScenario(findKey(root, "scenario"), config, diagnostics);
  readPlatelets(findKey(root, "platelets"), config.platelets, diagnostics);
  readBox(findKey(root, "box"), config.box, diagnostics);
  // After box: a population's seed defaults to box.seed.
  resolvePopulation(findKey(root, "platelets"), config, diagnostics);
  config.medium = readMedium(findKey(root, "medium"), "medium", diagnostics);
  config.interaction = readInteraction(findKey(root, "interaction"), "interaction", diagnostics);
  readIntegrator(findKey(root, "integrator"), config.integrator, diagnostics);
  readRest(findKey(root, "rest"), config.rest, diagnostics);
  readSedimentation(findKey(root, "sedimentation"), config.sedimentation, diagnostics);
  readCompression(findKey(root, "compression"), config.compression, diagnostics);
  readOutput(findKey(root, "output"), config.output, diagnostics);
  readCheckpoint(findKey(root, "checkpoint"), config.checkpoint, diagnostics);
  readGuards(findKey(root, "guards"), config.guards, diagnostics);
  // After platelets: the state is checked against the scenario's templates and count.
  if (diagnostics.items().size() == errorsBefore) {
    readInitialState(findKey(root, "platelets"), findKey(root, "box"), path, config, diagnostics);
  }
  if (diagnostics.items().size() == errorsBefore)
    checkPeriodicWidth(findKey(root, "box"), config, diagnostics);

  if (diagnostics.items().size() != errorsBefore) return std::nullopt;
  return config;
}

std::vector<double> templateWeights(const PlateletsConfig& platelets) {
  std::vector<double> weights;
  if (platelets.templates == "custom")
    for (const TemplateShape& shape : platelets.shapes) weights.push_back(shape.weight);
  return weights;
}

std::vector<geometry::Prism> plateletTemplates(const PlateletsConfig& platelets) {
  if (platelets.templates == "custom") {
    std::vector<geometry::Prism> prisms;
    for (const TemplateShape& shape : platelets.shapes) {
      // Checked when the scenario was read (readTemplateShapes).
      prisms.push_back(geometry::Prism::create(
                           geometry::ConvexPolygon::create(shape.polygon).value(), shape.thickness)
                           .value());
    }
    return prisms;
  }
  geometry::TemplateSpec spec;
  spec.area = platelets.area;
  spec.thickness = platelets.thickness;
  return geometry::paperTemplates(spec);
}

YAML::Node describeScenario(const ScenarioConfig& config) {
  YAML::Node root(YAML::NodeType::Map);

  YAML::Node scenario(YAML::NodeType::Map);
  scenario["name"] = config.name;
  root["scenario"] = scenario;

  const PlateletsConfig& p = config.platelets;
  YAML::Node platelets(YAML::NodeType::Map);
  platelets["count"] = std::to_string(p.count);
  if (p.population) {
    // The distribution, not its draw: reading it back draws bitwise the same shapes.
    platelets["population"] = describePopulation(*p.population);
  } else if (p.templates == "custom") {
    // Every vertex in nm with 17 significant digits: read back to the same double.
    YAML::Node list(YAML::NodeType::Sequence);
    for (const TemplateShape& shape : p.shapes) {
      YAML::Node entry(YAML::NodeType::Map);
      YAML::Node polygon(YAML::NodeType::Sequence);
      for (const Vec2& v : shape.polygon) {
        YAML::Node vertex(YAML::NodeType::Sequence);
        vertex.SetStyle(YAML::EmitterStyle::Flow);
        vertex.push_back(shortest(v.x()));
        vertex.push_back(shortest(v.y()));
        polygon.push_back(vertex);
      }
      polygon.SetStyle(YAML::EmitterStyle::Flow);
      entry["polygon"] = polygon;
      entry["polygon_unit"] = "nm";
      entry["thickness"] = lengthText(shape.thickness);
      entry["weight"] = shortest(shape.weight);
      list.push_back(entry);
    }
    platelets["templates"] = list;
  } else {
    platelets["templates"] = p.templates;
    platelets["area_um2"] =
        exactText(p.area, {{kSquareMicrometre, ""}}, [&](const std::string& text) {
          const Result<double> parsed =
              physics::parseQuantity(text, Dimension::Dimensionless, kSquareMicrometre);
          return parsed.ok() && parsed.value() == p.area;
        });
    platelets["thickness"] = lengthText(p.thickness);
  }
  platelets["buoyant_density"] =
      quantityText(p.buoyantDensity, Dimension::Density, {{units::kKgPerM3, "kg/m^3"}});
  platelets["inertial_density"] =
      quantityText(p.inertialDensity, Dimension::Density, {{units::kKgPerM3, "kg/m^3"}});
  root["platelets"] = platelets;

  const BoxConfig& b = config.box;
  YAML::Node box(YAML::NodeType::Map);
  box["initial_void_ratio"] = shortest(b.initialVoidRatio);
  box["lateral_size"] = b.lateralSize > 0 ? lengthText(b.lateralSize) : std::string(kAuto);
  box["seed"] = std::to_string(b.seed);
  box["min_initial_gap"] = lengthText(b.minInitialGap);
  box["wall_friction"] = shortest(b.wallFriction);
  box["lateral"] = b.periodic ? "periodic" : "walls";
  box["initial_state"] = b.initialState.empty() ? std::string(kNone) : b.initialState;
  root["box"] = box;

  root["medium"] = describeMedium(config.medium);
  root["interaction"] = describeInteraction(config.interaction);

  const IntegratorConfig& i = config.integrator;
  YAML::Node integrator(YAML::NodeType::Map);
  integrator["mode"] = std::string(toString(i.mode));
  integrator["relaxation"] = std::string(toString(i.relaxation));
  integrator["local_damping"] = shortest(i.localDamping);
  integrator["time_step"] =
      i.timeStep > 0 ? quantityText(i.timeStep, Dimension::Time,
                                    {{1.0, "ns"}, {1e3, "us"}, {1e-3, "ps"}, {1e6, "ms"}})
                     : std::string(kAuto);
  integrator["skin"] = lengthText(i.skin);
  integrator["free_step"] = lengthText(i.freeStep);
  integrator["near_step_fraction"] = shortest(i.nearStepFraction);
  integrator["gravity"] =
      quantityText(i.gravity, Dimension::Acceleration,
                   {{units::kMetre / (units::kSecond * units::kSecond), "m/s^2"}});
  integrator["stiffness_safety"] = shortest(i.stiffnessSafety);
  integrator["soft_mode_floor"] = shortest(i.softModeFloor);
  root["integrator"] = integrator;

  const RestConfig& rc = config.rest;
  YAML::Node rest(YAML::NodeType::Map);
  rest["mean_force_ratio"] = shortest(rc.meanForceRatio);
  rest["max_force_ratio"] = shortest(rc.maxForceRatio);
  rest["max_step"] = lengthText(rc.maxStep);
  rest["check_every"] = std::to_string(rc.checkEvery);
  root["rest"] = rest;

  const SedimentationConfig& s = config.sedimentation;
  YAML::Node sedimentation(YAML::NodeType::Map);
  sedimentation["enabled"] = s.enabled;
  sedimentation["max_steps"] = std::to_string(s.maxSteps);
  sedimentation["record_every"] = std::to_string(s.recordEvery);
  root["sedimentation"] = sedimentation;

  const CompressionConfig& c = config.compression;
  YAML::Node compression(YAML::NodeType::Map);
  compression["enabled"] = c.enabled;
  compression["control"] = std::string(toString(c.control));
  YAML::Node levels(YAML::NodeType::Sequence);
  for (const double level : c.levels) levels.push_back(levelText(level));
  compression["levels"] = levels;
  compression["stress_tolerance"] = shortest(c.stressTolerance);
  compression["servo_gain"] = shortest(c.servoGain);
  compression["servo_integral_gain"] = shortest(c.servoIntegralGain);
  compression["max_steps_per_level"] = std::to_string(c.maxStepsPerLevel);
  compression["strain_per_step"] = shortest(c.strainPerStep);
  compression["final_strain"] = shortest(c.finalStrain);
  compression["record_strain"] = shortest(c.recordStrain);
  compression["final_stress"] =
      c.finalStress > 0 ? pressureText(c.finalStress) : std::string(kNone);
  root["compression"] = compression;

  const OutputConfig& o = config.output;
  YAML::Node output(YAML::NodeType::Map);
  output["states"] = o.states;
  output["paraview"] = o.paraview;
  // Seconds (SI), read back as parseQuantity(text) / kSecond.
  output["log_interval"] = exactText(
      o.logInterval, {{1.0, "s"}, {60.0, "min"}, {1e-3, "ms"}}, [&](const std::string& text) {
        const Result<double> parsed = physics::parseQuantity(text, Dimension::Time);
        return parsed.ok() && parsed.value() / units::kSecond == o.logInterval;
      });
  root["output"] = output;

  const CheckpointConfig& k = config.checkpoint;
  YAML::Node checkpoint(YAML::NodeType::Map);
  checkpoint["enabled"] = k.enabled;
  checkpoint["every_steps"] = k.everySteps > 0 ? std::to_string(k.everySteps) : std::string(kNone);
  checkpoint["every_wall_time"] =
      k.everyWallTime > 0 ? wallTimeText(k.everyWallTime) : std::string(kNone);
  root["checkpoint"] = checkpoint;

  const GuardParams& g = config.guards;
  YAML::Node guards(YAML::NodeType::Map);
  guards["enabled"] = g.enabled;
  guards["max_overlap_fraction"] = shortest(g.maxOverlapFraction);
  guards["box_tolerance"] = lengthText(g.boxTolerance);
  root["guards"] = guards;
  return root;
}

}  // namespace claydem::engine
