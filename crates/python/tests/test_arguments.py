"""The package's arguments by one rule for each kind, never converted silently: a path is not
empty, a flag is a bool, a whole number an int, a number an int or a float (not a bool)."""

import numpy as np
import pytest

import kangaroo
import kangaroo.dask

SHORT = dict(duration=0.05)


@pytest.mark.parametrize(
    "call",
    [
        lambda: kangaroo.ensemble("", count=1, modes="passive", **SHORT),
        lambda: kangaroo.reproduce("", quick=True),
        lambda: kangaroo.compare(out="", systems="passive", **SHORT),
        lambda: kangaroo.response(out="", systems="passive", freqs=[2.0]),
        lambda: kangaroo.merge(["a", "b"], ""),
        lambda: kangaroo.dask.ensemble(None, "", shards=2, count=1),
    ],
    ids=["ensemble", "reproduce", "compare", "response", "merge", "dask.ensemble"],
)
def test_an_empty_output_path_is_refused_and_nothing_is_written(call, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(kangaroo.ModelError) as e:
        call()
    assert isinstance(e.value, ValueError)
    assert (e.value.key, e.value.value) == ("out", "''"), str(e.value)
    assert "a directory path" in str(e.value) and '"."' in str(e.value)
    assert list(tmp_path.iterdir()) == []


def test_an_empty_shard_directory_is_refused(tmp_path):
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.merge([tmp_path / "a", ""], tmp_path / "merged")
    assert e.value.key == "dirs"


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda v: kangaroo.simulate(allow_unstable=v, **SHORT), "allow_unstable"),
        (lambda v: kangaroo.evaluate([kangaroo.Model()], allow_unstable=v, **SHORT), "allow_unstable"),
        (lambda v: kangaroo.ensemble("never", count=1, allow_unstable=v), "allow_unstable"),
        (lambda v: kangaroo.ensemble("never", count=1, resume=v), "resume"),
        (lambda v: kangaroo.reproduce("never", quick=v), "quick"),
        (lambda v: kangaroo.response(systems="passive", freqs=[2.0], model_solver=v), "model_solver"),
    ],
)
@pytest.mark.parametrize("value", ["no", 0, 1, None])
def test_a_flag_must_be_a_bool(call, name, value, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(TypeError) as e:
        call(value)
    assert f"`{name}` = {value!r} is a {type(value).__name__}, not a bool: give True or False" in str(e.value)
    assert list(tmp_path.iterdir()) == []


def test_a_numpy_bool_is_a_flag():
    m = kangaroo.Model().set("variant.metatarsal", "revolute")
    with pytest.raises(kangaroo.ModelError, match="allow"):
        kangaroo.simulate(m, allow_unstable=np.False_, **SHORT)


@pytest.mark.parametrize(
    "call, name, value",
    [
        (lambda v: kangaroo.simulate(record_every=v, **SHORT), "record_every", 2.7),
        (lambda v: kangaroo.simulate(record_every=v, **SHORT), "record_every", 2.0),
        (lambda v: kangaroo.simulate(record_every=v, **SHORT), "record_every", True),
        (lambda v: kangaroo.simulate(road="iso8608:class=C", seed=v, **SHORT), "seed", 1.5),
        (lambda v: kangaroo.simulate(road="iso8608:class=C", seed=v, **SHORT), "seed", True),
        (lambda v: kangaroo.road("iso8608:class=C", seed=v, duration=1), "seed", 2.0),
        (lambda v: kangaroo.ensemble("never", count=v, **SHORT), "count", 2.5),
        (lambda v: kangaroo.ensemble("never", count=1, seed_start=v, **SHORT), "seed_start", False),
        (lambda v: kangaroo.ensemble("never", count=1, threads=v, **SHORT), "threads", 1.0),
        (lambda v: kangaroo.compare(systems="passive", threads=v, **SHORT), "threads", 2.5),
        (lambda v: kangaroo.response(systems="passive", points=v), "points", 10.0),
        (lambda v: kangaroo.evaluate([kangaroo.Model()], road="iso8608:class=C", seeds=[1, v], **SHORT), "seeds", True),
        (lambda v: kangaroo.dask.ensemble(None, "never", shards=v, count=1), "shards", 2.0),
    ],
)
def test_a_whole_number_must_be_an_int(call, name, value, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(TypeError) as e:
        call(value)
    assert f"`{name}` = {value!r} is a {type(value).__name__}, not an integer" in str(e.value)
    assert "give an int" in str(e.value)
    assert list(tmp_path.iterdir()) == []


def test_a_numpy_integer_is_a_whole_number():
    r = kangaroo.simulate(record_every=np.int64(10), road="iso8608:class=C", seed=np.uint32(3), duration=0.1)
    assert len(r) == 11 and r.summary["scenario"]["record_every"] == 10


def test_a_negative_whole_number_is_a_model_error():
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.simulate(road="iso8608:class=C", seed=-1, **SHORT)
    assert (e.value.key, e.value.value) == ("seed", "-1") and "0 to 2⁶⁴ − 1" in e.value.allowed


@pytest.mark.parametrize(
    "call, name, value",
    [
        (lambda v: kangaroo.simulate(duration=v), "duration", True),
        (lambda v: kangaroo.simulate(speed_kmh=v, **SHORT), "speed_kmh", "60"),
        (lambda v: kangaroo.road("flat", dt=v), "dt", np.True_),
        (lambda v: kangaroo.compare(systems="passive", duration=v), "duration", True),
        (lambda v: kangaroo.response(systems="passive", amplitude=v, freqs=[2.0]), "amplitude", "0.01"),
        (lambda v: kangaroo.response(systems="passive", freqs=[2.0, v]), "freqs", True),
        (lambda v: kangaroo.ensemble("never", count=1, duration=v), "duration", True),
        (lambda v: kangaroo.evaluate([kangaroo.Model()], speed_kmh=v, **SHORT), "speed_kmh", False),
    ],
)
def test_a_number_must_be_an_int_or_a_float(call, name, value, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(TypeError) as e:
        call(value)
    assert f"`{name}` = {value!r} is a {type(value).__name__}, not a number: give a number" in str(e.value)
    assert list(tmp_path.iterdir()) == []


def test_an_int_is_a_number():
    r = kangaroo.simulate(duration=1, speed_kmh=np.float32(36), record_every=100)
    assert r.summary["scenario"]["duration"] == 1.0 and len(r) == 11


@pytest.mark.parametrize(
    "call, key, says",
    [
        (lambda: kangaroo.simulate(speed_kmh=1000, **SHORT), "speed_kmh", "`speed_kmh` = 1000 is not allowed"),
        (lambda: kangaroo.simulate(duration=-1), "duration", "`duration` = -1 is not allowed"),
        (lambda: kangaroo.simulate(duration=0.01, record_every=20), "record_every", "(duration / control.sample_period)"),
        (lambda: kangaroo.simulate(duration=1e5), "duration", "use record_every 20 or more, or a duration of at most 5000 s"),
        (lambda: kangaroo.simulate(mode="skyhok", **SHORT), "mode", "(did you mean `skyhook`?)"),
        (lambda: kangaroo.evaluate([kangaroo.Model()], speed_kmh=0.0, **SHORT), "speed_kmh", "`speed_kmh` = 0"),
        (lambda: kangaroo.ensemble("never", count=0, **SHORT), "count", "count `0`: a number of roads"),
        (lambda: kangaroo.ensemble("never", road="bump", count=1, **SHORT), "road", "road `bump`: a random road"),
        (lambda: kangaroo.ensemble("never", count=2, seed_start=2**64 - 1, **SHORT), "seed_start", "seed_start `18446744073709551615`"),
        (lambda: kangaroo.ensemble("never", count=1, speed_kmh=500, **SHORT), "speed_kmh", "speed_kmh `500`"),
        (lambda: kangaroo.ensemble("never", count=10**12), "count", "count × modes × grid points"),
        (lambda: kangaroo.response(systems="passive", f_min=5.0, f_max=1.0), "f_min/f_max/points", "f_min/f_max/points `"),
        (lambda: kangaroo.compare(systems="", **SHORT), "systems", "systems `"),
    ],
)
def test_errors_name_the_python_argument_not_the_flag(call, key, says, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(kangaroo.ModelError) as e:
        call()
    message = str(e.value)
    assert e.value.key == key, message
    assert says in message, message
    assert "--" not in message and "--" not in (e.value.allowed or ""), message
    assert list(tmp_path.iterdir()) == []


def test_an_unstable_start_says_which_argument_allows_it():
    m = kangaroo.Model().set("variant.metatarsal", "revolute")
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.simulate(m, **SHORT)
    assert e.value.key == "allow_unstable"
    assert "pass allow_unstable=True to run it anyway" in str(e.value), str(e.value)
    assert "--allow-unstable" not in str(e.value)
