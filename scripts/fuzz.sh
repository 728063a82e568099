#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan, coverage) into build-fuzz/ and runs each
# for a bounded time on its seed corpus (docs/hardening.md). Exits non-zero on the first
# crash, leak, hang, sanitizer report or violated invariant; the input is saved as
# build-fuzz/artifacts/TARGET/crash-* (replay: build-fuzz/tools/fuzz/TARGET FILE).
#
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#   SECONDS_PER_TARGET  default $CLAYDEM_FUZZ_SECONDS or 60
#   TARGET              fuzz_scenario_yaml, fuzz_pair_kernels (default: both)
# CLAYDEM_FUZZ_SEED: libFuzzer's random seed (default 1, so a CI failure can be re-run the
# same way; 0: a new seed every run).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds="${1:-${CLAYDEM_FUZZ_SECONDS:-60}}"
shift || true
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(fuzz_scenario_yaml fuzz_pair_kernels)
build_dir="${CLAYDEM_FUZZ_BUILD_DIR:-build-fuzz}"
cxx="${CLAYDEM_FUZZ_CXX:-clang++-14}"

cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCLAYDEM_BUILD_FUZZ=ON -DCLAYDEM_SANITIZE=ON -DCLAYDEM_BUILD_TESTS=OFF \
  -DCLAYDEM_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" -j "$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=1:symbolize=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

for target in "${targets[@]}"; do
  # The working corpus starts from the committed seeds and grows in the build directory;
  # new inputs are never written into the source tree.
  corpus="$build_dir/corpus/$target"
  artifacts="$build_dir/artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  args=()
  case "$target" in
    fuzz_scenario_yaml)
      # Seeds: every scenario and pair file of the repository, and the saved regressions.
      while IFS= read -r -d '' f; do
        cp "$f" "$corpus/seed_$(echo "${f#./}" | tr '/' '_')"
      done < <(find scenarios tests/support -name '*.yaml' -print0)
      seeds=(tests/support/fuzz/yaml)
      args+=(-dict="$root/tools/fuzz/yaml.dict" -max_len=4096)
      ;;
    fuzz_pair_kernels)
      seeds=(tools/fuzz/corpus/pair_kernels tests/support/fuzz/pair_kernels)
      args+=(-max_len=512)
      ;;
    *) echo "fuzz.sh: unknown target $target" >&2; exit 2 ;;
  esac
  existing=()
  for s in "${seeds[@]}"; do [ -d "$s" ] && existing+=("$s"); done
  echo "fuzz.sh: $target for ${seconds} s"
  start=$(date +%s)
  # -timeout: one input taking longer than 10 s is a hang; -rss_limit_mb: a loader that
  # allocates without bound is a bug too.
  "$build_dir/tools/fuzz/$target" "$corpus" "${existing[@]}" "${args[@]}" \
    -seed="${CLAYDEM_FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" 2>"$build_dir/$target.log" || {
    tail -n 60 "$build_dir/$target.log" >&2
    echo "fuzz.sh: $target FAILED; input saved in $artifacts/" >&2
    exit 1
  }
  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|#[0-9]+ +DONE)' \
    "$build_dir/$target.log" || true
  echo "fuzz.sh: $target clean after $(($(date +%s) - start)) s, corpus $(ls "$corpus" | wc -l) inputs"
done
