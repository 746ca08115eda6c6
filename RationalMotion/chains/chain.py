"""The chain (Gelenkhuellbahn) and its envelope K0, exact (seed 001 §3; MATH.md §4).

A chain of links ``length e^{i(rate phi + phase)}`` carries the line ``T``;
:class:`Chain` holds the support function of its envelope ``K0`` and gives
points, the exact rational curve, evolutoids (closed form) and the
characteristic roots of the paper.
"""
from __future__ import annotations

import cmath
import math
import numbers
from fractions import Fraction
from typing import NamedTuple

import numpy as np

from ._validate import (MAX_RATE_DENOMINATOR, _real, _angle, _phi_array, _exact_rate,
                        _exact_number, _gcd_fractions)

__all__ = ["Chain", "Link", "Polodes", "evolutoid_multiplier", "MAX_RATE_DENOMINATOR"]

# a term of h whose amplitude is below this fraction of the largest is absent
_PRESENT_RTOL = 1e-13


def _roots():
    # the solver module imports Chain: import it when first needed
    from . import roots
    return roots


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
        self._init_links(links, offset)

    def _init_links(self, links, offset):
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
        self._polodes = None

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
        # terms of links with line or spiral polodes (see _PolodeTerm): none by default
        self._extra = ()

    @classmethod
    def _from_terms(cls, nu, nu_exact, ap, am, raw_rates, real, scale, extra=()):
        obj = object.__new__(cls)
        obj._set_terms(nu, nu_exact, ap, am, [None] * len(nu), scale)
        obj._extra = tuple(extra)
        obj._polodes = None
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
        top = float((self._scale * (1 + np.abs(self._nu)) ** 2).max())
        for t in self._extra:
            top = max(top, t.scale * (1 + abs(t.mu)) ** 2)
        return top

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
        if self._extra or any(e is None for e in self._nu_exact):
            return None
        return tuple(e + 1 for e in self._nu_exact[:-1])

    def __repr__(self):
        if self._polodes is not None:
            return f"Chain.from_polodes({list(self._polodes)!r}, offset={self.offset!r})"
        if self._extra:
            kind = "real" if self.is_real else "complexified"
            return f"Chain(<{kind}, {len(self._nu) - 1} circle links, {len(self._extra)} " \
                   "line/spiral terms>)"
        if self.is_real:
            return f"Chain({[tuple(lk) for lk in self._links]!r}, offset={self.offset!r})"
        return f"Chain(<complexified, {len(self._nu) - 1} links>)"

    # -- evaluation
    def _h(self, phi, k=0):
        E = np.exp(1j * np.multiply.outer(phi, self._nu))
        fp = (1j * self._nu) ** k if k else 1.0
        fm = (-1j * self._nu) ** k if k else 1.0
        h = (E * (self._ap * fp)).sum(-1) + ((self._am * fm) / E).sum(-1)
        for t in self._extra:
            h = h + t.value(phi, k)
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
        for t in self._extra:
            z = z + t.vector(a)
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
        if self._extra:
            raise ValueError("the chain has links with line or spiral polodes: its envelope "
                             "(a cycloid, a logarithmic spiral, ...) is no rational curve; "
                             "sample it with envelope(phi)")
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
        from ..nurbs import curve_from_homogeneous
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
                                 self._scale * grow, [t.evolutoid(b) for t in self._extra])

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
        scale = max(self._scale.max(), *(t.scale for t in self._extra), 1e-300)
        err = float(np.abs(self._am - np.conj(self._ap)).max() / scale)
        for t in self._extra:
            err = max(err, t.imaginary_part() / scale)
        if err > rtol:
            raise ValueError(f"the complexified chain is not real: relative imaginary part "
                             f"{err:.3g} > rtol={rtol}; only angle sets closed under complex "
                             "conjugation give real curves")
        ap = 0.5 * (self._ap + np.conj(self._am))
        return Chain._from_terms(self._nu, self._nu_exact, ap, np.conj(ap), self._raw_rates,
                                 True, self._scale, [t.real_part() for t in self._extra])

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
            roots.append((_roots().characteristic_root(0, 0, c, ratio=ratio), 1))
        # links with line or spiral polodes: a term p(phi) e^{mu phi} of rho with
        # deg p = h gives the root c mu of multiplicity h + 1 (system 6)
        for mu, m in self._extra_exponents():
            z = complex(c * mu.real + 0.0, abs(c * mu.imag))
            for i, (r, mr) in enumerate(roots):
                if abs(r - z) <= 1e-12 * max(1.0, abs(z)):
                    roots[i] = (r, max(mr, m))
                    break
            else:
                roots.append((z, m))
        return roots

    def _extra_exponents(self):
        """[(mu, multiplicity)] of the line/spiral terms of rho, one of mu, conj(mu) each."""
        if not self._extra:
            return []
        top = self._ref_scale()
        groups = []
        for t in self._extra:
            for mu, poly in t.rho_terms():
                for g in groups:
                    if abs(g[0] - mu) <= 1e-12 * max(1.0, abs(mu)):
                        g[1] = _padd(g[1], poly)
                        break
                else:
                    groups.append([mu, np.asarray(poly, complex)])
        out = []
        for mu, poly in groups:
            nz = np.nonzero(np.abs(poly) > _PRESENT_RTOL * top)[0]
            if len(nz) == 0:
                continue
            m = int(nz[-1]) + 1
            if any(abs(mu.conjugate() - o) <= 1e-12 * max(1.0, abs(mu)) and o.imag > 0
                   for o, _ in out) or mu.imag < 0 and any(
                    abs(mu.conjugate() - g[0]) <= 1e-12 * max(1.0, abs(mu)) for g in groups):
                continue                                 # listed as its conjugate
            out.append((complex(mu), m))
        return out

    def _exponents(self):
        """[(mu, multiplicity)] of every term ``phi^h e^{mu phi}`` of rho (both signs)."""
        out = []
        for nu in self._modes():
            out += [(1j * nu, 1)] + ([(-1j * nu, 1)] if nu else [])
        for mu, m in self._extra_exponents():
            out.append((mu, m))
            if mu.imag != 0:
                out.append((mu.conjugate(), m))
        return out

    def similar_evolutoids(self, c=1.0, sigma_n=None, reduced=False):
        """The angles beta_j with K_{beta_1..beta_n} directly similar to K0 (eqs. 6-9).

        Same as :func:`similar_evolutoids` ``(self, c, sigma_n, reduced)``.

        >>> Chain([(1, -1, 0), (0.4, 4, 1.0)]).similar_evolutoids(1.0).n   # n0 = 4 roots
        3
        """
        return _roots().similar_evolutoids(self, c, sigma_n=sigma_n, reduced=reduced)

    @property
    def polodes(self):
        """The :class:`Polodes` links of :meth:`from_polodes` (None for other chains).

        >>> Chain.from_polodes([Polodes("line", ("circle", 2))]).polodes[0].moving
        ('circle', 2)
        """
        return self._polodes

    @classmethod
    def from_polodes(cls, links, offset=0.0):
        """A chain of links given by their fixed and moving polodes (seed 001 eq. 1, table).

        Each link is a :class:`Polodes` ``(fixed, moving, length=None, phase=0)``
        (or a plain tuple); a polode is ``"line"``, ``("circle", radius)`` or
        ``("spiral", lam)``, the logarithmic spiral whose radius of curvature
        is ``const e^{lam alpha}`` against its tangent angle ``alpha`` (eq. 1,
        h = 0).  Link ``j`` adds the vector ``V_j(phi)`` from the fixed to the
        moving polode's centre (paper §3), ``phi`` the angle of ``T``:

        ========================  ===================================  ===============
        fixed / moving            V(phi)                               zeta (table)
        ========================  ===================================  ===============
        circle R / circle r       ``(R - r) e^{i(w phi + d)}``,        ``i|c/(q - 1)|``
                                  ``w = q/(q - 1)``, ``q = r/R``
        spiral lam / spiral lam'  ``L e^{id} e^{(lam + i) w phi}``,    (4)
                                  ``w = lam'/(lam' - lam)``
        line / spiral lam'        ``L e^{id} e^{-lam' phi}``           ``-c lam' + i|c|``
        spiral lam / line         ``L e^{id} e^{(lam + i) phi}``       ``c lam``
        line / circle r           ``r e^{id} (i - phi)`` (cycloid)     ``i|c|``
        circle R / line           ``R e^{id} (1 - i phi)`` (involute)  ``0`` (double)
        ========================  ===================================  ===============

        For one link this is exactly the rolling of the two polodes with ``T``
        fixed to the moving one (spirals roll with equal arc lengths from their
        centres, ``lam alpha = lam' alpha'``; the circle rolls along the line of
        direction ``e^{id}``, ``r < 0`` on its right side); several links add
        their vectors as the circles of §3 do.  ``length`` ``L`` is needed by the
        spiral links only (the size of the spirals: ``|V(0)|``); for circles it
        is ``R - r``.  Circle pairs give the exact links of :class:`Chain`; a
        line or spiral polode makes K0 transcendental (a cycloid, a spiral):
        no :meth:`envelope_curve`, but envelope, evolutoids (closed form) and
        characteristic roots as for every chain.  Lines on lines, circles on
        spirals and spirals on circles are no links of the paper: ValueError.

        The common cycloid of rolling-circle radius ``a`` is the envelope of a
        diameter of a circle of radius ``2a`` rolling on a line:

        >>> cyc = Chain.from_polodes([Polodes("line", ("circle", 2))])      # a = 1
        >>> (cyc.envelope(0.0).round(12) + 0.0).tolist(), cyc.characteristic_roots()
        ([0.0, 2.0], [(1j, 1)])
        """
        try:
            links = list(links)
        except TypeError:
            raise ValueError(f"links = {links!r} is not a list of Polodes(fixed, moving, "
                             "length, phase)") from None
        if not links:
            raise ValueError("links is empty: give at least one Polodes(fixed, moving), e.g. "
                             "Polodes('line', ('circle', 2)) for the common cycloid")
        circles, extra, given = [], [], []
        for j, item in enumerate(links):
            lk = _parse_polodes(item, j)
            given.append(lk)
            kind = (lk.fixed[0], lk.moving[0])
            d = float(lk.phase)
            e = cmath.exp(1j * d)
            if kind == ("circle", "circle"):
                R, r = lk.fixed[1], lk.moving[1]
                if r == R:
                    raise ValueError(f"link {j}: equal circles (radius {R!r}) are the paper's "
                                     "rigid link (lambda'/lambda = 1): they cannot roll")
                ex = all(isinstance(v, numbers.Rational) for v in (R, r))
                rate = Fraction(r) / (Fraction(r) - Fraction(R)) if ex else \
                    float(r) / (float(r) - float(R))
                circles.append((R - r, rate, lk.phase))
                continue
            if kind == ("circle", "line"):
                P, kappa = float(lk.fixed[1]) * e * np.array([1, -1j]), 1j
            elif kind == ("line", "circle"):
                P, kappa = float(lk.moving[1]) * e * np.array([1j, -1]), 0j
            else:
                L = float(lk.length)
                if kind == ("spiral", "spiral"):
                    lam, lp = float(lk.fixed[1]), float(lk.moving[1])
                    if lam == lp:
                        raise ValueError(f"link {j}: equal spirals (lam = lam' = {lam!r}) are "
                                         "the paper's rigid link (lambda'/lambda = 1): they "
                                         "cannot roll")
                    kappa = (lam + 1j) * lp / (lp - lam)
                elif kind == ("line", "spiral"):
                    kappa = complex(-float(lk.moving[1]))
                else:                                   # spiral on a line
                    kappa = float(lk.fixed[1]) + 1j
                P = np.array([L * e])
            extra.append(_PolodeTerm.from_vector(P, kappa))
        obj = object.__new__(cls)
        obj._init_links(circles, offset)
        obj._extra = tuple(extra)
        obj._polodes = tuple(given)
        return obj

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


class Polodes(NamedTuple):
    """A link given by its fixed and moving polode (seed 001 eq. 1 and table).

    ``fixed``, ``moving``: ``"line"``, ``("circle", radius)`` or
    ``("spiral", lam)``; ``length``: size of a spiral link (``|V(0)|``, see
    :meth:`Chain.from_polodes`), None otherwise; ``phase`` in radians.

    >>> Polodes("line", ("circle", 2)).length is None
    True
    """
    fixed: object
    moving: object
    length: object = None
    phase: float = 0.0


def _parse_polode(spec, what):
    if isinstance(spec, str):
        spec = (spec,)
    try:
        items = tuple(spec)
    except TypeError:
        raise ValueError(f"{what} = {spec!r}: give 'line', ('circle', radius) or "
                         "('spiral', lam)") from None
    if not items or not isinstance(items[0], str):
        raise ValueError(f"{what} = {spec!r}: give 'line', ('circle', radius) or "
                         "('spiral', lam)")
    kind = items[0].strip().lower()
    if kind == "line":
        if len(items) != 1:
            raise ValueError(f"{what} = {spec!r}: a line has no parameter; write 'line'")
        return ("line",)
    if kind not in ("circle", "spiral") or len(items) != 2:
        raise ValueError(f"{what} = {spec!r}: give 'line', ('circle', radius) or "
                         "('spiral', lam)")
    v = _real(items[1], f"{what} {kind} parameter")
    if v == 0:
        raise ValueError(f"{what} = {spec!r}: " + (
            "a circle of radius 0 is a point, no polode" if kind == "circle" else
            "a spiral with lam = 0 has constant curvature: it is a circle; give "
            "('circle', radius)"))
    return (kind, v)


def _parse_polodes(item, j):
    if isinstance(item, Polodes):
        fields = tuple(item)
    else:
        try:
            fields = tuple(item)
        except TypeError:
            raise ValueError(f"link {j} = {item!r}: expected Polodes(fixed, moving, length, "
                             "phase)") from None
        if not 2 <= len(fields) <= 4:
            raise ValueError(f"link {j} = {item!r}: expected (fixed, moving[, length[, "
                             "phase]])")
    fixed = _parse_polode(fields[0], f"link {j} fixed polode")
    moving = _parse_polode(fields[1], f"link {j} moving polode")
    length = fields[2] if len(fields) > 2 else None
    phase = _real(fields[3] if len(fields) > 3 else 0.0, f"link {j} phase")
    kind = (fixed[0], moving[0])
    if kind == ("line", "line"):
        raise ValueError(f"link {j}: a line on a line cannot roll (a translation, "
                         "lambda = lambda' = inf); remove the link")
    if kind in (("circle", "spiral"), ("spiral", "circle")):
        raise ValueError(f"link {j}: a {kind[1]} rolling on a {kind[0]} is no link of the "
                         "paper's family (eq. 1: the spirals' sizes are tied by "
                         "(lam/lam')^(h+1)); use two spirals, two circles or a line")
    spiral = "spiral" in kind
    if spiral:
        if length is None:
            raise ValueError(f"link {j}: a spiral link needs its length |V(0)| (the size of "
                             "the spirals); give Polodes(fixed, moving, length, phase)")
        length = _real(length, f"link {j} length")
        if not float(length) > 0:
            raise ValueError(f"link {j}: length = {length!r} must be > 0")
    elif length is not None:
        raise ValueError(f"link {j}: length = {length!r} is given by the radii for "
                         f"{kind[0]} / {kind[1]}; leave it None")
    return Polodes(fixed, moving, length, phase)


def _padd(a, b):
    a, b = np.asarray(a, complex), np.asarray(b, complex)
    n = max(len(a), len(b))
    return np.pad(a, (0, n - len(a))) + np.pad(b, (0, n - len(b)))


def _pder(p):
    p = np.asarray(p, complex)
    return p[1:] * np.arange(1, len(p)) if len(p) > 1 else np.zeros(1, complex)


def _pshift(p, b):
    """Coefficients of ``p(x - b)`` (lowest degree first)."""
    p = np.asarray(p, complex)
    out = np.zeros(len(p), complex)
    for j, pj in enumerate(p):
        for k in range(j + 1):
            out[k] += pj * math.comb(j, k) * (-b) ** (j - k)
    return out


class _PolodeTerm:
    """``p(phi) e^{mu phi} + q(phi) e^{conj(mu) phi}`` of the support function h.

    The term of a link vector ``V = P(phi) e^{kappa phi}``: ``h = <V, n>`` gives
    ``mu = kappa - i``, ``p = -i P/2``, ``q = conj(p)`` (a real chain); complex
    evolutoid angles make ``q != conj(p)``.  ``scale``: the magnitude rounding
    is relative to.
    """
    __slots__ = ("mu", "p", "q", "scale")

    def __init__(self, mu, p, q, scale):
        self.mu, self.scale = complex(mu), float(scale)
        self.p, self.q = np.asarray(p, complex), np.asarray(q, complex)

    @classmethod
    def from_vector(cls, P, kappa):
        p = -0.5j * np.asarray(P, complex)
        return cls(complex(kappa) - 1j, p, np.conj(p), float(np.abs(p).max()))

    @staticmethod
    def _dk(mu, p, phi, k):
        """``D^k [p e^{mu phi}] = e^{mu phi} sum_j C(k, j) mu^(k-j) p^(j)``."""
        acc, pj = 0, p
        for j in range(k + 1):
            acc = acc + math.comb(k, j) * mu ** (k - j) * np.polynomial.polynomial.polyval(phi, pj)
            pj = _pder(pj)
        return acc * np.exp(mu * phi)

    def value(self, phi, k=0):
        return self._dk(self.mu, self.p, phi, k) + self._dk(self.mu.conjugate(), self.q, phi, k)

    def vector(self, phi):
        """The link vector ``2 i p(phi) e^{(mu + i) phi}`` (real chains: h = <V, n>)."""
        return 2j * np.polynomial.polynomial.polyval(phi, self.p) * np.exp((self.mu + 1j) * phi)

    @staticmethod
    def _evolutoid(mu, p, b):
        # h_b(psi) = cos b h(psi - b) + sin b h'(psi - b) on p(phi) e^{mu phi}
        s = _pshift(p, b)
        cb, sb = cmath.cos(b), cmath.sin(b)
        return cmath.exp(-mu * b) * _padd((cb + mu * sb) * s, sb * _pder(s))

    def evolutoid(self, b):
        deg = len(self.p) - 1
        grow = (abs(cmath.cos(b)) + (abs(self.mu) + deg) * abs(cmath.sin(b))) \
            * max(abs(cmath.exp(-self.mu * b)), abs(cmath.exp(-self.mu.conjugate() * b))) \
            * (1 + abs(b)) ** deg
        return _PolodeTerm(self.mu, self._evolutoid(self.mu, self.p, b),
                           self._evolutoid(self.mu.conjugate(), self.q, b), self.scale * grow)

    def imaginary_part(self):
        return float(np.abs(_padd(self.q, -np.conj(self.p))).max())

    def real_part(self):
        p = 0.5 * _padd(self.p, np.conj(self.q))
        return _PolodeTerm(self.mu, p, np.conj(p), self.scale)

    def rho_terms(self):
        """[(mu, coefficients)] of ``rho = h + h''``: ``(1 + mu^2) p + 2 mu p' + p''``."""
        out = []
        for mu, p in ((self.mu, self.p), (self.mu.conjugate(), self.q)):
            d1 = _pder(p)
            out.append((mu, _padd(_padd((1 + mu * mu) * p, 2 * mu * d1), _pder(d1))))
        return out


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

