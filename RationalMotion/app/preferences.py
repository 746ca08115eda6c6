"""The user's defaults, read from the preferences page (resources/ui/preferences.ui).

No Qt here: everything works in ``freecadcmd``.

>>> PARAM_PATH.endswith("Mod/RationalMotion")
True
"""
import FreeCAD

PARAM_PATH = "User parameter:BaseApp/Preferences/Mod/RationalMotion"


# ---------------------------------------------------------------------------
# preferences (the page is resources/ui/preferences.ui)
def preferences():
    """The user's defaults from the preferences page (with fallbacks)."""
    p = FreeCAD.ParamGet(PARAM_PATH)
    t0 = p.GetFloat("DefaultTStart", -1.0)
    t1 = p.GetFloat("DefaultTEnd", 1.0)
    if not t0 < t1:
        t0, t1 = -1.0, 1.0
    return {
        "preview_samples": max(4, p.GetInt("PreviewSamples", 64)),
        "t_range": (t0, t1),
        "preview_scale": p.GetFloat("PreviewScale", 10.0) or 10.0,
        "shape_mode": ("faces", "shell", "solid")[min(2, max(0, p.GetInt("ShapeMode", 0)))],
        "progress_threshold": max(1, p.GetInt("ProgressThreshold", 20)),
    }
