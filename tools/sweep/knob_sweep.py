#!/usr/bin/python3
"""Halve and double the artificial parameters of a scenario and tabulate what they change.

SPEC 10's last rule: in converged states, halving or doubling any artificial parameter (step
rule, caps, damping, inertia-scaling safety, tolerances) around its default changes e by less
than 1 % and C_N and I_F by less than 0.02; where it does not, that parameter is part of the
model (docs/engine.md, "Relaxation"). This script runs those variants of one scenario, seed by
seed, and writes the table.

usage: /usr/bin/python3 tools/sweep/knob_sweep.py SCENARIO.yaml --out DIR
           [--default-knobs] [--knob KEY=VALUES ...] [--seeds 1,2,3]
           [--stresses 10,100,1000] [--jobs 2] [--threads 1] [--claydem PATH]

  --knob KEY=VALUES  KEY a dotted scenario key (integrator.free_step); VALUES a comma list of
                     factors of the base value (x0.5,x2) or of literal values (0.35,0.85; a
                     value with a unit: "2.5 nm"). Repeatable.
  --default-knobs    every artificial parameter of SPEC 10 (DEFAULT_KNOBS below): halved and
                     doubled; a parameter bounded by 1 (damping, step fraction, servo gains)
                     has the distance to 1 halved instead of being doubled, and a variant equal
                     to the base is left out.
  --seeds            box.seed of each run; every variant runs with every seed, beside a base
                     run of that seed.
  --stresses         load levels [kPa] whose e the table shows (the nearest level within 1 %).

Each run is a folder DIR/runs/NAME made by `claydem run` from DIR/inputs/NAME.yaml (the base
scenario with the overrides). A run whose folder holds summary.json is finished and skipped; one
with a checkpoint and no summary is resumed (`claydem run INPUT --out FOLDER --resume`, which
refuses an input whose results would differ). The table goes to DIR/knob_sweep.csv and
DIR/knob_sweep.md; in the Markdown every number of a state that was not at rest carries a *,
since such a number is not a result. Exit status: 0 when every run finished (at rest or not),
1 when a run failed, 2 for bad arguments.
"""
import argparse
import concurrent.futures
import copy
import csv
import json
import os
import re
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_CLAYDEM = os.path.join(HERE, "..", "..", "build", "tools", "claydem")

# (key, bounded by 1): SPEC 10's artificial parameters and the protocol's tolerances. The
# time step needs the base run's automatic value and is added once that run has finished.
DEFAULT_KNOBS = (
    ("integrator.stiffness_safety", False),
    ("integrator.local_damping", True),
    ("integrator.free_step", False),
    ("integrator.near_step_fraction", True),
    ("integrator.skin", False),
    ("rest.mean_force_ratio", False),
    ("rest.max_force_ratio", False),
    ("rest.max_step", False),
    ("rest.check_every", False),
    ("compression.servo_gain", True),
    ("compression.servo_integral_gain", True),
    ("compression.stress_tolerance", False),
)
INTEGER_KEYS = {"rest.check_every"}
QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


class UsageError(Exception):
    pass


def get_key(tree, key):
    node = tree
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise KeyError(key)
        node = node[part]
    return node


def set_key(tree, key, value):
    parts = key.split(".")
    node = tree
    for part in parts[:-1]:
        if not isinstance(node.get(part), dict):
            node[part] = {}
        node = node[part]
    node[parts[-1]] = value


def split_quantity(text):
    """'5 nm' -> (5.0, 'nm'); '0.7' -> (0.7, ''); raises ValueError for anything else."""
    match = QUANTITY.match(str(text))
    if not match:
        raise ValueError(f"not a number with an optional unit: {text!r}")
    return float(match.group(1)), match.group(2)


def format_quantity(number, unit, integer=False):
    body = str(int(round(number))) if integer else f"{number:.12g}"
    return f"{body} {unit}" if unit else body


def scaled(base_text, factor, key):
    number, unit = split_quantity(base_text)
    return format_quantity(number * factor, unit, key in INTEGER_KEYS)


def default_values(key, base_text, bounded):
    """The halved and doubled values of a knob (or, bounded by 1, its distance to 1 halved)."""
    number, unit = split_quantity(base_text)
    out = [format_quantity(number * 0.5, unit, key in INTEGER_KEYS)]
    doubled = 1.0 - 0.5 * (1.0 - number) if bounded and 2.0 * number > 1.0 else 2.0 * number
    out.append(format_quantity(doubled, unit, key in INTEGER_KEYS))
    base = format_quantity(number, unit, key in INTEGER_KEYS)
    return [v for v in dict.fromkeys(out) if v != base]


def parse_knob(text):
    if "=" not in text:
        raise UsageError(f"--knob {text!r}: expected KEY=VALUES, e.g. integrator.free_step=x0.5,x2")
    key, values = text.split("=", 1)
    items = [v.strip() for v in values.split(",") if v.strip()]
    if not key.strip() or not items:
        raise UsageError(f"--knob {text!r}: expected KEY=VALUES, e.g. integrator.free_step=x0.5,x2")
    return key.strip(), items


def resolve_values(key, items, resolved):
    """Factors (x0.5) become values of the base's resolved quantity; literals stay."""
    out = []
    for item in items:
        if item.startswith("x"):
            try:
                factor = float(item[1:])
                base = get_key(resolved, key)
            except (ValueError, KeyError) as error:
                raise UsageError(f"--knob {key}={item}: {error}") from None
            out.append(scaled(base, factor, key))
        else:
            out.append(item)
    return out


def slug(key, value):
    text = f"{key.split('.')[-1]}={value}"
    return re.sub(r"[^A-Za-z0-9_.=+-]+", "", text.replace(" ", ""))


class Sweep:
    def __init__(self, args):
        self.args = args
        self.out = os.path.abspath(args.out)
        with open(args.scenario) as handle:
            self.base = yaml.safe_load(handle) or {}
        if not isinstance(self.base, dict):
            raise UsageError(f"{args.scenario}: not a scenario (a map of sections)")
        self.claydem = os.path.abspath(args.claydem)
        self.failed = []

    def input_path(self, name):
        return os.path.join(self.out, "inputs", name + ".yaml")

    def run_path(self, name):
        return os.path.join(self.out, "runs", name)

    def write_input(self, name, overrides):
        tree = copy.deepcopy(self.base)
        for key, value in overrides:
            set_key(tree, key, value)
        os.makedirs(os.path.dirname(self.input_path(name)), exist_ok=True)
        text = yaml.safe_dump(tree, sort_keys=False)
        path = self.input_path(name)
        if os.path.exists(path):
            with open(path) as handle:
                if handle.read() == text:
                    return
        tmp = path + ".tmp"
        with open(tmp, "w") as handle:
            handle.write(text)
        os.replace(tmp, path)

    def run(self, name):
        """Runs (or resumes, or skips) one run; returns its name and an error or None."""
        folder = self.run_path(name)
        if os.path.exists(os.path.join(folder, "summary.json")):
            return name, None
        command = [self.claydem, "run", self.input_path(name), "--out", folder, "--threads",
                   str(self.args.threads), "--quiet"]
        if os.path.exists(os.path.join(folder, "checkpoint.bin")):
            command.append("--resume")
        os.makedirs(os.path.join(self.out, "logs"), exist_ok=True)
        with open(os.path.join(self.out, "logs", name + ".log"), "w") as log:
            status = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT).returncode
        if status != 0:
            return name, f"claydem exited with status {status} (logs/{name}.log)"
        if not os.path.exists(os.path.join(folder, "summary.json")):
            return name, f"claydem wrote no summary.json (logs/{name}.log)"
        return name, None

    def run_all(self, names):
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.args.jobs) as pool:
            for name, error in pool.map(self.run, names):
                print(f"{name}: {error or 'done'}", flush=True)
                if error:
                    self.failed.append(name)

    def resolved(self, name):
        with open(os.path.join(self.run_path(name), "resolved.yaml")) as handle:
            return yaml.safe_load(handle)

    def main(self):
        seeds = self.args.seeds
        base_names = {seed: f"base-seed{seed}" for seed in seeds}
        for seed, name in base_names.items():
            self.write_input(name, [("box.seed", seed)])
        self.run_all(list(base_names.values()))
        if any(name in self.failed for name in base_names.values()):
            return 1
        resolved = self.resolved(base_names[seeds[0]])
        knobs = []
        if self.args.default_knobs:
            compression = get_key(resolved, "compression").get("enabled", True)
            for key, bounded in DEFAULT_KNOBS:
                if key.startswith("compression.") and not compression:
                    continue
                knobs.append((key, default_values(key, get_key(resolved, key), bounded)))
            with open(os.path.join(self.run_path(base_names[seeds[0]]), "summary.json")) as f:
                dt = json.load(f)["time_step_s"]
            knobs.append(("integrator.time_step",
                          [format_quantity(dt * 1e9 * f, "ns") for f in (0.5, 2.0)]))
        for key, items in self.args.knob:
            knobs.append((key, resolve_values(key, items, resolved)))
        variants = []
        for key, values in knobs:
            for value in values:
                for seed in seeds:
                    name = f"{slug(key, value)}-seed{seed}"
                    self.write_input(name, [(key, value), ("box.seed", seed)])
                    variants.append((name, key, value, seed))
        self.run_all([v[0] for v in variants])
        rows = [self.row(base_names[s], "(base)", "", s) for s in seeds]
        rows += [self.row(*v) for v in variants if v[0] not in self.failed]
        self.write_tables(rows, {s: rows[i] for i, s in enumerate(seeds)})
        return 1 if self.failed else 0

    def row(self, name, key, value, seed):
        folder = self.run_path(name)
        with open(os.path.join(folder, "summary.json")) as handle:
            summary = json.load(handle)
        out = {"run": name, "knob": key, "value": value, "seed": seed,
               "e_sed": summary["e_sedimentation"], "sed_at_rest": summary["sedimentation_at_rest"],
               "levels_at_rest": summary["compression_levels_converged"],
               "levels": summary["compression_levels"], "wall_s": summary["wall_time_s"]}
        levels = summary.get("levels") or []
        for stress in self.args.stresses:
            match = [lv for lv in levels if abs(lv["target_kPa"] - stress) <= 0.01 * stress]
            out[f"e_{stress:g}kPa"] = match[0]["e"] if match else None
            out[f"rest_{stress:g}kPa"] = match[0]["converged"] if match else None
        if levels:
            last = levels[-1]
            out.update(state=f"{last['target_kPa']:g} kPa", e_last=last["e"], CN=last["CN"],
                       IF=last["IF"], last_at_rest=last["converged"])
        else:
            with open(os.path.join(folder, "sedimentation.csv")) as handle:
                final = list(csv.DictReader(handle))[-1]
            out.update(state="sedimentation", e_last=summary["e_sedimentation"],
                       CN=float(final["CN"]), IF=float(final["IF"]),
                       last_at_rest=summary["sedimentation_at_rest"])
        return out

    def write_tables(self, rows, base):
        stresses = [f"{s:g}kPa" for s in self.args.stresses]
        # Sedimentation-only scenarios have no load levels: no stress columns in the Markdown.
        shown = stresses if any(row["levels"] for row in rows) else []
        fields = ["run", "knob", "value", "seed", "e_sed", "sed_at_rest"]
        fields += [f"e_{s}" for s in stresses] + [f"rest_{s}" for s in stresses]
        fields += ["state", "e_last", "CN", "IF", "last_at_rest", "levels_at_rest", "levels",
                   "de_rel", "dCN", "dIF", "within_spec10", "wall_s"]
        for row in rows:
            ref = base[row["seed"]]
            row["de_rel"] = row["e_last"] / ref["e_last"] - 1.0
            row["dCN"] = row["CN"] - ref["CN"]
            row["dIF"] = row["IF"] - ref["IF"]
            both = bool(row["last_at_rest"]) and bool(ref["last_at_rest"])
            inside = abs(row["de_rel"]) < 0.01 and abs(row["dCN"]) < 0.02 and abs(row["dIF"]) < 0.02
            row["within_spec10"] = ("yes" if inside else "no") if both else "not at rest"
        tmp = os.path.join(self.out, "knob_sweep.csv.tmp")
        with open(tmp, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=fields, extrasaction="ignore")
            writer.writeheader()
            for row in rows:
                writer.writerow({k: row.get(k) for k in fields})
        os.replace(tmp, os.path.join(self.out, "knob_sweep.csv"))

        def number(value, at_rest, digits=2):
            if value is None:
                return "-"
            return f"{value:.{digits}f}" + ("" if at_rest else "*")

        head = ["knob", "value", "seed", "e after sed."] + [f"e at {s.replace('kPa', ' kPa')}"
                                                             for s in shown]
        head += ["state", "e", "C_N", "I_F", "levels at rest", "Δe", "ΔC_N", "ΔI_F", "SPEC 10"]
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for row in rows:
            rest = bool(row["last_at_rest"])
            cells = [f"`{row['knob']}`" if row["value"] else row["knob"], str(row["value"]),
                     str(row["seed"]), number(row["e_sed"], row["sed_at_rest"])]
            cells += [number(row[f"e_{s}"], row[f"rest_{s}"]) for s in shown]
            levels = f"{row['levels_at_rest']}/{row['levels']}" if row["levels"] else "-"
            cells += [row["state"], number(row["e_last"], rest), number(row["CN"], rest),
                      number(row["IF"], rest, 3), levels,
                      f"{100 * row['de_rel']:+.1f} %", f"{row['dCN']:+.2f}", f"{row['dIF']:+.3f}",
                      row["within_spec10"]]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
        lines.append("(* not at rest: a transient, not a result. Δ against the base run of the "
                     "same seed, at the last state; SPEC 10 asks |Δe| < 1 %, |ΔC_N| and |ΔI_F| "
                     "< 0.02 where both states are at rest.)")
        tmp = os.path.join(self.out, "knob_sweep.md.tmp")
        with open(tmp, "w") as handle:
            handle.write("\n".join(lines) + "\n")
        os.replace(tmp, os.path.join(self.out, "knob_sweep.md"))


def positive_list(text, kind):
    try:
        values = [kind(v) for v in text.split(",") if v.strip()]
    except ValueError:
        values = []
    if not values or any(v <= 0 for v in values):
        raise argparse.ArgumentTypeError(f"expected a comma list of positive numbers, got {text!r}")
    return values


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario")
    parser.add_argument("--out", required=True)
    parser.add_argument("--default-knobs", action="store_true")
    parser.add_argument("--knob", action="append", default=[])
    parser.add_argument("--seeds", type=lambda t: positive_list(t, int), default=[1])
    parser.add_argument("--stresses", type=lambda t: positive_list(t, float),
                        default=[10.0, 100.0, 1000.0])
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--claydem", default=DEFAULT_CLAYDEM)
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:
        return 2 if exit_.code else 0
    try:
        args.knob = [parse_knob(k) for k in args.knob]
        if args.jobs < 1 or args.threads < 1:
            raise UsageError("--jobs and --threads must be at least 1")
        if not args.knob and not args.default_knobs:
            raise UsageError("nothing to vary: give --default-knobs or --knob KEY=VALUES")
        if not os.access(args.claydem, os.X_OK):
            raise UsageError(f"{args.claydem}: not an executable (build first: scripts/build.sh)")
        return Sweep(args).main()
    except (UsageError, OSError, yaml.YAMLError) as error:
        print(f"knob_sweep: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
