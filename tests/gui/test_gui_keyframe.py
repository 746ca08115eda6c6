"""Motion design in the real GUI (under Xvfb), issue 9.

    QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox xvfb-run -a -s "-screen 0 1280x1024x24" \
        freecad -P tests/gui -t test_gui_keyframe -M .

The Motion panel's matrix / dual-quaternion input, the "Spherical motion from
curve" command and the "Motion through poses" command run with a real
selection; panels are driven through their widgets and accepted.  A top view
of a keyframe motion and its Bewegfläche is saved to out/gui/keyframe.png
(docs/img/keyframe.png with RM_UPDATE_DOCS=1).
"""
import os
import unittest

import FreeCAD
import FreeCADGui
import Part

from guitest import GuiHarness, ROOT, HERE, process, report_text  # noqa: F401

V = FreeCAD.Vector
MATRIX = [["1, 0, 1", "0", "0", "0"],
          ["1, 2", "1, 0, -1", "0, -2", "0"],
          ["0, 0, 3", "0, 2", "1, 0, -1", "0"],
          ["0, 1, 0, 1", "0", "0", "1, 0, 1"]]


class MotionInputGui(GuiHarness, unittest.TestCase):
    DOC_NAME = "KeyframeGui"

    def test_01_matrix_input_in_the_panel(self):
        self.run_command("RationalMotion_NewMotion")
        p = self.panel()
        f = p.form
        f.inputCombo.setCurrentIndex(f.inputCombo.findText("matrix"))
        f.inputCombo.activated.emit(f.inputCombo.currentIndex())
        process()
        self.assertTrue(f.matrixGroup.isVisibleTo(f))
        self.assertFalse(f.dqGroup.isVisibleTo(f))
        self.assertEqual(p.obj.Input, "matrix")
        # the current motion (Darboux) is shown as its matrix: a valid start
        self.assertIn(f"order m = {p.obj.Order}, class k = {p.obj.Class}", f.inputStatusLabel.text())
        edits = p.source_edits["matrix"]
        edits[5].setText("2, 0, -1")                        # no longer a rotation
        edits[5].textEdited.emit("2, 0, -1")
        process()
        self.assertIn("not orthogonal", f.inputStatusLabel.text())
        for e, text in zip(edits, [x for row in MATRIX for x in row]):
            e.setText(text)
            e.textEdited.emit(text)
        process(0.4)                                        # the push timer
        self.assertIn("order m = 3, class k = 1", f.inputStatusLabel.text())
        self.assertTrue(p.accept())
        m = self.doc.getObject(p.obj.Name)
        self.assertEqual((m.Input, m.Status, m.Order, m.Class), ("matrix", "OK", 3, 1))
        self.assertEqual(list(m.MatrixEntries), [x for row in MATRIX for x in row])
        self.assertNoUnexpected()

    def test_02_dual_quaternion_input_refuses_a_bad_study_condition(self):
        self.run_command("RationalMotion_NewMotion")
        p = self.panel()
        f = p.form
        f.inputCombo.setCurrentIndex(f.inputCombo.findText("dual quaternion"))
        f.inputCombo.activated.emit(f.inputCombo.currentIndex())
        process()
        self.assertTrue(f.dqGroup.isVisibleTo(f))
        e = p.source_edits["dual quaternion"][4]            # q0
        e.setText("5, 1")
        e.textEdited.emit("5, 1")
        process(0.4)
        self.assertIn("Study condition", f.inputStatusLabel.text())
        self.assertFalse(p.accept())                        # the panel stays open
        self.assertTrue(any("Study" in t for _, t in self.messages.MESSAGES))
        p.reject()
        self.assertNoUnexpected()

    def test_03_spherical_motion_from_curve(self):
        import RationalMotion as rm
        from RationalMotion.app import part as P
        S = rm.motions.spherical(k=2, seed=1)
        c = S.trajectory((0, 0, 3), t_range=(0, 1))
        edge = P.to_edge(rm.NurbsCurve(c.degree, c.knots, c.poles + [1, 2, 3], c.weights))
        feat = self.doc.addObject("Part::Feature", "Curve")
        feat.Shape = edge
        self.doc.recompute()
        self.assertIn("RationalMotion_SphericalCurve", FreeCADGui.listCommands())
        self.run_command("RationalMotion_SphericalCurve", (feat, "Edge1"))
        made = [o for o in self.doc.Objects if o.Name.startswith("SphericalMotion")]
        self.assertEqual(len(made), 1, self.messages.MESSAGES)
        m = made[0]
        self.assertEqual((m.Order, m.Class, m.Status), (4, 2, "OK"))
        self.assertIn("spherical", m.Classification)
        # nothing selected: a warning, no object
        self.messages.MESSAGES.clear()
        self.run_command("RationalMotion_SphericalCurve")
        self.assertTrue(any("exactly one edge" in t for _, t in self.messages.MESSAGES))
        self.doc.undo()
        self.assertEqual([o for o in self.doc.Objects if o.Name.startswith("Spherical")], [])
        self.assertNoUnexpected()


POSES = [((0, 0, 0), ((0, 0, 1), 0)), ((30, 0, 6), ((0, 0, 1), 50)),
         ((38, 28, 12), ((1, 1, 0), 80)), ((8, 40, 9), ((0, 1, 1), 150)),
         ((-18, 20, 0), ((1, 0, 0), 210))]


class KeyframeGui(GuiHarness, unittest.TestCase):
    DOC_NAME = "KeyframeGui2"

    def lcs(self):
        out = []
        for i, (c, (axis, angle)) in enumerate(POSES):
            o = self.doc.addObject("PartDesign::CoordinateSystem", f"LCS{i}")
            o.Placement = FreeCAD.Placement(V(*c), FreeCAD.Rotation(V(*axis), angle))
            out.append(o)
        self.doc.recompute()
        return out

    def test_01_command_with_selected_lcs(self):
        from RationalMotion.app import make
        from RationalMotion.gui import keyframe_tool
        self.assertCommandsWithIcons(["RationalMotion_KeyframeMotion",
                                      "RationalMotion_SphericalCurve"])
        lcs = self.lcs()
        self.run_command("RationalMotion_KeyframeMotion", *lcs[:4])
        p = self.panel()
        self.assertIsInstance(p, keyframe_tool.KeyframePanel)
        f = p.form
        self.assertEqual(f.keyframeList.count(), 4)
        self.assertIn("order m = 6, class k = 3", f.resultLabel.text())
        # continuity 1: order 4, class 2, shown live
        f.continuitySpin.setValue(1)
        process()
        self.assertIn("order m = 4, class k = 2", f.resultLabel.text())
        f.continuitySpin.setValue(2)
        # pick the fifth keyframe in the panel
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(lcs[4])
        f.addButton.click()
        process()
        self.assertEqual(f.keyframeList.count(), 5)
        self.assertEqual(list(p.obj.Keyframes), lcs)
        # polynomial of 5 poses: class 3 (ceil(12/4))
        f.kindCombo.setCurrentIndex(f.kindCombo.findText("polynomial"))
        f.kindCombo.activated.emit(f.kindCombo.currentIndex())
        process()
        self.assertIn("class k = 3", f.resultLabel.text())
        f.kindCombo.setCurrentIndex(f.kindCombo.findText("spline"))
        f.kindCombo.activated.emit(f.kindCombo.currentIndex())
        f.timeSlider.setValue(400)
        process()
        self.assertTrue(p.accept())
        k = p.obj
        self.assertEqual((k.Status, k.Order, k.Class, len(k.Keyframes)), ("OK", 6, 3, 5))
        self.assertIsInstance(k.ViewObject.Proxy, keyframe_tool.ViewProviderKeyframeMotion)
        # a Bewegfläche of a circle along it, then the picture
        circle = self.doc.addObject("Part::Circle", "Circle")
        circle.Radius = 4
        circle.Placement = FreeCAD.Placement(V(0, 0, 0), FreeCAD.Rotation(V(0, 1, 0), 90))
        self.doc.recompute()
        surf = make.make_sweep(self.doc, k, circle)
        self.assertEqual(surf.Status, "OK")
        surf.ViewObject.Transparency = 30
        surf.ViewObject.ShapeColor = (0.55, 0.7, 0.9)
        for o in lcs:
            o.ViewObject.Visibility = False     # the preview draws the keyframes' frames
        circle.ViewObject.Visibility = False
        process(0.3)
        # the motion preview's coin nodes: trajectories plus a frame per keyframe
        from pivy import coin
        self.assertGreaterEqual(k.ViewObject.Proxy.axes_sep.getNumChildren(), 3 + 5)
        view = FreeCADGui.ActiveDocument.ActiveView
        view.viewIsometric()
        view.fitAll()
        process(0.3)
        paths = [os.path.join(ROOT, "out", "gui", "keyframe.png")]
        if os.environ.get("RM_UPDATE_DOCS") == "1":
            paths.append(os.path.join(ROOT, "docs", "img", "keyframe.png"))
        for path in paths:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            view.saveImage(path, 1200, 900, "White")
            self.assertGreater(os.path.getsize(path), 10000)
        # moving a keyframe updates the motion and the surface
        lcs[2].Placement = FreeCAD.Placement(V(45, 30, 20), FreeCAD.Rotation(V(0, 0, 1), 90))
        self.doc.recompute()
        self.assertEqual((k.Status, surf.Status), ("OK", "OK"))
        self.assertNoUnexpected()
        del coin

    def test_03_classify_and_animate_a_keyframe_motion(self):
        from RationalMotion.app import make
        from RationalMotion.gui import classify_tool, animate_tool
        lcs = self.lcs()
        k = make.make_keyframe_motion(self.doc, lcs[:4])
        self.run_command("RationalMotion_Classify", k)
        p = self.panel()
        self.assertIsInstance(p, classify_tool.ClassifyPanel)
        text = "\n".join(p.lines)
        self.assertIn("order m = 6, class k = 3", text)
        self.assertIn("spline motion, 3 piece(s), C^2", text)
        p.reject()
        box = self.doc.addObject("Part::Box", "Box")
        self.doc.recompute()
        self.run_command("RationalMotion_Animate", box, k)
        a = self.panel()
        self.assertIsInstance(a, animate_tool.AnimatePanel)
        t = k.Parameters[2]                       # at a keyframe the box sits on its pose
        a.set_t(t)
        process()
        self.assertTrue(box.Placement.isSame(lcs[2].Placement, 1e-9)
                        if hasattr(box.Placement, "isSame") else
                        (box.Placement.Base - lcs[2].Placement.Base).Length < 1e-9)
        a.reject()
        self.assertNoUnexpected()

    def test_02_without_placement_and_cancel(self):
        lcs = self.lcs()
        group = self.doc.addObject("App::DocumentObjectGroup", "Group")
        self.run_command("RationalMotion_KeyframeMotion", lcs[0], group)
        self.assertTrue(any("Group: no Placement" in t for _, t in self.messages.MESSAGES))
        p = self.panel()
        self.assertEqual(p.form.keyframeList.count(), 1)
        self.assertIn("at least 2 poses", p.form.resultLabel.text())
        self.assertFalse(p.accept())                    # stays open: 1 pose is no motion
        p.reject()
        self.assertEqual([o for o in self.doc.Objects if o.Name.startswith("Keyframe")], [])
        self.assertCancelRemovesNew("RationalMotion_KeyframeMotion")
        self.assertNoUnexpected()


if __name__ == "__main__":
    unittest.main()
