#!/usr/bin/env python3
"""Beyond the bounds: is a tuned gain that sits at a bound of its search range held back by it?

For every tuned gain within 1 % of a bound of its range (of the span, on the range's scale) and
on a log scale, `plan` writes a tuning file that fixes every other gain of that controller at its
tuned value and searches the one gain alone, with the study's training episodes, objective and
seed, over a range two decades beyond the bound and one decade inside it. `mrm-ftc tune` runs
each file (scripts/fair_comparison.sh does, into OUT_bounds/NAME/); `results` and `figure` read
what the runs wrote, for scripts/fair_comparison_report.py.

A bound is **binding** when a point beyond it beats the tuned objective by more than
MATERIAL (0.1 %) of it. The scan also gives the objective's spread along the gain (largest less
smallest sample, as a share of the tuned objective), so that a reader can judge the threshold.

Linear ranges are not scanned: in this study they are the laws' own bounds (alpha1, alpha2,
nftsmc's lambda), and a value beyond them is not a valid gain.

Usage:
  bound_scan.py plan TUNE_DIR TUNING_FILE SCAN_DIR BUDGET [MAX]
      TUNE_DIR: the output of `mrm-ftc tune TUNING_FILE`; writes SCAN_DIR/CONTROLLER__GAIN.yaml
      (SCAN_DIR emptied first), for at most MAX gains (default: all; the short run's check uses 2),
      and prints their paths, one a line
Needs PyYAML (Debian python3-yaml) for plan, matplotlib for the figure.
"""
import csv
import json
import math
import os
import shutil
import sys

BOTTOM, TOP = "bottom", "top"
MATERIAL = 1e-3  # a scan's best beyond the bound must beat the tuned objective by more than this share
POPULATION = 10  # pso_gen's; a scan's budget is a multiple of it


def fail(message):
    print(f"bound_scan.py: {message}", file=sys.stderr)
    sys.exit(2)


def position(value, lo, hi, scale):
    """Where VALUE lies in [LO, HI] on SCALE, 0 (bottom) to 1 (top)."""
    if scale == "log":
        return (math.log(value) - math.log(lo)) / (math.log(hi) - math.log(lo))
    return (value - lo) / (hi - lo)


def gains_at_bound(tuning):
    """[(controller, gain, value, lo, hi, scale, side)] for the tuned gains of a tuning.json within
    1 % of a bound of their range (of its span, on its scale)."""
    found = []
    for c, info in tuning["controllers"].items():
        for r in info["tuned"]:
            lo, hi, v = r["range"][0], r["range"][1], info["best_gains"][r["gain"]]
            u = position(v, lo, hi, r["scale"])
            if u <= 0.01 or u >= 0.99:
                found.append((c, r["gain"], v, lo, hi, r["scale"], BOTTOM if u <= 0.01 else TOP))
    return found


def scan_range(lo, hi, side):
    """Two decades beyond the bound, one inside it (a log range)."""
    return [lo / 100.0, lo * 10.0] if side == BOTTOM else [hi / 10.0, hi * 100.0]


def plan(tune_dir, tuning_file, scan_dir, budget, most=None):
    import yaml
    if budget < 2 * POPULATION or budget % POPULATION:
        fail(f"BUDGET must be a multiple of {POPULATION}, at least {2 * POPULATION}; got {budget}")
    with open(os.path.join(tune_dir, "tuning.json")) as f:
        tuning = json.load(f)
    with open(tuning_file) as f:
        spec = yaml.safe_load(f)
    here = os.path.dirname(os.path.abspath(tuning_file))
    entries = {e.get("name", e["type"]): e for e in spec["controllers"]}
    if os.path.isdir(scan_dir):
        shutil.rmtree(scan_dir)
    os.makedirs(scan_dir)
    for c, gain, v, lo, hi, scale, side in [b for b in gains_at_bound(tuning) if b[5] == "log"][:most]:
        entry = entries[c]
        fixed = dict(entry.get("gains") or {})
        fixed.update({k: x for k, x in tuning["controllers"][c]["best_gains"].items() if k != gain})
        controller = {"type": entry["type"], "name": c, "gains": fixed}
        if entry.get("options"):
            controller["options"] = entry["options"]
        controller["tune"] = {gain: {"range": scan_range(lo, hi, side), "scale": "log"}}
        doc = {"training": {k: os.path.join(here, p) for k, p in spec["training"].items()},
               "budget": budget, "seed": spec["seed"],
               "algorithm": {"name": "pso_gen", "population": POPULATION},
               "objective": spec["objective"], "controllers": [controller]}
        path = os.path.join(scan_dir, f"{c}__{gain}.yaml")
        with open(path, "w") as f:
            f.write(f"# scripts/bound_scan.py: {c} {gain} = {v:.6g} sits at the {side} of [{lo:g}, {hi:g}] in "
                    f"{os.path.relpath(tune_dir)}; the other gains fixed at the tuned point\n")
            yaml.safe_dump(doc, f, sort_keys=False)
        print(path)


def results(tune_dir, scan_dir):
    """One dict per scanned gain (the order of gains_at_bound), from the scans' outputs."""
    with open(os.path.join(tune_dir, "tuning.json")) as f:
        tuning = json.load(f)
    found = []
    for c, gain, v, lo, hi, scale, side in gains_at_bound(tuning):
        r = {"controller": c, "gain": gain, "tuned": v, "range": [lo, hi], "side": side, "scanned": False,
             "why_not": "a linear range" if scale != "log" else "no scan was run"}
        found.append(r)
        run = os.path.join(scan_dir, f"{c}__{gain}")
        if scale != "log" or not os.path.isfile(os.path.join(run, "tuning.json")):
            continue
        with open(os.path.join(run, "tuning.json")) as f:
            scan = json.load(f)
        with open(os.path.join(run, "history.csv")) as f:
            pts = sorted((float(row[gain]), float(row["objective"])) for row in csv.DictReader(f))
        tuned_objective = tuning["controllers"][c]["best_objective"][0]
        beyond = [(x, y) for x, y in pts if (x < lo if side == BOTTOM else x > hi)]
        best = min(beyond, key=lambda p: p[1]) if beyond else None
        r.update(scanned=True, scan_range=scan["controllers"][c]["tuned"][0]["range"], points=pts,
                 evaluations=len(pts), beyond=len(beyond), tuned_objective=tuned_objective,
                 best_beyond=best,
                 gain_share=None if best is None else (tuned_objective - best[1]) / tuned_objective,
                 spread=(max(y for _, y in pts) - min(y for _, y in pts)) / tuned_objective)
        r["binding"] = r["gain_share"] is not None and r["gain_share"] > MATERIAL
    return found


def figure(found, out_dir):
    """bound_scan.png in OUT_DIR: the objective along each scanned gain, relative to the tuned point."""
    from mrm_plot_style import plt, save
    scanned = [r for r in found if r["scanned"]]
    if not scanned:
        return None
    fig, axes = plt.subplots(1, len(scanned), figsize=(4.4 * len(scanned), 3.4), squeeze=False)
    for ax, r in zip(axes[0], scanned):
        lo, hi = r["range"]
        ax.axvspan(lo, hi, color="0.92", lw=0, label="the study's search range")
        xs = [p[0] for p in r["points"]]
        ys = [100.0 * (p[1] / r["tuned_objective"] - 1.0) for p in r["points"]]
        ax.plot(xs, ys, "o", ms=3.5, color="tab:red", label="one gain searched, the others tuned")
        ax.plot([r["tuned"]], [0.0], "*", ms=11, color="k", label="the tuned point")
        ax.axhline(-100.0 * MATERIAL, color="0.4", lw=0.8, ls=":", label=f"{100 * MATERIAL:g} % better")
        ax.set_xscale("log")
        ax.set_xlim(*r["scan_range"])
        ax.set_xlabel(f"{r['controller']} {r['gain']}")
        ax.set_title(f"{r['gain']} at the {r['side']} of [{lo:g}, {hi:g}]", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("training objective vs the tuned point (%)")
    axes[0][-1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    fig.suptitle("Beyond the bounds: the objective along each gain tuned to a bound", fontsize=10)
    os.makedirs(out_dir, exist_ok=True)
    save(fig, out_dir, "bound_scan")
    return os.path.join(out_dir, "bound_scan.png")


def main(argv):
    if len(argv) in (6, 7) and argv[1] == "plan":
        try:
            budget, most = int(argv[5]), int(argv[6]) if len(argv) == 7 else None
        except ValueError:
            fail(f"BUDGET and MAX must be whole numbers; got {' '.join(argv[5:])!r}")
        plan(argv[2], argv[3], argv[4], budget, most)
        return 0
    print(__doc__, file=sys.stderr)
    return 64


if __name__ == "__main__":
    sys.exit(main(sys.argv))
