"""The pole plan tools in the real GUI (under Xvfb), issue 6.

    QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox xvfb-run -a -s "-screen 0 1280x1024x24" \
        freecad -P tests/gui -t test_gui_poleplan -M .

The two commands run with a real selection (Gui.Selection); their task panels
are driven through their widgets and accepted.  Modal message boxes are off
(``messages.DIALOGS = False``); messages still reach the Report view and
``messages.MESSAGES``.  A top view of a pole plan is saved to out/poleplan.png
and docs/img/poleplan.png.
"""
import os
import unittest

import FreeCAD
import FreeCADGui
from PySide import QtCore, QtGui

from guitest import GuiHarness, ROOT, HERE, process, report_text  # noqa: F401

COMMANDS = ["RationalMotion_EquiformMotion", "RationalMotion_PolePlan"]
# the motions of the picture (and of docs/poleplan.md): z = a(t) z' + b(t)
MOTIONS = [("1, -1.5-1j", "-0.5+2j, 1+2j"), ("1, 0.5j", "-0.5j, 2+2j"), ("1, -1+1j", "-1, -1+2j")]


def count_nodes(node, type_name):
    """Number of coin nodes of the given type below ``node``."""
    from pivy import coin
    sa = coin.SoSearchAction()
    sa.setType(coin.SoType.fromName(type_name))
    sa.setInterest(coin.SoSearchAction.ALL)
    sa.setSearchingAll(True)
    sa.apply(node)
    return sa.getPaths().getLength()


class PolePlanGui(GuiHarness, unittest.TestCase):
    DOC_NAME = "PolePlanGui"
    TMP_PREFIX = "rm_gui_poleplan_"

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        from RationalMotion.gui import equiform_tool
        from RationalMotion.app import equiform_objects
        cls.tool, cls.eo = equiform_tool, equiform_objects

    # -- helpers (panel, run_command, assertNoUnexpected: guitest.GuiHarness) -------------------
    def motions(self, specs=MOTIONS):
        return [self.eo.make_equiform_motion(self.doc, a, b, name=f"M{k}")
                for k, (a, b) in enumerate(specs, start=1)]

    def type_text(self, edit, text):
        edit.setText(text)
        edit.textEdited.emit(text)
        process()

    # -- registration -----------------------------------------------------------------------------
    def test_00_commands_with_icons(self):
        # the workbench lists them (RationalMotion.gui.OPTIONAL_TOOLS) in toolbar and menu
        self.assertCommandsWithIcons(COMMANDS)

    # -- the equiform motion panel --------------------------------------------------------------
    def test_10_equiform_motion_panel(self):
        self.run_command("RationalMotion_EquiformMotion")
        p = self.panel()
        obj, f = p.obj, p.form
        self.assertTrue(self.eo.is_equiform_motion(obj))  # created at once (live)
        self.type_text(f.aEdit, "1, 0.5+1j")
        self.type_text(f.bEdit, "1j, 2")
        self.assertEqual((obj.A, obj.B), ("1, 0.5+1j", "1j, 2"))
        from RationalMotion.equiform import EquiformMotion
        ref = EquiformMotion([1, 0.5 + 1j], [1j, 2])
        self.assertEqual(f.poleLabel.text(), self.eo.format_point(ref.pole(0)))
        self.assertIn("rho = 1.11803", f.spiralLabel.text())
        f.timeSpin.setValue(0.5)
        process()
        self.assertEqual(f.poleLabel.text(), self.eo.format_point(ref.pole(0.5)))
        self.assertEqual(obj.Time, 0.5)
        # a bad coefficient: shown live in red, the object says why, OK is refused
        self.type_text(f.aEdit, "1, 2k")
        self.assertIn("Invalid", f.statusLabel.text())
        self.assertIn("A, term 2", f.statusLabel.text())
        self.assertIn("A, term 2", obj.Status)
        self.assertFalse(p.accept())
        self.assertTrue(any("A, term 2" in t for _, t in self.messages.MESSAGES))
        # a constant a(t): no pole
        self.type_text(f.aEdit, "3")
        self.assertIn("constant", f.statusLabel.text())
        # a'(t) = 0 at t: valid motion, the pole is at infinity there
        self.type_text(f.aEdit, "1, -1, 1")          # a' = 2t - 1 = 0 at t = 0.5
        self.assertEqual(f.poleLabel.text(), "at infinity")
        self.type_text(f.aEdit, "1, 0.5+1j")
        self.assertEqual(f.statusLabel.text(), "OK")
        self.assertTrue(p.accept())
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self.assertIs(self.doc.getObject(obj.Name), obj)
        self.assertEqual(obj.Status, "OK")
        self.assertEqual(self.doc.UndoNames[0], "Create equiform motion")
        self.assertEqual(obj.ViewObject.Proxy.__class__.__name__, "ViewProviderEquiformMotion")
        # Cancel removes a new motion
        self.assertCancelRemovesNew("RationalMotion_EquiformMotion")
        # double-click edits; Cancel restores
        p3 = self.edit_panel(obj)
        self.type_text(p3.form.bEdit, "7, 7")
        self.assertEqual(obj.B, "7, 7")
        p3.reject()
        self.assertEqual(obj.B, "1j, 2")
        self.assertNoUnexpected()

    # -- the pole plan panel --------------------------------------------------------------------
    def test_20_pole_plan_panel_animation_and_screenshot(self):
        m1, m2, m3 = self.motions()
        extra = self.eo.make_equiform_motion(self.doc, "1, -0.5+1.5j", "2, -1",
                                              name="M4")
        n_undo = len(self.doc.UndoNames)
        self.run_command("RationalMotion_PolePlan", m1, m2, m3)
        p = self.panel()
        plan, f = p.obj, p.form
        self.assertEqual(list(plan.Motions), [m1, m2, m3])
        self.assertEqual(plan.Status, "OK", plan.Status)
        self.assertEqual(f.motionList.count(), 4)
        self.assertEqual(p.checked_motions(), [m1, m2, m3])
        self.assertIn("3 of at most 8", f.countLabel.text())
        self.assertIn("V0123", f.elementsText.toPlainText())
        self.assertIn("max violation", f.violationLabel.text())
        # the 4th system from the list
        f.motionList.item(3).setCheckState(QtCore.Qt.Checked)
        process()
        self.assertEqual(list(plan.Motions), [m1, m2, m3, extra])
        self.assertEqual(plan.Systems, 5)
        self.assertEqual(len([x for x in plan.Labels if x.startswith("V")]), 5)
        f.motionList.item(3).setCheckState(QtCore.Qt.Unchecked)
        process()
        self.assertEqual(plan.Systems, 4)
        # T: slider and spin box drive the plan; the plan follows the core
        f.timeSlider.setValue(200)
        process()
        self.assertAlmostEqual(plan.Time, 0.2)
        self.assertAlmostEqual(f.timeSpin.value(), 0.2)
        core = plan.Proxy.plan(plan)
        self.assertAlmostEqual(abs(core.relative_poles[(1, 2)] - complex(
            plan.LabelPoints[plan.Labels.index("P12")].x,
            plan.LabelPoints[plan.Labels.index("P12")].y)), 0, delta=1e-12)
        f.timeSpin.setValue(0.35)
        process()
        self.assertAlmostEqual(plan.Time, 0.35)
        self.assertEqual(f.timeSlider.value(), 350)
        # toggles
        f.apolloniusCheck.setChecked(True)
        process()
        self.assertTrue(plan.ShowApollonius)
        self.assertIn("R12", plan.EdgeLabels)
        f.targetLinesCheck.setChecked(False)
        process()
        self.assertNotIn("L0123", plan.EdgeLabels)
        f.targetLinesCheck.setChecked(True)
        # seed 002 extras: q points and the spirals of the substitute motions (2.4)
        f.qPointsCheck.setChecked(True)
        process()
        self.assertTrue(plan.ShowQPoints)
        self.assertIn("q12", plan.Labels)
        f.spiralsCheck.setChecked(True)
        process()
        self.assertTrue(plan.ShowSpirals)
        self.assertEqual(plan.Status, "OK", plan.Status)
        self.assertTrue({"Sp1", "Sp2", "Sp3"} <= set(plan.EdgeLabels))
        process(0.05)
        self.assertEqual(len(plan.ViewObject.LineColorArray), len(plan.Shape.Edges))
        f.spiralsCheck.setChecked(False)
        f.qPointsCheck.setChecked(False)
        process()
        self.assertNotIn("Sp1", plan.EdgeLabels)
        # labels in the 3D view: one SoText2 per labelled point, coloured edges
        process(0.05)
        vp = plan.ViewObject.Proxy
        self.assertEqual(vp.__class__.__name__, "ViewProviderPolePlan")
        self.assertEqual(count_nodes(vp.labels, "SoText2"), len(plan.Labels))
        self.assertEqual(len(plan.ViewObject.LineColorArray), len(plan.Shape.Edges))
        plan.ViewObject.ShowLabels = False
        process(0.05)
        self.assertEqual(vp.switch.whichChild.getValue(), -1)
        plan.ViewObject.ShowLabels = True
        process(0.05)
        self.assertEqual(vp.switch.whichChild.getValue(), 0)
        # play / pause: the QTimer moves T
        f.speedSpin.setValue(0.5)
        t_before = plan.Time
        f.playButton.setChecked(True)
        self.assertEqual(f.playButton.text(), "Pause")
        process(0.4)
        f.playButton.setChecked(False)
        self.assertEqual(f.playButton.text(), "Play")
        self.assertNotAlmostEqual(plan.Time, t_before, places=3)
        self.assertEqual(plan.Status, "OK", plan.Status)
        t_paused = plan.Time
        process(0.15)
        self.assertEqual(plan.Time, t_paused, "the animation did not pause")
        self.assertAlmostEqual(f.timeSpin.value(), t_paused, places=4)
        # back to the picture's instant (T = 0) and accept
        f.timeSpin.setValue(0.0)
        process()
        self.assertEqual(plan.Time, 0.0)
        self.assertTrue(p.accept())
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self.assertIs(self.doc.getObject(plan.Name), plan)
        self.assertEqual(len(self.doc.UndoNames), n_undo + 1)
        self.assertEqual(self.doc.UndoNames[0], "Create pole plan")
        self.assertTrue(plan.Shape.isValid())
        # the picture: top view, fit all
        for o in (m1, m2, m3, extra):
            o.ViewObject.Visibility = False
        self.save_top_view("poleplan.png")      # docs/img/poleplan.png only with RM_UPDATE_DOCS=1
        # Cancel of a new plan removes it
        self.run_command("RationalMotion_PolePlan", m1, m2)
        p2 = self.panel()
        name = p2.obj.Name
        p2.reject()
        self.assertIsNone(self.doc.getObject(name))
        # double-click edits; Cancel restores the time
        p3 = self.edit_panel(plan)
        p3.form.timeSpin.setValue(0.9)
        process()
        self.assertAlmostEqual(plan.Time, 0.9)
        p3.reject()
        self.assertEqual(plan.Time, 0.0)
        self.assertNoUnexpected()

    def test_30_more_than_eight_systems_in_the_gui(self):
        import numpy as np
        rng = np.random.default_rng(3)
        objs = []
        for k in range(9):
            c = complex(*rng.uniform(-2, 2, 2)) + 0.3 * (k + 1) * 1j
            b0, b1 = complex(*rng.uniform(-3, 3, 2)), complex(*rng.uniform(-1, 1, 2))
            objs.append(self.eo.make_equiform_motion(self.doc, [1, c], [b0, b1], name=f"G{k}"))
        self.run_command("RationalMotion_PolePlan", *objs)
        self.assertTrue(any("at most 8" in t for _, t in self.messages.MESSAGES))
        p = self.panel()
        plan, f = p.obj, p.form
        self.assertEqual(len(plan.Motions), 9)
        self.assertTrue(plan.Status.startswith("Invalid"), plan.Status)
        self.assertIn("at most 8", plan.Status)
        self.assertIn("at most 8", f.statusLabel.text())
        self.assertIn("color", f.statusLabel.styleSheet())
        self.assertIn("remove 1", f.countLabel.text())
        self.assertTrue(plan.Shape.isNull())
        self.messages.MESSAGES.clear()
        self.assertFalse(p.accept())                     # refused, with the reason
        self.assertTrue(any("at most 8" in t for _, t in self.messages.MESSAGES))
        f.motionList.item(8).setCheckState(QtCore.Qt.Unchecked)
        process()
        self.assertEqual(plan.Status, "OK", plan.Status)
        self.assertEqual(plan.Systems, 9)
        self.assertIn("8 of at most 8", f.countLabel.text())
        self.assertTrue(p.accept())
        self.assertNoUnexpected()

    def test_31_no_motion_in_document(self):
        self.run_command("RationalMotion_PolePlan")
        self.assertIsNone(self.task_panels.ACTIVE["panel"])
        self.assertTrue(any("no equiform motion" in t for _, t in self.messages.MESSAGES))

    def test_40_save_reopen_in_gui(self):
        ms = self.motions()
        plan = self.eo.make_pole_plan(self.doc, ms, t=0.2)
        self.assertEqual(plan.ViewObject.LineWidth, 2.0)        # the plan's default
        plan.ViewObject.LineWidth = 3.0
        plan.ViewObject.LabelSize = 12.0
        path = os.path.join(self.tmp, "gui_poleplan.FCStd")
        self.doc.saveAs(path)
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(path)
        process(0.05)
        plan = self.doc.getObject("PolePlan")
        self.assertEqual(plan.ViewObject.Proxy.__class__.__name__, "ViewProviderPolePlan")
        self.assertEqual(self.doc.getObject("M1").ViewObject.Proxy.__class__.__name__,
                         "ViewProviderEquiformMotion")
        self.assertEqual((plan.ViewObject.LineWidth, plan.ViewObject.LabelSize), (3.0, 12.0))
        vp = plan.ViewObject.Proxy
        self.assertEqual(count_nodes(vp.labels, "SoText2"), len(plan.Labels))
        self.doc.getObject("M1").B = "0, 2"
        self.doc.recompute()
        self.assertEqual(plan.Status, "OK")
        process(0.05)
        self.assertEqual(count_nodes(vp.labels, "SoText2"), len(plan.Labels))


if __name__ == "__main__":
    unittest.main()
