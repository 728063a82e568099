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
`OMP_NUM_THREADS=1`), except the engine step, which sets its own thread count and is not
pinned. Machines are shared and noisy: compare medians and ratios, not single runs.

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


ENGINE_PREFIX = "BM_EngineStep"
ENGINE_TARGET_MS = 3.0  # issue 3: one step of the settled 500-platelet assembly, 2 threads


def load_benchmarks(path):
    """The medians of a Google Benchmark JSON file (the plain runs if it has no aggregates),
    and its context; ([], {}) for a file that cannot be read."""
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as err:
        sys.stderr.write(f"performance_report: skipping {path}: {err}\n")
        return [], {}
    benchmarks = [b for b in data.get("benchmarks", []) or [] if not b.get("error_occurred")]
    medians = [b for b in benchmarks if b.get("aggregate_name") == "median"]
    if not medians:
        medians = [b for b in benchmarks if b.get("run_type", "iteration") == "iteration"]
    return medians, data.get("context", {}) or {}


def run_name(b):
    return b.get("run_name", b.get("name", "?"))


# Further beds timed by bench_engine (tools/bench/run-benchmarks.sh): the JSON file's stem,
# the section title and what the bed is. Their rows get their own section, without the paper
# bed's 1 ms target.
OTHER_BEDS = {
    "bench_engine_mechanical": (
        "Engine step, mechanical-only octagon bed",
        "`bench_engine` with `CLAYDEM_BENCH_SCENARIO=scenarios/bench/octagon-mechanical.yaml` "
        "and its settled state `scenarios/bench/octagon-mechanical-500.csv`: 500 regular "
        "octagons 0.879 µm across flats and 40 nm thick (custom `platelets.templates`), no "
        "double layer and no van der Waals (`dlvo_scale: 0`), a linear contact (K_n = 600 N/m, "
        "K_s = K_n / 2, Coulomb friction 0.5, no rolling resistance), settled under 1e8 g: "
        "a bed to compare with other DEM codes' polyhedra."),
}


def engine_section(rows, title="Engine step (settled assemblies)", description=None,
                   target=True):
    """Markdown for the bench_engine medians: one row per (N, threads), then the speed-up,
    the linearity ratio and the target; [] without engine rows."""
    cases = {}
    for b in rows:
        n = int(round(b.get("platelets", 0)))
        threads = int(round(b.get("threads", 0)))
        if n > 0 and threads > 0 and "real_time" in b:
            cases[(n, threads)] = b
    if not cases:
        return []
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}

    def ms(b):
        return b["real_time"] * scale.get(b.get("time_unit", "ns"), 1e-6)

    out = [f"## {title}\n"]
    if description:
        out.append(description + " Tiled laterally 1x1, 2x2 and 4x4 for larger N; 30 warm-up "
                   "steps first; columns as in the section above.\n")
    else:
        out.append("`bench_engine`: `Simulation::step` on a settled state file (quasi-static, "
                   "paper Table 1 at 0.16 mol/L), tiled laterally 1x1, 2x2 and 4x4 for larger "
                   "N; 30 warm-up steps first. Not pinned: the thread count is set per case "
                   "(`omp_set_num_threads`)"
                   + (f", `OMP_WAIT_POLICY={os.environ['CLAYDEM_ENGINE_WAIT_POLICY']}`"
                      if os.environ.get("CLAYDEM_ENGINE_WAIT_POLICY") else "")
                   + ". *ms/step* is the median over repetitions of the mean step; *median "
                   "step* is the median single step of a run (robust against other load and "
                   "without the occasional pair-list rebuild).\n")
    out.append("| N | threads | median ms/step | median step [ms] | µs per interacting pair "
               "| ns per platelet | interacting pairs | evaluated pairs | candidate pairs "
               "| rebuild fraction |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for (n, threads) in sorted(cases):
        b = cases[(n, threads)]
        out.append(f"| {n} | {threads} | {ms(b):.3g} | {b.get('median_step_ms', float('nan')):.3g} "
                   f"| {b.get('us_per_interacting_pair', float('nan')):.3g} "
                   f"| {b.get('ns_per_platelet', float('nan')):,.0f} "
                   f"| {b.get('interacting_pairs', 0):,.0f} | {b.get('evaluated_pairs', 0):,.0f} "
                   f"| {b.get('candidate_pairs', 0):,.0f} | {b.get('rebuild_fraction', 0):.3f} |")
    out.append("")
    sizes = sorted({n for n, _ in cases})
    speedups = [f"N = {n}: {ms(cases[(n, 1)]) / ms(cases[(n, 2)]):.2f}x" for n in sizes
                if (n, 1) in cases and (n, 2) in cases]
    if speedups:
        out.append("- 2-thread speed-up (1-thread / 2-thread ms/step): " + ", ".join(speedups) + ".")
    if len(sizes) > 1:
        small, large = sizes[0], sizes[-1]
        ratios = []
        for threads in sorted({t for _, t in cases}):
            if (small, threads) in cases and (large, threads) in cases:
                per_small = ms(cases[(small, threads)]) / small
                per_large = ms(cases[(large, threads)]) / large
                ratios.append(f"{per_large / per_small:.2f} on {threads} "
                              f"thread{'s' if threads > 1 else ''}")
        if ratios:
            out.append(f"- Linearity: cost per platelet per step at N = {large} over N = {small}: "
                       + ", ".join(ratios) + " (1.00 is linear).")
    small = sizes[0]
    if target and (small, 2) in cases:
        t = ms(cases[(small, 2)])
        verdict = "meets" if t <= ENGINE_TARGET_MS else "misses"
        note = "" if small == 500 else (f" (this run's base state has {small} platelets, not 500: "
                                        "indicative only)")
        out.append(f"- Target: one step of the settled {small}-platelet assembly on 2 threads, "
                   f"median {t:.3g} ms against at most {ENGINE_TARGET_MS:g} ms: {verdict} it"
                   f"{note}.")
    out.append("")
    return out


def main(folder):
    paths = sorted(glob.glob(os.path.join(folder, "*.json")))
    rows = []
    engine_rows = []
    context = None
    other_beds = {}
    for path in paths:
        benchmarks, ctx = load_benchmarks(path)
        context = context or ctx
        stem = os.path.splitext(os.path.basename(path))[0]
        if stem in OTHER_BEDS:
            other_beds[stem] = [b for b in benchmarks if run_name(b).startswith(ENGINE_PREFIX)]
            continue
        for b in benchmarks:
            if run_name(b).startswith(ENGINE_PREFIX):
                engine_rows.append(b)
            elif "real_time" in b:
                rows.append((run_name(b), b.get("label", ""), b["real_time"],
                             b.get("time_unit", "ns"), b.get("cpu_time")))
    cores = context.get("num_cpus", "?") if context else "?"
    mhz = context.get("mhz_per_cpu", "?") if context else "?"
    out = [HEADER]
    out.append(f"Machine: {cpu_model()}, {cores} cores at {mhz} MHz, "
               f"{platform.system()} {platform.release()}; measured {date.today().isoformat()}.\n")
    if rows:
        out.append("## Times (Google Benchmark medians)\n")
        out.append("| benchmark | case | median time | unit |")
        out.append("|---|---|---|---|")
        for name, label, t, unit, _ in rows:
            out.append(f"| `{name}` | {label} | {t:.3g} | {unit} |")
        out.append("")
    out.extend(engine_section(engine_rows))
    for stem, (title, description) in OTHER_BEDS.items():
        if stem in other_beds:
            out.extend(engine_section(other_beds[stem], title, description, target=False))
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
    if len(sys.argv) != 2:
        sys.exit("usage: performance_report.py RESULTS_DIR")
    main(sys.argv[1])
