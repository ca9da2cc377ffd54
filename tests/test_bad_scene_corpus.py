"""A corpus of bad scenes, as a hostile new user writes them: every one ends in a message, never a
traceback; a refusal names the file, the key and the value and writes nothing; a likely mistake that
is still valid is warned of, naming the same, and the warning can be silenced with `allow`.

Each input is the shipped default scene with one edit (a line set, a key dropped, raw bytes).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from pycolloid.cli import main

DEFAULT = (Path(__file__).resolve().parents[1] / "cases" / "default" / "scene.toml").read_text()
HUGE = "1" + "0" * 400  # a 401-digit integer: no float holds it

# (section, key) of the default scene's numbers, and the bad values every one of them is given
NUMBERS = [
    ("fluid", "nu"), ("fluid", "rho"), ("particles", "rho_p"), ("injection", "start"), ("injection", "end"),
    ("injection", "count_mean"), ("injection", "count_variance"), ("injection", "diameter_mean"),
    ("injection", "diameter_variance"), ("injection", "velocity_variance"), ("walls", "e"), ("walls", "mu"),
    ("physics", "H0"), ("colloidal", "hamaker"), ("colloidal", "wavelength"), ("colloidal", "concentration"),
    ("colloidal", "T"), ("colloidal", "eps_r"), ("colloidal", "zeta_particle"), ("colloidal", "zeta_wall"),
    ("colloidal", "cutoff"), ("colloidal", "force_limit"), ("run", "dt"), ("run", "end_time"),
    ("run", "write_interval"), ("run", "start_time"),
]
NUMBER_VALUES = [("-1.0", "-1.0"), ('"abc"', '"abc"'), ("true", "true"), ("nan", "nan"), ("inf", "inf"),
                 ("[1.0]", "[1.0]"), (HUGE, "1000000000")]
# some negative values are in range: a zeta potential, the start of the run or of the injection
NEGATIVE_OK = {("colloidal", "zeta_particle"), ("colloidal", "zeta_wall")}

VECTORS = [("geometry", "lengths"), ("mesh", "cells"), ("fluid", "gravity"), ("injection", "box_min"),
           ("injection", "box_max"), ("injection", "velocity_mean")]
VECTOR_VALUES = [("[1.0, 2.0]", "[1.0, 2.0]"), ('"x"', '"x"'), ("[1.0, 2.0, nan]", "nan"),
                 ("[1.0, 2.0, true]", "true")]

CHOICES = [("geometry", "kind", '"tube"'), ("physics", "van_der_waals", '"Gregoryy"'),
           ("physics", "double_layer", '"LSAA"'), ("physics", "collision", '"soft"'),
           ("physics", "coupling", '"threeWay"'), ("physics", "wall_hydrodynamics", '"Stokes"'),
           ("physics", "hydrophobic", '"strong"'), ("run", "write_control", '"clock"'),
           ("run", "write_format", '"hdf5"'), ("injection", "model", '"burst"'), ("fluid", "profile", '"parabolic"'),
           ("physics", "adsorption", '"yes"'), ("physics", "brownian", "1"), ("fluid", "frozen", '"no"'),
           ("parallel", "method", '"metis"')]

UNKNOWN = [("fluid", "viscosity", "1e-6"), ("run", "dT", "1e-4"), ("", "meshh", "{cells = [1, 1, 1]}"),
           ("colloidal", "zeta", "-0.02"), ("injection", "count", "3"), ("walls", "restitution", "0.5"),
           ("physics", "gravity", "true"), ("geometry", "origin_", "[0, 0, 0]")]


def set_key(text: str, section: str, key: str, value: str) -> str:
    """The scene with `key = value` in [section] (replaced, or added at the section's top)."""
    lines = text.split("\n")
    if section:
        start = lines.index(f"[{section}]") + 1 if f"[{section}]" in lines else None
        if start is None:
            return text + f"\n[{section}]\n{key} = {value}\n"
    else:
        start = 0
    end = next((i for i in range(start, len(lines)) if lines[i].startswith("[")), len(lines))
    for i in range(start, end):
        if re.match(rf"{re.escape(key)}\s*=", lines[i]):
            lines[i] = f"{key} = {value}"
            return "\n".join(lines)
    lines.insert(start if section else 0, f"{key} = {value}")
    return "\n".join(lines)


def drop_section(text: str, section: str) -> str:
    lines, out, skipping = text.split("\n"), [], False
    for line in lines:
        if line.startswith("["):
            skipping = line in (f"[{section}]", f"[[{section}.list]]") or line.startswith(f"[{section}.")
        if not skipping:
            out.append(line)
    return "\n".join(out)


def _corpus() -> list[tuple[str, bytes | str, list[str], str]]:
    """(id, scene text or bytes, fragments the message holds, "error" | "warning")."""
    cases: list[tuple[str, bytes | str, list[str], str]] = []
    for section, key in NUMBERS:
        for value, shown in NUMBER_VALUES:
            if value == "-1.0" and (section, key) in NEGATIVE_OK:
                value, shown = "-1.5", "-1.5"  # |zeta| >= 1 V: out of range
            cases.append((f"{section}.{key}={value[:12]}", set_key(DEFAULT, section, key, value),
                          [f"{section}.{key}", shown], "error"))
    for section, key in VECTORS:
        for value, shown in VECTOR_VALUES:
            cases.append((f"{section}.{key}={value}", set_key(DEFAULT, section, key, value),
                          [f"{section}.{key}", shown], "error"))
    for section, key, value in CHOICES:
        cases.append((f"{section}.{key}={value}", set_key(DEFAULT, section, key, value),
                      [f"{section}.{key}", value if value.startswith('"') else value], "error"))
    for section, key, value in UNKNOWN:
        path = f"{section}.{key}" if section else key
        cases.append((f"unknown {path}", set_key(DEFAULT, section, key, value), [path, "unknown key"], "error"))
    for section in ("geometry", "mesh", "fluid", "particles", "run"):
        cases.append((f"no [{section}]", drop_section(DEFAULT, section), [section, "required table is missing"],
                      "error"))
    cases += [
        ("not UTF-8", DEFAULT.replace("Demo", "D\xe9mo").encode("latin-1"), ["not a text file in UTF-8", "0xe9"],
         "error"),
        ("not TOML", DEFAULT.replace("[mesh]", "[mesh"), ["not valid TOML"], "error"),
        ("empty file", "", ["geometry", "required table is missing"], "error"),
        ("table as a number", set_key(drop_section(DEFAULT, "walls"), "", "walls", "3"), ["walls", "3", "table"],
         "error"),
        ("seed beyond int32", set_key(DEFAULT, "", "seed", "9223372036854775807"),
         ["seed", "9223372036854775807", "<= 2.14748e+09"], "error"),
        ("seed negative", set_key(DEFAULT, "", "seed", "-1"), ["seed", "-1"], "error"),
        ("seed a string", set_key(DEFAULT, "", "seed", '"1"'), ["seed", '"1"'], "error"),
        ("seed huge", set_key(DEFAULT, "", "seed", HUGE), ["seed", "1000000000"], "error"),
        ("cells overflow blockMesh", set_key(DEFAULT, "mesh", "cells", "[100000, 100000, 1000]"),
         ["mesh.cells", "[100000, 100000, 1000]", "labels"], "error"),
        ("cells beyond memory", set_key(DEFAULT, "mesh", "cells", "[2000, 1000, 200]"),
         ["mesh.cells", "[2000, 1000, 200]", "GiB"], "error"),
        ("cells zero", set_key(DEFAULT, "mesh", "cells", "[40, 0, 4]"), ["mesh.cells", "[40, 0, 4]"], "error"),
        ("cells fractional", set_key(DEFAULT, "mesh", "cells", "[40.5, 8, 4]"), ["mesh.cells", "40.5"], "error"),
        ("count_mean 1e12", set_key(DEFAULT, "injection", "count_mean", "1e12"),
         ["injection.count_mean", "1000000000000.0"], "error"),
        ("empty [injection]", DEFAULT.replace('model = "perStep"', "").split("[injection]")[0]
         + "[injection]\n\n" + "[walls]" + DEFAULT.split("[walls]")[1], ["injection", "empty table"], "error"),
        ("valence 0", set_key(DEFAULT, "colloidal", "valence", "0"), ["colloidal.valence", "0"], "error"),
        ("valence 1.5", set_key(DEFAULT, "colloidal", "valence", "1.5"), ["colloidal.valence", "1.5"], "error"),
        ("write_precision 30", set_key(DEFAULT, "run", "write_precision", "30"), ["run.write_precision", "30"],
         "error"),
        ("dt above the run", set_key(set_key(DEFAULT, "run", "dt", "2.0"), "run", "write_interval", "2.0"),
         ["run.dt", "2.0", "longer than the run"], "error"),
        ("end before start", set_key(DEFAULT, "run", "start_time", "1.5"), ["run.end_time", "1.0"], "error"),
        ("injection box outside", set_key(DEFAULT, "injection", "box_max", "[0.1, 0.000199, 0.000199]"),
         ["injection.box_max", "0.1"], "error"),
        ("injection box inverted", set_key(DEFAULT, "injection", "box_max", "[1e-05, 0.000199, 0.000199]"),
         ["injection.box_max", "1e-05"], "error"),
        ("injection after the run", set_key(set_key(DEFAULT, "injection", "start", "1.5"), "injection", "end", "1.6"),
         ["injection.start", "1.5", "nothing would be injected"], "error"),
        ("particle in a wall", DEFAULT.replace("position = [0.00052, 2e-06, 0.00012]",
                                               "position = [0.00052, 1e-07, 0.00012]"),
         ["particles.list[1].position", "1e-07", "wall"], "error"),
        ("particle outside", DEFAULT.replace("position = [0.00052, 2e-06, 0.00012]",
                                             "position = [0.5, 2e-06, 0.00012]"),
         ["particles.list[1].position", "0.5", "outside"], "error"),
        ("particle diameter negative", DEFAULT.replace("diameter = 2e-06", "diameter = -2e-06"),
         ["particles.list[2].diameter", "-2e-06"], "error"),
        ("particle unknown key", DEFAULT.replace("diameter = 2e-06", "diameter = 2e-06\nmass = 1"),
         ["particles.list[2].mass", "unknown key"], "error"),
        ("particles overlapping", DEFAULT.replace("position = [0.00052, 2e-06, 0.00012]",
                                                  "position = [0.00052, 0.00011, 7.05e-05]"),
         ["particles.list", "overlaps"], "error"),
        ("particles.file missing", set_key(DEFAULT.replace("[[particles.list]]", "[[ignored]]"), "particles",
                                           "file", '"nope.csv"'), ["particles.file", '"nope.csv"', "No such file"],
         "error"),
        ("hydrophobic without constants", set_key(DEFAULT, "physics", "hydrophobic", '"exponential"'),
         ["colloidal.hydrophobic_C0", "required"], "error"),
        ("particle_particle with Czarnecki", set_key(set_key(DEFAULT, "physics", "van_der_waals", '"Czarnecki"'),
                                                     "physics", "particle_particle", "true"),
         ["physics.particle_particle", "Czarnecki"], "error"),
        ("n_procs above cells", set_key(DEFAULT, "parallel", "n_procs", "100000"),
         ["parallel.n_procs", "100000"], "error"),
        ("allow not a list", set_key(DEFAULT, "", "allow", '"fluid.nu"'), ["allow", '"fluid.nu"'], "error"),
        # valid, but likely mistakes: said, and the case is written
        ("hamaker in the wrong unit", set_key(DEFAULT, "colloidal", "hamaker", "9.1"),
         ["colloidal.hamaker", "9.1", "J"], "warning"),
        ("T in deg C", set_key(DEFAULT, "colloidal", "T", "25"), ["colloidal.T", "25", "deg C"], "warning"),
        ("rho_p in g/cm3", set_key(DEFAULT, "particles", "rho_p", "1.05"), ["particles.rho_p", "1.05", "g/cm^3"],
         "warning"),
        ("concentration in mM", set_key(DEFAULT, "colloidal", "concentration", "1.0"),
         ["colloidal.concentration", "1.0", "mol/L"], "warning"),
        ("dynamic viscosity", set_key(DEFAULT, "fluid", "nu", "1e-3"), ["fluid.nu", "0.001", "dynamic"], "warning"),
        ("diameter below a nanometre", set_key(DEFAULT, "injection", "diameter_mean", "5e-10"),
         ["injection.diameter_mean", "5e-10"], "warning"),
        ("colloidal without physics", drop_section(DEFAULT, "physics"),
         ["colloidal.hamaker", "9.1e-21", "no model"], "warning"),
        ("H0 without adsorption", set_key(set_key(DEFAULT, "physics", "adsorption", "false"), "physics", "H0",
                                          "0.002"), ["physics.H0", "0.002", "adsorption is off"], "warning"),
        ("rate with perStep", set_key(DEFAULT, "injection", "rate", "100.0"),
         ["injection.rate", "100.0", "poisson"], "warning"),
    ]
    return cases


CORPUS = _corpus()


def test_the_corpus_is_large() -> None:
    assert len(CORPUS) >= 150
    assert len({name for name, *_ in CORPUS}) == len(CORPUS)


@pytest.mark.parametrize(("text", "fragments", "kind"), [pytest.param(t, f, k, id=i) for i, t, f, k in CORPUS])
def test_a_bad_scene_ends_in_a_message(tmp_path: Path, text: bytes | str, fragments: list[str], kind: str) -> None:
    scene = tmp_path / "scene.toml"
    if isinstance(text, bytes):
        scene.write_bytes(text)
    else:
        scene.write_text(text)
    case = tmp_path / "case"
    result = CliRunner().invoke(main, ["new", str(scene), str(case)])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exc_info
    output = result.output
    assert "Traceback" not in output
    if kind == "error":
        assert result.exit_code == 1, output
        assert not case.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["scene.toml"]
        lines = [line for line in output.splitlines() if line.startswith(("error:", "  "))]
        assert "accepted: " in output or "not valid TOML" in output, output  # what would do
    else:
        assert result.exit_code == 0 and case.is_dir(), output
        lines = [line for line in output.splitlines() if line.startswith("warning:")]
    assert lines and str(scene) in output, output  # the file
    for fragment in fragments:  # the key, the value, and what was wrong
        assert fragment in output, f"{fragment!r} not in:\n{output}"


@pytest.mark.parametrize(("text", "fragments"),
                         [pytest.param(t, f, id=i) for i, t, f, k in CORPUS if k == "warning" and "." in f[0]])
def test_allow_silences_a_warning(tmp_path: Path, text: str, fragments: list[str]) -> None:
    scene = tmp_path / "scene.toml"
    scene.write_text(set_key(text, "", "allow", f'["{fragments[0]}"]'))
    result = CliRunner().invoke(main, ["new", str(scene), str(tmp_path / "case")])
    assert result.exit_code == 0, result.output
    assert fragments[0] not in result.output


@pytest.mark.parametrize(("make", "fragment"), [
    (lambda p: p.write_text(""), "holds no particles"),
    (lambda p: p.write_text("# x y z d\n"), "holds no particles"),
    (lambda p: p.mkdir(), "a folder, not a file"),
    (lambda p: p.write_bytes(b"1e-4 1e-4 5e-5 1e-6 \xff\n"), "cannot read"),
    (lambda p: p.write_text("1e-4 1e-4 5e-5\n"), "shape (1, 3)"),
    (lambda p: p.write_text("1e-4 1e-4 5e-5 nan\n"), "particles.file[0].diameter"),
], ids=["empty", "comments only", "a folder", "not UTF-8", "three columns", "NaN diameter"])
def test_a_bad_particles_file_ends_in_a_message(tmp_path: Path, make, fragment: str) -> None:
    cloud = tmp_path / "cloud.txt"
    make(cloud)
    text = DEFAULT.replace("[[particles.list]]", "[[unused]]")
    text = set_key(text, "particles", "file", '"cloud.txt"')
    text = "\n".join(line for line in text.split("\n") if not line.startswith("[[unused]]"))
    text = re.sub(r"\nposition = .*|\ndiameter = .*|\nvelocity = .*", "", text)
    scene = tmp_path / "scene.toml"
    scene.write_text(text)
    result = CliRunner().invoke(main, ["new", str(scene), str(tmp_path / "case")])
    assert result.exit_code == 1 and "Traceback" not in result.output, result.output
    assert str(scene) in result.output and "particles.file" in result.output and fragment in result.output, \
        result.output
    assert not (tmp_path / "case").exists()
