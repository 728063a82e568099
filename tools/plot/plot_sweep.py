#!/usr/bin/python3
"""The paper's compression and fabric figures from a `claydem sweep` folder (issue 11).

usage: /usr/bin/python3 tools/plot/plot_sweep.py SWEEP_DIR [SWEEP_DIR ...] --out DIR
           [--group-by KEY] [--prefix NAME] [--formats png,pdf]

Reads SWEEP_DIR/plan.yaml (the runs and their overridden values), SWEEP_DIR/summary.csv and
each finished run's runs/RUN/compression.csv, and draws the runs in groups: runs that differ
only in box.seed form one group (one colour), labelled by the run name without its seed part;
with --group-by KEY the groups are the values of KEY (e.g. medium.concentration for the
paper's Fig. 12 and 14, platelets.count for its Fig. 15). Several sweep folders combine.

  PREFIX_e_logp       e against the applied stress (log axis): each seed's levels as markers
                      (the seed scatter), the mean over the seeds as a line, solid only
                      between levels where every seed was at rest (Fig. 12a, 15)
  PREFIX_iv_logp      the void index Iv, the same way, with Burland's ICL (Eq. 18; Fig. 12b)
  PREFIX_e_cn         e against the coordination number C_N, one line per run (Fig. 14a)
  PREFIX_e_if         e against the fabric index I_F, one line per run (Fig. 14b)
  PREFIX_sedimentation  e after sedimentation of each run, by group (the sedimentation
                      question), hollow where the sediment was not at rest
  PREFIX_sediment_cn  e after sedimentation against the sediment's C_N (all interacting
                      pairs, and mechanical contacts only), beside the hit-and-stick (2) and
                      jammed (isostatic: 7 with friction, 12 without) estimates

Every point of a state that was not at rest (converged = 0, or the sediment's
sedimentation_at_rest = 0) is crossed out in red and the figure's title counts them: such a
point is a transient cut off by a step budget, not a result. A mean over seeds is drawn only
at levels every seed of the group reached. Runs that have not finished are left out (named on
stderr). Each figure is written once per format (default PNG and PDF). Exit status 0, or 2
for a folder that is not a sweep or an unknown --group-by key. Run with /usr/bin/python3
(Debian's matplotlib and python3-yaml).
"""
import argparse
import csv
import math
import os
import re
import sys

import yaml

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_run  # noqa: E402
from plot_run import np, plt  # noqa: E402

SEED_KEY = "box.seed"
MARKERS = "osD^v<>phX*"


class UsageError(Exception):
    pass


def seedless(name):
    """A run name without its seed part: 'concentration-0.02mol-L_seed-1' -> its group."""
    stripped = re.sub(r"(^|_)seed-[^_]*", "", name).strip("_")
    return stripped or "base"


def read_sweep(folder):
    """[(run name, {key: value text}, summary row dict)] in the plan's order."""
    plan_path = os.path.join(folder, "plan.yaml")
    summary_path = os.path.join(folder, "summary.csv")
    if not os.path.isfile(plan_path) or not os.path.isfile(summary_path):
        raise UsageError(f"{folder} is not a claydem sweep folder (no plan.yaml or summary.csv;"
                         " run `claydem sweep --status` on it first)")
    with open(plan_path) as handle:
        plan = yaml.safe_load(handle)
    with open(summary_path, newline="") as handle:
        rows = {row["run"]: row for row in csv.DictReader(handle)}
    runs = []
    for run in plan.get("runs") or []:
        name = run["name"]
        values = {k: str(v) for k, v in (run.get("values") or {}).items()}
        runs.append((name, values, rows.get(name, {}), os.path.join(folder, "runs", name)))
    return runs


def group_runs(runs, group_by):
    """[(label, [(seed label, run dir, summary row)])] in first-seen order."""
    groups = {}
    for name, values, row, run_dir in runs:
        if group_by:
            if group_by not in values:
                raise UsageError(f"run {name} does not set {group_by} (its keys: "
                                 f"{', '.join(values) or 'none'})")
            label = f"{group_by.split('.')[-1]} = {values[group_by]}"
        else:
            label = seedless(name)
        seed = values.get(SEED_KEY, name)
        groups.setdefault(label, []).append((f"seed {seed}" if SEED_KEY in values else name,
                                             run_dir, row))
    return list(groups.items())


def finished(member):
    return member[2].get("state") == "finished"


def load_curves(groups):
    """Each finished run's compression data: {run dir: data} (runs without rows left out)."""
    curves = {}
    for label, members in groups:
        for seed, run_dir, row in members:
            if not finished((seed, run_dir, row)):
                print(f"plot_sweep: {run_dir} is {row.get('state', 'not in summary.csv')}: left "
                      "out", file=sys.stderr)
                continue
            path = os.path.join(run_dir, "compression.csv")
            if not os.path.isfile(path):
                continue
            with open(path) as handle:
                if sum(1 for line in handle if line.strip()) < 2:
                    continue  # sedimentation only (`compression: none`): a header, no rows
            data = plot_run.read_compression(path)
            if len(data["e"]):
                curves[run_dir] = data
    return curves


def seed_mean(datas, column):
    """The mean of `column` over seeds at each target stress all of them reached, and whether
    every seed was at rest there: (stresses, means, at rest)."""
    common = None
    for data in datas:
        targets = set(plot_run.stress_of(data)[0][np.isfinite(data[column])])
        common = targets if common is None else common & targets
    xs = sorted(t for t in (common or ()) if t > 0)
    ys, rest = [], []
    for x in xs:
        values, all_at_rest = [], True
        for data in datas:
            row = np.flatnonzero(plot_run.stress_of(data)[0] == x)[-1]
            values.append(float(data[column][row]))
            all_at_rest = all_at_rest and not plot_run.unconverged(data)[row]
        ys.append(sum(values) / len(values))
        rest.append(all_at_rest)
    return np.array(xs), np.array(ys), np.array(rest, dtype=bool)


def cross_out(ax, points):
    """Red crosses over the points of states not at rest; the title counts them."""
    if not points:
        return
    x, y = zip(*points)
    ax.plot(x, y, linestyle="none", marker="x", markersize=9, markeredgewidth=2, color="red",
            label="NOT at rest (step budget)")
    ax.set_title(f"{len(points)} point(s) NOT at rest: transients, not results", color="red",
                 fontsize=9)


def not_at_rest(data, x_values, y_values):
    mask = plot_run.unconverged(data)
    keep = mask & np.isfinite(x_values) & np.isfinite(y_values) & (x_values > 0)
    return list(zip(x_values[keep], y_values[keep]))


def save(fig, ax, out, name, formats):
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize="x-small")
    fig.tight_layout()
    paths = []
    for fmt in formats:
        path = os.path.join(out, f"{name}.{fmt}")
        fig.savefig(path, dpi=150)
        paths.append(path)
    plt.close(fig)
    return paths


def plot_against_stress(groups, curves, column, ylabel, icl, out, name, formats):
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    crossed = []
    pressures = []
    for g, (label, members) in enumerate(groups):
        datas = [curves[m[1]] for m in members if m[1] in curves and column in curves[m[1]]]
        for s, data in enumerate(datas):
            stress = plot_run.stress_of(data)[0]
            x, y = plot_run.finite_pairs(stress, data[column], positive_x=True)
            pressures.extend(x)
            ax.plot(x, y, linestyle="none", marker=MARKERS[s % len(MARKERS)], markersize=4,
                    color=f"C{g % 10}", alpha=0.6)
            crossed += not_at_rest(data, stress, data[column])
        x, y, rest = seed_mean(datas, column) if datas else ([], [], [])
        if len(x):
            # Dotted through every mean, solid between means of levels where every seed was at
            # rest: only those are results.
            ax.plot(x, y, color=f"C{g % 10}", linewidth=1, linestyle=":")
            ax.plot(x, np.where(rest, y, np.nan), color=f"C{g % 10}", linewidth=1.8,
                    label=f"{label} (mean of {len(datas)})" if len(datas) > 1 else label)
    if icl:
        low, high = (min(pressures), max(pressures)) if pressures else (1.0, 1e4)
        if high <= low:
            low, high = low / 10, high * 10
        grid = np.logspace(math.log10(low), math.log10(high), 200)
        ax.plot(grid, plot_run.burland_icl(grid), color="black", linestyle="--", linewidth=1.2,
                label="ICL (Burland 1990)")
    cross_out(ax, crossed)
    ax.set_xscale("log")
    ax.set_xlabel("applied vertical stress (kPa)")
    ax.set_ylabel(ylabel)
    return save(fig, ax, out, name, formats)


def plot_e_against(groups, curves, column, xlabel, out, name, formats):
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    crossed = []
    for g, (label, members) in enumerate(groups):
        first = True
        for s, (seed, run_dir, _) in enumerate(members):
            data = curves.get(run_dir)
            if data is None or column not in data:
                continue
            x, y = plot_run.finite_pairs(data[column], data["e"])
            ax.plot(x, y, color=f"C{g % 10}", marker=MARKERS[s % len(MARKERS)], markersize=3,
                    linewidth=1, label=label if first else None)
            first = False
            crossed += not_at_rest(data, data[column], data["e"])
    cross_out(ax, crossed)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("void ratio e")
    return save(fig, ax, out, name, formats)


def plot_sedimentation(groups, out, name, formats):
    fig, ax = plt.subplots(figsize=(max(6.5, 0.7 * len(groups) + 2), 4.8))
    crossed = []
    for g, (label, members) in enumerate(groups):
        for s, (seed, run_dir, row) in enumerate(members):
            e = plot_run.to_float(row.get("e_sedimentation"))
            if not math.isfinite(e):
                continue
            at_rest = row.get("sedimentation_at_rest") == "1"
            x = g + 0.08 * (s - (len(members) - 1) / 2)
            ax.plot([x], [e], marker=MARKERS[s % len(MARKERS)], markersize=6, color=f"C{g % 10}",
                    markerfacecolor=f"C{g % 10}" if at_rest else "none", linestyle="none")
            if not at_rest:
                crossed.append((x, e))
    cross_out(ax, crossed)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([label for label, _ in groups], rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("void ratio e after sedimentation")
    return save(fig, ax, out, name, formats)


# Reference coordination numbers of a sediment of rigid platelets (f = 6 degrees of freedom
# each): a hit-and-stick aggregate is a loop-free network, each platelet added by one bond, so
# C_N -> 2; a mechanically jammed (isostatic) packing needs C_N = f + 1 = 7 with large friction
# and 2 f = 12 without (Alexander 1998, Phys. Rep. 296, 65; Donev et al. 2007, PRE 75, 051304).
CN_REFERENCES = ((2.0, "hit-and-stick (tree): 2"), (7.0, "isostatic, frictional: f+1 = 7"),
                 (12.0, "isostatic, frictionless: 2f = 12"))


def plot_sediment_cn(groups, out, name, formats):
    """e after sedimentation against the sediment's C_N (filled: every interacting pair;
    hollow: mechanical contacts only), beside the hit-and-stick and jammed estimates."""
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    crossed = []
    for g, (label, members) in enumerate(groups):
        first = True
        for seed, run_dir, row in members:
            e = plot_run.to_float(row.get("e_sedimentation"))
            cn = plot_run.to_float(row.get("CN_sedimentation"))
            contact = plot_run.to_float(row.get("CN_contact_sedimentation"))
            if not math.isfinite(e):
                continue
            color = f"C{g % 10}"
            if math.isfinite(cn):
                ax.plot([cn], [e], marker="o", color=color, linestyle="none",
                        label=label if first else None)
                first = False
                if row.get("sedimentation_at_rest") != "1":
                    crossed.append((cn, e))
            if math.isfinite(contact):
                ax.plot([contact], [e], marker="s", color=color, markerfacecolor="none",
                        linestyle="none")
    for cn, text in CN_REFERENCES:
        ax.axvline(cn, color="gray", linestyle="--", linewidth=1)
        ax.text(cn, 0.02, " " + text, rotation=90, va="bottom", ha="right", fontsize=7,
                color="gray", transform=ax.get_xaxis_transform())
    cross_out(ax, crossed)
    ax.set_xlim(left=0, right=max(13.0, ax.get_xlim()[1]))
    ax.set_xlabel("coordination number $C_N$ of the sediment (hollow: mechanical contacts)")
    ax.set_ylabel("void ratio e after sedimentation")
    return save(fig, ax, out, name, formats)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweeps", nargs="+", metavar="SWEEP_DIR")
    parser.add_argument("--out", required=True, metavar="DIR")
    parser.add_argument("--group-by", metavar="KEY", default="")
    parser.add_argument("--prefix", default="sweep")
    parser.add_argument("--formats", default="png,pdf")
    args = parser.parse_args(argv)
    formats = [f for f in args.formats.split(",") if f]
    if not formats or any(f not in ("png", "pdf", "svg") for f in formats):
        print("plot_sweep: --formats is a comma list of png, pdf, svg", file=sys.stderr)
        return 2
    try:
        runs = [run for folder in args.sweeps for run in read_sweep(folder)]
        groups = group_runs(runs, args.group_by)
    except UsageError as error:
        print(f"plot_sweep: {error}", file=sys.stderr)
        return 2
    curves = load_curves(groups)
    os.makedirs(args.out, exist_ok=True)
    p = args.prefix
    written = []
    if curves:
        written += plot_against_stress(groups, curves, "e", "void ratio e", False, args.out,
                                       f"{p}_e_logp", formats)
        written += plot_against_stress(groups, curves, "Iv", "void index $I_v$", True, args.out,
                                       f"{p}_iv_logp", formats)
        written += plot_e_against(groups, curves, "CN", "coordination number $C_N$", args.out,
                                  f"{p}_e_cn", formats)
        written += plot_e_against(groups, curves, "IF", "fabric index $I_F$", args.out,
                                  f"{p}_e_if", formats)
    written += plot_sedimentation(groups, args.out, f"{p}_sedimentation", formats)
    written += plot_sediment_cn(groups, args.out, f"{p}_sediment_cn", formats)
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
