"""Controllers written in Python: called once per controller sample, commands held and
realised by the muscles as in the built-in active modes; their errors surface as they were."""

import numpy as np
import pytest

import kangaroo


class Zero:
    """Commands nothing: the muscles hold their bias tension, as the built-in `zero-command`
    mode (not `bias`, whose muscles hold their pressure)."""

    def __init__(self):
        self.calls = []

    def update(self, t, measurements):
        self.calls.append((t, dict(measurements)))
        return [0.0, 0.0, 0.0]


class Replay:
    """Returns, at sample k, the command a built-in mode held after sample k."""

    def __init__(self, commands):
        self.commands = commands
        self.k = 0

    def update(self, t, measurements):
        c = self.commands[self.k + 1]
        self.k += 1
        return list(c)


@pytest.mark.parametrize("mode", ["pid", "fuzzy"])
def test_replayed_commands_give_the_built_in_run_exactly(mode):
    run = dict(road="iso8608:class=D", speed_kmh=60, duration=1.0, seed=1)
    built_in = kangaroo.simulate(mode=mode, **run)
    commands = np.column_stack([built_in[f"{line}_pam_command_n"] for line in ("foot", "calf", "thigh")])
    assert np.abs(commands).max() > 1.0
    ours = kangaroo.simulate(controller=Replay(commands), **run)
    for name in kangaroo.CHANNELS:
        np.testing.assert_array_equal(ours[name], built_in[name], err_msg=name)
    assert ours.summary["mode"] == "python:Replay"


def test_update_is_called_once_per_sample_with_the_measurements():
    c = Zero()
    r = kangaroo.simulate(road="bump", duration=0.5, controller=c)
    assert len(c.calls) == 500
    t = np.array([k for k, _ in c.calls])
    np.testing.assert_allclose(t, np.arange(500) * 1e-3, atol=1e-12)
    assert set(c.calls[0][1]) == set(kangaroo.MEASUREMENTS)
    # The measurement at each sample is the recorded state at that instant.
    vel = np.array([m["body_vel_mps"] for _, m in c.calls])
    np.testing.assert_allclose(vel, r["body_vel_mps"][:500], rtol=1e-12, atol=1e-15)


class Skyhookish:
    """Pulls the calf line against the body velocity: a ten-line controller idea."""

    def update(self, t, m):
        return [0.0, -2000.0 * m["body_vel_mps"], 0.0]


def test_commands_are_held_and_realised_by_the_muscles():
    r = kangaroo.simulate(road="bump", duration=1.0, controller=Skyhookish())
    # The held command is recorded, and differs from the bias mode's zero command.
    cmd = r["calf_pam_command_n"]
    np.testing.assert_allclose(cmd[1:], -2000.0 * r["body_vel_mps"][:-1], rtol=1e-9, atol=1e-9)
    bias = kangaroo.simulate(road="bump", duration=1.0, mode="bias")
    assert not np.array_equal(r["body_acc_mps2"], bias["body_acc_mps2"])


class Zeros:
    def update(self, t, m):
        return [0.0, 0.0, 0.0]


def test_a_controller_returning_zeros_is_the_zero_command_mode():
    """Regression: the docs said a controller returning zeros is the `bias` mode; it is the
    `zero-command` mode, bit for bit (the realisation holds the bias tension against the
    muscles' friction), and differs from `bias`, whose muscles hold their pressure."""
    road, duration = "sine:amplitude=0.01,frequency=1.5", 5.0
    zeros = kangaroo.simulate(road=road, duration=duration, controller=Zeros())
    zero = kangaroo.simulate(road=road, duration=duration, mode="zero-command")
    bias = kangaroo.simulate(road=road, duration=duration, mode="bias")
    for name in ["body_acc_mps2", "body_z_m", "foot_pam_pressure_bar", "calf_pam_force_n"]:
        np.testing.assert_array_equal(zeros[name], zero[name], err_msg=name)
    rms = lambda r: float(np.sqrt(np.mean(r["body_acc_mps2"] ** 2)))
    print(f"body-acceleration RMS: zeros {rms(zeros):.4f}, zero-command {rms(zero):.4f}, bias {rms(bias):.4f} m/s²")
    assert abs(rms(zero) / rms(bias) - 1.0) > 0.01, "the two baselines differ by the muscles' friction"


def test_an_exception_in_update_is_raised_as_it_was():
    class Fails:
        def update(self, t, m):
            if t > 0.05:
                raise ZeroDivisionError("my controller")
            return [0, 0, 0]

    with pytest.raises(ZeroDivisionError, match="my controller"):
        kangaroo.simulate(duration=5, controller=Fails())


@pytest.mark.parametrize("ret", [[1.0, 2.0], [0, float("nan"), 0], "abc", None])
def test_a_bad_return_value_is_an_error_naming_what_is_expected(ret):
    class Bad:
        def update(self, t, m):
            return ret

    with pytest.raises((kangaroo.ModelError, TypeError), match="f_foot, f_calf, f_thigh"):
        kangaroo.simulate(duration=0.1, controller=Bad())


def test_an_object_without_update_is_a_type_error():
    with pytest.raises(TypeError, match="update"):
        kangaroo.simulate(duration=0.1, controller=object())
