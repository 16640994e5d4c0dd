"""Python controller classes (docs/python.md "Your own controller in Python"): the acceptance
fixture controllers/pd_joint.py unchanged through simulate and campaign, a Python pd_jtf against
the built-in one, a raising or NaN controller as diverged rows, bad classes as InputError, the CLI's
refusal, and tune with a class."""
import hashlib
import importlib.util
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest
import yaml

import mrm_ftc
from conftest import SOURCE_DIR, cli_path

# The acceptance fixtures, read where they are (never copied): MRM_ACCEPTANCE_DIR, else ../shared/acceptance
# beside the source tree (the path).
ACCEPTANCE = pathlib.Path(os.environ.get("MRM_ACCEPTANCE_DIR", SOURCE_DIR.parent / "shared" / "acceptance"))
FIXTURE = ACCEPTANCE / "controllers" / "pd_joint.py"
needs_fixture = pytest.mark.skipif(not FIXTURE.is_file(), reason=f"no acceptance fixture at {FIXTURE}")


def load_module(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def pd_joint_class():
    return load_module(FIXTURE, "pd_joint").PdJoint


def example_pd_jtf():
    return load_module(SOURCE_DIR / "examples" / "python" / "python_controller.py", "python_controller").PdJtf


def base_file(tmp_path, duration=0.2, controller=None):
    """The acceptance campaign base (tests/fixtures copy), shortened, its robot path absolute."""
    d = yaml.safe_load((SOURCE_DIR / "tests" / "fixtures" / "campaign_base.yaml").read_text())
    d["robot"] = str(SOURCE_DIR / "tests" / "fixtures" / "robots" / "mrm3_viscous.yaml")
    d["simulation"]["duration"] = duration
    d["output"] = {"every": 1}
    if controller is not None:
        d["controller"] = controller
    p = tmp_path / "base.yaml"
    p.write_text(yaml.safe_dump(d, sort_keys=False))
    return p


def campaign_file(tmp_path, controllers=("pd_jtf",), episodes=2, extra=""):
    base_file(tmp_path)
    p = tmp_path / "campaign.yaml"
    p.write_text(f"base: base.yaml\ncontrollers: [{', '.join(controllers)}]\nepisodes: {episodes}\nseed: 4\n"
                 "vary:\n  parameters.A: { uniform: [0.1, 0.4] }\n" + extra)
    return p


@needs_fixture
def test_fixture_simulate_runs_the_class_per_module(tmp_path):
    PdJoint = pd_joint_class()
    r = mrm_ftc.simulate(str(base_file(tmp_path)), controller=PdJoint)
    s, tr = r.summary, r.trajectory
    assert not s["diverged"] and s["steps"] == 2000
    # Each joint's command is the fixture's law of that joint's own signals (no sensor noise in the
    # base, so the controller saw the trajectory's values; the same double operations in Python).
    for j in (1, 2, 3):
        e, de = tr[f"q_ref{j}"] - tr[f"q{j}"], tr[f"dq_ref{j}"] - tr[f"dq{j}"]
        expected = 0.05 * e + 0.004 * de - 1e-3 * 0.5 * tr[f"tau_s{j}"]
        assert np.array_equal(tr[f"u{j}"], expected), j
    c = s["provenance"]["controller"]
    assert c["type"] == "python" and c["class"] == "pd_joint.PdJoint"
    assert c["module_file"] == str(FIXTURE.resolve())
    assert c["module_sha256"] == hashlib.sha256(FIXTURE.read_bytes()).hexdigest()
    assert c["gains"] == {"kp": [0.05] * 3, "kd": [0.004] * 3, "k_tau": [0.5] * 3}


@needs_fixture
def test_fixture_campaign_runs_beside_the_files_controllers(tmp_path):
    PdJoint = pd_joint_class()
    rows = mrm_ftc.campaign(str(campaign_file(tmp_path)), controllers={"pd": PdJoint})
    assert rows["controller"] == ["pd_jtf", "pd", "pd_jtf", "pd"]
    assert list(rows["episode"]) == [0, 0, 1, 1]
    assert not rows["diverged"].any()
    # Paired: each episode's pd row has that episode's draw, and differs from pd_jtf's.
    assert rows["parameters.A"][0] == rows["parameters.A"][1] != rows["parameters.A"][2]
    assert rows["rmse_total"][1] != rows["rmse_total"][0]
    # The same rows with out=, whose summary.json records the class.
    out = tmp_path / "out"
    again = mrm_ftc.campaign(str(tmp_path / "campaign.yaml"), out=out, figures=False, controllers={"pd": PdJoint})
    assert np.array_equal(again["rmse_total"], rows["rmse_total"])
    text = (out / "summary.json").read_text()
    assert "pd_joint.PdJoint" in text and hashlib.sha256(FIXTURE.read_bytes()).hexdigest() in text


def test_python_pd_jtf_equals_the_built_in_law(tmp_path):
    """The same law in the same IEEE double operations in the same order (GCC in ISO mode, clang with
    -ffp-contract=off: no fused multiply-add), so the trajectories are bitwise equal: tolerance 0."""
    builtin = mrm_ftc.simulate(str(base_file(tmp_path, controller={"type": "pd_jtf"})))
    python = mrm_ftc.simulate(str(base_file(tmp_path)), controller=example_pd_jtf())
    assert builtin.summary["provenance"]["controller"]["gains"]["rotor_inertia"] == [3.45e-5] * 3
    assert list(builtin.trajectory) == list(python.trajectory)
    for name in builtin.trajectory:
        assert np.array_equal(builtin.trajectory[name], python.trajectory[name]), name
    # And a gain from the scenario's type: python block reaches the class as a keyword argument.
    tuned = mrm_ftc.simulate(str(base_file(tmp_path, controller={"type": "python", "gains": {"kp": 400.0}})),
                             controller=example_pd_jtf())
    ref = mrm_ftc.simulate(str(base_file(tmp_path, controller={"type": "pd_jtf", "gains": {"kp": 400.0}})))
    assert np.array_equal(tuned.trajectory["q2"], ref.trajectory["q2"])
    assert not np.array_equal(tuned.trajectory["q2"], python.trajectory["q2"])


class Raises:
    def __init__(self, joint, at=0.05):
        self.joint, self.at = joint, at

    def reset(self, signals):
        pass

    def update(self, s, dt):
        if self.joint == 1 and s.t >= self.at:
            raise ValueError("boom")
        return 0.0


class ReturnsNan(Raises):
    def update(self, s, dt):
        return float("nan") if self.joint == 2 and s.t >= self.at else 0.0


class ReturnsNone(Raises):
    def update(self, s, dt):
        return None if self.joint == 0 and s.t >= self.at else 0.0


@pytest.mark.parametrize("cls, reason", [(Raises, "raised ValueError: boom"), (ReturnsNan, None),
                                         (ReturnsNone, "returned NoneType, not a number")])
def test_a_failing_class_is_a_diverged_row_and_the_campaign_goes_on(tmp_path, capfd, cls, reason):
    rows = mrm_ftc.campaign(str(campaign_file(tmp_path, episodes=3)), controllers={"bad": cls})
    assert rows["controller"] == ["pd_jtf", "bad"] * 3
    assert list(rows["diverged"]) == [0.0, 1.0] * 3
    assert list(rows["diverged_at_s"][1::2]) == [500 * 1e-4] * 3  # the first instant with t >= 0.05 s
    err = capfd.readouterr().err
    if reason:
        assert err.count(reason) == 3, err
    s = mrm_ftc.simulate(str(base_file(tmp_path)), controller=cls).summary
    assert s["diverged"]
    assert s["diverged_reason"].startswith("the controller produced a non-finite command" if reason is None
                                           else "the controller gave no command")


class NoUpdate:
    def __init__(self, joint):
        pass


class NeedsMore:
    def __init__(self, joint, mass):
        pass

    def update(self, s, dt):
        return 0.0


@pytest.mark.parametrize("obj, words", [(NoUpdate, "has no method update"), (42, "not callable"),
                                        (NeedsMore, "needs argument mass")])
def test_a_bad_class_is_input_error_and_nothing_is_written(tmp_path, obj, words):
    with pytest.raises(mrm_ftc.InputError, match=words):
        mrm_ftc.simulate(str(base_file(tmp_path)), controller=obj)
    out = tmp_path / "out"
    with pytest.raises(mrm_ftc.InputError, match=words):
        mrm_ftc.campaign(str(campaign_file(tmp_path)), out=out, controllers={"x": obj})
    assert not out.exists()


def test_bad_gain_names_the_file_line_and_key(tmp_path):
    path = base_file(tmp_path, controller={"type": "python", "gains": {"kq": 1.0}})
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.simulate(str(path), controller=example_pd_jtf())
    line = str(e.value)
    assert line.startswith(f"{path}:") and "controller.gains.kq" in line and "kp" in line and "\n" not in line


def test_names_and_workers(tmp_path):
    path = str(campaign_file(tmp_path))
    with pytest.raises(mrm_ftc.InputError, match="not one of the campaign's own controllers"):
        mrm_ftc.campaign(path, controllers={"pd_jtf": example_pd_jtf()})
    with pytest.raises(ValueError, match="workers: 1 .* one thread"):
        mrm_ftc.campaign(path, workers=2, controllers={"pd": example_pd_jtf()})
    # A file's type: python entry takes the class of its name, with the entry's gains.
    bound = campaign_file(tmp_path, controllers=("pd_jtf", "{name: mine, type: python, gains: {kp: 900.0}}"))
    rows = mrm_ftc.campaign(str(bound), controllers={"mine": example_pd_jtf()})
    assert rows["controller"] == ["pd_jtf", "mine"] * 2
    assert np.array_equal(rows["rmse_total"][0::2], rows["rmse_total"][1::2])
    with pytest.raises(mrm_ftc.InputError, match='controllers=\\{"mine": Class\\}'):
        mrm_ftc.campaign(str(bound), controllers={"other": example_pd_jtf()})
    # A plain `python` entry takes the class named python, with the class's defaults (not the base's
    # nn_itsmc gains).
    plain = campaign_file(tmp_path, controllers=("pd_jtf", "python"))
    rows = mrm_ftc.campaign(str(plain), controllers={"python": example_pd_jtf()})
    assert rows["controller"] == ["pd_jtf", "python"] * 2
    assert np.array_equal(rows["rmse_total"][0::2], rows["rmse_total"][1::2])
    # A swept controller.* path has no block to edit in a Python controller.
    swept = campaign_file(tmp_path, extra="grid:\n  controller.gains.kp: [100.0, 200.0]\n")
    with pytest.raises(mrm_ftc.InputError, match="a path outside controller"):
        mrm_ftc.campaign(str(swept), controllers={"pd": example_pd_jtf()})


def test_the_cli_refuses_type_python_with_one_line(tmp_path):
    path = campaign_file(tmp_path, controllers=("pd_jtf", "{name: mine, type: python}"))
    out = tmp_path / "out"
    p = subprocess.run([cli_path(), "campaign", str(path), "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 2
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "Python controllers run from the module mrm_ftc" in lines[0], p.stderr
    assert str(path) in lines[0] and not out.exists()


def test_tune_with_a_python_class(tmp_path):
    fixtures = SOURCE_DIR / "tests" / "fixtures" / "tuning"
    tune_file = tmp_path / "tune.yaml"
    tune_file.write_text(
        f"training: {{ loss_of_effectiveness: {fixtures / 'train.yaml'} }}\n"
        "budget: 12\nseed: 3\nalgorithm: { name: cmaes, population: 6 }\n"
        "controllers:\n  - { name: mine, type: python, tune: { kp: { range: [100.0, 2000.0], scale: log } } }\n")
    best = mrm_ftc.tune(str(tune_file), tmp_path / "out", figures=False, controllers={"mine": example_pd_jtf()})
    r = best["controllers"]["mine"]
    assert r["evaluations"] == 12 and 100.0 <= r["gains"]["kp"] <= 2000.0
    history = (tmp_path / "out" / "history.csv").read_text().splitlines()
    assert len(history) == 13 and history[0].endswith(",kp")
    bad = tmp_path / "bad.yaml"
    bad.write_text(tune_file.read_text().replace("tune: { kp:", "tune: { kq:"))
    with pytest.raises(mrm_ftc.InputError, match="kq"):
        mrm_ftc.tune(str(bad), tmp_path / "bad_out", figures=False, controllers={"mine": example_pd_jtf()})
    assert not (tmp_path / "bad_out").exists()
