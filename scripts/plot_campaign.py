#!/usr/bin/env python3
"""Figures of an `mrm-ftc campaign` output directory.

Usage: plot_campaign.py DIR [--figures OUT]
Reads DIR/episodes.csv (one row per episode and controller) and writes, into OUT (default
DIR/figures), as PNG and SVG:
  rmse_per_joint   box plot of the RMSE of every joint, per controller (log axis)
  rmse_total_cdf   empirical CDF of the total RMSE, per controller
  param_<path>     each varied or swept parameter against the total RMSE, per controller
Total RMSE: the column `rmse_total` when the table has one, otherwise the root-sum-square of the
per-joint `rmse{j}` columns. Diverged episodes (`diverged` = 1) are left out of the boxes and the
scatter and counted in the titles; in the CDF they count as infinite, so a controller's curve
ends below 1 by its divergence rate.
Needs numpy and matplotlib (Debian python3-numpy, python3-matplotlib).
"""
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The same names and colours as the reproduction's figures (plot_figures.py).
LABELS = {"pid_smc": "PID-SMC", "nftsmc": "NFTSMC", "nn_itsmc": "proposed (NN-ITSMC)"}
COLORS = {"pid_smc": "tab:blue", "nftsmc": "tab:green", "nn_itsmc": "tab:red"}
FALLBACK_COLORS = ["tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan"]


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


def color_of(ctl, k):
    return COLORS.get(ctl, FALLBACK_COLORS[k % len(FALLBACK_COLORS)])


def save(fig, out_dir, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=130)
    plt.close(fig)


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

    def divergence_note():
        return ", ".join(f"{LABELS.get(c, c)} {int(np.sum(diverged & by_ctl[c]))}" for c in ctls)

    # RMSE of every joint, per controller.
    fig, axes = plt.subplots(1, n, figsize=(max(4.0, 2.6 * n), 3.6), sharey=True, squeeze=False)
    for j in range(1, n + 1):
        ax = axes[0][j - 1]
        data, colors = [], []
        for k, c in enumerate(ctls):
            v = cols[f"rmse{j}"].astype(float)[by_ctl[c] & ~diverged]
            data.append(v[np.isfinite(v) & (v > 0)])
            colors.append(color_of(c, k))
        parts = ax.boxplot(data, showfliers=True, patch_artist=True, widths=0.6)
        for patch, color in zip(parts["boxes"], colors):
            patch.set_facecolor(color)
            patch.set_alpha(0.45)
        ax.set_xticks(range(1, len(ctls) + 1))
        ax.set_xticklabels([LABELS.get(c, c) for c in ctls], rotation=25, ha="right", fontsize=8)
        ax.set_yscale("log")
        ax.set_title(f"joint {j}", fontsize=10)
        ax.grid(True, alpha=0.3, which="both")
    axes[0][0].set_ylabel("RMSE (rad)")
    fig.suptitle(f"RMSE per joint over {episodes} episodes\n(diverged, left out: {divergence_note()})", fontsize=10)
    save(fig, out_dir, "rmse_per_joint")

    # Empirical CDF of the total RMSE.
    fig, ax = plt.subplots(figsize=(7, 4))
    for k, c in enumerate(ctls):
        v = np.where(diverged[by_ctl[c]], np.inf, total[by_ctl[c]])
        v = np.sort(v)
        frac = np.arange(1, len(v) + 1) / len(v)
        finite = np.isfinite(v)
        ax.step(v[finite], frac[finite], where="post", color=color_of(c, k), label=LABELS.get(c, c))
    ax.set_xscale("log")
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("total RMSE (rad)")
    ax.set_ylabel("fraction of episodes")
    ax.set_title(f"Empirical CDF of the total RMSE ({episodes} episodes; diverged count as infinite)", fontsize=10)
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=8)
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
        width = (np.min(np.diff(distinct)) if len(distinct) > 1 else 1.0) * 0.15
        discrete = len(distinct) <= 12
        for k, c in enumerate(ctls):
            m = by_ctl[c] & ~diverged
            xs = x[m] + ((k - (len(ctls) - 1) / 2) * width if discrete else 0.0)
            ax.scatter(xs, total[m], s=10, alpha=0.7, color=color_of(c, k), label=LABELS.get(c, c))
        if labels is not None:
            ax.set_xticks(range(len(labels)))
            ax.set_xticklabels(labels)
        elif discrete:
            ax.set_xticks(distinct)
        positive = x[np.isfinite(x)]
        if numeric and len(positive) and np.all(positive > 0) and positive.max() / positive.min() > 50:
            ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(p)
        ax.set_ylabel("total RMSE (rad)")
        ax.set_title(f"{p} against the total RMSE\n(diverged, left out: {divergence_note()})", fontsize=10)
        ax.grid(True, alpha=0.3, which="both")
        ax.legend(fontsize=8)
        save(fig, out_dir, file_name(p))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
