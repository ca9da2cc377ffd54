"""split_patch_faces: wall faces refined k x k in a real blockMesh polyMesh, cells unchanged.

On the bench's microchannel (walls bottom/top, cyclic front/back) and on a
warped all-wall box (split patches meeting at edges and corners), against
what blockMesh wrote: the same cells and owners, the wall area and every
face's area vector kept, each sub-face a quarter-of-a-quarter with the
original's normal; the mesh conformal (each new edge point in exactly the
faces around its edge, at its place on the edge, in order) and accepted by
checkMesh, cyclic faces still matching point by point; k = 1 and every
refused call leave the files as they were.  With the solver: particles in
the split channel move as in the unsplit one.
"""

from __future__ import annotations

import re
import shutil
from collections import Counter
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import pytest
from scipy.spatial import cKDTree

from pycolloid import foamfile
from pycolloid.bench import bench_case, measure
from pycolloid.casegen import write_case
from pycolloid.errors import PycolloidError
from pycolloid.foamenv import run_tool
from pycolloid.polymesh import split_patch_faces
from pycolloid.scene import Scene

K = 4
WALLS = ["bottom", "top"]  # the channel's patches of type wall
CHANNEL_PATCHES = ["inlet", "outlet", "bottom", "top", "front", "back"]
WIDTH = 1e-3  # the channel's z extent: front z = 0 and back z = WIDTH are a cyclic pair
GAP = 3e-4  # the channel's y extent: walls at y = 0 and y = GAP
BOX = 1e-4  # the box's side


class Mesh(NamedTuple):
    points: np.ndarray
    faces: list[list[int]]
    owner: np.ndarray
    neighbour: np.ndarray
    patches: dict[str, dict[str, Any]]

    def patch_faces(self, name: str) -> range:
        d = self.patches[name]
        return range(int(d["startFace"]), int(d["startFace"]) + int(d["nFaces"]))


def read_mesh(case: Path) -> Mesh:
    mesh = case / "constant" / "polyMesh"
    faces = foamfile.read_foam_file(mesh / "faces")[1]
    boundary = foamfile.read_foam_file(mesh / "boundary")[1]
    return Mesh(
        foamfile.read_foam_file(mesh / "points")[1],
        faces.tolist() if isinstance(faces, np.ndarray) else [f.tolist() for f in faces],
        foamfile.read_foam_file(mesh / "owner")[1],
        foamfile.read_foam_file(mesh / "neighbour")[1],
        dict(zip(boundary[0::2], boundary[1::2], strict=True)),
    )


def vector_areas(points: np.ndarray, faces: list[list[int]]) -> np.ndarray:
    """0.5 sum (p_i - c) x (p_i+1 - c) per face, about its mean c: face::areaNormal's fan, any polygon."""
    out = np.empty((len(faces), 3))
    sizes = np.array([len(f) for f in faces])
    for n in np.unique(sizes):
        rows = np.flatnonzero(sizes == n)
        p = points[np.array([faces[i] for i in rows])]
        p = p - p.mean(axis=1, keepdims=True)
        out[rows] = 0.5 * np.cross(p, np.roll(p, -1, axis=1)).sum(axis=1)
    return out


def edges_of(face: list[int]) -> list[tuple[int, int]]:
    return [(min(a, b), max(a, b)) for a, b in zip(face, face[1:] + face[:1], strict=True)]


def snapshot(case: Path) -> dict[str, bytes]:
    mesh = case / "constant" / "polyMesh"
    return {p.name: p.read_bytes() for p in sorted(mesh.iterdir())}


def check_mesh(case: Path) -> str:
    """checkMesh's log; the run must end in "Mesh OK." without a failed ("***") check."""
    log = run_tool(["checkMesh"], case, "checkMesh", check=False).stdout
    assert "\nMesh OK." in log, log[-3000:]
    assert "***" not in log, [line for line in log.splitlines() if "***" in line]
    return log


# --------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------


@pytest.fixture(scope="module")
def channel_mesh(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The bench's microchannel (100 x 12 x 10 cells) as blockMesh wrote it; tests split copies."""
    return bench_case(tmp_path_factory.mktemp("channel") / "c", 0, "plain")


@pytest.fixture
def channel(channel_mesh: Path, tmp_path: Path) -> Path:
    return Path(shutil.copytree(channel_mesh, tmp_path / "channel"))


def box_case(case: Path, write_format: str = "ascii") -> Path:
    """A 3 x 4 x 5-cell graded box of six wall patches, one vertex moved: warped boundary faces."""
    scene = {
        "geometry": {"kind": "box", "lengths": [BOX] * 3},
        "mesh": {"cells": [3, 4, 5], "grading": [1.0, 2.0, 0.5]},
        "fluid": {"nu": 1e-6, "rho": 1000.0},
        "particles": {"rho_p": 1050.0, "list": [{"position": [BOX / 2] * 3, "diameter": 1e-6}]},
        "run": {"dt": 1e-5, "end_time": 1e-5, "write_interval": 1},
    }
    write_case(Scene.from_dict(scene), case)
    block_mesh = case / "system" / "blockMeshDict"
    text = block_mesh.read_text()
    vertices = re.search(r"^vertices\s*\((.*?)^\);", text, flags=re.DOTALL | re.MULTILINE)
    assert vertices is not None
    rows = re.findall(r"\(([^()]*)\)", vertices.group(1))
    assert len(rows) == 8
    moved = np.array(rows[6].split(), dtype=float) + np.array([0.12, 0.1, -0.15]) * BOX
    rows[6] = " ".join(repr(v) for v in moved.tolist())  # vertex 6 off its faces' planes: they warp
    listed = "\n".join(f"    ({r})" for r in rows)
    block_mesh.write_text(text[: vertices.start()] + f"vertices\n(\n{listed}\n);" + text[vertices.end():])
    control = case / "system" / "controlDict"
    control.write_text(re.sub(r"writeFormat\s+\w+;", f"writeFormat {write_format};", control.read_text()))
    run_tool(["blockMesh"], case, "blockMesh")
    return case


# --------------------------------------------------------------------------
# Geometry and topology
# --------------------------------------------------------------------------


def assert_split(before: Mesh, after: Mesh, split: list[str], k: int, planar: bool = True) -> None:
    """Cells, owners, areas and normals of a split, and the faces that were not split kept in order.

    The patch area is kept on planar faces; the sub-faces of a warped face
    follow its (bilinear) surface, a little larger than its vector area.
    """
    # The cells are the same: same internal faces between the same cells, every cell still owns faces
    n_cells = before.owner.max() + 1
    assert after.owner.max() + 1 == n_cells and len(np.unique(after.owner)) == n_cells
    np.testing.assert_array_equal(after.neighbour, before.neighbour)
    assert list(after.patches) == list(before.patches)
    start = len(after.neighbour)
    for name, d in after.patches.items():  # patches back to back, split ones k^2 times as many faces
        assert d["startFace"] == start
        assert d["nFaces"] == before.patches[name]["nFaces"] * (k * k if name in split else 1)
        assert {**d, "nFaces": 0, "startFace": 0} == {**before.patches[name], "nFaces": 0, "startFace": 0}
        start += d["nFaces"]
    assert start == len(after.faces) == len(after.owner)

    area_before, area_after = vector_areas(before.points, before.faces), vector_areas(after.points, after.faces)
    n_old = len(before.points)
    np.testing.assert_array_equal(after.points[:n_old], before.points)  # old points kept; new ones appended
    for name in before.patches:
        old, new = before.patch_faces(name), after.patch_faces(name)
        if name not in split:
            np.testing.assert_array_equal(after.owner[new], before.owner[old])
            for i, j in zip(old, new, strict=True):
                # The original points in the original order; new ones only between them
                assert [p for p in after.faces[j] if p < n_old] == before.faces[i]
            continue
        np.testing.assert_array_equal(after.owner[new], np.repeat(before.owner[old], k * k))
        a0 = area_before[old]  # (F, 3)
        sub = area_after[new].reshape(len(old), k * k, 3)
        mag0 = np.linalg.norm(a0, axis=1)
        # Each face's sub-face area vectors add up to its own (exact for any polygon: inner edges cancel)
        assert np.abs(sub.sum(axis=1) - a0).max() <= 1e-12 * mag0.min()
        # and the patch area is unchanged
        total0, total = mag0.sum(), np.linalg.norm(sub, axis=2).sum()
        if planar:
            assert abs(total - total0) <= 1e-12 * total0, (total, total0)
        else:
            assert 0 <= total - total0 <= 1e-3 * total0, (total, total0)
        # Every sub-face faces the way its face did (no flipped or twisted sub-face)
        cos = (sub * a0[:, None]).sum(axis=2) / (np.linalg.norm(sub, axis=2) * mag0[:, None])
        assert cos.min() > 0.9, cos.min()


def assert_conformal(before: Mesh, after: Mesh, split: list[str], k: int) -> None:
    """New points where the bilinear split puts them, each in exactly the faces around its edge."""
    n_old, n_new = len(before.points), len(after.points)
    uses = np.bincount(np.concatenate([np.asarray(f) for f in after.faces]), minlength=n_new)
    assert uses.min() >= 1, f"{int((uses == 0).sum())} unused points"  # every point in some face

    quads = np.array([before.faces[i] for name in split for i in before.patch_faces(name)])
    split_face_edges = Counter(e for q in quads.tolist() for e in edges_of(q))
    split_ids = {i for name in split for i in before.patch_faces(name)}
    other_face_edges = Counter(e for i, f in enumerate(before.faces) if i not in split_ids for e in edges_of(f))
    edges = np.array(list(split_face_edges))
    t = (np.arange(1, k) / k)[None, :, None]
    p = before.points
    on_edges = ((1 - t) * p[edges[:, 0], None] + t * p[edges[:, 1], None]).reshape(-1, 3)
    s = np.arange(1, k) / k
    u, v = (a.reshape(1, -1, 1) for a in np.meshgrid(s, s, indexing="xy"))
    q0, q1, q2, q3 = (p[quads[:, c], None] for c in range(4))
    inside = ((1 - u) * (1 - v) * q0 + u * (1 - v) * q1 + u * v * q2 + (1 - u) * v * q3).reshape(-1, 3)

    tree = cKDTree(after.points[n_old:])
    scale = np.ptp(p, axis=0).max()
    d_edge, i_edge = tree.query(on_edges)
    d_in, i_in = tree.query(inside)
    assert max(d_edge.max(), d_in.max()) <= 1e-12 * scale  # every expected point exists ...
    found = np.concatenate([i_edge, i_in])
    assert len(np.unique(found)) == len(found) == n_new - n_old  # ... once, and there are no others
    # An edge point is in the faces (not split) of its edge and in 2 sub-faces of each split face of it
    expected = [other_face_edges[e] + 2 * split_face_edges[e] for e in map(tuple, edges.tolist()) for _ in range(k - 1)]
    np.testing.assert_array_equal(uses[n_old + i_edge], expected)
    np.testing.assert_array_equal(uses[n_old + i_in], 4)  # an interior point: its 4 sub-faces only

    # In the faces not split, the inserted points run in order from one end of the edge to the other
    sub_faces = {i for name in split for i in after.patch_faces(name)}
    for face in (f for i, f in enumerate(after.faces) if i not in sub_faces):
        olds = [j for j, pt in enumerate(face) if pt < n_old]
        for j0, j1 in zip(olds, olds[1:] + [olds[0] + len(face)], strict=True):
            run = [face[j % len(face)] for j in range(j0, j1 + 1)]
            if len(run) > 2:
                dist = np.linalg.norm(after.points[run] - after.points[run[0]], axis=1)
                assert len(run) == k + 1 and np.all(np.diff(dist) > 0), run


def test_split_walls_of_the_channel(channel: Path) -> None:
    """k = 4 on both walls: 2000 wall faces -> 32000, 12000 cells kept, a conformal mesh."""
    before = read_mesh(channel)
    counts = split_patch_faces(channel, WALLS, K)
    after = read_mesh(channel)
    # 1111 wall points each -> 3 new points on each of the 2110 edges, 9 inside each of the 1000 faces
    assert counts == {"cells": 12000, "faces_before": 38320, "faces_after": 38320 + 2000 * 15,
                      "points_added": 2 * (2110 * 3 + 1000 * 9), "split_faces": 2000}
    assert len(after.points) == len(before.points) + counts["points_added"]
    assert_split(before, after, WALLS, K)
    assert_conformal(before, after, WALLS, K)
    # A wall-adjacent hex: 16 wall faces and 4 side faces of 4 + 3 points
    sizes = Counter(len(f) for f in after.faces)
    # (each wall edge is in one face besides the wall's: an internal face or one of inlet/outlet/front/back)
    assert sizes == {4: 38320 - 2000 - 2 * 2110 + 32000, 7: 2 * 2110}


def test_checkmesh_and_cyclic_match(channel: Path) -> None:
    """checkMesh passes the split channel (2000 polyhedra); front/back still match point by point."""
    split_patch_faces(channel, WALLS, K)
    log = check_mesh(channel)
    assert re.search(r"hexahedra:\s+10000\b", log) and re.search(r"polyhedra:\s+2000\b", log)
    assert re.search(r"Coupled point location match \(average [-+e.\d]+\) OK", log)
    mesh = read_mesh(channel)
    pairs = list(zip(mesh.patch_faces("front"), mesh.patch_faces("back"), strict=True))
    grown = 0
    for i, j in pairs:
        # cyclicPolyPatch pairs face points from point 0, walking the neighbour face backwards
        f, g = mesh.faces[i], mesh.faces[j]
        assert len(f) == len(g)
        back = mesh.points[[g[-m % len(g)] for m in range(len(g))]]
        assert np.abs(back - mesh.points[f] - [0.0, 0.0, WIDTH]).max() <= 1e-12 * WIDTH
        grown += len(f) > 4
    assert grown == 2 * 100  # the cyclic faces along both walls got the 3 points of their wall edge


def test_split_every_wall_of_a_warped_box(tmp_path: Path) -> None:
    """All six walls, k = 3: split patches share edges and corners; warped faces keep their area vectors."""
    case = box_case(tmp_path / "box")
    before = read_mesh(case)
    walls = list(before.patches)
    assert walls == ["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"]
    warp = [abs(np.linalg.det(np.diff(before.points[f], axis=0))) / np.ptp(before.points[f], axis=0).max() ** 3
            for i in before.patch_faces("xmax") for f in [before.faces[i]]]
    assert max(warp) > 1e-3  # warped wall faces: not planar quads
    counts = split_patch_faces(case, walls, 3)
    after = read_mesh(case)
    assert counts["cells"] == 60 and counts["split_faces"] == 2 * (12 + 15 + 20)
    assert_split(before, after, walls, 3, planar=False)
    assert_conformal(before, after, walls, 3)
    check_mesh(case)


def test_split_again_reads_its_own_output(channel: Path) -> None:
    """Twice k = 2 on the bottom wall (faces of mixed sizes read back) is the k = 4 mesh's topology."""
    before = read_mesh(channel)
    split_patch_faces(channel, ["bottom"], 2)
    counts = split_patch_faces(channel, ["bottom"], 2)
    assert counts["faces_before"] == 38320 + 3000 and counts["split_faces"] == 4000
    after = read_mesh(channel)
    assert after.patches["bottom"]["nFaces"] == 16000
    assert Counter(len(f) for f in after.faces)[7] == 2110  # 1 point, then 2 more, on each wall edge
    area0 = np.linalg.norm(vector_areas(before.points, [before.faces[i] for i in before.patch_faces("bottom")]), axis=1)
    area = np.linalg.norm(vector_areas(after.points, [after.faces[i] for i in after.patch_faces("bottom")]), axis=1)
    assert abs(area.sum() - area0.sum()) <= 1e-12 * area0.sum()
    check_mesh(channel)


# --------------------------------------------------------------------------
# No change: k = 1 and refused calls
# --------------------------------------------------------------------------


def test_k1_changes_nothing(channel: Path) -> None:
    before, parsed = snapshot(channel), read_mesh(channel)
    counts = split_patch_faces(channel, WALLS, 1)
    assert counts == {"cells": 12000, "faces_before": 38320, "faces_after": 38320, "points_added": 0, "split_faces": 0}
    assert snapshot(channel) == before  # not even rewritten
    after = read_mesh(channel)
    np.testing.assert_array_equal(after.points, parsed.points)
    assert after.faces == parsed.faces and after.patches == parsed.patches
    np.testing.assert_array_equal(after.owner, parsed.owner)
    np.testing.assert_array_equal(after.neighbour, parsed.neighbour)


@pytest.mark.parametrize(
    ("patches", "k", "message"),
    [
        (["bottom", "wall"], 4, "unknown patch(es) 'wall': accepted: " + ", ".join(CHANNEL_PATCHES)),
        (["front"], 2, "patch 'front' is cyclic: split its neighbourPatch 'back' as well"),
        ("bottom", 2, "patches must be a list of patch names, got the string 'bottom'"),
        (WALLS, 0, "k (sub-faces per face edge) must be >= 1, got 0"),
        (WALLS, 2.0, "k (sub-faces per face edge) must be an integer >= 1, got 2.0"),
        (WALLS, True, "k (sub-faces per face edge) must be an integer >= 1, got True"),
    ],
)
def test_refused_arguments(channel: Path, patches: Any, k: Any, message: str) -> None:
    before = snapshot(channel)
    with pytest.raises(PycolloidError) as info:
        split_patch_faces(channel, patches, k)
    assert str(info.value) == message
    assert snapshot(channel) == before


def test_refuses_a_non_quad_face(channel: Path) -> None:
    """After the bottom wall is split, inlet faces along it have 5 points: the inlet cannot be split."""
    split_patch_faces(channel, ["bottom"], 2)
    before = snapshot(channel)
    with pytest.raises(PycolloidError, match=r"patch 'inlet': face 33\d+ has 5 points; only quad faces"):
        split_patch_faces(channel, ["inlet"], 2)
    assert snapshot(channel) == before


def test_refuses_missing_and_binary_meshes(channel: Path, tmp_path: Path) -> None:
    (channel / "constant" / "polyMesh" / "neighbour").unlink()
    with pytest.raises(PycolloidError, match=r"missing mesh file\(s\) neighbour"):
        split_patch_faces(channel, WALLS, 2)
    binary = box_case(tmp_path / "binary", write_format="binary")
    before = snapshot(binary)
    with pytest.raises(PycolloidError, match=r"points: format 'binary'; only ascii meshes can be split"):
        split_patch_faces(binary, ["xmin"], 2)
    assert snapshot(binary) == before


def test_refuses_face_zones(channel: Path) -> None:
    """Face labels change: a faceZone listing faces would point at the wrong ones."""
    zones = channel / "constant" / "polyMesh" / "faceZones"
    zone = {"type": "faceZone", "faceLabels": np.array([0, 1]), "flipMap": np.array([False, False])}
    foamfile.write_foam_file(zones, {None: ["inletEdge", zone]}, foam_class="regIOobject",
                             location="constant/polyMesh")
    before = snapshot(channel)
    with pytest.raises(PycolloidError, match="faceZones, whose face labels splitting would invalidate"):
        split_patch_faces(channel, WALLS, 2)
    assert snapshot(channel) == before


# --------------------------------------------------------------------------
# The solver on a split mesh
# --------------------------------------------------------------------------


@pytest.mark.solver
def test_particles_move_as_on_the_unsplit_mesh(solver: Path, tmp_path: Path) -> None:
    """200 particles, colloidal forces on: 20 steps on the k = 4 walls give the unsplit run's h, x and U.

    The walls are the same planes, only in 16x as many faces: the wall
    search and the tracking through the wall polyhedra must not see it.
    """
    results = []
    for name, k in (("plain", 1), ("split", K)):
        case = bench_case(tmp_path / name, 200, "colloidal")
        control = case / "system" / "controlDict"
        control.write_text(re.sub(r"writeInterval\s+\d+;", "writeInterval 20;", control.read_text()))
        split_patch_faces(case, WALLS, k)
        _, _, n_end, _ = measure(case, "colloidalFoam")  # raises on a FOAM FATAL ERROR
        assert n_end == 200
        cloud = case / "0.002" / "lagrangian" / "colloidCloud"
        order = np.argsort(foamfile.read_lagrangian_field(cloud / "origId"))
        results.append({"x": foamfile.read_positions(cloud / "positions").points[order],
                        **{f: foamfile.read_lagrangian_field(cloud / f)[order] for f in ("h", "U", "adsorbed")}})
    plain, split = results
    assert (plain["h"] < 10e-6).sum() >= 5  # some particles feel a wall (cutoff 10 d = 10 um)
    np.testing.assert_allclose(split["h"], plain["h"], rtol=0, atol=1e-12 * GAP)
    np.testing.assert_allclose(split["x"], plain["x"], rtol=0, atol=1e-12 * GAP)
    np.testing.assert_allclose(split["U"], plain["U"], rtol=1e-9, atol=1e-15)
    np.testing.assert_array_equal(split["adsorbed"], plain["adsorbed"])
