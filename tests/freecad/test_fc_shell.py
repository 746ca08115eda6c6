"""Shells and solids without sewing (RationalMotion/app/part.py, issue 11), in freecadcmd.

    freecadcmd -P tests/freecad -t test_fc_shell -M .

The shell is written from shared edges.  The checks go by other routes:
- topology, counted with OCC's own ancestry (``ancestorsOfType``): in a closed
  profile's shell every vertex trajectory bounds exactly two faces, in a solid
  every edge does (a closed 2-manifold);
- the faces: the poles, weights and knots of every face equal those of the
  plain face ``Part.Face(surface)`` of the same patch (nothing re-approximated);
- volumes: a translation along a line sweeps a region of area ``A`` to a prism
  of volume ``A |n . (c(t1) - c(t0))|`` (Cavalieri), ``c`` the path of the origin
  from ``Motion.pose``; other solids against OCC's sewing route and point tests
  (a moved interior point of the profile is inside);
- caps: the moved profile ``B(t0) . p`` lies on the cap's boundary, by the
  quaternion sandwich of tests/helpers.py (eqs. 10-12).
"""
import math
import os
import sys
import unittest
import warnings

import numpy as np

import FreeCAD
import Part
import Sketcher

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
TESTS = os.path.dirname(HERE)
if TESTS not in sys.path:
    sys.path.insert(0, TESTS)

import RationalMotion as rm                       # noqa: E402
from RationalMotion import app                    # noqa: E402
from RationalMotion.app import part as P          # noqa: E402
from helpers import moved_point                   # noqa: E402

V = FreeCAD.Vector


def sweep(M, shape, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        S = rm.sweep(M, list(P.profile_from_shape(shape)), **kw)
    return S if isinstance(S, list) else [S]


def surface_data(face):
    s = face.Surface
    return (s.UDegree, s.VDegree, tuple(s.getUKnots()), tuple(s.getVKnots()),
            tuple(s.getUMultiplicities()), tuple(s.getVMultiplicities()),
            np.array([[(p.x, p.y, p.z) for p in row] for row in s.getPoles()]),
            np.array(s.getWeights()))


def same_data(a, b):
    return a[:6] == b[:6] and np.array_equal(a[6], b[6]) and np.array_equal(a[7], b[7])


def face_counts(shape):
    """For every edge of ``shape``: the number of faces it bounds."""
    return [len(shape.ancestorsOfType(e, Part.Face)) for e in shape.Edges]


def polygon_wire(n, r=1.0, cx=3.0):
    ang = np.linspace(0, 2 * np.pi, n + 1)[:-1]
    pts = [V(cx + r * math.cos(a), 0, r * math.sin(a)) for a in ang]
    return Part.makePolygon(pts + [pts[0]]), pts


def half_disc():
    return Part.Wire([Part.LineSegment(V(2, 0, 0), V(3, 0, 0)).toShape(),
                      Part.Arc(V(3, 0, 0), V(2.5, 0, 0.5), V(2, 0, 0)).toShape()])


def bspline_50_knots():
    """A cubic B-spline with 50 distinct knots (48 interior, simple) from (2, 0, 0) to
    (4, 0, 0) above the x-axis, closed by the segment back."""
    n_knots = 50
    n_poles = n_knots + 2                         # clamped cubic: sum(mults) - 4
    xs = np.linspace(2, 4, n_poles)
    zs = 0.5 + 0.2 * np.sin(np.linspace(0, 6 * np.pi, n_poles))
    zs[0] = zs[-1] = 0.0
    bs = Part.BSplineCurve()
    bs.buildFromPolesMultsKnots([V(x, 0, z) for x, z in zip(xs, zs)],
                                [4] + [1] * (n_knots - 2) + [4],
                                list(np.linspace(0, 1, n_knots)), False, 3)
    return bs, Part.LineSegment(V(4, 0, 0), V(2, 0, 0))


class ShellCase(unittest.TestCase):
    def assertFacesAsBefore(self, shape, S):
        """Every face of ``shape`` on a B-spline surface is one of the plain faces."""
        before = [surface_data(P.to_face(s)) for s in S]
        got = [surface_data(f) for f in shape.Faces
               if f.Surface.TypeId == "Part::GeomBSplineSurface"]
        self.assertEqual(len(got), len(before))
        unmatched = list(range(len(before)))
        for g in got:
            hit = [i for i in unmatched if same_data(g, before[i])]
            self.assertTrue(hit, "a face differs from Part.Face(surface)")
            unmatched.remove(hit[0])


class SharedEdges(ShellCase):
    def test_closed_polygon_shell_shares_trajectories(self):
        w, pts = polygon_wire(12)
        S = sweep(rm.motions.darboux(), w, t_range=(-1, 2))
        shell = P.to_shape(S, "shell")
        self.assertEqual(shell.ShapeType, "Shell")
        self.assertTrue(shell.isValid())
        self.assertFalse(shell.isClosed())               # open at t0 and t1
        self.assertFacesAsBefore(shell, S)
        # 12 trajectories (two faces each) + 24 profile images (one face each)
        counts = face_counts(shell)
        self.assertEqual(sorted(counts), [1] * 24 + [2] * 12)
        self.assertEqual(len(shell.Vertexes), 24)
        # a shared edge is the trajectory of its vertex: B(t) . p at the edge's ends
        M = rm.motions.darboux()
        for e in shell.Edges:
            if len(shell.ancestorsOfType(e, Part.Face)) == 2:
                a, b = e.ParameterRange
                self.assertEqual((a, b), (-1.0, 2.0))
                p = e.valueAt(-1.0)
                start = min(pts, key=lambda q: np.linalg.norm(
                    moved_point(M, (q.x, q.y, q.z), -1.0) - (p.x, p.y, p.z)))
                for t in (-1.0, 0.3, 2.0):
                    q = e.valueAt(t)
                    ref = moved_point(M, (start.x, start.y, start.z), t)
                    self.assertLess(np.linalg.norm(ref - (q.x, q.y, q.z)), 1e-12 * 10)

    def test_closed_polygon_solid_is_closed_manifold(self):
        w, _ = polygon_wire(12)
        S = sweep(rm.motions.darboux(), w, t_range=(-1, 2))
        solid = P.to_shape(S, "solid")
        self.assertEqual(solid.ShapeType, "Solid")
        self.assertTrue(solid.isValid())
        self.assertEqual(len(solid.Faces), 14)
        self.assertEqual(set(face_counts(solid)), {2})  # every edge between two faces
        self.assertTrue(solid.Shells[0].isClosed())
        self.assertGreater(solid.Volume, 0)
        self.assertFacesAsBefore(solid, S)
        sewn = P._sewn_shape([P.to_face(s) for s in S], "solid", 10.0, 1e-7)
        self.assertAlmostEqual(solid.Volume, sewn.Volume, delta=1e-4 * sewn.Volume)

    def test_translation_prism_volume(self):
        # c(t) = (t, t, 0) / 1: a straight translation; the profile lies in y = 0
        M = rm.motions.translation([[0, 1], [0, 1], [0]])
        w, _ = polygon_wire(40, r=1.0)
        area = Part.Face(w).Area
        for t0, t1 in ((0, 1), (-0.5, 2)):
            solid = P.to_shape(sweep(M, w, t_range=(t0, t1)), "solid")
            self.assertTrue(solid.isValid())
            c0, c1 = M.pose(t0)[1], M.pose(t1)[1]
            expected = area * abs(c1[1] - c0[1])       # the normal of the profile is y
            self.assertAlmostEqual(solid.Volume, expected, delta=1e-7 * expected)
            inside = (c0 + c1) / 2 + np.array([3.0, 0, 0])
            self.assertTrue(solid.isInside(V(*inside), 1e-9, True))

    def test_half_disc_caps_and_point_inside(self):
        M = rm.motions.darboux()
        w = half_disc()
        S = sweep(M, w, t_range=(-0.5, 0.5))
        solid = P.to_shape(S, "solid")
        self.assertTrue(solid.isValid())
        self.assertEqual(len(solid.Faces), 4)
        self.assertEqual(set(face_counts(solid)), {2})
        planar = [f for f in solid.Faces if f.Surface.TypeId == "Part::GeomPlane"]
        self.assertEqual(len(planar), 2)
        prof = P.profile_from_shape(w)
        for t in (-0.5, 0.5):
            q0 = moved_point(M, prof[0].evaluate(prof[0].domain[0]), t)
            cap = min(planar, key=lambda f: f.distToShape(Part.Vertex(V(*q0)))[0])
            for c in prof:
                for v in np.linspace(*c.domain, 5):
                    x = V(*moved_point(M, c.evaluate(v), t))
                    self.assertLessEqual(cap.OuterWire.distToShape(Part.Vertex(x))[0], 1e-9)
        self.assertTrue(solid.isInside(V(*moved_point(M, (2.5, 0, 0.2), 0.0)), 1e-9, True))
        self.assertFalse(solid.isInside(V(*moved_point(M, (2.5, 0, 0.7), 0.0)), 1e-9, True))

    def test_reversed_edges_in_the_wire(self):
        # edges of one loop drawn head to tail and tail to tail: faces get flipped
        e1 = Part.LineSegment(V(2, 0, 0), V(3, 0, 0)).toShape()
        e2 = Part.LineSegment(V(2, 0, 1), V(3, 0, 0)).toShape()
        e3 = Part.LineSegment(V(2, 0, 1), V(2, 0, 0)).toShape()
        S = sweep(rm.motions.darboux(), Part.Compound([e1, e2, e3]), t_range=(0, 1))
        solid = P.to_shape(S, "solid")
        self.assertTrue(solid.isValid())
        self.assertEqual(set(face_counts(solid)), {2})
        self.assertGreater(solid.Volume, 0)

    def test_whole_motion_closed_shell_and_solid(self):
        M = rm.motions.darboux()
        # seams: the trajectory of a closed edge's vertex and the profile image (t = -1
        # meets t = 3) bound one face twice, OCC counts that face once
        for shape, n, counts in ((Part.Circle(V(3, 0, 0), V(0, 1, 0), 1.0).toShape(), 1,
                                  [1, 1]), (half_disc(), 2, [1, 1, 2, 2])):
            S = sweep(M, shape, full=True)
            shell = P.to_shape(S, "shell")
            self.assertTrue(shell.isValid())
            self.assertTrue(shell.isClosed())
            self.assertEqual(sorted(face_counts(shell)), counts)
            solid = P.to_shape(S, "solid")
            self.assertTrue(solid.isValid())
            self.assertEqual(len(solid.Faces), n)
            self.assertGreater(solid.Volume, 0)
            self.assertFacesAsBefore(solid, S)

    def test_three_edges_at_a_vertex_still_sews(self):
        # a T: not a manifold wire, built by the sewing fallback
        edges = [Part.LineSegment(V(2, 0, 0), V(3, 0, 0)).toShape(),
                 Part.LineSegment(V(3, 0, 0), V(4, 0, 0)).toShape(),
                 Part.LineSegment(V(3, 0, 0), V(3, 0, 1)).toShape()]
        S = sweep(rm.motions.darboux(), Part.Compound(edges), t_range=(0, 1))
        shell = P.to_shape(S, "shell")
        self.assertTrue(shell.isValid())
        self.assertEqual(len(shell.Faces), 3)          # no face is lost


class Disconnected(ShellCase):
    def test_line_and_circle(self):
        M = rm.motions.darboux()
        prof = Part.Compound([Part.LineSegment(V(5, 0, 0), V(6, 0, 1)).toShape(),
                              Part.Circle(V(3, 0, 0), V(0, 1, 0), 1.0).toShape()])
        S = sweep(M, prof, t_range=(0, 1))
        shell = P.to_shape(S, "shell")
        self.assertEqual(shell.ShapeType, "Compound")
        self.assertEqual(len(shell.Shells), 2)
        self.assertTrue(shell.isValid())
        notes = []
        solid = P.to_shape(S, "solid", notes=notes)
        self.assertEqual(solid.ShapeType, "Solid")       # the circle only
        self.assertTrue(solid.isValid())
        self.assertEqual(len(notes), 1)
        self.assertIn("open", notes[0])
        self.assertIn("profile edges 1", notes[0])

    def test_two_closed_wires_give_two_solids(self):
        M = rm.motions.darboux()
        w1, _ = polygon_wire(5, r=0.5, cx=3.0)
        w2, _ = polygon_wire(7, r=0.5, cx=6.0)
        solid = P.to_shape(sweep(M, Part.Compound([w1, w2]), t_range=(0, 1)), "solid")
        self.assertEqual(solid.ShapeType, "Compound")
        self.assertEqual(len(solid.Solids), 2)
        self.assertTrue(solid.isValid())
        self.assertEqual(sorted(len(s.Faces) for s in solid.Solids), [7, 9])
        self.assertTrue(all(s.Volume > 0 for s in solid.Solids))

    def test_only_open_wires_refuse_solid(self):
        S = sweep(rm.motions.darboux(),
                  Part.Arc(V(3, 0, 0), V(2.5, 0, 0.5), V(2, 0, 0)).toShape(), t_range=(0, 1))
        with self.assertRaises(ValueError) as ctx:
            P.to_shape(S, "solid")
        self.assertIn("mode='shell'", str(ctx.exception))


class SketchProfiles(ShellCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("Shell")

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)

    def test_200_edge_sketch_solid(self):
        sk = self.doc.addObject("Sketcher::SketchObject", "Poly200")
        _, pts = polygon_wire(200)
        pts = [V(p.x, p.z, 0) for p in pts]              # in the sketch plane
        for i in range(200):
            sk.addGeometry(Part.LineSegment(pts[i], pts[(i + 1) % 200]))
        for i in range(200):
            sk.addConstraint(Sketcher.Constraint("Coincident", i, 2, (i + 1) % 200, 1))
        self.doc.recompute()
        m = app.make_motion(self.doc, rm.motions.darboux())
        s = app.make_sweep(self.doc, m, sk, t_range=(-1, 2), mode="solid")
        self.assertEqual(s.Status, "OK", s.Status)
        shape = s.Shape
        self.assertEqual(len(shape.Solids), 1)
        self.assertTrue(shape.isValid())
        self.assertEqual(len(shape.Faces), 202)
        self.assertEqual(len(shape.Edges), 600)
        self.assertEqual(set(face_counts(shape)), {2})
        self.assertGreater(shape.Volume, 0)
        s.Mode = "faces"
        self.doc.recompute()
        faces = [surface_data(f) for f in s.Shape.Faces]
        solid_faces = [surface_data(f) for f in shape.Faces
                       if f.Surface.TypeId == "Part::GeomBSplineSurface"]
        self.assertEqual(len(faces), 200)
        for g in solid_faces:
            self.assertTrue(any(same_data(g, f) for f in faces))

    def test_bspline_with_50_knots(self):
        sk = self.doc.addObject("Sketcher::SketchObject", "Spline")
        bs, line = bspline_50_knots()
        # the sketch plane is z = 0: draw in (x, z) -> (x, y)
        poles = [V(p.x, p.z, 0) for p in bs.getPoles()]
        b2 = Part.BSplineCurve()
        b2.buildFromPolesMultsKnots(poles, bs.getMultiplicities(), bs.getKnots(), False, 3)
        sk.addGeometry(b2)
        sk.addGeometry(Part.LineSegment(V(4, 0, 0), V(2, 0, 0)))
        self.doc.recompute()
        self.assertEqual(len(sk.Shape.Edges[0].Curve.getKnots()), 50)
        m = app.make_motion(self.doc, rm.motions.darboux())
        for mode, kind in (("shell", "Shell"), ("solid", "Solid")):
            s = app.make_sweep(self.doc, m, sk, t_range=(0, 1), mode=mode)
            self.assertEqual(s.Status, "OK", s.Status)
            self.assertEqual(s.Shape.ShapeType, kind)
            self.assertTrue(s.Shape.isValid())
            self.assertEqual(len(s.Shape.Edges), 6)
            S = s.Proxy.surfaces(s)
            self.assertFacesAsBefore(s.Shape, S)
        self.assertGreater(s.Shape.Volume, 0)
        self.assertEqual(set(face_counts(s.Shape)), {2})

    def test_line_plus_circle_sketch_object(self):
        sk = self.doc.addObject("Sketcher::SketchObject", "Two")
        sk.addGeometry(Part.LineSegment(V(5, 0, 0), V(6, 1, 0)))
        sk.addGeometry(Part.Circle(V(3, 0, 0), V(0, 0, 1), 1))
        self.doc.recompute()
        m = app.make_motion(self.doc, rm.motions.darboux())
        s = app.make_sweep(self.doc, m, sk, t_range=(0, 1), mode="shell")
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertEqual(len(s.Shape.Shells), 2)
        s.Mode = "solid"
        self.doc.recompute()
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertEqual(len(s.Shape.Solids), 1)
        self.assertIn("open", s.Info)


if __name__ == "__main__":
    unittest.main()
