"""OCP / cadquery backend: exact OCC B-spline faces, edges and STEP, without FreeCAD.

The same data as the FreeCAD backend (``RationalMotion.app.part``), handed to
OCC through OCP (the bindings cadquery uses): a Bewegfläche
``x(t, v) = B(t) . p(v)`` (seed 000, Folgerung 8; MATH.md §2) becomes a
``Geom_BSplineSurface`` with exactly the poles ``P_ij = B_i . p_j``, weights,
knots and multiplicities of the :class:`~RationalMotion.NurbsSurface`.

OCP is imported on first use, so ``import RationalMotion`` never needs it.
This module never imports FreeCAD: FreeCAD's Part and OCP link different OCC
versions and must not share a process.

>>> import RationalMotion as rm, RationalMotion.ocp as ro           # doctest: +SKIP
>>> face = ro.to_cadquery(rm.sweep(rm.motions.darboux(), circle, (-1, 2)))  # doctest: +SKIP
"""
from __future__ import annotations

import os

import numpy as np

from .nurbs import NurbsCurve, NurbsSurface, knots_with_multiplicities

__all__ = ["to_bspline_surface", "to_face", "to_bspline_curve", "to_edge", "to_cadquery",
           "write_step", "read_step", "surface_from_bspline", "surface_from_face"]


def _ocp():
    try:
        import OCP  # noqa: F401
    except ImportError:
        raise ImportError("RationalMotion.ocp needs OCP (the OCC bindings of cadquery): "
                          "`pip install cadquery` (or `make test-ocp`, which builds "
                          ".venv-cq)") from None
    from OCP import (BRep, BRepBuilderAPI, Geom, GeomAbs, GeomAdaptor, IFSelect, STEPControl,
                     TColgp, TColStd, TopAbs, TopExp, TopoDS, gp)
    return type("ocp", (), dict(BRep=BRep, BRepBuilderAPI=BRepBuilderAPI, Geom=Geom,
                                GeomAbs=GeomAbs, GeomAdaptor=GeomAdaptor, IFSelect=IFSelect,
                                STEPControl=STEPControl, TColgp=TColgp, TColStd=TColStd,
                                TopAbs=TopAbs, TopExp=TopExp, TopoDS=TopoDS, gp=gp))


def _real_array(values, o):
    arr = o.TColStd.TColStd_Array1OfReal(1, len(values))
    for i, x in enumerate(values, 1):
        arr.SetValue(i, float(x))
    return arr


def _int_array(values, o):
    arr = o.TColStd.TColStd_Array1OfInteger(1, len(values))
    for i, x in enumerate(values, 1):
        arr.SetValue(i, int(x))
    return arr


# ---------------------------------------------------------------------------- to OCC
def to_bspline_surface(surface: NurbsSurface):
    """``Geom_BSplineSurface`` with exactly the poles, weights, knots of ``surface``."""
    if not isinstance(surface, NurbsSurface):
        raise TypeError(f"to_face: expected a RationalMotion.NurbsSurface, got "
                        f"{type(surface).__name__}")
    o = _ocp()
    nu, nv = surface.poles.shape[:2]
    poles = o.TColgp.TColgp_Array2OfPnt(1, nu, 1, nv)
    weights = o.TColStd.TColStd_Array2OfReal(1, nu, 1, nv)
    for i in range(nu):
        for j in range(nv):
            x, y, z = (float(c) for c in surface.poles[i, j])
            poles.SetValue(i + 1, j + 1, o.gp.gp_Pnt(x, y, z))
            weights.SetValue(i + 1, j + 1, float(surface.weights[i, j]))
    uk, um = knots_with_multiplicities(surface.knots_u)
    vk, vm = knots_with_multiplicities(surface.knots_v)
    return o.Geom.Geom_BSplineSurface(poles, weights, _real_array(uk, o), _real_array(vk, o),
                                      _int_array(um, o), _int_array(vm, o),
                                      surface.degree_u, surface.degree_v, False, False)


def to_face(surface: NurbsSurface, tolerance=1e-7):
    """An exact ``OCP.TopoDS.TopoDS_Face`` over the full parameter rectangle of ``surface``."""
    o = _ocp()
    mk = o.BRepBuilderAPI.BRepBuilderAPI_MakeFace(to_bspline_surface(surface), tolerance)
    if not mk.IsDone():
        raise ValueError(f"to_face: OCC could not make a face (error {mk.Error()})")
    return mk.Face()


def to_bspline_curve(curve: NurbsCurve):
    """``Geom_BSplineCurve`` with exactly the poles, weights, knots of ``curve``."""
    if not isinstance(curve, NurbsCurve):
        raise TypeError(f"to_edge: expected a RationalMotion.NurbsCurve, got "
                        f"{type(curve).__name__}")
    o = _ocp()
    n = len(curve.poles)
    poles = o.TColgp.TColgp_Array1OfPnt(1, n)
    for i, p in enumerate(curve.poles, 1):
        poles.SetValue(i, o.gp.gp_Pnt(*(float(c) for c in p)))
    k, m = knots_with_multiplicities(curve.knots)
    return o.Geom.Geom_BSplineCurve(poles, _real_array(curve.weights, o), _real_array(k, o),
                                    _int_array(m, o), curve.degree, False)


def to_edge(curve: NurbsCurve):
    """An exact ``OCP.TopoDS.TopoDS_Edge`` of ``curve`` over its whole domain."""
    o = _ocp()
    mk = o.BRepBuilderAPI.BRepBuilderAPI_MakeEdge(to_bspline_curve(curve))
    if not mk.IsDone():
        raise ValueError(f"to_edge: OCC could not make an edge (error {mk.Error()})")
    return mk.Edge()


def to_cadquery(surface):
    """A ``cadquery.Face`` (or a list, for a list of surfaces) of the exact surface."""
    import cadquery as cq
    if isinstance(surface, NurbsSurface):
        return cq.Face(to_face(surface))
    return [to_cadquery(s) for s in surface]


# ---------------------------------------------------------------------------- STEP
def _as_topods(item, o):
    if isinstance(item, NurbsSurface):
        return to_face(item)
    if isinstance(item, NurbsCurve):
        return to_edge(item)
    wrapped = getattr(item, "wrapped", None)       # cadquery Shape / Workplane object
    if wrapped is not None and isinstance(wrapped, o.TopoDS.TopoDS_Shape):
        return wrapped
    if hasattr(item, "vals"):                       # cadquery Workplane
        return [_as_topods(v, o) for v in item.vals()]
    if isinstance(item, o.TopoDS.TopoDS_Shape):
        return item
    raise TypeError(f"write_step: cannot write {type(item).__name__}; give NurbsSurfaces, "
                    "NurbsCurves, TopoDS shapes or cadquery shapes")


def write_step(faces_or_shapes, path):
    """Write surfaces/curves/shapes to a STEP file (AP214, as is); returns ``path``."""
    o = _ocp()
    items = faces_or_shapes if isinstance(faces_or_shapes, (list, tuple)) else [faces_or_shapes]
    shapes = []
    for it in items:
        s = _as_topods(it, o)
        shapes.extend(s if isinstance(s, list) else [s])
    if not shapes:
        raise ValueError("write_step: nothing to write")
    if len(shapes) == 1:
        shape = shapes[0]
    else:
        shape = o.TopoDS.TopoDS_Compound()
        builder = o.BRep.BRep_Builder()
        builder.MakeCompound(shape)
        for s in shapes:
            builder.Add(shape, s)
    path = os.fspath(path)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    writer = o.STEPControl.STEPControl_Writer()
    if writer.Transfer(shape, o.STEPControl.STEPControl_AsIs) != o.IFSelect.IFSelect_RetDone:
        raise ValueError("write_step: OCC could not transfer the shape to STEP")
    if writer.Write(path) != o.IFSelect.IFSelect_RetDone:
        raise OSError(f"write_step: OCC could not write {path}")
    return path


def surface_from_bspline(bs) -> NurbsSurface:
    """:class:`NurbsSurface` of a ``Geom_BSplineSurface`` (periodic ones are clamped).

    OCC's STEP reader turns closed B-spline surfaces periodic; they are made
    non-periodic over the same parameter rectangle (``SetUNotPeriodic`` +
    ``Segment``), the same route as the FreeCAD backend's ``surface_from_face``.
    """
    if bs.IsUPeriodic() or bs.IsVPeriodic():
        u0, u1, v0, v1 = bs.Bounds()
        bs = bs.Copy()                 # OCP hands back the derived type, no DownCast needed
        if bs.IsUPeriodic():
            bs.SetUNotPeriodic()
        if bs.IsVPeriodic():
            bs.SetVNotPeriodic()
        bs.Segment(u0, u1, v0, v1)
    nu, nv = bs.NbUPoles(), bs.NbVPoles()
    poles = np.empty((nu, nv, 3))
    weights = np.empty((nu, nv))
    for i in range(nu):
        for j in range(nv):
            p = bs.Pole(i + 1, j + 1)
            poles[i, j] = (p.X(), p.Y(), p.Z())
            weights[i, j] = bs.Weight(i + 1, j + 1)

    def full(nk, knot, mult):
        out = []
        for i in range(1, nk + 1):
            out += [knot(i)] * mult(i)
        return out
    ku = full(bs.NbUKnots(), bs.UKnot, bs.UMultiplicity)
    kv = full(bs.NbVKnots(), bs.VKnot, bs.VMultiplicity)
    return NurbsSurface(bs.UDegree(), bs.VDegree(), ku, kv, poles, weights)


def surface_from_face(face) -> NurbsSurface:
    """:class:`NurbsSurface` of a B-spline ``TopoDS_Face`` (its location applied)."""
    o = _ocp()
    face = getattr(face, "wrapped", face)
    surf = o.BRep.BRep_Tool.Surface_s(o.TopoDS.TopoDS.Face_s(face))
    adaptor = o.GeomAdaptor.GeomAdaptor_Surface(surf)
    if adaptor.GetType() != o.GeomAbs.GeomAbs_BSplineSurface:
        raise ValueError(f"surface_from_face: the face carries a {adaptor.GetType()}, not a "
                         "B-spline surface")
    return surface_from_bspline(adaptor.BSpline())


def read_step(path):
    """The B-spline surfaces of a STEP file as :class:`NurbsSurface` data (poles, weights,
    knots), in file order; faces of other surface types are skipped."""
    o = _ocp()
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"read_step: no such file {path!r}")
    reader = o.STEPControl.STEPControl_Reader()
    if reader.ReadFile(path) != o.IFSelect.IFSelect_RetDone:
        raise ValueError(f"read_step: OCC could not read {path}")
    reader.TransferRoots()
    shape = reader.OneShape()
    out = []
    exp = o.TopExp.TopExp_Explorer(shape, o.TopAbs.TopAbs_FACE)
    while exp.More():
        face = o.TopoDS.TopoDS.Face_s(exp.Current())
        surf = o.BRep.BRep_Tool.Surface_s(face)
        adaptor = o.GeomAdaptor.GeomAdaptor_Surface(surf)
        if adaptor.GetType() == o.GeomAbs.GeomAbs_BSplineSurface:
            out.append(surface_from_bspline(adaptor.BSpline()))
        exp.Next()
    return out
