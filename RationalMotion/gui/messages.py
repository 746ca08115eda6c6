"""Telling the user: messages, and guarding callbacks so no traceback reaches FreeCAD.

Tests switch modal dialogs off with ``messages.DIALOGS = False`` (this module's
attribute is the one ``message`` reads); every message also lands in the Report
view and in ``MESSAGES``.

>>> DIALOGS in (True, False)
True
"""
import traceback

import FreeCAD
import FreeCADGui
from PySide import QtGui

from RationalMotion.app.recompute import STATUS_OK

# Tests switch modal dialogs off (messages still reach the Report view and MESSAGES).
DIALOGS = True
MESSAGES = []           # (level, text) of every message shown to the user


def message(text, level="error", title="Rational Motion"):
    """Tell the user: the Report view always, a dialog unless DIALOGS is off."""
    MESSAGES.append((level, text))
    line = f"Rational Motion: {text}\n"
    {"error": FreeCAD.Console.PrintError, "warning": FreeCAD.Console.PrintWarning}.get(
        level, FreeCAD.Console.PrintMessage)(line)
    if DIALOGS and FreeCAD.GuiUp:
        box = {"error": QtGui.QMessageBox.critical,
               "warning": QtGui.QMessageBox.warning}.get(level, QtGui.QMessageBox.information)
        box(FreeCADGui.getMainWindow(), title, text)


def report_unexpected(where):
    """A bug must not escape into FreeCAD: log the traceback and tell the user."""
    FreeCAD.Console.PrintLog(traceback.format_exc())
    import sys
    exc = sys.exc_info()[1]
    message(f"{where} failed: {exc}", "error")


def guarded(where):
    """Decorator: exceptions become a message, never a traceback in FreeCAD."""
    def wrap(fn):
        def inner(*args, **kwargs):
            panel = args[0] if args else None
            from .task_panels import TaskPanel
            if isinstance(panel, TaskPanel) and getattr(panel, "obj", None) is not None \
                    and not panel.obj_alive():
                return None     # a late signal or timer: the panel's object is gone
            try:
                return fn(*args, **kwargs)
            except Exception:
                report_unexpected(where)
                return None
        inner.__name__ = fn.__name__
        inner.__doc__ = fn.__doc__
        return inner
    return wrap


def status_ok(obj, advice):
    """True if obj.Status is OK; else the warning '<Label>: <Status>. <advice>' and False."""
    if obj.Status != STATUS_OK:
        message(f"{obj.Label}: {obj.Status}. {advice}", "warning")
        return False
    return True


def status_of(obj):
    return getattr(obj, "Status", STATUS_OK)
