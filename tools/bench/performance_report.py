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
ENGINE_TARGET_MS = 1.0  # issue 12: one step of the settled 500-platelet assembly, 2 threads
PAIR_STEP_TARGET_US = 2.0  # issue 12: per interacting pair on one thread, the whole step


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
    """The engine-step section: times per step and per pair, memory and stage shares per
    platelet count and thread count, the linearity and serial-fraction (Amdahl) estimates
    and the targets of issue 12; [] without engine rows."""
    cases = {}
    for b in rows:
        n = int(round(b.get("platelets", 0)))
        threads = int(round(b.get("threads", 0)))
        if n > 0 and threads > 0 and "real_time" in b:
            cases[(n, threads)] = b
    if not cases:
        return []
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    nan = float("nan")

    def ms(b):
        return b["real_time"] * scale.get(b.get("time_unit", "ns"), 1e-6)

    sizes = sorted({n for n, _ in cases})
    tiling = ", ".join(f"{round((n / sizes[0]) ** 0.5)}x{round((n / sizes[0]) ** 0.5)}"
                       for n in sizes)
    out = [f"## {title}\n"]
    if description:
        out.append(description + f" Tiled laterally {tiling} for larger N; 30 warm-up "
                   "steps, then every run from the same saved state; columns as in the "
                   "section above.\n")
    else:
        out.append("`bench_engine`: `Simulation::step` on a settled state file (quasi-static, "
                   f"paper Table 1 at 0.16 mol/L), tiled laterally {tiling} for larger "
                   "N; 30 warm-up steps, then every run (each thread count, each repetition) "
                   "restores the state saved after them and times the same fixed number of "
                   "steps per size (`stepsTimed` in tools/bench/engine_bench.cpp). Not pinned: "
                   "the thread count is set per case "
                   "(`omp_set_num_threads`)"
                   + (f", `OMP_WAIT_POLICY={os.environ['CLAYDEM_ENGINE_WAIT_POLICY']}`"
                      if os.environ.get("CLAYDEM_ENGINE_WAIT_POLICY") else "")
                   + ". *ms/step* is the median over repetitions of the mean step; *median "
                   "step* is the median single step of a run (robust against other load). "
                   "*Refit fraction*: steps in which any body's broad-phase box was computed "
                   "again (per body, once it has moved skin/2). *Heap*: what building the "
                   "simulation and its warm-up added to the heap (glibc `mallinfo2`), per "
                   "platelet, its pairs and the broad-phase tree included.\n")
    out.append("| N | threads | median ms/step | median step [ms] | µs per interacting pair "
               "| ns per platelet | interacting pairs | evaluated pairs | candidate pairs "
               "| refit fraction | heap [KiB/platelet] |")
    out.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for (n, threads) in sorted(cases):
        b = cases[(n, threads)]
        out.append(f"| {n} | {threads} | {ms(b):.3g} | {b.get('median_step_ms', nan):.3g} "
                   f"| {b.get('us_per_interacting_pair', nan):.3g} "
                   f"| {b.get('ns_per_platelet', nan):,.0f} "
                   f"| {b.get('interacting_pairs', 0):,.0f} | {b.get('evaluated_pairs', 0):,.0f} "
                   f"| {b.get('candidate_pairs', 0):,.0f} | {b.get('rebuild_fraction', 0):.3f} "
                   f"| {b.get('heap_bytes_per_platelet', nan) / 1024:.2f} |")
    out.append("")
    # Where a step's time goes on one thread (Simulation::stageSeconds): the serial stages
    # are the tree's update with the pair-list merge and the statistics.
    stage_keys = [("boxes_share", "moved bodies, boxes"), ("rebuild_share", "tree and pair list"),
                  ("lists_share", "queries and CSR lists"),
                  ("pairs_share", "pairs"), ("loads_share", "loads"),
                  ("motion_share", "motion"), ("statistics_share", "statistics")]
    one = [n for n in sizes if (n, 1) in cases and "pairs_share" in cases[(n, 1)]]
    if one:
        out.append("Share of a step's wall time per stage, one thread (serial: *tree and pair "
                   "list* and *statistics*; the rest, *queries and CSR lists* included, runs in OpenMP loops); the Amdahl "
                   "estimate S(16) = 1 / (f + (1 - f) / 16) from the serial share f:\n")
        out.append("| N | " + " | ".join(label for _, label in stage_keys)
                   + " | serial share f | S(16) |")
        out.append("|---|" + "---|" * (len(stage_keys) + 2))
        for n in one:
            b = cases[(n, 1)]
            f = b.get("serial_share", nan)
            amdahl = 1.0 / (f + (1.0 - f) / 16.0)
            out.append(f"| {n} | " + " | ".join(f"{100 * b.get(k, nan):.2f} %"
                                                 for k, _ in stage_keys)
                       + f" | {100 * f:.2f} % | {amdahl:.1f}x |")
        out.append("")
    speedups = [f"N = {n}: {ms(cases[(n, 1)]) / ms(cases[(n, 2)]):.2f}x" for n in sizes
                if (n, 1) in cases and (n, 2) in cases]
    if speedups:
        out.append("- 2-thread speed-up (1-thread / 2-thread ms/step): " + ", ".join(speedups) + ".")
    small = sizes[0]
    if len(sizes) > 1:
        for threads in sorted({t for _, t in cases}):
            if (small, threads) not in cases:
                continue
            per_small = ms(cases[(small, threads)]) / small
            ratios = [f"{n}: {ms(cases[(n, threads)]) / n / per_small:.2f}" for n in sizes[1:]
                      if (n, threads) in cases]
            if ratios:
                out.append(f"- Linearity, {threads} thread{'s' if threads > 1 else ''}: cost per "
                           f"platelet per step over that at N = {small} (1.00 is linear; issue "
                           "12: within 1.2): " + ", ".join(ratios) + ".")
    heaps = [cases[(n, t)].get("heap_bytes_per_platelet") for (n, t) in cases
             if cases[(n, t)].get("heap_bytes_per_platelet")]
    if heaps:
        worst = max(heaps) / 1024
        out.append(f"- Memory: at most {worst:.2f} KiB per platelet over these sizes (issue 12: "
                   f"at most 4 KiB): {'meets' if worst <= 4.0 else 'misses'} it.")
    if target and (small, 2) in cases:
        t = ms(cases[(small, 2)])
        verdict = "meets" if t <= ENGINE_TARGET_MS else "misses"
        note = "" if small == 500 else (f" (this run's base state has {small} platelets, not 500: "
                                        "indicative only)")
        out.append(f"- Target: one step of the settled {small}-platelet assembly on 2 threads, "
                   f"median {t:.3g} ms against at most {ENGINE_TARGET_MS:g} ms: {verdict} it"
                   f"{note}.")
        if (small, 1) in cases:
            per_pair = cases[(small, 1)].get("us_per_interacting_pair", nan)
            verdict = "meets" if per_pair <= PAIR_STEP_TARGET_US else "misses"
            out.append(f"- Target: at most {PAIR_STEP_TARGET_US:g} µs per interacting pair on one "
                       f"thread, the whole step included: {per_pair:.3g} µs, {verdict} it.")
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
