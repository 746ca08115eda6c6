"""The Helical Bewegfläche command in the real GUI (under Xvfb), issue 10.

    QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox xvfb-run -a -s "-screen 0 1280x1024x24" \
        freecad -P tests/gui -t test_gui_helical -M .

A triangle sketch in a plane through the z-axis is selected, the command runs,
the panel switches to the sketch's vertical axis, 3 turns and a solid, and is
accepted; a view of the result is saved to out/gui/helical.png.
"""
import os
import unittest

import FreeCAD
import FreeCADGui
import Part

from guitest import GuiHarness, ROOT, process  # noqa: F401

V = FreeCAD.Vector


class HelicalGui(GuiHarness, unittest.TestCase):
    DOC_NAME = "HelicalGui"

    def sketch(self):
        sk = self.doc.addObject("Sketcher::SketchObject", "Triangle")
        sk.Placement = FreeCAD.Placement(V(0, 0, 0), FreeCAD.Rotation(V(1, 0, 0), 90))
        pts = [V(4, -0.5, 0), V(5, 0, 0), V(4, 0.5, 0)]
        for a, b in zip(pts, pts[1:] + pts[:1]):
            sk.addGeometry(Part.LineSegment(a, b))
        self.doc.recompute()
        return sk

    def test_01_command_panel_accept(self):
        from RationalMotion.gui import helical_tool
        self.assertCommandsWithIcons(["RationalMotion_Helical"])
        sk = self.sketch()
        self.run_command("RationalMotion_Helical", sk)
        p = self.panel()
        self.assertIsInstance(p, helical_tool.HelicalPanel)
        f = p.form
        f.axisCombo.setCurrentIndex(f.axisCombo.findText("sketch vertical axis"))
        f.axisCombo.activated.emit(f.axisCombo.currentIndex())
        f.pitchSpin.setValue(2.0)
        f.turnsSpin.setValue(3.0)
        f.modeCombo.setCurrentIndex(f.modeCombo.findText("solid"))
        f.modeCombo.activated.emit(f.modeCombo.currentIndex())
        self.assertTrue(p.push())
        self.assertIn("3 turns", f.infoLabel.text())
        f.tolEdit.setText("abc")
        self.assertFalse(p.accept())                 # a bad tolerance keeps the panel open
        f.tolEdit.setText("1e-8")
        self.assertTrue(p.accept())
        h = p.obj
        self.assertEqual((h.Status, h.Mode, h.Turns), ("OK", "solid", 3.0))
        self.assertTrue(h.Shape.isValid())
        self.assertLessEqual(h.AxialError, 1e-8)
        sk.ViewObject.Visibility = False
        view = FreeCADGui.ActiveDocument.ActiveView
        view.viewIsometric()
        view.fitAll()
        process(0.3)
        path = os.path.join(ROOT, "out", "gui", "helical.png")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        view.saveImage(path, 1000, 800, "White")
        self.assertGreater(os.path.getsize(path), 10000)
        self.assertNoUnexpected()

    def test_02_cancel_and_empty_selection(self):
        self.run_command("RationalMotion_Helical")
        self.assertTrue(any("select a profile" in t for _, t in self.messages.MESSAGES))
        sk = self.sketch()
        self.run_command("RationalMotion_Helical", sk)
        p = self.panel()
        name = p.obj.Name
        p.reject()
        self.assertIsNone(self.doc.getObject(name))
        self.assertNoUnexpected()


if __name__ == "__main__":
    unittest.main()
