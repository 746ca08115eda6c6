"""Screw motions (MATH.md §7): class-1 rational spline motions with a certified axial error.

The references are independent of the construction: the true helix tube
(distance to the helix curve found by Newton's method), Rodrigues rotations,
and the rotation angle read back from the motion's matrices with atan2.
"""
import math
import warnings

import numpy as np
import pytest

import RationalMotion as rm
from RationalMotion import design
from RationalMotion.nurbs import NurbsCurve, knots_with_multiplicities
from RationalMotion.screw import AxisCrossingWarning, ScrewMotion, segment_table

R_HELIX, PITCH = 5.0, 2.0


def circle(center, e1, e2, r):
    """Exact rational quadratic circle (9 poles) in the plane of e1, e2 (unit, orthogonal)."""
    c, e1, e2 = (np.asarray(x, float) for x in (center, e1, e2))
    s = math.sqrt(0.5)
    dirs = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0)]
    P = [c + r * (a * e1 + b * e2) for a, b in dirs]
    return NurbsCurve(2, [0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1], P,
                      [1, s, 1, s, 1, s, 1, s, 1])


def tube_profile(r, pitch=PITCH):
    """The circle of radius r normal to the helix (R cos, R sin, h theta/2pi) at theta=0."""
    T = np.array([0.0, R_HELIX, pitch / (2 * math.pi)])
    T /= np.linalg.norm(T)
    e1 = np.array([1.0, 0, 0])
    return circle((R_HELIX, 0, 0), e1, np.cross(T, e1), r)


def helix_distance(X, pitch=PITCH):
    """Distance of points X (N, 3) to the helix curve (Newton on (H - x).H' = 0)."""
    c = pitch / (2 * math.pi)
    ang = np.arctan2(X[:, 1], X[:, 0])
    th = ang + 2 * math.pi * np.round((X[:, 2] / c - ang) / (2 * math.pi))
    for _ in range(12):
        H = np.stack([R_HELIX * np.cos(th), R_HELIX * np.sin(th), c * th], axis=1)
        H1 = np.stack([-R_HELIX * np.sin(th), R_HELIX * np.cos(th), np.full_like(th, c)], 1)
        H2 = np.stack([-R_HELIX * np.cos(th), -R_HELIX * np.sin(th), np.zeros_like(th)], 1)
        g = ((H - X) * H1).sum(1)
        dg = (H1 * H1).sum(1) + ((H - X) * H2).sum(1)
        th = th - g / dg
    H = np.stack([R_HELIX * np.cos(th), R_HELIX * np.sin(th), c * th], axis=1)
    return np.linalg.norm(X - H, axis=1)


def rodrigues(n, ang):
    n = np.asarray(n, float) / np.linalg.norm(n)
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + math.sin(ang) * K + (1 - math.cos(ang)) * K @ K


def surface_samples(surf, breaks, per_segment, nv=8, limit=40000):
    u = []
    for a, b in zip(breaks[:-1], breaks[1:]):
        u += list(np.linspace(a, b, per_segment + 2)[1:-1])
    u = np.array(u)
    if len(u) * nv > limit:
        u = u[np.random.default_rng(0).choice(len(u), limit // nv, replace=False)]
    v = np.linspace(0, 1, nv, endpoint=False) + 0.05
    U, V = np.meshgrid(u, v)
    return surf.evaluate(U.ravel(), V.ravel())


@pytest.mark.parametrize("turns", [1, 10, 100])
@pytest.mark.parametrize("rel", [1e-6, 1e-9, 1e-12])
def test_tube_deviation(turns, rel):
    """Surface samples lie within tol of the true helix tube (r = 0.5, tol = rel * r)."""
    r = 0.5
    tol = rel * r
    S = rm.motions.screw(PITCH, turns=turns, tol=tol)
    assert isinstance(S, ScrewMotion) and S.klass == 1
    assert S.max_axial_error < tol
    prof = tube_profile(r)
    surf = rm.sweep(S, prof)
    assert isinstance(surf, rm.NurbsSurface)                       # one surface
    vals, mults = knots_with_multiplicities(surf.knots_u)
    assert len(vals) == S.segments + 1
    assert all(m == S.order for m in mults[1:-1])
    assert surf.poles.shape[:2] == (S.segments * S.order + 1, 9)
    X = surface_samples(surf, [float(b) for b in S.params], 6)
    dev = np.abs(helix_distance(X) - r)
    assert dev.max() <= tol, (dev.max(), tol)


@pytest.mark.parametrize("turns", [1, 10])
def test_cross_sections_exact(turns):
    """At segment ends a cross-section is the profile under the exact screw (1e-14 of
    the coordinates' size); every cross-section is congruent to the profile."""
    S = rm.motions.screw(PITCH, turns=turns, tol=1e-9)
    prof = tube_profile(0.5)
    surf = rm.sweep(S, prof)
    v = np.linspace(0, 1, 13)
    P = prof.evaluate(v)
    D0 = np.linalg.norm(P[:, None] - P[None], axis=2)
    size = R_HELIX + PITCH * turns
    for th in [float(b) for b in S.params]:
        X = surf.evaluate(np.full_like(v, th), v)
        ref = P @ rodrigues((0, 0, 1), th).T + np.array([0, 0, PITCH * th / (2 * math.pi)])
        assert np.abs(X - ref).max() <= 1e-14 * size
    for th in np.linspace(0, float(S.t_range[1]), 37):
        X = surf.evaluate(np.full_like(v, th), v)
        D = np.linalg.norm(X[:, None] - X[None], axis=2)
        assert np.abs(D - D0).max() <= 1e-14 * size


@pytest.mark.parametrize("tol", [1e-4, 1e-6, 1e-9, 1e-11])
def test_bound_is_certified_and_tight(tol):
    """measured axial error <= max_axial_error <= 10 x measured."""
    S = rm.motions.screw(PITCH, turns=2, tol=tol)
    br = [float(b) for b in S.params]
    t = np.concatenate([np.linspace(a, b, 800) for a, b in zip(br[:2], br[1:3])])
    z = S.apply([0.0, 0.0, 0.0], t)[:, 2]
    R = S.matrix(t)
    ang = np.unwrap(np.arctan2(R[:, 2, 1], R[:, 1, 1]))
    err = np.abs(z - PITCH * ang / (2 * math.pi))
    measured = err.max()
    assert measured <= S.max_axial_error < tol
    assert S.max_axial_error <= 10 * measured


def test_handedness_and_axis():
    """pitch > 0 right-handed, < 0 left-handed, counterclockwise about the axis direction;
    any axis placement (checked against Rodrigues at every segment end)."""
    for h in (2.0, -1.5):
        S = rm.motions.screw(h, angle_range=(0, math.pi / 2), tol=1e-10)
        x = S.apply([1.0, 0, 0], float(S.t_range[1]))
        assert np.allclose(x, [0, 1, h / 4], atol=1e-10)
    a, n = np.array([1.0, 2, 3]), np.array([1.0, 1, 0]) / math.sqrt(2)
    S = rm.motions.screw(3, turns=2.5, axis=(a, n), tol=1e-10)
    p = np.array([0.5, -1, 2])
    for th in [float(b) for b in S.params]:
        ref = a + rodrigues(n, th) @ (p - a) + 3 * th / (2 * math.pi) * n
        assert np.allclose(S.apply(p, th), ref, atol=1e-12)
    t = np.linspace(0, float(S.t_range[1]), 300)
    X = S.apply(p, t)
    rel = X - a
    dist = np.linalg.norm(rel - np.outer(rel @ n, n), axis=1)
    assert np.allclose(dist, dist[0], atol=1e-12)        # the rotation is exact
    q = S.apply(a + 2 * n, t)                            # a point on the axis slides along it
    assert np.allclose(np.cross(q - a, n), 0, atol=1e-12)


def _velocity(M, p, s):
    """Cartesian velocity d/ds of the trajectory of p under the Motion M (quotient rule)."""
    H = M.trajectory_polynomials(p)
    h0, dh0 = float(H[0](s)), float(H[0].deriv()(s))
    return np.array([(float(H[i].deriv()(s)) * h0 - float(H[i](s)) * dh0) / h0 ** 2
                     for i in (1, 2, 3)])


def test_joins_are_c1():
    """Equal velocities on both sides of every joint (C1, so the surface joins G1)."""
    S = rm.motions.screw(PITCH, turns=1, tol=1e-8)
    pieces = S.pieces
    p = [R_HELIX, 0.3, 0.2]
    for (a0, a1, A), (b0, b1, B) in zip(pieces[:-1], pieces[1:]):
        va = _velocity(A, p, 1) / float(a1 - a0)
        vb = _velocity(B, p, 0) / float(b1 - b0)
        assert np.allclose(va, vb, rtol=1e-9, atol=1e-9)


def test_segment_table_choice():
    """screw() takes the certified row with the fewest poles in the rotation direction."""
    rows = segment_table(PITCH, 6 * math.pi, 1.2e-6)
    best = min(rows, key=lambda r: (r["u_poles"], r["degree"]))
    S = rm.motions.screw(PITCH, turns=3, tol=1.2e-6)
    assert (S.segment_degree, S.segments) == (best["degree"], best["segments"])
    assert all(r["bound"] < 1.2e-6 for r in rows)


def test_design_api_interplay():
    S = rm.motions.screw(PITCH, turns=1, tol=1e-8)
    c = S.trajectory([R_HELIX, 0, 0])
    t = np.linspace(0, 2 * math.pi, 50)
    assert np.abs(c.evaluate(t) - S.apply([R_HELIX, 0, 0], t)).max() < 1e-12
    w, u = design.velocity(S, 1.0)
    assert np.allclose(w / np.linalg.norm(w), [0, 0, 1])


@pytest.mark.parametrize("kw, match", [
    (dict(pitch=0), "pitch 0"),
    (dict(pitch=float("nan")), "pitch"),
    (dict(pitch=1, tol=0), "tol"),
    (dict(pitch=1, tol=-1e-6), "tol"),
    (dict(pitch=1, tol=float("nan")), "tol"),
    (dict(pitch=1, tol=1e-18), "doubles resolve"),
    (dict(pitch=1, turns=0), "turns"),
    (dict(pitch=1, angle_range=(1, 1)), "0 turns"),
    (dict(pitch=1, axis=((0, 0, 0), (0, 0, 0))), "direction is zero"),
    (dict(pitch=1, turns=1, angle_range=(0, 1)), "not both"),
])
def test_bad_input(kw, match):
    with pytest.raises(ValueError, match=match):
        rm.motions.screw(**kw)


def test_profile_crossing_axis_warns():
    S = rm.motions.screw(PITCH, turns=1, tol=1e-6)
    crossing = circle((0.2, 0, 0), (1, 0, 0), (0, 0, 1), 0.5)      # meets the z-axis
    with pytest.warns(AxisCrossingWarning, match="meets the screw axis"):
        S.sweep(crossing)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        S.sweep(tube_profile(0.5))
