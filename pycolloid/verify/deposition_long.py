"""Deposition at experimental time scales: 50 minutes of the microchannel deposition scene against theory.

The shipped scene ``cases/deposition_long`` (d = 0.5 µm at 60,000 particles/s
over the gap, Gregory + LSA at 0.1 M, Brownian motion and Brenner's wall
hydrodynamics, gravity, 0.02 m/s in a 0.3 mm × 10 mm × 1 mm channel) runs
3000 s with its three accelerations (docs/deposition_theory.md):

- *steady flow frozen*: the fluid is solved until steady, then never again;
- *supply layer*: only the inflow within b of a wall is injected (real
  particles at the real concentration, no weights);
- *large steps*: dt = 20 ms, near-wall sub-steps with the force-length bound
  and the Brownian-bridge capture test.

What is measured, per wall: the captures on the middle 80 % of the wall
downstream of the injection plane between the first write after the
transient (3.5 L/(γ δ(L)), the Lévêque layer's transit over the wall) and the
last write, as a mean flux with its Poisson error 1/sqrt(N); the flux along
the wall in bins; θ(t) from the solver's deposition table.  Acceptance: each
wall's mean flux within 3 % of the continuum solution with interactions
(:func:`pycolloid.physics.deposition.scene_deposition`), its Poisson error
below 1 %.

The trade is measured by switching the accelerations off one after another,
each run the same scene otherwise (:data:`RUNS`):

- ``reference``: none of them (the thesis's dt = 1e-4 s, injection over the
  whole gap, the fluid solved at every step);
- ``small_steps``: the supply layer and the frozen flow, at dt = 1e-4 s
  (without the force-length bound and the bridge);
- ``whole_gap``: the frozen flow and the large steps, injection over the
  whole gap;
- ``accelerated``: all three, the scene as shipped;
- ``fluid_only``: the reference without particles, the cost of its fluid solve.

The supply-layer run is one-way: with the whole gap's 60,000 particles/s the
two-way source keeps the flow from the steadiness criterion, and a frozen
flow takes up no source, so its two-way particles move as one-way ones.

Each acceleration's speed-up is a ratio of solver CPU time per simulated
second, over the second half of each run; the frozen reference's cost is the
reference's less its fluid alone.  Its effect is measured by the particles
adsorbed on each whole wall by the shorter run's end (the deposition table):
the same physics gives the same expected count at every time, transient
included, so the two counts must agree within their combined Poisson
errors.  The frozen flow's own effect is the largest change of the velocity
field between the frozen flow and the reference's, solved at every step: the
Lévêque flux goes as the wall shear rate to the 1/3, so the flux moves by at
most a third of it.  The supply layer's is the continuum solution's share of
the deposition from beyond the layer.  The reference and the supply-layer
run cannot reach the accelerated run's statistical error here (their costs
are in :data:`WINDOWS`); they are compared where they reach.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure as MplFigure

from pycolloid import foamfile
from pycolloid.physics import deposition as dep
from pycolloid.results import load_case, read_series, solver_cpu_times
from pycolloid.scene import Scene
from pycolloid.verify.attachment import (  # the middle 80 % downstream of the injection plane
    Stretch,
    adsorbed_positions,
    layer_transit,
    stretch,
)
from pycolloid.verify.common import (
    CaseJob,
    CaseRun,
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
from pycolloid.verify.leveque import STEADY, new_captures, poisson_error

NAME = "deposition_long"
TITLE = "Deposition at experimental time scales: 50 minutes of θ(t) against the continuum theory"
SPEC = "docs/deposition_theory.md; physics.md, Adsorption and surface coverage"

CASE = "deposition_long"
WALLS = ("bottom", "top")  # y = 0 and y = gap
TOLERANCE = 0.03  # each wall's mean flux against the continuum solution with interactions
MAX_ERROR = 0.01  # the Poisson error of each compared flux (full variant)
SIGMAS = 3.0  # quick variant, and run against run: or this many combined standard errors
BINS = 16  # along the compared stretch, for the flux figure
THEORY_POINTS = 81
THESIS_DT = 1e-4  # s

#: The runs: name -> (label, dotted scene overrides that switch accelerations off)
_NO_LAYER: dict[str, Any] = {"injection.supply_layer": None}
#: With the whole gap's 60,000 particles/s the two-way source moves the flow by more than the steadiness
#: criterion (1e-7 max|U| per step), so it would be solved at steady_dt throughout. A frozen flow takes up no
#: source, and its two-way particles move as one-way ones: the supply-layer run is one-way, frozen once steady.
_ONE_WAY: dict[str, Any] = {"physics.coupling": "oneWay"}
_SMALL_STEPS: dict[str, Any] = {"run.dt": THESIS_DT, "physics.sub_step_scale": None, "physics.brownian_bridge": None}
_SOLVED: dict[str, Any] = {"fluid.steady_dt": None, "fluid.solve_every_step": True}
RUNS: dict[str, tuple[str, dict[str, Any]]] = {
    "accelerated": ("all three accelerations (as shipped)", {}),
    "whole_gap": ("supply layer off", {**_NO_LAYER, **_ONE_WAY}),
    "small_steps": ("large steps off", _SMALL_STEPS),
    "reference": ("none (dt = 1e-4 s, whole gap, fluid solved every step)", {**_NO_LAYER, **_SMALL_STEPS, **_SOLVED}),
    # The reference's fluid alone: what solving the flow at every step costs (no particles)
    "fluid_only": ("the reference's fluid solve alone (no particles)",
                   {**_SMALL_STEPS, **_SOLVED, "injection": None}),
}


@dataclass(frozen=True)
class Window:
    """How long a run goes and how often it writes [s] (simulated)."""

    end: float
    write: float


#: Per variant and run: the end time and write interval.  The reference costs about 7 CPU minutes per
#: simulated second (measured) and the scene deposits about 30 particles/s per wall, so its own Poisson
#: error would reach 1 % only after some 300 s, days of CPU: it runs 5 s, for its cost and its flow field.
#: Without the supply layer 30 times more particles are tracked: 60 s, a few per cent on the flux.
WINDOWS = {
    True: {"accelerated": Window(3000.0, 150.0), "whole_gap": Window(60.0, 5.0),
           "small_steps": Window(100.0, 2.0), "reference": Window(5.0, 1.0), "fluid_only": Window(0.05, 0.05)},
    False: {"accelerated": Window(40.0, 10.0), "whole_gap": Window(0.2, 0.1),
            "small_steps": Window(0.4, 0.2), "reference": Window(0.04, 0.02), "fluid_only": Window(0.02, 0.02)},
}


def run_scene(name: str, full: bool) -> dict[str, Any]:
    """The TOML structure of one run: the shipped scene with its accelerations switched off, its window."""
    w = WINDOWS[full][name]
    over = {"run.end_time": w.end, "run.write_interval": w.write, "injection.end": w.end, **RUNS[name][1]}
    return scene_data(CASE, over if "injection" not in over else {k: v for k, v in over.items()
                                                                   if not k.startswith("injection.")})


def jobs(out_dir: Path, full: bool) -> list[CaseJob]:
    root = case_root(out_dir, NAME, full)
    return [CaseJob(name, run_scene(name, full), root / name) for name in RUNS]


# --------------------------------------------------------------------------
# Theory
# --------------------------------------------------------------------------


def transient(scene: Scene) -> float:
    """STEADY L/(γ δ(L)) [s]: the Lévêque layer's transit over the wall from the injection plane (0.1 % at x = L)."""
    return STEADY * layer_transit(scene)[0]


@dataclass
class Theory:
    """The steady fluxes [1/(m² s)] along both walls: continuum with interactions, and Lévêque of the same inlet."""

    x: np.ndarray
    continuum: dict[str, np.ndarray]
    leveque: np.ndarray

    def mean(self, wall: str, st: Stretch) -> float:
        return _mean_over(self.x, self.continuum[wall], st.x_lo, st.x_hi)

    def mean_leveque(self, st: Stretch) -> float:
        return _mean_over(self.x, self.leveque, st.x_lo, st.x_hi)

    def rate(self, wall: str, width: float, leveque: bool = False) -> float:
        """Particles per second deposited on the whole wall: width ∫ j dx."""
        j = self.leveque if leveque else self.continuum[wall]
        return float(width * np.trapezoid(j, self.x))


def _mean_over(x: np.ndarray, j: np.ndarray, lo: float, hi: float) -> float:
    inside = (x >= lo) & (x <= hi)
    return float(np.trapezoid(j[inside], x[inside]) / (x[inside][-1] - x[inside][0]))


def theory(scene: Scene) -> Theory:
    """The continuum solution (scene_deposition, the scene's whole-gap inflow) from just past the injection
    plane to the outlet; the stretch's end points are grid points."""
    inlet = dep.scene_inlet(scene)
    st = stretch(scene)
    length = scene.geometry.lengths[0]
    x = np.unique(np.concatenate([np.linspace(inlet.x2, length, 4 * THEORY_POINTS)[1:],
                                  np.linspace(st.x_lo, st.x_hi, THEORY_POINTS)]))
    r = dep.scene_deposition(scene, x)
    return Theory(x, {"bottom": r.bottom, "top": r.top}, r.leveque)


# --------------------------------------------------------------------------
# Measuring
# --------------------------------------------------------------------------

def cost_per_second(case_dir: Path) -> float:
    """Solver CPU seconds per simulated second over the second half of the run (the channel filled)."""
    t, cpu = solver_cpu_times(case_dir)
    if len(t) < 4:
        return math.nan
    half = t >= 0.5 * t[-1]
    i = int(np.argmax(half))
    return float((cpu[-1] - cpu[i]) / (t[-1] - t[i])) if t[-1] > t[i] else math.nan


@dataclass
class Measured:
    """One run's deposition: captures on each wall's compared stretch in its window, the flux along it."""

    name: str
    scene: Scene
    t0: float = math.nan  #: the window [s]: first write at or after the transient ...
    t1: float = math.nan  #: ... and the last write
    captures: dict[str, int] | None = None  #: on the compared stretch, in the window
    binned: dict[str, np.ndarray] | None = None  #: captures per bin of the stretch
    series: dict[str, np.ndarray] | None = None  #: time, theta and counts per wall (the deposition table)
    cost: float = math.nan  #: CPU s per simulated s
    cpu_time: float = math.nan
    wall_time: float = math.nan
    time_reached: float = math.nan
    note: str = ""

    @property
    def window(self) -> float:
        return self.t1 - self.t0

    def flux(self, wall: str) -> float:
        assert self.captures is not None
        return self.captures[wall] / (stretch(self.scene).area * self.window)

    def error(self, wall: str) -> float:
        """The relative Poisson error of the flux."""
        assert self.captures is not None
        return float(poisson_error(self.captures[wall]))

    def count_at(self, wall: str, t: float) -> int:
        """Particles adsorbed on the whole wall by time t (the deposition table's last step at or before t)."""
        assert self.series is not None
        times = self.series["time"]
        i = int(np.searchsorted(times, t * (1 + 1e-12), side="right")) - 1
        return int(self.series[f"{wall}_count"][i]) if i >= 0 else 0


def measure(m: Measured, case_dir: Path, edges: np.ndarray) -> None:
    """Fill in `m` from its case: the deposition table, the window's captures per wall and bin, the costs."""
    m.series = read_series(case_dir)
    t, cpu = solver_cpu_times(case_dir)
    m.time_reached = float(t[-1]) if len(t) else math.nan
    m.cpu_time = float(cpu[-1]) if len(cpu) else math.nan
    m.cost = cost_per_second(case_dir)
    if m.scene.injection is None:
        m.note = "no particles: the fluid solve's cost alone"
        return
    res = load_case(case_dir)
    after = res.times[res.times >= transient(m.scene) * (1 - 1e-9)]
    if len(after) < 2:
        m.note = (f"no window: the transient lasts {transient(m.scene):.3g} s, the run reached "
                  f"{m.time_reached:.4g} s (cost and flow field only)")
        return
    m.t0, m.t1 = float(after[0]), float(after[-1])
    new = new_captures(adsorbed_positions(res.at(m.t0)), adsorbed_positions(res.at(m.t1)))
    gap = m.scene.geometry.lengths[1]
    m.captures, m.binned = {}, {}
    for wall in WALLS:
        x = new[new[:, 1] < gap / 2, 0] if wall == "bottom" else new[new[:, 1] > gap / 2, 0]
        counts, _ = np.histogram(x, bins=edges)
        m.binned[wall] = counts
        m.captures[wall] = int(counts.sum())


def velocity_change(frozen_case: Path, solved_case: Path) -> float:
    """max |U_solved − U_frozen| / max |U_frozen| between the last writes of two cases on one mesh."""
    fields = []
    for case in (frozen_case, solved_case):
        last = max(load_case(case).times)
        folder = next(p for p in case.iterdir() if p.is_dir() and _is_time(p.name, last))
        _, f = foamfile.read_foam_file(folder / "U")
        fields.append(np.asarray(f["internalField"].values, dtype=float).reshape(-1, 3))
    frozen, solved = fields
    return float(np.max(np.linalg.norm(solved - frozen, axis=1)) / np.max(np.linalg.norm(frozen, axis=1)))


def _is_time(name: str, t: float) -> bool:
    try:
        return math.isclose(float(name), t, rel_tol=1e-9, abs_tol=1e-12)
    except ValueError:
        return False


# --------------------------------------------------------------------------
# The experiment
# --------------------------------------------------------------------------


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    todo = jobs(out_dir, full)
    runs = run_cases(todo, workers, say, resume)
    scene = Scene.from_dict(todo[0].scene)
    st = stretch(scene)
    edges = np.linspace(st.x_lo, st.x_hi, BINS + 1)
    got: dict[str, Measured] = {}
    for job in todo:
        r: CaseRun = runs[job.name]
        if not r.ok:
            result.check(f"{job.name}: the run finished", False, (r.error.splitlines() or ["failed"])[0][:200],
                         "the solver ran to its end time")
            continue
        m = Measured(job.name, Scene.from_dict(job.scene), wall_time=r.wall_time)
        measure(m, job.case_dir, edges)
        got[job.name] = m
    th = theory(scene)
    result.data["theory"] = {"x": th.x, "continuum": th.continuum, "leveque": th.leveque}
    _notes(result, scene, full)
    if "accelerated" in got and got["accelerated"].captures is not None:
        _against_theory(result, got["accelerated"], th, full)
    _supply_layer(result, scene)
    trade = _trade(result, got, todo, full)
    _runs_table(result, got, th)
    if trade:
        result.tables.append(trade)
    if "accelerated" in got:
        acc = got["accelerated"]
        result.data["accelerated"] = {"wall_time": acc.wall_time, "cpu_time": acc.cpu_time,
                                      "time_reached": acc.time_reached, "captures": acc.captures}
        if full:
            result.check("accelerated: wall time of the whole run", acc.wall_time <= 1800.0,
                         f"{acc.wall_time:.0f} s wall, {acc.cpu_time:.0f} s CPU for {acc.time_reached:.4g} s",
                         "<= 30 min for 3000 s (one core; a benchmark figure: the machine may be shared)",
                         required=False)
        if acc.series is not None:
            result.figures.append(Figure(_plot_theta(acc, th, out_dir / "figures" / "deposition_long_theta.png"),
                                         "Surface coverage θ(t) per wall over the run, beside the steady theory "
                                         "lines: the continuum solution with interactions and Lévêque's."))
        if acc.binned is not None:
            result.figures.append(Figure(_plot_flux(acc, th, edges, out_dir / "figures" / "deposition_long_flux.png"),
                                         "The deposition flux along each wall in the window (±1 Poisson standard "
                                         "error), the continuum solution with interactions and Lévêque's."))
    result.wall_time = time.perf_counter() - started
    return result


def _notes(result: ExperimentResult, scene: Scene, full: bool) -> None:
    w = WINDOWS[full]
    result.notes.append(
        "Runs: " + "; ".join(f"{name} ({RUNS[name][0]}): to {w[name].end:g} s, written every {w[name].write:g} s"
                             for name in RUNS) + ".")
    result.notes.append(
        f"Window: from the first write after the transient, {STEADY:g} L/(γ δ(L)) = {transient(scene):.3g} s, "
        "to the last write. Run against run, the particles adsorbed on each whole wall by the shorter run's end "
        "(the deposition table, every step) are compared: the same physics gives the same expected count at "
        "every time, the transient included.")
    if not full:
        result.notes.append("Quick variant: short runs; the flux is held to 3 % of the continuum solution or "
                            f"{SIGMAS:g} Poisson standard errors where larger. The full variant runs 3000 s.")


def _against_theory(result: ExperimentResult, acc: Measured, th: Theory, full: bool) -> None:
    st = stretch(acc.scene)
    for wall in WALLS:
        flux, err = acc.flux(wall), acc.error(wall)
        cont, lev = th.mean(wall, st), th.mean_leveque(st)
        dev = flux / cont - 1
        tol = TOLERANCE if full else max(TOLERANCE, SIGMAS * err)
        result.check(f"{wall} wall: mean flux over the middle 80 % against the continuum solution with interactions",
                     abs(dev) <= tol, f"{flux:.5g} 1/(m² s) = {1 + dev:.4f} × continuum ({cont:.5g}), ±{err:.2%}",
                     f"within {tol:.3g} relative", f"{acc.captures[wall] if acc.captures else 0} captures in "
                     f"{acc.t0:g}–{acc.t1:g} s; Lévêque {lev:.5g} (continuum/Lévêque {cont / lev:.4f})")
        result.check(f"{wall} wall: Poisson error of the compared flux", err < MAX_ERROR, f"{err:.3%}",
                     f"< {MAX_ERROR:.0%}", required=full)
        apart = abs(flux - lev) / (flux * err) if err > 0 else 0.0
        result.check(f"{wall} wall: the flux tells the interactions apart (distance from Lévêque in standard errors)",
                     apart > SIGMAS, f"{apart:.3g} σ ({flux / lev - 1:+.2%} from Lévêque)", f"> {SIGMAS:g} σ",
                     required=full)


def _supply_layer(result: ExperimentResult, scene: Scene) -> None:
    inj = scene.injection
    assert inj is not None and inj.supply_layer is not None
    top = inj.supply_layer + dep.scene_radius(scene)  # surfaces within b of a wall: centres within b + a
    share = dep.supply_layer_share(scene, top)
    worst = max(share.values())
    result.check("supply layer: share of each wall's deposition from beyond the layer (continuum solution)",
                 worst < 1e-3, ", ".join(f"{w} {v:.2g}" for w, v in share.items()), "< 1e-3",
                 f"b = {inj.supply_layer:.3g} m, {inj.supply_fraction:.4g} of the inflow; Lévêque's estimate "
                 f"(pycolloid.supply) {inj.supply_leak:.2g}")
    result.data["supply_share"] = share


def _count_effect(result: ExperimentResult, m: Measured, acc: Measured) -> str:
    """The accelerated run's whole-wall counts against run m's by the shorter run's end, per wall: a check each."""
    t = min(m.time_reached, acc.time_reached)
    parts = []
    for wall in WALLS:
        n_off, n_on = m.count_at(wall, t), acc.count_at(wall, t)
        sigma = math.sqrt(n_off + n_on)
        result.check(f"{m.name} against accelerated: {wall} wall count by t = {t:.4g} s",
                     abs(n_on - n_off) <= SIGMAS * sigma, f"{n_off} vs {n_on}",
                     f"within {SIGMAS:g} combined Poisson errors ({SIGMAS * sigma:.3g})", required=n_off + n_on > 0)
        parts.append(f"{wall} {n_off} → {n_on}" + (f" ({(n_on - n_off) / n_off:+.1%} ± {sigma / n_off:.1%})"
                                                    if n_off else ""))
    return f"by {t:.4g} s: " + ", ".join(parts)


def _trade(result: ExperimentResult, got: dict[str, Measured], todo: list[CaseJob], full: bool) -> Table | None:
    """Each acceleration's speed-up (CPU per simulated second, before → after) and its measured effect."""
    if "accelerated" not in got:
        return None
    acc = got["accelerated"]
    cost = {n: m.cost for n, m in got.items()}
    result.data["costs"] = cost
    rows: list[list[Any]] = []
    ref, small, fluid = (got.get(n) for n in ("reference", "small_steps", "fluid_only"))
    frozen_ref = cost["reference"] - cost["fluid_only"] if ref and fluid else math.nan
    if ref is not None:
        case = {j.name: j.case_dir for j in todo}
        dU = velocity_change(case["accelerated"], case["reference"])
        result.check("frozen flow: the velocity against the flow solved at every step (reference)", dU / 3 < 1e-3,
                     f"max|ΔU|/max|U| = {dU:.3g}", "Lévêque's flux goes as γ^(1/3): a third of it < 1e-3")
        result.data["velocity_change"] = dU
        rows.append(["steady flow frozen (dt = 1e-4 s, whole gap)", f"{fmt(ref.cost, 4)} → {fmt(frozen_ref, 4)}",
                     fmt(ref.cost / frozen_ref, 3), f"the flow moves by max|ΔU|/max|U| = {dU:.2g}: the flux by "
                     f"≤ {dU / 3:.2g}"])
    share = result.data.get("supply_share", {})
    if small is not None:
        rows.append(["supply layer (dt = 1e-4 s, frozen flow)", f"{fmt(frozen_ref, 4)} → {fmt(small.cost, 4)}",
                     fmt(frozen_ref / small.cost, 3), "beyond the layer: " + ", ".join(
                         f"{w} {v:.2g}" for w, v in share.items()) + " of the deposition (continuum)"])
        rows.append(["large steps (dt = 1e-4 → 0.02 s, supply layer, frozen flow)",
                     f"{fmt(small.cost, 4)} → {fmt(acc.cost, 4)}", fmt(small.cost / acc.cost, 3),
                     _count_effect(result, small, acc)])
    if "whole_gap" in got:
        wide = got["whole_gap"]
        rows.append(["supply layer at large steps (dt = 0.02 s, frozen flow)", f"{fmt(wide.cost, 4)} → "
                     f"{fmt(acc.cost, 4)}", fmt(wide.cost / acc.cost, 3), _count_effect(result, wide, acc)])
    if ref is not None:
        rows.append(["all three", f"{fmt(ref.cost, 4)} → {fmt(acc.cost, 4)}", fmt(ref.cost / acc.cost, 3),
                     _count_effect(result, ref, acc)])
    return Table("The trade: each acceleration's speed-up and its measured effect on the deposition",
                 ["acceleration", "CPU s per simulated s, without → with", "speed-up", "effect on the deposition"],
                 rows,
                 "Cost: solver CPU seconds per simulated second over the second half of each run; the frozen "
                 "reference's is the reference's less its fluid solve alone (a run without particles). Effect: "
                 "particles adsorbed on each whole wall by the shorter run's end, without → with, from the "
                 "deposition table, ± the combined Poisson error (a check each, within "
                 f"{SIGMAS:g} of them).")


def _runs_table(result: ExperimentResult, got: dict[str, Measured], th: Theory) -> None:
    rows = []
    for name, m in got.items():
        cells: list[Any] = [RUNS[name][0], fmt(m.scene.run.dt, 3), fmt(m.time_reached, 5), fmt(m.cpu_time, 4),
                            fmt(m.wall_time, 4)]
        for wall in WALLS:
            if m.captures is None:
                cells += ["—", "—"]
            else:
                ratio = m.flux(wall) / th.mean(wall, stretch(m.scene))
                cells += [m.captures[wall], f"{ratio:.4f} ± {m.error(wall):.2%}"]
        cells.append(m.note or (f"{m.t0:g}–{m.t1:g} s"))
        rows.append(cells)
    result.tables.append(Table(
        "The runs: deposition on the middle 80 % of each wall in the window, against the continuum solution",
        ["run (accelerations off)", "dt [s]", "reached [s]", "CPU [s]", "wall [s]", "bottom captures",
         "bottom flux / continuum", "top captures", "top flux / continuum", "window"], rows,
        "Flux: captures / (stretch area × window); ± its Poisson error 1/sqrt(N). CPU: the solver's own; wall: "
        "the case's run time (one core per run, on a possibly shared machine)."))


def _plot_theta(acc: Measured, th: Theory, path: Path) -> str:
    assert acc.series is not None
    path.parent.mkdir(parents=True, exist_ok=True)
    g = acc.scene.geometry.lengths
    area = g[0] * g[2]
    a = dep.scene_radius(acc.scene)
    fig = MplFigure(figsize=(10, 4.2))
    axes = fig.subplots(1, 2, sharey=True)
    t = acc.series["time"]
    for ax, wall in zip(axes, WALLS):
        ax.plot(t / 60, acc.series[f"{wall}_coverage"], color="k", lw=1.4, label="simulated")
        for leveque, style, label in ((False, "--", "continuum with interactions"), (True, ":", "Lévêque")):
            rate = th.rate(wall, g[2], leveque)
            ax.plot(t / 60, math.pi * a * a * rate * t / area, style, lw=1.2, label=label)
        ax.set_title(f"{wall} wall", fontsize=9)
        ax.set_xlabel("t [min]")
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("surface coverage θ = Σ πa² / wall area")
    fig.suptitle("Deposition over 50 minutes: d = 0.5 µm, Gregory + LSA at 0.1 M, Brownian motion and Brenner's "
                 "wall hydrodynamics", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))


def _plot_flux(acc: Measured, th: Theory, edges: np.ndarray, path: Path) -> str:
    assert acc.binned is not None
    path.parent.mkdir(parents=True, exist_ok=True)
    st = stretch(acc.scene)
    width = st.width
    centres = 0.5 * (edges[1:] + edges[:-1])
    fig = MplFigure(figsize=(10, 4.2))
    axes = fig.subplots(1, 2, sharey=True)
    for ax, wall in zip(axes, WALLS):
        n = acc.binned[wall]
        flux = n / (np.diff(edges) * width * acc.window)
        ax.errorbar(centres * 1e3, flux, yerr=flux * np.minimum(poisson_error(n), 1.0), fmt="o", ms=3, color="k",
                    capsize=2, label=f"simulated, {acc.t0:g}–{acc.t1:g} s")
        ax.plot(th.x * 1e3, th.continuum[wall], "-", lw=1.2, label="continuum with interactions")
        ax.plot(th.x * 1e3, th.leveque, ":", lw=1.2, label="Lévêque")
        ax.set_xlim(edges[0] * 1e3 * 0.9, edges[-1] * 1e3 * 1.02)
        ax.set_ylim(0, 1.5 * float(np.max(flux)) if np.max(flux) > 0 else None)  # the theory is singular at the inlet
        ax.set_title(f"{wall} wall", fontsize=9)
        ax.set_xlabel("x [mm]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("deposition flux [1/(m² s)]")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
