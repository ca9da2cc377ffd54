"""Adsorption, the deposition table and particle accounting (physics.md, Adsorption and surface coverage).

Particles aimed at known walls adsorb (h/a <= H0) when their surface
reaches the wall, stay there, and are counted on that wall's patch; the
coverage is sum(pi a^2) / patch area; `postProcessing/colloidCloud/0/
deposition.dat` says so every step, with the accounting initial + injected
= inDomain + exited.  A run resumed from a written time continues exactly
the uninterrupted run (counters, random draws, per-particle h, Fc,
adsorbed); a parallel run (scotch decomposition) gives the serial h, Fc,
adsorbed and the same table.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile
from pycolloid.casegen import write_case
from pycolloid.errors import SolverError
from pycolloid.foamenv import run_tool
from pycolloid.scene import FACES, Scene

CLOUD = "colloidCloud"
L, DT, STEPS = 1e-4, 1e-4, 20
FIELDS = ("d", "U", "h", "Fc", "adsorbed", "adsorbedPatch", "origId")


def write(scene: dict[str, Any], case: Path) -> Path:
    write_case(Scene.from_dict(scene), case)
    run_tool(["blockMesh"], case, "blockMesh")
    return case


def solve(case: Path, np_: int = 1) -> None:
    if np_ == 1:
        run_tool(["colloidalFoam"], case, "colloidalFoam")
    else:
        run_tool(["decomposePar", "-force"], case, "decomposePar")
        # decomposePar writes `coordinates` but copies `geometry positions;` (OPENFOAM-NOTES)
        for props in case.glob("processor*/*/uniform/lagrangian/*/cloudProperties"):
            props.write_text(props.read_text().replace("geometry        positions;", "geometry        coordinates;"))
        run_tool(["mpirun", "-np", str(np_), "colloidalFoam", "-parallel"], case, "colloidalFoam")


def aimed(d: float, x: list[float], u: list[float]) -> dict[str, Any]:
    return {"position": x, "diameter": d, "velocity": u}


# Drag and gravity are off: the particles fly straight at 1 mm/s (0.1 um per step)
# and adsorb in the step their surface reaches the wall.
V = 1e-3
PARTICLES = [
    aimed(1e-6, [2e-5, 3e-5, 0.5e-6 + 1.05e-6], [0.0, 0.0, -V]),  # gap 1.05 um -> zmin in step 11
    aimed(2e-6, [5e-5, 5e-5, 1e-6 + 0.55e-6], [0.0, 0.0, -V]),  # gap 0.55 um -> zmin in step 6
    aimed(1e-6, [7e-5, 4e-5, 0.5e-6 + 3.05e-6], [0.0, 0.0, -V]),  # gap 3.05 um -> zmin in step 31 (not reached)
    aimed(1.5e-6, [4e-5, 6e-5, L - 0.75e-6 - 0.35e-6], [0.0, 0.0, V]),  # gap 0.35 um -> zmax in step 4
    aimed(1e-6, [0.5e-6 + 0.15e-6, 2e-5, 2e-5], [-V, 0.0, 0.0]),  # gap 0.15 um -> xmin in step 2
    aimed(1e-6, [5e-5, 5e-5, 5e-5], [0.0, 0.0, 0.0]),  # stays in the middle
    aimed(1e-6, [L - 1.5e-6, 7e-5, 7e-5], [0.02, 0.0, 0.0]),  # leaves through the xmax outlet in step 1
]
# particle index -> (patch, step of adsorption)
ADSORBS = {0: ("zmin", 11), 1: ("zmin", 6), 3: ("zmax", 4), 4: ("xmin", 2)}


def deposition_scene(**extra: Any) -> dict[str, Any]:
    scene: dict[str, Any] = {
        "seed": 3,
        "geometry": {"kind": "box", "lengths": [L] * 3, "patches": {"xmax": "outlet"}},
        "mesh": {"cells": [4, 4, 4]},
        "fluid": {"nu": 1e-6, "rho": 1e-20, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": 1050.0, "list": PARTICLES},
        "physics": {"adsorption": True, "H0": 0.002},
        "run": {"dt": DT, "end_time": STEPS * DT, "write_interval": 1},
    }
    scene.update(extra)
    return scene


def table(case: Path, start: str = "0") -> tuple[list[str], np.ndarray]:
    path = case / "postProcessing" / CLOUD / start / "deposition.dat"
    lines = path.read_text().splitlines()
    assert lines[0].startswith("# ")
    return lines[0][2:].split(), np.loadtxt(path, ndmin=2)


def cloud(time_dir: Path) -> dict[str, np.ndarray]:
    """Per-particle fields of a written time, ordered by origId."""
    c = time_dir / "lagrangian" / CLOUD
    data = {name: foamfile.read_lagrangian_field(c / name) for name in FIELDS if (c / name).exists()}
    data["x"] = foamfile.read_positions(c / "positions").points
    order = np.argsort(data["origId"], kind="stable")
    return {k: v[order] for k, v in data.items()}


@pytest.mark.solver
def test_counts_coverage_and_accounting_every_step(solver: Path, tmp_path: Path) -> None:
    case = write(deposition_scene(), tmp_path / "deposition")
    solve(case)
    header, rows = table(case)
    walls = [f for f in FACES if f != "xmax"]
    assert header == ["time", *[f"{w}_{c}" for w in walls for c in ("count", "coverage")],
                      "initial", "injected", "inDomain", "exited", "adsorbed"]
    assert len(rows) == STEPS
    col = {name: i for i, name in enumerate(header)}
    assert np.allclose(rows[:, col["time"]], DT * np.arange(1, STEPS + 1), rtol=1e-12)

    area = L * L
    for k, row in enumerate(rows):
        step = k + 1
        done = [i for i, (_, s) in ADSORBS.items() if s <= step]
        for w in walls:
            on = [PARTICLES[i]["diameter"] for i in done if ADSORBS[i][0] == w]
            assert row[col[f"{w}_count"]] == len(on), (step, w)
            coverage = sum(math.pi * (d / 2) ** 2 for d in on) / area
            assert row[col[f"{w}_coverage"]] == pytest.approx(coverage, rel=1e-12, abs=1e-300), (step, w)
        assert row[col["initial"]] == len(PARTICLES) and row[col["injected"]] == 0
        assert row[col["exited"]] == 1 and row[col["inDomain"]] == len(PARTICLES) - 1
        assert row[col["adsorbed"]] == len(done)

    # The particles themselves: adsorbed on the expected patch, immobile, h/a <= H0
    first, last = cloud(case / "0"), cloud(case / f"{STEPS * DT:g}")
    assert list(last["origId"]) == list(range(len(PARTICLES) - 1))
    for i in range(len(PARTICLES) - 1):
        a = PARTICLES[i]["diameter"] / 2
        if i in ADSORBS:
            assert last["adsorbed"][i] == 1
            assert last["adsorbedPatch"][i] == FACES.index(ADSORBS[i][0])
            assert np.all(last["U"][i] == 0)
            assert abs(last["h"][i]) <= 0.002 * a
        else:
            assert last["adsorbed"][i] == 0 and last["adsorbedPatch"][i] == -1
            assert last["h"][i] > 0.002 * a
    # Adsorbed where the surface touches the wall
    for i, wall_z in ((0, 0.0), (1, 0.0), (3, L)):
        assert abs(last["x"][i][2] - wall_z) == pytest.approx(PARTICLES[i]["diameter"] / 2, rel=1e-9)
    # The particle aimed at zmin from further away moved but did not arrive
    assert last["x"][2][2] < first["x"][2][2]
    assert last["h"][2] == pytest.approx(3.05e-6 - 20 * DT * V, rel=1e-9)

    # The accounting written with the last time
    _, acc = foamfile.read_foam_file(case / f"{STEPS * DT:g}" / "uniform" / "lagrangian" / CLOUD / "particleAccounting")
    assert (acc["initial"], acc["injected"], acc["exited"], acc["inDomain"], acc["adsorbed"]) == (7, 0, 1, 6, 4)


def injecting_scene(end_steps: int) -> dict[str, Any]:
    """The deposition case plus injection near the bottom wall and hard-sphere collisions."""
    injection = {"model": "perStep", "start": 0.0, "end": 1.0, "count_mean": 3.0, "count_variance": 1.0,
                 "box_min": [1e-5, 1e-5, 2e-6], "box_max": [9e-5, 9e-5, 5e-6],
                 "velocity_mean": [0.0, 0.0, -1e-3], "velocity_variance": 1e-6,
                 "diameter_mean": 1e-6, "diameter_variance": 1e-14}
    scene = deposition_scene(injection=injection, physics={"adsorption": True, "H0": 0.002, "collision": "hardSphere"})
    scene["run"]["end_time"] = end_steps * DT
    return scene


def resume_to(case: Path, end_time: float) -> None:
    path = case / "system" / "controlDict"
    text = path.read_text().replace("startFrom       startTime;", "startFrom       latestTime;")
    text, n = re.subn(r"^endTime\s+\S+;", f"endTime         {end_time!r};", text, flags=re.M)
    assert n == 1 and "latestTime" in text
    path.write_text(text)
    solve(case)


@pytest.mark.solver
def test_resumed_run_continues_the_uninterrupted_one(solver: Path, tmp_path: Path) -> None:
    whole = write(injecting_scene(STEPS), tmp_path / "whole")
    solve(whole)
    split = write(injecting_scene(STEPS // 2), tmp_path / "split")
    solve(split)
    resume_to(split, STEPS * DT)

    end, middle = f"{STEPS * DT:g}", f"{STEPS // 2 * DT:g}"
    lagrangian = Path(end) / "lagrangian" / CLOUD
    names = sorted(p.name for p in (whole / lagrangian).iterdir())
    assert {"h", "Fc", "adsorbed", "adsorbedPatch", "U", "d", "positions", "coordinates"} <= set(names)
    for name in names:
        assert (split / lagrangian / name).read_bytes() == (whole / lagrangian / name).read_bytes(), name
    accounting = Path(end) / "uniform" / "lagrangian" / CLOUD / "particleAccounting"
    _, acc = foamfile.read_foam_file(whole / accounting)
    _, acc_split = foamfile.read_foam_file(split / accounting)
    assert acc == acc_split
    assert acc["injected"] > 40 and acc["adsorbed"] > 4 and acc["collisions"] >= 0
    assert acc["initial"] + acc["injected"] == acc["inDomain"] + acc["exited"]
    # The resumed run's table (a folder named by its start time) continues the whole run's
    whole_rows = (whole / "postProcessing" / CLOUD / "0" / "deposition.dat").read_text().splitlines()
    first_rows = (split / "postProcessing" / CLOUD / "0" / "deposition.dat").read_text().splitlines()
    resumed_rows = (split / "postProcessing" / CLOUD / middle / "deposition.dat").read_text().splitlines()
    assert first_rows == whole_rows[: STEPS // 2 + 1]
    assert resumed_rows[0] == whole_rows[0] and len(resumed_rows) == STEPS // 2 + 1
    for mine, theirs in zip(resumed_rows[1:], whole_rows[STEPS // 2 + 1 :]):
        # The resumed time is read from its name (0.001), the whole run's accumulated
        t_mine, rest_mine = mine.split(" ", 1)
        t_theirs, rest_theirs = theirs.split(" ", 1)
        assert float(t_mine) == pytest.approx(float(t_theirs), rel=1e-12)
        assert rest_mine == rest_theirs


@pytest.mark.solver
def test_tampered_accounting_is_refused(solver: Path, tmp_path: Path) -> None:
    case = write(injecting_scene(2), tmp_path / "tampered")
    solve(case)
    path = case / f"{2 * DT:g}" / "uniform" / "lagrangian" / CLOUD / "particleAccounting"
    path.write_text(re.sub(r"^injected\s+(\d+);", lambda m: f"injected {int(m.group(1)) + 1};", path.read_text(), flags=re.M))
    with pytest.raises(SolverError, match="particleAccounting"):
        resume_to(case, 4 * DT)


# Still particles 30 um above the bottom wall, more than a cell (25 um) away from it: on a
# checkerboard decomposition their nearest wall face belongs to the other processor.
HIGH = [aimed(1e-6, [x, y, 3e-5], [0.0, 0.0, 0.0]) for x in (3.75e-5, 6.25e-5) for y in (3.75e-5, 6.25e-5)]


def checkerboard(case: Path, n: int) -> None:
    """Decompose the n^3 block mesh cell by cell like a 3-D checkerboard (method manual)."""
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    owner = ((i + j + k) % 2).transpose(2, 1, 0).ravel()  # blockMesh numbers cells x fastest
    header = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class labelList;\n    object cellDecomposition;\n}\n"
    (case / "constant" / "cellDecomposition").write_text(f"{header}{len(owner)}\n(\n" + "\n".join(map(str, owner)) + "\n)\n")
    path = case / "system" / "decomposeParDict"
    text = re.sub(r"method\s+simple;", "method          manual;\n\nmanualCoeffs\n{\n    dataFile \"cellDecomposition\";\n}", path.read_text())
    path.write_text(text)


@pytest.mark.solver
def test_parallel_run_gives_the_serial_deposition(solver: Path, tmp_path: Path) -> None:
    particles = {"rho_p": 1050.0, "list": PARTICLES + HIGH}
    serial = write(deposition_scene(particles=particles), tmp_path / "serial")
    solve(serial)
    parallel = write(deposition_scene(particles=particles, parallel={"n_procs": 2, "method": "simple", "n": [2, 1, 1]}),
                     tmp_path / "parallel")
    checkerboard(parallel, 4)
    solve(parallel, np_=2)

    header, rows = table(serial)
    header_p, rows_p = table(parallel)
    assert header_p == header
    counts = [i for i, name in enumerate(header) if not name.endswith("_coverage")]
    assert np.array_equal(rows_p[:, counts], rows[:, counts])
    assert np.allclose(rows_p, rows, rtol=1e-12, atol=0)

    end = f"{STEPS * DT:g}"
    expected = cloud(serial / end)
    parts = [cloud(parallel / f"processor{i}" / end) for i in range(2)]
    assert all(len(p["d"]) for p in parts)
    merged = {k: np.concatenate([p[k] for p in parts]) for k in expected}
    order = np.argsort(merged["origId"], kind="stable")
    got = {k: v[order] for k, v in merged.items()}
    assert np.array_equal(got["origId"], expected["origId"])
    assert np.array_equal(got["adsorbed"], expected["adsorbed"])
    assert np.array_equal(got["adsorbedPatch"], expected["adsorbedPatch"])
    assert np.array_equal(got["d"], expected["d"])
    assert np.abs(got["h"] - expected["h"]).max() <= 1e-12 * L
    assert np.abs(got["x"] - expected["x"]).max() <= 1e-12 * L
    assert np.abs(got["U"] - expected["U"]).max() <= 1e-12 * V
    high = expected["origId"] >= len(PARTICLES)
    assert np.allclose(expected["h"][high], 3e-5 - 0.5e-6, rtol=1e-12)
