"""Particle pairs across processor boundaries: collisions and pair forces in parallel.

Real cases, real solver, serial and on 2 ranks (decomposePar simple 2 x 1 x
1: the processor boundary is the plane x = L/2).  Each processor receives
copies of the other's particles within reach of its mesh, so a pair
straddling the boundary is seen by both; a collision draws its direction
from a generator seeded by the pair's global ids.  A head-on collision of
two spheres on either side of the boundary then gives the serial velocities
(to 1e-12) and conserves momentum, counted once; two spheres held by their
DLVO force across the boundary rest at the serial separation (to 1e-12) and
at pycolloid.physics.pair_resting_separation; a gas of 400 spheres colliding
across the boundary (81 collisions in 20 steps) has the serial collisions and
velocities.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import physics as p
from pycolloid.casegen import write_case
from pycolloid.results import Particles, load_case
from pycolloid.run import run_case
from pycolloid.scene import Scene

pytestmark = pytest.mark.solver

RHO_P = 1050.0
PARALLEL = {"n_procs": 2, "method": "simple", "n": [2, 1, 1]}


def run(scene: dict[str, Any], case: Path, n_procs: int) -> list[Particles]:
    """The particles (sorted by id) at every written time of a serial or 2-rank run."""
    if n_procs > 1:
        scene = {**scene, "parallel": PARALLEL}
    write_case(Scene.from_dict(scene), case)
    run_case(case, np=n_procs, progress=False)
    res = load_case(case)
    return [res[i].sorted_by_id() for i in range(len(res.times))]


def collisions(case: Path) -> int:
    found = re.findall(r"^Collisions: \d+ this step, (\d+) in all", (case / "log.colloidalFoam").read_text(), re.M)
    return int(found[-1])


def box(particles: list[dict[str, Any]], *, length: float, cells: int, dt: float, steps: int,
        physics: dict[str, Any], rho: float = 1e-20, colloidal: dict[str, Any] | None = None,
        write_interval: int = 1) -> dict[str, Any]:
    scene: dict[str, Any] = {
        "geometry": {"kind": "box", "lengths": [length] * 3},
        "mesh": {"cells": [cells] * 3},
        "fluid": {"nu": 0.9e-6, "rho": rho, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": RHO_P, "list": particles},
        "physics": physics,
        "run": {"dt": dt, "end_time": steps * dt, "write_interval": write_interval},
    }
    if colloidal:
        scene["colloidal"] = colloidal
    return scene


def momentum(state: Particles) -> tuple[np.ndarray, float]:
    m = RHO_P * math.pi * state.d**3 / 6
    return (m[:, None] * state.U).sum(axis=0), float((m * np.linalg.norm(state.U, axis=1)).sum())


def test_head_on_collision_across_the_processor_boundary(solver: Path, tmp_path: Path) -> None:
    d1, d2, speed, length = 1e-6, 1.5e-6, 0.05, 5e-5
    reach = 0.5 * (d1 + d2)
    c = length / 2  # the processor boundary
    particles = [
        {"position": [c - 1.25 * reach, c + 0.1e-6, c + 0.2e-6], "diameter": d1, "velocity": [speed, 0.0, 0.0]},
        {"position": [c + 1.25 * reach, c + 0.3e-6, c + 0.2e-6], "diameter": d2, "velocity": [-speed, 0.0, 0.0]},
    ]
    scene = box(particles, length=length, cells=2, dt=1e-6, steps=30, physics={"collision": "hardSphere"})
    serial = run(scene, tmp_path / "serial", 1)
    parallel = run(scene, tmp_path / "parallel", 2)
    assert len(serial) == len(parallel) == 31
    assert collisions(tmp_path / "serial") == collisions(tmp_path / "parallel") == 1  # counted once
    # Collided while on different processors
    decomposed = load_case(tmp_path / "parallel", source="decomposed")
    first = next(k for k in range(30) if not np.array_equal(serial[k].U, serial[k + 1].U))
    at = decomposed[first + 1].sorted_by_id()
    assert at.processor is not None and sorted(at.processor.tolist()) == [0, 1]
    assert at.positions[0, 0] < c < at.positions[1, 0]

    worst = 0.0
    p0, scale = momentum(serial[0])
    for s, q in zip(serial, parallel):
        worst = max(worst, float(np.abs(s.U - q.U).max()) / speed)
        pq, _ = momentum(q)
        assert np.abs(pq - p0).max() <= 1e-12 * scale
    print(f"serial - parallel velocities: {worst:.1e} of the speed")
    assert worst <= 1e-12
    assert not np.allclose(serial[-1].U[:, 0], [speed, -speed])  # they did collide


def test_dlvo_pair_across_the_boundary_rests_at_the_serial_separation(solver: Path, tmp_path: Path) -> None:
    vdw, edl, conc, d, length = "Gregory", "LSA", 0.01, 1e-6, 40e-6
    h_star = p.pair_resting_separation(vdw, edl, concentration=conc)
    assert h_star is not None
    zp, zw = p.zeta_potentials(conc)
    c = length / 2
    half = 0.5 * (d + 1.3 * h_star)
    particles = [{"position": [c + s * half, c + 0.1e-6, c + 0.2e-6], "diameter": d} for s in (-1, 1)]
    scene = box(particles, length=length, cells=2, dt=2e-6, steps=500, rho=1000.0, write_interval=50,
                physics={"van_der_waals": vdw, "double_layer": edl, "particle_particle": True},
                colloidal={"hamaker": p.HAMAKER_DEFAULT, "concentration": conc, "zeta_particle": zp, "zeta_wall": zw})
    serial = run(scene, tmp_path / "serial", 1)
    parallel = run(scene, tmp_path / "parallel", 2)
    decomposed = load_case(tmp_path / "parallel", source="decomposed")
    assert sorted(decomposed[-1].sorted_by_id().processor.tolist()) == [0, 1]  # type: ignore[union-attr]

    def gap(s: Particles) -> float:
        return float(np.linalg.norm(s.positions[1] - s.positions[0]) - d)

    u_max = max(float(np.abs(s.U).max()) for s in serial)
    worst_u = max(float(np.abs(s.U - q.U).max()) for s, q in zip(serial, parallel)) / u_max
    worst_h = max(abs(gap(s) - gap(q)) for s, q in zip(serial, parallel)) / h_star
    rel = (gap(parallel[-1]) - h_star) / h_star
    print(f"serial - parallel: velocities {worst_u:.1e} of the largest, gaps {worst_h:.1e} of h*; "
          f"parallel gap - h*: {rel:.1e} of h*")
    assert worst_u <= 1e-12 and worst_h <= 1e-12
    assert abs(rel) < 1e-4


def test_gas_colliding_across_the_boundary_as_in_serial(solver: Path, tmp_path: Path) -> None:
    """400 spheres in a slab about the boundary, random velocities: the same collisions on 1 and 2 ranks."""
    n, d, length = 400, 2e-6, 1e-4
    rng = np.random.default_rng(3)
    points: list[np.ndarray] = []
    while len(points) < n:
        x = np.array([rng.uniform(0.4, 0.6), rng.uniform(0.02, 0.98), rng.uniform(0.02, 0.98)]) * length
        if not points or np.min(np.linalg.norm(np.array(points) - x, axis=1)) > 1.05 * d:
            points.append(x)
    velocities = rng.normal(0.0, 0.05, (n, 3))
    particles = [{"position": x.tolist(), "diameter": d, "velocity": u.tolist()} for x, u in zip(points, velocities)]
    scene = box(particles, length=length, cells=4, dt=1e-5, steps=20, physics={"collision": "hardSphere"},
                write_interval=20)
    serial = run(scene, tmp_path / "serial", 1)
    parallel = run(scene, tmp_path / "parallel", 2)
    n_serial, n_parallel = collisions(tmp_path / "serial"), collisions(tmp_path / "parallel")
    worst = float(np.abs(serial[-1].U - parallel[-1].U).max()) / 0.05
    print(f"collisions: serial {n_serial}, parallel {n_parallel}; velocities differ by {worst:.1e} of the speed")
    assert n_serial > 50
    assert n_parallel == n_serial
    assert worst <= 1e-12
