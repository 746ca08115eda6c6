"""What a recompute leaves behind: the Status text, the Shape, the progress bar.

``execute`` ends in ``set_status(obj, STATUS_OK)`` or, in its ``except``,
``set_invalid(obj, error)``; a new shape goes in through ``replace_shape``, which
keeps the object's Placement.

>>> STATUS_OK
'OK'
"""
import contextlib

import FreeCAD

STATUS_OK = "OK"


def set_status(obj, text, error=False):
    """Write ``obj.Status``; errors also go to the Report view (never raised)."""
    if "Status" in obj.PropertiesList and obj.Status != text:
        obj.Status = text
    if error:
        FreeCAD.Console.PrintError(f"{obj.Label}: {text}\n")


def set_invalid(obj, error, what="shape"):
    """Status 'Invalid: <error>' after a failed recompute (saying that the previous
    shape, or ``what``, stays when there is one); for the ``except`` of ``execute``."""
    kept = f"; keeping the previous {what}" if not obj.Shape.isNull() else ""
    set_status(obj, f"Invalid: {error}{kept}", error=True)


def replace_shape(obj, shape):
    """``obj.Shape = shape`` keeping ``obj.Placement`` (assigning a Shape resets it)."""
    pl = obj.Placement
    obj.Shape = shape
    obj.Placement = pl


def is_valid(obj):
    """True if the object's last recompute succeeded (its Status is OK)."""
    return getattr(obj, "Status", STATUS_OK) == STATUS_OK


@contextlib.contextmanager
def progress(text, steps, threshold=2):
    """FreeCAD's progress indicator (status bar / console) for ``steps >= threshold``."""
    bar = None
    if steps >= threshold:
        try:
            bar = FreeCAD.Base.ProgressIndicator()
            bar.start(text, steps)
        except Exception:
            bar = None

    def step():
        if bar is not None:
            bar.next()
    try:
        yield step
    finally:
        if bar is not None:
            bar.stop()
