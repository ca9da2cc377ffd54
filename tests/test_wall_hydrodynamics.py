"""Hydrodynamic wall interactions: hindered drag and diffusion near a wall.

- The solver's lambda_perp, lambda_par, f* and d lambda_perp/dx (the
  wallHydrodynamicsTable utility, the code the particles use) equal
  pycolloid.physics to 1e-12 relative.
- Spheres settling under gravity (no DLVO, no Brownian motion) approach the
  wall at u_Stokes/lambda_perp(h/a) within 1 % for h/a from 0.01 to 100, and
  slide along it (gravity parallel to the wall) at u_Stokes/lambda_par.
- Brownian spheres above a wall under gravity, started uniformly, reach the
  barometric height distribution within 5 %; without the drift term
  dD_perp/dz they pile up at the wall instead.
- With wallHydrodynamics none nothing changes (the other tests: every
  earlier result is unchanged).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile, physics
from pycolloid.casegen import write_case
from pycolloid.foamenv import run_tool
from pycolloid.results import Particles, load_case
from pycolloid.scene import Scene

pytestmark = pytest.mark.solver

NU, RHO = 0.9e-6, 1000.0
LATERAL_CYCLIC = {"xmin": "cyclic", "xmax": "cyclic", "ymin": "cyclic", "ymax": "cyclic"}


def run(data: dict[str, Any], case: Path, drift: bool = True) -> list[Particles]:
    write_case(Scene.from_dict(data), case)
    if not drift:  # a switch for this demonstration only: not a scene key
        path = case / "constant" / "particleProperties"
        text = path.read_text()
        assert "model           Brenner;" in text
        path.write_text(text.replace("model           Brenner;", "model           Brenner;\n    drift           false;"))
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    res = load_case(case)
    return [res[i].sorted_by_id() for i in range(len(res.times))]


def test_solver_corrections_equal_numpy(solver: Path, tmp_path: Path) -> None:
    case = tmp_path / "table"
    (case / "system").mkdir(parents=True)
    (case / "constant").mkdir()
    foamfile.write_foam_file(case / "system" / "controlDict",
                             {"application": "wallHydrodynamicsTable", "startFrom": "startTime", "startTime": 0,
                              "stopAt": "endTime", "endTime": 1, "deltaT": 1, "writeControl": "timeStep",
                              "writeInterval": 1}, location="system")
    foamfile.write_foam_file(case / "constant" / "particleProperties",
                             {"wallHydrodynamics": {"model": foamfile.Word("Brenner")}}, location="constant")
    x = np.geomspace(1e-6, 1e6, 121)
    run_tool(["wallHydrodynamicsTable", "-x", "(" + " ".join(repr(float(v)) for v in x) + ")"], case, "table")
    table = np.loadtxt(case / "postProcessing" / "wallHydrodynamicsTable" / "table.dat", comments="#")
    assert np.array_equal(table[:, 0], x)
    for column, ref in ((1, physics.wall_drag_normal(x)), (2, physics.wall_drag_parallel(x)),
                        (3, physics.wall_shear_force_factor(x)), (4, physics.wall_drag_normal_derivative(x))):
        rel = np.abs(table[:, column] - ref) / np.abs(ref)
        assert rel.max() <= 1e-12, f"column {column}: max relative difference {rel.max():.3g}"
    # And the closed form the solver uses is within the required 0.5 % of Brenner's series
    xs = np.geomspace(1e-3, 1e3, 61)
    assert np.abs(physics.wall_drag_normal(xs) / physics.brenner_series(xs) - 1).max() < 5e-3


X = np.geomspace(0.01, 100, 13)  # h/a of the settling spheres
D_SETTLE, RHO_P_SETTLE = 10e-6, 2650.0  # u_Stokes = 0.1 mm/s, Re = 1e-3, tau_p = 16 us << dt


def settling_scene(gravity: list[float], model: str) -> dict[str, Any]:
    """13 spheres at h/a = 0.01 .. 100 above the bottom of a 2.5 mm tall layer, cyclic sideways."""
    a, side = D_SETTLE / 2, 0.3e-3
    x_pos = (np.arange(len(X)) + 0.5) * side / len(X)
    pos = np.column_stack([x_pos, np.full(len(X), side / 2), a + X * a])
    return {
        "geometry": {"kind": "box", "lengths": [side, side, 2.5e-3], "patches": LATERAL_CYCLIC},
        "mesh": {"cells": [1, 1, 1]},
        "fluid": {"nu": NU, "rho": RHO, "gravity": gravity},
        "particles": {"rho_p": RHO_P_SETTLE, "positions": pos, "diameters": D_SETTLE},
        "physics": {"wall_hydrodynamics": model, "wall_hydrodynamics_cutoff": 1000.0},
        "run": {"dt": 1e-3, "end_time": 3e-3, "write_interval": 3},
    }


@pytest.mark.parametrize("direction", ["normal", "parallel"])
def test_settling_velocity_is_stokes_over_lambda(solver: Path, tmp_path: Path, direction: str) -> None:
    """After 3 steps (dt = 60 tau_p) each sphere moves at u_Stokes/lambda(h/a) of its written h."""
    gravity = [0.0, 0.0, -9.81] if direction == "normal" else [9.81, 0.0, 0.0]
    last = run(settling_scene(gravity, "Brenner"), tmp_path / "brenner")[-1]
    a = D_SETTLE / 2
    u_stokes = physics.stokes_terminal_velocity(D_SETTLE, RHO_P_SETTLE, RHO, NU)
    x = last.h / a
    assert x.min() < 0.0101 and x.max() > 99.9  # the spheres still span h/a = 0.01 .. 100
    if direction == "normal":
        speed, lam = -last.U[:, 2], physics.wall_drag_normal(x)
    else:
        speed, lam = last.U[:, 0], physics.wall_drag_parallel(x)
    error = np.abs(speed * lam / u_stokes - 1)
    assert error.max() < 0.01, f"max |u lambda/u_Stokes - 1| = {error.max():.3g} at h/a = {x[error.argmax()]:.3g}"
    # Without the corrections (where no sphere has reached the wall yet): plain Stokes
    plain = run(settling_scene(gravity, "none"), tmp_path / "none")[-1]
    free = X >= 1
    speed = -plain.U[free, 2] if direction == "normal" else plain.U[free, 0]
    assert speed == pytest.approx(np.full(free.sum(), u_stokes), rel=1e-5)  # 3 steps: (1/62)^3 short


D_B, RHO_P_B = 1e-6, 2650.0  # sedimentation length 0.486 um, about the radius
ELL = physics.sedimentation_length(D_B / 2, RHO_P_B, RHO, 9.81)
HEIGHT = 3 * ELL  # range of the centre: box height minus d


def barometric_scene() -> dict[str, Any]:
    """2025 Brownian spheres, centres uniform over the height, in a cyclic layer between two walls."""
    n, side = 45, 50e-6
    axis = (np.arange(n) + 0.5) * side / n
    xy = np.stack(np.meshgrid(axis, axis, indexing="ij"), axis=-1).reshape(-1, 2)
    z = D_B / 2 + np.random.default_rng(1).uniform(0.0, HEIGHT, len(xy))
    return {
        "geometry": {"kind": "box", "lengths": [side, side, HEIGHT + D_B], "patches": LATERAL_CYCLIC},
        "mesh": {"cells": [1, 1, 1]},
        "fluid": {"nu": NU, "rho": RHO, "gravity": [0.0, 0.0, -9.81]},
        "particles": {"rho_p": RHO_P_B, "positions": np.column_stack([xy, z]), "diameters": D_B},
        "physics": {"wall_hydrodynamics": "Brenner", "brownian": True},
        "run": {"dt": 2e-3, "end_time": 4.0, "write_control": "runTime", "write_interval": 0.5},
    }


def distance_to_barometric(times: list[Particles]) -> tuple[float, float, float]:
    """Heights pooled over t >= 3 s (about 6 relaxation times l^2/D in): (KS distance to the barometric
    CDF, mean height / its barometric value, fraction below 0.1 l / its barometric value)."""
    z = np.sort(np.concatenate([p.positions[:, 2] - D_B / 2 for p in times if p.time >= 3.0 - 1e-9]))
    assert len(z) == 3 * 2025
    cdf = physics.barometric_cdf(z, HEIGHT, D_B / 2, rho_p=RHO_P_B)
    n = len(z)
    ks = max(np.abs(np.arange(1, n + 1) / n - cdf).max(), np.abs(np.arange(n) / n - cdf).max())
    grid = np.linspace(0.0, HEIGHT, 20001)
    pdf = physics.barometric_distribution(grid, HEIGHT, D_B / 2, rho_p=RHO_P_B)
    mean = float(np.sum(grid * pdf) / np.sum(pdf))
    low = physics.barometric_cdf(0.1 * ELL, HEIGHT, D_B / 2, rho_p=RHO_P_B)
    return float(ks), float(z.mean() / mean), float(np.mean(z < 0.1 * ELL) / low)


def test_brownian_spheres_reach_the_barometric_distribution_only_with_the_drift(solver: Path, tmp_path: Path) -> None:
    with_drift = distance_to_barometric(run(barometric_scene(), tmp_path / "drift"))
    ks, mean, low = with_drift
    assert ks < 0.05 and abs(mean - 1) < 0.05 and abs(low - 1) < 0.2, with_drift
    without = distance_to_barometric(run(barometric_scene(), tmp_path / "nodrift", drift=False))
    ks, mean, low = without
    assert ks > 0.2 and mean < 0.9 and low > 3, without  # piled up at the wall
