"""Axodes of spherical motions (seed 000 §6)."""
import numpy as np
import pytest

import RationalMotion as rm
from RationalMotion.spherical import angular_velocity_polynomials, axodes


@pytest.mark.parametrize("k, seed", [(2, 0), (3, 1), (4, 2)])
def test_axodes_are_rational_cones_that_roll(k, seed):
    M = rm.motions.spherical(k=k, seed=seed)
    fixed, moving = axodes(M, t_range=(-1, 1))
    assert (fixed.degree_u, fixed.degree_v) == (1, 2 * k - 2)
    assert (moving.degree_u, moving.degree_v) == (1, 2 * k - 2)
    h = 1e-6
    for t in np.linspace(-0.9, 0.9, 7):
        # the instantaneous axis from finite differences of the rotation (independent):
        R0, _ = M.pose(t - h)
        R1, _ = M.pose(t + h)
        W = (R1 - R0) / (2 * h) @ M.pose(t)[0].T          # skew matrix of omega
        omega = np.array([W[2, 1], W[0, 2], W[1, 0]])
        ruling = fixed.evaluate(1.0, t) - fixed.evaluate(0.0, t)
        assert np.linalg.norm(np.cross(ruling, omega)) < 1e-6 * np.linalg.norm(omega) * \
            np.linalg.norm(ruling)
        # the moving axode's ruling, moved by the motion at t, is the fixed one
        assert np.allclose(M.apply(moving.evaluate(0.6, t), t), fixed.evaluate(0.6, t))
        # the vertex is the fixed point
        assert np.allclose(fixed.evaluate(0.0, t), 0)


def test_axodes_about_another_centre():
    S = rm.motions.spherical(k=2, seed=5)
    shift = rm.motions.translation([[1], [2], [3]])            # conjugate by a translation
    back = rm.motions.translation([[-1], [-2], [-3]])
    M = shift * S * back
    assert np.allclose(M.fixed_point(), [1, 2, 3])
    fixed, moving = axodes(M, (-1, 1))
    assert np.allclose(fixed.evaluate(0.0, 0.3), [1, 2, 3])
    assert np.allclose(M.apply(moving.evaluate(0.8, 0.3), 0.3), fixed.evaluate(0.8, 0.3))


def test_angular_velocity_degree():
    M = rm.motions.spherical(k=4, seed=3)
    wf, wm = angular_velocity_polynomials(M)
    assert max(p.degree for p in wf) <= 2 * 4 - 2


def test_axodes_bad_input():
    with pytest.raises(ValueError, match="not spherical"):
        axodes(rm.motions.twin_crank(), (-1, 1))
    with pytest.raises(ValueError, match="class 1"):
        axodes(rm.motions.spherical(k=1), (-1, 1))


def _ratio_points(x, ts):
    X = np.array([[float(p(float(t))) for p in x] for t in ts])
    return X[:, 1:] / X[:, :1]


@pytest.mark.parametrize("c1, c2", [([1, 2, 0, 1], [0, -1, 3]), ([0, 1], [2, 0, 1]),
                                    ([3, -1, 2, 0, 1], [1, 1])])
def test_folgerung9_curve_on_sphere_is_a_trajectory(c1, c2):
    """Inverse stereographic image of a plane polynomial curve of degree k: a rational
    curve of degree 2k on the unit sphere; Folgerung 9 gives a spherical motion of order 2k
    with this trajectory."""
    from RationalMotion.algebra.polynomial import Poly
    from RationalMotion.spherical import motion_from_spherical_curve
    c1, c2 = Poly(c1), Poly(c2)
    k = max(c1.degree, c2.degree)
    n = c1 * c1 + c2 * c2
    x = [n + 1, c1 * 2, c2 * 2, n - 1]
    M = motion_from_spherical_curve(x)
    assert (M.order, M.klass) == (2 * k, k)
    assert np.allclose(M.fixed_point(), 0)
    ts = np.linspace(-3, 3, 13)
    ref = _ratio_points(x, ts)
    assert np.allclose(M.apply(np.tile([0, 0, 1.0], (13, 1)), ts), ref, atol=1e-12)


def test_folgerung9_rejects_curves_off_the_sphere():
    from RationalMotion.spherical import motion_from_spherical_curve
    with pytest.raises(ValueError, match="not on the unit sphere"):
        motion_from_spherical_curve([[1, 0, 1], [0, 1], [1], [0]])
