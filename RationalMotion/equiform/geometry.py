"""The plan's geometric elements: circles, lines, target lines, special points (seed 002).

Lines are stored with a canonical direction (see :class:`Line`), so the same
line prints the same on every platform.
"""
from __future__ import annotations

import cmath
import numbers
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Circle", "Line", "TargetLine", "SpecialPoint", "is_finite_point",
           "canonical_direction"]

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


#: A direction component below this (of a unit direction) counts as zero.
DIRECTION_ZERO = 1e-12


def canonical_direction(d):
    """The unit direction ``+-d/|d|`` whose first nonzero component is positive.

    The real part decides unless it is below :data:`DIRECTION_ZERO` (then the
    imaginary part does, and the tiny real part is set to 0).

    >>> canonical_direction(-1 + 0j), canonical_direction(1e-17 - 2j)
    ((1+0j), 1j)
    """
    u = complex(d) / abs(d)
    if abs(u.real) <= DIRECTION_ZERO:
        return 1j
    u = u if u.real > 0 else -u
    return complex(u.real, u.imag + 0.0)          # no -0.0 in a printed direction


@dataclass(frozen=True)
class Line:
    """The line through ``point`` with ``direction`` (complex, normalised to |.| = 1).

    A line has no orientation, so the direction is made canonical: unit length
    and first nonzero component positive (a real part below ``1e-12`` counts
    as zero), i.e. its angle lies in ``(-90, 90]`` degrees.  The same line then
    prints the same on every platform, whatever the sign rounding gave.

    >>> Line(0, 2).direction
    (1+0j)
    >>> Line(0, -3).direction, Line(0, -2j).direction, Line(0, -1e-17 - 1j).direction
    ((1+0j), 1j, 1j)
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
            object.__setattr__(self, "direction", canonical_direction(d))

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

