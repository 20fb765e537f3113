"""The half car from Python: Model.half_car(), and simulate of it, the run of
`kangaroo --vehicle half-car simulate`; evaluate and ensemble of it."""

import csv
import json
import pickle

import numpy as np
import pytest

import kangaroo
from conftest import run_cli


def test_the_half_car_model_stays_a_half_car():
    m = kangaroo.Model.half_car()
    assert m.is_vehicle and not kangaroo.Model().is_vehicle
    assert "half_car" in repr(m)
    m.set("vehicle.body_mass", 950.0)
    assert m.is_vehicle
    back = pickle.loads(pickle.dumps(m))
    assert back == m and back.is_vehicle
    # A quarter model that names a vehicle key becomes one too.
    assert kangaroo.Model().set("vehicle.body_mass", 950.0).is_vehicle


def test_simulate_of_a_half_car_is_the_command_line_run(cli, tmp_path):
    args = dict(road="iso8608:class=C,band=paper", seed=3, speed_kmh=60, duration=0.5)
    r = kangaroo.simulate(kangaroo.Model.half_car(), record_every=5, seat=(-0.4, 0.3), **args)
    run_cli(cli, "--vehicle", "half-car", "simulate", "--road", args["road"], "--seed", "3",
            "--speed", "60", "--duration", "0.5", "--record-every", "5", "--seat-x", "-0.4",
            "--out", str(tmp_path))
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert r.metrics == summary["metrics"]
    assert r.summary["seat"] == {"x_m": -0.4, "z_m": 0.3}
    with open(tmp_path / "trajectory.csv") as f:
        rows = list(csv.reader(f))
    assert r.channels == rows[0]
    assert len(r) == len(rows) - 1 == 101
    for j, name in enumerate(rows[0]):
        column = np.array([float(row[j]) for row in rows[1:]])
        np.testing.assert_allclose(r[name], column, rtol=1e-11, atol=1e-15, err_msg=name)
    assert r.channel_stats["pitch_deg"]["rms"] > 0


@pytest.mark.parametrize(
    "kwargs, key",
    [
        (dict(mode="mpc"), "mode"),
        (dict(mode="nonsense"), "mode"),
        (dict(controller=object()), "controller"),
        (dict(seat=(9.0, 0.3)), "seat"),
        (dict(seat=(0.1,)), "seat"),
    ],
)
def test_what_a_half_car_does_not_take_is_refused(kwargs, key):
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.simulate(kangaroo.Model.half_car(), duration=0.1, **kwargs)
    assert e.value.key == key, str(e.value)


def test_a_seat_is_refused_for_the_quarter_leg():
    with pytest.raises(kangaroo.ModelError, match="seat"):
        kangaroo.simulate(kangaroo.Model(), duration=0.1, seat=(0.2, 0.3))


def test_a_folding_half_car_is_refused_unless_allowed_and_then_warned_of():
    folding = kangaroo.Model.half_car().set("vehicle.front.wheel", "free_x")
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.simulate(folding, duration=0.1)
    assert e.value.key == "allow_unstable" and "not stable" in str(e.value)
    r = kangaroo.simulate(folding, duration=0.1, allow_unstable=True)
    assert any("not stable" in w for w in r.summary["warnings"])
    # The mode's case does not matter, and a numpy seat is a seat.
    r = kangaroo.simulate(kangaroo.Model.half_car(), duration=0.1, mode="PASSIVE",
                          seat=np.array([0.1, 0.2]))
    assert r.summary["seat"] == {"x_m": 0.1, "z_m": 0.2} and r.summary["warnings"] == []


def test_what_is_the_quarter_legs_refuses_a_half_car_by_name(tmp_path):
    m = kangaroo.Model.half_car()
    for method in (m.modes, m.resolved):
        with pytest.raises(kangaroo.ModelError, match="kangaroo --vehicle half-car"):
            method()


def test_a_half_car_runs_under_its_regulator_with_the_wheelbase_preview():
    m = kangaroo.Model.half_car().set("solver.step", 0.001)
    road = "iso8608:class=C,fade=0.5"
    runs = {mode: kangaroo.simulate(m, road=road, seed=2, speed_kmh=60, duration=3, mode=mode)
            for mode in ("passive", "lqr", "preview-lqr")}
    assert runs["preview-lqr"].summary["mode"] == "preview-lqr"
    assert runs["lqr"].channels[-3:] == ["rear_foot_force_n", "rear_calf_force_n", "rear_thigh_force_n"]
    assert "front_foot_force_n" not in runs["passive"].channels
    assert np.abs(runs["lqr"]["front_thigh_force_n"]).max() > 0
    metric = lambda mode, k: runs[mode].metrics[k]
    assert "actuator_force_rms_n" not in runs["passive"].metrics
    assert metric("lqr", "actuator_force_rms_n") > 0
    assert metric("lqr", "seat_acc_wk_rms_mps2") < metric("passive", "seat_acc_wk_rms_mps2")
    assert metric("preview-lqr", "rear_dynamic_tyre_load_rms_n") < metric("lqr", "rear_dynamic_tyre_load_rms_n")


def test_vehicle_response_is_the_command_lines(cli, tmp_path):
    r = kangaroo.vehicle_response(speed_kmh=60, freqs=[0.5, 1.0, 3.205], seat=(0.1, 0.3))
    run_cli(cli, "--vehicle", "half-car", "response", "--speed", "60", "--freqs", "0.5,1,3.205",
            "--seat-x", "0.1", "--out", str(tmp_path))
    with open(tmp_path / "vehicle_response.csv") as f:
        rows = list(csv.reader(f))
    assert list(r) == rows[0]
    for j, name in enumerate(rows[0]):
        column = np.array([float(row[j]) for row in rows[1:]])
        np.testing.assert_allclose(r[name], column, rtol=1e-10, err_msg=name)
    # The log-spaced grid, and its ends.
    g = kangaroo.vehicle_response(f_min=0.5, f_max=5, points=np.int64(3))
    np.testing.assert_allclose(g["f_hz"], [0.5, 5 ** 0.5 * 0.5 ** 0.5, 5])
    for kwargs, key in [
        (dict(model=kangaroo.Model()), "model"),
        (dict(model=kangaroo.Model.half_car().set("vehicle.front.wheel", "free_x")), "model"),
        (dict(seat=(9.0, 0.0)), "seat"),
        (dict(speed_kmh=0), "speed_kmh"),
        (dict(freqs=[1.0, -2.0]), "freqs"),
        (dict(freqs=[]), "freqs"),
        (dict(freqs=[1e5]), "freqs"),
        (dict(freqs=[1.0], f_min=0.5), "f_min"),
        (dict(points=0), "points"),
        (dict(points=10**12), "points"),
        (dict(f_max=1e9), "f_max"),
    ]:
        with pytest.raises(kangaroo.ModelError) as e:
            kangaroo.vehicle_response(**kwargs)
        assert e.value.key == key, str(e.value)
    # A wrong type names its argument.
    for kwargs, name in [(dict(freqs=2.0), "freqs"), (dict(seat=1.0), "seat")]:
        with pytest.raises(TypeError, match=name):
            kangaroo.vehicle_response(**kwargs)


def test_evaluate_of_a_half_car_is_simulate_of_it():
    m = kangaroo.Model.half_car().set("solver.step", 0.001)
    road = "iso8608:class=C"
    ev = kangaroo.evaluate([m], road=road, seeds=[1, 2], speed_kmh=60, duration=1,
                           modes="passive,lqr,pid")
    assert not ev.failed
    for j, seed in enumerate((1, 2)):
        for k, mode in enumerate(("passive", "lqr", "pid")):
            run = kangaroo.simulate(m, road=road, seed=seed, speed_kmh=60, duration=1, mode=mode)
            for name in ("seat_vibration_total_mps2", "pitch_acc_we_rms_radps2",
                         "rear_dynamic_tyre_load_rms_n"):
                assert ev[name][0, j, k] == run.metrics[name], (seed, mode, name)
            if mode == "passive":
                assert ev["actuator_power_mean_w"][0, j, k] == 0
            else:
                assert ev["actuator_power_mean_w"][0, j, k] == run.metrics["actuator_power_mean_w"]
    with pytest.raises(kangaroo.ModelError, match="mode a half car runs"):
        kangaroo.evaluate([m], road=road, seeds=[1], duration=0.1, modes="mpc")


def test_python_ensemble_of_a_half_car_is_the_cli_study(cli, tmp_path):
    flags = ["--count", "2", "--modes", "passive,lqr", "--duration", "0.5", "--speed", "60"]
    run_cli(cli, "--vehicle", "half-car", "ensemble", *flags, "--quiet", "--out", str(tmp_path / "cli"))
    done = kangaroo.ensemble(tmp_path / "py", model=kangaroo.Model.half_car(), count=2,
                             modes="passive,lqr", duration=0.5, speed_kmh=60, threads=2)
    assert done["runs"] == 4 and done["failed"] == 0
    rows = (tmp_path / "py" / "runs.csv").read_text()
    assert rows == (tmp_path / "cli" / "runs.csv").read_text()
    header = rows.splitlines()[0].split(",")
    assert "seat_vibration_total_mps2" in header and "suspension_deflection_rms_m" not in header
