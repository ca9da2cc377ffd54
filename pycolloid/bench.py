"""`pycolloid bench`: the cost of colloidalFoam's particles beside OpenFOAM's stock tracker.

The scene is microchannel case 1 (physics.md, Verification: microchannel stability, ``cases/micro1``) with its
injection replaced by N particles seeded directly, uniformly in the first
half of the channel, moving with a frozen Poiseuille flow (the fluid solve
is not what is measured: ``solveFluid false``; its cost per step is
measured apart).  For every mesh, N and number of ranks the same particles
are tracked by

- ``colloidal``: colloidalFoam with the scene's physics (Gregory + LSA wall
  forces with near-wall sub-stepping, adsorption, hard-sphere collisions,
  two-way coupling source),
- ``plain``: colloidalFoam with colloidal forces, adsorption, collisions and
  coupling off (the first version's figure: within 10 % of stock),
- ``stock``: ``stockParticleFoam``, Debian's stock ``solidParticleCloud``
  (drag, gravity, wall rebound) -- the yardstick,

runs interleaved, each repeated; medians are reported.  The cost of a
particle-step is the CPU time of the cloud's move per time step, summed
over the ranks, that the solvers print ("Cloud move CPU", after the warm-up
steps: no start-up, fluid, Courant number or output in it), minus that of
the same run with no particles (building the flow interpolation, O(cells)),
divided by N; also given: the minimum over the repeats, the least disturbed
by a busy machine.  The fluid solve's cost per step is from ``ExecutionTime``.
Three meshes (`MESHES`): the scene's (``base``); ``split``, the same cells
with every wall face split 4 x 4 (`pycolloid.polymesh.split_patch_faces`):
16x the wall faces and nothing else, the growth the wall search alone
causes; and ``fine``, 16x the cells across the channel (z), so 16x the wall
faces and 16x the mesh (particles cross as many cells per step).  That mesh
(192,000 cells) no longer fits the processor's caches and TLB, which every
tracker pays for in time per particle-step (stock's grows 2-3.5x);
`instructions()` (``pycolloid bench --instructions``) counts the
instructions of the cloud's steps under callgrind instead, the cost free of
those effects.

`bench()` returns a :class:`BenchReport` (``.text()``, ``.to_json()``).
"""

from __future__ import annotations

import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import tempfile
import time
import tomllib
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pycolloid import physics
from pycolloid.errors import PycolloidError, SolverError
from pycolloid.polymesh import wall_patches
from pycolloid.resources import cases_dir

__all__ = ["BenchMesh", "BenchReport", "BenchRun", "InstructionCount", "bench", "bench_case", "count_instructions", "instructions",
           "measure", "seed_particles"]

SCENE = cases_dir() / "micro1" / "scene.toml"  # the checkout's, else the installed copy
CLOUD = "colloidCloud"
VARIANTS = ("colloidal", "plain", "stock")
SOLVERS = {"colloidal": "colloidalFoam", "plain": "colloidalFoam", "stock": "stockParticleFoam"}


@dataclass(frozen=True)
class BenchMesh:
    """A benchmark mesh: the scene's, ``refine`` x the cells across the channel, wall faces split ``split`` x ``split``."""

    refine: int = 1  # across the channel (z, cyclic): wall faces and cells grow by it; a particle (moving
    #                  along x) crosses as many cells per step as on the scene's mesh
    split: int = 1  # each wall face into split^2 faces, the cells unchanged

    @property
    def wall_face_ratio(self) -> int:
        return self.refine * self.split**2


MESHES = {"base": BenchMesh(), "split": BenchMesh(split=4), "fine": BenchMesh(refine=16)}
QUICK_MESHES = {"base": BenchMesh(), "split": BenchMesh(split=2), "fine": BenchMesh(refine=4)}

Say = Callable[[str], None]


# --------------------------------------------------------------------------
# Cases
# --------------------------------------------------------------------------


def _scene_data() -> dict[str, Any]:
    return tomllib.loads(SCENE.read_text(encoding="utf-8"))


def seed_particles(n: int, lengths: Sequence[float], diameter: float, u_mean: float,
                   seed: int = 1) -> np.ndarray:
    """n non-overlapping spheres in the first half of the channel, moving with the Poiseuille flow.

    Rows x y z d ux uy uz.  Centres are at least a radius plus 1 % of d from
    the walls (y = 0 and y = gap); x in [0.05, 0.5] L keeps them in the
    domain for the short runs.
    """
    rng = np.random.default_rng(seed)
    length, gap, width = (float(v) for v in lengths)
    a = diameter / 2
    lo = np.array([0.05 * length, a + 0.01 * diameter, 0.0])
    hi = np.array([0.5 * length, gap - a - 0.01 * diameter, width])
    x = lo + (hi - lo) * rng.random((n, 3))
    if n > 1:
        from scipy.spatial import cKDTree

        for _ in range(100):
            pairs = cKDTree(x).query_pairs(1.02 * diameter, output_type="ndarray")
            if len(pairs) == 0:
                break
            redo = np.unique(pairs[:, 1])
            x[redo] = lo + (hi - lo) * rng.random((len(redo), 3))
    u = np.zeros((n, 3))
    u[:, 0] = physics.poiseuille_profile(x[:, 1], gap, u_mean)
    return np.column_stack([x, np.full(n, diameter), u])


def bench_case(case_dir: Path, n_particles: int, variant: str, mesh: BenchMesh = BenchMesh(), n_procs: int = 1,
               steps: int = 20, fluid: bool = False, seed: int = 1) -> Path:
    """Write, mesh (and decompose) the benchmark case: micro1 with N seeded particles in frozen flow.

    ``variant`` is ``colloidal`` (the scene's physics) or ``plain``
    (colloidal forces, adsorption, collisions and coupling off); stock
    tracking reads either.  ``fluid`` solves the flow instead of freezing it.
    ``mesh`` is the scene's or one derived from it (`BenchMesh`).
    """
    from pycolloid.casegen import write_case
    from pycolloid.foamenv import run_tool
    from pycolloid.polymesh import split_patch_faces
    from pycolloid.run import fix_processor_cloud_properties
    from pycolloid.scene import Scene

    data = _scene_data()
    lengths = data["geometry"]["lengths"]
    cells = list(data["mesh"]["cells"])
    cells[2] *= mesh.refine
    data["mesh"] = {"cells": cells}
    u_mean = float(data["fluid"]["inlet_velocity"])
    diameter = float(data["injection"]["diameter_mean"])
    data.pop("injection", None)
    dt = float(data["run"]["dt"])
    data["run"] = {"dt": dt, "end_time": steps * dt, "write_control": "timeStep", "write_interval": 10 * steps + 10}
    # The developed flow, written by the scene (fluid.profile) and, unless measured, never solved
    data["fluid"] = {**data["fluid"], "profile": "poiseuille", "frozen": not fluid}
    if variant == "plain":
        data["physics"] = {"collision": "none", "coupling": "oneWay", "van_der_waals": "none",
                           "double_layer": "none", "adsorption": False}
        data.pop("colloidal", None)
    elif variant != "colloidal":
        raise PycolloidError(f"bench variant {variant!r}: accepted: colloidal, plain")
    if n_procs > 1:
        data["parallel"] = {"n_procs": n_procs, "method": "simple", "n": [1, 1, n_procs]}

    case_dir = Path(case_dir)
    case_dir.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=case_dir.parent) as tmp:
        if n_particles > 0:  # the no-particle run has no particle file (an empty one is refused)
            cloud_file = Path(tmp) / "cloud.npy"
            np.save(cloud_file, seed_particles(n_particles, lengths, diameter, u_mean, seed))
            data["particles"]["file"] = str(cloud_file)
        write_case(Scene.from_dict(data, source=str(SCENE)), case_dir, force=True)

    _set_entry(case_dir / "system" / "controlDict", "runTimeModifiable", "false")  # no file monitoring
    run_tool(["blockMesh"], case_dir, "blockMesh")
    split_patch_faces(case_dir, list(wall_patches(case_dir)), mesh.split)
    if n_procs > 1:
        run_tool(["decomposePar", "-force"], case_dir, "decomposePar")
        fix_processor_cloud_properties(case_dir)
    return case_dir


def _set_entry(path: Path, key: str, value: str) -> None:
    text = path.read_text()
    pattern = re.compile(rf"^{re.escape(key)}\s+[^;]*;", re.MULTILINE)
    text = pattern.sub(f"{key} {value};", text, count=1) if pattern.search(text) else text + f"\n{key} {value};\n"
    path.write_text(text)


# --------------------------------------------------------------------------
# Running and timing
# --------------------------------------------------------------------------

_EXECUTION = re.compile(r"^ExecutionTime = ([0-9.eE+-]+) s", re.MULTILINE)
_PARTICLES = re.compile(r"^Cloud: particles (\d+)", re.MULTILINE)
_MOVE_CPU = re.compile(r"^Cloud move CPU: ([0-9.eE+-]+) s", re.MULTILINE)
_FATAL = re.compile(r"FOAM FATAL", re.MULTILINE)


@dataclass
class BenchRun:
    """One solver run: CPU seconds per time step after the warm-up steps."""

    variant: str
    mesh: str
    n_particles: int
    n_procs: int
    steps: int
    step_seconds: float  # CPU s per time step (master rank), warm-up excluded
    first_step_seconds: float  # start-up and the first step
    particles_end: int
    wall_seconds: float
    repeat: int
    fluid: bool = False
    load_average: float = math.nan  # 1-minute load average of the machine before the run


def measure(case_dir: Path, solver: str, n_procs: int = 1, warmup: int = 2, log_name: str | None = None,
            solver_dir: Path | None = None, cloud_only: bool = True) -> tuple[float, float, int, float]:
    """Run the solver on a prepared case; (s per step after warm-up, s to the end of step 1, particles at the end, wall s).

    The seconds per step are the cloud's move CPU time summed over the ranks
    (``cloud_only``, the solvers print it), else the whole step's CPU time
    on the master rank (``ExecutionTime``: with the fluid solve).

    ``solver_dir`` holds bin/ and lib/ of a snapshot of the build (see `snapshot_build`).
    """
    args = [solver] if n_procs == 1 else ["mpirun", "-np", str(n_procs), solver, "-parallel"]
    started = time.perf_counter()
    log = _run_solver(args, case_dir, solver_dir, f"log.{log_name or solver}")
    wall = time.perf_counter() - started
    times = [float(t) for t in _EXECUTION.findall(log)]
    counts = [int(c) for c in _PARTICLES.findall(log)]
    if len(times) < warmup + 2:
        raise SolverError(f"{case_dir}: {solver} printed {len(times)} ExecutionTime lines; need >= {warmup + 2}")
    moves = [float(t) for t in _MOVE_CPU.findall(log)]
    if cloud_only:
        # The cloud's own CPU time (all ranks): no fluid, I/O or start-up in it
        if len(moves) != len(times):
            raise SolverError(f"{case_dir}: {solver} printed {len(moves)} 'Cloud move CPU' lines for "
                              f"{len(times)} time steps")
        per_step = statistics.fmean(moves[warmup:])
    else:
        per_step = (times[-1] - times[warmup - 1]) / (len(times) - warmup)
    return per_step, times[0], counts[-1] if counts else -1, wall


def _run_solver(args: list[str], case_dir: Path, solver_dir: Path | None, log_name: str) -> str:
    """Run a solver command in the case with the snapshot's binaries first; its output, also kept in log_name."""
    from pycolloid.foamenv import describe_failure

    proc = subprocess.run(args, cwd=case_dir, env=_solver_env(solver_dir), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, errors="replace", check=False)
    (Path(case_dir) / log_name).write_text(proc.stdout)
    if proc.returncode != 0 or _FATAL.search(proc.stdout):
        raise SolverError(describe_failure(args, proc.returncode, proc.stdout, Path(case_dir)))
    return proc.stdout


def _solver_env(solver_dir: Path | None) -> dict[str, str]:
    """The OpenFOAM run-time environment, with a snapshot of the build first on the paths."""
    from pycolloid.foamenv import runtime_env

    env = runtime_env()
    if solver_dir is not None:
        env["PATH"] = os.pathsep.join([str(solver_dir / "bin"), env["PATH"]])
        env["LD_LIBRARY_PATH"] = os.pathsep.join([str(solver_dir / "lib"), env["LD_LIBRARY_PATH"]])
    return env


# --------------------------------------------------------------------------
# Instruction counts (callgrind): the cost without the machine's caches
# --------------------------------------------------------------------------

# The function each solver's cloud step is (callgrind collects inside it only)
CLOUD_STEP = {"colloidalFoam": "Foam::colloidCloud::move*", "stockParticleFoam": "Foam::solidParticleCloud::move*"}
_TOTALS = re.compile(r"^(?:totals|summary):\s*(\d+)", re.MULTILINE)


def count_instructions(case_dir: Path, solver: str, steps: int, solver_dir: Path | None = None) -> int:
    """Instructions executed by the cloud moves of the first ``steps`` time steps (serial, callgrind).

    Machine-independent: a mesh larger than the cache or the TLB costs
    more time per particle-step on every tracker, not more instructions.
    Two runs of different lengths give the cost of the steps between.
    """
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        raise PycolloidError("instruction counts need valgrind (callgrind): apt-get install valgrind")
    step = CLOUD_STEP.get(solver)
    if step is None:
        raise PycolloidError(f"instruction counts of {solver!r}: accepted: {', '.join(CLOUD_STEP)}")
    case_dir = Path(case_dir)
    _set_entry(case_dir / "system" / "controlDict", "endTime", repr(steps * _dt(case_dir)))
    out = case_dir / f"callgrind.{solver}.{steps}"
    args = [valgrind, "--tool=callgrind", f"--toggle-collect={step}", f"--callgrind-out-file={out}", solver]
    _run_solver(args, case_dir, solver_dir, f"log.callgrind.{solver}.{steps}")
    match = _TOTALS.search(out.read_text(errors="replace")) if out.exists() else None
    out.unlink(missing_ok=True)
    if match is None:
        raise SolverError(f"{case_dir}: callgrind wrote no instruction total (see log.callgrind.{solver}.{steps})")
    return int(match.group(1))


@dataclass
class InstructionCount:
    """Instructions per particle-step of one tracker on one mesh (the steps after the warm-up)."""

    variant: str
    mesh: str
    n_particles: int
    steps: int
    per_step: float  # instructions per cloud step after the warm-up, N particles
    per_step_empty: float  # the same with no particles

    @property
    def per_particle_step(self) -> float:
        return (self.per_step - self.per_step_empty) / self.n_particles


def instructions(n_particles: int = 10000, steps: int = 10, warmup: int = 2, meshes: dict[str, BenchMesh] | None = None,
                 work_dir: Path | None = None, say: Say = print) -> list[InstructionCount]:
    """Instructions per particle-step of colloidal, plain and stock on each mesh (default `MESHES`; serial)."""
    from pycolloid import build as build_module

    build_module.build(say=lambda msg: None)
    root = Path(work_dir) if work_dir else Path(tempfile.mkdtemp(prefix="pycolloid-instr-"))
    root.mkdir(parents=True, exist_ok=True)
    solver_dir = snapshot_build(root / ".solver")
    results = []
    for mesh, spec in (meshes or MESHES).items():
        for variant in VARIANTS:
            written_as = "plain" if variant == "plain" else "colloidal"
            per = []
            for n in (n_particles, 0):
                case = root / f"{mesh}-n{n}-{written_as}"
                if not case.exists():
                    bench_case(case, n, written_as, spec, steps=warmup + steps)
                # The steps after the warm-up (start-up, list building and the first sort in it)
                counts = [count_instructions(case, SOLVERS[variant], k, solver_dir) for k in (warmup, warmup + steps)]
                per.append((counts[1] - counts[0]) / steps)
            results.append(InstructionCount(variant, mesh, n_particles, steps, per[0], per[1]))
            say(f"{mesh:>5} {variant:>9}: {results[-1].per_particle_step:8.0f} instructions per particle-step")
    if work_dir is None:
        shutil.rmtree(root, ignore_errors=True)
    return results


def instruction_report(quick: bool = False, work_dir: Path | None = None, say: Say = print) -> tuple[str, str]:
    """`pycolloid bench --instructions`: (JSON, table) of the instructions per particle-step and their growth."""
    n, meshes = (1000, QUICK_MESHES) if quick else (10000, MESHES)
    counts = instructions(n_particles=n, steps=5 if quick else 10, meshes=meshes, work_dir=work_dir, say=say)
    per = {(c.variant, c.mesh): c.per_particle_step for c in counts}
    grown = [mesh for mesh in meshes if mesh != "base"]
    growth = {mesh: {v: per[(v, mesh)] / per[(v, "base")] for v in VARIANTS} for mesh in grown}
    ratios = {mesh: {"colloidal_over_stock": per[("colloidal", mesh)] / per[("stock", mesh)],
                     "plain_over_stock": per[("plain", mesh)] / per[("stock", mesh)]} for mesh in meshes}
    data = {"n_particles": n, "wall_faces_ratio": {m: spec.wall_face_ratio for m, spec in meshes.items()},
            "machine": {**_machine(), **_source_state()},
            "counts": [{**asdict(c), "per_particle_step": c.per_particle_step} for c in counts],
            "growth_with_wall_faces": growth, "ratios": ratios}
    lines = [(f"pycolloid bench --instructions: {SCENE.parent.name}, {n} particles, serial, callgrind "
              f"(instructions per particle-step: cloud step with N minus with none, over N)"), "",
             f"{'mesh':>5} | {'colloidal':>9} {'plain':>7} {'stock':>7} | {'col/stk':>7} {'pln/stk':>7}"]
    for mesh in meshes:
        lines.append(f"{mesh:>5} | {per[('colloidal', mesh)]:>9.0f} {per[('plain', mesh)]:>7.0f} "
                     f"{per[('stock', mesh)]:>7.0f} | {ratios[mesh]['colloidal_over_stock']:>7.2f} "
                     f"{ratios[mesh]['plain_over_stock']:>7.2f}")
    lines.append("")
    for mesh in grown:
        lines.append(f"growth with wall faces x{meshes[mesh].wall_face_ratio} ({mesh}): "
                     + ", ".join(f"{v} {g:.2f}x" for v, g in growth[mesh].items()))
    return json.dumps(_finite(data), indent=2), "\n".join(lines)


@dataclass
class _Config:
    mesh: str
    n_particles: int
    n_procs: int
    variant: str
    steps: int
    fluid: bool = False

    @property
    def key(self) -> str:
        tag = "fluid" if self.fluid else self.variant
        return f"{self.mesh}-n{self.n_particles}-np{self.n_procs}-{tag}"


def snapshot_build(dest: Path) -> Path:
    """Copy the compiled solvers and library to dest/bin, dest/lib: the benchmark's runs all use the
    same build even when the shared one is rebuilt meanwhile (a library replaced under a running
    solver crashes it)."""
    from pycolloid.foamenv import build_dir

    for sub in ("bin", "lib"):
        shutil.rmtree(dest / sub, ignore_errors=True)
        shutil.copytree(build_dir() / sub, dest / sub)
    return dest


def _source_state() -> dict[str, Any]:
    """The git commit of the sources measured, and whether the tree had changes."""
    root = SCENE.parent.parent.parent
    state: dict[str, Any] = {}
    try:
        state["commit"] = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True,
                                         check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "colloidalFoam_src"], cwd=root,
                               capture_output=True, text=True, check=True).stdout.strip()
        state["solver_sources_modified"] = bool(dirty)
    except (OSError, subprocess.CalledProcessError):
        pass
    return state


def _steps(n: int, refine: int, quick: bool) -> int:
    """Steps per run: about 5 s of particle work (0.2 s quick), at most 1200 (4 mm at the centreline speed)."""
    target = 0.2 if quick else 5.0
    per_step = n * 1.0e-6 + 3e-4 * refine
    return int(min(1200, max(10 if quick else 20, math.ceil(target / per_step))))


# --------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------


@dataclass
class BenchReport:
    """All runs and the figures derived from their medians."""

    runs: list[BenchRun]
    sizes: list[int]
    n_procs: list[int]
    repeats: int
    quick: bool
    wall_faces: dict[str, int]
    machine: dict[str, Any] = field(default_factory=dict)
    seconds: float = 0.0

    # ---- medians
    def median(self, variant: str, mesh: str, n: int, n_procs: int, fluid: bool = False,
               stat: Callable[[list[float]], float] = statistics.median) -> float:
        values = [r.step_seconds for r in self.runs
                  if r.variant == variant and r.mesh == mesh and r.n_particles == n and r.n_procs == n_procs
                  and r.fluid == fluid]
        return stat(values) if values else math.nan

    def cost(self, variant: str, mesh: str, n: int, n_procs: int,
             stat: Callable[[list[float]], float] = statistics.median) -> float:
        """Seconds per particle-step (time per step minus that with no particles, over N)."""
        if n == 0:
            return math.nan
        return (self.median(variant, mesh, n, n_procs, stat=stat) - self.median(variant, mesh, 0, n_procs, stat=stat)) / n

    def _extra(self, mesh: str, n: int, n_procs: int) -> float:
        return self.cost("colloidal", mesh, n, n_procs) - self.cost("stock", mesh, n, n_procs)

    def fluid_step(self, mesh: str, n_procs: int) -> float:
        """Seconds per step of the fluid solve (PISO), no particles."""
        return self.median("plain", mesh, 0, n_procs, fluid=True) - self.median("plain", mesh, 0, n_procs)

    def summary(self) -> dict[str, Any]:
        meshes = [m for m in MESHES if any(r.mesh == m for r in self.runs)]
        out: dict[str, Any] = {"table": [], "growth_with_n": {}, "growth_with_wall_faces": {}, "fluid_step_s": {}}
        for np_ in self.n_procs:
            for mesh in meshes:
                for n in self.sizes:
                    row: dict[str, Any] = {"n_procs": np_, "mesh": mesh, "wall_faces": self.wall_faces.get(mesh),
                                           "n_particles": n}
                    for v in VARIANTS:
                        c = self.cost(v, mesh, n, np_)
                        row[f"{v}_us_per_particle_step"] = c * 1e6
                        # c is in core-seconds (the ranks' CPU summed)
                        row[f"{v}_particle_steps_per_s_per_core"] = 1.0 / c if c > 0 else math.nan
                    row["colloidal_over_stock"] = row["colloidal_us_per_particle_step"] / row["stock_us_per_particle_step"]
                    row["plain_over_stock"] = row["plain_us_per_particle_step"] / row["stock_us_per_particle_step"]
                    for v in VARIANTS:
                        row[f"{v}_us_per_particle_step_min"] = self.cost(v, mesh, n, np_, stat=min) * 1e6
                    row["colloidal_over_stock_min"] = (row["colloidal_us_per_particle_step_min"]
                                                       / row["stock_us_per_particle_step_min"])
                    row["plain_over_stock_min"] = row["plain_us_per_particle_step_min"] / row["stock_us_per_particle_step_min"]
                    out["table"].append(row)
                out["fluid_step_s"][f"{mesh}-np{np_}"] = self.fluid_step(mesh, np_)
                lo, hi = min(self.sizes), max(self.sizes)
                if lo != hi:
                    out["growth_with_n"][f"{mesh}-np{np_}"] = {
                        v: self.cost(v, mesh, hi, np_) / self.cost(v, mesh, lo, np_) for v in VARIANTS}
            if "base" in meshes:
                out["growth_with_wall_faces"][f"np{np_}"] = {
                    mesh: {str(n): {**{v: self.cost(v, mesh, n, np_) / self.cost(v, "base", n, np_) for v in VARIANTS},
                                    # what colloidal physics adds to the tracking, on each mesh
                                    "colloidal_minus_stock": self._extra(mesh, n, np_) / self._extra("base", n, np_)}
                           for n in self.sizes}
                    for mesh in meshes if mesh != "base"}
        return out

    def to_json(self) -> str:
        data = {
            "scene": str(SCENE),
            "quick": self.quick,
            "repeats": self.repeats,
            "sizes": self.sizes,
            "n_procs": self.n_procs,
            "wall_faces": self.wall_faces,
            "machine": self.machine,
            "seconds": self.seconds,
            "summary": self.summary(),
            "runs": [asdict(r) for r in self.runs],
        }
        return json.dumps(_finite(data), indent=2)

    def text(self) -> str:
        s = self.summary()
        lines = [(f"pycolloid bench: {SCENE.parent.name} scene, frozen flow, medians of {self.repeats} run(s) "
                  f"(cost = CPU time per step minus the 0-particle run's, over N; {self.seconds:.0f} s in all)"), ""]
        head = (f"{'np':>2} {'mesh':>5} {'faces':>6} {'N':>7} | {'colloidal':>9} {'plain':>7} {'stock':>7} us/p-step | "
                f"{'colloidal':>9} {'stock':>7} Mp-steps/s/core | {'col/stk':>7} {'pln/stk':>7}")
        lines += [head, "-" * len(head)]
        for r in s["table"]:
            lines.append(
                f"{r['n_procs']:>2} {r['mesh']:>5} {r['wall_faces']:>6} {r['n_particles']:>7} | "
                f"{r['colloidal_us_per_particle_step']:>9.3f} {r['plain_us_per_particle_step']:>7.3f} "
                f"{r['stock_us_per_particle_step']:>7.3f}           | "
                f"{r['colloidal_particle_steps_per_s_per_core'] / 1e6:>9.3f} "
                f"{r['stock_particle_steps_per_s_per_core'] / 1e6:>7.3f}                 | "
                f"{r['colloidal_over_stock']:>7.2f} {r['plain_over_stock']:>7.2f} "
                f"(min {r['colloidal_over_stock_min']:.2f} {r['plain_over_stock_min']:.2f})")
        lines.append("")
        for key, g in s["growth_with_n"].items():
            lines.append(f"cost growth N {min(self.sizes)} -> {max(self.sizes)} ({key}): "
                         + ", ".join(f"{v} {x:.2f}x" for v, x in g.items()))
        for key, by_mesh in s["growth_with_wall_faces"].items():
            for mesh, by_n in by_mesh.items():
                for n, g in by_n.items():
                    lines.append(f"cost growth wall faces x{self._face_ratio(mesh):.0f} ({mesh}, {key}, N {n}): "
                                 + ", ".join(f"{v} {x:.2f}x" for v, x in g.items()))
        for key, t in s["fluid_step_s"].items():
            lines.append(f"fluid solve (PISO, not in the costs above) {key}: {t * 1e3:.2f} ms per step")
        return "\n".join(lines)

    def _face_ratio(self, mesh: str) -> float:
        base = self.wall_faces.get("base")
        return self.wall_faces[mesh] / base if base else math.nan


def _finite(x: Any) -> Any:
    """JSON without NaN/Infinity (null instead)."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_finite(v) for v in x]
    return x


def _machine() -> dict[str, Any]:
    info: dict[str, Any] = {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version()}
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                info["cpu"] = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        info["load_average_at_start"] = os.getloadavg()
    except OSError:
        pass
    return info


# --------------------------------------------------------------------------
# The benchmark
# --------------------------------------------------------------------------


def bench(
    n_procs: Iterable[int] = (1, 2),
    quick: bool = False,
    repeats: int | None = None,
    sizes: Sequence[int] | None = None,
    work_dir: str | os.PathLike[str] | None = None,
    keep: bool = False,
    say: Say = print,
) -> BenchReport:
    """Run the benchmark; see the module docstring.  ``quick``: small N, 4x wall faces, one repeat."""
    from pycolloid import build as build_module

    build_module.build(say=lambda msg: None)
    started = time.perf_counter()
    procs = sorted(set(int(p) for p in n_procs))
    if any(p < 1 for p in procs):
        raise PycolloidError(f"n_procs {procs}: accepted: numbers of ranks >= 1")
    sizes = list(sizes) if sizes else ([300, 3000] if quick else [1000, 10000, 100000])
    repeats = repeats or (1 if quick else 3)
    meshes = QUICK_MESHES if quick else MESHES

    configs: list[_Config] = []
    for np_ in procs:
        for mesh, spec in meshes.items():
            for n in [0, *sizes]:
                for v in VARIANTS:
                    configs.append(_Config(mesh, n, np_, v, _steps(n, spec.refine, quick)))
            configs.append(_Config(mesh, 0, np_, "plain", 6 if quick or spec.refine > 1 else 20, fluid=True))

    root = Path(work_dir) if work_dir else Path(tempfile.mkdtemp(prefix="pycolloid-bench-"))
    root.mkdir(parents=True, exist_ok=True)
    solver_dir = snapshot_build(root / ".solver")
    machine = {**_machine(), **_source_state()}
    cases: dict[tuple[str, int, int, str, bool], Path] = {}
    wall_faces: dict[str, int] = {}
    say(f"writing {len({(c.mesh, c.n_particles, c.n_procs, c.variant == 'plain', c.fluid) for c in configs})} cases in {root}")
    for c in configs:
        written_as = "plain" if c.variant == "plain" else "colloidal"
        key = (c.mesh, c.n_particles, c.n_procs, written_as, c.fluid)
        if key not in cases:
            name = f"{c.mesh}-n{c.n_particles}-np{c.n_procs}-{'fluid' if c.fluid else written_as}"
            cases[key] = bench_case(root / name, c.n_particles, written_as, meshes[c.mesh], c.n_procs,
                                    steps=c.steps, fluid=c.fluid)
            wall_faces.setdefault(c.mesh, sum(wall_patches(cases[key]).values()))

    runs: list[BenchRun] = []
    for rep in range(repeats):
        order = configs if rep % 2 == 0 else list(reversed(configs))
        for i, c in enumerate(order, 1):
            written_as = "plain" if c.variant == "plain" else "colloidal"
            case = cases[(c.mesh, c.n_particles, c.n_procs, written_as, c.fluid)]
            _set_entry(case / "system" / "controlDict", "endTime", repr(c.steps * _dt(case)))
            load = os.getloadavg()[0] if hasattr(os, "getloadavg") else math.nan
            per_step, first, n_end, wall = measure(case, SOLVERS[c.variant], c.n_procs,
                                                   log_name=f"{c.variant}.{rep}", solver_dir=solver_dir,
                                                   cloud_only=not c.fluid)
            if c.n_particles and n_end != c.n_particles and c.variant != "colloidal":
                raise SolverError(f"{case}: {n_end} particles at the end, {c.n_particles} seeded (particles left?)")
            runs.append(BenchRun(c.variant, c.mesh, c.n_particles, c.n_procs, c.steps, per_step, first, n_end, wall,
                                 rep, c.fluid, load))
            say(f"[{rep + 1}/{repeats} {i:>3}/{len(order)}] {c.key:<32} {c.steps:>5} steps "
                f"{per_step * 1e3:9.3f} ms/step  ({wall:.1f} s)")

    report = BenchReport(runs, sizes, procs, repeats, quick, wall_faces, machine, time.perf_counter() - started)
    if not keep and work_dir is None:
        shutil.rmtree(root, ignore_errors=True)
    return report


def _dt(case: Path) -> float:
    text = (case / "system" / "controlDict").read_text()
    match = re.search(r"^deltaT\s+([^;]+);", text, re.MULTILINE)
    if match is None:
        raise PycolloidError(f"{case}/system/controlDict: no deltaT")
    return float(match.group(1))


# --------------------------------------------------------------------------
# The long deposition scene: wall time of its 50 minutes
# --------------------------------------------------------------------------

#: The budget of the long deposition scene: 3000 s simulated in at most 30 minutes on two cores.
LONG_SCENE = "deposition_long"
LONG_BUDGET = 1800.0  # s of wall time ...
LONG_SIMULATED = 3000.0  # ... for this many simulated seconds


@dataclass
class LongRun:
    """One run of the long deposition scene: what it cost against its budget."""

    n_procs: int
    end_time: float  #: simulated [s]
    wall_time: float  #: [s], mesh to reconstruction
    cpu_time: float  #: the solver's own (rank 0) [s]
    adsorbed: int
    load_before: float
    load_after: float

    @property
    def budget(self) -> float:
        """The wall time allowed for this many simulated seconds [s]."""
        return LONG_BUDGET * self.end_time / LONG_SIMULATED

    def text(self) -> str:
        return (f"pycolloid bench --deposition-long: cases/{LONG_SCENE}, {self.end_time:g} s simulated on "
                f"{self.n_procs} core(s)\n"
                f"  wall time {self.wall_time:.0f} s = {self.wall_time / 60:.1f} min "
                f"({self.wall_time / self.budget:.3f} of the budget, {self.budget / 60:.1f} min)\n"
                f"  solver CPU time {self.cpu_time:.0f} s; {self.adsorbed} particles adsorbed\n"
                f"  load average {self.load_before:.2f} before, {self.load_after:.2f} after "
                "(other work on the machine lengthens the wall time)")


def long_deposition(n_procs: int = 1, end_time: float = LONG_SIMULATED, work_dir: str | os.PathLike[str] | None = None,
                    say: Say = print) -> LongRun:
    """Run the shipped long deposition scene to ``end_time`` and time it (wall time: mesh to reconstruction)."""
    from pycolloid import build as build_module
    from pycolloid.casegen import write_case
    from pycolloid.results import solver_cpu_times
    from pycolloid.run import run_case
    from pycolloid.scene import Scene
    from pycolloid.verify.common import scene_data

    if not end_time > 0:
        raise PycolloidError(f"end time {end_time}: accepted: simulated seconds > 0")
    build_module.build(say=lambda msg: None)
    root = Path(work_dir) if work_dir else Path(tempfile.mkdtemp(prefix="pycolloid-bench-long-"))
    case = root / LONG_SCENE
    data = scene_data(LONG_SCENE, {"run.end_time": end_time, "injection.end": end_time,
                                   "run.write_interval": min(end_time, 150.0)})
    write_case(Scene.from_dict(data), case)
    say(f"running {case} to {end_time:g} s on {n_procs} core(s) ...")
    load_before = os.getloadavg()[0]
    started = time.perf_counter()
    result = run_case(case, np=n_procs, progress="lines")
    wall = time.perf_counter() - started
    _, cpu = solver_cpu_times(case)
    run = LongRun(n_procs, end_time, wall, float(cpu[-1]) if len(cpu) else math.nan,
                  int(result.counts.get("adsorbed", 0)), load_before, os.getloadavg()[0])
    if work_dir is None:
        shutil.rmtree(root, ignore_errors=True)
    return run
