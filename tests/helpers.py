"""Independent reference routes used by the tests (not the package's own code paths).

Plain numpy, no FreeCAD or OCP: imported by the core suite, the FreeCAD suites
(tests/freecad) and the cadquery suite (tests/ocp) alike.
"""
from fractions import Fraction

import numpy as np


def qmul_np(q, r):
    """Quaternion product written from eq. 3 of seed 000 with numpy vectors."""
    q0, qv = q[0], np.asarray(q[1:])
    r0, rv = r[0], np.asarray(r[1:])
    return np.concatenate([[q0 * r0 - qv @ rv], q0 * rv + r0 * qv + np.cross(qv, rv)])


def polyval(coeffs, t):
    acc = 0.0
    for c in reversed(list(coeffs)):
        acc = acc * t + float(c)
    return acc


horner = polyval
qmul = qmul_np


def motion_polynomials(motion, t):
    """(d, v0*, v) of a normalized motion at t, each evaluated with Horner's rule."""
    d = np.array([horner(c.coeffs, t) for c in motion.d])
    v0 = horner(motion.v0.coeffs, t)
    v = np.array([horner(c.coeffs, t) for c in motion.v])
    return d, v0, v


def moved_point(motion, p, t):
    """B(t) . p by eqs. 10-12: v/(v0* xi) + d p ~d / xi, from the normalized polynomials."""
    d, v0, v = motion_polynomials(motion, t)
    xi = d @ d
    dc = d * np.array([1, -1, -1, -1])
    rot = qmul(qmul(d, np.concatenate([[0.0], p])), dc)[1:]
    return v / (v0 * xi) + rot / xi


def dq_apply(primal, dual, p, t):
    """Image of point p under Q(t) = P + eps D via x -> (|P|^2, 2 Vec(D ~P) + P x ~P)."""
    P = np.array([polyval(c, t) for c in primal])
    D = np.array([polyval(c, t) for c in dual])
    Pc = P * np.array([1, -1, -1, -1])
    x = np.concatenate([[0.0], p])
    rot = qmul_np(qmul_np(P, x), Pc)[1:]
    tr = 2 * qmul_np(D, Pc)[1:]
    return (tr + rot) / (P @ P)


def de_casteljau_rational(hpoles, s):
    """Point of a rational Bézier curve from homogeneous poles (x0 first), at s in [0,1]."""
    pts = [np.array([float(c) for c in h]) for h in hpoles]
    while len(pts) > 1:
        pts = [(1 - s) * a + s * b for a, b in zip(pts[:-1], pts[1:])]
    return pts[0][1:] / pts[0][0]


def bspline_point(degree, knots, poles, weights, u):
    """Scalar Cox-de Boor (recursive definition), for checking the vectorized evaluator."""
    knots = np.asarray(knots, float)
    n = len(poles)

    def N(i, p, u):
        if p == 0:
            if knots[i] <= u < knots[i + 1]:
                return 1.0
            if u == knots[-1] and knots[i] < u == knots[i + 1] and i == n - 1:
                return 1.0
            return 0.0
        a = 0.0
        if knots[i + p] > knots[i]:
            a = (u - knots[i]) / (knots[i + p] - knots[i]) * N(i, p - 1, u)
        b = 0.0
        if knots[i + p + 1] > knots[i + 1]:
            b = (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1]) * N(i + 1, p - 1, u)
        return a + b

    num = np.zeros(3)
    den = 0.0
    for i in range(n):
        b = N(i, degree, u) * weights[i]
        num += b * np.asarray(poles[i], float)
        den += b
    return num / den


def rational_circle_arc(center, radius, a0, a1, normal_z=True):
    """Exact homogeneous quadratic of a circular arc through angle a0..a1 (< pi), as
    (x0, x1, x2, x3) coefficient lists for t in [0, 1] (independent of the package)."""
    # standard rational quadratic Bezier arc: P0, P1 (weight cos(h)), P2
    h = (a1 - a0) / 2
    c = np.asarray(center, float)
    P0 = c + radius * np.array([np.cos(a0), np.sin(a0), 0])
    P2 = c + radius * np.array([np.cos(a1), np.sin(a1), 0])
    P1 = c + radius / np.cos(h) * np.array([np.cos(a0 + h), np.sin(a0 + h), 0])
    w = np.cos(h)
    return P0, P1, P2, w


def exact_fraction_matrix(B):
    return [[Fraction(x) for x in row] for row in B]


# ---------------------------------------------------------------------------
# planar routes (complex numbers): pole plans (tests/test_equiform.py,
# tests/freecad/test_fc_poleplan.py) and chain envelopes (tests/test_chains.py,
# tests/freecad/test_fc_chains.py)
def circumcircle(z1, z2, z3):
    """Centre and radius of the circle through three points (real linear algebra)."""
    M = np.array([[2 * (z2 - z1).real, 2 * (z2 - z1).imag],
                  [2 * (z3 - z1).real, 2 * (z3 - z1).imag]])
    r = np.array([abs(z2) ** 2 - abs(z1) ** 2, abs(z3) ** 2 - abs(z1) ** 2])
    x, y = np.linalg.solve(M, r)
    m = complex(x, y)
    return m, abs(z1 - m)


def line_intersection(z1, d1, z2, d2):
    """Intersection of z1 + s d1 and z2 + u d2 (one point, by np.linalg.solve)."""
    M = np.array([[d1.real, -d2.real], [d1.imag, -d2.imag]])
    s, _ = np.linalg.solve(M, [(z2 - z1).real, (z2 - z1).imag])
    return z1 + s * d1


def line_T(links, offset, phi):
    """Point and direction of T(phi), straight from the link vectors (phases in radians)."""
    E = sum(float(r) * np.exp(1j * (float(w) * phi + d)) for r, w, d in links)
    return E + offset * 1j * np.exp(1j * phi), np.exp(1j * phi)


def intersect(p1, d1, p2, d2):
    """Intersection of p1 + s d1 and p2 + u d2 by Cramer's rule (works on arrays of phi)."""
    s = ((p2 - p1).real * d2.imag - (p2 - p1).imag * d2.real) / \
        (d1.real * d2.imag - d1.imag * d2.real)
    return p1 + s * d1


def richardson_envelope(links, offset, phi, h=1e-3):
    """lim T(phi - h) ^ T(phi + h), Richardson-extrapolated (error O(h^4)), complex."""
    def X(hh):
        return intersect(*line_T(links, offset, phi - hh), *line_T(links, offset, phi + hh))
    return (4 * X(h / 2) - X(h)) / 3
