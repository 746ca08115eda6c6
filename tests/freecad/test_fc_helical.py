"""The HelicalSweep object (screw motions, issue 10), headless in freecadcmd.

    freecadcmd -P tests/freecad -t test_fc_helical -M .

Independent routes: the volume by the divergence theorem, ``V = 1/3 sum of
integrals of p . n dA``, with OCC's own surface evaluation (``Face.valueAt`` /
``derivative1At``, Gauss-Legendre per knot span) against Pappus' ``A rho_c theta``
(the axial shift adds no volume); the distance of OCC surface points from the
true helix (Newton on the squared distance to ``(R cos th, R sin th, h th/2pi)``)
against the tube radius; the M10 thread cut is checked by OCC (isValid, a closed
shell) and survives a STEP round trip.
"""
import math
import os
import shutil
import sys
import tempfile
import unittest

import numpy as np

import FreeCAD
import Part
import Sketcher  # noqa: F401

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from RationalMotion import app                                   # noqa: E402

V = FreeCAD.Vector


def vec(v):
    return np.array([v.x, v.y, v.z])


def polygon_sketch(doc, name, points_xz):
    """A closed polygon in the XZ plane (a plane through the z-axis); sketch y = world z."""
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.Placement = FreeCAD.Placement(V(0, 0, 0), FreeCAD.Rotation(V(1, 0, 0), 90))
    pts = [V(x, z, 0) for x, z in points_xz]
    for a, b in zip(pts, pts[1:] + pts[:1]):
        sk.addGeometry(Part.LineSegment(a, b))
    doc.recompute()
    return sk


def divergence_volume(shape, n=10):
    """1/3 of the flux of p through the boundary, from OCC's evaluation of every face."""
    g, w = np.polynomial.legendre.leggauss(n)
    total = 0.0
    for f in shape.Faces:
        s = f.Surface
        if type(s).__name__ == "Plane":            # p . n is constant on a plane
            u0, u1, v0, v1 = f.ParameterRange
            nrm = vec(f.normalAt(0.5 * (u0 + u1), 0.5 * (v0 + v1)))
            total += float(vec(f.Vertexes[0].Point) @ nrm) * f.Area / 3
            continue
        ku, kv = s.getUKnots(), s.getVKnots()
        for a, b in zip(ku[:-1], ku[1:]):
            for c, d in zip(kv[:-1], kv[1:]):
                for ui, wu in zip((a + b) / 2 + (b - a) / 2 * g, w):
                    for vi, wv in zip((c + d) / 2 + (d - c) / 2 * g, w):
                        p = vec(f.valueAt(ui, vi))
                        du, dv = (vec(x) for x in f.derivative1At(ui, vi))
                        cr = np.cross(du, dv)
                        sign = 1.0 if cr @ vec(f.normalAt(ui, vi)) > 0 else -1.0
                        total += sign * (p @ cr) * wu * wv * (b - a) * (d - c) / 12
    return total


def helix_distance(p, R, h):
    """Distance of p from the helix (R cos th, R sin th, h th / 2 pi): Newton in th."""
    c = h / (2 * math.pi)
    th0 = math.atan2(p[1], p[0])
    k = round((p[2] / c - th0) / (2 * math.pi)) if c else 0
    best = math.inf
    for th in (th0 + 2 * math.pi * (k + j) for j in (-1, 0, 1)):
        for _ in range(30):
            x = np.array([R * math.cos(th), R * math.sin(th), c * th])
            dx = np.array([-R * math.sin(th), R * math.cos(th), c])
            ddx = np.array([-R * math.cos(th), -R * math.sin(th), 0.0])
            g1 = (x - p) @ dx
            g2 = dx @ dx + (x - p) @ ddx
            step = g1 / g2
            th -= step
            if abs(step) < 1e-16:
                break
        x = np.array([R * math.cos(th), R * math.sin(th), c * th])
        best = min(best, float(np.linalg.norm(x - p)))
    return best


def m10_groove(doc):
    """ISO 68-1 basic profile of M10 x 1.5 as the groove between two threads: flanks at
    60 degrees, the root flat P/4 at the minor diameter d1 = d - 1.0825 P, reaching out
    to r = 5.1 (outside the bolt, so no face of the cut is tangent to the cylinder)."""
    P, r1, ro = 1.5, (10 - 1.082532 * 1.5) / 2, 5.1
    half_out = P / 8 + (ro - r1) * math.tan(math.radians(30))
    return polygon_sketch(doc, "Groove", [(r1, -P / 8), (ro, -half_out), (ro, half_out),
                                          (r1, P / 8)])


class HelicalTest(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("Helical")
        self.tmp = tempfile.mkdtemp(prefix="rm_helical_")

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_pappus_volume_of_a_triangle(self):
        tri = [(4.0, -0.5), (5.0, 0.0), (4.0, 0.5)]
        sk = polygon_sketch(self.doc, "Triangle", tri)
        for turns, hand in ((1.5, "right"), (2.25, "left")):
            h = app.make_helical_sweep(self.doc, sk, pitch=2.0, turns=turns,
                                       axis="sketch vertical axis", handedness=hand,
                                       tolerance=1e-9, mode="solid")
            self.assertEqual(h.Status, "OK", h.Status)
            self.assertTrue(h.Shape.isValid())
            self.assertEqual(len(h.Shape.Solids), 1)
            self.assertTrue(h.Shape.Shells[0].isClosed())
            area, rho_c = 0.5, (4 + 5 + 4) / 3
            pappus = area * rho_c * 2 * math.pi * turns
            vol = divergence_volume(h.Shape)
            self.assertLess(abs(abs(vol) / pappus - 1), 1e-6, (vol, pappus))
            self.assertLessEqual(h.AxialError, 1e-9)

    def test_distance_to_the_helix_tube(self):
        R, r, pitch = 5.0, 0.5, 2.0
        tangent = V(0, R, pitch / (2 * math.pi))
        for turns, rel in ((1, 1e-6), (3, 1e-9)):
            circle = self.doc.addObject("Part::Circle", "Circle")
            circle.Radius = r
            circle.Placement = FreeCAD.Placement(V(R, 0, 0),
                                                 FreeCAD.Rotation(V(0, 0, 1), tangent))
            self.doc.recompute()
            tol = rel * r
            h = app.make_helical_sweep(self.doc, circle, pitch=pitch, turns=turns,
                                       axis=((0, 0, 0), (0, 0, 1)), tolerance=tol,
                                       mode="faces")
            self.assertEqual(h.Status, "OK", h.Status)
            face = h.Shape.Faces[0]
            u0, u1, v0, v1 = face.ParameterRange
            worst = 0.0
            for u in np.linspace(u0, u1, 41):
                for v in np.linspace(v0, v1, 9):
                    p = vec(face.valueAt(u, v))
                    worst = max(worst, abs(helix_distance(p, R, pitch) - r))
            self.assertLessEqual(worst, tol + 1e-12 * R, f"{turns} turns: {worst:g} > {tol:g}")
            self.assertLessEqual(h.AxialError, tol)
            # the end cross-section is an exact copy of the profile, moved by the screw
            q = vec(face.valueAt(u1, v0))
            th = 2 * math.pi * turns
            p0 = vec(face.valueAt(u0, v0))
            moved = np.array([p0[0] * math.cos(th) - p0[1] * math.sin(th),
                              p0[0] * math.sin(th) + p0[1] * math.cos(th),
                              p0[2] + pitch * turns])
            np.testing.assert_allclose(q, moved, atol=1e-12 * R)

    def test_m10_thread_cut_and_step(self):
        groove = m10_groove(self.doc)
        thread = app.make_helical_sweep(self.doc, groove, pitch=1.5, turns=4,
                                        axis="sketch vertical axis", tolerance=1e-7,
                                        mode="solid")
        self.assertEqual(thread.Status, "OK", thread.Status)
        bolt = Part.makeCylinder(5, 10, V(0, 0, -2))
        cut = bolt.cut(thread.Shape)
        self.assertTrue(cut.isValid())
        self.assertEqual(len(cut.Solids), 1)
        self.assertTrue(all(s.isClosed() for s in cut.Shells))
        self.assertLess(cut.Volume, bolt.Volume)
        path = os.path.join(self.tmp, "m10.step")
        cut.exportStep(path)
        back = Part.read(path)
        self.assertTrue(back.isValid())
        self.assertEqual(len(back.Solids), 1)
        self.assertEqual(len(back.Faces), len(cut.Faces))
        self.assertTrue(all(sh.isClosed() for sh in back.Shells))
        # OCC integrates the areas of the re-read (periodic) surfaces slightly differently
        self.assertLess(abs(back.Area / cut.Area - 1), 1e-4)
        bb1, bb2 = back.BoundBox, cut.BoundBox
        for a, b in ((bb1.XMin, bb2.XMin), (bb1.XMax, bb2.XMax), (bb1.ZMin, bb2.ZMin),
                     (bb1.ZMax, bb2.ZMax)):
            self.assertAlmostEqual(a, b, delta=1e-6)

    def test_bad_input(self):
        sk = polygon_sketch(self.doc, "Triangle", [(4.0, -0.5), (5.0, 0.0), (4.0, 0.5)])
        with self.assertRaisesRegex(ValueError, "Pitch is 0"):
            app.make_helical_sweep(self.doc, sk, pitch=0, turns=1)
        with self.assertRaisesRegex(ValueError, "finite"):
            app.make_helical_sweep(self.doc, sk, pitch=float("nan"), turns=1)
        with self.assertRaisesRegex(ValueError, "Tolerance is 0"):
            app.make_helical_sweep(self.doc, sk, pitch=2, turns=1, tolerance=0)
        with self.assertRaisesRegex(ValueError, "Turns > 0"):
            app.make_helical_sweep(self.doc, sk, pitch=2, turns=0)
        with self.assertRaisesRegex(ValueError, "handedness='left'"):
            app.make_helical_sweep(self.doc, sk, pitch=-2, turns=1)
        self.assertEqual([o for o in self.doc.Objects if o.Name.startswith("Helical")], [])
        h = app.make_helical_sweep(self.doc, sk, pitch=2, turns=1, tolerance=1e-30,
                                   axis="sketch vertical axis")
        self.assertTrue(h.Status.startswith("Invalid"), h.Status)
        self.assertIn("tol", h.Status)
        h.Tolerance = 1e-7
        h.Pitch = 0
        self.doc.recompute()
        self.assertIn("Pitch is 0", h.Status)
        # a profile across the axis: built, with the warning
        across = polygon_sketch(self.doc, "Across", [(-1.0, -0.5), (1.0, -0.5), (1.0, 0.5)])
        a = app.make_helical_sweep(self.doc, across, pitch=2, turns=1,
                                   axis="sketch vertical axis", mode="faces")
        self.assertIn("crosses the screw axis", a.Info)

    def test_height_and_linked_axis(self):
        sk = polygon_sketch(self.doc, "Triangle", [(4.0, -0.5), (5.0, 0.0), (4.0, 0.5)])
        line = self.doc.addObject("Part::Line", "AxisLine")
        line.X1, line.Y1, line.Z1, line.X2, line.Y2, line.Z2 = 0, 0, -5, 0, 0, 5
        self.doc.recompute()
        h = app.make_helical_sweep(self.doc, sk, pitch=2, height=3, axis=(line, "Edge1"),
                                   mode="shell")
        self.assertEqual(h.Status, "OK", h.Status)
        self.assertIn("1.5 turns", h.Info)
        zs = [v.Point.z for v in h.Shape.Vertexes]
        self.assertAlmostEqual(max(zs), 3.5, delta=1e-9)


if __name__ == "__main__":
    unittest.main()
