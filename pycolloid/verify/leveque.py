"""Brownian deposition in a channel against the Lévêque solution.

Brownian particles (physics.md, Brownian motion) in a fully developed plane Poiseuille flow,
captured where their surface touches the bottom wall (adsorption, physics.md, Adsorption and surface coverage,
at contact: DLVO, gravity and wall hydrodynamics off).  Far upstream the
concentration is n∞; the flux to the wall along it is Lévêque's (1928)

    j(x) = 0.5384 n∞ D^(2/3) γ^(1/3) x^(−1/3),

γ the wall shear rate, D the Stokes–Einstein diffusivity
(:func:`pycolloid.physics.leveque_flux`).  Acceptance: the
measured flux within 10 % of it over the middle 80 % of the wall.

The shipped scene ``cases/leveque`` (its comments give the numbers):

- d = 0.1 µm (D = 4.85e-12 m²/s at 298.15 K, ν = 0.9e-6): a/δ < 0.01, so
  the finite size barely matters;
- a frozen Poiseuille flow (``fluid.profile = "poiseuille"``,
  ``fluid.frozen = true``: written once, never solved), γ = 6 U/G = 10 1/s in
  a gap G = 0.3 mm;
- the absorbing wall x = 0 .. L = 1 mm downstream of the injection plane
  (an entry of 0.1 mm upstream sees no particle); Pe_x = γx²/D >= 2e4 at
  x = 0.1 L and δ(0.9 L) = 0.053 G: the validity criteria of
  :func:`pycolloid.physics.leveque_peclet` (Pe_x >= 1e3, δ <= 0.1 G) with
  margin;
- particles enter on the plane x = 0 with the flux a uniform concentration
  carries (``injection.flux_weighted = true``: density proportional to the
  fluid speed), in a near-wall layer a <= y <= 33 µm = 2 δ(L).  n∞ is the
  concentration in that layer; the particles above it cannot reach the wall
  within L (the continuum solution below puts their share of the flux
  below 0.05 %);
- dt = 5 ms: Brownian kicks sqrt(2 D dt) = 0.22 µm = 0.029 δ(0.1 L).  The
  overdamped kick is exact for any dt (physics.md, Brownian motion); what dt costs is the chance
  of a wall contact within a step that both ends miss (the Brownian-bridge
  bias of an absorbing wall, of order -0.6 sqrt(2 D dt)/δ(x): a few % near
  x = 0, about -1 % at 0.1 L, less downstream; the full run measures -2.8 %
  against the continuum solution on the first 0.1 L, -0.5 % on average over
  the middle 80 %).

The flux is measured from the particles adsorbed on the bottom wall between
the write at t0 and the last write (adsorbed particles stay where they
stopped: a set difference of positions), in 10 bins along the wall.  t0 is
the first write after 3.5 L/(γ δ(L)) (21.4 s): a transient continuum
solution puts the flux at x = L within 0.1 % of steady by then (the flux at
x is steady within 1 % after 3 x/(γ δ(x))).  Each bin's count is Poisson:
its relative standard error is 1/sqrt(count).

Besides Lévêque's flux, each bin is compared with the continuum solution of
the simulated set-up (:func:`continuum_deposited`: u(y) ∂n/∂x = D ∂²n/∂y²
with the Poiseuille profile, absorbing at the particle's contact y = a, n∞
only in the injected layer): it differs from Lévêque by <= 0.8 % (profile
curvature, particle size, finite layer), so what remains is counting
statistics and the time step.

The quick variant is the full one with a tenth of the particles (same
times); its per-bin tolerance is the larger of 10 % and three standard
errors of the bin's count.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure as MplFigure

from pycolloid import models, physics
from pycolloid.results import load_case
from pycolloid.supply import poiseuille_flux_below
from pycolloid.verify.common import (
    CaseJob,
    ExperimentResult,
    Figure,
    Say,
    Table,
    _quiet,
    case_root,
    fmt,
    run_cases,
    scene_data,
)
from pycolloid.verify.microchannel import channel_checks

NAME = "leveque"
TITLE = "Deposition against the Lévêque solution"
SPEC = "physics.md, Verification: Leveque deposition"

CASE = "leveque"
BINS = 10  # along the absorbing wall 0 .. L
MIDDLE = (0.1, 0.9)  # the compared part, fractions of L
TOLERANCE = 0.10  # relative, each bin of the middle 80 %
SIGMAS = 3.0  # quick variant: a bin may also be off by this many standard errors of its count
TOTAL_TOLERANCE = 0.03  # captures over the whole middle 80 % (quick: or SIGMAS standard errors)
QUICK_RATE = 0.1  # quick variant: this fraction of the scene's injection rate
STEADY = 3.5  # t0 >= STEADY L / (gamma delta(L)): the transient is over at x = L (0.1 %)
# Validity of the boundary-layer solution (physics.leveque_peclet) and of the set-up
PECLET_MIN = 1e3  # Pe_x at 0.1 L
DELTA_GAP_MAX = 0.1  # delta(0.9 L) / G
KICK_DELTA_MAX = 0.05  # sqrt(2 D dt) / delta(0.1 L)
RADIUS_DELTA_MAX = 0.02  # a / delta(0.1 L)
LAYER_MIN = 2.0  # injected layer top / delta(L)


# --------------------------------------------------------------------------
# The design, from the scene
# --------------------------------------------------------------------------


def layer_flow(y0: float, y1: float, gap: float, mean_velocity: float) -> float:
    """∫ u dy over y0 .. y1 [m²/s] of the Poiseuille profile: the flow rate per unit width of a layer."""
    return mean_velocity * gap * (poiseuille_flux_below(y1, gap) - poiseuille_flux_below(y0, gap))


@dataclass(frozen=True)
class Design:
    """The numbers of the benchmark, from the scene (SI units)."""

    diameter: float
    T: float
    nu: float
    rho: float
    mean_velocity: float  #: U, the mean of the Poiseuille profile
    gap: float  #: G
    width: float  #: W, along z (cyclic)
    entry: float  #: wall upstream of the injection plane
    length: float  #: L: absorbing wall downstream of the injection plane (x = 0 .. L)
    x_injection: float  #: the injection plane (x = 0)
    layer: tuple[float, float]  #: injected centres a .. H
    rate: float  #: particles per second
    dt: float
    end_time: float
    write_interval: float
    H0: float

    @property
    def radius(self) -> float:
        return self.diameter / 2

    @property
    def D(self) -> float:
        return physics.stokes_einstein(self.diameter, nu=self.nu, rho=self.rho, T=self.T)

    @property
    def shear(self) -> float:
        return physics.poiseuille_wall_shear_rate(self.mean_velocity, self.gap)

    @property
    def n_inf(self) -> float:
        """Concentration [1/m³] of the injected layer: rate / (W ∫ u dy over the layer)."""
        return self.rate / (self.width * layer_flow(*self.layer, self.gap, self.mean_velocity))

    @property
    def kick(self) -> float:
        """sqrt(2 D dt) [m], the Brownian displacement per step and axis."""
        return math.sqrt(2 * self.D * self.dt)

    def delta(self, x: float) -> float:
        return float(physics.leveque_thickness(x, self.D, self.shear))

    def peclet(self, x: float) -> float:
        return float(physics.leveque_peclet(x, self.D, self.shear))

    @property
    def t0(self) -> float:
        """Start of the counting window: the first write at or after STEADY L/(γ δ(L))."""
        need = STEADY * self.length / (self.shear * self.delta(self.length))
        k = math.ceil(need / self.write_interval - 1e-9)
        return k * self.write_interval

    @property
    def window_middle(self) -> float:
        """A write time halving the window (for the steady-state check)."""
        k = round((self.t0 + self.end_time) / 2 / self.write_interval)
        return k * self.write_interval

    def edges(self, bins: int = BINS) -> np.ndarray:
        return self.x_injection + np.linspace(0.0, self.length, bins + 1)

    def expected_captures(self, t: float) -> float:
        """Lévêque captures on 0 .. L over a time t: W t ∫ j dx."""
        return float(self.width * t * leveque_deposited(self.length, self.n_inf, self.D, self.shear))


def design(scene: dict[str, Any]) -> Design:
    g, inj, run = scene["geometry"], scene["injection"], scene["run"]
    origin = [float(v) for v in g.get("origin", (0.0, 0.0, 0.0))]
    lengths = [float(v) for v in g["lengths"]]
    x_inj = float(inj["box_min"][0])
    T = float(scene.get("colloidal", {}).get("T", physics.T_DEFAULT))
    return Design(
        diameter=float(inj["diameter_mean"]), T=T, nu=float(scene["fluid"]["nu"]), rho=float(scene["fluid"]["rho"]),
        mean_velocity=float(scene["fluid"]["inlet_velocity"]), gap=lengths[1], width=lengths[2],
        entry=x_inj - origin[0], length=origin[0] + lengths[0] - x_inj, x_injection=x_inj,
        layer=(float(inj["box_min"][1]), float(inj["box_max"][1])), rate=float(inj["rate"]),
        dt=float(run["dt"]), end_time=float(run["end_time"]), write_interval=float(run["write_interval"]),
        H0=float(scene["physics"].get("H0", models.default("physics", "H0"))),
    )


# --------------------------------------------------------------------------
# Theory: Lévêque, and the continuum solution of the simulated set-up
# --------------------------------------------------------------------------


def leveque_deposited(x: Any, n_inf: float, D: float, shear: float) -> np.ndarray:
    """∫_0^x j dx' = 1.5 · 0.5384 n∞ D^(2/3) γ^(1/3) x^(2/3) [1/(m s)]: captures per unit width and time up to x."""
    xx = np.maximum(np.asarray(x, dtype=float), 0.0)
    return 1.5 * physics.LEVEQUE_CONSTANT * n_inf * D ** (2 / 3) * shear ** (1 / 3) * xx ** (2 / 3)


def bin_flux(deposited: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Mean flux per bin from the cumulative deposit at the bin edges."""
    return np.diff(np.asarray(deposited, dtype=float)) / np.diff(np.asarray(edges, dtype=float))


def continuum_deposited(x: Any, *, D: float, gap: float, mean_velocity: float, radius: float, layer_top: float,
                        n_inf: float = 1.0, dy: float | None = None, steps: int = 2000) -> np.ndarray:
    """∫_0^x j dx' of the steady convection-diffusion problem the simulation models [1/(m s)].

    u(y) ∂n/∂x = D ∂²n/∂y² (no streamwise diffusion) with the Poiseuille
    profile u(y), n = 0 where a particle touches the wall (y = radius),
    zero flux far from it, and at x = 0 n = n∞ for radius < y <= layer_top,
    0 above.  Crank–Nicolson marching in x (four half-steps of backward
    Euler first: the step at the wall) on geometric steps, second order on
    a uniform y grid (dy: default δ(x_min)/75 with x_min the smallest x
    given); the deposit is the flow deficit ∫ u (n(0, y) − n(x, y)) dy, so
    the bins of :func:`bin_flux` need no derivative.  With u = γ y, a = 0
    and an unbounded layer it is Lévêque's 1.5 · 0.5384 n∞ D^(2/3) γ^(1/3)
    x^(2/3) (to 1e-4 at 2000 steps).
    """
    from scipy.linalg import solve_banded

    xs = np.asarray(x, dtype=float)
    flat = np.unique(xs[xs > 0])
    if not len(flat):
        return np.zeros_like(xs)
    shear = physics.poiseuille_wall_shear_rate(mean_velocity, gap)
    thickness_max = float(physics.leveque_thickness(flat[-1], D, shear))
    if dy is None:
        dy = float(physics.leveque_thickness(flat[0], D, shear)) / 75
    # The zero-flux top: beyond the layer's spreading (a layer reaching beyond 20 δ(x_max) is unbounded)
    top = min(gap - radius, layer_top + 5 * thickness_max, radius + 20 * thickness_max)
    y = radius + dy * np.arange(int(math.ceil((top - radius) / dy)) + 1)
    u = physics.poiseuille_profile(y, gap, mean_velocity)
    n_start = np.where(y <= layer_top * (1 + 1e-12), n_inf, 0.0)
    n_start[0] = 0.0
    grid = np.unique(np.concatenate([np.geomspace(flat[0] * 1e-6, flat[-1], steps), flat]))
    r = D / dy**2
    m = len(y) - 1  # unknowns y[1:]; y[0] absorbing, zero flux (a ghost node) at the top

    def laplacian(v: np.ndarray) -> np.ndarray:
        full = np.concatenate([[0.0], v])
        out = np.empty(m)
        out[:-1] = r * (full[:-2] - 2 * full[1:-1] + full[2:])
        out[-1] = 2 * r * (full[-2] - full[-1])
        return out

    def step(v: np.ndarray, dx: float, theta: float) -> np.ndarray:
        ab = np.zeros((3, m))
        ab[1] = u[1:] / dx + 2 * theta * r
        ab[0, 1:] = -theta * r
        ab[2, :-1] = -theta * r
        ab[2, -2] = -2 * theta * r
        return solve_banded((1, 1), ab, u[1:] / dx * v + (1 - theta) * laplacian(v))

    def deficit(v: np.ndarray) -> float:
        return float(np.trapezoid(u * (n_start - np.concatenate([[0.0], v])), y))

    v = n_start[1:].copy()
    found: dict[float, float] = {}
    wanted = set(flat.tolist())
    previous = 0.0
    for k, xk in enumerate(grid):
        dx = xk - previous
        if k < 2:
            v = step(step(v, dx / 2, 1.0), dx / 2, 1.0)
        else:
            v = step(v, dx, 0.5)
        previous = xk
        if xk in wanted:
            found[xk] = deficit(v)
    return np.array([found[v_] if v_ > 0 else 0.0 for v_ in xs.ravel()]).reshape(xs.shape)


# --------------------------------------------------------------------------
# Measuring
# --------------------------------------------------------------------------


def new_capture_mask(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """Which rows of ``after`` (adsorbed positions, N x 3) are not in ``before`` (adsorbed particles do not move)."""
    before = np.ascontiguousarray(before, dtype=float).reshape(-1, 3)
    after = np.ascontiguousarray(after, dtype=float).reshape(-1, 3)
    seen = {row.tobytes() for row in before}
    return np.fromiter((row.tobytes() not in seen for row in after), dtype=bool, count=len(after))


def new_captures(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """Rows of ``after`` (adsorbed positions, N x 3) that are not in ``before``."""
    after = np.ascontiguousarray(after, dtype=float).reshape(-1, 3)
    return after[new_capture_mask(before, after)]


def poisson_error(counts: Any) -> np.ndarray:
    """Relative standard error 1/sqrt(n) of a Poisson count (inf for 0)."""
    c = np.asarray(counts, dtype=float)
    with np.errstate(divide="ignore"):
        return np.where(c > 0, 1 / np.sqrt(np.maximum(c, 1)), np.inf)


def bin_tolerance(counts: Any, full: bool) -> np.ndarray:
    """Per-bin tolerance: 10 % (full); the larger of 10 % and SIGMAS standard errors of the count (quick)."""
    tol = np.full(np.shape(counts), TOLERANCE)
    return tol if full else np.maximum(tol, SIGMAS * poisson_error(counts))


def _bottom_adsorbed(p: Any, gap: float) -> np.ndarray:
    on = p.adsorbed & (p.positions[:, 1] < gap / 2) if len(p) else np.zeros(0, dtype=bool)
    return p.positions[on] if len(p) else np.zeros((0, 3))


# --------------------------------------------------------------------------
# The experiment
# --------------------------------------------------------------------------


def jobs(out_dir: Path, full: bool) -> list[CaseJob]:
    data = scene_data(CASE)
    over = {} if full else {"injection.rate": float(data["injection"]["rate"]) * QUICK_RATE}
    return [CaseJob(CASE, scene_data(CASE, over), case_root(out_dir, NAME, full) / CASE)]


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    (job,) = jobs(out_dir, full)
    des = design(job.scene)
    if not full:
        result.notes.append(
            f"Quick variant: {QUICK_RATE:g} of the scene's injection rate ({des.rate:g} particles/s), same times; "
            f"a bin of the middle 80 % may be off by the larger of {TOLERANCE:.0%} and {SIGMAS:g} standard errors "
            "of its count (its Poisson noise alone). The full variant requires 10 % in every bin.")
    _design_checks(result, des)
    r = run_cases([job], workers, say, resume)[job.name]
    summary = channel_checks(result, "leveque", job, r)
    table = _design_table(des)
    if summary is None:
        result.tables.append(table)
        result.wall_time = time.perf_counter() - started
        return result

    res = load_case(job.case_dir)
    t0, tm, t1 = des.t0, des.window_middle, float(res[-1].time)
    if not t0 < tm < t1 or any(abs(res.times - t).min() > 1e-9 * t for t in (t0, tm)):
        result.check("writes at t0, mid-window and after it", False, f"last write {t1:g} s",
                     f"writes at {t0:g} s and {tm:g} s and a later one")
        result.tables.append(table)
        result.wall_time = time.perf_counter() - started
        return result
    frames = {p.time: p for p in (res.at(t) for t in (t0, tm, t1))}
    first, middle, last = (_bottom_adsorbed(frames[t], des.gap) for t in (t0, tm, t1))
    caught = new_captures(first, last)
    x = caught[:, 0] - des.x_injection
    window = t1 - t0
    edges = des.edges() - des.x_injection
    counts = np.histogram(x, bins=edges)[0]
    area_time = np.diff(edges) * des.width * window
    flux = counts / area_time
    lev = bin_flux(leveque_deposited(edges, des.n_inf, des.D, des.shear), edges)
    cont = bin_flux(continuum_deposited(edges, D=des.D, gap=des.gap, mean_velocity=des.mean_velocity,
                                        radius=des.radius, layer_top=des.layer[1], n_inf=des.n_inf), edges)
    err = flux / lev - 1
    err_cont = flux / cont - 1
    sigma = poisson_error(counts)
    tol = bin_tolerance(counts, full)
    lo, hi = (int(round(f * BINS)) for f in MIDDLE)
    mid = slice(lo, hi)

    table.rows.append(["captures counted", f"{len(x)} in {fmt(t0, 3)}–{fmt(t1, 3)} s "
                       f"(Lévêque: {des.expected_captures(window):.0f}); {int(np.sum(x < 0))} upstream of x = 0"])
    result.tables.append(table)

    rows = []
    for i in range(BINS):
        in_mid = lo <= i < hi
        rows.append([f"{edges[i] * 1e3:.2f}–{edges[i + 1] * 1e3:.2f}", "yes" if in_mid else "no", int(counts[i]),
                     fmt(flux[i], 4), fmt(lev[i], 4), fmt(cont[i], 4), f"{err[i]:+.2%}", f"{sigma[i]:.1%}",
                     f"{err_cont[i]:+.2%}", f"{tol[i]:.1%}" if in_mid else "—"])
    result.tables.append(Table(
        "Deposition flux per bin against the Lévêque solution",
        ["x [mm]", "middle 80 %", "captures", "flux [1/(m² s)]", "Lévêque", "continuum (set-up)",
         "error vs Lévêque", "std. error (Poisson)", "error vs continuum", "tolerance"],
        rows,
        f"Flux = captures / (bin length × W × window), W = {des.width * 1e6:g} µm, window {fmt(t0, 3)}–{fmt(t1, 3)} s. "
        "Lévêque: the bin average of j(x) = 0.5384 n∞ D^(2/3) γ^(1/3) x^(−1/3). Continuum: the bin average of the "
        "steady convection-diffusion solution of the simulated set-up (Poiseuille profile, absorbing at y = a, "
        "n∞ only in the injected layer). Std. error: 1/sqrt(captures).",
    ))

    for i in range(lo, hi):
        label = f"{edges[i] * 1e3:.1f}–{edges[i + 1] * 1e3:.1f} mm"
        how = (f"<= {TOLERANCE:.0%}" if full else
               f"<= max({TOLERANCE:.0%}, {SIGMAS:g}/sqrt(captures) = {SIGMAS * sigma[i]:.1%}) = {tol[i]:.1%}")
        result.check(f"flux {label} within tolerance of Lévêque", abs(err[i]) <= tol[i], f"{err[i]:+.2%}",
                     how + " relative", f"{counts[i]} captures, standard error {sigma[i]:.1%}")
    n_mid = int(counts[mid].sum())
    total_lev = float(np.sum(lev[mid] * area_time[mid]))
    err_total = n_mid / total_lev - 1 if total_lev > 0 else math.inf
    sigma_total = float(poisson_error(n_mid))
    tol_total = TOTAL_TOLERANCE if full else max(TOTAL_TOLERANCE, SIGMAS * sigma_total)
    result.check("captures over the whole middle 80 % against Lévêque", abs(err_total) <= tol_total,
                 f"{err_total:+.2%}", f"<= {tol_total:.1%} relative" + ("" if full else
                                                                         f" (max({TOTAL_TOLERANCE:.0%}, {SIGMAS:g} σ))"),
                 f"{n_mid} captures (Lévêque {total_lev:.0f}), standard error {sigma_total:.1%}; the continuum "
                 f"solution of the set-up is {float(np.sum(cont[mid] * area_time[mid])) / total_lev - 1:+.2%} from "
                 "Lévêque")
    result.notes.append(
        f"{len(x)} captures on the wall in the window ({n_mid} on the middle 80 %); counting (Poisson) error per bin "
        f"of the middle 80 %: {np.min(sigma[mid]):.1%}–{np.max(sigma[mid]):.1%}; measured flux within "
        f"{np.max(np.abs(err[mid])):.1%} of Lévêque in every bin of the middle 80 %.")

    # Steady state: the two halves of the window catch the same number on the middle 80 %
    halves = [new_captures(first, middle), new_captures(middle, last)]
    n_half = [int(np.count_nonzero((h[:, 0] - des.x_injection >= edges[lo]) & (h[:, 0] - des.x_injection < edges[hi])))
              for h in halves]
    spans = (tm - t0, t1 - tm)
    rates = [n / s for n, s in zip(n_half, spans)]
    z = abs(rates[0] - rates[1]) / math.sqrt(n_half[0] / spans[0] ** 2 + n_half[1] / spans[1] ** 2) if all(
        n_half) else math.inf
    result.check("steady state: capture rates of the two halves of the window agree", z <= SIGMAS,
                 f"{rates[0]:.1f} and {rates[1]:.1f} 1/s ({z:.2f} σ)", f"within {SIGMAS:g} standard errors",
                 f"middle 80 %: {n_half[0]} captures in {fmt(t0, 3)}–{fmt(tm, 3)} s, {n_half[1]} in "
                 f"{fmt(tm, 3)}–{fmt(t1, 3)} s")

    result.data.update({
        "design": {k: getattr(des, k) for k in ("diameter", "D", "shear", "gap", "length", "entry", "width", "dt",
                                                "kick", "rate", "n_inf", "t0", "end_time", "mean_velocity")},
        "layer": list(des.layer), "edges": edges, "counts": counts, "flux": flux, "leveque": lev, "continuum": cont,
        "relative_error": err, "relative_error_continuum": err_cont, "standard_error": sigma, "tolerance": tol,
        "middle_total": {"captures": n_mid, "leveque": total_lev, "relative_error": err_total},
        "halves": {"captures": n_half, "rates": rates, "z": z}, "upstream": int(np.sum(x < 0)),
        "run": {k: summary[k] for k in ("injected", "exited", "adsorbed", "max_in_domain", "particle_steps",
                                        "wall_time")},
    })
    result.tables.append(Table(
        "Particles", ["injected", "exited", "adsorbed (both walls)", "most in the domain", "particle steps",
                      "solver wall time [s]"],
        [[summary["injected"], summary["exited"], summary["adsorbed"], summary["max_in_domain"],
          f"{summary['particle_steps']:.3g}", fmt(summary["wall_time"], 4)]]))
    result.figures.append(Figure(
        _plot(des, edges, counts, flux, lev, cont, err, sigma, tol, (lo, hi), out_dir / "figures" / "leveque.png"),
        "Deposition flux along the wall: measured per bin (±1 standard error of the count) against Lévêque's "
        "j(x) (line: the curve; steps: its bin averages) and the continuum solution of the set-up; below, the "
        "relative error with the tolerance of the middle 80 % (shaded)."))
    result.wall_time = time.perf_counter() - started
    return result


def _design_checks(result: ExperimentResult, des: Design) -> None:
    L = des.length
    pe = des.peclet(0.1 * L)
    result.check("boundary layer: Pe_x = γx²/D at x = 0.1 L", pe >= PECLET_MIN, f"{pe:.3g}", f">= {PECLET_MIN:g}",
                 "physics.leveque_peclet: streamwise diffusion O(Pe^(-2/3)) negligible")
    ratio = des.delta(0.9 * L) / des.gap
    result.check("boundary layer thin against the gap: δ(0.9 L)/G", ratio <= DELTA_GAP_MAX, f"{ratio:.3g}",
                 f"<= {DELTA_GAP_MAX:g}", "the parabolic profile is linear across the layer")
    kick = des.kick / des.delta(0.1 * L)
    result.check("Brownian step resolves the layer: sqrt(2 D dt)/δ(0.1 L)", kick <= KICK_DELTA_MAX, f"{kick:.3g}",
                 f"<= {KICK_DELTA_MAX:g}")
    size = des.radius / des.delta(0.1 * L)
    result.check("point-particle limit: a/δ(0.1 L)", size <= RADIUS_DELTA_MAX, f"{size:.3g}", f"<= {RADIUS_DELTA_MAX:g}")
    layer = des.layer[1] / des.delta(L)
    result.check("injected layer covers the boundary layer: H/δ(L)", layer >= LAYER_MIN, f"{layer:.3g}",
                 f">= {LAYER_MIN:g}", "particles above it do not reach the wall within L")


def _design_table(des: Design) -> Table:
    L = des.length
    rows = [
        ["particle diameter d", f"{des.diameter * 1e6:g} µm (a = {des.radius * 1e9:g} nm)"],
        ["diffusivity D = k_B T/(3πμd)", f"{des.D:.4g} m²/s (T = {des.T:g} K, ν = {des.nu:g} m²/s)"],
        ["wall shear rate γ = 6U/G", f"{des.shear:.4g} 1/s (mean velocity U = {des.mean_velocity * 1e3:.4g} mm/s, "
                                     "frozen Poiseuille profile)"],
        ["gap G, width W (cyclic)", f"{des.gap * 1e3:g} mm, {des.width * 1e6:g} µm"],
        ["absorbing wall L (from the injection plane)", f"{L * 1e3:g} mm (+ {des.entry * 1e3:g} mm upstream)"],
        ["Pe_x = γx²/D at 0.1 L, 0.9 L", f"{des.peclet(0.1 * L):.3g}, {des.peclet(0.9 * L):.3g}"],
        ["δ(x) = (9Dx/γ)^(1/3) at 0.1 L, 0.9 L, L",
         f"{des.delta(0.1 * L) * 1e6:.3g}, {des.delta(0.9 * L) * 1e6:.3g}, {des.delta(L) * 1e6:.3g} µm"],
        ["δ(0.9 L)/G", f"{des.delta(0.9 * L) / des.gap:.3g}"],
        ["a/δ at 0.1 L, 0.9 L", f"{des.radius / des.delta(0.1 * L):.3g}, {des.radius / des.delta(0.9 * L):.3g}"],
        ["time step dt", f"{des.dt:g} s"],
        ["sqrt(2 D dt) / δ at 0.1 L, 0.9 L",
         f"{des.kick * 1e6:.3g} µm / δ = {des.kick / des.delta(0.1 * L):.3g}, {des.kick / des.delta(0.9 * L):.3g}"],
        ["injected layer (flux-weighted, plane x = 0)", f"y = {des.layer[0] * 1e6:.3g} .. {des.layer[1] * 1e6:.3g} µm "
                                                        f"= {des.layer[1] / des.delta(L):.3g} δ(L)"],
        ["injection rate, n∞", f"{des.rate:g} 1/s, {des.n_inf:.4g} 1/m³"],
        ["counting window", f"{des.t0:g} s (>= {STEADY:g} L/(γ δ(L)) = "
                            f"{STEADY * L / (des.shear * des.delta(L)):.3g} s) to {des.end_time:g} s"],
        ["adsorption", f"at contact: h/a <= H0 = {des.H0:g}; DLVO, gravity, wall hydrodynamics off"],
    ]
    return Table("Design", ["quantity", "value"], rows,
                 "Validity (physics.leveque_peclet): Pe_x >= 1e3 at 0.1 L, δ(0.9 L) <= 0.1 G.")


def _plot(des: Design, edges: np.ndarray, counts: np.ndarray, flux: np.ndarray, lev: np.ndarray, cont: np.ndarray,
          err: np.ndarray, sigma: np.ndarray, tol: np.ndarray, middle: tuple[int, int], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(7.5, 6.5))
    ax, bx = fig.add_subplot(2, 1, 1), fig.add_subplot(2, 1, 2)
    mm = edges * 1e3
    centres = 0.5 * (mm[1:] + mm[:-1])
    half = 0.5 * np.diff(mm)
    xs = np.linspace(mm[0] + 1e-3 * (mm[-1] - mm[0]), mm[-1], 400)
    ax.plot(xs, physics.leveque_flux(xs * 1e-3, des.n_inf, des.D, des.shear), color="k", lw=1,
            label="Lévêque j(x)")
    ax.stairs(lev, mm, baseline=None, color="k", lw=0.8, ls=":", label="Lévêque, bin average")
    ax.stairs(cont, mm, baseline=None, color="tab:green", lw=0.8, ls="--", label="continuum solution of the set-up")
    ax.errorbar(centres, flux, xerr=half, yerr=flux * np.where(np.isfinite(sigma), sigma, 0), fmt="o", ms=4,
                color="tab:blue", lw=1, capsize=2, label="measured (±1 std. error)")
    lo, hi = middle
    for a in (ax, bx):
        a.axvspan(mm[lo], mm[hi], color="0.93", zorder=0)
        a.grid(alpha=0.3)
    ax.set_ylim(0, 1.15 * float(np.nanmax(np.concatenate([lev, flux]))))
    ax.set_ylabel("deposition flux [1/(m² s)]")
    ax.legend(fontsize=8)
    ax.set_title(f"Lévêque benchmark: d = {des.diameter * 1e6:g} µm, γ = {des.shear:g} 1/s, "
                 f"{int(counts.sum())} captures", fontsize=9)
    bx.errorbar(centres, 100 * err, xerr=half, yerr=100 * np.where(np.isfinite(sigma), sigma, 0), fmt="o", ms=4,
                color="tab:blue", lw=1, capsize=2, label="measured / Lévêque − 1")
    bx.stairs(100 * (cont / lev - 1), mm, baseline=None, color="tab:green", lw=0.8, ls="--", label="continuum / Lévêque − 1")
    t = np.concatenate([tol[lo:hi], tol[hi - 1:hi]])
    bx.step(mm[lo:hi + 1], 100 * t, where="post", color="tab:red", lw=0.8, label="tolerance")
    bx.step(mm[lo:hi + 1], -100 * t, where="post", color="tab:red", lw=0.8)
    bx.axhline(0, color="k", lw=0.6)
    bx.set_xlabel("x along the wall from the injection plane [mm]")
    bx.set_ylabel("relative error [%]")
    bx.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
