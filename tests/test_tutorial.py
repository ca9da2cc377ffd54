"""docs/tutorial.py runs as a user runs it (scene -> run -> results -> figure) and says what it found."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from pycolloid.results import load_case

pytestmark = [pytest.mark.solver, pytest.mark.slow]

TUTORIAL = Path(__file__).resolve().parent.parent / "docs" / "tutorial.py"


def test_tutorial_runs_and_draws_its_figure(solver: Path, tmp_path: Path) -> None:
    proc = subprocess.run([sys.executable, str(TUTORIAL), str(tmp_path), "--end-time", "0.3"], cwd=tmp_path,
                          capture_output=True, text=True, check=False, stdin=subprocess.DEVNULL, timeout=500)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    figure = tmp_path / "tutorial.png"
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and figure.stat().st_size > 20_000
    summary = load_case(tmp_path / "case").summary()
    assert summary.time == pytest.approx(0.3, rel=1e-6)
    assert summary.adsorbed > 0
    assert f"adsorbed {summary.adsorbed}" in proc.stdout
    m = re.search(r"deposition rate ([\d.e+-]+) \+- ([\d.e+-]+) particles/s", proc.stdout)
    assert m is not None, proc.stdout
    assert float(m.group(1)) * 0.3 == pytest.approx(summary.adsorbed, rel=2e-4)  # printed to 4 digits
    assert len(re.findall(r"(?m)^case: +\d+%", proc.stderr)) == 10  # progress="lines"
