#!/usr/bin/env bash
# Runs every pair scenario under scenarios/pairs/ with `claydem pair`, draws the paper's pair
# figures (tools/plot/figures.json) into docs/figures/*.png and writes the numbers quoted in
# docs/pair-figures.md to DIR/numbers.md (tools/plot/pair_numbers.py).
#
#   scripts/make-pair-figures.sh [--runs DIR] [--no-run] [--only FIGURE ...]
#
#   --runs DIR   where the run folders go (default build/pair-figures); scenario
#                scenarios/pairs/fig4/exact.yaml runs into DIR/fig4/exact/pair.csv
#   --no-run     only redraw the figures from existing runs
#   --only NAME  draw only this figure (repeatable; names in tools/plot/figures.json)
#
# Needs build/tools/claydem (scripts/build.sh) and Debian's /usr/bin/python3 with
# matplotlib (override with CLAYDEM_PLOT_PYTHON, the binary with CLAYDEM_BIN).
set -euo pipefail
cd "$(dirname "$0")/.."

claydem="${CLAYDEM_BIN:-build/tools/claydem}"
python="${CLAYDEM_PLOT_PYTHON:-/usr/bin/python3}"
runs="build/pair-figures"
run=1
only=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --no-run) run=0; shift ;;
    --only) only+=(--only "$2"); shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "make-pair-figures: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

if [[ $run -eq 1 ]]; then
  if [[ ! -x "$claydem" ]]; then
    echo "make-pair-figures: $claydem not found; build it first with scripts/build.sh" >&2
    exit 1
  fi
  count=0
  while IFS= read -r scenario; do
    rel="${scenario#scenarios/pairs/}"
    out="$runs/${rel%.yaml}"
    "$claydem" pair "$scenario" --out "$out" >/dev/null
    count=$((count + 1))
  done < <(find scenarios/pairs -name '*.yaml' | sort)
  echo "make-pair-figures: ran $count scenarios into $runs/"
fi

if ! "$python" -c 'import matplotlib' 2>/dev/null; then
  echo "make-pair-figures: $python has no matplotlib (set CLAYDEM_PLOT_PYTHON)" >&2
  exit 1
fi
"$python" tools/plot/plot_pairs.py --figures tools/plot/figures.json --runs "$runs" \
  --outdir docs/figures "${only[@]}"
"$python" tools/plot/pair_numbers.py --runs "$runs" > "$runs/numbers.md"
echo "make-pair-figures: numbers quoted in docs/pair-figures.md -> $runs/numbers.md"
