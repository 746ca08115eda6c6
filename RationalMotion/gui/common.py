"""Shared GUI helpers: icons, the one .ui loader, messages, selection, task panels.

Every tool module (command + task panel + view provider) builds on these, so a
tool reads top to bottom without repeating the FreeCAD plumbing.
"""
import os
import traceback

import FreeCAD
import FreeCADGui
from PySide import QtGui

from RationalMotion.app.common import is_motion, proxy_type, STATUS_OK

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ICON_DIR = os.path.join(ROOT, "icons")
UI_DIR = os.path.join(ROOT, "resources", "ui")

# Tests switch modal dialogs off (messages still reach the Report view and MESSAGES).
DIALOGS = True
MESSAGES = []           # (level, text) of every message shown to the user
ACTIVE = {"panel": None}   # the task panel on screen, for macros and tests


def icon_path(name):
    """Absolute path of ``icons/<name>`` (name with or without .svg)."""
    if not name.endswith(".svg"):
        name += ".svg"
    return os.path.join(ICON_DIR, name)


def load_ui(name):
    """The widget of ``resources/ui/<name>`` (the only place that loads .ui files)."""
    path = os.path.join(UI_DIR, name if name.endswith(".ui") else name + ".ui")
    return FreeCADGui.PySideUic.loadUi(path)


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


# ---------------------------------------------------------------------------
# selection
def motions_in(doc):
    return [o for o in (doc.Objects if doc else []) if is_motion(o)]


def split_selection():
    """(motions, others): selected Motion objects and the other SelectionEx entries."""
    motions, others = [], []
    for sel in FreeCADGui.Selection.getSelectionEx():
        if is_motion(sel.Object):
            motions.append(sel.Object)
        else:
            others.append(sel)
    return motions, others


def fill_motion_combo(combo, doc, preferred=None):
    """Fill a QComboBox with the document's motions (labels), preferred one first."""
    combo.clear()
    motions = motions_in(doc)
    if preferred in motions:
        motions.remove(preferred)
        motions.insert(0, preferred)
    for m in motions:
        combo.addItem(QtGui.QIcon(icon_path("RationalMotion_NewMotion")), m.Label, m.Name)
    return motions


def combo_motion(combo, doc):
    name = combo.itemData(combo.currentIndex()) if combo.count() else None
    return doc.getObject(name) if name else None


def fill_motion_and_range(form, doc, motion=None):
    """Fill form.motionCombo (``motion`` first) and the t-range spins from the first motion;
    returns that motion (or None)."""
    motions = fill_motion_combo(form.motionCombo, doc, motion)
    first = motion or (motions[0] if motions else None)
    if first is not None:
        form.tStartSpin.setValue(first.TStart)
        form.tEndSpin.setValue(first.TEnd)
    return first


def chosen_motion(combo, doc):
    """The motion of the combo, or None after telling the user to create one."""
    motion = combo_motion(combo, doc)
    if motion is None:
        message("no motion chosen; create one with 'New rational motion'")
    return motion


def checked_range(form, whole=False):
    """(t from, t to) of the form's spins, or None after a warning if not t from < t to
    (unless the whole motion is asked for)."""
    t_range = (form.tStartSpin.value(), form.tEndSpin.value())
    if not whole and not t_range[0] < t_range[1]:
        message(f"the range needs t from < t to (got {t_range}); fix it", "warning")
        return None
    return t_range


def require_motions(doc):
    """True if the document has a motion; else a warning saying how to create one."""
    if not motions_in(doc):
        message("there is no motion in this document; create one with 'New "
                "rational motion' first", "warning")
        return False
    return True


def status_ok(obj, advice):
    """True if obj.Status is OK; else the warning '<Label>: <Status>. <advice>' and False."""
    if obj.Status != STATUS_OK:
        message(f"{obj.Label}: {obj.Status}. {advice}", "warning")
        return False
    return True


def t_from_slider(value, t0, t1, steps=1000):
    return t0 + (t1 - t0) * value / float(steps)


def slider_from_t(t, t0, t1, steps=1000):
    if t1 <= t0:
        return 0
    return int(round(max(0.0, min(1.0, (t - t0) / (t1 - t0))) * steps))


class DocumentCommand:
    """Base of the commands that need an open document (they add GetResources, Activated)."""

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None


# ---------------------------------------------------------------------------
# task panels
class TaskPanel:
    """A task panel owning one undo transaction: OK commits it, Cancel aborts it."""
    ui_file = None
    transaction_name = "Rational Motion"

    def __init__(self, doc=None):
        self.doc = doc or FreeCAD.ActiveDocument
        self.form = load_ui(self.ui_file)
        self._open = False

    def begin(self, obj, what, make_new):
        """Open the transaction "Create <what>" (``make_new()`` then makes the object
        inside it) if obj is None, else "Edit <what>"; sets created and obj, returns obj."""
        self.created = obj is None
        self.transaction_name = ("Create " if self.created else "Edit ") + what
        self.open_transaction()
        self.obj = make_new() if obj is None else obj
        return self.obj

    def doc_alive(self):
        """False once the document was closed under the panel (its Python object then
        raises ReferenceError on any access)."""
        try:
            return self.doc is not None and FreeCAD.listDocuments().get(self.doc.Name) is self.doc
        except Exception:
            return False

    def obj_alive(self):
        """False once the panel's object is gone (deleted, undone, its document closed)."""
        obj = getattr(self, "obj", None)
        try:
            return self.doc_alive() and obj is not None and \
                self.doc.getObject(obj.Name) is not None
        except Exception:
            return False

    def open_transaction(self):
        if self.doc_alive() and not self._open:
            self.doc.openTransaction(self.transaction_name)
            self._open = True

    def commit(self):
        if self._open and self.doc_alive():
            self.doc.commitTransaction()
            self._open = False

    def abort(self):
        if self._open and self.doc_alive():
            self.doc.abortTransaction()
            self._open = False

    def getStandardButtons(self):
        return int(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)

    def close(self):
        ACTIVE["panel"] = None
        FreeCADGui.Control.closeDialog()
        gdoc = FreeCADGui.ActiveDocument
        if gdoc is not None and gdoc.getInEdit() is not None:
            gdoc.resetEdit()

    # subclasses implement do_accept() -> bool (False keeps the panel open)
    def do_accept(self):
        return True

    def do_reject(self):
        pass

    def accept(self):
        if not self.doc_alive():            # the document was closed under the panel
            self._open = False
            self.close()
            return True
        if getattr(self, "obj", None) is not None and not self.obj_alive():
            message("the object of this panel was deleted (undo or delete) while the "
                    "panel was open; nothing to apply", "warning")
            self.abort()
            self.close()
            return True
        try:
            ok = self.do_accept()
        except Exception:
            report_unexpected(self.transaction_name)
            ok = False
        if ok is False:
            return False
        self.commit()
        self.close()
        if self.doc is not None:
            self.doc.recompute()
        return True

    def reject(self):
        if not self.doc_alive():            # the document was closed under the panel
            self._open = False
            self.close()
            return True
        alive = getattr(self, "obj", None) is not None and self.obj_alive()
        try:
            if alive or getattr(self, "obj", None) is None:
                self.do_reject()
        except Exception:
            report_unexpected(self.transaction_name)
        self.abort()
        if getattr(self, "created", False) and self.obj_alive():
            # an undo or redo inside the panel's transaction may have committed it:
            # Cancel still means "no new object"
            self.doc.removeObject(self.obj.Name)
        self.close()
        if self.doc is not None:
            self.doc.recompute()
        return True


def show_panel(make_panel):
    """Build a task panel with ``make_panel()`` and show it.

    An open panel of ours is cancelled first (its transaction aborted) - before the
    new panel opens its own transaction.  Another workbench's dialog is left alone
    and the user is told.  Returns the panel, or None.
    """
    if FreeCADGui.Control.activeDialog():
        current = ACTIVE.get("panel")
        if current is None:
            message("another task dialog is open; finish or cancel it first", "warning")
            return None
        current.reject()
    try:
        panel = make_panel() if callable(make_panel) else make_panel
    except ReferenceError:
        # the selection named the new object of the panel just cancelled: it is gone
        message("the selection named an object that was removed when the open panel was "
                "cancelled; select again and rerun the command", "warning")
        return None
    ACTIVE["panel"] = panel
    FreeCADGui.Control.showDialog(panel)
    return panel


# ---------------------------------------------------------------------------
# view providers
class ViewProviderBase:
    """Common view provider: icon, double-click editing hook, trivial persistence."""
    icon = "RationalMotion"

    def __init__(self, vobj):
        vobj.Proxy = self
        self.Object = vobj.Object

    def attach(self, vobj):
        self.Object = vobj.Object
        self.ViewObject = vobj

    def getIcon(self):
        return icon_path(self.icon)

    def updateData(self, obj, prop):
        pass

    def onChanged(self, vobj, prop):
        pass

    def dumps(self):
        return None

    def loads(self, state):
        return None

    def __getstate__(self):
        return None

    def __setstate__(self, state):
        return None


class EditableViewProvider(ViewProviderBase):
    """A view provider whose double-click (edit mode 0) opens ``self.panel(obj)``.

    Subclasses define ``panel(obj)``: the task panel, or a callable that builds it
    (``show_panel`` takes both; a callable is built after an open panel is cancelled).
    """
    panel = None

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        show_panel(self.panel(vobj.Object))
        return True

    def unsetEdit(self, vobj, mode=0):
        return None

    def doubleClicked(self, vobj):
        FreeCADGui.ActiveDocument.setEdit(vobj.Object, 0)
        return True


def status_of(obj):
    return getattr(obj, "Status", STATUS_OK)


def is_shape_source(obj):
    """Objects that may serve as profile (their edges are checked later, with reasons)."""
    return hasattr(obj, "Shape") and proxy_type(obj) != "Motion"
