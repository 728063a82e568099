#include "engine/sweep/sweep_folder.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/checkpoint/checkpoint.hpp"
#include "engine/output/atomic_file.hpp"

namespace claydem::engine::sweep {

namespace {

namespace fs = std::filesystem;

bool readText(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string planText(const SweepPlan& plan) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "sweep" << YAML::Value << plan.name;
  out << YAML::Key << "file" << YAML::Value << fs::absolute(plan.file).lexically_normal().string();
  out << YAML::Key << "base" << YAML::Value << plan.basePath;
  out << YAML::Key << "keys" << YAML::Value << YAML::Flow << plan.keys;
  out << YAML::Key << "stresses_kPa" << YAML::Value << YAML::Flow << plan.stressesKPa;
  out << YAML::Key << "runs" << YAML::Value << YAML::BeginSeq;
  for (const SweepRun& run : plan.runs) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << run.name;
    out << YAML::Key << "values" << YAML::Value << YAML::BeginMap;
    for (const Override& o : run.overrides)
      if (!o.common) out << YAML::Key << o.key << YAML::Value << YAML::DoubleQuoted << o.text;
    out << YAML::EndMap << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string("# The expanded plan of a claydem sweep (docs/sweeps.md).\n") + out.c_str() +
         "\n";
}

}  // namespace

const PlannedRun* FolderPlan::find(const std::string& run) const {
  for (const PlannedRun& r : runs)
    if (r.name == run) return &r;
  return nullptr;
}

std::string preparePlan(const SweepPlan& plan, const SweepFolder& folder,
                        const std::string& sweepText) {
  std::error_code ec;
  if (fs::exists(folder.dir, ec)) {
    if (!fs::is_directory(folder.dir, ec)) return folder.dir + " exists and is not a folder";
    const bool empty = fs::is_empty(folder.dir, ec);
    if (!empty && !fs::exists(folder.planFile(), ec)) {
      return folder.dir + " is not empty and holds no sweep (no plan.yaml): give a new --out";
    }
  }
  std::string existingName;
  if (fs::exists(folder.planFile(), ec)) {
    std::string error;
    const std::optional<FolderPlan> existing = readFolderPlan(folder, error);
    if (!existing) return error;
    if (existing->name != plan.name)
      return folder.dir + " holds sweep '" + existing->name + "', not '" + plan.name +
             "': give a new --out";
  }
  for (const SweepRun& run : plan.runs) {
    std::string text;
    if (readText(folder.input(run.name), text) && text != run.scenarioText) {
      return folder.input(run.name) + " differs from what " + plan.file + " now gives for run " +
             run.name + ": a changed sweep needs a new --out (or remove that run's input and " +
             "folder to run it again)";
    }
  }
  for (const char* sub : {"inputs", "runs", "logs", "tasks"})
    ensureDirectory(folder.dir + "/" + sub);
  for (const SweepRun& run : plan.runs) {
    std::string text;
    if (!readText(folder.input(run.name), text))
      writeFileAtomically(folder.input(run.name), run.scenarioText);
  }
  writeFileAtomically(folder.dir + "/sweep.yaml", sweepText);
  writeFileAtomically(folder.planFile(), planText(plan));
  return {};
}

std::optional<FolderPlan> readFolderPlan(const SweepFolder& folder, std::string& error) {
  try {
    const YAML::Node root = YAML::LoadFile(folder.planFile());
    FolderPlan plan;
    plan.name = root["sweep"].as<std::string>();
    plan.sweepFile = root["file"].as<std::string>("");
    plan.basePath = root["base"].as<std::string>("");
    for (const auto& k : root["keys"]) plan.keys.push_back(k.as<std::string>());
    for (const auto& p : root["stresses_kPa"]) plan.stressesKPa.push_back(p.as<double>());
    for (const auto& r : root["runs"]) {
      PlannedRun run;
      run.name = r["name"].as<std::string>();
      for (const auto& v : r["values"])
        run.values.emplace_back(v.first.as<std::string>(), v.second.as<std::string>());
      plan.runs.push_back(std::move(run));
    }
    return plan;
  } catch (const YAML::Exception& e) {
    error = folder.planFile() + ": not a sweep plan (" + e.what() + "); is " + folder.dir +
            " a sweep folder?";
    return std::nullopt;
  }
}

const char* toString(RunState state) {
  switch (state) {
    case RunState::Pending:
      return "pending";
    case RunState::Running:
      return "running";
    case RunState::Interrupted:
      return "interrupted";
    case RunState::Failed:
      return "failed";
    case RunState::Finished:
      return "finished";
  }
  return "unknown";
}

RunStatus inspectRun(const SweepFolder& folder, const std::string& run,
                     const std::set<std::string>* queuedSlurmTasks) {
  RunStatus status;
  std::error_code ec;
  const std::string runDir = folder.runDir(run);
  const bool finished = fs::exists(runDir + "/summary.json", ec);
  const bool checkpoint = fs::exists(runDir + "/" + checkpoint::kLatestName, ec) ||
                          fs::exists(runDir + "/" + checkpoint::kPreviousName, ec);
  const std::optional<TaskRecord> record = readTaskRecord(folder.task(run));
  if (record) {
    status.attempts = record->attempt;
    status.host = record->host;
    status.slurmJob = record->slurmJob;
    if (record->state == "exited") status.exitStatus = record->exitStatus;
  }
  if (finished) {
    status.state = RunState::Finished;
    return status;
  }
  if (record && record->state == "running") {
    bool alive = true;
    if (!record->slurmJob.empty() && queuedSlurmTasks != nullptr) {
      alive = queuedSlurmTasks->count(record->slurmJob) > 0;
    } else if (record->host == hostName()) {
      alive =
          record->pid > 0 && (::kill(static_cast<pid_t>(record->pid), 0) == 0 || errno == EPERM);
    }
    if (alive) {
      status.state = RunState::Running;
      status.detail = "on " + record->host +
                      (record->slurmJob.empty() ? ", pid " + std::to_string(record->pid)
                                                : ", Slurm task " + record->slurmJob);
      return status;
    }
    status.detail = "its last attempt ended without an exit status (killed)";
    status.state = checkpoint ? RunState::Interrupted : RunState::Pending;
    return status;
  }
  if (record && record->state == "exited" && record->exitStatus != 0 && record->exitStatus != 130) {
    status.state = RunState::Failed;
    status.detail = "exit " + std::to_string(record->exitStatus) +
                    (record->exitStatus == 3   ? " (a run guard tripped)"
                     : record->exitStatus == 2 ? " (input or run folder refused)"
                     : record->exitStatus == 4 ? " (cannot write the run folder)"
                                               : "") +
                    "; see logs/" + run + ".log";
    return status;
  }
  if (record && record->state == "exited" && record->exitStatus == 0) {
    // claydem run --resume of a checkpoint that says finished does nothing: the summary was
    // removed after the run ended.
    status.state = RunState::Failed;
    status.detail = "exit 0 but no summary.json: remove runs/" + run + " to run it again";
    return status;
  }
  if (checkpoint) {
    status.state = RunState::Interrupted;
    if (status.exitStatus == 130)
      status.detail = "stopped by a signal; resumes from its checkpoint";
    return status;
  }
  status.state = RunState::Pending;
  return status;
}

std::optional<TaskRecord> readTaskRecord(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  try {
    const YAML::Node j = YAML::LoadFile(path);
    TaskRecord r;
    r.state = j["state"].as<std::string>("");
    r.host = j["host"].as<std::string>("");
    r.pid = j["pid"].as<long long>(0);
    r.slurmJob = j["slurm_job"].as<std::string>("");
    r.started = j["started"].as<std::string>("");
    r.ended = j["ended"].as<std::string>("");
    r.attempt = j["attempt"].as<int>(1);
    r.resumed = j["resumed"].as<bool>(false);
    r.exitStatus = j["exit_status"].as<int>(-1);
    r.wallSeconds = j["wall_s"].as<double>(0.0);
    return r;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

void writeTaskRecord(const std::string& path, const TaskRecord& r) {
  std::ostringstream j;
  j << "{\"state\": " << jsonString(r.state) << ", \"host\": " << jsonString(r.host)
    << ", \"pid\": " << r.pid << ", \"slurm_job\": " << jsonString(r.slurmJob)
    << ", \"started\": " << jsonString(r.started) << ", \"ended\": " << jsonString(r.ended)
    << ", \"attempt\": " << r.attempt << ", \"resumed\": " << (r.resumed ? "true" : "false")
    << ", \"exit_status\": " << r.exitStatus << ", \"wall_s\": " << r.wallSeconds << "}\n";
  writeFileAtomically(path, j.str());
}

std::string hostName() {
  char buffer[HOST_NAME_MAX + 1] = {};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

}  // namespace claydem::engine::sweep
