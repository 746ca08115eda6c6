"""A user's saved file reopens in a new FreeCAD GUI session, with its view providers (issue 12).

    QTWEBENGINE_CHROMIUM_FLAGS=--no-sandbox xvfb-run -a -s "-screen 0 1280x1024x24" \\
        freecad -P tests/gui -t test_gui_user_reopen -M .

The document of tests/freecad/test_fc_user_reopen.py (an object of every App proxy class)
is built here in the GUI, so each object gets its view provider; a view property is changed;
the file is saved and opened by a NEW FreeCAD GUI (on the same X display) that has the
workbench installed the way a user has it - a link in the user's Mod folder, no -M, no -P,
no sys.path entry - and no RationalMotion module loaded before the file (tests/fc_user.py).
There every view provider proxy must be restored (its class), the changed view property
kept, and no traceback may reach the Report view.
"""
import os
import sys
import unittest

import FreeCAD

from guitest import GuiHarness, ROOT, process  # noqa: F401

TESTS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
for _p in (TESTS, os.path.join(TESTS, "freecad")):
    if _p not in sys.path:
        sys.path.insert(0, _p)

import test_fc_user_reopen as fc_reopen            # noqa: E402  (build_all, APP_PROXIES)
from fc_user import reopen_as_user, assert_user_reopen  # noqa: E402

# the view provider classes saved files name (never renamed or moved)
VIEW_PROXIES = {"ViewProviderMotion", "ViewProviderMotionSurface", "ViewProviderTrajectory",
                "ViewProviderAxodes", "ViewProviderChainEnvelope", "ViewProviderEvolutoid",
                "ViewProviderEquiformMotion", "ViewProviderPolePlan"}

CHECKS = """
import FreeCADGui
from PySide import QtGui
QtGui.QApplication.processEvents()
out["view"] = {}
for o in doc.Objects:
    p = getattr(o.ViewObject, "Proxy", None)
    out["view"][o.Name] = None if p is None else [type(p).__module__, type(p).__name__]
out["line_width"] = doc.getObject("ChainEnvelope").ViewObject.LineWidth
doc.recompute()
QtGui.QApplication.processEvents()
out["status"] = {o.Name: getattr(o, "Status", None) for o in doc.Objects}
w = FreeCADGui.getMainWindow().findChild(QtGui.QTextEdit, "Report view")
out["report"] = w.toPlainText() if w is not None else ""
"""


def view_proxy(obj):
    p = getattr(obj.ViewObject, "Proxy", None)
    return None if p is None else [type(p).__module__, type(p).__name__]


class UserReopenGui(GuiHarness, unittest.TestCase):
    DOC_NAME = "UserReopenGui"
    TMP_PREFIX = "rm_gui_user_reopen_"

    def test_10_view_providers_reopen_as_a_user_has_them(self):
        objs = fc_reopen.build_all(self.doc)
        process()
        want = {name: view_proxy(o) for name, o in objs.items()}
        self.assertEqual({w[1] for w in want.values() if w}, VIEW_PROXIES)
        objs["ChainEnvelope"].ViewObject.LineWidth = 4.0
        path = os.path.join(self.tmp, "gui_user_reopen.FCStd")
        self.doc.saveAs(path)
        out = reopen_as_user(path, CHECKS, gui=True)
        assert_user_reopen(self, out)
        self.assertEqual(out["view"], want)
        self.assertEqual(out["line_width"], 4.0)
        for name, status in out["status"].items():
            if status is not None and name in want:
                self.assertEqual(status, objs[name].Status, name)
        self.assertNotIn("Traceback", out["report"])
        self.assertNotIn("Exception", out["report"])


if __name__ == "__main__":
    unittest.main()
