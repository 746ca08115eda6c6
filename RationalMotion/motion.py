"""One rational motion: normal form, order and class, matrix, action, trajectories.

Seed 000 (Jüttler).  A rational motion of order ``m`` and class ``k`` is
(eq. 22)::

    B(t) = [[ v0*(t) xi(t) , 0           ],      xi = d0^2 + d.d
            [ v(t)         , v0*(t) U(t) ]]      U x = d x ~d  (eq. 11)

with ``deg d = k``, ``deg v0* <= m - 2k``, ``deg v <= m``; its Q-representation
is ``Q = (2 v0* xi + eps v) * d`` (polynomial degree ``m + k``, Satz 6).  The
Cartesian image of ``p`` is ``v / (v0* xi) + U p / xi``.

The constructor brings the data to normal form (eq. 16, Lemma 4, Folgerung 5):
the rotation part ``d`` is divided by the gcd of its components (the factor
squared moves into ``v0*``), then ``v0*`` and ``v`` by their common gcd.  After
that ``B`` has no common factor, so its degree is the order (Satz 6, 7).

>>> M = Motion(d=[[0, 1], [0], [0], [1]], v0=[Fraction(1, 2)], v=[[0], [0], [0, 3]])
>>> M.order, M.klass                     # a vertical Darboux motion
(2, 1)
"""
from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from .algebra.polynomial import Poly, as_poly, poly_gcd, is_exact_number, to_fraction
from .algebra.linalg import rank, solve
from .algebra.quaternion import (DualQuaternion, qconj, qmul, qnorm2, rotation_matrix_scaled,
                                 lemma2_rotation, dot3)
from .nurbs import curve_from_homogeneous

__all__ = ["Motion"]


def _poly_list(x, n, what):
    """``n`` polynomials from a list of ``n`` coefficient lists, with clear errors."""
    if isinstance(x, np.ndarray) and x.dtype != object and x.ndim == 2:
        x = [list(r) for r in x]
    try:
        items = list(x)
    except TypeError:
        raise ValueError(f"{what}: expected a list of {n} coefficient lists, got {x!r}") from None
    if len(items) != n:
        raise ValueError(f"{what}: expected {n} coefficient lists (lowest degree first), "
                         f"got {len(items)}")
    return tuple(as_poly(c, f"{what}[{i}]") for i, c in enumerate(items))


def _normalize_exactness(polys, exact):
    """Convert back to floats if the input was float (after exact normalization)."""
    if exact:
        return tuple(polys)
    return tuple(p.as_float() for p in polys)


class Motion:
    """A rational motion in the normal form of seed 000, eq. 22.

    Parameters
    ----------
    d : 4 coefficient lists
        The rotation part ``d = d0 + d1 i + d2 j + d3 k`` (polynomials in t).
    v0 : coefficient list
        ``v0*(t)``; its real roots are the parameters where every trajectory
        passes through a point at infinity.
    v : 3 coefficient lists
        The translation polynomials ``v1, v2, v3``.

    Coefficients are lowest degree first; ints and Fractions stay exact, floats
    are taken at their exact binary values for the gcds of the normal form.

    Attributes ``d, v0, v`` hold the normalized polynomials
    (:class:`~RationalMotion.algebra.polynomial.Poly`), ``order`` (m) and
    ``klass`` (k).
    """

    def __init__(self, d, v0, v):
        d = _poly_list(d, 4, "rotation part d")
        v = _poly_list(v, 3, "translation part v")
        v0 = as_poly(v0, "v0")
        if all(p.is_zero for p in d):
            raise ValueError("rotation part d is zero: a motion needs a non-zero rotation "
                             "part; use d = [[1], [0], [0], [0]] for a pure translation")
        if v0.is_zero:
            raise ValueError("v0 is the zero polynomial: B[0,0] = v0* xi would vanish "
                             "identically (every point at infinity); give a non-zero v0")
        self.exact = all(p.is_exact for p in d + v + (v0,))
        if not self.exact and not all(math.isfinite(float(c)) for p in d + v + (v0,)
                                      for c in p.coeffs):
            raise ValueError("a coefficient overflowed to inf while the motion was built "
                             "(inputs near 1e154 and beyond square past the largest double); "
                             "scale the input down (a motion is defined up to a factor)")
        d, v0, v = self._normal_form(d, v0, v, self.exact)
        self.d = _normalize_exactness(d, self.exact)
        self.v0 = _normalize_exactness((v0,), self.exact)[0]
        self.v = _normalize_exactness(v, self.exact)
        self.klass = max(p.degree for p in self.d)
        self.xi = qnorm2(self.d)
        self.U = rotation_matrix_scaled(self.d)
        self._B = self._matrix_polys()
        self.order = max(p.degree for row in self._B for p in row)
        self._coeffs = None

    # -- normal form (eq. 16, Lemma 4, Folgerung 5) ----------------------------
    @staticmethod
    def _normal_form(d, v0, v, exact):
        exact_d = [p.exact() for p in d]
        exact_v = [p.exact() for p in v]
        exact_v0 = v0.exact()
        g = poly_gcd(*exact_d)
        if g.degree > 0:
            exact_d = [p.exact_div(g) for p in exact_d]
            exact_v0 = exact_v0 * g * g
        h = poly_gcd(exact_v0, *exact_v)
        if h.degree > 0:
            exact_v0 = exact_v0.exact_div(h)
            exact_v = [p.exact_div(h) for p in exact_v]
        if not exact:
            return exact_d, exact_v0, exact_v
        # constant factors: d -> d/c changes xi, U by 1/c^2, compensated in v0*;
        # then (v0*, v) -> (v0*, v)/c' scales B by a constant (harmless).
        c = _content(exact_d)
        exact_d = [p * (1 / c) for p in exact_d]
        exact_v0 = exact_v0 * (c * c)
        c = _content([exact_v0] + exact_v, sign_from=exact_v0)
        exact_v0 = exact_v0 * (1 / c)
        exact_v = [p * (1 / c) for p in exact_v]
        return exact_d, exact_v0, exact_v

    def _matrix_polys(self):
        z = Poly([0])
        B = [[self.v0 * self.xi, z, z, z]]
        for i in range(3):
            B.append([self.v[i]] + [self.v0 * self.U[i][j] for j in range(3)])
        return B

    # -- basic facts ------------------------------------------------------------
    @property
    def degree(self):
        """Polynomial degree of the Q-representation, ``m + k`` (Satz 6)."""
        return max(p.degree for part in self.dual_quaternion() for p in map(Poly, part))

    def matrix_polynomials(self):
        """The 4x4 matrix ``B(t)`` of eq. 22 as :class:`Poly` entries (exact)."""
        return [row[:] for row in self._B]

    def _coefficient_array(self):
        if self._coeffs is None:
            C = np.zeros((self.order + 1, 4, 4))
            for i in range(4):
                for j in range(4):
                    c = self._B[i][j].coeffs
                    if not (len(c) == 1 and c[0] == 0):
                        C[:len(c), i, j] = [float(x) for x in c]
            self._coeffs = C
        return self._coeffs

    def matrix(self, t, exact=False):
        """``B(t)`` (eq. 22): (4, 4) for scalar t, (N, 4, 4) for an array of N values.

        With ``exact=True`` (and exact data and t) a (4, 4) object array of Fractions.
        """
        if exact:
            if not (self.exact and is_exact_number(t)):
                raise ValueError("exact=True needs exact motion data and an int/Fraction t")
            return np.array([[p(Fraction(t)) for p in row] for row in self._B], dtype=object)
        ta = np.asarray(t, dtype=float)
        if not np.all(np.isfinite(ta)):
            raise ValueError("matrix(t): t contains NaN or inf")
        C = self._coefficient_array()
        out = np.zeros(ta.shape + (4, 4))
        for c in C[::-1]:
            out = out * ta[..., None, None] + c
        return out

    def apply(self, points, t):
        """Images of Cartesian ``points`` (N, 3) (or (3,)) at parameter(s) ``t``.

        ``t`` is a scalar (all points at one time) or an array of N values (pairs).
        """
        P2, ta, single = points_and_times(points, t)
        # Horner's rule on the homogeneous images: H = sum_n t^n C_n (1, p)
        ph = np.column_stack([np.ones(len(P2)), P2])
        C = self._coefficient_array()
        tt = ta[:, None] if ta.ndim == 1 else ta
        H = ph @ C[-1].T
        for c in C[-2::-1]:
            H = H * tt + ph @ c.T
        X = H[:, 1:] / H[:, :1]
        if single and ta.ndim == 0:
            return X[0]
        return X

    def apply_grid(self, points, t):
        """All points at all parameters: (len(t), N, 3), the sampled trajectories.

        >>> import RationalMotion as rm
        >>> rm.motions.darboux().apply_grid([[0, 0, 0], [1, 0, 0]], [0, 0.5, 1]).shape
        (3, 2, 3)
        """
        P = np.asarray(points, dtype=float)
        if P.ndim != 2 or P.shape[1] != 3:
            raise ValueError(f"apply_grid: points must have shape (N, 3), got {P.shape}")
        if not np.all(np.isfinite(P)):
            raise ValueError("apply_grid: points contain NaN or inf")
        B = self.matrix(np.atleast_1d(np.asarray(t, dtype=float)))        # (T, 4, 4)
        H = B[:, None, :, 0] + np.einsum("tij,nj->tni", B[:, :, 1:], P)
        return H[..., 1:] / H[..., :1]

    def pose(self, t):
        """``(R, tr)`` with ``x -> R x + tr``: the rotation ``U/xi`` and the translation.

        For a scalar t: R (3, 3), tr (3,).
        """
        B = self.matrix(float(t))
        return B[1:, 1:] / B[0, 0], B[1:, 0] / B[0, 0]

    # -- Q-representation ---------------------------------------------------------
    def dual_quaternion(self):
        """``(primal, dual)`` of ``Q = (2 v0* xi + eps v) * d`` (eq. 22), coefficient lists.

        This project's convention: ``x -> (|P|^2 x0, 2 Vec(D ~P) x0 + P x ~P)``.
        """
        T = DualQuaternion((2 * self.v0 * self.xi, Poly([0]), Poly([0]), Poly([0])),
                           (Poly([0]),) + tuple(self.v))
        Q = T * DualQuaternion(self.d, (Poly([0]),) * 4)
        return ([list(p.coeffs) for p in Q.primal], [list(p.coeffs) for p in Q.dual])

    def motion_polynomial(self):
        """``(primal, dual)`` in the motion-polynomial convention ``C = P - eps D``.

        This is the convention of the Python package rational-linkages (its dual
        part has the opposite sign of this project's, MATH.md §1).
        """
        P, D = self.dual_quaternion()
        return P, [[-c for c in comp] for comp in D]

    @classmethod
    def from_dual_quaternion(cls, primal, dual):
        """The motion of the Q-motion ``Q = P + eps D`` (this project's convention).

        Raises ValueError if the Study condition ``p0 d0 + p.d = 0`` (eq. 4) fails
        or ``P = 0``.

        >>> M = Motion.from_dual_quaternion([[1, 0, 1], [0], [0], [0]], [[0], [0], [0], [0, 2]])
        >>> M.order, M.klass
        (2, 0)
        """
        P = _poly_list(primal, 4, "primal part")
        D = _poly_list(dual, 4, "dual part")
        if all(p.is_zero for p in P):
            raise ValueError("primal part P is zero: no rotation part; P must be non-zero")
        study = P[0] * D[0] + dot3(P[1:], D[1:])
        exact = all(p.is_exact for p in P + D)
        scale = max([abs(float(c)) for p in P for c in p.coeffs] or [1]) * \
            max([abs(float(c)) for p in D for c in p.coeffs] + [1])
        bad = (not study.is_zero) if exact else \
            max(abs(float(c)) for c in study.coeffs) > 1e-12 * scale
        if bad:
            raise ValueError("the Study condition p0 d0 + p.d = 0 (seed 000, eq. 4) fails: "
                             f"p0 d0 + p.d = {list(study.coeffs)} is not zero, so P + eps D is "
                             "not a rigid motion; correct the dual part")
        # x -> (|P|^2 x0, 2 Vec(D ~P) x0 + P x ~P) is eq. 22 with d = P, v0* = 1 and
        # v = 2 Vec(D ~P) (the scalar part of D ~P vanishes by the Study condition).
        DP = qmul(D, qconj(P))
        return cls(d=P, v0=[1], v=[2 * c for c in DP[1:]])

    @classmethod
    def from_motion_polynomial(cls, primal, dual):
        """From ``C = P - eps D`` (rational-linkages convention); see :meth:`motion_polynomial`."""
        D = _poly_list(dual, 4, "dual part")
        return cls.from_dual_quaternion(primal, [-p for p in D])

    @classmethod
    def from_matrix(cls, B):
        """Recover the motion (and a Q-representation) from a polynomial matrix (Satz 3).

        ``B`` is 4x4 nested lists of coefficient lists with ``B[0][1:] = 0`` and
        ``B[1:,1:] / B[0][0]`` orthogonal with determinant 1.  The rotation
        part is constructed with Lemma 2 (eq. 13), as in the proof of Satz 3.
        """
        try:
            rows = [list(r) for r in B]
            if len(rows) != 4 or any(len(r) != 4 for r in rows):
                raise TypeError
        except TypeError:
            raise ValueError("from_matrix: B must be 4x4 nested lists of coefficient "
                             "lists") from None
        E = [[as_poly(rows[i][j], f"B[{i}][{j}]") for j in range(4)] for i in range(4)]
        b00 = E[0][0]
        if b00.is_zero:
            raise ValueError("from_matrix: B[0][0] is zero; it must be the non-zero "
                             "homogenizing polynomial")
        if any(not E[0][j].is_zero for j in (1, 2, 3)):
            raise ValueError("from_matrix: the first row must be (B00, 0, 0, 0) (eq. 10); "
                             "points at infinity must stay at infinity")
        A = [[E[i + 1][j + 1] for j in range(3)] for i in range(3)]
        _check_orthogonal(A, b00)
        cols = [tuple(A[i][j] for i in range(3)) for j in range(3)]
        e = [tuple(b00 if i == j else Poly([0]) for i in range(3)) for j in range(3)]
        R = None
        for i, j in ((0, 1), (1, 2), (2, 0)):
            R = lemma2_rotation(e[i], e[j], cols[i], cols[j])
            if R is not None:
                break
        if R is None:
            raise ValueError("from_matrix: could not construct the rotation part")
        xi = qnorm2(R)
        return cls(d=R, v0=b00, v=[xi * E[i][0] for i in (1, 2, 3)])

    # -- points at infinity and trajectories -----------------------------------------
    def points_at_infinity(self):
        """The ``m - 2k`` points at infinity shared by all trajectories (eq. 22).

        They belong to the roots of ``v0*`` (complex roots included, with
        multiplicity) and to ``t = inf`` when ``deg v0* < m - 2k``.  Returns a
        list of ``(t, direction)``; ``direction`` is the complex 3-vector ``v(t)``
        (normalized), the direction of the point at infinity.
        """
        out = []
        for r in self.v0.roots():
            vec = np.array([complex(p(r)) for p in self.v])
            n = np.linalg.norm(vec)
            out.append((r, vec / n if n > 0 else vec))
        extra = self.order - 2 * self.klass - self.v0.degree
        if extra > 0:
            lead = np.array([float(p.coeffs[self.order]) if p.degree == self.order else 0.0
                             for p in self.v], dtype=complex)
            lead /= np.linalg.norm(lead)
            out += [(math.inf, lead)] * extra
        return out

    def trajectory_polynomials(self, point):
        """Homogeneous polynomials ``(x0, x1, x2, x3)`` of the trajectory of ``point``."""
        p = _point(point)
        B = self._B
        return [B[i][0] + B[i][1] * p[0] + B[i][2] * p[1] + B[i][3] * p[2] for i in range(4)]

    def trajectory(self, point, t_range=None, full=False):
        """The trajectory of the Cartesian ``point`` as an exact :class:`NurbsCurve`.

        Degree ``m`` in general, lower for special points (the common factor of the
        homogeneous coordinates is cancelled for exact data); parameter ``u = t`` on
        ``t_range``.  ``full=True`` covers the
        whole motion t in R + {inf} (see :func:`~RationalMotion.nurbs.curve_from_homogeneous`).
        Raises ValueError if ``v0*`` has a real root in the range.
        """
        polys = self.trajectory_polynomials(point)
        if self.exact and all(p.is_exact for p in polys):
            # a special point can have a trajectory of lower degree (a fixed point's is a
            # point): cancel the common factor of its homogeneous coordinates
            g = poly_gcd(*polys)
            if g.degree > 0:
                polys = [p.exact_div(g) for p in polys]
        return curve_from_homogeneous(polys, None if full else t_range, full=full,
                                      what="trajectory")

    # -- classification ------------------------------------------------------------
    def fixed_point(self):
        """The fixed point of a spherical motion (a 3-tuple), or None (section 6)."""
        return _fixed_point(self)

    def rotation_axis(self):
        """The constant direction of the rotation axis (Schönflies motions), or None."""
        if self.klass == 0:
            return None
        rows = [[to_fraction(c) for c in _padded(p, self.klass)] for p in self.d[1:]]
        if rank(rows) != 1:
            return None
        j = next(j for j in range(len(rows[0])) if any(rows[i][j] != 0 for i in range(3)))
        n = np.array([float(rows[i][j]) for i in range(3)])
        return n / np.linalg.norm(n)

    def classify(self):
        """Order, class, and the geometric type (seed 000 §4, §6)."""
        axis = self.rotation_axis()
        planar = None
        if axis is not None:
            planar = axis if _translation_const_along(self, axis) else None
        elif self.klass == 0:
            planar = _translation_plane(self)
        centre = self.fixed_point()
        name = _family_name(self.order, self.klass)
        if centre is not None and self.klass > 0:
            name = f"spherical motion of order {2 * self.klass}"
        elif planar is not None and self.klass > 0:
            name = "planar motion"
        return {
            "order": self.order, "klass": self.klass, "degree": self.order + self.klass,
            "family": name,
            "translation": self.klass == 0,
            "spherical": centre is not None, "centre": centre,
            "schoenflies": axis is not None or self.klass == 0, "axis": axis,
            "planar": planar is not None, "plane_normal": planar,
            "points_at_infinity": self.points_at_infinity(),
        }

    def __mul__(self, other):
        """Composition: first ``other``, then ``self`` (product of Q-representations)."""
        P1, D1 = self.dual_quaternion()
        P2, D2 = other.dual_quaternion()
        Q = DualQuaternion(tuple(map(Poly, P1)), tuple(map(Poly, D1))) * \
            DualQuaternion(tuple(map(Poly, P2)), tuple(map(Poly, D2)))
        return Motion.from_dual_quaternion([p.coeffs for p in Q.primal],
                                           [p.coeffs for p in Q.dual])

    def coefficients(self):
        """``dict(d=..., v0=..., v=...)`` of plain coefficient lists (normal form)."""
        return {"d": [list(p.coeffs) for p in self.d], "v0": list(self.v0.coeffs),
                "v": [list(p.coeffs) for p in self.v]}

    def split(self, t_range):
        """``(spherical, translation)``: see :func:`RationalMotion.decomposition.split`."""
        from .decomposition import split
        return split(self, t_range)

    def __repr__(self):
        return f"Motion(order={self.order}, klass={self.klass}, exact={self.exact})"


# ------------------------------------------------------------------------------
def points_and_times(points, t):
    """Checked arguments of ``apply``: ``(P2, ta, single)`` with P2 of shape (N, 3),
    ``ta`` a float scalar or N values, ``single`` for a (3,) point.  Shared by every
    motion class that offers ``apply(points, t)``."""
    P = np.asarray(points, dtype=float)
    single = P.ndim == 1
    if P.shape[-1] != 3 or P.ndim > 2:
        raise ValueError(f"apply: points must have shape (N, 3) or (3,), got {P.shape}")
    if not np.all(np.isfinite(P)):
        raise ValueError("apply: points contain NaN or inf")
    P2 = P.reshape(-1, 3)
    ta = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(ta)):
        raise ValueError("apply: t contains NaN or inf")
    if ta.ndim > 1:
        raise ValueError(f"apply: t must be a scalar or a 1-D array, got shape {ta.shape}")
    if ta.ndim == 1 and len(ta) != len(P2) and len(P2) != 1:
        raise ValueError(f"apply: {len(ta)} parameter values for {len(P2)} points; give "
                         "one t or one t per point")
    return P2, ta, single


def _point(point):
    if isinstance(point, np.ndarray):
        point = point.tolist()
    try:
        p = list(point)
    except TypeError:
        raise ValueError(f"point must be 3 numbers, got {point!r}") from None
    if len(p) != 3:
        raise ValueError(f"point must be 3 Cartesian coordinates, got {len(p)}")
    return [as_poly([c], "point").coeffs[0] for c in p]


def _content(polys, sign_from=None):
    """Rational content (gcd of numerators / lcm of denominators), signed so that the
    leading coefficient of the first non-zero polynomial (or ``sign_from``) is positive."""
    fr = [Fraction(c) for p in polys for c in p.coeffs if c != 0]
    num = 0
    den = 1
    for f in fr:
        num = math.gcd(num, f.numerator)
        den = den * f.denominator // math.gcd(den, f.denominator)
    c = Fraction(num, den) if num else Fraction(1)
    ref = sign_from if sign_from is not None else next(p for p in polys if not p.is_zero)
    return -c if ref.lead < 0 else c


def _padded(p, n):
    c = list(p.coeffs)
    return c + [0] * (n + 1 - len(c))


def _check_orthogonal(A, b00):
    """``A A^T = b00^2 I`` and ``det A = b00^3`` (exact, or to 1e-10 for floats)."""
    exact = b00.is_exact and all(p.is_exact for r in A for p in r)
    bad = []
    for i in range(3):
        for j in range(3):
            s = A[i][0] * A[j][0] + A[i][1] * A[j][1] + A[i][2] * A[j][2]
            target = b00 * b00 if i == j else Poly([0])
            bad.append(s - target)
    det = (A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1])
           - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0])
           + A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]))
    bad_det = det - b00 * b00 * b00
    if exact:
        orth_ok = all(p.is_zero for p in bad)
        det_ok = bad_det.is_zero
    else:
        scale = max(abs(float(c)) for c in (b00 * b00).coeffs)
        orth_ok = all(max(abs(float(c)) for c in p.coeffs) <= 1e-10 * scale for p in bad)
        det_ok = max(abs(float(c)) for c in bad_det.coeffs) <= 1e-10 * scale * \
            max(abs(float(c)) for c in b00.coeffs)
    if not orth_ok:
        raise ValueError("from_matrix: B[1:,1:] / B[0][0] is not orthogonal "
                         "(A A^T != B00^2 I); the matrix is not a rigid motion")
    if not det_ok:
        raise ValueError("from_matrix: det(B[1:,1:] / B[0][0]) is not +1; a reflection "
                         "is not a motion")


def _fixed_point(M):
    """Solve ``v + v0 U c = v0 xi c`` identically in t for a constant c (exact)."""
    B = M._B
    rows, rhs = [], []
    deg = M.order
    for i in range(3):
        # sum_j (v0 xi delta_ij - v0 U_ij) c_j = v_i
        cols = [(B[0][0] if i == j else Poly([0])) - B[i + 1][j + 1] for j in range(3)]
        for n in range(deg + 1):
            rows.append([to_fraction(_padded(c, deg)[n]) for c in cols])
            rhs.append(to_fraction(_padded(B[i + 1][0], deg)[n]))
    sol = solve(rows, rhs)
    if sol is None:
        return None
    if M.klass == 0:
        return None          # a translation has a fixed point only if it is the identity
    return tuple(float(x) for x in sol)


def _translation_const_along(M, n):
    """Is ``n . v / (v0 xi)`` constant (planar motion with normal n)?"""
    vn = [sum(float(_padded(M.v[i], M.order)[j]) * n[i] for i in range(3))
          for j in range(M.order + 1)]
    w = [float(c) for c in _padded(M._B[0][0], M.order)]
    A = np.array([vn, w])
    s = np.linalg.svd(A, compute_uv=False)
    return s[-1] <= 1e-12 * max(s[0], 1e-300)


def _translation_plane(M):
    """Normal of the plane of a translation's curve, or None."""
    deg = M.order
    A = np.array([[float(c) for c in _padded(p, deg)] for p in (M._B[0][0],) + tuple(M.v)])
    u, s, vt = np.linalg.svd(A.T)
    if len(s) < 4 or s[-1] > 1e-12 * s[0]:
        # rank 4 (or fewer coefficient columns than 4: always planar)
        if A.shape[1] >= 4:
            return None
    # null vector (c0, n) with c0 w + n.v = 0
    null = np.linalg.svd(A.T)[2][-1]
    n = null[1:]
    if np.linalg.norm(n) < 1e-12:
        return None
    return n / np.linalg.norm(n)


def _family_name(m, k):
    names = {(2, 0): "quadratic translation", (2, 1): "Darboux motion",
             (3, 0): "cubic translation", (3, 1): "Darboux motion + straight translation",
             (4, 0): "quartic translation",
             (4, 1): "Röschel quartic, case b (fixed-axis rotation + quartic translation)",
             (4, 2): "Röschel quartic, case a (spherical twin crank + quartic translation)",
             (1, 0): "straight translation", (0, 0): "identity"}
    return names.get((m, k), f"rational motion of order {m}, class {k}")
