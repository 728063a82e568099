// `claydem sweep` (issue 11, docs/sweeps.md): a base scenario and a grid or list of overrides,
// one run folder per combination, run locally or as a Slurm job array.
//   claydem sweep SWEEP.yaml --out DIR [--jobs N] [--threads N] [--retry-failed] [--dry-run]
//   claydem sweep SWEEP.yaml --out DIR --slurm [--retry-failed] [--dry-run]
//   claydem sweep --status DIR
//   claydem sweep --task DIR RUN [--threads N]
// A finished run (summary.json) is skipped, an interrupted one resumed from its checkpoint, a
// failed one left alone unless --retry-failed. Every call that touches the folder rewrites
// DIR/summary.csv from the run folders.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "engine/output/atomic_file.hpp"
#include "engine/sweep/sweep_folder.hpp"
#include "engine/sweep/sweep_plan.hpp"
#include "engine/sweep/sweep_slurm.hpp"
#include "engine/sweep/sweep_summary.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/sweep_runner.hpp"

namespace claydem::cli {

namespace {

namespace fs = std::filesystem;
namespace sw = engine::sweep;

constexpr const char* kSweepUsage =
    "usage: claydem sweep SWEEP.yaml --out DIR [--jobs N] [--threads N] [--retry-failed]\n"
    "                    [--dry-run]\n"
    "       claydem sweep SWEEP.yaml --out DIR --slurm [--retry-failed] [--dry-run]\n"
    "       claydem sweep --status DIR\n"
    "       claydem sweep --task DIR RUN [--threads N]\n"
    "\n"
    "  Expands the sweep into DIR/inputs/RUN.yaml and runs each into DIR/runs/RUN: locally\n"
    "  with at most --jobs runs at once (default local.jobs, else cores / threads), or as a\n"
    "  Slurm job array (--slurm; options from the sweep's slurm: section). Finished runs are\n"
    "  skipped, interrupted ones resumed, failed ones retried only with --retry-failed.\n"
    "  --status shows each run's state and the Slurm jobs; every form writes DIR/summary.csv.\n"
    "  --dry-run prints the runs (or the job script) and writes nothing.\n"
    "  --task runs one run of a prepared folder (what each Slurm array task does).\n";

struct SweepArgs {
  std::string sweepFile, dir, run;
  int jobs = 0, threads = 0;
  bool slurm = false, status = false, task = false, retryFailed = false, dryRun = false;
};

bool positiveInteger(const std::string& text, int& value) {
  try {
    std::size_t used = 0;
    value = std::stoi(text, &used);
    return used == text.size() && value >= 1;
  } catch (const std::exception&) {
    return false;
  }
}

// Returns false with `status` set on -h or a usage error.
bool parseArgs(const std::vector<std::string>& args, SweepArgs& a, int& status) {
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&](int& target) {
      if (i + 1 >= args.size() || !positiveInteger(args[i + 1], target)) {
        std::fprintf(stderr, "claydem sweep: %s needs a positive integer\n", s.c_str());
        return false;
      }
      ++i;
      return true;
    };
    if (s == "-h" || s == "--help") {
      std::fputs(kSweepUsage, stdout);
      status = kExitOk;
      return false;
    } else if (s == "--out") {
      if (i + 1 >= args.size()) {
        std::fputs("claydem sweep: --out needs a folder\n", stderr);
        status = kExitBadInput;
        return false;
      }
      a.dir = args[++i];
    } else if (s == "--jobs") {
      if (!value(a.jobs)) return status = kExitBadInput, false;
    } else if (s == "--threads") {
      if (!value(a.threads)) return status = kExitBadInput, false;
    } else if (s == "--slurm") {
      a.slurm = true;
    } else if (s == "--status") {
      a.status = true;
    } else if (s == "--task") {
      a.task = true;
    } else if (s == "--retry-failed") {
      a.retryFailed = true;
    } else if (s == "--dry-run") {
      a.dryRun = true;
    } else if (!s.empty() && s[0] == '-') {
      std::fprintf(stderr, "claydem sweep: unknown option '%s'\n\n%s", s.c_str(), kSweepUsage);
      status = kExitBadInput;
      return false;
    } else {
      positional.push_back(s);
    }
  }
  bool ok = true;
  if (a.status) {
    ok = positional.size() == 1 && a.dir.empty() && !a.task && !a.slurm;
    if (ok) a.dir = positional[0];
  } else if (a.task) {
    ok = positional.size() == 2 && a.dir.empty() && !a.slurm;
    if (ok) a.dir = positional[0], a.run = positional[1];
  } else {
    ok = positional.size() == 1 && !a.dir.empty();
    if (ok) a.sweepFile = positional[0];
    if (ok && a.slurm && (a.jobs > 0 || a.threads > 0)) {
      std::fputs(
          "claydem sweep: under --slurm the sweep's slurm.cpus_per_task sets the threads "
          "and Slurm the concurrency; --jobs and --threads are for local runs\n",
          stderr);
      status = kExitBadInput;
      return false;
    }
  }
  if (!ok) {
    std::fputs(kSweepUsage, stderr);
    status = kExitBadInput;
  }
  return ok;
}

// Slurm's view of the sweep's jobs: task id -> state, or nullopt if squeue cannot be asked.
struct SlurmJob {
  std::string id, submitted, script;
  std::vector<std::string> runs;
};

std::vector<SlurmJob> readJobs(const sw::SweepFolder& folder) {
  std::vector<SlurmJob> jobs;
  std::ifstream in(folder.slurmDir() + "/jobs.csv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    SlurmJob job;
    std::string runs;
    if (!std::getline(fields, job.id, ',') || !std::getline(fields, job.submitted, ',') ||
        !std::getline(fields, job.script, ',') || !std::getline(fields, runs))
      continue;
    std::istringstream names(runs);
    std::string name;
    while (names >> name) job.runs.push_back(name);
    jobs.push_back(std::move(job));
  }
  return jobs;
}

std::optional<std::map<std::string, std::string>> queuedTasks(const std::string& sweepName) {
  std::string out, err;
  const int code =
      capture({"squeue", "-h", "-r", "-n", "claydem-" + sweepName, "-o", "%i %T"}, out, err);
  if (code != 0) return std::nullopt;
  return sw::parseSqueue(out);
}

// Runs that this call should run: not finished, not running, failed only if asked.
std::vector<std::string> toRun(const sw::FolderPlan& plan, const sw::SweepFolder& folder,
                               const std::set<std::string>* queued, bool retryFailed,
                               int& skippedFinished, int& skippedFailed, int& skippedRunning) {
  std::vector<std::string> runs;
  for (const sw::PlannedRun& run : plan.runs) {
    const sw::RunStatus s = sw::inspectRun(folder, run.name, queued);
    if (s.state == sw::RunState::Finished) {
      ++skippedFinished;
    } else if (s.state == sw::RunState::Running) {
      ++skippedRunning;
    } else if (s.state == sw::RunState::Failed && !retryFailed) {
      ++skippedFailed;
    } else {
      runs.push_back(run.name);
    }
  }
  return runs;
}

void writeSummary(const sw::FolderPlan& plan, const sw::SweepFolder& folder,
                  const std::set<std::string>* queued, sw::SummaryTable* out = nullptr) {
  sw::SummaryTable table = sw::gatherSummary(plan, folder, queued);
  engine::writeFileAtomically(folder.summary(), sw::toCsv(table));
  if (out) *out = std::move(table);
}

std::set<std::string> taskIds(const std::map<std::string, std::string>& tasks) {
  std::set<std::string> ids;
  for (const auto& [id, state] : tasks) ids.insert(id);
  return ids;
}

// Loads and prepares the folder; returns the plan as the folder holds it.
std::optional<sw::FolderPlan> prepare(const SweepArgs& a, sw::SweepPlan& plan, int& status) {
  engine::Diagnostics diagnostics(a.sweepFile);
  std::optional<sw::SweepPlan> loaded = sw::loadSweepPlan(a.sweepFile, diagnostics);
  if (!loaded) {
    std::fputs(diagnostics.format().c_str(), stderr);
    status = kExitBadInput;
    return std::nullopt;
  }
  plan = std::move(*loaded);
  if (a.dryRun) return sw::FolderPlan{};
  std::ifstream in(a.sweepFile, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const sw::SweepFolder folder{a.dir};
  const std::string refused = sw::preparePlan(plan, folder, text.str());
  if (!refused.empty()) {
    std::fprintf(stderr, "claydem sweep: %s\n", refused.c_str());
    status = kExitBadInput;
    return std::nullopt;
  }
  std::string error;
  std::optional<sw::FolderPlan> folderPlan = sw::readFolderPlan(folder, error);
  if (!folderPlan) {
    std::fprintf(stderr, "claydem sweep: %s\n", error.c_str());
    status = kExitFailure;
  }
  return folderPlan;
}

int dryRun(const sw::SweepPlan& plan, bool slurm) {
  if (slurm) {
    std::vector<std::string> names;
    for (const sw::SweepRun& r : plan.runs) names.push_back(r.name);
    std::fputs(sw::jobScript(plan.name, plan.slurm, "DIR", selfPath(), names).c_str(), stdout);
    return kExitOk;
  }
  std::printf("sweep %s: %zu runs of %s\n", plan.name.c_str(), plan.runs.size(),
              plan.basePath.c_str());
  for (const sw::SweepRun& r : plan.runs) {
    std::printf("  %s:", r.name.c_str());
    for (const sw::Override& o : r.overrides) std::printf(" %s=%s", o.key.c_str(), o.text.c_str());
    std::printf("\n");
  }
  return kExitOk;
}

int sweepLocal(const SweepArgs& a) {
  int status = kExitOk;
  sw::SweepPlan plan;
  const std::optional<sw::FolderPlan> folderPlan = prepare(a, plan, status);
  if (!folderPlan) return status;
  if (a.dryRun) return dryRun(plan, false);
  const sw::SweepFolder folder{a.dir};
  const int threads = a.threads > 0 ? a.threads : plan.threads;
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = a.jobs > 0 ? a.jobs : plan.jobs > 0 ? plan.jobs : std::max(1, cores / threads);
  // Only the runs of this sweep file (the folder may hold runs an earlier version added).
  sw::FolderPlan current = *folderPlan;
  current.runs.clear();
  for (const sw::SweepRun& r : plan.runs)
    if (const sw::PlannedRun* p = folderPlan->find(r.name)) current.runs.push_back(*p);
  int finished = 0, failed = 0, running = 0;
  const std::vector<std::string> runs =
      toRun(current, folder, nullptr, a.retryFailed, finished, failed, running);
  std::string skipped = std::to_string(finished) + " finished";
  if (running > 0) skipped += ", " + std::to_string(running) + " running elsewhere";
  if (failed > 0) skipped += ", " + std::to_string(failed) + " failed (--retry-failed runs them)";
  std::fprintf(
      stderr, "claydem sweep: %s, %zu runs: %s; %zu to run, %d at once, %d thread%s each\n",
      plan.name.c_str(), current.runs.size(), skipped.c_str(), runs.size(),
      std::min<int>(jobs, std::max<int>(1, int(runs.size()))), threads, threads == 1 ? "" : "s");
  installSweepSignalHandlers();
  // summary.csv follows the sweep: rewritten whenever a run ends.
  const int failures =
      runLocally(folder, runs, jobs, threads, [&] { writeSummary(current, folder, nullptr); });
  sw::SummaryTable table;
  try {
    writeSummary(current, folder, nullptr, &table);
  } catch (const engine::OutputError& e) {
    std::fprintf(stderr, "claydem sweep: %s\n", e.what());
    return kExitOutput;
  }
  std::fprintf(stderr,
               "claydem sweep: %d of %zu runs finished, %d failed, %d not finished; summary in "
               "%s\n",
               table.finished, current.runs.size(), table.failed, table.unfinished + table.running,
               folder.summary().c_str());
  if (sweepStopRequested()) return kExitInterrupted;
  return failures > 0 || table.failed > 0 ? kExitFailure : kExitOk;
}

int sweepSlurm(const SweepArgs& a) {
  int status = kExitOk;
  sw::SweepPlan plan;
  const std::optional<sw::FolderPlan> folderPlan = prepare(a, plan, status);
  if (!folderPlan) return status;
  if (a.dryRun) return dryRun(plan, true);
  const sw::SweepFolder folder{fs::absolute(a.dir).lexically_normal().string()};
  const auto queued = queuedTasks(plan.name);
  if (!queued) {
    std::fputs("claydem sweep: squeue failed: is Slurm installed here and SLURM_CONF set?\n",
               stderr);
    return kExitFailure;
  }
  const std::set<std::string> ids = taskIds(*queued);
  sw::FolderPlan current = *folderPlan;
  current.runs.clear();
  for (const sw::SweepRun& r : plan.runs)
    if (const sw::PlannedRun* p = folderPlan->find(r.name)) current.runs.push_back(*p);
  // Runs still queued (submitted, not started) are not submitted again.
  std::set<std::string> queuedRuns;
  for (const SlurmJob& job : readJobs(folder)) {
    for (std::size_t i = 0; i < job.runs.size(); ++i)
      if (ids.count(job.id + "_" + std::to_string(i))) queuedRuns.insert(job.runs[i]);
  }
  int finished = 0, failed = 0, running = 0;
  std::vector<std::string> runs;
  for (const std::string& r :
       toRun(current, folder, &ids, a.retryFailed, finished, failed, running)) {
    if (queuedRuns.count(r)) {
      ++running;
    } else {
      runs.push_back(r);
    }
  }
  if (runs.empty()) {
    std::fprintf(stderr,
                 "claydem sweep: nothing to submit: %d finished, %d queued or running, %d "
                 "failed%s\n",
                 finished, running, failed, failed ? " (--retry-failed submits them again)" : "");
    writeSummary(current, folder, &ids);
    return kExitOk;
  }
  engine::ensureDirectory(folder.slurmDir());
  const std::vector<SlurmJob> before = readJobs(folder);
  const std::string script =
      folder.slurmDir() + "/sweep-" + std::to_string(before.size() + 1) + ".sbatch";
  engine::writeFileAtomically(script,
                              sw::jobScript(plan.name, plan.slurm, folder.dir, selfPath(), runs));
  std::string out, err;
  const int code = capture({"sbatch", "--parsable", script}, out, err);
  if (code != 0) {
    std::fprintf(stderr, "claydem sweep: sbatch %s failed (status %d): %s\n", script.c_str(), code,
                 err.empty() ? out.c_str() : err.c_str());
    return kExitFailure;
  }
  std::string jobId = out.substr(0, out.find_first_of(";\n"));
  std::ostringstream jobs;
  jobs << "job_id,submitted,script,runs\n";
  for (const SlurmJob& j : before) {
    jobs << j.id << ',' << j.submitted << ',' << j.script << ',';
    for (std::size_t i = 0; i < j.runs.size(); ++i) jobs << (i ? " " : "") << j.runs[i];
    jobs << '\n';
  }
  jobs << jobId << ',' << sw::utcNow() << ',' << script << ',';
  for (std::size_t i = 0; i < runs.size(); ++i) jobs << (i ? " " : "") << runs[i];
  jobs << '\n';
  engine::writeFileAtomically(folder.slurmDir() + "/jobs.csv", jobs.str());
  writeSummary(current, folder, &ids);
  std::fprintf(stderr,
               "claydem sweep: submitted job array %s: %zu runs (%d finished, %d queued or "
               "running, %d failed left out); script %s\n"
               "claydem sweep: follow it with: claydem sweep --status %s\n",
               jobId.c_str(), runs.size(), finished, running, failed, script.c_str(),
               a.dir.c_str());
  return kExitOk;
}

// The plan of a prepared sweep folder, or nullopt with the reason printed.
std::optional<sw::FolderPlan> openFolder(const sw::SweepFolder& folder) {
  std::string error;
  std::optional<sw::FolderPlan> plan = sw::readFolderPlan(folder, error);
  if (!plan) std::fprintf(stderr, "claydem sweep: %s\n", error.c_str());
  return plan;
}

int sweepStatus(const SweepArgs& a) {
  const sw::SweepFolder folder{a.dir};
  const std::optional<sw::FolderPlan> plan = openFolder(folder);
  if (!plan) return kExitBadInput;
  const std::vector<SlurmJob> jobs = readJobs(folder);
  std::optional<std::map<std::string, std::string>> queued;
  std::set<std::string> ids;
  if (!jobs.empty()) {
    queued = queuedTasks(plan->name);
    if (queued) ids = taskIds(*queued);
  }
  const std::set<std::string>* slurm = queued ? &ids : nullptr;
  // Run -> its queued Slurm task, for runs submitted and not yet started.
  std::map<std::string, std::string> waiting;
  if (queued) {
    for (const SlurmJob& job : jobs) {
      for (std::size_t i = 0; i < job.runs.size(); ++i) {
        const auto it = queued->find(job.id + "_" + std::to_string(i));
        if (it != queued->end()) waiting[job.runs[i]] = it->first + " " + it->second;
      }
    }
  }
  sw::SummaryTable table;
  try {
    writeSummary(*plan, folder, slurm, &table);
  } catch (const engine::OutputError& e) {
    std::fprintf(stderr, "claydem sweep: %s\n", e.what());
    return kExitOutput;
  }
  std::size_t width = 3;
  for (const sw::PlannedRun& r : plan->runs) width = std::max(width, r.name.size());
  std::printf("sweep %s in %s: %zu runs, %d finished, %d running, %d failed, %d not finished\n",
              plan->name.c_str(), a.dir.c_str(), plan->runs.size(), table.finished, table.running,
              table.failed, table.unfinished);
  std::printf("%-*s  %-11s  %s\n", int(width), "run", "state", "detail");
  // The table's rows are the plan's runs in order: each line is read off its row, not
  // inspected again.
  auto column = [&](std::size_t row, const char* name) {
    for (std::size_t c = 0; c < table.header.size(); ++c)
      if (table.header[c] == name) return table.rows[row][c];
    return std::string();
  };
  for (std::size_t i = 0; i < plan->runs.size(); ++i) {
    const std::string& run = plan->runs[i].name;
    std::string state = column(i, "state");
    std::string detail = column(i, "detail");
    if (state == "finished") {
      detail = "e_sed " + column(i, "e_sedimentation") +
               (column(i, "sedimentation_at_rest") == "1" ? " (at rest)" : " (NOT at rest)") +
               ", levels at rest " + column(i, "levels_converged") + "/" + column(i, "levels") +
               ", " + column(i, "wall_time_s") + " s";
    } else if (state != "running" && waiting.count(run)) {
      state = "queued";
      detail = "Slurm task " + waiting[run];
    }
    std::printf("%-*s  %-11s  %s\n", int(width), run.c_str(), state.c_str(), detail.c_str());
  }
  for (const SlurmJob& job : jobs) {
    int active = 0;
    if (queued) {
      for (std::size_t i = 0; i < job.runs.size(); ++i)
        active += queued->count(job.id + "_" + std::to_string(i)) ? 1 : 0;
    }
    std::printf("slurm job %s (submitted %s, %zu runs): %s\n", job.id.c_str(),
                job.submitted.c_str(), job.runs.size(),
                !queued  ? "squeue failed: Slurm's view unknown"
                : active ? (std::to_string(active) + " tasks queued or running").c_str()
                         : "no task left in the queue");
  }
  std::printf("summary: %s\n", folder.summary().c_str());
  return kExitOk;
}

int sweepTask(const SweepArgs& a) {
  const sw::SweepFolder folder{a.dir};
  const std::optional<sw::FolderPlan> plan = openFolder(folder);
  if (!plan) return kExitBadInput;
  if (plan->find(a.run) == nullptr) {
    std::fprintf(stderr, "claydem sweep: %s has no run '%s' (see %s)\n", a.dir.c_str(),
                 a.run.c_str(), folder.planFile().c_str());
    return kExitBadInput;
  }
  const sw::RunStatus s = sw::inspectRun(folder, a.run, nullptr);
  if (s.state == sw::RunState::Finished) {
    std::fprintf(stderr, "claydem sweep: %s has finished already; nothing to do\n", a.run.c_str());
    return kExitOk;
  }
  if (s.state == sw::RunState::Running && s.host == sw::hostName()) {
    std::fprintf(stderr, "claydem sweep: %s is running (%s); not started twice\n", a.run.c_str(),
                 s.detail.c_str());
    return kExitFailure;
  }
  installSweepSignalHandlers();
  const int threads = a.threads > 0 ? a.threads : 1;
  return runOne(folder, a.run, threads, 0, false);
}

}  // namespace

int sweepCommand(const std::vector<std::string>& args) {
  SweepArgs a;
  int status = kExitOk;
  if (!parseArgs(args, a, status)) return status;
  try {
    if (a.status) return sweepStatus(a);
    if (a.task) return sweepTask(a);
    return a.slurm ? sweepSlurm(a) : sweepLocal(a);
  } catch (const engine::OutputError& e) {
    std::fprintf(stderr, "claydem sweep: %s\n", e.what());
    return kExitOutput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "claydem sweep: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace claydem::cli
