"""Standalone bash job scripts for a cluster (``pycolloid script``, ``pycolloid study --slurm-array``).

A job script does what ``pycolloid run CASE --np N`` does (blockMesh,
decomposePar, mpirun colloidalFoam -parallel, reconstructPar) with nothing but
bash, sed, OpenFOAM's tools and Open MPI, so compute nodes need no Python: the
case, the decomposeParDict and the environment are prepared here, on the
machine that writes the script.  The case folder and pycolloid's cache (the
compiled solver) must be on a file system the compute nodes see at the same
paths.  With ``scheduler="slurm"`` the script starts with ``#SBATCH`` lines and
is submitted with ``sbatch``; without, it runs with ``bash`` anywhere.
"""

from __future__ import annotations

import os
import re
import shlex
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pycolloid.errors import PycolloidError
from pycolloid.foamenv import DEBIAN_PROJECT_DIR, build_dir, run_tool, solver_path
from pycolloid.results import CLOUD_NAME

__all__ = ["SCHEDULERS", "SlurmOptions", "job_script", "study_array_script", "write_job_script"]

SCHEDULERS = ("none", "slurm")
_WALLTIME = re.compile(r"^(\d+-)?\d{1,2}(:\d{2}){0,2}$")


@dataclass(frozen=True)
class SlurmOptions:
    """The #SBATCH lines: job name, wall time, partition, and any extra ``--key=value``."""

    time: str = "01:00:00"
    partition: str | None = None
    extra: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not _WALLTIME.match(self.time):
            raise PycolloidError(f"--time {self.time!r}: accepted: a Slurm wall time such as 30, 01:00:00 or 2-00:00:00")
        for item in self.extra:
            if not item.startswith("--"):
                raise PycolloidError(f"--sbatch {item!r}: accepted: an sbatch option such as --account=proj or --mem=4G")

    def lines(self, name: str, tasks: int, output: str, array: str | None = None) -> list[str]:
        out = [f"#SBATCH --job-name={name}", f"#SBATCH --ntasks={tasks}", f"#SBATCH --time={self.time}",
               f"#SBATCH --output={output}"]
        if array is not None:
            out.append(f"#SBATCH --array={array}")
        if self.partition:
            out.append(f"#SBATCH --partition={self.partition}")
        out += [f"#SBATCH {item}" for item in self.extra]
        return out


def _environment() -> list[str]:
    """The exports of foamenv.runtime_env, as bash: OpenFOAM's project folder, the compiled solver first."""
    bin_dir, lib_dir = shlex.quote(str(build_dir() / "bin")), shlex.quote(str(build_dir() / "lib"))
    return [
        f"export WM_PROJECT_DIR={shlex.quote(str(DEBIAN_PROJECT_DIR))}",
        f'export PATH={bin_dir}:"$PATH"',
        f'export LD_LIBRARY_PATH={lib_dir}${{LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}}',
        '# Open MPI refuses to run as root unless told (containers)',
        'if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi',
    ]


def _check_solver() -> None:
    if not solver_path().exists():
        raise PycolloidError(f"colloidalFoam is not built ({solver_path()} is missing); run `pycolloid build` first: "
                             "the job script runs that executable")


def _cloud_fix(n_procs: int) -> list[str]:
    """decomposePar copies cloudProperties with 'geometry positions;' but writes only the barycentric
    coordinates file; the ranks would start with no particles (run.fix_processor_cloud_properties)."""
    return [
        f"for props in processor*/*/uniform/lagrangian/{CLOUD_NAME}/cloudProperties; do",
        '    [ -f "$props" ] || continue',
        '    time_dir=${props%/uniform/*}',
        f'    [ -e "$time_dir/lagrangian/{CLOUD_NAME}/positions" ] && continue',
        r'    sed -i -E "s/^(\s*geometry\s+)positions\s*;/\1coordinates;/" "$props"',
        "done",
    ]


def job_script(case_dir: str | os.PathLike[str], n_procs: int, scheduler: str = "none",
               hostfile: str | os.PathLike[str] | None = None, slurm: SlurmOptions | None = None) -> str:
    """The text of a job script running ``case_dir`` on ``n_procs`` ranks.

    Prepares the case for ``n_procs`` as ``pycolloid run --np`` does: its mesh
    (blockMesh) and its decomposeParDict.  The script refuses to run over a case that has results.
    """
    from pycolloid.run import (
        STOP_SIGNAL,
        _set_subdomains,
        case_state,
        mpirun_args,
        oversubscription_note,
    )

    if scheduler not in SCHEDULERS:
        raise PycolloidError(f"--scheduler {scheduler!r}: accepted: {', '.join(SCHEDULERS)}")
    case = Path(case_dir).absolute()
    state = case_state(case)
    _check_solver()
    if n_procs < 1:
        raise PycolloidError(f"--np {n_procs}: accepted: a number of ranks >= 1")
    host = Path(hostfile).absolute() if hostfile else None
    if n_procs > 1:
        if not (case / "constant" / "polyMesh" / "points").exists():
            run_tool(["blockMesh"], case, "blockMesh")  # the split of the mesh is chosen from its points
        _set_subdomains(case, n_procs)
    stop = f"-opt-switch stopAtWriteNowSignal={int(STOP_SIGNAL)}"
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", case.name)
    lines = ["#!/bin/bash"]
    if scheduler == "slurm":
        lines += (slurm or SlurmOptions()).lines(f"colloidalFoam-{name}", n_procs, str(case / "log.slurm-%j"))
    lines += [
        f"# colloidalFoam on {case}, {n_procs} rank(s): written by `pycolloid script`.",
        "# Needs bash, sed, OpenFOAM's tools and Open MPI on the nodes; no Python.",
        f"# `kill -USR1` to {'mpirun' if n_procs > 1 else 'colloidalFoam'} makes the solver write the time and stop.",
        "set -euo pipefail",
        *_environment(),
        f"cd {shlex.quote(str(case))}",
        f"end_time={state.end_time!r}",
        "for t in [0-9]*; do  # a time folder past startTime: results a rerun would overwrite",
        f'    if [ -d "$t" ] && [ "$t" != {shlex.quote(_time_name(case, state.start_time))} ]; then',
        '        echo "$PWD has results (time $t): remove them or use pycolloid run --force" >&2; exit 1',
        "    fi",
        "done",
        "[ -f constant/polyMesh/owner ] || blockMesh > log.blockMesh 2>&1",
    ]
    if n_procs == 1:
        lines.append(f"colloidalFoam {stop} > log.colloidalFoam 2>&1")
    else:
        note = oversubscription_note(n_procs, host)
        lines.append(f"echo {shlex.quote('// pycolloid script: ' + note)} > log.colloidalFoam" if note
                     else ": > log.colloidalFoam")
        launch = " ".join(shlex.quote(a) for a in mpirun_args(n_procs, host))
        lines += [
            "decomposePar -force > log.decomposePar 2>&1",
            *_cloud_fix(n_procs),
            f"{launch} colloidalFoam -parallel {stop} >> log.colloidalFoam 2>&1",
            "reconstructPar -newTimes > log.reconstructPar 2>&1",
        ]
    lines += [
        "# The last counts of the run, as pycolloid run shows them",
        'grep "^Cloud:" log.colloidalFoam | tail -n 1 || true',
        'echo "finished: $PWD (endTime $end_time)"',
    ]
    return "\n".join(lines) + "\n"


def _time_name(case: Path, t: float) -> str:
    from pycolloid.results import time_dirs

    names = {v: k for k, v in time_dirs(case).items()}
    for name, value in names.items():
        if abs(value - t) <= 1e-12 * max(abs(t), 1.0):
            return name
    return f"{t:g}"


def write_job_script(case_dir: str | os.PathLike[str], n_procs: int, out: str | os.PathLike[str] | None = None,
                     scheduler: str = "none", hostfile: str | os.PathLike[str] | None = None,
                     slurm: SlurmOptions | None = None) -> Path:
    """Write :func:`job_script` to ``out`` (default CASE/run.sbatch for Slurm, CASE/run.sh otherwise), executable."""
    text = job_script(case_dir, n_procs, scheduler, hostfile, slurm)
    path = Path(out) if out else Path(case_dir) / ("run.sbatch" if scheduler == "slurm" else "run.sh")
    path.write_text(text)
    path.chmod(0o755)
    return path


# --------------------------------------------------------------------------
# A study as a Slurm job array: one task per case
# --------------------------------------------------------------------------


def study_array_script(scene_path: str | os.PathLike[str], vary: Mapping[str, Sequence[Any]], out_dir: str | Path,
                       set: Mapping[str, Any] | None = None, slurm: SlurmOptions | None = None) -> tuple[Path, list[Path]]:
    """Write every case of a study sweep into OUT/cases/ and OUT/study.sbatch, a Slurm job array
    with one serial task per case (``sbatch OUT/study.sbatch``); run nothing.

    ``SLURM_ARRAY_TASK_ID`` picks the case; the script also runs without Slurm
    with the variable set by hand.  Each case's results are then read as any
    run's (``pycolloid summary CASE``, :func:`pycolloid.results.load_case`).
    """
    from pycolloid.casegen import write_case
    from pycolloid.run import STOP_SIGNAL
    from pycolloid.study import _slug, plan_study

    _check_solver()
    planned = plan_study(Path(scene_path), vary, set)
    out = Path(out_dir).absolute()
    cases = []
    for i, (combo, _, scene) in enumerate(planned):
        # named as pycolloid study names its cases: index, then each varied key's last part and value
        name = f"{i:02d}_" + "_".join(f"{k.split('.')[-1].split('[')[0]}{_slug(v)}" for k, v in combo.items())
        cases.append(write_case(scene, out / "cases" / name))
    name = re.sub(r"[^A-Za-z0-9_.-]", "_", out.name)
    lines = ["#!/bin/bash", *(slurm or SlurmOptions()).lines(f"study-{name}", 1, str(out / "cases" / "log.slurm-%A_%a"),
                                                               array=f"0-{len(cases) - 1}")]
    lines += [
        f"# {len(cases)} cases of a sweep of {Path(scene_path).absolute()}: written by `pycolloid study --slurm-array`.",
        "# One serial colloidalFoam run per array task; no Python on the nodes.",
        "set -euo pipefail",
        *_environment(),
        "cases=(",
        *(f"    {shlex.quote(str(c))}" for c in cases),
        ")",
        'case=${cases[${SLURM_ARRAY_TASK_ID:?set by sbatch --array: the index of the case}]}',
        'cd "$case"',
        "[ -f constant/polyMesh/owner ] || blockMesh > log.blockMesh 2>&1",
        f"colloidalFoam -opt-switch stopAtWriteNowSignal={int(STOP_SIGNAL)} > log.colloidalFoam 2>&1",
        'grep "^Cloud:" log.colloidalFoam | tail -n 1 || true',
        'echo "finished: $case"',
    ]
    path = out / "study.sbatch"
    path.write_text("\n".join(lines) + "\n")
    path.chmod(0o755)
    return path, cases
