"""The attachment-efficiency experiment (pycolloid.verify.attachment, studies/attachment.toml).

- the set-up read from the study file: the swept concentrations, both walls,
  the windows (whole pairs of writes, long enough for the target error);
- its theory: the mirror (top wall = bottom wall with gravity reversed), the
  supply layer's missed share, α of the continuum solution falling through
  the barrier, the plain run's scene (whole gap, same n∞, small dt);
- the quick variant with the real solver: the favourable flux against the
  continuum solution and α at a 4.3 kT barrier, with tolerances from the
  counts (the larger of 10 % and three standard errors).
"""

from __future__ import annotations

import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pycolloid import physics
from pycolloid.physics import deposition as dep
from pycolloid.study import load_study
from pycolloid.verify import attachment

QUICK_BUDGET = 300.0  # s: the quick variant on the 2-core machine (its solver CPU time over two cores)


@pytest.fixture(scope="module")
def quick_points() -> list[attachment.Point]:
    return attachment.plan(attachment.settings(full=False))


def test_study_file_is_a_study_and_sweeps_down_to_the_barrier() -> None:
    study = load_study(attachment.STUDY_FILE)
    conc = study.vary["colloidal.concentration"]
    assert len(conc) >= 6 and max(conc) == 0.1
    s = attachment.settings(full=True)
    points = attachment.plan(s)
    assert {p.wall for p in points} == {"bottom", "top"}
    fav = {p.wall: p.theory["continuum"] for p in points if p.concentration == s.favourable}
    lowest = min(p.theory["continuum"] / fav[p.wall] for p in points)
    assert 1e-3 <= lowest <= 1e-2  # down to where alpha ~ 1e-3
    area = attachment.stretch(points[0].scene).area

    def relative_error(p: attachment.Point, window: float) -> float:
        # A weighted count (importance splitting, below splitting_below) has splitting_variance of Poisson's
        variance = s.variance_share(p.concentration) if p.splitting else 1.0
        return math.sqrt(variance / (p.theory["continuum"] * area * window))

    favourable_error = {p.wall: relative_error(p, p.window) for p in points if p.concentration == s.favourable}
    checked = 0
    for p in points:
        window = p.end - p.t0
        assert window / (2 * s.write_interval) == pytest.approx(round(window / (2 * s.write_interval)))
        assert p.t0 % s.write_interval == pytest.approx(0.0, abs=1e-9)
        alpha = p.theory["continuum"] / fav[p.wall]
        assert bool(p.splitting) == (alpha < s.splitting_below) and bool(p.splitting) == p.scene.physics.splitting
        if window >= s.max_window:
            continue
        # The window reaches the target error at the expected rate: the favourable count its own, the others
        # alpha's (their own error combined with the favourable count's) ...
        if p.concentration == s.favourable:
            target, carried = s.favourable_error, 0.0
        else:
            target = s.target_error if alpha >= attachment.ALPHA_PRECISE else s.target_error_low
            carried = favourable_error[p.wall]
        assert math.hypot(relative_error(p, window), carried) <= target * (1 + 1e-9)
        # ... and is the shortest that does: two writes fewer miss it (or hit the minimum window)
        shorter = window - 2 * s.write_interval
        if shorter >= s.min_window:
            assert math.hypot(relative_error(p, shorter), carried) > target
        checked += 1
    assert checked >= len(points) // 2  # most windows are sized by their error, not by the cap


def test_the_top_wall_is_the_bottom_wall_with_gravity_reversed(quick_points: list[attachment.Point]) -> None:
    bottom = next(p for p in quick_points if p.wall == "bottom" and p.concentration == 0.035)
    top = next(p for p in quick_points if p.wall == "top" and p.concentration == 0.035)
    assert attachment.mirror_error(bottom.scene) < 1e-6
    # Gravity pulls towards the bottom wall: it collects more than the top one, by a few per cent
    ratio = bottom.theory["continuum"] / top.theory["continuum"]
    assert ratio > 1
    # ... in proportion to gravity while the settling Peclet number is small: twice g, about twice the excess
    def doubled(p: attachment.Point) -> attachment.Point:
        g = tuple(2 * c for c in p.scene.fluid.gravity)
        return replace(p, scene=replace(p.scene, fluid=replace(p.scene.fluid, gravity=g)))
    ratio_2g = attachment.theory(doubled(bottom).scene)["continuum"] / attachment.theory(doubled(top).scene)["continuum"]
    assert (ratio_2g - 1) / (ratio - 1) == pytest.approx(2.0, rel=0.1)
    # ... by about the settling Peclet number of the diffusion layer, Pe = v_s delta / D (mid-wall): the
    # drift v_s carries particles across the layer in delta / v_s against delta^2 / D for diffusion
    sc = bottom.scene
    a = dep.scene_radius(sc)
    D = physics.stokes_einstein(2 * a, nu=sc.fluid.nu, rho=sc.fluid.rho, T=sc.colloidal.T)
    shear = dep.poiseuille_wall_shear_rate(float(sc.fluid.inlet_velocity[0]), sc.geometry.lengths[1])
    delta = float(dep.leveque_thickness(0.5 * sc.geometry.lengths[0], D, shear))
    v_s = 2 * a * a * (sc.particles.rho_p - sc.fluid.rho) * 9.81 / (9 * sc.fluid.nu * sc.fluid.rho)
    peclet = v_s * delta / D  # 0.037 here; ratio - 1 = 0.042
    assert 0.67 * peclet < ratio - 1 < 1.5 * peclet
    # ... and gravity makes the difference: weightless, the same wall collects between the two
    weightless = replace(bottom.scene, fluid=replace(bottom.scene.fluid, gravity=(0.0, 0.0, 0.0)))
    assert top.theory["continuum"] < attachment.theory(weightless)["continuum"] < bottom.theory["continuum"]


def test_the_supply_layer_misses_under_a_thousandth(quick_points: list[attachment.Point]) -> None:
    for p in quick_points:
        assert attachment.supply_share(p.scene) < 1e-3


def test_the_plain_run_has_the_same_concentration_over_the_whole_gap() -> None:
    s = attachment.settings(full=True)
    fav = next(p for p in attachment.plan(s) if p.wall == "bottom" and p.concentration == s.favourable)
    plain = attachment.plain_point(s, fav)
    assert dep.scene_n_inf(plain.scene) == pytest.approx(dep.scene_n_inf(fav.scene), rel=1e-9)
    inj = plain.scene.injection
    assert inj is not None and inj.box_max[1] > 0.99 * plain.scene.geometry.lengths[1] - 1e-6
    assert plain.scene.run.dt == pytest.approx(float(s.plain["dt"])) and plain.scene.run.dt <= fav.scene.run.dt
    assert plain.scene.geometry.lengths[2] == pytest.approx(float(s.plain["width"]))
    assert plain.t0 == fav.t0 and plain.end - plain.t0 >= float(s.plain["window"])


def test_the_splitting_check_runs_the_start_of_the_window_without_splitting() -> None:
    s = attachment.settings(full=True)
    split = next(p for p in attachment.plan(s) if p.wall == "bottom" and math.isclose(p.concentration, s.splitting_check))
    assert split.scene.physics.splitting and s.variance_share(split.concentration) < 1
    assert 0 < s.splitting_check_window < split.window
    pair = 2 * s.write_interval  # the first half is rounded down to whole pairs of the split run's writes
    for window, end in ((s.splitting_check_window, split.t0 + s.splitting_check_window),
                        (0.0, split.t0 + pair * math.floor(split.window / (2 * pair)))):  # 0: the first half
        unsplit = attachment.unsplit_point(split, window)
        assert not unsplit.scene.physics.splitting and unsplit.t0 == split.t0
        assert unsplit.end == pytest.approx(end) and unsplit.scene.run.end_time == unsplit.end
        # Its own halves fall on its writes, and its end on one of the split run's (measure needs writes at t0,
        # the middle and the end)
        for t in (unsplit.t0, 0.5 * (unsplit.t0 + unsplit.end), unsplit.end):
            assert t / unsplit.scene.run.write_interval == pytest.approx(round(t / unsplit.scene.run.write_interval))
        for t in (split.t0, 0.5 * (split.t0 + unsplit.end), unsplit.end):
            assert t / split.scene.run.write_interval == pytest.approx(round(t / split.scene.run.write_interval))
    with pytest.raises(attachment.PycolloidError, match="splitting_check_window.*longer.*accepted"):
        attachment.unsplit_point(split, split.window + 30.0)


def _study_with(tmp_path: Path, key: str, value: str) -> Path:
    """studies/attachment.toml with the line of `key` set to `value` (TOML), its scene path made absolute."""
    text = attachment.STUDY_FILE.read_text(encoding="utf-8")
    line = next(ln for ln in text.splitlines() if ln.startswith(key))
    bad = tmp_path / "attachment.toml"
    bad.write_text(text.replace(line, f"{key} = {value}").replace(
        "../cases/", str(attachment.STUDY_FILE.parent.parent / "cases") + "/"), encoding="utf-8")
    return bad


@pytest.mark.parametrize("window", [-30.0, 45.0, "long"])
def test_a_bad_check_window_is_refused_naming_the_key(tmp_path: Path, window: object) -> None:
    bad = _study_with(tmp_path, "splitting_check_window", f'"{window}"' if isinstance(window, str) else repr(window))
    with pytest.raises(attachment.PycolloidError, match="attachment.splitting_check_window.*accepted"):
        attachment.settings(full=True, path=bad)


@pytest.mark.parametrize("table", [0.25, {"0.03": -1.0}, {"low": 0.25}])
def test_a_bad_variance_table_is_refused_naming_the_key(tmp_path: Path, table: object) -> None:
    value = repr(table) if not isinstance(table, dict) else "{ " + ", ".join(f'"{k}" = {v}' for k, v in table.items()) + " }"
    bad = _study_with(tmp_path, "splitting_variance", value)
    with pytest.raises(attachment.PycolloidError, match="attachment.splitting_variance.*accepted"):
        attachment.settings(full=True, path=bad)


@pytest.mark.parametrize("value", [0.0, 0.043, 0.1])
def test_a_favourable_error_that_leaves_alpha_nothing_is_refused(tmp_path: Path, value: float) -> None:
    bad = _study_with(tmp_path, "favourable_error", repr(value))
    with pytest.raises(attachment.PycolloidError, match="attachment.favourable_error.*accepted.*target_error"):
        attachment.settings(full=True, path=bad)


def test_continuum_alpha_falls_with_the_barrier() -> None:
    s = attachment.settings(full=True)
    scene = attachment.plan(attachment.settings(full=False))[0].scene
    c = np.array(sorted(s.concentrations))
    curve = attachment.theory_curve(scene, c)
    a = curve["continuum"]
    assert np.all(np.diff(a) >= -1e-6)  # monotone in the concentration
    assert a[-1] == pytest.approx(1.0)
    # A barrier of B kT: alpha ~ e^(-B) for large B (the slope of ln alpha against the barrier is about -1)
    barriers = [r.barrier_kT for r in dep.barrier_table(scene, c[:2])]
    assert barriers[0] is not None and barriers[1] is not None
    slope = (math.log(a[1]) - math.log(a[0])) / (barriers[1] - barriers[0])
    assert -1.2 < slope < -0.7
    # Ruckenstein-Prieve within a factor of 1.5 of the continuum solution everywhere
    assert np.all(np.abs(np.log(curve["ruckenstein_prieve"] / a)) < math.log(1.5))


@pytest.mark.solver
def test_quick_variant(solver: Path, tmp_path: Path) -> None:
    started = time.perf_counter()
    result = attachment.run(tmp_path, full=False)
    wall = time.perf_counter() - started
    for c in result.checks:
        print(("PASS " if c.passed else "FAIL ") + f"{c.name}: {c.measured} ({c.tolerance}) {c.detail}")
    print(f"quick variant: {wall:.0f} s")
    assert result.passed, [c.name for c in result.failures() if c.required]
    points = {(d["concentration"], d["wall"]): d for d in result.data["points"]}
    for side in attachment.WALLS:
        fav, low = points[(0.1, side)], points[(0.035, side)]
        # The favourable flux is the continuum one within 3 standard errors of its count (+3 % for the model)
        sigma = 1 / math.sqrt(fav["captures"])
        assert abs(fav["flux"] / fav["theory"]["continuum"] - 1) <= 3 * sigma + 0.03
        # The barrier lowers the flux: alpha well below 1, and the continuum's within max(10 %, 3 sigma)
        assert low["alpha"] < 0.7
        assert abs(low["alpha"] / low["alpha_continuum"] - 1) <= max(0.1, 3 * low["alpha_error"])
        # No particle of the supply layer reaches the other wall
        assert fav["other_wall"] == 0 and low["other_wall"] == 0
    assert (tmp_path / "figures" / "attachment.png").is_file()
    # The budget holds on an otherwise idle machine: the solver's CPU time shared by two cores, plus the analysis
    # (the wall time on a machine shared with other work runs longer, and is printed)
    cpu = result.data["solver_time"]["cpu"]
    analysis = wall - result.data["cases_wall_time"]
    assert cpu / 2 + max(analysis, 0.0) < QUICK_BUDGET
