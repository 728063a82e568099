#!/usr/bin/python3
"""Plot the compression curves of one or more `claydem run` directories (SPEC 11, 12).

usage: /usr/bin/python3 tools/plot/plot_run.py RUN_DIR [RUN_DIR ...] --out DIR

Reads RUN_DIR/compression.csv (columns read by header name; needs p_kPa and e, and uses
target_kPa, Iv, CN, CN_contact, IF when present) and writes four figures into DIR:

  e_logp.png   void ratio e against the load step's target stress (kPa, log axis), as an
               oedometer curve is drawn against the applied stress, with the top wall's
               measured p at the end of each step as open markers (a level that did not
               reach equilibrium can end far from its target: the wall's few contacts
               form and break while a gel collapses). Without target_kPa: against p.
  iv_logp.png  void index Iv against the same stress, with Burland's intrinsic compression line
               Iv = 2.45 - 1.285 x + 0.015 x^3, x = log10(p / kPa) (paper Eq. 18)
  e_cn.png     e against the coordination number C_N (solid) and the mechanical-contact
               C_N (dashed, when the CN_contact column is there)
  e_if.png     e against the fabric index I_F

Every point of a state that was not at rest (converged = 0: the stage or level ended at its
step budget) is crossed out with a red x in every figure, and the title says how many
there are: such a point is a transient, not a result. The measured p is the top wall's
stress averaged over the last rest-check window (p_window_kPa) where the file has it.

Several run directories overlay, labelled by RUN_DIR/summary.json "name" if present, else
by the folder name. Empty or non-numeric cells (an Iv that is not defined yet) and rows with
p <= 0 on a log axis are left out; a run with a single row shows as a single marker. Needs
matplotlib and numpy only: run with Debian's /usr/bin/python3.
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLUMNS = ("p_kPa", "target_kPa", "p_window_kPa", "converged", "e", "Iv", "CN", "CN_contact",
           "IF")
REQUIRED = ("p_kPa", "e")


def burland_icl(p_kpa):
    """Burland's ICL (paper Eq. 18) at pressures in kPa."""
    x = np.log10(p_kpa)
    return 2.45 - 1.285 * x + 0.015 * x ** 3


def to_float(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return math.nan
    return value if math.isfinite(value) else math.nan


def read_compression(path):
    """{column: numpy array} for the columns of COLUMNS that the file has."""
    with open(path, newline="") as handle:
        rows = [row for row in csv.reader(handle) if row and not row[0].lstrip().startswith("#")]
    if not rows:
        raise SystemExit(f"plot_run: {path} is empty (no header)")
    header = [name.strip() for name in rows[0]]
    missing = [name for name in REQUIRED if name not in header]
    if missing:
        raise SystemExit(f"plot_run: {path} lacks the column(s) {', '.join(missing)} "
                         f"(header: {','.join(header)})")
    data = {}
    for name in COLUMNS:
        if name not in header:
            continue
        index = header.index(name)
        data[name] = np.array([to_float(row[index]) if index < len(row) else math.nan
                               for row in rows[1:]], dtype=float)
    if len(rows) == 1:
        print(f"plot_run: warning: {path} has no rows", file=sys.stderr)
    return data


def run_label(run_dir):
    summary = os.path.join(run_dir, "summary.json")
    try:
        with open(summary) as handle:
            name = json.load(handle).get("name")
        if isinstance(name, str) and name:
            return name
    except (OSError, ValueError, AttributeError):
        pass
    return os.path.basename(os.path.normpath(os.path.abspath(run_dir)))


def finite_pairs(x, y, positive_x=False):
    """The points where both coordinates are finite (and x > 0 for a log axis)."""
    keep = np.isfinite(x) & np.isfinite(y)
    if positive_x:
        keep &= x > 0
    return x[keep], y[keep]


def plot_series(ax, x, y, **kwargs):
    """One curve; a run without points for this figure gets no legend entry."""
    if len(x):
        ax.plot(x, y, **kwargs)


def unconverged(data):
    """A mask of the rows that were not at rest (all False without a converged column)."""
    flags = data.get("converged")
    if flags is None:
        return np.zeros(len(data["e"]), dtype=bool)
    return np.isfinite(flags) & (flags == 0)


def mark_unconverged(ax, runs, x_of, y_of, positive_x=False):
    """Crosses out the points of states not at rest; returns how many there were."""
    count = 0
    for label, data in runs:
        mask = unconverged(data)
        if not np.any(mask):
            continue
        x, y = finite_pairs(x_of(data)[mask], y_of(data)[mask], positive_x)
        if len(x):
            ax.plot(x, y, linestyle="none", marker="x", markersize=9, markeredgewidth=2,
                    color="red", label="NOT at rest (step budget)" if count == 0 else None)
            count += len(x)
    if count:
        ax.set_title(f"{count} point(s) NOT at rest: transients, not results", color="red",
                     fontsize=9)
    return count


def style(index):
    return {"color": f"C{index % 10}", "marker": "o", "markersize": 4, "linewidth": 1.5}


def stress_of(data):
    """The applied stress of each row: the load step's target where the run has one."""
    target = data.get("target_kPa")
    if target is not None and np.any(np.isfinite(target) & (target > 0)):
        return target, True
    return data["p_kPa"], False


def stress_label(runs):
    """The x label: the applied stress if any run has load-step targets, else p."""
    if any(stress_of(data)[1] for _, data in runs):
        return "applied vertical stress (kPa)"
    return "vertical stress p (kPa)"


def plot_e_logp(runs, path):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for i, (label, data) in enumerate(runs):
        stress, targeted = stress_of(data)
        x, y = finite_pairs(stress, data["e"], positive_x=True)
        plot_series(ax, x, y, label=label, **style(i))
        if targeted:
            measured = data.get("p_window_kPa", data["p_kPa"])
            x, y = finite_pairs(measured, data["e"], positive_x=True)
            if len(x):
                ax.plot(x, y, linestyle="none", marker="o", markersize=5, markerfacecolor="none",
                        color=f"C{i % 10}", label=f"{label}: measured p (top wall)")
    mark_unconverged(ax, runs, lambda d: stress_of(d)[0], lambda d: d["e"], positive_x=True)
    ax.set_xscale("log")
    ax.set_xlabel(stress_label(runs))
    ax.set_ylabel("void ratio e")
    finish(fig, ax, path)


def plot_iv_logp(runs, path):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    pressures = []
    for i, (label, data) in enumerate(runs):
        if "Iv" not in data:
            print(f"plot_run: warning: {label} has no Iv column", file=sys.stderr)
            continue
        x, y = finite_pairs(stress_of(data)[0], data["Iv"], positive_x=True)
        pressures.extend(x)
        plot_series(ax, x, y, label=label, **style(i))
    low, high = (min(pressures), max(pressures)) if pressures else (1.0, 1e4)
    if high <= low:
        low, high = low / 10, high * 10
    grid = np.logspace(math.log10(low), math.log10(high), 200)
    ax.plot(grid, burland_icl(grid), color="black", linestyle="--", linewidth=1.2,
            label="ICL (Burland 1990)")
    mark_unconverged(ax, [(label, data) for label, data in runs if "Iv" in data],
                     lambda d: stress_of(d)[0], lambda d: d["Iv"], positive_x=True)
    ax.set_xscale("log")
    ax.set_xlabel(stress_label(runs))
    ax.set_ylabel("void index $I_v$")
    finish(fig, ax, path)


def plot_e_against(runs, path, column, xlabel, dashed_column=None):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for i, (label, data) in enumerate(runs):
        if column in data:
            x, y = finite_pairs(data[column], data["e"])
            plot_series(ax, x, y, label=label, **style(i))
        else:
            print(f"plot_run: warning: {label} has no {column} column", file=sys.stderr)
        if dashed_column and dashed_column in data:
            x, y = finite_pairs(data[dashed_column], data["e"])
            plot_series(ax, x, y, linestyle="--", label=f"{label} (mechanical contacts)",
                        **{**style(i), "marker": "s", "markersize": 3})
    mark_unconverged(ax, [(label, data) for label, data in runs if column in data],
                     lambda d: d[column], lambda d: d["e"])
    ax.set_xlabel(xlabel)
    ax.set_ylabel("void ratio e")
    finish(fig, ax, path)


def finish(fig, ax, path):
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dirs", nargs="+", metavar="RUN_DIR")
    parser.add_argument("--out", required=True, metavar="DIR", help="folder for the PNG files")
    args = parser.parse_args(argv)

    runs = []
    for run_dir in args.run_dirs:
        path = os.path.join(run_dir, "compression.csv")
        if not os.path.isfile(path):
            raise SystemExit(f"plot_run: {path} not found")
        runs.append((run_label(run_dir), read_compression(path)))

    os.makedirs(args.out, exist_ok=True)
    plot_e_logp(runs, os.path.join(args.out, "e_logp.png"))
    plot_iv_logp(runs, os.path.join(args.out, "iv_logp.png"))
    plot_e_against(runs, os.path.join(args.out, "e_cn.png"), "CN",
                   "coordination number $C_N$", dashed_column="CN_contact")
    plot_e_against(runs, os.path.join(args.out, "e_if.png"), "IF", "fabric index $I_F$")
    return 0


if __name__ == "__main__":
    sys.exit(main())
