"""The solver's models and the keys they read: one registry, the Python side's single source.

Per family (``vanDerWaals``, ``doubleLayer``, ``hydrophobic``, ``wallHydrodynamics``)
it holds each model's name as the solver's run-time selection table spells
it, the keys the model reads, and whether it has a sphere-sphere form; per
particleProperties sub-dictionary the keys read whatever the model.  Each
key has its OpenFOAM name, its scene name (None: not in scenes), unit,
default (None: required) and bound.

Generated from it: the scene's model lists, defaults and bounds of these
keys (pycolloid.scene), the `colloidal` block of particleProperties
(pycolloid.casegen and pycolloid.forcetable), the model lists of the NumPy
twins (pycolloid.physics) and the key tables of docs/particleProperties.md.
tests/test_models.py holds it against the compiled solver.

This module imports nothing of pycolloid: everything else may import it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

__all__ = [
    "ADSORPTION",
    "SPLITTING",
    "BLOCKS",
    "BROWNIAN",
    "WALL_HYDRODYNAMICS_BLOCK",
    "COLLISION",
    "COLLISION_BLOCK",
    "COLLOIDAL",
    "DOUBLE_LAYER",
    "FAMILIES",
    "HYDROPHOBIC",
    "VAN_DER_WAALS",
    "WALL_HYDRODYNAMICS",
    "Block",
    "Bound",
    "Family",
    "Key",
    "Model",
    "check_dispatch",
    "block_entries",
    "colloidal_block",
    "comment",
    "default",
    "docs_section",
    "key_table",
    "scene_key",
    "scene_table",
    "write_docs",
]

Value = float | int | bool | str
Kind = Literal["float", "int", "bool", "word"]
#: When the case writer writes a scene key: always, only when the scene gives it, or only when it differs
#: from the solver's default (the solver then reads the same value either way).
Write = Literal["always", "given", "changed"]


@dataclass(frozen=True)
class Bound:
    """A numeric range, e.g. Bound(gt=0) means "> 0"."""

    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None

    def ok(self, x: float) -> bool:
        return not (
            (self.gt is not None and not x > self.gt)
            or (self.ge is not None and not x >= self.ge)
            or (self.lt is not None and not x < self.lt)
            or (self.le is not None and not x <= self.le)
        )

    def text(self) -> str:
        parts = [f"{op} {v:.6g}" for op, v in
                 ((">", self.gt), (">=", self.ge), ("<", self.lt), ("<=", self.le)) if v is not None]
        return " and ".join(parts)


POSITIVE = Bound(gt=0)
NON_NEGATIVE = Bound(ge=0)
ANY = Bound()
ZETA = Bound(gt=-1.0, lt=1.0)  # volts: |zeta| >= 1 V is surely mV given as V

#: OpenFOAM's GREAT (doubleScalar.H): "no limit".
GREAT = 1e15


@dataclass(frozen=True)
class Key:
    """One entry of a particleProperties sub-dictionary, as the solver reads it."""

    foam: str  #: the OpenFOAM keyword
    scene: str | None  #: the scene's key (in Key.section), None: not set from scenes
    unit: str
    default: Value | None  #: the solver's default; None: required
    doc: str
    kind: Kind = "float"
    bound: Bound = ANY
    section: str = "colloidal"  #: the scene's table holding Key.scene
    write: Write = "always"
    choices: tuple[str, ...] = ()  #: for a word

    @property
    def required(self) -> bool:
        return self.default is None

    def accepted(self) -> str:
        """The accepted values, for docs."""
        if self.kind == "bool":
            return "true | false"
        if self.kind == "word":
            return " | ".join(self.choices)
        text = self.bound.text() or "finite"
        return f"integer {text}" if self.kind == "int" else text


@dataclass(frozen=True)
class Model:
    """One model of a family: its run-time selection name and the keys it reads."""

    name: str
    keys: tuple[Key, ...] = ()
    sphere_sphere: bool = True  #: has a sphere-sphere form (physics.md, Sphere-sphere forces)
    doc: str = ""
    label: str = ""  #: for figures; the name when empty

    @property
    def title(self) -> str:
        return self.label or self.name


@dataclass(frozen=True)
class Family:
    """Models selected by one word: ``<keyword> <model>;`` in particleProperties' <dictionary>."""

    keyword: str  #: the OpenFOAM keyword selecting the model
    scene: str  #: the [physics] key
    dictionary: str  #: the particleProperties sub-dictionary
    models: tuple[Model, ...]
    doc: str
    default: str = "none"
    #: the case writer writes every model's keys (placeholders when off) and the keyword always;
    #: False: the keyword and the model's keys only when the model is not the default
    write_all: bool = False

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(m.name for m in self.models)

    @property
    def active(self) -> tuple[str, ...]:
        """The names of the models other than the default (none)."""
        return tuple(m.name for m in self.models if m.name != self.default)

    def model(self, name: str) -> Model:
        for m in self.models:
            if m.name == name:
                return m
        raise KeyError(f"{self.keyword} {name!r}: not one of {' | '.join(self.names)}")

    @property
    def keys(self) -> tuple[Key, ...]:
        """Every model's keys, each once, in the order of first use."""
        out: dict[str, Key] = {}
        for m in self.models:
            for k in m.keys:
                out.setdefault(k.foam, k)
        return tuple(out.values())


@dataclass(frozen=True)
class Block:
    """A particleProperties sub-dictionary: the families chosen in it and the keys read whatever the model."""

    name: str
    keys: tuple[Key, ...]
    families: tuple[Family, ...] = ()

    def key(self, foam: str) -> Key:
        for k in self.all_keys:
            if k.foam == foam:
                return k
        raise KeyError(f"{self.name} has no key {foam!r}")

    @property
    def all_keys(self) -> tuple[Key, ...]:
        return (*(k for f in self.families for k in f.keys), *self.keys)


# --- physics.md, Van der Waals -------------------------------------------------------------------

_HAMAKER = Key("hamaker", "hamaker", "J", None, "Hamaker constant A", bound=POSITIVE)
_WAVELENGTH = Key("wavelength", "wavelength", "m", 1e-7, "retardation wavelength lambda", bound=POSITIVE)
_VDW_KEYS = (_HAMAKER, _WAVELENGTH)

VAN_DER_WAALS = Family("vanDerWaals", "van_der_waals", "colloidal", (
    Model("none"),
    Model("Gregory", _VDW_KEYS, doc="Gregory 1981, Eq. 4.21"),
    Model("SchenkelKitchener", _VDW_KEYS, doc="Schenkel and Kitchener 1960, Eq. 4.25"),
    Model("Czarnecki", _VDW_KEYS, sphere_sphere=False, doc="Czarnecki 1979, Eq. 4.26; sphere-half-space only"),
), "Van der Waals force (physics.md, Van der Waals)", write_all=True)

# --- physics.md, Electric double layer -----------------------------------------------------------

_EDL_KEYS = (
    Key("concentration", "concentration", "mol/L", None, "electrolyte molarity", bound=POSITIVE),
    Key("valence", "valence", "", 1, "counter-ion valence z", kind="int", bound=Bound(ge=1)),
    Key("T", "T", "K", 298.15, "temperature", bound=POSITIVE),
    Key("epsilonR", "eps_r", "", 78.5, "relative permittivity (water)", bound=POSITIVE),
    Key("zetaParticle", "zeta_particle", "V", None, "particle zeta potential", bound=ZETA),
    Key("zetaWall", "zeta_wall", "V", None, "wall zeta potential", bound=ZETA),
)

DOUBLE_LAYER = Family("doubleLayer", "double_layer", "colloidal", (
    Model("none"),
    Model("constantCharge", _EDL_KEYS, doc="constant surface charge", label="const. charge"),
    Model("constantPotential", _EDL_KEYS, doc="constant surface potential", label="const. potential"),
    Model("LSA", _EDL_KEYS, doc="linear superposition approximation"),
), "electric double layer force (physics.md, Electric double layer)", write_all=True)

# --- physics.md, Hydrophobic force ---------------------------------------------------------------


def _strength(name: str, unit: str, doc: str) -> Key:
    return Key(name, f"hydrophobic_{name}", unit, None, doc)


def _decay(name: str) -> Key:
    return Key(name, f"hydrophobic_{name}", "m", None, "decay length", bound=POSITIVE)


HYDROPHOBIC = Family("hydrophobic", "hydrophobic", "colloidal", (
    Model("none"),
    Model("exponential", (_strength("C0", "N/m", "F/R = C0 exp(-h/D0); < 0 attracts"), _decay("D0"))),
    Model("powerLaw", (_strength("K", "J", "F/R = -K/(6 h^2); > 0 attracts"),)),
    Model("doubleExponential", (_strength("C1", "N/m", "F/R = C1 exp(-h/D1) + C2 exp(-h/D2)"), _decay("D1"),
                                _strength("C2", "N/m", "second strength"), _decay("D2"))),
), "hydrophobic force (physics.md, Hydrophobic force)")

# --- the `colloidal` dictionary: keys read whatever the models -----------------------------------

COLLOIDAL = Block("colloidal", (
    Key("cutoff", "cutoff", "particle diameters", 10.0, "force evaluated for 0 < h < cutoff*d", bound=POSITIVE),
    Key("forceLimit", "force_limit", "N", GREAT, "|F| clip (GREAT: none)", bound=POSITIVE, write="given"),
    Key("minSeparation", None, "m", 1e-10, "below it the force keeps its value at it (0 with forceLimit)",
        bound=NON_NEGATIVE),
    Key("particleParticle", "particle_particle", "", False, "the particles' forces on each other too "
        "(physics.md, Sphere-sphere forces)", kind="bool", section="physics", write="changed"),
    Key("subStepping", "sub_stepping", "", True, "near-wall sub-steps and the implicit colloidal force",
        kind="bool", section="physics", write="changed"),
    Key("subStepLength", None, "", 0.1, "normal displacement per sub-step <= this * min(h, decay length)",
        bound=POSITIVE),
    Key("subStepEnergy", None, "", 0.25, "a Brownian kick changes the energy by <= this * k_B T",
        bound=POSITIVE),
    Key("maxSubSteps", None, "", 1000, "sub-steps per particle and time step, at most", kind="int",
        bound=Bound(ge=1)),
    Key("subStepScale", "sub_step_scale", "", "decay", "the sub-step displacement bound's length",
        kind="word", section="physics", write="changed", choices=("decay", "force")),
), (VAN_DER_WAALS, DOUBLE_LAYER, HYDROPHOBIC))

# --- wall hydrodynamics, Brownian motion, adsorption ---------------------------------------------

WALL_HYDRODYNAMICS = Family("model", "wall_hydrodynamics", "wallHydrodynamics", (
    Model("none"),
    Model("Brenner", doc="Brenner 1961, Goldman-Cox-Brenner 1967"),
), "hindered drag and diffusion near the nearest wall")

WALL_HYDRODYNAMICS_BLOCK = Block("wallHydrodynamics", (
    Key("cutoff", "wall_hydrodynamics_cutoff", "h/a", 100.0, "corrections for h/a < cutoff", bound=POSITIVE,
        section="physics"),
    Key("minGap", None, "m", 1e-10, "the gap is taken >= minGap", bound=POSITIVE),
    Key("drift", None, "", True, "Brownian drift dD_perp/dz", kind="bool"),
), (WALL_HYDRODYNAMICS,))

BROWNIAN = Block("brownian", (
    Key("active", "brownian", "", False, "Brownian motion (physics.md, Brownian motion)", kind="bool",
        section="physics"),
    Key("T", "T", "K", COLLOIDAL.key("T").default, "temperature; default the colloidal T"),
    Key("bridge", "brownian_bridge", "", False, "Brownian-bridge capture test per sub-step", kind="bool",
        section="physics", write="changed"),
))

ADSORPTION = Block("adsorption", (
    Key("active", "adsorption", "", False, "particles stop and are counted at the wall", kind="bool",
        section="physics"),
    Key("H0", "H0", "", 0.002, "adsorbed once h/a <= H0 (physics.md, Adsorption and surface coverage)",
        bound=POSITIVE, section="physics"),
))

# --- physics.md, Importance splitting ------------------------------------------------------------

SPLITTING = Block("splitting", (
    Key("active", "splitting", "", False, "importance splitting near the walls (physics.md, Importance splitting)",
        kind="bool", section="physics"),
    Key("outer", "splitting_outer", "m", 5e-9, "gap h of the first level", bound=POSITIVE, section="physics"),
    Key("inner", "splitting_inner", "m", 2e-9, "gap h of the last level (<= outer)", bound=POSITIVE,
        section="physics"),
    Key("levels", "splitting_levels", "", 4, "levels, evenly spaced in h from outer to inner", kind="int",
        bound=Bound(ge=1), section="physics"),
    Key("factor", "splitting_factor", "", 4, "copies per level gained (roulette 1/factor per level lost)",
        kind="int", bound=Bound(ge=2), section="physics"),
))

# --- physics.md, Particle collisions --------------------------------------------------------------

COLLISION = Family("model", "collision", "collision", (
    Model("none"),
    Model("hardSphere", (Key("pairSearch", None, "", "cells", "collision partners: cells' neighbours or all pairs",
                             kind="word", choices=("cells", "bruteForce")),)),
), "particle-particle collisions (physics.md, Particle collisions)", write_all=True)

COLLISION_BLOCK = Block("collision", (), (COLLISION,))

FAMILIES: tuple[Family, ...] = (VAN_DER_WAALS, DOUBLE_LAYER, HYDROPHOBIC, WALL_HYDRODYNAMICS, COLLISION)
BLOCKS: tuple[Block, ...] = (COLLOIDAL, WALL_HYDRODYNAMICS_BLOCK, BROWNIAN, ADSORPTION, SPLITTING,
                             COLLISION_BLOCK)


def scene_key(section: str, name: str) -> Key:
    """The registry's key read from the scene's [section] name (KeyError if none)."""
    for block in BLOCKS:
        for k in block.all_keys:
            if k.section == section and k.scene == name:
                return k
    raise KeyError(f"no registry key for scene {section}.{name}")


def default(section: str, name: str) -> Any:
    """The solver's default of the scene key [section] name."""
    return scene_key(section, name).default


def check_dispatch(what: str, table: Mapping[str, Any], names: tuple[str, ...]) -> None:
    """Raise at import when a NumPy dispatch table and the registry's model names differ."""
    if set(table) != set(names):
        raise RuntimeError(f"{what}: the NumPy models {sorted(table)} differ from the registry's {sorted(names)}")


def _writes(k: Key, value: Any) -> bool:
    if k.scene is None or value is None:
        return False
    return k.write != "changed" or value != k.default


def colloidal_block(models: Mapping[str, str], values: Mapping[str, Any]) -> dict[str, Any]:
    """The `colloidal` dictionary: {OpenFOAM keyword: value} (block_entries of COLLOIDAL)."""
    return block_entries(COLLOIDAL, models, values)


def block_entries(which: Block, models: Mapping[str, str], values: Mapping[str, Any]) -> dict[str, Any]:
    """A particleProperties sub-dictionary as the case writer writes it: {OpenFOAM keyword: value}.

    models: each family's [physics] name -> model (e.g. ``van_der_waals``:
    ``Gregory``); values: scene key -> value for the keys of the scene's
    [colloidal] table (hydrophobic constants as ``hydrophobic_C0``, ...) and
    [physics] table.  Which keys are written: Family.write_all and Key.write.
    """
    block: dict[str, Any] = {}
    for family in which.families:
        name = models.get(family.scene, family.default)
        if not family.write_all and name == family.default:
            continue
        block[family.keyword] = name
        known = name in family.names  # else the solver refuses it, listing its models
        for k in family.keys if family.write_all else family.model(name).keys if known else ():
            if _writes(k, values.get(k.scene or "")):
                block[k.foam] = values[k.scene or ""]
    for k in which.keys:
        if _writes(k, values.get(k.scene or "")):
            block[k.foam] = values[k.scene or ""]
    return block


def comment(block: Block, foam: str) -> str:
    """The comment written after a key: its doc and unit."""
    try:
        k = block.key(foam)
    except KeyError:
        return next(f.doc for f in block.families if f.keyword == foam)
    return k.doc + (f" [{k.unit}]" if k.unit else "")


# --- docs ----------------------------------------------------------------------------------------

def _markers(table: str) -> tuple[str, str]:
    return (f"<!-- generated by pycolloid.models.{table}: begin -->",
            f"<!-- generated by pycolloid.models.{table}: end -->")


#: docs file -> the function generating its table between its markers
DOCS = {"docs/particleProperties.md": "key_table", "docs/scenes.md": "scene_table"}


def docs_section(text: str, table: str = "key_table") -> str:
    """text with the part between the markers of `table` replaced by that table."""
    begin, end = _markers(table)
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    return f"{head}{begin}\n{globals()[table]()}\n{end}{tail}"


def write_docs() -> None:
    """Regenerate the tables of docs/ (run from the repository root)."""
    for path, table in DOCS.items():
        with open(path, encoding="utf-8") as f:
            text = f.read()
        with open(path, "w", encoding="utf-8") as f:
            f.write(docs_section(text, table))


def _cell(value: Value | None) -> str:
    if value is None:
        return "required"
    if isinstance(value, bool):
        return "`true`" if value else "`false`"
    return f"`{value:g}`" if isinstance(value, float) else f"`{value}`"


def key_table() -> str:
    """The Markdown tables of docs/particleProperties.md, "Models and keys" (held equal by a test)."""
    lines = ["| dictionary | keyword | models | scene key | unit | default | accepted |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for block in BLOCKS:
        for family in block.families:
            names = " \\| ".join(family.names)
            lines.append(f"| {block.name} | `{family.keyword}` | {names} | physics.{family.scene} | | "
                         f"`{family.default}` | {family.doc} |")
            for k in family.keys:
                users = [m.name for m in family.models if k in m.keys]
                lines.append(_key_row(block.name, k, ", ".join(users)))
        for k in block.keys:
            lines.append(_key_row(block.name, k, "all"))
    sphere = [f"{f.keyword} {m.name}" for f in FAMILIES for m in f.models if not m.sphere_sphere]
    lines += ["", "Without a sphere-sphere form (refused with particleParticle true): " + ", ".join(sphere) + "."]
    return "\n".join(lines)


def scene_table() -> str:
    """The Markdown table of docs/scenes.md, "Model keys": the scene keys the registry holds."""
    lines = ["| scene key | default | accepted | unit | particleProperties |", "| --- | --- | --- | --- | --- |"]
    seen: set[tuple[str, str]] = set()
    for block in BLOCKS:
        for family in block.families:
            names = " \\| ".join(f'"{n}"' for n in family.names)
            lines.append(f'| physics.{family.scene} | `"{family.default}"` | {names} | | '
                         f"{block.name}.{family.keyword} |")
        for k in block.all_keys:
            if k.scene is None or (k.section, k.scene) in seen:
                continue
            seen.add((k.section, k.scene))
            given = "not given: the solver's (no limit)" if k.write == "given" else _cell(k.default)
            accepted = k.accepted().replace("|", "\\|")
            lines.append(f"| {k.section}.{k.scene} | {given} | {accepted} | {k.unit} | {block.name}.{k.foam} |")
    return "\n".join(lines)


def _key_row(block: str, k: Key, users: str) -> str:
    scene = f"{k.section}.{k.scene}" if k.scene else ""
    accepted = k.accepted().replace("|", "\\|")
    return f"| {block} | `{k.foam}` | {users} | {scene} | {k.unit} | {_cell(k.default)} | {accepted} |"
