"""The Lévêque deposition benchmark and what it added.

- pycolloid.verify.leveque: its helpers (profile, layer flow, Lévêque
  deposit, the continuum solution of the set-up, capture counting,
  tolerances, the design read from the shipped scene), and its quick
  variant run with the real solver (every check passes);
- scene keys fluid.profile = "poiseuille", fluid.frozen and
  injection.flux_weighted: validation, the written case (the profile at the
  cell centres and inlet faces blockMesh makes, solveFluid false,
  fluxWeighted true);
- the solver's fluxWeighted injection: positions with density proportional
  to the fluid speed (Kolmogorov–Smirnov against the flux-weighted
  distribution; the uniform one is rejected), the same particles in
  parallel, and an error when the fluid is at rest in the box.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy import integrate, stats

from pycolloid import foamfile, physics
from pycolloid.casegen import render_case, write_case
from pycolloid.errors import SceneError
from pycolloid.foamenv import run_tool
from pycolloid.scene import Scene
from pycolloid.verify import leveque
from pycolloid.verify.common import scene_data

QUICK_BUDGET = 180.0  # s: the quick variant on this 2-core machine (2-3 minutes)


# --------------------------------------------------------------------------
# Helpers of the experiment
# --------------------------------------------------------------------------


def test_poiseuille_profile_and_layer_flow() -> None:
    G, U = 0.3e-3, 5e-4
    assert leveque.layer_flow(0.0, G, G, U) == pytest.approx(U * G, rel=1e-12)
    y0, y1 = 1e-6, 40e-6
    quad = integrate.quad(lambda y: float(physics.poiseuille_profile(y, G, U)), y0, y1)[0]
    assert leveque.layer_flow(y0, y1, G, U) == pytest.approx(quad, rel=1e-10)
    # Wall shear rate 6U/G
    eps = 1e-9
    assert float(physics.poiseuille_profile(eps, G, U)) / eps == pytest.approx(physics.poiseuille_wall_shear_rate(U, G), rel=1e-5)


def test_leveque_deposit_is_the_integral_of_the_flux() -> None:
    n, D, g = 1e16, 4.85e-12, 10.0
    x0, x1 = 1e-4, 9e-4
    quad = integrate.quad(lambda x: float(physics.leveque_flux(x, n, D, g)), x0, x1)[0]
    dep = leveque.leveque_deposited(np.array([x0, x1]), n, D, g)
    assert dep[1] - dep[0] == pytest.approx(quad, rel=1e-9)
    assert float(leveque.leveque_deposited(0.0, n, D, g)) == 0.0
    edges = np.array([0.0, x0, x1])
    assert leveque.bin_flux(leveque.leveque_deposited(edges, n, D, g), edges)[1] == pytest.approx(quad / (x1 - x0))


def test_continuum_solution_is_leveque_for_a_linear_shear() -> None:
    """u ~ gamma y (a 10 m gap), a = 0 and an unbounded layer: Lévêque's deposit to 1e-3 in every bin."""
    D, gamma, G = 4.85e-12, 10.0, 10.0
    edges = np.linspace(0, 1e-3, 11)
    cont = leveque.continuum_deposited(edges, D=D, gap=G, mean_velocity=gamma * G / 6, radius=0.0, layer_top=1.0)
    lev = leveque.leveque_deposited(edges, 1.0, D, gamma)
    rel = leveque.bin_flux(cont, edges) / leveque.bin_flux(lev, edges) - 1
    print("continuum / Leveque - 1 per bin:", np.round(rel, 6))
    assert np.all(np.abs(rel) < 1e-3)
    assert cont[0] == 0.0


def test_continuum_solution_of_the_design_is_close_to_leveque() -> None:
    """The shipped design: curvature, particle size and the finite layer change the flux by < 1 % per bin."""
    des = leveque.design(scene_data(leveque.CASE))
    edges = des.edges() - des.x_injection
    cont = leveque.bin_flux(leveque.continuum_deposited(edges, D=des.D, gap=des.gap, mean_velocity=des.mean_velocity,
                                                        radius=des.radius, layer_top=des.layer[1]), edges)
    lev = leveque.bin_flux(leveque.leveque_deposited(edges, 1.0, des.D, des.shear), edges)
    rel = cont / lev - 1
    print("design: continuum / Leveque - 1 per bin:", np.round(rel, 4))
    assert np.all(np.abs(rel) < 0.01)
    # A layer twice as thick changes nothing: the particles above 2 delta(L) do not reach the wall within L
    thick = leveque.bin_flux(leveque.continuum_deposited(edges, D=des.D, gap=des.gap, mean_velocity=des.mean_velocity,
                                                         radius=des.radius, layer_top=2 * des.layer[1]), edges)
    assert np.all(np.abs(thick / cont - 1) < 5e-4)


def test_new_captures_is_a_set_difference_of_positions() -> None:
    rng = np.random.default_rng(3)
    before = rng.random((50, 3))
    extra = rng.random((7, 3))
    after = np.concatenate([before[::-1], extra])
    found = leveque.new_captures(before, after)
    assert found.shape == (7, 3) and np.array_equal(np.sort(found, axis=0), np.sort(extra, axis=0))
    assert leveque.new_captures(np.zeros((0, 3)), extra).shape == (7, 3)
    assert leveque.new_captures(before, before).shape == (0, 3)


def test_tolerances() -> None:
    counts = np.array([10000, 900, 100, 0])
    assert np.allclose(leveque.poisson_error(counts)[:3], [0.01, 1 / 30, 0.1])
    assert math.isinf(leveque.poisson_error(counts)[3])
    assert np.all(leveque.bin_tolerance(counts, full=True) == leveque.TOLERANCE)
    quick = leveque.bin_tolerance(counts, full=False)
    assert quick[0] == leveque.TOLERANCE and quick[1] == pytest.approx(0.1) and quick[2] == pytest.approx(0.3)


def test_design_of_the_shipped_scene() -> None:
    """The numbers the scene's comments and the module docstring quote."""
    des = leveque.design(scene_data(leveque.CASE))
    L = des.length
    assert des.diameter == 1e-7 and L == pytest.approx(1e-3) and des.x_injection == 0.0
    assert des.D == pytest.approx(4.853e-12, rel=1e-3)
    assert des.shear == pytest.approx(10.0)
    assert des.peclet(0.1 * L) == pytest.approx(2.06e4, rel=1e-2) and des.peclet(0.1 * L) >= leveque.PECLET_MIN
    assert des.delta(0.9 * L) / des.gap == pytest.approx(0.0526, rel=1e-2)
    assert des.radius / des.delta(0.1 * L) < leveque.RADIUS_DELTA_MAX
    assert des.kick / des.delta(0.1 * L) == pytest.approx(0.029, rel=2e-2)
    assert des.layer[1] / des.delta(L) >= leveque.LAYER_MIN
    assert des.t0 == pytest.approx(22.0) and des.window_middle == pytest.approx(33.0) and des.end_time == 44.0
    # n_inf from the rate: rate = n_inf W int u dy
    assert des.n_inf * des.width * leveque.layer_flow(*des.layer, des.gap, des.mean_velocity) == pytest.approx(des.rate)
    # Enough captures for a few % per bin in the full variant: the last compared bin (0.8-0.9 L) holds
    # W t ∫ j dx captures, integrated here from physics.leveque_flux, independently of expected_captures
    window = des.end_time - des.t0
    flux = lambda x: float(physics.leveque_flux(x, des.n_inf, des.D, des.shear))  # noqa: E731
    last = des.width * window * integrate.quad(flux, 0.8 * L, 0.9 * L)[0]
    assert last == pytest.approx(des.expected_captures(window) * (0.9 ** (2 / 3) - 0.8 ** (2 / 3)), rel=1e-9)
    # ... so that three standard errors of its count (the error the report gives per bin) fit well inside
    # the 10 % tolerance: a design with too few captures fails here
    assert leveque.SIGMAS * float(leveque.poisson_error(last)) < 0.8 * leveque.TOLERANCE


# --------------------------------------------------------------------------
# Scene keys: fluid.profile, fluid.frozen, injection.flux_weighted
# --------------------------------------------------------------------------


def channel(cells: tuple[int, int, int] = (3, 8, 1), grading: tuple[float, float, float] = (1.0, 1.0, 1.0),
            **fluid: Any) -> dict[str, Any]:
    return {
        "geometry": {"kind": "channel", "lengths": [1e-3, 0.3e-3, 0.1e-3]},
        "mesh": {"cells": list(cells), "grading": list(grading)},
        "fluid": {"nu": 0.9e-6, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0], "inlet_velocity": 5e-4, **fluid},
        "particles": {"rho_p": 1050.0},
        "run": {"dt": 1e-3, "end_time": 1e-3},
    }


def problems(data: dict[str, Any]) -> str:
    with pytest.raises(SceneError) as info:
        Scene.from_dict(data)
    return str(info.value)


def test_scene_profile_frozen_and_flux_weighted_are_validated() -> None:
    s = Scene.from_dict(channel(profile="poiseuille", frozen=True))
    assert s.fluid.profile == "poiseuille" and s.fluid.frozen
    assert Scene.from_dict(channel()).fluid.profile == "uniform" and not Scene.from_dict(channel()).fluid.frozen
    assert 'did you mean "poiseuille"' in problems(channel(profile="Poiseuille"))
    assert "true or false" in problems(channel(frozen="yes"))
    box = channel(profile="poiseuille")
    box["geometry"] = {"kind": "box", "lengths": [1e-3] * 3, "patches": {"xmin": "inlet", "xmax": "outlet"}}
    assert "needs a channel" in problems(box)
    assert "sets the initial flow" in problems(channel(profile="poiseuille", initial_velocity=[1e-4, 0.0, 0.0]))
    assert "runs along x" in problems(channel(profile="poiseuille", inlet_velocity=[5e-4, 1e-5, 0.0]))
    inj = channel()
    inj["injection"] = {"model": "poisson", "end": 1e-3, "rate": 10.0, "box_min": [1e-4, 1e-5, 0.0],
                        "box_max": [1e-4, 2e-5, 1e-4], "diameter_mean": 1e-7, "flux_weighted": 1}
    assert "flux_weighted" in problems(inj)
    inj["injection"]["flux_weighted"] = True
    assert Scene.from_dict(inj).injection.flux_weighted


def test_written_case_frozen_flux_weighted() -> None:
    data = channel(profile="poiseuille", frozen=True)
    data["injection"] = {"model": "poisson", "end": 1e-3, "rate": 10.0, "box_min": [1e-4, 1e-5, 0.0],
                         "box_max": [1e-4, 2e-5, 1e-4], "diameter_mean": 1e-7, "flux_weighted": True}
    files = render_case(Scene.from_dict(data))
    pp = files["constant/particleProperties"]
    assert "solveFluid      false;" in pp and "fluxWeighted    true;" in pp
    plain = render_case(Scene.from_dict(channel()))
    assert "solveFluid" not in plain["constant/particleProperties"]
    assert "fluxWeighted" not in plain["constant/particleProperties"]
    assert "internalField   uniform (0.0 0.0 0.0);" in plain["0/U"]
    assert "nonuniform List<vector>" in files["0/U"]


def _values(entry: Any) -> np.ndarray:
    """A field entry as an (N, 3) array ('nonuniform List<vector> N (...)')."""
    return np.asarray(entry.values if isinstance(entry, foamfile.NonUniform) else entry, dtype=float)


@pytest.mark.solver
def test_poiseuille_profile_at_the_cell_and_inlet_face_centres(solver: Path, tmp_path: Path) -> None:
    """blockMesh's cell and inlet-face order: U = the profile at each centre (graded mesh, several z cells)."""
    data = channel(cells=(3, 7, 2), grading=(1.0, 3.0, 1.0), profile="poiseuille")
    case = write_case(Scene.from_dict(data), tmp_path / "profile")
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["postProcess", "-func", "writeCellCentres", "-time", "0"], case, "postProcess")
    _, C = foamfile.read_foam_file(case / "0" / "C")
    _, U = foamfile.read_foam_file(case / "0" / "U")
    cells = _values(C["internalField"])
    u = _values(U["internalField"])
    G, Um = 0.3e-3, 5e-4
    assert u.shape == cells.shape == (42, 3)
    assert np.allclose(u[:, 0], physics.poiseuille_profile(cells[:, 1], G, Um), rtol=1e-9, atol=0)
    assert np.all(u[:, 1:] == 0)
    faces = _values(C["boundaryField"]["inlet"]["value"])
    inlet = _values(U["boundaryField"]["inlet"]["value"])
    assert inlet.shape == faces.shape == (14, 3)
    assert np.allclose(inlet[:, 0], physics.poiseuille_profile(faces[:, 1], G, Um), rtol=1e-9, atol=0)


# --------------------------------------------------------------------------
# The solver's flux-weighted injection
# --------------------------------------------------------------------------

Y0, Y1 = 10e-6, 100e-6  # injection layer in a 0.3 mm gap: u(Y1)/u(Y0) ~ 8


def injection_scene(flux_weighted: bool, n: float = 4000.0, **extra: Any) -> dict[str, Any]:
    data = channel(cells=(2, 30, 1), profile="poiseuille", frozen=True)
    data["seed"] = 11
    data["injection"] = {"model": "perStep", "end": 1e-6, "count_mean": n, "box_min": [0.6e-3, Y0, 0.0],
                         "box_max": [0.6e-3, Y1, 0.1e-3], "diameter_mean": 1e-7, "flux_weighted": flux_weighted}
    data["run"] = {"dt": 1e-6, "end_time": 1e-6, "write_interval": 1}
    data.update(extra)
    return data


def injected_y(case: Path) -> np.ndarray:
    from pycolloid.results import load_case

    return np.sort(load_case(case)[-1].positions[:, 1])


def flux_cdf(y: np.ndarray) -> np.ndarray:
    G, U = 0.3e-3, 5e-4
    return np.array([leveque.layer_flow(Y0, v, G, U) for v in np.atleast_1d(y)]) / leveque.layer_flow(Y0, Y1, G, U)


def run_injection(data: dict[str, Any], case: Path, np_: int = 1) -> Path:
    from pycolloid.run import run_case

    write_case(Scene.from_dict(data), case)
    run_case(case, np=np_, progress=False)
    return case


@pytest.mark.solver
def test_flux_weighted_injection_follows_the_fluid_speed(solver: Path, tmp_path: Path) -> None:
    weighted = injected_y(run_injection(injection_scene(True), tmp_path / "weighted"))
    uniform = injected_y(run_injection(injection_scene(False), tmp_path / "uniform"))
    assert len(weighted) == len(uniform) == 4000
    assert np.all((weighted >= Y0) & (weighted <= Y1))
    ks_w = stats.kstest(weighted, flux_cdf)
    ks_u = stats.kstest(uniform, flux_cdf)
    ks_uu = stats.kstest(uniform, stats.uniform(Y0, Y1 - Y0).cdf)
    print(f"flux-weighted vs flux CDF: D = {ks_w.statistic:.4f}, p = {ks_w.pvalue:.3g}; "
          f"uniform vs flux CDF: D = {ks_u.statistic:.4f}, p = {ks_u.pvalue:.3g}; uniform vs uniform p = {ks_uu.pvalue:.3g}")
    assert ks_w.pvalue > 1e-3
    assert ks_u.pvalue < 1e-20  # the test tells the two apart
    assert ks_uu.pvalue > 1e-3


@pytest.mark.solver
def test_flux_weighted_injection_in_parallel_injects_the_serial_particles(solver: Path, tmp_path: Path) -> None:
    serial = injection_scene(True, n=500)
    par = injection_scene(True, n=500, parallel={"n_procs": 2, "method": "simple", "n": [1, 2, 1]})
    a = injected_y(run_injection(serial, tmp_path / "serial"))
    b = injected_y(run_injection(par, tmp_path / "parallel", np_=2))
    assert len(a) == 500 and np.array_equal(a, b)


@pytest.mark.solver
def test_flux_weighted_injection_refuses_a_fluid_at_rest(solver: Path, tmp_path: Path) -> None:
    from pycolloid.errors import PycolloidError

    data = injection_scene(True, n=10)
    data["fluid"] = {"nu": 0.9e-6, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0], "inlet_velocity": 5e-4,
                     "frozen": True}  # uniform profile: the initial flow is at rest
    with pytest.raises(PycolloidError):
        run_injection(data, tmp_path / "rest")
    log = (tmp_path / "rest" / "log.colloidalFoam").read_text()
    assert "fluxWeighted, but the fluid is at rest in the box" in log


# --------------------------------------------------------------------------
# The quick variant with the real solver
# --------------------------------------------------------------------------


@pytest.mark.solver
def test_quick_variant_passes(solver: Path, tmp_path: Path) -> None:
    started = time.perf_counter()
    result = leveque.run(tmp_path, full=False)
    wall = time.perf_counter() - started
    for c in result.checks:
        print(("PASS " if c.passed else "FAIL ") + f"{c.name}: {c.measured} ({c.tolerance})")
    print(f"quick variant: {wall:.0f} s")
    assert result.passed, [c.name for c in result.failures()]
    assert all(c.passed for c in result.checks)
    d = result.data
    counts = np.asarray(d["counts"])
    assert len(counts) == leveque.BINS
    # The count over the wall is Lévêque's within 4 standard errors
    des = leveque.design(scene_data(leveque.CASE, {"injection.rate": 1000.0}))
    expected = des.expected_captures(des.end_time - des.t0)
    assert abs(counts.sum() - expected) < 4 * math.sqrt(expected) + 0.05 * expected
    assert d["upstream"] <= 0.01 * counts.sum()
    assert (tmp_path / "figures" / "leveque.png").is_file()
    assert wall < QUICK_BUDGET
