"""Unfavourable deposition: the attachment efficiency α against ionic strength, simulated and from theory.

As the NaCl concentration falls at fixed zeta potentials, the DLVO energy
between a particle and a wall grows a barrier and the deposition flux falls
by orders of magnitude.  The attachment efficiency is the flux relative to
the favourable (barrier-free) one, α = j / j(0.1 M).  The sweep is
``studies/attachment.toml`` on ``cases/attachment`` (the deposition scene's
0.5 µm particles, Gregory + LSA at −14/−18 mV, mean speed 0.02 m/s in a
0.3 mm × 10 mm channel, gravity; Brownian motion and Brenner's wall
hydrodynamics on).

What is measured, per concentration and wall: the captures on the middle
80 % of the wall downstream of the injection plane between the write at t0
and the last write (adsorbed particles stay where they stopped: a set
difference of positions, :func:`pycolloid.verify.leveque.new_captures`),
divided by the area and the window: the mean flux.  Its count is Poisson,
so its relative standard error is 1/sqrt(N); α's is sqrt(1/N + 1/N_fav).
With importance splitting (below) the count is weighted and its error is
clustered by ancestor (:func:`pycolloid.splitting.weighted_count`).

How rare events are made affordable without changing what is measured
(docs/attachment.md):

- *Supply layer.*  Only the particles that can reach the wall are simulated:
  they enter on a plane 0.2 mm from the inlet with their centres in a 10 µm
  layer next to the bottom wall, flux-weighted (the inflow of a uniform
  concentration), at the rate that carries the scene's concentration n∞ =
  1e13 1/m³ through the layer.  They are real particles at the real
  concentration, without weights.  The continuum solution of the whole-gap
  inflow puts the share of each wall's deposition that comes from beyond the
  layer below 1e-3 at every point (checked).
- *One wall per run, the other by symmetry.*  The channel, its flow and its
  walls are mirror-symmetric about mid-gap; only gravity is not.  The top
  wall's deposition is therefore the bottom wall's with gravity reversed:
  each concentration runs twice, gravity towards the supply layer's wall
  ("bottom") and away from it ("top").  The continuum theory checks the
  mirror to 1e-6.
- *Frozen developed flow* (``fluid.profile = "poiseuille"``, ``frozen``):
  the steady one-way flow is written once and never solved.
- *A large global step, sub-stepped near the barrier.*  Within the colloidal
  cutoff the solver cuts each step so that the drift moves a particle at
  most a tenth of min(gap, Debye length) and each Brownian kick is at most a
  tenth of the gap and changes the colloidal energy by at most 0.25 kT
  (docs/particleProperties.md, sub-stepping), but never below dt/1000
  (maxSubSteps).  At the barrier top (h = 1.74 nm) that bound is about
  2e-6 s, so the global step is dt = 1 ms <= 1000 × 2e-6 s: the barrier is
  resolved on its own scale while the bulk of the layer takes the large
  step.  At dt = 5 ms the floor binds at the barrier and it is crossed about
  half as often (measured: docs/attachment.md).

- *Importance splitting* where the continuum α < ``splitting_below``
  (docs/physics.md, Importance splitting): levels of the gap between the
  secondary minimum and the barrier at the committor's 4^-(k+1), copies
  with a quarter of the weight per level gained, a roulette on the way
  back.  This one does change what is counted (weights), not its mean; the
  full variant checks it against the same point without splitting over the
  start of the window (``splitting_check``, ``splitting_check_window``).  A split point's window is
  sized by the variance share measured at its concentration
  (``splitting_variance``).

The unbiasedness of these accelerations is checked against a plain run at
the favourable concentration: injection over the whole gap (both walls at
once, no symmetry), a twentieth of the width; both walls' fluxes must agree
within three combined standard errors.  The step is checked where it
matters, at a barrier: 5, 1 and 0.5 ms at 0.035 M (docs/attachment.md).

A steady state is checked, not assumed: the window starts after the
transient, rounded up to a write: an absorbing wall's, 3.5 L/(γ δ(L)) (the
Lévêque layer's transit over the wall), and with a barrier a reflecting
wall's if longer (:func:`fill_time`: with a barrier the flux follows the
concentration in front of the wall, which the slow near-wall streamlines
fill last).  The capture rates of the window's two halves must then agree
within three standard errors; a point that fails is flagged in the table.

Theory for every point, with the same scene: the continuum solution
(:func:`pycolloid.physics.deposition.scene_deposition`: convection, hindered
diffusion and migration in the full DLVO potential and gravity, perfect sink
at H0·a, the supply layer as the source), and the interaction-force
boundary layer of Ruckenstein & Prieve (1973)
(:func:`~pycolloid.physics.deposition.ruckenstein_prieve_flux`), each
averaged over the same stretch of wall.  Acceptance: where the continuum α
>= 1e-3 the simulated α is within 10 % of it or within 3 standard errors
where these are larger; the standard error is at most 5 % where α >= 1e-2
(full variant).  How far Ruckenstein–Prieve departs is reported.

The quick variant (the test suite's) runs two concentrations (0.1 M and
0.035 M, a 4.3 kT barrier) on a quarter of the width (the same
concentration) with a 20 s window and no plain run; its tolerances are the
same rule, 3 standard errors of its counts where larger than 10 %.
"""

from __future__ import annotations

import functools
import math
import time
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure as MplFigure

from pycolloid import physics
from pycolloid.errors import PycolloidError
from pycolloid.physics import deposition as dep
from pycolloid.results import load_case, solver_cpu_time
from pycolloid.scene import Scene
from pycolloid.splitting import PHYSICS_KEYS as SPLITTING_KEYS
from pycolloid.splitting import WeightedCount, barrier_levels, weighted_count
from pycolloid.study import load_study, particle_steps, plan_study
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
)
from pycolloid.verify.leveque import new_capture_mask

NAME = "attachment"
TITLE = "Attachment efficiency against ionic strength: simulated, continuum and Ruckenstein–Prieve"
SPEC = "docs/attachment.md"

STUDY_FILE = Path(__file__).resolve().parents[2] / "studies" / "attachment.toml"
WALLS = ("bottom", "top")
TOLERANCE = 0.10  # relative, α against the continuum where α >= ALPHA_COMPARED
SIGMAS = 3.0  # ... or this many standard errors where larger; the steady-state and plain-run checks too
ALPHA_COMPARED = 1e-3
ALPHA_PRECISE = 1e-2  # where the standard error must be at most MAX_ERROR (full variant)
MAX_ERROR = 0.05
FAVOURABLE_TOLERANCE = 0.03  # the favourable flux against the continuum (or SIGMAS standard errors)
SUPPLY_SHARE_MAX = 1e-3  # deposition missed by the supply layer, per wall
MIRROR_TOLERANCE = 1e-6  # top wall of a top layer against the bottom wall with gravity reversed (theory)
THEORY_POINTS = 81  # x points over the compared stretch of wall


# --------------------------------------------------------------------------
# The set-up, from the study file
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Settings:
    """The [study] and [attachment] tables of studies/attachment.toml, for one variant."""

    scene_path: Path
    fixed: dict[str, Any]
    concentrations: list[float]
    gravities: list[list[float]]
    favourable: float
    transient: float
    fill_deficit: float
    write_interval: float
    target_error: float  #: α's relative standard error aimed at where α >= ALPHA_PRECISE ...
    target_error_low: float  #: ... and below
    favourable_error: float  #: the favourable count's, aimed at: α's error carries it (_point_target)
    min_window: float
    max_window: float
    plain: dict[str, float]
    full: bool
    #: Importance splitting where the continuum alpha is below splitting_below (0: never), its levels multiplying a
    #: crossing particle about splitting_gain times; splitting_variance: by concentration, the variance of a
    #: weighted count per expected capture as a share of Poisson's (measured), which sizes the window
    splitting_below: float = 0.0
    splitting_gain: float = 1024.0
    splitting_variance: dict[float, float] = field(default_factory=dict)
    #: The concentration whose bottom-wall point also runs without splitting, to check it is unbiased (0: none),
    #: over this long a start of its window [s] (0: the first half)
    splitting_check: float = 0.0
    splitting_check_window: float = 0.0

    def variance_share(self, concentration: float) -> float:
        """A split point's variance per expected capture as a share of Poisson's: the measured one of its
        concentration, else 1 (a plain count's, which sizes the window on the safe side)."""
        return next((v for c, v in self.splitting_variance.items() if math.isclose(c, concentration)), 1.0)


def settings(full: bool, path: Path = STUDY_FILE) -> Settings:
    study = load_study(path)
    table = tomllib.loads(path.read_text(encoding="utf-8")).get("attachment")
    if not isinstance(table, dict):
        raise PycolloidError(f"{path}: no [attachment] table; accepted: the table of studies/attachment.toml")
    quick = dict(table.get("quick", {}))
    plain = dict(table.get("plain", {}))
    try:
        conc = [float(c) for c in study.vary["colloidal.concentration"]]
        grav = [list(map(float, g)) for g in study.vary["fluid.gravity"]]
    except KeyError as exc:
        raise PycolloidError(f"{path}: study.vary.{exc.args[0]}: required for the attachment experiment") from None
    fav = float(table["favourable"])
    if full:
        window = None
    else:
        conc = [float(c) for c in quick["concentrations"]]
        window = float(quick["window"])
        plain["window"] = float(quick.get("plain_window", 0.0))
    if fav not in conc:
        raise PycolloidError(f"{path}: attachment.favourable = {fav:g}: not one of the swept concentrations "
                             f"{conc}; accepted: one of them")
    fixed = dict(study.set) if full else {**study.set, **dict(quick.get("set", {}))}
    target = float(table["target_error"])
    favourable_error = float(table.get("favourable_error", 0.5 * target))
    if not 0 < favourable_error < target:
        raise PycolloidError(f"{path}: attachment.favourable_error = {favourable_error:g}; accepted: a relative "
                             f"error between 0 and target_error = {target:g} (alpha's error carries it)")
    return Settings(
        scene_path=study.scene, fixed=fixed, concentrations=conc, gravities=grav, favourable=fav,
        transient=float(table["transient"]), fill_deficit=float(table["fill_deficit"]),
        write_interval=float(quick["write_interval"] if not full else table["write_interval"]),
        target_error=target, target_error_low=float(table["target_error_low"]), favourable_error=favourable_error,
        min_window=window or float(table["min_window"]), max_window=window or float(table["max_window"]),
        plain=plain, full=full, splitting_below=float((quick if not full else table).get("splitting_below", 0.0)),
        splitting_gain=float(table.get("splitting_gain", 1024.0)),
        splitting_variance=_variance_shares(path, table.get("splitting_variance", {})),
        splitting_check=float(table.get("splitting_check", 0.0)) if full else 0.0,
        splitting_check_window=_check_window(path, table, float(table["write_interval"])))


def _check_window(path: Path, table: Any, write_interval: float) -> float:
    """attachment.splitting_check_window: 0, or whole pairs of writes (the check's halves fall on writes)."""
    window = table.get("splitting_check_window", 0.0)
    pairs = window / (2 * write_interval) if isinstance(window, int | float) else -1.0
    if pairs < 0 or abs(pairs - round(pairs)) > 1e-9:
        raise PycolloidError(f"{path}: attachment.splitting_check_window = {window!r}; accepted: 0 (the first half "
                             f"of the window) or a multiple of 2 x write_interval = {2 * write_interval:g} s")
    return float(window)


def _variance_shares(path: Path, table: Any) -> dict[float, float]:
    """attachment.splitting_variance: {"concentration" = share}, each share > 0."""
    shares: dict[float, float] | None = None
    if isinstance(table, dict):
        try:
            shares = {float(c): float(v) for c, v in table.items()}
        except (TypeError, ValueError):
            pass
    if shares is None or not all(v > 0 for v in shares.values()):
        raise PycolloidError(f"{path}: attachment.splitting_variance = {table!r}; accepted: a table of "
                             'concentration = share > 0, e.g. { "0.03" = 0.25 }')
    return shares


def wall_of(gravity: list[float]) -> str:
    """"bottom" when gravity points to the supply layer's wall (y = 0), "top" (mirrored) otherwise."""
    return "bottom" if gravity[1] <= 0 else "top"


@dataclass(frozen=True)
class Stretch:
    """The compared part of the wall: the middle 80 % downstream of the injection plane [m from the inlet]."""

    x_lo: float
    x_hi: float
    width: float

    @property
    def area(self) -> float:
        return (self.x_hi - self.x_lo) * self.width


def stretch(scene: Scene) -> Stretch:
    inlet = dep.scene_inlet(scene)
    length = scene.geometry.lengths[0]
    return Stretch(inlet.x2 + 0.1 * (length - inlet.x2), inlet.x2 + 0.9 * (length - inlet.x2), inlet.width)


@functools.lru_cache(maxsize=8)
def brownian_area_quantile(q: float, paths: int = 50_000, steps: int = 500) -> float:
    """The q-quantile of A = ∫_0^1 |B_s| ds, B a standard Brownian motion (Monte Carlo, fixed seed; E A = 0.532).

    P(A < z) is the small-ball probability of reflected Brownian motion's area: it decays like exp(-c/z²).
    """
    rng = np.random.default_rng(20231)
    b = np.zeros(paths)
    area = np.zeros(paths)
    h = 1.0 / steps
    for _ in range(steps):
        nxt = b + rng.standard_normal(paths) * math.sqrt(h)
        area += 0.5 * (np.abs(b) + np.abs(nxt)) * h
        b = nxt
    return float(np.quantile(area, q))


def fill_time(distance: float, D: float, shear: float, deficit: float) -> float:
    """Time [s] after which the concentration at a reflecting wall, `distance` downstream of an inflow of
    n∞ switched on at t = 0, is within `deficit` of n∞ (linear shear γ, point particles).

    Seen backwards in time, a particle at the wall drifts upstream at γ y with y a reflected Brownian motion
    of diffusivity D; it came through the inflow within the last t if ∫_0^t γ y ds >= distance. With
    A = ∫_0^1 |B| ds that is P(A >= z), z = distance / (γ sqrt(2D) t^(3/2)), so the deficit is P(A < z).
    A barrier makes the wall nearly reflecting, so this bounds the transient of unfavourable deposition (an
    absorbing wall, Lévêque's, settles sooner: its flux is set by the layer, not by the wall's concentration).
    """
    z = brownian_area_quantile(deficit)
    return (distance / (shear * math.sqrt(2 * D) * z)) ** (2.0 / 3.0)


def has_barrier(scene: Scene) -> bool:
    """The wall energy has a maximum above zero (barrier_table): the wall no longer absorbs every arrival."""
    (row,) = dep.barrier_table(scene, [scene.colloidal.concentration])
    return row.barrier_kT is not None and row.barrier_kT > 0


def layer_transit(scene: Scene) -> tuple[float, float, float]:
    """(L/(γ δ(L)) [s], D [m²/s], γ [1/s]): the Lévêque layer's transit over the wall from the injection plane
    (L from it to the outlet); a multiple of it is an absorbing wall's transient."""
    inlet = dep.scene_inlet(scene)
    length = scene.geometry.lengths[0] - inlet.x2
    a = dep.scene_radius(scene)
    D = physics.stokes_einstein(2 * a, nu=scene.fluid.nu, rho=scene.fluid.rho, T=scene.colloidal.T)
    _, gap, speed = dep._channel(scene)
    shear = dep.poiseuille_wall_shear_rate(speed, gap)
    return length / (shear * float(dep.leveque_thickness(length, D, shear))), D, shear


def counting_start(scene: Scene, s: Settings) -> float:
    """t0: the first write at or after transient · L/(γ δ(L)) (L from the injection plane to the outlet: the
    absorbing wall's transient) and, with a barrier, after the reflecting wall's fill_time at the end of the
    compared stretch."""
    inlet = dep.scene_inlet(scene)
    transit, D, shear = layer_transit(scene)
    need = s.transient * transit
    if has_barrier(scene):
        need = max(need, fill_time(stretch(scene).x_hi - inlet.x2, D, shear, s.fill_deficit))
    return s.write_interval * math.ceil(need / s.write_interval - 1e-9)


# --------------------------------------------------------------------------
# Theory
# --------------------------------------------------------------------------


def mean_flux(x: np.ndarray, j: np.ndarray) -> float:
    return float(np.trapezoid(j, x) / (x[-1] - x[0]))


def theory(scene: Scene) -> dict[str, float]:
    """Mean fluxes [1/(m² s)] over the compared stretch of the supply layer's wall (y = 0): the continuum
    solution, Ruckenstein–Prieve, Lévêque (of the same inlet)."""
    st = stretch(scene)
    x = np.linspace(st.x_lo, st.x_hi, THEORY_POINTS)
    r = dep.scene_deposition(scene, x)
    return {"continuum": mean_flux(x, r.bottom), "ruckenstein_prieve": mean_flux(x, dep.ruckenstein_prieve_flux(scene, x)),
            "leveque": mean_flux(x, r.leveque)}


def mirrored(scene: Scene) -> Scene:
    """The scene mirrored about mid-gap: the supply layer at the top wall, gravity reversed."""
    inj = scene.injection
    assert inj is not None
    gap = scene.geometry.lengths[1]
    y0 = scene.geometry.origin[1]
    lo, hi = inj.box_min, inj.box_max
    box_min = (lo[0], y0 + gap - (hi[1] - y0), lo[2])
    box_max = (hi[0], y0 + gap - (lo[1] - y0), hi[2])
    g = tuple(float(v) for v in scene.fluid.gravity)
    return replace(scene, injection=replace(inj, box_min=box_min, box_max=box_max),
                   fluid=replace(scene.fluid, gravity=(g[0], -g[1], g[2])))


def mirror_error(scene: Scene) -> float:
    """|top flux of the mirrored scene / bottom flux of the scene − 1|, the largest along the stretch."""
    st = stretch(scene)
    x = np.linspace(st.x_lo, st.x_hi, 21)
    a = dep.scene_deposition(scene, x).bottom
    b = dep.scene_deposition(mirrored(scene), x).top
    return float(np.max(np.abs(b / a - 1)))


def whole_gap(scene: Scene) -> Scene:
    """The scene with the injection over the whole gap (centres a + 50 nm from each wall), same n∞."""
    inj = scene.injection
    assert inj is not None
    gap, y0 = scene.geometry.lengths[1], scene.geometry.origin[1]
    lo, hi = inj.box_min, inj.box_max
    out = replace(inj, box_min=(lo[0], lo[1], lo[2]), box_max=(hi[0], y0 + gap - (lo[1] - y0), hi[2]))
    n_inf = dep.scene_n_inf(scene)
    s = replace(scene, injection=out)
    return replace(s, injection=replace(out, rate=out.rate * n_inf / dep.scene_n_inf(s)))


def supply_share(scene: Scene) -> float:
    """Share of the supply layer's wall deposition that the whole-gap inflow adds from beyond the layer."""
    inj = scene.injection
    assert inj is not None
    top = inj.box_max[1] - scene.geometry.origin[1]
    share = dep.supply_layer_share(whole_gap(scene), top)
    return float(max(share.values()))


def theory_curve(scene: Scene, concentrations: np.ndarray) -> dict[str, np.ndarray]:
    """α of the continuum solution and of Ruckenstein–Prieve against concentration (favourable: the scene's)."""
    fav = theory(scene)
    rows = [theory(dep.with_concentration(scene, float(c))) for c in concentrations]
    return {k: np.array([r[k] for r in rows]) / fav[k] for k in ("continuum", "ruckenstein_prieve")}


# --------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------


@dataclass
class Point:
    """One concentration at one wall: its case, theory and what it measured."""

    concentration: float
    wall: str
    gravity: list[float]
    scene: Scene
    data: dict[str, Any]
    t0: float
    end: float
    theory: dict[str, float]
    captures: float = 0.0  #: weighted (1 each without splitting)
    captures_error: float = math.inf  #: its standard error (clustered by ancestor; Poisson's sqrt(N) without splitting)
    events: int = 0  #: captured particles (copies counted one by one)
    halves: tuple[WeightedCount, WeightedCount] = (WeightedCount(0, 0, 0, 0), WeightedCount(0, 0, 0, 0))
    flux: float = math.nan
    other_wall: float = 0.0  #: captures on the wall without a supply layer (expected 0)
    splitting: str = ""  #: the levels, when split
    wall_time: float = math.nan
    cpu_time: float = math.nan  #: the solver's own ExecutionTime (a shared machine's wall time runs longer)
    particle_steps: int = 0
    ok: bool = False
    note: str = ""

    @property
    def name(self) -> str:
        return f"c{self.concentration:g}_{self.wall}"

    @property
    def window(self) -> float:
        return self.end - self.t0

    @property
    def error(self) -> float:
        """Relative standard error of the captures."""
        return self.captures_error / self.captures if self.captures > 0 else math.inf

    @property
    def steady_z(self) -> float:
        a, b = self.halves
        sigma = math.hypot(a.error, b.error)
        return abs(a.total - b.total) / sigma if sigma > 0 else math.inf

    @property
    def steady(self) -> bool:
        return self.steady_z <= SIGMAS and self.window > 0


def _window(expected_rate: float, target: float, s: Settings, variance: float = 1.0) -> float:
    """Counting window [s]: enough for the relative standard error target at the expected capture rate, in whole
    write pairs; variance: a weighted count's per expected capture, as a share of Poisson's."""
    need = variance / (target**2 * max(expected_rate, 1e-300))
    pair = 2 * s.write_interval
    w = min(max(need, s.min_window), s.max_window)
    return pair * math.ceil(w / pair - 1e-9)


def _point_target(alpha: float, favourable_error: float, s: Settings) -> float:
    """The relative error a point's own count aims at: α = j / j_fav has the two counts' errors combined,
    so the point gets what α's target leaves after the favourable count's, sqrt(target² − favourable²)."""
    target = s.target_error if alpha >= ALPHA_PRECISE else s.target_error_low
    if favourable_error >= target:  # (a favourable window cut short by max_window)
        raise PycolloidError(f"the favourable count's planned error {favourable_error:.3g} leaves nothing of "
                             f"alpha's target error {target:g}; accepted: a longer attachment.max_window")
    return math.sqrt(target**2 - favourable_error**2)


def plan(s: Settings) -> list[Point]:
    """Every (concentration, wall) point with its scene, theory and window."""
    vary: dict[str, list[Any]] = {"colloidal.concentration": list(s.concentrations), "fluid.gravity": s.gravities}
    planned = plan_study(s.scene_path, vary, s.fixed)
    favourable: dict[str, dict[str, float]] = {}
    points = []
    for values, data, scene in planned:
        c, g = values["colloidal.concentration"], values["fluid.gravity"]
        th = theory(scene)
        wall = wall_of(g)
        if math.isclose(c, s.favourable):
            favourable[wall] = th
        points.append(Point(float(c), wall, list(g), scene, data, counting_start(scene, s), 0.0, th))
    st = stretch(points[0].scene)
    # The favourable points first: their planned errors set the others' targets
    favourable_error: dict[str, float] = {}
    for p in sorted(points, key=lambda p: not math.isclose(p.concentration, s.favourable)):
        alpha = p.theory["continuum"] / favourable[p.wall]["continuum"]
        variance = 1.0
        levels = barrier_levels(p.scene, s.splitting_gain) if alpha < s.splitting_below else None
        if levels is not None:
            p.data["physics"].update(levels.physics_keys())
            p.scene = Scene.from_dict(p.data, source=p.scene.source)
            p.splitting = (f"{levels.count} levels, h = {levels.outer * 1e9:.2f}–{levels.inner * 1e9:.2f} nm, "
                           f"factor {levels.factor}")
            variance = s.variance_share(p.concentration)
        rate = p.theory["continuum"] * st.area
        if math.isclose(p.concentration, s.favourable):
            p.end = p.t0 + _window(rate, s.favourable_error, s)
            favourable_error[p.wall] = 1 / math.sqrt(rate * p.window)
        else:  # (a fixed window, the quick variant's, aims at nothing)
            fixed = s.min_window == s.max_window
            target = s.target_error if fixed else _point_target(alpha, favourable_error[p.wall], s)
            p.end = p.t0 + _window(rate, target, s, variance)
        for key, value in (("run.end_time", p.end), ("injection.end", p.end), ("run.write_interval", s.write_interval)):
            *parents, last = key.split(".")
            table = p.data
            for name in parents:
                table = table[name]
            table[last] = value
    return points


def unsplit_point(split: Point, window: float = 0.0) -> Point:
    """The same point without importance splitting over the first `window` seconds of its window (0: the first
    half, down to whole pairs of its writes, so that the split run's halves of it fall on writes; written twice
    as often, so that it has halves of its own): compared with the split run over the same stretch of time."""
    import copy

    data = copy.deepcopy(split.data)
    for key in SPLITTING_KEYS:
        data["physics"].pop(key, None)
    pair = 2 * float(data["run"]["write_interval"])
    end = split.t0 + (window or pair * math.floor(0.5 * split.window / pair + 1e-9))
    if end > split.end + 1e-9:
        raise PycolloidError(f"attachment.splitting_check_window = {window:g} s: longer than the split point's "
                             f"window ({split.window:g} s); accepted: at most that")
    data["run"].update(end_time=end, write_interval=0.5 * float(data["run"]["write_interval"]))
    data["injection"]["end"] = end
    return replace(split, scene=Scene.from_dict(data, source=split.scene.source), data=data, end=end, splitting="")


def plain_point(s: Settings, accelerated: Point) -> Point:
    """The plain set-up at the accelerated point's concentration: whole-gap injection, small dt, narrower."""
    import copy

    data = copy.deepcopy(accelerated.data)
    scene = accelerated.scene
    wide = whole_gap(scene)
    width = float(s.plain["width"])
    inj = data["injection"]
    inj["box_max"] = [inj["box_max"][0], wide.injection.box_max[1], width]  # type: ignore[union-attr]
    inj["rate"] = wide.injection.rate * width / (scene.injection.box_max[2] - scene.injection.box_min[2])  # type: ignore[union-attr]
    data["geometry"]["lengths"] = [scene.geometry.lengths[0], scene.geometry.lengths[1], width]
    data["run"]["dt"] = float(s.plain["dt"])
    t0 = accelerated.t0
    pair = 2 * s.write_interval
    end = t0 + pair * math.ceil(float(s.plain["window"]) / pair - 1e-9)
    data["run"]["end_time"] = data["injection"]["end"] = end
    plain_scene = Scene.from_dict(data, source=f"{s.scene_path} (plain)")
    return Point(accelerated.concentration, "both", list(accelerated.gravity), plain_scene, data, t0, end, {})


def adsorbed_positions(p: Any) -> np.ndarray:
    """Positions (N x 3) of the adsorbed particles of one write."""
    return p.positions[p.adsorbed] if len(p) else np.zeros((0, 3))


def measure(point: Point, case_dir: Path, wall: str = "bottom") -> None:
    """Captures on the compared stretch of `wall` in the window and in its two halves; the flux."""
    res = load_case(case_dir)
    tm = 0.5 * (point.t0 + point.end)
    need = (point.t0, tm, point.end)
    if any(np.min(np.abs(res.times - t)) > 1e-6 * max(t, 1.0) for t in need):
        point.note = f"no write at each of {', '.join(f'{t:g}' for t in need)} s (last {res.times[-1]:g} s)"
        return
    gap = point.scene.geometry.lengths[1]
    st = stretch(point.scene)
    frames = [res.at(t).take(res.at(t).adsorbed) for t in need]

    def count(before: Any, after: Any, on: str) -> WeightedCount:
        new = after.take(new_capture_mask(before.positions, after.positions))
        x, y = new.positions[:, 0], new.positions[:, 1]
        side = y < gap / 2 if on == "bottom" else y > gap / 2
        keep = side & (x >= st.x_lo) & (x < st.x_hi)
        return weighted_count(new.key[keep], new.weight[keep])

    whole = count(frames[0], frames[2], wall)
    point.captures, point.captures_error, point.events = whole.total, whole.error, whole.events
    point.halves = (count(frames[0], frames[1], wall), count(frames[1], frames[2], wall))
    point.other_wall = count(frames[0], frames[2], "top" if wall == "bottom" else "bottom").total
    point.flux = point.captures / (st.area * point.window)
    point.ok = True


# --------------------------------------------------------------------------
# The experiment
# --------------------------------------------------------------------------


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False, setup: Settings | None = None) -> ExperimentResult:
    """The experiment; ``setup`` replaces the study file's settings (a subset of the concentrations)."""
    started = time.perf_counter()
    out_dir = Path(out_dir)
    s = setup or settings(full)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if s.full else "quick")
    points = plan(s)
    fav = {p.wall: p for p in points if math.isclose(p.concentration, s.favourable)}
    plain = plain_point(s, fav["bottom"]) if s.plain.get("window") else None
    root = case_root(out_dir, NAME, s.full)
    jobs = {p.name: (p, CaseJob(p.name, p.data, root / p.name)) for p in points}
    if plain is not None:
        jobs["plain"] = (plain, CaseJob(f"plain_c{s.favourable:g}", plain.data, root / f"plain_c{s.favourable:g}"))
    split = next((p for p in points if p.splitting and p.wall == "bottom"
                  and math.isclose(p.concentration, s.splitting_check)), None)
    unsplit = unsplit_point(split, s.splitting_check_window) if split is not None else None
    if unsplit is not None:
        jobs["unsplit"] = (unsplit, CaseJob(f"unsplit_{unsplit.name}", unsplit.data, root / f"unsplit_{unsplit.name}"))
    # The longest first (in steps: the split points, whose cost dominates, have the longest windows), so that
    # the cores stay busy to the end
    order = sorted((j for _, j in jobs.values()), key=lambda j: -float(j.scene["run"]["end_time"]) / float(
        j.scene["run"]["dt"]))
    cases_started = time.perf_counter()
    runs = run_cases(order, workers, say, resume)
    result.data["cases_wall_time"] = time.perf_counter() - cases_started
    for key, (p, j) in jobs.items():
        r = runs[j.name]
        p.wall_time = r.wall_time
        if not r.ok:
            p.note = (r.error.splitlines() or ["failed"])[0][:200]
            continue
        p.particle_steps = particle_steps(j.case_dir)[1]
        p.cpu_time = solver_cpu_time(j.case_dir)
        if key != "plain":
            measure(p, j.case_dir)  # the unsplit point too: its bottom wall
    # The split run over the unsplit one's stretch of time (not ok, "not measured", if the split run failed)
    split_part = None
    if split is not None and unsplit is not None:
        split_part = replace(split, end=unsplit.end, ok=False)
        if split.ok:
            measure(split_part, jobs[split.name][1].case_dir)
    plains: dict[str, Point] = {}
    if plain is not None:
        plains = {w: replace(plain, wall=w) for w in WALLS}
        if runs[jobs["plain"][1].name].ok:
            for w in WALLS:
                measure(plains[w], jobs["plain"][1].case_dir, w)

    _design(result, s, points)
    _alpha(result, s, points, fav)
    _costs(result, points, list(plains.values())[:1] + ([unsplit] if unsplit is not None else []))
    if plains:
        _unbiased(result, fav, plains)
    if split is not None and unsplit is not None and split_part is not None:  # (the first two: for the types)
        _split_unbiased(result, split, split_part, unsplit)
    else:
        result.notes.append("The quick variant has no plain run; the full one compares the accelerated set-up "
                            f"with a plain run (whole gap, dt = {float(s.plain['dt']):g} s) at {s.favourable:g} M.")
    curve_c = np.geomspace(min(s.concentrations) * 0.95, s.favourable, 25)
    curve = theory_curve(fav["bottom"].scene, curve_c)
    result.figures.append(Figure(_plot(points, fav, curve_c, curve, out_dir / "figures" / "attachment.png"),
                                 "Attachment efficiency α = j/j(0.1 M) against the NaCl concentration: simulated "
                                 "(bottom and top wall, ±1 standard error), the continuum solution and "
                                 "Ruckenstein–Prieve's estimate."))
    result.wall_time = time.perf_counter() - started
    return result


def _alpha_of(p: Point, fav: dict[str, Point]) -> tuple[float, float]:
    """(α, its relative standard error) of a measured point."""
    f = fav[p.wall]
    if not (p.ok and f.ok and f.captures > 0):
        return math.nan, math.inf
    if p is f:
        return 1.0, 0.0  # by definition
    return p.flux / f.flux, math.hypot(p.error, f.error)


def _captures_text(p: Point) -> str:
    """The count, or a weighted count with its error and events."""
    if not p.splitting:
        return f"{p.captures:.0f}"
    return f"{p.captures:.4g} ± {p.captures_error:.2g} ({p.events} events)"


def _design(result: ExperimentResult, s: Settings, points: list[Point]) -> None:
    scene = points[0].scene
    st = stretch(scene)
    inj = scene.injection
    assert inj is not None
    _, gap, speed = dep._channel(scene)
    rows = [
        ["particles", f"d = {2 * dep.scene_radius(scene) * 1e6:g} µm, ρp = {scene.particles.rho_p:g} kg/m³"],
        ["flow", (f"frozen Poiseuille, mean {speed:g} m/s, gap {gap * 1e3:g} mm, "
                  f"γ = {dep.poiseuille_wall_shear_rate(speed, gap):g} 1/s")],
        ["supply layer", (f"plane x = {inj.box_min[0] * 1e3:g} mm, centres y = {inj.box_min[1] * 1e6:g}–"
                          f"{inj.box_max[1] * 1e6:g} µm, flux-weighted, {inj.rate:g} 1/s over W = "
                          f"{st.width * 1e3:g} mm: n∞ = {dep.scene_n_inf(scene):.4g} 1/m³")],
        ["compared stretch", f"x = {st.x_lo * 1e3:.3g}–{st.x_hi * 1e3:.3g} mm (middle 80 % downstream of the injection)"],
        ["time step", f"dt = {scene.run.dt:g} s, near-wall sub-stepping {'on' if scene.physics.sub_stepping else 'off'}"],
        ["window", _window_text(s, points)],
        ["importance splitting", "; ".join(f"{p.name}: {p.splitting}" for p in points if p.splitting) or "none"],
    ]
    result.tables.append(Table("Design", ["quantity", "value"], rows))
    # The supply layer misses at most SUPPLY_SHARE_MAX of each wall's deposition; the mirror holds
    seen: set[float] = set()
    shares = []
    for p in points:
        if p.concentration in seen:
            continue
        seen.add(p.concentration)
        shares.append((p.concentration, supply_share(p.scene)))
    worst = max(shares, key=lambda t: t[1])
    result.check("supply layer: share of the deposition from beyond it (continuum, whole-gap inflow)",
                 worst[1] <= SUPPLY_SHARE_MAX, f"{worst[1]:.2g} at {worst[0]:g} M", f"<= {SUPPLY_SHARE_MAX:g}",
                 "; ".join(f"{c:g} M: {v:.2g}" for c, v in shares))
    m = mirror_error(points[0].scene)
    result.check("mirror symmetry: top wall of a top layer = bottom wall with gravity reversed (continuum)",
                 m <= MIRROR_TOLERANCE, f"{m:.2g}", f"<= {MIRROR_TOLERANCE:g} relative")


def _window_text(s: Settings, points: list[Point]) -> str:
    free = [p.t0 for p in points if not has_barrier(p.scene)]
    barred = [p.t0 for p in points if has_barrier(p.scene)]
    text = f"from t0 = {min(free):g} s (>= {s.transient:g} L/(γ δ(L)))" if free else ""
    if barred:
        text += ("; with a barrier " if text else "from t0 = ") + (
            f"{max(barred):g} s (>= the reflecting wall's fill time to {s.fill_deficit:g})")
    return text + f"; writes every {s.write_interval:g} s"


def _alpha(result: ExperimentResult, s: Settings, points: list[Point], fav: dict[str, Point]) -> None:
    barriers = {r.concentration: r for r in dep.barrier_table(points[0].scene, s.concentrations)}
    rows = []
    data: list[dict[str, Any]] = []
    for c in s.concentrations:
        b = barriers[c]
        for wall in WALLS:
            p = next((q for q in points if q.concentration == c and q.wall == wall), None)
            if p is None:  # a subset of the sweep (``setup``) without this wall
                continue
            f = fav[wall]
            alpha, err = _alpha_of(p, fav)
            a_cont = p.theory["continuum"] / f.theory["continuum"]
            a_rp = p.theory["ruckenstein_prieve"] / f.theory["ruckenstein_prieve"]
            dev = alpha / a_cont - 1 if math.isfinite(alpha) else math.nan
            rows.append([f"{c:g}", wall, "—" if b.barrier_kT is None else f"{b.barrier_kT:.2f}",
                         "—" if b.position is None else f"{b.position * 1e9:.2f}", _captures_text(p),
                         fmt(p.flux, 4), fmt(p.theory["continuum"], 4),
                         f"{fmt(alpha, 4)} ± {fmt(alpha * err, 2)}" if math.isfinite(alpha) else p.note or "—",
                         fmt(a_cont, 4), f"{dev:+.1%}" if math.isfinite(dev) else "—", fmt(a_rp, 4),
                         f"{a_rp / a_cont - 1:+.1%}", "yes" if p.steady else f"NO ({p.steady_z:.1f} σ)"])
            data.append({"concentration": c, "wall": wall, "barrier_kT": b.barrier_kT, "barrier_position": b.position,
                         "debye_length": b.debye_length, "captures": p.captures, "captures_error": p.captures_error,
                         "events": p.events, "splitting": p.splitting,
                         "halves": [[h.total, h.error] for h in p.halves],
                         "window": [p.t0, p.end], "flux": p.flux, "alpha": alpha, "alpha_error": err,
                         "alpha_continuum": a_cont, "alpha_rp": a_rp, "theory": p.theory, "steady_z": p.steady_z,
                         "other_wall": p.other_wall, "wall_time": p.wall_time, "particle_steps": p.particle_steps})
            if p is f:
                tol = max(FAVOURABLE_TOLERANCE, SIGMAS * p.error)
                e = p.flux / p.theory["continuum"] - 1 if p.ok else math.inf
                result.check(f"{wall} wall, {c:g} M: flux against the continuum solution", abs(e) <= tol,
                             f"{e:+.2%}", f"<= max({FAVOURABLE_TOLERANCE:.0%}, {SIGMAS:g} σ = {SIGMAS * p.error:.1%})",
                             f"{_captures_text(p)} captures; Lévêque {p.theory['leveque']:.4g}, continuum "
                             f"{p.theory['continuum']:.4g} 1/(m² s)")
            else:
                if a_cont >= ALPHA_COMPARED:
                    tol = max(TOLERANCE, SIGMAS * err)
                    result.check(f"{wall} wall, {c:g} M: α against the continuum solution",
                                 math.isfinite(dev) and abs(dev) <= tol, f"{dev:+.2%}",
                                 f"<= max({TOLERANCE:.0%}, {SIGMAS:g} σ = {SIGMAS * err:.1%})",
                                 f"α = {fmt(alpha, 4)} ± {fmt(alpha * err, 2)}, continuum {a_cont:.4g}")
                if a_cont >= ALPHA_PRECISE:
                    result.check(f"{wall} wall, {c:g} M: standard error of α", err <= MAX_ERROR, f"{err:.1%}",
                                 f"<= {MAX_ERROR:.0%}", f"{_captures_text(p)} and {_captures_text(f)} captures",
                                 required=s.full)
            result.check(f"{wall} wall, {c:g} M: steady capture rate (two halves of the window)", p.steady,
                         f"{p.halves[0].total:.4g} and {p.halves[1].total:.4g} ({p.steady_z:.2f} σ)",
                         f"within {SIGMAS:g} σ",
                         f"window {p.t0:g}–{p.end:g} s", required=False)
    result.data["points"] = data
    result.tables.append(Table(
        "Attachment efficiency per concentration and wall",
        ["NaCl [M]", "wall", "barrier [kT]", "at h [nm]", "captures", "flux [1/(m² s)]", "continuum flux",
         "α simulated", "α continuum", "sim./cont. − 1", "α Ruckenstein–Prieve", "RP/cont. − 1", "steady"],
        rows,
        "Flux: captures on the middle 80 % of the wall downstream of the injection over area × window. α = flux / "
        f"flux at {s.favourable:g} M of the same wall, ± its standard error (relative: the two counts' combined; a count "
        "with splitting is weighted, its error clustered by ancestor, and the events are in brackets). Barrier: the height "
        "(kT) and gap of the wall energy's maximum (negative: below zero, no barrier). Steady: the two halves of the "
        "window catch the same within 3 σ."))
    rp = [abs(d["alpha_rp"] / d["alpha_continuum"] - 1) for d in data if d["alpha_continuum"] < 0.9]
    if rp:
        result.notes.append(f"Ruckenstein–Prieve departs from the continuum α by up to {max(rp):.1%} where there is a "
                            "barrier (it neglects gravity and treats the interaction layer as a surface reaction at "
                            "the Lévêque thickness).")


def _costs(result: ExperimentResult, points: list[Point], plains: list[Point]) -> None:
    rows = []
    wall = cpu = 0.0
    for p in [*points, *plains]:
        wall += p.wall_time if math.isfinite(p.wall_time) else 0.0
        cpu += p.cpu_time if math.isfinite(p.cpu_time) else 0.0
        per = p.cpu_time / p.particle_steps * 1e6 if p.particle_steps else math.nan
        rows.append([p.name if p in points else f"plain c{p.concentration:g} (both walls)", fmt(p.end, 4), _captures_text(p),
                     fmt(p.wall_time, 4), fmt(p.cpu_time, 4), f"{p.particle_steps:.3g}", fmt(per, 3),
                     fmt(p.cpu_time / p.end, 3), fmt(p.cpu_time / p.captures, 3) if p.captures else "—"])
    result.tables.append(Table(
        "Cost of each point",
        ["case", "simulated [s]", "captures counted", "wall time [s]", "solver CPU time [s]", "particle-steps",
         "µs CPU per particle-step", "CPU s per simulated s", "CPU s per capture counted"], rows,
        f"One core per case; {wall:.0f} s of wall time and {cpu:.0f} s of solver CPU time in all. On a shared "
        "machine the wall time runs longer than the CPU time."))
    result.data["solver_time"] = {"wall": wall, "cpu": cpu}
    result.data["costs"] = [{"case": r[0], "end": p.end, "captures": p.captures, "wall_time": p.wall_time,
                             "cpu_time": p.cpu_time, "particle_steps": p.particle_steps}
                            for r, p in zip(rows, [*points, *plains])]


def _unbiased(result: ExperimentResult, fav: dict[str, Point], plain: dict[str, Point]) -> None:
    rows = []
    for wall in WALLS:
        a, b = fav[wall], plain[wall]
        if not (a.ok and b.ok and a.captures and b.captures):
            result.check(f"unbiased: {wall} wall, accelerated against plain", False, "not measured",
                         "both runs finished", a.note or b.note)
            continue
        diff = a.flux / b.flux - 1
        sigma = math.sqrt(a.error**2 + b.error**2)
        rows.append([wall, _captures_text(a), fmt(a.flux, 4), _captures_text(b), fmt(b.flux, 4), f"{diff:+.2%}",
                     f"{sigma:.1%}"])
        result.check(f"unbiased: {wall} wall at {a.concentration:g} M, accelerated against plain", abs(diff) <= SIGMAS * sigma,
                     f"{diff:+.2%} ({abs(diff) / sigma:.2f} σ)", f"within {SIGMAS:g} combined standard errors "
                     f"({SIGMAS * sigma:.1%})", f"plain: whole gap, dt = {b.scene.run.dt:g} s, W = "
                     f"{b.scene.geometry.lengths[2] * 1e3:g} mm")
        result.data.setdefault("plain", {})[wall] = {"captures": b.captures, "flux": b.flux, "accelerated": a.flux,
                                                     "difference": diff, "sigma": sigma}
    result.tables.append(Table("Unbiasedness: accelerated against plain", ["wall", "accelerated captures",
                                                                           "flux", "plain captures", "flux",
                                                                           "accelerated/plain − 1", "combined σ"],
                               rows, "Accelerated: supply layer, dt = 5 ms, one wall per run (mirror); plain: "
                                     "injection over the whole gap, both walls in one run, small dt."))


def _split_unbiased(result: ExperimentResult, split: Point, split_part: Point, unsplit: Point) -> None:
    """Importance splitting against the same point without it over the same start of the window (split_part:
    the split run measured over it): the weighted and the plain count agree within 3 combined errors."""
    part = split_part
    ok = part.ok and unsplit.ok and part.captures > 0 and unsplit.captures > 0
    diff = part.captures / unsplit.captures - 1 if ok else math.nan
    sigma = math.hypot(part.error, unsplit.error) if ok else math.nan
    window = f"{unsplit.t0:g}–{unsplit.end:g} s"
    result.check(f"unbiased: importance splitting at {split.concentration:g} M (bottom wall) against no splitting",
                 ok and abs(diff) <= SIGMAS * sigma, f"{diff:+.2%} ({abs(diff) / sigma:.2f} σ)" if ok else "not measured",
                 f"within {SIGMAS:g} combined standard errors", f"{window}: split {_captures_text(part)}; unsplit "
                 f"{_captures_text(unsplit)}, CPU {unsplit.cpu_time:.0f} s")
    result.data["splitting_check"] = {"concentration": split.concentration, "window": [unsplit.t0, unsplit.end],
                                      "split": [part.captures, part.captures_error], "unsplit": [unsplit.captures,
                                      unsplit.captures_error], "difference": diff, "sigma": sigma,
                                      "cpu": [split.cpu_time, unsplit.cpu_time]}
    if ok:
        # The efficiency: the inverse of (relative variance x CPU time), split over unsplit, each over its own
        # whole run (relative variance x CPU time hardly depends on the window's length)
        gain = (unsplit.error**2 * unsplit.cpu_time) / (split.error**2 * split.cpu_time)
        result.notes.append(f"Importance splitting at {split.concentration:g} M: {diff:+.1%} ± {sigma:.1%} against "
                            f"the same point without it ({window}); {gain:.1f}× the statistical efficiency "
                            "(1/(relative variance × CPU time)).")


def _plot(points: list[Point], fav: dict[str, Point], curve_c: np.ndarray, curve: dict[str, np.ndarray],
          path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(7.0, 5.0))
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(curve_c, curve["continuum"], color="k", lw=1.2, label="continuum solution (bottom wall)")
    ax.plot(curve_c, curve["ruckenstein_prieve"], color="tab:green", lw=1, ls="--", label="Ruckenstein–Prieve")
    for wall, colour, shift in (("bottom", "tab:blue", 0.985), ("top", "tab:red", 1.015)):
        pts = [p for p in points if p.wall == wall]
        cs, al, er = [], [], []
        for p in pts:
            alpha, err = _alpha_of(p, fav)
            if math.isfinite(alpha) and alpha > 0:
                cs.append(p.concentration * shift)
                al.append(alpha)
                er.append(alpha * min(err, 0.99))
        ax.errorbar(cs, al, yerr=er, fmt="o", ms=4, capsize=2, color=colour, label=f"simulated, {wall} wall")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("NaCl concentration [mol/L]")
    ax.set_ylabel("attachment efficiency α = j / j(0.1 M)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
