# The solve releases the GIL: another Python thread runs while a long deform() does, and a second
# call into the same object meanwhile is refused rather than racing it.
import threading
import time

import numpy as np

import arap
from conftest import problem


def test_another_thread_runs_during_deform():
    p = problem("plane")
    d = arap.SurfaceDeformation(p.V, p.F, threads=1)
    d.insert_roi(p.roi)
    d.insert_controls(p.controls)
    d.preprocess()
    d.set_targets(p.controls, p.targets)

    ticks = []
    running = threading.Event()
    stop = threading.Event()
    refused = []

    def other():
        running.set()
        while not stop.is_set():
            ticks.append(time.perf_counter())
            try:
                d.positions
            except RuntimeError as e:
                refused.append(str(e))
            time.sleep(0.001)

    t = threading.Thread(target=other)
    t.start()
    running.wait()
    start = time.perf_counter()
    report = d.deform(150, 0, acceleration="none")
    end = time.perf_counter()
    stop.set()
    t.join()
    assert report.iterations == 150
    during = [x for x in ticks if start < x < end]
    # The other thread ticked all along the solve (a held GIL would leave it no tick inside).
    assert end - start > 0.2
    assert len(during) > 20, f"{len(during)} ticks in {end - start:.2f} s"
    assert refused and "in use by another thread" in refused[0]
    assert np.array_equal(d.positions[p.controls], p.targets)
