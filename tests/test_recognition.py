"""Recognising a Bewegfläche: the converse of Folgerung 8 (seed 000 §5; issue 14).

Every Bewegfläche the project makes (the named families, generic(m, k), several profiles)
is recognised with the original order and class, also after a Möbius reparametrization
u -> (a u + b)/(c u + d) and a degree elevation in u (both built here from the Bernstein
form by hand, not by RationalMotion), in either parameter direction, and across the
C0 knots of a subdivided surface.  The recovered motion is checked against the original:
since the profile is the iso-curve at the start u0, the recovered pose at t must be
B(t) B(u0)^-1 of the original motion (compared as rotation matrix and translation).
Surfaces made by hand without RationalMotion (a surface of revolution, a translational
surface) are recognised with the order and class the theory gives.  Generic B-spline
surfaces, a loft-like blend of non-congruent sections and straight profiles are refused
with their measured deviation.
"""
import math
import re
import warnings

import numpy as np
import pytest

import RationalMotion as rm
from helpers import motion_families
from RationalMotion import profiles
from RationalMotion.sweep import StraightProfileWarning

RNG = np.random.default_rng(14)
TOL = 1e-9

PROFILES = {
    "circle": profiles.circle((3, 0, 0), 1, normal=(0, 1, 0)),
    "ellipse": profiles.ellipse((1, 2, 0), 2, 0.7, normal=(0, 0, 1)),
    "arc": profiles.arc((0.5, 0, 0), 0.7, 0.3, 2.5, normal=(0, 1, 1)),
    "bspline": profiles.bspline(3, [0, 0, 0, 0, 0.4, 1, 1, 1, 1],
                                RNG.normal(size=(5, 3)), RNG.uniform(0.5, 2, size=5)),
}

FAMILIES = motion_families(max_generic_order=6)


# ---------------------------------------------------------------------------
# independent routes
def pose(M, t):
    """(R, c) of the original motion from its dual quaternion (not from B(t))."""
    P, D = M.dual_quaternion()
    p = np.array([np.polynomial.polynomial.polyval(t, [float(x) for x in c]) for c in P])
    d = np.array([np.polynomial.polynomial.polyval(t, [float(x) for x in c]) for c in D])
    n2 = p @ p
    p0, pv = p[0], p[1:]
    R = ((p0 ** 2 - pv @ pv) * np.eye(3) + 2 * np.outer(pv, pv)
         + 2 * p0 * np.array([[0, -pv[2], pv[1]], [pv[2], 0, -pv[0]], [-pv[1], pv[0], 0]])) / n2
    # translation 2 Vec(D ~P) / |P|^2 (MATH.md §1)
    dv, d0 = d[1:], d[0]
    vec = -d0 * pv + p0 * dv - np.cross(dv, pv)
    return R, 2 * vec / n2


def check_against_original(rec, M, t_range, n=7):
    """The recovered pose at t is B(t) B(t0)^-1 of the original motion."""
    t0 = t_range[0]
    R0, c0 = pose(M, t0)
    for t in np.linspace(*t_range, n):
        R, c = pose(M, t)
        Rw, cw = R @ R0.T, c - R @ R0.T @ c0
        Rr, cr = rec.motion.pose(t)
        assert np.abs(Rr - Rw).max() < 1e-8
        assert np.abs(cr - cw).max() < 1e-8 * (1 + np.abs(cw).max())


def bernstein_matrix(n, s):
    return np.array([[math.comb(n, i) * x ** i * (1 - x) ** (n - i) for i in range(n + 1)]
                     for x in s])


def homogeneous_row_polynomial(S, i_span=0):
    """Homogeneous Bernstein coefficients (nu, nv, 4) of a single-span-in-u surface."""
    assert len(np.unique(S.knots_u)) == 2, "build the test surface with one u-span"
    return np.concatenate([S.weights[..., None], S.poles * S.weights[..., None]], axis=-1)


def moebius(S, a, b, c, d, new_range):
    """S(u) reparametrized by u = (a s + b)/(c s + d) on new_range, from its Bernstein form.

    The homogeneous surface (c s + d)^m H((a s + b)/(c s + d)) is a polynomial of degree
    m in s; its Bernstein coefficients are found by collocation at m + 1 points.
    """
    m = S.degree_u
    H = homogeneous_row_polynomial(S)
    (u0, u1), _ = S.domain
    s0, s1 = new_range
    phi = lambda s: (a * s + b) / (c * s + d)                      # noqa: E731
    assert abs(phi(s0) - u0) < 1e-12 and abs(phi(s1) - u1) < 1e-12
    ss = np.linspace(s0, s1, m + 1)
    x = (phi(ss) - u0) / (u1 - u0)
    vals = np.einsum("ai,ijk->ajk", bernstein_matrix(m, x), H) * ((c * ss + d) ** m)[:, None, None]
    coeffs = np.linalg.solve(bernstein_matrix(m, (ss - s0) / (s1 - s0)),
                             vals.reshape(m + 1, -1)).reshape(H.shape)
    assert np.all(coeffs[..., 0] > 0)
    knots = [s0] * (m + 1) + [s1] * (m + 1)
    return rm.NurbsSurface(m, S.degree_v, knots, S.knots_v, coeffs[..., 1:] / coeffs[..., :1],
                           coeffs[..., 0]), phi


def elevate_u(S):
    """Bernstein degree elevation in u (homogeneous, Q_i = i/(m+1) P_(i-1) + ... )."""
    m = S.degree_u
    H = homogeneous_row_polynomial(S)
    Q = np.zeros((m + 2,) + H.shape[1:])
    for i in range(m + 2):
        a = i / (m + 1)
        Q[i] = (a * H[i - 1] if i > 0 else 0) + ((1 - a) * H[i] if i <= m else 0)
    (u0, u1), _ = S.domain
    knots = [u0] * (m + 2) + [u1] * (m + 2)
    return rm.NurbsSurface(m + 1, S.degree_v, knots, S.knots_v, Q[..., 1:] / Q[..., :1],
                           Q[..., 0])


def single_span(M, profile, t_range):
    """A sub-range of t_range on which the sweep is one Bézier span in u."""
    lo, hi = t_range
    for _ in range(30):
        S = rm.sweep(M, profile, t_range=(lo, hi))
        if len(np.unique(S.knots_u)) == 2:
            return S, (lo, hi)
        hi = lo + 0.5 * (hi - lo)
    raise AssertionError("no single span")


def measured(err):
    m = re.search(r"measured deviation ([0-9.e+-]+)", str(err))
    assert m, f"the message states no measured deviation: {err}"
    return float(m.group(1))


# ---------------------------------------------------------------------------
@pytest.mark.parametrize("name,M,t_range", FAMILIES, ids=[f[0] for f in FAMILIES])
@pytest.mark.parametrize("pname", ["circle", "bspline"])
def test_every_family_is_recognised(name, M, t_range, pname):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StraightProfileWarning)
        S = rm.sweep(M, PROFILES[pname], t_range=t_range)
    rec = rm.recognize(S)
    assert rec.direction == "u"
    assert (rec.motion.order, rec.motion.klass) == (M.order, M.klass)
    assert rec.deviation <= TOL
    check_against_original(rec, M, t_range)
    # the profile is the iso-curve u = t0, exact: the moved original profile
    v = np.linspace(*PROFILES[pname].domain, 9)
    want = M.apply(PROFILES[pname].evaluate(v), t_range[0])
    assert np.abs(rec.profile.evaluate(v) - want).max() < 1e-12 * (1 + np.abs(want).max())


@pytest.mark.parametrize("pname", ["ellipse", "arc"])
@pytest.mark.parametrize("name", ["darboux", "roeschel_quartic", "twin_crank", "generic(5,2)"])
def test_planar_profiles(name, pname):
    """A planar profile leaves B_i free across its plane: rigidity decides it."""
    M, t_range = next((m, r) for n, m, r in FAMILIES if n == name)
    S = rm.sweep(M, PROFILES[pname], t_range=t_range)
    rec = rm.recognize(S)
    assert (rec.order, rec.klass) == (M.order, M.klass)
    check_against_original(rec, M, t_range)


def test_across_knots():
    """A subdivided sweep (C0 knots of multiplicity m in u) is one motion."""
    M = rm.motions.generic(4, 2, seed=3)
    S = rm.sweep(M, PROFILES["circle"], t_range=(-3, 3))
    vals, mults = np.unique(S.knots_u, return_counts=True)
    assert len(vals) > 2 and all(k == 4 for k in mults[1:-1])
    rec = rm.recognize(S)
    assert (rec.order, rec.klass) == (4, 2)
    check_against_original(rec, M, (-3, 3))


@pytest.mark.parametrize("name", ["darboux", "twin_crank", "spherical", "generic(4,1)",
                                  "generic(6,3)"])
def test_whole_motion_sweeps_in_pieces(name):
    """sweep(full=True): t = u on [-1, 1], t = 1/(2 - u) on [1, 3] - two pieces of one
    motion; the second is B(1/(2 - u)) B(1)^-1 (its profile is the iso-curve u = 1)."""
    M = next(m for n, m, r in FAMILIES if n == name)
    S = rm.sweep(M, PROFILES["circle"], full=True)
    rec = rm.recognize(S)
    assert (rec.order, rec.klass) == (M.order, M.klass)
    assert [r for r, _ in rec.pieces] == [(-1.0, 1.0), (1.0, 3.0)]
    check_against_original(rec.pieces[0][1], M, (-1, 1))
    second = rec.pieces[1][1]
    assert (second.order, second.klass) == (M.order, M.klass)
    R1, c1 = pose(M, 1.0)
    for u in (1.0, 1.5, 1.9, 2.0, 2.5, 3.0):
        t = 1 / (2 - u) if u != 2 else math.inf
        if math.isinf(t):
            continue
        R, c = pose(M, t)
        Rr, cr = second.motion.pose(u)
        assert np.abs(Rr - R @ R1.T).max() < 1e-8
        assert np.abs(cr - (c - R @ R1.T @ c1)).max() < 1e-8 * (1 + np.abs(c).max())


def _pose_matrix(angle, c):
    a = math.radians(angle)
    Rz = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
    Rx = np.array([[1, 0, 0], [0, math.cos(a / 2), -math.sin(a / 2)],
                   [0, math.sin(a / 2), math.cos(a / 2)]])
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = Rz @ Rx, c
    return M


@pytest.mark.parametrize("continuity", [1, 2])
def test_spline_motion_in_pieces(continuity):
    """A rational spline motion (rm.design.spline; interior knots of multiplicity m - r):
    one piece per span, each of the spline's order and class, each the spline's motion
    relative to its start (pose(t) pose(t_j)^-1, by 4x4 matrices)."""
    poses = [_pose_matrix(0, (0, 0, 0)), _pose_matrix(40, (1, 0.5, 0)),
             _pose_matrix(90, (2, 1, 1)), _pose_matrix(130, (3, 0, 1.5)),
             _pose_matrix(170, (4, -1, 1))]
    from RationalMotion import design
    Msp = design.spline(poses, continuity=continuity)
    S = rm.sweep(Msp, PROFILES["bspline"], t_range=Msp.t_range)
    vals, mults = np.unique(S.knots_u, return_counts=True)
    assert all(k == Msp.order - continuity for k in mults[1:-1])
    rec = rm.recognize(S)
    ranges = [r for r, _ in rec.pieces]
    assert np.allclose(np.array(ranges).ravel(),
                       np.repeat([float(t) for t in Msp.params], 2)[1:-1])
    for (t0, t1), piece in rec.pieces:
        assert (piece.order, piece.klass) == (Msp.order, Msp.klass)
        assert piece.deviation < TOL

        def H(t):
            R, c = Msp.pose(t)
            M = np.eye(4)
            M[:3, :3], M[:3, 3] = R, c
            return M
        for t in np.linspace(t0, t1, 4):
            want = H(t) @ np.linalg.inv(H(t0))
            R, c = piece.motion.pose(t)
            assert np.abs(R - want[:3, :3]).max() < 1e-8
            assert np.abs(c - want[:3, 3]).max() < 1e-8


@pytest.mark.parametrize("name", ["darboux", "cubic_darboux", "twin_crank", "roeschel_quartic",
                                  "generic(5,1)", "generic(6,3)"])
def test_after_moebius_reparametrization(name):
    M, t_range = next((m, r) for n, m, r in FAMILIES if n == name)
    S, (u0, u1) = single_span(M, PROFILES["bspline"], t_range)
    # u = (a s + b)/(c s + d) maps [0, 1] onto [u0, u1]: b/d = u0, (a + b)/(c + d) = u1
    c, d = 0.7, 1.0
    b = u0 * d
    a = u1 * (c + d) - b
    S2, phi = moebius(S, a, b, c, d, (0.0, 1.0))
    ss, vv = RNG.uniform(0, 1, 20), RNG.uniform(0, 1, 20)
    assert np.abs(S2.evaluate(ss, vv) - S.evaluate(phi(ss), vv)).max() < 1e-11   # same surface
    rec = rm.recognize(S2)
    assert (rec.order, rec.klass) == (M.order, M.klass)
    # the recovered motion is the original one, reparametrized: pose(s) = B(phi(s)) B(u0)^-1
    R0, c0 = pose(M, u0)
    for s in np.linspace(0, 1, 6):
        R, cc = pose(M, phi(s))
        Rr, cr = rec.motion.pose(s)
        assert np.abs(Rr - R @ R0.T).max() < 1e-8
        assert np.abs(cr - (cc - R @ R0.T @ c0)).max() < 1e-8 * (1 + np.abs(cc).max())


def test_degree_elevated_in_u_keeps_the_order():
    M = rm.motions.cubic_darboux()
    S, rng = single_span(M, PROFILES["circle"], (-1, 1.5))
    S2 = elevate_u(S)
    assert S2.degree_u == 4
    assert np.abs(S2.evaluate(0.3 * rng[0] + 0.7 * rng[1], 0.2) -
                  S.evaluate(0.3 * rng[0] + 0.7 * rng[1], 0.2)).max() < 1e-12
    rec = rm.recognize(S2)
    assert (rec.order, rec.klass) == (3, 1)


def test_motion_along_v():
    M, t_range = rm.motions.twin_crank(), (-2, 2)
    S = rm.sweep(M, PROFILES["bspline"], t_range=t_range)
    T = rm.NurbsSurface(S.degree_v, S.degree_u, S.knots_v, S.knots_u,
                        S.poles.transpose(1, 0, 2), S.weights.T)
    rec = rm.recognize(T)
    assert rec.direction == "v"
    assert (rec.order, rec.klass) == (4, 2)
    s, t = 0.37, 0.8
    assert np.abs(rec.motion.apply(rec.profile.evaluate(s), t) - T.evaluate(s, t)).max() < 1e-9


def test_hand_made_surface_of_revolution():
    """Torus patch from the rational quarter circle, written here: a rotation about a fixed
    axis, d = (1, 0, 0, t) up to the parametrization: order 2, class 1, planar."""
    r, R = 0.5, 2.0
    # quarter circle in the xz-plane around (R, 0, 0), weights (1, 1/sqrt2, 1)
    prof = [(R + r, 0, 0), (R + r, 0, r), (R, 0, r)]
    pw = [1, 1 / math.sqrt(2), 1]
    # rotation by 90 degrees about z: the same quarter-circle construction in (x, y)
    rot = [np.eye(3), None, np.array([[0, -1, 0], [1, 0, 0], [0, 0, 1]])]
    poles = np.zeros((3, 3, 3))
    weights = np.zeros((3, 3))
    for j, (p, w) in enumerate(zip(prof, pw)):
        p = np.array(p, float)
        poles[0, j] = p
        poles[2, j] = rot[2] @ p
        poles[1, j] = np.array([p[0], p[0], p[2]])        # the corner of the square
        weights[:, j] = [w, w / math.sqrt(2), w]
    S = rm.NurbsSurface(2, 2, [0, 0, 0, 1, 1, 1], [0, 0, 0, 1, 1, 1], poles, weights)
    rec = rm.recognize(S)
    assert (rec.order, rec.klass) == (2, 1)
    # a rotation about the z-axis: its points stay fixed, the quarter turn at u = 1
    for t in (0.2, 0.6, 1.0):
        assert np.abs(rec.motion.apply([0, 0, 5.0], t) - [0, 0, 5]).max() < 1e-9
        R, c = rec.motion.pose(t)
        assert np.abs(R[:, 2] - [0, 0, 1]).max() < 1e-9
    R, c = rec.motion.pose(1.0)
    assert np.abs(R - rot[2]).max() < 1e-9


def test_hand_made_translational_surface():
    """P_ij = a_i + b_j (weights 1): both families are congruent; class 0, order 3."""
    a = RNG.normal(size=(4, 3))
    b = RNG.normal(size=(3, 3))
    a[0] = 0
    poles = a[:, None, :] + b[None, :, :]
    S = rm.NurbsSurface(3, 2, [0] * 4 + [1] * 4, [0] * 3 + [1] * 3, poles)
    rec = rm.recognize(S)
    assert rec.direction == "u"
    assert (rec.order, rec.klass) == (3, 0)
    assert rec.motion.classify()["translation"]


# -- refusals -------------------------------------------------------------------------------
def test_generic_bspline_surface_is_refused():
    poles = RNG.normal(size=(5, 6, 3))
    S = rm.NurbsSurface(3, 3, [0, 0, 0, 0, 0.5, 1, 1, 1, 1], [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1],
                        poles, RNG.uniform(0.5, 2, size=(5, 6)))
    with pytest.raises(ValueError, match="not a Bewegfläche") as e:
        rm.recognize(S)
    assert measured(e.value) > 1e-3


def test_few_poles_is_refused_by_rigidity():
    """4 x 4 Bézier poles: every row is an affine image of the first (16 equations for 16
    unknowns), so only rigidity can refuse it."""
    poles = RNG.normal(size=(4, 4, 3))
    S = rm.NurbsSurface(3, 3, [0] * 4 + [1] * 4, [0] * 4 + [1] * 4, poles)
    with pytest.raises(ValueError, match="measured deviation") as e:
        rm.recognize(S)
    assert measured(e.value) > 1e-3


def test_blend_of_non_congruent_sections_is_refused():
    """A loft-like ruled blend of a circle and a larger ellipse (the same parametrization)."""
    c1 = profiles.circle((0, 0, 0), 1.0)
    c2 = profiles.ellipse((0.3, 0, 2), 2.0, 1.5)
    assert np.allclose(c1.knots, c2.knots)
    H = np.stack([c1.homogeneous_poles, c2.homogeneous_poles])
    S = rm.NurbsSurface(1, c1.degree, [0, 0, 1, 1], c1.knots, H[..., 1:] / H[..., :1], H[..., 0])
    with pytest.raises(ValueError, match="not a Bewegfläche") as e:
        rm.recognize(S)
    assert measured(e.value) > 1e-2
    assert "straight" in str(e.value)              # its v-lines are the rulings


def test_small_deformation_is_measured():
    """Moving one pole by 1e-6 of the size: refused at tol 1e-9, accepted at tol 1e-4."""
    S = rm.sweep(rm.motions.darboux(), PROFILES["bspline"], t_range=(0, 1))
    P = S.poles.copy()
    size = np.linalg.norm(P.reshape(-1, 3).max(axis=0) - P.reshape(-1, 3).min(axis=0))
    P[1, 2] += 1e-6 * size
    S2 = rm.NurbsSurface(S.degree_u, S.degree_v, S.knots_u, S.knots_v, P, S.weights)
    with pytest.raises(ValueError) as e:
        rm.recognize(S2)
    assert 1e-9 < measured(e.value) < 1e-5
    rec = rm.recognize(S2, tol=1e-4)
    assert 1e-9 < rec.deviation < 1e-4


def test_straight_profile_is_refused():
    M = rm.motions.darboux()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", StraightProfileWarning)
        S = rm.sweep(M, profiles.line((0.2, 0.1, 0.3), (1.0, -0.5, 0.8)), t_range=(0, 1))
    with pytest.raises(ValueError, match="Folgerung 8"):
        rm.recognize(S)


def test_bad_input():
    with pytest.raises(ValueError, match="NurbsSurface"):
        rm.recognize(PROFILES["circle"])
    S = rm.sweep(rm.motions.darboux(), PROFILES["circle"], t_range=(0, 1))
    for tol in (0, -1, float("nan"), "x"):
        with pytest.raises(ValueError, match="tol"):
            rm.recognize(S, tol=tol)


def test_docstring_examples():
    import doctest
    from RationalMotion import recognition
    res = doctest.testmod(recognition, extraglobs={"np": np})
    assert res.attempted > 0 and res.failed == 0
