"""Argument checks and the array/scalar return convention shared by the physics modules."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pycolloid.errors import PycolloidError

FloatArray = NDArray[np.float64]
#: What the vectorised functions return: ``np.float64`` for scalar input, else an array.
Floats = float | FloatArray
#: Array input of the vectorised functions (their overloads return FloatArray for it, float for a float).
ArrayInput = NDArray[Any] | Sequence[float] | Sequence[Sequence[float]]

# --- input handling ------------------------------------------------------------


def _separation(h: ArrayLike) -> FloatArray:
    """h as a float array; every value must be finite and > 0."""
    arr = np.asarray(h, dtype=float)
    if not np.all(np.isfinite(arr) & (arr > 0.0)):
        bad = arr[~(np.isfinite(arr) & (arr > 0.0))].ravel()[0]
        raise PycolloidError(f"separation h must be finite and > 0 m, got {bad!r}")
    return arr


def _out(arr: FloatArray) -> Floats:
    """Return np.float64 for 0-d results, the array otherwise."""
    return arr[()] if arr.ndim == 0 else arr


def _positive(name: str, value: float, allow_inf: bool = False) -> float:
    v = float(value)
    if not (v > 0.0 and (math.isfinite(v) or allow_inf)):
        raise PycolloidError(f"{name} must be {'' if allow_inf else 'finite and '}> 0, got {value!r}")
    return v


def _finite(name: str, value: float) -> float:
    v = float(value)
    if not math.isfinite(v):
        raise PycolloidError(f"{name} must be finite, got {value!r}")
    return v


def _model(argument: str, name: str, accepted: tuple[str, ...]) -> str:
    if name not in accepted:
        raise PycolloidError(f"{argument} model {name!r} is not known; accepted: {', '.join(accepted)}")
    return name
