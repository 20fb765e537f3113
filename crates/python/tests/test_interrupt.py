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


def _interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to oneself")
def test_sigint_stops_an_ensemble_and_the_study_resumes(tmp_path):
    study = dict(count=60, modes="passive,pid", duration=2.0, threads=1)
    out = tmp_path / "study"
    timer = _interrupt_after(0.3)
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            kangaroo.ensemble(out, **study)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 5
    # The complete rows are kept under the streamed name; no finished table was written.
    assert (out / ".runs.csv.partial").is_file() and not (out / "runs.csv").exists()
    kept = len((out / ".runs.csv.partial").read_text().splitlines()) - 1
    assert 0 < kept < 120
    done = kangaroo.ensemble(out, **study, resume=True)
    assert done["runs"] == 120 and done["resumed"] == kept and done["failed"] == 0
    fresh = kangaroo.ensemble(tmp_path / "fresh", **study)
    assert (out / "runs.csv").read_text() == (tmp_path / "fresh" / "runs.csv").read_text()


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to oneself")
def test_sigint_stops_a_frequency_response():
    timer = _interrupt_after(0.3)
    start = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            # 400 frequencies of three systems take far longer than the test allows.
            kangaroo.response(systems="passive,pid,fuzzy", points=400, f_min=0.1, f_max=25, threads=1)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 10
