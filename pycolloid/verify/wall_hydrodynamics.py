"""The hydrodynamic wall corrections λ⊥, λ∥ and f* against h/a, and what the particles do with them.

1. The compiled ``wallHydrodynamicsTable`` utility (the solver's own
   ``wallHydrodynamicsModel`` code, model Brenner, no cutoff) tabulates
   λ⊥, λ∥, the shear-flow force factor f* and dλ⊥/d(h/a) over
   1e-3 <= h/a <= 1e3 (and a few points closer to contact).  Checks: each
   equals :mod:`pycolloid.physics` to 1e-12 relative; the solver's fast λ⊥
   is within 0.5 % of Brenner's (1961) exact series
   (:func:`pycolloid.physics.brenner_series`); near contact λ⊥·h/a -> 1
   (lubrication); λ∥ within 1 % of O'Neill's exact values and f* of
   Goldman, Cox & Brenner's (1967) table; λ∥ tends to GCB's lubrication form
   near contact and to Faxén's series far away.
2. Spheres settling under gravity (10 µm, ρp = 2650, no DLVO, no Brownian
   motion) at h/a = 0.01 .. 100 above a wall: after 3 steps of 60 τp each
   approaches it at u_Stokes/λ⊥(h/a) and slides along it (gravity parallel
   to the wall) at u_Stokes/λ∥(h/a), within 1 %.
3. Brownian spheres (1 µm, ρp = 2650) between two walls, started uniformly
   over three sedimentation lengths: with the drift dD⊥/dz of the hindered
   diffusion they reach the barometric height distribution (KS distance
   < 0.05, mean height within 5 %); without it (a switch of this
   demonstration, not a scene key) they pile up at the wall.

The scenes are those of tests/test_wall_hydrodynamics.py; the runs take
seconds, so both variants are the same.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure as MplFigure
from numpy.typing import ArrayLike

from pycolloid import foamfile, physics
from pycolloid.foamenv import run_tool
from pycolloid.results import Particles, load_case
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
)

NAME = "wall_hydrodynamics"
TITLE = "Wall hydrodynamics: λ⊥ and λ∥ against h/a"
SPEC = "physics.md, Verification: wall hydrodynamics"

#: h/a of the curves (1e-3 .. 1e3), the table rows, and points closer to contact.
X_RANGE = np.geomspace(1e-3, 1e3, 601)
X_TABLE = (1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3)
X_CONTACT = (1e-7, 1e-6, 1e-5, 1e-4)
SAME = 1e-12  #: solver = pycolloid.physics, relative
PERP_TOL = 5e-3  #: fast λ⊥ against Brenner's series
TABLE_TOL = 1e-2  #: λ∥, f* against the published values
SETTLE_TOL = 1e-2  #: u λ / u_Stokes - 1

NU, RHO = 0.9e-6, 1000.0
LATERAL_CYCLIC = {"xmin": "cyclic", "xmax": "cyclic", "ymin": "cyclic", "ymax": "cyclic"}
X_SETTLE = np.geomspace(0.01, 100, 13)  # h/a of the settling spheres
D_SETTLE, RHO_P_SETTLE = 10e-6, 2650.0  # u_Stokes = 0.1 mm/s, Re = 1e-3, tau_p = 16 us << dt
D_B, RHO_P_B = 1e-6, 2650.0  # sedimentation length 0.486 um, about the radius
ELL = physics.sedimentation_length(D_B / 2, RHO_P_B, RHO, 9.81)
HEIGHT = 3 * ELL  # range of the centre: box height minus d
EQUILIBRATED = 3.0  # s: heights pooled from here on (about 6 relaxation times l^2/D)


# --------------------------------------------------------------------------
# The corrections, from the compiled utility
# --------------------------------------------------------------------------


def solver_table(case: Path, x: np.ndarray) -> dict[str, np.ndarray]:
    """λ⊥, λ∥, f*, dλ⊥/dx at gap ratios x from the wallHydrodynamicsTable utility (model Brenner, no cutoff)."""
    (case / "system").mkdir(parents=True, exist_ok=True)
    (case / "constant").mkdir(exist_ok=True)
    foamfile.write_foam_file(case / "system" / "controlDict",
                             {"application": "wallHydrodynamicsTable", "startFrom": "startTime", "startTime": 0,
                              "stopAt": "endTime", "endTime": 1, "deltaT": 1, "writeControl": "timeStep",
                              "writeInterval": 1}, location="system")
    foamfile.write_foam_file(case / "constant" / "particleProperties",
                             {"wallHydrodynamics": {"model": foamfile.Word("Brenner")}}, location="constant")
    run_tool(["wallHydrodynamicsTable", "-x", "(" + " ".join(repr(float(v)) for v in x) + ")"], case,
             "wallHydrodynamicsTable")
    table = np.loadtxt(case / "postProcessing" / "wallHydrodynamicsTable" / "table.dat", comments="#", ndmin=2)
    return {"x": table[:, 0], "perp": table[:, 1], "par": table[:, 2], "shear": table[:, 3], "dperp": table[:, 4]}


def _max_rel(a: ArrayLike, b: ArrayLike) -> tuple[float, int]:
    """(max |a/b - 1|, index of it)."""
    rel = np.abs(np.asarray(a) / np.asarray(b) - 1)
    i = int(np.argmax(rel))
    return float(rel[i]), i


def _corrections(result: ExperimentResult, out_dir: Path, full: bool) -> dict[str, Any]:
    x = np.unique(np.concatenate([X_RANGE, X_TABLE, X_CONTACT]))
    tab = solver_table(case_root(out_dir, NAME, full) / "table", x)
    if not np.array_equal(tab["x"], x):
        raise RuntimeError("wallHydrodynamicsTable did not return the gap ratios it was given")
    ref = {"perp": physics.wall_drag_normal(x), "par": physics.wall_drag_parallel(x),
           "shear": physics.wall_shear_force_factor(x), "dperp": physics.wall_drag_normal_derivative(x)}
    names = {"perp": "λ⊥", "par": "λ∥", "shear": "shear factor f*", "dperp": "dλ⊥/d(h/a)"}
    same = {}
    for key, label in names.items():
        err, i = _max_rel(tab[key], ref[key])
        same[key] = err
        result.check(f"solver {label} = pycolloid.physics", err <= SAME, err, f"<= {SAME:g} relative",
                     f"max over {len(x)} h/a from {x[0]:g} to {x[-1]:g}, at h/a = {x[i]:.4g}")
    in_range = (x >= 1e-3 * (1 - 1e-12)) & (x <= 1e3 * (1 + 1e-12))
    xr = x[in_range]
    series = np.asarray(physics.brenner_series(xr))
    perp = tab["perp"][in_range]
    perp_err, i = _max_rel(perp, series)
    result.check("fast λ⊥ (solver) within 0.5 % of Brenner's (1961) exact series over 1e-3 <= h/a <= 1e3",
                 perp_err <= PERP_TOL, perp_err, f"<= {PERP_TOL:g} relative", f"max at h/a = {xr[i]:.4g}")
    near = x <= 1e-3 * (1 + 1e-12)
    lub = tab["perp"][near] * x[near]
    lub_dev = np.abs(lub - 1)
    falls = bool(np.all(np.diff(lub_dev) > 0))  # x ascending: closer to 1 the closer to contact
    result.check("near contact λ⊥·h/a -> 1 (lubrication)", lub_dev[x[near] == 1e-3][0] <= 5e-3 and falls
                 and lub_dev[0] <= 1e-5, float(lub_dev[0]),
                 "|λ⊥·h/a - 1| <= 5e-3 at h/a = 1e-3, <= 1e-5 at 1e-7, falling towards contact",
                 "; ".join(f"h/a = {xi:g}: {v:.3g}" for xi, v in zip(x[near], lub_dev)))
    par_tab = np.array(physics.GCB_PARALLEL_TABLE)
    shear_tab = np.array(physics.GCB_SHEAR_TABLE)
    par_err, i = _max_rel(physics.wall_drag_parallel(par_tab[:, 0]), par_tab[:, 1])
    result.check("λ∥ (solver's closed form) within 1 % of O'Neill's (1964) exact values at GCB's (1967) points",
                 par_err <= TABLE_TOL, par_err, f"<= {TABLE_TOL:g} relative",
                 f"{len(par_tab)} points, max at h/a = {par_tab[i, 0]:.4g}; the solver equals this closed form")
    shear_err, i = _max_rel(physics.wall_shear_force_factor(shear_tab[:, 0] - 1), shear_tab[:, 1])
    result.check("f* (solver's closed form) within 1 % of Goldman, Cox & Brenner's (1967, Part II) table",
                 shear_err <= TABLE_TOL, shear_err, f"<= {TABLE_TOL:g} relative",
                 f"{len(shear_tab)} points, max at z/a = {shear_tab[i, 0]:.6g}")
    small = x <= 1e-2 * (1 + 1e-12)
    lub_par_err, i = _max_rel(tab["par"][small], physics.gcb_parallel_lubrication(x[small]))
    result.check("λ∥ near contact: GCB lubrication -(8/15) ln(h/a) + 0.9588 within 1 % for h/a <= 1e-2",
                 lub_par_err <= TABLE_TOL, lub_par_err, f"<= {TABLE_TOL:g} relative",
                 f"max at h/a = {x[small][i]:.3g} (the exact constant is 0.9543: the solver tends to that)")
    far = x >= 10 * (1 - 1e-12)
    faxen_err, i = _max_rel(tab["par"][far], physics.faxen_parallel(x[far]))
    result.check("λ∥ far field: Faxén's series within 1e-3 for h/a >= 10", faxen_err <= 1e-3, faxen_err,
                 "<= 1e-3 relative", f"max at h/a = {x[far][i]:.4g} (Faxén is itself 1e-4 from the exact "
                 "solution beyond h/a = 2.7)")
    rows = []
    for xt in X_TABLE:
        j = int(np.argmin(np.abs(x - xt)))
        s = float(physics.brenner_series(xt))
        rows.append([fmt(xt, 3), fmt(float(tab["perp"][j]), 7), fmt(s, 7), fmt(tab["perp"][j] / s - 1, 3),
                     fmt(1 / xt, 4), fmt(float(tab["par"][j]), 6),
                     fmt(float(physics.gcb_parallel_lubrication(xt)), 6) if xt <= 0.1 else "—",
                     fmt(float(physics.faxen_parallel(xt)), 6) if xt >= 1 else "—", fmt(float(tab["shear"][j]), 6)])
    result.tables.append(Table(
        "Wall corrections of the drag (solver, wallHydrodynamicsTable) against the theory",
        ["h/a", "λ⊥ solver", "λ⊥ Brenner series", "λ⊥ rel. dev.", "lubrication a/h", "λ∥ solver",
         "λ∥ GCB lubrication", "λ∥ Faxén", "f* solver"],
        rows,
        "λ = drag / Stokes drag 6πμaU of a sphere moving perpendicular (⊥) or parallel (∥) to a plane wall at gap "
        "h; f*: force factor of a sphere held in a wall shear flow. GCB lubrication: -(8/15) ln(h/a) + 0.9588 "
        "(Goldman, Cox & Brenner 1967); Faxén's series far from the wall.",
    ))
    return {"x": xr, "perp": perp, "par": tab["par"][in_range], "shear": tab["shear"][in_range],
            "brenner": series, "same_as_physics": same, "perp_vs_series": perp_err,
            "lubrication_perp_deviation": {f"{xi:g}": float(v) for xi, v in zip(x[near], lub_dev)},
            "par_vs_oneill": par_err, "shear_vs_gcb": shear_err, "par_vs_gcb_lubrication": lub_par_err,
            "par_vs_faxen": faxen_err}


# --------------------------------------------------------------------------
# Settling towards (and along) a wall; barometric equilibrium
# --------------------------------------------------------------------------


def settling_scene(gravity: list[float]) -> dict[str, Any]:
    """13 spheres at h/a = 0.01 .. 100 above the bottom of a 2.5 mm tall layer, cyclic sideways."""
    a, side = D_SETTLE / 2, 0.3e-3
    x_pos = (np.arange(len(X_SETTLE)) + 0.5) * side / len(X_SETTLE)
    pos = np.column_stack([x_pos, np.full(len(X_SETTLE), side / 2), a + X_SETTLE * a])
    return {
        "description": "spheres settling towards / along a wall at h/a = 0.01 .. 100",
        "geometry": {"kind": "box", "lengths": [side, side, 2.5e-3], "patches": LATERAL_CYCLIC},
        "mesh": {"cells": [1, 1, 1]},
        "fluid": {"nu": NU, "rho": RHO, "gravity": gravity},
        "particles": {"rho_p": RHO_P_SETTLE, "positions": pos, "diameters": D_SETTLE},
        "physics": {"wall_hydrodynamics": "Brenner", "wall_hydrodynamics_cutoff": 1000.0},
        "run": {"dt": 1e-3, "end_time": 3e-3, "write_interval": 3},
    }


def barometric_scene() -> dict[str, Any]:
    """2025 Brownian spheres, centres uniform over the height, in a cyclic layer between two walls."""
    n, side = 45, 50e-6
    axis = (np.arange(n) + 0.5) * side / n
    xy = np.stack(np.meshgrid(axis, axis, indexing="ij"), axis=-1).reshape(-1, 2)
    z = D_B / 2 + np.random.default_rng(1).uniform(0.0, HEIGHT, len(xy))
    return {
        "description": "Brownian spheres above a wall reach the barometric distribution",
        "geometry": {"kind": "box", "lengths": [side, side, HEIGHT + D_B], "patches": LATERAL_CYCLIC},
        "mesh": {"cells": [1, 1, 1]},
        "fluid": {"nu": NU, "rho": RHO, "gravity": [0.0, 0.0, -9.81]},
        "particles": {"rho_p": RHO_P_B, "positions": np.column_stack([xy, z]), "diameters": D_B},
        "physics": {"wall_hydrodynamics": "Brenner", "brownian": True},
        "run": {"dt": 2e-3, "end_time": 4.0, "write_control": "runTime", "write_interval": 0.5},
    }


def without_drift(case_dir: Path) -> None:
    """Switch off the drift term dD⊥/dz of the Brownian step (a solver switch for this demonstration only)."""
    path = case_dir / "constant" / "particleProperties"
    text = path.read_text(encoding="utf-8")
    key = "model           Brenner;"
    if key not in text:
        raise RuntimeError(f"{path}: no '{key}' entry to add 'drift false;' to")
    path.write_text(text.replace(key, key + "\n    drift           false;"), encoding="utf-8")


def jobs(out_dir: Path, full: bool) -> list[CaseJob]:
    root = case_root(out_dir, NAME, full)
    return [
        CaseJob("barometric_drift", barometric_scene(), root / "barometric_drift"),
        CaseJob("barometric_no_drift", barometric_scene(), root / "barometric_no_drift", patch=without_drift),
        CaseJob("settling_normal", settling_scene([0.0, 0.0, -9.81]), root / "settling_normal"),
        CaseJob("settling_parallel", settling_scene([9.81, 0.0, 0.0]), root / "settling_parallel"),
    ]


def _times(job: CaseJob) -> list[Particles]:
    res = load_case(job.case_dir)
    return [res[i].sorted_by_id() for i in range(len(res.times))]


def _settling(result: ExperimentResult, job: CaseJob, r: CaseRun, direction: str) -> dict[str, Any] | None:
    label = f"settling {'towards' if direction == 'normal' else 'along'} the wall"
    if not r.ok:
        result.check(f"{label}: run", False, r.error, "the run reaches its end time")
        return None
    last = _times(job)[-1]
    a = D_SETTLE / 2
    u_stokes = physics.stokes_terminal_velocity(D_SETTLE, RHO_P_SETTLE, RHO, NU)
    x = last.h / a
    if direction == "normal":
        speed, lam, sym = -last.U[:, 2], np.asarray(physics.wall_drag_normal(x)), "λ⊥"
    else:
        speed, lam, sym = last.U[:, 0], np.asarray(physics.wall_drag_parallel(x)), "λ∥"
    error = np.abs(speed * lam / u_stokes - 1)
    spans = bool(x.min() < 0.0101 and x.max() > 99.9)
    i = int(np.argmax(error))
    result.check(f"{label}: velocity = u_Stokes/{sym}(h/a) for h/a = 0.01 .. 100", spans and error.max() <= SETTLE_TOL,
                 float(error.max()), f"|u·{sym}/u_Stokes - 1| <= {SETTLE_TOL:g}",
                 f"{len(x)} spheres at h/a = {x.min():.3g} .. {x.max():.3g} after 3 steps of 60 τp; "
                 f"max at h/a = {x[i]:.3g}")
    return {"x": x, "speed_over_stokes": speed / u_stokes, "lambda": lam, "error": error, "u_stokes": u_stokes,
            "max_error": float(error.max()), "wall_time": r.wall_time}


def barometric_statistics(times: list[Particles]) -> dict[str, Any]:
    """Heights pooled over t >= 3 s: KS distance to the barometric CDF, mean height and the fraction
    below 0.1 l, each over its barometric value."""
    z = np.sort(np.concatenate([p.positions[:, 2] - D_B / 2 for p in times if p.time >= EQUILIBRATED - 1e-9]))
    cdf = np.asarray(physics.barometric_cdf(z, HEIGHT, D_B / 2, rho_p=RHO_P_B))
    n = len(z)
    ks = max(np.abs(np.arange(1, n + 1) / n - cdf).max(), np.abs(np.arange(n) / n - cdf).max()) if n else math.nan
    grid = np.linspace(0.0, HEIGHT, 20001)
    pdf = np.asarray(physics.barometric_distribution(grid, HEIGHT, D_B / 2, rho_p=RHO_P_B))
    mean = float(np.sum(grid * pdf) / np.sum(pdf))
    low = float(physics.barometric_cdf(0.1 * ELL, HEIGHT, D_B / 2, rho_p=RHO_P_B))
    return {"n": n, "ks": float(ks), "mean_ratio": float(z.mean() / mean) if n else math.nan,
            "low_ratio": float(np.mean(z < 0.1 * ELL) / low) if n else math.nan,
            "hist": np.histogram(z, bins=30, range=(0.0, HEIGHT), density=True)[0]}


def _barometric(result: ExperimentResult, runs: dict[str, CaseRun], todo: dict[str, CaseJob]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name, drift in (("barometric_drift", True), ("barometric_no_drift", False)):
        label = f"barometric, {'with' if drift else 'without'} the drift dD⊥/dz"
        r = runs[name]
        if not r.ok:
            result.check(f"{label}: run", False, r.error, "the run reaches its end time")
            continue
        s = barometric_statistics(_times(todo[name]))
        s["wall_time"] = r.wall_time
        out[name] = s
        if drift:
            result.check(f"{label}: heights follow the barometric distribution", s["ks"] < 0.05
                         and abs(s["mean_ratio"] - 1) < 0.05 and abs(s["low_ratio"] - 1) < 0.2, s["ks"],
                         "KS distance < 0.05, mean height within 5 %, fraction below 0.1 l within 20 %",
                         f"{s['n']} heights (t >= {EQUILIBRATED:g} s); mean / barometric = {s['mean_ratio']:.4f}, "
                         f"fraction below 0.1 l / barometric = {s['low_ratio']:.3f}")
        else:
            result.check(f"{label}: piles up at the wall (the drift is needed)", s["ks"] > 0.2
                         and s["mean_ratio"] < 0.9 and s["low_ratio"] > 3, s["ks"],
                         "KS distance > 0.2, mean height < 0.9 and fraction below 0.1 l > 3 × barometric",
                         f"mean / barometric = {s['mean_ratio']:.4f}, fraction below 0.1 l / barometric = "
                         f"{s['low_ratio']:.3f}")
    return out


# --------------------------------------------------------------------------
# The experiment
# --------------------------------------------------------------------------


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    result.notes.append("The corrections come from the compiled wallHydrodynamicsTable utility: the solver's own "
                        "wallHydrodynamicsModel code (model Brenner), without the cutoff. The runs take seconds, "
                        "so the quick and full variants are the same.")
    corr = _corrections(result, out_dir, full)
    result.data["corrections"] = corr
    todo = {j.name: j for j in jobs(out_dir, full)}
    runs = run_cases(list(todo.values()), workers, say, resume)
    settle = {}
    for direction in ("normal", "parallel"):
        s = _settling(result, todo[f"settling_{direction}"], runs[f"settling_{direction}"], direction)
        if s is not None:
            settle[direction] = s
            result.data[f"settling_{direction}"] = s
    baro = _barometric(result, runs, todo)
    result.data.update(baro)
    rows = [[f"settling {'towards' if d == 'normal' else 'along'} the wall", f"{len(s['x'])} spheres",
             f"max |u·λ/u_Stokes - 1| = {s['max_error']:.3g}", fmt(s["wall_time"], 3)] for d, s in settle.items()]
    rows += [[f"barometric {'with' if n == 'barometric_drift' else 'without'} drift", f"{s['n']} heights",
              f"KS {s['ks']:.3g}, mean/barometric {s['mean_ratio']:.4f}, below 0.1 l/barometric {s['low_ratio']:.3g}",
              fmt(s["wall_time"], 3)] for n, s in baro.items()]
    if rows:
        result.tables.append(Table(
            "Particles near a wall (colloidalFoam runs, wall hydrodynamics Brenner)",
            ["run", "sample", "result", "wall time [s]"], rows,
            f"Settling: d = {D_SETTLE * 1e6:g} µm, ρp = {RHO_P_SETTLE:g}, u_Stokes = "
            f"{physics.stokes_terminal_velocity(D_SETTLE, RHO_P_SETTLE, RHO, NU) * 1e3:.4g} mm/s, after 3 steps of "
            f"1 ms. Barometric: 2025 spheres of d = {D_B * 1e6:g} µm, ρp = {RHO_P_B:g}, sedimentation length "
            f"l = {ELL * 1e6:.3g} µm, heights over t >= {EQUILIBRATED:g} s of 4 s.",
        ))
    figures = out_dir / "figures"
    result.figures.append(Figure(_plot_corrections(corr, figures / "wall_hydrodynamics.png"),
                                 "λ⊥, λ∥ and f* of the solver against h/a with Brenner's series, the lubrication "
                                 "limits and Faxén's far field (top); relative deviations (bottom)."))
    if settle or baro:
        result.figures.append(Figure(_plot_runs(settle, baro, figures / "wall_hydrodynamics_runs.png"),
                                     "Settling speed over u_Stokes against h/a with 1/λ⊥ and 1/λ∥ (left); "
                                     "heights of Brownian spheres with and without the drift against the "
                                     "barometric distribution (right)."))
    result.wall_time = time.perf_counter() - started
    return result


def _plot_corrections(c: dict[str, Any], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    x = c["x"]
    fig = MplFigure(figsize=(7, 8))
    ax, err = fig.subplots(2, 1, sharex=True, height_ratios=(2.2, 1.0))
    ax.loglog(x, c["brenner"], color="tab:blue", lw=2.4, alpha=0.4, label=r"$\lambda_\perp$ Brenner (1961) series")
    ax.loglog(x, c["perp"], color="tab:blue", ls="--", lw=1.0, label=r"$\lambda_\perp$ solver")
    ax.loglog(x, 1 / x, color="tab:blue", ls=":", lw=0.9, label=r"lubrication $a/h$")
    ax.loglog(x, c["par"], color="tab:orange", lw=1.2, label=r"$\lambda_\parallel$ solver")
    par_tab = np.array(physics.GCB_PARALLEL_TABLE)
    ax.loglog(par_tab[:, 0], par_tab[:, 1], "o", color="tab:orange", ms=4, mfc="none",
              label=r"$\lambda_\parallel$ O'Neill (1964) at GCB (1967) points")
    near, far = x < 0.3, x > 0.3
    ax.loglog(x[near], np.asarray(physics.gcb_parallel_lubrication(x[near])), color="tab:orange", ls=":", lw=0.9,
              label=r"GCB lubrication $-\frac{8}{15}\ln(h/a) + 0.9588$")
    ax.loglog(x[far], np.asarray(physics.faxen_parallel(x[far])), color="tab:orange", ls="-.", lw=0.9,
              label="Faxén far field")
    ax.loglog(x, c["shear"], color="tab:green", lw=1.2, label=r"shear-flow force factor $f^*$ solver")
    shear_tab = np.array(physics.GCB_SHEAR_TABLE)[:-1]
    ax.loglog(shear_tab[:, 0] - 1, shear_tab[:, 1], "s", color="tab:green", ms=4, mfc="none",
              label="$f^*$ GCB (1967, Part II) table")
    ax.set_ylim(0.9, 2e3)
    ax.set_ylabel(r"drag / Stokes drag  $\lambda$")
    ax.set_title("Hydrodynamic wall corrections: colloidalFoam's wallHydrodynamicsModel", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    floor = 1e-17
    err.loglog(x, np.maximum(np.abs(c["perp"] / c["brenner"] - 1), floor), color="tab:blue",
               label=r"$\lambda_\perp$ solver vs Brenner series")
    close, near, far = x <= 0.1, x <= 0.1, x >= 1.0  # where the asymptotes apply
    err.loglog(x[close], np.maximum(np.abs(c["perp"][close] * x[close] - 1), floor), color="tab:blue", ls=":",
               lw=0.9, label=r"$\lambda_\perp$ solver vs lubrication $a/h$")
    err.loglog(x[near], np.maximum(np.abs(c["par"][near] / np.asarray(physics.gcb_parallel_lubrication(x[near])) - 1),
                                   floor), color="tab:orange", ls=":", lw=0.9,
               label=r"$\lambda_\parallel$ solver vs GCB lubrication")
    err.loglog(x[far], np.maximum(np.abs(c["par"][far] / np.asarray(physics.faxen_parallel(x[far])) - 1), floor),
               color="tab:orange", ls="-.", lw=0.9, label=r"$\lambda_\parallel$ solver vs Faxén")
    err.loglog(par_tab[:, 0], np.abs(np.asarray(physics.wall_drag_parallel(par_tab[:, 0])) / par_tab[:, 1] - 1), "o",
               color="tab:orange", ms=4, label=r"$\lambda_\parallel$ solver vs O'Neill values")
    err.loglog(shear_tab[:, 0] - 1, np.abs(np.asarray(physics.wall_shear_force_factor(shear_tab[:, 0] - 1))
                                           / shear_tab[:, 1] - 1), "s", color="tab:green", ms=4,
               label="$f^*$ solver vs GCB table")
    err.axhline(PERP_TOL, color="k", lw=0.7, ls=":")
    err.text(1.2e-3, PERP_TOL * 1.15, "0.5 %", fontsize=7)
    err.set_ylim(1e-8, 0.3)
    err.set_xlabel("gap over radius  h/a")
    err.set_ylabel("relative deviation")
    err.grid(True, which="both", alpha=0.3)
    err.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))


def _plot_runs(settle: dict[str, Any], baro: dict[str, Any], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(10, 4.2))
    left, right = fig.subplots(1, 2)
    xs = np.geomspace(5e-3, 200, 300)
    left.semilogx(xs, 1 / np.asarray(physics.wall_drag_normal(xs)), color="tab:blue", lw=1,
                  label=r"$1/\lambda_\perp$")
    left.semilogx(xs, 1 / np.asarray(physics.wall_drag_parallel(xs)), color="tab:orange", lw=1,
                  label=r"$1/\lambda_\parallel$")
    for d, s in settle.items():
        left.semilogx(s["x"], s["speed_over_stokes"], "o" if d == "normal" else "s", mfc="none",
                      color="tab:blue" if d == "normal" else "tab:orange",
                      label=f"colloidalFoam, gravity {'towards' if d == 'normal' else 'along'} the wall")
    left.set_xlabel("h/a")
    left.set_ylabel("speed / u_Stokes")
    left.set_title("Settling near a wall (d = 10 µm)", fontsize=9)
    left.grid(True, which="both", alpha=0.3)
    left.legend(fontsize=7)
    edges = np.linspace(0.0, HEIGHT, 31)  # the bins of barometric_statistics
    grid = np.linspace(0.0, HEIGHT, 400)
    right.plot(grid / ELL, np.asarray(physics.barometric_distribution(grid, HEIGHT, D_B / 2, rho_p=RHO_P_B)) * ELL,
               color="k", lw=1.2, label="barometric")
    for name, s in baro.items():
        right.stairs(np.asarray(s["hist"]) * ELL, edges / ELL, lw=1,
                   label=f"{'with' if name == 'barometric_drift' else 'without'} drift dD⊥/dz")
    right.set_xlabel("gap h / sedimentation length l")
    right.set_ylabel("pdf × l")
    right.set_title(f"Brownian spheres (d = 1 µm), t >= {EQUILIBRATED:g} s", fontsize=9)
    right.grid(alpha=0.3)
    right.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
