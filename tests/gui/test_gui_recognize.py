"""The 'Recognise Bewegfläche' command in the real GUI (under Xvfb), issue 14.

    QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox xvfb-run -a -s "-screen 0 1280x1024x24" \
        freecad -P tests/gui -t test_gui_recognize -M .

A Bewegfläche written to STEP and read back is selected as a face (Gui.Selection) and
recognised: the command creates a Motion of the original order and class, the profile and
a MotionSurface lying on the imported face (OCC distances), as one undo step.  Faces that
are no Bewegfläche (a box's plane, a loft) are refused with a message and nothing is
created.  The Classify panel shows the split of seed 000 §4 (spherical part + translation,
and for a Darboux motion the elliptic motion + axial oscillation) and draws the translation
curve, the origin's path, in the motion's fixed frame.
"""
import os
import unittest

import FreeCAD
import FreeCADGui

from guitest import GuiHarness, process  # noqa: F401

COMMAND = "RationalMotion_Recognize"


class RecognizeGui(GuiHarness, unittest.TestCase):
    DOC_NAME = "RecognizeGui"
    TMP_PREFIX = "rm_gui_recognize_"

    def imported(self):
        import RationalMotion as rm
        from RationalMotion.app import part
        M = rm.motions.roeschel_quartic()
        prof = rm.profiles.arc((3, 0, 0), 1.0, 0.2, 2.8, normal=(0, 1, 0))
        S = rm.sweep(M, prof, t_range=(-1, 1))
        path = os.path.join(self.tmp, "surface.step")
        part.write_step([part.to_shape(S, mode="faces")], path)
        obj = self.doc.addObject("Part::Feature", "Imported")
        obj.Shape = part.read_step(path)
        self.doc.recompute()
        return obj

    def test_00_command_with_icon(self):
        self.assertCommandsWithIcons([COMMAND])

    def test_10_recognise_an_imported_face(self):
        import Part
        src = self.imported()
        n = len(self.doc.Objects)
        self.doc.UndoMode = 1
        self.run_command(COMMAND, (src, "Face1"))
        self.assertNoUnexpected()
        new = self.doc.Objects[n:]
        self.assertEqual(len(new), 3, [o.Name for o in new])
        motion = next(o for o in new if getattr(o, "Order", None) is not None)
        surface = next(o for o in new if o.Name.startswith("RecognisedSurface"))
        self.assertEqual((motion.Order, motion.Class), (4, 1))
        self.assertEqual(surface.Status, "OK")
        face = src.Shape.Faces[0]
        u0, u1, v0, v1 = face.ParameterRange
        for u in (u0, 0.5 * (u0 + u1), u1):
            for v in (v0, 0.5 * (v0 + v1), v1):
                d = surface.Shape.distToShape(Part.Vertex(face.valueAt(u, v)))[0]
                self.assertLess(d, 1e-7)
        self.assertFalse(src.ViewObject.Visibility)
        self.assertTrue(any("is a Bewegfläche" in t for _, t in self.messages.MESSAGES))
        self.assertEqual([s.Object for s in FreeCADGui.Selection.getSelectionEx()], [surface])
        self.doc.undo()
        self.assertEqual(len(self.doc.Objects), n)

    def test_20_refusals(self):
        box = self.doc.addObject("Part::Box", "Box")
        c1 = self.doc.addObject("Part::Circle", "C1")
        e2 = self.doc.addObject("Part::Ellipse", "E2")
        e2.Placement.Base = FreeCAD.Vector(0.2, 0, 2)
        e2.MajorRadius, e2.MinorRadius = 3, 1
        self.doc.recompute()
        loft = self.doc.addObject("Part::Loft", "Loft")
        loft.Sections = [c1, e2]
        self.doc.recompute()
        n = len(self.doc.Objects)
        for sel, words in (((box, "Face1"), "B-spline"), ((loft, "Face1"), "deviation"),
                           (None, "select one B-spline face")):
            with self.subTest(words=words):
                self.messages.MESSAGES.clear()
                if sel is None:
                    self.run_command(COMMAND)
                else:
                    self.run_command(COMMAND, sel)
                self.assertNoUnexpected()
                self.assertTrue(any(words in t for lvl, t in self.messages.MESSAGES
                                    if lvl == "warning"), self.messages.MESSAGES)
                self.assertEqual(len(self.doc.Objects), n)

    def test_30_classify_shows_the_split(self):
        import numpy as np
        import RationalMotion as rm
        from RationalMotion import app
        from RationalMotion.gui import classify_tool
        m = app.make_motion(self.doc, rm.motions.darboux(), name="Darboux", t_range=(-1, 2))
        m.FixedFrame = FreeCAD.Placement(FreeCAD.Vector(1, 2, 3),
                                         FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), 30))
        self.doc.recompute()
        self.run_command("RationalMotion_Classify", m)
        p = self.panel()
        self.assertIsInstance(p, classify_tool.ClassifyPanel)
        text = "\n".join(p.split_lines)
        self.assertIn("spherical part x -> U x / xi: order 2, class 1", text)
        self.assertIn("translation part v / (v0* xi) on t in [-1, 2]", text)
        self.assertIn("planar elliptic motion", text)
        self.assertIn("harmonic axial oscillation", text)
        self.assertIn("harmonic axial oscillation", p.form.splitText.toPlainText())
        n = len(self.doc.Objects)
        p.form.drawTranslationButton.click()
        process()
        self.assertNoUnexpected()
        self.assertEqual(len(self.doc.Objects), n + 1)
        edge = self.doc.Objects[-1].Shape.Edges[0]
        M = rm.motions.darboux()
        for t in (-1.0, 0.5, 2.0):
            want = m.FixedFrame.multVec(FreeCAD.Vector(*M.apply([0.0, 0.0, 0.0], t)))
            self.assertLess((edge.valueAt(t) - want).Length, 1e-9)
        self.close_task_dialog()
        # a range through infinity: said in the panel, nothing drawn
        c = app.make_motion(self.doc, rm.motions.cubic_darboux(root=2), name="Cubic",
                            t_range=(0, 3))
        self.run_command("RationalMotion_Classify", c)
        p = self.panel()
        self.assertNotIn("Darboux motion =", "\n".join(p.split_lines))
        n = len(self.doc.Objects)
        p.form.drawTranslationButton.click()
        process()
        self.assertNoUnexpected()
        self.assertEqual(len(self.doc.Objects), n)
        self.assertTrue(any(lvl == "warning" for lvl, _ in self.messages.MESSAGES))

    def test_31_classify_split_of_a_spline_motion(self):
        """A KeyframeMotion (spline motion): the panel says the spherical part is piecewise
        and draws the origin's trajectory."""
        from RationalMotion import app
        if not hasattr(app.make, "make_keyframe_motion"):
            self.fail("app.make.make_keyframe_motion is missing")
        V, Rot = FreeCAD.Vector, FreeCAD.Rotation
        pls = [FreeCAD.Placement(V(0, 0, 0), Rot()),
               FreeCAD.Placement(V(2, 1, 0), Rot(V(0, 0, 1), 60)),
               FreeCAD.Placement(V(4, 0, 1), Rot(V(0, 1, 1), 120))]
        k = app.make.make_keyframe_motion(self.doc, pls)
        self.assertTrue(str(k.Status).startswith("OK"), k.Status)
        self.run_command("RationalMotion_Classify", k)
        p = self.panel()
        self.assertIn("piecewise", "\n".join(p.split_lines))
        n = len(self.doc.Objects)
        p.form.drawTranslationButton.click()
        process()
        self.assertNoUnexpected()
        self.assertEqual(len(self.doc.Objects), n + 1)
        edge = self.doc.Objects[-1].Shape.Edges[0]
        for pl, t in zip((pls[0], pls[-1]), (k.TStart, k.TEnd)):
            self.assertLess((edge.valueAt(t) - k.FixedFrame.multVec(pl.Base)).Length, 1e-7)


if __name__ == "__main__":
    unittest.main()
