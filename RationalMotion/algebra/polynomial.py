"""Univariate polynomials with exact or float coefficients.

Coefficients are stored lowest degree first, as in ``numpy.polynomial``.
``int`` and ``fractions.Fraction`` coefficients stay exact through every
operation (sum, product, exact division, derivative, gcd); floats give floats.
The gcd and the root isolation are exact and written in plain Python
(:mod:`RationalMotion.algebra.exact`: integer pseudo-remainder sequences and
Sturm sequences); the package needs numpy only.

>>> p = Poly([1, 0, 1])          # 1 + t^2
>>> (p * Poly([0, 1])).coeffs    # t + t^3
(0, 1, 0, 1)
>>> p(2)
5
"""
from __future__ import annotations

import math
import numbers
from fractions import Fraction

import numpy as np

from . import exact as _exact

__all__ = ["Poly", "as_poly", "poly_gcd", "is_exact_number", "to_fraction",
           "check_coefficients"]


def is_exact_number(c) -> bool:
    """True for ``int`` and ``Fraction`` (and numpy integers), False otherwise."""
    return isinstance(c, (numbers.Rational, np.integer)) and not isinstance(c, bool)


def to_fraction(c) -> Fraction:
    """The exact rational value of an int, Fraction or (binary) float."""
    if isinstance(c, (np.floating, np.integer)):
        c = c.item()
    return Fraction(c)


def _clean(c, what):
    """Validate one coefficient; return it as int/Fraction/float."""
    if isinstance(c, bool):
        raise ValueError(f"{what}: got the boolean {c!r}; give a number")
    if isinstance(c, np.generic):
        c = c.item()
    if isinstance(c, numbers.Rational):
        return c if isinstance(c, (int, Fraction)) else Fraction(c)
    if isinstance(c, numbers.Real):
        c = float(c)
        if not math.isfinite(c):
            raise ValueError(f"{what}: coefficient {c!r} is not finite; "
                             "give finite numbers (no NaN or inf)")
        return c
    raise ValueError(f"{what}: coefficient {c!r} of type {type(c).__name__} is not "
                     "a real number; give int, Fraction or float")


def check_coefficients(seq, what="polynomial"):
    """Turn ``seq`` (a number or a flat sequence of numbers) into a tuple.

    Raises ValueError naming ``what`` for nested/ragged data, NaN, inf or
    non-numbers.
    """
    if isinstance(seq, Poly):
        return seq.coeffs
    if isinstance(seq, (numbers.Number, np.generic)) and not isinstance(seq, (list, tuple)):
        seq = [seq]
    if isinstance(seq, np.ndarray):
        if seq.ndim != 1:
            raise ValueError(f"{what}: expected a flat coefficient list, got an array "
                             f"of shape {seq.shape}")
        seq = seq.tolist()
    try:
        items = list(seq)
    except TypeError:
        raise ValueError(f"{what}: expected a coefficient list (lowest degree first), "
                         f"got {seq!r}") from None
    if not items:
        raise ValueError(f"{what}: the coefficient list is empty; give at least one "
                         "coefficient, e.g. [0] for the zero polynomial")
    out = []
    for c in items:
        if isinstance(c, (list, tuple, np.ndarray)):
            raise ValueError(f"{what}: expected a flat coefficient list, but an entry is "
                             f"the sequence {c!r}; the data is nested or ragged")
        out.append(_clean(c, what))
    return tuple(out)


class Poly:
    """A univariate polynomial, coefficients lowest degree first.

    Immutable; trailing zero coefficients are dropped (the zero polynomial has
    ``coeffs == (0,)`` and degree -1).
    """
    __slots__ = ("coeffs",)

    def __init__(self, coeffs=(0,), what="polynomial"):
        c = list(check_coefficients(coeffs, what))
        while len(c) > 1 and c[-1] == 0:
            c.pop()
        self.coeffs = tuple(int(x) if type(x) is Fraction and x.denominator == 1 else x
                            for x in c)

    @classmethod
    def _raw(cls, coeffs):
        p = object.__new__(cls)
        c = list(coeffs)
        while len(c) > 1 and c[-1] == 0:
            c.pop()
        if not c:
            c = [0]
        p.coeffs = tuple(int(x) if type(x) is Fraction and x.denominator == 1 else x
                         for x in c)
        return p

    # -- basic facts -------------------------------------------------------
    @property
    def degree(self) -> int:
        """Degree; -1 for the zero polynomial."""
        if len(self.coeffs) == 1 and self.coeffs[0] == 0:
            return -1
        return len(self.coeffs) - 1

    @property
    def is_zero(self) -> bool:
        return self.degree < 0

    @property
    def is_exact(self) -> bool:
        return all(is_exact_number(c) for c in self.coeffs)

    @property
    def lead(self):
        return self.coeffs[-1]

    def __repr__(self):
        return f"Poly({list(self.coeffs)!r})"

    def __eq__(self, other):
        if not isinstance(other, Poly):
            other = as_poly(other)
        return self.coeffs == other.coeffs

    def __hash__(self):
        return hash(self.coeffs)

    # -- arithmetic --------------------------------------------------------
    def __add__(self, other):
        other = as_poly(other)
        a, b = self.coeffs, other.coeffs
        n = max(len(a), len(b))
        return Poly._raw([(a[i] if i < len(a) else 0) + (b[i] if i < len(b) else 0)
                          for i in range(n)])

    __radd__ = __add__

    def __neg__(self):
        return Poly._raw([-c for c in self.coeffs])

    def __sub__(self, other):
        return self + (-as_poly(other))

    def __rsub__(self, other):
        return as_poly(other) - self

    def __mul__(self, other):
        if isinstance(other, (numbers.Number, np.generic)):
            return Poly._raw([c * other for c in self.coeffs])
        other = as_poly(other)
        a, b = self.coeffs, other.coeffs
        out = [0] * (len(a) + len(b) - 1)
        for i, ai in enumerate(a):
            if ai == 0:
                continue
            for j, bj in enumerate(b):
                out[i + j] += ai * bj
        return Poly._raw(out)

    __rmul__ = __mul__

    def __pow__(self, n: int):
        out = Poly._raw([1])
        for _ in range(n):
            out = out * self
        return out

    def __call__(self, t):
        """Evaluate by Horner's rule; works for scalars (exactly) and arrays."""
        if isinstance(t, np.ndarray):
            acc = np.zeros_like(t, dtype=np.result_type(t, float))
            for c in reversed(self.coeffs):
                acc = acc * t + float(c)
            return acc
        acc = 0
        for c in reversed(self.coeffs):
            acc = acc * t + c
        return acc

    def deriv(self):
        """The derivative d/dt."""
        if len(self.coeffs) == 1:
            return Poly._raw([0])
        return Poly._raw([i * c for i, c in enumerate(self.coeffs)][1:])

    def exact(self):
        """The same polynomial with Fraction coefficients (floats exactly)."""
        return Poly._raw([to_fraction(c) for c in self.coeffs])

    def as_float(self):
        return Poly._raw([float(c) for c in self.coeffs])

    def divmod(self, other):
        """Polynomial long division ``self = q * other + r``.

        Exact for exact inputs.
        """
        other = as_poly(other)
        if other.is_zero:
            raise ZeroDivisionError("division by the zero polynomial")
        r = list(self.coeffs)
        db = other.degree
        lead = other.lead
        exact = self.is_exact and other.is_exact
        q = [0] * max(len(r) - db, 1)
        for i in range(len(r) - 1, db - 1, -1):
            c = r[i]
            if c == 0:
                continue
            f = Fraction(c) / lead if exact else c / lead
            if exact and f.denominator == 1:
                f = int(f)
            q[i - db] = f
            for j, bj in enumerate(other.coeffs):
                r[i - db + j] -= f * bj
            r[i] = 0
        return Poly._raw(q), Poly._raw(r[:max(db, 1)] if db > 0 else [0])

    def exact_div(self, other):
        """``self / other`` where ``other`` is known to divide ``self``."""
        q, r = self.divmod(other)
        if not r.is_zero:
            if self.is_exact and as_poly(other).is_exact:
                raise ValueError(f"{other} does not divide {self}")
        return q

    def monic(self):
        if self.is_zero:
            return self
        lead = Fraction(self.lead) if self.is_exact else self.lead
        return Poly._raw([c / lead for c in self.coeffs])

    def compose_affine(self, a, b):
        """p(a + b s) as a polynomial in s."""
        out = Poly._raw([0])
        lin = Poly._raw([a, b])
        for c in reversed(self.coeffs):
            out = out * lin + c
        return out

    def reversed(self, n: int):
        """``s^n p(1/s)`` (requires ``n >= degree``): the coefficients reversed."""
        if n < self.degree:
            raise ValueError(f"cannot reverse degree {self.degree} in degree {n}")
        c = list(self.coeffs) + [0] * (n + 1 - len(self.coeffs))
        return Poly._raw(c[::-1])

    def to_sympy(self, t):
        """The same polynomial as a ``sympy.Poly`` over QQ (a test convenience; sympy is
        imported only when this is called)."""
        import sympy
        fr = [to_fraction(c) for c in reversed(self.coeffs)]
        return sympy.Poly([sympy.Rational(f.numerator, f.denominator) for f in fr], t,
                          domain=sympy.QQ)

    def real_roots_in(self, t0, t1, closed=True):
        """Distinct real roots in the interval, as sorted floats (each within one ulp).

        Exact isolation by Sturm sequences of the square-free part and exact
        bisection (:func:`~RationalMotion.algebra.exact.real_roots`); a root at an
        end is found exactly.  Float coefficients and ends are taken at their exact
        binary value.

        >>> Poly([-2, 0, 1]).real_roots_in(0, 2)
        [1.4142135623730951]
        """
        if self.is_zero:
            raise ValueError("the zero polynomial vanishes everywhere")
        if self.degree == 0:
            return []
        return _exact.real_roots(self.coeffs, to_fraction(t0), to_fraction(t1), closed)

    def real_root_count(self, t0, t1, closed=True):
        """Number of distinct real roots in ``[t0, t1]`` (exact, Sturm's theorem).

        >>> Poly([0, -1, 0, 1]).real_root_count(-1, 1)
        3
        """
        if self.is_zero:
            raise ValueError("the zero polynomial vanishes everywhere")
        return _exact.real_root_count(self.coeffs, to_fraction(t0), to_fraction(t1), closed)

    def roots(self):
        """All complex roots with multiplicity, real ones first (sorted).

        Exact data: square-free factors (exact), their number of real roots
        (exact, Sturm), the roots as companion-matrix eigenvalues polished by
        Newton's method: near double precision for each factor's simple roots
        (:func:`~RationalMotion.algebra.exact.complex_roots`).

        >>> Poly([1, 0, 1]).roots()
        [-1j, 1j]
        """
        if self.degree <= 0:
            return []
        return _exact.complex_roots(self.coeffs)


def as_poly(x, what="polynomial") -> Poly:
    """Coerce a number, coefficient list or Poly to Poly."""
    if isinstance(x, Poly):
        return x
    return Poly(x, what)


def poly_gcd(*polys) -> Poly:
    """Monic greatest common divisor of polynomials over Q (exact, integer PRS).

    Float coefficients are taken at their exact binary values, so a common
    factor of float polynomials is found only if it is exact.

    >>> poly_gcd(Poly([-1, 0, 1]), Poly([1, 2, 1]))   # (t^2-1), (t+1)^2
    Poly([1, 1])
    """
    nz = [as_poly(p) for p in polys if not as_poly(p).is_zero]
    if not nz:
        return Poly([0])
    if any(p.degree == 0 for p in nz):
        return Poly([1])
    return Poly._raw(_exact.gcd_q(*[p.coeffs for p in nz]))
