"""The KeyframeMotion object (motion through poses, issue 9), headless in freecadcmd.

    freecadcmd -P tests/freecad -t test_fc_keyframe -M .

References: ``B(t) . p`` by the quaternion sandwich of eqs. 10-12 from the
normalized polynomials of the piece that holds t (tests/helpers.moved_point,
not the package's matrices); poses are compared with the keyframe objects' own
global Placements (FreeCAD's multVec); the Bewegfläche's points
``S(u, v)`` come from OCC's ``Surface.value``.  Tolerances: 1e-10 of the model
size.
"""
import os
import shutil
import sys
import tempfile
import unittest

import numpy as np

import FreeCAD
import Part

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
TESTS = os.path.dirname(HERE)
if TESTS not in sys.path:
    sys.path.insert(0, TESTS)

import RationalMotion as rm                                      # noqa: E402
from RationalMotion import app                                   # noqa: E402
from RationalMotion.app import part as P                         # noqa: E402
from RationalMotion.app.motion_object import core_motion, world_pose  # noqa: E402
from RationalMotion.app.proxy import is_motion                  # noqa: E402
from helpers import moved_point                                  # noqa: E402

V = FreeCAD.Vector
R = FreeCAD.Rotation
POSES = [((0, 0, 0), ((0, 0, 1), 0)), ((10, 0, 2), ((0, 0, 1), 40)),
         ((12, 9, 5), ((1, 1, 0), 75)), ((2, 13, 3), ((0, 1, 1), 150)),
         ((-6, 6, 0), ((1, 0, 0), 200))]
SIZE = 20.0
TOL = 1e-10 * SIZE
TESTPOINTS = np.array([[0.0, 0.0, 0.0], [3.0, 0.0, 0.0], [0.0, 2.0, -1.0]])


def vec(v):
    return np.array([v.x, v.y, v.z])


def global_placement(o):
    """The placement of o with its containers (App::Part), by FreeCAD's own parents."""
    pl = o.Placement
    for parent in o.InList:
        if parent.TypeId == "App::Part":
            pl = global_placement(parent).multiply(pl)
    return pl


def same_placement(a, b, tol=1e-12):
    return np.allclose(np.array(a.toMatrix().A), np.array(b.toMatrix().A), atol=tol)


def reference_point(motion, p, t):
    """B(t) . p from the piece holding t (local s = (t - t0)/(t1 - t0)) by eqs. 10-12."""
    if isinstance(motion, rm.Motion):
        return moved_point(motion, p, t)
    for t0, t1, piece in motion.pieces:
        if float(t0) <= t <= float(t1):
            return moved_point(piece, p, (t - float(t0)) / (float(t1) - float(t0)))
    raise AssertionError(f"t = {t} outside the pieces")


class KeyframeTest(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("Keyframes")
        self.tmp = tempfile.mkdtemp(prefix="rm_keyframe_")
        self.lcs = []
        for i, (c, (axis, angle)) in enumerate(POSES):
            o = self.doc.addObject("PartDesign::CoordinateSystem", f"LCS{i}")
            o.Placement = FreeCAD.Placement(V(*c), R(V(*axis), angle))
            self.lcs.append(o)
        self.doc.recompute()

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)
        shutil.rmtree(self.tmp, ignore_errors=True)

    # -- checks --------------------------------------------------------------------------
    def assertPosesHit(self, k, objects):
        M = core_motion(k)
        params = list(k.Parameters)
        self.assertEqual(len(params), len(objects))      # closed: the first pose again
        for t, o in zip(params, objects):
            pl = global_placement(o)
            for p in TESTPOINTS:
                np.testing.assert_allclose(reference_point(M, p, t), vec(pl.multVec(V(*p))),
                                           rtol=0, atol=TOL)

    def assertSurfaceIsBp(self, surf, k, circle):
        M = core_motion(k)
        c = P.profile_from_shape(circle)[0]
        faces = surf.Shape.Faces
        self.assertEqual(len(faces), 1)            # one NURBS surface over the whole spline
        face = faces[0]
        u0, u1, v0, v1 = face.ParameterRange
        self.assertAlmostEqual(u0, k.TStart, delta=1e-12)
        self.assertAlmostEqual(u1, k.TEnd, delta=1e-12)
        worst = 0.0
        for u in np.linspace(u0, u1, 13):
            for v in np.linspace(v0, v1, 7):
                x = reference_point(M, c.evaluate(v), u)
                worst = max(worst, np.abs(vec(face.Surface.value(u, v)) - x).max())
        self.assertLessEqual(worst, TOL, f"S(u, v) differs from B(u) p(v) by {worst:g}")

    def circle(self):
        c = self.doc.addObject("Part::Circle", "Circle")
        c.Radius = 1.5
        c.Placement = FreeCAD.Placement(V(0, 0, 0), R(V(0, 1, 0), 90))
        self.doc.recompute()
        return c

    # -- tests -----------------------------------------------------------------------------
    def test_spline_through_lcs_hits_the_poses(self):
        k = app.make_keyframe_motion(self.doc, self.lcs)
        self.assertEqual(k.Status, "OK")
        self.assertTrue(is_motion(k))
        self.assertEqual((k.Order, k.Class), (6, 3))      # C^2: cubic d, order 2k
        self.assertEqual((k.TStart, k.TEnd), (0.0, 1.0))
        self.assertPosesHit(k, self.lcs)
        self.assertIn("C^2", k.Classification)
        # world_pose (Animate) agrees with the reference between the keyframes
        pl = world_pose(k, 0.37)
        for p in TESTPOINTS:
            np.testing.assert_allclose(vec(pl.multVec(V(*p))),
                                       reference_point(core_motion(k), p, 0.37), atol=TOL)

    def test_polynomial_and_closed(self):
        k = app.make_keyframe_motion(self.doc, self.lcs[:3], kind="polynomial")
        self.assertEqual(k.Status, "OK")
        self.assertIsInstance(core_motion(k), rm.Motion)
        self.assertEqual(k.Class, 2)                      # ceil((3N - 3)/4) for N = 3
        self.assertPosesHit(k, self.lcs[:3])
        info = k.Proxy.classify(k)
        self.assertEqual((info["order"], info["klass"]), (k.Order, k.Class))
        c = app.make_keyframe_motion(self.doc, self.lcs, closed=True, name="Closed")
        self.assertEqual(c.Status, "OK")
        self.assertPosesHit(c, self.lcs + [self.lcs[0]])
        k.Closed = True
        self.doc.recompute()
        self.assertIn("needs Kind 'spline'", k.Status)

    def test_mixed_keyframe_objects(self):
        box = self.doc.addObject("Part::Box", "Box")
        box.Placement = FreeCAD.Placement(V(4, 4, 4), R(V(0, 0, 1), 30))
        link = self.doc.addObject("App::Link", "Link")
        link.LinkedObject = box
        link.Placement = FreeCAD.Placement(V(9, -3, 1), R(V(1, 0, 0), 60))
        sk = self.doc.addObject("Sketcher::SketchObject", "Sketch")
        sk.Placement = FreeCAD.Placement(V(-2, 5, 7), R(V(0, 1, 0), 20))
        part = self.doc.addObject("App::Part", "Part")
        part.Placement = FreeCAD.Placement(V(0, 0, 10), R(V(0, 0, 1), 90))
        inner = self.doc.addObject("PartDesign::CoordinateSystem", "Inner")
        inner.Placement = FreeCAD.Placement(V(3, 0, 0), R())
        part.addObject(inner)
        self.doc.recompute()
        objs = [self.lcs[0], box, link, sk, inner]
        k = app.make_keyframe_motion(self.doc, objs)
        self.assertEqual(k.Status, "OK")
        self.assertPosesHit(k, objs)          # inner: its global placement counts

    def test_moving_a_keyframe_recomputes_motion_and_surface(self):
        k = app.make_keyframe_motion(self.doc, self.lcs)
        circle = self.circle()
        surf = app.make_sweep(self.doc, k, circle)
        self.assertEqual(surf.Status, "OK", surf.Status)
        self.assertSurfaceIsBp(surf, k, circle)
        traj = app.make_trajectory(self.doc, k, V(0, 0, 0))
        self.assertEqual(traj.Status, "OK")
        before = vec(surf.Shape.Faces[0].Surface.value(0.5, 0.3))
        self.lcs[2].Placement = FreeCAD.Placement(V(15, 11, 8), R(V(0, 1, 0), 120))
        self.doc.recompute()
        self.assertEqual((k.Status, surf.Status, traj.Status), ("OK", "OK", "OK"))
        self.assertGreater(np.abs(vec(surf.Shape.Faces[0].Surface.value(0.5, 0.3)) -
                                  before).max(), 1e-3)
        self.assertPosesHit(k, self.lcs)
        self.assertSurfaceIsBp(surf, k, circle)
        # the trajectory of the origin passes through the moved keyframe's origin
        self.assertLess(traj.Shape.distToShape(Part.Vertex(V(15, 11, 8)))[0], TOL)

    def test_placements_from_the_console(self):
        pls = [o.Placement for o in self.lcs]
        k = app.make_keyframe_motion(self.doc, pls, continuity=1)
        self.assertEqual((k.Status, k.Order, k.Class), ("OK", 4, 2))
        self.assertPosesHit(k, self.lcs)

    def test_save_reopen(self):
        k = app.make_keyframe_motion(self.doc, self.lcs, continuity=3)
        circle = self.circle()
        surf = app.make_sweep(self.doc, k, circle)
        params = list(k.Parameters)
        path = os.path.join(self.tmp, "keyframes.FCStd")
        self.doc.saveAs(path)
        names = (k.Name, surf.Name)
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(path)
        k2, s2 = (self.doc.getObject(n) for n in names)
        self.lcs = [self.doc.getObject(f"LCS{i}") for i in range(len(POSES))]
        self.assertEqual([o.Name for o in k2.Keyframes], [o.Name for o in self.lcs])
        self.assertEqual(k2.Continuity, 3)
        self.lcs[1].Placement = FreeCAD.Placement(V(9, 1, 1), R(V(0, 0, 1), 50))
        self.doc.recompute()
        self.assertEqual((k2.Status, s2.Status), ("OK", "OK"))
        self.assertNotEqual(list(k2.Parameters), params)
        self.assertPosesHit(k2, self.lcs)
        self.assertSurfaceIsBp(s2, k2, self.doc.getObject("Circle"))

    def test_undo(self):
        self.doc.UndoMode = 1
        k = app.make_keyframe_motion(self.doc, self.lcs)
        old = self.lcs[3].Placement
        self.doc.openTransaction("move")
        self.lcs[3].Placement = FreeCAD.Placement(V(0, 20, 0), R())
        self.doc.commitTransaction()
        self.doc.recompute()
        moved = list(k.Parameters)
        self.doc.undo()
        self.doc.recompute()
        self.assertTrue(same_placement(self.lcs[3].Placement, old))
        self.assertNotEqual(list(k.Parameters), moved)
        self.assertPosesHit(k, self.lcs)
        name = k.Name
        self.doc.undo()                               # the creation
        self.assertIsNone(self.doc.getObject(name))

    def test_bad_input(self):
        group = self.doc.addObject("App::DocumentObjectGroup", "Group")
        with self.assertRaisesRegex(ValueError, "'Group' has no Placement"):
            app.make_keyframe_motion(self.doc, [self.lcs[0], group])
        with self.assertRaisesRegex(ValueError, "at least 2 poses, got 1"):
            app.make_keyframe_motion(self.doc, [self.lcs[0]])
        with self.assertRaisesRegex(ValueError, "kind 'bezier' unknown"):
            app.make_keyframe_motion(self.doc, self.lcs, kind="bezier")
        self.assertEqual([o for o in self.doc.Objects if o.Name.startswith("Keyframe")], [])
        k = app.make_keyframe_motion(self.doc, self.lcs[:2])
        self.assertEqual(k.Status, "OK")
        k.Keyframes = [self.lcs[0]]
        self.doc.recompute()
        self.assertIn("at least 2 poses", k.Status)
        k.Keyframes = self.lcs[:3]
        k.Parametrization = "custom"
        k.Parameters = [0.0, 0.5]
        self.doc.recompute()
        self.assertIn("Parameters has 2 value(s) for 3 poses", k.Status)
        k.Parameters = [0.0, 0.5, 0.5]
        self.doc.recompute()
        self.assertTrue(k.Status.startswith("Invalid"), k.Status)
        # a Bewegfläche on the invalid motion says why, no crash
        surf = app.make_sweep(self.doc, k, self.circle())
        self.assertTrue(surf.Status.startswith("Invalid"), surf.Status)

    def test_axodes_need_a_polynomial_keyframe_motion(self):
        # keyframes turning about the origin: the polynomial interpolant is spherical
        for o, angle in zip(self.lcs, (0, 40, 80, 130)):
            o.Placement = FreeCAD.Placement(V(0, 0, 0), R(V(0, 1, 1), angle))
        k = app.make_keyframe_motion(self.doc, self.lcs[:4])
        a = app.make_axodes(self.doc, k)
        self.doc.recompute()
        self.assertIn("is a spline keyframe motion", a.Status)
        self.assertIn("set its Kind to 'polynomial'", a.Status)
        self.assertTrue(a.Shape.isNull())                 # nothing half built
        k.Kind = "polynomial"
        self.doc.recompute()
        self.assertEqual((k.Status, a.Status), ("OK", "OK"))
        self.assertEqual(len(a.Shape.Faces), 2)
        # both cones contain the instantaneous axis at Time (seed 000 §6): its direction
        # from two poses of the motion close to Time, by FreeCAD's rotation algebra
        t, h = a.Time, 1e-5
        turn = world_pose(k, t + h).Rotation.multiply(world_pose(k, t - h).Rotation.inverted())
        axis = turn.Axis
        side = axis.cross(V(1, 0, 0) if abs(axis.x) < 0.9 else V(0, 1, 0))
        r = 0.05 * a.Length.Value
        for face in a.Shape.Faces:
            on = min(face.distToShape(Part.Vertex(axis * s))[0] for s in (r, -r))
            self.assertLess(on, 1e-6 * r)
            off = face.distToShape(Part.Vertex(V(0, 0, 0) + side.normalize() * r))[0]
            self.assertGreater(off, 1e-3 * r)            # the check can fail

    def test_displayed_bspline_edge_converts(self):
        # the GUI tessellates every shown edge; on OCC 7.8 (FreeCAD 1.0) toNurbs of such a
        # B-spline edge gave an unreadable curve ("OCC could not convert it to a B-spline")
        S = rm.motions.spherical(k=2, seed=1)
        c = S.trajectory((0, 0, 3), t_range=(0, 1))
        built = rm.NurbsCurve(c.degree, c.knots, np.asarray(c.poles, float) + [1, 2, 3],
                              c.weights)
        edge = P.to_edge(built)
        edge.tessellate(0.01)
        curve, rep = P.curve_from_edge(edge)
        self.assertTrue(rep["exact"], rep)
        us = np.linspace(0, 1, 9)
        np.testing.assert_allclose(curve.evaluate(us), [vec(edge.valueAt(u)) for u in us],
                                   rtol=0, atol=1e-12)
        self.assertEqual(curve.degree, 4)


if __name__ == "__main__":
    unittest.main()
