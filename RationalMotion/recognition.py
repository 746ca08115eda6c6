"""Recognising a Bewegfläche: the converse of Folgerung 8 (seed 000 §5).

Folgerung 8 says that a rational surface whose t-lines are congruent copies of
one profile ``p(v)`` (not a straight line) is ``x(t, v) = B_k^(m)(t) p(v)``
(eq. 22).  :func:`recognize` goes the other way: given a rational B-spline
surface it decides whether its u-lines (or v-lines) are congruent copies of one
curve, and if so recovers the motion ``B(t)`` (an :class:`~RationalMotion.Motion`
with its order and class) and the profile (an exact :class:`NurbsCurve`).

The route, for the motion parameter along u (v is the same with the surface
transposed):

1. The profile is the iso-curve ``u = u0`` at the start of the domain.  In a
   clamped B-spline it is the first row of control points, ``P_0j = B(u0) p_j``
   (MATH.md §2), so it is exact, not fitted.
2. Congruence.  At sample parameters ``u_a`` the iso-curve must be a rigid image
   ``R_a p(v) + c_a`` of the profile with the *same* parameter v (``P_ij = B_i
   p_j`` moves every profile point by the same ``B(t)``).  ``R_a, c_a`` are the
   best rigid fit (Kabsch, ``det R_a = +1``, so mirror images do not count) and
   the largest residual, relative to the surface's size, is the measured
   deviation.  A planar profile determines ``R_a`` as well (the normal follows
   from rigidity), a straight one does not: Folgerung 8 excludes lines.
3. The rational motion through these poses.  Under eq. 22 the rotation is
   ``U/xi`` and the translation ``v/(v0* xi)``, so, as in MATH.md §6, the
   rotation part ``d(t)`` of the smallest degree k with ``d(u_a)`` parallel to
   the quaternion of ``R_a`` is a null vector of a linear system, and then
   ``v`` and ``v0*`` of the smallest order m solve ``v(u_a) = c_a v0*(u_a)
   xi(u_a)``, again linearly.  The smallest (k, m) whose motion reproduces the
   surface within ``tol`` are the class and the order (normal form, eq. 16:
   a smaller degree would be a common factor).  This works across knots (the
   motion is one polynomial ``B`` in t on every span) and after a Möbius
   reparametrization ``u -> (a u + b)/(c u + d)``: the homogeneous
   ``(c u + d)^m B((a u + b)/(c u + d))`` is again a rational motion of the same
   order and class.

The recovered coefficients are floats (the surface's control points are), found
by linear algebra on samples; ``.deviation`` says how well the result
reproduces the surface.

>>> import RationalMotion as rm
>>> S = rm.sweep(rm.motions.darboux(), rm.profiles.circle(radius=1), t_range=(0, 1))
>>> r = rm.recognize(S)
>>> r.direction, r.motion.order, r.motion.klass
('u', 2, 1)
>>> bool(r.deviation < 1e-9)
True
"""
from __future__ import annotations

import math

import numpy as np

from .algebra.polynomial import Poly
from .nurbs import NurbsCurve, NurbsSurface

__all__ = ["recognize", "Recognition", "congruence_deviation"]


class Recognition:
    """The result of :func:`recognize`.

    ``motion`` (rm.Motion), ``profile`` (rm.NurbsCurve), ``direction`` ("u" or
    "v": the surface parameter that is the motion parameter t), ``deviation``
    (largest distance between the surface and ``motion.apply(profile(v), t)``
    at check points, relative to the surface's size), ``order``, ``klass``.

    ``pieces`` is ``[(None, self)]`` for a surface that is one motion in its
    parameter.  A surface made of spans that are not one polynomial motion in
    u - different parametrizations of the same motion (a whole-motion sweep:
    ``t = u``, then ``t = 1/(2 - u)``), or a rational spline motion
    (Jüttler-Wagner; interior knots of multiplicity ``m - r``, split here into
    Bézier spans by knot insertion) - gives ``[((u0, u1), Recognition), ...]``,
    one per maximal group of spans that is one motion; ``motion``, ``profile``,
    ``order`` and ``klass`` are then those of the first piece, which they
    reproduce on its range, and ``deviation`` is the largest of all pieces.
    """

    def __init__(self, motion, profile, direction, deviation, congruence, pieces=None):
        self.motion = motion
        self.profile = profile
        self.direction = direction
        self.deviation = deviation
        self.congruence = congruence
        self.order = motion.order
        self.klass = motion.klass
        self.pieces = pieces if pieces is not None else [(None, self)]

    def evaluate(self, t, s):
        """The reproduced surface point: ``motion.apply(profile.evaluate(s), t)``."""
        return self.motion.apply(self.profile.evaluate(s), t)

    def __repr__(self):
        return (f"Recognition(direction={self.direction!r}, order={self.order}, "
                f"klass={self.klass}, deviation={self.deviation:.2e})")


# ---------------------------------------------------------------------------
def _transposed(S):
    return NurbsSurface(S.degree_v, S.degree_u, S.knots_v, S.knots_u,
                        S.poles.transpose(1, 0, 2), S.weights.T)


def _samples(knots, degree, per_span):
    """Parameters spread over every knot span (interior points, Chebyshev-like)."""
    vals = np.unique(knots)
    out = []
    x = 0.5 - 0.5 * np.cos(np.pi * (np.arange(per_span) + 0.5) / per_span)
    for a, b in zip(vals[:-1], vals[1:]):
        out.extend(a + (b - a) * x)
    return np.array(out)


def _kabsch(Y, X):
    """Rotation R (det +1) and c minimizing |X - (R Y + c)|; returns R, c, max residual."""
    cy, cx = Y.mean(axis=0), X.mean(axis=0)
    H = (Y - cy).T @ (X - cx)
    U, _, Vt = np.linalg.svd(H)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(Vt.T @ U.T)) or 1.0])
    R = Vt.T @ D @ U.T
    c = cx - R @ cy
    res = np.linalg.norm(X - (Y @ R.T + c), axis=1).max()
    return R, c, res


def _quaternion(R):
    """A unit quaternion (scalar first) of the rotation matrix R (sign free)."""
    K = np.array([
        [R[0, 0] + R[1, 1] + R[2, 2], R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]],
        [R[2, 1] - R[1, 2], R[0, 0] - R[1, 1] - R[2, 2], R[0, 1] + R[1, 0], R[0, 2] + R[2, 0]],
        [R[0, 2] - R[2, 0], R[0, 1] + R[1, 0], R[1, 1] - R[0, 0] - R[2, 2], R[1, 2] + R[2, 1]],
        [R[1, 0] - R[0, 1], R[0, 2] + R[2, 0], R[1, 2] + R[2, 1], R[2, 2] - R[0, 0] - R[1, 1]]])
    w, V = np.linalg.eigh(K / 3.0)
    return V[:, np.argmax(w)]


def _size(S):
    P = S.poles.reshape(-1, 3)
    return max(float(np.linalg.norm(P.max(axis=0) - P.min(axis=0))), 1e-300)


def congruence_deviation(surface, direction="u"):
    """How far the ``direction``-lines of ``surface`` are from congruent copies of one curve.

    The largest residual of the best rigid fits ``R_a p(v) + c_a`` of the first
    iso-curve ``p`` onto the others (same v), relative to the surface's size.
    Returns ``(deviation, samples)`` with ``samples = (u, poses, straight)``.

    >>> import RationalMotion as rm
    >>> S = rm.sweep(rm.motions.twin_crank(), rm.profiles.circle(radius=1), t_range=(0, 1))
    >>> bool(congruence_deviation(S)[0] < 1e-12)
    True
    """
    S = surface if direction == "u" else _transposed(surface)
    (u0, u1), _ = S.domain
    n_u = 4 * S.degree_u + 10
    us = np.concatenate([[u0], u0 + (u1 - u0) * (0.5 - 0.5 * np.cos(
        np.pi * (np.arange(n_u) + 0.5) / n_u))])
    vs = _samples(S.knots_v, S.degree_v, S.degree_v + 3)
    X = S.evaluate(us[:, None], vs[None, :])                      # (len(us), len(vs), 3)
    Y = X[0]
    size = _size(S)
    sv = np.linalg.svd(Y - Y.mean(axis=0), compute_uv=False)
    straight = sv[1] <= 1e-9 * size * math.sqrt(len(vs))
    poses, worst = [], 0.0
    for Xa in X:
        R, c, res = _kabsch(Y, Xa)
        poses.append((R, c))
        worst = max(worst, res)
    return worst / size, (us, poses, straight)


def _basis(s, n):
    return np.vander(s, n + 1, increasing=True)


def _null_vector(A):
    """The right singular vector of the smallest singular value, and that value / largest."""
    colscale = np.linalg.norm(A, axis=0)
    colscale[colscale == 0] = 1.0
    A = A / colscale
    if A.shape[0] < A.shape[1]:
        A = np.vstack([A, np.zeros((A.shape[1] - A.shape[0], A.shape[1]))])
    _, sv, Vt = np.linalg.svd(A, full_matrices=False)
    return Vt[-1] / colscale, sv[-1] / max(sv[0], 1e-300)


def _rotation_part(s, quats, k):
    """d(s) of degree k (4 x (k+1) power coefficients) with d(s_a) parallel to q_a (§6)."""
    rows = []
    Bs = _basis(s, k)
    for q, b in zip(quats, Bs):
        P = np.eye(4) - np.outer(q, q)
        rows.append(np.kron(P, b))                    # unknowns ordered (component, power)
    x, _ = _null_vector(np.vstack(rows))
    return x.reshape(4, k + 1)


def _translation_part(s, offsets, xi, m, k):
    """v (3 x (m+1)) and v0* (m-2k+1) with v(s_a) = c_a v0*(s_a) xi(s_a)."""
    nw = m - 2 * k + 1
    Bm = _basis(s, m)
    Bw = _basis(s, m - 2 * k) * xi[:, None]
    rows = []
    for a in range(len(s)):
        for comp in range(3):
            r = np.zeros(3 * (m + 1) + nw)
            r[comp * (m + 1):(comp + 1) * (m + 1)] = Bm[a]
            r[3 * (m + 1):] = -offsets[a, comp] * Bw[a]
            rows.append(r)
    x, _ = _null_vector(np.array(rows))
    return x[:3 * (m + 1)].reshape(3, m + 1), x[3 * (m + 1):]


def _motion_in_u(d, v0, v, mid, half):
    """The motion with ``s = (u - mid)/half`` substituted (polynomials in u)."""
    from .motion import Motion

    def to_u(c):
        c = np.asarray(c, dtype=float)
        p = Poly([float(x) for x in c]).compose_affine(-mid / half, 1.0 / half)
        return [float(x) for x in p.coeffs]
    if v0[np.argmax(np.abs(v0))] < 0:                      # a positive v0* for readability
        v0, v = -v0, -v
    return Motion(d=[to_u(c) for c in d], v0=to_u(v0), v=[to_u(c) for c in v])


def _check_grid(S, profile):
    """Check points (us, profile points, surface points): not the fitting samples."""
    (u0, u1), _ = S.domain
    us = u0 + (u1 - u0) * np.linspace(0, 1, 2 * S.degree_u + 7)
    vs = np.concatenate([np.unique(S.knots_v),
                         _samples(S.knots_v, S.degree_v, S.degree_v + 2)])
    return us, profile.evaluate(vs), S.evaluate(us[:, None], vs[None, :])


def _deviation(grid, size, apply_grid):
    us, P, X = grid
    with np.errstate(all="ignore"):
        err = np.linalg.norm(X - apply_grid(P, us), axis=-1).max()
    return err / size if np.isfinite(err) else math.inf


def _candidate(dco, wco, vco, mid, half):
    """apply_grid of the motion given by power coefficients in s (numpy, eq. 22)."""
    pv = np.polynomial.polynomial.polyval

    def apply_grid(P, us):
        s = (us - mid) / half
        d = np.array([pv(s, c) for c in dco]).T                  # (T, 4)
        xi = (d * d).sum(axis=1)
        w = pv(s, wco) * xi
        v = np.array([pv(s, c) for c in vco]).T
        d0, dv = d[:, 0], d[:, 1:]
        # U p = (d0^2 - d.d) p + 2 d0 (d x p) + 2 (d.p) d   (eq. 11)
        Up = ((d0 ** 2 - (dv * dv).sum(axis=1))[:, None, None] * P[None]
              + 2 * d0[:, None, None] * np.cross(dv[:, None, :], P[None])
              + 2 * (dv @ P.T)[:, :, None] * dv[:, None, :])
        return v[:, None, :] / w[:, None, None] + Up / xi[:, None, None]
    return apply_grid


def _recognize_direction(surface, direction, tol):
    """(Recognition or None, measured deviation, reason)."""
    S = surface if direction == "u" else _transposed(surface)
    dev, (us, poses, straight) = congruence_deviation(surface, direction)
    if straight:
        return None, dev, (f"the {direction}-lines are straight: Folgerung 8 excludes a "
                           "straight profile (a ruled surface has no unique kinematic net)")
    if dev > tol:
        return None, dev, (f"its {direction}-lines are no congruent copies of one curve: "
                           f"they deviate by {dev:.3g} (relative to the size)")
    profile = NurbsCurve(S.degree_v, S.knots_v, S.poles[0], S.weights[0])
    (u0, u1), _ = S.domain
    mid, half = 0.5 * (u0 + u1), 0.5 * (u1 - u0)
    s = (np.asarray(us) - mid) / half
    quats = [_quaternion(R) for R, _ in poses]
    offsets = np.array([c for _, c in poses])
    best = (math.inf, None)
    deg = S.degree_u
    grid, size = _check_grid(S, profile), _size(S)
    for k in range(deg // 2 + 1):
        dco = _rotation_part(s, quats, k)
        xi = sum(np.polynomial.polynomial.polyval(s, dco[i]) ** 2 for i in range(4))
        if np.min(np.abs(xi)) == 0:
            continue
        for m in range(max(2 * k, 1), deg + 1):
            vco, wco = _translation_part(s, offsets, xi, m, k)
            err = _deviation(grid, size, _candidate(dco, wco, vco, mid, half))
            if err <= tol:
                motion = _motion_in_u(dco, wco, vco, mid, half)
                err = _deviation(grid, size, motion.apply_grid)      # the Motion itself
                if err <= tol:
                    return Recognition(motion, profile, direction, err, dev), err, ""
            if err < best[0]:
                best = (err, (k, m))
    return None, max(dev, best[0]), (
        f"its {direction}-lines are congruent (deviation {dev:.3g}) but no rational motion "
        f"of order <= {deg} reproduces them: the best deviates by {best[0]:.3g}")


def _insert_knot(knots, degree, H, u):
    """Boehm's knot insertion of ``u`` once into the rows of homogeneous poles H (n, ..., 4)."""
    k = int(np.searchsorted(knots, u, side="right")) - 1
    Q = np.empty((H.shape[0] + 1,) + H.shape[1:])
    Q[:k - degree + 1] = H[:k - degree + 1]
    Q[k + 1:] = H[k:]
    for i in range(k - degree + 1, k + 1):
        a = (u - knots[i]) / (knots[i + degree] - knots[i])
        Q[i] = a * H[i] + (1 - a) * H[i - 1]
    return np.insert(knots, k + 1, u), Q


def _bezier_spans(S):
    """S with every interior u-knot of multiplicity degree_u (C0 joins; the same surface)."""
    m = S.degree_u
    knots = np.asarray(S.knots_u, dtype=float)
    H = S.homogeneous_poles
    vals, mults = np.unique(knots, return_counts=True)
    for u, k in zip(vals[1:-1], mults[1:-1]):
        for _ in range(m - k):
            knots, H = _insert_knot(knots, m, H, u)
    if H.shape[0] == S.poles.shape[0]:
        return S
    return NurbsSurface(m, S.degree_v, knots, S.knots_v, H[..., 1:] / H[..., :1], H[..., 0])


def _span_slices(S):
    """[(u0, u1, row slice)] of the Bézier spans of S in u (interior knots of multiplicity
    >= degree: C0 joins, each span's poles a block of rows), or None for one span."""
    vals, mults = np.unique(S.knots_u, return_counts=True)
    if len(vals) <= 2 or any(k < S.degree_u for k in mults[1:-1]):
        return None
    out, start, m = [], 0, S.degree_u
    for a, b, k in zip(vals[:-1], vals[1:], list(mults[1:-1]) + [m + 1]):
        out.append((float(a), float(b), start))
        start += k
    return [(a, b, slice(r, r + m + 1)) for a, b, r in out]


def _sub_surface(S, first, last, spans):
    """The spans first..last of S (C0 joins) as one surface."""
    m = S.degree_u
    rows = slice(spans[first][2].start, spans[last][2].stop)
    knots = [spans[first][0]] * (m + 1)
    for a, _, _ in spans[first + 1:last + 1]:
        knots += [a] * m
    knots += [spans[last][1]] * (m + 1)
    return NurbsSurface(m, S.degree_v, knots, S.knots_v, S.poles[rows], S.weights[rows])


def _recognize_pieces(surface, direction, tol):
    """Groups of Bézier spans, each one motion in u (see Recognition.pieces), or None."""
    S = _bezier_spans(surface if direction == "u" else _transposed(surface))
    spans = _span_slices(S)
    if spans is None:
        return None
    pieces, first = [], 0
    while first < len(spans):
        best = None
        for last in range(first, len(spans)):
            rec, _, _ = _recognize_direction(_sub_surface(S, first, last, spans), "u", tol)
            if rec is None:
                break
            best = (last, rec)
        if best is None:
            return None
        last, rec = best
        rec.direction = direction
        pieces.append(((spans[first][0], spans[last][1]), rec))
        first = last + 1
    if len(pieces) < 2:
        return None
    head = pieces[0][1]
    dev, _ = congruence_deviation(surface, direction)
    return Recognition(head.motion, head.profile, direction,
                       max(r.deviation for _, r in pieces), dev, pieces)


def recognize(surface, tol=1e-9):
    """Recognise a Bewegfläche (seed 000 §5, the converse of Folgerung 8).

    ``surface`` is an :class:`~RationalMotion.NurbsSurface`.  If its u-lines
    (else its v-lines) are congruent copies of one non-straight curve, within
    ``tol`` relative to the surface's size, returns a :class:`Recognition`
    with ``.motion`` (order m, class k of eq. 22), ``.profile``, ``.direction``
    and ``.deviation``, such that ``motion.apply(profile.evaluate(s), t)`` is
    ``surface.evaluate(t, s)`` (direction "u") or ``surface.evaluate(s, t)``
    ("v").  Otherwise raises ValueError stating the measured deviation.

    >>> import numpy as np, RationalMotion as rm
    >>> bump = rm.NurbsSurface(2, 2, [0, 0, 0, 1, 1, 1], [0, 0, 0, 1, 1, 1],
    ...                        [[[i, j, (i * j) % 2] for j in range(3)] for i in range(3)])
    >>> rm.recognize(bump)                                # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: not a Bewegfläche within tol=1e-09: ...
    """
    if not isinstance(surface, NurbsSurface):
        raise ValueError(f"recognize: expected an rm.NurbsSurface, got "
                         f"{type(surface).__name__}; convert a face first (in FreeCAD: "
                         "RationalMotion.app.part.surface_from_face)")
    try:
        tol = float(tol)
    except (TypeError, ValueError):
        raise ValueError(f"recognize: tol = {tol!r} must be a positive number") from None
    if not tol > 0 or not math.isfinite(tol):
        raise ValueError(f"recognize: tol = {tol!r} must be a positive number")
    reasons, devs = [], []
    for direction in ("u", "v"):
        result, dev, why = _recognize_direction(surface, direction, tol)
        if result is not None:
            return result
        if "congruent (deviation" in why:     # congruent, but not one motion in u: pieces?
            result = _recognize_pieces(surface, direction, tol)
            if result is not None:
                return result
        reasons.append(why)
        if "Folgerung 8" not in why:          # a straight family measures nothing
            devs.append(dev)
    measured = f"measured deviation {min(devs):.3g}; " if devs else ""
    raise ValueError(f"not a Bewegfläche within tol={tol:g}: {measured}" + "; ".join(reasons))
