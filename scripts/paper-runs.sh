#!/usr/bin/env bash
# Runs the paper's scenarios (default: all three salinities) and plots them together.
# Usage: scripts/paper-runs.sh [n0.02 n0.16 n0.64]   (needs a build: scripts/build.sh)
# Output: out/paper/<name>/ (run folders) and out/paper/plots/*.png
set -euo pipefail
cd "$(dirname "$0")/.."
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(n0.02 n0.16 n0.64)
dirs=()
for name in "${names[@]}"; do
  build/tools/claydem run "scenarios/paper/$name.yaml" --out "out/paper/$name" --force --threads "${THREADS:-2}"
  dirs+=("out/paper/$name")
done
/usr/bin/python3 tools/plot/plot_run.py "${dirs[@]}" --out out/paper/plots
echo "paper runs: ${dirs[*]}; plots in out/paper/plots"
