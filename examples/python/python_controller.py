#!/usr/bin/env python3
"""Your own controller in Python, run beside the built-in ones on the same draws (docs/python.md).

PdJtf below is the library's pd_jtf law written as a Python controller class: one instance per
joint module, built as PdJtf(joint, **gains), reset(signals) before the run, update(signals, dt)
returning the MOTOR-side command (N m) every control period. Its keyword parameters with numeric
defaults are its gains (a scenario's controller.gains or a tuning file's ranges name them).

Usage: python_controller.py [--out DIR] [--duration S]
Runs the fault sweep fault_sweep.yaml (joint 2 loses a fraction rho of its torque) with the
built-in pd_jtf and this class (rows "python_pd_jtf"), writes DIR/python_controller.csv (the
episode table) and prints the total RMSE (rad) per controller and rho: the two agree, the same
law in the same floating-point operations.
"""
import argparse
import pathlib

import pandas as pd
import yaml

import mrm_ftc

HERE = pathlib.Path(__file__).resolve().parent


class PdJtf:
    """u = tau_s/N + I_m N (ddq_ref - kd (dq - dq_ref) - kp (q - q_ref))   (MOTOR side, N m)."""

    def __init__(self, joint, kp=900.0, kd=60.0, rotor_inertia=3.45e-5, gear_ratio=101.0):
        self.joint = joint
        self.kp, self.kd, self.gear_ratio = kp, kd, gear_ratio
        self.b = 1.0 / (rotor_inertia * gear_ratio)  # the nominal input gain B, as pd_jtf computes it

    def reset(self, signals):
        pass

    def update(self, s, dt):
        a = s.ddq_ref - self.kd * (s.dq - s.dq_ref) - self.kp * (s.q - s.q_ref)
        return s.tau_s / self.gear_ratio + a / self.b


def campaign_file(out, duration):
    spec = yaml.safe_load((HERE / "fault_sweep.yaml").read_text())
    spec["base"] = str(HERE / spec["base"])
    spec["controllers"] = ["pd_jtf"]
    if duration is not None:
        spec["grid"] = {"simulation.duration": [duration], "faults[0].at": [min(1.0, duration / 2)], **spec["grid"]}
    path = pathlib.Path(out) / "python_controller_campaign.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/python_controller")
    ap.add_argument("--duration", type=float, default=None, help="s (default: the base scenario's 3 s)")
    args = ap.parse_args()
    pathlib.Path(args.out).mkdir(parents=True, exist_ok=True)
    # Python controllers run on one thread (the GIL): workers stays None (= 1 here).
    table = mrm_ftc.campaign(campaign_file(args.out, args.duration), controllers={"python_pd_jtf": PdJtf})
    df = pd.DataFrame(table)
    df.to_csv(pathlib.Path(args.out) / "python_controller.csv", index=False)
    print("total RMSE (rad) per controller and rho:")
    print(df.pivot(index="faults[0].fraction", columns="controller", values="rmse_total").to_string())


if __name__ == "__main__":
    main()
