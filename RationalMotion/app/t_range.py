"""Checks and defaults of a parameter range ``TStart < TEnd``.

>>> class O: TStart, TEnd = 0.0, 1.0
>>> require_t_range(O())
>>> initial_t_range((0, 2))
(0.0, 2.0)
"""
from .preferences import preferences


def require_t_range(obj, whole=False):
    """Raise ValueError unless obj.TStart < obj.TEnd (not needed for the whole motion)."""
    if not whole and not obj.TStart < obj.TEnd:
        raise ValueError(f"TStart={obj.TStart} must be smaller than TEnd={obj.TEnd}")


def initial_t_range(t_range, motion_obj=None):
    """(t0, t1) as floats: ``t_range``, else the motion's range, else the preference."""
    if t_range is None:
        t_range = ((motion_obj.TStart, motion_obj.TEnd) if motion_obj is not None
                   else preferences()["t_range"])
    return float(t_range[0]), float(t_range[1])
