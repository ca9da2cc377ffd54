"""Particle collision: two equal particles, head-on and offset, momentum and energy.

The shipped scenes ``cases/pcoll_headon`` and ``cases/pcoll_offset`` send two
1 um particles (rho_p = 2650) at each other with velocities -/+0.05 z;
in the offset case their line of centres is at 45 degrees at contact.  The
fluid density is lowered from 1e-6 to 1e-20 kg/m^3 so that drag changes no
velocity (below one ulp per step): before and after the collision the
velocities are then exactly the written ones, and momentum and kinetic
energy must be conserved to 1e-12 (physics.md, Particle collisions, Eqs. 4.68-4.73).  The tables
follow the thesis's Tables 7.1 (momentum) and 7.2 (kinetic energy).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure as MplFigure

from pycolloid.results import load_case
from pycolloid.verify.common import (
    CaseJob,
    ExperimentResult,
    Figure,
    Say,
    Table,
    _quiet,
    case_root,
    collisions_in_log,
    fmt,
    run_cases,
    scene_data,
)

NAME = "particle_collision"
TITLE = "Particle–particle collision: momentum and kinetic energy"
SPEC = "physics.md, Verification: particle collision; Particle collisions (Eqs. 4.63–4.73)"

CASES = (("pcoll_headon", "head-on"), ("pcoll_offset", "offset (45° at contact)"))
RTOL = 1e-12
FLUID_RHO = 1e-20


def conservation(m: np.ndarray, before: np.ndarray, after: np.ndarray) -> dict[str, float]:
    """Momentum and kinetic energy of particles with masses m (N,) and velocities (N, 3) before/after.

    The momentum error is relative to sum m |u| (the total momentum of a
    head-on pair is zero); the energy error relative to the energy before.
    """
    p0, p1 = (m[:, None] * before).sum(axis=0), (m[:, None] * after).sum(axis=0)
    k0 = float(0.5 * np.sum(m * np.sum(before**2, axis=1)))
    k1 = float(0.5 * np.sum(m * np.sum(after**2, axis=1)))
    scale = float(np.sum(m * np.linalg.norm(before, axis=1)))
    return {
        "momentum_before": p0.tolist(), "momentum_after": p1.tolist(),
        "momentum_error": float(np.max(np.abs(p1 - p0)) / scale),
        "energy_before": k0, "energy_after": k1, "energy_error": abs(k1 - k0) / k0,
        "relative_speed_before": float(np.linalg.norm(before[0] - before[1])),
        "relative_speed_after": float(np.linalg.norm(after[0] - after[1])),
    }


def jobs(out_dir: Path, full: bool) -> list[CaseJob]:
    end = 6e-5 if full else 3e-5  # contact at 2.0e-5 s (head-on), 2.3e-5 s (offset)
    return [CaseJob(case, scene_data(case, {"fluid.rho": FLUID_RHO, "run.end_time": end, "run.write_interval": 5}),
                    case_root(out_dir, NAME, full) / case) for case, _ in CASES]


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    result.notes.append(
        f"Scenes cases/pcoll_headon and cases/pcoll_offset with the fluid density lowered from 1e-6 to {FLUID_RHO:g} kg/m³ "
        "(no drag), so that the velocities written before and after the collision are the collision's own."
    )
    todo = jobs(out_dir, full)
    runs = run_cases(todo, workers, say, resume)
    momentum_rows, energy_rows, paths = [], [], {}
    for job, (case, label) in zip(todo, CASES):
        r = runs[job.name]
        if not r.ok:
            result.check(f"{label}: run", False, r.error, "the run finishes")
            continue
        res = load_case(job.case_dir)
        first, last = res[0].sorted_by_id(), res[-1].sorted_by_id()
        rho_p = float(job.scene["particles"]["rho_p"])
        m = rho_p * math.pi * first.d**3 / 6
        c = conservation(m, first.U, last.U)
        frames = [p.sorted_by_id() for p in res]
        centres = np.array([np.linalg.norm(p.positions[0] - p.positions[1]) for p in frames])
        paths[label] = np.array([p.positions for p in frames])
        d = float(first.d.mean())
        dt = float(job.scene["run"]["dt"])
        n_coll = collisions_in_log(job.case_dir)  # None: no solver log to count them in (a failed check below)
        # One step of approach past contact per collision: a post-collision direction that still approaches
        # (probability 1/2, physics.md, Particle collisions) moves the pair one more step closer before it collides again
        n_allowed = max(n_coll or 0, 1)
        overlap_allowed = n_allowed * c["relative_speed_before"] * dt
        result.data[case] = {**c, "masses": m, "diameters": first.d, "collisions": n_coll,
                             "velocities_before": first.U, "velocities_after": last.U,
                             "min_centre_distance": float(centres.min())}
        separating = float((last.U[0] - last.U[1]) @ (last.positions[0] - last.positions[1]))
        result.check(f"{label}: collided, and separating afterwards", bool(n_coll) and separating > 0,
                     n_coll, ">= 1 collision (solver's running total); (u1 - u2)·(x1 - x2) > 0 at the end",
                     "An isotropic post-collision direction (physics.md, Particle collisions) still approaches with probability 1/2; "
                     "the pair then collides again at the next step, so one contact may count several collisions.")
        changed = not np.array_equal(first.U, last.U)
        result.check(f"{label}: velocities changed", changed, changed, "the collision happened")
        result.check(f"{label}: momentum conserved", c["momentum_error"] <= RTOL, c["momentum_error"],
                     f"<= {RTOL:g} of Σ m|u|")
        result.check(f"{label}: kinetic energy conserved", c["energy_error"] <= RTOL, c["energy_error"],
                     f"<= {RTOL:g} relative")
        result.check(f"{label}: no overlap beyond one step per collision", centres.min() >= d - overlap_allowed * (1 + 1e-9),
                     centres.min() / d, f">= 1 - n |Δu| dt / d = {1 - overlap_allowed / d:.4g} (centre distance / d, n = {n_allowed} "
                     "collisions)")
        for i in range(2):
            momentum_rows.append([label, i + 1, _vec(first.U[i]), _vec(last.U[i]), _vec(m[i] * first.U[i]),
                                  _vec(m[i] * last.U[i])])
        momentum_rows.append([label, "total", "", "", _vec(c["momentum_before"]), _vec(c["momentum_after"])])
        k0 = 0.5 * m * np.sum(first.U**2, axis=1)
        k1 = 0.5 * m * np.sum(last.U**2, axis=1)
        energy_rows.append([label, fmt(k0[0], 10), fmt(k0[1], 10), fmt(c["energy_before"], 15),
                            fmt(k1[0], 10), fmt(k1[1], 10), fmt(c["energy_after"], 15), fmt(c["energy_error"], 2)])
    result.tables.append(Table(
        "Table 7.1: velocities (m/s) and momentum (kg m/s) before and after the collision",
        ["case", "particle", "u before", "u after", "m u before", "m u after"], momentum_rows,
        "Post-collision directions are random (physics.md, Particle collisions, seeded): only the totals are predicted.",
    ))
    energy_rows_err = [[*row] for row in energy_rows]
    result.tables.append(Table(
        "Table 7.2: kinetic energy (J) before and after the collision",
        ["case", "KE₁ before", "KE₂ before", "total before", "KE₁ after", "KE₂ after", "total after", "|ΔKE|/KE"],
        energy_rows_err,
    ))
    momentum_errors = [[label, fmt(result.data[case]["momentum_error"], 2), fmt(result.data[case]["energy_error"], 2),
                        fmt(result.data[case]["relative_speed_before"], 15), fmt(result.data[case]["relative_speed_after"], 15)]
                       for case, label in CASES if case in result.data]
    result.tables.append(Table("Conservation errors", ["case", "|ΔP| / Σ m|u|", "|ΔKE| / KE", "|u₁ − u₂| before",
                                                      "|u₁ − u₂| after"], momentum_errors))
    if paths:
        result.figures.append(Figure(_plot(paths, out_dir / "figures" / "particle_collision.png"),
                                     "Centre paths of the two particles (x–z plane)."))
    result.wall_time = time.perf_counter() - started
    return result


def _vec(v: object) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in np.asarray(v, dtype=float)) + ")"


def _plot(paths: dict[str, np.ndarray], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(8, 4))
    for k, (label, p) in enumerate(paths.items()):
        ax = fig.add_subplot(1, len(paths), k + 1)
        for i, colour in ((0, "tab:blue"), (1, "tab:red")):
            ax.plot(p[:, i, 0] * 1e6, p[:, i, 2] * 1e6, color=colour, marker="o", ms=2, lw=1, label=f"particle {i + 1}")
            ax.plot(p[0, i, 0] * 1e6, p[0, i, 2] * 1e6, "k+", ms=8)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("x [µm]")
        ax.set_ylabel("z [µm]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Particle collision (physics.md, Verification: particle collision); + marks the start", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
