#!/usr/bin/env python3
"""A fault sweep analysed with pandas: the campaign file fault_sweep.yaml (a loss-of-effectiveness
fault on joint 2 at t = 1 s, its fraction rho swept, the three controllers paired), run by
mrm_ftc.campaign (C++ threads, the GIL released), its episode table as a DataFrame.

Usage: fault_sweep_pandas.py [--out DIR] [--duration S] [--workers N]
Writes DIR/fault_sweep.csv (the episode table) and prints the RMSE of joint 2 (rad) per controller and rho.
--duration shortens the runs (and moves the fault to min(1 s, S/2)) through a copy of the campaign
file whose grid pins simulation.duration and faults[0].at.
"""
import argparse
import os
import pathlib

import pandas as pd
import yaml

import mrm_ftc

HERE = pathlib.Path(__file__).resolve().parent
CAMPAIGN = HERE / "fault_sweep.yaml"


def campaign_file(out, duration):
    """The shipped campaign, or a copy in OUT with its duration and fault onset pinned by one-value grids."""
    if duration is None:
        return CAMPAIGN
    spec = yaml.safe_load(CAMPAIGN.read_text())
    spec["base"] = str(HERE / spec["base"])
    spec["grid"] = {"simulation.duration": [duration], "faults[0].at": [min(1.0, duration / 2)], **spec["grid"]}
    path = pathlib.Path(out) / "fault_sweep_campaign.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/python_fault_sweep")
    ap.add_argument("--duration", type=float, default=None, help="s (default: the base scenario's 3 s)")
    ap.add_argument("--workers", type=int, default=None, help="threads (default: all cores)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    df = pd.DataFrame(mrm_ftc.campaign(campaign_file(args.out, args.duration), workers=args.workers))
    path = os.path.join(args.out, "fault_sweep.csv")
    df.to_csv(path, index=False)
    controllers = list(dict.fromkeys(df["controller"]))
    table = df.pivot(index="faults[0].fraction", columns="controller", values="rmse2")[controllers]
    table.index.name = "rho"
    print("RMSE of joint 2 (rad), rho = fraction of joint 2's torque lost from the fault onset:")
    print(table.to_string(float_format=lambda x: f"{x:.3e}"))
    print(f"diverged runs: {int(df['diverged'].sum())} of {len(df)}")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
