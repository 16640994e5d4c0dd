"""Shared helpers for the mrm_ftc tests: the source tree, the CLI, and reading its outputs at full
precision (trajectory.csv holds shortest round-trip text, so float(text) is the exact double)."""
import csv
import json
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("MRM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
FIXTURES = SOURCE_DIR / "tests" / "fixtures"
SCENARIOS = SOURCE_DIR / "scenarios"


def cli_path():
    path = os.environ.get("MRM_FTC_CLI") or shutil.which("mrm-ftc")
    if not path:
        pytest.fail("MRM_FTC_CLI is not set and mrm-ftc is not on PATH (run through ctest)")
    return path


def run_cli(scenario, out_dir, *extra, cwd=None):
    """`mrm-ftc simulate SCENARIO --out OUT_DIR [extra]`; returns (trajectory dict, summary dict)."""
    subprocess.run([cli_path(), "simulate", str(scenario), "--out", str(out_dir), *extra], check=True,
                   capture_output=True, cwd=cwd)
    return read_csv(pathlib.Path(out_dir) / "trajectory.csv"), json.loads((pathlib.Path(out_dir) / "summary.json").read_text())


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    data = np.array([[float(x) for x in row] for row in body], dtype=np.float64).reshape(len(body), len(header))
    return {name: data[:, i] for i, name in enumerate(header)}


def assert_same_trajectory(a, b):
    """Same columns in the same order, every value bitwise equal (NaN equal to NaN)."""
    assert list(a) == list(b)
    for name in a:
        assert a[name].dtype == np.float64 and a[name].ndim == 1, name
        assert np.array_equal(a[name], b[name], equal_nan=True), name


def without_wall_time(summary):
    """The summary without what changes from run to run or caller to caller: the wall time and
    the provenance block (which names the caller: the command line's --controller or mrm_ftc's)."""
    s = dict(summary)
    s.pop("wall_time_s")
    s.pop("provenance")
    return s


def shortened(scenario_path, duration, every=None):
    """A shipped scenario as a dict (PyYAML), shortened; its relative paths stay valid from its directory."""
    import yaml
    d = yaml.safe_load(pathlib.Path(scenario_path).read_text())
    d["simulation"]["duration"] = duration
    if every is not None:
        d.setdefault("output", {})["every"] = every
    return d
