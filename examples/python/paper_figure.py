#!/usr/bin/env python3
"""A paper-style figure from mrm_ftc.simulate: the tracking errors of the three controllers on the
paper's fault scenario (as Fig. 6), |e| on a log axis, the faults marked.

Usage: paper_figure.py [--out DIR] [--duration S]
Writes DIR/errors_fault.png and prints each controller's per-joint RMSE (rad). Needs numpy and
matplotlib (Debian python3-numpy, python3-matplotlib) and mrm_ftc on the path (docs/python.md).
"""
import argparse
import os
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import mrm_ftc  # noqa: E402

SCENARIOS = pathlib.Path(__file__).resolve().parents[2] / "scenarios"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/python_figure")
    ap.add_argument("--duration", type=float, default=None, help="s (default: the scenario's 20 s)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    import yaml  # the scenario as a dict, so that its duration can be changed here
    scenario = yaml.safe_load((SCENARIOS / "paper_fault.yaml").read_text())
    if args.duration:
        scenario["simulation"]["duration"] = args.duration
    fault_times = [f["at"] for f in scenario.get("faults", [])]

    runs = {c: mrm_ftc.simulate(scenario, controller=c) for c in ("pid_smc", "nftsmc", "nn_itsmc")}
    n = sum(1 for k in next(iter(runs.values())).trajectory if k.startswith("e"))
    fig, axes = plt.subplots(n, 1, figsize=(8, 2.3 * n), sharex=True)
    for j, ax in enumerate(np.atleast_1d(axes), start=1):
        for name, r in runs.items():
            ax.semilogy(r.trajectory["t"], np.maximum(np.abs(r.trajectory[f"e{j}"]), 1e-12), lw=1.0, label=name)
        for t in fault_times:
            if t <= r.trajectory["t"][-1]:
                ax.axvline(t, color="0.4", ls="--", lw=0.8)
        ax.set_ylabel(f"|e{j}| (rad)")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t (s)")
    fig.suptitle("Tracking errors with faults (paper Fig. 6 style), from mrm_ftc.simulate")
    fig.tight_layout()
    path = os.path.join(args.out, "errors_fault.png")
    fig.savefig(path, dpi=120)
    for name, r in runs.items():
        rmse = ", ".join(f"{j['rmse_rad']:.3e}" for j in r.summary["joints"])
        print(f"{name:9s} RMSE per joint (rad): {rmse}; diverged: {r.summary['diverged']}")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
