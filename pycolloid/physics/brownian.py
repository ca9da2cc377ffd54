"""Brownian motion near a wall: Stokes-Einstein and hindered diffusivities, their drift,
and the barometric (Boltzmann) distribution of a settling sphere."""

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
    _out,
    _positive,
    _separation,
)
from pycolloid.physics.constants import (
    G_DEFAULT,
    K_B,
    RHO_DEFAULT,
    RHO_P_DEFAULT,
    T_DEFAULT,
)
from pycolloid.physics.drag import particle_weight
from pycolloid.physics.wall_hydrodynamics import (
    wall_drag_normal,
    wall_drag_normal_derivative,
    wall_drag_parallel,
)


def stokes_einstein(
    d: float,
    mu: float | None = None,
    *,
    nu: float | None = None,
    rho: float | None = None,
    T: float = T_DEFAULT,
) -> float:
    """Stokes-Einstein diffusivity D = k_B T / (3 pi mu d) [m^2/s] (physics.md, Brownian motion).

    Give the dynamic viscosity mu [Pa s], or nu [m^2/s] and rho [kg/m^3]
    (mu = nu rho). About 4.85e-13 m^2/s for d = 1 um in water at 298.15 K
    (nu = 0.9e-6, rho = 1000).
    """
    d = _positive("d", d)
    if mu is not None and (nu is not None or rho is not None):
        raise PycolloidError("give either mu or nu and rho to stokes_einstein, not both")
    if mu is None:
        if nu is None or rho is None:
            raise PycolloidError("stokes_einstein needs mu, or both nu and rho; got neither")
        mu_ = _positive("nu", nu) * _positive("rho", rho)
    else:
        mu_ = _positive("mu", mu)
    return K_B * _positive("T", T) / (3.0 * math.pi * mu_ * d)


def wall_diffusivities(h: ArrayLike, radius: float, D_inf: float) -> tuple[Floats, Floats]:
    """(D_perp, D_par) = (D_inf/lambda_perp, D_inf/lambda_par) [m^2/s] at gap h [m].

    lambda from wall_drag_normal and wall_drag_parallel, the solver's closed forms.
    """
    x = _separation(h) / _positive("radius", radius)
    d_inf = _positive("D_inf", D_inf)
    return _out(d_inf / np.asarray(wall_drag_normal(x))), _out(d_inf / np.asarray(wall_drag_parallel(x)))


@overload
def wall_diffusivity_drift(h: float, radius: float, D_inf: float) -> float: ...
@overload
def wall_diffusivity_drift(h: ArrayInput, radius: float, D_inf: float) -> FloatArray: ...
@overload
def wall_diffusivity_drift(h: ArrayLike, radius: float, D_inf: float) -> Floats: ...
def wall_diffusivity_drift(h: ArrayLike, radius: float, D_inf: float) -> Floats:
    """dD_perp/dz [m/s] at gap h [m]: the drift of position-dependent diffusion.

    dD_perp/dz = -D_inf lambda_perp'(h/a) / (a lambda_perp^2) > 0 (z = h + a, so
    d/dz = d/dh), from wall_drag_normal_derivative. The Ito step of an
    overdamped sphere (Ermak & McCammon 1978) normal to the wall is
    dz = (dD_perp/dz + D_perp F_z/(k_B T)) dt + sqrt(2 D_perp dt) xi; without the
    drift term the particles pile up at the wall instead of reaching the
    barometric distribution. D_par depends on z only, so it adds no drift.
    """
    a = _positive("radius", radius)
    x = _separation(h) / a
    lam = np.asarray(wall_drag_normal(x))
    return _out(-_positive("D_inf", D_inf) * np.asarray(wall_drag_normal_derivative(x)) / (a * lam**2))


def sedimentation_length(
    radius: float,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    T: float = T_DEFAULT,
) -> float:
    """k_B T / ((rho_p - rho) V_p g) [m], the decay length of the barometric distribution.

    About 16 um for the d = 1 um latex sphere of physics.md, Material properties (rho_p = 1050,
    rho = 1000); negative for a sphere lighter than the fluid (it creams),
    math.inf when neutrally buoyant or g = 0.
    """
    w = particle_weight(radius, rho_p, rho, g)
    return math.inf if w == 0.0 else K_B * _positive("T", T) / w


def _barometric(z: ArrayLike, height: float, ell: float, cdf: bool) -> Floats:
    zz = np.asarray(z, dtype=float)
    H = _positive("height", height)
    inside = (zz >= 0.0) & (zz <= H)
    zc = np.clip(zz, 0.0, H)
    if math.isinf(ell):
        out = zc / H if cdf else np.where(inside, 1.0 / H, 0.0)
        return _out(np.asarray(out, dtype=float))
    s = abs(1.0 / ell)
    norm = -math.expm1(-s * H)  # 1 - e^(-sH), no overflow for sH of thousands
    if ell > 0.0:  # heavy: density falls with z
        out = -np.expm1(-s * zc) / norm if cdf else np.where(inside, s * np.exp(-s * zc) / norm, 0.0)
    elif cdf:  # light: the mirror image, density rising towards H
        out = (np.exp(-s * (H - zc)) - math.exp(-s * H)) / norm
    else:
        out = np.where(inside, s * np.exp(-s * (H - zc)) / norm, 0.0)
    return _out(np.asarray(out, dtype=float))


@overload
def barometric_distribution(
    z: float,
    height: float,
    radius: float,
    *,
    rho_p: float = ...,
    rho: float = ...,
    g: float = ...,
    T: float = ...,
) -> float: ...
@overload
def barometric_distribution(
    z: ArrayInput,
    height: float,
    radius: float,
    *,
    rho_p: float = ...,
    rho: float = ...,
    g: float = ...,
    T: float = ...,
) -> FloatArray: ...
@overload
def barometric_distribution(
    z: ArrayLike,
    height: float,
    radius: float,
    *,
    rho_p: float = ...,
    rho: float = ...,
    g: float = ...,
    T: float = ...,
) -> Floats: ...
def barometric_distribution(
    z: ArrayLike,
    height: float,
    radius: float,
    *,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    T: float = T_DEFAULT,
) -> Floats:
    """Equilibrium pdf [1/m] of the height z of a Brownian sphere in a closed box.

    p(z) = exp(-z/l) / (l (1 - exp(-H/l))) on 0 <= z <= H, 0 outside, with
    l = sedimentation_length: the Boltzmann distribution exp(-(rho_p - rho)
    V g z / k_B T), normalised. Measure z from the lowest position the centre
    can reach (the centre height minus a over a wall) and take H as the
    range the centre can travel (box height minus d). Hydrodynamic wall
    corrections change how fast it is reached, not the distribution.
    """
    return _barometric(z, height, sedimentation_length(radius, rho_p, rho, g, T), cdf=False)


@overload
def barometric_cdf(
    z: float,
    height: float,
    radius: float,
    *,
    rho_p: float = ...,
    rho: float = ...,
    g: float = ...,
    T: float = ...,
) -> float: ...
@overload
def barometric_cdf(
    z: ArrayInput,
    height: float,
    radius: float,
    *,
    rho_p: float = ...,
    rho: float = ...,
    g: float = ...,
    T: float = ...,
) -> FloatArray: ...
@overload
def barometric_cdf(
    z: ArrayLike,
    height: float,
    radius: float,
    *,
    rho_p: float = ...,
    rho: float = ...,
    g: float = ...,
    T: float = ...,
) -> Floats: ...
def barometric_cdf(
    z: ArrayLike,
    height: float,
    radius: float,
    *,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    T: float = T_DEFAULT,
) -> Floats:
    """Cumulative distribution of barometric_distribution: (1 - e^(-z/l)) / (1 - e^(-H/l)), clipped to [0, 1].

    For comparing binned particle heights: the expected fraction in a bin is
    the difference of this at its edges.
    """
    return _barometric(z, height, sedimentation_length(radius, rho_p, rho, g, T), cdf=True)
