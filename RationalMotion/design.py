"""Motion design: rational motions and rational spline motions through given poses.

MATH.md §6 (not in the seeds).  Under eq. 22 of seed 000 the image of ``p`` is
``v / (v0* xi) + U p / xi``: the rotation depends on the rotation part ``d``
alone, the translation is ``c(t) = v(t) / (v0*(t) xi(t))``.  Interpolation
therefore splits into two **linear** problems:

1. rotation: ``d(t_i)`` parallel to the quaternion ``q_i`` of pose i
   (``(I - q_i q_i^T) d(t_i) = 0``, 3 independent equations per pose);
2. translation: ``v(t_i) = c_i v0*(t_i) xi(t_i)`` (3 equations per pose).

:func:`interpolate` solves them for one polynomial motion (Bernstein basis on
the parameter range, exact Gauss-Jordan for int/Fraction input, SVD for
floats); :func:`spline` for a piecewise rational motion (Jüttler-Wagner
"rational B-spline motions"), ``C^r`` as *homogeneous* polynomials, so that
:func:`RationalMotion.sweep` makes one NURBS with interior knots of
multiplicity ``m - r``; :func:`hermite` joins two poses with given angular
and linear velocities.

A pose is a 4x4 Cartesian matrix ``[[R, c], [0, 1]]`` (``x -> R x + c``,
always accepted), a ``(quaternion, translation)`` pair (scalar first, any
non-zero scale), a :class:`Pose`, or an object with ``Rotation.Q`` and
``Base`` (a FreeCAD Placement, read without importing FreeCAD).

>>> import RationalMotion as rm
>>> I = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
>>> Rz = [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 0], [0, 0, 0, 1]]   # quarter turn
>>> M = rm.design.interpolate([I, Rz], params=[0, 1])
>>> M.order, M.klass, M.exact
(2, 1, True)
>>> [float(x) for x in M.apply([0, 0, 0], 1)]
[1.0, 2.0, 0.0]
"""
from __future__ import annotations

import functools
import math
import numbers
from fractions import Fraction

import numpy as np

from .algebra.linalg import rref
from .algebra.polynomial import Poly, is_exact_number
from .motion import Motion, points_and_times
from .nurbs import NurbsCurve

__all__ = ["Pose", "interpolate", "spline", "hermite", "SplineMotion", "velocity",
           "default_params", "max_poses"]

_UNIT_DEN = 10 ** 6          # denominator bound of the rational near-unit quaternions


# =============================================================================
# poses
def _number(x, what):
    if isinstance(x, float):                       # the common case first (np.float64 too)
        if x - x == 0:
            return float(x)
        raise ValueError(f"{what}: {x!r} is not finite (NaN or inf); give finite numbers")
    if type(x) is int:
        return x
    if isinstance(x, bool):
        raise ValueError(f"{what}: got the boolean {x!r}; give a number")
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, numbers.Rational):
        return x if isinstance(x, (int, Fraction)) else Fraction(x)
    if isinstance(x, numbers.Real):
        x = float(x)
        if not math.isfinite(x):
            raise ValueError(f"{what}: {x!r} is not finite (NaN or inf); give finite numbers")
        return x
    raise ValueError(f"{what}: {x!r} is not a real number")


def _numbers(seq, n, what):
    try:
        items = list(np.asarray(seq, dtype=object).ravel()) if isinstance(seq, np.ndarray) \
            else list(seq)
    except TypeError:
        raise ValueError(f"{what}: expected {n} numbers, got {seq!r}") from None
    if len(items) != n:
        raise ValueError(f"{what}: expected {n} numbers, got {len(items)}")
    return [_number(x, what) for x in items]


def _projector_from_matrix(R):
    """``q q^T`` (unit q) of the rotation matrix R; rational in R (exact for exact R)."""
    tr = R[0][0] + R[1][1] + R[2][2]
    Q = [[None] * 4 for _ in range(4)]
    Q[0][0] = (1 + tr) / 4
    Q[1][1] = (1 + R[0][0] - R[1][1] - R[2][2]) / 4
    Q[2][2] = (1 - R[0][0] + R[1][1] - R[2][2]) / 4
    Q[3][3] = (1 - R[0][0] - R[1][1] + R[2][2]) / 4
    off = {(0, 1): R[2][1] - R[1][2], (0, 2): R[0][2] - R[2][0], (0, 3): R[1][0] - R[0][1],
           (1, 2): R[0][1] + R[1][0], (1, 3): R[0][2] + R[2][0], (2, 3): R[1][2] + R[2][1]}
    for (i, j), x in off.items():
        Q[i][j] = Q[j][i] = x / 4
    return Q


def _near_unit(q, exact):
    """A representative of the quaternion's line with |q| = 1 (floats) or a rational
    quaternion with |q| = 1 to about 1e-12 (exact input: the pose stays exact)."""
    n2 = sum(x * x for x in q)
    if not exact:
        n = math.sqrt(float(n2))
        return [float(x) / n for x in q]
    rho = Fraction(1 / math.sqrt(float(n2))).limit_denominator(_UNIT_DEN)
    if rho == 0:                                              # pragma: no cover
        rho = Fraction(1)
    return [Fraction(x) * rho for x in q]


class Pose:
    """A rigid pose ``x -> R x + c``: rotation quaternion (scalar first) and translation.

    The quaternion's scale and sign are free (``q`` and ``-2 q`` are one pose);
    int/Fraction data stay exact.  :meth:`from_matrix` reads ``[[R, c], [0, 1]]``.

    >>> P = Pose.from_matrix([[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 0], [0, 0, 0, 1]])
    >>> [round(float(x), 12) for x in P.matrix()[0]]
    [0.0, -1.0, 0.0, 1.0]
    """
    __slots__ = ("quaternion", "translation", "_projector")

    def __init__(self, quaternion, translation=(0, 0, 0)):
        q = _numbers(quaternion, 4, "Pose quaternion")
        c = _numbers(translation, 3, "Pose translation")
        if all(x == 0 for x in q):
            raise ValueError("Pose quaternion is zero; a rotation needs a non-zero "
                             "quaternion, e.g. (1, 0, 0, 0) for no rotation")
        self.quaternion = tuple(q)
        self.translation = tuple(c)
        n2 = sum(x * x for x in q)
        if all(is_exact_number(x) for x in q):
            n2 = Fraction(n2)
        self._projector = [[q[i] * q[j] / n2 for j in range(4)] for i in range(4)]

    @property
    def exact(self):
        return all(is_exact_number(x) for x in self.quaternion + self.translation)

    @classmethod
    def from_matrix(cls, M, what="pose"):
        """The pose of a 4x4 Cartesian matrix ``[[R, c], [0, 1]]`` (R a rotation)."""
        try:
            rows = [list(r) for r in (M.tolist() if isinstance(M, np.ndarray) else M)]
        except TypeError:
            raise ValueError(f"{what}: expected a 4x4 matrix [[R, c], [0, 1]], got "
                             f"{M!r}") from None
        if len(rows) != 4 or any(len(r) != 4 for r in rows):
            raise ValueError(f"{what}: expected a 4x4 matrix [[R, c], [0, 1]], got shape "
                             f"{np.shape(M)}")
        E = [[_number(x, what) for x in r] for r in rows]
        exact = all(is_exact_number(x) for r in E for x in r)
        if [float(x) for x in E[3]] != [0.0, 0.0, 0.0, 1.0] and (
                exact or max(abs(float(x) - y) for x, y in zip(E[3], (0, 0, 0, 1))) > 1e-12):
            raise ValueError(f"{what}: the last row must be (0, 0, 0, 1), got {E[3]}; the "
                             "matrix is not a rigid motion [[R, c], [0, 1]]")
        R = [r[:3] for r in E[:3]]
        c = [r[3] for r in E[:3]]
        RRt = [[sum(R[i][k] * R[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
        det = (R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1])
               - R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0])
               + R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]))
        if exact:
            orth = all(RRt[i][j] == (1 if i == j else 0) for i in range(3) for j in range(3))
            detok = det == 1
        else:
            orth = max(abs(float(RRt[i][j]) - (i == j)) for i in range(3) for j in range(3)) \
                <= 1e-9
            detok = abs(float(det) - 1) <= 1e-9
        if not orth:
            raise ValueError(f"{what}: R R^T != I (the 3x3 block is not orthogonal to 1e-9); "
                             "the matrix is not a rigid motion; orthonormalize R")
        if not detok:
            raise ValueError(f"{what}: det R = {float(det):.6g}, not +1: a reflection is not "
                             "a rigid motion")
        R = [[Fraction(x) if exact else float(x) for x in r] for r in R]
        Q = _projector_from_matrix(R)
        j = max(range(4), key=lambda i: Q[i][i])
        q = [Q[i][j] for i in range(4)]                        # q * q_j, rational in R
        return cls(_near_unit(q, exact), c)

    def rotation_matrix(self):
        """R (3x3 float) of ``x -> R x + c``."""
        q = np.array([float(x) for x in self.quaternion])
        return _rot(q[None, :])[0]

    def matrix(self):
        """The 4x4 Cartesian matrix ``[[R, c], [0, 1]]`` (floats)."""
        M = np.eye(4)
        M[:3, :3] = self.rotation_matrix()
        M[:3, 3] = [float(x) for x in self.translation]
        return M

    def __repr__(self):
        return f"Pose(quaternion={self.quaternion}, translation={self.translation})"


def _rot(q):
    """Rotation matrices U/xi of quaternions q (N, 4) (eq. 11)."""
    q0, q1, q2, q3 = q.T
    n2 = (q * q).sum(axis=1)
    R = np.empty((len(q), 3, 3))
    R[:, 0, 0] = q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3
    R[:, 1, 1] = q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3
    R[:, 2, 2] = q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3
    R[:, 0, 1] = 2 * (q1 * q2 - q0 * q3)
    R[:, 1, 0] = 2 * (q1 * q2 + q0 * q3)
    R[:, 0, 2] = 2 * (q1 * q3 + q0 * q2)
    R[:, 2, 0] = 2 * (q1 * q3 - q0 * q2)
    R[:, 1, 2] = 2 * (q2 * q3 - q0 * q1)
    R[:, 2, 1] = 2 * (q2 * q3 + q0 * q1)
    return R / n2[:, None, None]


def as_pose(p, what="pose"):
    """A :class:`Pose` from any accepted pose form (see the module docstring)."""
    if isinstance(p, Pose):
        return p
    if hasattr(p, "Rotation") and hasattr(p, "Base"):        # FreeCAD Placement
        x, y, z, w = p.Rotation.Q                               # FreeCAD: scalar last
        b = p.Base
        return Pose((w, x, y, z), (b.x, b.y, b.z))
    if isinstance(p, np.ndarray) and p.shape == (4, 4):
        return Pose.from_matrix(p, what)
    try:
        items = list(p)
    except TypeError:
        raise ValueError(f"{what}: expected a 4x4 matrix, a (quaternion, translation) pair "
                         f"or a Pose, got {p!r}") from None
    if len(items) == 4:
        return Pose.from_matrix(items, what)
    if len(items) == 2:
        return Pose(_numbers(items[0], 4, f"{what} quaternion"),
                    _numbers(items[1], 3, f"{what} translation"))
    raise ValueError(f"{what}: expected a 4x4 matrix [[R, c], [0, 1]], a (quaternion, "
                     f"translation) pair or a Pose, got {len(items)} entries")


def _prepare(poses, min_count=2):
    """Poses -> (list of Pose, q (sign-aligned near-unit quaternions), c, exact)."""
    try:
        plist = list(poses)
    except TypeError:
        raise ValueError(f"poses: expected a sequence of poses, got {poses!r}") from None
    if len(plist) < min_count:
        raise ValueError(f"need at least {min_count} poses, got {len(plist)}; a motion "
                         "through poses starts at one pose and ends at another")
    P = [as_pose(p, f"pose {i}") for i, p in enumerate(plist)]
    exact = all(p.exact for p in P)
    qs = [_near_unit(list(p.quaternion), exact) for p in P]
    for i in range(1, len(qs)):                 # q_i . q_{i+1} >= 0: the short way round
        if sum(a * b for a, b in zip(qs[i - 1], qs[i])) < 0:
            qs[i] = [-x for x in qs[i]]
    cs = [list(p.translation) for p in P]
    if not exact:
        cs = [[float(x) for x in c] for c in cs]
    return P, qs, cs, exact


def _model_size(cs):
    C = np.array(cs, dtype=float)
    s = float(np.max(np.linalg.norm(C - C.mean(axis=0), axis=1))) if len(C) else 0.0
    return s if s > 0 else 1.0


def _steps(qs, cs):
    """Per step: rotation angle + distance / model size (the default's measure)."""
    size = _model_size(cs)
    out = []
    for i in range(len(qs) - 1):
        a = np.array([float(x) for x in qs[i]])
        b = np.array([float(x) for x in qs[i + 1]])
        cosh = abs(a @ b) / (np.linalg.norm(a) * np.linalg.norm(b))
        ang = 2 * math.acos(min(1.0, cosh))
        dist = float(np.linalg.norm(np.array(cs[i + 1], float) - np.array(cs[i], float)))
        out.append(ang + dist / size)
    return out


def default_params(poses, closed=False, t_range=(0, 1)):
    """The default parameters: accumulated rotation angle plus travelled distance.

    Step ``i -> i+1`` counts ``angle(R_i^T R_{i+1}) + |c_{i+1} - c_i| / L`` (radians
    plus distance over the model size ``L``, the largest distance of a position
    from their centroid), each step at least 1/1000 of the mean step (near-equal
    poses keep distinct parameters); the sums are scaled to ``t_range``: ``[0, 1]``
    for splines, ``[-1, 1]`` for :func:`interpolate` (its monomial coefficients
    in t are best conditioned about 0: 7 random poses are hit to 1e-13 instead
    of 1e-9 on [0, 1]).  Closed
    motions add the step back to the first pose.  Exact (int/Fraction) poses get
    Fraction parameters.

    >>> [float(t) for t in default_params([((1, 0, 0, 0), (0, 0, 0)), ((1, 0, 0, 0), (1, 0, 0)),
    ...                                    ((1, 0, 0, 0), (3, 0, 0))])]
    [0.0, 0.3333333333333333, 1.0]
    """
    _, qs, cs, exact = _prepare(poses)
    if closed:
        qs = qs + [qs[0]]
        cs = cs + [cs[0]]
    return _default_params(qs, cs, exact, t_range)


def _default_params(qs, cs, exact, t_range=(0, 1)):
    st = _steps(qs, cs)
    mean = sum(st) / len(st)
    if mean == 0:
        st = [1.0] * len(st)
    else:
        st = [max(s, 1e-3 * mean) for s in st]
    acc = np.concatenate([[0.0], np.cumsum(st)])
    acc /= acc[-1]
    acc[-1] = 1.0
    a, b = t_range
    if exact:
        out = [Fraction(0)] + [Fraction(float(x)).limit_denominator(10 ** 9) for x in acc[1:]]
        out[-1] = Fraction(1)
        return [a + (b - a) * x for x in out]
    return [a + (b - a) * float(x) for x in acc]


def _check_params(params, n, exact, what="params"):
    try:
        ps = list(params)
    except TypeError:
        raise ValueError(f"{what}: expected a sequence of {n} increasing numbers, got "
                         f"{params!r}") from None
    if len(ps) != n:
        raise ValueError(f"{what}: expected {n} parameters (one per pose), got {len(ps)}")
    ps = [_number(t, what) for t in ps]
    for i in range(1, n):
        if not ps[i] > ps[i - 1]:
            kind = "repeated" if ps[i] == ps[i - 1] else "not increasing"
            raise ValueError(f"{what}: parameters {i - 1} and {i} ({ps[i - 1]}, {ps[i]}) are "
                             f"{kind}; give strictly increasing parameters, one per pose")
    if not all(is_exact_number(t) for t in ps):
        ps = [float(t) for t in ps]
    return ps


# =============================================================================
# linear algebra: exact (Fractions, Gauss-Jordan) or float (SVD)
def _is_exact_arr(a):
    return isinstance(a, np.ndarray) and a.dtype == object


def _affine(C, e, tol=1e-11):
    """All solutions ``x = x_p + Z y`` of ``C x = e`` (least squares for floats).

    Returns ``(x_p, Z, residual)``; exact for object arrays of Fractions.
    """
    n = C.shape[1]
    p = e.shape[1]
    if C.shape[0] == 0:
        zero = np.zeros((n, p), dtype=C.dtype)
        return zero, np.eye(n, dtype=C.dtype) if not _is_exact_arr(C) else \
            _eye_obj(n), 0.0
    if _is_exact_arr(C):
        A, piv = rref([list(C[i]) + list(e[i]) for i in range(C.shape[0])], pivot_columns=n)
        r, rows = len(piv), len(A)
        res = 0.0
        for i in range(r, rows):
            if any(x != 0 for x in A[i][n:]):
                res = math.inf
        xp = np.empty((n, p), dtype=object)
        xp[:] = Fraction(0)
        for i, c in enumerate(piv):
            xp[c] = A[i][n:]
        free = [c for c in range(n) if c not in piv]
        Z = np.empty((n, len(free)), dtype=object)
        Z[:] = Fraction(0)
        for j, f in enumerate(free):
            Z[f, j] = Fraction(1)
            for i, c in enumerate(piv):
                Z[c, j] = -A[i][f]
        return xp, Z, res
    return _affine_float(np.asarray(C, float), np.asarray(e, float), tol)


def _affine_float(C, e, tol):
    """Float ``C x = e``: LU for square, QR of C^T for wide full-rank systems, SVD
    otherwise (SVD is the slow path: multi-threaded BLAS under load)."""
    scale = np.linalg.norm(C, axis=1)
    scale[scale == 0] = 1
    Cs, es = C / scale[:, None], e / scale[:, None]
    m, n = Cs.shape
    enorm = max(float(np.max(np.abs(es))), 1e-300)
    if m == n:
        try:
            x = np.linalg.solve(Cs, es)
        except np.linalg.LinAlgError:
            x = None
        if x is not None and np.all(np.isfinite(x)) and \
                float(np.max(np.abs(x))) <= 1e8 * enorm * max(1.0, n):
            res = float(np.max(np.abs(Cs @ x - es))) / enorm
            if res <= 1e-10:
                return x, np.zeros((n, 0)), res
    elif m < n:
        Q, R = np.linalg.qr(Cs.T, mode="complete")
        dg = np.abs(np.diag(R[:m, :m]))
        if dg.min() > 1e3 * tol * dg.max():
            y = np.linalg.solve(R[:m, :m].T, es)
            x = Q[:, :m] @ y
            res = float(np.max(np.abs(Cs @ x - es))) / enorm
            return x, Q[:, m:].copy(), res
    U, sv, Vt = np.linalg.svd(Cs, full_matrices=True)
    rank = int(np.sum(sv > tol * max(sv[0], 1e-300))) if len(sv) else 0
    xp = Vt[:rank].T @ ((U[:, :rank].T @ es) / sv[:rank, None])
    res = float(np.max(np.abs(Cs @ xp - es))) / enorm
    return xp, Vt[rank:].T.copy(), res


def _zeros(n, p, exact):
    if exact:
        Z = np.empty((n, p), dtype=object)
        Z[:] = Fraction(0)
        return Z
    return np.zeros((n, p))


def _eye_obj(n):
    Z = np.empty((n, n), dtype=object)
    Z[:] = Fraction(0)
    for i in range(n):
        Z[i, i] = Fraction(1)
    return Z


def _minimize(xp, Z, G, h):
    """Minimize ``x^T G x - 2 h^T x`` (per column) over ``x = xp + Z y``."""
    if Z.shape[1] == 0:
        return xp, Z
    Gz = Z.T @ G @ Z
    rhs = Z.T @ (h - G @ xp)
    y, Z2, _ = _affine(Gz, rhs, tol=1e-12)
    return xp + Z @ y, Z @ Z2


# =============================================================================
# Bernstein helpers (local s in [0, 1]); arrays are float or object (Fractions)
def _comb(n, k):
    return math.comb(n, k) if 0 <= k <= n else 0


def _bern_row(p, s):
    """Values of the degree-p Bernstein basis at s (list)."""
    return [_comb(p, i) * s ** i * (1 - s) ** (p - i) for i in range(p + 1)]


def _deriv_row(p, l, end):
    """Coefficients of the l-th s-derivative at s=0 (end=0) or 1 (end=1) on the
    Bernstein coefficients of degree p (ints, without the factor p!/(p-l)!)."""
    row = [0] * (p + 1)
    if l > p:
        return row
    off = 0 if end == 0 else p - l
    for i in range(l + 1):
        row[off + i] = (-1) ** (l - i) * _comb(l, i)
    return row


def _ff(p, l):
    """Falling factorial p!/(p-l)!."""
    out = 1
    for i in range(l):
        out *= p - i
    return out


def _bern_mul(a, b):
    """Product of Bernstein polynomials along axis 1: a (n, p+1, ...) b (n, q+1, ...)."""
    p, q = a.shape[1] - 1, b.shape[1] - 1
    exact = _is_exact_arr(a) or _is_exact_arr(b)
    while a.ndim < b.ndim:
        a = a[..., None]
    while b.ndim < a.ndim:
        b = b[..., None]
    if not exact:
        W = _mul_tensor(p, q)
        a2 = np.broadcast_to(a, a.shape[:2] + np.broadcast_shapes(a.shape[2:], b.shape[2:]))
        b2 = np.broadcast_to(b, b.shape[:2] + a2.shape[2:])
        return np.einsum("ijl,ni...,nj...->nl...", W, a2, b2)
    shape = np.broadcast_shapes(a[:, 0].shape, b[:, 0].shape)
    out = np.zeros((shape[0], p + q + 1) + shape[1:], dtype=object if exact else float)
    if exact:
        out[:] = Fraction(0)
    for i, j, w, wf in _mul_weights(p, q):
        out[:, i + j] = out[:, i + j] + (a[:, i] * b[:, j]) * (w if exact else wf)
    return out


@functools.lru_cache(maxsize=256)
def _mul_tensor(p, q):
    W = np.zeros((p + 1, q + 1, p + q + 1))
    for i, j, w, wf in _mul_weights(p, q):
        W[i, j, i + j] = wf
    return W


@functools.lru_cache(maxsize=256)
def _mul_weights(p, q):
    out = []
    for i in range(p + 1):
        for j in range(q + 1):
            w = Fraction(_comb(p, i) * _comb(q, j), _comb(p + q, i + j))
            out.append((i, j, w, float(w)))
    return tuple(out)


def _bern_elevate(a, m):
    """Degree elevation along axis 1 to degree m."""
    p = a.shape[1] - 1
    while p < m:
        exact = _is_exact_arr(a)
        out = np.empty((a.shape[0], p + 2) + a.shape[2:], dtype=a.dtype)
        out[:, 0] = a[:, 0]
        out[:, p + 1] = a[:, p]
        for i in range(1, p + 1):
            f = Fraction(i, p + 1) if exact else i / (p + 1)
            out[:, i] = a[:, i - 1] * f + a[:, i] * (1 - f)
        a, p = out, p + 1
    return a


def _bern_to_mono(p):
    """Matrix T (p+1, p+1) with monomial coefficients = T @ Bernstein coefficients."""
    T = [[0] * (p + 1) for _ in range(p + 1)]
    for n in range(p + 1):
        for j in range(n + 1):
            T[n][j] = (-1) ** (n - j) * _comb(p, n) * _comb(n, j)
    return T


def _gram(p, l, h):
    """Gram matrix of the l-th t-derivatives of the degree-p Bernstein basis on a
    piece of length h: ``G[i, j] = int (b_i)^(l) (b_j)^(l) dt`` (exact rationals)."""
    base = _gram1(p, l)
    hf = Fraction(h) if is_exact_number(h) else None
    fac = hf ** (1 - 2 * l) if hf is not None else float(h) ** (1 - 2 * l)
    return [[x * fac for x in r] for r in base]


@functools.lru_cache(maxsize=256)
def _gram1(p, l):
    q = p - l
    if q < 0:
        return [[Fraction(0)] * (p + 1) for _ in range(p + 1)]
    # derivative map D: degree-p coefficients -> degree-q coefficients (times p!/q!)
    D = [[Fraction(0)] * (p + 1) for _ in range(q + 1)]
    for i in range(q + 1):
        for k in range(l + 1):
            D[i][i + k] += (-1) ** (l - k) * _comb(l, k) * _ff(p, l)
    g = [[Fraction(_comb(q, i) * _comb(q, j), _comb(2 * q, i + j) * (2 * q + 1))
          for j in range(q + 1)] for i in range(q + 1)]
    return tuple(tuple(sum(D[a][i] * g[a][b] * D[b][j] for a in range(q + 1)
                           for b in range(q + 1)) for j in range(p + 1)) for i in range(p + 1))


def _arr(rows, exact):
    if exact:
        A = np.empty((len(rows), len(rows[0]) if rows else 0), dtype=object)
        for i, r in enumerate(rows):
            A[i] = [Fraction(x) for x in r]
        return A
    return np.array(rows, dtype=float).reshape(len(rows), -1)


def _xi_bern(d):
    """Bernstein coefficients of xi = |d|^2 from d (n, k+1, 4)."""
    sq = [_bern_mul(d[:, :, a], d[:, :, a]) for a in range(4)]
    return sq[0] + sq[1] + sq[2] + sq[3]


def _matrix_bern(d, v):
    """Bernstein coefficients (n, m+1, 4, 4) of B(t) (eq. 22 with v0* = 1)."""
    exact = _is_exact_arr(d) or _is_exact_arr(v)
    k = d.shape[1] - 1
    m = max(2 * k, v.shape[1] - 1)
    P = {}
    for a in range(4):
        for b in range(a, 4):
            P[a, b] = _bern_elevate(_bern_mul(d[:, :, a], d[:, :, b]), m)
    n = d.shape[0]
    B = np.zeros((n, m + 1, 4, 4), dtype=object if exact else float)
    if exact:
        B[:] = Fraction(0)
    xi = P[0, 0] + P[1, 1] + P[2, 2] + P[3, 3]
    B[:, :, 0, 0] = xi
    B[:, :, 1:, 0] = _bern_elevate(v, m)
    s = P[0, 0] - P[1, 1] - P[2, 2] - P[3, 3]          # d0^2 - d.d
    for i in range(3):
        B[:, :, i + 1, i + 1] = s + 2 * P[i + 1, i + 1]
    B[:, :, 1, 2] = 2 * (P[1, 2] - P[0, 3])
    B[:, :, 2, 1] = 2 * (P[1, 2] + P[0, 3])
    B[:, :, 1, 3] = 2 * (P[1, 3] + P[0, 2])
    B[:, :, 3, 1] = 2 * (P[1, 3] - P[0, 2])
    B[:, :, 2, 3] = 2 * (P[2, 3] - P[0, 1])
    B[:, :, 3, 2] = 2 * (P[2, 3] + P[0, 1])
    return B


def _casteljau_split(c, s):
    """Split Bernstein coefficients c (p+1, ...) at s: (left, right)."""
    c = list(c)
    left, right = [c[0]], [c[-1]]
    while len(c) > 1:
        c = [a * (1 - s) + b * s for a, b in zip(c[:-1], c[1:])]
        left.append(c[0])
        right.append(c[-1])
    return left, right[::-1]


def _positive_on(xi, depth=12):
    """Is the Bernstein polynomial ``xi`` (coefficients) > 0 on [0, 1]?  Returns
    (True, None) once certified by positive coefficients on subintervals, else
    (False, (s, value)) where it fails."""
    stack = [(list(xi), 0.0, 1.0, 0)]
    scale = max(abs(float(x)) for x in xi) or 1.0
    while stack:
        c, a, b, lev = stack.pop()
        if all(x > 0 for x in c):
            continue
        vals = [float(c[0]), float(c[-1])]
        if min(vals) <= 1e-13 * scale or lev >= depth:
            s = a if vals[0] <= vals[1] else b
            return False, (s, min(vals) / scale)
        half = Fraction(1, 2) if is_exact_number(c[0]) else 0.5
        lft, rgt = _casteljau_split(c, half)
        stack += [(lft, a, (a + b) / 2, lev + 1), (rgt, (a + b) / 2, b, lev + 1)]
    return True, None


def _halfturn_error(i, j, cause):
    return ValueError(f"between poses {i} and {j} the rotation part d(t) {cause}, so "
                      "trajectories would pass through infinity (xi = 0); this happens "
                      f"where poses {i} and {j} differ by (nearly) a half-turn or the "
                      f"rotations swing back and forth: add a pose between poses {i} and {j} "
                      "or choose other parameters")


# =============================================================================
# single rational motion through N poses
def max_poses(klass):
    """How many general poses a rotation part of class ``k`` reaches: ``3N < 4(k+1)``.

    >>> [max_poses(k) for k in range(6)]
    [1, 2, 3, 5, 6, 7]
    """
    return (4 * klass + 3) // 3


def _min_class(n):
    return max(0, -(-(3 * n - 3) // 4))


def interpolate(poses, params=None, klass=None, order=None):
    """A rational motion ``B(t)`` (eq. 22) through the ``N`` poses at ``params``.

    Rotation (MATH.md §6, problem 1): ``d(t)`` of degree ``k`` (Bernstein basis on
    the parameter range) with ``(I - q_i q_i^T) d(t_i) = 0``.  The default class is
    the smallest with a solution, ``k = ceil((3N - 3)/4)`` for general poses
    (lower for special ones, e.g. poses sampled from a motion of lower class;
    higher where that solution reaches a pose only with ``|d(t_i)|^2 < 10^-4 max
    xi``, as near-equal neighbouring poses can force).
    Spare freedom (**fairness measure**): among all solutions, ``d(t_i)`` comes
    closest to the unit quaternions ``q_i`` (signs aligned so ``q_i . q_{i+1} >= 0``)
    in the least-squares sense ``sum |d(t_i) - q_i|^2``; any freedom left after that
    minimizes ``int |d''|^2 dt``, then ``int |d'|^2 dt``.
    Translation (problem 2): ``v0* = 1`` and ``v(t_i) = c_i xi(t_i)`` with ``deg v =
    N - 1`` (Lagrange); ``order`` ``m >= max(2k, N - 1)`` (the default is that
    minimum); a higher order spends the freedom of ``v`` on ``int |v''|^2 dt``.

    ``params`` default to :func:`default_params` on ``[-1, 1]``.  int/Fraction poses and
    parameters give an exact motion (a rational near-unit quaternion per pose).
    The result is an :class:`~RationalMotion.Motion` with extra attributes
    ``t_range`` and ``params``; ``xi > 0`` on ``t_range`` is certified by Bernstein
    coefficients (``v0* = 1``), else ValueError naming the poses.

    >>> M = interpolate([((1, 0, 0, 0), (0, 0, 0)), ((1, 0, 0, 1), (1, 0, 0)),
    ...                  ((0, 0, 0, 1), (1, 1, 0))], params=[0, 1, 2])
    >>> M.order, M.klass, M.exact
    (2, 1, True)
    """
    P, qs, cs, exact = _prepare(poses)
    N = len(P)
    if params is None:
        params = _default_params(qs, cs, exact, (-1, 1))
    ts = _check_params(params, N, exact)
    exact = exact and all(is_exact_number(t) for t in ts)
    if not exact:
        qs = [[float(x) for x in q] for q in qs]
        cs = [[float(x) for x in c] for c in cs]
        ts = [float(t) for t in ts]
    t0, t1 = ts[0], ts[-1]
    h = t1 - t0
    ss = [(t - t0) / h for t in ts]
    if exact:
        ss = [Fraction(s) for s in ss]
    if klass is not None:
        if isinstance(klass, bool) or not isinstance(klass, (int, np.integer)) or klass < 0:
            raise ValueError(f"klass must be an integer >= 0, got {klass!r}")
        classes = [int(klass)]
    else:
        kmin = _min_class(N)
        classes = list(range(0, kmin + 3))
    sol = None
    failure = None
    for k in classes:
        sol = _rotation_fit(P, qs, ss, k, exact)
        if sol is None:
            continue
        xi = _xi_bern(sol[None])[0]
        ok, where = _positive_on(list(xi))
        if ok and klass is None and not exact:
            # a default class must hit the poses robustly: |d(t_i)|^2 not tiny against
            # max xi (else the poses are reached only through cancellation)
            at = [float(sum(b * x for b, x in zip(_bern_row(2 * k, s_), xi))) for s_ in ss]
            if min(at) < 1e-4 * max(abs(float(x)) for x in xi):
                i = int(np.argmin(at))
                ok, where = False, (float(ss[i]), min(at))
        if ok:
            break
        s_ = where[0]
        i = max(0, min(N - 2, int(np.searchsorted(np.array(ss, float), s_, "right")) - 1))
        failure = _halfturn_error(i, i + 1, "vanishes (xi = 0)")
        sol = None
        if klass is not None:
            raise failure
    if sol is None:
        if failure is not None:
            raise failure
        k = classes[-1]
        need = _min_class(N)
        if klass is not None:
            raise ValueError(f"class {k} reaches at most {max_poses(k)} general poses; "
                             f"{N} poses need class >= {need} (give klass >= {need} or "
                             "leave klass=None)")
        raise ValueError(f"no rotation part of class <= {k} passes through these {N} "
                         "poses (degenerate data); check the poses")    # pragma: no cover
    D = sol                                           # (k+1, 4) Bernstein coefficients
    # translation
    nv = N - 1
    mmin = max(2 * k, nv)
    if order is not None:
        if isinstance(order, bool) or not isinstance(order, (int, np.integer)):
            raise ValueError(f"order must be an integer, got {order!r}")
        if order < 2 * k:
            raise ValueError(f"order m={order} is below 2k={2 * k} for class k={k}; "
                             f"choose order >= {2 * k}")
        if order < nv:
            raise ValueError(f"order {order} reaches at most {order + 1} poses with v0* = 1 "
                             f"(deg v <= m); {N} poses need order >= {nv}")
        m = int(order)
    else:
        m = mmin
    dv = nv if order is None else m
    xi_vals = [sum(x * y for x, y in zip(_bern_row(2 * k, s), xi)) for s in ss]
    rows = [_bern_row(dv, s) for s in ss]
    C = _arr(rows, exact)
    e = _arr([[c[j] * xv for j in range(3)] for c, xv in zip(cs, xi_vals)], exact)
    xp, Z, res = _affine(C, e)
    for l in (2, 1):
        if Z.shape[1]:
            G = _arr(_gram(dv, l, h), exact)
            xp, Z = _minimize(xp, Z, G, _zeros(G.shape[0], 3, exact))
    V = xp                                               # (dv+1, 3)
    M = Motion(d=[_to_t(D[:, a], t0, h, exact) for a in range(4)], v0=[1],
               v=[_to_t(V[:, a], t0, h, exact) for a in range(3)])
    M.t_range = (t0, t1)
    M.params = list(ts)
    return M


def _rotation_fit(P, qs, ss, k, exact):
    """Bernstein coefficients (k+1, 4) of d with d(s_i) || q_i, or None."""
    n = 4 * (k + 1)
    rows = []
    for p, q, s in zip(P, qs, ss):
        b = _bern_row(k, s)
        if exact:
            Q = p._projector
            comps = range(4)
        else:
            qf = np.array(q, float)
            Qc = np.linalg.qr(qf[:, None], mode="complete")[0][:, 1:]   # basis of q-perp
            for a in range(3):
                row = [0] * n
                for j in range(k + 1):
                    for c in range(4):
                        row[4 * j + c] = b[j] * Qc[c, a]
                rows.append(row)
            continue
        for a in comps:
            row = [0] * n
            for j in range(k + 1):
                for c in range(4):
                    row[4 * j + c] = b[j] * ((1 if a == c else 0) - Q[a][c])
            rows.append(row)
    C = _arr(rows, exact)
    xp, Z, res = _affine(C, C[:, :1] * 0, tol=1e-10)
    if Z.shape[1] == 0:
        return None
    # fairness: d(s_i) closest to q_i, then int |d''|^2, int |d'|^2
    E = []
    tgt = []
    for q, s in zip(qs, ss):
        b = _bern_row(k, s)
        for a in range(4):
            row = [0] * n
            for j in range(k + 1):
                row[4 * j + a] = b[j]
            E.append(row)
            tgt.append([q[a]])
    E = _arr(E, exact)
    tgt = _arr(tgt, exact)
    x, Z = _minimize(xp, Z, E.T @ E, E.T @ tgt)
    for l in (2, 1):
        if Z.shape[1] and k >= l:
            g = _gram(k, l, 1)
            G = _arr([[g[i // 4][j // 4] if i % 4 == j % 4 else 0 for j in range(n)]
                      for i in range(n)], exact)
            x, Z = _minimize(x, Z, G, G[:, :1] * 0)
    D = x[:, 0].reshape(k + 1, 4)
    # every pose reached: d(s_i) != 0 and parallel to q_i
    vals = [np.array([sum(b * D[j, a] for j, b in enumerate(_bern_row(k, s)))
                      for a in range(4)]) for s in ss]
    if exact:
        if any(all(x == 0 for x in v) for v in vals):
            return None
        return D
    big = max(float(np.linalg.norm(v.astype(float))) for v in vals)
    if big == 0 or min(float(np.linalg.norm(v.astype(float))) for v in vals) < 1e-7 * big:
        return None
    R = _rot(np.array([v.astype(float) for v in vals]))
    Rq = _rot(np.array(qs, float))
    if np.max(np.abs(R - Rq)) > 1e-11:
        return None
    return D.astype(float)


def _to_t(b, t0, h, exact):
    """Bernstein coefficients on [t0, t0 + h] -> monomial coefficients in t."""
    p = len(b) - 1
    T = _bern_to_mono(p)
    mono_s = [sum(Fraction(T[n][j]) * Fraction(b[j]) for j in range(p + 1))
              for n in range(p + 1)]
    poly = Poly(mono_s).compose_affine(-Fraction(t0) / Fraction(h), 1 / Fraction(h))
    c = list(poly.coeffs)
    return c if exact else [float(x) for x in c]


# =============================================================================
# spline motions
def _spline_fit(breaks, Y, k, r, closed, sigma, ends, exact):
    """Scalar-basis spline of degree k, C^r at the breaks, through the values Y.

    ``Y`` (n+1, dim); ``ends`` None or (Y'(t0), Y'(tn)) (t-derivatives).
    Returns Bernstein coefficients (n, k+1, dim).  Open splines with
    ``k = r + 1`` use not-a-knot end conditions (the pieces next to the first and
    last joints are one polynomial); any freedom left minimizes
    ``int |y^(l)|^2 dt`` for l = r+1, r, ..., 1 in turn.
    """
    n = len(breaks) - 1
    dim = len(Y[0])
    nx = n * (k + 1)
    hs = [breaks[j + 1] - breaks[j] for j in range(n)]
    rows, rhs = [], []
    zero = [0] * dim

    def idx(j, i):
        return j * (k + 1) + i

    for j in range(n):                         # interpolation at both piece ends
        row = [0] * nx
        row[idx(j, 0)] = 1
        rows.append(row)
        rhs.append(list(Y[j]))
        row = [0] * nx
        row[idx(j, k)] = 1
        rows.append(row)
        rhs.append(list(Y[j + 1]))

    def jump(jl, jr, l, sg=1):
        """l-th t-derivative at the end of piece jl minus sg times at the start of jr,
        scaled by (h_l h_r)^l / (h_l^l + h_r^l) / ff for balance."""
        row = [0] * nx
        a = _deriv_row(k, l, 1)
        b = _deriv_row(k, l, 0)
        hl, hr = hs[jl], hs[jr]
        wl = hr ** l / (hl ** l + hr ** l)
        wr = hl ** l / (hl ** l + hr ** l)
        for i in range(k + 1):
            row[idx(jl, i)] += a[i] * wl
            row[idx(jr, i)] -= sg * b[i] * wr
        return row

    joints = [(j - 1, j, 1) for j in range(1, n)]
    if closed:
        joints.append((n - 1, 0, sigma))
    for jl, jr, sg in joints:
        for l in range(1, r + 1):
            rows.append(jump(jl, jr, l, sg))
            rhs.append(zero)
    nclamp = 0
    if ends is not None:
        for end, (j, e) in enumerate(((0, 0), (n - 1, 1))):
            row = [0] * nx
            dr = _deriv_row(k, 1, e)
            for i in range(k + 1):
                row[idx(j, i)] = dr[i] * k
            rows.append(row)
            rhs.append([x * hs[j] for x in ends[end]])
        nclamp = 2
    if not closed and k == r + 1:
        free = r - nclamp
        order = []
        lo, hi = 1, n - 1
        while lo <= hi and len(order) < free:
            order.append(lo)
            if hi != lo and len(order) < free:
                order.append(hi)
            lo, hi = lo + 1, hi - 1
        for j in order:
            rows.append(jump(j - 1, j, k))
            rhs.append(zero)
    C = _arr(rows, exact)
    e = _arr(rhs, exact)
    xp, Z, res = _affine(C, e)
    if res > 1e-8:
        raise ValueError(f"the spline conditions (degree {k}, C^{r}"
                         + (", end velocities" if ends is not None else "") +
                         ") have no solution; with end velocities use continuity >= 2 or a "
                         "higher degree")
    for l in range(min(r + 1, k), 0, -1):
        if Z.shape[1] == 0:
            break
        G = np.zeros((nx, nx), dtype=object if exact else float)
        if exact:
            G[:] = Fraction(0)
        for j in range(n):
            g = _arr(_gram(k, l, hs[j]), exact)
            sl = slice(idx(j, 0), idx(j, k) + 1)
            G[sl, sl] = G[sl, sl] + g
        xp, Z = _minimize(xp, Z, G, _zeros(nx, dim, exact))
    return xp.reshape(n, k + 1, dim)


def _hermite_reduce(g, m, r, exact):
    """Degree-m Bernstein polys matching g (n, p+1, dim) in s-derivatives 0..r at both
    ends and in value at 2(k - r) - 1 interior points (m = 2k)."""
    p = g.shape[1] - 1
    if p <= m:
        return _bern_elevate(g, m)
    T = _hermite_matrix(m, p, r, exact)
    return np.einsum("ij,nj...->ni...", T, g) if not exact else \
        np.stack([np.tensordot(T, g[i], axes=([1], [0])) for i in range(g.shape[0])])


@functools.lru_cache(maxsize=64)
def _hermite_matrix(m, p, r, exact):
    nint = m + 1 - 2 * (r + 1)
    pts = [Fraction(i, nint + 1) for i in range(1, nint + 1)]
    H, F = [], []
    for l in range(r + 1):
        for end in (0, 1):
            H.append([x * _ff(m, l) for x in _deriv_row(m, l, end)])
            F.append([x * _ff(p, l) for x in _deriv_row(p, l, end)])
    for s in pts:
        H.append(_bern_row(m, s))
        F.append(_bern_row(p, s))
    Ha = _arr(H, True)
    Fa = _arr(F, True)
    T, _, _ = _affine(Ha, Fa)                         # exact (m+1, p+1)
    return T if exact else T.astype(float)


def spline(poses, params=None, degree=None, continuity=2, closed=False, end_velocities=None):
    """A rational spline motion through the poses, ``C^r`` as homogeneous polynomials.

    Jüttler-Wagner spline motions (MATH.md §6): the rotation part ``d`` is a
    spline of degree ``k = degree`` (default ``continuity + 1``) and continuity
    ``C^r`` through the unit quaternions ``q_i`` (signs aligned), with
    not-a-knot end conditions; ``v0* = 1``; ``v`` is a spline of degree
    ``m = 2k`` and continuity ``C^r`` with ``v(t_i) = c_i xi(t_i)``.  Its spare
    freedom follows the ``C^r`` spline ``c~`` of the same kind through the
    positions: on every piece ``v`` matches ``xi c~`` in the derivatives 0..r at
    both ends and in value at ``2(k - r) - 1`` interior points.  Then ``B(t)``
    is ``C^r`` of order ``m = 2k`` and class ``k``; :func:`RationalMotion.sweep`
    gives one NURBS with interior knots of multiplicity ``m - r``.  Continuity 2
    (the default) is a cubic ``d`` and order 6, approximation order 4.

    ``closed=True`` returns to the first pose at an extra last parameter with
    the same continuity (``d`` periodic or anti-periodic, ``B`` periodic).
    ``end_velocities=((omega0, u0), (omega1, u1))`` clamps the ends: angular
    velocity (fixed frame) and velocity of the moving origin, per unit t
    (needs continuity >= 2 or a higher degree; replaces not-a-knot).

    ``params``: N increasing values (N + 1 with ``closed``; the last is the
    return to the first pose); default :func:`default_params`.

    >>> I = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    >>> poses = [I, ((1, 0, 0, 1), (1, 0, 0)), ((0, 0, 0, 1), (1, 1, 0)), ((0, 1, 0, 0), (0, 1, 1))]
    >>> S = spline(poses)
    >>> S.order, S.klass, S.continuity, len(S.pieces)
    (6, 3, 2, 3)
    """
    if isinstance(continuity, bool) or not isinstance(continuity, (int, np.integer)) or \
            continuity < 0:
        raise ValueError(f"continuity must be an integer >= 0, got {continuity!r}")
    r = int(continuity)
    if degree is None:
        k = r + 1
    else:
        if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)):
            raise ValueError(f"degree must be an integer, got {degree!r}")
        k = int(degree)
        if k < r + 1:
            raise ValueError(f"degree k={k} of the rotation spline cannot be C^{r} at "
                             f"its joints; choose degree >= {r + 1} (or continuity <= "
                             f"{k - 1})")
    P, qs, cs, exact = _prepare(poses)
    if closed:
        if len(P) >= 3 and _same_pose(P[0], P[-1]):
            P, qs, cs = P[:-1], qs[:-1], cs[:-1]
        if len(P) < 2:
            raise ValueError("a closed spline needs at least 2 distinct poses")
        dot = sum(a * b for a, b in zip(qs[-1], qs[0]))
        sigma = -1 if dot < 0 else 1
        qs = qs + [[sigma * x for x in qs[0]]]
        cs = cs + [list(cs[0])]
    else:
        sigma = 1
    N = len(P)
    npar = N + 1 if closed else N
    if params is None:
        params = _default_params(qs, cs, exact)
    ts = _check_params(params, npar, exact)
    exact = exact and all(is_exact_number(t) for t in ts)
    ends_d = ends_c = None
    if end_velocities is not None:
        if closed:
            raise ValueError("end_velocities: a closed spline has no ends")
        try:
            (w0, u0), (w1, u1) = end_velocities
        except (TypeError, ValueError):
            raise ValueError("end_velocities: expected ((omega0, u0), (omega1, u1)), "
                             "angular and linear velocity at both ends") from None
        w0, u0, w1, u1 = (_numbers(x, 3, "end_velocities") for x in (w0, u0, w1, u1))
        ex = exact and all(is_exact_number(x) for x in w0 + u0 + w1 + u1)
        exact = ex
        ends_d = (_half_omega_q(w0, qs[0]), _half_omega_q(w1, qs[-1]))
        ends_c = (u0, u1)
    if not exact:
        qs = [[float(x) for x in q] for q in qs]
        cs = [[float(x) for x in c] for c in cs]
        ts = [float(t) for t in ts]
        if ends_d is not None:
            ends_d = tuple([float(x) for x in e] for e in ends_d)
            ends_c = tuple([float(x) for x in e] for e in ends_c)
    d = _spline_fit(ts, qs, k, r, closed, sigma, ends_d, exact)
    ct = _spline_fit(ts, cs, k, r, closed, 1, ends_c, exact)
    xi = _xi_bern(d)
    for j in range(d.shape[0]):
        ok, where = _positive_on(list(xi[j]))
        if not ok:
            jj = (j + 1) % N if closed else j + 1
            raise _halfturn_error(j, jj, "nearly vanishes (xi / max xi = "
                                  f"{where[1]:.2g})")
    g = _bern_mul(xi, ct)                               # xi * c~, degree 3k
    v = _hermite_reduce(g, 2 * k, r, exact)
    return SplineMotion._from_bernstein(ts, d, v, r, closed=closed, poses=P, exact=exact)


def _half_omega_q(w, q):
    """d'(t0) = (1/2) omega q: angular velocity omega (fixed frame) at a unit q."""
    o = [0] + list(w)
    prod = _qmul(o, q)
    half = Fraction(1, 2) if all(is_exact_number(x) for x in prod) else 0.5
    return [x * half for x in prod]


def _qmul(a, b):
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return [a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0]


def _same_pose(a, b):
    Ra, Rb = a.rotation_matrix(), b.rotation_matrix()
    ca = np.array([float(x) for x in a.translation])
    cb = np.array([float(x) for x in b.translation])
    return np.max(np.abs(Ra - Rb)) <= 1e-12 and \
        np.max(np.abs(ca - cb)) <= 1e-12 * max(1.0, np.max(np.abs(ca)))


def hermite(pose0, pose1, velocity0=((0, 0, 0), (0, 0, 0)), velocity1=((0, 0, 0), (0, 0, 0)),
            t_range=(0, 1)):
    """A rational motion from ``pose0`` to ``pose1`` with given end velocities.

    ``velocity0 = (omega0, u0)``: angular velocity (fixed frame) and velocity of
    the moving origin at ``t0`` (per unit t), likewise ``velocity1`` at ``t1``.
    Rotation: the cubic Hermite ``d`` with ``d(t_e) = q_e``, ``d'(t_e) = omega_e q_e / 2``
    (then ``2 Vec(d' ~d) / xi = omega``); translation: ``v`` of degree 6 matching
    ``xi c~`` (``c~`` the cubic Hermite of the positions) to second order at
    both ends and at the midpoint.  Order 6, class 3 (a G1/C1 joint for joining
    motions; the quartic G1 Hermite motions of the literature match only
    directions).  Use :func:`velocity` to read the velocities of a motion's end.

    >>> I = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    >>> M = hermite(I, ((1, 0, 0, 1), (1, 0, 0)), ((0, 0, 1), (1, 0, 0)), ((0, 0, 1), (0, 1, 0)))
    >>> M.order, M.klass
    (6, 3)
    >>> [round(float(x), 12) for x in velocity(M, 0)[0]]
    [0.0, 0.0, 1.0]
    """
    S = spline([pose0, pose1], params=list(t_range), continuity=2,
               end_velocities=(velocity0, velocity1))
    t0, t1 = S.t_range
    h = t1 - t0
    d, v = S._d[0], S._v[0]
    M = Motion(d=[_to_t(d[:, a], t0, h, S.exact) for a in range(4)], v0=[1],
               v=[_to_t(v[:, a], t0, h, S.exact) for a in range(3)])
    M.t_range = (t0, t1)
    M.params = [t0, t1]
    return M


def velocity(motion, t):
    """``(omega, u)`` at ``t``: angular velocity (fixed frame) and velocity of the
    image of the origin, per unit t, from ``B`` and ``B'`` (eq. 22).

    ``R = A / w``, ``c = v / w`` for ``B = [[w, 0], [v, A]]``; ``omega`` is the axial
    vector of ``R' R^T``.  Works for a Motion and a :class:`SplineMotion`.
    """
    if isinstance(motion, SplineMotion):
        B = motion.matrix(t)
        dB = motion.matrix(t, derivative=1)
    else:
        polys = motion.matrix_polynomials()
        tf = float(t)
        B = np.array([[float(p(tf)) for p in row] for row in polys])
        dB = np.array([[float(p.deriv()(tf)) for p in row] for row in polys])
    w, dw = B[0, 0], dB[0, 0]
    R = B[1:, 1:] / w
    dR = (dB[1:, 1:] * w - B[1:, 1:] * dw) / w ** 2
    du = (dB[1:, 0] * w - B[1:, 0] * dw) / w ** 2
    Om = dR @ R.T
    return np.array([Om[2, 1] - Om[1, 2], Om[0, 2] - Om[2, 0], Om[1, 0] - Om[0, 1]]) / 2, du


class SplineMotion:
    """A piecewise rational motion ``B(t)`` (eq. 22 on every piece), ``C^r`` as
    homogeneous polynomials (Jüttler-Wagner rational B-spline motion).

    Built by :func:`spline` (or :func:`RationalMotion.motions.screw`).  It offers
    what :class:`~RationalMotion.Motion` offers on its range ``t_range``:
    :meth:`matrix`, :meth:`apply`, :meth:`apply_grid`, :meth:`pose`,
    :meth:`trajectory`, ``order`` (m), ``klass`` (k), :meth:`points_at_infinity`,
    plus ``pieces`` (``(t0, t1, Motion)`` with the Motion in the local parameter
    ``s = (t - t0)/(t1 - t0)`` in [0, 1]), ``params`` (the joints), ``continuity``
    (r), ``closed`` and :meth:`bspline_matrices` (the hook of
    :func:`RationalMotion.sweep`: one surface, interior knots of multiplicity
    ``m - r``).  Every piece has ``v0* = 1`` and ``xi > 0`` (certified by
    Bernstein coefficients), so no trajectory passes through infinity on the range.
    """

    def __init__(self):                                 # use spline() or _from_bernstein
        raise TypeError("SplineMotion is built by RationalMotion.design.spline(...) or "
                        "RationalMotion.motions.screw(...)")

    @classmethod
    def _from_bernstein(cls, breaks, d, v, r, closed=False, poses=None, exact=False):
        self = object.__new__(cls)
        self.params = list(breaks)
        self.t_range = (breaks[0], breaks[-1])
        self._d = d
        self._v = v
        self.klass = d.shape[1] - 1
        self._B = _matrix_bern(d, v)
        self.order = self._B.shape[1] - 1
        self.continuity = r
        self.closed = closed
        self.poses = poses
        self.exact = exact
        self._pieces = None
        self._Bf = self._B.astype(float)
        self._bf = np.array([float(b) for b in breaks])
        return self

    def __repr__(self):
        return (f"SplineMotion(order={self.order}, klass={self.klass}, "
                f"continuity={self.continuity}, pieces={len(self.params) - 1}, "
                f"t_range=({float(self.t_range[0])}, {float(self.t_range[1])}), "
                f"closed={self.closed})")

    @property
    def pieces(self):
        """``[(t0, t1, Motion), ...]``; each Motion in the local s = (t - t0)/(t1 - t0)."""
        if self._pieces is None:
            out = []
            for j in range(len(self.params) - 1):
                d = [_to_t(self._d[j][:, a], 0, 1, self.exact) for a in range(4)]
                v = [_to_t(self._v[j][:, a], 0, 1, self.exact) for a in range(3)]
                out.append((self.params[j], self.params[j + 1], Motion(d=d, v0=[1], v=v)))
            self._pieces = out
        return list(self._pieces)

    def _locate(self, t):
        ta = np.asarray(t, dtype=float)
        if not np.all(np.isfinite(ta)):
            raise ValueError("t contains NaN or inf")
        lo, hi = self._bf[0], self._bf[-1]
        span = hi - lo
        if self.closed:
            ta = lo + np.mod(ta - lo, span)
        elif np.any(ta < lo - 1e-12 * span) or np.any(ta > hi + 1e-12 * span):
            raise ValueError(f"t outside the spline's range t_range = [{lo}, {hi}]")
        j = np.clip(np.searchsorted(self._bf, ta, side="right") - 1, 0, len(self._bf) - 2)
        h = self._bf[j + 1] - self._bf[j]
        return ta, j, (ta - self._bf[j]) / h, h

    def matrix(self, t, derivative=0):
        """``B(t)``: (4, 4) for a scalar t, (N, 4, 4) for N values; ``derivative=j``
        gives the j-th t-derivative (within a piece; at a joint the right piece)."""
        scalar = np.ndim(t) == 0
        ta, j, s, h = self._locate(np.atleast_1d(t))
        C = self._Bf[j]                                  # (N, m+1, 4, 4) Bernstein
        m = self.order
        if derivative:
            for i in range(derivative):
                C = (C[:, 1:] - C[:, :-1]) * (m - i)
            C = C / (h ** derivative)[:, None, None, None]
            if C.shape[1] == 0:
                out = np.zeros((len(ta), 4, 4))
                return out[0] if scalar else out
        s4 = s[:, None, None, None]
        while C.shape[1] > 1:                            # de Casteljau (stable)
            C = C[:, :-1] * (1 - s4) + C[:, 1:] * s4
        out = C[:, 0]
        return out[0] if scalar else out

    def apply(self, points, t):
        """Images of Cartesian ``points`` (N, 3) or (3,) at ``t`` (scalar or N values)."""
        P2, ta, single = points_and_times(points, t)
        B = self.matrix(np.atleast_1d(ta))              # (T, 4, 4)
        H = B[:, :, 0][:, None] + np.einsum("tij,nj->tni", B[:, :, 1:], P2)
        if ta.ndim == 0:
            X = H[0, :, 1:] / H[0, :, :1]
            return X[0] if single else X
        if len(P2) == 1:
            X = H[:, 0, 1:] / H[:, 0, :1]
        else:
            idx = np.arange(len(ta))
            X = H[idx, idx, 1:] / H[idx, idx, :1]
        return X

    def apply_grid(self, points, t):
        """All points at all parameters: (len(t), N, 3)."""
        P = np.asarray(points, dtype=float)
        if P.ndim != 2 or P.shape[1] != 3:
            raise ValueError(f"apply_grid: points must have shape (N, 3), got {P.shape}")
        B = self.matrix(np.atleast_1d(np.asarray(t, dtype=float)))
        H = B[:, None, :, 0] + np.einsum("tij,nj->tni", B[:, :, 1:], P)
        return H[..., 1:] / H[..., :1]

    def pose(self, t):
        """``(R, tr)`` with ``x -> R x + tr`` at the scalar t."""
        B = self.matrix(float(t))
        return B[1:, 1:] / B[0, 0], B[1:, 0] / B[0, 0]

    def points_at_infinity(self):
        """``[]``: every piece has ``v0* = 1`` and certified ``xi > 0``, so no trajectory
        passes through infinity on ``t_range`` (a piece with ``deg v > 2k``, as in a
        screw motion, has its ``m - 2k`` points at infinity at ``t = inf`` of its
        polynomial extension, outside the range)."""
        return []

    # -- B-spline form (the hook of RationalMotion.sweep) ------------------------
    def _check_sub(self, t_range):
        if t_range is None:
            return self.t_range
        from .nurbs import check_range
        a, b = check_range(t_range)
        lo, hi = self.t_range
        span = float(hi) - float(lo)
        if float(a) < float(lo) - 1e-12 * span or float(b) > float(hi) + 1e-12 * span:
            raise ValueError(f"t_range ({float(a)}, {float(b)}) leaves the spline's range "
                             f"[{float(lo)}, {float(hi)}]")
        if not (is_exact_number(a) and is_exact_number(b) and self.exact):
            a, b = max(float(a), float(lo)), min(float(b), float(hi))
        return a, b

    def _knots(self, a, b, extra=()):
        m, mu = self.order, self.order - self.continuity
        inner = sorted(set([x for x in self.params if a < x < b] + list(extra)),
                       key=float)
        return [a] * (m + 1) + [x for x in inner for _ in range(mu)] + [b] * (m + 1)

    def bspline_matrices(self, t_range=None, full=False):
        """``(m, knots_u, mats)``: ``B(t)`` as a B-spline of degree m in t.

        ``knots_u`` is the full clamped knot vector on ``t_range`` (default the
        whole range), interior knots at the joints with multiplicity ``m - r``;
        ``mats`` are the 4x4 control matrices (blossoms of the pieces, exact for
        exact data), every ``(B_i)_00 > 0`` (knots of multiplicity ``m - r`` are
        added where a control weight would not be positive).  ``full=True``
        (the whole real line) is not defined for a spline motion.
        """
        if full:
            raise ValueError("full=True: a spline motion is defined on its t_range "
                             f"[{float(self.t_range[0])}, {float(self.t_range[1])}] only; "
                             "leave full=False (t_range=None sweeps the whole range)")
        a, b = self._check_sub(t_range)
        extra = []
        for _ in range(30):
            knots = self._knots(a, b, extra)
            mats = self._blossoms(knots)
            w = [mats[i][0, 0] for i in range(len(mats))]
            bad = [i for i, x in enumerate(w) if not x > 0]
            if not bad:
                break
            m = self.order
            new = set()
            for i in bad:
                lo_, hi_ = knots[i], knots[i + m + 1]
                inner = sorted(set(x for x in knots[i:i + m + 2]), key=float)
                for x, y in zip(inner[:-1], inner[1:]):
                    new.add((x + y) / 2 if not (is_exact_number(x) and is_exact_number(y))
                            else Fraction(x + y, 2))
                del lo_, hi_
            extra += sorted(new, key=float)
        else:                                                     # pragma: no cover
            raise ValueError("bspline_matrices: control weights stay non-positive")
        if self.exact and all(is_exact_number(x) for x in knots):
            out = [[[mats[i][r_, c] for c in range(4)] for r_ in range(4)]
                   for i in range(len(mats))]
        else:
            out = [np.asarray(M_, dtype=float) for M_ in mats]
        return self.order, [float(x) for x in knots], out

    def _blossoms(self, knots):
        """Control matrices of the B-spline on ``knots`` by blossoming the pieces."""
        m = self.order
        ncp = len(knots) - m - 1
        exact = self.exact and all(is_exact_number(x) for x in knots)
        B = self._B if exact else self._B.astype(float)
        br = self.params if exact else [float(x) for x in self.params]
        brf = np.array([float(x) for x in self.params])
        kn = knots if exact else [float(x) for x in knots]
        knf = np.array([float(x) for x in knots])
        pidx = []
        for j in range(ncp):
            # an interval [k_l, k_{l+1}] of the support (j <= l <= j + m), non-empty
            cands = [l for l in range(j, j + m + 1) if knf[l] < knf[l + 1]]
            l = cands[len(cands) // 2]
            mid = (knf[l] + knf[l + 1]) / 2
            pidx.append(int(np.clip(np.searchsorted(brf, mid, side="right") - 1, 0,
                                    len(brf) - 2)))
        if not exact:
            pi = np.array(pidx)
            t0 = brf[pi]
            h = brf[pi + 1] - t0
            C = self._Bf[pi]                                    # (ncp, m+1, 4, 4)
            for i in range(1, m + 1):
                s = ((knf[np.arange(ncp) + i] - t0) / h)[:, None, None, None]
                C = C[:, :-1] * (1 - s) + C[:, 1:] * s
            return list(C[:, 0])
        out = []
        for j, p in enumerate(pidx):
            t0, h = br[p], br[p + 1] - br[p]
            args = [(kn[j + i] - t0) / h for i in range(1, m + 1)]
            c = [B[p, i] for i in range(m + 1)]
            for s in args:
                c = [x * (1 - s) + y * s for x, y in zip(c[:-1], c[1:])]
            out.append(c[0])
        return out

    def trajectory(self, point, t_range=None, full=False):
        """The trajectory of ``point`` as one :class:`NurbsCurve` of degree m, interior
        knots of multiplicity ``m - r``, ``u = t``."""
        p = [float(x) for x in point] if not self.exact else list(point)
        if len(p) != 3:
            raise ValueError(f"point must be 3 Cartesian coordinates, got {point!r}")
        m, knots, mats = self.bspline_matrices(t_range, full)
        hom = [1] + p
        H = [[sum(M_[r_][c] * hom[c] for c in range(4)) for r_ in range(4)] for M_ in mats]
        Hf = np.array([[float(x) for x in h] for h in H])
        exact_h = [tuple(h) for h in H] if all(is_exact_number(x) for h in H for x in h) \
            else None
        return NurbsCurve(m, knots, Hf[:, 1:] / Hf[:, :1], Hf[:, 0], exact_homogeneous=exact_h)
