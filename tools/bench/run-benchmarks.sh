#!/usr/bin/env bash
# Runs the benchmark executables and rewrites docs/PERFORMANCE.md with medians and the machine.
# Usage: tools/bench/run-benchmarks.sh [repetitions]   (needs a build with CLAYDEM_BUILD_BENCH=ON)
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
