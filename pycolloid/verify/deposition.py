"""Deposition: surface coverage theta(t) in the microchannel, Brownian motion off and on.

The shipped scene ``cases/deposition``: the channel of physics.md, Verification: microchannel stability, with
d = 0.5 um particles injected at 60,000 per second (Poisson), dt = 1e-4 s,
Gregory + LSA at 0.1 M NaCl (no energy barrier), adsorption at h/a <= H0 =
0.002.  It runs twice, with the same seed and so the same injected
particles: as shipped (Brownian motion off: particles reach the wall only by
gravity and the Van der Waals attraction) and with ``physics.brownian`` on
(physics.md, Beyond the thesis).  theta(t) = sum pi a^2 / wall area per wall is read from the
solver's deposition table (every time step) and plotted for both runs; a
straight-line fit gives each run's deposition rate and how close to linear
theta(t) is (Unni & Yang 2005 found it close to linear; the thesis's rate,
without Brownian motion, was lower than theirs).  Each run gets the checks
of the microchannel runs (end time, no NaN, no lost particle), its table's
coverage is recomputed from the adsorbed particles of the last write, and
Brownian motion must deposit more particles, at a higher fitted rate, than
its absence.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure as MplFigure

from pycolloid.results import load_case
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
from pycolloid.verify.microchannel import channel_checks

NAME = "deposition"
TITLE = "Deposition: surface coverage θ(t)"
SPEC = "physics.md, Verification: deposition; Adsorption and surface coverage; Brownian motion"

# Quick variant: 0.2 s of the scene's 2.5 s.  Diffusion brings a particle injected within about
# sqrt(4 D t) = 0.9 um of a wall (D = 9.7e-13 m^2/s) to it in 0.2 s; gravity (7.6 nm/s) and the
# Van der Waals attraction alone only those within ~0.1 um of the injection box's edge.  Measured
# (seeds 1 and 2): 15 and 11 adsorbed with Brownian motion, 2 and 0 without; 50-60 s of solver time each.
QUICK_END = 0.2  # s (full: the scene's 2.5 s)
QUICK_WRITE = 0.02  # s
WALLS = {"bottom": 0, "top": 1}  # channel walls at y = 0 and y = gap (scene.CHANNEL_PATCH_NAMES)
#: The two runs: job name -> (label, physics.brownian)
RUNS = {"brownian_off": ("Brownian off", False), "brownian_on": ("Brownian on", True)}


def jobs(out_dir: Path, full: bool) -> list[CaseJob]:
    over: dict[str, Any] = {} if full else {"run.end_time": QUICK_END, "run.write_interval": QUICK_WRITE}
    root = case_root(out_dir, NAME, full)
    return [CaseJob(name, scene_data("deposition", {**over, "physics.brownian": on}), root / name)
            for name, (_, on) in RUNS.items()]


def linear_fit(t: np.ndarray, theta: np.ndarray) -> dict[str, float | None]:
    """Least-squares theta = rate t + c: rate [1/s], intercept, R^2 (None when theta is constant)."""
    if len(t) < 3:
        return {"rate": None, "intercept": None, "r2": None}
    A = np.column_stack([t, np.ones_like(t)])
    (rate, c), *_ = np.linalg.lstsq(A, theta, rcond=None)
    ss_tot = float(np.sum((theta - theta.mean()) ** 2))
    ss_res = float(np.sum((theta - (rate * t + c)) ** 2))
    return {"rate": float(rate), "intercept": float(c), "r2": None if ss_tot == 0 else 1 - ss_res / ss_tot}


def coverage(result: ExperimentResult, label: str, job: CaseJob, r: CaseRun) -> dict[str, Any] | None:
    """The checks of one run (microchannel ones, coverage recomputed, theta never falls); its numbers, or None."""
    summary = channel_checks(result, label, job, r)
    if summary is None:
        return None
    g = job.scene["geometry"]
    length, gap, width = (float(x) for x in g["lengths"])
    area = length * width  # each wall
    res = load_case(job.case_dir)
    series = res.series or {}
    t = np.asarray(series.get("time", []))
    theta = {w: np.asarray(series.get(f"{w}_coverage", np.zeros_like(t))) for w in WALLS}
    counts = {w: np.asarray(series.get(f"{w}_count", np.zeros_like(t))) for w in WALLS}
    total = (theta["bottom"] + theta["top"]) / 2  # both walls: sum pi a^2 / (2 A)
    # Recompute the last write's coverage from its adsorbed particles (nearest wall by y)
    last = res[-1]
    ads = last.take(last.adsorbed)
    on_top = ads.positions[:, 1] > gap / 2
    recomputed = {"bottom": float(np.sum(math.pi * (ads.d[~on_top] / 2) ** 2)) / area,
                  "top": float(np.sum(math.pi * (ads.d[on_top] / 2) ** 2)) / area}
    i = int(np.argmin(np.abs(t - last.time))) if len(t) else 0
    for w in WALLS:
        table_value = float(theta[w][i]) if len(t) else math.nan
        ok = math.isclose(table_value, recomputed[w], rel_tol=1e-9, abs_tol=1e-300)
        result.check(f"{label}: {w} wall: coverage of the table = Σ πa²/A of the adsorbed particles at "
                     f"t = {last.time:g} s", ok, table_value, f"= {recomputed[w]:.6g} to 1e-9 relative")
        steps_down = int(np.count_nonzero(np.diff(theta[w]) < 0))
        result.check(f"{label}: {w} wall: θ(t) never decreases", steps_down == 0, steps_down,
                     "0 time steps where the coverage falls (adsorbed particles stay)")
    fits = {w: linear_fit(t, theta[w]) for w in WALLS}
    fits["both"] = linear_fit(t, total)
    n_ads = {w: int(counts[w][-1]) if len(t) else 0 for w in WALLS}
    n_ads["both"] = n_ads["bottom"] + n_ads["top"]
    return {**summary, "brownian": bool(job.scene["physics"].get("brownian", False)), "wall_area": area,
            "time": t, "theta": theta, "theta_both": total, "adsorbed_per_wall": counts, "n_adsorbed": n_ads,
            "fit": fits, "recomputed": recomputed}


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    if not full:
        result.notes.append(f"Quick variant: {QUICK_END:g} s of simulated time (full: 2.5 s), written every "
                            f"{QUICK_WRITE:g} s; the checks are the same.")
    result.notes.append("The scene runs twice with the same seed, so the same particles are injected: as shipped "
                        "(Brownian motion off) and with physics.brownian = true (physics.md, Brownian motion, D = k_B T/(3πμd) = "
                        "9.7e-13 m²/s for d = 0.5 µm). Without it a particle reaches the wall only by gravity "
                        "(7.6 nm/s) and the Van der Waals attraction; the thesis attributed its deposition rate, "
                        "lower than Unni & Yang's (2005), to the missing Brownian motion.")
    todo = jobs(out_dir, full)
    runs = run_cases(todo, workers, say, resume)
    got: dict[str, dict[str, Any]] = {}
    for job in todo:
        c = coverage(result, RUNS[job.name][0], job, runs[job.name])
        if c is not None:
            got[job.name] = c
            result.data[job.name] = c
    if len(got) == len(RUNS):
        _compare(result, got["brownian_off"], got["brownian_on"])
    if got:
        _tables(result, got)
        t_end = max(c["time_reached"] for c in got.values())
        result.figures.append(Figure(
            _plot(got, out_dir / "figures" / "deposition.png"),
            f"Surface coverage θ(t) with Brownian motion off (dashed) and on (solid), to t = {t_end:g} s: "
            "both walls (left), each wall (right); every time step."))
    result.wall_time = time.perf_counter() - started
    return result


def _compare(result: ExperimentResult, off: dict[str, Any], on: dict[str, Any]) -> None:
    same = (len(off["series"]["injected"]) == len(on["series"]["injected"])
            and bool(np.array_equal(off["series"]["injected"], on["series"]["injected"])))
    result.check("same seed, same injection: injected count equal at every time step", same,
                 f"{off['injected']} and {on['injected']}", "equal at every time step (Brownian off, on)")
    n_off, n_on = off["n_adsorbed"]["both"], on["n_adsorbed"]["both"]
    r_off, r_on = off["fit"]["both"]["rate"], on["fit"]["both"]["rate"]
    more = n_on > n_off and r_on is not None and (r_off is None or r_on > r_off)
    ratio = n_on / n_off if n_off else math.inf
    result.check("Brownian on deposits more than Brownian off", more,
                 f"{n_on} vs {n_off} adsorbed" + (f" (× {ratio:.3g})" if n_off else ""),
                 "more particles adsorbed (both walls) and a higher fitted rate with Brownian motion",
                 f"fitted rates {fmt(r_on, 4)} and {fmt(r_off, 4)} 1/s")
    result.data["comparison"] = {"adsorbed_off": n_off, "adsorbed_on": n_on, "rate_off": r_off, "rate_on": r_on,
                                 "ratio_adsorbed": ratio if n_off else None,
                                 "ratio_rate": r_on / r_off if r_on is not None and r_off else None}


def _tables(result: ExperimentResult, got: dict[str, dict[str, Any]]) -> None:
    rows = []
    for name, c in got.items():
        f = c["fit"]["both"]
        rows.append([RUNS[name][0], c["n_adsorbed"]["bottom"], c["n_adsorbed"]["top"], c["n_adsorbed"]["both"],
                     fmt(c["theta_both"][-1] if len(c["theta_both"]) else None, 4), fmt(f["rate"], 4),
                     fmt(f["r2"], 4), c["injected"], c["exited"], c["mobile"], fmt(c["time_reached"], 6),
                     fmt(c["wall_time"], 4)])
    result.tables.append(Table(
        "Deposition rate with Brownian motion off and on: straight-line fit θ = rate·t + c over both walls",
        ["run", "adsorbed bottom", "adsorbed top", "adsorbed", "θ", "rate [1/s]", "R² of the fit", "injected",
         "exited", "in domain (mobile)", "time reached [s]", "wall time [s]"],
        rows,
        "θ = Σ πa² / (2 × wall area) over the two walls of 10 mm × 1 mm (physics.md, Adsorption and surface coverage), at the last time step; "
        "R² near 1: θ(t) close to linear (Unni & Yang 2005). Same seed: the same particles are injected. "
        "Wall time: one core per run, on a shared machine.",
    ))
    rows = []
    for name, c in got.items():
        for w in (*WALLS, "both"):
            th = c["theta_both"] if w == "both" else c["theta"][w]
            f = c["fit"][w]
            rows.append([RUNS[name][0], w, c["n_adsorbed"][w], fmt(th[-1] if len(th) else None, 4),
                         fmt(f["rate"], 4), fmt(f["r2"], 4)])
    t_end = max(c["time_reached"] for c in got.values())
    result.tables.append(Table(
        f"Surface coverage per wall at t = {t_end:g} s and a straight-line fit θ = rate·t + c",
        ["run", "wall", "adsorbed", "θ", "rate [1/s]", "R² of the fit"], rows,
        "θ = Σ πa² / wall area (physics.md, Adsorption and surface coverage), per wall of 10 mm × 1 mm; 'both' over the two walls. Gravity points "
        "to the bottom wall, but for d = 0.5 µm it is slow (7.6 nm/s) against diffusion.",
    ))


def _plot(got: dict[str, dict[str, Any]], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(10, 4.2))
    both, walls = fig.subplots(1, 2, sharey=True)
    colors = {"bottom": "tab:blue", "top": "tab:orange"}
    for name, c in got.items():
        label, on = RUNS[name]
        ls = "-" if on else "--"
        both.plot(c["time"], c["theta_both"], lw=1.2, ls=ls, color="k" if on else "0.45", label=label)
        for w, th in c["theta"].items():
            walls.plot(c["time"], th, lw=1.2, ls=ls, color=colors[w], label=f"{w} wall, {label}")
    both.set_title("both walls", fontsize=9)
    walls.set_title("each wall", fontsize=9)
    both.set_ylabel("surface coverage θ")
    for ax in (both, walls):
        ax.set_xlabel("t [s]")
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Deposition (physics.md, Verification: deposition): d = 0.5 µm, 60,000 particles/s, Gregory + LSA, 0.1 M; "
                 "Brownian motion off and on", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
