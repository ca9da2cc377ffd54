"""The self-induced velocity of a two-way coupled point particle: the NumPy twin of colloidalFoam's estimate.

A particle that returns its drag impulse J to its cell disturbs the fluid velocity that it then
interpolates.  On a mesh of cubic cells of side dx the solver's discrete operators are, per Fourier
mode theta (dimensionless wavenumber, theta_i in [-pi, pi]):

- momentum diffusion, compact 7-point Laplacian: Lambda(theta) = sum_i 4 sin^2(theta_i / 2) / dx^2
- pressure projection of the cell velocity, permutation-averaged: a 2/3 (exact) + (1 - a) (1 - sum_i
  sin^2(theta_i) / (3 dx^2 Lambda)) (collocated: central gradient and divergence, compact Laplacian),
  a = PROJECTION_SHARE calibrated on settling in 10^3-40^3 cubes
- implicit Euler in time: a mode decays by 1/(1 + nu Lambda dt) per step.

An impulse J in the cell at t' gives, at a later step, the cell value

    u_own(tau) = J / (rho V) * (2 pi)^-3 Int P_zz e^{-nu Lambda tau} d^3theta

(tau = t - t'), and at a cell corner (the 8 cells around it averaged) the same integrand times
cos((theta_x+theta_y+theta_z)/2) prod_i cos(theta_i / 2).  Grouping the modes by nu Lambda turns the
history into a sum of decaying exponentials (one amplitude vector per rate), each updated once per
time step.  The particle samples its own cell value with its cell-centre interpolation weight w_c
and the corner value with 1 - w_c (cell-point interpolation).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["lattice_spectrum", "mode_weights", "self_induced_history"]

#: Share of the exact projection (2/3) in the collocated one (calibrated; as colloidalFoam)
PROJECTION_SHARE = 0.7
#: Below this dimensionless Lambda dx^2 the spectrum is the continuum one (k^2 = Lambda, P = 2/3 averaged)
CONTINUUM_BELOW = 0.25


def lattice_spectrum(n: int = 96) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Lambda dx^2, own-cell weight, corner weight) of an n^3 midpoint sample of the Brillouin zone.

    The permutation average of the projection replaces P_zz (the stencils are symmetric under axis
    permutations, so the drag direction does not matter).  Sample points
    below CONTINUUM_BELOW are dropped: that part is added in closed form (lattice_cumulative).
    """
    th = (np.arange(n) + 0.5) / n * 2 * math.pi - math.pi
    tx, ty, tz = np.meshgrid(th, th, th, indexing="ij")
    lam = 4 * (np.sin(tx / 2) ** 2 + np.sin(ty / 2) ** 2 + np.sin(tz / 2) ** 2)
    collocated = 1 - (np.sin(tx) ** 2 + np.sin(ty) ** 2 + np.sin(tz) ** 2) / (3 * lam)
    proj = PROJECTION_SHARE * 2.0 / 3.0 + (1 - PROJECTION_SHARE) * collocated
    corner = proj * np.cos((tx + ty + tz) / 2) * np.cos(tx / 2) * np.cos(ty / 2) * np.cos(tz / 2)
    keep = lam >= CONTINUUM_BELOW
    w = 1.0 / n**3
    return lam[keep], proj[keep] * w, corner[keep] * w


def lattice_cumulative(lam_edges: np.ndarray, n: int = 96) -> tuple[np.ndarray, np.ndarray]:
    """Cumulative spectral weight below each Lambda dx^2 in lam_edges: (own cell, corner)."""
    lam, own, corner = lattice_spectrum(n)
    order = np.argsort(lam)
    lam, own, corner = lam[order], np.cumsum(own[order]), np.cumsum(corner[order])
    # Continuum part: (2/3) (2 pi)^-3 (4 pi / 3) Lambda^{3/2}
    def cont(x: np.ndarray) -> np.ndarray:
        return (2.0 / 3.0) * (4 * math.pi / 3) * np.minimum(x, CONTINUUM_BELOW) ** 1.5 / (2 * math.pi) ** 3

    idx = np.searchsorted(lam, lam_edges, side="right")
    own_c = np.where(idx > 0, own[np.maximum(idx - 1, 0)], 0.0) + cont(lam_edges)
    cor_c = np.where(idx > 0, corner[np.maximum(idx - 1, 0)], 0.0) + cont(lam_edges)
    return own_c, cor_c


def mode_weights(rates_dx2: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Weights of modes of dimensionless rates Lambda_j dx^2 on a log ladder of step h: (own, corner)."""
    lo, hi = rates_dx2 * math.exp(-h / 2), rates_dx2 * math.exp(h / 2)
    own_lo, cor_lo = lattice_cumulative(lo)
    own_hi, cor_hi = lattice_cumulative(hi)
    return own_hi - own_lo, cor_hi - cor_lo


def self_induced_history(impulses: np.ndarray, dt: float, nu: float, dx: float, rho: float, w_c: float,
                         n_modes: int = 20, h: float = 1.0) -> np.ndarray:
    """Self-induced velocity seen at the start of each step after impulses[k] (vector, kg m/s) of step k."""
    rates = 12.0 * np.exp(-h * np.arange(n_modes))  # Lambda dx^2 from the top of the spectrum down
    own, corner = mode_weights(rates, h)
    weights = w_c * own + (1 - w_c) * corner
    decay = 1.0 / (1.0 + nu * rates / dx**2 * dt)
    modes = np.zeros((n_modes, 3))
    out = []
    for J in np.asarray(impulses, dtype=float):
        modes = (modes + J) * decay[:, None]
        out.append(weights @ modes / (rho * dx**3))
    return np.array(out)
