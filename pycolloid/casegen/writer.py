"""Write a validated Scene as a complete OpenFOAM case for colloidalFoam.

Dictionaries come from the jinja2 templates next to this file (values go
through `foamfile.dumps`, the `foam` filter); the initial cloud is written in
bulk with `foamfile`'s lagrangian writers.  A case is built in a temporary
sibling folder and renamed into place, so a case folder is either complete
or absent; an existing one is replaced only with force=True, only after the
new one is complete, and only when it is a case pycolloid wrote (it holds the
marker file ``.pycolloid-case``) holding no file of the user's.
"""

from __future__ import annotations

import dataclasses
import math
import os
import shutil
import tempfile
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import jinja2
import numpy as np

import pycolloid
from pycolloid import foamfile, models, physics
from pycolloid.errors import PycolloidError
from pycolloid.results import CASE_MARKER, foreign_entries, marker_text, written_by_pycolloid
from pycolloid.scene import Patch, Scene

__all__ = ["CLOUD_NAME", "CaseExistsError", "new_case", "render_case", "time_name", "write_case"]

CLOUD_NAME = "colloidCloud"  # docs/particleProperties.md

# Vertex order of blockMesh's hex (0 1 2 3 4 5 6 7); each face listed so its
# normal points out of the domain.
FACE_VERTICES = {
    "xmin": (0, 4, 7, 3), "xmax": (2, 6, 5, 1),
    "ymin": (1, 5, 4, 0), "ymax": (3, 7, 6, 2),
    "zmin": (0, 3, 2, 1), "zmax": (4, 5, 6, 7),
}
OPPOSITE = {"xmin": "xmax", "xmax": "xmin", "ymin": "ymax", "ymax": "ymin", "zmin": "zmax", "zmax": "zmin"}
PATCH_TYPES = {"wall": "wall", "inlet": "patch", "outlet": "patch", "cyclic": "cyclic"}

# (template, path in the case); "{t}" is the start-time folder.
DICTIONARIES = (
    ("blockMeshDict.j2", "system/blockMeshDict"),
    ("controlDict.j2", "system/controlDict"),
    ("fvSchemes.j2", "system/fvSchemes"),
    ("fvSolution.j2", "system/fvSolution"),
    ("decomposeParDict.j2", "system/decomposeParDict"),
    ("transportProperties.j2", "constant/transportProperties"),
    ("g.j2", "constant/g"),
    ("particleProperties.j2", "constant/particleProperties"),
    ("U.j2", "{t}/U"),
    ("p.j2", "{t}/p"),
)


class CaseExistsError(PycolloidError, FileExistsError):
    """The case folder exists and force was not given."""


@dataclass(frozen=True)
class _PatchView:
    """What the templates need to know about one patch."""

    name: str
    face: str
    role: str
    type: str
    neighbour: str | None
    vertices: tuple[int, ...]


# --------------------------------------------------------------------------
# Public API
# --------------------------------------------------------------------------


def new_case(scene_path: str | Path, case_dir: str | Path, force: bool = False,
             warn: Callable[[str], None] | None = None) -> Path:
    """`pycolloid new SCENE.toml CASE_DIR`: validate the scene, write the case, keep a copy of the scene in it.

    ``warn`` receives each of the scene's warnings (likely unit slips, keys no model reads).
    """
    scene_path = Path(scene_path)
    scene = Scene.from_toml(scene_path)
    for text in scene.warnings:
        (warn or _warn)(text)
    return _write(scene, Path(case_dir), force, {"scene.toml": scene_path.read_bytes()})


def _warn(text: str) -> None:
    warnings.warn(text, SceneWarning, stacklevel=3)


class SceneWarning(UserWarning):
    """A scene value that is valid but likely a mistake."""


def write_case(scene: Scene, case_dir: str | Path, force: bool = False) -> Path:
    """Write `scene` as an OpenFOAM case at `case_dir` (atomically); return its path."""
    return _write(scene, Path(case_dir), force, {})


def render_case(scene: Scene) -> dict[str, str]:
    """The text of every dictionary of the case, by path relative to the case folder (no cloud files)."""
    context = _context(scene)
    t = context["start_time_name"]
    files = {path.format(t=t): _template(name).render(context) for name, path in DICTIONARIES}
    if len(scene.particles):
        files[f"{t}/uniform/lagrangian/{CLOUD_NAME}/cloudProperties"] = _template("cloudProperties.j2").render(context)
    return files


def time_name(value: float, precision: int) -> str:
    """A time folder's name as OpenFOAM writes it (timeFormat general)."""
    return f"{value:.{precision}g}"


# --------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------


def _write(scene: Scene, case_dir: Path, force: bool, extra: Mapping[str, bytes]) -> Path:
    case_dir = Path(os.path.abspath(case_dir))  # "." and ".." resolved: the folder has a name
    _refuse_existing(case_dir, force)
    try:
        case_dir.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{case_dir.name}.tmp-", dir=case_dir.parent))
    except OSError as exc:
        raise PycolloidError(f"{case_dir}: cannot create the case folder here: "
                             f"{exc.strerror or exc} ({exc.filename or case_dir.parent})") from exc
    os.chmod(tmp, 0o755)  # mkdtemp makes it private; the case is an ordinary folder
    try:
        _fill(scene, tmp, extra)
        _move_into_place(tmp, case_dir, force)
    except OSError as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        raise PycolloidError(f"{case_dir}: writing the case failed: {exc.strerror or exc}"
                             f"{f' ({exc.filename})' if exc.filename else ''}; nothing was changed") from exc
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return case_dir


def _refuse_existing(case_dir: Path, force: bool) -> None:
    """A case is written where nothing is, or (force) over a case pycolloid wrote and nothing else."""
    if case_dir.is_symlink() or (case_dir.exists() and not case_dir.is_dir()):
        raise CaseExistsError(f"{case_dir}: exists and is not a case folder; remove it or choose another name")
    if not case_dir.exists():
        return
    if not force:
        raise CaseExistsError(f"{case_dir}: the case folder exists; use --force (force=True) to replace it")
    if not written_by_pycolloid(case_dir):
        raise CaseExistsError(
            f"{case_dir}: exists and is not a case pycolloid wrote (no {CASE_MARKER} file); --force replaces "
            "only pycolloid's cases: choose another folder, or remove this one yourself")
    foreign = foreign_entries(case_dir)
    if foreign:
        shown = ", ".join(foreign[:8]) + (f" and {len(foreign) - 8} more" if len(foreign) > 8 else "")
        raise CaseExistsError(
            f"{case_dir}: the case holds files pycolloid did not write ({shown}); --force would delete them: "
            "move them out of the case first")


def _fill(scene: Scene, root: Path, extra: Mapping[str, bytes]) -> None:
    for rel, text in render_case(scene).items():
        _write_text(root / rel, text)
    _write_text(root / CASE_MARKER, marker_text(pycolloid.__version__, scene.source))
    _write_cloud(scene, root / time_name(scene.run.start_time, _time_precision(scene)))
    for rel, data in extra.items():
        (root / rel).write_bytes(data)


def _write_text(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")


def _move_into_place(tmp: Path, case_dir: Path, force: bool) -> None:
    """Rename the finished case into place; with force the old case is removed only afterwards."""
    if not case_dir.exists():
        os.rename(tmp, case_dir)
        return
    _refuse_existing(case_dir, force)  # it may have appeared meanwhile
    old = Path(tempfile.mkdtemp(prefix=f".{case_dir.name}.old-", dir=case_dir.parent))
    os.rename(case_dir, old / case_dir.name)
    try:
        os.rename(tmp, case_dir)
    except BaseException:
        os.rename(old / case_dir.name, case_dir)
        raise
    finally:
        if case_dir.exists():
            shutil.rmtree(old, ignore_errors=True)


def _write_cloud(scene: Scene, time_dir: Path) -> None:
    """The initial cloud in the plain 'positions' format (celli -1: OpenFOAM finds the cell)."""
    n = len(scene.particles)
    if n == 0:
        return  # no files: the cloud starts empty
    cloud = time_dir / "lagrangian" / CLOUD_NAME
    cloud.mkdir(parents=True, exist_ok=True)
    p = scene.particles
    foamfile.write_positions(cloud / "positions", p.positions, foam_class="Cloud<colloidParticle>")
    foamfile.write_lagrangian_field(cloud / "d", p.diameters, foam_class="scalarField")
    foamfile.write_lagrangian_field(cloud / "U", p.velocities, foam_class="vectorField")
    foamfile.write_lagrangian_field(cloud / "origId", np.arange(n, dtype=np.int64), foam_class="labelField")
    foamfile.write_lagrangian_field(cloud / "origProcId", np.zeros(n, dtype=np.int64), foam_class="labelField")


# --------------------------------------------------------------------------
# Template context
# --------------------------------------------------------------------------


@lru_cache(maxsize=1)
def _environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(Path(__file__).parent / "templates"),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        autoescape=False,
    )
    env.filters["foam"] = foamfile.dumps
    return env


def _template(name: str) -> jinja2.Template:
    return _environment().get_template(name)


def _context(scene: Scene) -> dict[str, Any]:
    run = scene.run
    precision = _time_precision(scene)
    interval: float | int = int(run.write_interval) if run.write_control == "timeStep" else run.write_interval
    return {
        "version": pycolloid.__version__,
        "source": scene.source,
        "kind": scene.geometry.kind,
        "vertices": _vertices(scene),
        "cells": scene.mesh.cells,
        "grading": scene.mesh.grading,
        "patches": [_patch_view(p, scene.geometry.patches) for p in scene.geometry.patches],
        "run": run,
        "write_interval": interval,
        "time_precision": precision,
        "start_time_name": time_name(run.start_time, precision),
        "parallel": scene.parallel,
        "fluid": scene.fluid,
        "flow": _flow(scene),
        "particles": scene.particles,
        "n_particles": len(scene.particles),
        "walls": scene.walls,
        "physics": scene.physics,
        "colloidal": scene.colloidal,
        "entries": {block.name: _entries(scene, block) for block in models.BLOCKS},
        "injection": scene.injection,
        "seed": scene.seed,
        "cloud": CLOUD_NAME,
    }


def _entries(scene: Scene, block: models.Block) -> list[tuple[str, Any, str]]:
    """A particleProperties sub-dictionary as pycolloid.models writes it: (keyword, value, comment)."""
    physics, colloidal = scene.physics, scene.colloidal
    values = {f.name: getattr(physics, f.name) for f in dataclasses.fields(physics)}
    values |= {f.name: getattr(colloidal, f.name) for f in dataclasses.fields(colloidal)}
    values |= {f"hydrophobic_{k}": v for k, v in colloidal.hydrophobic.items()}
    chosen = {f.scene: getattr(physics, f.scene) for f in block.families}
    written = models.block_entries(block, chosen, values)
    return [(key, value, models.comment(block, key)) for key, value in written.items()]


def cell_edges(n: int, length: float, ratio: float) -> np.ndarray:
    """The n + 1 cell edges 0 .. length of blockMesh's simpleGrading (ratio = last cell / first cell)."""
    if ratio == 1 or n == 1:
        return np.linspace(0.0, length, n + 1)
    step = ratio ** (1.0 / (n - 1))  # cell i + 1 / cell i
    return length * (1 - step ** np.arange(n + 1)) / (1 - step**n)


def _flow(scene: Scene) -> dict[str, str]:
    """The U entries that depend on fluid.profile: internalField, and the inlet's value."""
    fluid = scene.fluid
    inlet = None if fluid.inlet_velocity is None else f"uniform {foamfile.dumps(fluid.inlet_velocity)}"
    if fluid.profile != "poiseuille":
        return {"internal": f"uniform {foamfile.dumps(fluid.initial_velocity)}", "inlet": inlet or ""}
    nx, ny, nz = scene.mesh.cells
    gap = scene.geometry.lengths[1]
    edges = cell_edges(ny, gap, scene.mesh.grading[1])
    assert fluid.inlet_velocity is not None  # the scene refuses a Poiseuille profile without an inlet
    centres = np.asarray(0.5 * (edges[1:] + edges[:-1]))
    u = physics.poiseuille_profile(centres, gap, float(np.linalg.norm(fluid.inlet_velocity)))
    rows = [f"({float(v)!r} 0 0)" for v in u]
    # blockMesh numbers cells x fastest, then y, then z; the inlet (x min) faces y fastest, then z
    internal = "\n".join(row for _ in range(nz) for row in rows for _ in range(nx))
    faces = "\n".join(row for _ in range(nz) for row in rows)
    return {"internal": f"nonuniform List<vector>\n{nx * ny * nz}\n(\n{internal}\n)\n",
            "inlet": f"nonuniform List<vector>\n{ny * nz}\n(\n{faces}\n)\n"}


def _vertices(scene: Scene) -> list[tuple[float, float, float]]:
    (x0, y0, z0), (x1, y1, z1) = scene.geometry.lower.tolist(), scene.geometry.upper.tolist()
    return [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
            (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]


def _patch_view(patch: Patch, patches: tuple[Patch, ...]) -> _PatchView:
    neighbour = None
    if patch.role == "cyclic":
        neighbour = next(p.name for p in patches if p.face == OPPOSITE[patch.face])
    return _PatchView(patch.name, patch.face, patch.role, PATCH_TYPES[patch.role], neighbour, FACE_VERTICES[patch.face])


def _time_precision(scene: Scene) -> int:
    """Digits for time names: OpenFOAM's 6, or enough to tell steps dt apart up to end_time."""
    run = scene.run
    return min(17, max(6, math.ceil(math.log10(run.end_time / run.dt)) + 2))
