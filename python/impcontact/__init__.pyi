# Type stubs of the impcontact package (the attributes of Result are generated at import from
# the library's named values; the common ones are listed, the rest fall to __getattr__).
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Scene = Union[None, str, "os.PathLike[str]"]
Value = Union[float, int, str, bool]

class Error(Exception):
    message: str
    status: int
    def __init__(self, message: str, status: int) -> None: ...

class InputError(Error, ValueError): ...

class SolveError(Error, ArithmeticError):
    result: Optional["Result"]
    estimate: Optional[float]
    def __init__(self, message: str, status: int, result: Optional["Result"] = ...) -> None: ...

class Result:
    @property
    def method(self) -> str: ...
    @property
    def warnings(self) -> Tuple[str, ...]: ...
    @property
    def estimates(self) -> Dict[str, float]: ...
    def values(self) -> Dict[str, float]: ...
    def pressure(self, points: Union[int, npt.ArrayLike] = ...) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    alpha0: float
    beta0: float
    kappa: float
    lam: float
    P_over_PH: float
    a0_over_aH: float
    pstar_max: float
    n: float
    time_s: float
    rcond: float
    a0: float
    a_H: float
    P: float
    P_H: float
    p_max: float
    p_H_max: float
    error_estimate_lam: float
    error_estimate_a0: float
    error_estimate_p_max: float
    a0_flat_layer: float
    def __getattr__(self, name: str) -> float: ...

class Table(Dict[str, np.ndarray]):
    def __getattr__(self, name: str) -> np.ndarray: ...

def keys() -> List[Tuple[str, str, str, Tuple[str, ...]]]: ...
def quantities() -> List[Tuple[str, str]]: ...
def solve(scene: Scene = ..., **keys: Value) -> Result: ...
def batch(cases: Union[Iterable[Mapping[str, Any]], Mapping[str, Sequence[Any]], Any], jobs: int = ...,
          scene: Scene = ..., **keys: Value) -> Table: ...
def sweep(key: str, values: Iterable[Value], scene: Scene = ..., **keys: Value) -> Table: ...
