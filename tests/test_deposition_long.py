"""The accelerations of the long deposition scene: steady flow frozen, supply layer, bad input.

Real solver runs on small channels (a few seconds each).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile
from pycolloid.casegen import write_case
from pycolloid.errors import PycolloidError, SceneError
from pycolloid.foamenv import run_tool
from pycolloid.results import load_case, solver_cpu_time, solver_cpu_times
from pycolloid.scene import Scene
from pycolloid.supply import leak_share, poiseuille_flux_below, supply_layer
from pycolloid.verify import deposition_long

CLOUD = "colloidCloud"
GAP, LENGTH, WIDTH, SPEED = 0.3e-3, 2e-3, 0.1e-3, 0.02


def channel(**overrides: Any) -> dict[str, Any]:
    scene: dict[str, Any] = {
        "geometry": {"kind": "channel", "lengths": [LENGTH, GAP, WIDTH]},
        "mesh": {"cells": [20, 12, 2]},
        "fluid": {"nu": 9e-7, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0], "inlet_velocity": SPEED},
        "particles": {"rho_p": 1050.0},
        "run": {"dt": 1e-3, "end_time": 0.1, "write_control": "runTime", "write_interval": 0.1},
    }
    for section, values in overrides.items():
        scene.setdefault(section, {}).update(values)
    return scene


def run(scene: dict[str, Any], case: Path, props_extra: str = "") -> str:
    write_case(Scene.from_dict(scene), case)
    if props_extra:
        path = case / "constant" / "particleProperties"
        path.write_text(path.read_text() + "\n" + props_extra + "\n")
    run_tool(["blockMesh"], case, "blockMesh")
    return run_tool(["colloidalFoam"], case, "colloidalFoam").stdout


@pytest.mark.solver
def test_fluid_is_frozen_once_steady(solver: Path, tmp_path: Path) -> None:
    """A plug inflow develops, is found steady, frozen; the frozen flow is the developed one."""
    log = run(channel(), tmp_path / "c")
    assert "Fluid solved until steady, then frozen (solveFluid auto)" in log
    found = re.search(r"Fluid steady at t = (\S+) \(step (\d+)\)", log)
    assert found, log[-2000:]
    step = int(found.group(2))
    assert 5 < step < 100  # the diffusion time G^2/nu = 0.1 s: steady to 1e-7 well within it
    # Solved exactly up to the freeze, never after
    assert log.count("Solving for Ux") == step
    _, fields = foamfile.read_foam_file(tmp_path / "c" / "0.1" / "U")
    U = np.asarray(fields["internalField"].values, dtype=float)
    # Outlet column (last of 20 along x): developed Poiseuille, centre speed 1.5 U within the discretisation (~3 %)
    centre = U.reshape(2, 12, 20, 3)[:, 5:7, -1, 0].mean()
    assert centre == pytest.approx(1.5 * SPEED * 0.98, rel=0.03)


@pytest.mark.solver
def test_supply_layer_injects_the_layer_at_its_share_of_the_rate(solver: Path, tmp_path: Path) -> None:
    """Only surfaces within b of a wall are injected, at rate * the layer's flux share, flux-weighted."""
    a, b, rate, end = 0.25e-6, 15e-6, 6e5, 0.05
    lo, hi = a + 0.1e-6, GAP - a - 0.1e-6
    scene = channel(
        fluid={"profile": "poiseuille", "frozen": True},
        injection={"model": "poisson", "start": 0.0, "end": end, "box_min": [1e-4, lo, 0.0],
                   "box_max": [1e-4, hi, WIDTH], "rate": rate, "diameter_mean": 2 * a, "flux_weighted": True,
                   "supply_layer": b},
        run={"end_time": end, "write_interval": end})
    parsed = Scene.from_dict(scene)
    assert parsed.injection is not None and parsed.injection.supply_layer == b
    expected_fraction = supply_layer(gap=GAP, length=LENGTH - 1e-4, mean_velocity=SPEED, diameter=2 * a, nu=9e-7,
                                     rho=1000.0, T=298.15, box_y=(lo, hi), thickness=b).fraction
    assert parsed.injection.supply_fraction == pytest.approx(expected_fraction, rel=1e-12)
    log = run(scene, tmp_path / "s")
    assert "Injection: supply layer" in log
    injected = int(re.findall(r"injected (\d+)", log)[-1])
    mean = rate * expected_fraction * end
    assert abs(injected - mean) < 4 * math.sqrt(mean)  # Poisson
    y = foamfile.read_positions(tmp_path / "s" / f"{end:g}" / "lagrangian" / CLOUD / "positions").points[:, 1]
    gap_to_wall = np.minimum(y, GAP - y) - a
    assert len(y) > 300 and gap_to_wall.max() <= b * (1 + 1e-9)
    # Flux-weighted: the mean height above contact of u(y)-distributed centres in [a, a + b]
    s = np.linspace(a, a + b, 2001)
    u = s * (GAP - s)
    expect = float(np.sum((s - a) * u) / np.sum(u))
    assert gap_to_wall.mean() == pytest.approx(expect, abs=4 * gap_to_wall.std() / math.sqrt(len(y)))


def test_leak_share_falls_with_the_layer() -> None:
    """The capture probability of Leveque's problem: the whole inflow deposits nothing beyond it."""
    assert leak_share(0.0) == pytest.approx(1.0)
    assert leak_share(2.0) == pytest.approx(2.35e-5, rel=0.02)
    assert poiseuille_flux_below(GAP, GAP) == 1.0 and poiseuille_flux_below(GAP / 2, GAP) == 0.5


@pytest.mark.parametrize(("section", "values", "needle"), [
    ("injection", {"supply_layer": -1e-6}, 'must be "auto" or a thickness > 0'),
    ("injection", {"supply_layer": "thin"}, 'must be "auto" or a thickness > 0'),
    ("injection", {"supply_layer": 2e-4}, "not below half the gap"),
    ("injection", {"supply_layer": 1e-7}, "deposition from beyond the layer would be"),
    ("injection", {"supply_layer": "auto", "flux_weighted": False}, "needs flux_weighted = true"),
    ("fluid", {"frozen": True, "steady_dt": 1e-3}, "a frozen flow is never solved"),
    ("fluid", {"solve_every_step": True, "frozen": True}, "a flow solved at every step is never frozen"),
    ("fluid", {"solve_every_step": True, "steady_dt": 1e-3}, "a flow solved at every step is never frozen"),
    ("fluid", {"solve_every_step": "yes"}, "solve_every_step"),
    ("physics", {"brownian_bridge": True}, "brownian = true and adsorption = true"),
])
def test_bad_input_is_refused(section: str, values: dict[str, Any], needle: str, tmp_path: Path) -> None:
    scene = channel(injection={"model": "poisson", "start": 0.0, "end": 0.1, "box_min": [1e-4, 3.5e-7, 0.0],
                               "box_max": [1e-4, GAP - 3.5e-7, WIDTH], "rate": 1e4, "diameter_mean": 5e-7,
                               "flux_weighted": True})
    scene.setdefault(section, {}).update(values)
    path = tmp_path / "scene.toml"
    with pytest.raises(SceneError) as err:
        Scene.from_dict(scene, source=str(path))
    text = str(err.value)
    key = f"{section}.{next(iter(values)) if section != 'injection' else 'supply_layer'}"
    assert needle in text and str(path) in text and "accepted:" in text
    assert key in text or section == "fluid"


@pytest.mark.solver
@pytest.mark.parametrize(("extra", "needle"), [
    ("supplyFraction 1.5;", "injection supplyFraction 1.5"),
    ("supplyFraction 0.5; supplyLayer 0;", "injection supplyLayer 0"),
])
def test_solver_refuses_bad_supply_layer(solver: Path, tmp_path: Path, extra: str, needle: str) -> None:
    scene = channel(fluid={"profile": "poiseuille", "frozen": True},
                    injection={"model": "poisson", "start": 0.0, "end": 0.1, "box_min": [1e-4, 3.5e-7, 0.0],
                               "box_max": [1e-4, GAP - 3.5e-7, WIDTH], "rate": 1e4, "diameter_mean": 5e-7,
                               "flux_weighted": True, "supply_layer": 1e-5})
    case = tmp_path / "bad"
    write_case(Scene.from_dict(scene), case)
    props = case / "constant" / "particleProperties"
    text = re.sub(r"supplyFraction[^\n]*\n", "", props.read_text())
    text = re.sub(r"supplyLayer[^\n]*\n", "", text)
    props.write_text(text.replace("fluxWeighted    true;", "fluxWeighted    true;\n    " + extra))
    run_tool(["blockMesh"], case, "blockMesh")
    with pytest.raises(Exception) as err:
        run_tool(["colloidalFoam"], case, "colloidalFoam")
    assert needle in str(err.value) and "particleProperties" in str(err.value)


def brownian_sink(dt: float, bridge: bool) -> dict[str, Any]:
    """2025 spheres (d = 0.5 um) 0.5 um above an attracting, absorbing wall (0.1 M: no barrier), fluid at rest."""
    a, side, height, n = 0.25e-6, 2e-4, 5e-5, 45
    grid = (np.arange(n) + 0.5) * side / n
    positions = [[float(x), float(y), a + 0.5e-6] for x in grid for y in grid]
    return {
        "geometry": {"kind": "box", "lengths": [side, side, height],
                     "patches": {"xmin": "cyclic", "xmax": "cyclic", "ymin": "cyclic", "ymax": "cyclic"}},
        "mesh": {"cells": [4, 4, 10]},
        "fluid": {"nu": 9e-7, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": 1050.0, "positions": np.array(positions), "diameters": 2 * a},
        "walls": {"e": 0.0, "mu": 1.0},
        "physics": {"van_der_waals": "Gregory", "double_layer": "LSA", "adsorption": True, "H0": 0.002,
                    "brownian": True, "wall_hydrodynamics": "Brenner", "brownian_bridge": bridge,
                    "sub_step_scale": "force"},
        "colloidal": {"hamaker": 9.1e-21, "wavelength": 1e-7, "concentration": 0.1, "zeta_particle": -0.014,
                      "zeta_wall": -0.018, "cutoff": 10.0, "force_limit": 1e-9},
        "run": {"dt": dt, "end_time": 1.0, "write_control": "runTime", "write_interval": 1.0},
    }


def adsorbed_share(case: Path, log: str) -> tuple[float, int]:
    captured = int(re.findall(r"adsorbed (\d+)", log)[-1])
    total = int(re.findall(r"particles (\d+)", log)[-1])
    return captured / total, total


@pytest.mark.solver
def test_large_step_deposition_matches_a_small_step_reference(solver: Path, tmp_path: Path) -> None:
    """dt = 20 ms (the long scene's) with the near-wall sub-steps and the bridge test captures what dt = 1 ms does."""
    shares = {}
    for name, dt, bridge in (("reference", 1e-3, True), ("large", 2e-2, True), ("large_no_bridge", 2e-2, False)):
        log = run(brownian_sink(dt, bridge), tmp_path / name)
        shares[name], n = adsorbed_share(tmp_path / name, log)
    ref, large = shares["reference"], shares["large"]
    sigma = math.sqrt(ref * (1 - ref) / n + large * (1 - large) / n)  # independent binomial counts
    print(f"adsorbed shares {shares}, combined sigma {sigma:.3g}")
    assert 0.1 < ref < 0.9
    assert abs(large - ref) < 3 * sigma
    assert abs(shares["large_no_bridge"] - ref) < 5 * sigma


def test_advise_reports_the_accelerations() -> None:
    from pycolloid.advise import advise

    lines = advise(Scene.from_toml(Path(__file__).parents[1] / "cases" / "deposition_long" / "scene.toml")).text()
    assert "fluid solved until steady at steady_dt = 0.001 s, then frozen" in lines
    assert "supply layer: surfaces within 1.09e-05 m of a wall, 0.008133 of the inflow (488 of 6e+04" in lines
    assert "deposition from beyond it 0.0001" in lines and "Brownian-bridge capture test on" in lines


@pytest.mark.solver
def test_a_flow_solved_every_step_is_never_frozen(solver: Path, tmp_path: Path) -> None:
    """fluid.solve_every_step: the reference set-up solves the developed flow at each of its 100 steps."""
    log = run(channel(fluid={"solve_every_step": True}), tmp_path / "c")
    assert "frozen" not in log.split("Starting time loop")[-1].lower()
    assert log.count("Solving for Ux") == 100


def test_cost_per_second_reads_the_second_half_of_the_log(tmp_path: Path) -> None:
    """CPU seconds per simulated second from the solver's step lines, over the second half of the run."""
    steps = "".join(f"Time = {t:g}\n\nCloud: particles 1\nExecutionTime = {cpu:g} s  ClockTime = 1 s\n\n"
                    for t, cpu in [(1, 0.5), (2, 1.0), (3, 4.0), (4, 7.0)])
    (tmp_path / "log.colloidalFoam").write_text("Starting time loop\n\n" + steps)
    t, cpu = solver_cpu_times(tmp_path)
    assert list(t) == [1, 2, 3, 4] and list(cpu) == [0.5, 1.0, 4.0, 7.0]
    assert deposition_long.cost_per_second(tmp_path) == pytest.approx(3.0)  # from t = 2 s (half of 4 s) on


def test_a_resumed_case_sums_the_cpu_time_of_its_runs(tmp_path: Path) -> None:
    """A resumed case's log holds each run, each counting ExecutionTime from 0: the CPU time carries on."""
    def run_log(steps: list[tuple[float, float]]) -> str:
        return "Starting time loop\n\n" + "".join(
            f"Time = {t:g}\n\nCloud: particles 1\nExecutionTime = {cpu:g} s  ClockTime = 1 s\n\n" for t, cpu in steps)
    (tmp_path / "log.colloidalFoam").write_text(run_log([(1, 2.0), (2, 4.0)]) + run_log([(2.5, 0.5), (3, 1.5)])
                                                + run_log([(3.5, 0.25)]))
    t, cpu = solver_cpu_times(tmp_path)
    assert list(t) == [1, 2, 2.5, 3, 3.5] and list(cpu) == [2.0, 4.0, 4.5, 5.5, 5.75]
    assert solver_cpu_time(tmp_path) == 5.75


def test_the_window_starts_after_the_leveque_transit() -> None:
    """3.5 L/(gamma delta(L)) for the shipped scene: L = 8.95 mm, gamma = 400 1/s, delta(L) = 5.8 um: 13.5 s."""
    scene = Scene.from_dict(deposition_long.run_scene("accelerated", True))
    assert deposition_long.transient(scene) == pytest.approx(13.5, rel=0.02)
    st = deposition_long.stretch(scene)
    assert st.x_lo == pytest.approx(1.05e-3 + 0.1 * 8.95e-3) and st.x_hi == pytest.approx(1.05e-3 + 0.9 * 8.95e-3)
    # Every run is the same scene but for its accelerations
    ref = Scene.from_dict(deposition_long.run_scene("reference", True))
    assert ref.run.dt == 1e-4 and ref.injection is not None and ref.injection.supply_layer is None
    assert ref.fluid.solve_every_step and not scene.fluid.solve_every_step
    assert ref.colloidal == scene.colloidal and ref.physics.brownian and ref.physics.wall_hydrodynamics == "Brenner"


@pytest.mark.solver
def test_verify_quick_variant(solver: Path, tmp_path: Path) -> None:
    """`pycolloid verify deposition_long` (quick): the accelerated flux against the continuum, the trade table."""
    result = deposition_long.run(tmp_path, full=False)
    for c in result.checks:
        print(("PASS " if c.passed else "FAIL ") + f"{c.name}: {c.measured} ({c.tolerance}) {c.detail}")
    assert result.passed, [c.name for c in result.failures() if c.required]
    names = [c.name for c in result.checks]
    assert sum("against the continuum solution" in n for n in names) == 2  # both walls held to the theory
    assert any(n.startswith("frozen flow") for n in names)
    trade = next(t for t in result.tables if t.title.startswith("The trade"))
    assert [row[0].split(" (")[0] for row in trade.rows] == ["steady flow frozen", "supply layer", "large steps",
                                                             "supply layer at large steps", "all three"]
    assert set(result.data["costs"]) == set(deposition_long.RUNS)  # every run's cost is measured
    assert result.data["velocity_change"] < 3e-3
    for name in ("deposition_long_theta.png", "deposition_long_flux.png"):
        assert (tmp_path / "figures" / name).stat().st_size > 10_000


@pytest.mark.solver
def test_bench_deposition_long_times_the_shipped_scene(solver: Path, tmp_path: Path) -> None:
    """`pycolloid bench --deposition-long --end 2`: the shipped scene run to 2 s, its budget scaled (30 min / 3000 s)."""
    from pycolloid.bench import long_deposition

    got = long_deposition(end_time=2.0, work_dir=tmp_path, say=lambda m: None)
    assert got.end_time == 2.0 and got.budget == pytest.approx(1.2)
    assert 0 < got.cpu_time <= got.wall_time
    assert load_case(tmp_path / "deposition_long").times[-1] > 2.0 - 0.02  # ran to its end (within a step) and wrote it
    with pytest.raises(PycolloidError, match="accepted: simulated seconds > 0"):
        long_deposition(end_time=-1.0, work_dir=tmp_path / "x")
