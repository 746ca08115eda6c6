"""Rational motions: normal form, order/class, Q-representation, Satz 3 (seed 000)."""
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings, strategies as st

import RationalMotion as rm
from RationalMotion.algebra.polynomial import Poly
from RationalMotion.algebra.quaternion import DualQuaternion
from helpers import dq_apply, polyval

RNG = np.random.default_rng(7)
T = sympy.Symbol("t")


def sym(coeffs):
    return sum(sympy.Rational(Fraction(c).numerator, Fraction(c).denominator) * T ** i
               for i, c in enumerate(coeffs))


def sym_matrix(M):
    return sympy.Matrix([[sym(p.coeffs) for p in row] for row in M.matrix_polynomials()])


@st.composite
def order_class(draw):
    m = draw(st.integers(1, 12))
    k = draw(st.integers(0, m // 2))
    return m, k, draw(st.integers(0, 10 ** 6))


@settings(max_examples=40, deadline=None)
@given(order_class())
def test_generic_has_exact_order_and_class(mks):
    m, k, seed = mks
    M = rm.motions.generic(m, k, seed=seed)
    assert (M.order, M.klass) == (m, k)
    # Satz 6 / 7 (eq. 22): deg d = k, deg v0* <= m - 2k, deg v <= m, deg Q = m + k
    assert max(p.degree for p in M.d) == k
    assert M.v0.degree <= m - 2 * k
    assert max(p.degree for p in M.v) <= m
    P, D = M.dual_quaternion()
    assert max(len(Poly(c).coeffs) - 1 for c in P + D) == m + k
    # independent route: sympy's own polynomial algebra on the matrix
    B = sym_matrix(M)
    assert max(sympy.degree(e, T) for e in B if e != 0) == m
    g = 0
    for e in B:
        g = sympy.gcd(g, e)
    assert sympy.degree(g, T) == 0                         # no common factor left
    A, b00 = B[1:, 1:], B[0, 0]
    assert sympy.expand(A * A.T - b00 ** 2 * sympy.eye(3)) == sympy.zeros(3)
    assert sympy.expand(A.det() - b00 ** 3) == 0           # determinant +1
    # apply() against the dual-quaternion map evaluated independently
    pts = RNG.normal(size=(5, 3))
    for t in (-0.7, 0.3, 0.9):
        img = M.apply(pts, t)
        ref = np.array([dq_apply(P, D, p, t) for p in pts])
        assert np.allclose(img, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_apply_grid_matches_pairs():
    M = rm.motions.generic(5, 2, seed=2)
    pts = RNG.normal(size=(4, 3))
    ts = np.linspace(-1, 1, 6)
    G = M.apply_grid(pts, ts)
    assert G.shape == (6, 4, 3)
    for i, t in enumerate(ts):
        assert np.allclose(G[i], M.apply(pts, float(t)))
        assert np.allclose(G[i], M.apply(pts, np.full(4, t)))


def test_matrix_is_rotation_numerically():
    M = rm.motions.generic(9, 3, seed=5)
    ts = np.linspace(-3, 3, 50)
    B = M.matrix(ts)
    assert B.shape == (50, 4, 4)
    R = B[:, 1:, 1:] / B[:, :1, :1]
    assert np.allclose(np.einsum("nij,nkj->nik", R, R), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(R), 1)
    assert np.all(B[:, 0, 1:] == 0)


def test_normalization_example_cubic_polynomial_of_order_two():
    """MATH.md: C = ((1 + t^2) + eps c t k)(t + k) is cubic but of order 2, class 1."""
    c = 3
    t = Poly([0, 1])
    one, z = Poly([1]), Poly([0])
    T_ = DualQuaternion((one + t * t, z, z, z), (z, z, z, t * c))
    C = T_ * DualQuaternion((t, z, z, one), (z, z, z, z))
    assert max(p.degree for p in C.primal + C.dual) == 3
    M = rm.Motion.from_dual_quaternion([p.coeffs for p in C.primal],
                                       [p.coeffs for p in C.dual])
    assert (M.order, M.klass) == (2, 1)
    # a vertical Darboux motion: rotation about z with the harmonic axial oscillation
    # z - p_z = 2 c t / (1 + t^2) = c sin(angle), and planar conic trajectories
    ts = np.linspace(-3, 3, 9)
    for p in RNG.normal(size=(3, 3)):
        X = M.apply(np.tile(p, (9, 1)), ts)
        assert np.allclose(X[:, 2] - p[2], 2 * c * ts / (1 + ts ** 2))
        assert np.allclose(np.linalg.norm(X[:, :2], axis=1), np.linalg.norm(p[:2]))
        # a planar curve: the points are affinely dependent in 3D (rank 2)
        s = np.linalg.svd(X - X.mean(axis=0), compute_uv=False)
        assert s[2] < 1e-10 * s[0]
        # a conic: 6x6 matrix of monomials of 9 points in the plane has rank 5
        U, S, Vt = np.linalg.svd(X - X.mean(axis=0))
        q = (X - X.mean(axis=0)) @ Vt[:2].T
        mono = np.column_stack([q[:, 0] ** 2, q[:, 0] * q[:, 1], q[:, 1] ** 2, q[:, 0],
                                q[:, 1], np.ones(len(q))])
        sv = np.linalg.svd(mono, compute_uv=False)
        assert sv[-1] < 1e-9 * sv[0]


def test_from_matrix_hand_built():
    """Satz 3: a matrix written by hand (Cayley rotation about z, quadratic path)."""
    one_t2 = [1, 0, 1]
    B = [[one_t2, [0], [0], [0]],
         [[1, 2], [1, 0, -1], [0, -2], [0]],
         [[0, 0, 3], [0, 2], [1, 0, -1], [0]],
         [[0, 1, 1], [0], [0], one_t2]]
    M = rm.Motion.from_matrix(B)
    assert (M.order, M.klass) == (2, 1)
    assert M.classify()["schoenflies"]
    # the recovered motion is B up to a scalar factor: B_new * B00 == B * B00_new
    Bs = sympy.Matrix([[sym(e) for e in row] for row in B])
    Bn = sym_matrix(M)
    assert sympy.expand(Bn * Bs[0, 0] - Bs * Bn[0, 0]) == sympy.zeros(4)
    # and its Q-representation acts as B does (independent route)
    P, D = M.dual_quaternion()
    for t in (-1.5, 0.2, 4.0):
        Bt = np.array([[polyval(e, t) for e in row] for row in B])
        p = np.array([0.3, -1.0, 2.0])
        h = Bt @ np.concatenate([[1], p])
        assert np.allclose(dq_apply(P, D, p, t), h[1:] / h[0])


@pytest.mark.parametrize("seed", range(6))
def test_from_matrix_roundtrip_generic(seed):
    M = rm.motions.generic(6, seed % 4, seed=seed)
    M2 = rm.Motion.from_matrix([[p.coeffs for p in row] for row in M.matrix_polynomials()])
    assert (M2.order, M2.klass) == (M.order, M.klass)
    assert sympy.expand(sym_matrix(M2) * sym_matrix(M)[0, 0] -
                        sym_matrix(M) * sym_matrix(M2)[0, 0]) == sympy.zeros(4)


def test_from_matrix_half_turn_fallback():
    """A constant half-turn about x: Lemma 2 degenerates for (e1, e2); another pair is used."""
    B = [[[1], [0], [0], [0]], [[0, 1], [1], [0], [0]], [[0], [0], [-1], [0]],
         [[0], [0], [0], [-1]]]
    M = rm.Motion.from_matrix(B)
    assert (M.order, M.klass) == (1, 0)              # a constant rotation: class 0
    R, _ = M.pose(0.5)
    assert np.allclose(R, np.diag([1, -1, -1]))
    assert np.allclose(M.apply([0, 1, 2], 3.0), [3, -1, -2])


def test_motion_polynomial_convention():
    """rational-linkages: DualQuaternion([1,0,0,0, 0,1,0,0]) maps the origin to (-2, 0, 0)."""
    M = rm.Motion.from_motion_polynomial([[1], [0], [0], [0]], [[0], [1], [0], [0]])
    assert np.allclose(M.apply([0, 0, 0], 0.0), [-2, 0, 0])
    M2 = rm.Motion.from_dual_quaternion([[1], [0], [0], [0]], [[0], [1], [0], [0]])
    assert np.allclose(M2.apply([0, 0, 0], 0.0), [2, 0, 0])
    P, D = M.motion_polynomial()
    assert Poly(D[1]) == Poly([1]) * (Poly(P[0]).lead)


def test_composition():
    A, B = rm.motions.darboux(), rm.motions.twin_crank()
    C = A * B
    p = np.array([0.5, 1.0, -2.0])
    for t in (-0.4, 0.8):
        assert np.allclose(C.apply(p, t), A.apply(B.apply(p, t), t))


def test_exact_matrix_values():
    M = rm.motions.twin_crank()
    Bt = M.matrix(Fraction(1, 3), exact=True)
    assert all(isinstance(x, (int, Fraction)) for x in Bt.ravel())
    assert np.allclose(Bt.astype(float), M.matrix(1 / 3))


def test_trajectory_is_exact_rational_curve_of_degree_m():
    M = rm.motions.generic(7, 2, seed=11)
    p = (Fraction(1, 2), -1, 3)
    c = M.trajectory(p, t_range=(-1, 1))
    assert c.degree == 7
    u = np.linspace(-1, 1, 201)
    ref = M.apply(np.tile(np.array(p, float), (201, 1)), u)
    assert np.abs(c.evaluate(u) - ref).max() <= 1e-12 * np.abs(ref).max()
    assert c.exact_homogeneous is not None
    assert all(isinstance(x, (int, Fraction)) for h in c.exact_homogeneous for x in h)


def test_trajectory_of_special_points_has_lower_degree():
    """The fixed point of a spherical motion stays put; other points have degree 2k."""
    M = rm.motions.spherical(k=2, seed=3)
    c = M.trajectory((0, 0, 0), t_range=(-1, 1))
    assert np.allclose(c.poles, 0)
    assert M.trajectory((1, 0, 0), t_range=(-1, 1)).degree == 4
    # a point on the axis of the Darboux motion (rotation about z) oscillates on a line
    D = rm.motions.darboux(v1=(0, 0, 0), v2=(0, 0, 0), v3=(0, 2, 0))
    line = D.trajectory((0, 0, 1), t_range=(-1, 1))
    assert np.allclose(line.poles[:, :2], 0)


def test_points_at_infinity_cubic_darboux_share_one_point():
    """m=3, k=1: all trajectories pass through the one point at infinity v(root)."""
    M = rm.motions.cubic_darboux(root=2)
    pts = M.points_at_infinity()
    assert len(pts) == 1 and abs(pts[0][0] - 2) < 1e-12
    B = M.matrix(2.0)
    dirs = [B @ np.concatenate([[1], p]) for p in RNG.normal(size=(5, 3))]
    for h in dirs:
        assert abs(h[0]) < 1e-12
        assert np.allclose(np.cross(h[1:], dirs[0][1:]), 0, atol=1e-9)
        assert np.allclose(np.cross(h[1:], pts[0][1].real), 0, atol=1e-9 * np.abs(h).max())


def test_points_at_infinity_roeschel_two_points():
    """m=4, k=1 (Röschel case b): trajectories pass through two fixed points at infinity."""
    M = rm.motions.roeschel_quartic()
    pts = M.points_at_infinity()
    assert sorted(round(p[0].real, 12) for p in pts) == [-2, 2]
    for t0, direction in pts:
        for p in RNG.normal(size=(4, 3)):
            c = M.trajectory_polynomials(p)
            h = np.array([polyval(q.coeffs, t0.real) for q in c])
            assert abs(h[0]) < 1e-12 * np.abs(h).max()
            assert np.allclose(np.cross(h[1:], direction.real), 0, atol=1e-9 * np.abs(h).max())


def test_point_at_infinity_at_t_infinity():
    M = rm.motions.quadratic_translation()           # a parabola: tangent to the far line
    pts = M.points_at_infinity()
    assert len(pts) == 2 and all(p[0] == np.inf for p in pts)


def test_darboux_trajectories_are_planar_conics():
    M = rm.motions.darboux()
    for p in RNG.normal(size=(4, 3)):
        X = M.apply(np.tile(p, (12, 1)), np.linspace(-4, 4, 12))
        s = np.linalg.svd(X - X.mean(axis=0), compute_uv=False)
        assert s[2] < 1e-10 * s[0]


def test_spherical_trajectories_on_spheres_and_pythagorean():
    M = rm.motions.spherical(k=3, seed=4)
    assert (M.order, M.klass) == (6, 3)
    assert np.allclose(M.fixed_point(), 0)
    p = RNG.normal(size=(6, 3))
    X = M.apply(p, np.linspace(-2, 2, 6))
    assert np.allclose(np.linalg.norm(X, axis=1), np.linalg.norm(p, axis=1))
    # exact: the trajectory (xi, U e3) of (0, 0, 1) is a Pythagorean quadruple (Lebesgue)
    x = [sym(q.coeffs) for q in M.trajectory_polynomials((0, 0, 1))]
    assert sympy.expand(x[0] ** 2 - x[1] ** 2 - x[2] ** 2 - x[3] ** 2) == 0


def test_planar_keeps_z_and_schoenflies_keeps_axis():
    P = rm.motions.planar()
    p = RNG.normal(size=(5, 3))
    for t in (-1.0, 0.5, 3.0):
        assert np.allclose(P.apply(p, t)[:, 2], p[:, 2])
    assert P.classify()["planar"]
    S = rm.motions.schoenflies()
    for t in (-1.0, 0.5, 3.0):
        R, _ = S.pose(t)
        assert np.allclose(R @ [0, 0, 1], [0, 0, 1])
    c = S.classify()
    assert c["schoenflies"] and np.allclose(np.abs(c["axis"]), [0, 0, 1])
    assert not rm.motions.twin_crank().classify()["schoenflies"]


def test_translations_do_not_rotate():
    for f, m in ((rm.motions.quadratic_translation, 2), (rm.motions.cubic_translation, 3),
                 (rm.motions.quartic_translation, 4)):
        M = f()
        assert (M.order, M.klass) == (m, 0)
        R, _ = M.pose(0.37)
        assert np.allclose(R, np.eye(3))


def test_twin_crank_is_roeschel_case_a():
    M = rm.motions.twin_crank()
    assert (M.order, M.klass) == (4, 2)
    # the rotation part is spherical of order 4 (no translation)
    S = rm.motions.spherical(d=[p.coeffs for p in M.d])
    assert S.order == 4


def test_float_input_gives_floats():
    M = rm.Motion(d=[[0.5, 1.0], [0.0], [0.0], [1.0]], v0=[1.0], v=[[0.1], [0.2, 1.0], [0.0]])
    assert not M.exact and (M.order, M.klass) == (2, 1)
    assert all(isinstance(c, float) for p in M.d for c in p.coeffs)


# --- bad input -------------------------------------------------------------------
def test_generic_class_too_large():
    with pytest.raises(ValueError, match=r"k=3 exceeds floor\(m/2\)=2 for order m=4"):
        rm.motions.generic(4, 3)


def test_broken_study_condition():
    with pytest.raises(ValueError, match="Study condition"):
        rm.Motion.from_dual_quaternion([[1], [0], [0], [0]], [[1], [0], [0], [0]])


def test_zero_rotation_part():
    with pytest.raises(ValueError, match="rotation part d is zero"):
        rm.Motion(d=[[0], [0], [0], [0]], v0=[1], v=[[0], [0], [0]])
    with pytest.raises(ValueError, match="primal part P is zero"):
        rm.Motion.from_dual_quaternion([[0], [0], [0], [0]], [[0], [1], [0], [0]])


@pytest.mark.parametrize("kw, msg", [
    (dict(d=[[float("nan")], [0], [0], [0]], v0=[1], v=[[0], [0], [0]]), "not finite"),
    (dict(d=[[1], [0], [0], [0]], v0=[float("inf")], v=[[0], [0], [0]]), "not finite"),
    (dict(d=[[1], [0], [0]], v0=[1], v=[[0], [0], [0]]), "expected 4 coefficient lists"),
    (dict(d=[[1], [0], [0], [[0]]], v0=[1], v=[[0], [0], [0]]), "nested or ragged"),
    (dict(d=[[1], [0], [0], [0]], v0=[0], v=[[0], [0], [0]]), "v0 is the zero polynomial"),
    (dict(d=[[1], [0], [0], [0]], v0=[1], v=[[0], [0]]), "expected 3 coefficient lists"),
    (dict(d=[[1], [0], [0], [0]], v0=[1], v=5), "expected a list of 3"),
])
def test_bad_coefficients(kw, msg):
    with pytest.raises(ValueError, match=msg):
        rm.Motion(**kw)


def test_from_matrix_rejects_non_motions():
    good = [[[1, 0, 1], [0], [0], [0]], [[0], [1, 0, -1], [0, -2], [0]],
            [[0], [0, 2], [1, 0, -1], [0]], [[0], [0], [0], [1, 0, 1]]]
    bad = [row[:] for row in good]
    bad[1] = [[0], [1, 0, -1], [0, -3], [0]]
    with pytest.raises(ValueError, match="not orthogonal"):
        rm.Motion.from_matrix(bad)
    refl = [row[:] for row in good]
    refl[3] = [[0], [0], [0], [-1, 0, -1]]
    with pytest.raises(ValueError, match="reflection"):
        rm.Motion.from_matrix(refl)
    row0 = [row[:] for row in good]
    row0[0] = [[1, 0, 1], [1], [0], [0]]
    with pytest.raises(ValueError, match="first row"):
        rm.Motion.from_matrix(row0)
    with pytest.raises(ValueError, match="4x4"):
        rm.Motion.from_matrix([[1, 2], [3, 4]])


def test_apply_bad_shapes():
    M = rm.motions.darboux()
    with pytest.raises(ValueError, match="shape"):
        M.apply(np.zeros((3, 2)), 0.0)
    with pytest.raises(ValueError, match="NaN"):
        M.apply([np.nan, 0, 0], 0.0)
    with pytest.raises(ValueError, match="NaN"):
        M.matrix(np.nan)
    with pytest.raises(ValueError, match="parameter values"):
        M.apply(np.zeros((3, 3)), np.zeros(4))


def test_overflowing_dual_quaternion_is_a_clear_error():
    """Regression (hypothesis): P, D near 1e154 square past the largest double; the
    result was an OverflowError from Fraction(inf), now a ValueError saying so."""
    with pytest.raises(ValueError, match="overflowed to inf"):
        rm.Motion.from_dual_quaternion([0, 0, 0, 9.480751908109177e+153],
                                       [0, 0, 9.480751908109176e+153, 0])
