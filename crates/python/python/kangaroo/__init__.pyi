"""Type stubs of the kangaroo package (see the module docstring for the overview)."""

import os
from typing import Any, Dict, Iterator, List, Optional, Protocol, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

PathLike = Union[str, os.PathLike[str]]
FloatArray = npt.NDArray[np.float64]

CHANNELS: List[str]
MEASUREMENTS: List[str]
MODES: List[str]
STOP_CHECK_SAMPLES: int
__version__: str

class ModelError(ValueError):
    key: Optional[str]
    value: Optional[str]
    allowed: Optional[str]
    suggestion: Optional[str]

class RunError(RuntimeError):
    t: Optional[float]

class Model:
    def __init__(self) -> None: ...
    @staticmethod
    def from_file(path: PathLike) -> Model: ...
    @staticmethod
    def from_toml(path: PathLike) -> Model: ...
    @staticmethod
    def half_car() -> Model: ...
    @property
    def is_vehicle(self) -> bool: ...
    def set(self, key: str, value: Union[bool, int, float, str, Sequence[Any]]) -> Model: ...
    @property
    def sets(self) -> List[str]: ...
    def resolved(self) -> Dict[str, Any]: ...
    def to_toml(self) -> str: ...
    def modes(self) -> Dict[str, Any]: ...
    def allocation(self) -> Dict[str, Any]: ...

class Controller(Protocol):
    def update(self, t: float, measurements: Dict[str, float]) -> Sequence[float]: ...

class Result:
    summary: Dict[str, Any]
    @property
    def t(self) -> FloatArray: ...
    @property
    def channels(self) -> List[str]: ...
    @property
    def metrics(self) -> Dict[str, Any]: ...
    @property
    def channel_stats(self) -> Dict[str, Dict[str, float]]: ...
    def __getitem__(self, name: str) -> FloatArray: ...
    def __contains__(self, name: object) -> bool: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_pandas(self) -> Any: ...

def simulate(
    model: Optional[Model] = ...,
    road: str = ...,
    speed_kmh: float = ...,
    duration: float = ...,
    mode: str = ...,
    seed: Optional[int] = ...,
    record_every: int = ...,
    controller: Optional[Controller] = ...,
    allow_unstable: bool = ...,
    seat: Optional[Sequence[float]] = ...,
) -> Result: ...
def road(
    spec: str,
    speed_kmh: float = ...,
    duration: float = ...,
    seed: Optional[int] = ...,
    dt: float = ...,
) -> Dict[str, FloatArray]: ...
def compare(
    model: Optional[Model] = ...,
    road: str = ...,
    speed_kmh: float = ...,
    duration: float = ...,
    seed: Optional[int] = ...,
    systems: Union[str, Sequence[str]] = ...,
    threads: Optional[int] = ...,
    out: Optional[PathLike] = ...,
) -> Dict[str, Any]: ...
class Response:
    raw: Dict[str, Any]
    f_hz: FloatArray
    @property
    def systems(self) -> List[str]: ...
    def __getitem__(self, system: str) -> Dict[str, FloatArray]: ...
    def to_pandas(self) -> Any: ...

def response(
    model: Optional[Model] = ...,
    systems: Union[str, Sequence[str]] = ...,
    f_min: float = ...,
    f_max: float = ...,
    points: int = ...,
    freqs: Optional[Sequence[float]] = ...,
    amplitude: float = ...,
    sweep: str = ...,
    threads: Optional[int] = ...,
    model_solver: bool = ...,
    frequency_axis: str = ...,
    out: Optional[PathLike] = ...,
) -> Response: ...
def reproduce(
    out: PathLike,
    model: Optional[Model] = ...,
    quick: bool = ...,
    threads: Optional[int] = ...,
    model_solver: bool = ...,
    resume: bool = ...,
    sweep: Optional[str] = ...,
) -> Dict[str, Any]: ...
def ensemble(
    out: PathLike,
    model: Optional[Model] = ...,
    road: str = ...,
    count: int = ...,
    seed_start: int = ...,
    modes: Union[str, Sequence[str]] = ...,
    grid: Sequence[str] = ...,
    speed_kmh: float = ...,
    duration: float = ...,
    shard: Optional[str] = ...,
    threads: int = ...,
    resume: bool = ...,
    allow_unstable: bool = ...,
) -> Dict[str, Any]: ...
class Evaluation:
    shape: Tuple[int, int, int]
    seeds: List[Optional[int]]
    modes: List[str]
    failed: List[Tuple[int, int, int, str]]
    rhs_evaluations: npt.NDArray[np.uint64]
    wall_time_s: float
    @property
    def metrics(self) -> List[str]: ...
    def __getitem__(self, name: str) -> FloatArray: ...
    def __contains__(self, name: object) -> bool: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_pandas(self) -> Any: ...

def evaluate(
    models: Sequence[Model],
    road: str = ...,
    seeds: Optional[Sequence[int]] = ...,
    speed_kmh: float = ...,
    duration: float = ...,
    modes: Union[str, Sequence[str]] = ...,
    threads: int = ...,
    allow_unstable: bool = ...,
) -> Evaluation: ...
def merge(dirs: Sequence[PathLike], out: PathLike) -> int: ...
