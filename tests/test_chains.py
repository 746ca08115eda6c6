"""Envelopes of kinematic chains and their evolutoids (seed 001, MATH.md §4).

Every check goes through a second route written here from the definitions:
the envelope as the limit of intersections of neighbouring lines T(phi), the
support function of a chain written from its links, the evolutoid operator
``cos(beta) + sin(beta) d/dphi`` expanded by hand, closed-form curves
(astroid, epi-/hypocycloids, the common cycloid) and the paper's formulas.
"""
import cmath
import doctest
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import RationalMotion.chains as chains
from helpers import line_T, richardson_envelope
from RationalMotion.chains import (Chain, PlanarCurve, characteristic_root,
                                   characteristic_roots, evolutoid, iterated_evolutoid,
                                   point_evolutoids, similar_evolutoids, similarity,
                                   solve_system8, solve_system9, special_c_values)


# ---------------------------------------------------------------------------
# independent routes (line_T and richardson_envelope: tests/helpers.py)
def numeric_envelope(links, offset, phi, h=1e-3):
    """lim T(phi - h) ^ T(phi + h), Richardson-extrapolated (error O(h^4)), as (x, y)."""
    z = richardson_envelope(links, offset, phi, h)
    return np.stack([z.real, z.imag], axis=-1)


def support_ref(links, offset, phi, k=0):
    """k-th derivative of h = offset + sum r sin((w-1) phi + d); phi may be complex."""
    out = offset * (k == 0) + 0 * np.asarray(phi, complex)
    for r, w, d in links:
        nu = float(w) - 1
        out = out + float(r) * nu ** k * np.sin(nu * np.asarray(phi, complex) + d + k * math.pi / 2)
    return out


def evolutoid_support_ref(links, offset, betas, psi):
    """Support of K_{betas}: prod_j (cos b_j + sin b_j D) h, shifted by sum b_j."""
    poly = np.array([1.0 + 0j])                       # coefficients in D, lowest first
    for b in betas:
        poly = np.convolve(poly, [cmath.cos(b), cmath.sin(b)])
    B = sum(betas)
    return sum(e * support_ref(links, offset, psi - B, k) for k, e in enumerate(poly))


def translation_residual(values, psi):
    """Max |values - (a cos psi + b sin psi)| after the least-squares fit of a, b."""
    M = np.stack([np.cos(psi), np.sin(psi)], axis=-1).astype(complex)
    coef, *_ = np.linalg.lstsq(M, values, rcond=None)
    return np.abs(values - M @ coef).max()


def random_links(rng, n, max_den=3):
    out = []
    for _ in range(n):
        num = int(rng.integers(-6, 7))
        out.append((float(rng.uniform(0.3, 1.5)), Fraction(num, int(rng.integers(1, max_den + 1))),
                    float(rng.uniform(0, 2 * math.pi))))
    return out


@pytest.fixture(scope="module")
def astroid():
    return Chain([(1, -1, 0)])             # Cardan motion, q = 1/2


# ---------------------------------------------------------------------------
# the envelope
@pytest.mark.parametrize("seed, n", [(0, 1), (1, 3), (2, 4), (3, 5)])
def test_envelope_is_the_limit_of_neighbouring_lines(seed, n):
    rng = np.random.default_rng(seed)
    links, offset = random_links(rng, n), float(rng.uniform(-1, 1))
    phi = np.linspace(-7, 7, 301)
    got = Chain(links, offset).envelope(phi)
    assert got.shape == (301, 2)
    assert np.abs(got - numeric_envelope(links, offset, phi)).max() < 1e-9


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.floats(0.1, 2.0), st.sampled_from([-3, -2, -1, 0, 2, 3, 4,
                                                                   0.5, -0.5, 1.5, 2.5]),
                          st.floats(-3.2, 3.2)), min_size=1, max_size=5),
       st.floats(-1.0, 1.0), st.floats(-10, 10))
def test_envelope_property(links, offset, phi):
    c = Chain(links, offset)
    assert np.abs(c.envelope(phi) - numeric_envelope(links, offset, np.array(phi))).max() < 1e-8
    # the point lies on T(phi) and the support function is its distance along n
    p, d = line_T(links, offset, phi)
    x = c.envelope(phi)
    z = x[0] + 1j * x[1]
    assert abs(((z - p) * d.conjugate()).imag) < 1e-9
    assert abs(c.support(phi) - support_ref(links, offset, phi).real) < 1e-12
    assert abs(c.radius_of_curvature(phi) - (support_ref(links, offset, phi)
                                              + support_ref(links, offset, phi, 2)).real) < 1e-9


def test_scalar_and_shapes(astroid):
    assert astroid.envelope(0.3).shape == (2,)
    assert astroid.envelope([0.1, 0.2]).shape == (2, 2)
    assert np.ndim(astroid.support(0.3)) == 0
    assert astroid.support(np.zeros(4)).shape == (4,)


def test_astroid_implicit_equation(astroid):
    """K0 of the Cardan motion is |x|^(2/3) + |y|^(2/3) = 2^(2/3)."""
    p = astroid.envelope(np.linspace(0, 2 * math.pi, 400))
    lhs = np.abs(p[:, 0]) ** (2 / 3) + np.abs(p[:, 1]) ** (2 / 3)
    assert np.abs(lhs - 2 ** (2 / 3)).max() < 1e-12


def test_rate_one_is_an_offset():
    """rate 1: a bar turning with T adds length*sin(phase) to h, like the offset."""
    phi = np.linspace(0, 6, 50)
    a = Chain([(1, -1, 0), (0.7, 1, 0.4)])
    b = Chain([(1, -1, 0)], offset=0.7 * math.sin(0.4))
    assert np.abs(a.envelope(phi) - b.envelope(phi)).max() < 1e-14


# ---------------------------------------------------------------------------
# the exact rational curve
@pytest.mark.parametrize("links, offset, degree", [
    ([(1, -1, 0)], 0, 6),                                   # astroid: a sextic
    ([(1, Fraction(4, 3), 0)], 0, 4),                       # cardioid: a quartic
    ([(1, 0.5, 0)], 0, 6),                                  # nephroid, float rate 1/2
    ([(Fraction(3, 2), Fraction(1, 2), 0), (1, 3, 0)], Fraction(1, 3), 12),
    ([(0.8, Fraction(-2, 3), 0.4), (0.5, Fraction(5, 2), 2.0)], 0.25, 2 * 6 * (1 + 5 / 3)),
])
def test_envelope_curve_is_the_envelope(links, offset, degree):
    c = Chain(links, offset)
    cv = c.envelope_curve()
    assert cv.degree == c.degree == degree
    phi = np.linspace(-30, 30, 241)
    u = c.curve_parameter(phi)
    pts = cv.evaluate(u)
    assert np.abs(pts[:, 2]).max() == 0
    assert np.abs(pts[:, :2] - numeric_envelope(links, float(offset), phi)).max() < 1e-9
    a, b = cv.domain
    assert np.abs(cv.evaluate(a) - cv.evaluate(b)).max() < 1e-12     # closed
    # one period in phi covers the NURBS domain once
    P = c.period
    assert np.abs(c.envelope(phi + P) - c.envelope(phi)).max() < 1e-12
    assert np.allclose(c.phi_from_parameter(u), np.mod(phi + P / 2, P) - P / 2)


def test_envelope_curve_coefficients_exact():
    c = Chain([(Fraction(3, 2), Fraction(1, 2), 0), (1, 3, 0)], offset=Fraction(1, 3))
    polys, om = c.rational_parametrization()
    assert om == Fraction(1, 2)
    assert all(isinstance(v, (int, Fraction)) for p in polys for v in p)
    # x0 = (1 + t^2)^M and (x1 + i x2)/x0 = z at t = tan(Omega phi/2), in exact arithmetic
    phi = 0.7
    t = Fraction(math.tan(float(om) * phi / 2))
    val = [sum(Fraction(v) * t ** j for j, v in enumerate(p)) for p in polys]
    z = complex(float(val[1] / val[0]), float(val[2] / val[0]))
    ref = numeric_envelope(c.links, float(c.offset), np.array(phi))
    assert abs(z - complex(*ref)) < 1e-12
    assert c.envelope_curve().exact_homogeneous is not None


def test_envelope_curve_arc():
    links = [(0.8, Fraction(-2, 3), 0.4), (0.5, Fraction(5, 2), 2.0)]
    c = Chain(links, 0.25)
    for rng in [(0.3, 2.0), (8.0, 16.0)]:
        cv = c.envelope_curve(rng)
        phi = np.linspace(*rng, 40)
        got = cv.evaluate(c.curve_parameter(phi, rng))[:, :2]
        assert np.abs(got - numeric_envelope(links, 0.25, phi)).max() < 1e-9
        start = numeric_envelope(links, 0.25, np.array(rng[0]))
        assert np.abs(cv.evaluate(cv.domain[0])[:2] - start).max() < 1e-9


def test_float_rates_that_are_small_rationals():
    assert Chain([(1, 1 / 3, 0)]).rates_exact == (Fraction(1, 3),)
    assert Chain([(1, 0.75, 0)]).rates_exact == (Fraction(3, 4),)
    assert Chain([(1, math.sqrt(2), 0)]).rates_exact is None


# ---------------------------------------------------------------------------
# evolutoids
@pytest.mark.parametrize("beta", [math.pi / 2, 0.4, -1.1, 2.5])
def test_exact_evolutoid_against_the_geometric_definition(beta):
    """Chain.evolutoid vs the envelope of the lines through x(phi) under beta (numerical)."""
    rng = np.random.default_rng(7)
    links = random_links(rng, 3)
    c = Chain(links, 0.2)
    geo = evolutoid(PlanarCurve(c.envelope, (0.0, c.period)), beta)
    phi = np.linspace(0.05, c.period - 0.05, 400)
    ok = np.abs(c.radius_of_curvature(phi)) > 0.05 * np.abs(c.radius_of_curvature(phi)).max()
    exact = c.evolutoid(beta)
    assert np.abs(geo(phi[ok]) - exact.envelope(phi[ok] + beta)).max() < 1e-7
    # and its support function is cos(beta) h(psi - beta) + sin(beta) h'(psi - beta)
    psi = np.linspace(-4, 4, 50)
    assert np.abs(exact.support(psi) - evolutoid_support_ref(links, 0.2, [beta], psi)).max() < 1e-12


def test_astroid_evolute(astroid):
    """The evolute of an astroid is an astroid twice as large, turned by 45 degrees."""
    ev = evolutoid(astroid, math.pi / 2)
    p = ev.envelope(np.linspace(0, 2 * math.pi, 400))
    z = (p[:, 0] + 1j * p[:, 1]) * cmath.exp(-1j * math.pi / 4)
    lhs = np.abs(z.real) ** (2 / 3) + np.abs(z.imag) ** (2 / 3)
    assert np.abs(lhs - 4 ** (2 / 3)).max() < 1e-11
    r = similarity(astroid, ev)
    assert r.ok and abs(r.scale - 2) < 1e-12
    assert abs((math.degrees(r.angle) - 45 + 45) % 90 - 45) < 1e-9
    # the numerical route on the exact NURBS curve gives the same points
    cv = astroid.envelope_curve()
    u = np.linspace(-0.97, 2.97, 300)
    phi = astroid.phi_from_parameter(u)
    away = np.abs(np.mod(phi, math.pi / 2) - math.pi / 4) < math.pi / 4 - 0.05   # no cusps
    num = evolutoid(cv, math.pi / 2)(u[away])
    assert np.abs(num - ev.envelope(phi[away] + math.pi / 2)).max() < 1e-8
    r = similarity(cv, evolutoid(cv, math.pi / 2, ))
    assert abs(r.scale - 2) < 1e-6


@pytest.mark.parametrize("R, r, sign", [(3.0, 1.0, 1), (2.0, 1.0, 1), (5.0, 1.0, -1),
                                         (4.0, 1.0, -1), (7.0, 2.0, -1)])
def test_cycloid_evolutes_classical_factors(R, r, sign):
    """Evolute of an epicycloid: factor R/(R+2r); of a hypocycloid: R/(R-2r)."""
    rr = sign * r                         # rolling outside (+) or inside (-)
    k = (R + rr) / rr
    period = 2 * math.pi * (abs(rr) / math.gcd(int(R), int(abs(rr))))
    traj = PlanarCurve(lambda t: (R + rr) * np.exp(1j * t) - rr * np.exp(1j * k * t), (0, period))
    factor = R / abs(R + 2 * rr)
    res = similarity(traj, evolutoid(traj, math.pi / 2))
    assert res.ok and abs(res.scale - factor) < 1e-7
    # the same curve as a Gelenkhuellbahn: one link of rate 2(R+r)/(R+2r)
    rate = Fraction(2 * (R + rr)).limit_denominator() / Fraction(R + 2 * rr).limit_denominator()
    c = Chain([(1, rate, 0)])
    assert similarity(c, traj).ok
    assert abs(similarity(c, c.evolutoid(math.pi / 2)).scale - factor) < 1e-12


def test_common_cycloid_evolute_is_congruent():
    """x = t - sin t, y = 1 - cos t: evolute (t + sin t, cos t - 1), the cycloid moved (pi, -2)."""
    cyc = PlanarCurve(lambda t: np.stack([t - np.sin(t), 1 - np.cos(t)], -1),
                      (0.3, 2 * math.pi - 0.3))
    assert not cyc.closed
    t = np.linspace(0.3, 2 * math.pi - 0.3, 60)
    ref = np.stack([t + np.sin(t), np.cos(t) - 1], -1)
    assert np.abs(evolutoid(cyc, math.pi / 2)(t) - ref).max() < 1e-7


def test_evolutoids_commute_and_compose():
    rng = np.random.default_rng(11)
    links = random_links(rng, 4)
    c = Chain(links, -0.3)
    psi = np.linspace(-3, 3, 40)
    a = c.evolutoid(0.3).evolutoid(1.2)
    b = c.evolutoid(1.2).evolutoid(0.3)
    assert np.abs(a.support(psi) - b.support(psi)).max() < 1e-12
    betas = [0.2 + 0.5j, 0.2 - 0.5j, 0.9]
    K = iterated_evolutoid(c, betas)
    assert K.is_real
    assert np.abs(K.support(psi) - evolutoid_support_ref(links, -0.3, betas, psi)).max() < 1e-11
    one = c.evolutoid(0.2 + 0.5j)
    assert not one.is_real
    ref = evolutoid_support_ref(links, -0.3, [0.2 + 0.5j], psi)
    assert np.abs(one.support(psi) - ref).max() < 1e-12


# ---------------------------------------------------------------------------
# the paper's theory
@pytest.mark.parametrize("q", [0.5, 0.3, 0.25, Fraction(2, 3), -0.5, -1, 1.5, 3.0])
def test_cycloid_roots_and_point_evolutoids(q):
    """Paper §2: roots +-i|1/(q-1)|, K_{b1,b2} a point for b = +-(i/2) log(q/(2-q))."""
    c = Chain.from_rolling_circles([(1.3, q, 0.4)])
    nu = 1 / abs(float(q) - 1)
    assert characteristic_root(0, 0, ratio=q) == pytest.approx(1j * nu, rel=1e-14)
    (z, m), = c.characteristic_roots()
    assert m == 1 and abs(z - 1j * nu) < 1e-12
    # the paper's angles (not the solver's) make the evolutoid a point:
    b = 0.5j * cmath.log(complex(float(q) / (2 - float(q))))
    psi = np.linspace(-3, 3, 61)
    h2 = evolutoid_support_ref(c.links, 0.0, [b, -b], psi)
    assert translation_residual(h2, psi) < 1e-12
    K = iterated_evolutoid(c, [b, -b])
    assert K.is_real and np.ptp(K.envelope(psi), axis=0).max() < 1e-12
    # and the solver's c = 0 scheme returns them (mod pi)
    got = sorted(np.exp(2j * point_evolutoids(c).betas), key=lambda v: (v.real, v.imag))
    want = sorted(np.exp(2j * np.array([b, -b])), key=lambda v: (v.real, v.imag))
    assert np.allclose(got, want, atol=1e-12)
    assert point_evolutoids(c).S == 0


def test_astroid_point_angles(astroid):
    b = point_evolutoids(astroid).betas
    assert np.allclose(sorted(b.imag), [-0.5 * math.log(3), 0.5 * math.log(3)], atol=1e-14)
    assert np.allclose(b.real, 0, atol=1e-14)


@pytest.mark.parametrize("seed, n", [(21, 3), (22, 4), (23, 5)])
@pytest.mark.parametrize("c_param", [1.0, 0.6])
def test_random_chain_similar_evolutoids(seed, n, c_param):
    """Every returned angle set gives K_{beta_1..beta_n} = S e^{i a} K0 + translation.

    The angles are complex in conjugate pairs; each K is checked in the
    complexified sense (support functions, complex shift) and, being real,
    on its points with similarity().
    """
    rng = np.random.default_rng(seed)
    links, offset = random_links(rng, n), float(rng.uniform(-0.5, 0.5))
    c = Chain(links, offset)
    res = similar_evolutoids(c, c_param)
    n0 = sum(2 if abs(z) > 0 else 1 for z, _ in c.characteristic_roots(c_param))
    assert res.n == len(res.betas) == n0 - 1
    S, a = res.S.real, res.angle.real
    assert abs(res.S.imag) < 1e-9 and abs(res.angle.imag) < 1e-9
    psi = np.linspace(-5, 5, 201)
    hK = evolutoid_support_ref(links, offset, list(res.betas), psi)
    scale = np.abs(support_ref(links, offset, psi)).max()
    diff = hK - S * support_ref(links, offset, psi - a)
    assert translation_residual(diff, psi) < 1e-8 * scale * max(1, abs(S))
    K = res.evolutoid(c)
    assert K.is_real
    sim = similarity(c, K)
    assert sim.ok and abs(sim.scale - abs(S)) < 1e-8 * abs(S)


def test_one_link_real_angle_by_the_numerical_route():
    """n = 1: beta is real (cot beta = nu cot(c nu)); check with the geometric evolutoid."""
    c = Chain([(1, Fraction(-1, 2), 0.3)])
    res = similar_evolutoids(c, 0.8)
    beta = float(res.betas[0].real)
    assert abs(res.betas[0].imag) == 0
    nu = -1.5
    assert abs(1 / math.tan(beta) - nu / math.tan(0.8 * nu)) < 1e-12
    geo = evolutoid(PlanarCurve(c.envelope, (0.0, c.period)), beta)
    r = similarity(c, geo)
    assert r.ok and abs(r.scale - abs(res.S.real)) < 1e-7


def test_system9_at_the_zeros_of_one_over_Cbar():
    c = Chain([(1, -1, 0), (0.5, 4, 0.3)], offset=0.2)
    cs = special_c_values(c, c_max=4)
    assert len(cs) >= 1
    for cc in cs:
        x = solve_system8(c.characteristic_roots(cc))
        assert abs(x[0]) < 1e-8 * np.abs(x).max()
        with pytest.raises(ValueError, match="reduced=True"):
            similar_evolutoids(c, cc)
        res = similar_evolutoids(c, cc, reduced=True)
        assert res.n == 3                            # n0 = 5 roots: n0 - 2
        psi = np.linspace(-4, 4, 101)
        diff = evolutoid_support_ref(c.links, 0.2, list(res.betas), psi) \
            - res.S.real * support_ref(c.links, 0.2, psi - res.angle.real)
        assert translation_residual(diff, psi) < 1e-9
    with pytest.raises(ValueError, match="special_c_values"):
        solve_system9(c.characteristic_roots(1.0))


def test_c_zero_scheme_with_free_sigma_n():
    c = Chain([(1, -1, 0), (0.5, 4, 0.3)], offset=0.2)
    for sn in [3.0, -1.0]:
        res = similar_evolutoids(c, 0, sigma_n=sn)
        assert res.n == 5
        psi = np.linspace(-4, 4, 101)
        diff = evolutoid_support_ref(c.links, 0.2, list(res.betas), psi) \
            - res.S.real * support_ref(c.links, 0.2, psi - res.angle.real)
        assert translation_residual(diff, psi) < 1e-9


def test_characteristic_function_vanishes_with_multiplicity():
    """System (8) solved for polode data with h_max = 1: g and g' vanish at every root."""
    data = [(0.7, -1.3, 1), (math.inf, 0.4, 0), (0, 0, 0, 0.5), (1.5, math.inf, 1)]
    for c in [1.0, -0.7]:
        roots = characteristic_roots(data, c)
        x = solve_system8(roots)
        n = len(x) - 1
        coeffs = x[1:] / x[0]                      # tau_1..tau_n
        Cbar = 1 / x[0]

        def g(z, d=0):
            poly = np.polynomial.Polynomial(np.concatenate([coeffs[::-1], [1.0]]))
            return Cbar * cmath.exp(z) + poly.deriv(d)(z)
        for z, m in roots:
            for zz in {z, z.conjugate()}:
                for d in range(m):
                    assert abs(g(zz, d)) < 1e-9 * max(1, abs(Cbar) * abs(cmath.exp(zz)))
        assert n == sum(m * (2 if abs(z.imag) > 0 else 1) for z, m in roots) - 1


@pytest.mark.parametrize("lam, lp, c", [(0.7, -1.3, 1.0), (-2.0, 0.5, 2.5), (0.3, 0.9, -1.0)])
def test_root_solves_eq_2(lam, lp, c):
    """(4) inverts (2): lambda = a/(c -+ b), lambda' = -+a/b for zeta = a + ib."""
    z = characteristic_root(lam, lp, c)
    a, b = z.real, z.imag
    assert b > 0
    pairs = [(a / (c + b), a / b), (a / (c - b), -a / b)]
    assert any(abs(x - lam) < 1e-12 and abs(y - lp) < 1e-12 for x, y in pairs)


def test_characteristic_root_table_limits():
    """Each row of the table is the limit of the general formula (4)."""
    c = 1.7
    big, tiny = 1e9, 1e-9
    lim = characteristic_root
    assert lim(math.inf, 0.8, c) == pytest.approx(lim(big, 0.8, c), abs=1e-8)       # line
    assert lim(0, 0, c, ratio=0.4) == pytest.approx(lim(tiny, 0.4 * tiny, c), abs=1e-8)  # circles
    assert lim(math.inf, 0, c) == 1j * c == pytest.approx(lim(big, tiny, c), abs=1e-8)  # cycloid
    assert lim(0, 0, c, ratio=0) == 1j * c
    assert lim(0.8, 0, c) == 1j * c
    assert lim(0.6, math.inf, c) == pytest.approx(lim(0.6, big, c), abs=1e-8)        # moving line
    assert lim(0.6, math.inf, c) == c * 0.6                                           # real xi
    assert lim(0, 0.9, c) == 0 == pytest.approx(lim(tiny, 0.9, c), abs=1e-8)        # a point
    assert lim(0, 0, c, ratio=math.inf) == 0
    assert lim(0, math.inf, c) == 0
    assert lim(0, 0, -c, ratio=0.5) == lim(0, 0, c, ratio=0.5)                      # Im > 0


# ---------------------------------------------------------------------------
# similarity of sampled curves
def test_similarity_recovers_a_known_map_with_shift_and_reversal():
    c = Chain([(1, -1, 0), (0.3, Fraction(5, 2), 0.7)], offset=0.1)
    phi = np.linspace(0, c.period, 4000, endpoint=False)
    s, w = 1.7 * cmath.exp(0.9j), 2 - 1j
    zb = s * (c.envelope(phi[::-1] + 1.234) @ np.array([1, 1j])) + w
    for a in (c, c.envelope(phi)):
        r = similarity(a, zb)
        assert r.ok and r.reversed
        assert abs(r.scale - 1.7) < 1e-4 and abs(r.angle - 0.9) < 1e-4
        assert np.abs(r.translation - [2, -1]).max() < 1e-4
        assert np.abs(r.apply(c.envelope(phi)) - np.stack([zb.real, zb.imag], -1)).min() < 1e-3


def test_similarity_reports_no_fit():
    r = similarity(Chain([(1, -1, 0)]), Chain([(1, Fraction(4, 3), 0)]))   # astroid, cardioid
    assert not r.ok and r.residual > 1e-2 and "no direct similarity" in r.message
    c = Chain([(1, -1, 0), (0.3, Fraction(5, 2), 0.7)])
    r = similarity(c, Chain([(1, -1, 0), (0.3, Fraction(5, 2), 1.0)]))
    assert not r.ok
    point = Chain([(1, 0, 0), (2, 2, 0.3)])                                  # translations only
    assert not similarity(c, point).ok
    assert not similarity(point, c).ok


# ---------------------------------------------------------------------------
# bad input
@pytest.mark.parametrize("make, words", [
    (lambda: Chain([]), "at least one link"),
    (lambda: Chain([(1, 2)]), "(length, rate, phase)"),
    (lambda: Chain(np.zeros((3, 2))), "shape (n, 3)"),
    (lambda: Chain([(math.nan, 2, 0)]), "link 0 length"),
    (lambda: Chain([(1, 2, 0), (1, math.nan, 0)]), "link 1 rate"),
    (lambda: Chain([(1, math.inf, 0)]), "rigid"),
    (lambda: Chain([(1, 2, math.inf)]), "link 0 phase"),
    (lambda: Chain([(1j, 2, 0)]), "not a real number"),
    (lambda: Chain([(1, 2, 0)], offset=math.inf), "offset"),
    (lambda: Chain.from_rolling_circles([(1, 1, 0)]), "rigid"),
    (lambda: characteristic_root(0.5, 0.5), "rigid"),
    (lambda: characteristic_root(0, 0, ratio=1), "rigid"),
    (lambda: characteristic_root(0, 0), "ratio="),
    (lambda: characteristic_root(math.inf, math.inf), "straight lines"),
    (lambda: characteristic_root(math.nan, 1), "NaN"),
    (lambda: Chain([(1, math.sqrt(2), 0)]).envelope_curve(), "Fraction"),
    (lambda: Chain([(1, -1, 0)]).envelope(np.zeros((2, 2))), "1-D"),
    (lambda: Chain([(1, -1, 0)]).envelope([0.0, math.nan]), "NaN"),
    (lambda: Chain([(1, -1, 0)]).envelope_curve((0, 7)), "phi_range=None"),
    (lambda: Chain([(1, -1, 0)]).evolutoid(math.nan), "beta"),
    (lambda: Chain([(1, -1, 0)]).evolutoid(0.3j).envelope_curve(), "complexified"),
    (lambda: evolutoid(PlanarCurve(lambda t: np.exp(1j * t), (0, 1)), 0.3j), "complex angles"),
    (lambda: evolutoid(lambda t: t, 0.3), "PlanarCurve"),
    (lambda: similarity(np.zeros((3, 2)), np.zeros((3, 2))), "at least 8"),
    (lambda: similarity(Chain([(1, math.sqrt(2), 0)]), Chain([(1, -1, 0)])), "not close"),
    (lambda: similar_evolutoids(Chain([(1, -1, 0)]), 0), "sigma_n"),
    (lambda: similar_evolutoids(Chain([(1, 0, 0)]), 1.0), "single point"),
    (lambda: Chain([(1, 0, 0), (1, 2, 0)]).envelope_curve(), "single point"),
])
def test_bad_input_messages(make, words):
    with pytest.raises(ValueError, match=None) as err:
        make()
    assert words in str(err.value)


def test_irrational_rate_chain_still_evaluates():
    c = Chain([(1, math.sqrt(2), 0)])
    assert c.period is None and c.rates_exact is None
    phi = np.linspace(0, 3, 20)
    assert np.abs(c.envelope(phi) - numeric_envelope(c.links, 0.0, phi)).max() < 1e-9


def test_doctests():
    """The examples of the package and of every module in it (the package's names in scope)."""
    import importlib
    import pkgutil
    names = {k: getattr(chains, k) for k in chains.__all__}
    failed = attempted = 0
    for mod in [chains] + [importlib.import_module(f"{chains.__name__}.{m.name}")
                          for m in pkgutil.iter_modules(chains.__path__)]:
        g = dict(names, np=np, math=math, Fraction=Fraction)
        res = doctest.testmod(mod, optionflags=doctest.NORMALIZE_WHITESPACE, extraglobs=g)
        failed, attempted = failed + res.failed, attempted + res.attempted
    assert failed == 0 and attempted > 40


_RATES = [-3, -2, -1, Fraction(1, 2), Fraction(-1, 2), Fraction(3, 2), Fraction(5, 2), 3, 4,
          Fraction(1, 3), Fraction(4, 3)]


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(0.2, 2.0), st.sampled_from(_RATES), st.floats(-3.2, 3.2)),
                min_size=1, max_size=5),
       st.floats(-1.0, 1.0), st.floats(0.1, 2.5))
def test_similar_evolutoids_property(links, offset, c_param):
    """For any chain and c, the solver's angles satisfy the similarity identity of h."""
    c = Chain(links, offset)
    res = similar_evolutoids(c, c_param)
    psi = np.linspace(-5, 5, 121)
    diff = evolutoid_support_ref(links, offset, list(res.betas), psi) \
        - res.S.real * support_ref(links, offset, psi - res.angle.real)
    scale = np.abs(support_ref(links, offset, psi)).max()
    assert translation_residual(diff, psi) < 1e-8 * scale * max(1, abs(res.S))


# ---------------------------------------------------------------------------
# chains with straight-line and spiral polodes (seed 001 eq. 1 and its table)
from RationalMotion.chains import Polodes                              # noqa: E402


def cycloid_closed_form(a, phi):
    """The common cycloid x = a(t - sin t) - a pi, y = a(1 - cos t) at tangent angle phi.

    Its tangent (1 - cos t, sin t) has the angle pi/2 - t/2, so t = pi - 2 phi.
    """
    t = math.pi - 2 * np.asarray(phi, float)
    return np.stack([a * (t - np.sin(t)) - a * math.pi, a * (1 - np.cos(t))], -1)


def line_family_envelope(point, phi, h=1e-3):
    """Envelope of the lines through point(phi) with direction e^{i phi}: T(phi-h) ^ T(phi+h),
    Richardson-extrapolated (error O(h^4)); point returns complex numbers."""
    def meet(hh):
        z1, z2 = point(phi - hh), point(phi + hh)
        u1, u2 = np.exp(1j * (phi - hh)), np.exp(1j * (phi + hh))
        # z1 + s u1 = z2 + t u2: s = Im((z2 - z1) conj(u2)) / Im(u1 conj(u2))
        s = ((z2 - z1) * np.conj(u2)).imag / (u1 * np.conj(u2)).imag
        return z1 + s * u1
    z = (4 * meet(h / 2) - meet(h)) / 3
    return np.stack([z.real, z.imag], -1)


@pytest.mark.parametrize("a", [1.0, 0.7])
def test_common_cycloid_chain_and_its_evolute(a):
    """A circle of radius 2a rolling on a line carries a diameter T: K0 is the common cycloid
    of rolling radius a; its evolute is the congruent cycloid moved by half a period (pi a)
    along the base line and by 2a across it (closed forms, 1e-10)."""
    cyc = Chain.from_polodes([Polodes("line", ("circle", 2 * a))])
    phi = np.linspace(-1.55, 1.55, 41)
    assert np.abs(cyc.envelope(phi) - cycloid_closed_form(a, phi)).max() < 1e-10 * a
    # the rolling itself: the centre 2a (i - phi) (contact point -2a phi), T through it
    centre = lambda p: 2 * a * (1j - p)                                   # noqa: E731
    assert np.abs(cyc.envelope(phi) - line_family_envelope(centre, phi)).max() < 1e-9
    ev = cyc.evolutoid(math.pi / 2)
    assert ev.is_real
    psi = np.linspace(-1.55, 1.55, 41)
    moved = cycloid_closed_form(a, psi) + np.array([math.pi * a, -2 * a])
    assert np.abs(ev.envelope(psi) - moved).max() < 1e-10 * a
    assert not np.allclose(ev.envelope(psi), cycloid_closed_form(a, psi), atol=1e-3)
    # no rational curve: said, not faked
    with pytest.raises(ValueError, match="no rational curve"):
        cyc.envelope_curve()
    assert cyc.period is None and cyc.rates_exact is None


@pytest.mark.parametrize("c", [1.0, -2.0, 0.5])
def test_common_cycloid_roots_and_congruent_evolutoids(c):
    """Table row 'line / circle': zeta = i|c|, simple.  Then (8) gives beta = c, S = 1 and no
    turn: every evolutoid K_beta of a cycloid is a translate of it (checked on the curves)."""
    cyc = Chain.from_polodes([Polodes("line", ("circle", 2.0))])
    assert cyc.characteristic_roots(c) == [(1j * abs(c), 1)]
    res = similar_evolutoids(cyc, c)
    assert res.n == 1 and abs(cmath.exp(2j * res.betas[0]) - cmath.exp(2j * c)) < 1e-12
    assert abs(res.S * cmath.exp(1j * res.angle) - 1) < 1e-12          # S e^{ia} = 1
    K = iterated_evolutoid(cyc, list(res.betas))
    phi = np.linspace(-1.5, 1.5, 31)
    d = K.envelope(phi + res.angle.real) - cycloid_closed_form(1.0, phi)
    assert np.abs(d - d.mean(axis=0)).max() < 1e-10          # a pure translation
    with pytest.raises(ValueError, match="no finite angle"):
        point_evolutoids(cyc)                                 # q = 0: log(q/(2-q)) = -inf


def _rolling_spirals(A, lam, lp, phi):
    """Centre of the moving spiral when the spiral (lam') rolls on the fixed one (lam).

    F(al) = A e^{(lam+i) al}/(lam+i), M(al') = B e^{(lam'+i) al'}/(lam'+i), B = A lam'/lam:
    equal arc lengths from the centres (A/lam) e^{lam al} = (B/lam') e^{lam' al'}, i.e.
    lam al = lam' al'; tangents agree after the turn theta = al - al' = phi.
    """
    al = phi * lp / (lp - lam)
    alp = lam * al / lp
    B = A * lp / lam
    F = A * np.exp((lam + 1j) * al) / (lam + 1j)
    M = B * np.exp((lp + 1j) * alp) / (lp + 1j)
    assert np.allclose(al - alp, phi)
    return F - np.exp(1j * (al - alp)) * M


def test_spiral_links_roll_as_their_polodes():
    """One link of each spiral kind against the rolling written out here (lines T through the
    moving centre, envelope by intersecting neighbouring lines), and the table's roots."""
    phi = np.linspace(-1.2, 1.2, 25)
    lam, lp, A = 0.3, 0.8, 1.0
    centre = lambda p: _rolling_spirals(A, lam, lp, p)                   # noqa: E731
    z0 = complex(centre(np.array([0.0]))[0])
    ch = Chain.from_polodes([Polodes(("spiral", lam), ("spiral", lp), abs(z0), cmath.phase(z0))])
    assert np.abs(ch.envelope(phi) - line_family_envelope(centre, phi)).max() < 1e-8
    assert np.abs(ch.end_point(phi) - np.stack([centre(phi).real, centre(phi).imag], -1)
                  ).max() < 1e-12
    for c in (1.0, -1.5):                                                # eq. (4)
        want = complex(c * lam * lp / (lp - lam), abs(c * lam / (lp - lam)))
        (z, m), = ch.characteristic_roots(c)
        assert m == 1 and abs(z - want) < 1e-12
    # a spiral lam' rolling on a line: s = (B/lam') e^{lam' al'}, theta = -al' = phi
    B = 0.6
    on_line = lambda p: B / lp * np.exp(-lp * p) - B * np.exp(-lp * p) / (lp + 1j)  # noqa: E731
    z0 = complex(on_line(0.0))
    ch = Chain.from_polodes([Polodes("line", ("spiral", lp), abs(z0), cmath.phase(z0))])
    assert np.abs(ch.envelope(phi) - line_family_envelope(on_line, phi)).max() < 1e-8
    assert ch.characteristic_roots(2.0) == [(complex(-2.0 * lp, 2.0), 1)]      # -c lam' + i|c|
    # a line rolling on a spiral lam: theta = al, the line's origin at arc length 0
    on_spiral = lambda p: A * np.exp((lam + 1j) * p) * (1 / (lam + 1j) - 1 / lam)  # noqa: E731
    z0 = complex(on_spiral(0.0))
    ch = Chain.from_polodes([Polodes(("spiral", lam), "line", abs(z0), cmath.phase(z0))])
    assert np.abs(ch.envelope(phi) - line_family_envelope(on_spiral, phi)).max() < 1e-8
    (z, m), = ch.characteristic_roots(2.0)
    assert m == 1 and abs(z - 2.0 * lam) < 1e-12                          # c lam, real
    # the involute of a circle: rho = R phi needs the root 0 twice
    inv = Chain.from_polodes([Polodes(("circle", 1.5), "line")])
    assert inv.characteristic_roots() == [(0j, 2)]
    assert np.abs(inv.radius_of_curvature(phi) + 1.5 * phi).max() < 1e-12


def test_spiral_chain_similar_evolutoids_on_the_curves():
    """Mixed chain (spirals, cycloid, involute, circles): the solver's angles give an iterated
    evolutoid that a least-squares similarity fit maps onto K0 (points, not the algebra)."""
    ch = Chain.from_polodes([Polodes(("spiral", 0.3), ("spiral", -0.5), 1.0, 0.2),
                             Polodes("line", ("circle", 0.4), None, 0.5),
                             Polodes(("circle", 2), ("circle", 1))], offset=0.1)
    for c in (1.0, 0.6):
        res = similar_evolutoids(ch, c)
        assert res.mismatch(ch) < 1e-10
        K = iterated_evolutoid(ch, list(res.betas))
        assert K.is_real
        phi = np.linspace(-1, 1, 21)
        a, b = K.envelope(phi + res.angle.real), ch.envelope(phi)
        za, zb = a[:, 0] + 1j * a[:, 1], b[:, 0] + 1j * b[:, 1]
        M = np.stack([zb, np.ones_like(zb)], -1)
        sol = np.linalg.lstsq(M, za, rcond=None)[0]
        assert np.abs(M @ sol - za).max() < 1e-9 * np.abs(za).max()
        assert abs(sol[0] - res.S * cmath.exp(1j * res.angle)) < 1e-9 * abs(res.S)


@pytest.mark.parametrize("links, words", [
    ([Polodes("line", "line")], "cannot roll"),
    ([Polodes(("circle", 1), ("spiral", 0.2), 1.0)], "no link of the"),
    ([Polodes(("spiral", 0.2), ("spiral", 0.5))], "needs its length"),
    ([Polodes(("spiral", 0.2), ("spiral", 0.2), 1.0)], "rigid link"),
    ([Polodes(("circle", 1), ("circle", 1))], "rigid link"),
    ([Polodes("line", ("circle", 1), 2.0)], "leave it None"),
    ([Polodes(("spiral", 0), "line", 1.0)], "it is a circle"),
    ([Polodes("plane", "line")], "give 'line'"),
    ([], "links is empty"),
])
def test_polode_links_refused_with_reasons(links, words):
    with pytest.raises(ValueError, match=words):
        Chain.from_polodes(links)


def test_circle_polodes_are_the_exact_circle_chain():
    """Two circles give the rational chain of from_rolling_circles (exact rate r/(r - R))."""
    a = Chain.from_polodes([Polodes(("circle", 2), ("circle", 1), None, 0.3)])
    b = Chain.from_rolling_circles([(1, Fraction(1, 2), 0.3)])
    assert a.rates_exact == b.rates_exact == (Fraction(-1),) and a.degree == 6
    phi = np.linspace(0, 6, 13)
    assert np.abs(a.envelope(phi) - b.envelope(phi)).max() < 1e-14


def test_complex_angle_sets_give_exact_real_curves():
    """What the Evolutoid object draws: the solver's c = 1 angles (complex, in conjugate
    pairs) give a real chain whose exact rational curve is S e^{ia} K0 + w (checked on the
    NURBS points by a least-squares fit), and the astroid's pair +-(i/2) log 3 a point."""
    c = Chain([(1, -1, 0), (0.4, 4, 1.0)])
    res = similar_evolutoids(c, 1.0)
    assert any(abs(b.imag) > 1e-3 for b in res.betas)
    assert all(any(abs(b.conjugate() - o) < 1e-9 for o in res.betas) for b in res.betas)
    K = iterated_evolutoid(c, list(res.betas))
    assert K.is_real and K.degree == c.degree
    cv = K.envelope_curve()
    phi = np.linspace(0, 2 * math.pi, 40, endpoint=False)
    pts = np.asarray(cv.evaluate(K.curve_parameter(phi + res.angle.real)))[:, :2]
    za, zb = pts[:, 0] + 1j * pts[:, 1], c.envelope(phi) @ np.array([1, 1j])
    M = np.stack([zb, np.ones_like(zb)], -1)
    sol = np.linalg.lstsq(M, za, rcond=None)[0]
    assert np.abs(M @ sol - za).max() < 1e-9 * np.abs(za).max()
    assert abs(sol[0] - res.S * cmath.exp(1j * res.angle)) < 1e-9 * abs(res.S)
    b = 0.5j * math.log(3)
    P = iterated_evolutoid(Chain([(1, -1, 0)]), [b, -b])
    assert np.abs(P.envelope(np.linspace(0, 7, 50))).max() < 1e-12      # the centre
    with pytest.raises(ValueError, match="single point"):
        P.envelope_curve()
