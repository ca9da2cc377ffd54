"""Scenes: a TOML file (or the same structure as a Python dict) -> validated objects.

A scene describes one experiment: the domain and its mesh, the fluid, the
particles (an explicit list and/or an injection), the physics models and the
run control.  `Scene.from_toml` / `Scene.from_dict` check *everything* before
anything is written and report every problem of the scene in one
`SceneError`; each line names the file, the key path, the value and what is
accepted.  The format is documented with an annotated example in
docs/scenes.md.

Physics citations ("physics.md, Wall collisions") name sections of docs/physics.md.
"""

from __future__ import annotations

import dataclasses
import difflib
import json
import math
import os
import tomllib
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np
from scipy.spatial import cKDTree

from pycolloid import models
from pycolloid.errors import SceneError
from pycolloid.models import Bound as _Bound
from pycolloid.physics.constants import CONCENTRATION_DEFAULT, HAMAKER_DEFAULT, ZETA_TABLE
from pycolloid.supply import layer_factor, supply_layer

__all__ = [
    "CHANNEL_PATCH_NAMES",
    "COLLISION_MODELS",
    "COUPLING_MODELS",
    "DOUBLE_LAYER_MODELS",
    "FACES",
    "HYDROPHOBIC_MODELS",
    "INJECTION_MODELS",
    "PATCH_ROLES",
    "SELF_INDUCED_VELOCITY_METHODS",
    "VAN_DER_WAALS_MODELS",
    "WALL_HYDRODYNAMICS_MODELS",
    "Colloidal",
    "Fluid",
    "Geometry",
    "Injection",
    "Mesh",
    "Parallel",
    "Particles",
    "Patch",
    "Physics",
    "Run",
    "Scene",
    "Walls",
]

# Model words exactly as colloidalFoam reads them (docs/particleProperties.md).
VAN_DER_WAALS_MODELS = models.VAN_DER_WAALS.names  # physics.md, Van der Waals
DOUBLE_LAYER_MODELS = models.DOUBLE_LAYER.names  # physics.md, Electric double layer
COLLISION_MODELS = models.COLLISION.names  # physics.md, Particle collisions
COUPLING_MODELS = ("oneWay", "twoWay")  # physics.md, Two-way coupling
#: Correction of a two-way coupled particle's own disturbance of the fluid velocity (coupling selfInducedVelocity)
SELF_INDUCED_VELOCITY_METHODS = ("discreteGreen", "none")
WALL_HYDRODYNAMICS_MODELS = models.WALL_HYDRODYNAMICS.names
HYDROPHOBIC_MODELS = models.HYDROPHOBIC.names  # physics.md, Hydrophobic force
#: Constants each hydrophobic model needs, as [colloidal] keys hydrophobic_<name> (physics.hydrophobic_force).
HYDROPHOBIC_CONSTANTS = {m.name: tuple(k.foam for k in m.keys) for m in models.HYDROPHOBIC.models}
INJECTION_MODELS = ("none", "perStep", "poisson")  # physics.md, Injection
PATCH_ROLES = ("wall", "inlet", "outlet", "cyclic")
WRITE_CONTROLS = ("timeStep", "runTime")
WRITE_FORMATS = ("ascii", "binary")
DECOMPOSITION_METHODS = ("scotch", "simple")
GEOMETRY_KINDS = ("box", "channel")
FLOW_PROFILES = ("uniform", "poiseuille")  # fluid.profile: the flow written at the start

# The six faces of the axis-aligned domain, in (axis, side) order.
FACES = ("xmin", "xmax", "ymin", "ymax", "zmin", "zmax")
# A channel runs along x: inlet/outlet, walls at y (bottom/top), cyclic sides at z.
CHANNEL_PATCH_NAMES = {
    "xmin": "inlet", "xmax": "outlet", "ymin": "bottom",
    "ymax": "top", "zmin": "front", "zmax": "back",
}
CHANNEL_ROLES = {
    "xmin": "inlet", "xmax": "outlet", "ymin": "wall",
    "ymax": "wall", "zmin": "cyclic", "zmax": "cyclic",
}
# "Down" is towards the bottom wall: -z in a box, -y in a channel.
DEFAULT_GRAVITY = {"box": (0.0, 0.0, -9.81), "channel": (0.0, -9.81, 0.0)}

MAX_LISTED = 10  # per kind of particle problem; the rest are counted

Vec3 = tuple[float, float, float]


# --------------------------------------------------------------------------
# The validated scene
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Patch:
    """One boundary face of the domain and its role."""

    name: str
    face: str  # one of FACES
    role: str  # one of PATCH_ROLES

    @property
    def axis(self) -> int:
        return FACES.index(self.face) // 2

    @property
    def is_max(self) -> bool:
        return FACES.index(self.face) % 2 == 1

    @property
    def inward_normal(self) -> Vec3:
        n = [0.0, 0.0, 0.0]
        n[self.axis] = -1.0 if self.is_max else 1.0
        return (n[0], n[1], n[2])


@dataclass(frozen=True)
class Geometry:
    """An axis-aligned box domain [origin, origin + lengths]."""

    kind: str
    lengths: Vec3
    origin: Vec3
    patches: tuple[Patch, ...]

    @property
    def lower(self) -> np.ndarray:
        return np.array(self.origin, dtype=float)

    @property
    def upper(self) -> np.ndarray:
        return self.lower + np.array(self.lengths, dtype=float)

    def patch(self, face: str) -> Patch:
        return next(p for p in self.patches if p.face == face)

    def walls(self) -> tuple[Patch, ...]:
        return tuple(p for p in self.patches if p.role == "wall")


@dataclass(frozen=True)
class Mesh:
    cells: tuple[int, int, int]
    grading: Vec3


@dataclass(frozen=True)
class Fluid:
    nu: float  # kinematic viscosity [m^2/s] (physics.md, Fluid)
    rho: float  # density [kg/m^3]
    gravity: Vec3  # [m/s^2]
    inlet_velocity: Vec3 | None  # fixedValue on every inlet patch
    initial_velocity: Vec3
    #: "uniform": initial_velocity inside, inlet_velocity on inlets; "poiseuille" (channel): the fully
    #: developed plane Poiseuille profile with mean |inlet_velocity|, inside and on the inlet
    profile: str = "uniform"
    frozen: bool = False  # never solve the fluid: the flow stays as written (solveFluid false)
    #: Time step while the flow is solved until steady (steadyFlow deltaT) [s]; None: the run's dt
    steady_dt: float | None = None
    #: Solve the fluid at every step, steady or not (solveFluid true): the reference set-up the
    #: steady-flow freeze is measured against
    solve_every_step: bool = False


@dataclass(frozen=True, eq=False)
class Particles:
    """The initial cloud: N particles as arrays (positions/velocities (N,3), diameters (N,))."""

    rho_p: float
    positions: np.ndarray
    diameters: np.ndarray
    velocities: np.ndarray

    def __len__(self) -> int:
        return int(self.diameters.shape[0])


@dataclass(frozen=True)
class Injection:
    """physics.md, Injection; keys map one to one onto particleProperties' injection block."""

    model: str
    start: float
    end: float
    box_min: Vec3
    box_max: Vec3
    count_mean: float
    count_variance: float
    rate: float
    velocity_mean: Vec3
    velocity_variance: float
    diameter_mean: float
    diameter_variance: float
    flux_weighted: bool = False  # position density proportional to the fluid speed (fluxWeighted)
    #: Supply layer (supplyLayer): only surfaces within this of a wall are injected [m]; None: the whole box
    supply_layer: float | None = None
    supply_fraction: float = 1.0  # the layer's share of the box's (flux-weighted) particles (supplyFraction)
    supply_leak: float = 0.0  # share of the deposition from beyond the layer (pycolloid.supply)


@dataclass(frozen=True)
class Walls:
    e: float  # normal restitution (physics.md, Wall collisions, Eq. 4.46)
    mu: float  # tangential damping (physics.md, Wall collisions, Eq. 4.48)


@dataclass(frozen=True)
class Physics:
    van_der_waals: str
    double_layer: str
    collision: str
    coupling: str
    adsorption: bool
    H0: float  # adsorbed once h/a <= H0 (physics.md, Adsorption and surface coverage)
    sub_stepping: bool = models.default("physics", "sub_stepping")  # near-wall sub-steps + implicit colloidal force
    brownian: bool = models.default("physics", "brownian")  # Brownian motion (physics.md, Brownian motion), seeded from the scene's seed
    wall_hydrodynamics: str = models.WALL_HYDRODYNAMICS.default  # hindered drag and diffusion near walls
    wall_hydrodynamics_cutoff: float = models.default("physics", "wall_hydrodynamics_cutoff")  # corrections for h/a below this
    hydrophobic: str = models.HYDROPHOBIC.default  # hydrophobic force model (physics.md, Hydrophobic force)
    particle_particle: bool = models.default("physics", "particle_particle")  # colloidal forces between particles too (physics.md, Sphere-sphere forces)
    self_induced_velocity: str = "discreteGreen"  # two-way coupling: the particle's own disturbance removed
    brownian_bridge: bool = models.default("physics", "brownian_bridge")  # Brownian-bridge capture test per near-wall sub-step (brownian bridge)
    #: The sub-steps' displacement length: "decay" (the models' decay length) or "force" (the larger of it and
    #: the force's own |F/(dF/dh)|) (colloidal subStepScale)
    sub_step_scale: str = models.default("physics", "sub_step_scale")
    #: Importance splitting near the walls (physics.md, Importance splitting): levels evenly spaced in the gap
    #: h from splitting_outer to splitting_inner [m]; splitting_factor copies per level gained
    splitting: bool = models.default("physics", "splitting")
    splitting_outer: float = models.default("physics", "splitting_outer")
    splitting_inner: float = models.default("physics", "splitting_inner")
    splitting_levels: int = models.default("physics", "splitting_levels")
    splitting_factor: int = models.default("physics", "splitting_factor")

    @property
    def colloidal_on(self) -> bool:
        return self.van_der_waals != "none" or self.double_layer != "none" or self.hydrophobic != "none"


@dataclass(frozen=True)
class Colloidal:
    """DLVO properties (physics.md, Colloidal forces at a wall); unused ones keep their defaults."""

    hamaker: float
    wavelength: float
    concentration: float
    valence: int
    T: float
    eps_r: float
    zeta_particle: float
    zeta_wall: float
    cutoff: float
    force_limit: float | None
    #: The hydrophobic model's constants by physics.hydrophobic_force name (C0 [N/m], D0 [m], K [J], ...)
    hydrophobic: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class Run:
    dt: float
    start_time: float
    end_time: float
    write_control: str
    write_interval: float  # time steps (int) for timeStep, seconds for runTime
    write_format: str
    write_precision: int


@dataclass(frozen=True)
class Parallel:
    n_procs: int
    method: str
    n: tuple[int, int, int]


@dataclass(frozen=True, eq=False)
class Scene:
    """A complete, validated scene.  Build it with `from_toml` or `from_dict`."""

    geometry: Geometry
    mesh: Mesh
    fluid: Fluid
    particles: Particles
    injection: Injection | None
    walls: Walls
    physics: Physics
    colloidal: Colloidal
    run: Run
    parallel: Parallel
    seed: int = 1
    description: str = ""
    source: str = "<dict>"
    #: Values that are valid but likely mistakes (a unit slip, a key no model reads), one line each
    #: naming the file, key and value; a key listed in the scene's top-level `allow` is not warned of
    warnings: tuple[str, ...] = ()

    @classmethod
    def from_toml(cls, path: str | Path) -> Scene:
        """Read and validate a TOML scene; raise SceneError listing every problem."""
        path = Path(path)
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except OSError as exc:
            raise SceneError(f"{path}: cannot read the scene: {exc.strerror or exc}") from exc
        except UnicodeDecodeError as exc:
            raise SceneError(f"{path}: not a text file in UTF-8 (byte {exc.object[exc.start]:#04x} at offset "
                             f"{exc.start}); accepted: a TOML scene saved as UTF-8") from exc
        except (tomllib.TOMLDecodeError, ValueError) as exc:  # ValueError: an integer of > 4300 digits
            raise SceneError(f"{path}: not valid TOML: {exc}") from exc
        return cls.from_dict(data, source=str(path))

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "<dict>") -> Scene:
        """Validate a scene given as nested dicts (the TOML structure); raise SceneError."""
        problems = _Problems(source)
        scene = _build_scene(problems, data)
        problems.raise_if_any()
        assert scene is not None
        return scene


# --------------------------------------------------------------------------
# Problem collection and typed readers
# --------------------------------------------------------------------------


class _Missing:
    def __repr__(self) -> str:
        return "<required>"


REQUIRED: Any = _Missing()


def show(value: Any, limit: int = 70) -> str:
    """A value as TOML-ish text for messages, shortened."""
    text = _show(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _show(value: Any) -> str:
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, np.ndarray):
        return f"array of shape {value.shape}" if value.size > 6 else _show(value.tolist())
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k} = {_show(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_show(v) for v in value[:8]) + (", ..." if len(value) > 8 else "") + "]"
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return repr(value)


def _g(x: float) -> str:
    """A number for messages: short but exact enough."""
    return f"{x:.6g}"


def _point(p: Sequence[float] | np.ndarray) -> str:
    return "[" + ", ".join(_g(float(x)) for x in p) + "]"


class _Problems:
    """Collects every problem of one scene; raised together as one SceneError."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.items: list[str] = []
        self.warnings: list[str] = []
        self.allow: frozenset[str] = frozenset()  # keys the scene accepts on purpose (top-level allow)
        # Relative paths in the scene (particles.file) are relative to the scene file.
        self.base_dir = Path(source).parent if not source.startswith("<") else Path.cwd()

    def add(self, path: str, value: Any, problem: str, accepted: str) -> None:
        shown = "" if value is REQUIRED else f" = {show(value)}"
        self.items.append(f"{path}{shown}: {problem}; accepted: {accepted}")

    def note(self, text: str) -> None:
        self.items.append(text)

    def warn(self, path: str, value: Any, problem: str, accepted: str) -> None:
        """A valid value that is likely a mistake: said, not refused (`allow = ["<path>"]` silences it)."""
        if path not in self.allow:
            self.warnings.append(f"{self.source}: {path} = {show(value)}: {problem}; expected: {accepted} "
                                 f'(if it is meant, add "{path}" to the top-level allow = [...] of the scene)')

    def raise_if_any(self) -> None:
        if not self.items:
            return
        n = len(self.items)
        head = f"{self.source}: {n} problem{'s' if n > 1 else ''} in the scene"
        lines = "\n".join(f"  {self.source}: {item}" for item in self.items)
        raise SceneError(f"{head}:\n{lines}")


def _is_number(x: Any) -> bool:
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))


def _finite(x: Any) -> bool:
    """A finite number as a float64 (a 400-digit integer is not: float() overflows)."""
    try:
        return math.isfinite(float(x))
    except OverflowError:
        return False


def _is_integer(x: Any) -> bool:
    return isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_))


POSITIVE = _Bound(gt=0)
_SOLVER = object()  # _Section.registered: the default is the solver's
NON_NEGATIVE = _Bound(ge=0)
UNIT = _Bound(ge=0, le=1)
ANY = _Bound()


class _Section:
    """Typed access to one table of the scene; unknown keys are reported on creation."""

    def __init__(self, problems: _Problems, path: str, data: Any, allowed: Sequence[str]) -> None:
        self.problems = problems
        self.path = path
        self.allowed = tuple(allowed)
        self.data: Mapping[str, Any] = data if isinstance(data, Mapping) else {}
        if not isinstance(data, Mapping):
            problems.add(path, data, "must be a table", f"a table with keys {', '.join(allowed)}")
        self._reject_unknown()

    def key(self, name: str) -> str:
        return f"{self.path}.{name}" if self.path else name

    def _reject_unknown(self) -> None:
        for name in self.data:
            if name not in self.allowed:
                self.problems.add(self.key(str(name)), self.data[name], "unknown key" + did_you_mean(str(name), self.allowed),
                                  "keys " + ", ".join(self.allowed))

    def has(self, name: str) -> bool:
        return name in self.data

    def raw(self, name: str, default: Any = REQUIRED, accepted: str = "") -> Any:
        if name in self.data:
            return self.data[name]
        if default is REQUIRED:
            self.problems.add(self.key(name), REQUIRED, "required key is missing", accepted)
        return default

    def number(self, name: str, default: Any = REQUIRED, bound: _Bound = ANY, unit: str = "") -> float | None:
        accepted = f"a number {bound.text()}".rstrip() + (f" [{unit}]" if unit else "")
        value = self.raw(name, default, accepted)
        if value is REQUIRED or value is None:
            return None
        if not _is_number(value) or not _finite(value):
            self.problems.add(self.key(name), value, "not finite" if _is_number(value) else "not a number", accepted)
            return None
        if not bound.ok(float(value)):
            self.problems.add(self.key(name), value, f"out of range (must be {bound.text()})", accepted)
            return None
        return float(value)

    def integer(self, name: str, default: Any = REQUIRED, bound: _Bound = ANY) -> int | None:
        accepted = f"an integer {bound.text()}".rstrip()
        value = self.raw(name, default, accepted)
        if value is REQUIRED or value is None:
            return None
        if not _is_integer(value):
            self.problems.add(self.key(name), value, "not an integer", accepted)
            return None
        if not bound.ok(int(value)):
            self.problems.add(self.key(name), value, f"out of range (must be {bound.text()})", accepted)
            return None
        return int(value)

    def boolean(self, name: str, default: Any = REQUIRED) -> bool | None:
        value = self.raw(name, default, "true or false")
        if value is REQUIRED or value is None:
            return None
        if not isinstance(value, (bool, np.bool_)):
            self.problems.add(self.key(name), value, "not a boolean", "true or false")
            return None
        return bool(value)

    def text(self, name: str, default: Any = REQUIRED) -> str | None:
        value = self.raw(name, default, "a string")
        if value is REQUIRED or value is None:
            return None
        if not isinstance(value, str):
            self.problems.add(self.key(name), value, "not a string", "a string")
            return None
        return value

    def choice(self, name: str, choices: Sequence[str], default: Any = REQUIRED) -> str | None:
        accepted = " | ".join(f'"{c}"' for c in choices)
        value = self.raw(name, default, accepted)
        if value is REQUIRED or value is None:
            return None
        if not isinstance(value, str) or value not in choices:
            hint = did_you_mean(value, choices) if isinstance(value, str) else ""
            self.problems.add(self.key(name), value, "not an allowed value" + hint, accepted)
            return None
        return value

    def registered(self, name: str, default: Any = _SOLVER) -> Any:
        """The key `name` of this table as pycolloid.models holds it: its kind, bound, unit and default.

        default _SOLVER: the solver's (None, left out, for a key written only when given).
        """
        key = models.scene_key(self.path, name)
        if default is _SOLVER:
            default = None if key.write == "given" else REQUIRED if key.required else key.default
        if key.kind == "bool":
            return self.boolean(name, default)
        if key.kind == "word":
            return self.choice(name, key.choices, default)
        if key.kind == "int":
            return self.integer(name, default, key.bound)
        return self.number(name, default, key.bound, key.unit)

    def vector(self, name: str, default: Any = REQUIRED, bound: _Bound = ANY,
               unit: str = "", length: int = 3, integer: bool = False) -> tuple[Any, ...] | None:
        kind = "integers" if integer else "numbers"
        accepted = f"[{length} {kind}" + (f" {bound.text()}" if bound.text() else "") + "]" + (f" [{unit}]" if unit else "")
        value = self.raw(name, default, accepted)
        if value is REQUIRED or value is None:
            return None
        return check_vector(self.problems, self.key(name), value, accepted, bound, length, integer)


def check_vector(problems: _Problems, path: str, value: Any, accepted: str,
                 bound: _Bound = ANY, length: int = 3, integer: bool = False) -> tuple[Any, ...] | None:
    """A list of `length` numbers, each finite and within `bound`; None (and a problem) if not."""
    is_item = _is_integer if integer else _is_number
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if not isinstance(value, (list, tuple)) or len(value) != length or not all(is_item(v) for v in value):
        problems.add(path, value, f"not a list of {length} {'integers' if integer else 'numbers'}", accepted)
        return None
    if not all(_finite(v) for v in value):
        problems.add(path, value, "not finite", accepted)
        return None
    if not all(bound.ok(float(v)) for v in value):
        problems.add(path, value, f"a component is out of range (each must be {bound.text()})", accepted)
        return None
    return tuple(int(v) for v in value) if integer else tuple(float(v) for v in value)


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """' (did you mean "x"?)' for the closest choice, case-insensitively; '' if none is close."""
    choices = list(choices)
    lowered = {c.lower(): c for c in choices}
    close = difflib.get_close_matches(word.lower(), list(lowered), n=1, cutoff=0.6)
    return f' (did you mean "{lowered[close[0]]}"?)' if close else ""


# --------------------------------------------------------------------------
# Sections
# --------------------------------------------------------------------------

TOP_KEYS = ("description", "seed", "geometry", "mesh", "fluid", "particles", "injection",
            "walls", "physics", "colloidal", "run", "parallel", "allow")
#: The solver reads the seed as a label (int32)
SEED_BOUND = _Bound(ge=0, le=2**31 - 1)


def _build_scene(problems: _Problems, data: Any) -> Scene | None:
    top = _Section(problems, "", data, TOP_KEYS)
    problems.allow = _allowed_keys(top)
    description = top.text("description", "")
    seed = top.integer("seed", 1, SEED_BOUND)
    geometry = _geometry(_sub(top, "geometry", GEOMETRY_KEYS))
    mesh = _mesh(_sub(top, "mesh", MESH_KEYS))
    fluid = _fluid(_sub(top, "fluid", FLUID_KEYS), geometry)
    walls = _walls(_sub(top, "walls", WALLS_KEYS, optional=True))
    physics = _physics(_sub(top, "physics", PHYSICS_KEYS, optional=True))
    colloidal = _colloidal(_sub(top, "colloidal", COLLOIDAL_KEYS, optional=True), physics)
    particles = _particles(_sub(top, "particles", PARTICLE_KEYS), geometry)
    injection = _injection(_sub(top, "injection", INJECTION_KEYS, optional=True), geometry)
    if isinstance(top.data.get("injection"), Mapping) and not top.data["injection"]:
        problems.add("injection", {}, "an empty table injects nothing",
                     f'model = {" | ".join(repr(m) for m in INJECTION_MODELS[1:])} with its keys, or no [injection]')
    run = _run(_sub(top, "run", RUN_KEYS))
    parallel = _parallel(_sub(top, "parallel", PARALLEL_KEYS, optional=True), mesh)
    _check_injection_time(problems, injection, run)
    injection = _supply_layer(problems, top, injection, geometry, fluid, colloidal)
    parts = (geometry, mesh, fluid, particles, walls, physics, colloidal, run, parallel, seed, description)
    if problems.items or any(p is None for p in parts):
        return None
    scene = Scene(geometry, mesh, fluid, particles, injection, walls, physics, colloidal,  # type: ignore[arg-type]
                  run, parallel, seed, description, problems.source)  # type: ignore[arg-type]
    _check_size(problems, scene)
    _warn_unused(problems, data, scene)
    _warn_implausible(problems, scene)
    return None if problems.items else dataclasses.replace(scene, warnings=tuple(problems.warnings))


def _allowed_keys(top: _Section) -> frozenset[str]:
    """allow = ["fluid.nu", ...]: keys whose plausibility warnings the scene silences on purpose."""
    value = top.raw("allow", [])
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        top.problems.add("allow", value, "not a list of strings", 'a list of dotted keys, e.g. ["fluid.nu"]')
        return frozenset()
    return frozenset(value)


# --------------------------------------------------------------------------
# What the machine can hold; what no model reads; what is likely a unit slip
# --------------------------------------------------------------------------

#: OpenFOAM counts cells, faces and points in labels (int32 in this build)
LABEL_MAX = 2**31 - 1
#: Bytes per cell of a transient incompressible run (mesh addressing, U, p, phi, the matrices)
#: and per particle (the particle, its fields and the cloud's lists), rounded up from
#: colloidalFoam's peak resident memory, serial: 71 MB at 8000 cells, 260 MB at 128,000 cells
#: (1.6 kB per cell), +38 MB for 10^5 particles (380 B each).  The estimate only has to tell a
#: feasible run from an absurd one.
BYTES_PER_CELL = 2000
BYTES_PER_PARTICLE = 600


def _physical_memory() -> int:
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return 2**63 - 1


def max_particles(scene: Scene) -> float:
    """The most particles the run can hold: the initial cloud and every injection (none leaves)."""
    n = float(len(scene.particles))
    inj = scene.injection
    if inj is not None:
        duration = max(0.0, min(inj.end, scene.run.end_time) - max(inj.start, scene.run.start_time))
        if inj.model == "perStep":
            spread = 3 * math.sqrt(inj.count_variance)
            n += (inj.count_mean + spread) * math.ceil(duration / scene.run.dt)
        else:
            n += inj.rate * inj.supply_fraction * duration  # only the supply layer's share is injected
    return n


def memory_estimate(scene: Scene) -> float:
    """Bytes the solver needs at most: the mesh and the largest cloud (BYTES_PER_CELL, BYTES_PER_PARTICLE)."""
    return BYTES_PER_CELL * math.prod(scene.mesh.cells) + BYTES_PER_PARTICLE * max_particles(scene)


def _check_size(problems: _Problems, scene: Scene) -> None:
    """Counts the solver's int32 labels hold, and memory the machine has."""
    nx, ny, nz = scene.mesh.cells
    points = (nx + 1) * (ny + 1) * (nz + 1)
    faces = 3 * nx * ny * nz + nx * ny + ny * nz + nz * nx
    if max(points, faces) > LABEL_MAX:
        problems.add("mesh.cells", list(scene.mesh.cells),
                     f"{points:.3g} points and {faces:.3g} faces: more than OpenFOAM's labels hold ({LABEL_MAX})",
                     f"cells whose faces number at most {LABEL_MAX:.3g}")
        return
    n = max_particles(scene)
    if n > LABEL_MAX:
        key = "injection.count_mean" if scene.injection and scene.injection.model == "perStep" else "injection.rate"
        problems.add(key, getattr(scene.injection, key.split(".")[1]),
                     f"up to {n:.3g} particles: more than the solver's labels hold ({LABEL_MAX})",
                     f"at most {LABEL_MAX:.3g} particles over the run")
        return
    need, have = memory_estimate(scene), _physical_memory()
    if need > have:
        problems.add("mesh.cells", list(scene.mesh.cells),
                     f"the run needs about {need / 2**30:.3g} GiB ({math.prod(scene.mesh.cells):.3g} cells x "
                     f"{BYTES_PER_CELL} B, up to {n:.3g} particles x {BYTES_PER_PARTICLE} B); this machine has "
                     f"{have / 2**30:.3g} GiB", "fewer cells or particles (count_mean, rate, end_time)")


def _given_section(given: Mapping[str, Any], name: str) -> Mapping[str, Any]:
    """The table ``name`` as the scene file gave it ({} when absent or not a table)."""
    section = given.get(name)
    return section if isinstance(section, Mapping) else {}


def _warn_unused(problems: _Problems, data: Any, scene: Scene) -> None:
    """Keys given that no model of the scene reads: said, since the run will not use them."""
    physics, given = scene.physics, data if isinstance(data, Mapping) else {}
    colloidal = _given_section(given, "colloidal")
    readers = {"hamaker": physics.van_der_waals != "none", "wavelength": physics.van_der_waals != "none",
               "cutoff": physics.colloidal_on, "force_limit": physics.colloidal_on}
    for key in ("concentration", "valence", "T", "eps_r", "zeta_particle", "zeta_wall"):
        readers[key] = physics.double_layer != "none"
    for key in colloidal:
        if key in readers and not readers[key]:
            problems.warn(f"colloidal.{key}", colloidal[key], "no model of [physics] reads it (van_der_waals = "
                          f'"{physics.van_der_waals}", double_layer = "{physics.double_layer}")',
                          "a [physics] model that uses it (van_der_waals, double_layer), or no such key")
    phys = _given_section(given, "physics")
    if "H0" in phys and not physics.adsorption:
        problems.warn("physics.H0", phys["H0"], "adsorption is off, so H0 is not used", "adsorption = true, or no H0")
    inj = _given_section(given, "injection")
    model = scene.injection.model if scene.injection else "none"
    for key, reader in (("rate", "poisson"), ("count_mean", "perStep"), ("count_variance", "perStep")):
        if key in inj and model != reader:
            problems.warn(f"injection.{key}", inj[key], f'only model = "{reader}" reads it (model = "{model}")',
                          f'model = "{reader}", or no {key}')
    if not len(scene.particles) and scene.injection is None:
        problems.warn("particles", "no particles", "the scene has no initial particles and no injection",
                      "particles.list/file/positions, or an [injection]")


@dataclass(frozen=True)
class _Plausible:
    """A likely unit slip: values of `key` outside lo .. hi (inside, when `inverted`) and what was meant."""

    key: str
    value: Callable[[Scene], float | None]  #: None when no model reads the key
    lo: float
    hi: float
    expected: str
    inverted: bool = False

    def check(self, problems: _Problems, scene: Scene) -> None:
        x = self.value(scene)
        if x is None or (self.lo <= x <= self.hi) != self.inverted:
            return
        where = (f"in {_g(self.lo)} .. {_g(self.hi)}, which reads as another unit" if self.inverted
                 else f"outside the plausible range {_g(self.lo)} .. {_g(self.hi)}")
        problems.warn(self.key, x, where, self.expected)


PLAUSIBLE = (
    _Plausible("fluid.nu", lambda s: s.fluid.nu, 1e-8, 1e-4,
               "kinematic viscosity in m^2/s (water 1e-6); 1e-3 is water's dynamic viscosity in Pa s"),
    # a density of 0.1 .. 30 kg/m^3 reads as g/cm^3; a nearly massless fluid (1e-6) is a test's choice
    _Plausible("fluid.rho", lambda s: s.fluid.rho, 0.1, 30.0, "a density in kg/m^3 (water 1000), not g/cm^3",
               inverted=True),
    _Plausible("particles.rho_p", lambda s: s.particles.rho_p, 0.1, 30.0,
               "a density in kg/m^3 (polystyrene 1050), not g/cm^3", inverted=True),
    _Plausible("colloidal.hamaker", lambda s: s.colloidal.hamaker if s.physics.van_der_waals != "none" else None,
               1e-23, 1e-18, "a Hamaker constant in J (1e-21 to 1e-19 J is typical)"),
    _Plausible("colloidal.T", lambda s: s.colloidal.T if s.physics.double_layer != "none" else None, 250.0, 400.0,
               "a temperature in K (298.15 K is 25 deg C), not deg C"),
    _Plausible("colloidal.concentration",
               lambda s: s.colloidal.concentration if s.physics.double_layer != "none" else None, 1e-7, 0.5,
               "a concentration in mol/L (1e-4 to 0.1 typical), not mmol/L"),
    _Plausible("injection.diameter_mean", lambda s: s.injection.diameter_mean if s.injection else None,
               1e-9, 1e-4, "a diameter in m (colloids: 1e-8 to 1e-5 m), not um"),
)


def _warn_implausible(problems: _Problems, scene: Scene) -> None:
    for rule in PLAUSIBLE:
        rule.check(problems, scene)
    d = scene.particles.diameters
    if len(d) and not ((d >= 1e-9) & (d <= 1e-4)).all():
        i = int(np.flatnonzero((d < 1e-9) | (d > 1e-4))[0])
        problems.warn("particles", float(d[i]), f"particle {i} has a diameter outside 1e-09 .. 0.0001",
                      "a diameter in m (colloids: 1e-8 to 1e-5 m), not um")


def _sub(parent: _Section, name: str, allowed: Sequence[str], optional: bool = False) -> _Section | None:
    """The sub-table `name`; an empty one if optional and absent; None (problem) if required and absent."""
    if name not in parent.data:
        if optional:
            return _Section(parent.problems, parent.key(name), {}, allowed)
        parent.problems.add(parent.key(name), REQUIRED, "required table is missing",
                            f"a [{parent.key(name)}] table with keys {', '.join(allowed)}")
        return None
    return _Section(parent.problems, parent.key(name), parent.data[name], allowed)


GEOMETRY_KEYS = ("kind", "lengths", "origin", "patches")


def _geometry(sec: _Section | None) -> Geometry | None:
    if sec is None:
        return None
    kind = sec.choice("kind", GEOMETRY_KINDS)
    lengths = sec.vector("lengths", bound=POSITIVE, unit="m")
    origin = sec.vector("origin", (0.0, 0.0, 0.0), unit="m")
    patches = _patches(sec, kind) if kind else None
    if kind is None or lengths is None or origin is None or patches is None:
        return None
    return Geometry(kind, lengths, origin, patches)  # type: ignore[arg-type]


def _patches(sec: _Section, kind: str) -> tuple[Patch, ...] | None:
    """Roles per face: fixed for a channel, chosen per face for a box (default all walls)."""
    if kind == "channel":
        if sec.has("patches"):
            sec.problems.add(sec.key("patches"), sec.data["patches"],
                             'a channel\'s patches are fixed (inlet xmin, outlet xmax, walls bottom ymin / top ymax, '
                             'cyclic front zmin / back zmax)', 'no "patches" key, or kind = "box" with patches per face')
            return None
        return tuple(Patch(CHANNEL_PATCH_NAMES[f], f, CHANNEL_ROLES[f]) for f in FACES)
    table = _Section(sec.problems, sec.key("patches"), sec.data.get("patches", {}), FACES)
    roles = [table.choice(face, PATCH_ROLES, "wall") for face in FACES]
    if any(r is None for r in roles):
        return None
    patches = tuple(Patch(face, face, role) for face, role in zip(FACES, roles))  # type: ignore[arg-type]
    return patches if _patch_roles_ok(table, patches) else None


def _patch_roles_ok(table: _Section, patches: tuple[Patch, ...]) -> bool:
    ok = True
    for axis, name in enumerate("xyz"):
        lo, hi = patches[2 * axis], patches[2 * axis + 1]
        if (lo.role == "cyclic") != (hi.role == "cyclic"):
            table.problems.add(table.key(lo.face if lo.role == "cyclic" else hi.face), "cyclic",
                               f"cyclic faces come in pairs: {name}min and {name}max must both be cyclic",
                               f'{name}min = "cyclic" and {name}max = "cyclic", or neither')
            ok = False
    roles = {p.role for p in patches}
    if "inlet" in roles and "outlet" not in roles:
        table.problems.add(table.path, {p.face: p.role for p in patches},
                           "an inlet needs an outlet (incompressible flow must leave the domain)",
                           'at least one face with role "outlet"')
        ok = False
    return ok


MESH_KEYS = ("cells", "grading")


def _mesh(sec: _Section | None) -> Mesh | None:
    if sec is None:
        return None
    cells = sec.vector("cells", bound=_Bound(ge=1), integer=True)
    grading = sec.vector("grading", (1.0, 1.0, 1.0), bound=POSITIVE)
    if cells is None or grading is None:
        return None
    return Mesh(cells, grading)  # type: ignore[arg-type]


FLUID_KEYS = ("nu", "rho", "gravity", "inlet_velocity", "initial_velocity", "profile", "frozen", "steady_dt",
              "solve_every_step")


def _fluid(sec: _Section | None, geometry: Geometry | None) -> Fluid | None:
    if sec is None:
        return None
    nu = sec.number("nu", bound=POSITIVE, unit="m^2/s")
    rho = sec.number("rho", bound=POSITIVE, unit="kg/m^3")
    kind = geometry.kind if geometry else "box"
    gravity = sec.vector("gravity", DEFAULT_GRAVITY[kind], unit="m/s^2")
    initial = sec.vector("initial_velocity", (0.0, 0.0, 0.0), unit="m/s")
    inlet = _inlet_velocity(sec, geometry)
    profile = sec.choice("profile", FLOW_PROFILES, "uniform")
    frozen = sec.boolean("frozen", False)
    steady_dt = sec.number("steady_dt", None, POSITIVE, "s")
    every_step = sec.boolean("solve_every_step", False)
    if None in (nu, rho, gravity, initial, profile, frozen, every_step) or inlet is False:
        return None
    if profile == "poiseuille" and not _poiseuille_ok(sec, geometry, inlet):
        return None
    if frozen and steady_dt is not None:
        sec.problems.add(sec.key("steady_dt"), steady_dt, "a frozen flow is never solved",
                         "no steady_dt, or frozen = false (solved until steady, then frozen)")
        return None
    if every_step and (frozen or steady_dt is not None):
        clash = "frozen" if frozen else "steady_dt"
        sec.problems.add(sec.key("solve_every_step"), True, f"a flow solved at every step is never frozen ({clash} is set)",
                         f"solve_every_step = false, or no {clash}")
        return None
    return Fluid(nu, rho, gravity, inlet, initial, profile, frozen, steady_dt, every_step)  # type: ignore[arg-type]


def _poiseuille_ok(sec: _Section, geometry: Geometry | None, inlet: Vec3 | None) -> bool:
    """profile = "poiseuille": a channel, its inlet velocity along x, no initial_velocity of its own."""
    ok = True
    if geometry is not None and geometry.kind != "channel":
        sec.problems.add(sec.key("profile"), "poiseuille", "needs a channel (walls at y = 0 and y = gap)",
                         'geometry.kind = "channel", or profile = "uniform"')
        return False
    if inlet is not None and (inlet[1] != 0 or inlet[2] != 0):
        sec.problems.add(sec.key("inlet_velocity"), list(inlet), "the Poiseuille profile runs along x",
                         "a speed > 0 [m/s] (the profile's mean), or [u, 0, 0]")
        ok = False
    if sec.has("initial_velocity"):
        sec.problems.add(sec.key("initial_velocity"), sec.data["initial_velocity"],
                         'profile = "poiseuille" sets the initial flow (from inlet_velocity)',
                         'no initial_velocity, or profile = "uniform"')
        ok = False
    return ok


def _inlet_velocity(sec: _Section, geometry: Geometry | None) -> Vec3 | None | Literal[False]:
    """The inlet velocity vector (a number means "that speed into the domain"); False on a problem."""
    if geometry is None:
        return False
    inlets = [p for p in geometry.patches if p.role == "inlet"]
    accepted = "a speed > 0 [m/s] along the inlet's inward normal, or a vector [ux, uy, uz] pointing into the domain"
    if not inlets:
        if sec.has("inlet_velocity"):
            sec.problems.add(sec.key("inlet_velocity"), sec.data["inlet_velocity"],
                             "the domain has no inlet patch", "no inlet_velocity (or add an inlet to geometry.patches)")
            return False
        return None
    value = sec.raw("inlet_velocity", REQUIRED, accepted)
    if value is REQUIRED:
        return False
    if _is_number(value):
        return _inlet_speed(sec, float(value), inlets, accepted)
    vec = check_vector(sec.problems, sec.key("inlet_velocity"), value, accepted)
    if vec is None:
        return False
    if any(np.dot(vec, p.inward_normal) <= 0 for p in inlets):
        sec.problems.add(sec.key("inlet_velocity"), value, "does not point into the domain at every inlet", accepted)
        return False
    return vec  # type: ignore[return-value]


def _inlet_speed(sec: _Section, speed: float, inlets: list[Patch], accepted: str) -> Vec3 | Literal[False]:
    if not (math.isfinite(speed) and speed > 0):
        sec.problems.add(sec.key("inlet_velocity"), speed, "must be a finite speed > 0", accepted)
        return False
    if len(inlets) > 1:
        sec.problems.add(sec.key("inlet_velocity"), speed, "a single speed is ambiguous with several inlets",
                         "a vector [ux, uy, uz] pointing into the domain at every inlet")
        return False
    n = inlets[0].inward_normal
    return (speed * n[0], speed * n[1], speed * n[2])


WALLS_KEYS = ("e", "mu")


def _walls(sec: _Section | None) -> Walls | None:
    if sec is None:
        return None
    e = sec.number("e", 1.0, UNIT)
    mu = sec.number("mu", 0.0, UNIT)
    return None if e is None or mu is None else Walls(e, mu)


PHYSICS_KEYS = ("van_der_waals", "double_layer", "collision", "coupling", "adsorption", "H0", "sub_stepping",
                "brownian", "wall_hydrodynamics", "wall_hydrodynamics_cutoff", "hydrophobic", "particle_particle",
                "self_induced_velocity", "brownian_bridge", "sub_step_scale", "splitting", "splitting_outer",
                "splitting_inner", "splitting_levels", "splitting_factor")
SUB_STEP_SCALES = models.COLLOIDAL.key("subStepScale").choices


def _physics(sec: _Section | None) -> Physics | None:
    if sec is None:
        return None
    values = (
        sec.choice("van_der_waals", VAN_DER_WAALS_MODELS, models.VAN_DER_WAALS.default),
        sec.choice("double_layer", DOUBLE_LAYER_MODELS, models.DOUBLE_LAYER.default),
        sec.choice("collision", COLLISION_MODELS, models.COLLISION.default),
        sec.choice("coupling", COUPLING_MODELS, "oneWay"),
        sec.registered("adsorption"),
        sec.registered("H0"),
        sec.registered("sub_stepping"),
        sec.registered("brownian"),
        sec.choice("wall_hydrodynamics", WALL_HYDRODYNAMICS_MODELS, models.WALL_HYDRODYNAMICS.default),
        sec.registered("wall_hydrodynamics_cutoff"),
        sec.choice("hydrophobic", HYDROPHOBIC_MODELS, models.HYDROPHOBIC.default),
        sec.registered("particle_particle"),
        sec.choice("self_induced_velocity", SELF_INDUCED_VELOCITY_METHODS, "discreteGreen"),
        sec.registered("brownian_bridge"),
        sec.registered("sub_step_scale"),
        sec.registered("splitting"),
        sec.registered("splitting_outer"),
        sec.registered("splitting_inner"),
        sec.registered("splitting_levels"),
        sec.registered("splitting_factor"),
    )
    if None in values:
        return None
    physics = Physics(*values)  # type: ignore[arg-type]
    if physics.particle_particle and not models.VAN_DER_WAALS.model(physics.van_der_waals).sphere_sphere:
        pairs = " | ".join(f'"{m.name}"' for m in models.VAN_DER_WAALS.models if m.sphere_sphere)
        sec.problems.add(sec.key("particle_particle"), True,
                         f'not with van_der_waals = "{physics.van_der_waals}" (a sphere-half-space form with no '
                         'sphere-sphere one)', f'van_der_waals = {pairs}, or particle_particle = false')
        return None
    if physics.brownian_bridge and not (physics.brownian and physics.adsorption):
        sec.problems.add(sec.key("brownian_bridge"), True, "tests Brownian paths for a crossing of the adsorption gap",
                         "brownian = true and adsorption = true, or brownian_bridge = false")
        return None
    if physics.splitting and not _splitting_ok(sec, physics):
        return None
    if physics.particle_particle and not physics.colloidal_on:
        sec.problems.add(sec.key("particle_particle"), True, "no colloidal force model is on",
                         "a van_der_waals, double_layer or hydrophobic model, or particle_particle = false")
        return None
    return physics


def splitting_clashes(physics: Physics) -> list[str]:
    """The switched-on [physics] keys importance splitting cannot run with: copies of one particle are
    alternative histories, so they must not meet (collision) or act on each other or on the fluid."""
    return [name for name, on in (("collision", physics.collision != "none"),
                                  ("particle_particle", physics.particle_particle),
                                  ("coupling", physics.coupling == "twoWay")) if on]


def _splitting_ok(sec: _Section, physics: Physics) -> bool:
    """Importance splitting's conditions (physics.md, Importance splitting); a problem when one fails."""
    if physics.splitting_inner > physics.splitting_outer:
        sec.problems.add(sec.key("splitting_inner"), physics.splitting_inner,
                         f"above splitting_outer = {physics.splitting_outer:g} m (the levels run inwards)",
                         "0 < splitting_inner <= splitting_outer [m]")
        return False
    if physics.splitting_levels == 1 and physics.splitting_inner != physics.splitting_outer:
        sec.problems.add(sec.key("splitting_levels"), 1, "one level has one gap",
                         "splitting_inner = splitting_outer, or splitting_levels >= 2")
        return False
    clashes = splitting_clashes(physics)
    if clashes or not physics.brownian or not (physics.colloidal_on or physics.adsorption):
        sec.problems.add(sec.key("splitting"), True,
                         "copies of one particle are alternative histories: they must not meet or act together"
                         f"{' (on: ' + ', '.join(clashes) + ')' if clashes else ''}, and without Brownian motion "
                         "they stay identical",
                         'brownian = true, a colloidal model or adsorption, collision = "none", '
                         'particle_particle = false and coupling = "oneWay"; or splitting = false')
        return False
    return True


COLLOIDAL_KEYS = tuple(k.scene for k in models.COLLOIDAL.all_keys if k.section == "colloidal" and k.scene)
# Placeholders for the properties of a model that is off (the values of physics.md, Material properties).
COLLOIDAL_DEFAULTS = {"hamaker": HAMAKER_DEFAULT, "concentration": CONCENTRATION_DEFAULT,
                      "zeta_particle": ZETA_TABLE[CONCENTRATION_DEFAULT][0],
                      "zeta_wall": ZETA_TABLE[CONCENTRATION_DEFAULT][1]}


def _colloidal(sec: _Section | None, physics: Physics | None) -> Colloidal | None:
    if sec is None or physics is None:
        return None
    vdw = physics.van_der_waals != "none"
    edl = physics.double_layer != "none"

    def needed(on: bool, name: str) -> Any:
        return REQUIRED if on else COLLOIDAL_DEFAULTS[name]

    values: dict[str, Any] = {
        "hamaker": sec.registered("hamaker", needed(vdw, "hamaker")),
        "wavelength": sec.registered("wavelength"),
        "concentration": sec.registered("concentration", needed(edl, "concentration")),
        "valence": sec.registered("valence"),
        "T": sec.registered("T"),
        "eps_r": sec.registered("eps_r"),
        "zeta_particle": sec.registered("zeta_particle", needed(edl, "zeta_particle")),
        "zeta_wall": sec.registered("zeta_wall", needed(edl, "zeta_wall")),
        "cutoff": sec.registered("cutoff"),
    }
    force_limit = sec.registered("force_limit")
    hydrophobic = _hydrophobic_constants(sec, physics.hydrophobic)
    if any(v is None for v in values.values()) or hydrophobic is None:
        return None
    return Colloidal(**values, force_limit=force_limit, hydrophobic=hydrophobic)  # type: ignore[arg-type]


def _hydrophobic_constants(sec: _Section, model: str) -> dict[str, float] | None:
    """colloidal.hydrophobic_<C0|D0|K|C1|D1|C2|D2>: required for the model in use, decay lengths D > 0."""
    needed = HYDROPHOBIC_CONSTANTS[model]
    for name in HYDROPHOBIC_CONSTANTS["doubleExponential"] + HYDROPHOBIC_CONSTANTS["exponential"] + HYDROPHOBIC_CONSTANTS["powerLaw"]:
        key = f"hydrophobic_{name}"
        if name not in needed and sec.has(key):
            sec.problems.add(sec.key(key), sec.data[key], f'not used by physics.hydrophobic = "{model}"',
                             "only " + (", ".join(f"hydrophobic_{k}" for k in needed) or "no hydrophobic_* keys"))
            return None
    out: dict[str, float] = {}
    for name in needed:
        value = sec.registered(f"hydrophobic_{name}")
        if value is None:
            return None
        out[name] = value
    return out


RUN_KEYS = ("dt", "start_time", "end_time", "write_control", "write_interval", "write_format", "write_precision")


def _run(sec: _Section | None) -> Run | None:
    if sec is None:
        return None
    dt = sec.number("dt", bound=POSITIVE, unit="s")
    start = sec.number("start_time", 0.0, NON_NEGATIVE, "s")
    end = sec.number("end_time", bound=POSITIVE, unit="s")
    control = sec.choice("write_control", WRITE_CONTROLS, "timeStep")
    fmt = sec.choice("write_format", WRITE_FORMATS, "ascii")
    precision = sec.integer("write_precision", 17, _Bound(ge=6, le=17))
    interval = _write_interval(sec, control, dt)
    if None in (dt, start, end, control, fmt, precision, interval):
        return None
    assert dt is not None and start is not None and end is not None
    if not end > start:
        sec.problems.add(sec.key("end_time"), end, f"must be later than start_time = {_g(start)}",
                         f"a number > {_g(start)} [s]")
        return None
    if dt > end - start:
        sec.problems.add(sec.key("dt"), dt, f"longer than the run (end_time - start_time = {_g(end - start)} s)",
                         f"a number in (0, {_g(end - start)}] [s]")
        return None
    return Run(dt, start, end, control, interval, fmt, precision)  # type: ignore[arg-type]


def _write_interval(sec: _Section, control: str | None, dt: float | None) -> float | None:
    if control == "runTime":
        value = sec.number("write_interval", REQUIRED, POSITIVE, "s")
        if value is not None and dt is not None and value < dt:
            sec.problems.add(sec.key("write_interval"), value, f"shorter than dt = {_g(dt)} s",
                             f"a number >= {_g(dt)} [s] (write_control = \"runTime\")")
            return None
        return value
    steps = sec.integer("write_interval", 100, _Bound(ge=1))
    return None if steps is None else float(steps)


PARALLEL_KEYS = ("n_procs", "method", "n")


def _parallel(sec: _Section | None, mesh: Mesh | None) -> Parallel | None:
    if sec is None:
        return None
    n_procs = sec.integer("n_procs", 1, _Bound(ge=1))
    method = sec.choice("method", DECOMPOSITION_METHODS, "scotch")
    if method == "simple":
        n = sec.vector("n", REQUIRED, bound=_Bound(ge=1), integer=True)
    else:
        n = (n_procs or 1, 1, 1)
    if n_procs is None or method is None or n is None:
        return None
    if method == "simple" and math.prod(n) != n_procs:
        sec.problems.add(sec.key("n"), list(n), f"the product {math.prod(n)} differs from n_procs = {n_procs}",
                         f"three integers whose product is {n_procs}")
        return None
    if method != "simple" and sec.has("n"):
        sec.problems.add(sec.key("n"), sec.data["n"], 'only used by method = "simple"', 'no "n" with method = "scotch"')
        return None
    if mesh is not None and n_procs > math.prod(mesh.cells):
        sec.problems.add(sec.key("n_procs"), n_procs, f"more processors than cells ({math.prod(mesh.cells)})",
                         f"an integer in [1, {math.prod(mesh.cells)}]")
        return None
    return Parallel(n_procs, method, n)  # type: ignore[arg-type]


# --------------------------------------------------------------------------
# Particles: the explicit initial cloud
# --------------------------------------------------------------------------

PARTICLE_KEYS = ("rho_p", "list", "file", "positions", "diameters", "velocities")
CLOUD_FORMS = ("list", "file", "positions")  # one of these: a TOML list, a data file, or columns
PARTICLE_ITEM_KEYS = ("position", "diameter", "velocity")


@dataclass
class _Cloud:
    """Arrays of a cloud under validation plus how to name particle i's keys."""

    positions: np.ndarray
    diameters: np.ndarray
    velocities: np.ndarray
    path: Callable[[int, str], str] = field(repr=False)


def _particles(sec: _Section | None, geometry: Geometry | None) -> Particles | None:
    if sec is None:
        return None
    rho_p = sec.number("rho_p", bound=POSITIVE, unit="kg/m^3")
    forms = [f for f in CLOUD_FORMS if sec.has(f)]
    if len(forms) > 1 or (forms and forms[0] != "positions" and (sec.has("diameters") or sec.has("velocities"))):
        sec.problems.add(sec.key(forms[0]), sec.data[forms[0]], "give the particles in one form only",
                         "particles.list = [{position, diameter, velocity}, ...], or particles.file = \"cloud.csv\", "
                         "or particles.positions/diameters/velocities")
        return None
    if sec.has("list"):
        cloud = _cloud_from_list(sec, sec.data["list"])
    elif sec.has("file"):
        cloud = _cloud_from_file(sec)
    else:
        cloud = _cloud_from_columns(sec)
    if cloud is None or rho_p is None:
        return None
    if geometry is not None and not _cloud_placement_ok(sec.problems, cloud, geometry):
        return None
    return Particles(rho_p, cloud.positions, cloud.diameters, cloud.velocities)


FILE_ACCEPTED = ("a .npy file or a text file (.csv: comma-separated, else whitespace; '#' comments) "
                 "of rows x y z d, or x y z d ux uy uz [SI units]")


def _cloud_from_file(sec: _Section) -> _Cloud | None:
    """particles.file: a large initial cloud as data, relative to the scene file (TOML is slow for 1e5 tables)."""
    name = sec.text("file")
    if name is None:
        return None
    path = Path(name) if Path(name).is_absolute() else sec.problems.base_dir / name

    def row(i: int, key: str) -> str:
        return f"{sec.key('file')}[{i}].{key}"

    try:
        data = _read_cloud_file(path)
    except (OSError, ValueError, EOFError) as exc:  # UnicodeDecodeError is a ValueError
        problem = f"cannot read {path}: {getattr(exc, 'strerror', None) or exc}"
        sec.problems.add(sec.key("file"), name, problem, FILE_ACCEPTED)
        return None
    if data.ndim != 2 or data.shape[1] not in (4, 7) or data.dtype.kind not in "iuf":
        sec.problems.add(sec.key("file"), name, f"holds an array of shape {data.shape}, dtype {data.dtype}",
                         FILE_ACCEPTED)
        return None
    data = data.astype(float)
    vel = data[:, 4:7] if data.shape[1] == 7 else np.zeros((len(data), 3))
    return _cloud_values_ok(sec.problems, _Cloud(data[:, :3].copy(), data[:, 3].copy(), vel.copy(), row))


def _read_cloud_file(path: Path) -> np.ndarray:
    if path.is_dir():
        raise IsADirectoryError(21, "a folder, not a file", str(path))
    if not path.is_file():
        raise FileNotFoundError(2, "No such file", str(path))
    if path.suffix == ".npy":
        data = np.asarray(np.load(path, allow_pickle=False))
    else:
        data = np.loadtxt(path, delimiter="," if path.suffix == ".csv" else None, comments="#", ndmin=2,
                          encoding="utf-8")
    if not data.size:
        raise ValueError("it holds no particles (no rows)")
    return data


def _empty_cloud(path: Callable[[int, str], str]) -> _Cloud:
    return _Cloud(np.zeros((0, 3)), np.zeros(0), np.zeros((0, 3)), path)


def _cloud_from_list(sec: _Section, items: Any) -> _Cloud | None:
    """particles.list: an array of tables {position, diameter, velocity (optional, default 0)}."""
    def path(i: int, key: str) -> str:
        return f"{sec.key('list')}[{i}].{key}"

    if not isinstance(items, (list, tuple)):
        sec.problems.add(sec.key("list"), items, "not a list", "an array of tables {position, diameter, velocity}")
        return None
    if not items:
        return _empty_cloud(path)
    n = len(items)
    # Rows with a type problem keep placeholder values that pass the bulk checks.
    pos: list[Any] = [_ORIGIN] * n
    dia: list[Any] = [1.0] * n
    vel: list[Any] = [_ORIGIN] * n
    before = len(sec.problems.items)
    for i, item in enumerate(items):
        if not _plain_item(item, i, pos, dia, vel):
            _particle_item(sec.problems, i, item, path, pos, dia, vel)
        if len(sec.problems.items) - before >= 3 * MAX_LISTED:
            sec.problems.note(f"{sec.key('list')}: stopped checking at particle {i} of {n} (too many problems)")
            return None
    cloud = _Cloud(np.array(pos, dtype=float), np.array(dia, dtype=float), np.array(vel, dtype=float), path)
    cloud_ok = _cloud_values_ok(sec.problems, cloud)
    return None if len(sec.problems.items) > before else cloud_ok


_ORIGIN = (0.0, 0.0, 0.0)
_PLAIN_NUMBERS = frozenset((float, int))  # type(True) is bool, so booleans are excluded
_ITEM_KEYSET = frozenset(("position", "diameter", "velocity"))


def _plain_vec3(v: Any) -> bool:
    return (type(v) in (list, tuple) and len(v) == 3 and type(v[0]) in _PLAIN_NUMBERS
            and type(v[1]) in _PLAIN_NUMBERS and type(v[2]) in _PLAIN_NUMBERS)


def _plain_item(item: Any, i: int, pos: list[Any], dia: list[Any], vel: list[Any]) -> bool:
    """Fast path for the usual well-formed TOML entry; False sends it to the detailed checks."""
    if type(item) is not dict or not item.keys() <= _ITEM_KEYSET:
        return False
    p, d, v = item.get("position"), item.get("diameter"), item.get("velocity", [0.0, 0.0, 0.0])
    if not (_plain_vec3(p) and type(d) in _PLAIN_NUMBERS and _plain_vec3(v)):
        return False
    pos[i], dia[i], vel[i] = p, d, v
    return True


def _particle_item(problems: _Problems, i: int, item: Any, path: Callable[[int, str], str],
                   pos: list[Any], dia: list[Any], vel: list[Any]) -> None:
    """Type checks for one list entry; fills row i of the arrays (ranges are checked in bulk)."""
    if not isinstance(item, Mapping):
        problems.add(path(i, "")[:-1], item, "not a table", "a table {position, diameter, velocity}")
        return
    for key in item:
        if key not in PARTICLE_ITEM_KEYS:
            problems.add(path(i, str(key)), item[key], "unknown key" + did_you_mean(str(key), PARTICLE_ITEM_KEYS),
                         "keys " + ", ".join(PARTICLE_ITEM_KEYS))
    p, d, v = item.get("position"), item.get("diameter"), item.get("velocity", (0.0, 0.0, 0.0))
    if p is not None and _fast_vec3(p):
        pos[i] = [float(c) for c in p]
    else:
        problems.add(path(i, "position"), REQUIRED if p is None else p,
                     "required key is missing" if p is None else "not a list of 3 numbers", "[x, y, z] [m]")
    if d is not None and _is_number(d):
        dia[i] = float(d)
    else:
        problems.add(path(i, "diameter"), REQUIRED if d is None else d,
                     "required key is missing" if d is None else "not a number", "a number > 0 [m]")
    if _fast_vec3(v):
        vel[i] = [float(c) for c in v]
    else:
        problems.add(path(i, "velocity"), v, "not a list of 3 numbers", "[ux, uy, uz] [m/s]")


def _fast_vec3(v: Any) -> bool:
    return isinstance(v, (list, tuple, np.ndarray)) and len(v) == 3 and all(_is_number(c) for c in v)


def _cloud_from_columns(sec: _Section) -> _Cloud | None:
    """particles.positions (N x 3), diameters (N, or one number for all), velocities (N x 3, optional)."""
    def path(i: int, key: str) -> str:
        return f"{sec.key(key + 's')}[{i}]"

    if not sec.has("positions"):
        if sec.has("diameters") or sec.has("velocities"):
            sec.raw("positions", REQUIRED, "an N x 3 array of particle centres [m]")
            return None
        return _empty_cloud(path)
    pos = _column(sec, "positions", 2)
    if pos is None:
        return None
    n = pos.shape[0]
    dia = _column(sec, "diameters", 1, n)
    vel = _column(sec, "velocities", 2, n) if sec.has("velocities") else np.zeros((n, 3))
    if dia is None or vel is None:
        return None
    return _cloud_values_ok(sec.problems, _Cloud(pos, dia, vel, path))


def _column(sec: _Section, name: str, ndim: int, n: int | None = None) -> np.ndarray | None:
    """A numeric array column; a single number broadcasts for diameters."""
    value = sec.raw(name, REQUIRED, "a number > 0 or a list of N numbers [m]" if ndim == 1 else "an N x 3 array")
    shape = "N" if ndim == 1 else "N x 3"
    accepted = f"an array of {shape} numbers" + (f" with N = {n}" if n is not None else "")
    if value is REQUIRED:
        return None
    arr = _numeric_array(value)
    if arr is not None and arr.size == 0:
        arr = np.zeros((0, 3) if ndim == 2 else 0)
    if arr is not None and ndim == 1 and arr.ndim == 0 and n is not None:
        arr = np.full(n, float(arr))
    bad = arr is None or arr.ndim != ndim or (ndim == 2 and arr.shape[1] != 3) or (n is not None and arr.shape[0] != n)
    if bad:
        sec.problems.add(sec.key(name), value, f"not {accepted}", accepted)
        return None
    return arr


def _numeric_array(value: Any) -> np.ndarray | None:
    """value as a float64 array, or None if it holds anything but numbers (bools and strings included)."""
    if isinstance(value, np.ndarray):
        return value.astype(float) if value.dtype.kind in "iuf" else None
    if _is_number(value):
        return np.array(float(value))
    try:
        arr = np.array(value, dtype=object)
    except ValueError:
        return None
    if not all(_is_number(x) for x in arr.ravel()):
        return None  # strings, bools, or ragged rows (whose elements are lists)
    return arr.astype(float)


def _cloud_values_ok(problems: _Problems, cloud: _Cloud) -> _Cloud | None:
    """Finite values and diameters > 0, checked in bulk."""
    ok = _report_rows(problems, ~np.isfinite(cloud.positions).all(axis=1), cloud, "position",
                      cloud.positions, "not finite", "[x, y, z] of finite numbers [m]")
    ok &= _report_rows(problems, ~np.isfinite(cloud.velocities).all(axis=1), cloud, "velocity",
                       cloud.velocities, "not finite", "[ux, uy, uz] of finite numbers [m/s]")
    ok &= _report_rows(problems, ~(np.isfinite(cloud.diameters) & (cloud.diameters > 0)), cloud, "diameter",
                       cloud.diameters, "must be > 0", "a number > 0 [m]")
    return cloud if ok else None


def _report_rows(problems: _Problems, bad: np.ndarray, cloud: _Cloud, key: str, values: np.ndarray,
                 problem: str | Callable[[int], str], accepted: str | Callable[[int], str]) -> bool:
    """One problem per bad row (the first MAX_LISTED, then a count); True if no row is bad."""
    rows = np.flatnonzero(bad)
    for i in rows[:MAX_LISTED]:
        i = int(i)
        problems.add(cloud.path(i, key), values[i].tolist(),
                     problem(i) if callable(problem) else problem,
                     accepted(i) if callable(accepted) else accepted)
    if len(rows) > MAX_LISTED:
        problems.note(f"{cloud.path(int(rows[MAX_LISTED]), key)} ... and {len(rows) - MAX_LISTED} more particles: {problem if isinstance(problem, str) else 'same problem'}")
    return len(rows) == 0


def _cloud_placement_ok(problems: _Problems, cloud: _Cloud, geometry: Geometry) -> bool:
    """Centres strictly inside, surfaces clear of every wall (h > 0, physics.md, Wall collisions), no two particles overlapping (physics.md, Particle collisions)."""
    if len(cloud.diameters) == 0:
        return True
    ok = _inside_ok(problems, cloud, geometry)
    for patch in geometry.walls():
        ok &= _wall_clear_ok(problems, cloud, geometry, patch)
    return ok and _no_overlap_ok(problems, cloud)


def _inside_ok(problems: _Problems, cloud: _Cloud, geometry: Geometry) -> bool:
    lo, hi = geometry.lower, geometry.upper
    bad = ~((cloud.positions > lo) & (cloud.positions < hi)).all(axis=1)
    box = f"strictly inside the domain ({_point(lo)} .. {_point(hi)}) [m]"
    return _report_rows(problems, np.asarray(bad), cloud, "position", cloud.positions, "outside the domain", box)


def _wall_clear_ok(problems: _Problems, cloud: _Cloud, geometry: Geometry, patch: Patch) -> bool:
    """The surface must not touch or cross the wall: centre-to-wall distance > radius (h > 0)."""
    ax = patch.axis
    plane = geometry.upper[ax] if patch.is_max else geometry.lower[ax]
    dist = (plane - cloud.positions[:, ax]) if patch.is_max else (cloud.positions[:, ax] - plane)
    radius = cloud.diameters / 2
    inside = (cloud.positions > geometry.lower).all(axis=1) & (cloud.positions < geometry.upper).all(axis=1)
    bad = inside & ~(dist > radius)
    c = "xyz"[ax]

    def problem(i: int) -> str:
        return (f"the surface touches or crosses wall '{patch.name}' ({c} = {_g(plane)}): "
                f"centre {_g(dist[i])} m from it, radius {_g(radius[i])} m")

    def accepted(i: int) -> str:
        side = f"{c} < {_g(plane - radius[i])}" if patch.is_max else f"{c} > {_g(plane + radius[i])}"
        return f"centre more than one radius from every wall ({side})"

    return _report_rows(problems, bad, cloud, "position", cloud.positions, problem, accepted)


def _no_overlap_ok(problems: _Problems, cloud: _Cloud) -> bool:
    """Pairs closer than the sum of their radii, found with a k-d tree (fast for 1e5 particles)."""
    if len(cloud.diameters) < 2:
        return True
    radius = cloud.diameters / 2
    tree = cKDTree(cloud.positions)
    pairs = tree.query_pairs(r=2 * float(radius.max()), output_type="ndarray")
    if len(pairs) == 0:
        return True
    i, j = pairs[:, 0], pairs[:, 1]
    dist = np.linalg.norm(cloud.positions[i] - cloud.positions[j], axis=1)
    overlap = dist < radius[i] + radius[j]
    bad = np.flatnonzero(overlap)
    for k in bad[:MAX_LISTED]:
        a, b = sorted((int(i[k]), int(j[k])))
        problems.add(cloud.path(a, "position"), cloud.positions[a].tolist(),
                     f"overlaps {cloud.path(b, 'position')} = {show(cloud.positions[b].tolist())}: centre distance "
                     f"{_g(dist[k])} m < sum of radii {_g(radius[a] + radius[b])} m",
                     "centres at least (d_i + d_j)/2 apart")
    if len(bad) > MAX_LISTED:
        problems.note(f"{cloud.path(0, 'position').split('[')[0]}: ... and {len(bad) - MAX_LISTED} more overlapping pairs")
    return len(bad) == 0


# --------------------------------------------------------------------------
# Injection (physics.md, Injection)
# --------------------------------------------------------------------------

INJECTION_KEYS = ("model", "start", "end", "box_min", "box_max", "count_mean", "count_variance", "rate",
                  "velocity_mean", "velocity_variance", "diameter_mean", "diameter_variance", "flux_weighted",
                  "supply_layer")
SUPPLY_LAYER_ACCEPTED = ('"auto" (sized for a deposition leak of 1e-4), or a thickness > 0 [m] below half the gap, '
                         'with model = "poisson", flux_weighted = true, in a channel')


def _injection(sec: _Section | None, geometry: Geometry | None) -> Injection | None | bool:
    """None if absent or model = "none"; False on a problem."""
    if sec is None or not sec.data:
        return None
    model = sec.choice("model", INJECTION_MODELS)
    if model == "none":
        return None
    poisson = model == "poisson"
    values: dict[str, Any] = {
        "model": model,
        "start": sec.number("start", 0.0, NON_NEGATIVE, "s"),
        "end": sec.number("end", bound=POSITIVE, unit="s"),
        "box_min": sec.vector("box_min", unit="m"),
        "box_max": sec.vector("box_max", unit="m"),
        "count_mean": sec.number("count_mean", REQUIRED if model == "perStep" else 0.0, NON_NEGATIVE,
                                 "particles per step"),
        "count_variance": sec.number("count_variance", 0.0, NON_NEGATIVE),
        "rate": sec.number("rate", REQUIRED if poisson else 0.0, POSITIVE if poisson else NON_NEGATIVE, "particles/s"),
        "velocity_mean": sec.vector("velocity_mean", (0.0, 0.0, 0.0), unit="m/s"),
        "velocity_variance": sec.number("velocity_variance", 0.0, NON_NEGATIVE, "m^2/s^2"),
        "diameter_mean": sec.number("diameter_mean", bound=POSITIVE, unit="m"),
        "diameter_variance": sec.number("diameter_variance", 0.0, NON_NEGATIVE, "m^2"),
        "flux_weighted": sec.boolean("flux_weighted", False),
    }
    if any(v is None for v in values.values()):
        return False
    inj = Injection(**values)  # type: ignore[arg-type]
    return inj if _injection_box_ok(sec, inj, geometry) else False


def _injection_box_ok(sec: _Section, inj: Injection, geometry: Geometry | None) -> bool:
    ok = True
    if not inj.end > inj.start:
        sec.problems.add(sec.key("end"), inj.end, f"must be later than start = {_g(inj.start)}", f"a number > {_g(inj.start)} [s]")
        ok = False
    lo, hi = np.array(inj.box_min), np.array(inj.box_max)
    if not (lo <= hi).all():
        sec.problems.add(sec.key("box_max"), list(inj.box_max), f"below box_min = {show(list(inj.box_min))} in some component",
                         "box_max >= box_min in every component")
        return False
    if geometry is None:
        return ok
    allowed_lo, allowed_hi = _clear_region(geometry, inj.diameter_mean / 2)
    for name, corner in (("box_min", lo), ("box_max", hi)):
        if not ((corner >= allowed_lo) & (corner <= allowed_hi)).all():
            sec.problems.add(sec.key(name), corner.tolist(),
                             "the injection box leaves the domain or comes within diameter_mean/2 of a wall",
                             f"a point in {_point(allowed_lo)} .. {_point(allowed_hi)} [m]")
            ok = False
    return ok


def _clear_region(geometry: Geometry, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """The domain shrunk by `radius` on wall faces (where a particle of that radius still clears the wall)."""
    lo, hi = geometry.lower.copy(), geometry.upper.copy()
    for patch in geometry.walls():
        if patch.is_max:
            hi[patch.axis] -= radius
        else:
            lo[patch.axis] += radius
    return lo, hi


def _supply_layer(problems: _Problems, top: _Section, injection: Injection | None | bool,
                  geometry: Geometry | None, fluid: Fluid | None, colloidal: Colloidal | None) -> Injection | None | bool:
    """injection.supply_layer: the layer's thickness, its share of the inflow and its leak (pycolloid.supply)."""
    data = top.data.get("injection")
    if not isinstance(injection, Injection) or not isinstance(data, Mapping) or "supply_layer" not in data:
        return injection
    key, value = "injection.supply_layer", data["supply_layer"]
    auto = value == "auto"
    needs = []
    if not (auto or (_is_number(value) and math.isfinite(value) and value > 0)):
        needs.append("must be \"auto\" or a thickness > 0")
    if injection.model != "poisson":
        needs.append(f'needs model = "poisson" (not "{injection.model}")')
    if not injection.flux_weighted:
        needs.append("needs flux_weighted = true (the inflow of a uniform concentration)")
    if geometry is not None and geometry.kind != "channel":
        needs.append(f'needs geometry.kind = "channel" (not "{geometry.kind}")')
    if geometry is not None and _is_number(value) and value >= geometry.lengths[1] / 2:
        needs.append(f"not below half the gap ({_g(geometry.lengths[1] / 2)} m)")
    if needs:
        problems.add(key, value, "; ".join(needs), SUPPLY_LAYER_ACCEPTED)
        return False
    if geometry is None or fluid is None or colloidal is None or fluid.inlet_velocity is None:
        return injection
    layer = supply_layer(gap=geometry.lengths[1], length=float(geometry.upper[0] - injection.box_min[0]),
                         mean_velocity=float(np.linalg.norm(fluid.inlet_velocity)), diameter=injection.diameter_mean,
                         nu=fluid.nu, rho=fluid.rho, T=colloidal.T,
                         box_y=(injection.box_min[1] - geometry.lower[1], injection.box_max[1] - geometry.lower[1]),
                         thickness=None if auto else float(value))
    if layer.leak > 1e-3:
        problems.add(key, value, f"the deposition from beyond the layer would be {layer.leak:.3g} (> 0.1 %): "
                     f"delta(L) = {_g(layer.delta_end)} m", f'"auto", or a thickness >= {_g(layer_factor(1e-3) * layer.delta_end)} m')
        return False
    return replace(injection, supply_layer=layer.thickness, supply_fraction=layer.fraction, supply_leak=layer.leak)


def _check_injection_time(problems: _Problems, injection: Injection | None | bool, run: Run | None) -> None:
    if isinstance(injection, Injection) and run is not None and injection.start >= run.end_time:
        problems.add("injection.start", injection.start, f"not before run.end_time = {_g(run.end_time)}: nothing would be injected",
                     f"a number < {_g(run.end_time)} [s]")
