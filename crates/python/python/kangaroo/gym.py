"""A Gymnasium environment of the leg: ``kangaroo.gym.LegEnv`` (``pip install kangaroo[gym]``).

The agent drives the three muscles of the paper's leg, one controller sample (1 ms) per step,
over a seeded ISO 8608 random road. The muscles are the model's: by default the paper's force
law behind a 30 ms first-order pressure lag (``pam.dynamics = "lag"``), so a full action takes
about 0.1 s to build its pressure; ``"ideal"`` and ``"valve"`` (5/3 valves, a reservoir) are a
``Model.set`` away.

- **observation** (``OBSERVATIONS``): what a Python controller's ``measurements`` hold, in the
  order of :data:`kangaroo.MEASUREMENTS` (body acceleration, velocity and displacement,
  suspension deflection, wheel velocity, the three muscles' actual gauge pressures [Pa], the
  supply's [Pa]), then the three muscles' tensions minus their tensions at rest [N] (what a
  load cell in series reads). SI units, unscaled.
- **action**: a ``Box`` in [−1, 1]³, each mapped linearly on either side of 0 to that
  muscle's command range at rest (``env.unwrapped.command_range``): 0 is the bias tension
  of the static posture, 1 the command of the largest pressure there, −1 that of zero
  gauge pressure. Actions outside the box are clipped; commands the state cannot realise
  saturate, as in the built-in modes.
- **reward** per step: ``−(a_w² + tyre_weight·(ΔF_tyre/F_static)² +
  deflection_weight·(deflection/travel)²)``, ``a_w`` the ISO 2631-1 ``Wk``-weighted body
  acceleration [m/s²], ``travel`` the travel to the bump stop on the deflection's side
  (``mpc.deflection_min_m`` / ``deflection_max_m`` of the model). ``info["reward_terms"]`` holds
  the three terms unweighted. Its scale follows the road's: about −1 per step on class C at
  60 km/h, a hundredth of that on class A, tens of times it on class E.
- **episode**: ``duration`` seconds of road, truncated at its end by the environment itself
  (no ``TimeLimit`` needed); terminated when the run's guard stops it (divergence, a state
  that is not a number) or when the deflection goes past a bump stop by more than
  ``stop_margin`` of the travel (``info["termination"]`` says why). The terminating step's
  reward charges every step left as much as the episode's worst step so far, and at least
  ``termination_penalty``, so that crashing into a stop never pays.
  ``reset(seed=…)`` draws the road's seed from the environment's generator, so a seeded reset
  is reproducible; ``info["road_seed"]`` is the seed of the road, as ``kangaroo simulate
  --seed`` takes it, and ``reset(options={"road_seed": n})`` replays that road.
- **road**: by default ``iso8608:class=C,fade=0.5``: faded in over its first 0.5 s, so that the
  leg, which starts at rest on a level road, is not hit by a step of the random road's height
  at t = 0 (``fade=0`` keeps the step).
- **solver**: RK4 at ``solver_step`` (1 ms, one step per sample; RK4 takes the fewest equal
  steps of at most ``solver_step`` that fill a sample); ``None`` keeps the model's own solver
  (the paper's model: RK4 at 0.1 ms). Valve-fed muscles need ``solver_step=5e-4`` or less.

``env.unwrapped.plant_state()`` gives the plant's full state as the ``lqr`` mode reads it, and
:func:`lqr_gain` that mode's gain on it, for a linear policy ``u = −K (x − T z_r)``
(``examples/python/gym_policies.py`` in the repository).

>>> import gymnasium, kangaroo.gym
>>> env = gymnasium.make("kangaroo/Leg-v0", duration=0.1)
>>> obs, info = env.reset(seed=1)
>>> obs.shape
(12,)
"""

from __future__ import annotations

import warnings
from typing import Any, Dict, Optional, Tuple

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError as e:  # pragma: no cover - exercised only without the extra
    raise ImportError(
        "kangaroo.gym needs gymnasium: pip install 'kangaroo[gym]' (or pip install gymnasium)"
    ) from e

from . import _kangaroo
from ._kangaroo import OBSERVATIONS, Model

__all__ = ["LegEnv", "OBSERVATIONS", "lqr_gain"]


def lqr_gain(model: Optional[Model] = None) -> Tuple[np.ndarray, np.ndarray, list]:
    """The ``lqr`` mode's gain of ``model``: ``(K, T, states)``, the commands
    ``u = −K (x − T z_r)`` [N] on the state ``x, z_r = env.unwrapped.plant_state()``.

    Needs ``lqr.acc_weighting = "flat"``: with ``"wk"`` the regulator also feeds back the
    states of a weighting filter, which a gain on the plant's state does not hold.
    """
    return _kangaroo.lqr_gain(Model() if model is None else model)


class LegEnv(gymnasium.Env):
    """The leg driven by its three muscles over a seeded ISO 8608 road (the module says how).

    Arguments:

    - ``model``: a :class:`kangaroo.Model` (default: the paper's model);
    - ``road``: an ISO 8608 road spec without ``seed=`` (default ``iso8608:class=C,fade=0.5``);
    - ``speed_kmh``: vehicle speed [km/h] (60);
    - ``duration``: episode length [s] (10; at most 1000);
    - ``tyre_weight``, ``deflection_weight``: the reward's weights (1, 1; in [0, 1e6]);
    - ``solver_step``: RK4 step [s] (1e-3), or None for the model's own solver;
    - ``stop_margin``: how far past a bump stop an episode goes on, a fraction of the travel
      to it (0.5);
    - ``termination_penalty``: the least cost of each step left when an episode is
      terminated (10);
    - ``render_mode``: accepted for the API's sake; the environment renders nothing.
    """

    metadata = {"render_modes": []}

    def __init__(
        self,
        model: Optional[Model] = None,
        road: str = "iso8608:class=C,fade=0.5",
        speed_kmh: float = 60.0,
        duration: float = 10.0,
        tyre_weight: float = 1.0,
        deflection_weight: float = 1.0,
        solver_step: Optional[float] = 1e-3,
        stop_margin: float = 0.5,
        termination_penalty: float = 10.0,
        render_mode: Optional[str] = None,
    ):
        if render_mode is not None:
            warnings.warn(
                f"render_mode={render_mode!r}: LegEnv renders nothing; render() returns None",
                stacklevel=2,
            )
        if model is not None and not isinstance(model, Model):
            raise TypeError(f"model: expected a kangaroo.Model, got {type(model).__name__}")
        if not isinstance(road, str):
            raise TypeError(f"road: expected a road spec (a str), got {type(road).__name__}")
        self._core = _kangaroo.Episode(
            Model() if model is None else model,
            road,
            speed_kmh,
            duration,
            tyre_weight,
            deflection_weight,
            stop_margin,
            termination_penalty,
            solver_step,
        )
        self.render_mode = None
        self.action_space = spaces.Box(-1.0, 1.0, shape=(3,), dtype=np.float32)
        self.observation_space = spaces.Box(
            -np.inf, np.inf, shape=(len(OBSERVATIONS),), dtype=np.float64
        )

    @property
    def command_range(self) -> np.ndarray:
        """The muscles' command ranges at rest, ``[[min, max]] * 3`` [N] (foot, calf, thigh)."""
        return self._core.command_range

    @property
    def steps(self) -> int:
        """Steps of an episode."""
        return self._core.steps

    def commands(self, action) -> np.ndarray:
        """The commands [N] that ``action`` gives, clipped as a step clips it."""
        return np.array(self._core.commands(action))

    def plant_state(self) -> Tuple[np.ndarray, float]:
        """``(x, road_z)``: the plant's state as the ``lqr`` mode reads it (deviations of the
        independent coordinates from rest, their rates, the pressure deviations [bar]) and the
        road height under the tyre [m]."""
        return self._core.plant_state()

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[Dict[str, Any]] = None
    ) -> Tuple[np.ndarray, Dict[str, Any]]:
        """Starts an episode on a new road (``options={"road_seed": n}``: on the road of seed
        ``n``, as ``info["road_seed"]`` gave it); the leg at rest. Returns the first
        observation and ``info`` with ``road_seed``."""
        super().reset(seed=seed)
        options = {} if options is None else dict(options)
        road_seed = options.pop("road_seed", None)
        if options:
            raise ValueError(f"options: unknown {sorted(options)}; LegEnv takes road_seed")
        if road_seed is None:
            road_seed = int(self.np_random.integers(0, 2**63))
        obs = self._core.reset(road_seed)
        return obs, {"road_seed": road_seed}

    def step(self, action) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        """Holds ``action`` over one controller sample. ``info["reward_terms"]``: the
        reward's terms unweighted, ``(a_w², (ΔF_tyre/F_static)², (deflection/travel)²)``;
        ``info["termination"]``: why a terminated episode ended."""
        obs, reward, terminated, truncated, why, terms = self._core.step(action)
        info = {"reward_terms": terms}
        if why is not None:
            info["termination"] = why
        return obs, reward, terminated, truncated, info

    def render(self) -> None:
        """Nothing: the environment has no view (``kangaroo animate`` draws a run)."""
        return None


gymnasium.register(id="kangaroo/Leg-v0", entry_point="kangaroo.gym:LegEnv")
