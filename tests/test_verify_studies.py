"""The three speed-accuracy studies run by `pycolloid verify studies` and land in the report."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from pycolloid.verify import studies


@pytest.fixture(scope="module")
def verified(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("verify-studies")
    proc = subprocess.run([sys.executable, "-m", "pycolloid.cli", "verify", "studies", "--out", str(out)],
                          capture_output=True, text=True, timeout=900, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return out


def test_studies_pass_with_issue7_figures(verified: Path) -> None:
    entry = json.loads((verified / "results.json").read_text())["experiments"]["studies"]
    assert entry["passed"] and entry["variant"] == "quick"
    checks = {c["name"]: c for c in entry["checks"]}
    sub = checks["dt: capture-separation error at dt = 1e-3 s with sub-stepping"]
    assert sub["passed"] and sub["measured"] < studies.SUBSTEP_ERROR
    speedup = checks["dt: at equal accuracy, the best setting is cheaper than the plain small-dt run"]
    assert speedup["measured"] >= studies.CHEAPER
    # Without sub-stepping dt = 1e-3 s is far off: the check must be able to fail
    assert checks["dt: the thesis's explicit force at dt = 1e-3 s (no sub-stepping) is inaccurate"]["measured"] > 0.1
    assert entry["data"]["mesh"]["worst_one_way_error"] < studies.MESH_ERROR


def test_each_study_leaves_csv_plot_and_table_in_report(verified: Path) -> None:
    report = (verified / "report.md").read_text()
    for name in studies.STUDIES:
        folder = verified / "studies" / "quick" / name
        assert (folder / "results.csv").stat().st_size > 0
        assert (folder / "accuracy_cost.png").stat().st_size > 1000
        assert f"(studies/quick/{name}/accuracy_cost.png)" in report
        assert f"**Study {name}:" in report
