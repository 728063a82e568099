#include "engine/sweep/sweep_plan.hpp"

#include <cctype>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "engine/config/scenario_config.hpp"
#include "physics/units.hpp"

namespace claydem::engine::sweep {

namespace {

namespace fs = std::filesystem;

constexpr double kKiloPascal = 1e3 * units::kPascal;  // 1 kPa in internal units (MPa)

// The sections of a scenario file (loadScenarioConfig's top-level keys).
const std::set<std::string> kSections = {"scenario",    "platelets",  "box",        "medium",
                                         "interaction", "integrator", "rest",       "sedimentation",
                                         "compression", "output",     "checkpoint", "guards"};

constexpr const char* kKeyExpected =
    "a dotted scenario key, e.g. medium.concentration or box.seed, or a section "
    "(docs/input-reference.md)";

std::pair<int, int> markOf(const YAML::Node& node) {
  if (!node.IsDefined() || node.Mark().is_null() || node.Mark().line < 0) return {0, 0};
  return {node.Mark().line + 1, node.Mark().column + 1};
}

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '.')) parts.push_back(part);
  if (!key.empty() && key.back() == '.') parts.emplace_back();
  return parts;
}

// A key such as medium.concentration, or a whole section (compression: none): a scenario
// section first. Keys inside the section are checked with the expanded scenario (unknown keys
// named there).
bool checkKey(const YAML::Node& keyNode, const std::string& where, Diagnostics& diagnostics) {
  const std::string key = keyNode.IsScalar() ? keyNode.Scalar() : std::string();
  const std::vector<std::string> parts = splitKey(key);
  bool ok = !parts.empty();
  for (const std::string& p : parts) {
    ok = ok && !p.empty();
    for (const char c : p)
      ok = ok && (std::islower(static_cast<unsigned char>(c)) ||
                  std::isdigit(static_cast<unsigned char>(c)) || c == '_');
  }
  if (!ok) {
    diagnostics.add(keyNode, where, "'" + key + "' is not a scenario key", kKeyExpected);
    return false;
  }
  if (kSections.count(parts.front()) == 0) {
    diagnostics.add(keyNode, where,
                    "'" + key + "': a scenario has no section '" + parts.front() + "'",
                    kKeyExpected);
    return false;
  }
  return true;
}

bool isRunName(const std::string& name) {
  if (name.empty() || name.size() > 100 || name.front() == '.') return false;
  for (const char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      return false;
  }
  return true;
}

Override makeOverride(const std::string& key, const YAML::Node& value) {
  Override o;
  o.key = key;
  o.value = value;
  o.text = valueText(value);
  std::tie(o.line, o.column) = markOf(value);
  return o;
}

// The name part of one override: the key's last part and the value, or the value's position
// in its list where the value gives no name (a list or map, or only symbols).
std::string namePart(const Override& o, int position) {
  const std::string last = splitKey(o.key).back();
  const std::string fragment = o.value.IsScalar() ? nameFragment(o.text) : std::string();
  return last + "-" + (fragment.empty() ? "v" + std::to_string(position + 1) : fragment);
}

// Sets `key` in `root` to a copy of `value`, making the sections it passes through.
bool setKey(YAML::Node root, const Override& o, std::string& error) {
  const std::vector<std::string> parts = splitKey(o.key);
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const YAML::Node existing = findKey(node, parts[i]);
    if (!existing.IsDefined() || existing.IsNull()) {
      node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    } else if (!existing.IsMap()) {
      error = "the base scenario's '" + parts[i] + "' is not a section (a map)";
      return false;
    }
    YAML::Node child = node[parts[i]];
    node.reset(child);
  }
  node[parts.back()] = YAML::Clone(o.value);
  return true;
}

// A relative box.initial_state names a file beside the file it was written in: the base
// scenario, or the sweep file when the sweep sets it. The expanded scenario lives elsewhere
// (DIR/inputs), so it gets the absolute path.
void absoluteInitialState(YAML::Node root, const fs::path& folder) {
  if (!findKey(root, "box").IsMap()) return;
  YAML::Node box = root["box"];
  const YAML::Node state = findKey(box, "initial_state");
  if (!state.IsScalar() || state.Scalar().empty() || state.Scalar() == "none") return;
  fs::path file(state.Scalar());
  if (!file.is_relative()) return;
  std::error_code ec;
  const fs::path absolute = fs::absolute(folder / file, ec);
  box["initial_state"] = (ec ? folder / file : absolute).lexically_normal().string();
}

fs::path absolutePath(const fs::path& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

struct GridAxis {
  std::string key;
  std::vector<YAML::Node> values;
};

struct RunEntry {
  std::string name;  // empty: from the overrides
  YAML::Node node;   // the entry, for its line
  std::vector<Override> overrides;
};

void readGrid(const YAML::Node& grid, std::vector<GridAxis>& axes, Diagnostics& diagnostics) {
  if (!grid.IsDefined() || grid.IsNull()) return;
  if (!grid.IsMap()) {
    diagnostics.add(grid, "grid", "must be a map from keys to lists of values",
                    "e.g. {medium.concentration: [0.02 mol/L, 0.16 mol/L], box.seed: [1, 2]}");
    return;
  }
  std::set<std::string> seen;
  for (const auto& item : grid) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string();
    if (!checkKey(item.first, "grid", diagnostics)) continue;
    if (!seen.insert(key).second) {
      diagnostics.add(item.first, "grid." + key, "is given twice");
      continue;
    }
    if (!item.second.IsSequence() || item.second.size() == 0) {
      diagnostics.add(item.second, "grid." + key, "must be a non-empty list of values",
                      "e.g. [0.02 mol/L, 0.16 mol/L]");
      continue;
    }
    GridAxis axis{key, {}};
    for (const auto& v : item.second) axis.values.push_back(v);
    axes.push_back(std::move(axis));
  }
}

void readRunEntries(const YAML::Node& runs, const std::vector<GridAxis>& axes,
                    std::vector<RunEntry>& entries, Diagnostics& diagnostics) {
  if (!runs.IsDefined() || runs.IsNull()) return;
  const std::string expected = "a list of maps of overrides, e.g. [{platelets.count: 300}]";
  if (!runs.IsSequence() || runs.size() == 0) {
    diagnostics.add(runs, "runs", "must be a non-empty list", expected);
    return;
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const YAML::Node entry = runs[i];
    const std::string path = "runs[" + std::to_string(i) + "]";
    if (!entry.IsMap() || entry.size() == 0) {
      diagnostics.add(entry, path, "must be a non-empty map of overrides", expected);
      continue;
    }
    RunEntry run;
    run.node = entry;
    std::set<std::string> seen;
    for (const auto& item : entry) {
      const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string();
      if (key == "name") {
        if (!item.second.IsScalar() || !isRunName(item.second.Scalar())) {
          diagnostics.add(item.second, path + ".name",
                          "must be a folder name (letters, digits, '.', '_', '-')", "e.g. n300");
        } else {
          run.name = item.second.Scalar();
        }
        continue;
      }
      if (!checkKey(item.first, path, diagnostics)) continue;
      if (!seen.insert(key).second) {
        diagnostics.add(item.first, path + "." + key, "is given twice");
        continue;
      }
      bool inGrid = false;
      for (const GridAxis& a : axes) inGrid = inGrid || a.key == key;
      if (inGrid) {
        diagnostics.add(item.first, path + "." + key,
                        "is also a grid key: give each key in the grid or in runs, not both");
        continue;
      }
      run.overrides.push_back(makeOverride(key, item.second));
    }
    entries.push_back(std::move(run));
  }
}

// `set:`: overrides applied to every run (after the base, before runs and grid), for a study
// that changes the base without editing it. Not part of run names or the summary's columns.
void readCommon(const YAML::Node& set, const std::vector<GridAxis>& axes,
                const std::vector<RunEntry>& entries, std::vector<Override>& common,
                Diagnostics& diagnostics) {
  if (!set.IsDefined() || set.IsNull()) return;
  if (!set.IsMap()) {
    diagnostics.add(set, "set", "must be a map of overrides",
                    "e.g. {sedimentation.max_steps: 200000, compression: none}");
    return;
  }
  std::set<std::string> seen;
  for (const auto& item : set) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string();
    if (!checkKey(item.first, "set", diagnostics)) continue;
    if (!seen.insert(key).second) {
      diagnostics.add(item.first, "set." + key, "is given twice");
      continue;
    }
    bool elsewhere = false;
    for (const GridAxis& a : axes) elsewhere = elsewhere || a.key == key;
    for (const RunEntry& e : entries)
      for (const Override& o : e.overrides) elsewhere = elsewhere || o.key == key;
    if (elsewhere) {
      diagnostics.add(item.first, "set." + key,
                      "is also varied in grid or runs: give it in one place");
      continue;
    }
    Override o = makeOverride(key, item.second);
    o.common = true;
    common.push_back(std::move(o));
  }
}

void readSummary(const YAML::Node& summary, SweepPlan& plan, Diagnostics& diagnostics) {
  if (!diagnostics.checkKeys(summary, "summary", {"stresses"})) return;
  const YAML::Node stresses = findKey(summary, "stresses");
  if (!stresses.IsDefined()) return;
  if (!stresses.IsSequence()) {
    diagnostics.add(stresses, "summary.stresses", "must be a list of pressures",
                    "e.g. [100 kPa, 1 MPa]");
    return;
  }
  for (std::size_t i = 0; i < stresses.size(); ++i) {
    const std::string key = "summary.stresses[" + std::to_string(i) + "]";
    const std::optional<double> p =
        diagnostics.quantityOf(stresses[i], key, physics::Dimension::Pressure);
    if (!p) continue;
    if (!(*p > 0)) {
      diagnostics.rejectNode(stresses[i], key, "must be > 0", "e.g. 100 kPa");
      continue;
    }
    plan.stressesKPa.push_back(*p / kKiloPascal);
  }
}

std::optional<std::string> optionalText(const YAML::Node& map, const char* key,
                                        const std::string& path, Diagnostics& diagnostics) {
  const YAML::Node node = findKey(map, key);
  if (!node.IsDefined() || node.IsNull()) return std::string();
  if (!node.IsScalar() || node.Scalar().empty()) {
    diagnostics.add(node, joinKeyPath(path, key), "must be a non-empty text");
    return std::nullopt;
  }
  return node.Scalar();
}

void readLocal(const YAML::Node& local, SweepPlan& plan, Diagnostics& diagnostics) {
  if (!diagnostics.checkKeys(local, "local", {"jobs", "threads"})) return;
  if (const auto jobs = diagnostics.integer(local, "jobs", "local", 0)) {
    if (*jobs < 0 || *jobs > 4096)
      diagnostics.rejectValue(local, "jobs", "local", "must be between 1 and 4096");
    plan.jobs = static_cast<int>(*jobs);
  }
  if (const auto threads = diagnostics.integer(local, "threads", "local", 1)) {
    if (*threads < 1 || *threads > 4096)
      diagnostics.rejectValue(local, "threads", "local", "must be between 1 and 4096");
    plan.threads = static_cast<int>(*threads);
  }
}

void readSlurm(const YAML::Node& slurm, SlurmOptions& s, Diagnostics& diagnostics) {
  if (!diagnostics.checkKeys(
          slurm, "slurm",
          {"partition", "time", "cpus_per_task", "memory", "max_concurrent", "options"}))
    return;
  if (auto v = optionalText(slurm, "partition", "slurm", diagnostics)) s.partition = *v;
  if (auto v = optionalText(slurm, "time", "slurm", diagnostics)) s.time = *v;
  if (auto v = optionalText(slurm, "memory", "slurm", diagnostics)) s.memory = *v;
  if (const auto cpus = diagnostics.integer(slurm, "cpus_per_task", "slurm", 1)) {
    if (*cpus < 1 || *cpus > 4096)
      diagnostics.rejectValue(slurm, "cpus_per_task", "slurm", "must be between 1 and 4096");
    s.cpusPerTask = static_cast<int>(*cpus);
  }
  if (const auto limit = diagnostics.integer(slurm, "max_concurrent", "slurm", 0)) {
    if (*limit < 0)
      diagnostics.rejectValue(slurm, "max_concurrent", "slurm", "must be >= 0 (0: no limit)");
    s.maxConcurrent = static_cast<int>(*limit);
  }
  const YAML::Node options = findKey(slurm, "options");
  if (options.IsDefined() && !options.IsNull()) {
    if (!options.IsSequence()) {
      diagnostics.add(options, "slurm.options", "must be a list of sbatch options",
                      "e.g. [\"--account=clay\", \"--qos=long\"]");
      return;
    }
    for (std::size_t i = 0; i < options.size(); ++i) {
      const YAML::Node o = options[i];
      const bool ok = o.IsScalar() && o.Scalar().rfind("--", 0) == 0 &&
                      o.Scalar().find('\n') == std::string::npos;
      if (!ok) {
        diagnostics.add(o, "slurm.options[" + std::to_string(i) + "]",
                        "must be one sbatch option starting with --", "e.g. \"--account=clay\"");
        continue;
      }
      s.options.push_back(o.Scalar());
    }
  }
}

// The base scenario's own problems, reported at the sweep's `base` key with the base's lines.
bool checkBase(const YAML::Node& baseKey, const std::string& basePath, YAML::Node& baseRoot,
               Diagnostics& diagnostics) {
  Diagnostics own(basePath);
  const std::optional<YAML::Node> loaded = loadYamlFile(basePath, own);
  if (loaded) {
    baseRoot = *loaded;
    scenarioConfigFromYaml(baseRoot, basePath, own);
  }
  if (own.empty()) return true;
  std::string text = own.format();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  diagnostics.add(baseKey, "base", "the base scenario is not valid:\n" + text);
  return false;
}

std::string headerComment(const SweepPlan& plan, const SweepRun& run) {
  std::ostringstream out;
  out << "# Run " << run.name << " of sweep " << plan.name << " (" << plan.file
      << "), written by claydem sweep:\n# " << plan.basePath << "\n";
  for (const Override& o : run.overrides)
    out << "# with " << o.key << " = " << o.text << (o.common ? " (set: every run)" : "") << "\n";
  return out.str();
}

// Checks one expanded scenario as `claydem run` will; each problem is reported at the sweep
// file's line of the override it concerns. Repeats of one problem across runs are counted.
struct Problem {
  int line, column;
  std::string key, message, expected, firstRun;
  int runs = 0;
};

void checkRun(const SweepRun& run, const std::string& basePath,
              std::map<std::tuple<int, int, std::string, std::string>, Problem>& problems,
              std::vector<std::tuple<int, int, std::string, std::string>>& order) {
  Diagnostics own("inputs/" + run.name + ".yaml");
  try {
    const YAML::Node root = YAML::Load(run.scenarioText);
    scenarioConfigFromYaml(root, basePath, own);
  } catch (const YAML::Exception& e) {
    own.addAtLine(0, 0, "", std::string("the expanded scenario cannot be read back: ") + e.what());
  }
  for (const Diagnostic& d : own.items()) {
    const Override* cause = nullptr;
    for (const Override& o : run.overrides) {
      const std::string& k = d.keyPath;
      const bool matches = k == o.key || k.rfind(o.key + ".", 0) == 0 ||
                           k.rfind(o.key + "[", 0) == 0 || o.key.rfind(k + ".", 0) == 0;
      if (matches && (cause == nullptr || o.key.size() > cause->key.size())) cause = &o;
    }
    const int line = cause ? cause->line : 0;
    const int column = cause ? cause->column : 0;
    const std::string key = cause ? cause->key : std::string();
    const std::string message =
        (cause == nullptr || d.keyPath == cause->key ? std::string() : d.keyPath + ": ") +
        d.message;
    const auto id = std::make_tuple(line, column, key, message);
    auto [it, fresh] =
        problems.try_emplace(id, Problem{line, column, key, message, d.expected, run.name, 0});
    if (fresh) order.push_back(id);
    ++it->second.runs;
  }
}

}  // namespace

std::string valueText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  if (!value.IsDefined() || value.IsNull()) return "null";
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

std::string nameFragment(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-') {
      out += c;
    } else if (c == '/') {
      out += '-';
    }
  }
  return out;
}

std::optional<SweepPlan> loadSweepPlan(const std::string& path, Diagnostics& diagnostics) {
  const std::size_t errorsBefore = diagnostics.items().size();
  const std::optional<YAML::Node> loaded = loadYamlFile(path, diagnostics);
  if (!loaded) return std::nullopt;
  const YAML::Node& root = *loaded;
  if (!root.IsMap()) {
    diagnostics.add(root, "", "a sweep file must be a map with keys base, grid, runs, ...",
                    "a sweep file (docs/sweeps.md)");
    return std::nullopt;
  }
  diagnostics.checkKeys(root, "",
                        {"base", "name", "set", "grid", "runs", "summary", "local", "slurm"});

  SweepPlan plan;
  plan.file = path;
  plan.name = fs::path(path).stem().string();
  const YAML::Node name = findKey(root, "name");
  if (name.IsDefined()) {
    if (!name.IsScalar() || !isRunName(name.Scalar())) {
      diagnostics.add(name, "name", "must be a name of letters, digits, '.', '_', '-'",
                      "e.g. salinity");
    } else {
      plan.name = name.Scalar();
    }
  }
  const YAML::Node base = findKey(root, "base");
  YAML::Node baseRoot;
  bool baseOk = false;
  if (!base.IsDefined()) {
    diagnostics.missing(root, "base", "", "the base scenario file, e.g. ../quickstart.yaml");
  } else if (!base.IsScalar() || base.Scalar().empty()) {
    diagnostics.add(base, "base", "must be a file name", "e.g. ../quickstart.yaml");
  } else {
    fs::path file(base.Scalar());
    if (file.is_relative()) file = fs::path(path).parent_path() / file;
    plan.basePath = absolutePath(file).string();
    baseOk = checkBase(base, plan.basePath, baseRoot, diagnostics);
  }

  std::vector<GridAxis> axes;
  readGrid(findKey(root, "grid"), axes, diagnostics);
  std::vector<RunEntry> entries;
  readRunEntries(findKey(root, "runs"), axes, entries, diagnostics);
  std::vector<Override> common;
  readCommon(findKey(root, "set"), axes, entries, common, diagnostics);
  readSummary(findKey(root, "summary"), plan, diagnostics);
  readLocal(findKey(root, "local"), plan, diagnostics);
  readSlurm(findKey(root, "slurm"), plan.slurm, diagnostics);
  if (diagnostics.items().size() != errorsBefore || !baseOk) return std::nullopt;

  // The table's columns: entry keys, then grid keys, each once.
  for (const RunEntry& e : entries) {
    for (const Override& o : e.overrides) {
      bool known = false;
      for (const std::string& k : plan.keys) known = known || k == o.key;
      if (!known) plan.keys.push_back(o.key);
    }
  }
  for (const GridAxis& a : axes) plan.keys.push_back(a.key);

  if (entries.empty()) entries.push_back(RunEntry{});
  std::size_t points = 1;
  for (const GridAxis& a : axes) points *= a.values.size();
  if (points * entries.size() > 100000) {
    diagnostics.add(root, "",
                    "expands to " + std::to_string(points * entries.size()) +
                        " runs; a sweep holds at most 100000");
    return std::nullopt;
  }
  const fs::path sweepFolder = absolutePath(fs::path(path).parent_path());
  const fs::path baseFolder = fs::path(plan.basePath).parent_path();
  std::map<std::string, int> names;
  for (std::size_t e = 0; e < entries.size(); ++e) {
    for (std::size_t p = 0; p < points; ++p) {
      SweepRun run;
      run.overrides = common;
      std::vector<std::string> parts;
      for (std::size_t i = 0; i < entries[e].overrides.size(); ++i) {
        run.overrides.push_back(entries[e].overrides[i]);
        if (entries[e].name.empty()) parts.push_back(namePart(entries[e].overrides[i], int(e)));
      }
      if (!entries[e].name.empty()) parts.push_back(entries[e].name);
      // Mixed radix: the first grid key varies slowest.
      std::size_t rest = p;
      std::vector<std::size_t> position(axes.size());
      for (std::size_t a = axes.size(); a-- > 0;) {
        position[a] = rest % axes[a].values.size();
        rest /= axes[a].values.size();
      }
      for (std::size_t a = 0; a < axes.size(); ++a) {
        run.overrides.push_back(makeOverride(axes[a].key, axes[a].values[position[a]]));
        parts.push_back(namePart(run.overrides.back(), int(position[a])));
      }
      for (const std::string& part : parts) run.name += (run.name.empty() ? "" : "_") + part;
      if (run.name.empty()) run.name = "base";
      if (run.name.size() > 100)
        run.name = run.name.substr(0, 90) + "-" + std::to_string(plan.runs.size());

      YAML::Node tree = YAML::Clone(baseRoot);
      bool namesItself = false;
      bool setsState = false;
      for (const Override& o : run.overrides) {
        std::string error;
        if (!setKey(tree, o, error)) diagnostics.addAtLine(o.line, o.column, o.key, error);
        namesItself = namesItself || o.key == "scenario.name";
        setsState = setsState || o.key == "box.initial_state";
      }
      if (!namesItself) tree["scenario"]["name"] = run.name;
      absoluteInitialState(tree, setsState ? sweepFolder : baseFolder);
      YAML::Emitter out;
      out << tree;
      run.scenarioText = headerComment(plan, run) + out.c_str() + "\n";
      if (!names.emplace(run.name, int(plan.runs.size())).second) {
        const auto [line, column] = markOf(entries[e].node.IsDefined() ? entries[e].node : root);
        diagnostics.addAtLine(
            line, column, "runs",
            "two runs are both named '" + run.name + "': give the runs entries distinct names");
      }
      plan.runs.push_back(std::move(run));
    }
  }
  if (diagnostics.items().size() != errorsBefore) return std::nullopt;

  std::map<std::tuple<int, int, std::string, std::string>, Problem> problems;
  std::vector<std::tuple<int, int, std::string, std::string>> order;
  for (const SweepRun& run : plan.runs) checkRun(run, plan.basePath, problems, order);
  for (const auto& id : order) {
    const Problem& p = problems.at(id);
    std::string where = "in run " + p.firstRun;
    if (p.runs > 1) where += " and " + std::to_string(p.runs - 1) + " more";
    diagnostics.addAtLine(p.line, p.column, p.key, p.message + " (" + where + ")", p.expected);
  }
  if (diagnostics.items().size() != errorsBefore) return std::nullopt;
  return plan;
}

}  // namespace claydem::engine::sweep
