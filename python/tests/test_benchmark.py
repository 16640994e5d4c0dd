"""mrm_ftc.benchmark: the command line's benchmark from Python, with a Python controller class
submitted (which the command line cannot run). A Python PD with torque feedback written as
pd_jtf is must give pd_jtf's reference rows bitwise on the ci suite's draws."""
import csv
import json
import subprocess

import pytest

import mrm_ftc
from conftest import SOURCE_DIR, cli_path
from test_python_controller import example_pd_jtf as pd_jtf_class


def rows_of(out, entry, name):
    with open(out / "episodes" / f"{entry}.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    ci = header.index("controller")
    return [r[:ci] + r[ci + 1:] for r in body if r[ci] == name]


def test_a_python_class_is_judged_on_the_reference_draws(tmp_path):
    out = tmp_path / "card"
    r = mrm_ftc.benchmark(pd_jtf_class(), out, suite="ci", figures=False, name="py_pd")
    assert r["submitted"] == "py_pd" and r["runs"] > 0 and r["diverged_runs"] == 0, r
    card = json.loads((out / "scorecard.json").read_text())
    assert card["submitted"]["name"] == "py_pd", card["submitted"]
    assert len(card["entries"]) == 12
    for e in card["entries"]:
        mine, ref = rows_of(out, e["id"], "py_pd"), rows_of(out, e["id"], "pd_jtf")
        assert len(mine) == e["episodes"] and mine == ref, f"{e['id']}: the Python PD's rows are not pd_jtf's"
        pair = [p for p in e["pairs"] if p["b"] == "pd_jtf"][0]
        assert pair["ties"] == e["episodes"], pair
    assert "Python class" in card["submitted"]["description"], card["submitted"]


def test_bad_input(tmp_path):
    with pytest.raises(ValueError):
        mrm_ftc.benchmark(pd_jtf_class(), tmp_path / "a", suite="ci", workers=2)
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.benchmark(pd_jtf_class(), tmp_path / "b", suite="no_such_suite")
    assert not (tmp_path / "b").exists()

    class NoUpdate:
        def __init__(self, joint):
            pass
    with pytest.raises(mrm_ftc.InputError):
        mrm_ftc.benchmark(NoUpdate, tmp_path / "c", suite="ci")
    assert not (tmp_path / "c").exists()
    # A SPEC string is the command line's: a built-in type runs as there.
    r = mrm_ftc.benchmark("pd_jtf", tmp_path / "d", suite="ci", figures=False, workers=2)
    assert r["submitted"] == "pd_jtf_submitted", r


def test_the_cli_points_a_python_file_at_the_module(tmp_path):
    p = subprocess.run([cli_path(), "benchmark", "--controller", str(SOURCE_DIR / "examples" / "python" /
                        "python_controller.py"), "--suite", "ci", "--out", str(tmp_path / "x")],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "mrm_ftc.benchmark" in p.stderr, p.stderr
    assert len(p.stderr.strip().splitlines()) == 1 and not (tmp_path / "x").exists()
