"""Screw (helical) motions as class-1 rational spline motions with a certified axial error.

MATH.md §7.  A screw motion (rotation angle ``theta`` about an axis, shift
``h theta / (2 pi)`` along it, ``h`` the pitch) is not rational, but its
rotation is: with ``t = tan(theta/2)`` the rotation part ``d = 1 + t n`` is
exact (``xi = 1 + t^2``), and the Study condition holds for any rational axial
shift.  Each segment of rotation angle ``alpha`` uses ``t in [-tau, tau]``,
``tau = tan(alpha/4)``, ``v0* = 1`` and the axial part ``P(t) / xi(t)`` with an
odd polynomial ``P`` of degree ``n`` close to ``(h/pi)(1 + t^2) atan t``: the
only error is axial, every cross-section is an exact congruent copy of the
profile, and at the segment ends (``P`` interpolates there) it is the exact
pose.  Segments are the base segment rotated by ``phi_j`` and lifted by
``h phi_j / (2 pi)``; they join with equal homogeneous matrices (C0 as
homogeneous polynomials, knots of multiplicity m) and with equal velocities
(the motion is C1 in t: ``dtheta/dt`` and the axial speed are even in the
local t), i.e. G1 surfaces; curvature jumps by the second derivative of the
(odd) axial error, below ``tol`` scale.

**Fit**: near-minimax (Lawson's iteratively reweighted least squares) of
``max |P/xi - (h/pi) atan t|`` over odd ``P`` with ``P(tau)`` exact.
**Certified bound** (not sampled): with the Taylor polynomial ``T_N`` of atan
(alternating series, remainder ``<= tau^(2N+3)/(2N+3)``),
``|e| <= |Q / xi| + (|h|/pi) tau^(2N+3)/(2N+3)``, ``Q = P - (h/pi) xi T_N``;
``Q / xi`` is a rational Bézier on each of 16 subintervals of ``[0, tau]`` (the
error is odd), so it lies between the smallest and largest ratio of its
Bernstein coefficients ``Q_i / W_i`` (computed exactly in Fractions from the
float coefficients).  A term for the float rounding of ``h/pi`` is added.

**Segment angle and degree**: for each odd degree 3..13 the largest segment
angle (<= 120 degrees) whose bound stays below the target, then the pair with
the fewest poles ``S * n + 1`` in the rotation direction (S segments).

>>> import RationalMotion as rm
>>> S = rm.motions.screw(2, turns=3, tol=1e-6)
>>> S.klass, S.max_axial_error <= 1e-6
(1, True)
"""
from __future__ import annotations

import functools
import math
import warnings
from fractions import Fraction

import numpy as np

from .design import SplineMotion, _qmul
from .nurbs import NurbsCurve

__all__ = ["screw", "ScrewMotion", "AxisCrossingWarning", "segment_table"]

_EPS = np.finfo(float).eps
_MAX_ANGLE = 2 * math.pi / 3           # tau = tan(30 deg) ~ 0.577: fast Taylor bound
_DEGREES = (3, 5, 7, 9, 11, 13)


class AxisCrossingWarning(UserWarning):
    """The profile meets the screw axis: the helical surface intersects itself."""


# -- the base segment: fit and certified bound (normalized: h/pi = 1) --------------------
@functools.lru_cache(maxsize=512)
def _fit(n, tau):
    """Odd P (monomial coefficients, degree n) with P(tau) = (1 + tau^2) atan(tau),
    near-minimax for max |P/(1+t^2) - atan t| on [-tau, tau]; and its sampled error."""
    J = (n - 1) // 2
    x = np.cos(np.linspace(0, math.pi / 2, 200))[::-1]          # [0, 1], dense at 1
    t = tau * x
    f = np.arctan(t)
    w = 1 / (1 + t * t)
    # odd Chebyshev basis T_{2j+1}(x) (well conditioned), weights 1/(1+t^2)
    A = np.stack([np.cos((2 * j + 1) * np.arccos(np.clip(x, -1, 1))) for j in range(J + 1)],
                 axis=1) * w[:, None]
    end = np.array([1.0] * (J + 1))                                  # T_k(1) = 1
    fend = (1 + tau * tau) * math.atan(tau)
    lam = np.full(len(x), 1.0 / len(x))
    coef = None
    for _ in range(30):
        G = A.T @ (A * lam[:, None])
        rhs = A.T @ (lam * f)
        K = np.zeros((J + 2, J + 2))
        K[:J + 1, :J + 1] = G
        K[:J + 1, J + 1] = end
        K[J + 1, :J + 1] = end
        sol = np.linalg.solve(K, np.concatenate([rhs, [fend]]))
        coef = sol[:J + 1]
        r = np.abs(A @ coef - f)
        lam = lam * (r + 1e-300)
        lam /= lam.sum()
    # Chebyshev in x = t / tau -> monomial in t
    mono = np.zeros(n + 1)
    for j, c in enumerate(coef):
        cheb = np.zeros(2 * j + 2)
        cheb[-1] = 1
        p = np.polynomial.chebyshev.cheb2poly(cheb)
        mono[:len(p)] += c * p / tau ** np.arange(len(p))
    mono[0::2] = 0.0
    # exact end interpolation after the change of basis: rescale the linear coefficient
    P = np.polynomial.Polynomial(mono)
    mono[1] += (fend - P(tau)) / tau
    err = float(np.max(np.abs(np.polynomial.Polynomial(mono)(t) * w - f)))
    return tuple(float(c) for c in mono), err


def _atan_taylor(c, K):
    """Exact Taylor coefficients a_1..a_K of atan about the rational c (a_0 = atan c is
    irrational and handled apart): a_{k+1} = g_k / (k+1), g = 1/(A + B u + u^2)."""
    A, B = 1 + c * c, 2 * c
    g = []
    for k in range(K):
        x = Fraction(1 if k == 0 else 0)
        if k >= 1:
            x -= B * g[k - 1]
        if k >= 2:
            x -= g[k - 2]
        g.append(x / A)
    return [Fraction(0)] + [g[k] / (k + 1) for k in range(K)]


def _bernstein_exact(coeffs, a, b, deg):
    """Exact Bernstein coefficients (degree deg) on [a, b] of the monomial coeffs."""
    w = b - a
    out = [Fraction(0)]
    for c in reversed(coeffs):                 # p(a + w s) by Horner in s
        nxt = [Fraction(0)] * (len(out) + 1)
        for i, x in enumerate(out):
            nxt[i] += x * a
            nxt[i + 1] += x * w
        nxt[0] += c
        out = nxt
    out = out[:deg + 1] + [Fraction(0)] * (deg + 1 - len(out))
    return [sum(Fraction(math.comb(k, j), math.comb(deg, j)) * out[j] for j in range(k + 1))
            for k in range(deg + 1)]


def _shift(coeffs, c):
    """Coefficients in u of p(c + u) (exact)."""
    out = [Fraction(0)]
    for x in reversed(coeffs):
        nxt = [Fraction(0)] * (len(out) + 1)
        for i, y in enumerate(out):
            nxt[i] += y * c
            nxt[i + 1] += y
        nxt[0] += x
        out = nxt
    return out[:len(coeffs)]


@functools.lru_cache(maxsize=512)
def _certified(n, tau, target, pieces=16):
    """Certified bound of max |P/(1+t^2) - atan t| on [-tau, tau] (normalized h/pi = 1).

    The error is odd: [0, tau] in ``pieces`` pieces of half-width rho about centres
    c.  On each, atan(c + u) = atan(c) + sum_{k<=K} a_k u^k + R with
    |R| <= rho^(K+1)/(K+1) (|atan^(m)| <= (m-1)!); then
    |e| <= max_i |Q_i| / W_i + |R| + |fl(atan c) - atan c| for the Bernstein
    coefficients of Q = P(c+u) - xi(c+u) T(u) and W = xi(c+u) on [-rho, rho].
    """
    mono, _ = _fit(n, tau)
    # cover [0, tau'] with tau' >= tau of small denominator (a bound on a larger
    # interval is a bound): short Fractions keep the exact arithmetic fast
    tf = Fraction(math.ceil(tau * 2 ** 20), 2 ** 20)
    rho = tf / (2 * pieces)
    K = 1
    while float(rho) ** (K + 1) / (K + 1) > 1e-4 * target:
        K += 1
    Pm = [Fraction(x) for x in mono]
    bound = 0.0
    for i in range(pieces):
        c = tf * (2 * i + 1) / (2 * pieces)
        a0 = math.atan(float(c))
        T = _atan_taylor(c, K)
        T[0] = Fraction(a0)
        xi = _shift([Fraction(1), Fraction(0), Fraction(1)], c)          # 3 coefficients
        xT = [Fraction(0)] * (len(T) + 2)
        for p_, x in enumerate(xi):
            for q_, y in enumerate(T):
                xT[p_ + q_] += x * y
        Pc = _shift(Pm, c)
        deg = max(len(Pc), len(xT)) - 1
        Pc += [Fraction(0)] * (deg + 1 - len(Pc))
        xT += [Fraction(0)] * (deg + 1 - len(xT))
        Q = [x - y for x, y in zip(Pc, xT)]
        Qb = _bernstein_exact(Q, -rho, rho, deg)
        Wb = _bernstein_exact(xi + [Fraction(0)] * (deg - 2), -rho, rho, deg)
        hull = max(abs(q) / w for q, w in zip(Qb, Wb))
        bound = max(bound, float(hull) + 2 * _EPS * abs(a0))
    rem = float(rho) ** (K + 1) / (K + 1)
    return (bound + rem) * (1 + 4 * _EPS)


def _max_angle(n, target):
    """Largest segment angle (<= 120 deg) whose sampled normalized error <= target.

    The error grows like a power of the angle: secant steps in log-log, then
    2 % steps down until the sampled error is below the target.
    """
    a1 = _MAX_ANGLE
    e1 = _fit(n, math.tan(a1 / 4))[1]
    if e1 <= target:
        return a1
    a2 = a1 * (target / e1) ** (1 / (n + 3))
    e2 = _fit(n, math.tan(a2 / 4))[1]
    for _ in range(3):
        if e2 <= 0 or e1 <= 0 or a1 == a2:
            break
        slope = math.log(e1 / e2) / math.log(a1 / a2)
        if not slope > 0:
            break
        a3 = a2 * (target / e2) ** (1 / slope)
        a1, e1 = a2, e2
        a2, e2 = a3, _fit(n, math.tan(a3 / 4))[1]
        if abs(e2 / target - 1) < 0.02:
            break
    a = min(a2, _MAX_ANGLE)
    hi = None
    for _ in range(200):
        if _fit(n, math.tan(a / 4))[1] <= target:
            break
        hi = a
        a *= 0.97
    else:
        return 0.0
    if hi is None:                        # a good angle; look a little further up
        hi = min(a * 1.03, _MAX_ANGLE)
        if _fit(n, math.tan(hi / 4))[1] <= target:
            return hi
    while hi - a > 2e-3 * a:              # bisection between good a and bad hi
        mid = (a + hi) / 2
        if _fit(n, math.tan(mid / 4))[1] <= target:
            a = mid
        else:
            hi = mid
    return a


def segment_table(pitch, total_angle, tol, certify=True):
    """Segments, degree, u-poles and axial error bound for every odd degree 3..13.

    Returns a list of dicts ``(degree, segments, segment_angle, u_poles, bound)``;
    :func:`screw` takes the one with the fewest ``u_poles`` (certifying only that
    one).  ``certify=False``: ``bound`` is the sampled fit error instead.
    """
    h = abs(float(pitch))
    scale = h * total_angle / (2 * math.pi) + h
    target = (tol - 2 * _EPS * scale) * math.pi / h          # normalized (h/pi = 1)
    rows = []
    best = math.inf
    for n in _DEGREES:
        if not certify and math.ceil(total_angle / _MAX_ANGLE * (1 - 1e-12)) * n + 1 > best:
            continue                      # cannot beat the best row even at 120 degrees
        amax = _max_angle(n, target)
        if amax <= 0:
            continue
        S = max(1, math.ceil(total_angle / amax * (1 - 1e-12)))
        for _ in range(20):
            alpha = total_angle / S
            tau = math.tan(alpha / 4)
            if not certify:
                b = _fit(n, tau)[1] * h / math.pi
                break
            b = _certified(n, tau, target) * h / math.pi + 2 * _EPS * h
            if b <= tol - 2 * _EPS * scale:
                break
            S += max(1, S // 50)
        rows.append(dict(degree=n, segments=S, segment_angle=alpha, u_poles=S * n + 1,
                         bound=b, tau=tau))
        best = min(best, S * n + 1)
    return rows


def segment_table_row(pitch, total_angle, tol, degree, segments):
    """Certify ``segments`` segments of ``degree`` (adding segments until the
    certified bound is below ``tol``); the row as in :func:`segment_table`."""
    h = abs(float(pitch))
    scale = h * total_angle / (2 * math.pi) + h
    target = (tol - 2 * _EPS * scale) * math.pi / h
    S = segments
    for _ in range(40):
        alpha = total_angle / S
        tau = math.tan(alpha / 4)
        b = _certified(degree, tau, target) * h / math.pi + 2 * _EPS * h
        if b <= tol - 2 * _EPS * scale:
            return dict(degree=degree, segments=S, segment_angle=alpha,
                        u_poles=S * degree + 1, bound=b, tau=tau)
        S += max(1, S // 50)
    raise ValueError(f"tol={tol:.3g} cannot be certified; give a larger tol")  # pragma: no cover


# -- the motion ----------------------------------------------------------------------------
class ScrewMotion(SplineMotion):
    """A rational screw motion: a class-1 :class:`~RationalMotion.design.SplineMotion`.

    Built by :func:`screw`.  Extra attributes: ``pitch``, ``axis`` (point,
    unit direction), ``angle_range``, ``turns``, ``tol``, ``max_axial_error``
    (certified), ``segment_angle``, ``segment_degree``, ``segments``.  The
    parameter ``t`` runs over ``angle_range``; it is the rotation angle at every
    segment end and within a few percent of it in between.
    """

    def __repr__(self):
        return (f"ScrewMotion(pitch={self.pitch}, angle_range={self.angle_range}, "
                f"segments={self.segments}, degree={self.segment_degree}, "
                f"max_axial_error={self.max_axial_error:.3g})")

    def axial_shift(self, theta):
        """The exact screw's axial shift ``h theta / (2 pi)`` (for comparisons)."""
        return self.pitch * np.asarray(theta, float) / (2 * math.pi)

    def sweep(self, profile):
        """:func:`RationalMotion.sweep` of ``profile``, warning with
        :class:`AxisCrossingWarning` if the profile meets the axis."""
        from .sweep import sweep
        check_profile(self, profile)
        return sweep(self, profile)


def check_profile(motion, profile, stacklevel=3):
    """Warn (:class:`AxisCrossingWarning`) if a profile curve meets the screw axis.

    Sampled: a crossing curve has a sample within half a chord of the axis.
    """
    curves = [profile] if isinstance(profile, NurbsCurve) else list(profile)
    a, n = (np.asarray(x, float) for x in motion.axis)
    for c in curves:
        lo, hi = c.domain
        X = c.evaluate(np.linspace(lo, hi, 2001))
        rel = X - a
        dist = np.linalg.norm(rel - np.outer(rel @ n, n), axis=1)
        chord = np.max(np.linalg.norm(np.diff(X, axis=0), axis=1))
        if dist.min() <= chord:
            warnings.warn(f"the profile meets the screw axis (distance {dist.min():.3g} at "
                          "a sample): the helical surface intersects itself there; move "
                          "the profile off the axis", AxisCrossingWarning,
                          stacklevel=stacklevel)
            return True
    return False


def _finite(x, what):
    try:
        v = float(x)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: {x!r} is not a number") from None
    if not math.isfinite(v):
        raise ValueError(f"{what}: {x!r} is not finite (NaN or inf); give a finite number")
    return v


def screw(pitch, turns=None, angle_range=None, axis=((0, 0, 0), (0, 0, 1)), tol=1e-9):
    """The screw motion as a class-1 rational spline motion, axial error < ``tol``.

    ``pitch``: axial rise per turn (model units); the rotation is
    counterclockwise about the axis direction, so ``pitch > 0`` is
    right-handed, ``pitch < 0`` left-handed.  ``turns`` (counted from angle 0;
    default 1) or ``angle_range = (theta0, theta1)`` in radians.  ``axis`` is a
    point and a direction.  ``tol`` is an absolute length: the certified bound
    ``max_axial_error`` of ``|axial shift - h theta/(2 pi)|`` is below it (the
    rotation is exact).  Returns a :class:`ScrewMotion`; ``rm.sweep(screw,
    profile)`` gives one surface over ``t_range = angle_range``.

    >>> S = screw(-1.5, turns=2, tol=1e-9)
    >>> S.order == S.segment_degree, S.continuity, float(S.t_range[1]) == 4 * math.pi
    (True, 0, True)
    """
    h = _finite(pitch, "pitch")
    if h == 0:
        raise ValueError("pitch 0 is a pure rotation, not a screw motion; give a non-zero "
                         "pitch (> 0 right-handed, < 0 left-handed) or use a rotation")
    tol = _finite(tol, "tol")
    if tol <= 0:
        raise ValueError(f"tol={tol} must be > 0 (an absolute length in model units)")
    if turns is not None and angle_range is not None:
        raise ValueError("give turns or angle_range, not both")
    if angle_range is None:
        nt = 1.0 if turns is None else _finite(turns, "turns")
        if nt <= 0:
            raise ValueError(f"turns={turns!r} must be > 0 (for a left-handed screw give a "
                             "negative pitch)")
        th0, th1 = 0.0, 2 * math.pi * nt
    else:
        try:
            th0, th1 = (_finite(x, "angle_range") for x in angle_range)
        except TypeError:
            raise ValueError(f"angle_range: expected (theta0, theta1), got {angle_range!r}") \
                from None
        if not th1 > th0:
            raise ValueError(f"angle_range ({th0}, {th1}): theta1 must be larger than theta0 "
                             "(0 turns is no motion)")
    try:
        pa, dn = axis
        pa = np.array([_finite(x, "axis point") for x in pa])
        dn = np.array([_finite(x, "axis direction") for x in dn])
    except (TypeError, ValueError) as e:
        if isinstance(e, ValueError) and "axis" in str(e):
            raise
        raise ValueError(f"axis: expected (point, direction), two 3-vectors, got "
                         f"{axis!r}") from None
    if pa.shape != (3,) or dn.shape != (3,):
        raise ValueError("axis: point and direction must be 3-vectors")
    nn = np.linalg.norm(dn)
    if nn == 0:
        raise ValueError("axis direction is zero; give a non-zero direction")
    dn = dn / nn
    total = th1 - th0
    scale = abs(h) * max(abs(th0), abs(th1)) / (2 * math.pi) + abs(h) + \
        float(np.max(np.abs(pa)))
    if tol < 2 * _EPS * scale:
        raise ValueError(f"tol={tol:.3g} is below what doubles resolve at this size "
                         f"(coordinates up to {scale:.3g}: about {2 * _EPS * scale:.2g}); "
                         "give a larger tol")
    rows = segment_table(h, total, tol, certify=False)
    if not rows:
        raise ValueError(f"tol={tol:.3g} cannot be certified; give a larger tol")
    best = min(rows, key=lambda r: (r["u_poles"], r["degree"]))
    best = segment_table_row(h, total, tol, best["degree"], best["segments"])
    return _build(h, th0, th1, pa, dn, tol, best, None if turns is None else float(turns))


def _build(h, th0, th1, a, n, tol, choice, turns):
    deg, S, alpha, tau = choice["degree"], choice["segments"], choice["segment_angle"], \
        choice["tau"]
    mono, _ = _fit(deg, tau)
    c = h / math.pi
    m = deg
    # Bernstein coefficients in s (t = tau (2 s - 1)) of P(t) = c p(t) and xi = 1 + t^2
    from .nurbs import power_to_bernstein
    Pb = np.array(power_to_bernstein([c * x for x in mono], -tau, tau, m), float)
    Xb = np.array(power_to_bernstein([1.0, 0.0, 1.0], -tau, tau, m), float)
    # U(d_base) a with d_base = 1 + t n: U x = (1 - t^2) x + 2 t (n x x) + 2 t^2 (n.x) n
    na = np.cross(n, a)
    Ua_poly = [a, 2 * na, -a + 2 * (n @ a) * n]                  # coefficients in t
    Ub = np.stack([power_to_bernstein([float(Ua_poly[i][k]) for i in range(3)], -tau, tau, m)
                   for k in range(3)], axis=1)                   # (m+1, 3)
    breaks = [th0 + j * alpha for j in range(S)] + [th1]
    d = np.zeros((S, 2, 4))
    v = np.zeros((S, m + 1, 3))
    nq = [0.0, n[0], n[1], n[2]]
    lo = [1.0] + list(-tau * n)
    hi = [1.0] + list(tau * n)
    for j in range(S):
        phi = th0 + (j + 0.5) * alpha
        r = [math.cos(phi / 2)] + list(math.sin(phi / 2) * n)
        d[j, 0] = _qmul(r, lo)
        d[j, 1] = _qmul(r, hi)
        Rj = _rotmat(n, phi)
        lift = h * phi / (2 * math.pi)
        v[j] = Xb[:, None] * a[None, :] - Ub @ Rj.T + (Pb + lift * Xb)[:, None] * n[None, :]
    del nq
    M = ScrewMotion._from_bernstein(breaks, d, v, 0, closed=False, poses=None, exact=False)
    M.pitch = h
    M.axis = (tuple(float(x) for x in a), tuple(float(x) for x in n))
    M.angle_range = (th0, th1)
    M.turns = turns if turns is not None else (th1 - th0) / (2 * math.pi)
    M.tol = tol
    M.max_axial_error = float(choice["bound"])
    M.segment_angle = alpha
    M.segment_degree = deg
    M.segments = S
    return M


def _rotmat(n, ang):
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + math.sin(ang) * K + (1 - math.cos(ang)) * K @ K
