"""pycolloid advise: numbers against direct formulas, the recommended cutoff."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import physics
from pycolloid.advise import NEGLIGIBLE_FRACTION, advise, colloidal_force_magnitude
from pycolloid.scene import Scene

#: The CLI of this checkout (not whatever `pycolloid` is first on PATH)
PYCOLLOID = [sys.executable, "-m", "pycolloid.cli"]


def capture_scene(concentration: float = 0.01) -> dict[str, Any]:
    zp, zw = physics.zeta_potentials(concentration)
    return {
        "geometry": {"kind": "box", "lengths": [2e-5, 2e-5, 2e-5]},
        "mesh": {"cells": [2, 2, 2]},
        "fluid": {"nu": 0.9e-6, "rho": 1000.0, "gravity": [0.0, 0.0, -9.81]},
        "particles": {"rho_p": 1050.0, "list": [{"position": [1e-5, 1e-5, 1e-6], "diameter": 1e-6}]},
        "physics": {"van_der_waals": "Gregory", "double_layer": "LSA"},
        "colloidal": {"hamaker": 0.91e-20, "concentration": concentration, "zeta_particle": zp, "zeta_wall": zw},
        "run": {"dt": 1e-4, "end_time": 1e-2},
    }


def test_numbers_match_direct_formulas() -> None:
    result = advise(Scene.from_dict(capture_scene()))
    d, mu = 1e-6, 0.9e-6 * 1000.0
    u_t = d**2 * 9.81 * (1050.0 / 1000.0 - 1) / (18 * 0.9e-6)  # Eq. 6.4
    D = 1.380649e-23 * 298.15 / (3 * math.pi * mu * d)
    assert result.numbers["Stokes settling velocity [m/s]"] == pytest.approx(u_t, rel=1e-12)
    assert result.numbers["Peclet (settling) u_t a / D"] == pytest.approx(u_t * d / 2 / D, rel=1e-12)
    assert result.numbers["kappa a"] == pytest.approx(d / 2 / 3.0424e-9, rel=1e-3)
    assert result.numbers["relaxation time tau_p [s]"] == pytest.approx(1050.0 * d**2 / (18 * mu), rel=1e-12)


@pytest.mark.parametrize("concentration", [0.01, 0.001])
def test_recommended_cutoff_is_where_force_becomes_negligible(concentration: float) -> None:
    scene = Scene.from_dict(capture_scene(concentration))
    result = advise(scene)
    assert result.recommended_cutoff_diameters is not None
    h_cut = result.recommended_cutoff_diameters * 1e-6
    weight = abs(physics.particle_weight(0.5e-6, 1050.0, 1000.0, 9.81))
    reference = 2 * weight  # Stokes drag at the settling slip equals the net weight
    beyond = np.geomspace(h_cut, 20e-6, 200)
    assert np.all(colloidal_force_magnitude(scene, beyond, 0.5e-6) < NEGLIGIBLE_FRACTION * reference * (1 + 1e-9))
    inside = colloidal_force_magnitude(scene, np.array([0.99 * h_cut]), 0.5e-6)[0]
    assert inside >= NEGLIGIBLE_FRACTION * reference * 0.9
    # Longer-ranged double layer at lower ionic strength needs a longer cutoff
    assert result.recommended_cutoff_diameters > 0.01


def test_cli_advise_prints_numbers(tmp_path: Path) -> None:
    import tomllib  # noqa: F401  (scene files are TOML)

    scene = tmp_path / "scene.toml"
    scene.write_text(
        '[geometry]\nkind = "box"\nlengths = [2e-5, 2e-5, 2e-5]\n[mesh]\ncells = [2, 2, 2]\n'
        "[fluid]\nnu = 0.9e-6\nrho = 1000.0\n"
        '[particles]\nrho_p = 1050.0\nlist = [{position = [1e-5, 1e-5, 1e-6], diameter = 1e-6}]\n'
        '[physics]\nvan_der_waals = "Gregory"\n[colloidal]\nhamaker = 0.91e-20\n'
        "[run]\ndt = 1e-4\nend_time = 1e-2\n"
    )
    out = subprocess.run([*PYCOLLOID, "advise", str(scene)], capture_output=True, text=True, check=True).stdout
    assert "Peclet" in out and "cutoff =" in out


def test_cli_advise_bad_scene_is_a_clear_error(tmp_path: Path) -> None:
    missing = tmp_path / "nope.toml"
    proc = subprocess.run([*PYCOLLOID, "advise", str(missing)], capture_output=True, text=True)
    assert proc.returncode == 1 and "Traceback" not in proc.stderr and "nope.toml" in proc.stderr


def _attachment_scene(concentration: float, **physics_keys: Any) -> Scene:
    import tomllib

    data = tomllib.loads((Path(__file__).parents[1] / "cases" / "attachment" / "scene.toml").read_text())
    data["colloidal"]["concentration"] = concentration
    data["physics"].update(physics_keys)
    return Scene.from_dict(data)


def test_splitting_is_advised_only_where_the_barrier_makes_it_pay() -> None:
    from pycolloid.advise import SPLITTING_BARRIER_KT, SPLITTING_GAIN, splitting_advice
    from pycolloid.physics.deposition import barrier_table
    from pycolloid.splitting import barrier_levels

    # 0.03 M: an 8.0 kT barrier, above the threshold: the advice carries barrier_levels' keys
    scene = _attachment_scene(0.03)
    (row,) = barrier_table(scene, [0.03])
    assert row.barrier_kT is not None and row.barrier_kT >= SPLITTING_BARRIER_KT
    (line,) = splitting_advice(scene)
    levels = barrier_levels(scene, SPLITTING_GAIN)
    assert levels is not None and levels.gain == 256
    assert f"splitting_outer = {levels.outer:.4g}" in line and f"splitting_levels = {levels.count}" in line
    # 0.032 M (6.4 kT, where splitting was less efficient than none) and 0.1 M (no barrier): no advice
    assert splitting_advice(_attachment_scene(0.032)) == [] and splitting_advice(_attachment_scene(0.1)) == []
    # ... and with splitting switched on there, the advice is to switch it off
    (off,) = splitting_advice(_attachment_scene(0.032, **barrier_levels(scene, SPLITTING_GAIN).physics_keys()))
    assert "splitting = false" in off
    # What splitting cannot run with is named
    (clash,) = splitting_advice(_attachment_scene(0.03, collision="hardSphere"))
    assert "collision" in clash
    # It is part of pycolloid advise
    assert line in advise(scene).recommendations
