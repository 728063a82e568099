#!/usr/bin/python3
"""Plot `claydem pair` sweeps (pair.csv, SPEC 12) into PNG figures.

Two ways to use it:

1. Ad hoc, one panel from one or more CSV files:

     /usr/bin/python3 tools/plot/plot_pairs.py out/a/pair.csv out/b/pair.csv \
         --label "N_x = 8" --label exact --x theta_deg --y F_dl_N \
         --abs --yscale log --title "DL vs theta" --out dl.png

   Every (file, y column) pair is one curve. Rows can be filtered (--where gap_nm=1) or one
   file split into one curve per value of a column (--group-by gap_nm).

2. The paper figures, from the table in tools/plot/figures.json:

     /usr/bin/python3 tools/plot/plot_pairs.py --figures tools/plot/figures.json \
         --runs build/pair-figures --outdir docs/figures [--only fig4 ...]

   `--runs` holds one folder per scenario, named like the scenario file relative to
   scenarios/pairs/ without `.yaml` (what scripts/make-pair-figures.sh writes).

Forces in pair.csv are global-z components on platelet 1 in newtons, positive = repulsive,
so van der Waals values are negative; use --abs (or "abs": true) for |F| on a log axis.
Needs matplotlib: run with Debian's /usr/bin/python3.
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

COLUMN_LABELS = {
    "theta_deg": r"inclination $\theta$ (deg)",
    "gap_nm": "gap (nm): lowest vertex of platelet 1 above platelet 2's facet plane",
    "F_dl_N": "double-layer force (N)",
    "F_vdw_N": "van der Waals force (N)",
    "F_mech_N": "mechanical force (N)",
    "F_net_N": "net force (N)",
}
SHORT_NAMES = {"F_dl_N": "DL", "F_vdw_N": "vdW", "F_mech_N": "mechanical", "F_net_N": "net"}


def read_csv(path):
    """Columns of a pair.csv as {name: [float, ...]}."""
    with open(path, newline="") as handle:
        reader = csv.DictReader(handle)
        columns = {name: [] for name in reader.fieldnames}
        for row in reader:
            for name in reader.fieldnames:
                columns[name].append(float(row[name]))
    if not columns or not next(iter(columns.values())):
        raise SystemExit(f"plot_pairs: {path} has no rows")
    return columns


def select_rows(columns, where):
    """Rows whose columns match every (name, value) of `where` (to 1e-9 relative)."""
    n = len(next(iter(columns.values())))
    keep = []
    for i in range(n):
        ok = True
        for name, value in where.items():
            if name not in columns:
                raise SystemExit(f"plot_pairs: no column {name!r} to filter on")
            if not math.isclose(columns[name][i], float(value), rel_tol=1e-9, abs_tol=1e-9):
                ok = False
                break
        if ok:
            keep.append(i)
    return {name: [values[i] for i in keep] for name, values in columns.items()}


def split_by(columns, name):
    """[(value, sub-columns)] for each distinct value of column `name`, in first-seen order."""
    if name not in columns:
        raise SystemExit(f"plot_pairs: no column {name!r} to group by")
    values = []
    for v in columns[name]:
        if not any(math.isclose(v, u, rel_tol=1e-9, abs_tol=1e-12) for u in values):
            values.append(v)
    return [(v, select_rows(columns, {name: v})) for v in values]


def curve(columns, x, y, use_abs=False, normalize=None, scale=1.0, reference=None):
    """(xs, ys) sorted by x. normalize: None, "first" (divide by the value at the smallest x),
    "max" (by the largest |y|) or a number (by the value at that x). reference: columns of another sweep to divide by, matched
    on x (the band-sum / exact ratio)."""
    for name in (x, y):
        if name not in columns:
            raise SystemExit(f"plot_pairs: no column {name!r}; have {', '.join(columns)}")
    pairs = sorted(zip(columns[x], columns[y]))
    xs = [p[0] for p in pairs]
    ys = [p[1] for p in pairs]
    if reference is not None:
        ref = dict(zip(reference[x], reference[y]))
        out_x, out_y = [], []
        for xv, yv in zip(xs, ys):
            match = [r for k, r in ref.items() if math.isclose(k, xv, rel_tol=1e-9, abs_tol=1e-9)]
            if match and match[0] != 0:
                out_x.append(xv)
                out_y.append(yv / match[0])
        xs, ys = out_x, out_y
    if use_abs:
        ys = [abs(v) for v in ys]
    if normalize == "first" and ys:
        base = ys[0]
        ys = [v / base if base else float("nan") for v in ys]
    elif normalize == "max" and ys:
        base = max(abs(v) for v in ys)
        ys = [v / base if base else float("nan") for v in ys]
    elif isinstance(normalize, (int, float)) and ys:
        match = [v for xv, v in zip(xs, ys) if math.isclose(xv, normalize, rel_tol=1e-9, abs_tol=1e-9)]
        if not match:
            raise SystemExit(f"plot_pairs: no row at {x} = {normalize} to normalise by")
        ys = [v / match[0] if match[0] else float("nan") for v in ys]
    ys = [v * scale for v in ys]
    return xs, ys


def mask_for_log(ys):
    """Non-positive values cannot be drawn on a log axis: make them gaps, not a crash."""
    return [v if v > 0 else float("nan") for v in ys]


def draw_panel(ax, panel, load):
    """Draws one panel. `panel` is a dict (figures.json schema, see figures.json's _doc);
    `load(name)` returns the columns of a series' CSV."""
    x = panel["x"]
    ys = panel["y"] if isinstance(panel["y"], list) else [panel["y"]]
    yscale = panel.get("yscale", "linear")
    use_abs = panel.get("abs", False)
    normalize = panel.get("normalize")
    scale = panel.get("scale", 1.0)
    where = panel.get("where", {})
    styles = panel.get("styles", {})
    drawn = 0
    for series in panel["series"]:
        columns = select_rows(load(series["csv"]), {**where, **series.get("where", {})})
        reference = None
        if "ratio_to" in series:
            reference = select_rows(load(series["ratio_to"]), {**where, **series.get("where", {})})
        groups = [(None, columns)]
        if series.get("group_by"):
            groups = split_by(columns, series["group_by"])
        for group_value, sub in groups:
            for ycol in (series.get("y") or ys):
                xs, yv = curve(sub, x, ycol, use_abs, normalize, scale, reference)
                if yscale == "log":
                    yv = mask_for_log(yv)
                label = series.get("label", "")
                if len(series.get("y") or ys) > 1:
                    part = SHORT_NAMES.get(ycol, ycol)
                    label = f"{label}: {part}" if label else part
                if group_value is not None:
                    suffix = f"{series['group_by']} = {group_value:g}"
                    label = f"{label}, {suffix}" if label else suffix
                style = dict(series.get("style", {}))
                style.update(styles.get(ycol, {}))
                style.setdefault("linewidth", 1.6)
                ax.plot(xs, yv, label=label or None, **style)
                drawn += 1
    if yscale == "symlog":
        ax.set_yscale("symlog", linthresh=panel.get("linthresh", 1e-12))
    else:
        ax.set_yscale(yscale)
    for line in panel.get("hlines", []):
        ax.axhline(line["y"], color=line.get("color", "0.4"), linestyle=line.get("linestyle", ":"),
                   linewidth=1.0, label=line.get("label"))
    for line in panel.get("vlines", []):
        ax.axvline(line["x"], color=line.get("color", "0.4"), linestyle=line.get("linestyle", ":"),
                   linewidth=1.0, label=line.get("label"))
    if "xlim" in panel:
        ax.set_xlim(*panel["xlim"])
    if "ylim" in panel:
        ax.set_ylim(*panel["ylim"])
    ax.set_xlabel(panel.get("xlabel", COLUMN_LABELS.get(x, x)))
    default_y = COLUMN_LABELS.get(ys[0], ys[0]) if len(ys) == 1 else "force (N)"
    if use_abs and "ylabel" not in panel:
        default_y = "|" + default_y + "|"
    ax.set_ylabel(panel.get("ylabel", default_y))
    if panel.get("title"):
        ax.set_title(panel["title"], fontsize=10)
    ax.grid(True, which="major", alpha=0.35)
    if yscale == "log":
        ax.grid(True, which="minor", alpha=0.12)
    if drawn > 1 or panel.get("hlines") or panel.get("vlines"):
        ax.legend(fontsize=panel.get("legend_fontsize", 8), loc=panel.get("legend", "best"))
    return drawn


def make_figure(spec, load, out_path):
    panels = spec.get("panels") or [spec]
    ncols = spec.get("ncols", len(panels))
    nrows = math.ceil(len(panels) / ncols)
    width, height = spec.get("size", [5.4 * ncols, 4.2 * nrows])
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False)
    for k, panel in enumerate(panels):
        draw_panel(axes[k // ncols][k % ncols], panel, load)
    for k in range(len(panels), nrows * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    if spec.get("suptitle"):
        fig.suptitle(spec["suptitle"], fontsize=11)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
    fig.savefig(out_path, dpi=spec.get("dpi", 130))
    plt.close(fig)
    print(f"plot_pairs: wrote {out_path}")


def cached_loader(resolve):
    cache = {}

    def load(name):
        path = resolve(name)
        if path not in cache:
            if not os.path.exists(path):
                raise SystemExit(f"plot_pairs: missing {path} (run scripts/make-pair-figures.sh)")
            cache[path] = read_csv(path)
        return cache[path]

    return load


def run_table(args):
    with open(args.figures) as handle:
        table = json.load(handle)

    def resolve(scenario):
        name = scenario[:-5] if scenario.endswith(".yaml") else scenario
        return os.path.join(args.runs, name, "pair.csv")

    load = cached_loader(resolve)
    wanted = set(args.only or [])
    made = 0
    for spec in table["figures"]:
        if wanted and spec["name"] not in wanted:
            continue
        panels = spec.get("panels") or [spec]
        for panel in panels:
            for series in panel["series"]:
                series.setdefault("csv", series.get("scenario"))
        make_figure(spec, load, os.path.join(args.outdir, spec["out"]))
        made += 1
    if wanted and made != len(wanted):
        known = ", ".join(s["name"] for s in table["figures"])
        raise SystemExit(f"plot_pairs: unknown figure in {sorted(wanted)}; known: {known}")


def parse_where(items):
    where = {}
    for item in items or []:
        name, _, value = item.partition("=")
        if not value:
            raise SystemExit(f"plot_pairs: --where needs NAME=VALUE, got {item!r}")
        where[name] = float(value)
    return where


def run_adhoc(args):
    if not args.csv:
        raise SystemExit("plot_pairs: give pair.csv files, or --figures TABLE")
    labels = args.label or []
    if labels and len(labels) != len(args.csv):
        raise SystemExit("plot_pairs: give one --label per CSV file (or none)")
    series = []
    for k, path in enumerate(args.csv):
        entry = {"csv": path, "label": labels[k] if labels else
                 (os.path.basename(os.path.dirname(os.path.abspath(path))) if len(args.csv) > 1 else "")}
        if args.group_by:
            entry["group_by"] = args.group_by
        if args.ratio_to:
            entry["ratio_to"] = args.ratio_to
        series.append(entry)
    panel = {"x": args.x, "y": args.y or ["F_net_N"], "series": series, "abs": args.abs,
             "yscale": args.yscale, "where": parse_where(args.where), "scale": args.scale}
    if args.normalize:
        panel["normalize"] = (args.normalize if args.normalize in ("first", "max")
                              else float(args.normalize))
    if args.linthresh:
        panel["linthresh"] = args.linthresh
    for key in ("title", "xlabel", "ylabel"):
        if getattr(args, key):
            panel[key] = getattr(args, key)
    if args.xlim:
        panel["xlim"] = args.xlim
    if args.ylim:
        panel["ylim"] = args.ylim
    panel["hlines"] = [{"y": v} for v in args.hline or []]
    panel["vlines"] = [{"x": v} for v in args.vline or []]
    make_figure(panel, cached_loader(lambda p: p), args.out)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", nargs="*", help="pair.csv files (ad hoc mode)")
    parser.add_argument("--label", action="append", help="legend label, once per CSV, in order")
    parser.add_argument("--x", default="theta_deg", help="x column (theta_deg or gap_nm)")
    parser.add_argument("--y", action="append",
                        help="y column, repeatable (F_dl_N, F_vdw_N, F_mech_N, F_net_N, F1z_N, ...)")
    parser.add_argument("--abs", action="store_true", help="plot |F|")
    parser.add_argument("--yscale", default="linear", choices=["linear", "log", "symlog"])
    parser.add_argument("--linthresh", type=float, help="linear range of --yscale symlog")
    parser.add_argument("--normalize",
                        help="first | max | X: divide by the value at the smallest x, by the "
                             "largest |value|, or by the value at x = X")
    parser.add_argument("--scale", type=float, default=1.0, help="multiply y (e.g. 1e9 for nN)")
    parser.add_argument("--ratio-to", help="divide every curve by this CSV's same column (matched on x)")
    parser.add_argument("--where", action="append", help="keep rows with NAME=VALUE, repeatable")
    parser.add_argument("--group-by", help="one curve per distinct value of this column")
    parser.add_argument("--title")
    parser.add_argument("--xlabel")
    parser.add_argument("--ylabel")
    parser.add_argument("--xlim", type=float, nargs=2)
    parser.add_argument("--ylim", type=float, nargs=2)
    parser.add_argument("--hline", type=float, action="append", help="horizontal reference line")
    parser.add_argument("--vline", type=float, action="append", help="vertical reference line")
    parser.add_argument("--out", default="pair.png", help="output PNG (ad hoc mode)")
    parser.add_argument("--figures", help="figure table (tools/plot/figures.json)")
    parser.add_argument("--runs", default="build/pair-figures",
                        help="folder with one run folder per scenario (table mode)")
    parser.add_argument("--outdir", default="docs/figures", help="PNG folder (table mode)")
    parser.add_argument("--only", action="append", help="make only this figure (table mode)")
    args = parser.parse_args(argv)
    if args.figures:
        run_table(args)
    else:
        run_adhoc(args)


if __name__ == "__main__":
    sys.exit(main())
