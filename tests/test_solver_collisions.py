"""Hard-sphere particle-particle collisions in the solver (physics.md, Particle collisions).

Real cases, real solver: two-particle collisions conserve momentum and
kinetic energy to 1e-12; a thousand simultaneous first collisions have
isotropic post-collision directions (chi-square over cos(theta) and phi);
the seed makes a run reproducible; the cell pair search collides exactly
the pairs brute force does.  Drag is made negligible by a tiny fluid
density, gravity is off, and the fluid at rest is not solved.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy import stats

from pycolloid import foamfile
from pycolloid.casegen import write_case
from pycolloid.foamenv import run_tool
from pycolloid.scene import Scene

CLOUD = "colloidCloud"
RHO_P = 1050.0


def run_scene(scene: dict[str, Any], case: Path, edit: dict[str, tuple[str, str]] | None = None) -> Path:
    """Write the scene's case, apply text edits {file: (old, new)}, mesh and run it."""
    write_case(Scene.from_dict(scene), case)
    for name, (old, new) in (edit or {}).items():
        path = case / name
        text = path.read_text()
        assert old in text, f"{old!r} not in {path}"
        path.write_text(text.replace(old, new, 1))
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    return case


def cloud_at(time_dir: Path) -> dict[str, np.ndarray]:
    """Position, U, d of a written time, ordered by origId."""
    cloud = time_dir / "lagrangian" / CLOUD
    order = np.argsort(foamfile.read_lagrangian_field(cloud / "origId"))
    return {
        "x": foamfile.read_positions(cloud / "positions").points[order],
        "U": foamfile.read_lagrangian_field(cloud / "U")[order],
        "d": foamfile.read_lagrangian_field(cloud / "d")[order],
    }


def written_times(case: Path) -> list[Path]:
    times = []
    for path in case.iterdir():
        try:
            times.append((float(path.name), path))
        except ValueError:
            continue
    return [p for _, p in sorted(times) if (p / "lagrangian" / CLOUD / "U").exists()]


def collision_count(case: Path) -> int:
    """Total collisions from the last "Collisions:" line of the log."""
    found = re.findall(r"^Collisions: \d+ this step, (\d+) in all", (case / "log.colloidalFoam").read_text(), re.M)
    return int(found[-1])


def box(particles: dict[str, Any], *, length: float, cells: int, dt: float, steps: int,
        write_interval: int = 1, seed: int = 1) -> dict[str, Any]:
    """A closed box of walls, fluid at rest with negligible density, gravity off, hard spheres."""
    return {
        "seed": seed,
        "geometry": {"kind": "box", "lengths": [length] * 3},
        "mesh": {"cells": [cells] * 3},
        "fluid": {"nu": 0.9e-6, "rho": 1e-20, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": RHO_P, **particles},
        "physics": {"collision": "hardSphere"},
        "run": {"dt": dt, "end_time": steps * dt, "write_interval": write_interval},
    }


def momentum_energy(state: dict[str, np.ndarray]) -> tuple[np.ndarray, float, float]:
    """Total momentum, kinetic energy and the momentum scale sum m|u|."""
    m = RHO_P * math.pi * state["d"] ** 3 / 6
    u = state["U"]
    return (m[:, None] * u).sum(axis=0), float((0.5 * m * (u * u).sum(axis=1)).sum()), float((m * np.linalg.norm(u, axis=1)).sum())


@pytest.mark.solver
@pytest.mark.parametrize(
    ("offset", "d2"),
    [(0.0, 1e-6), (math.sqrt(0.5), 1e-6), (0.0, 1.5e-6), (math.sqrt(0.5), 1.5e-6)],
    ids=["head-on", "offset-45", "head-on-unequal", "offset-45-unequal"],
)
def test_two_particle_collision_conserves_momentum_and_energy(
    solver: Path, tmp_path: Path, offset: float, d2: float
) -> None:
    """physics.md, Verification: particle collision: velocities -+0.05 z, head on or touching at 45 degrees."""
    d1, speed, dt = 1e-6, 0.05, 1e-6
    reach = 0.5 * (d1 + d2)
    c = 2.5e-5  # box centre
    dx = offset * reach  # lateral offset: the line of centres is at 45 degrees at contact
    z_gap = 2.5 * reach  # centres 2.5 contact distances apart along z
    particles = {"list": [
        {"position": [c - dx / 2, c, c - z_gap / 2], "diameter": d1, "velocity": [0.0, 0.0, speed]},
        {"position": [c + dx / 2, c, c + z_gap / 2], "diameter": d2, "velocity": [0.0, 0.0, -speed]},
    ]}
    case = run_scene(box(particles, length=5e-5, cells=5, dt=dt, steps=40), tmp_path / "pair")
    states = [cloud_at(t) for t in written_times(case)]
    assert len(states) == 41  # time 0 and 40 steps

    p0, e0, scale = momentum_energy(states[0])
    changed = 0
    for before, after in zip(states, states[1:]):
        if not np.array_equal(before["U"], after["U"]):
            changed += 1
            pb, eb, _ = momentum_energy(before)
            pa, ea, _ = momentum_energy(after)
            assert np.abs(pa - pb).max() <= 1e-12 * scale
            assert abs(ea - eb) <= 1e-12 * eb
            # Elastic: the relative speed is kept (4.63)
            gb = np.linalg.norm(before["U"][0] - before["U"][1])
            ga = np.linalg.norm(after["U"][0] - after["U"][1])
            assert ga == pytest.approx(gb, rel=1e-12)
    assert changed >= 1, "the particles never collided"
    assert changed == collision_count(case)
    p_end, e_end, _ = momentum_energy(states[-1])
    assert np.abs(p_end - p0).max() <= 1e-12 * scale
    assert abs(e_end - e0) <= 1e-12 * e0
    # The collision happened at contact, not before
    first = next(k for k in range(len(states) - 1) if not np.array_equal(states[k]["U"], states[k + 1]["U"]))
    gap_before = np.linalg.norm(states[first]["x"][0] - states[first]["x"][1])
    gap_at = np.linalg.norm(states[first + 1]["x"][0] - states[first + 1]["x"][1])
    assert gap_before >= reach * (1 - 1e-9) or gap_at < reach


def lattice_pairs(n_side: int, spacing: float, d: float, speed: float) -> dict[str, Any]:
    """n_side^3 pairs approaching head on along z, 1.05 d apart: all collide in the first step."""
    centres = (np.arange(n_side) + 0.5) * spacing
    X, Y, Z = np.meshgrid(centres, centres, centres, indexing="ij")
    c = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    half = np.array([0.0, 0.0, 0.525 * d])
    positions = np.empty((2 * len(c), 3))
    positions[0::2], positions[1::2] = c - half, c + half
    velocities = np.zeros_like(positions)
    velocities[0::2, 2], velocities[1::2, 2] = speed, -speed
    return {"positions": positions.tolist(), "diameters": [d] * len(positions), "velocities": velocities.tolist()}


def run_lattice(tmp_path: Path, name: str, seed: int) -> Path:
    d, speed = 1e-6, 0.05
    scene = box(lattice_pairs(10, 1e-5, d, speed), length=1e-4, cells=10, dt=1e-6, steps=2, seed=seed)
    return run_scene(scene, tmp_path / name)


@pytest.mark.solver
def test_thousand_collisions_are_isotropic_and_seeded(solver: Path, tmp_path: Path) -> None:
    """Post-collision relative directions: cos(theta) and phi uniform (4.63-4.64)."""
    case = run_lattice(tmp_path, "seed1", seed=1)
    first = written_times(case)[1]  # after step 1: every pair collided exactly once
    state = cloud_at(first)
    g = state["U"][0::2] - state["U"][1::2]
    speed = np.linalg.norm(g, axis=1)
    assert len(g) == 1000
    assert np.allclose(speed, 0.1, rtol=1e-12)  # relative speed kept
    cos_theta = g[:, 2] / speed
    phi = np.arctan2(g[:, 1], g[:, 0]) % (2 * np.pi)
    n_bins = 10
    counts_cos, _ = np.histogram(cos_theta, bins=n_bins, range=(-1.0, 1.0))
    counts_phi, _ = np.histogram(phi, bins=n_bins, range=(0.0, 2 * np.pi))
    p_cos = stats.chisquare(counts_cos).pvalue
    p_phi = stats.chisquare(counts_phi).pvalue
    print(f"chi-square p-values: cos(theta) {p_cos:.3f}, phi {p_phi:.3f}")
    assert p_cos > 0.01 and p_phi > 0.01
    # Centre-of-mass velocity of every pair unchanged (equal masses: zero)
    assert np.abs(state["U"][0::2] + state["U"][1::2]).max() < 1e-15

    # Same seed: the identical run; another seed: a different one
    again = run_lattice(tmp_path, "seed1-again", seed=1)
    other = run_lattice(tmp_path, "seed2", seed=2)
    for t in written_times(case):
        for name in ("U", "positions"):
            path = Path("lagrangian") / CLOUD / name
            assert (t / path).read_bytes() == (again / t.name / path).read_bytes()
    assert not np.array_equal(cloud_at(other / first.name)["U"], state["U"])


def random_gas(n: int, length: float, d: float, speed: float, seed: int) -> dict[str, Any]:
    """n non-overlapping spheres uniform in the box (away from walls), random velocities."""
    rng = np.random.default_rng(seed)
    points: list[np.ndarray] = []
    while len(points) < n:
        x = rng.uniform(d, length - d, 3)
        if not points or np.min(np.linalg.norm(np.array(points) - x, axis=1)) > 1.05 * d:
            points.append(x)
    velocities = rng.normal(0.0, speed, (n, 3))
    return {"positions": np.array(points).tolist(), "diameters": [d] * n, "velocities": velocities.tolist()}


@pytest.mark.solver
def test_cell_pair_search_finds_the_brute_force_pairs(solver: Path, tmp_path: Path) -> None:
    """A dense gas across many cell faces: both searches give bit-identical runs."""
    particles = random_gas(1500, 1e-4, 2e-6, 0.05, seed=7)
    scene = box(particles, length=1e-4, cells=5, dt=1e-5, steps=20, write_interval=20)
    pair_search = "model           hardSphere;"
    cells = run_scene(scene, tmp_path / "cells",
                      {"constant/particleProperties": (pair_search, pair_search + "\n    pairSearch      cells;")})
    brute = run_scene(scene, tmp_path / "brute",
                      {"constant/particleProperties": (pair_search, pair_search + "\n    pairSearch      bruteForce;")})
    n = collision_count(cells)
    print(f"collisions: {n}")
    assert n > 50
    assert n == collision_count(brute)
    last = written_times(cells)[-1].name
    for name in ("U", "positions"):
        path = Path(last) / "lagrangian" / CLOUD / name
        assert (cells / path).read_bytes() == (brute / path).read_bytes()


@pytest.mark.solver
def test_unknown_collision_model_is_refused_with_the_valid_names(solver: Path, tmp_path: Path) -> None:
    scene = box({"list": [{"position": [2e-5, 2e-5, 2e-5], "diameter": 1e-6}]}, length=5e-5, cells=2, dt=1e-6, steps=1)
    write_case(Scene.from_dict(scene), tmp_path / "bad")
    path = tmp_path / "bad" / "constant" / "particleProperties"
    path.write_text(path.read_text().replace("model           hardSphere;", "model           softSphere;"))
    run_tool(["blockMesh"], tmp_path / "bad", "blockMesh")
    proc = run_tool(["colloidalFoam"], tmp_path / "bad", "colloidalFoam", check=False)
    assert proc.returncode != 0
    assert "softSphere" in proc.stdout and "hardSphere" in proc.stdout and "none" in proc.stdout
