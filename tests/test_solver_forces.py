"""The compiled solver's DLVO forces against pycolloid.physics.

colloidForceTable evaluates particleProperties' `colloidal` dictionary with
the C++ code the cloud uses; for all 9 VdW x EDL pairs and the 3
concentrations of physics.md, Material properties (zeta potentials from its table, A = 0.91e-20 J,
lambda = 100 nm, T and eps_r defaults) every force, energy and sphere-sphere
force equals the NumPy twin to 1e-12 relative for h = 0.1 nm .. 10 um.
Where a double-layer value underflows (kappa h of hundreds to thousands),
both sides are compared absolutely against TINY instead.  One utility run
per pair and concentration (about 50 ms each).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from pycolloid import forcetable as ft
from pycolloid import models
from pycolloid import physics as p
from pycolloid.errors import PycolloidError, SolverError
from pycolloid.foamenv import run_tool

D = 1e-6  # particle diameter [m]
A = D / 2
D2 = 2e-6  # second sphere of the sphere-sphere columns [m]
H = np.geomspace(
    0.1e-9, 10e-6, 51
)  # 0.1 nm .. 10 um; the last point is the 10 d cutoff
VDW = models.VAN_DER_WAALS.names[1:]  # every model but none (the registry, pycolloid.models)
EDL = models.DOUBLE_LAYER.names[1:]
CONCENTRATIONS = (0.1, 0.01, 0.001)
CASES = [(v, e, c) for v in VDW for e in EDL for c in CONCENTRATIONS]
RTOL = 1e-12
#: |value| [N or J] below which a value counts as underflowed: compared absolutely.
TINY = 1e-300


def assert_matches(cpp: np.ndarray, ref: np.ndarray, what: str) -> float:
    """cpp == ref to RTOL relative, or both below TINY; returns the max relative difference."""
    ref = np.asarray(ref, dtype=float)
    scale = np.maximum(np.abs(cpp), np.abs(ref))
    live = scale >= TINY
    rel = np.zeros_like(scale)
    rel[live] = np.abs(cpp[live] - ref[live]) / scale[live]
    bad = np.flatnonzero((live & (rel > RTOL)) | (~live & (np.abs(cpp - ref) > TINY)))
    assert bad.size == 0, (
        f"{what}: C++ and NumPy differ at h = {H[bad[0]]!r}: {cpp[bad[0]]!r} vs {ref[bad[0]]!r} "
        f"(max relative difference {rel.max():.3g})"
    )
    return float(rel.max())


def _run(
    root: Path, name: str, colloidal: dict, diameter2: float | None
) -> ft.ForceTable:
    case = ft.write_table_case(root / name, colloidal)
    return ft.force_table(case, H, D, diameter2)


@pytest.fixture(scope="module")
def tables(
    solver: Path, tmp_path_factory: pytest.TempPathFactory
) -> dict[tuple[str, str, float], ft.ForceTable]:
    """One utility run per model pair and concentration (sphere-sphere columns except Czarnecki)."""
    root = tmp_path_factory.mktemp("forcetable")
    return {
        (v, e, c): _run(
            root,
            f"{v}-{e}-{c}",
            ft.colloidal_dict(v, e, concentration=c),
            None if v == "Czarnecki" else D2,
        )
        for v, e, c in CASES
    }


@pytest.mark.parametrize(("vdw", "edl", "concentration"), CASES)
def test_solver_forces_equal_numpy(
    tables, vdw: str, edl: str, concentration: float
) -> None:
    t = tables[(vdw, edl, concentration)]
    zp, zw = p.zeta_potentials(concentration)
    edl_args = (A, concentration, zp, zw)
    assert np.array_equal(t.h, H)
    assert_matches(t.F_vdw, p.vdw_force(vdw, H, A), "F_vdw")
    assert_matches(t.F_edl, p.edl_force(edl, H, *edl_args), "F_edl")
    assert_matches(t.V_vdw, p.vdw_energy(vdw, H, A), "V_vdw")
    assert_matches(t.V_edl, p.edl_energy(edl, H, *edl_args), "V_edl")
    assert_matches(
        t.V_total,
        p.colloidal_energy(vdw, edl, H, A, concentration=concentration),
        "V_total",
    )
    # What the cloud applies: default cutoff 10 d, no force limit
    total = p.colloidal_force(vdw, edl, H, A, concentration=concentration)
    assert_matches(t.F_total, total, "F_total")
    assert t.F_total[-1] == 0.0  # h = 10 um = 10 d: outside the cutoff
    # The EDL really underflows within the range: the absolute branch is exercised
    assert t.F_edl[-1] == 0.0


@pytest.mark.parametrize(
    ("vdw", "edl", "concentration"), [c for c in CASES if models.VAN_DER_WAALS.model(c[0]).sphere_sphere]
)
def test_solver_sphere_sphere_forces_equal_numpy(
    tables, vdw: str, edl: str, concentration: float
) -> None:
    t = tables[(vdw, edl, concentration)]
    zp, _ = p.zeta_potentials(concentration)
    assert t.Fss_vdw is not None and t.Fss_edl is not None
    assert_matches(t.Fss_vdw, p.vdw_force_sphere_sphere(vdw, H, A, D2 / 2), "Fss_vdw")
    assert_matches(
        t.Fss_edl,
        p.edl_force_sphere_sphere(edl, H, A, D2 / 2, concentration, zp, zp),
        "Fss_edl",
    )


def test_cutoff_and_force_limit_as_numpy(solver: Path, tmp_path: Path) -> None:
    """A non-default cutoff (2 d) and a force limit that clips near contact, as Algorithm 4."""
    c, limit = 0.01, 1e-10
    t = _run(
        tmp_path,
        "limit",
        ft.colloidal_dict(
            "Gregory", "LSA", concentration=c, cutoff=2, force_limit=limit
        ),
        None,
    )
    ref = p.colloidal_force(
        "Gregory", "LSA", H, A, concentration=c, cutoff=2 * D, force_limit=limit
    )
    assert_matches(t.F_total, ref, "F_total")
    assert np.any(np.abs(t.F_total) == limit)  # clipped somewhere
    assert np.all(t.F_total[H >= 2 * D] == 0.0) and np.any(t.F_vdw[H >= 2 * D] != 0.0)


def test_none_models_give_zero(solver: Path, tmp_path: Path) -> None:
    t = _run(tmp_path, "none", ft.colloidal_dict("none", "none"), D2)
    for column in (
        t.F_vdw,
        t.F_edl,
        t.F_total,
        t.V_vdw,
        t.V_edl,
        t.V_total,
        t.Fss_vdw,
        t.Fss_edl,
    ):
        assert column is not None and np.all(column == 0.0)


@pytest.mark.parametrize(
    ("key", "bad", "valid"),
    [("vanDerWaals", "Hamaker", p.VDW_MODELS), ("doubleLayer", "DLVO", p.EDL_MODELS)],
)
def test_unknown_model_name_is_refused_with_valid_names(
    solver: Path, tmp_path: Path, key: str, bad: str, valid: tuple[str, ...]
) -> None:
    colloidal = ft.colloidal_dict("Gregory", "LSA")
    colloidal[key] = bad
    case = ft.write_table_case(tmp_path / "bad", colloidal)
    (case / "system" / "forceTableDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; "
        "object forceTableDict; }\ndiameter 1e-6;\nh (1e-9);\n"
    )
    proc = run_tool([ft.UTILITY], case, "bad", check=False)
    assert proc.returncode != 0
    assert f"Unknown {key} type {bad}" in proc.stdout
    listing = re.search(rf"Valid {key} types :\s*(\d+)\s*\(([^)]*)\)", proc.stdout)
    assert listing is not None, proc.stdout
    assert sorted(listing.group(2).split()) == sorted(valid)
    assert int(listing.group(1)) == len(valid)
    with pytest.raises(SolverError, match=f"Valid {key} types"):
        ft.force_table(case, [1e-9], D)


def test_czarnecki_has_no_sphere_sphere_form(solver: Path, tmp_path: Path) -> None:
    """As physics.vdw_force_sphere_sphere, which raises for Czarnecki (physics.md, Sphere-sphere forces)."""
    case = ft.write_table_case(tmp_path / "cz", ft.colloidal_dict("Czarnecki", "LSA"))
    with pytest.raises(SolverError, match="sphere-half-space"):
        ft.force_table(case, H, D, D2)
    with pytest.raises(PycolloidError):
        p.vdw_force_sphere_sphere("Czarnecki", H, A, D2 / 2)


def test_max_relative_difference_is_reported(tables) -> None:
    """Summary over every column of every table (printed with pytest -s)."""
    worst = 0.0
    for (v, e, c), t in tables.items():
        zp, zw = p.zeta_potentials(c)
        worst = max(
            worst,
            assert_matches(t.F_vdw, p.vdw_force(v, H, A), "F_vdw"),
            assert_matches(t.F_edl, p.edl_force(e, H, A, c, zp, zw), "F_edl"),
            assert_matches(
                t.F_total, p.colloidal_force(v, e, H, A, concentration=c), "F_total"
            ),
            assert_matches(t.V_vdw, p.vdw_energy(v, H, A), "V_vdw"),
            assert_matches(t.V_edl, p.edl_energy(e, H, A, c, zp, zw), "V_edl"),
        )
    print(f"max relative difference C++ vs NumPy: {worst:.3g}")
    assert math.isfinite(worst) and worst <= RTOL
