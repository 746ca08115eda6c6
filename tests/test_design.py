"""Motion design (MATH.md §6): rational motions and spline motions through poses.

Every check goes through an independent route: poses are compared as Cartesian
matrices built here from quaternions (Rodrigues / the textbook quaternion
matrix), derivatives by Poly differentiation of the pieces or finite
differences, continuity through the NURBS knot vector, validity by sampling
``B00`` on a dense grid.
"""
import math
from fractions import Fraction as F

import numpy as np
import pytest

import RationalMotion as rm
from RationalMotion import design
from RationalMotion.algebra.polynomial import Poly
from RationalMotion.nurbs import NurbsCurve, knots_with_multiplicities


# -- independent references ---------------------------------------------------------
def quat_matrix(q):
    """The textbook rotation matrix of the unit quaternion q (scalar first)."""
    w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def axis_angle(axis, ang):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(ang) * K + (1 - math.cos(ang)) * K @ K


def cart(R, c):
    M = np.eye(4)
    M[:3, :3] = R
    M[:3, 3] = c
    return M


def circle(r):
    """The exact rational quadratic circle (9 poles), built here."""
    s = math.sqrt(0.5)
    P = [(r, 0, 0), (r, r, 0), (0, r, 0), (-r, r, 0), (-r, 0, 0), (-r, -r, 0), (0, -r, 0),
         (r, -r, 0), (r, 0, 0)]
    return NurbsCurve(2, [0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1], P,
                      [1, s, 1, s, 1, s, 1, s, 1])


def pose_error(motion, mats, params, size):
    """Largest rotation-matrix and translation/size deviation at the poses."""
    e = 0.0
    for A, t in zip(mats, params):
        R, tr = motion.pose(float(t))
        e = max(e, np.abs(R - A[:3, :3]).max(), np.abs(tr - A[:3, 3]).max() / size)
    return e


def random_poses(rng, n, size=5.0, big_turns=False, near_equal=False):
    mats = []
    R = quat_matrix(rng.normal(size=4))
    c = rng.normal(size=3) * size
    for i in range(n):
        mats.append(cart(R, c))
        if near_equal and i == n // 2:
            ang, step = 1e-7, 1e-7 * size
        elif big_turns and i % 2 == 0:
            ang, step = rng.uniform(170, 179.5) * math.pi / 180, size
        else:
            ang, step = rng.uniform(0.2, 2.5), size
        R = axis_angle(rng.normal(size=3), ang) @ R
        c = c + rng.normal(size=3) / math.sqrt(3) * step
    return mats


# -- interpolate ------------------------------------------------------------------------
@pytest.mark.parametrize("n", [2, 3, 4, 5, 6, 7])
@pytest.mark.parametrize("kind", ["plain", "big_turns", "near_equal"])
def test_interpolate_hits_poses(n, kind):
    rng = np.random.default_rng(100 + n)
    mats = random_poses(rng, n, big_turns=kind == "big_turns",
                        near_equal=kind == "near_equal" and n >= 3)
    M = design.interpolate(mats)
    assert isinstance(M, rm.Motion)
    kmin = design._min_class(n)
    assert kmin == math.ceil((3 * n - 3) / 4)
    # the smallest class, or one more where it reaches a pose only with |d(t_i)|^2 tiny
    assert kmin <= M.klass <= kmin + 2
    if kind == "plain" and n <= 5:
        assert M.klass == kmin
    assert M.order == max(2 * M.klass, n - 1)
    size = max(np.linalg.norm(A[:3, 3]) for A in mats)
    assert pose_error(M, mats, M.params, size) <= 1e-10
    t = np.linspace(*M.t_range, 400)
    assert np.all(M.matrix(t)[:, 0, 0] > 0) or np.all(M.matrix(t)[:, 0, 0] < 0)


def test_interpolate_forms_of_pose():
    """Matrix, (quaternion, translation) pair and Pose give the same motion."""
    q = (1, 2, -1, 3)
    c = (1, 0, 2)
    R = quat_matrix(q)
    a = design.interpolate([np.eye(4), cart(R, c)], params=[0, 1])
    b = design.interpolate([((1, 0, 0, 0), (0, 0, 0)), (q, c)], params=[0, 1])
    p = design.interpolate([design.Pose((1, 0, 0, 0)), design.Pose(q, c)], params=[0, 1])
    for M in (a, b, p):
        R1, t1 = M.pose(1)
        assert np.allclose(R1, R, atol=1e-14) and np.allclose(t1, c, atol=1e-14)
        # N = 2: class 1 (a Darboux-type motion), order 2, lerp of the quaternions
        assert (M.order, M.klass) == (2, 1)
    assert b.exact and p.exact                 # exact pair input stays exact


def test_interpolate_exact_matrix_input():
    """Integer rotation matrices (quarter turns) stay exact: poses hit exactly."""
    mats = [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
            [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 0], [0, 0, 0, 1]],
            [[0, 0, 1, 3], [1, 0, 0, 0], [0, 1, 0, F(1, 2)], [0, 0, 0, 1]],
            [[-1, 0, 0, 0], [0, 1, 0, 1], [0, 0, -1, 1], [0, 0, 0, 1]]]
    ts = [-1, F(-1, 3), F(1, 3), 1]
    M = design.interpolate(mats, params=ts)
    assert M.exact
    for A, t in zip(mats, ts):
        B = M.matrix(F(t), exact=True)
        for i in range(3):
            for j in range(3):
                assert B[i + 1, j + 1] / B[0, 0] == A[i][j]
            assert B[i + 1, 0] / B[0, 0] == A[i][3]


def _poses_of(M, ts):
    out = []
    for t in ts:
        B = M.matrix(F(t), exact=True)
        w = B[0, 0]
        out.append([[B[i + 1, j + 1] / w for j in range(3)] + [B[i + 1, 0] / w]
                    for i in range(3)] + [[0, 0, 0, 1]])
    return out


def _scalar_multiple(a, b):
    """The constant c with a = c b for lists of Polys, or None."""
    c = None
    for p, q in zip(a, b):
        pc, qc = list(p.coeffs), list(q.coeffs)
        n = max(len(pc), len(qc))
        pc += [0] * (n - len(pc))
        qc += [0] * (n - len(qc))
        for x, y in zip(pc, qc):
            if y == 0:
                if x != 0:
                    return None
                continue
            r = F(x) / F(y)
            if c is None:
                c = r
            elif r != c:
                return None
    return c


def test_reproduction_exact():
    """generic(6, 3) at 5 parameters (unique rotation problem) gives its d back exactly;
    at 7 parameters (deg v = 6 allowed) the whole B(t); a class-3 motion with deg v = 4
    comes back whole from 5 parameters."""
    G = rm.motions.generic(6, 3, seed=2)
    ts5 = [F(-1), F(-1, 2), F(0), F(1, 3), F(1)]
    M = design.interpolate(_poses_of(G, ts5), params=ts5)
    assert M.exact and M.klass == 3
    assert _scalar_multiple(M.d, G.d) is not None
    ts7 = [F(-1), F(-2, 3), F(-1, 3), F(0), F(1, 4), F(1, 2), F(1)]
    M7 = design.interpolate(_poses_of(G, ts7), params=ts7)
    BM = [p for r in M7.matrix_polynomials() for p in r]
    BG = [p for r in G.matrix_polynomials() for p in r]
    assert _scalar_multiple(BM, BG) is not None
    H = rm.Motion(d=G.coefficients()["d"], v0=[1],
                  v=[[1, 2, 0, -1, 3], [0, 1, 1, 0, 2], [2, 0, -3, 1, 1]])
    M5 = design.interpolate(_poses_of(H, ts5), params=ts5)
    BM = [p for r in M5.matrix_polynomials() for p in r]
    BH = [p for r in H.matrix_polynomials() for p in r]
    assert _scalar_multiple(BM, BH) is not None


def test_special_poses_lower_class():
    """Poses sampled from a Darboux motion (class 1) need only class 1."""
    D = rm.motions.darboux()
    ts = [F(-1), F(0), F(1, 2), F(1)]
    M = design.interpolate(_poses_of(D, ts), params=ts)
    assert M.klass == 1


def test_interpolate_class_and_order_options():
    rng = np.random.default_rng(5)
    mats = random_poses(rng, 5)
    with pytest.raises(ValueError, match=r"class 2 reaches at most 3 general poses; 5 poses "
                                         r"need class >= 3"):
        design.interpolate(mats, klass=2)
    M = design.interpolate(mats, klass=4)          # spare freedom -> fairness
    assert M.klass == 4
    assert pose_error(M, mats, M.params, 5) <= 1e-10
    with pytest.raises(ValueError, match="order"):
        design.interpolate(mats, order=3)
    M = design.interpolate(mats, order=8)
    assert M.order == 8 and pose_error(M, mats, M.params, 5) <= 1e-10


@pytest.mark.parametrize("bad, match", [
    ([np.eye(4)], "at least 2 poses"),
    ([np.eye(4), np.diag([1, 1, 2, 1])], "not orthogonal"),
    ([np.eye(4), np.diag([1, 1, -1, 1])], "reflection"),
    ([np.eye(4), np.array([[1, 0, 0, np.nan], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])],
     "NaN"),
    ([np.eye(4), np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]])],
     "last row"),
    ([np.eye(4), ((0, 0, 0, 0), (1, 0, 0))], "quaternion is zero"),
    ([np.eye(4), "pose"], "expected a 4x4 matrix"),
])
def test_bad_poses(bad, match):
    for f in (design.interpolate, design.spline):
        with pytest.raises(ValueError, match=match):
            f(bad)


def test_bad_params():
    mats = [np.eye(4), cart(np.eye(3), (1, 0, 0)), cart(np.eye(3), (2, 0, 0))]
    for f in (design.interpolate, design.spline):
        with pytest.raises(ValueError, match="repeated"):
            f(mats, params=[0, 1, 1])
        with pytest.raises(ValueError, match="not increasing"):
            f(mats, params=[0, 2, 1])
        with pytest.raises(ValueError, match="3 parameters"):
            f(mats, params=[0, 1])
        with pytest.raises(ValueError, match="finite"):
            f(mats, params=[0, 1, float("nan")])


def test_default_params():
    """Accumulated angle + distance / model size, scaled to the range."""
    q = (math.cos(0.25), 0, 0, math.sin(0.25))          # 0.5 rad about z
    poses = [((1, 0, 0, 0), (0, 0, 0)), (q, (0, 0, 0)), (q, (2, 0, 0))]
    t = design.default_params(poses)
    size = np.max(np.linalg.norm(np.array([[0, 0, 0], [0, 0, 0], [2, 0, 0]]) -
                                 np.array([2 / 3, 0, 0]), axis=1))
    steps = np.array([0.5, 2 / size])
    assert np.allclose(t, np.concatenate([[0], np.cumsum(steps)]) / steps.sum())


# -- spline -----------------------------------------------------------------------------
@pytest.mark.parametrize("n", [2, 3, 4, 7, 20, 50])
def test_spline_hits_poses(n):
    rng = np.random.default_rng(200 + n)
    for kind in ("plain", "big_turns", "near_equal"):
        mats = random_poses(rng, n, big_turns=kind == "big_turns",
                            near_equal=kind == "near_equal" and n >= 3)
        S = design.spline(mats)
        assert (S.order, S.klass, S.continuity) == (6, 3, 2)
        assert len(S.pieces if n <= 7 else S.params[1:]) == n - 1
        size = max(np.linalg.norm(A[:3, 3]) for A in mats)
        assert pose_error(S, mats, S.params, size) <= 1e-10, kind


def _true_motion(kind):
    """A smooth non-rational motion t -> (R(t), c(t)), t in [0, 1]."""
    if kind == "screw":
        return lambda t: (axis_angle((0, 0, 1), 4 * math.pi * t),
                          np.array([0.0, 0.0, 2.0 * t]))
    return lambda t: (axis_angle((0, 0, 1), 3 * t) @ axis_angle((1, 0, 0), 0.6 * math.sin(5 * t)),
                      np.array([math.cos(3 * t), math.sin(6 * t), 0.4 * math.sin(2 * t)]))


@pytest.mark.parametrize("kind", ["screw", "sinusoidal"])
def test_spline_convergence(kind, capsys):
    """continuity=2: the deviation between keyframes falls >= 8x per doubling."""
    f = _true_motion(kind)
    pts = np.array([[1.0, 0, 0], [0, 1.0, 0.5], [0.3, -0.2, 1.0]])
    errs = []
    for n in (8, 16, 32):
        ts = np.linspace(0, 1, n)
        mats = [cart(*f(t)) for t in ts]
        S = design.spline(mats, params=ts)
        tm = np.linspace(0, 1, 20 * n)
        e = 0.0
        for t in tm:
            R, c = f(t)
            e = max(e, np.abs(S.apply(pts, t) - (pts @ R.T + c)).max())
        errs.append(e)
    orders = [math.log2(errs[i] / errs[i + 1]) for i in range(2)]
    with capsys.disabled():
        print(f"\n  convergence {kind}: errors {['%.2e' % e for e in errs]}, "
              f"measured orders {['%.2f' % o for o in orders]}")
    assert errs[0] / errs[1] >= 8 and errs[1] / errs[2] >= 8


def _cartesian_derivs(M, point, s, order):
    """Cartesian derivatives d^j/ds^j of the trajectory of point under the Motion M."""
    H = M.trajectory_polynomials(point)
    out = []
    x = [H[i] for i in range(4)]
    # quotient rule by repeated differentiation of x_i = H_i / H_0 (as Poly pairs)
    num = [(x[i], x[0], 1) for i in (1, 2, 3)]          # N / D^e
    for j in range(order + 1):
        out.append(np.array([float(n(s)) / float(d(s)) ** e for n, d, e in num]))
        num = [(n.deriv() * d - n * d.deriv() * e, d, e + 1) for n, d, e in num]
    return out


@pytest.mark.parametrize("r", [0, 1, 2, 3])
def test_spline_continuity(r):
    """Trajectory derivatives agree up to order r at the joints; the Bewegfläche is one
    NURBS with interior knots of multiplicity m - r and is B(t) p exactly."""
    rng = np.random.default_rng(7 + r)
    mats = random_poses(rng, 6)
    S = design.spline(mats, continuity=r)
    assert S.klass == r + 1 and S.order == 2 * r + 2
    pieces = S.pieces
    p = [0.4, -0.3, 0.8]
    for (a0, a1, A), (b0, b1, B) in zip(pieces[:-1], pieces[1:]):
        da = _cartesian_derivs(A, p, 1, r + 1)
        db = _cartesian_derivs(B, p, 0, r + 1)
        ha, hb = float(a1 - a0), float(b1 - b0)
        for j in range(r + 1):
            ga, gb = da[j] / ha ** j, db[j] / hb ** j
            assert np.allclose(ga, gb, rtol=1e-8, atol=1e-8 * max(1, np.abs(ga).max())), j
    surf = rm.sweep(S, circle(0.3))
    vals, mults = knots_with_multiplicities(surf.knots_u)
    assert mults[1:-1] and all(m_ == S.order - r for m_ in mults[1:-1])
    assert mults[0] == mults[-1] == S.order + 1
    tt = np.linspace(0, 1, 41)
    for v in np.linspace(0, 1, 7):
        x = circle(0.3).evaluate(v)
        assert np.abs(surf.evaluate(tt, np.full_like(tt, v)) - S.apply(x, tt)).max() <= 1e-12


def test_spline_trajectory_nurbs():
    rng = np.random.default_rng(3)
    S = design.spline(random_poses(rng, 5))
    c = S.trajectory([1, 2, 3])
    tt = np.linspace(0, 1, 50)
    assert np.abs(c.evaluate(tt) - S.apply([1, 2, 3], tt)).max() <= 1e-12
    assert c.degree == 6


def test_spline_closed():
    """closed=True returns to the first pose with C^2 at the closing joint."""
    rng = np.random.default_rng(9)
    mats = random_poses(rng, 5)
    S = design.spline(mats, closed=True)
    assert len(S.params) == 6
    size = max(np.linalg.norm(A[:3, 3]) for A in mats)
    assert pose_error(S, mats + [mats[0]], S.params, size) <= 1e-10
    pieces = S.pieces
    p = [0.2, 0.5, -0.1]
    (a0, a1, A), (b0, b1, B) = pieces[-1], pieces[0]
    da = _cartesian_derivs(A, p, 1, 2)
    db = _cartesian_derivs(B, p, 0, 2)
    for j in range(3):
        assert np.allclose(da[j] / float(a1 - a0) ** j, db[j] / float(b1 - b0) ** j,
                           rtol=1e-8, atol=1e-8)
    # the periodic motion wraps around
    assert np.allclose(S.apply(p, 0.25), S.apply(p, 1.25), atol=1e-13)


def test_spline_exact():
    mats = [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
            [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 0], [0, 0, 0, 1]],
            [[0, 0, 1, 3], [1, 0, 0, 0], [0, 1, 0, F(1, 2)], [0, 0, 0, 1]],
            [[-1, 0, 0, 0], [0, 1, 0, 1], [0, 0, -1, 1], [0, 0, 0, 1]]]
    S = design.spline(mats, params=[0, F(1, 3), F(2, 3), 1])
    assert S.exact
    m, knots, B = S.bspline_matrices()
    assert all(isinstance(x, (int, F)) for Bi in B for row in Bi for x in row)
    _, _, M = S.pieces[1]
    Bt = M.matrix(1, exact=True)                  # pose 2 exactly, at the end of piece 1
    for i in range(3):
        for j in range(3):
            assert Bt[i + 1, j + 1] / Bt[0, 0] == mats[2][i][j]
        assert Bt[i + 1, 0] / Bt[0, 0] == mats[2][i][3]


def test_spline_options_and_errors():
    rng = np.random.default_rng(4)
    mats = random_poses(rng, 4)
    with pytest.raises(ValueError, match="degree"):
        design.spline(mats, degree=2, continuity=2)
    with pytest.raises(ValueError, match="continuity"):
        design.spline(mats, continuity=-1)
    S = design.spline(mats, degree=4, continuity=2)
    assert (S.order, S.klass) == (8, 4)
    assert pose_error(S, mats, S.params, 5) <= 1e-10
    with pytest.raises(ValueError, match="t_range"):
        S.matrix(1.5)
    with pytest.raises(ValueError, match="full=True"):
        rm.sweep(S, circle(1), full=True)
    assert S.points_at_infinity() == []


def test_hermite_velocities():
    """Angular and linear end velocities, checked by finite differences."""
    q1 = (math.cos(0.6), 0.3, -0.5, math.sin(0.6))
    w0, u0, w1, u1 = (0, 0, 1.5), (1, 0, 0), (0.3, -0.2, 1), (0, 2, 0.5)
    M = design.hermite(np.eye(4), (q1, (2, 1, 0)), (w0, u0), (w1, u1))
    assert (M.order, M.klass) == (6, 3)
    R1, c1 = M.pose(1)
    assert np.allclose(R1, quat_matrix(q1), atol=1e-14) and np.allclose(c1, (2, 1, 0))
    h = 1e-6
    for t, w, u in ((0, w0, u0), (1, w1, u1)):
        Rp, cp = M.pose(t + h)
        Rm, cm = M.pose(t - h)
        R, _ = M.pose(t)
        Om = (Rp - Rm) / (2 * h) @ R.T
        om = np.array([Om[2, 1], Om[0, 2], Om[1, 0]])
        assert np.allclose(om, w, atol=1e-6)
        assert np.allclose((cp - cm) / (2 * h), u, atol=1e-6)
        wv, uv = design.velocity(M, t)
        assert np.allclose(wv, w, atol=1e-10) and np.allclose(uv, u, atol=1e-10)


def test_spline_end_velocities_join():
    """A spline clamped to the end velocities of another motion joins it C^1."""
    rng = np.random.default_rng(12)
    A = design.spline(random_poses(rng, 4))
    w, u = design.velocity(A, 1)
    R, c = A.pose(1)
    mats = [cart(R, c)] + random_poses(rng, 3)
    B = design.spline(mats, end_velocities=((w, u), ((0, 0, 0), (0, 0, 0))))
    wb, ub = design.velocity(B, 0)
    assert np.allclose(wb, w, atol=1e-9) and np.allclose(ub, u, atol=1e-9)
    with pytest.raises(ValueError, match="no solution"):
        design.spline(mats, continuity=1, end_velocities=((w, u), (w, u)))


def test_validity_random_sets():
    """1000 random pose sets: xi > 0 on the range (sampled B00 > 0) or the documented
    ValueError naming two poses and the fix."""
    rng = np.random.default_rng(2024)
    ok = err = 0
    for i in range(1000):
        n = 3 + i % 2
        mats = random_poses(rng, n, big_turns=i % 2 == 0)
        try:
            S = design.spline(mats)
        except ValueError as e:
            assert "between poses" in str(e) and "add a pose between" in str(e)
            err += 1
            continue
        w = S.matrix(np.linspace(*S.t_range, 61))[:, 0, 0]
        assert np.all(w > 0)
        ok += 1
    assert ok > 900
    for i in range(40):
        mats = random_poses(rng, 2 + i % 4, big_turns=i % 2 == 0)
        try:
            M = design.interpolate(mats)
        except ValueError as e:
            assert "between poses" in str(e) and "add a pose between" in str(e)
            continue
        w = M.matrix(np.linspace(*M.t_range, 101))[:, 0, 0]
        assert np.all(w > 0) or np.all(w < 0)
        assert M.v0.degree == 0


def test_halfturn_error_message():
    """A rotation part forced through zero is refused with the poses named."""
    mats = [np.eye(4), cart(axis_angle((0, 0, 1), math.pi), (0, 0, 0)),
            cart(axis_angle((0, 0, 1), 2 * math.pi - 1e-9), (0, 0, 0))]
    # q0 = 1, q1 = k, q2 ~ -1 aligned to q1: lerp-like paths stay valid; the check itself:
    ok, where = design._positive_on([1.0, -1.0, 1.0])
    assert not ok
    err = design._halfturn_error(3, 4, "vanishes")
    assert "poses 3 and 4" in str(err) and "add a pose between them" not in str(err)
    assert "add a pose between poses 3 and 4" in str(err)
    S = design.spline(mats)
    assert np.all(S.matrix(np.linspace(0, 1, 200))[:, 0, 0] > 0)
