// Input of `claydem run` (SPEC 1, 9-12): one key table per section (key_table.hpp), which
// drives the reading with validation, the resolved description written to a run folder and
// the documentation check; the custom parts (the platelets' templates, compression levels, a
// state to start from, the periodic width), and the default compression levels. Every problem
// in the file is collected before giving up; a rejected value leaves the default in place so
// that later checks still run.
//
// The description is exact (exact_text.hpp): loading resolved.yaml gives bitwise the same
// configuration.
#include "engine/config/scenario_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string_view>
#include <utility>

#include "engine/config/config_sections.hpp"
#include "engine/config/key_table.hpp"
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
constexpr long long kMaxLong = std::numeric_limits<long long>::max();
constexpr long long kMaxInt = std::numeric_limits<int>::max();
constexpr double kSquareMicrometre = units::kMicrometre * units::kMicrometre;  // [nm^2]
constexpr double kMetrePerSecondSquared = units::kMetre / (units::kSecond * units::kSecond);

constexpr IntegratorMode kModes[] = {IntegratorMode::QuasiStatic, IntegratorMode::Dynamic};
constexpr Relaxation kRelaxations[] = {Relaxation::Capped, Relaxation::Block, Relaxation::Fire,
                                       Relaxation::DensityScaling};
constexpr CompressionControl kControls[] = {CompressionControl::Stress, CompressionControl::Strain};
constexpr bool kLateralPeriodic[] = {false, true};
constexpr std::string_view kLateralNames[] = {"walls", "periodic"};

// The units of the quantities as resolved.yaml writes them (UnitPreference::FewestDigits).
constexpr UnitChoice kLengthUnits[] = {
    {units::kNanometre, "nm"}, {units::kMicrometre, "um"}, {1e-3, "pm"}};
constexpr UnitChoice kPressureUnits[] = {{1.0, "MPa"}, {1e-3, "kPa"}, {1e-6, "Pa"}};
constexpr UnitChoice kTimeUnits[] = {{1.0, "ns"}, {1e3, "us"}, {1e-3, "ps"}, {1e6, "ms"}};
constexpr UnitChoice kDensityUnits[] = {{units::kKgPerM3, "kg/m^3"}};
constexpr UnitChoice kAccelerationUnits[] = {{kMetrePerSecondSquared, "m/s^2"}};
constexpr UnitChoice kSquareMicrometres[] = {{kSquareMicrometre, ""}};  // area_um2: bare um^2
// Wall-clock durations, stored in SI seconds.
constexpr UnitChoice kLogIntervalUnits[] = {{1.0, "s"}, {60.0, "min"}, {1e-3, "ms"}};
constexpr UnitChoice kWallTimeUnits[] = {{60.0, "min"}, {3600.0, "h"}, {1.0, "s"}, {1e-3, "ms"}};

double secondsFromInternal(double ns) { return ns / units::kSecond; }

constexpr QuantityFormat kNumber{Dimension::Dimensionless, {}};
constexpr QuantityFormat kLength{Dimension::Length, kLengthUnits};
constexpr QuantityFormat kPressure{Dimension::Pressure, kPressureUnits};
constexpr QuantityFormat kDensity{Dimension::Density, kDensityUnits};
constexpr QuantityFormat kArea{Dimension::Dimensionless, kSquareMicrometres,
                               UnitPreference::FewestDigits, kSquareMicrometre};
constexpr QuantityFormat kLogInterval{Dimension::Time, kLogIntervalUnits,
                                      UnitPreference::FewestDigits, 0.0, secondsFromInternal};
constexpr QuantityFormat kWallTime{Dimension::Time, kWallTimeUnits, UnitPreference::FewestDigits,
                                   0.0, secondsFromInternal};

constexpr Keyword kAutoZero{kAuto, 0, true};  // `auto`: an automatic rule, stored as 0
constexpr Keyword kNoneZero{kNone, 0};        // `none`: no limit, stored as 0

// A compression level in kPa (the unit of compression.csv's p_kPa), in MPa if no kPa text
// reads back exactly.
std::string levelText(double mpa) {
  if (std::optional<std::string> kpa = exactTextIn(mpa, {1e-3, "kPa"}, {Dimension::Pressure, {}}))
    return *kpa;
  static constexpr UnitChoice kMegapascal[] = {{1.0, "MPa"}};
  return exactText(mpa, {Dimension::Pressure, kMegapascal});
}

// ---------------------------------------------------------------------------------------
// Custom parts of the sections.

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

// scenario.name: a printable, non-empty name.
void readScenarioName(SectionReader& reader, ScenarioConfig& config) {
  const YAML::Node name = reader.find("name");
  if (!name.IsDefined()) return;
  Diagnostics& diagnostics = reader.diagnostics();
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

// platelets.templates and platelets.population: `paper`, a list of custom shapes, or
// (instead of templates, area_um2 and thickness) a population.
void readTemplates(SectionReader& reader, PlateletsConfig& platelets) {
  const YAML::Node& node = reader.map();
  Diagnostics& diagnostics = reader.diagnostics();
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
}

// The custom shapes, every vertex in nm with 17 significant digits: read back to the same
// double; `paper` for the paper's set; not written for a population (which is).
YAML::Node describeTemplates(const PlateletsConfig& p) {
  if (p.population) return YAML::Node(YAML::NodeType::Undefined);
  if (p.templates != "custom") return YAML::Node(p.templates);
  YAML::Node list(YAML::NodeType::Sequence);
  for (const TemplateShape& shape : p.shapes) {
    YAML::Node entry(YAML::NodeType::Map);
    YAML::Node polygon(YAML::NodeType::Sequence);
    for (const Vec2& v : shape.polygon) {
      YAML::Node vertex(YAML::NodeType::Sequence);
      vertex.SetStyle(YAML::EmitterStyle::Flow);
      vertex.push_back(shortestText(v.x()));
      vertex.push_back(shortestText(v.y()));
      polygon.push_back(vertex);
    }
    polygon.SetStyle(YAML::EmitterStyle::Flow);
    entry["polygon"] = polygon;
    entry["polygon_unit"] = "nm";
    entry["thickness"] = lengthText(shape.thickness);
    entry["weight"] = shortestText(shape.weight);
    list.push_back(entry);
  }
  return list;
}

bool isPaperSet(const PlateletsConfig& p) { return p.templates != "custom"; }

// box.lateral: periodic needs a cell wider than periodicMinimumWidth (engine/assembly): the
// generated box (lateral_size, or automatic) or the state's. Reported at the key.
void checkPeriodicWidth(const YAML::Node& box, const ScenarioConfig& config,
                        const std::optional<Box>& stateBox, Diagnostics& diagnostics) {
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
  if (stateBox) {
    width = std::min(stateBox->size().x(), stateBox->size().y());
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
// the scenario file's folder; the resolved scenario keeps the absolute one. Returns the
// state's box once the state is accepted.
std::optional<Box> readInitialState(const YAML::Node& platelets, const YAML::Node& box,
                                    const std::string& scenarioPath, ScenarioConfig& config,
                                    Diagnostics& diagnostics) {
  const YAML::Node node = findKey(box, "initial_state");
  if (!node.IsDefined() || isWord(node, kNone)) return std::nullopt;
  const std::string key = "box.initial_state";
  const std::string expected =
      "none, or a state file of a run, e.g. \"run/states/sedimentation.csv\"";
  if (!node.IsScalar() || node.Scalar().empty()) {
    diagnostics.rejectNode(node, key, "must be a file name", expected);
    return std::nullopt;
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
    return std::nullopt;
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
      return std::nullopt;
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
      return std::nullopt;
    }
    break;
  }
  // Side walls: a state of a periodic run (box.lateral: periodic) has platelets that cross the
  // cell's sides, which a walled box would start with half inside a wall. Refused when a
  // vertex lies beyond a side wall by more than half its platelet's thickness (the default
  // deep-overlap guard's limit; a walled run's own states are far within it).
  if (!config.box.periodic) {
    const Configuration& c = state.value();
    for (std::size_t k = 0; k < c.size(); ++k) {
      const geometry::Prism& prism = templates[static_cast<std::size_t>(c.templateIds[k])];
      double beyond = 0;
      for (const Vec3& v : prism.vertices()) {
        const Vec3 x = c.pose(k).toWorld(v);
        for (int a = 0; a < 2; ++a)
          beyond = std::max({beyond, c.box.lower[a] - x[a], x[a] - c.box.upper[a]});
      }
      if (beyond > 0.5 * prism.thickness()) {
        std::ostringstream message;
        message << file.string() << ": platelet " << k << " reaches " << beyond
                << " nm beyond a side wall of the state's box, more than half its thickness: a "
                   "state of a periodic run? Give box.lateral: periodic for it";
        diagnostics.add(node, key, message.str(), expected);
        return std::nullopt;
      }
    }
  }
  const int count = static_cast<int>(ids.size());
  const YAML::Node given = findKey(platelets, "count");
  if (given.IsDefined() && config.platelets.count != count) {
    diagnostics.rejectNode(
        given, "platelets.count",
        "must be the " + std::to_string(count) + " platelets of box.initial_state " + file.string(),
        "that count, or no count");
    return std::nullopt;
  }
  config.platelets.count = count;
  config.box.initialState = file.string();
  return state.value().box;
}

// compression.levels given as {from, to, per_decade} [MPa].
struct LevelGrid {
  double from = 1e-3;
  double to = 10.0;
  long long perDecade = 4;
};

const KeyTable<LevelGrid>& levelGridKeys() {
  static const KeyTable<LevelGrid> table = {
      quantityKey<LevelGrid>("from", &LevelGrid::from, kPressure, ranges::kPositive,
                             "the first level"),
      quantityKey<LevelGrid>("to", &LevelGrid::to, kPressure, ranges::kPositive, "the last level"),
      integerKey<LevelGrid>("per_decade", &LevelGrid::perDecade, 1, kMaxPerDecade,
                            "levels per decade"),
  };
  return table;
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
  LevelGrid grid;
  readSection(levelGridKeys(), node, path, grid, diagnostics);
  if (diagnostics.items().size() != errorsBefore) return std::nullopt;
  const auto [from, to, perDecade] = grid;
  if (!(from < to)) {
    const YAML::Node where = findKey(node, "to").IsDefined() ? findKey(node, "to") : node;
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

// ---------------------------------------------------------------------------------------
// The tables, in the order of resolved.yaml.

const KeyTable<ScenarioConfig>& scenarioKeys() {
  static const KeyTable<ScenarioConfig> table = {
      customKey<ScenarioConfig>(
          "name", readScenarioName,
          [](const ScenarioConfig& config) { return YAML::Node(config.name); },
          "a name for the run, a non-empty string")
          .documentedAs("the file's stem"),
  };
  return table;
}

const KeyTable<PlateletsConfig>& plateletsKeys() {
  using P = PlateletsConfig;
  static const KeyTable<P> table = {
      integerKey<P>("count", &P::count, 1, kMaxCount, "N_p, the number of platelets"),
      customKey<P>("templates", readTemplates, describeTemplates,
                   "paper (SPEC 2: 9 octagons), or a list of custom templates")
          .documentedAs("paper"),
      // Read with `templates` (readTemplates).
      customKey<P>(
          "population", nullptr,
          [](const P& p) {
            return p.population ? describePopulation(*p.population)
                                : YAML::Node(YAML::NodeType::Undefined);
          },
          "a size distribution from which the templates are drawn")
          .documentedAs("none"),
      quantityKey<P>("area_um2", &P::area, kArea, ranges::kPositive,
                     "planar area of every paper template, a bare number in um^2")
          .writtenWhen(isPaperSet),
      quantityKey<P>("thickness", &P::thickness, kLength, ranges::kPositive,
                     "platelet thickness t of the paper templates")
          .writtenWhen(isPaperSet),
      quantityKey<P>("buoyant_density", &P::buoyantDensity, kDensity, ranges::kPositive,
                     "density for the weight"),
      quantityKey<P>("inertial_density", &P::inertialDensity, kDensity, ranges::kPositive,
                     "density for the true mass and inertia"),
  };
  return table;
}

const KeyTable<BoxConfig>& boxKeys() {
  using B = BoxConfig;
  static const KeyTable<B> table = {
      quantityKey<B>("initial_void_ratio", &B::initialVoidRatio, kNumber, ranges::kPositive,
                     "void ratio e of the generated cloud"),
      quantityKey<B>("lateral_size", &B::lateralSize, kLength, ranges::kPositive,
                     "side of the square cross-section, or auto", kAutoZero),
      integerKey<B>("seed", &B::seed, 0, kMaxLong, "random generator seed"),
      quantityKey<B>("min_initial_gap", &B::minInitialGap, kLength, ranges::kNonNegative,
                     "smallest solid-solid and solid-wall distance at generation"),
      quantityKey<B>("wall_friction", &B::wallFriction, kNumber, ranges::kNonNegative,
                     "platelet-wall Coulomb friction coefficient"),
      choiceKey<B>("lateral", &B::periodic, kLateralPeriodic, kLateralNames,
                   "walls: four side walls; periodic: x and y periodic"),
      // Read after every section (readInitialState): it is checked against the templates.
      customKey<B>(
          "initial_state", nullptr,
          [](const B& box) {
            return YAML::Node(box.initialState.empty() ? std::string(kNone) : box.initialState);
          },
          "a state file of SPEC 12 to start from, or none")
          .documentedAs("none"),
  };
  return table;
}

const KeyTable<IntegratorConfig>& integratorKeys() {
  using I = IntegratorConfig;
  static const KeyTable<I> table = {
      enumKey<I>("mode", &I::mode, kModes, "quasi_static (relaxation to rest) or dynamic"),
      enumKey<I>("relaxation", &I::relaxation, kRelaxations, "how quasi_static relaxes the bed"),
      quantityKey<I>("local_damping", &I::localDamping, kNumber, ranges::kBelowOne,
                     "alpha of PFC's local non-viscous damping"),
      quantityKey<I>("time_step", &I::timeStep, {Dimension::Time, kTimeUnits}, ranges::kPositive,
                     "the step, or auto", kAutoZero),
      quantityKey<I>("skin", &I::skin, kLength, ranges::kPositive,
                     "broad-phase skin beyond the cut-off"),
      quantityKey<I>("free_step", &I::freeStep, kLength, ranges::kPositive,
                     "largest displacement per step of a body with no neighbour"),
      quantityKey<I>("near_step_fraction", &I::nearStepFraction, kNumber, ranges::kUpToOne,
                     "largest displacement per step of an interacting body, over d_m"),
      quantityKey<I>("gravity", &I::gravity, {Dimension::Acceleration, kAccelerationUnits},
                     ranges::kNonNegative, "acceleration of gravity, along -z"),
      quantityKey<I>("stiffness_safety", &I::stiffnessSafety, kNumber, ranges::kPositive,
                     "s in the scaled mass s k dt^2"),
      quantityKey<I>("soft_mode_floor", &I::softModeFloor, kNumber, ranges::kNonNegative,
                     "block, fire: lightest mode of a body's mass, over its mean stiffness"),
      flagKey<I>("cluster_fall", &I::clusterFall,
                 "move clusters that nothing carries down as rigid bodies"),
  };
  return table;
}

const KeyTable<RestConfig>& restKeys() {
  using R = RestConfig;
  static const KeyTable<R> table = {
      quantityKey<R>("mean_force_ratio", &R::meanForceRatio, kNumber, ranges::kPositive,
                     "sum |F_i| / sum S_i below this"),
      quantityKey<R>("max_force_ratio", &R::maxForceRatio, kNumber, ranges::kPositive,
                     "max_i max(|F_i|, |M_i|/R_b) / mean_i S_i below this"),
      quantityKey<R>("max_step", &R::maxStep, kLength, ranges::kPositive,
                     "no point of any platelet moved more than this in the last step"),
      integerKey<R>("check_every", &R::checkEvery, 1, kMaxInt, "steps between checks"),
  };
  return table;
}

const KeyTable<SedimentationConfig>& sedimentationKeys() {
  using S = SedimentationConfig;
  static const KeyTable<S> table = {
      flagKey<S>("enabled", &S::enabled, "false: no sedimentation step"),
      integerKey<S>("max_steps", &S::maxSteps, 1, kMaxLong,
                    "the stage stops after this many steps"),
      integerKey<S>("record_every", &S::recordEvery, 1, kMaxInt,
                    "steps between rows of sedimentation.csv"),
  };
  return table;
}

const KeyTable<CompressionConfig>& compressionKeys() {
  using C = CompressionConfig;
  static const KeyTable<C> table = {
      flagKey<C>("enabled", &C::enabled, "true or false"),
      enumKey<C>("control", &C::control, kControls, "stress (load steps) or strain"),
      customKey<C>(
          "levels",
          [](SectionReader& reader, C& compression) {
            const YAML::Node levels = reader.find("levels");
            if (!levels.IsDefined()) return;
            if (std::optional<std::vector<double>> read =
                    readLevels(levels, reader.diagnostics())) {
              compression.levels = std::move(*read);
            }
          },
          // Always the list, in kPa.
          [](const C& compression) {
            YAML::Node levels(YAML::NodeType::Sequence);
            for (const double level : compression.levels) levels.push_back(levelText(level));
            return levels;
          },
          "stress control: the target vertical stresses")
          .documentedAs("{from: 1 kPa, to: 10 MPa, per_decade: 4}"),
      quantityKey<C>("stress_tolerance", &C::stressTolerance, kNumber, ranges::kPositive,
                     "equilibrium at a level: |<p_top> - target| / target below this"),
      quantityKey<C>("servo_gain", &C::servoGain, kNumber, ranges::kUpToOne,
                     "fraction of the stress error corrected per step"),
      quantityKey<C>("servo_integral_gain", &C::servoIntegralGain, kNumber, ranges::kUnitInterval,
                     "fraction of the stress error added per step to the follow rate"),
      integerKey<C>("max_steps_per_level", &C::maxStepsPerLevel, 1, kMaxLong,
                    "a level stops after this many steps"),
      quantityKey<C>("strain_per_step", &C::strainPerStep, kNumber, ranges::kOpenUnit,
                     "strain control: top-wall strain increment per step"),
      quantityKey<C>("final_strain", &C::finalStrain, kNumber, ranges::kOpenUnit,
                     "strain control: stop at this vertical strain"),
      quantityKey<C>("record_strain", &C::recordStrain, kNumber, ranges::kPositive,
                     "strain control: record a state every this much strain"),
      quantityKey<C>(
          "final_stress", &C::finalStress, kPressure,
          Range{ranges::kNonNegative.accepts, "must be >= 0 (0 or none: no stress limit)"},
          "strain control: also stop at this vertical stress, or none", kNoneZero),
  };
  return table;
}

const KeyTable<OutputConfig>& outputKeys() {
  using O = OutputConfig;
  static const KeyTable<O> table = {
      flagKey<O>("states", &O::states, "write states/NAME.csv for every recorded state"),
      flagKey<O>("paraview", &O::paraview, "write the ParaView files of the platelets"),
      quantityKey<O>("log_interval", &O::logInterval, kLogInterval, ranges::kPositive,
                     "wall-clock time between progress lines when not on a terminal"),
  };
  return table;
}

const KeyTable<CheckpointConfig>& checkpointKeys() {
  using K = CheckpointConfig;
  static const KeyTable<K> table = {
      flagKey<K>("enabled", &K::enabled, "true or false"),
      integerKey<K>("every_steps", &K::everySteps, 1, kMaxLong,
                    "a periodic checkpoint after this many steps, or none", kNoneZero),
      quantityKey<K>("every_wall_time", &K::everyWallTime, kWallTime, ranges::kPositive,
                     "a periodic checkpoint after this much wall-clock time, or none", kNoneZero),
  };
  return table;
}

const KeyTable<GuardParams>& guardsKeys() {
  using G = GuardParams;
  static const KeyTable<G> table = {
      flagKey<G>("enabled", &G::enabled, "true or false"),
      quantityKey<G>("max_overlap_fraction", &G::maxOverlapFraction, kNumber, ranges::kPositive,
                     "largest overlap, as a fraction of the thinner platelet's thickness"),
      quantityKey<G>("box_tolerance", &G::boxTolerance, kLength, ranges::kNonNegative,
                     "how far a centroid may lie beyond a wall's inner face"),
  };
  return table;
}

// compression: and checkpoint: also take `none` (the stage, or checkpoints, off).
template <class C>
void readSwitchableSection(const KeyTable<C>& table, const YAML::Node& node,
                           const std::string& path, C& config, Diagnostics& diagnostics) {
  if (isWord(node, kNone)) {
    config.enabled = false;
    return;
  }
  if (node.IsDefined() && node.IsScalar()) {
    // The first three keys, "..." if there are more.
    const std::vector<std::string_view> names = keyNames(table);
    const std::size_t shown = std::min<std::size_t>(names.size(), 3);
    diagnostics.rejectNode(node, path, "must be a map of keys or none",
                           "none, or keys " + joinKeyNames(std::span(names).first(shown)) +
                               (names.size() > shown ? ", ..." : ""));
    return;
  }
  readSection(table, node, path, config, diagnostics);
}

// ---------------------------------------------------------------------------------------
// The sections of a scenario file, in order: reading, description and documentation.

struct ScenarioSection {
  std::string_view name;
  // Reads the section `name` of the file's root map.
  void (*read)(const YAML::Node& root, std::string_view name, ScenarioConfig& config,
               Diagnostics& diagnostics);
  YAML::Node (*describe)(const ScenarioConfig& config);
  std::vector<KeyDoc> (*document)();
};

// A section read by its table into the member `Member` of the scenario.
template <class C, const KeyTable<C>& (*Keys)(), C ScenarioConfig::*Member>
struct TableSection {
  static void read(const YAML::Node& root, std::string_view name, ScenarioConfig& config,
                   Diagnostics& diagnostics) {
    readSection(Keys(), findKey(root, name), std::string(name), config.*Member, diagnostics);
  }
  // compression: and checkpoint: also take `none`.
  static void readSwitchable(const YAML::Node& root, std::string_view name, ScenarioConfig& config,
                             Diagnostics& diagnostics) {
    readSwitchableSection(Keys(), findKey(root, name), std::string(name), config.*Member,
                          diagnostics);
  }
  static YAML::Node describe(const ScenarioConfig& config) {
    return describeSection(Keys(), config.*Member);
  }
  static std::vector<KeyDoc> document() { return documentKeys(Keys(), C{}); }
  static constexpr ScenarioSection section(std::string_view name) {
    return {name, read, describe, document};
  }
  static constexpr ScenarioSection switchableSection(std::string_view name) {
    return {name, readSwitchable, describe, document};
  }
};

using Platelets = TableSection<PlateletsConfig, plateletsKeys, &ScenarioConfig::platelets>;
// (Not `Box`: that is the assembly's box, engine/assembly/configuration.hpp.)
using BoxSection = TableSection<BoxConfig, boxKeys, &ScenarioConfig::box>;
using Integrator = TableSection<IntegratorConfig, integratorKeys, &ScenarioConfig::integrator>;
using Rest = TableSection<RestConfig, restKeys, &ScenarioConfig::rest>;
using Sedimentation =
    TableSection<SedimentationConfig, sedimentationKeys, &ScenarioConfig::sedimentation>;
using Compression = TableSection<CompressionConfig, compressionKeys, &ScenarioConfig::compression>;
using Output = TableSection<OutputConfig, outputKeys, &ScenarioConfig::output>;
using Checkpoint = TableSection<CheckpointConfig, checkpointKeys, &ScenarioConfig::checkpoint>;
using Guards = TableSection<GuardParams, guardsKeys, &ScenarioConfig::guards>;

// In the order of reading and of resolved.yaml.
const ScenarioSection kSections[] = {
    {"scenario",
     [](const YAML::Node& root, std::string_view name, ScenarioConfig& config,
        Diagnostics& diagnostics) {
       readSection(scenarioKeys(), findKey(root, name), std::string(name), config, diagnostics);
     },
     [](const ScenarioConfig& config) { return describeSection(scenarioKeys(), config); },
     [] { return documentKeys(scenarioKeys(), ScenarioConfig{}); }},
    Platelets::section("platelets"),
    {"box",
     [](const YAML::Node& root, std::string_view name, ScenarioConfig& config,
        Diagnostics& diagnostics) {
       BoxSection::read(root, name, config, diagnostics);
       // After box: a population's seed defaults to box.seed.
       resolvePopulation(findKey(root, "platelets"), config, diagnostics);
     },
     BoxSection::describe, BoxSection::document},
    {"medium",
     [](const YAML::Node& root, std::string_view name, ScenarioConfig& config,
        Diagnostics& diagnostics) {
       config.medium = readMedium(findKey(root, name), std::string(name), diagnostics);
     },
     [](const ScenarioConfig& config) { return describeMedium(config.medium); },
     [] { return documentKeys(mediumKeys(), physics::MediumParams{}); }},
    {"interaction",
     [](const YAML::Node& root, std::string_view name, ScenarioConfig& config,
        Diagnostics& diagnostics) {
       config.interaction = readInteraction(findKey(root, name), std::string(name), diagnostics);
     },
     [](const ScenarioConfig& config) { return describeInteraction(config.interaction); },
     [] { return documentKeys(interactionKeys(), physics::InteractionParams{}); }},
    Integrator::section("integrator"),
    Rest::section("rest"),
    Sedimentation::section("sedimentation"),
    Compression::switchableSection("compression"),
    Output::section("output"),
    Checkpoint::switchableSection("checkpoint"),
    Guards::section("guards"),
};

std::vector<std::string_view> sectionNames() {
  std::vector<std::string_view> names;
  for (const ScenarioSection& section : kSections) names.push_back(section.name);
  return names;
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
  const std::vector<std::string_view> names = sectionNames();
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    diagnostics.rejectNode(root, "", "the file must be a map with keys " + joinKeyNames(names),
                           "a scenario file (docs/input-reference.md)");
    return std::nullopt;
  }
  diagnostics.checkKeys(root, "", names);

  ScenarioConfig config;
  config.sourceFile = path;
  config.name = std::filesystem::path(path).stem().string();
  for (const ScenarioSection& section : kSections)
    section.read(root, section.name, config, diagnostics);
  // After platelets: the state is checked against the scenario's templates and count.
  std::optional<Box> stateBox;
  if (diagnostics.items().size() == errorsBefore) {
    stateBox = readInitialState(findKey(root, "platelets"), findKey(root, "box"), path, config,
                                diagnostics);
  }
  if (diagnostics.items().size() == errorsBefore)
    checkPeriodicWidth(findKey(root, "box"), config, stateBox, diagnostics);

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
  for (const ScenarioSection& section : kSections)
    root[std::string(section.name)] = section.describe(config);
  return root;
}

std::vector<SectionDoc> scenarioSectionDocs() {
  std::vector<SectionDoc> docs;
  for (const ScenarioSection& section : kSections)
    docs.push_back({std::string(section.name), section.document()});
  docs.push_back(
      {"platelets.population", documentKeys(populationKeys(), geometry::PopulationSpec{})});
  return docs;
}

}  // namespace claydem::engine
