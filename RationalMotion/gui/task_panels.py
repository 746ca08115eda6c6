"""Task panels: one undo transaction each (OK commits, Cancel aborts), shown one at a time.

``ACTIVE["panel"]`` is the panel on screen, for macros and tests.

>>> ACTIVE["panel"] is None or hasattr(ACTIVE["panel"], "accept")
True
"""
import gc

import FreeCAD
import FreeCADGui
from PySide import QtGui

from .messages import message, report_unexpected
from .resources import load_ui

ACTIVE = {"panel": None}   # the task panel on screen, for macros and tests


# ---------------------------------------------------------------------------
# task panels
def _drop_stale_panel(new):
    """Forget a recorded panel whose dialog FreeCAD closed itself (its document closed).

    Its form's C++ widgets are gone, but their Python wrappers would live on through the
    recorded panel; FreeCAD 1.0 builds .ui forms in C++, and a new widget at a reused
    address could then be handed the old wrapper (a QWidget where a QComboBox is due).
    """
    stale = ACTIVE["panel"]
    if stale is None or stale is new or FreeCADGui.Control.activeDialog():
        return
    ACTIVE["panel"] = None
    stale.form = None
    gc.collect()


class TaskPanel:
    """A task panel owning one undo transaction: OK commits it, Cancel aborts it."""
    ui_file = None
    transaction_name = "Rational Motion"

    def __init__(self, doc=None):
        self.doc = doc or FreeCAD.ActiveDocument
        _drop_stale_panel(self)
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
