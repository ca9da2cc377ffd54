"""A finished (or running, or stopped) case's particles as NumPy arrays.

`load_case(CASE)` lists the case's write times and reads each time's cloud on
demand: reconstructed times from ``CASE/<t>/lagrangian/colloidCloud/``,
times that exist only decomposed from every ``CASE/processor*/<t>/...``
(concatenated in processor order, with the rank that held each particle).
Files are parsed by :mod:`pycolloid.foamfile` (ascii or binary, ``.gz`` or
not).  Positions come from the plain ``positions`` file, float64 as written:
the ``coordinates`` file is barycentric and needs the mesh to be turned into
points (shared/OPENFOAM-NOTES.md).

A particle is identified across times and ranks by ``(origProcId, origId)``
(:attr:`Particles.particle_id`); the order of particles in the files changes
with decomposition and reconstruction.
"""

from __future__ import annotations

import math
import os
import re
import tempfile
import time as _time
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from pycolloid import foamfile
from pycolloid.errors import FoamFileError, PycolloidError

__all__ = [
    "CLOUD_NAME",
    "CaseResults",
    "Particles",
    "Tracks",
    "benchmark_read",
    "id_key",
    "load_case",
    "match_by_id",
    "read_cloud",
    "read_series",
    "summarize",
    "time_dirs",
]

CLOUD_NAME = "colloidCloud"  # docs/particleProperties.md

#: Per-particle fields colloidalFoam writes beside positions (colloidParticleIO.C),
#: with the value a field takes when its file is absent (the initial time has no h, Fc, adsorbed).
FIELDS: dict[str, tuple[int, float | int | None]] = {
    "U": (3, None),  # required
    "d": (1, None),  # required
    "h": (1, math.nan),  # wall separation [m]; unknown before the first step
    "Fc": (3, 0.0),  # colloidal force [N]
    "adsorbed": (1, 0),
    "adsorbedPatch": (1, -1),  # index of the wall patch a particle adsorbed on, -1 if none
    "origId": (1, None),  # required
    "origProcId": (1, None),  # required
}
#: Files of a cloud folder that are not per-particle fields.
NOT_FIELDS = {"positions", "coordinates"}

_TIME_NAME = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\Z")
_PROCESSOR = re.compile(r"processor(\d+)\Z")


# --------------------------------------------------------------------------
# One time's cloud
# --------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Particles:
    """The cloud at one time: one row per particle, in file order.

    ``processor`` is the rank whose folder held each particle when the time
    was read decomposed, else None.  ``extra`` holds other per-particle
    fields found in the cloud folder (by file name).
    """

    time: float
    positions: np.ndarray  #: (N, 3) float64 [m]
    U: np.ndarray  #: (N, 3) velocity [m/s]
    d: np.ndarray  #: (N,) diameter [m]
    h: np.ndarray  #: (N,) surface-to-wall separation [m] (nan where not yet computed)
    Fc: np.ndarray  #: (N, 3) colloidal (DLVO) force [N]
    adsorbed: np.ndarray  #: (N,) bool
    adsorbedPatch: np.ndarray  #: (N,) int64 boundary patch index, -1 if not adsorbed
    origId: np.ndarray  #: (N,) int64
    origProcId: np.ndarray  #: (N,) int64
    processor: np.ndarray | None = None  #: (N,) int64 or None
    extra: dict[str, np.ndarray] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.d.shape[0])

    @property
    def weight(self) -> np.ndarray:
        """(N,) statistical weights: importance splitting's (docs/physics.md, Importance splitting), else 1."""
        w = self.extra.get("weight")
        return np.ones(len(self.d)) if w is None else np.asarray(w, dtype=float)

    @property
    def particle_id(self) -> np.ndarray:
        """(N, 2) int64 rows ``(origProcId, origId)``: a particle's name across times and ranks."""
        return np.column_stack([self.origProcId, self.origId])

    @property
    def key(self) -> np.ndarray:
        """(N,) int64 packing of :attr:`particle_id`, for sorting and matching."""
        return id_key(self.origProcId, self.origId)

    def take(self, index: np.ndarray) -> Particles:
        """The particles selected by an index array or boolean mask, as a new Particles."""
        idx = np.asarray(index)
        return Particles(
            time=self.time,
            positions=self.positions[idx],
            U=self.U[idx],
            d=self.d[idx],
            h=self.h[idx],
            Fc=self.Fc[idx],
            adsorbed=self.adsorbed[idx],
            adsorbedPatch=self.adsorbedPatch[idx],
            origId=self.origId[idx],
            origProcId=self.origProcId[idx],
            processor=None if self.processor is None else self.processor[idx],
            extra={k: v[idx] for k, v in self.extra.items()},
        )

    def sorted_by_id(self) -> Particles:
        """The same particles ordered by ``(origProcId, origId)``."""
        return self.take(np.argsort(self.key, kind="stable"))

    def point_data(self) -> dict[str, np.ndarray]:
        """Every per-particle array except positions, by field name (for VTK export)."""
        data = {
            "U": self.U, "d": self.d, "h": self.h, "Fc": self.Fc,
            "adsorbed": self.adsorbed.astype(np.int64), "adsorbedPatch": self.adsorbedPatch,
            "origId": self.origId, "origProcId": self.origProcId,
        }
        if self.processor is not None:
            data["processor"] = self.processor
        data.update(self.extra)
        return data


def id_key(orig_proc_id: np.ndarray, orig_id: np.ndarray) -> np.ndarray:
    """One int64 per particle from ``(origProcId, origId)`` (both fit 31 bits)."""
    return (np.asarray(orig_proc_id, dtype=np.int64) << 32) | np.asarray(orig_id, dtype=np.int64)


def match_by_id(a: Particles, b: Particles) -> tuple[np.ndarray, np.ndarray]:
    """Index arrays ``(ia, ib)`` such that ``a`` row ``ia[k]`` and ``b`` row ``ib[k]`` are the same particle."""
    ka, kb = a.key, b.key
    _, ia, ib = np.intersect1d(ka, kb, assume_unique=True, return_indices=True)
    return ia, ib


def _field_path(cloud_dir: Path, name: str) -> Path | None:
    for p in (cloud_dir / name, cloud_dir / f"{name}.gz"):
        if p.is_file():
            return p
    return None


def read_cloud(cloud_dir: str | os.PathLike[str], time: float = math.nan) -> Particles:
    """Read one cloud folder (``<t>/lagrangian/<cloud>``); a missing folder is an empty cloud."""
    cloud_dir = Path(cloud_dir)
    positions_file = _field_path(cloud_dir, "positions")
    if positions_file is None:
        if cloud_dir.is_dir() and _field_path(cloud_dir, "coordinates") is not None:
            raise FoamFileError(
                f"{cloud_dir}: only the barycentric 'coordinates' file, no 'positions' file; "
                "colloidalFoam writes 'positions' at every write time (InfoSwitch writeLagrangianPositions 1), "
                "decomposePar does not: read the reconstructed time instead"
            )
        return _empty_particles(time)
    points = foamfile.read_positions(positions_file).points
    n = len(points)
    values: dict[str, np.ndarray] = {}
    for name, (ncomp, default) in FIELDS.items():
        path = _field_path(cloud_dir, name)
        if path is None:
            if default is None and n:
                raise FoamFileError(f"{cloud_dir}: no '{name}' file for {n} particles; colloidalFoam writes "
                                    f"{', '.join(FIELDS)} at every write time")
            values[name] = _filled(n, ncomp, default if default is not None else 0)
            continue
        values[name] = _checked(foamfile.read_lagrangian_field(path), n, ncomp, path)
    extra: dict[str, np.ndarray] = {}
    for path in sorted(cloud_dir.iterdir()):
        name = path.name.removesuffix(".gz")
        if name in FIELDS or name in NOT_FIELDS or not path.is_file():
            continue
        try:
            arr = foamfile.read_lagrangian_field(path)
        except FoamFileError:
            continue  # not a per-particle field file
        if arr.shape[:1] == (n,):
            extra[name] = arr
    return Particles(
        time=time,
        positions=points,
        U=values["U"].astype(np.float64, copy=False),
        d=values["d"].astype(np.float64, copy=False),
        h=values["h"].astype(np.float64, copy=False),
        Fc=values["Fc"].astype(np.float64, copy=False),
        adsorbed=values["adsorbed"].astype(bool),
        adsorbedPatch=values["adsorbedPatch"].astype(np.int64, copy=False),
        origId=values["origId"].astype(np.int64, copy=False),
        origProcId=values["origProcId"].astype(np.int64, copy=False),
        extra=extra,
    )


def _filled(n: int, ncomp: int, value: float) -> np.ndarray:
    shape = (n,) if ncomp == 1 else (n, ncomp)
    return np.full(shape, value, dtype=np.float64 if isinstance(value, float) else np.int64)


def _checked(arr: np.ndarray, n: int, ncomp: int, path: Path) -> np.ndarray:
    if len(arr) == 0 and n == 0:
        return _filled(0, ncomp, 0.0)
    shape = (n,) if ncomp == 1 else (n, ncomp)
    if arr.shape != shape:
        raise FoamFileError(f"{path}: holds an array of shape {arr.shape}, expected {shape} "
                            f"(one {'value' if ncomp == 1 else f'{ncomp}-vector'} per particle of 'positions')")
    return arr


def _empty_particles(time: float) -> Particles:
    return Particles(
        time=time, positions=np.empty((0, 3)), U=np.empty((0, 3)), d=np.empty(0), h=np.empty(0),
        Fc=np.empty((0, 3)), adsorbed=np.empty(0, dtype=bool), adsorbedPatch=np.empty(0, dtype=np.int64),
        origId=np.empty(0, dtype=np.int64),
        origProcId=np.empty(0, dtype=np.int64),
    )


def _concatenate(parts: list[Particles], procs: list[int], time: float) -> Particles:
    if not parts:
        return Particles(**{**_empty_particles(time).__dict__, "processor": np.empty(0, dtype=np.int64)})
    extra_names = set.intersection(*(set(p.extra) for p in parts))
    return Particles(
        time=time,
        positions=np.concatenate([p.positions for p in parts]),
        U=np.concatenate([p.U for p in parts]),
        d=np.concatenate([p.d for p in parts]),
        h=np.concatenate([p.h for p in parts]),
        Fc=np.concatenate([p.Fc for p in parts]),
        adsorbed=np.concatenate([p.adsorbed for p in parts]),
        adsorbedPatch=np.concatenate([p.adsorbedPatch for p in parts]),
        origId=np.concatenate([p.origId for p in parts]),
        origProcId=np.concatenate([p.origProcId for p in parts]),
        processor=np.concatenate([np.full(len(p), r, dtype=np.int64) for p, r in zip(parts, procs)]),
        extra={k: np.concatenate([p.extra[k] for p in parts]) for k in sorted(extra_names)},
    )


# --------------------------------------------------------------------------
# Time folders
# --------------------------------------------------------------------------


def time_dirs(folder: str | os.PathLike[str]) -> dict[float, str]:
    """The time folders of a case or processor folder: {time value: folder name}, sorted by time."""
    folder = Path(folder)
    if not folder.is_dir():
        return {}
    found = {}
    for entry in os.scandir(folder):
        if entry.is_dir() and _TIME_NAME.match(entry.name):
            found[float(entry.name)] = entry.name
    return dict(sorted(found.items()))


# --------------------------------------------------------------------------
# Which folders pycolloid wrote (what --force may delete)
# --------------------------------------------------------------------------

#: The file `pycolloid new` writes into every case: `--force` deletes nothing in a folder without it.
CASE_MARKER = ".pycolloid-case"

#: Top-level names of a case that pycolloid or the OpenFOAM tools it runs write (besides time folders):
#: the case, its logs and outputs, and the records of verify, study and bench runs.
_CASE_ENTRIES = re.compile("^(" + "|".join((
    r"system", r"constant", r"scene\.toml", re.escape(CASE_MARKER), r"\.pycolloid-run\.lock", r"log\..+",
    r"processor\d+", r"postProcessing", r"dynamicCode", r"damaged", r"VTK", r"plots",
    r"verify-[a-z-]+\.json", r"study_run\.json", r"callgrind\..+",
)) + r")\Z")


def marker_text(version: str, source: str) -> str:
    """What the case marker says (a reader who finds the file learns what it protects)."""
    return (f"A case written by pycolloid {version} from scene {source}.\n"
            "`pycolloid new --force` may replace this folder and `pycolloid run --force` may delete its\n"
            "results; both refuse a folder without this file, or one holding files they did not write.\n")


def written_by_pycolloid(case_dir: str | os.PathLike[str]) -> bool:
    """True for a case folder pycolloid wrote: it holds the marker, or (a case written before
    the marker existed) its system/controlDict opens with pycolloid's banner."""
    case_dir = Path(case_dir)
    if (case_dir / CASE_MARKER).is_file():
        return True
    try:
        with (case_dir / "system" / "controlDict").open("rb") as f:
            head = f.read(400)
    except OSError:
        return False
    return b"Written by pycolloid" in head


def foreign_entries(case_dir: str | os.PathLike[str]) -> list[str]:
    """Top-level entries of a case folder that neither pycolloid nor OpenFOAM's tools write
    (a user's own files), sorted."""
    case_dir = Path(case_dir)
    try:
        names = os.listdir(case_dir)
    except OSError:
        return []
    return sorted(n for n in names if not (_CASE_ENTRIES.match(n) or
                                           (_TIME_NAME.match(n) and (case_dir / n).is_dir())))


def processor_dirs(case_dir: str | os.PathLike[str]) -> list[tuple[int, Path]]:
    """``[(rank, CASE/processorN), ...]`` sorted by rank."""
    case_dir = Path(case_dir)
    if not case_dir.is_dir():
        return []
    found = []
    for entry in os.scandir(case_dir):
        m = _PROCESSOR.match(entry.name)
        if m and entry.is_dir():
            found.append((int(m.group(1)), Path(entry.path)))
    return sorted(found)


# --------------------------------------------------------------------------
# Tracks
# --------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Tracks:
    """Every particle's path over the write times, as a ragged array.

    Particle ``j`` (id ``ids[j]`` = (origProcId, origId)) was seen at
    ``times[offsets[j]:offsets[j+1]]`` at ``positions[offsets[j]:offsets[j+1]]``.
    """

    ids: np.ndarray  #: (M, 2) int64
    offsets: np.ndarray  #: (M + 1,) int64
    times: np.ndarray  #: (K,) float64
    positions: np.ndarray  #: (K, 3) float64
    adsorbed: np.ndarray  #: (K,) bool

    def __len__(self) -> int:
        return len(self.ids)

    def __getitem__(self, j: int) -> tuple[np.ndarray, np.ndarray]:
        s = slice(self.offsets[j], self.offsets[j + 1])
        return self.times[s], self.positions[s]

    @property
    def lengths(self) -> np.ndarray:
        return np.diff(self.offsets)


# --------------------------------------------------------------------------
# A case
# --------------------------------------------------------------------------


class CaseResults:
    """The write times of a case and, on demand, each time's :class:`Particles`.

    ``source`` chooses where times are read: ``"auto"`` (reconstructed where
    the case folder has the time, else decomposed), ``"reconstructed"`` or
    ``"decomposed"``.  Index it by position (``res[-1]``) or use
    :meth:`at` with a time value; iterate it for every time.
    """

    def __init__(self, case_dir: str | os.PathLike[str], cloud: str = CLOUD_NAME, source: str = "auto") -> None:
        if source not in ("auto", "reconstructed", "decomposed"):
            raise PycolloidError(f"source = {source!r}: accepted are 'auto', 'reconstructed', 'decomposed'")
        self.case_dir = Path(case_dir)
        if not self.case_dir.is_dir():
            raise PycolloidError(f"{self.case_dir}: no such case folder")
        self.cloud = cloud
        self.source = source
        self._root_times = time_dirs(self.case_dir) if source != "decomposed" else {}
        self._procs = processor_dirs(self.case_dir) if source != "reconstructed" else []
        self._proc_times = time_dirs(self._procs[0][1]) if self._procs else {}
        if source == "decomposed" and not self._procs:
            raise PycolloidError(f"{self.case_dir}: not decomposed (no processor* folders)")
        names = dict(self._proc_times)
        names.update(self._root_times)  # the root's spelling wins
        self._names = dict(sorted(names.items()))
        self.times = np.array(list(self._names), dtype=np.float64)
        self.time_names = list(self._names.values())
        self._cache: dict[float, Particles] = {}

    def __repr__(self) -> str:
        return f"CaseResults({str(self.case_dir)!r}, {len(self.times)} times, source={self.source!r})"

    def __len__(self) -> int:
        return len(self.times)

    def __iter__(self) -> Iterator[Particles]:
        for i in range(len(self.times)):
            yield self[i]

    def __getitem__(self, i: int) -> Particles:
        t = float(self.times[i])
        if t not in self._cache:
            self._cache[t] = self._read(t)
        return self._cache[t]

    def index(self, time: float) -> int:
        """Position of the write time nearest to ``time``; error if none is within 1e-9 relative."""
        if not len(self.times):
            raise PycolloidError(f"{self.case_dir}: no time folders")
        i = int(np.argmin(np.abs(self.times - time)))
        if abs(self.times[i] - time) > 1e-9 * max(abs(time), 1e-300) + 1e-300:
            raise PycolloidError(f"{self.case_dir}: no write time {time:g}; written: {', '.join(self.time_names)}")
        return i

    def at(self, time: float) -> Particles:
        """The particles at the write time ``time``."""
        return self[self.index(time)]

    def is_decomposed(self, time: float) -> bool:
        """True if this time is (or will be) read from the processor folders."""
        return time not in self._root_times and time in self._proc_times

    def _read(self, t: float) -> Particles:
        name = self._names[t]
        if not self.is_decomposed(t):
            cloud = self.case_dir / name / "lagrangian" / self.cloud
            if not cloud.is_dir():
                self._check_empty(self.case_dir / name)
            return read_cloud(cloud, t)
        folders = [(rank, folder / name / "lagrangian" / self.cloud) for rank, folder in self._procs]
        if any(d.is_dir() and _field_path(d, "positions") is None for _, d in folders):
            return self._read_without_positions(t, name, folders)
        return _concatenate([read_cloud(d, t) for _, d in folders], [r for r, _ in folders], t)

    def _check_empty(self, time_dir: Path) -> None:
        """A time with no cloud folder holds no particle, unless its accounting says otherwise
        (a folder lost or removed): then reading it as empty would be wrong."""
        book = time_dir / "uniform" / "lagrangian" / self.cloud / "particleAccounting"
        if not book.is_file():
            return
        try:
            _, d = foamfile.read_foam_file(book)
            in_domain = int(d.get("inDomain", 0))
        except (FoamFileError, OSError, TypeError, ValueError, UnicodeDecodeError):
            return
        if in_domain:
            raise FoamFileError(f"{time_dir / 'lagrangian' / self.cloud}: missing, but {book} counts "
                                f"{in_domain} particles in the domain at that time; the time folder is damaged")

    def _read_without_positions(self, t: float, name: str, folders: list[tuple[int, Path]]) -> Particles:
        """A decomposed time without 'positions' (decomposePar's output): the case folder's
        cloud of the same time, with each particle's rank from the processor folders' origId files."""
        root = self.case_dir / name / "lagrangian" / self.cloud
        if not root.is_dir():
            raise FoamFileError(
                f"{folders[0][1]}: only the barycentric 'coordinates' file, no 'positions' file, and no "
                f"{root} to take positions from; reconstruct the case (reconstructPar) and read it reconstructed"
            )
        whole = read_cloud(root, t)
        keys, ranks = [], []
        for r, d in folders:
            if not d.is_dir():
                continue
            ids = [_field_path(d, f) for f in ("origProcId", "origId")]
            if ids[0] is None or ids[1] is None:
                raise FoamFileError(f"{d}: no origProcId/origId files to tell which particles it holds")
            k = id_key(foamfile.read_lagrangian_field(ids[0]), foamfile.read_lagrangian_field(ids[1]))
            keys.append(k)
            ranks.append(np.full(len(k), r, dtype=np.int64))
        key = np.concatenate(keys) if keys else np.empty(0, np.int64)
        rank = np.concatenate(ranks) if ranks else np.empty(0, np.int64)
        order = np.argsort(key)
        key, rank = key[order], rank[order]
        pos = np.minimum(np.searchsorted(key, whole.key), max(len(key) - 1, 0))
        if len(key) != len(whole) or (len(key) and not np.array_equal(key[pos], whole.key)):
            raise FoamFileError(f"{self.case_dir}: time {name}: the processor folders hold {len(key)} particles, "
                                f"the case folder {len(whole)}, not the same ones")
        processor = rank[pos]
        sort = np.argsort(processor, kind="stable")  # processor order, as a decomposed read gives
        p = whole.take(sort)
        return Particles(**{**p.__dict__, "processor": processor[sort]})

    def counts(self) -> dict[str, np.ndarray]:
        """Particles and adsorbed particles at every write time (reads every time)."""
        n = np.array([len(p) for p in self], dtype=np.int64)
        ads = np.array([int(p.adsorbed.sum()) for p in self], dtype=np.int64)
        return {"time": self.times.copy(), "particles": n, "adsorbed": ads}

    def tracks(self) -> Tracks:
        """Every particle's positions over the write times (reads every time)."""
        keys, times, pos, ads = [], [], [], []
        for p in self:
            keys.append(p.key)
            times.append(np.full(len(p), p.time))
            pos.append(p.positions)
            ads.append(p.adsorbed)
        if not keys:
            return Tracks(np.empty((0, 2), np.int64), np.zeros(1, np.int64), np.empty(0), np.empty((0, 3)),
                          np.empty(0, bool))
        k, t = np.concatenate(keys), np.concatenate(times)
        order = np.lexsort((t, k))
        k, t = k[order], t[order]
        unique, first = np.unique(k, return_index=True)
        ids = np.column_stack([unique >> 32, unique & 0xFFFFFFFF])
        offsets = np.append(first, len(k)).astype(np.int64)
        return Tracks(ids, offsets, t, np.concatenate(pos)[order], np.concatenate(ads)[order])

    @cached_property
    def series(self) -> dict[str, np.ndarray] | None:
        """The time series of ``postProcessing/<cloud>/*/deposition.dat`` by column name, or None."""
        return read_series(self.case_dir, self.cloud)

    def summary(self) -> RunSummary:
        """Counts, coverage per wall and the deposition rate with its Poisson error (:func:`summarize`)."""
        return summarize(self)


def load_case(case_dir: str | os.PathLike[str], cloud: str = CLOUD_NAME, source: str = "auto") -> CaseResults:
    """Open a case's results: ``res.times``, ``res[i]`` / ``res.at(t)`` -> :class:`Particles`, ``res.series``."""
    return CaseResults(case_dir, cloud, source)


# --------------------------------------------------------------------------
# postProcessing time series
# --------------------------------------------------------------------------


def read_series(case_dir: str | os.PathLike[str], cloud: str = CLOUD_NAME,
                name: str = "deposition.dat") -> dict[str, np.ndarray] | None:
    """Columns of the deposition table by header name, or None when the case has none.

    A resumed run starts a new ``postProcessing/<cloud>/<startTime>/`` folder;
    the tables are joined in start-time order, a later one replacing the rows
    of an earlier one from its first time on.
    """
    base = Path(case_dir) / "postProcessing" / cloud
    tables = [(t, base / n / name) for t, n in time_dirs(base).items() if (base / n / name).is_file()]
    if not tables:
        return None
    merged: dict[str, np.ndarray] | None = None
    for _, path in tables:
        table = _read_table(path)
        if not table or not len(next(iter(table.values()))):
            continue
        if merged is None:
            merged = table
            continue
        t0 = next(iter(table.values()))[0]
        keep = next(iter(merged.values())) < t0
        columns = list(merged) + [c for c in table if c not in merged]
        n_new = len(next(iter(table.values())))
        merged = {
            c: np.concatenate([merged[c][keep] if c in merged else np.full(int(keep.sum()), np.nan),
                               table[c] if c in table else np.full(n_new, np.nan)])
            for c in columns
        }
    return merged


def _read_table(path: Path) -> dict[str, np.ndarray]:
    """A whitespace-separated table whose last '#' line before the data names the columns."""
    header: list[str] | None = None
    rows: list[list[float]] = []
    for line in path.read_text(errors="replace").splitlines():
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            if not rows:
                header = _header_names(s.lstrip("#").strip())
            continue
        try:
            rows.append([float(x) for x in s.replace("(", " ").replace(")", " ").split()])
        except ValueError:
            raise FoamFileError(f"{path}: not a row of numbers: {s[:80]!r}") from None
    if not rows:
        return {}
    width = max(len(r) for r in rows)
    rows = [r for r in rows if len(r) == width]  # a line cut by a stopped run
    data = np.array(rows, dtype=np.float64)
    names = header if header and len(header) == width else None
    if names is None and header:
        names = [h for h in re.split(r"\s+", " ".join(header)) if h]
        names = names if len(names) == width else None
    if names is None:
        names = ["time"] + [f"column{i}" for i in range(1, width)]
    names[0] = "time" if names[0].lower() in ("time", "t") else names[0]
    return {n: data[:, i] for i, n in enumerate(names)}


def _header_names(text: str) -> list[str]:
    """Column names: tab-separated, or separated by two or more spaces, or by single spaces."""
    for sep in (r"\t+", r"\s{2,}", r"\s+"):
        parts = [p.strip() for p in re.split(sep, text) if p.strip()]
        if len(parts) > 1:
            return parts
    return [text] if text else []


# --------------------------------------------------------------------------
# Benchmark
# --------------------------------------------------------------------------


def benchmark_read(n: int = 100_000, format: str = "ascii", repeat: int = 3) -> float:
    """Seconds to read one time of ``n`` particles (all fields), best of ``repeat``.

    Writes a throw-away cloud with the same files colloidalFoam writes
    (positions, U, d, h, Fc, adsorbed, origId, origProcId; 17 digits) and
    reads it back with :func:`read_cloud`.
    """
    rng = np.random.default_rng(0)
    with tempfile.TemporaryDirectory(prefix="pycolloid-bench-") as tmp:
        cloud = Path(tmp) / "0.1" / "lagrangian" / CLOUD_NAME
        cloud.mkdir(parents=True)
        write_cloud(cloud, {
            "positions": rng.random((n, 3)) * 1e-3,
            "U": rng.normal(size=(n, 3)) * 1e-3,
            "d": rng.uniform(0.5e-6, 2e-6, n),
            "h": rng.random(n) * 1e-6,
            "Fc": rng.normal(size=(n, 3)) * 1e-12,
            "adsorbed": (rng.random(n) < 0.1).astype(np.int64),
            "origId": np.arange(n, dtype=np.int64),
            "origProcId": np.zeros(n, dtype=np.int64),
        }, format=format)
        best = math.inf
        for _ in range(repeat):
            start = _time.perf_counter()
            p = read_cloud(cloud, 0.1)
            best = min(best, _time.perf_counter() - start)
            assert len(p) == n
    return best


def write_cloud(cloud_dir: str | os.PathLike[str], values: dict[str, np.ndarray], format: str = "ascii",
                cells: np.ndarray | None = None) -> None:
    """Write a cloud folder as colloidalFoam does (for tests and benchmarks): positions + fields."""
    cloud_dir = Path(cloud_dir)
    cloud_dir.mkdir(parents=True, exist_ok=True)
    n = len(values["positions"])
    foamfile.write_positions(cloud_dir / "positions", values["positions"],
                             np.zeros(n, np.int64) if cells is None else cells,
                             foam_class="Cloud<colloidParticle>", format=format)
    for name, arr in values.items():
        if name == "positions":
            continue
        a = np.asarray(arr)
        cls = ("labelField" if a.dtype.kind in "iub" else "vectorField" if a.ndim == 2 else "scalarField")
        foamfile.write_lagrangian_field(cloud_dir / name, a.astype(np.int64) if cls == "labelField" else a,
                                        foam_class=cls, format=format)


# --------------------------------------------------------------------------
# A run in a few numbers (pycolloid summary, notebooks)
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class WallSummary:
    """One wall patch at the summary's time."""

    name: str
    adsorbed: int
    coverage: float  #: theta = sum of pi a^2 of its adsorbed particles / its area
    area: float | None  #: [m^2]; None when the mesh does not say
    flux: float | None  #: adsorbed / (area * duration) [1/(m^2 s)]
    flux_error: float | None  #: Poisson: sqrt(adsorbed) / (area * duration)


@dataclass(frozen=True)
class RunSummary:
    """What a run did, from the postProcessing table (else from the last write time).

    The deposition rate is the mean over the run, adsorbed / duration; the
    adsorptions are taken as a Poisson process, so its standard error is
    sqrt(adsorbed) / duration (relative error 1 / sqrt(adsorbed)).
    """

    case_dir: Path
    start_time: float
    time: float  #: the time the counts are of
    initial: int | None  #: particles at the start (seeded)
    injected: int | None
    exited: int | None
    in_domain: int
    adsorbed: int
    walls: list[WallSummary]
    source: str  #: "postProcessing table" or "write times"

    @property
    def duration(self) -> float:
        return self.time - self.start_time

    @property
    def deposition_rate(self) -> float:
        """Adsorbed particles per second over the run."""
        return self.adsorbed / self.duration if self.duration > 0 else math.nan

    @property
    def deposition_rate_error(self) -> float:
        """Poisson standard error of :attr:`deposition_rate`."""
        return math.sqrt(self.adsorbed) / self.duration if self.duration > 0 else math.nan

    def as_dict(self) -> dict[str, object]:
        """Plain values (for JSON, pandas)."""
        return {
            "case": str(self.case_dir), "start_time": self.start_time, "time": self.time,
            "initial": self.initial, "injected": self.injected, "exited": self.exited,
            "in_domain": self.in_domain, "adsorbed": self.adsorbed,
            "deposition_rate": self.deposition_rate, "deposition_rate_error": self.deposition_rate_error,
            "walls": {w.name: {"adsorbed": w.adsorbed, "coverage": w.coverage, "area": w.area, "flux": w.flux,
                               "flux_error": w.flux_error} for w in self.walls},
            "source": self.source,
        }

    def text(self) -> str:
        def count(v: int | None) -> str:
            return "?" if v is None else str(v)

        lines = [f"{self.case_dir.name}: t = {self.start_time:g} .. {self.time:g} s ({self.source})",
                 (f"  injected {count(self.injected)}, initial {count(self.initial)}, exited {count(self.exited)}, "
                  f"in the domain {self.in_domain}, adsorbed {self.adsorbed}")]
        rel = f" ({100 / math.sqrt(self.adsorbed):.0f} %)" if self.adsorbed else ""
        lines.append(f"  deposition rate {self.deposition_rate:.4g} +- {self.deposition_rate_error:.2g} "
                     f"particles/s{rel} (Poisson error)")
        for w in self.walls:
            flux = (f", flux {w.flux:.4g} +- {w.flux_error:.2g} 1/(m^2 s)"
                    if w.flux is not None and w.flux_error is not None else "")
            lines.append(f"  {w.name}: adsorbed {w.adsorbed}, coverage theta = {w.coverage:.3g}{flux}")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.text()


def summarize(res: CaseResults) -> RunSummary:
    """A :class:`RunSummary` of a case: the table's last row, or the last write time's cloud."""
    from pycolloid.plot import (  # the wall geometry (nothing is drawn)
        wall_deposits,
        walls,
    )

    control = res.case_dir / "system" / "controlDict"
    start = float(foamfile.read_foam_file(control)[1].get("startTime", 0.0)) if control.is_file() else 0.0
    planes = walls(res.case_dir)
    areas = {w.name: w.area for w in planes}
    series = res.series
    if series is not None and "time" in series and len(series["time"]):
        last = {name: values[-1] for name, values in series.items()}

        def column(name: str) -> int | None:
            return int(last[name]) if name in last and np.isfinite(last[name]) else None

        names = [c[: -len("_count")] for c in series if c.endswith("_count")]
        wall_counts = {n: (column(f"{n}_count") or 0, float(last.get(f"{n}_coverage", math.nan))) for n in names}
        time, source = float(last["time"]), "postProcessing table"
        in_domain, adsorbed = column("inDomain"), column("adsorbed")
        initial, injected, exited = column("initial"), column("injected"), column("exited")
        if in_domain is None or adsorbed is None:
            raise PycolloidError(f"{res.case_dir}: the deposition table has no inDomain/adsorbed columns")
    else:
        if not len(res):
            raise PycolloidError(f"{res.case_dir}: no results yet (no write times, no postProcessing table)")
        p = res[-1]
        time, source = float(p.time), "write times"
        in_domain, adsorbed = len(p), int(p.adsorbed.sum())
        initial = injected = exited = None
        wall_counts = wall_deposits(p, planes) if planes else {}
    duration = time - start
    summaries = []
    for name, (n, theta) in wall_counts.items():
        area = areas.get(name)
        ok = area is not None and area > 0 and duration > 0
        summaries.append(WallSummary(name, n, theta, area,
                                     n / (area * duration) if ok else None,  # type: ignore[operator]
                                     math.sqrt(n) / (area * duration) if ok else None))  # type: ignore[operator]
    return RunSummary(res.case_dir, start, time, initial, injected, exited, in_domain, adsorbed, summaries, source)


# --------------------------------------------------------------------------
# The solver's own CPU time, from its log
# --------------------------------------------------------------------------

_STEP_TIMES = re.compile(r"^Time = ([0-9.eE+-]+)\s*$.*?^ExecutionTime = ([0-9.eE+-]+) s", re.MULTILINE | re.DOTALL)


def solver_cpu_times(case_dir: str | os.PathLike[str]) -> tuple[np.ndarray, np.ndarray]:
    """(simulated time, solver CPU time) [s] after each step, from log.colloidalFoam (empty if none).

    A resumed case's log holds every run, each counting its ExecutionTime from 0: the CPU time carries on
    from the run before (the sum over the runs)."""
    try:
        text = (Path(case_dir) / "log.colloidalFoam").read_text(errors="replace")
    except OSError:
        return np.zeros(0), np.zeros(0)
    pairs = np.array(_STEP_TIMES.findall(text), dtype=float).reshape(-1, 2)
    cpu = pairs[:, 1]
    # At each restart (ExecutionTime falls) the runs before it carry their last value on
    carried = np.cumsum(np.concatenate([[0.0], np.where(np.diff(cpu) < 0, cpu[:-1], 0.0)]))[: len(cpu)]
    return pairs[:, 0], cpu + carried


def solver_cpu_time(case_dir: str | os.PathLike[str]) -> float:
    """The solver's CPU time [s]: its last reported ExecutionTime, summed over a resumed case's runs; nan if
    none."""
    _, cpu = solver_cpu_times(case_dir)
    return float(cpu[-1]) if len(cpu) else math.nan
