"""Every example in examples/python runs (briefly) and writes its output."""
import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples" / "python"
OUTPUTS = {"paper_figure.py": ["errors_fault.png"], "external_torque_loop.py": ["external_loop.csv"],
           "fault_sweep_pandas.py": ["fault_sweep.csv"], "python_controller.py": ["python_controller.csv"]}


def test_every_example_is_listed():
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == sorted(OUTPUTS)


@pytest.mark.parametrize("name", sorted(OUTPUTS))
def test_example_runs(name, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, str(EXAMPLES / name), "--out", str(out), "--duration", "0.2"],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    for f in OUTPUTS[name]:
        assert (out / f).stat().st_size > 0
    assert "RMSE" in p.stdout
