"""The run-time environment of OpenFOAM tools and of the colloidalFoam solver.

Debian's OpenFOAM binaries need ``WM_PROJECT_DIR`` (shared/OPENFOAM-NOTES.md);
our solver needs its library on ``LD_LIBRARY_PATH``; Open MPI needs the
run-as-root flags on these machines.  Every OpenFOAM tool pycolloid starts goes
through :func:`run_tool`, so a user never sources a bashrc.
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

from pycolloid.errors import SolverError

#: Where Debian installs OpenFOAM's etc files (the run-time WM_PROJECT_DIR).
DEBIAN_PROJECT_DIR = Path("/usr/share/openfoam")


def cache_dir() -> Path:
    """pycolloid's cache: header tree, wmake and the solver build.

    ``PYCOLLOID_CACHE`` overrides the default ``$XDG_CACHE_HOME/pycolloid``
    (``~/.cache/pycolloid``).
    """
    if os.environ.get("PYCOLLOID_CACHE"):
        return Path(os.environ["PYCOLLOID_CACHE"]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "pycolloid"


def build_dir() -> Path:
    """Folder holding the compiled solver (``bin/``) and library (``lib/``)."""
    return cache_dir() / "build"


def solver_path() -> Path:
    """Path of the compiled colloidalFoam executable (may not exist yet)."""
    return build_dir() / "bin" / "colloidalFoam"


def runtime_env(base: dict[str, str] | None = None) -> dict[str, str]:
    """Environment for running OpenFOAM tools and colloidalFoam."""
    env = dict(os.environ if base is None else base)
    bin_dir, lib_dir = build_dir() / "bin", build_dir() / "lib"
    env["WM_PROJECT_DIR"] = str(DEBIAN_PROJECT_DIR)
    env["PATH"] = os.pathsep.join([str(bin_dir), env.get("PATH", "/usr/bin:/bin")])
    env["LD_LIBRARY_PATH"] = os.pathsep.join(
        p for p in (str(lib_dir), env.get("LD_LIBRARY_PATH", "")) if p
    )
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    # Two cores and shared machines: allow more ranks than slots
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    # Quieter Open MPI in containers without a high-speed network
    env.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    return env


_FATAL = re.compile(
    r"--> FOAM FATAL (IO )?ERROR.*?(?=\n\s*\n\s*FOAM (parallel run )?(exiting|aborting)|\Z)", re.S
)


def fatal_error_text(output: str) -> str | None:
    """The ``FOAM FATAL ERROR`` block of a tool's output, or None."""
    match = _FATAL.search(output)
    if match is None:
        return None
    return match.group(0).strip()


def run_tool(
    args: list[str],
    case_dir: Path | str,
    log_name: str | None = None,
    check: bool = True,
) -> subprocess.CompletedProcess[str]:
    """Run an OpenFOAM tool in ``case_dir``; output goes to ``log.<name>``.

    On failure raises :class:`SolverError` carrying the FATAL ERROR text.
    """
    case_dir = Path(case_dir)
    if not case_dir.is_dir():
        raise SolverError(f"case folder {case_dir} does not exist")
    env = runtime_env()
    env["PWD"] = str(case_dir.resolve())  # else OpenFOAM warns "PWD is not the cwd()" (the caller's PWD)
    proc = subprocess.run(
        args,
        cwd=case_dir,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        check=False,
    )
    if log_name:
        (case_dir / f"log.{log_name}").write_text(proc.stdout)
    if check and proc.returncode != 0:
        raise SolverError(describe_failure(args, proc.returncode, proc.stdout, case_dir))
    return proc


def describe_failure(args: list[str], returncode: int, output: str, case_dir: Path) -> str:
    """A message for a failed tool: its FATAL ERROR text, or the output's tail."""
    text = fatal_error_text(output)
    if text is None:
        text = "\n".join(output.strip().splitlines()[-15:])
    return f"{' '.join(args)} failed (exit code {returncode}) in {case_dir}:\n{text}"
