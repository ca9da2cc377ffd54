"""Extrema of the wall and pair DLVO energy: the energy barrier, the secondary minimum
and the resting separation of a settling particle ("direct computation")."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from pycolloid.physics._validation import FloatArray, Floats, _model, _out, _positive
from pycolloid.physics.constants import (
    CONCENTRATION_DEFAULT,
    EPS_R_DEFAULT,
    G_DEFAULT,
    HAMAKER_DEFAULT,
    RADIUS_DEFAULT,
    RHO_DEFAULT,
    RHO_P_DEFAULT,
    T_DEFAULT,
    VALENCE_DEFAULT,
    WAVELENGTH_DEFAULT,
)
from pycolloid.physics.dlvo import (
    EDL_MODELS,
    VDW_MODELS,
    VDW_SPHERE_SPHERE_MODELS,
    _zetas,
    colloidal_energy,
    colloidal_force,
    edl_energy_sphere_sphere,
    edl_force_sphere_sphere,
    reduced_radius,
    vdw_energy_sphere_sphere,
    vdw_force_sphere_sphere,
    zeta_potentials,
)
from pycolloid.physics.drag import particle_weight

# --- extrema and equilibrium --------------------------------------------------------

_SCAN = np.geomspace(1e-11, 1e-5, 4001)  #: 0.01 nm .. 10 um, 0.35 % steps
_XTOL = 1e-22
_RTOL = 4.0 * np.finfo(float).eps


def _crossings(values: FloatArray, rising: bool) -> NDArray[np.intp]:
    """Indices i with a sign change values[i] -> values[i+1] (rising: - to +)."""
    lo, hi = values[:-1], values[1:]
    if rising:
        return np.flatnonzero((lo < 0.0) & (hi >= 0.0))
    return np.flatnonzero((lo > 0.0) & (hi <= 0.0))


def _root(f: Callable[[float], float], i: int) -> float:
    return float(brentq(f, _SCAN[i], _SCAN[i + 1], xtol=_XTOL, rtol=_RTOL, maxiter=500))


class _Wall:
    """Uncut DLVO force/energy of one particle-wall configuration, for root finding."""

    def __init__(
        self,
        vdw: str,
        edl: str,
        radius: float,
        *,
        hamaker: float,
        wavelength: float,
        concentration: float,
        zeta_p: float | None,
        zeta_w: float | None,
        valence: float,
        T: float,
        eps_r: float,
    ) -> None:
        self.vdw = _model("vdw", vdw, VDW_MODELS)
        self.edl = _model("edl", edl, EDL_MODELS)
        self.a = _positive("radius", radius)
        zp, zw = _zetas(concentration, zeta_p, zeta_w)
        self.kw: dict[str, float] = {
            "hamaker": hamaker,
            "wavelength": wavelength,
            "concentration": concentration,
            "zeta_p": zp,
            "zeta_w": zw,
            "valence": valence,
            "T": T,
            "eps_r": eps_r,
        }

    def force(self, h: ArrayLike) -> Floats:
        return colloidal_force(self.vdw, self.edl, h, self.a, cutoff=math.inf, **self.kw)

    def energy(self, h: ArrayLike) -> Floats:
        return colloidal_energy(self.vdw, self.edl, h, self.a, **self.kw)

    def barrier(self) -> tuple[float, float] | None:
        """Outermost local maximum of V: F rises through 0 with h."""
        idx = _crossings(np.asarray(self.force(_SCAN)), rising=True)
        if idx.size == 0:
            return None
        h = _root(lambda x: float(self.force(x)), int(idx[-1]))
        return float(self.energy(h)), h

    def outermost_stable_root(self, load: float) -> float | None:
        """Outermost h where F - load falls through 0 (stable), beyond the barrier."""
        b = self.barrier()
        if b is None:
            return None
        idx = _crossings(np.asarray(self.force(_SCAN)) - load, rising=False)
        idx = idx[_SCAN[idx + 1] > b[1]]
        if idx.size == 0:
            return None
        h = _root(lambda x: float(self.force(x)) - load, int(idx[-1]))
        return h if h > b[1] else None


def energy_barrier(
    vdw: str,
    edl: str,
    radius: float = RADIUS_DEFAULT,
    *,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    concentration: float = CONCENTRATION_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> tuple[float, float] | None:
    """DLVO energy barrier (height V [J], position h [m]), or None if V has no maximum (SPEC 3.4).

    The outermost local maximum of V_vdw + V_edl for 0.01 nm < h < 10 um,
    located to full double precision as the root of F = -dV/dh.
    """
    return _Wall(
        vdw,
        edl,
        radius,
        hamaker=hamaker,
        wavelength=wavelength,
        concentration=concentration,
        zeta_p=zeta_p,
        zeta_w=zeta_w,
        valence=valence,
        T=T,
        eps_r=eps_r,
    ).barrier()


def secondary_minimum(
    vdw: str,
    edl: str,
    radius: float = RADIUS_DEFAULT,
    *,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    concentration: float = CONCENTRATION_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> tuple[float, float] | None:
    """Secondary minimum (depth, h [m]) beyond the energy barrier, or None (SPEC 3.4).

    depth is the total energy V(h) [J] at the minimum: negative for an
    attractive well. Same as resting_separation with g = 0.
    """
    w = _Wall(
        vdw,
        edl,
        radius,
        hamaker=hamaker,
        wavelength=wavelength,
        concentration=concentration,
        zeta_p=zeta_p,
        zeta_w=zeta_w,
        valence=valence,
        T=T,
        eps_r=eps_r,
    )
    h = w.outermost_stable_root(0.0)
    return None if h is None else (float(w.energy(h)), h)


def resting_separation(
    vdw: str = "Gregory",
    edl: str = "LSA",
    radius: float = RADIUS_DEFAULT,
    *,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    concentration: float = CONCENTRATION_DEFAULT,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> float | None:
    """Resting separation h* [m] of a particle settling onto a wall ("direct computation", SPEC 3.4).

    The outermost root of F_vdw(h) + F_edl(h) - (rho_p - rho) V_p g = 0
    beyond the energy barrier (g is the magnitude, directed into the wall),
    solved with brentq to full double precision. None when V has no barrier
    or the weight exceeds the repulsion (the particle reaches the wall), as at
    0.1 M with the SPEC 10 properties. Omitted arguments: SPEC 10 values;
    zeta potentials from the SPEC 10 table for the concentration.
    """
    w = _Wall(
        vdw,
        edl,
        radius,
        hamaker=hamaker,
        wavelength=wavelength,
        concentration=concentration,
        zeta_p=zeta_p,
        zeta_w=zeta_w,
        valence=valence,
        T=T,
        eps_r=eps_r,
    )
    return w.outermost_stable_root(particle_weight(radius, rho_p, rho, g))


class _Pair(_Wall):
    """Uncut DLVO sphere-sphere force/energy of two spheres (SPEC 3.3), for root finding."""

    def __init__(self, vdw: str, edl: str, a1: float, a2: float, **kw: float | None) -> None:
        super().__init__(vdw, edl, reduced_radius(a1, a2), **kw)  # type: ignore[arg-type]
        _model("vdw", vdw, VDW_SPHERE_SPHERE_MODELS)
        self.a1, self.a2 = float(a1), float(a2)
        k = self.kw
        self.vdw_args = (k["hamaker"], k["wavelength"])
        self.edl_args = (k["concentration"], k["zeta_p"], k["zeta_w"], k["valence"], k["T"], k["eps_r"])

    def force(self, h: ArrayLike) -> Floats:
        return _out(np.asarray(vdw_force_sphere_sphere(self.vdw, h, self.a1, self.a2, *self.vdw_args))
                    + np.asarray(edl_force_sphere_sphere(self.edl, h, self.a1, self.a2, *self.edl_args)))

    def energy(self, h: ArrayLike) -> Floats:
        return _out(np.asarray(vdw_energy_sphere_sphere(self.vdw, h, self.a1, self.a2, *self.vdw_args))
                    + np.asarray(edl_energy_sphere_sphere(self.edl, h, self.a1, self.a2, *self.edl_args)))


def pair_resting_separation(
    vdw: str = "Gregory",
    edl: str = "LSA",
    a1: float = RADIUS_DEFAULT,
    a2: float = RADIUS_DEFAULT,
    *,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    concentration: float = CONCENTRATION_DEFAULT,
    zeta_1: float | None = None,
    zeta_2: float | None = None,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> float | None:
    """Resting separation h* [m] of two spheres under their mutual DLVO force alone (SPEC 3.3, 9).

    The outermost root of F_vdw_ss(h) + F_edl_ss(h) = 0 beyond the energy
    barrier where the force falls through zero (the secondary minimum of the
    pair energy), with the sphere-sphere forms of vdw_force_sphere_sphere and
    edl_force_sphere_sphere (reduced radius a1 a2/(a1 + a2)), solved with
    brentq to full double precision. None without a barrier or a minimum
    beyond it. Zeta potentials left as None are the particle's of the SPEC 10
    table for the concentration (identical particles, as the solver's
    particle-particle force). Czarnecki has no sphere-sphere form: PycolloidError.
    """
    if zeta_1 is None or zeta_2 is None:
        zp = zeta_potentials(concentration)[0]
        zeta_1 = zp if zeta_1 is None else zeta_1
        zeta_2 = zp if zeta_2 is None else zeta_2
    pair = _Pair(
        vdw,
        edl,
        a1,
        a2,
        hamaker=hamaker,
        wavelength=wavelength,
        concentration=concentration,
        zeta_p=zeta_1,
        zeta_w=zeta_2,
        valence=valence,
        T=T,
        eps_r=eps_r,
    )
    return pair.outermost_stable_root(0.0)
