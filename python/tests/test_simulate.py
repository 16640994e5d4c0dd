"""mrm_ftc.simulate gives the CLI's numbers bitwise, for files and dicts."""
import json

import numpy as np
import pytest
import yaml

import mrm_ftc
from conftest import (FIXTURES, SCENARIOS, assert_same_trajectory, read_csv, run_cli, shortened,
                      without_wall_time)


def test_open_loop_equals_cli(tmp_path, monkeypatch):
    monkeypatch.chdir(FIXTURES)
    cli_traj, cli_summary = run_cli("open_loop_viscous.yaml", tmp_path / "out")
    r = mrm_ftc.simulate("open_loop_viscous.yaml")
    assert len(r.trajectory["t"]) == 51 * 10 - 9  # 0.5 s at 1e-4 s, every 10th period, t = 0 included
    assert_same_trajectory(r.trajectory, cli_traj)
    assert without_wall_time(r.summary) == without_wall_time(cli_summary)
    assert r.summary["wall_time_s"] > 0


@pytest.mark.parametrize("controller", [None, "pid_smc", "nftsmc"])
def test_closed_loop_with_faults_equals_cli(tmp_path, controller):
    # The paper's fault scenario (nn_itsmc, observer diagnostics, faults at 6 s and 10 s), cut to
    # 6.5 s so that the first fault acts; a file for the CLI, the same text for simulate().
    scenario = tmp_path / "fault.yaml"
    scenario.write_text(yaml.safe_dump(shortened(SCENARIOS / "paper_fault.yaml", 6.5, every=50)))
    extra = ["--controller", controller] if controller else []
    cli_traj, cli_summary = run_cli(scenario, tmp_path / "out", *extra)
    r = mrm_ftc.simulate(str(scenario), controller=controller)
    assert_same_trajectory(r.trajectory, cli_traj)
    assert without_wall_time(r.summary) == without_wall_time(cli_summary)
    assert r.summary["controller"] == (controller or "nn_itsmc")
    if controller is None:
        assert "omega_hat1" in r.trajectory and "upsilon3" in r.trajectory


def test_dict_and_file_forms_equal(monkeypatch):
    monkeypatch.chdir(FIXTURES)  # the dict's robot path is relative to the working directory
    as_dict = yaml.safe_load((FIXTURES / "open_loop_viscous.yaml").read_text())
    a = mrm_ftc.simulate(as_dict)
    b = mrm_ftc.simulate(FIXTURES / "open_loop_viscous.yaml")  # os.PathLike works too
    assert_same_trajectory(a.trajectory, b.trajectory)
    sa, sb = without_wall_time(a.summary), without_wall_time(b.summary)
    sa.pop("scenario"), sb.pop("scenario")
    assert sa == sb


def test_dict_changes_reach_the_run(monkeypatch):
    # A value changed in the dict changes the result (the dict is really what is simulated).
    monkeypatch.chdir(FIXTURES)
    d = yaml.safe_load((FIXTURES / "open_loop_viscous.yaml").read_text())
    base = mrm_ftc.simulate(d)
    d["controller"]["torque"][0] = "0.06*sin(3*t)"
    changed = mrm_ftc.simulate(d)
    assert not np.array_equal(base.trajectory["q1"], changed.trajectory["q1"])
    np.testing.assert_array_equal(base.trajectory["t"], changed.trajectory["t"])


def test_trajectory_is_pandas_ready(monkeypatch):
    import pandas as pd
    monkeypatch.chdir(FIXTURES)
    r = mrm_ftc.simulate("open_loop_viscous.yaml")
    df = pd.DataFrame(r.trajectory)
    assert list(df.columns) == list(r.trajectory) and len(df) == len(r.trajectory["t"])
    json.dumps(r.summary)  # plain Python types
