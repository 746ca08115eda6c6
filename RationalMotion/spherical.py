"""Spherical rational motions: axodes and Pythagorean trajectories (seed 000 §6).

A spherical motion has ``v0* = 1/2``, ``v = 0`` (fixed point at the origin) or,
more generally, a fixed point ``c``; its order is ``2k``.  The angular velocity
is ``Vec(d' ~d) / xi`` in the fixed frame and ``Vec(~d d') / xi`` in the moving
frame; both polynomial vectors have degree ``<= 2k - 2``.  The fixed and the
moving axodes are the rational cones ``c + lambda Vec(d' ~d)`` and
``c + lambda Vec(~d d')``, of bidegree ``(1, 2k - 2)``; at each ``t`` the moving
axode's ruling, turned by ``U/xi``, is the fixed axode's ruling (they roll).

>>> import RationalMotion as rm
>>> fixed, moving = axodes(rm.motions.spherical(k=2, seed=3), t_range=(-1, 1))
>>> fixed.degree_u, fixed.degree_v
(1, 2)
"""
from __future__ import annotations

import numpy as np

from .algebra.polynomial import Poly
from .algebra.quaternion import qconj, qmul
from .nurbs import NurbsSurface, check_range, power_to_bernstein, _join_knots

__all__ = ["angular_velocity_polynomials", "axodes"]


def angular_velocity_polynomials(motion):
    """``(Vec(d' ~d), Vec(~d d'))``: fixed- and moving-frame axis polynomials (3 Poly each).

    Divided by ``xi`` they are the angular velocities (seed 000 §6).  Note
    ``Vec(d' ~d)`` is ``1/2`` of the usual ``2 d' ~d`` formula; only directions
    matter for the axodes.
    """
    d = motion.d
    dp = tuple(p.deriv() for p in d)
    wf = qmul(dp, qconj(d))
    wm = qmul(qconj(d), dp)
    return tuple(wf[1:]), tuple(wm[1:])


def _cone(centre, w, t_range, length):
    """The cone ``centre + lambda w(t)``, lambda in [0, length], as a NURBS surface.

    u = lambda (degree 1), v = t (degree ``deg w``): bidegree (1, 2k-2).
    """
    deg = max(p.degree for p in w)
    t0, t1 = check_range(t_range)
    bern = [power_to_bernstein(p, t0, t1, deg) for p in w]
    W = np.array([[float(c) for c in b] for b in bern]).T        # (deg+1, 3)
    c = np.asarray(centre, dtype=float)
    scale = length / max(np.linalg.norm(W, axis=1).max(), 1e-300)
    poles = np.array([[c + 0 * Wi for Wi in W], [c + scale * Wi for Wi in W]])
    return NurbsSurface(1, deg, [0, 0, length, length], _join_knots([t0, t1], deg), poles)


def axodes(motion, t_range, length=1.0):
    """Fixed and moving axodes of a spherical motion as exact NURBS cones.

    Returns ``(fixed, moving)``: bidegree ``(1, 2k - 2)`` surfaces
    ``c + lambda w(t)`` with ``u = lambda`` (scaled so that the longest ruling
    on the range has the given ``length``) and ``v = t``.  The moving axode is
    given in the moving frame; ``motion.apply(moving.evaluate(...), t)`` at the
    same t lies on the fixed one.  Raises ValueError for non-spherical
    motions and for class k = 1 (a fixed rotation axis: the axodes are one line).
    """
    centre = motion.fixed_point()
    if centre is None:
        raise ValueError("axodes: the motion is not spherical (it has no fixed point); "
                         "axodes as cones exist for spherical motions only")
    if motion.klass < 2:
        raise ValueError("axodes: a spherical motion of class 1 is a rotation about a fixed "
                         "axis; both axodes are that line (no cone). Use class k >= 2")
    wf, wm = angular_velocity_polynomials(motion)
    return _cone(centre, wf, t_range, length), _cone(centre, wm, t_range, length)
