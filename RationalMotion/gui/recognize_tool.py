"""Recognise Bewegfläche: a selected B-spline face becomes a Motion, a profile and a
MotionSurface (the converse of Folgerung 8, seed 000 §5).

Select one B-spline face (e.g. of a shape imported from STEP), or an object with a
single face, and run the command.  :func:`RationalMotion.app.make_recognition`
does the work (one undo step); the new MotionSurface reproduces the face and is
edited through its Motion.  A face that is no Bewegfläche is reported with its
measured deviation, and nothing is created.
"""
import FreeCAD
import FreeCADGui

from .resources import icon_path
from .messages import guarded, message
from .commands import DocumentCommand

__all__ = ["CommandRecognize", "COMMANDS"]


def selected_face():
    """The selection entry meant for recognition, or None."""
    for sel in FreeCADGui.Selection.getSelectionEx():
        faces = [s for s in sel.SubElementNames if s.startswith("Face")]
        if faces:
            return (sel.Object, faces[0])
        shape = getattr(sel.Object, "Shape", None)
        if shape is not None and not shape.isNull() and shape.Faces:
            return sel.Object
    return None


class CommandRecognize(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_Recognize"),
                "MenuText": "Recognise Bewegfläche",
                "ToolTip": "Recognise a selected B-spline face (e.g. from a STEP file) as a "
                           "Bewegfläche: create its rational motion, the profile and a "
                           "MotionSurface that is edited through the motion"}

    @guarded("Recognise Bewegfläche")
    def Activated(self):
        from RationalMotion.app.recognition_object import make_recognition
        doc = FreeCAD.ActiveDocument
        source = selected_face()
        if source is None:
            message("select one B-spline face (e.g. Face1 of an imported STEP shape) "
                    "to recognise as a Bewegfläche", "warning")
            return
        try:
            motion, profile, surface = make_recognition(doc, source)
        except ValueError as e:
            message(str(e), "warning")
            return
        src = source[0] if isinstance(source, tuple) else source
        if src.ViewObject is not None:
            src.ViewObject.Visibility = False
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(surface)
        message(f"{profile.Source} is a Bewegfläche: {motion.Label} of order "
                f"{motion.Order}, class {motion.Class} (motion along "
                f"{profile.Direction}, deviation {profile.Deviation:.1e}); edit the "
                f"motion to change {surface.Label}", "info")


COMMANDS = ["RationalMotion_Recognize"]
FreeCADGui.addCommand("RationalMotion_Recognize", CommandRecognize())
