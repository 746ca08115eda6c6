"""The user's selection and the document's motions: what a command starts from.

>>> motions_in(None)
[]
"""
import FreeCADGui

from RationalMotion.app.proxy import is_motion, proxy_type
from .messages import message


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


def require_motions(doc):
    """True if the document has a motion; else a warning saying how to create one."""
    if not motions_in(doc):
        message("there is no motion in this document; create one with 'New "
                "rational motion' first", "warning")
        return False
    return True


def is_shape_source(obj):
    """Objects that may serve as profile (their edges are checked later, with reasons)."""
    return hasattr(obj, "Shape") and proxy_type(obj) != "Motion"
