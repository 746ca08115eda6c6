"""Evolutoids of general planar curves: ``K_beta`` and ``K_{beta_1..beta_n}`` (seed 001 §0).

Chains are handled exactly (:meth:`Chain.evolutoid`); NURBS curves and
:class:`PlanarCurve` objects numerically, from derivatives by finite
differences.
"""
from __future__ import annotations

import cmath
import math

import numpy as np

from ._validate import _real, _angle, _phi_array
from .chain import Chain

__all__ = ["PlanarCurve", "evolutoid", "iterated_evolutoid"]

# ---------------------------------------------------------------------------
# general planar curves
class PlanarCurve:
    """A planar parametric curve ``t -> point``, for the numerical routes (evolutoid, similarity).

    ``func(t)`` takes a 1-D array and returns (N, 2), (N, 3) (z ignored) or
    complex (N,) points; ``t_range = (t0, t1)``.  ``closed=None`` detects
    closedness from the end points.  ``knots``: parameters where the curve is
    not smooth (derivatives use one-sided differences there).

    >>> circle = PlanarCurve(lambda t: np.exp(1j * t), (0, 2 * math.pi))
    >>> circle.closed, circle(np.array([0.0])).tolist()
    (True, [[1.0, 0.0]])
    """

    def __init__(self, func, t_range, closed=None, knots=()):
        if not callable(func):
            raise ValueError(f"func = {func!r} is not callable; give a function t -> points")
        try:
            t0, t1 = (float(_real(v, "t_range")) for v in t_range)
        except TypeError:
            raise ValueError(f"t_range = {t_range!r}: expected a pair (t0, t1)") from None
        if not t1 > t0:
            raise ValueError(f"t_range = {t_range!r}: need t0 < t1")
        self.func, self.t_range = func, (t0, t1)
        self.knots = tuple(sorted(float(k) for k in knots if t0 < float(k) < t1))
        if closed is None:
            ends = self._z(np.array([t0, t1]))
            mid = self._z(np.linspace(t0, t1, 17))
            size = np.abs(mid - mid.mean()).max()
            closed = bool(abs(ends[1] - ends[0]) <= 1e-9 * max(size, 1e-300))
        self.closed = bool(closed)

    def _z(self, t):
        p = self.func(np.asarray(t, dtype=float))
        p = np.asarray(p)
        if np.iscomplexobj(p) and p.ndim == 1:
            z = p
        elif p.ndim == 2 and p.shape[1] in (2, 3):
            if np.iscomplexobj(p):
                raise ValueError("PlanarCurve: func returned complex coordinates; the "
                                 "numerical routes need a real curve")
            z = p[:, 0] + 1j * p[:, 1]
        else:
            raise ValueError(f"PlanarCurve: func returned shape {p.shape}; expected (N, 2), "
                             "(N, 3) or complex (N,)")
        if z.shape != np.shape(t):
            raise ValueError(f"PlanarCurve: func returned {z.shape[0]} points for "
                             f"{np.size(t)} parameters")
        return z

    def __call__(self, t):
        t, scalar = _phi_array(t, "t")
        z = self._z(t)
        pts = np.stack([z.real, z.imag], axis=-1)
        return pts[0] if scalar else pts

    def __repr__(self):
        return f"PlanarCurve({self.func!r}, {self.t_range}, closed={self.closed})"


def _as_planar(curve):
    """PlanarCurve from a PlanarCurve or a NURBS curve (duck-typed: evaluate, domain)."""
    if isinstance(curve, PlanarCurve):
        return curve
    if hasattr(curve, "evaluate") and hasattr(curve, "domain"):
        lo, hi = curve.domain
        knots = tuple(getattr(curve, "knots", ()))
        pts = np.asarray(curve.evaluate(np.linspace(lo, hi, 33)))
        if pts.ndim == 2 and pts.shape[1] == 3:
            size = np.ptp(pts[:, :2], axis=0).max()
            if np.ptp(pts[:, 2]) > 1e-9 * max(size, 1e-300):
                raise ValueError("the NURBS curve is not planar in a plane z = const; the "
                                 "evolutoid and similarity routes are planar")
        return PlanarCurve(lambda t: curve.evaluate(np.clip(t, lo, hi)), (lo, hi), None, knots)
    raise ValueError(f"curve = {curve!r}: expected a Chain, a NurbsCurve or a PlanarCurve "
                     "(wrap a function as PlanarCurve(func, (t0, t1)))")


_STENCILS = {}


def _stencil(offsets, order):
    key = (tuple(offsets), order)
    if key not in _STENCILS:
        k = np.asarray(offsets, float)
        V = np.array([k ** m / math.factorial(m) for m in range(len(k))])
        e = np.zeros(len(k))
        e[order] = 1.0
        _STENCILS[key] = np.linalg.solve(V, e)
    return _STENCILS[key]


def _derivatives(curve, t, step):
    """x, x', x'' (complex) by 8th-order central differences, one-sided near knots/ends."""
    t0, t1 = curve.t_range
    bounds = np.array([t0, *curve.knots, t1])
    x = curve._z(t)
    d1 = np.empty_like(x)
    d2 = np.empty_like(x)
    j = np.clip(np.searchsorted(bounds, t, side="right") - 1, 0, len(bounds) - 2)
    lo, hi = bounds[j], bounds[j + 1]
    central = (t - 4 * step >= lo) & (t + 4 * step <= hi)
    forward = ~central & (t + 6 * step <= hi)
    backward = ~central & ~forward
    # one-sided: 7 points (order 5-6); longer stencils have large, noisy coefficients
    for mask, offs in ((central, tuple(range(-4, 5))), (forward, tuple(range(7))),
                       (backward, tuple(range(-6, 1)))):
        if not np.any(mask):
            continue
        tt = t[mask]
        F = np.stack([curve._z(tt + o * step) for o in offs], axis=-1)
        d1[mask] = F @ _stencil(offs, 1) / step
        d2[mask] = F @ _stencil(offs, 2) / step ** 2
    return x, d1, d2


def _numerical_evolutoid(curve, beta, step=None):
    pc = _as_planar(curve)
    if not isinstance(beta, float):
        raise ValueError(f"beta = {beta!r}: complex angles need the exact route; give a Chain "
                         "(or a real beta for a general curve)")
    t0, t1 = pc.t_range
    h = (t1 - t0) * 5e-4 if step is None else float(_real(step, "step"))
    rot = cmath.exp(1j * beta)
    sb = math.sin(beta)

    def func(t):
        x, d1, d2 = _derivatives(pc, np.asarray(t, float), h)
        cross = (np.conj(d1) * d2).imag
        if sb == 0:
            return x
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            return x + (sb * np.abs(d1) ** 2 / cross) * (rot * d1)

    return PlanarCurve(func, pc.t_range, pc.closed, pc.knots)


def evolutoid(curve, beta, step=None):
    """The evolutoid K_beta of a curve: the envelope of the lines meeting its tangents under beta.

    Paper §0 (``K_{beta_1 ... beta_n}`` is the iteration).

    * :class:`Chain`: exact, a Chain again (iterate for K_{beta_1..beta_n});
      ``h_beta(psi) = cos(beta) h(psi - beta) + sin(beta) h'(psi - beta)``;
      complex beta allowed (complexified chain).
    * NurbsCurve or :class:`PlanarCurve` x(t): numerically, a PlanarCurve with
      the same parameter,  ``p(t) = x + sin(beta) |x'|^2/(x' x x'') e^{i beta} x'``
      (the line ``x + s e^{i beta} x'`` meets its neighbour there), x', x''
      by 8th-order differences with ``step`` (default 5e-4 of the range),
      about 1e-9 relative; inflections map to infinity (inf/nan).

    >>> ev = evolutoid(Chain([(1, -1, 0)]), math.pi / 2)
    >>> round(ev.links[0].length, 12)
    2.0
    """
    b = _angle(beta)
    if isinstance(curve, Chain):
        return curve.evolutoid(b)
    return _numerical_evolutoid(curve, b, step)


def iterated_evolutoid(curve, betas, step=None):
    """``K_{beta_1 ... beta_n}`` (paper §0): evolutoids applied in turn (they commute for chains).

    A complexified result of a chain whose imaginary part is rounding (angles
    closed under conjugation) is returned as a real Chain.

    >>> b = 0.5j * math.log(3)
    >>> K = iterated_evolutoid(Chain([(1, -1, 0)]), [b, -b])     # a point (paper §2)
    >>> bool(np.ptp(K.envelope(np.linspace(0, 6, 7)), axis=0).max() < 1e-12)
    True
    """
    out = curve
    for b in betas:
        out = evolutoid(out, b, step)
    if isinstance(out, Chain) and not out.is_real:
        try:
            out = out.to_real()
        except ValueError:
            pass
    return out

