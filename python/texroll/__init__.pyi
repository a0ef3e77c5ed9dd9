# Type stubs of the texroll package (python/texroll/__init__.py, src/python.rs).
import os
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Union

import numpy as np
import numpy.typing as npt

__version__: str
READING_KEYS: tuple

class TexrollError(ValueError):
    """Bad input or a failed computation; the message is the CLI's."""

@dataclass
class Profile:
    heights_mm: npt.NDArray[np.float64]
    spacing_mm: float
    start_mm: float
    dropout: npt.NDArray[np.bool_]
    report: Dict[str, Any]
    @property
    def length_m(self) -> float: ...

class Model:
    """A request (tyre, operating point, tread, run) with the tyre models it built kept."""

    def __init__(self, request: Optional[Dict[str, Any]] = None) -> None: ...
    @property
    def request(self) -> Dict[str, Any]: ...
    @property
    def tyres_built(self) -> int: ...
    def rrc(
        self,
        heights_mm: npt.NDArray[np.float64],
        spacing_mm: float,
        start_mm: float = 0.0,
        histories: bool = False,
    ) -> Dict[str, Any]: ...

def default_request() -> Dict[str, Any]: ...
def make_request(
    request: Optional[Dict[str, Any]] = None,
    *,
    speed_kmh: Optional[float] = None,
    load_n: Optional[float] = None,
    segment_m: Optional[float] = None,
    **run: Any,
) -> Dict[str, Any]: ...
def read_profile(source: Union[str, os.PathLike[str], bytes], **reading: Any) -> Profile: ...
def metrics(heights_mm: npt.ArrayLike, spacing_mm: float, *, start_mm: float = 0.0, **texture: Any) -> Dict[str, Any]: ...
def rrc(
    heights_mm: npt.ArrayLike,
    spacing_mm: float,
    *,
    start_mm: float = 0.0,
    speed_kmh: Optional[float] = None,
    load_n: Optional[float] = None,
    request: Optional[Dict[str, Any]] = None,
    histories: bool = False,
    **run: Any,
) -> Dict[str, Any]: ...
def rrc_along(
    heights_mm: npt.ArrayLike,
    spacing_mm: float,
    *,
    segment_m: float = 10.0,
    start_mm: float = 0.0,
    speed_kmh: Optional[float] = None,
    load_n: Optional[float] = None,
    request: Optional[Dict[str, Any]] = None,
    **run: Any,
) -> Dict[str, Any]: ...
def synth(category: str, seed: int, *, length_m: float = 2.8, spacing_mm: float = 0.2) -> npt.NDArray[np.float64]: ...
