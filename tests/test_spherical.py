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
