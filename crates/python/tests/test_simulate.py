"""kangaroo.simulate: numpy channels by name, the summary, errors, pandas."""

import numpy as np
import pytest

import kangaroo


def test_channels_time_and_summary():
    r = kangaroo.simulate(road="sine:amplitude=0.01,frequency=1.5", duration=0.5, mode="fuzzy")
    assert r.channels == kangaroo.CHANNELS
    assert len(r) == 501 and r["body_acc_mps2"].shape == (501,)
    np.testing.assert_allclose(r.t, np.arange(501) * 1e-3, atol=1e-12)
    s = r.summary
    assert s["mode"] == "fuzzy" and s["scenario"]["duration"] == 0.5
    acc = r["body_acc_mps2"]
    assert s["channels"]["body_acc_mps2"]["max"] == float(f"{acc.max():.11e}")  # summary.json rounds to 12 digits
    assert s["channels"]["body_acc_mps2"]["rms"] == pytest.approx(np.sqrt(np.mean(acc**2)), rel=1e-11)
    assert r.channel_stats is s["channels"]
    assert r.channel_stats["body_acc_mps2"]["rms"] == s["channels"]["body_acc_mps2"]["rms"]
    assert {"provenance", "model", "equilibrium", "events", "solver"} <= s.keys()


def test_metrics_are_the_run_metrics_of_the_summary():
    r = kangaroo.simulate(road="sine:amplitude=0.01,frequency=1.5", duration=1.0, mode="pid")
    m = r.metrics
    assert m is r.summary["metrics"]
    assert {"body_acc_wk_rms_mps2", "comfort_band", "dynamic_tyre_load_rms_n", "suspension_deflection_rms_m"} <= m.keys()
    assert m["body_acc_wk_rms_mps2"] > 0 and isinstance(m["comfort_band"], str)
    # Channel names are not metric names: the statistics are channel_stats.
    assert "body_acc_mps2" not in m and "body_acc_mps2" in r.channel_stats


def test_to_pandas_indexes_by_time():
    pd = pytest.importorskip("pandas")
    df = kangaroo.simulate(duration=0.1).to_pandas()
    assert isinstance(df, pd.DataFrame) and df.index.name == "t_s"
    assert list(df.columns) == kangaroo.CHANNELS[1:] and len(df) == 101


def test_an_unknown_channel_suggests_the_nearest():
    r = kangaroo.simulate(duration=0.01)
    with pytest.raises(KeyError, match="did you mean `body_acc_mps2`"):
        r["body_acc"]


@pytest.mark.parametrize(
    "kwargs, key",
    [
        (dict(mode="pdi"), "mode"),
        (dict(road="iso8608:class=Z"), "road"),
        (dict(road="flat", seed=3), "seed"),
        (dict(speed_kmh=-1), "speed_kmh"),
        (dict(duration=0), "duration"),
        (dict(record_every=0), "record_every"),
        (dict(duration=0.01, record_every=11), "record_every"),
    ],
)
def test_bad_input_is_a_model_error_naming_the_argument(kwargs, key):
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.simulate(**kwargs)
    assert e.value.key == key, str(e.value)
    assert e.value.allowed
    # The Python argument, never the command-line flag, in the message and attributes.
    assert f"`{key}`" in str(e.value) or str(e.value).startswith(key), str(e.value)
    assert "--" not in str(e.value) and "--" not in e.value.allowed, str(e.value)


def test_an_unstable_start_is_refused_unless_allowed():
    m = kangaroo.Model().set("variant.metatarsal", "revolute")
    with pytest.raises(kangaroo.ModelError, match="allow"):
        kangaroo.simulate(m, duration=0.01)


def test_a_diverging_run_is_a_run_error_with_its_time():
    m = kangaroo.Model().set("variant.body", "free").set("variant.metatarsal", "revolute").set("leg.stops.stiffness", 0)
    with pytest.raises(kangaroo.RunError) as e:
        kangaroo.simulate(m, duration=5, allow_unstable=True)
    assert isinstance(e.value, RuntimeError) and 0 < e.value.t < 5


def test_road_profile_arrays():
    p = kangaroo.road("iso8608:class=C", speed_kmh=60, duration=2, seed=1, dt=1e-3)
    assert list(p) == ["t_s", "x_m", "z_m", "vz_mps", "az_mps2"]
    assert p["z_m"].shape == (2001,)
    np.testing.assert_allclose(p["x_m"], p["t_s"] * 60 / 3.6)
    assert 1e-4 < np.std(p["z_m"]) < 0.1
    other = kangaroo.road("iso8608:class=C", speed_kmh=60, duration=2, seed=2)
    assert not np.array_equal(p["z_m"], other["z_m"])
    with pytest.raises(kangaroo.ModelError):
        kangaroo.road("flat", dt=-1)
