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

import cmath
import math
import numbers
from fractions import Fraction
from typing import NamedTuple

import numpy as np

__all__ = [
    "Chain", "Link", "PlanarCurve", "evolutoid", "iterated_evolutoid", "similarity",
    "Similarity", "characteristic_root", "characteristic_roots", "system8",
    "solve_system8", "system9", "solve_system9", "special_c_values",
    "angles_from_sigma", "similar_evolutoids", "point_evolutoids",
    "EvolutoidSimilarity", "evolutoid_multiplier", "MAX_RATE_DENOMINATOR",
]

#: Largest denominator for which a float rate is read as an exact rational
#: (``0.5 -> 1/2``, ``1/3 -> Fraction(1, 3)``: the float must be the double
#: nearest to ``p/q``).
MAX_RATE_DENOMINATOR = 1000

# a term of h whose amplitude is below this fraction of the largest is absent
_PRESENT_RTOL = 1e-13


# ---------------------------------------------------------------------------
# input validation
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


class Link(NamedTuple):
    """One link ``length * exp(i (rate * phi + phase))`` of a :class:`Chain`."""
    length: float
    rate: float
    phase: float


def evolutoid_multiplier(beta, nu):
    """Factor ``m(beta, nu) = (cos beta + i nu sin beta) e^{-i nu beta}`` of a term.

    The support function term ``e^{i nu phi}`` of a curve becomes
    ``m(beta, nu) e^{i nu psi}`` in its evolutoid ``K_beta`` (psi = phi + beta is
    the new line's direction angle); derived from
    ``h_beta(psi) = cos(beta) h(psi - beta) + sin(beta) h'(psi - beta)``.

    >>> float(abs(evolutoid_multiplier(math.pi / 2, -2)))     # the astroid's evolute: twice
    2.0
    """
    b = complex(beta)
    nu = np.asarray(nu, dtype=float)
    return (np.cos(b) + 1j * nu * np.sin(b)) * np.exp(-1j * nu * b)


# ---------------------------------------------------------------------------
# the chain
class Chain:
    """Envelope ``K0`` of the line ``T`` carried by a linkage (Gelenkhuellbahn, paper §3).

    ``links`` is a non-empty list of ``(length, rate, phase)``: link ``j`` is
    the vector ``length_j e^{i(rate_j phi + phase_j)}``; the end point is
    ``E(phi) = sum_j link_j``; ``T(phi)`` passes through
    ``E + offset * n(phi)``, ``n = i e^{i phi}``, with direction ``e^{i phi}``.
    Support function (signed distance of T from the origin along n):

        h(phi) = offset + sum_j length_j sin((rate_j - 1) phi + phase_j).

    Rates may be any finite reals; exact rational rates (int, Fraction, or a
    float that is the double nearest to ``p/q`` with ``q <= 1000``) make the
    envelope a closed rational curve (:meth:`envelope_curve`).  ``rate = 1``
    is a bar turning with T (same as an offset ``length sin(phase)``);
    ``rate = 0`` or ``2`` translate K0.  Evolutoids with complex angles give
    *complexified* chains (``is_real`` False): their support and envelope
    are complex-valued and they have no ``links``.

    >>> c = Chain([(1, -1, 0)])                  # the Cardan motion: an astroid
    >>> math.isclose(c.support(0.3), math.sin(-2 * 0.3))
    True
    >>> c.envelope(0.0).round(12).tolist()       # a cusp: 3/2 + 1/2
    [2.0, 0.0]
    """

    def __init__(self, links, offset=0.0):
        if isinstance(links, np.ndarray):
            if links.ndim != 2 or links.shape[1] != 3:
                raise ValueError(f"links: expected an array of shape (n, 3) = "
                                 f"(length, rate, phase) rows, got shape {links.shape}")
            links = links.tolist()
        try:
            links = list(links)
        except TypeError:
            raise ValueError(f"links = {links!r} is not a list of (length, rate, phase) "
                             "triples") from None
        if not links:
            raise ValueError("links is empty: a chain needs at least one link "
                             "(length, rate, phase); e.g. Chain([(1, -1, 0)]) is the astroid")
        parsed = []
        for j, lk in enumerate(links):
            try:
                items = list(lk)
            except TypeError:
                raise ValueError(f"link {j} = {lk!r} is not a (length, rate, phase) "
                                 "triple") from None
            if len(items) != 3:
                raise ValueError(f"link {j} = {lk!r} has {len(items)} values; each link must "
                                 "be (length, rate, phase)")
            length = _real(items[0], f"link {j} length")
            try:
                rate = _real(items[1], f"link {j} rate")
            except ValueError as e:
                if isinstance(items[1], numbers.Real) and math.isinf(float(items[1])):
                    raise ValueError(
                        f"link {j} rate = {items[1]!r}: an infinite rate is the paper's rigid "
                        "link (lambda'/lambda = 1: rolling circle equal to the fixed circle, "
                        "centre distance 0), which cannot roll; remove the link") from e
                raise
            phase = _real(items[2], f"link {j} phase")
            parsed.append((length, rate, phase))
        offset = _real(offset, "offset")

        self._links = tuple(Link(float(a), float(b), float(c)) for a, b, c in parsed)
        self._raw_rates = tuple(b for _, b, _ in parsed)
        self.offset = float(offset)
        nu_exact = []
        amps, amps_exact = [], []
        for length, rate, phase in parsed:
            e = _exact_rate(rate)
            nu_exact.append(None if e is None else e - 1)
            A = complex(float(length) * math.cos(float(phase)),
                        float(length) * math.sin(float(phase)))
            amps.append(A)
            amps_exact.append((_exact_number(length), Fraction(0)) if float(phase) == 0
                              else None)
        # the offset is the link (offset, rate 1, phase pi/2): A = i * offset
        nu_exact.append(Fraction(0))
        amps.append(complex(0.0, self.offset))
        amps_exact.append((Fraction(0), _exact_number(offset)))
        self._set_terms([float(b) - 1.0 for _, b, _ in parsed] + [0.0], nu_exact,
                        np.array(amps) / 2j, -np.conj(np.array(amps)) / 2j, amps_exact,
                        np.abs(np.array(amps)) / 2)

    # -- internal representation: h(phi) = sum ap e^{i nu phi} + am e^{-i nu phi}
    def _set_terms(self, nu, nu_exact, ap, am, amps_exact, scale):
        # scale: magnitude the rounding of ap, am is relative to (products of
        # |cos b| + |nu sin b| over the evolutoid steps), to tell zero from rounding
        self._scale = np.asarray(scale, dtype=float)
        self._nu = np.asarray(nu, dtype=float)
        self._nu_exact = list(nu_exact)
        self._ap = np.asarray(ap, dtype=complex)
        self._am = np.asarray(am, dtype=complex)
        self._amps_exact = list(amps_exact)

    @classmethod
    def _from_terms(cls, nu, nu_exact, ap, am, raw_rates, real, scale):
        obj = object.__new__(cls)
        obj._set_terms(nu, nu_exact, ap, am, [None] * len(nu), scale)
        obj._raw_rates = tuple(raw_rates)
        if real:
            A = 2j * obj._ap
            obj._links = tuple(Link(float(abs(a)), float(r), cmath.phase(a))
                               for a, r in zip(A[:-1], raw_rates))
            obj.offset = float(A[-1].imag)
            # keep the exact real form: am = conj(ap) exactly
            obj._am = np.conj(obj._ap)
            obj._ap[-1] = obj._am[-1] = obj.offset / 2
        else:
            obj._links = None
            obj.offset = None
        return obj

    def _ref_scale(self):
        return float((self._scale * (1 + np.abs(self._nu)) ** 2).max())

    # -- properties
    @property
    def links(self):
        """The links as :class:`Link` tuples (None for a complexified chain).

        >>> Chain([(1, 2, 0)]).links
        (Link(length=1.0, rate=2.0, phase=0.0),)
        """
        return self._links

    @property
    def is_real(self):
        """False for a complexified chain (an evolutoid with complex beta).

        >>> Chain([(1, -1, 0)]).evolutoid(0.5j).is_real
        False
        """
        return self._links is not None

    @property
    def rates_exact(self):
        """The rates as Fractions, or None if one of them is not rational.

        >>> Chain([(1, 0.5, 0), (1, 2, 0)]).rates_exact
        (Fraction(1, 2), Fraction(2, 1))
        """
        if any(e is None for e in self._nu_exact):
            return None
        return tuple(e + 1 for e in self._nu_exact[:-1])

    def __repr__(self):
        if self.is_real:
            return f"Chain({[tuple(lk) for lk in self._links]!r}, offset={self.offset!r})"
        return f"Chain(<complexified, {len(self._nu) - 1} links>)"

    # -- evaluation
    def _h(self, phi, k=0):
        E = np.exp(1j * np.multiply.outer(phi, self._nu))
        fp = (1j * self._nu) ** k if k else 1.0
        fm = (-1j * self._nu) ** k if k else 1.0
        h = (E * (self._ap * fp)).sum(-1) + ((self._am * fm) / E).sum(-1)
        return h.real if self.is_real else h

    def support(self, phi, derivative=0):
        """Support function ``h(phi)`` (or its ``derivative``-th derivative), paper §3.

        ``h(phi) = offset + sum_j r_j sin((w_j - 1) phi + d_j)``.

        >>> float(Chain([(2, 3, 0)], offset=1).support(0.0))
        1.0
        """
        if isinstance(derivative, bool) or not isinstance(derivative, numbers.Integral) \
                or derivative < 0:
            raise ValueError(f"derivative = {derivative!r}: give an integer >= 0")
        a, scalar = _phi_array(phi)
        h = self._h(a, int(derivative))
        return h[0] if scalar else h

    def radius_of_curvature(self, phi):
        """``rho(phi) = h + h''``, the radius of curvature of K0 (paper eq. 1 context).

        >>> float(Chain([(1, 1, math.pi / 2)]).radius_of_curvature(0.5))  # a unit circle
        1.0
        """
        a, scalar = _phi_array(phi)
        r = self._h(a) + self._h(a, 2)
        return r[0] if scalar else r

    def envelope(self, phi):
        """Points of the envelope K0 (paper §3): ``x = h n + h' n'``, shape (N, 2) or (2,).

        ``n = (-sin phi, cos phi)``; complex ``z = (i h - h') e^{i phi}``.  A
        complexified chain gives complex coordinates.

        >>> Chain([(1, 0, 0)], offset=2).envelope(math.pi / 2).round(12).tolist()
        [-1.0, 0.0]
        """
        a, scalar = _phi_array(phi)
        h, hd = self._h(a), self._h(a, 1)
        s, c = np.sin(a), np.cos(a)
        pts = np.stack([-h * s - hd * c, h * c - hd * s], axis=-1)
        return pts[0] if scalar else pts

    def end_point(self, phi):
        """The chain's end point ``E(phi) = sum_j r_j e^{i(w_j phi + d_j)}`` as (N, 2).

        >>> Chain([(1, 2, 0), (1, 0, 0)]).end_point(0.0).tolist()
        [2.0, 0.0]
        """
        if not self.is_real:
            raise ValueError("a complexified chain (complex beta) has no links; "
                             "use support() or envelope()")
        a, scalar = _phi_array(phi)
        z = np.zeros(a.shape, complex)
        for r, w, d in self._links:
            z = z + r * np.exp(1j * (w * a + d))
        pts = np.stack([z.real, z.imag], axis=-1)
        return pts[0] if scalar else pts

    # -- exact rational form
    def _kappa_terms(self):
        """``z(phi) = sum_kappa c_kappa e^{i kappa phi}`` with exact kappa.

        Returns (dict kappa -> coefficient, exact flag).  Coefficients are
        (Fraction, Fraction) pairs when every amplitude is exact, else complex.
        """
        if not self.is_real:
            raise ValueError("a complexified chain (complex beta) is not a real curve; "
                             "compose conjugate angles (see iterated_evolutoid) first")
        for j, e in enumerate(self._nu_exact):
            if e is None:
                rate = self._raw_rates[j]
                raise ValueError(
                    f"link {j} rate = {rate!r} is not rational (no p/q with q <= "
                    f"{MAX_RATE_DENOMINATOR} rounds to it): the envelope is not a closed rational "
                    "curve. Give the rate as an int or Fraction (e.g. Fraction(7, 5)) or sample "
                    "it with envelope(phi)")
        exact = all(a is not None for a in self._amps_exact)
        terms = {}
        for j, nu in enumerate(self._nu_exact):
            if exact:
                ar, ai = self._amps_exact[j]
                f1 = (1 - nu) / 2
                f2 = -(1 + nu) / 2
                contrib = [(nu + 1, (f1 * ar, f1 * ai)), (1 - nu, (f2 * ar, -f2 * ai))]
            else:
                A = 2j * self._ap[j]
                contrib = [(nu + 1, complex(float(1 - nu) / 2 * A)),
                           (1 - nu, complex(-float(1 + nu) / 2 * A.conjugate()))]
            for kappa, cf in contrib:
                if kappa in terms:
                    old = terms[kappa]
                    cf = (old[0] + cf[0], old[1] + cf[1]) if exact else old + cf
                terms[kappa] = cf
        mags = {k: (abs(complex(float(v[0]), float(v[1]))) if exact else abs(v))
                for k, v in terms.items()}
        top = self._ref_scale()
        terms = {k: v for k, v in terms.items() if mags[k] > _PRESENT_RTOL * top and top > 0}
        return terms, exact

    def _omega(self, terms):
        ks = [k for k in terms if k != 0]
        if not ks:
            raise ValueError("the envelope degenerates to a single point (only links of rate "
                             "0 or 2 and no offset): there is no curve to convert")
        return _gcd_fractions(ks)

    @property
    def period(self):
        """The period ``2 pi / Omega`` of K0 in phi (None for non-rational rates).

        ``Omega`` is the gcd of the exponents ``kappa`` of
        ``z(phi) = sum c_kappa e^{i kappa phi}`` (``kappa in {w_j, 2 - w_j, 1}``).

        >>> Chain([(1, Fraction(1, 2), 0)]).period / math.pi
        4.0
        """
        if not self.is_real or self.rates_exact is None:
            return None
        terms, _ = self._kappa_terms()
        return 2 * math.pi / float(self._omega(terms))

    def rational_parametrization(self, phi_center=0.0):
        """Homogeneous polynomials ``[x0, x1, x2, x3]`` of K0 (paper §3) in ``t``.

        ``t = tan(Omega (phi - phi_center)/2)``.

        Half-angle substitution: with ``theta = Omega (phi - phi_center)`` and
        ``e^{i theta} = (1 + i t)/(1 - i t)``,

            e^{i k theta} = (1 + i t)^(M + k) (1 - i t)^(M - k) / (1 + t^2)^M,

        so ``x0 = (1 + t^2)^M`` and ``x1 + i x2 = sum_k c_k e^{i kappa phi_center}
        (1 + i t)^(M + k) (1 - i t)^(M - k)``, ``k = kappa/Omega``,
        ``M = max |k|``: degree ``2 M``.  Coefficients are integers/Fractions
        when all lengths, the offset and phi_center are rational and every
        phase is 0; otherwise floats (cos and sin of a phase are irrational).
        Returns ``(polys, Omega)``.

        >>> polys, om = Chain([(1, -1, 0)]).rational_parametrization()
        >>> om, len(polys[0]) - 1                      # the astroid is a sextic
        (Fraction(1, 1), 6)
        """
        terms, exact = self._kappa_terms()
        om = self._omega(terms)
        phi_center = float(_real(phi_center, "phi_center"))
        if phi_center != 0.0 and exact:
            terms = {k: complex(float(v[0]), float(v[1])) for k, v in terms.items()}
            exact = False
        if phi_center != 0.0:
            terms = {k: v * cmath.exp(1j * float(k) * phi_center) for k, v in terms.items()}
        polys = self._polys(terms, om, exact)
        if not exact:       # the sums were exact in the binary values; round once
            polys = [polys[0]] + [[float(v) for v in p] for p in polys[1:]]
        return polys, om

    @staticmethod
    def _polys(terms, om, exact):
        """Exact sums (Fractions) of the Gaussian binomial expansions."""
        ks = {k: int(k / om) for k in terms}
        M = max(abs(k) for k in ks.values())
        deg = 2 * M
        x1 = [Fraction(0)] * (deg + 1)
        x2 = list(x1)
        for kappa, cf in terms.items():
            k = ks[kappa]
            gr, gi = _gauss_binomial_product(M + k, M - k)
            cr, ci = cf if exact else (Fraction(cf.real), Fraction(cf.imag))
            for j in range(deg + 1):
                if gr[j] or gi[j]:
                    x1[j] += cr * gr[j] - ci * gi[j]
                    x2[j] += cr * gi[j] + ci * gr[j]
        x0 = [math.comb(M, j // 2) if j % 2 == 0 else 0 for j in range(deg + 1)]
        x1 = [int(v) if v.denominator == 1 else v for v in x1]
        x2 = [int(v) if v.denominator == 1 else v for v in x2]
        return [x0, x1, x2, [0]]

    @property
    def degree(self):
        """Degree of :meth:`envelope_curve` (paper §3): ``2 max|kappa| / Omega``.

        ``z(phi) = sum c_kappa e^{i kappa phi}`` has the exponents
        ``kappa = w_j`` and ``2 - w_j`` of every link (a link of rate 0 or 2 only
        has ``kappa = 0``: a translation) and ``kappa = 1`` for the offset, so
        ``max|kappa| = 1 + max_j |w_j - 1|``.  ``Omega`` is the gcd of the
        nonzero exponents: for rates ``p_j/N`` in lowest common terms it is
        ``1/N`` (``2/N`` when every ``p_j`` is even, N odd and no offset), so
        the degree is ``2 N (1 + max_j |w_j - 1|)`` (resp. half of it).

        >>> Chain([(1, -1, 0)]).degree, Chain([(1, Fraction(4, 3), 0)]).degree
        (6, 4)
        """
        terms, _ = self._kappa_terms()
        om = self._omega(terms)
        return int(2 * max(abs(k) for k in terms) / om)

    def _phi_center(self, phi_range, om):
        if phi_range is None:
            return 0.0, None
        try:
            p0, p1 = (float(_real(v, "phi_range")) for v in phi_range)
        except TypeError:
            raise ValueError(f"phi_range = {phi_range!r}: expected a pair (phi0, phi1)") from None
        if not p1 > p0:
            raise ValueError(f"phi_range = {phi_range!r}: need phi0 < phi1")
        half = math.pi / float(om)
        if (p1 - p0) >= 2 * half:
            raise ValueError(f"phi_range = {phi_range!r} spans {p1 - p0:.6g} >= the period "
                             f"{2 * half:.6g}; use phi_range=None for the whole closed curve")
        center = 0.0 if (-half < p0 and p1 < half) else 0.5 * (p0 + p1)
        return center, (p0, p1)

    def envelope_curve(self, phi_range=None, max_degree=400):
        """K0 as an exact rational :class:`~RationalMotion.nurbs.NurbsCurve` in z = 0 (paper §3).

        All rates must be rational (int, Fraction, or floats that are the
        double nearest to ``p/q``, ``q <= 1000``); otherwise ValueError.
        The half-angle substitution ``t = tan(Omega phi/2)`` (``Omega = 1/N``
        for the common denominator N of the rates, see :attr:`period`) gives
        homogeneous polynomials of degree ``2 N (1 + max_j |w_j - 1|)``
        (:meth:`rational_parametrization`), converted by
        ``curve_from_homogeneous``.  Nothing is fitted: with rational lengths,
        offset and zero phases the coefficients are exact Fractions; phases
        enter through cos/sin as floats, so the curve is the envelope to
        rounding.  ``phi_range=None``: the whole closed curve
        (``full=True``, NURBS parameter ``u in [-1, 3]``); otherwise the arc
        ``phi0 <= phi <= phi1`` (shorter than a period).  The parameter of a
        given phi is :meth:`curve_parameter`.

        >>> cv = Chain([(1, -1, 0)]).envelope_curve()
        >>> cv.degree, cv.evaluate(0.0).round(12).tolist()
        (6, [2.0, 0.0, 0.0])
        """
        from .nurbs import curve_from_homogeneous
        terms, _ = self._kappa_terms()
        om = self._omega(terms)
        center, rng = self._phi_center(phi_range, om)
        deg = int(2 * max(abs(k) for k in terms) / om)
        if deg > max_degree:
            raise ValueError(f"the envelope has degree {deg} > max_degree={max_degree} (rates "
                             f"{self.rates_exact}); pass a larger max_degree or use rates with "
                             "smaller denominators")
        # float coefficients are taken at their exact binary values (Fractions): the
        # Bernstein conversion of a high-degree polynomial in floats loses many digits
        terms, exact = self._kappa_terms()
        if center != 0.0:
            terms = {k: (complex(float(v[0]), float(v[1])) if exact else v)
                     * cmath.exp(1j * float(k) * center) for k, v in terms.items()}
            exact = False
        polys = self._polys(terms, om, exact)
        if rng is None:
            return curve_from_homogeneous(polys, full=True, what="chain envelope")
        t0, t1 = (Fraction(math.tan(float(om) * (p - center) / 2)) for p in rng)
        return curve_from_homogeneous(polys, t_range=(t0, t1), what="chain envelope")

    def curve_parameter(self, phi, phi_range=None):
        """The parameter u of :meth:`envelope_curve` (same ``phi_range``) at angle phi.

        ``t = tan(Omega (phi - phi_c)/2)``; for the closed curve
        ``u = t`` if ``|t| <= 1`` else ``u = 2 - 1/t`` (``u in [-1, 3)``).

        >>> round(float(Chain([(1, -1, 0)]).curve_parameter(math.pi)), 12)
        2.0
        """
        terms, _ = self._kappa_terms()
        om = float(self._omega(terms))
        center, rng = self._phi_center(phi_range, Fraction(om))
        a, scalar = _phi_array(phi)
        if rng is not None:
            u = np.tan(om * (a - center) / 2)
        else:
            th = np.mod(om * a + math.pi, 2 * math.pi) - math.pi      # (-pi, pi]
            th = np.where(th == -math.pi, math.pi, th)
            small = np.abs(th) <= math.pi / 2
            with np.errstate(divide="ignore", invalid="ignore"):
                u = np.where(small, np.tan(th / 2), 2 - np.cos(th / 2) / np.sin(th / 2))
        return u[0] if scalar else u

    def phi_from_parameter(self, u, phi_range=None):
        """Inverse of :meth:`curve_parameter`: the angle phi at NURBS parameter u.

        >>> c = Chain([(1, -1, 0)])
        >>> round(float(c.phi_from_parameter(c.curve_parameter(2.5))), 12)
        2.5
        """
        terms, _ = self._kappa_terms()
        om = float(self._omega(terms))
        center, rng = self._phi_center(phi_range, Fraction(om))
        a, scalar = _phi_array(u, "u")
        if rng is not None:
            phi = center + 2 * np.arctan(a) / om
        else:
            if np.any(a < -1 - 1e-12) or np.any(a > 3 + 1e-12):
                raise ValueError("u outside [-1, 3], the domain of the closed envelope curve")
            # t = u (u <= 1) or t = 1/(2 - u): theta/2 = atan2(1, 2 - u)
            half = np.where(a <= 1, np.arctan(a), np.arctan2(1.0, 2.0 - a))
            half = np.where(half > math.pi / 2, half - math.pi, half)     # theta in (-pi, pi]
            phi = 2 * half / om
        return phi[0] if scalar else phi

    # -- evolutoids and the paper's theory
    def evolutoid(self, beta):
        """The evolutoid K_beta as a Chain (exact; complex beta -> complexified chain).

        A link keeps its rate w; its amplitude ``r e^{i d}`` is multiplied by
        ``m(beta, w - 1)`` (:func:`evolutoid_multiplier`), the offset by
        ``cos beta``.  The result's parameter is its own line angle
        ``psi = phi + beta``.

        >>> ev = Chain([(1, -1, 0)]).evolutoid(math.pi / 2)
        >>> [(round(r, 12), w, round(d, 12)) for r, w, d in ev.links]   # h = 2 cos(2 psi)
        [(2.0, -1.0, 1.570796326795)]
        """
        b = _angle(beta)
        mp = evolutoid_multiplier(b, self._nu)
        mm = evolutoid_multiplier(b, -self._nu)
        ap, am = self._ap * mp, self._am * mm
        real = self.is_real and isinstance(b, float)
        grow = (abs(cmath.cos(b)) + np.abs(self._nu) * abs(cmath.sin(b))) \
            * np.exp(np.abs(self._nu * b.imag)) if not isinstance(b, float) else \
            abs(math.cos(b)) + np.abs(self._nu) * abs(math.sin(b))
        return Chain._from_terms(self._nu, self._nu_exact, ap, am, self._raw_rates, real,
                                 self._scale * grow)

    def to_real(self, rtol=1e-9):
        """The real chain of a complexified one whose imaginary part is rounding.

        Raises ValueError if ``h`` has an imaginary part above ``rtol`` (relative).

        >>> c = Chain([(1, -1, 0)])
        >>> b = 0.2 + 0.3j
        >>> c.evolutoid(b).evolutoid(b.conjugate()).to_real().is_real
        True
        """
        if self.is_real:
            return self
        scale = max(self._scale.max(), 1e-300)
        err = float(np.abs(self._am - np.conj(self._ap)).max() / scale)
        if err > rtol:
            raise ValueError(f"the complexified chain is not real: relative imaginary part "
                             f"{err:.3g} > rtol={rtol}; only angle sets closed under complex "
                             "conjugation give real curves")
        ap = 0.5 * (self._ap + np.conj(self._am))
        return Chain._from_terms(self._nu, self._nu_exact, ap, np.conj(ap), self._raw_rates,
                                 True, self._scale)

    def _modes(self):
        """Distinct |nu| of the radius of curvature rho with nonzero amplitude."""
        top = self._ref_scale()
        if top == 0:
            return []
        # merge equal |nu| (sum amplitudes: links of equal frequency add up)
        groups = {}
        for nu, nue, ap, am in zip(self._nu, self._nu_exact, self._ap, self._am):
            key = abs(nue) if nue is not None else abs(float(nu))
            found = None
            for g in groups:
                if abs(g - key) <= 1e-12 * max(1.0, key):
                    found = g
                    break
            key = key if found is None else found
            sp, sm = groups.get(key, (0j, 0j))
            if nu >= 0:
                groups[key] = (sp + ap, sm + am)
            else:
                groups[key] = (sp + am, sm + ap)
        out = []
        for key, (sp, sm) in sorted(groups.items()):
            amp = abs(1 - key ** 2) * max(abs(sp), abs(sm)) if key else abs(sp + sm)
            if amp > _PRESENT_RTOL * top:
                out.append(key)
        return out

    def characteristic_roots(self, c=1.0):
        """The roots of g for this chain: ``[(zeta, multiplicity)]`` (eq. 4 and table).

        One root ``i |c| nu`` per distinct frequency ``|nu| = |w - 1|`` of
        ``rho`` (circle links, ``q = w/(w - 1)``, so ``lambda'/lambda = q``),
        ``zeta = 0`` for a constant term (offset, rate-1 links); multiplicity 1
        (all polodes are circles: h = 0).  Only ``Im >= 0`` is listed.

        >>> Chain([(1, -1, 0)]).characteristic_roots()    # astroid: i|1/(q-1)|, q = 1/2
        [(2j, 1)]
        """
        c = float(_real(c, "c"))
        roots = []
        for nu in self._modes():
            ratio = math.inf if nu == 0 else (1 + nu) / nu
            roots.append((characteristic_root(0, 0, c, ratio=ratio), 1))
        return roots

    def similar_evolutoids(self, c=1.0, sigma_n=None, reduced=False):
        """The angles beta_j with K_{beta_1..beta_n} directly similar to K0 (eqs. 6-9).

        Same as :func:`similar_evolutoids` ``(self, c, sigma_n, reduced)``.

        >>> Chain([(1, -1, 0), (0.4, 4, 1.0)]).similar_evolutoids(1.0).n   # n0 = 4 roots
        3
        """
        return similar_evolutoids(self, c, sigma_n=sigma_n, reduced=reduced)

    @classmethod
    def from_rolling_circles(cls, circles, offset=0.0):
        """A chain from circle pairs ``(centre distance, q, phase)``, ``q = r/R`` signed.

        ``q > 0``: the circle of radius r rolls inside the fixed circle R
        (hypocycloidal), ``q < 0`` outside.  Rate ``w = q/(q - 1)`` (paper §3:
        the link vector joins the two centres).  ``q = 1`` is the rigid link
        of the paper (``lambda'/lambda = 1``): ValueError.

        >>> Chain.from_rolling_circles([(1, Fraction(1, 2), 0)]).links[0].rate
        -1.0
        """
        links = []
        for j, item in enumerate(circles):
            try:
                d, q, ph = item
            except (TypeError, ValueError):
                raise ValueError(f"circle pair {j} = {item!r}: expected (distance, q, phase)") \
                    from None
            q = _real(q, f"circle pair {j} ratio q")
            if q == 1:
                raise ValueError(f"circle pair {j}: q = {q!r} is the rigid link of the paper "
                                 "(lambda'/lambda = 1: the rolling circle equals the fixed "
                                 "circle, nothing can roll); choose q != 1")
            qe = _exact_rate(q)
            rate = qe / (qe - 1) if qe is not None else float(q) / (float(q) - 1)
            links.append((d, rate, ph))
        return cls(links, offset)


_GAUSS_CACHE = {}


def _gauss_binomial_product(p, q):
    """Real and imaginary integer coefficients of ``(1 + i t)^p (1 - i t)^q``."""
    key = (p, q)
    if key not in _GAUSS_CACHE:
        a = [(math.comb(p, j) * [1, 0, -1, 0][j % 4], math.comb(p, j) * [0, 1, 0, -1][j % 4])
             for j in range(p + 1)]
        b = [(math.comb(q, j) * [1, 0, -1, 0][j % 4], -math.comb(q, j) * [0, 1, 0, -1][j % 4])
             for j in range(q + 1)]
        re = [0] * (p + q + 1)
        im = [0] * (p + q + 1)
        for i, (ar, ai) in enumerate(a):
            for j, (br, bi) in enumerate(b):
                re[i + j] += ar * br - ai * bi
                im[i + j] += ar * bi + ai * br
        _GAUSS_CACHE[key] = (re, im)
    return _GAUSS_CACHE[key]


# ---------------------------------------------------------------------------
# general planar curves
class PlanarCurve:
    """A planar parametric curve ``t -> point``, for the numerical routes (evolutoid, similarity).

    ``func(t)`` takes a 1-D array and returns (N, 2), (N, 3) (z ignored) or
    complex (N,) points; ``t_range = (t0, t1)``.  ``closed=None`` detects
    closedness from the end points.  ``knots``: parameters where the curve is
    not smooth (derivatives use one-sided differences there).

    >>> circle = PlanarCurve(lambda t: np.exp(1j * t), (0, 2 * math.pi))
    >>> circle.closed, circle(np.array([0.0])).tolist()
    (True, [[1.0, 0.0]])
    """

    def __init__(self, func, t_range, closed=None, knots=()):
        if not callable(func):
            raise ValueError(f"func = {func!r} is not callable; give a function t -> points")
        try:
            t0, t1 = (float(_real(v, "t_range")) for v in t_range)
        except TypeError:
            raise ValueError(f"t_range = {t_range!r}: expected a pair (t0, t1)") from None
        if not t1 > t0:
            raise ValueError(f"t_range = {t_range!r}: need t0 < t1")
        self.func, self.t_range = func, (t0, t1)
        self.knots = tuple(sorted(float(k) for k in knots if t0 < float(k) < t1))
        if closed is None:
            ends = self._z(np.array([t0, t1]))
            mid = self._z(np.linspace(t0, t1, 17))
            size = np.abs(mid - mid.mean()).max()
            closed = bool(abs(ends[1] - ends[0]) <= 1e-9 * max(size, 1e-300))
        self.closed = bool(closed)

    def _z(self, t):
        p = self.func(np.asarray(t, dtype=float))
        p = np.asarray(p)
        if np.iscomplexobj(p) and p.ndim == 1:
            z = p
        elif p.ndim == 2 and p.shape[1] in (2, 3):
            if np.iscomplexobj(p):
                raise ValueError("PlanarCurve: func returned complex coordinates; the "
                                 "numerical routes need a real curve")
            z = p[:, 0] + 1j * p[:, 1]
        else:
            raise ValueError(f"PlanarCurve: func returned shape {p.shape}; expected (N, 2), "
                             "(N, 3) or complex (N,)")
        if z.shape != np.shape(t):
            raise ValueError(f"PlanarCurve: func returned {z.shape[0]} points for "
                             f"{np.size(t)} parameters")
        return z

    def __call__(self, t):
        t, scalar = _phi_array(t, "t")
        z = self._z(t)
        pts = np.stack([z.real, z.imag], axis=-1)
        return pts[0] if scalar else pts

    def __repr__(self):
        return f"PlanarCurve({self.func!r}, {self.t_range}, closed={self.closed})"


def _as_planar(curve):
    """PlanarCurve from a PlanarCurve or a NURBS curve (duck-typed: evaluate, domain)."""
    if isinstance(curve, PlanarCurve):
        return curve
    if hasattr(curve, "evaluate") and hasattr(curve, "domain"):
        lo, hi = curve.domain
        knots = tuple(getattr(curve, "knots", ()))
        pts = np.asarray(curve.evaluate(np.linspace(lo, hi, 33)))
        if pts.ndim == 2 and pts.shape[1] == 3:
            size = np.ptp(pts[:, :2], axis=0).max()
            if np.ptp(pts[:, 2]) > 1e-9 * max(size, 1e-300):
                raise ValueError("the NURBS curve is not planar in a plane z = const; the "
                                 "evolutoid and similarity routes are planar")
        return PlanarCurve(lambda t: curve.evaluate(np.clip(t, lo, hi)), (lo, hi), None, knots)
    raise ValueError(f"curve = {curve!r}: expected a Chain, a NurbsCurve or a PlanarCurve "
                     "(wrap a function as PlanarCurve(func, (t0, t1)))")


_STENCILS = {}


def _stencil(offsets, order):
    key = (tuple(offsets), order)
    if key not in _STENCILS:
        k = np.asarray(offsets, float)
        V = np.array([k ** m / math.factorial(m) for m in range(len(k))])
        e = np.zeros(len(k))
        e[order] = 1.0
        _STENCILS[key] = np.linalg.solve(V, e)
    return _STENCILS[key]


def _derivatives(curve, t, step):
    """x, x', x'' (complex) by 8th-order central differences, one-sided near knots/ends."""
    t0, t1 = curve.t_range
    bounds = np.array([t0, *curve.knots, t1])
    x = curve._z(t)
    d1 = np.empty_like(x)
    d2 = np.empty_like(x)
    j = np.clip(np.searchsorted(bounds, t, side="right") - 1, 0, len(bounds) - 2)
    lo, hi = bounds[j], bounds[j + 1]
    central = (t - 4 * step >= lo) & (t + 4 * step <= hi)
    forward = ~central & (t + 6 * step <= hi)
    backward = ~central & ~forward
    # one-sided: 7 points (order 5-6); longer stencils have large, noisy coefficients
    for mask, offs in ((central, tuple(range(-4, 5))), (forward, tuple(range(7))),
                       (backward, tuple(range(-6, 1)))):
        if not np.any(mask):
            continue
        tt = t[mask]
        F = np.stack([curve._z(tt + o * step) for o in offs], axis=-1)
        d1[mask] = F @ _stencil(offs, 1) / step
        d2[mask] = F @ _stencil(offs, 2) / step ** 2
    return x, d1, d2


def _numerical_evolutoid(curve, beta, step=None):
    pc = _as_planar(curve)
    if not isinstance(beta, float):
        raise ValueError(f"beta = {beta!r}: complex angles need the exact route; give a Chain "
                         "(or a real beta for a general curve)")
    t0, t1 = pc.t_range
    h = (t1 - t0) * 5e-4 if step is None else float(_real(step, "step"))
    rot = cmath.exp(1j * beta)
    sb = math.sin(beta)

    def func(t):
        x, d1, d2 = _derivatives(pc, np.asarray(t, float), h)
        cross = (np.conj(d1) * d2).imag
        if sb == 0:
            return x
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            return x + (sb * np.abs(d1) ** 2 / cross) * (rot * d1)

    return PlanarCurve(func, pc.t_range, pc.closed, pc.knots)


def evolutoid(curve, beta, step=None):
    """The evolutoid K_beta of a curve: the envelope of the lines meeting its tangents under beta.

    Paper §0 (``K_{beta_1 ... beta_n}`` is the iteration).

    * :class:`Chain`: exact, a Chain again (iterate for K_{beta_1..beta_n});
      ``h_beta(psi) = cos(beta) h(psi - beta) + sin(beta) h'(psi - beta)``;
      complex beta allowed (complexified chain).
    * NurbsCurve or :class:`PlanarCurve` x(t): numerically, a PlanarCurve with
      the same parameter,  ``p(t) = x + sin(beta) |x'|^2/(x' x x'') e^{i beta} x'``
      (the line ``x + s e^{i beta} x'`` meets its neighbour there), x', x''
      by 8th-order differences with ``step`` (default 5e-4 of the range),
      about 1e-9 relative; inflections map to infinity (inf/nan).

    >>> ev = evolutoid(Chain([(1, -1, 0)]), math.pi / 2)
    >>> round(ev.links[0].length, 12)
    2.0
    """
    b = _angle(beta)
    if isinstance(curve, Chain):
        return curve.evolutoid(b)
    return _numerical_evolutoid(curve, b, step)


def iterated_evolutoid(curve, betas, step=None):
    """``K_{beta_1 ... beta_n}`` (paper §0): evolutoids applied in turn (they commute for chains).

    A complexified result of a chain whose imaginary part is rounding (angles
    closed under conjugation) is returned as a real Chain.

    >>> b = 0.5j * math.log(3)
    >>> K = iterated_evolutoid(Chain([(1, -1, 0)]), [b, -b])     # a point (paper §2)
    >>> bool(np.ptp(K.envelope(np.linspace(0, 6, 7)), axis=0).max() < 1e-12)
    True
    """
    out = curve
    for b in betas:
        out = evolutoid(out, b, step)
    if isinstance(out, Chain) and not out.is_real:
        try:
            out = out.to_real()
        except ValueError:
            pass
    return out


# ---------------------------------------------------------------------------
# similarity of two curves from point samples
class Similarity(NamedTuple):
    """Result of :func:`similarity`: ``z -> scale e^{i angle} z + translation`` maps a onto b."""
    scale: float
    angle: float
    translation: np.ndarray
    residual: float
    ok: bool
    shift: float
    reversed: bool
    message: str

    def apply(self, points):
        """Apply ``z -> scale e^{i angle} z + translation`` to points (N, 2) (or (2,)).

        >>> a = Chain([(1, -1, 0)])
        >>> r = similarity(a, a.evolutoid(math.pi / 2))
        >>> ev = a.evolutoid(math.pi / 2)
        >>> bool(np.allclose(r.apply(a.envelope(0.3)), ev.envelope(0.3 + r.shift)))
        True
        """
        p = np.asarray(points, float)
        z = p[..., 0] + 1j * p[..., 1]
        w = self.scale * cmath.exp(1j * self.angle) * z + complex(*self.translation)
        return np.stack([w.real, w.imag], axis=-1)


class _Sampler:
    """A curve as a continuous function of a canonical parameter.

    kind 'angle': a chain, parameter phi (period P); kind 'arclength':
    normalised arc length in [0, 1] (closed: periodic).
    """

    def __init__(self, kind, at, period, closed):
        self.kind, self.at, self.period, self.closed = kind, at, period, closed


def _arclength_sampler(dense, closed):
    """Cubic Hermite interpolation of the points in their (normalised) chord length."""
    z = np.asarray(dense, complex)
    z = z[np.concatenate([[True], np.diff(z) != 0])]        # repeated points
    if closed and len(z) > 1 and z[-1] == z[0]:
        z = z[:-1]
    n = len(z)
    if n < 3:
        return None
    zz = np.concatenate([z, z[:1]]) if closed else z
    seg = np.abs(np.diff(zz))
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = s[-1]
    s = s / total
    h = np.diff(s)
    # 3-point (non-uniform) derivative estimates dz/ds at the nodes
    if closed:
        hm, hp = np.roll(h, 1), h                      # h_{j-1}, h_j for j = 0..n-1
        zm, zp = np.roll(z, 1), np.roll(z, -1)
        d = (hm ** 2 * zp - hp ** 2 * zm + (hp ** 2 - hm ** 2) * z) / (hp * hm * (hp + hm))
        d = np.concatenate([d, d[:1]])
    else:
        d = np.empty(n, complex)
        hm, hp = h[:-1], h[1:]
        d[1:-1] = (hm ** 2 * z[2:] - hp ** 2 * z[:-2] + (hp ** 2 - hm ** 2) * z[1:-1]) \
            / (hp * hm * (hp + hm))
        d[0] = (z[1] - z[0]) / h[0] if n == 2 else \
            ((2 * h[0] + h[1]) * (z[1] - z[0]) / h[0] - h[0] * (z[2] - z[1]) / h[1]) \
            / (h[0] + h[1])
        d[-1] = (z[-1] - z[-2]) / h[-1] if n == 2 else \
            ((2 * h[-1] + h[-2]) * (z[-1] - z[-2]) / h[-1] - h[-1] * (z[-2] - z[-3]) / h[-2]) \
            / (h[-1] + h[-2])

    def at(u):
        u = np.mod(u, 1.0) if closed else np.clip(u, 0.0, 1.0)
        j = np.clip(np.searchsorted(s, u, side="right") - 1, 0, len(h) - 1)
        hj = h[j]
        x = (u - s[j]) / hj
        h00 = (1 + 2 * x) * (1 - x) ** 2
        h10 = x * (1 - x) ** 2
        h01 = x ** 2 * (3 - 2 * x)
        h11 = x ** 2 * (x - 1)
        return h00 * zz[j] + h10 * hj * d[j] + h01 * zz[j + 1] + h11 * hj * d[j + 1]

    return _Sampler("arclength", at, 1.0, closed)


def _sampler(curve, dense, closed):
    if isinstance(curve, Chain):
        if not curve.is_real:
            try:
                curve = curve.to_real()
            except ValueError:
                raise ValueError("similarity: a complexified chain (complex beta) is not a real "
                                 "curve; compare K_{beta, conj(beta)} instead") from None
        if curve.rates_exact is not None and not [k for k in curve._kappa_terms()[0] if k]:
            return None, None                           # K0 is a single point
        period = curve.period
        if period is None:
            raise ValueError("similarity: the chain has non-rational rates, so its envelope does "
                             "not close; pass PlanarCurve(chain.envelope, (phi0, phi1), "
                             "closed=False) or sampled points")

        def at(phi):
            p = curve.envelope(np.asarray(phi, float))
            return p[:, 0] + 1j * p[:, 1]

        return _Sampler("angle", at, period, True), (at, (0.0, period), True)
    if isinstance(curve, np.ndarray) or isinstance(curve, (list, tuple)):
        a = np.asarray(curve)
        if np.iscomplexobj(a) and a.ndim == 1:
            z = a.astype(complex)
        elif a.ndim == 2 and a.shape[1] in (2, 3) and not np.iscomplexobj(a):
            z = a[:, 0].astype(float) + 1j * a[:, 1].astype(float)
        else:
            raise ValueError(f"similarity: points of shape {a.shape}; expected (N, 2), (N, 3) "
                             "or complex (N,)")
        if len(z) < 8:
            raise ValueError(f"similarity: {len(z)} points are too few; give at least 8")
        if not np.all(np.isfinite(z)):
            raise ValueError("similarity: the points contain NaN or inf")
        size = np.abs(z - z.mean()).max()
        if closed is None:      # closed if the end gap is no longer than the longest step
            closed = bool(abs(z[-1] - z[0]) <= 2 * np.abs(np.diff(z)).max())
        if closed and abs(z[-1] - z[0]) <= 1e-9 * max(size, 1e-300):
            z = z[:-1]
        return None, (z, None, closed)
    pc = _as_planar(curve)
    cl = pc.closed if closed is None else bool(closed)
    return None, (pc._z, pc.t_range, cl)


def _to_arclength(spec, dense):
    f, rng, closed = spec
    if rng is None:
        return _arclength_sampler(f, closed)
    t0, t1 = rng
    t = np.linspace(t0, t1, dense, endpoint=not closed)
    z = f(t)
    if not np.all(np.isfinite(z)):
        raise ValueError("similarity: the curve has NaN/inf points (an evolutoid through "
                         "an inflection?); restrict its range")
    return _arclength_sampler(z, closed)


def _fit(A, B):
    """Least squares B ~ s A + w (complex); returns s, w, residual vector."""
    Am, Bm = A.mean(), B.mean()
    Ac, Bc = A - Am, B - Bm
    den = np.vdot(Ac, Ac).real
    s = np.vdot(Ac, Bc) / den
    w = Bm - s * Am
    return s, w, B - s * A - w


def _refine(sa, sb, grid, sign, delta0, step):
    """Gauss-Newton on (s, w, delta) for b(sign*grid + delta) ~ s a(grid) + w."""
    A = sa.at(grid)
    delta = delta0
    s, w, r = _fit(A, sb.at(sign * grid + delta))
    for _ in range(40):
        B = sb.at(sign * grid + delta)
        r = B - s * A - w
        dB = (sb.at(sign * grid + delta + step) - sb.at(sign * grid + delta - step)) / (2 * step)
        J = np.stack([-A, -1j * A, -np.ones_like(A), -1j * np.ones_like(A), dB], axis=-1)
        Jr = np.concatenate([J.real, J.imag])
        rr = np.concatenate([r.real, r.imag])
        dx, *_ = np.linalg.lstsq(Jr, -rr, rcond=None)
        s += dx[0] + 1j * dx[1]
        w += dx[2] + 1j * dx[3]
        delta += dx[4]
        if abs(dx[4]) <= 1e-15 * sb.period and abs(dx[0] + 1j * dx[1]) <= 1e-15 * abs(s):
            break
    B = sb.at(sign * grid + delta)
    s, w, r = _fit(A, B)
    return s, w, r, delta, B


def similarity(curve_a, curve_b, samples=1024, tol=None, closed=None, dense=1 << 15):
    """A direct similarity ``z -> s z + w`` (s = scale e^{i angle}) mapping curve_a onto curve_b.

    The paper's ``T_a[K0] = K_{beta_1..beta_n}`` (§0), tested on samples.

    Curves: a real :class:`Chain` (one period of K0), a NurbsCurve, a
    :class:`PlanarCurve`, or sampled points (N, 2)/(N, 3)/complex (N,).
    Two chains are compared on their canonical parameter, the line angle
    (a similarity turning by ``a`` maps the point at phi to the point at
    ``phi + a``, up to the period); other curves on normalised arc length
    (resampled from ``dense`` points).  Closed curves: the best cyclic shift
    (FFT cross-correlation), both orientations, then Gauss-Newton on
    ``(s, w, shift)``.  Open curves (``closed=False``): ends correspond.
    ``residual`` = RMS misfit / RMS radius of b on ``samples`` points;
    ``ok = residual <= tol``.  No fit is reported, not raised (``ok`` False,
    ``message`` says why).  Accuracy: two chains match to rounding; curves
    that can be evaluated (resampled from ``dense`` points) to about 1e-8;
    sampled points to about ``(spacing/size)^2`` (the chord length misses
    cusp tips by that much).  ``tol=None``: 1e-6, or 1e-4 when a curve is
    given as points.

    >>> a = Chain([(1, -1, 0)])
    >>> r = similarity(a, a.evolutoid(math.pi / 2))
    >>> r.ok, round(r.scale, 9), round(math.degrees(r.angle) % 90, 6)
    (True, 2.0, 45.0)
    """
    samples = int(samples)
    if samples < 16:
        raise ValueError(f"samples = {samples}: give at least 16")
    if tol is None:
        pts = any(isinstance(x, (np.ndarray, list, tuple)) for x in (curve_a, curve_b))
        tol = 1e-4 if pts else 1e-6
    sa, spec_a = _sampler(curve_a, dense, closed)
    sb, spec_b = _sampler(curve_b, dense, closed)
    nan2 = np.array([math.nan, math.nan])
    if spec_a is None or spec_b is None:
        return Similarity(math.nan, math.nan, nan2, math.inf, False, 0.0, False,
                          f"curve_{'a' if spec_a is None else 'b'} is a single point: "
                          "no similarity")
    if not (sa is not None and sb is not None
            and abs(sa.period - sb.period) <= 1e-9 * sa.period):
        sa = _to_arclength(spec_a, dense)
        sb = _to_arclength(spec_b, dense)
    if sa is None or sb is None:
        return Similarity(math.nan, math.nan, nan2, math.inf, False, 0.0, False,
                          "a curve has zero length (a point): no similarity")
    if sa.closed != sb.closed:
        return Similarity(math.nan, math.nan, nan2, math.inf, False, 0.0, False,
                          "one curve is closed and the other is open")
    P = sa.period
    if sa.closed:
        grid = np.arange(samples) * (P / samples)
    else:
        grid = np.linspace(0.0, 1.0, samples)
    A = sa.at(grid)
    Ac = A - A.mean()
    normA = np.vdot(Ac, Ac).real
    if not normA > 0:
        return Similarity(math.nan, math.nan, nan2, math.inf, False, 0.0, False,
                          "curve_a is a single point: no similarity")
    best = None
    for sign in (1.0, -1.0):
        if sa.closed:
            B = sb.at(sign * grid)
            Bc = B - B.mean()
            cc = np.fft.ifft(np.conj(np.fft.fft(Ac)) * np.fft.fft(Bc)) * samples
            score = np.abs(cc) ** 2
            k = int(np.argmax(score))
            # parabolic sub-sample estimate of the peak
            y0, y1, y2 = score[k - 1], score[k], score[(k + 1) % samples]
            den = y0 - 2 * y1 + y2
            frac = 0.5 * (y0 - y2) / den if den < 0 else 0.0
            delta0 = sign * (k + frac) * (P / samples)
            s, w, r, delta, Bf = _refine(sa, sb, grid, sign, delta0, 1e-6 * P)
        else:
            delta = 0.0 if sign > 0 else 1.0
            Bf = sb.at(sign * grid + delta)
            s, w, r = _fit(A, Bf)
        Bc = Bf - Bf.mean()
        rms_b = math.sqrt(np.vdot(Bc, Bc).real / samples)
        res = math.sqrt(np.vdot(r, r).real / samples) / rms_b if rms_b > 0 else math.inf
        if best is None or res < best[0]:
            best = (res, s, w, delta, sign < 0, rms_b)
    res, s, w, delta, rev, rms_b = best
    if rms_b == 0:
        return Similarity(0.0, 0.0, np.array([w.real, w.imag]), math.inf, False, 0.0, False,
                          "curve_b is a single point: scale 0 is no similarity")
    ok = bool(res <= tol)
    msg = "fit" if ok else (f"no direct similarity fits: relative residual {res:.3g} > "
                            f"tol={tol}")
    return Similarity(float(abs(s)), float(cmath.phase(s)), np.array([w.real, w.imag]),
                      float(res), ok, float(delta), bool(rev), msg)


# ---------------------------------------------------------------------------
# the paper's theory
def characteristic_root(lam, lam_prime, c=1.0, *, ratio=None):
    """The root zeta_k (Im >= 0) of a link with polode parameters lambda, lambda' (eq. 4, table).

    Polodes (eq. 1), as radius of curvature against tangent angle phi:
    fixed ``const (lambda/lambda')^(h+1) phi^h e^{lambda phi}``, moving
    ``const phi^h e^{lambda' phi}``.  Use ``math.inf`` for an infinite value.

    Cases (geometry; zeta):

    * lambda, lambda' finite, nonzero, different: spiral-like polodes;
      ``c l l'/(l' - l) + i |c l/(l' - l)|`` (eq. 4).
    * ``lambda = inf``: the fixed polode is a straight line; ``-c lambda' + i|c|``.
    * ``lambda = lambda' = 0`` with ``ratio = lambda'/lambda``: circles (h = 0)
      or ``phi^h`` curves, ``ratio`` = rolling/fixed radius q; ``i |c/(q - 1)|``.
    * ``ratio = 0`` or ``lambda' = 0`` (or ``lambda = inf, lambda' = 0``): a
      circle rolling on a straight line (common cycloids); ``i|c|``.
    * ``ratio = inf`` or ``lambda = 0``: the fixed polode is a point, a rotation
      about it; ``0`` (a real root xi).
    * ``lambda' = inf``: the moving polode is a straight line; ``c lambda`` (real
      root xi); with ``lambda = 0`` a line turning about a fixed point, ``0``.
    * ``lambda = lambda'`` (``ratio = 1``): a rigid link, the polodes coincide
      and cannot roll: ValueError.  ``lambda = lambda' = inf``: two lines, no
      rolling: ValueError.

    >>> characteristic_root(0, 0, ratio=0.5)      # the astroid, q = 1/2: i|1/(q - 1)|
    2j
    >>> characteristic_root(math.inf, 2.0)        # fixed polode a straight line
    (-2+1j)
    """
    def num(v, what):
        if isinstance(v, np.generic):
            v = v.item()
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or math.isnan(float(v)):
            raise ValueError(f"{what} = {v!r} is not a real number (inf allowed, NaN not)")
        return float(v)

    lam = num(lam, "lam")
    lp = num(lam_prime, "lam_prime")
    c = float(_real(c, "c"))
    ac = abs(c)
    if ratio is not None:
        if not (lam == 0 and lp == 0):
            raise ValueError(f"ratio = {ratio!r} is only used for lam = lam_prime = 0 (circles); "
                             f"got lam = {lam}, lam_prime = {lp}")
        num(ratio, "ratio")
        q = ratio.item() if isinstance(ratio, np.generic) else ratio
        if q == 1:
            raise ValueError("ratio = lambda'/lambda = 1: a rigid link (fixed and moving polode "
                             "coincide, no rolling); remove the link or choose ratio != 1")
        if math.isinf(float(q)):
            return 0j
        return complex(0.0, abs(c / (q - 1)))
    if math.isinf(lam) and math.isinf(lp):
        raise ValueError("lam = lam_prime = inf: both polodes are straight lines, the link cannot "
                         "roll (a translation); remove the link")
    if lam == 0 and lp == 0:
        raise ValueError("lam = lam_prime = 0 are circles (or phi^h curves): give their radius "
                         "ratio, ratio=lambda'/lambda (rolling/fixed)")
    if math.isinf(lam):
        return complex(-c * lp, ac)
    if math.isinf(lp):
        return complex(c * lam, 0.0)
    if lam == 0:
        return 0j
    if lam == lp:
        raise ValueError(f"lam = lam_prime = {lam}: lambda'/lambda = 1 is a rigid link (fixed and "
                         "moving polode coincide, no rolling); remove the link")
    if lp == 0:
        return complex(0.0, ac)
    return complex(c * lam * lp / (lp - lam), abs(c * lam / (lp - lam)))


def characteristic_roots(links, c=1.0):
    """Roots ``[(zeta, multiplicity)]`` (Im >= 0) of g for a chain (eq. 4, table, system 6).

    ``links``: a :class:`Chain`, or a list of polode data ``(lam, lam_prime,
    h_max)`` or ``(lam, lam_prime, h_max, ratio)`` (see
    :func:`characteristic_root`).  Equal roots merge with multiplicity
    ``max(h_max) + 1``.

    >>> characteristic_roots([(0, 0, 0, 0.5), (math.inf, 1.0, 1)])
    [(2j, 1), ((-1+1j), 2)]
    """
    if isinstance(links, Chain):
        return links.characteristic_roots(c)
    out = []
    for j, item in enumerate(links):
        try:
            item = tuple(item)
        except TypeError:
            raise ValueError(f"link {j} = {item!r}: expected (lam, lam_prime, h_max[, ratio])") \
                from None
        if len(item) not in (3, 4):
            raise ValueError(f"link {j} = {item!r}: expected (lam, lam_prime, h_max[, ratio])")
        hmax = item[2]
        if isinstance(hmax, bool) or not isinstance(hmax, numbers.Integral) or hmax < 0:
            raise ValueError(f"link {j}: h_max = {hmax!r} must be an integer >= 0")
        z = characteristic_root(item[0], item[1], c, ratio=item[3] if len(item) == 4 else None)
        for i, (r, m) in enumerate(out):
            if abs(r - z) <= 1e-12 * max(1.0, abs(z)):
                out[i] = (r, max(m, int(hmax) + 1))
                break
        else:
            out.append((z, int(hmax) + 1))
    return out


def _all_roots(roots):
    """The roots with their conjugates: [(zeta, m)] for every zeta, conj(zeta)."""
    full = []
    for j, item in enumerate(roots):
        try:
            z, m = item
        except (TypeError, ValueError):
            raise ValueError(f"roots[{j}] = {item!r}: expected (zeta, multiplicity)") from None
        z = complex(z)
        if not (math.isfinite(z.real) and math.isfinite(z.imag)):
            raise ValueError(f"roots[{j}]: zeta = {z} is not finite")
        if isinstance(m, bool) or not isinstance(m, numbers.Integral) or m < 1:
            raise ValueError(f"roots[{j}]: multiplicity {m!r} must be an integer >= 1")
        full.append((z, int(m)))
        if abs(z.imag) > 1e-14 * max(1.0, abs(z)):
            full.append((z.conjugate(), int(m)))
    return full


def _rows(full, n, with_exp):
    """Rows ``[e^z/v!,] C(n-j, v) z^(n-j-v) (j = 0..n)`` for every root and v < m."""
    rows, rhs = [], []
    for z, m in full:
        for v in range(m):
            row = [math.comb(n - j, v) * z ** (n - j - v) if n - j - v >= 0 else 0j
                   for j in range(n + 1)]
            e = cmath.exp(z) / math.factorial(v)
            rows.append(([e] if with_exp else []) + row)
            rhs.append(-e)
    return np.array(rows, dtype=complex), np.array(rhs, dtype=complex)


def system8(roots):
    """Matrix and right side of the linear system (8), ``n = n0 - 1``.

    Unknowns ``(1/Cbar, tau_1/Cbar, ..., tau_n/Cbar)``; for every root zeta
    (and conjugate) of multiplicity m and ``v = 0..m-1``:
    ``-e^zeta/v! = sum_j (tau_j/Cbar) C(n-j, v) zeta^(n-j-v)`` (``tau_0 = 1``).

    >>> M, rhs = system8([(2j, 1)])
    >>> M.shape
    (2, 2)
    """
    full = _all_roots(roots)
    n0 = sum(m for _, m in full)
    if n0 < 1:
        raise ValueError("system (8) needs at least one root")
    return _rows(full, n0 - 1, False)


def solve_system8(roots):
    """Solve (8): ``x = (1/Cbar, tau_1/Cbar, ..., tau_n/Cbar)``, real for real c.

    >>> x = solve_system8([(1j, 1)])     # g = Cbar e^z + z + tau_1, roots +-i
    >>> round(float(x[0].real), 12) == round(-math.sin(1), 12)
    True
    """
    M, rhs = system8(roots)
    try:
        x = np.linalg.solve(M, rhs)
    except np.linalg.LinAlgError:
        raise ValueError("system (8) is singular for these roots (a coincidence of the "
                         "exponentials at this c); choose another c") from None
    if not np.all(np.isfinite(x)):
        raise ValueError("system (8) is singular for these roots; choose another c")
    return x


def system9(roots):
    """Matrix of the homogeneous system (9), ``n = n0 - 2``.

    Unknowns ``(eta_1, ..., eta_{n+2})`` of ``g = eta_1 e^zeta + eta_2 zeta^n + ... +
    eta_{n+2}``: ``0 = eta_1 e^zeta/v! + sum_j eta_{j+2} C(n-j, v) zeta^(n-j-v)``.
    Nontrivially solvable iff its determinant vanishes, i.e. iff ``1/Cbar = 0``
    in (8) (see :func:`special_c_values`).

    >>> system9([(1j, 1), (0j, 1)]).shape
    (3, 3)
    """
    full = _all_roots(roots)
    n0 = sum(m for _, m in full)
    if n0 < 2:
        raise ValueError(f"system (9) needs at least two roots (with multiplicity), got {n0}")
    M, _ = _rows(full, n0 - 2, True)
    return M


def solve_system9(roots, rtol=1e-8):
    """A null vector ``eta`` of (9), normalised to ``eta_2 = 1`` (ValueError if none).

    >>> c = special_c_values(Chain([(1, -1, 0), (0.5, 4, 0)]), c_max=2)[0]
    >>> eta = solve_system9(Chain([(1, -1, 0), (0.5, 4, 0)]).characteristic_roots(c))
    >>> len(eta)                                  # n0 = 4 roots: n = 2
    4
    """
    M = system9(roots)
    _, sv, vh = np.linalg.svd(M)
    if sv[-1] > rtol * sv[0]:
        raise ValueError(f"system (9) has only the trivial solution here (smallest singular "
                         f"value {sv[-1] / sv[0]:.3g} relative): c is not a zero of 1/Cbar; "
                         "use special_c_values()")
    eta = np.conj(vh[-1])
    if abs(eta[1]) <= 1e-14 * np.abs(eta).max():
        raise ValueError("system (9): the leading coefficient eta_2 vanishes (degenerate case)")
    return eta / eta[1]


def _real_if_close(x, tol=1e-9):
    x = np.asarray(x, dtype=complex)
    scale = max(np.abs(x).max(initial=0.0), 1e-300)
    return x.real.astype(complex) if np.abs(x.imag).max(initial=0.0) <= tol * scale else x


def angles_from_sigma(sigma):
    """The angles beta_j of ``zeta^n + sigma_1 zeta^(n-1) + ... + sigma_n = prod(zeta + cot b_j)``

    Step ``sigma -> beta`` of the scheme after (8); paper §2 (``ctg beta``).

    ``cot beta = w`` gives ``beta = -(i/2) log((w + i)/(w - i))`` (mod pi; the
    real part is put into (-pi/2, pi/2]).  Complex ``w`` give complex angles.

    >>> b = angles_from_sigma([0, 4])          # zeta^2 + 4: the astroid's point case
    >>> np.allclose(sorted(b, key=lambda z: z.imag), [-0.5j * math.log(3), 0.5j * math.log(3)])
    True
    """
    sigma = np.asarray(sigma, dtype=complex)
    if sigma.ndim != 1:
        raise ValueError(f"sigma: expected a 1-D sequence, got shape {sigma.shape}")
    if not np.all(np.isfinite(sigma)):
        raise ValueError("sigma contains NaN or inf")
    if len(sigma) == 0:
        return np.zeros(0, complex)
    w = -np.roots(np.concatenate([[1.0], sigma]))
    out = []
    for wk in w:
        wk = complex(wk)
        if abs(wk.imag) <= 1e-13 * max(1.0, abs(wk)):
            b = complex(math.atan2(1.0, wk.real), 0.0)     # arg(w + i) in (0, pi)
        else:
            if abs(wk - 1j) < 1e-300 or abs(wk + 1j) < 1e-300:
                raise ValueError(f"cot beta = {wk}: +-i has no finite angle beta")
            b = -0.5j * cmath.log((wk + 1j) / (wk - 1j))
        re = b.real % math.pi
        if re > math.pi / 2:
            re -= math.pi
        out.append(complex(re, b.imag))
    return np.array(out, dtype=complex)


class EvolutoidSimilarity(NamedTuple):
    """Result of :func:`similar_evolutoids`.

    ``K_{betas}`` = ``S e^{i angle}`` ``K0`` + translation, ``angle = sum(betas) - c``.
    Quantities are complex (imaginary parts are rounding for real c).  ``roots``
    are the ``(zeta, multiplicity)`` used, ``tau``/``sigma`` the coefficients of
    the polynomial part (``tau_j = c^j sigma_j``), ``C = prod sin beta_j``;
    ``Cbar`` is NaN for the polynomial (c = 0) scheme.

    >>> r = point_evolutoids(Chain([(1, -1, 0)]))
    >>> r.n, r.S, np.allclose(r.sigma, [0, 4])
    (2, 0j, True)
    """
    betas: np.ndarray
    S: complex
    angle: complex
    c: float
    n: int
    roots: list
    Cbar: complex
    C: complex
    tau: np.ndarray
    sigma: np.ndarray

    def evolutoid(self, chain):
        """``K_{beta_1..beta_n}`` of ``chain`` (a real Chain when it is real).

        >>> c = Chain([(1, -1, 0), (0.4, 4, 1.0)])
        >>> similar_evolutoids(c, 1.0).evolutoid(c).is_real
        True
        """
        return iterated_evolutoid(chain, list(self.betas))

    def mismatch(self, chain):
        """Max over the frequencies nu of rho of ``|prod m(beta_j, nu) - S e^{-i nu angle}|``,
        relative to ``max(|S|, 1)`` (0 for an exact solution).

        >>> c = Chain([(1, -1, 0), (0.4, 4, 1.0)])
        >>> similar_evolutoids(c, 1.0).mismatch(c) < 1e-12
        True
        """
        worst = 0.0
        for nu in chain._modes():
            for sgn in (1, -1):
                m = np.prod([evolutoid_multiplier(b, sgn * nu) for b in self.betas])
                ref = self.S * cmath.exp(-1j * sgn * nu * self.angle)
                worst = max(worst, float(abs(m - ref)) / max(abs(self.S), 1.0))
        return worst


def _finish(chain_roots, betas_sigma, Cbar, tau, c, n, S=None):
    sigma = np.asarray(betas_sigma, dtype=complex)
    betas = angles_from_sigma(sigma)
    C = complex(np.prod(np.sin(betas))) if n else 1.0 + 0j
    if S is None:
        S = -Cbar * C / c ** n
    angle = complex(np.sum(betas)) - c
    return EvolutoidSimilarity(betas, complex(S), complex(angle), float(c), int(n),
                               chain_roots, complex(Cbar), C, np.asarray(tau, complex), sigma)


def similar_evolutoids(chain, c=1.0, sigma_n=None, reduced=False):
    """The angles beta_1..beta_n for which K_{beta_1..beta_n} is directly similar to K0 (eqs. 6-9).

    ``c != 0`` (system 8, ``n = n0 - 1``): the roots ``zeta_k(c)`` of
    :meth:`Chain.characteristic_roots`, then
    ``c -> 1/Cbar, tau_j/Cbar -> tau_j -> sigma_j = tau_j/c^j -> beta_j
    (prod (zeta + cot beta_j)) -> S = -Cbar C/c^n``, ``C = prod sin beta_j``;
    the similarity turns by ``sum(beta_j) - c``.  ``reduced=True`` uses system
    (9) (``n = n0 - 2``), valid at the c where ``1/Cbar = 0``
    (:func:`special_c_values`).
    ``c = 0``: ``P(zeta) - S/C = prod (zeta - zeta_k(1))`` (degree n0), the free
    ``sigma_n`` (required) gives ``S = C (sigma_n - sigma_hat_n)``; see
    :func:`point_evolutoids` for ``S = 0``.
    The angles are complex in general, in conjugate pairs: the iterated
    evolutoid is a real curve.  ``K0`` itself must not be a point.

    >>> r = similar_evolutoids(Chain([(1, -1, 0)]), c=1.0)      # one link: n = 1
    >>> r.n, round(abs(r.S), 12) == round(2 * abs(math.sin(r.betas[0].real) / math.sin(2)), 12)
    (1, True)
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain = {chain!r}: expected a Chain")
    if not chain.is_real:
        raise ValueError("similar_evolutoids needs a real chain, not a complexified one")
    c = float(_real(c, "c"))
    if c == 0:
        if reduced:
            raise ValueError("reduced=True (system 9) needs c != 0")
        if sigma_n is None:
            raise ValueError("c = 0: sigma_n is free; pass sigma_n (sigma_n = sigma_hat_n "
                             "gives S = 0, see point_evolutoids)")
        return _similar_c0(chain, complex(_angle(sigma_n, "sigma_n")))
    roots = chain.characteristic_roots(c)
    if not roots:
        raise ValueError("K0 is a single point (only links of rate 0 or 2): nothing to be "
                         "similar to")
    if reduced:
        eta = solve_system9(roots)
        n = len(eta) - 2
        Cbar = eta[0]
        tau = eta[2:]
    else:
        x = solve_system8(roots)
        n = len(x) - 1
        if abs(x[0]) <= 1e-12 * np.abs(x).max():
            raise ValueError(f"1/Cbar = 0 at c = {c}: use reduced=True (system 9, n = n0 - 2)")
        Cbar = 1 / x[0]
        tau = x[1:] / x[0]
    Cbar = complex(_real_if_close([Cbar])[0])
    tau = _real_if_close(tau)
    sigma = np.array([tau[j] / c ** (j + 1) for j in range(n)], dtype=complex)
    return _finish(roots, sigma, Cbar, tau, c, n)


def _root_polynomial(roots):
    """Coefficients (highest first) of prod (zeta - root)^m over roots and conjugates."""
    poly = np.array([1.0 + 0j])
    for z, m in _all_roots(roots):
        for _ in range(m):
            poly = np.convolve(poly, [1.0, -z])
    return _real_if_close(poly)


def _similar_c0(chain, sigma_n):
    roots = chain.characteristic_roots(1.0)
    if not roots:
        raise ValueError("K0 is a single point (only links of rate 0 or 2): nothing to be "
                         "similar to")
    poly = _root_polynomial(roots)
    n = len(poly) - 1
    sigma = poly[1:].copy()
    sigma_hat = sigma[-1]
    if sigma_n is None:
        sigma_n = sigma_hat
    sigma[-1] = sigma_n
    r = _finish(roots, sigma, complex(math.nan), sigma, 0.0, n, S=0.0)
    return r._replace(S=complex(r.C * (sigma_n - sigma_hat)))


def point_evolutoids(chain):
    """The angles for which K_{beta_1..beta_n} degenerates to a point (c = 0, S = 0; paper §2).

    ``prod (zeta + cot beta_j) = prod (zeta - zeta_k(1))`` over all roots and
    conjugates (``sigma_n = sigma_hat_n``).  Epi- and hypocycloids (ratio q):
    ``zeta = +-i|1/(q - 1)|`` and ``beta_{1,2} = +-(i/2) log(q/(2 - q))`` (mod pi).

    >>> b = point_evolutoids(Chain([(1, -1, 0)])).betas       # the astroid: +-(i/2) log 3
    >>> np.allclose(sorted(b.imag), [-0.5 * math.log(3), 0.5 * math.log(3)])
    True
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain = {chain!r}: expected a Chain")
    if not chain.is_real:
        raise ValueError("point_evolutoids needs a real chain, not a complexified one")
    r = _similar_c0(chain, None)
    return r._replace(S=0j)


def special_c_values(chain, c_max=10.0, samples=2000):
    """The c in (0, c_max] where 1/Cbar of system (8) vanishes (system (9) applies there).

    There (9), ``det = 0``, has a nontrivial solution with ``n = n0 - 2``.

    ``1/Cbar(c)`` is real and analytic in c; sign changes on a grid are refined
    by bisection (poles, where |1/Cbar| grows, are skipped).

    >>> cs = special_c_values(Chain([(1, -1, 0), (0.5, 4, 0)]), c_max=2)
    >>> len(cs) > 0
    True
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain = {chain!r}: expected a Chain")
    c_max = float(_real(c_max, "c_max"))
    if not c_max > 0:
        raise ValueError(f"c_max = {c_max}: give a positive bound")

    def f(c):
        try:
            x = solve_system8(chain.characteristic_roots(c))
        except ValueError:
            return math.nan
        return float(x[0].real) / max(float(np.abs(x).max()), 1e-300)

    grid = np.linspace(c_max / samples, c_max, samples)
    vals = np.array([f(c) for c in grid])
    out = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
        if not (math.isfinite(fa) and math.isfinite(fb)) or fa * fb > 0:
            continue
        lo, hi, flo = a, b, fa
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            fm = f(mid)
            if not math.isfinite(fm):
                break
            if (fm > 0) == (flo > 0):
                lo, flo = mid, fm
            else:
                hi = mid
        root = 0.5 * (lo + hi)
        if abs(f(root)) < 1e-8:
            out.append(root)
    return np.array(out)
