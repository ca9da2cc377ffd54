"""`pycolloid verify wall_hydrodynamics` (λ⊥, λ∥ against h/a, settling, barometric) and its report."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pycolloid.verify import ExperimentResult, report, wall_hydrodynamics

pytestmark = pytest.mark.solver


@pytest.fixture(scope="module")
def verified(solver: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, ExperimentResult]:
    out = tmp_path_factory.mktemp("verify-wall-hydrodynamics")
    result = wall_hydrodynamics.run(out)
    report.write(out, [result])
    return out, result


def test_wall_hydrodynamics_passes_with_issue10_figures(verified: tuple[Path, ExperimentResult]) -> None:
    out, result = verified
    failures = [f"{c.name}: {c.measured} ({c.tolerance}) {c.detail}" for c in result.failures()]
    assert result.passed and not failures, failures
    checks = {c.name: c for c in result.checks}
    for sym in ("λ⊥", "λ∥", "shear factor f*", "dλ⊥/d(h/a)"):
        assert checks[f"solver {sym} = pycolloid.physics"].measured <= 1e-12
    # Brenner's series: the requirement is 0.5 %; measured 2.6e-5 (at h/a = 0.98)
    assert checks["fast λ⊥ (solver) within 0.5 % of Brenner's (1961) exact series over 1e-3 <= h/a <= 1e3"].measured < 3e-5
    lub = result.data["corrections"]["lubrication_perp_deviation"]
    assert lub["0.001"] < 3e-3 and lub["1e-07"] < 1e-6  # lambda_perp h/a -> 1
    for direction in ("normal", "parallel"):
        s = result.data[f"settling_{direction}"]
        assert s["max_error"] < 1e-2 and min(s["x"]) < 0.0101 and max(s["x"]) > 99.9
    drift, no_drift = result.data["barometric_drift"], result.data["barometric_no_drift"]
    assert drift["ks"] < 0.05 and abs(drift["mean_ratio"] - 1) < 0.05
    assert no_drift["ks"] > 0.2 and no_drift["low_ratio"] > 3
    # The table at a few h/a, the figures, the report
    rows = result.tables[0].rows
    assert [float(r[0]) for r in rows] == list(wall_hydrodynamics.X_TABLE)
    for f in ("wall_hydrodynamics.png", "wall_hydrodynamics_runs.png"):
        assert (out / "figures" / f).stat().st_size > 20_000
    text = (out / "report.md").read_text()
    assert "## Wall hydrodynamics" in text and "figures/wall_hydrodynamics.png" in text
    entry = json.loads((out / "results.json").read_text())["experiments"]["wall_hydrodynamics"]
    assert entry["spec"] == "physics.md, Verification: wall hydrodynamics" and entry["passed"]


def test_resume_keeps_the_no_drift_case(verified: tuple[Path, ExperimentResult]) -> None:
    """The patched case (drift off) is recorded as such: resumed, it is not rewritten nor run again."""
    out, first = verified
    case = out / "cases" / "quick" / "wall_hydrodynamics" / "barometric_no_drift"
    assert "drift           false;" in (case / "constant" / "particleProperties").read_text()
    assert "patch: pycolloid.verify.wall_hydrodynamics.without_drift" in (case / "verify-scene.json").read_text()
    stamp = (case / "log.colloidalFoam").stat().st_mtime_ns
    again = wall_hydrodynamics.run(out, resume=True)
    assert (case / "log.colloidalFoam").stat().st_mtime_ns == stamp
    assert again.passed and again.data["barometric_no_drift"]["ks"] == first.data["barometric_no_drift"]["ks"]
