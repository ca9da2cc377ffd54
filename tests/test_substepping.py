"""Near-wall sub-stepping and the implicit colloidal force.

The shipped capture scenes (physics.md, Verification: colloidal capture) settle a 1 um latex sphere onto a
wall under gravity; it must come to rest at the separation of physics.md, Equilibrium separation
(`physics.resting_separation`).  With the thesis's explicit force a large dt
is unstable at 0.01 M (the force stiffness |dF/dh| dt/(3 pi mu d) is about
10 at dt = 1e-3 s) and the particle falls through the barrier; with
sub-stepping (the default) dt = 1e-3 s reaches the resting separation to
round-off, at a fraction of the cost of the small dt the explicit force
needs.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path
from typing import Any

import pytest

from pycolloid import physics
from pycolloid.casegen import write_case
from pycolloid.foamenv import run_tool
from pycolloid.results import load_case
from pycolloid.scene import Scene

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.solver


def capture_scene(name: str, dt: float, end_time: float, sub_stepping: bool, gap: float | None = None) -> dict[str, Any]:
    """A shipped capture scene with dt, end time, the switch and (optionally) the initial gap [m] changed."""
    data = tomllib.loads((ROOT / "cases" / name / "scene.toml").read_text())
    data["run"].update(dt=dt, end_time=end_time, write_interval=end_time)
    data["physics"]["sub_stepping"] = sub_stepping
    if gap is not None:
        particle = data["particles"]["list"][0]
        particle["position"][2] = particle["diameter"] / 2 + gap
    return data


def run(data: dict[str, Any], case: Path) -> tuple[float, float, bool]:
    """(final h [m], solver CPU time [s], adsorbed) of a one-particle run."""
    write_case(Scene.from_dict(data), case)
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    cpu = float(re.findall(r"ExecutionTime = (\S+) s", (case / "log.colloidalFoam").read_text())[-1])
    last = load_case(case)[-1]
    assert len(last) == 1
    return float(last.h[0]), cpu, bool(last.adsorbed[0])


def resting(data: dict[str, Any]) -> float:
    c, ph = data["colloidal"], data["physics"]
    h = physics.resting_separation(
        ph["van_der_waals"], ph["double_layer"], data["particles"]["list"][0]["diameter"] / 2,
        rho_p=data["particles"]["rho_p"], rho=data["fluid"]["rho"], g=-data["fluid"]["gravity"][2],
        hamaker=c["hamaker"], wavelength=c["wavelength"], concentration=c["concentration"],
        zeta_p=c["zeta_particle"], zeta_w=c["zeta_wall"],
    )
    assert h is not None
    return h


@pytest.mark.parametrize(
    "name",
    ["capture_Gregory_LSA_10mM", "capture_Czarnecki_constantCharge_10mM",
     "capture_SchenkelKitchener_constantPotential_1mM", "capture_Gregory_LSA_1mM"],
)
def test_capture_at_dt_1e_3_reaches_the_resting_separation(solver: Path, tmp_path: Path, name: str) -> None:
    """From 0.5 um: relative error below 1e-4 (the sub-stepping target is < 1e-3) at dt = 1e-3 s."""
    data = capture_scene(name, 1e-3, 8.0, True)
    h, _, adsorbed = run(data, tmp_path / "case")
    assert not adsorbed
    assert abs(h - resting(data)) / resting(data) < 1e-4


def test_without_sub_stepping_a_large_dt_falls_through_the_barrier(solver: Path, tmp_path: Path) -> None:
    """The switch: the thesis's explicit force at dt = 1e-3 s, 0.01 M is unstable at the resting point."""
    data = capture_scene("capture_Gregory_LSA_10mM", 1e-3, 8.0, False)
    h, _, adsorbed = run(data, tmp_path / "case")
    assert adsorbed and h < 1e-9


def test_sub_stepped_large_dt_is_ten_times_cheaper_at_equal_accuracy(solver: Path, tmp_path: Path) -> None:
    """Released 25 nm from the wall, 2 s: explicit dt = 4e-5 s (the stability limit, cases/generate.py)
    against sub-stepped dt = 1e-3 s; both reach 1e-4, the sub-stepped run for < 1/10 of the CPU time."""
    plain = capture_scene("capture_Gregory_LSA_10mM", 4e-5, 2.0, False, gap=25e-9)
    fast = capture_scene("capture_Gregory_LSA_10mM", 1e-3, 2.0, True, gap=25e-9)
    h_ref = resting(plain)
    h_plain, cpu_plain, _ = run(plain, tmp_path / "plain")
    h_fast, cpu_fast, _ = run(fast, tmp_path / "fast")
    assert abs(h_plain - h_ref) / h_ref < 1e-4 and abs(h_fast - h_ref) / h_ref < 1e-4
    assert cpu_fast * 10 <= cpu_plain, f"CPU {cpu_fast} s sub-stepped vs {cpu_plain} s explicit"


def well_scene(n: int, speed: float, steps: int = 1) -> dict[str, Any]:
    """The attachment scene at 0.03 M (an 8 kT barrier at 1.74 nm, a -4.3 kT well at 7 nm), no injection,
    `n` particles in the secondary minimum of the bottom wall (h = 6 nm) moving towards it at `speed`."""
    data = tomllib.loads((ROOT / "cases" / "attachment" / "scene.toml").read_text())
    data.pop("injection")
    data["colloidal"]["concentration"] = 0.03
    data["run"].update(end_time=steps * data["run"]["dt"], write_interval=steps * data["run"]["dt"])
    d = data["particles"].get("diameter", 5e-7)
    data["particles"]["list"] = [
        {"position": [0.002 + 1e-5 * i, d / 2 + 6e-9, 0.001], "diameter": d, "velocity": [0.0, -speed, 0.0]}
        for i in range(n)]
    return data


def test_a_thermal_velocity_does_not_carry_a_particle_across_the_barrier(solver: Path, tmp_path: Path) -> None:
    """physics.md, Sub-stepping: a short kick can leave a particle at its thermal speed sqrt(kT/m) = 7.7 mm/s.
    Followed for the sub-step floor dt/1000 = 1 us it would travel 7 nm, from the well across the 8 kT barrier
    in one sub-step; the drag relaxes it within ~16 ns, so the drift bound holds down to that time.  Of 40
    particles leaving the well at 7 mm/s, none may be adsorbed within one 1 ms step (crossing the barrier
    takes e^8 attempts), and all stay near the well (the barrier's outer side, h > 1.74 nm)."""
    data = well_scene(40, 7e-3)
    case = tmp_path / "case"
    write_case(Scene.from_dict(data), case)
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    last = load_case(case)[-1]
    assert len(last) == 40
    assert int(last.adsorbed.sum()) == 0
    assert float(last.h.min()) > 1.74e-9
