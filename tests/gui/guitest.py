"""The shared harness of the GUI suites (tests/gui/test_gui_*.py), run in the real GUI.

``GuiHarness`` is a mixin for ``unittest.TestCase`` (not a test case itself, so that
loading a suite module by name finds no extra tests): it activates the workbench,
switches modal message boxes off (``messages.DIALOGS = False``), opens a fresh document
per test and closes it with any task dialog left open, drives commands with a real
selection (Gui.Selection) and checks at the end that no traceback reached the Report
view.  The suites say what differs through class attributes and ``close_task_dialog``.
"""
import os
import re
import shutil
import sys
import tempfile
import time
import warnings

import FreeCAD
import FreeCADGui
from PySide import QtGui

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)


def process(seconds=0.0):
    end = time.monotonic() + seconds
    while True:
        QtGui.QApplication.processEvents()
        if time.monotonic() >= end:
            break
        time.sleep(0.01)


def report_text():
    w = FreeCADGui.getMainWindow().findChild(QtGui.QTextEdit, "Report view")
    return w.toPlainText() if w is not None else ""


def without_runner_reports(text):
    """The Report view text without the test runner's own reports of a failing test
    ("=====", "ERROR: test_x (...)" or "FAILED: test_x (...)", the traceback, up to the next
    time-stamped line): FreeCAD 1.0 shows them there as they happen; they fail their own
    test, not the product's output."""
    return re.sub(r"(?:={40,}\n)?(?:ERROR|FAIL|FAILED): test\w* \(.*?(?=\n\d\d:\d\d:\d\d  |\Z)",
                  "", text, flags=re.S)


class GuiHarness:
    DOC_NAME = "GuiTest"        # the document each test opens
    TMP_PREFIX = None           # a temporary directory cls.tmp for the class, if set
    RESET_PANEL = True          # run_command forgets the last panel before it runs

    @classmethod
    def setUpClass(cls):
        # deprecated Qt/FreeCAD/numpy calls of the workbench: shown (Python hides them)
        warnings.filterwarnings("default", category=DeprecationWarning, module="RationalMotion")
        warnings.filterwarnings("default", category=PendingDeprecationWarning,
                                module="RationalMotion")
        FreeCADGui.activateWorkbench("RationalMotionWorkbench")
        from RationalMotion.gui import messages, resources, task_panels
        cls.messages, cls.resources, cls.task_panels = messages, resources, task_panels
        messages.DIALOGS = False
        cls.report_start = len(report_text())
        if cls.TMP_PREFIX:
            cls.tmp = tempfile.mkdtemp(prefix=cls.TMP_PREFIX)

    @classmethod
    def tearDownClass(cls):
        if cls.TMP_PREFIX:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def setUp(self):
        self.doc = FreeCAD.newDocument(self.DOC_NAME)
        FreeCADGui.Selection.clearSelection()
        self.messages.MESSAGES.clear()

    def close_task_dialog(self):
        if FreeCADGui.Control.activeDialog():
            FreeCADGui.Control.closeDialog()

    def tearDown(self):
        self.close_task_dialog()
        FreeCAD.closeDocument(self.doc.Name)
        process()

    # -- helpers ----------------------------------------------------------------------------
    def panel(self):
        p = self.task_panels.ACTIVE["panel"]
        self.assertIsNotNone(p, "the command showed no task panel")
        self.assertTrue(FreeCADGui.Control.activeDialog())
        return p

    def run_command(self, name, *selection):
        """Run command ``name`` on ``selection`` (objects, or (object, sub-element) pairs)."""
        FreeCADGui.Selection.clearSelection()
        for item in selection:
            if isinstance(item, tuple):
                FreeCADGui.Selection.addSelection(item[0], item[1])
            else:
                FreeCADGui.Selection.addSelection(item)
        if self.RESET_PANEL:
            self.task_panels.ACTIVE["panel"] = None
        FreeCADGui.runCommand(name)
        process()

    def assertCancelRemovesNew(self, command):
        """Cancel in the panel of ``command`` removes the object it has just created."""
        self.run_command(command)
        p2 = self.panel()
        name = p2.obj.Name
        p2.reject()
        self.assertIsNone(self.doc.getObject(name))

    def edit_panel(self, obj):
        """Double-click ``obj`` in the tree: its panel, opened for editing ``obj``."""
        obj.ViewObject.Proxy.doubleClicked(obj.ViewObject)
        process()
        p = self.panel()
        self.assertIs(p.obj, obj)
        return p

    def assertCommandsWithIcons(self, commands):
        """The commands are registered with an icon, listed by the workbench and shown
        with their icons in the 'Rational Motion' toolbar."""
        registered = FreeCADGui.listCommands()
        for name in commands:
            self.assertIn(name, registered)
            info = FreeCADGui.Command.get(name).getInfo()
            self.assertTrue(os.path.isfile(info["pixmap"]), info["pixmap"])
            self.assertFalse(QtGui.QIcon(info["pixmap"]).pixmap(32, 32).isNull())
        self.assertTrue(set(commands) <= set(FreeCADGui.activeWorkbench().commands))
        bar = FreeCADGui.getMainWindow().findChild(QtGui.QToolBar, "Rational Motion")
        self.assertIsNotNone(bar, "no 'Rational Motion' toolbar")
        actions = {a.text(): a for a in bar.actions()}
        for name in commands:
            text = FreeCADGui.Command.get(name).getInfo()["menuText"]
            self.assertIn(text, actions)
            self.assertFalse(actions[text].icon().isNull(), f"{name}: no icon in the toolbar")

    def save_top_view(self, name):
        """The 3D view from the top, fitted, saved as out/<name>; docs/img/<name> only on
        request (RM_UPDATE_DOCS=1), so a test run never modifies tracked files."""
        FreeCADGui.Selection.clearSelection()
        view = FreeCADGui.ActiveDocument.ActiveView
        view.viewTop()
        view.fitAll()
        process(0.2)
        paths = [os.path.join(ROOT, "out", name)]
        if os.environ.get("RM_UPDATE_DOCS") == "1":
            paths.append(os.path.join(ROOT, "docs", "img", name))
        for path in paths:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            view.saveImage(path, 1200, 900, "White")
            self.assertGreater(os.path.getsize(path), 10000)

    def assertNoUnexpected(self):
        bad = [t for lvl, t in self.messages.MESSAGES if " failed: " in t]
        self.assertEqual(bad, [], "an unexpected exception reached the user")

    # -- finally ---------------------------------------------------------------------------------
    def test_99_report_view_has_no_traceback(self):
        text = without_runner_reports(report_text()[self.report_start:])
        self.assertNotIn("Traceback", text)
        self.assertNotIn("Exception", text)
        self.assertNotIn("eprecat", text)            # DeprecationWarning, "is deprecated"
        self.assertNotIn("Cannot find icon", text)
