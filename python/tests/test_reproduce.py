"""mrm_ftc.reproduce writes what `mrm-ftc reproduce` writes (the same library call)."""
import json
import subprocess

import pytest

import mrm_ftc
from conftest import SCENARIOS, cli_path, shortened


def small_study(tmp_path):
    """The paper's fault scenario, shortened to 0.3 s, with two controllers, one table and one figure."""
    import yaml
    scenario = shortened(SCENARIOS / "paper_fault.yaml", 0.3)
    (tmp_path / "fault.yaml").write_text(yaml.safe_dump(scenario))
    study = {
        "controllers": [{"type": "pid_smc", "title": "PID-SMC"}, {"type": "nn_itsmc", "title": "Proposed"}],
        "tables": [{"name": "table1", "title": "RMSE (rad)"}],
        "scenarios": [{"name": "fault", "file": "fault.yaml", "title": "fault", "table": "table1"}],
        "figures": [{"name": "errors", "kind": "errors", "scenario": "fault", "title": "errors"}],
    }
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(study, sort_keys=False))
    return path


def files(root):
    return sorted(p.relative_to(root) for p in root.rglob("*") if p.is_file())


def test_the_same_files_as_the_cli(tmp_path):
    study = small_study(tmp_path)
    subprocess.run([cli_path(), "reproduce", "--out", str(tmp_path / "cli"), "--study", str(study)], check=True,
                   capture_output=True)
    result = mrm_ftc.reproduce(tmp_path / "py", study=study, workers=1)
    assert result["figures"] is True
    assert [(r["scenario"], r["controller"]) for r in result["runs"]] == [("fault", "pid_smc"), ("fault", "nn_itsmc")]
    cli, py = tmp_path / "cli", tmp_path / "py"
    assert files(cli) == files(py)
    assert (py / "errors.png").is_file()
    for rel in files(cli):
        a, b = (cli / rel).read_bytes(), (py / rel).read_bytes()
        if rel.name == "summary.json":
            a, b = json.loads(a), json.loads(b)
            a.pop("wall_time_s"), b.pop("wall_time_s")
            a.pop("provenance"), b.pop("provenance")
        if rel.suffix == ".svg":
            continue  # matplotlib's SVG ids are not stable from run to run
        assert a == b, rel
    summary = json.loads((py / "fault" / "nn_itsmc" / "summary.json").read_text())
    assert [j["rmse_rad"] for j in summary["joints"]] == result["runs"][1]["rmse_rad"]


def test_bad_study_raises_before_writing(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("controllers: [pid_smc]\ntables: []\nscenarios: []\nbogus: 1\n")
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.reproduce(tmp_path / "out", study=bad)
    assert e.value.file == str(bad)
    assert not (tmp_path / "out").exists()

