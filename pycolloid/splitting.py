"""Importance splitting near a wall (docs/physics.md, Importance splitting).

The solver splits a particle whose gap h falls below a level into ``factor``
copies of a ``factor``-th of its weight, and plays Russian roulette with one
that climbs back out.  This module chooses the levels for a scene's energy
barrier and counts weighted captures with their standard error.

Copies of one injected particle share its ``(origProcId, origId)``, their
ancestor.  Their captures are correlated, the ancestors' are independent:
the variance of a weighted count is the sum over ancestors of the square of
each ancestor's weighted count (a cluster estimate; for unit weights and
one capture per ancestor it is Poisson's N).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

#: The scene's [physics] keys of importance splitting: on, outer and inner level gaps [m], levels, factor
PHYSICS_KEYS = ("splitting", "splitting_outer", "splitting_inner", "splitting_levels", "splitting_factor")

if TYPE_CHECKING:
    from pycolloid.scene import Scene

__all__ = ["PHYSICS_KEYS", "Levels", "WeightedCount", "barrier_levels", "committor", "weighted_count"]


@dataclass(frozen=True)
class Levels:
    """The solver's levels: ``count`` gaps evenly spaced from ``outer`` to ``inner`` [m]."""

    outer: float
    inner: float
    count: int
    factor: int

    @property
    def gain(self) -> int:
        """Copies a particle has at the last level: factor^count (its weight there is 1/gain)."""
        return self.factor**self.count

    def physics_keys(self) -> dict[str, Any]:
        """The scene's [physics] keys that switch it on with these levels (PHYSICS_KEYS, in order)."""
        return dict(zip(PHYSICS_KEYS, (True, self.outer, self.inner, self.count, self.factor), strict=True))


@dataclass(frozen=True)
class WeightedCount:
    """A weighted count, its standard error, and the events and ancestors behind it."""

    total: float
    error: float
    events: int
    ancestors: int

    @property
    def relative_error(self) -> float:
        return self.error / self.total if self.total > 0 else math.inf


def weighted_count(ancestors: np.ndarray, weights: np.ndarray | None = None) -> WeightedCount:
    """Sum of the weights of some events (captures) and its standard error, clustered by ancestor.

    ancestors: one int64 key per event (pycolloid.results.Particles.key); weights: one per event
    (None: 1 each).
    """
    keys = np.asarray(ancestors, dtype=np.int64)
    w = np.ones(len(keys)) if weights is None else np.asarray(weights, dtype=float)
    if len(keys) == 0:
        return WeightedCount(0.0, 0.0, 0, 0)
    _, which = np.unique(keys, return_inverse=True)
    per_ancestor = np.bincount(which, weights=w)
    return WeightedCount(float(w.sum()), float(math.sqrt(np.sum(per_ancestor**2))), len(keys),
                         len(per_ancestor))


def _barrier_and_well(scene: Scene, radius: float | None) -> tuple[float, Any, tuple[float, float] | None,
                                                                   tuple[float, float] | None]:
    """(radius, surface, (barrier energy, gap) or None, (well energy, gap) or None) of the scene's wall."""
    from pycolloid.physics.deposition import scene_radius, scene_surface
    from pycolloid.physics.equilibrium import energy_barrier, secondary_minimum

    ph = scene.physics
    a = radius or scene_radius(scene)
    surface = scene_surface(scene)
    return (a, surface, energy_barrier(ph.van_der_waals, ph.double_layer, a, surface),
            secondary_minimum(ph.van_der_waals, ph.double_layer, a, surface))


def committor(scene: Scene, h: np.ndarray, radius: float | None = None) -> np.ndarray:
    """Probability that a particle at gap h reaches the sink H0·a before the bottom of the secondary minimum.

    One-dimensional normal diffusion in the DLVO energy V with D⊥ = D∞/λ⊥ (the scene's wall hydrodynamics):
    q(h) = ∫_h^{h_w} e^{V/kT} λ⊥ ds / ∫_{H0 a}^{h_w} e^{V/kT} λ⊥ ds, h_w the well's gap (docs/physics.md,
    Importance splitting).  Gaps beyond the well: 0.  radius: the particles' (default: the injected ones').
    """
    from pycolloid.physics.constants import K_B
    from pycolloid.physics.dlvo import colloidal_energy
    from pycolloid.physics.wall_hydrodynamics import wall_drag_normal

    ph = scene.physics
    a, surface, top, well = _barrier_and_well(scene, radius)
    if top is None or well is None:
        raise ValueError("committor: the scene's wall energy has no barrier and secondary minimum")
    s = np.linspace(ph.H0 * a, well[1], 20001)
    v = colloidal_energy(ph.van_der_waals, ph.double_layer, s, a, surface) / (K_B * scene.colloidal.T)
    lam = wall_drag_normal(s / a) if ph.wall_hydrodynamics != "none" else np.ones_like(s)
    f = np.exp(v - np.max(v)) * lam
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(s))])
    q = (cum[-1] - cum) / cum[-1]
    return np.interp(np.asarray(h, dtype=float), s, q, left=1.0, right=0.0)


def barrier_levels(scene: Scene, gain: float, factor: int = 4, radius: float | None = None) -> Levels | None:
    """Levels for the scene's particle-wall energy barrier that multiply a crossing particle about `gain` times.

    The k-th level from the barrier lies where the committor (:func:`committor`) is factor^-(k+1): a copy
    at one level reaches the next with a probability of about 1/factor, so each level holds about as many
    copies as the one before (none crowds, none empties), and a copy at the innermost level crosses with
    a probability of about factor^-2.  No level lies nearer the barrier: copies there nearly all cross
    together and only add to the spread of the weights (measured at 0.03 M: levels from q = 4^-5 to 4^-2
    were as efficient as to 4^-1, with a quarter of the adsorbed copies).  count = ceil(log_factor gain)
    levels, fewer if the well comes first; the solver's levels are evenly spaced in h from the outermost
    to the innermost.  None without a barrier or for
    gain <= 1.  radius: the particles' (default: the injected ones').
    """
    a, _, top, well = _barrier_and_well(scene, radius)
    if top is None or well is None or gain <= 1:
        return None
    h = np.linspace(top[1], well[1], 4001)
    q = committor(scene, h, a)  # falls from about 1/2 at the top to 0 at the well
    count = max(1, math.ceil(math.log(gain) / math.log(factor) - 1e-9))
    gaps = []
    for k in range(2, count + 2):
        beyond = np.nonzero(q < float(factor) ** -k)[0]
        if len(beyond) == 0:
            break
        gaps.append(float(h[beyond[0]]))
    if not gaps:
        return None
    return Levels(outer=gaps[-1], inner=gaps[0], count=len(gaps), factor=factor)
