"""kangaroo.gym.LegEnv: Gymnasium's checker, seeding, the identity with a run of the same
commands, the linear policy of lqr's gain, termination, and bad arguments."""

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import kangaroo  # noqa: E402
import kangaroo.gym  # noqa: E402


def test_check_env_passes():
    env = gymnasium.make("kangaroo/Leg-v0", duration=0.2)
    check_env(env.unwrapped)
    assert env.observation_space.shape == (len(kangaroo.gym.OBSERVATIONS),)
    assert list(kangaroo.gym.OBSERVATIONS[:9]) == list(kangaroo.MEASUREMENTS)


def play(env, seed, policy, steps=None):
    obs, info = env.reset(seed=seed)
    rewards, observations = [], [obs]
    done = False
    while not done and (steps is None or len(rewards) < steps):
        obs, r, term, trunc, info = env.step(policy(env, obs))
        rewards.append(r)
        observations.append(obs)
        done = term or trunc
    return np.array(rewards), np.array(observations), info


def zero(env, obs):
    return np.zeros(3, dtype=np.float32)


def test_a_seeded_reset_is_reproducible_and_seeds_differ():
    env = kangaroo.gym.LegEnv(duration=0.2)
    a = play(env, 5, zero)
    b = play(env, 5, zero)
    c = play(env, 6, zero)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.array_equal(a[0], c[0])
    assert len(a[0]) == env.steps == 200
    assert set(a[2]) == {"reward_terms"}
    # The road of a seed is replayed by its road seed.
    road_seed = env.reset(seed=5)[1]["road_seed"]
    env.reset(seed=123)
    assert env.reset(options={"road_seed": road_seed})[1]["road_seed"] == road_seed
    replayed = [env.step(np.zeros(3, dtype=np.float32))[1] for _ in range(env.steps)]
    assert np.array_equal(replayed, a[0])
    with pytest.raises(ValueError, match="road_seed"):
        env.reset(options={"seed": 1})


def test_an_episode_is_a_run_of_the_same_commands():
    """The env's observations are the channels of kangaroo.simulate with a Python controller
    commanding what the actions map to, on the road of the episode's seed."""
    duration = 0.3
    env = kangaroo.gym.LegEnv(duration=duration)

    def action(t):
        return np.array([0.8 * np.sin(20 * t), -0.6 * np.sin(31 * t), 0.5], dtype=np.float32)

    obs, info = env.reset(seed=11)
    observations = [obs]
    t = 0.0
    for _ in range(env.steps):
        obs, *_ = env.step(action(t))
        observations.append(obs)
        t += 1e-3
    observations = np.array(observations)

    class Same:
        def update(self, t, m):
            return list(env.commands(action(t)))

    model = kangaroo.Model().set("solver.step", 1e-3)
    r = kangaroo.simulate(model, road="iso8608:class=C,fade=0.5", speed_kmh=60, duration=duration,
                          seed=info["road_seed"], controller=Same())
    for i, name in enumerate(["body_acc_mps2", "body_vel_mps", "body_z_m", "suspension_deflection_m"]):
        ref = r[name]
        assert observations.shape[0] == ref.shape[0]
        err = np.max(np.abs(observations[:, i] - ref)) / max(np.max(np.abs(ref)), 1e-3)
        assert err < 1e-9, (name, err)


def test_actions_map_to_the_command_range_and_clip():
    env = kangaroo.gym.LegEnv(duration=0.1)
    lo, hi = env.command_range[:, 0], env.command_range[:, 1]
    assert np.all(lo < 0) and np.all(hi > 0)
    assert np.allclose(env.commands([1, 1, 1]), hi)
    assert np.allclose(env.commands([-1, -1, -1]), lo)
    assert np.allclose(env.commands([0.5, -0.5, 0]), [0.5 * hi[0], 0.5 * lo[1], 0])
    assert np.allclose(env.commands([3, -7, 0]), [hi[0], lo[1], 0])


def test_the_lqr_gain_as_a_linear_policy_beats_doing_nothing():
    model = kangaroo.Model().set("lqr.acc_weighting", "flat")
    K, T, states = kangaroo.gym.lqr_gain(model)
    assert K.shape == (3, len(states)) and T.shape == (len(states),)
    env = kangaroo.gym.LegEnv(model=model, duration=2.0)
    lo, hi = env.command_range[:, 0], env.command_range[:, 1]

    def lqr(env, obs):
        x, road_z = env.unwrapped.plant_state()
        u = -K @ (x - T * road_z)
        return np.where(u >= 0, u / hi, -u / lo).astype(np.float32)

    passive = play(env, 1, zero)[0].sum()
    rewards, _, info = play(env, 1, lqr)
    linear = rewards.sum()
    # The terms, weighted by the defaults (1, 1), are the reward.
    assert np.isclose(-sum(info["reward_terms"]), rewards[-1], rtol=1e-12)
    assert linear > passive, (linear, passive)
    with pytest.raises(kangaroo.ModelError, match="acc_weighting"):
        kangaroo.gym.lqr_gain(kangaroo.Model())


def test_past_a_stop_terminates_with_the_reason_and_the_penalty():
    env = kangaroo.gym.LegEnv(road="iso8608:class=H,fade=0.05", duration=1.0, stop_margin=0.0,
                              termination_penalty=3.0)
    rewards, observations, info = play(env, 2, lambda env, obs: np.array([-1, 1, -1], dtype=np.float32))
    assert "past the bump stop" in info["termination"]
    assert len(rewards) < env.steps
    # Every step left costs the worst step so far (at least the penalty).
    worst = max(3.0, -rewards[:-1].min(), sum(info["reward_terms"]))
    assert rewards[-1] == -worst * (env.steps - len(rewards) + 1)
    # The observation is the state past the stop, not the one before it.
    assert not np.array_equal(observations[-1], observations[-2])
    assert np.all(np.isfinite(observations[-1]))
    with pytest.raises(kangaroo.ModelError, match="reset"):
        env.step(np.zeros(3, dtype=np.float32))


@pytest.mark.parametrize(
    "kwargs, key",
    [
        (dict(tyre_weight=-1.0), "tyre_weight"),
        (dict(deflection_weight=float("nan")), "deflection_weight"),
        (dict(road="bump:height=0.05"), "road"),
        (dict(duration=0.0), "duration"),
        (dict(speed_kmh=-5.0), "speed_kmh"),
        (dict(solver_step=-1e-3), "solver"),
        (dict(duration=5000.0), "duration"),
        (dict(road="iso8608:class=C,seed=3"), "road"),
        (dict(termination_penalty=1e305), "termination_penalty"),
        (dict(model=kangaroo.Model().set("pam.dynamics", "valve")), "solver_step"),
    ],
)
def test_bad_arguments_name_the_argument(kwargs, key):
    with pytest.raises(kangaroo.ModelError) as e:
        kangaroo.gym.LegEnv(**kwargs)
    assert key in str(e.value), str(e.value)


def test_bad_actions_are_errors():
    env = kangaroo.gym.LegEnv(duration=0.1)
    env.reset(seed=1)
    with pytest.raises(kangaroo.ModelError, match="action"):
        env.step(np.zeros(2))
    with pytest.raises(kangaroo.ModelError, match="NaN"):
        env.step([float("nan"), 0, 0])
    for bad in ("up", b"\x7f\x00\x00", None, {"a": 1}):
        with pytest.raises(TypeError, match="action"):
            env.step(bad)
    with pytest.raises(TypeError, match="road"):
        kangaroo.gym.LegEnv(road=5)
    with pytest.raises(TypeError, match="model"):
        kangaroo.gym.LegEnv(model="paper")
    with pytest.warns(UserWarning, match="renders nothing"):
        kangaroo.gym.LegEnv(render_mode="rgb_array")


def test_valve_fed_muscles_run_at_a_finer_step():
    env = kangaroo.gym.LegEnv(model=kangaroo.Model().set("pam.dynamics", "valve"),
                              solver_step=5e-4, duration=0.2)
    rewards, observations, _ = play(env, 1, lambda env, obs: np.array([0.5, -0.5, 0.5], dtype=np.float32))
    assert len(rewards) == env.steps
    supply = observations[:, kangaroo.gym.OBSERVATIONS.index("supply_pressure_pa")]
    assert supply[-1] < supply[0], "the reservoir sags as the muscles draw air"
