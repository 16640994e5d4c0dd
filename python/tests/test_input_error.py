"""Bad input raises mrm_ftc.InputError (a ValueError): the CLI's one-line message, with file, line, key."""
import re
import subprocess

import pytest

import mrm_ftc
from conftest import FIXTURES, cli_path

BAD = sorted((FIXTURES / "bad").glob("*.yaml"))


def expectations(path):
    header = {}
    for line in path.read_text().splitlines():
        m = re.match(r"#\s*expect-(\w+):\s*(.*)", line)
        if m:
            header[m.group(1)] = m.group(2).strip()
    return header


def test_there_are_bad_fixtures():
    assert len(BAD) >= 10


@pytest.mark.parametrize("path", BAD, ids=lambda p: p.name)
def test_bad_file_message_equals_the_cli(path, tmp_path):
    cli = subprocess.run([cli_path(), "simulate", str(path), "--out", str(tmp_path / "out")], capture_output=True, text=True)
    assert cli.returncode == 2
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.simulate(str(path))
    err = e.value
    assert isinstance(err, ValueError)
    assert str(err) == cli.stderr.strip()
    assert "\n" not in str(err)
    want = expectations(path)
    if "line" in want:
        assert err.line == int(want["line"])
    if "key" in want:
        assert err.key == want["key"]
    if "word" in want:
        assert want["word"] in err.expected
    if "file" in want:  # an error in a file the scenario names (e.g. its MJCF), at that file
        assert err.file.endswith(want["file"]) and str(err).startswith(err.file)
    else:
        assert err.file.endswith(".yaml") and str(err).startswith(err.file)
    assert not (tmp_path / "out").exists()


def test_simulator_and_unknown_controller_raise_input_error():
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.Simulator(str(FIXTURES / "bad" / "misspelt_key.yaml"))
    assert e.value.key.startswith("simulation.")
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.simulate(str(FIXTURES / "open_loop_viscous.yaml"), controller="nn_itsmcc")
    assert "nn_itsmc" in str(e.value)


def test_dict_error_names_the_key(monkeypatch):
    import yaml
    monkeypatch.chdir(FIXTURES)
    d = yaml.safe_load((FIXTURES / "open_loop_viscous.yaml").read_text())
    d["simulation"]["duration"] = "fast"
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.simulate(d)
    assert e.value.key == "simulation.duration" and e.value.line > 0


def test_input_error_can_be_raised_and_caught_as_value_error():
    with pytest.raises(ValueError):
        raise mrm_ftc.InputError("f.yaml:3: a.b: a number", "f.yaml", 3, "a.b", "a number")


def test_dict_is_loaded_without_writing_a_file(monkeypatch, tmp_path):
    # A dict scenario is read from memory: the working directory stays as it was, even when it
    # cannot be written, and the message names the dict, not a file.
    import yaml
    d = yaml.safe_load((FIXTURES / "open_loop_viscous.yaml").read_text())
    d["robot"] = str(FIXTURES / d["robot"])
    d["simulation"]["duration"] = "fast"
    work = tmp_path / "read_only"
    work.mkdir()
    work.chmod(0o555)
    monkeypatch.chdir(work)
    try:
        with pytest.raises(mrm_ftc.InputError) as e:
            mrm_ftc.simulate(d)
        assert e.value.file == "<scenario dict>"
        assert list(work.iterdir()) == []
        del d["simulation"]["duration"]
        d["simulation"]["duration"] = 0.01
        r = mrm_ftc.simulate(d)
        assert r.summary["scenario"] == "<scenario dict>"
        assert list(work.iterdir()) == []
    finally:
        work.chmod(0o755)
