"""Packaging hook: the solver's sources and the shipped scenes travel inside the package.

The repository keeps ``colloidalFoam_src/``, ``cases/`` and ``studies/`` at its
top level; build_py copies them into ``pycolloid/_data/`` of the wheel (the sdist
carries the top-level folders, MANIFEST.in).  pycolloid.resources finds them
in either place.  Everything else is in pyproject.toml.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
SHIPPED = ("colloidalFoam_src", "cases", "studies")


def _skip(rel: Path) -> bool:
    """Build products and caches never travel (wmake's lnInclude, linux64* objects)."""
    return any(p in ("lnInclude", "__pycache__") or p.startswith("linux64") for p in rel.parts) or rel.suffix in (
        ".o", ".pyc")


class BuildPyWithData(build_py):
    """build_py, then copy the shipped top-level folders into pycolloid/_data/ (modes kept: Allwmake runs)."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return  # an editable install reads the checkout itself
        for name in SHIPPED:
            source = HERE / name
            if not source.is_dir():
                continue
            for path in sorted(source.rglob("*")):
                rel = path.relative_to(source)
                if path.is_dir() or _skip(rel):
                    continue
                target = Path(self.build_lib) / "pycolloid" / "_data" / name / rel
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(path, target)


setup(cmdclass={"build_py": BuildPyWithData})
