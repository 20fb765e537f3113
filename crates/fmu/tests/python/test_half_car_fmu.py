"""A half car's FMU (`kangaroo --vehicle half-car fmu`) under FMPy: it validates, and fed the
road under each wheel it follows `kangaroo --vehicle half-car simulate` of that road; a force
command on one corner moves that corner.

Run by scripts/test-all.sh after the CLI and the FMU's shared library are built."""

import math

import numpy as np
import pytest

from test_fmu import relative, run

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

AMPLITUDE, FREQUENCY = 0.01, 1.5
ROAD = f"sine:amplitude={AMPLITUDE},frequency={FREQUENCY}"
DURATION = 2.0
STEP = 1e-3
SPEED_KMH = 36.0
ROADS = ["front_road_z_m", "front_road_vz_mps", "front_road_acc_mps2",
         "rear_road_z_m", "rear_road_vz_mps", "rear_road_acc_mps2"]

_made: dict = {}


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("half-car-fmu")


def export(tmp, fmi: str, *sets: str):
    key = (fmi, sets)
    if key not in _made:
        out = tmp / f"half-car{fmi}-{len(_made)}.fmu"
        run("--vehicle", "half-car", *sets, "fmu", "--out", str(out), "--fmi", fmi)
        _made[key] = out
    return _made[key]


def reference(tmp) -> np.ndarray:
    if "simulate" not in _made:
        out = tmp / "simulate"
        run("--vehicle", "half-car", "simulate", "--mode", "passive", "--road", ROAD,
            "--speed", str(SPEED_KMH), "--duration", str(DURATION), "--out", str(out))
        _made["simulate"] = np.genfromtxt(out / "trajectory.csv", delimiter=",", names=True)
    return _made["simulate"]


def wheel(t: np.ndarray) -> np.ndarray:
    """The sine road's displacement, velocity and acceleration at `t` (zero before 0, where the
    rear wheel stands on the level ground the road starts from). The rear's road starts the
    wheelbase's lead after the front's, on a communication point here: 1e-9 s of slack keeps
    the rounding of `t - lead` from holding that point's velocity at zero, as the run does."""
    w = 2.0 * math.pi * FREQUENCY
    on = t >= -1e-9
    return np.stack([
        np.where(on, AMPLITUDE * np.sin(w * t), 0.0),
        np.where(on, AMPLITUDE * w * np.cos(w * t), 0.0),
        np.where(on, -AMPLITUDE * w * w * np.sin(w * t), 0.0),
    ])


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_the_half_car_fmu_validates_and_names_both_wheels_and_every_actuator(work, fmi):
    fmu = str(export(work, fmi))
    problems = validate_fmu(fmu)
    print(f"validate_fmu, FMI {fmi}.0: {problems}")
    assert problems == []
    md = read_model_description(fmu)
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    assert inputs[:6] == ROADS
    assert inputs[6:] == [f"{a}_{m}_command_n" for a in ("front", "rear") for m in ("foot", "calf", "thigh")]
    outputs = {v.name for v in md.modelVariables if v.causality == "output"}
    assert {"pitch_deg", "seat_acc_z_mps2", "front_tyre_force_n", "rear_thigh_force_n"} <= outputs


@pytest.mark.parametrize("fmi", ["3", "2"])
def test_fed_each_wheels_road_it_follows_the_half_car_simulate_of_that_road(work, fmi):
    ref = reference(work)
    t = ref["t_s"]
    md = read_model_description(str(export(work, fmi)))
    wheelbase = next(v for v in md.modelVariables if v.name == "vehicle.wheelbase_m").start
    lead = float(wheelbase) / (SPEED_KMH / 3.6)
    signal = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in ROADS])
    signal["time"] = t
    for names, samples in ((ROADS[:3], wheel(t)), (ROADS[3:], wheel(t - lead))):
        for n, s in zip(names, samples):
            signal[n] = s
    assert np.abs(signal["front_road_z_m"] - ref["front_road_z_m"]).max() < 1e-9
    assert np.abs(signal["rear_road_z_m"] - ref["rear_road_z_m"]).max() < 1e-9
    channels = ["body_z_m", "pitch_deg", "seat_acc_z_mps2", "front_tyre_force_n", "rear_tyre_force_n"]
    r = simulate_fmu(str(export(work, fmi)), input=signal, stop_time=DURATION, step_size=STEP,
                     output_interval=STEP, output=channels)
    assert len(r) == len(ref)
    # FMPy records the outputs after a step before it sets the next point's inputs, so an
    # output fed through from a road input (the seat's acceleration, through the tyre's
    # damping) lags that input by a step; where the rear's road velocity jumps from 0, at its
    # start, that one point differs by the jump.
    smooth = np.abs(t - lead) > STEP / 2
    for name in channels:
        # The tyre forces about their static loads: the error over the dynamic part.
        got, want = r[name][smooth], ref[name][smooth]
        if name.endswith("tyre_force_n"):
            got, want = got - want[0], want - want[0]
        rel = relative(got, want)
        print(f"FMI {fmi}.0 {name}: max difference {rel:.3e} of the largest magnitude")
        assert rel < 1e-4, f"{name}: {rel:.3e}"


def test_a_force_command_on_the_rear_thigh_moves_the_rear_and_not_the_road(work):
    fmu = str(export(work, "3"))
    outputs = ["rear_thigh_force_n", "rear_deflection_m", "front_deflection_m", "pitch_deg"]
    still = simulate_fmu(fmu, stop_time=0.5, step_size=STEP, output_interval=STEP, output=outputs)
    pushed = simulate_fmu(fmu, start_values={"rear_thigh_command_n": 300.0}, stop_time=0.5,
                          step_size=STEP, output_interval=STEP, output=outputs)
    assert np.abs(still["pitch_deg"] - still["pitch_deg"][0]).max() < 1e-7, "at rest it stays put"
    force = pushed["rear_thigh_force_n"][-1]
    print(f"rear thigh: {force:.3f} N after 0.5 s of 300 N commanded")
    assert force > 0.0
    rear = abs(pushed["rear_deflection_m"][-1] - still["rear_deflection_m"][-1])
    front = abs(pushed["front_deflection_m"][-1] - still["front_deflection_m"][-1])
    print(f"deflection moved: rear {rear:.3e} m, front {front:.3e} m")
    assert rear > 1e-5 and rear > 2.0 * front


def test_a_strut_rear_exports_one_strut_command(work):
    fmu = str(export(work, "3", "--set", 'vehicle.rear.kind="conventional"'))
    md = read_model_description(fmu)
    commands = [v.name for v in md.modelVariables if v.name.endswith("_command_n")]
    assert commands[-1] == "rear_strut_command_n" and len(commands) == 4
