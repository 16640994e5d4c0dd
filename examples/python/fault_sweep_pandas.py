#!/usr/bin/env python3
"""A fault sweep analysed with pandas: the paper's fault-free scenario with one loss-of-effectiveness
fault on joint 2 (fraction rho of its torque lost from t = 1 s), swept over rho, run with the three
controllers on threads (simulate() releases the GIL), the per-joint RMSE gathered in a DataFrame.

Usage: fault_sweep_pandas.py [--out DIR] [--duration S] [--workers N]
Writes DIR/fault_sweep.csv (one row per run) and prints RMSE of joint 2 (rad) per controller and rho.
"""
import argparse
import concurrent.futures
import copy
import os
import pathlib

import pandas as pd
import yaml

import mrm_ftc

SCENARIOS = pathlib.Path(__file__).resolve().parents[2] / "scenarios"
FRACTIONS = [0.0, 0.2, 0.4, 0.6, 0.8]
CONTROLLERS = ["pid_smc", "nftsmc", "nn_itsmc"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/python_fault_sweep")
    ap.add_argument("--duration", type=float, default=3.0, help="s")
    ap.add_argument("--workers", type=int, default=os.cpu_count())
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    base = yaml.safe_load((SCENARIOS / "paper_no_fault.yaml").read_text())
    base["simulation"]["duration"] = args.duration
    fault_at = min(1.0, args.duration / 2)

    def run(rho, controller):
        s = copy.deepcopy(base)
        s["faults"] = [{"type": "loss_of_effectiveness", "joint": 2, "at": fault_at, "fraction": rho}]
        r = mrm_ftc.simulate(s, controller=controller)
        row = {"fraction": rho, "controller": controller, "diverged": r.summary["diverged"]}
        for j in r.summary["joints"]:
            row[f"rmse{j['joint']}"] = j["rmse_rad"]
            row[f"max_abs_tau{j['joint']}"] = j["max_abs_tau_Nm"]
        return row

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.workers) as pool:
        rows = list(pool.map(lambda rc: run(*rc), [(rho, c) for rho in FRACTIONS for c in CONTROLLERS]))
    df = pd.DataFrame(rows)
    path = os.path.join(args.out, "fault_sweep.csv")
    df.to_csv(path, index=False)
    table = df.pivot(index="fraction", columns="controller", values="rmse2")[CONTROLLERS]
    print(f"RMSE of joint 2 (rad), fault at t = {fault_at} s on joint 2, rho = fraction of its torque lost:")
    print(table.to_string(float_format=lambda x: f"{x:.3e}"))
    print(f"diverged runs: {int(df['diverged'].sum())} of {len(df)}")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
