"""Pole configurations of planar equiform (similarity) motions.

After W. Wunderlich, *Polkonfigurationen in der aequiformen Kinematik*,
Aplikace matematiky 32 (1987) 290-300 (seed ``002``; MATH.md section 5).
Equation numbers ``(1.1)`` ... ``(5.4)`` refer to that paper.

Conventions
-----------
* Points of the plane are complex numbers ``z = x + i y``; a trajectory is
  drawn in the plane ``z = 0`` of 3-space.
* A motion is ``z = a(t) z' + b(t)`` (1.1): ``z'`` are coordinates in the
  moving system, ``z`` in the fixed one.  To be closed under inversion and
  relative motion, :class:`EquiformMotion` holds *rational* ``a, b`` with a
  common complex denominator: ``z = (A(t) z' + B(t)) / D(t)``.  A polynomial
  motion has ``D = 1``.  Polynomials are coefficient lists, lowest degree
  first; int and Fraction coefficients stay exact (Python has no exact complex
  type, so complex coefficients are floats; their real and imaginary parts are
  kept apart so that real exact coefficients stay exact).
* The instantaneous state of a motion is its spiral constant ``c = a'/a``
  (2.3) and pole ``p`` (2.2).  The velocity field of the moving system is
  ``c (z - p)``.  It is convenient to write it as ``c z - w`` with
  ``w = c p``; the fixed frame then is the system with ``c = w = 0``.

Pole plan index convention
--------------------------
``PolePlan(motions, t)`` numbers the systems ``0 .. n-1``: ``0`` is the fixed
frame, ``k >= 1`` is the moving system of ``motions[k-1]``.  All keys are
tuples in increasing order.  Every element is given in fixed-frame
coordinates at time ``t``.

Relations between systems none of which is the fixed frame use the relative
motions: for an observer in system ``o`` the velocity of the point of
system ``k`` at ``z``, drawn in the fixed frame (i.e. ``a_o(t)`` times its
velocity in ``o``'s coordinates, a similarity of the whole picture), is
``(c_k - c_o)(z - p_ko)``.  So the formulas of sections 3 and 5, written for
an observer in the fixed frame, apply with

    (c1, p1) = (c_a - c_o, p_ao),   (c2, p2) = (c_b - c_o, p_bo)   [3.2-3.7]

and with the three non-observer systems of a quadruple for (5.4).  For a
triple ``(i, j, k)`` the observer is ``o = i`` (the fixed frame whenever it
takes part, which is exactly the paper's setting) and ``a, b = j, k``.  For a
quadruple, (5.4) is evaluated for each of the four possible observers and the
best-conditioned one is used (Satz 2: the result does not depend on it).
Formula (4.7) is already symmetric: it is used with ``c_0 = w_0 = 0``.

Degenerate cases (all decided with the relative tolerance ``rtol``)
------------------------------------------------------------------
* ``a(t)`` constant, or ``a`` or the denominator identically zero:
  ValueError when the motion is built (no spiral constant, no pole).
* ``a'(t) = 0`` or ``a(t) = 0`` at the requested ``t``: ValueError.
* Two systems with equal spiral constants (relative motion is a translation,
  the relative pole is at infinity), in particular equal systems: ValueError
  when the plan is built.
* Coincident relative poles of a triple (then all three coincide and the
  three-pole circle is undetermined): ValueError when the plan is built.
* ``sigma1 = sigma2 (mod pi)`` (relative): the three-pole circle is a
  :class:`Line`; its target point is a :class:`SpecialPoint` (``'infinite'``
  with the common tangent direction, or ``'undetermined'`` when the path
  tangents run along the line itself).
* ``rho1 = rho2``: the Apollonius "circle" is the perpendicular bisector
  :class:`Line`.
* A four-pole whose four circles are all lines is the point at infinity of the
  inversive plane: ``SpecialPoint('infinite', None, ...)``; its target line
  is then the line at infinity (``TargetLine.point is None``).

>>> m1 = EquiformMotion([1, 1j], [0, 1])       # a = 1 + i t, b = t
>>> m1.pole(0), m1.spiral_constant(0)
(1j, 1j)
>>> plan = PolePlan([m1, EquiformMotion([2, 1], [1, 1])], 0)
>>> sorted(plan.relative_poles)
[(0, 1), (0, 2), (1, 2)]
>>> check_plan(plan).max_violation < 1e-12
True
"""
from __future__ import annotations

import cmath
import itertools
import math
import numbers
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property

import numpy as np

from .nurbs import NurbsCurve, curve_from_homogeneous  # noqa: F401  (NurbsCurve: return type)

__all__ = ["MAX_SYSTEMS", "Circle", "Line", "TargetLine", "SpecialPoint",
           "EquiformMotion", "PolePlan", "PlanCheck", "check_plan", "is_finite_point"]

#: The FreeCAD object limits a pole plan to this many systems (fixed frame included).
#: The pure-math :class:`PolePlan` does not enforce it.
MAX_SYSTEMS = 8

_EPS = float(np.finfo(float).eps)
_ZERO_FACTOR = 64.0          # |P(t)| <= 64 eps * (|P|)(|t|) counts as P(t) == 0


# ---------------------------------------------------------------------------
# geometric result types
@dataclass(frozen=True)
class Circle:
    """The circle ``|z - centre| = radius``.

    >>> Circle(1j, 2.0).distance(1j + 3)
    1.0
    """
    centre: complex
    radius: float

    def distance(self, z):
        """Euclidean distance of ``z`` (scalar or array) from the circle."""
        d = np.abs(np.abs(_points(z, "Circle.distance z") - self.centre) - self.radius)
        return float(d) if np.ndim(d) == 0 else d

    def contains(self, z, tol=1e-9):
        """``distance(z) <= tol`` (for all z).

        >>> Circle(0, 1).contains([1, 1j]), Circle(0, 1).contains(0.5)
        (True, False)
        """
        return bool(np.all(self.distance(z) <= tol))


@dataclass(frozen=True)
class Line:
    """The line through ``point`` with ``direction`` (complex, normalised to |.| = 1).

    >>> Line(0, 2).direction
    (1+0j)
    >>> Line(0, 1 + 1j).distance(2)
    1.414213562373095
    """
    point: complex
    direction: complex

    def __post_init__(self):
        if self.direction is not None:
            d = complex(self.direction)
            if not (cmath.isfinite(d) and d != 0):
                raise ValueError(f"Line: direction must be a finite nonzero complex number, "
                                 f"got {self.direction!r}")
            object.__setattr__(self, "direction", d / abs(d))

    def distance(self, z):
        """Euclidean distance of ``z`` (scalar or array) from the line."""
        if self.point is None:
            raise ValueError("distance: this is the line at infinity; no finite point "
                             "has a finite distance from it")
        zz = _points(z, "Line.distance z") - self.point
        d = np.abs((zz * np.conj(self.direction)).imag)
        return float(d) if np.ndim(d) == 0 else d

    def contains(self, z, tol=1e-9):
        """``distance(z) <= tol`` (for all z).

        >>> Line(1j, 1).contains([5 + 1j, -2 + 1j])
        True
        """
        return bool(np.all(self.distance(z) <= tol))


@dataclass(frozen=True)
class TargetLine(Line):
    """A line of the pole plan: the four-pole and its four target points (Satz 2).

    ``point`` is the four-pole (when finite), ``direction`` the common path
    tangent there.  ``point is None`` means the line at infinity (all four
    three-pole circles are lines).  ``target_points`` maps the four index
    triples to the target points.

    >>> plan = PolePlan.from_states([1j, 1, 2j], [1j, 0, 1])
    >>> line = plan.target_lines[(0, 1, 2, 3)]
    >>> line.point == line.four_pole, sorted(line.target_points)
    (True, [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)])
    """
    four_pole: object = None
    target_points: dict = field(default_factory=dict)

    @property
    def at_infinity(self):
        """True for the line at infinity (all circles of Satz 2 are lines).

        >>> PolePlan.from_states([1j, 2j, 3j], [0, 1, 1j]).target_lines[(0, 1, 2, 3)].at_infinity
        True
        """
        return self.point is None


@dataclass(frozen=True)
class SpecialPoint:
    """A plan element that is not a finite point.

    ``kind`` is ``'infinite'`` (``direction``: unit complex of a point at
    infinity of the projective plane, or None for the single point at infinity
    of the inversive plane) or ``'undetermined'`` (``direction``: the line
    along which it may lie, or None).  ``reason`` says why, in words.

    >>> is_finite_point(SpecialPoint('infinite', 1j, 'parallel tangents'))
    False
    """
    kind: str
    direction: complex | None
    reason: str


def is_finite_point(x):
    """True if ``x`` is a finite complex number (not a :class:`SpecialPoint`).

    >>> is_finite_point(1 + 2j), is_finite_point(complex('inf'))
    (True, False)
    """
    return isinstance(x, numbers.Complex) and cmath.isfinite(complex(x))


# ---------------------------------------------------------------------------
# exact complex polynomials (real and imaginary coefficient lists)
def _rtrim(c):
    c = list(c)
    while len(c) > 1 and c[-1] == 0:
        c.pop()
    return tuple(c) if c else (0,)


def _radd(p, q):
    n = max(len(p), len(q))
    return tuple((p[i] if i < len(p) else 0) + (q[i] if i < len(q) else 0) for i in range(n))


def _rneg(p):
    return tuple(-x for x in p)


def _rmul(p, q):
    out = [0] * (len(p) + len(q) - 1)
    for i, x in enumerate(p):
        if x == 0:
            continue
        for j, y in enumerate(q):
            if y != 0:
                out[i + j] = out[i + j] + x * y
    return tuple(out)


def _as_real_exact(x):
    """Python number from numpy scalars; Fractions for other Rationals."""
    if isinstance(x, np.generic):
        x = x.item()
    return x


def _parse_number(x, what):
    """(re, im) of a finite number; exact int/Fraction kept exact."""
    x = _as_real_exact(x)
    if isinstance(x, bool):
        raise ValueError(f"{what}: got the boolean {x!r}; give a number")
    if isinstance(x, (int, Fraction)):
        return x, 0
    if isinstance(x, numbers.Rational):
        return Fraction(x), 0
    if isinstance(x, numbers.Real):
        v = float(x)
        if not math.isfinite(v):
            raise ValueError(f"{what}: got {v!r}; coefficients and points must be finite numbers")
        return v, 0
    if isinstance(x, numbers.Complex):
        v = complex(x)
        if not cmath.isfinite(v):
            raise ValueError(f"{what}: got {v!r}; coefficients and points must be finite numbers")
        return v.real, v.imag
    raise ValueError(f"{what}: got {x!r} of type {type(x).__name__}; give an int, Fraction, "
                     "float or complex number")


class _CPoly:
    """Complex polynomial as two real coefficient tuples (lowest degree first)."""

    __slots__ = ("re", "im")

    def __init__(self, re, im):
        n = max(len(re), len(im))
        re = tuple(re) + (0,) * (n - len(re))
        im = tuple(im) + (0,) * (n - len(im))
        while n > 1 and re[-1] == 0 and im[-1] == 0:
            re, im, n = re[:-1], im[:-1], n - 1
        self.re, self.im = re, im

    @classmethod
    def parse(cls, value, name):
        example = f"e.g. {name}=[1, 2j] for 1 + 2j*t"
        if isinstance(value, (str, bytes)):
            raise ValueError(f"{name}: got the string {value!r}; give a list of coefficients, "
                             f"lowest degree first ({example})")
        if isinstance(value, np.ndarray):
            if value.ndim != 1:
                raise ValueError(f"{name}: expected a 1-D sequence of coefficients, got an array "
                                 f"of shape {value.shape}; pass a flat list ({example})")
            items = value.tolist()
        else:
            try:
                items = list(value)
            except TypeError:
                raise ValueError(f"{name}: expected a list of coefficients, got {value!r}; "
                                 f"wrap a constant in a list, e.g. [{value!r}] ({example})"
                                 ) from None
        if not items:
            raise ValueError(f"{name}: the coefficient list is empty; give at least one "
                             f"coefficient ({example})")
        re, im = [], []
        for k, x in enumerate(items):
            if isinstance(x, (list, tuple, np.ndarray)):
                raise ValueError(f"{name}: coefficient {k} is the sequence {x!r}; expected a "
                                 f"flat list of numbers (wrong shape; {example})")
            r, i = _parse_number(x, f"{name}[{k}]")
            re.append(r)
            im.append(i)
        return cls(re, im)

    # arithmetic ----------------------------------------------------------
    def __add__(self, o):
        return _CPoly(_radd(self.re, o.re), _radd(self.im, o.im))

    def __neg__(self):
        return _CPoly(_rneg(self.re), _rneg(self.im))

    def __sub__(self, o):
        return self + (-o)

    def __mul__(self, o):
        re = _radd(_rmul(self.re, o.re), _rneg(_rmul(self.im, o.im)))
        im = _radd(_rmul(self.re, o.im), _rmul(self.im, o.re))
        return _CPoly(re, im)

    def conj(self):
        return _CPoly(self.re, _rneg(self.im))

    def deriv(self):
        if len(self.re) == 1:
            return _CPoly((0,), (0,))
        return _CPoly(tuple(k * x for k, x in enumerate(self.re))[1:],
                      tuple(k * x for k, x in enumerate(self.im))[1:])

    @property
    def degree(self):
        return len(self.re) - 1

    def is_zero(self):
        return all(x == 0 for x in self.re) and all(x == 0 for x in self.im)

    def is_real(self):
        return all(x == 0 for x in self.im)

    def coefficients(self):
        """Coefficients as numbers: the real part where the imaginary part is 0."""
        return tuple(r if i == 0 else complex(float(r), float(i)) for r, i in zip(self.re, self.im))

    # numerics ------------------------------------------------------------
    def _numeric(self):
        return np.array([complex(float(r), float(i)) for r, i in zip(self.re, self.im)])

    def __call__(self, t):
        return np.polynomial.polynomial.polyval(t, self._numeric())

    def magnitude(self, t):
        """sum |coef_k| |t|^k: the scale of rounding errors of ``self(t)``."""
        return np.polynomial.polynomial.polyval(np.abs(t), np.abs(self._numeric()))

    def negligible_at(self, t):
        """Boolean array: ``self(t)`` is zero up to rounding."""
        return np.abs(self(t)) <= _ZERO_FACTOR * _EPS * self.magnitude(t)

    def text(self):
        return " + ".join(f"({c!r})*t^{k}" if k else f"({c!r})"
                          for k, c in enumerate(self.coefficients()))


def _times(t, what="t"):
    """(float array, is_scalar) from a time or an array of times."""
    if isinstance(t, (str, bytes)):
        raise ValueError(f"{what}: got the string {t!r}; give a real number or an array of them")
    try:
        arr = np.asarray(t, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: could not read {t!r} as real number(s); give a real number "
                         "or an array of real numbers (complex times are not allowed)") from None
    if not np.all(np.isfinite(arr)):
        bad = float(arr[~np.isfinite(arr)].ravel()[0])
        raise ValueError(f"{what}: got the non-finite time {bad!r}; give finite real numbers")
    return arr, arr.ndim == 0


def _points(z, what="z"):
    if isinstance(z, SpecialPoint):
        raise ValueError(f"{what}: got {z!r}, which is not a finite point; test plan elements "
                         "with is_finite_point() first")
    if isinstance(z, (str, bytes)):
        raise ValueError(f"{what}: got the string {z!r}; give complex number(s) x + 1j*y")
    try:
        arr = np.asarray(z, dtype=complex)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: could not read {z!r} as complex number(s); give x + 1j*y "
                         "or an array of them") from None
    if not np.all(np.isfinite(arr)):
        bad = complex(arr[~np.isfinite(arr)].ravel()[0])
        raise ValueError(f"{what}: got the non-finite point {bad!r}; give finite numbers")
    return arr


def _out(x, scalar):
    return complex(x) if scalar else x


# ---------------------------------------------------------------------------
class EquiformMotion:
    """The planar similarity motion ``z = a(t) z' + b(t)`` (1.1).

    ``a`` and ``b`` are complex polynomials (coefficient lists, lowest degree
    first; int, float, complex, Fraction).  An optional common ``denominator``
    ``d`` gives the rational motion ``z = (a(t) z' + b(t)) / d(t)``; this is the
    representation of :meth:`inverse` and :meth:`relative_to`, whose results
    are in general not polynomial.  ``a/d`` must not be constant: a motion with
    constant ``a`` is a translation and has no spiral constant and no pole.

    >>> m = EquiformMotion([1, 1j], [0, 1])       # a = 1 + i t, b = t
    >>> m.position(1, 2)                          # a(2)*1 + b(2)
    (3+2j)
    >>> m.is_polynomial
    True
    """

    def __init__(self, a, b, denominator=(1,)):
        A = _CPoly.parse(a, "a")
        B = _CPoly.parse(b, "b")
        D = _CPoly.parse(denominator, "denominator")
        if D.is_zero():
            raise ValueError(f"denominator: d(t) = {D.text()} is identically zero; give a "
                             "nonzero polynomial (the default [1] is a polynomial motion)")
        if A.is_zero():
            raise ValueError(f"a: a(t) = {A.text()} is identically zero, so the moving plane "
                             "collapses to a point; give a(t) with nonzero coefficients, e.g. "
                             "a=[1, 1j]")
        W = A.deriv() * D - A * D.deriv()        # a' = W / D^2
        scale = max(float(np.abs(A._numeric()).max()) * float(np.abs(D._numeric()).max()), 1e-300)
        if W.is_zero() or float(np.abs(W._numeric()).max()) <= _ZERO_FACTOR * _EPS * scale:
            raise ValueError(f"a: a(t) = {A.text()}"
                             + ("" if D.degree == 0 and D.is_real() and D.re[0] == 1
                                else f" / ({D.text()})")
                             + " is constant, so z = a z' + b is a pure translation without "
                             "spiral constant c = a'/a or pole; give a(t) of degree >= 1, e.g. "
                             "a=[1, 1j] (for relative motions: the two systems have "
                             "proportional a(t))")
        self._A, self._B, self._D, self._W = A, B, D, W

    # -- data -------------------------------------------------------------
    @property
    def a(self):
        """Coefficients of the numerator ``a(t)`` (lowest degree first)."""
        return self._A.coefficients()

    @property
    def b(self):
        """Coefficients of the numerator ``b(t)`` (lowest degree first)."""
        return self._B.coefficients()

    @property
    def denominator(self):
        """Coefficients of the common denominator ``d(t)`` (``(1,)`` if polynomial)."""
        return self._D.coefficients()

    @property
    def is_polynomial(self):
        """True if the denominator is a constant."""
        return self._D.degree == 0

    def __repr__(self):
        s = f"EquiformMotion(a={list(self.a)!r}, b={list(self.b)!r}"
        if not (self._D.degree == 0 and self._D.is_real() and self._D.re[0] == 1):
            s += f", denominator={list(self.denominator)!r}"
        return s + ")"

    # -- evaluation helpers -------------------------------------------------
    def _check_nonzero(self, poly, t, scalar, what, hint):
        bad = poly.negligible_at(t)
        if np.any(bad):
            tb = float(np.asarray(t)[bad].ravel()[0]) if not scalar else float(t)
            raise ValueError(f"{what} at t = {tb!r}: {hint}")

    def _ab(self, t, scalar):
        self._check_nonzero(self._D, t, scalar, "the denominator d(t) vanishes",
                            "the position is at infinity there; choose another t")
        D = self._D(t)
        return self._A(t) / D, self._B(t) / D

    def evaluate(self, t):
        """``(a(t), b(t))`` of (1.1) (denominator divided out).

        >>> EquiformMotion([1, 1j], [0, 1]).evaluate(1)
        ((1+1j), (1+0j))
        """
        tt, scalar = _times(t)
        a, b = self._ab(tt, scalar)
        return _out(a, scalar), _out(b, scalar)

    def position(self, z_prime, t):
        """Fixed-frame position ``z = a(t) z' + b(t)`` (1.1) of the moving point ``z'``.

        >>> EquiformMotion([1, 1j], [0, 1]).position(1j, 1)    # (1+i) i + 1
        1j
        """
        tt, scalar = _times(t)
        zp = _points(z_prime, "z_prime")
        a, b = self._ab(tt, scalar)
        z = a * zp + b
        return _out(z, scalar and zp.ndim == 0)

    def moving_coordinates(self, z, t):
        """The moving coordinates ``z' = (z - b(t)) / a(t)`` of the fixed point ``z``.

        >>> EquiformMotion([1, 1j], [0, 1]).moving_coordinates(1j, 1)
        1j
        """
        tt, scalar = _times(t)
        zz = _points(z)
        self._check_nonzero(self._A, tt, scalar, "a(t) vanishes",
                            "the moving plane is collapsed to a point; choose another t")
        a, b = self._ab(tt, scalar)
        return _out((zz - b) / a, scalar and zz.ndim == 0)

    def spiral_constant(self, t):
        """The spiral constant ``c = a'/a = rho e^{i sigma}`` (2.3).

        For the rational form ``a = A/D``: ``c = A'/A - D'/D``.  Vectorised over t.

        >>> EquiformMotion([1, 1j], [0, 1]).spiral_constant(0)   # a' / a = i / 1
        1j
        >>> EquiformMotion([1, 1], [0]).spiral_constant([0, 1])   # 1/(1+t): a pure dilation
        array([1. +0.j, 0.5+0.j])
        """
        tt, scalar = _times(t)
        self._check_nonzero(self._A, tt, scalar, "a(t) vanishes",
                            "the moving plane is collapsed to a point; choose another t")
        self._check_nonzero(self._D, tt, scalar, "the denominator d(t) vanishes",
                            "the position is at infinity there; choose another t")
        c = self._W(tt) / (self._A(tt) * self._D(tt))
        return _out(c, scalar)

    def pole(self, t):
        """The instantaneous pole ``p = b - b' a / a'`` (2.2, with 2.1), fixed-frame coordinates.

        With ``a = A/D, b = B/D`` and ``W = A'D - AD'``:
        ``p = (B W - (B'D - BD') A) / (D W)``.  ValueError where ``a'(t) = 0``
        (instantaneous translation: pole at infinity).  Vectorised over t.

        >>> EquiformMotion([1, 1j], [0, 1]).pole(0)    # 0 - 1 * 1 / i
        1j
        """
        tt, scalar = _times(t)
        self._check_nonzero(self._A, tt, scalar, "a(t) vanishes",
                            "the moving plane is collapsed to a point; choose another t")
        self._check_nonzero(self._D, tt, scalar, "the denominator d(t) vanishes",
                            "the position is at infinity there; choose another t")
        self._check_nonzero(self._W, tt, scalar, "a'(t) = 0 (spiral constant c = 0)",
                            "the motion is instantaneously a translation and its pole is at "
                            "infinity; choose another t")
        A, D, W = self._A(tt), self._D(tt), self._W(tt)
        B, dB, dD = self._B(tt), self._B.deriv()(tt), self._D.deriv()(tt)
        p = (B * W - (dB * D - B * dD) * A) / (D * W)
        return _out(p, scalar)

    def velocity(self, z, t):
        """Velocity of the moving point currently at the fixed-frame position ``z``.

        ``dz/dt = a' z' + b'`` (1.2) with ``z' = (z - b)/a``, i.e.
        ``c (z - b) + b'``, which equals ``c (z - p)`` (2.3).  ``z`` and ``t``
        broadcast against each other.

        >>> EquiformMotion([1, 1j], [0, 1]).velocity(0, 0)   # i (0 - i)
        (1+0j)
        """
        tt, scalar = _times(t)
        zz = _points(z)
        c = self.spiral_constant(tt)
        a, b = self._ab(tt, scalar)
        D, dD = self._D(tt), self._D.deriv()(tt)
        db = (self._B.deriv()(tt) * D - self._B(tt) * dD) / (D * D)
        v = c * (zz - b) + db
        return _out(v, scalar and zz.ndim == 0)

    # -- derived motions ----------------------------------------------------
    def inverse(self):
        """The inverse motion ``z' = (z - b)/a`` (2.5); its spiral constant is ``-c`` (2.6).

        Representation: ``(a, b, d) -> (d, -b, a)``, i.e. the inverse of
        ``z = (a z' + b)/d`` is ``z' = (d z - b)/a``.  Its pole, in the moving
        coordinates of ``self``, is ``self.moving_coordinates(self.pole(t), t)``.

        >>> m = EquiformMotion([1, 1j], [0, 1])
        >>> m.inverse().spiral_constant(0) == -m.spiral_constant(0)
        True
        """
        return EquiformMotion(self._D.coefficients(), (-self._B).coefficients(),
                              self._A.coefficients())

    def relative_to(self, other):
        """The motion of ``self``'s moving system relative to ``other``'s moving system.

        With ``z = a1 z1 + b1`` (self) and ``z = a2 z2 + b2`` (other):
        ``z2 = (a1/a2) z1 + (b1 - b2)/a2``.  Representation (rational, common
        denominator): for ``a_k = A_k/D_k, b_k = B_k/D_k`` the result is
        ``(A1 D2, B1 D2 - B2 D1, D1 A2)``.  Its spiral constant is ``c1 - c2``
        and its pole, mapped to the fixed frame by ``other.position``, is the
        relative pole ``p12 = (c1 p1 - c2 p2)/(c1 - c2)`` (3.2).

        >>> m1 = EquiformMotion([1, 1j], [0, 1]); m2 = EquiformMotion([1, 1], [0])
        >>> m1.relative_to(m2).spiral_constant(0)   # i - 1
        (-1+1j)
        """
        if not isinstance(other, EquiformMotion):
            raise ValueError(f"relative_to: expected an EquiformMotion, got {other!r}")
        A1, B1, D1 = self._A, self._B, self._D
        A2, B2, D2 = other._A, other._B, other._D
        try:
            return EquiformMotion((A1 * D2).coefficients(), (B1 * D2 - B2 * D1).coefficients(),
                                  (D1 * A2).coefficients())
        except ValueError as exc:
            raise ValueError(f"relative_to: the relative motion of {self!r} with respect to "
                             f"{other!r} has constant a(t) (the two a(t) are proportional), so "
                             "it is a translation without pole; change a(t) of one of them"
                             ) from exc

    # -- trajectories -------------------------------------------------------
    def trajectory_polynomials(self, z_prime):
        """Homogeneous polynomials ``[x0, x1, x2, x3]`` of the path of ``z'`` (exact).

        ``z = (a z' + b)/d``: ``x0 = |d|^2`` (``d`` itself if real), ``x1 + i x2 =
        (a z' + b) conj(d)``, ``x3 = 0``.

        >>> EquiformMotion([1, 1j], [0, 1]).trajectory_polynomials(1)   # x = 1 + t, y = t
        [(1,), (1, 1), (0, 1.0), (0,)]
        >>> EquiformMotion([1, 1], [Fraction(1, 3)]).trajectory_polynomials(2)
        [(1,), (Fraction(7, 3), 2), (0,), (0,)]
        """
        zr, zi = _parse_number(z_prime, "z_prime")
        N = self._A * _CPoly((zr,), (zi,)) + self._B
        D = self._D
        if D.is_real():
            x0 = D.re
        else:
            N = N * D.conj()
            x0 = (D * D.conj()).re
        return [_rtrim(x0), _rtrim(N.re), _rtrim(N.im), (0,)]

    def trajectory(self, z_prime, t_range=(0, 1)):
        """The exact path (1.1) of the moving point ``z'`` for t in ``t_range``, as a NurbsCurve.

        Lies in the plane z = 0; the curve parameter is ``u = t``.  Polynomial
        motions give polynomial (non-rational, ``x0 = 1``) curves.

        >>> c = EquiformMotion([1, 1j], [0, 1]).trajectory(1, (0, 2))
        >>> c.evaluate(2).tolist()          # a(2) + b(2) = 3 + 2i
        [3.0, 2.0, 0.0]
        """
        return curve_from_homogeneous(self.trajectory_polynomials(z_prime), t_range=t_range,
                                      what="equiform trajectory")


# ---------------------------------------------------------------------------
def _unit(z):
    return z / abs(z)


def _dist(a, b):
    return abs(a - b)


class PolePlan:
    """The pole plan (Polplan, section 6) of ``n`` systems at time ``t``.

    ``motions`` are the moving systems ``Sigma_1 .. Sigma_{n-1}``; the fixed
    frame is ``Sigma_0``.  Keys are increasing index tuples.  Everything is
    in fixed-frame coordinates; see the module docstring for how index tuples
    map to the paper's ``(c1, p1), (c2, p2)``.  ``rtol`` is the relative
    tolerance of every degeneracy decision.  Elements are computed lazily.

    Attributes: ``n`` (number of systems, fixed frame included), ``t`` (None
    for :meth:`from_states`), ``motions``, ``spiral_constants`` (``c_0 = 0``
    first), ``poles`` (``poles[0] is None``; ``poles[k]`` is p_k of
    Sigma_k/Sigma_0), ``scale`` (diameter of the set of relative poles, the
    length unit of :func:`check_plan`).

    >>> m1 = EquiformMotion([1, 1j], [0, 1])
    >>> m2 = EquiformMotion([1, 1], [0])             # dilation about 0: pole 0, c = 1
    >>> plan = PolePlan([m1, m2], 0)
    >>> plan.n, plan.relative_poles[(0, 1)] == 1j, plan.relative_poles[(0, 2)] == 0
    (3, True, True)
    >>> plan.relative_poles[(1, 2)]                  # (i * i - 1 * 0)/(i - 1)
    (0.5+0.5j)
    """

    def __init__(self, motions, t, *, rtol=1e-12):
        if isinstance(motions, EquiformMotion):
            motions = [motions]
        try:
            motions = list(motions)
        except TypeError:
            raise ValueError(f"PolePlan: motions must be a list of EquiformMotion, got "
                             f"{motions!r}") from None
        for k, m in enumerate(motions):
            if not isinstance(m, EquiformMotion):
                raise ValueError(f"PolePlan: motions[{k}] is {m!r}, not an EquiformMotion; "
                                 "build it with EquiformMotion(a, b)")
        tt, scalar = _times(t)
        if not scalar:
            raise ValueError(f"PolePlan: t must be one real number, got shape {tt.shape}; "
                             "build one plan per instant")
        cs, ps = [], []
        for k, m in enumerate(motions, start=1):
            try:
                cs.append(m.spiral_constant(float(tt)))
                ps.append(m.pole(float(tt)))
            except ValueError as exc:
                raise ValueError(f"PolePlan: system {k} (motions[{k - 1}]): {exc}") from exc
        self.motions = tuple(motions)
        self.t = float(tt)
        self._setup(cs, ps, rtol)

    @classmethod
    def from_states(cls, spiral_constants, poles, *, rtol=1e-12):
        """A plan from instantaneous states: system ``k >= 1`` has ``c_k, p_k`` (2.3).

        >>> plan = PolePlan.from_states([1j, 1], [1j, 0])
        >>> plan.relative_poles[(1, 2)]
        (0.5+0.5j)
        """
        cs = _points(spiral_constants, "spiral_constants")
        ps = _points(poles, "poles")
        if cs.ndim != 1 or ps.shape != cs.shape:
            raise ValueError(f"from_states: need two flat lists of equal length, got shapes "
                             f"{cs.shape} and {ps.shape}")
        self = cls.__new__(cls)
        self.motions = None
        self.t = None
        self._setup([complex(c) for c in cs], [complex(p) for p in ps], rtol)
        return self

    # -- set-up -------------------------------------------------------------
    def _setup(self, cs, ps, rtol):
        rtol = float(rtol)
        if not (0 <= rtol < 1e-2):
            raise ValueError(f"PolePlan: rtol = {rtol!r} out of range; give 0 <= rtol < 1e-2")
        if len(cs) < 1:
            raise ValueError("PolePlan: need at least one moving system (n >= 2 systems)")
        for k, (c, p) in enumerate(zip(cs, ps), start=1):
            if not (cmath.isfinite(c) and cmath.isfinite(p)):
                raise ValueError(f"PolePlan: system {k} has spiral constant {c!r} and pole {p!r}; "
                                 "both must be finite")
            if c == 0:
                raise ValueError(f"PolePlan: system {k} has spiral constant c = 0 (an "
                                 "instantaneous translation, pole at infinity); choose another t")
        self.rtol = rtol
        self.n = len(cs) + 1
        self.spiral_constants = (0j,) + tuple(complex(c) for c in cs)
        self.poles = (None,) + tuple(complex(p) for p in ps)
        self._w = (0j,) + tuple(complex(c) * complex(p) for c, p in zip(cs, ps))
        # relative poles (3.2)
        c, w = self.spiral_constants, self._w
        rp = {}
        for a, b in itertools.combinations(range(self.n), 2):
            dc = c[a] - c[b]
            if abs(dc) <= rtol * max(abs(c[a]), abs(c[b])):
                same = abs(w[a] - w[b]) <= rtol * max(abs(w[a]), abs(w[b]), 1e-300)
                raise ValueError(
                    f"PolePlan: systems {a} and {b} have equal spiral constants c = {c[b]!r}"
                    + (" and equal poles: they are the same system; remove one of them"
                       if same else
                       ": their relative motion is a translation, the relative pole is at "
                       "infinity; change a(t) of one of them or choose another t"))
            rp[(a, b)] = (w[a] - w[b]) / dc
        self._rp = rp
        pts = list(rp.values())
        diam = max((_dist(x, y) for x, y in itertools.combinations(pts, 2)), default=0.0)
        self.scale = diam if diam > 0 else max(1.0, abs(pts[0]))
        for i, j, k in itertools.combinations(range(self.n), 3):
            trio = [((i, j), rp[(i, j)]), ((i, k), rp[(i, k)]), ((j, k), rp[(j, k)])]
            for (k1, z1), (k2, z2) in itertools.combinations(trio, 2):
                if _dist(z1, z2) <= rtol * self.scale:
                    raise ValueError(
                        f"PolePlan: the relative poles p{k1} = {z1!r} and p{k2} = {z2!r} "
                        f"coincide (then all three poles of systems {(i, j, k)} coincide and "
                        "the three-pole circle is undetermined); move a pole or change a "
                        "spiral constant, or choose another t")

    # -- basic quantities -----------------------------------------------------
    def _key(self, *idx):
        for x in idx:
            if not (isinstance(x, numbers.Integral) and 0 <= x < self.n):
                raise ValueError(f"PolePlan: system index {x!r} out of range 0..{self.n - 1}")
        if len(set(idx)) != len(idx):
            raise ValueError(f"PolePlan: indices {idx} must be distinct")
        return tuple(sorted(int(x) for x in idx))

    def relative_pole(self, a, b):
        """Relative pole ``p_ab = (c_a p_a - c_b p_b)/(c_a - c_b)`` (3.2); ``p_0k = p_k``.

        >>> PolePlan.from_states([1j, 1], [1j, 0]).relative_pole(2, 1)
        (0.5+0.5j)
        """
        return self._rp[self._key(a, b)]

    def relative_spiral_constant(self, moving, observer):
        """Spiral constant of ``Sigma_moving`` relative to ``Sigma_observer``: ``c_m - c_o``.

        (2.6: swapping the roles flips the sign.)

        >>> PolePlan.from_states([1j, 1], [1j, 0]).relative_spiral_constant(1, 2)
        (-1+1j)
        """
        self._key(moving, observer)
        return self.spiral_constants[moving] - self.spiral_constants[observer]

    def relative_velocity(self, z, moving, observer=0):
        """Velocity of the point of ``Sigma_moving`` at ``z`` as seen from ``Sigma_observer``.

        ``(c_m - c_o)(z - p_mo)`` (3.1, 4.2), drawn in the fixed frame (the
        observer's velocity vector times ``a_o(t)``: directions relative to
        each other and ratios of speeds are those seen by the observer).

        >>> PolePlan.from_states([1j], [1j]).relative_velocity(0, 1)   # i (0 - i)
        (1+0j)
        """
        self._key(moving, observer)
        zz = _points(z)
        c, w = self.spiral_constants, self._w
        v = (c[moving] - c[observer]) * zz - (w[moving] - w[observer])
        return complex(v) if zz.ndim == 0 else v

    @property
    def relative_poles(self):
        """{(a, b): p_ab} for all C(n, 2) pairs (3.2): ``(c_a p_a - c_b p_b)/(c_a - c_b)``.

        >>> len(PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).relative_poles)   # C(4, 2)
        6
        """
        return dict(self._rp)

    # -- three-pole circles ----------------------------------------------------
    def circle_coefficients(self, i, j, k):
        """``(A, B, C)`` of (4.7) ``A z zbar + conj(B) z - B zbar + C = 0`` for a triple.

        ``A = sum conj(c1)(c2 - c3)``, ``B = sum conj(c1)(c2 p2 - c3 p3)``,
        ``C = sum conj(c1 p1)(c2 p2 - c3 p3)`` (cyclic sums; the fixed frame has
        ``c = c p = 0``).  A and C are imaginary.

        >>> A, B, C = PolePlan.from_states([1j, 1], [1j, 0]).circle_coefficients(0, 1, 2)
        >>> B / A == 0.5j               # centre of the circle through 0, i, (1+i)/2
        True
        """
        key = self._key(i, j, k)
        c = [self.spiral_constants[x] for x in key]
        w = [self._w[x] for x in key]
        A = B = C = 0j
        for x in range(3):
            y, z = (x + 1) % 3, (x + 2) % 3
            A += c[x].conjugate() * (c[y] - c[z])
            B += c[x].conjugate() * (w[y] - w[z])
            C += w[x].conjugate() * (w[y] - w[z])
        return A, B, C

    def _is_line_triple(self, key):
        i, j, k = key
        c = self.spiral_constants
        u, v = c[j] - c[i], c[k] - c[i]
        A = self.circle_coefficients(*key)[0]
        return abs(A) <= 2 * self.rtol * abs(u) * abs(v)

    def three_pole_circle(self, i, j, k):
        """The three-pole circle Q_ijk (3.3, 4.7, 4.8; Satz 1) through p_ij, p_ik, p_jk.

        Centre ``B/A``, radius ``sqrt((|B|^2 + A C)/|A|^2)`` (4.8).  A
        :class:`Line` when ``A = 0`` (the relative spiral constants have equal
        arguments mod pi): ``conj(B) z - B zbar + C = 0``.

        >>> q = PolePlan.from_states([1j, 1], [1j, 0]).three_pole_circle(0, 1, 2)
        >>> q.centre == 0.5j, q.radius
        (True, 0.5)
        """
        key = self._key(i, j, k)
        A, B, C = self.circle_coefficients(*key)
        if self._is_line_triple(key):
            if abs(B) == 0:
                raise ValueError(f"three_pole_circle{key}: A = B = 0, the circle is "
                                 "undetermined (coincident poles?)")
            return Line(-1j * C.imag * B / (2 * abs(B) ** 2), B)
        r2 = (abs(B) ** 2 + (A * C).real) / abs(A) ** 2
        return Circle(B / A, math.sqrt(max(r2, 0.0)))

    @cached_property
    def three_pole_circles(self):
        """{(a, b, c): Circle or Line} for all C(n, 3) triples (4.7, 4.8): centre B/A.

        >>> len(PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).three_pole_circles)   # C(4, 3)
        4
        """
        return {key: self.three_pole_circle(*key)
                for key in itertools.combinations(range(self.n), 3)}

    # -- Apollonius circles -----------------------------------------------------
    def apollonius_circle(self, a, b, observer=0):
        """Apollonius circle R_ab (3.4-3.6): equal speeds of Sigma_a and Sigma_b seen from the observer.

        ``|z - p1| : |z - p2| = rho2 : rho1`` with ``(c1, p1) = (c_a - c_o, p_ao)``,
        ``(c2, p2) = (c_b - c_o, p_bo)``: centre ``(rho1^2 p1 - rho2^2 p2)/(rho1^2 -
        rho2^2)``, radius ``rho1 rho2 |p1 - p2| / |rho1^2 - rho2^2|``.  For
        ``rho1 = rho2`` the perpendicular bisector :class:`Line` of p1, p2.

        >>> PolePlan.from_states([2, 1], [0, 3]).apollonius_circle(1, 2)   # |z| : |z-3| = 1 : 2
        Circle(centre=(-1+0j), radius=2.0)
        """
        self._key(a, b, observer)
        c = self.spiral_constants
        r1, r2 = abs(c[a] - c[observer]), abs(c[b] - c[observer])
        p1, p2 = self.relative_pole(a, observer), self.relative_pole(b, observer)
        if abs(r1 - r2) <= self.rtol * max(r1, r2):
            return Line((p1 + p2) / 2, 1j * (p2 - p1))
        den = r1 * r1 - r2 * r2
        return Circle((r1 * r1 * p1 - r2 * r2 * p2) / den, r1 * r2 * abs(p1 - p2) / abs(den))

    @cached_property
    def apollonius_circles(self):
        """{(a, b): Circle or Line} for the C(n-1, 2) pairs of moving systems (observer Sigma_0).

        Pairs with the fixed frame are left out: there the "circle" is the point
        circle at the pole (only the pole has speed 0).  (3.6): ``|z - p1| : |z - p2|
        = rho2 : rho1``.

        >>> PolePlan.from_states([1j, 1], [1j, 0]).apollonius_circles   # rho1 = rho2
        {(1, 2): Line(point=0.5j, direction=(-1+0j))}
        """
        return {(a, b): self.apollonius_circle(a, b, 0)
                for a, b in itertools.combinations(range(1, self.n), 2)}

    # -- target points ------------------------------------------------------------
    def target_point_from(self, observer, a, b):
        """Target point s (3.7) of Sigma_a, Sigma_b seen from ``observer``, by the formula.

        ``(c1 conj(c2) - conj(c1) c2) s = (c1 - conj(c1)) c2 p2 - (c2 - conj(c2)) c1 p1``
        with ``(c1, p1) = (c_a - c_o, p_ao)`` and ``(c2, p2) = (c_b - c_o, p_bo)``.
        Satz 1: the same point for each of the three observers.  Raises
        ValueError if the denominator vanishes (use :attr:`target_points`).

        >>> PolePlan.from_states([1j, 1], [1j, 0]).target_point_from(0, 1, 2)
        0j
        """
        self._key(observer, a, b)
        c, w = self.spiral_constants, self._w
        c1, w1 = c[a] - c[observer], w[a] - w[observer]
        c2, w2 = c[b] - c[observer], w[b] - w[observer]
        den = c1 * c2.conjugate() - c1.conjugate() * c2
        if abs(den) <= 2 * self.rtol * abs(c1) * abs(c2):
            raise ValueError(f"target_point_from({observer}, {a}, {b}): the relative spiral "
                             "constants have equal arguments mod pi, the target point is not "
                             "finite; see target_points")
        return ((c1 - c1.conjugate()) * w2 - (c2 - c2.conjugate()) * w1) / den

    def target_point(self, i, j, k):
        """Target point s_ijk (3.7; Satz 1) of the triple, or a :class:`SpecialPoint`.

        Observer ``i`` (the smallest index), systems ``j, k``.  When Q_ijk is a
        line, the velocities on it are parallel: the target point is at infinity
        in that direction, or undetermined if they run along the line.

        >>> plan = PolePlan.from_states([1j, 1], [1j, 0])
        >>> plan.target_point(0, 1, 2) == plan.target_point_from(2, 0, 1) == 0
        True
        >>> PolePlan.from_states([1j, 2j], [0, 1]).target_point(0, 1, 2).kind
        'infinite'
        """
        key = self._key(i, j, k)
        Q = self.three_pole_circles[key]
        if isinstance(Q, Line):
            u = self.spiral_constants[key[1]] - self.spiral_constants[key[0]]
            d = u * Q.direction
            if abs((d * Q.direction.conjugate()).imag) <= self.rtol * abs(d):
                return SpecialPoint("undetermined", Q.direction,
                                    f"Q{key} is a line and the relative spiral constants are "
                                    "real (mod sign): all path tangents run along Q itself")
            return SpecialPoint("infinite", _unit(d),
                                f"Q{key} is a line: the path tangents of its points are parallel")
        return self.target_point_from(*key)

    @cached_property
    def target_points(self):
        """{(a, b, c): s_abc} for all C(n, 3) triples (3.7); SpecialPoint where not finite.

        >>> PolePlan.from_states([1j, 1], [1j, 0]).target_points
        {(0, 1, 2): 0j}
        """
        return {key: self.target_point(*key) for key in itertools.combinations(range(self.n), 3)}

    # -- four-poles ----------------------------------------------------------------
    def four_pole_from(self, observer, a, b, d):
        """Four-pole by (5.4) with the given observer: returns ``(v, conditioning)``.

        ``v = (e1 p1 conj(d23) + e2 p2 conj(d31) + e3 p3 conj(d12)) /
        (e1 conj(d23) + e2 conj(d31) + e3 conj(d12))``, ``e_k = c_k/conj(c_k)``,
        ``d_kl = p_l - p_k``, with ``(c_k, p_k)`` the spiral constants and poles
        of the three other systems relative to the observer.  ``conditioning``
        is ``|denominator| / max |d_kl|`` (0: degenerate).

        >>> v, cond = PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).four_pole_from(0, 1, 2, 3)
        >>> bool(cond > 0.1)
        True
        """
        self._key(observer, a, b, d)
        c = self.spiral_constants
        ks = (a, b, d)
        e = [(c[k] - c[observer]) / (c[k] - c[observer]).conjugate() for k in ks]
        P = [self.relative_pole(k, observer) for k in ks]
        d23, d31, d12 = P[2] - P[1], P[0] - P[2], P[1] - P[0]
        num = (e[0] * P[0] * d23.conjugate() + e[1] * P[1] * d31.conjugate()
               + e[2] * P[2] * d12.conjugate())
        den = e[0] * d23.conjugate() + e[1] * d31.conjugate() + e[2] * d12.conjugate()
        cond = abs(den) / max(abs(d23), abs(d31), abs(d12))
        v = num / den if den != 0 else complex("inf")
        return v, cond

    def four_pole(self, a, b, c, d):
        """Four-pole v_abcd (5.4; Satz 2), or a :class:`SpecialPoint`.

        Evaluated with the best-conditioned of the four observers.

        >>> plan = PolePlan.from_states([1j, 1, 2j], [1j, 0, 1])
        >>> v = plan.four_pole(0, 1, 2, 3)
        >>> all(plan.three_pole_circles[k].distance(v) < 1e-12
        ...     for k in [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)])
        True
        """
        key = self._key(a, b, c, d)
        best = None
        for o in key:
            others = tuple(x for x in key if x != o)
            v, cond = self.four_pole_from(o, *others)
            if best is None or cond > best[1]:
                best = (v, cond)
        v, cond = best
        if cond > self.rtol and cmath.isfinite(v):
            return v
        circles = [self.three_pole_circles[tr] for tr in itertools.combinations(key, 3)]
        if all(isinstance(q, Line) for q in circles):
            return SpecialPoint("infinite", None,
                                f"the four three-pole circles of {key} are lines: they meet "
                                "in the point at infinity of the inversive plane")
        return SpecialPoint("undetermined", None,
                            f"(5.4) is 0/0 for every observer of {key}")

    @cached_property
    def four_poles(self):
        """{(a, b, c, d): v_abcd} for all C(n, 4) quadruples (5.4).

        >>> len(PolePlan.from_states([1j, 1, 2j, -1], [1j, 0, 1, 2]).four_poles)   # C(5, 4)
        5
        """
        return {key: self.four_pole(*key) for key in itertools.combinations(range(self.n), 4)}

    # -- target lines ----------------------------------------------------------------
    def target_line(self, a, b, c, d):
        """The line of Satz 2 through the four-pole and the four target points.

        Its direction is the common path tangent at the four-pole: any nonzero
        relative velocity ``(c_x - c_y)(v - p_xy)`` there (the largest is used).

        >>> plan = PolePlan.from_states([1j, 1, 2 + 1j], [1j, 0, 1])
        >>> line = plan.target_line(0, 1, 2, 3)
        >>> max(line.distance(s) for s in line.target_points.values()) < 1e-12
        True
        """
        key = self._key(a, b, c, d)
        v = self.four_poles[key]
        tps = {tr: self.target_points[tr] for tr in itertools.combinations(key, 3)}
        if is_finite_point(v):
            c_, w = self.spiral_constants, self._w
            vel = [(c_[x] - c_[y]) * v - (w[x] - w[y]) for x, y in itertools.combinations(key, 2)]
            best = max(vel, key=abs)
            if best != 0:
                return TargetLine(v, best, four_pole=v, target_points=tps)
        finite = [s for s in tps.values() if is_finite_point(s)]
        if len(finite) >= 2:
            s1, s2 = max(itertools.combinations(finite, 2), key=lambda pr: abs(pr[0] - pr[1]))
            if s1 != s2:
                return TargetLine(s1, s2 - s1, four_pole=v, target_points=tps)
        dirs = [s.direction for s in tps.values()
                if isinstance(s, SpecialPoint) and s.kind == "infinite" and s.direction]
        if finite and dirs:
            return TargetLine(finite[0], dirs[0], four_pole=v, target_points=tps)
        return TargetLine(None, None, four_pole=v, target_points=tps)

    @cached_property
    def target_lines(self):
        """{(a, b, c, d): TargetLine} for all C(n, 4) quadruples (Satz 2).

        >>> len(PolePlan.from_states([1j, 1, 2j, -1], [1j, 0, 1, 2]).target_lines)
        5
        """
        return {key: self.target_line(*key) for key in itertools.combinations(range(self.n), 4)}

    def check(self):
        """Same as :func:`check_plan(self) <check_plan>` (Satz 1 and Satz 2).

        >>> PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).check().ok()
        True
        """
        return check_plan(self)

    def __repr__(self):
        when = f", t={self.t!r}" if self.t is not None else ""
        return f"<PolePlan n={self.n}{when} scale={self.scale:.6g}>"


# ---------------------------------------------------------------------------
@dataclass
class PlanCheck:
    """Result of :func:`check_plan`: the largest violation and every item.

    Violations are distances divided by the plan's ``scale`` (the diameter of
    its relative poles), or dimensionless residuals; ``details`` maps a short
    description to its violation; ``skipped`` lists items not checkable (special
    points).
    """
    max_violation: float
    worst: str
    details: dict
    skipped: list

    def ok(self, tol=1e-9):
        """``max_violation <= tol``.

        >>> PlanCheck(1e-12, "x", {"x": 1e-12}, []).ok()
        True
        """
        return self.max_violation <= tol

    def __str__(self):
        return (f"pole plan check: max violation {self.max_violation:.3g} at {self.worst} "
                f"({len(self.details)} items, {len(self.skipped)} skipped)")


def _on(curve, z, L):
    return curve.distance(z) / L


def check_plan(plan):
    """Verify Satz 1 and Satz 2 on a :class:`PolePlan`; returns a :class:`PlanCheck`.

    Satz 1 (per triple): Q passes through its three relative poles; (4.7)
    vanishes there (residual relative to the size of its terms); A and C are
    imaginary; the target point lies on Q and (3.7) gives the same point for
    all three observers.  Satz 2 (per quadruple): the four-pole lies on its
    four three-pole circles (5.4 with every observer agrees), and the four
    target points and the four-pole lie on the target line.

    >>> plan = PolePlan.from_states([1j, 1, 2j, 1 + 1j], [1j, 0, 1, -1])
    >>> report = check_plan(plan)
    >>> report.ok(1e-9), len(report.details) > 0
    (True, True)
    """
    if not isinstance(plan, PolePlan):
        raise ValueError(f"check_plan: expected a PolePlan, got {plan!r}")
    L = plan.scale
    det, skipped = {}, []

    def put(name, value):
        det[name] = float(value)

    for key, Q in plan.three_pole_circles.items():
        i, j, k = key
        A, B, C = plan.circle_coefficients(*key)
        for pair in ((i, j), (i, k), (j, k)):
            z = plan.relative_pole(*pair)
            put(f"Q{key} through p{pair}", _on(Q, z, L))
            terms = abs(A) * abs(z) ** 2 + 2 * abs(B) * abs(z) + abs(C)
            res = A * z * z.conjugate() + B.conjugate() * z - B * z.conjugate() + C
            put(f"(4.7) of Q{key} at p{pair}", abs(res) / terms if terms else 0.0)
        cs = [plan.spiral_constants[x] for x in key]
        ws = [plan._w[x] for x in key]
        nA = max(abs(x - y) for x, y in itertools.combinations(cs, 2)) ** 2
        nC = max(abs(x - y) for x, y in itertools.combinations(ws, 2)) ** 2
        put(f"A of Q{key} imaginary", abs(A.real) / nA if nA else 0.0)
        put(f"C of Q{key} imaginary", abs(C.real) / nC if nC else 0.0)
        s = plan.target_points[key]
        if is_finite_point(s):
            put(f"s{key} on Q{key}", _on(Q, s, L))
            for o in key:
                others = [x for x in key if x != o]
                try:
                    s2 = plan.target_point_from(o, *others)
                except ValueError:
                    skipped.append(f"s{key} from observer {o}: not finite")
                    continue
                put(f"s{key} same from observer {o}", abs(s2 - s) / max(L, abs(s)))
        else:
            skipped.append(f"s{key}: {s.kind} ({s.reason})")
    for key, v in plan.four_poles.items():
        line = plan.target_lines[key]
        if is_finite_point(v):
            for tr in itertools.combinations(key, 3):
                put(f"v{key} on Q{tr}", _on(plan.three_pole_circles[tr], v, max(L, abs(v))))
            put(f"v{key} on its target line", _on(line, v, max(L, abs(v))))
        else:
            all_lines = all(isinstance(plan.three_pole_circles[tr], Line)
                            for tr in itertools.combinations(key, 3))
            if v.kind == "infinite":
                put(f"v{key} at infinity: all four circles are lines", 0.0 if all_lines else math.inf)
            else:
                skipped.append(f"v{key}: {v.kind} ({v.reason})")
        for tr, s in line.target_points.items():
            if line.at_infinity:
                put(f"s{tr} on target line {key} (at infinity)",
                    0.0 if not is_finite_point(s) else math.inf)
            elif is_finite_point(s):
                put(f"s{tr} on target line {key}", _on(line, s, max(L, abs(s))))
            elif s.kind == "infinite" and s.direction is not None:
                put(f"s{tr} (at infinity) parallel to target line {key}",
                    abs((s.direction * line.direction.conjugate()).imag))
            elif s.kind == "undetermined" and s.direction is not None:
                # any point of the line Q is a target point: Q must be the target line
                put(f"s{tr} (undetermined on Q{tr}) Q{tr} parallel to target line {key}",
                    abs((s.direction * line.direction.conjugate()).imag))
            else:
                skipped.append(f"s{tr} on target line {key}: {s.kind}")
    if det:
        worst = max(det, key=det.get)
        mv = det[worst]
    else:
        worst, mv = "nothing to check", 0.0
    return PlanCheck(mv, worst, det, skipped)
