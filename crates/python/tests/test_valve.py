"""Valve-fed muscles (`pam.dynamics = "valve"`) from Python: the run and its compressed-air
metrics, absent metrics under the other levels (None in a Result, NaN in an Evaluation), and a
Python controller measuring the chambers' and the supply's pressures."""

import math

import numpy as np
import pytest

import kangaroo

# The metrics only valve-fed muscles have (kangaroo_analysis::ABSENT_WITHOUT_VALVES).
VALVE_METRICS = [
    "peak_mass_flow_kgps",
    "valve_saturated_fraction",
    "foot_valve_saturated_fraction",
    "calf_valve_saturated_fraction",
    "thigh_valve_saturated_fraction",
    "supply_pressure_min_pa",
]
AIR_METRICS = ["air_drawn_lps", "compressor_power_ideal_w", "compressor_power_w", "energy_per_km_wh"]
PRESSURES = ["foot_pam_pressure_pa", "calf_pam_pressure_pa", "thigh_pam_pressure_pa"]
SUPPLY_PA = 8e5  # pam.supply.pressure of the paper model
RUN = dict(road="iso8608:class=D", speed_kmh=60, duration=2.0, seed=1)


def model(dynamics: str) -> kangaroo.Model:
    return kangaroo.Model().set("pam.dynamics", dynamics)


def test_a_valve_model_runs_with_its_air_metrics():
    r = kangaroo.simulate(model("valve"), mode="pid", **RUN)
    assert r.summary["model"]["pam"]["dynamics"] == "valve"
    m = r.metrics
    print({k: m[k] for k in AIR_METRICS + VALVE_METRICS})
    for name in AIR_METRICS + VALVE_METRICS:
        assert isinstance(m[name], float) and math.isfinite(m[name]), name
    assert m["air_drawn_lps"] > 1.0, "the PID draws more than the compressor delivers"
    assert m["compressor_power_w"] == pytest.approx(m["compressor_power_ideal_w"] / 0.58, rel=1e-9)
    assert 0.0 < m["valve_saturated_fraction"] <= 1.0
    assert m["valve_saturated_fraction"] == max(m[f"{line}_valve_saturated_fraction"] for line in ("foot", "calf", "thigh"))
    # The reservoir sags below its set pressure, and the metric is the recorded channel's least.
    supply = r["supply_pressure_bar"] * 1e5
    assert supply[0] == pytest.approx(SUPPLY_PA, rel=1e-12)
    assert m["supply_pressure_min_pa"] < SUPPLY_PA - 1e4
    assert m["supply_pressure_min_pa"] == pytest.approx(supply.min(), rel=1e-11)


def test_valve_metrics_are_none_in_a_result_and_nan_in_an_evaluation_under_lag():
    """Absent is None where a metric is a Python number (Result.metrics, as summary.json's
    null) and NaN where it is an element of a float array (Evaluation, as runs.csv's empty
    cell); under valve both hold the same numbers."""
    runs = {d: kangaroo.simulate(model(d), mode="pid", **RUN) for d in ("lag", "valve")}
    ev = kangaroo.evaluate(
        [model("lag"), model("valve")], road=RUN["road"], seeds=[RUN["seed"]], speed_kmh=RUN["speed_kmh"],
        duration=RUN["duration"], modes="pid",
    )
    assert ev.failed == []
    for name in VALVE_METRICS:
        assert name in runs["lag"].metrics, name
        assert runs["lag"].metrics[name] is None, name
        assert runs["lag"].summary["metrics"][name] is None, name
        assert np.isnan(ev[name][0, 0, 0]), name
        assert ev[name][1, 0, 0] == pytest.approx(runs["valve"].metrics[name], rel=1e-11), name
    for name in AIR_METRICS:
        for i, d in enumerate(("lag", "valve")):
            assert ev[name][i, 0, 0] == pytest.approx(runs[d].metrics[name], rel=1e-11), (name, d)
    assert runs["valve"].metrics["air_drawn_lps"] != runs["lag"].metrics["air_drawn_lps"]


class Step:
    """Holds no command, then a foot-line pull from `t_step` on; keeps what it measured."""

    def __init__(self, t_step=0.1, force=300.0):
        self.t_step, self.force, self.seen = t_step, force, []

    def update(self, t, m):
        self.seen.append(dict(m))
        return [self.force if t >= self.t_step - 1e-9 else 0.0, 0.0, 0.0]


def stepped(dynamics: str):
    c = Step()
    r = kangaroo.simulate(model(dynamics), road="flat", duration=0.4, controller=c)
    seen = {k: np.array([m[k] for m in c.seen]) for k in kangaroo.MEASUREMENTS}
    return r, seen


def test_the_controller_measures_the_pressures_that_are_recorded():
    assert set(PRESSURES + ["supply_pressure_pa"]) <= set(kangaroo.MEASUREMENTS)
    for dynamics in ("ideal", "lag", "valve"):
        r, seen = stepped(dynamics)
        n = len(seen["supply_pressure_pa"])
        for name in PRESSURES:
            channel = r[name.removesuffix("_pa") + "_bar"][:n] * 1e5
            np.testing.assert_allclose(seen[name], channel, rtol=1e-12, err_msg=f"{dynamics} {name}")
        np.testing.assert_allclose(seen["supply_pressure_pa"], r["supply_pressure_bar"][:n] * 1e5, rtol=1e-12)
        # Before the step every muscle is at the bias pressure.
        np.testing.assert_allclose(seen["foot_pam_pressure_pa"][:100], 3e5, rtol=1e-12, err_msg=dynamics)


def test_under_valve_the_chamber_follows_a_set_point_step_with_a_lag():
    """The command stepped at sample 100 is held from there: with ideal pressures the next
    sample's pressure has made the whole change, the chamber on its valve only part of it,
    and it has caught up 50 ms later."""
    k = 100
    _, ideal = stepped("ideal")
    _, valve = stepped("valve")
    rise = lambda p, j: p[k + j] - p[k]  # noqa: E731
    p_ideal, p_valve = ideal["foot_pam_pressure_pa"], valve["foot_pam_pressure_pa"]
    bars = lambda p: [round(float(rise(p, j)) / 1e5, 4) for j in (1, 2, 5, 50)]  # noqa: E731
    print(f"foot pressure rise after 1, 2, 5, 50 ms [bar]: ideal {bars(p_ideal)}, valve {bars(p_valve)}")
    assert rise(p_ideal, 50) > 0.5e5, "a 300 N pull is about a bar more"
    assert rise(p_ideal, 1) > 0.9 * rise(p_ideal, 50), "ideal: the step is there at once"
    assert rise(p_valve, 1) < 0.25 * rise(p_ideal, 1), "valve: the chamber has not filled in one sample"
    assert rise(p_valve, 1) > 0.0, "the valve opens at once"
    assert rise(p_valve, 50) == pytest.approx(rise(p_ideal, 50), rel=0.1), "and the loop reaches the set-point"
    # One step's air is a small draw on the reservoir: it dips and the compressor holds it.
    supply = valve["supply_pressure_pa"]
    assert supply[:k].min() == SUPPLY_PA
    assert SUPPLY_PA - 0.05e5 < supply.min() < SUPPLY_PA


class BangBang:
    """All three lines pulled and released in turn at `hz`, by `force`: a demand for air."""

    def __init__(self, force, hz):
        self.force, self.hz, self.supply = force, hz, []

    def update(self, t, m):
        self.supply.append(m["supply_pressure_pa"])
        f = self.force if int(2 * self.hz * t + 1e-9) % 2 == 0 else -self.force
        return [f, f, f]


@pytest.mark.parametrize("dynamics", ["valve", "lag"])
def test_the_supply_sags_when_the_demand_is_high(dynamics):
    """Under valve the muscles draw on the reservoir, which the compressor (1 l/s) refills: at
    rest it holds, a demand above the delivery makes it sag, the deeper the higher the demand.
    Under lag the supply is its set pressure, whatever the demand."""
    least = {}
    for force, hz in [(0.0, 1.0), (2000.0, 2.0), (2000.0, 10.0)]:
        c = BangBang(force, hz)
        r = kangaroo.simulate(model(dynamics), road="flat", duration=2.0, controller=c)
        supply = np.array(c.supply)
        least[hz if force else 0] = supply.min()
        print(f"{dynamics}, {force} N at {hz} Hz: air {r.metrics['air_drawn_lps']:.3f} l/s, "
              f"supply from {supply[0]:.0f} to {supply.min():.0f} Pa")
        if dynamics == "lag":
            assert np.all(supply == SUPPLY_PA)
        elif force:
            assert r.metrics["air_drawn_lps"] > 1.0
            recorded = r["supply_pressure_bar"].min() * 1e5
            assert r.metrics["supply_pressure_min_pa"] == pytest.approx(recorded, rel=1e-11)
    if dynamics == "valve":
        assert least[0] == pytest.approx(SUPPLY_PA, abs=1.0), "at rest the supply holds"
        assert least[10] < least[2] < SUPPLY_PA - 0.2e5, least
        assert least[10] < 0.8 * SUPPLY_PA, least
