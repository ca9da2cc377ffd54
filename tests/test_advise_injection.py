"""pycolloid advise for injected particles: residence time, mass loading, Brownian motion, and the
accelerations (steady flow, supply layer), against hand computations."""

from __future__ import annotations

import copy
import math
import tomllib
from pathlib import Path
from typing import Any

import pytest

from pycolloid import physics
from pycolloid.advise import advise, injection_rate, mass_loading, residence_time
from pycolloid.scene import Scene

ROOT = Path(__file__).resolve().parent.parent


def scene_data(name: str) -> dict[str, Any]:
    return tomllib.loads((ROOT / "cases" / name / "scene.toml").read_text())


def test_injection_only_scene_has_its_mass_loading() -> None:
    data = scene_data("deposition")  # poisson injection, no seeded particles
    scene = Scene.from_dict(data)
    L, H, W = data["geometry"]["lengths"]
    box_min, box_max = data["injection"]["box_min"], data["injection"]["box_max"]
    U, d = data["fluid"]["inlet_velocity"], data["injection"]["diameter_mean"]
    x0, y0 = (box_min[0] + box_max[0]) / 2, (box_min[1] + box_max[1]) / 2
    eta = y0 / H
    residence = (L - x0) / (6 * U * eta * (1 - eta))  # plane Poiseuille speed at the box centre
    assert residence_time(scene) == pytest.approx(residence, rel=1e-12)
    assert residence == pytest.approx(0.3267, rel=1e-3)  # ~ L / (1.5 U) on the centreline
    n = data["injection"]["rate"] * residence  # Little's law
    loading = n * math.pi * d**3 / 6 * data["particles"]["rho_p"] / (L * H * W * data["fluid"]["rho"])
    result = advise(scene)
    assert result.numbers["injected particles in the domain"] == pytest.approx(n, rel=1e-12)
    assert result.numbers["particle mass loading"] == pytest.approx(loading, rel=1e-12)
    assert loading > 1e-7
    assert mass_loading(scene) == 0.0  # the seeded cloud alone is empty
    assert any(f"mass loading {loading:.2g}" in r and "injected" in r for r in result.recommendations)


def test_per_step_injection_rate_and_a_short_injection_window() -> None:
    data = scene_data("default")
    scene = Scene.from_dict(data)
    assert injection_rate(scene) == pytest.approx(data["injection"]["count_mean"] / data["run"]["dt"], rel=1e-12)
    short = copy.deepcopy(data)
    short["injection"]["end"] = 0.1
    result = advise(Scene.from_dict(short))
    # Near the wall the flow is slow: every particle stays for the run; only 0.1 s of injection
    assert result.numbers["residence time [s]"] == pytest.approx(data["run"]["end_time"])
    assert result.numbers["injected particles in the domain"] == pytest.approx(injection_rate(scene) * 0.1, rel=1e-12)


def test_brownian_advice_says_what_to_set() -> None:
    data = scene_data("deposition")
    off = advise(Scene.from_dict(data))
    text = "\n".join(off.recommendations)
    assert "when available" not in text
    assert "brownian = true" in text
    on_data = copy.deepcopy(data)
    on_data["physics"]["brownian"] = True
    on = "\n".join(advise(Scene.from_dict(on_data)).recommendations)
    assert "it is on" in on and "brownian = true" not in on
    D = physics.stokes_einstein(data["injection"]["diameter_mean"], nu=data["fluid"]["nu"], rho=data["fluid"]["rho"])
    assert f"D = {D:.3g} m^2/s" in on


def test_supply_layer_saving_follows_diffusion_and_settling() -> None:
    data = copy.deepcopy(scene_data("deposition"))
    data["physics"]["brownian"] = True
    scene = Scene.from_dict(data)
    t = residence_time(scene)
    d = data["injection"]["diameter_mean"]
    D = physics.stokes_einstein(d, nu=data["fluid"]["nu"], rho=data["fluid"]["rho"])
    u_t = abs(physics.stokes_terminal_velocity(d, data["particles"]["rho_p"], data["fluid"]["rho"],
                                               data["fluid"]["nu"], 9.81))
    layer = math.sqrt(2 * D * t) + u_t * t + d / 2
    span = data["injection"]["box_max"][1] - data["injection"]["box_min"][1]
    saving = 100 * (1 - 2 * layer / span)  # a layer on each of the two walls
    (line,) = [r for r in advise(scene).recommendations if r.startswith("supply layer")]
    assert f"{layer:.3g} m of a wall" in line and f"saves {saving:.3g} %" in line
    assert 95 < saving < 100


def test_steady_flow_advice() -> None:
    data = scene_data("leveque")  # frozen Poiseuille flow
    assert any(r.startswith("steady flow: the fluid is frozen") for r in advise(Scene.from_dict(data)).recommendations)
    thawed = copy.deepcopy(data)
    thawed["fluid"]["frozen"] = False
    line = [r for r in advise(Scene.from_dict(thawed)).recommendations if r.startswith("steady flow")]
    assert line and "frozen = true" in line[0]
    two_way = copy.deepcopy(scene_data("deposition"))  # twoWay coupling: the flow depends on the particles
    assert not [r for r in advise(Scene.from_dict(two_way)).recommendations if r.startswith("steady flow")]
