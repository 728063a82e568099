#!/usr/bin/python3
"""Tests of tools/analysis/depth_profile.py against what is known exactly.

usage: /usr/bin/python3 test_depth_profile.py [PATH/TO/depth_profile.py]

- A flat square platelet (0.5 x 0.5 um, 40 nm thick, in a 1 x 1 um box) fills a quarter of
  each 10 nm slab it spans and nothing else; its fabric index is 1.
- A platelet tilted about two axes: each slab's volume equals a fine midpoint quadrature of its
  horizontal sections (to 1e-6), and the slabs add up to its volume (to 1e-12).
- Three platelets with orthogonal normals have a fabric index of exactly 0.
- Bad input (a quaternion that is not a unit one, an unknown template, a missing file) exits
  with status 2 and names the file (and the line).
Exit status 0 on success, 1 on failure.
"""
import csv
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCRIPT = os.path.join(HERE, "..", "..", "tools", "analysis", "depth_profile.py")
FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


def quaternion(axis, angle):
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])


def multiply(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def write_run(folder, platelets, box=(0, 0, 0, 1e-6, 1e-6, 2e-6)):
    os.makedirs(os.path.join(folder, "states"))
    s = 0.25e-6
    with open(os.path.join(folder, "templates.json"), "w") as handle:
        json.dump({"templates": [{"id": 0, "polygon_m": [[-s, -s], [s, -s], [s, s], [-s, s]],
                                  "thickness_m": 40e-9}]}, handle)
    path = os.path.join(folder, "states", "state.csv")
    with open(path, "w") as handle:
        handle.write("# box_m: " + " ".join(repr(float(v)) for v in box) + "\n")
        handle.write("id,template,x_m,y_m,z_m,qw,qx,qy,qz\n")
        for k, (template, centre, q) in enumerate(platelets):
            handle.write(",".join(str(v) for v in [k, template, *centre, *q]) + "\n")
    return path


def run(script, args):
    return subprocess.run([sys.executable, script, *args], capture_output=True, text=True)


def read_csv(path):
    with open(path, newline="") as handle:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(handle)]


def main():
    script = sys.argv[1] if len(sys.argv) > 1 else DEFAULT_SCRIPT
    spec = importlib.util.spec_from_file_location("depth_profile", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    identity = [1.0, 0.0, 0.0, 0.0]
    with tempfile.TemporaryDirectory() as tmp:
        # A flat platelet spanning z = 80-120 nm.
        state = write_run(os.path.join(tmp, "flat"), [(0, (0.5e-6, 0.5e-6, 100e-9), identity)])
        out = os.path.join(tmp, "flat.csv")
        result = run(script, [state, "--slab", "10", "--out", out])
        check(result.returncode == 0, f"flat: exit {result.returncode}: {result.stderr}")
        rows = read_csv(out)
        check(len(rows) == 12, f"flat: 12 slabs up to the platelet's top, got {len(rows)}")
        for r in rows:
            inside = 80e-9 - 1e-15 < 0.5 * (r["z_lo_m"] + r["z_hi_m"]) < 120e-9
            expected = 0.25 if inside else 0.0
            check(abs(r["solid_fraction"] - expected) < 1e-12,
                  f"flat: slab {r['z_lo_m']:.3g}: solid fraction {r['solid_fraction']} != {expected}")
        centre_row = [r for r in rows if r["z_lo_m"] <= 100e-9 < r["z_hi_m"]][0]
        check(centre_row["n"] == 1 and abs(centre_row["IF"] - 1) < 1e-12,
              f"flat: the centroid's slab has n 1 and IF 1, got {centre_row['n']}, {centre_row['IF']}")

        # A tilted platelet: exact slab volumes against a fine quadrature of the sections.
        q = multiply(quaternion((1, 0, 0), 0.5), quaternion((0, 1, 0), 0.35))
        polygon = np.array([[-0.25e-6, -0.25e-6], [0.25e-6, -0.25e-6], [0.25e-6, 0.25e-6],
                            [-0.25e-6, 0.25e-6]])
        prism = module.Prism(polygon, 40e-9, np.array([0.5e-6, 0.5e-6, 0.4e-6]), q)
        zmin, zmax = prism.vertices[:, 2].min(), prism.vertices[:, 2].max()
        edges = np.linspace(zmin - 10e-9, zmax + 10e-9, 8)
        total = 0.0
        for z0, z1 in zip(edges[:-1], edges[1:]):
            exact = prism.volume_between(z0, z1)
            total += exact
            m = 4000
            h = (z1 - z0) / m
            quadrature = sum(prism.section_area(z0 + (k + 0.5) * h) for k in range(m)) * h
            check(abs(exact - quadrature) <= 1e-6 * prism.volume,
                  f"tilted: slab {z0:.3g}-{z1:.3g}: {exact} against quadrature {quadrature}")
        check(abs(total - prism.volume) <= 1e-12 * prism.volume,
              f"tilted: slabs add to {total}, volume {prism.volume}")

        # Orthogonal normals: isotropic fabric.
        qx = quaternion((1, 0, 0), math.pi / 2)
        qy = quaternion((0, 1, 0), math.pi / 2)
        check(abs(module.fabric_index([np.array([0, 0, 1.0]), np.array([0, 1.0, 0]),
                                       np.array([1.0, 0, 0])])) < 1e-12,
              "orthogonal normals: IF 0")
        state = write_run(os.path.join(tmp, "three"), [(0, (0.3e-6, 0.3e-6, 0.4e-6), identity),
                                                      (0, (0.5e-6, 0.5e-6, 0.4e-6), qx),
                                                      (0, (0.7e-6, 0.7e-6, 0.4e-6), qy)])
        result = run(script, [state, "--slabs", "1"])
        check(result.returncode == 0 and "0.000" in result.stdout.splitlines()[1],
              f"three: one slab with IF 0: {result.stdout} {result.stderr}")

        # Bad input.
        state = write_run(os.path.join(tmp, "bad"), [(0, (0.5e-6, 0.5e-6, 0.1e-6),
                                                      [1.0, 1.0, 0.0, 0.0])])
        result = run(script, [state])
        check(result.returncode == 2 and "state.csv:3:" in result.stderr,
              f"bad quaternion: exit 2 naming line 3, got {result.returncode}: {result.stderr}")
        state = write_run(os.path.join(tmp, "unknown"), [(5, (0.5e-6, 0.5e-6, 0.1e-6), identity)])
        result = run(script, [state])
        check(result.returncode == 2 and "template 5" in result.stderr,
              f"unknown template: exit 2, got {result.returncode}: {result.stderr}")
        result = run(script, [os.path.join(tmp, "missing.csv")])
        check(result.returncode == 2 and "missing.csv: cannot be read" in result.stderr,
              f"missing state: exit 2, got {result.returncode}: {result.stderr}")
    if FAILURES:
        print(f"{len(FAILURES)} failure(s)")
        return 1
    print("depth_profile: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
