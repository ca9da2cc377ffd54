"""The demo a new user sees first: `pycolloid new --example default`, `run` with its output
redirected (no terminal), `summary`.  It must deposit, keep a log readable, and its summary's
rate must be its adsorbed count over its duration."""

from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from pycolloid.results import load_case
from pycolloid.scene import Scene

pytestmark = [pytest.mark.solver, pytest.mark.slow]

CLI = [sys.executable, "-m", "pycolloid.cli"]
PROGRESS_LINE = re.compile(r"^\S+: +\d+%  t = ")


def cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*CLI, *args], capture_output=True, text=True, check=False, stdin=subprocess.DEVNULL)


@pytest.fixture(scope="module")
def demo(solver: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, subprocess.CompletedProcess[str]]:
    case = tmp_path_factory.mktemp("demo") / "default"
    made = cli("new", "--example", "default", str(case))
    assert made.returncode == 0, made.stderr
    run = cli("run", str(case))  # stdout and stderr are pipes: not a terminal
    assert run.returncode == 0, run.stderr
    return case, run


def test_demo_scene_has_its_physics_on() -> None:
    from pycolloid.resources import example_scene

    scene = Scene.from_toml(example_scene("default"))
    assert scene.physics.brownian and scene.physics.adsorption
    assert scene.physics.van_der_waals != "none" and scene.physics.double_layer != "none"
    # Favourable: 0.1 M NaCl screens the double layer to a Debye length of ~1 nm
    assert scene.colloidal.concentration >= 0.1


def test_non_tty_run_writes_few_plain_progress_lines(demo: tuple[Path, subprocess.CompletedProcess[str]]) -> None:
    case, run = demo
    output = run.stdout + run.stderr
    assert "\r" not in output and "\x1b[" not in output  # no bar frames, no cursor control
    lines = [line for line in output.splitlines() if PROGRESS_LINE.match(line)]
    assert 5 <= len(lines) <= 20, output
    assert all("particles" in line and "adsorbed" in line for line in lines[1:]), lines
    assert all("ETA" in line for line in lines[:-1]) and "100%" in lines[-1], lines
    # Percentages increase through the run
    percents = [int(re.search(r"(\d+)%", line).group(1)) for line in lines]  # type: ignore[union-attr]
    assert percents == sorted(percents) and percents[-1] == 100
    # The full solver output still goes to the log
    log = (case / "log.colloidalFoam").read_text()
    assert log.count("\nTime = ") >= 1000


def test_demo_deposits_and_its_summary_agrees(demo: tuple[Path, subprocess.CompletedProcess[str]]) -> None:
    case, run = demo
    summary = load_case(case).summary()
    assert summary.adsorbed >= 20  # ~100 with the shipped seed
    assert summary.injected is not None and summary.injected > 500
    # Every particle is in the domain (adsorbed ones too) or has left it
    assert summary.in_domain + summary.exited == summary.injected + summary.initial
    # The solver's own last "Cloud:" line (the run's summary) says the same
    counts = dict(re.findall(r"(adsorbed|injected|exited) (\d+)", run.stdout))
    assert int(counts["adsorbed"]) == summary.adsorbed and int(counts["injected"]) == summary.injected
    # Rate = adsorbed / duration, Poisson error sqrt(N) / duration
    assert summary.duration == pytest.approx(1.0, rel=1e-6)
    assert summary.deposition_rate * summary.duration == pytest.approx(summary.adsorbed, rel=1e-9)
    assert summary.deposition_rate_error == pytest.approx(math.sqrt(summary.adsorbed) / summary.duration, rel=1e-9)
    # Everything deposits on the bottom wall (the injection layer is there); its coverage is sum pi a^2 / area
    walls = {w.name: w for w in summary.walls}
    assert walls["bottom"].adsorbed == summary.adsorbed and walls["top"].adsorbed == 0
    bottom = walls["bottom"]
    assert bottom.area == pytest.approx(2e-3 * 0.2e-3, rel=1e-9)
    assert bottom.coverage == pytest.approx(summary.adsorbed * math.pi * 0.25e-6**2 / bottom.area, rel=1e-6)
    assert bottom.flux == pytest.approx(summary.adsorbed / (bottom.area * summary.duration), rel=1e-9)


def test_summary_command_prints_and_writes_json(demo: tuple[Path, subprocess.CompletedProcess[str]]) -> None:
    case, _ = demo
    text = cli("summary", str(case))
    assert text.returncode == 0, text.stderr
    n = load_case(case).summary().adsorbed
    assert f"adsorbed {n}" in text.stdout and "deposition rate" in text.stdout and "coverage" in text.stdout
    data = json.loads(cli("summary", str(case), "--json").stdout)
    assert data["adsorbed"] == n
    assert data["deposition_rate"] * (data["time"] - data["start_time"]) == pytest.approx(n, rel=1e-9)


def test_summary_without_the_table_reads_the_last_write_time(demo: tuple[Path, subprocess.CompletedProcess[str]],
                                                             tmp_path: Path) -> None:
    case, _ = demo
    copy = tmp_path / "copy"
    shutil.copytree(case, copy, ignore=shutil.ignore_patterns("postProcessing", "processor*"))
    with_table, without = load_case(case).summary(), load_case(copy).summary()
    assert without.source == "write times" and with_table.source == "postProcessing table"
    assert without.adsorbed == with_table.adsorbed and without.in_domain == with_table.in_domain
    by_name = {w.name: w for w in with_table.walls}
    for wall in without.walls:
        assert wall.adsorbed == by_name[wall.name].adsorbed
        assert wall.coverage == pytest.approx(by_name[wall.name].coverage, rel=1e-6, abs=1e-15)


def test_summary_of_an_unrun_case_counts_the_seeded_particles(tmp_path: Path) -> None:
    made = cli("new", "--example", "default", str(tmp_path / "fresh"))
    assert made.returncode == 0, made.stderr
    summary = load_case(tmp_path / "fresh").summary()
    assert summary.source == "write times" and summary.duration == 0
    assert summary.in_domain == 3 and summary.adsorbed == 0 and math.isnan(summary.deposition_rate)
    proc = cli("summary", str(tmp_path / "nowhere"))
    assert proc.returncode == 2 and "nowhere" in proc.stderr  # click: the folder does not exist


def test_progress_and_quiet_options(solver: Path, tmp_path: Path) -> None:
    case = tmp_path / "short"
    assert cli("new", "--example", "default", str(case)).returncode == 0
    control = case / "system" / "controlDict"
    control.write_text(re.sub(r"(?m)^endTime\s+[^;]+;", "endTime 0.05;", control.read_text()))
    quiet = cli("run", str(case), "--quiet")
    assert quiet.returncode == 0 and quiet.stdout == "" and quiet.stderr == "", quiet.stderr
    lines = cli("run", str(case), "--force", "--progress", "lines")
    assert len([x for x in lines.stderr.splitlines() if PROGRESS_LINE.match(x)]) == 10
    none = cli("run", str(case), "--force", "--progress", "none")
    assert none.returncode == 0 and not [x for x in none.stderr.splitlines() if PROGRESS_LINE.match(x)]
    assert "finished" in none.stdout
    bad = cli("run", str(case), "--force", "--progress", "sometimes")
    assert bad.returncode == 2 and "sometimes" in bad.stderr
