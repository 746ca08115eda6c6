"""The named families of rational motions (seed 000 §4, §6, §7).

Each constructor returns a :class:`~RationalMotion.motion.Motion`; defaults
give a typical, non-degenerate member with integer (exact) coefficients.

========  ======  ===============================================================
order m   class k family
========  ======  ===============================================================
2, 3, 4   0       rational translations (:func:`quadratic_translation`, ...)
2         1       Darboux motion (:func:`darboux`)
3         1       Darboux motion + straight translation (:func:`cubic_darboux`)
4         1       Röschel case b (:func:`roeschel_quartic`)
4         2       spherical twin crank + quartic translation (:func:`twin_crank`)
2k        k       spherical motions (:func:`spherical`)
any       any     planar (:func:`planar`), Schönflies (:func:`schoenflies`),
                  random (:func:`generic`)
========  ======  ===============================================================

>>> darboux().order, darboux().klass
(2, 1)
"""
from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from .algebra.polynomial import Poly
from .algebra.quaternion import qmul
from .motion import Motion

__all__ = ["translation", "bezier_translation", "quadratic_translation", "cubic_translation",
           "quartic_translation", "darboux", "cubic_darboux", "roeschel_quartic",
           "twin_crank", "spherical", "planar", "schoenflies", "generic", "screw", "FAMILIES"]

_Z = [0]


def translation(v, v0=(1,)):
    """The rational translation along the curve ``v(t) / v0(t)`` (class 0).

    ``Q = 2 v0 + eps v`` (eq. 5); the order is ``max(deg v0, deg v)``.

    >>> translation([[0, 1], [0, 0, 1], [0]]).order
    2
    """
    return Motion(d=[[1], _Z, _Z, _Z], v0=v0, v=v)


def bezier_translation(points, weights=None):
    """Translation along the rational Bézier curve with control ``points``, t in [0, 1].

    The order is the curve's degree ``len(points) - 1`` (if not degenerate).
    """
    P = [list(p) for p in points]
    if len(P) < 2 or any(len(p) != 3 for p in P):
        raise ValueError(f"bezier_translation: need at least 2 control points of 3 "
                         f"coordinates, got {points!r}")
    n = len(P) - 1
    w = [1] * (n + 1) if weights is None else list(weights)
    if len(w) != n + 1:
        raise ValueError(f"bezier_translation: {n + 1} points but {len(w)} weights")
    # b_i^n(t) = C(n,i) t^i (1-t)^(n-i) in the power basis
    basis = []
    for i in range(n + 1):
        b = Poly([math.comb(n, i)]) * Poly([0, 1]) ** i * Poly([1, -1]) ** (n - i)
        basis.append(b)
    v0 = sum((basis[i] * w[i] for i in range(n + 1)), Poly([0]))
    v = [sum((basis[i] * (w[i] * P[i][c]) for i in range(n + 1)), Poly([0]))
         for c in range(3)]
    # the origin is moved to v/v0; eq. 5 uses T(v) = 2 v0 + eps v with v/v0 the target
    return translation([p.coeffs for p in v], v0.coeffs)


def quadratic_translation(points=((0, 0, 0), (2, 3, 0), (4, 0, 2)), weights=None):
    """Quadratic translation (m = 2, k = 0) along a conic (rational Bézier of degree 2)."""
    return _checked(bezier_translation(points, weights), 2, 0, "quadratic_translation")


def cubic_translation(points=((0, 0, 0), (2, 3, 0), (4, 0, 2), (6, 2, 1)), weights=None):
    """Cubic translation (m = 3, k = 0) along a rational cubic."""
    return _checked(bezier_translation(points, weights), 3, 0, "cubic_translation")


def quartic_translation(points=((0, 0, 0), (2, 3, 0), (4, 0, 2), (6, 2, 1), (8, -1, 0)),
                        weights=None):
    """Quartic translation (m = 4, k = 0) along a rational quartic."""
    return _checked(bezier_translation(points, weights), 4, 0, "quartic_translation")


def darboux(v1=(2, 1, 0), v2=(0, 3, 1), v3=(0, 2, 0)):
    """Darboux motion (m = 2, k = 1): rotation about the z-axis, ``d = t + k``.

    ``v0* = 1``, ``v = (v1, v2, v3)`` quadratic.  The translation
    ``v / (1 + t^2)`` is harmonic in the rotation angle, so the motion is a planar
    ellipse motion combined with a harmonic oscillation along the axis; every
    trajectory is a planar conic (seed 000 §4).
    """
    return _checked(Motion(d=[[0, 1], _Z, _Z, [1]], v0=[1], v=[v1, v2, v3]), 2, 1, "darboux")


def cubic_darboux(root=2, v1=(1, 2, 0, 1), v2=(0, 1, 3, 0), v3=(1, 0, 1, 2)):
    """m = 3, k = 1: a Darboux motion composed with a straight translation.

    ``d = t + k``, ``v0* = t - root``: every trajectory passes through the one
    real point at infinity ``v(root)`` (Wunderlich, seed 000 §4).
    """
    return _checked(Motion(d=[[0, 1], _Z, _Z, [1]], v0=[-root, 1], v=[v1, v2, v3]), 3, 1,
                    "cubic_darboux")


def roeschel_quartic(v0=(-4, 0, 1), v1=(1, 0, 2, 0, 1), v2=(0, 1, 0, 3, 0),
                     v3=(2, 0, 1, 1, 1)):
    """Röschel's case b (m = 4, k = 1): rotation about a fixed axis + quartic translation.

    ``d = t + k``, ``v0*`` quadratic; its two roots give the two points at
    infinity through which every trajectory passes (default roots t = +-2).
    """
    return _checked(Motion(d=[[0, 1], _Z, _Z, [1]], v0=v0, v=[v1, v2, v3]), 4, 1,
                    "roeschel_quartic")


def twin_crank(axis1=(0, 0, 1), axis2=(0, Fraction(3, 5), Fraction(4, 5)),
               v1=(1, 0, 2, 0, 1), v2=(0, 2, 0, 1, 0), v3=(0, 0, 1, 0, 0)):
    """Röschel's case a (m = 4, k = 2): spherical twin crank + quartic translation.

    ``d = (t + a1)(t + a2)`` with unit axes ``a1`` (fixed) and ``a2`` (moving):
    two rotations with equal angle (the two congruent quadratic cones rolling on
    each other), ``xi = (1 + t^2)^2``; ``v0* = 1`` and ``v`` quartic.
    Give rational unit axes to stay exact.
    """
    for name, a in (("axis1", axis1), ("axis2", axis2)):
        if len(a) != 3:
            raise ValueError(f"twin_crank: {name} must have 3 components, got {a!r}")
        n2 = sum(Fraction(c) ** 2 if not isinstance(c, float) else c * c for c in a)
        if abs(float(n2) - 1) > 1e-12:
            raise ValueError(f"twin_crank: {name}={a!r} must be a unit vector "
                             f"(|a|^2 = {float(n2)}); e.g. (0, 3/5, 4/5)")
    f1 = [Poly([0, 1])] + [Poly([c]) for c in axis1]
    f2 = [Poly([0, 1])] + [Poly([c]) for c in axis2]
    d = qmul(f1, f2)
    return _checked(Motion(d=[p.coeffs for p in d], v0=[1], v=[v1, v2, v3]), 4, 2, "twin_crank")


def spherical(d=None, k=2, seed=0):
    """A spherical motion of order ``2k`` about the origin (seed 000 §6).

    ``v0* = 1/2``, ``v = 0``; ``d`` given (4 coefficient lists), or random
    integers of degree ``k``.  Trajectories lie on spheres; with integer data the
    trajectory ``(xi, U e3)`` of (0, 0, 1) is a Pythagorean quadruple exactly.
    """
    if d is None:
        if not isinstance(k, int) or k < 1:
            raise ValueError(f"spherical: class k must be an integer >= 1, got {k!r}")
        rng = np.random.default_rng(seed)
        d = _random_d(rng, k)
    M = Motion(d=d, v0=[Fraction(1, 2)], v=[_Z, _Z, _Z])
    return M


def planar(d0=(0, 1), d3=(1,), v1=(1, 0, 2), v2=(0, 3, 1), v0=(1,)):
    """A planar motion in the plane z = 0: ``d1 = d2 = 0``, ``v3 = 0`` (seed 000 §7)."""
    return Motion(d=[d0, _Z, _Z, d3], v0=v0, v=[v1, v2, _Z])


def schoenflies(d0=(0, 1), d3=(1,), v1=(1, 0, 2), v2=(0, 3, 1), v3=(0, 1, 1), v0=(1,)):
    """A Schönflies motion (Zylinderschrotung): ``d1 = d2 = 0`` (seed 000 §7).

    The rotation axis keeps its direction (z); the translation is arbitrary.
    """
    return Motion(d=[d0, _Z, _Z, d3], v0=v0, v=[v1, v2, v3])


def _random_d(rng, k):
    while True:
        d = [[int(x) for x in rng.integers(-4, 5, size=k + 1)] for _ in range(4)]
        if any(c[-1] != 0 for c in d):
            return d


def generic(m, k, seed=0):
    """A random motion of exactly order ``m`` and class ``k`` (integer coefficients).

    ``v0*`` has degree ``m - 2k`` and no real root in [-1, 1], so sweeps over
    ``t in [-1, 1]`` are always valid.  Raises ValueError if ``k > floor(m/2)``.

    >>> M = generic(7, 3, seed=1); (M.order, M.klass)
    (7, 3)
    """
    for name, x in (("m", m), ("k", k)):
        if isinstance(x, bool) or not isinstance(x, (int, np.integer)):
            raise ValueError(f"generic: {name} must be an integer, got {x!r}")
    m, k = int(m), int(k)
    if m < 1:
        raise ValueError(f"generic: order m={m} must be >= 1")
    if k < 0 or k > m // 2:
        raise ValueError(f"class k={k} exceeds floor(m/2)={m // 2} for order m={m}; "
                         f"choose 0 <= k <= {m // 2}" if k > 0 else
                         f"class k={k} must be >= 0")
    rng = np.random.default_rng(seed)
    for _ in range(100):
        d = _random_d(rng, k) if k > 0 else [[1], _Z, _Z, _Z]
        v0 = Poly([1])
        n = m - 2 * k
        while v0.degree + 2 <= n:                         # (t - a)^2 + b^2, b != 0
            a, b = (int(x) for x in rng.integers(-3, 4, size=2))
            v0 = v0 * Poly([a * a + b * b + 1, -2 * a, 1])
        if v0.degree < n:                                 # a real root outside [-1, 1]
            r = int(rng.integers(2, 5)) * (1 if rng.random() < 0.5 else -1)
            v0 = v0 * Poly([-r, 1])
        v = [[int(x) for x in rng.integers(-5, 6, size=m + 1)] for _ in range(3)]
        M = Motion(d=d, v0=v0.coeffs, v=v)
        if M.order == m and M.klass == k:
            return M
    raise RuntimeError(f"generic: no motion of order {m}, class {k} found")  # pragma: no cover


def screw(pitch, turns=None, angle_range=None, axis=((0, 0, 0), (0, 0, 1)), tol=1e-9):
    """The screw (helical) motion of ``pitch`` as a class-1 rational spline motion (MATH.md §7).

    The rotation is exact (``t = tan(theta/2)``); the axial shift is approximated
    with the certified bound ``.max_axial_error < tol`` (an absolute length).
    ``pitch > 0`` right-handed, ``< 0`` left-handed; ``turns`` from angle 0 or
    ``angle_range`` in radians; ``axis = (point, direction)``.  See
    :func:`RationalMotion.screw.screw` (delegated there) for the construction.

    >>> S = screw(2, turns=1, tol=1e-6)
    >>> S.klass, float(S.t_range[1]) == 2 * math.pi, S.max_axial_error < 1e-6
    (1, True, True)
    """
    from .screw import screw as _screw
    return _screw(pitch, turns=turns, angle_range=angle_range, axis=axis, tol=tol)


def _checked(M, m, k, name):
    if (M.order, M.klass) != (m, k):
        raise ValueError(f"{name}: these parameters give order {M.order}, class {M.klass} "
                         f"instead of order {m}, class {k} (a degenerate choice); change "
                         "the coefficients")
    return M


FAMILIES = {
    "quadratic_translation": quadratic_translation,
    "cubic_translation": cubic_translation,
    "quartic_translation": quartic_translation,
    "darboux": darboux,
    "cubic_darboux": cubic_darboux,
    "roeschel_quartic": roeschel_quartic,
    "twin_crank": twin_crank,
    "spherical": spherical,
    "planar": planar,
    "schoenflies": schoenflies,
    "generic": generic,
}
