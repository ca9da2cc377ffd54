"""Wall collision: a particle aimed at a wall at 45 degrees, for four (e, mu).

The shipped scenes ``cases/wall_e<e>_mu<mu>`` fire a 10 um particle at the
bottom wall (z = 0) at 45 degrees with gravity off.  Here the fluid density
is lowered from their 1e-6 to 1e-20 kg/m^3 so that drag changes the
velocity by less than one ulp per step (dt Dc ~ 6e-23): the only velocity
change is then the collision, which is checked to 1e-12.  Every step is
written, and for the step holding the contact:

- the velocity after equals Eqs. 4.46/4.48 applied to the velocity before;
- the position after equals the straight path to the contact *at the
  surface* (z = d/2, physics.md, Wall collisions) followed by the new velocity for the
  rest of the step (to 1e-12 of the 1 mm box);
- the centre never comes closer to the wall than d/2;
- the outcome named in physics.md, Verification: wall collision: reflection at 45 degrees, capture,
  sliding, normal-only rebound.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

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
    fmt,
    run_cases,
    scene_data,
)

NAME = "wall_collision"
TITLE = "Wall collision at 45° for four (ε, μ)"
SPEC = "physics.md, Verification: wall collision; Wall collisions (Eqs. 4.46, 4.48)"

#: (e, mu, expected outcome, expected velocity after contact in units of the speed)
PAIRS = (
    (1, 0, "reflection at 45°", (1.0, 0.0, 1.0)),
    (0, 1, "capture (stops at the wall)", (0.0, 0.0, 0.0)),
    (0, 0, "sliding along the wall", (1.0, 0.0, 0.0)),
    (1, 1, "normal-only rebound", (0.0, 0.0, 1.0)),
)
WALL_NORMAL_OUT = np.array([0.0, 0.0, -1.0])  # outward normal of the bottom wall z = 0
RTOL = 1e-12
BOX = 1e-3  # m, the cube's side: position tolerance is RTOL * BOX
FLUID_RHO = 1e-20  # kg/m^3: drag below one ulp per step


def collide(u: np.ndarray, e: float, mu: float, n_out: np.ndarray) -> np.ndarray:
    """Eqs. 4.46 and 4.48 applied to the velocity ``u`` before contact (physics.md, Wall collisions)."""
    un = float(u @ n_out)
    ut = u - un * n_out
    if un > 0:
        u = u - (1 + e) * un * n_out
    return u - mu * ut


def contact_check(times: np.ndarray, positions: np.ndarray, velocities: np.ndarray, d: float,
                  e: float, mu: float, n_out: np.ndarray = WALL_NORMAL_OUT,
                  wall_offset: float = 0.0) -> dict[str, Any]:
    """Analyse one particle's written path (every step) for a single wall contact.

    Returns the step of the contact, velocities before/after, the expected
    velocity after, the velocity and position errors (relative to the speed
    and absolute in metres) and the closest approach of the centre.
    """
    changed = [k for k in range(len(times) - 1) if not np.array_equal(velocities[k], velocities[k + 1])]
    out: dict[str, Any] = {"contacts": len(changed), "changed_after": [float(times[k]) for k in changed]}
    # Separation of the centre from the wall plane along the inward normal
    centre = (positions @ -n_out) - wall_offset
    out["min_centre_distance"] = float(centre.min())
    if len(changed) != 1:
        return out
    k = changed[0]
    before, after = velocities[k], velocities[k + 1]
    expected = collide(before, e, mu, n_out)
    speed = float(np.linalg.norm(before))
    dt = float(times[k + 1] - times[k])
    approach = float(before @ n_out)  # > 0: towards the wall
    # Contact when the surface reaches the wall: centre distance d/2
    t_contact = (centre[k] - d / 2) / approach
    predicted = positions[k] + before * t_contact + after * (dt - t_contact)
    out.update({
        "step": k, "t_before": float(times[k]), "t_after": float(times[k + 1]),
        "before": before.tolist(), "after": after.tolist(), "expected_after": expected.tolist(),
        "velocity_error": float(np.max(np.abs(after - expected)) / speed),
        "t_contact": float(times[k] + t_contact),
        "position_error": float(np.max(np.abs(positions[k + 1] - predicted))),
        # The position if there had been no contact in this step (as with contact at the centre)
        "centre_contact_position_error": float(np.max(np.abs(
            positions[k + 1] - (positions[k] + before * dt)))),
    })
    return out


def _scene(e: int, mu: int, full: bool) -> dict[str, object]:
    case = f"wall_e{e}_mu{mu}"
    particle = dict(scene_data(case)["particles"]["list"][0])
    dt, speed = 1e-4, abs(float(particle["velocity"][2]))
    # The scenes start the surface exactly 295 steps from the wall: contact would fall on the end of a
    # step, where surface and centre contact cannot be told apart.  Half a step higher, it is mid-step.
    x, y, z = particle["position"]
    particle["position"] = [x, y, z + 0.5 * dt * speed]
    end = 0.05 if full else 0.035  # contact at ~0.02955 s
    return scene_data(case, {"fluid.rho": FLUID_RHO, "particles.list": [particle], "run.dt": dt,
                             "run.end_time": end, "run.write_interval": 1})


def jobs(out_dir: Path, full: bool) -> list[CaseJob]:
    return [CaseJob(f"wall_e{e}_mu{mu}", _scene(e, mu, full), case_root(out_dir, NAME, full) / f"wall_e{e}_mu{mu}")
            for e, mu, _, _ in PAIRS]


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    result.notes.append(
        f"Scenes cases/wall_e*_mu* with the fluid density lowered from 1e-6 to {FLUID_RHO:g} kg/m³ "
        "(drag below one ulp per step, so the collision is the only velocity change), every step written, and "
        "the particle started half a step (0.5 µm) higher, so that contact falls mid-step, where contact at the "
        "surface and at the centre give different positions."
    )
    todo = jobs(out_dir, full)
    runs = run_cases(todo, workers, say, resume)
    rows, paths = [], {}
    for job, (e, mu, outcome, unit_after) in zip(todo, PAIRS):
        label = f"(ε, μ) = ({e}, {mu})"
        r = runs[job.name]
        if not r.ok:
            result.check(f"{label}: run", False, r.error, "the run finishes")
            continue
        res = load_case(job.case_dir)
        frames = [p for p in res if len(p)]
        times = np.array([p.time for p in frames])
        pos = np.array([p.positions[0] for p in frames])
        vel = np.array([p.U[0] for p in frames])
        d = float(frames[0].d[0])
        speed = float(np.linalg.norm(vel[0]))
        paths[(e, mu)] = pos
        a = contact_check(times, pos, vel, d, e, mu)
        result.data[f"e{e}_mu{mu}"] = {"d": d, "speed": speed, **a, "times": times, "x": pos[:, 0], "z": pos[:, 2]}
        one = a["contacts"] == 1
        result.check(f"{label}: exactly one contact", one, a["contacts"], "1 velocity change",
                     f"velocity changed after t = {a['changed_after']}")
        if not one:
            continue
        result.check(f"{label}: velocity after = Eqs. 4.46/4.48 (velocity before)", a["velocity_error"] <= RTOL,
                     a["velocity_error"], f"<= {RTOL:g} of the speed")
        z0 = float(pos[0, 2])
        t_surface = (z0 - d / 2) / abs(float(vel[0, 2]))  # when the surface reaches z = 0
        in_step = a["t_before"] < t_surface <= a["t_after"]
        result.check(f"{label}: contact in the step where the surface reaches the wall", in_step, a["t_after"],
                     f"the step ending at t = {a['t_after']:g} s holds (z0 - d/2)/|u_z| = {t_surface:.6g} s",
                     f"centre contact would come at {z0 / abs(float(vel[0, 2])):.6g} s")
        result.check(f"{label}: contact at the surface (h = 0), not the centre", a["position_error"] <= RTOL * BOX,
                     a["position_error"], f"<= {RTOL * BOX:g} m (1e-12 of the box)",
                     f"without the contact the position would be off by {a['centre_contact_position_error']:.3g} m")
        result.check(f"{label}: never inside the wall", a["min_centre_distance"] >= d / 2 * (1 - 1e-9),
                     a["min_centre_distance"], f">= d/2 = {d / 2:g} m")
        s = abs(float(vel[0][0]))  # the speed per component: the particle moves at 45 degrees
        target = np.array(unit_after) * s
        err = float(np.max(np.abs(np.array(a["after"]) - target)) / speed)
        result.check(f"{label}: {outcome}", err <= RTOL, err,
                     f"velocity after = {unit_after} × {s:g} m/s to {RTOL:g} of the speed")
        rows.append([f"({e}, {mu})", outcome, _vec(a["before"]), _vec(a["after"]), _vec(a["expected_after"]),
                     fmt(a["velocity_error"], 2), fmt(a["t_contact"], 6), fmt(a["position_error"], 2)])
    result.tables.append(Table(
        "Velocity just before and after the contact (m/s)",
        ["(ε, μ)", "expected outcome", "before", "after", "Eqs. 4.46/4.48", "|Δu|/|u|", "t contact [s]",
         "position error [m]"],
        rows,
        "Position error: the written position after the contact step against the straight path to the "
        "surface contact (z = d/2) and on with the new velocity.",
    ))
    if paths:
        result.figures.append(Figure(_plot(paths, out_dir / "figures" / "wall_collision.png"),
                                     "Trajectories in the x–z plane; the wall is z = 0, the dashed line z = d/2."))
    result.wall_time = time.perf_counter() - started
    return result


def _vec(v: object) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in np.asarray(v, dtype=float)) + ")"


def _plot(paths: dict[tuple[int, int], np.ndarray], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(9, 6))
    for k, (e, mu, outcome, _) in enumerate(PAIRS):
        ax = fig.add_subplot(2, 2, k + 1)
        if (e, mu) in paths:
            p = paths[(e, mu)] * 1e3
            ax.plot(p[:, 0], p[:, 2], color=f"C{k}", lw=1.2)
            ax.plot(p[::20, 0], p[::20, 2], "o", color=f"C{k}", ms=2.5)
            ax.plot(p[0, 0], p[0, 2], "k+", ms=8)
        ax.axhspan(-0.02, 0.0, color="0.85")
        ax.axhline(0.0, color="k", lw=1.2)
        ax.axhline(5e-3, color="k", lw=0.6, ls="--")
        ax.set_xlim(0.25, 0.85)
        ax.set_ylim(-0.02, 0.32)
        ax.set_aspect("equal")
        ax.set_title(f"ε = {e}, μ = {mu}: {outcome}", fontsize=9)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("z [mm]")
        ax.grid(alpha=0.3)
    fig.suptitle("Wall collision (physics.md, Verification: wall collision): centre paths, every 20th step marked; + start, "
                 "grey the wall, dashed z = d/2", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
