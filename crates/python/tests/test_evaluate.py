"""kangaroo.evaluate: many models' runs in lanes, each the run simulate makes; errors."""

import math

import numpy as np
import pytest

import kangaroo


def sweep():
    """Points of a design sweep (springs, dampers, mass, tyre) and one of another structure."""
    models = [
        kangaroo.Model()
        .set("solver.step", 0.001)
        .set("leg.calf.stiffness", 15000 + 4000 * k)
        .set("leg.thigh.damping", 300 + 150 * k)
        .set("leg.body.mass", 320 + 15 * k)
        .set("leg.tyre.damping", 100 * k)
        for k in range(5)
    ]
    models.append(kangaroo.Model().set("solver.step", 0.001).set("leg.stops.law", "impact"))
    return models


def test_every_run_is_the_run_simulate_makes():
    models = sweep()
    seeds, modes = [1, 2], ["passive", "pid"]
    ev = kangaroo.evaluate(models, road="iso8608:class=D", seeds=seeds, duration=0.5, modes=modes, threads=2)
    assert ev.shape == (6, 2, 2) and ev.modes == modes and ev.seeds == seeds and not ev.failed
    wk = ev["body_acc_wk_rms_mps2"]
    assert wk.shape == (6, 2, 2) and np.all(wk > 0)
    # The points differ, so their runs do.
    assert len(np.unique(wk[:, 0, 0])) == 6
    assert np.all(ev.rhs_evaluations > 0)
    for i, m in enumerate(models):
        for s, seed in enumerate(seeds):
            for k, mode in enumerate(modes):
                r = kangaroo.simulate(m, road="iso8608:class=D", speed_kmh=60, seed=seed, duration=0.5, mode=mode)
                checked = 0
                for name, v in r.summary["metrics"].items():
                    if not isinstance(v, float) or name not in ev:
                        continue
                    got = ev[name][i, s, k]
                    # summary.json rounds to 12 significant digits.
                    assert got == pytest.approx(v, rel=1e-11, abs=1e-300) or (math.isnan(v) and math.isnan(got)), (
                        name, i, seed, mode, got, v
                    )
                    checked += 1
                assert checked > 10


def test_failed_runs_are_listed_and_nan():
    # The leg thrown off the road by a bump it cannot take: the run fails, the others do not.
    models = [kangaroo.Model().set("solver.step", 0.001).set("leg.stops.law", "impact"), kangaroo.Model().set("solver.step", 0.001)]
    ev = kangaroo.evaluate(models, road="bump:height=0.6", duration=1.5, modes="passive")
    assert ev.shape == (2, 1, 1)
    failed = {f[0] for f in ev.failed}
    assert 0 in failed
    assert ev.seeds == [None] and ev.modes == ["passive"]
    for model, seed, mode, why in ev.failed:
        assert (seed, mode) == (0, 0) and why
        assert np.isnan(ev["body_acc_rms_mps2"][model, seed, mode])
        assert ev.rhs_evaluations[model, seed, mode] == 0
    if 1 not in failed:
        assert ev["body_acc_rms_mps2"][1, 0, 0] > 0
    # One road the leg takes: nothing fails.
    ev = kangaroo.evaluate(models, road="bump:height=0.05", duration=1.5, modes="passive")
    assert not ev.failed and np.all(ev["body_acc_rms_mps2"] > 0)


def test_to_pandas_has_a_row_per_run():
    pd = pytest.importorskip("pandas")
    ev = kangaroo.evaluate(sweep()[:2], seeds=[3, 4], duration=0.2, modes=["passive", "fuzzy"])
    df = ev.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 8
    assert list(df.columns[:3]) == ["model", "seed", "mode"]
    row = df[(df.model == 1) & (df.seed == 4) & (df["mode"] == "fuzzy")]
    assert row["body_acc_wk_rms_mps2"].item() == ev["body_acc_wk_rms_mps2"][1, 1, 1]
    assert list(ev) == ev.metrics and "stop_contact_s.theta1" in ev and "comfort_band" not in ev
    with pytest.raises(KeyError, match="no metric"):
        ev["body_acc"]


def test_a_road_runs_as_given_without_seeds_and_the_same_model_twice_is_warned():
    m = kangaroo.Model().set("solver.step", 0.001)
    ev = kangaroo.evaluate([m], road="iso8608:class=D,seed=3", duration=0.3)
    assert ev.seeds == [3]
    again = kangaroo.evaluate([m], road="iso8608:class=D", seeds=np.array([3]), duration=0.3)
    assert ev["body_acc_rms_mps2"][0, 0, 0] == again["body_acc_rms_mps2"][0, 0, 0]
    with pytest.warns(UserWarning, match=r"models\[0\] is in the list more than once"):
        kangaroo.evaluate([m, m], road="bump", duration=0.2)


@pytest.mark.parametrize(
    "kwargs, key",
    [
        (dict(models=[]), "models"),
        (dict(seeds=[]), "seeds"),
        (dict(seeds=[-1]), "seeds"),
        (dict(modes=[]), "modes"),
        (dict(modes="pdi"), "modes"),
        (dict(road="bump:height=0.05", seeds=[1, 2]), "seeds"),
        (dict(road="bump:height=0.05", seeds=[5]), "seeds"),
        (dict(road="iso8608:class=Z"), "road"),
        (dict(duration=-1.0), "duration"),
        (dict(speed_kmh=-10.0), "speed_kmh"),
        (dict(threads=-1), "threads"),
    ],
)
def test_bad_input_names_the_argument(kwargs, key):
    args = dict(models=[kangaroo.Model()], duration=0.1)
    args.update(kwargs)
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.evaluate(**args)
    assert e.value.key == key


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(models=[kangaroo.Model(), "leg.body.mass=300"]), r"models\[1\]"),
        (dict(models=kangaroo.Model()), "give a list"),
        (dict(seeds="12"), "the string"),
        (dict(seeds=[1.7]), "whole numbers"),
        (dict(modes=None), "modes is None"),
        (dict(allow_unstable="no"), "True or False"),
        (dict(threads=1.5), "integer"),
    ],
)
def test_wrong_types_are_refused(kwargs, match):
    args = dict(models=[kangaroo.Model()], duration=0.1)
    args.update(kwargs)
    with pytest.raises(TypeError, match=match):
        kangaroo.evaluate(**args)
