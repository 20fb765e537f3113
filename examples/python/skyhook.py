"""The built-in `skyhook` mode written again in Python, and run beside it.

    python examples/python/skyhook.py

A skyhook damper (Karnopp, Crosby and Harwood, 1974) pulls the body towards an inertial "sky":
the upward body force it asks for is F = −c_sky v_body. The built-in mode (`--mode skyhook`,
`crates/control/src/hybrid_damper.rs`) takes c_sky and the velocity source from the model's
`[skyhook]` section, estimates v_body from the body accelerometer by a leaky integrator
(`skyhook.velocity = "integrated"`, cut-off `skyhook.cutoff_hz`) or reads it from a velocity
sensor (`"measured"`), and shares F between the three lines by their leverage
(`Model.allocation()`). `Skyhook` below does the same in a few lines of Python with the same
numbers in the same order, so the run is the built-in one to the last bit; `main` runs both on
a class C road and prints the largest difference.
"""

import math
import sys

import numpy as np

import kangaroo


class Skyhook:
    """The skyhook law of a model's `[skyhook]` section, as a Python controller.

    Every controller sample, `update` estimates the body velocity v (the leaky integrator
    v_k = exp(−2π f_c T_s) (v_{k−1} + T_s a_k) of the measured body acceleration a, or the
    measured body velocity), asks for the upward body force F = −c_sky v and returns the line
    tensions F · a_i [N] of `Model.allocation()["tension_per_newton"]` (foot, calf, thigh), which
    the muscles realise around their bias tension as in the built-in active modes.
    """

    def __init__(self, model: kangaroo.Model):
        resolved = model.resolved()
        sky = resolved["skyhook"]
        self.c_sky = sky["c_sky"]
        self.integrated = sky["velocity"] == "integrated"
        self.sample_period = resolved["control"]["sample_period"]
        # exp(−2π f_c T_s), written as the built-in mode writes it.
        self.decay = math.exp(-2.0 * math.pi * sky["cutoff_hz"] * self.sample_period)
        self.allocation = [float(a) for a in model.allocation()["tension_per_newton"]]
        self.v_body = 0.0

    def update(self, t, m):
        if self.integrated:
            self.v_body = self.decay * (self.v_body + self.sample_period * m["body_acc_mps2"])
            v_body = self.v_body
        else:
            v_body = m["body_vel_mps"]
        # The hybrid law at blend 1: −α c_sky v_body + (1 − α) c_ground v_wheel with α = 1.
        force = -1.0 * self.c_sky * v_body
        return [a * force for a in self.allocation]


def main(model=None, road: str = "iso8608:class=C", speed_kmh: float = 60.0, duration: float = 5.0, seed: int = 1):
    """Runs `Skyhook` and the built-in `skyhook` mode on one road; returns both results."""
    model = kangaroo.Model() if model is None else model
    run = dict(road=road, speed_kmh=speed_kmh, duration=duration, seed=seed)
    ours = kangaroo.simulate(model, controller=Skyhook(model), **run)
    built_in = kangaroo.simulate(model, mode="skyhook", **run)
    worst = max(float(np.max(np.abs(ours[c] - built_in[c]))) for c in kangaroo.CHANNELS)
    for name, r in (("python", ours), ("built-in", built_in)):
        m = r.metrics
        print(
            f"{name:9s} Wk-weighted body acceleration {m['body_acc_wk_rms_mps2']:.6f} m/s², "
            f"dynamic tyre load RMS {m['dynamic_tyre_load_rms_n']:.3f} N"
        )
    print(f"largest difference over every channel: {worst:.3g}")
    return ours, built_in


if __name__ == "__main__":
    main()
