"""Particle-particle colloidal forces in the solver (physics.md, Sphere-sphere forces).

Real cases, real solver.  Two 1 um spheres, gravity off, in a 40 um box
whose walls are beyond the 10 d cutoff, start a little inside or outside
their secondary minimum and come to rest where the sphere-sphere
F_vdw + F_edl vanishes, pycolloid.physics.pair_resting_separation, to 1e-4
(in fact to ~1e-11 at 0.01 M and ~1e-6 at 0.001 M) for several model pairs;
a mobile sphere rests there beside an adsorbed one, which does not move.  The
pair forces are equal and opposite (three unequal spheres in near vacuum:
total momentum stays zero to round-off).  Off (the default) the particles
feel nothing of each other; Czarnecki with particleParticle is refused.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile
from pycolloid import physics as p
from pycolloid.casegen import write_case
from pycolloid.errors import SceneError
from pycolloid.foamenv import run_tool
from pycolloid.results import load_case
from pycolloid.scene import Scene

pytestmark = pytest.mark.solver

L, D, RHO_P = 40e-6, 1e-6, 1050.0
CENTRE = np.array([L / 2, L / 2 + 1e-7, L / 2 + 2e-7])  # off the mesh's cell faces
CLOUD = "colloidCloud"


def pair_scene(vdw: str, edl: str, concentration: float, gap: float, dt: float, steps: int, *,
               particle_particle: bool | None = True, rho: float = 1000.0,
               particles: list[dict[str, Any]] | None = None) -> dict[str, Any]:
    """Two spheres of diameter D a surface gap apart along x about the box centre (x = L/2)."""
    zp, zw = p.zeta_potentials(concentration)
    half = 0.5 * (D + gap)
    physics: dict[str, Any] = {"van_der_waals": vdw, "double_layer": edl}
    if particle_particle is not None:
        physics["particle_particle"] = particle_particle
    return {
        "geometry": {"kind": "box", "lengths": [L] * 3},
        "mesh": {"cells": [2, 2, 2]},
        "fluid": {"nu": 0.9e-6, "rho": rho, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": RHO_P, "list": particles or [
            {"position": (CENTRE - [half, 0, 0]).tolist(), "diameter": D},
            {"position": (CENTRE + [half, 0, 0]).tolist(), "diameter": D},
        ]},
        "physics": physics,
        "colloidal": {"hamaker": p.HAMAKER_DEFAULT, "concentration": concentration,
                      "zeta_particle": zp, "zeta_wall": zw},
        "run": {"dt": dt, "end_time": steps * dt, "write_interval": steps},
    }


def run(scene: dict[str, Any], case: Path, adsorbed: list[int] | None = None) -> list[Any]:
    """Write, mesh and run the case; the particles (sorted by id) at every written time."""
    write_case(Scene.from_dict(scene), case)
    if adsorbed is not None:
        foamfile.write_lagrangian_field(case / "0" / "lagrangian" / CLOUD / "adsorbed", np.array(adsorbed),
                                        foam_class="labelField")
    run_tool(["blockMesh"], case, "blockMesh")
    run_tool(["colloidalFoam"], case, "colloidalFoam")
    res = load_case(case)
    return [res[i].sorted_by_id() for i in range(len(res.times))]


def gap(particles: Any) -> float:
    x = particles.positions
    return float(np.linalg.norm(x[1] - x[0]) - 0.5 * (particles.d[0] + particles.d[1]))


def last_time(case: Path) -> Path:
    """The latest written time folder."""
    times = [(float(q.name), q) for q in case.iterdir() if q.name.replace(".", "").replace("e-", "").isdigit()]
    return max(times)[1]


# The relaxation time of the pair in its well is 3 pi mu d/(2 |dF/dh|): 4e-5 s at
# 0.01 M, 8e-3 s at 0.001 M; dt is well below it (the force is explicit) and
# the run ~25 of them.  Starting gaps inside and outside h*.
CASES = [
    ("Gregory", "LSA", 0.01, 1.3, 2e-6),
    ("SchenkelKitchener", "constantCharge", 0.01, 1.3, 2e-6),
    ("Gregory", "constantPotential", 0.01, 0.8, 2e-6),
    ("SchenkelKitchener", "LSA", 0.001, 1.1, 2e-4),
    ("Gregory", "constantCharge", 0.001, 0.9, 2e-4),
]


@pytest.mark.parametrize(("vdw", "edl", "concentration", "start", "dt"), CASES,
                         ids=[f"{v}-{e}-{c}" for v, e, c, _, _ in CASES])
def test_pair_rests_at_the_physics_separation(
    solver: Path, tmp_path: Path, vdw: str, edl: str, concentration: float, start: float, dt: float
) -> None:
    h_star = p.pair_resting_separation(vdw, edl, concentration=concentration)
    assert h_star is not None
    steps = 500
    times = run(pair_scene(vdw, edl, concentration, start * h_star, dt, steps), tmp_path / "pair")
    assert gap(times[0]) == pytest.approx(start * h_star, rel=1e-9)
    end = times[-1]
    rel = (gap(end) - h_star) / h_star
    print(f"{vdw} + {edl} at {concentration} M: h* = {h_star:.6e} m, relative error {rel:.2e}")
    assert abs(rel) < 1e-4
    assert np.abs(end.U).max() < 1e-4 * h_star / (steps * dt)  # at rest
    # The written pair force (of the last step): equal and opposite, along x
    fp = end.extra["Fp"]
    assert np.array_equal(fp[0], -fp[1]) and fp[0][0] != 0.0
    assert np.abs(fp[:, 1:]).max() <= 1e-12 * abs(fp[0][0])


def test_mobile_sphere_rests_beside_an_adsorbed_one(solver: Path, tmp_path: Path) -> None:
    """An adsorbed sphere is part of the surface: it exerts the force but does not move."""
    h_star = p.pair_resting_separation("Gregory", "LSA", concentration=0.01)
    assert h_star is not None
    times = run(pair_scene("Gregory", "LSA", 0.01, 1.3 * h_star, 2e-6, 500), tmp_path / "adsorbed", adsorbed=[1, 0])
    assert np.abs(times[-1].positions[0] - times[0].positions[0]).max() < 1e-15 * L  # round-off of the output
    assert np.all(times[-1].U[0] == 0.0) and times[-1].adsorbed[0] and not times[-1].adsorbed[1]
    rel = (gap(times[-1]) - h_star) / h_star
    print(f"beside an adsorbed sphere: relative error {rel:.2e}")
    assert abs(rel) < 1e-4


def test_pair_forces_are_equal_and_opposite(solver: Path, tmp_path: Path) -> None:
    """Three unequal spheres (1, 1.5, 2 um) in near vacuum (no drag): total momentum stays 0."""
    h_star = p.pair_resting_separation("Gregory", "LSA", concentration=0.01)
    assert h_star is not None
    ds = [1e-6, 1.5e-6, 2e-6]
    a = np.array(ds) / 2
    c = CENTRE
    x0 = c
    x1 = c + [a[0] + a[1] + 1.2 * h_star, 0, 0]
    # The third off the line, within the cutoff of both: gap 2 h* from the first
    x2 = c + [0, a[0] + a[2] + 2 * h_star, 0]
    particles = [{"position": list(x), "diameter": d} for x, d in zip((x0, x1, x2), ds)]
    scene = pair_scene("Gregory", "LSA", 0.01, 0.0, 1e-7, 10, rho=1e-20, particles=particles)
    scene["run"]["write_interval"] = 1
    scene["colloidal"]["cutoff"] = 2.0  # the 2 um sphere's walls beyond its cutoff too
    times = run(scene, tmp_path / "momentum")
    m = RHO_P * math.pi * np.array(ds) ** 3 / 6
    moved = 0.0
    for t in times[1:]:
        momentum = (m[:, None] * t.U).sum(axis=0)
        scale = (m * np.linalg.norm(t.U, axis=1)).sum()
        assert scale > 0
        assert np.abs(momentum).max() <= 1e-13 * scale
        moved = max(moved, float(np.abs(t.positions - times[0].positions).max()))
    assert moved > 0
    print(f"momentum / sum m|u| after 10 steps: {np.abs(momentum).max() / scale:.1e}")


def test_off_by_default(solver: Path, tmp_path: Path) -> None:
    """Without particle_particle (or false) the spheres feel nothing of each other: they stay put."""
    h_star = p.pair_resting_separation("Gregory", "LSA", concentration=0.01)
    assert h_star is not None
    absent = pair_scene("Gregory", "LSA", 0.01, 1.3 * h_star, 2e-6, 20, particle_particle=None)
    write_case(Scene.from_dict(absent), tmp_path / "probe")
    assert "particleParticle" not in (tmp_path / "probe" / "constant" / "particleProperties").read_text()
    off = pair_scene("Gregory", "LSA", 0.01, 1.3 * h_star, 2e-6, 20, particle_particle=False)
    a = run(absent, tmp_path / "absent")
    b = run(off, tmp_path / "off")
    for times in (a, b):
        assert np.abs(times[-1].positions - times[0].positions).max() < 1e-15 * L  # tracking round-off
        assert np.all(times[-1].U == 0.0)
    last = last_time(tmp_path / "absent").name
    for name in ("positions", "U", "Fc"):
        path = Path(last) / "lagrangian" / CLOUD / name
        assert (tmp_path / "absent" / path).read_bytes() == (tmp_path / "off" / path).read_bytes()
    assert not (tmp_path / "absent" / last / "lagrangian" / CLOUD / "Fp").exists()
    assert "Fp" not in a[-1].extra


def test_czarnecki_with_particle_particle_is_refused(solver: Path, tmp_path: Path) -> None:
    scene = pair_scene("Gregory", "LSA", 0.01, 20e-9, 1e-6, 1)
    bad = {**scene, "physics": {**scene["physics"], "van_der_waals": "Czarnecki"}}
    with pytest.raises(SceneError, match=r"particle_particle.*Czarnecki.*Gregory"):
        Scene.from_dict(bad)
    nothing = {**scene, "physics": {"particle_particle": True}}
    with pytest.raises(SceneError, match=r"particle_particle.*no colloidal force model"):
        Scene.from_dict(nothing)
    # The solver refuses it too (a hand-edited case)
    case = tmp_path / "czarnecki"
    write_case(Scene.from_dict(scene), case)
    props = case / "constant" / "particleProperties"
    props.write_text(props.read_text().replace("vanDerWaals     Gregory;", "vanDerWaals     Czarnecki;"))
    run_tool(["blockMesh"], case, "blockMesh")
    proc = run_tool(["colloidalFoam"], case, "colloidalFoam", check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in proc.stdout
    for word in ("particleParticle", "Czarnecki", "none", "Gregory", "SchenkelKitchener"):
        assert word in proc.stdout
