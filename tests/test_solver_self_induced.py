"""Two-way coupling with the self-induced velocity removed (coupling selfInducedVelocity).

Real solver runs on small meshes.  A 10 um sphere settling in a closed 1 mm
cube of 10^3 cells (d/dx = 0.1) reaches Stokes' terminal velocity
u_t = d^2 g (rho_p/rho - 1)/(18 nu) to 1 % with the correction, wherever it
sits in its cell, where the uncorrected run is 4-14 % fast (its own drag,
returned to its cell, carries it along).  The correction changes only the
fluid velocity the drag sees, so the total momentum of a periodic box stays
conserved; the particle's impulse history travels with it, so a particle
settling across the processor boundary moves as in serial.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile
from pycolloid.casegen import write_case
from pycolloid.errors import PycolloidError, SceneError
from pycolloid.results import load_case
from pycolloid.run import run_case
from pycolloid.scene import Scene

pytestmark = pytest.mark.solver

L, NU, RHO, RHO_P, G = 1e-3, 9e-7, 1050.0, 2650.0, 9.81


def stokes(d: float) -> float:
    return d**2 * G * (RHO_P / RHO - 1) / (18 * NU)


def settling_box(d: float, position: list[float], method: str, *, cells: int = 10, steps: int = 400,
                 gravity: tuple[float, float, float] = (0.0, 0.0, -G)) -> dict[str, Any]:
    return {
        "geometry": {"kind": "box", "lengths": [L] * 3},
        "mesh": {"cells": [cells] * 3},
        "fluid": {"nu": NU, "rho": RHO, "gravity": list(gravity)},
        "particles": {"rho_p": RHO_P, "list": [{"position": position, "diameter": d, "velocity": [0, 0, 0]}]},
        "physics": {"coupling": "twoWay", "self_induced_velocity": method},
        "run": {"dt": 1e-5, "end_time": steps * 1e-5, "write_interval": steps},
    }


def tighten_solvers(case: Path, tolerance: float = 1e-15) -> None:
    """Fluid solvers converged to round-off: what is compared is the particle physics, not solver residuals."""
    path = case / "system" / "fvSolution"
    text = path.read_text().replace("tolerance       1e-08;", f"tolerance       {tolerance:g};")
    path.write_text(text.replace("relTol          0.05;", "relTol          0;"))


def run(scene: dict[str, Any], case: Path, n_procs: int = 1, tight: bool = False) -> Any:
    write_case(Scene.from_dict(scene), case)
    if tight:
        tighten_solvers(case)
    run_case(case, np=n_procs, progress=False)
    return load_case(case)


@pytest.mark.parametrize("where, offset", [("cell centre", 0.5), ("near a corner", 0.0625)])
def test_corrected_terminal_velocity_is_stokes(solver: Path, tmp_path: Path, where: str, offset: float) -> None:
    d, dx = 10e-6, L / 10
    x = [L / 2 + offset * dx] * 3
    u_t = stokes(d)
    errors = {}
    for method in ("discreteGreen", "none"):
        res = run(settling_box(d, x, method), tmp_path / method)
        errors[method] = -float(res[-1].U[0][2]) / u_t - 1
    print(f"{where}: corrected {errors['discreteGreen']:+.4f}, uncorrected {errors['none']:+.4f}")
    assert abs(errors["discreteGreen"]) < 0.01
    # The uncorrected particle is carried by its own disturbance: at least twice the 1 % tolerance
    assert errors["none"] > 0.02


def test_total_momentum_conserved_with_the_correction(solver: Path, tmp_path: Path) -> None:
    """Periodic box, gravity off, eight 50 um spheres launched through water at rest (one crosses a cyclic face)."""
    cells, d, rho_p = 5, 5e-5, 2000.0
    faces = ("xmin", "xmax", "ymin", "ymax", "zmin", "zmax")
    positions = [[L - 1e-6, 2e-4 + 1e-4 * i, 3e-4 + 5e-5 * i] for i in range(8)]
    velocities = [[0.01, 0.004 * (-1) ** i, -0.002] for i in range(8)]
    scene = {
        "geometry": {"kind": "box", "lengths": [L] * 3, "patches": {f: "cyclic" for f in faces}},
        "mesh": {"cells": [cells] * 3},
        "fluid": {"nu": 1e-6, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": rho_p, "list": [
            {"position": x, "diameter": d, "velocity": u} for x, u in zip(positions, velocities)]},
        "physics": {"coupling": "twoWay", "self_induced_velocity": "discreteGreen"},
        "run": {"dt": 1e-4, "end_time": 3e-3, "write_interval": 1},
    }
    case = tmp_path / "box"
    write_case(Scene.from_dict(scene), case)
    assert "selfInducedVelocity discreteGreen;" in (case / "constant" / "particleProperties").read_text()
    run_case(case, progress=False)
    totals = []
    res = load_case(case)
    for name, state in zip(res.time_names, res):
        m = rho_p * math.pi * state.d**3 / 6
        particles = (m[:, None] * state.U).sum(axis=0)
        _, fields = foamfile.read_foam_file(case / name / "U")
        internal = fields["internalField"]
        values = np.asarray(internal.value if isinstance(internal, foamfile.Uniform) else internal.values, float)
        fluid = 1000.0 * (L / cells) ** 3 * np.broadcast_to(values, (cells**3, 3)).sum(axis=0)
        totals.append((particles, fluid))
    p0 = totals[0][0]
    drift = max(np.abs(p + f - p0).max() for p, f in totals) / np.linalg.norm(p0)
    print(f"total momentum drift / initial: {drift:.2e}")
    assert drift < 1e-10
    # The exchange happened: most of the momentum is in the fluid at the end
    assert np.linalg.norm(totals[-1][1]) > 0.9 * np.linalg.norm(p0)


def test_settling_across_the_processor_boundary_as_in_serial(solver: Path, tmp_path: Path) -> None:
    """Gravity tilted towards +x: the particle starts 20 nm before the plane x = L/2 of a 2 x 1 x 1 split."""
    d = 10e-6
    g = (0.6 * G, 0.0, -0.8 * G)
    scene = settling_box(d, [L / 2 - 2e-8, L / 2 + 2.5e-5, L / 2 + 2.5e-5], "discreteGreen", steps=60, gravity=g)
    scene["run"]["write_interval"] = 10
    serial = run(scene, tmp_path / "serial", tight=True)
    parallel = run({**scene, "parallel": {"n_procs": 2, "method": "simple", "n": [2, 1, 1]}},
                   tmp_path / "parallel", n_procs=2, tight=True)
    decomposed = load_case(tmp_path / "parallel", source="decomposed")
    assert decomposed[0].processor.tolist() == [0] and decomposed[-1].processor.tolist() == [1]
    u_t = stokes(d)
    worst_u = max(float(np.abs(s.U - q.U).max()) for s, q in zip(serial, parallel)) / u_t
    worst_x = max(float(np.abs(s.positions - q.positions).max()) for s, q in zip(serial, parallel)) / d
    print(f"serial - 2 ranks: velocity {worst_u:.1e} of u_t, position {worst_x:.1e} of d")
    assert worst_u < 1e-12 and worst_x < 1e-12
    # The correction acted: the serial particle settles at Stokes' speed, not 10 % faster
    assert abs(float(np.linalg.norm(serial[-1].U[0])) / u_t - 1) < 0.02


def test_unknown_method_is_refused(tmp_path: Path) -> None:
    scene = settling_box(1e-6, [L / 2] * 3, "regularised")
    with pytest.raises(SceneError, match="self_induced_velocity"):
        Scene.from_dict(scene)


def test_solver_refuses_an_unknown_method(solver: Path, tmp_path: Path) -> None:
    case = tmp_path / "bad"
    write_case(Scene.from_dict(settling_box(1e-6, [L / 2 + 5e-5] * 3, "discreteGreen", steps=2)), case)
    path = case / "constant" / "particleProperties"
    path.write_text(path.read_text().replace("selfInducedVelocity discreteGreen;", "selfInducedVelocity stokeslet;"))
    with pytest.raises(PycolloidError, match=r"selfInducedVelocity stokeslet.*valid are"):
        run_case(case, progress=False)


def test_graded_mesh_within_two_percent(solver: Path, tmp_path: Path) -> None:
    """10^3 cells graded by an expansion ratio of 4 along each axis: the particle's cell is a stretched box."""
    d = 10e-6
    scene = settling_box(d, [L / 2 + 6.25e-6] * 3, "discreteGreen")
    scene["mesh"]["grading"] = [4.0, 4.0, 4.0]
    errors = {}
    for method in ("discreteGreen", "none"):
        scene["physics"]["self_induced_velocity"] = method
        res = run(scene, tmp_path / method)
        errors[method] = -float(res[-1].U[0][2]) / stokes(d) - 1
    print(f"graded: corrected {errors['discreteGreen']:+.4f}, uncorrected {errors['none']:+.4f}")
    assert abs(errors["discreteGreen"]) < 0.02
    assert errors["none"] > 0.02


def test_beside_a_wall_the_hindrance_is_not_counted_twice(solver: Path, tmp_path: Path) -> None:
    """A 10 um sphere 75 um from a wall, Brenner's hindered drag on: u_t / lambda_par(h/a) within 2 %.

    The image of its own source in the wall is removed with the free-space disturbance: kept, the
    resolved image would slow the particle a second time (it is the Faxen term lambda_par holds,
    -(9/16) a/l = -3.8 % here once developed).  Uncorrected, the particle is 2.4 % fast.
    """
    from pycolloid import physics

    d, gap = 10e-6, 75e-6
    scene = settling_box(d, [gap, L / 2 + 6.25e-6, L / 2 + 6.25e-6], "discreteGreen", steps=500)
    scene["physics"]["wall_hydrodynamics"] = "Brenner"
    expected = stokes(d) / float(physics.wall_drag_parallel((gap - d / 2) / (d / 2)))
    errors = {}
    for method in ("discreteGreen", "none"):
        scene["physics"]["self_induced_velocity"] = method
        res = run(scene, tmp_path / method)
        errors[method] = -float(res[-1].U[0][2]) / expected - 1
    print(f"beside a wall: corrected {errors['discreteGreen']:+.4f}, uncorrected {errors['none']:+.4f}")
    assert abs(errors["discreteGreen"]) < 0.02
    assert errors["none"] > 0.015


def test_many_particles_in_a_cell_each_removes_only_its_own_disturbance(solver: Path, tmp_path: Path) -> None:
    """Four spheres in one cell (12 um apart around its centre): each sees the other three's disturbance.

    The fluid responds linearly at these Reynolds numbers and the estimate is a property of the cell (its
    value and its corners'), so the three others carry each particle by three times what one particle's own
    disturbance carries it uncorrected at the same place: u = u_t (1 + 3 e_1).
    """
    d, dx = 10e-6, L / 10
    c = L / 2 + 0.5 * dx
    corners = [[c + sx * 6e-6, c + sy * 6e-6, c] for sx in (-1, 1) for sy in (-1, 1)]
    single = run(settling_box(d, corners[0], "none"), tmp_path / "single")
    e1 = -float(single[-1].U[0][2]) / stokes(d) - 1
    scene = settling_box(d, corners[0], "discreteGreen")
    scene["particles"]["list"] = [{"position": x, "diameter": d, "velocity": [0, 0, 0]} for x in corners]
    four = run(scene, tmp_path / "four")
    e4 = -four[-1].U[:, 2] / stokes(d) - 1
    print(f"single uncorrected {e1:+.4f}; four corrected {e4}, expected {3 * e1:+.4f}")
    assert np.allclose(e4, 3 * e1, rtol=0.05)


def test_a_frozen_flow_is_not_corrected(solver: Path, tmp_path: Path) -> None:
    """A frozen flow never takes up the particle's impulse, so there is no disturbance to remove: the
    two-way particle with the correction settles exactly as without it, at Stokes' speed (applied to a
    frozen flow, the correction would remove a wake the flow never had, and slow the particle)."""
    d, dx = 10e-6, L / 10
    x = [L / 2 + 0.5 * dx] * 3
    speeds = {}
    for method in ("discreteGreen", "none"):
        scene = settling_box(d, x, method)
        scene["fluid"]["frozen"] = True
        speeds[method] = -float(run(scene, tmp_path / method)[-1].U[0][2])
    assert speeds["discreteGreen"] == speeds["none"]
    assert speeds["none"] == pytest.approx(stokes(d), rel=1e-3)
