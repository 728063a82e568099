#!/usr/bin/python3
"""The numbers quoted in docs/pair-figures.md, measured from the pair-figure runs.

    /usr/bin/python3 tools/plot/pair_numbers.py [--runs build/pair-figures]

Reads the run folders written by scripts/make-pair-figures.sh (one per scenario under
scenarios/pairs/, named like the scenario without .yaml) and prints a Markdown report:
double-layer decay with distance and angle, band-sum error against exact integration, the
jump of van der Waals at the 73 deg switch, and the shape of the Figure 9 net force.
Standard library only.
"""

import argparse
import csv
import math
import os
import sys


def load(runs, name):
    path = os.path.join(runs, name, "pair.csv")
    if not os.path.exists(path):
        raise SystemExit(f"pair_numbers: missing {path} (run scripts/make-pair-figures.sh)")
    with open(path, newline="") as handle:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(handle)]


def value_at(rows, x, xv, y):
    for row in rows:
        if math.isclose(row[x], xv, rel_tol=1e-9, abs_tol=1e-9):
            return row[y]
    raise SystemExit(f"pair_numbers: no row with {x} = {xv}")


def series(rows, x, y):
    pairs = sorted((r[x], r[y]) for r in rows)
    return [p[0] for p in pairs], [p[1] for p in pairs]


def first_below(xs, ys, fraction, base):
    """Smallest x (linearly interpolated in log y) where |y| / |base| falls below fraction."""
    threshold = fraction * abs(base)
    for i in range(1, len(xs)):
        a, b = abs(ys[i - 1]), abs(ys[i])
        if a >= threshold > b:
            if a > 0 and b > 0:
                t = (math.log(threshold) - math.log(a)) / (math.log(b) - math.log(a))
            else:
                t = 0.0
            return xs[i - 1] + t * (xs[i] - xs[i - 1])
    return None


def fmt(value, digits=3):
    return "n/a" if value is None else f"{value:.{digits}g}"


def section(title):
    print(f"\n### {title}\n")


def dl_vs_distance(runs):
    section("Double layer vs net distance (Fig. 5b runs, A over B, theta = 0)")
    print("| psi0 | Debye convention | DL(10 nm) / DL(1 nm) | DL(15 nm) / DL(1 nm) | d_n where DL < 1e-3 DL(1 nm) |")
    print("|---|---|---|---|---|")
    for psi in (50, 100, 150, 200):
        for suffix, conv in (("", "SI"), ("-paper-eq3", "paper Eq. 3")):
            name = f"fig5b/psi{psi}mV{suffix}"
            if not os.path.exists(os.path.join(runs, name)):
                continue
            rows = load(runs, name)
            xs, ys = series(rows, "gap_nm", "F_dl_N")
            at1 = value_at(rows, "gap_nm", 1.0, "F_dl_N")
            at10 = value_at(rows, "gap_nm", 10.0, "F_dl_N")
            at15 = value_at(rows, "gap_nm", 15.0, "F_dl_N")
            cross = first_below([x for x in xs if x >= 1.0], [y for x, y in zip(xs, ys) if x >= 1.0], 1e-3, at1)
            print(f"| {psi} mV | {conv} | {at10 / at1:.4f} | {at15 / at1:.4f} | "
                  f"{fmt(cross) + ' nm' if cross else 'not within 15 nm'} |")


def dl_vs_angle(runs):
    section("Double layer vs inclination: theta where DL < 1e-3 of its theta = 0 value (d_n = 1 nm)")
    print("| run | DL(theta = 0) [N] | DL(7 deg)/DL(0) | DL(10 deg)/DL(0) | DL(20 deg)/DL(0) | theta at 1e-3 |")
    print("|---|---|---|---|---|---|")
    names = [f"fig4/bands{n}" for n in (2, 4, 8, 16, 32)] + ["fig4/exact", "fig4/exact-paper-eq3",
                                                              "fig4/exact-unaligned"]
    names += [f"fig5a/psi{p}mV" for p in (50, 100, 150, 200)]
    names += [f"fig5a/psi{p}mV-paper-eq3" for p in (50, 200)]
    for name in names:
        if not os.path.exists(os.path.join(runs, name)):
            continue
        rows = load(runs, name)
        xs, ys = series(rows, "theta_deg", "F_dl_N")
        base = value_at(rows, "theta_deg", 0.0, "F_dl_N")
        cross = first_below(xs, ys, 1e-3, base)
        r7 = value_at(rows, "theta_deg", 7.0, "F_dl_N") / base
        r10 = value_at(rows, "theta_deg", 10.0, "F_dl_N") / base
        r20 = value_at(rows, "theta_deg", 20.0, "F_dl_N") / base
        print(f"| {name} | {base:.4g} | {r7:.3g} | {r10:.3g} | {r20:.3g} | "
              f"{fmt(cross) + ' deg' if cross else 'not within 20 deg'} |")


def band_error(runs):
    section("Band sums (N_x = 8) / exact integration, d_n = 1 nm")
    print("| pair (runs) | theta | DL bands/exact | vdW bands/exact |")
    print("|---|---|---|---|")
    cases = [("A over B (fig8a/A1e-19J-*)", "fig8a/A1e-19J-bands8", "fig8a/A1e-19J-exact", (2, 10, 45, 60, 72.95)),
             ("B over C (fig4/bands8, fig4/exact)", "fig4/bands8", "fig4/exact", (2, 10, 20))]
    for label, bands, exact, angles in cases:
        rb, re = load(runs, bands), load(runs, exact)
        for theta in angles:
            out = []
            for col in ("F_dl_N", "F_vdw_N"):
                b = value_at(rb, "theta_deg", theta, col)
                e = value_at(re, "theta_deg", theta, col)
                out.append(f"{b / e:.3g}" if e else "n/a")
            print(f"| {label} | {theta:g} deg | {out[0]} | {out[1]} |")
    print("\nB over C, other N_x (vdW bands/exact at 2, 10, 20 deg):\n")
    print("| N_x | 2 deg | 10 deg | 20 deg | DL at 10 deg | DL at 20 deg |")
    print("|---|---|---|---|---|---|")
    re = load(runs, "fig4/exact")
    for n in (2, 4, 8, 16, 32):
        rb = load(runs, f"fig4/bands{n}")
        v = [value_at(rb, "theta_deg", t, "F_vdw_N") / value_at(re, "theta_deg", t, "F_vdw_N") for t in (2, 10, 20)]
        d = [value_at(rb, "theta_deg", t, "F_dl_N") / value_at(re, "theta_deg", t, "F_dl_N") for t in (10, 20)]
        print(f"| {n} | " + " | ".join(f"{x:.3g}" for x in v + d) + " |")


def vdw_switch(runs):
    section("Van der Waals at the 73 deg switch (Fig. 8a runs, A over B, d_n = 1 nm)")
    print("| run | F(72.95) [N] | F(73.00) [N] | F(73.05) [N] | jump F(73.05)/F(72.95) | F(0) [N] | "
          "max F(theta)/F(0) in 10-80 deg | theta of min |F| |")
    print("|---|---|---|---|---|---|---|---|")
    for a in ("0.5e-19", "1e-19", "2e-19"):
        for scheme in ("bands8", "exact"):
            name = f"fig8a/A{a}J-{scheme}"
            rows = load(runs, name)
            f = {t: abs(value_at(rows, "theta_deg", t, "F_vdw_N")) for t in (72.95, 73.0, 73.05, 0.0)}
            xs, ys = series(rows, "theta_deg", "F_vdw_N")
            mid = [abs(y) for x, y in zip(xs, ys) if 10 <= x <= 80]
            imin = min(range(len(ys)), key=lambda i: abs(ys[i]))
            print(f"| {name} | {f[72.95]:.4g} | {f[73.0]:.4g} | {f[73.05]:.4g} | {f[73.05] / f[72.95]:.3g} | "
                  f"{f[0.0]:.4g} | {max(mid) / f[0.0]:.3g} | {xs[imin]:g} deg |")
    rows = load(runs, "fig8a/A1e-19J-exact")
    xs, ys = series(rows, "theta_deg", "F_vdw_N")
    f90 = abs(value_at(rows, "theta_deg", 90.0, "F_vdw_N"))
    f80 = abs(value_at(rows, "theta_deg", 80.0, "F_vdw_N"))
    print(f"\nExact, A = 1e-19 J: |F(80)| = {f80:.3g} N, |F(90)| = {f90:.3g} N, "
          f"F(90)/F(0) = {f90 / abs(ys[0]):.3g}; all values finite: "
          f"{all(math.isfinite(y) for y in ys)}.")
    rows = load(runs, "fig8b/A1e-19J")
    xs, ys = series(rows, "gap_nm", "F_vdw_N")
    at1 = value_at(rows, "gap_nm", 1.0, "F_vdw_N")
    at10 = value_at(rows, "gap_nm", 10.0, "F_vdw_N")
    cross = first_below([x for x in xs if x >= 1], [y for x, y in zip(xs, ys) if x >= 1], 1e-2, at1)
    print(f"Fig. 8b (A over B, theta = 0): vdW(10 nm)/vdW(1 nm) = {at10 / at1:.3g}; "
          f"below 1% of vdW(1 nm) from d_n = {fmt(cross)} nm.")


def fig9(runs):
    section("Figure 9 shape (A over C, theta = 0, d_m = 1.0 nm, K_n = 60 N/m)")
    print("| run | net at d_m [N] | repulsive hump (max net, d_n) | net = 0 at d_n | "
          "well (min net for d_n >= d_m, d_n) | DL/|vdW| at 1 nm, 2 nm | net at 0.5 nm [N] |")
    print("|---|---|---|---|---|---|---|")
    for tag in ("paper-default", "paper-eq3", "psi200mV", "psi200mV-paper-eq3", "table1-0.16M"):
        name = f"fig9/{tag}"
        if not os.path.exists(os.path.join(runs, name)):
            continue
        rows = load(runs, name)
        xs, net = series(rows, "gap_nm", "F_net_N")
        _, dl = series(rows, "gap_nm", "F_dl_N")
        _, vdw = series(rows, "gap_nm", "F_vdw_N")
        above = [i for i, x in enumerate(xs) if x >= 1.0 - 1e-9]
        ihump = max(above, key=lambda i: net[i])
        hump = f"{net[ihump]:.3g} N at {xs[ihump]:g} nm" if net[ihump] > 0 else "none (net < 0 throughout)"
        zeros = [xs[i - 1] + (xs[i] - xs[i - 1]) * net[i - 1] / (net[i - 1] - net[i])
                 for i in range(1, len(xs)) if (net[i - 1] < 0) != (net[i] < 0)]
        iwell = min(above, key=lambda i: net[i])
        i1 = xs.index(min(xs, key=lambda x: abs(x - 1.0)))
        i2 = xs.index(min(xs, key=lambda x: abs(x - 2.0)))
        print(f"| {name} | {value_at(rows, 'gap_nm', 1.0, 'F_net_N'):.3g} | {hump} | "
              f"{', '.join(f'{z:.3g} nm' for z in zeros) or 'none'} | "
              f"{net[iwell]:.3g} N at {xs[iwell]:g} nm | "
              f"{dl[i1] / abs(vdw[i1]):.3g}, {dl[i2] / abs(vdw[i2]):.3g} | {net[0]:.3g} |")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", default="build/pair-figures")
    args = parser.parse_args(argv)
    print("## Pair-figure numbers (tools/plot/pair_numbers.py)")
    dl_vs_distance(args.runs)
    dl_vs_angle(args.runs)
    band_error(args.runs)
    vdw_switch(args.runs)
    fig9(args.runs)


if __name__ == "__main__":
    sys.exit(main())
