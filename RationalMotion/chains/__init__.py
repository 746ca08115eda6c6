"""Envelopes of kinematic chains and their evolutoids.

After E. Mueller-Pfeiffer, *Ueber Huellbahnen endlicher kinematischer Ketten*
(seed ``001``; MATH.md section 4).  Equation numbers ``(1)`` ... ``(9)`` refer
to that paper; its reference ``[3]`` (Math. Nachr. 27, 1964) is not in the
seeds, so the link between evolutoids and the characteristic function is
derived here (section "Theory" below) and checked numerically by the tests.

Conventions
-----------
* Points of the plane are complex numbers ``z = x + i y``; curves lie in the
  plane ``z = 0`` of 3-space.  Angles are radians.
* A line with direction ``e^{i phi}`` has the normal ``n = i e^{i phi}``; its
  *support function* ``h(phi)`` is its signed distance from the origin along
  ``n``.  The point where it touches its envelope is
  ``x = h n + h' n'`` (complex: ``z = (i h - h') e^{i phi}``), and the radius
  of curvature is ``rho = h + h''``.
* Gelenkhuellbahn (envelope of a linkage, paper section 3): a chain of links
  ``(length r_j, rate w_j, phase d_j)``, link ``j`` being the vector
  ``r_j e^{i(w_j phi + d_j)}``, carries at its end point ``E(phi)`` the line
  ``T(phi)`` through ``E + offset * n`` with direction ``e^{i phi}``.  Then

      h(phi) = offset + sum_j r_j sin((w_j - 1) phi + d_j),

  a trigonometric polynomial with frequencies ``nu_j = w_j - 1``.
* Evolutoid ``K_beta`` (paper section 0): the envelope of the lines through
  the points of ``K0`` that meet its tangents under the constant angle beta,
  measured counter-clockwise from the tangent (``beta = pi/2``: the evolute).
  The line of ``K_beta`` through the point of ``K0`` at ``phi`` has the
  direction angle ``psi = phi + beta``, and

      h_beta(psi) = cos(beta) h(psi - beta) + sin(beta) h'(psi - beta),

  so a term ``e^{i nu phi}`` of ``h`` is multiplied by
  ``m(beta, nu) = (cos beta + i nu sin beta) e^{-i nu beta}``: a link keeps
  its rate, its complex amplitude ``r e^{i d}`` is multiplied by
  ``m(beta, nu)``, and the offset by ``cos beta``.  Complex ``beta`` is
  allowed (the paper's angles are complex in general); the result is then a
  *complexified* chain (complex support function).  A set of angles closed
  under complex conjugation gives a real curve again.

Paper parameters of a link
--------------------------
A link whose polodes are circles (fixed radius ``R``, rolling radius ``r``,
signed ratio ``q = r/R``, ``q > 0`` rolling inside) turns its vector with
``theta = w phi``, ``w = q/(q - 1)`` (q = 1/2, the Cardan motion, is
``w = -1``), so ``q = w/(w - 1) = lambda'/lambda`` and the characteristic
root (4) is ``zeta = i|c/(q - 1)| = i|c (w - 1)|``: ``|c|`` times the
frequency of the link in ``h``.

* The rigid link of the paper, ``lambda'/lambda = 1`` (moving circle equal
  to the fixed one), is ``q = 1``: ``|w| = infinity`` (and a centre distance
  ``R - r = 0``).  No finite rate is rigid; :meth:`Chain.from_rolling_circles`
  rejects ``q = 1`` and :class:`Chain` rejects infinite rates.
* ``w = 1`` (``q = infinity``: the fixed circle is a point) is a bar turning
  about its pivot together with ``T``; it only adds the constant
  ``r sin d`` to ``h``, exactly like ``offset``.  Root ``zeta = 0``.
* ``w = 0`` or ``w = 2`` (``nu = -1, +1``) only translate the envelope:
  ``rho = h + h''`` does not see them, so they give no root.
* Lines and logarithmic spirals as polodes (the table after eq. 4):
  :meth:`Chain.from_polodes`.  A link vector ``P(phi) e^{kappa phi}``
  (polynomial ``P``, complex ``kappa``) adds ``p(phi) e^{mu phi}`` + conjugate
  to ``h`` (``mu = kappa - i``); a term of ``rho`` of degree ``h`` gives the
  root ``c mu`` of multiplicity ``h + 1``.  The common cycloid (a circle
  on a line) is ``P = r (i - phi)``, ``kappa = 0``.

Modules: :mod:`.chain` (the chain and its envelope), :mod:`.curves`
(evolutoids of planar curves), :mod:`.similarity` (the matcher),
:mod:`.roots` (characteristic roots, systems 8 and 9, the beta solver).

Theory: evolutoids similar to K0 (eqs. 4-9)
-------------------------------------------
A direct similarity ``z -> S e^{i a} z + w`` maps a term ``e^{i nu phi}`` of
``h`` to ``S e^{-i nu a} e^{i nu phi}`` and adds a term of frequency 1
(translation).  The iterated evolutoid multiplies it by
``prod_j m(beta_j, nu) = C P(i nu) e^{-i nu B}`` with ``C = prod sin beta_j``,
``B = sum beta_j`` and ``P(x) = prod_j (x + cot beta_j)``.  So
``K_{beta_1..beta_n}`` is ``S e^{i a}`` times ``K0`` (plus a translation) iff
for every frequency ``nu`` of ``rho``

    P(i nu) = (S/C) e^{i c nu},     c = B - a.

With ``zeta = i c nu`` this is ``g(zeta) = 0`` for the characteristic
function ``g(zeta) = Cbar e^zeta + zeta^n + tau_1 zeta^(n-1) + ... + tau_n``
with ``tau_j = c^j sigma_j`` (``sigma_j`` the elementary symmetric functions
of ``cot beta_j``) and ``Cbar = -c^n S/C``.  The roots are the paper's
``zeta_k, conj(zeta_k)`` (4) and the real ``xi_l`` (table), and the scheme of
(8) is ``c -> 1/Cbar, tau_j/Cbar -> tau -> sigma -> beta -> S``; the
similarity turns by ``a = sum(beta_j) - c``.  For ``c = 0`` the condition is
polynomial: ``P(zeta) - S/C`` has the roots ``zeta_k(c=1)``, ``sigma_n`` is
free and ``S = C (sigma_n - sigma_hat_n)``; ``S = 0`` makes ``K`` a point.

>>> astroid = Chain([(1, -1, 0)])            # Cardan motion, q = 1/2
>>> ev = evolutoid(astroid, math.pi / 2)     # its evolute
>>> round(similarity(astroid, ev).scale, 9)
2.0
"""
from __future__ import annotations

import math  # noqa: F401  (the examples above use it)

from .chain import Chain, Link, Polodes, evolutoid_multiplier, MAX_RATE_DENOMINATOR
from .curves import PlanarCurve, evolutoid, iterated_evolutoid
from .similarity import Similarity, similarity
from .roots import (characteristic_root, characteristic_roots, system8, solve_system8,
                    system9, solve_system9, special_c_values, angles_from_sigma,
                    similar_evolutoids, point_evolutoids, EvolutoidSimilarity)

__all__ = [
    "Chain", "Link", "Polodes", "PlanarCurve", "evolutoid", "iterated_evolutoid", "similarity",
    "Similarity", "characteristic_root", "characteristic_roots", "system8",
    "solve_system8", "system9", "solve_system9", "special_c_values",
    "angles_from_sigma", "similar_evolutoids", "point_evolutoids",
    "EvolutoidSimilarity", "evolutoid_multiplier", "MAX_RATE_DENOMINATOR",
]
