#!/usr/bin/env python3
"""Markdown table of a run folder's compression.csv (and the summary line), for docs/.

Usage: /usr/bin/python3 tools/plot/run_table.py RUN_DIR
"""
import csv
import json
import os
import sys


def cell(row, key, fmt):
    value = row.get(key, "")
    return fmt % float(value) if value not in ("", None) else ""


def main(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    print(
        "%s: %d platelets, %d threads; e after sedimentation %.3f (%s), e at the first level %.3f;"
        " %d steps in %.0f s (%.2f ms per step); C_c = %.2f."
        % (summary["name"], summary["platelets"], summary["threads"], summary["e_sedimentation"],
           summary.get("e_sedimentation_definition", "box"), summary.get("e_first_level", float("nan")),
           summary["steps"], summary["wall_time_s"], summary["wall_time_per_step_ms"],
           summary["compression_index_Cc"] or float("nan")))
    print()
    print("| target kPa | p top kPa | p bottom kPa | σzz contact kPa | e | Iv | C_N | contact C_N "
          "| FF | EF | other | I_F | mean ratio | in equilibrium |")
    print("|" + "---|" * 14)
    with open(os.path.join(run_dir, "compression.csv")) as f:
        for r in csv.DictReader(f):
            print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                cell(r, "target_kPa", "%.4g"), cell(r, "p_kPa", "%.4g"), cell(r, "p_bottom_kPa", "%.3g"),
                cell(r, "szz_kPa", "%.3g"), cell(r, "e", "%.3f"), cell(r, "Iv", "%.2f"),
                cell(r, "CN", "%.2f"), cell(r, "CN_contact", "%.2f"), r["n_face_face"],
                r["n_edge_face"], r["n_other"], cell(r, "IF", "%.3f"),
                cell(r, "mean_force_ratio", "%.2g"), "yes" if r["converged"] == "1" else "no"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
