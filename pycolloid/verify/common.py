"""What every verification experiment shares: results, checks, and running its cases.

An experiment builds :class:`~pycolloid.batch.CaseJob` s from the shipped scenes
(``cases/<name>/scene.toml``, with a few keys overridden), runs them with
:func:`pycolloid.batch.run_cases` (independent cases in parallel, one solver
process per core), reads them with :mod:`pycolloid.results`, and returns an
:class:`ExperimentResult`: pass/fail checks against stated tolerances,
tables, figures and every number as plain JSON data.
"""

from __future__ import annotations

import copy
import math
import os
import re
import tomllib
from collections.abc import Callable, Iterable, Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pycolloid.batch import CaseJob, CaseRun, default_workers, json_safe, run_cases
from pycolloid.errors import PycolloidError
from pycolloid.resources import cases_dir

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
    spec: str  #: what it reproduces ("physics.md, Verification: drag")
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
