#!/usr/bin/python3
"""Tests of tools/sweep/knob_sweep.py: its value arithmetic, and a small sweep end to end.

usage: /usr/bin/python3 test_knob_sweep.py PATH/TO/claydem

The end-to-end part runs a 20-platelet scenario with tiny budgets (no state reaches rest), with
two knobs and two seeds on two jobs, and checks the folders, the overrides in the inputs, the
tables (every number of a state not at rest marked), that a second call skips the finished
runs, that a run whose summary is missing is resumed from its checkpoint to the same summary,
and that a value claydem refuses makes the sweep fail with the run's log named. Exit status 0
on success, 1 on failure.
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "tools", "sweep", "knob_sweep.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import knob_sweep  # noqa: E402

FAILURES = []

SCENARIO = """\
scenario: {name: tiny-knobs}
platelets: {count: 20}
box: {initial_void_ratio: 12.0, seed: 7, lateral_size: 2.5 um}
medium: {concentration: 0.16 mol/L}
sedimentation: {max_steps: 400, record_every: 400}
compression:
  levels: [1 kPa, 10 kPa]
  max_steps_per_level: 100
output: {paraview: false}
checkpoint: {every_steps: 200}
"""


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


def test_arithmetic():
    check(knob_sweep.split_quantity("5 nm") == (5.0, "nm"), "split '5 nm'")
    check(knob_sweep.split_quantity("1e-05") == (1e-05, ""), "split '1e-05'")
    check(knob_sweep.default_values("integrator.free_step", "5 nm", False) == ["2.5 nm", "10 nm"],
          "free_step halved and doubled")
    # Bounded by 1: the distance to 1 is halved instead of doubling past 1.
    check(knob_sweep.default_values("integrator.local_damping", "0.7", True) == ["0.35", "0.85"],
          "local_damping 0.35 and 0.85")
    check(knob_sweep.default_values("integrator.near_step_fraction", "1", True) == ["0.5"],
          "near_step_fraction at 1: only halved (the other variant equals the base)")
    check(knob_sweep.default_values("compression.servo_gain", "0.5", True) == ["0.25", "1"],
          "servo_gain 0.25 and 1")
    check(knob_sweep.default_values("rest.check_every", "50", False) == ["25", "100"],
          "check_every stays an integer")
    resolved = {"integrator": {"skin": "20 nm"}}
    check(knob_sweep.resolve_values("integrator.skin", ["x0.5", "x3", "7 nm"], resolved) ==
          ["10 nm", "60 nm", "7 nm"], "factors of the resolved value, literals verbatim")
    for bad in ("integrator.skin", "=x2", "integrator.skin="):
        try:
            knob_sweep.parse_knob(bad)
            check(False, f"--knob {bad!r} accepted")
        except knob_sweep.UsageError:
            pass
    tree = {}
    knob_sweep.set_key(tree, "a.b.c", 3)
    check(tree == {"a": {"b": {"c": 3}}}, "set_key makes the sections it needs")


def sweep(claydem, scenario, out, *extra):
    return subprocess.run(["/usr/bin/python3", SCRIPT, scenario, "--out", out, "--claydem",
                           claydem, *extra], capture_output=True, text=True)


def test_end_to_end(claydem):
    with tempfile.TemporaryDirectory() as tmp:
        scenario = os.path.join(tmp, "tiny.yaml")
        with open(scenario, "w") as handle:
            handle.write(SCENARIO)
        out = os.path.join(tmp, "sweep")
        args = ["--knob", "integrator.free_step=x0.5,x2", "--knob", "integrator.local_damping=0.35",
                "--seeds", "1,2", "--jobs", "2", "--stresses", "1,10"]
        first = sweep(claydem, scenario, out, *args)
        check(first.returncode == 0, f"sweep exit {first.returncode}: {first.stderr}")
        runs = sorted(os.listdir(os.path.join(out, "runs")))
        expected = sorted(["base-seed1", "base-seed2"] +
                          [f"{n}-seed{s}" for n in ("free_step=2.5nm", "free_step=10nm",
                                                    "local_damping=0.35") for s in (1, 2)])
        check(runs == expected, f"run folders {runs}")
        with open(os.path.join(out, "inputs", "free_step=2.5nm-seed2.yaml")) as handle:
            text = handle.read()
        check("free_step: 2.5 nm" in text and "seed: 2" in text, f"overrides in the input: {text}")
        with open(os.path.join(out, "runs", "free_step=10nm-seed1", "resolved.yaml")) as handle:
            check("free_step: 10 nm" in handle.read(), "the run resolved the override")
        with open(os.path.join(out, "knob_sweep.csv")) as handle:
            rows = list(csv.DictReader(handle))
        check(len(rows) == 8, f"{len(rows)} rows")
        check(all(r["last_at_rest"] == "False" for r in rows), "tiny budgets: nothing at rest")
        check(all(r["within_spec10"] == "not at rest" for r in rows),
              "the SPEC 10 verdict needs states at rest")
        base1 = [r for r in rows if r["run"] == "base-seed1"][0]
        check(float(base1["de_rel"]) == 0.0, "the base against itself")
        with open(os.path.join(out, "knob_sweep.md")) as handle:
            table = handle.read()
        check(table.count("*") >= 8 and "not a result" in table, "unconverged numbers marked")

        # An interrupted run: its summary not yet written, its latest checkpoint an earlier one.
        folder = os.path.join(out, "runs", "local_damping=0.35-seed2")
        summary = os.path.join(folder, "summary.json")
        with open(summary) as handle:
            before = json.load(handle)
        stamp = os.path.getmtime(os.path.join(out, "runs", "base-seed1", "summary.json"))
        os.remove(summary)
        os.replace(os.path.join(folder, "checkpoint.prev.bin"),
                   os.path.join(folder, "checkpoint.bin"))
        second = sweep(claydem, scenario, out, *args)
        check(second.returncode == 0, f"second sweep exit {second.returncode}: {second.stderr}")
        check(os.path.getmtime(os.path.join(out, "runs", "base-seed1", "summary.json")) == stamp,
              "a finished run is skipped")
        with open(summary) as handle:
            after = json.load(handle)
        for key in ("e_sedimentation", "steps", "levels"):
            check(before[key] == after[key], f"the resumed run's {key} differs")
        with open(os.path.join(out, "logs", "local_damping=0.35-seed2.log")) as handle:
            check("resum" in handle.read().lower(), "the interrupted run was resumed")

        bad = sweep(claydem, scenario, os.path.join(tmp, "bad"), "--knob",
                    "integrator.free_step=-1 nm")
        check(bad.returncode == 1 and "logs/free_step=-1nm-seed1.log" in bad.stdout,
              f"a refused value: exit {bad.returncode}, {bad.stdout}")
        check(sweep(claydem, scenario, os.path.join(tmp, "none")).returncode == 2,
              "nothing to vary is a usage error")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 1
    test_arithmetic()
    test_end_to_end(os.path.abspath(sys.argv[1]))
    print("FAILED" if FAILURES else "ok", len(FAILURES))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
