#!/usr/bin/env python3
"""Figures 2-7 of the paper's simulation study from an `mrm-ftc reproduce` output directory.

Usage: plot_figures.py DIR
Reads DIR/manifest.json (written by mrm-ftc reproduce) and DIR/<scenario>/<controller>/trajectory.csv,
writes DIR/fig2_... to DIR/fig7_... as PNG and SVG. Needs numpy and matplotlib (Debian
python3-numpy, python3-matplotlib).
"""
import json
import multiprocessing
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TITLE2 = ("Fig. 2: disturbance and its estimate (no fault). The observer estimates the lumped\n"
          "uncertainty (disturbance, unlearned friction and coupling, saturation not yet in Gamma_hat, the torque\n"
          "sensor's one-period lag, minus the switching term of Eq. 17), not the disturbance alone")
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


def fig2(out, manifest):
    n = manifest["dof"]
    d = run_data(out, "no_fault", "nn_itsmc")
    fig, axes = plt.subplots(n, 1, figsize=(8, 2.3 * n), sharex=True)
    axes = np.atleast_1d(axes)
    for j in range(1, n + 1):
        ax = axes[j - 1]
        ax.plot(d["t"], d[f"upsilon{j}"], color="k", lw=1.6, label=r"$\Upsilon = -\tau_d/(I_m\gamma)$ (true)")
        ax.plot(d["t"], d[f"omega_hat{j}"], color="tab:red", lw=1.0, ls="--", label=r"$\hat\Omega$ (observer, Eq. 17)")
        ax.set_ylabel(f"joint {j} (rad/s²)")
        ax.grid(True, alpha=0.3)
    axes[0].set_title(TITLE2, fontsize=9)
    axes[0].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("t (s)")
    save(fig, out, "fig2_disturbance_estimate")


def per_joint(out, manifest, scenario, key, ylabel, title, name, **kw):
    runs = {c: run_data(out, scenario, c) for c in manifest["controllers"]}
    faults = {sc["name"]: sc["fault_times"] for sc in manifest["scenarios"]}[scenario]
    if kw.pop("with_rated", False):
        kw["rated"] = manifest["rated_limits_Nm"]
    save(per_joint_figure(runs, manifest["dof"], key, ylabel, title, faults, **kw), out, name)


def tasks(manifest):
    names = {sc["name"] for sc in manifest["scenarios"]}
    t = [(fig2, ()),
         (per_joint, ("no_fault", "q", "q (rad)", "Fig. 3: tracking without fault", "fig3_tracking_no_fault"),
          {"reference": True}),
         (per_joint, ("no_fault", "e", "|e| (rad)", "Fig. 4: tracking errors without fault", "fig4_errors_no_fault"),
          {"log_abs": True}),
         (per_joint, ("no_fault", "u", "u (N m, motor)", "Fig. 5: control inputs without fault", "fig5_inputs_no_fault"),
          {"with_rated": True})]
    if "no_fault_joint_side" in names:
        t.append((per_joint, ("no_fault_joint_side", "e", "|e| (rad)",
                              "Fig. 4 (sensitivity): errors without fault, disturbance on the joint side",
                              "fig4_errors_no_fault_joint_side"), {"log_abs": True}))
    for name in ("fault", "fault_physical", "fault_joint_side"):
        if name in names:
            t.append((per_joint, (name, "e", "|e| (rad)", f"Fig. 6: tracking errors with fault ({name})",
                                  f"fig6_errors_{name}"), {"log_abs": True}))
            t.append((per_joint, (name, "u", "u (N m, motor)", f"Fig. 7: control inputs with fault ({name})",
                                  f"fig7_inputs_{name}"), {"with_rated": True}))
    return [(f, a, k[0] if k else {}) for f, a, *k in t]


def run_task(job):
    out, manifest, (func, args, kwargs) = job
    func(out, manifest, *args, **kwargs)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = sys.argv[1]
    with open(os.path.join(out, "manifest.json")) as f:
        manifest = json.load(f)
    jobs = [(out, manifest, t) for t in tasks(manifest)]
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
