// A sweep (issue 11): a base scenario and a grid or list of overrides of any of its keys,
// expanded into one scenario per run. The sweep file (docs/sweeps.md):
//
//   base: ../paper/n0.16.yaml          # the base scenario, relative to this file
//   name: salinity                     # optional; default the file's stem
//   set: {sedimentation.max_steps: 200000}  # optional; overrides for every run
//   grid:                              # every combination; the first key varies slowest
//     medium.concentration: [0.02 mol/L, 0.16 mol/L, 0.64 mol/L]
//     box.seed: [1, 2, 3]
//   runs:                              # optional; each entry combined with every grid point
//     - {name: n300, platelets.count: 300}
//     - {platelets.count: 500}
//   summary: {stresses: [100 kPa, 1 MPa]}   # e at these load levels in summary.csv
//   local: {jobs: 2, threads: 1}            # concurrent runs, OpenMP threads per run
//   slurm: {partition: debug, time: "12:00:00", cpus_per_task: 2, memory: 4G,
//           max_concurrent: 8, options: ["--account=clay"]}
//
// Every expanded scenario is checked as `claydem run` would check it, before anything is
// written; an error names the sweep file's line of the override that caused it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "engine/config/yaml_diagnostics.hpp"

namespace claydem::engine::sweep {

// One key set to one value in one run.
struct Override {
  std::string key;   // dotted scenario key, e.g. "medium.concentration", or a section
  YAML::Node value;  // as written in the sweep file (a scalar, list or map)
  std::string text;  // the value as one line of text, for names and tables
  int line = 0;      // 1-based position of the value in the sweep file
  int column = 0;
  bool common = false;  // from `set:` (every run; not in names or the table)
};

struct SweepRun {
  std::string name;                 // folder name: runs/NAME, inputs/NAME.yaml
  std::vector<Override> overrides;  // `set:` first, then the runs entry, then the grid
  std::string scenarioText;         // the expanded scenario, as written to inputs/NAME.yaml
};

struct SlurmOptions {
  std::string partition;             // empty: the cluster's default
  std::string time;                  // sbatch --time, e.g. "12:00:00"; empty: the default
  int cpusPerTask = 1;               // also the threads of each run
  std::string memory;                // sbatch --mem, e.g. "4G"; empty: the default
  int maxConcurrent = 0;             // the array's %limit; 0: no limit
  std::vector<std::string> options;  // further sbatch options, one per #SBATCH line
};

struct SweepPlan {
  std::string file;                 // the sweep file, as given
  std::string name;                 // sweep name
  std::string basePath;             // the base scenario, absolute
  std::vector<std::string> keys;    // every overridden key, in first-seen order (table columns)
  std::vector<SweepRun> runs;       // in expansion order
  std::vector<double> stressesKPa;  // summary.stresses
  int jobs = 0;                     // local.jobs; 0: cores / threads
  int threads = 1;                  // local.threads
  SlurmOptions slurm;
};

// Reads, expands and checks a sweep file. On failure `diagnostics` (made for `path`) holds
// every problem, each at its line in the sweep file, or in the base scenario for the base's
// own errors (as FILE:LINE in the message), and the result is nullopt.
std::optional<SweepPlan> loadSweepPlan(const std::string& path, Diagnostics& diagnostics);

// A value as one line of text: a scalar as written, a list or map in YAML flow style.
std::string valueText(const YAML::Node& value);

// A file-name-safe fragment of a value: letters, digits, '.', '+' and '-' kept, '/' made '-',
// everything else dropped ("0.16 mol/L" gives "0.16mol-L"); empty if nothing is left.
std::string nameFragment(const std::string& text);

}  // namespace claydem::engine::sweep
