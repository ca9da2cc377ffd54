"""Colloidal capture: resting separation of a settling particle against the direct computation.

The shipped scenes ``cases/capture_<vdw>_<edl>_<conc>`` release a 1 um
latex particle (physics.md, Material properties) at rest with its surface 0.5 um above the bottom
wall of a small closed box, gravity into the wall, fluid at rest, for the 3
Van der Waals x 3 double-layer models at 0.1, 0.01 and 0.001 M NaCl.  The
simulated separation h of the last write is compared with
:func:`pycolloid.physics.resting_separation` (physics.md, Equilibrium separation), computed with the
scene's own properties:

- 0.01 M and 0.001 M: relative error <= 1e-4 (the thesis reached ~1.5e-3),
  and the particle is at rest (h of the last two writes equal to 1e-6);
- 0.1 M: there is no energy barrier (the direct computation has no root):
  the particle must reach the wall, be adsorbed (h/a <= H0) and stay there.

The quick variant starts the particle 0.2 um from the wall and runs 1 s
instead of 8 s; the checks are the same.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure as MplFigure

from pycolloid import models, physics
from pycolloid.results import load_case
from pycolloid.verify.common import (
    CaseJob,
    ExperimentResult,
    Figure,
    Say,
    Table,
    _quiet,
    case_root,
    fmt,
    run_cases,
    scene_data,
)

NAME = "capture"
TITLE = "Colloidal capture: resting separation against the direct computation"
SPEC = "physics.md, Verification: colloidal capture; Equilibrium separation"

VDW = models.VAN_DER_WAALS.active
EDL = models.DOUBLE_LAYER.active
CONCENTRATIONS = {0.1: "100mM", 0.01: "10mM", 0.001: "1mM"}
RTOL = 1e-4  # resting separation against physics.md, Equilibrium separation
STEADY = 1e-6  # last two writes: |dh| / h*
QUICK_GAP = 0.2e-6  # m, surface-to-wall at the start in the quick variant (scenes: 0.5 um)
QUICK_END = 1.0  # s (scenes: 8 s)


def case_name(vdw: str, edl: str, molar: float) -> str:
    return f"capture_{vdw}_{edl}_{CONCENTRATIONS[molar]}"


def direct(scene: dict[str, Any]) -> dict[str, Any]:
    """physics.md, Equilibrium separation for the scene's particle and properties: resting separation (None: no barrier), barrier."""
    p, c, f = scene["particles"], scene["colloidal"], scene["fluid"]
    a = float(p["list"][0]["diameter"]) / 2
    g = float(np.linalg.norm(f["gravity"]))
    kw = {"hamaker": c["hamaker"], "wavelength": c["wavelength"], "concentration": c["concentration"],
          "zeta_p": c["zeta_particle"], "zeta_w": c["zeta_wall"], "valence": c["valence"], "T": c["T"],
          "eps_r": c["eps_r"]}
    vdw, edl = scene["physics"]["van_der_waals"], scene["physics"]["double_layer"]
    h_star = physics.resting_separation(vdw, edl, a, rho_p=p["rho_p"], rho=f["rho"], g=g, **kw)
    barrier = physics.energy_barrier(vdw, edl, a, **kw)
    kT = physics.K_B * float(c["T"])
    return {"radius": a, "h_star": h_star, "barrier_kT": None if barrier is None else barrier[0] / kT,
            "barrier_h": None if barrier is None else barrier[1]}


def settle_time(t: np.ndarray, h: np.ndarray, h_star: float, rtol: float = RTOL) -> float | None:
    """The first write time from which h stays within rtol of h* (None if it never does)."""
    within = np.abs(h - h_star) <= rtol * h_star  # NaN (no h before the first step) is not within
    outside = np.flatnonzero(~within)
    if not outside.size:
        return float(t[0])
    return float(t[outside[-1] + 1]) if outside[-1] + 1 < len(t) else None


def jobs(out_dir: Path, full: bool) -> list[CaseJob]:
    out = []
    for molar in CONCENTRATIONS:
        for vdw in VDW:
            for edl in EDL:
                case = case_name(vdw, edl, molar)
                over: dict[str, Any] = {}
                if not full:
                    data = scene_data(case)
                    particle = dict(data["particles"]["list"][0])
                    pos = list(particle["position"])
                    pos[2] = QUICK_GAP + particle["diameter"] / 2
                    particle["position"] = pos
                    over = {"particles.list": [particle], "run.end_time": QUICK_END}
                out.append(CaseJob(case, scene_data(case, over), case_root(out_dir, NAME, full) / case))
    # Smallest dt (0.01 M) first: the longest runs
    out.sort(key=lambda j: j.scene["run"]["dt"])
    return out


def run(out_dir: str | Path, full: bool = False, workers: int | None = None, say: Say = _quiet,
        resume: bool = False) -> ExperimentResult:
    started = time.perf_counter()
    out_dir = Path(out_dir)
    result = ExperimentResult(NAME, TITLE, SPEC, "full" if full else "quick")
    if not full:
        result.notes.append(f"Quick variant: the particle starts {QUICK_GAP * 1e6:g} µm from the wall (scenes: 0.5 µm) "
                            f"and the run lasts {QUICK_END:g} s (scenes: 8 s).")
    todo = jobs(out_dir, full)
    runs = run_cases(todo, workers, say, resume)
    rows, histories, worst = [], {}, 0.0
    for molar in CONCENTRATIONS:
        for vdw in VDW:
            for edl in EDL:
                case = case_name(vdw, edl, molar)
                job = next(j for j in todo if j.name == case)
                label = f"{vdw} + {edl}, {molar:g} M"
                r = runs[case]
                ref = direct(job.scene)
                if not r.ok:
                    result.check(f"{label}: run", False, r.error, "the run finishes")
                    rows.append([vdw, edl, f"{molar:g}", "run failed", fmt(ref["h_star"], 8), "", "", ""])
                    continue
                res = load_case(job.case_dir)
                frames = [p for p in res if len(p)]
                t = np.array([p.time for p in frames])
                h = np.array([float(p.h[0]) for p in frames])
                ads = np.array([bool(p.adsorbed[0]) for p in frames])
                finite = bool(np.all(np.isfinite(h[1:])))
                histories[case] = (t, h)
                a = ref["radius"]
                H0 = float(job.scene["physics"]["H0"])
                entry: dict[str, Any] = {**ref, "times": t, "h": h, "adsorbed": ads, "dt": job.scene["run"]["dt"],
                                         "concentration": molar, "vdw": vdw, "edl": edl, "wall_time": r.wall_time}
                result.data[case] = entry
                if molar == 0.1:
                    captured = ref["h_star"] is None
                    first = int(np.argmax(ads)) if ads.any() else None
                    stays = first is not None and bool(np.all(ads[first:])) and bool(
                        np.all(h[first:] <= H0 * a * (1 + 1e-9)))
                    entry.update({"captured_at": None if first is None else float(t[first]), "h_final": h[-1]})
                    result.check(f"{label}: no barrier in the direct computation", captured,
                                 "no root" if captured else ref["h_star"], "physics.md, Equilibrium separation: no resting separation")
                    result.check(f"{label}: reaches the wall and stays (adsorbed)", stays and finite,
                                 h[-1], f"h <= H0 a = {H0 * a:g} m and adsorbed from first contact to the end")
                    rows.append([vdw, edl, f"{molar:g}", fmt(h[-1], 3), "no barrier", "—",
                                 "captured" if stays else "NOT captured",
                                 fmt(entry["captured_at"], 4)])
                    continue
                h_star = ref["h_star"]
                if h_star is None:
                    result.check(f"{label}: direct computation", False, None, "physics.md, Equilibrium separation has a resting separation")
                    continue
                err = abs(h[-1] - h_star) / h_star
                steady = abs(h[-1] - h[-2]) / h_star if len(h) > 2 else math.inf
                t_settle = settle_time(t, h, h_star)
                worst = max(worst, err)
                entry.update({"h_final": h[-1], "relative_error": err, "steady": steady, "settled_at": t_settle})
                result.check(f"{label}: resting separation vs physics.md, Equilibrium separation", err <= RTOL and finite and not ads[-1], err,
                             f"<= {RTOL:g} relative, not adsorbed")
                result.check(f"{label}: at rest", steady <= STEADY, steady,
                             f"|h(t_end) - h(t_end - write)| / h* <= {STEADY:g}", required=True)
                rows.append([vdw, edl, f"{molar:g}", fmt(h[-1], 10), fmt(h_star, 10), fmt(err, 2),
                             "at rest" if steady <= STEADY else "moving", fmt(t_settle, 4)])
    result.data["worst_relative_error"] = worst
    result.tables.append(Table(
        "Resting separation h (m): simulated (last write) against the direct computation (physics.md, Equilibrium separation)",
        ["VdW", "EDL", "NaCl [M]", "simulated h", "direct h*", "relative error", "state", "settled / captured at [s]"],
        rows,
        f"Tolerance {RTOL:g} relative at 0.01 and 0.001 M (the thesis reached about 1.5e-3); at 0.1 M there is no "
        "barrier: the particle must reach the wall and be adsorbed (h/a <= H0). dt: 2e-5 s (0.01 M), 1e-3 s "
        "(0.001 M), 1e-4 s (0.1 M), from the scenes.",
    ))
    barrier_rows = [[v, e, f"{c:g}", fmt(result.data[case_name(v, e, c)]["barrier_kT"], 4),
                     fmt(result.data[case_name(v, e, c)]["barrier_h"], 4)]
                    for c in CONCENTRATIONS for v in VDW for e in EDL if case_name(v, e, c) in result.data]
    result.tables.append(Table("DLVO energy barrier (direct computation)", ["VdW", "EDL", "NaCl [M]", "height [kT]",
                                                                           "at h [m]"], barrier_rows))
    if histories:
        result.figures.append(Figure(_plot(histories, result.data, out_dir / "figures" / "capture.png"),
                                     "Separation against time for the 27 runs; dotted: the direct computation h*."))
    result.wall_time = time.perf_counter() - started
    return result


def _plot(histories: dict[str, tuple[np.ndarray, np.ndarray]], data: dict[str, Any], path: Path) -> str:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = MplFigure(figsize=(12, 3.8))
    for k, molar in enumerate(CONCENTRATIONS):
        ax = fig.add_subplot(1, 3, k + 1)
        for vdw in VDW:
            for edl in EDL:
                case = case_name(vdw, edl, molar)
                if case not in histories:
                    continue
                t, h = histories[case]
                ax.plot(t[1:], np.maximum(h[1:], 1e-10) * 1e9, marker=".", ms=3, lw=1, label=f"{vdw} + {edl}")
                h_star = data[case].get("h_star")
                if h_star:
                    ax.axhline(h_star * 1e9, color="0.5", lw=0.6, ls=":")
        ax.set_yscale("log")
        ax.set_title(f"{molar:g} M NaCl" + (" (no barrier: captured)" if molar == 0.1 else ""), fontsize=10)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("h [nm] (floored at 0.1 nm)")
        ax.grid(alpha=0.3, which="both")
        if k == 0:
            ax.legend(fontsize=6)
    fig.suptitle("Colloidal capture (physics.md, Verification: colloidal capture)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return str(path.relative_to(path.parents[1]))
