"""Exact complex polynomials (real and imaginary coefficient lists) and time arrays.

Python has no exact complex type: a complex polynomial is kept as two real
coefficient tuples, so int and Fraction coefficients stay exact.
"""
from __future__ import annotations

import cmath
import math
import numbers
from fractions import Fraction

import numpy as np

_EPS = float(np.finfo(float).eps)
_ZERO_FACTOR = 64.0          # |P(t)| <= 64 eps * (|P|)(|t|) counts as P(t) == 0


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


def _out(x, scalar):
    return complex(x) if scalar else x

