"""NURBS evaluation and the exact Bernstein conversions."""
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from RationalMotion.nurbs import (NurbsCurve, NurbsSurface, curve_from_homogeneous,
                                  power_to_bernstein, knots_with_multiplicities)
from helpers import bspline_point, de_casteljau_rational, polyval

RNG = np.random.default_rng(3)


def test_curve_against_recursive_cox_de_boor():
    deg = 3
    knots = [0, 0, 0, 0, 0.3, 0.5, 0.5, 0.8, 1, 1, 1, 1]
    P = RNG.normal(size=(8, 3))
    W = RNG.uniform(0.3, 2.0, size=8)
    c = NurbsCurve(deg, knots, P, W)
    for u in np.linspace(0, 1, 37):
        assert np.allclose(c.evaluate(u), bspline_point(deg, knots, P, W, u), atol=1e-13)
    assert c.evaluate(np.linspace(0, 1, 5)).shape == (5, 3)


def test_surface_is_tensor_product():
    S = NurbsSurface(2, 1, [0, 0, 0, 1, 1, 1], [0, 0, 2, 2], RNG.normal(size=(3, 2, 3)),
                     RNG.uniform(0.5, 2, size=(3, 2)))
    u, v = 0.3, 1.5
    # evaluate as a curve in u of the points of the v-curves (homogeneous), independently
    H = S.homogeneous_poles
    row = [H[i, 0] * (1 - v / 2) + H[i, 1] * (v / 2) for i in range(3)]
    assert np.allclose(S.evaluate(u, v), de_casteljau_rational(row, u))


@settings(max_examples=50)
@given(st.lists(st.fractions(-5, 5, max_denominator=7), min_size=1, max_size=6),
       st.fractions(-3, 3, max_denominator=5), st.fractions(Fraction(1, 4), 3, max_denominator=5))
def test_bernstein_conversion_exact(coeffs, t0, width):
    t1 = t0 + width
    n = len(coeffs) - 1 + 1
    b = power_to_bernstein(coeffs, t0, t1, n)
    assert all(isinstance(x, (int, Fraction)) for x in b)
    for s in (Fraction(0), Fraction(1, 3), Fraction(1)):
        from math import comb
        val = sum(b[i] * comb(n, i) * s ** i * (1 - s) ** (n - i) for i in range(n + 1))
        t = t0 + s * (t1 - t0)
        assert val == sum(c * t ** i for i, c in enumerate(coeffs))


def test_unit_circle_full_and_quarter():
    c = curve_from_homogeneous([[1, 0, 1], [1, 0, -1], [0, 2], [0]], full=True)
    u = np.linspace(-1, 3, 401)
    assert np.abs(np.linalg.norm(c.evaluate(u), axis=1) - 1).max() < 1e-15
    assert np.allclose(c.evaluate(-1), c.evaluate(3))
    assert np.all(c.weights > 0)
    q = curve_from_homogeneous([[1, 0, 1], [1, 0, -1], [0, 2], [0]], (0, 1))
    assert len(q.poles) == 3 and q.exact_homogeneous[1] == (1, 1, 1, 0)


def test_negative_bernstein_weights_are_subdivided():
    # x0 = 1 - 3t + 3t^2 > 0 on [-1, 3] but with negative Bernstein coefficients
    polys = [[1, -3, 3], [0, 1], [0, 0, 1], [1]]
    c = curve_from_homogeneous(polys, (-1, 3))
    assert np.all(c.weights > 0) and len(c.poles) > 3
    for t in np.linspace(-1, 3, 33):
        ref = np.array([polyval(p, t) for p in polys])
        assert np.allclose(c.evaluate(t), ref[1:] / ref[0], rtol=1e-13)
    vals, mults = knots_with_multiplicities(c.knots)
    assert mults[0] == 3 and all(m == 2 for m in mults[1:-1])


def test_root_in_range_is_named():
    with pytest.raises(ValueError, match=r"t = 0\.5\b"):
        curve_from_homogeneous([[-1, 2], [1], [0], [0]], (0, 1))


@pytest.mark.parametrize("args, msg", [
    ((2, [0, 0, 1, 1], [[0, 0, 0], [1, 0, 0], [2, 0, 0]]), "need 6 knots"),
    ((1, [0, 1, 0, 1], [[0, 0, 0], [1, 0, 0]]), "non-decreasing"),
    ((1, [0, 0, 1, 1], [[0, 0, 0], [np.nan, 0, 0]]), "NaN"),
    ((1, [0, 0, 1, 1], [[0, 0, 0], [1, 0, 0]], [1, -1]), "weights must be > 0"),
    ((1, [0, 0, 1, 1], [[0, 0, 0, 0], [1, 0, 0, 0]]), "shape"),
    ((0, [0, 1], [[0, 0, 0]]), "degree must be an integer >= 1"),
    ((2, [0, 0.5, 0.5, 1, 1, 1], [[0, 0, 0], [1, 0, 0], [2, 0, 0]]), "clamped"),
])
def test_curve_bad_input(args, msg):
    with pytest.raises(ValueError, match=msg):
        NurbsCurve(*args)


def test_bad_ranges():
    with pytest.raises(ValueError, match="smaller"):
        curve_from_homogeneous([[1], [0, 1], [0], [0]], (1, 1))
    with pytest.raises(ValueError, match="not finite"):
        curve_from_homogeneous([[1], [0, 1], [0], [0]], (0, float("nan")))


def test_float_conversion_is_accurate_at_high_degree():
    """The change of basis is done exactly even for float input (rounded once)."""
    rng = np.random.default_rng(5)
    polys = [[float(x) for x in rng.normal(size=37)] for _ in range(4)]
    polys[0] = [40.0] + [0.0] * 35 + [1.0]                 # 40 + t^36 > 0
    c = curve_from_homogeneous(polys, (-1.3, 1.1))
    for t in np.linspace(-1.3, 1.1, 17):
        ref = np.array([polyval(p, t) for p in polys])
        assert np.allclose(c.evaluate(t), ref[1:] / ref[0], rtol=1e-12, atol=1e-12)
