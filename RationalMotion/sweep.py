"""Bewegflächen (motion surfaces, seed 000 §5): exact NURBS of ``x(t, v) = B(t) p(v)``.

Folgerung 8 of seed 000: a rational surface whose t-lines are congruent copies
of one profile ``p(v)`` (not a straight line) is ``B_k^(m)(t) p(v)``, of
bidegree ``(m, n)`` for a profile of degree ``n``.

The construction is exact (MATH.md §2): write ``B(t)`` on the parameter
interval in the Bernstein basis of degree ``m``, ``B(t) = sum_i B_i b_i^m(s)``,
take the profile's homogeneous control points ``p_j = (w_j, w_j x_j, ...)``
and form ``P_ij = B_i p_j``.  The surface is the tensor product of degree
``m`` (Bézier, u = t) with the profile's degree and knots in ``v``.  Its
``(m+1) x n_poles`` poles per t-span are the dimension of that space.

Weights ``(B_i)_00 w_j`` must be positive for CAD kernels: the t-range is
bisected until every Bernstein coefficient of ``v0* xi`` is positive
(:func:`~RationalMotion.nurbs.positive_pieces`); spans meet at knots of
multiplicity ``m``.  A real root of ``v0*`` in the range means the profile
passes through infinity there; that is a ValueError naming the root.

>>> import RationalMotion as rm
>>> M = rm.motions.darboux()
>>> circle = rm.curve_from_homogeneous([[1, 0, 1], [1, 0, -1], [0, 2], [0]], (-1, 1))
>>> S = rm.sweep(M, circle, t_range=(0, 1))
>>> S.degree_u, S.degree_v
(2, 2)
"""
from __future__ import annotations

import warnings
import numpy as np

from .algebra.polynomial import is_exact_number, to_fraction
from .nurbs import (NurbsCurve, NurbsSurface, bernstein_float, check_range, positive_pieces,
                    power_to_bernstein, _sign_on, _join_knots)

__all__ = ["sweep", "matrix_bezier_pieces", "StraightProfileWarning"]


class StraightProfileWarning(UserWarning):
    """The profile is a straight line segment (excluded by Folgerung 8)."""


def _bernstein_matrices(polys, a, b, degree):
    """Bernstein coefficient matrices ``B_i`` on [a, b]: 4x4 nested lists (exact data) or
    a (degree + 1, 4, 4) float array (float data: all 16 entries in one blossom product,
    entries whose error bound fails converted exactly, see
    :func:`~RationalMotion.nurbs.bernstein_float`)."""
    flat = [polys[r][c] for r in range(4) for c in range(4)]
    if not (is_exact_number(a) and is_exact_number(b) and all(p.is_exact for p in flat)):
        Bm, ok = bernstein_float([p.coeffs for p in flat], a, b, degree)
        for i in np.flatnonzero(~ok):
            Bm[:, i] = power_to_bernstein(flat[i].exact(), to_fraction(a), to_fraction(b),
                                          degree)
        return Bm.reshape(degree + 1, 4, 4)
    cols = [[power_to_bernstein(polys[r][c], a, b, degree) for c in range(4)]
            for r in range(4)]
    return [[[cols[r][c][i] for c in range(4)] for r in range(4)] for i in range(degree + 1)]


def matrix_bezier_pieces(motion, t_range=None, full=False):
    """``B(t)`` as Bézier pieces with positive ``(B_i)_00``.

    Returns ``(breaks, pieces)``: ``pieces[p]`` is the list of ``m + 1``
    Bernstein coefficient matrices on ``[breaks[p], breaks[p+1]]`` (exact for
    exact motions and ranges).  ``full=True``: u in [-1, 3] as in
    :func:`~RationalMotion.nurbs.curve_from_homogeneous` (``t = u`` for
    ``u <= 1``, ``t = 1/(2 - u)`` for ``u >= 1``).
    """
    if t_range is not None and not full:
        t_range = check_range(t_range)
    key = (None if t_range is None else tuple(t_range), bool(full))
    cache = motion.__dict__.setdefault("_bezier_cache", {})
    if key not in cache:
        if len(cache) > 32:
            cache.clear()
        cache[key] = _matrix_bezier_pieces(motion, t_range, full)
    breaks, pieces = cache[key]
    return list(breaks), [p.copy() if isinstance(p, np.ndarray) else list(p) for p in pieces]


def _matrix_bezier_pieces(motion, t_range, full):
    m = motion.order
    B = motion.matrix_polynomials()
    if m == 0:
        raise ValueError("the motion is constant (order 0); a sweep needs order >= 1")
    if full:
        if t_range is not None:
            raise ValueError("give either t_range or full=True, not both")
        if motion.v0.degree != m - 2 * motion.klass:
            raise ValueError("full=True: the trajectories pass through a point at infinity "
                             f"at t = inf (deg v0* = {motion.v0.degree} < m - 2k = "
                             f"{m - 2 * motion.klass}); give a finite t_range instead")
        # s = 1/t = 2 - u, composed exactly: in floats the shift of a degree-m polynomial
        # to u in [1, 3] cancels digits (9e-8 at m = 14); the pieces then convert exactly
        rev = [[p.exact().reversed(m).compose_affine(2, -1) for p in row] for row in B]
        parts = [(B, (-1, 1)), (rev, (1, 3))]
    else:
        if t_range is None:
            raise ValueError("give t_range=(t0, t1) or full=True")
        parts = [(B, check_range(t_range))]
    breaks, pieces = [], []
    for polys, (t0, t1) in parts:
        what = "Bewegfläche" if not full else "Bewegfläche (whole motion)"
        try:
            sign = _sign_on(polys[0][0], t0, t1, what)
        except ValueError as e:
            if full:
                raise ValueError(str(e).replace("the weight x0(t)", "v0*(t) xi(t)") +
                                 " (full=True needs v0* without real roots)") from None
            raise ValueError(str(e).replace("the weight x0(t)", "v0*(t) xi(t)")) from None
        if sign < 0:
            polys = [[-p for p in row] for row in polys]
        br = positive_pieces(polys[0][0], t0, t1, m)
        for a, b in zip(br[:-1], br[1:]):
            pieces.append(_bernstein_matrices(polys, a, b, m))
        breaks += br if not breaks else br[1:]
    return breaks, pieces


def _u_data(motion, t_range, full, spline):
    """``(degree, knots_u, mats)``: the u-direction of the tensor product.

    ``mats`` are the 4x4 control matrices of ``B(t)`` as a B-spline in t with
    positive ``(B_i)_00``.  A spline motion supplies them itself through
    ``bspline_matrices(t_range, full)`` (interior knots of multiplicity
    ``m - r``); a Motion gives Bézier pieces joined at knots of multiplicity m.
    """
    if spline:
        return motion.bspline_matrices(t_range, full)
    breaks, pieces = matrix_bezier_pieces(motion, t_range, full)
    m = motion.order
    if all(isinstance(pc, np.ndarray) for pc in pieces):
        mats = np.concatenate([pieces[0]] + [pc[1:] for pc in pieces[1:]])
        return m, _join_knots(breaks, m), mats
    mats = list(pieces[0])          # Bernstein matrices of all pieces, joints shared
    for pc in pieces[1:]:
        mats += list(pc[1:])
    return m, _join_knots(breaks, m), mats


def _is_straight(curves):
    """Do all control points of all curves lie on one line (the whole profile straight)?"""
    poles = np.concatenate([c.poles for c in curves])
    P = poles - poles[0]
    if len(P) < 2:
        return True
    s = np.linalg.svd(P, compute_uv=False)
    scale = max(np.abs(poles).max(), 1e-300)
    return s.size < 2 or s[1] <= 1e-12 * max(s[0], scale)


def sweep(motion, profile, t_range=None, full=False):
    """The exact Bewegfläche ``x(t, v) = B(t) p(v)`` of ``profile`` under ``motion``.

    Parameters
    ----------
    motion : Motion
    profile : NurbsCurve or list of NurbsCurve
        One surface per curve (a multi-edge profile gives a list).
    t_range : (t0, t1)
        ``u == t`` on this range (knots run from t0 to t1).
    full : bool
        The whole motion, t in R + {inf}: ``u in [-1, 3]``, ``t = u`` for
        ``u <= 1`` and ``t = 1/(2 - u)`` for ``u >= 1`` (``u = 2`` is ``t = inf``,
        ``u = 3`` meets ``u = -1``): a closed surface.

    Returns ``NurbsSurface`` (or a list), of bidegree ``(m, profile degree)``,
    with ``surface.evaluate(t, v) == motion.apply(profile.evaluate(v), t)``.
    A straight-line profile (all its curves on one line) is swept too, with a
    :class:`StraightProfileWarning` (Folgerung 8 excludes it: the surface is a
    ruled surface whose t-lines need not be the only congruent family); a
    polygon of several straight edges is not a straight profile.
    """
    from .motion import Motion
    spline = hasattr(motion, "bspline_matrices")
    if not isinstance(motion, Motion) and not spline:
        raise ValueError(f"sweep: motion must be a RationalMotion.Motion or a spline "
                         f"motion, got {type(motion).__name__}")
    if isinstance(profile, NurbsCurve):
        curves, single = [profile], True
    else:
        try:
            curves = list(profile)
        except TypeError:
            raise ValueError("sweep: profile must be a NurbsCurve or a list of them") from None
        single = False
        if not curves:
            raise ValueError("sweep: the profile is empty; give at least one curve")
        for c in curves:
            if not isinstance(c, NurbsCurve):
                raise ValueError(f"sweep: profile entries must be NurbsCurve, got "
                                 f"{type(c).__name__}")
    m, knots_u, mats = _u_data(motion, t_range, full, spline)
    if isinstance(mats, np.ndarray) and mats.dtype != object:
        exact_B, Bf = False, np.asarray(mats, dtype=float)                    # float path
    else:
        exact_B = all(is_exact_number(x) for Bi in mats for row in Bi for x in row)
        Bf = np.array([[[float(x) for x in row] for row in Bi] for Bi in mats])   # (nu, 4, 4)
    out = []
    if _is_straight(curves):
        warnings.warn("the profile is a straight line segment: Folgerung 8 (seed 000) "
                      "excludes lines (their t-lines are not the only congruent family); "
                      "the surface is swept all the same", StraightProfileWarning,
                      stacklevel=2)
    for curve in curves:
        exact_h = None
        if exact_B and curve.exact_homogeneous is not None and \
                all(is_exact_number(x) for h in curve.exact_homogeneous for x in h):
            ph = curve.exact_homogeneous
            exact_h = [[tuple(sum(Bi[r][c] * pj[c] for c in range(4)) for r in range(4))
                        for pj in ph] for Bi in mats]
            H = np.array([[[float(x) for x in h] for h in row] for row in exact_h])
        else:
            H = np.einsum("irc,jc->ijr", Bf, curve.homogeneous_poles)   # (nu, nv, 4)
        W = H[..., 0]
        P = H[..., 1:] / W[..., None]
        out.append(NurbsSurface(m, curve.degree, knots_u, curve.knots, P, W,
                                exact_homogeneous=exact_h))
    return out[0] if single else out
