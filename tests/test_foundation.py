"""Foundation acceptance: terminal velocity, wall collisions at
surface contact, and clear errors for a broken particleProperties.

Every test writes a real case from a scene and runs the compiled solver.
"""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile, physics
from pycolloid.casegen import write_case
from pycolloid.errors import SolverError
from pycolloid.foamenv import run_tool
from pycolloid.scene import Scene

CLOUD = "colloidCloud"


def run_scene(data: dict[str, Any], case: Path) -> Path:
    write_case(Scene.from_dict(data), case)
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    return case


def cloud_times(case: Path) -> list[tuple[float, np.ndarray, np.ndarray]]:
    """(time, positions, velocities) of every written time with particles."""
    out = []
    for time_dir in case.iterdir():
        try:
            t = float(time_dir.name)
        except ValueError:
            continue
        cloud = time_dir / "lagrangian" / CLOUD
        if (cloud / "U").exists():
            positions = foamfile.read_positions(cloud / "positions").points
            out.append((t, positions, foamfile.read_lagrangian_field(cloud / "U")))
    return sorted(out, key=lambda item: item[0])


def box_scene(**over: Any) -> dict[str, Any]:
    """A closed 1 mm cube of walls, fluid at rest (physics.md, Verification: drag)."""
    scene: dict[str, Any] = {
        "geometry": {"kind": "box", "lengths": [1e-3, 1e-3, 1e-3]},
        "mesh": {"cells": [10, 10, 10]},
        "fluid": {"nu": 0.9e-6, "rho": 1050.0, "gravity": [0.0, 0.0, -9.81]},
        "particles": {"rho_p": 2650.0, "list": [{"position": [5e-4, 5e-4, 5e-4], "diameter": 1e-6}]},
        "run": {"dt": 1e-4, "end_time": 0.01, "write_interval": 100},
    }
    for key, value in over.items():
        scene[key] = value
    return scene


@pytest.mark.solver
def test_terminal_velocity_matches_stokes(solver: Path, tmp_path: Path) -> None:
    """Eq. 6.4: 0.922751 um/s for d = 1 um, rho_p = 2650, rho = 1050, nu = 0.9e-6."""
    case = run_scene(box_scene(), tmp_path / "drag")
    _, _, velocity = cloud_times(case)[-1]
    expected = physics.stokes_terminal_velocity(1e-6, 2650.0, 1050.0, 0.9e-6, 9.81)
    assert expected == pytest.approx(0.922751e-6, rel=1e-6)
    assert velocity[0, 2] == pytest.approx(-expected, rel=1e-3)
    assert abs(velocity[0, 0]) < 1e-15 and abs(velocity[0, 1]) < 1e-15


def collide(u: np.ndarray, e: float, mu: float, n_out: np.ndarray) -> np.ndarray:
    """Eqs. 4.46 and 4.48 applied to the velocity before contact."""
    un = u @ n_out
    ut = u - un * n_out
    if un > 0:
        u = u - (1 + e) * un * n_out
    return u - mu * ut


@pytest.mark.solver
@pytest.mark.parametrize(("e", "mu"), [(1.0, 0.0), (0.0, 1.0), (0.0, 0.0), (1.0, 1.0)])
def test_wall_collision_at_surface_contact(solver: Path, tmp_path: Path, e: float, mu: float) -> None:
    """45 degrees onto the bottom wall, gravity off, drag negligible (tiny fluid density)."""
    d, speed, dt = 1e-6, 1e-3, 1e-4
    z0 = 1.05e-6  # surface 0.55 um above the wall: contact 5.5 steps later
    scene = box_scene(
        fluid={"nu": 0.9e-6, "rho": 1e-20, "gravity": [0.0, 0.0, 0.0]},
        particles={"rho_p": 2650.0, "list": [{"position": [5e-4, 5e-4, z0], "diameter": d, "velocity": [speed, 0.0, -speed]}]},
        walls={"e": e, "mu": mu},
        run={"dt": dt, "end_time": 10 * dt, "write_interval": 1},
    )
    times = cloud_times(run_scene(scene, tmp_path / "wall"))
    velocities = np.array([u[0] for _, _, u in times])
    positions = np.array([x[0] for _, x, _ in times])
    changed = [k for k in range(len(times) - 1) if not np.array_equal(velocities[k], velocities[k + 1])]
    assert len(changed) == 1, f"exactly one contact expected, velocity changed after steps {changed}"
    k = changed[0]
    before, after = velocities[k], velocities[k + 1]
    expected = collide(before, e, mu, np.array([0.0, 0.0, -1.0]))
    assert np.allclose(after, expected, rtol=1e-12, atol=1e-12 * speed)
    # Contact when the surface (z = d/2), not the centre (z = 0), reaches the wall
    t_contact = (positions[k, 2] - d / 2) / -before[2]
    predicted = positions[k] + before * t_contact + after * (dt - t_contact)
    assert np.allclose(positions[k + 1], predicted, rtol=0, atol=1e-12 * 1e-3)
    assert positions[:, 2].min() >= d / 2 * (1 - 1e-9)
    # Outcomes named in the issue
    if (e, mu) == (1.0, 0.0):
        assert after == pytest.approx([speed, 0.0, speed], rel=1e-12)  # leaves at 45 degrees
    elif (e, mu) == (0.0, 1.0):
        assert np.abs(after).max() < 1e-12 * speed  # stops at the wall
    elif (e, mu) == (0.0, 0.0):
        assert after == pytest.approx([speed, 0.0, 0.0], rel=1e-12, abs=1e-12 * speed)  # slides
    else:
        assert after == pytest.approx([0.0, 0.0, speed], rel=1e-12, abs=1e-12 * speed)  # rebounds along the normal


def break_particle_properties(case: Path, old: str, new: str) -> None:
    path = case / "constant" / "particleProperties"
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))


@pytest.mark.solver
@pytest.mark.parametrize(
    ("old", "new", "keyword"),
    [("rhop ", "rhopp ", "rhop"), ("rhop ", "rhop abc; //", "rhop")],
    ids=["missing", "malformed"],
)
def test_broken_particle_properties_names_the_keyword(
    solver: Path, tmp_path: Path, old: str, new: str, keyword: str
) -> None:
    case = tmp_path / "broken"
    write_case(Scene.from_dict(box_scene(run={"dt": 1e-4, "end_time": 2e-4})), case)
    run_tool(["blockMesh"], case, "blockMesh")
    break_particle_properties(case, old, new)
    with pytest.raises(SolverError) as error:
        run_tool(["colloidalFoam"], case, "colloidalFoam")
    message = str(error.value)
    assert "FOAM FATAL" in message and keyword in message
    assert "particleProperties" in message
    # The CLI-level promise: a user sees OpenFOAM's message, not a traceback
    proc = subprocess.run(
        ["python", "-c", "from pycolloid.cli import user_errors\n"
         "from pycolloid.foamenv import run_tool\n"
         f"user_errors(lambda: run_tool(['colloidalFoam'], {str(case)!r}))()"],
        capture_output=True, text=True, check=False,
    )
    assert proc.returncode == 1
    assert "Traceback" not in proc.stderr and keyword in proc.stderr and "FOAM FATAL" in proc.stderr
