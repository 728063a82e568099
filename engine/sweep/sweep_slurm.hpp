// Slurm for a sweep (issue 11): the job-array script that runs a sweep's unfinished runs, one
// array task per run, and the parsing of `squeue` for `claydem sweep --status`. Each task is
// `claydem sweep --task DIR RUN`: it skips a finished run, resumes an interrupted one from its
// checkpoint and records its attempt in DIR/tasks/RUN.json, exactly as a local sweep does.
// Slurm's time limit sends SIGTERM: the run writes a checkpoint and a resubmission resumes it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/sweep/sweep_plan.hpp"

namespace claydem::engine::sweep {

// The sbatch script for `runs` (names of the plan's runs) of the sweep `sweepName` in the
// absolute folder `dir`, run by the claydem binary at `claydem`.
std::string jobScript(const std::string& sweepName, const SlurmOptions& options,
                      const std::string& dir, const std::string& claydem,
                      const std::vector<std::string>& runs);

// `squeue -h -r -o "%i %T"` output ("123_4 RUNNING" per line) as task -> state; lines that
// are not of that form are ignored.
std::map<std::string, std::string> parseSqueue(const std::string& text);

// A word for a POSIX shell: single-quoted unless it is made only of safe characters.
std::string shellWord(const std::string& word);

}  // namespace claydem::engine::sweep
