"""Turns Google Benchmark JSON files into docs/PERFORMANCE.md (medians, with the machine)."""
import json
import platform
import subprocess
import sys
from datetime import date

HEADER = """# Performance

Written by `tools/bench/run-benchmarks.sh` from the Google Benchmark executables in
`tools/bench/`. Times are medians over repetitions, single core (`taskset -c 0`,
`OMP_NUM_THREADS=1`). Machines are shared and noisy: compare medians and ratios, not single runs.

"""


def cpu_model():
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                return line.split(":", 1)[1].strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return platform.processor() or "unknown"


def main(paths):
    rows = []
    context = None
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        context = context or data.get("context", {})
        for b in data["benchmarks"]:
            if b.get("aggregate_name") != "median":
                continue
            rows.append((b["run_name"], b.get("label", ""), b["real_time"], b["time_unit"],
                         b.get("cpu_time")))
    cores = context.get("num_cpus", "?") if context else "?"
    mhz = context.get("mhz_per_cpu", "?") if context else "?"
    out = [HEADER]
    out.append(f"Machine: {cpu_model()}, {cores} cores at {mhz} MHz, "
               f"{platform.system()} {platform.release()}; measured {date.today().isoformat()}.\n")
    out.append("| benchmark | case | median time | unit |")
    out.append("|---|---|---|---|")
    for name, label, t, unit, _ in rows:
        out.append(f"| `{name}` | {label} | {t:.3g} | {unit} |")
    out.append("")
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
