"""The examples in examples/python run: compare_modes.py saves its figure, skyhook.py is the
built-in skyhook mode again, gym_policies.py ranks its three policies."""

import runpy

import numpy as np
import pytest

import kangaroo


def test_compare_modes_saves_a_figure(root, tmp_path):
    pytest.importorskip("matplotlib")
    example = runpy.run_path(str(root / "examples" / "python" / "compare_modes.py"))
    fig = tmp_path / "modes.png"
    rms = example["main"](str(fig), duration=1.0)
    assert fig.stat().st_size > 10_000
    assert fig.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert set(rms) == {"passive", "fuzzy", "pid"} and all(v > 0 for v in rms.values())


@pytest.mark.parametrize("velocity", ["integrated", "measured"])
def test_the_python_skyhook_is_the_built_in_mode_to_the_last_bit(root, velocity, capsys):
    # The controller sees the measurements the built-in one sees and does the same arithmetic
    # in the same order, and its commands go through the same realisation by the muscles: the
    # runs agree bit for bit (a difference of even one rounding would grow through the
    # feedback into the last digits, so equality is the test, not a tolerance).
    example = runpy.run_path(str(root / "examples" / "python" / "skyhook.py"))
    model = kangaroo.Model().set("skyhook.velocity", velocity)
    ours, built_in = example["main"](model, duration=2.0)
    assert ours.summary["mode"] == "python:Skyhook" and built_in.summary["mode"] == "skyhook"
    assert np.abs(built_in["calf_pam_command_n"]).max() > 10.0
    for name in kangaroo.CHANNELS:
        np.testing.assert_array_equal(ours[name], built_in[name], err_msg=name)
    assert ours.metrics == built_in.metrics
    assert "largest difference over every channel: 0" in capsys.readouterr().out


def test_the_gym_example_ranks_the_lqr_policy_first(root, capsys):
    pytest.importorskip("gymnasium")
    example = runpy.run_path(str(root / "examples" / "python" / "gym_policies.py"))
    returns = example["main"](1, 1.0)
    assert set(returns) == {"random", "zero (bias)", "linear (lqr gain)"}
    assert all(r < 0 for r in returns.values())
    assert returns["linear (lqr gain)"] > max(returns["random"], returns["zero (bias)"])
    assert "µs CPU per step" in capsys.readouterr().out
