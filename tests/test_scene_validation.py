"""Scene validation: every bad scene is refused with a message naming the file,
the key path, the value and what is accepted, and nothing is written."""

from __future__ import annotations

import copy
import json
import math
import re
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid.casegen import new_case
from pycolloid.errors import SceneError
from pycolloid.scene import Scene

# A valid scene: a 100 um closed box with four particles.
BASE: dict[str, Any] = {
    "seed": 3,
    "geometry": {"kind": "box", "lengths": [100e-6, 100e-6, 100e-6]},
    "mesh": {"cells": [4, 4, 4]},
    "fluid": {"nu": 0.9e-6, "rho": 1000.0},
    "particles": {
        "rho_p": 1050.0,
        "list": [
            {"position": [20e-6, 20e-6, 20e-6], "diameter": 1e-6},
            {"position": [40e-6, 20e-6, 20e-6], "diameter": 1e-6, "velocity": [0.0, 0.0, 1e-3]},
            {"position": [60e-6, 20e-6, 20e-6], "diameter": 2e-6},
            {"position": [80e-6, 20e-6, 20e-6], "diameter": 1e-6},
        ],
    },
    "walls": {"e": 1.0, "mu": 0.0},
    "physics": {"van_der_waals": "Gregory", "double_layer": "LSA"},
    "colloidal": {"hamaker": 0.91e-20, "concentration": 0.01, "zeta_particle": -0.02, "zeta_wall": -0.023},
    "run": {"dt": 1e-4, "end_time": 0.01, "write_interval": 10},
}

CHANNEL: dict[str, Any] = {
    "geometry": {"kind": "channel", "lengths": [1e-3, 0.1e-3, 0.1e-3]},
    "mesh": {"cells": [10, 4, 2]},
    "fluid": {"nu": 0.9e-6, "rho": 1000.0, "inlet_velocity": 0.01},
    "particles": {"rho_p": 1050.0},
    "injection": {"model": "perStep", "end": 0.01, "box_min": [1e-5, 1e-5, 1e-5],
                  "box_max": [5e-5, 9e-5, 9e-5], "count_mean": 1, "diameter_mean": 1e-6},
    "run": {"dt": 1e-4, "end_time": 0.01},
}


# --- a minimal TOML writer for the test scenes --------------------------------


def _value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float) and math.isnan(v):
        return "nan"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list) and all(isinstance(x, dict) for x in v) and v:
        return "[" + ", ".join("{" + ", ".join(f"{k} = {_value(x)}" for k, x in d.items()) + "}" for d in v) + "]"
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(v)


def to_toml(scene: dict[str, Any]) -> str:
    lines = [f"{k} = {_value(v)}" for k, v in scene.items() if not isinstance(v, dict)]
    for name, table in scene.items():
        if isinstance(table, dict):
            lines.append(f"\n[{name}]")
            lines += [f"{k} = {_value(v)}" for k, v in table.items()]
    return "\n".join(lines) + "\n"


def _parts(path: str) -> list[str | int]:
    out: list[str | int] = []
    for part in path.split("."):
        m = re.fullmatch(r"(\w+)\[(\d+)\]", part)
        out += [m.group(1), int(m.group(2))] if m else [part]
    return out


def with_(base: dict[str, Any], **changes: Any) -> dict[str, Any]:
    """A copy of base with keys set (path "a.b[2].c" written as a__b_2__c) or deleted (value DELETE)."""
    scene = copy.deepcopy(base)
    for key, value in changes.items():
        path = _parts(re.sub(r"_(\d+)__", r"[\1].", key).replace("__", "."))
        node: Any = scene
        for part in path[:-1]:
            node = node[part] if isinstance(part, int) or part in node else node.setdefault(part, {})
        if value is DELETE:
            del node[path[-1]]
        else:
            node[path[-1]] = value
    return scene


DELETE = object()


def refuse(tmp_path: Path, scene: dict[str, Any] | str) -> str:
    """Write scene.toml, run new_case, expect SceneError; check nothing was created; return the message."""
    scene_file = tmp_path / "scene.toml"
    scene_file.write_text(scene if isinstance(scene, str) else to_toml(scene))
    before = sorted(tmp_path.rglob("*"))
    with pytest.raises(SceneError) as info:
        new_case(scene_file, tmp_path / "out" / "case")
    assert sorted(tmp_path.rglob("*")) == before, "a refused scene must not create files or folders"
    message = str(info.value)
    for line in message.splitlines()[1:]:
        assert line.strip().startswith(str(scene_file)), f"line does not name the file: {line}"
    return message


def test_base_scenes_are_valid(tmp_path: Path) -> None:
    for i, base in enumerate((BASE, CHANNEL)):
        (tmp_path / f"s{i}.toml").write_text(to_toml(base))
        new_case(tmp_path / f"s{i}.toml", tmp_path / f"case{i}")
        assert (tmp_path / f"case{i}" / "system" / "controlDict").is_file()


# Each entry: (id, scene, fragments the message must contain)
BAD: list[tuple[str, dict[str, Any], list[str]]] = [
    ("unknown top key", with_(BASE, geometri={"kind": "box"}),
     ["geometri = {kind = \"box\"}", "unknown key", 'did you mean "geometry"', "keys description, seed, geometry"]),
    ("unknown section key", with_(BASE, fluid__nuu=1e-6),
     ["fluid.nuu = 1e-06", 'did you mean "nu"', "keys nu, rho, gravity"]),
    ("missing table", with_(BASE, run=DELETE),
     ["run: required table is missing", "a [run] table with keys dt"]),
    ("missing key", with_(BASE, run__dt=DELETE),
     ["run.dt: required key is missing", "a number > 0 [s]"]),
    ("geometry kind", with_(BASE, geometry__kind="sphere"),
     ['geometry.kind = "sphere"', '"box" | "channel"']),
    ("negative length", with_(BASE, geometry__lengths=[1e-4, -1e-4, 1e-4]),
     ["geometry.lengths = [0.0001, -0.0001, 0.0001]", "each must be > 0", "[3 numbers > 0] [m]"]),
    ("two lengths", with_(BASE, geometry__lengths=[1e-4, 1e-4]),
     ["geometry.lengths = [0.0001, 0.0001]", "not a list of 3 numbers"]),
    ("zero cells", with_(BASE, mesh__cells=[4, 0, 4]),
     ["mesh.cells = [4, 0, 4]", "each must be >= 1", "[3 integers >= 1]"]),
    ("fractional cells", with_(BASE, mesh__cells=[4.5, 4, 4]),
     ["mesh.cells = [4.5, 4, 4]", "not a list of 3 integers"]),
    ("negative grading", with_(BASE, mesh__grading=[1, -2, 1]),
     ["mesh.grading = [1, -2, 1]", "each must be > 0"]),
    ("zero viscosity", with_(BASE, fluid__nu=0.0),
     ["fluid.nu = 0.0", "must be > 0", "a number > 0 [m^2/s]"]),
    ("string density", with_(BASE, fluid__rho="water"),
     ['fluid.rho = "water"', "not a number", "a number > 0 [kg/m^3]"]),
    ("boolean viscosity", with_(BASE, fluid__nu=True),
     ["fluid.nu = true", "not a number"]),
    ("negative particle density", with_(BASE, particles__rho_p=-1050.0),
     ["particles.rho_p = -1050.0", "must be > 0"]),
    ("negative diameter", with_(BASE, particles__list_3__diameter=-1e-6),
     ["particles.list[3].diameter = -1e-06", "must be > 0", "a number > 0 [m]"]),
    ("nan velocity", with_(BASE, particles__list_1__velocity=[float("nan"), 0.0, 0.0]),
     ["particles.list[1].velocity = [nan, 0.0, 0.0]", "not finite"]),
    ("particle outside", with_(BASE, particles__list_2__position=[60e-6, 20e-6, 120e-6]),
     ["particles.list[2].position = [6e-05, 2e-05, 0.00012]", "outside the domain", "strictly inside the domain"]),
    ("particle through wall", with_(BASE, particles__list_0__position=[20e-6, 20e-6, 0.4e-6]),
     ["particles.list[0].position = [2e-05, 2e-05, 4e-07]", "crosses wall 'zmin'",
      "centre more than one radius from every wall (z > 5e-07)"]),
    ("particle touching wall", with_(BASE, particles__list_0__position=[99.5e-6, 20e-6, 20e-6]),
     ["particles.list[0].position = [9.95e-05, 2e-05, 2e-05]", "touches or crosses wall 'xmax'", "x < 9.95e-05"]),
    ("particles overlap", with_(BASE, particles__list_3__position=[61.2e-6, 20e-6, 20e-6]),
     ["particles.list[2].position = [6e-05, 2e-05, 2e-05]", "overlaps particles.list[3].position",
      "sum of radii 1.5e-06 m", "centres at least (d_i + d_j)/2 apart"]),
    ("particle key typo", with_(BASE, particles__list_1__diametre=1e-6),
     ["particles.list[1].diametre = 1e-06", 'did you mean "diameter"', "keys position, diameter, velocity"]),
    ("short position", with_(BASE, particles__list_0__position=[1e-5, 1e-5]),
     ["particles.list[0].position = [1e-05, 1e-05]", "not a list of 3 numbers", "[x, y, z] [m]"]),
    ("restitution above one", with_(BASE, walls__e=1.5),
     ["walls.e = 1.5", "must be >= 0 and <= 1", "a number >= 0 and <= 1"]),
    ("negative friction", with_(BASE, walls__mu=-0.1),
     ["walls.mu = -0.1", "must be >= 0 and <= 1"]),
    ("vdw case", with_(BASE, physics__van_der_waals="gregory"),
     ['physics.van_der_waals = "gregory"', 'did you mean "Gregory"', '"none" | "Gregory" | "SchenkelKitchener" | "Czarnecki"']),
    ("edl name", with_(BASE, physics__double_layer="DLVO"),
     ['physics.double_layer = "DLVO"', '"none" | "constantCharge" | "constantPotential" | "LSA"']),
    ("collision name", with_(BASE, physics__collision="soft"),
     ['physics.collision = "soft"', '"none" | "hardSphere"']),
    ("coupling name", with_(BASE, physics__coupling="two-way"),
     ['physics.coupling = "two-way"', 'did you mean "twoWay"', '"oneWay" | "twoWay"']),
    ("adsorption not bool", with_(BASE, physics__adsorption="yes"),
     ['physics.adsorption = "yes"', "not a boolean", "true or false"]),
    ("zero concentration", with_(BASE, colloidal__concentration=0.0),
     ["colloidal.concentration = 0.0", "must be > 0", "a number > 0 [mol/L]"]),
    ("missing hamaker", with_(BASE, colloidal__hamaker=DELETE),
     ["colloidal.hamaker: required key is missing", "a number > 0 [J]"]),
    ("zeta in mV", with_(BASE, colloidal__zeta_wall=-23.0),
     ["colloidal.zeta_wall = -23.0", "must be > -1 and < 1", "[V]"]),
    ("zero dt", with_(BASE, run__dt=0.0),
     ["run.dt = 0.0", "must be > 0", "a number > 0 [s]"]),
    ("end before start", with_(BASE, run__start_time=0.02),
     ["run.end_time = 0.01", "must be later than start_time = 0.02", "a number > 0.02 [s]"]),
    ("dt longer than run", with_(BASE, run__dt=0.1),
     ["run.dt = 0.1", "longer than the run", "a number in (0, 0.01] [s]"]),
    ("zero write interval", with_(BASE, run__write_interval=0),
     ["run.write_interval = 0", "must be >= 1", "an integer >= 1"]),
    ("write format", with_(BASE, run__write_format="text"),
     ['run.write_format = "text"', '"ascii" | "binary"']),
    ("negative seed", with_(BASE, seed=-1),
     ["seed = -1", "must be >= 0", "an integer >= 0"]),
    ("lonely cyclic", with_(BASE, geometry__patches={"xmin": "cyclic"}),
     ['geometry.patches.xmin = "cyclic"', "cyclic faces come in pairs", 'xmin = "cyclic" and xmax = "cyclic"']),
    ("patch role", with_(BASE, geometry__patches={"zmax": "symmetry"}),
     ['geometry.patches.zmax = "symmetry"', '"wall" | "inlet" | "outlet" | "cyclic"']),
    ("inlet without outlet", with_(BASE, geometry__patches={"xmin": "inlet"}, fluid__inlet_velocity=0.01),
     ["geometry.patches = {xmin = \"inlet\"", "an inlet needs an outlet", 'role "outlet"']),
    ("inlet velocity without inlet", with_(BASE, fluid__inlet_velocity=0.01),
     ["fluid.inlet_velocity = 0.01", "the domain has no inlet patch"]),
    ("channel without inlet velocity", with_(CHANNEL, fluid__inlet_velocity=DELETE),
     ["fluid.inlet_velocity: required key is missing", "a speed > 0 [m/s]"]),
    ("inlet velocity outwards", with_(CHANNEL, fluid__inlet_velocity=[-0.01, 0.0, 0.0]),
     ["fluid.inlet_velocity = [-0.01, 0.0, 0.0]", "does not point into the domain"]),
    ("channel patches", with_(CHANNEL, geometry__patches={"xmin": "wall"}),
     ['geometry.patches = {xmin = "wall"}', "a channel's patches are fixed"]),
    ("injection model", with_(CHANNEL, injection__model="poissons"),
     ['injection.model = "poissons"', 'did you mean "poisson"', '"none" | "perStep" | "poisson"']),
    ("injection box outside", with_(CHANNEL, injection__box_max=[5e-5, 2e-4, 9e-5]),
     ["injection.box_max = [5e-05, 0.0002, 9e-05]", "leaves the domain", "a point in [0, 5e-07, 0] .. [0.001, 9.95e-05, 0.0001] [m]"]),
    ("injection box inverted", with_(CHANNEL, injection__box_max=[5e-6, 9e-5, 9e-5]),
     ["injection.box_max = [5e-06, 9e-05, 9e-05]", "below box_min", "box_max >= box_min"]),
    ("injection ends before start", with_(CHANNEL, injection__start=0.005, injection__end=0.002),
     ["injection.end = 0.002", "must be later than start = 0.005"]),
    ("poisson without rate", with_(CHANNEL, injection__model="poisson"),
     ["injection.rate: required key is missing", "a number > 0 [particles/s]"]),
    ("simple decomposition", with_(BASE, parallel={"n_procs": 4, "method": "simple", "n": [2, 1, 1]}),
     ["parallel.n = [2, 1, 1]", "the product 2 differs from n_procs = 4", "three integers whose product is 4"]),
]


@pytest.mark.parametrize("scene, fragments", [pytest.param(s, f, id=i) for i, s, f in BAD])
def test_bad_scene_is_refused(tmp_path: Path, scene: dict[str, Any], fragments: list[str]) -> None:
    message = refuse(tmp_path, scene)
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in:\n{message}"


def test_bad_scene_ids_are_distinct() -> None:
    ids = [i for i, _, _ in BAD]
    assert len(ids) == len(set(ids)) >= 25


def test_all_problems_are_reported_together(tmp_path: Path) -> None:
    scene = with_(BASE, fluid__nu=-1.0, walls__e=2.0, run__dt=0.0, physics__collision="x",
                  particles__list_0__diameter=0.0)
    message = refuse(tmp_path, scene)
    assert message.splitlines()[0] == f"{tmp_path / 'scene.toml'}: 5 problems in the scene:"
    for key in ("fluid.nu", "walls.e", "run.dt", "physics.collision", "particles.list[0].diameter"):
        assert key in message


def test_invalid_toml_names_the_file(tmp_path: Path) -> None:
    message = refuse(tmp_path, "[geometry\nkind = 'box'\n")
    assert message.startswith(f"{tmp_path / 'scene.toml'}: not valid TOML")


def test_missing_scene_file(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match="cannot read the scene"):
        new_case(tmp_path / "nope.toml", tmp_path / "case")
    assert list(tmp_path.iterdir()) == []


def test_from_dict_names_its_source() -> None:
    with pytest.raises(SceneError) as info:
        Scene.from_dict(with_(BASE, walls__e=-1.0), source="my-scene")
    assert "  my-scene: walls.e = -1.0" in str(info.value)


def test_column_form_lengths_must_agree() -> None:
    scene = with_(BASE, particles={"rho_p": 1050.0, "positions": np.full((3, 3), 5e-5), "diameters": [1e-6, 1e-6]})
    with pytest.raises(SceneError) as info:
        Scene.from_dict(scene)
    assert "particles.diameters = [1e-06, 1e-06]: not an array of N numbers with N = 3" in str(info.value)


def test_list_and_columns_are_exclusive() -> None:
    scene = with_(BASE, particles__positions=[[5e-5, 5e-5, 5e-5]])
    with pytest.raises(SceneError, match="give the particles in one form only"):
        Scene.from_dict(scene)


def test_many_bad_particles_are_summarised() -> None:
    n = 500
    positions = np.column_stack([np.linspace(10e-6, 90e-6, n), np.full(n, 50e-6), np.full(n, 0.1e-6)])
    scene = with_(BASE, particles={"rho_p": 1050.0, "positions": positions, "diameters": 1e-6})
    with pytest.raises(SceneError) as info:
        Scene.from_dict(scene)
    message = str(info.value)
    assert "particles.positions[0] = [1e-05, 5e-05, 1e-07]" in message
    assert f"and {n - 10} more particles" in message
    assert len(message.splitlines()) < 20


# --- valid scenes ------------------------------------------------------------------


def test_defaults_and_derived_values() -> None:
    s = Scene.from_dict(BASE)
    assert s.seed == 3 and s.geometry.origin == (0.0, 0.0, 0.0)
    assert s.fluid.gravity == (0.0, 0.0, -9.81)
    assert s.physics.coupling == "oneWay" and s.physics.H0 == 0.002
    assert s.colloidal.T == 298.15 and s.colloidal.force_limit is None
    assert s.run.write_control == "timeStep" and s.run.write_precision == 17
    assert len(s.particles) == 4 and s.particles.velocities[1, 2] == 1e-3
    c = Scene.from_dict(CHANNEL)
    assert c.fluid.inlet_velocity == (0.01, 0.0, 0.0)
    assert c.fluid.gravity == (0.0, -9.81, 0.0)  # towards the channel's bottom wall
    assert [p.name for p in c.geometry.patches] == ["inlet", "outlet", "bottom", "top", "front", "back"]
    assert c.injection is not None and c.injection.rate == 0.0


def test_colloidal_properties_of_unused_models_are_not_required() -> None:
    scene = with_(BASE, physics={"van_der_waals": "Gregory"}, colloidal={"hamaker": 1e-20})
    assert Scene.from_dict(scene).colloidal.hamaker == 1e-20
    assert Scene.from_dict(with_(BASE, physics=DELETE, colloidal=DELETE)).physics.colloidal_on is False


def test_touching_particles_are_allowed() -> None:
    # physics.md, Particle collisions: a collision needs centres closer than (d1 + d2)/2; touching is not an overlap.
    scene = with_(BASE, particles__list_3__position=[61.5e-6, 20e-6, 20e-6])
    assert len(Scene.from_dict(scene).particles) == 4


def test_large_cloud_validates_quickly() -> None:
    n = 100_000
    side = round(n ** (1 / 3)) + 1
    grid = np.stack(np.meshgrid(*[np.arange(side)] * 3, indexing="ij"), -1).reshape(-1, 3)[:n]
    positions = (grid + 0.5) * (1e-3 / side)
    scene = with_(BASE, geometry__lengths=[1e-3] * 3,
                  particles={"rho_p": 1050.0, "list": [{"position": p, "diameter": 1e-6} for p in positions.tolist()]})
    start = time.perf_counter()
    assert len(Scene.from_dict(scene).particles) == n
    assert time.perf_counter() - start < 10  # generous: ~0.3 s measured; catches accidental O(N^2)
    scene["particles"]["list"][77_777]["position"] = scene["particles"]["list"][77_776]["position"]
    with pytest.raises(SceneError, match=r"particles\.list\[77776\]\.position .* overlaps particles\.list\[77777\]"):
        Scene.from_dict(scene)


def test_the_documented_example_is_valid() -> None:
    import tomllib

    text = (Path(__file__).resolve().parents[1] / "docs" / "scenes.md").read_text()
    example = re.search(r"## Annotated example.*?```toml\n(.*?)```", text, re.DOTALL)
    assert example is not None
    scene = Scene.from_dict(tomllib.loads(example.group(1)), source="docs/scenes.md")
    assert scene.geometry.kind == "channel" and len(scene.particles) == 1 and scene.injection is not None


# --- particles.file: large clouds as data ------------------------------------------


def _with_cloud_file(tmp_path: Path, name: str, text: str | None = None, array: np.ndarray | None = None) -> dict[str, Any]:
    if array is not None:
        np.save(tmp_path / name, array)
    elif text is not None:
        (tmp_path / name).write_text(text)
    return with_(BASE, particles={"rho_p": 1050.0, "file": name})


def test_cloud_file_csv_and_npy(tmp_path: Path) -> None:
    scene = _with_cloud_file(tmp_path, "cloud.csv", "# x,y,z,d,ux,uy,uz\n1e-5,1e-5,1e-5,1e-6,0,0,0.5\n2e-5,1e-5,1e-5,2e-6,0,0,0\n")
    (tmp_path / "scene.toml").write_text(to_toml(scene))
    s = Scene.from_toml(tmp_path / "scene.toml")  # the file is found next to the scene
    assert s.particles.diameters.tolist() == [1e-6, 2e-6] and s.particles.velocities[0, 2] == 0.5
    scene = _with_cloud_file(tmp_path, "cloud.npy", array=np.array([[5e-5, 5e-5, 5e-5, 1e-6]]))
    (tmp_path / "s2.toml").write_text(to_toml(scene))
    assert len(Scene.from_toml(tmp_path / "s2.toml").particles) == 1


def test_cloud_file_rows_are_checked(tmp_path: Path) -> None:
    scene = _with_cloud_file(tmp_path, "cloud.txt", "1e-5 1e-5 1e-5 1e-6\n2e-5 1e-5 1e-5 1e-6\n3e-5 1e-5 1e-5 -1e-6\n")
    message = refuse(tmp_path, scene)
    assert "particles.file[2].diameter = -1e-06: must be > 0; accepted: a number > 0 [m]" in message


def test_cloud_file_with_wrong_columns(tmp_path: Path) -> None:
    message = refuse(tmp_path, _with_cloud_file(tmp_path, "cloud.txt", "1 2 3 4 5\n"))
    assert 'particles.file = "cloud.txt": holds an array of shape (1, 5)' in message
    assert "rows x y z d, or x y z d ux uy uz" in message


def test_missing_cloud_file(tmp_path: Path) -> None:
    message = refuse(tmp_path, with_(BASE, particles={"rho_p": 1050.0, "file": "nope.csv"}))
    assert 'particles.file = "nope.csv": cannot read' in message and "No such file" in message


def test_one_cloud_form_only(tmp_path: Path) -> None:
    message = refuse(tmp_path, with_(BASE, particles__file="cloud.csv"))
    assert "particles.list = [{position = [2e-05, 2e-05, 2e-05]" in message and "give the particles in one form only" in message
