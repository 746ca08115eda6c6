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

Shells and solids are not sewn: consecutive profile edges sweep to faces that
share their boundary curves exactly (the images of one profile edge, the
trajectory of one vertex), so :func:`to_shape` writes the shell with one
TopoDS_Edge per distinct boundary in OCC's BRep format and reads it back
(``Shape.importBrepFromString``); sewing remains the fallback for topologies it
does not take (a vertex that does not move, three edges at a vertex).

What each OCC call is protected from (checked before the call, in Python):

=================================  =====================================================
OCC call                           refused up front
=================================  =====================================================
``BSplineSurface/Curve.build...``  degree > 25 (:func:`check_degree`; motion order and
(to_face, to_edge)                 profile degree), non-finite poles, weights <= 0
``Face.isValid`` (BRepCheck),      t-ranges doubles cannot resolve (:func:`check_t_range`:
sewing, BRep import                narrower than 1e-9 or 1e-9 |t|, which made isValid and
                                   sewing spin for ever), patches whose points all move
                                   less than 1e-7 (OCC's Precision::Confusion), profile
                                   edges shorter than 1e-7
``edge.toNurbs``, ``edge.Curve``,  edges shorter than 1e-7 or degenerate (refused before
``segment`` (profile_from_shape)   the first kernel call on the edge); any kernel
                                   exception becomes a message naming the edge
``importBrepFromString``           only data this module wrote: shared edges are matched
(shells, solids)                   within 1e-9 of the model size, caps only for planar
                                   closed wires; the result is checked with isValid() and
                                   rebuilt by sewing if it fails
``sewShape`` (fallback), caps      as above; a sewn shape is checked like the direct one
``Part.Solid``, ``Volume``         closed shells only (a wire that is open is left out
                                   with a note)
=================================  =====================================================

Every kernel exception that still escapes is turned into the project's words by
:func:`own_words` (the kernel's text goes to the Report view's log).

API used and checked on FreeCAD 0.20.2 (and present in 1.0):
``BSplineSurface.buildFromPolesMultsKnots(poles, umults, vmults, uknots,
vknots, uperiodic, vperiodic, udegree, vdegree, weights)``,
``BSplineCurve.buildFromPolesMultsKnots(poles, mults, knots, periodic, degree,
weights)``, ``Shape.toNurbs()``, ``BSplineCurve.setNotPeriodic()``,
``BSplineCurve.segment(u0, u1)``, ``Shape.sewShape()``,
``Shape.importBrepFromString(text, False)``.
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
           "Profile", "InexactConversionWarning", "check_t_range", "check_degree",
           "own_words"]

# a converted edge counts as exact when it deviates from the original geometry by less
# than this fraction of the profile size (exact conversions give ~1e-16, OCC's
# approximations of offset curves etc. ~1e-7 and worse)
EXACT_RTOL = 1e-10


class InexactConversionWarning(UserWarning):
    """An edge could only be approximated by a B-spline (e.g. an offset curve)."""


def _vec(p):
    return FreeCAD.Vector(float(p[0]), float(p[1]), float(p[2]))


def _console_log(msg):
    try:
        FreeCAD.Console.PrintLog("RationalMotion: " + msg + "\n")
    except Exception:          # console unavailable (never fatal)
        pass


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


# OCC's limits, checked before any kernel call (see "What each OCC call is protected from"
# in the module docstring)
OCC_MAX_DEGREE = 25          # Geom_BSplineCurve/Surface::MaxDegree()
OCC_CONFUSION = 1e-7         # Precision::Confusion(): OCC's smallest length
OCC_PCONFUSION = 1e-9        # Precision::PConfusion(): parameters closer than this are equal
T_RESOLUTION = 1e-9          # a t-range narrower than this fraction of |t| is refused


def check_t_range(t0, t1, what="the t-range"):
    """``(t0, t1)`` as floats, or ValueError for a range OCC or doubles cannot resolve.

    A range narrower than ``1e-9`` (OCC's parametric confusion) or than
    ``1e-9 |t|`` leaves fewer than 7 of the 16 digits of a double to describe the
    motion in it; OCC's checks then spin without end (t in [1e6, 1e6 + 1e-8]).

    >>> check_t_range(0, 1)
    (0.0, 1.0)
    """
    a, b = float(t0), float(t1)
    if not (math.isfinite(a) and math.isfinite(b)):
        raise ValueError(f"{what} [{t0}, {t1}] is not finite; give finite numbers")
    if not a < b:
        raise ValueError(f"{what}: TStart={a!r} must be smaller than TEnd={b!r}")
    scale = max(abs(a), abs(b))
    need = max(OCC_PCONFUSION, T_RESOLUTION * scale)
    if b - a < need:
        why = (f"at |t| = {scale:.3g} doubles resolve the motion only over ranges of at "
               f"least {T_RESOLUTION:g} |t|" if T_RESOLUTION * scale > OCC_PCONFUSION else
               f"OCC treats parameters closer than {OCC_PCONFUSION:g} as equal")
        raise ValueError(f"{what} [{a!r}, {b!r}] is only {b - a:.3g} wide: {why}; widen it "
                         f"to at least {need:.3g} (or move it nearer to t = 0)")
    return a, b


def check_degree(degree, what):
    """ValueError when ``degree`` exceeds OCC's B-spline limit (25), before any work.

    The surface of a motion of order m has degree m in t (Folgerung 8, seed 000).

    >>> check_degree(25, "a motion of order 25")          # OCC's limit: accepted
    """
    if degree > OCC_MAX_DEGREE:
        raise ValueError(f"{what} has degree {degree}; OCC's B-splines allow at most "
                         f"{OCC_MAX_DEGREE}: choose a motion "
                         f"of order <= {OCC_MAX_DEGREE} and profile curves of degree <= "
                         f"{OCC_MAX_DEGREE}")


def _polygon_lengths(P, axis):
    """Control-polygon lengths of the rows (axis=1) or columns (axis=0) of P (n, m, 3):
    upper bounds of the lengths of the iso-curves through them."""
    return np.linalg.norm(np.diff(P, axis=axis), axis=2).sum(axis=axis)


def _check_patches(surfs):
    """Refuse, before any OCC call, patches OCC cannot represent (see the module docstring)."""
    for k, s in enumerate(surfs):
        name = f"the Bewegflaeche of profile edge {k + 1}"
        check_degree(max(s.degree_u, s.degree_v), name)
        P = np.asarray(s.poles, dtype=float)
        W = np.asarray(s.weights, dtype=float)
        if not (np.all(np.isfinite(P)) and np.all(np.isfinite(W))):
            raise ValueError(f"{name} has non-finite poles (the motion overflows doubles on "
                             "this t-range); choose a range nearer to t = 0")
        if np.any(W <= 0):
            raise ValueError(f"{name} has non-positive weights; OCC needs positive ones "
                             "(please report this motion and range)")
        ku, kv = s.knots_u, s.knots_v
        check_t_range(ku[0], ku[-1])
        # L1 lengths of all control-polygon legs: an upper bound of every iso-curve's length
        if np.abs(np.diff(P, axis=0)).sum() < OCC_CONFUSION:
            raise ValueError(f"{name}: no point of the profile edge moves more than "
                             f"{OCC_CONFUSION:g} over t in [{float(ku[0])!r}, "
                             f"{float(ku[-1])!r}] (OCC's smallest length; the motion is "
                             "almost at rest there): choose a range where the profile moves")
        if np.abs(np.diff(P, axis=1)).sum() < OCC_CONFUSION:
            raise ValueError(f"profile edge {k + 1} is shorter than {OCC_CONFUSION:g} "
                             "(OCC's smallest length); delete it from the sketch")
        if not float(kv[-1]) - float(kv[0]) >= OCC_PCONFUSION * max(1.0, abs(float(kv[0]))):
            raise ValueError(f"profile edge {k + 1} has a parameter range of "
                             f"{float(kv[-1]) - float(kv[0]):.3g}, too short for OCC; "
                             "redraw the edge")


def _face(surface, k=None):
    try:
        return to_face(surface)
    except (ValueError, TypeError):
        raise
    except Exception as exc:                      # OCC's own text stays out of the reason
        _console_log(f"to_face: OCC: {exc}")
        which = f"profile edge {k + 1}" if k is not None else "a patch"
        raise ValueError(f"OCC could not make a face of the Bewegflaeche of {which} "
                         f"(bidegree ({surface.degree_u}, {surface.degree_v}), "
                         f"{surface.pole_count} poles); check that edge for tiny or "
                         "overlapping pieces") from None


def _sew(faces, tol):
    """Sew ``faces`` (BRepBuilderAPI_Sewing); returns the list of shells."""
    sewn = Part.Compound(faces).copy()
    try:
        sewn.sewShape(tol)
    except TypeError:                    # older signature without a tolerance
        sewn.sewShape()
    if sewn.Shells:
        # sewing leaves faces it could not join (three at one edge) outside the shells
        shells = list(sewn.Shells)
        inside = {f.hashCode() for sh in shells for f in sh.Faces}
        return shells + [Part.Shell([f]) for f in sewn.Faces if f.hashCode() not in inside]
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


def _sewn_shape(faces, mode, size, tol):
    """The sewing route (BRepBuilderAPI_Sewing): kept for topologies the shared-edge
    builder does not take (a vertex that does not move, three edges at one vertex,
    patches with different t-knots)."""
    if mode == "shell":
        shells = _sew(faces, tol)
        return shells[0] if len(shells) == 1 else Part.Compound(shells)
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
            except Exception:
                raise ValueError(f"to_shape(mode='solid'): no planar cap at t={u}; "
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
    return _checked_solid(Part.Solid(shells[0]))


def _checked_solid(solid):
    if solid.Volume < 0:
        solid.reverse()
    if not solid.isValid():
        raise ValueError("to_shape(mode='solid'): the closed shell does not bound a valid "
                         "solid; the sweep probably intersects itself (or the profile "
                         "does) - use mode='shell' or a shorter t-range")
    return solid


# ---------------------------------------------------------------------------
# Shells without sewing.  Consecutive profile edges sweep to patches that share their
# boundary curves exactly: the t-boundaries u = t0, t1 of patch j are the images of
# profile edge j, its v-boundaries the trajectories B(t) . p of its end points (the same
# rational curve for both patches at a shared vertex: the homogeneous columns B_i . p
# differ by the vertex weight only).  The topology is therefore known in advance, and
# the shell is written directly in OCC's BRep format (one TopoDS_Edge per distinct
# boundary curve, 2D lines as pcurves, caps with their exact pcurves) and read by
# BRepTools::Read - no sewing, no projection, no approximation.
class _Unshareable(Exception):
    """The patches need the sewing route (a topology the direct builder does not take)."""


def _r(x):
    return repr(float(x))


class _BRepText:
    """OCC's BRep text format (CASCADE Topology V1), written record by record.

    Shapes are numbered in writing order; the format refers to them counted from the
    end, so references are resolved in :meth:`text`.
    """

    def __init__(self):
        self.c2d, self.c3d, self.surfaces, self.shapes = [], [], [], []
        self._lines, self._knots = {}, {}

    def _knot_text(self, knots):
        key = id(knots)
        if key not in self._knots:
            vals, mults = knots_with_multiplicities(knots)
            self._knots[key] = (len(vals), " ".join(f"{k!r} {m}" for k, m in zip(vals, mults)),
                                knots)          # the array is kept alive with its id
        return self._knots[key][:2]

    def _bspline(self, degree, knots, poles, weights):
        nk, kn = self._knot_text(knots)
        body = "  ".join(" ".join(map(repr, p)) + " " + repr(w)
                         for p, w in zip(poles.tolist(), weights.tolist()))
        return f"7 1 0  {degree} {len(weights)} {nk}  {body}\n {kn}\n"

    def curve(self, degree, knots, poles, weights):
        self.c3d.append(self._bspline(degree, knots, poles, weights))
        return len(self.c3d)

    def curve2d(self, degree, knots, poles, weights):
        self.c2d.append(self._bspline(degree, knots, poles, weights))
        return len(self.c2d)

    def line2d(self, p, d):
        text = f"1 {_r(p[0])} {_r(p[1])} {_r(d[0])} {_r(d[1])}\n"
        if text not in self._lines:           # the same iso-line serves many patches
            self.c2d.append(text)
            self._lines[text] = len(self.c2d)
        return self._lines[text]

    def surface(self, s):
        uk, um = knots_with_multiplicities(s.knots_u)
        vk, vm = knots_with_multiplicities(s.knots_v)
        nu, nv = s.poles.shape[:2]
        PW = np.concatenate([np.asarray(s.poles, dtype=float),
                             np.asarray(s.weights, dtype=float)[..., None]], axis=2)
        rows = "\n".join("  ".join(" ".join(map(repr, p)) for p in row)
                         for row in PW.tolist())
        self.surfaces.append(
            f"9 1 1 0 0 {s.degree_u} {s.degree_v} {nu} {nv} {len(uk)} {len(vk)} {rows}\n"
            + "".join(f"{k!r} {m}\n" for k, m in zip(uk, um)) + "\n"
            + "".join(f"{k!r} {m}\n" for k, m in zip(vk, vm)) + "\n")
        return len(self.surfaces)

    def plane(self, o, n, x, y):
        self.surfaces.append("1 " + " ".join(_r(c) for c in (*o, *n, *x, *y)) + "\n")
        return len(self.surfaces)

    def _shape(self, head, refs, flags="0101000"):
        self.shapes.append((head, flags, list(refs)))
        return len(self.shapes)

    def vertex(self, p, tol):
        return self._shape(f"Ve\n{_r(tol)}\n{_r(p[0])} {_r(p[1])} {_r(p[2])}\n0 0\n", (),
                           "0101101")

    def edge(self, c3d, first, last, pcurves, v_first, v_last, tol):
        """``pcurves``: (c2d, surface) pairs, or (c2d_forward, c2d_reversed, surface) for
        a seam (the first 2D curve is the one of the edge's forward use)."""
        lines = [f"Ed\n {_r(tol)} 1 1 0\n1  {c3d} 0 {_r(first)} {_r(last)}\n"]
        for pc in pcurves:
            if len(pc) == 2:
                lines.append(f"2  {pc[0]} {pc[1]} 0 {_r(first)} {_r(last)}\n")
            else:
                lines.append(f"3  {pc[0]} {pc[1]}C0 {pc[2]} 0 {_r(first)} {_r(last)}\n")
        lines.append("0\n")
        return self._shape("".join(lines), [(1, v_first), (-1, v_last)])

    def wire(self, edges):
        return self._shape("Wi\n", edges, "0101100")

    def face(self, surface, wire, tol, natural=True):
        return self._shape(f"Fa\n{int(natural)}  {_r(tol)} {surface} 0\n", [(1, wire)])

    def shell(self, faces, closed):
        return self._shape("Sh\n", faces, "0101100" if closed else "0101000")

    def solid(self, shell):
        return self._shape("So\n", [(1, shell)], "0101000")

    def compound(self, children):
        return self._shape("Co\n", [(1, c) for c in children], "0101000")

    def text(self):
        n = len(self.shapes)
        out = ["CASCADE Topology V1, (c) Matra-Datavision\nLocations 0\n",
               f"Curve2ds {len(self.c2d)}\n", *self.c2d,
               f"Curves {len(self.c3d)}\n", *self.c3d,
               "Polygon3D 0\nPolygonOnTriangulations 0\n",
               f"Surfaces {len(self.surfaces)}\n", *self.surfaces,
               "Triangulations 0\n\n", f"TShapes {n}\n"]
        for head, flags, refs in self.shapes:
            sub = " ".join(f"{'+' if o > 0 else '-'}{n - i + 1} 0" for o, i in refs)
            out.append(f"{head}\n{flags}\n{sub} *\n")
        out.append(f"\n+1 0 \n")
        return "".join(out)


def _same_curve(Pa, Wa, Pb, Wb, tol):
    """Are two rational control polygons the same curve (poles within tol, weights
    proportional)?  Returns the pole gap, or None."""
    if Pa.shape != Pb.shape:
        return None
    gap = float(np.max(np.linalg.norm(Pa - Pb, axis=1)))
    if gap > tol:
        return None
    wa, wb = Wa / Wa[0], Wb / Wb[0]
    if np.max(np.abs(wa - wb) / np.maximum(np.abs(wa), np.abs(wb))) > 1e-9:
        return None
    return gap


def _match_ends(P, W, tol):
    """Pairs of patch ends (node 2j + side: side 0 the column v = v0, 1 the column
    v = v1) that sweep the same vertex, as ``mate[node] = other node``; the largest
    pole gap of the pairs."""
    corners = np.array([Pj[0, -side] for Pj in P for side in (0, 1)])
    cell = 4.0 * tol
    keys = [tuple(int(x) for x in k) for k in np.floor(corners / cell).tolist()]
    pts = corners.tolist()
    buckets = {}
    for node, key in enumerate(keys):
        buckets.setdefault(key, []).append(node)
    offsets = [(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)]
    mate, gap = {}, 0.0
    for node, key in enumerate(keys):
        found = []
        c = pts[node]
        for d in offsets:
            for other in buckets.get((key[0] + d[0], key[1] + d[1], key[2] + d[2]), ()):
                if other != node and math.dist(pts[other], c) <= tol:
                    found.append(other)
        if len(found) > 1:
            raise _Unshareable("three or more profile edges meet at one vertex")
        if not found:
            continue
        other = found[0]
        if other < node:                          # the pair was checked from the other end
            continue
        (j, side), (k, sk) = divmod(node, 2), divmod(other, 2)
        g = _same_curve(P[j][:, -side], W[j][:, -side], P[k][:, -sk], W[k][:, -sk], tol)
        if g is None:
            raise _Unshareable("two patches meet at a vertex without sharing its trajectory")
        mate[node], mate[other] = other, node
        gap = max(gap, g)
    return mate, gap


def _orient(n, mate):
    """``(flip, components)``: a consistent orientation of each connected wire (patch j
    reversed when ``flip[j]``) and the patches of each wire, in wire order for a loop."""
    flip = [None] * n
    comps = []
    for j0 in range(n):
        if flip[j0] is not None:
            continue
        flip[j0] = False
        comp, todo = [j0], [j0]
        while todo:
            j = todo.pop()
            for side in (0, 1):
                other = mate.get(2 * j + side)
                if other is None:
                    continue
                k, sk = divmod(other, 2)
                want = flip[j] if sk != side else (not flip[j])
                if flip[k] is None:
                    flip[k] = want
                    comp.append(k)
                    todo.append(k)
                elif flip[k] != want:
                    raise _Unshareable("the profile wire cannot be oriented")
        closed = all((2 * j + side) in mate for j in comp for side in (0, 1))
        if closed:                                # walk the loop in the direction of j0
            order, j, side = [j0], j0, 1
            while True:
                k, sk = divmod(mate[2 * j + side], 2)
                if k == j0:
                    break
                order.append(k)
                j, side = k, 1 - sk
            if len(order) != len(comp):
                raise _Unshareable("the profile wire is not a simple loop")
            comp = order
        else:
            comp.sort()
        comps.append((comp, closed))
    return flip, comps


def _cap_plane(P, W, surfs, comp, flip, row, size):
    """(origin, normal, xdir, ydir, deviation) of the plane of the moved profile loop at
    u = t0 (row 0) or t1 (row -1), oriented so that the cap wire runs counterclockwise."""
    pts = np.concatenate([P[j][row] for j in comp])
    o = pts.mean(axis=0)
    _, sv, vt = np.linalg.svd(pts - o, full_matrices=False)
    x, nrm = vt[0], vt[2]
    dev = float(np.max(np.abs((pts - o) @ nrm)))
    if dev > 1e-9 * size:
        return None
    y = np.cross(nrm, x)
    # signed area of the cap wire (edges in cap order and orientation) in (x, y), from
    # the control polygons (a rational B-spline loop winds like its control polygon; the
    # solid check below catches a profile where it would not)
    seq = comp if row == 0 else comp[::-1]
    forward = [(not flip[j]) if row == 0 else flip[j] for j in seq]
    q = np.concatenate([P[j][row] if f else P[j][row][::-1] for j, f in zip(seq, forward)])
    q = q - o
    qx, qy = q @ x, q @ y
    area = 0.5 * float(np.sum(qx * np.roll(qy, -1) - np.roll(qx, -1) * qy))
    if area < 0:
        nrm, y = -nrm, -y
    return o, nrm, x, y, dev


def _shared_edge_shape(surfs, mode, size, tol, notes):
    """The shell (mode 'shell') or solid (mode 'solid') of the patches, one per connected
    profile wire (a Compound for several), written with shared boundary edges."""
    n = len(surfs)
    du, ku = surfs[0].degree_u, np.asarray(surfs[0].knots_u, dtype=float)
    for s in surfs[1:]:
        if s.degree_u != du or not np.array_equal(np.asarray(s.knots_u, dtype=float), ku):
            raise _Unshareable("the patches have different t-knots")
    u0, u1 = float(ku[0]), float(ku[-1])
    P = [np.asarray(s.poles, dtype=float) for s in surfs]
    W = [np.asarray(s.weights, dtype=float) for s in surfs]
    for j in range(n):
        if min(_polygon_lengths(P[j][:, [0, -1]], 0)) < OCC_CONFUSION:
            raise _Unshareable("a profile vertex does not move (a degenerate edge)")
    closed_u = [_same_curve(P[j][0], W[j][0], P[j][-1], W[j][-1], tol) is not None
                for j in range(n)]
    if any(closed_u) and not all(closed_u):
        raise _Unshareable("some patches are closed in t, others are not")
    closed_u = all(closed_u)
    mate, gap = _match_ends(P, W, tol)
    flip, comps = _orient(n, mate)
    solid = mode == "solid"
    planes = {}
    deviation = gap
    if solid and not closed_u:
        for ci, (comp, closed) in enumerate(comps):
            if not closed:
                continue
            for row in (0, -1):
                pl = _cap_plane(P, W, surfs, comp, flip, row, size)
                if pl is None:
                    raise ValueError(f"to_shape(mode='solid'): the wire of profile edges "
                                     f"{_edge_list(comp)} is not planar, so it has no cap; "
                                     "use mode='shell' or a planar profile")
                planes[(ci, row)] = pl
                deviation = max(deviation, pl[4])
    etol = max(OCC_CONFUSION, 2.0 * deviation)
    out = _BRepText()
    # one vertex per swept profile vertex and end of the range (one if closed in t)
    root = {node: min(node, mate.get(node, node)) for node in range(2 * n)}
    verts = {}
    for node in sorted(set(root.values())):
        j, side = divmod(node, 2)
        v0 = out.vertex(P[j][0, -side], etol)
        verts[node] = (v0, v0 if closed_u else out.vertex(P[j][-1, -side], etol))
    sid = [out.surface(s) for s in surfs]
    plane_id = {key: out.plane(*pl[:4]) for key, pl in planes.items()}
    comp_of = {j: ci for ci, (comp, _) in enumerate(comps) for j in comp}
    # trajectory edges, one per swept vertex
    traj = {}
    for node in sorted(set(root.values())):
        j, side = divmod(node, 2)
        members = [node] + ([mate[node]] if node in mate else [])
        c3 = out.curve(du, ku, P[j][:, -side], W[j][:, -side])
        pcs = []
        if len(members) == 2 and members[0] // 2 == members[1] // 2:      # a seam in v
            kv = surfs[j].knots_v
            pcs.append((out.line2d((0.0, kv[0]), (1.0, 0.0)),
                        out.line2d((0.0, kv[-1]), (1.0, 0.0)), sid[j]))
        else:
            for m in members:
                k, sk = divmod(m, 2)
                v = surfs[k].knots_v[-sk]
                pcs.append((out.line2d((0.0, v), (1.0, 0.0)), sid[k]))
        traj[node] = out.edge(c3, u0, u1, pcs, verts[node][0], verts[node][1], etol)
    # profile-image edges (u = t0, t1) and the faces
    faces, bottoms, tops = [], {}, {}
    for j, s in enumerate(surfs):
        kv = s.knots_v
        v0, v1 = float(kv[0]), float(kv[-1])
        a, b = root[2 * j], root[2 * j + 1]
        ci = comp_of[j]
        isos = []
        for row, u in ((0, u0), (-1, u1)):
            c3 = out.curve(s.degree_v, kv, P[j][row], W[j][row])
            if closed_u:
                pcs = [(out.line2d((u1, 0.0), (0.0, 1.0)), out.line2d((u0, 0.0), (0.0, 1.0)),
                        sid[j])]
            else:
                pcs = [(out.line2d((u, 0.0), (0.0, 1.0)), sid[j])]
                pl = planes.get((ci, row))
                if pl is not None:
                    o, _, x, y, _ = pl
                    q = P[j][row] - o
                    pcs.append((out.curve2d(s.degree_v, kv, np.column_stack([q @ x, q @ y]),
                                            W[j][row]), plane_id[(ci, row)]))
            end = 1 if row == -1 and not closed_u else 0
            isos.append(out.edge(c3, v0, v1, pcs, verts[a][end], verts[b][end], etol))
            if closed_u:
                isos.append(isos[0])
                break
        bottoms[j], tops[j] = isos
        # counterclockwise in (u, v): v0-trajectory, top, v1-trajectory back, bottom back
        w = out.wire([(1, traj[a]), (1, tops[j]), (-1, traj[b]), (-1, bottoms[j])])
        faces.append(out.face(sid[j], w, etol))
    results, unsure = [], False
    for ci, (comp, closed) in enumerate(comps):
        if solid and not closed:
            if notes is not None:
                notes.append(f"the wire of profile edges {_edge_list(comp)} is open: no "
                             "solid for it (close it in the sketch, or use mode='shell')")
            continue
        members = [(-1 if flip[j] else 1, faces[j]) for j in comp]
        sign = 1
        if solid and not closed_u:
            for row in (0, -1):
                seq = comp if row == 0 else comp[::-1]
                cap = [((1 if not flip[j] else -1) if row == 0 else
                        (-1 if not flip[j] else 1), (bottoms if row == 0 else tops)[j])
                       for j in seq]
                members.append((1, out.face(plane_id[(ci, row)], out.wire(cap), etol,
                                            natural=False)))
            # outward normals: the cap at t0 must face away from the solid, which lies
            # where the trajectories go (dx/dt at t0 ~ P_1j - P_0j)
            go = np.concatenate([(P[j][1] - P[j][0]) @ planes[(ci, 0)][1] for j in comp])
            if abs(go.sum()) > 0.5 * np.abs(go).sum():
                sign = -1 if go.sum() > 0 else 1
            else:
                unsure = True
        elif solid:
            unsure = True
        members = [(sign * o, f) for o, f in members]
        sh = out.shell(members, closed and (closed_u or solid))
        results.append(out.solid(sh) if solid else sh)
    if not results:
        raise ValueError("to_shape(mode='solid'): no wire of the profile is closed, so "
                         "nothing bounds a solid; close the sketch or use mode='shell'")
    if len(results) > 1:
        out.compound(results)
    shape = Part.Shape()
    shape.importBrepFromString(out.text(), False)
    return shape, unsure


def _edge_list(comp):
    idx = sorted(j + 1 for j in comp)
    if idx == list(range(idx[0], idx[-1] + 1)) and len(idx) > 2:
        return f"{idx[0]}-{idx[-1]}"
    return ", ".join(map(str, idx))


def own_words(error, what="the shape"):
    """The reason for a failed recompute, in the project's words.

    ValueError carries the project's own message.  Anything else came from the kernel
    (``Part.OCCError``, ``RuntimeError``, "NCollection_Array1::Create", ...): its text
    goes to the Report view's log, the reason says what failed and what to try.

    >>> own_words(ValueError("TStart=1 must be smaller than TEnd=0"))
    'TStart=1 must be smaller than TEnd=0'
    """
    if isinstance(error, ValueError) and str(error).strip():
        return str(error)
    _console_log(f"{what}: {type(error).__name__}: {error}")
    return (f"OCC failed while building {what} (an internal kernel error, details in the "
            "Report view's log); check the profile for tiny, overlapping or "
            "self-intersecting edges, try a shorter t-range, or use Mode 'faces'")


def to_shape(surfaces, mode="faces", tolerance=None, notes=None, check=True):
    """A Part shape from one or more Bewegfläche patches.

    ``mode="faces"``: the exact faces (a single Face, or a Compound of them).
    ``mode="shell"``: one shell per connected profile wire (a Compound for several).
    Consecutive edges of a profile sweep to faces that share the curves
    ``B(t) . p(v_k)`` exactly; the shell is built from those shared edges
    (no sewing, see ``_shared_edge_shape``).
    ``mode="solid"``: each closed wire's shell closed by two caps, the planar face of
    the profile moved by ``B(t0)`` and ``B(t1)`` (bounded by the exact iso-curves
    ``u = t0, t1``), or no caps when the sweep is closed in ``t`` (``full=True``).
    An open wire gives no solid (a note in ``notes``, a list, says which); a profile
    with no closed wire, a non-planar one or a sweep that intersects itself gives no
    valid solid: ValueError says which, use ``mode="shell"``.

    Patches OCC cannot take (degree > 25, a t-range doubles cannot resolve, a
    boundary shorter than OCC's tolerance 1e-7) are refused before any kernel call.
    Shells and solids are checked (``isValid()``, ``check=True``): a shape that fails
    is built again by OCC's sewing, whose result must pass the same check.
    """
    surfs = _flatten_surfaces(surfaces)
    if not surfs:
        raise ValueError("to_shape: no surfaces given; sweep at least one profile curve")
    if mode not in ("faces", "shell", "solid"):
        raise ValueError(f"to_shape: mode={mode!r}; choose 'faces', 'shell' or 'solid'")
    _check_patches(surfs)
    if mode == "faces":
        faces = [_face(s, k) for k, s in enumerate(surfs)]
        return faces[0] if len(faces) == 1 else Part.Compound(faces)
    pts = np.concatenate([np.asarray(s.poles, dtype=float).reshape(-1, 3) for s in surfs])
    size = max(float(np.linalg.norm(np.ptp(pts, axis=0))), 1e-300)
    tol = tolerance if tolerance is not None else max(OCC_CONFUSION, 1e-9 * size)
    try:
        shape, unsure = _shared_edge_shape(surfs, mode, size, tol, notes)
    except _Unshareable as why:
        _console_log(f"to_shape: sewing the faces ({why})")
        shape = None
    if shape is not None:
        if shape.isNull():
            raise ValueError("to_shape: OCC read no shape from the shared-edge shell; "
                             "please report this profile")
        shape = _typed(shape)
        if mode == "solid" and unsure:
            solids = []
            for so in (shape.Solids if shape.ShapeType == "Compound" else [shape]):
                if so.Volume < 0:
                    so.reverse()
                solids.append(so)
            shape = solids[0] if len(solids) == 1 else Part.Compound(solids)
        if not check or shape.isValid():
            return shape
        _console_log("to_shape: the shared-edge shape is not valid; sewing the faces")
    faces = [_face(s, k) for k, s in enumerate(surfs)]
    shape = _sewn_shape(faces, mode, size, tol)
    if check and mode == "shell" and not shape.isValid():
        raise ValueError("OCC reports the sewn shell as invalid; check the profile for "
                         "tiny or overlapping edges, or use mode='faces'")
    return shape


def _typed(shape):
    """The Part.Shell/Solid/Compound object of a generic Part.Shape."""
    t = shape.ShapeType
    if t == "Shell":
        return shape.Shells[0]
    if t == "Solid":
        return shape.Solids[0]
    return shape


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
    # OCC 7.8 (FreeCAD 1.0): toNurbs of a B-spline edge that carries a display mesh
    # (the GUI tessellates every shown shape) gives an edge whose curve cannot be read;
    # a copy has no mesh
    nshape = edge.copy().toNurbs()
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
    grid = np.linspace(a, b, 201)            # dense: spacing well below edge.Length / 200
    both = curve.evaluate(np.concatenate([us, grid]))    # one evaluation for both uses
    pts, dense = both[:len(us)], both[len(us):]
    ea, eb = edge.ParameterRange
    same = max((edge.valueAt(float(u)) - _vec(p)).Length for u, p in zip(us, pts)) \
        if (abs(ea - a) <= 1e-12 * max(1, abs(a)) and abs(eb - b) <= 1e-12 * max(1, abs(b))) \
        else math.inf
    if same <= EXACT_RTOL * size:
        return same
    geom = edge.Curve
    if isinstance(geom, Part.Circle):    # circles and arcs: the distance in closed form
        c, n = geom.Center, geom.Axis
        d = pts - np.array([c.x, c.y, c.z])
        h = d @ (np.array([n.x, n.y, n.z]) / n.Length)
        rho = np.sqrt(np.maximum(np.einsum("ij,ij->i", d, d) - h * h, 0.0))
        dev = float(np.max(np.hypot(rho - geom.Radius, h)))
    else:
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
    # OCC cannot even read the curve of some tiny edges: length first, then the type
    try:
        length = float(edge.Length)
    except Exception:
        length = 0.0
    try:
        ctype = type(edge.Curve).__name__
    except Exception:
        ctype = "unreadable curve"
    if getattr(edge, "Degenerated", False) or length <= 1e-12 * size:
        raise ValueError(f"edge of type {ctype} is degenerate (length {length:.3g}); "
                         "remove zero-length edges and coincident points from the sketch")
    if length < OCC_CONFUSION:
        raise ValueError(f"edge of type {ctype} is only {length:.3g} long, shorter than "
                         f"OCC's tolerance {OCC_CONFUSION:g}; delete it from the sketch (or "
                         "merge its end points)")
    if ctype in ("Line", "LineSegment"):
        return _line_curve(edge, ctype, size)
    try:
        bc = _clamped_bspline(edge)
        curve = curve_from_bspline(bc)
    except ValueError as exc:
        raise ValueError(f"edge of type {ctype}: cannot convert to a B-spline ({exc}); "
                         "replace it by lines, arcs, conics or B-splines") from None
    except Exception as exc:                  # OCC's own text goes to the log only
        _console_log(f"curve_from_edge: OCC: {exc}")
        raise ValueError(f"edge of type {ctype} (length {length:.3g}): OCC could not "
                         "convert it to a B-spline; redraw it, or replace it by lines, "
                         "arcs, conics or B-splines") from None
    check_degree(curve.degree, f"edge of type {ctype}")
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


def _line_curve(edge, ctype, size):
    """A straight edge as the degree-1 B-spline through its ends (what toNurbs gives,
    without its cost: a profile of 200 lines converts 5x faster).  A line's
    parametrization is affine, so the curve agrees with ``edge.valueAt`` at every
    parameter; checked at the midpoint."""
    a, b = edge.ParameterRange
    p0, p1, pm = edge.valueAt(a), edge.valueAt(b), edge.valueAt(0.5 * (a + b))
    dev = ((p0 + p1) * 0.5 - pm).Length
    poles = [(p0.x, p0.y, p0.z), (p1.x, p1.y, p1.z)]
    reversed_ = edge.Orientation == "Reversed"
    if reversed_:
        poles = poles[::-1]
    curve = NurbsCurve(1, [a, a, b, b], poles, [1.0, 1.0])
    exact = dev <= EXACT_RTOL * size
    rep = {"type": ctype, "exact": exact, "deviation": dev, "reversed": reversed_,
           "degree": 1, "poles": 2}
    if not exact:
        rep["message"] = (f"edge of type {ctype} is not straight in its parametrization "
                          f"(deviation {dev:.3g}); please report this sketch")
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


def profile_from_shape(shape, strict=False, label=None, edge_names=None) -> Profile:
    """The exact profile curves of a sketch or Part shape: one :class:`NurbsCurve` per edge.

    ``shape`` is a ``Part.Shape`` (in global coordinates) or a document object
    with a ``Shape`` (a Sketch, also inside a Body: its global placement is
    applied).  Lines, arcs, circles, ellipses, parabolas, hyperbolas, Beziers
    and B-splines convert exactly (MATH.md §2); periodic B-splines are clamped.
    Every conversion is checked against the original edge; approximated edges
    raise ValueError with ``strict=True``, else an
    :class:`InexactConversionWarning` (see ``Profile.warnings``).

    Raises ValueError for an empty shape, a shape without edges (points only),
    degenerate edges and edges shorter than OCC's tolerance (1e-7), naming the
    edge (``Edge7``, the shape's own numbering, or ``edge_names[i]`` for the
    ``i``-th edge of ``shape.Edges``) and saying how to fix the sketch.
    ``label`` names the shape in messages (default: the object's label).
    """
    shp, own_label, holds = _resolve_shape(shape)
    label = label or own_label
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
    index = {e.hashCode(): k for k, e in enumerate(shp.Edges)}
    names = list(edge_names or [])
    try:
        ordered = _ordered_edges(shp)
    except Exception as exc:                      # OCC cannot order some tiny edges
        _console_log(f"profile_from_shape: OCC: {exc}")
        ordered = list(shp.Edges)
    for i, e in enumerate(ordered):
        k = index.get(e.hashCode())
        name = (names[k] if k is not None and k < len(names) else
                f"Edge{k + 1}" if k is not None else "an edge")
        try:
            c, rep = curve_from_edge(e, size)
        except ValueError as exc:
            raise ValueError(f"profile_from_shape: {label}, {name} (edge {i + 1} along the "
                             f"profile): {exc}") from None
        except Exception as exc:                  # never OCC's text as the reason
            _console_log(f"profile_from_shape: OCC: {exc}")
            raise ValueError(f"profile_from_shape: {label}, {name} (edge {i + 1} along the "
                             "profile): OCC could not read this edge; redraw it or delete "
                             "it") from None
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
