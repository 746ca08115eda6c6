"""A spherical motion from a rational edge on a sphere (seed 000, Folgerung 9), for FreeCAD.

Folgerung 9: every rational curve of degree ``2k`` on the unit sphere is the
trajectory of the point ``e3 = (0, 0, 1)`` under a spherical rational motion
of order ``2k`` (class k).  :func:`RationalMotion.spherical.motion_from_spherical_curve`
builds that motion from exact homogeneous polynomials ``x0^2 = x1^2 + x2^2 + x3^2``.

An edge in a FreeCAD document carries floats, so it is never exactly on a
sphere.  This module makes the exact input: it writes the edge (one rational
Bezier segment, or a circle / arc) in homogeneous power form on the unit sphere
of its centre and radius and splits it numerically as in the proof,
``x1 + i x2 = 2 (d1 + i d2)(d3 - i d0)`` and ``x0 + x3 = 2 |d3 - i d0|^2``.  The
rotation part ``d`` is then made exact: rounded to small fractions (denominator
<= 1000) when that still reproduces the edge to 1e-12 of its size - then the
core function runs on the exact trajectory ``x = (|d|^2, U(d) e3)``, which lies
on the sphere by construction - else the exact values of the floats, whose
motion is the Folgerung 9 motion of its own exact trajectory.  The deviation of
the trajectory from the edge is measured and reported: it is the only
approximation (about 1e-15 of the size).

The world motion uses a fixed frame ``F`` at the sphere's centre (turned so that
the edge stays far from ``-e3``): the edge is the trajectory of ``F(radius * e3)``.
"""
import math
from fractions import Fraction

import numpy as np

import FreeCAD

import RationalMotion as rm

__all__ = ["sphere_of", "homogeneous_on_unit_sphere", "rotation_part", "spherical_edge_motion"]

SMALL_DENOMINATOR = 1000


def _vec(p):
    return np.array([p.x, p.y, p.z], dtype=float)


def _edge_points(edge, n=41):
    a, b = edge.ParameterRange
    return np.array([_vec(edge.valueAt(a + (b - a) * i / (n - 1))) for i in range(n)])


def _size(edge):
    bb = edge.BoundBox
    return max(bb.DiagonalLength, 1e-300)


def sphere_of(edge, face=None):
    """``(centre, radius)`` of the sphere the edge lies on.

    A spherical ``face`` gives it; else a circle (or arc) lies on its great sphere
    (centre = circle centre); else the sphere through the edge's samples (least
    squares), which must fit to 1e-9 of the edge size.
    """
    size = _size(edge)
    if face is not None:
        surf = getattr(face, "Surface", None)
        if surf is None or type(surf).__name__ != "Sphere":
            raise ValueError(f"the selected face carries a {type(surf).__name__}, not a "
                             "sphere; select a spherical face or only the edge")
        centre, radius = _vec(surf.Center), float(surf.Radius)
    elif type(edge.Curve).__name__ == "Circle":
        centre, radius = _vec(edge.Curve.Center), float(edge.Curve.Radius)
    else:
        P = _edge_points(edge, 61)
        # |p|^2 = 2 c.p + (r^2 - |c|^2): linear in (c, e)
        A = np.hstack([2 * P, np.ones((len(P), 1))])
        rhs = (P * P).sum(axis=1)
        sol, *_ = np.linalg.lstsq(A, rhs, rcond=None)
        centre = sol[:3]
        r2 = sol[3] + centre @ centre
        if not r2 > 0:
            raise ValueError("the edge does not lie on a sphere; select an edge on a "
                             "spherical face (or the face as well)")
        radius = math.sqrt(r2)
        if np.linalg.matrix_rank(P - P.mean(axis=0), tol=1e-9 * size) < 3:
            raise ValueError("the edge is planar, so it lies on many spheres; select the "
                             "spherical face it lies on as well")
    residual = np.abs(np.linalg.norm(_edge_points(edge) - centre, axis=1) - radius).max()
    if residual > 1e-9 * max(size, radius):
        raise ValueError(f"the edge does not lie on the sphere (centre {centre.round(6)}, "
                         f"radius {radius:.6g}): distance {residual:.3g}; Folgerung 9 needs "
                         "a curve on a sphere")
    return centre, radius


def _power_from_bernstein(coeffs):
    """Power coefficients (lowest first) in s in [0, 1] of Bernstein coefficients."""
    n = len(coeffs) - 1
    P = np.polynomial.polynomial
    out = np.zeros(n + 1)
    for i, c in enumerate(coeffs):
        basis = P.polymul(P.polypow([0, 1], i), P.polypow([1, -1], n - i)) * math.comb(n, i)
        out[:len(basis)] += c * basis
    return out


def pole_frame(edge, centre, radius):
    """A rotation R whose z-axis points towards the edge, so that the edge stays far from
    the south pole -R e3 (there ``x0 + x3`` has a double root and the split loses half
    the digits)."""
    Q = _edge_points(edge, 61) - centre
    z = Q.mean(axis=0)
    if np.linalg.norm(z) < 0.3 * radius:         # e.g. a great circle: its plane normal
        z = np.linalg.svd(Q - Q.mean(axis=0))[2][2]
    z = z / np.linalg.norm(z)
    x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def homogeneous_on_unit_sphere(edge, centre, radius, R=None):
    """``(y, t_range)``: four float power polynomials (lowest degree first) with
    ``(y1, y2, y3) / y0 = R^T (p - centre) / radius`` on the edge, and their range.

    Circles and arcs use ``t = tan(phi / 2)`` about the arc's midpoint (degree 2);
    other edges must be one rational Bezier segment (``t`` in [0, 1]).
    """
    curve = edge.Curve
    if type(curve).__name__ == "Circle":
        a, b = edge.ParameterRange
        mid, half = 0.5 * (a + b), 0.5 * (b - a)
        c, r = _vec(curve.Center), float(curve.Radius)
        U = (_vec(curve.value(mid)) - c) / r
        V = _vec(curve.tangent(mid)[0])
        x0 = np.array([1.0, 0.0, 1.0])
        # c (1 + t^2) + r ((1 - t^2) U + 2 t V)
        xs = [c[i] * x0 + r * np.array([U[i], 2 * V[i], -U[i]]) for i in range(3)]
        big = math.tan(min(half, 0.95 * math.pi) / 2)
        t_range = (-big, big)
    else:
        from .part import curve_from_edge, to_edge
        nc, _ = curve_from_edge(edge)
        inner = sorted(set(float(k) for k in nc.knots[nc.degree + 1:-nc.degree - 1]))
        t_range = (0.0, 1.0)
        if inner:
            # a rational curve cut at knots: the first piece's polynomial continues
            # through the others (checked afterwards by the deviation)
            a, b = nc.domain
            k1 = inner[0]
            nc = _first_piece(nc, k1)
            t_range = (0.0, (b - a) / (k1 - a))
        w = np.asarray(nc.weights, dtype=float)
        H = np.asarray(nc.poles, dtype=float) * w[:, None]
        x0 = _power_from_bernstein(w)
        xs = [_power_from_bernstein(H[:, i]) for i in range(3)]
    n = max(len(x0), *(len(x) for x in xs))

    def pad(p):
        return np.concatenate([p, np.zeros(n - len(p))])
    R = np.eye(3) if R is None else np.asarray(R, dtype=float)
    rel = [(xs[i] - centre[i] * x0) / radius for i in range(3)]
    y = [pad(x0)] + [pad(sum(R[j, i] * rel[j] for j in range(3))) for i in range(3)]
    scale = max(np.abs(np.concatenate(y)).max(), 1e-300)
    return [p / scale for p in y], t_range


def _first_piece(nc, k1):
    """The first Bezier piece (degree p, knots [a]*(p+1) + [k1]*(p+1)) of a clamped
    NurbsCurve, by knot insertion in homogeneous coordinates (Boehm)."""
    from RationalMotion.nurbs import NurbsCurve
    p = nc.degree
    knots = [float(k) for k in nc.knots]
    w = np.asarray(nc.weights, dtype=float)
    H = np.hstack([np.asarray(nc.poles, dtype=float) * w[:, None], w[:, None]])
    while sum(1 for k in knots if k == k1) < p:
        j = max(i for i in range(len(knots) - 1) if knots[i] <= k1 < knots[i + 1])
        new = []
        for i in range(len(H) + 1):
            if i <= j - p:
                new.append(H[i])
            elif i > j:
                new.append(H[i - 1])
            else:
                al = (k1 - knots[i]) / (knots[i + p] - knots[i])
                new.append((1 - al) * H[i - 1] + al * H[i])
        H = np.array(new)
        knots = knots[:j + 1] + [k1] + knots[j + 1:]
    Hp = H[:p + 1]
    return NurbsCurve(p, [knots[0]] * (p + 1) + [k1] * (p + 1), Hp[:, :3] / Hp[:, 3:],
                      Hp[:, 3])


def _trim(p, tol):
    p = np.asarray(p)
    n = len(p)
    while n > 1 and abs(p[n - 1]) <= tol:
        n -= 1
    return p[:n]


def rotation_part(y, tol=1e-9):
    """Float ``d = (d0, d1, d2, d3)`` (lowest degree first) with ``(|d|^2, U(d) e3) ~ y``.

    The split of Folgerung 9's proof: ``a = d3 - i d0`` takes one root of each
    conjugate pair of ``y0 + y3`` (the one shared with ``w = y1 + i y2``; real
    roots are double and give one), and ``b = d1 + i d2 = w / (2 a)``.
    """
    y = [np.asarray(p, dtype=float) for p in y]
    scale = max(np.abs(np.concatenate(y)).max(), 1e-300)
    s = _trim(y[0] + y[3], tol * scale)
    w = _trim(y[1] + 1j * y[2], tol * scale)
    if len(s) == 1 and abs(s[0]) <= tol * scale:
        raise ValueError("the curve is the single point opposite the sphere's north pole, "
                         "not a curve")
    if (len(s) - 1) % 2:
        raise ValueError(f"x0 + x3 has odd degree {len(s) - 1}: the curve is not on the "
                         "sphere in rational form (Folgerung 9 needs degree 2k)")
    roots = np.roots(s[::-1]) if len(s) > 1 else np.array([])
    rscale = max(1.0, np.abs(roots).max()) if len(roots) else 1.0
    upper = [z for z in roots if z.imag > 1e-7 * rscale]
    reals = sorted(z.real for z in roots if abs(z.imag) <= 1e-7 * rscale)
    if len(reals) % 2:
        raise ValueError("x0 + x3 has a simple real root: the curve leaves the sphere")
    wp = np.polynomial.Polynomial(w)
    chosen = [z if abs(wp(z)) <= abs(wp(np.conj(z))) else np.conj(z) for z in upper]
    chosen += [complex(r) for r in reals[0::2]]
    a = np.array([math.sqrt(max(s[-1].real, 0) / 2)], dtype=complex)
    P = np.polynomial.polynomial
    for z in chosen:
        a = P.polymul(a, [-z, 1])
    if len(w) < len(a):
        b, rem = np.zeros(1, dtype=complex), w
    else:
        b, rem = P.polydiv(w, 2 * a)
    if np.abs(rem).max(initial=0) > 1e-7 * max(np.abs(w).max(), 1e-300):
        raise ValueError("could not split x1 + i x2 by d3 - i d0: the curve is not the "
                         "trajectory of a spherical rational motion (Folgerung 9)")
    n = max(len(a), len(b))
    a = np.concatenate([a, np.zeros(n - len(a))])
    b = np.concatenate([b, np.zeros(n - len(b))])
    return [-a.imag, b.real, b.imag, a.real]


def _deviation(motion, edge, centre, R, local, t_range):
    """Largest distance of the world trajectory of ``centre + R local`` from the edge,
    plus the distance of its ends from the edge's ends (OCC's projection)."""
    import Part
    ts = np.linspace(t_range[0], t_range[1], 61)
    with np.errstate(all="ignore"):
        pts = motion.apply(np.repeat(local[None], len(ts), axis=0), ts) @ R.T + centre
    dev = max(edge.distToShape(Part.Vertex(FreeCAD.Vector(*p)))[0] for p in pts)
    if not (type(edge.Curve).__name__ == "Circle" and edge.isClosed()):
        e0, e1 = (_vec(edge.valueAt(u)) for u in edge.ParameterRange)
        n = np.linalg.norm
        dev = max(dev, min(max(n(pts[0] - e0), n(pts[-1] - e1)),
                           max(n(pts[0] - e1), n(pts[-1] - e0))))
    return dev


def _folgerung9_motion(d, denominator=None):
    """The exact spherical motion of the float rotation part d.

    ``denominator``: round d to fractions with at most that denominator (small,
    readable numbers; the core's Folgerung 9 construction then runs on the exact
    trajectory ``x = (|d|^2, U(d) e3)``); None: the exact values of the floats
    (no rounding; the core's factorization is slow and unreliable for such
    coefficients, so d itself gives the motion - it is a Folgerung 9 motion of x
    by construction).
    """
    if denominator is None:
        dq = [[Fraction(float(c)) for c in p] for p in d]
    else:
        scale = max(abs(float(c)) for p in d for c in p)
        dq = [[Fraction(float(c) / scale).limit_denominator(denominator) for c in p]
              for p in d]
    if not any(c for p in dq for c in p):
        raise ValueError("the rotation part vanished; the edge is degenerate")
    exact = rm.Motion(d=dq, v0=[Fraction(1, 2)], v=[[0], [0], [0]])
    if denominator is None:
        return exact
    x = exact.trajectory_polynomials((0, 0, 1))
    motion = rm.spherical.motion_from_spherical_curve(x)
    if not _same_curve(motion.trajectory_polynomials((0, 0, 1)), x):
        motion = exact
    return motion


def _same_curve(x, y):
    """Exact check: the homogeneous polynomials x and y are proportional."""
    x, y = list(x), list(y)
    return all((x[i] * y[j] - x[j] * y[i]).is_zero for i in range(4) for j in range(i + 1, 4))


def _fractions(p):
    return [Fraction(float(c)).limit_denominator(DENOMINATOR) for c in p]


def spherical_edge_motion(edge, face=None):
    """The spherical motion of Folgerung 9 whose trajectory runs along ``edge``.

    Returns a dict: ``motion`` (rm.Motion, exact), ``frame`` (the FixedFrame
    Placement at the sphere's centre, its z-axis towards the edge, see :func:`pole_frame`), ``point`` (world point whose trajectory is
    the edge), ``t_range``, ``centre``, ``radius`` and ``deviation`` (largest
    distance of the trajectory samples from the edge, an independent check).
    Raises ValueError saying what is wrong with the edge.
    """
    import Part
    if not isinstance(edge, Part.Edge):
        raise ValueError("select one edge (a circle, an arc or a rational B-spline on a "
                         "sphere)")
    centre, radius = sphere_of(edge, face)
    R = pole_frame(edge, centre, radius)
    y, t_range = homogeneous_on_unit_sphere(edge, centre, radius, R)
    d = rotation_part(y)
    size = max(_size(edge), radius)
    frame = FreeCAD.Placement(FreeCAD.Matrix(R[0, 0], R[0, 1], R[0, 2], centre[0],
                                             R[1, 0], R[1, 1], R[1, 2], centre[1],
                                             R[2, 0], R[2, 1], R[2, 2], centre[2],
                                             0, 0, 0, 1))
    local = np.array([0.0, 0.0, radius])
    best = None
    for denominator in (SMALL_DENOMINATOR, None):
        motion = _folgerung9_motion(d, denominator)
        dev = _deviation(motion, edge, centre, R, local, t_range)
        if best is None or dev < best[1]:
            best = (motion, dev)
        if dev <= 1e-12 * size:         # small exact numbers reproduce the edge: keep them
            break
    motion, dev = best
    point = centre + R @ local
    if dev > 1e-7 * max(_size(edge), radius):
        raise ValueError(f"the motion's trajectory misses the edge by {dev:.3g}: the edge is "
                         "not one rational curve on the sphere (Folgerung 9 needs one); "
                         "rebuild it as a single rational Bezier segment")
    return {"motion": motion, "frame": frame, "point": FreeCAD.Vector(*point),
            "t_range": t_range, "centre": centre, "radius": radius, "deviation": dev}
