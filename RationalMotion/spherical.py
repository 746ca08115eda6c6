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

from .algebra.exact import GaussianRational, gcd_qi, qi_conj, qi_divmod, qi_monic, qi_mul, \
    qi_poly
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


def motion_from_spherical_curve(x):
    """A spherical motion of order ``2k`` whose trajectory of (0, 0, 1) is ``x`` (Folgerung 9).

    ``x = (x0, x1, x2, x3)``: exact (int/Fraction) polynomials with
    ``x0^2 = x1^2 + x2^2 + x3^2`` (a rational curve of degree ``2k`` on the unit
    sphere).  With ``U e3 = (2(d1 d3 + d0 d2), 2(d2 d3 - d0 d1), d0^2 - d1^2 - d2^2 + d3^2)``
    one has ``x1 + i x2 = 2 (d1 + i d2)(d3 - i d0)``, ``x0 + x3 = 2 |d3 - i d0|^2``;
    ``a = d3 - i d0`` is the part of ``x0 + x3`` over Q(i) shared with ``x1 + i x2``
    (Dietz-Hoschek-Jüttler), found by gcds over Q(i) (no factorization; see
    ``_conjugate_split``), and ``b = d1 + i d2 = (x1 + i x2) / (2a)`` up to a constant.

    >>> import RationalMotion as rm
    >>> S = rm.motions.spherical(k=2, seed=1)
    >>> M = motion_from_spherical_curve(S.trajectory_polynomials((0, 0, 1)))
    >>> M.order
    4
    """
    from .algebra.polynomial import as_poly
    from .motion import Motion
    xs = [as_poly(c, f"x{i}") for i, c in enumerate(x)]
    if len(xs) != 4:
        raise ValueError(f"give 4 homogeneous polynomials (x0, x1, x2, x3), got {len(xs)}")
    if not all(p.is_exact for p in xs):
        raise ValueError("motion_from_spherical_curve needs exact (int/Fraction) coefficients")
    if not (xs[0] * xs[0] - xs[1] * xs[1] - xs[2] * xs[2] - xs[3] * xs[3]).is_zero:
        raise ValueError("the curve is not on the unit sphere: x0^2 != x1^2 + x2^2 + x3^2")
    w = qi_poly([GaussianRational(r, i) for r, i in _zip_pad(xs[1].coeffs, xs[2].coeffs)])
    s = qi_poly((xs[0] + xs[3]).coeffs)
    if not s:
        # x3 = -x0: the curve is the constant point (0, 0, -1); d = i
        raise ValueError("the curve is the single point (0, 0, -1), not a curve")
    a = _conjugate_split(s, w)
    aa = qi_mul(a, qi_conj(a))
    lam = 2 * aa[-1] / s[-1]                     # real: a conj(a) and s are real
    b, r = qi_divmod(qi_mul(w, [lam]), qi_mul(a, [GaussianRational(2)]))
    if r:
        raise ValueError("could not split x1 + i x2 (the curve is not a trajectory of a "
                         "spherical rational motion of this form)")
    a_re, a_im = _parts(a)
    b_re, b_im = _parts(b)
    d = [[-c for c in a_im], b_re, b_im, a_re]
    return Motion(d=d, v0=[1], v=[[0], [0], [0]])


def _zip_pad(p, q):
    n = max(len(p), len(q))
    return [(p[i] if i < len(p) else 0, q[i] if i < len(q) else 0) for i in range(n)]


def _parts(p):
    p = p or [GaussianRational()]
    return [_norm(c.re) for c in p], [_norm(c.im) for c in p]


def _norm(f):
    return int(f) if f.denominator == 1 else f


def _conjugate_split(s, w):
    """A polynomial ``a`` over Q(i) with ``a | w`` and ``a conj(a) = c s`` (c in Q).

    ``s`` is real and ``s = 2 a0 conj(a0)``, ``w = 2 a0 b0`` for some unknown
    ``a0, b0`` (seed 000, Folgerung 9).  With ``G = gcd(s, w)`` (over Q(i)),
    ``E = G conj(G) / s`` is real and ``a = G / K`` for any ``K | G`` with
    ``K conj(K) = E``: the same problem of lower degree (per irreducible factor
    f of s, ``mult_f(G) + mult_conj(f)(G) >= mult_f(s)``).  Only when ``s | w``
    does the degree not drop; then ``a`` is a "Gaussian square root" of ``s``,
    found from the numerical roots of ``s`` (one of each conjugate pair) and
    verified exactly.
    """
    s = qi_monic(s)
    G = gcd_qi(s, w)
    if len(G) == len(s):
        return _gaussian_square_root(s)
    E, r = qi_divmod(qi_mul(G, qi_conj(G)), s)
    if r:
        raise ArithmeticError("Folgerung 9: G conj(G) is not divisible by s")
    if len(E) == 1:
        return G
    K = _conjugate_split(E, G)
    a, r = qi_divmod(G, K)
    return a


def _gaussian_square_root(s):
    """``a`` over Q(i) with ``a conj(a) = s`` for the real monic ``s`` (exact check).

    The roots of ``a`` are one of each conjugate pair of roots of ``s`` (real
    roots, of even multiplicity, half of them); the candidates are tried until
    ``L a`` (L the lead of the primitive integer form of s, Gauss's lemma over
    Z[i]) rounds to Gaussian integers that pass the exact test.
    """
    import itertools
    from .algebra.exact import complex_roots, to_integer
    real = [c.re for c in s]
    if any(c.im for c in s):
        raise ArithmeticError("s must be real")
    if len(s) == 1:
        return [GaussianRational(1)]
    L = to_integer(real)[-1]
    zs = complex_roots([_norm(c) for c in real])
    reals = sorted(z.real for z in zs if z.imag == 0)
    upper = [z for z in zs if z.imag > 0]
    if len(reals) % 2:
        raise ValueError("the curve is not a trajectory of a spherical rational motion: "
                         "x0 + x3 has a real root of odd multiplicity")
    half = reals[::2]
    target = s
    for signs in itertools.product((1, -1), repeat=len(upper)):
        roots = half + [z if sg > 0 else z.conjugate() for z, sg in zip(upper, signs)]
        c = np.poly(np.asarray(roots, dtype=complex))[::-1] * L      # lowest first
        cand = qi_monic([GaussianRational(round(z.real), round(z.imag)) for z in c])
        if len(cand) == len(roots) + 1 and qi_mul(cand, qi_conj(cand)) == target:
            return cand
    raise ValueError("Folgerung 9: could not split x0 + x3 = a conj(a) over Q(i) "
                     "(the curve is not a trajectory of a spherical rational motion with "
                     "rational coefficients, or its coefficients are too large for the "
                     "numerical root step)")
