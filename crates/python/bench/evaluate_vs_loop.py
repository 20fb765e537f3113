"""Many models from Python: `kangaroo.evaluate` (a design study's batch: in parallel and in
lanes, the road tables shared) against a loop of `kangaroo.simulate`, on the same runs.

    python crates/python/bench/evaluate_vs_loop.py   # a release build of the package

16 models (the calf spring swept) × 4 class-C seeds × 10 s passive at RK4 1 ms, twice;
prints CPU and wall seconds. docs/performance.md quotes its output.
"""

import resource
import time

import kangaroo


def cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def timed(what, job):
    c, w = cpu(), time.time()
    job()
    print(f"{what}: {cpu() - c:.2f} CPU-s, {time.time() - w:.2f} s wall")


models = [
    kangaroo.Model().set("solver.step", 0.001).set("leg.calf.stiffness", 10000 + 2000 * k)
    for k in range(16)
]
seeds = [1, 2, 3, 4]


def loop():
    for m in models:
        for s in seeds:
            kangaroo.simulate(
                m, road="iso8608:class=C", speed_kmh=60, duration=10, seed=s, record_every=1000
            )


for _ in range(2):
    timed("loop of simulate", loop)
    for threads in (1, 2):
        timed(
            f"evaluate, {threads} thread(s)",
            lambda: kangaroo.evaluate(
                models, road="iso8608:class=C", seeds=seeds, duration=10, threads=threads
            ),
        )
