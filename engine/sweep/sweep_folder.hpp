// The folder of a sweep (docs/sweeps.md) and the state of each of its runs:
//   DIR/plan.yaml          the expanded plan: sweep name, base, keys, stresses, runs and values
//   DIR/sweep.yaml         the sweep file as given (for the record)
//   DIR/inputs/NAME.yaml   each run's scenario (base + overrides)
//   DIR/runs/NAME/         each run's folder, written by `claydem run`
//   DIR/logs/NAME.log      each run's output (appended by every attempt)
//   DIR/tasks/NAME.json    the last attempt: running (host, pid, Slurm job) or exited (status)
//   DIR/summary.csv        one row per run (sweep_summary.hpp)
//   DIR/slurm/             job scripts, jobs.csv and the tasks' Slurm outputs
// Every file is written atomically; a prepared folder can be run, resumed and inspected
// without the sweep file.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/sweep/sweep_plan.hpp"

namespace claydem::engine::sweep {

struct SweepFolder {
  std::string dir;
  std::string planFile() const { return dir + "/plan.yaml"; }
  std::string input(const std::string& run) const { return dir + "/inputs/" + run + ".yaml"; }
  std::string runDir(const std::string& run) const { return dir + "/runs/" + run; }
  std::string log(const std::string& run) const { return dir + "/logs/" + run + ".log"; }
  std::string task(const std::string& run) const { return dir + "/tasks/" + run + ".json"; }
  std::string summary() const { return dir + "/summary.csv"; }
  std::string slurmDir() const { return dir + "/slurm"; }
};

// The plan as a prepared folder holds it.
struct PlannedRun {
  std::string name;
  std::vector<std::pair<std::string, std::string>> values;  // key, value text
};
struct FolderPlan {
  std::string name;
  std::string sweepFile;
  std::string basePath;
  std::vector<std::string> keys;
  std::vector<double> stressesKPa;
  std::vector<PlannedRun> runs;
  const PlannedRun* find(const std::string& run) const;
};

// Writes the plan into `dir`: creates it, or checks that it holds this sweep. Refuses (returns
// the reason; nothing written) a folder that holds something else, or a run whose input
// differs from the one already there (a changed sweep needs a new folder; added runs are
// fine). Throws OutputError when a file cannot be written.
std::string preparePlan(const SweepPlan& plan, const SweepFolder& folder,
                        const std::string& sweepText);

// Reads DIR/plan.yaml; nullopt and `error` set if it is missing or unreadable.
std::optional<FolderPlan> readFolderPlan(const SweepFolder& folder, std::string& error);

enum class RunState { Pending, Running, Interrupted, Failed, Finished };
const char* toString(RunState state);

struct RunStatus {
  RunState state = RunState::Pending;
  int exitStatus = -1;  // of the last attempt that exited, -1 if none
  int attempts = 0;
  std::string host;      // of the last attempt
  std::string slurmJob;  // "JOB_TASK" under Slurm, empty locally
  std::string detail;    // one line for tables: why failed, where running
};

// What the run folder, its checkpoint and its task record say. A record that says running
// is believed when its process is alive on this host, or when its Slurm task is in
// `queuedSlurmTasks` (nullptr: Slurm not asked; such a record is believed).
RunStatus inspectRun(const SweepFolder& folder, const std::string& run,
                     const std::set<std::string>* queuedSlurmTasks);

// The task record of an attempt: written when it starts and when it ends.
struct TaskRecord {
  std::string state;  // "running" or "exited"
  std::string host;
  long long pid = 0;
  std::string slurmJob;
  std::string started;  // UTC, ISO 8601
  std::string ended;
  int attempt = 1;
  bool resumed = false;
  int exitStatus = -1;
  double wallSeconds = 0;
};
std::optional<TaskRecord> readTaskRecord(const std::string& path);
void writeTaskRecord(const std::string& path, const TaskRecord& record);

std::string hostName();
std::string utcNow();

}  // namespace claydem::engine::sweep
