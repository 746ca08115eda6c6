"""Splitting a rational motion (seed 000 §4): a spherical motion plus a translation.

Eq. 22 reads, for the Cartesian image of ``p``::

    B(t) p = v / (v0* xi) + U p / xi

so every rational motion of order m and class k is the **spherical** rational
motion ``x -> U x / xi`` of order ``2k`` that fixes the origin, followed by the
**translation** along the rational curve ``v / (v0* xi)``, the path of the
origin, of order at most m (seed 000 §4, after eq. 22).  :func:`split` returns
both, exactly: the spherical part as a :class:`~RationalMotion.Motion`
(``d`` kept, ``v0* = 1``, ``v = 0``) and the translation as the exact
:class:`~RationalMotion.NurbsCurve` of the origin's trajectory.

The Darboux motion (m = 2, k = 1) splits further (seed 000 §4, table of
MATH.md §1): its rotation part ``d = p + t q`` is ``(r + t) q`` with
``r = p q^-1``, a rotation about the fixed direction ``a = Vec(p ~q)`` after a
constant one, so the motion is a **planar elliptic motion** in the planes
orthogonal to ``a`` combined with an **axial oscillation** ``z(t) a`` that is
harmonic in the rotation angle ``theta``: ``z = c0 + c1 cos theta + c2 sin theta``
(:func:`darboux_decomposition`).

>>> import RationalMotion as rm
>>> M = rm.motions.darboux()
>>> spherical, translation = split(M, (0, 1))
>>> spherical.order, spherical.klass, translation.degree
(2, 1, 2)
>>> p = [1.0, 2.0, 0.5]
>>> bool(abs(M.apply(p, 0.3) - spherical.apply(p, 0.3) - translation.evaluate(0.3)).max() < 1e-12)
True
"""
from __future__ import annotations

import math

import numpy as np

from .algebra.quaternion import qconj, qmul

__all__ = ["split", "spherical_part", "darboux_decomposition", "DarbouxDecomposition"]


def spherical_part(motion):
    """The spherical motion ``x -> U x / xi`` (order 2k) of ``motion`` (seed 000, eq. 22).

    Same rotation part ``d``, ``v0* = 1``, ``v = 0``: it fixes the origin.

    >>> import RationalMotion as rm
    >>> S = spherical_part(rm.motions.twin_crank())
    >>> S.order, S.klass, S.fixed_point()
    (4, 2, (0.0, 0.0, 0.0))
    """
    from .motion import Motion
    return Motion(d=[p.coeffs for p in motion.d], v0=[1], v=[[0], [0], [0]])


def split(motion, t_range):
    """``(spherical, translation)`` of ``motion`` on ``t_range`` (seed 000 §4, eq. 22).

    ``spherical``: the :class:`Motion` ``x -> U x / xi`` of order ``2k`` fixing
    the origin.  ``translation``: the exact :class:`NurbsCurve` of the origin's
    path ``v / (v0* xi)`` over ``t_range`` (parameter t), so that
    ``motion.apply(p, t) == spherical.apply(p, t) + translation.evaluate(t)``.
    A real root of ``v0*`` in the range (the origin passes through infinity)
    raises ValueError.

    >>> import RationalMotion as rm
    >>> s, c = split(rm.motions.cubic_translation(), (0, 1))
    >>> s.order, c.degree
    (0, 3)
    """
    from .motion import Motion
    if not isinstance(motion, Motion):
        raise ValueError(f"split: expected an rm.Motion, got {type(motion).__name__}")
    try:
        translation = motion.trajectory((0, 0, 0), t_range)
    except ValueError as e:
        raise ValueError(f"split: the translation part v/(v0* xi) on t_range={t_range!r}: "
                         f"{e}") from None
    return spherical_part(motion), translation


class DarbouxDecomposition:
    """The Darboux motion as a planar elliptic motion and a harmonic axial oscillation.

    ``planar`` (Motion: the rotation about ``axis`` and the translation's
    component orthogonal to it), ``oscillation`` (Motion: the translation
    ``z(t) axis``), ``axis`` (unit vector), and ``z(theta) = offset +
    amplitude cos(theta - phase)`` in the rotation angle ``theta(t)`` of
    :meth:`angle` (eq. 22; seed 000 §4).  ``oscillation * planar`` is the motion.
    """

    def __init__(self, planar, oscillation, axis, r, coefficients):
        self.planar = planar
        self.oscillation = oscillation
        self.axis = axis
        self._r = r
        c0, c1, c2 = coefficients
        self.offset = c0
        self.amplitude = math.hypot(c1, c2)
        self.phase = math.atan2(c2, c1)

    def angle(self, t):
        """The rotation angle theta(t) about ``axis`` (relative to t = inf)."""
        r0, rv = self._r
        return 2.0 * np.arctan2(rv, r0 + np.asarray(t, dtype=float))

    def axial(self, t):
        """The oscillation z(t) = offset + amplitude cos(theta(t) - phase)."""
        return self.offset + self.amplitude * np.cos(self.angle(t) - self.phase)

    def __repr__(self):
        return (f"DarbouxDecomposition(axis={np.round(self.axis, 12).tolist()}, "
                f"amplitude={self.amplitude:.6g}, offset={self.offset:.6g})")


def darboux_decomposition(motion):
    """Split a Darboux motion (order 2, class 1) into an elliptic and an axial motion.

    With ``d = p + t q`` (class 1) the rotation axis ``a = Vec(p ~q)`` is fixed;
    the translation ``c = v / (v0* xi)`` splits into ``c - (a.c) a / a.a``
    (planar part) and ``(a.c) a / a.a`` (the oscillation).  Exact motion data
    give exact parts.  Raises ValueError for other orders/classes.

    >>> import RationalMotion as rm
    >>> D = darboux_decomposition(rm.motions.darboux())
    >>> D.planar.order, D.planar.klass, D.oscillation.klass
    (2, 1, 0)
    """
    from .motion import Motion
    if not isinstance(motion, Motion):
        raise ValueError(f"darboux_decomposition: expected an rm.Motion, got "
                         f"{type(motion).__name__}")
    if (motion.order, motion.klass) != (2, 1):
        raise ValueError(f"darboux_decomposition: the Darboux motion has order 2 and class 1 "
                         f"(seed 000 §4); this motion has order {motion.order}, class "
                         f"{motion.klass}; use split() for the spherical + translation parts")
    coeff = [list(p.coeffs) + [0] * (2 - len(p.coeffs)) for p in motion.d]
    p = [c[0] for c in coeff]
    q = [c[1] for c in coeff]
    pq = qmul(p, qconj(q))                 # r = p q^-1 = p ~q / |q|^2
    a = pq[1:]
    aa = sum(x * x for x in a)
    if aa == 0:
        raise ValueError("darboux_decomposition: the rotation part has no rotation axis")
    v = motion.v
    av = a[0] * v[0] + a[1] * v[1] + a[2] * v[2]
    v_axial = [av * (x / aa) for x in a]
    v_planar = [v[i] - v_axial[i] for i in range(3)]
    planar = Motion(d=[c.coeffs for c in motion.d], v0=motion.v0.coeffs,
                    v=[c.coeffs for c in v_planar])
    w = motion.v0 * motion.xi
    oscillation = Motion(d=[[1], [0], [0], [0]], v0=w.coeffs, v=[c.coeffs for c in v_axial])
    # r = p ~q / |q|^2; theta(t) = 2 atan2(|Vec r|, r0 + t) about the unit axis a/|a|
    qq = float(sum(x * x for x in q))
    norm_a = math.sqrt(float(aa))
    r = (float(pq[0]) / qq, norm_a / qq)
    axis = np.array([float(x) for x in a]) / norm_a
    # z(t) = (a.v)/(|a| v0* xi) = c0 + c1 cos theta + c2 sin theta: three parameters,
    # read off at three values of t (exact theory; the fit is a 3x3 solve)
    ts = -r[0] + r[1] * np.array([-1.0, 0.0, 1.0])     # theta = 3 pi/2, pi, pi/2
    th = 2.0 * np.arctan2(r[1], r[0] + ts)
    z = np.array([float(av(t)) / (norm_a * float(w(t))) for t in ts])
    A = np.column_stack([np.ones(3), np.cos(th), np.sin(th)])
    coefficients = np.linalg.solve(A, z)
    return DarbouxDecomposition(planar, oscillation, axis, r, coefficients)

