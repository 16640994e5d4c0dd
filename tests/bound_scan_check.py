#!/usr/bin/env python3
"""ctest bound_scan: scripts/bound_scan.py plans a scan for a tuned gain at a bound of a log range
and none for a gain inside its range or on a linear one; `mrm-ftc tune` runs the planned file and
results() reads it back.
  bound_scan_check.py SOURCE_DIR MRM_FTC SCRATCH"""
import json
import os
import shutil
import subprocess
import sys

src, cli, scratch = sys.argv[1:4]
sys.path.insert(0, os.path.join(src, "scripts"))
import bound_scan  # noqa: E402
import yaml  # noqa: E402

shutil.rmtree(scratch, ignore_errors=True)
tune_dir = os.path.join(scratch, "tune")
os.makedirs(tune_dir)
tuned = [{"gain": "sigma", "range": [3, 1000], "scale": "log"},       # at the bottom: scanned
         {"gain": "alpha2", "range": [1.01, 1.99], "scale": "linear"},  # at the top, linear: listed only
         {"gain": "k1", "range": [1, 1e4], "scale": "log"}]            # inside: neither
best = {"sigma": 3.0, "alpha2": 1.99, "k1": 15.0}
with open(os.path.join(tune_dir, "tuning.json"), "w") as f:
    json.dump({"controllers": {"nn_itsmc": {"type": "nn_itsmc", "tuned": tuned, "best_gains": best,
                                            "best_objective": [1.3]}}}, f)
failures = []
at = [(c, g, side) for c, g, _, _, _, _, side in bound_scan.gains_at_bound(json.load(open(os.path.join(tune_dir, "tuning.json"))))]
if at != [("nn_itsmc", "sigma", "bottom"), ("nn_itsmc", "alpha2", "top")]:
    failures.append(f"gains_at_bound found {at}")
scan_dir = os.path.join(scratch, "bounds")
planned = subprocess.run([sys.executable, os.path.join(src, "scripts", "bound_scan.py"), "plan", tune_dir,
                          os.path.join(src, "scenarios", "fair_comparison", "tuning.yaml"), scan_dir, "20"],
                         check=True, capture_output=True, text=True).stdout.split()
if [os.path.basename(p) for p in planned] != ["nn_itsmc__sigma.yaml"]:
    failures.append(f"planned {planned}")
else:
    spec = yaml.safe_load(open(planned[0]))
    c = spec["controllers"][0]
    if c["tune"] != {"sigma": {"range": [0.03, 30.0], "scale": "log"}}:
        failures.append(f"the scan's range: {c['tune']}")
    if c["gains"] != {"alpha2": 1.99, "k1": 15.0}:
        failures.append(f"the fixed gains: {c['gains']}")
    if "held_out" in spec or spec["budget"] != 20:
        failures.append("the scan runs held-out campaigns or has another budget")
    subprocess.run([cli, "tune", planned[0], "--out", planned[0][:-5], "--no-figures", "--workers", "2"],
                   check=True, stdout=subprocess.DEVNULL)
    r = bound_scan.results(tune_dir, scan_dir)
    if [x["scanned"] for x in r] != [True, False] or r[0]["evaluations"] != 20:
        failures.append(f"results: {[(x['gain'], x['scanned'], x.get('evaluations')) for x in r]}")
    elif r[0]["beyond"] != sum(1 for x, _ in r[0]["points"] if x < 3.0) or not r[0]["beyond"]:
        failures.append(f"the points beyond the bound: {r[0]['beyond']}")
bad = subprocess.run([sys.executable, os.path.join(src, "scripts", "bound_scan.py"), "plan", tune_dir,
                      os.path.join(src, "scenarios", "fair_comparison", "tuning.yaml"), scan_dir, "15"],
                     capture_output=True, text=True)
if bad.returncode != 2 or "BUDGET" not in bad.stderr:
    failures.append(f"a budget of 15 gave exit {bad.returncode}: {bad.stderr.strip()}")
for f in failures:
    print(f"FAIL {f}")
print("bound_scan: " + ("fine" if not failures else f"{len(failures)} failure(s)"))
sys.exit(1 if failures else 0)
