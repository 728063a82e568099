#!/usr/bin/python3
"""Smoke test of tools/plot/plot_run.py on synthetic run directories.

usage: /usr/bin/python3 test_plot_run.py [PATH/TO/plot_run.py]

Builds, in a temporary folder, a run with a full compression curve (extra columns, columns
out of the documented order, empty and NaN Iv cells, a p = 0 row after sedimentation, a
summary.json with a name) and a run with a single row and no summary.json; runs the script
on both together and on the single-row run alone, and checks that the four PNG files exist
and are PNG images. Exit status 0 on success, 1 on failure.
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCRIPT = os.path.join(HERE, "..", "..", "tools", "plot", "plot_run.py")
FIGURES = ("e_logp.png", "iv_logp.png", "e_cn.png", "e_if.png")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def write_run(folder, rows, name=None):
    os.makedirs(folder)
    header = ["state", "step", "IF", "e", "p_kPa", "target_kPa", "p_top_kPa", "Iv", "CN",
              "CN_contact", "converged", "p_window_kPa"]
    with open(os.path.join(folder, "compression.csv"), "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        for row in rows:
            writer.writerow([row.get(column, "") for column in header])
    if name is not None:
        with open(os.path.join(folder, "summary.json"), "w") as handle:
            json.dump({"name": name, "e_sedimentation": rows[0]["e"]}, handle)


def synthetic_curve():
    rows = [{"state": "sedimentation", "step": 0, "IF": 0.21, "e": 3.3, "p_kPa": 0.0,
             "p_top_kPa": 0.0, "Iv": "", "CN": 2.1, "CN_contact": 0.4}]
    for k in range(17):
        p = 10 ** (k / 4.0)  # 1 kPa to 10 MPa
        e = 3.2 - 0.55 * math.log10(p)
        iv = (e - (3.2 - 1.1)) / 0.55
        rows.append({"state": f"p{k:02d}", "step": 1000 * (k + 1), "IF": 0.22 + 0.03 * k,
                     "e": e, "p_kPa": 0.9 * p, "target_kPa": p, "p_top_kPa": 1.01 * p,
                     "Iv": "nan" if k == 3 else iv, "CN": 2.2 + 0.2 * k,
                     "CN_contact": 0.5 + 0.15 * k, "converged": 0 if k in (1, 2) else 1,
                     "p_window_kPa": 1.005 * p})
    return rows


def check_figures(out, failures, what):
    for name in FIGURES:
        path = os.path.join(out, name)
        if not os.path.isfile(path):
            failures.append(f"{what}: {name} missing")
            continue
        with open(path, "rb") as handle:
            if handle.read(8) != PNG_SIGNATURE:
                failures.append(f"{what}: {name} is not a PNG")


def run(script, args, env, failures, what):
    result = subprocess.run([sys.executable, script] + args, env=env, capture_output=True,
                            text=True, timeout=120)
    if result.returncode != 0:
        failures.append(f"{what}: exit {result.returncode}\n{result.stdout}{result.stderr}")
    return result


def main():
    script = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else DEFAULT_SCRIPT)
    failures = []
    with tempfile.TemporaryDirectory(prefix="claydem_plot_run_") as tmp:
        env = dict(os.environ, MPLCONFIGDIR=os.path.join(tmp, "mpl"))
        full = os.path.join(tmp, "n0.16")
        single = os.path.join(tmp, "single_row")
        write_run(full, synthetic_curve(), name="n = 0.16 mol/L")
        write_run(single, [{"state": "sedimentation", "step": 0, "IF": 0.3, "e": 4.0,
                            "p_kPa": 2.0, "p_top_kPa": 2.0, "Iv": "", "CN": 2.5,
                            "CN_contact": 0.7}])

        out = os.path.join(tmp, "figures")
        run(script, [full, single, "--out", out], env, failures, "two runs")
        check_figures(out, failures, "two runs")

        out_single = os.path.join(tmp, "figures_single")
        run(script, [single, "--out", out_single], env, failures, "single row")
        check_figures(out_single, failures, "single row")

        result = subprocess.run([sys.executable, script, os.path.join(tmp, "absent"),
                                 "--out", out], env=env, capture_output=True, text=True,
                                timeout=120)
        if result.returncode == 0 or "compression.csv" not in result.stderr:
            failures.append("a missing run directory must fail naming compression.csv, got "
                            f"exit {result.returncode}: {result.stderr}")

    for failure in failures:
        print("FAIL:", failure)
    print("plot_run:", "ok" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
