"""Where the workbench's files are: icons, .ui files, and the one .ui loader.

>>> os.path.basename(icon_path("RationalMotion_Sweep"))
'RationalMotion_Sweep.svg'
"""
import os

import FreeCADGui

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ICON_DIR = os.path.join(ROOT, "icons")
UI_DIR = os.path.join(ROOT, "resources", "ui")


def icon_path(name):
    """Absolute path of ``icons/<name>`` (name with or without .svg)."""
    if not name.endswith(".svg"):
        name += ".svg"
    return os.path.join(ICON_DIR, name)


def load_ui(name):
    """The widget of ``resources/ui/<name>`` (the only place that loads .ui files)."""
    path = os.path.join(UI_DIR, name if name.endswith(".ui") else name + ".ui")
    return FreeCADGui.PySideUic.loadUi(path)
