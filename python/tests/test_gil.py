"""The GIL is released while the C++ runs: another Python thread keeps making progress during one
long simulate() call (a structural check; the speed-up of two threads running at once is measured
in docs/python.md, never asserted)."""
import threading
import time

import mrm_ftc
from conftest import SCENARIOS, shortened


def longest_stall_during(call):
    """(longest time another Python thread made no progress while call() ran, call's duration), s."""
    stop = threading.Event()
    stalls = []  # (start, end) of every pause > 1 ms in the spinner's progress

    def spin():
        prev = time.perf_counter()
        while not stop.is_set():
            now = time.perf_counter()
            if now - prev > 1e-3:
                stalls.append((prev, now))
            prev = now

    t = threading.Thread(target=spin)
    t.start()
    time.sleep(0.05)  # the spinner is running
    try:
        start = time.perf_counter()
        call()
        end = time.perf_counter()
    finally:  # the spinner stops even when call() raises
        stop.set()
        t.join()
    inside = [min(b, end) - max(a, start) for a, b in stalls if b > start and a < end]
    return max(inside, default=0.0), end - start


def test_another_thread_runs_during_simulate():
    # The run must be long against the scheduler's pauses on any machine: its length is chosen
    # from a timed 1-s run (about 0.4 s of C++ work, up to the scenario's 20 s), not assumed.
    start = time.perf_counter()
    mrm_ftc.simulate(shortened(SCENARIOS / "paper_fault.yaml", 1.0, every=100))
    per_second = time.perf_counter() - start
    d = shortened(SCENARIOS / "paper_fault.yaml", round(min(20.0, max(1.0, 0.4 / per_second)), 1), every=100)
    stall, duration = longest_stall_during(lambda: mrm_ftc.simulate(d))
    # With the GIL held through the run the spinner stops for the whole run (stall ~ duration);
    # released, it only waits for the scheduler (milliseconds on a busy machine).
    assert stall < 0.5 * duration, (stall, duration)
