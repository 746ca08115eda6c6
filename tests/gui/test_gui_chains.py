"""The chain envelope tools in the real GUI (under Xvfb), issue 5.

    QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox xvfb-run -a -s "-screen 0 1280x1024x24" \
        freecad -P tests/gui -t test_gui_chains -M .

The three commands run with a real selection (Gui.Selection); their task
panels are driven through their widgets and accepted.  Modal message boxes
are off (``messages.DIALOGS = False``); messages still reach the Report view and
``messages.MESSAGES``.  A top view of an envelope, its evolute and the animated
chain is saved to out/chains.png (and to docs/img/chains.png with
RM_UPDATE_DOCS=1, so that a test run never modifies tracked files).
"""
import math
import os
import unittest
from fractions import Fraction

import FreeCAD
import FreeCADGui
from PySide import QtGui

import numpy as np

from guitest import GuiHarness, ROOT, HERE, process, report_text  # noqa: F401

COMMANDS = ["RationalMotion_ChainEnvelope", "RationalMotion_Evolutoid",
            "RationalMotion_AnimateChain"]
# the chain of the picture (and of docs/chains.md): the Cardan motion, whose envelope is the
# astroid; its evolute is the astroid twice as large, turned by 45 degrees
PICTURE_LINKS = ["1, -1, 0"]


def coords(node):
    return np.array([tuple(node.point[i]) for i in range(node.point.getNum())])


class ChainGui(GuiHarness, unittest.TestCase):
    DOC_NAME = "ChainGui"
    TMP_PREFIX = "rm_gui_chains_"

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        from RationalMotion.gui import chain_tool
        from RationalMotion.app import chain_objects
        from RationalMotion import chains
        cls.tool, cls.co, cls.ch = chain_tool, chain_objects, chains

    def close_task_dialog(self):
        if FreeCADGui.Control.activeDialog():
            panel = self.task_panels.ACTIVE["panel"]
            if panel is not None:
                panel.reject()
            else:
                FreeCADGui.Control.closeDialog()

    # -- helpers (panel, run_command, assertNoUnexpected: guitest.GuiHarness) -------------------
    def set_cell(self, panel, row, col, text):
        item = panel.form.linkTable.item(row, col)
        item.setText(text)                       # emits itemChanged
        process()

    # -- registration -----------------------------------------------------------------------------
    def test_00_commands_with_icons(self):
        self.assertCommandsWithIcons(COMMANDS)

    # -- the chain envelope panel -----------------------------------------------------------------
    def test_10_chain_envelope_panel(self):
        n_undo = len(self.doc.UndoNames)
        self.run_command("RationalMotion_ChainEnvelope")
        p = self.panel()
        obj, f = p.obj, p.form
        self.assertTrue(self.co.is_chain_envelope(obj))        # created at once (live)
        self.assertEqual(f.linkTable.rowCount(), 1)
        self.assertEqual(obj.Degree, 6)
        self.assertIn("degree 6", f.degreeLabel.text())
        self.set_cell(p, 0, 1, "4/3")                          # a cardioid
        self.assertEqual(list(obj.Links), ["1, 4/3, 0"])
        self.assertEqual(obj.Degree, 4)
        self.assertIn("degree 4", f.degreeLabel.text())
        f.addButton.click()
        process()
        self.assertEqual(f.linkTable.rowCount(), 2)
        self.assertEqual(list(obj.Links), ["1, 4/3, 0", "1/4, 3, 0"])
        self.assertEqual(obj.Status, "OK", obj.Status)
        self.assertIn("point evolutoids", f.similarText.toPlainText())
        # bad input: shown live in red, the object says why, OK is refused
        for text, word in (("inf", "rigid link"), ("0.1234567891", "not rational"),
                           ("nan", "NaN"), ("x", "could not read")):
            self.set_cell(p, 1, 1, text)
            self.assertIn(word, f.statusLabel.text())
            self.assertIn("color", f.statusLabel.styleSheet())
            self.assertIn(word, obj.Status)
            self.assertTrue(obj.Shape.isValid())                 # the last good edge stays
            self.assertEqual(f.degreeLabel.text(), "-")
        self.messages.MESSAGES.clear()
        self.assertFalse(p.accept())
        self.assertTrue(any("could not read" in t for _, t in self.messages.MESSAGES))
        self.set_cell(p, 1, 1, "3")
        self.assertEqual(obj.Status, "OK", obj.Status)
        f.linkTable.selectRow(1)
        f.removeButton.click()
        f.removeButton.click()
        process()
        self.assertEqual(f.linkTable.rowCount(), 0)
        self.assertIn("empty", f.statusLabel.text())
        f.addButton.click()
        process()
        self.set_cell(p, 0, 1, "-1")
        self.set_cell(p, 0, 0, "1")
        self.assertEqual(list(obj.Links), ["1, -1, 0"])
        # offset and arc
        f.offsetSpin.setValue(0.5)
        process()
        self.assertEqual(obj.Offset, 0.5)
        f.wholeCheck.setChecked(False)
        f.phiStartSpin.setValue(-30.0)
        f.phiEndSpin.setValue(120.0)
        process()
        self.assertTrue(f.phiStartSpin.isEnabled())
        self.assertEqual((obj.WholeCurve, obj.PhiStart, obj.PhiEnd), (False, -30.0, 120.0))
        self.assertEqual(obj.Status, "OK", obj.Status)
        self.assertFalse(obj.Shape.Edges[0].isClosed())
        f.phiEndSpin.setValue(400.0)
        process()
        self.assertIn("period", f.statusLabel.text())
        f.wholeCheck.setChecked(True)
        process()
        self.assertFalse(f.phiStartSpin.isEnabled())
        self.assertEqual(obj.Status, "OK", obj.Status)
        self.assertTrue(p.accept())
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self.assertIs(self.doc.getObject(obj.Name), obj)
        self.assertEqual(len(self.doc.UndoNames), n_undo + 1)     # one undo step
        self.assertEqual(self.doc.UndoNames[0], "Create chain envelope")
        self.assertEqual(obj.ViewObject.Proxy.__class__.__name__, "ViewProviderChainEnvelope")
        # Cancel removes a new envelope
        self.assertCancelRemovesNew("RationalMotion_ChainEnvelope")
        # double-click edits; Cancel restores the links
        p3 = self.edit_panel(obj)
        self.set_cell(p3, 0, 1, "1/2")
        self.assertEqual(list(obj.Links), ["1, 1/2, 0"])
        p3.reject()
        self.assertEqual(list(obj.Links), ["1, -1, 0"])
        self.assertEqual(obj.Degree, 6)
        self.assertNoUnexpected()

    # -- the evolutoid panel ----------------------------------------------------------------------
    def test_20_evolutoid_panel(self):
        env = self.co.make_chain_envelope(self.doc, [(1, -1, 0)])
        n_undo = len(self.doc.UndoNames)
        self.run_command("RationalMotion_Evolutoid", env)
        p = self.panel()
        ev, f = p.obj, p.form
        self.assertTrue(self.co.is_evolutoid(ev))
        self.assertIs(ev.Source[0], env)
        self.assertIn("ChainEnvelope: exact", f.sourceLabel.text())
        self.assertEqual(ev.Status, "OK", ev.Status)
        self.assertTrue(ev.Exact)
        self.assertIn("exact", f.methodLabel.text())
        f.betaSpin.setValue(45.0)
        f.iterationsSpin.setValue(2)
        process()
        self.assertAlmostEqual(ev.Beta.Value, 45.0)
        self.assertEqual(ev.Iterations, 2)
        K = self.ch.iterated_evolutoid(self.ch.Chain([(1, -1, 0)]), [math.pi / 4] * 2)
        phi = np.linspace(0, 2 * math.pi, 13)
        u = K.curve_parameter(phi + math.pi / 2)
        c = ev.Shape.Edges[0].Curve
        got = np.array([tuple(c.value(float(x)))[:2] for x in u])
        self.assertLess(np.abs(got - K.envelope(phi + math.pi / 2)).max(), 1e-9)
        # an angle set from SimilarEvolutoids: the astroid's point pair +-(i/2) log 3
        line = [t for t in env.SimilarEvolutoids if t.startswith("point evolutoids")][0]
        f.anglesEdit.setText(line)
        process()
        self.assertEqual(ev.Status, "OK", ev.Status)
        self.assertFalse(f.betaSpin.isEnabled())
        self.assertEqual((len(ev.Shape.Vertexes), len(ev.Shape.Edges)), (1, 0))
        self.assertLess(ev.Shape.Vertexes[0].Point.Length, 1e-12)
        f.anglesEdit.setText("0.3i")                        # no conjugate: said in red
        process()
        self.assertIn("conjugat", f.statusLabel.text())
        f.anglesEdit.setText("")
        process()
        self.assertTrue(f.betaSpin.isEnabled())
        f.betaSpin.setValue(90.0)
        f.iterationsSpin.setValue(1)
        process()
        self.assertEqual(ev.Status, "OK", ev.Status)
        self.assertTrue(p.accept())
        self.assertEqual(len(self.doc.UndoNames), n_undo + 1)
        self.assertEqual(self.doc.UndoNames[0], "Create evolutoid")
        self.assertEqual(ev.ViewObject.Proxy.__class__.__name__, "ViewProviderEvolutoid")
        # an edge picked in the 3D view: approximated, and said so
        el = self.doc.addObject("Part::Ellipse", "Ellipse")
        el.MajorRadius, el.MinorRadius = 3, 2
        self.doc.recompute()
        self.run_command("RationalMotion_Evolutoid", (el, "Edge1"))
        p2 = self.panel()
        self.assertEqual(p2.obj.Source[1], ["Edge1"])
        self.assertIn("approximated", p2.form.sourceLabel.text())
        self.assertIn("approximated", p2.form.methodLabel.text())
        self.assertIn("tolerance", p2.form.methodLabel.text())
        self.assertFalse(p2.obj.Exact)
        self.assertTrue(p2.accept())
        # an invalid result: shown, OK refused, Cancel removes it
        line = self.doc.addObject("Part::Line", "Line")
        self.doc.recompute()
        self.run_command("RationalMotion_Evolutoid", line)
        p3 = self.panel()
        self.assertIn("straight", p3.form.statusLabel.text())
        self.assertFalse(p3.accept())
        name = p3.obj.Name
        p3.reject()
        self.assertIsNone(self.doc.getObject(name))
        # no selection: a message, no panel
        self.messages.MESSAGES.clear()
        self.run_command("RationalMotion_Evolutoid")
        self.assertIsNone(self.task_panels.ACTIVE["panel"])
        self.assertTrue(any("select a chain envelope" in t for _, t in self.messages.MESSAGES))
        # double-click edits; Cancel restores beta
        p4 = self.edit_panel(ev)
        p4.form.betaSpin.setValue(30.0)
        process()
        self.assertAlmostEqual(ev.Beta.Value, 30.0)
        p4.reject()
        self.assertAlmostEqual(ev.Beta.Value, 90.0)
        self.assertNoUnexpected()

    # -- the animation ----------------------------------------------------------------------------
    def test_30_animation_leaves_nothing_behind(self):
        links = [(1, -1, 0), (0.25, 3, 0.5)]
        env = self.co.make_chain_envelope(self.doc, links, offset=0.3)
        env.Placement = FreeCAD.Placement(FreeCAD.Vector(2, 1, 0),
                                          FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), 30))
        self.doc.recompute()
        names = sorted(o.Name for o in self.doc.Objects)
        n_undo = len(self.doc.UndoNames)
        from pivy import coin  # noqa: F401  (FreeCAD 1.0: getSceneGraph needs pivy loaded)
        sg = FreeCADGui.ActiveDocument.ActiveView.getSceneGraph()
        n_children = sg.getNumChildren()
        self.run_command("RationalMotion_AnimateChain", env)
        p = self.panel()
        f, d = p.form, p.drawing
        self.assertEqual(sg.getNumChildren(), n_children + 1)
        self.assertGreaterEqual(sg.findChild(d.root), 0)
        self.assertEqual(f.chainCombo.currentText(), env.Label)
        chain = self.ch.Chain(links, 0.3)
        for value in (0, 250, 600):
            f.phiSlider.setValue(value)
            process()
            phi = 2 * math.pi * value / 1000
            self.assertAlmostEqual(p.phi, phi)
            # (coin keeps single-precision coordinates: 1e-6)
            joints = coords(d.links)
            self.assertEqual(len(joints), len(links) + 1)     # pivot, joint, end point
            self.assertLess(np.abs(joints[0]).max(), 1e-15)
            E = joints[-1][:2]
            self.assertLess(np.abs(E - chain.end_point(phi)).max(), 1e-6)
            contact = coords(d.contact)[0][:2]
            self.assertLess(np.abs(contact - chain.envelope(phi)).max(), 1e-6)
            # T passes through the contact point and E + offset * n, with direction e^{i phi}
            a, b = coords(d.line)[:, :2]
            t = (b - a) / np.linalg.norm(b - a)
            self.assertLess(np.abs(t - [math.cos(phi), math.sin(phi)]).max(), 1e-6)
            foot = coords(d.offset)[1][:2]
            self.assertLess(np.abs(foot - E - 0.3 * np.array([-math.sin(phi), math.cos(phi)]))
                            .max(), 1e-6)
            for q in (contact, foot):
                self.assertLess(abs(np.cross(t, q - a)), 1e-5)
            self.assertGreater(len(coords(d.trace)), value * 0.7 if value else -1)
        # the drawing sits in the envelope's plane
        q = env.Placement.Rotation.Q
        self.assertLess(max(abs(x - y) for x, y in zip(d.transform.rotation.getValue()
                                                       .getValue(), q)), 1e-6)
        # play / pause
        f.speedSpin.setValue(180.0)
        phi_before = p.phi
        f.playButton.setChecked(True)
        self.assertEqual(f.playButton.text(), "Pause")
        process(0.4)
        f.playButton.setChecked(False)
        self.assertEqual(f.playButton.text(), "Play")
        self.assertNotAlmostEqual(p.phi, phi_before, places=3)
        paused = p.phi
        process(0.15)
        self.assertEqual(p.phi, paused, "the animation did not pause")
        f.traceCheck.setChecked(False)
        process()
        self.assertEqual(len(coords(d.trace)), 0)
        # an invalid envelope: said so, nothing drawn, nothing raised
        env.Links = ["1, inf, 0"]
        self.doc.recompute()
        p.on_envelope()
        self.assertIn("rigid link", f.phiLabel.text())
        env.Links = ["1, -1, 0", "0.25, 3, 0.5 rad"]
        self.doc.recompute()
        p.on_envelope()
        self.assertIn("phi = ", f.phiLabel.text())
        # closing removes every coin node; the document is unchanged
        p.reject()
        process()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self.assertEqual(sg.getNumChildren(), n_children)
        self.assertLess(sg.findChild(d.root), 0)
        self.assertEqual(sorted(o.Name for o in self.doc.Objects), names)
        self.assertEqual(len(self.doc.UndoNames), n_undo)
        # no envelope in a document: a message
        other = FreeCAD.newDocument("ChainGuiEmpty")
        try:
            self.messages.MESSAGES.clear()
            self.run_command("RationalMotion_AnimateChain")
            self.assertIsNone(self.task_panels.ACTIVE["panel"])
            self.assertTrue(any("no chain envelope" in t for _, t in self.messages.MESSAGES))
        finally:
            FreeCAD.closeDocument(other.Name)
            FreeCAD.setActiveDocument(self.doc.Name)
        self.assertNoUnexpected()

    def test_35_objects_or_documents_vanish_under_the_panels(self):
        # the envelope deleted while the animation plays: it stops, the evolutoid says why
        env = self.co.make_chain_envelope(self.doc, [(1, -1, 0)])
        ev = self.co.make_evolutoid(self.doc, env, math.pi / 2)
        self.run_command("RationalMotion_AnimateChain", env)
        p = self.panel()
        p.form.playButton.setChecked(True)
        process(0.15)
        self.doc.removeObject(env.Name)
        self.doc.recompute()
        process(0.2)
        self.assertFalse(p.form.playButton.isChecked())
        self.assertIn("no Source", ev.Status)
        p.reject()
        process()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        # documents closed under a playing animation and under an open envelope panel
        for command in ("RationalMotion_AnimateChain", "RationalMotion_ChainEnvelope"):
            other = FreeCAD.newDocument("ChainGuiGone")
            self.co.make_chain_envelope(other, [(1, Fraction(4, 3), 0)])
            env2 = other.getObject("ChainEnvelope")
            self.run_command(command, env2)
            p2 = self.panel()
            if command == "RationalMotion_AnimateChain":
                p2.form.playButton.setChecked(True)
                process(0.15)
            FreeCAD.closeDocument(other.Name)
            process(0.2)
            if FreeCADGui.Control.activeDialog():
                self.assertTrue(p2.reject())
            process()
            self.assertFalse(FreeCADGui.Control.activeDialog())
            if command == "RationalMotion_AnimateChain":
                self.assertFalse(p2.timer.isActive())
            FreeCAD.setActiveDocument(self.doc.Name)
        self.assertNoUnexpected()

    # -- the picture ------------------------------------------------------------------------------
    def test_40_picture(self):
        env = self.co.make_chain_envelope(self.doc, PICTURE_LINKS)
        ev = self.co.make_evolutoid(self.doc, env, math.pi / 2)
        self.assertEqual((env.Status, ev.Status), ("OK", "OK"))
        self.run_command("RationalMotion_AnimateChain", env)
        p = self.panel()
        p.form.phiSlider.setValue(int(1000 * 0.32))      # links, T and a third rolled out
        process()
        self.save_top_view("chains.png")
        p.reject()
        self.assertNoUnexpected()

    def test_50_save_reopen_in_gui(self):
        env = self.co.make_chain_envelope(self.doc, [(1, -1, 0)])
        ev = self.co.make_evolutoid(self.doc, env, math.pi / 2)
        self.assertEqual(env.ViewObject.LineWidth, 2.5)          # the tool's default
        env.ViewObject.LineWidth = 4.0
        path = os.path.join(self.tmp, "gui_chains.FCStd")
        self.doc.saveAs(path)
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(path)
        process(0.05)
        env, ev = self.doc.getObject("ChainEnvelope"), self.doc.getObject("Evolutoid")
        self.assertEqual(env.ViewObject.Proxy.__class__.__name__, "ViewProviderChainEnvelope")
        self.assertEqual(ev.ViewObject.Proxy.__class__.__name__, "ViewProviderEvolutoid")
        self.assertEqual(env.ViewObject.LineWidth, 4.0)
        env.Links = ["1, 4/3, 0"]
        self.doc.recompute()
        self.assertEqual((env.Status, ev.Status), ("OK", "OK"))
        self.assertEqual(ev.Degree, 4)


if __name__ == "__main__":
    unittest.main()
