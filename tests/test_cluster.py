"""Running beyond one process: mpirun with a hostfile, standalone job scripts (bash, Slurm),
a study as a Slurm job array, and the warning when more ranks than cores are asked for.

The job script must need no Python: it is run here with `python` and `python3` on
PATH replaced by commands that fail, and its run must give the same particles as
`pycolloid run --np 2` on the same case."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from pycolloid.casegen import new_case
from pycolloid.resources import example_scene
from pycolloid.results import load_case
from pycolloid.run import case_state, oversubscription_note, run_case

pytestmark = [pytest.mark.solver, pytest.mark.slow]

CLI = [sys.executable, "-m", "pycolloid.cli"]
END_TIME = 0.1  # 200 steps of the demo: a few seconds on two ranks


def cli(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*CLI, *args], capture_output=True, text=True, check=False, stdin=subprocess.DEVNULL,
                          env=env)


def short_demo(where: Path) -> Path:
    case = new_case(example_scene("default"), where)
    control = case / "system" / "controlDict"
    control.write_text(re.sub(r"(?m)^endTime\s+[^;]+;", f"endTime {END_TIME};", control.read_text()))
    return case


def last_counts(log: Path) -> dict[str, int]:
    lines = [line for line in log.read_text().splitlines() if line.startswith("Cloud:")]
    assert lines, f"no Cloud: line in {log}"
    return {k: int(v) for k, v in re.findall(r"([a-zA-Z]+) (\d+)", lines[-1])}


def assert_same_particles(a: Path, b: Path) -> None:
    """The final clouds of two runs: the same particles at the same places."""
    pa, pb = load_case(a)[-1].sorted_by_id(), load_case(b)[-1].sorted_by_id()
    assert pa.time == pytest.approx(END_TIME) and pb.time == pytest.approx(END_TIME)
    assert len(pa) == len(pb) > 50
    assert np.array_equal(pa.key, pb.key)
    assert np.array_equal(pa.adsorbed, pb.adsorbed)
    np.testing.assert_allclose(pa.positions, pb.positions, rtol=0, atol=1e-12)


@pytest.fixture(scope="module")
def reference(solver: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """`pycolloid run --np 2` of the short demo."""
    case = short_demo(tmp_path_factory.mktemp("reference") / "case")
    result = run_case(case, np=2, progress=False)
    assert result.finished and result.counts["injected"] > 100
    return case


def _no_python_path(tmp_path: Path) -> str:
    shims = tmp_path / "no-python"
    shims.mkdir()
    for name in ("python", "python3"):
        (shims / name).write_text("#!/bin/sh\necho 'a job script must not need Python' >&2\nexit 97\n")
        (shims / name).chmod(0o755)
    return f"{shims}{os.pathsep}/usr/local/bin:/usr/bin:/bin"


def test_job_script_runs_with_bash_and_matches_pycolloid_run(reference: Path, tmp_path: Path) -> None:
    case = short_demo(tmp_path / "case")
    made = cli("script", str(case), "--np", "2")
    assert made.returncode == 0, made.stderr
    script = Path(made.stdout.strip())
    assert script == case / "run.sh" and os.access(script, os.X_OK)
    text = script.read_text()
    commands = [line for line in text.splitlines() if not line.lstrip().startswith("#")]
    assert not [line for line in commands if "python" in line.lower()] and "#SBATCH" not in text
    for step in ("decomposePar", "mpirun -np 2", "reconstructPar"):
        assert step in text
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "OMPI_", "VIRTUAL_ENV"))}
    env["PATH"] = _no_python_path(tmp_path)
    proc = subprocess.run(["bash", str(script)], capture_output=True, text=True, env=env, check=False,
                          cwd=tmp_path, stdin=subprocess.DEVNULL, timeout=500)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "finished:" in proc.stdout and "Cloud:" in proc.stdout
    assert case_state(case).finished and not case_state(case).unreconstructed
    assert last_counts(case / "log.colloidalFoam") == last_counts(reference / "log.colloidalFoam")
    assert_same_particles(case, reference)
    # A second run over the results is refused: nothing is overwritten
    again = subprocess.run(["bash", str(script)], capture_output=True, text=True, env=env, check=False)
    assert again.returncode == 1 and "has results" in again.stderr


def test_slurm_script_has_sbatch_lines(solver: Path, tmp_path: Path) -> None:
    case = short_demo(tmp_path / "case")
    made = cli("script", str(case), "--np", "4", "--scheduler", "slurm", "--time", "02:30:00",
               "--partition", "short", "--sbatch", "--account=colloids")
    assert made.returncode == 0, made.stderr
    text = (case / "run.sbatch").read_text()
    head = [line for line in text.splitlines() if line.startswith("#SBATCH")]
    assert head == ["#SBATCH --job-name=colloidalFoam-case", "#SBATCH --ntasks=4", "#SBATCH --time=02:30:00",
                    f"#SBATCH --output={case}/log.slurm-%j", "#SBATCH --partition=short", "#SBATCH --account=colloids"]
    assert text.splitlines()[1].startswith("#SBATCH")  # right after the shebang, where sbatch reads them
    assert "mpirun -np 4" in text
    assert (case / "constant" / "polyMesh" / "owner").exists()  # meshed here: the split is chosen from the mesh
    _, d = __import__("pycolloid.foamfile", fromlist=["read_foam_file"]).read_foam_file(
        case / "system" / "decomposeParDict")
    assert d["numberOfSubdomains"] == 4
    bad = cli("script", str(case), "--scheduler", "slurm", "--time", "soon")
    assert bad.returncode == 1 and "--time 'soon'" in bad.stderr and "01:00:00" in bad.stderr


def test_hostfile_run_with_real_mpirun_matches(reference: Path, tmp_path: Path) -> None:
    hostfile = tmp_path / "hosts"
    hostfile.write_text("# one line per host\nlocalhost slots=2\n")
    case = short_demo(tmp_path / "case")
    proc = cli("run", str(case), "--np", "2", "--hostfile", str(hostfile), "--progress", "none")
    assert proc.returncode == 0, proc.stderr
    assert "warning" not in proc.stderr  # 2 ranks, 2 slots
    assert last_counts(case / "log.colloidalFoam") == last_counts(reference / "log.colloidalFoam")
    assert_same_particles(case, reference)


def test_more_ranks_than_slots_warns_on_screen_and_in_the_log(solver: Path, tmp_path: Path) -> None:
    hostfile = tmp_path / "hosts"
    hostfile.write_text("localhost slots=1\n")
    case = short_demo(tmp_path / "case")
    control = case / "system" / "controlDict"
    control.write_text(re.sub(r"(?m)^endTime\s+[^;]+;", "endTime 0.05;", control.read_text()))  # one write
    proc = cli("run", str(case), "--np", "2", "--hostfile", str(hostfile), "--progress", "none")
    assert proc.returncode == 0, proc.stderr
    assert "--np 2 is more than the 1" in proc.stderr and "oversubscribed" in proc.stderr
    assert "oversubscribed" in (case / "log.colloidalFoam").read_text().splitlines()[0]
    cores = os.cpu_count() or 1
    note = oversubscription_note(cores + 1)
    assert note is not None and f"--np {cores + 1} is more than the {cores} cores" in note
    assert oversubscription_note(cores) is None


def test_study_slurm_array_writes_one_task_per_case(solver: Path, tmp_path: Path) -> None:
    out = tmp_path / "sweep"
    proc = cli("study", str(example_scene("default")), "--vary", "run.dt=5e-4,1e-3", "--set", "run.end_time=0.01",
               "--set", "run.write_interval=0.01",
               "--slurm-array", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    script = out / "study.sbatch"
    text = script.read_text()
    assert "#SBATCH --array=0-1" in text and "#SBATCH --ntasks=1" in text
    cases = sorted((out / "cases").iterdir())
    assert [c.name for c in cases] == ["00_dt0.0005", "01_dt0.001"]
    assert not list(out.glob("results.csv"))  # nothing ran
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "OMPI_"))}
    env.update(PATH=_no_python_path(tmp_path), SLURM_ARRAY_TASK_ID="1")
    ran = subprocess.run(["bash", str(script)], capture_output=True, text=True, env=env, check=False)
    assert ran.returncode == 0, ran.stderr[-2000:]
    assert case_state(cases[1]).finished and not case_state(cases[0]).result_times
    steps = (cases[1] / "log.colloidalFoam").read_text().count("\nTime = ")
    assert steps == 10  # 0.01 s at dt = 1e-3
