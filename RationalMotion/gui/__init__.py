"""The Rational Motion workbench's GUI: one module per tool (command + task panel + view provider).

Importing this package registers every command and view provider; InitGui.py
does it when the workbench is first activated.  Each tool module lists its
commands in ``COMMANDS``; the toolbar and menu show them in TOOLS order.
Nothing here is imported by ``RationalMotion.app``.
"""
import importlib
import importlib.util

import FreeCAD

# tool modules in toolbar order; optional ones are skipped when absent from this install
TOOLS = ["motion_tool", "sweep_tool", "trajectory_tool", "classify_tool", "animate_tool",
         "axodes_tool"]
OPTIONAL_TOOLS = ["equiform_tool", "chain_tool", "spherical_curve_tool", "keyframe_tool",
                  "helical_tool",
                  "recognize_tool"]

COMMANDS = []          # the kinematics commands (the first toolbar group)
EXTRA_COMMANDS = []    # commands of the optional tools (after a separator)

if FreeCAD.GuiUp:
    import FreeCADGui
    from .resources import ICON_DIR, UI_DIR

    for _name in TOOLS:
        COMMANDS += getattr(importlib.import_module(f"{__name__}.{_name}"), "COMMANDS", [])
    for _name in OPTIONAL_TOOLS:
        if importlib.util.find_spec(f"{__name__}.{_name}") is not None:
            EXTRA_COMMANDS += getattr(importlib.import_module(f"{__name__}.{_name}"),
                                      "COMMANDS", [])

    def toolbar_commands():
        """COMMANDS, then a separator and the optional tools' commands."""
        return COMMANDS + (["Separator"] + EXTRA_COMMANDS if EXTRA_COMMANDS else [])

    def add_preference_page():
        """Edit > Preferences > Rational Motion (resources/ui/preferences.ui)."""
        import os
        # FreeCAD 1.x shows the group with the icon "preferences-rational_motion" (else it
        # reports "Cannot find icon"): icons/preferences-rational_motion.svg
        FreeCADGui.addIconPath(ICON_DIR)
        FreeCADGui.addPreferencePage(os.path.join(UI_DIR, "preferences.ui"),
                                     "Rational Motion")
