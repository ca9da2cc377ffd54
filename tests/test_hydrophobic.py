"""Hydrophobic force models (physics.md, Hydrophobic force): the third force family of colloidalForces.

colloidForceTable tabulates the solver's hydrophobic force and energy
(F_hyd, V_hyd, Fss_hyd) beside the DLVO ones; for the three models alone
and on top of Gregory + LSA they equal pycolloid.physics.hydrophobic_force
and hydrophobic_energy to 1e-12 relative for h = 0.1 nm .. 10 um (values
below TINY compared absolutely), and F_total is their sum as the cloud
applies it.  A settling sphere then rests where F_vdw + F_edl + F_hyd
balances its weight.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy.optimize import brentq

from pycolloid import foamfile
from pycolloid import forcetable as ft
from pycolloid import physics as p
from pycolloid.casegen import write_case
from pycolloid.errors import SceneError, SolverError
from pycolloid.foamenv import run_tool
from pycolloid.results import load_case
from pycolloid.scene import Scene

pytestmark = pytest.mark.solver

D, D2 = 1e-6, 2e-6
A = D / 2
H = np.geomspace(0.1e-9, 10e-6, 51)
RTOL, TINY = 1e-12, 1e-300
#: Constants of the SFA literature (physics.hydrophobic_force docstring)
MODELS: dict[str, dict[str, float]] = {
    "exponential": {"C0": -0.14, "D0": 1.0e-9},
    "powerLaw": {"K": 1e-19},
    "doubleExponential": {"C1": -0.1, "D1": 1.5e-9, "C2": -0.01, "D2": 12e-9},
}


def assert_matches(cpp: np.ndarray, ref: Any, what: str) -> None:
    ref = np.asarray(ref, dtype=float)
    scale = np.maximum(np.abs(cpp), np.abs(ref))
    live = scale >= TINY
    rel = np.zeros_like(scale)
    rel[live] = np.abs(cpp[live] - ref[live]) / scale[live]
    bad = np.flatnonzero((live & (rel > RTOL)) | (~live & (np.abs(cpp - ref) > TINY)))
    assert bad.size == 0, f"{what}: {cpp[bad[0]]!r} vs {ref[bad[0]]!r} at h = {H[bad[0]]!r}"


@pytest.mark.parametrize("dlvo", [("none", "none"), ("Gregory", "LSA")], ids=["alone", "with-DLVO"])
@pytest.mark.parametrize("model", list(MODELS))
def test_solver_hydrophobic_force_equals_numpy(solver: Path, tmp_path: Path, model: str, dlvo: tuple[str, str]) -> None:
    vdw, edl = dlvo
    constants = MODELS[model]
    block = ft.colloidal_dict(vdw, edl, hydrophobic=model, hydrophobic_constants=constants, force_limit=1e-8)
    t = ft.force_table(ft.write_table_case(tmp_path / "table", block), H, D, D2)
    f_hyd = p.hydrophobic_force(model, H, A, **constants)
    assert_matches(t.F_hyd, f_hyd, "F_hyd")
    assert_matches(t.V_hyd, p.hydrophobic_energy(model, H, A, **constants), "V_hyd")
    assert t.Fss_hyd is not None
    assert_matches(t.Fss_hyd, p.hydrophobic_force(model, H, p.reduced_radius(A, D2 / 2), **constants), "Fss_hyd")
    dlvo_force = p.colloidal_force(vdw, edl, H, A, cutoff=np.inf)
    total = np.where(H < 10 * D, np.clip(dlvo_force + f_hyd, -1e-8, 1e-8), 0.0)
    assert_matches(t.F_total, total, "F_total")
    assert_matches(t.V_total, p.colloidal_energy(vdw, edl, H, A) + p.hydrophobic_energy(model, H, A, **constants),
                   "V_total")
    assert np.any(np.abs(t.F_total) == 1e-8)  # the clip is exercised


def test_no_hydrophobic_model_gives_zero(solver: Path, tmp_path: Path) -> None:
    t = ft.force_table(ft.write_table_case(tmp_path / "table", ft.colloidal_dict("Gregory", "LSA")), H, D)
    assert np.all(t.F_hyd == 0.0) and np.all(t.V_hyd == 0.0)
    assert_matches(t.F_total, p.colloidal_force("Gregory", "LSA", H, A), "F_total")


@pytest.mark.parametrize(
    ("change", "expected"),
    [({"hydrophobic": "exponentiel"}, ["hydrophobic", "exponential", "powerLaw", "doubleExponential"]),
     ({"hydrophobic": "exponential", "C0": -0.1}, ["D0"]),
     ({"hydrophobic": "exponential", "C0": -0.1, "D0": -1e-9}, ["D0", "> 0"])],
    ids=["unknown-model", "missing-constant", "negative-decay-length"],
)
def test_bad_hydrophobic_input_is_refused(solver: Path, tmp_path: Path, change: dict[str, Any],
                                          expected: list[str]) -> None:
    block = ft.colloidal_dict("none", "none")
    block.update({k: v if isinstance(v, float) else foamfile.Word(v) for k, v in change.items()})
    with pytest.raises(SolverError) as error:
        ft.force_table(ft.write_table_case(tmp_path / "table", block), H, D)
    assert all(word in str(error.value) for word in expected), str(error.value)


def test_scene_keys_are_validated() -> None:
    base: dict[str, Any] = {
        "geometry": {"kind": "box", "lengths": [1e-3] * 3}, "mesh": {"cells": [1, 1, 1]},
        "fluid": {"nu": 1e-6, "rho": 1000.0}, "particles": {"rho_p": 1050.0},
        "physics": {"hydrophobic": "powerLaw"}, "run": {"dt": 1e-3, "end_time": 1e-2},
    }
    with pytest.raises(SceneError, match="colloidal.hydrophobic_K: required key is missing"):
        Scene.from_dict(base)
    with pytest.raises(SceneError, match='physics.hydrophobic = "powerlaw".*did you mean "powerLaw"'):
        Scene.from_dict({**base, "physics": {"hydrophobic": "powerlaw"}})
    scene = Scene.from_dict({**base, "colloidal": {"hydrophobic_K": 1e-19}})
    assert scene.physics.colloidal_on and scene.colloidal.hydrophobic == {"K": 1e-19}


def test_a_settling_sphere_rests_where_the_hydrophobic_force_moves_it(solver: Path, tmp_path: Path) -> None:
    """0.01 M, Gregory + LSA plus a long-range exponential attraction (C0 = -3e-5 N/m, D0 = 10 nm):
    the sphere rests 28 % closer than with DLVO alone, at the outermost stable root of
    F_vdw + F_edl + F_hyd = weight, to 1e-4."""
    constants = {"C0": -3e-5, "D0": 10e-9}
    zp, zw = p.zeta_potentials(0.01)
    side = 20e-6
    scene = {
        "geometry": {"kind": "box", "lengths": [side] * 3}, "mesh": {"cells": [5, 5, 5]},
        "fluid": {"nu": 0.9e-6, "rho": 1000.0, "gravity": [0.0, 0.0, -9.81]},
        "particles": {"rho_p": 1050.0, "list": [{"position": [side / 2, side / 2, A + 40e-9], "diameter": D}]},
        "walls": {"e": 0.0, "mu": 1.0},
        "physics": {"van_der_waals": "Gregory", "double_layer": "LSA", "hydrophobic": "exponential",
                    "adsorption": True},
        "colloidal": {"hamaker": 0.91e-20, "concentration": 0.01, "zeta_particle": zp, "zeta_wall": zw,
                      "hydrophobic_C0": constants["C0"], "hydrophobic_D0": constants["D0"]},
        "run": {"dt": 1e-3, "end_time": 2.0, "write_control": "runTime", "write_interval": 1.0},
    }
    case = tmp_path / "rest"
    write_case(Scene.from_dict(scene), case)
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    last = load_case(case)[-1]
    weight = p.particle_weight(A, 1050.0, 1000.0, 9.81)

    def excess(h: float) -> float:
        return float(p.colloidal_force("Gregory", "LSA", h, A, cutoff=np.inf)
                     + p.hydrophobic_force("exponential", h, A, **constants)) - weight

    grid = np.geomspace(1e-10, 1e-6, 4001)
    values = np.array([excess(h) for h in grid])
    falling = np.flatnonzero((values[:-1] > 0) & (values[1:] <= 0))
    h_rest = brentq(excess, grid[falling[-1]], grid[falling[-1] + 1], xtol=1e-22, rtol=1e-15)
    h_dlvo = p.resting_separation("Gregory", "LSA", A, concentration=0.01)
    assert h_dlvo is not None and h_rest < 0.8 * h_dlvo  # the attraction really moves the resting point
    assert not last.adsorbed[0] and last.h[0] == pytest.approx(h_rest, rel=1e-4)
