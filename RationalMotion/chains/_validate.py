"""Input checks and exact-number helpers shared by the chain modules (seed 001)."""
from __future__ import annotations

import math
import numbers
from fractions import Fraction

import numpy as np

#: Largest denominator for which a float rate is read as an exact rational
#: (``0.5 -> 1/2``, ``1/3 -> Fraction(1, 3)``: the float must be the double
#: nearest to ``p/q``).
MAX_RATE_DENOMINATOR = 1000


def _real(value, what):
    """A finite real number from ``value`` (int, Fraction, float, numpy scalar)."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{what} = {value!r} is not a real number; give an int, "
                         "Fraction or float")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{what} = {value!r} is not finite; give a finite number "
                         "(no NaN or inf)")
    return value


def _angle(beta, what="beta"):
    """A finite real or complex angle as Python complex/float."""
    if isinstance(beta, np.generic):
        beta = beta.item()
    if isinstance(beta, bool) or not isinstance(beta, numbers.Number):
        raise ValueError(f"{what} = {beta!r} is not a number; give a real or complex angle "
                         "in radians")
    b = complex(beta)
    if not (math.isfinite(b.real) and math.isfinite(b.imag)):
        raise ValueError(f"{what} = {beta!r} is not finite; give a finite angle")
    return b.real if b.imag == 0 else b


def _phi_array(phi, what="phi"):
    scalar = np.ndim(phi) == 0
    try:
        a = np.asarray(phi, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: could not read {phi!r} as real numbers") from None
    if a.ndim > 1:
        raise ValueError(f"{what}: expected a scalar or a 1-D array, got shape {a.shape}; "
                         "flatten it first")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what}: contains NaN or inf; give finite angles")
    return np.atleast_1d(a), scalar


def _exact_rate(rate):
    """The rate as a Fraction if it is exactly rational (see MAX_RATE_DENOMINATOR)."""
    if isinstance(rate, (int, np.integer)):
        return Fraction(int(rate))
    if isinstance(rate, Fraction):
        return rate
    if isinstance(rate, numbers.Rational):
        return Fraction(rate.numerator, rate.denominator)
    x = float(rate)
    f = Fraction(x).limit_denominator(MAX_RATE_DENOMINATOR)
    return f if float(f) == x else None


def _exact_number(x):
    """A Fraction for ints, Fractions and floats (floats at their binary value)."""
    if isinstance(x, np.generic):
        x = x.item()
    return Fraction(x)


def _gcd_fractions(values):
    g = Fraction(0)
    for v in values:
        g = Fraction(math.gcd(g.numerator * v.denominator, v.numerator * g.denominator),
                     g.denominator * v.denominator)
    return g

