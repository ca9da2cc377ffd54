"""The ``pycolloid`` command line.  Thin: every command calls the Python API.

Problems a user can fix (:class:`pycolloid.errors.PycolloidError`) are printed
as plain messages with exit code 1, never as a traceback.
"""

from __future__ import annotations

import functools
import json
import sys
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path
from typing import Any, TypeVar

import click

from pycolloid.errors import PycolloidError

F = TypeVar("F", bound=Callable[..., Any])


def user_errors(func: F) -> F:
    """Print PycolloidError messages instead of tracebacks; exit 1."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except PycolloidError as error:
            click.secho(f"error: {error}", fg="red", err=True)
            sys.exit(1)
        except KeyboardInterrupt:
            click.secho("interrupted", fg="yellow", err=True)
            sys.exit(130)

    return wrapper  # type: ignore[return-value]


@click.group()
@click.version_option(package_name="pycolloid")
def main() -> None:
    """Build, drive and verify colloidalFoam, an OpenFOAM solver for colloid deposition."""


# --------------------------------------------------------------------------- #
# Set-up


@main.command()
@click.option("--force", is_flag=True, help="Recompile even when the build is current.")
@user_errors
def build(force: bool) -> None:
    """Install OpenFOAM if needed and compile colloidalFoam (idempotent)."""
    from pycolloid import build as build_module

    result = build_module.build(force=force)
    state = "up to date" if result.up_to_date else "built"
    click.echo(f"colloidalFoam {state}: {result.solver}")
    click.echo(f"library: {result.library}")


@main.command()
@user_errors
def doctor() -> None:
    """Show OpenFOAM, headers, compiler, MPI and the solver build state."""
    from pycolloid import build as build_module

    for key, value in build_module.build_status().items():
        click.echo(f"{key:>18}: {value}")


# --------------------------------------------------------------------------- #
# Scenes and cases


@main.command()
@click.argument("scene", type=click.Path(path_type=Path), required=False)
@click.argument("case_dir", type=click.Path(path_type=Path), required=False)
@click.option("--example", "example", metavar="NAME", default=None,
              help="Write the shipped scene NAME (see `pycolloid examples`); then give only CASE_DIR.")
@click.option("--force", is_flag=True, help="Replace an existing case folder (only one pycolloid wrote).")
@user_errors
def new(scene: Path | None, case_dir: Path | None, example: str | None, force: bool) -> None:
    """Write the OpenFOAM case CASE_DIR from the TOML scene SCENE.

    `pycolloid new --example default CASE_DIR` writes a shipped scene instead.
    """
    from pycolloid.casegen import new_case
    from pycolloid.resources import example_scene

    if example is not None:
        if scene is None or case_dir is not None:
            raise click.UsageError("with --example NAME give exactly one argument, the case folder: "
                                   "pycolloid new --example NAME CASE_DIR")
        scene, case_dir = example_scene(example), scene
    elif scene is None or case_dir is None:
        raise click.UsageError("give SCENE and CASE_DIR (or --example NAME CASE_DIR)")
    path = new_case(scene, case_dir, force=force,
                    warn=lambda text: click.secho(f"warning: {text}", fg="yellow", err=True))
    click.echo(f"wrote case {path}")


@main.command()
@user_errors
def examples() -> None:
    """List the shipped scenes (`pycolloid new --example NAME CASE_DIR` writes one)."""
    from pycolloid.resources import cases_dir, example_description
    from pycolloid.resources import examples as shipped

    scenes = shipped()
    if not scenes:
        raise PycolloidError(f"no shipped scenes found in {cases_dir()}")
    width = max(len(name) for name in scenes)
    for name, path in scenes.items():
        click.echo(f"{name:<{width}}  {example_description(path)}")
    click.echo(f"({len(scenes)} scenes in {cases_dir()})")


@main.command()
@click.argument("scene", type=click.Path(path_type=Path))
@user_errors
def advise(scene: Path) -> None:
    """Dimensionless numbers of SCENE and which physics terms it needs."""
    from pycolloid.advise import advise as advise_scene
    from pycolloid.scene import Scene

    click.echo(advise_scene(Scene.from_toml(scene)).text())


@main.command()
@click.argument("out_dir", type=click.Path(path_type=Path), default=Path("figures"))
@user_errors
def forces(out_dir: Path) -> None:
    """Plot DLVO force and energy curves (thesis Figs 4.1-4.5) into OUT_DIR."""
    from pycolloid.figures import plot_force_curves

    for path in plot_force_curves(out_dir):
        click.echo(str(path))


# --------------------------------------------------------------------------- #
# Running and results: thin wrappers over pycolloid.run, .export, .plot


@main.command()
@click.argument("case_dir", type=click.Path(path_type=Path, exists=True, file_okay=False))
@click.option("--np", "n_procs", type=click.IntRange(min=1), default=1, show_default=True,
              help="Number of MPI ranks (decomposePar, mpirun, reconstructPar when > 1).")
@click.option("--hostfile", type=click.Path(path_type=Path, exists=True, dir_okay=False), default=None,
              help="Open MPI hostfile: run the ranks across these hosts (case and cache on a shared file system).")
@click.option("--resume", is_flag=True, help="Continue from the latest written time.")
@click.option("--force", is_flag=True, help="Delete the case's results and run it from the start.")
@click.option("--progress", "progress", type=click.Choice(["auto", "bar", "lines", "none"]), default="auto",
              show_default=True, help="bar: live bar; lines: a plain line each 10 % or 30 s (logs); "
              "auto: bar on a terminal, lines otherwise.")
@click.option("--no-progress", "no_progress", is_flag=True, help="Same as --progress none.")
@click.option("--quiet", "-q", is_flag=True, help="Print nothing but errors.")
@user_errors
def run(case_dir: Path, n_procs: int, hostfile: Path | None, resume: bool, force: bool, progress: str,
        no_progress: bool, quiet: bool) -> None:
    """Run colloidalFoam on CASE_DIR: mesh, decompose, solve, reconstruct (logs in CASE_DIR/log.*).

    Ctrl-C (or SIGTERM, SIGHUP) stops the solver after it writes the current time; --resume
    continues, from the latest complete time (a damaged one is moved to CASE_DIR/damaged/).
    --force deletes the results only of a case `pycolloid new` wrote.
    """
    from pycolloid.run import RunInterrupted, run_case

    try:
        result = run_case(case_dir, np=n_procs, resume=resume, progress="none" if no_progress else progress,
                          force=force, quiet=quiet, hostfile=hostfile)
    except RunInterrupted as stop:
        click.secho(str(stop), fg="yellow", err=True)
        sys.exit(128 + stop.signal)  # the shell's convention: 130 after Ctrl-C, 143 after SIGTERM
    if not quiet:
        click.echo(result.summary() if result.ran else f"{result.case_dir}: already finished; nothing to do")


@main.command()
@click.argument("case_dir", type=click.Path(path_type=Path, exists=True, file_okay=False))
@click.option("--np", "n_procs", type=click.IntRange(min=1), default=1, show_default=True, help="Number of MPI ranks.")
@click.option("--scheduler", type=click.Choice(["none", "slurm"]), default="none", show_default=True,
              help="slurm: start the script with #SBATCH lines (submit it with sbatch).")
@click.option("--hostfile", type=click.Path(path_type=Path, exists=True, dir_okay=False), default=None,
              help="Open MPI hostfile for mpirun (not needed under Slurm).")
@click.option("--time", "walltime", default="01:00:00", show_default=True, help="Slurm wall time.")
@click.option("--partition", default=None, help="Slurm partition.")
@click.option("--sbatch", "sbatch", multiple=True, metavar="--KEY=VALUE", help="A further #SBATCH option (repeatable).")
@click.option("--out", "out_file", type=click.Path(path_type=Path, dir_okay=False), default=None,
              help="Script file  [default: CASE_DIR/run.sbatch for slurm, CASE_DIR/run.sh otherwise]")
@user_errors
def script(case_dir: Path, n_procs: int, scheduler: str, hostfile: Path | None, walltime: str, partition: str | None,
           sbatch: tuple[str, ...], out_file: Path | None) -> None:
    """Write a standalone bash job script for CASE_DIR: blockMesh, decomposePar, mpirun, reconstructPar.

    It needs no Python on the compute nodes; the case and pycolloid's cache must be on a
    file system they share.  Run it with `bash SCRIPT` or submit it with `sbatch SCRIPT`.
    """
    from pycolloid.jobscript import SlurmOptions, write_job_script

    path = write_job_script(case_dir, n_procs, out_file, scheduler, hostfile,
                            SlurmOptions(walltime, partition, tuple(sbatch)))
    click.echo(str(path))


@main.command()
@click.argument("case_dir", type=click.Path(path_type=Path, exists=True, file_okay=False))
@click.option("--out", "out_dir", type=click.Path(path_type=Path), default=None,
              help="Output folder  [default: CASE_DIR/VTK/colloidCloud]")
@click.option("--tracks", is_flag=True, help="Also write every particle's path as a polyline (tracks.vtp).")
@user_errors
def export(case_dir: Path, out_dir: Path | None, tracks: bool) -> None:
    """Write the particles of every write time as .vtu files and a .pvd series for ParaView."""
    from pycolloid.export import export_case

    result = export_case(case_dir, out_dir, tracks=tracks)
    click.echo(f"{result.pvd} ({len(result.files)} times)")
    if result.tracks is not None:
        click.echo(str(result.tracks))


@main.command()
@click.argument("case_dir", type=click.Path(path_type=Path, exists=True, file_okay=False))
@click.option("--out", "out_dir", type=click.Path(path_type=Path), default=None,
              help="Output folder  [default: CASE_DIR/plots]")
@user_errors
def plot(case_dir: Path, out_dir: Path | None) -> None:
    """Draw trajectories, deposited particles and counts/coverage over time as PNGs."""
    from pycolloid.plot import plot_case

    for path in plot_case(case_dir, out_dir):
        click.echo(str(path))


@main.command()
@click.argument("case_dir", type=click.Path(path_type=Path, exists=True, file_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print the numbers as JSON.")
@user_errors
def summary(case_dir: Path, as_json: bool) -> None:
    """Counts (injected, exited, adsorbed), coverage per wall and the deposition rate of a run."""
    import json

    from pycolloid.results import load_case

    result = load_case(case_dir).summary()
    click.echo(json.dumps(result.as_dict(), indent=2) if as_json else result.text())


# --------------------------------------------------------------------------- #
# Verification: a thin wrapper over pycolloid.verify


@main.command()
@click.argument("experiments", nargs=-1)
@click.option("--full", is_flag=True, help="Run the shipped scenes as they are (hours), not the quick variants.")
@click.option("--out", "out_dir", type=click.Path(path_type=Path), default=Path("results/verify"),
              show_default=True, help="Folder for report.md, figures/, results.json and the cases.")
@click.option("--np", "n_procs", type=click.IntRange(min=1), default=None,
              help="Cases run at once, one core each  [default: one per core]")
@click.option("--resume", is_flag=True, help="Continue the runs an interrupted earlier call left unfinished.")
@user_errors
def verify(experiments: tuple[str, ...], full: bool, out_dir: Path, n_procs: int | None, resume: bool) -> None:
    """Rerun the verification experiments against theory and write a report.

    EXPERIMENTS: any of wall_collision, particle_collision, drag, capture,
    microchannel, deposition (physics.md, Verification cases), wall_hydrodynamics,
    leveque, studies, attachment (docs/attachment.md), deposition_long; default:
    all.  Exit code 1 when a required check fails.
    """
    from pycolloid.verify import run_experiments

    results = run_experiments(experiments or None, out_dir, full=full, workers=n_procs, say=click.echo, resume=resume)
    click.echo(f"report: {out_dir / 'report.md'}")
    if not all(r.passed for r in results):
        sys.exit(1)


# --------------------------------------------------------------------------- #
# Speed-accuracy studies: a thin wrapper over pycolloid.study


@main.command()
@click.argument("scene", type=click.Path(path_type=Path))
@click.option("--vary", "vary", multiple=True, metavar="KEY=V1,V2,...",
              help="A dotted scene key and its values, e.g. run.dt=1e-3,1e-4 or mesh.cells=10,20 (repeatable).")
@click.option("--set", "fixed", multiple=True, metavar="KEY=VALUE",
              help="A scene key fixed for every case, e.g. run.end_time=0.1 (repeatable).")
@click.option("--out", "out_dir", type=click.Path(path_type=Path), default=None,
              help="Output folder  [default: results/studies/<study or scene folder name>]")
@click.option("--jobs", type=click.IntRange(min=1), default=2, show_default=True, help="Cases run at once, one core each.")
@click.option("--metric", default=None, help="capture_separation | terminal_velocity | deposition_count  "
              "[default: the one the scene defines]")
@click.option("--reuse", is_flag=True, help="Keep finished cases of an earlier run with an unchanged scene.")
@click.option("--slurm-array", "slurm_array", is_flag=True,
              help="Run nothing: write the cases and OUT/study.sbatch, a Slurm job array with one task per case.")
@click.option("--slurm-time", "slurm_time", default="01:00:00", show_default=True,
              help="With --slurm-array: each task's wall time.")
@user_errors
def study(scene: Path, vary: tuple[str, ...], fixed: tuple[str, ...], out_dir: Path | None, jobs: int,
          metric: str | None, reuse: bool, slurm_array: bool, slurm_time: str) -> None:
    """Sweep scene keys; write results.csv, accuracy_cost.png and summary.md.

    SCENE is a scene TOML (then --vary is required) or a study definition
    with a [study] table (studies/*.toml; --vary adds or replaces keys).
    """
    from pycolloid import study as study_module

    changes, settings = study_module.parse_vary(vary), study_module.parse_set(fixed)
    if slurm_array:
        _study_array(scene, changes, settings, out_dir, slurm_time)
        return
    if _is_study(scene):
        result = study_module.run_study_file(scene, out_dir, jobs=jobs, vary=changes, set=settings, metric=metric,
                                             reuse=reuse, say=click.echo)
    else:
        if not changes:
            raise study_module.StudyError(f"{scene}: a scene needs --vary KEY=V1,V2,... (or give a study file with [study])")
        out = out_dir or Path("results") / "studies" / scene.resolve().parent.name
        result = study_module.run_study(scene, changes, out, jobs=jobs, metric=metric, set=settings, reuse=reuse,
                                        say=click.echo)
    click.echo(result.table())
    for path in (result.csv, result.plot, result.summary):
        click.echo(str(path))


def _study_array(scene: Path, changes: dict[str, list[Any]], settings: dict[str, Any], out_dir: Path | None,
                 slurm_time: str) -> None:
    """pycolloid study --slurm-array: the cases and one Slurm job array over them."""
    from pycolloid import study as study_module
    from pycolloid.jobscript import SlurmOptions, study_array_script

    if _is_study(scene):
        definition = study_module.load_study(scene)
        scene, changes = definition.scene, {**definition.vary, **changes}
        out = out_dir or Path("results") / "studies" / definition.name
        settings = {**definition.set, **settings}
    else:
        if not changes:
            raise study_module.StudyError(f"{scene}: a scene needs --vary KEY=V1,V2,... (or give a study file with [study])")
        out = out_dir or Path("results") / "studies" / scene.resolve().parent.name
    script, cases = study_array_script(scene, changes, out, set=settings, slurm=SlurmOptions(slurm_time))
    click.echo(f"{len(cases)} cases in {out / 'cases'}")
    click.echo(f"{script}  (submit: sbatch {script}; one array task per case)")


def _is_study(path: Path) -> bool:
    import tomllib

    try:
        return isinstance(tomllib.loads(path.read_text(encoding="utf-8")).get("study"), dict)
    except (OSError, tomllib.TOMLDecodeError):
        return False


# --------------------------------------------------------------------------- #
# Benchmark: a thin wrapper over pycolloid.bench


@main.command()
@click.option("--json", "as_json", is_flag=True, help="Print the machine-readable report (all runs, medians, ratios).")
@click.option("--np", "n_procs", type=click.Choice(["1", "2"]), multiple=True,
              help="Ranks to measure on; repeat for both  [default: 1 and 2]")
@click.option("--quick", is_flag=True, help="Small N (300, 3000), 4x wall faces, one repeat: proves it works in a minute.")
@click.option("--repeats", type=click.IntRange(min=1), default=None, help="Runs per configuration  [default: 3, quick 1]")
@click.option("--out", "out_file", type=click.Path(path_type=Path), default=None,
              help="Also write the JSON report to this file.")
@click.option("--keep", "work_dir", type=click.Path(path_type=Path), default=None,
              help="Write the cases (and their logs) here and keep them.")
@click.option("--instructions", is_flag=True,
              help="Instead: instructions per particle-step under callgrind (valgrind), serial, 10^4 particles "
                   "(quick: 10^3, 4x wall faces) -- the cost without the machine's caches.")
@click.option("--deposition-long", "long_run", is_flag=True,
              help="Instead: the wall time of cases/deposition_long's 3000 s (budget: 30 min), on the first --np "
                   "(default 1).")
@click.option("--end", "end_time", type=click.FloatRange(min=0, min_open=True), default=None,
              help="With --deposition-long: simulated seconds to run  [default: 3000]")
@user_errors
def bench(as_json: bool, n_procs: tuple[str, ...], quick: bool, repeats: int | None, out_file: Path | None,
          work_dir: Path | None, instructions: bool, long_run: bool, end_time: float | None) -> None:
    """Particle-steps per second of colloidalFoam beside OpenFOAM's stock solidParticle tracking.

    Microchannel case 1 with 10^3, 10^4, 10^5 seeded particles in a frozen
    flow, on the scene's mesh, on the same cells with each wall face split
    4x4 (16x the wall faces) and on one with 16x the cells across the
    channel (16x the wall faces and the mesh), serial and on 2 ranks;
    colloidalFoam with the scene's physics, with it off ("plain", the
    figure of the first version) and stockParticleFoam, interleaved; medians.
    """
    from pycolloid.bench import bench as run_bench
    from pycolloid.bench import instruction_report

    procs = [int(p) for p in n_procs] or [1, 2]
    say = (lambda msg: click.echo(msg, err=True)) if as_json else click.echo
    if end_time is not None and not long_run:
        raise click.UsageError("--end is an option of --deposition-long")
    if long_run:
        from pycolloid.bench import LONG_SIMULATED, long_deposition

        run = long_deposition(int(n_procs[0]) if n_procs else 1, end_time or LONG_SIMULATED, work_dir, say)
        text, table = json.dumps(asdict(run) | {"budget": run.budget}), run.text()
    elif instructions:
        text, table = instruction_report(quick=quick, work_dir=work_dir, say=say)
    else:
        report = run_bench(procs, quick=quick, repeats=repeats, work_dir=work_dir, keep=work_dir is not None, say=say)
        text, table = report.to_json(), report.text()
    if out_file is not None:
        out_file.parent.mkdir(parents=True, exist_ok=True)
        out_file.write_text(text + "\n")
    click.echo(text if as_json else table)


if __name__ == "__main__":
    main()
