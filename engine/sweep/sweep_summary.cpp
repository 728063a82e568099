#include "engine/sweep/sweep_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "engine/config/yaml_diagnostics.hpp"

namespace claydem::engine::sweep {

namespace {

std::string number(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull() || !n.IsScalar()) return {};
  return n.Scalar();
}

std::string flag(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull() || !n.IsScalar()) return {};
  return n.Scalar() == "true" ? "1" : "0";
}

// The last row of a CSV file as column -> text (sedimentation.csv's final state).
std::vector<std::pair<std::string, std::string>> lastRow(const std::string& path) {
  std::ifstream in(path);
  std::string header, line, last;
  if (!std::getline(in, header)) return {};
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  if (last.empty()) return {};
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream h(header), v(last);
  std::string name, value;
  while (std::getline(h, name, ',')) {
    if (!std::getline(v, value, ',')) value.clear();
    out.emplace_back(name, value);
  }
  return out;
}

std::string column(const std::vector<std::pair<std::string, std::string>>& row,
                   const std::string& name) {
  for (const auto& [k, v] : row)
    if (k == name) return v;
  return {};
}

// summary.json through yaml-cpp (JSON is YAML); an unreadable one gives an empty node, and
// the row then has no numbers.
YAML::Node loadJson(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception&) {
    return YAML::Node();
  }
}

}  // namespace

std::string stressLabel(double kPa) {
  char buffer[32];
  if (kPa >= 1000 && std::fabs(kPa / 1000 - std::round(kPa / 1000)) < 1e-9) {
    std::snprintf(buffer, sizeof buffer, "%gMPa", kPa / 1000);
  } else {
    std::snprintf(buffer, sizeof buffer, "%gkPa", kPa);
  }
  return buffer;
}

SummaryTable gatherSummary(const FolderPlan& plan, const SweepFolder& folder,
                           const std::set<std::string>* queuedSlurmTasks) {
  SummaryTable t;
  t.header = {"run"};
  for (const std::string& k : plan.keys) t.header.push_back(k);
  for (const char* c :
       {"state", "detail", "exit_status", "attempts", "e_sedimentation", "sedimentation_at_rest",
        "sedimentation_steps", "CN_sedimentation", "CN_contact_sedimentation", "IF_sedimentation"})
    t.header.emplace_back(c);
  for (double p : plan.stressesKPa) {
    t.header.push_back("e_" + stressLabel(p));
    t.header.push_back("at_rest_" + stressLabel(p));
  }
  for (const char* c : {"levels", "levels_converged", "Cc", "final_state", "e_final", "CN_final",
                        "IF_final", "final_at_rest", "steps", "wall_time_s", "threads"})
    t.header.emplace_back(c);

  for (const PlannedRun& run : plan.runs) {
    const RunStatus status = inspectRun(folder, run.name, queuedSlurmTasks);
    switch (status.state) {
      case RunState::Finished:
        ++t.finished;
        break;
      case RunState::Failed:
        ++t.failed;
        break;
      case RunState::Running:
        ++t.running;
        break;
      default:
        ++t.unfinished;
    }
    std::vector<std::string> row{run.name};
    for (const std::string& k : plan.keys) {
      std::string value;
      for (const auto& [key, text] : run.values)
        if (key == k) value = text;
      row.push_back(value);
    }
    row.push_back(toString(status.state));
    row.push_back(status.detail);
    row.push_back(status.exitStatus >= 0 ? std::to_string(status.exitStatus) : "");
    row.push_back(std::to_string(status.attempts));
    const YAML::Node s = status.state == RunState::Finished
                             ? loadJson(folder.runDir(run.name) + "/summary.json")
                             : YAML::Node();
    const auto sed = status.state == RunState::Finished
                         ? lastRow(folder.runDir(run.name) + "/sedimentation.csv")
                         : std::vector<std::pair<std::string, std::string>>{};
    row.push_back(number(findKey(s, "e_sedimentation")));
    row.push_back(flag(findKey(s, "sedimentation_at_rest")));
    row.push_back(number(findKey(s, "sedimentation_steps")));
    row.push_back(column(sed, "CN"));
    row.push_back(column(sed, "CN_contact"));
    row.push_back(column(sed, "IF"));
    const YAML::Node levels = findKey(s, "levels");
    for (double p : plan.stressesKPa) {
      std::string e, rest;
      if (levels.IsSequence()) {
        for (const auto& level : levels) {
          const YAML::Node targetNode = findKey(level, "target_kPa");
          const double target =
              targetNode.IsScalar() ? targetNode.as<double>(std::nan("")) : std::nan("");
          if (std::fabs(target - p) <= 0.01 * p) {
            e = number(findKey(level, "e"));
            rest = flag(findKey(level, "converged"));
            break;
          }
        }
      }
      row.push_back(e);
      row.push_back(rest);
    }
    row.push_back(number(findKey(s, "compression_levels")));
    row.push_back(number(findKey(s, "compression_levels_converged")));
    row.push_back(number(findKey(s, "compression_index_Cc")));
    if (levels.IsSequence() && levels.size() > 0) {
      const YAML::Node last = levels[levels.size() - 1];
      row.push_back(number(findKey(last, "target_kPa")) + " kPa");
      row.push_back(number(findKey(last, "e")));
      row.push_back(number(findKey(last, "CN")));
      row.push_back(number(findKey(last, "IF")));
      row.push_back(flag(findKey(last, "converged")));
    } else if (status.state == RunState::Finished) {
      row.push_back("sedimentation");
      row.push_back(number(findKey(s, "e_sedimentation")));
      row.push_back(column(sed, "CN"));
      row.push_back(column(sed, "IF"));
      row.push_back(flag(findKey(s, "sedimentation_at_rest")));
    } else {
      row.insert(row.end(), 5, std::string());
    }
    row.push_back(number(findKey(s, "steps")));
    row.push_back(number(findKey(s, "wall_time_s")));
    row.push_back(number(findKey(s, "threads")));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string toCsv(const SummaryTable& table) {
  std::ostringstream out;
  auto field = [&](const std::string& f) {
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      out << f;
      return;
    }
    out << '"';
    for (const char c : f) out << (c == '"' ? "\"\"" : std::string(1, c));
    out << '"';
  };
  auto line = [&](const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i) out << ',';
      field(fields[i]);
    }
    out << '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
  return out.str();
}

}  // namespace claydem::engine::sweep
