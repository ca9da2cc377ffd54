"""The continuum deposition theory (convection, hindered diffusion and migration in the DLVO and
gravity potential) against Leveque's limit, its own refinement, and the interaction-force layer."""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pycolloid import physics
from pycolloid.errors import PycolloidError
from pycolloid.physics import deposition as dep
from pycolloid.scene import Scene
from pycolloid.supply import leak_share

ROOT = Path(__file__).resolve().parents[1]
SCENE = ROOT / "cases" / "deposition" / "scene.toml"

# The Leveque case's channel: gap 0.3 mm, wall shear 10 1/s, D of a 0.1 um sphere, 1 mm of wall.
GAP, SPEED, D, LENGTH = 3e-4, 5e-4, 4.85e-12, 1e-3
PLANE = dep.ChannelInlet(x1=0.0, x2=0.0, y1=0.0, y2=GAP, rate=1.0, width=1.0)


def _point_particles(x: np.ndarray, profile: str, **grid: float) -> dep.ChannelDeposition:
    return dep.channel_deposition(x, gap=GAP, mean_velocity=SPEED, radius=0.0, D_inf=D, h_sink=1e-12,
                                  inlet=PLANE, profile=profile, **grid)  # type: ignore[arg-type]


@pytest.fixture(scope="module")
def scene() -> Scene:
    return Scene.from_toml(SCENE)


def test_without_interactions_or_size_it_is_leveque() -> None:
    shear = physics.poiseuille_wall_shear_rate(SPEED, GAP)
    x = np.geomspace(1e-3, 1.0, 60) * LENGTH
    linear = _point_particles(x, "linear")
    exact = physics.leveque_flux(x, linear.n_inf, D, shear)
    assert np.max(np.abs(linear.bottom / exact - 1)) < 5e-4  # the linear shear of Leveque's problem
    # In the Poiseuille flow, where the layer is thin (delta <= 0.025 G), within 0.5 %
    poiseuille = _point_particles(x, "poiseuille")
    thin = np.asarray(physics.leveque_thickness(x, D, shear)) <= 0.025 * GAP
    assert thin.sum() >= 5
    assert np.max(np.abs(poiseuille.bottom[thin] / exact[thin] - 1)) < 5e-3
    np.testing.assert_allclose(poiseuille.bottom, poiseuille.top, rtol=1e-9)  # symmetric without gravity


def test_refinement_error_is_below_a_tenth_of_a_percent(scene: Scene) -> None:
    x = np.array([1e-3, 5e-3, 9e-3])
    for c in (0.1, 0.03):  # favourable, and an 8 kT barrier
        s = dep.with_concentration(scene, c)
        runs = [dep.scene_deposition(s, x, flux_weighted=True, wall_hydrodynamics=True, cells_per_decade=40 * k,
                                     steps=400 * k, max_spacing=3e-4 / (600 * k)) for k in (1, 4)]
        for wall in ("bottom", "top"):
            err = np.abs(getattr(runs[0], wall) / getattr(runs[1], wall) - 1)
            assert np.max(err) < 1e-3, (c, wall, err)


def test_deposition_scene_against_leveque(scene: Scene) -> None:
    x = np.linspace(2e-3, 9e-3, 8)
    t = time.perf_counter()
    full = dep.scene_deposition(scene, x, flux_weighted=True, wall_hydrodynamics=True)
    assert time.perf_counter() - t < 5.0
    hydro = dep.scene_deposition(scene, x, flux_weighted=True, wall_hydrodynamics=True, colloidal=False)
    assert full.n_inf == pytest.approx(60000.0 / (0.998e-3 * 0.02 * 0.3e-3), rel=2e-3)
    assert np.all((full.ratio("bottom") > 0.8) & (full.ratio("bottom") < 0.92))
    assert np.all((hydro.ratio("bottom") > 0.6) & (hydro.ratio("bottom") < 0.8))
    # Gravity: more onto the bottom wall than the top
    assert np.all(full.bottom > full.top) and np.all(hydro.bottom > hydro.top)


def test_energy_barrier_table_of_the_scene(scene: Scene) -> None:
    rows = {r.concentration: r for r in dep.barrier_table(scene, [0.1, 0.05, 0.03])}
    assert rows[0.1].barrier_kT is None
    assert rows[0.05].barrier_kT == pytest.approx(-4.2, abs=0.3)
    assert rows[0.03].barrier_kT == pytest.approx(8.0, abs=0.3)
    assert 1e-9 < rows[0.03].position < 3e-9  # type: ignore[operator]


def test_attachment_efficiency_falls_with_the_barrier_and_ruckenstein_prieve_follows(scene: Scene) -> None:
    alphas = []
    for c in (0.05, 0.035, 0.03, 0.02):
        s = dep.with_concentration(scene, c)
        a = dep.attachment_efficiency(s, scene, flux_weighted=True, wall_hydrodynamics=True)
        rp = (dep.ruckenstein_prieve_flux(s, [5e-3], wall_hydrodynamics=True)
              / dep.ruckenstein_prieve_flux(scene, [5e-3], wall_hydrodynamics=True))[0]
        alphas.append(a["bottom"])
        assert 0.0 < a["bottom"] <= 1.0 + 1e-9
        assert rp == pytest.approx(a["bottom"], rel=0.3)  # the layer estimate, within 30 % here
    assert alphas[0] > 0.99 and np.all(np.diff(alphas) < 0) and alphas[-1] < 1e-4


def test_ruckenstein_prieve_rate_of_a_square_barrier() -> None:
    # phi = B on 1 nm .. 2 nm, 0 elsewhere, no hydrodynamics: k_f = D / ((e^B - 1) 1 nm)
    B = 5.0
    k = dep.ruckenstein_prieve_rate(lambda h: np.where((h > 1e-9) & (h < 2e-9), B, 0.0), radius=1e-7,
                                    D_inf=1e-12, h_sink=1e-10, h_outer=1e-6, wall_hydrodynamics=False,
                                    points=200001)
    assert k == pytest.approx(1e-12 / ((np.exp(B) - 1) * 1e-9), rel=1e-3)


def test_bad_input_is_refused(scene: Scene) -> None:
    with pytest.raises(PycolloidError, match="profile"):
        _point_particles(np.array([1e-4]), "plug")
    with pytest.raises(PycolloidError, match="steps"):
        _point_particles(np.array([1e-4]), "linear", steps=3)
    with pytest.raises(PycolloidError, match="downstream"):
        dep.ruckenstein_prieve_flux(scene, [0.0])


def test_particles_are_conserved_and_the_scenes_injection_by_volume_feeds_the_walls(scene: Scene) -> None:
    for flux_weighted in (True, None):  # uniform n_inf across the box, and the scene's own (by volume)
        r = dep.scene_deposition(scene, [0.01], flux_weighted=flux_weighted, wall_hydrodynamics=True)
        assert r.injected == pytest.approx(60000.0 / 0.998e-3)
        assert (sum(r.deposited) + r.outflow) / r.injected == pytest.approx(1.0, abs=1e-4)
    # Injected uniformly by volume, many particles start on the slow streamlines next to the walls:
    # over ten times the deposit of a uniform concentration.
    uniform = dep.scene_deposition(scene, [0.01], flux_weighted=True, wall_hydrodynamics=True)
    assert sum(r.deposited) > 10.0 * sum(uniform.deposited)


def test_supply_layer_share_falls_with_the_layer(scene: Scene) -> None:
    layers = (5e-6, 10e-6, 20e-6)
    shares = [dep.supply_layer_share(scene, t, flux_weighted=True, wall_hydrodynamics=True)["bottom"] for t in layers]
    # Independently, Leveque's capture probability (pycolloid.supply.leak_share) for point particles in the
    # wall's shear: the interactions and the radius move the share by some 10-25 % where it matters
    d_inf = physics.stokes_einstein(0.5e-6, nu=9e-7, rho=1000.0, T=298.15)
    delta = (9 * d_inf * 0.01 / physics.poiseuille_wall_shear_rate(0.02, 3e-4)) ** (1 / 3)  # the scene's 10 mm wall
    leveque = [leak_share(t / delta) for t in layers]
    for share, expected in zip(shares[:2], leveque[:2]):
        assert share == pytest.approx(expected, rel=0.3)
    assert 0.0 <= shares[2] < 1e-12  # 3.3 delta: nothing reaches the wall from beyond
    assert 1e-4 < shares[1] < 1e-2  # delta(10 mm) = 6 um: a 10 um layer misses about 0.1 %


def test_supply_layer_thickness_misses_the_share_asked_for(scene: Scene) -> None:
    t = dep.supply_layer_thickness(scene, 1e-3, flux_weighted=True, wall_hydrodynamics=True)
    assert 5e-6 < t < 20e-6
    shares = dep.supply_layer_share(scene, t, flux_weighted=True, wall_hydrodynamics=True)
    assert max(shares.values()) == pytest.approx(1e-3, rel=1e-2)


def _well_scene(concentration: float, **physics_keys: object) -> Scene:
    """The attachment scene without injection, one particle at rest 6 nm from the bottom wall."""
    import tomllib

    data = tomllib.loads((ROOT / "cases" / "attachment" / "scene.toml").read_text())
    data.pop("injection")
    data["colloidal"]["concentration"] = concentration
    data["physics"].update(physics_keys)
    data["particles"]["list"] = [{"position": [0.002, 2.5e-7 + 6e-9, 0.001], "diameter": 5e-7}]
    return Scene.from_dict(data)


def test_capture_without_forces_is_free_diffusion_to_an_absorbing_wall() -> None:
    """No forces, no wall hydrodynamics, no gravity: P(t) = erfc((h0 - H0 a)/sqrt(4 D t))."""
    from math import erfc, sqrt

    scene = _well_scene(0.1, van_der_waals="none", double_layer="none", wall_hydrodynamics="none")
    scene = replace(scene, fluid=replace(scene.fluid, gravity=(0.0, 0.0, 0.0)))
    a, h0 = 2.5e-7, 50e-9
    D_inf = physics.stokes_einstein(2 * a, nu=scene.fluid.nu, rho=scene.fluid.rho, T=scene.colloidal.T)
    times = np.array([1e-6, 1e-5, 1e-4, 1e-3, 1e-2])
    P = dep.wall_capture_probability(scene, h0, times)
    exact = np.array([erfc((h0 - scene.physics.H0 * a) / sqrt(4 * D_inf * t)) for t in times])
    np.testing.assert_allclose(P, exact, rtol=2e-3, atol=1e-6)


def test_capture_from_the_secondary_minimum_is_converged_and_falls_with_the_barrier() -> None:
    times = [0.01, 0.1, 1.0]
    P = {c: dep.wall_capture_probability(_well_scene(c), 6e-9, times) for c in (0.04, 0.037, 0.035)}
    for c, p in P.items():
        assert np.all(np.diff(p) > 0) and 0 < p[0] and p[-1] < 1
        fine = dep.wall_capture_probability(_well_scene(c), 6e-9, times, cells_per_decade=400, steps=4000)
        np.testing.assert_allclose(fine, p, rtol=1e-3)  # grid and time steps converged
    assert P[0.04][-1] > P[0.037][-1] > P[0.035][-1]  # a higher barrier holds the particles longer
    with pytest.raises(PycolloidError, match="h0"):
        dep.wall_capture_probability(_well_scene(0.037), 1e-10, times)
