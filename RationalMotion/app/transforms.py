"""Placements and rigid transforms of NURBS data (numpy only but for the Placement).

The fixed frame.  A Motion carries a placement ``F`` of its fixed frame.  The
motion ``B(t)`` acts in the coordinates of that frame, and a profile drawn in
the document (world coordinates ``p_w``) is read in the same frame, so the
world image is ``F . B(t) . F^-1 . p_w``.  With ``F`` the identity this is the
plain Bewegfläche ``x(t, v) = B(t) . p(v)`` (seed 000 §5).

>>> is_identity(np.eye(3), np.zeros(3))
True
"""
import numpy as np

import FreeCAD


# ---------------------------------------------------------------------------
# frames and rigid transforms of NURBS data (numpy only)
def placement_to_rt(placement):
    """``(R, tr)`` of a FreeCAD Placement, ``x -> R x + tr``."""
    m = placement.toMatrix()
    R = np.array([[m.A11, m.A12, m.A13], [m.A21, m.A22, m.A23], [m.A31, m.A32, m.A33]])
    tr = np.array([m.A14, m.A24, m.A34])
    return R, tr


def rt_to_placement(R, tr):
    """The FreeCAD Placement of ``x -> R x + tr`` (R a rotation)."""
    R = np.asarray(R, dtype=float)
    tr = np.asarray(tr, dtype=float)
    m = FreeCAD.Matrix(R[0, 0], R[0, 1], R[0, 2], tr[0],
                       R[1, 0], R[1, 1], R[1, 2], tr[1],
                       R[2, 0], R[2, 1], R[2, 2], tr[2],
                       0, 0, 0, 1)
    return FreeCAD.Placement(m)


def is_identity(R, tr, tol=1e-15):
    return np.allclose(R, np.eye(3), rtol=0, atol=tol) and np.allclose(tr, 0, rtol=0, atol=tol)


def transform_curve(curve, R, tr):
    """A NurbsCurve moved by ``x -> R x + tr`` (exact: weights and knots unchanged)."""
    if is_identity(R, tr):
        return curve
    cls = type(curve)
    return cls(curve.degree, curve.knots, curve.poles @ np.asarray(R).T + tr, curve.weights)


def transform_surface(surface, R, tr):
    """A NurbsSurface moved by ``x -> R x + tr``."""
    if is_identity(R, tr):
        return surface
    cls = type(surface)
    return cls(surface.degree_u, surface.degree_v, surface.knots_u, surface.knots_v,
               surface.poles @ np.asarray(R).T + tr, surface.weights)


def flatten(items):
    """Nested lists/tuples of NURBS objects -> a flat list."""
    out = []
    stack = [items]
    while stack:
        x = stack.pop()
        if isinstance(x, (list, tuple)):
            stack.extend(reversed(x))
        elif x is not None:
            out.append(x)
    return out
