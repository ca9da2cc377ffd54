"""The three speed–accuracy studies (studies/*.toml) in the verification report.

Each study (:mod:`pycolloid.study`) sweeps one scene and records wall time,
particle-steps per second and an accuracy metric against its reference:

- ``dt``: run.dt 1e-3 … 1e-6 s with and without near-wall sub-stepping,
  against the capture-separation error (physics.md, Equilibrium separation);
- ``mesh``: 10³ … 40³ cells, one- and two-way coupled, against the
  terminal-velocity error (Eq. 6.4);
- ``cutoff``: the colloidal cutoff 1 … 10 d against the deposition count of
  the finest run, and the cost.

The full variant runs the study files as shipped; the quick one (the test
suite's) sweeps fewer values (the same checks where they apply).  Each
study's ``results.csv``, ``accuracy_cost.png`` and ``summary.md`` are
written under ``OUT/studies/<name>`` and its table and plot enter the report.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any

from pycolloid.resources import studies_dir
from pycolloid.study import StudyResult, run_study_file
from pycolloid.verify.common import ExperimentResult, Figure, Say, Table, _quiet, default_workers, fmt

NAME = "studies"
TITLE = "Speed–accuracy studies: dt, mesh, colloidal cutoff"
SPEC = "physics.md, Verification: speed-accuracy studies"

STUDIES_DIR = studies_dir()  # the checkout's studies/, else the installed copy
STUDIES = ("dt", "mesh", "cutoff")

#: With sub-stepping at dt = 1e-3 s the capture-separation error is below this.
SUBSTEP_ERROR = 1e-3
#: At equal accuracy the best setting is at least this many times cheaper than the plain small-dt run.
CHEAPER = 10.0
#: One-way coupled Stokes settling does not depend on the mesh: error on every mesh below this.
MESH_ERROR = 1e-3
#: The deposition count with the advised cutoffs (>= 3 d) is within this of the finest run's.
CUTOFF_COUNT = 0.05

#: The quick sweeps (the same base scenes and fixed keys as the study files).
QUICK: dict[str, dict[str, Any]] = {
    "dt": {"vary": {"run.dt": [1e-3, 1e-5], "physics.sub_stepping": [False, True]},
           "baseline": {"run.dt": 1e-5, "physics.sub_stepping": False}},
    "mesh": {"vary": {"mesh.cells": [10, 20], "physics.coupling": ["oneWay"]}},
    "cutoff": {"vary": {"colloidal.cutoff": [1.0, 3.0]}, "set": {"run.end_time": 0.05, "run.write_interval": 0.025}},
}


def _run_one(name: str, out_dir: Path, full: bool, workers: int, say: Say, resume: bool) -> StudyResult:
    path = STUDIES_DIR / f"{name}.toml"
    quick = {} if full else QUICK[name]
    # The quick sweep's values replace the file's for the keys it names
    return run_study_file(path, out_dir / NAME / ("full" if full else "quick") / name, jobs=workers,
                          vary=quick.get("vary"), set=quick.get("set"), baseline=quick.get("baseline"),
                          reuse=resume, say=say)


def _table(study: StudyResult) -> Table:
    rows = [[r.case, *(str(r.values[k]) for k in study.keys), fmt(r.wall_time, 3), r.steps,
             fmt(r.particle_steps_per_s, 3), fmt(r.value, 8), fmt(r.reference, 8),
             fmt(r.error, 3) if r.ok else f"failed: {r.note}"] for r in study.rows]
    return Table(f"Study {study.name}: {study.title}",
                 ["case", *study.keys, "wall time [s]", "steps", "particle-steps/s", study.metric.quantity,
                  "reference", "relative error"], rows,
                 f"Metric: {study.metric.name}; files: {study.csv.parent.name}/results.csv, summary.md, "
                 "accuracy_cost.png. Wall times on a shared machine: compare ratios.")


def _check_dt(result: ExperimentResult, study: StudyResult) -> None:
    row = study.row({"run.dt": 1e-3, "physics.sub_stepping": True})
    result.check("dt: capture-separation error at dt = 1e-3 s with sub-stepping", row.ok and row.error < SUBSTEP_ERROR,
                 row.error, f"< {SUBSTEP_ERROR:g} relative")
    plain = study.row({"run.dt": 1e-3, "physics.sub_stepping": False})
    result.check("dt: the thesis's explicit force at dt = 1e-3 s (no sub-stepping) is inaccurate", plain.error > 0.1,
                 plain.error, "> 0.1 relative (why sub-stepping is needed)", required=False)
    best = study.equal_accuracy()
    base = study.baseline
    ratio = best[1] if best else math.nan
    result.check("dt: at equal accuracy, the best setting is cheaper than the plain small-dt run", ratio >= CHEAPER,
                 ratio, f">= {CHEAPER:g}x (wall time of {base.case if base else '?'} / "
                        f"{best[0].case if best else '?'})")
    result.data["dt"] = {"error_dt1e-3_substepped": row.error, "equal_accuracy_speedup": ratio,
                         "best": best[0].case if best else None, "baseline": base.case if base else None}


def _check_mesh(result: ExperimentResult, study: StudyResult) -> None:
    one_way = [r for r in study.rows if r.values.get("physics.coupling") == "oneWay"]
    worst = max((r.error if r.ok else math.inf for r in one_way), default=math.inf)
    result.check("mesh: one-way terminal-velocity error on every mesh", worst < MESH_ERROR, worst,
                 f"< {MESH_ERROR:g} relative (Stokes drag does not depend on the mesh)")
    result.data["mesh"] = {"worst_one_way_error": worst,
                           "two_way_errors": {r.case: r.error for r in study.rows
                                              if r.values.get("physics.coupling") == "twoWay"}}


def _check_cutoff(result: ExperimentResult, study: StudyResult, full: bool) -> None:
    finest = study.rows[-1]
    advised = [r for r in study.rows if r.values["colloidal.cutoff"] >= 3.0]
    worst = max((r.error if r.ok else math.inf for r in advised), default=math.inf)
    result.check("cutoff: deposition count at cutoffs >= 3 d against the finest run", worst <= CUTOFF_COUNT, worst,
                 f"<= {CUTOFF_COUNT:g} relative", required=full,
                 detail="" if full else "quick: a short run deposits few particles")
    coarse = study.rows[0]
    saving = finest.wall_time / coarse.wall_time if coarse.wall_time > 0 else math.nan
    result.data["cutoff"] = {"finest_count": finest.value, "cost_finest_over_coarsest": saving,
                             "errors": {r.case: r.error for r in study.rows}}


def run(out_dir: Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    result.notes.append(
        "Each study sweeps one shipped scene (studies/*.toml; `pycolloid study` runs any sweep) and records "
        "cost and accuracy. " + ("" if full else "Quick variant: fewer values per key than the study files."))
    jobs = workers or default_workers()
    for name in STUDIES:
        say(f"  study {name}")
        study = _run_one(name, out_dir, full, jobs, say, resume)
        result.tables.append(_table(study))
        result.figures.append(Figure(str(study.plot.relative_to(out_dir)),
                                     f"Study {name}: relative error against wall time (log-log), cost and "
                                     "measured value against the varied key."))
        {"dt": lambda: _check_dt(result, study), "mesh": lambda: _check_mesh(result, study),  # noqa: B023 -- called here
         "cutoff": lambda: _check_cutoff(result, study, full)}[name]()  # noqa: B023
    result.wall_time = time.perf_counter() - started
    return result
