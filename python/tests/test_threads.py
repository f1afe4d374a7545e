"""Calls from several Python threads: the GIL is released while viscon plans or simulates,
calls are serialised inside (the exact geometry is single-threaded), and the results are
those of the same calls made one at a time."""

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import viscon
from conftest import EXAMPLES


def _job(name, seed):
    s = viscon.Scene.load(str(EXAMPLES / f"{name}.yaml"))
    p = viscon.plan(s)
    r = viscon.simulate(s, p, trials=300, seed=seed, inflate=2.5)
    # PNG: the pixels are deterministic (an SVG's element ids count up across the process).
    return p.to_dict()["steps"], r.failed_step.copy(), viscon.render(s, p, format="png")


def test_threads_give_the_results_of_serial_calls():
    jobs = [("fig3", 1), ("fig4", 2), ("fig3", 3), ("fig4", 4), ("fig3", 1), ("fig4", 2)]
    serial = [_job(*j) for j in jobs]
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = list(pool.map(lambda j: _job(*j), jobs))
    for (sa, fa, ra), (sb, fb, rb) in zip(serial, parallel):
        assert sa == sb and np.array_equal(fa, fb) and ra == rb


def _longest_pause(call):
    """Runs `call` on a thread while this thread ticks; the longest pause between ticks."""
    done = threading.Event()
    worker = threading.Thread(target=lambda: (call(), done.set()))
    ticks = [time.perf_counter()]
    worker.start()
    while not done.is_set():
        time.sleep(0.001)
        ticks.append(time.perf_counter())
    worker.join()
    return max(np.diff(ticks)), ticks[-1] - ticks[0]


def test_the_gil_is_released_while_simulating_and_planning():
    s = viscon.Scene.load(str(EXAMPLES / "fig3.yaml"))
    p = viscon.plan(s)
    trials = 200000
    for _ in range(5):  # long enough to tell, on a fast machine too
        pause, total = _longest_pause(
            lambda: viscon.simulate(s, p, trials=trials, seed=5, threads=1))
        if total > 0.5:
            break
        trials *= 2
    # Holding the GIL would stop the ticks for the whole call.
    assert total > 0.5, f"the call took {total:.2f} s: too short to tell"
    assert pause < 0.25 * total, f"ticks paused {pause:.3f} s of {total:.3f} s"
    pause, total = _longest_pause(lambda: [viscon.plan(s) for _ in range(4)])
    assert pause < 0.25 * total, f"ticks paused {pause:.3f} s of {total:.3f} s"
