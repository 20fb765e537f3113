"""kangaroo.Model: the same keys, validation and messages as `--set` and `--model`."""

import json
import pickle

import numpy as np
import pytest

import kangaroo
from conftest import run_cli


def test_default_is_the_paper_model_as_the_cli_prints_it(cli):
    ours = kangaroo.Model().resolved()
    theirs = json.loads(run_cli(cli, "model", "--resolved", "--format", "json").stdout)
    assert ours.keys() == theirs.keys()
    assert ours["leg"] == theirs["leg"]
    np.testing.assert_allclose(ours["equilibrium"]["tyre_deflection_m"], theirs["equilibrium"]["tyre_deflection_m"], rtol=1e-11)


def test_set_changes_the_key_and_chains():
    m = kangaroo.Model().set("leg.tyre.stiffness", 2.5e5).set("solver.method", "rk4")
    assert m.resolved()["leg"]["tyre"]["stiffness"] == 2.5e5
    assert m.sets == ["leg.tyre.stiffness=250000.0", 'solver.method="rk4"']
    assert m != kangaroo.Model()


def test_a_misspelt_key_suggests_the_nearest_and_leaves_the_model_unchanged():
    m = kangaroo.Model()
    with pytest.raises(kangaroo.ModelError) as e:
        m.set("leg.tyre.stifness", 1.0)
    assert isinstance(e.value, ValueError)
    assert e.value.key == "leg.tyre.stifness"
    assert e.value.suggestion == "leg.tyre.stiffness"
    assert "did you mean `leg.tyre.stiffness`" in str(e.value)
    assert m.sets == []


def test_a_bad_value_names_key_value_and_what_is_allowed():
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.Model().set("leg.tyre.stiffness", -1)
    assert (e.value.key, e.value.value) == ("leg.tyre.stiffness", "-1")
    assert "N/m" in e.value.allowed


def test_an_unsupported_python_value_is_a_model_error():
    with pytest.raises(kangaroo.ModelError, match="a bool, int, float, str"):
        kangaroo.Model().set("leg.tyre.stiffness", {"a": 1})


def test_from_file_reads_a_partial_model_and_round_trips(tmp_path):
    p = tmp_path / "leg.toml"
    p.write_text("[leg.tyre]\nstiffness = 300000.0\n")
    m = kangaroo.Model.from_file(p)
    assert m.resolved()["leg"]["tyre"]["stiffness"] == 3e5
    full = tmp_path / "full.toml"
    full.write_text(m.to_toml())
    assert kangaroo.Model.from_file(full) == m
    with pytest.raises(FileNotFoundError):
        kangaroo.Model.from_file(tmp_path / "missing.toml")


def test_from_file_reads_a_json_model_file(tmp_path):
    p = tmp_path / "leg.json"
    p.write_text(json.dumps({"leg": {"tyre": {"stiffness": 300000.0}}}))
    assert kangaroo.Model.from_file(p).resolved()["leg"]["tyre"]["stiffness"] == 3e5


def test_from_toml_is_an_alias_of_from_file(tmp_path):
    p = tmp_path / "leg.toml"
    p.write_text("[leg.tyre]\nstiffness = 300000.0\n")
    assert kangaroo.Model.from_toml(p) == kangaroo.Model.from_file(p)
    assert "from_file" in kangaroo.Model.from_toml.__doc__
    with pytest.raises(FileNotFoundError):
        kangaroo.Model.from_toml(tmp_path / "missing.toml")


def test_modes_match_the_cli(cli):
    ours = kangaroo.Model().modes()
    theirs = json.loads(run_cli(cli, "modes", "--json").stdout)[0]["modes"]
    np.testing.assert_allclose(ours["frequency_hz"], [m["frequency_hz"] for m in theirs["modes"]], rtol=1e-12)
    np.testing.assert_allclose(ours["damping_ratio"], [m["damping_ratio"] for m in theirs["modes"]], rtol=1e-12)
    assert ours["shapes"].shape == (len(theirs["modes"]), len(theirs["coords"]))
    assert ours["eigenvalues"].dtype == np.complex128 and ours["stable"] == theirs["stable"]
    assert np.all(ours["eigenvalues"].real < 0)


def test_a_model_pickles():
    m = kangaroo.Model().set("leg.tyre.stiffness", 2.5e5)
    assert pickle.loads(pickle.dumps(m)) == m


def test_set_while_another_thread_simulates_the_model_leaves_that_run_as_it_started():
    import threading

    started, go_on = threading.Event(), threading.Event()

    class Waits:
        """A controller that holds the run at its first sample until told to go on."""

        def update(self, t, measurements):
            started.set()
            go_on.wait(timeout=30)
            return [0.0, 0.0, 0.0]

    m = kangaroo.Model()
    done = {}
    worker = threading.Thread(target=lambda: done.setdefault("r", kangaroo.simulate(m, duration=0.05, controller=Waits())))
    worker.start()
    try:
        assert started.wait(timeout=30)
        m.set("leg.tyre.stiffness", 2.5e5)  # while the run holds the model
    finally:
        go_on.set()
        worker.join(timeout=60)
    assert m.resolved()["leg"]["tyre"]["stiffness"] == 2.5e5
    assert done["r"].summary["model"]["leg"]["tyre"]["stiffness"] == kangaroo.Model().resolved()["leg"]["tyre"]["stiffness"]


def test_allocation_shares_an_upward_body_force_by_leverage():
    a = kangaroo.Model().allocation()
    assert a["lines"] == ["foot", "calf", "thigh"]
    g, t = a["leverage"], a["tension_per_newton"]
    assert g.shape == t.shape == (3,)
    # The paper's leg: more foot tension lifts the body, more calf or thigh tension lowers it.
    assert g[0] > 0 and g[1] < 0 and g[2] < 0
    # One newton of upward body force, as tensions, pulls the body up by one newton ...
    np.testing.assert_allclose(g @ t, 1.0, rtol=1e-12)
    # ... by the least tensions that do: t = g / |g|², each line in proportion to its leverage.
    np.testing.assert_allclose(t, g / (g @ g), rtol=1e-15)
    assert np.all(np.sign(t) == np.sign(g))


def test_allocation_follows_the_model_geometry():
    paper = kangaroo.Model().allocation()["leverage"]
    # The thigh line ends at the front end of the body rod: a longer rod changes its leverage.
    longer = kangaroo.Model().set("leg.body.length", 0.3).allocation()["leverage"]
    assert longer[2] != paper[2] and np.all(np.isfinite(longer))


def test_allocation_is_the_one_the_skyhook_mode_uses():
    model = kangaroo.Model().set("skyhook.velocity", "measured")
    t = model.allocation()["tension_per_newton"]
    c_sky = model.resolved()["skyhook"]["c_sky"]
    r = kangaroo.simulate(model, road="bump", duration=1.0, mode="skyhook")
    # The command held after each sample is F · t with F = −c_sky v_body at that sample.
    force = -1.0 * c_sky * r["body_vel_mps"][:-1]
    assert np.abs(force).max() > 10.0
    for i, line in enumerate(model.allocation()["lines"]):
        np.testing.assert_array_equal(r[f"{line}_pam_command_n"][1:], t[i] * force, err_msg=line)


class Constant:
    """Commands the same line tensions at every sample."""

    def __init__(self, commands):
        self.commands = [float(c) for c in commands]

    def update(self, t, m):
        return self.commands


@pytest.mark.parametrize("force", [200.0, -200.0])
def test_an_upward_body_force_through_the_allocation_lifts_the_body(force):
    model = kangaroo.Model()
    t = model.allocation()["tension_per_newton"]
    run = dict(road="flat", duration=2.0)
    pushed = kangaroo.simulate(model, controller=Constant(force * t), **run)
    held = kangaroo.simulate(model, controller=Constant([0.0, 0.0, 0.0]), **run)
    lift = pushed["body_z_m"][-1] - held["body_z_m"][-1]
    assert np.sign(lift) == np.sign(force) and abs(lift) > 1e-4, lift
