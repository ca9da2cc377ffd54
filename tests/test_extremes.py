"""The extremes of the solver's range: each run must end without a crash, a NaN or a lost particle.

d = 0.1 um at dt = 1e-3 s; 0.1 M (no barrier) against elastic walls at every
dt of the sweep 1e-6 .. 1e-3 s (no tunnelling through the wall); a particle
in the colloidal range of two walls in a corner; 100,000 particles; no force
limit given (the default of docs/particleProperties.md); a particle Courant
number above 1 (a warning, and the result unchanged); an empty cloud; the
end time between two writes.  (Overlapping particles at the start are
refused by scene validation: tests/test_scene_validation.py.)  Also: a
solved flow that changes reaches the particles, a frozen one is interpolated
once.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import forcetable as ft
from pycolloid import physics
from pycolloid.casegen import write_case
from pycolloid.foamenv import run_tool
from pycolloid.results import Particles, load_case, read_series
from pycolloid.scene import Scene

pytestmark = pytest.mark.solver

SIDE = 20e-6  # closed cube of the capture scenes (physics.md, Verification: colloidal capture)
D = 1e-6


def capture(concentration: float = 0.01, d: float = D, gap: float = 0.5e-6, **over: Any) -> dict[str, Any]:
    """A capture scene (physics.md, Verification: colloidal capture): one sphere `gap` above the bottom of a closed 20 um cube, Gregory + LSA."""
    zp, zw = physics.zeta_potentials(concentration)
    scene: dict[str, Any] = {
        "geometry": {"kind": "box", "lengths": [SIDE] * 3},
        "mesh": {"cells": [5, 5, 5]},
        "fluid": {"nu": 0.9e-6, "rho": 1000.0, "gravity": [0.0, 0.0, -9.81]},
        "particles": {"rho_p": 1050.0, "list": [{"position": [SIDE / 2, SIDE / 2, d / 2 + gap], "diameter": d}]},
        "walls": {"e": 0.0, "mu": 1.0},
        "physics": {"van_der_waals": "Gregory", "double_layer": "LSA", "adsorption": True},
        "colloidal": {"hamaker": 0.91e-20, "concentration": concentration, "zeta_particle": zp,
                      "zeta_wall": zw, "force_limit": 1e-9},
        "run": {"dt": 1e-3, "end_time": 8.0, "write_control": "runTime", "write_interval": 2.0},
    }
    for key, value in over.items():
        scene[key] = value
    return scene


def run(data: dict[str, Any], case: Path) -> Path:
    write_case(Scene.from_dict(data), case)
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    return case


def written(case: Path) -> list[Particles]:
    res = load_case(case)
    return [res[i] for i in range(len(res.times))]


def assert_sound(case: Path, n: int, lower: float = 0.0, upper: float = SIDE) -> list[Particles]:
    """Every written time: n particles, finite values, centres at least a radius inside the box."""
    times = written(case)
    assert times, "nothing written"
    for p in times:
        assert len(p) == n, f"t = {p.time}: {len(p)} particles, expected {n}"
        for name, arr in (("positions", p.positions), ("U", p.U), ("d", p.d), ("Fc", p.Fc)):
            assert np.all(np.isfinite(arr)), f"t = {p.time}: non-finite {name}"
        a = p.d[:, None] / 2
        assert np.all(p.positions >= lower + a * (1 - 1e-9)) and np.all(p.positions <= upper - a * (1 - 1e-9)), (
            f"t = {p.time}: a surface crossed a wall"
        )
    series = read_series(case)
    if series is not None:
        assert np.all(series["exited"] == 0) and np.all(series["inDomain"] == n)
    return times


def test_a_0p1_um_particle_at_dt_1e_3(solver: Path, tmp_path: Path) -> None:
    """tau_p = 6.5e-10 s, 1.5 million times shorter than dt: still comes to rest at the separation of physics.md, Equilibrium separation."""
    d = 0.1e-6
    case = run(capture(d=d, gap=50e-9), tmp_path / "small")
    last = assert_sound(case, 1)[-1]
    h_rest = physics.resting_separation("Gregory", "LSA", d / 2, concentration=0.01)
    assert h_rest is not None and not last.adsorbed[0]
    assert last.h[0] == pytest.approx(h_rest, rel=1e-4)


@pytest.mark.parametrize("dt", [1e-6, 1e-5, 1e-4, 1e-3])
def test_no_barrier_and_elastic_walls_never_tunnel(solver: Path, tmp_path: Path, dt: float) -> None:
    """0.1 M: the Van der Waals attraction pulls the sphere onto the wall (no barrier, physics.md, Equilibrium separation), which
    throws it back elastically (e = 1, no adsorption), at 1 mm/s towards the wall to start with."""
    assert physics.resting_separation("Gregory", "LSA", D / 2, concentration=0.1) is None
    scene = capture(0.1, gap=5e-9, walls={"e": 1.0, "mu": 0.0},
                    physics={"van_der_waals": "Gregory", "double_layer": "LSA", "adsorption": False},
                    run={"dt": dt, "end_time": 200 * dt, "write_interval": 20})
    scene["particles"]["list"][0]["velocity"] = [0.0, 0.0, -1e-3]
    times = assert_sound(run(scene, tmp_path / "elastic"), 1)
    assert all(p.h[0] >= -1e-12 * D for p in times[1:])


def test_a_particle_in_the_range_of_two_walls_in_a_corner(solver: Path, tmp_path: Path) -> None:
    """20 nm from the bottom and from the x = 0 wall (both within the 10 d cutoff): the nearest wall's
    force (physics.md, Colloidal forces at a wall) switches between them; it ends resting on the bottom at the resting separation."""
    scene = capture(gap=20e-9)
    scene["particles"]["list"][0]["position"] = [D / 2 + 20e-9, SIDE / 2, D / 2 + 20e-9]
    last = assert_sound(run(scene, tmp_path / "corner"), 1)[-1]
    h_rest = physics.resting_separation("Gregory", "LSA", D / 2, concentration=0.01)
    assert h_rest is not None
    x_gap, z_gap = last.positions[0, 0] - D / 2, last.positions[0, 2] - D / 2
    assert z_gap == pytest.approx(h_rest, rel=1e-4) and x_gap >= z_gap * (1 - 1e-9)


def test_one_hundred_thousand_particles(solver: Path, tmp_path: Path) -> None:
    """A 47^3 lattice (103,823 spheres) in a 1 mm box with DLVO and gravity: 3 steps."""
    n_side, side = 47, 1e-3
    axis = (np.arange(n_side) + 0.5) * side / n_side
    pos = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    scene = capture(geometry={"kind": "box", "lengths": [side] * 3},
                    particles={"rho_p": 1050.0, "positions": pos, "diameters": D},
                    run={"dt": 1e-3, "end_time": 3e-3, "write_interval": 3})
    times = assert_sound(run(scene, tmp_path / "many"), len(pos), upper=side)
    # all settled a little (by id: the solver keeps large clouds in the order of their cells)
    assert len(times) == 2 and np.all(times[-1].sorted_by_id().positions[:, 2] < pos[:, 2])


def test_no_force_limit_given(solver: Path, tmp_path: Path) -> None:
    """Without force_limit: the default (the force at 0.1 nm, below it) keeps 0.01 M at its resting
    separation, and at 0.1 M takes the sphere to the wall without a NaN (with and without adsorption)."""
    def unlimited(concentration: float, adsorption: bool) -> dict[str, Any]:
        scene = capture(concentration, gap=20e-9 if concentration == 0.01 else 5e-9,
                        physics={"van_der_waals": "Gregory", "double_layer": "LSA", "adsorption": adsorption},
                        run={"dt": 1e-3, "end_time": 1.0, "write_control": "runTime", "write_interval": 0.5})
        del scene["colloidal"]["force_limit"]
        return scene

    last = assert_sound(run(unlimited(0.01, True), tmp_path / "rest"), 1)[-1]
    assert last.h[0] == pytest.approx(physics.resting_separation("Gregory", "LSA", D / 2, concentration=0.01),
                                      rel=1e-4)
    assert assert_sound(run(unlimited(0.1, True), tmp_path / "adsorb"), 1)[-1].adsorbed[0]
    assert_sound(run(unlimited(0.1, False), tmp_path / "contact"), 1)


def test_default_force_limit_is_the_force_at_the_minimum_separation(solver: Path, tmp_path: Path) -> None:
    """colloidForceTable: below 0.1 nm F_total keeps its 0.1 nm value; from 0.1 nm on it is the models' sum."""
    case = ft.write_table_case(tmp_path / "table", ft.colloidal_dict("Gregory", "LSA"))
    h = np.array([1e-12, 1e-11, 5e-11, 1e-10, 2e-10, 1e-9])
    t = ft.force_table(case, h, D)
    at_min = physics.colloidal_force("Gregory", "LSA", 1e-10, D / 2)
    assert np.all(t.F_total[:4] == t.F_total[3]) and t.F_total[3] == pytest.approx(at_min, rel=1e-12)
    assert t.F_total[4:] == pytest.approx(physics.colloidal_force("Gregory", "LSA", h[4:], D / 2), rel=1e-12)
    assert t.F_vdw[0] == pytest.approx(physics.vdw_force("Gregory", 1e-12, D / 2), rel=1e-12)  # models unclipped


def courant_scene(dt: float) -> dict[str, Any]:
    """A triply periodic 1 mm box of 10^3 cells, uniform flow 5 mm/s along x: Co = U dt / 0.1 mm."""
    u, side = 5e-3, 1e-3
    ut = physics.stokes_terminal_velocity(D, 2650.0, 1000.0, 0.9e-6)
    return {
        "geometry": {"kind": "box", "lengths": [side] * 3,
                     "patches": {f: "cyclic" for f in ("xmin", "xmax", "ymin", "ymax", "zmin", "zmax")}},
        "mesh": {"cells": [10, 10, 10]},
        "fluid": {"nu": 0.9e-6, "rho": 1000.0, "gravity": [0.0, 0.0, -9.81], "initial_velocity": [u, 0.0, 0.0]},
        "particles": {"rho_p": 2650.0, "list": [{"position": [0.05e-3, 0.5e-3, 0.5e-3], "diameter": D,
                                                 "velocity": [u, 0.0, -ut]}]},
        "physics": {"van_der_waals": "Gregory", "double_layer": "LSA"},
        "colloidal": {"hamaker": 0.91e-20, "concentration": 0.01, "zeta_particle": -0.02, "zeta_wall": -0.023},
        "run": {"dt": dt, "end_time": 1.0, "write_control": "runTime", "write_interval": 1.0},
    }


def test_particle_courant_number_above_one(solver: Path, tmp_path: Path) -> None:
    """Co = 5 (five cells per step): the solver warns once, and the particle, tracked face by face
    with its velocity updated at every face, ends where the Co = 0.5 run and the flow put it."""
    fast = run(courant_scene(0.1), tmp_path / "co5")
    slow = run(courant_scene(0.01), tmp_path / "co05")
    log = (fast / "log.colloidalFoam").read_text()
    assert len(re.findall(r"particle Courant number \S+ > 1", log)) == 1
    assert "particle Courant number" not in (slow / "log.colloidalFoam").read_text()
    end_fast, end_slow = written(fast)[-1], written(slow)[-1]
    assert len(end_fast) == len(end_slow) == 1
    ut = physics.stokes_terminal_velocity(D, 2650.0, 1000.0, 0.9e-6)
    expected = np.array([(0.05e-3 + 5e-3 * 1.0) % 1e-3, 0.5e-3, 0.5e-3 - ut * 1.0])
    assert np.allclose(end_fast.positions[0], expected, rtol=0, atol=1e-12)
    assert np.allclose(end_slow.positions[0], expected, rtol=0, atol=1e-12)


def test_an_empty_cloud(solver: Path, tmp_path: Path) -> None:
    scene = capture(particles={"rho_p": 1050.0}, run={"dt": 1e-3, "end_time": 0.01, "write_interval": 5})
    case = run(scene, tmp_path / "empty")
    times = written(case)
    assert [len(p) for p in times] == [0] * len(times) and len(times) >= 2
    assert "Cloud: particles 0 adsorbed 0 exited 0 injected 0" in (case / "log.colloidalFoam").read_text()


def test_the_end_time_between_two_writes(solver: Path, tmp_path: Path) -> None:
    """end_time 1.0 s, writes every 0.3 s: the run ends normally after its last step (OpenFOAM writes
    0.3, 0.6, 0.9 only); the deposition table holds every step, the last at t = 1 with the particle in."""
    scene = capture(gap=20e-9, run={"dt": 0.01, "end_time": 1.0, "write_control": "runTime",
                                    "write_interval": 0.3})
    case = run(scene, tmp_path / "between")
    log = (case / "log.colloidalFoam").read_text()
    assert log.rstrip().endswith("End") and "Time = 1\n" in log
    assert_sound(case, 1)
    series = read_series(case)
    assert series is not None and series["time"][-1] == pytest.approx(1.0) and series["inDomain"][-1] == 1


def developing_channel(frozen: bool) -> dict[str, Any]:
    """A 2 mm channel, the fluid at rest at t = 0 and 0.02 m/s through the inlet; a sphere at rest mid-gap."""
    return {
        "geometry": {"kind": "channel", "lengths": [2e-3, 3e-4, 2e-4]},
        "mesh": {"cells": [20, 6, 2]},
        "fluid": {"nu": 0.9e-6, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0], "inlet_velocity": 0.02,
                  "frozen": frozen},
        "particles": {"rho_p": 1050.0, "list": [{"position": [0.5e-3, 1.5e-4, 1e-4], "diameter": D}]},
        "run": {"dt": 1e-4, "end_time": 0.02, "write_control": "runTime", "write_interval": 0.02},
    }


def test_the_particles_see_a_solved_flow_change_and_a_frozen_one_not(solver: Path, tmp_path: Path) -> None:
    """The cell-to-point interpolation of U is built once for a frozen flow but again every
    step the flow is solved: the fluid at rest at t = 0 starts moving at the first solve, and the
    particle follows it (a stale interpolation of the resting fluid would hold it at rest)."""
    moving = written(run(developing_channel(False), tmp_path / "solved"))[-1]
    frozen = written(run(developing_channel(True), tmp_path / "frozen"))[-1]
    assert len(moving) == len(frozen) == 1
    assert moving.U[0, 0] > 0.01  # carried at nearly the mid-gap speed (1.5 x 0.02 m/s for a developed profile)
    assert moving.positions[0, 0] > 0.5e-3 + 1e-4  # moved > 0.1 mm in 0.02 s
    assert np.all(frozen.U[0] == 0)  # the frozen fluid at rest: never set moving
    assert np.allclose(frozen.positions[0], [0.5e-3, 1.5e-4, 1e-4], rtol=0, atol=1e-15)
