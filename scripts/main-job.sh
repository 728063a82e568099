#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, runs the quick scenario
# (scenarios/quickstart.yaml: 150 platelets settle in sea water and are compressed to 1 MPa)
# and plots its compression curve, plus the quick pair sweep.
# Output: out/quick/run/ (run folder of SPEC 12 and e_logp.png, iv_logp.png, e_cn.png,
# e_if.png) and out/quick/pair/ (pair.csv and F_dl.png, F_vdw.png, F_net.png).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out="${1:-out/quick}"
# OpenMP threads wait passively unless the caller says otherwise: with libgomp's default
# spinning, a 2-thread run on 2 cores that also run something else waits for the other
# thread's time slice in every parallel region (docs/PERFORMANCE.md). Measured on
# 2026-12-17: the quick run took 541 s with spinning waits beside a 2-job compile, against
# 72 s alone.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
build/tools/claydem run scenarios/quickstart.yaml --out "$out/run" --force
/usr/bin/python3 tools/plot/plot_run.py "$out/run" --out "$out/run"
build/tools/claydem pair scenarios/pairs/quick.yaml --out "$out/pair"
for column in F_dl_N F_vdw_N F_net_N; do
  /usr/bin/python3 tools/plot/plot_pairs.py "$out/pair/pair.csv" --x theta_deg --y "$column" \
    --group-by gap_nm --abs --yscale log \
    --title "|$column|: platelet B over C, Table 1 medium at 0.16 mol/L" \
    --out "$out/pair/${column%_N}.png"
done
echo "main job: wrote $out/run (compression.csv, summary.json, states, e_logp.png, iv_logp.png, e_cn.png, e_if.png) and $out/pair"
