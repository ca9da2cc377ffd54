"""pycolloid.physics beyond DLVO: wall hydrodynamics, near-wall diffusion, hydrophobic force, Leveque.

Fast (no solver). The exact Brenner (1961) series is checked against an
independent 50-digit evaluation of the printed formula with the standard
library's decimal; the closed forms the solver uses are checked against the
exact series and the published tables, and the measured maximum errors are
the bounds asserted here (the requirement is 0.5 % and 1 %).
"""

from __future__ import annotations

import math
from decimal import Decimal, localcontext
from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import solve_banded

from pycolloid import figures
from pycolloid import physics as p
from pycolloid.errors import PycolloidError

A_P = 0.5e-6  # 1 um particle
D_INF = p.stokes_einstein(2 * A_P, nu=p.NU_DEFAULT, rho=p.RHO_DEFAULT)
X_RANGE = np.geomspace(1e-3, 1e3, 601)  # h/a of the accuracy requirement


def brenner_decimal(x: float, digits: int = 50) -> float:
    """Brenner's series as printed, in 50-digit decimal arithmetic (no rewriting)."""
    with localcontext() as ctx:
        ctx.prec = digits
        X = Decimal(x)

        def sinh(v: Decimal) -> Decimal:
            e = v.exp()
            return (e - 1 / e) / 2

        alpha = (1 + X + (X * (X + 2)).sqrt()).ln()  # arccosh(1 + x)
        total = Decimal(0)
        n = 1
        while True:
            k = 2 * n + 1
            num = 2 * sinh(k * alpha) + k * sinh(2 * alpha)
            den = 4 * sinh((n + Decimal("0.5")) * alpha) ** 2 - k * k * sinh(alpha) ** 2
            term = Decimal(n * (n + 1)) / ((2 * n - 1) * (2 * n + 3)) * (num / den - 1)
            total += term
            if n > 2 and term < total * Decimal("1e-30"):
                break
            n += 1
        return float(Decimal(4) / 3 * sinh(alpha) * total)


# --- lambda_perp: Brenner's exact series --------------------------------------------------


@pytest.mark.parametrize("x", [1e-4, 1e-3, 0.0123, 0.1, 3 / 7, 1.0, 7.5, 100.0, 1e3, 1e6])
def test_brenner_series_matches_50_digit_evaluation(x: float) -> None:
    # Measured: at most 9.3e-16 (7.5) over these points, i.e. a few ulp of round-off.
    assert p.brenner_series(x) == pytest.approx(brenner_decimal(x), rel=1.5e-15, abs=0)


def test_brenner_series_is_converged() -> None:
    """The adaptive truncation (n <= 24/alpha + 4) leaves a tail below 1e-16 relative."""
    x = np.geomspace(1e-5, 1e5, 41)
    alpha = np.arccosh(1 + x)
    default = np.asarray(p.brenner_series(x))
    for xi, ai, di in zip(x, alpha, default):
        more = float(p.brenner_series(xi, terms=int(4 * (24 / ai + 4))))
        assert abs(di / more - 1) < 1e-16 * 4
    # Truncating early gives less (all terms are positive) and converges upwards.
    partial = [float(p.brenner_series(0.01, terms=t)) for t in (1, 10, 100, 1000)]
    assert partial == sorted(partial) and partial[-1] == pytest.approx(
        float(p.brenner_series(0.01)), rel=1e-15
    )


def test_brenner_series_limits() -> None:
    # Near contact: the lubrication limit a/h within 1 % at h/a = 1e-3 ...
    x = 1e-3
    assert p.brenner_series(x) * x == pytest.approx(1.0, rel=1e-2)
    # ... and the three-term expansion a/h - (1/5) ln(h/a) + 0.97128 (Cox & Brenner 1967) closer in.
    for x in (1e-6, 1e-7):
        assert p.brenner_series(x) == pytest.approx(1 / x - 0.2 * math.log(x) + 0.97128, rel=1e-10)
    # Far away: 1 + (9/8) a/z, the next term (9/8)^2 (a/z)^2 (method of reflections).
    for x in (1e2, 1e3, 1e4):
        r = 1 / (1 + x)
        lam = float(p.brenner_series(x))
        assert abs(lam - (1 + 9 / 8 * r)) < 1.3 * r**2
        assert lam == pytest.approx(1 / (1 - 9 / 8 * r + r**3 / 2), rel=2 * r**4)


def test_brenner_series_no_overflow_far_from_the_wall() -> None:
    x = np.array([1e10, 1e100, 1e300])
    with np.errstate(over="raise", invalid="raise", divide="raise"):
        lam = np.asarray(p.brenner_series(x))
    np.testing.assert_allclose(lam, 1 + 9 / 8 / (1 + x), rtol=1e-15)


def test_brenner_series_input_checks() -> None:
    assert np.asarray(p.brenner_series(np.ones((2, 3)))).shape == (2, 3)
    assert isinstance(p.brenner_series(1.0), np.float64)
    for bad in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(PycolloidError, match="h/a"):
            p.brenner_series(bad)
    for terms in (0, 2.5, True):
        with pytest.raises(PycolloidError, match="terms"):
            p.brenner_series(1.0, terms=terms)  # type: ignore[arg-type]


# --- lambda_perp: the closed form of the solver -------------------------------------------


def test_wall_drag_normal_within_issue_tolerance_of_the_series() -> None:
    err = np.abs(np.asarray(p.wall_drag_normal(X_RANGE)) / np.asarray(p.brenner_series(X_RANGE)) - 1)
    assert err.max() < 5e-3
    assert err.max() < 3e-5  # measured 2.64e-5 (at h/a = 0.97)
    # Both asymptotes are exact, so it stays accurate outside the fitted range.
    for x in (1e-7, 1e-6, 1e6):
        assert p.wall_drag_normal(x) == pytest.approx(p.brenner_series(x), rel=1e-11)


def test_bevan_prieve_form_misses_half_a_percent() -> None:
    """Why wall_drag_normal is a fit: (6x^2 + 9x + 2)/(6x^2 + 2x) is off by 0.70 %."""
    x = X_RANGE
    bp = (6 * x**2 + 9 * x + 2) / (6 * x**2 + 2 * x)
    err = np.abs(bp / np.asarray(p.brenner_series(x)) - 1)
    assert 6.5e-3 < err.max() < 7.5e-3


def test_wall_drag_normal_derivative() -> None:
    x = np.geomspace(1e-3, 1e3, 121)
    d = 1e-4 * x
    analytic = np.asarray(p.wall_drag_normal_derivative(x))
    def f(v: np.ndarray) -> np.ndarray:
        return np.asarray(p.wall_drag_normal(v))

    fd_fit = (f(x - 2 * d) - 8 * f(x - d) + 8 * f(x + d) - f(x + 2 * d)) / (12 * d)
    np.testing.assert_allclose(analytic, fd_fit, rtol=1e-8)
    # Against the exact series' slope: measured 1.5e-4 (at h/a = 1.8).
    d = 1e-5 * x
    fd_series = (np.asarray(p.brenner_series(x + d)) - np.asarray(p.brenner_series(x - d))) / (2 * d)
    np.testing.assert_allclose(analytic, fd_series, rtol=3e-4)
    assert np.all(analytic < 0)


# --- lambda_par and the shear-flow factor (Goldman, Cox & Brenner 1967) ------------------

#: O'Neill's (1964) exact lambda_par away from GCB's table, as evaluated for
#: GCB_PARALLEL_TABLE (bispherical series summed to convergence).
ONEILL_EXTRA = [
    (1e-6, 8.322568809628896),
    (1e-4, 5.866675390167265),
    (1e-3, 4.6400381652092655),
    (1e-2, 3.422532966365638),
    (0.1, 2.264303035388028),
    (1.0, 1.382752382411224),
    (3.0, 1.1619560820699808),
    (30.0, 1.0184763398954542),
]


def test_wall_drag_parallel_reproduces_tabulated_values() -> None:
    table = np.array(p.GCB_PARALLEL_TABLE)
    err = np.abs(np.asarray(p.wall_drag_parallel(table[:, 0])) / table[:, 1] - 1)
    assert err.max() < 1e-2
    assert err.max() < 3e-4  # measured 2.4e-4
    extra = np.array(ONEILL_EXTRA)
    err = np.abs(np.asarray(p.wall_drag_parallel(extra[:, 0])) / extra[:, 1] - 1)
    assert err.max() < 3e-4  # measured 2.8e-4 over 1e-3..1e3 (dense), 5.6e-7 at 1e-6


def test_wall_drag_parallel_blends_near_and_far_fields() -> None:
    # Near: the exact lubrication constant 0.9543; GCB's printed 0.9588 is 0.1 % off at 1e-3.
    for x in (1e-7, 1e-6):
        assert p.wall_drag_parallel(x) == pytest.approx(p.gcb_parallel_lubrication(x, 0.9543), rel=1e-6)
    assert p.gcb_parallel_lubrication(1e-3) / 4.6400381652092655 - 1 == pytest.approx(0.001, abs=5e-4)
    # Far: Faxen's series, itself within 1e-4 of the exact values for h/a > 2.7.
    for x in (1e2, 1e3, 1e4):  # the fit's own error there: 2.3e-6 at h/a = 100
        assert p.wall_drag_parallel(x) == pytest.approx(p.faxen_parallel(x), rel=1e-5)
    table = np.array(p.GCB_PARALLEL_TABLE)[:2]
    np.testing.assert_allclose(p.faxen_parallel(table[:, 0]), table[:, 1], rtol=1e-4)
    lam = np.asarray(p.wall_drag_parallel(np.geomspace(1e-6, 1e6, 500)))
    assert np.all(np.diff(lam) < 0) and np.all(lam > 1)
    # Smaller than the normal correction everywhere.
    assert np.all(np.asarray(p.wall_drag_parallel(X_RANGE)) < np.asarray(p.wall_drag_normal(X_RANGE)))


def test_wall_shear_force_factor_reproduces_gcb_table() -> None:
    table = np.array(p.GCB_SHEAR_TABLE)
    f = np.asarray(p.wall_shear_force_factor(table[:, 0] - 1))
    err = np.abs(f / table[:, 1] - 1)
    assert err.max() < 1e-2
    assert err.max() < 3e-4  # measured 2.2e-4
    assert p.wall_shear_force_factor(0.0) == pytest.approx(1.7005, rel=1e-15)
    for x in (1e3, 1e4):  # far field 1 + (9/16) a/z
        r = 1 / (1 + x)
        assert abs(p.wall_shear_force_factor(x) - (1 + 9 / 16 * r)) < 0.4 * r**2
    f = np.asarray(p.wall_shear_force_factor(np.geomspace(1e-6, 1e6, 500)))
    assert np.all(np.diff(f) < 0) and np.all((f > 1) & (f < 1.7005))
    with pytest.raises(PycolloidError, match=">= 0"):
        p.wall_shear_force_factor(-1e-3)


# --- Brownian motion near a wall ------------------------------------------------------------


def test_stokes_einstein() -> None:
    mu = p.NU_DEFAULT * p.RHO_DEFAULT
    expected = p.K_B * p.T_DEFAULT / (3 * math.pi * mu * 1e-6)
    assert p.stokes_einstein(1e-6, mu) == pytest.approx(expected, rel=1e-15)
    assert p.stokes_einstein(1e-6, nu=p.NU_DEFAULT, rho=p.RHO_DEFAULT) == pytest.approx(expected, rel=1e-15)
    assert p.stokes_einstein(1e-6, mu) == pytest.approx(4.853e-13, rel=1e-3)
    assert p.stokes_einstein(1e-6, mu, T=2 * p.T_DEFAULT) == pytest.approx(2 * expected, rel=1e-15)
    with pytest.raises(PycolloidError, match="neither"):
        p.stokes_einstein(1e-6)
    with pytest.raises(PycolloidError, match="not both"):
        p.stokes_einstein(1e-6, mu, nu=1e-6, rho=1000.0)
    with pytest.raises(PycolloidError, match="d must be"):
        p.stokes_einstein(0.0, mu)


def test_wall_diffusivities_and_drift() -> None:
    h = np.geomspace(1e-3, 1e3, 81) * A_P
    d_perp, d_par = (np.asarray(v) for v in p.wall_diffusivities(h, A_P, D_INF))
    np.testing.assert_allclose(d_perp, D_INF / np.asarray(p.wall_drag_normal(h / A_P)), rtol=1e-15)
    np.testing.assert_allclose(d_par, D_INF / np.asarray(p.wall_drag_parallel(h / A_P)), rtol=1e-15)
    assert np.all(d_perp < d_par) and np.all(d_par < D_INF)
    drift = np.asarray(p.wall_diffusivity_drift(h, A_P, D_INF))
    dh = 1e-6 * h
    fd = (
        np.asarray(p.wall_diffusivities(h + dh, A_P, D_INF)[0])
        - np.asarray(p.wall_diffusivities(h - dh, A_P, D_INF)[0])
    ) / (2 * dh)
    np.testing.assert_allclose(drift, fd, rtol=1e-7)
    assert np.all(drift > 0)  # diffusion speeds up away from the wall
    # Near contact D_perp ~ D_inf h/a, so the drift tends to D_inf/a.
    assert p.wall_diffusivity_drift(1e-9 * A_P, A_P, D_INF) == pytest.approx(D_INF / A_P, rel=1e-6)


def test_barometric_distribution() -> None:
    ell = p.sedimentation_length(A_P)
    weight = p.particle_weight(A_P, p.RHO_P_DEFAULT, p.RHO_DEFAULT, p.G_DEFAULT)
    assert ell == pytest.approx(p.K_B * p.T_DEFAULT / weight, rel=1e-15)
    assert ell == pytest.approx(16.03e-6, rel=1e-3)
    H = 5 * ell
    z = np.linspace(0, H, 20001)
    pdf = np.asarray(p.barometric_distribution(z, H, A_P))
    assert np.trapezoid(pdf, z) == pytest.approx(1.0, rel=1e-8)
    assert pdf[0] / pdf[-1] == pytest.approx(math.exp(5.0), rel=1e-12)
    cdf = np.asarray(p.barometric_cdf(z, H, A_P))
    assert cdf[0] == 0.0 and cdf[-1] == pytest.approx(1.0, rel=1e-15)
    np.testing.assert_allclose(np.gradient(cdf, z), pdf, rtol=1e-3)
    assert (
        p.barometric_distribution(-1e-9, H, A_P) == 0.0 and p.barometric_distribution(1.01 * H, H, A_P) == 0.0
    )
    # A light sphere is the mirror image; a neutrally buoyant one is uniform.
    light = np.asarray(p.barometric_distribution(z, H, A_P, rho_p=950.0))
    np.testing.assert_allclose(light, pdf[::-1], rtol=1e-10)
    np.testing.assert_allclose(
        np.asarray(p.barometric_cdf(z, H, A_P, rho_p=950.0)), 1 - cdf[::-1], atol=1e-12
    )
    np.testing.assert_allclose(np.asarray(p.barometric_distribution(z, H, A_P, rho_p=1000.0)), 1 / H)
    # Boxes thousands of decay lengths tall: no overflow.
    with np.errstate(over="raise", invalid="raise", divide="raise"):
        tall = np.asarray(p.barometric_distribution(np.array([0.0, 1e4 * ell]), 1e4 * ell, A_P, rho_p=950.0))
    assert np.all(np.isfinite(tall)) and tall[1] == pytest.approx(1 / ell, rel=1e-10)


# --- hydrophobic force (Eqs. 4.39-4.41) -------------------------------------------------

HYDROPHOBIC = {
    "exponential": {"C0": -0.14, "D0": 1.0e-9},
    "powerLaw": {"K": 1e-19},
    "doubleExponential": {"C1": -0.05, "D1": 1.0e-9, "C2": -0.005, "D2": 10e-9},
}
H_NM = np.geomspace(0.01e-9, 200e-9, 161)


@pytest.mark.parametrize("model", list(HYDROPHOBIC))
def test_hydrophobic_force_attractive_finite_and_gradient_of_energy(model: str) -> None:
    kw = HYDROPHOBIC[model]
    f = np.asarray(p.hydrophobic_force(model, H_NM, A_P, **kw))
    assert np.all(np.isfinite(f)) and np.all(f < 0)  # attractive with these constants
    assert np.all(np.diff(np.abs(f)) < 0)  # weakens with distance
    d = 1e-5 * np.minimum(H_NM, 1e-9)  # well below every decay length
    def v(h: np.ndarray) -> np.ndarray:
        return np.asarray(p.hydrophobic_energy(model, h, A_P, **kw))

    fd = -(v(H_NM + d) - v(H_NM - d)) / (2 * d)
    np.testing.assert_allclose(fd, f, rtol=1e-8)
    # Positive constants make it repulsive: the sign convention of every force here.
    flipped = {k: (-c if k[0] in "CK" else c) for k, c in kw.items()}
    np.testing.assert_allclose(np.asarray(p.hydrophobic_force(model, H_NM, A_P, **flipped)), -f)


def test_hydrophobic_force_values() -> None:
    h = 2e-9
    assert p.hydrophobic_force("exponential", h, A_P, C0=-0.14, D0=1e-9) == pytest.approx(
        A_P * -0.14 * math.exp(-2.0), rel=1e-15
    )
    assert p.hydrophobic_force("powerLaw", h, A_P, K=1e-19) == pytest.approx(
        -A_P * 1e-19 / (6 * h**2), rel=1e-15
    )
    # powerLaw with K = A is the non-retarded Van der Waals sphere-plate force.
    assert p.hydrophobic_force("powerLaw", h, A_P, K=p.HAMAKER_DEFAULT) == pytest.approx(
        p.vdw_force("Gregory", h, A_P, wavelength=1e30), rel=1e-12
    )
    assert p.hydrophobic_force("exponential", 1e-15, A_P, C0=-0.14, D0=1e-9) == pytest.approx(
        -0.14 * A_P, rel=1e-5
    )
    np.testing.assert_array_equal(p.hydrophobic_force("none", H_NM, A_P), 0.0)


def test_hydrophobic_force_errors() -> None:
    with pytest.raises(PycolloidError, match="accepted: none, exponential, powerLaw, doubleExponential"):
        p.hydrophobic_force("Yoon", 1e-9, A_P, K=1e-19)
    with pytest.raises(PycolloidError, match="missing: D0"):
        p.hydrophobic_force("exponential", 1e-9, A_P, C0=-0.1)
    with pytest.raises(PycolloidError, match="D2 must be"):
        p.hydrophobic_force("doubleExponential", 1e-9, A_P, C1=-0.1, D1=1e-9, C2=-0.01, D2=-1e-9)
    with pytest.raises(PycolloidError, match="separation"):
        p.hydrophobic_force("powerLaw", 0.0, A_P, K=1e-19)


# --- Leveque deposition flux ---------------------------------------------------------------


def test_leveque_constant_and_scaling() -> None:
    assert p.LEVEQUE_CONSTANT == pytest.approx(0.5384, abs=5e-5)
    j = p.leveque_flux(1e-3, 1e15, D_INF, 20.0)
    assert j == pytest.approx(
        p.LEVEQUE_CONSTANT * 1e15 * D_INF ** (2 / 3) * 20.0 ** (1 / 3) * 1e-3 ** (-1 / 3)
    )
    assert p.leveque_flux(8e-3, 1e15, D_INF, 20.0) / j == pytest.approx(0.5, rel=1e-14)  # x^(-1/3)
    assert p.leveque_flux(1e-3, 1e15, 8 * D_INF, 20.0) / j == pytest.approx(4.0, rel=1e-14)  # D^(2/3)
    assert p.leveque_flux(1e-3, 1e15, D_INF, 160.0) / j == pytest.approx(2.0, rel=1e-14)  # gamma^(1/3)
    assert p.leveque_flux(1e-3, 3e15, D_INF, 20.0) / j == pytest.approx(3.0, rel=1e-14)
    with pytest.raises(PycolloidError, match="leading edge"):
        p.leveque_flux(0.0, 1e15, D_INF, 20.0)


def test_leveque_flux_solves_the_convective_diffusion_problem() -> None:
    """March y dn/dx = d2n/dy2 (gamma = D = 1) from n = 1 at x = 0, n(0) = 0: flux at x = 1."""
    Y, N = 12.0, 600  # the layer is 9^(1/3) = 2.08 thick at x = 1
    dy = Y / N
    y = np.linspace(0, Y, N + 1)[1:-1]
    n = np.ones_like(y)
    x = 0.0
    for xn in np.geomspace(1e-6, 1.0, 400):  # implicit Euler, fine steps near the leading edge
        r = (xn - x) / (y * dy * dy)
        ab = np.zeros((3, y.size))
        ab[0, 1:], ab[1], ab[2, :-1] = -r[:-1], 1 + 2 * r, -r[1:]
        rhs = n.copy()
        rhs[-1] += r[-1]
        n, x = solve_banded((1, 1), ab, rhs), xn
    flux = (4 * n[0] - n[1]) / (2 * dy)  # dn/dy at the wall, second order, n(0) = 0
    assert flux == pytest.approx(p.leveque_flux(1.0, 1.0, 1.0, 1.0), rel=1e-2)  # measured 0.4 %
    assert p.leveque_thickness(1.0, 1.0, 1.0) == pytest.approx(9 ** (1 / 3), rel=1e-15)


def test_poiseuille_wall_shear_rate_and_peclet() -> None:
    U, G = 2e-3, 0.3e-3
    y = np.linspace(0, G, 3001)
    u = 6 * U * (y / G) * (1 - y / G)
    assert np.trapezoid(u, y) / G == pytest.approx(U, rel=1e-6)
    assert p.poiseuille_wall_shear_rate(U, G) == pytest.approx((u[1] - u[0]) / (y[1] - y[0]), rel=1e-3)
    assert p.poiseuille_wall_shear_rate(U, G) == pytest.approx(6 * U / G, rel=1e-15)
    gamma, x = p.poiseuille_wall_shear_rate(U, G), 1e-3
    pe = p.leveque_peclet(x, D_INF, gamma)
    assert pe == pytest.approx(gamma * x**2 / D_INF, rel=1e-15)
    assert p.leveque_thickness(x, D_INF, gamma) / x == pytest.approx((9 / pe) ** (1 / 3), rel=1e-12)


# --- figure ---------------------------------------------------------------------------------


def test_plot_wall_hydrodynamics(tmp_path: Path) -> None:
    path = figures.plot_wall_hydrodynamics(tmp_path / "report")
    assert path == tmp_path / "report" / "wall_hydrodynamics.png"
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
