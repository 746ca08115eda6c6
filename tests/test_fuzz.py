"""Fuzzing the public API: arbitrary input gives a result or a ValueError, nothing else."""
import math
import warnings

import numpy as np
from hypothesis import HealthCheck, given, settings, strategies as st

import RationalMotion as rm

atoms = st.one_of(st.integers(-10, 10), st.floats(allow_nan=True, allow_infinity=True),
                  st.fractions(max_denominator=9), st.text(max_size=2), st.none(),
                  st.booleans())
coeff_lists = st.one_of(st.lists(atoms, max_size=4), atoms,
                        st.lists(st.lists(atoms, max_size=2), max_size=3))
fuzz = settings(max_examples=150, deadline=None,
                suppress_health_check=[HealthCheck.too_slow])


@fuzz
@given(st.lists(coeff_lists, max_size=5), coeff_lists, st.lists(coeff_lists, max_size=4))
def test_motion_constructor(d, v0, v):
    try:
        M = rm.Motion(d=d, v0=v0, v=v)
    except ValueError as e:
        assert str(e)
        return
    assert M.order >= 2 * M.klass
    X = M.apply([1.0, 2.0, 3.0], 0.25)
    assert X.shape == (3,)


@fuzz
@given(st.lists(coeff_lists, max_size=5), st.lists(coeff_lists, max_size=5))
def test_from_dual_quaternion(P, D):
    try:
        rm.Motion.from_dual_quaternion(P, D)
    except ValueError as e:
        assert str(e)


@fuzz
@given(st.one_of(st.integers(-3, 14), atoms), st.one_of(st.integers(-3, 8), atoms))
def test_generic(m, k):
    try:
        M = rm.motions.generic(m, k)
    except ValueError as e:
        assert str(e)
        return
    assert (M.order, M.klass) == (m, k)


ranges = st.one_of(st.tuples(st.floats(-4, 4), st.floats(-4, 4)),
                   st.tuples(atoms, atoms), atoms, st.lists(st.floats(), max_size=3))


@fuzz
@given(ranges, st.integers(0, 3))
def test_sweep_ranges(t_range, which):
    M = [rm.motions.darboux(), rm.motions.cubic_darboux(), rm.motions.roeschel_quartic(),
         rm.motions.twin_crank()][which]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            S = rm.sweep(M, rm.profiles.circle(), t_range=t_range)
        except ValueError as e:
            assert str(e)
            return
    assert np.all(S.weights > 0) and np.all(np.isfinite(S.poles))


@fuzz
@given(st.integers(-1, 4), st.lists(st.floats(-3, 3), max_size=10),
       st.lists(st.lists(st.floats(allow_nan=True), min_size=3, max_size=3), max_size=6),
       st.one_of(st.none(), st.lists(st.floats(-1, 3), max_size=6)))
def test_nurbs_curve(degree, knots, poles, weights):
    try:
        c = rm.NurbsCurve(degree, knots, poles, weights)
    except ValueError as e:
        assert str(e)
        return
    u0, u1 = c.domain
    assert np.all(np.isfinite(c.evaluate(np.linspace(u0, u1, 5)))) or not math.isfinite(u1)
