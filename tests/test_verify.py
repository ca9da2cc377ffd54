"""The verification suite: its analysis functions, the report, and the quick suite run end to end.

The quick suite (every experiment of physics.md, Verification cases, shortened) runs once per
session into a temporary folder; the tests below read its results.  The
suite's budget for it is 10 minutes on 2 cores.
"""

from __future__ import annotations

import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from pycolloid.errors import PycolloidError
from pycolloid.verify import EXPERIMENTS, ExperimentResult, experiment, run_experiments
from pycolloid.verify import report as report_module
from pycolloid.verify.capture import settle_time
from pycolloid.verify.common import Table, json_safe, run_cases, scene_data
from pycolloid.verify.deposition import _compare as compare_deposition
from pycolloid.verify.deposition import linear_fit
from pycolloid.verify.drag import richardson
from pycolloid.verify.particle_collision import conservation
from pycolloid.verify.wall_collision import collide, contact_check

QUICK_BUDGET = 600.0  # s
ROOT = Path(__file__).resolve().parents[1]
#: The experiments the quick suite runs here: attachment's quick variant (3 minutes) and deposition_long's
#: (1 minute) have their own tests (tests/test_attachment.py, tests/test_deposition_long.py), which run them once.
SUITE = [name for name in EXPERIMENTS if name not in ("attachment", "deposition_long")]


# --------------------------------------------------------------------------
# Richardson extrapolation (Celik et al. 2008)
# --------------------------------------------------------------------------


def test_richardson_reproduces_celik_table_1() -> None:
    """Celik et al. (2008) Table 1, first column: N = 18000, 8000, 4500 cells (2-D), phi = 6.063, 5.972, 5.863."""
    h = [(1 / n) ** 0.5 for n in (18000, 8000, 4500)]
    g = richardson(6.063, 5.972, 5.863, *h)
    assert g.r21 == pytest.approx(1.5) and g.r32 == pytest.approx(1.333, abs=1e-3)
    assert g.convergence == "monotonic"
    assert g.p == pytest.approx(1.53, abs=0.005)
    assert g.phi_ext == pytest.approx(6.1685, abs=5e-4)
    assert g.e_a == pytest.approx(0.015, abs=5e-4)
    assert g.e_ext == pytest.approx(0.017, abs=5e-4)
    assert g.gci_fine == pytest.approx(0.022, abs=5e-4)


def test_richardson_constant_ratio_recovers_the_order() -> None:
    """phi = 1 + h^2 on h = 1, 2, 4: p = 2 exactly, phi_ext = 1."""
    g = richardson(1 + 1.0, 1 + 4.0, 1 + 16.0, 1.0, 2.0, 4.0)
    assert g.p == pytest.approx(2.0, rel=1e-12)
    assert g.phi_ext == pytest.approx(1.0, rel=1e-12)
    assert g.gci_fine == pytest.approx(1.25 * (3 / 2) / 3, rel=1e-12)


def test_richardson_non_constant_ratio_needs_the_iteration() -> None:
    """phi = 2 + 3 h^1.7 on h = 1, 1.3, 2.1: the fixed point recovers p = 1.7."""
    hs = (1.0, 1.3, 2.1)
    g = richardson(*(2 + 3 * h**1.7 for h in hs), *hs)
    assert g.iterations > 1
    assert g.p == pytest.approx(1.7, rel=1e-10)
    assert g.phi_ext == pytest.approx(2.0, rel=1e-10)


def test_richardson_identical_grids_report_zero_gci() -> None:
    g = richardson(9.227513e-7, 9.227513e-7, 9.227513e-7, 0.025, 0.05, 0.1)
    assert g.convergence == "grid-independent"
    assert g.p is None and g.gci_fine == 0.0 and g.e_a == 0.0 and g.e_ext == 0.0
    assert "GCI_fine = 0" in g.note


@pytest.mark.parametrize(("phis", "kind"), [((1.0, 1.5, 1.6), "divergent"), ((1.0, 1.1, 0.9), "oscillatory"),
                                           ((1.0, 1.1, 1.11), "divergent"), ((1.0, 1.1, 1.3), "monotonic")])
def test_richardson_classifies_convergence(phis: tuple[float, float, float], kind: str) -> None:
    g = richardson(*phis, 1.0, 2.0, 4.0)
    assert g.convergence == kind
    assert (g.note == "") == (kind == "monotonic")


def test_richardson_refuses_unordered_grids() -> None:
    with pytest.raises(ValueError, match="h1 < h2 < h3"):
        richardson(1.0, 1.1, 1.2, 2.0, 1.0, 4.0)


# --------------------------------------------------------------------------
# Collision analysis
# --------------------------------------------------------------------------


@pytest.mark.parametrize(("e", "mu", "after"), [(1, 0, (1, 0, 1)), (0, 1, (0, 0, 0)), (0, 0, (1, 0, 0)),
                                               (1, 1, (0, 0, 1))])
def test_collide_gives_the_four_outcomes(e: float, mu: float, after: tuple[int, int, int]) -> None:
    u = collide(np.array([1.0, 0.0, -1.0]), e, mu, np.array([0.0, 0.0, -1.0]))
    assert u.tolist() == pytest.approx(after)


def test_contact_check_tells_surface_from_centre_contact() -> None:
    """A synthetic path that reflects when the surface (z = d/2) reaches z = 0, mid-step."""
    d, dt, v = 1e-6, 1e-4, 1e-3
    z_contact_time = 2.5 * dt
    times = np.arange(6) * dt
    pos, vel = [], []
    for t in times:
        if t < z_contact_time:
            pos.append([v * t, 0.0, d / 2 + v * (z_contact_time - t)])
            vel.append([v, 0.0, -v])
        else:
            pos.append([v * t, 0.0, d / 2 + v * (t - z_contact_time)])
            vel.append([v, 0.0, v])
    a = contact_check(times, np.array(pos), np.array(vel), d, 1.0, 0.0)
    assert a["contacts"] == 1 and a["step"] == 2
    assert a["velocity_error"] == 0.0
    assert a["position_error"] < 1e-18
    assert a["t_contact"] == pytest.approx(z_contact_time, rel=1e-12)
    # The same path judged as a centre contact (a particle of zero size) is wrong by ~ the step's travel
    b = contact_check(times, np.array(pos), np.array(vel), 0.0, 1.0, 0.0)
    assert b["position_error"] > 1e-8


def test_conservation_of_a_random_elastic_collision() -> None:
    rng = np.random.default_rng(3)
    m = np.array([2.0, 2.0])
    before = np.array([[0.0, 0.0, -0.05], [0.0, 0.0, 0.05]])
    g = rng.normal(size=3)
    g *= np.linalg.norm(before[0] - before[1]) / np.linalg.norm(g)
    after = np.array([g / 2, -g / 2])
    c = conservation(m, before, after)
    assert c["momentum_error"] < 1e-15 and c["energy_error"] < 1e-14
    c = conservation(m, before, after * 1.001)
    assert c["energy_error"] == pytest.approx(2e-3, rel=1e-2)


def test_settle_time_and_linear_fit() -> None:
    t = np.arange(5.0)
    h = np.array([np.nan, 3.0, 1.0001, 1.0, 1.0])
    assert settle_time(t, h, 1.0) == 2.0
    assert settle_time(t, np.array([np.nan, 1.0, 1.0, 1.0, 2.0]), 1.0) is None
    f = linear_fit(t, 2 * t + 1)
    assert f["rate"] == pytest.approx(2.0) and f["r2"] == pytest.approx(1.0)
    assert linear_fit(t, np.zeros(5))["r2"] is None


def _deposition_run(adsorbed: int, rate: float, injected: list[int]) -> dict:
    return {"n_adsorbed": {"both": adsorbed}, "fit": {"both": {"rate": rate}}, "injected": injected[-1],
            "series": {"injected": np.array(injected)}}


def test_deposition_comparison_checks() -> None:
    r = ExperimentResult("deposition", "Deposition", "physics.md, Verification: deposition", "quick")
    compare_deposition(r, _deposition_run(2, 1e-7, [0, 5, 9]), _deposition_run(15, 9e-7, [0, 5, 9]))
    checks = {c.name: c for c in r.checks}
    assert checks["Brownian on deposits more than Brownian off"].passed
    assert checks["same seed, same injection: injected count equal at every time step"].passed
    assert r.data["comparison"]["ratio_adsorbed"] == 7.5
    r = ExperimentResult("deposition", "Deposition", "physics.md, Verification: deposition", "quick")
    compare_deposition(r, _deposition_run(3, 1e-7, [0, 5, 9]), _deposition_run(3, 2e-7, [0, 6, 9]))
    assert not r.passed and {c.name for c in r.failures()} == {
        "Brownian on deposits more than Brownian off", "same seed, same injection: injected count equal at every time step"}


# --------------------------------------------------------------------------
# Scenes, registry, report
# --------------------------------------------------------------------------


def test_scene_data_overrides_and_removes_keys() -> None:
    d = scene_data("drag_d1um_m10", {"run.end_time": 1e-3, "physics.coupling": "oneWay", "run.write_interval": None})
    assert d["run"]["end_time"] == 1e-3 and d["physics"]["coupling"] == "oneWay"
    assert "write_interval" not in d["run"]
    with pytest.raises(PycolloidError, match="no_such_case"):
        scene_data("no_such_case")


def test_registry_names_every_experiment() -> None:
    spec11 = ["wall_collision", "particle_collision", "drag", "capture", "microchannel", "deposition"]
    assert list(EXPERIMENTS)[:6] == spec11  # the order of physics.md, Verification cases, then the issues' experiments
    assert "wall_hydrodynamics" in EXPERIMENTS
    for name in EXPERIMENTS:
        module = experiment(name)
        assert module.NAME == name and callable(module.run) and module.TITLE and module.SPEC
    assert experiment("wall-collision").NAME == "wall_collision"
    with pytest.raises(PycolloidError, match="accepted: wall_collision, particle_collision"):
        experiment("drag_typo")


def test_unknown_experiment_fails_before_anything_runs(tmp_path: Path) -> None:
    with pytest.raises(PycolloidError, match="unknown verification experiment"):
        run_experiments(["drag", "nope"], tmp_path / "out")
    assert not (tmp_path / "out").exists()
    proc = subprocess.run([sys.executable, "-m", "pycolloid.cli", "verify", "nope", "--out", str(tmp_path / "o")],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 1 and "unknown verification experiment 'nope'" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_report_renders_and_merges(tmp_path: Path) -> None:
    a = ExperimentResult("drag", "Drag", "physics.md, Verification: drag", "quick")
    a.check("one", True, 1e-16, "<= 1e-3")
    a.check("two", False, 0.05, "<= 1e-3", "a known limitation", required=False)
    a.tables.append(Table("T", ["x", "y|z"], [[1.5, "a|b"]]))
    a.data["series"] = np.arange(5000.0)
    a.data["bad"] = math.nan
    assert a.passed
    report_module.write(tmp_path, [a])
    b = ExperimentResult("capture", "Capture", "physics.md, Verification: colloidal capture", "quick")
    b.check("three", False, 2e-3, "<= 1e-4")
    assert not b.passed
    path = report_module.write(tmp_path, [b])
    store = json.loads((tmp_path / "results.json").read_text())
    assert set(store["experiments"]) == {"drag", "capture"}  # the earlier entry stays
    assert len(store["experiments"]["drag"]["data"]["series"]) == report_module.MAX_SERIES
    assert store["experiments"]["drag"]["data"]["series"][-1] == 4999.0
    assert store["experiments"]["drag"]["data"]["bad"] is None
    text = path.read_text()
    assert text.index("## Drag") < text.index("## Capture")  # the order of physics.md, Verification cases
    assert "| PASS |" in text and "**FAIL**" in text and "known limitation, not required" in text
    assert "y\\|z" in text and "a\\|b" in text
    assert ExperimentResult.from_dict(store["experiments"]["capture"]).checks[0].measured == 2e-3


def test_json_safe() -> None:
    assert json_safe({"a": np.float64(1.5), "b": np.array([1, 2]), "c": math.inf, "d": Path("x"), 1: np.bool_(True)}) == {
        "a": 1.5, "b": [1, 2], "c": None, "d": "x", "1": True}


# --------------------------------------------------------------------------
# The quick suite, run once
# --------------------------------------------------------------------------


@pytest.fixture(scope="session")
def quick_suite(solver: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, ExperimentResult], float]:
    out = tmp_path_factory.mktemp("verify")
    started = time.perf_counter()
    results = run_experiments(SUITE, out, full=False)
    return out, {r.name: r for r in results}, time.perf_counter() - started


def _failures(r: ExperimentResult) -> str:
    return "\n".join(f"{c.name}: {c.measured} (required {c.tolerance}) {c.detail}" for c in r.failures() if c.required)


@pytest.mark.solver
@pytest.mark.slow
def test_quick_suite_runs_within_budget(quick_suite: tuple[Path, dict[str, ExperimentResult], float]) -> None:
    _, results, wall = quick_suite
    print(f"quick verification suite: {wall:.0f} s; " + ", ".join(f"{n} {r.wall_time:.0f} s" for n, r in results.items()))
    assert list(results) == SUITE
    assert wall < QUICK_BUDGET


@pytest.mark.solver
@pytest.mark.slow
@pytest.mark.parametrize("name", SUITE)
def test_quick_experiment_passes(quick_suite: tuple[Path, dict[str, ExperimentResult], float], name: str) -> None:
    r = quick_suite[1][name]
    assert r.checks, "no checks recorded"
    assert r.passed, _failures(r)


@pytest.mark.solver
@pytest.mark.slow
def test_quick_suite_acceptance_figures(quick_suite: tuple[Path, dict[str, ExperimentResult], float]) -> None:
    """The issue's numbers, read back from results.json."""
    out, _, _ = quick_suite
    exps = json.loads((out / "results.json").read_text())["experiments"]
    # Wall collisions: the four pairs, velocity after = Eqs. 4.46/4.48 to 1e-12, contact mid-step at the surface
    wall = exps["wall_collision"]["data"]
    assert {k for k in wall} == {"e1_mu0", "e0_mu1", "e0_mu0", "e1_mu1"}
    for v in wall.values():
        assert v["velocity_error"] <= 1e-12 and v["position_error"] <= 1e-15
    # Particle collisions: head-on and offset, momentum and energy to 1e-12
    pc = exps["particle_collision"]["data"]
    for case in ("pcoll_headon", "pcoll_offset"):
        assert pc[case]["momentum_error"] <= 1e-12 and pc[case]["energy_error"] <= 1e-12
    # Drag: one-way within 0.1 % of Eq. 6.4 on the finest mesh, for the three diameters
    drag = exps["drag"]["data"]
    for label in ("0p1um", "1um", "10um"):
        d = drag[f"oneWay_d{label}"]
        assert abs(d["velocity"]["40"] / d["stokes"] - 1) <= 1e-3
        assert d["richardson"]["gci_fine"] == 0.0
        assert "richardson" in drag[f"twoWay_d{label}"]
    # Capture: 27 runs; 1e-4 at 0.01 and 0.001 M; captured at 0.1 M
    cap = {k: v for k, v in exps["capture"]["data"].items() if k.startswith("capture_")}
    assert len(cap) == 27
    for v in cap.values():
        if v["concentration"] == 0.1:
            assert v["h_star"] is None and v["adsorbed"][-1] and v["h_final"] <= 1e-9
        else:
            assert v["relative_error"] <= 1e-4
    # Microchannel: 8 runs, nothing lost
    mc = exps["microchannel"]["data"]
    assert sorted(mc) == [f"micro{n}" for n in range(1, 9)]
    for v in mc.values():
        assert v["injected"] + v["initial"] == v["mobile"] + v["adsorbed"] + v["exited"]
    # Deposition: Brownian motion off and on, same injection; on deposits more (and at a higher fitted rate)
    dep = exps["deposition"]
    for run in ("brownian_off", "brownian_on"):
        v = dep["data"][run]
        assert v["brownian"] == (run == "brownian_on") and v["time_reached"] == pytest.approx(0.2)
        assert v["injected"] + v["initial"] == v["mobile"] + v["adsorbed"] + v["exited"]
        assert v["n_adsorbed"]["both"] == v["adsorbed"] == v["n_adsorbed"]["bottom"] + v["n_adsorbed"]["top"]
    cmp = dep["data"]["comparison"]
    assert cmp["adsorbed_on"] > cmp["adsorbed_off"] and cmp["rate_on"] > cmp["rate_off"]
    assert dep["data"]["brownian_off"]["injected"] == dep["data"]["brownian_on"]["injected"] > 5000
    checks = {c["name"]: c for c in dep["checks"]}
    for name in ("Brownian on deposits more than Brownian off",
                 "same seed, same injection: injected count equal at every time step",
                 "Brownian off: no lost particle at any time step", "Brownian on: no lost particle at any time step",
                 "Brownian on: bottom wall: θ(t) never decreases"):
        assert checks[name]["passed"] and checks[name]["required"], name
    rates = dep["tables"][0]
    assert rates["columns"][:7] == ["run", "adsorbed bottom", "adsorbed top", "adsorbed", "θ", "rate [1/s]",
                                    "R² of the fit"]
    assert {"injected", "exited"} <= set(rates["columns"])
    assert [row[0] for row in rates["rows"]] == ["Brownian off", "Brownian on"]
    # Wall hydrodynamics: the solver's corrections = physics, lambda_perp vs Brenner, settling, barometric
    wh = {c["name"]: c for c in exps["wall_hydrodynamics"]["checks"]}
    for sym in ("λ⊥", "λ∥"):
        assert wh[f"solver {sym} = pycolloid.physics"]["measured"] <= 1e-12
    assert wh["fast λ⊥ (solver) within 0.5 % of Brenner's (1961) exact series over 1e-3 <= h/a <= 1e3"][
        "measured"] < 5e-3
    assert all(c["passed"] for c in wh.values())
    # The report and its figures
    text = (out / "report.md").read_text()
    for name in ("wall_collision", "particle_collision", "drag", "capture", "microchannel", "deposition",
                 "wall_hydrodynamics"):
        assert (out / "figures" / f"{name}.png").is_file()
        assert f"figures/{name}.png" in text
    assert "Table 7.1" in text and "Table 7.2" in text and "GCI_fine" in text


@pytest.mark.solver
def test_resume_keeps_finished_cases_and_rewrites_changed_ones(solver: Path, tmp_path: Path) -> None:
    from pycolloid.verify import particle_collision

    first = particle_collision.run(tmp_path)
    log = tmp_path / "cases" / "quick" / "particle_collision" / "pcoll_headon" / "log.colloidalFoam"
    stamp = log.stat().st_mtime_ns
    again = particle_collision.run(tmp_path, resume=True)
    assert log.stat().st_mtime_ns == stamp  # finished with the same scene: not run again
    assert again.passed and again.data["pcoll_headon"]["energy_after"] == first.data["pcoll_headon"]["energy_after"]
    spent = json.loads((log.parent / "verify-wall-time.json").read_text())["wall_time"]
    assert spent > 0  # the first run's solver time is kept for the report
    changed = particle_collision.jobs(tmp_path, full=False)[0]
    changed.scene["run"]["end_time"] = 2.5e-5  # another scene in the same folder: written afresh
    runs = run_cases([changed], resume=True)
    assert runs[changed.name].ok and log.stat().st_mtime_ns != stamp
    assert not (tmp_path / "cases" / "full").exists()


@pytest.mark.solver
def test_a_stopped_batch_keeps_the_time_its_cases_spent(solver: Path, tmp_path: Path) -> None:
    """Ctrl-C on a batch (two cases at once): each solver writes its time and stops, and the wall time it spent
    is recorded, so that the resumed run's cost column adds to it rather than starting from 0."""
    script = f"""
import tomllib
from pathlib import Path
from pycolloid.batch import CaseJob, run_cases
data = tomllib.loads(Path({str(ROOT / "cases" / "attachment" / "scene.toml")!r}).read_text())
data["run"].update(end_time=60.0, write_interval=1.0)
data["injection"]["end"] = 60.0
run_cases([CaseJob(n, data, Path({str(tmp_path)!r}) / n) for n in ("a", "b")], workers=2)
"""
    proc = subprocess.Popen([sys.executable, "-c", script])
    logs = [tmp_path / n / "log.colloidalFoam" for n in ("a", "b")]
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not all(
            log.is_file() and log.read_text(errors="replace").count("\nTime = ") > 200 for log in logs):
        time.sleep(0.5)
    time.sleep(2.0)
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=120) != 0  # the batch re-raises the interruption
    for log in logs:
        spent = json.loads((log.parent / "verify-wall-time.json").read_text())["wall_time"]
        assert spent > 2.0  # the solver ran for more than the 2 s before the signal
        assert "Time = 60" not in log.read_text()  # stopped, not finished
