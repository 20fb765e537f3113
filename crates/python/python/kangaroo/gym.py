"""A Gymnasium environment of the leg: ``kangaroo.gym.LegEnv`` (``pip install kangaroo[gym]``).

The agent drives the three muscles of the paper's leg, one controller sample (1 ms) per step,
over a seeded ISO 8608 random road:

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
  (``mpc.deflection_min_m`` / ``deflection_max_m`` of the model).
- **episode**: ``duration`` seconds of road, truncated at its end; terminated when the run's
  guard stops it (divergence, a state that is not a number) or when the deflection goes past
  a bump stop by more than ``stop_margin`` of the travel, with a reward of
  ``−termination_penalty`` per step left (``info["termination"]`` says why).
  ``reset(seed=…)`` draws the road's seed from the environment's generator, so a seeded reset
  is reproducible; ``info["road_seed"]`` is the seed of the road, as ``kangaroo simulate
  --seed`` takes it.
- **solver**: RK4 at ``solver_step`` (1 ms, one step per sample); ``None`` keeps the model's
  own solver (the paper's model: RK4 at 0.1 ms).

``env.unwrapped.plant_state()`` gives the plant's full state as the ``lqr`` mode reads it, and
:func:`lqr_gain` that mode's gain on it, for a linear policy ``u = −K (x − T z_r)``
(``examples/gym_policies.py``).

>>> import gymnasium, kangaroo.gym
>>> env = gymnasium.make("kangaroo/Leg-v0", duration=0.1)
>>> obs, info = env.reset(seed=1)
>>> obs.shape
(12,)
"""

from __future__ import annotations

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
    """The leg driven by its three muscles over a seeded ISO 8608 road (see the module)."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        model: Optional[Model] = None,
        road: str = "iso8608:class=C",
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
            raise ValueError(f"render_mode={render_mode!r}: LegEnv renders nothing (None)")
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
        super().reset(seed=seed)
        road_seed = int(self.np_random.integers(0, 2**63))
        obs = self._core.reset(road_seed)
        return obs, {"road_seed": road_seed}

    def step(self, action) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        obs, reward, terminated, truncated, why = self._core.step(action)
        return obs, reward, terminated, truncated, ({} if why is None else {"termination": why})


gymnasium.register(id="kangaroo/Leg-v0", entry_point="kangaroo.gym:LegEnv")
