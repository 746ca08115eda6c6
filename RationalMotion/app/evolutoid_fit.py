"""Evolutoids of a NURBS edge from Taylor jets, and their B-spline fit (seed 001 §0).

The Evolutoid object's approximated route (a source that is an edge, not a
chain): the evolutoid points come from truncated Taylor series of the
edge's NURBS span by span (exact derivatives), and a cubic B-spline
interpolates them to a tolerance; see :mod:`RationalMotion.app.chain_objects`.
"""
import cmath
import math
import warnings

import numpy as np

import FreeCAD

__all__ = ["jet_evolutoid", "fit_evolutoid", "DegenerateEvolutoid", "DEFAULT_TOLERANCE"]

#: Default Tolerance of an approximated evolutoid, relative to its size.
DEFAULT_TOLERANCE = 1e-9

# ---------------------------------------------------------------------------
# evolutoids of a NURBS curve from Taylor jets (exact derivatives, no differences)
#
# A truncated Taylor series in the span-scaled parameter s is an (N, K+1) array;
# coefficients that are not known (lost to the cancellation at a cusp, or beyond the
# order) are NaN, so the order of every row is tracked by the arithmetic itself.
_ZERO_RTOL = 1e-13      # a leading coefficient this small (relative) is a rounding zero


def _smul(a, b):
    out = np.zeros(np.broadcast_shapes(a.shape, b.shape),
                   dtype=np.result_type(a.dtype, b.dtype))
    for k in range(out.shape[1]):
        out[:, k] = (a[:, :k + 1] * b[:, k::-1]).sum(axis=1)
    return out


def _sderiv(a):
    out = np.full_like(a, np.nan)
    out[:, :-1] = a[:, 1:] * np.arange(1, a.shape[1])
    return out


def _sdiv(a, b):
    """a/b; common leading zeros (a cusp: 0/0) cancel, a zero of b alone gives inf.

    A coefficient counts as zero when it is below ``_ZERO_RTOL`` times the
    largest of the same order over all rows (the samples of one span): the
    rounding level of an exact zero.  Per-row scales would not do: the high
    orders of a rational function can be many decades above the low ones.
    """
    a = np.array(a, dtype=np.result_type(a.dtype, b.dtype, float))
    b = np.array(b, dtype=np.result_type(b.dtype, float))
    K1 = b.shape[1]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)        # all-NaN columns
        sb = np.nan_to_num(np.nanmax(np.abs(b), axis=0), nan=0.0)
        sa = np.nan_to_num(np.nanmax(np.abs(a), axis=0), nan=0.0)
    small_b = np.abs(b) <= _ZERO_RTOL * sb[None, :]
    m = np.cumprod(small_b, axis=1).sum(axis=1)          # leading zeros of b
    pole = np.zeros(len(b), bool)
    for r in np.nonzero(m)[0]:
        k = int(m[r])
        if k >= K1 or np.any(np.abs(a[r, :k]) > 1e3 * _ZERO_RTOL * sa[:k]):
            pole[r] = True
            continue
        a[r, :K1 - k], a[r, K1 - k:] = a[r, k:].copy(), np.nan
        b[r, :K1 - k], b[r, K1 - k:] = b[r, k:].copy(), np.nan
    out = np.empty_like(a)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for k in range(K1):
            acc = a[:, k] - (b[:, 1:k + 1] * out[:, k - 1::-1][:, :k]).sum(axis=1) \
                if k else a[:, 0]
            out[:, k] = acc / b[:, 0]
    out[pole] = np.inf
    return out


def _derivative_poles(curve):
    """Homogeneous control points of the derivatives 0..p (Piegl-Tiller A3.3)."""
    P = curve.homogeneous_poles
    U = np.asarray(curve.knots, float)
    p = curve.degree
    out = [P]
    for k in range(1, p + 1):
        prev = out[-1]
        den = U[np.arange(len(prev) - 1) + p + 1] - U[np.arange(len(prev) - 1) + k]
        with np.errstate(divide="ignore", invalid="ignore"):
            Q = (p - k + 1) * (prev[1:] - prev[:-1]) / den[:, None]
        Q[den == 0] = 0.0
        out.append(Q)
    return out


def _basis_in_span(U, i, q, u):
    """The q+1 nonzero B-splines of degree q on span i at u (Piegl-Tiller A2.2, vectorized).

    ``u`` may be anywhere in the closed span (its polynomial is used at both ends).
    """
    N = [np.ones_like(u)]
    left, right = [None] * (q + 1), [None] * (q + 1)
    for j in range(1, q + 1):
        left[j] = u - U[i + 1 - j]
        right[j] = U[i + j] - u
        saved = np.zeros_like(u)
        for r in range(j):
            temp = N[r] / (right[r + 1] + left[j - r])
            N[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        N.append(saved)
    return N


def _span_jets(curve, dpoles, span, t, order):
    """Taylor coefficients of z(t + L s) (complex x + i y), L the span length, order K."""
    U = np.asarray(curve.knots, float)
    p = curve.degree
    L = U[span + 1] - U[span]
    H = np.zeros((len(t), order + 1, 4))
    for k in range(0, min(p, order) + 1):
        N = _basis_in_span(U[k:len(U) - k], span - k, p - k, t)
        Dk = dpoles[k]
        H[:, k] = sum(N[r][:, None] * Dk[span - p + r] for r in range(p - k + 1)) \
            * (L ** k / math.factorial(k))
    return _sdiv(H[:, :, 1] + 1j * H[:, :, 2], H[:, :, 0])


def _evolutoid_step(z, beta):
    """One evolutoid of a jet: p = z + sin(b) |z'|^2/(z' x z'') e^{i b} z' (chains.evolutoid).

    Returns (p, cross) with cross = z' x z'' at s = 0 (None when sin(beta) = 0: p = z).
    """
    sb = math.sin(beta)
    if sb == 0.0:
        return z, None
    d1 = _sderiv(z)
    d2 = _sderiv(d1)
    c1 = np.conj(d1)
    cross = _smul(c1, d2).imag
    speed2 = _smul(c1, d1).real
    f = _sdiv(speed2, cross)
    return z + sb * cmath.exp(1j * beta) * _smul(f, d1), cross[:, 0]


def jet_evolutoid(curve, betas, t, span):
    """Points and tangents of ``K_{betas}`` of a planar NurbsCurve (z = 0) at ``t`` in ``span``.

    ``p(t) = x + sin(beta) |x'|^2 / (x' x x'') e^{i beta} x'`` (the line through x
    meeting the tangent under beta meets its neighbour there), applied in turn
    to truncated Taylor series of the curve (exact NURBS derivatives, division
    of series), so the values are exact to rounding; a cusp (``x' = 0``) cancels
    as a limit.  ``span`` is the index i of the knot span ``[U_i, U_i+1]``
    (its polynomial is used at both ends).  Returns ``(points (N, 2),
    tangents dp/dt (N, 2), levels)``; ``levels`` lists ``(k, cross, points)``
    for every step with sin(beta) != 0: ``cross = x' x x''`` of the k-th curve
    (k = 0: the given one) at its ``points``; its sign changes at inflections,
    where the evolutoid is at infinity.

    >>> from RationalMotion.nurbs import NurbsCurve
    >>> w = math.sqrt(0.5)                                  # a quarter of the unit circle
    >>> arc = NurbsCurve(2, [0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, w, 1])
    >>> p, _, _ = jet_evolutoid(arc, [math.pi / 2], np.array([0.3]), 2)
    >>> bool(np.abs(p).max() < 1e-14)                       # its evolute: the centre
    True
    """
    betas = [float(b) for b in betas]
    order = 4 * len(betas) + 3          # a step takes 2 orders, a cusp (0/0) 2 more
    levels = []
    # NaN marks the coefficients beyond a row's order: arithmetic on them is expected
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        z = _span_jets(curve, _derivative_poles(curve), span, np.asarray(t, float), order)
        for k, b in enumerate(betas):
            here = np.stack([z[:, 0].real, z[:, 0].imag], axis=-1)
            z, cross = _evolutoid_step(z, b)
            if cross is not None:
                levels.append((k, cross, here))
    L = float(curve.knots[span + 1] - curve.knots[span])
    pts = np.stack([z[:, 0].real, z[:, 0].imag], axis=-1)
    tan = np.stack([z[:, 1].real, z[:, 1].imag], axis=-1) / L
    return pts, tan, levels


def _spans(curve):
    U = np.asarray(curve.knots, float)
    p = curve.degree
    return [i for i in range(p, len(U) - p - 1) if U[i + 1] > U[i]]


def _interpolate(points, tangents, params, tol_abs):
    """Cubic interpolation through points at params with the end tangents (clamped spline)."""
    import Part
    V = FreeCAD.Vector
    pts = [V(float(x), float(y), 0.0) for x, y in points]
    ends = []
    for k, nb in ((0, 1), (-1, -2)):
        d = np.asarray(tangents[k], float)
        n = float(np.hypot(*d)) if np.all(np.isfinite(d)) else 0.0
        if n < 10 * tol_abs:
            # a cusp at the end: the tangent is 0, which OCC refuses; a tiny one is as good
            chord = (points[nb] - points[k]) * (1 if k == 0 else -1)
            d = chord / max(float(np.hypot(*chord)), 1e-300) * 10 * tol_abs
        ends.append(V(float(d[0]), float(d[1]), 0.0))
    bc = Part.BSplineCurve()
    bc.interpolate(Points=pts, Parameters=[float(u) for u in params], Tolerance=tol_abs,
                   InitialTangent=ends[0], FinalTangent=ends[1], Scale=False)
    return bc


def _check_inflections(levels_per_span, n):
    """A sign change of x' x x'' between neighbouring samples: an inflection (a pole)."""
    for level in range(n):
        seq = [(c, p) for levels in levels_per_span for k, c, p in levels if k == level]
        if not seq:
            continue
        c = np.concatenate([x for x, _ in seq])
        w = np.concatenate([p for _, p in seq])
        ok = np.isfinite(c)
        if not np.any(ok):
            continue
        scale = float(np.abs(c[ok]).max())
        s = np.sign(np.where(~ok | (np.abs(c) <= 1e-10 * scale), 0.0, c))
        nz = np.nonzero(s)[0]
        flips = nz[1:][s[nz[1:]] != s[nz[:-1]]]
        if len(flips):
            x, y = w[flips[0]]
            name = "the edge" if level == 0 else f"its evolutoid {level}"
            raise ValueError(f"{name} has an inflection (curvature 0) near ({x:.6g}, {y:.6g}): "
                             "the evolutoid runs off to infinity there; use an edge without "
                             "inflections (a convex arc)")


class DegenerateEvolutoid(ValueError):
    """The evolutoid is a single point (``point``, (2,)): a circle's evolute is its centre."""

    def __init__(self, point):
        super().__init__(f"the evolutoid is the single point ({point[0]:.6g}, {point[1]:.6g})")
        self.point = point


def fit_evolutoid(curve, betas, tolerance=DEFAULT_TOLERANCE, start=16, max_samples=4096):
    """An interpolating cubic ``Part.BSplineCurve`` of ``K_{betas}`` of a NurbsCurve in z = 0.

    One piece per knot span of ``curve`` (the evolutoid is analytic there),
    interpolated (parameters = the source's, end tangents from the jets) and
    joined with C0 knots; per piece the samples are doubled until the
    deviation at the midpoints is ``<= tolerance * size``.  Returns
    ``(bspline, samples, deviation, size)``; ValueError for inflections,
    points at infinity; :class:`DegenerateEvolutoid` for a single point.
    """
    import Part
    betas = [float(b) for b in betas]
    spans = _spans(curve)
    U = np.asarray(curve.knots, float)
    # a first look: finiteness, inflections (of every intermediate curve), size
    probe, levels = [], []
    for sp in spans:
        pts, _, lv = jet_evolutoid(curve, betas, np.linspace(U[sp], U[sp + 1], 65), sp)
        probe.append(pts)
        levels.append(lv)
    _check_inflections(levels, len(betas))
    allp = np.concatenate(probe)
    src = np.asarray(curve.evaluate(np.linspace(U[0], U[-1], 257)))[:, :2]
    if not np.all(np.isfinite(allp)):
        raise ValueError("the evolutoid has a point at infinity (an inflection or a straight "
                         "piece of the edge); use an edge without inflections")
    size = float(np.hypot(*np.ptp(allp, axis=0)))
    if size <= 1e-12 * float(np.hypot(*np.ptp(src, axis=0))):
        raise DegenerateEvolutoid(allp.mean(axis=0))
    tol_abs = 1e-13 * size
    pieces, samples, deviation = [], 0, 0.0
    for sp in spans:
        a, b = U[sp], U[sp + 1]
        n = start
        while True:
            t = np.linspace(a, b, n + 1)
            pts, tans, _ = jet_evolutoid(curve, betas, t, sp)
            tm = 0.5 * (t[1:] + t[:-1])
            ref, _, _ = jet_evolutoid(curve, betas, tm, sp)
            if not (np.all(np.isfinite(pts)) and np.all(np.isfinite(ref))):
                raise ValueError("the evolutoid has a point at infinity between the samples "
                                 "(an inflection of the edge or of an intermediate evolutoid)")
            bc = _interpolate(pts, tans, t, tol_abs)
            got = np.array([[v.x, v.y] for v in (bc.value(float(u)) for u in tm)])
            dev = float(np.abs(got - ref).max())
            if dev <= tolerance * size or n >= max_samples:
                break
            n *= 2
        pieces.append(bc)
        samples += n + 1
        deviation = max(deviation, dev)
    # join the pieces (C0 at the source's knots; the shared end points agree to rounding)
    poles, knots, mults = [], [], []
    for k, bc in enumerate(pieces):
        P = [np.array([v.x, v.y, v.z]) for v in bc.getPoles()]
        kn, mu = list(bc.getKnots()), list(bc.getMultiplicities())
        if k == 0:
            poles, knots, mults = P, kn, mu
        else:
            poles[-1] = 0.5 * (poles[-1] + P[0])
            poles += P[1:]
            mults[-1] = 3
            knots += kn[1:]
            mults += mu[1:]
    out = Part.BSplineCurve()
    out.buildFromPolesMultsKnots([FreeCAD.Vector(*p) for p in poles], mults, knots, False, 3)
    return out, samples, deviation, size

