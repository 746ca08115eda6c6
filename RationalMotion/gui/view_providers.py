"""View-provider bases: icon, trivial persistence, double-click editing.

Shipped view providers (``sweep_tool.ViewProviderMotionSurface``, ...) subclass
these in their own modules; saved files name those, so the bases may move.

>>> EditableViewProvider.panel is None
True
"""
import FreeCADGui

from .resources import icon_path
from .task_panels import show_panel


# ---------------------------------------------------------------------------
# view providers
class ViewProviderBase:
    """Common view provider: icon, double-click editing hook, trivial persistence."""
    icon = "RationalMotion"

    def __init__(self, vobj):
        vobj.Proxy = self
        self.Object = vobj.Object

    def attach(self, vobj):
        self.Object = vobj.Object
        self.ViewObject = vobj

    def getIcon(self):
        return icon_path(self.icon)

    def updateData(self, obj, prop):
        pass

    def onChanged(self, vobj, prop):
        pass

    def dumps(self):
        return None

    def loads(self, state):
        return None

    def __getstate__(self):
        return None

    def __setstate__(self, state):
        return None


class EditableViewProvider(ViewProviderBase):
    """A view provider whose double-click (edit mode 0) opens ``self.panel(obj)``.

    Subclasses define ``panel(obj)``: the task panel, or a callable that builds it
    (``show_panel`` takes both; a callable is built after an open panel is cancelled).
    """
    panel = None

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        show_panel(self.panel(vobj.Object))
        return True

    def unsetEdit(self, vobj, mode=0):
        return None

    def doubleClicked(self, vobj):
        FreeCADGui.ActiveDocument.setEdit(vobj.Object, 0)
        return True
