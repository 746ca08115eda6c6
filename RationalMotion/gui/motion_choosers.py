"""Widgets that choose a motion and a parameter range: the motion combo, the t spins,
the time slider.

>>> slider_from_t(t_from_slider(250, -1.0, 1.0), -1.0, 1.0)
250
"""
from PySide import QtGui

from .messages import message
from .resources import icon_path
from .selection import motions_in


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


def t_from_slider(value, t0, t1, steps=1000):
    return t0 + (t1 - t0) * value / float(steps)


def slider_from_t(t, t0, t1, steps=1000):
    if t1 <= t0:
        return 0
    return int(round(max(0.0, min(1.0, (t - t0) / (t1 - t0))) * steps))
