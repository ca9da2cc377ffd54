"""The supply layer of a deposition channel: which injected particles can reach a wall.

Particles enter a plane channel (gap G, walls at y = 0 and y = G, length L
downstream of the injection plane) with the flux of a uniform concentration
n∞.  Only those that can reach a wall before they leave matter for the
deposition; the others cost a tracked particle each for nothing.  The
*supply layer* is the near-wall part of the inflow that is tracked: centres
within a + b of a wall (a the radius, b the layer's thickness beyond
contact).  Particles are still real ones at the real concentration; only
those beyond the layer are left out.

Share of the deposition from beyond the layer (the "leak").  In the
linear shear u = γ y next to an absorbing wall (Lévêque's problem; y
measured from contact), the probability S(y0, L) that a particle entering
at height y0 survives to x = L obeys the backward equation of its motion,
γ y ∂S/∂ξ = D ∂²S/∂y², ξ = L − x, with S = 1 at ξ = 0 and S = 0 at the
wall: Lévêque's forward problem itself, so S = P(1/3, (y0/δ(L))³)
(regularised lower incomplete gamma), δ(L) = (9 D L/γ)^(1/3).  The
deposition over 0..L from inflow heights beyond b is then

    leak(β) = ∫_β^∞ η Q(1/3, η³) dη / ∫_0^∞ η Q(1/3, η³) dη,   β = b/δ(L),

(the inflow flux γ y0 times the capture probability Q = 1 − P).  It falls
as exp(−β³): 2.3e-5 at β = 2.  The parabolic profile (u < γ y away from the
wall), hindered diffusion near the wall and gravity across the gap at
these sizes make capture from far away less likely still, and an
attractive force only acts within nanometres; so the Lévêque leak bounds
the real one.  ``layer_factor(target)`` gives the β of a target leak.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.special import gammaincc

from pycolloid import physics

__all__ = ["LEAK_TARGET", "SupplyLayer", "layer_factor", "leak_share", "poiseuille_flux_below", "supply_layer"]

#: The leak the automatic layer is sized for: a tenth of the 0.1 % the deposition may lose.
LEAK_TARGET = 1e-4


def _capture_density(eta: float) -> float:
    """η Q(1/3, η³): inflow γ y0 times the capture probability, in units of δ(L)."""
    return eta * gammaincc(1.0 / 3.0, eta**3)


def leak_share(beta: float) -> float:
    """Share of the deposition over 0..L from particles entering beyond β δ(L) (Lévêque, see the module)."""
    if not beta >= 0:
        raise ValueError(f"beta = {beta!r}: need >= 0")
    total = quad(_capture_density, 0.0, math.inf)[0]
    return quad(_capture_density, beta, math.inf)[0] / total


def layer_factor(target: float = LEAK_TARGET) -> float:
    """β = b/δ(L) whose leak share is `target` (0 < target < 1)."""
    if not 0 < target < 1:
        raise ValueError(f"target = {target!r}: need 0 < target < 1")
    return float(brentq(lambda b: leak_share(b) - target, 0.0, 6.0, xtol=1e-10))


def poiseuille_flux_below(y: float, gap: float) -> float:
    """∫_0^y u dy / (U G) of the plane Poiseuille profile u = 6 U (y/G)(1 − y/G): 3 s² − 2 s³, s = y/G."""
    s = min(max(y / gap, 0.0), 1.0)
    return 3.0 * s * s - 2.0 * s**3


@dataclass(frozen=True)
class SupplyLayer:
    """The layer of one scene: thickness beyond contact, its share of the inflow and its leak."""

    thickness: float  #: b [m]: surfaces within b of a wall are tracked
    fraction: float  #: share of the injected (flux-weighted) particles that land in the layers
    leak: float  #: share of the deposition from beyond the layer (Lévêque bound)
    delta_end: float  #: δ(L) [m], Lévêque's layer at the channel's end
    length: float  #: L [m], injection plane to outlet
    diffusivity: float  #: D [m²/s], Stokes-Einstein
    shear_rate: float  #: γ [1/s], 6 U/G

    def text(self) -> str:
        return (f"supply layer b = {self.thickness:.4g} m = {self.thickness / self.delta_end:.3g} delta(L) "
                f"(delta(L) = {self.delta_end:.4g} m, L = {self.length:.4g} m, D = {self.diffusivity:.4g} m^2/s, "
                f"gamma = {self.shear_rate:.4g} 1/s): {self.fraction:.4g} of the inflow tracked; "
                f"deposition from beyond it {self.leak:.3g} ({100 * self.leak:.2g} %, below 0.1 %)")


def supply_layer(*, gap: float, length: float, mean_velocity: float, diameter: float, nu: float, rho: float,
                 T: float, box_y: tuple[float, float], thickness: float | None = None,
                 target: float = LEAK_TARGET) -> SupplyLayer:
    """The supply layer of a plane channel (walls y = 0, G) fed by a flux-weighted plane across box_y.

    thickness None: β(target) δ(L).  The fraction is the Poiseuille flux of the box's part within
    a + b of either wall over the flux of the whole box.
    """
    D = physics.stokes_einstein(diameter, nu=nu, rho=rho, T=T)
    gamma = physics.poiseuille_wall_shear_rate(mean_velocity, gap)
    delta = float(physics.leveque_thickness(length, D, gamma))
    b = layer_factor(target) * delta if thickness is None else thickness
    a = diameter / 2
    lo, hi = box_y
    total = poiseuille_flux_below(hi, gap) - poiseuille_flux_below(lo, gap)
    bottom = max(0.0, poiseuille_flux_below(min(hi, a + b), gap) - poiseuille_flux_below(lo, gap))
    top = max(0.0, poiseuille_flux_below(hi, gap) - poiseuille_flux_below(max(lo, gap - a - b), gap))
    fraction = min(1.0, (bottom + top) / total) if total > 0 else 0.0
    return SupplyLayer(b, fraction, leak_share(b / delta), delta, length, D, gamma)
