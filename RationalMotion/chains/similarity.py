"""The similarity matcher: is one planar curve a direct similar image of another?

Tests the paper's ``T_a[K0] = K_{beta_1..beta_n}`` (seed 001 §0) on samples.
"""
from __future__ import annotations

import cmath
import math
from typing import NamedTuple

import numpy as np

from .chain import Chain
from .curves import _as_planar

__all__ = ["Similarity", "similarity"]

# ---------------------------------------------------------------------------
# similarity of two curves from point samples
class Similarity(NamedTuple):
    """Result of :func:`similarity`: ``z -> scale e^{i angle} z + translation`` maps a onto b."""
    scale: float
    angle: float
    translation: np.ndarray
    residual: float
    ok: bool
    shift: float
    reversed: bool
    message: str

    def apply(self, points):
        """Apply ``z -> scale e^{i angle} z + translation`` to points (N, 2) (or (2,)).

        >>> a = Chain([(1, -1, 0)])
        >>> r = similarity(a, a.evolutoid(math.pi / 2))
        >>> ev = a.evolutoid(math.pi / 2)
        >>> bool(np.allclose(r.apply(a.envelope(0.3)), ev.envelope(0.3 + r.shift)))
        True
        """
        p = np.asarray(points, float)
        z = p[..., 0] + 1j * p[..., 1]
        w = self.scale * cmath.exp(1j * self.angle) * z + complex(*self.translation)
        return np.stack([w.real, w.imag], axis=-1)


class _Sampler:
    """A curve as a continuous function of a canonical parameter.

    kind 'angle': a chain, parameter phi (period P); kind 'arclength':
    normalised arc length in [0, 1] (closed: periodic).
    """

    def __init__(self, kind, at, period, closed):
        self.kind, self.at, self.period, self.closed = kind, at, period, closed


def _arclength_sampler(dense, closed):
    """Cubic Hermite interpolation of the points in their (normalised) chord length."""
    z = np.asarray(dense, complex)
    z = z[np.concatenate([[True], np.diff(z) != 0])]        # repeated points
    if closed and len(z) > 1 and z[-1] == z[0]:
        z = z[:-1]
    n = len(z)
    if n < 3:
        return None
    zz = np.concatenate([z, z[:1]]) if closed else z
    seg = np.abs(np.diff(zz))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = s[-1]
    s = s / total
    h = np.diff(s)
    # 3-point (non-uniform) derivative estimates dz/ds at the nodes
    if closed:
        hm, hp = np.roll(h, 1), h                      # h_{j-1}, h_j for j = 0..n-1
        zm, zp = np.roll(z, 1), np.roll(z, -1)
        d = (hm ** 2 * zp - hp ** 2 * zm + (hp ** 2 - hm ** 2) * z) / (hp * hm * (hp + hm))
        d = np.concatenate([d, d[:1]])
    else:
        d = np.empty(n, complex)
        hm, hp = h[:-1], h[1:]
        d[1:-1] = (hm ** 2 * z[2:] - hp ** 2 * z[:-2] + (hp ** 2 - hm ** 2) * z[1:-1]) \
            / (hp * hm * (hp + hm))
        d[0] = (z[1] - z[0]) / h[0] if n == 2 else \
            ((2 * h[0] + h[1]) * (z[1] - z[0]) / h[0] - h[0] * (z[2] - z[1]) / h[1]) \
            / (h[0] + h[1])
        d[-1] = (z[-1] - z[-2]) / h[-1] if n == 2 else \
            ((2 * h[-1] + h[-2]) * (z[-1] - z[-2]) / h[-1] - h[-1] * (z[-2] - z[-3]) / h[-2]) \
            / (h[-1] + h[-2])

    def at(u):
        u = np.mod(u, 1.0) if closed else np.clip(u, 0.0, 1.0)
        j = np.clip(np.searchsorted(s, u, side="right") - 1, 0, len(h) - 1)
        hj = h[j]
        x = (u - s[j]) / hj
        h00 = (1 + 2 * x) * (1 - x) ** 2
        h10 = x * (1 - x) ** 2
        h01 = x ** 2 * (3 - 2 * x)
        h11 = x ** 2 * (x - 1)
        return h00 * zz[j] + h10 * hj * d[j] + h01 * zz[j + 1] + h11 * hj * d[j + 1]

    return _Sampler("arclength", at, 1.0, closed)


def _sampler(curve, dense, closed):
    if isinstance(curve, Chain):
        if not curve.is_real:
            try:
                curve = curve.to_real()
            except ValueError:
                raise ValueError("similarity: a complexified chain (complex beta) is not a real "
                                 "curve; compare K_{beta, conj(beta)} instead") from None
        if curve.rates_exact is not None and not [k for k in curve._kappa_terms()[0] if k]:
            return None, None                           # K0 is a single point
        period = curve.period
        if period is None:
            raise ValueError("similarity: the chain's envelope does not close (non-rational "
                             "rates, or line or spiral polodes); pass "
                             "PlanarCurve(chain.envelope, (phi0, phi1), closed=False) or "
                             "sampled points")

        def at(phi):
            p = curve.envelope(np.asarray(phi, float))
            return p[:, 0] + 1j * p[:, 1]

        return _Sampler("angle", at, period, True), (at, (0.0, period), True)
    if isinstance(curve, np.ndarray) or isinstance(curve, (list, tuple)):
        a = np.asarray(curve)
        if np.iscomplexobj(a) and a.ndim == 1:
            z = a.astype(complex)
        elif a.ndim == 2 and a.shape[1] in (2, 3) and not np.iscomplexobj(a):
            z = a[:, 0].astype(float) + 1j * a[:, 1].astype(float)
        else:
            raise ValueError(f"similarity: points of shape {a.shape}; expected (N, 2), (N, 3) "
                             "or complex (N,)")
        if len(z) < 8:
            raise ValueError(f"similarity: {len(z)} points are too few; give at least 8")
        if not np.all(np.isfinite(z)):
            raise ValueError("similarity: the points contain NaN or inf")
        size = np.abs(z - z.mean()).max()
        if closed is None:      # closed if the end gap is no longer than the longest step
            closed = bool(abs(z[-1] - z[0]) <= 2 * np.abs(np.diff(z)).max())
        if closed and abs(z[-1] - z[0]) <= 1e-9 * max(size, 1e-300):
            z = z[:-1]
        return None, (z, None, closed)
    pc = _as_planar(curve)
    cl = pc.closed if closed is None else bool(closed)
    return None, (pc._z, pc.t_range, cl)


def _to_arclength(spec, dense):
    f, rng, closed = spec
    if rng is None:
        return _arclength_sampler(f, closed)
    t0, t1 = rng
    t = np.linspace(t0, t1, dense, endpoint=not closed)
    z = f(t)
    if not np.all(np.isfinite(z)):
        raise ValueError("similarity: the curve has NaN/inf points (an evolutoid through "
                         "an inflection?); restrict its range")
    return _arclength_sampler(z, closed)


def _fit(A, B):
    """Least squares B ~ s A + w (complex); returns s, w, residual vector."""
    Am, Bm = A.mean(), B.mean()
    Ac, Bc = A - Am, B - Bm
    den = np.vdot(Ac, Ac).real
    s = np.vdot(Ac, Bc) / den
    w = Bm - s * Am
    return s, w, B - s * A - w


def _refine(sa, sb, grid, sign, delta0, step):
    """Gauss-Newton on (s, w, delta) for b(sign*grid + delta) ~ s a(grid) + w."""
    A = sa.at(grid)
    delta = delta0
    s, w, r = _fit(A, sb.at(sign * grid + delta))
    for _ in range(40):
        B = sb.at(sign * grid + delta)
        r = B - s * A - w
        dB = (sb.at(sign * grid + delta + step) - sb.at(sign * grid + delta - step)) / (2 * step)
        J = np.stack([-A, -1j * A, -np.ones_like(A), -1j * np.ones_like(A), dB], axis=-1)
        Jr = np.concatenate([J.real, J.imag])
        rr = np.concatenate([r.real, r.imag])
        dx, *_ = np.linalg.lstsq(Jr, -rr, rcond=None)
        s += dx[0] + 1j * dx[1]
        w += dx[2] + 1j * dx[3]
        delta += dx[4]
        if abs(dx[4]) <= 1e-15 * sb.period and abs(dx[0] + 1j * dx[1]) <= 1e-15 * abs(s):
            break
    B = sb.at(sign * grid + delta)
    s, w, r = _fit(A, B)
    return s, w, r, delta, B


def similarity(curve_a, curve_b, samples=1024, tol=None, closed=None, dense=1 << 15):
    """A direct similarity ``z -> s z + w`` (s = scale e^{i angle}) mapping curve_a onto curve_b.

    The paper's ``T_a[K0] = K_{beta_1..beta_n}`` (§0), tested on samples.

    Curves: a real :class:`Chain` (one period of K0), a NurbsCurve, a
    :class:`PlanarCurve`, or sampled points (N, 2)/(N, 3)/complex (N,).
    Two chains are compared on their canonical parameter, the line angle
    (a similarity turning by ``a`` maps the point at phi to the point at
    ``phi + a``, up to the period); other curves on normalised arc length
    (resampled from ``dense`` points).  Closed curves: the best cyclic shift
    (FFT cross-correlation), both orientations, then Gauss-Newton on
    ``(s, w, shift)``.  Open curves (``closed=False``): ends correspond.
    ``residual`` = RMS misfit / RMS radius of b on ``samples`` points;
    ``ok = residual <= tol``.  No fit is reported, not raised (``ok`` False,
    ``message`` says why).  Accuracy: two chains match to rounding; curves
    that can be evaluated (resampled from ``dense`` points) to about 1e-8;
    sampled points to about ``(spacing/size)^2`` (the chord length misses
    cusp tips by that much).  ``tol=None``: 1e-6, or 1e-4 when a curve is
    given as points.

    >>> a = Chain([(1, -1, 0)])
    >>> r = similarity(a, a.evolutoid(math.pi / 2))
    >>> r.ok, round(r.scale, 9), round(math.degrees(r.angle) % 90, 6)
    (True, 2.0, 45.0)
    """
    samples = int(samples)
    if samples < 16:
        raise ValueError(f"samples = {samples}: give at least 16")
    if tol is None:
        pts = any(isinstance(x, (np.ndarray, list, tuple)) for x in (curve_a, curve_b))
        tol = 1e-4 if pts else 1e-6
    sa, spec_a = _sampler(curve_a, dense, closed)
    sb, spec_b = _sampler(curve_b, dense, closed)
    nan2 = np.array([math.nan, math.nan])
    if spec_a is None or spec_b is None:
        return Similarity(math.nan, math.nan, nan2, math.inf, False, 0.0, False,
                          f"curve_{'a' if spec_a is None else 'b'} is a single point: "
                          "no similarity")
    if not (sa is not None and sb is not None
            and abs(sa.period - sb.period) <= 1e-9 * sa.period):
        sa = _to_arclength(spec_a, dense)
        sb = _to_arclength(spec_b, dense)
    if sa is None or sb is None:
        return Similarity(math.nan, math.nan, nan2, math.inf, False, 0.0, False,
                          "a curve has zero length (a point): no similarity")
    if sa.closed != sb.closed:
        return Similarity(math.nan, math.nan, nan2, math.inf, False, 0.0, False,
                          "one curve is closed and the other is open")
    P = sa.period
    if sa.closed:
        grid = np.arange(samples) * (P / samples)
    else:
        grid = np.linspace(0.0, 1.0, samples)
    A = sa.at(grid)
    Ac = A - A.mean()
    normA = np.vdot(Ac, Ac).real
    if not normA > 0:
        return Similarity(math.nan, math.nan, nan2, math.inf, False, 0.0, False,
                          "curve_a is a single point: no similarity")
    best = None
    for sign in (1.0, -1.0):
        if sa.closed:
            B = sb.at(sign * grid)
            Bc = B - B.mean()
            cc = np.fft.ifft(np.conj(np.fft.fft(Ac)) * np.fft.fft(Bc)) * samples
            score = np.abs(cc) ** 2
            k = int(np.argmax(score))
            # parabolic sub-sample estimate of the peak
            y0, y1, y2 = score[k - 1], score[k], score[(k + 1) % samples]
            den = y0 - 2 * y1 + y2
            frac = 0.5 * (y0 - y2) / den if den < 0 else 0.0
            delta0 = sign * (k + frac) * (P / samples)
            s, w, r, delta, Bf = _refine(sa, sb, grid, sign, delta0, 1e-6 * P)
        else:
            delta = 0.0 if sign > 0 else 1.0
            Bf = sb.at(sign * grid + delta)
            s, w, r = _fit(A, Bf)
        Bc = Bf - Bf.mean()
        rms_b = math.sqrt(np.vdot(Bc, Bc).real / samples)
        res = math.sqrt(np.vdot(r, r).real / samples) / rms_b if rms_b > 0 else math.inf
        if best is None or res < best[0]:
            best = (res, s, w, delta, sign < 0, rms_b)
    res, s, w, delta, rev, rms_b = best
    if rms_b == 0:
        return Similarity(0.0, 0.0, np.array([w.real, w.imag]), math.inf, False, 0.0, False,
                          "curve_b is a single point: scale 0 is no similarity")
    ok = bool(res <= tol)
    msg = "fit" if ok else (f"no direct similarity fits: relative residual {res:.3g} > "
                            f"tol={tol}")
    return Similarity(float(abs(s)), float(cmath.phase(s)), np.array([w.real, w.imag]),
                      float(res), ok, float(delta), bool(rev), msg)

