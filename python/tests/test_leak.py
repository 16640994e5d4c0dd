"""No leak over 1,000 runs: the process's resident memory stops growing after a warm-up (a generous
bound; a leak of one trajectory per run, ~100 kB here, would exceed it a few times over)."""
import gc

import numpy as np

import mrm_ftc
from conftest import FIXTURES


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096  # resident pages (Linux page size 4 KiB on x86-64)


def test_no_leak_over_1000_runs(monkeypatch):
    import yaml
    monkeypatch.chdir(FIXTURES)
    d = yaml.safe_load((FIXTURES / "open_loop_viscous.yaml").read_text())
    d["simulation"]["duration"] = 0.05
    d["output"]["every"] = 1  # 501 rows x 19 columns = 76 kB of trajectory per run

    def one_round():
        r = mrm_ftc.simulate(d)
        assert len(r.trajectory["t"]) == 501
        sim = mrm_ftc.Simulator(d)
        sim.step(np.zeros(3))
        c = mrm_ftc.JointController("nn_itsmc", {"rotor_inertia": 3.45e-5, "gear_ratio": 101})
        c.update({"t": 0.0, "q": 0.1, "dq": 0.0, "tau_s": 0.0}, 1e-4)
        try:
            mrm_ftc.simulate(str(FIXTURES / "bad" / "wrong_type.yaml"))
        except mrm_ftc.InputError:
            pass

    for _ in range(100):
        one_round()
    gc.collect()
    before = rss_bytes()
    for _ in range(1000):
        one_round()
    gc.collect()
    growth = rss_bytes() - before
    assert growth < 16 * 1024 * 1024, f"RSS grew {growth / 1e6:.1f} MB over 1000 rounds"
