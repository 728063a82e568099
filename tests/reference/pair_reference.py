#!/usr/bin/python3
"""Independent reference implementation of `claydem pair` (SPEC 1-8, 12).

Written from shared/SPEC.md, docs/input-reference.md and the choices recorded in
docs/physics.md only; it shares no code and no algorithm tables with the C++ engine.

Internal units: lengths in nm, pressures in Pa, forces in N, torques in N m.

How each part is computed
- Geometry (SPEC 12): polygons re-centred on their area centroid and made counter-clockwise,
  prisms extruded symmetrically about the centroid, R1 = Ry(theta) Rz(spin), platelet 1's lowest
  vertex `gap` above z = 0, platelet 2's centroid at (0, 0, -t2/2).
- Net distance d_n: brute-force exact distance between the two (disjoint) convex prisms, the
  minimum over every edge-edge segment pair and every vertex-face pair whose foot lies inside
  the face. The closest points come with it; ties that give different points are reported.
  Overlapping prisms: d_n = -(penetration depth) from the separating-axis theorem (minimum
  projection overlap over face normals and edge-edge cross products), which is exact for convex
  polytopes; only used with the near-parallel contact rule (normal z, centroid of I).
- Pair frame and overlap I (SPEC 3): own construction, Sutherland-Hodgman clipping.
- phi_m(zeta): the SPEC 4 integral under the substitution phi = phi_m cosh(v), which makes the
  integrand smooth and bounded, by composite Gauss-Legendre; the root in ln(phi_m) by a
  vectorised Illinois (safeguarded regula falsi) iteration. No table, no interpolation.
- DL and small-angle vdW, exact mode: integrals over I as integrals over x of the chord length
  l(x) (and chord midpoint) times the local pressure / force per unit area, with composite
  Gauss-Legendre on panels graded geometrically in the separation. For vdW the integral along
  the z-line through platelet 1' (force and first moment) is done analytically from elementary
  antiderivatives of f.
- Bands: exact band polygons by clipping, DL at the band centroid, vdW as l_i times the
  x-integral of the force per unit area across the band (= the SPEC 5 closed form, with the
  theta -> 0 limit automatically), applied at the band centre.
- Large-angle cuboid (SPEC 6): box E + a eA + b eF + c eI; analytic along the axis with the
  largest rate of h, 2D graded Gauss-Legendre over the other two.
- SPEC 7 cut-off gap and range; SPEC 8 normal contact as documented in docs/physics.md: its
  point is the centroid of the overlap of the prisms inflated by d_m / 2, found by vertex
  enumeration (every triple of their half-space planes).
"""
import math
import sys

import numpy as np
from numpy.polynomial.legendre import leggauss

K_B = 1.380649e-23
E_CHARGE = 1.602176634e-19
EPS0 = 8.8541878128e-12
N_AVOGADRO = 6.02214076e23

# ----------------------------------------------------------------------------- units
_LENGTH = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "µm": 1e-6, "micron": 1e-6, "nm": 1e-9,
           "pm": 1e-12}
_UNITS = {
    "length": _LENGTH,
    "angle": {"rad": 1.0, "deg": math.pi / 180.0},
    "temperature": {"K": 1.0},
    "concentration": {"mol/L": 1000.0, "M": 1000.0, "mM": 1.0, "mmol/L": 1.0, "mol/m^3": 1.0,
                      "mol/m3": 1.0},  # -> mol/m^3
    "voltage": {"V": 1.0, "mV": 1e-3},
    "energy": {"J": 1.0, "zJ": 1e-21, "aJ": 1e-18},
    "pressure": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9},
    "stiffness": {"N/m": 1.0},
}


def quantity(value, kind):
    """SI value of a YAML scalar (bare number = SI; angles need a unit)."""
    if isinstance(value, (int, float)):
        if kind == "angle":
            raise ValueError("angle without unit: %r" % (value,))
        return float(value)
    s = str(value).strip()
    parts = s.split(None, 1)
    if len(parts) == 1:
        if kind == "angle":
            raise ValueError("angle without unit: %r" % (value,))
        return float(parts[0])
    num, unit = float(parts[0]), parts[1].strip()
    table = _UNITS[kind]
    if unit not in table:
        raise ValueError("unknown %s unit %r" % (kind, unit))
    return num * table[unit]


# ----------------------------------------------------------------------------- 2D polygons
def poly_area_centroid(p):
    x, y = p[:, 0], p[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cr = x * yn - xn * y
    a = 0.5 * cr.sum()
    cx = ((x + xn) * cr).sum() / (6.0 * a)
    cy = ((y + yn) * cr).sum() / (6.0 * a)
    return a, cx, cy


def ccw(p):
    a, _, _ = poly_area_centroid(p)
    return p if a > 0 else p[::-1].copy()


def clip_halfplane(poly, nx, ny, c):
    """Keep the part of poly with nx*x + ny*y <= c."""
    out = []
    m = len(poly)
    if m == 0:
        return np.zeros((0, 2))
    s = poly[:, 0] * nx + poly[:, 1] * ny - c
    for i in range(m):
        j = (i + 1) % m
        pi, pj, si, sj = poly[i], poly[j], s[i], s[j]
        if si <= 0:
            out.append(pi)
        if (si < 0 < sj) or (sj < 0 < si):
            t = si / (si - sj)
            out.append(pi + t * (pj - pi))
    if not out:
        return np.zeros((0, 2))
    out = np.array(out)
    # drop coincident neighbours
    keep = [0]
    for i in range(1, len(out)):
        if np.linalg.norm(out[i] - out[keep[-1]]) > 1e-12:
            keep.append(i)
    out = out[keep]
    if len(out) > 1 and np.linalg.norm(out[0] - out[-1]) <= 1e-12:
        out = out[:-1]
    return out


def clip_convex(subject, clipper):
    """Intersection of two convex CCW polygons."""
    out = subject.copy()
    m = len(clipper)
    for i in range(m):
        a, b = clipper[i], clipper[(i + 1) % m]
        e = b - a
        # inside = left of a->b: cross(e, p-a) >= 0  <=>  (e_y, -e_x).p <= (e_y,-e_x).a
        nx, ny = e[1], -e[0]
        out = clip_halfplane(out, nx, ny, nx * a[0] + ny * a[1])
        if len(out) < 3:
            return np.zeros((0, 2))
    return out


def chords(poly, xs):
    """Lower and upper y of the vertical chord of a convex polygon at each x (x strictly inside)."""
    p = poly
    q = np.roll(poly, -1, axis=0)
    x0, y0, x1, y1 = p[:, 0], p[:, 1], q[:, 0], q[:, 1]
    dx = x1 - x0
    ok = np.abs(dx) > 1e-14
    X = xs[:, None]
    lo_e = np.minimum(x0, x1)[None, :]
    hi_e = np.maximum(x0, x1)[None, :]
    inside = (X >= lo_e) & (X <= hi_e) & ok[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (X - x0[None, :]) / np.where(ok, dx, 1.0)[None, :]
        y = y0[None, :] + t * (y1 - y0)[None, :]
    ylo = np.where(inside, y, np.inf).min(axis=1)
    yhi = np.where(inside, y, -np.inf).max(axis=1)
    bad = ~np.isfinite(ylo) | ~np.isfinite(yhi)
    ylo = np.where(bad, 0.0, ylo)
    yhi = np.where(bad, 0.0, yhi)
    return ylo, yhi


# ----------------------------------------------------------------------------- quadrature helpers
_GL = {n: leggauss(n) for n in (4, 8, 10, 12, 16)}


def gl_panels(breaks, n=10):
    """Nodes and weights of composite Gauss-Legendre over consecutive breakpoints."""
    xi, wi = _GL[n]
    b = np.asarray(breaks, dtype=float)
    a0, a1 = b[:-1], b[1:]
    half = 0.5 * (a1 - a0)
    mid = 0.5 * (a1 + a0)
    nodes = (mid[:, None] + half[:, None] * xi[None, :]).ravel()
    weights = (half[:, None] * wi[None, :]).ravel()
    return nodes, weights


def graded_breaks_1d(length, scale, ratio=1.35, cap=None):
    """Breakpoints on [0, length] graded geometrically from 0 (panel ~ (s + scale) * (ratio-1))."""
    br = [0.0]
    s = 0.0
    while s < length:
        step = max((s + scale) * (ratio - 1.0), 1e-9 * max(length, 1.0))
        if cap is not None:
            step = min(step, cap)
        s = min(s + step, length)
        br.append(s)
    return np.array(br)


def graded_rule_linear(xa, xb, Ha, Hb, ratio=1.2, cap=None, Hmax=None, n=10):
    """Quadrature over x in [xa, xb] for an integrand depending mostly on H(x), H linear with
    H(xa)=Ha, H(xb)=Hb, H > 0. Panels graded geometrically in H from its minimum. Optionally
    restrict to H <= Hmax. Returns nodes, weights (in x)."""
    if xb <= xa:
        return np.zeros(0), np.zeros(0)
    if abs(Hb - Ha) <= 1e-12 * max(abs(Ha), abs(Hb)):
        if Hmax is not None and min(Ha, Hb) > Hmax:
            return np.zeros(0), np.zeros(0)
        return gl_panels(np.linspace(xa, xb, 3), n)
    Hlo, Hhi = min(Ha, Hb), max(Ha, Hb)
    if Hmax is not None:
        if Hlo >= Hmax:
            return np.zeros(0), np.zeros(0)
        Hhi = min(Hhi, Hmax)
    br = [Hlo]
    H = Hlo
    while H < Hhi:
        step = (ratio - 1.0) * H
        if cap is not None:
            step = min(step, cap)
        H = min(H + step, Hhi)
        br.append(H)
    Hn, Hw = gl_panels(br, n)
    slope = (Hb - Ha) / (xb - xa)
    x = xa + (Hn - Ha) / slope
    w = Hw / abs(slope)
    return x, w


# ----------------------------------------------------------------------------- Poisson-Boltzmann
class MidplanePotential:
    """phi_m(zeta; phi0) of SPEC 4, solved directly at every requested zeta.

    Parametrise phi_m = phi0 / cosh(w), w in (0, inf), and substitute phi = phi_m cosh(v) in
        zeta = int_{phi_m}^{phi0} dphi / sqrt(2 (cosh phi - cosh phi_m)):
    dphi = phi_m sinh v dv,  2 (cosh phi - cosh phi_m) = 4 sinh(phi_m cosh^2(v/2)) sinh(phi_m sinh^2(v/2)),
    and the upper limit becomes v = w. The integrand is smooth and bounded (-> sqrt(phi_m/sinh phi_m)
    at v = 0), so composite Gauss-Legendre converges fast; zeta(w) is smooth, increasing and
    nearly linear at both ends, so Newton in w converges in a few steps. A coarse grid of zeta(w)
    only provides the starting point and the slope; every result is a converged root of the
    directly evaluated integral (|zeta(w) - zeta| < 1e-13)."""

    ZETA_ASYMPTOTE = 25.0   # beyond this, phi_m = 8 tanh(phi0/4) e^-zeta (rel. corr. ~ phi_m^2)

    def __init__(self, phi0, panels=64, order=8):
        self.phi0 = float(phi0)
        xi, wi = _GL[order]
        k = np.arange(panels)
        self.t = ((k[:, None] + 0.5 * (xi[None, :] + 1.0)) / panels).ravel()
        self.wt = (np.ones(panels)[:, None] * wi[None, :] / (2.0 * panels)).ravel()
        self.gamma8 = 8.0 * math.tanh(self.phi0 / 4.0)
        self.wgrid = np.linspace(0.0, 40.0, 2001)
        self.zgrid = np.r_[0.0, self.zeta_of_w(self.wgrid[1:])]
        self.dzgrid = np.gradient(self.zgrid, self.wgrid)

    def zeta_of_w(self, w):
        w = np.asarray(w, dtype=float)
        phim = self.phi0 / np.cosh(w)
        v = w[:, None] * self.t[None, :]
        sh2 = np.sinh(0.5 * v) ** 2
        ch2 = 1.0 + sh2
        pm = phim[:, None]
        J = pm * np.sinh(v) / (2.0 * np.sqrt(np.sinh(pm * ch2) * np.sinh(pm * sh2)))
        return w * (J @ self.wt)

    def zeta_of(self, phim):
        phim = np.asarray(phim, dtype=float)
        return self.zeta_of_w(np.arccosh(np.maximum(self.phi0 / phim, 1.0)))

    def phim(self, zeta):
        zeta = np.asarray(zeta, dtype=float)
        shape = zeta.shape
        zeta = zeta.ravel()
        out = np.empty_like(zeta)
        asym = zeta > self.ZETA_ASYMPTOTE
        out[asym] = self.gamma8 * np.exp(-zeta[asym])
        tiny = zeta <= 0.0
        out[tiny] = self.phi0
        idx = np.where(~asym & ~tiny)[0]
        if len(idx):
            out[idx] = self.phi0 / np.cosh(self._solve_w(zeta[idx]))
        return out.reshape(shape)

    def _solve_w(self, zeta):
        w = np.interp(zeta, self.zgrid, self.wgrid)
        active = np.arange(len(zeta))
        for it in range(30):
            zw = self.zeta_of_w(w[active])
            res = zw - zeta[active]
            slope = np.interp(w[active], self.wgrid, self.dzgrid)
            step = res / slope
            w[active] = np.maximum(w[active] - step, 0.5 * w[active])
            keep = np.abs(res) > 1e-13 * np.maximum(1.0, zeta[active])
            active = active[keep]
            if len(active) == 0:
                break
        else:
            raise RuntimeError("phi_m Newton did not converge")
        return w

    def cosh_minus_one(self, zeta):
        pm = self.phim(zeta)
        return 2.0 * np.sinh(0.5 * pm) ** 2


# ----------------------------------------------------------------------------- prisms
def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


class Prism:
    def __init__(self, poly_nm, t_nm, R, c):
        self.poly = ccw(np.asarray(poly_nm, dtype=float))
        self.k = len(self.poly)
        self.t = float(t_nm)
        self.R = np.asarray(R, dtype=float)
        self.c = np.asarray(c, dtype=float)
        self.area = poly_area_centroid(self.poly)[0]
        self.volume = self.area * self.t
        k = self.k
        bot = np.c_[self.poly, np.full(k, -0.5 * self.t)]
        top = np.c_[self.poly, np.full(k, 0.5 * self.t)]
        self.body = np.vstack([bot, top])        # 0..k-1 bottom (body z<0), k..2k-1 top
        self.verts = self.body @ self.R.T + self.c
        self.normal = self.R[:, 2].copy()        # body z
        edges = []
        for i in range(k):
            j = (i + 1) % k
            edges += [(i, j), (k + i, k + j), (i, k + i)]
        self.edges = edges
        faces = []
        faces.append((list(range(k))[::-1], -self.normal))            # bottom, outward -n
        faces.append((list(range(k, 2 * k)), self.normal.copy()))     # top, outward +n
        for i in range(k):
            j = (i + 1) % k
            e = self.poly[j] - self.poly[i]
            nb = np.array([e[1], -e[0], 0.0]) / math.hypot(e[0], e[1])
            faces.append(([i, j, k + j, k + i], self.R @ nb))
        self.faces = faces

    def facet(self, outward):
        """World vertices of the facet whose outward normal is `outward` (= +-normal)."""
        k = self.k
        return self.verts[k:] if outward @ self.normal > 0 else self.verts[:k]


def _point_segment(p, a, b):
    d = b - a
    dd = d @ d
    t = 0.0 if dd == 0 else min(1.0, max(0.0, ((p - a) @ d) / dd))
    return a + t * d


def _segment_segment(p0, p1, q0, q1):
    """Closest points of two segments: interior stationary point or boundary minima."""
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a, e, b = d1 @ d1, d2 @ d2, d1 @ d2
    c, f = d1 @ r, d2 @ r
    cands = []
    den = a * e - b * b
    if den > 1e-12 * a * e:
        s = (b * f - c * e) / den
        t = (a * f - b * c) / den
        if 0.0 <= s <= 1.0 and 0.0 <= t <= 1.0:
            cands.append((p0 + s * d1, q0 + t * d2))
    for p in (p0, p1):
        cands.append((p, _point_segment(p, q0, q1)))
    for q in (q0, q1):
        cands.append((_point_segment(q, p0, p1), q))
    best = min(cands, key=lambda pq: np.linalg.norm(pq[0] - pq[1]))
    return best


def prism_penetration(P, Q):
    """Separating-axis test. For convex polytopes the minimum translation distance is the
    minimum, over the candidate axes (face normals of both, cross products of edge directions),
    of the overlap of the projections. Returns (depth, axis from Q to P); depth <= 0 means the
    prisms are disjoint (or touching)."""
    dirs_p = [P.R @ np.r_[P.poly[(i + 1) % P.k] - P.poly[i], 0.0] for i in range(P.k)] + [P.normal]
    dirs_q = [Q.R @ np.r_[Q.poly[(i + 1) % Q.k] - Q.poly[i], 0.0] for i in range(Q.k)] + [Q.normal]
    axes = [n for _, n in P.faces] + [n for _, n in Q.faces]
    for a in dirs_p:
        for b in dirs_q:
            c = np.cross(a, b)
            nc = np.linalg.norm(c)
            if nc > 1e-9 * np.linalg.norm(a) * np.linalg.norm(b):
                axes.append(c / nc)
    best = (np.inf, None)
    for u in axes:
        pp, qq = P.verts @ u, Q.verts @ u
        over_pos = qq.max() - pp.min()     # move P along +u by this to separate
        over_neg = pp.max() - qq.min()     # move P along -u
        if over_pos < best[0]:
            best = (over_pos, u)
        if over_neg < best[0]:
            best = (over_neg, -u)
    return best


def prism_distance(P, Q):
    """Exact distance of two convex prisms, negative (minus the penetration depth) when they
    overlap; returns (d, pP, pQ, degenerate). For an overlap pP and pQ are not defined (None)."""
    depth, axis = prism_penetration(P, Q)
    if depth > 0:
        return -depth, None, None, True
    cands = []
    for (i, j) in P.edges:
        for (k, l) in Q.edges:
            a, b = _segment_segment(P.verts[i], P.verts[j], Q.verts[k], Q.verts[l])
            cands.append((np.linalg.norm(a - b), a, b))

    def vertex_face(A, B, swap):
        for v in A.verts:
            for idx, n in B.faces:
                fv = B.verts[idx]
                s = n @ (v - fv[0])
                if s <= 0:
                    continue
                foot = v - s * n
                inside = True
                for m in range(len(fv)):
                    e = fv[(m + 1) % len(fv)] - fv[m]
                    if np.cross(e, foot - fv[m]) @ n < -1e-9 * (e @ e):
                        inside = False
                        break
                if inside:
                    cands.append((s, foot, v) if swap else (s, v, foot))

    vertex_face(P, Q, False)
    vertex_face(Q, P, True)
    d = min(c[0] for c in cands)
    best = min(cands, key=lambda c: c[0])
    mid = 0.5 * (best[1] + best[2])
    degenerate = False
    for c in cands:
        if c[0] <= d + 1e-7:
            if np.linalg.norm(0.5 * (c[1] + c[2]) - mid) > 1e-5:
                degenerate = True
    return d, best[1], best[2], degenerate


def contact_region_centroid(P, Q, by):
    """Centroid of the overlap of the two prisms inflated by `by` (facets and edges moved out
    by it), or None if it has no volume. Vertex enumeration: every triple of the 2 (k + 2)
    half-space planes, solved and kept if inside all of them; each plane's vertices, ordered
    by angle, form a face; volume and centroid from tetrahedra on the faces."""
    planes = []
    for P_ in (P, Q):
        for idx, n in P_.faces:
            planes.append((n, n @ P_.verts[idx[0]] + by))
    N = np.array([n for n, _ in planes])
    D = np.array([d for _, d in planes])
    scale = 1e-9 * (1.0 + np.abs(D).max())
    pts = []
    m = len(planes)
    for i in range(m):
        for j in range(i + 1, m):
            for k in range(j + 1, m):
                A = N[[i, j, k]]
                if abs(np.linalg.det(A)) < 1e-9:
                    continue
                x = np.linalg.solve(A, D[[i, j, k]])
                if np.all(N @ x <= D + scale):
                    if not any(np.linalg.norm(x - y) < 1e-7 for y in pts):
                        pts.append(x)
    if len(pts) < 4:
        return None
    pts = np.array(pts)
    ref = pts.mean(axis=0)
    vol6 = 0.0
    mom = np.zeros(3)
    for n, d in planes:
        on = pts[np.abs(pts @ n - d) <= scale * 10]
        if len(on) < 3:
            continue
        c = on.mean(axis=0)
        u = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
        u /= np.linalg.norm(u)
        w = np.cross(n, u)
        on = on[np.argsort(np.arctan2((on - c) @ w, (on - c) @ u))]
        for a in range(1, len(on) - 1):
            t = np.array([on[0], on[a], on[a + 1]]) - ref
            v6 = t[0] @ np.cross(t[1], t[2])
            vol6 += v6
            mom += v6 * t.sum(axis=0)
    if not vol6 > 0:
        return None
    return ref + mom / (4.0 * vol6)


# ----------------------------------------------------------------------------- input
def _sweep(v):
    if isinstance(v, dict):
        a, b, n = float(v["from"]), float(v["to"]), int(v["count"])
        return [a] if n == 1 else list(np.linspace(a, b, n))
    return [float(x) for x in v]


def _never_or(v, kind):
    if v is None or (isinstance(v, str) and v.strip() == "never"):
        return None
    if isinstance(v, (list, tuple)):
        return [quantity(x, kind) for x in v]
    return quantity(v, kind)


class Config:
    def __init__(self, doc):
        p = doc["pair"]
        self.plates = []
        for key in ("platelet_1", "platelet_2"):
            d = p[key]
            unit = d.get("polygon_unit", "m")
            scale = _LENGTH[unit] * 1e9
            poly = np.array([[float(a), float(b)] for a, b in d["polygon"]]) * scale
            t = quantity(d["thickness"], "length") * 1e9
            self.plates.append((poly, t))
        self.spin = quantity(p.get("spin_1", "0 deg"), "angle")
        off = p.get("offset", [0, 0])
        self.offset = np.array([float(off[0]), float(off[1])]) * 1e3   # um -> nm
        self.thetas = _sweep(p["theta_deg"])
        self.gaps = _sweep(p["gap_nm"])
        m = doc.get("medium", {}) or {}
        self.T = quantity(m.get("temperature", "293 K"), "temperature")
        self.conc = quantity(m.get("concentration", "0.16 mol/L"), "concentration")  # mol/m^3
        self.valence = float(m.get("valence", 1))
        self.eps = float(m.get("relative_permittivity", 80.1))
        self.psi0 = quantity(m.get("surface_potential", "200 mV"), "voltage")
        self.hamaker = quantity(m.get("hamaker", "1e-19 J"), "energy")
        self.convention = str(m.get("debye_convention", "si"))
        it = doc.get("interaction", {}) or {}
        self.integration = str(it.get("integration", "exact"))
        self.bands = int(it.get("bands", 8))
        self.cutoff = quantity(it.get("cutoff", "10 nm"), "length") * 1e9
        self.dm = quantity(it.get("mechanical_gap", "0.9 nm"), "length") * 1e9
        self.switch = quantity(it.get("vdw_switch_angle", "73 deg"), "angle")
        self.skip_dl_above = _never_or(it.get("skip_dl_above", "never"), "angle")
        self.skip_vdw_between = _never_or(it.get("skip_vdw_between", "never"), "angle")
        self.parallel_tol = quantity(it.get("parallel_tolerance", "0.5 deg"), "angle")
        c = it.get("contact", {}) or {}
        self.modulus = quantity(c.get("modulus", "10 MPa"), "pressure")
        self.kn_direct = (quantity(c["normal_stiffness"], "stiffness")
                          if "normal_stiffness" in c else None)
        self.radius_mode = str(c.get("radius", "equal_volume_sphere"))
        self.contact_point = str(c.get("point", "region"))
        # medium derived quantities
        n = self.conc * N_AVOGADRO                      # 1/m^3
        kT = K_B * self.T
        kappa = math.sqrt(2.0 * n * self.valence ** 2 * E_CHARGE ** 2 / (self.eps * EPS0 * kT))
        if self.convention == "paper_eq3":
            kappa = math.sqrt(8.0 * math.pi * n * E_CHARGE ** 2 * self.valence ** 2
                              / (self.eps * EPS0 * kT))
        elif self.convention != "si":
            raise ValueError("debye_convention %r" % self.convention)
        self.kappa = kappa * 1e-9                       # 1/nm
        self.phi0 = self.valence * E_CHARGE * self.psi0 / kT
        self.p0 = 2.0 * n * kT                          # Pa
        self.pb = MidplanePotential(self.phi0)


def load(path):
    import yaml
    with open(path) as fh:
        return Config(yaml.safe_load(fh))


# ----------------------------------------------------------------------------- vdW kernels
# f(E) = (A/2pi) [E^-4 - (E+t2)^-4]; below without the A/2pi factor.
def _G(E, t2):      # antiderivative of E^-4 - (E+t2)^-4
    return -1.0 / (3.0 * E ** 3) + 1.0 / (3.0 * (E + t2) ** 3)


def _W(E, t2):      # antiderivative of E (E^-4 - (E+t2)^-4)
    return -0.5 / E ** 2 + 0.5 / (E + t2) ** 2 - t2 / (3.0 * (E + t2) ** 3)


# ----------------------------------------------------------------------------- one snapshot
class Snapshot:
    def __init__(self, cfg, theta_deg, gap_nm):
        self.cfg = cfg
        (poly1, t1), (poly2, t2) = cfg.plates
        poly1 = ccw(poly1)
        poly2 = ccw(poly2)
        _, cx, cy = poly_area_centroid(poly1)
        poly1 = poly1 - [cx, cy]
        _, cx, cy = poly_area_centroid(poly2)
        poly2 = poly2 - [cx, cy]
        th = math.radians(theta_deg)
        R1 = rot_y(th) @ rot_z(cfg.spin)
        tmp = Prism(poly1, t1, R1, np.zeros(3))
        zc = gap_nm - tmp.verts[:, 2].min()
        c1 = np.array([cfg.offset[0], cfg.offset[1], zc])
        self.P1 = Prism(poly1, t1, R1, c1)
        self.P2 = Prism(poly2, t2, np.eye(3), np.array([0.0, 0.0, -0.5 * t2]))
        self.theta_in = theta_deg
        self.gap = gap_nm

    # -------------------------------------------------------------- SPEC 3 pair frame
    def frame(self):
        P1, P2 = self.P1, self.P2
        n1, n2 = P1.normal.copy(), P2.normal.copy()
        if n1 @ n2 < 0:
            n1 = -n1
        z = n1 + n2
        z /= np.linalg.norm(z)
        if z @ (P1.c - P2.c) < 0:
            n1, n2, z = -n1, -n2, -z
        theta = math.acos(max(-1.0, min(1.0, n1 @ n2)))
        y = np.cross(n2, n1)
        if np.linalg.norm(y) < 1e-12:
            ax = np.eye(3)[np.argmin(np.abs(z))]
            y = ax - (ax @ z) * z
        y /= np.linalg.norm(y)
        x = np.cross(y, z)
        d1 = n1 @ P1.c - 0.5 * P1.t        # facing facet of 1 (its -z side): n1.r = d1
        d2 = n2 @ P2.c + 0.5 * P2.t        # facing facet of 2 (its +z side): n2.r = d2
        m = (d1 + d2) / np.linalg.norm(n1 + n2)
        mid = 0.5 * (P1.c + P2.c)
        o = mid - (z @ mid - m) * z
        self.n1, self.n2, self.ex, self.ey, self.ez = n1, n2, x, y, z
        self.theta = theta
        self.d1, self.d2, self.o = d1, d2, o
        f1 = P1.facet(-n1)
        f2 = P2.facet(n2)
        q1 = ccw(np.c_[(f1 - o) @ x, (f1 - o) @ y])
        q2 = ccw(np.c_[(f2 - o) @ x, (f2 - o) @ y])
        self.I = clip_convex(q1, q2)
        # cos(theta/2) of each normal with z; h(x) = s1(x) - s2(x) below
        self.c1z = n1 @ z
        self.c2z = n2 @ z

    def point(self, x, y, zeta=0.0):
        return self.o + x * self.ex + y * self.ey + zeta * self.ez

    def s1(self, x):            # zeta of platelet 1's facing facet above mid-plane point (x, .)
        p = self.o + np.multiply.outer(x, self.ex)
        return (self.d1 - p @ self.n1) / self.c1z

    def s2(self, x):
        p = self.o + np.multiply.outer(x, self.ex)
        return (self.d2 - p @ self.n2) / self.c2z

    def h(self, x):
        return self.s1(x) - self.s2(x)

    def D_low(self, x):         # distance of platelet 1's facing-facet point from slab 2's plane
        p = self.o + np.multiply.outer(x, self.ex) + np.multiply.outer(self.s1(x), self.ez)
        return p @ self.n2 - self.d2

    # -------------------------------------------------------------- the row
    def compute(self):
        cfg = self.cfg
        P1, P2 = self.P1, self.P2
        self.frame()
        dn, pa, pb, degenerate = prism_distance(P1, P2)
        self.dn, self.degenerate = dn, degenerate
        delta = cfg.dm - dn if dn < cfg.dm else 0.0
        self.delta = delta
        F1 = np.zeros(3)
        M1 = np.zeros(3)
        M2 = np.zeros(3)
        comp = {"dl": 0.0, "vdw": 0.0, "mech": 0.0}
        self.scheme = "cuboid" if self.theta > cfg.switch else "midplane"   # SPEC 6 "exceeds"
        has_I = len(self.I) >= 3
        if has_I:
            self.Iarea, self.Icx, self.Icy = poly_area_centroid(self.I)
        in_range = dn <= cfg.cutoff
        th = self.theta
        do_dl = in_range and has_I and not (cfg.skip_dl_above is not None and th > cfg.skip_dl_above)
        do_vdw = in_range and not (cfg.skip_vdw_between is not None
                                   and cfg.skip_vdw_between[0] <= th <= cfg.skip_vdw_between[1])
        parts = []
        if do_dl:
            parts.append(("dl",) + self.double_layer(delta))
        if do_vdw:
            if self.scheme == "cuboid":
                parts.append(("vdw",) + self.vdw_cuboid(delta))
            elif has_I:
                parts.append(("vdw",) + self.vdw_small(delta))
        if dn < cfg.dm:
            parts.append(("mech",) + self.mechanical(dn, pa, pb))
        for name, F, m1, m2 in parts:
            F1 += F
            M1 += m1
            M2 += m2
            comp[name] += F[2]
        row = {
            "theta_deg": self.theta_in, "gap_nm": self.gap,
            "F_dl_N": comp["dl"], "F_vdw_N": comp["vdw"], "F_mech_N": comp["mech"],
            "F_net_N": F1[2],
        }
        for i, a in enumerate("xyz"):
            row["F1%s_N" % a] = F1[i]
        for i, a in enumerate("xyz"):
            row["M1%s_Nm" % a] = M1[i]
        for i, a in enumerate("xyz"):
            row["F2%s_N" % a] = -F1[i]
        for i, a in enumerate("xyz"):
            row["M2%s_Nm" % a] = M2[i]
        row["net_distance_nm"] = dn
        return row

    # torques of a force distribution given its resultant magnitude along a direction and its
    # first moment: M about c = (R - c Fm) x (dir)
    @staticmethod
    def _wrench(Fm, R, direction, c1, c2, scale_F, scale_M):
        F = Fm * direction * scale_F
        M1 = np.cross(R - c1 * Fm, direction) * scale_F * scale_M
        M2 = np.cross(R - c2 * Fm, -direction) * scale_F * scale_M
        return F, M1, M2

    # -------------------------------------------------------------- SPEC 4
    def _pressure(self, H):
        """2 n k T [cosh phi_m(kappa H / 2) - 1] in Pa."""
        cfg = self.cfg
        return cfg.p0 * cfg.pb.cosh_minus_one(0.5 * cfg.kappa * np.asarray(H))

    def _x_pieces(self):
        xs = np.unique(np.round(self.I[:, 0], 12))
        return xs

    def double_layer(self, delta):
        cfg = self.cfg
        I = self.I
        if cfg.integration == "bands":
            x0, x1 = I[:, 0].min(), I[:, 0].max()
            N = cfg.bands
            w = (x1 - x0) / N
            a_list = []
            for i in range(N):
                xa, xb = x0 + i * w, x0 + (i + 1) * w
                band = clip_halfplane(clip_halfplane(I, -1.0, 0.0, -xa), 1.0, 0.0, xb)
                if len(band) < 3:
                    continue
                a, cx, cy = poly_area_centroid(band)
                a_list.append((a, cx, cy))
            A = np.array(a_list)
            H = self.h(A[:, 1]) + delta
            P = self._pressure(H)
            Fi = P * A[:, 0]
            Fm = Fi.sum()
            pts = self.o[None, :] + A[:, 1:2] * self.ex[None, :] + A[:, 2:3] * self.ey[None, :]
            R = (Fi[:, None] * pts).sum(axis=0)
        else:
            xs = self._x_pieces()
            Hmax = 60.0 / cfg.kappa   # zeta = 30: pressure ~ e^-60 of its contact value
            X, Wt = [], []
            for xa, xb in zip(xs[:-1], xs[1:]):
                Ha, Hb = self.h(xa) + delta, self.h(xb) + delta
                x, wgt = graded_rule_linear(xa, xb, Ha, Hb, ratio=1.2, cap=1.0 / cfg.kappa,
                                            Hmax=Hmax)
                X.append(x)
                Wt.append(wgt)
            X = np.concatenate(X)
            Wt = np.concatenate(Wt)
            if len(X) == 0:
                z3 = np.zeros(3)
                return z3, z3.copy(), z3.copy()
            ylo, yhi = chords(I, X)
            l = yhi - ylo
            ym = 0.5 * (ylo + yhi)
            P = self._pressure(self.h(X) + delta)
            g = Wt * l * P
            Fm = g.sum()
            R = Fm * self.o + (g * X).sum() * self.ex + (g * ym).sum() * self.ey
        # Pa * nm^2 -> N ; nm -> m
        return self._wrench(Fm, R, self.ez, self.P1.c, self.P2.c, 1e-18, 1e-9)

    # -------------------------------------------------------------- SPEC 5
    def _vdw_line(self, x, delta):
        """Per unit mid-plane area: Phi0 = int f dzeta and Phi1 = int zeta f dzeta over the z-line
        through platelet 1' (without the A/2pi factor)."""
        t2 = self.P2.t
        s1 = self.s1(x)
        E0 = self.D_low(x) + delta
        E1 = E0 + self.c2z * self.P1.t / self.c1z
        G0, G1 = _G(E0, t2), _G(E1, t2)
        phi0 = (G1 - G0) / self.c2z
        mom = (_W(E1, t2) - _W(E0, t2) - E0 * (G1 - G0)) / self.c2z ** 2
        phi1 = s1 * phi0 + mom
        return phi0, phi1

    def vdw_small(self, delta):
        cfg = self.cfg
        I = self.I
        A = cfg.hamaker
        if cfg.integration == "bands":
            x0, x1 = I[:, 0].min(), I[:, 0].max()
            N = cfg.bands
            w = (x1 - x0) / N
            Fm = 0.0
            R = np.zeros(3)
            for i in range(N):
                xa, xb = x0 + i * w, x0 + (i + 1) * w
                band = clip_halfplane(clip_halfplane(I, -1.0, 0.0, -xa), 1.0, 0.0, xb)
                if len(band) < 3:
                    continue
                a, cx, cy = poly_area_centroid(band)
                li = a / w
                Ea, Eb = self.D_low(xa) + delta, self.D_low(xb) + delta
                x, wgt = graded_rule_linear(xa, xb, Ea, Eb, ratio=1.2)
                phi0, _ = self._vdw_line(x, delta)
                Fi = li * (wgt * phi0).sum()
                zmid = self.s1(cx) + 0.5 * self.P1.t / self.c1z
                Fm += Fi
                R += Fi * self.point(cx, cy, zmid)
        else:
            xs = self._x_pieces()
            X, Wt = [], []
            for xa, xb in zip(xs[:-1], xs[1:]):
                Ea, Eb = self.D_low(xa) + delta, self.D_low(xb) + delta
                x, wgt = graded_rule_linear(xa, xb, Ea, Eb, ratio=1.2)
                X.append(x)
                Wt.append(wgt)
            X = np.concatenate(X)
            Wt = np.concatenate(Wt)
            ylo, yhi = chords(I, X)
            l = yhi - ylo
            ym = 0.5 * (ylo + yhi)
            phi0, phi1 = self._vdw_line(X, delta)
            g = Wt * l * phi0
            Fm = g.sum()
            R = Fm * self.o + (g * X).sum() * self.ex + (g * ym).sum() * self.ey \
                + (Wt * l * phi1).sum() * self.ez
        # A/(2 pi) * [nm^-1] -> J/nm = 1e9 N
        return self._wrench(Fm, R, -self.n2, self.P1.c, self.P2.c,
                            A / (2.0 * math.pi) * 1e9, 1e-9)

    # -------------------------------------------------------------- SPEC 6
    def cuboid(self):
        P1 = self.P1
        n2 = self.n2
        D = P1.verts @ n2 - self.d2
        order = np.argsort(D)
        iE = int(order[0])
        k = P1.k
        pi = iE % k
        # near-tie of two different polygon vertices would make E ambiguous
        others = [j for j in order[1:] if j % k != pi]
        self.cuboid_margin = D[others[0]] - D[iE]
        E = P1.verts[iE]
        iA = iE + k if iE < k else iE - k
        Apt = P1.verts[iA]
        best = None
        for (a, b) in (((pi - 1) % k, pi), (pi, (pi + 1) % k)):
            e = P1.poly[b] - P1.poly[a]
            nb = np.array([e[1], -e[0], 0.0]) / math.hypot(e[0], e[1])
            nf = P1.R @ nb
            score = nf @ (-n2)
            other = a if b == pi else b
            if best is None or score > best[0]:
                best = (score, nf, other)
        _, nf, other = best
        iF = other + (iE - pi)                  # same facet as E
        Fpt = P1.verts[iF]
        perim = sum(np.linalg.norm(P1.poly[(i + 1) % k] - P1.poly[i]) for i in range(k))
        L = perim / k
        eA = (Apt - E) / np.linalg.norm(Apt - E)
        eF = (Fpt - E) / np.linalg.norm(Fpt - E)
        eI = -nf
        return E, [(eA, np.linalg.norm(Apt - E)), (eF, np.linalg.norm(Fpt - E)), (eI, L)]

    def vdw_cuboid(self, delta):
        cfg = self.cfg
        t2 = self.P2.t
        n2 = self.n2
        E, axes = self.cuboid()
        # make every rate of the separation along the axes >= 0 (reflect the box)
        origin = E.copy()
        ax = []
        for e, ln in axes:
            r = e @ n2
            if r < 0:
                origin = origin + ln * e
                e = -e
                r = -r
            ax.append((e, ln, r))
        E0 = origin @ n2 - self.d2 + delta
        # analytic along the axis with the largest rate
        ax.sort(key=lambda t: -t[2])
        (ec, lc, rc), (ea, la, ra), (eb, lb, rb) = ax
        na, wa = gl_panels(graded_breaks_1d(la, E0 / max(ra, 1e-300)), 10)
        nb_, wb = gl_panels(graded_breaks_1d(lb, E0 / max(rb, 1e-300)), 10)
        a = na[:, None]
        b = nb_[None, :]
        W2 = wa[:, None] * wb[None, :]
        Es = E0 + a * ra + b * rb
        Ee = Es + lc * rc
        G0, G1 = _G(Es, t2), _G(Ee, t2)
        I0 = (G1 - G0) / rc                                      # int f dc
        I1 = (_W(Ee, t2) - _W(Es, t2) - Es * (G1 - G0)) / rc ** 2   # int c f dc
        Fm = (W2 * I0).sum()
        R = Fm * origin + (W2 * I0 * a).sum() * ea + (W2 * I0 * b).sum() * eb \
            + (W2 * I1).sum() * ec
        frac = self.cuboid_footprint(E, axes)
        return self._wrench(frac * Fm, frac * R, -n2, self.P1.c, self.P2.c,
                            cfg.hamaker / (2.0 * math.pi) * 1e9, 1e-9)

    def cuboid_footprint(self, E, axes):
        """docs/physics.md "Cuboid footprint": the fraction of the face E, eA, eF projected
        orthogonally on platelet 2's facet plane that lies inside platelet 2's polygon."""
        P2 = self.P2
        (eA, lA), (eF, lF) = axes[0], axes[1]
        corners = [E, E + lA * eA, E + lA * eA + lF * eF, E + lF * eF]
        face = np.array([(P2.R.T @ (q - P2.c))[:2] for q in corners])
        face = ccw(face)
        a_face, _, _ = poly_area_centroid(face)
        if not (abs(a_face) > 1e-12 * lA * lF):
            return 1.0
        inside = clip_convex(face, P2.poly)
        if len(inside) < 3:
            return 0.0
        a_in, _, _ = poly_area_centroid(inside)
        return min(1.0, max(0.0, a_in / abs(a_face)))

    # -------------------------------------------------------------- SPEC 8
    def mechanical(self, dn, pa, pb):
        cfg = self.cfg
        if cfg.kn_direct is not None:
            Kn = cfg.kn_direct
        else:
            def radius(P):
                if cfg.radius_mode == "equal_volume_sphere":
                    return (3.0 * P.volume / (4.0 * math.pi)) ** (1.0 / 3.0)
                if cfg.radius_mode == "half_thickness":
                    return 0.5 * P.t
                if cfg.radius_mode == "equal_area_disc":
                    return math.sqrt(P.area / math.pi)
                raise ValueError(cfg.radius_mode)
            R1, R2 = radius(self.P1), radius(self.P2)
            Kn = 2.0 * cfg.modulus * (R1 * R2 / (R1 + R2)) * 1e-9        # N/m
        un = cfg.dm - dn
        # The contact point: the centroid of the overlap of the prisms inflated by d_m / 2
        # (docs/physics.md, "Contact point"); the centroid of I for parallel facets.
        near_parallel = self.theta < cfg.parallel_tol and len(self.I) >= 3
        if cfg.contact_point == "region":
            point = contact_region_centroid(self.P1, self.P2, 0.5 * cfg.dm)
        elif cfg.contact_point == "closest_points":
            point = self.point(self.Icx, self.Icy) if near_parallel else None
        else:
            raise ValueError(cfg.contact_point)
        if near_parallel:
            # SPEC 8 near-parallel rule for the normal; without facing facets (I empty) the
            # closest points give it, as at any other angle
            nc = self.ez
        else:
            if pa is None:
                raise ValueError("overlapping solids at theta >= parallel_tolerance: the EPA "
                                 "normal is not computed here; not supported")
            nc = (pa - pb) / np.linalg.norm(pa - pb)
        p = point if point is not None else 0.5 * (pa + pb)
        F = Kn * un * 1e-9 * nc
        M1 = np.cross(p - self.P1.c, F) * 1e-9
        M2 = np.cross(p - self.P2.c, -F) * 1e-9
        return F, M1, M2


COLUMNS = ["theta_deg", "gap_nm", "F_dl_N", "F_vdw_N", "F_mech_N", "F_net_N",
           "F1x_N", "F1y_N", "F1z_N", "M1x_Nm", "M1y_Nm", "M1z_Nm",
           "F2x_N", "F2y_N", "F2z_N", "M2x_Nm", "M2y_Nm", "M2z_Nm"]


def sweep(cfg):
    rows = []
    for th in cfg.thetas:
        for g in cfg.gaps:
            s = Snapshot(cfg, th, g)
            r = s.compute()
            r["_snap"] = s
            rows.append(r)
    return rows


def main(argv):
    if len(argv) != 2:
        print("usage: pair_reference.py PAIR.yaml", file=sys.stderr)
        return 2
    cfg = load(argv[1])
    print(",".join(COLUMNS + ["net_distance_nm"]))
    for r in sweep(cfg):
        print(",".join("%.12g" % r[c] for c in COLUMNS + ["net_distance_nm"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
