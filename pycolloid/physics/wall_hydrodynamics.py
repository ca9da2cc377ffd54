"""Hydrodynamic wall corrections of the drag on a sphere near a plane wall (Brenner 1961;
Goldman, Cox & Brenner 1967; O'Neill 1964) and the closed forms the solver uses."""

from __future__ import annotations

import math
from typing import overload

import numpy as np
from numpy.typing import ArrayLike

from pycolloid.errors import PycolloidError
from pycolloid.physics._validation import ArrayInput, FloatArray, Floats, _finite, _out

# --- hydrodynamic wall corrections ---------------------------------------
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


@overload
def brenner_series(h_over_a: float, terms: int | None = ...) -> float: ...
@overload
def brenner_series(h_over_a: ArrayInput, terms: int | None = ...) -> FloatArray: ...
@overload
def brenner_series(h_over_a: ArrayLike, terms: int | None = ...) -> Floats: ...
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


@overload
def wall_drag_normal(h_over_a: float) -> float: ...
@overload
def wall_drag_normal(h_over_a: ArrayInput) -> FloatArray: ...
@overload
def wall_drag_normal(h_over_a: ArrayLike) -> Floats: ...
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
    (at h/a = 0.06), more than the required 0.5 %.
    """
    x = _gap_ratio(h_over_a)
    r, _ = _perp_rational(x)
    return _out(1.0 / x + 0.2 * np.log1p(1.0 / x) + r)


@overload
def wall_drag_normal_derivative(h_over_a: float) -> float: ...
@overload
def wall_drag_normal_derivative(h_over_a: ArrayInput) -> FloatArray: ...
@overload
def wall_drag_normal_derivative(h_over_a: ArrayLike) -> Floats: ...
def wall_drag_normal_derivative(h_over_a: ArrayLike) -> Floats:
    """d lambda_perp / d(h/a) of wall_drag_normal, analytic (negative: drag falls with distance).

    -1/x^2 - (1/5)/(x (1 + x)) + R'(x), R'(x) = (N' D - N D')/D^2 with N, D the
    cubic numerator and denominator of wall_drag_normal.
    """
    x = _gap_ratio(h_over_a)
    _, dr = _perp_rational(x)
    return _out(-1.0 / x**2 - 0.2 / (x * (1.0 + x)) + dr)


@overload
def faxen_parallel(h_over_a: float) -> float: ...
@overload
def faxen_parallel(h_over_a: ArrayInput) -> FloatArray: ...
@overload
def faxen_parallel(h_over_a: ArrayLike) -> Floats: ...
def faxen_parallel(h_over_a: ArrayLike) -> Floats:
    """Far-field lambda_par of Faxen: 1/(1 - 9/16 r + 1/8 r^3 - 45/256 r^4 - 1/16 r^5), r = a/(h + a).

    Within 1e-4 of the exact solution for h/a > 2.7, 1 % off at h/a = 0.54.
    """
    r = 1.0 / (1.0 + _gap_ratio(h_over_a))
    return _out(1.0 / (1.0 - r * (9.0 / 16.0 - r * r * (1.0 / 8.0 - r * (45.0 / 256.0 + r / 16.0)))))


@overload
def gcb_parallel_lubrication(h_over_a: float, constant: float = ...) -> float: ...
@overload
def gcb_parallel_lubrication(h_over_a: ArrayInput, constant: float = ...) -> FloatArray: ...
@overload
def gcb_parallel_lubrication(h_over_a: ArrayLike, constant: float = ...) -> Floats: ...
def gcb_parallel_lubrication(h_over_a: ArrayLike, constant: float = 0.9588) -> Floats:
    """Near-contact lambda_par of Goldman, Cox & Brenner (1967, Part I): -(8/15) ln(h/a) + 0.9588.

    The exact solution tends to -(8/15) ln(h/a) + 0.9543 (text of wall_drag_parallel);
    pass constant=0.9543 for that.
    """
    return _out(-8.0 / 15.0 * np.log(_gap_ratio(h_over_a)) + _finite("constant", constant))


@overload
def wall_drag_parallel(h_over_a: float) -> float: ...
@overload
def wall_drag_parallel(h_over_a: ArrayInput) -> FloatArray: ...
@overload
def wall_drag_parallel(h_over_a: ArrayLike) -> Floats: ...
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


@overload
def wall_shear_force_factor(h_over_a: float) -> float: ...
@overload
def wall_shear_force_factor(h_over_a: ArrayInput) -> FloatArray: ...
@overload
def wall_shear_force_factor(h_over_a: ArrayLike) -> Floats: ...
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
