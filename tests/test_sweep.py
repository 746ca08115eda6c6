"""Exact Bewegflächen (seed 000 §5, Folgerung 8; MATH.md §2)."""
import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import RationalMotion as rm
from RationalMotion import profiles
from RationalMotion.nurbs import knots_with_multiplicities
from RationalMotion.sweep import StraightProfileWarning
from helpers import motion_families, dq_apply

RNG = np.random.default_rng(11)


def _profiles():
    bs_knots = [0, 0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1, 1]
    bs = profiles.bspline(3, bs_knots, RNG.normal(size=(8, 3)), RNG.uniform(0.5, 2, size=8))
    return {
        "line": profiles.line((0.2, 0.1, 0.3), (1.0, -0.5, 0.8)),
        "arc": profiles.arc((0.5, 0, 0), 0.7, 0.3, 2.5, normal=(0, 1, 1)),
        "circle": profiles.circle((0, 0.3, 0), 0.5, normal=(1, 0, 0), xdir=(0, 1, 0)),
        "ellipse": profiles.ellipse((0.1, 0, 0.2), 1.2, 0.4, normal=(0, 0, 1)),
        "bspline": bs,
    }


PROFILES = _profiles()


def _arc_angle_points(a):
    """Independent evaluation of the test arc at angles a (cos/sin, not NURBS)."""
    x = np.array([1.0, 0, 0])
    n = np.array([0, 1, 1]) / math.sqrt(2)
    y = np.cross(n, x)
    return np.array([0.5, 0, 0]) + 0.7 * (np.cos(a)[:, None] * x + np.sin(a)[:, None] * y)


FAMILIES = motion_families(max_generic_order=8)


def _deviation(M, curve, S, t_range, n=31):
    (u0, u1), (v0, v1) = S.domain
    t = np.linspace(t_range[0], t_range[1], n)
    v = np.linspace(v0, v1, n)
    tt, vv = np.meshgrid(t, v)
    X = S.evaluate(tt.ravel(), vv.ravel())
    Y = M.apply(curve.evaluate(vv.ravel()), tt.ravel())
    size = np.linalg.norm(np.ptp(Y, axis=0))
    return np.abs(X - Y).max() / size


@pytest.mark.parametrize("fam, M, t_range", FAMILIES, ids=[f[0] for f in FAMILIES])
@pytest.mark.parametrize("pname", list(PROFILES))
def test_surface_equals_direct_evaluation(fam, M, t_range, pname):
    curve = PROFILES[pname]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StraightProfileWarning)
        S = rm.sweep(M, curve, t_range=t_range)
    assert (S.degree_u, S.degree_v) == (max(M.order, 1), curve.degree)
    assert np.all(S.weights > 0)
    assert S.knots_u[0] == t_range[0] and S.knots_u[-1] == t_range[1]
    assert _deviation(M, curve, S, t_range) <= 1e-10
    # minimal pole count: (m + 1) x profile poles per t-span (spans share joints)
    vals, mults = knots_with_multiplicities(S.knots_u)
    spans = len(vals) - 1
    assert S.poles.shape[:2] == (M.order * spans + 1, len(curve.poles))


def test_against_dual_quaternion_route():
    M = rm.motions.twin_crank()
    curve = PROFILES["arc"]
    S = rm.sweep(M, curve, t_range=(-1, 1))
    P, D = M.dual_quaternion()
    for t in (-0.9, 0.1, 0.77):
        for v in (0.4, 1.3, 2.4):
            p = curve.evaluate(v)
            assert np.allclose(S.evaluate(t, v), dq_apply(P, D, p, t), atol=1e-12)


def test_profile_constructors_are_exact():
    v = np.linspace(0.3, 2.5, 50)
    a = PROFILES["arc"]
    P = a.evaluate(v) - [0.5, 0, 0]
    assert np.abs(np.linalg.norm(P, axis=1) - 0.7).max() < 1e-15
    assert np.abs(P @ [0, 1, 1]).max() < 1e-15                      # in its plane
    # end points and the knot at the quarter turn are at the given angles
    knots = sorted(set(a.knots))
    assert np.allclose(a.evaluate(np.array(knots)), _arc_angle_points(np.array(knots)),
                       atol=1e-15)
    c = PROFILES["circle"]
    u = np.linspace(-1, 3, 200)
    assert np.abs(np.linalg.norm(c.evaluate(u) - [0, 0.3, 0], axis=1) - 0.5).max() < 1e-15
    e = PROFILES["ellipse"].evaluate(u) - [0.1, 0, 0.2]
    assert np.abs((e[:, 0] / 1.2) ** 2 + (e[:, 1] / 0.4) ** 2 - 1).max() < 1e-14


def test_full_darboux_circle_is_closed():
    M = rm.motions.darboux()
    c = PROFILES["circle"]
    S = rm.sweep(M, c, full=True)
    (u0, u1), (v0, v1) = S.domain
    assert (u0, u1) == (-1, 3)
    v = np.linspace(v0, v1, 40)
    assert np.allclose(S.evaluate(np.full(40, -1.0), v), S.evaluate(np.full(40, 3.0), v))
    # u = 2 is t = infinity: the limit pose of B(t)
    far = M.apply(c.evaluate(v), np.full(40, 1e7))
    assert np.allclose(S.evaluate(np.full(40, 2.0), v), far, atol=1e-6)
    # u in (1, 3): t = 1 / (2 - u)
    u = 2.5
    assert np.allclose(S.evaluate(np.full(40, u), v), M.apply(c.evaluate(v), 1 / (2 - u)))


@settings(max_examples=30, deadline=None)
@given(st.floats(-5, 5), st.floats(0.05, 6), st.integers(2, 8), st.integers(0, 10 ** 5))
def test_weights_always_positive(t0, width, m, seed):
    M = rm.motions.generic(m, m // 2, seed=seed)
    t1 = t0 + width
    roots = M.v0.real_roots_in(t0, t1)
    if roots:
        with pytest.raises(ValueError, match="real root"):
            rm.sweep(M, PROFILES["circle"], t_range=(t0, t1))
        return
    S = rm.sweep(M, PROFILES["circle"], t_range=(t0, t1))
    assert np.all(S.weights > 0)
    assert _deviation(M, PROFILES["circle"], S, (t0, t1), n=9) <= 1e-9


def test_multi_edge_profile_gives_one_surface_per_edge():
    M = rm.motions.darboux()
    S = rm.sweep(M, [PROFILES["arc"], PROFILES["bspline"]], t_range=(0, 1))
    assert len(S) == 2 and S[1].degree_v == 3


# --- bad input ---------------------------------------------------------------
def test_root_of_v0_in_range_is_named():
    M = rm.motions.cubic_darboux(root=2)
    with pytest.raises(ValueError, match=r"t = 2\b.*point at infinity"):
        rm.sweep(M, PROFILES["circle"], t_range=(0, 3))
    with pytest.raises(ValueError, match="full=True needs v0"):
        rm.sweep(rm.motions.roeschel_quartic(), PROFILES["circle"], full=True)


def test_bad_ranges_and_profiles():
    M = rm.motions.darboux()
    c = PROFILES["circle"]
    with pytest.raises(ValueError, match="must be smaller"):
        rm.sweep(M, c, t_range=(1, 1))
    with pytest.raises(ValueError, match="must be smaller"):
        rm.sweep(M, c, t_range=(2, 1))
    with pytest.raises(ValueError, match="not finite"):
        rm.sweep(M, c, t_range=(0, float("nan")))
    with pytest.raises(ValueError, match="empty"):
        rm.sweep(M, [], t_range=(0, 1))
    with pytest.raises(ValueError, match="NurbsCurve"):
        rm.sweep(M, [np.zeros(3)], t_range=(0, 1))
    with pytest.raises(ValueError, match="t_range"):
        rm.sweep(M, c)
    with pytest.raises(ValueError, match="Motion"):
        rm.sweep("darboux", c, t_range=(0, 1))


def test_straight_profile_warns_and_still_sweeps():
    M = rm.motions.darboux()
    with pytest.warns(StraightProfileWarning, match="Folgerung 8"):
        S = rm.sweep(M, PROFILES["line"], t_range=(0, 1))
    assert _deviation(M, PROFILES["line"], S, (0, 1)) <= 1e-12
    # a polygon of straight edges is not a straight profile: no warning
    other = profiles.line((1.0, -0.5, 0.8), (0.0, 2.0, 0.0))
    with warnings.catch_warnings():
        warnings.simplefilter("error", StraightProfileWarning)
        rm.sweep(M, [PROFILES["line"], other], t_range=(0, 1))


def test_full_sweep_of_a_high_order_float_motion_is_accurate_past_infinity():
    """Regression (fuzzer, issue 13): the second patch of full=True (u in [1, 3],
    t = 1/(2 - u)) lost 9e-8 at order 14 for float coefficients.  Checked against the
    Fraction evaluation of B(t) p at the same t (an independent, exact route)."""
    from fractions import Fraction
    d = [[1], [0], [0], [0.1 * i for i in range(1, 9)]]
    M = rm.Motion(d, [1], [[0, 6], [0, 9, -18, 11], [0, 0, 6, -5]])
    assert M.order == 14
    curve = profiles.ellipse(center=(0.3, -0.2, 0.1), a=1.5, b=0.7)
    S = rm.sweep(M, curve, full=True)
    Mx = rm.Motion([[Fraction(c) for c in p.coeffs] for p in M.d], M.v0.exact(),
                   [p.exact() for p in M.v])
    worst = 0.0
    for u in (1.2, 1.9, 2.5, 2.9):
        t = Fraction(1) / (2 - Fraction(u))
        B = Mx.matrix(t, exact=True)
        for v in np.linspace(*curve.domain, 7):
            p = [1] + [Fraction(float(x)) for x in curve.evaluate(v)]
            h = [sum(B[r][c] * p[c] for c in range(4)) for r in range(4)]
            ref = np.array([float(h[i] / h[0]) for i in (1, 2, 3)])
            worst = max(worst, np.abs(S.evaluate(u, v) - ref).max())
    assert worst <= 1e-12 * max(1.0, np.abs(S.poles).max())
