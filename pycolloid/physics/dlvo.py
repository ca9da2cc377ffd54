"""DLVO and hydrophobic surface forces and energies, sphere-wall and sphere-sphere.

Van der Waals (Gregory, Schenkel-Kitchener, Czarnecki), the electric double layer
(constant charge, constant potential, linear superposition) and the hydrophobic
forms; forces are positive for repulsion and each force is the exact -dV/dh of
its energy."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import partial
from typing import TypedDict, Unpack, overload

import numpy as np
from numpy.typing import ArrayLike

from pycolloid import models
from pycolloid.errors import PycolloidError
from pycolloid.physics._validation import (
    ArrayInput,
    FloatArray,
    Floats,
    _finite,
    _model,
    _out,
    _positive,
    _separation,
)
from pycolloid.physics.constants import (
    CONCENTRATION_DEFAULT,
    E_CHARGE,
    EPS0,
    EPS_R_DEFAULT,
    HAMAKER_DEFAULT,
    K_B,
    N_A,
    T_DEFAULT,
    VALENCE_DEFAULT,
    WAVELENGTH_DEFAULT,
    ZETA_TABLE,
)

# Model names: the solver's run-time selection tables (pycolloid.models).
VDW_MODELS: tuple[str, ...] = models.VAN_DER_WAALS.names
EDL_MODELS: tuple[str, ...] = models.DOUBLE_LAYER.names
#: Czarnecki is a sphere-half-space form: no sphere-sphere counterpart (physics.md, Sphere-sphere forces).
VDW_SPHERE_SPHERE_MODELS: tuple[str, ...] = tuple(m.name for m in models.VAN_DER_WAALS.models if m.sphere_sphere)

GREGORY_B: float = 5.32  #: Gregory 1981 retardation constant b (4.19-4.21)
SK_WALL_C: float = 14.0  #: Schenkel-Kitchener constant, sphere-plate (4.25)
SK_SPHERE_C: float = 11.12  #: Schenkel-Kitchener constant, sphere-sphere (4.23)

_LN2 = math.log(2.0)


# --- electrolyte -------------------------------------------------------------------


def debye_kappa(
    concentration: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> float:
    """Debye parameter kappa [1/m] of a symmetric z:z electrolyte (physics.md, Electric double layer).

    kappa^2 = 2 e^2 n z^2 / (eps_r eps0 k_B T), n = 1000 c N_A, c in mol/L.
    """
    c = _positive("concentration", concentration)
    z = _positive("valence", valence)
    t = _positive("T", T)
    er = _positive("eps_r", eps_r)
    n = 1000.0 * c * N_A
    return math.sqrt(2.0 * E_CHARGE**2 * n * z**2 / (er * EPS0 * K_B * t))


def debye_length(
    concentration: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> float:
    """Debye length 1/kappa [m] (physics.md, Electric double layer); about 3.04 nm at 0.01 M NaCl."""
    return 1.0 / debye_kappa(concentration, valence, T, eps_r)


def reduced_potential(zeta: float, valence: float = VALENCE_DEFAULT, T: float = T_DEFAULT) -> float:
    """Reduced surface potential y = z e zeta / (k_B T) (physics.md, Electric double layer, Gregory 1975)."""
    return _positive("valence", valence) * E_CHARGE * _finite("zeta", zeta) / (K_B * _positive("T", T))


def zeta_potentials(concentration: float) -> tuple[float, float]:
    """(zeta_particle, zeta_wall) [V] for NaCl at 0.1, 0.01 or 0.001 M (physics.md, Material properties)."""
    for c, zetas in ZETA_TABLE.items():
        if math.isclose(float(concentration), c, rel_tol=1e-9):
            return zetas
    raise PycolloidError(
        f"concentration {concentration!r} M has no tabulated zeta potentials; "
        f"accepted: {', '.join(str(c) for c in ZETA_TABLE)} (or pass zeta_p and zeta_w)"
    )


# --- Van der Waals kernels (a = effective radius) -------------------------------------
#
# Each kernel returns F or V for h > 0; the force is the exact -dV/dh of the
# energy next to it (tests/test_physics.py checks by finite differences).


def _one_minus_log1p_ratio(u: FloatArray) -> FloatArray:
    """1 - ln(1 + u)/u without cancellation for small u (Gregory energy bracket)."""
    out = np.empty_like(u)
    small = u < 0.1
    us = u[small]
    # (u - ln(1+u))/u = sum_{k>=2} (-1)^k u^(k-1)/k; 20 terms reach 1e-17 at u = 0.1.
    acc = np.zeros_like(us)
    for k in range(21, 1, -1):
        acc = acc * us + (-1.0) ** k / k
    out[small] = acc * us
    ul = u[~small]
    out[~small] = 1.0 - np.log1p(ul) / ul
    return out


def _gregory_force(h: FloatArray, a: float, A: float, lam: float) -> FloatArray:
    """Gregory 1981 (4.21): F = -A a / (6 h^2) / (1 + 5.32 h/lambda)."""
    return -A * a / (6.0 * h**2) / (1.0 + GREGORY_B * h / lam)


def _gregory_energy(h: FloatArray, a: float, A: float, lam: float) -> FloatArray:
    """Gregory 1981 (4.19): V = -A a/(6h) [1 - (b h/lambda) ln(1 + lambda/(b h))]."""
    return -A * a / (6.0 * h) * _one_minus_log1p_ratio(lam / (GREGORY_B * h))


def _sk_force(h: FloatArray, a: float, A: float, lam: float, c: float) -> FloatArray:
    """Schenkel-Kitchener: -dV/dh of V = -A a/(6h)/(1 + c h/lambda) (4.23, 4.25)."""
    p = c * h / lam
    return -A * a / (6.0 * h**2) * (1.0 + 2.0 * p) / (1.0 + p) ** 2


def _sk_energy(h: FloatArray, a: float, A: float, lam: float, c: float) -> FloatArray:
    """Schenkel-Kitchener energy V = -A a/(6h) / (1 + c h/lambda) (4.23, 4.25)."""
    return -A * a / (6.0 * h) / (1.0 + c * h / lam)


def _czarnecki_coefficients(lam: float) -> tuple[float, float, float]:
    return (
        2.45 * lam / (60.0 * math.pi),
        2.17 * lam**2 / (720.0 * math.pi**2),
        0.59 * lam**3 / (5040.0 * math.pi**3),
    )


def _czarnecki_energy(h: FloatArray, a: float, A: float, lam: float) -> FloatArray:
    """Czarnecki sphere-half-space energy (4.26).

    Each bracket of (4.26) is a difference of two ~1/h terms that cancel for
    h >> a; written over a common denominator it is cancellation-free:
    (h-a)/h^2 - (h+3a)/(h+2a)^2 = -4a^3 / (h^2 (h+2a)^2), etc.
    """
    c1, c2, c3 = _czarnecki_coefficients(lam)
    s = h + 2.0 * a
    a3 = a**3
    f1 = -4.0 * a3 / (h**2 * s**2)
    f2 = -16.0 * a3 * (h + a) / (h**3 * s**3)
    f3 = -8.0 * a3 * (5.0 * h**2 + 10.0 * a * h + 6.0 * a**2) / (h**4 * s**4)
    return A * (c1 * f1 - c2 * f2 + c3 * f3)


def _czarnecki_force(h: FloatArray, a: float, A: float, lam: float) -> FloatArray:
    """Czarnecki force -dV/dh (4.27), brackets over common denominators as in the energy."""
    c1, c2, c3 = _czarnecki_coefficients(lam)
    s = h + 2.0 * a
    a3 = a**3
    g1 = 16.0 * a3 * (h + a) / (h**3 * s**3)
    g2 = 16.0 * a3 * (5.0 * h**2 + 10.0 * a * h + 6.0 * a**2) / (h**4 * s**4)
    g3 = 48.0 * a3 * (h + a) * (5.0 * h**2 + 10.0 * a * h + 8.0 * a**2) / (h**5 * s**5)
    return -A * (c1 * g1 - c2 * g2 + c3 * g3)


VdwKernel = Callable[[FloatArray, float, float, float], FloatArray]

#: Model name -> (force, energy) kernels, sphere-plate (physics.md, Van der Waals).
_VDW_WALL: dict[str, tuple[VdwKernel, VdwKernel]] = {
    "none": (lambda h, a, A, lam: np.zeros_like(h), lambda h, a, A, lam: np.zeros_like(h)),
    "Gregory": (_gregory_force, _gregory_energy),
    "SchenkelKitchener": (
        lambda h, a, A, lam: _sk_force(h, a, A, lam, SK_WALL_C),
        lambda h, a, A, lam: _sk_energy(h, a, A, lam, SK_WALL_C),
    ),
    "Czarnecki": (_czarnecki_force, _czarnecki_energy),
}

#: Model name -> (force, energy) kernels, sphere-sphere with reduced radius (physics.md, Sphere-sphere forces).
_VDW_SPHERE: dict[str, tuple[VdwKernel, VdwKernel]] = {
    "none": _VDW_WALL["none"],
    "Gregory": _VDW_WALL["Gregory"],
    "SchenkelKitchener": (
        lambda h, a, A, lam: _sk_force(h, a, A, lam, SK_SPHERE_C),
        lambda h, a, A, lam: _sk_energy(h, a, A, lam, SK_SPHERE_C),
    ),
}
models.check_dispatch("vanDerWaals", _VDW_WALL, VDW_MODELS)
models.check_dispatch("vanDerWaals (sphere-sphere)", _VDW_SPHERE, VDW_SPHERE_SPHERE_MODELS)


def _vdw(
    table: dict[str, tuple[VdwKernel, VdwKernel]],
    accepted: tuple[str, ...],
    which: int,
    model: str,
    h: ArrayLike,
    a: float,
    hamaker: float,
    wavelength: float,
) -> Floats:
    kernel = table[_model("vdw", model, accepted)][which]
    return _out(kernel(_separation(h), a, _finite("hamaker", hamaker), _positive("wavelength", wavelength)))


@overload
def vdw_force(
    model: str,
    h: float,
    radius: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> float: ...
@overload
def vdw_force(
    model: str,
    h: ArrayInput,
    radius: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> FloatArray: ...
@overload
def vdw_force(
    model: str,
    h: ArrayLike,
    radius: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> Floats: ...
def vdw_force(
    model: str,
    h: ArrayLike,
    radius: float,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
) -> Floats:
    """Van der Waals sphere-plate force [N], negative = attractive (physics.md, Van der Waals).

    Gregory 1981, Eq. 4.21; Schenkel-Kitchener, Eq. 4.25 (c = 14);
    Czarnecki, Eq. 4.27 (valid for h > lambda/(4 pi)).
    """
    return _vdw(_VDW_WALL, VDW_MODELS, 0, model, h, _positive("radius", radius), hamaker, wavelength)


@overload
def vdw_energy(
    model: str,
    h: float,
    radius: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> float: ...
@overload
def vdw_energy(
    model: str,
    h: ArrayInput,
    radius: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> FloatArray: ...
@overload
def vdw_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> Floats: ...
def vdw_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
) -> Floats:
    """Van der Waals sphere-plate energy [J]; vdw_force = -d/dh of it (physics.md, Van der Waals).

    Gregory 1981, Eq. 4.19 (a2 -> inf); Schenkel-Kitchener sphere-plate energy
    of Eq. 4.25; Czarnecki, Eq. 4.26.
    """
    return _vdw(_VDW_WALL, VDW_MODELS, 1, model, h, _positive("radius", radius), hamaker, wavelength)


def reduced_radius(a1: float, a2: float) -> float:
    """Reduced radius a1 a2 / (a1 + a2) of the sphere-sphere Derjaguin forms (physics.md, Sphere-sphere forces)."""
    a1 = _positive("a1", a1)
    a2 = _positive("a2", a2)
    return a1 * a2 / (a1 + a2)


@overload
def vdw_force_sphere_sphere(
    model: str,
    h: float,
    a1: float,
    a2: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> float: ...
@overload
def vdw_force_sphere_sphere(
    model: str,
    h: ArrayInput,
    a1: float,
    a2: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> FloatArray: ...
@overload
def vdw_force_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> Floats: ...
def vdw_force_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
) -> Floats:
    """Van der Waals sphere-sphere force [N] with the reduced radius (physics.md, Sphere-sphere forces).

    Gregory 1981, Eq. 4.20; Schenkel-Kitchener with 11.12 instead of 14,
    Eq. 4.23 -- so, unlike Gregory, it does not tend to the wall form as
    a2 -> inf. Czarnecki (4.26) is a sphere-half-space result with no
    sphere-sphere counterpart: it raises PycolloidError.
    """
    return _vdw(
        _VDW_SPHERE, VDW_SPHERE_SPHERE_MODELS, 0, model, h, reduced_radius(a1, a2), hamaker, wavelength
    )


@overload
def vdw_energy_sphere_sphere(
    model: str,
    h: float,
    a1: float,
    a2: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> float: ...
@overload
def vdw_energy_sphere_sphere(
    model: str,
    h: ArrayInput,
    a1: float,
    a2: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> FloatArray: ...
@overload
def vdw_energy_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    hamaker: float = ...,
    wavelength: float = ...,
) -> Floats: ...
def vdw_energy_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
) -> Floats:
    """Van der Waals sphere-sphere energy [J], reduced radius (Gregory 1981, Eq. 4.19; SK, Eq. 4.23)."""
    return _vdw(
        _VDW_SPHERE, VDW_SPHERE_SPHERE_MODELS, 1, model, h, reduced_radius(a1, a2), hamaker, wavelength
    )


# --- double-layer kernels (Gregory 1975, linear Poisson-Boltzmann) -----------------
#
# With x = kappa h and q = exp(-x) every hyperbolic function is written in
# exponentials (physics.md, Electric double layer): 1/sinh x = 2q/(1 - q^2),
# coth x - 1 = 2q^2/(1 - q^2), 1 - q^2 = -expm1(-2x). No overflow, and no
# cancellation up to kappa h of thousands (results underflow to 0 there).


def _log1mexp(t: FloatArray) -> FloatArray:
    """ln(1 - exp(-t)) for t > 0, accurate at both ends (Maechler 2012)."""
    out = np.empty_like(t)
    small = t < _LN2
    out[small] = np.log(-np.expm1(-t[small]))
    out[~small] = np.log1p(-np.exp(-t[~small]))
    return out


def _lsa_bracket(x: FloatArray, yp: float, yw: float) -> FloatArray:
    """LSA (4.38): F / (2 pi a n k_B T / kappa) = V / (2 pi a n k_B T / kappa^2) = 64 gamma_p gamma_w e^(-x)."""
    return 64.0 * math.tanh(yp / 4.0) * math.tanh(yw / 4.0) * np.exp(-x)


def _hhf_force_bracket(sign: float, x: FloatArray, yp: float, yw: float) -> FloatArray:
    """F / (2 pi a n k_B T / kappa) at x = kappa h: constant charge sign +1 (4.36), potential -1 (4.33)."""
    q = np.exp(-x)
    den = -np.expm1(-2.0 * x)
    coth_m1 = 2.0 * q * q / den  # coth x - 1
    csch = 2.0 * q / den  # 1 / sinh x
    return sign * (yp**2 + yw**2) * coth_m1 + 2.0 * yp * yw * csch


def _hhf_energy_bracket(sign: float, x: FloatArray, yp: float, yw: float) -> FloatArray:
    """V / (2 pi a n k_B T / kappa^2): the Derjaguin integral int_x^inf bracket dx'.

    int_x^inf (coth s - 1) ds = -ln(1 - e^(-2x)) and int_x^inf ds/sinh s =
    ln((1 + e^(-x))/(1 - e^(-x))), so V = int_h^inf F dh' and F = -dV/dh
    exactly. Constant potential is then the Hogg-Healy-Fuerstenau (1966)
    energy pi eps a [2 psi_p psi_w ln((1+q)/(1-q)) + (psi_p^2 + psi_w^2) ln(1-q^2)];
    constant charge flips the sign of the ln(1 - q^2) term (Wiese-Healy 1970).
    """
    ln_1mq2 = _log1mexp(2.0 * x)  # ln(1 - q^2)
    ln_ratio = np.log1p(np.exp(-x)) - _log1mexp(x)  # ln((1+q)/(1-q))
    return -sign * (yp**2 + yw**2) * ln_1mq2 + 2.0 * yp * yw * ln_ratio


EdlBracket = Callable[[FloatArray, float, float], FloatArray]
#: Model name -> (force, energy) brackets at x = kappa h; none: None (physics.md, Electric double layer).
_EDL: dict[str, tuple[EdlBracket, EdlBracket] | None] = {
    "none": None,
    "constantCharge": (partial(_hhf_force_bracket, 1.0), partial(_hhf_energy_bracket, 1.0)),
    "constantPotential": (partial(_hhf_force_bracket, -1.0), partial(_hhf_energy_bracket, -1.0)),
    "LSA": (_lsa_bracket, _lsa_bracket),
}
models.check_dispatch("doubleLayer", _EDL, EDL_MODELS)


def _edl(
    which: int,
    model: str,
    h: ArrayLike,
    a: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float,
    T: float,
    eps_r: float,
) -> Floats:
    _model("edl", model, EDL_MODELS)
    hh = _separation(h)
    kappa = debye_kappa(concentration, valence, T, eps_r)
    yp = reduced_potential(zeta_p, valence, T)
    yw = reduced_potential(zeta_w, valence, T)
    brackets = _EDL[model]
    if brackets is None:
        return _out(np.zeros_like(hh))
    nkt = 1000.0 * concentration * N_A * K_B * T
    x = kappa * hh
    scale = kappa if which == 0 else kappa**2  # force / energy
    return _out(2.0 * math.pi * a * nkt / scale * brackets[which](x, yp, yw))


@overload
def edl_force(
    model: str,
    h: float,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> float: ...
@overload
def edl_force(
    model: str,
    h: ArrayInput,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> FloatArray: ...
@overload
def edl_force(
    model: str,
    h: ArrayLike,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> Floats: ...
def edl_force(
    model: str,
    h: ArrayLike,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Double-layer sphere-plate force [N], positive = repulsive (physics.md, Electric double layer, Derjaguin Eq. 4.31).

    constantCharge: Eq. 4.28 -> 4.33; constantPotential: Eq. 4.35 -> 4.36;
    LSA: Eq. 4.37 -> 4.38, F = 128 pi a gamma_p gamma_w (n k_B T/kappa) e^(-kappa h).
    """
    a = _positive("radius", radius)
    return _edl(0, model, h, a, concentration, zeta_p, zeta_w, valence, T, eps_r)


@overload
def edl_energy(
    model: str,
    h: float,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> float: ...
@overload
def edl_energy(
    model: str,
    h: ArrayInput,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> FloatArray: ...
@overload
def edl_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> Floats: ...
def edl_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Double-layer sphere-plate energy V = int_h^inf F dh' [J], so edl_force = -dV/dh exactly.

    Closed-form Derjaguin integrals of Eqs. 4.33 (constant charge, Wiese-Healy),
    4.36 (constant potential, Hogg-Healy-Fuerstenau) and 4.38 (LSA).
    """
    a = _positive("radius", radius)
    return _edl(1, model, h, a, concentration, zeta_p, zeta_w, valence, T, eps_r)


@overload
def edl_force_sphere_sphere(
    model: str,
    h: float,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> float: ...
@overload
def edl_force_sphere_sphere(
    model: str,
    h: ArrayInput,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> FloatArray: ...
@overload
def edl_force_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> Floats: ...
def edl_force_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Double-layer sphere-sphere force [N] with the reduced radius (physics.md, Sphere-sphere forces).

    Eq. 4.32 (constant charge), 4.34 with the "- 1" after coth restored
    (constant potential, physics.md, Sphere-sphere forces), 4.38 (LSA).
    """
    return _edl(0, model, h, reduced_radius(a1, a2), concentration, zeta_1, zeta_2, valence, T, eps_r)


@overload
def edl_energy_sphere_sphere(
    model: str,
    h: float,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> float: ...
@overload
def edl_energy_sphere_sphere(
    model: str,
    h: ArrayInput,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> FloatArray: ...
@overload
def edl_energy_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = ...,
    T: float = ...,
    eps_r: float = ...,
) -> Floats: ...
def edl_energy_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Double-layer sphere-sphere energy [J], reduced radius; Derjaguin integral of Eqs. 4.32/4.34/4.38."""
    return _edl(1, model, h, reduced_radius(a1, a2), concentration, zeta_1, zeta_2, valence, T, eps_r)


# --- hydrophobic force (physics.md, Hydrophobic force, Eqs. 4.39-4.41) ------------------------------------------

HYDROPHOBIC_MODELS: tuple[str, ...] = models.HYDROPHOBIC.names

#: Constants each model needs (keyword arguments of hydrophobic_force): the keys the solver's model reads.
_HYDROPHOBIC_KEYS: dict[str, tuple[str, ...]] = {
    m.name: tuple(k.foam for k in m.keys) for m in models.HYDROPHOBIC.models
}


#: The constants that are decay lengths (> 0); the others need only be finite.
_POSITIVE_CONSTANTS = {k.foam for k in models.HYDROPHOBIC.keys if k.bound == models.POSITIVE}


def _exponential(which: int, h: FloatArray, a: float, c: dict[str, float]) -> FloatArray:
    decay = np.exp(-h / c["D0"])
    return a * c["C0"] * (decay if which == 0 else c["D0"] * decay)


def _power_law(which: int, h: FloatArray, a: float, c: dict[str, float]) -> FloatArray:
    return -a * c["K"] / (6.0 * h**2) if which == 0 else -a * c["K"] / (6.0 * h)


def _double_exponential(which: int, h: FloatArray, a: float, c: dict[str, float]) -> FloatArray:
    e1, e2 = np.exp(-h / c["D1"]), np.exp(-h / c["D2"])
    if which == 0:
        return a * (c["C1"] * e1 + c["C2"] * e2)
    return a * (c["C1"] * c["D1"] * e1 + c["C2"] * c["D2"] * e2)


HydrophobicKernel = Callable[[int, FloatArray, float, dict[str, float]], FloatArray]
#: Model name -> force (which 0) / energy (which 1) kernel (physics.md, Hydrophobic force).
_HYDROPHOBIC: dict[str, HydrophobicKernel] = {
    "none": lambda which, h, a, c: np.zeros_like(h),
    "exponential": _exponential,
    "powerLaw": _power_law,
    "doubleExponential": _double_exponential,
}
models.check_dispatch("hydrophobic", _HYDROPHOBIC, HYDROPHOBIC_MODELS)


def _hydrophobic(
    which: int, model: str, h: ArrayLike, a: float, constants: dict[str, float | None]
) -> Floats:
    _model("hydrophobic", model, HYDROPHOBIC_MODELS)
    hh = _separation(h)
    need = _HYDROPHOBIC_KEYS[model]
    missing = [k for k in need if constants[k] is None]
    if missing:
        raise PycolloidError(
            f"hydrophobic model {model!r} needs {', '.join(need)}; missing: {', '.join(missing)}"
        )
    c = {k: float(constants[k]) for k in need}  # type: ignore[arg-type]
    for k in need:
        (_positive if k in _POSITIVE_CONSTANTS else _finite)(k, c[k])
    return _out(np.asarray(_HYDROPHOBIC[model](which, hh, a, c), dtype=float))


@overload
def hydrophobic_force(
    model: str,
    h: float,
    radius: float,
    *,
    C0: float | None = ...,
    D0: float | None = ...,
    K: float | None = ...,
    C1: float | None = ...,
    D1: float | None = ...,
    C2: float | None = ...,
    D2: float | None = ...,
) -> float: ...
@overload
def hydrophobic_force(
    model: str,
    h: ArrayInput,
    radius: float,
    *,
    C0: float | None = ...,
    D0: float | None = ...,
    K: float | None = ...,
    C1: float | None = ...,
    D1: float | None = ...,
    C2: float | None = ...,
    D2: float | None = ...,
) -> FloatArray: ...
@overload
def hydrophobic_force(
    model: str,
    h: ArrayLike,
    radius: float,
    *,
    C0: float | None = ...,
    D0: float | None = ...,
    K: float | None = ...,
    C1: float | None = ...,
    D1: float | None = ...,
    C2: float | None = ...,
    D2: float | None = ...,
) -> Floats: ...
def hydrophobic_force(
    model: str,
    h: ArrayLike,
    radius: float,
    *,
    C0: float | None = None,
    D0: float | None = None,
    K: float | None = None,
    C1: float | None = None,
    D1: float | None = None,
    C2: float | None = None,
    D2: float | None = None,
) -> Floats:
    """Hydrophobic sphere-plate force [N], positive = repulsive like every force here (physics.md, Hydrophobic force).

    Surface-force-apparatus forms, F/R with R the sphere radius (Derjaguin;
    pass reduced_radius(a1, a2) for two spheres), H = h:
    - exponential (4.39): F/R = C0 exp(-H/D0). C0 [N/m] is the force/radius
      extrapolated to contact, negative for attraction; D0 [m] the decay
      length. Israelachvili & Pashley (1982, 1984) fitted C0 = -0.14 N/m,
      D0 = 1.0 nm between surfactant-coated mica; reported decay lengths run
      from about 1 to tens of nm.
    - powerLaw (4.40): F/R = -K/(6 H^2), the Van der Waals form with the
      hydrophobic force constant K [J] in place of A (Yoon & Ravishankar
      1994/1996): K > 0 attracts; about 1e-20 J for weakly to 1e-17 J for
      strongly hydrophobic surfaces, against A ~ 1e-20 J.
    - doubleExponential (4.41): F/R = C1 exp(-H/D1) + C2 exp(-H/D2), a
      short-range (D1 ~ 1-2 nm) and a long-range part (D2 ~ 5-30 nm), C1, C2
      [N/m] negative for attraction (Christenson & Claesson 1988; Rabinovich
      & Yoon 1994).
    The typical magnitudes are indications from those papers; the model has no
    default constants, pass the ones the model needs (PycolloidError names any
    missing). Decay lengths must be > 0.
    """
    kw = {"C0": C0, "D0": D0, "K": K, "C1": C1, "D1": D1, "C2": C2, "D2": D2}
    return _hydrophobic(0, model, h, _positive("radius", radius), kw)


@overload
def hydrophobic_energy(
    model: str,
    h: float,
    radius: float,
    *,
    C0: float | None = ...,
    D0: float | None = ...,
    K: float | None = ...,
    C1: float | None = ...,
    D1: float | None = ...,
    C2: float | None = ...,
    D2: float | None = ...,
) -> float: ...
@overload
def hydrophobic_energy(
    model: str,
    h: ArrayInput,
    radius: float,
    *,
    C0: float | None = ...,
    D0: float | None = ...,
    K: float | None = ...,
    C1: float | None = ...,
    D1: float | None = ...,
    C2: float | None = ...,
    D2: float | None = ...,
) -> FloatArray: ...
@overload
def hydrophobic_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    *,
    C0: float | None = ...,
    D0: float | None = ...,
    K: float | None = ...,
    C1: float | None = ...,
    D1: float | None = ...,
    C2: float | None = ...,
    D2: float | None = ...,
) -> Floats: ...
def hydrophobic_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    *,
    C0: float | None = None,
    D0: float | None = None,
    K: float | None = None,
    C1: float | None = None,
    D1: float | None = None,
    C2: float | None = None,
    D2: float | None = None,
) -> Floats:
    """Hydrophobic sphere-plate energy V = int_h^inf F dh' [J], so hydrophobic_force = -dV/dh.

    exponential: R C0 D0 exp(-H/D0); powerLaw: -K R/(6 H);
    doubleExponential: R (C1 D1 exp(-H/D1) + C2 D2 exp(-H/D2)).
    """
    kw = {"C0": C0, "D0": D0, "K": K, "C1": C1, "D1": D1, "C2": C2, "D2": D2}
    return _hydrophobic(1, model, h, _positive("radius", radius), kw)


# --- total DLVO interaction with a wall --------------------------------------------


class SurfaceKeywords(TypedDict, total=False):
    """The fields of SurfaceProperties as keyword arguments (the older keyword API)."""

    hamaker: float
    wavelength: float
    concentration: float
    zeta_p: float | None
    zeta_w: float | None
    valence: float
    T: float
    eps_r: float


@dataclass(frozen=True)
class SurfaceProperties:
    """The electrolyte and the two surfaces of a DLVO interaction, checked once when built.

    hamaker [J] and wavelength [m] set the Van der Waals force; concentration
    [mol/L], valence, T [K] and eps_r the Debye length; zeta_p and zeta_w [V]
    the particle's and the wall's (or the second sphere's) zeta potentials.
    A zeta potential left as None is looked up in ZETA_TABLE for the
    concentration when it is needed (see zetas).
    """

    hamaker: float = HAMAKER_DEFAULT
    wavelength: float = WAVELENGTH_DEFAULT
    concentration: float = CONCENTRATION_DEFAULT
    zeta_p: float | None = None
    zeta_w: float | None = None
    valence: float = VALENCE_DEFAULT
    T: float = T_DEFAULT
    eps_r: float = EPS_R_DEFAULT

    def __post_init__(self) -> None:
        _finite("hamaker", self.hamaker)
        _positive("wavelength", self.wavelength)
        debye_kappa(self.concentration, self.valence, self.T, self.eps_r)  # checks those four
        for name in ("zeta_p", "zeta_w"):
            value = getattr(self, name)
            if value is not None:
                _finite(name, value)

    @property
    def zetas(self) -> tuple[float, float]:
        """(zeta_p, zeta_w) [V], each None taken from ZETA_TABLE for the concentration."""
        if self.zeta_p is not None and self.zeta_w is not None:
            return float(self.zeta_p), float(self.zeta_w)
        tp, tw = zeta_potentials(self.concentration)
        return (tp if self.zeta_p is None else float(self.zeta_p)), (tw if self.zeta_w is None else float(self.zeta_w))

    @property
    def kappa(self) -> float:
        """Debye parameter kappa [1/m] of the electrolyte."""
        return debye_kappa(self.concentration, self.valence, self.T, self.eps_r)

    def with_zetas(self) -> SurfaceProperties:
        """The same properties with both zeta potentials filled in (PycolloidError if not tabulated)."""
        zp, zw = self.zetas
        return replace(self, zeta_p=zp, zeta_w=zw)

    def vdw_args(self) -> tuple[float, float]:
        """(hamaker, wavelength): the trailing arguments of vdw_force and vdw_energy."""
        return self.hamaker, self.wavelength

    def edl_args(self) -> tuple[float, float, float, float, float, float]:
        """(concentration, zeta_p, zeta_w, valence, T, eps_r): those of edl_force and edl_energy."""
        zp, zw = self.zetas
        return self.concentration, zp, zw, self.valence, self.T, self.eps_r


def surface_properties(
    surface: SurfaceProperties | None = None, **properties: Unpack[SurfaceKeywords]
) -> SurfaceProperties:
    """surface with the keyword properties replaced, or SurfaceProperties(**properties) without one."""
    if surface is None:
        return SurfaceProperties(**properties)
    if not isinstance(surface, SurfaceProperties):
        raise PycolloidError(f"surface must be a SurfaceProperties, got {type(surface).__name__}")
    return replace(surface, **properties) if properties else surface


@overload
def colloidal_energy(
    vdw: str,
    edl: str,
    h: float,
    radius: float,
    surface: SurfaceProperties | None = ...,
    **properties: Unpack[SurfaceKeywords],
) -> float: ...
@overload
def colloidal_energy(
    vdw: str,
    edl: str,
    h: ArrayInput,
    radius: float,
    surface: SurfaceProperties | None = ...,
    **properties: Unpack[SurfaceKeywords],
) -> FloatArray: ...
@overload
def colloidal_energy(
    vdw: str,
    edl: str,
    h: ArrayLike,
    radius: float,
    surface: SurfaceProperties | None = ...,
    **properties: Unpack[SurfaceKeywords],
) -> Floats: ...
def colloidal_energy(
    vdw: str,
    edl: str,
    h: ArrayLike,
    radius: float,
    surface: SurfaceProperties | None = None,
    **properties: Unpack[SurfaceKeywords],
) -> Floats:
    """Total DLVO sphere-plate energy V_vdw + V_edl [J] (no cutoff).

    The properties are surface, with any keyword property (hamaker, ...,
    eps_r: the fields of SurfaceProperties) replacing its value; zeta
    potentials left as None come from ZETA_TABLE for the concentration.
    """
    s = surface_properties(surface, **properties)
    v = vdw_energy(vdw, h, radius, *s.vdw_args())
    e = edl_energy(edl, h, radius, *s.edl_args())
    return _out(np.asarray(v + e))


@overload
def colloidal_force(
    vdw: str,
    edl: str,
    h: float,
    radius: float,
    surface: SurfaceProperties | None = ...,
    *,
    cutoff: float | None = ...,
    force_limit: float | None = ...,
    **properties: Unpack[SurfaceKeywords],
) -> float: ...
@overload
def colloidal_force(
    vdw: str,
    edl: str,
    h: ArrayInput,
    radius: float,
    surface: SurfaceProperties | None = ...,
    *,
    cutoff: float | None = ...,
    force_limit: float | None = ...,
    **properties: Unpack[SurfaceKeywords],
) -> FloatArray: ...
@overload
def colloidal_force(
    vdw: str,
    edl: str,
    h: ArrayLike,
    radius: float,
    surface: SurfaceProperties | None = ...,
    *,
    cutoff: float | None = ...,
    force_limit: float | None = ...,
    **properties: Unpack[SurfaceKeywords],
) -> Floats: ...
def colloidal_force(
    vdw: str,
    edl: str,
    h: ArrayLike,
    radius: float,
    surface: SurfaceProperties | None = None,
    *,
    cutoff: float | None = None,
    force_limit: float | None = None,
    **properties: Unpack[SurfaceKeywords],
) -> Floats:
    """Scalar colloidal force F_vdw + F_edl [N] as the solver applies it (Algorithm 4).

    Zero unless 0 < h < cutoff (cutoff None: the solver's default 10 d = 20 radius;
    math.inf: no cutoff); |F| clipped to force_limit (None: no clipping).
    Unlike the model functions, h may be <= 0 here (the force is then 0).
    Properties as in colloidal_energy.
    """
    a = _positive("radius", radius)
    cut = 2.0 * a * models.default("colloidal", "cutoff") if cutoff is None else _positive("cutoff", cutoff, allow_inf=True)
    limit = None if force_limit is None else _positive("force_limit", force_limit)
    s = surface_properties(surface, **properties)
    edl_args = s.edl_args()
    hh = np.asarray(h, dtype=float)
    out = np.zeros_like(hh)
    inside = (hh > 0.0) & (hh < cut)
    if np.any(inside):
        hi = hh[inside]
        out[inside] = np.asarray(vdw_force(vdw, hi, a, *s.vdw_args())) + np.asarray(
            edl_force(edl, hi, a, *edl_args)
        )
    else:  # still validate the model names
        _model("vdw", vdw, VDW_MODELS)
        _model("edl", edl, EDL_MODELS)
    if limit is not None:
        out = np.clip(out, -limit, limit)
    return _out(out)
