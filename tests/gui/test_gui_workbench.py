"""The Rational Motion workbench in the real GUI (under Xvfb).

    QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox xvfb-run -a -s "-screen 0 1280x1024x24" \
        freecad -P tests/gui -t test_gui_workbench -M .

Every command runs with a real selection (Gui.Selection) and its task panel is
accepted (or rejected) through the panel object FreeCAD shows.  Modal message
boxes are switched off (``messages.DIALOGS = False``); the messages still reach
the Report view and ``messages.MESSAGES``.  A screenshot of a Bewegfläche is
saved to out/gui/ as evidence.
"""
import os
import tempfile
import unittest

import FreeCAD
import FreeCADGui
import Part
import Sketcher
from PySide import QtGui

from guitest import GuiHarness, ROOT, HERE, process, report_text  # noqa: F401

OUT = os.path.join(ROOT, "out", "gui")

V = FreeCAD.Vector
COMMANDS = ["RationalMotion_NewMotion", "RationalMotion_Sweep", "RationalMotion_Trajectory",
            "RationalMotion_Classify", "RationalMotion_Animate", "RationalMotion_Axodes"]


def same_placement(a, b, tol):
    ma, mb = a.toMatrix(), b.toMatrix()
    return all(abs(x - y) <= tol for x, y in zip(ma.A, mb.A))


def make_sketch(doc, name="Profile"):
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.addGeometry(Part.LineSegment(V(2, 0, 0), V(4, 0, 0)))
    sk.addGeometry(Part.ArcOfCircle(Part.Circle(V(5, 0, 0), V(0, 0, 1), 1), 0, 3.14159265358979))
    sk.addConstraint(Sketcher.Constraint("Coincident", 0, 2, 1, 2))
    doc.recompute()
    return sk


class WorkbenchGui(GuiHarness, unittest.TestCase):
    DOC_NAME = "RMGui"
    RESET_PANEL = False         # run_command leaves task_panels.ACTIVE["panel"] as it is

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        os.makedirs(OUT, exist_ok=True)

    def close_task_dialog(self):
        if self.task_panels.ACTIVE["panel"] is not None:
            self.task_panels.ACTIVE["panel"].reject()
        super().close_task_dialog()

    # -- helpers (panel, run_command, assertNoUnexpected: guitest.GuiHarness) -------------------
    def new_motion(self, family="darboux"):
        from RationalMotion.app import make
        return make.make_motion(self.doc, family)

    # -- the workbench -------------------------------------------------------------------------
    def test_00_workbench_and_icons(self):
        wb = FreeCADGui.activeWorkbench()
        self.assertEqual(wb.__class__.__name__, "RationalMotionWorkbench")
        self.assertTrue(os.path.isfile(wb.Icon), wb.Icon)
        registered = FreeCADGui.listCommands()
        for name in COMMANDS:
            self.assertIn(name, registered)
            pix = FreeCADGui.Command.get(name).getInfo()["pixmap"]
            self.assertTrue(os.path.isfile(pix), f"{name}: no icon file {pix}")
            self.assertFalse(QtGui.QIcon(pix).pixmap(32, 32).isNull(), f"{name}: bad SVG")
        bar = FreeCADGui.getMainWindow().findChild(QtGui.QToolBar, "Rational Motion")
        self.assertIsNotNone(bar, "no 'Rational Motion' toolbar")
        texts = [a.text() for a in bar.actions()]
        for name in COMMANDS:
            self.assertIn(FreeCADGui.Command.get(name).getInfo()["menuText"], texts)
        for a in (a for a in bar.actions() if not a.isSeparator()):
            self.assertFalse(a.icon().isNull(), f"toolbar action {a.text()} has no icon")
        menus = [m.title() for m in FreeCADGui.getMainWindow().menuBar().findChildren(QtGui.QMenu)]
        self.assertIn("Rational Motion", menus)

    def test_01_preferences_page(self):
        form = self.resources.load_ui("preferences.ui")
        entries = {w.property("prefEntry") for w in form.findChildren(QtGui.QWidget)
                   if w.property("prefEntry")}
        entries = {bytes(e.data()).decode() if hasattr(e, "data") else str(e) for e in entries}
        self.assertTrue({"PreviewSamples", "DefaultTStart", "DefaultTEnd", "PreviewScale",
                         "ShapeMode", "ProgressThreshold"} <= entries, entries)
        # the page is registered: open Edit > Preferences on it and look for its widgets
        from PySide import QtCore
        found = {}

        def inspect_and_close():
            dlg = QtGui.QApplication.activeModalWidget()
            if dlg is None:
                QtCore.QTimer.singleShot(100, inspect_and_close)
                return
            found["spin"] = dlg.findChild(QtGui.QSpinBox, "previewSamples") is not None
            dlg.reject()
        QtCore.QTimer.singleShot(300, inspect_and_close)
        FreeCADGui.showPreferences("Rational Motion")
        self.assertTrue(found.get("spin"), "the Rational Motion preference page did not load")
        from RationalMotion.app.preferences import preferences, PARAM_PATH
        p = FreeCAD.ParamGet(PARAM_PATH)
        p.SetFloat("DefaultTStart", -2.0)
        try:
            self.assertEqual(preferences()["t_range"][0], -2.0)
        finally:
            p.RemFloat("DefaultTStart")

    # -- New rational motion --------------------------------------------------------------------
    def test_10_new_motion_panel(self):
        self.run_command("RationalMotion_NewMotion")
        p = self.panel()
        obj = p.obj
        f = p.form
        f.orderSpin.setValue(4)
        f.classSpin.setValue(2)
        process()
        families = [f.familyCombo.itemText(i) for i in range(f.familyCombo.count())]
        self.assertIn("twin_crank", families)
        self.assertEqual((obj.Order, obj.Class), (4, 2))
        self.assertIn("order 4, class 2", f.classificationLabel.text())
        f.familyCombo.setCurrentIndex(families.index("twin_crank"))
        f.familyCombo.activated.emit(families.index("twin_crank"))
        self.assertEqual(obj.Family, "twin_crank")
        # the live preview: coin lines under the view provider
        process(0.05)
        vp = obj.ViewObject.Proxy
        self.assertGreater(vp.traj_sep.getNumChildren(), 0, "no trajectory preview")
        self.assertGreater(vp.axes_sep.getNumChildren(), 0, "no moving-frame preview")
        f.timeSlider.setValue(800)
        self.assertAlmostEqual(obj.Time, obj.TStart + 0.8 * (obj.TEnd - obj.TStart))
        # a bad coefficient: shown live, the object says why, OK is refused
        f.d1Edit.setText("1, oops")
        f.d1Edit.textEdited.emit("1, oops")
        self.assertIn("Invalid", f.classificationLabel.text())     # at once
        process(0.4)                                                # typing paused
        self.assertIn("D1", obj.Status)
        self.assertFalse(p.accept())
        self.assertTrue(any("D1" in t for _, t in self.messages.MESSAGES))
        f.d1Edit.setText("0, 1")
        f.d1Edit.textEdited.emit("0, 1")
        process(0.4)
        self.assertEqual(obj.Status, "OK")
        self.assertTrue(p.accept())
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self.assertIs(self.doc.getObject(obj.Name), obj)
        self.assertEqual(self.doc.UndoNames, ["Create rational motion"])
        self.assertEqual(obj.ViewObject.Proxy.__class__.__name__, "ViewProviderMotion")
        # Cancel removes a new motion again
        self.assertCancelRemovesNew("RationalMotion_NewMotion")
        # double-click opens the same panel for editing; Cancel restores
        p3 = self.edit_panel(obj)
        p3.form.v1Edit.setText("7, 7")
        p3.form.v1Edit.textEdited.emit("7, 7")
        process(0.4)
        self.assertEqual(obj.V1, "7, 7")
        p3.reject()
        self.assertNotEqual(obj.V1, "7, 7")
        self.assertNoUnexpected()

    def test_15_second_command_cancels_open_panel(self):
        m = self.new_motion("darboux")
        sk = make_sketch(self.doc)
        self.run_command("RationalMotion_NewMotion")
        pending = self.panel().obj.Name
        self.run_command("RationalMotion_Sweep", sk, m)     # while the motion panel is open
        self.assertIsNone(self.doc.getObject(pending), "the first panel was not cancelled")
        p = self.panel()
        self.assertEqual(p.__class__.__name__, "SweepPanel")
        p.accept()
        self.assertEqual(self.doc.UndoNames[0], "Create Bewegfläche")
        self.assertNotIn("Create rational motion", self.doc.UndoNames[:1])
        self.assertNoUnexpected()

    # -- Bewegfläche ------------------------------------------------------------------------------
    def test_20_sweep_command_and_screenshot(self):
        m = self.new_motion("darboux")
        sk = make_sketch(self.doc)
        n_undo = len(self.doc.UndoNames)
        self.run_command("RationalMotion_Sweep", sk, m)
        p = self.panel()
        self.assertIn("Profile", p.form.profileLabel.text())
        p.form.tStartSpin.setValue(0.0)
        p.form.tEndSpin.setValue(1.0)
        self.assertTrue(p.accept())
        surfaces = [o for o in self.doc.Objects if o.TypeId == "Part::FeaturePython"
                    and getattr(o.Proxy, "Type", "") == "MotionSurface"]
        self.assertEqual(len(surfaces), 1)
        s = surfaces[0]
        self.assertEqual(s.Status, "OK", s.Status)
        self.assertTrue(s.Shape.isValid())
        self.assertEqual((s.TStart, s.TEnd), (0.0, 1.0))
        self.assertEqual(s.ViewObject.Proxy.__class__.__name__, "ViewProviderMotionSurface")
        self.assertEqual(len(self.doc.UndoNames), n_undo + 1)
        self.assertEqual(self.doc.UndoNames[0], "Create Bewegfläche")
        name = s.Name
        self.doc.undo()                                  # one step removes the surface ...
        self.assertIsNone(self.doc.getObject(name))
        self.doc.redo()                                  # ... and brings it back, view included
        s = self.doc.getObject(name)
        self.assertEqual(s.ViewObject.Proxy.__class__.__name__, "ViewProviderMotionSurface")
        self.doc.recompute()
        self.assertEqual(s.Status, "OK")
        # evidence: the surface in the 3D view
        view = FreeCADGui.ActiveDocument.ActiveView
        view.viewIsometric()
        view.fitAll()
        process(0.1)
        path = os.path.join(OUT, "bewegflaeche.png")
        view.saveImage(path, 800, 600, "White")
        self.assertGreater(os.path.getsize(path), 5000)
        # selected edges: one surface of that edge only
        self.run_command("RationalMotion_Sweep", (sk, "Edge2"))
        p = self.panel()
        self.assertIn("Edge2", p.form.profileLabel.text())
        p.accept()
        last = self.doc.Objects[-1]
        self.assertEqual(len(last.Shape.Faces), 1)
        self.assertNoUnexpected()

    def test_21_sweep_bad_selections(self):
        sk = make_sketch(self.doc)
        self.run_command("RationalMotion_Sweep", sk)            # no motion in the document
        self.assertIsNone(self.task_panels.ACTIVE["panel"])
        self.assertTrue(any("no motion" in t for _, t in self.messages.MESSAGES))
        self.new_motion()
        self.messages.MESSAGES.clear()
        self.run_command("RationalMotion_Sweep")                 # nothing selected
        self.assertIsNone(self.task_panels.ACTIVE["panel"])
        self.assertTrue(any("select a profile" in t for _, t in self.messages.MESSAGES))
        pts = self.doc.addObject("Sketcher::SketchObject", "Points")
        pts.addGeometry(Part.Point(V(1, 1, 0)))
        self.doc.recompute()
        self.messages.MESSAGES.clear()
        self.run_command("RationalMotion_Sweep", pts)            # a sketch without edges
        self.assertIsNone(self.task_panels.ACTIVE["panel"])
        self.assertTrue(any("needs edges" in t or "no edges" in t
                            for _, t in self.messages.MESSAGES), self.messages.MESSAGES)
        # a range through infinity: created, marked invalid, the user is told
        from RationalMotion.app import make
        cd = make.make_motion(self.doc, "cubic_darboux")
        self.messages.MESSAGES.clear()
        self.run_command("RationalMotion_Sweep", sk, cd)
        p = self.panel()
        p.form.tStartSpin.setValue(0.0)
        p.form.tEndSpin.setValue(3.0)
        p.accept()
        s = p.created[0]
        self.assertIn("Invalid", s.Status)
        self.assertTrue(any("infinity" in t for _, t in self.messages.MESSAGES))
        self.assertNoUnexpected()

    # -- Trajectory -----------------------------------------------------------------------------
    def test_30_trajectory_command(self):
        m = self.new_motion("cubic_darboux")
        sk = make_sketch(self.doc)
        self.run_command("RationalMotion_Trajectory", (sk, "Vertex1"), m)
        p = self.panel()
        p.accept()
        self.assertEqual(len(p.created), 1)
        tr = p.created[0]
        self.assertEqual(tr.Status, "OK", tr.Status)
        self.assertTrue(tr.Shape.isValid())
        self.assertEqual(tr.Shape.Edges[0].Curve.Degree, 3)
        self.assertEqual(tr.ViewObject.Proxy.__class__.__name__, "ViewProviderTrajectory")
        self.assertEqual(self.doc.UndoNames[0], "Create trajectory")
        self.messages.MESSAGES.clear()
        self.run_command("RationalMotion_Trajectory", (sk, "Edge1"))   # an edge, not a vertex
        self.assertIsNone(self.task_panels.ACTIVE["panel"])
        self.assertTrue(any("not a vertex" in t for _, t in self.messages.MESSAGES))
        self.assertNoUnexpected()

    # -- Classify -------------------------------------------------------------------------------
    def test_40_classify_command(self):
        m = self.new_motion("cubic_darboux")
        self.run_command("RationalMotion_Classify", m)
        p = self.panel()
        text = "\n".join(p.lines)
        self.assertIn("order m = 3, class k = 1", text)
        self.assertIn("points at infinity (m - 2k = 1): 1", text)
        self.assertIn("spherical: no", text)
        self.assertIn("order m = 3", p.form.reportText.toPlainText())
        p.accept()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        sph = self.new_motion("spherical")
        self.run_command("RationalMotion_Classify", sph)
        self.assertIn("spherical: yes", "\n".join(self.panel().lines))
        self.panel().accept()
        self.assertNoUnexpected()

    # -- Animate --------------------------------------------------------------------------------
    def test_50_animate_command(self):
        m = self.new_motion("darboux")
        box = self.doc.addObject("Part::Box", "Box")
        self.doc.recompute()
        p0 = box.Placement
        self.run_command("RationalMotion_Animate", box, m)
        p = self.panel()
        p.form.timeSlider.setValue(1000)
        want = m.Proxy.pose(m, m.TEnd).multiply(p0)
        self.assertTrue(same_placement(box.Placement, want, 1e-9))
        p.form.timeSlider.setValue(0)
        p.form.loopCheck.setChecked(True)
        p.form.speedSpin.setValue(2.0)
        t_before = p.t
        p.form.playButton.setChecked(True)
        process(0.3)
        p.form.playButton.setChecked(False)
        self.assertNotEqual(p.t, t_before, "play did not move the object")
        self.assertTrue(same_placement(box.Placement, m.Proxy.pose(m, p.t).multiply(p0), 1e-9))
        p.reject()                                  # Cancel puts the box back
        self.assertTrue(same_placement(box.Placement, p0, 1e-12))
        self.run_command("RationalMotion_Animate", box, m)
        p = self.panel()
        p.form.timeSlider.setValue(500)
        p.accept()                                  # OK keeps it, one undo step
        self.assertFalse(same_placement(box.Placement, p0, 1e-6))
        self.assertEqual(self.doc.UndoNames[0], "Animate")
        self.messages.MESSAGES.clear()
        self.run_command("RationalMotion_Animate", m)   # nothing to move
        self.assertIsNone(self.task_panels.ACTIVE["panel"])
        self.assertTrue(self.messages.MESSAGES)
        self.assertNoUnexpected()

    # -- Axodes ---------------------------------------------------------------------------------
    def test_60_axodes_command(self):
        sph = self.new_motion("spherical")
        self.run_command("RationalMotion_Axodes", sph)
        p = self.panel()
        p.accept()
        ax = p.created
        self.assertIsNotNone(ax)
        self.assertEqual(ax.Status, "OK", ax.Status)
        self.assertEqual(len(ax.Shape.Faces), 2)
        self.assertEqual(ax.ViewObject.Proxy.__class__.__name__, "ViewProviderAxodes")
        dar = self.new_motion("darboux")
        self.messages.MESSAGES.clear()
        self.run_command("RationalMotion_Axodes", dar)      # not spherical
        self.assertIsNone(self.task_panels.ACTIVE["panel"])
        self.assertTrue(any("not spherical" in t for _, t in self.messages.MESSAGES))
        self.assertNoUnexpected()

    # -- persistence of view providers ---------------------------------------------------------------
    def test_70_save_reopen_in_gui(self):
        from RationalMotion.app import make
        m = make.make_motion(self.doc, "twin_crank")
        sk = make_sketch(self.doc)
        s = make.make_sweep(self.doc, m, sk, t_range=(-0.5, 0.5))
        path = os.path.join(tempfile.mkdtemp(prefix="rm_gui_"), "gui.FCStd")
        self.doc.saveAs(path)
        name = self.doc.Name
        FreeCAD.closeDocument(name)
        self.doc = FreeCAD.openDocument(path)
        process()
        m2, s2 = self.doc.getObject("Motion"), self.doc.getObject("MotionSurface")
        self.assertEqual(m2.ViewObject.Proxy.__class__.__name__, "ViewProviderMotion")
        self.assertEqual(s2.ViewObject.Proxy.__class__.__name__, "ViewProviderMotionSurface")
        self.assertTrue(s2.Shape.isValid())
        m2.V1 = "1, 1, 1"
        self.doc.recompute()
        self.assertEqual(s2.Status, "OK")

    # -- the README picture ----------------------------------------------------------------------------
    def test_80_docs_picture(self):
        """out/gui/workbench.png: the window with the motion panel and a Bewegfläche.

        The 3D view is rendered offscreen (saveImage) and pasted into the window grab,
        because a grab of the GL widget is blank under Xvfb.  docs/img/workbench.png
        is a copy of this file.
        """
        from RationalMotion.app import make
        mw = FreeCADGui.getMainWindow()
        mw.showMaximized()
        m = make.make_motion(self.doc, "twin_crank")
        m.PreviewScale = 1.0
        sk = self.doc.addObject("Sketcher::SketchObject", "Profile")
        sk.addGeometry(Part.Circle(V(0, 0, 1.2), V(0, 0, 1), 0.35))
        self.doc.recompute()
        s = make.make_sweep(self.doc, m, sk, t_range=(-1, 1))
        self.assertEqual(s.Status, "OK", s.Status)
        m.ViewObject.Proxy.doubleClicked(m.ViewObject)       # the motion panel, for the picture
        process(0.2)
        view = FreeCADGui.ActiveDocument.ActiveView
        view.viewIsometric()
        view.fitAll()
        process(0.2)
        area = mw.findChild(QtGui.QMdiArea)
        sub = area.currentSubWindow() or area
        widget = sub.widget() if hasattr(sub, "widget") and sub.widget() else sub
        origin = widget.mapTo(mw, widget.rect().topLeft())
        w, h = widget.width(), widget.height()
        tmp = os.path.join(OUT, "view3d.png")
        view.saveImage(tmp, w, h, "White")
        dock = mw.findChild(QtGui.QDockWidget, "Report view")
        visible = dock is not None and dock.isVisible()
        if visible:
            dock.hide()
            process(0.1)
            origin = widget.mapTo(mw, widget.rect().topLeft())
            w, h = widget.width(), widget.height()
            view.saveImage(tmp, w, h, "White")
        shot = mw.grab()
        if visible:
            dock.show()
        painter = QtGui.QPainter(shot)
        painter.drawImage(origin, QtGui.QImage(tmp))
        painter.end()
        path = os.path.join(OUT, "workbench.png")
        self.assertTrue(shot.save(path))
        self.assertGreater(os.path.getsize(path), 20000)
        self.panel().reject()


if __name__ == "__main__":
    unittest.main()
