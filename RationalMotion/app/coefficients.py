"""Coefficient polynomials as editable text (the Motion object's properties).

A polynomial is stored as a comma-separated list of numbers, lowest degree
first (MATH.md): ``"1, 0, -1/2"`` is ``1 - t^2/2``.  Integers and fractions
stay exact (``int`` / ``Fraction``); a number written with a decimal point or
an exponent becomes a ``float``.  An empty text is the zero polynomial.

>>> parse_polynomial("1, 0, -1/2")
[1, 0, Fraction(-1, 2)]
>>> format_polynomial([Fraction(3, 4), 0, 2.5])
'3/4, 0, 2.5'
"""
from fractions import Fraction
import numbers
import re

__all__ = ["parse_polynomial", "format_polynomial", "parse_number"]

_INT = re.compile(r"^[+-]?\d+$")
_FRAC = re.compile(r"^([+-]?\d+)\s*/\s*([+-]?\d+)$")


def parse_number(text, what="coefficient"):
    """One coefficient: ``3``, ``-1/2`` (exact) or ``0.25``, ``1e-3`` (float)."""
    s = text.strip()
    if _INT.match(s):
        return int(s)
    m = _FRAC.match(s)
    if m:
        den = int(m.group(2))
        if den == 0:
            raise ValueError(f"{what}: '{s}' divides by zero; write a non-zero denominator")
        q = Fraction(int(m.group(1)), den)
        return q.numerator if q.denominator == 1 else q
    try:
        x = float(s)
    except ValueError:
        raise ValueError(f"{what}: could not read '{s}' as a number; write numbers like "
                         "3, -1/2 or 0.25, separated by commas, lowest degree first") from None
    if x != x or x in (float("inf"), float("-inf")):
        raise ValueError(f"{what}: '{s}' is not a finite number")
    return x


def parse_polynomial(text, what="polynomial"):
    """Comma- (or semicolon-) separated coefficients, lowest degree first.

    Returns a list of int/Fraction/float; ``[0]`` for an empty text.  Raises
    ValueError naming the term that could not be read.
    """
    if text is None:
        return [0]
    s = str(text).strip()
    if s.startswith("[") and s.endswith("]"):
        s = s[1:-1]
    if not s:
        return [0]
    parts = re.split(r"[,;]", s)
    out = []
    for i, part in enumerate(parts):
        if not part.strip():
            raise ValueError(f"{what}: term {i + 1} of '{text}' is empty; remove the "
                             "extra comma or write 0")
        out.append(parse_number(part, f"{what}, term {i + 1} (coefficient of t^{i})"))
    return out


def _format_number(c):
    if isinstance(c, bool):
        c = int(c)
    if isinstance(c, Fraction):
        return str(c.numerator) if c.denominator == 1 else f"{c.numerator}/{c.denominator}"
    if isinstance(c, numbers.Integral):
        return str(int(c))
    if isinstance(c, numbers.Rational):
        return _format_number(Fraction(c.numerator, c.denominator))
    return repr(float(c))                    # "2.0" stays a float when parsed back


def format_polynomial(coeffs):
    """The inverse of :func:`parse_polynomial` (exact numbers round-trip exactly)."""
    coeffs = list(getattr(coeffs, "coeffs", coeffs))
    if not coeffs:
        return "0"
    return ", ".join(_format_number(c) for c in coeffs)
