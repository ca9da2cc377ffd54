"""`pycolloid bench --quick` runs end to end -- no timing is asserted, ever.

One quick benchmark, serial and on 2 ranks: the JSON report holds every
configuration (the three meshes, both sizes, the three trackers and the
0-particle baselines), each run kept all its particles, and every summary
row carries the figures the report prints.  Also: the stock tracker reads
plain `rhop 1050;` and the seeded cloud sits inside the channel, clear of
the walls, moving with the Poiseuille flow.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pycolloid import bench, physics


def test_seeded_particles_are_clear_of_the_walls_and_each_other() -> None:
    lengths, d = (0.01, 0.0003, 0.001), 1e-6
    rows = bench.seed_particles(2000, lengths, d, 0.02, seed=4)
    x, u = rows[:, :3], rows[:, 4:7]
    assert rows.shape == (2000, 7) and np.all(rows[:, 3] == d)
    assert np.all(x[:, 1] > d / 2) and np.all(x[:, 1] < lengths[1] - d / 2)
    assert np.all((x[:, 0] > 0) & (x[:, 0] <= 0.5 * lengths[0])) and np.all((x[:, 2] >= 0) & (x[:, 2] <= lengths[2]))
    from scipy.spatial import cKDTree

    assert len(cKDTree(x).query_pairs(d)) == 0
    assert np.allclose(u[:, 0], physics.poiseuille_profile(x[:, 1], lengths[1], 0.02)) and np.all(u[:, 1:] == 0)
    assert physics.poiseuille_profile(np.array([lengths[1] / 2]), lengths[1], 0.02)[0] == pytest.approx(0.03)


@pytest.mark.solver
def test_quick_bench_reports_every_configuration(solver: Path, tmp_path: Path) -> None:
    out = tmp_path / "bench.json"
    proc = subprocess.run(
        [sys.executable, "-m", "pycolloid.cli", "bench", "--quick", "--np", "1", "--np", "2", "--json",
         "--out", str(out), "--keep", str(tmp_path / "cases")],
        capture_output=True, text=True, check=False,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    report = json.loads(proc.stdout)
    assert json.loads(out.read_text()) == report

    sizes, procs = report["sizes"], report["n_procs"]
    assert procs == [1, 2] and len(sizes) == 2 and report["quick"] is True
    assert set(report["wall_faces"]) == {"base", "split", "fine"}
    assert report["wall_faces"]["split"] == 4 * report["wall_faces"]["base"]  # quick: each split 2 x 2
    assert report["wall_faces"]["fine"] == 4 * report["wall_faces"]["base"]  # quick: 4x the cells across

    runs = report["runs"]
    seen = {(r["variant"], r["mesh"], r["n_particles"], r["n_procs"], r["fluid"]) for r in runs}
    for np_ in procs:
        for mesh in ("base", "split", "fine"):
            assert ("plain", mesh, 0, np_, True) in seen  # the fluid solve, measured apart
            for n in [0, *sizes]:
                for variant in bench.VARIANTS:
                    assert (variant, mesh, n, np_, False) in seen
    for r in runs:
        assert r["step_seconds"] is not None and r["step_seconds"] >= 0
        if not r["fluid"]:
            assert r["particles_end"] == r["n_particles"], r  # short runs: nobody leaves the channel

    table = report["summary"]["table"]
    assert len(table) == len(procs) * 3 * len(sizes)
    for row in table:
        for key in ("colloidal_us_per_particle_step", "plain_us_per_particle_step", "stock_us_per_particle_step",
                    "colloidal_over_stock", "plain_over_stock", "colloidal_particle_steps_per_s_per_core"):
            assert key in row
    assert set(report["summary"]["growth_with_n"]) == {f"{m}-np{p}" for m in ("base", "split", "fine") for p in procs}
    for by_mesh in report["summary"]["growth_with_wall_faces"].values():
        assert set(by_mesh) == {"split", "fine"} and all(set(by_n) == {str(n) for n in sizes} for by_n in by_mesh.values())
    assert all(v is None or math.isfinite(v) for v in report["summary"]["fluid_step_s"].values())

    # The stock yardstick read the case's plain particleProperties numbers
    case = next((tmp_path / "cases").glob("base-n*-np1-colloidal"))
    text = (case / "constant" / "particleProperties").read_text()
    assert "rhop            1050;" in text or "rhop            1050.0;" in text
    assert (case / "log.stock.0").read_text().count("Cloud: particles") > 0


@pytest.mark.solver
def test_instruction_counts_grow_with_the_steps_and_the_particles(solver: Path, tmp_path: Path) -> None:
    """`bench --instructions`: callgrind counts each solver's cloud moves, and only those."""
    counts = {}
    for n in (0, 200):
        case = bench.bench_case(tmp_path / f"n{n}", n, "plain", steps=6)
        for name in ("colloidalFoam", "stockParticleFoam"):
            for steps in (2, 6):
                counts[(name, n, steps)] = bench.count_instructions(case, name, steps)
    for name in ("colloidalFoam", "stockParticleFoam"):
        per_step = {n: (counts[(name, n, 6)] - counts[(name, n, 2)]) / 4 for n in (0, 200)}
        # The particles' work: hundreds to thousands of instructions per particle-step on top of the empty step
        per_particle_step = (per_step[200] - per_step[0]) / 200
        assert 300 < per_particle_step < 20000, (name, per_particle_step)
    with pytest.raises(bench.PycolloidError, match="accepted: colloidalFoam, stockParticleFoam"):
        bench.count_instructions(tmp_path / "n0", "icoFoam", 2)
