"""Case writer: shipped scenes parse with OpenFOAM's own tools, meshes pass
checkMesh, files hold what the scene says, and writing is atomic."""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamenv, foamfile
from pycolloid.casegen import CLOUD_NAME, CaseExistsError, new_case, render_case, time_name, write_case, writer
from pycolloid.errors import PycolloidError
from pycolloid.scene import Scene

ROOT = Path(__file__).resolve().parents[1]
SCENES = sorted((ROOT / "cases").glob("*/scene.toml"))
HAVE_OPENFOAM = shutil.which("foamDictionary") is not None and shutil.which("blockMesh") is not None
needs_openfoam = pytest.mark.skipif(not HAVE_OPENFOAM, reason="OpenFOAM tools (apt-get install openfoam) missing")
WORKERS = max(2, (os.cpu_count() or 1) * 2)

SMALL: dict[str, Any] = {
    "geometry": {"kind": "channel", "lengths": [1e-3, 0.1e-3, 0.1e-3]},
    "mesh": {"cells": [10, 4, 2], "grading": [1.0, 2.0, 1.0]},
    "fluid": {"nu": 0.1 + 0.2, "rho": 1000.0, "inlet_velocity": 0.01},
    "particles": {"rho_p": 1050.0, "list": [
        {"position": [1e-4, 5e-5, 5e-5], "diameter": 1e-6},
        {"position": [2e-4 + 1e-17, 2.5e-5, 7.5e-5], "diameter": 3e-6, "velocity": [0.01, 0.0, 1 / 3]},
    ]},
    "run": {"dt": 1e-4, "end_time": 0.01, "write_interval": 10},
}


def _case_names() -> list[str]:
    return [p.parent.name for p in SCENES]


@pytest.fixture(scope="module")
def rendered() -> dict[str, dict[str, str]]:
    """Every dictionary of every shipped scene: {case: {relative path: text}}."""
    return {p.parent.name: render_case(Scene.from_toml(p)) for p in SCENES}


def _body(text: str) -> str:
    """The text after the banner (which names the scene file), for de-duplication."""
    return text.split("FoamFile", 1)[1]


def _unique(rendered: dict[str, dict[str, str]], pattern: str) -> dict[str, tuple[str, str, str]]:
    """Distinct files whose path matches pattern: {hash: (case, path, text)}."""
    out: dict[str, tuple[str, str, str]] = {}
    for case, files in rendered.items():
        for rel, text in files.items():
            if re.search(pattern, rel):
                out.setdefault(hashlib.sha1(_body(text).encode()).hexdigest(), (case, rel, text))
    return out


def _run(args: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    env = foamenv.runtime_env() | {"PWD": str(cwd)}  # else OpenFOAM warns that PWD is not the cwd
    return subprocess.run(args, cwd=cwd, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, check=False)


# --------------------------------------------------------------------------
# Shipped scenes
# --------------------------------------------------------------------------


def test_cases_cover_spec_11() -> None:
    names = set(_case_names())
    assert {f"wall_e{e}_mu{m}" for e, m in ((1, 0), (0, 1), (0, 0), (1, 1))} <= names
    assert {"pcoll_headon", "pcoll_offset", "deposition", "deposition_long", "leveque", "default", "attachment"} <= names
    assert {f"drag_{d}_m{n}" for d in ("d0p1um", "d1um", "d10um") for n in (10, 20, 40)} <= names
    assert len([n for n in names if n.startswith("capture_")]) == 27
    assert {f"micro{i}" for i in range(1, 9)} <= names
    assert len(names) == 55


def test_generated_scenes_are_up_to_date() -> None:
    proc = subprocess.run([sys.executable, str(ROOT / "cases" / "generate.py"), "--check"],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr


@pytest.mark.parametrize("name", ["capture_Czarnecki_constantCharge_10mM", "micro6", "drag_d10um_m40"])
def test_shipped_scene_content(name: str) -> None:
    s = Scene.from_toml(ROOT / "cases" / name / "scene.toml")
    if name.startswith("capture"):
        assert (s.physics.van_der_waals, s.physics.double_layer, s.colloidal.concentration) == (
            "Czarnecki", "constantCharge", 0.01)
        assert (s.colloidal.zeta_particle, s.colloidal.zeta_wall) == (-0.020, -0.023)  # physics.md, Material properties
        h = s.particles.positions[0, 2] - s.particles.diameters[0] / 2
        assert h == pytest.approx(0.5e-6) and s.fluid.gravity == (0.0, 0.0, -9.81)
    elif name == "micro6":
        assert s.injection is not None and s.injection.count_mean == 2 and s.run.dt == 1e-4
        assert s.physics.double_layer == "constantCharge" and s.geometry.lengths == (10e-3, 0.3e-3, 1e-3)
    else:
        assert s.mesh.cells == (40, 40, 40) and s.particles.diameters[0] == 10e-6


@needs_openfoam
def test_every_dictionary_parses_with_foamDictionary(rendered: dict[str, dict[str, str]], tmp_path: Path) -> None:
    files = _unique(rendered, r".")
    assert len(files) > 50

    def check(item: tuple[str, tuple[str, str, str]]) -> str | None:
        digest, (case, rel, text) = item
        path = tmp_path / digest / rel
        path.parent.mkdir(parents=True)
        path.write_text(text)
        proc = _run(["foamDictionary", "-expand", str(path)], tmp_path)
        ok = proc.returncode == 0 and "FOAM FATAL" not in proc.stdout
        return None if ok else f"{case}/{rel}:\n{proc.stdout[-2000:]}"

    with ThreadPoolExecutor(WORKERS) as pool:
        failures = [f for f in pool.map(check, files.items()) if f]
    assert not failures, "\n".join(failures)


@needs_openfoam
def test_foamDictionary_reads_the_values_we_meant(tmp_path: Path) -> None:
    case = write_case(Scene.from_toml(ROOT / "cases" / "micro8" / "scene.toml"), tmp_path / "c")
    expect = {
        ("constant/particleProperties", "colloidal/vanDerWaals"): "Czarnecki",
        ("constant/particleProperties", "injection/countMean"): "2",
        ("constant/particleProperties", "coupling/twoWay"): "true",
        ("constant/transportProperties", "nu"): "9e-07",
        ("system/controlDict", "deltaT"): "0.0001",
        ("system/controlDict", "writePrecision"): "17",
        ("0/U", "boundaryField/inlet/value"): "uniform (0.02 0 0)",
        ("0/p", "boundaryField/outlet/type"): "fixedValue",
        ("0/U", "boundaryField/front/type"): "cyclic",
    }
    for (rel, entry), value in expect.items():
        proc = _run(["foamDictionary", "-entry", entry, "-value", rel], case)
        assert proc.returncode == 0, proc.stdout
        assert re.sub(r"\s+", " ", proc.stdout.strip()).replace("( ", "(").replace(" )", ")") == value


@needs_openfoam
def test_every_shipped_mesh_passes_blockMesh_and_checkMesh(rendered: dict[str, dict[str, str]], tmp_path: Path) -> None:
    meshes = _unique(rendered, r"^system/blockMeshDict$")
    assert len(meshes) >= 5

    def check(item: tuple[str, tuple[str, str, str]]) -> str | None:
        digest, (case, _, _) = item
        root = tmp_path / digest
        for rel, text in rendered[case].items():
            if rel.startswith("system/"):
                (root / rel).parent.mkdir(parents=True, exist_ok=True)
                (root / rel).write_text(text)
        for tool in ("blockMesh", "checkMesh"):
            proc = _run([tool], root)
            if proc.returncode != 0 or "FOAM FATAL" in proc.stdout:
                return f"{case}: {tool} failed:\n{proc.stdout[-2000:]}"
        if "Mesh OK." not in proc.stdout:
            return f"{case}: checkMesh did not say 'Mesh OK.':\n{proc.stdout[-2000:]}"
        return _patches_match(case, root, rendered[case])

    with ThreadPoolExecutor(WORKERS) as pool:
        failures = [f for f in pool.map(check, meshes.items()) if f]
    assert not failures, "\n".join(failures)


def _patches_match(case: str, root: Path, files: dict[str, str]) -> str | None:
    """The mesh's patches are exactly those of 0/U and 0/p."""
    _, boundary = foamfile.read_foam_file(root / "constant" / "polyMesh" / "boundary")
    names = {str(k) for k in (boundary.keys() if isinstance(boundary, dict) else boundary[0::2])}
    for field in ("U", "p"):
        text = next(t for r, t in files.items() if r.endswith(f"/{field}") and "lagrangian" not in r)
        fields = set(foamfile.loads(text)["boundaryField"])
        if fields != names:
            return f"{case}: 0/{field} patches {sorted(fields)} != mesh patches {sorted(names)}"
    return None


# --------------------------------------------------------------------------
# File content
# --------------------------------------------------------------------------


def test_case_layout(tmp_path: Path) -> None:
    case = write_case(Scene.from_dict(SMALL), tmp_path / "case")
    files = {str(p.relative_to(case)) for p in case.rglob("*") if p.is_file()}
    cloud = f"0/lagrangian/{CLOUD_NAME}"
    assert files == {
        ".pycolloid-case",  # what --force may replace
        "system/blockMeshDict", "system/controlDict", "system/fvSchemes", "system/fvSolution",
        "system/decomposeParDict", "constant/transportProperties", "constant/g",
        "constant/particleProperties", "0/U", "0/p",
        f"{cloud}/positions", f"{cloud}/d", f"{cloud}/U", f"{cloud}/origId", f"{cloud}/origProcId",
        f"0/uniform/lagrangian/{CLOUD_NAME}/cloudProperties",
    }
    assert [p.name for p in tmp_path.iterdir()] == ["case"]  # no temporary folders left


def test_initial_cloud_round_trips_exactly(tmp_path: Path) -> None:
    scene = Scene.from_dict(SMALL)
    cloud = write_case(scene, tmp_path / "case") / "0" / "lagrangian" / CLOUD_NAME
    pos = foamfile.read_positions(cloud / "positions")
    assert np.array_equal(pos.points, scene.particles.positions) and (pos.cells == -1).all()
    assert np.array_equal(foamfile.read_lagrangian_field(cloud / "d"), scene.particles.diameters)
    assert np.array_equal(foamfile.read_lagrangian_field(cloud / "U"), scene.particles.velocities)
    assert foamfile.read_lagrangian_field(cloud / "origId").tolist() == [0, 1]
    assert foamfile.read_lagrangian_field(cloud / "origProcId").tolist() == [0, 0]
    header, _ = foamfile.read_foam_file(cloud / "positions")
    assert header["class"] == "Cloud<colloidParticle>"
    _, props = foamfile.read_foam_file(tmp_path / "case/0/uniform/lagrangian" / CLOUD_NAME / "cloudProperties")
    assert props["geometry"] == "positions" and props["processor0"]["particleCount"] == 2


def test_no_particles_no_cloud_files(tmp_path: Path) -> None:
    case = write_case(Scene.from_dict({**SMALL, "particles": {"rho_p": 1050.0}}), tmp_path / "case")
    assert not (case / "0" / "lagrangian").exists() and not (case / "0" / "uniform").exists()


PARTICLE_PROPERTIES_KEYS = {"rhop", "e", "mu", "seed", "colloidal", "adsorption", "collision", "coupling", "injection"}
COLLOIDAL_KEYS = {"vanDerWaals", "doubleLayer", "hamaker", "wavelength", "concentration", "valence", "T",
                  "epsilonR", "zetaParticle", "zetaWall", "cutoff", "forceLimit"}
INJECTION_KEYS = {"model", "start", "end", "boxMin", "boxMax", "countMean", "countVariance", "rate",
                  "velocityMean", "velocityVariance", "diameterMean", "diameterVariance"}


def test_particle_properties_follow_the_contract(tmp_path: Path) -> None:
    # docs/particleProperties.md: exactly these keys
    case = new_case(ROOT / "cases" / "default" / "scene.toml", tmp_path / "case")
    _, p = foamfile.read_foam_file(case / "constant" / "particleProperties")
    assert set(p) == PARTICLE_PROPERTIES_KEYS | {"brownian"}  # the demo has Brownian motion on
    assert p["brownian"] == {"active": True, "T": 298.15}
    assert set(p["colloidal"]) == COLLOIDAL_KEYS and set(p["injection"]) == INJECTION_KEYS
    assert set(p["adsorption"]) == {"active", "H0"} and set(p["collision"]) == {"model"}
    assert set(p["coupling"]) == {"twoWay"}
    assert p["colloidal"]["vanDerWaals"] == "Gregory" and p["colloidal"]["zetaWall"] == -0.018
    assert p["adsorption"]["active"] is True and p["coupling"]["twoWay"] is False
    assert list(p["injection"]["boxMax"]) == [0.15e-3, 2e-6, 0.199e-3]
    assert (case / "scene.toml").read_bytes() == (ROOT / "cases" / "default" / "scene.toml").read_bytes()


def test_optional_blocks_are_left_out(tmp_path: Path) -> None:
    case = write_case(Scene.from_dict(SMALL), tmp_path / "case")
    _, p = foamfile.read_foam_file(case / "constant" / "particleProperties")
    assert "colloidal" not in p and "injection" not in p  # models off: the solver skips that physics


def test_floats_round_trip_and_roles_choose_boundary_conditions(tmp_path: Path) -> None:
    case = write_case(Scene.from_dict(SMALL), tmp_path / "case")
    _, tp = foamfile.read_foam_file(case / "constant" / "transportProperties")
    assert tp["nu"] == 0.1 + 0.2  # 0.30000000000000004, exactly
    _, u = foamfile.read_foam_file(case / "0" / "U")
    _, p = foamfile.read_foam_file(case / "0" / "p")
    types_u = {k: v["type"] for k, v in u["boundaryField"].items()}
    types_p = {k: v["type"] for k, v in p["boundaryField"].items()}
    assert types_u == {"inlet": "fixedValue", "outlet": "zeroGradient", "bottom": "noSlip", "top": "noSlip",
                       "front": "cyclic", "back": "cyclic"}
    assert types_p == {"inlet": "zeroGradient", "outlet": "fixedValue", "bottom": "zeroGradient",
                       "top": "zeroGradient", "front": "cyclic", "back": "cyclic"}
    assert list(u["boundaryField"]["inlet"]["value"].value) == [0.01, 0.0, 0.0]
    _, g = foamfile.read_foam_file(case / "constant" / "g")
    assert list(g["value"]) == [0.0, -9.81, 0.0]
    _, mesh = foamfile.read_foam_file(case / "system" / "blockMeshDict")
    assert mesh["boundary"][9]["neighbourPatch"] == "back"  # front <-> back


def test_control_dict(tmp_path: Path) -> None:
    scene = Scene.from_dict({**SMALL, "run": {"dt": 0.001, "start_time": 0.5, "end_time": 2.0,
                                              "write_control": "runTime", "write_interval": 0.1,
                                              "write_format": "binary"}})
    case = write_case(scene, tmp_path / "case")
    _, c = foamfile.read_foam_file(case / "system" / "controlDict")
    assert c["application"] == "colloidalFoam" and c["writeControl"] == "runTime"
    assert (c["startTime"], c["endTime"], c["deltaT"], c["writeInterval"]) == (0.5, 2.0, 0.001, 0.1)
    assert c["writeFormat"] == "binary" and c["writePrecision"] == 17
    assert (case / "0.5" / "U").is_file() and (case / "0.5" / "lagrangian" / CLOUD_NAME / "positions").is_file()
    _, c = foamfile.read_foam_file(write_case(Scene.from_dict(SMALL), tmp_path / "c2") / "system" / "controlDict")
    assert c["writeInterval"] == 10 and isinstance(c["writeInterval"], int)


def test_time_names_match_openfoam() -> None:
    assert [time_name(t, 6) for t in (0.0, 0.5, 1e-05, 2.5, 1234567.0)] == ["0", "0.5", "1e-05", "2.5", "1.23457e+06"]


def test_decomposition(tmp_path: Path) -> None:
    scene = Scene.from_dict({**SMALL, "parallel": {"n_procs": 2, "method": "simple", "n": [2, 1, 1]}})
    _, d = foamfile.read_foam_file(write_case(scene, tmp_path / "case") / "system" / "decomposeParDict")
    assert d["numberOfSubdomains"] == 2 and d["method"] == "simple" and list(d["simpleCoeffs"]["n"]) == [2, 1, 1]
    _, d = foamfile.read_foam_file(write_case(Scene.from_dict(SMALL), tmp_path / "c2") / "system" / "decomposeParDict")
    assert d == {"numberOfSubdomains": 1, "method": "scotch"}


# --------------------------------------------------------------------------
# Atomic writing
# --------------------------------------------------------------------------


def _old_case(tmp_path: Path) -> Path:
    """A case pycolloid wrote, with a file of the old case's that a replacement must not keep."""
    case = write_case(Scene.from_dict(SMALL), tmp_path / "case")
    (case / "0" / "marker").write_text("old")
    return case


def _leftovers(tmp_path: Path) -> list[str]:
    return sorted(p.name for p in tmp_path.iterdir() if p.name.startswith("."))


def test_existing_case_is_never_overwritten_without_force(tmp_path: Path) -> None:
    case = _old_case(tmp_path)
    with pytest.raises(CaseExistsError, match="use --force"):
        write_case(Scene.from_dict(SMALL), case)
    assert (case / "0" / "marker").read_text() == "old" and _leftovers(tmp_path) == []


def test_force_replaces_the_old_case(tmp_path: Path) -> None:
    case = _old_case(tmp_path)
    write_case(Scene.from_dict(SMALL), case, force=True)
    assert not (case / "0" / "marker").exists() and (case / "system" / "controlDict").is_file()
    assert _leftovers(tmp_path) == []


@pytest.fixture
def failing_cloud_writer(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make writing fail half-way: after the dictionaries, at the cloud."""
    def boom(*args: Any, **kwargs: Any) -> None:
        raise OSError("disk full (simulated)")
    monkeypatch.setattr(writer.foamfile, "write_lagrangian_field", boom)


@pytest.mark.usefixtures("failing_cloud_writer")
def test_failed_write_leaves_nothing(tmp_path: Path) -> None:
    with pytest.raises(PycolloidError, match=r"simulated.*nothing was changed"):
        write_case(Scene.from_dict(SMALL), tmp_path / "case")
    assert list(tmp_path.iterdir()) == []


def test_failed_forced_write_keeps_the_old_case(tmp_path: Path, request: pytest.FixtureRequest) -> None:
    case = _old_case(tmp_path)
    request.getfixturevalue("failing_cloud_writer")  # from here on, writing fails half-way
    with pytest.raises(PycolloidError, match=r"simulated.*nothing was changed"):
        write_case(Scene.from_dict(SMALL), case, force=True)
    assert (case / "0" / "marker").read_text() == "old" and _leftovers(tmp_path) == []


def test_a_file_in_the_way_is_refused_even_with_force(tmp_path: Path) -> None:
    (tmp_path / "case").write_text("not a case")
    with pytest.raises(CaseExistsError, match="is not a case folder"):
        write_case(Scene.from_dict(SMALL), tmp_path / "case", force=True)
    assert (tmp_path / "case").read_text() == "not a case"


def test_missing_parent_folders_are_created(tmp_path: Path) -> None:
    case = write_case(Scene.from_dict(SMALL), tmp_path / "a" / "b" / "case")
    assert (case / "0" / "U").is_file() and _leftovers(tmp_path / "a" / "b") == []


# --------------------------------------------------------------------------
# Large clouds and the real solver
# --------------------------------------------------------------------------


def _lattice_cloud(n: int, side: float) -> np.ndarray:
    k = round(n ** (1 / 3)) + 1
    grid = np.stack(np.meshgrid(*[np.arange(k)] * 3, indexing="ij"), -1).reshape(-1, 3)[:n]
    return (grid + 0.5) * (side / k)


def test_100k_particle_case(tmp_path: Path) -> None:
    """Benchmark, not a timed test: target < 2 s (about 0.6 s measured on a 2-core machine)."""
    n = 100_000
    scene = Scene.from_dict({**SMALL, "geometry": {"kind": "box", "lengths": [1e-3] * 3},
                             "fluid": {"nu": 1e-6, "rho": 1000.0},
                             "particles": {"rho_p": 1050.0, "positions": _lattice_cloud(n, 1e-3),
                                           "diameters": 1e-6}})
    start = time.perf_counter()
    case = write_case(scene, tmp_path / "case")
    elapsed = time.perf_counter() - start
    print(f"\nwrite_case with {n} particles: {elapsed:.3f} s")
    assert len(foamfile.read_positions(case / "0" / "lagrangian" / CLOUD_NAME / "positions").points) == n
    assert elapsed < 20  # only catches a pathological slow-down


SMOKE = ["default", "wall_e1_mu0", "pcoll_offset", "capture_Gregory_LSA_1mM", "micro1"]


@pytest.mark.solver
@pytest.mark.parametrize("name", SMOKE)
def test_solver_reads_the_case(solver: Path, name: str, tmp_path: Path) -> None:
    """colloidalFoam starts on the written case, finds every initial particle and runs two steps."""
    scene = Scene.from_toml(ROOT / "cases" / name / "scene.toml")
    case = write_case(scene, tmp_path / name)
    assert _run(["blockMesh"], case).returncode == 0
    end = scene.run.start_time + 2 * scene.run.dt
    assert _run(["foamDictionary", "-entry", "endTime", "-set", repr(end), "system/controlDict"], case).returncode == 0
    proc = _run([str(solver)], case)
    assert proc.returncode == 0, proc.stdout[-3000:]
    counts = [int(m) for m in re.findall(r"Cloud: particles (\d+)", proc.stdout)]
    assert counts, proc.stdout[-3000:]
    injected = scene.injection is not None  # may add particles in the first step
    assert counts[0] >= len(scene.particles) if injected else counts[0] == len(scene.particles)


def test_case_folder_is_not_private(tmp_path: Path) -> None:
    case = write_case(Scene.from_dict(SMALL), tmp_path / "case")
    assert case.stat().st_mode & 0o755 == 0o755
