"""The cost of one step of `kangaroo.gym.LegEnv` from Python, CPU time per step:

- `env.step` through `gymnasium.make` (its wrappers: order enforcing, passive checker);
- `env.unwrapped.step`, the environment alone;
- the same at RK4 0.1 ms (ten integrator steps per controller sample, the paper's solver).

    python crates/python/bench/gym_step.py [steps]

A zero action (the bias tensions) over class-C road at 60 km/h, episodes of 10 s restarted
as they end; the best of three rounds. docs/performance.md quotes its output.
"""

import sys
import time

import gymnasium
import numpy as np

import kangaroo.gym


def per_step(step, reset, steps):
    best = float("inf")
    action = np.zeros(3, dtype=np.float32)
    for _ in range(3):
        reset()
        start = time.process_time()
        for _ in range(steps):
            _, _, term, trunc, _ = step(action)
            if term or trunc:
                reset()
        best = min(best, (time.process_time() - start) / steps)
    return best


def main(steps=20000):
    wrapped = gymnasium.make("kangaroo/Leg-v0")
    fine = kangaroo.gym.LegEnv(solver_step=1e-4)
    rows = [
        ("gymnasium.make(...).step, RK4 1 ms", wrapped.step, lambda: wrapped.reset(seed=1)),
        ("LegEnv.step, RK4 1 ms", wrapped.unwrapped.step, lambda: wrapped.unwrapped.reset(seed=1)),
        ("LegEnv.step, RK4 0.1 ms", fine.step, lambda: fine.reset(seed=1)),
    ]
    for name, step, reset in rows:
        print(f"{name:>36}: {per_step(step, reset, steps) * 1e6:6.1f} µs CPU per step")


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:]))
