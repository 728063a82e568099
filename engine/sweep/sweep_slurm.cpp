#include "engine/sweep/sweep_slurm.hpp"

#include <cctype>
#include <sstream>

namespace claydem::engine::sweep {

std::string shellWord(const std::string& word) {
  bool safe = !word.empty();
  for (const char c : word) {
    safe = safe && (std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '.' ||
                    c == '_' || c == '-' || c == '+' || c == ':' || c == '=' || c == ',');
  }
  if (safe) return word;
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string jobScript(const std::string& sweepName, const SlurmOptions& options,
                      const std::string& dir, const std::string& claydem,
                      const std::vector<std::string>& runs) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# claydem sweep " << sweepName << ": one array task per unfinished run (docs/sweeps.md).\n"
    << "# Written by `claydem sweep --slurm`; submit again with it (finished runs are left out).\n"
    << "#SBATCH --job-name=claydem-" << sweepName << "\n"
    << "#SBATCH --array=0-" << runs.size() - 1;
  if (options.maxConcurrent > 0) s << "%" << options.maxConcurrent;
  s << "\n#SBATCH --cpus-per-task=" << options.cpusPerTask << "\n"
    << "#SBATCH --output=" << dir << "/slurm/%A_%a.out\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time.empty()) s << "#SBATCH --time=" << options.time << "\n";
  if (!options.memory.empty()) s << "#SBATCH --mem=" << options.memory << "\n";
  for (const std::string& o : options.options) s << "#SBATCH " << o << "\n";
  s << "set -euo pipefail\n"
    << "runs=(";
  for (std::size_t i = 0; i < runs.size(); ++i) s << (i ? " " : "") << shellWord(runs[i]);
  s << ")\n"
    << "exec " << shellWord(claydem) << " sweep --task " << shellWord(dir)
    << " \"${runs[$SLURM_ARRAY_TASK_ID]}\" --threads \"${SLURM_CPUS_PER_TASK:-"
    << options.cpusPerTask << "}\"\n";
  return s.str();
}

std::map<std::string, std::string> parseSqueue(const std::string& text) {
  std::map<std::string, std::string> tasks;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string id, state, extra;
    if (!(words >> id >> state) || (words >> extra)) continue;
    const std::size_t underscore = id.find('_');
    bool ok = underscore != std::string::npos && underscore > 0 && underscore + 1 < id.size();
    for (std::size_t i = 0; ok && i < id.size(); ++i)
      ok = i == underscore || std::isdigit(static_cast<unsigned char>(id[i]));
    if (ok) tasks[id] = state;
  }
  return tasks;
}

}  // namespace claydem::engine::sweep
