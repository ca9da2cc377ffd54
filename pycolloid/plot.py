"""Pictures of a case's results, drawn off-screen (matplotlib's Agg canvas, no display needed).

`plot_case(CASE)` writes to ``CASE/plots/``:

- ``trajectories.png``: particle paths over the write times, seen along the
  wall normal and from the side; adsorbed particles' last positions marked.
- ``deposition.png``: the particles adsorbed on each wall at the last time,
  in the wall's plane, drawn to scale (radius d/2).
- ``counts.png``: particles in the domain and adsorbed over time (the
  postProcessing table when the case has one, else the write times) and the
  surface coverage θ = Σ π a² / wall area per wall (physics.md, Adsorption and surface coverage).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Rectangle

from pycolloid import foamfile
from pycolloid.results import CLOUD_NAME, CaseResults, Particles, load_case

__all__ = ["Wall", "coverage_at_write_times", "plot_case", "wall_deposits", "walls"]

AXES = "xyz"
MAX_TRACKS = 400  # more paths than this make an unreadable picture: a seeded sample is drawn


@dataclass(frozen=True)
class Wall:
    """A planar wall patch of an axis-aligned domain."""

    name: str
    axis: int  #: the wall normal's axis (0, 1, 2)
    offset: float  #: the plane's coordinate on that axis [m]
    area: float  #: [m^2]
    lower: np.ndarray  #: bounding box of the patch
    upper: np.ndarray


def walls(case_dir: str | os.PathLike[str]) -> list[Wall]:
    """The case's wall patches (type wall in constant/polyMesh/boundary) that are planes normal to an axis."""
    mesh = Path(case_dir) / "constant" / "polyMesh"
    if not (mesh / "boundary").exists() and not (mesh / "boundary.gz").exists():
        return []
    _, boundary = foamfile.read_foam_file(mesh / "boundary")
    entries = list(boundary) if isinstance(boundary, (list, tuple)) else []
    patches = [(entries[i], entries[i + 1]) for i in range(0, len(entries) - 1, 2) if isinstance(entries[i + 1], dict)]
    wall_patches = [(n, d) for n, d in patches if d.get("type") == "wall" and d.get("nFaces", 0) > 0]
    if not wall_patches:
        return []
    _, points = foamfile.read_foam_file(mesh / "points")
    _, faces = foamfile.read_foam_file(mesh / "faces")
    found = []
    for name, d in wall_patches:
        start, n = int(d["startFace"]), int(d["nFaces"])
        polys = [np.asarray(f) for f in faces[start:start + n]]
        pts = np.concatenate([points[f] for f in polys])
        lower, upper = pts.min(axis=0), pts.max(axis=0)
        extent = upper - lower
        axis = int(np.argmin(extent))
        if extent[axis] > 1e-9 * extent.max():
            continue  # not a plane normal to an axis
        area = 0.0
        for f in polys:
            p = points[f]
            area += 0.5 * float(np.linalg.norm(np.cross(p, np.roll(p, -1, axis=0)).sum(axis=0)))
        found.append(Wall(str(name), axis, float(lower[axis]), area, lower, upper))
    return found


def _domain(case_dir: Path) -> tuple[np.ndarray, np.ndarray] | None:
    mesh = case_dir / "constant" / "polyMesh"
    if not (mesh / "points").exists() and not (mesh / "points.gz").exists():
        return None
    _, points = foamfile.read_foam_file(mesh / "points")
    return points.min(axis=0), points.max(axis=0)


def _nearest_wall(positions: np.ndarray, ws: list[Wall]) -> np.ndarray:
    """Index in ws of the wall plane nearest to each position."""
    if not ws or not len(positions):
        return np.zeros(len(positions), dtype=np.int64)
    dist = np.column_stack([np.abs(positions[:, w.axis] - w.offset) for w in ws])
    return np.argmin(dist, axis=1)


def _save(fig: Figure, path: Path) -> Path:
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=120)
    return path


def plot_case(case_dir: str | os.PathLike[str], out_dir: str | os.PathLike[str] | None = None,
              cloud: str = CLOUD_NAME) -> list[Path]:
    """Write trajectories.png, deposition.png and counts.png; return their paths."""
    res = load_case(case_dir, cloud=cloud)
    out = Path(out_dir) if out_dir is not None else res.case_dir / "plots"
    out.mkdir(parents=True, exist_ok=True)
    ws = walls(res.case_dir)
    box = _domain(res.case_dir)
    return [
        plot_trajectories(res, out / "trajectories.png", ws, box),
        plot_deposition(res, out / "deposition.png", ws),
        plot_counts(res, out / "counts.png", ws),
    ]


def _view_axes(ws: list[Wall], box: tuple[np.ndarray, np.ndarray] | None) -> tuple[int, int, int]:
    """(streamwise, wall-normal, spanwise) axes: the first wall's normal, the longest other axis."""
    normal = ws[0].axis if ws else 2
    others = [a for a in range(3) if a != normal]
    if box is not None:
        others.sort(key=lambda a: -(box[1][a] - box[0][a]))
    return others[0], normal, others[1]


def plot_trajectories(res: CaseResults, path: Path, ws: list[Wall],
                      box: tuple[np.ndarray, np.ndarray] | None) -> Path:
    tracks = res.tracks()
    stream, normal, span = _view_axes(ws, box)
    fig = Figure(figsize=(10, 6.5))
    views = [(fig.add_subplot(2, 1, 1), normal, "side view"), (fig.add_subplot(2, 1, 2), span, "seen along the wall normal")]
    rng = np.random.default_rng(0)
    pick = np.arange(len(tracks))
    if len(pick) > MAX_TRACKS:
        pick = np.sort(rng.choice(pick, MAX_TRACKS, replace=False))
    colours = np.linspace(0, 1, max(len(pick), 1))
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    for ax, vertical, title in views:
        segments = [tracks[int(j)][1][:, [stream, vertical]] * 1e3 for j in pick]
        ax.add_collection(LineCollection(segments, colors=cmap(colours), linewidths=0.8))
        last = tracks.offsets[1:][pick] - 1 if len(pick) else np.empty(0, np.int64)
        if len(last):
            ads = tracks.adsorbed[last]
            end = tracks.positions[last] * 1e3
            ax.scatter(end[~ads, stream], end[~ads, vertical], s=4, c="0.3", label="last position")
            ax.scatter(end[ads, stream], end[ads, vertical], s=8, c="tab:red", label="adsorbed")
        if box is not None:
            lo, hi = box[0] * 1e3, box[1] * 1e3
            ax.add_patch(Rectangle((lo[stream], lo[vertical]), hi[stream] - lo[stream], hi[vertical] - lo[vertical],
                                   fill=False, ec="k", lw=1))
            pad = 0.02 * (hi - lo)
            ax.set_xlim(lo[stream] - pad[stream], hi[stream] + pad[stream])
            ax.set_ylim(lo[vertical] - pad[vertical], hi[vertical] + pad[vertical])
        else:
            ax.autoscale()
        ax.set_xlabel(f"{AXES[stream]} [mm]")
        ax.set_ylabel(f"{AXES[vertical]} [mm]")
        ax.set_title(f"{title}: {len(pick)} of {len(tracks)} particle paths over {len(res)} write times", fontsize=10)
        if len(pick):
            ax.legend(loc="upper right", fontsize=8)
    fig.suptitle(f"{res.case_dir.name}: trajectories")
    fig.tight_layout()
    return _save(fig, path)


def plot_deposition(res: CaseResults, path: Path, ws: list[Wall]) -> Path:
    last = res[-1] if len(res) else None
    shown = ws if ws else []
    fig = Figure(figsize=(10, 3.2 * max(len(shown), 1)))
    if last is None or not shown:
        ax = fig.add_subplot(1, 1, 1)
        ax.text(0.5, 0.5, "no wall patches" if not shown else "no write times", ha="center", va="center")
        ax.set_axis_off()
        fig.suptitle(f"{res.case_dir.name}: deposited particles")
        return _save(fig, path)
    ads = last.take(last.adsorbed)
    which = _nearest_wall(ads.positions, shown)
    for k, w in enumerate(shown):
        ax = fig.add_subplot(len(shown), 1, k + 1)
        a, b = [i for i in range(3) if i != w.axis]
        if w.upper[b] - w.lower[b] > w.upper[a] - w.lower[a]:
            a, b = b, a
        on = ads.take(which == k)
        circles = [Circle((p[a] * 1e3, p[b] * 1e3), r * 1e3) for p, r in zip(on.positions, on.d / 2)]
        ax.add_collection(PatchCollection(circles, facecolor="tab:red", edgecolor="none"))
        ax.add_patch(Rectangle((w.lower[a] * 1e3, w.lower[b] * 1e3), (w.upper[a] - w.lower[a]) * 1e3,
                               (w.upper[b] - w.lower[b]) * 1e3, fill=True, fc="0.93", ec="k", lw=1, zorder=0))
        ax.set_xlim(w.lower[a] * 1e3, w.upper[a] * 1e3)
        ax.set_ylim(w.lower[b] * 1e3, w.upper[b] * 1e3)
        ax.set_aspect("equal")
        # Particles under ~2 pixels to scale would not show: mark them with dots as well
        mm_per_pixel = (w.upper[a] - w.lower[a]) * 1e3 / (fig.get_figwidth() * fig.dpi)
        marked = len(on) and float(np.max(on.d)) / 2 * 1e3 < 2 * mm_per_pixel
        if marked:
            ax.scatter(on.positions[:, a] * 1e3, on.positions[:, b] * 1e3, s=6, c="tab:red", linewidths=0)
        theta = wall_deposits(on, [w])[w.name][1] if w.area else float("nan")
        ax.set_title(f"wall {w.name} ({AXES[w.axis]} = {w.offset * 1e3:g} mm): {len(on)} adsorbed, "
                     f"coverage {theta:.3g} at t = {last.time:g} s{' (marked: below a pixel to scale)' if marked else ''}",
                     fontsize=10)
        ax.set_xlabel(f"{AXES[a]} [mm]")
        ax.set_ylabel(f"{AXES[b]} [mm]")
        if not len(on):
            ax.text(0.5, 0.5, "no particles adsorbed", transform=ax.transAxes, ha="center", va="center")
    fig.suptitle(f"{res.case_dir.name}: deposited particles")
    fig.tight_layout()
    return _save(fig, path)


def wall_deposits(p: Particles, ws: list[Wall]) -> dict[str, tuple[int, float]]:
    """Per wall: its adsorbed particles (each counted on the wall nearest it) and their coverage
    theta = sum of pi a^2 / the wall's area."""
    ads = p.take(p.adsorbed.astype(bool))
    which = _nearest_wall(ads.positions, ws)
    out = {}
    for k, w in enumerate(ws):
        mine = which == k
        theta = float(np.sum(np.pi * (ads.d[mine] / 2) ** 2)) / w.area if w.area else 0.0
        out[w.name] = (int(np.sum(mine)), theta)
    return out


def coverage_at_write_times(res: CaseResults, ws: list[Wall]) -> dict[str, np.ndarray]:
    """theta(t) of each wall at the write times (:func:`wall_deposits`)."""
    cov = {w.name: np.zeros(len(res)) for w in ws}
    for i, p in enumerate(res):
        for name, (_, theta) in wall_deposits(p, ws).items():
            cov[name][i] = theta
    return cov


def plot_counts(res: CaseResults, path: Path, ws: list[Wall]) -> Path:
    series = res.series
    fig = Figure(figsize=(9, 6.5))
    top, bottom = fig.add_subplot(2, 1, 1), fig.add_subplot(2, 1, 2, sharex=None)
    if series is not None and "time" in series:
        t = series["time"]
        counted = [c for c in series if c != "time" and "coverage" not in c.lower()]
        for c in counted:
            top.plot(t, series[c], label=c)
        coverage = {c: series[c] for c in series if "coverage" in c.lower()}
        source = "postProcessing table"
    else:
        counts = res.counts()
        t = counts["time"]
        top.plot(t, counts["particles"], marker="o", ms=3, label="in domain")
        top.plot(t, counts["adsorbed"], marker="o", ms=3, label="adsorbed")
        coverage = {f"{w} coverage": v for w, v in coverage_at_write_times(res, ws).items()}
        source = "write times"
    top.set_ylabel("particles")
    top.set_title(f"counts ({source})", fontsize=10)
    top.legend(fontsize=8)
    for name, v in coverage.items():
        bottom.plot(t, v, label=name)
    bottom.set_ylabel("surface coverage θ")
    bottom.set_xlabel("t [s]")
    if coverage:
        bottom.legend(fontsize=8)
    else:
        bottom.text(0.5, 0.5, "no wall patches", transform=bottom.transAxes, ha="center", va="center")
    top.grid(alpha=0.3)
    bottom.grid(alpha=0.3)
    fig.suptitle(f"{res.case_dir.name}: counts and coverage")
    fig.tight_layout()
    return _save(fig, path)
