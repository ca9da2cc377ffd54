"""Injection in the solver (physics.md, Injection).

perStep over 10,000 steps: the mean count per step and the mean diameter
match their inputs within 3 standard errors.  poisson: the same rate at
dt = 1e-4 and 2e-4.  One large batch: positions uniform in the box,
velocities mean + N(0, variance), diameters never <= 0 (a normal truncated
at 0).  A parallel run injects exactly the particles of the serial run,
each on the processor owning its cell.

To keep 10,000 steps cheap the fluid is at rest (not solved), and either
the particles adsorb where they are injected (adsorption with a huge H0:
they stop at once and are kept, so their diameters are written) or they
leave through an outlet within their first step (only counts matter).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from scipy import stats

from pycolloid import foamfile
from pycolloid.casegen import write_case
from pycolloid.foamenv import run_tool
from pycolloid.scene import Scene

CLOUD = "colloidCloud"
L = 1e-3


def run_scene(scene: dict[str, Any], case: Path, np_: int = 1) -> Path:
    write_case(Scene.from_dict(scene), case)
    run_tool(["blockMesh"], case, "blockMesh")
    if np_ == 1:
        run_tool(["colloidalFoam"], case, "colloidalFoam")
    else:
        run_tool(["decomposePar"], case, "decomposePar")
        run_tool(["mpirun", "-np", str(np_), "colloidalFoam", "-parallel"], case, "colloidalFoam")
    return case


def scene(injection: dict[str, Any], *, dt: float, end: float, cells: int = 1, **extra: Any) -> dict[str, Any]:
    base: dict[str, Any] = {
        "seed": 5,
        "geometry": {"kind": "box", "lengths": [L] * 3},
        "mesh": {"cells": [cells] * 3},
        "fluid": {"nu": 1e-6, "rho": 1e-20, "gravity": [0.0, 0.0, 0.0]},
        "particles": {"rho_p": 1050.0, "list": []},
        "injection": {"start": 0.0, "end": end, "box_min": [2e-4] * 3, "box_max": [8e-4] * 3,
                      "diameter_mean": 1e-6, **injection},
        "run": {"dt": dt, "end_time": end, "write_interval": round(end / dt)},
    }
    base.update(extra)
    return base


def table(case: Path) -> tuple[list[str], np.ndarray]:
    path = case / "postProcessing" / CLOUD / "0" / "deposition.dat"
    header = path.read_text().splitlines()[0].lstrip("# ").split()
    return header, np.loadtxt(path, ndmin=2)


def per_step_counts(case: Path) -> np.ndarray:
    header, rows = table(case)
    injected = rows[:, header.index("injected")]
    return np.diff(np.concatenate([[0.0], injected]))


def last_cloud(case: Path, proc: str = "") -> dict[str, np.ndarray]:
    root = case / proc if proc else case
    times = []
    for path in root.iterdir():
        try:
            times.append((float(path.name), path))
        except ValueError:
            continue
    cloud = max(times)[1] / "lagrangian" / CLOUD
    return {
        "d": foamfile.read_lagrangian_field(cloud / "d"),
        "U": foamfile.read_lagrangian_field(cloud / "U"),
        "x": foamfile.read_positions(cloud / "positions").points,
    }


@pytest.mark.solver
def test_per_step_count_and_diameter_over_10000_steps(solver: Path, tmp_path: Path) -> None:
    mean, variance, d_mean, d_var = 1.5, 0.25, 1e-6, 1e-14
    injection = {"model": "perStep", "count_mean": mean, "count_variance": variance, "diameter_variance": d_var}
    case = run_scene(
        scene(injection, dt=1e-4, end=1.0, physics={"adsorption": True, "H0": 1e12}), tmp_path / "perStep"
    )
    counts = per_step_counts(case)
    assert len(counts) == 10_000
    se = counts.std(ddof=1) / math.sqrt(len(counts))
    print(f"perStep: mean count {counts.mean():.4f} (input {mean}, s.e. {se:.4f}), variance {counts.var():.4f}")
    assert abs(counts.mean() - mean) < 3 * se
    # Stochastic rounding of normal(1.5, 0.25): variance 0.25 + E[f(1 - f)] ~ 0.25 + 1/6
    assert 0.25 < counts.var() < 0.5
    cloud = last_cloud(case)
    d = cloud["d"]
    assert len(d) == counts.sum()
    se_d = math.sqrt(d_var / len(d))
    print(f"perStep: mean diameter {d.mean():.6e} (input {d_mean}, s.e. {se_d:.1e}), n = {len(d)}")
    assert abs(d.mean() - d_mean) < 3 * se_d
    assert d.var(ddof=1) == pytest.approx(d_var, rel=0.05)
    # Accounting: everything injected is in the domain (adsorbed)
    header, rows = table(case)
    last = dict(zip(header, rows[-1]))
    assert last["injected"] == last["inDomain"] == last["adsorbed"] == len(d) and last["exited"] == 0


def outlet_scene(dt: float, rate: float) -> dict[str, Any]:
    """Particles injected next to an outlet at 1 m/s: they leave within their first step."""
    injection = {"model": "poisson", "rate": rate, "box_min": [9.5e-4, 2e-4, 2e-4], "box_max": [9.9e-4, 8e-4, 8e-4],
                 "velocity_mean": [1.0, 0.0, 0.0]}
    s = scene(injection, dt=dt, end=1.0)
    s["geometry"]["patches"] = {"xmax": "outlet"}
    return s


@pytest.mark.solver
def test_poisson_rate_does_not_depend_on_dt(solver: Path, tmp_path: Path) -> None:
    rate, duration = 10_000.0, 1.0
    totals = {}
    for dt in (1e-4, 2e-4):
        case = run_scene(outlet_scene(dt, rate), tmp_path / f"dt{dt:g}")
        assert "Fluid solve skipped" in (case / "log.colloidalFoam").read_text()
        counts = per_step_counts(case)
        assert len(counts) == round(duration / dt)
        header, rows = table(case)
        last = dict(zip(header, rows[-1]))
        assert last["exited"] == last["injected"] == counts.sum() and last["inDomain"] == 0
        n = counts.sum()
        totals[dt] = n
        # Poisson: the count over the run is Poisson(rate T); per-step mean = variance = rate dt
        print(f"poisson dt={dt:g}: {n:.0f} particles (expected {rate * duration:.0f} +- {math.sqrt(rate * duration):.0f}),"
              f" per-step mean {counts.mean():.4f} variance {counts.var():.4f}")
        assert abs(n - rate * duration) < 3 * math.sqrt(rate * duration)
        assert counts.var() == pytest.approx(rate * dt, rel=0.1)
    difference = totals[1e-4] - totals[2e-4]
    assert abs(difference) < 3 * math.sqrt(totals[1e-4] + totals[2e-4])


@pytest.mark.solver
def test_one_batch_positions_velocities_diameters(solver: Path, tmp_path: Path) -> None:
    """20,000 particles in one step: uniform in the box, U ~ mean + N(0, var), d > 0."""
    u_mean, u_var, d_mean, d_var, dt = np.array([1e-3, -2e-3, 5e-4]), 1e-8, 1e-6, 1e-12, 1e-4
    injection = {"model": "perStep", "count_mean": 20_000, "velocity_mean": u_mean.tolist(),
                 "velocity_variance": u_var, "diameter_variance": d_var}
    case = run_scene(scene(injection, dt=dt, end=dt), tmp_path / "batch")
    cloud = last_cloud(case)
    d, u, x = cloud["d"], cloud["U"], cloud["x"]
    assert len(d) == 20_000
    # Diameters: normal(1 um, (1 um)^2) redrawn while <= 0, i.e. truncated at 0
    assert d.min() > 0
    alpha = -d_mean / math.sqrt(d_var)
    truncated = stats.truncnorm(alpha, np.inf, loc=d_mean, scale=math.sqrt(d_var))
    assert abs(d.mean() - truncated.mean()) < 3 * truncated.std() / math.sqrt(len(d))
    assert stats.kstest(d, truncated.cdf).pvalue > 0.01
    # Velocities (drag and gravity are off): mean + N(0, var) per component
    se = math.sqrt(u_var / len(u))
    assert np.all(np.abs(u.mean(axis=0) - u_mean) < 3 * se)
    assert np.allclose(u.var(axis=0, ddof=1), u_var, rtol=0.05)
    # Positions: injected uniform in the box at the start of the step, then moved U dt
    x0 = x - u * dt
    lo, hi = 2e-4, 8e-4
    assert x0.min() >= lo * (1 - 1e-9) and x0.max() <= hi * (1 + 1e-9)
    for axis in range(3):
        assert stats.kstest(x0[:, axis], stats.uniform(lo, hi - lo).cdf).pvalue > 0.01


@pytest.mark.solver
def test_parallel_run_injects_the_serial_particles(solver: Path, tmp_path: Path) -> None:
    injection = {"model": "perStep", "count_mean": 50.0, "count_variance": 4.0, "diameter_variance": 1e-14}
    serial = run_scene(scene(injection, dt=1e-4, end=2e-3, cells=4), tmp_path / "serial")
    par = scene(injection, dt=1e-4, end=2e-3, cells=4, parallel={"n_procs": 2, "method": "simple", "n": [2, 1, 1]})
    parallel = run_scene(par, tmp_path / "parallel", np_=2)

    expected = last_cloud(serial)
    order = np.argsort(expected["d"])
    d_parts, x_parts = [], []
    for proc, (lo, hi) in (("processor0", (0.0, L / 2)), ("processor1", (L / 2, L))):
        cloud = last_cloud(parallel, proc)
        assert len(cloud["d"]) > 0
        # Each particle lives on the processor whose half of the box holds it
        assert cloud["x"][:, 0].min() >= lo and cloud["x"][:, 0].max() <= hi
        d_parts.append(cloud["d"])
        x_parts.append(cloud["x"])
    d, x = np.concatenate(d_parts), np.concatenate(x_parts)
    mine = np.argsort(d)
    assert np.array_equal(d[mine], expected["d"][order])
    # Positions to round-off (barycentric coordinates in differently numbered cells)
    assert np.abs(x[mine] - expected["x"][order]).max() < 1e-14 * L
    header, rows = table(parallel)
    last = dict(zip(header, rows[-1]))
    assert last["injected"] == last["inDomain"] == len(d)


@pytest.mark.solver
def test_unknown_injection_model_is_refused_with_the_valid_names(solver: Path, tmp_path: Path) -> None:
    case = write_case(Scene.from_dict(scene({"model": "perStep", "count_mean": 1.0}, dt=1e-4, end=1e-4)), tmp_path / "bad")
    path = case / "constant" / "particleProperties"
    path.write_text(path.read_text().replace("model           perStep;", "model           perstep;"))
    run_tool(["blockMesh"], case, "blockMesh")
    proc = run_tool(["colloidalFoam"], case, "colloidalFoam", check=False)
    assert proc.returncode != 0
    assert all(word in proc.stdout for word in ("perstep", "perStep", "poisson", "none"))
