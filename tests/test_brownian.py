"""Brownian motion (physics.md, Brownian motion): free diffusion with the drag-implicit update.

Acceptance: 10,000 particles of d = 1 um diffusing freely (fluid at rest, no
wall within reach: a 1 mm box of one cell, gravity off) have a mean-square
displacement per axis of 2 D t within 3 % for dt from 1e-6 to 1e-3 s, D the
Stokes-Einstein diffusivity.  All those dt are >> tau_p = 6.5e-8 s
(overdamped); the inertial limit dt << tau_p is checked too: equipartition
<u^2> = k_B T/m and the Ornstein-Uhlenbeck MSD 2 D (t - tau_p (1 - e^(-t/tau_p))).
Near a wall, with DLVO forces, the sub-steps resolve the kicks: spheres held
in the secondary minimum take the Boltzmann distribution of the DLVO energy
and never cross the 195 k_B T barrier (no artificial deposition).

The MSD is averaged over non-overlapping windows of 20 steps after the first
step (the cloud starts at rest: its first step does not move it), i.e. over
4 x 10,648 displacements per axis: 0.7 % statistical error.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from pycolloid import physics
from pycolloid.casegen import write_case
from pycolloid.foamenv import run_tool
from pycolloid.results import Particles, load_case
from pycolloid.run import run_case
from pycolloid.scene import Scene

pytestmark = pytest.mark.solver

D_P, RHO_P, NU, RHO, T = 1e-6, 1050.0, 0.9e-6, 1000.0, 298.15
D_INF = physics.stokes_einstein(D_P, nu=NU, rho=RHO, T=T)
MASS = RHO_P * math.pi * D_P**3 / 6
TAU_P = physics.particle_relaxation_time(D_P, RHO_P, RHO, NU)


def free_scene(dt: float, steps: int, write_every: int, n_side: int = 22, seed: int = 1,
               cells: tuple[int, int, int] = (1, 1, 1)) -> dict[str, Any]:
    """n_side^3 spheres on a lattice in a closed 1 mm box, fluid at rest, no gravity, Brownian on."""
    side = 1e-3
    axis = (np.arange(n_side) + 0.5) * side / n_side
    pos = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    return {
        "seed": seed,
        "geometry": {"kind": "box", "lengths": [side] * 3},
        "mesh": {"cells": list(cells)},
        "fluid": {"nu": NU, "rho": RHO, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": RHO_P, "positions": pos, "diameters": D_P},
        "physics": {"brownian": True},
        "colloidal": {"T": T},
        "run": {"dt": dt, "end_time": dt * steps, "write_interval": write_every},
    }


def run(data: dict[str, Any], case: Path) -> list[Particles]:
    write_case(Scene.from_dict(data), case)
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    res = load_case(case)
    return [res[i].sorted_by_id() for i in range(len(res.times))]


def window_msd(times: list[Particles]) -> np.ndarray:
    """Per-axis MSD over consecutive written times after the first write (equal windows)."""
    later = times[1:]
    return np.mean([(b.positions - a.positions) ** 2 for a, b in zip(later[:-1], later[1:])], axis=(0, 1))


@pytest.mark.parametrize(("dt", "seed"), [(1e-6, 11), (1e-5, 12), (1e-4, 13), (1e-3, 14)])
def test_free_diffusion_msd_is_2Dt(solver: Path, tmp_path: Path, dt: float, seed: int) -> None:
    times = run(free_scene(dt, 100, 20, seed=seed), tmp_path / "free")
    assert len(times[-1]) == 22**3 and len(times) == 6  # t = 0, 20 .. 100 steps
    t = 20 * dt  # the windows: writes every 20 steps
    ratio = window_msd(times) / (2 * D_INF * t)
    assert np.all(np.abs(ratio - 1) < 0.03), f"MSD / 2Dt per axis = {ratio}"
    assert abs(np.mean(times[-1].positions - times[1].positions)) < 0.05 * math.sqrt(2 * D_INF * 80 * dt)


def test_one_kick_is_a_standard_normal_draw_out_to_its_tails(solver: Path, tmp_path: Path) -> None:
    """One overdamped step (dt = 1e-3 s >> tau_p) moves each of 32,768 free spheres by one draw of the
    ziggurat normal generator (splitMixRandom) times sqrt(2 D dt): the 98,304 draws pass a Kolmogorov-Smirnov
    test against N(0, 1), have its variance and fourth moment within 4 standard errors, and its share beyond
    3 and beyond R = 3.654, the ziggurat's tail (drawn by a method of its own), within 4 Poisson errors."""
    from scipy import stats

    dt = 1e-3
    times = run(free_scene(dt, 2, 1, n_side=32, seed=21), tmp_path / "kick")
    xi = ((times[2].positions - times[1].positions) / math.sqrt(2 * D_INF * dt)).ravel()
    assert xi.size == 3 * 32**3
    assert stats.kstest(xi, "norm").pvalue > 1e-3
    n = xi.size
    assert abs(np.mean(xi**2) - 1) < 4 * math.sqrt(2 / n)
    assert abs(np.mean(xi**4) - 3) < 4 * math.sqrt(96 / n)  # var(x^4) = 105 - 9
    for beyond in (3.0, 3.6541528853610088):
        expected = n * 2 * stats.norm.sf(beyond)
        count = np.count_nonzero(np.abs(xi) > beyond)
        assert abs(count - expected) < 4 * math.sqrt(expected), f"|xi| > {beyond}: {count}, {expected:.1f} expected"


def test_inertial_limit_equipartition_and_ornstein_uhlenbeck(solver: Path, tmp_path: Path) -> None:
    """dt = tau_p/20 (4096 spheres): after 5 tau_p, <u^2> = k_B T/m (times the scheme's own stationary
    factor 2/((2 + c)(1 + c)^2) = 0.885, c = dt/tau_p, for the velocity written after the drag update;
    -> 1 as dt/tau_p -> 0) and the MSD over windows of 5 tau_p is the
    Ornstein-Uhlenbeck 2 D (t - tau_p (1 - e^(-t/tau_p))), 20 % below 2 D t."""
    dt = TAU_P / 20
    times = run(free_scene(dt, 600, 100, n_side=16), tmp_path / "inertial")
    kT = physics.K_B * T
    c = dt / TAU_P
    u2 = np.mean([p.U**2 for p in times[1:]], axis=(0, 1)) * MASS / kT / (2 / ((2 + c) * (1 + c) ** 2))
    msd, t = window_msd(times), 100 * dt
    ou = 2 * D_INF * (t - TAU_P * (1 - math.exp(-t / TAU_P)))
    assert abs(ou / (2 * D_INF * t) - 1) > 0.15  # really the inertial regime
    for name, ratio in (("<u^2> m/k_B T", u2), ("MSD / OU", msd / ou)):
        assert abs(ratio.mean() - 1) < 0.03 and np.all(np.abs(ratio - 1) < 0.05), f"{name} per axis = {ratio}"


def test_seeded_reproducible_and_independent_of_the_decomposition(solver: Path, tmp_path: Path) -> None:
    """Same seed: the same run, on 1 or 2 ranks (529 spheres straddling the processor boundary
    x = 0.5 mm, many of which change processor); another seed: other draws."""
    rng = np.random.default_rng(5)
    axis = (np.arange(23) + 0.5) * 1e-3 / 23
    yz = np.stack(np.meshgrid(axis, axis, indexing="ij"), axis=-1).reshape(-1, 2)
    x = 0.5e-3 + rng.uniform(-50e-9, 50e-9, len(yz))
    scene = free_scene(1e-3, 10, 10, cells=(2, 1, 1))
    scene["particles"]["positions"] = np.column_stack([x, yz])

    def positions(data: dict[str, Any], name: str, n_procs: int) -> np.ndarray:
        if n_procs > 1:
            data = {**data, "parallel": {"n_procs": n_procs, "method": "simple", "n": [n_procs, 1, 1]}}
        case = tmp_path / name
        write_case(Scene.from_dict(data), case)
        run_case(case, np=n_procs, progress=False)
        return load_case(case)[-1].sorted_by_id().positions

    a = positions(scene, "a", 1)
    assert np.array_equal(a, positions(scene, "b", 1))
    crossed = np.count_nonzero((a[:, 0] > 0.5e-3) != (x > 0.5e-3))
    assert crossed > 50
    assert np.allclose(a, positions(scene, "parallel", 2), rtol=0, atol=1e-12)
    assert not np.allclose(a, positions({**scene, "seed": 2}, "c", 1), rtol=0, atol=1e-9)


def test_near_wall_kicks_reach_the_boltzmann_distribution_of_the_dlvo_energy(solver: Path, tmp_path: Path) -> None:
    """400 spheres released 30 nm above a wall, 0.01 M Gregory + LSA (barrier 195 k_B T at 1.3 nm,
    secondary minimum 2 k_B T deep at 20 nm), gravity x 300 (sedimentation length 53 nm), dt = 1e-3 s
    (one kick sqrt(2 D dt) = 31 nm, ten Debye lengths: the sub-steps cut it): after 20 ms (4 l^2/D), the gaps
    pooled over 7 writes follow p(h) ~ exp(-(V_vdw + V_edl + W h)/k_B T) and none is adsorbed (without
    sub-stepping most are)."""
    n, side, height, g = 20, 24e-6, 3e-6, 9.81 * 300
    axis = (np.arange(n) + 0.5) * side / n
    xy = np.stack(np.meshgrid(axis, axis, indexing="ij"), axis=-1).reshape(-1, 2)
    zp, zw = physics.zeta_potentials(0.01)
    scene = {
        "geometry": {"kind": "box", "lengths": [side, side, height],
                     "patches": {"xmin": "cyclic", "xmax": "cyclic", "ymin": "cyclic", "ymax": "cyclic"}},
        "mesh": {"cells": [1, 1, 1]},
        "fluid": {"nu": NU, "rho": RHO, "gravity": [0.0, 0.0, -g]},
        "particles": {"rho_p": RHO_P, "positions": np.column_stack([xy, np.full(len(xy), D_P / 2 + 30e-9)]),
                      "diameters": D_P},
        "physics": {"brownian": True, "van_der_waals": "Gregory", "double_layer": "LSA", "adsorption": True},
        "colloidal": {"hamaker": 0.91e-20, "concentration": 0.01, "zeta_particle": zp, "zeta_wall": zw, "T": T},
        "run": {"dt": 1e-3, "end_time": 0.05, "write_control": "runTime", "write_interval": 0.005},
    }
    times = run(scene, tmp_path / "boltzmann")
    assert all(not p.adsorbed.any() for p in times)
    # Without sub-steps the 31 nm kicks carry most spheres over the barrier
    plain = run({**scene, "physics": {**scene["physics"], "sub_stepping": False}}, tmp_path / "plain")
    assert plain[-1].adsorbed.sum() > len(xy) / 2
    h = np.sort(np.concatenate([p.h for p in times if p.time >= 0.02 - 1e-9]))
    assert len(h) == 7 * n * n
    a = D_P / 2
    grid = np.geomspace(2e-9, height - D_P, 20001)
    energy = (physics.colloidal_energy("Gregory", "LSA", grid, a, concentration=0.01, T=T)
              + physics.particle_weight(a, RHO_P, RHO, g) * grid)
    pdf = np.exp(-(energy - energy[grid > 10e-9].min()) / (physics.K_B * T))
    pdf[grid < 3e-9] = 0.0  # inside the barrier: never reached
    cdf = cumulative_trapezoid(pdf, grid, initial=0.0)
    cdf /= cdf[-1]
    model = np.interp(h, grid, cdf)
    ks = max(np.abs(np.arange(1, h.size + 1) / h.size - model).max(), np.abs(np.arange(h.size) / h.size - model).max())
    assert ks < 0.06, f"KS distance {ks:.3f} to the Boltzmann distribution"
    quantiles = np.interp([0.1, 0.5, 0.9], cdf, grid)
    assert np.quantile(h, [0.1, 0.5, 0.9]) == pytest.approx(quantiles, rel=0.05)


def test_capture_from_a_secondary_minimum_follows_the_smoluchowski_equation(solver: Path, tmp_path: Path) -> None:
    """1000 spheres at rest 6 nm from the wall in the secondary minimum of the attachment scene at 0.037 M (a
    -5 kT well, a 2.9 kT barrier at 1.74 nm; Brenner, gravity, dt = 1 ms, sub-stepped): the share captured by
    0.25, 0.5 and 1 s is the time-dependent Smoluchowski solution's (physics.deposition.wall_capture_probability:
    0.106, 0.186 and 0.301), within 3 binomial standard errors. This crossing needs the implicit restoring force's
    kick enlarged by sqrt(1 + r/2) (physics.md, Brownian motion): without it the well held its particles too
    tightly (measured with 3000 spheres: -4.5 %; -28 % with four times the sub-steps' energy bound)."""
    import tomllib

    from pycolloid.physics.deposition import wall_capture_probability

    n = 1000
    root = Path(__file__).resolve().parents[1]
    data = tomllib.loads((root / "cases" / "attachment" / "scene.toml").read_text())
    data.pop("injection")
    data["colloidal"]["concentration"] = 0.037
    data["run"].update(end_time=1.0, write_interval=0.25)
    d = 5e-7
    data["particles"]["list"] = [{"position": [1e-3 + 1e-4 * (i % 80), d / 2 + 6e-9, 5e-5 + 5e-5 * (i // 80)],
                                  "diameter": d} for i in range(n)]
    times = run(data, tmp_path / "well")
    written = np.array([p.time for p in times])
    captured = np.array([int(p.adsorbed.sum()) for p in times])
    theory = wall_capture_probability(Scene.from_dict(data), 6e-9, written)
    assert len(times[-1]) == n and theory[-1] == pytest.approx(0.301, abs=0.002)
    for t, k, P in zip(written[1:], captured[1:], theory[1:]):
        sigma = math.sqrt(n * P * (1 - P))
        assert abs(k - n * P) <= 3 * sigma, f"t = {t:g} s: {k} captured, {n * P:.1f} +- {sigma:.1f} expected"


def test_kicks_do_not_depend_on_the_mesh(solver: Path, tmp_path: Path) -> None:
    """A kick is spent over its whole sub-step across face crossings: on a mesh of 200 nm cells
    (a 31 nm kick crosses a face every few steps) the spheres go where they go in one cell, up to the
    drag relaxation of the 1e-4 of a kick that outlives its sub-step (a few pm; a kick redrawn or cut
    short at a face would be tens of nm)."""
    scene = free_scene(1e-3, 40, 40, n_side=12)
    axis = (np.arange(12) + 0.5) / 12
    scene["geometry"]["lengths"] = [40e-6, 1e-3, 1e-3]
    scene["particles"]["positions"] = np.stack(
        np.meshgrid(axis * 40e-6, axis * 1e-3, axis * 1e-3, indexing="ij"), axis=-1).reshape(-1, 3)
    one = run(scene, tmp_path / "one")[-1]
    fine = run({**scene, "mesh": {"cells": [200, 1, 1]}}, tmp_path / "fine")[-1]
    assert np.abs(fine.positions - scene["particles"]["positions"])[:, 0].max() > 4e-7  # several cells wide
    assert np.allclose(fine.positions, one.positions, rtol=0, atol=1e-10)
