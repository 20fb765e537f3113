"""The PAM bionic kangaroo-leg suspension simulator, from Python.

The engine is the Rust library behind the ``kangaroo`` command line; every run here gives the
same numbers as the same run there.

>>> import kangaroo
>>> model = kangaroo.Model().set("leg.tyre.stiffness", 2.5e5)
>>> r = kangaroo.simulate(model, road="iso8608:class=D", speed_kmh=60, duration=1, mode="pid", seed=1)
>>> r["body_acc_mps2"].shape
(1001,)

- :class:`Model`: the paper's model, ``Model.half_car()`` the embedded half car,
  ``Model.from_file(path)`` (a TOML or JSON model file;
  ``Model.from_toml`` is an alias of it), ``model.set(key, value)``
  (the keys, validation and did-you-mean of ``--set``), ``model.resolved()``, ``model.modes()``,
  ``model.allocation()`` (how a body force is shared between the three lines).
- :func:`simulate`: one run; a :class:`Result` with ``t``, every channel by its
  ``trajectory.csv`` name, ``metrics`` (the run metrics of ``summary.json``),
  ``channel_stats`` (each channel's min, max, mean and RMS), ``summary`` (the content of
  ``summary.json``), ``to_pandas()``.
  ``controller=obj`` runs a controller written in Python: ``obj.update(t, measurements)``
  returns ``[f_foot, f_calf, f_thigh]`` [N] once per controller sample.
- :func:`evaluate`: many models (the points of a parameter sweep) on the seeds of a road in
  each mode, their run metrics as numpy arrays ``[model, seed, mode]``; runs of models of one
  structure share SIMD lanes, each the run :func:`simulate` makes.
- :func:`road`: a road profile as numpy arrays.
- :func:`compare`: systems side by side on one road, as ``kangaroo compare``.
- :func:`response`: the stepped-sine frequency response of systems, as ``kangaroo response``;
  a :class:`Response` with numpy arrays per system.
- :func:`reproduce`: every table and figure of the paper's section 5 into a directory, as
  ``kangaroo reproduce``.
- :func:`ensemble` / :func:`merge`: a study or one shard of it, as ``kangaroo ensemble``;
  ``kangaroo.dask.ensemble(client, ...)`` spreads the shards over a Dask cluster.
- ``kangaroo.gym.LegEnv`` (``gymnasium.make("kangaroo/Leg-v0")``, needs ``gymnasium``): the leg
  driven by an agent through its three muscles, one controller sample per step, on a seeded
  ISO 8608 road, with a ride-comfort, road-holding and travel reward.

Errors are :class:`ModelError` (a ``ValueError``; attributes ``key``, ``value``, ``allowed``,
``suggestion``) and :class:`RunError` (a ``RuntimeError``; attribute ``t``). Arguments are
taken as given, never converted: a flag must be a ``bool`` (not a str or an int), a whole
number an ``int`` (not a float, not a bool), a number an ``int`` or ``float`` (not a bool or a
str), each a ``TypeError`` naming the argument otherwise; a path must not be empty (``"."`` is
the current directory). Ctrl-C stops a
run within 0.1 s of simulated time (``STOP_CHECK_SAMPLES`` controller samples); in a batch
(:func:`compare`, :func:`response`, :func:`reproduce`, :func:`ensemble`, :func:`evaluate`) it starts no further run
and raises ``KeyboardInterrupt`` once the runs in flight are done (an interrupted study or
reproduction resumes with ``resume=True``).
"""

from __future__ import annotations

import os
import warnings
from typing import Any, Dict, Iterator, List, Optional, Sequence, Union

import numpy as np

from . import _kangaroo
from ._kangaroo import (
    CHANNELS,
    MEASUREMENTS,
    MODES,
    STOP_CHECK_SAMPLES,
    Model,
    ModelError,
    RunError,
    __version__,
)

__all__ = [
    "CHANNELS",
    "MEASUREMENTS",
    "MODES",
    "STOP_CHECK_SAMPLES",
    "Model",
    "ModelError",
    "compare",
    "reproduce",
    "response",
    "Response",
    "Result",
    "RunError",
    "ensemble",
    "evaluate",
    "Evaluation",
    "merge",
    "road",
    "simulate",
    "vehicle_response",
]

PathLike = Union[str, "os.PathLike[str]"]


class Result:
    """One run: every recorded channel as a numpy array and the run's summary.

    ``result["body_acc_mps2"]`` is a channel by its ``trajectory.csv`` name (SI units, the
    unit in the name, angles in degrees); ``result.t`` is time [s]; ``result.summary`` is the
    content of ``summary.json`` (run metrics, channel statistics, the resolved model and
    scenario, the static balance, events, solver work); ``result.metrics`` its run metrics
    (ride comfort, road holding, working space, energy: ``summary["metrics"]``, what
    ``kangaroo simulate`` writes there); ``result.channel_stats`` its per-channel min, max,
    mean and RMS (``summary["channels"]``).
    """

    def __init__(self, channels: Dict[str, np.ndarray], summary: Dict[str, Any]):
        self._channels = channels
        self.summary: Dict[str, Any] = summary

    @property
    def t(self) -> np.ndarray:
        """Time of each recorded row [s]."""
        return self._channels["t_s"]

    @property
    def channels(self) -> List[str]:
        """The channel names, in ``trajectory.csv`` column order."""
        return list(self._channels)

    @property
    def metrics(self) -> Dict[str, Any]:
        """The run metrics, ``summary["metrics"]``: the same names and numbers ``kangaroo
        simulate`` writes under ``metrics`` in ``summary.json`` and ``kangaroo ensemble`` as
        the columns of ``runs.csv`` (ISO 2631-1 ride comfort such as
        ``body_acc_wk_rms_mps2`` and ``comfort_band``, road holding such as
        ``dynamic_tyre_load_rms_n``, working space such as ``suspension_deflection_rms_m``
        and ``stop_contact_s`` per joint, energy and air use), accumulated at every
        controller sample whatever ``record_every``.

        A metric the run does not have is ``None``, ``summary.json``'s ``null``: the valve
        metrics (``peak_mass_flow_kgps``, ``valve_saturated_fraction`` and its per-muscle
        ``foot_``/``calf_``/``thigh_valve_saturated_fraction``, ``supply_pressure_min_pa``)
        unless ``pam.dynamics`` is ``"valve"``, and ``energy_per_km_wh`` at no speed. In the
        arrays of :func:`evaluate` the same absence is NaN.

        Until the rename this name held the per-channel statistics, now
        :attr:`channel_stats`.
        """
        return self.summary["metrics"]

    @property
    def channel_stats(self) -> Dict[str, Dict[str, float]]:
        """Min, max, mean and RMS of every recorded channel, by channel name
        (``summary["channels"]``), e.g. ``result.channel_stats["body_acc_mps2"]["rms"]``."""
        return self.summary["channels"]

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._channels[name]
        except KeyError:
            import difflib

            near = difflib.get_close_matches(name, self._channels, n=1)
            hint = f" (did you mean `{near[0]}`?)" if near else ""
            raise KeyError(f"no channel `{name}`{hint}; channels: {', '.join(self._channels)}") from None

    def __contains__(self, name: object) -> bool:
        return name in self._channels

    def __iter__(self) -> Iterator[str]:
        return iter(self._channels)

    def __len__(self) -> int:
        return len(self.t)

    def to_pandas(self):
        """The channels as a ``pandas.DataFrame`` indexed by time (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Result.to_pandas needs pandas: pip install pandas") from e
        df = pd.DataFrame({k: v for k, v in self._channels.items() if k != "t_s"}, index=self.t)
        df.index.name = "t_s"
        return df

    def __repr__(self) -> str:
        return f"<kangaroo.Result mode={self.summary['mode']!r} rows={len(self)} channels={len(self._channels)}>"


def simulate(
    model: Optional[Model] = None,
    road: str = "flat",
    speed_kmh: float = 36.0,
    duration: float = 5.0,
    mode: str = "passive",
    seed: Optional[int] = None,
    record_every: int = 1,
    controller: Any = None,
    allow_unstable: bool = False,
    seat: Optional[Sequence[float]] = None,
) -> Result:
    """Runs one simulation, as ``kangaroo simulate`` does, and returns a :class:`Result`.

    model: a :class:`Model` (default: the paper's model). road: a road spec
    (``kind:key=value,...``, as ``--road``). speed_kmh: vehicle speed [km/h]. duration:
    simulated time [s]. mode: a controller mode (one of ``MODES``), unless ``controller`` is
    given. seed: the seed of a random road. record_every: record every n-th controller sample.
    controller: an object with ``update(t, measurements) -> [f_foot, f_calf, f_thigh]`` [N],
    called once per controller sample with a dict of ``MEASUREMENTS`` (SI units: the body's
    and wheel's motion, each muscle's actual gauge pressure ``foot_pam_pressure_pa`` … and the
    supply's ``supply_pressure_pa``); the forces are held until the next sample and realised by
    the muscles as in the built-in active modes (under ``pam.dynamics = "valve"`` as the
    set-points of the muscles' pressure loops). allow_unstable: run a model without a stable static equilibrium.

    A half car (``Model.half_car()``, or a model with a ``[vehicle]`` section) runs as
    ``kangaroo --vehicle half-car simulate`` does, in ``mode`` ``"passive"``, ``"lqr"`` (the
    centralised regulator on the whole half-car state), ``"preview-lqr"`` (that regulator with
    the rear wheel's road previewed from the front's), or ``"fuzzy"``, ``"pid"``,
    ``"skyhook"``, ``"groundhook"``, ``"hybrid"`` at each kangaroo corner: its channels are those of that command's
    ``trajectory.csv`` (``front_road_z_m`` … ``rear_deflection_m``), its metrics the half
    vehicle's (``seat_acc_wk_rms_mps2``, ``pitch_acc_we_rms_radps2``, …, and under control the
    actuators' ``actuator_force_rms_n`` …); ``seat`` is the seat's ``(x, z)`` [m] forward of and
    above the CG (default ``(0.25, 0.3)``). Another mode or a controller is refused for it, and
    Ctrl-C is honoured when the run ends.

    The GIL is released while the run integrates (a Python controller takes it for each of
    its calls). Bad input raises :class:`ModelError`, a failed run :class:`RunError`, an
    exception raised by ``controller.update`` is re-raised as it was.
    """
    if model is None:
        model = Model()
    channels, summary = _kangaroo.simulate(
        model, road, speed_kmh, duration, mode, seed, record_every, controller, allow_unstable, seat,
    )
    return Result(channels, summary)


def road(
    spec: str,
    speed_kmh: float = 60.0,
    duration: float = 20.0,
    seed: Optional[int] = None,
    dt: float = 1e-3,
) -> Dict[str, np.ndarray]:
    """A road profile as seen at ``speed_kmh``, sampled every ``dt`` seconds over ``duration``.

    Returns numpy arrays ``t_s``, ``x_m``, ``z_m``, ``vz_mps``, ``az_mps2`` (the columns of
    ``kangaroo road``).
    """
    return _kangaroo.road(spec, speed_kmh, duration, seed, dt)


def compare(
    model: Optional[Model] = None,
    road: str = "iso8608:class=C",
    speed_kmh: float = 60.0,
    duration: float = 10.0,
    seed: Optional[int] = None,
    systems: Union[str, Sequence[str]] = "passive,fuzzy,pid,quarter-car",
    threads: Optional[int] = None,
    out: Optional[PathLike] = None,
) -> Dict[str, Any]:
    """The leg in several modes and the quarter car on one road, as ``kangaroo compare``.

    systems: leg modes (``MODES``) and ``quarter-car``, the first the reference of the ratios.
    Returns the content of ``compare.json`` (the road, speed and duration, and per system its
    metrics and their ratios to the first); writes the CLI's files into ``out`` when given.
    """
    if model is None:
        model = Model()
    if not isinstance(systems, str):
        systems = ",".join(systems)
    return _kangaroo.compare(model, road, speed_kmh, duration, seed, systems, threads, out)


class Response:
    """A frequency response: per system, the swept ratios at every frequency as numpy arrays.

    ``response.f_hz`` are the frequencies [Hz]; ``response["passive"]`` is a dict of arrays
    ``h_a`` (body acceleration over road acceleration), ``h_d`` (suspension deflection over road
    displacement), ``h_z`` (body displacement over road displacement), ``tyre_load_n_per_m``
    (dynamic tyre load RMS over road displacement RMS) and ``simulated_s``, and, for a linear
    system, the exact linearised values as ``exact_h_a`` and so on. ``response.raw`` is the
    content of ``response.json``.
    """

    _SWEPT = {"h_a": "body_acc", "h_d": "deflection", "h_z": "body_z",
              "tyre_load_n_per_m": "tyre_load", "simulated_s": "simulated_s"}

    def __init__(self, raw: Dict[str, Any]):
        self.raw: Dict[str, Any] = raw
        self.f_hz = np.asarray(raw["f_hz"], dtype=float)
        self._systems: Dict[str, Dict[str, np.ndarray]] = {}
        for s in raw["systems"]:
            arrays = {k: np.array([p[field] for p in s["points"]], dtype=float)
                      for k, field in self._SWEPT.items()}
            if s["exact"] is not None:
                for k in ("h_a", "h_d", "h_z", "tyre_load_n_per_m"):
                    arrays["exact_" + k] = np.array(
                        [np.nan if e is None else e[k] for e in s["exact"]], dtype=float)
            self._systems[s["system"]] = arrays

    @property
    def systems(self) -> List[str]:
        """The systems, in the order swept."""
        return list(self._systems)

    def __getitem__(self, system: str) -> Dict[str, np.ndarray]:
        try:
            return self._systems[system]
        except KeyError:
            raise KeyError(f"no system `{system}`; systems: {', '.join(self._systems)}") from None

    def to_pandas(self):
        """One ``pandas.DataFrame`` indexed by (system, f_hz) (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Response.to_pandas needs pandas: pip install pandas") from e
        frames = [pd.DataFrame(a, index=pd.Index(self.f_hz, name="f_hz")).assign(system=name)
                  for name, a in self._systems.items()]
        return pd.concat(frames).set_index("system", append=True).reorder_levels(["system", "f_hz"])

    def __repr__(self) -> str:
        return f"<kangaroo.Response systems={self.systems} frequencies={len(self.f_hz)}>"


def response(
    model: Optional[Model] = None,
    systems: Union[str, Sequence[str]] = "passive,fuzzy,pid,quarter-car",
    f_min: float = 0.1,
    f_max: float = 25.0,
    points: int = 60,
    freqs: Optional[Sequence[float]] = None,
    amplitude: float = 0.01,
    sweep: str = "steady",
    threads: Optional[int] = None,
    model_solver: bool = False,
    frequency_axis: str = "log",
    out: Optional[PathLike] = None,
) -> Response:
    """The stepped-sine frequency response of ``systems``, as ``kangaroo response``.

    systems: leg modes (``MODES``) and ``quarter-car``. The frequencies are ``points``
    log-spaced from ``f_min`` to ``f_max`` [Hz], or ``freqs``. amplitude: road amplitude A [m]
    of z = A sin 2πft (Eq. 16). sweep: ``steady`` (from the linearised periodic steady state
    until the RMS has converged) or ``paper`` (transient dropped, K = 10 periods).
    model_solver: integrate with the model's solver instead of RK4 at the controller period.
    Writes the CLI's files into ``out`` when given (plots with a ``log`` or ``linear``
    ``frequency_axis``). Returns a :class:`Response`.
    """
    if model is None:
        model = Model()
    if not isinstance(systems, str):
        systems = ",".join(systems)
    if frequency_axis not in ("log", "linear"):
        raise ModelError(f"`frequency_axis` = {frequency_axis!r} is not allowed: expected `log` or `linear`")
    raw = _kangaroo.response(
        model, systems, f_min, f_max, points, freqs, amplitude, sweep, threads, model_solver,
        frequency_axis == "linear", out,
    )
    return Response(raw)


def vehicle_response(
    model: Optional[Model] = None,
    speed_kmh: float = 60.0,
    f_min: Optional[float] = None,
    f_max: Optional[float] = None,
    points: Optional[int] = None,
    freqs: Optional[Sequence[float]] = None,
    seat: Sequence[float] = (0.25, 0.3),
) -> Dict[str, "np.ndarray"]:
    """The half car's bounce and pitch transmissibility, as ``kangaroo --vehicle half-car
    response``: exact for the linearised passive half car, per metre of one road under both
    wheels at ``speed_kmh`` (the rear meets the road the front met wheelbase/speed earlier).

    model: a half car (default ``Model.half_car()``). The frequencies are ``points`` (default
    60) log-spaced from ``f_min`` (0.1) to ``f_max`` (25) [Hz], or ``freqs``, in (0, 1e4] Hz.
    seat: ``(x, z)`` [m] forward of and above the CG. Returns a dict of arrays: ``f_hz``,
    ``heave_m_per_m``, ``pitch_rad_per_m``, ``seat_acc_z_mps2_per_m``,
    ``front_``/``rear_tyre_load_n_per_m`` and heave and pitch to the front or the rear wheel's
    road alone. A half car that folds is refused.
    """
    if model is None:
        model = Model.half_car()
    return _kangaroo.vehicle_response(model, speed_kmh, f_min, f_max, points, freqs, seat)


def reproduce(
    out: PathLike,
    model: Optional[Model] = None,
    quick: bool = False,
    threads: Optional[int] = None,
    model_solver: bool = False,
    resume: bool = False,
    sweep: Optional[str] = None,
) -> Dict[str, Any]:
    """Every case of the paper's section 5 into the directory ``out``, as ``kangaroo
    reproduce``: tables, curves, figures and ``report.md`` / ``report.html`` beside the
    paper's values.

    quick: the reduced grid of ``--quick``. model_solver: the model's own solver instead of
    RK4 at the controller period. resume: reuse the runs an interrupted reproduction of the
    same model and settings kept in ``out/.cache``. sweep: ``steady`` (default) or ``paper``,
    how each frequency of Fig. 13 is simulated. Returns ``jobs``, ``resumed``,
    ``wall_time_s``, ``files``, ``config`` (the settings in words) and ``dir``.
    """
    if model is None:
        model = Model()
    return _kangaroo.reproduce(model, out, quick, threads, model_solver, resume, sweep)


def ensemble(
    out: PathLike,
    model: Optional[Model] = None,
    road: str = "iso8608:class=D",
    count: int = 100,
    seed_start: int = 1,
    modes: Union[str, Sequence[str]] = "passive,fuzzy,pid",
    grid: Sequence[str] = (),
    speed_kmh: float = 60.0,
    duration: float = 10.0,
    shard: Optional[str] = None,
    threads: int = 0,
    resume: bool = False,
    allow_unstable: bool = False,
) -> Dict[str, Any]:
    """Runs a study into the directory ``out``, as ``kangaroo ensemble`` does.

    Writes ``runs.csv``, ``timing.csv``, ``plan.json``, ``distribution.csv`` and
    ``distribution.json``. ``shard="i/n"`` runs only the runs with ``index % n == i`` (merge the
    shards with :func:`merge`); ``grid`` holds axes ``"dotted.key=v1,v2,..."``; ``threads`` 0 is
    one per core; ``resume`` keeps the complete rows an interrupted study left;
    ``allow_unstable`` runs grid points whose start is not a stable equilibrium (refused
    otherwise, with :class:`ModelError` naming the point). Returns what the study did
    (``runs``, ``resumed``, ``failed``, ``wall_time_s``, ``rhs_evaluations``, ``dir``). The GIL
    is released during the study; Ctrl-C starts no further run and raises
    ``KeyboardInterrupt`` once the runs in flight are done, leaving the complete rows for
    ``resume=True``.

    A half car (``Model.half_car()``, or a model with a ``[vehicle]`` section) runs as
    ``kangaroo --vehicle half-car ensemble`` does: each run as :func:`simulate` runs it at the
    default seat, in ``modes`` a half car takes, with the vehicle's metrics.
    """
    if model is None:
        model = Model()
    if not isinstance(modes, str):
        modes = ",".join(modes)
    return _kangaroo.ensemble(
        model, out, road, count, seed_start, modes, list(grid), speed_kmh, duration, shard,
        threads, resume, allow_unstable,
    )


class Evaluation:
    """The runs of :func:`evaluate`. ``ev[name]`` is the run metric ``name`` as an array of
    shape ``(models, seeds, modes)``, NaN where the run failed or has no such metric (the
    valve metrics unless ``pam.dynamics`` is ``"valve"``, which :attr:`Result.metrics` gives as
    ``None``). The metrics are the study
    commands' ``runs.csv`` columns (``kangaroo ensemble``): those of ``summary.json``
    ``metrics``, each bump stop's contact time as ``stop_contact_s.<joint>``, and
    ``muscle_saturated_fraction`` (the time share the muscles' commands were clipped, over the
    muscles); ``metrics`` lists them, ``iter(ev)`` goes over them.

    ``seeds`` and ``modes`` are the axes (a seed is ``None`` for a road that is not random);
    ``failed`` lists the failed runs as ``(model, seed, mode, why)`` with *indices* into the
    axes, so ``ev[name][m, s, k]`` is NaN for each; ``rhs_evaluations`` is each run's number of
    right-hand-side evaluations (0 for a failed run); ``wall_time_s`` the batch's wall time."""

    def __init__(self, raw: Dict[str, Any]):
        shape = tuple(raw["shape"])
        self._metrics = {k: np.asarray(v).reshape(shape) for k, v in raw["metrics"].items()}
        self.shape = shape
        self.seeds: List[Optional[int]] = list(raw["seeds"])
        self.modes: List[str] = list(raw["modes"])
        self.failed = [tuple(f) for f in raw["failed"]]
        self.rhs_evaluations = np.asarray(raw["rhs_evaluations"]).reshape(shape)
        self.wall_time_s = float(raw["wall_time_s"])

    @property
    def metrics(self) -> List[str]:
        """The metric names, in ``runs.csv`` column order."""
        return list(self._metrics)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self._metrics[name]
        except (KeyError, TypeError):
            raise KeyError(
                f"no metric {name!r}; the metrics are: {', '.join(self._metrics)}"
            ) from None

    def __contains__(self, name: object) -> bool:
        return name in self._metrics

    def __iter__(self) -> Iterator[str]:
        return iter(self._metrics)

    def __len__(self) -> int:
        return len(self._metrics)

    def to_pandas(self):
        """One row per run: ``model`` (its index), ``seed``, ``mode`` and every metric (needs
        pandas)."""
        import pandas as pd

        m, s, k = np.meshgrid(
            np.arange(self.shape[0]),
            np.arange(self.shape[1]),
            np.arange(self.shape[2]),
            indexing="ij",
        )
        data = {
            "model": m.ravel(),
            "seed": [self.seeds[i] for i in s.ravel()],
            "mode": [self.modes[i] for i in k.ravel()],
        }
        data.update({n: v.ravel() for n, v in self._metrics.items()})
        return pd.DataFrame(data)

    def __repr__(self) -> str:
        return (
            f"Evaluation({self.shape[0]} models × {len(self.seeds)} seeds × "
            f"{len(self.modes)} modes, {len(self.failed)} failed)"
        )


def evaluate(
    models: Sequence[Model],
    road: str = "iso8608:class=C",
    seeds: Optional[Sequence[int]] = None,
    speed_kmh: float = 60.0,
    duration: float = 10.0,
    modes: Union[str, Sequence[str]] = "passive",
    threads: int = 0,
    allow_unstable: bool = False,
) -> Evaluation:
    """Runs every model on every seed of ``road`` in every mode, as a design study does
    (``kangaroo sensitivity``, ``kangaroo tune``): in parallel on ``threads`` threads (0: one
    per core) and in SIMD lanes, the runs of models that differ in springs, dampers, masses,
    tyre, stops, muscles or controller gains sharing them; each run's metrics are those of
    :func:`simulate` on the same model, road, seed, speed and mode (whose defaults differ:
    ``simulate`` drives a flat road at 36 km/h for 5 s). Nothing is recorded.

    ``seeds``: the road seeds every model runs (a list, ``range`` or integer array), replacing
    the seed of a random road; ``None`` runs the road as given (its own seed, or a road that is
    not random). ``modes``: a list or a comma-separated string of ``MODES``.

    ``Model.set`` changes a model in place, so build each point of a sweep from its own
    ``Model()`` (or ``copy.copy(base)``); the same model object twice in ``models`` is
    warned about. A model whose start is not an exact, stable equilibrium has its runs in
    ``failed`` unless ``allow_unstable``. Returns an :class:`Evaluation`; e.g.
    ``np.nanmean(ev["body_acc_wk_rms_mps2"], axis=1)`` is each model's mean over the seeds in
    each mode. A half car (``Model.half_car()``) runs as :func:`simulate` runs it, with the
    vehicle's metrics (``seat_vibration_total_mps2``, …). The GIL is released; Ctrl-C starts
    no further block of runs and raises ``KeyboardInterrupt`` once the runs in flight are
    done."""
    if isinstance(models, Model):
        raise TypeError("models is one kangaroo.Model: give a list of them, e.g. [model]")
    models = list(models)
    for i, m in enumerate(models):
        if not isinstance(m, Model):
            raise TypeError(f"models[{i}] is a {type(m).__name__}, not a kangaroo.Model")
    ids = [id(m) for m in models]
    if len(set(ids)) < len(ids):
        first = next(i for i, x in enumerate(ids) if ids.count(x) > 1)
        warnings.warn(
            f"models[{first}] is in the list more than once (the same object: Model.set changes "
            "a model in place); its runs repeat. Build each point from its own Model() or "
            "copy.copy(base).",
            stacklevel=2,
        )
    if isinstance(modes, str):
        modes = [m.strip() for m in modes.split(",")]
    elif modes is None:
        raise TypeError("modes is None: give a mode name, a comma-separated string or a list")
    modes = list(modes)
    if seeds is not None:
        if isinstance(seeds, (str, bytes)):
            raise TypeError(f"seeds is the string {seeds!r}: give a list of integers, e.g. [1, 2, 3]")
        seeds = list(seeds)
    raw = _kangaroo.evaluate(models, road, seeds, speed_kmh, duration, modes, threads, allow_unstable)
    return Evaluation(raw)


def merge(dirs: Sequence[PathLike], out: PathLike) -> int:
    """Merges shard directories into ``out``, as ``kangaroo ensemble --merge``; returns the
    number of runs."""
    return _kangaroo.merge(list(dirs), out)
