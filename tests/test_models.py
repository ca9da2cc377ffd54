"""pycolloid.models held against the compiled solver, and what is generated from it.

Against the solver: with `InfoSwitches { writeOptionalEntries 1; }` OpenFOAM
v1912 prints every key read with a default that the dictionary did not
give ("Dictionary: <case>/constant/particleProperties.colloidal Entry: cutoff
Default: 10").  A particleProperties holding only the required keys then
lists the keys each selected model reads and their C++ defaults: they must
be the registry's, name for name and value for value.  A key the registry
calls required is refused by the solver when missing; an unknown model name
makes the solver list its run-time selection table, which must be the
registry's model names; the sphere-sphere flag is the C++ hasSphereSphere.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path
from typing import Any

import pytest

from pycolloid import foamfile, models, physics, scene
from pycolloid import forcetable as ft
from pycolloid.casegen import write_case
from pycolloid.errors import SolverError
from pycolloid.foamenv import run_tool
from pycolloid.scene import Scene

ROOT = Path(__file__).resolve().parents[1]

#: Values for the required keys (any the solver accepts).
REQUIRED_VALUES = {"hamaker": 1e-20, "concentration": 0.01, "zetaParticle": -0.02, "zetaWall": -0.023,
                   "C0": -1e-3, "D0": 1e-9, "K": 1e-20, "C1": -1e-3, "D1": 1e-9, "C2": -1e-4, "D2": 1e-8}
REPORTED = re.compile(r"^Dictionary: <case>/constant/particleProperties\.(\w+) Entry: (\w+) Default: (.*)$", re.M)
BLOCKS = {b.name: b for b in models.BLOCKS}


def selections(i: int) -> dict[str, str]:
    """Run i's model of each family: every model of every family is selected in some run."""
    return {f.keyword + "@" + f.dictionary: f.names[i % len(f.names)] for f in models.FAMILIES}


N_RUNS = max(len(f.names) for f in models.FAMILIES)


def minimal_properties(chosen: dict[str, str]) -> dict[str, Any]:
    """particleProperties with only what the solver requires; a family at its default is not named."""
    body: dict[str, dict[str, Any]] = {b.name: {} for b in models.BLOCKS}
    for family in models.FAMILIES:
        name = chosen[family.keyword + "@" + family.dictionary]
        if name != family.default:
            body[family.dictionary][family.keyword] = foamfile.Word(name)
        for k in family.model(name).keys:
            if k.required:
                body[family.dictionary][k.foam] = REQUIRED_VALUES[k.foam]
    return {"rhop": 1050.0, "e": 1.0, "mu": 0.0, **body}


def expected_defaults(chosen: dict[str, str]) -> dict[tuple[str, str], Any]:
    """(dictionary, keyword) -> default of every optional key the selected models and their blocks read."""
    out: dict[tuple[str, str], Any] = {}
    for block in models.BLOCKS:
        for family in block.families:
            name = chosen[family.keyword + "@" + family.dictionary]
            if name == family.default:
                out[(block.name, family.keyword)] = family.default
            out |= {(block.name, k.foam): k.default for k in family.model(name).keys if not k.required}
        out |= {(block.name, k.foam): k.default for k in block.keys}
    # The cloud reads the colloidal T whatever the models: Brownian motion's default temperature
    out[("colloidal", "T")] = models.COLLOIDAL.key("T").default
    return out


def same(registry: Any, printed: str) -> bool:
    if isinstance(registry, bool):
        return printed == str(int(registry))
    if isinstance(registry, str):
        return printed == registry
    return float(printed) == pytest.approx(float(registry), rel=1e-12)


def tiny_case(root: Path) -> Path:
    """A 2x2x1-cell channel run for one step, reporting defaulted keys."""
    data = {
        "geometry": {"kind": "channel", "lengths": [1e-4, 1e-4, 1e-4]},
        "mesh": {"cells": [2, 2, 1]},
        "fluid": {"nu": 9e-7, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0], "inlet_velocity": 1e-3},
        "particles": {"rho_p": 1050.0},
        "run": {"dt": 1e-3, "end_time": 1e-3, "write_interval": 1},
    }
    case = write_case(Scene.from_dict(data), root)
    control = case / "system" / "controlDict"
    control.write_text(control.read_text() + "\nInfoSwitches { writeOptionalEntries 1; }\n")
    run_tool(["blockMesh"], case, "blockMesh")
    return case


@pytest.fixture(scope="module")
def reports(solver: Path, tmp_path_factory: pytest.TempPathFactory) -> list[tuple[dict[str, str], dict]]:
    """Per run: the models selected and {(dictionary, keyword): printed default}."""
    case = tiny_case(tmp_path_factory.mktemp("registry") / "case")
    out = []
    for i in range(N_RUNS):
        chosen = selections(i)
        props = case / "constant" / "particleProperties"
        foamfile.write_foam_file(props, minimal_properties(chosen), location="constant")
        log = run_tool(["colloidalFoam"], case, f"colloidalFoam{i}").stdout
        # the registry's dictionaries (collision, coupling, injection, steadyFlow are not in it yet)
        out.append((chosen, {(d, k): v.strip() for d, k, v in REPORTED.findall(log) if d in BLOCKS}))
    return out


@pytest.mark.solver
def test_every_solver_default_is_the_registry_default(reports: list[tuple[dict[str, str], dict]]) -> None:
    for chosen, printed in reports:
        expected = expected_defaults(chosen)
        assert set(printed) == set(expected), (chosen, sorted(set(printed) ^ set(expected)))
        wrong = {k: (expected[k], printed[k]) for k in expected if not same(expected[k], printed[k])}
        assert not wrong, (chosen, wrong)
    # every model of every family was run
    for family in models.FAMILIES:
        assert {c[family.keyword + "@" + family.dictionary] for c, _ in reports} == set(family.names)


def table_case(root: Path, colloidal: dict[str, Any]) -> Path:
    case = ft.write_table_case(root, colloidal)
    (case / "system" / "forceTableDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; object forceTableDict; }\n"
        "diameter 1e-6;\nh (1e-9);\n"
    )
    return case


def full_colloidal(family: models.Family, name: str) -> dict[str, Any]:
    """A colloidal dictionary selecting `name` of `family` with every key the registry says it needs."""
    block: dict[str, Any] = {family.keyword: foamfile.Word(name)}
    block |= {k.foam: REQUIRED_VALUES[k.foam] for k in family.model(name).keys if k.required}
    return block


@pytest.mark.solver
@pytest.mark.parametrize(("family", "name", "key"), [
    (f, m.name, k.foam) for f in models.COLLOIDAL.families for m in f.models for k in m.keys if k.required
])
def test_a_required_key_is_refused_when_missing(solver: Path, tmp_path: Path, family: models.Family,
                                                name: str, key: str) -> None:
    colloidal = full_colloidal(family, name)
    run_tool([ft.UTILITY], table_case(tmp_path / "ok", colloidal), "ok")  # complete: runs
    del colloidal[key]
    proc = run_tool([ft.UTILITY], table_case(tmp_path / "bad", colloidal), "bad", check=False)
    assert proc.returncode != 0
    assert f"Entry '{key}' not found in dictionary" in proc.stdout, proc.stdout[-2000:]


def valid_names(output: str, what: str) -> list[str]:
    listing = re.search(rf"Valid {what} types :\s*(\d+)\s*\(([^)]*)\)", output)
    assert listing is not None, output[-2000:]
    names = listing.group(2).split()
    assert int(listing.group(1)) == len(names)
    return names


@pytest.mark.solver
@pytest.mark.parametrize("family", models.COLLOIDAL.families, ids=lambda f: f.keyword)
def test_the_run_time_selection_table_is_the_registry(solver: Path, tmp_path: Path, family: models.Family) -> None:
    case = table_case(tmp_path / "bad", {family.keyword: foamfile.Word("noSuchModel")})
    proc = run_tool([ft.UTILITY], case, "bad", check=False)
    assert proc.returncode != 0 and f"Unknown {family.keyword} type noSuchModel" in proc.stdout
    assert sorted(valid_names(proc.stdout, family.keyword)) == sorted(family.names)


@pytest.mark.solver
@pytest.mark.parametrize("family", [f for f in models.FAMILIES if f.dictionary != "colloidal"], ids=lambda f: f.scene)
def test_the_cloud_s_selection_tables_are_the_registry(solver: Path, tmp_path: Path, family: models.Family) -> None:
    case = tiny_case(tmp_path / "c")
    props = case / "constant" / "particleProperties"
    foamfile.write_foam_file(props, {"rhop": 1050.0, "e": 1.0, "mu": 0.0,
                                     family.dictionary: {family.keyword: foamfile.Word("noSuchModel")}},
                             location="constant")
    proc = run_tool(["colloidalFoam"], case, "bad", check=False)
    assert proc.returncode != 0
    what = f"{family.dictionary} {family.keyword}"
    assert sorted(valid_names(proc.stdout, what)) == sorted(family.names)


@pytest.mark.solver
@pytest.mark.parametrize("model", models.VAN_DER_WAALS.models, ids=lambda m: m.name)
def test_the_sphere_sphere_flag_is_the_solvers(solver: Path, tmp_path: Path, model: models.Model) -> None:
    """colloidForceTable fills the sphere-sphere columns exactly for the models that have the form."""
    case = table_case(tmp_path / "c", full_colloidal(models.VAN_DER_WAALS, model.name))
    if model.sphere_sphere:
        table = ft.force_table(case, [1e-9], 1e-6, 2e-6)
        assert table.Fss_vdw is not None and (model.name == "none") == (table.Fss_vdw[0] == 0.0)
    else:
        with pytest.raises(SolverError, match="sphere-half-space"):
            ft.force_table(case, [1e-9], 1e-6, 2e-6)


# --- what is generated from the registry --------------------------------------------------------


def test_the_numpy_models_are_the_registry() -> None:
    assert physics.VDW_MODELS == models.VAN_DER_WAALS.names == scene.VAN_DER_WAALS_MODELS
    assert physics.EDL_MODELS == models.DOUBLE_LAYER.names == scene.DOUBLE_LAYER_MODELS
    assert physics.HYDROPHOBIC_MODELS == models.HYDROPHOBIC.names == scene.HYDROPHOBIC_MODELS
    assert physics.VDW_SPHERE_SPHERE_MODELS == tuple(m.name for m in models.VAN_DER_WAALS.models if m.sphere_sphere)
    assert (physics.T_DEFAULT, physics.EPS_R_DEFAULT, physics.WAVELENGTH_DEFAULT) == (298.15, 78.5, 1e-7)
    # each hydrophobic model's NumPy twin needs exactly the registry's keys
    for m in models.HYDROPHOBIC.models[1:]:
        given = {k.foam: REQUIRED_VALUES[k.foam] for k in m.keys}
        assert physics.hydrophobic_force(m.name, 1e-9, 1e-6, **given) != 0.0
        with pytest.raises(Exception, match=m.keys[0].foam):
            physics.hydrophobic_force(m.name, 1e-9, 1e-6, **{k: v for k, v in given.items() if k != m.keys[0].foam})


def test_scene_defaults_are_the_registry_defaults() -> None:
    s = Scene.from_dict({
        "geometry": {"kind": "channel", "lengths": [1e-4, 1e-4, 1e-4]}, "mesh": {"cells": [2, 2, 1]},
        "fluid": {"nu": 9e-7, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0], "inlet_velocity": 1e-3}, "particles": {"rho_p": 1050.0},
        "run": {"dt": 1e-3, "end_time": 1e-3},
    })
    given = {**dataclasses.asdict(s.physics), **dataclasses.asdict(s.colloidal)}
    checked = 0
    for block in models.BLOCKS:
        for k in block.all_keys:
            if k.scene is not None and not k.required and k.write != "given":
                assert given[k.scene] == k.default, k
                checked += 1
    assert checked >= 12
    assert s.colloidal.force_limit is None  # written only when given: the solver's GREAT (no limit)


SCENE = {
    "geometry": {"kind": "channel", "lengths": [1e-4, 1e-4, 1e-4]}, "mesh": {"cells": [2, 2, 1]},
    "fluid": {"nu": 9e-7, "rho": 1000.0, "gravity": [0.0, 0.0, 0.0], "inlet_velocity": 1e-3}, "particles": {"rho_p": 1050.0},
    "run": {"dt": 1e-3, "end_time": 1e-3},
    "physics": {"van_der_waals": "Czarnecki", "double_layer": "constantCharge", "hydrophobic": "doubleExponential",
                "sub_step_scale": "force", "sub_stepping": False},
    "colloidal": {"hamaker": 2e-20, "wavelength": 5e-8, "concentration": 0.001, "zeta_particle": -0.03,
                  "zeta_wall": -0.04, "valence": 2, "T": 300.0, "eps_r": 80.0, "cutoff": 5.0, "force_limit": 1e-9,
                  "hydrophobic_C1": -1e-3, "hydrophobic_D1": 1e-9, "hydrophobic_C2": -1e-4, "hydrophobic_D2": 1e-8},
}


def test_the_case_writer_and_forcetable_write_the_registry_block(tmp_path: Path) -> None:
    case = write_case(Scene.from_dict(SCENE), tmp_path / "case")
    _, props = foamfile.read_foam_file(case / "constant" / "particleProperties")
    c = SCENE["colloidal"]
    table = ft.colloidal_dict("Czarnecki", "constantCharge", hamaker=c["hamaker"], wavelength=c["wavelength"],
                              concentration=c["concentration"], zeta_p=c["zeta_particle"], zeta_w=c["zeta_wall"],
                              valence=c["valence"], T=c["T"], eps_r=c["eps_r"], cutoff=c["cutoff"],
                              force_limit=c["force_limit"], hydrophobic="doubleExponential",
                              hydrophobic_constants={k: c[f"hydrophobic_{k}"] for k in ("C1", "D1", "C2", "D2")})
    written = props["colloidal"]
    # the sub-stepping switches are the cloud's, not the force table's
    assert {k: v for k, v in written.items() if k not in ("subStepScale", "subStepping")} == table
    assert written == {
        "vanDerWaals": "Czarnecki", "hamaker": 2e-20, "wavelength": 5e-8, "doubleLayer": "constantCharge",
        "concentration": 0.001, "valence": 2, "T": 300.0, "epsilonR": 80.0, "zetaParticle": -0.03,
        "zetaWall": -0.04, "hydrophobic": "doubleExponential", "C1": -1e-3, "D1": 1e-9, "C2": -1e-4, "D2": 1e-8,
        "cutoff": 5.0, "forceLimit": 1e-9, "subStepping": False, "subStepScale": "force",
    }


@pytest.mark.parametrize(("path", "table"), models.DOCS.items())
def test_the_docs_key_tables_are_the_registry(path: str, table: str) -> None:
    text = (ROOT / path).read_text()
    assert models.docs_section(text, table) == text, (
        f"{path}'s table differs from pycolloid.models: regenerate it with "
        "python -c 'from pycolloid import models; models.write_docs()'"
    )
    assert "| colloidal.wavelength | `1e-07` | > 0 | m |" in models.scene_table()
    assert "| colloidal | `wavelength` | Gregory, SchenkelKitchener, Czarnecki |" in models.key_table()
