#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, runs the quick pair sweep and plots it.
# Output: out/quick/pair.csv, resolved.yaml and one PNG per force (F_dl, F_vdw, F_net).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out="${1:-out/quick}"
build/tools/claydem pair scenarios/pairs/quick.yaml --out "$out"
for column in F_dl_N F_vdw_N F_net_N; do
  /usr/bin/python3 tools/plot/plot_pairs.py "$out/pair.csv" --x theta_deg --y "$column" \
    --group-by gap_nm --abs --yscale log \
    --title "|$column|: platelet B over C, Table 1 medium at 0.16 mol/L" \
    --out "$out/${column%_N}.png"
done
echo "main job: wrote $out/pair.csv and $out/F_dl.png, F_vdw.png, F_net.png"
