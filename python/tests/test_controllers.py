"""The controllers by themselves: built by name, driven from Python, the same commands as inside
the simulator."""
import math

import numpy as np
import pytest

import mrm_ftc
from conftest import SCENARIOS, shortened

MRM3_MOTOR = {"rotor_inertia": 3.45e-5, "gear_ratio": 101, "torque_limits": [-0.5, 0.5]}  # models/mrm3.yaml


def signals_of(sim, j=None):
    s = {"t": sim.t, "q": sim.q_meas, "dq": sim.dq_meas, "tau_s": sim.tau_s_meas,
         "q_ref": sim.q_ref, "dq_ref": sim.dq_ref, "ddq_ref": sim.ddq_ref}
    if j is None:
        return s
    return {k: (v if k == "t" else float(v[j])) for k, v in s.items()}


def test_types_come_from_the_factory():
    types = mrm_ftc.controller_types()
    assert "nn_itsmc" in types and "open_loop" in types and len(types) == len(set(types))
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.JointController("no_such_controller", MRM3_MOTOR)
    for t in types:
        assert t in str(e.value)


@pytest.mark.parametrize("controller", ["nn_itsmc", "pid_smc", "nftsmc", "computed_torque"])
def test_python_loop_reproduces_the_closed_loop_run(controller):
    # Simulator.step + ArmController from Python = simulate() with that controller, bitwise.
    d = shortened(SCENARIOS / "paper_fault.yaml", 0.3, every=1)
    r = mrm_ftc.simulate(d, controller=controller)
    sim = mrm_ftc.Simulator(d)
    c = mrm_ftc.ArmController(controller, "mrm3", control_period=sim.control_period)
    assert c.decentralized == (controller != "computed_torque")
    rows = len(r.trajectory["t"])
    for k in range(rows):
        u = c.update(signals_of(sim), sim.control_period)
        for j in range(3):
            assert u[j] == r.trajectory[f"u{j + 1}"][k], (k, j)
            assert sim.q[j] == r.trajectory[f"q{j + 1}"][k], (k, j)
            for name, values in c.diagnostics.items():
                assert values[j] == r.trajectory[f"{name}{j + 1}"][k], (name, k, j)
        if k + 1 < rows:
            sim.step(u)


def test_joint_controllers_equal_the_arm_controller():
    # One JointController per module (its own motor and signals only) = the decentralized arm.
    d = shortened(SCENARIOS / "paper_no_fault.yaml", 0.05)
    sim = mrm_ftc.Simulator(d)
    gains = {"lambda": 12.0}
    arm = mrm_ftc.ArmController("nn_itsmc", "mrm3", gains=gains, options={"super_twisting": False})
    joints = [mrm_ftc.JointController("nn_itsmc", MRM3_MOTOR, gains=gains, options={"super_twisting": False})
              for _ in range(3)]
    for _ in range(200):
        u = arm.update(signals_of(sim), 1e-4)
        uj = [c.update(signals_of(sim, j), 1e-4) for j, c in enumerate(joints)]
        assert list(u) == uj
        assert all(c.u == x for c, x in zip(joints, uj))
        assert all(c.diagnostics["s"] == arm.diagnostics["s"][j] for j, c in enumerate(joints))
        sim.step(u)
    assert joints[0].status == "ok" and joints[0].type == "nn_itsmc" and joints[0].control_period == 1e-4


def test_gains_change_the_command():
    s = {"t": 0.0, "q": 0.1, "dq": 0.0, "tau_s": 0.0, "q_ref": 0.0, "dq_ref": 0.0, "ddq_ref": 0.0}
    a = mrm_ftc.JointController("pid_smc", MRM3_MOTOR).update(s, 1e-4)
    b = mrm_ftc.JointController("pid_smc", MRM3_MOTOR, gains={"k_switch": 1.0}).update(s, 1e-4)
    assert math.isfinite(a) and a != b


def test_centralized_type_needs_the_arm():
    with pytest.raises(mrm_ftc.InputError, match="ArmController"):
        mrm_ftc.JointController("computed_torque", MRM3_MOTOR)


def test_bad_gain_motor_and_signals():
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.JointController("nn_itsmc", MRM3_MOTOR, gains={"lamda": 1.0})
    assert e.value.file == "JointController" and e.value.key == "controller.gains.lamda"
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.JointController("nn_itsmc", {"rotor_inertia": -1.0, "gear_ratio": 101})
    assert e.value.key == "motor.rotor_inertia"
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.JointController("nn_itsmc", {"rotor_inertia": 1e-5})
    assert e.value.key == "motor.gear_ratio"
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.JointController("nn_itsmc", dict(MRM3_MOTOR, inertia=1.0))
    assert e.value.key == "motor.inertia"
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.ArmController("nn_itsmc", "mrm3", gains={"lambda": [1.0, 2.0]})  # 3 joints
    assert e.value.key == "controller.gains.lambda"
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.ArmController("nn_itsmc", "no_such_robot")
    assert e.value.key == "robot"
    c = mrm_ftc.JointController("nn_itsmc", MRM3_MOTOR)
    with pytest.raises(KeyError):
        c.update({"t": 0.0, "q": 0.0, "dq": 0.0}, 1e-4)  # no tau_s
    with pytest.raises(KeyError):
        c.update({"t": 0.0, "q": 0.0, "dq": 0.0, "tau_s": 0.0, "qref": 0.0}, 1e-4)  # misspelt
    with pytest.raises(ValueError):
        c.update({"t": 0.0, "q": 0.0, "dq": 0.0, "tau_s": 0.0}, 0.0)  # dt must be > 0


def test_update_refuses_strings_for_numbers():
    # issue 18, class 4: numpy's cast turned '0.5' into 0.5
    c = mrm_ftc.JointController("nn_itsmc", MRM3_MOTOR)
    with pytest.raises(ValueError, match="numbers"):
        c.update({"t": 0.0, "q": "0.5", "dq": 0.0, "tau_s": 0.0}, 1e-4)
    with pytest.raises(ValueError, match="numbers"):
        c.update({"t": 0.0, "q": 0.0, "dq": b"1", "tau_s": 0.0}, 1e-4)
    c.update({"t": 0.0, "q": 1, "dq": 0.0, "tau_s": 0.0}, 1e-4)
