"""Tests of RationalMotion.equiform (Wunderlich 1987, MATH.md section 5).

Every geometric claim is checked by an independent route: velocities by
numerical differentiation of the positions a(t) z' + b(t) (evaluated here with
numpy from the coefficient lists, not through the module), relative poles by
solving the linear equation of equal velocities, circles as circumcircles of
three points, target points as intersections of path tangents.
"""
import doctest
import itertools
import cmath
import math
from fractions import Fraction
from math import comb

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, event, given, settings
from hypothesis import strategies as st

import RationalMotion.equiform as eq
from helpers import circumcircle, line_intersection
from RationalMotion.equiform import (Circle, EquiformMotion, Line, PolePlan, SpecialPoint,
                                     SpiralMotion, TargetLine, check_plan, is_finite_point)

P = np.polynomial.polynomial


# ---------------------------------------------------------------------------
# test-side reference computations
def pv(coeffs, t):
    return P.polyval(t, np.array([complex(c) for c in coeffs]))


class Ref:
    """A polynomial motion z = a(t) z' + b(t) evaluated independently of the module."""

    def __init__(self, a, b):
        self.a, self.b = a, b

    def pos(self, zp, t):
        return pv(self.a, t) * zp + pv(self.b, t)

    def local(self, z, t):
        return (z - pv(self.b, t)) / pv(self.a, t)


def d5(f, t, h=1e-3):
    """Five-point central difference f'(t)."""
    return (-f(t + 2 * h) + 8 * f(t + h) - 8 * f(t - h) + f(t - 2 * h)) / (12 * h)


def num_velocity(ref, z, t):
    """Velocity (fixed frame) of the point of ref's moving system now at z."""
    zp = ref.local(z, t)
    return d5(lambda s: ref.pos(zp, s), t)


def num_velocity_seen_from(ref, obs, z, t):
    """Velocity, in obs's own coordinates, of ref's point now at z (fixed frame)."""
    zp = ref.local(z, t)
    return d5(lambda s: obs.local(ref.pos(zp, s), s), t)


# circumcircle and line_intersection: tests/helpers.py
def dist_to_line(q, z, d):
    return abs(((q - z) * np.conj(d)).imag) / abs(d)


def random_motion(rng, deg_a=2, deg_b=2):
    a = list(rng.normal(size=deg_a + 1) + 1j * rng.normal(size=deg_a + 1))
    b = list(rng.normal(size=deg_b + 1) + 1j * rng.normal(size=deg_b + 1))
    return a, b


def field_value(c, p, z):
    return c * (z - p)


def ref_relative_pole(ca, pa, cb, pb):
    """Point where the velocity fields ca(z-pa) and cb(z-pb) agree, by a real 2x2 solve.

    Fixed frame: c = 0 (p irrelevant).  The real linear map z -> (ca - cb) z is
    sampled at 1 and i, never divided in complex arithmetic.
    """
    def f(z):
        return (ca * (z - pa) if ca != 0 else 0) - (cb * (z - pb) if cb != 0 else 0)
    f0 = f(0)
    col1, col2 = f(1) - f0, f(1j) - f0
    M = np.array([[col1.real, col2.real], [col1.imag, col2.imag]])
    x, y = np.linalg.solve(M, [-f0.real, -f0.imag])
    return complex(x, y)


# ---------------------------------------------------------------------------
def test_doctests():
    """The examples of the package and of every module in it (the package's names in scope)."""
    import importlib
    import pkgutil
    names = {k: getattr(eq, k) for k in eq.__all__}
    failed = attempted = 0
    for mod in [eq] + [importlib.import_module(f"{eq.__name__}.{m.name}")
                          for m in pkgutil.iter_modules(eq.__path__)]:
        g = dict(names, np=np, math=math, Fraction=Fraction)
        res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS, extraglobs=g)
        failed, attempted = failed + res.failed, attempted + res.attempted
    assert failed == 0 and attempted > 30


def test_every_public_function_has_a_docstring_with_example():
    for name in eq.__all__:
        obj = getattr(eq, name)
        if name == "MAX_SYSTEMS":
            continue
        assert obj.__doc__, name
    for cls in (EquiformMotion, PolePlan):
        for name, member in vars(cls).items():
            if name.startswith("_"):
                continue
            doc = getattr(member, "__doc__", None) or getattr(getattr(member, "fget", None),
                                                               "__doc__", None)
            assert doc, f"{cls.__name__}.{name}"
    for f in (EquiformMotion.pole, EquiformMotion.spiral_constant, EquiformMotion.velocity,
              EquiformMotion.inverse, EquiformMotion.relative_to, EquiformMotion.trajectory,
              PolePlan.relative_pole, PolePlan.three_pole_circle, PolePlan.apollonius_circle,
              PolePlan.target_point_from, check_plan):
        assert ">>>" in f.__doc__ and "(" in f.__doc__, f.__name__


# ---------------------------------------------------------------------------
# single motions
def test_hand_example():
    m = EquiformMotion([1, 1j], [0, 1])                 # a = 1 + i t, b = t
    # at t = 0: a = 1, a' = i, b = 0, b' = 1 -> c = i, p = 0 - 1 * 1 / i = i
    assert m.spiral_constant(0) == 1j
    assert abs(m.pole(0) - 1j) < 1e-15
    # at t = 1: a = 1 + i, c = i / (1 + i) = (1 + i)/2; p = 1 - 1 (1 + i)/i = i
    assert abs(m.spiral_constant(1) - (1 + 1j) / 2) < 1e-15
    assert abs(m.pole(1) - 1j) < 1e-15
    assert m.position(1j, 1) == 1j
    assert m.is_polynomial and m.a == (1, 1j) and m.b == (0, 1)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2 ** 32 - 1), deg_a=st.integers(1, 3), deg_b=st.integers(0, 3))
def test_pole_at_rest_and_velocity_field(seed, deg_a, deg_b):
    rng = np.random.default_rng(seed)
    a, b = random_motion(rng, deg_a, deg_b)
    ref = Ref(a, b)
    m = EquiformMotion(a, b)
    t = float(rng.uniform(-1, 1))
    at, dat = pv(a, t), pv(P.polyder(np.array(a)), t)
    assume(abs(at) > 0.1 and abs(dat) > 0.1)
    c, p = m.spiral_constant(t), m.pole(t)
    assert abs(c - dat / at) <= 1e-12 * abs(c)                       # c = a'/a
    L = max(1.0, abs(p))
    # the pole has zero velocity (numerical differentiation of the motion)
    scale = abs(num_velocity(ref, p + L, t))
    assert abs(num_velocity(ref, p, t)) <= 1e-8 * scale
    assert abs(m.velocity(p, t)) <= 1e-12 * scale
    # the velocity field is c (z - p) at random points (2.3)
    z = p + L * (rng.normal(size=5) + 1j * rng.normal(size=5))
    vn = np.array([num_velocity(ref, zz, t) for zz in z])
    vm = m.velocity(z, t)
    assert np.all(np.abs(vm - vn) <= 1e-8 * np.abs(vn).max())
    assert np.all(np.abs(c * (z - p) - vn) <= 1e-8 * np.abs(vn).max())


def test_vectorized_over_t_and_z():
    rng = np.random.default_rng(3)
    a, b = random_motion(rng)
    m = EquiformMotion(a, b)
    ts = np.linspace(-0.5, 0.5, 7)
    ps, cs = m.pole(ts), m.spiral_constant(ts)
    assert ps.shape == cs.shape == (7,)
    for k, t in enumerate(ts):
        assert ps[k] == pytest.approx(m.pole(float(t)), abs=1e-13)
        assert cs[k] == pytest.approx(m.spiral_constant(float(t)), abs=1e-13)
    z = np.array([0.3, 1j, -2 + 0.5j])
    V = m.velocity(z[:, None], ts[None, :])
    assert V.shape == (3, 7)
    assert np.allclose(V, cs[None, :] * (z[:, None] - ps[None, :]), atol=1e-12)
    assert np.abs(m.velocity(ps, ts)).max() < 1e-12
    pos = m.position(z[:, None], ts[None, :])
    assert np.allclose(pos, pv(a, ts)[None, :] * z[:, None] + pv(b, ts)[None, :])


def test_exact_coefficients_accepted():
    m = EquiformMotion([Fraction(1, 2), Fraction(1, 3), 1j], [1, Fraction(-2, 7)])
    assert m.a == (Fraction(1, 2), Fraction(1, 3), 1j)
    m2 = EquiformMotion(np.array([1, 2, 3]), np.array([0.5, 1.5]))
    assert m2.a == (1, 2, 3) and isinstance(m2.a[0], int)
    assert m.spiral_constant(0) == pytest.approx((1 / 3) / 0.5)


# ---------------------------------------------------------------------------
# inverse and relative motions
def test_inverse():
    rng = np.random.default_rng(5)
    a, b = random_motion(rng)
    m, ref = EquiformMotion(a, b), Ref(a, b)
    inv = m.inverse()
    assert not inv.is_polynomial
    for t in (-0.3, 0.1, 0.7):
        zp = 0.4 - 0.9j
        z = ref.pos(zp, t)
        assert abs(inv.position(z, t) - zp) < 1e-12          # z' = (z - b)/a  (2.5)
        assert abs(inv.spiral_constant(t) + m.spiral_constant(t)) < 1e-12  # (2.6)
        # the pole of the inverse is the moving-frame image p' of p
        assert abs(inv.pole(t) - ref.local(m.pole(t), t)) < 1e-10
        # velocity of the inverse by numerical differentiation of (z - b(t))/a(t)
        zf = 1.3 + 0.2j
        vn = d5(lambda s: ref.local(zf, s), t)
        assert abs(inv.velocity(inv.position(zf, t), t) - vn) < 1e-8 * abs(vn)
    assert abs(inv.inverse().position(0.5j, 0.2) - m.position(0.5j, 0.2)) < 1e-13


def test_relative_motion_matches_composition_and_relative_pole():
    rng = np.random.default_rng(6)
    (a1, b1), (a2, b2) = random_motion(rng), random_motion(rng, 1, 3)
    m1, m2 = EquiformMotion(a1, b1), EquiformMotion(a2, b2)
    r1, r2 = Ref(a1, b1), Ref(a2, b2)
    rel = m1.relative_to(m2)
    for t in (-0.4, 0.0, 0.6):
        z1 = -0.7 + 0.3j
        # z2 = (a1 z1 + b1 - b2)/a2, evaluated independently
        assert abs(rel.position(z1, t) - r2.local(r1.pos(z1, t), t)) < 1e-12
        assert abs(rel.spiral_constant(t) - (m1.spiral_constant(t) - m2.spiral_constant(t))) < 1e-12
        # its pole, drawn in the fixed frame, is p12 (3.2), where the velocities agree
        p12 = r2.pos(rel.pole(t), t)
        c1, c2, p1, p2 = m1.spiral_constant(t), m2.spiral_constant(t), m1.pole(t), m2.pole(t)
        assert abs(p12 - ref_relative_pole(c1, p1, c2, p2)) < 1e-10 * max(1, abs(p12))
        v1, v2 = num_velocity(r1, p12, t), num_velocity(r2, p12, t)
        assert abs(v1 - v2) < 1e-8 * abs(num_velocity(r1, p12 + 1, t))
        plan = PolePlan([m1, m2], t)
        assert abs(plan.relative_pole(1, 2) - p12) < 1e-10 * max(1, abs(p12))
    # relative motion of a relative motion (rational in, rational out)
    rr = rel.relative_to(m1.inverse())
    assert abs(rr.spiral_constant(0.3) - (m1.spiral_constant(0.3) - m2.spiral_constant(0.3)
                                          + m1.spiral_constant(0.3))) < 1e-11


def test_plan_is_independent_of_the_reference_frame():
    """Satz 1/2 'with modified labels': take Sigma_1 as the fixed frame.

    New systems: new 0 = old 1, new 1 = old 0 (m1.inverse()), new k = old k
    (m_k.relative_to(m1)).  Every element maps by z -> (z - b1)/a1.
    """
    rng = np.random.default_rng(11)
    refs = [random_motion(rng) for _ in range(4)]
    ms = [EquiformMotion(a, b) for a, b in refs]
    t = 0.25
    old = PolePlan(ms, t)
    new = PolePlan([ms[0].inverse()] + [m.relative_to(ms[0]) for m in ms[1:]], t)
    perm = {0: 1, 1: 0, 2: 2, 3: 3, 4: 4}
    r1 = Ref(*refs[0])
    to_new = lambda z: r1.local(z, t)
    k = abs(1 / pv(refs[0][0], t))                   # the similarity scales lengths by |1/a1|
    tol = 1e-9 * new.scale

    def nkey(key):
        return tuple(sorted(perm[x] for x in key))

    for key, p in old.relative_poles.items():
        assert abs(new.relative_poles[nkey(key)] - to_new(p)) < tol
    for key, q in old.three_pole_circles.items():
        q2 = new.three_pole_circles[nkey(key)]
        assert abs(q2.centre - to_new(q.centre)) < tol * max(1, q.radius)
        assert abs(q2.radius - k * q.radius) < tol * max(1, q.radius)
    for key, s in old.target_points.items():
        assert abs(new.target_points[nkey(key)] - to_new(s)) < tol * max(1, abs(s))
    for key, v in old.four_poles.items():
        assert abs(new.four_poles[nkey(key)] - to_new(v)) < tol * max(1, abs(v))


# ---------------------------------------------------------------------------
# two systems: Q12, R12, s12 (section 3)
def two_systems(seed=21):
    rng = np.random.default_rng(seed)
    (a1, b1), (a2, b2) = random_motion(rng), random_motion(rng)
    return Ref(a1, b1), Ref(a2, b2), EquiformMotion(a1, b1), EquiformMotion(a2, b2)


@pytest.mark.parametrize("seed", [21, 22, 23])
def test_three_pole_circle_parallel_velocities_and_target_point(seed):
    r1, r2, m1, m2 = two_systems(seed)
    t = 0.2
    plan = PolePlan([m1, m2], t)
    Q = plan.three_pole_circles[(0, 1, 2)]
    s = plan.target_points[(0, 1, 2)]
    assert isinstance(Q, Circle)
    # independent: the circumcircle of p1, p2, p12
    p1, p2 = m1.pole(t), m2.pole(t)
    p12 = ref_relative_pole(m1.spiral_constant(t), p1, m2.spiral_constant(t), p2)
    mc, rc = circumcircle(p1, p2, p12)
    assert abs(mc - Q.centre) < 1e-9 * rc and abs(rc - Q.radius) < 1e-9 * rc
    for th in np.linspace(0, 2 * np.pi, 13)[:-1]:
        z = Q.centre + Q.radius * np.exp(1j * th)
        v1, v2 = num_velocity(r1, z, t), num_velocity(r2, z, t)
        # parallel velocities in both systems (3.3)
        assert abs((v1 * np.conj(v2)).imag) <= 1e-7 * abs(v1) * abs(v2)
        # the path tangent passes through the target point s12 (3.7)
        assert dist_to_line(s, z, v1) <= 1e-7 * Q.radius
        assert dist_to_line(s, z, v2) <= 1e-7 * Q.radius
    # off the circle the velocities are not parallel
    z = Q.centre + 1.5 * Q.radius
    v1, v2 = num_velocity(r1, z, t), num_velocity(r2, z, t)
    assert abs((v1 * np.conj(v2)).imag) > 1e-3 * abs(v1) * abs(v2)


@pytest.mark.parametrize("seed", [21, 22, 23])
def test_apollonius_circle_equal_speeds(seed):
    r1, r2, m1, m2 = two_systems(seed)
    t = -0.1
    plan = PolePlan([m1, m2], t)
    R = plan.apollonius_circles[(1, 2)]
    assert isinstance(R, Circle) and list(plan.apollonius_circles) == [(1, 2)]
    for th in np.linspace(0, 2 * np.pi, 9)[:-1]:
        z = R.centre + R.radius * np.exp(1j * th)
        v1, v2 = num_velocity(r1, z, t), num_velocity(r2, z, t)
        assert abs(abs(v1) - abs(v2)) <= 1e-8 * abs(v1)
    # p12 lies on R12, and Q12 is orthogonal to R12
    Q = plan.three_pole_circles[(0, 1, 2)]
    assert R.distance(plan.relative_pole(1, 2)) < 1e-9 * R.radius
    d2 = abs(Q.centre - R.centre) ** 2
    assert abs(d2 - Q.radius ** 2 - R.radius ** 2) < 1e-9 * d2


def test_apollonius_circle_seen_from_a_moving_observer():
    rng = np.random.default_rng(31)
    refs = [Ref(*random_motion(rng)) for _ in range(3)]
    ms = [EquiformMotion(r.a, r.b) for r in refs]
    t = 0.3
    plan = PolePlan(ms, t)
    R = plan.apollonius_circle(2, 3, observer=1)
    obs = refs[0]
    for th in np.linspace(0, 2 * np.pi, 7)[:-1]:
        z = R.centre + R.radius * np.exp(1j * th)
        w2 = num_velocity_seen_from(refs[1], obs, z, t)
        w3 = num_velocity_seen_from(refs[2], obs, z, t)
        assert abs(abs(w2) - abs(w3)) <= 1e-8 * abs(w2)


def test_triple_of_moving_systems_seen_from_each_observer():
    """Satz 1 with no fixed frame involved: Q_123 and s_123 for observers 1, 2, 3."""
    rng = np.random.default_rng(41)
    refs = [Ref(*random_motion(rng)) for _ in range(3)]
    ms = [EquiformMotion(r.a, r.b) for r in refs]
    t = 0.15
    plan = PolePlan(ms, t)
    Q, s = plan.three_pole_circles[(1, 2, 3)], plan.target_points[(1, 2, 3)]
    mc, rc = circumcircle(*(plan.relative_pole(*pr) for pr in ((1, 2), (1, 3), (2, 3))))
    assert abs(mc - Q.centre) < 1e-9 * rc and abs(rc - Q.radius) < 1e-9 * rc
    for o in range(3):
        obs = refs[o]
        others = [refs[k] for k in range(3) if k != o]
        s_local = obs.local(s, t)
        for th in np.linspace(0.1, 2 * np.pi, 8)[:-1]:
            z = Q.centre + Q.radius * np.exp(1j * th)
            w = [num_velocity_seen_from(r, obs, z, t) for r in others]
            assert abs((w[0] * np.conj(w[1])).imag) <= 1e-7 * abs(w[0]) * abs(w[1])
            z_local = obs.local(z, t)
            rl = Q.radius / abs(pv(obs.a, t))
            assert dist_to_line(s_local, z_local, w[0]) <= 1e-7 * rl


def test_line_when_sigmas_agree():
    """sigma1 = sigma2 (mod pi): Q12 is a line; velocities on it are parallel."""
    # a1 = (1 + i)(1 + t) and a2 = 2 - t: c1 = 1/(1+t) real, c2 = -1/(2-t) real
    a1, b1 = [1 + 1j, 1 + 1j], [0, 1j, 1]
    a2, b2 = [2, -1], [1, 0, 2j]
    r1, r2 = Ref(a1, b1), Ref(a2, b2)
    plan = PolePlan([EquiformMotion(a1, b1), EquiformMotion(a2, b2)], 0.5)
    Q = plan.three_pole_circles[(0, 1, 2)]
    assert isinstance(Q, Line)
    for pr in ((0, 1), (0, 2), (1, 2)):
        assert Q.distance(plan.relative_pole(*pr)) < 1e-12
    for s in (-2.0, 0.3, 1.7):
        z = Q.point + s * Q.direction
        v1, v2 = num_velocity(r1, z, 0.5), num_velocity(r2, z, 0.5)
        assert abs((v1 * np.conj(v2)).imag) <= 1e-8 * abs(v1) * abs(v2)
    # c real: the velocities run along the line, the target point is undetermined
    sp = plan.target_points[(0, 1, 2)]
    assert isinstance(sp, SpecialPoint) and sp.kind == "undetermined"
    # rotating both systems' spiral constants by the same angle: target at infinity
    plan2 = PolePlan.from_states([2 * np.exp(0.4j), -0.7 * np.exp(0.4j)], [0, 1 + 1j])
    assert isinstance(plan2.three_pole_circles[(0, 1, 2)], Line)
    sp2 = plan2.target_points[(0, 1, 2)]
    assert sp2.kind == "infinite"
    z = plan2.three_pole_circles[(0, 1, 2)].point + 0.37 * (1 + 1j)
    v = plan2.relative_velocity(z, 1)
    assert abs((v * np.conj(sp2.direction)).imag) < 1e-12 * abs(v)
    assert check_plan(plan2).ok(1e-12)


def test_bisector_when_rhos_agree():
    # |c1| = |c2| = 1 at t = 0: a1 = 1 + i t, a2 = 1 + t
    a1, b1 = [1, 1j], [0, 1, 1j]
    a2, b2 = [1, 1], [2, -1j]
    r1, r2 = Ref(a1, b1), Ref(a2, b2)
    plan = PolePlan([EquiformMotion(a1, b1), EquiformMotion(a2, b2)], 0.0)
    R = plan.apollonius_circles[(1, 2)]
    assert isinstance(R, Line)
    p1, p2 = plan.relative_pole(0, 1), plan.relative_pole(0, 2)
    assert abs(R.distance(p1) - R.distance(p2)) < 1e-12 and R.distance((p1 + p2) / 2) < 1e-12
    for s in (-1.0, 0.5, 3.0):
        z = R.point + s * R.direction
        v1, v2 = num_velocity(r1, z, 0.0), num_velocity(r2, z, 0.0)
        assert abs(abs(v1) - abs(v2)) < 1e-8 * abs(v1)


# ---------------------------------------------------------------------------
# random pole plans, n = 4 .. 8 (Satz 1, Satz 2, section 6)
def well_conditioned(cs, ps):
    """Test-side conditioning: distinct poles, circles far from lines."""
    c = [0j] + list(cs)
    allp = [None] + list(ps)
    n = len(c)
    try:
        rp = {(a, b): ref_relative_pole(c[a], allp[a] if a else 0, c[b], allp[b] if b else 0)
              for a, b in itertools.combinations(range(n), 2)}
    except np.linalg.LinAlgError:
        return None
    pts = list(rp.values())
    size = max(abs(x - y) for x, y in itertools.combinations(pts, 2))
    for i, j, k in itertools.combinations(range(n), 3):
        trio = [rp[(i, j)], rp[(i, k)], rp[(j, k)]]
        if min(abs(x - y) for x, y in itertools.combinations(trio, 2)) < 1e-3 * size:
            return None
        u, v = c[j] - c[i], c[k] - c[i]
        if abs((np.conj(u) * v).imag) < 1e-3 * abs(u) * abs(v):
            return None
    return rp, size


def ref_target_point(plan, key):
    """s as the intersection of two path tangents on the circumcircle (observer key[0])."""
    o, a, _ = key
    m, r = circumcircle(plan.relative_pole(key[0], key[1]), plan.relative_pole(key[0], key[2]),
                        plan.relative_pole(key[1], key[2]))
    zs = m + r * np.exp(1j * np.linspace(0, 2 * np.pi, 7)[:-1])
    ca, co = plan.spiral_constants[a], plan.spiral_constants[o]
    pao = plan.relative_pole(a, o)
    vs = [(ca - co) * (z - pao) for z in zs]
    best = max(itertools.combinations(range(6), 2),
               key=lambda ij: abs((vs[ij[0]] * np.conj(vs[ij[1]])).imag)
               / (abs(vs[ij[0]]) * abs(vs[ij[1]])))
    i, j = best
    return line_intersection(zs[i], vs[i], zs[j], vs[j])


@pytest.mark.parametrize("n", [4, 5, 6, 7, 8])
@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                  HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1), spread=st.sampled_from([0.1, 1.0, 30.0]))
def test_random_pole_plans(n, seed, spread):
    rng = np.random.default_rng(seed)
    cs = list(rng.normal(size=n - 1) + 1j * rng.normal(size=n - 1))
    ps = list(spread * (rng.normal(size=n - 1) + 1j * rng.normal(size=n - 1)))
    cond = well_conditioned(cs, ps)
    assume(cond is not None)
    rp_ref, size = cond
    event(f"n = {n}")
    plan = PolePlan.from_states(cs, ps)
    tol = 1e-9 * size
    # counts
    assert len(plan.relative_poles) == comb(n, 2)
    assert len(plan.three_pole_circles) == comb(n, 3)
    assert len(plan.target_points) == comb(n, 3)
    assert len(plan.four_poles) == comb(n, 4)
    assert len(plan.target_lines) == comb(n, 4)
    assert all(list(k) == sorted(k) for d in (plan.relative_poles, plan.three_pole_circles,
                                              plan.four_poles) for k in d)
    # relative poles against the real linear solve
    for key, p in plan.relative_poles.items():
        assert abs(p - rp_ref[key]) < tol
    # three-pole circles are the circumcircles; target points by tangent intersection
    circ = {}
    for key, Q in plan.three_pole_circles.items():
        i, j, k = key
        m, r = circumcircle(rp_ref[(i, j)], rp_ref[(i, k)], rp_ref[(j, k)])
        circ[key] = (m, r)
        assert isinstance(Q, Circle)
        assert abs(Q.centre - m) < 1e-9 * max(size, r) and abs(Q.radius - r) < 1e-9 * max(size, r)
        s_ref = ref_target_point(plan, key)
        s = plan.target_points[key]
        assert abs(s - s_ref) < 1e-8 * max(size, abs(s_ref))
        assert abs(abs(s - m) - r) < 1e-9 * max(size, r)
    # four-poles on their four (reference) circles; four target points collinear with it
    for key, v in plan.four_poles.items():
        assert is_finite_point(v)
        lv = max(size, abs(v))
        for tr in itertools.combinations(key, 3):
            m, r = circ[tr]
            assert abs(abs(v - m) - r) < 1e-9 * max(lv, r)
        tps = [plan.target_points[tr] for tr in itertools.combinations(key, 3)]
        # collinearity of v, s1..s4 without using the TargetLine: direction v -> farthest s
        far = max(tps, key=lambda s: abs(s - v))
        for s in tps:
            assert dist_to_line(s, v, far - v) < 1e-8 * max(lv, abs(s))
        line = plan.target_lines[key]
        assert isinstance(line, TargetLine) and line.four_pole == v
        assert set(line.target_points) == set(itertools.combinations(key, 3))
        for s in tps:
            assert line.distance(s) < 1e-8 * max(lv, abs(s))
        # the line is the common path tangent at v: the relative velocities there
        for x, y in itertools.combinations(key, 2):
            w = plan.relative_velocity(v, y, x)
            assert abs((w * np.conj(line.direction)).imag) < 1e-8 * max(abs(w), 1e-300) + 1e-15
    # each target point lies on n - 3 target lines
    for tr, s in plan.target_points.items():
        lines = [ln for key, ln in plan.target_lines.items() if tr in ln.target_points]
        assert len(lines) == n - 3
        for ln in lines:
            assert ln.distance(s) < 1e-8 * max(size, abs(s), abs(ln.point))
    report = check_plan(plan)
    assert report.ok(1e-9), str(report)
    assert plan.check().max_violation == report.max_violation


def test_pole_plan_from_motions_n8():
    rng = np.random.default_rng(8)
    ms = [EquiformMotion(*random_motion(rng)) for _ in range(7)]
    plan = PolePlan(ms, 0.1)
    assert plan.n == 8 == eq.MAX_SYSTEMS
    assert (len(plan.relative_poles), len(plan.three_pole_circles), len(plan.four_poles)) \
        == (28, 56, 70)
    assert len(plan.apollonius_circles) == comb(7, 2)
    r = check_plan(plan)
    assert r.ok(1e-9), str(r)
    assert r.skipped == [] and len(r.details) > 500


def test_check_plan_detects_a_wrong_circle():
    plan = PolePlan.from_states([1j, 1, 2j, 1 + 1j], [1j, 0, 1, -1])
    assert check_plan(plan).ok(1e-12)
    key = (0, 1, 2)
    Q = plan.three_pole_circles[key]
    circles = dict(plan.three_pole_circles)
    circles[key] = Circle(Q.centre + 0.01, Q.radius)
    plan.__dict__["three_pole_circles"] = circles       # tamper with the cached property
    r = check_plan(plan)
    assert not r.ok(1e-4) and "Q(0, 1, 2)" in r.worst


def test_all_sigmas_equal_gives_lines_and_point_at_infinity():
    plan = PolePlan.from_states([1j, 2j, 3.5j], [0, 1j, 2 + 1j])
    assert all(isinstance(q, Line) for q in plan.three_pole_circles.values())
    v = plan.four_poles[(0, 1, 2, 3)]
    assert isinstance(v, SpecialPoint) and v.kind == "infinite" and v.direction is None
    assert plan.target_lines[(0, 1, 2, 3)].at_infinity
    assert all(s.kind == "infinite" for s in plan.target_points.values())
    assert check_plan(plan).ok(1e-12)


def test_one_line_circle_in_a_plan():
    plan = PolePlan.from_states([1j, 2j, 1 + 1j, 0.3 - 2j], [0, 1j, 2 + 1j, -1])
    assert isinstance(plan.three_pole_circles[(0, 1, 2)], Line)
    assert plan.target_points[(0, 1, 2)].kind == "infinite"
    assert all(is_finite_point(v) for v in plan.four_poles.values())
    r = check_plan(plan)
    assert r.ok(1e-12), str(r)
    assert any("parallel to target line" in k for k in r.details)


# ---------------------------------------------------------------------------
# trajectories
def test_trajectory_polynomial_motion():
    a, b = [1, 2j, Fraction(1, 2)], [Fraction(1, 3), 1, 0, -1j]
    m = EquiformMotion(a, b)
    curve = m.trajectory(Fraction(1, 2), (-1, 2))
    assert curve.domain == (-1.0, 2.0)
    assert not curve.is_rational and curve.degree == 3
    ref = Ref(a, b)
    ts = np.linspace(-1, 2, 11)
    pts = curve.evaluate(ts)
    z = ref.pos(0.5, ts)
    assert np.allclose(pts[:, 0], z.real, atol=1e-12) and np.allclose(pts[:, 1], z.imag, atol=1e-12)
    assert np.all(pts[:, 2] == 0)
    x0, x1, x2, x3 = m.trajectory_polynomials(Fraction(1, 2))
    assert x0 == (1,) and x3 == (0,)
    assert x1[0] == Fraction(1, 2) + Fraction(1, 3)     # exact


def test_trajectory_rational_motion():
    rng = np.random.default_rng(9)
    a, b = random_motion(rng)
    a = [1 + 0j] + a[1:] if abs(a[0]) < 0.5 else a
    m = EquiformMotion(a, b)
    inv = m.inverse()
    ref = Ref(a, b)
    ts = np.linspace(-0.2, 0.2, 9)
    assert np.all(np.abs(pv(a, ts)) > 0.05)
    zf = 0.3 + 0.1j
    curve = inv.trajectory(zf, (-0.2, 0.2))     # the path of the fixed point seen from Sigma'
    pts = curve.evaluate(ts)
    zz = ref.local(zf, ts)
    assert np.allclose(pts[:, 0] + 1j * pts[:, 1], zz, atol=1e-10)


def test_trajectory_through_infinity_is_rejected():
    inv = EquiformMotion([-1, 1], [0, 1]).inverse()    # a = t - 1: denominator zero at t = 1
    with pytest.raises(ValueError, match="root"):
        inv.trajectory(1, (0, 2))


# ---------------------------------------------------------------------------
# bad input
@pytest.mark.parametrize("a", [[2], [3j, 0, 0], [Fraction(1, 2)]])
def test_constant_a_rejected(a):
    with pytest.raises(ValueError, match=r"constant.*(pure translation).*degree >= 1"):
        EquiformMotion(a, [0, 1])


def test_zero_a_or_denominator_rejected():
    with pytest.raises(ValueError, match="identically zero.*a=\\[1, 1j\\]"):
        EquiformMotion([0, 0], [1])
    with pytest.raises(ValueError, match="denominator.*identically zero"):
        EquiformMotion([1, 1], [1], denominator=[0])


@pytest.mark.parametrize("bad, msg", [
    ([1, float("nan")], r"a\[1\]: got nan; .*finite"),
    ([1, complex(1, float("inf"))], r"a\[1\].*finite"),
    ([[1, 2], [3, 4]], r"coefficient 0 is the sequence \[1, 2\].*wrong shape"),
    (np.ones((2, 2)), r"shape \(2, 2\).*flat list"),
    (5, r"got 5.*wrap a constant in a list, e.g. \[5\]"),
    ([], r"empty.*at least one"),
    ("1+t", r"string '1\+t'.*list of coefficients"),
    ([1, "x"], r"a\[1\]: got 'x'.*int, Fraction, float or complex"),
    ([1, True], r"boolean"),
])
def test_bad_coefficients(bad, msg):
    with pytest.raises(ValueError, match=msg):
        EquiformMotion(bad, [0])


def test_bad_times():
    m = EquiformMotion([1, 1j], [0, 1])
    with pytest.raises(ValueError, match="non-finite time nan"):
        m.pole(float("nan"))
    with pytest.raises(ValueError, match="non-finite time"):
        m.velocity(0, [0, float("inf")])
    with pytest.raises(ValueError, match="complex times"):
        m.spiral_constant(1j)
    with pytest.raises(ValueError, match="non-finite point"):
        m.velocity(float("nan"), 0)
    with pytest.raises(ValueError, match="one real number"):
        PolePlan([m], [0, 1])
    with pytest.raises(ValueError, match="non-finite time"):
        PolePlan([m], float("nan"))


def test_instantaneous_translation_and_collapse():
    m = EquiformMotion([1, 0, 1], [0, 1])              # a = 1 + t^2: a'(0) = 0
    with pytest.raises(ValueError, match=r"a'\(t\) = 0.*t = 0\.0.*choose another t"):
        m.pole(0)
    with pytest.raises(ValueError, match=r"a'\(t\) = 0.*t = 0\.0"):
        m.pole([1.0, 0.0])
    assert m.spiral_constant(0) == 0
    with pytest.raises(ValueError, match=r"system 1 .*a'\(t\) = 0"):
        PolePlan([m], 0)
    m2 = EquiformMotion([-1, 1], [0])                  # a(1) = 0
    with pytest.raises(ValueError, match=r"a\(t\) vanishes at t = 1\.0"):
        m2.spiral_constant(1)


def test_equal_systems_rejected():
    m = EquiformMotion([1, 1j], [0, 1])
    with pytest.raises(ValueError, match="systems 1 and 2 .*same system.*remove one"):
        PolePlan([m, EquiformMotion([1, 1j], [0, 1])], 0.3)
    with pytest.raises(ValueError, match="proportional"):
        m.relative_to(EquiformMotion([2, 2j], [5]))


def test_equal_spiral_constants_rejected():
    m1 = EquiformMotion([1, 1j], [0, 1])
    m2 = EquiformMotion([1, 1j], [3, 0, 1j])             # same a: c1 = c2, different poles
    with pytest.raises(ValueError, match="systems 1 and 2 have equal spiral constants.*"
                                         "relative pole is at infinity.*change a"):
        PolePlan([m1, m2], 0.3)


def test_coincident_poles_rejected():
    # dilation and rotation about the same point 1 + i: p1 = p2 = p12
    with pytest.raises(ValueError, match=r"relative poles p\(0, 1\) = .* and p\(0, 2\) = .* "
                                         r"coincide.*move a pole"):
        PolePlan.from_states([1, 1j], [1 + 1j, 1 + 1j])
    q = 1 + 1j
    m1 = EquiformMotion([1, 1], [0, -q])           # z = (1 + t)(z' - q) + q: dilation about q
    m2 = EquiformMotion([1, 1j], [0, -1j * q])     # z = (1 + i t)(z' - q) + q: rotation about q
    assert abs(m1.pole(0) - q) < 1e-15 and abs(m2.pole(0) - q) < 1e-15
    with pytest.raises(ValueError, match="coincide"):
        PolePlan([m1, m2], 0)


def test_special_points_are_not_measured():
    sp = PolePlan.from_states([1j, 2j], [0, 1]).target_points[(0, 1, 2)]
    assert not is_finite_point(sp) and is_finite_point(0.5)
    with pytest.raises(ValueError, match="not a finite point.*is_finite_point"):
        Circle(0, 1).distance(sp)
    with pytest.raises(ValueError, match="line at infinity"):
        PolePlan.from_states([1j, 2j, 3j], [0, 1, 1j]).target_lines[(0, 1, 2, 3)].distance(0)


def test_tiny_but_nonzero_coefficients_are_kept():
    m = EquiformMotion([1e-20, 1e-20], [0, 1e-20])
    assert m.spiral_constant(0) == pytest.approx(1.0)
    assert abs(m.pole(0) + 1e-20) < 1e-33          # p = b - b' a / a' = -1e-20


def test_bad_plan_input():
    with pytest.raises(ValueError, match=r"motions\[1\] is 3.*EquiformMotion\(a, b\)"):
        PolePlan([EquiformMotion([1, 1j], [0]), 3], 0)
    with pytest.raises(ValueError, match="at least one moving system"):
        PolePlan([], 0)
    with pytest.raises(ValueError, match="equal length"):
        PolePlan.from_states([1j, 1], [0])
    with pytest.raises(ValueError, match="c = 0"):
        PolePlan.from_states([0, 1], [0, 1])
    plan = PolePlan.from_states([1j, 1], [1j, 0])
    with pytest.raises(ValueError, match="out of range 0..2"):
        plan.relative_pole(0, 3)
    with pytest.raises(ValueError, match="distinct"):
        plan.apollonius_circle(1, 2, observer=2)


# ---------------------------------------------------------------------------
# seed 002 extras: q_ab, the substitute spiral motion (2.4) and its spirals
def _random_states(rng, n):
    cs = rng.normal(size=n) + 1j * rng.normal(size=n)
    ps = 3 * (rng.normal(size=n) + 1j * rng.normal(size=n))
    return list(cs), list(ps)


@pytest.mark.parametrize("seed", range(6))
def test_q_points_have_opposite_velocities(seed):
    """At q_ab the two velocities (3.1) are opposite (1e-12); q lies on Q_0ab and on R_ab,
    the second intersection besides p_ab (§3).  Also for observers other than the fixed
    frame (relative velocities, 4.2)."""
    rng = np.random.default_rng(seed)
    plan = PolePlan.from_states(*_random_states(rng, 3))
    for (a, b), q in plan.q_points.items():
        va, vb = plan.relative_velocity(q, a), plan.relative_velocity(q, b)
        assert abs(va + vb) <= 1e-12 * max(abs(va), abs(vb))
        assert abs(va) > 1e-6                                   # not the pole itself
        assert plan.three_pole_circles[(0, a, b)].distance(q) < 1e-12 * plan.scale
        assert plan.apollonius_circle(a, b).distance(q) < 1e-12 * plan.scale
        assert abs(q - plan.relative_pole(a, b)) > 1e-6 * plan.scale
    for o, a, b in [(1, 2, 3), (2, 1, 3), (3, 1, 2)]:
        q = plan.q_point(a, b, observer=o)
        va, vb = plan.relative_velocity(q, a, o), plan.relative_velocity(q, b, o)
        assert abs(va + vb) <= 1e-12 * max(abs(va), abs(vb))


def test_q_point_at_infinity_when_constants_cancel():
    plan = PolePlan.from_states([1 + 1j, -1 - 1j], [0, 1])
    q = plan.q_points[(1, 2)]
    assert not is_finite_point(q) and q.kind == "infinite"


@pytest.mark.parametrize("seed", range(4))
def test_substitute_spiral_motion_and_its_spirals(seed):
    """(2.4): the spiral motion has the instant's velocity field everywhere; each spiral L
    passes through the point, touches its path K there (velocity by differences of the
    motion itself), is logarithmic about the pole (|z - p| = |z0 - p| e^{rho cos sigma s},
    tangent under the constant angle sigma to the polar ray) and agrees with K to second
    order in s."""
    rng = np.random.default_rng(100 + seed)
    a = [complex(*rng.normal(size=2)) for _ in range(3)]
    b = [complex(*rng.normal(size=2)) for _ in range(3)]
    m = EquiformMotion(a, b)
    t0 = 0.3
    S = m.substitute_spiral_motion(t0)
    c, p = m.spiral_constant(t0), m.pole(t0)
    assert S.c == c and S.p == p
    for zp in (0.7 - 0.2j, 1.5j, -2.0):
        z0 = m.position(zp, t0)
        h = 1e-4
        v_path = (m.position(zp, t0 + h) - m.position(zp, t0 - h)) / (2 * h)   # O(h^2)
        assert abs(S.velocity(z0) - v_path) < 1e-6 * abs(v_path)
        L = m.osculating_spiral(zp, t0, (-h, h), 3)
        assert abs(L[1] - z0) < 1e-12 * max(1, abs(z0))
        assert abs((L[2] - L[0]) / (2 * h) - v_path) < 1e-6 * abs(v_path)
        s = np.linspace(-0.5, 0.5, 11)
        Z = S.position(z0, s)
        r = np.abs(Z - p)
        assert np.abs(r - abs(z0 - p) * np.exp(abs(c) * math.cos(cmath.phase(c)) * s)).max() \
            < 1e-12 * abs(z0 - p) * 2
        dh = 1e-5                                        # tangent by differences of L
        tang = (S.position(z0, s + dh) - S.position(z0, s - dh)) / (2 * dh)
        angle = np.angle(tang / (Z - p))
        assert np.abs(angle - cmath.phase(c)).max() < 1e-8
        # second-order contact with the path: error(s)/s^2 stays bounded as s -> 0
        errs = [abs(S.position(z0, ds) - m.position(zp, t0 + ds)) for ds in (1e-2, 5e-3)]
        assert 3.0 < errs[0] / errs[1] < 5.0                              # ~ 4: O(s^2)
    plan = PolePlan([m], t0)
    assert plan.substitute_spiral_motion(1).p == p
    with pytest.raises(ValueError, match="fixed frame"):
        plan.substitute_spiral_motion(0)
    with pytest.raises(ValueError, match="c = 0"):
        SpiralMotion(0, 1)


def test_line_directions_are_canonical():
    """Issue 12: a line's direction has its first nonzero component positive, whatever sign
    the arithmetic produced (the Apollonius bisector printed (-1+0j) on one platform)."""
    for d in (1, -1, 1j, -1j, 2 - 3j, -2 + 3j, -1e-17 + 1j, 1e-17 - 1j, -0.0 - 1j):
        u = Line(0, d).direction
        assert abs(abs(u) - 1) < 1e-15
        assert u.real > 0 or (u.real == 0 and u.imag > 0)
        assert abs((u * np.conj(d)).imag) <= 1e-12 * abs(d)             # same line
        assert Line(0, d) == Line(0, -d)
    R = PolePlan.from_states([1j, 1], [1j, 0]).apollonius_circles[(1, 2)]
    assert R.direction == 1 and repr(R.direction) == "(1+0j)"
