"""Microchannel stability: eight runs with thousands of injected particles.

The shipped scenes ``cases/micro1`` .. ``micro8`` (the table of physics.md, Verification: microchannel stability: VdW and
EDL models, dt, particles per step) run a 10 mm x 0.3 mm x 1 mm channel
with an inlet at 0.02 m/s, gravity towards the bottom wall, DLVO walls at
0.001 M, hard-sphere collisions and two-way coupling.  Each must reach its
end time (2.5 s in the full variant; shortened in the quick one) with

- no NaN in any written particle position or velocity, nor in the fluid;
- no lost particle: initial + injected = in domain + exited at every time
  step (the solver's deposition table), where "in domain" counts the
  mobile and the adsorbed particles; at every write the cloud on disk holds
  exactly "in domain" particles, "adsorbed" of them flagged adsorbed, all
  inside the channel.

Reported per run: simulated time reached, particles in the domain (mobile
and adsorbed), injected, exited, wall time.
"""

from __future__ import annotations

import re
import time
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure as MplFigure

from pycolloid.results import load_case, time_dirs
from pycolloid.verify.common import (
    CaseJob,
    CaseRun,
    ExperimentResult,
    Figure,
    Say,
    Table,
    _quiet,
    accounting_rows,
    case_root,
    fmt,
    run_cases,
    scene_data,
)

NAME = "microchannel"
TITLE = "Microchannel stability: cases 1–8"
SPEC = "physics.md, Verification: microchannel stability"

CASES = tuple(range(1, 9))
QUICK_END = 0.01  # s of simulated time in the quick variant (full: the scenes' 2.5 s)
QUICK_WRITE = 0.002  # s
MANY = 1000  # "thousands of particles": required in the full variant

_NAN = re.compile(rb"\bnan\b", re.IGNORECASE)


def jobs(out_dir: Path, full: bool, cases: tuple[int, ...] = CASES) -> list[CaseJob]:
    over = {} if full else {"run.end_time": QUICK_END, "run.write_interval": QUICK_WRITE}
    out = [CaseJob(f"micro{n}", scene_data(f"micro{n}", over), case_root(out_dir, NAME, full) / f"micro{n}") for n in cases]
    # More particles per unit simulated time first (ppts/dt): the longest runs
    out.sort(key=lambda j: j.scene["injection"]["count_mean"] / j.scene["run"]["dt"], reverse=True)
    return out


def fluid_has_nan(case_dir: Path, time_name: str) -> bool:
    """True if the fluid fields U or p of a written time contain a NaN."""
    for name in ("U", "p"):
        path = case_dir / time_name / name
        if path.is_file() and _NAN.search(path.read_bytes()):
            return True
    return False


def channel_checks(result: ExperimentResult, label: str, job: CaseJob, r: CaseRun) -> dict[str, Any] | None:
    """Run-finished, NaN and particle-accounting checks of one channel case; its summary, or None."""
    if not r.ok:
        result.check(f"{label}: run", False, r.error, "the run reaches its end time")
        return None
    end = float(job.scene["run"]["end_time"])
    res = load_case(job.case_dir)
    series = res.series
    acc = accounting_rows(series)
    result.check(f"{label}: reaches the end time", r.latest_time >= end * (1 - 1e-9), r.latest_time, f">= {end:g} s")
    if acc is None:
        result.check(f"{label}: deposition table", False, None,
                     "postProcessing/colloidCloud/*/deposition.dat with the accounting columns")
        return None
    balance = acc["initial"] + acc["injected"] - acc["inDomain"] - acc["exited"]
    bad_steps = int(np.count_nonzero(balance))
    result.check(f"{label}: no lost particle at any time step", bad_steps == 0 and len(balance) > 0,
                 bad_steps, "0 steps with initial + injected != in domain + exited",
                 f"{len(balance)} time steps in the table")
    lo, hi = _domain(job.scene)
    nan_writes, mismatched, outside = [], [], []
    names = time_dirs(job.case_dir)
    table_t = acc["time"]
    for p in res:
        if p.time <= float(job.scene["run"].get("start_time", 0.0)):
            continue
        finite = np.all(np.isfinite(p.positions)) and np.all(np.isfinite(p.U))
        if not finite or fluid_has_nan(job.case_dir, names[p.time]):
            nan_writes.append(p.time)
        i = int(np.argmin(np.abs(table_t - p.time)))
        if abs(table_t[i] - p.time) > 1e-6 * max(p.time, 1e-12) or len(p) != acc["inDomain"][i] or int(
                p.adsorbed.sum()) != acc["adsorbed"][i]:
            mismatched.append(p.time)
        slack = p.d[:, None] * 1e-9 + 1e-15
        if len(p) and (np.any(p.positions < lo - slack) or np.any(p.positions > hi + slack)):
            outside.append(p.time)
    n_writes = len(res) - 1
    result.check(f"{label}: no NaN", not nan_writes, len(nan_writes), "0 writes with a NaN (particles, U, p)",
                 f"{n_writes} writes checked" + (f"; NaN at t = {nan_writes[:5]}" if nan_writes else ""))
    result.check(f"{label}: written cloud matches the accounting", not mismatched, len(mismatched),
                 "0 writes where the cloud's count or adsorbed flags differ from the table",
                 f"{n_writes} writes checked" + (f"; at t = {mismatched[:5]}" if mismatched else ""))
    result.check(f"{label}: every particle inside the channel", not outside, len(outside), "0 writes with one outside")
    last = -1
    final = res[-1]
    mobile = ~final.adsorbed & np.isfinite(final.h)
    summary = {
        "h_min": float(final.h[mobile].min()) if mobile.any() else None,
        "end_time": end, "time_reached": float(acc["time"][last]), "dt": job.scene["run"]["dt"],
        "in_domain": int(acc["inDomain"][last]), "mobile": int(acc["mobile"][last]),
        "adsorbed": int(acc["adsorbed"][last]), "injected": int(acc["injected"][last]),
        "exited": int(acc["exited"][last]), "initial": int(acc["initial"][last]),
        "max_in_domain": int(acc["inDomain"].max()), "wall_time": r.wall_time,
        "particle_steps": float(np.sum(acc["inDomain"])),
        "series": {k: acc[k] for k in ("time", "inDomain", "mobile", "adsorbed", "exited", "injected")},
    }
    if series is not None:
        summary["coverage"] = {k: series[k] for k in series if k.endswith("_coverage")}
        summary["counts"] = {k: series[k] for k in series if k.endswith("_count")}
    return summary


def _domain(scene: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    g = scene["geometry"]
    lo = np.array(g.get("origin", [0.0, 0.0, 0.0]), dtype=float)
    return lo, lo + np.array(g["lengths"], dtype=float)


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False, cases: tuple[int, ...] = CASES) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    if not full:
        result.notes.append(f"Quick variant: {QUICK_END:g} s of simulated time (full: 2.5 s), written every "
                            f"{QUICK_WRITE:g} s; the checks are the same, except the 'thousands of particles' one, "
                            "which needs the full run.")
    result.notes.append("Inlet velocity 0.02 m/s (the thesis gives none): 0.33 s through the 10 mm on the centre "
                        "line, 0.93 s at a tenth of the gap from a wall (cases/generate.py).")
    todo = jobs(out_dir, full, cases)
    runs = run_cases(todo, workers, say, resume)
    rows, summaries = [], {}
    for n in cases:
        job = next(j for j in todo if j.name == f"micro{n}")
        s = job.scene
        label = f"case {n}"
        summary = channel_checks(result, label, job, runs[job.name])
        models = f"{s['physics']['van_der_waals']} + {s['physics']['double_layer']}"
        ppts = s["injection"]["count_mean"]
        if summary is None:
            rows.append([n, models, fmt(s["run"]["dt"]), fmt(ppts), "failed", "", "", "", "", "", "",
                         fmt(runs[job.name].wall_time, 4)])
            continue
        summaries[n] = {"ppts": ppts, **summary}
        result.data[f"micro{n}"] = {"models": models, "ppts": ppts, **summary}
        if full:
            result.check(f"{label}: thousands of particles", summary["max_in_domain"] >= MANY,
                         summary["max_in_domain"], f">= {MANY} in the domain at some time")
        rate = summary["particle_steps"] / summary["wall_time"] if summary["wall_time"] else float("nan")
        rows.append([n, models, fmt(s["run"]["dt"]), fmt(ppts), fmt(summary["time_reached"], 6),
                     summary["mobile"], summary["adsorbed"], summary["injected"], summary["exited"],
                     fmt(None if summary["h_min"] is None else summary["h_min"] * 1e9, 4),
                     fmt(rate, 3), fmt(summary["wall_time"], 4)])
    result.tables.append(Table(
        "Microchannel runs (physics.md, Verification: microchannel stability)",
        ["case", "VdW + EDL", "dt [s]", "ppts", "time reached [s]", "in domain (mobile)", "adsorbed", "injected",
         "exited", "closest mobile h [nm]", "particle-steps/s", "wall time [s]"],
        rows,
        "Counts at the last time step, from the solver's deposition table; in domain (mobile) + adsorbed + "
        "exited = injected (no initial particles). Closest mobile h: the smallest surface-to-wall separation "
        "of a particle not adsorbed, at the last write; at 0.001 M it lies at the resting separation h* of the "
        "capture experiment (physics.md, Equilibrium separation) for the case's models, up to pushes by collisions. Wall time: one core per "
        "case, on a shared machine.",
    ))
    if summaries:
        result.figures.append(Figure(_plot(summaries, out_dir / "figures" / "microchannel.png"),
                                     "Particles in the domain against time (every time step)."))
    result.wall_time = time.perf_counter() - started
    return result


def _plot(summaries: dict[int, dict[str, Any]], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(8, 4.2))
    ax = fig.add_subplot(1, 1, 1)
    for n, s in summaries.items():
        ser = s["series"]
        ax.plot(ser["time"], ser["inDomain"], lw=1, label=f"case {n} (dt {s['dt']:g}, ppts {s.get('ppts', '')})")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("particles in the domain")
    ax.set_title("Microchannel (physics.md, Verification: microchannel stability): particles in the domain", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
