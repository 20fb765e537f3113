"""Passive, fuzzy and PID on one road: body acceleration over time and its RMS per mode.

    python examples/python/compare_modes.py [figure.png]

Runs the paper's model on an ISO 8608 class D road at 60 km/h for 5 s in each mode, prints
the RMS body acceleration and saves a matplotlib figure (default compare_modes.png).
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import kangaroo  # noqa: E402


def main(path: str = "compare_modes.png", duration: float = 5.0) -> dict:
    model = kangaroo.Model()
    rms = {}
    fig, ax = plt.subplots(figsize=(8, 4))
    for mode in ("passive", "fuzzy", "pid"):
        r = kangaroo.simulate(model, road="iso8608:class=D", speed_kmh=60, duration=duration, mode=mode, seed=1)
        rms[mode] = r.channel_stats["body_acc_mps2"]["rms"]
        ax.plot(r.t, r["body_acc_mps2"], lw=0.8, label=f"{mode} (RMS {rms[mode]:.3f} m/s²)")
        print(f"{mode:8s} body acceleration RMS {rms[mode]:.4f} m/s²")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("body acceleration [m/s²]")
    ax.set_title("ISO 8608 class D, 60 km/h, seed 1")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")
    return rms


if __name__ == "__main__":
    main(*sys.argv[1:2])
