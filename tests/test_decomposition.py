"""Splitting a motion (seed 000 §4, eq. 22; issue 14): spherical part + translation, and the
Darboux motion as a planar elliptic motion + a harmonic axial oscillation.

The references are independent of RationalMotion.decomposition: poses come from the dual
quaternion (rotation P x ~P / |P|^2, translation 2 Vec(D ~P) / |P|^2, MATH.md §1), the
rotation angle from the pose matrices, conics from a null vector of point data.
"""
import math

import numpy as np
import pytest

import RationalMotion as rm
from RationalMotion.decomposition import split, darboux_decomposition

RNG = np.random.default_rng(4)

FAMILIES = [(name, ctor()) for name, ctor in sorted(rm.motions.FAMILIES.items())
            if name != "generic"] + \
    [(f"generic({m},{k})", rm.motions.generic(m, k, seed=m + 7 * k))
     for m in range(1, 7) for k in range(m // 2 + 1)]
DARBOUX = [("darboux", rm.motions.darboux()),
           ("darboux(other)", rm.motions.darboux(v1=(1, -2, 3), v2=(0, 1, 1), v3=(2, 0, 5))),
           ("generic(2,1)", rm.motions.generic(2, 1, seed=5)),
           ("planar", rm.motions.planar())]


_DQ = {}


def dq_pose(M, t):
    if id(M) not in _DQ:
        P, D = M.dual_quaternion()
        _DQ[id(M)] = ([[float(x) for x in c] for c in P], [[float(x) for x in c] for c in D])
    P, D = _DQ[id(M)]
    pv = np.polynomial.polynomial.polyval
    p = np.array([pv(t, c) for c in P])
    d = np.array([pv(t, c) for c in D])
    n2 = p @ p
    p0, w = p[0], p[1:]
    R = ((p0 ** 2 - w @ w) * np.eye(3) + 2 * np.outer(w, w)
         + 2 * p0 * np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])) / n2
    vec = -d[0] * w + p0 * d[1:] - np.cross(d[1:], w)          # Vec(D ~P)
    return R, 2 * vec / n2


def t_range_of(M):
    """A range without real roots of v0* (the families' roots are outside [-0.5, 0.5]
    except cubic_darboux, root 2)."""
    return (-0.5, 0.5)


@pytest.mark.parametrize("name,M", FAMILIES, ids=[f[0] for f in FAMILIES])
def test_split_recomposes(name, M):
    rng = t_range_of(M)
    spherical, translation = split(M, rng)
    assert spherical.order == 2 * M.klass and spherical.klass == M.klass
    assert translation.domain == rng
    assert translation.degree <= M.order
    for t in np.linspace(*rng, 7):
        R, c = dq_pose(M, t)
        assert np.abs(translation.evaluate(t) - c).max() < 1e-12 * (1 + np.abs(c).max())
        assert np.abs(spherical.apply([0, 0, 0], t)).max() < 1e-13           # fixes the origin
        for p in RNG.normal(size=(3, 3)) * 3:
            want = M.apply(p, t)
            got = spherical.apply(p, t) + translation.evaluate(t)
            assert np.abs(got - want).max() <= 1e-12 * (1 + np.abs(want).max())
            assert np.abs(spherical.apply(p, t) - R @ p).max() < 1e-12 * (1 + np.abs(p).max())


def test_exact_motion_gives_exact_parts():
    M = rm.motions.roeschel_quartic()
    spherical, translation = split(M, (0, 1))
    assert spherical.exact
    assert translation.exact_homogeneous is not None
    from fractions import Fraction
    assert all(isinstance(x, (int, Fraction)) for h in translation.exact_homogeneous for x in h)


def test_split_refuses_a_range_through_infinity():
    M = rm.motions.cubic_darboux(root=2)          # v0* = t - 2: the origin passes infinity
    with pytest.raises(ValueError, match="split"):
        split(M, (1, 3))
    with pytest.raises(ValueError, match="rm.Motion"):
        split("darboux", (0, 1))


def test_split_method_on_motion():
    if not hasattr(rm.Motion, "split"):
        pytest.fail("Motion.split is missing")
    M = rm.motions.twin_crank()
    s, c = M.split((0, 1))
    p = np.array([0.3, -1, 2])
    assert np.abs(M.apply(p, 0.4) - s.apply(p, 0.4) - c.evaluate(0.4)).max() < 1e-12


# -- the Darboux motion --------------------------------------------------------------------
def signed_angle(R, axis):
    return math.atan2(0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0],
                                      R[1, 0] - R[0, 1]]) @ axis, 0.5 * (np.trace(R) - 1))


@pytest.mark.parametrize("name,M", DARBOUX, ids=[d[0] for d in DARBOUX])
def test_darboux_decomposition(name, M):
    D = darboux_decomposition(M)
    a = D.axis
    assert abs(np.linalg.norm(a) - 1) < 1e-15
    ts = np.concatenate([np.linspace(-3, 3, 13), [-40, 25]])
    R0, _ = dq_pose(M, 0.0)
    rows = []
    for t in ts:
        R, c = dq_pose(M, t)
        assert np.abs(R @ R0.T @ a - a).max() < 1e-12       # a fixed rotation axis
        for p in RNG.normal(size=(2, 3)):
            want = M.apply(p, t)
            x = D.planar.apply(p, t)
            assert abs((x - R @ p) @ a) < 1e-12 * (1 + np.abs(p).max())  # no axial motion
            got = D.oscillation.apply(x, t)
            assert np.abs(got - want).max() < 1e-12 * (1 + np.abs(want).max())
        z = c @ a
        assert abs(D.axial(t) - z) < 1e-12 * (1 + abs(z))
        psi = signed_angle(R @ R0.T, a)
        rows.append([1.0, math.cos(psi), math.sin(psi), z])
    # harmonic: z is an affine function of (cos psi, sin psi), psi the angle from the poses
    s = np.linalg.svd(np.array(rows), compute_uv=False)
    assert s[-1] < 1e-12 * s[0]
    # over a whole revolution z runs through offset +- amplitude
    dense = np.concatenate([np.linspace(-200, 200, 40001), [1e6, -1e6]])
    P, Dd = _DQ[id(M)]
    pv = np.polynomial.polynomial.polyval
    p = np.array([pv(dense, c) for c in P])
    d = np.array([pv(dense, c) for c in Dd])
    vec = -d[0] * p[1:] + p[0] * d[1:] - np.cross(d[1:].T, p[1:].T).T    # Vec(D ~P)
    z = (2 * vec / (p * p).sum(axis=0)).T @ a
    assert abs(0.5 * (z.max() - z.min()) - D.amplitude) < 1e-6 * (1 + D.amplitude)
    assert abs(0.5 * (z.max() + z.min()) - D.offset) < 1e-6 * (1 + D.amplitude)


@pytest.mark.parametrize("name,M", DARBOUX[:3], ids=[d[0] for d in DARBOUX[:3]])
def test_planar_part_is_elliptic(name, M):
    """Trajectories of the planar part are ellipses in planes orthogonal to the axis."""
    D = darboux_decomposition(M)
    a = D.axis
    e1 = np.cross(a, [1, 0, 0] if abs(a[0]) < 0.9 else [0, 1, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(a, e1)
    ts = np.linspace(-4, 4, 15)
    for p in RNG.normal(size=(3, 3)):
        X = np.array([D.planar.apply(p, t) for t in ts])
        assert np.ptp(X @ a) < 1e-12 * (1 + np.abs(X).max())
        x, y = X @ e1, X @ e2
        A = np.column_stack([x * x, x * y, y * y, x, y, np.ones_like(x)])
        _, s, vt = np.linalg.svd(A)
        assert s[-1] < 1e-10 * s[0]
        ca, cb, cc = vt[-1][:3]
        assert cb * cb - 4 * ca * cc < 0                      # an ellipse


def test_darboux_decomposition_refuses_other_classes():
    with pytest.raises(ValueError, match="order 2 and class 1"):
        darboux_decomposition(rm.motions.twin_crank())


def test_docstring_examples():
    import doctest
    from RationalMotion import decomposition
    res = doctest.testmod(decomposition, extraglobs={"np": np})
    assert res.attempted > 0 and res.failed == 0
