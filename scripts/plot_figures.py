#!/usr/bin/env python3
"""The figures of a study (the paper's: Figures 2-7) from an `mrm-ftc reproduce` output directory.

Usage: plot_figures.py DIR STUDY
Reads the figures (name, kind, scenario, title) and the controller entries from the study file
STUDY (the paper's: scenarios/paper_study.yaml; mrm-ftc reproduce has checked it), and
DIR/manifest.json (joint count, rated limits, each scenario's faults) and
DIR/<scenario>/<controller>/trajectory.csv, written by `mrm-ftc reproduce --study STUDY --out DIR`;
writes each figure as DIR/<name>.png and DIR/<name>.svg (the same inputs give the same bytes).

What each kind draws (docs/reproduction.md, "Figures"):
  tracking  q against the reference, one panel per joint, with an inset zoomed in where the
            curves are furthest apart (elsewhere they coincide at this scale)
  errors    |e| on a log axis, one panel per joint, every controller in it
  inputs    the command u, one panel per joint and controller (rows: joints, columns:
            controllers), the rated limits dotted: a chattering command cannot hide a smooth one
  observer  the true lumped disturbance against the observer's estimate (the paper's Fig. 2)
Faults are dashed lines, numbered F1, F2, ... and said in words under the title (from the
manifest: what the scenario's fault list does, at which time, on which joint). Names and colours
of the controllers: mrm_plot_style.py, the same for every figure of mrm-ftc.
Needs numpy, matplotlib and PyYAML (Debian python3-numpy, python3-matplotlib, python3-yaml).
"""
import json
import multiprocessing
import os
import sys

import numpy as np
import yaml
from matplotlib.ticker import MaxNLocator

from mrm_plot_style import Palette, plt, save

PANEL_W, PANEL_H = 8.0, 2.3  # inches of one full-width panel


def load(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


_CACHE = {}


def run_data(out, scenario, controller):
    """The trajectory of one run, loaded once per process."""
    key = (scenario, controller)
    if key not in _CACHE:
        _CACHE[key] = load(os.path.join(out, scenario, controller, "trajectory.csv"))
    return _CACHE[key]


# ---- faults: what happened, from the manifest


def _number(x):
    return f"{x:g}"


def fault_text(f):
    """One fault of the manifest in words (joint numbers from 1, as in the files)."""
    j, kind = f["joint"], f["type"]
    if kind == "additive":
        if f.get("domain") == "torque":
            return f"joint {j}: {f['expr']} N m added (motor side)"
        return f"joint {j}: φ = {f['expr']} rad/s² added"
    if kind == "loss_of_effectiveness":
        return f"joint {j} loses {_number(100 * f['fraction'])} % of its torque"
    if kind == "bias":
        return f"joint {j}: bias {_number(f['torque'])} N m (motor side)"
    if kind == "torque_limits":
        lo, hi = f["limits"]
        limits = f"±{_number(hi)}" if lo == -hi else f"[{_number(lo)}, {_number(hi)}]"
        return f"joint {j}: true limits {limits} N m"
    if kind == "failure":
        return f"joint {j}: actuator fails (no torque)"
    return f"joint {j}: {kind}"


def fault_events(faults):
    """[(time, text)], one per onset time (faults at the same time together), in time order."""
    times = sorted({f["at"] for f in faults})
    return [(t, "; ".join(fault_text(f) for f in faults if f["at"] == t)) for t in times]


def mark_faults(axes, events):
    """Dashed lines in every panel, labelled F1, F2, ... at the top of the first row."""
    for ax in np.ravel(axes):
        for t, _ in events:
            ax.axvline(t, color="0.35", ls="--", lw=0.8, zorder=0.5)
    top = np.ravel(axes)[: (axes.shape[1] if np.ndim(axes) == 2 else 1)]
    for ax in top:
        for k, (t, _) in enumerate(events):
            ax.annotate(f"F{k + 1}", (t, 1.0), xycoords=("data", "axes fraction"), xytext=(2, 2),
                        textcoords="offset points", fontsize=8, color="0.25", va="bottom")


def heading(title, notes, events):
    """The study's title, then what is drawn how, then the faults in words."""
    lines = [title]
    if notes:
        lines.append("; ".join(notes))
    lines += [f"F{k + 1} at {_number(t)} s: {text}" for k, (t, text) in enumerate(events)]
    return "\n".join(lines)


def place(fig, axes, title, notes, events, handles=None, labels=None):
    """Title block and legend above the panels (and their titles and fault labels), outside the data."""
    fig.tight_layout()
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    to_fig = fig.transFigure.inverted()
    y = max(ax.get_tightbbox(renderer).transformed(to_fig).y1 for ax in np.ravel(axes))
    if handles:
        leg = fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, y + 0.005),
                         ncol=min(len(labels), 4), fontsize=8, frameon=False)
        fig.canvas.draw()
        y = leg.get_window_extent(renderer).transformed(to_fig).y1
    fig.text(0.5, y + 0.005, heading(title, notes, events), ha="center", va="bottom", fontsize=9)


# ---- the kinds


def zoom_window(t, ref, qs):
    """(mask, largest |e|): around the instant where the controllers are furthest from the
    reference, a window in which the reference moves by a few times that distance."""
    dev = np.max([np.abs(q - ref) for q in qs], axis=0)
    k = int(np.argmax(dev))
    spread = max(dev[k], 1e-12)
    speed = np.abs(np.gradient(ref, t))[k]
    half = float(np.clip(4 * spread / max(speed, 1e-12), 4 * (t[1] - t[0]), 0.25))
    return (t >= t[k] - half) & (t <= t[k] + half), spread


def tracking_figure(runs, palette, n, title, events):
    """q against the reference; beside each joint a zoom where the curves are furthest apart
    (elsewhere they coincide at the scale of the whole run)."""
    fig, axes = plt.subplots(n, 2, figsize=(PANEL_W + 2.6, PANEL_H * n), squeeze=False,
                             gridspec_kw=dict(width_ratios=[4, 1.3]))
    first = next(iter(runs.values()))
    t = first["t"]
    handles = []
    for j in range(1, n + 1):
        ax, zoom = axes[j - 1]
        ref = first[f"q_ref{j}"]
        (h,) = ax.plot(t, ref, color="k", lw=2.2, label="reference")
        if j == 1:
            handles.append(h)
        for c in palette.names:
            (h,) = ax.plot(runs[c]["t"], runs[c][f"q{j}"], lw=1.0, **palette.line(c))
            if j == 1:
                handles.append(h)
        ax.set_ylabel(f"joint {j}: q (rad)")
        ax.grid(True, alpha=0.3)
        if j < n:
            ax.tick_params(labelbottom=False)
        m, spread = zoom_window(t, ref, [runs[c][f"q{j}"] for c in palette.names])
        zoom.plot(t[m], ref[m], color="k", lw=1.4)
        for c in palette.names:
            zoom.plot(runs[c]["t"][m], runs[c][f"q{j}"][m], lw=1.0, **palette.line(c))
        lo = min(ref[m].min(), *(runs[c][f"q{j}"][m].min() for c in palette.names))
        hi = max(ref[m].max(), *(runs[c][f"q{j}"][m].max() for c in palette.names))
        pad = 0.08 * (hi - lo) or 1e-9
        zoom.set_xlim(t[m][0], t[m][-1])
        zoom.set_ylim(lo - pad, hi + pad)
        zoom.xaxis.set_major_locator(MaxNLocator(3))
        zoom.yaxis.set_major_locator(MaxNLocator(4))
        zoom.tick_params(labelsize=7)
        zoom.grid(True, alpha=0.3)
        zoom.set_title(f"zoom at t = {t[m][0]:.3f}-{t[m][-1]:.3f} s (circled):\nlargest |e| = {spread:.2g} rad",
                       fontsize=8)
        mid = np.flatnonzero(m)[np.count_nonzero(m) // 2]
        ax.plot(t[mid], ref[mid], "o", ms=11, mfc="none", mec="0.2", mew=1.2)
        _, connectors = ax.indicate_inset_zoom(zoom, edgecolor="0.2")
        for line in connectors:  # the box says where; lines across the panel would hide the curves
            line.set_visible(False)
    axes[-1, 0].set_xlabel("t (s)")
    axes[-1, 1].set_xlabel("t (s)")
    mark_faults(axes[:, :1], events)
    place(fig, axes, title, [], events, handles, [h.get_label() for h in handles])
    return fig


def errors_figure(runs, palette, n, title, events):
    """|e| on a log axis (errors span seven decades across controllers)."""
    fig, axes = plt.subplots(n, 1, figsize=(PANEL_W, PANEL_H * n), sharex=True, squeeze=False)
    axes = axes[:, 0]
    handles = []
    for j in range(1, n + 1):
        ax = axes[j - 1]
        for c in palette.names:
            y = np.maximum(np.abs(runs[c][f"e{j}"]), 1e-12)
            (h,) = ax.plot(runs[c]["t"], y, lw=0.9, **palette.line(c))
            if j == 1:
                handles.append(h)
        ax.set_yscale("log")
        ax.set_ylim(bottom=1e-9)
        ax.set_ylabel(f"joint {j}: |e| (rad)")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t (s)")
    mark_faults(axes, events)
    place(fig, axes, title, ["dashed: faults"] if events else [], events, handles, [h.get_label() for h in handles])
    return fig


def inputs_figure(runs, palette, n, title, events, rated):
    """u, one panel per joint and controller, rated limits dotted. A row shares its y axis when
    the controllers' commands are of one size (within a factor 3), otherwise each panel has its own
    and says so."""
    names = palette.names
    fig, axes = plt.subplots(n, len(names), figsize=(3.6 * len(names), 2.1 * n), sharex=True, squeeze=False)
    for j in range(1, n + 1):
        peaks = []
        for i, c in enumerate(names):
            ax = axes[j - 1, i]
            u = runs[c][f"u{j}"]
            ax.plot(runs[c]["t"], u, lw=0.6, color=palette.color(c))
            for limit in rated[j - 1]:
                ax.axhline(limit, color="k", ls=":", lw=0.8)
            peaks.append(max(np.max(np.abs(u)), *(abs(x) for x in rated[j - 1])))
            ax.grid(True, alpha=0.3)
            if j == 1:
                ax.set_title(palette.label(c), fontsize=9, color=palette.color(c), pad=14 if events else 6)
            if i == 0:
                ax.set_ylabel(f"joint {j}: u (N m, motor)")
        if max(peaks) <= 3 * min(peaks):
            lo = min(axes[j - 1, i].get_ylim()[0] for i in range(len(names)))
            hi = max(axes[j - 1, i].get_ylim()[1] for i in range(len(names)))
            for i in range(len(names)):
                axes[j - 1, i].set_ylim(lo, hi)
        else:
            for i in range(len(names)):
                axes[j - 1, i].annotate("own y scale", (0.99, 0.02), xycoords="axes fraction", ha="right",
                                        va="bottom", fontsize=7, color="0.3",
                                        bbox=dict(fc="white", ec="none", alpha=0.8, pad=1))
    for i in range(len(names)):
        axes[-1, i].set_xlabel("t (s)")
    mark_faults(axes, events)
    notes = ["one panel per controller", "dotted: rated limits"] + (["dashed: faults"] if events else [])
    place(fig, axes, title, notes, events)
    return fig


def observer_figure(d, n, title, events):
    """The true lumped disturbance against the observer's estimate (the paper's Fig. 2)."""
    fig, axes = plt.subplots(n, 1, figsize=(PANEL_W, PANEL_H * n), sharex=True, squeeze=False)
    axes = axes[:, 0]
    handles = []
    for j in range(1, n + 1):
        ax = axes[j - 1]
        (h1,) = ax.plot(d["t"], d[f"upsilon{j}"], color="k", lw=1.6, label=r"$\Upsilon = -\tau_d/(I_m\gamma)$ (true)")
        (h2,) = ax.plot(d["t"], d[f"omega_hat{j}"], color="tab:red", lw=1.0, ls="--",
                        label=r"$\hat\Omega$ (observer, Eq. 17)")
        if j == 1:
            handles = [h1, h2]
        ax.set_ylabel(f"joint {j} (rad/s²)")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("t (s)")
    mark_faults(axes, events)
    place(fig, axes, title, [], events, handles, [h.get_label() for h in handles])
    return fig


# ---- the study's figures


def controller_types(study):
    """{entry name: controller type} of the study's controller entries."""
    types = {}
    for c in study.get("controllers", []):
        if isinstance(c, str):
            types[c] = c
        else:
            types[c.get("name", c["type"])] = c["type"]
    return types


def draw(job):
    out, manifest, types, f = job
    scenario = next(sc for sc in manifest["scenarios"] if sc["name"] == f["scenario"])
    events = fault_events(scenario.get("faults", []))
    n = manifest["dof"]
    if f["kind"] == "observer":
        fig = observer_figure(run_data(out, f["scenario"], f["controller"]), n, f["title"], events)
    else:
        names = f.get("controllers") or manifest["controllers"]
        palette = Palette(names, types)
        runs = {c: run_data(out, f["scenario"], c) for c in names}
        if f["kind"] == "tracking":
            fig = tracking_figure(runs, palette, n, f["title"], events)
        elif f["kind"] == "errors":
            fig = errors_figure(runs, palette, n, f["title"], events)
        else:
            fig = inputs_figure(runs, palette, n, f["title"], events, manifest["rated_limits_Nm"])
    save(fig, out, f["name"])


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, study_file = sys.argv[1], sys.argv[2]
    with open(os.path.join(out, "manifest.json")) as f:
        manifest = json.load(f)
    with open(study_file) as f:
        study = yaml.safe_load(f)
    types = controller_types(study)
    jobs = [(out, manifest, types, f) for f in study.get("figures", [])]
    workers = max(1, min(len(jobs), os.cpu_count() or 1))
    if workers == 1:
        for job in jobs:
            draw(job)
    else:
        # Figures are independent: draw them on all cores (each process loads what it plots).
        with multiprocessing.Pool(workers) as pool:
            pool.map(draw, jobs, chunksize=1)
    print(f"figures written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
