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

