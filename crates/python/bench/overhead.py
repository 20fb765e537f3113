"""The cost of the Python path: a 10 s run through the CLI and through `kangaroo.simulate`,
and the cost per sample of a controller written in Python.

    python crates/python/bench/overhead.py path/to/kangaroo   # a release build of both

Prints best-of-N wall times; docs/performance.md quotes its output.
"""

import re
import subprocess
import sys
import tempfile
import time

import kangaroo

RUN = dict(road="iso8608:class=D", speed_kmh=60, duration=10.0, seed=1)
REPEAT = 7


def best_cpu(f, n=REPEAT):
    """Least CPU time of the process over n calls of f (less sensitive to other load than
    wall time; a run uses one thread)."""
    times = []
    for _ in range(n):
        t = time.process_time()
        f()
        times.append(time.process_time() - t)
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
        cli_runs = []
        for _ in range(REPEAT):
            t = time.perf_counter()
            p = subprocess.run(args, check=True, capture_output=True, text=True)
            total = time.perf_counter() - t
            # "simulated 10 s of `...` at 60 km/h in 0.412 s (...)": the integration's wall time.
            inner = float(re.search(r" in ([0-9.]+) s \(", p.stdout).group(1))
            cli_runs.append((total, inner))
    py_runs = []
    for _ in range(REPEAT):
        t = time.perf_counter()
        r = kangaroo.simulate(model, mode="pid", **RUN)
        py_runs.append((time.perf_counter() - t, r.summary["solver"]["wall_time_s"]))
    cli_s, cli_in = min(cli_runs)
    py_s, py_in = min(py_runs)
    print(f"10 s class-D run, pid, best of {REPEAT}: CLI process {cli_s:.3f} s (integration {cli_in:.3f} s, "
          f"the rest {cli_s - cli_in:.3f} s: start, model, CSV and JSON files); kangaroo.simulate {py_s:.3f} s "
          f"(integration {py_in:.3f} s, the rest {py_s - py_in:.3f} s: model checks, numpy arrays, summary dict)")
    # The baseline: a built-in mode whose commands are zero and realised by the muscles
    # (skyhook with both gains 0), the same physics as the Zero controller.
    zero_gains = kangaroo.Model().set("skyhook.c_sky", 0.0).set("skyhook.c_ground", 0.0)
    long = dict(RUN, duration=30.0, record_every=10)
    samples = round(long["duration"] / 1e-3)
    base = best_cpu(lambda: kangaroo.simulate(zero_gains, mode="skyhook", **long))
    for c in (Zero(), Damper()):
        t = best_cpu(lambda: kangaroo.simulate(zero_gains, controller=c, **long))
        print(f"Python controller {type(c).__name__}: {t:.3f} CPU-s against {base:.3f} CPU-s for the built-in "
              f"zero-gain skyhook over {samples} samples: {1e6 * (t - base) / samples:.2f} µs per sample")
        m = dict.fromkeys(kangaroo.MEASUREMENTS, 0.1)
        call = best_cpu(lambda: [c.update(k * 1e-3, dict(m)) for k in range(samples)])
        print(f"  the same {samples} calls made from Python: {1e6 * call / samples:.2f} µs per call")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "kangaroo")
