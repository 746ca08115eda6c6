"""The Rational Motion workbench's GUI: one module per tool (command + task panel + view provider).

Importing this package registers every command and view provider; InitGui.py
does it when the workbench is first activated.  Nothing here is imported by
``RationalMotion.app``.
"""
import FreeCAD

if FreeCAD.GuiUp:
    import FreeCADGui
    from . import common
    from . import motion_tool, sweep_tool, trajectory_tool, classify_tool, animate_tool, \
        axodes_tool  # noqa: F401  (register commands and view providers)

    COMMANDS = ["RationalMotion_NewMotion", "RationalMotion_Sweep",
                "RationalMotion_Trajectory", "RationalMotion_Classify",
                "RationalMotion_Animate", "RationalMotion_Axodes"]

    def add_preference_page():
        """Edit > Preferences > Rational Motion (resources/ui/preferences.ui)."""
        import os
        FreeCADGui.addPreferencePage(os.path.join(common.UI_DIR, "preferences.ui"),
                                     "Rational Motion")
else:
    COMMANDS = []
