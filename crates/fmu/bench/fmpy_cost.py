"""What `fmpy.simulate_fmu` costs per simulated second with the FMU of `kangaroo fmu`: the
passive leg on a 1 cm, 1.5 Hz sine road given as an input signal, 1 ms steps.

    python crates/fmu/bench/fmpy_cost.py leg.fmu 10
"""

import sys
import time

import numpy as np
from fmpy import simulate_fmu

fmu, duration = sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
t = np.arange(0.0, duration + 5e-4, 1e-3)
w = 2 * np.pi * 1.5
road = np.zeros(len(t), dtype=[(n, float) for n in ("time", "road_z_m", "road_vz_mps", "road_acc_mps2")])
road["time"], road["road_z_m"] = t, 0.01 * np.sin(w * t)
road["road_vz_mps"], road["road_acc_mps2"] = 0.01 * w * np.cos(w * t), -0.01 * w**2 * np.sin(w * t)
best = float("inf")
for _ in range(3):
    start = time.perf_counter()
    simulate_fmu(fmu, input=road, stop_time=duration, step_size=1e-3, output_interval=1e-3,
                 start_values={"actuation": 1}, output=["body_z_m", "body_acc_mps2"])
    best = min(best, time.perf_counter() - start)
print(f"simulate_fmu, {duration} s at 1 ms: {best:.3f} s wall (best of 3), {best / duration:.4f} s per simulated second")
