"""The document objects and the console API (RationalMotion/app), headless in freecadcmd.

    freecadcmd -P tests/freecad -t test_fc_objects -M .

Surfaces are checked by routes that do not go through the package's matrices:
a point ``S(u, v)`` of a face, moved back by the inverse pose at ``t = u``
(computed here with a quaternion sandwich from the normalized polynomials, eqs.
10-12), must lie on the sketch's own edges (OCC's analytic projection on lines
and circles); and ``S(u, v)`` must equal ``B(u) . p(v)`` for the exact profile
curve ``p``.  Tolerances are 1e-10 of the model size.
"""
import json
import math
import os
import shutil
import sys
import tempfile
import unittest
from fractions import Fraction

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

import RationalMotion as rm                                   # noqa: E402
from RationalMotion import app                                # noqa: E402
from RationalMotion.app import part as P                      # noqa: E402
from RationalMotion.app.links import link_sub_items          # noqa: E402
from RationalMotion.app.motion_object import (MotionProxy, core_motion,  # noqa: E402
                                              COEFFICIENT_PROPERTIES)
from RationalMotion.app.surface_object import MotionSurfaceProxy        # noqa: E402
from RationalMotion.app.trajectory_object import TrajectoryProxy        # noqa: E402
from RationalMotion.app.axodes_object import AxodesProxy                # noqa: E402
from helpers import horner, qmul, motion_polynomials   # noqa: E402,F401  (the references)

V = FreeCAD.Vector
RTOL = 1e-10


# ----------------------------------------------------------------------------- references
# horner, qmul and motion_polynomials: tests/helpers.py
def pose_ref(motion, t):
    """(R, tr) of B(t) from d, v0*, v by eqs. 10-12 (quaternion sandwich, not M.matrix)."""
    d, v0, v = motion_polynomials(motion, t)
    xi = d @ d
    dc = d * np.array([1, -1, -1, -1])
    R = np.column_stack([qmul(qmul(d, np.concatenate([[0.0], e])), dc)[1:] / xi
                         for e in np.eye(3)])
    return R, v / (v0 * xi)


def moved(motion, p, t):
    R, tr = pose_ref(motion, t)
    return R @ np.asarray(p, dtype=float) + tr


def vec(p):
    return np.array([p.x, p.y, p.z])


def size_of(shape):
    return max(shape.BoundBox.DiagonalLength, 1e-300)


def poles_weights(shape):
    """Poles and weights of every B-spline face, in face order."""
    out = []
    for f in shape.Faces:
        s = f.Surface
        out.append((np.array([[vec(p) for p in row] for row in s.getPoles()]),
                    np.array(s.getWeights())))
    return out


def profile_sketch(doc, name="Profile", r=1.0, x0=2.0):
    """An open profile: a line (2,0)-(4,0) and a half circle of radius r (named datum)."""
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.addGeometry(Part.LineSegment(V(x0, 0, 0), V(x0 + 2, 0, 0)))
    sk.addGeometry(Part.ArcOfCircle(Part.Circle(V(x0 + 2 + r, 0, 0), V(0, 0, 1), r), 0, math.pi))
    sk.addConstraint(Sketcher.Constraint("Coincident", 0, 2, 1, 2))
    sk.addConstraint(Sketcher.Constraint("Horizontal", 0))
    sk.addConstraint(Sketcher.Constraint("DistanceX", -1, 1, 0, 1, x0))
    sk.addConstraint(Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0))
    sk.addConstraint(Sketcher.Constraint("DistanceX", 0, 1, 0, 2, 2.0))
    c = sk.addConstraint(Sketcher.Constraint("Radius", 1, r))
    sk.renameConstraint(c, "R")
    doc.recompute()
    return sk


def polyline_sketch(doc, n, name="Poly"):
    """A zig-zag of n connected lines with one named datum (x of the first point)."""
    sk = doc.addObject("Sketcher::SketchObject", name)
    pts = [V(2 + i * 0.5, (i % 2) * 0.7, 0) for i in range(n + 1)]
    for i in range(n):
        sk.addGeometry(Part.LineSegment(pts[i], pts[i + 1]))
        if i:
            sk.addConstraint(Sketcher.Constraint("Coincident", i - 1, 2, i, 1))
    c = sk.addConstraint(Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 2.0))
    sk.renameConstraint(c, "X0")
    doc.recompute()
    return sk


class ObjectsCase(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("RMObjects")
        self.doc.UndoMode = 1
        self.tmp = tempfile.mkdtemp(prefix="rm_fc_objects_")

    def tearDown(self):
        try:
            FreeCAD.closeDocument(self.doc.Name)
        except Exception:
            pass
        shutil.rmtree(self.tmp, ignore_errors=True)

    # -- checks -------------------------------------------------------------------------
    def assertNoFreeCADError(self):
        for o in self.doc.Objects:
            self.assertNotIn("Invalid", o.State, f"{o.Name} is in FreeCAD's error state")

    def assertSurfaceOnProfile(self, surf, sketch, n=7):
        """Every sampled S(u, v), moved back by the reference pose at t = u, is on the sketch."""
        M = core_motion(surf.Motion)
        F = surf.Motion.FixedFrame
        shape = surf.Shape
        tol = RTOL * size_of(shape)
        edges = sketch.Shape.Edges
        self.assertTrue(shape.Faces)
        worst = 0.0
        for face in shape.Faces:
            u0, u1, v0, v1 = face.ParameterRange
            for u in np.linspace(u0, u1, n):
                if surf.WholeMotion:     # u in [-1, 3]: t = u, then t = 1/(2 - u) (MATH.md §2)
                    if abs(u - 2) < 1e-3:
                        continue
                    t = u if u <= 1 else 1 / (2 - u)
                else:
                    t = u
                R, tr = pose_ref(M, t)
                for v in np.linspace(v0, v1, n):
                    x = face.Surface.value(u, v)
                    xl = F.inverse().multVec(x)                     # fixed-frame coordinates
                    q = R.T @ (vec(xl) - tr)                         # back to the moving frame
                    qw = F.multVec(V(*q))                            # ... read in the world
                    d = min((vec(e.Curve.value(e.Curve.parameter(qw))) - vec(qw)).__abs__().max()
                            for e in edges)
                    worst = max(worst, d)
        self.assertLessEqual(worst, tol, f"surface leaves B(t).p(v) by {worst:g} > {tol:g}")
        return worst

    def assertSurfaceIsSweep(self, surf):
        """S(u, v) == F B(u) F^-1 p(v) for the exact profile curves (face by face)."""
        M = core_motion(surf.Motion)
        F = surf.Motion.FixedFrame
        curves = []
        for o, subs in link_sub_items(surf.Profile):
            curves += list(P.profile_from_shape(o.Shape if not subs else
                                                Part.Compound([o.Shape.getElement(s)
                                                               for s in subs])))
        tol = RTOL * size_of(surf.Shape)
        faces = surf.Shape.Faces
        self.assertEqual(len(faces), len(curves) * 1 if not surf.WholeMotion else len(faces))
        worst = 0.0
        for face in faces:
            u0, u1, v0, v1 = face.ParameterRange
            best = None
            for c in curves:             # the curve whose parameter range and points match
                if abs(c.domain[0] - v0) > 1e-12 or abs(c.domain[1] - v1) > 1e-12:
                    continue
                err = 0.0
                for u in np.linspace(u0, u1, 5):
                    for v in np.linspace(v0, v1, 5):
                        p = vec(F.inverse().multVec(V(*c.evaluate(v))))
                        x = F.multVec(V(*moved(M, p, u)))
                        err = max(err, np.abs(vec(face.Surface.value(u, v)) - vec(x)).max())
                best = err if best is None else min(best, err)
            self.assertIsNotNone(best, "no profile curve matches the face's v-range")
            worst = max(worst, best)
        self.assertLessEqual(worst, tol, f"S(u,v) differs from B(u)p(v) by {worst:g}")
        return worst

    # -- Motion ---------------------------------------------------------------------------
    def test_motion_object_exact_coefficients(self):
        M = rm.Motion(d=[[0, 1], [0], [0], [1]], v0=[Fraction(1, 2)], v=[[0], [0], [0, 3]])
        m = app.make_motion(self.doc, M)
        self.assertEqual(m.Status, "OK")
        self.assertEqual((m.Order, m.Class), (2, 1))
        self.assertIn("order 2, class 1", m.Classification)
        back = core_motion(m)
        self.assertEqual(back.coefficients(), M.coefficients())       # exact, no floats
        self.assertTrue(back.exact)
        self.assertNotIn("Shape", m.PropertiesList)                   # no shape of its own
        self.assertEqual(m.TypeId, "App::FeaturePython")

    def test_family_order_class_recipe(self):
        m = app.make_motion(self.doc, "twin_crank")
        self.assertEqual((m.Order, m.Class, m.Family), (4, 2, "twin_crank"))
        m.Order = 5                          # -> a generic motion of order 5, class 2
        self.doc.recompute()
        self.assertEqual((m.Order, m.Class, m.Family), (5, 2, "generic"))
        self.assertEqual(m.Status, "OK")
        before = [getattr(m, p) for p in COEFFICIENT_PROPERTIES]
        m.Class = 3                          # k > floor(5/2): refused, coefficients kept
        self.assertIn("exceeds floor(m/2)", m.Status)
        self.assertEqual([getattr(m, p) for p in COEFFICIENT_PROPERTIES], before)
        self.doc.recompute()
        self.assertEqual((m.Order, m.Class), (5, 2))
        m.V1 = "1, 2, 3"                     # hand edit: the family becomes custom
        self.assertEqual(m.Family, "custom")
        self.doc.recompute()
        self.assertEqual(m.Status, "OK")
        g = app.make_motion(self.doc, "generic", order=6, klass=3)
        self.assertEqual((g.Order, g.Class), (6, 3))
        self.assertNoFreeCADError()

    def test_classification_of_families(self):
        sph = app.make_motion(self.doc, "spherical")
        info = sph.Proxy.classify(sph)
        self.assertTrue(info["spherical"])
        self.assertIn("spherical", sph.Classification)
        pl = app.make_motion(self.doc, "planar")
        self.assertTrue(pl.Proxy.classify(pl)["planar"])
        sch = app.make_motion(self.doc, "schoenflies")
        self.assertTrue(sch.Proxy.classify(sch)["schoenflies"])
        cd = app.make_motion(self.doc, "cubic_darboux")
        self.assertEqual(len(cd.Proxy.classify(cd)["points_at_infinity"]), 1)   # m - 2k = 1

    # -- MotionSurface --------------------------------------------------------------------
    def test_sweep_matches_B_p(self):
        m = app.make_motion(self.doc, rm.motions.darboux())
        sk = profile_sketch(self.doc)
        s = app.make_sweep(self.doc, m, sk, t_range=(0, 1))
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertTrue(s.Shape.isValid())
        self.assertEqual(len(s.Shape.Faces), 2)
        self.assertSurfaceOnProfile(s, sk)
        self.assertSurfaceIsSweep(s)
        # u == t: the boundary u = t0 is the profile moved by B(t0)
        face = s.Shape.Faces[0]
        self.assertAlmostEqual(face.ParameterRange[0], 0.0, places=14)
        self.assertAlmostEqual(face.ParameterRange[1], 1.0, places=14)
        self.assertNoFreeCADError()

    def test_fixed_frame_conjugates(self):
        pl = FreeCAD.Placement(V(5, -3, 2), FreeCAD.Rotation(V(1, 2, 3), 40))
        m = app.make_motion(self.doc, rm.motions.twin_crank(), fixed_frame=pl)
        sk = profile_sketch(self.doc)
        s = app.make_sweep(self.doc, m, sk, t_range=(-0.5, 0.5))
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertTrue(s.Shape.isValid())
        self.assertSurfaceOnProfile(s, sk)
        self.assertSurfaceIsSweep(s)
        # the world pose is F B(t) F^-1
        M = core_motion(m)
        R, tr = pose_ref(M, 0.3)
        p = V(1, 2, 3)
        want = pl.multVec(V(*(R @ vec(pl.inverse().multVec(p)) + tr)))
        got = m.Proxy.pose(m, 0.3).multVec(p)
        self.assertLess((got - want).Length, 1e-12)

    def test_sketch_change_is_followed(self):
        m = app.make_motion(self.doc, rm.motions.darboux())
        sk = profile_sketch(self.doc)
        s = app.make_sweep(self.doc, m, sk, t_range=(0, 1))
        before = poles_weights(s.Shape)
        sk.setDatum("R", FreeCAD.Units.Quantity("1.5 mm"))
        self.doc.recompute()
        self.assertEqual(s.Status, "OK", s.Status)
        after = poles_weights(s.Shape)
        self.assertFalse(all(np.allclose(a[0], b[0]) for a, b in zip(before, after)),
                         "the surface did not follow the sketch")
        self.assertSurfaceOnProfile(s, sk)
        self.assertSurfaceIsSweep(s)
        radius = max(e.Curve.Radius for e in sk.Shape.Edges if hasattr(e.Curve, "Radius"))
        self.assertAlmostEqual(radius, 1.5, places=12)

    def test_motion_change_is_followed(self):
        m = app.make_motion(self.doc, rm.motions.darboux())
        sk = profile_sketch(self.doc)
        s = app.make_sweep(self.doc, m, sk, t_range=(0, 1))
        before = poles_weights(s.Shape)
        m.V1 = "1, 2, -1"
        self.doc.recompute()
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertFalse(np.allclose(before[0][0], poles_weights(s.Shape)[0][0]))
        self.assertSurfaceIsSweep(s)
        m.Family = "twin_crank"          # a recipe change, class 2: bidegree (4, *)
        self.doc.recompute()
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertEqual(s.Shape.Faces[0].Surface.UDegree, 4)
        self.assertSurfaceOnProfile(s, sk)

    def test_edges_whole_motion_and_modes(self):
        m = app.make_motion(self.doc, rm.motions.darboux())
        sk = profile_sketch(self.doc)
        s = app.make_sweep(self.doc, m, (sk, "Edge2"), t_range=(0, 1))
        self.assertEqual(len(s.Shape.Faces), 1)
        self.assertSurfaceIsSweep(s)
        s.WholeMotion = True
        self.doc.recompute()
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertTrue(s.Shape.isValid())
        self.assertSurfaceOnProfile(s, sk)
        s.Mode = "shell"
        self.doc.recompute()
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertTrue(s.Shape.Shells)
        # a closed profile swept over the whole motion: a closed shell, a solid
        circ = self.doc.addObject("Sketcher::SketchObject", "Circle")
        circ.addGeometry(Part.Circle(V(3, 0, 0), V(0, 0, 1), 1))
        self.doc.recompute()
        solid = app.make_sweep(self.doc, m, circ, whole=True, mode="solid")
        self.assertEqual(solid.Status, "OK", solid.Status)
        self.assertTrue(solid.Shape.isValid())
        self.assertEqual(len(solid.Shape.Solids), 1)
        self.assertGreater(solid.Shape.Volume, 0)

    def test_container_placement(self):
        part = self.doc.addObject("App::Part", "Part")
        part.Placement = FreeCAD.Placement(V(0, 0, 4), FreeCAD.Rotation(V(0, 1, 0), 30))
        sk = profile_sketch(self.doc)
        part.addObject(sk)
        self.doc.recompute()
        m = app.make_motion(self.doc, rm.motions.darboux())
        s = app.make_sweep(self.doc, m, sk, t_range=(0, 1))
        self.assertEqual(s.Status, "OK", s.Status)
        M = core_motion(m)
        p = part.Placement.multVec(sk.Shape.Vertexes[0].Point)      # global start point
        pts = [vec(v.Point) for v in s.Shape.Vertexes]
        want = moved(M, vec(p), 0.0)
        self.assertLess(min(np.abs(q - want).max() for q in pts), 1e-10 * size_of(s.Shape))

    def test_many_edges_progress(self):
        m = app.make_motion(self.doc, rm.motions.darboux())
        sk = polyline_sketch(self.doc, 25)
        s = app.make_sweep(self.doc, m, sk, t_range=(0, 1))
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertEqual(len(s.Shape.Faces), 25)
        self.assertTrue(s.Shape.isValid())
        self.assertSurfaceOnProfile(s, sk, n=3)

    # -- Trajectory and Axodes ------------------------------------------------------------
    def test_trajectory(self):
        m = app.make_motion(self.doc, rm.motions.cubic_darboux())
        sk = profile_sketch(self.doc)
        tr = app.make_trajectory(self.doc, m, (sk, "Vertex1"), t_range=(-1, 1))
        self.assertEqual(tr.Status, "OK", tr.Status)
        self.assertTrue(tr.Shape.isValid())
        e = tr.Shape.Edges[0]
        self.assertEqual(e.Curve.Degree, 3)            # degree = order m
        M = core_motion(m)
        p = vec(sk.Shape.Vertexes[0].Point)
        tol = RTOL * size_of(tr.Shape)
        for t in np.linspace(-1, 1, 9):
            self.assertLess(np.abs(vec(e.Curve.value(t)) - moved(M, p, t)).max(), tol)
        t2 = app.make_trajectory(self.doc, m, (1.0, 2.0, 3.0))
        self.assertEqual(t2.Status, "OK", t2.Status)
        self.assertLess(np.abs(vec(t2.Shape.Edges[0].Curve.value(0.25)) -
                               moved(M, [1, 2, 3], 0.25)).max(), tol * 10)

    def test_axodes(self):
        sph = app.make_motion(self.doc, "spherical")
        ax = app.make_axodes(self.doc, sph)
        self.assertEqual(ax.Status, "OK", ax.Status)
        self.assertTrue(ax.Shape.isValid())
        self.assertEqual(len(ax.Shape.Faces), 2)
        # at Time the moving cone touches the fixed one along a common ruling
        fixed, moving = ax.Shape.Faces
        self.assertLess(fixed.distToShape(moving)[0], 1e-7)
        ax.Which = "fixed"
        self.doc.recompute()
        self.assertEqual(len(ax.Shape.Faces), 1)
        nonsph = app.make_motion(self.doc, "darboux")
        bad = app.make_axodes(self.doc, nonsph)
        self.assertIn("not spherical", bad.Status)
        self.assertNoFreeCADError()

    # -- invalid input -------------------------------------------------------------------------
    def test_bad_input_marks_invalid(self):
        m = app.make_motion(self.doc, rm.motions.darboux())
        sk = profile_sketch(self.doc)
        s = app.make_sweep(self.doc, m, sk, t_range=(0, 1))
        good = poles_weights(s.Shape)
        m.D1 = "1, x"
        self.doc.recompute()                           # must not raise
        self.assertIn("Invalid", m.Status)
        self.assertIn("D1", m.Status)
        self.assertIn("Invalid", s.Status)
        self.assertIn("previous shape", s.Status)
        kept = poles_weights(s.Shape)                  # never a half-built object
        self.assertTrue(all(np.array_equal(a[0], b[0]) for a, b in zip(good, kept)))
        m.D1 = "0"
        self.doc.recompute()
        self.assertEqual(s.Status, "OK")
        for text, word in (("", "zero"), ("0", "zero")):
            for p in ("D0", "D1", "D2", "D3"):
                setattr(m, p, text)
            self.doc.recompute()
            self.assertIn(word, m.Status)
        m.Family = "darboux"
        self.doc.recompute()
        self.assertEqual(m.Status, "OK")
        # trajectories through infinity inside the range
        cd = app.make_motion(self.doc, rm.motions.cubic_darboux())      # v0* root at t = 2
        s2 = app.make_sweep(self.doc, cd, sk, t_range=(0, 3))
        self.assertIn("Invalid", s2.Status)
        self.assertIn("2", s2.Status)
        # empty t-range, points-only sketch, deleted profile
        s.TStart, s.TEnd = 1, 1
        self.doc.recompute()
        self.assertIn("TStart", s.Status)
        pts = self.doc.addObject("Sketcher::SketchObject", "Points")
        pts.addGeometry(Part.Point(V(1, 1, 0)))
        self.doc.recompute()
        s3 = app.make_sweep(self.doc, m, pts)
        # 0.20: the sketch's shape is empty; 1.0: it is the vertex: both say what to draw
        self.assertIn("Invalid", s3.Status)
        self.assertIn("a profile needs", s3.Status)
        self.assertIn("lines, arcs", s3.Status)
        self.assertTrue(s3.Shape.isNull())
        s4 = app.make_sweep(self.doc, m, sk)
        self.assertEqual(s4.Status, "OK")
        s4.Motion = None
        self.doc.recompute()
        self.assertIn("no Motion", s4.Status)
        tr = app.make_trajectory(self.doc, app.make_motion(self.doc, "spherical"), (0.0, 0, 0))
        self.assertIn("does not move", tr.Status)
        with self.assertRaises(ValueError):
            app.make_sweep(self.doc, sk, sk)           # the API refuses a non-motion
        with self.assertRaises(ValueError):
            app.make_motion(self.doc, "no_such_family")
        self.assertNoFreeCADError()

    # -- persistence, undo -------------------------------------------------------------------
    def build_all(self):
        m = app.make_motion(self.doc, rm.motions.twin_crank(),
                            fixed_frame=FreeCAD.Placement(V(1, 2, 3), FreeCAD.Rotation(10, 20, 30)))
        sk = profile_sketch(self.doc)
        s = app.make_sweep(self.doc, m, sk, t_range=(-0.5, 0.5))
        tr = app.make_trajectory(self.doc, m, (sk, "Vertex2"))
        sph = app.make_motion(self.doc, "spherical", name="Sph")
        ax = app.make_axodes(self.doc, sph)
        return m, sk, s, tr, sph, ax

    def test_save_reopen(self):
        m, sk, s, tr, sph, ax = self.build_all()
        names = {o.Name: o.TypeId for o in self.doc.Objects}
        props = {o.Name: {p: str(getattr(o, p)) for p in COEFFICIENT_PROPERTIES}
                 for o in (m, sph)}
        shapes = {o.Name: poles_weights(o.Shape) for o in (s, ax)}
        traj = [vec(p) for p in tr.Shape.Edges[0].Curve.getPoles()]
        m.removeProperty("PreviewScale")            # an "old file" lacking a newer property
        path = os.path.join(self.tmp, "objects.FCStd")
        self.doc.saveAs(path)
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(path)
        self.assertEqual({o.Name: o.TypeId for o in self.doc.Objects}, names)
        d = self.doc
        m2 = d.getObject("Motion")
        self.assertIsInstance(m2.Proxy, MotionProxy)
        self.assertIn("PreviewScale", m2.PropertiesList)      # re-added on restore
        self.assertIsInstance(d.getObject("MotionSurface").Proxy, MotionSurfaceProxy)
        self.assertIsInstance(d.getObject("Trajectory").Proxy, TrajectoryProxy)
        self.assertIsInstance(d.getObject("Axodes").Proxy, AxodesProxy)
        for name, want in props.items():
            self.assertEqual({p: str(getattr(d.getObject(name), p))
                              for p in COEFFICIENT_PROPERTIES}, want)
        for name, want in shapes.items():               # the stored shapes
            got = poles_weights(d.getObject(name).Shape)
            for (p0, w0), (p1, w1) in zip(want, got):
                np.testing.assert_array_equal(p0, p1)
                np.testing.assert_array_equal(w0, w1)
        for o in d.Objects:                             # ... and recomputed from scratch
            o.touch()
        d.recompute()
        self.assertEqual(d.getObject("MotionSurface").Status, "OK")
        for name, want in shapes.items():
            got = poles_weights(d.getObject(name).Shape)
            self.assertEqual(len(got), len(want))
            for (p0, w0), (p1, w1) in zip(want, got):
                np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-13 * max(1, np.abs(p0).max()))
                np.testing.assert_allclose(w1, w0, rtol=1e-14, atol=0)
        got = [vec(p) for p in d.getObject("Trajectory").Shape.Edges[0].Curve.getPoles()]
        np.testing.assert_allclose(got, traj, rtol=0, atol=1e-12)
        # the restored objects still react: a sketch change recomputes the surface
        d.getObject("Profile").setDatum("R", FreeCAD.Units.Quantity("0.5 mm"))
        d.recompute()
        self.assertEqual(d.getObject("MotionSurface").Status, "OK")
        self.assertSurfaceOnProfile(d.getObject("MotionSurface"), d.getObject("Profile"))
        self.assertNoFreeCADError()

    def test_proxy_state_roundtrip(self):
        m, sk, s, tr, sph, ax = self.build_all()
        for o in (m, s, tr, ax):
            state = o.Proxy.dumps()
            self.assertEqual(state, o.Proxy.__getstate__())
            json.dumps(state)                            # JSON-able, as FreeCAD stores it
            fresh = type(o.Proxy).__new__(type(o.Proxy))
            fresh.loads(state)
            fresh.__setstate__(state)
            self.assertEqual(fresh.Type, o.Proxy.Type)
        # the class paths that saved files name
        self.assertEqual(type(m.Proxy).__module__ + "." + type(m.Proxy).__name__,
                         "RationalMotion.app.motion_object.MotionProxy")
        self.assertEqual(type(s.Proxy).__module__ + "." + type(s.Proxy).__name__,
                         "RationalMotion.app.surface_object.MotionSurfaceProxy")

    def test_undo_redo(self):
        doc = self.doc
        sk = profile_sketch(doc)
        n0 = len(doc.UndoNames)
        m = app.make_motion(doc, rm.motions.darboux())
        s = app.make_sweep(doc, m, sk, t_range=(0, 1))
        self.assertEqual(doc.UndoNames[:2], ["Create Bewegfläche", "Create rational motion"])
        self.assertEqual(len(doc.UndoNames), n0 + 2)    # one transaction per creation
        shape = poles_weights(s.Shape)
        doc.undo()
        self.assertIsNone(doc.getObject("MotionSurface"))
        self.assertIsNotNone(doc.getObject("Motion"))
        doc.undo()
        self.assertIsNone(doc.getObject("Motion"))
        doc.redo()
        doc.redo()
        s = doc.getObject("MotionSurface")
        m = doc.getObject("Motion")
        self.assertIsNotNone(s)
        self.assertIs(s.Motion, m)
        doc.recompute()
        self.assertEqual(s.Status, "OK")
        for (p0, w0), (p1, w1) in zip(shape, poles_weights(s.Shape)):
            np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-13)
        # a property edit undoes without the recipe logic firing
        doc.openTransaction("edit V1")
        m.V1 = "5, 1"
        doc.commitTransaction()
        doc.recompute()
        self.assertEqual(m.Family, "custom")
        doc.undo()
        self.assertEqual(m.V1, "2, 1")
        doc.recompute()
        self.assertEqual(m.Status, "OK")
        for (p0, w0), (p1, w1) in zip(shape, poles_weights(s.Shape)):
            np.testing.assert_allclose(p1, p0, rtol=0, atol=1e-13)

    def test_readme_console_example(self):
        """The example of docs/workbench.md, verbatim in spirit."""
        doc = self.doc
        sketch = profile_sketch(doc, "Sketch")
        motion = app.make_motion(doc, rm.motions.darboux())
        surface = app.make_sweep(doc, motion, sketch, t_range=(0, 1))
        self.assertTrue(surface.Shape.isValid())
        face = surface.Shape.Faces[0]
        self.assertEqual((face.Surface.UDegree, face.Surface.VDegree), (2, 1))


if __name__ == "__main__":
    unittest.main()
