"""mrm_ftc.Simulator: stepping with external torques reproduces simulate() bitwise."""
import numpy as np
import pytest
import yaml

import mrm_ftc
from conftest import FIXTURES, SCENARIOS, shortened


def open_loop_every_period(monkeypatch):
    monkeypatch.chdir(FIXTURES)
    d = yaml.safe_load((FIXTURES / "open_loop_viscous.yaml").read_text())
    d["output"]["every"] = 1  # a row (and its command u_k) for every control period
    return d


def columns(traj, prefix, n):
    return np.column_stack([traj[f"{prefix}{j}"] for j in range(1, n + 1)])


def test_open_loop_torques_reproduce_the_trajectory(monkeypatch):
    d = open_loop_every_period(monkeypatch)
    r = mrm_ftc.simulate(d)
    n = 3
    q, dq, u, tau_s = (columns(r.trajectory, p, n) for p in ("q", "dq", "u", "tau_s"))
    sim = mrm_ftc.Simulator(d)
    assert sim.n == n and sim.k == 0 and sim.t == 0.0
    for k in range(len(r.trajectory["t"])):
        # Bitwise: the same stages in the same order as the run, with the same u_k.
        assert sim.t == r.trajectory["t"][k]
        assert np.array_equal(sim.q, q[k]) and np.array_equal(sim.dq, dq[k]), k
        assert np.array_equal(sim.tau_s, tau_s[k]), k
        if k + 1 < len(r.trajectory["t"]):
            sim.step(u[k])
    assert sim.k == len(r.trajectory["t"]) - 1


def test_reset_starts_over(monkeypatch):
    d = open_loop_every_period(monkeypatch)
    sim = mrm_ftc.Simulator(d)
    q0, tau0 = sim.q, sim.tau_s
    for _ in range(100):
        sim.step(np.array([0.1, -0.1, 0.05]))
    assert not np.array_equal(sim.q, q0)
    sim.reset()
    assert sim.t == 0.0 and sim.k == 0
    assert np.array_equal(sim.q, q0) and np.array_equal(sim.tau_s, tau0)
    np.testing.assert_array_equal(sim.q, [0.1, -0.2, 0.3])  # the scenario's initial_state


def test_noisy_sensors_restart_from_their_seed():
    d = shortened(SCENARIOS / "paper_no_fault.yaml", 0.01)
    d["sensors"] = {"noise": {"q": 1e-4, "dq": 1e-3, "tau_s": 1e-2}, "seed": 7}
    sim = mrm_ftc.Simulator(d)
    first = [sim.q_meas]
    for _ in range(5):
        sim.step(np.zeros(3))
        first.append(sim.q_meas)
    assert not np.array_equal(first[0], sim.q)  # noise is on
    sim.reset()
    again = [sim.q_meas]
    for _ in range(5):
        sim.step(np.zeros(3))
        again.append(sim.q_meas)
    assert all(np.array_equal(a, b) for a, b in zip(first, again))


def test_reference_and_period_are_exposed():
    d = shortened(SCENARIOS / "paper_no_fault.yaml", 0.01)
    sim = mrm_ftc.Simulator(d)
    assert sim.has_reference and sim.control_period == 1e-4
    sim.step(np.zeros(3))
    t = sim.t
    assert t == 1e-4
    assert sim.q_ref[0] == pytest.approx(0.6 * np.sin(1.5 * t) + 0.5 * np.sin(0.5 * t), abs=1e-15)


def test_step_rejects_a_wrong_size(monkeypatch):
    sim = mrm_ftc.Simulator(open_loop_every_period(monkeypatch))
    with pytest.raises(ValueError, match="1-D array of 3"):
        sim.step(np.zeros(2))
    with pytest.raises(ValueError):
        sim.step(np.zeros((3, 1)))
    assert sim.k == 0


def test_results_are_copies(monkeypatch):
    sim = mrm_ftc.Simulator(open_loop_every_period(monkeypatch))
    q = sim.q
    q[0] = 99.0
    assert sim.q[0] == 0.1


def test_step_refuses_inf_as_it_refuses_nan_and_strings(monkeypatch):
    # issue 18, class 4: inf was saturated at the limits without a word
    sim = mrm_ftc.Simulator(open_loop_every_period(monkeypatch))
    for bad in ([np.inf, 0.0, 0.0], [0.0, -np.inf, 0.0], [np.nan, 0.0, 0.0]):
        with pytest.raises(ValueError, match="finite"):
            sim.step(np.array(bad))
    with pytest.raises(ValueError, match="numbers"):
        sim.step(["0.5", "0", "0"])
    with pytest.raises(ValueError, match="numbers"):
        sim.step([True, False, False])
    assert sim.k == 0
    sim.step([0, 0, 0])  # ints are numbers
    assert sim.k == 1
