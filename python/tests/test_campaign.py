"""mrm_ftc.campaign gives the CLI's episode table: the same columns in the same order, the same
numbers bitwise (episodes.csv holds shortest round-trip text), for any number of workers."""
import csv
import math
import subprocess

import pytest

import mrm_ftc
from conftest import FIXTURES, cli_path


def cli_table(campaign_file, out_dir):
    subprocess.run([cli_path(), "campaign", str(campaign_file), "--out", str(out_dir), "--no-figures",
                    "--workers", "1"], check=True, capture_output=True)
    with open(out_dir / "episodes.csv", newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def check_equals_cli(campaign_file, out_dir):
    """Every column of mrm_ftc.campaign's table equals the CLI's episodes.csv; returns the table."""
    header, rows = cli_table(campaign_file, out_dir)
    table = mrm_ftc.campaign(str(campaign_file), workers=2)
    assert list(table.keys()) == header
    for name in header:
        column = table[name]
        assert len(column) == len(rows)
        for r, row in enumerate(rows):
            cli = row[header.index(name)]
            value = column[r]
            if isinstance(value, str):
                assert value == cli, name
            elif cli == "":
                assert math.isnan(float(value)), name
            else:
                assert float(value) == float(cli), name
    return table


def test_gain_grid_equals_cli(tmp_path):
    table = check_equals_cli(FIXTURES / "campaigns" / "gain_grid.yaml", tmp_path / "out")
    assert len(table["episode"]) == 6  # 3 switching gains x 2 fault fractions, one controller
    assert list(table["controller"]) == ["pid_smc"] * 6
    assert [float(x) for x in table["controller.gains.k_switch"]] == [20, 20, 100, 100, 500, 500]


def test_paired_controllers_share_each_episodes_draws(tmp_path):
    # Two controllers per episode: every row of an episode carries that episode's drawn values.
    campaign_file = tmp_path / "paired.yaml"
    campaign_file.write_text(f"base: {FIXTURES / 'campaign_base.yaml'}\ncontrollers: [pid_smc, nftsmc]\n"
                             "episodes: 3\nseed: 7\nvary:\n  faults[0].at: {uniform: [0.2, 1.5]}\n"
                             "  simulation.duration: {choice: [0.2, 0.3]}\n")
    table = check_equals_cli(campaign_file, tmp_path / "out")
    assert list(table["controller"]) == ["pid_smc", "nftsmc"] * 3
    at = [float(x) for x in table["faults[0].at"]]
    assert at[0] == at[1] and at[2] == at[3] and at[4] == at[5] and len(set(at)) == 3


def test_workers_do_not_change_the_table():
    campaign_file = FIXTURES / "campaigns" / "gain_grid.yaml"
    a = mrm_ftc.campaign(campaign_file, workers=1)
    b = mrm_ftc.campaign(campaign_file, workers=2)
    assert list(a) == list(b)
    for name in a:
        assert [str(x) for x in a[name]] == [str(x) for x in b[name]], name


def test_lanes_do_not_change_the_table_or_the_files(tmp_path):
    # Episodes in lockstep (lanes=None: the processor's SIMD width; docs/performance.md) against one
    # at a time (lanes=1): the same numbers bitwise, the same files byte for byte.
    campaign_file = FIXTURES / "campaigns" / "gain_grid.yaml"
    one = mrm_ftc.campaign(campaign_file, workers=1, lanes=1)
    for lanes in (None, 2, 3):
        other = mrm_ftc.campaign(campaign_file, workers=1, lanes=lanes)
        assert list(other) == list(one)
        for name in one:
            if isinstance(one[name], list):
                assert other[name] == one[name], (lanes, name)
            else:
                assert other[name].tobytes() == one[name].tobytes(), (lanes, name)
    for lanes in (1, None):
        mrm_ftc.campaign(campaign_file, workers=1, out=tmp_path / f"l{lanes}", figures=False, lanes=lanes)
    for name in ("episodes.csv", "summary.json", "summary.md"):
        assert (tmp_path / "lNone" / name).read_bytes() == (tmp_path / "l1" / name).read_bytes(), name
    for bad in (0, 257, -1):
        with pytest.raises(ValueError, match="lanes: a whole number of episodes per batch from 1 to 256"):
            mrm_ftc.campaign(campaign_file, lanes=bad)


def test_bad_campaign_raises_input_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"base: {FIXTURES / 'campaign_base.yaml'}\ncontrollers: [pid_smc]\ngrid:\n"
                   "  faults[0].fraction: [0.5, 2.0]\n")
    with pytest.raises(mrm_ftc.InputError) as e:
        mrm_ftc.campaign(str(bad))
    assert "faults[0].fraction" in str(e.value)
    assert e.value.file == str(bad) and e.value.line == 4


def test_workers_must_be_positive():
    with pytest.raises(ValueError):
        mrm_ftc.campaign(str(FIXTURES / "campaigns" / "gain_grid.yaml"), workers=0)


def test_out_writes_what_the_cli_writes(tmp_path):
    # mrm_ftc.campaign(..., out=) runs the library's campaign job, as the CLI does: the same files.
    campaign_file = FIXTURES / "campaigns" / "gain_grid.yaml"
    cli_table(campaign_file, tmp_path / "cli")
    table = mrm_ftc.campaign(str(campaign_file), workers=1, out=tmp_path / "py", figures=False)
    assert len(table["episode"]) == 6
    for name in ("episodes.csv", "summary.json", "summary.md"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    with pytest.raises(ValueError):
        mrm_ftc.campaign(str(campaign_file), resume=True)  # a journal lives beside an OUT


def test_tune_writes_what_the_cli_writes(tmp_path):
    tune_file = FIXTURES / "tuning" / "tune.yaml"
    subprocess.run([cli_path(), "tune", str(tune_file), "--out", str(tmp_path / "cli"), "--no-figures",
                    "--workers", "1"], check=True, capture_output=True)
    best = mrm_ftc.tune(str(tune_file), tmp_path / "py", workers=2, figures=False)
    assert best["figures"] is False
    mrm_ftc.tune(str(tune_file), tmp_path / "py1", workers=2, figures=False, lanes=1)  # one run at a time
    for name in ("history.csv", "tuning.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
        assert (tmp_path / "py1" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    for name, b in best["controllers"].items():
        assert b["evaluations"] > 0 and b["gains"], name
        assert (tmp_path / "py" / name / "tuned.yaml").exists()


def test_version_is_the_projects():
    out = subprocess.run([cli_path(), "--version"], capture_output=True, text=True)
    assert mrm_ftc.__version__.count(".") == 2
    if out.returncode == 0:  # the CLI's --version (issue 19) prints the same version
        assert mrm_ftc.__version__ in out.stdout
