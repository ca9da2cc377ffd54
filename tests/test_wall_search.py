"""The wall and neighbour searches of the solver against brute force.

The wall search (per-cell candidate faces with lower-bound pruning, an
octree beyond the cell's reach) must give what testing every wall face
gives: on a graded and on a skewed (warped-face) blockMesh, thousands of
random particles get bit-identical h and Fc from `wallSearch cells` and
`wallSearch bruteForce`, and both match an independent NumPy nearest
point on the faces' triangle fans (the decomposition face::nearestPoint
uses) to 1e-12 of the domain size -- within the colloidal reach (the per
step search) and beyond it (the exact h written at output).  Moving
particles that collide with, are pushed by and adsorb on the walls follow
bit-identical trajectories with both searches.  The grid pair search
collides exactly the pairs brute force does for a polydisperse gas on a
graded mesh whose thinnest cells are smaller than the largest particles.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile
from pycolloid.casegen import write_case
from pycolloid.foamenv import run_tool
from pycolloid.polymesh import split_patch_faces, wall_patches
from pycolloid.scene import Scene

CLOUD = "colloidCloud"
L = 1e-4  # box side [m]
D = 1e-6  # particle diameter [m]
CUTOFF = 10.0  # diameters: the force (and the per-step search) reaches 10.5 um from a centre
DT = 1e-5

# Hex vertex order of blockMesh (0 1 2 3 4 5 6 7) on the unit cube
UNIT = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)


def skewed_vertices() -> np.ndarray:
    """A sheared hex with two vertices moved off their faces' planes: every boundary face is warped."""
    v = UNIT.copy()
    v[:, 0] += 0.35 * v[:, 1]  # shear x with y
    v[:, 2] += 0.2 * v[:, 0]  # and z with x
    v[6] += [0.12, 0.1, -0.15]
    v[1] += [0.05, -0.08, 0.06]
    return v * L


def trilinear(vertices: np.ndarray, uvw: np.ndarray) -> np.ndarray:
    """Map unit-cube coordinates into the hex (blockMesh's vertex order)."""
    u, v, w = (uvw[:, i : i + 1] for i in range(3))
    weights = [(1 - u) * (1 - v) * (1 - w), u * (1 - v) * (1 - w), u * v * (1 - w), (1 - u) * v * (1 - w),
               (1 - u) * (1 - v) * w, u * (1 - v) * w, u * v * w, (1 - u) * v * w]
    return sum(wt * vertices[k] for k, wt in enumerate(weights))


# --------------------------------------------------------------------------
# An independent nearest point on the wall faces (NumPy)
# --------------------------------------------------------------------------


def wall_triangles(case: Path) -> np.ndarray:
    """The wall faces as face::nearestPoint decomposes them: (T, 3, 3) triangles about face::centre."""
    mesh = case / "constant" / "polyMesh"
    points = foamfile.read_foam_file(mesh / "points")[1]
    faces = foamfile.read_foam_file(mesh / "faces")[1]
    boundary = foamfile.read_foam_file(mesh / "boundary")[1]
    tris = []
    for name, d in zip(boundary[0::2], boundary[1::2], strict=True):
        assert isinstance(name, str)
        if d["type"] != "wall":
            continue
        start = int(d["startFace"])
        quads = points[np.asarray(faces[start : start + int(d["nFaces"])], dtype=int)]  # (F, 4, 3)
        mean = quads.mean(axis=1)
        nxt = np.roll(quads, -1, axis=1)
        area = np.linalg.norm(np.cross(quads - mean[:, None], nxt - mean[:, None]), axis=2)  # 2 x triangle areas
        centre = (area[:, :, None] * (quads + nxt + mean[:, None])).sum(axis=1) / (3 * area.sum(axis=1))[:, None]
        for k in range(4):
            tris.append(np.stack([quads[:, k], nxt[:, k], centre], axis=1))
    return np.concatenate(tris)


def nearest_on_triangles(p: np.ndarray, tri: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closest points of the triangles (T, 3, 3) to each point (N, 3) (Ericson's regions): (distance (N, T), point (N, T, 3))."""
    a, b, c = tri[None, :, 0], tri[None, :, 1], tri[None, :, 2]
    p = p[:, None, :]
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = (ab * ap).sum(-1), (ac * ap).sum(-1)
    bp, cp = p - b, p - c
    d3, d4 = (ab * bp).sum(-1), (ac * bp).sum(-1)
    d5, d6 = (ab * cp).sum(-1), (ac * cp).sum(-1)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v_in, w_in = vb / denom, vc / denom
        t_ab = d1 / (d1 - d3)
        t_ac = d2 / (d2 - d6)
        t_bc = (d4 - d3) / ((d4 - d3) + (d5 - d6))
    q = a + v_in[..., None] * ab + w_in[..., None] * ac  # inside
    region_bc = (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0)
    q = np.where(region_bc[..., None], b + t_bc[..., None] * (c - b), q)
    region_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
    q = np.where(region_ac[..., None], a + t_ac[..., None] * ac, q)
    region_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
    q = np.where(region_ab[..., None], a + t_ab[..., None] * ab, q)
    q = np.where(((d6 >= 0) & (d5 <= d6))[..., None], np.broadcast_to(c, q.shape), q)
    q = np.where(((d3 >= 0) & (d4 <= d3))[..., None], np.broadcast_to(b, q.shape), q)
    q = np.where(((d1 <= 0) & (d2 <= 0))[..., None], np.broadcast_to(a, q.shape), q)
    return np.linalg.norm(p - q, axis=-1), q


def nearest_wall(x: np.ndarray, tri: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Distance, nearest point and whether it is unambiguous (no other point as near, 1e-9 L) per centre."""
    dist, pt, clear = np.empty(len(x)), np.empty((len(x), 3)), np.empty(len(x), bool)
    for s in range(0, len(x), 200):
        d, q = nearest_on_triangles(x[s : s + 200], tri)
        best = d.argmin(axis=1)
        rows = np.arange(len(best))
        dist[s : s + 200], pt[s : s + 200] = d[rows, best], q[rows, best]
        elsewhere = np.linalg.norm(q - q[rows, best][:, None], axis=-1) > 1e-9 * L
        rival = np.where(elsewhere, d, np.inf).min(axis=1)
        clear[s : s + 200] = rival > d[rows, best] + 1e-9 * L
    return dist, pt, clear


# --------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------


def box_scene(cells: list[int], grading: list[float], steps: int, **physics: Any) -> dict[str, Any]:
    """A closed box of walls, drag and gravity negligible; one placeholder particle (the cloud is replaced)."""
    return {
        "seed": 5,
        "geometry": {"kind": "box", "lengths": [L] * 3},
        "mesh": {"cells": cells, "grading": grading},
        "fluid": {"nu": 1e-6, "rho": 1e-20, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": 1050.0, "list": [{"position": [L / 2] * 3, "diameter": D}]},
        "physics": {"van_der_waals": "Gregory", "double_layer": "none", **physics},
        "colloidal": {"hamaker": 1e-20, "cutoff": CUTOFF},
        "run": {"dt": DT, "end_time": steps * DT, "write_interval": steps},
    }


def write_cloud(case: Path, x: np.ndarray, d: np.ndarray, u: np.ndarray) -> None:
    cloud = case / "0" / "lagrangian" / CLOUD
    n = len(x)
    foamfile.write_positions(cloud / "positions", x, foam_class="Cloud<colloidParticle>")
    foamfile.write_lagrangian_field(cloud / "d", d, foam_class="scalarField")
    foamfile.write_lagrangian_field(cloud / "U", u, foam_class="vectorField")
    foamfile.write_lagrangian_field(cloud / "origId", np.arange(n), foam_class="labelField")
    foamfile.write_lagrangian_field(cloud / "origProcId", np.zeros(n, dtype=int), foam_class="labelField")


def make_case(root: Path, name: str, scene: dict[str, Any], vertices: np.ndarray | None, split: int = 1) -> Path:
    """Write and mesh a case; ``split`` > 1 splits every wall face into split x split faces (cells unchanged)."""
    case = root / name
    write_case(Scene.from_dict(scene), case)
    if vertices is not None:
        path = case / "system" / "blockMeshDict"
        text = path.read_text()
        listed = "\n".join(f"    ({v[0]!r} {v[1]!r} {v[2]!r})" for v in vertices.tolist())
        text, n = re.subn(r"^vertices\s*\(.*?^\);", f"vertices\n(\n{listed}\n);", text, count=1, flags=re.S | re.M)
        assert n == 1
        path.write_text(text)
    run_tool(["blockMesh"], case, "blockMesh")
    split_patch_faces(case, list(wall_patches(case)), split)
    return case


def with_search(case: Path, key: str, value: str) -> None:
    path = case / "constant" / "particleProperties"
    path.write_text(path.read_text() + f"\n{key} {value};\n")


def solve(case: Path) -> None:
    run_tool(["colloidalFoam"], case, "colloidalFoam")


def result(case: Path, time: str) -> dict[str, np.ndarray]:
    cloud = case / time / "lagrangian" / CLOUD
    order = np.argsort(foamfile.read_lagrangian_field(cloud / "origId"))
    out = {"x": foamfile.read_positions(cloud / "positions").points[order]}
    for name in ("U", "h", "Fc", "adsorbed", "adsorbedPatch"):
        out[name] = foamfile.read_lagrangian_field(cloud / name)[order]
    return out


def pair(tmp_path: Path, name: str, scene: dict[str, Any], vertices: np.ndarray | None, key: str,
         cloud: tuple[np.ndarray, np.ndarray, np.ndarray], split: int = 1) -> tuple[Path, Path]:
    """The same case twice: key cells and key bruteForce."""
    cases = []
    for search in ("cells", "bruteForce"):
        case = make_case(tmp_path, f"{name}-{search}", scene, vertices, split)
        write_cloud(case, *cloud)
        with_search(case, key, search)
        solve(case)
        cases.append(case)
    return cases[0], cases[1]


# cells, grading, hex vertices (None: the box), wall faces split k x k.  "split": each wall-adjacent cell
# is a polyhedron with 9 coplanar wall faces (side faces of 4 + 2 points); the flat-wall shortcut scans
# them for the one holding the foot of the centre.
MESHES = {
    "graded": ([9, 7, 6], [8.0, 0.2, 3.0], None, 1),
    "skewed": ([7, 6, 5], [1.0, 1.0, 1.0], skewed_vertices(), 1),
    "split": ([6, 5, 4], [3.0, 0.3, 1.0], None, 3),
}


# --------------------------------------------------------------------------
# Tests
# --------------------------------------------------------------------------


@pytest.mark.solver
@pytest.mark.parametrize("mesh", list(MESHES))
def test_nearest_wall_is_brute_force_and_exact(solver: Path, tmp_path: Path, mesh: str) -> None:
    """Random centres at rest, one step: h and Fc of the cell search = brute force = NumPy."""
    cells, grading, vertices, split = MESHES[mesh]
    hexv = vertices if vertices is not None else UNIT * L
    rng = np.random.default_rng(11)
    x = trilinear(hexv, rng.uniform(0.003, 0.997, (6000, 3)))

    probe = make_case(tmp_path, "probe", box_scene(cells, grading, 1, sub_stepping=False), vertices, split)
    tri = wall_triangles(probe)
    dist0, _, _ = nearest_wall(x, tri)
    x = x[dist0 > 0.51 * D][:3000]  # surfaces clear of the walls
    n = len(x)
    dist, point, clear = nearest_wall(x, tri)
    near = dist < D / 2 + CUTOFF * D
    assert 300 < near.sum() < n - 300, "want particles within and beyond the colloidal reach"

    scene = box_scene(cells, grading, 1, sub_stepping=False)
    cells_case, brute_case = pair(tmp_path, mesh, scene, vertices, "wallSearch",
                                  (x, np.full(n, D), np.zeros((n, 3))), split)
    got, ref = result(cells_case, f"{DT:g}"), result(brute_case, f"{DT:g}")
    for name in ("x", "h", "Fc", "U"):
        assert np.array_equal(got[name], ref[name]), name
    assert np.abs(got["x"] - x).max() <= 1e-15 * L  # at rest during the step: h and Fc are those of the seeded centres

    # Exact: the written separation of every particle, near or far
    assert np.abs(got["h"] + D / 2 - dist).max() <= 1e-12 * L
    # The force's direction: from the nearest wall point to the centre (Gregory attracts: F < 0)
    fc = got["Fc"][near & clear]
    direction = (x - point)[near & clear] / dist[near & clear, None]
    assert np.all(np.linalg.norm(fc, axis=1) > 0)
    assert np.abs(-fc / np.linalg.norm(fc, axis=1)[:, None] - direction).max() < 1e-9
    assert np.all(got["Fc"][~near] == 0)


@pytest.mark.solver
@pytest.mark.parametrize("mesh", list(MESHES))
def test_moving_particles_follow_the_brute_force_paths(solver: Path, tmp_path: Path, mesh: str) -> None:
    """Wall contact, colloidal forces with sub-stepping and adsorption: bit-identical runs."""
    cells, grading, vertices, split = MESHES[mesh]
    hexv = vertices if vertices is not None else UNIT * L
    rng = np.random.default_rng(3)
    x = trilinear(hexv, rng.uniform(0.02, 0.98, (1500, 3)))
    probe = make_case(tmp_path, "probe", box_scene(cells, grading, 1), vertices, split)
    dist, _, _ = nearest_wall(x, wall_triangles(probe))
    x = x[dist > 0.6 * D][:800]
    n = len(x)
    d = rng.uniform(0.5, 2.0, n) * D
    u = rng.normal(0.0, 0.05, (n, 3))  # about 0.1 L per 20 steps: many reach a wall
    steps = 20
    scene = box_scene(cells, grading, steps, adsorption=True, H0=0.01, collision="none")
    scene["run"]["write_interval"] = 5
    cells_case, brute_case = pair(tmp_path, f"{mesh}-moving", scene, vertices, "wallSearch", (x, d, u), split)
    for k in range(1, steps // 5 + 1):
        t = f"{5 * k * DT:g}"
        got, ref = result(cells_case, t), result(brute_case, t)
        for name in got:
            assert np.array_equal(got[name], ref[name]), (t, name)
    assert got["adsorbed"].sum() > 10
    assert len({int(p) for p in got["adsorbedPatch"] if p >= 0}) >= 4  # adsorbed on several walls


@pytest.mark.solver
def test_grid_pair_search_collides_the_brute_force_pairs(solver: Path, tmp_path: Path) -> None:
    """A dense polydisperse gas on a graded mesh (thinnest cells below the largest diameter)."""
    rng = np.random.default_rng(8)
    points: list[np.ndarray] = []
    diameters: list[float] = []
    while len(points) < 1500:
        di = float(rng.uniform(1.0, 4.0) * D)
        xi = rng.uniform(2 * di, L - 2 * di, 3)
        if points:
            gap = np.linalg.norm(np.array(points) - xi, axis=1) - (np.array(diameters) + di) / 2
            if gap.min() <= 0.02 * D:
                continue
        points.append(xi)
        diameters.append(di)
    x, d = np.array(points), np.array(diameters)
    u = rng.normal(0.0, 0.05, (len(x), 3))
    steps = 20
    scene = box_scene([12, 10, 8], [20.0, 0.1, 1.0], steps, collision="hardSphere",
                      van_der_waals="none")
    scene.pop("colloidal")
    scene["run"]["dt"] = 1e-5
    cells_case, brute_case = (make_case(tmp_path, f"pairs-{s}", scene, None) for s in ("cells", "bruteForce"))
    for case, search in ((cells_case, "cells"), (brute_case, "bruteForce")):
        write_cloud(case, x, d, u)
        path = case / "constant" / "particleProperties"
        text = path.read_text()
        assert "model           hardSphere;" in text
        path.write_text(text.replace("model           hardSphere;",
                                     f"model           hardSphere;\n    pairSearch      {search};", 1))
        solve(case)
    counts = [re.findall(r"^Collisions: \d+ this step, (\d+) in all", (c / "log.colloidalFoam").read_text(), re.M)[-1]
              for c in (cells_case, brute_case)]
    assert counts[0] == counts[1]
    assert int(counts[0]) > 50
    t = f"{steps * DT:g}"
    got, ref = result(cells_case, t), result(brute_case, t)
    for name in ("x", "U"):
        assert np.array_equal(got[name], ref[name]), name


@pytest.mark.solver
def test_putting_the_cloud_in_cell_order_changes_no_result(solver: Path, tmp_path: Path) -> None:
    """The periodic sort by cell (mesh locality) is invisible -- bit-identical to never sorting.

    Micro1's full physics (Gregory + LSA with sub-stepping, adsorption, hard-sphere collisions, two-way
    coupling source) on 3000 particles seeded in random order, so the first step sorts them.
    """
    from pycolloid import bench

    steps = 30
    runs = {}
    for interval in (1, 0):
        case = bench.bench_case(tmp_path / f"sort{interval}", 3000, "colloidal", steps=steps)
        path = case / "constant" / "particleProperties"
        path.write_text(path.read_text() + f"\nsortInterval {interval};\nsortMin 1;\n")
        bench._set_entry(case / "system" / "controlDict", "writeInterval", str(steps))
        log = run_tool(["colloidalFoam"], case, "colloidalFoam").stdout
        assert ("put in cell order" in log) == (interval > 0)
        times = sorted((p for p in case.iterdir() if p.name.replace(".", "", 1).isdigit() and p.name != "0"),
                       key=lambda p: float(p.name))
        runs[interval] = result(case, times[-1].name)
    for name in runs[0]:
        assert np.array_equal(runs[1][name], runs[0][name]), name
    assert runs[0]["x"].shape == (3000, 3)
