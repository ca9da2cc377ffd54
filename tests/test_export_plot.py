"""pycolloid.export and pycolloid.plot: the .pvd series opens in pyvista with the right points at
every time; tracks are polylines by particle id; the PNGs are not blank."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pycolloid.casegen import write_case
from pycolloid.export import export_case
from pycolloid.plot import plot_case, walls
from pycolloid.results import load_case, write_cloud
from pycolloid.run import run_case
from pycolloid.scene import Scene

pv = pytest.importorskip("pyvista")
image = pytest.importorskip("matplotlib.image")

LENGTHS = np.array([1e-3, 2e-4, 1e-4])


def deposition_scene() -> Scene:
    """400 particles of 5 um; 100 of them start within 1 um of the bottom wall, settle and adsorb."""
    rng = np.random.default_rng(5)
    d = 5e-6
    positions = (0.05 + 0.9 * rng.random((400, 3))) * LENGTHS
    positions[positions[:, 1] < 2 * d, 1] += 2 * d
    gx, gz = np.meshgrid(np.linspace(0.05, 0.95, 20) * LENGTHS[0], np.linspace(0.1, 0.9, 5) * LENGTHS[2])
    positions[:100] = np.column_stack([gx.ravel(), d / 2 + rng.random(100) * 1e-6, gz.ravel()])
    return Scene.from_dict({
        "geometry": {"kind": "channel", "lengths": LENGTHS.tolist()},
        "mesh": {"cells": [10, 4, 2]},
        "fluid": {"nu": 9e-7, "rho": 1050.0, "inlet_velocity": 1e-4},
        "particles": {"rho_p": 2650.0, "positions": positions, "diameters": d},
        "walls": {"e": 0.0, "mu": 1.0},
        "physics": {"adsorption": True},
        "run": {"dt": 0.02, "end_time": 0.2, "write_interval": 2},
    }, source="tests/test_export_plot.py")


@pytest.fixture(scope="module")
def deposition_case(solver: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    case = write_case(deposition_scene(), tmp_path_factory.mktemp("export") / "case")
    run_case(case, np=2, progress=False)
    return case


def assert_not_blank(png: Path) -> None:
    pixels = image.imread(png)
    assert pixels.ndim == 3 and pixels.shape[0] > 200 and pixels.shape[1] > 200
    assert pixels[..., :3].var() > 1e-3, f"{png} looks blank"
    # drawn in more than two colours (not just a frame on white)
    assert len(np.unique(pixels[..., :3].reshape(-1, 3).round(2), axis=0)) > 20


@pytest.mark.solver
def test_pvd_opens_in_pyvista_with_every_time(deposition_case: Path) -> None:
    res = load_case(deposition_case)
    out = export_case(deposition_case, tracks=True)
    assert out.pvd == deposition_case / "VTK" / "colloidCloud" / "particles.pvd"
    assert len(out.files) == len(res) == 6
    reader = pv.get_reader(str(out.pvd))
    np.testing.assert_allclose(reader.time_values, res.times)
    for t, particles in zip(reader.time_values, res):
        reader.set_active_time_value(t)
        block = reader.read()[0]
        assert block.n_points == len(particles) == 400
        assert block.n_cells == len(particles)  # one vertex cell each
        np.testing.assert_array_equal(block.points, particles.positions)  # float64, as parsed
        np.testing.assert_array_equal(block.point_data["d"], particles.d)
        np.testing.assert_array_equal(block.point_data["adsorbed"], particles.adsorbed)
        for name in ("U", "h", "Fc", "origId", "origProcId"):
            assert name in block.point_data
    assert int(res[-1].adsorbed.sum()) == 100

    tracks = pv.read(out.tracks)
    assert tracks.n_lines == 400
    assert tracks.n_points == sum(len(p) for p in res)
    ids = np.column_stack([tracks.cell_data["origProcId"], tracks.cell_data["origId"]])
    assert len(np.unique(ids, axis=0)) == 400


@pytest.mark.solver
def test_plots_are_drawn_and_not_blank(deposition_case: Path, tmp_path: Path) -> None:
    pngs = plot_case(deposition_case, tmp_path / "plots")
    assert [p.name for p in pngs] == ["trajectories.png", "deposition.png", "counts.png"]
    for png in pngs:
        assert_not_blank(png)
    ws = walls(deposition_case)
    assert [w.name for w in ws] == ["bottom", "top"]
    assert ws[0].axis == 1 and ws[0].area == pytest.approx(LENGTHS[0] * LENGTHS[2])
    series = load_case(deposition_case).series
    assert series is not None and series["bottom_count"][-1] == 100
    # the solver's coverage is the sum of pi a^2 over the wall's area (physics.md, Adsorption and surface coverage)
    assert series["bottom_coverage"][-1] == pytest.approx(100 * np.pi * 2.5e-6**2 / ws[0].area, rel=1e-12)


@pytest.mark.solver
def test_cli_export_and_plot(deposition_case: Path, tmp_path: Path) -> None:
    main = [sys.executable, "-c", "from pycolloid.cli import main; main()"]
    out = subprocess.run([*main, "export", str(deposition_case), "--out", str(tmp_path / "vtk"), "--tracks"],
                         capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "vtk" / "particles.pvd").exists() and (tmp_path / "vtk" / "tracks.vtp").exists()
    out = subprocess.run([*main, "plot", str(deposition_case), "--out", str(tmp_path / "png")],
                         capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    assert len(list((tmp_path / "png").glob("*.png"))) == 3


def test_export_and_plot_without_a_mesh_or_particles(tmp_path: Path) -> None:
    """Empty clouds export as files with no points; plots still draw."""
    rng = np.random.default_rng(0)
    n = 5
    write_cloud(tmp_path / "0" / "lagrangian" / "colloidCloud", {
        "positions": rng.random((n, 3)), "U": rng.random((n, 3)), "d": np.full(n, 1e-6),
        "origId": np.arange(n), "origProcId": np.zeros(n, np.int64),
    })
    (tmp_path / "0.1").mkdir()
    out = export_case(tmp_path, tracks=True)
    reader = pv.get_reader(str(out.pvd))
    counts = []
    for t in reader.time_values:
        reader.set_active_time_value(t)
        counts.append(reader.read()[0].n_points)
    assert counts == [5, 0]
    assert pv.read(out.tracks).n_lines == 5
    for png in plot_case(tmp_path):
        assert image.imread(png)[..., :3].var() > 1e-4
