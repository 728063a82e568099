#!/usr/bin/python3
"""Void ratio and fabric of a state in horizontal slabs (issue 11's depth profiles).

usage: /usr/bin/python3 tools/analysis/depth_profile.py STATE.csv [--templates FILE]
           [--slab LENGTH_NM | --slabs N] [--out FILE.csv]

STATE.csv is a SPEC 12 state file (`# box_m: ...` then `id,template,x_m,...,qz`), e.g.
RUN/states/sedimentation.csv; its templates are RUN/templates.json unless --templates says
otherwise. The box between its floor and its top (the top wall, or the highest platelet
point when the top wall is far above the bed: see --top) is cut into horizontal slabs, either
of thickness --slab (in nm; the last slab is shorter) or --slabs equal ones (default 10).
For each slab:

  solid_fraction  V_solid / V_slab, where V_solid is the exact volume of every platelet
                  inside the slab: a platelet is a convex prism, the area of its horizontal
                  section is a quadratic in z between the heights of its vertices, and
                  Simpson's rule integrates each such piece exactly;
  e               (V_slab - V_solid) / V_solid (SPEC 11's void ratio, slab by slab);
  n, IF           the platelets whose centroid lies in the slab and their fabric index
                  sqrt(3 J2) of F_ij = (1/n) sum n_i n_j (SPEC 11, Eq. 20).

The slabs' solid volumes add up to the platelets' total volume whenever the slabs cover the
whole bed (the self-check printed at the end; what is missing lies below the floor or above
the top, in overlaps with those walls). Sections are not clipped at the side walls: a
platelet's overlap with one, a few nm, counts as inside the box. Writes the table as CSV (--out, atomically)
and prints it. Exit status 0, or 2 for bad input (the message names the file and line).
"""
import argparse
import csv
import json
import math
import os
import sys
import tempfile

import numpy as np


class InputError(Exception):
    pass


def read_state(path):
    """(box (6,), rows [(template, centre (3,), quaternion (4,))]) of a SPEC 12 state file."""
    box = None
    rows = []
    try:
        handle = open(path, newline="")
    except OSError as error:
        raise InputError(f"{path}: cannot be read ({error.strerror})") from None
    with handle:
        for number, line in enumerate(handle, start=1):
            text = line.strip()
            if not text:
                continue
            if text.startswith("#"):
                if text[1:].strip().startswith("box_m:"):
                    fields = text[1:].strip()[len("box_m:"):].split()
                    try:
                        box = np.array([float(v) for v in fields])
                    except ValueError:
                        box = None
                    if box is None or box.shape != (6,):
                        raise InputError(f"{path}:{number}: box_m needs six numbers "
                                         "(xmin ymin zmin xmax ymax zmax)")
                continue
            cells = next(csv.reader([text]))
            if cells[0] == "id":
                if cells != ["id", "template", "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"]:
                    raise InputError(f"{path}:{number}: header must be "
                                     "id,template,x_m,y_m,z_m,qw,qx,qy,qz")
                continue
            if len(cells) != 9:
                raise InputError(f"{path}:{number}: expected 9 columns, found {len(cells)}")
            try:
                template = int(cells[1])
                values = [float(v) for v in cells[2:]]
            except ValueError:
                raise InputError(f"{path}:{number}: not a number in {text!r}") from None
            q = np.array(values[3:])
            if not all(math.isfinite(v) for v in values) or abs(np.linalg.norm(q) - 1) > 1e-6:
                raise InputError(f"{path}:{number}: a finite centre and a unit quaternion "
                                 "are expected")
            rows.append((template, np.array(values[:3]), q))
    if box is None:
        raise InputError(f"{path}: no '# box_m:' line")
    if not rows:
        raise InputError(f"{path}: no platelets")
    return box, rows


def read_templates(path):
    """[(polygon (k, 2) [m], thickness [m])] indexed by id."""
    try:
        with open(path) as handle:
            data = json.load(handle)
        templates = {}
        for t in data["templates"]:
            polygon = np.array(t["polygon_m"], dtype=float)
            if polygon.ndim != 2 or polygon.shape[1] != 2 or len(polygon) < 3:
                raise ValueError("a polygon needs at least three [x, y] vertices")
            templates[int(t["id"])] = (polygon, float(t["thickness_m"]))
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise InputError(f"{path}: not a templates.json of SPEC 12 ({error})") from None
    return templates


def rotation(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


class Prism:
    """A platelet in the world: its vertices and edges (a convex prism)."""

    def __init__(self, polygon, thickness, centre, q):
        r = rotation(q)
        k = len(polygon)
        body = [(px, py, s * 0.5 * thickness) for s in (-1.0, 1.0) for px, py in polygon]
        self.vertices = np.array(body) @ r.T + centre
        self.edges = ([(i, (i + 1) % k) for i in range(k)] +
                      [(k + i, k + (i + 1) % k) for i in range(k)] +
                      [(i, k + i) for i in range(k)])
        self.heights = np.unique(self.vertices[:, 2])  # where the section's quadratic changes
        self.normal = r[:, 2]
        area = 0.5 * abs(sum(polygon[i, 0] * polygon[(i + 1) % k, 1] -
                             polygon[(i + 1) % k, 0] * polygon[i, 1] for i in range(k)))
        self.volume = area * thickness

    def section_area(self, z):
        """Area of the horizontal section at height z [m^2] (0 outside)."""
        points = []
        for a, b in self.edges:
            za, zb = self.vertices[a, 2], self.vertices[b, 2]
            if (za - z) * (zb - z) > 0 or za == zb:
                continue
            t = (z - za) / (zb - za)
            points.append(self.vertices[a, :2] + t * (self.vertices[b, :2] - self.vertices[a, :2]))
        if len(points) < 3:
            return 0.0
        pts = np.array(points)
        centre = pts.mean(axis=0)
        order = np.argsort(np.arctan2(pts[:, 1] - centre[1], pts[:, 0] - centre[0]))
        p = pts[order]
        return 0.5 * abs(np.dot(p[:, 0], np.roll(p[:, 1], -1)) - np.dot(p[:, 1], np.roll(p[:, 0], -1)))

    def volume_between(self, z0, z1):
        """Exact volume of the prism between the planes z0 < z1 [m^3]."""
        lo, hi = max(z0, self.heights[0]), min(z1, self.heights[-1])
        if hi <= lo:
            return 0.0
        cuts = [lo] + [h for h in self.heights if lo < h < hi] + [hi]
        areas = [self.section_area(z) for z in cuts]
        total = 0.0
        for k in range(len(cuts) - 1):
            # The section is a quadratic in z between vertex heights: Simpson is exact.
            a, b = cuts[k], cuts[k + 1]
            total += (b - a) / 6.0 * (areas[k] + 4.0 * self.section_area(0.5 * (a + b))
                                      + areas[k + 1])
        return total


def fabric_index(normals):
    if not normals:
        return math.nan
    n = np.array(normals)
    f = n.T @ n / len(n)
    dev = f - np.trace(f) / 3.0 * np.eye(3)
    return math.sqrt(1.5 * np.sum(dev * dev))  # sqrt(3 J2), J2 = dev:dev / 2


def profile(box, prisms, centres, edges):
    area = (box[3] - box[0]) * (box[4] - box[1])
    rows = []
    for z0, z1 in zip(edges[:-1], edges[1:]):
        solid = sum(p.volume_between(z0, z1) for p in prisms)
        inside = [p.normal for p, c in zip(prisms, centres) if z0 <= c[2] < z1]
        volume = area * (z1 - z0)
        rows.append({
            "z_lo_m": z0, "z_hi_m": z1, "n": len(inside),
            "solid_fraction": solid / volume,
            "e": (volume - solid) / solid if solid > 0 else math.inf,
            "IF": fabric_index(inside),
            "solid_m3": solid,
        })
    return rows


def write_atomically(path, rows):
    folder = os.path.dirname(os.path.abspath(path))
    handle = tempfile.NamedTemporaryFile("w", dir=folder, delete=False, newline="",
                                         prefix=".depth_profile.", suffix=".tmp")
    try:
        with handle:
            writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
            writer.writeheader()
            for row in rows:
                writer.writerow({k: (f"{v:.10g}" if isinstance(v, float) else v)
                                 for k, v in row.items()})
        os.replace(handle.name, path)
    except BaseException:
        os.unlink(handle.name)
        raise


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("state")
    parser.add_argument("--templates", help="templates.json (default: the run's, beside states/)")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--slab", type=float, metavar="NM", help="slab thickness [nm]")
    group.add_argument("--slabs", type=int, metavar="N", help="number of equal slabs")
    parser.add_argument("--top", choices=("bed", "box"), default="bed",
                        help="slabs up to the highest platelet point (bed, default) or the "
                             "top wall (box)")
    parser.add_argument("--out", help="CSV file to write")
    args = parser.parse_args(argv)
    try:
        if args.slab is not None and not args.slab > 0:
            raise InputError("--slab must be > 0 nm")
        if args.slabs is not None and args.slabs < 1:
            raise InputError("--slabs must be >= 1")
        box, rows = read_state(args.state)
        templates_path = args.templates or os.path.join(
            os.path.dirname(os.path.dirname(os.path.abspath(args.state))), "templates.json")
        templates = read_templates(templates_path)
        prisms, centres = [], []
        for number, (template, centre, q) in enumerate(rows):
            if template not in templates:
                raise InputError(f"{args.state}: platelet {number} refers to template "
                                 f"{template}, which {templates_path} does not have")
            polygon, thickness = templates[template]
            prisms.append(Prism(polygon, thickness, centre, q))
            centres.append(centre)
    except InputError as error:
        print(f"depth_profile: {error}", file=sys.stderr)
        return 2
    bottom = box[2]
    top = box[5] if args.top == "box" else max(p.vertices[:, 2].max() for p in prisms)
    if args.slab is not None:
        step = args.slab * 1e-9
        count = max(1, math.ceil((top - bottom) / step - 1e-9))
        edges = [bottom + k * step for k in range(count)] + [top]
    else:
        count = args.slabs or 10
        edges = list(np.linspace(bottom, top, count + 1))
    table = profile(box, prisms, centres, edges)
    if args.out:
        write_atomically(args.out, table)
    print(f"{'z_lo_um':>8} {'z_hi_um':>8} {'n':>4} {'solid':>7} {'e':>8} {'IF':>6}")
    for r in table:
        print(f"{r['z_lo_m'] * 1e6:8.3f} {r['z_hi_m'] * 1e6:8.3f} {r['n']:4d} "
              f"{r['solid_fraction']:7.4f} {r['e']:8.3f} {r['IF']:6.3f}")
    total = sum(p.volume for p in prisms)
    inside = sum(r["solid_m3"] for r in table)
    print(f"solid volume in the slabs / platelets' volume = {inside / total:.12f}"
          f" (1 when the slabs cover the bed; less by what overlaps the floor or the top)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
