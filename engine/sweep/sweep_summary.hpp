// The sweep's summary table (DIR/summary.csv, issue 11): one row per planned run with its
// overridden values, its state, and its headline numbers read from the run folder
// (summary.json, and sedimentation.csv for the sediment's C_N and I_F). A number of a state
// that was not at rest is not a result: every such number has its at-rest column beside it,
// and C_c is summary.json's (converged levels only).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "engine/sweep/sweep_folder.hpp"

namespace claydem::engine::sweep {

struct SummaryTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // as text, empty where there is no number
  int finished = 0;
  int failed = 0;
  int running = 0;
  int unfinished = 0;  // pending or interrupted
};

SummaryTable gatherSummary(const FolderPlan& plan, const SweepFolder& folder,
                           const std::set<std::string>* queuedSlurmTasks);

// RFC 4180: fields with a comma, quote or line break are quoted.
std::string toCsv(const SummaryTable& table);

// "100kPa", "1MPa", "562.3kPa": the column suffix for a stress.
std::string stressLabel(double kPa);

}  // namespace claydem::engine::sweep
