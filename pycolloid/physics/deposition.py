"""Deposition of Brownian particles onto a channel wall: the Leveque solution."""

from __future__ import annotations

import math
from typing import overload

import numpy as np
from numpy.typing import ArrayLike

from pycolloid.errors import PycolloidError
from pycolloid.physics._validation import (
    ArrayInput,
    FloatArray,
    Floats,
    _finite,
    _out,
    _positive,
)

# --- deposition in channel flow: the Leveque solution (issue 9, item 4) ---------------

#: 1/(9^(1/3) Gamma(4/3)) = 0.5384: j = LEVEQUE_CONSTANT n_inf D^(2/3) gamma^(1/3) x^(-1/3).
LEVEQUE_CONSTANT: float = 1.0 / (9.0 ** (1.0 / 3.0) * math.gamma(4.0 / 3.0))


def _distance_along_wall(x: ArrayLike) -> FloatArray:
    arr = np.asarray(x, dtype=float)
    ok = np.isfinite(arr) & (arr > 0.0)
    if not np.all(ok):
        raise PycolloidError(
            f"distance x from the leading edge of the absorbing wall must be finite and > 0 m, "
            f"got {arr[~ok].ravel()[0]!r}"
        )
    return arr


@overload
def poiseuille_profile(y: float, gap: float, mean_velocity: float) -> float: ...
@overload
def poiseuille_profile(y: ArrayInput, gap: float, mean_velocity: float) -> FloatArray: ...
@overload
def poiseuille_profile(y: ArrayLike, gap: float, mean_velocity: float) -> Floats: ...
def poiseuille_profile(y: ArrayLike, gap: float, mean_velocity: float) -> Floats:
    """Plane Poiseuille velocity u(y) = 6 U_mean (y/G)(1 - y/G) [m/s], y from the wall at y = 0 to G."""
    y = np.asarray(y, dtype=float)
    return 6.0 * mean_velocity * y * (gap - y) / _positive("gap", gap) ** 2


def poiseuille_wall_shear_rate(mean_velocity: float, gap: float) -> float:
    """Wall shear rate gamma = 6 U_mean / gap [1/s] of plane Poiseuille flow.

    u(y) = 6 U_mean (y/G)(1 - y/G) between plates a gap G apart: du/dy at y = 0.
    """
    return 6.0 * abs(_finite("mean_velocity", mean_velocity)) / _positive("gap", gap)


@overload
def leveque_flux(x: float, n_inf: float, D: float, shear_rate: float) -> float: ...
@overload
def leveque_flux(x: ArrayInput, n_inf: float, D: float, shear_rate: float) -> FloatArray: ...
@overload
def leveque_flux(x: ArrayLike, n_inf: float, D: float, shear_rate: float) -> Floats: ...
def leveque_flux(x: ArrayLike, n_inf: float, D: float, shear_rate: float) -> Floats:
    """Deposition flux j(x) = 0.5384 n_inf D^(2/3) gamma^(1/3) x^(-1/3) [1/(m^2 s)] (Leveque 1928).

    Convective diffusion in the linear shear u = gamma y next to a perfectly
    absorbing wall (n = 0 there) that starts at x = 0, n = n_inf [1/m^3]
    upstream and far away; 0.5384 = 1/(9^(1/3) Gamma(4/3)) (LEVEQUE_CONSTANT).
    D is the Stokes-Einstein diffusivity, gamma the wall shear rate
    (poiseuille_wall_shear_rate in a channel). Valid where leveque_peclet
    >> 1 and leveque_thickness << gap (see leveque_peclet); point particles
    without wall hydrodynamics, gravity or colloidal forces.
    """
    xx = _distance_along_wall(x)
    return _out(
        LEVEQUE_CONSTANT
        * _positive("n_inf", n_inf)
        * _positive("D", D) ** (2.0 / 3.0)
        * _positive("shear_rate", shear_rate) ** (1.0 / 3.0)
        * xx ** (-1.0 / 3.0)
    )


@overload
def leveque_thickness(x: float, D: float, shear_rate: float) -> float: ...
@overload
def leveque_thickness(x: ArrayInput, D: float, shear_rate: float) -> FloatArray: ...
@overload
def leveque_thickness(x: ArrayLike, D: float, shear_rate: float) -> Floats: ...
def leveque_thickness(x: ArrayLike, D: float, shear_rate: float) -> Floats:
    """Concentration boundary-layer thickness delta(x) = (9 D x / gamma)^(1/3) [m] of the Leveque solution.

    n/n_inf = P(1/3, eta^3) (regularised lower incomplete gamma), eta = y/delta: 0.90 at y = delta.
    """
    xx = _distance_along_wall(x)
    return _out((9.0 * _positive("D", D) * xx / _positive("shear_rate", shear_rate)) ** (1.0 / 3.0))


@overload
def leveque_peclet(x: float, D: float, shear_rate: float) -> float: ...
@overload
def leveque_peclet(x: ArrayInput, D: float, shear_rate: float) -> FloatArray: ...
@overload
def leveque_peclet(x: ArrayLike, D: float, shear_rate: float) -> Floats: ...
def leveque_peclet(x: ArrayLike, D: float, shear_rate: float) -> Floats:
    """Local Peclet number Pe_x = gamma x^2 / D of the Leveque problem (our definition).

    The ratio of streamwise convection at the layer's edge to diffusion over x:
    delta/x = (9/Pe_x)^(1/3), so streamwise diffusion, which the Leveque
    solution neglects, is O(Pe_x^(-2/3)). The solution holds along a wall of
    length L in a channel of gap G when, over the part compared (the middle
    80 %, 0.1 L <= x <= 0.9 L):
    - Pe_x >> 1 at x = 0.1 L (take >= 1e3: delta/x <= 0.21), and
    - delta(0.9 L) << G (take <= 0.1 G: the parabolic profile is linear to
      10 % across the layer, and the layer stays clear of the other wall).
    Since delta/G = (9 D x / (gamma G^3))^(1/3), that is a channel Peclet
    number gamma G^3/(D L) >= 9 * 0.9 / 1e-3 = 8100 together with the first.
    """
    xx = _distance_along_wall(x)
    return _out(_positive("shear_rate", shear_rate) * xx**2 / _positive("D", D))
