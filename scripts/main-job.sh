#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, runs the quick pair sweep and plots it.
# Output: out/quick/pair.csv, out/quick/resolved.yaml and out/quick/pair.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out="${1:-out/quick}"
build/tools/claydem pair scenarios/pairs/quick.yaml --out "$out"
/usr/bin/python3 tools/plot/plot_pairs.py --x theta_deg --y F_dl_N F_vdw_N F_net_N --abs --log \
  --title "Platelets B over C, Table 1 medium (0.16 mol/L)" --group-by gap_nm \
  --output "$out/pair.png" "$out/pair.csv"
echo "main job: wrote $out/pair.csv and $out/pair.png"
