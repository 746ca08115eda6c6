"""Quaternions and dual quaternions over any commutative ring.

The components may be numbers (int, Fraction, float) or polynomials
(:class:`~RationalMotion.algebra.polynomial.Poly`); the same formulas then give
Q-motions (polynomial dual quaternions).  Scalar part first: ``(q0, q1, q2, q3)``.

Product (seed 000, eq. 3): ``(q0 + q)(r0 + r) = q0 r0 - q.r + q0 r + r0 q + q x r``.

>>> qmul((0, 1, 0, 0), (0, 0, 1, 0))      # i j = k
(0, 0, 0, 1)
"""
from __future__ import annotations

import math

__all__ = ["qmul", "qconj", "qadd", "qsub", "qscale", "qnorm2", "dot3", "cross3",
           "det3", "DualQuaternion", "translation", "rotation", "lemma2_rotation",
           "rotation_matrix_scaled"]


def qmul(q, r):
    """Quaternion product (seed 000, eq. 3)."""
    q0, q1, q2, q3 = q
    r0, r1, r2, r3 = r
    return (q0 * r0 - q1 * r1 - q2 * r2 - q3 * r3,
            q0 * r1 + r0 * q1 + q2 * r3 - q3 * r2,
            q0 * r2 + r0 * q2 + q3 * r1 - q1 * r3,
            q0 * r3 + r0 * q3 + q1 * r2 - q2 * r1)


def qconj(q):
    """Conjugate ``~Q = q0 - q``."""
    return (q[0], -q[1], -q[2], -q[3])


def qadd(q, r):
    return tuple(a + b for a, b in zip(q, r))


def qsub(q, r):
    return tuple(a - b for a, b in zip(q, r))


def qscale(q, s):
    return tuple(a * s for a in q)


def qnorm2(q):
    """``Q ~Q = q0^2 + q.q`` (a scalar)."""
    return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]


def dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross3(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def det3(a, b, c):
    return dot3(a, cross3(b, c))


def rotation_matrix_scaled(d):
    """``U`` with ``U x = d x ~d`` for pure ``x`` (seed 000, eq. 11), as 3x3 rows.

    ``U = (d0^2 - d.d) I + 2 d0 [d]_x + 2 d d^T``; ``U / xi`` is a rotation,
    ``xi = d0^2 + d.d``.  No division: exact for exact (or polynomial) input.
    """
    d0, d1, d2, d3 = d
    a = d0 * d0 - d1 * d1 - d2 * d2 - d3 * d3
    return ((a + 2 * d1 * d1, 2 * (d1 * d2 - d0 * d3), 2 * (d1 * d3 + d0 * d2)),
            (2 * (d1 * d2 + d0 * d3), a + 2 * d2 * d2, 2 * (d2 * d3 - d0 * d1)),
            (2 * (d1 * d3 - d0 * d2), 2 * (d2 * d3 + d0 * d1), a + 2 * d3 * d3))


class DualQuaternion:
    """``Q = P + eps D`` with ``eps^2 = 0`` (seed 000 §2).

    >>> T = translation((1, 2, 0, 0))          # T(v) = 2 v0 + eps v, v = (2, 0, 0)
    >>> T.study_residual()
    0
    """
    __slots__ = ("primal", "dual")

    def __init__(self, primal, dual):
        if len(primal) != 4 or len(dual) != 4:
            raise ValueError("a dual quaternion needs 4 primal and 4 dual components, got "
                             f"{len(primal)} and {len(dual)}")
        self.primal = tuple(primal)
        self.dual = tuple(dual)

    def __mul__(self, other):
        return DualQuaternion(qmul(self.primal, other.primal),
                              qadd(qmul(self.primal, other.dual), qmul(self.dual, other.primal)))

    def conj(self):
        """Quaternion conjugate of both parts, ``~P + eps ~D``."""
        return DualQuaternion(qconj(self.primal), qconj(self.dual))

    def study_residual(self):
        """``p0 d0 + p.d``: zero iff the Study condition (seed 000, eq. 4) holds."""
        return dot3(self.primal[1:], self.dual[1:]) + self.primal[0] * self.dual[0]

    def rotation_part(self):
        """The rotation part ``P`` (seed 000 §2)."""
        return self.primal

    def translation_part(self):
        """The translation part ``Q ~P`` (a multiple of ``T(v) = 2 v0 + eps v``)."""
        return self * DualQuaternion(qconj(self.primal), (0, 0, 0, 0))

    def __repr__(self):
        return f"DualQuaternion({self.primal!r}, {self.dual!r})"


def translation(v):
    """``T(v) = 2 v0 + eps v`` moving the origin to ``v / v0`` (seed 000, eq. 5).

    ``v = (v0, v1, v2, v3)`` homogeneous.
    """
    v0, v1, v2, v3 = v
    return DualQuaternion((2 * v0, 0, 0, 0), (0, v1, v2, v3))


def rotation(axis, angle):
    """``R = cos(phi/2) + sin(phi/2) r`` about the unit axis ``r`` (seed 000, eq. 6).

    The axis is normalized; returns a float quaternion.
    """
    n = math.sqrt(sum(float(a) ** 2 for a in axis))
    if not (n > 0 and math.isfinite(n)):
        raise ValueError(f"rotation axis {axis!r} must be a finite non-zero vector")
    c, s = math.cos(angle / 2), math.sin(angle / 2)
    return (c, s * axis[0] / n, s * axis[1] / n, s * axis[2] / n)


def lemma2_rotation(a1, a2, b1, b2):
    """A quaternion of the rotation mapping ``a1 -> b1`` and ``a2 -> b2`` (Lemma 2, eq. 13).

    The triangles ``(a1, 0, a2)`` and ``(b1, 0, b2)`` must be congruent.  With
    ``u = a2 + b2`` and ``a* = 2 (u.a1 / u.u) u - a1`` (the image of ``a1``
    under the half-turn about ``u``), the rotation is
    ``R = [det(a*, b1, b2) + ((b1 - a*).b1) b2] * u``: the half-turn first, then
    the rotation about ``b2`` (convention ``x -> R x ~R / |R|^2``; the paper's
    printed order is for its opposite conventions, see MATH.md).  To stay
    polynomial, ``a*`` is scaled by ``u.u`` (the result is a real multiple).

    Returns ``None`` when the formula degenerates (``u = 0``, i.e. ``b2 = -a2``,
    or the bracket vanishes because the half-turn is already the rotation);
    callers then use another pair of vectors.

    >>> R = lemma2_rotation((1, 0, 0), (0, 1, 0), (0, 1, 0), (-1, 0, 0))
    >>> R                 # a quarter turn about z, up to a factor
    (-4, 0, 0, -4)
    """
    u = tuple(x + y for x, y in zip(a2, b2))
    uu = dot3(u, u)
    if _is_zero(uu):
        return None
    ua1 = dot3(u, a1)
    a_star = tuple(2 * ua1 * ui - uu * ai for ui, ai in zip(u, a1))   # uu * a*
    scal = det3(a_star, b1, b2)
    f = uu * dot3(b1, b1) - dot3(a_star, b1)
    bracket = (scal, f * b2[0], f * b2[1], f * b2[2])
    if all(_is_zero(c) for c in bracket):
        # a* == b1: the half-turn about u already maps the pair
        return (0,) + u
    return qmul(bracket, (0,) + u)


def _is_zero(x):
    z = getattr(x, "is_zero", None)
    if z is not None:
        return z
    return x == 0
