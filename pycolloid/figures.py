"""Force and energy curves of the DLVO models, like the thesis's Figs 4.1, 4.2, 4.4 and 4.5.

A 1 um polystyrene latex sphere near a silica/glass wall in NaCl, with the
properties of physics.md, Material properties. Uses matplotlib's Agg canvas directly (no pyplot state,
no display needed).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from pycolloid import models, physics

# Every model of the registry (pycolloid.models) is drawn, in its order
_EDL_STYLE = dict(zip(models.DOUBLE_LAYER.active, ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"),
                      strict=False))
_VDW_STYLE = dict(zip(models.VAN_DER_WAALS.active, ("-", "--", ":", "-."), strict=False))
_EDL_LABEL = {m.name: m.title for m in models.DOUBLE_LAYER.models}


def _new_axes(title: str, ylabel: str) -> tuple[Figure, Axes]:
    fig = Figure(figsize=(6.4, 5.2), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.set_xscale("log")
    ax.set_xlabel("separation h [nm]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    return fig, ax


def _save(fig: Figure, path: Path, dpi: int) -> Path:
    fig.savefig(path, dpi=dpi)
    return path


def plot_force_curves(
    out_dir: str | Path,
    *,
    concentration: float = 0.01,
    radius: float = physics.RADIUS_DEFAULT,
    dpi: int = 120,
) -> list[Path]:
    """Write four PNGs of the wall-particle DLVO models and return their paths.

    1. Van der Waals forces (Eqs. 4.21, 4.25, 4.27), 2. double-layer forces
    (Eqs. 4.33, 4.36, 4.38), 3. total energies in k_B T for the nine model
    pairs, 4. net force including gravity (physics.md, Equilibrium separation) with the resting
    separations marked. The properties of physics.md, Material properties; zeta potentials from its table.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    zp, zw = physics.zeta_potentials(concentration)
    a = radius
    h = np.geomspace(0.1e-9, 1e-6, 600)
    h_nm = h * 1e9
    kT = physics.K_B * physics.T_DEFAULT
    case = f"d = {2 * a * 1e6:g} um latex sphere, glass wall, {concentration:g} M NaCl"
    paths: list[Path] = []

    fig, ax = _new_axes(f"Van der Waals force\n{case}", "attractive force -F [N]")
    for vdw, ls in _VDW_STYLE.items():
        ax.plot(h_nm, -np.asarray(physics.vdw_force(vdw, h, a)), "k" + ls, label=vdw)
    ax.set_yscale("log")
    ax.axvline(physics.WAVELENGTH_DEFAULT / (4 * np.pi) * 1e9, color="0.6", lw=0.8)
    ax.legend(title=r"lower validity of Czarnecki: $\lambda/4\pi$ (grey)", title_fontsize=8)
    paths.append(_save(fig, out / "vdw_forces.png", dpi))

    fig, ax = _new_axes(f"Double-layer force\n{case}", "|F| [N]")
    top = 0.0
    for edl, color in _EDL_STYLE.items():
        f = np.asarray(physics.edl_force(edl, h, a, concentration, zp, zw))
        top = max(top, float(np.max(np.abs(f))))
        ax.plot(h_nm, np.where(f > 0, f, np.nan), color=color, label=f"{_EDL_LABEL[edl]} (repulsive)")
        if np.any(f < 0):
            ax.plot(
                h_nm,
                np.where(f < 0, -f, np.nan),
                color=color,
                ls="--",
                label=f"{_EDL_LABEL[edl]} (attractive)",
            )
    ax.set_yscale("log")
    ax.set_ylim(1e-18, 3.0 * top)
    ax.legend()
    paths.append(_save(fig, out / "edl_forces.png", dpi))

    fig, ax = _new_axes(f"Total DLVO energy\n{case}", r"energy V [$k_B T$]")
    peak = 0.0
    for edl, color in _EDL_STYLE.items():
        for vdw, ls in _VDW_STYLE.items():
            v = np.asarray(physics.colloidal_energy(vdw, edl, h, a, concentration=concentration)) / kT
            ax.plot(h_nm, v, color=color, ls=ls, lw=1.2, label=f"{vdw} + {_EDL_LABEL[edl]}")
            barrier = physics.energy_barrier(vdw, edl, a, concentration=concentration)
            if barrier is not None:
                peak = max(peak, barrier[0] / kT)
    ax.set_ylim(-max(10.0, 0.3 * peak), max(10.0, 1.15 * peak))
    ax.axhline(0.0, color="k", lw=0.6)
    fig.legend(loc="outside lower center", fontsize=7, ncol=3)
    paths.append(_save(fig, out / "dlvo_energies.png", dpi))

    weight = physics.particle_weight(a, physics.RHO_P_DEFAULT, physics.RHO_DEFAULT, physics.G_DEFAULT)
    fig, ax = _new_axes(
        f"Net force with gravity, weight W = {weight:.3g} N\n{case}",
        "(F - W) / W  (away from the wall > 0)",
    )
    for edl, color in _EDL_STYLE.items():
        for vdw, ls in _VDW_STYLE.items():
            f = np.asarray(physics.colloidal_force(vdw, edl, h, a, concentration=concentration))
            ax.plot(
                h_nm, (f - weight) / weight, color=color, ls=ls, lw=1.2, label=f"{vdw} + {_EDL_LABEL[edl]}"
            )
            h_rest = physics.resting_separation(vdw, edl, a, concentration=concentration)
            if h_rest is not None:
                ax.plot([h_rest * 1e9], [0.0], "o", color=color, ms=4)
    ax.set_yscale("symlog", linthresh=1.0)
    ax.axhline(0.0, color="k", lw=0.6)
    fig.legend(loc="outside lower center", fontsize=7, ncol=3)
    paths.append(_save(fig, out / "net_force.png", dpi))
    return paths


def plot_wall_hydrodynamics(out_dir: str | Path, *, dpi: int = 120) -> Path:
    """Write wall_hydrodynamics.png: the wall corrections of the drag against h/a, and their errors.

    Top: lambda_perp (Brenner's 1961 exact series and the solver's closed form),
    lambda_par (closed form, O'Neill's exact values at GCB 1967's table points,
    the GCB lubrication limit and Faxen's series) and the shear-flow factor f*
    with GCB's Part II table, log-log over 1e-3 <= h/a <= 1e3. Bottom: the
    relative errors of the closed forms, with that of Bevan & Prieve (2000).
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    x = np.geomspace(1e-3, 1e3, 400)
    perp = np.asarray(physics.brenner_series(x))
    perp_fit = np.asarray(physics.wall_drag_normal(x))
    par = np.asarray(physics.wall_drag_parallel(x))
    shear = np.asarray(physics.wall_shear_force_factor(x))
    par_tab = np.array(physics.GCB_PARALLEL_TABLE)
    shear_tab = np.array(physics.GCB_SHEAR_TABLE)[:-1]  # the contact point has h/a = 0
    shear_tab[:, 0] -= 1.0  # z/a -> h/a

    fig = Figure(figsize=(6.4, 7.6), layout="constrained")
    FigureCanvasAgg(fig)
    ax, err = fig.subplots(2, 1, sharex=True, height_ratios=(2.2, 1.0))
    ax.loglog(x, perp, color="tab:blue", lw=2.2, alpha=0.45, label=r"$\lambda_\perp$ Brenner (1961) series")
    ax.loglog(x, perp_fit, color="tab:blue", ls="--", lw=1.0, label=r"$\lambda_\perp$ closed form (solver)")
    ax.loglog(x, 1.0 / x, color="tab:blue", ls=":", lw=0.8, label=r"lubrication $a/h$")
    ax.loglog(x, par, color="tab:orange", lw=1.2, label=r"$\lambda_\parallel$ closed form (solver)")
    ax.loglog(
        par_tab[:, 0],
        par_tab[:, 1],
        "o",
        color="tab:orange",
        ms=4,
        mfc="none",
        label=r"$\lambda_\parallel$ O'Neill (1964) at GCB (1967) points",
    )
    near = x < 0.3
    ax.loglog(
        x[near],
        np.asarray(physics.gcb_parallel_lubrication(x[near])),
        color="tab:orange",
        ls=":",
        lw=0.8,
        label=r"GCB $-\frac{8}{15}\ln(h/a) + 0.9588$",
    )
    far = x > 0.3
    ax.loglog(
        x[far],
        np.asarray(physics.faxen_parallel(x[far])),
        color="tab:orange",
        ls="-.",
        lw=0.8,
        label="Faxen series",
    )
    ax.loglog(x, shear, color="tab:green", lw=1.2, label=r"shear-flow force factor $f^*$ (fit)")
    ax.loglog(
        shear_tab[:, 0],
        shear_tab[:, 1],
        "s",
        color="tab:green",
        ms=4,
        mfc="none",
        label="$f^*$ GCB (1967, Part II) table",
    )
    ax.set_ylim(0.9, 2e3)
    ax.set_ylabel(r"drag / Stokes drag  $\lambda$")
    ax.set_title("Hydrodynamic wall corrections of a sphere near a plane wall", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)

    bp = (6 * x**2 + 9 * x + 2) / (6 * x**2 + 2 * x)
    err.loglog(
        x, np.abs(perp_fit / perp - 1), color="tab:blue", label=r"$\lambda_\perp$ closed form vs series"
    )
    err.loglog(
        x, np.abs(bp / perp - 1), color="0.5", ls="--", lw=0.9, label=r"Bevan & Prieve (2000) $\lambda_\perp$"
    )
    err.loglog(
        par_tab[:, 0],
        np.abs(np.asarray(physics.wall_drag_parallel(par_tab[:, 0])) / par_tab[:, 1] - 1),
        "o",
        color="tab:orange",
        ms=4,
        label=r"$\lambda_\parallel$ vs O'Neill/GCB values",
    )
    err.loglog(
        shear_tab[:, 0],
        np.abs(np.asarray(physics.wall_shear_force_factor(shear_tab[:, 0])) / shear_tab[:, 1] - 1),
        "s",
        color="tab:green",
        ms=4,
        label=r"$f^*$ vs GCB table",
    )
    err.axhline(5e-3, color="k", lw=0.7, ls=":")
    err.text(1.2e-3, 5.6e-3, "Required: 0.5 %", fontsize=7)
    err.set_ylim(1e-7, 3e-2)
    err.set_xlabel("gap over radius  h/a")
    err.set_ylabel("relative error")
    err.grid(True, which="both", alpha=0.3)
    err.legend(fontsize=7, loc="lower right")
    return _save(fig, out / "wall_hydrodynamics.png", dpi)
