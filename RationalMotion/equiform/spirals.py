"""The substitute spiral motion of an instant, its logarithmic spirals, and the points q_ab.

Seed 002 §2 and §3: at every instant an equiform motion has the velocity
field of a spiral motion about its pole, ``z' = c (z - p)`` (2.3).
Integrating it with ``c`` and ``p`` frozen gives the substitute spiral motion
(Ersatzspiralung, 2.4)

    z(s) = p + e^{c s} (z0 - p),     s = t - t0,

whose paths are the logarithmic spirals ``L`` about ``p`` through the points
``z0``; each touches the path ``K`` of its point (same point, same velocity
at ``s = 0``; the contact is of first order in general).  The paper prints
(2.4) as ``z = e^{c(t - t0)} (a0 z' + b0)``, i.e. with the pole at the origin;
the form above holds for any pole.  For ``sigma = +-pi/2`` (c imaginary) the
spirals are circles (a rotation about p), for ``sigma = 0, pi`` rays (a
dilation).

The second intersection ``q_ab`` of the three-pole circle ``Q`` and the
Apollonius circle ``R`` of two systems is the point where the velocities
are opposite (§3, Abb. 2): ``c1 (q - p1) = -c2 (q - p2)``, so

    q_ab = (c1 p1 + c2 p2) / (c1 + c2)

(``p_ab = (c1 p1 - c2 p2)/(c1 - c2)`` is the first, with equal velocities).

>>> m = SpiralMotion(1j, 0)                        # a rotation about 0
>>> abs(m.position(1, math.pi) + 1) < 1e-15        # half a turn
True
"""
from __future__ import annotations

import cmath
import math

import numpy as np

from .geometry import SpecialPoint, _points
from .polynomials import _times

__all__ = ["SpiralMotion", "substitute_spiral_motion", "osculating_spiral",
           "opposite_velocity_point"]


class SpiralMotion:
    """The spiral motion ``z(s) = p + e^{c s} (z0 - p)`` (2.4) with spiral constant ``c``.

    ``c = rho e^{i sigma}`` (nonzero) and pole ``p`` are those of an instant
    ``t0`` of an equiform motion (``s = t - t0``); every point moves on a
    logarithmic spiral about ``p`` whose tangents meet the polar rays under
    the angle ``sigma`` (2.3).

    >>> m = SpiralMotion(1 + 1j, 2j)
    >>> m.velocity(2j + 1) == (1 + 1j)             # c (z - p)
    True
    """

    def __init__(self, c, p, t0=None):
        c, p = complex(_points(c, "c")), complex(_points(p, "p"))
        if c == 0:
            raise ValueError("SpiralMotion: c = 0 is an instantaneous translation (pole at "
                             "infinity); there is no spiral motion")
        self.c, self.p, self.t0 = c, p, (None if t0 is None else float(t0))

    def __repr__(self):
        when = "" if self.t0 is None else f", t0={self.t0!r}"
        return f"SpiralMotion(c={self.c!r}, p={self.p!r}{when})"

    def position(self, z0, s):
        """Where the point at ``z0`` (time t0) is after the time ``s``: ``p + e^{c s}(z0 - p)``.

        >>> abs(SpiralMotion(1, 0).position(2, math.log(3)) - 6) < 1e-14   # dilation by e^s = 3
        True
        """
        z = _points(z0, "z0")
        ss, scalar = _times(s, "s")
        w = self.p + np.exp(self.c * ss) * (z - self.p)
        return complex(w) if np.ndim(w) == 0 else w

    def velocity(self, z):
        """``c (z - p)`` (2.3): the velocity field, equal to the motion's at t0.

        >>> SpiralMotion(2j, 1).velocity(2)
        2j
        """
        v = self.c * (_points(z, "z") - self.p)
        return complex(v) if np.ndim(v) == 0 else v

    def default_range(self, turn=math.pi, growth=8.0):
        """A range ``(-s1, s1)`` drawing up to ``turn`` radians each way, scale factor <= growth.

        >>> SpiralMotion(1j, 0).default_range()                # a rotation: half a turn
        (-3.141592653589793, 3.141592653589793)
        """
        bounds = []
        if abs(self.c.imag) > 1e-12 * abs(self.c):
            bounds.append(turn / abs(self.c.imag))
        if abs(self.c.real) > 1e-12 * abs(self.c):
            bounds.append(math.log(growth) / abs(self.c.real))
        s1 = min(bounds)
        return (-s1, s1)

    def spiral(self, z0, s_range=None, samples=129):
        """Points (complex, N) of the logarithmic spiral L through ``z0`` about the pole (2.4).

        ``s_range`` defaults to :meth:`default_range`.  ``z0 = p`` gives the
        pole itself (a point).

        >>> L = SpiralMotion(0.2 + 1j, 0).spiral(1, (0, 1), 3)
        >>> bool(abs(abs(L[-1]) - math.exp(0.2)) < 1e-15)    # |z - p| ~ e^{rho cos(sigma) s}
        True
        """
        s0, s1 = self.default_range() if s_range is None else (float(v) for v in s_range)
        if not s1 > s0:
            raise ValueError(f"s_range = {s_range!r}: need s0 < s1")
        samples = int(samples)
        if samples < 2:
            raise ValueError(f"samples = {samples}: give at least 2")
        return self.position(z0, np.linspace(s0, s1, samples))


def substitute_spiral_motion(motion, t0):
    """The substitute spiral motion (Ersatzspiralung, 2.4) of an EquiformMotion at ``t0``.

    >>> from RationalMotion.equiform import EquiformMotion
    >>> substitute_spiral_motion(EquiformMotion([1, 1j], [0, 1]), 0)
    SpiralMotion(c=1j, p=1j, t0=0.0)
    """
    return SpiralMotion(motion.spiral_constant(t0), motion.pole(t0), t0)


def osculating_spiral(motion, z_prime, t0, s_range=None, samples=129):
    """The spiral L (2.4) of the moving point ``z_prime`` at ``t0``: points, complex (N,).

    It passes through the point's position at ``t0`` and touches its path K
    there (same velocity; first-order contact), a logarithmic spiral about
    the pole ``p(t0)``.

    >>> from RationalMotion.equiform import EquiformMotion
    >>> L = osculating_spiral(EquiformMotion([1, 1j], [0, 1]), 0, 0, (-1, 1), 3)
    >>> bool(abs(L[1] - 0) < 1e-15)                        # s = 0: the point itself
    True
    """
    m = substitute_spiral_motion(motion, t0)
    return m.spiral(motion.position(z_prime, t0), s_range, samples)


def opposite_velocity_point(c1, p1, c2, p2, rtol=1e-12):
    """``q = (c1 p1 + c2 p2)/(c1 + c2)``: the velocities ``c_k (z - p_k)`` are opposite (§3).

    The second intersection of Q12 and R12 (the first is p12).  ``c1 + c2 =
    0``: a :class:`SpecialPoint` at infinity.

    >>> q = opposite_velocity_point(1j, 1j, 1, 0)
    >>> q, 1j * (q - 1j) + 1 * (q - 0)                     # velocities sum to 0
    ((-0.5+0.5j), 0j)
    """
    s = c1 + c2
    if abs(s) <= rtol * max(abs(c1), abs(c2)):
        return SpecialPoint("infinite", None, "c1 + c2 = 0: the velocities are opposite only "
                            "at infinity")
    return (c1 * p1 + c2 * p2) / s
