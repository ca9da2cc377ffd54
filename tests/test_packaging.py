"""pycolloid as a user installs it: `python -m build` makes the sdist and, from it, the wheel;
the wheel goes into a fresh virtual environment, and `pycolloid build`, `new --example
default` and `run` work from there, with no checkout on the path.

The fresh environment sees this interpreter's site-packages (a .pth line) for the
dependencies only, so nothing is downloaded but the build backend; the solver build
reuses this session's cache (PYCOLLOID_CACHE): the wheel's copy of the sources hashes
the same as the checkout's, so `pycolloid build` is up to date at once.
"""

from __future__ import annotations

import os
import re
import site
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from pathlib import Path

import pytest

from pycolloid.foamenv import cache_dir

pytestmark = [pytest.mark.solver, pytest.mark.slow]

ROOT = Path(__file__).resolve().parent.parent


def _sources_in_checkout() -> set[str]:
    return {str(p.relative_to(ROOT)) for p in (ROOT / "colloidalFoam_src").rglob("*")
            if p.is_file() and "lnInclude" not in p.parts and not any(x.startswith("linux64") for x in p.parts)}


@pytest.fixture(scope="module")
def dist(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """(sdist, wheel) built by `python -m build` from the checkout."""
    out = tmp_path_factory.mktemp("dist")
    proc = subprocess.run([sys.executable, "-m", "build", "--outdir", str(out), str(ROOT)],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    (sdist,), (wheel,) = list(out.glob("*.tar.gz")), list(out.glob("*.whl"))
    return sdist, wheel


def test_the_wheel_carries_the_sources_scenes_and_py_typed(dist: tuple[Path, Path]) -> None:
    sdist, wheel = dist
    names = set(zipfile.ZipFile(wheel).namelist())
    expected = {f"pycolloid/_data/{rel}" for rel in _sources_in_checkout()}
    assert expected <= names, sorted(expected - names)[:10]
    scenes = {f"pycolloid/_data/cases/{p.parent.name}/scene.toml" for p in (ROOT / "cases").glob("*/scene.toml")}
    assert len(scenes) > 40 and scenes <= names
    assert "pycolloid/py.typed" in names and "pycolloid/casegen/templates/controlDict.j2" in names
    assert not [n for n in names if "lnInclude" in n or n.endswith(".o") or "__pycache__" in n]
    mode = zipfile.ZipFile(wheel).getinfo("pycolloid/_data/colloidalFoam_src/Allwmake").external_attr >> 16
    assert mode & 0o111, oct(mode)  # Allwmake stays executable
    with tarfile.open(sdist) as tar:
        top = {Path(m).parts[1] for m in tar.getnames() if len(Path(m).parts) > 1}
    assert {"colloidalFoam_src", "cases", "studies", "pycolloid", "setup.py", "pyproject.toml"} <= top


def _fresh_venv(where: Path) -> Path:
    subprocess.run([sys.executable, "-m", "venv", str(where)], check=True, capture_output=True)
    python = where / "bin" / "python"
    purelib = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             capture_output=True, text=True, check=True).stdout.strip()
    # The dependencies (numpy, click, ...) from this interpreter, after the venv's own site-packages
    ours = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"], *site.getsitepackages()}
    Path(purelib, "pycolloid-test-deps.pth").write_text("\n".join(sorted(ours)) + "\n")
    return python


def test_an_installed_wheel_builds_writes_and_runs(dist: tuple[Path, Path], solver: Path, tmp_path: Path) -> None:
    _, wheel = dist
    python = _fresh_venv(tmp_path / "venv")
    bin_dir = python.parent
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env.update(PYCOLLOID_CACHE=str(cache_dir()), PATH=f"{bin_dir}{os.pathsep}{env.get('PATH', '')}")

    def run(*args: str) -> subprocess.CompletedProcess[str]:
        proc = subprocess.run(list(args), cwd=tmp_path, env=env, capture_output=True, text=True, check=False,
                              stdin=subprocess.DEVNULL)
        assert proc.returncode == 0, f"{args}:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
        return proc

    run(str(python), "-m", "pip", "install", "--quiet", "--no-deps", "--disable-pip-version-check", str(wheel))
    where = run(str(python), "-c", "import pycolloid, pycolloid.build as b; print(pycolloid.__file__); "
                                   "print(b.SOURCE_DIR)").stdout.split()
    venv = str(tmp_path / "venv")
    assert where[0].startswith(venv) and where[1].startswith(venv), where  # the wheel's, not the checkout's
    assert where[1].endswith("pycolloid/_data/colloidalFoam_src")

    built = run(str(bin_dir / "pycolloid"), "build")
    assert "up to date" in built.stdout, built.stdout  # same sources, same hash as the checkout's build
    doctor = run(str(bin_dir / "pycolloid"), "doctor")
    assert re.search(r"solver: .*\(current\)", doctor.stdout), doctor.stdout
    listed = run(str(bin_dir / "pycolloid"), "examples").stdout
    assert re.search(r"^default\s", listed, re.MULTILINE) and re.search(r"^deposition\s", listed, re.MULTILINE)

    run(str(bin_dir / "pycolloid"), "new", "--example", "default", "case")
    control = tmp_path / "case" / "system" / "controlDict"
    control.write_text(re.sub(r"(?m)^endTime\s+[^;]+;", "endTime 0.1;", control.read_text()))  # 200 steps
    ran = run(str(bin_dir / "pycolloid"), "run", "case")
    counts = dict(re.findall(r"(particles|injected|adsorbed) (\d+)", ran.stdout))
    assert "finished" in ran.stdout and int(counts["injected"]) > 50, ran.stdout
    assert int(counts["particles"]) >= int(counts["injected"]) - 10
