#!/usr/bin/env bash
# SweepSlurm.TinySweepThroughSlurm (issue 11): `claydem sweep --slurm` through a real
# single-node Slurm (scripts/slurm-single-node.sh), end to end:
#   1. a two-run sweep is submitted as one job array; --status follows it from queued to
#      finished; each task recorded its Slurm task id; a second --slurm submits nothing;
#   2. a long run is cancelled mid-way by scancel (SIGTERM, as at a time limit): its run
#      checkpoints, --status says interrupted, a new --slurm resumes it (attempt 2) to the
#      same results as an uninterrupted local run of the same input.
# usage: test_sweep_slurm.sh PATH/TO/claydem SOURCE_DIR
# Exit 0 on success, 1 on failure, 77 (skipped) without root (or passwordless sudo) or Slurm,
# unless CLAYDEM_REQUIRE_SLURM=1 (CI), which makes a missing Slurm a failure.
set -euo pipefail
claydem=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
fail() { echo "FAIL: $*" >&2; exit 1; }

# The daemons need root: as root directly, else through passwordless sudo if there is one.
as_root=()
if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
  as_root=(sudo -n)
fi
set +e
started=$("${as_root[@]}" "$src/scripts/slurm-single-node.sh" start "$work/slurm")
rc=$?
set -e
if [ "$rc" -eq 77 ]; then
  "${as_root[@]}" rm -rf "$work"
  [ "${CLAYDEM_REQUIRE_SLURM:-0}" = 1 ] && fail "Slurm is required here (CLAYDEM_REQUIRE_SLURM=1) but cannot start"
  echo "skipped: no single-node Slurm on this machine (needs root and scripts/install-deps.sh)"
  exit 77
fi
[ "$rc" -eq 0 ] || { "${as_root[@]}" rm -rf "$work"; fail "the single-node Slurm did not start"; }
trap '"${as_root[@]}" "$src/scripts/slurm-single-node.sh" stop "$work/slurm" || true; "${as_root[@]}" rm -rf "$work"' EXIT
eval "$started"
cd "$work"

# wait_for DIR PATTERN [SECONDS]: until `claydem sweep --status DIR` matches PATTERN.
wait_for() {
  local limit=${3:-120}
  for _ in $(seq 1 "$((limit * 2))"); do
    "$claydem" sweep --status "$1" > status.txt
    if grep -Eq "$2" status.txt; then return 0; fi
    sleep 0.5
  done
  cat status.txt >&2
  fail "--status $1 never showed /$2/ within $limit s"
}

base=$src/tests/support/checkpoint/run.yaml
cat > tiny.yaml <<EOF
base: $base
grid: {box.seed: [7, 9]}
runs: [{sedimentation.max_steps: 400}]
summary: {stresses: [10 kPa]}
slurm: {partition: debug, time: "00:10:00", cpus_per_task: 1, max_concurrent: 2}
EOF

# 1. Submit, follow, collect.
"$claydem" sweep tiny.yaml --out tiny --slurm 2> submit.log || { cat submit.log >&2; fail "--slurm"; }
grep -q "submitted job array" submit.log || fail "no job array: $(cat submit.log)"
grep -q "^#SBATCH --array=0-1%2$" tiny/slurm/sweep-1.sbatch || fail "array line: $(cat tiny/slurm/sweep-1.sbatch)"
job=$(tail -n 1 tiny/slurm/jobs.csv | cut -d, -f1)
wait_for tiny "2 finished"
for run in max_steps-400_seed-7 max_steps-400_seed-9; do
  [ -f "tiny/runs/$run/summary.json" ] || fail "$run has no summary.json"
  grep -q "\"slurm_job\": \"${job}_" "tiny/tasks/$run.json" || fail "$run's task record: $(cat "tiny/tasks/$run.json")"
  grep -q "\"exit_status\": 0" "tiny/tasks/$run.json" || fail "$run's exit status"
done
grep -q "finished in" "tiny/slurm/${job}_0.out" || fail "task output: $(cat "tiny/slurm/${job}_0.out")"
[ "$(grep -c ',finished,' tiny/summary.csv)" -eq 2 ] || fail "summary.csv: $(cat tiny/summary.csv)"
"$claydem" sweep tiny.yaml --out tiny --slurm 2> again.log
grep -q "nothing to submit: 2 finished" again.log || fail "second --slurm: $(cat again.log)"

# 2. A long run cancelled mid-way, then resumed through Slurm.
cat > long.yaml <<EOF
base: $base
runs: [{name: long, sedimentation.max_steps: 150000}]
slurm: {cpus_per_task: 1}
EOF
"$claydem" sweep long.yaml --out long --slurm 2> long.log || { cat long.log >&2; fail "--slurm long"; }
job=$(tail -n 1 long/slurm/jobs.csv | cut -d, -f1)
for _ in $(seq 1 240); do
  [ -f long/runs/long/states/sedimentation_00001000.csv ] && break
  sleep 0.5
done
[ -f long/runs/long/states/sedimentation_00001000.csv ] || fail "the long run never started"
scancel "$job"
wait_for long "long +interrupted"
grep -q "\"exit_status\": 130" long/tasks/long.json || fail "cancelled task: $(cat long/tasks/long.json)"
"$claydem" sweep long.yaml --out long --slurm 2> resubmit.log || fail "resubmit: $(cat resubmit.log)"
wait_for long "1 finished" 240
grep -q "\"attempt\": 2, \"resumed\": true" long/tasks/long.json || fail "not resumed: $(cat long/tasks/long.json)"

# The resumed run's results are an uninterrupted run's (wall-clock fields aside).
"$claydem" run long/inputs/long.yaml --out direct --threads 1 --quiet 2> direct.log
for f in sedimentation.csv compression.csv; do
  cut -d, -f1-3,5- "direct/$f" > a.csv; cut -d, -f1-3,5- "long/runs/long/$f" > b.csv
  cmp -s a.csv b.csv || fail "$f differs from an uninterrupted run"
done
grep -v wall_time direct/summary.json > a.json; grep -v wall_time long/runs/long/summary.json > b.json
cmp -s a.json b.json || fail "summary.json differs from an uninterrupted run: $(diff a.json b.json)"
echo "ok: a sweep through Slurm: submitted, followed, cancelled, resumed to the same results"
