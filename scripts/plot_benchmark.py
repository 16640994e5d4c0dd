#!/usr/bin/env python3
"""Figures of an `mrm-ftc benchmark` output directory (docs/benchmark.md, "The scorecard").

Usage: plot_benchmark.py DIR [--figures OUT]
Reads DIR/scorecard.json (the suite's entries, the submitted controller's name) and each entry's
DIR/episodes/CLASS_ARM.csv (the submitted controller's episodes and the reference rows, on the
same draws) and writes, into OUT (default DIR/figures), one figure per fault class as PNG and SVG:
  CLASS   one panel per arm: the total RMSE of every episode per controller (horizontal boxes on a
          log axis, every episode a dot), the submitted controller first and drawn in black;
          diverged episodes are left out of the boxes and counted beside the controller's name.
Names and colours of the shipped controllers are those of every mrm-ftc figure (mrm_plot_style.py).
The same tables give the same bytes. Needs numpy and matplotlib.
"""
import csv
import json
import math
import os
import sys

import numpy as np

from mrm_plot_style import Palette, plt, save  # noqa: E402


def fail(message):
    print(f"plot_benchmark.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_rows(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"{path}: cannot read ({e.strerror})")
    header, body = rows[0], rows[1:]
    ci, ti, di = header.index("controller"), header.index("rmse_total"), header.index("diverged")
    per = {}
    for r in body:
        total = float(r[ti]) if r[ti] != "" else math.nan
        per.setdefault(r[ci], []).append((total, r[di] == "1"))
    return per


def main(argv):
    if len(argv) not in (2, 4) or (len(argv) == 4 and argv[2] != "--figures"):
        fail("usage: plot_benchmark.py DIR [--figures OUT]")
    d = argv[1]
    out = argv[3] if len(argv) == 4 else os.path.join(d, "figures")
    try:
        with open(os.path.join(d, "scorecard.json")) as f:
            card = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{d}/scorecard.json: cannot read ({e})")
    os.makedirs(out, exist_ok=True)
    submitted = card["submitted"]["name"]
    classes = []
    for e in card["entries"]:
        if e["class"] not in classes:
            classes.append(e["class"])
    for cls in classes:
        entries = [e for e in card["entries"] if e["class"] == cls]
        tables = [read_rows(os.path.join(d, "episodes", e["id"] + ".csv")) for e in entries]
        refs = [c for c in tables[0] if c != submitted]
        palette = Palette(refs)
        order = [submitted] + palette.names  # the submitted first, the references in legend order
        fig, axes = plt.subplots(1, len(entries), figsize=(4.2 * len(entries) + 1.5, 0.38 * len(order) + 1.6),
                                 squeeze=False, sharey=True)
        for ax, e, per in zip(axes[0], entries, tables):
            data, labels, colors = [], [], []
            for k, c in enumerate(order):
                rows = per.get(c, [])
                ok = np.array([t for t, div in rows if not div and math.isfinite(t) and t > 0])
                diverged = sum(1 for _, div in rows if div)
                data.append(ok if ok.size else np.array([math.nan]))
                name = c if c == submitted else palette.label(c)
                labels.append(f"{name}" + (f" ({diverged} diverged)" if diverged else ""))
                colors.append("black" if c == submitted else palette.color(c))
            positions = np.arange(len(order))[::-1]
            parts = ax.boxplot([x[np.isfinite(x)] if np.isfinite(x).any() else [] for x in data], positions=positions,
                               vert=False, showfliers=False, patch_artist=True, widths=0.6)
            for patch, col in zip(parts["boxes"], colors):
                patch.set_facecolor(col)
                patch.set_alpha(0.35)
                patch.set_edgecolor(col)
            for y, x, col in zip(positions, data, colors):
                x = x[np.isfinite(x)]
                ax.plot(x, np.full(x.size, y), "o", ms=3, color=col, alpha=0.9, zorder=3)
            ax.set_xscale("log")
            ax.set_yticks(positions)
            ax.set_yticklabels(labels, fontsize=8)
            ax.set_xlabel("total RMSE per episode (rad)")
            ax.set_title(f"{cls} on {e['arm']}: {e['episodes']} episodes", fontsize=10)
            ax.grid(True, axis="x", which="both", alpha=0.3)
        fig.suptitle(f"{submitted} (black) beside the reference rows, same draws", fontsize=10)
        fig.tight_layout()
        save(fig, out, cls)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
