"""Provision OpenFOAM and compile colloidalFoam (``pycolloid build``).

Steps (shared/OPENFOAM-NOTES.md has the checked recipe):

1. Debian's ``openfoam`` package (v1912) gives binaries and libraries, but no
   headers and no wmake.  It is installed with apt-get when missing.
2. Debian's *source* package of exactly the installed version gives the
   headers and wmake.  Only ``src/``, ``wmake/``, ``etc/`` and ``bin/`` are
   extracted, into the cache (:func:`pycolloid.foamenv.cache_dir`).
3. wmake's helper tools and the ``lnInclude`` folders are built there once.
4. ``colloidalFoam_src`` is mirrored into the cache's build folder and
   compiled with wmake against Debian's libraries (label size 32, double
   precision, Gcc, Opt: Debian's ABI).  A content hash skips the whole step
   when nothing changed; wmake's own dependencies rebuild only what changed.
"""

from __future__ import annotations

import fcntl
import filecmp
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from pycolloid.errors import BuildError
from pycolloid.foamenv import build_dir, cache_dir, solver_path
from pycolloid.resources import source_dir

#: The source of the C++ library and solver: the checkout's colloidalFoam_src/ beside the
#: package, else the copy an installed wheel carries (pycolloid/_data/colloidalFoam_src).
SOURCE_DIR = source_dir()

#: Debian built its OpenFOAM libraries with these options; match them or the ABI breaks.
WM_SETTINGS = ["WM_MPLIB=SYSTEMOPENMPI", "WM_LABEL_SIZE=32", "WM_PRECISION_OPTION=DP", "WM_COMPILE_OPTION=Opt"]

#: Parts of the source tarball the build needs.
TREE_PARTS = ["src", "wmake", "etc", "bin", "META-INFO"]

#: Libraries whose lnInclude folders our code includes (directly or indirectly).
LNINCLUDE_LIBS = [
    "OpenFOAM",
    "OSspecific/POSIX",
    "finiteVolume",
    "meshTools",
    "lagrangian/basic",
    "lagrangian/solidParticle",
    "lagrangian/intermediate",
    "lagrangian/distributionModels",
]

Say = Callable[[str], None]


def _print(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


# --------------------------------------------------------------------------- #
# 1. Debian's openfoam package


def installed_openfoam() -> tuple[str, str] | None:
    """(binary version, source version) of the installed openfoam package, or None."""
    proc = subprocess.run(
        ["dpkg-query", "-W", "-f=${db:Status-Status} ${Version} ${source:Version}", "openfoam"],
        capture_output=True,
        text=True,
        check=False,
    )
    fields = proc.stdout.split()
    if proc.returncode != 0 or len(fields) != 3 or fields[0] != "installed":
        return None
    return fields[1], fields[2]


def _can_use_apt() -> bool:
    return shutil.which("apt-get") is not None and os.geteuid() == 0


def _apt(args: list[str], say: Say) -> None:
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    proc = subprocess.run(["apt-get", *args], env=env, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        raise BuildError(f"apt-get {' '.join(args)} failed:\n{proc.stderr.strip()[-2000:]}")


def ensure_openfoam(say: Say = _print) -> tuple[str, str]:
    """Install Debian's openfoam package when missing; return its versions."""
    versions = installed_openfoam()
    if versions is not None:
        return versions
    if not _can_use_apt():
        raise BuildError(
            "OpenFOAM is not installed and pycolloid cannot install it "
            "(needs root and apt-get). Run:\n"
            "    sudo apt-get update\n"
            "    sudo apt-get install -y openfoam dpkg-dev\n"
            "then run `pycolloid build` again."
        )
    say("Installing Debian's openfoam package (apt-get) ...")
    _apt(["update", "-qq"], say)
    _apt(["install", "-y", "-qq", "openfoam", "dpkg-dev"], say)
    versions = installed_openfoam()
    if versions is None:
        raise BuildError("apt-get reported success but the openfoam package is not installed")
    return versions


# --------------------------------------------------------------------------- #
# 2. The header tree from Debian's source package


def _debian_codename() -> str:
    for line in Path("/etc/os-release").read_text().splitlines():
        if line.startswith("VERSION_CODENAME="):
            return line.split("=", 1)[1].strip().strip('"')
    raise BuildError("cannot tell the Debian suite: no VERSION_CODENAME in /etc/os-release")


def _deb_src_entry(codename: str) -> str:
    """A deb-src stanza mirroring the machine's Debian entry (same URIs, Signed-By)."""
    uris, signed_by = "http://deb.debian.org/debian", "/usr/share/keyrings/debian-archive-keyring.gpg"
    sources = Path("/etc/apt/sources.list.d/debian.sources")
    if sources.exists():
        for stanza in sources.read_text().split("\n\n"):
            fields = dict(
                line.split(":", 1) for line in stanza.splitlines() if ":" in line and not line.startswith("#")
            )
            if "security" not in fields.get("URIs", "") and "URIs" in fields:
                uris = fields["URIs"].strip()
                signed_by = fields.get("Signed-By", signed_by).strip()
                break
    return f"Types: deb-src\nURIs: {uris}\nSuites: {codename}\nComponents: main\nSigned-By: {signed_by}\n"


def _has_deb_src() -> bool:
    paths = [Path("/etc/apt/sources.list"), *Path("/etc/apt/sources.list.d").glob("*")]
    for path in paths:
        if path.is_file() and path.suffix in ("", ".list", ".sources"):
            text = path.read_text(errors="replace")
            if "deb-src" in text:
                return True
    return False


def _download_source(source_version: str, dest: Path, say: Say) -> Path:
    """Fetch openfoam_<upstream>.orig.tar.bz2 of the installed version into dest."""
    upstream = source_version.split(":")[-1].rsplit("-", 1)[0]
    tarball = dest / f"openfoam_{upstream}.orig.tar.bz2"
    if tarball.exists():
        return tarball
    if not _can_use_apt():
        raise BuildError(
            "The OpenFOAM headers come from Debian's source package, which needs apt-get as root. Run:\n"
            f"    (add a deb-src entry for suite {_debian_codename()} to /etc/apt/sources.list.d/)\n"
            "    sudo apt-get update\n"
            f"    cd {dest} && apt-get source --download-only openfoam={source_version}\n"
            "then run `pycolloid build` again."
        )
    if not _has_deb_src():
        say("Adding a deb-src entry for Debian's source packages ...")
        entry = _deb_src_entry(_debian_codename())
        Path("/etc/apt/sources.list.d/pycolloid-deb-src.sources").write_text(entry)
        _apt(["update", "-qq"], say)
    say(f"Downloading the OpenFOAM source package {source_version} ...")
    dest.mkdir(parents=True, exist_ok=True)
    proc = subprocess.run(
        ["apt-get", "source", "--download-only", f"openfoam={source_version}"],
        cwd=dest,
        capture_output=True,
        text=True,
        check=False,
    )
    if proc.returncode != 0 or not tarball.exists():
        # The deb-src list may be stale: update once and retry
        _apt(["update", "-qq"], say)
        proc = subprocess.run(
            ["apt-get", "source", "--download-only", f"openfoam={source_version}"],
            cwd=dest,
            capture_output=True,
            text=True,
            check=False,
        )
    if proc.returncode != 0 or not tarball.exists():
        raise BuildError(f"apt-get source openfoam={source_version} failed:\n{proc.stderr.strip()[-2000:]}")
    return tarball


def _extract_tree(tarball: Path, tree: Path, say: Say) -> None:
    """Extract the needed parts of the tarball into tree (atomically)."""
    say(f"Extracting {', '.join(TREE_PARTS)} of {tarball.name} ...")
    tmp = Path(tempfile.mkdtemp(prefix=".tree-", dir=tree.parent))
    try:
        patterns = [f"*/{part}/*" for part in TREE_PARTS]
        proc = subprocess.run(
            ["tar", "xjf", str(tarball), "-C", str(tmp), "--strip-components=1", "--wildcards", *patterns],
            capture_output=True,
            text=True,
            check=False,
        )
        if proc.returncode != 0:
            raise BuildError(f"extracting {tarball} failed:\n{proc.stderr.strip()[-2000:]}")
        if tree.exists():
            shutil.rmtree(tree)
        tmp.rename(tree)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)


def header_tree(source_version: str) -> Path:
    """Where the header tree of this OpenFOAM version lives in the cache."""
    return cache_dir() / "openfoam" / source_version.replace(":", "_")


def ensure_header_tree(source_version: str, say: Say = _print) -> Path:
    tree = header_tree(source_version)
    if (tree / ".complete").exists():
        return tree
    tree.parent.mkdir(parents=True, exist_ok=True)
    tarball = _download_source(source_version, cache_dir() / "downloads", say)
    _extract_tree(tarball, tree, say)
    (tree / ".complete").write_text(source_version + "\n")
    return tree


# --------------------------------------------------------------------------- #
# 3. wmake's environment, tools and lnInclude folders


def wmake_env(tree: Path) -> dict[str, str]:
    """The environment of OpenFOAM's etc/bashrc for the header tree, with our build folders."""
    script = f". {tree}/etc/bashrc {' '.join(WM_SETTINGS)} >/dev/null 2>&1; env -0"
    base = {k: os.environ[k] for k in ("HOME", "PATH", "USER", "LANG") if k in os.environ}
    proc = subprocess.run(["bash", "-c", script], env=base, capture_output=True, check=False)
    env = dict(item.split("=", 1) for item in proc.stdout.decode().split("\0") if "=" in item)
    if env.get("WM_PROJECT_DIR") != str(tree):
        raise BuildError(f"sourcing {tree}/etc/bashrc did not set up OpenFOAM's build environment")
    env["FOAM_USER_APPBIN"] = str(build_dir() / "bin")
    env["FOAM_USER_LIBBIN"] = str(build_dir() / "lib")
    env["WM_NCOMPPROCS"] = str(os.cpu_count() or 1)  # wmake compiles files in parallel
    return env


def _run_logged(args: list[str], cwd: Path, env: dict[str, str], log: Path, what: str) -> None:
    with log.open("a") as out:
        out.write(f"\n$ {' '.join(args)}  (in {cwd})\n")
        out.flush()
        proc = subprocess.run(args, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT, check=False)
    if proc.returncode != 0:
        raise BuildError(f"{what} failed (exit {proc.returncode}); errors:\n{_error_lines(log)}\nFull log: {log}")


def _error_lines(log: Path) -> str:
    lines = log.read_text(errors="replace").splitlines()
    errors = [line for line in lines if "error" in line.lower()]
    return "\n".join((errors or lines)[-25:])


def ensure_wmake_tools(tree: Path, env: dict[str, str], log: Path, say: Say = _print) -> None:
    marker = tree / ".wmake-tools"
    if not marker.exists():
        say("Building wmake's tools ...")
        _run_logged(["make"], tree / "wmake" / "src", env, log, "building wmake's tools")
        marker.write_text("ok\n")
    marker = tree / ".lnInclude"
    if not marker.exists():
        say("Making lnInclude folders ...")
        for lib in LNINCLUDE_LIBS:
            _run_logged(["wmakeLnInclude", "-u", str(tree / "src" / lib)], tree, env, log, f"wmakeLnInclude {lib}")
        marker.write_text("ok\n")


# --------------------------------------------------------------------------- #
# 4. Mirror and compile colloidalFoam_src


def _is_build_product(rel: Path) -> bool:
    return "lnInclude" in rel.parts or any(p.startswith("linux64") for p in rel.parts)


def mirror_sources(src: Path, dst: Path) -> list[Path]:
    """Make dst an exact copy of src's sources; only changed files are rewritten.

    Unchanged files keep their mtimes, so wmake rebuilds only what changed.
    Returns the relative paths that were written or removed.
    """
    changed: list[Path] = []
    wanted: set[Path] = set()
    for path in sorted(src.rglob("*")):
        rel = path.relative_to(src)
        if path.is_dir() or _is_build_product(rel) or "__pycache__" in rel.parts:
            continue
        wanted.add(rel)
        target = dst / rel
        if target.exists() and filecmp.cmp(path, target, shallow=False):
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(path, target)
        os.utime(target)  # newer than any object built from the old version
        changed.append(rel)
    if dst.exists():
        for path in sorted(dst.rglob("*"), reverse=True):
            rel = path.relative_to(dst)
            if path.is_file() and not _is_build_product(rel) and rel not in wanted:
                path.unlink()
                changed.append(rel)
    return changed


def source_hash(src: Path, extra: str) -> str:
    digest = hashlib.sha256(extra.encode())
    for path in sorted(src.rglob("*")):
        rel = path.relative_to(src)
        if path.is_file() and not _is_build_product(rel):
            digest.update(str(rel).encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


@dataclass
class BuildResult:
    solver: Path
    library: Path
    up_to_date: bool
    log: Path


def build(source: Path = SOURCE_DIR, say: Say = _print, force: bool = False) -> BuildResult:
    """Install what is missing and compile colloidalFoam; idempotent.

    Concurrent calls (several test sessions, a user's shell) are serialised by
    a lock file in the cache.
    """
    cache_dir().mkdir(parents=True, exist_ok=True)
    with open(cache_dir() / "build.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        return _build_locked(source, say, force)


def _build_locked(source: Path, say: Say, force: bool) -> BuildResult:
    if not (source / "Allwmake").exists():
        raise BuildError(f"no colloidalFoam sources at {source} (expected {source}/Allwmake)")
    _, source_version = ensure_openfoam(say)
    out = build_dir()
    library = out / "lib" / "libcolloidParticle.so"
    stamp = out / "build.stamp"
    digest = source_hash(source, source_version + " ".join(WM_SETTINGS))
    if not force and stamp.exists() and stamp.read_text() == digest and solver_path().exists() and library.exists():
        return BuildResult(solver_path(), library, True, out / "wmake.log")

    tree = ensure_header_tree(source_version, say)
    env = wmake_env(tree)
    out.mkdir(parents=True, exist_ok=True)
    log = out / "wmake.log"
    log.write_text(f"pycolloid build of {source} against {tree}\n")
    ensure_wmake_tools(tree, env, log, say)

    mirror = out / "src"
    changed = mirror_sources(source, mirror)
    (mirror / "Allwmake").chmod(0o755)  # an installed copy may have lost its executable bit
    say(f"Compiling colloidalFoam ({len(changed)} changed files; log: {log}) ...")
    stamp.unlink(missing_ok=True)
    _run_logged(["./Allwmake"], mirror, env, log, "compiling colloidalFoam")
    if not solver_path().exists() or not library.exists():
        raise BuildError(f"wmake finished but {solver_path()} or {library} is missing; see {log}")
    stamp.write_text(digest)
    return BuildResult(solver_path(), library, False, log)


def build_status(source: Path = SOURCE_DIR) -> dict[str, str]:
    """What `pycolloid doctor` shows: versions, paths and whether the build is current."""
    info: dict[str, str] = {}
    versions = installed_openfoam()
    info["OpenFOAM package"] = f"openfoam {versions[0]} (source {versions[1]})" if versions else "not installed"
    tree = header_tree(versions[1]) if versions else None
    info["header tree"] = str(tree) if tree and (tree / ".complete").exists() else "missing (run pycolloid build)"
    info["compiler"] = _first_line(["g++", "--version"])
    info["MPI"] = _first_line(["mpirun", "--version"])
    info["cache"] = str(cache_dir())
    stamp = build_dir() / "build.stamp"
    if not solver_path().exists():
        info["solver"] = "not built (run pycolloid build)"
    elif versions and stamp.exists() and stamp.read_text() == source_hash(source, versions[1] + " ".join(WM_SETTINGS)):
        info["solver"] = f"{solver_path()} (current)"
    else:
        info["solver"] = f"{solver_path()} (out of date: run pycolloid build)"
    return info


def _first_line(args: list[str]) -> str:
    if shutil.which(args[0]) is None:
        return f"{args[0]} not found"
    proc = subprocess.run(args, capture_output=True, text=True, check=False)
    lines = (proc.stdout or proc.stderr).strip().splitlines()
    return lines[0] if lines else "?"
