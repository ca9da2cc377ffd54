"""Speed-accuracy studies: sweep scene keys, run the cases in parallel, measure cost and error.

``run_study(SCENE, {"run.dt": [1e-3, 1e-4]}, OUT)`` writes one case per
combination of the varied values (the scene with those keys replaced; each
combination is validated as a scene before anything is written), runs them
``jobs`` at a time (each serial, one core), and records per case:

- wall time (the run: blockMesh and colloidalFoam);
- particle-steps: sum over the time steps of the particles in the domain
  (the ``inDomain`` column of ``deposition.dat``), and particle-steps per
  second of wall time;
- the scene's accuracy metric and its relative error against a reference:
  analytic where there is one, else the *finest* run (the last listed value
  of every varied key, so list values coarse to fine).

Metrics (:data:`METRICS`):

``capture_separation``  h of the last write vs the resting separation h* (physics.md, Equilibrium separation)
``terminal_velocity``   velocity along g at the last write vs Stokes (Eq. 6.4)
``deposition_count``    adsorbed particles at the end vs the finest run

It writes ``results.csv``, ``accuracy_cost.png`` (error against wall time,
log-log) and ``summary.md`` into the output folder, the cases into
``OUT/cases/``.  Key paths are dotted scene paths (``run.dt``,
``mesh.cells``, ``colloidal.cutoff``, ``particles.list[0].position``); a
number given for a 3-vector key (``mesh.cells = 20``) means the same value
on all three components.

A study definition (``studies/*.toml``, :func:`load_study`) names the base
scene, fixed overrides, the varied keys, the metric, an optional baseline
and an accuracy target; :func:`run_study_file` runs it.
"""

from __future__ import annotations

import copy
import csv
import itertools
import json
import math
import os
import re
import time
import tomllib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pycolloid.errors import PycolloidError, SceneError
from pycolloid.scene import Scene, did_you_mean

__all__ = [
    "METRICS",
    "Metric",
    "StudyDefinition",
    "StudyError",
    "StudyResult",
    "StudyRow",
    "apply_key",
    "load_study",
    "parse_set",
    "parse_vary",
    "particle_steps",
    "plan_study",
    "run_study",
    "run_study_file",
]

Say = Callable[[str], None]


def _quiet(message: str) -> None:
    pass


class StudyError(PycolloidError):
    """A study cannot be set up: a bad key, value, metric or study file (nothing is written)."""


# --------------------------------------------------------------------------
# Key paths: "run.dt", "mesh.cells", "particles.list[0].position"
# --------------------------------------------------------------------------

_SEGMENT = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)\Z")


def _segments(key: str) -> list[tuple[str, list[int]]]:
    out = []
    for part in key.split("."):
        m = _SEGMENT.match(part)
        if not m:
            raise StudyError(f"{key!r}: not a key path; accepted: dotted scene keys such as run.dt, mesh.cells, "
                             "colloidal.cutoff, particles.list[0].position")
        out.append((m.group(1), [int(i) for i in re.findall(r"\d+", m.group(2))]))
    return out


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def apply_key(data: dict[str, Any], key: str, value: Any) -> None:
    """Set the dotted ``key`` of a scene's TOML structure to ``value`` (in place).

    Missing tables are created, so that the scene validation names an
    unknown key with the accepted ones.  A number given for a key whose
    current value is a 3-vector of numbers is broadcast to all three.
    """
    table: Any = data
    where: list[str] = []
    segs = _segments(key)
    for n, (name, indices) in enumerate(segs):
        last = n == len(segs) - 1
        if not isinstance(table, dict):
            raise StudyError(f"{key}: {'.'.join(where)} is {_show(table)}, not a table; accepted: a key path "
                             "through tables of the scene")
        where.append(name)
        if last and not indices:
            current = table.get(name)
            if (_is_number(value) and isinstance(current, list) and len(current) == 3
                    and all(_is_number(c) for c in current)):
                value = [value] * 3
            table[name] = value
            return
        if name not in table:
            if indices:
                raise StudyError(f"{key}: the scene has no {'.'.join(where)}; accepted: an index into an "
                                 "existing array of the scene")
            table[name] = {}
        child = table[name]
        for k, i in enumerate(indices):
            if not isinstance(child, list) or i >= len(child):
                size = f"{len(child)} entries" if isinstance(child, list) else "no array"
                raise StudyError(f"{key}: {'.'.join(where)} has {size}; accepted: an index below {len(child)}"
                                 if isinstance(child, list) else f"{key}: {'.'.join(where)} is not an array")
            where[-1] += f"[{i}]"
            if last and k == len(indices) - 1:
                child[i] = value
                return
            child = child[i]
        table = child


def _show(value: Any) -> str:
    """A value as TOML-ish text (CSV cells, messages, case names)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return value
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_show(v) for v in value) + "]"
    return str(value)


def _slug(value: Any) -> str:
    return re.sub(r"[^A-Za-z0-9.+-]+", "-", _show(value)).strip("-") or "x"


# --------------------------------------------------------------------------
# --vary KEY=V1,V2,...
# --------------------------------------------------------------------------


def _split_top(text: str) -> list[str]:
    """Split on commas outside brackets: "10,[20,20,10]" -> ["10", "[20,20,10]"]."""
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        depth += ch == "["
        depth -= ch == "]"
        if ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts]


def _parse_value(text: str) -> Any:
    """A TOML value (1e-3, 20, true, [1, 2, 3], "x"); a bare word is a string (Gregory)."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def parse_vary(items: Sequence[str]) -> dict[str, list[Any]]:
    """``["run.dt=1e-3,1e-4", "mesh.cells=10,20"]`` -> ``{"run.dt": [0.001, 0.0001], "mesh.cells": [10, 20]}``."""
    vary: dict[str, list[Any]] = {}
    for item in items:
        key, sep, values = item.partition("=")
        key = key.strip()
        if not sep or not key or not values.strip():
            raise StudyError(f"--vary {item!r}: accepted: KEY=V1,V2,... (e.g. run.dt=1e-3,1e-4)")
        if key in vary:
            raise StudyError(f"--vary {key}: given twice; accepted: each key once, with all its values")
        parsed = [_parse_value(v) for v in _split_top(values)]
        if any(v == "" for v in parsed):
            raise StudyError(f"--vary {item!r}: an empty value; accepted: KEY=V1,V2,...")
        _segments(key)
        vary[key] = parsed
    return vary


def parse_set(items: Sequence[str]) -> dict[str, Any]:
    """``["run.end_time=0.1"]`` -> ``{"run.end_time": 0.1}`` (one value per key)."""
    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or not key or not value.strip():
            raise StudyError(f"--set {item!r}: accepted: KEY=VALUE (e.g. run.end_time=0.1)")
        _segments(key)
        out[key] = _parse_value(value.strip())
    return out


# --------------------------------------------------------------------------
# What a case cost: steps and particle-steps from deposition.dat
# --------------------------------------------------------------------------


def _table_files(case_dir: Path) -> list[Path]:
    from pycolloid.results import CLOUD_NAME, time_dirs

    base = case_dir / "postProcessing" / CLOUD_NAME
    return [base / n / "deposition.dat" for _, n in sorted(time_dirs(base).items())
            if (base / n / "deposition.dat").is_file()]


def _columns(path: Path, names: Sequence[str]) -> dict[str, np.ndarray]:
    """Columns of a deposition table by header name (np.loadtxt: 1e6 rows in about a second)."""
    header: list[str] = []
    with path.open() as f:
        for line in f:
            if line.startswith("#"):
                header = line.lstrip("#").split()
            elif line.strip():
                break
    missing = [n for n in names if n not in header]
    if missing:
        raise StudyError(f"{path}: no column {', '.join(missing)} in the header {' '.join(header)!r}")
    cols = [header.index(n) for n in names]
    try:
        data = np.loadtxt(path, comments="#", usecols=cols, ndmin=2)
    except ValueError:  # a line cut by a stopped run: the slow, tolerant reader
        from pycolloid.results import _read_table

        table = _read_table(path)
        return {n: table[n] for n in names}
    return {n: data[:, i] for i, n in enumerate(names)}


def particle_steps(case_dir: str | Path) -> tuple[int, int]:
    """(time steps, particle-steps) of a run: rows of deposition.dat and the sum of its inDomain column."""
    steps = total = 0
    for path in _table_files(Path(case_dir)):
        col = _columns(path, ["inDomain"])["inDomain"]
        steps += len(col)
        total += int(col.sum())
    return steps, total


def _final_adsorbed(case_dir: Path) -> float:
    files = _table_files(case_dir)
    if not files:
        raise StudyError(f"{case_dir}: no postProcessing deposition.dat")
    col = _columns(files[-1], ["adsorbed"])["adsorbed"]
    return float(col[-1]) if len(col) else 0.0


# --------------------------------------------------------------------------
# Metrics
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Metric:
    """One accuracy measure: what a case measured, and its analytic reference (None: the finest run)."""

    name: str
    quantity: str  #: "resting separation h [m]"
    reference_text: str  #: "direct computation h* (physics.md, Equilibrium separation)"
    measure: Callable[[Path, Scene], float]
    analytic: Callable[[Scene], float] | None = None


def _last_write(case_dir: Path) -> Any:
    from pycolloid.results import load_case

    res = load_case(case_dir)
    if len(res) < 2:
        raise StudyError(f"{case_dir}: no write after the initial time")
    return res[-1]


def _capture_h(case_dir: Path, scene: Scene) -> float:
    """Mean surface-to-wall separation of the particles at the last write."""
    return float(np.mean(_last_write(case_dir).h))


def _capture_reference(scene: Scene) -> float:
    from pycolloid import physics

    if len(scene.particles) == 0 or not scene.physics.colloidal_on:
        raise StudyError(f"{scene.source}: metric capture_separation needs an initial particle and colloidal forces")
    c = scene.colloidal
    h_star = physics.resting_separation(
        scene.physics.van_der_waals, scene.physics.double_layer, float(scene.particles.diameters[0]) / 2,
        rho_p=scene.particles.rho_p, rho=scene.fluid.rho, g=float(np.linalg.norm(scene.fluid.gravity)),
        hamaker=c.hamaker, wavelength=c.wavelength, zeta_p=c.zeta_particle, zeta_w=c.zeta_wall,
        concentration=c.concentration, valence=c.valence, T=c.T, eps_r=c.eps_r)
    if h_star is None:
        raise StudyError(f"{scene.source}: metric capture_separation: no resting separation for this scene (no "
                         "energy barrier: the particle reaches the wall, physics.md, Equilibrium separation); accepted: a scene with a barrier, "
                         "e.g. 0.01 or 0.001 M, or another --metric")
    return h_star


def _velocity_along_g(case_dir: Path, scene: Scene) -> float:
    """Mean velocity component along gravity at the last write."""
    g = np.asarray(scene.fluid.gravity, dtype=float)
    return float(np.mean(_last_write(case_dir).U @ (g / np.linalg.norm(g))))


def _stokes(scene: Scene) -> float:
    from pycolloid import physics

    if len(scene.particles) == 0 or not np.any(scene.fluid.gravity):
        raise StudyError(f"{scene.source}: metric terminal_velocity needs an initial particle and gravity")
    return physics.stokes_terminal_velocity(float(scene.particles.diameters[0]), scene.particles.rho_p,
                                            scene.fluid.rho, scene.fluid.nu, float(np.linalg.norm(scene.fluid.gravity)))


def _deposited(case_dir: Path, scene: Scene) -> float:
    return _final_adsorbed(case_dir)


METRICS: dict[str, Metric] = {
    "capture_separation": Metric("capture_separation", "resting separation h [m]",
                                 "direct computation h* (physics.md, Equilibrium separation)", _capture_h, _capture_reference),
    "terminal_velocity": Metric("terminal_velocity", "terminal velocity along g [m/s]",
                                "Stokes u_t (Eq. 6.4)", _velocity_along_g, _stokes),
    "deposition_count": Metric("deposition_count", "adsorbed particles at the end",
                               "the finest run", _deposited, None),
}


def default_metric(scene: Scene) -> str:
    """The metric a scene defines: deposition with injection + adsorption, capture with colloidal forces, else drag."""
    if scene.injection is not None and scene.physics.adsorption:
        return "deposition_count"
    if scene.injection is None and len(scene.particles) > 0 and np.any(scene.fluid.gravity):
        return "capture_separation" if scene.physics.colloidal_on else "terminal_velocity"
    raise StudyError(f"{scene.source}: cannot tell which accuracy metric this scene defines; accepted: --metric "
                     + " | ".join(METRICS))


def _metric(name: str | None, scene: Scene) -> Metric:
    name = name or default_metric(scene)
    if name not in METRICS:
        raise StudyError(f"metric {name!r}: unknown{did_you_mean(name, METRICS)}; accepted: {' | '.join(METRICS)}")
    return METRICS[name]


# --------------------------------------------------------------------------
# Results
# --------------------------------------------------------------------------


@dataclass
class StudyRow:
    """One case of a study: its values, what it cost and how accurate it was."""

    case: str
    case_dir: Path
    values: dict[str, Any]
    ok: bool = False
    wall_time: float = math.nan  #: s, one core
    steps: int = 0
    particle_steps: int = 0
    value: float = math.nan  #: the metric's quantity
    reference: float = math.nan
    error: float = math.nan  #: |value - reference| / |reference|
    note: str = ""

    @property
    def particle_steps_per_s(self) -> float:
        return self.particle_steps / self.wall_time if self.wall_time > 0 else math.nan


@dataclass
class StudyResult:
    """A finished study: every row, the files written, and the baseline comparison."""

    name: str
    title: str
    scene: Path
    metric: Metric
    keys: list[str]
    rows: list[StudyRow]
    out_dir: Path
    csv: Path
    plot: Path
    summary: Path
    baseline: StudyRow | None = None
    target: float | None = None
    notes: list[str] = field(default_factory=list)

    def row(self, values: Mapping[str, Any]) -> StudyRow:
        """The row with these values of the varied keys: ``result.row({"run.dt": 1e-3})``."""
        for r in self.rows:
            if all(_same(r.values[k], v) for k, v in values.items()):
                return r
        raise KeyError(_show(dict(values)))

    def rows_values(self, key: str) -> list[Any]:
        """The distinct values of a varied key, in the order given."""
        out: list[Any] = []
        for r in self.rows:
            if not any(_same(r.values[key], v) and type(r.values[key]) is type(v) for v in out):
                out.append(r.values[key])
        return out

    def cheapest(self, max_error: float) -> StudyRow | None:
        """The cheapest finished run with error <= max_error."""
        ok = [r for r in self.rows if r.ok and math.isfinite(r.error) and r.error <= max_error]
        return min(ok, key=lambda r: r.wall_time, default=None)

    def pareto(self) -> list[StudyRow]:
        """Runs no other run beats on both cost and error, cheapest first."""
        front: list[StudyRow] = []
        for r in sorted((r for r in self.rows if r.ok and math.isfinite(r.error)), key=lambda r: (r.wall_time, r.error)):
            if not front or r.error < front[-1].error:
                front.append(r)
        return front

    def equal_accuracy(self) -> tuple[StudyRow, float] | None:
        """(the cheapest run at least as accurate as the baseline, baseline wall time / its wall time).

        "At least as accurate" is error <= max(baseline error, target): two
        errors at round-off level count as equal.
        """
        b = self.baseline
        if b is None or not b.ok or not math.isfinite(b.error):
            return None
        best = self.cheapest(max(b.error, self.target or 0.0))
        return None if best is None else (best, b.wall_time / best.wall_time)

    def table(self) -> str:
        """The rows as a Markdown table."""
        head = ["case", *self.keys, "wall time [s]", "steps", "particle-steps/s", self.metric.quantity,
                "reference", "relative error"]
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for r in self.rows:
            cells = [r.case, *(_show(r.values[k]) for k in self.keys), _num(r.wall_time, 3), str(r.steps),
                     _num(r.particle_steps_per_s, 3), _num(r.value, 8), _num(r.reference, 8),
                     _num(r.error, 3) if r.ok else f"failed: {r.note}"]
            lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines)


def _same(a: Any, b: Any) -> bool:
    if _is_number(a) and _is_number(b):
        return math.isclose(float(a), float(b), rel_tol=1e-12)
    if isinstance(a, list) and _is_number(b):
        return all(_same(x, b) for x in a)
    return bool(a == b)


def _num(x: float, digits: int) -> str:
    return "—" if x is None or not math.isfinite(x) else f"{x:.{digits}g}"


# --------------------------------------------------------------------------
# Study definitions (studies/*.toml)
# --------------------------------------------------------------------------


@dataclass
class StudyDefinition:
    name: str
    title: str
    scene: Path
    vary: dict[str, list[Any]]
    set: dict[str, Any] = field(default_factory=dict)
    metric: str | None = None
    baseline: dict[str, Any] | None = None
    target: float | None = None
    description: str = ""
    source: Path | None = None


STUDY_KEYS = ("name", "title", "description", "scene", "metric", "target", "baseline", "set", "vary")


def load_study(path: str | Path) -> StudyDefinition:
    """Read a study definition: a TOML file with a [study] table (paths relative to the file)."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise StudyError(f"{path}: cannot read the study: {exc.strerror}") from exc
    except tomllib.TOMLDecodeError as exc:
        raise StudyError(f"{path}: not valid TOML: {exc}") from exc
    study = data.get("study")
    if not isinstance(study, dict):
        raise StudyError(f"{path}: no [study] table; accepted: a [study] table with keys {', '.join(STUDY_KEYS)}")
    for k in study:
        if k not in STUDY_KEYS:
            raise StudyError(f"{path}: study.{k}: unknown key{did_you_mean(k, STUDY_KEYS)}; "
                             f"accepted: keys {', '.join(STUDY_KEYS)}")
    for k in ("scene", "vary"):
        if k not in study:
            raise StudyError(f"{path}: study.{k}: required key is missing")
    vary = study["vary"]
    if not isinstance(vary, dict) or not vary or not all(isinstance(v, list) and v for v in vary.values()):
        raise StudyError(f"{path}: study.vary: accepted: a table of key path = [values, ...]")
    return StudyDefinition(
        name=str(study.get("name", path.stem)), title=str(study.get("title", path.stem)),
        scene=Path(os.path.normpath(path.parent / str(study["scene"]))), vary=dict(vary), set=dict(study.get("set", {})),
        metric=study.get("metric"), baseline=study.get("baseline"), target=study.get("target"),
        description=str(study.get("description", "")), source=path)


def run_study_file(path: str | Path, out_dir: str | Path | None = None, jobs: int = 2,
                   vary: Mapping[str, list[Any]] | None = None, set: Mapping[str, Any] | None = None,
                   metric: str | None = None, reuse: bool = False, say: Say = _quiet,
                   baseline: Mapping[str, Any] | None = None) -> StudyResult:
    """Run a study definition (into ``results/studies/<name>`` by default); ``vary``/``set`` add or replace keys.

    ``baseline`` replaces the file's (needed when ``vary`` drops its values).
    """
    d = load_study(path)
    return run_study(d.scene, {**d.vary, **(vary or {})}, out_dir or Path("results") / "studies" / d.name, jobs=jobs,
                     metric=metric or d.metric, set={**d.set, **(set or {})}, baseline=baseline or d.baseline, target=d.target,
                     name=d.name,
                     title=d.title, description=d.description, reuse=reuse, say=say)


# --------------------------------------------------------------------------
# Running a study
# --------------------------------------------------------------------------


def _scene_data(scene_path: Path) -> dict[str, Any]:
    Scene.from_toml(scene_path)  # the base scene's own problems first
    data = tomllib.loads(scene_path.read_text(encoding="utf-8"))
    particles = data.get("particles")
    if isinstance(particles, dict) and isinstance(particles.get("file"), str):
        # the case is written from the data, away from the scene file: keep its data file found
        particles["file"] = str((scene_path.parent / particles["file"]).resolve())
    return data


def _validated(scene_path: Path, data: dict[str, Any], changes: Mapping[str, Any], what: str) -> tuple[dict[str, Any], Scene]:
    out = copy.deepcopy(data)
    for key, value in changes.items():
        apply_key(out, key, value)
    try:
        return out, Scene.from_dict(out, source=str(scene_path))
    except SceneError as exc:
        raise StudyError(f"{what}: the scene refuses it:\n{exc}") from None


def plan_study(scene_path: str | Path, vary: Mapping[str, Sequence[Any]],
               set: Mapping[str, Any] | None = None) -> list[tuple[dict[str, Any], dict[str, Any], Scene]]:
    """Every combination of the varied values: (values, scene TOML structure, validated Scene); writes nothing.

    Raises :class:`StudyError` with the scene validation's message for the
    first key (or combination) the scene refuses.
    """
    scene_path = Path(scene_path)
    if not vary or any(len(v) == 0 for v in vary.values()):
        raise StudyError("nothing to vary; accepted: --vary KEY=V1,V2,... with at least one value")
    keys = list(vary)
    base = _scene_data(scene_path)
    fixed = dict(set or {})
    if fixed:
        base, _ = _validated(scene_path, base, fixed, "set " + ", ".join(f"{k} = {_show(v)}" for k, v in fixed.items()))
    for key in keys:  # one key at a time first: the error names that key
        _validated(scene_path, base, {key: vary[key][0]}, f"--vary {key} = {_show(vary[key][0])}")
    out = []
    for values in itertools.product(*(vary[k] for k in keys)):
        combo = dict(zip(keys, values))
        text = ", ".join(f"{k} = {_show(v)}" for k, v in combo.items())
        out.append((combo, *_validated(scene_path, base, combo, f"--vary {text}")))
    return out


def run_study(
    scene_path: str | Path,
    vary: Mapping[str, Sequence[Any]],
    out_dir: str | Path,
    jobs: int = 2,
    metric: str | None = None,
    *,
    set: Mapping[str, Any] | None = None,
    baseline: Mapping[str, Any] | None = None,
    target: float | None = None,
    name: str | None = None,
    title: str | None = None,
    description: str = "",
    reuse: bool = False,
    say: Say = _quiet,
) -> StudyResult:
    """Run every combination of the ``vary`` values on the scene and write results.csv, the plot and summary.md.

    ``set``: keys fixed for every case (a shorter end time, a start
    position).  ``baseline``: the values of the run to compare against
    ("the plain small-dt one"); ``target``: an accuracy target (relative
    error) for the summary.  ``reuse``: keep a finished case of an earlier
    run of the same study whose scene is unchanged (its recorded wall time),
    run only the others.  Every combination is validated as a scene before
    anything is written; a bad key raises :class:`StudyError` naming the
    key path and the accepted keys.
    """
    started = time.perf_counter()
    scene_path, out_dir = Path(scene_path), Path(out_dir)
    keys = list(vary)
    planned = plan_study(scene_path, vary, set)
    combos = [c for c, _, _ in planned]
    scenes = [(d, s) for _, d, s in planned]
    base_scene = scenes[0][1]
    m = _metric(metric, base_scene)
    references = [m.analytic(s) if m.analytic else math.nan for _, s in scenes]
    if baseline is not None:
        unknown = [k for k in baseline if k not in keys]
        if unknown:
            raise StudyError(f"baseline key {unknown[0]}: not a varied key; accepted: {', '.join(keys)}")
        if not any(all(_same(c[k], v) for k, v in baseline.items()) for c in combos):
            raise StudyError(f"baseline {_show(dict(baseline))}: not one of the combinations of the varied values")

    # Nothing was written before this point.
    from pycolloid.batch import CaseJob, run_cases

    cases_dir = out_dir / "cases"
    cases_dir.mkdir(parents=True, exist_ok=True)
    rows, jobs_ = [], []
    for i, (combo, (data, scene)) in enumerate(zip(combos, scenes)):
        case = f"{i:02d}_" + "_".join(f"{k.split('.')[-1].split('[')[0]}{_slug(v)}" for k, v in combo.items())
        rows.append(StudyRow(case, cases_dir / case, combo))
        cost = (scene.run.end_time - scene.run.start_time) / scene.run.dt * math.prod(scene.mesh.cells)
        jobs_.append((cost, CaseJob(case, data, cases_dir / case)))
    jobs_.sort(key=lambda j: -j[0])  # longest first: the cores stay busy to the end
    kept = {j.name: run for _, j in jobs_ if reuse and (run := _kept_run(j)) is not None}
    todo = [j for _, j in jobs_ if j.name not in kept]
    say(f"study {name or scene_path}: {len(rows)} cases ({len(kept)} kept from an earlier run), "
        f"{max(1, jobs)} at a time, into {out_dir}")
    runs = {**kept, **(run_cases(todo, workers=max(1, jobs), say=say) if todo else {})}
    for j in todo:
        if runs[j.name].ok:
            _record_run(j, runs[j.name])

    for row, (_, scene), ref in zip(rows, scenes, references):
        r = runs[row.case]
        row.wall_time = r.wall_time
        row.reference = ref
        if not r.ok:
            row.note = (r.error.splitlines() or ["failed"])[0][:200]
            continue
        try:
            row.steps, row.particle_steps = particle_steps(row.case_dir)
            row.value = m.measure(row.case_dir, scene)
            row.ok = math.isfinite(row.value)
            row.note = "" if row.ok else "the metric is not finite"
        except (PycolloidError, OSError, ValueError) as exc:
            row.note = str(exc).splitlines()[0][:200]
    notes = []
    if m.analytic is None:
        finest = rows[[all(_same(c[k], vary[k][-1]) for k in keys) for c in combos].index(True)]
        notes.append(f"Reference: the finest run, {finest.case} (the last value of every varied key).")
        for row in rows:
            row.reference = finest.value if finest.ok else math.nan
    for row in rows:
        if row.ok and math.isfinite(row.reference):
            row.error = (abs(row.value - row.reference) / abs(row.reference) if row.reference
                         else 0.0 if row.value == 0 else math.inf)
    base_row = None
    if baseline is not None:
        base_row = next(r for r in rows if all(_same(r.values[k], v) for k, v in baseline.items()))

    result = StudyResult(name or scene_path.parent.name, title or f"Study of {scene_path}", scene_path, m, keys, rows,
                         out_dir, out_dir / "results.csv", out_dir / "accuracy_cost.png", out_dir / "summary.md",
                         base_row, target, notes)
    _write_csv(result)
    _plot(result)
    _write_summary(result, description, time.perf_counter() - started)
    return result


RECORD = "study_run.json"  #: in each finished case: its scene and what the run cost


def _record_run(job: Any, run: Any) -> None:
    record = {"scene": job.scene, "wall_time": run.wall_time, "latest_time": run.latest_time,
              "end_time": run.end_time, "counts": run.counts}
    (job.case_dir / RECORD).write_text(json.dumps(record, indent=1, default=str), encoding="utf-8")


def _kept_run(job: Any) -> Any:
    """The recorded run of a finished case with the same scene, or None."""
    from pycolloid.run import case_state
    from pycolloid.verify.common import CaseRun

    try:
        record = json.loads((job.case_dir / RECORD).read_text(encoding="utf-8"))
        same = record["scene"] == json.loads(json.dumps(job.scene, default=str))
        if not same or not case_state(job.case_dir).finished:
            return None
    except (OSError, ValueError, KeyError, PycolloidError):
        return None
    return CaseRun(job.name, job.case_dir, True, "", float(record["wall_time"]), float(record["latest_time"]),
                   float(record["end_time"]), True, dict(record.get("counts", {})))


# --------------------------------------------------------------------------
# Output: CSV, plot, summary
# --------------------------------------------------------------------------

CSV_COLUMNS = ("case", "ok", "wall_time_s", "steps", "particle_steps", "particle_steps_per_s", "metric", "value",
               "reference", "error", "note")


def _write_csv(result: StudyResult) -> None:
    """results.csv: case, one column per varied key, then cost and accuracy (written atomically)."""
    tmp = result.csv.with_suffix(".csv.tmp")
    with tmp.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow([CSV_COLUMNS[0], *result.keys, *CSV_COLUMNS[1:]])
        for r in result.rows:
            w.writerow([r.case, *(_show(r.values[k]) for k in result.keys), str(r.ok).lower(), _g(r.wall_time),
                        r.steps, r.particle_steps, _g(r.particle_steps_per_s), result.metric.name, _g(r.value),
                        _g(r.reference), _g(r.error), r.note])
    tmp.replace(result.csv)


def _g(x: float) -> str:
    return "" if not math.isfinite(x) else repr(float(x))


def _plot(result: StudyResult) -> None:
    """Left: relative error against wall time, log-log.  Right: wall time and the metric's value against the
    first key.  One line per combination of the keys after the first."""
    from matplotlib.figure import Figure

    primary = result.keys[0]
    fig = Figure(figsize=(12.0, 5.0), dpi=100)
    ax, ax_cost = fig.subplots(1, 2)
    ax_value = ax_cost.twinx()
    done = [r for r in result.rows if r.ok and math.isfinite(r.error) and r.wall_time > 0]
    positive = [r.error for r in done if r.error > 0]
    floor = min(positive) / 100 if positive else 1e-16  # where an error of exactly 0 is drawn
    numeric = all(_is_number(v) and v > 0 for v in result.rows_values(primary))
    order = {(_show(v)): i for i, v in enumerate(result.rows_values(primary))}
    for label, rows in _groups(result).items():
        group = sorted((r for r in rows if r in done), key=lambda r: r.wall_time)
        if not group:
            continue
        x = [r.wall_time for r in group]
        y = [max(r.error, floor) for r in group]
        (line,) = ax.plot(x, y, "o-", label=label or primary)
        for r, xi, yi in zip(group, x, y):
            ax.annotate(_show(r.values[primary]), (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7,
                        color=line.get_color())
        by_key = [r for r in rows if r in done]
        xk = [float(r.values[primary]) if numeric else order[_show(r.values[primary])] for r in by_key]
        ax_cost.plot(xk, [r.wall_time for r in by_key], "o-", color=line.get_color(), label=label or "wall time")
        ax_value.plot(xk, [r.value for r in by_key], "s--", color=line.get_color(), alpha=0.6, mfc="none")
    if any(r.error == 0 for r in done):
        ax.axhline(floor, color="0.6", lw=0.8, ls=":")
        ax.text(0.01, 0.01, "points on the dotted line: error 0 (same as the reference)", transform=ax.transAxes,
                fontsize=7, color="0.4")
    if result.target:
        ax.axhline(result.target, color="tab:red", lw=0.8, ls="--", label=f"target {result.target:g}")
    if done:
        errors = [max(r.error, floor) for r in done] + ([result.target] if result.target else [])
        ax.set_ylim(min(errors) / 3, max(errors) * 3)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time per case [s] (one core)")
    ax.set_ylabel(f"relative error: {result.metric.quantity}\nvs {result.metric.reference_text}")
    ax.set_title(f"accuracy against cost (labels: {primary})", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    if numeric:
        ax_cost.set_xscale("log")
        ax_cost.minorticks_off()
        ticks = [float(v) for v in result.rows_values(primary)]
        ax_cost.set_xticks(ticks, [_show(v) for v in result.rows_values(primary)], fontsize=8)
    else:
        ax_cost.set_xticks(list(order.values()), list(order), fontsize=8)
    ax_cost.set_yscale("log")
    ax_cost.set_xlabel(primary)
    ax_cost.set_ylabel("wall time [s] (circles, solid)")
    values = [r.value for r in done]
    if values and min(values) == max(values):  # a flat line: give the axis some height
        v = values[0]
        ax_value.set_ylim(v - max(abs(v) * 0.1, 1.0), v + max(abs(v) * 0.1, 1.0))
    ax_value.set_ylabel(f"{result.metric.quantity} (squares, dashed)")
    ax_cost.set_title("cost and measured value", fontsize=9)
    ax_cost.grid(True, which="both", alpha=0.3)
    if done:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no finished case", transform=ax.transAxes, ha="center")
    fig.suptitle(result.title, fontsize=10)
    fig.tight_layout()
    tmp = result.plot.with_suffix(".tmp.png")
    fig.savefig(tmp)
    tmp.replace(result.plot)


def _groups(result: StudyResult) -> dict[str, list[StudyRow]]:
    """Rows by the values of the keys after the first ("physics.sub_stepping = true"); one group "" for one key."""
    out: dict[str, list[StudyRow]] = {}
    for r in result.rows:
        out.setdefault(", ".join(f"{k} = {_show(r.values[k])}" for k in result.keys[1:]), []).append(r)
    return out


def _write_summary(result: StudyResult, description: str, wall: float) -> None:
    m = result.metric
    lines = [f"# {result.title}", ""]
    if description:
        lines += [description.strip(), ""]
    lines += [
        f"- base scene: `{result.scene}`",
        f"- varied: {', '.join(f'`{k}`' for k in result.keys)}",
        f"- metric: `{m.name}`, {m.quantity}, relative error against {m.reference_text}",
        ("- cost: wall time of each case on one core (blockMesh + colloidalFoam); particle-steps = sum over the "
         "time steps of the particles in the domain (deposition.dat, inDomain)"),
        f"- files: `{result.csv.name}`, `{result.plot.name}`, cases in `cases/`; the whole study took {wall:.0f} s",
        "", result.table(), "",
    ]
    lines += [f"{n}" for n in result.notes]
    front = result.pareto()
    if front:
        lines += ["", "Cheapest run for each accuracy (no other run is both cheaper and more accurate):", ""]
        lines += [f"- {r.case}: error {_num(r.error, 3)}, {_num(r.wall_time, 3)} s" for r in front]
    if result.target is not None:
        best = result.cheapest(result.target)
        lines += ["", f"Accuracy target {result.target:g}: " + (
            f"cheapest run {best.case}, error {_num(best.error, 3)}, {_num(best.wall_time, 3)} s."
            if best else "no run reaches it.")]
        for label, group in _groups(result).items():
            if label:
                ok = [r for r in group if r.ok and r.error <= result.target]
                g = min(ok, key=lambda r: r.wall_time, default=None)
                lines.append(f"- with {label}: " + (f"{g.case}, error {_num(g.error, 3)}, {_num(g.wall_time, 3)} s"
                                                    if g else "no run reaches it"))
    b = result.baseline
    if b is not None:
        eq = result.equal_accuracy()
        lines += ["", f"Baseline {b.case}: error {_num(b.error, 3)}, {_num(b.wall_time, 3)} s."]
        if eq is not None:
            best, ratio = eq
            lines.append(f"At equal accuracy (error <= max(baseline error, target)) the cheapest run is {best.case}: "
                         f"error {_num(best.error, 3)}, {_num(best.wall_time, 3)} s, {ratio:.3g}x cheaper than the "
                         "baseline.")
    failed = [r for r in result.rows if not r.ok]
    if failed:
        lines += ["", "Failed cases: " + "; ".join(f"{r.case} ({r.note})" for r in failed)]
    lines += ["", f"![accuracy against cost]({result.plot.name})", ""]
    tmp = result.summary.with_suffix(".md.tmp")
    tmp.write_text("\n".join(lines), encoding="utf-8")
    tmp.replace(result.summary)
