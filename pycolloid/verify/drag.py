"""Drag: terminal velocity against Stokes (Eq. 6.4), with Richardson extrapolation.

One particle (d = 0.1, 1, 10 um; rho_p = 2650, rho = 1050, nu = 0.9e-6)
released at rest in the centre of a closed 1 mm cube, on meshes of 10^3,
20^3 and 40^3 cells.  The grid study follows Celik et al. (2008),
"Procedure for estimation and reporting of uncertainty due to
discretization in CFD applications", J. Fluids Eng. 130, 078001: apparent
order p by fixed-point iteration (valid for non-constant refinement ratios),
extrapolated value phi_ext, approximate relative error e_a, extrapolated
relative error e_ext and the fine-grid convergence index GCI_fine with
Fs = 1.25.

Three couplings are run:

- one-way (the thesis's drag test, Table 6.3): the fluid stays at rest, the
  particle sees U_f = 0 on every mesh, so the three meshes give the same
  velocity and GCI_fine = 0.  This is the acceptance test of Eq. 6.4.
- two-way with the self-induced velocity removed (``selfInducedVelocity
  discreteGreen``, the default): the particle's drag is returned to its cell
  (physics.md, Two-way coupling) and the disturbance its own impulse history makes at its position
  (the discrete Green's function of the solver's operators, sampled with its
  interpolation weights; docs/particleProperties.md) is subtracted from the
  fluid velocity the drag sees.  Required: within 1 % of Eq. 6.4 for every
  d/dx <= 0.4 on the uniform meshes, within 2 % on the graded one.
- two-way uncorrected (``selfInducedVelocity none``): the particle is carried
  by its own disturbance, an error of order d/dx that grows with
  refinement; reported beside.

Two more geometries, both two-way, with and without the correction: the
20^3 cube graded by an expansion ratio of 4 along each axis (the particle's
cell is then neither cubic nor of the mean size), and a 10 um particle
settling parallel to a wall, 75 um from it, in a closed square channel
(Brenner's hindered drag on), against u_t / lambda_par(h/a).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure as MplFigure
from matplotlib.ticker import NullLocator

from pycolloid import physics
from pycolloid.results import load_case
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

NAME = "drag"
TITLE = "Terminal velocity against Stokes (Eq. 6.4) with a grid-convergence study"
SPEC = "physics.md, Verification: drag, Eq. 6.4; Celik et al. 2008"

DIAMETERS = {"0p1um": 0.1e-6, "1um": 1e-6, "10um": 10e-6}
MESHES = (10, 20, 40)  # cells per side: coarse, medium, fine
BOX = 1e-3  # m
RTOL = 1e-3  # acceptance: 0.1 % on the finest mesh
TWO_WAY_RTOL = 0.01  # two-way with the correction, uniform meshes, d/dx <= 0.4
GRADED_RTOL = 0.02  # ... on the graded mesh
MAX_D_OVER_DX = 0.4
GRADED_CELLS, GRADING = 20, (4.0, 4.0, 4.0)
#: Couplings run on every mesh: (label, scene overrides)
COUPLINGS = {
    "oneWay": {"physics.coupling": "oneWay"},
    "twoWay": {"physics.coupling": "twoWay", "physics.self_induced_velocity": "discreteGreen"},
    "twoWayUncorrected": {"physics.coupling": "twoWay", "physics.self_induced_velocity": "none"},
}
#: The particle beside a wall: a closed square channel 0.5 mm across on 10^3 cells, the particle's centre
#: WALL_GAP from the wall x = 0, settling along it (-z)
WALL_D, WALL_GAP, WALL_BOX, WALL_CELLS = 10e-6, 75e-6, 5e-4, 10
FS = 1.25  # Celik's factor of safety for three grids


# --------------------------------------------------------------------------
# Richardson extrapolation (Celik et al. 2008)
# --------------------------------------------------------------------------


@dataclass
class GridConvergence:
    """Celik et al. (2008) three-grid study of one quantity; index 1 is the finest grid."""

    phi1: float
    phi2: float
    phi3: float
    h1: float
    h2: float
    h3: float
    r21: float
    r32: float
    convergence: str  #: "grid-independent", "monotonic", "oscillatory", "divergent", "oscillatory divergent", ...
    R: float | None  #: convergence ratio eps21/eps32 (0 < R < 1: monotonic convergence)
    p: float | None  #: apparent order
    phi_ext: float | None  #: extrapolated value phi_ext^21
    e_a: float  #: approximate relative error |phi1 - phi2| / |phi1|
    e_ext: float | None  #: extrapolated relative error |phi_ext - phi1| / |phi_ext|
    gci_fine: float | None  #: Fs e_a / (r21^p - 1)
    iterations: int
    note: str

    def to_dict(self) -> dict[str, object]:
        return asdict(self)


def richardson(phi1: float, phi2: float, phi3: float, h1: float, h2: float, h3: float, fs: float = FS,
               same: float = 1e-14, tol: float = 1e-14, max_iter: int = 200) -> GridConvergence:
    """Celik et al. (2008), Eqs. 1-7, for solutions phi on grids of size h (h1 < h2 < h3).

    The apparent order p solves p = |ln|eps32/eps21| + q(p)| / ln r21 with
    q(p) = ln((r21^p - s)/(r32^p - s)), s = sign(eps32/eps21), by fixed-point
    iteration from q = 0.  Differences below ``same`` relative to |phi1| count
    as zero: three equal solutions are grid-independent (e_a = e_ext = GCI = 0,
    p undefined).  For divergent or oscillatory data the numbers are still
    computed, and ``convergence`` says they are not an error band.
    """
    if not h1 < h2 < h3:
        raise ValueError(f"grid sizes must satisfy h1 < h2 < h3, got {h1:g}, {h2:g}, {h3:g}")
    r21, r32 = h2 / h1, h3 / h2
    scale = max(abs(phi1), 1e-300)
    eps21, eps32 = phi2 - phi1, phi3 - phi2
    z21, z32 = abs(eps21) <= same * scale, abs(eps32) <= same * scale
    e_a = abs(eps21) / scale
    base = {"phi1": phi1, "phi2": phi2, "phi3": phi3, "h1": h1, "h2": h2, "h3": h3, "r21": r21, "r32": r32}
    if z21 and z32:
        return GridConvergence(**base, convergence="grid-independent", R=None, p=None, phi_ext=phi1, e_a=e_a,
                               e_ext=0.0, gci_fine=0.0, iterations=0,
                               note=f"the three grids agree to {same:g} relative: no discretisation error to "
                                    "extrapolate; GCI_fine = 0")
    if z21:
        return GridConvergence(**base, convergence="fine grids identical", R=0.0, p=None, phi_ext=phi1, e_a=e_a,
                               e_ext=0.0, gci_fine=0.0, iterations=0,
                               note="the fine and medium grids agree (eps21 = 0): p is unbounded, GCI_fine = 0")
    if z32:
        return GridConvergence(**base, convergence="divergent", R=math.inf, p=None, phi_ext=None, e_a=e_a,
                               e_ext=None, gci_fine=None, iterations=0,
                               note="the medium and coarse grids agree but the fine grid differs: no apparent order")
    R = eps21 / eps32
    s = 1.0 if R > 0 else -1.0
    kind = ("monotonic" if 0 < R < 1 else "oscillatory" if -1 < R < 0 else
            "divergent" if R >= 1 else "oscillatory divergent")
    log_ratio = math.log(abs(eps32 / eps21))
    p, iterations = abs(log_ratio) / math.log(r21), 0
    for iterations in range(1, max_iter + 1):  # noqa: B007 -- the count is reported
        a, b = r21**p - s, r32**p - s
        q = math.log(a / b) if a > 0 and b > 0 else 0.0
        new = abs(log_ratio + q) / math.log(r21)
        if abs(new - p) <= tol * max(1.0, abs(new)):
            p = new
            break
        p = new
    rp = r21**p
    phi_ext = (rp * phi1 - phi2) / (rp - 1)
    e_ext = abs((phi_ext - phi1) / phi_ext) if phi_ext != 0 else math.inf
    gci = fs * e_a / (rp - 1)
    note = "" if kind == "monotonic" else (
        f"{kind} (R = eps21/eps32 = {R:.3g}): Celik's p, phi_ext and GCI are computed but are no error band; "
        "the solution is not in the asymptotic range")
    return GridConvergence(**base, convergence=kind, R=R, p=p, phi_ext=phi_ext, e_a=e_a, e_ext=e_ext, gci_fine=gci,
                           iterations=iterations, note=note)


# --------------------------------------------------------------------------
# The experiment
# --------------------------------------------------------------------------


def _variant_settings(full: bool) -> dict[str, dict[str, float]]:
    """Per coupling: simulated time and write interval."""
    # Fluid at rest (solveFluid auto skips the fluid): cheap on every mesh.  Two-way: the fluid solve on
    # 40^3 costs ~0.3 s per step; the quick variant runs 150 steps (the corrected error on 40^3 at
    # d/dx = 0.4 is +1.7 % at 50 steps, +0.9 % at 150: the estimate lags the solver's response in the
    # first steps), the full one 1000 (the particle's own disturbance has then spread over several cells
    # of every mesh)
    one = {"end_time": 0.01 if full else 2e-3, "write_interval": 100 if full else 20}
    two = {"end_time": 0.01 if full else 1.5e-3, "write_interval": 100 if full else 50}
    return {"oneWay": one, "twoWay": two, "twoWayUncorrected": two}


def _overrides(coupling: str, settings: dict[str, dict[str, float]]) -> dict[str, object]:
    return {**COUPLINGS[coupling], "run.end_time": settings[coupling]["end_time"],
            "run.write_interval": settings[coupling]["write_interval"]}


def _wall_scene(coupling: str, settings: dict[str, dict[str, float]]) -> dict[str, object]:
    """A particle settling along -z beside the wall x = 0 of a closed square channel of fluid at rest.

    The channel's ends are walls too: an open periodic channel would let the particle's weight drive a mean
    flow through it (no return flow), which is not the drag being tested.
    """
    centre = [WALL_GAP, WALL_BOX / 2 + 6.25e-6, WALL_BOX / 2 + 6.25e-6]
    return scene_data("drag_d10um_m10", {
        **_overrides(coupling, settings),
        "description": f"drag beside a wall: d = {WALL_D:g} m, centre {WALL_GAP:g} m from the wall x = 0",
        "geometry.lengths": [WALL_BOX] * 3,
        "mesh.cells": [WALL_CELLS] * 3,
        "particles.list": [{"position": centre, "diameter": WALL_D, "velocity": [0.0, 0.0, 0.0]}],
        "physics.wall_hydrodynamics": "Brenner",
    })


def jobs(out_dir: Path, full: bool) -> list[CaseJob]:
    out = []
    settings = _variant_settings(full)
    root = case_root(out_dir, NAME, full)
    for coupling in COUPLINGS:
        for label in DIAMETERS:
            for n in MESHES:
                case = f"drag_d{label}_m{n}"
                out.append(CaseJob(f"{coupling}/{case}", scene_data(case, _overrides(coupling, settings)),
                                   root / coupling / case))
            if coupling == "oneWay":
                continue
            case = f"drag_d{label}_m{GRADED_CELLS}"
            out.append(CaseJob(f"{coupling}/graded_d{label}",
                               scene_data(case, {**_overrides(coupling, settings), "mesh.grading": list(GRADING)}),
                               root / coupling / f"graded_d{label}"))
        if coupling != "oneWay":
            out.append(CaseJob(f"{coupling}/wall", _wall_scene(coupling, settings), root / coupling / "wall"))
    # The longest first, so that the two cores stay busy to the end
    out.sort(key=lambda j: (j.scene["physics"]["coupling"] == "twoWay") * math.prod(j.scene["mesh"]["cells"]),
             reverse=True)  # (both two-way variants: the uncorrected one reads coupling = "twoWay" too)
    return out


def _terminal(runs: dict, by_name: dict, name: str, result: ExperimentResult) -> tuple[float, np.ndarray] | None:
    """|u_z| and the velocity of the last write of a run, or None (and a failed check) if it did not finish."""
    r = runs[name]
    if not r.ok:
        result.check(f"{name}: run", False, r.error, "the run finishes")
        return None
    u = load_case(by_name[name].case_dir)[-1].U[0]
    return abs(float(u[2])), u


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    settings = _variant_settings(full)
    todo = jobs(out_dir, full)
    runs = run_cases(todo, workers, say, resume)
    by_name = {j.name: j for j in todo}
    velocity_rows, gci_rows, compare_rows, curves = [], [], [], {}
    errors: dict[tuple[str, str, str], float] = {}
    for coupling in COUPLINGS:
        for label, d in DIAMETERS.items():
            first = by_name[f"{coupling}/drag_d{label}_m{MESHES[0]}"].scene
            rho_p, rho, nu = first["particles"]["rho_p"], first["fluid"]["rho"], first["fluid"]["nu"]
            g = abs(float(first["fluid"]["gravity"][2]))
            u_t = physics.stokes_terminal_velocity(d, rho_p, rho, nu, g)
            phis, walls = {}, {}
            for n in MESHES:
                name = f"{coupling}/drag_d{label}_m{n}"
                found = _terminal(runs, by_name, name, result)
                if found is None:
                    continue
                phis[n], u = found
                walls[n] = runs[name].wall_time
                errors[(coupling, label, f"{n}³")] = phis[n] / u_t - 1
                velocity_rows.append([coupling, fmt(d * 1e6, 3), f"{n}³", fmt(d * n / BOX, 3), fmt(u_t, 7),
                                      fmt(phis[n], 7), fmt(phis[n] / u_t - 1, 3),
                                      fmt(float(np.hypot(u[0], u[1])), 2), fmt(walls[n], 3)])
                if coupling == "twoWay" and d * n / BOX <= MAX_D_OVER_DX * (1 + 1e-12):
                    err = phis[n] / u_t - 1
                    result.check(f"twoWay corrected, d = {d * 1e6:g} µm, {n}³ (d/dx = {d * n / BOX:.3g}): "
                                 "terminal velocity vs Eq. 6.4", abs(err) <= TWO_WAY_RTOL, err,
                                 f"|u/u_Stokes - 1| <= {TWO_WAY_RTOL:g}")
            key = f"{coupling}_d{label}"
            result.data[key] = {"d": d, "stokes": u_t, "velocity": {str(n): v for n, v in phis.items()},
                                "wall_time": {str(n): v for n, v in walls.items()}, "coupling": coupling}
            curves[(coupling, d)] = (u_t, phis)
            if coupling != "oneWay":
                graded = f"{coupling}/graded_d{label}"
                found = _terminal(runs, by_name, graded, result)
                if found is not None:
                    err = found[0] / u_t - 1
                    errors[(coupling, label, "graded")] = err
                    result.data[key]["graded"] = found[0]
                    if coupling == "twoWay":
                        result.check(f"twoWay corrected, d = {d * 1e6:g} µm, graded {GRADED_CELLS}³ "
                                     f"(expansion {GRADING[0]:g}): terminal velocity vs Eq. 6.4",
                                     abs(err) <= GRADED_RTOL, err, f"|u/u_Stokes - 1| <= {GRADED_RTOL:g}")
            if len(phis) < len(MESHES):
                continue
            if coupling == "oneWay":
                err = phis[MESHES[-1]] / u_t - 1
                result.check(f"oneWay, d = {d * 1e6:g} µm: terminal velocity on {MESHES[-1]}³ vs Eq. 6.4",
                             abs(err) <= RTOL, err, f"|u/u_Stokes - 1| <= {RTOL:g}")
            h = [BOX / n for n in reversed(MESHES)]  # fine first
            gc = richardson(phis[MESHES[2]], phis[MESHES[1]], phis[MESHES[0]], h[0], h[1], h[2])
            result.data[key]["richardson"] = gc.to_dict()
            gci_rows.append([coupling, fmt(d * 1e6, 3), fmt(gc.phi1, 7), fmt(gc.phi2, 7), fmt(gc.phi3, 7),
                             gc.convergence, fmt(gc.p, 4), fmt(gc.phi_ext, 7), fmt(gc.e_a, 3), fmt(gc.e_ext, 3),
                             fmt(gc.gci_fine, 3), gc.note])
    _wall_results(runs, by_name, result, errors)
    for label, d in DIAMETERS.items():
        for mesh in [f"{n}³" for n in MESHES] + ["graded"]:
            if (("twoWay", label, mesh) in errors) or (("twoWayUncorrected", label, mesh) in errors):
                compare_rows.append([fmt(d * 1e6, 3), mesh, fmt(errors.get(("twoWay", label, mesh)), 3),
                                     fmt(errors.get(("twoWayUncorrected", label, mesh)), 3)])
    if ("twoWay", "wall", "wall") in errors or ("twoWayUncorrected", "wall", "wall") in errors:
        compare_rows.append([fmt(WALL_D * 1e6, 3), "beside a wall (vs u_t/λ∥)",
                             fmt(errors.get(("twoWay", "wall", "wall")), 3),
                             fmt(errors.get(("twoWayUncorrected", "wall", "wall")), 3)])
    result.tables.append(Table(
        "Two-way coupling: relative error of the terminal velocity with and without the self-induced-velocity "
        "correction",
        ["d [µm]", "mesh", "corrected (discreteGreen)", "uncorrected (none)"],
        compare_rows,
        f"Simulated time {settings['twoWay']['end_time']:g} s at dt = 1e-5 s; graded: {GRADED_CELLS}³, "
        f"expansion ratio {GRADING[0]:g} along each axis.",
    ))
    result.tables.append(Table(
        "Terminal velocity (m/s) on each mesh against Eq. 6.4",
        ["coupling", "d [µm]", "mesh", "d/dx", "Eq. 6.4", "simulated |u_z|", "relative error", "|u_xy| [m/s]",
         "wall time [s]"],
        velocity_rows,
        f"Simulated time {settings['oneWay']['end_time']:g} s (one-way) and {settings['twoWay']['end_time']:g} s "
        "(two-way) at dt = 1e-5 s; the velocity of the last write.",
    ))
    result.tables.append(Table(
        f"Grid convergence (Celik et al. 2008, Fs = {FS}): grids 1, 2, 3 = {MESHES[2]}³, {MESHES[1]}³, {MESHES[0]}³, "
        "refinement ratio 2",
        ["coupling", "d [µm]", "φ₁ (fine)", "φ₂", "φ₃ (coarse)", "convergence", "p", "φ_ext", "e_a²¹", "e_ext²¹",
         "GCI_fine²¹", "note"],
        gci_rows,
    ))
    result.notes.append(
        "One-way coupling: the fluid stays at rest and the particle sees U_f = 0 on every "
        "mesh, so the mesh cannot matter (GCI_fine = 0), and nothing of the 1 mm cube's walls reaches the particle "
        "at its centre (no hydrodynamic wall correction acts here; Lorentz's first-order one, (9/8) a/l with "
        "l = 500 µm, would be 0.011 %, 0.11 % and 1.1 % for d = 0.1, 1 and 10 µm)."
    )
    result.notes.append(
        "Two-way coupling: uncorrected, the particle's own disturbance of the cell it sits in is interpolated back "
        "to it, an error of order d/dx that grows with refinement and depends on where in its cell the particle "
        "is (the drag scenes start it 6.25 µm from the cube's centre, a vertex of the 10³, 20³ and 40³ meshes). "
        "The correction removes that disturbance; what remains is the part of the disturbance the closed cube "
        "itself confines, which grows as it reaches the walls (about 0.3 s for the whole cube)."
    )
    if curves:
        result.figures.append(Figure(_plot(curves, out_dir / "figures" / "drag.png"),
                                     "Relative error of the terminal velocity against the cells per side of the cube."))
    result.wall_time = time.perf_counter() - started
    return result


def _wall_results(runs: dict, by_name: dict, result: ExperimentResult,
                  errors: dict[tuple[str, str, str], float]) -> None:
    """The particle beside a wall: u_t / lambda_par(h/a) with Brenner's hindered drag on (reported)."""
    for coupling in ("twoWay", "twoWayUncorrected"):
        name = f"{coupling}/wall"
        if name not in by_name:
            continue
        found = _terminal(runs, by_name, name, result)
        if found is None:
            continue
        scene = by_name[name].scene
        rho_p, rho, nu = scene["particles"]["rho_p"], scene["fluid"]["rho"], scene["fluid"]["nu"]
        a = WALL_D / 2
        lam = float(physics.wall_drag_parallel((WALL_GAP - a) / a))
        expected = physics.stokes_terminal_velocity(WALL_D, rho_p, rho, nu, 9.81) / lam
        err = found[0] / expected - 1
        errors[(coupling, "wall", "wall")] = err
        result.data[f"{coupling}_wall"] = {"d": WALL_D, "centre_to_wall": WALL_GAP, "lambda_par": lam,
                                           "expected": expected, "velocity": found[0]}
        if coupling == "twoWay":
            result.check(f"twoWay corrected, d = {WALL_D * 1e6:g} µm, centre {WALL_GAP * 1e6:g} µm from a wall: "
                         "terminal velocity vs u_t/λ∥(h/a)", abs(err) <= GRADED_RTOL, err,
                         f"|u λ∥/u_Stokes - 1| <= {GRADED_RTOL:g}",
                         "The wall's image of the particle's own source is removed with it (the hindrance is in "
                         "λ∥); reported, not required.", required=False)


def _plot(curves: dict[tuple[str, float], tuple[float, dict[int, float]]], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(7, 4.2))
    ax = fig.add_subplot(1, 1, 1)
    floor = 1e-16
    for (coupling, d), (u_t, phis) in curves.items():
        if not phis:
            continue
        n = sorted(phis)
        err = [max(abs(phis[k] / u_t - 1), floor) for k in n]
        ax.plot(n, err, marker={"oneWay": "o", "twoWay": "s"}.get(coupling, "^"),
                ls={"oneWay": "-", "twoWay": "--"}.get(coupling, ":"),
                label=f"{coupling}, d = {d * 1e6:g} µm")
    ax.axhline(RTOL, color="k", lw=0.8, ls=":", label="0.1 % tolerance (one-way)")
    ax.axhline(TWO_WAY_RTOL, color="grey", lw=0.8, ls=":", label="1 % tolerance (two-way corrected)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xticks(list(MESHES))
    ax.set_xticklabels([str(m) for m in MESHES])
    ax.set_xlabel("cells per side")
    ax.set_ylabel("|u / u_Stokes − 1| (floored at 1e-16)")
    ax.set_title("Drag (physics.md, Verification: drag): terminal velocity error", fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
