#!/usr/bin/env python3
"""Figures of an `mrm-ftc tune` output directory.

Usage: plot_tuning.py DIR [--figures OUT]
Reads DIR/history.csv (one row per objective evaluation: controller, evaluation, objective
[, objective2], gains) and DIR/tuning.json, and writes into OUT (default DIR/figures), as PNG and SVG:
  convergence   the best objective so far against the evaluations, every controller on one plot
                (log axis), as steps (it changes only at an evaluation that improves on it); for the
                two-objective form the best rmse + chattering_weight x total variation, the number
                the tuner picks tuned.yaml by
  fronts        two-objective form only: each controller's Pareto front (DIR/<controller>/front.csv),
                total RMSE against total variation of u, both summed over the training episodes
Names and colours: those of every mrm-ftc figure (mrm_plot_style.py); legends outside the data;
the same inputs give the same bytes. Needs numpy and matplotlib (Debian python3-numpy,
python3-matplotlib).
"""
import csv
import json
import os
import sys

import numpy as np

# Names, colours and saving: the same for every figure (mrm_plot_style.py, the same directory).
from mrm_plot_style import Palette, plt, save


def fail(message):
    print(f"plot_tuning.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_rows(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: cannot read ({e.strerror})")


def main(argv):
    args = argv[1:]
    if len(args) not in (1, 3) or args[0].startswith("-") or (len(args) == 3 and args[1] != "--figures"):
        fail("usage: plot_tuning.py DIR [--figures OUT]")
    run_dir = args[0]
    out_dir = args[2] if len(args) == 3 else os.path.join(run_dir, "figures")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(run_dir, "tuning.json")) as f:
        tuning = json.load(f)
    rows = read_rows(os.path.join(run_dir, "history.csv"))
    pareto = tuning["objective"]["form"] == "pareto"
    w = tuning["objective"]["chattering_weight"]
    palette = Palette(list(tuning["controllers"].keys()), {c: v["type"] for c, v in tuning["controllers"].items()})
    ctls = palette.names

    def legend_outside(ax):
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, frameon=False)

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for c in ctls:
        mine = [r for r in rows if r["controller"] == c]
        f = np.array([float(r["objective"]) + (w * float(r["objective2"]) if pareto else 0.0) for r in mine])
        # "best so far" holds until the next improvement: a step at each evaluation that improves
        ax.step(np.arange(1, len(f) + 1), np.minimum.accumulate(f), where="post", lw=1.4, **palette.line(c))
    ax.set_yscale("log")
    ax.set_xlabel("objective evaluations")
    ax.set_ylabel("best objective so far" + (" (rmse + w TV)" if pareto else "") + "\nover the training episodes")
    ax.set_title(f"Convergence: {tuning['algorithm']['name']}, {tuning['budget']} evaluations per controller",
                 fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    legend_outside(ax)
    save(fig, out_dir, "convergence")

    if pareto:
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        for c in ctls:
            front = sorted(read_rows(os.path.join(run_dir, c, "front.csv")), key=lambda r: float(r["total_variation"]))
            x = [float(r["total_variation"]) for r in front]
            y = [float(r["rmse"]) for r in front]
            ax.step(x, y, where="post", color=palette.color(c), alpha=0.5)
            ax.plot(x, y, palette.marker(c), color=palette.color(c), label=palette.label(c), markersize=4, ls="none")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("total variation of u, summed over the training episodes (N m/s, motor side)")
        ax.set_ylabel("total RMSE, summed (rad)")
        ax.set_title(f"Pareto fronts ({tuning['algorithm']['name']}), {tuning['budget']} evaluations per controller",
                     fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        legend_outside(ax)
        save(fig, out_dir, "fronts")


if __name__ == "__main__":
    main(sys.argv)
