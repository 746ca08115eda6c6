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

from .geometry import Circle, Line, TargetLine, SpecialPoint, is_finite_point
from .motion import EquiformMotion
from .plan import PolePlan
from .check import PlanCheck, check_plan
from .spirals import (SpiralMotion, substitute_spiral_motion, osculating_spiral,
                      opposite_velocity_point)

__all__ = ["MAX_SYSTEMS", "Circle", "Line", "TargetLine", "SpecialPoint",
           "EquiformMotion", "PolePlan", "PlanCheck", "check_plan", "is_finite_point",
           "SpiralMotion", "substitute_spiral_motion", "osculating_spiral",
           "opposite_velocity_point"]

#: The FreeCAD object limits a pole plan to this many systems (fixed frame included).
#: The pure-math :class:`PolePlan` does not enforce it.
MAX_SYSTEMS = 8
