"""FreeCAD Part backend: exact B-spline faces, edges and shapes, and profiles from sketches.

Everything here copies data; nothing is fitted.  A Bewegfläche (motion surface,
seed 000 §5, Folgerung 8) ``x(t, v) = B(t) . p(v)`` arrives as a
:class:`RationalMotion.NurbsSurface` whose homogeneous poles are
``P_ij = B_i . p_j`` (MATH.md §2); :func:`to_face` hands those poles, weights,
knots and multiplicities to ``Part.BSplineSurface.buildFromPolesMultsKnots``
unchanged, so ``face.Surface.value(t, v)`` is the exact surface.

The way back, :func:`profile_from_shape`, turns the edges of a sketch (or any
Part shape) into exact rational B-spline curves (MATH.md §2, "Sketch edges").
It uses ``edge.toNurbs()`` (exact rational conics), never
``edge.Curve.toBSpline()`` (in FreeCAD 0.20 a *polynomial* approximation of a
full circle, radial error 2.4e-8), clamps periodic splines, applies the
object's global placement and checks every converted edge against the
original geometry: an edge OCC could only approximate (an offset curve, say)
is flagged, never passed off as exact.

API used and checked on FreeCAD 0.20.2 (and present in 1.0):
``BSplineSurface.buildFromPolesMultsKnots(poles, umults, vmults, uknots,
vknots, uperiodic, vperiodic, udegree, vdegree, weights)``,
``BSplineCurve.buildFromPolesMultsKnots(poles, mults, knots, periodic, degree,
weights)``, ``Shape.toNurbs()``, ``BSplineCurve.setNotPeriodic()``,
``BSplineCurve.segment(u0, u1)``, ``Shape.sewShape()``.
"""
from __future__ import annotations

import math
import os
import warnings

import numpy as np

import FreeCAD
import Part

from ..nurbs import NurbsCurve, NurbsSurface, knots_with_multiplicities
from ..sweep import StraightProfileWarning

__all__ = ["to_face", "to_edge", "to_bspline_surface", "to_bspline_curve", "to_shape",
           "profile_from_shape", "surface_from_face", "surfaces_from_shape",
           "curve_from_edge", "sweep_shape", "write_step", "read_step",
           "Profile", "InexactConversionWarning"]

# a converted edge counts as exact when it deviates from the original geometry by less
# than this fraction of the profile size (exact conversions give ~1e-16, OCC's
# approximations of offset curves etc. ~1e-7 and worse)
EXACT_RTOL = 1e-10


class InexactConversionWarning(UserWarning):
    """An edge could only be approximated by a B-spline (e.g. an offset curve)."""


def _vec(p):
    return FreeCAD.Vector(float(p[0]), float(p[1]), float(p[2]))


def _console_warning(msg):
    try:
        FreeCAD.Console.PrintWarning("RationalMotion: " + msg + "\n")
    except Exception:          # console unavailable (never fatal)
        pass


# ---------------------------------------------------------------------------
# RationalMotion -> Part
def to_bspline_surface(surface: NurbsSurface) -> "Part.BSplineSurface":
    """The ``Part.BSplineSurface`` with exactly the poles, weights and knots of ``surface``.

    Knots go over as distinct values plus multiplicities (the OCC form);
    ``u`` is the motion parameter ``t`` and ``v`` the profile parameter, as in
    ``rm.sweep`` (MATH.md §2).
    """
    if not isinstance(surface, NurbsSurface):
        raise TypeError(f"to_face: expected a RationalMotion.NurbsSurface, got "
                        f"{type(surface).__name__}")
    uk, um = knots_with_multiplicities(surface.knots_u)
    vk, vm = knots_with_multiplicities(surface.knots_v)
    nu, nv = surface.poles.shape[:2]
    poles = [[_vec(surface.poles[i, j]) for j in range(nv)] for i in range(nu)]
    weights = [[float(surface.weights[i, j]) for j in range(nv)] for i in range(nu)]
    bs = Part.BSplineSurface()
    bs.buildFromPolesMultsKnots(poles, um, vm, uk, vk, False, False,
                                surface.degree_u, surface.degree_v, weights)
    if (bs.NbUPoles, bs.NbVPoles) != (nu, nv):        # OCC silently reshaped the data
        raise RuntimeError(f"to_face: OCC built {bs.NbUPoles} x {bs.NbVPoles} poles from "
                           f"{nu} x {nv}; please report this surface")
    return bs


def to_face(surface: NurbsSurface) -> "Part.Face":
    """An exact ``Part.Face`` of a :class:`NurbsSurface` (its full parameter rectangle).

    >>> import RationalMotion as rm                                   # doctest: +SKIP
    >>> f = to_face(rm.sweep(rm.motions.darboux(), circle, (-1, 2)))  # doctest: +SKIP
    """
    return Part.Face(to_bspline_surface(surface))


def to_bspline_curve(curve: NurbsCurve) -> "Part.BSplineCurve":
    """The ``Part.BSplineCurve`` with exactly the poles, weights and knots of ``curve``."""
    if not isinstance(curve, NurbsCurve):
        raise TypeError(f"to_edge: expected a RationalMotion.NurbsCurve, got "
                        f"{type(curve).__name__}")
    k, m = knots_with_multiplicities(curve.knots)
    bc = Part.BSplineCurve()
    bc.buildFromPolesMultsKnots([_vec(p) for p in curve.poles], m, k, False, curve.degree,
                                [float(w) for w in curve.weights])
    return bc


def to_edge(curve: NurbsCurve) -> "Part.Edge":
    """An exact ``Part.Edge`` of a :class:`NurbsCurve` over its whole domain."""
    return Part.Edge(to_bspline_curve(curve))


def _flatten_surfaces(surfaces):
    if isinstance(surfaces, NurbsSurface):
        return [surfaces]
    out = []
    for s in surfaces:
        out.extend(_flatten_surfaces(s))
    return out


def _bbox_size(shape):
    bb = shape.BoundBox
    return max(bb.DiagonalLength, 1e-300)


def _sew(faces, tol):
    """Sew ``faces`` (BRepBuilderAPI_Sewing); returns the list of shells."""
    sewn = Part.Compound(faces).copy()
    try:
        sewn.sewShape(tol)
    except TypeError:                    # older signature without a tolerance
        sewn.sewShape()
    if sewn.Shells:
        return sewn.Shells
    # sewing a single face (a full=True sweep of one edge) returns that face with its
    # seams merged, not a shell
    return [Part.Shell(sewn.Faces)] if sewn.Faces else []


def _iso_wire(faces, u, size):
    """The wire of the u = const boundaries of ``faces`` (a moved copy of the profile)."""
    edges = [Part.Edge(f.Surface.uIso(u)) for f in faces]
    edges = [e for e in edges if e.Length > 1e-12 * size]
    try:
        wires = [Part.Wire(es) for es in Part.sortEdges(edges)]
    except Exception:
        wires = [Part.Wire(Part.__sortEdges__(edges))]
    return wires


def _closed_in_u(faces, size):
    """True when every face's u-boundaries coincide (a full=True sweep: no caps)."""
    for f in faces:
        (u0, u1, v0, v1) = f.Surface.bounds()
        for v in np.linspace(v0, v1, 7):
            if (f.Surface.value(u0, v) - f.Surface.value(u1, v)).Length > 1e-9 * size:
                return False
    return True


def to_shape(surfaces, mode="faces", tolerance=None):
    """A Part shape from one or more Bewegfläche patches.

    ``mode="faces"``: the exact faces (a single Face, or a Compound of them).
    ``mode="shell"``: the faces sewn along their common edges (consecutive edges
    of a multi-edge profile sweep to faces sharing the curves ``B(t) . p(v_k)``).
    ``mode="solid"``: the shell closed by two caps, the planar face of the
    profile moved by ``B(t0)`` and ``B(t1)`` (bounded by the exact iso-curves
    ``u = t0, t1``), or no caps when the sweep is closed in ``t`` (``full=True``).
    A profile that is not closed or not planar, or a sweep that intersects
    itself, gives no valid solid: ValueError says which, use ``mode="shell"``.
    """
    faces = [to_face(s) for s in _flatten_surfaces(surfaces)]
    if not faces:
        raise ValueError("to_shape: no surfaces given; sweep at least one profile curve")
    if mode not in ("faces", "shell", "solid"):
        raise ValueError(f"to_shape: mode={mode!r}; choose 'faces', 'shell' or 'solid'")
    if mode == "faces":
        return faces[0] if len(faces) == 1 else Part.Compound(faces)
    size = _bbox_size(Part.Compound(faces))
    tol = tolerance if tolerance is not None else max(1e-7, 1e-9 * size)
    if mode == "shell":
        shells = _sew(faces, tol)
        return shells[0] if len(shells) == 1 else Part.Compound(shells)
    # solid
    caps = []
    if not _closed_in_u(faces, size):
        u0 = min(f.Surface.bounds()[0] for f in faces)
        u1 = max(f.Surface.bounds()[1] for f in faces)
        for u in (u0, u1):
            ends = [f for f in faces if abs(f.Surface.bounds()[0 if u == u0 else 1] - u)
                    <= 1e-12 * max(1.0, abs(u))]
            wires = _iso_wire(ends, u, size)
            if len(wires) != 1 or not wires[0].isClosed():
                gaps = "; ".join(f"{len(w.Edges)} edge(s), closed={w.isClosed()}"
                                 for w in wires)
                raise ValueError(f"to_shape(mode='solid'): the profile is not one closed "
                                 f"wire ({gaps}); close the sketch or use mode='shell'")
            try:
                cap = Part.Face(wires[0])
            except Exception as exc:
                raise ValueError(f"to_shape(mode='solid'): no planar cap at t={u}: {exc}; "
                                 "a non-planar profile cannot be capped, use "
                                 "mode='shell'") from None
            if not cap.isValid() or cap.Area <= 0:
                raise ValueError(f"to_shape(mode='solid'): the cap at t={u} is not a valid "
                                 "planar face (self-intersecting profile?); use mode='shell'")
            caps.append(cap)
    shells = _sew(faces + caps, tol)
    if len(shells) != 1 or not shells[0].isClosed():
        raise ValueError(f"to_shape(mode='solid'): sewing gave {len(shells)} shell(s), "
                         f"closed: {[s.isClosed() for s in shells]}; the surface has free "
                         "edges (open profile?) - use mode='shell'")
    solid = Part.Solid(shells[0])
    if solid.Volume < 0:
        solid.reverse()
    if not solid.isValid():
        try:
            solid.check(True)
            why = "OCC's shape check failed"
        except Exception as exc:
            why = str(exc).strip() or "OCC's shape check failed"
        raise ValueError(f"to_shape(mode='solid'): the closed shell does not bound a valid "
                         f"solid ({why}); the sweep probably intersects itself - use "
                         "mode='shell' or a shorter t-range")
    return solid


# ---------------------------------------------------------------------------
# Part -> RationalMotion
def _full_knots(knots, mults):
    out = []
    for k, m in zip(knots, mults):
        out += [float(k)] * int(m)
    return out


def curve_from_bspline(bc) -> NurbsCurve:
    """A :class:`NurbsCurve` with the data of a clamped, non-periodic ``Part.BSplineCurve``."""
    if bc.isPeriodic():
        raise ValueError("curve_from_bspline: the B-spline is periodic; call "
                         "setNotPeriodic() and segment() first")
    poles = [(p.x, p.y, p.z) for p in bc.getPoles()]
    return NurbsCurve(bc.Degree, _full_knots(bc.getKnots(), bc.getMultiplicities()),
                      poles, bc.getWeights())


def surface_from_face(face) -> NurbsSurface:
    """A :class:`NurbsSurface` with the data of a face's (non-periodic) B-spline surface."""
    s = face.Surface if hasattr(face, "Surface") else face
    if s.TypeId != "Part::GeomBSplineSurface":
        raise ValueError(f"surface_from_face: the face carries a {s.TypeId}, not a "
                         "B-spline surface")
    if s.isUPeriodic() or s.isVPeriodic():
        # to_face never makes periodic surfaces, but OCC's STEP reader turns closed ones
        # periodic: clamp them back over the same parameter rectangle
        u0, u1, v0, v1 = s.bounds()
        s = s.copy()
        if s.isUPeriodic():
            s.setUNotPeriodic()
        if s.isVPeriodic():
            s.setVNotPeriodic()
        s.segment(u0, u1, v0, v1)
    poles = np.array([[(p.x, p.y, p.z) for p in row] for row in s.getPoles()])
    return NurbsSurface(s.UDegree, s.VDegree,
                        _full_knots(s.getUKnots(), s.getUMultiplicities()),
                        _full_knots(s.getVKnots(), s.getVMultiplicities()),
                        poles, np.array(s.getWeights()))


def surfaces_from_shape(shape):
    """All B-spline faces of ``shape`` as :class:`NurbsSurface` (for round-trip checks)."""
    return [surface_from_face(f) for f in shape.Faces
            if f.Surface.TypeId == "Part::GeomBSplineSurface"]


class Profile(list):
    """The list of :class:`NurbsCurve` of a profile, one per edge, plus a report.

    ``report[i]`` describes edge ``i``: its source ``type``, ``exact`` (bool),
    ``deviation`` (the largest distance from the original geometry found),
    ``reversed`` and the ``degree``/``poles`` of the result; ``warnings`` holds
    the messages for edges that are only approximated (show them to the user).
    """

    def __init__(self, curves=(), report=(), size=1.0):
        super().__init__(curves)
        self.report = list(report)
        self.size = size

    @property
    def exact(self):
        return all(r["exact"] for r in self.report)

    @property
    def warnings(self):
        return [r["message"] for r in self.report if r.get("message")]


def _resolve_shape(obj):
    """(shape in global coordinates, label, what the object holds) for a shape or object."""
    if isinstance(obj, Part.Shape):
        return obj, "the shape", ""
    shape = getattr(obj, "Shape", None)
    if not isinstance(shape, Part.Shape):
        raise ValueError(f"profile_from_shape: {obj!r} is neither a Part shape nor an object "
                         "with a Shape; pass a sketch, a Part object or its Shape")
    label = f"'{getattr(obj, 'Label', getattr(obj, 'Name', 'object'))}'"
    holds = ""
    geometry = getattr(obj, "Geometry", None)         # a sketch: say what it contains
    if geometry is not None:
        kinds = [type(g).__name__ for g in geometry]
        npts = kinds.count("Point")
        try:
            nconstr = sum(1 for i in range(len(kinds)) if obj.getConstruction(i))
        except Exception:
            nconstr = 0
        holds = (f" ({len(kinds)} geometry element(s): {npts} point(s), "
                 f"{nconstr} construction element(s))")
        if kinds and npts == len(kinds):
            holds = f" (only {npts} point(s): points are not curves)"
    shape = shape.copy()
    # obj.Shape is placed in its container (e.g. a Body); getGlobalPlacement adds the
    # containers.  Shape.Placement may differ from obj.Placement, so only the container
    # part is taken from the object.
    if not shape.isNull() and hasattr(obj, "getGlobalPlacement") and hasattr(obj, "Placement"):
        container = obj.getGlobalPlacement().multiply(obj.Placement.inverse())
        shape.Placement = container.multiply(shape.Placement)
    return shape, label, holds


def _reverse_curve(c: NurbsCurve) -> NurbsCurve:
    a, b = c.domain
    knots = (a + b - np.asarray(c.knots, dtype=float))[::-1]
    knots[:c.degree + 1] = a
    knots[-c.degree - 1:] = b
    return NurbsCurve(c.degree, knots, c.poles[::-1], c.weights[::-1])


def _clamped_bspline(edge):
    """A clamped, non-periodic Part.BSplineCurve over the edge's parameter range."""
    nshape = edge.toNurbs()
    if len(nshape.Edges) != 1:
        raise ValueError(f"toNurbs() gave {len(nshape.Edges)} edges for one edge")
    ne = nshape.Edges[0]
    c = ne.Curve
    a, b = ne.ParameterRange
    if c.TypeId == "Part::GeomBezierCurve":       # toNurbs keeps Beziers: rewrite, exactly
        d = c.Degree
        bc = Part.BSplineCurve()
        bc.buildFromPolesMultsKnots(c.getPoles(), [d + 1, d + 1], [c.FirstParameter,
                                    c.LastParameter], False, d, c.getWeights())
        c = bc
    elif c.TypeId != "Part::GeomBSplineCurve":
        raise ValueError(f"toNurbs() gave a {c.TypeId}, not a B-spline")
    else:
        c = c.copy()
    if c.isPeriodic():
        c.setNotPeriodic()        # keeps the curve, but leaves unclamped end knots
    mults = c.getMultiplicities()
    knots = c.getKnots()
    if not (mults[0] == mults[-1] == c.Degree + 1 and knots[0] == a and knots[-1] == b):
        c.segment(a, b)           # clamps: end knots of multiplicity degree + 1
    mults = c.getMultiplicities()
    if c.isPeriodic() or mults[0] != c.Degree + 1 or mults[-1] != c.Degree + 1:
        raise ValueError(f"could not clamp the B-spline (multiplicities {mults})")
    return c


def _edge_deviation(edge, curve: NurbsCurve, size):
    """Largest distance of ``curve`` from the original ``edge``, by an independent route.

    First try the identity parametrization (lines, B-splines and Beziers keep it),
    else project the samples onto the edge's own curve (conics change the
    parametrization: rational vs angle).  The ends must meet the edge's vertices.
    """
    a, b = curve.domain
    spans = sorted(set(float(k) for k in curve.knots))
    us = np.unique(np.concatenate([np.linspace(s0, s1, 6) for s0, s1 in
                                   zip(spans[:-1], spans[1:])]))
    pts = curve.evaluate(us)
    ea, eb = edge.ParameterRange
    same = max((edge.valueAt(float(u)) - _vec(p)).Length for u, p in zip(us, pts)) \
        if (abs(ea - a) <= 1e-12 * max(1, abs(a)) and abs(eb - b) <= 1e-12 * max(1, abs(b))) \
        else math.inf
    if same <= EXACT_RTOL * size:
        return same
    geom = edge.Curve
    dev = 0.0
    for p in pts:
        v = _vec(p)
        try:
            dist = (geom.value(geom.parameter(v)) - v).Length
        except Exception:            # no projection for this curve type: use the edge
            dist = edge.distToShape(Part.Vertex(v))[0]
        dev = max(dev, dist)
    p0, p1 = _vec(pts[0]), _vec(pts[-1])
    e0, e1 = edge.valueAt(ea), edge.valueAt(eb)
    dev = max(dev, min(max((p0 - e0).Length, (p1 - e1).Length),
                       max((p0 - e1).Length, (p1 - e0).Length)))
    # the samples must cover the edge, not another part of its base curve
    mid = edge.valueAt(0.5 * (ea + eb))
    dense = curve.evaluate(np.linspace(a, b, 401))
    near = float(np.min(np.linalg.norm(dense - np.array([mid.x, mid.y, mid.z]), axis=1)))
    if near > edge.Length / 200 + 1e-9 * size:     # far beyond the sample spacing
        dev = max(dev, near)
    return dev


def curve_from_edge(edge, size=None):
    """``(NurbsCurve, report)`` for one edge: exact rational B-spline via ``toNurbs``.

    The curve runs along the edge's orientation (reversed edges give reversed
    curves) and covers the edge's parameter range; ``report["exact"]`` is False
    when OCC could only approximate the edge (offset curves etc.).
    """
    size = size if size is not None else max(_bbox_size(edge), 1e-300)
    ctype = type(edge.Curve).__name__
    length = edge.Length
    if getattr(edge, "Degenerated", False) or length <= 1e-12 * size:
        raise ValueError(f"edge of type {ctype} is degenerate (length {length:.3g}); "
                         "remove zero-length edges and coincident points from the sketch")
    try:
        bc = _clamped_bspline(edge)
        curve = curve_from_bspline(bc)
    except ValueError as exc:
        raise ValueError(f"edge of type {ctype}: cannot convert to a B-spline ({exc}); "
                         "replace it by lines, arcs, conics or B-splines") from None
    reversed_ = edge.Orientation == "Reversed"
    dev = _edge_deviation(edge, curve, size)
    exact = dev <= EXACT_RTOL * size
    if reversed_:
        curve = _reverse_curve(curve)
    rep = {"type": ctype, "exact": exact, "deviation": dev, "reversed": reversed_,
           "degree": curve.degree, "poles": len(curve.poles)}
    if not exact:
        rep["message"] = (f"edge of type {ctype} is only approximated by a degree "
                          f"{curve.degree} B-spline (deviation {dev:.3g}, "
                          f"{dev / size:.2g} of the profile size); the Bewegflaeche "
                          "of this edge is not exact - use lines, arcs, conics or "
                          "B-splines instead")
    return curve, rep


def _ordered_edges(shape):
    """Edges wire by wire in connection order, then loose edges."""
    edges, seen = [], set()
    for w in shape.Wires:
        for e in w.OrderedEdges:
            h = e.hashCode()
            if h not in seen:
                seen.add(h)
                edges.append(e)
    for e in shape.Edges:
        if e.hashCode() not in seen and all(not e.isSame(x) for x in edges):
            edges.append(e)
    return edges


def profile_from_shape(shape, strict=False) -> Profile:
    """The exact profile curves of a sketch or Part shape: one :class:`NurbsCurve` per edge.

    ``shape`` is a ``Part.Shape`` (in global coordinates) or a document object
    with a ``Shape`` (a Sketch, also inside a Body: its global placement is
    applied).  Lines, arcs, circles, ellipses, parabolas, hyperbolas, Beziers
    and B-splines convert exactly (MATH.md §2); periodic B-splines are clamped.
    Every conversion is checked against the original edge; approximated edges
    raise ValueError with ``strict=True``, else an
    :class:`InexactConversionWarning` (see ``Profile.warnings``).

    Raises ValueError for an empty shape, a shape without edges (points only)
    and degenerate edges, saying how to fix the sketch.
    """
    shp, label, holds = _resolve_shape(shape)
    if shp.isNull() or not shp.Edges:
        nv = 0 if shp.isNull() else len(shp.Vertexes)
        what = "is empty" if shp.isNull() and (not holds or holds.startswith(" (0 ")) \
            else "has no edges"
        if holds.startswith(" (0 "):
            holds = " (no geometry)"
        if nv:
            holds = holds or f" (only {nv} vertex/vertices)"
        raise ValueError(f"profile_from_shape: {label} {what}{holds}; a profile needs "
                         "curves: draw lines, arcs, circles, conics or B-splines (not as "
                         "construction geometry) and recompute")
    size = _bbox_size(shp)
    if size <= 1e-300:
        raise ValueError(f"profile_from_shape: {label} has zero extent (all edges "
                         "degenerate); draw a profile of non-zero size")
    curves, report = [], []
    for i, e in enumerate(_ordered_edges(shp)):
        try:
            c, rep = curve_from_edge(e, size)
        except ValueError as exc:
            raise ValueError(f"profile_from_shape: {label}, edge {i + 1}: {exc}") from None
        rep["edge"] = i
        if "message" in rep:
            rep["message"] = f"{label}, edge {i + 1}: " + rep["message"]
        curves.append(c)
        report.append(rep)
    prof = Profile(curves, report, size)
    for msg in prof.warnings:
        if strict:
            raise ValueError("profile_from_shape: " + msg)
        warnings.warn(msg, InexactConversionWarning, stacklevel=2)
        _console_warning(msg)
    return prof


def sweep_shape(motion, profile, t_range=None, full=False, mode="faces", strict=False):
    """Bewegfläche of a sketch/shape/curves under ``motion`` as a Part shape (one step).

    ``profile``: a document object, ``Part.Shape``, NurbsCurve or list of them.
    Uses ``RationalMotion.sweep`` (exact, MATH.md §2) and :func:`to_shape`.  A
    straight-line profile still sweeps, with the sweep's StraightProfileWarning
    (Folgerung 8, seed 000, excludes lines), echoed to the FreeCAD console.
    """
    import RationalMotion as rm
    if isinstance(profile, NurbsCurve):
        curves = [profile]
    elif isinstance(profile, (list, tuple)) and profile and \
            all(isinstance(c, NurbsCurve) for c in profile):
        curves = list(profile)
    else:
        curves = list(profile_from_shape(profile, strict=strict))
    kw = {"full": True} if full else {"t_range": t_range}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        surfaces = rm.sweep(motion, curves, **kw)
    seen = set()
    for w in caught:
        if str(w.message) not in seen:
            seen.add(str(w.message))
            warnings.warn(w.message, w.category, stacklevel=2)
            _console_warning(str(w.message))
    return to_shape(surfaces, mode=mode)


# ---------------------------------------------------------------------------
# STEP
def write_step(shapes, path):
    """Write Part shapes (or NurbsSurfaces, converted exactly) to a STEP file; returns path."""
    if isinstance(shapes, (Part.Shape, NurbsSurface)):
        shapes = [shapes]
    parts = []
    for s in shapes:
        if isinstance(s, NurbsSurface):
            parts.append(to_face(s))
        elif isinstance(s, Part.Shape):
            parts.append(s)
        else:
            raise TypeError(f"write_step: cannot write {type(s).__name__}; give Part shapes "
                            "or NurbsSurfaces")
    if not parts:
        raise ValueError("write_step: nothing to write")
    path = os.fspath(path)
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    shape = parts[0] if len(parts) == 1 else Part.Compound(parts)
    shape.exportStep(path)
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        raise OSError(f"write_step: OCC wrote nothing to {path}")
    return path


def read_step(path):
    """Read a STEP file into one Part shape."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"read_step: no such file {path!r}")
    shape = Part.Shape()
    shape.read(path)
    if shape.isNull():
        raise ValueError(f"read_step: {path} holds no shape")
    return shape
