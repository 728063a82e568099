#!/usr/bin/python3
"""Compare `claydem pair` with the independent Python reference (pair_reference.py).

usage: /usr/bin/python3 test_pair_reference.py PATH/TO/claydem [--keep DIR] [--only N,M,...]
                                                                  [--boundary]

First validates the reference itself (closed forms of SPEC 5, brute-force volume quadrature,
an mpmath cross-check of phi_m when mpmath is installed). Then, for every case,
writes each case as a pair YAML into a temporary folder, runs `claydem pair FILE --out DIR`,
reads DIR/pair.csv (and DIR/pair_details.csv for d_n and the vdW scheme) and compares every
column with the reference. A value passes if
    |a - b| <= 3e-5 * max(|a|, |b|) + floor,
floor = 1e-6 * (row's largest |force|) for force columns and 1e-6 * (row's largest |force|) *
1 um for torque columns, so that components that are zero by symmetry compare sensibly.
Exit status 0 on agreement, 1 on any mismatch or failed self-check, 2 on a usage or
case-design error. --boundary runs only rows exactly at a switch angle instead (see
BOUNDARY_CASES); --keep DIR keeps the YAML and claydem output.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True   # keep the source tree clean
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")   # small arrays: threads only cost
import numpy as np            # noqa: E402
import yaml                   # noqa: E402
import pair_reference as ref  # noqa: E402

REL = 3e-5
FLOOR = 1e-6
LEVER = 1e-6   # m: torque floor = FLOOR * max|F| * LEVER

# ----------------------------------------------------------------------------- shapes (um)
A4 = [[0.00, 0.00], [0.55, 0.06], [0.50, 0.52], [0.04, 0.46]]
B7 = [[0.28, 0.00], [0.17, 0.21], [-0.05, 0.29], [-0.25, 0.14], [-0.27, -0.09], [-0.10, -0.26],
      [0.15, -0.24]]
C5 = [[0.27, 0.05], [0.03, 0.30], [-0.24, 0.09], [-0.17, -0.23], [0.14, -0.25]]
H6 = [[0.30, -0.05], [0.22, 0.20], [-0.05, 0.28], [-0.30, 0.08], [-0.22, -0.20], [0.06, -0.27]]
T3 = [[0.00, 0.00], [0.60, 0.05], [0.20, 0.50]]


def octagon(stretch_x=1.0, stretch_y=1.0, area=0.64, phase_deg=0.0):
    """8 points on a circle, stretched, scaled to `area` (um^2) -- the SPEC 2 template recipe."""
    a = np.radians(phase_deg) + np.arange(8) * np.pi / 4
    p = np.c_[np.cos(a) * stretch_x, np.sin(a) * stretch_y]
    a0 = ref.poly_area_centroid(p)[0]
    p *= math.sqrt(area / a0)
    return [[round(float(x), 6), round(float(y), 6)] for x, y in p]


O8X = octagon(stretch_x=1.2)                       # aspect 1.2 along x, 0.64 um^2
O8Y = octagon(stretch_y=1.3, area=0.30, phase_deg=10.0)

SALT_PAPER = {"temperature": "293 K", "concentration": "0.0015 mol/L", "valence": 1,
              "relative_permittivity": 80.1, "surface_potential": "50 mV",
              "hamaker": "1e-19 J", "debye_convention": "si"}


def plate(poly, t, unit="um"):
    d = {"polygon": poly, "thickness": t}
    if unit is not None:
        d["polygon_unit"] = unit
    return d


def case(name, p1, p2, thetas, gaps, spin=None, offset=None, medium=None, interaction=None):
    pair = {"platelet_1": p1, "platelet_2": p2}
    if spin is not None:
        pair["spin_1"] = spin
    if offset is not None:
        pair["offset"] = offset
    pair["theta_deg"] = thetas
    pair["gap_nm"] = gaps
    doc = {"pair": pair}
    if medium:
        doc["medium"] = medium
    if interaction:
        doc["interaction"] = interaction
    return name, doc


ALL_THETA = [0, 0.3, 2, 10, 45, 72, 80, 90]

CASES = [
    case("B7/C5 aligned, exact, default medium", plate(B7, "0.06 um"), plate(C5, "60 nm"),
         [0, 0.3, 2, 10], [0.5, 1.5, 4], spin="320 deg", offset=[-0.03, 0],
         interaction={"integration": "exact"}),
    case("B7/C5 aligned, bands 8", plate(B7, "0.06 um"), plate(C5, "60 nm"),
         [0, 0.3, 2, 10], [0.5, 1.5, 4], spin="320 deg", offset=[-0.03, 0],
         interaction={"integration": "bands", "bands": 8}),
    case("B7/C5 aligned, bands 3, large angles", plate(B7, "0.06 um"), plate(C5, "60 nm"),
         [45, 72, 80, 90], [0.9, 1.5, 4], spin="320 deg", offset=[-0.03, 0],
         interaction={"integration": "bands", "bands": 3}),
    case("A4/B7 aligned, paper 2.1 medium, d_m 1.0, exact", plate(A4, "60 nm"),
         plate(B7, "60 nm"), [0, 2, 10, 45, 72, 80], [1.0, 4, 9], spin="220 deg",
         offset=[-0.06, 0], medium=SALT_PAPER,
         interaction={"integration": "exact", "mechanical_gap": "1.0 nm"}),
    case("A4/C5 fig9-like, 200 mV, K_n 60 N/m, bands 8", plate(A4, "0.06 um"),
         plate(C5, "0.06 um"), [0], [0.5, 0.9, 1.5, 4, 9, 12],
         medium=dict(SALT_PAPER, surface_potential="200 mV"),
         interaction={"integration": "bands", "bands": 8, "mechanical_gap": "1.0 nm",
                      "contact": {"normal_stiffness": "60 N/m"}}),
    case("O8x/O8x all angles, paper_eq3, exact, 40 nm", plate(O8X, "40 nm"), plate(O8X, "40 nm"),
         ALL_THETA, [1.5], spin="10 deg", offset=[0.05, 0.02],
         medium={"debye_convention": "paper_eq3"}, interaction={"integration": "exact"}),
    case("O8x/O8x gap 0.5, bands 8, E-based K_n, half_thickness", plate(O8X, "40 nm"),
         plate(O8X, "50 nm"), [0, 0.3, 2, 10, 45, 72, 80], [0.5], spin="10 deg",
         offset=[0.05, 0.02],
         interaction={"integration": "bands", "bands": 8,
                      "contact": {"modulus": "10 MPa", "radius": "half_thickness"}}),
    case("H6/O8y corner overhang, high salt, exact", plate(H6, "50 nm"), plate(O8Y, "45 nm"),
         [2, 10, 45], [0.5, 4], spin="33 deg", offset=[0.05, 0.02],
         medium={"concentration": "0.64 mol/L"}, interaction={"integration": "exact"}),
    case("C5/H6 v=2, 300 K, low salt, bands 3", plate(C5, "0.05 um"), plate(H6, "55 nm"),
         [0.3, 10, 80, 90], [0.9, 9], spin="75 deg", offset=[0.01, -0.02],
         medium={"temperature": "300 K", "concentration": "0.001 mol/L", "valence": 2,
                 "relative_permittivity": 78.5, "surface_potential": "100 mV",
                 "hamaker": "2.2e-20 J"},
         interaction={"integration": "bands", "bands": 3}),
    case("T3/B7 triangle, exact, equal_area_disc", plate(T3, "45 nm"), plate(B7, "60 nm"),
         [0, 2, 72], [0.5, 1.5], spin="200 deg", offset=[0.0, 0.02],
         interaction={"integration": "exact", "contact": {"radius": "equal_area_disc"}}),
    case("B7/A4 spin 17, bands 8, mixed thickness", plate(B7, "45 nm"), plate(A4, "55 nm"),
         [0, 0.3, 2, 10], [0.5, 0.9, 1.5], spin="17 deg", offset=[0.04, -0.025],
         interaction={"integration": "bands", "bands": 8}),
    case("B7/C5 skip options", plate(B7, "0.06 um"), plate(C5, "60 nm"), [2, 10, 45, 80],
         [1.5], spin="320 deg", offset=[-0.03, 0],
         interaction={"integration": "exact", "skip_dl_above": "5 deg",
                      "skip_vdw_between": ["20 deg", "60 deg"]}),
    case("B7/C5 switch angle 60 deg", plate(B7, "0.06 um"), plate(C5, "60 nm"), [45, 72],
         [1.5, 4], spin="320 deg", offset=[-0.03, 0],
         interaction={"integration": "exact", "vdw_switch_angle": "60 deg"}),
    case("O8x/C5 partial overlap, offset -0.2 um", plate(O8X, "50 nm"), plate(C5, "60 nm"),
         [0, 2, 10, 45], [0.9, 4], spin="33 deg", offset=[-0.2, 0.02],
         interaction={"integration": "exact"}),
    case("C5 in nm (clockwise) over A4 in bare metres", plate(
        [[x * 1000, y * 1000] for x, y in C5[::-1]], "50 nm", unit="nm"),
         plate([[x * 1e-6, y * 1e-6] for x, y in A4], "4.5e-8", unit=None),
         [0, 2, 45], [1.5], spin="1.2 rad", interaction={"integration": "exact"}),
    case("parallel_tolerance 0.25 deg at theta 0.3", plate(B7, "0.06 um"), plate(C5, "60 nm"),
         [0.3, 2], [0.5], spin="320 deg", offset=[-0.03, 0],
         interaction={"integration": "exact", "parallel_tolerance": "0.25 deg"}),
    case("no cut-off gap (d_m = 0)", plate(A4, "60 nm"), plate(B7, "60 nm"), [0, 2, 10],
         [0.5, 1.5], spin="220 deg", offset=[-0.06, 0],
         interaction={"integration": "exact", "mechanical_gap": "0 nm"}),
    case("sweeps as {from,to,count}, cutoff 15 nm", plate(O8Y, "45 nm"), plate(O8X, "40 nm"),
         {"from": 0, "to": 10, "count": 3}, {"from": 0.9, "to": 12, "count": 3},
         spin="123 deg", offset=[0.03, 0.05], medium={"concentration": "0.02 mol/L"},
         interaction={"integration": "exact", "cutoff": "15 nm"}),
    case("high salt paper_eq3, bands 8, thin over thick", plate(H6, "40 nm"),
         plate(O8X, "60 nm"), [0.3, 2], [0.5, 0.9], spin="45 deg", offset=[-0.05, 0.04],
         medium={"concentration": "0.64 mol/L", "debye_convention": "paper_eq3"},
         interaction={"integration": "bands", "bands": 8, "contact": {"normal_stiffness": "60 N/m"}}),
    case("O8x/A4 spin 123, overhang, exact", plate(O8X, "50 nm"), plate(A4, "40 nm"),
         [2, 10, 45], [0.9, 4, 9], spin="123 deg", offset=[-0.1, 0.02],
         medium={"surface_potential": "150 mV", "concentration": "0.05 mol/L"},
         interaction={"integration": "exact", "mechanical_gap": "1.0 nm"}),
    case("overlapping solids, parallel rule, exact", plate(B7, "0.06 um"), plate(C5, "60 nm"),
         [0, 0.3], [-0.5, -3], spin="320 deg", offset=[-0.03, 0],
         interaction={"integration": "exact"}),
    case("overlapping solids, A4/C5, bands 8, K_n 60 N/m", plate(A4, "0.06 um"),
         plate(C5, "0.06 um"), [0], [-1, -10], medium=dict(SALT_PAPER, surface_potential="200 mV"),
         interaction={"integration": "bands", "bands": 8, "mechanical_gap": "1.0 nm",
                      "contact": {"normal_stiffness": "60 N/m"}}),
    case("side by side at theta 0: I empty, contact from closest points", plate(A4, "0.06 um"),
         plate(C5, "0.06 um"), [0, 0.3], [0.3, 2], offset=[0.5106519344194623, 0],
         interaction={"integration": "exact"}),
    case("cuboid over platelet 2's rim: footprint fraction 0.06-0.38", plate(C5, "60 nm"),
         plate(B7, "60 nm"), [80, 85, 90], [1, 3], offset=[0.25, 0],
         interaction={"integration": "exact"}),
    case("cuboid over platelet 2's rim: footprint fraction 0-0.21", plate(C5, "60 nm"),
         plate(B7, "60 nm"), [80, 85, 90], [1, 3], offset=[0.27, 0],
         interaction={"integration": "exact"}),
    case("edge on a face, closest points not unique: the contact region's centroid",
         plate(A4, "50 nm"), plate(B7, "60 nm"), [90, 45], [0.3, 0.8], spin="0 deg",
         interaction={"integration": "exact"}),
    case("edge on a face, contact at the closest points (SPEC 8 literally)",
         plate(A4, "50 nm"), plate(B7, "60 nm"), [0, 0.3, 45], [0.3, 0.8], spin="10 deg",
         offset=[0.02, 0.01],
         interaction={"integration": "exact", "contact": {"point": "closest_points"}}),
    case("bands 1", plate(C5, "50 nm"), plate(B7, "60 nm"), [0.3, 10], [0.9],
         spin="290 deg", interaction={"integration": "bands", "bands": 1}),
    case("bands 300", plate(C5, "50 nm"), plate(B7, "60 nm"), [2, 10], [0.9],
         spin="290 deg", interaction={"integration": "bands", "bands": 300}),
    case("B7/C5 bands 8, all angles, paper medium", plate(B7, "0.06 um"), plate(C5, "60 nm"),
         ALL_THETA, [0.9], spin="320 deg", offset=[-0.03, 0], medium=SALT_PAPER,
         interaction={"integration": "bands", "bands": 8}),
]

# Boundary cases (only with --boundary): rows exactly at a switch angle, where SPEC's wording
# ("exceeds", "below") decides; not part of the regular comparison.
BOUNDARY_CASES = [
    case("theta exactly at vdw_switch_angle 73 deg (SPEC 6: cuboid only when theta exceeds it)",
         plate(B7, "0.06 um"), plate(C5, "0.06 um"), [72.999999, 73, 73.000001], [0.5, 1.5],
         spin="320 deg", offset=[-0.03, 0]),
]


# ----------------------------------------------------------------------------- self-checks
def _cfg(p1, t1, p2, t2, spin="0 deg", offset=(0, 0), medium=None, interaction=None):
    doc = {"pair": {"platelet_1": plate(p1, t1), "platelet_2": plate(p2, t2), "spin_1": spin,
                    "offset": list(offset), "theta_deg": [0], "gap_nm": [1]}}
    if medium:
        doc["medium"] = medium
    if interaction:
        doc["interaction"] = interaction
    return ref.Config(doc)


def self_checks():
    """Validate the reference itself against closed forms and brute-force quadrature (SPEC 4-6
    accuracy checks). Returns a list of failures."""
    fails = []

    def check(name, err, tol):
        if not (abs(err) <= tol):
            fails.append("%s: error %.3g > %.3g" % (name, err, tol))

    # PB: large-zeta asymptote joins the direct solution; optional mpmath cross-check of the
    # defining integral under a different substitution (phi = phi_m + s^2)
    for phi0 in (1.98, 7.92, 12.0):
        pb = ref.MidplanePotential(phi0)
        z = np.array([24.9])
        check("phi_m asymptote at zeta 24.9, phi0 %g" % phi0,
              pb.phim(z)[0] / (8 * math.tanh(phi0 / 4) * math.exp(-24.9)) - 1, 1e-9)
    try:
        import mpmath as mp
        mp.mp.dps = 30
        for phi0 in (1.98, 7.92):
            pb = ref.MidplanePotential(phi0)
            for zeta in (0.02, 0.7, 3.0, 12.0):
                pm = mp.mpf(float(pb.phim(np.array([zeta]))[0]))
                S = mp.sqrt(phi0 - pm)
                g = lambda s: 2 * s / mp.sqrt(4 * mp.sinh((2 * pm + s * s) / 2) * mp.sinh(s * s / 2))
                pts = [0] + [S * mp.mpf(10) ** (-k) for k in range(10, 0, -1)] + [S]
                check("phi_m(%g; %g) vs mpmath" % (zeta, phi0), float(mp.quad(g, pts)) - zeta,
                      1e-10 * max(1.0, zeta))
    except ImportError:
        pass

    # SPEC 5 check: parallel, fully overlapping platelets, any N_x
    small = [[0, 0], [0.2, 0], [0.2, 0.15], [0, 0.15]]
    for mode in ("exact", "bands"):
        for h in (0.5, 1.5, 4.0):
            cfg = _cfg(small, "45 nm", O8X, "60 nm", interaction={"integration": mode, "bands": 5,
                                                                 "mechanical_gap": "0 nm"})
            r = ref.Snapshot(cfg, 0.0, h).compute()
            S, A, t1, t2 = 0.2 * 0.15 * 1e6, 1e-19, 45.0, 60.0
            F = A * S / (6 * math.pi) * (h ** -3 - (h + t1) ** -3 - (h + t2) ** -3
                                        + (h + t1 + t2) ** -3) * 1e9
            check("parallel-plate vdW, %s, h %g" % (mode, h), r["F_vdw_N"] / -F - 1, 1e-10)

    # SPEC 5 band closed form A l_i/(12 pi sin theta)[g(d2)-g(d1)-g(d4)+g(d3)] vs the reference's
    # band quadrature; SPEC 3: bands -> exact like N^-2
    cfg = _cfg(B7, "60 nm", C5, "50 nm", spin="320 deg", offset=(-0.03, 0),
               interaction={"integration": "bands", "bands": 8})
    for th in (2.0, 10.0, 45.0):
        s = ref.Snapshot(cfg, th, 1.0)
        s.compute()
        x0, x1 = s.I[:, 0].min(), s.I[:, 0].max()
        w = (x1 - x0) / 8
        for i in (0, 5):
            xa, xb = x0 + i * w, x0 + (i + 1) * w
            xq, wq = ref.graded_rule_linear(xa, xb, s.D_low(xa), s.D_low(xb))
            q = (wq * s._vdw_line(xq, 0.0)[0]).sum()
            d1, d2 = s.D_low(xa), s.D_low(xb)
            d3, d4 = d1 + 60.0, d2 + 60.0
            g = lambda d: d ** -2 - (d + 50.0) ** -2
            cf = abs(g(d2) - g(d1) - g(d4) + g(d3)) / (12 * math.pi * math.sin(math.radians(th))) \
                * 2 * math.pi
            check("band closed form, theta %g band %d" % (th, i), q / cf - 1, 1e-10)
    errs = {}
    for N in (1, 64, 256):
        c = _cfg(B7, "60 nm", C5, "60 nm", spin="320 deg", offset=(-0.03, 0), medium=SALT_PAPER,
                 interaction={"integration": "bands" if N > 1 else "exact", "bands": N})
        r = ref.Snapshot(c, 10.0, 1.0).compute()
        errs[N] = r
    for col in ("F_dl_N", "F_vdw_N"):
        e64 = errs[64][col] / errs[1][col] - 1
        e256 = errs[256][col] / errs[1][col] - 1
        check("bands -> exact like N^-2 (%s: %.2e, %.2e)" % (col, e64, e256),
              abs(e64 / e256 - 16.0), 3.0)

    # brute-force volume quadrature of f: the cuboid (SPEC 6) and platelet 1' (SPEC 5, exact)
    sc = 1e-19 / (2 * math.pi) * 1e9
    for th, spin in ((80.0, "320 deg"), (90.0, "320 deg"), (75.0, "17 deg")):
        c = _cfg(B7, "60 nm", C5, "50 nm", spin=spin, offset=(-0.03, 0))
        s = ref.Snapshot(c, th, 1.0)
        s.compute()
        Fr, M1r, _ = s.vdw_cuboid(0.0)
        E, axes = s.cuboid()
        origin, ax = E.copy(), []
        for e, ln in axes:
            if e @ s.n2 < 0:
                origin, e = origin + ln * e, -e
            ax.append((e, ln))
        h0 = origin @ s.n2 - s.d2
        nodes = [ref.gl_panels(ref.graded_breaks_1d(ln, h0 / max(e @ s.n2, 1e-3), ratio=1.3), 10)
                 for e, ln in ax]
        (a, wa), (b, wb), (cc, wc) = nodes
        Fm, R = 0.0, np.zeros(3)
        for ai, wai in zip(a, wa):
            P = origin + ai * ax[0][0] + b[:, None, None] * ax[1][0] + cc[None, :, None] * ax[2][0]
            D = P @ s.n2 - s.d2
            wf = wai * wb[:, None] * wc[None, :] * (D ** -4 - (D + 50.0) ** -4)
            Fm += wf.sum()
            R += (wf[..., None] * P).sum(axis=(0, 1))
        M1 = np.cross(R - s.P1.c * Fm, -s.n2) * sc * 1e-9
        check("cuboid force vs brute force, theta %g" % th, Fm * sc / np.linalg.norm(Fr) - 1, 1e-9)
        check("cuboid torque vs brute force, theta %g" % th,
              np.abs(M1 - M1r).max() / np.abs(M1r).max(), 1e-8)
    for th in (2.0, 45.0):
        c = _cfg(B7, "60 nm", C5, "50 nm", spin="320 deg", offset=(-0.03, 0), medium=SALT_PAPER)
        s = ref.Snapshot(c, th, 1.0)
        s.compute()
        Fv, M1v, _ = s.vdw_small(0.0)
        x0, x1 = s.I[:, 0].min(), s.I[:, 0].max()
        lowx = x0 if s.h(x0) < s.h(x1) else x1
        xs = np.unique(np.r_[s.I[:, 0], lowx + (x1 + x0 - 2 * lowx) * np.geomspace(1e-7, 1, 300)])
        X, WX = ref.gl_panels(np.sort(xs), 8)
        ylo, yhi = ref.chords(s.I, X)
        yi, wi = np.polynomial.legendre.leggauss(8)
        u, wu = ref.gl_panels(ref.graded_breaks_1d(60.0 / s.c1z, 0.3, ratio=1.3), 8)
        Fm, R = 0.0, np.zeros(3)
        for xk, wxk, lo, hi in zip(X, WX, ylo, yhi):
            Y = 0.5 * (lo + hi) + 0.5 * (hi - lo) * yi
            Z = s.s1(np.array([xk]))[0] + u
            P = s.o + xk * s.ex + Y[:, None, None] * s.ey + Z[None, :, None] * s.ez
            D = P @ s.n2 - s.d2
            wf = wxk * 0.5 * (hi - lo) * wi[:, None] * wu[None, :] * (D ** -4 - (D + 50.0) ** -4)
            Fm += wf.sum()
            R += (wf[..., None] * P).sum(axis=(0, 1))
        M1 = np.cross(R - s.P1.c * Fm, -s.n2) * sc * 1e-9
        check("platelet 1' force vs brute force, theta %g" % th, Fm * sc / np.linalg.norm(Fv) - 1,
              1e-9)
        check("platelet 1' torque vs brute force, theta %g" % th,
              np.abs(M1 - M1v).max() / np.abs(M1v).max(), 1e-8)
    return fails


FORCE_COLS = ["F_dl_N", "F_vdw_N", "F_mech_N", "F_net_N", "F1x_N", "F1y_N", "F1z_N",
              "F2x_N", "F2y_N", "F2z_N"]
TORQUE_COLS = ["M1x_Nm", "M1y_Nm", "M1z_Nm", "M2x_Nm", "M2y_Nm", "M2z_Nm"]


def read_csv(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


def design_checks(name, cfg, rows):
    """Refuse cases whose comparison would hinge on an ill-posed choice."""
    problems = []
    for r in rows:
        s = r["_snap"]
        tag = "theta %g gap %g" % (r["theta_deg"], r["gap_nm"])
        if abs(s.dn - cfg.cutoff) < 1e-3:
            problems.append("%s: d_n %.6f nm at the cut-off" % (tag, s.dn))
        if (cfg.contact_point == "closest_points" and s.dn < cfg.dm - 1e-9
                and s.theta >= cfg.parallel_tol and s.degenerate):
            problems.append("%s: contact closest points are not unique" % tag)
        if abs(s.theta - cfg.parallel_tol) < 1e-6 or abs(s.theta - cfg.switch) < 1e-6:
            problems.append("%s: theta at a switch angle" % tag)
        if s.scheme == "cuboid" and getattr(s, "cuboid_margin", 1.0) < 1e-3:
            problems.append("%s: lowest vertex of platelet 1 is ambiguous" % tag)
    return problems


def compare(name, rows, got, details):
    mism = []
    stats = {"force": 0.0, "torque": 0.0, "axis": 0.0, "d_n": 0.0}
    if len(got) != len(rows):
        return [(name, "-", "row count", len(got), len(rows), float("inf"))], stats
    for i, (r, g) in enumerate(zip(rows, got)):
        fmax = 0.0
        for c in FORCE_COLS:
            fmax = max(fmax, abs(r[c]), abs(float(g[c])))
        for c in ["theta_deg", "gap_nm"]:
            a, b = float(g[c]), r[c]
            if abs(a - b) > 1e-9 * max(1.0, abs(b)):
                mism.append((name, i, c, a, b, abs(a - b)))
        for c in FORCE_COLS + TORQUE_COLS:
            a, b = float(g[c]), r[c]
            floor = FLOOR * fmax * (LEVER if c in TORQUE_COLS else 1.0)
            diff = abs(a - b)
            scale = max(abs(a), abs(b))
            tol = REL * scale + floor
            rel = diff / scale if scale > 0 else 0.0
            # a relative difference that counts (beyond the floor)
            eff = diff / max(scale, floor / REL) if (scale > 0 or floor > 0) else 0.0
            key = "torque" if c in TORQUE_COLS else "force"
            stats[key] = max(stats[key], eff)
            if diff > tol:
                mism.append((name, i, c, a, b, rel))
        if details is not None:
            d = details[i]
            dn = float(d["net_distance_nm"])
            stats["d_n"] = max(stats["d_n"], abs(dn - r["net_distance_nm"]))
            if abs(dn - r["net_distance_nm"]) > 1e-7:
                mism.append((name, i, "net_distance_nm", dn, r["net_distance_nm"],
                             abs(dn - r["net_distance_nm"])))
            s = r["_snap"]
            if d["vdw_scheme"] != s.scheme:
                mism.append((name, i, "vdw_scheme", d["vdw_scheme"], s.scheme, float("nan")))
            th = float(d["pair_theta_deg"])
            if abs(th - math.degrees(s.theta)) > 1e-9:
                mism.append((name, i, "pair_theta_deg", th, math.degrees(s.theta),
                             abs(th - math.degrees(s.theta))))
    return mism, stats


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    exe = argv[1]
    keep = None
    only = None
    boundary = False
    args = argv[2:]
    while args:
        a = args.pop(0)
        if a == "--keep":
            keep = args.pop(0)
        elif a == "--boundary":
            boundary = True
        elif a == "--only":
            only = {int(x) for x in args.pop(0).split(",")}
        else:
            print("unknown argument %s" % a, file=sys.stderr)
            return 2
    t_start = time.time()
    fails = self_checks()
    print("reference self-checks: %s (%.1f s)" % ("FAILED" if fails else "ok",
                                                   time.time() - t_start))
    for f in fails:
        print("  SELF-CHECK FAILED: " + f)
    cases = BOUNDARY_CASES if boundary else CASES
    tmp = tempfile.TemporaryDirectory(prefix="pair-ref-") if keep is None else None
    root = keep if keep is not None else tmp.name
    os.makedirs(root, exist_ok=True)
    all_mism = []
    design = []
    summary = []
    totals = {"force": 0.0, "torque": 0.0, "d_n": 0.0}
    nrows = 0
    for k, (name, doc) in enumerate(cases):
        if only is not None and k not in only:
            continue
        label = "case %02d (%s)" % (k, name)
        path = os.path.join(root, "case%02d.yaml" % k)
        with open(path, "w") as fh:
            fh.write("# %s\n" % name)
            yaml.safe_dump(doc, fh, default_flow_style=None, sort_keys=False)
        out = os.path.join(root, "out%02d" % k)
        proc = subprocess.run([exe, "pair", path, "--out", out], capture_output=True, text=True)
        if proc.returncode != 0:
            all_mism.append((label, "-", "exit status", proc.returncode, 0, float("inf")))
            print("%s: claydem failed (%d):\n%s%s" % (label, proc.returncode, proc.stdout,
                                                    proc.stderr))
            continue
        got = read_csv(os.path.join(out, "pair.csv"))
        dpath = os.path.join(out, "pair_details.csv")
        details = read_csv(dpath) if os.path.exists(dpath) else None
        t0 = time.time()
        cfg = ref.load(path)
        rows = ref.sweep(cfg)
        dt = time.time() - t0
        if not boundary:
            design += ["%s: %s" % (label, p) for p in design_checks(name, cfg, rows)]
        mism, stats = compare(label, rows, got, details)
        all_mism += mism
        nrows += len(rows)
        for key in totals:
            totals[key] = max(totals[key], stats[key])
        cov = (sum(r["F_dl_N"] != 0 for r in rows), sum(r["F_vdw_N"] != 0 for r in rows),
               sum(r["F_mech_N"] != 0 for r in rows),
               sum(r["net_distance_nm"] > r["gap_nm"] + 1e-6 for r in rows),
               sum(r["_snap"].scheme == "cuboid" for r in rows))
        summary.append((label, len(rows), stats, len(mism), dt, cov))
    print("Max relative difference per case (beyond the floor); row counts with non-zero DL, vdW,")
    print("contact, with d_n > gap (corner overhang) and with the cuboid scheme.")
    print("%-60s %4s %9s %9s %8s %4s %4s %4s %4s %4s %4s %5s" % (
        "case", "rows", "force", "torque", "d_n[nm]", "bad", "DL", "vdW", "mech", "ovh", "cub",
        "ref s"))
    for label, n, st, nb, dt, cov in summary:
        print("%-60s %4d %9.1e %9.1e %8.1e %4d %4d %4d %4d %4d %4d %5.2f" % (
            (label[:60], n, st["force"], st["torque"], st["d_n"], nb) + cov + (dt,)))
    print("rows compared: %d; max relative difference (beyond the floor): forces %.2e, "
          "torques %.2e; max |d_n difference| %.1e nm; %.1f s"
          % (nrows, totals["force"], totals["torque"], totals["d_n"], time.time() - t_start))
    if design:
        print("\nCASE-DESIGN PROBLEMS (the comparison would hinge on an ill-posed choice):")
        for p in design:
            print("  " + p)
    if fails:
        return 1
    if all_mism:
        print("\nMISMATCHES (%d):" % len(all_mism))
        print("%-44s %4s %-16s %20s %20s %10s" % ("case", "row", "column", "claydem",
                                                 "reference", "rel.diff"))
        for c, i, col, a, b, rel in all_mism:
            fa = "%20.12g" % a if isinstance(a, float) else "%20s" % a
            fb = "%20.12g" % b if isinstance(b, float) else "%20s" % b
            print("%-44s %4s %-16s %s %s %10.3g" % (c[:44], i, col, fa, fb, rel))
        return 1
    if design:
        return 2
    print("OK: claydem pair agrees with the independent reference")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
