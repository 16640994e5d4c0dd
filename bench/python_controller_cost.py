#!/usr/bin/python3
"""The cost of a Python controller's update against the built-in laws (docs/python.md).

Runs the acceptance campaign base (tests/fixtures/campaign_base.yaml: mrm3, 3 joints, control period
1e-4 s) for DURATION s with the built-in pd_jtf and nn_itsmc, and with Python classes: examples/
python/python_controller.py's PdJtf (the same law) and a class whose update returns 0.0 (the call
itself). Per run, summary.json's wall_time_s (the loop: plant, controller, no output) divided by
the updates (steps x joints); the best of REPEATS runs each. The Python figure minus pd_jtf's is
the price of the call into Python per module and control period.
Usage: PYTHONPATH=build/python bench/python_controller_cost.py [--duration S] [--repeats N] [--record docs/python.md]
"""
import argparse
import importlib.util
import os
import pathlib
import subprocess
import sys
import tempfile

import yaml

import mrm_ftc

ROOT = pathlib.Path(__file__).resolve().parents[1]


class Zero:
    def __init__(self, joint):
        pass

    def update(self, signals, dt):
        return 0.0


def example_pd_jtf():
    spec = importlib.util.spec_from_file_location("python_controller", ROOT / "examples/python/python_controller.py")
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    return m.PdJtf


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=1.0)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--record", default=None)
    a = ap.parse_args()
    d = yaml.safe_load((ROOT / "tests/fixtures/campaign_base.yaml").read_text())
    d["robot"] = str(ROOT / "tests/fixtures/robots/mrm3_viscous.yaml")
    d["simulation"]["duration"] = a.duration
    d["output"] = {"every": 1000}
    tmp = pathlib.Path(tempfile.mkdtemp())
    path = tmp / "base.yaml"
    path.write_text(yaml.safe_dump(d))
    runs = [("pd_jtf (built in)", "pd_jtf"), ("nn_itsmc (built in)", "nn_itsmc"),
            ("PdJtf (Python, examples/python)", example_pd_jtf()), ("Zero (Python, returns 0.0)", Zero)]
    load = os.getloadavg()
    per_update = {}
    lines = []
    for label, c in runs:
        best = min(mrm_ftc.simulate(str(path), controller=c).summary["wall_time_s"] for _ in range(a.repeats))
        s = mrm_ftc.simulate(str(path), controller=c).summary
        updates = (s["steps"] + 1) * len(s["joints"])
        per_update[label] = best / updates
        lines.append(f"{label:34s} {best:8.3f} s  {1e6 * best / updates:8.3f} us per joint update (loop incl. plant)")
    extra = per_update["PdJtf (Python, examples/python)"] - per_update["pd_jtf (built in)"]
    lines.append(f"Python PdJtf minus built-in pd_jtf: {1e6 * extra:.3f} us per joint update "
                 f"({per_update['PdJtf (Python, examples/python)'] / per_update['pd_jtf (built in)']:.1f} x the "
                 f"built-in run's loop time)")
    load_after = os.getloadavg()
    rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True).stdout.strip()
    head = (f"{a.duration} s at 1e-4 s, 3 joints, best of {a.repeats}; Python {sys.version.split()[0]}; "
            f"commit {rev}; load average (1 min) {load[0]:.2f} before, {load_after[0]:.2f} after")
    report = head + "\n" + "\n".join(lines)
    print(report)
    if a.record:
        rp = tmp / "report.txt"
        rp.write_text(report + "\n")
        subprocess.run(["/usr/bin/python3", str(ROOT / "bench/record_block.py"), a.record, "python_controller_cost.py",
                        str(rp), "bench/python_controller_cost.py"], check=True)


if __name__ == "__main__":
    main()
