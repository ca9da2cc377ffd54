"""Importance splitting near a wall (physics.md, Importance splitting).

The solver splits a particle whose gap falls below a level into `factor` copies of a `factor`-th of its
weight and plays Russian roulette with one that climbs back out, so every weighted count keeps its mean.
Checked here: the levels follow the committor they are placed by; the clustered error of a weighted count;
bad input; and with the compiled solver, particles released in the secondary minimum of a 2.9 kT barrier
are captured as often (weighted) with splitting as without, every particle's weight is factor^-level, and
the accounting balances the copies.
"""

from __future__ import annotations

import math
import sys
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid.casegen import write_case
from pycolloid.errors import SceneError
from pycolloid.foamenv import run_tool
from pycolloid.foamfile import read_foam_file
from pycolloid.physics.deposition import wall_capture_probability, with_concentration
from pycolloid.results import load_case
from pycolloid.scene import Scene
from pycolloid.splitting import WeightedCount, barrier_levels, committor, weighted_count

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_substepping import well_scene  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RADIUS = 2.5e-7


def attachment_scene(concentration: float) -> Scene:
    return with_concentration(Scene.from_toml(ROOT / "cases" / "attachment" / "scene.toml"), concentration)


@pytest.mark.parametrize("concentration", [0.035, 0.03, 0.028])
def test_levels_follow_the_committor(concentration: float) -> None:
    """The k-th level from the barrier is where the committor is 4^-(k+1) (its grid: 1e-3 of the range in h);
    the committor is 1/2 near the barrier's top and falls monotonically towards the well."""
    scene = attachment_scene(concentration)
    levels = barrier_levels(scene, 1024)
    assert levels is not None and levels.factor == 4
    assert levels.inner <= levels.outer
    q_inner, q_outer = committor(scene, np.array([levels.inner, levels.outer]))
    assert q_inner == pytest.approx(4.0**-2, rel=0.05)
    assert q_outer == pytest.approx(4.0 ** -(levels.count + 1), rel=0.05)
    h = np.linspace(1.8e-9, 6e-9, 200)
    q = committor(scene, h)
    assert np.all(np.diff(q) <= 0)
    assert committor(scene, np.array([1.745e-9]))[0] == pytest.approx(0.5, abs=0.1)


def test_no_levels_without_a_barrier() -> None:
    assert barrier_levels(attachment_scene(0.1), 1024) is None
    assert barrier_levels(attachment_scene(0.03), 1.0) is None


def test_weighted_count_clusters_by_ancestor() -> None:
    """Copies of one ancestor are correlated: the variance is the sum of each ancestor's squared total."""
    keys = np.array([1, 1, 1, 1, 2, 3])
    w = np.array([0.25, 0.25, 0.25, 0.25, 1.0, 0.5])
    c = weighted_count(keys, w)
    assert c == WeightedCount(2.5, math.sqrt(1.0 + 1.0 + 0.25), 6, 3)
    plain = weighted_count(np.arange(100))
    assert plain.total == 100 and plain.error == pytest.approx(10.0)  # Poisson's sqrt(N)


def _scene_with(physics: dict[str, Any]) -> dict[str, Any]:
    data = tomllib.loads((ROOT / "cases" / "attachment" / "scene.toml").read_text())
    data["physics"].update(physics)
    return data


@pytest.mark.parametrize("physics, needle", [
    ({"splitting": True, "splitting_outer": 2e-9, "splitting_inner": 3e-9}, "splitting_inner"),
    ({"splitting": True, "splitting_levels": 1}, "one level has one gap"),
    ({"splitting": True, "splitting_factor": 1}, "splitting_factor"),
    ({"splitting": True, "splitting_outer": -1e-9}, "splitting_outer"),
    ({"splitting": True, "brownian": False}, "without Brownian motion they stay identical"),
    ({"splitting": True, "collision": "hardSphere"}, "(on: collision)"),
    ({"splitting": True, "splitting_levels": 2.5}, "splitting_levels"),
])
def test_bad_splitting_input_is_refused(physics: dict[str, Any], needle: str) -> None:
    with pytest.raises(SceneError) as err:
        Scene.from_dict(_scene_with(physics), source="scene.toml")
    assert needle in str(err.value)
    assert "physics.splitting" in str(err.value)


def test_splitting_is_written_only_when_on(tmp_path: Path) -> None:
    write_case(Scene.from_dict(_scene_with({})), tmp_path / "off")
    _, off = read_foam_file(tmp_path / "off" / "constant" / "particleProperties")
    assert "splitting" not in off
    on = _scene_with({"splitting": True, "splitting_outer": 3e-9, "splitting_inner": 2e-9,
                      "splitting_levels": 3, "splitting_factor": 4})
    write_case(Scene.from_dict(on), tmp_path / "on")
    _, d = read_foam_file(tmp_path / "on" / "constant" / "particleProperties")
    assert d["splitting"] == {"active": True, "outer": 3e-9, "inner": 2e-9, "levels": 3, "factor": 4}


def _run_well(tmp_path: Path, name: str, split: bool) -> tuple[Any, dict[str, Any], int]:
    """300 particles at rest in the secondary minimum of the 0.037 M wall (2.9 kT barrier), 1 s."""
    data = well_scene(300, 0.0, steps=1000)
    data["colloidal"]["concentration"] = 0.037
    factor = 0
    if split:
        levels = barrier_levels(Scene.from_dict(data), 64, radius=RADIUS)
        assert levels is not None
        data["physics"].update(levels.physics_keys())
        factor = levels.factor
    case = tmp_path / name
    write_case(Scene.from_dict(data), case)
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    last = load_case(case)[-1]
    end = sorted((p for p in case.iterdir() if p.name.replace(".", "").isdigit()), key=lambda p: float(p.name))[-1]
    _, accounting = read_foam_file(end / "uniform" / "lagrangian" / "colloidCloud" / "particleAccounting")
    return last, accounting, factor


@pytest.mark.solver
def test_splitting_is_unbiased_and_keeps_every_weight(solver: Path, tmp_path: Path) -> None:
    plain, plain_acc, _ = _run_well(tmp_path, "plain", False)
    split, acc, factor = _run_well(tmp_path, "split", True)
    p = weighted_count(plain.key[plain.adsorbed])
    w = split.extra["weight"]
    s = weighted_count(split.key[split.adsorbed], w[split.adsorbed])
    assert p.total > 40  # enough captures for the comparison (about 90 expected)
    assert abs(s.total - p.total) <= 3 * math.hypot(s.error, p.error), (s, p)
    # ... and both are the Smoluchowski solution's share (docs/deposition_theory.md, Capture from a secondary
    # minimum): 0.301 of the 300 by 1 s
    well = well_scene(300, 0.0, steps=1000)
    well["colloidal"]["concentration"] = 0.037
    P = float(wall_capture_probability(Scene.from_dict(well), 6e-9, [1.0])[0])
    binomial = math.sqrt(300 * P * (1 - P))
    assert abs(p.total - 300 * P) <= 3 * binomial, (p, 300 * P)
    assert abs(s.total - 300 * P) <= 3 * math.hypot(s.error, binomial), (s, 300 * P)
    # Copies were made and culled, and shared their ancestors
    assert s.events > s.ancestors
    assert acc["split"] > 0 and acc["culled"] > 0
    assert acc["initial"] + acc["injected"] + acc["split"] == acc["inDomain"] + acc["exited"] + acc["culled"]
    assert acc["inDomain"] == len(split)
    assert plain_acc.get("split", 0) == 0 and "weight" not in plain.extra
    # Weight and level go together: w = factor^-level for every particle, mobile or adsorbed
    np.testing.assert_allclose(w * float(factor) ** split.extra["level"], 1.0, rtol=1e-12)
    # Every copy's ancestor is one of the 300 originals (the plain run has the same ids)
    assert set(split.key.tolist()) <= set(plain.key.tolist())


@pytest.mark.solver
def test_parking_the_adsorbed_particles_changes_no_result(solver: Path, tmp_path: Path) -> None:
    """The solver takes adsorbed particles out of the step's loops (colloidCloud::parkAdsorbed) and puts them
    back for every write: bit-identical to keeping them (particleProperties parkAdsorbed false) at every write,
    the adsorbed copies of a split run included.  300 particles in the 0.037 M well, 0.3 s, written every 0.1 s
    (so parked particles are written, put back and parked again)."""
    runs = {}
    for park in ("true", "false"):
        data = well_scene(300, 0.0, steps=300)
        data["colloidal"]["concentration"] = 0.037
        data["run"]["write_interval"] = 100 * data["run"]["dt"]
        levels = barrier_levels(Scene.from_dict(data), 64, radius=RADIUS)
        assert levels is not None
        data["physics"].update(levels.physics_keys())
        case = tmp_path / f"park-{park}"
        write_case(Scene.from_dict(data), case)
        path = case / "constant" / "particleProperties"
        path.write_text(path.read_text() + f"\nparkAdsorbed {park};\n")
        run_tool(["blockMesh"], case, "blockMesh")
        run_tool(["colloidalFoam"], case, "colloidalFoam")
        runs[park] = load_case(case)
    assert len(runs["true"]) == len(runs["false"]) == 4  # 0, 0.1, 0.2, 0.3 s
    for i in range(1, 4):  # (0: the seeded particles)
        parked, kept = runs["true"][i], runs["false"][i]
        order_p = np.lexsort((parked.extra["branch"], parked.key))
        order_k = np.lexsort((kept.extra["branch"], kept.key))
        assert np.array_equal(parked.key[order_p], kept.key[order_k])
        assert np.array_equal(parked.positions[order_p], kept.positions[order_k])
        assert np.array_equal(parked.U[order_p], kept.U[order_k])
        assert np.array_equal(parked.adsorbed[order_p], kept.adsorbed[order_k])
        assert np.array_equal(parked.extra["weight"][order_p], kept.extra["weight"][order_k])
    last = runs["true"][-1]
    assert int(last.adsorbed.sum()) > 50  # the parking was exercised: adsorbed copies by 0.3 s
