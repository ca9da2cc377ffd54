"""Drag, gravity and the drag-implicit velocity update of the particle equation of motion."""

from __future__ import annotations

import math
from typing import overload

import numpy as np
from numpy.typing import ArrayLike

from pycolloid.physics._validation import (
    ArrayInput,
    FloatArray,
    Floats,
    _finite,
    _out,
    _positive,
)
from pycolloid.physics.constants import G_DEFAULT


@overload
def reynolds(slip_speed: float, d: float, nu: float) -> float: ...
@overload
def reynolds(slip_speed: ArrayInput, d: float, nu: float) -> FloatArray: ...
@overload
def reynolds(slip_speed: ArrayLike, d: float, nu: float) -> Floats: ...
def reynolds(slip_speed: ArrayLike, d: float, nu: float) -> Floats:
    """Particle Reynolds number Re = |U_f - u| d / nu (Eq. 4.12); slip_speed = |U_f - u|."""
    d = _positive("d", d)
    nu = _positive("nu", nu)
    return _out(np.abs(np.asarray(slip_speed, dtype=float)) * d / nu)


@overload
def schiller_naumann(Re: float) -> float: ...
@overload
def schiller_naumann(Re: ArrayInput) -> FloatArray: ...
@overload
def schiller_naumann(Re: ArrayLike) -> Floats: ...
def schiller_naumann(Re: ArrayLike) -> Floats:
    """Schiller-Naumann factor f(Re) = 1 + 0.15 Re^0.687 for Re > 0.01, else 1 (physics.md, Drag, Eq. 4.11)."""
    re = np.asarray(Re, dtype=float)
    return _out(np.where(re > 0.01, 1.0 + 0.15 * np.abs(re) ** 0.687, 1.0))


@overload
def drag_coefficient(d: float, nu: float, rho: float, rho_p: float, Re: float = ...) -> float: ...
@overload
def drag_coefficient(d: float, nu: float, rho: float, rho_p: float, Re: ArrayInput = ...) -> FloatArray: ...
@overload
def drag_coefficient(d: float, nu: float, rho: float, rho_p: float, Re: ArrayLike = ...) -> Floats: ...
def drag_coefficient(d: float, nu: float, rho: float, rho_p: float, Re: ArrayLike = 0.0) -> Floats:
    """Drag coefficient per unit mass Dc = (24 nu/d) f(Re) (3/4) rho/(d rho_p) [1/s] (Eq. 4.11).

    With the Schiller-Naumann f(Re) of the physics.md, Drag (the printed 4.11
    multiplies by 0.15 Re^0.687 alone, a typo). For Re -> 0, m Dc = 3 pi mu d.
    """
    d = _positive("d", d)
    nu = _positive("nu", nu)
    rho = _positive("rho", rho)
    rho_p = _positive("rho_p", rho_p)
    return _out(np.asarray(24.0 * nu / d * schiller_naumann(Re) * 0.75 * rho / (d * rho_p)))


@overload
def net_gravity(g: float, rho: float, rho_p: float) -> float: ...
@overload
def net_gravity(g: ArrayInput, rho: float, rho_p: float) -> FloatArray: ...
@overload
def net_gravity(g: ArrayLike, rho: float, rho_p: float) -> Floats: ...
def net_gravity(g: ArrayLike, rho: float, rho_p: float) -> Floats:
    """Net gravitational acceleration (1 - rho/rho_p) g, weight minus buoyancy (Eq. 4.8)."""
    rho = _positive("rho", rho)
    rho_p = _positive("rho_p", rho_p)
    return _out(np.asarray((1.0 - rho / rho_p) * np.asarray(g, dtype=float)))


def stokes_terminal_velocity(d: float, rho_p: float, rho: float, nu: float, g: float = G_DEFAULT) -> float:
    """Stokes terminal velocity u_t = d^2 g (rho_p/rho - 1) / (18 nu) (Eq. 6.4).

    0.922751e-6 m/s for d = 1 um, rho_p = 2650, rho = 1050, nu = 0.9e-6, g = 9.81.
    """
    d = _positive("d", d)
    return (
        d**2
        * _finite("g", g)
        * (_positive("rho_p", rho_p) / _positive("rho", rho) - 1.0)
        / (18.0 * _positive("nu", nu))
    )


def particle_relaxation_time(d: float, rho_p: float, rho: float, nu: float) -> float:
    """Stokes relaxation time tau_p = 1/Dc(Re -> 0) = rho_p d^2 / (18 rho nu) [s] (Eq. 4.11)."""
    return 1.0 / float(drag_coefficient(d, nu, rho, rho_p, 0.0))


def implicit_velocity_update(
    u: ArrayLike, dt: float, Dc: ArrayLike, U_f: ArrayLike, accel: ArrayLike
) -> FloatArray:
    """One sub-step of the drag-implicit update (Eq. 4.7).

    u_new = (u + dt (Dc U_f + accel)) / (1 + dt Dc), with accel the explicit
    acceleration ("Su"): (1 - rho/rho_p) g + F_colloidal/m. Dc is the implicit
    coefficient ("Sp"); it broadcasts against u (pass Dc[:, None] for (N, 3) u).
    """
    dt = _positive("dt", dt)
    u_ = np.asarray(u, dtype=float)
    dc = np.asarray(Dc, dtype=float)
    num = u_ + dt * (dc * np.asarray(U_f, dtype=float) + np.asarray(accel, dtype=float))
    return np.asarray(num / (1.0 + dt * dc), dtype=float)



def particle_weight(radius: float, rho_p: float, rho: float, g: float) -> float:
    """Net weight (rho_p - rho) V_p g [N] of a sphere, V_p = 4/3 pi a^3 (Eq. 4.8)."""
    a = _positive("radius", radius)
    return (_positive("rho_p", rho_p) - _positive("rho", rho)) * 4.0 / 3.0 * math.pi * a**3 * _finite("g", g)
