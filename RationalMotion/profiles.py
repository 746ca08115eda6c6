"""Exact rational profile curves for sweeps from the console (no FreeCAD needed).

Lines, circular arcs, circles and ellipses as exact rational B-splines, and a
general B-spline constructor.  From FreeCAD sketches use
``RationalMotion.app.part.profile_from_shape`` instead.

>>> c = circle(radius=2)
>>> bool(abs(np.linalg.norm(c.evaluate(0.4)) - 2) < 1e-15)
True
"""
from __future__ import annotations

import math

import numpy as np

from .nurbs import NurbsCurve, curve_from_homogeneous

__all__ = ["line", "arc", "circle", "ellipse", "bspline"]


def _frame(center, xdir, normal):
    """The profile's frame ``(c, x, y)``: ``x`` is ``xdir`` projected into the plane.

    ``xdir=None`` (the default of every constructor) takes the world x-axis
    projected into the plane of ``normal``, or the world y-axis where the normal
    is (almost) the x-axis: any direction perpendicular to the normal will do.

    >>> c, x, y = _frame((0, 0, 0), None, (1, 0, 0))
    >>> [float(v) for v in x], [float(v) for v in y]
    ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0])
    """
    c = np.asarray(center, dtype=float)
    n = np.asarray(normal, dtype=float)
    given = xdir is not None
    x = np.asarray(xdir if given else (1, 0, 0), dtype=float)
    if c.shape != (3,) or n.shape != (3,) or x.shape != (3,):
        raise ValueError("center, xdir and normal must be 3-vectors")
    if not (np.all(np.isfinite(c)) and np.all(np.isfinite(n)) and np.all(np.isfinite(x))):
        raise ValueError("center, xdir and normal must be finite")
    nn = np.linalg.norm(n)
    if nn == 0:
        raise ValueError("normal must be non-zero")
    n = n / nn
    xn = np.linalg.norm(x)
    if xn == 0:
        raise ValueError("xdir must be non-zero (or None for any direction perpendicular "
                         "to the normal)")
    x = x / xn
    p = x - (x @ n) * n
    if not given and np.linalg.norm(p) < 1e-6:
        x = np.array([0.0, 1.0, 0.0])     # the normal is (almost) the x-axis
        p = x - (x @ n) * n
    if np.linalg.norm(p) < 1e-12:
        raise ValueError("xdir must not be parallel to the normal: give an xdir "
                         "perpendicular to it, or leave xdir out (None)")
    x = p / np.linalg.norm(p)
    x = x - (x @ n) * n                   # once more: perpendicular to rounding
    x = x / np.linalg.norm(x)
    return c, x, np.cross(n, x)


def line(p0, p1):
    """The segment p0 -> p1 (degree 1, parameter in [0, 1])."""
    P = np.array([p0, p1], dtype=float)
    if P.shape != (2, 3) or not np.all(np.isfinite(P)):
        raise ValueError("line: give two finite 3D points")
    if np.allclose(P[0], P[1]):
        raise ValueError("line: the two points coincide (degenerate segment)")
    return NurbsCurve(1, [0, 0, 1, 1], P)


def circle(center=(0, 0, 0), radius=1.0, normal=(0, 0, 1), xdir=None):
    """The full circle, exact: ``((1 - s^2), 2 s) / (1 + s^2)`` over s in R + {inf}.

    Degree 2, 9 poles, parameter u in [-1, 3] (u = 0 at angle 0, u = 2 at angle pi).
    Angle 0 is ``xdir`` (projected into the plane); ``xdir=None`` takes any direction
    perpendicular to ``normal`` (the world x-axis projected, or the y-axis).

    >>> c = circle(center=(0, 0.3, 0), radius=0.5, normal=(1, 0, 0))
    >>> [round(float(v), 12) for v in c.evaluate(0.0)]
    [0.0, 0.8, 0.0]
    """
    if not radius > 0:
        raise ValueError(f"circle: radius must be > 0, got {radius!r}")
    unit = curve_from_homogeneous([[1, 0, 1], [1, 0, -1], [0, 2], [0]], full=True)
    return _placed(unit, center, radius, radius, normal, xdir)


def ellipse(center=(0, 0, 0), a=2.0, b=1.0, normal=(0, 0, 1), xdir=None):
    """The full ellipse with semi-axes ``a`` (along xdir) and ``b``, exact (as :func:`circle`)."""
    if not (a > 0 and b > 0):
        raise ValueError(f"ellipse: semi-axes must be > 0, got a={a!r}, b={b!r}")
    unit = curve_from_homogeneous([[1, 0, 1], [1, 0, -1], [0, 2], [0]], full=True)
    return _placed(unit, center, a, b, normal, xdir)


def arc(center=(0, 0, 0), radius=1.0, start=0.0, end=math.pi / 2, normal=(0, 0, 1),
        xdir=None):
    """The circular arc from angle ``start`` to ``end`` (radians, end > start, < 2 pi).

    Exact rational quadratic pieces, one per quarter turn or less.  The knots sit at
    the angles of the piece ends; inside a piece the parameter is not the angle
    (no rational parametrization of the circle is proportional to the angle).
    """
    if not (radius > 0 and math.isfinite(start) and math.isfinite(end)):
        raise ValueError("arc: radius must be > 0 and the angles finite")
    if not 0 < end - start <= 2 * math.pi:
        raise ValueError(f"arc: need 0 < end - start <= 2 pi, got {end - start}")
    c, x, y = _frame(center, xdir, normal)
    n = max(1, math.ceil((end - start) / (math.pi / 2) - 1e-12))
    h = (end - start) / (2 * n)
    poles, weights, knots = [], [], [start] * 3
    for i in range(n):
        a0 = start + 2 * h * i
        pts = [c + radius * (math.cos(a0) * x + math.sin(a0) * y),
               c + radius / math.cos(h) * (math.cos(a0 + h) * x + math.sin(a0 + h) * y)]
        if i == 0:
            poles.append(pts[0])
            weights.append(1.0)
        poles.append(pts[1])
        weights.append(math.cos(h))
        a1 = a0 + 2 * h
        poles.append(c + radius * (math.cos(a1) * x + math.sin(a1) * y))
        weights.append(1.0)
        knots += [a1] * (2 if i < n - 1 else 3)
    return NurbsCurve(2, knots, np.array(poles), np.array(weights))


def bspline(degree, knots, poles, weights=None):
    """A general (clamped) rational B-spline profile; see :class:`NurbsCurve`."""
    return NurbsCurve(degree, knots, poles, weights)


def _placed(unit, center, a, b, normal, xdir):
    c, x, y = _frame(center, xdir, normal)
    P = c + np.outer(unit.poles[:, 0] * a, x) + np.outer(unit.poles[:, 1] * b, y)
    return NurbsCurve(unit.degree, unit.knots, P, unit.weights)
