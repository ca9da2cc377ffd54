"""Speed-accuracy studies: key paths, --vary parsing, refused keys, and a tiny study end to end."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from pycolloid.cli import main
from pycolloid.study import (
    CSV_COLUMNS,
    StudyError,
    apply_key,
    load_study,
    parse_set,
    parse_vary,
    particle_steps,
    plan_study,
    run_study,
)

ROOT = Path(__file__).resolve().parents[1]
DRAG = ROOT / "cases" / "drag_d1um_m10" / "scene.toml"
STUDIES = ROOT / "studies"


# --------------------------------------------------------------------------
# --vary and key paths
# --------------------------------------------------------------------------


def test_parse_vary_reads_toml_values_and_keeps_brackets_together() -> None:
    vary = parse_vary(["run.dt=1e-3,1e-4", "mesh.cells=10,[20,20,10]", "physics.sub_stepping=false,true",
                       "physics.van_der_waals=Gregory,\"Czarnecki\""])
    assert vary == {"run.dt": [1e-3, 1e-4], "mesh.cells": [10, [20, 20, 10]], "physics.sub_stepping": [False, True],
                    "physics.van_der_waals": ["Gregory", "Czarnecki"]}
    assert parse_set(["run.end_time=0.1", "particles.list[0].position=[1e-5, 1e-5, 7e-7]"]) == {
        "run.end_time": 0.1, "particles.list[0].position": [1e-5, 1e-5, 7e-7]}


@pytest.mark.parametrize("items", [["run.dt"], ["=1,2"], ["run.dt="], ["run.dt=1,,2"], ["run.dt=1", "run.dt=2"],
                                   ["run..dt=1"], ["run.dt[x]=1"]])
def test_parse_vary_refuses_malformed_items(items: list[str]) -> None:
    with pytest.raises(StudyError, match="accepted"):
        parse_vary(items)


def test_apply_key_broadcasts_numbers_to_vectors_and_indexes_arrays() -> None:
    data = {"mesh": {"cells": [10, 10, 10]}, "particles": {"list": [{"position": [1.0, 2.0, 3.0]}]}}
    apply_key(data, "mesh.cells", 20)
    apply_key(data, "particles.list[0].position", [4.0, 5.0, 6.0])
    apply_key(data, "run.dt", 1e-3)  # a missing table is created: the scene validation judges it
    assert data == {"mesh": {"cells": [20, 20, 20]}, "particles": {"list": [{"position": [4.0, 5.0, 6.0]}]},
                    "run": {"dt": 1e-3}}
    with pytest.raises(StudyError, match=r"particles\.list has 1 entries; accepted: an index below 1"):
        apply_key(data, "particles.list[3].diameter", 1e-6)
    with pytest.raises(StudyError, match=r"run\.dt is 0\.001, not a table"):
        apply_key(data, "run.dt.x", 1)


# --------------------------------------------------------------------------
# Refused keys: named with the accepted ones, nothing written
# --------------------------------------------------------------------------


@pytest.mark.parametrize(("vary", "expected"), [
    ({"run.dtt": [1e-5, 2e-5]},
     r'run\.dtt = 1e-05: unknown key \(did you mean "dt"\?\); accepted: keys dt, start_time, end_time'),
    ({"runn.dt": [1e-5]}, r'runn = \{dt = 1e-05\}: unknown key \(did you mean "run"\?\); accepted: keys description'),
    ({"colloidal.cutof": [1.0]}, r'colloidal\.cutof = 1\.0: unknown key \(did you mean "cutoff"\?\); accepted: keys'),
    ({"run.dt": [1e-5, -1.0]}, r"run\.dt = -1\.0: out of range \(must be > 0\); accepted: a number > 0"),
])
def test_bad_vary_key_is_refused_with_the_key_path_and_nothing_is_written(
        tmp_path: Path, vary: dict[str, list[float]], expected: str) -> None:
    out = tmp_path / "study"
    with pytest.raises(StudyError, match=expected) as info:
        run_study(DRAG, vary, out)
    assert "--vary " in str(info.value) and str(DRAG) in str(info.value)
    assert not out.exists()


def test_cli_bad_vary_key_is_a_plain_error_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "study"
    r = CliRunner().invoke(main, ["study", str(DRAG), "--vary", "mesh.cels=10,20", "--out", str(out)])
    assert r.exit_code == 1
    assert 'mesh.cels = 10: unknown key (did you mean "cells"?); accepted: keys cells, grading' in r.output
    assert "Traceback" not in r.output
    assert not out.exists()


def test_unknown_metric_and_baseline_are_refused(tmp_path: Path) -> None:
    with pytest.raises(StudyError, match="accepted: capture_separation | terminal_velocity | deposition_count"):
        run_study(DRAG, {"run.dt": [1e-5]}, tmp_path / "a", metric="velocity")
    with pytest.raises(StudyError, match="not one of the combinations"):
        run_study(DRAG, {"run.dt": [1e-5]}, tmp_path / "b", baseline={"run.dt": 1e-6})
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_shipped_studies_are_valid_for_every_combination() -> None:
    for name in ("dt", "mesh", "cutoff"):
        d = load_study(STUDIES / f"{name}.toml")
        plan = plan_study(d.scene, d.vary, d.set)
        assert len(plan) == math.prod(len(v) for v in d.vary.values())
        for combo, _data, scene in plan:
            if "run.dt" in combo:
                assert scene.run.dt == combo["run.dt"]
            if "colloidal.cutoff" in combo:
                assert scene.colloidal.cutoff == combo["colloidal.cutoff"]
            if "mesh.cells" in combo:
                assert scene.mesh.cells == (combo["mesh.cells"],) * 3


# --------------------------------------------------------------------------
# Cost from the deposition table
# --------------------------------------------------------------------------


def test_particle_steps_sum_the_in_domain_column(tmp_path: Path) -> None:
    table = tmp_path / "postProcessing" / "colloidCloud" / "0"
    table.mkdir(parents=True)
    rows = [(1e-4 * (i + 1), i, i - i // 3, i // 3, 0) for i in range(7)]  # injected, inDomain, exited, adsorbed
    (table / "deposition.dat").write_text("# time initial injected inDomain exited adsorbed\n"
                                          + "".join(f"{t} 0 {a} {b} {c} {d}\n" for t, a, b, c, d in rows))
    steps, total = particle_steps(tmp_path)
    assert steps == 7 and total == sum(r[2] for r in rows)


# --------------------------------------------------------------------------
# A tiny study end to end (2 x 2 on the drag scene, coarse and short)
# --------------------------------------------------------------------------


@pytest.mark.solver
def test_tiny_study_writes_csv_plot_and_summary(solver: Path, tmp_path: Path) -> None:
    out = tmp_path / "tiny"
    result = run_study(DRAG, {"mesh.cells": [3, 4], "run.dt": [1e-5, 2e-5]}, out, jobs=2,
                       set={"run.end_time": 1e-4, "run.write_interval": 5})
    with result.csv.open() as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["case", "mesh.cells", "run.dt", *CSV_COLUMNS[1:]]
    assert [(r["mesh.cells"], float(r["run.dt"])) for r in rows] == [("3", 1e-5), ("3", 2e-5), ("4", 1e-5),
                                                                     ("4", 2e-5)]
    for r, row in zip(rows, result.rows):
        assert r["ok"] == "true", r["note"]
        steps = round(1e-4 / float(r["run.dt"]))
        assert int(r["steps"]) == steps and int(r["particle_steps"]) == steps  # one particle
        assert float(r["wall_time_s"]) > 0 and float(r["particle_steps_per_s"]) > 0
        assert r["metric"] == "terminal_velocity"
        assert float(r["error"]) < 1e-2  # terminal velocity is reached in ~1e-6 s
        assert math.isclose(float(r["error"]), row.error)
        assert (out / "cases" / r["case"] / "system" / "controlDict").is_file()
    import matplotlib.image

    png = matplotlib.image.imread(result.plot)
    assert png.shape[0] > 100 and png.shape[1] > 100
    assert float(np.std(png[..., :3])) > 0.01  # not blank
    text = result.summary.read_text()
    assert "| case | mesh.cells | run.dt |" in text and "accuracy_cost.png" in text
