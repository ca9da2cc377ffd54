"""Nothing lost, nothing silent: --force on folders pycolloid did not write, runs that end between
write times, resuming from damaged time folders, and signals to pycolloid (SIGTERM, SIGHUP, SIGKILL)
during serial and 2-rank runs of the real solver.

Cases are small seeded channels with injection and Brownian motion (so that a resumed run that
does not continue the state exactly shows in the counts); each run takes about a second.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from pycolloid import foamfile
from pycolloid.casegen import CaseExistsError, new_case, write_case
from pycolloid.errors import PycolloidError
from pycolloid.results import CASE_MARKER, CLOUD_NAME, load_case, match_by_id, time_dirs
from pycolloid.run import _set_entry, case_state, run_case, time_problem
from pycolloid.scene import Scene

SCENE: dict[str, Any] = {
    "seed": 3,
    "geometry": {"kind": "channel", "lengths": [1e-3, 2e-4, 1e-4]},
    "mesh": {"cells": [20, 4, 2]},
    "fluid": {"nu": 9e-7, "rho": 1050.0, "inlet_velocity": 1e-3, "initial_velocity": [1e-3, 0.0, 0.0]},
    "particles": {"rho_p": 1050.0},
    "injection": {"model": "perStep", "end": 1000.0, "box_min": [1e-5, 2e-6, 2e-6],
                  "box_max": [2e-4, 1.98e-4, 9.8e-5], "velocity_mean": [1e-3, 0, 0],
                  "diameter_mean": 1e-6, "count_mean": 3.0, "count_variance": 3.0},
    "physics": {"collision": "none", "brownian": True, "adsorption": True, "van_der_waals": "Gregory"},
    "colloidal": {"hamaker": 1e-20},
    "run": {"dt": 0.01, "end_time": 0.3, "write_control": "runTime", "write_interval": 0.04},
    "parallel": {"n_procs": 2, "method": "simple", "n": [2, 1, 1]},
}


def scene(**run: Any) -> Scene:
    data = {**SCENE, "run": {**SCENE["run"], **run}}
    return Scene.from_dict(data, source="tests/test_fault_injection.py")


def cli(*args: str, **kwargs: Any) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, "-c", "from pycolloid.cli import main; main()", *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kwargs)


def accounting(case: Path, name: str) -> dict[str, int]:
    _, d = foamfile.read_foam_file(case / name / "uniform" / "lagrangian" / CLOUD_NAME / "particleAccounting")
    return {k: int(v) for k, v in d.items()}


# --------------------------------------------------------------------------
# --force deletes only what pycolloid wrote


def test_new_force_refuses_a_folder_that_is_not_a_case(tmp_path: Path) -> None:
    mydata = tmp_path / "mydata"
    mydata.mkdir()
    (mydata / "thesis.tex").write_text("x")
    with pytest.raises(CaseExistsError, match=rf"not a case pycolloid wrote \(no {CASE_MARKER}"):
        write_case(scene(), mydata, force=True)
    assert sorted(os.listdir(mydata)) == ["thesis.tex"] and (mydata / "thesis.tex").read_text() == "x"
    assert sorted(os.listdir(tmp_path)) == ["mydata"]  # no temporary folder left


def test_new_force_refuses_the_current_folder_of_a_project(tmp_path: Path) -> None:
    project = tmp_path / "project"
    project.mkdir()
    (project / "notes.md").write_text("mine")
    toml = project / "s.toml"
    toml.write_text((Path(__file__).resolve().parents[1] / "cases" / "default" / "scene.toml").read_text())
    proc = cli("new", "s.toml", ".", "--force", cwd=project)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 1 and "not a case pycolloid wrote" in err and "Traceback" not in err
    assert sorted(os.listdir(project)) == ["notes.md", "s.toml"]


def test_new_force_refuses_a_case_holding_a_user_file(tmp_path: Path) -> None:
    case = write_case(scene(), tmp_path / "case")
    (case / "my_analysis.py").write_text("keep me")
    with pytest.raises(CaseExistsError, match=r"files pycolloid did not write \(my_analysis.py\)"):
        write_case(scene(), case, force=True)
    assert (case / "my_analysis.py").read_text() == "keep me"
    (case / "my_analysis.py").unlink()
    (case / "0" / "stale").write_text("old")
    write_case(scene(), case, force=True)  # a case pycolloid wrote, nothing of the user's: replaced
    assert not (case / "0" / "stale").exists() and (case / CASE_MARKER).is_file()


def test_new_force_replaces_a_case_with_pycolloids_own_outputs(tmp_path: Path) -> None:
    case = write_case(scene(), tmp_path / "case")
    for name in ("verify-scene.json", "study_run.json", "log.colloidalFoam", "0.1", "processor0", "VTK", "damaged"):
        (case / name).mkdir() if "." not in name or name == "0.1" else (case / name).write_text("{}")
    write_case(scene(), case, force=True)
    assert sorted(os.listdir(case)) == sorted([CASE_MARKER, "0", "constant", "system"])


def test_new_force_replaces_a_case_written_before_the_marker(tmp_path: Path) -> None:
    case = write_case(scene(), tmp_path / "case")
    (case / CASE_MARKER).unlink()  # an older pycolloid's case: its controlDict carries the banner
    write_case(scene(), case, force=True)
    assert (case / CASE_MARKER).is_file()


def test_run_force_refuses_a_case_pycolloid_did_not_write(tmp_path: Path) -> None:
    case = write_case(scene(), tmp_path / "case")
    (case / CASE_MARKER).unlink()
    control = case / "system" / "controlDict"
    control.write_text(control.read_text().replace("Written by pycolloid", "Written by hand"))
    (case / "0.5").mkdir()
    (case / "0.5" / "result").write_text("a user's result")
    with pytest.raises(PycolloidError, match="not a case pycolloid wrote"):
        run_case(case, force=True, progress=False)
    assert (case / "0.5" / "result").read_text() == "a user's result"


def test_resume_and_force_together_are_refused(tmp_path: Path) -> None:
    case = write_case(scene(), tmp_path / "case")
    with pytest.raises(PycolloidError, match="contradict"):
        run_case(case, resume=True, force=True, progress=False)
    proc = cli("run", str(case), "--resume", "--force", "--no-progress")
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 1 and "contradict" in err and not (case / "log.colloidalFoam").exists()


@pytest.mark.parametrize("target", ["scene.toml/sub", "/proc/nope"])
def test_new_into_an_impossible_place_is_a_message(tmp_path: Path, target: str) -> None:
    toml = tmp_path / "scene.toml"
    toml.write_text((Path(__file__).resolve().parents[1] / "cases" / "default" / "scene.toml").read_text())
    proc = cli("new", str(toml), target, cwd=tmp_path)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 1 and "Traceback" not in err
    assert "cannot create the case folder" in err


# --------------------------------------------------------------------------
# A run always ends with its end time written


@pytest.mark.solver
@pytest.mark.parametrize(("run", "n_procs"), [
    ({"write_control": "runTime", "write_interval": 0.04}, 1),  # 0.04 does not divide 0.3
    ({"write_control": "runTime", "write_interval": 0.04}, 2),
    ({"write_control": "timeStep", "write_interval": 4}, 1),  # 4 steps do not divide 30
    ({"write_control": "runTime", "write_interval": 0.5}, 1),  # longer than the run
])
def test_a_run_ending_between_write_times_writes_its_end_time(solver: Path, tmp_path: Path,
                                                              run: dict[str, Any], n_procs: int) -> None:
    case = write_case(scene(**run), tmp_path / "case")
    result = run_case(case, np=n_procs, progress=False)
    assert result.finished and result.times[-1] == pytest.approx(0.3)
    if run["write_interval"] == 0.5:
        assert result.times == [0.0, pytest.approx(0.3)]
    else:
        assert result.times[-2] == pytest.approx(0.28)  # the schedule, then the end time
    last = load_case(case)[-1]
    acc = accounting(case, "0.3")
    assert len(last) == acc["inDomain"] == result.counts["particles"] > 0
    assert acc["injected"] == result.counts["injected"]
    again = run_case(case, resume=True, progress=False)
    assert not again.ran
    with pytest.raises(PycolloidError, match="finished") as refused:  # nothing to resume: only --force helps
        run_case(case, progress=False)
    assert "--force" in str(refused.value) and "--resume" not in str(refused.value)


# --------------------------------------------------------------------------
# Resuming from a damaged last time


def _damage_clock(case: Path, name: str) -> None:
    (case / name / "uniform" / "time").unlink()


def _damage_accounting(case: Path, name: str) -> None:
    (case / name / "uniform" / "lagrangian" / CLOUD_NAME / "particleAccounting").unlink()


def _damage_positions(case: Path, name: str) -> None:
    path = case / name / "lagrangian" / CLOUD_NAME / "positions"
    text = path.read_text()
    path.write_text(text[: len(text) // 2])  # a kill half-way through the write


def _damage_cloud_folder(case: Path, name: str) -> None:
    shutil.rmtree(case / name / "lagrangian")


def _damage_field(case: Path, name: str) -> None:
    (case / name / "U").unlink()


DAMAGES = {"uniform/time missing": _damage_clock, "particleAccounting missing": _damage_accounting,
           "positions truncated": _damage_positions, "cloud folder missing": _damage_cloud_folder,
           "field U missing": _damage_field}


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory, solver: Path) -> Path:
    """The uninterrupted run, serial."""
    case = write_case(scene(), tmp_path_factory.mktemp("reference") / "case")
    assert run_case(case, progress=False).finished
    return case


@pytest.mark.solver
@pytest.mark.parametrize("damage", list(DAMAGES))
def test_resume_from_a_damaged_last_time_continues_from_the_last_complete_one(
        reference: Path, tmp_path: Path, damage: str, capfd: pytest.CaptureFixture[str]) -> None:
    case = tmp_path / "case"
    shutil.copytree(reference, case)
    # The run was killed while writing 0.28: the end time was never reached, 0.28 is damaged
    shutil.rmtree(case / "0.3")
    DAMAGES[damage](case, "0.28")
    assert time_problem(case, 0.28) is not None and time_problem(case, 0.24) is None
    result = run_case(case, resume=True, progress=False)
    err = capfd.readouterr().err
    assert "0.28" in err and "resuming from t = 0.24" in err
    assert (case / "damaged" / "0.28").is_dir()  # moved aside, not deleted
    assert result.finished and result.start_time == pytest.approx(0.24)
    for name in ("0.28", "0.3"):
        assert accounting(case, name) == accounting(reference, name)
    a, b = load_case(case)[-1], load_case(reference)[-1]
    ia, ib = match_by_id(a, b)
    assert len(ia) == len(a) == len(b)
    np.testing.assert_array_equal(a.positions[ia], b.positions[ib])  # bitwise: the state continued exactly


@pytest.mark.solver
def test_resume_on_two_ranks_from_a_time_missing_on_one_rank(solver: Path, tmp_path: Path,
                                                             reference: Path) -> None:
    case = write_case(scene(), tmp_path / "case")
    run_case(case, np=2, progress=False)
    for name in ("0.3",):
        shutil.rmtree(case / name)
        for rank in (0, 1):
            shutil.rmtree(case / f"processor{rank}" / name)
    shutil.rmtree(case / "0.28")  # reconstructed copy gone, and rank 1's copy lost in the kill
    shutil.rmtree(case / "processor1" / "0.28")
    assert "processor1" in (time_problem(case, 0.28) or "")
    result = run_case(case, np=2, resume=True, progress=False)
    assert result.finished and result.start_time == pytest.approx(0.24)
    assert accounting(case, "0.3") == accounting(reference, "0.3")


# --------------------------------------------------------------------------
# Signals to pycolloid end the solver and mpirun


def _solver_processes(case: Path) -> list[int]:
    """Processes whose working folder is the case: the solver, mpirun and its ranks."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            if Path(os.readlink(f"/proc/{entry}/cwd")) == case:
                found.append(int(entry))
        except OSError:
            continue
    return found


def _wait_for_write(case: Path, n_procs: int, proc: subprocess.Popen[str], timeout: float = 120) -> None:
    folder = case / "processor0" if n_procs > 1 else case
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if any(t > 0 for t in time_dirs(folder)):
            return
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    raise AssertionError(f"no write in {folder} within {timeout} s")


def _gone_within(case: Path, seconds: float) -> float:
    start = time.monotonic()
    while _solver_processes(case):
        if time.monotonic() - start > seconds:
            raise AssertionError(f"solver processes {_solver_processes(case)} still run {seconds} s later")
        time.sleep(0.05)
    return time.monotonic() - start


@pytest.mark.solver
@pytest.mark.parametrize(("signum", "n_procs"), [(signal.SIGTERM, 1), (signal.SIGTERM, 2),
                                                  (signal.SIGHUP, 2)])
def test_sigterm_to_pycolloid_stops_the_solver_cleanly(solver: Path, tmp_path: Path, signum: int,
                                                       n_procs: int) -> None:
    case = write_case(scene(end_time=200.0, write_interval=0.2), tmp_path / "case")
    proc = cli("run", str(case), "--np", str(n_procs), "--no-progress")
    _wait_for_write(case, n_procs, proc)
    assert _solver_processes(case)
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 128 + signum, err
    assert "Traceback" not in err and "--resume" in err
    assert _gone_within(case, 5.0) < 5.0
    state = case_state(case)
    assert not state.unreconstructed
    assert time_problem(case, state.latest) is None  # the solver wrote the time it was on, completely
    assert "sigStopAtWriteNow" in (case / "log.colloidalFoam").read_text()


@pytest.mark.solver
@pytest.mark.parametrize("n_procs", [1, 2])
def test_sigkill_of_pycolloid_leaves_no_solver_running(solver: Path, tmp_path: Path, n_procs: int) -> None:
    case = write_case(scene(end_time=200.0, write_interval=0.2), tmp_path / "case")
    proc = cli("run", str(case), "--np", str(n_procs), "--no-progress")
    _wait_for_write(case, n_procs, proc)
    running = _solver_processes(case)
    assert len(running) >= n_procs
    proc.kill()
    proc.communicate(timeout=30)
    waited = _gone_within(case, 5.0)
    assert waited < 5.0
    # ... and the case resumes from its latest complete time (to one more write: a short test). The kill
    # may land while the solver writes a time: that time is then incomplete, set aside, and the one before
    # it is the latest complete one.
    state = case_state(case)
    complete = max([state.start_time] + [t for t in state.result_times if time_problem(case, t) is None])
    assert complete >= state.latest - 0.2 - 1e-9  # at most the time being written is lost
    _set_entry(case / "system" / "controlDict", "endTime", repr(round(state.latest + 0.2, 9)))
    result = run_case(case, np=n_procs, resume=True, progress=False)
    assert result.finished and result.start_time == pytest.approx(complete)


# --------------------------------------------------------------------------
# Hand-broken cases, divergence, injection next to a wall


def test_load_case_refuses_a_time_whose_cloud_folder_is_lost(reference: Path, tmp_path: Path) -> None:
    case = tmp_path / "case"
    shutil.copytree(reference, case)
    shutil.rmtree(case / "0.2" / "lagrangian")
    res = load_case(case)
    assert len(res.at(0.16)) == accounting(case, "0.16")["inDomain"]
    with pytest.raises(PycolloidError, match=r"0\.2/lagrangian/colloidCloud: missing, but .* counts \d+ particles"):
        res.at(0.2)


def test_a_controlDict_that_is_not_utf8_is_a_message(tmp_path: Path) -> None:
    case = write_case(scene(), tmp_path / "case")
    control = case / "system" / "controlDict"
    control.write_bytes(control.read_bytes().replace(b"application", b"applicati\xe9n"))
    proc = cli("run", str(case), "--no-progress")
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 1 and "Traceback" not in err
    assert f"{control}: not a text file in UTF-8 (byte 0xe9" in err


@pytest.mark.solver
def test_the_solver_refuses_a_negative_diameter_in_a_particle_field(solver: Path, tmp_path: Path) -> None:
    data = {**SCENE, "particles": {"rho_p": 1050.0, "positions": [[1e-4, 1e-4, 5e-5], [3e-4, 1e-4, 5e-5]],
                                   "diameters": 1e-6}}
    case = write_case(Scene.from_dict(data), tmp_path / "case")
    d = case / "0" / "lagrangian" / CLOUD_NAME / "d"
    values = foamfile.read_lagrangian_field(d)
    assert values.tolist() == [1e-6, 1e-6]
    foamfile.write_lagrangian_field(d, np.array([1e-6, -2e-6]), foam_class="scalarField")
    with pytest.raises(PycolloidError, match=r"particle 1 of 2 has diameter -1.99+e-06 in .*0/lagrangian/colloidCloud/d.*need a finite diameter > 0"):
        run_case(case, progress=False)


@pytest.mark.solver
def test_divergence_is_named_with_the_courant_number(solver: Path, tmp_path: Path) -> None:
    toml = (Path(__file__).resolve().parents[1] / "cases" / "default" / "scene.toml").read_text()
    toml = toml.replace("nu = 9e-07", "nu = 1e-3").replace("end_time = 0.3", "end_time = 0.02")
    path = tmp_path / "scene.toml"
    path.write_text(toml)
    with pytest.warns(UserWarning, match=r"fluid.nu = 0.001: outside the plausible range .* dynamic viscosity"):
        case = new_case(path, tmp_path / "case")
    with pytest.raises(PycolloidError) as error:
        run_case(case, progress=False)
    text = str(error.value)
    assert text.startswith("the solver diverged in the step to t = ")
    courant = float(text.split("Courant number was ")[1].split()[0])
    assert courant > 1000  # 0.01 m/s through 50 um cells at dt = 2e-4 s with nu 1000x too large
    assert "reduce run.dt" in text and "#3 " not in text  # the stack trace stays in the log


@pytest.mark.solver
def test_injected_particles_never_start_inside_a_wall(solver: Path, tmp_path: Path) -> None:
    """Diameters of sd 10 um around 1 um (diameter_variance 1e-10 m^2) in a 200 um gap: a draw whose
    surface would cross a wall is drawn again, so every particle starts with h > 0."""
    toml = (Path(__file__).resolve().parents[1] / "cases" / "default" / "scene.toml").read_text()
    edits = {  # the default scene, injecting 1 um diameters of sd 10 um across the whole gap
        "box_min = [5e-05, 5e-07, 1e-06]": "box_min = [5e-05, 1e-06, 1e-06]",
        "box_max = [0.00015, 2e-06, 0.000199]": "box_max = [0.00015, 0.000199, 0.000199]",
        "diameter_mean = 5e-07\n": "diameter_mean = 1e-06\ndiameter_variance = 1e-10\n",
        "count_mean = 0.5 ": "count_mean = 2.0 ",
        "end_time = 1.0": "end_time = 0.01",
        "write_interval = 0.05 ": "write_interval = 0.01 ",
    }
    for before, after in edits.items():
        assert before in toml, before
        toml = toml.replace(before, after)
    path = tmp_path / "scene.toml"
    path.write_text(toml)
    case = new_case(path, tmp_path / "case")
    run_case(case, progress=False)
    last = load_case(case)[-1]
    injected = last.origId >= 3  # the three listed particles are ids 0..2
    assert injected.sum() > 15
    radius, y = last.d[injected] / 2, last.positions[injected, 1]
    assert radius.max() > 5e-6  # big draws happened: they would reach into a wall near it
    gap = 2e-4
    clearance = np.minimum(y - radius, gap - y - radius)
    assert clearance.min() > 0, f"{(clearance <= 0).sum()} particles overlap a wall"
    assert (last.h[injected] > 0).all()  # the solver's own separation agrees


@pytest.mark.solver
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGKILL])
def test_a_signal_to_mpirun_ends_the_ranks_and_is_reported(solver: Path, tmp_path: Path, signum: int) -> None:
    case = write_case(scene(end_time=200.0, write_interval=0.2), tmp_path / "case")
    proc = cli("run", str(case), "--np", "2", "--no-progress")
    _wait_for_write(case, 2, proc)
    mpirun = [pid for pid in _solver_processes(case)
              if Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")[0].endswith(b"mpirun")]
    assert len(mpirun) == 1
    os.kill(mpirun[0], signum)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 1 and "Traceback" not in err and "failed" in err
    assert _gone_within(case, 5.0) < 5.0
    # ... and the case resumes (from its latest complete time) to one more write
    latest = case_state(case).latest
    _set_entry(case / "system" / "controlDict", "endTime", repr(round(latest + 0.2, 9)))
    result = run_case(case, np=2, resume=True, progress=False)
    assert result.finished and result.start_time <= latest
