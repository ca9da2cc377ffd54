"""Pycolloid.physics against docs/physics.md: identities, reference values, high-precision numerics.

Fast (no solver). High-precision references use the standard library's
decimal/fractions, independently of the exponential forms under test.
"""

from __future__ import annotations

import math
from decimal import Decimal, localcontext
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from pycolloid import physics as p
from pycolloid.errors import PycolloidError

A_P = 0.5e-6  # 1 um particle
VDW = ("Gregory", "SchenkelKitchener", "Czarnecki")
EDL = ("constantCharge", "constantPotential", "LSA")
PAIRS = [(v, e) for v in VDW for e in EDL]
H = np.geomspace(0.1e-9, 10e-6, 241)  # 0.1 nm .. 10 um


def minus_derivative(f, h: np.ndarray) -> np.ndarray:
    """-dV/dh by the 4-point central stencil with relative step 1e-5."""
    d = 1e-5 * h
    return -(f(h - 2 * d) - 8 * f(h - d) + 8 * f(h + d) - f(h + 2 * d)) / (12 * d)


# --- forces are -dV/dh of their energies --------------------------------------------


@pytest.mark.parametrize("model", VDW)
def test_vdw_force_is_minus_energy_gradient(model: str) -> None:
    fd = minus_derivative(lambda x: p.vdw_energy(model, x, A_P), H)
    f = p.vdw_force(model, H, A_P)
    assert np.all(f < 0)
    np.testing.assert_allclose(fd, f, rtol=1e-6, atol=0)


@pytest.mark.parametrize("model", ["Gregory", "SchenkelKitchener"])
def test_vdw_sphere_sphere_force_is_minus_energy_gradient(model: str) -> None:
    fd = minus_derivative(lambda x: p.vdw_energy_sphere_sphere(model, x, A_P, 2 * A_P), H)
    np.testing.assert_allclose(fd, p.vdw_force_sphere_sphere(model, H, A_P, 2 * A_P), rtol=1e-6, atol=0)


@pytest.mark.parametrize("concentration", [0.01, 0.001])
@pytest.mark.parametrize("model", EDL)
def test_edl_force_is_minus_energy_gradient(model: str, concentration: float) -> None:
    zp, zw = p.zeta_potentials(concentration)
    args = (A_P, concentration, zp, zw)
    fd = minus_derivative(lambda x: p.edl_energy(model, x, *args), H)
    f = np.asarray(p.edl_force(model, H, *args))
    # Scale of the individual terms (constant potential changes sign at small h).
    scale = np.abs(f) + np.abs(p.edl_force("constantCharge", H, *args))
    live = scale > 1e-250  # below that the values are denormal or zero
    assert live.sum() > 50
    assert np.all(np.abs(fd - f)[live] <= 1e-6 * scale[live])
    assert np.all(np.abs(f[~live]) < 1e-250) and np.all(np.abs(fd[~live]) < 1e-250)


def test_energies_vanish_far_away() -> None:
    far = 10e-6
    for m in VDW:
        assert abs(p.vdw_energy(m, far, A_P)) < 1e-5 * abs(p.vdw_energy(m, 1e-9, A_P))
    zp, zw = p.zeta_potentials(0.01)
    for m in EDL:
        assert p.edl_energy(m, far, A_P, 0.01, zp, zw) == 0.0


# --- reference values ----------------------------------------------------------------


def test_stokes_terminal_velocity() -> None:
    u = p.stokes_terminal_velocity(1e-6, 2650, 1050, 0.9e-6, 9.81)
    assert u == pytest.approx(0.922751e-6, rel=1e-6)


def test_debye_length() -> None:
    assert p.debye_length(0.01) == pytest.approx(3.04e-9, abs=0.01e-9)
    assert p.debye_length(0.001) == pytest.approx(math.sqrt(10) * p.debye_length(0.01), rel=1e-14)
    assert p.debye_length(0.01, valence=2) == pytest.approx(p.debye_length(0.01) / 2, rel=1e-14)


def test_reduced_potential() -> None:
    assert p.reduced_potential(p.K_B * 298.15 / p.E_CHARGE) == pytest.approx(1.0, rel=1e-15)


def test_drag() -> None:
    assert p.schiller_naumann(0.01) == 1.0
    assert p.schiller_naumann(1.0) == pytest.approx(1.15)
    d, nu, rho, rho_p = 1e-6, 0.9e-6, 1050.0, 2650.0
    m = rho_p * math.pi * d**3 / 6
    # Re -> 0: m Dc = 3 pi mu d (Stokes).
    assert m * p.drag_coefficient(d, nu, rho, rho_p, 0.0) == pytest.approx(3 * math.pi * nu * rho * d)
    assert p.reynolds(-2.0, d, nu) == pytest.approx(2.0 * d / nu)
    assert p.particle_relaxation_time(d, rho_p, rho, nu) == pytest.approx(rho_p * d**2 / (18 * rho * nu))
    # Implicit update (4.7): large dt lands on the terminal velocity (6.4).
    g = np.array([0.0, 0.0, -9.81])
    dc = float(p.drag_coefficient(d, nu, rho, rho_p))
    u = p.implicit_velocity_update(np.zeros(3), 1e6, dc, np.zeros(3), p.net_gravity(g, rho, rho_p))
    assert u[2] == pytest.approx(-p.stokes_terminal_velocity(d, rho_p, rho, nu, 9.81), rel=1e-9)
    # Per-particle Dc broadcasts against (N, 3) velocities.
    uu = p.implicit_velocity_update(np.ones((2, 3)), 1e-3, np.array([dc, 2 * dc])[:, None], 0.0, 0.0)
    assert uu.shape == (2, 3)


def test_double_layer_ordering_at_small_separation() -> None:
    """Like-charged surfaces, kappa h <= 1: constant charge >= LSA >= constant potential."""
    zp, zw = p.zeta_potentials(0.01)
    h = np.geomspace(1e-4, 1.0, 50) / p.debye_kappa(0.01)
    cc, cp, lsa = (np.asarray(p.edl_force(m, h, A_P, 0.01, zp, zw)) for m in EDL)
    assert np.all(cc >= lsa) and np.all(lsa >= cp)
    assert cp[0] < 0  # unequal potentials: constant potential turns attractive as h -> 0


# --- high-precision numerics (physics.md, Electric double layer) ----------------------------------------------


def _decimal_edl(model: str, x: float, c: float, zp: float, zw: float, a: float) -> tuple[Decimal, Decimal]:
    """Force and energy at h = x/kappa by the textbook hyperbolic formulas in 400 digits."""
    with localcontext() as ctx:
        ctx.prec = 400
        D = Decimal
        kT = D(p.K_B) * D(p.T_DEFAULT)
        n = 1000 * D(c) * D(p.N_A)
        kappa = (2 * D(p.E_CHARGE) ** 2 * n / (D(p.EPS_R_DEFAULT) * D(p.EPS0) * kT)).sqrt()
        h = D(x / p.debye_kappa(c))
        X = kappa * h
        yp, yw = D(p.E_CHARGE) * D(zp) / kT, D(p.E_CHARGE) * D(zw) / kT
        pi = D(
            "3.14159265358979323846264338327950288419716939937510582097494459230781640628620899862803482534211706798"
        )
        ex, emx = X.exp(), (-X).exp()
        sinh, coth = (ex - emx) / 2, (ex + emx) / (ex - emx)
        fpre, vpre = 2 * pi * D(a) * n * kT / kappa, 2 * pi * D(a) * n * kT / kappa**2
        if model == "LSA":

            def tanh(y: Decimal) -> Decimal:
                return ((2 * y).exp() - 1) / ((2 * y).exp() + 1)

            g = 64 * tanh(yp / 4) * tanh(yw / 4)
            return fpre * g * emx, vpre * g * emx
        s = 1 if model == "constantCharge" else -1
        f = s * (yp**2 + yw**2) * (coth - 1) + 2 * yp * yw / sinh
        v = -s * (yp**2 + yw**2) * (1 - (-2 * X).exp()).ln() + 2 * yp * yw * ((1 + emx) / (1 - emx)).ln()
        return fpre * f, vpre * v


@pytest.mark.parametrize("model", EDL)
def test_edl_matches_high_precision_reference(model: str) -> None:
    c = 0.001
    zp, zw = p.zeta_potentials(c)
    for x in (1e-6, 1e-3, 0.1, 1.0, 10.0, 50.0, 300.0):
        h = x / p.debye_kappa(c)
        f_ref, v_ref = _decimal_edl(model, x, c, zp, zw, A_P)
        assert float(p.edl_force(model, h, A_P, c, zp, zw)) == pytest.approx(float(f_ref), rel=1e-12)
        assert float(p.edl_energy(model, h, A_P, c, zp, zw)) == pytest.approx(float(v_ref), rel=1e-12)


@pytest.mark.parametrize("model", EDL)
def test_edl_at_kappa_h_5000_is_finite_and_zero(model: str) -> None:
    zp, zw = p.zeta_potentials(0.01)
    h = np.array([700.0, 2000.0, 5000.0]) / p.debye_kappa(0.01)
    with np.errstate(over="raise", invalid="raise", divide="raise"):  # underflow is the point
        f = np.asarray(p.edl_force(model, h, A_P, 0.01, zp, zw))
        v = np.asarray(p.edl_energy(model, h, A_P, 0.01, zp, zw))
    assert np.all(np.isfinite(f)) and np.all(np.isfinite(v))
    assert np.all(f >= 0) and np.all(v >= 0)
    assert np.all(f < 1e-300) and np.all(v < 1e-300)  # true values ~ e^-700 * pN and less
    assert f[-1] == 0.0 and v[-1] == 0.0


def test_gregory_energy_high_precision_at_large_separation() -> None:
    """1 - s ln(1 + 1/s) cancels for s = 5.32 h/lambda >> 1; compare with 50 digits."""
    for h in (1e-10, 1e-8, 1e-6, 1e-5, 1e-3):
        with localcontext() as ctx:
            ctx.prec = 50
            s = Decimal(p.GREGORY_B) * Decimal(h) / Decimal(p.WAVELENGTH_DEFAULT)
            ref = -Decimal(p.HAMAKER_DEFAULT) * Decimal(A_P) / (6 * Decimal(h)) * (1 - s * (1 + 1 / s).ln())
        assert float(p.vdw_energy("Gregory", h, A_P)) == pytest.approx(float(ref), rel=1e-13)


def test_czarnecki_closed_forms_equal_printed_equations() -> None:
    """The cancellation-free brackets equal those of Eqs. 4.26/4.27 exactly (rational arithmetic)."""
    a = Fraction(1, 2)
    for h in (Fraction(1, 1000), Fraction(1, 3), Fraction(7, 2), Fraction(40)):
        printed_v = (
            (h - a) / h**2 - (h + 3 * a) / (h + 2 * a) ** 2,
            (h - 2 * a) / h**3 - (h + 4 * a) / (h + 2 * a) ** 3,
            (h - 3 * a) / h**4 - (h + 5 * a) / (h + 2 * a) ** 4,
        )
        printed_f = (
            (2 * a - h) / h**3 + (4 * a + h) / (2 * a + h) ** 3,
            (6 * a - 2 * h) / h**4 + (10 * a + 2 * h) / (2 * a + h) ** 4,
            (12 * a - 3 * h) / h**5 + (18 * a + 3 * h) / (2 * a + h) ** 5,
        )
        s = h + 2 * a
        closed_v = (
            -4 * a**3 / (h**2 * s**2),
            -16 * a**3 * (h + a) / (h**3 * s**3),
            -8 * a**3 * (5 * h**2 + 10 * a * h + 6 * a**2) / (h**4 * s**4),
        )
        closed_f = (
            16 * a**3 * (h + a) / (h**3 * s**3),
            16 * a**3 * (5 * h**2 + 10 * a * h + 6 * a**2) / (h**4 * s**4),
            48 * a**3 * (h + a) * (5 * h**2 + 10 * a * h + 8 * a**2) / (h**5 * s**5),
        )
        assert printed_v == closed_v and printed_f == closed_f
    # ... and the module evaluates those brackets: compare with the printed form at h = a.
    lam, A = p.WAVELENGTH_DEFAULT, p.HAMAKER_DEFAULT
    c1, c2, c3 = (
        2.45 * lam / (60 * math.pi),
        2.17 * lam**2 / (720 * math.pi**2),
        0.59 * lam**3 / (5040 * math.pi**3),
    )
    h, a_ = A_P, A_P
    v = A * (
        c1 * ((h - a_) / h**2 - (h + 3 * a_) / (h + 2 * a_) ** 2)
        - c2 * ((h - 2 * a_) / h**3 - (h + 4 * a_) / (h + 2 * a_) ** 3)
        + c3 * ((h - 3 * a_) / h**4 - (h + 5 * a_) / (h + 2 * a_) ** 4)
    )
    assert p.vdw_energy("Czarnecki", h, a_) == pytest.approx(v, rel=1e-12)


def test_vdw_near_field_limit() -> None:
    """h << lambda: all retarded forms tend to the non-retarded -A a/(6 h^2) (Gregory, SK)."""
    h = 1e-13
    for m in ("Gregory", "SchenkelKitchener"):
        assert p.vdw_force(m, h, A_P) == pytest.approx(-p.HAMAKER_DEFAULT * A_P / (6 * h**2), rel=1e-4)


# --- sphere-sphere forms (physics.md, Sphere-sphere forces) --------------------------------------------------


def test_sphere_sphere_tends_to_wall_form() -> None:
    a2 = 1e6 * A_P
    np.testing.assert_allclose(
        p.vdw_force_sphere_sphere("Gregory", H, A_P, a2), p.vdw_force("Gregory", H, A_P), rtol=1e-5
    )
    np.testing.assert_allclose(
        p.vdw_energy_sphere_sphere("Gregory", H, A_P, a2), p.vdw_energy("Gregory", H, A_P), rtol=1e-5
    )
    zp, zw = p.zeta_potentials(0.01)
    for m in EDL:
        wall = p.edl_force(m, H, A_P, 0.01, zp, zw)
        np.testing.assert_allclose(p.edl_force_sphere_sphere(m, H, A_P, a2, 0.01, zp, zw), wall, rtol=1e-5)
        wall_v = p.edl_energy(m, H, A_P, 0.01, zp, zw)
        np.testing.assert_allclose(p.edl_energy_sphere_sphere(m, H, A_P, a2, 0.01, zp, zw), wall_v, rtol=1e-5)


def test_sphere_sphere_schenkel_kitchener_uses_11_12() -> None:
    """SK sphere-sphere (4.23) is the wall form with 14 -> 11.12, i.e. lambda -> 14 lambda/11.12."""
    a2 = 1e6 * A_P
    lam = p.WAVELENGTH_DEFAULT
    ss = p.vdw_force_sphere_sphere("SchenkelKitchener", H, A_P, a2, wavelength=lam)
    wall_scaled = p.vdw_force("SchenkelKitchener", H, A_P, wavelength=lam * 14 / 11.12)
    np.testing.assert_allclose(ss, wall_scaled, rtol=1e-5)
    assert not np.allclose(ss, p.vdw_force("SchenkelKitchener", H, A_P), rtol=1e-2, atol=0)
    # Equal spheres: reduced radius a/2.
    assert p.vdw_force_sphere_sphere("Gregory", 1e-8, A_P, A_P) == pytest.approx(
        p.vdw_force("Gregory", 1e-8, A_P / 2), rel=1e-15
    )


def test_sphere_sphere_czarnecki_is_refused() -> None:
    with pytest.raises(PycolloidError, match="Czarnecki.*accepted: none, Gregory, SchenkelKitchener"):
        p.vdw_force_sphere_sphere("Czarnecki", 1e-8, A_P, A_P)


# --- total force, cutoff, clipping ----------------------------------------------------


def test_colloidal_force_cutoff_and_limit() -> None:
    h = np.array([-1e-9, 0.0, 1e-10, 20e-9, 9.99e-6, 10e-6, 30e-6])
    f = np.asarray(p.colloidal_force("Gregory", "LSA", h, A_P))  # default cutoff 10 d = 10 um
    assert f[0] == f[1] == f[5] == f[6] == 0.0
    assert f[2] < 0 and f[4] < 0
    zp, zw = p.zeta_potentials(0.01)
    expected = p.vdw_force("Gregory", 20e-9, A_P) + p.edl_force("LSA", 20e-9, A_P, 0.01, zp, zw)
    assert f[3] == pytest.approx(expected, rel=1e-15)
    clipped = np.asarray(p.colloidal_force("Gregory", "LSA", h, A_P, cutoff=1e-6, force_limit=1e-9))
    assert clipped[2] == -1e-9 and clipped[4] == 0.0 and clipped[3] == pytest.approx(expected)


# --- equilibrium (physics.md, Equilibrium separation) ------------------------------------------------------------


@pytest.mark.parametrize("vdw,edl", PAIRS)
def test_no_resting_separation_at_high_ionic_strength(vdw: str, edl: str) -> None:
    assert p.energy_barrier(vdw, edl, concentration=0.1) is None
    assert p.resting_separation(vdw, edl, concentration=0.1) is None


@pytest.mark.parametrize("concentration", [0.01, 0.001])
@pytest.mark.parametrize("vdw,edl", PAIRS)
def test_resting_separation_is_a_precise_root(vdw: str, edl: str, concentration: float) -> None:
    h = p.resting_separation(vdw, edl, concentration=concentration)
    barrier = p.energy_barrier(vdw, edl, concentration=concentration)
    assert h is not None and barrier is not None
    assert barrier[0] > 50 * p.K_B * p.T_DEFAULT and 0 < barrier[1] < h < 1e-6
    weight = p.particle_weight(A_P, 1050, 1000, 9.81)
    assert abs(p.colloidal_force(vdw, edl, h, A_P, concentration=concentration) - weight) < 1e-8 * weight
    # Full double precision: the net force changes sign within a few ulp of h.
    inside, outside = h * (1 - 1e-13), h * (1 + 1e-13)
    assert p.colloidal_force(vdw, edl, inside, A_P, concentration=concentration) > weight
    assert p.colloidal_force(vdw, edl, outside, A_P, concentration=concentration) < weight
    # Without gravity the particle sits in the secondary minimum, slightly further out.
    well = p.secondary_minimum(vdw, edl, concentration=concentration)
    assert well is not None and well[0] < 0 and h < well[1]
    assert p.resting_separation(vdw, edl, concentration=concentration, g=0.0) == well[1]


def test_resting_separation_none_when_weight_wins() -> None:
    assert p.resting_separation("Gregory", "LSA", concentration=0.01, g=1e9) is None


# --- validation ---------------------------------------------------------------------


def test_unknown_models_and_bad_values_are_named() -> None:
    with pytest.raises(
        PycolloidError, match=r"vdw model 'gregory'.*accepted: none, Gregory, SchenkelKitchener, Czarnecki"
    ):
        p.vdw_force("gregory", 1e-8, A_P)
    with pytest.raises(PycolloidError, match=r"edl model 'DLVO'.*accepted: none, constantCharge"):
        p.colloidal_force("Gregory", "DLVO", 1e-8, A_P)
    with pytest.raises(PycolloidError, match="edl model"):
        p.colloidal_force("Gregory", "DLVO", -1.0, A_P)  # validated even when nothing is evaluated
    with pytest.raises(PycolloidError, match="radius"):
        p.vdw_force("Gregory", 1e-8, -A_P)
    with pytest.raises(PycolloidError, match="concentration"):
        p.edl_force("LSA", 1e-8, A_P, 0.0, -0.02, -0.02)
    with pytest.raises(PycolloidError, match="separation h"):
        p.vdw_energy("Gregory", np.array([1e-8, 0.0]), A_P)
    with pytest.raises(PycolloidError, match="0.1, 0.01, 0.001"):
        p.zeta_potentials(0.05)
    assert p.zeta_potentials(0.001) == (-0.024, -0.028)
    assert p.vdw_force("none", 1e-8, A_P) == 0.0 and p.edl_energy("none", 1e-8, A_P, 0.01, 0, 0) == 0.0


# --- figures ------------------------------------------------------------------------


def test_force_figures_are_written(tmp_path: Path) -> None:
    import matplotlib.image as mpimg

    from pycolloid.figures import plot_force_curves

    paths = plot_force_curves(tmp_path / "figs", dpi=50)
    assert len(paths) == 4
    for path in paths:
        assert path.is_file() and path.suffix == ".png"
        assert float(np.var(mpimg.imread(path))) > 0.0


# --- two spheres under their mutual DLVO force (physics.md, Sphere-sphere forces) -------------------


@pytest.mark.parametrize("concentration", [0.01, 0.001])
@pytest.mark.parametrize("vdw", ["Gregory", "SchenkelKitchener"])
@pytest.mark.parametrize("edl", ["constantCharge", "constantPotential", "LSA"])
def test_pair_resting_separation_is_the_secondary_minimum_of_the_pair(vdw: str, edl: str, concentration: float) -> None:
    h = p.pair_resting_separation(vdw, edl, concentration=concentration)
    assert h is not None and 5e-9 < h < 2e-7
    zp, _ = p.zeta_potentials(concentration)

    def force(x: float) -> float:
        return float(p.vdw_force_sphere_sphere(vdw, x, A_P, A_P)
                     + p.edl_force_sphere_sphere(edl, x, A_P, A_P, concentration, zp, zp))

    # A root to full double precision, repulsive inside, attractive outside (stable)
    assert force(h * (1 - 1e-13)) > 0 > force(h * (1 + 1e-13))
    # The secondary minimum of the pair energy: below zero, beyond a barrier
    energy = p.vdw_energy_sphere_sphere(vdw, h, A_P, A_P) + p.edl_energy_sphere_sphere(
        edl, h, A_P, A_P, concentration, zp, zp)
    assert energy < 0
    assert max(force(x) for x in np.geomspace(1e-10, h, 200)[:-1]) > 0
    # Derjaguin forms scale with the reduced radius: the root does not depend on the radii
    assert p.pair_resting_separation(vdw, edl, A_P, 3 * A_P, concentration=concentration) == pytest.approx(h, rel=1e-12)


def test_pair_resting_separation_none_at_high_ionic_strength_and_no_czarnecki() -> None:
    assert p.pair_resting_separation("Gregory", "LSA", concentration=0.1) is None
    with pytest.raises(PycolloidError, match="Czarnecki"):
        p.pair_resting_separation("Czarnecki", "LSA")


# --- the surface-properties object ------------------------------------------------


def test_surface_properties_object_and_keywords_give_the_same_numbers() -> None:
    h = np.geomspace(1e-10, 1e-7, 50)
    kw = {"hamaker": 1.2e-20, "wavelength": 90e-9, "concentration": 0.03, "zeta_p": -0.014, "zeta_w": -0.018}
    s = p.SurfaceProperties(**kw)
    for f in (p.colloidal_force, p.colloidal_energy):
        np.testing.assert_array_equal(f("Gregory", "LSA", h, 0.25e-6, s), f("Gregory", "LSA", h, 0.25e-6, **kw))
    assert p.energy_barrier("Gregory", "LSA", 0.25e-6, s) == p.energy_barrier("Gregory", "LSA", 0.25e-6, **kw)
    # a keyword replaces the object's field
    assert p.energy_barrier("Gregory", "LSA", 0.25e-6, s, concentration=0.05) is None
    assert p.surface_properties(s, concentration=0.05) == p.SurfaceProperties(**{**kw, "concentration": 0.05})


def test_surface_properties_is_checked_when_built_and_frozen() -> None:
    with pytest.raises(PycolloidError, match="concentration"):
        p.SurfaceProperties(concentration=-1.0)
    with pytest.raises(PycolloidError, match="wavelength"):
        p.SurfaceProperties(wavelength=0.0)
    with pytest.raises(PycolloidError, match="zeta_w"):
        p.SurfaceProperties(zeta_w=math.nan)
    s = p.SurfaceProperties(concentration=0.1)
    assert s.zetas == (-0.014, -0.018)  # from the table
    with pytest.raises(AttributeError):
        s.concentration = 0.01  # type: ignore[misc]
    with pytest.raises(PycolloidError, match="no tabulated zeta"):
        _ = p.SurfaceProperties(concentration=0.02).zetas
