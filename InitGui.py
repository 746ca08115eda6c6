# Rational Motion workbench: rational kinematics and exact Bewegflächen in FreeCAD.
# FreeCAD executes this file at start-up; it must stay cheap (no numpy, no geometry):
# the commands are imported when the workbench is first activated.


class RationalMotionWorkbench(FreeCADGui.Workbench):  # noqa: F821 (FreeCADGui is a builtin here)
    """Rational motions, Bewegflächen, trajectories, axodes and animation."""
    import os as _os
    import importlib.util as _util

    MenuText = "Rational Motion"
    ToolTip = "Rational kinematics: motions of order m and class k, exact Bewegflächen"
    # find_spec locates the package without importing it (and numpy with it)
    Icon = _os.path.join(_os.path.dirname(_os.path.dirname(
        _os.path.abspath(_util.find_spec("RationalMotion").origin))), "icons", "RationalMotion.svg")
    del _os, _util

    def Initialize(self):
        import RationalMotion.gui as rmgui
        self.commands = rmgui.toolbar_commands()
        self.appendToolbar("Rational Motion", self.commands)
        self.appendMenu("Rational Motion", self.commands)
        rmgui.add_preference_page()

    def Activated(self):
        pass

    def Deactivated(self):
        pass

    def ContextMenu(self, recipient):
        self.appendContextMenu("Rational Motion", self.commands)

    def GetClassName(self):
        return "Gui::PythonWorkbench"


FreeCADGui.addWorkbench(RationalMotionWorkbench())  # noqa: F821
