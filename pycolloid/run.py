"""Run a case: mesh, decompose, colloidalFoam (serial or MPI), reconstruct.

`run_case(CASE, np=N)` takes a case written by :mod:`pycolloid.casegen` from
mesh to reconstructed results, with a live progress bar parsed from the
solver's output as it streams (``Time = t`` and ``Cloud: particles N
adsorbed N exited N ...``).  Every tool's output goes to ``CASE/log.<tool>``.

Stopping: the solver is started in its own process group with OpenFOAM's
``stopAtWriteNowSignal`` set to SIGUSR1.  Ctrl-C (SIGINT to pycolloid) sends
SIGUSR1 to the solver or to ``mpirun``, which forwards it to every rank; the
solver then finishes its time step, writes that time and ends normally
(``Time::operator++`` reduces the stop flag over the ranks).  Nothing is
deleted; a parallel run's written times are reconstructed.  A second Ctrl-C
terminates the process group, a third kills it.  SIGTERM and SIGHUP do the
same as Ctrl-C, and insist by themselves after TERM_GRACE.  Should pycolloid
die without a handler running (SIGKILL), the kernel sends the solver or
mpirun SIGTERM (``PR_SET_PDEATHSIG``); mpirun then ends its ranks.

``resume=True`` continues from the latest complete written time
(``startFrom latestTime``): a latest time with a file missing or unreadable,
or a cloud that disagrees with its accounting, is moved to ``CASE/damaged/``
first (:func:`time_problem` says what is wrong with it).  The solver writes
its end time whatever the write schedule; a run that ends without it fails.

A finished case (latest time >= endTime) or a stopped one is never run over
without ``force=True``, which first removes every result time (times after
``startTime``, ``processor*`` and ``postProcessing``), and only of a case
pycolloid wrote (``.pycolloid-case``).
"""

from __future__ import annotations

import contextlib
import ctypes
import fcntl
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time as _time
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import numpy

from pycolloid import foamfile
from pycolloid.errors import PycolloidError, SolverError
from pycolloid.foamenv import (
    describe_failure,
    fatal_error_text,
    run_tool,
    runtime_env,
    solver_path,
)
from pycolloid.results import CASE_MARKER, CLOUD_NAME, processor_dirs, read_cloud, time_dirs, written_by_pycolloid

__all__ = ["RunInterrupted", "RunResult", "SolverProgress", "case_state", "run_case", "time_problem"]

#: The signal OpenFOAM is told to treat as "write now and stop" (-opt-switch stopAtWriteNowSignal).
STOP_SIGNAL = signal.SIGUSR1

_TIME_LINE = re.compile(r"^Time = (\S+)\s*$")
_CLOUD_LINE = re.compile(r"^Cloud:(.*)$")
_COUNT = re.compile(r"([A-Za-z][A-Za-z ]*?)\s+(-?\d+)")
_RANK_PREFIX = re.compile(r"^\[\d+\] ?", re.MULTILINE)


@dataclass
class RunResult:
    """What a run did and where the case stands afterwards."""

    case_dir: Path
    n_procs: int
    start_time: float  #: the time this run started from
    end_time: float  #: controlDict endTime
    latest_time: float  #: the latest written time after the run
    times: list[float]  #: every write time of the case (reconstructed) after the run
    finished: bool  #: latest_time reached endTime
    interrupted: bool = False  #: stopped by Ctrl-C / SIGINT
    ran: bool = True  #: False when there was nothing to do (resume of a finished case)
    counts: dict[str, int] = field(default_factory=dict)  #: last "Cloud:" line: particles, adsorbed, exited, ...
    wall_time: float = 0.0  #: seconds
    log: Path | None = None  #: CASE/log.colloidalFoam

    def summary(self) -> str:
        counts = ", ".join(f"{k} {v}" for k, v in self.counts.items())
        state = "finished" if self.finished else f"stopped at t = {self.latest_time:g} of {self.end_time:g} s"
        where = f"{self.n_procs} ranks" if self.n_procs > 1 else "1 core"
        return f"{self.case_dir}: {state} ({where}, {self.wall_time:.1f} s wall){'; ' + counts if counts else ''}"


class RunInterrupted(KeyboardInterrupt):
    """The run was stopped by Ctrl-C (or SIGTERM, SIGHUP); every written time is intact.
    ``result`` says where it stands, ``signal`` which signal stopped it."""

    def __init__(self, result: RunResult, signum: int = signal.SIGINT) -> None:
        name = signal.Signals(signum).name if signum in signal.Signals._value2member_map_ else str(signum)
        super().__init__(
            f"{result.case_dir}: stopped by {name} at t = {result.latest_time:g} s (endTime {result.end_time:g}); "
            f"continue with `pycolloid run {result.case_dir} --resume`"
        )
        self.result = result
        self.signal = signum


# --------------------------------------------------------------------------
# The case's state
# --------------------------------------------------------------------------


@dataclass
class CaseState:
    start_time: float  #: controlDict startTime: the initial condition
    end_time: float
    dt: float
    root_times: dict[float, str]
    proc_times: dict[float, str]  #: times in processor0
    n_processors: int

    @property
    def latest(self) -> float:
        times = list(self.root_times) + list(self.proc_times)
        return max(times) if times else self.start_time

    @property
    def result_times(self) -> list[float]:
        eps = 1e-9 * self.dt
        return sorted({t for t in (*self.root_times, *self.proc_times) if t > self.start_time + eps})

    @property
    def finished(self) -> bool:
        return self.latest >= self.end_time - 0.5 * self.dt

    @property
    def unreconstructed(self) -> list[float]:
        return sorted(set(self.proc_times) - set(self.root_times))


def _number(d: dict[str, Any], key: str, path: Path) -> float:
    value = d.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise PycolloidError(f"{path}: entry '{key}' = {value!r}: accepted: a number")
    return float(value)


def case_state(case_dir: str | os.PathLike[str]) -> CaseState:
    """Start, end and written times of a case (from system/controlDict and the time folders)."""
    case_dir = Path(case_dir)
    control = case_dir / "system" / "controlDict"
    if not control.is_file():
        raise PycolloidError(f"{case_dir}: not an OpenFOAM case (no system/controlDict); write one with `pycolloid new`")
    try:
        control.read_bytes().decode("utf-8")  # pycolloid edits it as text (startFrom)
        _, d = foamfile.read_foam_file(control)
    except UnicodeDecodeError as exc:
        raise PycolloidError(f"{control}: not a text file in UTF-8 (byte {exc.object[exc.start]:#04x} at offset "
                             f"{exc.start}); accepted: an OpenFOAM dictionary in ASCII/UTF-8") from exc
    procs = processor_dirs(case_dir)
    return CaseState(
        start_time=_number(d, "startTime", control),
        end_time=_number(d, "endTime", control),
        dt=_number(d, "deltaT", control),
        root_times=time_dirs(case_dir),
        proc_times=time_dirs(procs[0][1]) if procs else {},
        n_processors=len(procs),
    )


# --------------------------------------------------------------------------
# Editing dictionaries in place (one top-level entry, the rest untouched)
# --------------------------------------------------------------------------


def _set_entry(path: Path, key: str, value: str) -> None:
    """Set a top-level ``key value;`` of an OpenFOAM dictionary, keeping everything else as written."""
    text = path.read_text()
    pattern = re.compile(rf"^([ \t]*{re.escape(key)})([ \t]+)[^;]*;", re.MULTILINE)
    if pattern.search(text):
        text = pattern.sub(lambda m: f"{m.group(1)}{m.group(2)}{value};", text, count=1)
    else:
        text = text.rstrip("\n") + f"\n\n{key} {value};\n"
    path.write_text(text)


#: Decomposition methods that live in a library of their own; Debian's v1912 ships stubs of them.
LIBRARY_METHODS = ("scotch", "metis", "kahip")
_LIB_DIRS = (Path("/usr/lib"), Path("/usr/lib/x86_64-linux-gnu"), Path("/usr/lib/openfoam"))


def method_available(method: str) -> bool:
    """False when lib<method>Decomp.so is OpenFOAM's dummy stub (Debian's openfoam has no real scotch)."""
    if method not in LIBRARY_METHODS:
        return True
    name = f"lib{method}Decomp.so"
    for folder in _LIB_DIRS:
        lib, dummy = folder / name, folder / "dummy" / name
        if lib.is_file() and dummy.is_file():
            return lib.read_bytes() != dummy.read_bytes()
    return True


def simple_split(case_dir: Path, n: int) -> tuple[int, int, int]:
    """Subdomain counts (nx, ny, nz) with product n for method simple: each prime factor goes to
    the axis whose subdomains are longest, never more parts than the mesh has cell layers."""
    _, points = foamfile.read_foam_file(case_dir / "constant" / "polyMesh" / "points")
    pts = numpy.asarray(points, dtype=float)
    extent = pts.max(axis=0) - pts.min(axis=0)
    tol = 1e-9 * float(extent.max())
    layers = [max(len(numpy.unique(numpy.round(pts[:, a] / tol))) - 1, 1) if tol else 1 for a in range(3)]
    factors, m, f = [], n, 2
    while m > 1:
        while m % f == 0:
            factors.append(f)
            m //= f
        f += 1
    split = [1, 1, 1]
    for f in sorted(factors, reverse=True):
        fits = [a for a in range(3) if split[a] * f <= layers[a]] or [0, 1, 2]
        axis = max(fits, key=lambda a: extent[a] / split[a])
        split[axis] *= f
    return split[0], split[1], split[2]


def _set_subdomains(case_dir: Path, n: int) -> str | None:
    """Make system/decomposeParDict decompose into n parts; returns a note when the method was changed."""
    path = case_dir / "system" / "decomposeParDict"
    if not path.is_file():
        raise PycolloidError(f"{path}: missing; a parallel run needs it (numberOfSubdomains, method)")
    _, d = foamfile.read_foam_file(path)
    method = str(d.get("method", ""))
    note = None
    if not method_available(method):
        split = simple_split(case_dir, n)
        d = {k: v for k, v in d.items() if k != f"{method}Coeffs"}
        d["method"] = "simple"
        d["simpleCoeffs"] = {"n": split, "delta": 0.001}
        note = (f"{path}: method {method} is a stub in this OpenFOAM (Debian ships no {method} library); "
                f"decomposing with method simple, n {split}")
        d["numberOfSubdomains"] = n
        foamfile.write_foam_file(path, d, location="system")
        return note
    if method == "simple":
        coeffs = d.get("simpleCoeffs") or d.get("coeffs") or {}
        counts = [int(x) for x in coeffs.get("n", [])]
        product = int(numpy.prod(counts)) if counts else 0
        if product != n:
            raise PycolloidError(
                f"{path}: method simple with simpleCoeffs.n = {counts} makes {product} subdomains, not {n}; "
                f"accepted: n whose product is {n} (set [parallel] n in the scene)"
            )
    if d.get("numberOfSubdomains") != n:
        _set_entry(path, "numberOfSubdomains", str(n))
    return note


def fix_processor_cloud_properties(case_dir: str | os.PathLike[str], cloud: str = CLOUD_NAME) -> list[Path]:
    """Rewrite decomposePar's copies of ``geometry positions;`` to ``geometry coordinates;``.

    decomposePar writes only the barycentric ``coordinates`` file to the
    processor folders but copies cloudProperties, which may still say
    ``positions``: the parallel run would then start with 0 particles
    (shared/OPENFOAM-NOTES.md).  Returns the files changed.
    """
    changed = []
    for _, proc in processor_dirs(case_dir):
        for name in time_dirs(proc).values():
            props = proc / name / "uniform" / "lagrangian" / cloud / "cloudProperties"
            if not props.is_file() or (proc / name / "lagrangian" / cloud / "positions").exists():
                continue
            text = props.read_text()
            new = re.sub(r"^(\s*geometry\s+)positions\s*;", r"\1coordinates;", text, flags=re.MULTILINE)
            if new != text:
                props.write_text(new)
                changed.append(props)
    return changed


# --------------------------------------------------------------------------
# Progress
# --------------------------------------------------------------------------


#: Progress styles: a live bar (a terminal), plain lines (logs, CI, batch jobs) or nothing.
PROGRESS_STYLES = ("bar", "lines", "none")
#: A plain progress line every LINE_FRACTION of the run or every LINE_SECONDS, whichever comes first.
LINE_FRACTION = 0.1
LINE_SECONDS = 30.0


def progress_style(progress: bool | str = True, quiet: bool = False) -> str:
    """The style for ``run_case(progress=...)``: True / "auto" means a bar on a terminal, else lines.

    A bar needs both stdout and stderr to be terminals: redirected to a file, piped into
    ``tee`` or run by a scheduler, its frames would fill the log.
    """
    if quiet or progress is False:
        return "none"
    if progress is True or progress == "auto":
        return "bar" if sys.stdout.isatty() and sys.stderr.isatty() else "lines"
    if progress not in PROGRESS_STYLES:
        raise PycolloidError(f"progress = {progress!r}: accepted: {', '.join(PROGRESS_STYLES)}, 'auto', True, False")
    return str(progress)


class SolverProgress:
    """Parses the solver's output lines; shows them as a tqdm bar, as plain lines, or not at all.

    ``show`` is a style of :data:`PROGRESS_STYLES` (True means "bar", False "none").
    Plain lines go to ``stream`` (stderr) at each tenth of the run or every 30 s of
    wall time, whichever comes first, with t, particles, adsorbed and the ETA.
    """

    def __init__(self, start: float, end: float, show: bool | str, desc: str, stream: TextIO | None = None) -> None:
        self.start, self.end = start, end
        self.time = start
        self.counts: dict[str, int] = {}
        self.desc = desc
        self.style = ("bar" if show else "none") if isinstance(show, bool) else show
        self.stream = stream if stream is not None else sys.stderr
        self.bar = None
        self.lines_written = 0
        self._clock = _time.monotonic
        self._started = self._clock()
        self._last_line_at = self._started
        self._next_fraction = LINE_FRACTION
        if self.style == "bar":
            from tqdm import tqdm  # type: ignore[import-untyped]

            self.bar = tqdm(
                total=max(end - start, 0.0),
                desc=desc,
                unit="s",
                file=self.stream,
                dynamic_ncols=True,
                bar_format="{desc} {percentage:3.0f}%|{bar}| {postfix} [{elapsed}<{remaining}]",
                postfix=self._postfix(),
            )

    def _postfix(self) -> str:
        text = f"t = {self.time:.6g}/{self.end:.6g} s"
        for key in ("particles", "adsorbed"):
            if key in self.counts:
                text += f", {key} {self.counts[key]}"
        return text

    @property
    def fraction(self) -> float:
        """Share of the run's simulated time done (0 .. 1)."""
        span = self.end - self.start
        return 1.0 if span <= 0 else min(max((self.time - self.start) / span, 0.0), 1.0)

    def eta(self) -> float | None:
        """Seconds of wall time left at the rate so far; None before any progress."""
        done = self.fraction
        if done <= 0:
            return None
        return (self._clock() - self._started) * (1 - done) / done

    def line(self) -> str:
        """One plain progress line: name, percent, t, counts, ETA."""
        if self.fraction >= 1.0:
            return f"{self.desc}: 100%  {self._postfix()}  done in {_duration(self._clock() - self._started)}"
        eta = self.eta()
        left = "?" if eta is None else _duration(eta)
        return f"{self.desc}: {100 * self.fraction:3.0f}%  {self._postfix()}  ETA {left}"

    def feed(self, line: str) -> None:
        m = _TIME_LINE.match(line)
        if m:
            try:
                t = float(m.group(1))
            except ValueError:
                return
            # "Time = t" opens step t: the previous step is done
            self._advance(t)
            return
        m = _CLOUD_LINE.match(line)
        if m:
            self.counts = {k.strip(): int(v) for k, v in _COUNT.findall(m.group(1))}
            if self.bar is not None:
                self.bar.set_postfix_str(self._postfix(), refresh=False)

    def _advance(self, t: float) -> None:
        self.time = t
        if self.bar is not None:
            self.bar.n = min(max(t - self.start, 0.0), self.bar.total)
            self.bar.set_postfix_str(self._postfix(), refresh=False)
            self.bar.refresh()
        elif self.style == "lines" and self.fraction < 1.0:  # the last line comes with close()
            now = self._clock()
            if self.fraction >= self._next_fraction - 1e-9 or now - self._last_line_at >= LINE_SECONDS:
                self._write_line(now)

    def _write_line(self, now: float) -> None:
        print(self.line(), file=self.stream, flush=True)
        self.lines_written += 1
        self._last_line_at = now
        # the next tenth after the one just passed (several may pass in one step)
        self._next_fraction = (math.floor(self.fraction / LINE_FRACTION + 1e-9) + 1) * LINE_FRACTION

    def close(self, finished: bool) -> None:
        if self.bar is not None:
            if finished:
                self._advance(self.end)
            self.bar.close()
        elif self.style == "lines" and finished:
            self.time = self.end  # the final counts: the solver's last Cloud: line
            self._write_line(self._clock())


def _duration(seconds: float) -> str:
    """A wall time as 42 s, 3 min 05 s or 2 h 07 min."""
    s = max(round(seconds), 0)
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s // 3600} h {s % 3600 // 60:02d} min"


# --------------------------------------------------------------------------
# Running the solver
# --------------------------------------------------------------------------


@contextlib.contextmanager
def _case_lock(case_dir: Path) -> Iterator[None]:
    path = case_dir / ".pycolloid-run.lock"
    with path.open("w") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise PycolloidError(f"{case_dir}: another `pycolloid run` is running this case") from None
        try:
            yield
        finally:
            path.unlink(missing_ok=True)
            fcntl.flock(lock, fcntl.LOCK_UN)


#: Signals that end a run as Ctrl-C does: the solver writes the time it is on and ends.
STOP_REQUESTS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
#: After SIGTERM or SIGHUP (a session or a batch system ending pycolloid, which will not wait
#: long) the solver has this long to write and end before it is terminated, then killed [s].
TERM_GRACE = (3.0, 4.5)


class _Stopper:
    """Handler of SIGINT, SIGTERM and SIGHUP for the duration of a run: ask the solver to write
    and stop, then insist (a second signal terminates it, a third kills it; after SIGTERM or
    SIGHUP that follows by itself after TERM_GRACE)."""

    def __init__(self) -> None:
        self.proc: subprocess.Popen[str] | None = None
        self.requests = 0
        self.sent = 0
        self.signal: int | None = None  #: the first signal received
        self.previous: dict[int, Any] = {}
        self.timers: list[threading.Timer] = []

    def __enter__(self) -> _Stopper:  # noqa: PYI034
        for signum in STOP_REQUESTS:
            try:
                self.previous[signum] = signal.signal(signum, self._handle)
            except ValueError:  # not the main thread: signals cannot reach us anyway
                break
        return self

    def __exit__(self, *exc: object) -> None:
        for timer in self.timers:
            timer.cancel()
        for signum, handler in self.previous.items():
            signal.signal(signum, handler)

    def attach(self, proc: subprocess.Popen[str]) -> None:
        self.proc = proc
        self._send()

    def _handle(self, signum: int, frame: object) -> None:
        if self.signal is None:
            self.signal = signum
        self.requests += 1
        if signum != signal.SIGINT and not self.timers:
            for delay in TERM_GRACE:
                timer = threading.Timer(delay, self._insist)
                timer.daemon = True
                timer.start()
                self.timers.append(timer)
        self._send()

    def _insist(self) -> None:
        self.requests = max(self.requests, self.sent + 1)
        self._send()

    def _send(self) -> None:
        proc = self.proc
        while proc is not None and self.sent < self.requests and proc.poll() is None:
            self.sent += 1
            try:
                if self.sent == 1:
                    # To the solver or mpirun only: mpirun forwards SIGUSR1 to every rank once
                    os.kill(proc.pid, STOP_SIGNAL)
                    print("\nStopping: the solver writes the current time and ends "
                          "(Ctrl-C again to terminate it at once)", file=sys.stderr, flush=True)
                elif self.sent == 2:
                    os.killpg(proc.pid, signal.SIGTERM)
                else:
                    os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

    def kill(self) -> None:
        """After an unexpected error in pycolloid: do not leave the solver running."""
        if self.proc is not None and self.proc.poll() is None:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout=TERM_GRACE[1])
            except subprocess.TimeoutExpired:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()


def _end_group(pgid: int) -> None:
    """Terminate what is left of the solver's process group (ranks whose mpirun died), then kill it."""
    for signum in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(pgid, signum)
        except (ProcessLookupError, PermissionError):
            return  # nothing left
        deadline = _time.monotonic() + 2.0
        while _time.monotonic() < deadline:
            try:
                os.killpg(pgid, 0)
            except (ProcessLookupError, PermissionError):
                return
            _time.sleep(0.05)


_PR_SET_PDEATHSIG = 1  # linux/prctl.h


def _die_with_parent(parent: int) -> Callable[[], None]:
    """preexec_fn of the solver (or mpirun): the kernel sends it SIGTERM when pycolloid dies,
    even by SIGKILL, which no handler sees (prctl PR_SET_PDEATHSIG); mpirun then ends its ranks."""
    def preexec() -> None:
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
        except (OSError, AttributeError):
            return  # not Linux: the solver is ended by the signal handlers only
        if os.getppid() != parent:  # pycolloid died before prctl took effect
            os._exit(1)

    return preexec


def _solver_command(n_procs: int, hostfile: Path | None = None) -> list[str]:
    solver = solver_path()
    if not solver.exists():
        raise SolverError(f"colloidalFoam is not built ({solver} is missing); run `pycolloid build` first")
    stop = ["-opt-switch", f"stopAtWriteNowSignal={int(STOP_SIGNAL)}"]
    if n_procs == 1:  # one rank runs here, without MPI, whatever the hostfile says
        return [str(solver), *stop]
    if shutil.which("mpirun") is None:
        raise SolverError("mpirun is not installed (Debian package openmpi-bin); needed for np > 1")
    return [*mpirun_args(n_procs, hostfile), str(solver), "-parallel", *stop]


#: What a rank on another host needs of pycolloid's environment (foamenv.runtime_env): Open MPI's -x.
EXPORTED_VARIABLES = ("WM_PROJECT_DIR", "LD_LIBRARY_PATH", "PATH")


def mpirun_args(n_procs: int, hostfile: Path | None = None) -> list[str]:
    """``mpirun -np N`` and, across hosts, ``--hostfile FILE`` with the run-time environment exported."""
    args = ["mpirun", "-np", str(n_procs)]
    if hostfile is not None:
        args += ["--hostfile", str(hostfile)]
        for name in EXPORTED_VARIABLES:
            args += ["-x", name]
    return args


def hostfile_slots(hostfile: Path) -> int | None:
    """Total ``slots=N`` of an Open MPI hostfile; None when a host gives none (Open MPI then counts cores)."""
    if not hostfile.is_file():
        raise PycolloidError(f"--hostfile {hostfile}: no such file; accepted: an Open MPI hostfile "
                             "(one host a line, e.g. 'node1 slots=32')")
    total = 0
    for raw in hostfile.read_text().splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        m = re.search(r"\bslots\s*=\s*(\d+)", line)
        if m is None:
            return None
        total += int(m.group(1))
    return total


def oversubscription_note(n_procs: int, hostfile: Path | None = None) -> str | None:
    """A warning when more ranks than cores (or hostfile slots) are asked for, else None.

    Open MPI is allowed to oversubscribe (foamenv.runtime_env): such a run works, but the
    ranks share cores and the run is slower than with fewer ranks.
    """
    if hostfile is not None:
        slots, where = hostfile_slots(hostfile), f"the {hostfile} slots"
    else:
        slots, where = os.cpu_count(), "cores on this machine"
    if slots is None or n_procs <= slots:
        return None
    return (f"warning: --np {n_procs} is more than the {slots} {where}: the ranks share cores "
            f"(oversubscribed) and run slower than on {slots}")


def _stream_solver(args: list[str], case_dir: Path, log: TextIO, progress: SolverProgress) -> tuple[int, int, str]:
    """Run the solver, teeing its output to the log and the progress parser.

    Returns (exit code, the first stop signal received (0 if none), this run's output).
    """
    lines: deque[str] = deque(maxlen=5000)  # the tail, for the error message; the log has it all
    with _Stopper() as stopper:
        env = runtime_env()
        env["PWD"] = str(case_dir)  # OpenFOAM warns when PWD is not its working directory
        proc = subprocess.Popen(
            args,
            cwd=case_dir,
            env=env,
            preexec_fn=_die_with_parent(os.getpid()),
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            errors="replace",
            start_new_session=True,  # Ctrl-C at the terminal reaches pycolloid only
        )
        try:
            stopper.attach(proc)
            assert proc.stdout is not None
            for line in proc.stdout:
                log.write(line)
                lines.append(line)
                progress.feed(line.rstrip("\n"))
                if line.startswith("Time = "):
                    log.flush()
            rc = proc.wait()
            if rc != 0:
                _end_group(proc.pid)  # mpirun killed: its ranks must not live on as orphans
        except BaseException:
            stopper.kill()
            raise
    return rc, stopper.signal or 0, "".join(lines)


def _remove_results(case_dir: Path, state: CaseState) -> None:
    """force=True: remove every written time after startTime, processor* and postProcessing."""
    for t, name in state.root_times.items():
        if t > state.start_time + 1e-9 * state.dt:
            shutil.rmtree(case_dir / name)
    for _, proc in processor_dirs(case_dir):
        shutil.rmtree(proc)
    shutil.rmtree(case_dir / "postProcessing", ignore_errors=True)


# --------------------------------------------------------------------------
# Damaged time folders (a kill during a write, a hand edit): never resumed from
# --------------------------------------------------------------------------

#: Where --resume moves the copies of a time it cannot continue from (nothing is deleted).
DAMAGED_DIR = "damaged"


def _time_copies(case_dir: Path, state: CaseState, t: float) -> list[Path]:
    """Every folder holding write time t: the case's and each processor's."""
    copies = [case_dir / state.root_times[t]] if t in state.root_times else []
    name = state.proc_times.get(t) or state.root_times[t]
    copies += [proc / name for _, proc in processor_dirs(case_dir)] if t in state.proc_times else []
    return copies


def _copy_problem(folder: Path, t: float, fields: list[str]) -> tuple[str | None, int | None, int | None]:
    """(what makes this copy of a time unusable, or None; its particles; its accounting's inDomain)."""
    if not folder.is_dir():
        return f"{folder}: missing", None, None
    clock = folder / "uniform" / "time"
    try:
        _, d = foamfile.read_foam_file(clock)
    except (OSError, PycolloidError) as exc:
        return f"{clock}: {'missing' if not clock.exists() else 'unreadable'} ({exc})", None, None
    value, index = d.get("value"), d.get("index")
    if not isinstance(value, (int, float)) or not isinstance(index, int) or abs(value - t) > 1e-6 * max(abs(t), 1e-300):
        return f"{clock}: value {value!r}, index {index!r} do not describe time {t:g}", None, None
    for name in fields:
        if not (folder / name).is_file():
            return f"{folder / name}: missing (the start time has it)", None, None
    book = folder / "uniform" / "lagrangian" / CLOUD_NAME / "particleAccounting"
    try:
        _, acc = foamfile.read_foam_file(book)
        in_domain = int(acc["inDomain"])
    except (OSError, PycolloidError, KeyError, TypeError, ValueError) as exc:
        return f"{book}: {'missing' if not book.exists() else 'unreadable'} ({exc})", None, None
    cloud = folder / "lagrangian" / CLOUD_NAME
    if cloud.is_dir() and not any((cloud / f).exists() for f in ("positions", "positions.gz")):
        return None, None, in_domain  # decomposed from a reconstructed time: barycentric coordinates only
    try:
        n = len(read_cloud(cloud, t))
    except (OSError, PycolloidError, ValueError) as exc:
        return f"{cloud}: unreadable ({exc})", None, in_domain
    return None, n, in_domain


def time_problem(case_dir: str | os.PathLike[str], t: float) -> str | None:
    """Why write time t of a case cannot be resumed from (a file missing, unreadable, or particles
    that disagree with the accounting), or None when every copy of it is complete."""
    case_dir = Path(case_dir)
    state = case_state(case_dir)
    start = case_dir / state.root_times.get(state.start_time, "0")
    fields = sorted(e.name for e in os.scandir(start) if e.is_file()) if start.is_dir() else []
    ranks = []  # (particles, accounting's inDomain) of each processor's copy
    for copy in _time_copies(case_dir, state, t):
        problem, n, in_domain = _copy_problem(copy, t, fields)
        if problem:
            return problem
        if copy.parent != case_dir:
            ranks.append((n, in_domain))
        elif n is not None and n != in_domain:
            return (f"{copy / 'lagrangian' / CLOUD_NAME}: {n} particles, but the accounting of that time "
                    f"counts {in_domain} in the domain")
    if ranks and all(n is not None for n, _ in ranks):
        total, in_domain = sum(n for n, _ in ranks if n is not None), ranks[0][1]
        if total != in_domain:
            return (f"{case_dir}/processor*/{state.proc_times[t]}: {total} particles on the ranks, "
                    f"but the accounting of that time counts {in_domain} in the domain")
    return None


def _set_aside_damaged(case_dir: Path, state: CaseState) -> CaseState:
    """--resume: move the latest times that cannot be continued from into CASE/damaged/ (saying so),
    so that the run continues from the latest complete one."""
    while state.result_times:
        t = state.result_times[-1]
        problem = time_problem(case_dir, t)
        if problem is None:
            break
        copies = _time_copies(case_dir, state, t)
        dest = case_dir / DAMAGED_DIR / copies[0].name
        n = 1
        while dest.exists():
            n += 1
            dest = case_dir / DAMAGED_DIR / f"{copies[0].name}.{n}"
        for copy in (c for c in copies if c.exists()):
            target = dest if copy.parent == case_dir else dest / copy.parent.name
            target.parent.mkdir(parents=True, exist_ok=True)
            os.rename(copy, target)
        state = case_state(case_dir)
        print(f"{problem}: time {t:g} cannot be resumed from; moved to {dest}; resuming from "
              f"t = {state.latest:g}", file=sys.stderr, flush=True)
    return state


def _has_mesh(folder: Path) -> bool:
    mesh = folder / "constant" / "polyMesh"
    return any((mesh / f).is_file() for f in ("owner", "owner.gz"))


def _decompose(case_dir: Path, n_procs: int, state: CaseState, resume: bool) -> None:
    """Make processor0..N-1 hold the time the run starts from (decomposePar and the cloudProperties fix)."""
    procs = processor_dirs(case_dir)
    consistent = len(procs) == n_procs and all(_has_mesh(p) for _, p in procs)
    start_from = state.latest if resume else state.start_time
    if resume and consistent and start_from in state.proc_times:
        fix_processor_cloud_properties(case_dir)
        return  # a fresh run always re-decomposes: 0/ may have been edited since
    if procs and state.unreconstructed:
        # A parallel run on another number of ranks left times only in processor*: keep them
        run_tool(["reconstructPar", "-newTimes"], case_dir, "reconstructPar")
    args = ["decomposePar", "-force"]
    if resume and state.result_times:
        args.append("-latestTime")
    run_tool(args, case_dir, "decomposePar")
    fix_processor_cloud_properties(case_dir)


def run_case(
    case_dir: str | os.PathLike[str],
    np: int = 1,
    resume: bool = False,
    progress: bool | str = True,
    force: bool = False,
    quiet: bool = False,
    hostfile: str | os.PathLike[str] | None = None,
) -> RunResult:
    """Run colloidalFoam on a case, on ``np`` cores; see the module docstring.

    Raises :class:`SolverError` (with the FOAM FATAL ERROR text) when a tool
    fails, :class:`RunInterrupted` (a KeyboardInterrupt) after Ctrl-C, and
    :class:`PycolloidError` when the case has results and neither ``resume``
    nor ``force`` is given.

    ``progress``: "bar" (tqdm), "lines" (a plain line each tenth of the run or
    30 s), "none"; True or "auto" is a bar on a terminal and lines otherwise.
    ``quiet`` shows nothing but errors.  ``hostfile``: an Open MPI hostfile for
    ranks on several hosts (the case folder and the cache must be on a file
    system every host sees, at the same path).
    """
    case_dir = Path(case_dir).absolute()
    n_procs = int(np)
    if n_procs < 1:
        raise PycolloidError(f"np = {np}: accepted: a number of processes >= 1")
    if resume and force:
        raise PycolloidError(f"{case_dir}: --resume (continue the results) and --force (delete them) "
                             "contradict each other; give one of them")
    state = case_state(case_dir)
    with _case_lock(case_dir):
        if force:
            if not written_by_pycolloid(case_dir):
                raise PycolloidError(
                    f"{case_dir}: not a case pycolloid wrote (no {CASE_MARKER} file); --force deletes results "
                    "only of pycolloid's cases: remove the time folders yourself, or write the case with `pycolloid new`")
            _remove_results(case_dir, state)
            state = case_state(case_dir)
        elif state.result_times and not resume:
            if state.finished:
                advice = "use --force (force=True) to delete its results and run it again"
            else:
                advice = ("use --resume (resume=True) to continue it or --force (force=True) to delete its "
                          "results and run again")
            what = "finished" if state.finished else f"has results up to t = {state.latest:g} s (endTime {state.end_time:g})"
            raise PycolloidError(f"{case_dir}: the run {what}; {advice}")
        if resume:
            state = _set_aside_damaged(case_dir, state)
        if resume and state.finished:
            if state.unreconstructed:
                run_tool(["reconstructPar", "-newTimes"], case_dir, "reconstructPar")
            return _result(case_dir, n_procs, state.latest, {}, 0.0, ran=False)
        launch = _Launch(progress_style(progress, quiet), quiet, Path(hostfile).absolute() if hostfile else None)
        return _run(case_dir, n_procs, resume and bool(state.result_times), launch, state)


@dataclass
class _Launch:
    """How a run shows itself and where its ranks go."""

    progress: str  #: one of PROGRESS_STYLES
    quiet: bool  #: no notes on stderr (they still go to the log)
    hostfile: Path | None = None


def _run(case_dir: Path, n_procs: int, resume: bool, launch: _Launch, state: CaseState) -> RunResult:
    started = _time.perf_counter()
    control = case_dir / "system" / "controlDict"
    _set_entry(control, "startFrom", "latestTime" if resume else "startTime")
    if not _has_mesh(case_dir):
        run_tool(["blockMesh"], case_dir, "blockMesh")
    if n_procs > 1:
        note = _set_subdomains(case_dir, n_procs)
        if note and not launch.quiet:
            print(note, file=sys.stderr, flush=True)
        _decompose(case_dir, n_procs, state, resume)
    elif resume and state.unreconstructed:
        run_tool(["reconstructPar", "-newTimes"], case_dir, "reconstructPar")
        state = case_state(case_dir)
    start = state.latest if resume else state.start_time
    args = _solver_command(n_procs, launch.hostfile)
    crowded = oversubscription_note(n_procs, launch.hostfile) if n_procs > 1 else None
    if crowded and not launch.quiet:
        print(crowded, file=sys.stderr, flush=True)

    log_path = case_dir / "log.colloidalFoam"
    progress = SolverProgress(start, state.end_time, launch.progress, case_dir.name)
    catch_up = _catch_up_steps(control, start) if resume else None
    with log_path.open("a" if resume else "w") as log:
        if crowded:
            log.write(f"// pycolloid: {crowded}\n")
        if resume:
            log.write(f"\n// pycolloid: resumed from t = {start:g} on {n_procs} rank(s)\n")
        try:
            if catch_up is not None:
                # Stopped between write times: first run to the next one, so that the
                # rest of the run writes on the original schedule (see _catch_up_steps)
                original = control.read_text()
                try:
                    steps, dt = catch_up
                    _set_entry(control, "endTime", repr(start + steps * dt))
                    _set_entry(control, "writeControl", "runTime")
                    _set_entry(control, "writeInterval", repr(steps * dt))
                    log.write(f"// pycolloid: {steps} steps to the next write time of the schedule\n")
                    rc, stops, output = _stream_solver(args, case_dir, log, progress)
                finally:
                    control.write_text(original)
                if rc == 0 and not stops and not case_state(case_dir).finished:
                    log.write("\n// pycolloid: on schedule again; continuing\n")
                    rc, stops, output = _stream_solver(args, case_dir, log, progress)
            else:
                rc, stops, output = _stream_solver(args, case_dir, log, progress)
        finally:
            after = case_state(case_dir)
            progress.close(finished=after.finished)
    counts = progress.counts
    if stops:
        if n_procs > 1 and after.unreconstructed:
            run_tool(["reconstructPar", "-newTimes"], case_dir, "reconstructPar", check=False)
        result = _result(case_dir, n_procs, start, counts, _time.perf_counter() - started, interrupted=True)
        if not result.finished:
            raise RunInterrupted(result, stops)
        return result
    if rc != 0:
        text = _RANK_PREFIX.sub("", output)
        # Every rank prints the same FATAL ERROR block: describe_failure shows the first
        message = describe_failure(args, rc, text, case_dir)
        divergence = _divergence(text, rc)
        if divergence:  # the stack trace stays in the log
            message = divergence + "\n" + re.sub(r"^#\d+ .*\n?", "", message, flags=re.MULTILINE)
        elif fatal_error_text(text) is None and rc < 0:
            message += f"\n(the solver was killed by signal {-rc})"
        raise SolverError(f"{message}\nFull log: {log_path}")
    if n_procs > 1:
        run_tool(["reconstructPar", "-newTimes"], case_dir, "reconstructPar")
    result = _result(case_dir, n_procs, start, counts, _time.perf_counter() - started)
    if not result.finished:
        # The solver writes its end time whatever the schedule; a run that ends without it has lost
        # its final state (a solver that is not colloidalFoam's, or stopAt changed in controlDict)
        raise SolverError(
            f"{case_dir}: the solver ended (exit 0) at t = {result.latest_time:g} s without writing endTime "
            f"{result.end_time:g} s (the latest written time); check stopAt, endTime and writeInterval "
            f"in {control}\nFull log: {log_path}")
    return result


_COURANT_LINE = re.compile(r"^Courant Number mean: (\S+) max: (\S+)", re.MULTILINE)
_TIME_LINES = re.compile(r"^Time = (\S+)", re.MULTILINE)


def _divergence(output: str, rc: int) -> str | None:
    """What diverged, when the solver died of a floating-point exception (SIGFPE, sigFpe's trap)."""
    if rc != -signal.SIGFPE and "sigFpe::sigHandler" not in output and "Floating point exception" not in output:
        return None
    times = _TIME_LINES.findall(output)
    courant = _COURANT_LINE.findall(output)
    where = f" in the step to t = {times[-1]} s" if times else ""
    text = f"the solver diverged{where}: a floating-point exception (a value became infinite or NaN)"
    if courant:
        mean, peak = courant[-1]
        text += f"; the flow's Courant number was {peak} at most (mean {mean})"
        try:
            if float(peak) > 1:
                text += (": above 1, the time step is too long for the flow (reduce run.dt, or check "
                         "fluid.nu, which is kinematic [m^2/s], and the velocities)")
        except ValueError:
            pass
    return text + "."


def _catch_up_steps(control: Path, start: float) -> tuple[int, float] | None:
    """Steps from ``start`` to the next write time of the case's runTime schedule, when ``start``
    is not on it (a run stopped by Ctrl-C writes the step it was on); None when on schedule.

    OpenFOAM counts runTime write times from the time a run starts at, so a run
    resumed off the schedule would write at shifted times and miss endTime.
    Write steps follow Time::operator++: step i writes when
    floor((i dt + dt/2) / interval) increases.
    """
    _, d = foamfile.read_foam_file(control)
    if d.get("writeControl") not in ("runTime", "adjustableRunTime") or d.get("adjustTimeStep") in (True, "yes", "on"):
        return None
    t0, dt = _number(d, "startTime", control), _number(d, "deltaT", control)
    interval, end = _number(d, "writeInterval", control), _number(d, "endTime", control)
    i_s = round((start - t0) / dt)

    def index(i: int) -> int:
        return math.floor((i * dt + 0.5 * dt) / interval)

    if i_s <= 0 or index(i_s) > index(i_s - 1):
        return None  # on schedule
    target = index(i_s) + 1
    j = max(i_s + 1, math.ceil(target * interval / dt - 0.5))
    while index(j) < target:
        j += 1
    while j - 1 > i_s and index(j - 1) >= target:
        j -= 1
    return min(j - i_s, max(round((end - start) / dt), 1)), dt  # or to endTime, written too


def _result(case_dir: Path, n_procs: int, start: float, counts: dict[str, int], wall: float,
            interrupted: bool = False, ran: bool = True) -> RunResult:
    state = case_state(case_dir)
    return RunResult(
        case_dir=case_dir,
        n_procs=n_procs,
        start_time=start,
        end_time=state.end_time,
        latest_time=state.latest,
        times=sorted(set(state.root_times) | set(state.proc_times)),
        finished=state.finished,
        interrupted=interrupted,
        ran=ran,
        counts=dict(counts),
        wall_time=wall,
        log=case_dir / "log.colloidalFoam",
    )
