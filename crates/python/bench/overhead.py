"""The cost of the Python path: a 10 s run through the CLI and through `kangaroo.simulate`,
and the cost per sample of a controller written in Python.

    python crates/python/bench/overhead.py path/to/kangaroo   # a release build of both

Prints best-of-N wall times; docs/performance.md quotes its output.
"""

import subprocess
import sys
import tempfile
import time

import kangaroo

RUN = dict(road="iso8608:class=D", speed_kmh=60, duration=10.0, seed=1)
REPEAT = 5


def best(f, n=REPEAT):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


class Zero:
    """The cheapest controller: the Python call itself."""

    def update(self, t, m):
        return [0.0, 0.0, 0.0]


class Damper:
    """A ten-line idea: each line pulls against the body velocity."""

    def __init__(self, gain=2000.0):
        self.gain = gain

    def update(self, t, m):
        f = -self.gain * m["body_vel_mps"]
        return [0.0, f, 0.5 * f]


def main(cli):
    model = kangaroo.Model()
    with tempfile.TemporaryDirectory() as d:
        args = [cli, "simulate", "--road", RUN["road"], "--speed", "60", "--duration", "10", "--seed", "1",
                "--mode", "pid", "--out", d]
        cli_s = best(lambda: subprocess.run(args, check=True, capture_output=True))
    py_s = best(lambda: kangaroo.simulate(model, mode="pid", **RUN))
    inner = kangaroo.simulate(model, mode="pid", **RUN).summary["solver"]["wall_time_s"]
    print(f"10 s class-D run, pid: CLI process {cli_s:.3f} s, kangaroo.simulate {py_s:.3f} s "
          f"(integration {inner:.3f} s): Python path {py_s - cli_s:+.3f} s, {100 * (py_s / cli_s - 1):+.1f} %")
    samples = round(RUN["duration"] / 1e-3)
    bias = best(lambda: kangaroo.simulate(model, mode="bias", **RUN))
    for c in (Zero(), Damper()):
        t = best(lambda: kangaroo.simulate(model, controller=c, **RUN))
        print(f"Python controller {type(c).__name__}: {t:.3f} s against {bias:.3f} s in bias mode: "
              f"{1e6 * (t - bias) / samples:.2f} µs per sample ({samples} samples)")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "kangaroo")
