"""Rational B-spline curves and surfaces, and the exact conversions to them.

The data model follows the usual NURBS conventions (Piegl & Tiller): a full,
clamped knot vector, Cartesian poles and positive weights.  The exact
constructions of this package (trajectories, Bewegflächen, envelopes) start
from homogeneous polynomials ``x(t) = (x0, x1, x2, x3)(t)`` (MATH.md, the
point ``(x1/x0, x2/x0, x3/x0)``), write them in the Bernstein basis of the
parameter interval, and read the homogeneous Bernstein coefficients as
weighted control points.  Nothing is fitted.

OCC (and every CAD kernel) requires positive weights.  The Bernstein
coefficients of ``x0`` can be negative even where ``x0 > 0``; the interval is
then bisected until every piece has positive coefficients (MATH.md §2), and
the pieces are joined with knots of multiplicity ``degree`` (C0 in the knot
vector, the curve itself stays as smooth as the polynomial).

>>> c = curve_from_homogeneous([[1, 0, 1], [1, 0, -1], [0, 2], [0]], (0, 1))
>>> c.degree, len(c.poles)          # a quarter of the unit circle
(2, 3)
>>> bool(abs(np.linalg.norm(c.evaluate(0.3)) - 1) < 1e-15)
True
"""
from __future__ import annotations

import functools
import math
from fractions import Fraction

import numpy as np

from .algebra.polynomial import Poly, as_poly, is_exact_number, to_fraction

__all__ = ["NurbsCurve", "NurbsSurface", "basis_functions", "power_to_bernstein",
           "bernstein_float",
           "positive_pieces", "curve_from_homogeneous", "bezier_pieces",
           "check_range", "knots_with_multiplicities"]


# ---------------------------------------------------------------------------
# validation helpers
def _finite_array(x, what, shape_tail=None, ndim=None):
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: could not read {x!r} as an array of numbers "
                         "(ragged or non-numeric data?)") from None
    if ndim is not None and a.ndim != ndim:
        raise ValueError(f"{what}: expected {ndim} dimension(s), got shape {a.shape}")
    if shape_tail is not None and a.shape[-len(shape_tail):] != tuple(shape_tail):
        raise ValueError(f"{what}: expected shape (..., {', '.join(map(str, shape_tail))}), "
                         f"got {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError(f"{what}: contains NaN or inf; give finite numbers")
    return a


def check_range(t_range, what="t_range"):
    """Validate an interval ``(t0, t1)`` with ``t0 < t1``; keeps exact numbers."""
    try:
        t0, t1 = t_range
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected a pair (t0, t1), got {t_range!r}") from None
    out = []
    for t in (t0, t1):
        if isinstance(t, np.generic):
            t = t.item()
        if isinstance(t, bool) or not isinstance(t, (int, float, Fraction)):
            raise ValueError(f"{what}: {t!r} is not a real number")
        if isinstance(t, float) and not math.isfinite(t):
            raise ValueError(f"{what}: {t!r} is not finite; to cover the whole motion "
                             "use full=True")
        if abs(t) > 1e12:
            raise ValueError(f"{what}: |t| = {float(abs(t)):.3g} is too large (limit 1e12); "
                             "the coefficients would overflow. To cover the whole motion "
                             "use full=True")
        out.append(t)
    if not out[0] < out[1]:
        raise ValueError(f"{what}: t0={out[0]} must be smaller than t1={out[1]}")
    return out[0], out[1]


def knots_with_multiplicities(knots):
    """Distinct knot values and their multiplicities (the OCC/FreeCAD form)."""
    vals, mults = [], []
    for k in knots:
        if vals and k == vals[-1]:
            mults[-1] += 1
        else:
            vals.append(float(k))
            mults.append(1)
    return vals, mults


def _check_knots(knots, degree, n, what):
    k = _finite_array(knots, f"{what} knots", ndim=1)
    if len(k) != n + degree + 1:
        raise ValueError(f"{what}: {n} poles of degree {degree} need {n + degree + 1} knots "
                         f"(a full knot vector), got {len(k)}")
    if (k[1:] < k[:-1]).any():
        raise ValueError(f"{what}: knots must be non-decreasing, got {k.tolist()}")
    if not ((k[:degree + 1] == k[0]).all() and (k[-degree - 1:] == k[-1]).all()):
        raise ValueError(f"{what}: the knot vector must be clamped (first and last knot "
                         f"repeated degree+1 = {degree + 1} times); make a periodic spline "
                         "non-periodic first")
    if not k[0] < k[-1]:
        raise ValueError(f"{what}: the knot vector spans no interval")
    vals, mults = knots_with_multiplicities(k)
    if any(m > degree for m in mults[1:-1]):
        raise ValueError(f"{what}: an interior knot has multiplicity > degree {degree}")
    return k


def _check_degree(degree, what):
    if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)) or degree < 1:
        raise ValueError(f"{what}: degree must be an integer >= 1, got {degree!r}")
    return int(degree)


# ---------------------------------------------------------------------------
# B-spline basis
def basis_functions(knots, degree, u):
    """Span indices and the non-zero basis functions at parameters ``u``.

    Vectorized Cox-de Boor recursion (Piegl & Tiller, A2.1/A2.2).  Returns
    ``span`` of shape (N,) and ``N`` of shape (N, degree+1) so that the point is
    ``sum_j N[:, j] * P[span - degree + j]``.
    """
    knots = np.asarray(knots, dtype=float)
    u = np.atleast_1d(np.asarray(u, dtype=float))
    n = len(knots) - degree - 2          # index of the last basis function
    span = np.searchsorted(knots, u, side="right") - 1
    span = np.clip(span, degree, n)
    left = np.empty((len(u), degree + 1))
    right = np.empty((len(u), degree + 1))
    N = np.zeros((len(u), degree + 1))
    N[:, 0] = 1.0
    for j in range(1, degree + 1):
        left[:, j] = u - knots[span + 1 - j]
        right[:, j] = knots[span + j] - u
        saved = np.zeros(len(u))
        for r in range(j):
            den = right[:, r + 1] + left[:, j - r]
            temp = np.divide(N[:, r], den, out=np.zeros(len(u)), where=den != 0)
            N[:, r] = saved + right[:, r + 1] * temp
            saved = left[:, j - r] * temp
        N[:, j] = saved
    return span, N


class NurbsCurve:
    """A rational B-spline curve.

    Parameters: ``degree``; ``knots``, the full clamped knot vector
    (``len(poles) + degree + 1`` values); ``poles`` (n, 3) Cartesian control
    points; ``weights`` (n,) positive (default all 1).  ``exact_homogeneous``
    optionally keeps the exact homogeneous control points ``(w, w x, w y, w z)``
    (Fractions) from which the float data were rounded.

    >>> c = NurbsCurve(1, [0, 0, 1, 1], [[0, 0, 0], [2, 0, 0]])
    >>> c.evaluate(0.25).tolist()
    [0.5, 0.0, 0.0]
    """

    def __init__(self, degree, knots, poles, weights=None, exact_homogeneous=None):
        self.degree = _check_degree(degree, "NurbsCurve")
        P = _finite_array(poles, "NurbsCurve poles", ndim=2)
        if P.shape[1] == 2:
            P = np.column_stack([P, np.zeros(len(P))])
        if P.shape[1] != 3:
            raise ValueError(f"NurbsCurve poles: expected shape (n, 3), got {P.shape}")
        if len(P) < self.degree + 1:
            raise ValueError(f"NurbsCurve: degree {self.degree} needs at least "
                             f"{self.degree + 1} poles, got {len(P)}")
        if weights is None:
            W = np.ones(len(P))
        else:
            W = _finite_array(weights, "NurbsCurve weights", ndim=1)
            if len(W) != len(P):
                raise ValueError(f"NurbsCurve: {len(P)} poles but {len(W)} weights")
            if (W <= 0).any():
                raise ValueError(f"NurbsCurve: weights must be > 0, got min {W.min()}")
        self.knots = _check_knots(knots, self.degree, len(P), "NurbsCurve")
        self.poles = P
        self.weights = W
        self.exact_homogeneous = exact_homogeneous

    @property
    def domain(self):
        return float(self.knots[0]), float(self.knots[-1])

    @property
    def is_rational(self):
        return not np.allclose(self.weights, self.weights[0], rtol=0, atol=0)

    @property
    def homogeneous_poles(self):
        """(n, 4) array ``(w, w x, w y, w z)`` (x0 first, MATH.md)."""
        return np.column_stack([self.weights, self.poles * self.weights[:, None]])

    def evaluate(self, u):
        """The point(s) at parameter(s) ``u``: (3,) for a scalar, (N, 3) for arrays."""
        scalar = np.ndim(u) == 0
        ua = _finite_array(u, "NurbsCurve.evaluate u")
        lo, hi = self.domain
        span = hi - lo
        if (ua < lo - 1e-12 * span).any() or (ua > hi + 1e-12 * span).any():
            raise ValueError(f"NurbsCurve.evaluate: u outside the domain [{lo}, {hi}]")
        sp, N = basis_functions(self.knots, self.degree, ua.ravel())
        idx = sp[:, None] - self.degree + np.arange(self.degree + 1)
        Pw = self.homogeneous_poles[idx]               # (N, p+1, 4)
        h = np.einsum("nj,njk->nk", N, Pw)
        pts = h[:, 1:] / h[:, :1]
        return pts[0] if scalar else pts.reshape(ua.shape + (3,))

    __call__ = evaluate

    def __repr__(self):
        return (f"NurbsCurve(degree={self.degree}, poles={len(self.poles)}, "
                f"domain={self.domain}, rational={self.is_rational})")


class NurbsSurface:
    """A tensor-product rational B-spline surface.

    ``degree_u, degree_v``; full clamped ``knots_u, knots_v``; ``poles``
    (nu, nv, 3); ``weights`` (nu, nv), all > 0.
    """

    def __init__(self, degree_u, degree_v, knots_u, knots_v, poles, weights=None,
                 exact_homogeneous=None):
        self.degree_u = _check_degree(degree_u, "NurbsSurface (u)")
        self.degree_v = _check_degree(degree_v, "NurbsSurface (v)")
        P = _finite_array(poles, "NurbsSurface poles", ndim=3)
        if P.shape[2] != 3:
            raise ValueError(f"NurbsSurface poles: expected shape (nu, nv, 3), got {P.shape}")
        nu, nv = P.shape[:2]
        if weights is None:
            W = np.ones((nu, nv))
        else:
            W = _finite_array(weights, "NurbsSurface weights", ndim=2)
            if W.shape != (nu, nv):
                raise ValueError(f"NurbsSurface: poles {P.shape[:2]} but weights {W.shape}")
            if (W <= 0).any():
                raise ValueError(f"NurbsSurface: weights must be > 0, got min {W.min()}")
        self.knots_u = _check_knots(knots_u, self.degree_u, nu, "NurbsSurface (u)")
        self.knots_v = _check_knots(knots_v, self.degree_v, nv, "NurbsSurface (v)")
        self.poles = P
        self.weights = W
        self.exact_homogeneous = exact_homogeneous

    @property
    def domain(self):
        return ((float(self.knots_u[0]), float(self.knots_u[-1])),
                (float(self.knots_v[0]), float(self.knots_v[-1])))

    @property
    def pole_count(self):
        return self.poles.shape[0] * self.poles.shape[1]

    @property
    def homogeneous_poles(self):
        return np.concatenate([self.weights[..., None], self.poles * self.weights[..., None]],
                              axis=-1)

    def evaluate(self, u, v):
        """Point(s) at ``(u, v)``; scalars give (3,), arrays (broadcast) give (..., 3)."""
        scalar = np.ndim(u) == 0 and np.ndim(v) == 0
        ua = _finite_array(u, "NurbsSurface.evaluate u")
        va = _finite_array(v, "NurbsSurface.evaluate v")
        ua, va = np.broadcast_arrays(ua, va)
        shape = ua.shape
        su, Nu = basis_functions(self.knots_u, self.degree_u, ua.ravel())
        sv, Nv = basis_functions(self.knots_v, self.degree_v, va.ravel())
        iu = su[:, None] - self.degree_u + np.arange(self.degree_u + 1)
        iv = sv[:, None] - self.degree_v + np.arange(self.degree_v + 1)
        Pw = self.homogeneous_poles[iu[:, :, None], iv[:, None, :]]   # (N, pu+1, pv+1, 4)
        h = np.einsum("ni,nj,nijk->nk", Nu, Nv, Pw)
        pts = h[:, 1:] / h[:, :1]
        return pts[0] if scalar else pts.reshape(shape + (3,))

    __call__ = evaluate

    def __repr__(self):
        return (f"NurbsSurface(degree=({self.degree_u}, {self.degree_v}), "
                f"poles={self.poles.shape[:2]}, domain={self.domain})")


# ---------------------------------------------------------------------------
# exact Bernstein machinery
def power_to_bernstein(coeffs, t0, t1, degree):
    """Bernstein coefficients of degree ``degree`` on ``[t0, t1]``.

    ``p(t) = sum_i b_i C(n,i) s^i (1-s)^(n-i)``, ``s = (t - t0)/(t1 - t0)``.
    Exact for exact coefficients and endpoints:
    ``b_k = sum_{j<=k} C(k,j)/C(n,j) c_j`` with ``c_j`` the coefficients in ``s``.
    Float input takes the float path of :func:`bernstein_float` (the blossom,
    with an a-priori error bound) and falls back to the exact conversion of the
    binary values, rounded once, where that bound is not below ``1e-12`` of the
    result.

    >>> power_to_bernstein([0, 0, 1], 0, 1, 2)   # t^2
    [0, 0, 1]
    """
    p = as_poly(coeffs)
    if p.degree > degree:
        raise ValueError(f"polynomial of degree {p.degree} does not fit degree {degree}")
    exact = p.is_exact and is_exact_number(t0) and is_exact_number(t1)
    if not exact:
        b, ok = bernstein_float([p.coeffs], t0, t1, degree)
        if ok[0]:
            return b[:, 0].tolist()
        return [float(c) for c in _bernstein_exact(p, t0, t1, degree)]
    return [int(c) if c.denominator == 1 else c for c in _bernstein_exact(p, t0, t1, degree)]


def _bernstein_exact(p, t0, t1, degree):
    """Exact Bernstein coefficients (Fractions; floats at their binary value)."""
    p = p.exact()
    t0, t1 = to_fraction(t0), to_fraction(t1)
    c = list(p.compose_affine(t0, t1 - t0).coeffs)
    c += [0] * (degree + 1 - len(c))
    out = []
    for k in range(degree + 1):
        acc = Fraction(0)
        for j in range(k + 1):
            if c[j] != 0:
                acc += Fraction(math.comb(k, j), math.comb(degree, j)) * c[j]
        out.append(acc)
    return out


_EPS = np.finfo(float).eps
FLOAT_TOLERANCE = 1e-12       # accept the float path if its error bound is below this


@functools.lru_cache(maxsize=512)
def _blossom_matrix(t0, t1, n):
    """``M[k, j] = blossom of t^j at (t0 x (n-k), t1 x k) = e_j(...) / C(n, j)``.

    The k-th Bernstein coefficient on [t0, t1] of ``sum a_j t^j`` is ``(M a)_k``
    (the polar form at the interval ends).  ``e_j`` is the j-th elementary
    symmetric function of the multiset, the coefficients of
    ``(1 + t0 z)^(n-k) (1 + t1 z)^k``; all its terms are bounded by
    ``C(n, j) R^j`` (``R = max |t0|, |t1|``), so ``|M[k, j]| <= R^j`` and the
    rounding error of each entry is a few ulps of ``R^j``.
    """
    binom = np.array([math.comb(n, j) for j in range(n + 1)], dtype=float)
    M = np.empty((n + 1, n + 1))
    if n * math.log10(max(abs(t0), abs(t1), 1.0)) > 300:
        M.fill(np.inf)                          # would overflow: the exact path decides
        return M, np.full(n + 1, np.inf)
    for k in range(n + 1):
        A = np.array([math.comb(n - k, i) for i in range(n - k + 1)], float) * \
            float(t0) ** np.arange(n - k + 1)
        B = np.array([math.comb(k, i) for i in range(k + 1)], float) * \
            float(t1) ** np.arange(k + 1)
        M[k] = np.convolve(A, B) / binom
    R = max(abs(float(t0)), abs(float(t1)), 1e-300)
    M.setflags(write=False)
    return M, R ** np.arange(n + 1)


def bernstein_float(columns, t0, t1, degree):
    """Bernstein coefficients of several float polynomials at once, in floats.

    ``columns`` is a sequence of coefficient sequences (lowest degree first).
    Returns ``(b, ok)``: ``b`` of shape ``(degree + 1, len(columns))`` and a
    boolean array ``ok``, True where the a-priori bound
    ``|error| <= 4 (n + 2) eps sum_j |a_j| R^j`` (blossom in floats,
    ``R = max(|t0|, |t1|)``) is at most ``FLOAT_TOLERANCE`` times the largest
    ``|b_k|`` of that column.  Columns that are not ok must be converted exactly.

    >>> b, ok = bernstein_float([[1.0, 0.0, 1.0]], -1.0, 2.0, 2)   # 1 + t^2
    >>> b[:, 0].tolist(), bool(ok[0])
    ([2.0, -1.0, 5.0], True)
    """
    b, bound, ok = _bernstein_float_bound(columns, t0, t1, degree)
    return b, ok


def _bernstein_float_bound(columns, t0, t1, n):
    A = np.zeros((n + 1, len(columns)))
    for i, c in enumerate(columns):
        A[:len(c), i] = c
    M, Rj = _blossom_matrix(float(t0), float(t1), n)
    b = M @ A
    bound = (4 * (n + 2) * _EPS) * (Rj @ np.abs(A))
    if np.isfinite(b).all():
        ok = bound <= FLOAT_TOLERANCE * np.abs(b).max(axis=0)
    else:
        ok = np.isfinite(b).all(axis=0) & (bound <= FLOAT_TOLERANCE * np.abs(b).max(axis=0))
    ok |= ~A.any(axis=0)                       # zero polynomials are exact
    return b, bound, ok


def _float_error(weight, t0, t1, degree):
    """Float Bernstein coefficients of ``weight`` and their error bound, or None."""
    b, bound, ok = _bernstein_float_bound([weight.coeffs], t0, t1, degree)
    if not ok[0]:
        return None
    return b[:, 0], float(bound[0])


def _decasteljau_halves(b):
    """Bernstein coefficients of the two halves (de Casteljau at s = 1/2)."""
    n = len(b) - 1
    left, right = np.empty(n + 1), np.empty(n + 1)
    cur = b.copy()
    left[0], right[n] = cur[0], cur[n]
    for r in range(1, n + 1):
        cur = 0.5 * (cur[:-1] + cur[1:])
        left[r], right[n - r] = cur[0], cur[-1]
    return left, right


def _float_positive_breaks(weight, t0, t1, degree, max_depth):
    """Float version of :func:`positive_pieces`: breaks where every Bernstein coefficient
    exceeds its error bound, or None when that is not proved by ``max_depth`` halvings
    (then the exact path decides).  Each halving adds at most ``n eps max|b|``."""
    first = _float_error(weight, t0, t1, degree)
    if first is None:
        return None
    out = [float(t0)]
    stack = [(float(t0), float(t1), first[0], first[1], 0)]
    while stack:
        a, b, bern, err, depth = stack.pop()
        if np.all(bern > err):
            out.append(b)
            continue
        if depth >= max_depth or np.all(bern < -err):
            return None
        L, R = _decasteljau_halves(bern)
        err2 = err + (degree + 1) * _EPS * float(np.abs(bern).max())
        m = 0.5 * (a + b)
        stack.append((m, b, R, err2, depth + 1))
        stack.append((a, m, L, err2, depth + 1))
    return out


def _midpoint(a, b):
    if is_exact_number(a) and is_exact_number(b):
        m = Fraction(a + b, 2)
        return int(m) if m.denominator == 1 else m
    return 0.5 * (float(a) + float(b))


def _is_float_case(weight, t0, t1):
    return not (weight.is_exact and is_exact_number(t0) and is_exact_number(t1))


def positive_pieces(weight, t0, t1, degree, max_depth=30):
    """Split ``[t0, t1]`` until the weight's Bernstein coefficients are all > 0.

    ``weight`` is the polynomial ``x0(t)`` (it must have no real root in the
    closed interval and be positive there; check before).  Returns the sorted
    break points ``[t0, ..., t1]``.  Float data are split in floats (de Casteljau
    halving, each coefficient proved positive against its rounding-error bound);
    exact data, or float data too close to zero for that proof, exactly.
    """
    weight = as_poly(weight)
    if _is_float_case(weight, t0, t1):
        br = _float_positive_breaks(weight, t0, t1, degree, max_depth)
        if br is not None:
            return br
    out = [t0]

    def rec(a, b, depth):
        bern = _bernstein_exact(weight, a, b, degree)
        if all(c > 0 for c in bern):
            out.append(b)
            return
        if depth >= max_depth:
            raise ValueError(f"the weight polynomial stays non-positive near t in "
                             f"[{float(a)}, {float(b)}] after {max_depth} bisections: a real "
                             "root of x0 lies at or very close to this interval; shrink the "
                             "parameter range")
        m = _midpoint(a, b)
        rec(a, m, depth + 1)
        rec(m, b, depth + 1)

    rec(t0, t1, 0)
    return out


def _sign_on(weight: Poly, t0, t1, what):
    """+1 or -1: the sign of ``weight`` on [t0, t1]; ValueError naming a root."""
    if weight.is_zero:
        raise ValueError(f"{what}: the weight x0(t) vanishes identically")
    # Bernstein coefficients of one sign prove the sign on the closed interval (the
    # curve lies in their convex hull).  Floats: proved against the rounding-error bound,
    # after a few halvings; only otherwise isolate the real roots (exact, Sturm).
    deg = max(weight.degree, 1)
    if _is_float_case(weight, t0, t1):
        for sg in (1, -1):
            if _float_positive_breaks(weight * sg, t0, t1, deg, 6) is not None:
                return sg
    bern = _bernstein_exact(weight, t0, t1, deg)
    if all(c > 0 for c in bern):
        return 1
    if all(c < 0 for c in bern):
        return -1
    roots = weight.real_roots_in(t0, t1, closed=True)
    if roots:
        rs = ", ".join(f"t = {r:.15g}" for r in roots)
        raise ValueError(f"{what}: the weight x0(t) has a real root in [{float(t0)}, "
                         f"{float(t1)}] at {rs}; there the curve passes through a point at "
                         "infinity. Choose a parameter range that excludes it")
    return 1 if weight(_midpoint(t0, t1)) > 0 else -1


def bezier_pieces(polys, t_range, what="curve"):
    """Exact homogeneous Bezier pieces of the polynomial curve ``polys``.

    ``polys`` is a sequence of polynomials (coefficient lists), the first one
    the weight ``x0``.  Returns ``(degree, breaks, pieces)`` where ``pieces[i]``
    is a list of ``degree + 1`` homogeneous control points (tuples, exact where
    possible) on ``[breaks[i], breaks[i+1]]``, all weights positive.
    """
    t0, t1 = check_range(t_range)
    ps = [as_poly(p, f"{what} coordinate {i}") for i, p in enumerate(polys)]
    degree = max(1, max(p.degree for p in ps))
    sign = _sign_on(ps[0], t0, t1, what)
    if sign < 0:
        ps = [-p for p in ps]
    breaks = positive_pieces(ps[0], t0, t1, degree)
    pieces = []
    for a, b in zip(breaks[:-1], breaks[1:]):
        cols = [power_to_bernstein(p, a, b, degree) for p in ps]
        pieces.append([tuple(col[i] for col in cols) for i in range(degree + 1)])
    return degree, breaks, pieces


def _join_knots(breaks, degree):
    knots = [float(breaks[0])] * (degree + 1)
    for b in breaks[1:-1]:
        knots += [float(b)] * degree
    knots += [float(breaks[-1])] * (degree + 1)
    return knots


def _join_poles(pieces):
    out = list(pieces[0])
    for pc in pieces[1:]:
        out += list(pc[1:])
    return out


def _homogeneous_to_cartesian(hpoles):
    H = np.array([[float(c) for c in h] for h in hpoles])
    return H[..., 1:] / H[..., :1], H[..., 0]


def curve_from_homogeneous(polys, t_range=None, full=False, what="curve"):
    """The exact rational curve ``(x1, x2, x3)/x0`` of the polynomials ``polys``.

    ``polys = [x0, x1, x2, x3]`` (coefficient lists, lowest degree first; a
    planar curve may give ``[x0, x1, x2]``).  With ``t_range=(t0, t1)`` the
    parameter is ``u = t``.  With ``full=True`` the whole curve,
    t in R + {inf}, is covered by two Bernstein patches (MATH.md §2):
    ``u in [-1, 1]`` is ``t = u``; ``u in [1, 3]`` is ``t = 1/(2 - u)`` (so
    ``u = 2`` is ``t = inf`` and ``u = 3`` meets ``u = -1``: closed curves close).

    Raises ValueError if ``x0`` has a real root in the range (the curve passes
    through a point at infinity there).
    """
    ps = [as_poly(p, f"{what} coordinate {i}") for i, p in enumerate(polys)]
    if len(ps) == 3:
        ps.append(Poly([0]))
    if len(ps) != 4:
        raise ValueError(f"{what}: expected 4 homogeneous coordinates (x0, x1, x2, x3), "
                         f"got {len(ps)}")
    if full:
        if t_range is not None:
            raise ValueError("give either t_range or full=True, not both")
        degree = max(1, max(p.degree for p in ps))
        d1, b1, pc1 = bezier_pieces(ps, (-1, 1), what)
        rev = [p.reversed(degree) for p in ps]          # s^n x(1/s)
        # u in [1, 3] runs s = 2 - u from 1 to -1: t = 1/s from 1 through inf to -1
        rev = [p.compose_affine(2, -1) for p in rev]
        d2, b2, pc2 = bezier_pieces(rev, (1, 3), what)
        # the two patches are each homogeneous only up to a factor: rescale the second
        # so that the shared end point has one representation (t = 1 <-> u = 1).
        pc1, pc2 = _match_scale(pc1, pc2)
        breaks = b1 + b2[1:]
        pieces = pc1 + pc2
        degree = d1
    else:
        if t_range is None:
            raise ValueError(f"{what}: give t_range=(t0, t1) or full=True")
        degree, breaks, pieces = bezier_pieces(ps, t_range, what)
    hpoles = _join_poles(pieces)
    P, W = _homogeneous_to_cartesian(hpoles)
    return NurbsCurve(degree, _join_knots(breaks, degree), P, W, exact_homogeneous=hpoles)


def _match_scale(pc1, pc2):
    """Scale the second patch so that its first pole equals the first patch's last."""
    a = pc1[-1][-1][0]
    b = pc2[0][0][0]
    f = (Fraction(a) / Fraction(b)) if is_exact_number(a) and is_exact_number(b) else a / b
    if isinstance(f, Fraction) and f.denominator == 1:
        f = int(f)
    pc2 = [[tuple(c * f for c in h) for h in piece] for piece in pc2]
    return pc1, pc2
