"""`pycolloid verify`: the verification experiments of physics.md, Verification cases, compared with theory.

Each experiment is a module with ``NAME``, ``TITLE``, ``SPEC`` and
``run(out_dir, full=False, workers=None, say=...) -> ExperimentResult``:

=====================  ==========================================================
``wall_collision``     a particle hits a wall at 45° for four (ε, μ)
``particle_collision`` head-on and offset collisions: momentum and energy
``drag``               terminal velocity vs Eq. 6.4, Richardson / GCI
``capture``            resting separation vs physics.md, Equilibrium separation, 27 model pairs
``microchannel``       cases 1–8: stability and particle accounting
``deposition``         surface coverage θ(t), Brownian motion off and on
``wall_hydrodynamics`` λ⊥, λ∥, f* against h/a; settling, barometric
``leveque``            Brownian deposition flux along a wall vs Lévêque
``studies``            dt, mesh and cutoff against accuracy and cost
``attachment``         attachment efficiency α against NaCl: simulated, continuum, Ruckenstein–Prieve
=====================  ==========================================================

The quick variant (default; the test suite's) shortens the runs, the full
one (``full=True``) runs the shipped scenes as they are; the checks are the
same.  :func:`run_experiments` runs a selection and writes the report
(``report.md``, PNG figures, ``results.json``) with :mod:`.report`.
"""

from __future__ import annotations

import importlib
import os
import time
from collections.abc import Iterable
from pathlib import Path
from types import ModuleType

from pycolloid.errors import PycolloidError
from pycolloid.verify.common import Check, ExperimentResult, Figure, Say, Table

__all__ = [
    "EXPERIMENTS",
    "Check",
    "ExperimentResult",
    "Figure",
    "Table",
    "experiment",
    "run_experiments",
]

#: Experiment name -> module, in the order of physics.md, Verification cases.
EXPERIMENTS: dict[str, str] = {
    "wall_collision": "pycolloid.verify.wall_collision",
    "particle_collision": "pycolloid.verify.particle_collision",
    "drag": "pycolloid.verify.drag",
    "capture": "pycolloid.verify.capture",
    "microchannel": "pycolloid.verify.microchannel",
    "deposition": "pycolloid.verify.deposition",
    "wall_hydrodynamics": "pycolloid.verify.wall_hydrodynamics",
    "leveque": "pycolloid.verify.leveque",
    "studies": "pycolloid.verify.studies",
    "attachment": "pycolloid.verify.attachment",
    "deposition_long": "pycolloid.verify.deposition_long",
}


def experiment(name: str) -> ModuleType:
    """The module of experiment ``name`` (``wall-collision`` and ``wall_collision`` both work)."""
    key = name.replace("-", "_")
    if key not in EXPERIMENTS:
        raise PycolloidError(f"unknown verification experiment {name!r}; accepted: {', '.join(EXPERIMENTS)}")
    return importlib.import_module(EXPERIMENTS[key])


def run_experiments(
    names: Iterable[str] | None = None,
    out_dir: str | os.PathLike[str] = "results/verify",
    full: bool = False,
    workers: int | None = None,
    say: Say | None = None,
    resume: bool = False,
) -> list[ExperimentResult]:
    """Run the experiments ``names`` (default: all) and write the report into ``out_dir``.

    ``workers``: cases run at once (default one per core).  ``resume``:
    continue the cases an earlier, interrupted call left unfinished (same
    scenes, same folder) instead of running them again.  Results of
    experiments run earlier into the same folder and not run now stay in
    ``results.json`` and the report.
    """
    from pycolloid.verify import report

    say = say or (lambda message: None)
    selected = [n.replace("-", "_") for n in (names or EXPERIMENTS)]
    modules = [experiment(n) for n in selected]  # unknown names fail before anything runs
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    for module in modules:
        say(f"{module.NAME} ({'full' if full else 'quick'}): {module.TITLE}")
        started = time.perf_counter()
        result = module.run(out, full=full, workers=workers, say=say, resume=resume)
        result.wall_time = time.perf_counter() - started
        verdict = "PASS" if result.passed else "FAIL"
        n_ok = sum(c.passed for c in result.checks)
        say(f"{module.NAME}: {verdict} ({n_ok}/{len(result.checks)} checks, {result.wall_time:.1f} s)")
        for c in result.failures():
            say(f"  {'FAIL' if c.required else 'fail (not required)'}: {c.name}: {c.measured} (required {c.tolerance})")
        results.append(result)
        report.write(out, results)  # after each experiment: a long --full run leaves a report as it goes
    return results
