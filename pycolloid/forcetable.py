"""The solver's DLVO and hydrophobic forces against separation, from the compiled colloidForceTable utility.

colloidForceTable evaluates the `colloidal` dictionary of a case's
constant/particleProperties with the same C++ code the cloud uses
(colloidalFoam_src/colloidParticle/forces/colloidalForces) and writes the
table at 17 significant digits, so the arrays returned here are the
solver's doubles exactly.  tests/test_solver_forces.py compares them with
:mod:`pycolloid.physics`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from pycolloid import foamfile, models, physics
from pycolloid.errors import PycolloidError, SolverError
from pycolloid.foamenv import run_tool

__all__ = [
    "ForceTable",
    "colloidal_dict",
    "force_table",
    "read_force_table",
    "write_table_case",
]

FloatArray = NDArray[np.float64]

UTILITY = "colloidForceTable"
#: Where the utility writes its table, relative to the case.
OUTPUT = Path("postProcessing") / UTILITY / "forceTable.dat"
#: Columns always present, then the sphere-sphere ones when diameter2 was given.
COLUMNS = ("h", "F_vdw", "F_edl", "F_total", "V_vdw", "V_edl", "V_total", "F_hyd", "V_hyd")
SPHERE_COLUMNS = ("Fss_vdw", "Fss_edl", "Fss_hyd")

_CONTROL_DICT: dict[str, Any] = {
    "application": UTILITY,
    "startFrom": "startTime",
    "startTime": 0,
    "stopAt": "endTime",
    "endTime": 1,
    "deltaT": 1,
    "writeControl": "timeStep",
    "writeInterval": 1,
}


@dataclass(frozen=True)
class ForceTable:
    """One colloidForceTable run: forces [N] (positive repulsive) and energies [J] against h [m].

    F_vdw, F_edl, F_hyd, V_*: the models (no cutoff, no limit; the
    hydrophobic ones 0 for ``hydrophobic none``); V_total = V_vdw + V_edl +
    V_hyd; F_total: the force the cloud applies (the sum, 0 unless
    0 < h < cutoff*d, |F| <= forceLimit, held at its minSeparation value
    below it when no forceLimit is given); Fss_*: sphere-sphere forces of
    diameter and diameter2, or None.
    """

    h: FloatArray
    F_vdw: FloatArray
    F_edl: FloatArray
    F_total: FloatArray
    V_vdw: FloatArray
    V_edl: FloatArray
    V_total: FloatArray
    F_hyd: FloatArray
    V_hyd: FloatArray
    Fss_vdw: FloatArray | None = None
    Fss_edl: FloatArray | None = None
    Fss_hyd: FloatArray | None = None


def colloidal_dict(
    vdw: str,
    edl: str,
    *,
    hamaker: float = physics.HAMAKER_DEFAULT,
    wavelength: float = physics.WAVELENGTH_DEFAULT,
    concentration: float = physics.CONCENTRATION_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    valence: float = physics.VALENCE_DEFAULT,
    T: float = physics.T_DEFAULT,
    eps_r: float = physics.EPS_R_DEFAULT,
    cutoff: float = models.default("colloidal", "cutoff"),
    force_limit: float | None = None,
    hydrophobic: str = "none",
    hydrophobic_constants: Mapping[str, float] | None = None,
) -> dict[str, Any]:
    """The `colloidal` block of particleProperties (docs/particleProperties.md).

    Zeta potentials left as None come from the table of physics.md, Material properties for the
    concentration; cutoff is in particle diameters; force_limit None: the
    solver's default (the force held at its 0.1 nm value below 0.1 nm).
    hydrophobic: ``none | exponential | powerLaw | doubleExponential`` with
    its constants by the names of physics.hydrophobic_force (C0, D0; K;
    C1, D1, C2, D2), written only when the model is not none.
    """
    if zeta_p is None or zeta_w is None:
        table_p, table_w = physics.zeta_potentials(concentration)
        zeta_p = table_p if zeta_p is None else zeta_p
        zeta_w = table_w if zeta_w is None else zeta_w
    values = {
        "hamaker": float(hamaker), "wavelength": float(wavelength), "concentration": float(concentration),
        "valence": float(valence), "T": float(T), "eps_r": float(eps_r), "zeta_particle": float(zeta_p),
        "zeta_wall": float(zeta_w), "cutoff": float(cutoff),
        "force_limit": None if force_limit is None else float(force_limit),
        **{f"hydrophobic_{k}": float(v) for k, v in (hydrophobic_constants or {}).items()},
    }
    chosen = {"van_der_waals": vdw, "double_layer": edl, "hydrophobic": hydrophobic}
    block = models.colloidal_block(chosen, values)
    for family in models.COLLOIDAL.families:
        if family.keyword in block:
            block[family.keyword] = foamfile.Word(block[family.keyword])
    return block


def write_table_case(case_dir: Path | str, colloidal: Mapping[str, Any]) -> Path:
    """A case the utility can run in: system/controlDict and constant/particleProperties.

    Only the `colloidal` block is written; an existing controlDict is kept.
    """
    case = Path(case_dir)
    (case / "system").mkdir(parents=True, exist_ok=True)
    (case / "constant").mkdir(parents=True, exist_ok=True)
    if not (case / "system" / "controlDict").exists():
        foamfile.write_foam_file(
            case / "system" / "controlDict", _CONTROL_DICT, location="system"
        )
    foamfile.write_foam_file(
        case / "constant" / "particleProperties",
        {"colloidal": dict(colloidal)},
        location="constant",
    )
    return case


def _positive(name: str, value: float) -> float:
    v = float(value)
    if not (math.isfinite(v) and v > 0.0):
        raise PycolloidError(f"{name} must be finite and > 0 m, got {value!r}")
    return v


def force_table(
    case_dir: Path | str,
    h: ArrayLike,
    diameter: float,
    diameter2: float | None = None,
    *,
    log_name: str = UTILITY,
) -> ForceTable:
    """Run colloidForceTable in case_dir for separations h [m] and a particle diameter [m].

    Writes system/forceTableDict (h at full precision), runs the utility
    (output in log.<log_name>) and reads its table.  With diameter2 the
    sphere-sphere columns are filled too (vanDerWaals Czarnecki has no
    sphere-sphere form: the utility then fails).  Raises SolverError with
    OpenFOAM's FATAL ERROR text when the utility fails, e.g. for an unknown
    model name (the message lists the valid ones).
    """
    case = Path(case_dir)
    hh = np.atleast_1d(np.asarray(h, dtype=float))
    if hh.ndim != 1 or hh.size == 0 or not np.all(np.isfinite(hh) & (hh > 0.0)):
        raise PycolloidError(
            "h must be a non-empty 1-D list of finite separations > 0 m"
        )
    entries: dict[str, Any] = {"diameter": _positive("diameter", diameter), "h": hh}
    if diameter2 is not None:
        entries["diameter2"] = _positive("diameter2", diameter2)
    if not (case / "system").is_dir():
        raise SolverError(
            f"{case} is not a case folder (no system/); see write_table_case"
        )
    foamfile.write_foam_file(
        case / "system" / "forceTableDict", entries, location="system"
    )
    out = case / OUTPUT
    out.unlink(missing_ok=True)
    run_tool([UTILITY], case, log_name)
    table = read_force_table(out)
    if table.h.shape != hh.shape or not np.array_equal(table.h, hh):
        raise SolverError(f"{out}: the separations read back differ from those written")
    return table


def read_force_table(path: Path | str) -> ForceTable:
    """Read a table written by colloidForceTable (columns named by its last '#' line)."""
    path = Path(path)
    if not path.exists():
        raise SolverError(f"{path} does not exist: did {UTILITY} run?")
    names: list[str] = []
    for line in path.read_text().splitlines():
        if not line.startswith("#"):
            break
        names = line[1:].split()
    expected = [*COLUMNS, *SPHERE_COLUMNS][: len(names)]
    if names not in (list(COLUMNS), [*COLUMNS, *SPHERE_COLUMNS]) or names != expected:
        raise SolverError(
            f"{path}: unexpected columns {names}; expected {' '.join(COLUMNS)} [{' '.join(SPHERE_COLUMNS)}]"
        )
    data = np.loadtxt(path, comments="#", ndmin=2, dtype=float)
    if data.shape[1] != len(names):
        raise SolverError(
            f"{path}: {data.shape[1]} columns of numbers under {len(names)} names"
        )
    return ForceTable(**{name: data[:, i].copy() for i, name in enumerate(names)})
