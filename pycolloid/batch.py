"""Running a set of independent cases: write each from its scene, run them in parallel, report how each ended.

A :class:`CaseJob` names a case, the scene (TOML structure) it is written
from and its folder; :func:`run_cases` writes every case first, then runs
them, one serial solver process per core, each driven from a thread.  A
failed case is reported in its :class:`CaseRun` and does not stop the
others.  Studies (:mod:`pycolloid.study`) and the verification experiments
(:mod:`pycolloid.verify`) both run their cases through it.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import signal
import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pycolloid.run import STOP_SIGNAL

__all__ = ["CaseJob", "CaseRun", "default_workers", "json_safe", "run_cases"]

Say = Callable[[str], None]


def _quiet(message: str) -> None:
    pass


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
        run_started = time.perf_counter()
        try:
            result = run_case(job.case_dir, np=1, progress=False, resume=continues, force=not continues)
        finally:  # stopped or failed too (a batch's Ctrl-C stops its solvers): a resumed run adds to it
            ran = time.perf_counter() - run_started
            spent.write_text(json.dumps({"wall_time": before + ran}) + "\n", encoding="utf-8")
        wall = before + ran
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
