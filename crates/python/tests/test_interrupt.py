"""Ctrl-C stops a long run promptly, and other Python threads run during a run (the GIL is
released)."""

import os
import signal
import threading
import time

import pytest

import kangaroo


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to oneself")
@pytest.mark.parametrize("controller", [None, "python"])
def test_sigint_interrupts_a_long_run(controller):
    class Passive:
        def update(self, t, m):
            return [0.0, 0.0, 0.0]

    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    threading.Thread(target=tick, daemon=True).start()
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            # 2000 s of simulated time would take well over a minute.
            kangaroo.simulate(duration=2000, mode="pid", record_every=100,
                              controller=Passive() if controller else None)
    finally:
        stop.set()
        timer.cancel()
    elapsed = time.monotonic() - start
    assert elapsed < 5, f"the run took {elapsed:.1f} s to stop"
    assert len([t for t in ticks if t > start + 0.1]) > 5, "another thread did not run during the run"
