#!/usr/bin/env python3
"""The figures of a study (the paper's: Figures 2-7) from an `mrm-ftc reproduce` output directory.

Usage: plot_figures.py DIR STUDY
Reads the figures (name, kind, scenario, title) from the study file STUDY (the paper's:
scenarios/paper_study.yaml; mrm-ftc reproduce has checked it), and DIR/manifest.json and
DIR/<scenario>/<controller>/trajectory.csv, written by `mrm-ftc reproduce --study STUDY --out DIR`;
writes each figure as DIR/<name>.png and DIR/<name>.svg. Needs numpy, matplotlib and PyYAML
(Debian python3-numpy, python3-matplotlib, python3-yaml).
"""
import json
import multiprocessing
import os
import sys

import matplotlib
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

LABELS = {"pid_smc": "PID-SMC", "nftsmc": "NFTSMC", "nn_itsmc": "proposed (NN-ITSMC)"}
STYLES = {"pid_smc": dict(color="tab:blue", lw=1.0), "nftsmc": dict(color="tab:green", lw=1.0),
          "nn_itsmc": dict(color="tab:red", lw=1.2)}


def load(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(header)}


def mark_faults(ax, times):
    for t in times:
        ax.axvline(t, color="0.4", ls="--", lw=0.8)


def save(fig, out_dir, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"{name}.{ext}"), dpi=130)
    plt.close(fig)


def per_joint_figure(runs, n, key, ylabel, title, fault_times, reference=False, log_abs=False, rated=None):
    fig, axes = plt.subplots(n, 1, figsize=(8, 2.3 * n), sharex=True)
    axes = np.atleast_1d(axes)
    for j in range(1, n + 1):
        ax = axes[j - 1]
        if reference:
            first = next(iter(runs.values()))
            ax.plot(first["t"], first[f"q_ref{j}"], color="k", lw=1.6, label="reference")
        # The proposed controller's command chatters over a wide band: draw it first, behind.
        for ctl, d in sorted(runs.items(), key=lambda kv: kv[0] != "nn_itsmc"):
            y = d[f"{key}{j}"]
            if log_abs:
                # Errors span 1e-7 to 1 rad across controllers: |e| on a log axis shows them all.
                y = np.maximum(np.abs(y), 1e-12)
            ax.plot(d["t"], y, label=LABELS.get(ctl, ctl), **STYLES.get(ctl, {}))
        mark_faults(ax, fault_times)
        if key == "u" and rated:
            for limit in rated[j - 1]:
                ax.axhline(limit, color="k", ls=":", lw=0.8)
        if log_abs:
            ax.set_yscale("log")
            ax.set_ylim(bottom=1e-9)
        ax.set_ylabel(f"joint {j}: {ylabel}")
        ax.grid(True, alpha=0.3)
    notes = (["dashed: fault times"] if fault_times else []) + (["dotted: rated limits"] if key == "u" and rated else [])
    axes[0].set_title(title + ("  (" + "; ".join(notes) + ")" if notes else ""), fontsize=10)
    axes[0].legend(loc="upper right", fontsize=8, ncol=4)
    axes[-1].set_xlabel("t (s)")
    return fig


_CACHE = {}


def run_data(out, scenario, controller):
    """The trajectory of one run, loaded once per process."""
    key = (scenario, controller)
    if key not in _CACHE:
        _CACHE[key] = load(os.path.join(out, scenario, controller, "trajectory.csv"))
    return _CACHE[key]


def observer_figure(out, manifest, scenario, controller, title, name):
    """The true lumped disturbance against the observer's estimate (the paper's Fig. 2)."""
    n = manifest["dof"]
    d = run_data(out, scenario, controller)
    fig, axes = plt.subplots(n, 1, figsize=(8, 2.3 * n), sharex=True)
    axes = np.atleast_1d(axes)
    for j in range(1, n + 1):
        ax = axes[j - 1]
        ax.plot(d["t"], d[f"upsilon{j}"], color="k", lw=1.6, label=r"$\Upsilon = -\tau_d/(I_m\gamma)$ (true)")
        ax.plot(d["t"], d[f"omega_hat{j}"], color="tab:red", lw=1.0, ls="--", label=r"$\hat\Omega$ (observer, Eq. 17)")
        ax.set_ylabel(f"joint {j} (rad/s²)")
        ax.grid(True, alpha=0.3)
    axes[0].set_title(title, fontsize=9)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t (s)")
    save(fig, out, name)


def per_joint(out, manifest, scenario, key, ylabel, title, name, controllers=None, **kw):
    runs = {c: run_data(out, scenario, c) for c in (controllers or manifest["controllers"])}
    faults = {sc["name"]: sc["fault_times"] for sc in manifest["scenarios"]}[scenario]
    if kw.pop("with_rated", False):
        kw["rated"] = manifest["rated_limits_Nm"]
    save(per_joint_figure(runs, manifest["dof"], key, ylabel, title, faults, **kw), out, name)


# Per-joint figure kinds: the trajectory column, the axis label and how it is drawn.
KINDS = {"tracking": ("q", "q (rad)", {"reference": True}),
         "errors": ("e", "|e| (rad)", {"log_abs": True}),
         "inputs": ("u", "u (N m, motor)", {"with_rated": True})}


def tasks(figures):
    t = []
    for f in figures:
        if f["kind"] == "observer":
            t.append((observer_figure, (f["scenario"], f["controller"], f["title"], f["name"]), {}))
        else:
            key, ylabel, kwargs = KINDS[f["kind"]]
            t.append((per_joint, (f["scenario"], key, ylabel, f["title"], f["name"]),
                      dict(kwargs, controllers=f.get("controllers"))))
    return t


def run_task(job):
    out, manifest, (func, args, kwargs) = job
    func(out, manifest, *args, **kwargs)


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    out, study = sys.argv[1], sys.argv[2]
    with open(os.path.join(out, "manifest.json")) as f:
        manifest = json.load(f)
    with open(study) as f:
        figures = yaml.safe_load(f).get("figures", [])
    jobs = [(out, manifest, t) for t in tasks(figures)]
    workers = max(1, min(len(jobs), os.cpu_count() or 1))
    if workers == 1:
        for job in jobs:
            run_task(job)
    else:
        # Figures are independent: draw them on all cores (each process loads what it plots).
        with multiprocessing.Pool(workers) as pool:
            pool.map(run_task, jobs, chunksize=1)
    print(f"figures written to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
