"""Deposition of Brownian particles onto the walls of a plane channel.

Three levels of theory, each a limit of the next:

- Leveque (1928): convective diffusion of point particles in a linear shear
  flow onto a perfectly absorbing wall, j = n_inf D / (Gamma(4/3) (9 D x/gamma)^(1/3))
  (leveque_flux, and leveque_flux_of_inlet for particles entering over a stretch of wall).
- The continuum theory with interactions (Adamczyk & van de Ven 1981), solved
  by channel_deposition and, for a validated scene, scene_deposition:

      u_p(y) dn/dx = -dJ/dy,   J = -(D_inf/lambda_perp(h)) (dn/dy + n dphi/dy),

  y the particle centre's distance from the bottom wall, h its gap to the
  nearer wall, u_p the Poiseuille speed at the centre, lambda_perp Brenner's
  normal drag factor (wall_drag_normal), phi = Phi/kT with Phi the wall
  potential of both walls plus gravity's W y. Perfect sinks n = 0 at h = H0 a
  on both walls; the injection enters as a source.
- The interaction-force boundary layer (Ruckenstein & Prieve 1973): the
  interaction layer as a first-order surface reaction of rate
  k_f = D_inf / int [lambda_perp e^phi - 1] dh in series with Leveque transport
  (ruckenstein_prieve_rate, ruckenstein_prieve_flux).

Discretisation of the continuum theory (details in docs/deposition_theory.md):

- Across the gap, finite volumes on nodes that are geometric in h from each
  sink (cells_per_decade, 40 by default: 6 % steps, so the Debye length and the
  Van der Waals well are resolved without thousands of nodes) and uniform
  (max_spacing, gap/600) in the bulk; one grid spans both walls, so gravity
  and the two walls' potentials need no matching condition.
- Between nodes, the flux is exponentially fitted: with J constant across a
  cell, J = (n_i e^phi_i - n_(i+1) e^phi_(i+1)) / int lambda e^phi / D_inf dy,
  the integral summed over sub-cells with phi linear on each (exact
  exponential integration: the Scharfetter-Gummel weights B(t) = t/(e^t - 1)).
  The flux is exact for any potential step in a cell, so a 20 kT barrier or a
  200 kT well next to contact needs no extra resolution, and n e^phi = const
  (equilibrium) is reproduced exactly.
- Along x, BDF2 on geometric steps from the start of the injection
  (backward Euler for the first step, after the injection ends and after a
  step much longer than the one before): L-stable, so the stiff near-wall
  volumes (tiny speed and width, fast diffusion) are damped instead of
  ringing as under Crank-Nicolson. The fluxes at the requested x are cubic
  splines of the nodal values in ln(x - x1).
- The deposition flux is the exponentially fitted flux into each sink.

Measured (tests/test_deposition_theory.py): Leveque's flux to 3e-4 for a
linear shear; with the Poiseuille profile to 0.5 % where the layer is thinner
than 2.5 % of the gap; refinement (4x nodes, 4x steps) changes the
deposition scene's flux by less than 3e-4, with or without an 18 kT barrier.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, overload

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline
from scipy.linalg import solve_banded
from scipy.optimize import brentq

from pycolloid.physics.brownian import stokes_einstein
from pycolloid.physics.constants import K_B
from pycolloid.physics.dlvo import (
    SurfaceProperties,
    colloidal_energy,
    hydrophobic_energy,
)
from pycolloid.physics.drag import particle_weight
from pycolloid.physics.wall_hydrodynamics import (
    wall_drag_normal,
    wall_drag_parallel,
    wall_shear_force_factor,
)

if TYPE_CHECKING:
    from pycolloid.scene import Scene

from pycolloid.errors import PycolloidError
from pycolloid.physics._validation import (
    ArrayInput,
    FloatArray,
    Floats,
    _finite,
    _out,
    _positive,
)

# --- deposition in channel flow: the Leveque solution ---------------------------------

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


# --- deposition with interactions: convection, hindered diffusion and migration -----------


def bernoulli(t: ArrayLike) -> FloatArray:
    """B(t) = t / (e^t - 1), 1 at t = 0: the weight of the Scharfetter-Gummel flux.

    Evaluated without overflow or cancellation: B(t) -> -t for t << 0, t e^(-t) for t >> 0.
    """
    tt = np.asarray(t, dtype=float)
    out = np.ones_like(tt)
    big = np.abs(tt) > 1e-8
    tb = tt[big]
    with np.errstate(over="ignore"):
        out[big] = np.where(tb > 0.0, tb * np.exp(-tb) / -np.expm1(-tb), tb / np.expm1(tb))
    return out


def _sink_grid(h_sink: float, half: float, cells_per_decade: int, max_spacing: float) -> FloatArray:
    """Gaps h from h_sink to half: geometric (cells_per_decade) until the spacing reaches max_spacing,
    then uniform; the last cell is stretched to end at half."""
    ratio = 10.0 ** (1.0 / cells_per_decade)
    h_switch = max_spacing / (ratio - 1.0)
    if h_switch <= h_sink:
        n_log = 0
    else:
        n_log = int(math.ceil(math.log(min(h_switch, half) / h_sink) / math.log(ratio)))
    geometric = h_sink * ratio ** np.arange(n_log + 1)
    geometric = geometric[geometric < half]
    start = geometric[-1]
    n_uniform = max(1, int(math.ceil((half - start) / max_spacing)))
    uniform = np.linspace(start, half, n_uniform + 1)[1:]
    return np.concatenate([geometric, uniform])


@dataclass(frozen=True)
class ChannelInlet:
    """Where particles enter the channel: injected at `rate` [1/s] per `width` [m] of the channel
    (along the walls, across the flow) uniformly over x1 <= x <= x2 and, for the centre's distance y
    from the bottom wall, y1 <= y <= y2; with density proportional to the fluid speed when
    flux_weighted, else uniform in volume. x1 == x2 injects on a plane."""

    x1: float
    x2: float
    y1: float
    y2: float
    rate: float
    width: float
    flux_weighted: bool = True


@dataclass(frozen=True)
class ChannelDeposition:
    """Steady deposition flux along the two walls of a plane channel (x from the channel inlet)."""

    x: FloatArray  #: distance from the channel inlet [m]
    bottom: FloatArray  #: flux onto the bottom wall (y = 0) [1/(m^2 s)]
    top: FloatArray  #: flux onto the top wall (y = gap) [1/(m^2 s)]
    n_inf: float  #: bulk concentration of the injected stream [1/m^3]
    leveque: FloatArray  #: Leveque flux of the same inlet, D_inf and wall shear rate [1/(m^2 s)]
    nodes: int  #: grid points across the gap
    steps: int  #: marching steps along x
    #: Particle balance per width of channel [1/(m s)], from the marching nodes up to max(x): injected,
    #: deposited on (bottom, top) (trapezoidal rule in x), and carried on past max(x) (int u n dy).
    injected: float = 0.0
    deposited: tuple[float, float] = (0.0, 0.0)
    outflow: float = 0.0

    def ratio(self, wall: str) -> FloatArray:
        """j / j_Leveque along `wall` ("bottom" or "top"); nan where the Leveque flux is 0."""
        j = {"bottom": self.bottom, "top": self.top}[wall]
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(self.leveque > 0.0, j / self.leveque, np.nan)


def _inlet_stream(inlet: ChannelInlet, gap: float, mean_velocity: float) -> float:
    """Particle-carrying flow rate per width [m^2/s] through y1..y2: int u dy of the Poiseuille profile."""
    def cumulative(y: float) -> float:  # int_0^y 6 U (s/G)(1 - s/G) ds
        s = y / gap
        return 6.0 * mean_velocity * gap * (s * s / 2.0 - s**3 / 3.0)
    return cumulative(inlet.y2) - cumulative(inlet.y1)


def inlet_concentration(inlet: ChannelInlet, gap: float, mean_velocity: float) -> float:
    """n_inf = rate / (width int_{y1}^{y2} u dy) [1/m^3]: the bulk (flow-averaged) concentration of
    the injected stream, the n_inf of the Leveque flux."""
    return inlet.rate / (inlet.width * _inlet_stream(inlet, gap, mean_velocity))


def leveque_flux_of_inlet(x: ArrayLike, inlet: ChannelInlet, n_inf: float, D: float, shear_rate: float) -> FloatArray:
    """Leveque's flux for particles that enter uniformly over x1..x2 [1/(m^2 s)].

    Each slice x1 <= xi <= x2 starts a Leveque layer of concentration n_inf at xi (the problem is
    linear), so j(x) = (1/(x2 - x1)) int_{x1}^{min(x, x2)} j_L(x - xi) dxi
    = (3/2) C n_inf D^(2/3) gamma^(1/3) [(x - x1)^(2/3) - (x - min(x, x2))^(2/3)] / (x2 - x1);
    j_L(x - x1) for a plane inlet, 0 upstream of x1.
    """
    xx = np.asarray(x, dtype=float)
    scale = LEVEQUE_CONSTANT * n_inf * D ** (2.0 / 3.0) * shear_rate ** (1.0 / 3.0)
    s = np.maximum(xx - inlet.x1, 0.0)
    if inlet.x2 <= inlet.x1:
        with np.errstate(divide="ignore"):
            return np.where(s > 0.0, scale * s ** (-1.0 / 3.0), 0.0)
    e = np.maximum(xx - inlet.x2, 0.0)
    return 1.5 * scale * (s ** (2.0 / 3.0) - e ** (2.0 / 3.0)) / (inlet.x2 - inlet.x1)



def _face_coefficients(
    y: FloatArray, a: float, gap: float, D: float,
    potential: Callable[[FloatArray, FloatArray], FloatArray] | None,
    drag_normal: Callable[[FloatArray], FloatArray] | None,
    sub_cells: int,
) -> tuple[FloatArray, FloatArray]:
    """(forward, backward) with J_(i+1/2) = forward_i n_i - backward_i n_(i+1) between nodes y_i, y_(i+1).

    With J constant across the cell, J = -(D/lambda) e^(-phi) d(n e^phi)/dy integrates to
    J = (n_i e^(phi_i) - n_(i+1) e^(phi_(i+1))) / R,  R = int lambda e^phi / D dy.
    R is summed over sub_cells pieces, each with lambda at its midpoint and phi linear across it
    (integrated exactly: Delta e^(phi_a) / B(phi_b - phi_a)), all exponents shifted by the cell's
    largest phi so nothing overflows. One piece is the Scharfetter-Gummel flux.
    """
    if isinstance(sub_cells, bool) or int(sub_cells) < 1:
        raise PycolloidError(f"sub_cells must be an integer >= 1, got {sub_cells!r}")
    m = int(sub_cells)
    t = np.linspace(0.0, 1.0, m + 1)
    ys = y[:-1, None] + np.diff(y)[:, None] * t[None, :]  # cells x (m + 1) sub-points
    ys[:, 0], ys[:, -1] = y[:-1], y[1:]

    def phi_at(yy: FloatArray) -> FloatArray:
        if potential is None:
            return np.zeros_like(yy)
        return np.asarray(potential(yy - a, np.maximum(gap - a - yy, 0.0)), dtype=float)

    ph = phi_at(ys.ravel()).reshape(ys.shape)
    mid = 0.5 * (ys[:, 1:] + ys[:, :-1])
    if drag_normal is None or a == 0.0:
        lam = np.ones_like(mid)
    else:
        near = np.minimum(mid - a, gap - a - mid)
        lam = np.asarray(drag_normal(near.ravel() / a)).reshape(mid.shape)
    top = ph.max(axis=1, keepdims=True)
    pieces = np.diff(ys, axis=1) * lam * np.exp(ph[:, :-1] - top) / bernoulli(np.diff(ph, axis=1))
    resistance = pieces.sum(axis=1) / D
    return np.exp(ph[:, 0] - top[:, 0]) / resistance, np.exp(ph[:, -1] - top[:, 0]) / resistance



def _interpolate(x: FloatArray, nodes: FloatArray, j: FloatArray, x1: float, x2: float | None) -> FloatArray:
    """j at x from its values on the marching nodes: cubic splines in ln(x - x1), one on each side of
    x2 (where the source stops and j has a kink); 0 upstream of x1."""
    out = np.zeros_like(x, dtype=float)
    s_nodes = np.log(np.maximum(nodes[1:] - x1, 1e-300))
    jn = j[1:]
    k2 = len(jn) if x2 is None else int(np.searchsorted(nodes[1:], x2)) + 1
    for lo, hi, pick in ((0, k2, (x > x1) & (x <= (np.inf if x2 is None else x2))), (k2 - 1, len(jn), x > (x2 or np.inf))):
        if np.any(pick) and hi - lo >= 4:
            spline = CubicSpline(s_nodes[lo:hi], jn[lo:hi])
            out[pick] = spline(np.log(np.clip(x[pick] - x1, nodes[lo + 1] - x1, nodes[hi] - x1)))
    return out

def _bdf2(nodes: FloatArray, k: int, n: FloatArray, previous: FloatArray, restart: bool = False
          ) -> tuple[float, FloatArray]:
    """(c0, history) of step k of variable-step BDF2 on `nodes`: (c0 n_k - history)/step is the derivative.

    L-stable, so stiff near-wall modes (tiny volumes, fast diffusion) are damped, not left ringing as by
    Crank-Nicolson. Backward Euler (1, n) for the first step, on a restart, and after a step far longer than
    the one before: variable-step BDF2 is zero-stable only for step ratios below 1 + sqrt 2.
    """
    w = (nodes[k] - nodes[k - 1]) / (nodes[k - 1] - nodes[k - 2]) if k > 1 else math.inf
    if w > 1.5 or restart:
        return 1.0, n
    return (1.0 + 2.0 * w) / (1.0 + w), (1.0 + w) * n - w * w / (1.0 + w) * previous


def channel_deposition(
    x: ArrayLike,
    *,
    gap: float,
    mean_velocity: float,
    radius: float,
    D_inf: float,
    h_sink: float,
    inlet: ChannelInlet,
    potential: Callable[[FloatArray, FloatArray], FloatArray] | None = None,
    drag_normal: Callable[[FloatArray], FloatArray] | None = None,
    velocity_factor: Callable[[FloatArray], FloatArray] | None = None,
    profile: str = "poiseuille",
    cells_per_decade: int = 40,
    max_spacing: float | None = None,
    steps: int = 400,
    sub_cells: int = 8,
) -> ChannelDeposition:
    """Steady deposition flux onto both walls of a plane channel: the convection-diffusion-migration
    equation of Adamczyk & van de Ven (1981), solved on the whole gap.

        u_p(y) dn/dx = -dJ/dy + s(x, y),   J = -(D_inf / lambda(h)) (dn/dy + n dphi/dy),

    y the centre's distance from the bottom wall (h = y - radius from it, gap - radius - y from the
    top), u_p the Poiseuille speed at the centre (times velocity_factor(h/a) of the nearer wall if
    given), lambda = drag_normal(h/a) of the nearer wall (1 if None), phi = potential(h_bottom, h_top)
    the energy over kT (0 if None), s the injection of `inlet`. n = 0 on the sinks h = h_sink at both
    walls, n = 0 at the channel inlet x = 0. profile "linear" replaces the Poiseuille speed by the
    wall shear gamma y near the bottom wall (Leveque's problem; the top wall then sees no flow).

    Discretisation (module docs/deposition_theory.md): finite volumes across the gap on a grid
    geometric from each sink (cells_per_decade) and uniform (max_spacing, default gap/600) in the
    bulk, exponentially fitted (Scharfetter-Gummel) fluxes between nodes, their resistance integrated
    over sub_cells pieces of each cell, and BDF2 marching in x on `steps` geometric
    steps from x1 (the first backward Euler). Returns the fluxes at x (distances from
    the channel inlet [m]).
    """
    xs = np.asarray(x, dtype=float)
    if profile not in ("poiseuille", "linear"):
        raise PycolloidError(f"profile {profile!r} is not known; accepted: poiseuille, linear")
    if isinstance(steps, bool) or int(steps) < 10:
        raise PycolloidError(f"steps must be an integer >= 10, got {steps!r}")
    if isinstance(cells_per_decade, bool) or int(cells_per_decade) < 5:
        raise PycolloidError(f"cells_per_decade must be an integer >= 5, got {cells_per_decade!r}")
    G = _positive("gap", gap)
    a = float(radius)
    if not (a >= 0.0 and 2.0 * a < G):
        raise PycolloidError(f"radius must be >= 0 and below half the gap {G!r} m, got {radius!r}")
    hs = _positive("h_sink", h_sink)
    D = _positive("D_inf", D_inf)
    U = _finite("mean_velocity", mean_velocity)
    half = 0.5 * G - a
    if hs >= half:
        raise PycolloidError(f"h_sink {h_sink!r} m leaves no room in the gap {G!r} m")
    spacing = G / 600.0 if max_spacing is None else _positive("max_spacing", max_spacing)
    h_half = _sink_grid(hs, half, int(cells_per_decade), spacing)
    # Nodes across the gap: the bottom half's gaps, then the top half mirrored (centre node shared).
    y = np.concatenate([a + h_half, (G - a - h_half[::-1])[1:]])
    h_b = y - a
    h_t = np.maximum(G - a - y, 0.0)
    h_near = np.minimum(h_b, h_t)
    y_face = 0.5 * (y[1:] + y[:-1])
    forward, backward = _face_coefficients(y, a, G, D, potential, drag_normal, sub_cells)
    if profile == "linear":
        u = 6.0 * abs(U) / G * y
    else:
        u = 6.0 * abs(U) * y * (G - y) / G**2
    if velocity_factor is not None and a > 0.0:
        u = u * np.asarray(velocity_factor(h_near / a))
    width = np.empty_like(y)  # control-volume widths
    width[1:-1] = 0.5 * (y[2:] - y[:-2])
    width[0] = width[-1] = 0.0
    inner = slice(1, len(y) - 1)
    m = len(y) - 2
    # Net outflow of volume i: (A n)_i, tridiagonal over the unknowns 1..N-2 (n = 0 at both sinks).
    diag = forward[1:] + backward[:-1]
    upper = -backward[1:-1]  # coefficient of n_{i+1} in row i
    lower = -forward[1:-1]  # coefficient of n_{i-1} in row i

    # Injection source per unit volume and x-length of the inlet, by volume (cell overlap with y1..y2).
    lo = np.concatenate([[y[0]], y_face])
    hi = np.concatenate([y_face, [y[-1]]])
    overlap = np.clip(np.minimum(hi, inlet.y2) - np.maximum(lo, inlet.y1), 0.0, None)
    if inlet.flux_weighted:
        density = u * overlap / _inlet_stream(inlet, G, U)  # share of the particles in volume i
    else:
        density = overlap / (inlet.y2 - inlet.y1)
    per_width = inlet.rate / inlet.width
    source = (per_width * density)[inner]  # particles per x-length and time entering volume i
    x_end = float(np.max(xs)) if xs.size else 0.0
    x_nodes = inlet.x1 + (x_end - inlet.x1) * np.concatenate([[0.0], np.geomspace(1e-7, 1.0, int(steps))])
    ends_inside = inlet.x1 < inlet.x2 < x_end
    if ends_inside:  # the source stops at x2: the nearest node moves there (step ratios stay near 1)
        x_nodes[max(2, int(np.argmin(np.abs(x_nodes - inlet.x2))))] = inlet.x2
    store = (u * width)[inner]
    n = np.zeros(m)
    if inlet.x2 <= inlet.x1:  # a plane inlet: the stream's profile at x1
        with np.errstate(invalid="ignore", divide="ignore"):
            n = np.where(store > 0.0, source / store, 0.0)
    j_bottom = np.zeros(len(x_nodes))
    j_top = np.zeros(len(x_nodes))
    ab = np.zeros((3, m))
    ab[0, 1:] = upper
    ab[2, :-1] = lower
    previous = n
    for k in range(1, len(x_nodes)):
        dx = x_nodes[k] - x_nodes[k - 1]
        gained = 0.0
        if inlet.x2 > inlet.x1:
            gained = max(0.0, min(x_nodes[k], inlet.x2) - max(x_nodes[k - 1], inlet.x1)) / (inlet.x2 - inlet.x1)
        # Restarted after the source's end (a kink in x)
        c0, history = _bdf2(x_nodes, k, n, previous, restart=x_nodes[k - 1] == inlet.x2)
        ab[1] = c0 * store / dx + diag
        previous = n
        n = solve_banded((1, 1), ab, store / dx * history + source * gained / dx)
        j_bottom[k] = backward[0] * n[0]  # -J_(1/2), n = 0 on the sink
        j_top[k] = forward[-1] * n[-1]  # J_(N-3/2)
    bottom = _interpolate(xs, x_nodes, j_bottom, inlet.x1, inlet.x2 if ends_inside else None)
    top = _interpolate(xs, x_nodes, j_top, inlet.x1, inlet.x2 if ends_inside else None)
    n_inf = inlet_concentration(inlet, G, U)
    shear = poiseuille_wall_shear_rate(U, G)
    injected = per_width * (min(1.0, max(0.0, (x_end - inlet.x1) / (inlet.x2 - inlet.x1)))
                            if inlet.x2 > inlet.x1 else float(x_end > inlet.x1))
    return ChannelDeposition(xs, bottom, top, n_inf, leveque_flux_of_inlet(xs, inlet, n_inf, D, shear),
                             len(y), len(x_nodes) - 1, injected,
                             (float(np.trapezoid(j_bottom, x_nodes)), float(np.trapezoid(j_top, x_nodes))),
                             float(np.sum(store * n)))


# --- a scene's deposition ------------------------------------------------------------------


def scene_surface(scene: Scene) -> SurfaceProperties:
    """The SurfaceProperties of a scene's [colloidal] block."""
    c = scene.colloidal
    return SurfaceProperties(hamaker=c.hamaker, wavelength=c.wavelength, concentration=c.concentration,
                             zeta_p=c.zeta_particle, zeta_w=c.zeta_wall, valence=c.valence, T=c.T, eps_r=c.eps_r)


def _channel(scene: Scene) -> tuple[float, float, float]:
    """(length, gap, mean speed) of a channel scene; PycolloidError for another geometry."""
    g = scene.geometry
    if g.kind != "channel":
        raise PycolloidError(f"{scene.source}: geometry.kind = {g.kind!r}: the deposition theory needs 'channel'")
    if scene.fluid.inlet_velocity is None:
        raise PycolloidError(f"{scene.source}: fluid.inlet_velocity is not set: the channel has no flow")
    return float(g.lengths[0]), float(g.lengths[1]), float(np.linalg.norm(scene.fluid.inlet_velocity))


def scene_radius(scene: Scene) -> float:
    """Radius [m] of the scene's injected particles (their mean diameter / 2), else of its seeded ones."""
    if scene.injection is not None:
        return 0.5 * float(scene.injection.diameter_mean)
    if len(scene.particles):
        return 0.5 * float(np.mean(scene.particles.diameters))
    raise PycolloidError(f"{scene.source}: no [injection] and no particles: the theory needs their size")


def scene_inlet(scene: Scene) -> ChannelInlet:
    """The scene's injection box and rate as a ChannelInlet (coordinates from the channel's origin)."""
    inj = scene.injection
    if inj is None or inj.rate <= 0.0:
        raise PycolloidError(f"{scene.source}: injection.rate must be > 0 for the deposition theory")
    o = scene.geometry.origin
    return ChannelInlet(x1=inj.box_min[0] - o[0], x2=inj.box_max[0] - o[0], y1=inj.box_min[1] - o[1],
                        y2=inj.box_max[1] - o[1], rate=inj.rate, width=inj.box_max[2] - inj.box_min[2],
                        flux_weighted=inj.flux_weighted)


def scene_n_inf(scene: Scene) -> float:
    """Far-field concentration n_inf [1/m^3] of a scene: its injection rate over the flow rate that carries it."""
    _, gap, speed = _channel(scene)
    return inlet_concentration(scene_inlet(scene), gap, speed)


def wall_potential(scene: Scene, colloidal: bool = True) -> Callable[[FloatArray], FloatArray]:
    """phi(h) = Phi(h)/kT of one wall, Phi(h) = int_h^cut F dh' of the force the solver applies: the
    scene's Van der Waals, double-layer and hydrophobic forces, zero beyond the cutoff (colloidal.cutoff
    diameters), so Phi(h) = V(h) - V(cut) inside it and 0 beyond. The force limit is not applied (it
    clips only the well next to contact, where n is 0 anyway). Zero when colloidal is False or the
    scene has no colloidal forces."""
    ph = scene.physics
    a = scene_radius(scene)
    kT = K_B * scene.colloidal.T
    if not colloidal or not ph.colloidal_on:
        return lambda h: np.zeros_like(np.asarray(h, dtype=float))
    surface = scene_surface(scene)
    constants = dict(scene.colloidal.hydrophobic)
    cut = 2.0 * a * float(scene.colloidal.cutoff)

    def energy(h: FloatArray) -> FloatArray:
        v = np.asarray(colloidal_energy(ph.van_der_waals, ph.double_layer, h, a, surface))
        if ph.hydrophobic != "none":
            v = v + np.asarray(hydrophobic_energy(ph.hydrophobic, h, a, **constants))
        return v

    at_cut = float(energy(np.array(cut)))

    def phi(h: FloatArray) -> FloatArray:
        hh = np.asarray(h, dtype=float)
        inside = hh < cut
        out = np.zeros_like(hh)
        out[inside] = (energy(np.maximum(hh[inside], 1e-15)) - at_cut) / kT
        return out
    return phi


def _normal_transport(scene: Scene, colloidal: bool = True, wall_hydrodynamics: bool | None = None,
                      gravity: bool = True) -> tuple[float, float, Callable[[FloatArray, FloatArray], FloatArray],
                                                     Callable[[FloatArray], FloatArray] | None]:
    """(a, D_inf, potential(h_bottom, h_top), drag_normal(h/a) or None): the normal transport of a channel scene's
    particles as the solver has it: both walls' energy over kT (wall_potential) plus gravity's W y/kT, and
    Brenner's lambda_perp below physics.wall_hydrodynamics_cutoff (None: no wall hydrodynamics)."""
    a = scene_radius(scene)
    T = scene.colloidal.T
    D_inf = stokes_einstein(2.0 * a, nu=scene.fluid.nu, rho=scene.fluid.rho, T=T)
    hydro = scene.physics.wall_hydrodynamics != "none" if wall_hydrodynamics is None else bool(wall_hydrodynamics)
    cutoff = float(scene.physics.wall_hydrodynamics_cutoff)  # the solver's corrections act for h/a < cutoff
    wall = wall_potential(scene, colloidal)
    g_normal = float(scene.fluid.gravity[1]) if gravity else 0.0
    weight_over_kT = -particle_weight(a, scene.particles.rho_p, scene.fluid.rho, g_normal) / (K_B * T)

    def potential(h_b: FloatArray, h_t: FloatArray) -> FloatArray:
        # W > 0 (gravity along -y) raises the energy away from the bottom wall: +W h there, -W h at the top.
        return wall(h_b) + wall(h_t) + weight_over_kT * (h_b + a)

    def drag_normal(r: FloatArray) -> FloatArray:
        return np.where(r < cutoff, wall_drag_normal(r), 1.0)

    return a, D_inf, potential, drag_normal if hydro else None


def wall_capture_probability(scene: Scene, h0: float, times: ArrayLike, *, h_max: float = 2e-5,
                             cells_per_decade: int = 200, steps: int = 2000, sub_cells: int = 8) -> FloatArray:
    """P(t): the probability that a particle (scene_radius) released at rest at gap h0 [m] from the bottom wall of a channel
    scene has reached the sink h = H0 a by each of `times` [s] (docs/deposition_theory.md, Capture from a
    secondary minimum).

    The normal part of the transport of scene_deposition, alone: the time-dependent Smoluchowski equation
    dn/dt = -dJ/dh, J = -(D_inf/lambda_perp)(dn/dh + n dphi/dh), phi the wall energy and gravity's over kT,
    n = 0 at the sink and J = 0 at h_max (far beyond the colloidal cutoff: a particle that gets there in the
    times asked is as good as gone). The flow does not enter: it moves a particle along the wall, never
    towards it. Finite volumes on channel_deposition's grid and exponentially fitted fluxes, BDF2 on `steps`
    geometric time steps from 1e-9 of the last time; P = 1 - the mass left (the sink takes what leaves).
    """
    ts = np.asarray(times, dtype=float)
    t_end = _positive("times", float(np.max(ts)))
    a, D_inf, potential, drag_normal = _normal_transport(scene)
    hs = scene.physics.H0 * a
    if not hs < h0 < h_max:
        raise PycolloidError(f"h0 = {h0!r} m: accepted: between the sink H0 a = {hs:.3g} m and h_max = {h_max:.3g} m")
    h = _sink_grid(hs, h_max, int(cells_per_decade), h_max / 400.0)
    far = 2.0 * (a + h_max) + 2.0 * a * float(scene.colloidal.cutoff)  # the top wall beyond every force's reach
    forward, backward = _face_coefficients(a + h, a, far, D_inf, potential, drag_normal, sub_cells)
    width = np.empty_like(h)
    width[1:-1] = 0.5 * (h[2:] - h[:-2])
    width[-1] = 0.5 * (h[-1] - h[-2])
    m = len(h) - 1  # unknowns: nodes 1 .. N-1 (n = 0 on the sink, no flux through h_max)
    ab = np.zeros((3, m))
    ab[0, 1:] = -backward[1:]
    ab[2, :-1] = -forward[1:]
    diag = backward + np.append(forward[1:], 0.0)
    n = np.zeros(m)
    start = int(np.argmin(np.abs(h[1:] - h0)))
    n[start] = 1.0 / width[1:][start]
    t_nodes = np.concatenate([[0.0], np.geomspace(1e-9 * t_end, t_end, int(steps))])
    captured = np.zeros(len(t_nodes))
    previous = n
    for k in range(1, len(t_nodes)):
        dt = t_nodes[k] - t_nodes[k - 1]
        c0, history = _bdf2(t_nodes, k, n, previous)
        ab[1] = c0 * width[1:] / dt + diag
        previous = n
        n = solve_banded((1, 1), ab, width[1:] / dt * history)
        captured[k] = 1.0 - float(np.sum(width[1:] * n))
    return np.interp(ts, t_nodes, captured)


def scene_deposition(
    scene: Scene,
    x: ArrayLike | None = None,
    *,
    colloidal: bool = True,
    wall_hydrodynamics: bool | None = None,
    gravity: bool = True,
    convection_factor: bool | None = None,
    flux_weighted: bool | None = None,
    cells_per_decade: int = 40,
    steps: int = 400,
    max_spacing: float | None = None,
    sub_cells: int = 8,
) -> ChannelDeposition:
    """Steady deposition flux j(x) on the bottom and top wall of a channel scene (channel_deposition).

    The scene gives the particles (radius = injection.diameter_mean/2, D_inf = kT/(6 pi mu a)), the
    Poiseuille flow of mean speed |fluid.inlet_velocity|, the sinks h = H0 a, the injection (its box,
    rate and flux weighting), the wall potential (wall_potential; colloidal=False drops it) and
    gravity's linear term (W y/kT, W the net weight along the wall normal; gravity=False drops it).
    wall_hydrodynamics None follows physics.wall_hydrodynamics ("Brenner": Brenner's lambda_perp of
    wall_drag_normal, for h/a below physics.wall_hydrodynamics_cutoff as in the solver); True/False
    force it. convection_factor (default: with wall hydrodynamics)
    multiplies the speed by f*/lambda_par, the speed of a sphere in wall shear flow (the solver's
    correction). flux_weighted None follows injection.flux_weighted; True makes the injected stream's
    concentration uniform (n_inf) across its box, the classical inlet condition. x: distances from the
    channel inlet (default 200 points over the wall).
    """
    length, gap, speed = _channel(scene)
    a, D_inf, potential, drag_normal = _normal_transport(scene, colloidal, wall_hydrodynamics, gravity)
    hydro = drag_normal is not None
    factor = hydro if convection_factor is None else bool(convection_factor)
    cutoff = float(scene.physics.wall_hydrodynamics_cutoff)  # the solver's corrections act for h/a < cutoff
    inlet = scene_inlet(scene)
    if flux_weighted is not None:
        inlet = replace(inlet, flux_weighted=bool(flux_weighted))
    xs = np.linspace(length / 200.0, length, 200) if x is None else np.asarray(x, dtype=float)
    return channel_deposition(
        xs, gap=gap, mean_velocity=speed, radius=a, D_inf=D_inf, h_sink=scene.physics.H0 * a,
        inlet=inlet, potential=potential, sub_cells=sub_cells, drag_normal=drag_normal,
        velocity_factor=(lambda r: np.where(r < cutoff, np.asarray(wall_shear_force_factor(r))
                                            / np.asarray(wall_drag_parallel(r)), 1.0)) if factor else None,
        cells_per_decade=cells_per_decade, steps=steps, max_spacing=max_spacing,
    )


# --- unfavourable deposition: the interaction-force boundary layer ---------------------------


def ruckenstein_prieve_rate(
    phi: Callable[[FloatArray], FloatArray],
    *,
    radius: float,
    D_inf: float,
    h_sink: float,
    h_outer: float,
    wall_hydrodynamics: bool = True,
    points: int = 20001,
) -> float:
    """First-order surface rate k_f [m/s] of the interaction-force boundary layer
    (Ruckenstein & Prieve 1973; Spielman & Friedlander 1974):

        k_f = D_inf / int_{h_sink}^{h_outer} [lambda_perp(h) e^{phi(h)} - 1] dh,

    phi the wall potential over kT (no gravity), lambda_perp of wall_drag_normal (1 without wall
    hydrodynamics). lambda_perp - 1 decays like (9/8) a/h, so the integral grows like ln h_outer:
    h_outer is the outer edge of the layer, where convective diffusion takes over (the Leveque
    thickness in ruckenstein_prieve_flux). Trapezoidal rule in ln h on `points` points.
    """
    a = _positive("radius", radius)
    lo, hi = _positive("h_sink", h_sink), _positive("h_outer", h_outer)
    if hi <= lo:
        raise PycolloidError(f"h_outer {h_outer!r} m must exceed h_sink {h_sink!r} m")
    h = np.geomspace(lo, hi, int(points))
    lam = np.asarray(wall_drag_normal(h / a)) if wall_hydrodynamics else np.ones_like(h)
    integrand = (lam * np.exp(np.asarray(phi(h))) - 1.0) * h
    resistance = float(np.trapezoid(integrand, np.log(h)))
    if not resistance > 0.0:
        raise PycolloidError(f"the interaction layer has no resistance ({resistance!r} m): a net attraction "
                             "beyond diffusion's; k_f is infinite (transport-limited deposition)")
    return _positive("D_inf", D_inf) / resistance


def ruckenstein_prieve_flux(
    scene: Scene, x: ArrayLike, *, wall_hydrodynamics: bool | None = None
) -> FloatArray:
    """Deposition flux j(x) [1/(m^2 s)] of Leveque transport in series with the surface rate k_f:
    j = n_inf / (1/k_L(x) + 1/k_f(x)), k_L = j_Leveque/n_inf, k_f by ruckenstein_prieve_rate with the
    layer's outer edge at the Leveque thickness delta(x - x1). x from the channel inlet, downstream of
    the injection's start x1. An infinite k_f (no resistance) gives Leveque's flux."""
    _, gap, speed = _channel(scene)
    a = scene_radius(scene)
    D_inf = K_B * scene.colloidal.T / (6.0 * math.pi * scene.fluid.nu * scene.fluid.rho * a)
    hydro = scene.physics.wall_hydrodynamics != "none" if wall_hydrodynamics is None else bool(wall_hydrodynamics)
    inlet = scene_inlet(scene)
    n_inf = inlet_concentration(inlet, gap, speed)
    shear = poiseuille_wall_shear_rate(speed, gap)
    xs = np.atleast_1d(np.asarray(x, dtype=float))
    s = xs - inlet.x1
    if np.any(s <= 0.0):
        raise PycolloidError(f"x must lie downstream of the injection's start {inlet.x1!r} m, got {xs.min()!r}")
    k_l = np.asarray(leveque_flux_of_inlet(xs, inlet, n_inf, D_inf, shear)) / n_inf
    phi = wall_potential(scene)
    out = np.empty_like(xs)
    for i, (si, kl) in enumerate(zip(s, k_l)):
        delta = float(leveque_thickness(si, D_inf, shear))
        try:
            k_f = ruckenstein_prieve_rate(phi, radius=a, D_inf=D_inf, h_sink=scene.physics.H0 * a,
                                          h_outer=max(delta, 2.0 * scene.physics.H0 * a), wall_hydrodynamics=hydro)
        except PycolloidError:
            k_f = math.inf
        out[i] = n_inf / (1.0 / kl + 1.0 / k_f)
    return out


def with_concentration(scene: Scene, concentration: float) -> Scene:
    """The scene with another electrolyte concentration [mol/L] (zeta potentials kept)."""
    _positive("concentration", concentration)
    return replace(scene, colloidal=replace(scene.colloidal, concentration=float(concentration)))


def middle_mean(x: FloatArray, j: FloatArray, start: float, end: float) -> float:
    """Mean of j over the middle 80 % of start..end (trapezoidal rule on the points inside)."""
    lo, hi = start + 0.1 * (end - start), start + 0.9 * (end - start)
    pick = (x >= lo) & (x <= hi)
    if pick.sum() < 2:
        raise PycolloidError("need at least two points in the middle 80 % of the wall")
    return float(np.trapezoid(j[pick], x[pick]) / (x[pick][-1] - x[pick][0]))


def attachment_efficiency(
    scene: Scene, favourable: Scene, *, x: ArrayLike | None = None, **options: bool | None
) -> dict[str, float]:
    """alpha = j / j_favourable per wall ("bottom", "top"): the continuum fluxes (scene_deposition,
    with `options`) averaged over the middle 80 % of the wall downstream of the injection, scene's
    over favourable's (e.g. the same scene at a barrier-free concentration)."""
    length = _channel(scene)[0]
    x2 = scene_inlet(scene).x2
    xs = np.linspace(x2 + 0.05 * (length - x2), length, 60) if x is None else np.asarray(x, dtype=float)
    r = scene_deposition(scene, xs, **options)  # type: ignore[arg-type]
    f = scene_deposition(favourable, xs, **options)  # type: ignore[arg-type]
    lo, hi = float(xs.min()), float(xs.max())
    return {wall: middle_mean(xs, getattr(r, wall), lo, hi) / middle_mean(xs, getattr(f, wall), lo, hi)
            for wall in ("bottom", "top")}


@dataclass(frozen=True)
class BarrierRow:
    """The wall energy's barrier at one concentration (None entries: the energy has no maximum)."""

    concentration: float  #: [mol/L]
    barrier_kT: float | None  #: height of the outermost maximum over kT (negative: below zero)
    position: float | None  #: its gap h [m]
    debye_length: float  #: [m]


def barrier_table(scene: Scene, concentrations: ArrayLike) -> list[BarrierRow]:
    """Energy barrier (kT) and its position at each concentration, with the scene's particles and
    surfaces (energy_barrier of its Van der Waals and double-layer models; zeta potentials kept)."""
    from pycolloid.physics.equilibrium import energy_barrier

    ph = scene.physics
    a = scene_radius(scene)
    kT = K_B * scene.colloidal.T
    rows = []
    for c in np.atleast_1d(np.asarray(concentrations, dtype=float)):
        s = replace(scene_surface(scene), concentration=float(c))
        b = energy_barrier(ph.van_der_waals, ph.double_layer, a, s)
        rows.append(BarrierRow(float(c), None if b is None else b[0] / kT, None if b is None else b[1], 1.0 / s.kappa))
    return rows


# --- the supply layer: which injected particles can reach a wall ----------------------------


def _wall_totals(scene: Scene, inlet: ChannelInlet, x: FloatArray, options: dict[str, bool | None]) -> FloatArray:
    """Deposition rate per width [1/(m s)] onto (bottom, top) over x, for `inlet` in place of the scene's."""
    inj, o = scene.injection, scene.geometry.origin
    assert inj is not None  # scene_inlet has checked it
    box_min = (inlet.x1 + o[0], inlet.y1 + o[1], inj.box_min[2])
    box_max = (inlet.x2 + o[0], inlet.y2 + o[1], inj.box_max[2])
    s = replace(scene, injection=replace(inj, box_min=box_min, box_max=box_max, rate=inlet.rate))
    r = scene_deposition(s, x, **options)  # type: ignore[arg-type]
    return np.array([np.trapezoid(r.bottom, x), np.trapezoid(r.top, x)])


def supply_layer_share(scene: Scene, thickness: float, **options: bool | None) -> dict[str, float]:
    """Share of each wall's deposition (over the whole wall) that comes from particles injected with
    their centre farther than `thickness` [m] from both walls, by scene_deposition (with `options`).

    The problem is linear in the injection: the particles of the middle part of the box, injected at
    their own share of the rate (flux-weighted or by volume, as the injection), deposit that share.
    A supply layer of this thickness at each wall then misses this share of the deposition.
    """
    length, gap, speed = _channel(scene)
    inlet = scene_inlet(scene)
    if flux := options.get("flux_weighted"):
        inlet = replace(inlet, flux_weighted=bool(flux))
    t = _positive("thickness", thickness)
    y1, y2 = max(inlet.y1, t), min(inlet.y2, gap - t)
    if y2 <= y1:
        return {"bottom": 0.0, "top": 0.0}
    if inlet.flux_weighted:
        fraction = _inlet_stream(replace(inlet, y1=y1, y2=y2), gap, speed) / _inlet_stream(inlet, gap, speed)
    else:
        fraction = (y2 - y1) / (inlet.y2 - inlet.y1)
    middle = replace(inlet, y1=y1, y2=y2, rate=inlet.rate * fraction)
    x = np.linspace(inlet.x1, length, 2001)[1:]
    total = _wall_totals(scene, inlet, x, options)
    part = _wall_totals(scene, middle, x, options)
    return {"bottom": float(part[0] / total[0]), "top": float(part[1] / total[1])}


def supply_layer_thickness(scene: Scene, share: float = 1e-3, **options: bool | None) -> float:
    """The thinnest near-wall layer [m] (centre distance from each wall) whose particles make all but
    `share` of each wall's deposition: supply_layer_share = share for the wall that needs the most."""
    target = _positive("share", share)
    if target >= 1.0:
        raise PycolloidError(f"share must be below 1, got {share!r}")
    gap = _channel(scene)[1]
    a = scene_radius(scene)

    def excess(t: float) -> float:
        s = supply_layer_share(scene, t, **options)
        worst = max(s.values())
        return math.log(max(worst, 1e-300)) - math.log(target)

    lo, hi = 2.0 * a, 0.5 * gap
    if excess(lo) <= 0.0:
        return lo
    return float(brentq(excess, lo, hi, rtol=1e-3, xtol=1e-9))
