"""FreeCAD tests of recognising a Bewegfläche (issue 14; seed 000 §5, the converse of
Folgerung 8).

Run: ``freecadcmd -P tests/freecad -t test_fc_recognition -M .`` (from the repository root).

Bewegflächen made by the workbench (MotionSurface objects on sketches) and by the core are
written to STEP, read back by OCC, converted with app.part.surface_from_face and
recognised with the original order and class; the recovered pose at t is checked against
the original motion (B(t) B(t0)^-1).  Part Lofts through non-congruent sections and a
generic B-spline face are refused with their measured deviation.  make_recognition turns
an imported face into a Motion, a profile and a MotionSurface that reproduces the face
(by OCC's distance, not by RationalMotion) and follows edits of the motion.
"""
import math
import os
import re
import shutil
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

import numpy as np                                                   # noqa: E402

import FreeCAD                                                       # noqa: E402
import Part                                                          # noqa: E402
import Sketcher                                                      # noqa: E402

import RationalMotion as rm                                          # noqa: E402
from RationalMotion import app                                       # noqa: E402
from RationalMotion.app import part                                  # noqa: E402

V = FreeCAD.Vector


def profile_sketch(doc, name="Profile"):
    """A line and a half circle, standing in the xz-plane."""
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.addGeometry(Part.LineSegment(V(2, 0, 0), V(4, 0, 0)))
    sk.addGeometry(Part.ArcOfCircle(Part.Circle(V(5, 0, 0), V(0, 0, 1), 1), 0, math.pi))
    sk.addConstraint(Sketcher.Constraint("Coincident", 0, 2, 1, 2))
    sk.Placement = FreeCAD.Placement(V(0, 0, 0.5), FreeCAD.Rotation(V(1, 0, 0), 90))
    doc.recompute()
    return sk


def pose_from_dq(M, t):
    """(R, c) from the dual quaternion (MATH.md §1), not from B(t)."""
    P, D = M.dual_quaternion()
    p = np.array([np.polynomial.polynomial.polyval(t, [float(x) for x in c]) for c in P])
    d = np.array([np.polynomial.polynomial.polyval(t, [float(x) for x in c]) for c in D])
    n2 = p @ p
    p0, w = p[0], p[1:]
    R = ((p0 ** 2 - w @ w) * np.eye(3) + 2 * np.outer(w, w)
         + 2 * p0 * np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])) / n2
    return R, 2 * (-d[0] * w + p0 * d[1:] - np.cross(d[1:], w)) / n2


def measured(err):
    m = re.search(r"measured deviation ([0-9.e+-]+)", str(err))
    assert m, f"no measured deviation in: {err}"
    return float(m.group(1))


class RecognitionCase(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("RMRecognition")
        self.doc.UndoMode = 1
        self.tmp = tempfile.mkdtemp(prefix="rm_recognition_")

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def step_round_trip(self, shape, name="s.step"):
        path = os.path.join(self.tmp, name)
        part.write_step([shape], path)
        return part.read_step(path)

    def assertPosesMatch(self, rec, M, t_range, t_ref):
        R0, c0 = pose_from_dq(M, t_ref)
        for t in np.linspace(*t_range, 5):
            R, c = pose_from_dq(M, t)
            Rr, cr = rec.motion.pose(t)
            self.assertLess(np.abs(Rr - R @ R0.T).max(), 1e-7)
            self.assertLess(np.abs(cr - (c - R @ R0.T @ c0)).max(), 1e-7 * (1 + np.abs(c).max()))

    # -- STEP round trips ----------------------------------------------------------------------
    def test_workbench_surfaces_after_step(self):
        sk = profile_sketch(self.doc)
        cases = [("darboux", None, None, (-1, 2)), ("twin_crank", None, None, (-1, 1)),
                 ("roeschel_quartic", None, None, (-1, 1)),
                 ("generic", 5, 2, (-1, 1)), ("cubic_translation", None, None, (0, 1))]
        for family, m, k, t_range in cases:
            with self.subTest(family=family):
                mobj = app.make_motion(self.doc, family, order=m, klass=k, t_range=t_range)
                M = app.motion_object.core_motion(mobj)
                surf = app.make_sweep(self.doc, mobj, sk, t_range=t_range, mode="faces")
                self.assertEqual(surf.Status, "OK")
                back = self.step_round_trip(surf.Shape, f"{family}.step")
                self.assertEqual(len(back.Faces), len(surf.Shape.Faces))
                for face in back.Faces:
                    S = part.surface_from_face(face)
                    P0 = S.poles[0] - S.poles[0][0]
                    if np.linalg.svd(P0, compute_uv=False)[1] < 1e-9:
                        # the sketch's line: excluded by Folgerung 8, unless the v-lines
                        # (trajectories) are congruent too, as under a translation
                        if M.klass > 0:
                            with self.assertRaises(ValueError) as e:
                                rm.recognize(S)
                            self.assertIn("Folgerung 8", str(e.exception))
                        else:
                            self.assertEqual(rm.recognize(S).direction, "v")
                        continue
                    rec = rm.recognize(S)
                    self.assertEqual((rec.order, rec.klass), (M.order, M.klass))
                    self.assertLess(rec.deviation, 1e-9)
                    self.assertPosesMatch(rec, M, t_range, S.domain[0][0])

    def test_core_surface_after_step_and_moebius(self):
        """rm.sweep -> to_face -> STEP -> recognise, also reparametrized by OCC itself
        (BSplineSurface.setUKnots would be affine; a Möbius map is built from Bernstein
        collocation, with OCC evaluating the original surface)."""
        M = rm.motions.cubic_darboux()
        prof = rm.profiles.ellipse((1, 0, 0.5), 1.5, 0.6, normal=(0, 1, 1))
        S = rm.sweep(M, prof, t_range=(-1, 1.5))
        back = self.step_round_trip(part.to_face(S))
        S1 = part.surface_from_face(back.Faces[0])
        rec = rm.recognize(S1)
        self.assertEqual((rec.order, rec.klass), (3, 1))
        # Möbius u = (a s + b)/(c s + d) on a single-span face: homogeneous Bernstein
        # coefficients of (c s + d)^3 H(phi(s)) by collocation, H evaluated by OCC
        S0 = rm.sweep(M, prof, t_range=(0, 0.5))
        self.assertEqual(len(np.unique(S0.knots_u)), 2)
        bs = part.to_face(S0).Surface
        m = 3
        a, b, c, d = 0.5 * 1.4, 0.0, 0.4, 1.0           # s in [0, 1] -> u in [0, 0.5]
        phi = lambda s: (a * s + b) / (c * s + d)        # noqa: E731
        self.assertAlmostEqual(phi(1.0), 0.5, places=14)
        ss = np.linspace(0, 1, m + 1)
        Bm = np.array([[math.comb(m, i) * x ** i * (1 - x) ** (m - i) for i in range(m + 1)]
                       for x in ss])
        nv = len(S0.poles[0])
        H = np.zeros((m + 1, nv, 4))
        wts = np.array(bs.getWeights())
        # the homogeneous iso-curves of OCC's surface at u = phi(s): u-Bezier of the rows
        Hrow = np.concatenate([wts[..., None], np.array(
            [[(p.x, p.y, p.z) for p in row] for row in bs.getPoles()]) * wts[..., None]], -1)
        x = (phi(ss) - 0) / 0.5
        Bx = np.array([[math.comb(m, i) * t ** i * (1 - t) ** (m - i) for i in range(m + 1)]
                       for t in x])
        H = np.einsum("ai,ijk->ajk", Bx, Hrow) * ((c * ss + d) ** m)[:, None, None]
        coeffs = np.linalg.solve(Bm, H.reshape(m + 1, -1)).reshape(H.shape)
        S2 = rm.NurbsSurface(m, S0.degree_v, [0] * 4 + [1] * 4, S0.knots_v,
                             coeffs[..., 1:] / coeffs[..., :1], coeffs[..., 0])
        face2 = part.to_face(S2)
        for s in (0.2, 0.7):
            pt = V(*[float(q) for q in S2.evaluate(s, 0.3)])
            self.assertLess(part.to_face(S0).distToShape(Part.Vertex(pt))[0], 1e-9)
        back2 = self.step_round_trip(face2, "moebius.step")
        rec2 = rm.recognize(part.surface_from_face(back2.Faces[0]))
        self.assertEqual((rec2.order, rec2.klass), (3, 1))

    def test_whole_motion_solid_after_step(self):
        """A MotionSurface over the whole motion (a closed solid; OCC's STEP reader makes it
        periodic): two parameter pieces of one motion, of the original order and class."""
        circ = self.doc.addObject("Sketcher::SketchObject", "Circle")
        circ.addGeometry(Part.Circle(V(3, 0, 0), V(0, 0, 1), 1))
        self.doc.recompute()
        for family in ("darboux", "twin_crank"):
            with self.subTest(family=family):
                mobj = app.make_motion(self.doc, family)
                M = app.motion_object.core_motion(mobj)
                solid = app.make_sweep(self.doc, mobj, circ, whole=True, mode="solid")
                self.assertEqual(solid.Status, "OK", solid.Status)
                back = self.step_round_trip(solid.Shape, f"{family}_solid.step")
                self.assertEqual(len(back.Faces), 1)
                rec = rm.recognize(part.surface_from_face(back.Faces[0]))
                self.assertEqual((rec.order, rec.klass), (M.order, M.klass))
                self.assertEqual(len(rec.pieces), 2)
                motion, profile, surface = app.make_recognition(self.doc, back.Faces[0])
                self.assertEqual((motion.Order, motion.Class), (M.order, M.klass))
                self.assertEqual(profile.Pieces, 2)
                self.assertEqual(surface.Status, "OK", surface.Status)
                f0 = back.Faces[0]
                u0, u1, v0, v1 = f0.ParameterRange
                for u in np.linspace(motion.TStart, motion.TEnd, 4):
                    for v in np.linspace(v0, v1, 4):
                        p = f0.valueAt(float(u), float(v))
                        self.assertLess(surface.Shape.distToShape(Part.Vertex(p))[0], 1e-7)

    # -- refusals -------------------------------------------------------------------------------
    def test_lofts_are_refused(self):
        c1 = Part.Wire(Part.Circle(V(0, 0, 0), V(0, 0, 1), 1).toShape())
        e2 = Part.Ellipse(V(0.3, 0, 1), 2, 1).toShape()
        c3 = Part.Wire(Part.Circle(V(-0.5, 0.2, 3), V(0, 0.3, 1), 1.5).toShape())
        for ruled in (False, True):
            with self.subTest(ruled=ruled):
                loft = Part.makeLoft([c1, Part.Wire(e2), c3], False, ruled)
                back = self.step_round_trip(loft, f"loft{ruled}.step")
                for face in back.Faces:
                    S = part.surface_from_face(face.toNurbs().Faces[0])
                    with self.assertRaises(ValueError) as e:
                        rm.recognize(S)
                    self.assertIn("not a Bewegfläche", str(e.exception))
                    self.assertGreater(measured(e.exception), 1e-3)

    def test_loft_object_refused_by_make_recognition(self):
        sk1 = self.doc.addObject("Part::Circle", "C1")
        sk2 = self.doc.addObject("Part::Ellipse", "E2")
        sk2.Placement.Base = V(0.2, 0, 2)
        sk2.MajorRadius, sk2.MinorRadius = 3, 1
        self.doc.recompute()
        loft = self.doc.addObject("Part::Loft", "Loft")
        loft.Sections = [sk1, sk2]
        loft.Solid, loft.Ruled = False, False
        self.doc.recompute()
        n = len(self.doc.Objects)
        face = loft.Shape.Faces[0]
        if face.Surface.TypeId != "Part::GeomBSplineSurface":
            face = face.toNurbs().Faces[0]
        with self.assertRaises(ValueError) as e:
            app.make_recognition(self.doc, face)
        self.assertIn("measured deviation", str(e.exception))
        self.assertEqual(len(self.doc.Objects), n)            # nothing half-built

    def test_generic_bspline_face_and_plane_refused(self):
        rng = np.random.default_rng(3)
        bs = Part.BSplineSurface()
        poles = rng.normal(size=(5, 5, 3))
        bs.buildFromPolesMultsKnots([[V(*p) for p in row] for row in poles],
                                    [4, 1, 4], [4, 1, 4], [0, 0.5, 1], [0, 0.5, 1],
                                    False, False, 3, 3)
        n = len(self.doc.Objects)
        with self.assertRaises(ValueError) as e:
            app.make_recognition(self.doc, bs.toShape())
        self.assertGreater(measured(e.exception), 1e-3)
        box = self.doc.addObject("Part::Box", "Box")
        self.doc.recompute()
        with self.assertRaises(ValueError) as e:
            app.make_recognition(self.doc, (box, "Face1"))
        self.assertIn("B-spline", str(e.exception))
        with self.assertRaises(ValueError) as e:
            app.make_recognition(self.doc, box)
        self.assertIn("6 faces", str(e.exception))
        self.assertEqual(len(self.doc.Objects), n + 1)         # only the box

    # -- the document objects -------------------------------------------------------------------
    def test_make_recognition_from_step(self):
        M = rm.motions.twin_crank()
        prof = rm.profiles.bspline(3, [0, 0, 0, 0, 0.5, 1, 1, 1, 1],
                                   [[3, 0, 0], [3.5, 1, 0.5], [4, 0.2, 1], [4.5, -1, 0.3],
                                    [5, 0, 0]])
        S = rm.sweep(M, prof, t_range=(-1, 1))
        back = self.step_round_trip(part.to_shape(S, mode="faces"))
        imported = self.doc.addObject("Part::Feature", "Imported")
        imported.Shape = back
        self.doc.recompute()
        faces = len(back.Faces)
        motion, profile, surface = app.make_recognition(self.doc, (imported, "Face1"))
        self.assertEqual((motion.Order, motion.Class), (4, 2))
        self.assertEqual(motion.Status, "OK")
        self.assertEqual(surface.Status, "OK", surface.Status)
        self.assertEqual(profile.Direction, "u")
        self.assertLess(profile.Deviation, 1e-9)
        self.assertTrue(surface.Shape.isValid())
        # the new MotionSurface reproduces the imported face (OCC distances)
        f0 = back.Faces[0]
        u0, u1, v0, v1 = f0.ParameterRange
        for u in np.linspace(u0, u1, 5):
            for v in np.linspace(v0, v1, 5):
                p = f0.valueAt(float(u), float(v))
                self.assertLess(surface.Shape.distToShape(Part.Vertex(p))[0], 1e-7)
        # edited through its motion: a new V1 moves the surface, undo brings it back
        bb = surface.Shape.BoundBox
        Mr = app.motion_object.core_motion(motion)
        w = [float(c) for c in Mr.matrix_polynomials()[0][0].coeffs]       # v0* xi
        v1 = [float(c) for c in Mr.v[0].coeffs]
        n = max(len(w), len(v1))
        v1 = np.pad(v1, (0, n - len(v1))) + 3 * np.pad(w, (0, n - len(w)))   # x + 3
        motion.V1 = ", ".join(repr(float(c)) for c in v1)
        self.doc.recompute()
        self.assertEqual(surface.Status, "OK", surface.Status)
        self.assertAlmostEqual(surface.Shape.BoundBox.XMin, bb.XMin + 3, delta=1e-7)
        self.assertGreaterEqual(faces, 1)

    def test_one_undo_step(self):
        M = rm.motions.darboux()
        S = rm.sweep(M, rm.profiles.circle((3, 0, 0), 1, normal=(0, 1, 0)), t_range=(0, 1))
        n = len(self.doc.Objects)
        app.make_recognition(self.doc, part.to_face(S))
        self.assertEqual(len(self.doc.Objects), n + 3)
        self.doc.undo()
        self.assertEqual(len(self.doc.Objects), n)


if __name__ == "__main__":
    unittest.main()
