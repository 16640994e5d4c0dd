#!/usr/bin/env python3
"""An external-torque loop: the plant of a scenario (robot, disturbance, faults, saturation,
sensors) stepped by mrm_ftc.Simulator, the torques computed in Python each control period.

Two laws side by side on the paper's no-fault scenario:
  - a joint PD written here (motor-side torque from the joint error, gravity not compensated);
  - the library's NN-ITSMC joint controllers (mrm_ftc.JointController, one per module, each fed
    only its own module's signals), the way a MuJoCo or hardware loop would use them.
Usage: external_torque_loop.py [--out DIR] [--duration S]
Writes DIR/external_loop.csv (t and the errors of both loops, rad) and prints the RMSE.
"""
import argparse
import csv
import os
import pathlib

import numpy as np

import mrm_ftc

SCENARIOS = pathlib.Path(__file__).resolve().parents[2] / "scenarios"
MRM3_MOTOR = {"rotor_inertia": 3.45e-5, "gear_ratio": 101}  # models/mrm3.yaml, each module's motor


def pd_law(sim, kp=2.0, kd=0.05):
    """Motor-side torque (N m) from the measured joint error: kp N m/rad, kd N m s/rad."""
    return kp * (sim.q_ref - sim.q_meas) + kd * (sim.dq_ref - sim.dq_meas)


def run(scenario, law, steps):
    sim = mrm_ftc.Simulator(scenario)
    t, e = [], []
    for _ in range(steps):
        t.append(sim.t)
        e.append(sim.q - sim.q_ref)
        sim.step(law(sim))
    return np.array(t), np.array(e)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/python_external_loop")
    ap.add_argument("--duration", type=float, default=2.0, help="s")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    scenario = str(SCENARIOS / "paper_no_fault.yaml")
    dt = mrm_ftc.Simulator(scenario).control_period
    steps = int(round(args.duration / dt))

    joints = [mrm_ftc.JointController("nn_itsmc", MRM3_MOTOR, control_period=dt) for _ in range(3)]

    def nn_itsmc_law(sim):
        u = np.empty(3)
        for j, c in enumerate(joints):  # module j's controller sees module j's signals only
            u[j] = c.update({"t": sim.t, "q": sim.q_meas[j], "dq": sim.dq_meas[j], "tau_s": sim.tau_s_meas[j],
                             "q_ref": sim.q_ref[j], "dq_ref": sim.dq_ref[j], "ddq_ref": sim.ddq_ref[j]}, dt)
        return u

    t, e_pd = run(scenario, pd_law, steps)
    _, e_nn = run(scenario, nn_itsmc_law, steps)
    path = os.path.join(args.out, "external_loop.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t"] + [f"e_pd{j}" for j in (1, 2, 3)] + [f"e_nn_itsmc{j}" for j in (1, 2, 3)])
        for k in range(len(t)):
            w.writerow([repr(t[k])] + [repr(x) for x in e_pd[k]] + [repr(x) for x in e_nn[k]])
    for name, e in (("Python PD", e_pd), ("NN-ITSMC (JointController)", e_nn)):
        rmse = np.sqrt(np.mean(e ** 2, axis=0))
        print(f"{name:27s} RMSE per joint (rad): " + ", ".join(f"{x:.3e}" for x in rmse))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
