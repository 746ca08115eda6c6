"""Robustness of the FreeCAD layer (issue 13, items 1-3 and large inputs), in freecadcmd.

    freecadcmd -P tests/freecad -t test_fc_robust -M .

Regression tests of the reported failures:
1. a t-range a few ulps wide at large |t| spun for ever inside OCC (isValid,
   sewing): now refused before any kernel call.  The documents of the report
   run in a child freecadcmd with a timeout (a case past 20 s is a hang);
2. shell and solid mode refused a profile of separate wires ("Shape is not a
   shell"): now one shell or solid per connected wire;
3. raw kernel text as the reason ("NCollection_Array1::Create", "Unknown
   exception while reading attribute 'Curve'"): now the project's words, naming
   the edge and the fix, with the previous shape kept;
4. degrees OCC refuses (> 25) are named before any work is spent.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import warnings

import numpy as np

import FreeCAD
import Part

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

import RationalMotion as rm                       # noqa: E402
from RationalMotion import app                    # noqa: E402
from RationalMotion.app import part as P          # noqa: E402

V = FreeCAD.Vector
KERNEL_WORDS = ("NCollection", "Unknown exception", "Standard_", "TopoShape", "BRep_",
                "Shape is not a shell", "OCC reports")
HANG_RANGES = [(1e6, 1e6 + 1e-8), (1e9, 1e9 + 1e-6)]

CHILD = r'''
import json, sys
sys.path.insert(0, {root!r})
import FreeCAD, Part
from RationalMotion import app
V = FreeCAD.Vector
doc = FreeCAD.newDocument("Hang")
sk = doc.addObject("Sketcher::SketchObject", "Sketch")
sk.addGeometry(Part.LineSegment(V(1, 0, 0), V(2, 1, 0)))
doc.recompute()
m = app.make_motion(doc, "darboux")
out = []
for t_range in {ranges!r}:
    for mode in ("faces", "shell", "solid"):
        s = app.make_sweep(doc, m, sk, t_range=t_range, mode=mode)
        out.append([list(t_range), mode, s.Status, s.Shape.isNull()])
    tr = app.make_trajectory(doc, m, V(1, 0, 0), t_range=t_range)
    out.append([list(t_range), "trajectory", tr.Status, tr.Shape.isNull()])
with open({path!r}, "w") as f:
    json.dump(out, f)
'''


def freecadcmd():
    for name in ("freecadcmd", "FreeCADCmd"):
        exe = shutil.which(name)
        if exe:
            return exe
    return None


class RobustCase(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("Robust")
        self.motion = app.make_motion(self.doc, rm.motions.darboux())

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)

    def assertOwnWords(self, status):
        self.assertTrue(status.startswith("Invalid: "), status)
        reason = status[len("Invalid: "):].strip()
        self.assertGreater(len(reason), 20, status)
        for w in KERNEL_WORDS:
            self.assertNotIn(w, status)

    def part_feature(self, edges, name="Profile"):
        obj = self.doc.addObject("Part::Feature", name)
        obj.Shape = Part.Compound(edges)
        return obj


class NoHang(RobustCase):
    def test_ranges_doubles_cannot_resolve_are_refused(self):
        for a, b in HANG_RANGES + [(1e3, 1e3 + 1e-12), (0.0, 1e-10)]:
            with self.assertRaises(ValueError) as ctx:
                P.check_t_range(a, b)
            self.assertIn("widen", str(ctx.exception))
        # wide enough ranges pass, also far from 0 (1e-9 |t| is 7 of 16 digits)
        self.assertEqual(P.check_t_range(1e6, 1e6 + 1e-2), (1e6, 1e6 + 1e-2))
        self.assertEqual(P.check_t_range(-1, 2), (-1.0, 2.0))

    def test_patches_are_refused_before_occ(self):
        # the surfaces themselves come from the core (no OCC); to_shape must refuse them
        # up front: a call into OCC here would not return
        prof = P.profile_from_shape(Part.LineSegment(V(1, 0, 0), V(2, 1, 0)).toShape())
        for a, b in HANG_RANGES:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                S = rm.sweep(rm.motions.darboux(), list(prof), t_range=(a, b))
            for mode in ("faces", "shell", "solid"):
                with self.assertRaises(ValueError) as ctx:
                    P.to_shape(S, mode)
                self.assertIn("widen", str(ctx.exception))

    def test_almost_resting_motion_is_named(self):
        # Darboux at t ~ 1e6 barely moves: every trajectory is shorter than 1e-7
        sk = self.part_feature([Part.LineSegment(V(1, 0, 0), V(2, 1, 0)).toShape()])
        for mode in ("faces", "shell", "solid"):
            s = app.make_sweep(self.doc, self.motion, sk, t_range=(1e6, 1e6 + 1e-3),
                               mode=mode)
            self.assertOwnWords(s.Status)
            self.assertIn("range where the profile moves", s.Status)

    def test_reported_documents_in_a_child_process(self):
        exe = freecadcmd()
        self.assertIsNotNone(exe, "freecadcmd not on PATH")
        with tempfile.TemporaryDirectory() as tmp:
            script = os.path.join(tmp, "hang_case.py")
            result = os.path.join(tmp, "result.json")
            with open(script, "w") as f:
                f.write(CHILD.format(root=ROOT, ranges=HANG_RANGES, path=result))
            # 8 recomputes: a hang is any of them past 20 s (plus start-up)
            try:
                subprocess.run([exe, script], timeout=20 * 8 + 60, capture_output=True)
            except subprocess.TimeoutExpired:
                self.fail("a MotionSurface on a range of a few ulps still hangs")
            with open(result) as f:
                rows = json.load(f)
        self.assertEqual(len(rows), 8)
        for t_range, what, status, null in rows:
            self.assertOwnWords(status)
            self.assertIn("widen", status, (t_range, what))
            self.assertTrue(null, (t_range, what))     # nothing half-built


class DisconnectedProfiles(RobustCase):
    def test_line_plus_circle(self):
        sk = self.doc.addObject("Sketcher::SketchObject", "Sketch")
        sk.addGeometry(Part.LineSegment(V(5, 0, 0), V(6, 1, 0)))
        sk.addGeometry(Part.Circle(V(3, 0, 0), V(0, 0, 1), 1))
        self.doc.recompute()
        s = app.make_sweep(self.doc, self.motion, sk, t_range=(0, 1), mode="shell")
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertEqual(s.Shape.ShapeType, "Compound")
        self.assertEqual(len(s.Shape.Shells), 2)
        self.assertTrue(s.Shape.isValid())
        s.Mode = "solid"
        self.doc.recompute()
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertEqual(len(s.Shape.Solids), 1)          # the circle's; the line is open
        self.assertTrue(s.Shape.isValid())
        self.assertIn("profile edges 1 is open", s.Info)

    def test_only_open_wires_in_solid_mode(self):
        sk = self.part_feature([Part.LineSegment(V(5, 0, 0), V(6, 1, 0)).toShape(),
                                Part.LineSegment(V(2, 0, 0), V(3, 1, 0)).toShape()])
        s = app.make_sweep(self.doc, self.motion, sk, t_range=(0, 1), mode="solid")
        self.assertOwnWords(s.Status)
        self.assertIn("no wire of the profile is closed", s.Status)


class OwnWords(RobustCase):
    def test_tiny_edge_next_to_a_long_one(self):
        long_ = Part.LineSegment(V(1, 0, 0), V(3.2, 0, 0)).toShape()          # 2.2
        for length in (1e-11, 5e-11, 1e-10, 1e-8):
            tiny = Part.Edge(Part.LineSegment(V(3.2, 0, 0), V(3.2, length, 0)))
            obj = self.part_feature([long_, tiny], f"Tiny{len(self.doc.Objects)}")
            s = app.make_sweep(self.doc, self.motion, obj, t_range=(0, 1), mode="solid")
            self.assertOwnWords(s.Status)
            self.assertIn("Edge2", s.Status)
            self.assertIn("shorter than OCC's tolerance", s.Status)
            self.assertIn("delete it", s.Status)

    def test_tiny_edges_elsewhere(self):
        edges = [Part.Circle(V(3, 0, 0), V(0, 0, 1), 1).toShape(),
                 Part.Edge(Part.Circle(V(6, 0, 0), V(0, 0, 1), 2e-9)),
                 Part.Edge(Part.LineSegment(V(8, 0, 0), V(8, 3e-9, 0)))]
        obj = self.part_feature(edges)
        for mode in ("faces", "shell", "solid"):
            s = app.make_sweep(self.doc, self.motion, obj, t_range=(0, 1), mode=mode)
            self.assertOwnWords(s.Status)
            self.assertRegex(s.Status, r"Edge[23]")

    def test_previous_shape_is_kept(self):
        sk = self.part_feature([Part.Circle(V(3, 0, 0), V(0, 0, 1), 1).toShape()])
        s = app.make_sweep(self.doc, self.motion, sk, t_range=(0, 1), mode="solid")
        self.assertEqual(s.Status, "OK", s.Status)
        volume = s.Shape.Volume
        sk.Shape = Part.Compound([Part.Circle(V(3, 0, 0), V(0, 0, 1), 1).toShape(),
                                  Part.Edge(Part.LineSegment(V(3, 0, 0), V(3, 5e-11, 0)))])
        self.doc.recompute()
        self.assertOwnWords(s.Status)
        self.assertIn("keeping the previous shape", s.Status)
        self.assertAlmostEqual(s.Shape.Volume, volume, delta=1e-9 * volume)

    def test_kernel_exceptions_are_translated(self):
        reason = P.own_words(Part.OCCError("NCollection_Array1::Create"), "the Bewegflaeche")
        self.assertNotIn("NCollection", reason)
        self.assertIn("the Bewegflaeche", reason)
        self.assertIn("tiny", reason)
        self.assertEqual(P.own_words(ValueError("TStart=1 must be smaller than TEnd=0")),
                         "TStart=1 must be smaller than TEnd=0")


class LargeInputs(RobustCase):
    def test_motion_of_order_26_is_refused_before_work(self):
        # a spherical motion (D = 0) with a primal part of degree 13: order 26
        M = rm.Motion.from_dual_quaternion([[1] * 14, [0, 1] * 7, [2, 0, 1], [0] * 13 + [1]],
                                           [[0]] * 4)
        self.assertEqual(M.order, 26)
        m = app.make_motion(self.doc, M)
        sk = self.part_feature([Part.Circle(V(3, 0, 0), V(0, 0, 1), 1).toShape()])
        s = app.make_sweep(self.doc, m, sk, t_range=(0, 1))
        self.assertOwnWords(s.Status)
        self.assertIn("at most 25", s.Status)
        self.assertTrue(s.Shape.isNull())
        tr = app.make_trajectory(self.doc, m, V(1, 2, 3), t_range=(0, 1))
        self.assertIn("at most 25", tr.Status)

    def test_profile_degree_26_is_refused_before_occ(self):
        deg = 26
        c = rm.NurbsCurve(deg, [0.0] * (deg + 1) + [1.0] * (deg + 1),
                          np.column_stack([np.linspace(2, 3, deg + 1), np.zeros(deg + 1),
                                           np.sin(np.linspace(0, 3, deg + 1))]),
                          np.ones(deg + 1))
        S = rm.sweep(rm.motions.darboux(), c, t_range=(0, 1))
        for mode in ("faces", "shell", "solid"):
            with self.assertRaises(ValueError) as ctx:
                P.to_shape(S, mode)
            self.assertIn("at most 25", str(ctx.exception))
        with self.assertRaises(ValueError):
            P.check_degree(c.degree, "the curve")

    def test_order_25_is_accepted(self):
        P.check_degree(25, "a motion of order 25")


if __name__ == "__main__":
    unittest.main()
