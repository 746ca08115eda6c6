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


def _sympy_poly(p, t, domain="QQ_I"):
    import sympy
    from .algebra.polynomial import to_fraction
    fr = [to_fraction(c) for c in reversed(p.coeffs)]
    return sympy.Poly([sympy.Rational(f.numerator, f.denominator) for f in fr], t,
                      domain=domain)


def motion_from_spherical_curve(x):
    """A spherical motion of order ``2k`` whose trajectory of (0, 0, 1) is ``x`` (Folgerung 9).

    ``x = (x0, x1, x2, x3)``: exact (int/Fraction) polynomials with
    ``x0^2 = x1^2 + x2^2 + x3^2`` (a rational curve of degree ``2k`` on the unit
    sphere).  With ``U e3 = (2(d1 d3 + d0 d2), 2(d2 d3 - d0 d1), d0^2 - d1^2 - d2^2 + d3^2)``
    one has ``x1 + i x2 = 2 (d1 + i d2)(d3 - i d0)``, ``x0 + x3 = 2 |d3 - i d0|^2``;
    ``a = d3 - i d0`` is assembled from the factors over Q(i) shared by
    ``x1 + i x2`` and ``x0 + x3`` (Dietz-Hoschek-Jüttler), ``b = d1 + i d2 = x1 + i x2 / (2a)``
    up to a constant.

    >>> import RationalMotion as rm
    >>> S = rm.motions.spherical(k=2, seed=1)
    >>> M = motion_from_spherical_curve(S.trajectory_polynomials((0, 0, 1)))
    >>> M.order
    4
    """
    import sympy
    from .algebra.polynomial import as_poly
    from .motion import Motion
    xs = [as_poly(c, f"x{i}") for i, c in enumerate(x)]
    if len(xs) != 4:
        raise ValueError(f"give 4 homogeneous polynomials (x0, x1, x2, x3), got {len(xs)}")
    if not all(p.is_exact for p in xs):
        raise ValueError("motion_from_spherical_curve needs exact (int/Fraction) coefficients")
    if not (xs[0] * xs[0] - xs[1] * xs[1] - xs[2] * xs[2] - xs[3] * xs[3]).is_zero:
        raise ValueError("the curve is not on the unit sphere: x0^2 != x1^2 + x2^2 + x3^2")
    t = sympy.Symbol("t")
    I = sympy.I
    w = _sympy_poly(xs[1], t) + I * _sympy_poly(xs[2], t)
    s = _sympy_poly(xs[0] + xs[3], t)
    if s.is_zero:
        # x3 = -x0: the curve is the constant point (0, 0, -1); d = i
        raise ValueError("the curve is the single point (0, 0, -1), not a curve")
    def conj(p):
        return sympy.Poly([sympy.conjugate(c) for c in p.all_coeffs()], t, domain="QQ_I")

    a = sympy.Poly(1, t, domain="QQ_I")
    _, factors = sympy.factor_list(s)
    done = set()
    for f, e in factors:
        fc = conj(f).monic()
        f = f.monic()
        key = frozenset([tuple(f.all_coeffs()), tuple(fc.all_coeffs())])
        if key in done:
            continue
        done.add(key)
        if f == fc:                       # self-conjugate: half of the multiplicity
            a *= f ** (e // 2)
            continue
        ef = e                            # s = a conj(a): f and conj(f) appear e times each
        mw = 0
        q = w
        while True:
            qq, r = q.div(f)
            if not r.is_zero or q.is_zero:
                break
            mw += 1
            q = qq
        alpha = min(ef, mw)
        a *= f ** alpha * fc ** (ef - alpha)
    aa = a * conj(a)
    lam = sympy.nsimplify(2 * aa.LC() / s.LC())
    b, r = (w * lam).div(a * 2)
    if not r.is_zero:
        raise ValueError("could not split x1 + i x2 (the curve is not a trajectory of a "
                         "spherical rational motion of this form)")

    def parts(p):
        coeffs = list(reversed(p.all_coeffs())) or [0]
        re = [sympy.re(c) for c in coeffs]
        im = [sympy.im(c) for c in coeffs]
        return ([_frac(c) for c in re], [_frac(c) for c in im])

    a_re, a_im = parts(a)
    b_re, b_im = parts(b)
    d = [[-c for c in a_im], b_re, b_im, a_re]
    return Motion(d=d, v0=[1], v=[[0], [0], [0]])


def _frac(c):
    from fractions import Fraction
    c = __import__("sympy").Rational(c)
    return Fraction(int(c.p), int(c.q))
