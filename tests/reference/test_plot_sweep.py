#!/usr/bin/python3
"""Tests of tools/plot/plot_sweep.py on a synthetic sweep folder.

usage: /usr/bin/python3 test_plot_sweep.py [PATH/TO/plot_sweep.py]

Builds a sweep folder by hand (plan.yaml, summary.csv, runs/RUN/compression.csv) with two
salinities x two seeds, one run not finished and one level not at rest, and checks: the
grouping (by seed-less name and by --group-by), the seed mean (exact, only at levels every
seed reached, at rest only where every seed was), that every figure is written as PNG and
PDF, that the unfinished run is left out and named, and that a folder that is not a sweep or
an unknown --group-by key exits 2. Exit status 0 on success, 1 on failure.
"""
import csv
import os
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "tools", "plot",
                                                             "plot_sweep.py")
sys.path.insert(0, os.path.dirname(os.path.abspath(SCRIPT)))
import plot_sweep  # noqa: E402

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


# (run, concentration, seed, state, levels [(target kPa, e, converged)])
RUNS = [
    ("concentration-0.02mol-L_seed-1", "0.02 mol/L", "1", "finished",
     [(10, 8.0, 1), (100, 6.0, 1), (1000, 4.0, 1)]),
    ("concentration-0.02mol-L_seed-2", "0.02 mol/L", "2", "finished",
     [(10, 9.0, 1), (100, 7.0, 0)]),
    ("concentration-0.64mol-L_seed-1", "0.64 mol/L", "1", "finished",
     [(10, 12.0, 1), (100, 10.0, 1)]),
    ("concentration-0.64mol-L_seed-2", "0.64 mol/L", "2", "interrupted", []),
]


def build(folder):
    with open(os.path.join(folder, "plan.yaml"), "w") as handle:
        handle.write("sweep: test\nkeys: [medium.concentration, box.seed]\nstresses_kPa: [100]\n"
                     "runs:\n")
        for name, n, seed, _, _ in RUNS:
            handle.write(f"  - name: {name}\n    values:\n      medium.concentration: \"{n}\"\n"
                         f"      box.seed: \"{seed}\"\n")
    with open(os.path.join(folder, "summary.csv"), "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["run", "medium.concentration", "box.seed", "state", "e_sedimentation",
                         "sedimentation_at_rest", "CN_sedimentation",
                         "CN_contact_sedimentation"])
        for name, n, seed, state, levels in RUNS:
            writer.writerow([name, n, seed, state, "15.5" if levels else "",
                             "1" if name.endswith("seed-1") else "0", "2.5", "1.2"])
    for name, _, _, state, levels in RUNS:
        run = os.path.join(folder, "runs", name)
        os.makedirs(run)
        if state != "finished":
            continue
        with open(os.path.join(run, "compression.csv"), "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(["state", "target_kPa", "converged", "p_kPa", "p_window_kPa", "e",
                             "Iv", "CN", "IF"])
            for target, e, converged in levels:
                writer.writerow([f"level_{target}", target, converged, target, target, e, "",
                                 4 - e / 4, 0.3 + 0.01 * target ** 0.5])


def main():
    with tempfile.TemporaryDirectory() as tmp:
        sweep = os.path.join(tmp, "sweep")
        os.makedirs(sweep)
        build(sweep)
        runs = plot_sweep.read_sweep(sweep)
        groups = plot_sweep.group_runs(runs, "")
        check([g for g, _ in groups] == ["concentration-0.02mol-L", "concentration-0.64mol-L"],
              f"groups by seed-less name: {[g for g, _ in groups]}")
        by_key = plot_sweep.group_runs(runs, "medium.concentration")
        check(by_key[0][0] == "concentration = 0.02 mol/L" and len(by_key[0][1]) == 2,
              f"--group-by: {by_key[0][0]}")
        curves = plot_sweep.load_curves(groups)
        check(len(curves) == 3, f"three finished runs with curves, got {len(curves)}")
        datas = [curves[m[1]] for m in groups[0][1]]
        x, y, rest = plot_sweep.seed_mean(datas, "e")
        check(list(x) == [10.0, 100.0], f"mean only where both seeds have a level: {list(x)}")
        check(list(y) == [8.5, 6.5], f"the seed mean: {list(y)}")
        check(list(rest) == [True, False], f"at rest only where every seed was: {list(rest)}")
        check(plot_sweep.seedless("printed_seed-2") == "printed", "seedless of a named run")
        check(plot_sweep.seedless("seed-3") == "base", "seedless of a seed-only run")

        out = os.path.join(tmp, "figs")
        result = subprocess.run(["/usr/bin/python3", SCRIPT, sweep, "--out", out, "--prefix",
                                 "fig", "--group-by", "medium.concentration"],
                                capture_output=True, text=True)
        check(result.returncode == 0, f"plot_sweep exit {result.returncode}: {result.stderr}")
        for name in ("e_logp", "iv_logp", "e_cn", "e_if", "sedimentation", "sediment_cn"):
            for fmt, magic in (("png", b"\x89PNG"), ("pdf", b"%PDF")):
                path = os.path.join(out, f"fig_{name}.{fmt}")
                ok = os.path.isfile(path) and open(path, "rb").read(4) == magic
                check(ok, f"{path} written as {fmt}")
        check("concentration-0.64mol-L_seed-2 is interrupted: left out" in result.stderr,
              f"the unfinished run named: {result.stderr}")

        bad = subprocess.run(["/usr/bin/python3", SCRIPT, tmp, "--out", out],
                             capture_output=True, text=True)
        check(bad.returncode == 2 and "not a claydem sweep folder" in bad.stderr,
              f"not a sweep: {bad.returncode} {bad.stderr}")
        bad = subprocess.run(["/usr/bin/python3", SCRIPT, sweep, "--out", out, "--group-by",
                              "platelets.count"], capture_output=True, text=True)
        check(bad.returncode == 2 and "does not set platelets.count" in bad.stderr,
              f"unknown --group-by: {bad.returncode} {bad.stderr}")
    print("FAILED" if FAILURES else "ok")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
