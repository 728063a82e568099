#!/usr/bin/env bash
# Runs the benchmark executables and rewrites docs/PERFORMANCE.md with medians and the machine.
# Usage: tools/bench/run-benchmarks.sh [repetitions]   (needs a build with CLAYDEM_BUILD_BENCH=ON)
# Environment: CLAYDEM_BUILD_DIR (build), CLAYDEM_BENCH_STATE (the engine benchmark's settled
# state, scenarios/bench/settled-500.csv; the mechanical octagon bed is always
# scenarios/bench/octagon-mechanical-500.csv), CLAYDEM_ENGINE_REPS (5),
# CLAYDEM_ENGINE_WAIT_POLICY (passive).
set -euo pipefail
cd "$(dirname "$0")/../.."
reps="${1:-9}"
build_dir="${CLAYDEM_BUILD_DIR:-build}"
results=$(mktemp -d)
for bench in bench_pair bench_distance; do
  exe="$build_dir/tools/bench/$bench"
  [ -x "$exe" ] || { echo "missing $exe: build with scripts/build.sh" >&2; exit 1; }
  # One core: the pair kernels are single-threaded; OMP threads pinned to 1.
  OMP_NUM_THREADS=1 taskset -c 0 "$exe" --benchmark_repetitions="$reps" \
    --benchmark_report_aggregates_only=true --benchmark_format=json \
    --benchmark_out="$results/$bench.json" --benchmark_out_format=json >/dev/null
done
# The engine step on settled assemblies (issue 3). Not pinned and no OMP_NUM_THREADS: it runs
# each case on 1 and on 2 threads itself. Fewer repetitions (each case takes ~1 s of steps).
# OpenMP threads wait passively by default here: with spinning waits, a 2-thread step on a
# 2-core machine that also runs something else waits for the other thread's time slice in
# every parallel region (about 16 ms per step measured instead of 0.5 ms); set
# CLAYDEM_ENGINE_WAIT_POLICY=active (or empty for libgomp's default) to measure spinning.
engine_exe="$build_dir/tools/bench/bench_engine"
engine_state="${CLAYDEM_BENCH_STATE:-scenarios/bench/settled-500.csv}"
if [ ! -x "$engine_exe" ]; then
  echo "missing $engine_exe: build with scripts/build.sh" >&2; exit 1
elif [ ! -f "$engine_state" ]; then
  echo "warning: no state file $engine_state: skipping bench_engine" >&2
else
  export CLAYDEM_ENGINE_WAIT_POLICY="${CLAYDEM_ENGINE_WAIT_POLICY-passive}"  # for the report
  env ${CLAYDEM_ENGINE_WAIT_POLICY:+OMP_WAIT_POLICY="$CLAYDEM_ENGINE_WAIT_POLICY"} \
    CLAYDEM_BENCH_STATE="$engine_state" "$engine_exe" \
    --benchmark_repetitions="${CLAYDEM_ENGINE_REPS:-5}" \
    --benchmark_report_aggregates_only=true --benchmark_format=json \
    --benchmark_out="$results/bench_engine.json" --benchmark_out_format=json >/dev/null
  # The mechanical-only bed of octagons (issue 12): the same step on another code's kind of
  # bed, its templates and physics from the scenario that settled it.
  mech_state=scenarios/bench/octagon-mechanical-500.csv
  if [ -f "$mech_state" ]; then
    env ${CLAYDEM_ENGINE_WAIT_POLICY:+OMP_WAIT_POLICY="$CLAYDEM_ENGINE_WAIT_POLICY"} \
      CLAYDEM_BENCH_SCENARIO=scenarios/bench/octagon-mechanical.yaml \
      CLAYDEM_BENCH_STATE="$mech_state" "$engine_exe" --benchmark_filter=BM_EngineStep \
      --benchmark_repetitions="${CLAYDEM_ENGINE_REPS:-5}" \
      --benchmark_report_aggregates_only=true --benchmark_format=json \
      --benchmark_out="$results/bench_engine_mechanical.json" --benchmark_out_format=json \
      >/dev/null
  fi
fi
# Instruction counts per pair evaluation (repeatable on a noisy machine): two callgrind runs
# of the fixed workload, N and 2N evaluations, differenced so that set-up cancels.
if command -v valgrind >/dev/null && command -v callgrind_annotate >/dev/null; then
  for mode in exact bands; do
    for n in 2000 4000; do
      valgrind --tool=callgrind --callgrind-out-file="$results/cg-$mode-$n.out" \
        "$build_dir/tools/bench/bench_pair_profile" 3 "$n" "$mode" >/dev/null 2>&1
      callgrind_annotate --threshold=100 --inclusive=yes "$results/cg-$mode-$n.out" > "$results/cg-$mode-$n.txt" 2>/dev/null
    done
  done
fi
/usr/bin/python3 tools/bench/performance_report.py "$results" > docs/PERFORMANCE.md.tmp
mv docs/PERFORMANCE.md.tmp docs/PERFORMANCE.md
rm -rf "$results"
echo "wrote docs/PERFORMANCE.md"
