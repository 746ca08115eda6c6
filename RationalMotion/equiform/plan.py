"""The pole plan of n systems: poles, circles, target points, four-poles (seed 002 §3-6)."""
from __future__ import annotations

import cmath
import itertools
import math
import numbers
from functools import cached_property

from .geometry import Circle, Line, TargetLine, SpecialPoint, is_finite_point, _points
from .motion import EquiformMotion
from .polynomials import _times

__all__ = ["PolePlan"]

# ---------------------------------------------------------------------------
def _unit(z):
    return z / abs(z)


def _dist(a, b):
    return abs(a - b)


class PolePlan:
    """The pole plan (Polplan, section 6) of ``n`` systems at time ``t``.

    ``motions`` are the moving systems ``Sigma_1 .. Sigma_{n-1}``; the fixed
    frame is ``Sigma_0``.  Keys are increasing index tuples.  Everything is
    in fixed-frame coordinates; see the module docstring for how index tuples
    map to the paper's ``(c1, p1), (c2, p2)``.  ``rtol`` is the relative
    tolerance of every degeneracy decision.  Elements are computed lazily.

    Attributes: ``n`` (number of systems, fixed frame included), ``t`` (None
    for :meth:`from_states`), ``motions``, ``spiral_constants`` (``c_0 = 0``
    first), ``poles`` (``poles[0] is None``; ``poles[k]`` is p_k of
    Sigma_k/Sigma_0), ``scale`` (diameter of the set of relative poles, the
    length unit of :func:`check_plan`).

    >>> m1 = EquiformMotion([1, 1j], [0, 1])
    >>> m2 = EquiformMotion([1, 1], [0])             # dilation about 0: pole 0, c = 1
    >>> plan = PolePlan([m1, m2], 0)
    >>> plan.n, plan.relative_poles[(0, 1)] == 1j, plan.relative_poles[(0, 2)] == 0
    (3, True, True)
    >>> plan.relative_poles[(1, 2)]                  # (i * i - 1 * 0)/(i - 1)
    (0.5+0.5j)
    """

    def __init__(self, motions, t, *, rtol=1e-12):
        if isinstance(motions, EquiformMotion):
            motions = [motions]
        try:
            motions = list(motions)
        except TypeError:
            raise ValueError(f"PolePlan: motions must be a list of EquiformMotion, got "
                             f"{motions!r}") from None
        for k, m in enumerate(motions):
            if not isinstance(m, EquiformMotion):
                raise ValueError(f"PolePlan: motions[{k}] is {m!r}, not an EquiformMotion; "
                                 "build it with EquiformMotion(a, b)")
        tt, scalar = _times(t)
        if not scalar:
            raise ValueError(f"PolePlan: t must be one real number, got shape {tt.shape}; "
                             "build one plan per instant")
        cs, ps = [], []
        for k, m in enumerate(motions, start=1):
            try:
                cs.append(m.spiral_constant(float(tt)))
                ps.append(m.pole(float(tt)))
            except ValueError as exc:
                raise ValueError(f"PolePlan: system {k} (motions[{k - 1}]): {exc}") from exc
        self.motions = tuple(motions)
        self.t = float(tt)
        self._setup(cs, ps, rtol)

    @classmethod
    def from_states(cls, spiral_constants, poles, *, rtol=1e-12):
        """A plan from instantaneous states: system ``k >= 1`` has ``c_k, p_k`` (2.3).

        >>> plan = PolePlan.from_states([1j, 1], [1j, 0])
        >>> plan.relative_poles[(1, 2)]
        (0.5+0.5j)
        """
        cs = _points(spiral_constants, "spiral_constants")
        ps = _points(poles, "poles")
        if cs.ndim != 1 or ps.shape != cs.shape:
            raise ValueError(f"from_states: need two flat lists of equal length, got shapes "
                             f"{cs.shape} and {ps.shape}")
        self = cls.__new__(cls)
        self.motions = None
        self.t = None
        self._setup([complex(c) for c in cs], [complex(p) for p in ps], rtol)
        return self

    # -- set-up -------------------------------------------------------------
    def _setup(self, cs, ps, rtol):
        rtol = float(rtol)
        if not (0 <= rtol < 1e-2):
            raise ValueError(f"PolePlan: rtol = {rtol!r} out of range; give 0 <= rtol < 1e-2")
        if len(cs) < 1:
            raise ValueError("PolePlan: need at least one moving system (n >= 2 systems)")
        for k, (c, p) in enumerate(zip(cs, ps), start=1):
            if not (cmath.isfinite(c) and cmath.isfinite(p)):
                raise ValueError(f"PolePlan: system {k} has spiral constant {c!r} and pole {p!r}; "
                                 "both must be finite")
            if c == 0:
                raise ValueError(f"PolePlan: system {k} has spiral constant c = 0 (an "
                                 "instantaneous translation, pole at infinity); choose another t")
        self.rtol = rtol
        self.n = len(cs) + 1
        self.spiral_constants = (0j,) + tuple(complex(c) for c in cs)
        self.poles = (None,) + tuple(complex(p) for p in ps)
        self._w = (0j,) + tuple(complex(c) * complex(p) for c, p in zip(cs, ps))
        # relative poles (3.2)
        c, w = self.spiral_constants, self._w
        rp = {}
        for a, b in itertools.combinations(range(self.n), 2):
            dc = c[a] - c[b]
            if abs(dc) <= rtol * max(abs(c[a]), abs(c[b])):
                same = abs(w[a] - w[b]) <= rtol * max(abs(w[a]), abs(w[b]), 1e-300)
                raise ValueError(
                    f"PolePlan: systems {a} and {b} have equal spiral constants c = {c[b]!r}"
                    + (" and equal poles: they are the same system; remove one of them"
                       if same else
                       ": their relative motion is a translation, the relative pole is at "
                       "infinity; change a(t) of one of them or choose another t"))
            rp[(a, b)] = (w[a] - w[b]) / dc
        self._rp = rp
        pts = list(rp.values())
        diam = max((_dist(x, y) for x, y in itertools.combinations(pts, 2)), default=0.0)
        self.scale = diam if diam > 0 else max(1.0, abs(pts[0]))
        for i, j, k in itertools.combinations(range(self.n), 3):
            trio = [((i, j), rp[(i, j)]), ((i, k), rp[(i, k)]), ((j, k), rp[(j, k)])]
            for (k1, z1), (k2, z2) in itertools.combinations(trio, 2):
                if _dist(z1, z2) <= rtol * self.scale:
                    raise ValueError(
                        f"PolePlan: the relative poles p{k1} = {z1!r} and p{k2} = {z2!r} "
                        f"coincide (then all three poles of systems {(i, j, k)} coincide and "
                        "the three-pole circle is undetermined); move a pole or change a "
                        "spiral constant, or choose another t")

    # -- basic quantities -----------------------------------------------------
    def _key(self, *idx):
        for x in idx:
            if not (isinstance(x, numbers.Integral) and 0 <= x < self.n):
                raise ValueError(f"PolePlan: system index {x!r} out of range 0..{self.n - 1}")
        if len(set(idx)) != len(idx):
            raise ValueError(f"PolePlan: indices {idx} must be distinct")
        return tuple(sorted(int(x) for x in idx))

    def relative_pole(self, a, b):
        """Relative pole ``p_ab = (c_a p_a - c_b p_b)/(c_a - c_b)`` (3.2); ``p_0k = p_k``.

        >>> PolePlan.from_states([1j, 1], [1j, 0]).relative_pole(2, 1)
        (0.5+0.5j)
        """
        return self._rp[self._key(a, b)]

    def relative_spiral_constant(self, moving, observer):
        """Spiral constant of ``Sigma_moving`` relative to ``Sigma_observer``: ``c_m - c_o``.

        (2.6: swapping the roles flips the sign.)

        >>> PolePlan.from_states([1j, 1], [1j, 0]).relative_spiral_constant(1, 2)
        (-1+1j)
        """
        self._key(moving, observer)
        return self.spiral_constants[moving] - self.spiral_constants[observer]

    def relative_velocity(self, z, moving, observer=0):
        """Velocity of the point of ``Sigma_moving`` at ``z`` as seen from ``Sigma_observer``.

        ``(c_m - c_o)(z - p_mo)`` (3.1, 4.2), drawn in the fixed frame (the
        observer's velocity vector times ``a_o(t)``: directions relative to
        each other and ratios of speeds are those seen by the observer).

        >>> PolePlan.from_states([1j], [1j]).relative_velocity(0, 1)   # i (0 - i)
        (1+0j)
        """
        self._key(moving, observer)
        zz = _points(z)
        c, w = self.spiral_constants, self._w
        v = (c[moving] - c[observer]) * zz - (w[moving] - w[observer])
        return complex(v) if zz.ndim == 0 else v

    @property
    def relative_poles(self):
        """{(a, b): p_ab} for all C(n, 2) pairs (3.2): ``(c_a p_a - c_b p_b)/(c_a - c_b)``.

        >>> len(PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).relative_poles)   # C(4, 2)
        6
        """
        return dict(self._rp)

    # -- three-pole circles ----------------------------------------------------
    def circle_coefficients(self, i, j, k):
        """``(A, B, C)`` of (4.7) ``A z zbar + conj(B) z - B zbar + C = 0`` for a triple.

        ``A = sum conj(c1)(c2 - c3)``, ``B = sum conj(c1)(c2 p2 - c3 p3)``,
        ``C = sum conj(c1 p1)(c2 p2 - c3 p3)`` (cyclic sums; the fixed frame has
        ``c = c p = 0``).  A and C are imaginary.

        >>> A, B, C = PolePlan.from_states([1j, 1], [1j, 0]).circle_coefficients(0, 1, 2)
        >>> B / A == 0.5j               # centre of the circle through 0, i, (1+i)/2
        True
        """
        key = self._key(i, j, k)
        c = [self.spiral_constants[x] for x in key]
        w = [self._w[x] for x in key]
        A = B = C = 0j
        for x in range(3):
            y, z = (x + 1) % 3, (x + 2) % 3
            A += c[x].conjugate() * (c[y] - c[z])
            B += c[x].conjugate() * (w[y] - w[z])
            C += w[x].conjugate() * (w[y] - w[z])
        return A, B, C

    def _is_line_triple(self, key):
        i, j, k = key
        c = self.spiral_constants
        u, v = c[j] - c[i], c[k] - c[i]
        A = self.circle_coefficients(*key)[0]
        return abs(A) <= 2 * self.rtol * abs(u) * abs(v)

    def three_pole_circle(self, i, j, k):
        """The three-pole circle Q_ijk (3.3, 4.7, 4.8; Satz 1) through p_ij, p_ik, p_jk.

        Centre ``B/A``, radius ``sqrt((|B|^2 + A C)/|A|^2)`` (4.8).  A
        :class:`Line` when ``A = 0`` (the relative spiral constants have equal
        arguments mod pi): ``conj(B) z - B zbar + C = 0``.

        >>> q = PolePlan.from_states([1j, 1], [1j, 0]).three_pole_circle(0, 1, 2)
        >>> q.centre == 0.5j, q.radius
        (True, 0.5)
        """
        key = self._key(i, j, k)
        A, B, C = self.circle_coefficients(*key)
        if self._is_line_triple(key):
            if abs(B) == 0:
                raise ValueError(f"three_pole_circle{key}: A = B = 0, the circle is "
                                 "undetermined (coincident poles?)")
            return Line(-1j * C.imag * B / (2 * abs(B) ** 2), B)
        r2 = (abs(B) ** 2 + (A * C).real) / abs(A) ** 2
        return Circle(B / A, math.sqrt(max(r2, 0.0)))

    @cached_property
    def three_pole_circles(self):
        """{(a, b, c): Circle or Line} for all C(n, 3) triples (4.7, 4.8): centre B/A.

        >>> len(PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).three_pole_circles)   # C(4, 3)
        4
        """
        return {key: self.three_pole_circle(*key)
                for key in itertools.combinations(range(self.n), 3)}

    # -- Apollonius circles -----------------------------------------------------
    def apollonius_circle(self, a, b, observer=0):
        """Apollonius circle R_ab (3.4-3.6): equal speeds of Sigma_a and Sigma_b seen from the observer.

        ``|z - p1| : |z - p2| = rho2 : rho1`` with ``(c1, p1) = (c_a - c_o, p_ao)``,
        ``(c2, p2) = (c_b - c_o, p_bo)``: centre ``(rho1^2 p1 - rho2^2 p2)/(rho1^2 -
        rho2^2)``, radius ``rho1 rho2 |p1 - p2| / |rho1^2 - rho2^2|``.  For
        ``rho1 = rho2`` the perpendicular bisector :class:`Line` of p1, p2.

        >>> PolePlan.from_states([2, 1], [0, 3]).apollonius_circle(1, 2)   # |z| : |z-3| = 1 : 2
        Circle(centre=(-1+0j), radius=2.0)
        """
        self._key(a, b, observer)
        c = self.spiral_constants
        r1, r2 = abs(c[a] - c[observer]), abs(c[b] - c[observer])
        p1, p2 = self.relative_pole(a, observer), self.relative_pole(b, observer)
        if abs(r1 - r2) <= self.rtol * max(r1, r2):
            return Line((p1 + p2) / 2, 1j * (p2 - p1))
        den = r1 * r1 - r2 * r2
        return Circle((r1 * r1 * p1 - r2 * r2 * p2) / den, r1 * r2 * abs(p1 - p2) / abs(den))

    @cached_property
    def apollonius_circles(self):
        """{(a, b): Circle or Line} for the C(n-1, 2) pairs of moving systems (observer Sigma_0).

        Pairs with the fixed frame are left out: there the "circle" is the point
        circle at the pole (only the pole has speed 0).  (3.6): ``|z - p1| : |z - p2|
        = rho2 : rho1``.

        >>> R = PolePlan.from_states([1j, 1], [1j, 0]).apollonius_circles   # rho1 = rho2
        >>> list(R), R[(1, 2)].direction, abs(R[(1, 2)].point - 0.5j) < 1e-15   # y = 1/2
        ([(1, 2)], (1+0j), True)
        """
        return {(a, b): self.apollonius_circle(a, b, 0)
                for a, b in itertools.combinations(range(1, self.n), 2)}

    # -- q points and spiral motions (section 2, 3) --------------------------------
    def q_point(self, a, b, observer=0):
        """q_ab: the second intersection of Q and R_ab, where the velocities are opposite (§3).

        ``(c1 (q - p1) = -c2 (q - p2))`` with ``(c1, p1) = (c_a - c_o, p_ao)``,
        ``(c2, p2) = (c_b - c_o, p_bo)``: ``q = (c1 p1 + c2 p2)/(c1 + c2)``; a
        :class:`SpecialPoint` when ``c1 + c2 = 0``.

        >>> PolePlan.from_states([1j, 1], [1j, 0]).q_point(1, 2)
        (-0.5+0.5j)
        """
        from .spirals import opposite_velocity_point
        self._key(a, b, observer)
        c = self.spiral_constants
        c1, c2 = c[a] - c[observer], c[b] - c[observer]
        return opposite_velocity_point(c1, self.relative_pole(a, observer), c2,
                                       self.relative_pole(b, observer), self.rtol)

    @cached_property
    def q_points(self):
        """{(a, b): q_ab} for the pairs of moving systems (observer Sigma_0), as apollonius_circles.

        >>> list(PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).q_points)
        [(1, 2), (1, 3), (2, 3)]
        """
        return {(a, b): self.q_point(a, b, 0)
                for a, b in itertools.combinations(range(1, self.n), 2)}

    def substitute_spiral_motion(self, k):
        """The substitute spiral motion (2.4) of Sigma_k at this instant (k >= 1).

        >>> PolePlan.from_states([1j, 1], [1j, 0]).substitute_spiral_motion(2)
        SpiralMotion(c=(1+0j), p=0j)
        """
        from .spirals import SpiralMotion
        if k == 0:
            raise ValueError("substitute_spiral_motion: system 0 is the fixed frame; give k >= 1")
        self._key(k, 0)
        return SpiralMotion(self.spiral_constants[k], self.poles[k], self.t)

    # -- target points ------------------------------------------------------------
    def target_point_from(self, observer, a, b):
        """Target point s (3.7) of Sigma_a, Sigma_b seen from ``observer``, by the formula.

        ``(c1 conj(c2) - conj(c1) c2) s = (c1 - conj(c1)) c2 p2 - (c2 - conj(c2)) c1 p1``
        with ``(c1, p1) = (c_a - c_o, p_ao)`` and ``(c2, p2) = (c_b - c_o, p_bo)``.
        Satz 1: the same point for each of the three observers.  Raises
        ValueError if the denominator vanishes (use :attr:`target_points`).

        >>> PolePlan.from_states([1j, 1], [1j, 0]).target_point_from(0, 1, 2)
        0j
        """
        self._key(observer, a, b)
        c, w = self.spiral_constants, self._w
        c1, w1 = c[a] - c[observer], w[a] - w[observer]
        c2, w2 = c[b] - c[observer], w[b] - w[observer]
        den = c1 * c2.conjugate() - c1.conjugate() * c2
        if abs(den) <= 2 * self.rtol * abs(c1) * abs(c2):
            raise ValueError(f"target_point_from({observer}, {a}, {b}): the relative spiral "
                             "constants have equal arguments mod pi, the target point is not "
                             "finite; see target_points")
        return ((c1 - c1.conjugate()) * w2 - (c2 - c2.conjugate()) * w1) / den

    def target_point(self, i, j, k):
        """Target point s_ijk (3.7; Satz 1) of the triple, or a :class:`SpecialPoint`.

        Observer ``i`` (the smallest index), systems ``j, k``.  When Q_ijk is a
        line, the velocities on it are parallel: the target point is at infinity
        in that direction, or undetermined if they run along the line.

        >>> plan = PolePlan.from_states([1j, 1], [1j, 0])
        >>> plan.target_point(0, 1, 2) == plan.target_point_from(2, 0, 1) == 0
        True
        >>> PolePlan.from_states([1j, 2j], [0, 1]).target_point(0, 1, 2).kind
        'infinite'
        """
        key = self._key(i, j, k)
        Q = self.three_pole_circles[key]
        if isinstance(Q, Line):
            u = self.spiral_constants[key[1]] - self.spiral_constants[key[0]]
            d = u * Q.direction
            if abs((d * Q.direction.conjugate()).imag) <= self.rtol * abs(d):
                return SpecialPoint("undetermined", Q.direction,
                                    f"Q{key} is a line and the relative spiral constants are "
                                    "real (mod sign): all path tangents run along Q itself")
            return SpecialPoint("infinite", _unit(d),
                                f"Q{key} is a line: the path tangents of its points are parallel")
        return self.target_point_from(*key)

    @cached_property
    def target_points(self):
        """{(a, b, c): s_abc} for all C(n, 3) triples (3.7); SpecialPoint where not finite.

        >>> PolePlan.from_states([1j, 1], [1j, 0]).target_points
        {(0, 1, 2): 0j}
        """
        return {key: self.target_point(*key) for key in itertools.combinations(range(self.n), 3)}

    # -- four-poles ----------------------------------------------------------------
    def four_pole_from(self, observer, a, b, d):
        """Four-pole by (5.4) with the given observer: returns ``(v, conditioning)``.

        ``v = (e1 p1 conj(d23) + e2 p2 conj(d31) + e3 p3 conj(d12)) /
        (e1 conj(d23) + e2 conj(d31) + e3 conj(d12))``, ``e_k = c_k/conj(c_k)``,
        ``d_kl = p_l - p_k``, with ``(c_k, p_k)`` the spiral constants and poles
        of the three other systems relative to the observer.  ``conditioning``
        is ``|denominator| / max |d_kl|`` (0: degenerate).

        >>> v, cond = PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).four_pole_from(0, 1, 2, 3)
        >>> bool(cond > 0.1)
        True
        """
        self._key(observer, a, b, d)
        c = self.spiral_constants
        ks = (a, b, d)
        e = [(c[k] - c[observer]) / (c[k] - c[observer]).conjugate() for k in ks]
        P = [self.relative_pole(k, observer) for k in ks]
        d23, d31, d12 = P[2] - P[1], P[0] - P[2], P[1] - P[0]
        num = (e[0] * P[0] * d23.conjugate() + e[1] * P[1] * d31.conjugate()
               + e[2] * P[2] * d12.conjugate())
        den = e[0] * d23.conjugate() + e[1] * d31.conjugate() + e[2] * d12.conjugate()
        cond = abs(den) / max(abs(d23), abs(d31), abs(d12))
        v = num / den if den != 0 else complex("inf")
        return v, cond

    def four_pole(self, a, b, c, d):
        """Four-pole v_abcd (5.4; Satz 2), or a :class:`SpecialPoint`.

        Evaluated with the best-conditioned of the four observers.

        >>> plan = PolePlan.from_states([1j, 1, 2j], [1j, 0, 1])
        >>> v = plan.four_pole(0, 1, 2, 3)
        >>> all(plan.three_pole_circles[k].distance(v) < 1e-12
        ...     for k in [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)])
        True
        """
        key = self._key(a, b, c, d)
        best = None
        for o in key:
            others = tuple(x for x in key if x != o)
            v, cond = self.four_pole_from(o, *others)
            if best is None or cond > best[1]:
                best = (v, cond)
        v, cond = best
        if cond > self.rtol and cmath.isfinite(v):
            return v
        circles = [self.three_pole_circles[tr] for tr in itertools.combinations(key, 3)]
        if all(isinstance(q, Line) for q in circles):
            return SpecialPoint("infinite", None,
                                f"the four three-pole circles of {key} are lines: they meet "
                                "in the point at infinity of the inversive plane")
        return SpecialPoint("undetermined", None,
                            f"(5.4) is 0/0 for every observer of {key}")

    @cached_property
    def four_poles(self):
        """{(a, b, c, d): v_abcd} for all C(n, 4) quadruples (5.4).

        >>> len(PolePlan.from_states([1j, 1, 2j, -1], [1j, 0, 1, 2]).four_poles)   # C(5, 4)
        5
        """
        return {key: self.four_pole(*key) for key in itertools.combinations(range(self.n), 4)}

    # -- target lines ----------------------------------------------------------------
    def target_line(self, a, b, c, d):
        """The line of Satz 2 through the four-pole and the four target points.

        Its direction is the common path tangent at the four-pole: any nonzero
        relative velocity ``(c_x - c_y)(v - p_xy)`` there (the largest is used).

        >>> plan = PolePlan.from_states([1j, 1, 2 + 1j], [1j, 0, 1])
        >>> line = plan.target_line(0, 1, 2, 3)
        >>> max(line.distance(s) for s in line.target_points.values()) < 1e-12
        True
        """
        key = self._key(a, b, c, d)
        v = self.four_poles[key]
        tps = {tr: self.target_points[tr] for tr in itertools.combinations(key, 3)}
        if is_finite_point(v):
            c_, w = self.spiral_constants, self._w
            vel = [(c_[x] - c_[y]) * v - (w[x] - w[y]) for x, y in itertools.combinations(key, 2)]
            best = max(vel, key=abs)
            if best != 0:
                return TargetLine(v, best, four_pole=v, target_points=tps)
        finite = [s for s in tps.values() if is_finite_point(s)]
        if len(finite) >= 2:
            s1, s2 = max(itertools.combinations(finite, 2), key=lambda pr: abs(pr[0] - pr[1]))
            if s1 != s2:
                return TargetLine(s1, s2 - s1, four_pole=v, target_points=tps)
        dirs = [s.direction for s in tps.values()
                if isinstance(s, SpecialPoint) and s.kind == "infinite" and s.direction]
        if finite and dirs:
            return TargetLine(finite[0], dirs[0], four_pole=v, target_points=tps)
        return TargetLine(None, None, four_pole=v, target_points=tps)

    @cached_property
    def target_lines(self):
        """{(a, b, c, d): TargetLine} for all C(n, 4) quadruples (Satz 2).

        >>> len(PolePlan.from_states([1j, 1, 2j, -1], [1j, 0, 1, 2]).target_lines)
        5
        """
        return {key: self.target_line(*key) for key in itertools.combinations(range(self.n), 4)}

    def check(self):
        """Same as :func:`check_plan(self) <check_plan>` (Satz 1 and Satz 2).

        >>> PolePlan.from_states([1j, 1, 2j], [1j, 0, 1]).check().ok()
        True
        """
        from .check import check_plan      # check imports this module
        return check_plan(self)

    def __repr__(self):
        when = f", t={self.t!r}" if self.t is not None else ""
        return f"<PolePlan n={self.n}{when} scale={self.scale:.6g}>"

