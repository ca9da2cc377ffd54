"""Extrema of the wall and pair DLVO energy: the energy barrier, the secondary minimum
and the resting separation of a settling particle ("direct computation")."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from typing import Unpack

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from pycolloid.physics._validation import FloatArray, Floats, _model, _out, _positive
from pycolloid.physics.constants import (
    G_DEFAULT,
    RADIUS_DEFAULT,
    RHO_DEFAULT,
    RHO_P_DEFAULT,
)
from pycolloid.physics.dlvo import (
    EDL_MODELS,
    VDW_MODELS,
    VDW_SPHERE_SPHERE_MODELS,
    SurfaceKeywords,
    SurfaceProperties,
    colloidal_energy,
    colloidal_force,
    edl_energy_sphere_sphere,
    edl_force_sphere_sphere,
    reduced_radius,
    surface_properties,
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

    def __init__(self, vdw: str, edl: str, radius: float, surface: SurfaceProperties) -> None:
        self.vdw = _model("vdw", vdw, VDW_MODELS)
        self.edl = _model("edl", edl, EDL_MODELS)
        self.a = _positive("radius", radius)
        self.surface = surface.with_zetas()

    def force(self, h: ArrayLike) -> Floats:
        return colloidal_force(self.vdw, self.edl, h, self.a, self.surface, cutoff=math.inf)

    def energy(self, h: ArrayLike) -> Floats:
        return colloidal_energy(self.vdw, self.edl, h, self.a, self.surface)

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
    surface: SurfaceProperties | None = None,
    **properties: Unpack[SurfaceKeywords],
) -> tuple[float, float] | None:
    """DLVO energy barrier (height V [J], position h [m]), or None if V has no maximum.

    The outermost local maximum of V_vdw + V_edl for 0.01 nm < h < 10 um,
    located to full double precision as the root of F = -dV/dh. Properties
    as in colloidal_energy (surface, keywords replacing its fields).
    """
    return _Wall(vdw, edl, radius, surface_properties(surface, **properties)).barrier()


def secondary_minimum(
    vdw: str,
    edl: str,
    radius: float = RADIUS_DEFAULT,
    surface: SurfaceProperties | None = None,
    **properties: Unpack[SurfaceKeywords],
) -> tuple[float, float] | None:
    """Secondary minimum (depth, h [m]) beyond the energy barrier, or None.

    depth is the total energy V(h) [J] at the minimum: negative for an
    attractive well. Same as resting_separation with g = 0.
    """
    w = _Wall(vdw, edl, radius, surface_properties(surface, **properties))
    h = w.outermost_stable_root(0.0)
    return None if h is None else (float(w.energy(h)), h)


def resting_separation(
    vdw: str = "Gregory",
    edl: str = "LSA",
    radius: float = RADIUS_DEFAULT,
    surface: SurfaceProperties | None = None,
    *,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    **properties: Unpack[SurfaceKeywords],
) -> float | None:
    """Resting separation h* [m] of a particle settling onto a wall ("direct computation").

    The outermost root of F_vdw(h) + F_edl(h) - (rho_p - rho) V_p g = 0
    beyond the energy barrier (g is the magnitude, directed into the wall),
    solved with brentq to full double precision. None when V has no barrier
    or the weight exceeds the repulsion (the particle reaches the wall), as at
    0.1 M with the default properties. Omitted arguments: the constants'
    defaults; zeta potentials from ZETA_TABLE for the concentration.
    """
    w = _Wall(vdw, edl, radius, surface_properties(surface, **properties))
    return w.outermost_stable_root(particle_weight(radius, rho_p, rho, g))


class _Pair(_Wall):
    """Uncut DLVO sphere-sphere force/energy of two spheres, for root finding.

    surface.zeta_p and surface.zeta_w are the zeta potentials of sphere 1 and sphere 2.
    """

    def __init__(self, vdw: str, edl: str, a1: float, a2: float, surface: SurfaceProperties) -> None:
        super().__init__(vdw, edl, reduced_radius(a1, a2), surface)
        _model("vdw", vdw, VDW_SPHERE_SPHERE_MODELS)
        self.a1, self.a2 = float(a1), float(a2)

    def force(self, h: ArrayLike) -> Floats:
        s = self.surface
        return _out(np.asarray(vdw_force_sphere_sphere(self.vdw, h, self.a1, self.a2, *s.vdw_args()))
                    + np.asarray(edl_force_sphere_sphere(self.edl, h, self.a1, self.a2, *s.edl_args())))

    def energy(self, h: ArrayLike) -> Floats:
        s = self.surface
        return _out(np.asarray(vdw_energy_sphere_sphere(self.vdw, h, self.a1, self.a2, *s.vdw_args()))
                    + np.asarray(edl_energy_sphere_sphere(self.edl, h, self.a1, self.a2, *s.edl_args())))


def pair_resting_separation(
    vdw: str = "Gregory",
    edl: str = "LSA",
    a1: float = RADIUS_DEFAULT,
    a2: float = RADIUS_DEFAULT,
    surface: SurfaceProperties | None = None,
    *,
    zeta_1: float | None = None,
    zeta_2: float | None = None,
    **properties: Unpack[SurfaceKeywords],
) -> float | None:
    """Resting separation h* [m] of two spheres under their mutual DLVO force alone.

    The outermost root of F_vdw_ss(h) + F_edl_ss(h) = 0 beyond the energy
    barrier where the force falls through zero (the secondary minimum of the
    pair energy), with the sphere-sphere forms of vdw_force_sphere_sphere and
    edl_force_sphere_sphere (reduced radius a1 a2/(a1 + a2)), solved with
    brentq to full double precision. None without a barrier or a minimum
    beyond it. zeta_1 and zeta_2 are the spheres' zeta potentials (they
    replace surface's zeta_p and zeta_w); left as None there too, the particle's
    of ZETA_TABLE for the concentration (identical particles, as the solver's
    particle-particle force). Czarnecki has no sphere-sphere form: PycolloidError.
    """
    s = surface_properties(surface, **properties)
    z1 = s.zeta_p if zeta_1 is None else zeta_1
    z2 = s.zeta_w if zeta_2 is None else zeta_2
    if z1 is None or z2 is None:
        zp = zeta_potentials(s.concentration)[0]
        z1 = zp if z1 is None else z1
        z2 = zp if z2 is None else z2
    return _Pair(vdw, edl, a1, a2, replace(s, zeta_p=z1, zeta_w=z2)).outermost_stable_root(0.0)
