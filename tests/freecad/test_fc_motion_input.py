"""Motion input as a 4x4 matrix polynomial (Satz 3) or a dual quaternion, and the
spherical motion of a curve on a sphere (Folgerung 9), headless in freecadcmd.

    freecadcmd -P tests/freecad -t test_fc_motion_input -M .

References: the matrix is evaluated entry by entry with Horner's rule and applied
to points by hand; the dual quaternion by ``x -> (|P|^2, 2 Vec(D ~P) + P x ~P)``
(tests/helpers.dq_apply); the motion object by the quaternion sandwich of
tests/helpers.moved_point.  Curves are compared with OCC's distance to the edge.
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
from RationalMotion.app.motion_object import core_motion, NORMAL_FORM  # noqa: E402
from RationalMotion.app.spherical_curve import spherical_edge_motion  # noqa: E402
from helpers import horner, moved_point, dq_apply                # noqa: E402

V = FreeCAD.Vector
TS = (-1.5, -0.3, 0.0, 0.7, 2.0)
PTS = np.array([[1.0, 2.0, -1.0], [0.0, 0.0, 0.0], [-3.0, 0.5, 2.0]])

# B(t): the Cayley rotation about z (t = tan(phi/2)) and a translation, written by hand
# with B00 = 1 + t^2 (eq. 10): x -> (B[1:,1:] x + B[1:,0]) / B00
MATRIX = [["1, 0, 1", "0", "0", "0"],
          ["1, 2", "1, 0, -1", "0, -2", "0"],
          ["0, 0, 3", "0, 2", "1, 0, -1", "0"],
          ["0, 1, 0, 1", "0", "0", "1, 0, 1"]]
# P + eps D: P = (1 + t^2, t, 0, 0); D with p0 d0 + p.d = 0 (Study, eq. 4)
DQ_P = [[1, 0, 1], [0, 1], [0], [0]]
DQ_D = [[0, -1], [1, 0, 1], [0, 2], [3]]


def matrix_apply(p, t):
    B = np.array([[horner([float(c) for c in e.split(",")], t) for e in row] for row in MATRIX])
    return (B[1:, 1:] @ p + B[1:, 0]) / B[0, 0]


class MotionInputTest(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("MotionInput")
        self.tmp = tempfile.mkdtemp(prefix="rm_input_")

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def assertMoves(self, obj, reference):
        M = core_motion(obj)
        for t in TS:
            for p in PTS:
                np.testing.assert_allclose(moved_point(M, p, t), reference(p, t), rtol=0,
                                           atol=1e-12)

    def test_matrix_input(self):
        m = app.make_motion(self.doc, "darboux")
        self.assertTrue(m.Proxy.set_source(m, "matrix", [e for row in MATRIX for e in row]))
        self.doc.recompute()
        self.assertEqual((m.Input, m.Status), ("matrix", "OK"))
        self.assertEqual((m.Order, m.Class), (3, 1))     # deg B = 3, rotation part linear
        self.assertMoves(m, matrix_apply)

    def test_dual_quaternion_input(self):
        m = app.make_motion(self.doc, "darboux")
        texts = [", ".join(map(str, c)) for c in DQ_P + DQ_D]
        m.Input = "dual quaternion"
        m.DualQuaternionParts = texts
        self.doc.recompute()
        self.assertEqual(m.Status, "OK")
        self.assertMoves(m, lambda p, t: dq_apply(DQ_P, DQ_D, p, t))

    def test_switching_input_keeps_the_motion(self):
        m = app.make_motion(self.doc, rm.motions.generic(4, 2))
        before = core_motion(m)
        for kind in ("matrix", "dual quaternion"):
            m.Input = kind
            self.doc.recompute()
            self.assertEqual(m.Status, "OK")
            self.assertEqual(len(getattr(m, {"matrix": "MatrixEntries"}.get(
                kind, "DualQuaternionParts"))), 16 if kind == "matrix" else 8)
            self.assertMoves(m, lambda p, t: moved_point(before, p, t))

    def test_bad_input_keeps_coefficients(self):
        m = app.make_motion(self.doc, "darboux")
        d0 = m.D0
        bad = [e for row in MATRIX for e in row]
        bad[5] = "2, 0, -1"                     # B11 spoils the rotation
        self.assertFalse(m.Proxy.set_source(m, "matrix", bad))
        self.assertIn("not orthogonal", m.Status)
        self.assertIn("rigid motion", m.Status)
        self.assertEqual(m.D0, d0)
        m.Proxy.set_source(m, "dual quaternion", ["1, 0, 1", "0, 1", "0", "0",
                                                  "1", "0", "0", "0"])
        self.assertIn("Study condition", m.Status)
        self.doc.recompute()
        self.assertTrue(m.Status.startswith("Invalid"))
        m.Proxy.set_source(m, "matrix", ["1"] + ["x"] * 15)
        self.assertIn("B[0][1]", m.Status)

    def test_typing_coefficients_returns_to_normal_form(self):
        m = app.make_motion(self.doc, "darboux")
        m.Proxy.set_source(m, "dual quaternion", [", ".join(map(str, c)) for c in DQ_P + DQ_D])
        self.doc.recompute()
        m.V1 = "1, 1"
        self.doc.recompute()
        self.assertEqual((m.Input, m.Status), (NORMAL_FORM, "OK"))

    def test_save_reopen(self):
        m = app.make_motion(self.doc, "darboux")
        m.Proxy.set_source(m, "matrix", [e for row in MATRIX for e in row])
        self.doc.recompute()
        path = os.path.join(self.tmp, "input.FCStd")
        self.doc.saveAs(path)
        name = m.Name
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(path)
        m2 = self.doc.getObject(name)
        self.assertEqual(m2.Input, "matrix")
        self.assertEqual(list(m2.MatrixEntries), [e for row in MATRIX for e in row])
        self.doc.recompute()
        self.assertEqual(m2.Status, "OK")
        self.assertMoves(m2, matrix_apply)


class SphericalCurveTest(unittest.TestCase):
    def world_traj(self, result, ts):
        M = result["motion"]
        F = result["frame"]
        local = np.array([0.0, 0.0, result["radius"]])
        return np.array([F.multVec(V(*moved_point(M, local, t))) for t in ts])

    def assertOnEdge(self, result, edge, tol):
        ts = np.linspace(*result["t_range"], 37)
        for p in self.world_traj(result, ts):
            self.assertLess(edge.distToShape(Part.Vertex(V(*p)))[0], tol)

    def test_quartic_on_sphere(self):
        S = rm.motions.spherical(k=2, seed=1)
        c = S.trajectory((0, 0, 3), t_range=(0, 1))
        centre = np.array([1.0, 2.0, 3.0])
        edge = P.to_edge(rm.NurbsCurve(c.degree, c.knots, c.poles + centre, c.weights))
        r = spherical_edge_motion(edge)
        self.assertEqual((r["motion"].order, r["motion"].klass), (4, 2))
        np.testing.assert_allclose(r["centre"], centre, atol=1e-9)
        self.assertAlmostEqual(r["radius"], 3.0, delta=1e-9)
        self.assertOnEdge(r, edge, 1e-10 * 6)
        # the motion is spherical: the sphere's centre (origin of the fixed frame) stays
        for t in TS:
            np.testing.assert_allclose(moved_point(r["motion"], np.zeros(3), t), 0, atol=1e-12)
        ends = self.world_traj(r, r["t_range"])
        e0, e1 = (np.array(edge.valueAt(u)) for u in edge.ParameterRange)
        np.testing.assert_allclose(ends, [e0, e1], atol=1e-9)

    def test_small_circle_arc_on_sphere_face(self):
        sphere = Part.makeSphere(5, V(1, -1, 2))
        arc = Part.Edge(Part.Circle(V(1, -1, 5), V(0, 0, 1), 4), 0.3, 2.5)
        r = spherical_edge_motion(arc, sphere.Faces[0])
        self.assertEqual((r["motion"].order, r["motion"].klass), (2, 1))
        self.assertOnEdge(r, arc, 1e-10 * 10)

    def test_bad_edges(self):
        with self.assertRaisesRegex(ValueError, "planar.*spherical face"):
            spherical_edge_motion(Part.makeLine((0, 0, 0), (1, 0, 0)))
        helix = Part.makeHelix(1, 3, 2).Edges[0]
        with self.assertRaisesRegex(ValueError, "sphere"):
            spherical_edge_motion(helix)
        with self.assertRaisesRegex(ValueError, "not a sphere"):
            spherical_edge_motion(Part.Edge(Part.Circle()), Part.makeBox(1, 1, 1).Faces[0])
        with self.assertRaisesRegex(ValueError, "one edge"):
            spherical_edge_motion(Part.makeSphere(2))

    def test_console_makes_a_motion_object(self):
        doc = FreeCAD.newDocument("Sph")
        try:
            from RationalMotion.app.spherical_curve import spherical_edge_motion as sem
            arc = Part.Edge(Part.Circle(V(0, 0, 0), V(1, 1, 0), 4), 0.0, 2.0)
            r = sem(arc)
            m = app.make_motion(doc, r["motion"], t_range=r["t_range"], fixed_frame=r["frame"])
            tr = app.make_trajectory(doc, m, r["point"])
            self.assertEqual(tr.Status, "OK")
            for v in tr.Shape.Vertexes:
                self.assertLess(arc.distToShape(v)[0], 1e-9)
        finally:
            FreeCAD.closeDocument(doc.Name)


if __name__ == "__main__":
    unittest.main()
