"""kangaroo.response gives the CLI's response.json, as numpy arrays per system; bad arguments
name the argument."""

import json

import numpy as np
import pytest

import kangaroo
from conftest import run_cli


def test_response_is_the_cli_response(cli, tmp_path):
    run_cli(cli, "response", "--systems", "passive,pid,quarter-car", "--freqs", "1.5,6,12", "--quiet",
            "--out", str(tmp_path / "cli"))
    r = kangaroo.response(systems=["passive", "pid", "quarter-car"], freqs=[1.5, 6, 12], out=tmp_path / "py")
    theirs = json.loads((tmp_path / "cli" / "response.json").read_text())
    assert json.loads(json.dumps(r.raw)) == theirs
    for name in ("passive", "pid", "quarter_car"):
        f = f"response_{name}.csv"
        assert (tmp_path / "py" / f).read_text() == (tmp_path / "cli" / f).read_text()
    assert r.systems == ["passive", "pid", "quarter-car"]
    np.testing.assert_array_equal(r.f_hz, [1.5, 6, 12])
    passive = r["passive"]
    assert passive["h_a"].shape == (3,) and np.all(passive["h_a"] > 0)
    # The passive leg is linear: the exact response is beside the swept one, and close to it.
    np.testing.assert_allclose(passive["h_a"], passive["exact_h_a"], rtol=0.05)
    assert "exact_h_a" not in r["pid"]


def test_response_to_pandas():
    pytest.importorskip("pandas")
    df = kangaroo.response(systems="passive", freqs=[2.0, 8.0]).to_pandas()
    assert list(df.index.names) == ["system", "f_hz"] and len(df) == 2


@pytest.mark.parametrize(
    "kwargs, key",
    [
        (dict(amplitude=-0.01), "amplitude"),
        (dict(freqs=[1.0, 1e4]), "freqs"),
        (dict(f_min=5.0, f_max=1.0), "f_min/f_max/points"),
        (dict(sweep="fast"), "sweep"),
        (dict(systems="passive,skyhoook"), None),
    ],
)
def test_a_bad_response_argument_is_a_model_error(kwargs, key):
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.response(**kwargs)
    if key is not None:
        assert e.value.key == key, str(e.value)
