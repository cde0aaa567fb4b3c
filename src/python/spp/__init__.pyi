# Type stubs of the spp package (docs/python.md), for editors and type checkers.
import os
from collections.abc import Callable, Mapping, Sequence
from typing import Any, Optional, Union

import numpy as np
import numpy.typing as npt

Progress = Optional[Callable[[float, float], object]]
PathLike = Union[str, os.PathLike[str]]
SceneLike = Union["Scene", PathLike]

COLUMNS: tuple[str, ...]

class InputError(ValueError):
    origin: str
    line: int
    column: int
    key: str
    message: str

class NumericalFailure(RuntimeError):
    time: float
    state: dict[str, float]

class Table(dict[str, npt.NDArray[Any]]):
    @property
    def columns(self) -> tuple[str, ...]: ...
    def __getattr__(self, name: str) -> npt.NDArray[Any]: ...
    def to_pandas(self) -> Any: ...

class Trajectory(Table):
    t: npt.NDArray[np.float64]
    x: npt.NDArray[np.float64]
    y: npt.NDArray[np.float64]
    v1: npt.NDArray[np.float64]
    v2: npt.NDArray[np.float64]
    S11: npt.NDArray[np.float64]
    S12: npt.NDArray[np.float64]
    v: npt.NDArray[np.float64]
    phi: npt.NDArray[np.float64]
    s: npt.NDArray[np.float64]
    theta: npt.NDArray[np.float64]
    psi: npt.NDArray[np.float64]

class Scene:
    def __init__(self, *, title: Optional[str] = ..., model: Optional[Mapping[str, Any]] = ...,
                 initial: Optional[Mapping[str, Any]] = ...,
                 integrator: Optional[Mapping[str, Any]] = ...,
                 time: Optional[Mapping[str, Any]] = ..., render: Optional[Mapping[str, Any]] = ...,
                 portrait: Optional[Mapping[str, Any]] = ...,
                 basins: Optional[Mapping[str, Any]] = ...) -> None: ...
    def replace(self, **overrides: Any) -> Scene: ...
    def to_toml(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    @property
    def path(self) -> Optional[str]: ...
    @property
    def title(self) -> str: ...
    @property
    def overrides(self) -> list[tuple[str, str]]: ...

def load_scene(path: PathLike, **overrides: Any) -> Scene: ...
def simulate(scene: SceneLike, every: float = ..., *, progress: Progress = ...) -> Trajectory: ...
def classify(scene: SceneLike, *, progress: Progress = ...) -> dict[str, Any]: ...
def basins(scene: SceneLike, samples: Optional[int] = ..., seed: Optional[int] = ..., *,
           threads: int = ..., progress: Progress = ...) -> list[dict[str, Any]]: ...
def sweep(sweep: Union[PathLike, Mapping[str, Any]], *, threads: int = ..., exact: bool = ...,
          table: Optional[PathLike] = ..., progress: Progress = ..., **overrides: Any) -> Table: ...
def continue_branch(scene: SceneLike, param: str, to: float, *, table: Optional[PathLike] = ...,
                    points: Optional[PathLike] = ..., progress: Progress = ...) -> dict[str, Any]: ...
def continue_scan(scan: PathLike, *, table: Optional[PathLike] = ...,
                  points: Optional[PathLike] = ..., progress: Progress = ...,
                  **overrides: Any) -> dict[str, Any]: ...
def render_still(scene: SceneLike, t: float, size: Optional[tuple[int, int]] = ..., *,
                 progress: Progress = ...) -> npt.NDArray[np.uint8]: ...
def render(scene: SceneLike, out_dir: Optional[PathLike] = ..., video: Optional[PathLike] = ...,
           *, force: bool = ..., resume: bool = ..., progress: Progress = ...) -> dict[str, Any]: ...
def portrait(scene: Union[SceneLike, Sequence[SceneLike]], path: PathLike,
             size: Optional[tuple[Union[int, str, None], Union[int, str, None]]] = ...,
             *, dpi: int = ..., scale: float = ...,
             progress: Progress = ...) -> None: ...

def figure(path: PathLike, out: PathLike,
           size: Optional[tuple[Union[int, str, None], Union[int, str, None]]] = ...,
           *, dpi: int = ..., scale: float = ..., progress: Progress = ...) -> None: ...
