"""What every verification experiment shares: results, checks, and running its cases.

An experiment builds :class:`CaseJob` s from the shipped scenes
(``cases/<name>/scene.toml``, with a few keys overridden), runs them with
:func:`run_cases` (independent cases in parallel, one solver process per
core, each driven from a thread), reads them with :mod:`pycolloid.results`, and returns an
:class:`ExperimentResult`: pass/fail checks against stated tolerances,
tables, figures and every number as plain JSON data.
"""

from __future__ import annotations

import contextlib
import copy
import json
import math
import os
import re
import signal
import time
import tomllib
from collections.abc import Callable, Iterable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pycolloid.errors import PycolloidError
from pycolloid.resources import cases_dir
from pycolloid.run import STOP_SIGNAL

__all__ = [
    "CASES_DIR",
    "CaseJob",
    "CaseRun",
    "Check",
    "ExperimentResult",
    "Figure",
    "Table",
    "accounting_rows",
    "case_root",
    "collisions_in_log",
    "default_workers",
    "json_safe",
    "run_cases",
    "scene_data",
]

#: The shipped scenes (cases/generate.py writes them).
CASES_DIR = cases_dir()  # the checkout's cases/, else the installed copy

Say = Callable[[str], None]


def _quiet(message: str) -> None:
    pass


# --------------------------------------------------------------------------
# Results
# --------------------------------------------------------------------------


@dataclass
class Check:
    """One pass/fail comparison against a stated tolerance.

    ``required`` checks decide whether the experiment passes; the others are
    reported (a known limitation, a diagnostic) without failing it.
    """

    name: str
    passed: bool
    measured: Any  #: the number (or short text) compared
    tolerance: str  #: what was required, in words: "<= 1e-12 relative"
    detail: str = ""
    required: bool = True


@dataclass
class Table:
    title: str
    columns: list[str]
    rows: list[list[Any]]
    note: str = ""


@dataclass
class Figure:
    path: str  #: relative to the output folder
    caption: str


@dataclass
class ExperimentResult:
    """What one experiment measured, and whether it passed."""

    name: str
    title: str
    spec: str  #: what it reproduces ("SPEC 11.3")
    variant: str  #: "quick" or "full"
    checks: list[Check] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    figures: list[Figure] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    data: dict[str, Any] = field(default_factory=dict)
    wall_time: float = 0.0  #: seconds, cases and analysis

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks if c.required)

    def check(self, name: str, passed: bool, measured: Any, tolerance: str, detail: str = "",
              required: bool = True) -> bool:
        """Record a check; returns ``passed``."""
        self.checks.append(Check(name, bool(passed), measured, tolerance, detail, required))
        return bool(passed)

    def failures(self) -> list[Check]:
        return [c for c in self.checks if not c.passed]

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["passed"] = self.passed
        return json_safe(d)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> ExperimentResult:
        return cls(
            name=d["name"], title=d["title"], spec=d.get("spec", ""), variant=d.get("variant", "quick"),
            checks=[Check(**c) for c in d.get("checks", [])],
            tables=[Table(**t) for t in d.get("tables", [])],
            figures=[Figure(**f) for f in d.get("figures", [])],
            notes=list(d.get("notes", [])), data=dict(d.get("data", {})), wall_time=float(d.get("wall_time", 0.0)),
        )


def json_safe(value: Any) -> Any:
    """Plain JSON types: numpy scalars/arrays to Python, NaN and infinities to None, paths to str."""
    if isinstance(value, Mapping):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, np.ndarray):
        return json_safe(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return v if math.isfinite(v) else None
    if isinstance(value, Path):
        return str(value)
    return value


# --------------------------------------------------------------------------
# Scenes
# --------------------------------------------------------------------------


def scene_data(case: str, overrides: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The TOML structure of ``cases/<case>/scene.toml`` with dotted keys overridden.

    ``overrides={"run.end_time": 0.1, "fluid.rho": 1e-20}``; a value of None
    removes the key.
    """
    path = CASES_DIR / case / "scene.toml"
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise PycolloidError(f"{path}: cannot read the shipped scene ({exc.strerror}); "
                             "regenerate the scenes with `python cases/generate.py`") from exc
    data = copy.deepcopy(data)
    for dotted, value in (overrides or {}).items():
        *parents, key = dotted.split(".")
        table = data
        for name in parents:
            table = table.setdefault(name, {})
        if value is None:
            table.pop(key, None)
        else:
            table[key] = value
    data.setdefault("description", case)
    return data


# --------------------------------------------------------------------------
# Running cases
# --------------------------------------------------------------------------


def case_root(out_dir: str | os.PathLike[str], experiment: str, full: bool) -> Path:
    """Where an experiment's cases go: ``OUT/cases/{quick,full}/<experiment>`` (the variants never share a case)."""
    return Path(out_dir) / "cases" / ("full" if full else "quick") / experiment


@dataclass
class CaseJob:
    """A case to write from a scene (TOML structure) and run."""

    name: str
    scene: dict[str, Any]
    case_dir: Path
    #: Edits the written case before it runs: a solver switch that is not a scene key (a demonstration).
    #: Its qualified name is part of the case's record, so that a resumed run can tell it apart.
    patch: Callable[[Path], None] | None = None


@dataclass
class CaseRun:
    """How a job's run ended (picklable: it crosses the process pool)."""

    name: str
    case_dir: Path
    ok: bool
    error: str = ""
    wall_time: float = 0.0  #: seconds of solver runs, summed over resumed runs
    latest_time: float = math.nan
    end_time: float = math.nan
    finished: bool = False
    counts: dict[str, int] = field(default_factory=dict)


def default_workers() -> int:
    """Cases run at once: one per core."""
    return max(1, os.cpu_count() or 1)


#: The scene a case was written from, kept in the case folder so that a resumed run can tell it is the same.
SCENE_RECORD = "verify-scene.json"
#: The solver's wall time over every run of the case (resumed runs add to it).
WALL_RECORD = "verify-wall-time.json"


def _scene_text(scene: Mapping[str, Any], patch: Callable[[Path], None] | None = None) -> str:
    text = json.dumps(json_safe(scene), sort_keys=True, indent=1)
    return text if patch is None else f"{text}\npatch: {patch.__module__}.{patch.__qualname__}\n"


def _prepare(job: CaseJob, resume: bool) -> bool:
    """Write the job's case, unless ``resume`` and the folder holds a case of the same scene.

    Returns True when the run continues an earlier one.  Every case is
    written before any runs, so that a long batch runs the cases as the code
    wrote them when it started, whatever changes on disk meanwhile.
    """
    from pycolloid.casegen import write_case
    from pycolloid.scene import Scene

    scene = Scene.from_dict(job.scene, source=f"{job.name} (pycolloid.verify)")
    record = job.case_dir / SCENE_RECORD
    text = _scene_text(job.scene, job.patch)
    if resume and record.is_file() and record.read_text(encoding="utf-8") == text:
        return True
    write_case(scene, job.case_dir, force=True)
    if job.patch is not None:
        job.patch(job.case_dir)
    record.write_text(text, encoding="utf-8")
    (job.case_dir / WALL_RECORD).unlink(missing_ok=True)
    return False


def _run_job(job: CaseJob, resume: bool = False, prepared: bool | None = None) -> CaseRun:
    """Write (see :func:`_prepare`) and run one case; never raises for a failed run.

    ``resume``: a case folder written from the same scene continues from
    its latest time (a finished one is not run again); any other is
    written afresh.  ``prepared``: :func:`_prepare` already ran and said
    whether the run continues.  The solver's wall time, summed over every
    run of the case, is kept in the case folder beside the scene.
    """
    from pycolloid.run import run_case

    started = time.perf_counter()
    spent = job.case_dir / WALL_RECORD
    try:
        continues = _prepare(job, resume) if prepared is None else prepared
        before = 0.0
        if continues:
            with contextlib.suppress(OSError, ValueError, KeyError):
                before = float(json.loads(spent.read_text(encoding="utf-8"))["wall_time"])
        result = run_case(job.case_dir, np=1, progress=False, resume=continues, force=not continues)
        wall = before + result.wall_time
        spent.write_text(json.dumps({"wall_time": wall}) + "\n", encoding="utf-8")
    except Exception as exc:  # noqa: BLE001 -- reported per case; the other cases go on
        return _failed(job, exc, time.perf_counter() - started)
    return CaseRun(job.name, job.case_dir, result.finished,
                   "" if result.finished else f"stopped at t = {result.latest_time:g} s",
                   wall, result.latest_time, result.end_time, result.finished, dict(result.counts))


def _failed(job: CaseJob, exc: Exception, wall: float) -> CaseRun:
    return CaseRun(job.name, job.case_dir, False, f"{type(exc).__name__}: {exc}", wall)


def run_cases(jobs: Sequence[CaseJob], workers: int | None = None, say: Say = _quiet,
              resume: bool = False) -> dict[str, CaseRun]:
    """Run independent cases, ``workers`` at a time (default: one per core); by job name.

    Each case runs serially in its own solver process, driven from a thread
    (the work is in the solver subprocesses).  A failed case is reported in
    its :class:`CaseRun`; it does not stop the others.  Ctrl-C asks every
    running solver to write its current time and stop (a second Ctrl-C
    terminates them), cancels the cases not yet started, and re-raises.
    ``resume``: continue cases left unfinished by an earlier call with the
    same scenes (see :func:`_run_job`).
    """
    n = max(1, min(workers or default_workers(), len(jobs)))
    out: dict[str, CaseRun] = {}
    prepared: dict[str, bool] = {}
    for job in jobs:  # every case written first: see _prepare
        try:
            prepared[job.name] = _prepare(job, resume)
        except Exception as exc:  # noqa: BLE001 -- reported per case
            out[job.name] = _done(_failed(job, exc, 0.0), say)
    todo = [job for job in jobs if job.name in prepared]
    if n == 1:
        for job in todo:
            out[job.name] = _done(_run_job(job, resume, prepared[job.name]), say)
        return {job.name: out[job.name] for job in jobs}
    pool = ThreadPoolExecutor(max_workers=n, thread_name_prefix="pycolloid-verify")
    futures = [pool.submit(_run_job, job, resume, prepared[job.name]) for job in todo]
    try:
        for future in as_completed(futures):
            run = future.result()
            out[run.name] = _done(run, say)
    except KeyboardInterrupt:
        for f in futures:
            f.cancel()
        _signal_solvers(STOP_SIGNAL)
        say("Stopping: every running solver writes its current time and ends (Ctrl-C again to terminate them)")
        try:
            pool.shutdown(wait=True)
        except KeyboardInterrupt:
            _signal_solvers(signal.SIGTERM, group=True)
            pool.shutdown(wait=True)
        raise
    pool.shutdown(wait=True)
    return {job.name: out[job.name] for job in jobs}


def _child_pids() -> list[int]:
    """Direct children of this process (Linux /proc)."""
    pids: list[int] = []
    for task in Path("/proc/self/task").glob("*"):
        with contextlib.suppress(OSError):
            pids += [int(x) for x in (task / "children").read_text().split()]
    return pids


def _signal_solvers(sig: int, group: bool = False) -> None:
    """Send ``sig`` to the colloidalFoam (or mpirun) processes this process started."""
    for pid in _child_pids():
        try:
            name = Path(f"/proc/{pid}/comm").read_text().strip()
            if name.startswith("colloidalFoam") or name == "mpirun":
                os.killpg(pid, sig) if group else os.kill(pid, sig)
        except (OSError, ProcessLookupError):
            pass


def _done(run: CaseRun, say: Say) -> CaseRun:
    state = "ok" if run.ok else f"FAILED: {run.error.splitlines()[0] if run.error else '?'}"
    say(f"  {run.name}: {state} ({run.wall_time:.1f} s)")
    return run


# --------------------------------------------------------------------------
# Reading what the solver reports
# --------------------------------------------------------------------------

_COLLISIONS = re.compile(r"^Collisions:\s+(\d+) this step,\s+(\d+) in all", re.MULTILINE)


def collisions_in_log(case_dir: str | os.PathLike[str]) -> int | None:
    """The solver's running total of particle-particle collisions (last "Collisions:" line), or None."""
    path = Path(case_dir) / "log.colloidalFoam"
    if not path.is_file():
        return None
    found = _COLLISIONS.findall(path.read_text(errors="replace"))
    return int(found[-1][1]) if found else None


ACCOUNTING_COLUMNS = ("initial", "injected", "inDomain", "exited", "adsorbed")


def accounting_rows(series: Mapping[str, np.ndarray] | None) -> dict[str, np.ndarray] | None:
    """The particle-accounting columns of the deposition table (every time step), or None.

    The solver's ``inDomain`` counts adsorbed particles too (they stay in
    the cloud, immobile); ``mobile`` = inDomain - adsorbed is added, so that
    initial + injected = mobile + adsorbed + exited.
    """
    if series is None or not all(c in series for c in ACCOUNTING_COLUMNS):
        return None
    rows = {c: np.asarray(series[c]) for c in ("time", *ACCOUNTING_COLUMNS)}
    rows["mobile"] = rows["inDomain"] - rows["adsorbed"]
    return rows


def fmt(x: Any, digits: int = 4) -> str:
    """A number for tables: %g with ``digits`` significant digits; text unchanged."""
    if x is None:
        return "—"
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        v = float(x)
        if math.isnan(v):
            return "—"
        return f"{v:.{digits}g}"
    return str(x)


def relative(a: float, b: float) -> float:
    """|a - b| / |b| (inf when b = 0 and a != 0)."""
    if b == 0:
        return 0.0 if a == 0 else math.inf
    return abs(a - b) / abs(b)


def finite_clouds(res: Iterable[Any]) -> tuple[bool, int]:
    """(every written position and velocity finite, number of times read)."""
    n = 0
    for p in res:
        n += 1
        if not (np.all(np.isfinite(p.positions)) and np.all(np.isfinite(p.U))):
            return False, n
    return True, n
