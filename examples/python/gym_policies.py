"""Three policies on the Gymnasium environment of the leg, `kangaroo.gym.LegEnv`: a random
one, doing nothing (the bias tensions: the passive leg with its muscles at rest pressure), and
the linear state feedback of the `lqr` mode's gain. Prints each one's mean return over a few
seeded episodes, and the cost of an environment step.

    pip install "./crates/python[gym]"   # from the repository's root
    python examples/python/gym_policies.py [episodes] [duration_s]

The linear policy is `u = −K (x − T z_r)` [N] (`kangaroo.gym.lqr_gain`, the regulator of the
`[lqr]` section for a cost on the unweighted acceleration), on the plant's full state
(`env.unwrapped.plant_state()`: an ideal state measurement, as the `lqr` mode assumes), turned
into an action by the muscles' command ranges at rest (`env.unwrapped.command_range`). Most
of its commands lie beyond those ranges and are clipped there, where the built-in `lqr` mode
saturates at the range of the posture of the moment, so the two do not ride quite alike. A
starting point for a learned policy: its return is the one to beat.
"""

import sys
import time

import gymnasium
import numpy as np

import kangaroo
import kangaroo.gym


def random_policy(env):
    return lambda obs: env.action_space.sample()


def zero_policy(env):
    return lambda obs: np.zeros(3, dtype=np.float32)


def lqr_policy(env, model):
    K, T, _ = kangaroo.gym.lqr_gain(model)
    lo, hi = env.unwrapped.command_range[:, 0], env.unwrapped.command_range[:, 1]

    def act(obs):
        x, road_z = env.unwrapped.plant_state()
        u = -K @ (x - T * road_z)
        return np.where(u >= 0, u / hi, -u / lo).astype(np.float32)

    return act


def evaluate(env, policy, episodes):
    """Mean return, mean steps and CPU seconds per step."""
    returns, steps, cpu = [], 0, 0.0
    for seed in range(episodes):
        obs, _ = env.reset(seed=seed)
        total, done = 0.0, False
        start = time.process_time()
        while not done:
            obs, r, term, trunc, _ = env.step(policy(obs))
            total += r
            steps += 1
            done = term or trunc
        cpu += time.process_time() - start
        returns.append(total)
    return float(np.mean(returns)), steps / episodes, cpu / steps


def main(episodes=3, duration=5.0):
    model = kangaroo.Model().set("lqr.acc_weighting", "flat")
    env = gymnasium.make("kangaroo/Leg-v0", model=model, duration=duration)
    env.action_space.seed(0)
    print(f"{episodes} episodes of {duration} s of ISO 8608 class C road at 60 km/h each")
    results = {}
    for name, policy in [
        ("random", random_policy(env)),
        ("zero (bias)", zero_policy(env)),
        ("linear (lqr gain)", lqr_policy(env, model)),
    ]:
        ret, steps, per_step = evaluate(env, policy, episodes)
        results[name] = ret
        print(f"{name:>18}: mean return {ret:10.2f} over {steps:.0f} steps, "
              f"{per_step * 1e6:.1f} µs CPU per step with the policy")
    return results


if __name__ == "__main__":
    main(*(float(a) if i else int(a) for i, a in enumerate(sys.argv[1:])))
