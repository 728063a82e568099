"""Turns Google Benchmark JSON files into docs/PERFORMANCE.md (medians, with the machine)."""
import glob
import json
import os
import platform
import re
import subprocess
import sys
from datetime import date

HEADER = """# Performance

Written by `tools/bench/run-benchmarks.sh` from the Google Benchmark executables in
`tools/bench/`. Times are medians over repetitions, single core (`taskset -c 0`,
`OMP_NUM_THREADS=1`). Machines are shared and noisy: compare medians and ratios, not single runs.

"""


def cpu_model():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                return line.split(":", 1)[1].strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return platform.processor() or "unknown"


# Functions whose inclusive instruction counts are reported per evaluation.
PROFILED = [
    ("whole evaluation (distance + pair)", r"^main$"),
    ("  of which the pair interaction", r"evaluatePairStatic"),
    ("distance, warm-started prism GJK", r"prismClosestPoints\(claydem::geometry::ConvexHull"),
    ("pair frame: facet projection and clipping", r"computePairFrame"),
    ("  of which clipping", r"intersectConvex\(.*SmallPolygon&\)"),
    ("chord pieces of the overlap", r"chordPieces"),
    ("double layer, exact", r"doubleLayerExact"),
    ("double layer, 8 bands", r"doubleLayerBands"),
    ("van der Waals, exact", r"vanDerWaalsExact"),
    ("van der Waals, 8 bands", r"vanDerWaalsBands"),
]


def callgrind_counts(path):
    counts = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^\s*([\d,]+)\s+\([^)]*\)\s+(.*)$", line)
            if not m:
                continue
            value = int(m.group(1).replace(",", ""))
            rest = m.group(2)
            name = rest.split(":", 1)[1] if ":" in rest else rest  # drop the "file:" prefix
            name = name.split(" [")[0]
            for label, pattern in PROFILED:
                if label not in counts and re.search(pattern, name):
                    counts[label] = value
    return counts


def instruction_table(folder):
    rows = []
    for mode in ("exact", "bands"):
        small = os.path.join(folder, f"cg-{mode}-2000.txt")
        large = os.path.join(folder, f"cg-{mode}-4000.txt")
        if not (os.path.exists(small) and os.path.exists(large)):
            return []
        a, b = callgrind_counts(small), callgrind_counts(large)
        for label, _ in PROFILED:
            if label in a and label in b:
                rows.append((mode, label, (b[label] - a[label]) / 2000.0))
    return rows


def main(folder):
    paths = sorted(glob.glob(os.path.join(folder, "*.json")))
    rows = []
    context = None
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        context = context or data.get("context", {})
        for b in data["benchmarks"]:
            if b.get("aggregate_name") != "median":
                continue
            rows.append((b["run_name"], b.get("label", ""), b["real_time"], b["time_unit"],
                         b.get("cpu_time")))
    cores = context.get("num_cpus", "?") if context else "?"
    mhz = context.get("mhz_per_cpu", "?") if context else "?"
    out = [HEADER]
    out.append(f"Machine: {cpu_model()}, {cores} cores at {mhz} MHz, "
               f"{platform.system()} {platform.release()}; measured {date.today().isoformat()}.\n")
    out.append("## Times (Google Benchmark medians)\n")
    out.append("| benchmark | case | median time | unit |")
    out.append("|---|---|---|---|")
    for name, label, t, unit, _ in rows:
        out.append(f"| `{name}` | {label} | {t:.3g} | {unit} |")
    out.append("")
    table = instruction_table(folder)
    if table:
        out.append("## Instructions per pair evaluation (callgrind, repeatable)\n")
        out.append("`bench_pair_profile 3 N {exact,bands}`: the near pair (theta = 3 deg, d_n = 2 nm), "
                   "warm-started distance; counts are inclusive, differenced between N = 2000 and "
                   "N = 4000 so that set-up cancels.\n")
        out.append("| integration | part | instructions |")
        out.append("|---|---|---|")
        for mode, label, value in table:
            if value > 0.5:
                out.append(f"| {mode} | {label} | {value:,.0f} |")
        out.append("")
    notes = os.path.join(os.path.dirname(os.path.abspath(__file__)), "performance-notes.md")
    if os.path.exists(notes):
        with open(notes) as f:
            out.append(f.read())
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
