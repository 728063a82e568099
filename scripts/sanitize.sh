#!/usr/bin/env bash
# The test suite under sanitizers (docs/hardening.md), each in its own build directory:
#   asan  every C++ test (and the Python tests that drive the instrumented CLI) under
#         AddressSanitizer + UndefinedBehaviorSanitizer, built with the default compiler
#         into build-asan/; the first report fails the test (-fno-sanitize-recover=all).
#   tsan  the tests that run the OpenMP force loop (simulation_*, the pair sweep and the
#         1-vs-2-thread determinism test of `claydem run`) under ThreadSanitizer, built with
#         clang and LLVM's libomp into build-tsan/, with OMP_NUM_THREADS=4 on 2 cores so that
#         threads interleave.
# Usage: scripts/sanitize.sh [asan|tsan|all]   (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
what="${1:-all}"
jobs="$(nproc)"

run_asan() {
  local dir="${CLAYDEM_ASAN_BUILD_DIR:-build-asan}"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCLAYDEM_SANITIZE=ON \
    -DCLAYDEM_BUILD_TESTS=ON -DCLAYDEM_BUILD_BENCH=OFF >/dev/null
  cmake --build "$dir" -j "$jobs"
  # detect_leaks: a leak fails the test too. Left out: PlotRun.SyntheticCurve, which only
  # tests the Python plotting script (no C++), and CliRunCompression, a 60000-step physics
  # run that exceeds ctest's 300 s limit under ASan, and CliRunNoAttraction, a 25,750-step
  # centrifuged pile that took 100-230 s under ASan and timed out twice (the second time after
  # the cluster fall's floor bound of 2026-12-25 lengthened its path from 18,550 steps); both
  # run in the normal suite, and the same engine, protocol and output code runs under ASan in
  # the other CliRun*, CliResume*, Checkpoint* and Simulation* tests; and SweepSlurm, which
  # starts a Slurm cluster (the sweep's own code, task mode included, runs under ASan in
  # CliSweep).
  ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1" \
    UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    ctest --test-dir "$dir" --output-on-failure -j "$jobs" -E '^(PlotRun\.|PlotSweep\.|CliRunCompression\.|CliRunNoAttraction\.|SweepSlurm\.)'
}

run_tsan() {
  local dir="${CLAYDEM_TSAN_BUILD_DIR:-build-tsan}"
  local cxx="${CLAYDEM_TSAN_CXX:-clang++-14}"
  cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCLAYDEM_SANITIZE_THREAD=ON -DCLAYDEM_BUILD_TESTS=ON -DCLAYDEM_BUILD_BENCH=OFF >/dev/null
  cmake --build "$dir" -j "$jobs" --target claydem simulation_dynamic_test simulation_rest_test \
    simulation_pair_rest_test cli_run_test cli_pair_test
  # Archer (libarcher.so, shipped with libomp) tells TSan about OpenMP's barriers, tasks and
  # reductions; without it TSan cannot see libomp's synchronisation and reports false races.
  # It lies beside libomp.so in LLVM's lib directory (/usr/lib/llvm-14/lib).
  local archer
  archer="$(dirname "$(readlink -f "$(command -v "$cxx")")")/../lib/libarcher.so"
  [ -f "$archer" ] || { echo "sanitize.sh: libarcher.so not found (libomp-14-dev)" >&2; exit 1; }
  # Suppressions, if a report ever has to be accepted, go in scripts/tsan.supp with a comment
  # per entry (docs/hardening.md); there are none today.
  local tsan_options="halt_on_error=1:exitcode=66:second_deadlock_stack=1"
  [ -f "$root/scripts/tsan.supp" ] && tsan_options+=":suppressions=$root/scripts/tsan.supp"
  OMP_NUM_THREADS=4 OMP_TOOL_LIBRARIES="$archer" ARCHER_OPTIONS="verbose=1" \
    TSAN_OPTIONS="$tsan_options" \
    ctest --test-dir "$dir" --output-on-failure -j "$jobs" \
    -R '^(SimulationDynamic|SimulationRest|SimulationPairRest|CliRun|CliRunInput|CliPair)\.'
}

case "$what" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  *) echo "usage: scripts/sanitize.sh [asan|tsan|all]" >&2; exit 2 ;;
esac
