"""The GIL is released while the C++ side simulates or solves. Not timed: with a huge switch
interval a thread gives the GIL up only when it waits or calls code that releases it, so the main
thread can run while the worker's flag is up only if the worker's calls released the GIL (each
worker makes many calls, so that a loaded machine that schedules the main thread late still
gives it a chance; a call that keeps the GIL never lets it in)."""
import sys
import threading
import time

import numpy as np
import pytest

import cmpc

SHORT = {"name": "gil", "duration_s": 0.2, "initial": "standing"}


def released_gil(call):
    state = {"in_call": False}

    def worker():
        state["in_call"] = True
        call()
        state["in_call"] = False

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        t = threading.Thread(target=worker)
        t.start()
        while not state["in_call"] and t.is_alive():
            time.sleep(0.0005)  # sleeping releases the GIL: the worker runs until its call releases it
        count = 0
        while state["in_call"] and count < 10000:
            count += 1  # the worker cannot lower its flag while we hold the GIL
        t.join()
    finally:
        sys.setswitchinterval(old)
    return count >= 10000


def repeat(n, call):
    return lambda: [call() for _ in range(n)]


def test_gil_released_while_stepping_solving_and_running():
    s = cmpc.Session(SHORT)
    assert released_gil(repeat(200, lambda: s.step(None, 5)))
    c = cmpc.mpc_case("stand")
    m = cmpc.Mpc(horizon=c["horizon"], dt_s=c["dt_s"])
    assert released_gil(repeat(500, lambda: m.solve(c["x0"], c["reference"], c["contacts"], c["feet"])))
    ctrl = cmpc.Controller()
    sensors = s.sample()["sensors"]
    assert released_gil(repeat(500, lambda: ctrl.tick(sensors, cmpc.Command())))
    assert released_gil(repeat(5, lambda: cmpc.run(SHORT)))


def test_the_probe_sees_a_call_that_keeps_the_gil():
    # a pure-Python call never gives the GIL up: the probe must say so
    assert not released_gil(repeat(200, lambda: sum(range(2000))))


@pytest.mark.parametrize("ticks", [1, 20])
def test_threads_share_sessions_safely(ticks):
    s = cmpc.Session(SHORT)
    threads = [threading.Thread(target=lambda: [s.step(None, ticks) for _ in range(40 // ticks)]) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert s.time_s == pytest.approx(0.08)
