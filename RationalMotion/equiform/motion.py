"""The planar equiform (similarity) motion ``z = a(t) z' + b(t)`` (seed 002, 1.1-2.6)."""
from __future__ import annotations

import numpy as np

from ..nurbs import NurbsCurve, curve_from_homogeneous  # noqa: F401  (NurbsCurve: return type)
from .geometry import _points
from .polynomials import _CPoly, _EPS, _ZERO_FACTOR, _parse_number, _rtrim, _times, _out

__all__ = ["EquiformMotion"]


# ---------------------------------------------------------------------------
class EquiformMotion:
    """The planar similarity motion ``z = a(t) z' + b(t)`` (1.1).

    ``a`` and ``b`` are complex polynomials (coefficient lists, lowest degree
    first; int, float, complex, Fraction).  An optional common ``denominator``
    ``d`` gives the rational motion ``z = (a(t) z' + b(t)) / d(t)``; this is the
    representation of :meth:`inverse` and :meth:`relative_to`, whose results
    are in general not polynomial.  ``a/d`` must not be constant: a motion with
    constant ``a`` is a translation and has no spiral constant and no pole.

    >>> m = EquiformMotion([1, 1j], [0, 1])       # a = 1 + i t, b = t
    >>> m.position(1, 2)                          # a(2)*1 + b(2)
    (3+2j)
    >>> m.is_polynomial
    True
    """

    def __init__(self, a, b, denominator=(1,)):
        A = _CPoly.parse(a, "a")
        B = _CPoly.parse(b, "b")
        D = _CPoly.parse(denominator, "denominator")
        if D.is_zero():
            raise ValueError(f"denominator: d(t) = {D.text()} is identically zero; give a "
                             "nonzero polynomial (the default [1] is a polynomial motion)")
        if A.is_zero():
            raise ValueError(f"a: a(t) = {A.text()} is identically zero, so the moving plane "
                             "collapses to a point; give a(t) with nonzero coefficients, e.g. "
                             "a=[1, 1j]")
        W = A.deriv() * D - A * D.deriv()        # a' = W / D^2
        scale = max(float(np.abs(A._numeric()).max()) * float(np.abs(D._numeric()).max()), 1e-300)
        if W.is_zero() or float(np.abs(W._numeric()).max()) <= _ZERO_FACTOR * _EPS * scale:
            raise ValueError(f"a: a(t) = {A.text()}"
                             + ("" if D.degree == 0 and D.is_real() and D.re[0] == 1
                                else f" / ({D.text()})")
                             + " is constant, so z = a z' + b is a pure translation without "
                             "spiral constant c = a'/a or pole; give a(t) of degree >= 1, e.g. "
                             "a=[1, 1j] (for relative motions: the two systems have "
                             "proportional a(t))")
        self._A, self._B, self._D, self._W = A, B, D, W

    # -- data -------------------------------------------------------------
    @property
    def a(self):
        """Coefficients of the numerator ``a(t)`` (lowest degree first)."""
        return self._A.coefficients()

    @property
    def b(self):
        """Coefficients of the numerator ``b(t)`` (lowest degree first)."""
        return self._B.coefficients()

    @property
    def denominator(self):
        """Coefficients of the common denominator ``d(t)`` (``(1,)`` if polynomial)."""
        return self._D.coefficients()

    @property
    def is_polynomial(self):
        """True if the denominator is a constant."""
        return self._D.degree == 0

    def __repr__(self):
        s = f"EquiformMotion(a={list(self.a)!r}, b={list(self.b)!r}"
        if not (self._D.degree == 0 and self._D.is_real() and self._D.re[0] == 1):
            s += f", denominator={list(self.denominator)!r}"
        return s + ")"

    # -- evaluation helpers -------------------------------------------------
    def _check_nonzero(self, poly, t, scalar, what, hint):
        bad = poly.negligible_at(t)
        if np.any(bad):
            tb = float(np.asarray(t)[bad].ravel()[0]) if not scalar else float(t)
            raise ValueError(f"{what} at t = {tb!r}: {hint}")

    def _ab(self, t, scalar):
        self._check_nonzero(self._D, t, scalar, "the denominator d(t) vanishes",
                            "the position is at infinity there; choose another t")
        D = self._D(t)
        return self._A(t) / D, self._B(t) / D

    def evaluate(self, t):
        """``(a(t), b(t))`` of (1.1) (denominator divided out).

        >>> EquiformMotion([1, 1j], [0, 1]).evaluate(1)
        ((1+1j), (1+0j))
        """
        tt, scalar = _times(t)
        a, b = self._ab(tt, scalar)
        return _out(a, scalar), _out(b, scalar)

    def position(self, z_prime, t):
        """Fixed-frame position ``z = a(t) z' + b(t)`` (1.1) of the moving point ``z'``.

        >>> EquiformMotion([1, 1j], [0, 1]).position(1j, 1)    # (1+i) i + 1
        1j
        """
        tt, scalar = _times(t)
        zp = _points(z_prime, "z_prime")
        a, b = self._ab(tt, scalar)
        z = a * zp + b
        return _out(z, scalar and zp.ndim == 0)

    def moving_coordinates(self, z, t):
        """The moving coordinates ``z' = (z - b(t)) / a(t)`` of the fixed point ``z``.

        >>> EquiformMotion([1, 1j], [0, 1]).moving_coordinates(1j, 1)
        1j
        """
        tt, scalar = _times(t)
        zz = _points(z)
        self._check_nonzero(self._A, tt, scalar, "a(t) vanishes",
                            "the moving plane is collapsed to a point; choose another t")
        a, b = self._ab(tt, scalar)
        return _out((zz - b) / a, scalar and zz.ndim == 0)

    def spiral_constant(self, t):
        """The spiral constant ``c = a'/a = rho e^{i sigma}`` (2.3).

        For the rational form ``a = A/D``: ``c = A'/A - D'/D``.  Vectorised over t.

        >>> EquiformMotion([1, 1j], [0, 1]).spiral_constant(0)   # a' / a = i / 1
        1j
        >>> EquiformMotion([1, 1], [0]).spiral_constant([0, 1])   # 1/(1+t): a pure dilation
        array([1. +0.j, 0.5+0.j])
        """
        tt, scalar = _times(t)
        self._check_nonzero(self._A, tt, scalar, "a(t) vanishes",
                            "the moving plane is collapsed to a point; choose another t")
        self._check_nonzero(self._D, tt, scalar, "the denominator d(t) vanishes",
                            "the position is at infinity there; choose another t")
        c = self._W(tt) / (self._A(tt) * self._D(tt))
        return _out(c, scalar)

    def pole(self, t):
        """The instantaneous pole ``p = b - b' a / a'`` (2.2, with 2.1), fixed-frame coordinates.

        With ``a = A/D, b = B/D`` and ``W = A'D - AD'``:
        ``p = (B W - (B'D - BD') A) / (D W)``.  ValueError where ``a'(t) = 0``
        (instantaneous translation: pole at infinity).  Vectorised over t.

        >>> EquiformMotion([1, 1j], [0, 1]).pole(0)    # 0 - 1 * 1 / i
        1j
        """
        tt, scalar = _times(t)
        self._check_nonzero(self._A, tt, scalar, "a(t) vanishes",
                            "the moving plane is collapsed to a point; choose another t")
        self._check_nonzero(self._D, tt, scalar, "the denominator d(t) vanishes",
                            "the position is at infinity there; choose another t")
        self._check_nonzero(self._W, tt, scalar, "a'(t) = 0 (spiral constant c = 0)",
                            "the motion is instantaneously a translation and its pole is at "
                            "infinity; choose another t")
        A, D, W = self._A(tt), self._D(tt), self._W(tt)
        B, dB, dD = self._B(tt), self._B.deriv()(tt), self._D.deriv()(tt)
        p = (B * W - (dB * D - B * dD) * A) / (D * W)
        return _out(p, scalar)

    def velocity(self, z, t):
        """Velocity of the moving point currently at the fixed-frame position ``z``.

        ``dz/dt = a' z' + b'`` (1.2) with ``z' = (z - b)/a``, i.e.
        ``c (z - b) + b'``, which equals ``c (z - p)`` (2.3).  ``z`` and ``t``
        broadcast against each other.

        >>> EquiformMotion([1, 1j], [0, 1]).velocity(0, 0)   # i (0 - i)
        (1+0j)
        """
        tt, scalar = _times(t)
        zz = _points(z)
        c = self.spiral_constant(tt)
        a, b = self._ab(tt, scalar)
        D, dD = self._D(tt), self._D.deriv()(tt)
        db = (self._B.deriv()(tt) * D - self._B(tt) * dD) / (D * D)
        v = c * (zz - b) + db
        return _out(v, scalar and zz.ndim == 0)

    # -- derived motions ----------------------------------------------------
    def inverse(self):
        """The inverse motion ``z' = (z - b)/a`` (2.5); its spiral constant is ``-c`` (2.6).

        Representation: ``(a, b, d) -> (d, -b, a)``, i.e. the inverse of
        ``z = (a z' + b)/d`` is ``z' = (d z - b)/a``.  Its pole, in the moving
        coordinates of ``self``, is ``self.moving_coordinates(self.pole(t), t)``.

        >>> m = EquiformMotion([1, 1j], [0, 1])
        >>> m.inverse().spiral_constant(0) == -m.spiral_constant(0)
        True
        """
        return EquiformMotion(self._D.coefficients(), (-self._B).coefficients(),
                              self._A.coefficients())

    def relative_to(self, other):
        """The motion of ``self``'s moving system relative to ``other``'s moving system.

        With ``z = a1 z1 + b1`` (self) and ``z = a2 z2 + b2`` (other):
        ``z2 = (a1/a2) z1 + (b1 - b2)/a2``.  Representation (rational, common
        denominator): for ``a_k = A_k/D_k, b_k = B_k/D_k`` the result is
        ``(A1 D2, B1 D2 - B2 D1, D1 A2)``.  Its spiral constant is ``c1 - c2``
        and its pole, mapped to the fixed frame by ``other.position``, is the
        relative pole ``p12 = (c1 p1 - c2 p2)/(c1 - c2)`` (3.2).

        >>> m1 = EquiformMotion([1, 1j], [0, 1]); m2 = EquiformMotion([1, 1], [0])
        >>> m1.relative_to(m2).spiral_constant(0)   # i - 1
        (-1+1j)
        """
        if not isinstance(other, EquiformMotion):
            raise ValueError(f"relative_to: expected an EquiformMotion, got {other!r}")
        A1, B1, D1 = self._A, self._B, self._D
        A2, B2, D2 = other._A, other._B, other._D
        try:
            return EquiformMotion((A1 * D2).coefficients(), (B1 * D2 - B2 * D1).coefficients(),
                                  (D1 * A2).coefficients())
        except ValueError as exc:
            raise ValueError(f"relative_to: the relative motion of {self!r} with respect to "
                             f"{other!r} has constant a(t) (the two a(t) are proportional), so "
                             "it is a translation without pole; change a(t) of one of them"
                             ) from exc

    # -- the instant as a spiral motion (2.4) ----------------------------------------
    def substitute_spiral_motion(self, t0):
        """The substitute spiral motion (Ersatzspiralung, 2.4) at ``t0``: a SpiralMotion.

        >>> EquiformMotion([1, 1j], [0, 1]).substitute_spiral_motion(0).p
        1j
        """
        from .spirals import substitute_spiral_motion
        return substitute_spiral_motion(self, t0)

    def osculating_spiral(self, z_prime, t0, s_range=None, samples=129):
        """Points of the logarithmic spiral L (2.4) touching the path of ``z_prime`` at ``t0``.

        >>> L = EquiformMotion([1, 1j], [0, 1]).osculating_spiral(0, 0, (-1, 1), 5)
        >>> L.shape
        (5,)
        """
        from .spirals import osculating_spiral
        return osculating_spiral(self, z_prime, t0, s_range, samples)

    # -- trajectories -------------------------------------------------------
    def trajectory_polynomials(self, z_prime):
        """Homogeneous polynomials ``[x0, x1, x2, x3]`` of the path of ``z'`` (exact).

        ``z = (a z' + b)/d``: ``x0 = |d|^2`` (``d`` itself if real), ``x1 + i x2 =
        (a z' + b) conj(d)``, ``x3 = 0``.

        >>> EquiformMotion([1, 1j], [0, 1]).trajectory_polynomials(1)   # x = 1 + t, y = t
        [(1,), (1, 1), (0, 1.0), (0,)]
        >>> EquiformMotion([1, 1], [Fraction(1, 3)]).trajectory_polynomials(2)
        [(1,), (Fraction(7, 3), 2), (0,), (0,)]
        """
        zr, zi = _parse_number(z_prime, "z_prime")
        N = self._A * _CPoly((zr,), (zi,)) + self._B
        D = self._D
        if D.is_real():
            x0 = D.re
        else:
            N = N * D.conj()
            x0 = (D * D.conj()).re
        return [_rtrim(x0), _rtrim(N.re), _rtrim(N.im), (0,)]

    def trajectory(self, z_prime, t_range=(0, 1)):
        """The exact path (1.1) of the moving point ``z'`` for t in ``t_range``, as a NurbsCurve.

        Lies in the plane z = 0; the curve parameter is ``u = t``.  Polynomial
        motions give polynomial (non-rational, ``x0 = 1``) curves.

        >>> c = EquiformMotion([1, 1j], [0, 1]).trajectory(1, (0, 2))
        >>> c.evaluate(2).tolist()          # a(2) + b(2) = 3 + 2i
        [3.0, 2.0, 0.0]
        """
        return curve_from_homogeneous(self.trajectory_polynomials(z_prime), t_range=t_range,
                                      what="equiform trajectory")

