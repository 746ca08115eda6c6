"""Quaternions, dual quaternions and Lemma 2 (seed 000, eqs. 3-7, 13)."""
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from RationalMotion.algebra.polynomial import Poly, poly_gcd
from RationalMotion.algebra.quaternion import (DualQuaternion, lemma2_rotation, qconj, qmul,
                                               qnorm2, rotation, rotation_matrix_scaled,
                                               translation)
from helpers import qmul_np

ints = st.integers(-20, 20)
quats = st.tuples(ints, ints, ints, ints)


def test_units():
    i, j, k = (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)
    assert qmul(i, j) == k and qmul(j, k) == i and qmul(k, i) == j
    assert qmul(i, i) == (-1, 0, 0, 0)
    assert qmul(j, i) == (0, 0, 0, -1)


@given(quats, quats, quats)
def test_product_is_associative_and_norm_multiplicative(a, b, c):
    assert qmul(qmul(a, b), c) == qmul(a, qmul(b, c))
    assert qnorm2(qmul(a, b)) == qnorm2(a) * qnorm2(b)
    assert np.allclose(qmul(a, b), qmul_np(np.array(a, float), np.array(b, float)))


@given(quats)
def test_scaled_rotation_is_orthogonal_exactly(d):
    if qnorm2(d) == 0:
        return
    U = rotation_matrix_scaled(d)
    xi = qnorm2(d)
    UUt = [[sum(U[i][k] * U[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
    assert UUt == [[xi * xi if i == j else 0 for j in range(3)] for i in range(3)]
    assert round(np.linalg.det(np.array(U, float)) / xi ** 3, 9) == 1
    # U x equals d x ~d computed with quaternion products
    x = (0, 1, -2, 3)
    img = qmul(qmul(d, x), qconj(d))
    assert list(img[1:]) == [sum(U[i][j] * x[j + 1] for j in range(3)) for i in range(3)]


def test_rotation_about_axis():
    R = rotation((0, 0, 1), np.pi / 2)
    U = np.array(rotation_matrix_scaled(R)) / qnorm2(R)
    assert np.allclose(U @ [1, 0, 0], [0, 1, 0])


def test_translation_and_split():
    # T(v) = 2 v0 + eps v moves the origin to v/v0 (eq. 5); map x -> 2 Vec(D ~P)/|P|^2
    T = translation((2, 2, 4, 6))
    P, D = np.array(T.primal, float), np.array(T.dual, float)
    assert np.allclose(2 * qmul_np(D, P * [1, -1, -1, -1])[1:] / (P @ P), [1, 2, 3])
    R = (1, 2, 0, 1)
    Q = T * DualQuaternion(R, (0, 0, 0, 0))
    assert Q.study_residual() == 0
    assert Q.rotation_part() == qmul((4, 0, 0, 0), R)
    tp = Q.translation_part()                     # Q ~P = |P|^2 (2 v0 + eps v) up to factor
    assert tp.primal[1:] == (0, 0, 0) and tp.dual[0] == 0
    assert [c / tp.primal[0] for c in tp.dual[1:]] == [Fraction(c, 4) for c in (2, 4, 6)]


@settings(max_examples=60)
@given(quats, st.tuples(ints, ints, ints), st.tuples(ints, ints, ints))
def test_lemma2_exact(d, a1, a2):
    """Congruent triangles (a1, 0, a2) -> (U a1, 0, U a2): the rotation is recovered."""
    if qnorm2(d) == 0 or np.linalg.matrix_rank(np.array([a1, a2], float)) < 2:
        return
    U = rotation_matrix_scaled(d)
    xi = qnorm2(d)
    b1 = tuple(Fraction(sum(U[i][j] * a1[j] for j in range(3)), xi) for i in range(3))
    b2 = tuple(Fraction(sum(U[i][j] * a2[j] for j in range(3)), xi) for i in range(3))
    R = lemma2_rotation(a1, a2, b1, b2)
    if R is None:       # b2 = -a2: use the other order
        R = lemma2_rotation(a2, a1, b2, b1)
    UR = rotation_matrix_scaled(R)
    xr = qnorm2(R)
    # same rotation: U_R / xi_R == U / xi, cross-multiplied exactly
    assert all(UR[i][j] * xi == U[i][j] * xr for i in range(3) for j in range(3))


def test_lemma2_paper_order_fails():
    """MATH.md: the paper's printed order (a2+b2) * [...] is wrong in this convention."""
    a1, a2 = (1, 0, 0), (0, 1, 0)
    d = (1, 1, 2, 3)
    U = np.array(rotation_matrix_scaled(d), float) / qnorm2(d)
    b1, b2 = U @ a1, U @ a2
    u = np.add(a2, b2)
    astar = 2 * (u @ a1) / (u @ u) * u - np.array(a1)
    br = np.concatenate([[np.linalg.det([astar, b1, b2])], ((b1 - astar) @ b1) * b2])
    R_ours = qmul_np(br, np.concatenate([[0], u]))
    R_paper = qmul_np(np.concatenate([[0], u]), br)
    rot = lambda R: np.array(rotation_matrix_scaled(tuple(R))) / (R @ R)
    assert np.allclose(rot(R_ours), U)
    assert not np.allclose(rot(R_paper), U)


def test_poly_gcd_and_division_exact():
    a = Poly([1, 0, 1]) * Poly([Fraction(-1, 3), 1])
    b = Poly([1, 0, 1]) * Poly([5, 2, 7])
    assert poly_gcd(a, b) == Poly([1, 0, 1])
    q, r = a.divmod(Poly([1, 0, 1]))
    assert q == Poly([Fraction(-1, 3), 1]) and r.is_zero


@pytest.mark.parametrize("bad, msg", [([float("nan")], "not finite"), ([1, [2]], "nested"),
                                      ([], "empty"), (["a"], "not a real number")])
def test_poly_bad_input(bad, msg):
    with pytest.raises(ValueError, match=msg):
        Poly(bad)
