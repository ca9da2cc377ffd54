"""Two-way momentum coupling in the solver (physics.md, Two-way coupling).

A box periodic in all three directions (cyclic patches), gravity off,
particles launched through water at rest: with `twoWay` the fluid gains the
momentum the particles lose, so fluid plus particles keep their total to
1e-6 of the particles' initial momentum; one-way, the fluid stays at rest.
One particle starts next to a cyclic face and crosses it.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile
from pycolloid.casegen import write_case
from pycolloid.foamenv import run_tool
from pycolloid.scene import Scene

CLOUD = "colloidCloud"
L, CELLS, RHO, RHO_P, D = 1e-3, 5, 1000.0, 2000.0, 5e-5


def run_scene(scene: dict[str, Any], case: Path, props_extra: str = "") -> Path:
    write_case(Scene.from_dict(scene), case)
    if props_extra:
        path = case / "constant" / "particleProperties"
        path.write_text(path.read_text() + "\n" + props_extra + "\n")
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    return case


def periodic_box(coupling: str) -> dict[str, Any]:
    """Eight 50 um particles (tau_p ~ 0.3 ms, Re ~ 0.5) at 1 cm/s through water at rest."""
    positions = [[L - 1e-6, 2e-4 + 1e-4 * i, 3e-4 + 5e-5 * i] for i in range(8)]  # next to the xmax cyclic face
    velocities = [[0.01, 0.004 * (-1) ** i, -0.002] for i in range(8)]
    faces = ("xmin", "xmax", "ymin", "ymax", "zmin", "zmax")
    return {
        "geometry": {"kind": "box", "lengths": [L] * 3, "patches": {f: "cyclic" for f in faces}},
        "mesh": {"cells": [CELLS] * 3},
        "fluid": {"nu": 1e-6, "rho": RHO, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": RHO_P, "list": [
            {"position": x, "diameter": D, "velocity": u} for x, u in zip(positions, velocities)]},
        "physics": {"coupling": coupling},
        "run": {"dt": 1e-4, "end_time": 3e-3, "write_interval": 1},
    }


def times(case: Path) -> list[Path]:
    found = []
    for path in case.iterdir():
        try:
            found.append((float(path.name), path))
        except ValueError:
            continue
    return [p for _, p in sorted(found)]


def momenta(time_dir: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Particle momentum, fluid momentum rho sum U V (uniform cells), first particle's position."""
    cloud = time_dir / "lagrangian" / CLOUD
    d = foamfile.read_lagrangian_field(cloud / "d")
    u = foamfile.read_lagrangian_field(cloud / "U")
    x = foamfile.read_positions(cloud / "positions").points
    particles = (RHO_P * math.pi * d**3 / 6)[:, None] * u
    _, fields = foamfile.read_foam_file(time_dir / "U")
    internal = fields["internalField"]
    values = np.asarray(internal.value if isinstance(internal, foamfile.Uniform) else internal.values, dtype=float)
    values = np.broadcast_to(values, (CELLS**3, 3))
    fluid = RHO * (L / CELLS) ** 3 * values.sum(axis=0)
    return particles.sum(axis=0), fluid, x[np.argmax(x[:, 1] < 2.5e-4)]


@pytest.mark.solver
def test_two_way_coupling_conserves_total_momentum(solver: Path, tmp_path: Path) -> None:
    case = run_scene(periodic_box("twoWay"), tmp_path / "twoWay")
    assert "Fluid solve skipped" not in (case / "log.colloidalFoam").read_text()
    states = [momenta(t) for t in times(case)]
    assert len(states) == 31
    p0, f0, _ = states[0]
    assert np.all(f0 == 0)
    scale = np.linalg.norm(p0)
    drift = max(np.abs(p + f - p0).max() for p, f, _ in states) / scale
    print(f"coupled momentum drift / initial particle momentum: {drift:.2e}")
    assert drift < 1e-6
    p_end, f_end, x_end = states[-1]
    # The exchange is real: the particles gave most of their momentum to the fluid
    assert np.linalg.norm(p_end) < 0.05 * scale
    assert np.linalg.norm(f_end) > 0.95 * scale
    # ... and the first particle crossed the cyclic face at x = L
    assert x_end[0] < 1e-5


@pytest.mark.solver
def test_one_way_coupling_leaves_the_fluid_at_rest(solver: Path, tmp_path: Path) -> None:
    # The fluid is solved (solveFluid true), yet nothing sets it moving
    case = run_scene(periodic_box("oneWay"), tmp_path / "oneWay", "solveFluid true;")
    log = (case / "log.colloidalFoam").read_text()
    assert "Fluid solve skipped" not in log and "Solving for Ux" in log
    states = [momenta(t) for t in times(case)]
    p0 = states[0][0]
    for _, f, _ in states:
        assert np.all(f == 0)
    # One-way: the particles still slow down by drag, the fluid gains nothing
    assert np.linalg.norm(states[-1][0]) < 1e-3 * np.linalg.norm(p0)
    for t in times(case)[1:]:
        _, fields = foamfile.read_foam_file(t / "U")
        internal = fields["internalField"]
        assert isinstance(internal, foamfile.Uniform) or not np.any(np.asarray(internal.values))


@pytest.mark.solver
def test_fluid_at_rest_one_way_is_not_solved(solver: Path, tmp_path: Path) -> None:
    """solveFluid auto (the default) skips the solve; the particles move the same."""
    skipped = run_scene(periodic_box("oneWay"), tmp_path / "auto")
    solved = run_scene(periodic_box("oneWay"), tmp_path / "solved", "solveFluid true;")
    log = (skipped / "log.colloidalFoam").read_text()
    assert "Fluid solve skipped (solveFluid auto)" in log and "Solving for Ux" not in log
    last = times(skipped)[-1].name
    for name in ("U", "positions"):
        path = Path(last) / "lagrangian" / CLOUD / name
        assert (skipped / path).read_bytes() == (solved / path).read_bytes()
