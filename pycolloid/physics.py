"""DLVO colloidal forces and particle drag in NumPy: the twin of the solver's C++ models.

One implementation of each formula of SPEC.md (equation numbers "(4.x)" are
the thesis's). SI units throughout; every force/energy function is vectorised
over the separation h (surface to surface, metres). Scalar forces are positive
for repulsion, so Van der Waals forces are negative.

Model names are the words the solver's ``particleProperties`` uses:
Van der Waals ``none | Gregory | SchenkelKitchener | Czarnecki``,
double layer ``none | constantCharge | constantPotential | LSA`` and
hydrophobic ``none | exponential | powerLaw | doubleExponential``.

Beyond the DLVO forces (SPEC 9, issues 9 and 10): hydrodynamic wall
corrections lambda(h/a) of the drag (Brenner 1961; Goldman, Cox & Brenner
1967) with the closed forms the solver uses, near-wall Brownian
diffusivities and their drift, the barometric distribution, and the
Leveque deposition flux of channel flow.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from pycolloid.errors import PycolloidError

FloatArray = NDArray[np.float64]
#: What the vectorised functions return: ``np.float64`` for scalar input, else an array.
Floats = float | FloatArray

# --- constants (CODATA 2018, SPEC preamble) ---------------------------------

K_B: float = 1.380649e-23  #: Boltzmann constant [J/K] (exact)
E_CHARGE: float = 1.602176634e-19  #: elementary charge [C] (exact)
N_A: float = 6.02214076e23  #: Avogadro constant [1/mol] (exact)
EPS0: float = 8.8541878128e-12  #: vacuum permittivity [F/m]

T_DEFAULT: float = 298.15  #: temperature [K]
EPS_R_DEFAULT: float = 78.5  #: relative permittivity of water
WAVELENGTH_DEFAULT: float = 100e-9  #: retardation wavelength lambda [m]
VALENCE_DEFAULT: float = 1.0  #: counter-ion valence z

# --- SPEC section 10 property table -----------------------------------------

HAMAKER_DEFAULT: float = 0.91e-20  #: latex-NaCl-glass Hamaker constant [J]
NU_DEFAULT: float = 0.9e-6  #: kinematic viscosity [m^2/s]
RHO_DEFAULT: float = 1000.0  #: fluid density, water [kg/m^3]
RHO_P_DEFAULT: float = 1050.0  #: particle density, polystyrene latex [kg/m^3]
G_DEFAULT: float = 9.81  #: gravitational acceleration magnitude [m/s^2]
RADIUS_DEFAULT: float = 0.5e-6  #: particle radius of the 1 um verification particle [m]
CONCENTRATION_DEFAULT: float = 0.01  #: NaCl molarity [mol/L]

#: NaCl molarity -> (zeta_particle, zeta_wall) [V], SPEC section 10.
ZETA_TABLE: dict[float, tuple[float, float]] = {
    0.1: (-0.014, -0.018),
    0.01: (-0.020, -0.023),
    0.001: (-0.024, -0.028),
}

VDW_MODELS: tuple[str, ...] = ("none", "Gregory", "SchenkelKitchener", "Czarnecki")
EDL_MODELS: tuple[str, ...] = ("none", "constantCharge", "constantPotential", "LSA")
#: Czarnecki is a sphere-half-space form: no sphere-sphere counterpart (SPEC 3.3).
VDW_SPHERE_SPHERE_MODELS: tuple[str, ...] = ("none", "Gregory", "SchenkelKitchener")

GREGORY_B: float = 5.32  #: Gregory 1981 retardation constant b (4.19-4.21)
SK_WALL_C: float = 14.0  #: Schenkel-Kitchener constant, sphere-plate (4.25)
SK_SPHERE_C: float = 11.12  #: Schenkel-Kitchener constant, sphere-sphere (4.23)

_LN2 = math.log(2.0)


# --- input handling ------------------------------------------------------------


def _separation(h: ArrayLike) -> FloatArray:
    """h as a float array; every value must be finite and > 0."""
    arr = np.asarray(h, dtype=float)
    if not np.all(np.isfinite(arr) & (arr > 0.0)):
        bad = arr[~(np.isfinite(arr) & (arr > 0.0))].ravel()[0]
        raise PycolloidError(f"separation h must be finite and > 0 m, got {bad!r}")
    return arr


def _out(arr: FloatArray) -> Floats:
    """Return np.float64 for 0-d results, the array otherwise."""
    return arr[()] if arr.ndim == 0 else arr


def _positive(name: str, value: float, allow_inf: bool = False) -> float:
    v = float(value)
    if not (v > 0.0 and (math.isfinite(v) or allow_inf)):
        raise PycolloidError(f"{name} must be {'' if allow_inf else 'finite and '}> 0, got {value!r}")
    return v


def _finite(name: str, value: float) -> float:
    v = float(value)
    if not math.isfinite(v):
        raise PycolloidError(f"{name} must be finite, got {value!r}")
    return v


def _model(argument: str, name: str, accepted: tuple[str, ...]) -> str:
    if name not in accepted:
        raise PycolloidError(f"{argument} model {name!r} is not known; accepted: {', '.join(accepted)}")
    return name


# --- electrolyte -------------------------------------------------------------------


def debye_kappa(
    concentration: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> float:
    """Debye parameter kappa [1/m] of a symmetric z:z electrolyte (SPEC 3.2).

    kappa^2 = 2 e^2 n z^2 / (eps_r eps0 k_B T), n = 1000 c N_A, c in mol/L.
    """
    c = _positive("concentration", concentration)
    z = _positive("valence", valence)
    t = _positive("T", T)
    er = _positive("eps_r", eps_r)
    n = 1000.0 * c * N_A
    return math.sqrt(2.0 * E_CHARGE**2 * n * z**2 / (er * EPS0 * K_B * t))


def debye_length(
    concentration: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> float:
    """Debye length 1/kappa [m] (SPEC 3.2); about 3.04 nm at 0.01 M NaCl."""
    return 1.0 / debye_kappa(concentration, valence, T, eps_r)


def reduced_potential(zeta: float, valence: float = VALENCE_DEFAULT, T: float = T_DEFAULT) -> float:
    """Reduced surface potential y = z e zeta / (k_B T) (SPEC 3.2, Gregory 1975)."""
    return _positive("valence", valence) * E_CHARGE * _finite("zeta", zeta) / (K_B * _positive("T", T))


def zeta_potentials(concentration: float) -> tuple[float, float]:
    """(zeta_particle, zeta_wall) [V] for NaCl at 0.1, 0.01 or 0.001 M (SPEC 10 table)."""
    for c, zetas in ZETA_TABLE.items():
        if math.isclose(float(concentration), c, rel_tol=1e-9):
            return zetas
    raise PycolloidError(
        f"concentration {concentration!r} M has no tabulated zeta potentials; "
        f"accepted: {', '.join(str(c) for c in ZETA_TABLE)} (or pass zeta_p and zeta_w)"
    )


# --- drag and the particle equation of motion ------------------------------------


def reynolds(slip_speed: ArrayLike, d: float, nu: float) -> Floats:
    """Particle Reynolds number Re = |U_f - u| d / nu (Eq. 4.12); slip_speed = |U_f - u|."""
    d = _positive("d", d)
    nu = _positive("nu", nu)
    return _out(np.abs(np.asarray(slip_speed, dtype=float)) * d / nu)


def schiller_naumann(Re: ArrayLike) -> Floats:
    """Schiller-Naumann factor f(Re) = 1 + 0.15 Re^0.687 for Re > 0.01, else 1 (SPEC 2, Eq. 4.11)."""
    re = np.asarray(Re, dtype=float)
    return _out(np.where(re > 0.01, 1.0 + 0.15 * np.abs(re) ** 0.687, 1.0))


def drag_coefficient(d: float, nu: float, rho: float, rho_p: float, Re: ArrayLike = 0.0) -> Floats:
    """Drag coefficient per unit mass Dc = (24 nu/d) f(Re) (3/4) rho/(d rho_p) [1/s] (Eq. 4.11).

    With the Schiller-Naumann f(Re) of the SPEC 2 Decision (the printed 4.11
    multiplies by 0.15 Re^0.687 alone, a typo). For Re -> 0, m Dc = 3 pi mu d.
    """
    d = _positive("d", d)
    nu = _positive("nu", nu)
    rho = _positive("rho", rho)
    rho_p = _positive("rho_p", rho_p)
    return _out(np.asarray(24.0 * nu / d * schiller_naumann(Re) * 0.75 * rho / (d * rho_p)))


def net_gravity(g: ArrayLike, rho: float, rho_p: float) -> Floats:
    """Net gravitational acceleration (1 - rho/rho_p) g, weight minus buoyancy (Eq. 4.8)."""
    rho = _positive("rho", rho)
    rho_p = _positive("rho_p", rho_p)
    return _out(np.asarray((1.0 - rho / rho_p) * np.asarray(g, dtype=float)))


def stokes_terminal_velocity(d: float, rho_p: float, rho: float, nu: float, g: float = G_DEFAULT) -> float:
    """Stokes terminal velocity u_t = d^2 g (rho_p/rho - 1) / (18 nu) (Eq. 6.4).

    0.922751e-6 m/s for d = 1 um, rho_p = 2650, rho = 1050, nu = 0.9e-6, g = 9.81.
    """
    d = _positive("d", d)
    return (
        d**2
        * _finite("g", g)
        * (_positive("rho_p", rho_p) / _positive("rho", rho) - 1.0)
        / (18.0 * _positive("nu", nu))
    )


def particle_relaxation_time(d: float, rho_p: float, rho: float, nu: float) -> float:
    """Stokes relaxation time tau_p = 1/Dc(Re -> 0) = rho_p d^2 / (18 rho nu) [s] (Eq. 4.11)."""
    return 1.0 / float(drag_coefficient(d, nu, rho, rho_p, 0.0))


def implicit_velocity_update(
    u: ArrayLike, dt: float, Dc: ArrayLike, U_f: ArrayLike, accel: ArrayLike
) -> FloatArray:
    """One sub-step of the drag-implicit update (Eq. 4.7).

    u_new = (u + dt (Dc U_f + accel)) / (1 + dt Dc), with accel the explicit
    acceleration ("Su"): (1 - rho/rho_p) g + F_colloidal/m. Dc is the implicit
    coefficient ("Sp"); it broadcasts against u (pass Dc[:, None] for (N, 3) u).
    """
    dt = _positive("dt", dt)
    u_ = np.asarray(u, dtype=float)
    dc = np.asarray(Dc, dtype=float)
    num = u_ + dt * (dc * np.asarray(U_f, dtype=float) + np.asarray(accel, dtype=float))
    return np.asarray(num / (1.0 + dt * dc), dtype=float)


# --- hydrodynamic wall corrections (issue 10) ---------------------------------------
#
# lambda = F / (6 pi mu a U): the drag on a sphere near a plane wall over
# Stokes's drag, as a function of x = h/a (gap over radius; centre height
# z = h + a). The solver uses the short closed forms wall_drag_normal and
# wall_drag_parallel; brenner_series is the exact reference.

#: Cox & Brenner (1967) constant of lambda_perp = a/h - (1/5) ln(h/a) + 0.97128 + ...
_PERP_C0 = 0.97128
#: lambda_perp fit: R(x) = (C0 + c1 x + c2 x^2 + c3 x^3) / (1 + d1 x + d2 x^2 + c3 x^3).
_PERP_C1, _PERP_C2, _PERP_C3, _PERP_D1 = 7.298, 4.440, 1.129, 7.369
#: d2 = c2 + (3/40) c3 makes lambda_perp -> 1 + (9/8)/x exactly for x -> inf.
_PERP_D2 = _PERP_C2 + 0.075 * _PERP_C3
#: Exact near-contact constant of lambda_par = -(8/15) ln(h/a) + 0.9543 + ... (text of wall_drag_parallel).
_PAR_C0 = 0.9543
#: lambda_par fit: R(x) = (C0 + e1 x + e2 x^2 + e3 x^3) / (1 + g1 x + g2 x^2 + e3 x^3).
_PAR_E1, _PAR_E2, _PAR_E3, _PAR_G1 = 12.127, 5.5086, 11.613, 12.020
#: g2 = e2 - (7/240) e3 makes lambda_par -> 1 + (9/16)/x (Faxen) for x -> inf; 7/240 = 9/16 - 8/15.
_PAR_G2 = _PAR_E2 - 7.0 / 240.0 * _PAR_E3
#: Shear-flow force factor f*(r) = 1 + (9/16) r + s2 r^2 + s3 r^3 + s4 r^4, r = a/z.
_SHEAR_S2, _SHEAR_S3 = 0.3084, -0.2565
#: s4 puts the contact value f*(1) = 1.7005 (GCB 1967 Part II) exactly.
_SHEAR_S4 = 1.7005 - 1.0 - 9.0 / 16.0 - _SHEAR_S2 - _SHEAR_S3

#: Exact lambda_par of O'Neill (1964) at the bipolar coordinates alpha = 3, 2, 1.5, 1,
#: 0.5, 0.3, 0.1, 0.08 (h/a = cosh(alpha) - 1) where Goldman, Cox & Brenner (1967,
#: Part I) tabulate it: (h/a, lambda_par), see wall_drag_parallel.
GCB_PARALLEL_TABLE: tuple[tuple[float, float], ...] = tuple(
    (math.cosh(al) - 1.0, lam)
    for al, lam in (
        (3.0, 1.0591),
        (2.0, 1.1738),
        (1.5, 1.3079),
        (1.0, 1.5675),
        (0.5, 2.1516),
        (0.3, 2.6480),
        (0.1, 3.7863),
        (0.08, 4.0223),
    )
)
#: Goldman, Cox & Brenner (1967, Part II) force on a sphere held fixed in a wall
#: shear flow, F = 6 pi mu a (gamma z) f*: (z/a, f*), z/a = cosh(alpha) and contact.
GCB_SHEAR_TABLE: tuple[tuple[float, float], ...] = (
    (10.0677, 1.0587),
    (3.7622, 1.1671),
    (2.3524, 1.2780),
    (1.5431, 1.4391),
    (1.1276, 1.6160),
    (1.0453, 1.6682),
    (1.005004, 1.6969),
    (1.003202, 1.6982),
    (1.0, 1.7005),
)


def _gap_ratio(h_over_a: ArrayLike, allow_contact: bool = False) -> FloatArray:
    """h/a as a float array; every value must be finite and > 0 (>= 0 with allow_contact)."""
    arr = np.asarray(h_over_a, dtype=float)
    ok = np.isfinite(arr) & ((arr >= 0.0) if allow_contact else (arr > 0.0))
    if not np.all(ok):
        bound = ">= 0" if allow_contact else "> 0"
        raise PycolloidError(f"gap ratio h/a must be finite and {bound}, got {arr[~ok].ravel()[0]!r}")
    return arr


_BRENNER_BLOCK = 1 << 18  #: (point, term) pairs evaluated per block: bounds the memory of large calls
_SINH_SERIES_MAX = 5.0  #: below y = (n + 1/2) alpha, 2 sinh y - k sinh alpha is summed as a series


def _brenner_terms(x: FloatArray, n: FloatArray) -> FloatArray:
    """sinh(alpha) [N_n/D_n - 1] of Brenner's series, rows x (column vector), columns n.

    With k = 2n + 1, y = k alpha/2: N_n - D_n = 2(1 - e^(-k alpha)) + k sinh 2alpha
    + k^2 sinh^2 alpha (the 2 sinh(k alpha) - 2 cosh(k alpha) of N - D is exact),
    D_n = 4 sinh^2 y - k^2 sinh^2 alpha. D_n is a near-cancelling difference for
    small y, so there D_n = P (2 sinh y + k sinh alpha) with P = 2 sinh y - k sinh alpha
    = sum over odd j >= 3 of k alpha^j ((k/2)^(j-1) - 1)/j!, all terms positive.
    For larger y everything is scaled by e^(-k alpha), written with
    s~ = sinh(alpha) e^(-alpha), c~ = cosh(alpha) e^(-alpha): no overflow.
    """
    s = np.sqrt(x) * np.sqrt(x + 2.0)  # sinh alpha, cosh alpha = 1 + x
    e = 1.0 / (1.0 + x + s)  # e^(-alpha)
    alpha = np.log1p(x + s)
    k = 2.0 * n + 1.0
    y = 0.5 * k * alpha
    out = np.empty(np.broadcast_shapes(x.shape, n.shape))
    small = np.broadcast_to(y <= _SINH_SERIES_MAX, out.shape)
    if np.any(small):
        ab = np.broadcast_to(alpha, out.shape)[small]
        kb = np.broadcast_to(k, out.shape)[small]
        sb = np.broadcast_to(s, out.shape)[small]
        cb = np.broadcast_to(1.0 + x, out.shape)[small]
        log_half_k = np.log(0.5 * kb)
        p = np.zeros_like(ab)
        power = ab.copy()  # alpha^j / j!
        for j in range(3, 56, 2):  # (y^j/j!)/sinh y < 1e-18 by j = 55 for y <= 5
            power = power * ab * ab / ((j - 1) * j)
            p += kb * power * np.expm1((j - 1) * log_half_k)
        two_sinh_y = 2.0 * np.sinh(0.5 * kb * ab)
        den = p * (two_sinh_y + kb * sb)
        num = -2.0 * np.expm1(-kb * ab) + kb * 2.0 * sb * cb + kb * kb * sb * sb
        out[small] = sb * num / den
    big = ~small
    if np.any(big):
        ab = np.broadcast_to(alpha, out.shape)[big]
        kb = np.broadcast_to(k, out.shape)[big]
        eb = np.broadcast_to(e, out.shape)[big]
        st = 0.5 * (1.0 - eb * eb)  # sinh(alpha) e^(-alpha)
        ct = 0.5 * (1.0 + eb * eb)  # cosh(alpha) e^(-alpha)
        one_m_q2 = -np.expm1(-kb * ab)
        num = 2.0 * one_m_q2 * st * np.exp(-(kb - 1.0) * ab) + (
            2.0 * kb * st * st * ct + kb * kb * st**3
        ) * np.exp(-(kb - 3.0) * ab)
        den = one_m_q2 * one_m_q2 - kb * kb * st * st * np.exp(-(kb - 2.0) * ab)
        out[big] = num / den
    return out


def brenner_series(h_over_a: ArrayLike, terms: int | None = None) -> Floats:
    """Exact lambda_perp of a sphere moving perpendicular to a plane wall (Brenner 1961).

    lambda_perp = (4/3) sinh(alpha) sum_{n>=1} n(n+1)/((2n-1)(2n+3))
    [ (2 sinh((2n+1) alpha) + (2n+1) sinh 2alpha) / (4 sinh^2((n+1/2) alpha)
    - (2n+1)^2 sinh^2 alpha) - 1 ],  alpha = arccosh(1 + h/a).

    The drag on the sphere is 6 pi mu a U lambda_perp; lambda_perp ~ a/h near
    contact and 1 + (9/8) a/z far away (z = h + a). Terms decay like
    (k alpha)^2 e^(-k alpha), so terms=None sums n <= 24/alpha + 4 (tail
    below 1e-17 relative: about 500 terms at h/a = 1e-3); pass terms to
    truncate. Evaluated without overflow or cancellation for 0 < h/a < 1e300
    (see _brenner_terms): within 1e-15 relative of a 50-digit evaluation of
    the formula (a few ulp of round-off; tests/test_physics_hydro.py).
    """
    x = _gap_ratio(h_over_a)
    flat = x.ravel()
    alpha = np.log1p(flat + np.sqrt(flat) * np.sqrt(flat + 2.0))
    if terms is None:
        nmax = np.ceil(24.0 / alpha).astype(np.int64) + 4
    else:
        if isinstance(terms, bool) or not isinstance(terms, (int, np.integer)) or terms < 1:
            raise PycolloidError(f"terms must be an integer >= 1 or None, got {terms!r}")
        nmax = np.full(flat.shape, int(terms), dtype=np.int64)
    total = np.zeros_like(flat)
    top = int(nmax.max()) if flat.size else 0
    start = 1
    while start <= top:
        live = np.flatnonzero(nmax >= start)
        width = min(top - start + 1, max(64, _BRENNER_BLOCK // live.size))
        n = np.arange(start, start + width, dtype=float)[None, :]
        for rows in np.array_split(live, max(1, live.size * width // _BRENNER_BLOCK)):
            t = _brenner_terms(flat[rows, None], n)
            t *= n * (n + 1.0) / ((2.0 * n - 1.0) * (2.0 * n + 3.0))
            t[n > nmax[rows, None]] = 0.0
            total[rows] += t[:, ::-1].sum(axis=1)  # small terms first
        start += width
    return _out((4.0 / 3.0 * total).reshape(x.shape))


def _perp_rational(x: FloatArray) -> tuple[FloatArray, FloatArray]:
    """R(x) of wall_drag_normal and its derivative R'(x)."""
    num = _PERP_C0 + x * (_PERP_C1 + x * (_PERP_C2 + x * _PERP_C3))
    den = 1.0 + x * (_PERP_D1 + x * (_PERP_D2 + x * _PERP_C3))
    dnum = _PERP_C1 + x * (2.0 * _PERP_C2 + 3.0 * x * _PERP_C3)
    dden = _PERP_D1 + x * (2.0 * _PERP_D2 + 3.0 * x * _PERP_C3)
    return num / den, (dnum * den - num * dden) / den**2


def wall_drag_normal(h_over_a: ArrayLike) -> Floats:
    """Fast lambda_perp(h/a), the closed form the solver uses (fit to Brenner 1961).

    With x = h/a:
        lambda_perp = 1/x + (1/5) ln(1 + 1/x)
                      + (0.97128 + c1 x + c2 x^2 + c3 x^3) / (1 + d1 x + d2 x^2 + c3 x^3),
        c1 = 7.298, c2 = 4.440, c3 = 1.129, d1 = 7.369, d2 = c2 + (3/40) c3 = 4.524675.
    It has both exact limits: the lubrication expansion a/h - (1/5) ln(h/a)
    + 0.97128 of Cox & Brenner (1967) near contact, 1 + (9/8) a/z far away.
    Max relative error against brenner_series: 2.6e-5 over 1e-3 <= h/a <= 1e3
    (tests/test_physics_hydro.py), 4e-13 at 1e-6 and 1e6. The rational form of
    Bevan & Prieve (2000), (6x^2 + 9x + 2)/(6x^2 + 2x), is off by 0.70 %
    (at h/a = 0.06), more than issue 10's 0.5 %.
    """
    x = _gap_ratio(h_over_a)
    r, _ = _perp_rational(x)
    return _out(1.0 / x + 0.2 * np.log1p(1.0 / x) + r)


def wall_drag_normal_derivative(h_over_a: ArrayLike) -> Floats:
    """d lambda_perp / d(h/a) of wall_drag_normal, analytic (negative: drag falls with distance).

    -1/x^2 - (1/5)/(x (1 + x)) + R'(x), R'(x) = (N' D - N D')/D^2 with N, D the
    cubic numerator and denominator of wall_drag_normal.
    """
    x = _gap_ratio(h_over_a)
    _, dr = _perp_rational(x)
    return _out(-1.0 / x**2 - 0.2 / (x * (1.0 + x)) + dr)


def faxen_parallel(h_over_a: ArrayLike) -> Floats:
    """Far-field lambda_par of Faxen: 1/(1 - 9/16 r + 1/8 r^3 - 45/256 r^4 - 1/16 r^5), r = a/(h + a).

    Within 1e-4 of the exact solution for h/a > 2.7, 1 % off at h/a = 0.54.
    """
    r = 1.0 / (1.0 + _gap_ratio(h_over_a))
    return _out(1.0 / (1.0 - r * (9.0 / 16.0 - r * r * (1.0 / 8.0 - r * (45.0 / 256.0 + r / 16.0)))))


def gcb_parallel_lubrication(h_over_a: ArrayLike, constant: float = 0.9588) -> Floats:
    """Near-contact lambda_par of Goldman, Cox & Brenner (1967, Part I): -(8/15) ln(h/a) + 0.9588.

    The exact solution tends to -(8/15) ln(h/a) + 0.9543 (text of wall_drag_parallel);
    pass constant=0.9543 for that.
    """
    return _out(-8.0 / 15.0 * np.log(_gap_ratio(h_over_a)) + _finite("constant", constant))


def wall_drag_parallel(h_over_a: ArrayLike) -> Floats:
    """Fast lambda_par(h/a) for translation parallel to a plane wall, the solver's closed form.

    With x = h/a, a smooth blend of the near and far fields:
        lambda_par = (8/15) ln(1 + 1/x)
                     + (0.9543 + e1 x + e2 x^2 + e3 x^3) / (1 + g1 x + g2 x^2 + e3 x^3),
        e1 = 12.127, e2 = 5.5086, e3 = 11.613, g1 = 12.020, g2 = e2 - (7/240) e3 = 5.169887.
    Near contact it is the lubrication limit -(8/15) ln(h/a) + 0.9543, far
    away Faxen's 1 + (9/16) a/z; the rational part was fitted to the exact
    bispherical-coordinate solution of O'Neill (1964) over 1e-3 <= h/a <= 1e3:
    max relative error 2.8e-4 there (1e-6 at h/a = 1e-6 and 1e4).

    Goldman, Cox & Brenner (1967, Part I, Table 1) tabulate O'Neill's solution;
    GCB_PARALLEL_TABLE holds it at their points, as evaluated for this module
    (O'Neill's tridiagonal system solved to convergence; not shipped):

        alpha   3       2       1.5     1       0.5     0.3      0.1       0.08
        h/a     9.0677  2.7622  1.3524  0.5431  0.1276  0.04534  0.005004  0.003202
        lambda  1.0591  1.1738  1.3079  1.5675  2.1516  2.6480   3.7863    4.0223

    wall_drag_parallel reproduces them within 3e-4 (the test allows 1 %). The
    lubrication constant: GCB printed 0.9588; the exact solution, summed here
    down to h/a = 1e-6, tends to 0.9543, the value of the later matched
    asymptotics (O'Neill & Stewartson 1967; Chaoui & Feuillebois 2003) --
    0.1 % apart at h/a = 1e-3.
    This is the drag of a sphere that does not rotate; a torque-free sphere
    (translation-rotation coupling, GCB Part I) has slightly less, by about
    2 % at h/a = 1e-3 and under 0.5 % beyond h/a = 0.1.
    """
    x = _gap_ratio(h_over_a)
    num = _PAR_C0 + x * (_PAR_E1 + x * (_PAR_E2 + x * _PAR_E3))
    den = 1.0 + x * (_PAR_G1 + x * (_PAR_G2 + x * _PAR_E3))
    return _out(8.0 / 15.0 * np.log1p(1.0 / x) + num / den)


def wall_shear_force_factor(h_over_a: ArrayLike) -> Floats:
    """Force factor f* on a sphere held fixed in a wall shear flow (Goldman, Cox & Brenner 1967, Part II).

    Undisturbed flow u = gamma y along the wall; the sphere, centre at z = h + a,
    feels F = 6 pi mu a (gamma z) f*: f* = 1 far away (Stokes drag in the
    local velocity), 1.7005 at contact. With r = a/z:
        f* = 1 + (9/16) r + 0.3084 r^2 - 0.2565 r^3 + s4 r^4,  s4 = 0.138 - 0.3084 + 0.2565 = 0.0861,
    (s4 makes f*(r = 1) = 1.7005 exactly; 9/16 is the method-of-reflections
    term GCB give for the far field). Least-squares fit to GCB's Table
    (GCB_SHEAR_TABLE):

        z/a  10.0677  3.7622  2.3524  1.5431  1.1276  1.0453  1.005004  1.003202  1
        f*    1.0587  1.1671  1.2780  1.4391  1.6160  1.6682  1.6969    1.6982    1.7005

    max relative error 2.2e-4 at those points (the test allows 1 %); h/a = 0
    (contact) is allowed. By superposition, a non-rotating sphere moving with
    u parallel to the wall in the local undisturbed flow U_f = gamma z feels
    F_par = 6 pi mu a (f* U_f - lambda_par u).
    """
    r = 1.0 / (1.0 + _gap_ratio(h_over_a, allow_contact=True))
    return _out(1.0 + r * (9.0 / 16.0 + r * (_SHEAR_S2 + r * (_SHEAR_S3 + r * _SHEAR_S4))))


# --- Brownian motion near a wall (SPEC 9, issue 10) -------------------------------------


def stokes_einstein(
    d: float,
    mu: float | None = None,
    *,
    nu: float | None = None,
    rho: float | None = None,
    T: float = T_DEFAULT,
) -> float:
    """Stokes-Einstein diffusivity D = k_B T / (3 pi mu d) [m^2/s] (SPEC 9).

    Give the dynamic viscosity mu [Pa s], or nu [m^2/s] and rho [kg/m^3]
    (mu = nu rho). About 4.85e-13 m^2/s for d = 1 um in water at 298.15 K
    (nu = 0.9e-6, rho = 1000).
    """
    d = _positive("d", d)
    if mu is not None and (nu is not None or rho is not None):
        raise PycolloidError("give either mu or nu and rho to stokes_einstein, not both")
    if mu is None:
        if nu is None or rho is None:
            raise PycolloidError("stokes_einstein needs mu, or both nu and rho; got neither")
        mu_ = _positive("nu", nu) * _positive("rho", rho)
    else:
        mu_ = _positive("mu", mu)
    return K_B * _positive("T", T) / (3.0 * math.pi * mu_ * d)


def wall_diffusivities(h: ArrayLike, radius: float, D_inf: float) -> tuple[Floats, Floats]:
    """(D_perp, D_par) = (D_inf/lambda_perp, D_inf/lambda_par) [m^2/s] at gap h [m] (issue 10).

    lambda from wall_drag_normal and wall_drag_parallel, the solver's closed forms.
    """
    x = _separation(h) / _positive("radius", radius)
    d_inf = _positive("D_inf", D_inf)
    return _out(d_inf / np.asarray(wall_drag_normal(x))), _out(d_inf / np.asarray(wall_drag_parallel(x)))


def wall_diffusivity_drift(h: ArrayLike, radius: float, D_inf: float) -> Floats:
    """dD_perp/dz [m/s] at gap h [m]: the drift of position-dependent diffusion (issue 10).

    dD_perp/dz = -D_inf lambda_perp'(h/a) / (a lambda_perp^2) > 0 (z = h + a, so
    d/dz = d/dh), from wall_drag_normal_derivative. The Ito step of an
    overdamped sphere (Ermak & McCammon 1978) normal to the wall is
    dz = (dD_perp/dz + D_perp F_z/(k_B T)) dt + sqrt(2 D_perp dt) xi; without the
    drift term the particles pile up at the wall instead of reaching the
    barometric distribution. D_par depends on z only, so it adds no drift.
    """
    a = _positive("radius", radius)
    x = _separation(h) / a
    lam = np.asarray(wall_drag_normal(x))
    return _out(-_positive("D_inf", D_inf) * np.asarray(wall_drag_normal_derivative(x)) / (a * lam**2))


def sedimentation_length(
    radius: float,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    T: float = T_DEFAULT,
) -> float:
    """k_B T / ((rho_p - rho) V_p g) [m], the decay length of the barometric distribution.

    About 16 um for the d = 1 um latex sphere of SPEC 10 (rho_p = 1050,
    rho = 1000); negative for a sphere lighter than the fluid (it creams),
    math.inf when neutrally buoyant or g = 0.
    """
    w = particle_weight(radius, rho_p, rho, g)
    return math.inf if w == 0.0 else K_B * _positive("T", T) / w


def _barometric(z: ArrayLike, height: float, ell: float, cdf: bool) -> Floats:
    zz = np.asarray(z, dtype=float)
    H = _positive("height", height)
    inside = (zz >= 0.0) & (zz <= H)
    zc = np.clip(zz, 0.0, H)
    if math.isinf(ell):
        out = zc / H if cdf else np.where(inside, 1.0 / H, 0.0)
        return _out(np.asarray(out, dtype=float))
    s = abs(1.0 / ell)
    norm = -math.expm1(-s * H)  # 1 - e^(-sH), no overflow for sH of thousands
    if ell > 0.0:  # heavy: density falls with z
        out = -np.expm1(-s * zc) / norm if cdf else np.where(inside, s * np.exp(-s * zc) / norm, 0.0)
    elif cdf:  # light: the mirror image, density rising towards H
        out = (np.exp(-s * (H - zc)) - math.exp(-s * H)) / norm
    else:
        out = np.where(inside, s * np.exp(-s * (H - zc)) / norm, 0.0)
    return _out(np.asarray(out, dtype=float))


def barometric_distribution(
    z: ArrayLike,
    height: float,
    radius: float,
    *,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    T: float = T_DEFAULT,
) -> Floats:
    """Equilibrium pdf [1/m] of the height z of a Brownian sphere in a closed box (issue 10 acceptance).

    p(z) = exp(-z/l) / (l (1 - exp(-H/l))) on 0 <= z <= H, 0 outside, with
    l = sedimentation_length: the Boltzmann distribution exp(-(rho_p - rho)
    V g z / k_B T), normalised. Measure z from the lowest position the centre
    can reach (the centre height minus a over a wall) and take H as the
    range the centre can travel (box height minus d). Hydrodynamic wall
    corrections change how fast it is reached, not the distribution.
    """
    return _barometric(z, height, sedimentation_length(radius, rho_p, rho, g, T), cdf=False)


def barometric_cdf(
    z: ArrayLike,
    height: float,
    radius: float,
    *,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    T: float = T_DEFAULT,
) -> Floats:
    """Cumulative distribution of barometric_distribution: (1 - e^(-z/l)) / (1 - e^(-H/l)), clipped to [0, 1].

    For comparing binned particle heights: the expected fraction in a bin is
    the difference of this at its edges.
    """
    return _barometric(z, height, sedimentation_length(radius, rho_p, rho, g, T), cdf=True)


# --- Van der Waals kernels (a = effective radius) -------------------------------------
#
# Each kernel returns F or V for h > 0; the force is the exact -dV/dh of the
# energy next to it (tests/test_physics.py checks by finite differences).


def _one_minus_log1p_ratio(u: FloatArray) -> FloatArray:
    """1 - ln(1 + u)/u without cancellation for small u (Gregory energy bracket)."""
    out = np.empty_like(u)
    small = u < 0.1
    us = u[small]
    # (u - ln(1+u))/u = sum_{k>=2} (-1)^k u^(k-1)/k; 20 terms reach 1e-17 at u = 0.1.
    acc = np.zeros_like(us)
    for k in range(21, 1, -1):
        acc = acc * us + (-1.0) ** k / k
    out[small] = acc * us
    ul = u[~small]
    out[~small] = 1.0 - np.log1p(ul) / ul
    return out


def _gregory_force(h: FloatArray, a: float, A: float, lam: float) -> FloatArray:
    """Gregory 1981 (4.21): F = -A a / (6 h^2) / (1 + 5.32 h/lambda)."""
    return -A * a / (6.0 * h**2) / (1.0 + GREGORY_B * h / lam)


def _gregory_energy(h: FloatArray, a: float, A: float, lam: float) -> FloatArray:
    """Gregory 1981 (4.19): V = -A a/(6h) [1 - (b h/lambda) ln(1 + lambda/(b h))]."""
    return -A * a / (6.0 * h) * _one_minus_log1p_ratio(lam / (GREGORY_B * h))


def _sk_force(h: FloatArray, a: float, A: float, lam: float, c: float) -> FloatArray:
    """Schenkel-Kitchener: -dV/dh of V = -A a/(6h)/(1 + c h/lambda) (4.23, 4.25)."""
    p = c * h / lam
    return -A * a / (6.0 * h**2) * (1.0 + 2.0 * p) / (1.0 + p) ** 2


def _sk_energy(h: FloatArray, a: float, A: float, lam: float, c: float) -> FloatArray:
    """Schenkel-Kitchener energy V = -A a/(6h) / (1 + c h/lambda) (4.23, 4.25)."""
    return -A * a / (6.0 * h) / (1.0 + c * h / lam)


def _czarnecki_coefficients(lam: float) -> tuple[float, float, float]:
    return (
        2.45 * lam / (60.0 * math.pi),
        2.17 * lam**2 / (720.0 * math.pi**2),
        0.59 * lam**3 / (5040.0 * math.pi**3),
    )


def _czarnecki_energy(h: FloatArray, a: float, A: float, lam: float) -> FloatArray:
    """Czarnecki sphere-half-space energy (4.26).

    Each bracket of (4.26) is a difference of two ~1/h terms that cancel for
    h >> a; written over a common denominator it is cancellation-free:
    (h-a)/h^2 - (h+3a)/(h+2a)^2 = -4a^3 / (h^2 (h+2a)^2), etc.
    """
    c1, c2, c3 = _czarnecki_coefficients(lam)
    s = h + 2.0 * a
    a3 = a**3
    f1 = -4.0 * a3 / (h**2 * s**2)
    f2 = -16.0 * a3 * (h + a) / (h**3 * s**3)
    f3 = -8.0 * a3 * (5.0 * h**2 + 10.0 * a * h + 6.0 * a**2) / (h**4 * s**4)
    return A * (c1 * f1 - c2 * f2 + c3 * f3)


def _czarnecki_force(h: FloatArray, a: float, A: float, lam: float) -> FloatArray:
    """Czarnecki force -dV/dh (4.27), brackets over common denominators as in the energy."""
    c1, c2, c3 = _czarnecki_coefficients(lam)
    s = h + 2.0 * a
    a3 = a**3
    g1 = 16.0 * a3 * (h + a) / (h**3 * s**3)
    g2 = 16.0 * a3 * (5.0 * h**2 + 10.0 * a * h + 6.0 * a**2) / (h**4 * s**4)
    g3 = 48.0 * a3 * (h + a) * (5.0 * h**2 + 10.0 * a * h + 8.0 * a**2) / (h**5 * s**5)
    return -A * (c1 * g1 - c2 * g2 + c3 * g3)


VdwKernel = Callable[[FloatArray, float, float, float], FloatArray]

#: Model name -> (force, energy) kernels, sphere-plate (SPEC 3.1).
_VDW_WALL: dict[str, tuple[VdwKernel, VdwKernel]] = {
    "none": (lambda h, a, A, lam: np.zeros_like(h), lambda h, a, A, lam: np.zeros_like(h)),
    "Gregory": (_gregory_force, _gregory_energy),
    "SchenkelKitchener": (
        lambda h, a, A, lam: _sk_force(h, a, A, lam, SK_WALL_C),
        lambda h, a, A, lam: _sk_energy(h, a, A, lam, SK_WALL_C),
    ),
    "Czarnecki": (_czarnecki_force, _czarnecki_energy),
}

#: Model name -> (force, energy) kernels, sphere-sphere with reduced radius (SPEC 3.3).
_VDW_SPHERE: dict[str, tuple[VdwKernel, VdwKernel]] = {
    "none": _VDW_WALL["none"],
    "Gregory": _VDW_WALL["Gregory"],
    "SchenkelKitchener": (
        lambda h, a, A, lam: _sk_force(h, a, A, lam, SK_SPHERE_C),
        lambda h, a, A, lam: _sk_energy(h, a, A, lam, SK_SPHERE_C),
    ),
}


def _vdw(
    table: dict[str, tuple[VdwKernel, VdwKernel]],
    accepted: tuple[str, ...],
    which: int,
    model: str,
    h: ArrayLike,
    a: float,
    hamaker: float,
    wavelength: float,
) -> Floats:
    kernel = table[_model("vdw", model, accepted)][which]
    return _out(kernel(_separation(h), a, _finite("hamaker", hamaker), _positive("wavelength", wavelength)))


def vdw_force(
    model: str,
    h: ArrayLike,
    radius: float,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
) -> Floats:
    """Van der Waals sphere-plate force [N], negative = attractive (SPEC 3.1).

    Gregory 1981, Eq. 4.21; Schenkel-Kitchener, Eq. 4.25 (c = 14);
    Czarnecki, Eq. 4.27 (valid for h > lambda/(4 pi)).
    """
    return _vdw(_VDW_WALL, VDW_MODELS, 0, model, h, _positive("radius", radius), hamaker, wavelength)


def vdw_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
) -> Floats:
    """Van der Waals sphere-plate energy [J]; vdw_force = -d/dh of it (SPEC 3.1).

    Gregory 1981, Eq. 4.19 (a2 -> inf); Schenkel-Kitchener sphere-plate energy
    of Eq. 4.25; Czarnecki, Eq. 4.26.
    """
    return _vdw(_VDW_WALL, VDW_MODELS, 1, model, h, _positive("radius", radius), hamaker, wavelength)


def reduced_radius(a1: float, a2: float) -> float:
    """Reduced radius a1 a2 / (a1 + a2) of the sphere-sphere Derjaguin forms (SPEC 3.3)."""
    a1 = _positive("a1", a1)
    a2 = _positive("a2", a2)
    return a1 * a2 / (a1 + a2)


def vdw_force_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
) -> Floats:
    """Van der Waals sphere-sphere force [N] with the reduced radius (SPEC 3.3).

    Gregory 1981, Eq. 4.20; Schenkel-Kitchener with 11.12 instead of 14,
    Eq. 4.23 -- so, unlike Gregory, it does not tend to the wall form as
    a2 -> inf. Czarnecki (4.26) is a sphere-half-space result with no
    sphere-sphere counterpart: it raises PycolloidError.
    """
    return _vdw(
        _VDW_SPHERE, VDW_SPHERE_SPHERE_MODELS, 0, model, h, reduced_radius(a1, a2), hamaker, wavelength
    )


def vdw_energy_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
) -> Floats:
    """Van der Waals sphere-sphere energy [J], reduced radius (Gregory 1981, Eq. 4.19; SK, Eq. 4.23)."""
    return _vdw(
        _VDW_SPHERE, VDW_SPHERE_SPHERE_MODELS, 1, model, h, reduced_radius(a1, a2), hamaker, wavelength
    )


# --- double-layer kernels (Gregory 1975, linear Poisson-Boltzmann) -----------------
#
# With x = kappa h and q = exp(-x) every hyperbolic function is written in
# exponentials (SPEC 3.2 numerics): 1/sinh x = 2q/(1 - q^2),
# coth x - 1 = 2q^2/(1 - q^2), 1 - q^2 = -expm1(-2x). No overflow, and no
# cancellation up to kappa h of thousands (results underflow to 0 there).


def _log1mexp(t: FloatArray) -> FloatArray:
    """ln(1 - exp(-t)) for t > 0, accurate at both ends (Maechler 2012)."""
    out = np.empty_like(t)
    small = t < _LN2
    out[small] = np.log(-np.expm1(-t[small]))
    out[~small] = np.log1p(-np.exp(-t[~small]))
    return out


def _edl_force_bracket(model: str, x: FloatArray, yp: float, yw: float) -> FloatArray:
    """F / (2 pi a n k_B T / kappa) for the model at x = kappa h (4.33, 4.36, 4.38)."""
    q = np.exp(-x)
    if model == "LSA":
        return 64.0 * math.tanh(yp / 4.0) * math.tanh(yw / 4.0) * q
    den = -np.expm1(-2.0 * x)
    coth_m1 = 2.0 * q * q / den  # coth x - 1
    csch = 2.0 * q / den  # 1 / sinh x
    sign = 1.0 if model == "constantCharge" else -1.0
    return sign * (yp**2 + yw**2) * coth_m1 + 2.0 * yp * yw * csch


def _edl_energy_bracket(model: str, x: FloatArray, yp: float, yw: float) -> FloatArray:
    """V / (2 pi a n k_B T / kappa^2): the Derjaguin integral int_x^inf bracket dx'.

    int_x^inf (coth s - 1) ds = -ln(1 - e^(-2x)) and int_x^inf ds/sinh s =
    ln((1 + e^(-x))/(1 - e^(-x))), so V = int_h^inf F dh' and F = -dV/dh
    exactly. Constant potential is then the Hogg-Healy-Fuerstenau (1966)
    energy pi eps a [2 psi_p psi_w ln((1+q)/(1-q)) + (psi_p^2 + psi_w^2) ln(1-q^2)];
    constant charge flips the sign of the ln(1 - q^2) term (Wiese-Healy 1970).
    LSA: V = 128 pi a gamma_p gamma_w (n k_B T/kappa^2) e^(-x).
    """
    if model == "LSA":
        return 64.0 * math.tanh(yp / 4.0) * math.tanh(yw / 4.0) * np.exp(-x)
    ln_1mq2 = _log1mexp(2.0 * x)  # ln(1 - q^2)
    ln_ratio = np.log1p(np.exp(-x)) - _log1mexp(x)  # ln((1+q)/(1-q))
    sign = 1.0 if model == "constantCharge" else -1.0
    return -sign * (yp**2 + yw**2) * ln_1mq2 + 2.0 * yp * yw * ln_ratio


def _edl(
    which: int,
    model: str,
    h: ArrayLike,
    a: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float,
    T: float,
    eps_r: float,
) -> Floats:
    _model("edl", model, EDL_MODELS)
    hh = _separation(h)
    kappa = debye_kappa(concentration, valence, T, eps_r)
    yp = reduced_potential(zeta_p, valence, T)
    yw = reduced_potential(zeta_w, valence, T)
    if model == "none":
        return _out(np.zeros_like(hh))
    nkt = 1000.0 * concentration * N_A * K_B * T
    x = kappa * hh
    if which == 0:
        return _out(2.0 * math.pi * a * nkt / kappa * _edl_force_bracket(model, x, yp, yw))
    return _out(2.0 * math.pi * a * nkt / kappa**2 * _edl_energy_bracket(model, x, yp, yw))


def edl_force(
    model: str,
    h: ArrayLike,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Double-layer sphere-plate force [N], positive = repulsive (SPEC 3.2, Derjaguin Eq. 4.31).

    constantCharge: Eq. 4.28 -> 4.33; constantPotential: Eq. 4.35 -> 4.36;
    LSA: Eq. 4.37 -> 4.38, F = 128 pi a gamma_p gamma_w (n k_B T/kappa) e^(-kappa h).
    """
    a = _positive("radius", radius)
    return _edl(0, model, h, a, concentration, zeta_p, zeta_w, valence, T, eps_r)


def edl_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    concentration: float,
    zeta_p: float,
    zeta_w: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Double-layer sphere-plate energy V = int_h^inf F dh' [J], so edl_force = -dV/dh exactly.

    Closed-form Derjaguin integrals of Eqs. 4.33 (constant charge, Wiese-Healy),
    4.36 (constant potential, Hogg-Healy-Fuerstenau) and 4.38 (LSA).
    """
    a = _positive("radius", radius)
    return _edl(1, model, h, a, concentration, zeta_p, zeta_w, valence, T, eps_r)


def edl_force_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Double-layer sphere-sphere force [N] with the reduced radius (SPEC 3.3).

    Eq. 4.32 (constant charge), 4.34 with the "- 1" after coth restored
    (constant potential, SPEC Decision), 4.38 (LSA).
    """
    return _edl(0, model, h, reduced_radius(a1, a2), concentration, zeta_1, zeta_2, valence, T, eps_r)


def edl_energy_sphere_sphere(
    model: str,
    h: ArrayLike,
    a1: float,
    a2: float,
    concentration: float,
    zeta_1: float,
    zeta_2: float,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Double-layer sphere-sphere energy [J], reduced radius; Derjaguin integral of Eqs. 4.32/4.34/4.38."""
    return _edl(1, model, h, reduced_radius(a1, a2), concentration, zeta_1, zeta_2, valence, T, eps_r)


# --- hydrophobic force (SPEC 9, Eqs. 4.39-4.41) ------------------------------------------

HYDROPHOBIC_MODELS: tuple[str, ...] = ("none", "exponential", "powerLaw", "doubleExponential")

#: Constants each model needs (keyword arguments of hydrophobic_force).
_HYDROPHOBIC_KEYS: dict[str, tuple[str, ...]] = {
    "none": (),
    "exponential": ("C0", "D0"),
    "powerLaw": ("K",),
    "doubleExponential": ("C1", "D1", "C2", "D2"),
}


def _hydrophobic(
    which: int, model: str, h: ArrayLike, a: float, constants: dict[str, float | None]
) -> Floats:
    _model("hydrophobic", model, HYDROPHOBIC_MODELS)
    hh = _separation(h)
    need = _HYDROPHOBIC_KEYS[model]
    missing = [k for k in need if constants[k] is None]
    if missing:
        raise PycolloidError(
            f"hydrophobic model {model!r} needs {', '.join(need)}; missing: {', '.join(missing)}"
        )
    c = {k: float(constants[k]) for k in need}  # type: ignore[arg-type]
    for k in need:
        (_positive if k.startswith("D") else _finite)(k, c[k])
    if model == "none":
        out = np.zeros_like(hh)
    elif model == "exponential":
        decay = np.exp(-hh / c["D0"])
        out = a * c["C0"] * (decay if which == 0 else c["D0"] * decay)
    elif model == "powerLaw":
        out = -a * c["K"] / (6.0 * hh**2) if which == 0 else -a * c["K"] / (6.0 * hh)
    else:
        e1, e2 = np.exp(-hh / c["D1"]), np.exp(-hh / c["D2"])
        if which == 0:
            out = a * (c["C1"] * e1 + c["C2"] * e2)
        else:
            out = a * (c["C1"] * c["D1"] * e1 + c["C2"] * c["D2"] * e2)
    return _out(np.asarray(out, dtype=float))


def hydrophobic_force(
    model: str,
    h: ArrayLike,
    radius: float,
    *,
    C0: float | None = None,
    D0: float | None = None,
    K: float | None = None,
    C1: float | None = None,
    D1: float | None = None,
    C2: float | None = None,
    D2: float | None = None,
) -> Floats:
    """Hydrophobic sphere-plate force [N], positive = repulsive like every force here (SPEC 9).

    Surface-force-apparatus forms, F/R with R the sphere radius (Derjaguin;
    pass reduced_radius(a1, a2) for two spheres), H = h:
    - exponential (4.39): F/R = C0 exp(-H/D0). C0 [N/m] is the force/radius
      extrapolated to contact, negative for attraction; D0 [m] the decay
      length. Israelachvili & Pashley (1982, 1984) fitted C0 = -0.14 N/m,
      D0 = 1.0 nm between surfactant-coated mica; reported decay lengths run
      from about 1 to tens of nm.
    - powerLaw (4.40): F/R = -K/(6 H^2), the Van der Waals form with the
      hydrophobic force constant K [J] in place of A (Yoon & Ravishankar
      1994/1996): K > 0 attracts; about 1e-20 J for weakly to 1e-17 J for
      strongly hydrophobic surfaces, against A ~ 1e-20 J.
    - doubleExponential (4.41): F/R = C1 exp(-H/D1) + C2 exp(-H/D2), a
      short-range (D1 ~ 1-2 nm) and a long-range part (D2 ~ 5-30 nm), C1, C2
      [N/m] negative for attraction (Christenson & Claesson 1988; Rabinovich
      & Yoon 1994).
    The typical magnitudes are indications from those papers; the model has no
    default constants, pass the ones the model needs (PycolloidError names any
    missing). Decay lengths must be > 0.
    """
    kw = {"C0": C0, "D0": D0, "K": K, "C1": C1, "D1": D1, "C2": C2, "D2": D2}
    return _hydrophobic(0, model, h, _positive("radius", radius), kw)


def hydrophobic_energy(
    model: str,
    h: ArrayLike,
    radius: float,
    *,
    C0: float | None = None,
    D0: float | None = None,
    K: float | None = None,
    C1: float | None = None,
    D1: float | None = None,
    C2: float | None = None,
    D2: float | None = None,
) -> Floats:
    """Hydrophobic sphere-plate energy V = int_h^inf F dh' [J], so hydrophobic_force = -dV/dh.

    exponential: R C0 D0 exp(-H/D0); powerLaw: -K R/(6 H);
    doubleExponential: R (C1 D1 exp(-H/D1) + C2 D2 exp(-H/D2)).
    """
    kw = {"C0": C0, "D0": D0, "K": K, "C1": C1, "D1": D1, "C2": C2, "D2": D2}
    return _hydrophobic(1, model, h, _positive("radius", radius), kw)


# --- total DLVO interaction with a wall --------------------------------------------


def _zetas(concentration: float, zeta_p: float | None, zeta_w: float | None) -> tuple[float, float]:
    if zeta_p is not None and zeta_w is not None:
        return float(zeta_p), float(zeta_w)
    tp, tw = zeta_potentials(concentration)
    return (tp if zeta_p is None else float(zeta_p)), (tw if zeta_w is None else float(zeta_w))


def colloidal_energy(
    vdw: str,
    edl: str,
    h: ArrayLike,
    radius: float,
    *,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    concentration: float = CONCENTRATION_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> Floats:
    """Total DLVO sphere-plate energy V_vdw + V_edl [J] (SPEC 3.1-3.2, no cutoff).

    Zeta potentials left as None come from the SPEC 10 table for the concentration.
    """
    zp, zw = _zetas(concentration, zeta_p, zeta_w)
    v = vdw_energy(vdw, h, radius, hamaker, wavelength)
    e = edl_energy(edl, h, radius, concentration, zp, zw, valence, T, eps_r)
    return _out(np.asarray(v + e))


def colloidal_force(
    vdw: str,
    edl: str,
    h: ArrayLike,
    radius: float,
    *,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    concentration: float = CONCENTRATION_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
    cutoff: float | None = None,
    force_limit: float | None = None,
) -> Floats:
    """Scalar colloidal force F_vdw + F_edl [N] as the solver applies it (SPEC 3, Algorithm 4).

    Zero unless 0 < h < cutoff (cutoff None: the SPEC default 10 d = 20 radius;
    math.inf: no cutoff); |F| clipped to force_limit (None: no clipping).
    Unlike the model functions, h may be <= 0 here (the force is then 0).
    Zeta potentials left as None come from the SPEC 10 table.
    """
    a = _positive("radius", radius)
    cut = 20.0 * a if cutoff is None else _positive("cutoff", cutoff, allow_inf=True)
    limit = None if force_limit is None else _positive("force_limit", force_limit)
    zp, zw = _zetas(concentration, zeta_p, zeta_w)
    hh = np.asarray(h, dtype=float)
    out = np.zeros_like(hh)
    inside = (hh > 0.0) & (hh < cut)
    if np.any(inside):
        hi = hh[inside]
        out[inside] = np.asarray(vdw_force(vdw, hi, a, hamaker, wavelength)) + np.asarray(
            edl_force(edl, hi, a, concentration, zp, zw, valence, T, eps_r)
        )
    else:  # still validate the model names and properties
        _model("vdw", vdw, VDW_MODELS)
        _model("edl", edl, EDL_MODELS)
        debye_kappa(concentration, valence, T, eps_r)
    if limit is not None:
        out = np.clip(out, -limit, limit)
    return _out(out)


# --- extrema and equilibrium --------------------------------------------------------

_SCAN = np.geomspace(1e-11, 1e-5, 4001)  #: 0.01 nm .. 10 um, 0.35 % steps
_XTOL = 1e-22
_RTOL = 4.0 * np.finfo(float).eps


def _crossings(values: FloatArray, rising: bool) -> NDArray[np.intp]:
    """Indices i with a sign change values[i] -> values[i+1] (rising: - to +)."""
    lo, hi = values[:-1], values[1:]
    if rising:
        return np.flatnonzero((lo < 0.0) & (hi >= 0.0))
    return np.flatnonzero((lo > 0.0) & (hi <= 0.0))


def _root(f: Callable[[float], float], i: int) -> float:
    return float(brentq(f, _SCAN[i], _SCAN[i + 1], xtol=_XTOL, rtol=_RTOL, maxiter=500))


class _Wall:
    """Uncut DLVO force/energy of one particle-wall configuration, for root finding."""

    def __init__(
        self,
        vdw: str,
        edl: str,
        radius: float,
        *,
        hamaker: float,
        wavelength: float,
        concentration: float,
        zeta_p: float | None,
        zeta_w: float | None,
        valence: float,
        T: float,
        eps_r: float,
    ) -> None:
        self.vdw = _model("vdw", vdw, VDW_MODELS)
        self.edl = _model("edl", edl, EDL_MODELS)
        self.a = _positive("radius", radius)
        zp, zw = _zetas(concentration, zeta_p, zeta_w)
        self.kw: dict[str, float] = {
            "hamaker": hamaker,
            "wavelength": wavelength,
            "concentration": concentration,
            "zeta_p": zp,
            "zeta_w": zw,
            "valence": valence,
            "T": T,
            "eps_r": eps_r,
        }

    def force(self, h: ArrayLike) -> Floats:
        return colloidal_force(self.vdw, self.edl, h, self.a, cutoff=math.inf, **self.kw)

    def energy(self, h: ArrayLike) -> Floats:
        return colloidal_energy(self.vdw, self.edl, h, self.a, **self.kw)

    def barrier(self) -> tuple[float, float] | None:
        """Outermost local maximum of V: F rises through 0 with h."""
        idx = _crossings(np.asarray(self.force(_SCAN)), rising=True)
        if idx.size == 0:
            return None
        h = _root(lambda x: float(self.force(x)), int(idx[-1]))
        return float(self.energy(h)), h

    def outermost_stable_root(self, load: float) -> float | None:
        """Outermost h where F - load falls through 0 (stable), beyond the barrier."""
        b = self.barrier()
        if b is None:
            return None
        idx = _crossings(np.asarray(self.force(_SCAN)) - load, rising=False)
        idx = idx[_SCAN[idx + 1] > b[1]]
        if idx.size == 0:
            return None
        h = _root(lambda x: float(self.force(x)) - load, int(idx[-1]))
        return h if h > b[1] else None


def energy_barrier(
    vdw: str,
    edl: str,
    radius: float = RADIUS_DEFAULT,
    *,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    concentration: float = CONCENTRATION_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> tuple[float, float] | None:
    """DLVO energy barrier (height V [J], position h [m]), or None if V has no maximum (SPEC 3.4).

    The outermost local maximum of V_vdw + V_edl for 0.01 nm < h < 10 um,
    located to full double precision as the root of F = -dV/dh.
    """
    return _Wall(
        vdw,
        edl,
        radius,
        hamaker=hamaker,
        wavelength=wavelength,
        concentration=concentration,
        zeta_p=zeta_p,
        zeta_w=zeta_w,
        valence=valence,
        T=T,
        eps_r=eps_r,
    ).barrier()


def secondary_minimum(
    vdw: str,
    edl: str,
    radius: float = RADIUS_DEFAULT,
    *,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    concentration: float = CONCENTRATION_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> tuple[float, float] | None:
    """Secondary minimum (depth, h [m]) beyond the energy barrier, or None (SPEC 3.4).

    depth is the total energy V(h) [J] at the minimum: negative for an
    attractive well. Same as resting_separation with g = 0.
    """
    w = _Wall(
        vdw,
        edl,
        radius,
        hamaker=hamaker,
        wavelength=wavelength,
        concentration=concentration,
        zeta_p=zeta_p,
        zeta_w=zeta_w,
        valence=valence,
        T=T,
        eps_r=eps_r,
    )
    h = w.outermost_stable_root(0.0)
    return None if h is None else (float(w.energy(h)), h)


def particle_weight(radius: float, rho_p: float, rho: float, g: float) -> float:
    """Net weight (rho_p - rho) V_p g [N] of a sphere, V_p = 4/3 pi a^3 (Eq. 4.8)."""
    a = _positive("radius", radius)
    return (_positive("rho_p", rho_p) - _positive("rho", rho)) * 4.0 / 3.0 * math.pi * a**3 * _finite("g", g)


def resting_separation(
    vdw: str = "Gregory",
    edl: str = "LSA",
    radius: float = RADIUS_DEFAULT,
    *,
    rho_p: float = RHO_P_DEFAULT,
    rho: float = RHO_DEFAULT,
    g: float = G_DEFAULT,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    zeta_p: float | None = None,
    zeta_w: float | None = None,
    concentration: float = CONCENTRATION_DEFAULT,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> float | None:
    """Resting separation h* [m] of a particle settling onto a wall ("direct computation", SPEC 3.4).

    The outermost root of F_vdw(h) + F_edl(h) - (rho_p - rho) V_p g = 0
    beyond the energy barrier (g is the magnitude, directed into the wall),
    solved with brentq to full double precision. None when V has no barrier
    or the weight exceeds the repulsion (the particle reaches the wall), as at
    0.1 M with the SPEC 10 properties. Omitted arguments: SPEC 10 values;
    zeta potentials from the SPEC 10 table for the concentration.
    """
    w = _Wall(
        vdw,
        edl,
        radius,
        hamaker=hamaker,
        wavelength=wavelength,
        concentration=concentration,
        zeta_p=zeta_p,
        zeta_w=zeta_w,
        valence=valence,
        T=T,
        eps_r=eps_r,
    )
    return w.outermost_stable_root(particle_weight(radius, rho_p, rho, g))


class _Pair(_Wall):
    """Uncut DLVO sphere-sphere force/energy of two spheres (SPEC 3.3), for root finding."""

    def __init__(self, vdw: str, edl: str, a1: float, a2: float, **kw: float | None) -> None:
        super().__init__(vdw, edl, reduced_radius(a1, a2), **kw)  # type: ignore[arg-type]
        _model("vdw", vdw, VDW_SPHERE_SPHERE_MODELS)
        self.a1, self.a2 = float(a1), float(a2)
        k = self.kw
        self.vdw_args = (k["hamaker"], k["wavelength"])
        self.edl_args = (k["concentration"], k["zeta_p"], k["zeta_w"], k["valence"], k["T"], k["eps_r"])

    def force(self, h: ArrayLike) -> Floats:
        return _out(np.asarray(vdw_force_sphere_sphere(self.vdw, h, self.a1, self.a2, *self.vdw_args))
                    + np.asarray(edl_force_sphere_sphere(self.edl, h, self.a1, self.a2, *self.edl_args)))

    def energy(self, h: ArrayLike) -> Floats:
        return _out(np.asarray(vdw_energy_sphere_sphere(self.vdw, h, self.a1, self.a2, *self.vdw_args))
                    + np.asarray(edl_energy_sphere_sphere(self.edl, h, self.a1, self.a2, *self.edl_args)))


def pair_resting_separation(
    vdw: str = "Gregory",
    edl: str = "LSA",
    a1: float = RADIUS_DEFAULT,
    a2: float = RADIUS_DEFAULT,
    *,
    hamaker: float = HAMAKER_DEFAULT,
    wavelength: float = WAVELENGTH_DEFAULT,
    concentration: float = CONCENTRATION_DEFAULT,
    zeta_1: float | None = None,
    zeta_2: float | None = None,
    valence: float = VALENCE_DEFAULT,
    T: float = T_DEFAULT,
    eps_r: float = EPS_R_DEFAULT,
) -> float | None:
    """Resting separation h* [m] of two spheres under their mutual DLVO force alone (SPEC 3.3, 9).

    The outermost root of F_vdw_ss(h) + F_edl_ss(h) = 0 beyond the energy
    barrier where the force falls through zero (the secondary minimum of the
    pair energy), with the sphere-sphere forms of vdw_force_sphere_sphere and
    edl_force_sphere_sphere (reduced radius a1 a2/(a1 + a2)), solved with
    brentq to full double precision. None without a barrier or a minimum
    beyond it. Zeta potentials left as None are the particle's of the SPEC 10
    table for the concentration (identical particles, as the solver's
    particle-particle force). Czarnecki has no sphere-sphere form: PycolloidError.
    """
    if zeta_1 is None or zeta_2 is None:
        zp = zeta_potentials(concentration)[0]
        zeta_1 = zp if zeta_1 is None else zeta_1
        zeta_2 = zp if zeta_2 is None else zeta_2
    pair = _Pair(
        vdw,
        edl,
        a1,
        a2,
        hamaker=hamaker,
        wavelength=wavelength,
        concentration=concentration,
        zeta_p=zeta_1,
        zeta_w=zeta_2,
        valence=valence,
        T=T,
        eps_r=eps_r,
    )
    return pair.outermost_stable_root(0.0)


# --- deposition in channel flow: the Leveque solution (issue 9, item 4) ---------------

#: 1/(9^(1/3) Gamma(4/3)) = 0.5384: j = LEVEQUE_CONSTANT n_inf D^(2/3) gamma^(1/3) x^(-1/3).
LEVEQUE_CONSTANT: float = 1.0 / (9.0 ** (1.0 / 3.0) * math.gamma(4.0 / 3.0))


def _distance_along_wall(x: ArrayLike) -> FloatArray:
    arr = np.asarray(x, dtype=float)
    ok = np.isfinite(arr) & (arr > 0.0)
    if not np.all(ok):
        raise PycolloidError(
            f"distance x from the leading edge of the absorbing wall must be finite and > 0 m, "
            f"got {arr[~ok].ravel()[0]!r}"
        )
    return arr


def poiseuille_profile(y: ArrayLike, gap: float, mean_velocity: float) -> Floats:
    """Plane Poiseuille velocity u(y) = 6 U_mean (y/G)(1 - y/G) [m/s], y from the wall at y = 0 to G."""
    y = np.asarray(y, dtype=float)
    return 6.0 * mean_velocity * y * (gap - y) / _positive("gap", gap) ** 2


def poiseuille_wall_shear_rate(mean_velocity: float, gap: float) -> float:
    """Wall shear rate gamma = 6 U_mean / gap [1/s] of plane Poiseuille flow.

    u(y) = 6 U_mean (y/G)(1 - y/G) between plates a gap G apart: du/dy at y = 0.
    """
    return 6.0 * abs(_finite("mean_velocity", mean_velocity)) / _positive("gap", gap)


def leveque_flux(x: ArrayLike, n_inf: float, D: float, shear_rate: float) -> Floats:
    """Deposition flux j(x) = 0.5384 n_inf D^(2/3) gamma^(1/3) x^(-1/3) [1/(m^2 s)] (Leveque 1928).

    Convective diffusion in the linear shear u = gamma y next to a perfectly
    absorbing wall (n = 0 there) that starts at x = 0, n = n_inf [1/m^3]
    upstream and far away; 0.5384 = 1/(9^(1/3) Gamma(4/3)) (LEVEQUE_CONSTANT).
    D is the Stokes-Einstein diffusivity, gamma the wall shear rate
    (poiseuille_wall_shear_rate in a channel). Valid where leveque_peclet
    >> 1 and leveque_thickness << gap (see leveque_peclet); point particles
    without wall hydrodynamics, gravity or colloidal forces.
    """
    xx = _distance_along_wall(x)
    return _out(
        LEVEQUE_CONSTANT
        * _positive("n_inf", n_inf)
        * _positive("D", D) ** (2.0 / 3.0)
        * _positive("shear_rate", shear_rate) ** (1.0 / 3.0)
        * xx ** (-1.0 / 3.0)
    )


def leveque_thickness(x: ArrayLike, D: float, shear_rate: float) -> Floats:
    """Concentration boundary-layer thickness delta(x) = (9 D x / gamma)^(1/3) [m] of the Leveque solution.

    n/n_inf = P(1/3, eta^3) (regularised lower incomplete gamma), eta = y/delta: 0.90 at y = delta.
    """
    xx = _distance_along_wall(x)
    return _out((9.0 * _positive("D", D) * xx / _positive("shear_rate", shear_rate)) ** (1.0 / 3.0))


def leveque_peclet(x: ArrayLike, D: float, shear_rate: float) -> Floats:
    """Local Peclet number Pe_x = gamma x^2 / D of the Leveque problem (our definition).

    The ratio of streamwise convection at the layer's edge to diffusion over x:
    delta/x = (9/Pe_x)^(1/3), so streamwise diffusion, which the Leveque
    solution neglects, is O(Pe_x^(-2/3)). The solution holds along a wall of
    length L in a channel of gap G when, over the part compared (the middle
    80 %, 0.1 L <= x <= 0.9 L):
    - Pe_x >> 1 at x = 0.1 L (take >= 1e3: delta/x <= 0.21), and
    - delta(0.9 L) << G (take <= 0.1 G: the parabolic profile is linear to
      10 % across the layer, and the layer stays clear of the other wall).
    Since delta/G = (9 D x / (gamma G^3))^(1/3), that is a channel Peclet
    number gamma G^3/(D L) >= 9 * 0.9 / 1e-3 = 8100 together with the first.
    """
    xx = _distance_along_wall(x)
    return _out(_positive("shear_rate", shear_rate) * xx**2 / _positive("D", D))
