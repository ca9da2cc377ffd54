"""Where the solver's C++ sources and the shipped scenes are.

In a checkout of the repository they sit beside the package
(``colloidalFoam_src/``, ``cases/``, ``studies/``); an installed wheel or
sdist carries copies of them in ``pycolloid/_data/`` (setup.py's build_py
copies them there).  The checkout wins when both exist, so an editable
install builds the sources being edited.
"""

from __future__ import annotations

from pathlib import Path

from pycolloid.errors import PycolloidError

PACKAGE_DIR = Path(__file__).resolve().parent
#: The repository's top level when the package runs from a checkout.
CHECKOUT_DIR = PACKAGE_DIR.parent
#: The copies an installed package carries.
INSTALLED_DATA_DIR = PACKAGE_DIR / "_data"

#: Top-level folders that travel inside the package, and a file each must hold.
SHIPPED = {"colloidalFoam_src": "Allwmake", "cases": "default/scene.toml", "studies": ""}


def data_dir(name: str) -> Path:
    """The checkout's folder ``name`` when it is complete, else the installed copy."""
    marker = SHIPPED[name]
    for base in (CHECKOUT_DIR, INSTALLED_DATA_DIR):
        folder = base / name
        if folder.is_dir() and (not marker or (folder / marker).is_file()):
            return folder
    return INSTALLED_DATA_DIR / name


def source_dir() -> Path:
    """The colloidalFoam sources (``Allwmake``, ``colloidParticle/``, ``colloidalFoam/``, ...)."""
    return data_dir("colloidalFoam_src")


def cases_dir() -> Path:
    """The shipped scenes: ``<name>/scene.toml``."""
    return data_dir("cases")


def studies_dir() -> Path:
    """The shipped study definitions (``*.toml``)."""
    return data_dir("studies")


def examples() -> dict[str, Path]:
    """Every shipped scene by name (its folder's name), sorted."""
    folder = cases_dir()
    found = sorted(folder.glob("*/scene.toml")) if folder.is_dir() else []
    return {path.parent.name: path for path in found}


def example_scene(name: str) -> Path:
    """The scene.toml of the shipped scene ``name``; a clear error for an unknown name."""
    scenes = examples()
    if name not in scenes:
        raise PycolloidError(
            f"--example {name!r}: no such shipped scene in {cases_dir()}; accepted: {', '.join(scenes) or '(none)'}"
        )
    return scenes[name]


def example_description(path: Path) -> str:
    """The ``description`` of a shipped scene (its first line), or '' when it has none."""
    import tomllib

    try:
        text = tomllib.loads(path.read_text(encoding="utf-8")).get("description", "")
    except (OSError, tomllib.TOMLDecodeError):
        return ""
    return str(text).splitlines()[0] if text else ""
