"""The base of the workbench's commands (the toolbar and menu entries).

>>> DocumentCommand().IsActive() in (True, False)
True
"""
import FreeCAD


class DocumentCommand:
    """Base of the commands that need an open document (they add GetResources, Activated)."""

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None
