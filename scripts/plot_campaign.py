#!/usr/bin/env python3
"""Figures of an `mrm-ftc campaign` output directory.

Usage: plot_campaign.py DIR [--figures OUT]
Reads DIR/episodes.csv (one row per episode and controller) and writes, into OUT (default
DIR/figures), as PNG and SVG:
  rmse_per_joint   box plot of the RMSE of every joint, per controller (log axis)
  rmse_total_cdf   empirical CDF of the total RMSE, per controller
  param_<path>     each varied or swept parameter against the total RMSE, per controller; the
                   axis says what the key path means and its unit (mrm_plot_style.KEY_PATH_LABELS)
Total RMSE: the column `rmse_total` when the table has one, otherwise the root-sum-square of the
per-joint `rmse{j}` columns. Diverged episodes (`diverged` = 1) are left out of the boxes and the
scatter and counted beside the controller's name; in the CDF they count as infinite, so a
controller's curve ends below 1 by its divergence rate. Names, colours and line styles are those of
every mrm-ftc figure (mrm_plot_style.py); legends are outside the data. The same table gives the
same bytes (PNG and SVG).
Needs numpy and matplotlib (Debian python3-numpy, python3-matplotlib).
"""
import csv
import math
import os
import re
import sys

import numpy as np

# Names, colours, key-path labels and saving: the same for every figure (mrm_plot_style.py).
from mrm_plot_style import Palette, key_path_label, plt, save  # noqa: E402


def fail(message):
    print(f"plot_campaign.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_table(path):
    """Columns of episodes.csv: words stay strings, the rest become float arrays."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"{path}: cannot read ({e.strerror})")
    if len(rows) < 2:
        fail(f"{path}: no episodes")
    header, body = rows[0], rows[1:]
    columns = {}
    for k, name in enumerate(header):
        values = [r[k] for r in body]
        try:
            columns[name] = np.array([float(v) if v != "" else math.nan for v in values])
        except ValueError:
            columns[name] = np.array(values, dtype=object)
    return header, columns


def joint_count(header):
    joints = [int(m.group(1)) for m in (re.fullmatch(r"rmse(\d+)", h) for h in header) if m]
    if not joints:
        fail("episodes.csv has no rmse{j} columns")
    return max(joints)


def parameter_columns(header):
    """The grid and vary paths: the columns between `controller` and the first metric."""
    try:
        start = header.index("controller") + 1
    except ValueError:
        fail("episodes.csv has no controller column")
    end = next((k for k, h in enumerate(header) if re.fullmatch(r"rmse\d+", h)), len(header))
    return header[start:end]


def controllers_in_order(columns):
    seen = []
    for c in columns["controller"]:
        if c not in seen:
            seen.append(c)
    return seen


def file_name(path):
    return "param_" + re.sub(r"[^A-Za-z0-9_]+", "_", path).strip("_")


def main(argv):
    args = argv[1:]
    if not args or args[0].startswith("-"):
        fail("usage: plot_campaign.py DIR [--figures OUT]")
    run_dir = args[0]
    out_dir = os.path.join(run_dir, "figures")
    if len(args) == 3 and args[1] == "--figures":
        out_dir = args[2]
    elif len(args) != 1:
        fail("usage: plot_campaign.py DIR [--figures OUT]")
    os.makedirs(out_dir, exist_ok=True)

    header, cols = read_table(os.path.join(run_dir, "episodes.csv"))
    n = joint_count(header)
    params = parameter_columns(header)
    ctls = controllers_in_order(cols)
    diverged = cols["diverged"].astype(float) > 0.5 if "diverged" in cols else np.zeros(len(cols["controller"]), bool)
    if "rmse_total" in cols:
        total = cols["rmse_total"].astype(float)
    else:
        total = np.sqrt(sum(cols[f"rmse{j}"].astype(float) ** 2 for j in range(1, n + 1)))
    by_ctl = {c: cols["controller"] == c for c in ctls}
    episodes = len(set(cols["episode"].tolist())) if "episode" in cols else len(total)
    palette = Palette(ctls)
    ctls = palette.names  # every figure lists the controllers in the same order (mrm_plot_style.py)
    n_diverged = {c: int(np.sum(diverged & by_ctl[c])) for c in ctls}

    def label(c):
        return palette.label(c) + (f" ({n_diverged[c]} diverged)" if n_diverged[c] else "")

    def legend_outside(ax):
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, frameon=False)

    left_out = "diverged runs left out (counted beside the names)" if any(n_diverged.values()) else "none diverged"

    # RMSE of every joint, per controller: horizontal boxes, so that nine names stay readable.
    height = max(2.6, 0.32 * len(ctls) + 1.2)
    fig, axes = plt.subplots(1, n, figsize=(max(4.0, 2.6 * n) + 1.5, height), sharey=True, squeeze=False)
    for j in range(1, n + 1):
        ax = axes[0][j - 1]
        data = []
        for c in ctls:
            v = cols[f"rmse{j}"].astype(float)[by_ctl[c] & ~diverged]
            data.append(v[np.isfinite(v) & (v > 0)])
        positions = np.arange(len(ctls), 0, -1)  # the first controller on top
        parts = ax.boxplot(data, positions=positions, vert=False, showfliers=True, patch_artist=True, widths=0.6)
        for patch, c in zip(parts["boxes"], ctls):
            patch.set_facecolor(palette.color(c))
            patch.set_alpha(0.55)
            if palette.hatch(c):
                patch.set_hatch(palette.hatch(c))
        for med in parts["medians"]:
            med.set_color("k")
        ax.set_yticks(positions)
        ax.set_yticklabels([label(c) for c in ctls], fontsize=8)
        ax.set_xscale("log")
        ax.set_xlabel("RMSE (rad)")
        ax.set_title(f"joint {j}", fontsize=10)
        ax.grid(True, alpha=0.3, which="both", axis="x")
    fig.suptitle(f"RMSE per joint over {episodes} episodes ({left_out})", fontsize=10)
    fig.tight_layout()
    save(fig, out_dir, "rmse_per_joint")

    # Empirical CDF of the total RMSE.
    fig, ax = plt.subplots(figsize=(7, 4))
    for c in ctls:
        v = np.where(diverged[by_ctl[c]], np.inf, total[by_ctl[c]])
        v = np.sort(v)
        frac = np.arange(1, len(v) + 1) / len(v)
        finite = np.isfinite(v)
        style = palette.line(c)
        style["label"] = label(c)
        ax.step(v[finite], frac[finite], where="post", lw=1.4, **style)
    ax.set_xscale("log")
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("total RMSE (rad)")
    ax.set_ylabel("fraction of episodes")
    ax.set_title(f"Empirical CDF of the total RMSE ({episodes} episodes; diverged count as infinite)", fontsize=10)
    ax.grid(True, alpha=0.3, which="both")
    legend_outside(ax)
    save(fig, out_dir, "rmse_total_cdf")

    # Each varied or swept parameter against the total RMSE.
    for p in params:
        x = cols[p]
        numeric = x.dtype != object
        fig, ax = plt.subplots(figsize=(7, 4))
        labels = None
        if not numeric:
            labels = sorted(set(x.tolist()))
            x = np.array([labels.index(v) for v in x], dtype=float)
        # Paired comparisons share x: shift the controllers apart a little when x is discrete.
        distinct = np.unique(x[np.isfinite(x)])
        width = (np.min(np.diff(distinct)) if len(distinct) > 1 else 1.0) * min(0.15, 0.7 / max(1, len(ctls)))
        discrete = len(distinct) <= 12
        for k, c in enumerate(ctls):
            m = by_ctl[c] & ~diverged
            xs = x[m] + ((k - (len(ctls) - 1) / 2) * width if discrete else 0.0)
            ax.scatter(xs, total[m], s=12, alpha=0.75, color=palette.color(c), marker=palette.marker(c),
                       label=label(c))
        if labels is not None:
            ax.set_xticks(range(len(labels)))
            ax.set_xticklabels(labels)
        elif discrete:
            ax.set_xticks(distinct)
        positive = x[np.isfinite(x)]
        if numeric and len(positive) and np.all(positive > 0) and positive.max() / positive.min() > 50:
            ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(key_path_label(p))
        ax.set_ylabel("total RMSE (rad)")
        ax.set_title(f"{key_path_label(p).split('  [')[0]} against the total RMSE ({left_out})", fontsize=10)
        ax.grid(True, alpha=0.3, which="both")
        legend_outside(ax)
        save(fig, out_dir, file_name(p))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
