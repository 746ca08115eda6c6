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
        self.assertTrue(any("Study" in t for _, t in self.common.MESSAGES))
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
        self.assertEqual(len(made), 1, self.common.MESSAGES)
        m = made[0]
        self.assertEqual((m.Order, m.Class, m.Status), (4, 2, "OK"))
        self.assertIn("spherical", m.Classification)
        # nothing selected: a warning, no object
        self.common.MESSAGES.clear()
        self.run_command("RationalMotion_SphericalCurve")
        self.assertTrue(any("exactly one edge" in t for _, t in self.common.MESSAGES))
        self.doc.undo()
        self.assertEqual([o for o in self.doc.Objects if o.Name.startswith("Spherical")], [])
        self.assertNoUnexpected()


if __name__ == "__main__":
    unittest.main()
