"""Refine boundary patches of a blockMesh polyMesh in place, cells unchanged.

:func:`split_patch_faces` replaces every (quad) face of the named patches by
k x k quads, the bilinear subdivision of the face, keeping its orientation
and owner cell.  The cells stay the same, so cell fields (``0/U``, the
frozen flow) stay valid; what grows is the number of wall faces a particle
near the wall is tested against -- the cost the bench measures
(`pycolloid.bench`) without refining the fluid mesh.

To keep the mesh conformal (every edge shared by exactly the faces around
it, which checkMesh and the particle tracking rely on), the k - 1 new points
on each edge of a split face are also inserted, in order, into every other
face holding that edge: the side faces of the wall-adjacent cells, internal
or on another patch (cyclic ones too).  A wall-adjacent hex becomes a
polyhedron with k^2 wall faces and 4 side faces of 4 + (k - 1) points.  Both
sides of a cyclic pair get the same insertions at corresponding positions,
so their faces still match point by point (``cyclicPolyPatch`` pairs face
points by walking the neighbour face backwards from point 0).

Only what the change invalidates is rewritten: ``points`` (new points
appended: edge points, then face-interior points), ``faces``, ``owner``,
``neighbour`` (the same labels; its header note is updated) and
``boundary`` (nFaces, startFace).  Boundary *fields* in ``0/`` are not
touched: a ``nonuniform`` value on a split patch would need k^2 times its
entries (the scenes write uniform values and ``noSlip`` on walls).
"""

from __future__ import annotations

import numbers
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from pycolloid import foamfile
from pycolloid.errors import PycolloidError

__all__ = ["split_patch_faces", "wall_patches"]

MESH_FILES = ("points", "faces", "owner", "neighbour", "boundary")
LOCATION = "constant/polyMesh"

Edge = tuple[int, int]


def split_patch_faces(case_dir: Path, patches: Sequence[str], k: int) -> dict[str, int]:
    """Split every face of ``patches`` into k x k quads; edit ``constant/polyMesh`` atomically.

    Returns ``cells``, ``faces_before``, ``faces_after``, ``points_added`` and
    ``split_faces`` (the faces replaced).  ``k = 1`` validates and writes
    nothing.  Raises :class:`PycolloidError` for an unknown patch, a bad k,
    a non-quad face on a named patch, a binary or missing mesh file, a
    faceZone; the mesh is untouched then.  All five files are written to
    temporary files beside them before any is renamed over its original, so
    a failed write (a full disk) leaves the mesh as it was too.
    """
    mesh_dir = Path(case_dir) / "constant" / "polyMesh"
    k = _check_k(k)
    mesh = _read_mesh(mesh_dir)
    names = _check_patches(mesh["boundary"], patches)
    n_cells = int(max(mesh["owner"].max(initial=-1), mesh["neighbour"].max(initial=-1))) + 1
    counts = {"cells": n_cells, "faces_before": len(mesh["faces"]), "faces_after": len(mesh["faces"]),
              "points_added": 0, "split_faces": 0}
    ranges = _patch_ranges(mesh["boundary"], len(mesh["neighbour"]), len(mesh["faces"]))
    # In boundary order: the sub-faces' interior points are labelled in that order
    split = {name: r for name, r in ranges.items() if name in names}
    _check_quads(mesh["faces"], split)
    if k == 1 or not any(stop > start for start, stop in split.values()):
        return counts  # nothing would change: leave the files (and their timestamps) alone

    new = _split(mesh, split, k)
    texts = _mesh_texts(mesh, new, n_cells)
    _replace_all({mesh_dir / name: text for name, text in texts.items()})
    counts.update(faces_after=len(new["faces"]), points_added=len(new["points"]) - len(mesh["points"]),
                  split_faces=sum(stop - start for start, stop in split.values()))
    return counts


def wall_patches(case_dir: Path) -> dict[str, int]:
    """The case's patches of type ``wall`` and their numbers of faces (what `split_patch_faces` refines)."""
    boundary = foamfile.read_foam_file(Path(case_dir) / "constant" / "polyMesh" / "boundary")[1]
    return {name: int(entry["nFaces"]) for name, entry in _boundary_entries(boundary) if entry.get("type") == "wall"}


# --------------------------------------------------------------------------
# Reading and checks
# --------------------------------------------------------------------------


def _check_k(k: Any) -> int:
    # bool is an int to Python; k=True is a slip, not "1"
    if isinstance(k, bool) or not isinstance(k, numbers.Integral):
        raise PycolloidError(f"k (sub-faces per face edge) must be an integer >= 1, got {k!r}")
    if k < 1:
        raise PycolloidError(f"k (sub-faces per face edge) must be >= 1, got {k}")
    return int(k)


def _read_mesh(mesh_dir: Path) -> dict[str, Any]:
    """The five polyMesh files; faces as lists of labels (mixed sizes once split)."""
    missing = [name for name in MESH_FILES if not (mesh_dir / name).is_file()]
    if missing:
        raise PycolloidError(f"{mesh_dir}: missing mesh file(s) {', '.join(missing)} "
                             f"(an uncompressed ascii polyMesh, as blockMesh writes it, is needed)")
    mesh: dict[str, Any] = {}
    for name in MESH_FILES:
        header, body = foamfile.read_foam_file(mesh_dir / name)
        if header.get("format") != "ascii":
            raise PycolloidError(f"{mesh_dir / name}: format {header.get('format')!r}; only ascii meshes "
                                 "can be split (set writeFormat ascii and run blockMesh again)")
        mesh[name] = body
        mesh[name + "_header"] = header
    # Uniform sizes come back as one 2-D array, mixed sizes as a list of arrays
    faces = mesh["faces"]
    mesh["faces"] = faces.tolist() if isinstance(faces, np.ndarray) else [np.asarray(f).tolist() for f in faces]
    mesh["points"] = np.asarray(mesh["points"], dtype=float).reshape(-1, 3)
    for name in ("owner", "neighbour"):
        mesh[name] = np.asarray(mesh[name], dtype=np.int64).reshape(-1)
    if len(mesh["owner"]) != len(mesh["faces"]):
        raise PycolloidError(f"{mesh_dir}: owner has {len(mesh['owner'])} labels for {len(mesh['faces'])} faces")
    _check_face_zones(mesh_dir)
    return mesh


def _check_face_zones(mesh_dir: Path) -> None:
    """Face labels shift when faces are split: a faceZone listing faces would silently be wrong."""
    path = mesh_dir / "faceZones"
    if path.is_file() and len(foamfile.read_foam_file(path)[1]):
        raise PycolloidError(f"{path}: the mesh has faceZones, whose face labels splitting would invalidate")


def _boundary_entries(boundary: Any) -> list[tuple[str, dict[str, Any]]]:
    return list(zip(boundary[0::2], boundary[1::2], strict=True))


def _check_patches(boundary: Any, patches: Sequence[str]) -> list[str]:
    if isinstance(patches, str):
        raise PycolloidError(f"patches must be a list of patch names, got the string {patches!r}")
    entries = dict(_boundary_entries(boundary))
    names = list(dict.fromkeys(patches))
    unknown = [p for p in names if p not in entries]
    if unknown:
        raise PycolloidError(f"unknown patch(es) {', '.join(map(repr, unknown))}: accepted: {', '.join(entries)}")
    for name in names:
        # A cyclic split on one side only would leave its faces without partners
        other = entries[name].get("neighbourPatch")
        if entries[name].get("type") == "cyclic" and other not in names:
            raise PycolloidError(f"patch {name!r} is cyclic: split its neighbourPatch {other!r} as well")
    return names


def _patch_ranges(boundary: Any, n_internal: int, n_faces: int) -> dict[str, tuple[int, int]]:
    """Face range of every patch, checking they follow the internal faces back to back (as written)."""
    ranges, start = {}, n_internal
    for name, d in _boundary_entries(boundary):
        if int(d["startFace"]) != start:
            raise PycolloidError(f"boundary patch {name!r} starts at face {d['startFace']}, expected {start}")
        ranges[name] = (start, start + int(d["nFaces"]))
        start += int(d["nFaces"])
    if start != n_faces:
        raise PycolloidError(f"the boundary patches end at face {start}, but the mesh has {n_faces} faces")
    return ranges


def _check_quads(faces: list[list[int]], split: dict[str, tuple[int, int]]) -> None:
    for name, (start, stop) in split.items():
        for i in range(start, stop):
            if len(faces[i]) != 4:
                raise PycolloidError(f"patch {name!r}: face {i} has {len(faces[i])} points; only quad faces "
                                     "can be split (was one of its edges split already?)")


# --------------------------------------------------------------------------
# The split
# --------------------------------------------------------------------------


def _split(mesh: dict[str, Any], split: dict[str, tuple[int, int]], k: int) -> dict[str, Any]:
    """New points, faces, owner and boundary: named patches' faces -> k^2 sub-faces each."""
    faces, points = mesh["faces"], mesh["points"]
    quads = [faces[i] for start, stop in split.values() for i in range(start, stop)]
    edges = _edge_points(quads, len(points), k)
    interior_start = len(points) + len(edges) * (k - 1)
    new_points = np.concatenate([points, _edge_coordinates(points, edges, k),
                                 _interior_coordinates(points, np.asarray(quads, dtype=np.int64).reshape(-1, 4), k)])

    out_faces: list[list[int]] = []
    out_owner: list[np.ndarray] = []
    boundary: list[Any] = []
    n_internal = len(mesh["neighbour"])
    out_faces.extend(_insert_edge_points(f, edges) for f in faces[:n_internal])
    out_owner.append(mesh["owner"][:n_internal])
    q = 0  # index of the next split face, whose interior points follow those of the ones before
    for name, d in _boundary_entries(mesh["boundary"]):
        start, stop = int(d["startFace"]), int(d["startFace"]) + int(d["nFaces"])
        boundary += [name, {**d, "nFaces": 0, "startFace": len(out_faces)}]
        if name in split:
            for i in range(start, stop):
                first = interior_start + q * (k - 1) ** 2
                out_faces.extend(_sub_faces(faces[i], edges, first, k))
                q += 1
            out_owner.append(np.repeat(mesh["owner"][start:stop], k * k))
        else:
            out_faces.extend(_insert_edge_points(f, edges) for f in faces[start:stop])
            out_owner.append(mesh["owner"][start:stop])
        boundary[-1]["nFaces"] = len(out_faces) - boundary[-1]["startFace"]
    return {"points": new_points, "faces": out_faces, "owner": np.concatenate(out_owner),
            "neighbour": mesh["neighbour"], "boundary": boundary}


def _edge_points(quads: list[list[int]], first: int, k: int) -> dict[Edge, list[int]]:
    """The k - 1 new point labels of every edge of the split faces, from its lower to its higher label.

    One entry per edge, so adjacent split faces (and the other faces of the
    edge) share the very same points.
    """
    edges: dict[Edge, list[int]] = {}
    for f in quads:
        for a, b in zip(f, f[1:] + f[:1], strict=True):
            key = (a, b) if a < b else (b, a)
            if key not in edges:
                start = first + len(edges) * (k - 1)
                edges[key] = list(range(start, start + k - 1))
    return edges


def _edge_coordinates(points: np.ndarray, edges: dict[Edge, list[int]], k: int) -> np.ndarray:
    """Points at t = 1/k .. (k-1)/k along each edge (lower label to higher), in label order."""
    if not edges:
        return np.empty((0, 3))
    ends = np.array(list(edges), dtype=np.int64)
    t = (np.arange(1, k) / k)[None, :, None]
    pa, pb = points[ends[:, 0]][:, None, :], points[ends[:, 1]][:, None, :]
    return ((1 - t) * pa + t * pb).reshape(-1, 3)


def _interior_coordinates(points: np.ndarray, quads: np.ndarray, k: int) -> np.ndarray:
    """Bilinear points (u, v) = (i/k, j/k), 0 < i, j < k, of each quad (p0 p1 p2 p3), j-major."""
    s = np.arange(1, k) / k
    v, u = (a.reshape(1, -1, 1) for a in np.meshgrid(s, s, indexing="ij"))
    p0, p1, p2, p3 = (points[quads[:, c]][:, None, :] for c in range(4))
    bilinear = (1 - u) * (1 - v) * p0 + u * (1 - v) * p1 + u * v * p2 + (1 - u) * v * p3
    return bilinear.reshape(-1, 3)


def _along(edges: dict[Edge, list[int]], a: int, b: int) -> list[int]:
    """The new points of edge a-b in the order met going from a to b ([] if it is not split)."""
    if a < b:
        return edges.get((a, b), [])
    return edges.get((b, a), [])[::-1]


def _sub_faces(quad: list[int], edges: dict[Edge, list[int]], first_interior: int, k: int) -> list[list[int]]:
    """The k^2 sub-quads of (p0 p1 p2 p3), each ordered like the quad (same normal), j-major.

    grid[j][i] is the point at (u, v) = (i/k, j/k) of the bilinear map
    p0 (0, 0), p1 (1, 0), p2 (1, 1), p3 (0, 1).
    """
    p0, p1, p2, p3 = quad
    grid = [[0] * (k + 1) for _ in range(k + 1)]
    grid[0] = [p0, *_along(edges, p0, p1), p1]
    grid[k] = [p3, *_along(edges, p3, p2), p2]
    left, right = _along(edges, p0, p3), _along(edges, p1, p2)
    for j in range(1, k):
        row = first_interior + (j - 1) * (k - 1)
        grid[j] = [left[j - 1], *range(row, row + k - 1), right[j - 1]]
    return [[grid[j][i], grid[j][i + 1], grid[j + 1][i + 1], grid[j + 1][i]] for j in range(k) for i in range(k)]


def _insert_edge_points(face: list[int], edges: dict[Edge, list[int]]) -> list[int]:
    """The face with the new points of its split edges inserted in order (it keeps its conformity)."""
    out: list[int] = []
    for a, b in zip(face, face[1:] + face[:1], strict=True):
        out.append(a)
        out.extend(_along(edges, a, b))
    return out


# --------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------


def _mesh_texts(mesh: dict[str, Any], new: dict[str, Any], n_cells: int) -> dict[str, str]:
    """The five files' texts (ascii, as blockMesh writes them; points to the last bit)."""
    note = (f"nPoints:{len(new['points'])}  nCells:{n_cells}  nFaces:{len(new['faces'])}  "
            f"nInternalFaces:{len(new['neighbour'])}")
    faces = "\n".join(f"{len(f)}({' '.join(map(str, f))})" for f in new["faces"])
    texts = {
        "points": _counted(len(new["points"]), foamfile.dumps(new["points"])),
        "faces": _counted(len(new["faces"]), f"(\n{faces}\n)"),
        "owner": _counted(len(new["owner"]), _labels(new["owner"])),
        "neighbour": _counted(len(new["neighbour"]), _labels(new["neighbour"])),
        "boundary": _counted(len(new["boundary"]) // 2, foamfile.dumps(new["boundary"])),
    }
    out = {}
    for name, body in texts.items():
        header = mesh[name + "_header"]
        out[name] = foamfile.foam_body_file_text(body, foam_class=str(header.get("class")), object_name=name,
                                                 location=LOCATION, note=note if "note" in header else None)
    return out


def _counted(n: int, list_text: str) -> str:
    return f"{n}\n{list_text}\n"


def _labels(a: np.ndarray) -> str:
    return "(\n" + "\n".join(map(str, a.tolist())) + "\n)" if len(a) else "()"


def _replace_all(texts: dict[Path, str]) -> None:
    """Write every file to a temporary file beside it, then rename them all: no half-written mesh file."""
    temps: dict[Path, Path] = {}
    try:
        for path, text in texts.items():
            fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
            temps[path] = Path(name)
            with os.fdopen(fd, "w", encoding="ascii") as f:
                f.write(text)
            os.chmod(name, 0o644)
        for path, temp in temps.items():
            os.replace(temp, path)
    finally:
        for temp in temps.values():
            temp.unlink(missing_ok=True)  # only left if something failed
