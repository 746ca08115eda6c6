"""Spherical motion from curve (seed 000, Folgerung 9): the command.

Select one rational edge on a sphere (a circle, an arc, or one rational Bezier
segment; optionally the spherical face it lies on as well).  The command makes
a Motion object whose fixed frame sits at the sphere's centre: the edge is the
trajectory of the point ``centre + radius * e3`` under a spherical rational
motion of order ``2k`` (the edge's degree), see
:mod:`RationalMotion.app.spherical_curve` for what is exact and what is rounded.
"""
import FreeCAD
import FreeCADGui

from RationalMotion.app import make
from RationalMotion.app.spherical_curve import spherical_edge_motion
from .resources import icon_path
from .messages import guarded, message
from .commands import DocumentCommand


def selected_edge_and_face():
    """(edge, face or None, source label) of the selection; ValueError saying what to pick."""
    edges, faces, label = [], [], None
    for sel in FreeCADGui.Selection.getSelectionEx():
        for name, sub in zip(sel.SubElementNames, sel.SubObjects):
            if name.startswith("Edge"):
                edges.append(sub)
                label = label or sel.Object.Label
            elif name.startswith("Face"):
                faces.append(sub)
        if not sel.SubElementNames and hasattr(sel.Object, "Shape") and \
                len(sel.Object.Shape.Edges) == 1:
            edges.append(sel.Object.Shape.Edges[0])
            label = label or sel.Object.Label
    if len(edges) != 1:
        raise ValueError(f"select exactly one edge on a sphere (got {len(edges)}); optionally "
                         "add the spherical face it lies on")
    if len(faces) > 1:
        raise ValueError("select at most one spherical face with the edge")
    return edges[0], (faces[0] if faces else None), label


def make_spherical_motion(doc, edge, face=None, label=None):
    """The Motion object of Folgerung 9 for ``edge`` (ValueError if the edge does not fit)."""
    result = spherical_edge_motion(edge, face)
    obj = make.make_motion(doc, result["motion"], name="SphericalMotion",
                           t_range=result["t_range"], fixed_frame=result["frame"])
    if label:
        obj.Label = f"SphericalMotion_{label}"
    p = result["point"]
    FreeCAD.Console.PrintMessage(
        f"Rational Motion: {obj.Label}: spherical motion of order {obj.Order}, class "
        f"{obj.Class} (Folgerung 9); the edge is the trajectory of ({p.x:.6g}, {p.y:.6g}, "
        f"{p.z:.6g}) for t in [{result['t_range'][0]:.6g}, {result['t_range'][1]:.6g}], "
        f"within {result['deviation']:.2g}\n")
    return obj, result


class CommandSphericalCurve(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_SphericalCurve"),
                "MenuText": "Spherical motion from curve",
                "ToolTip": "Folgerung 9: select a rational edge on a sphere (circle, arc or "
                           "one rational Bezier segment; optionally its spherical face) and "
                           "get the spherical rational motion whose trajectory it is"}

    @guarded("Spherical motion from curve")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        try:
            edge, face, label = selected_edge_and_face()
        except ValueError as e:
            message(str(e), "warning")
            return
        doc.openTransaction("Spherical motion from curve")
        try:
            make_spherical_motion(doc, edge, face, label)
        except ValueError as e:
            doc.abortTransaction()
            message(f"Spherical motion from curve: {e}", "warning")
            return
        doc.commitTransaction()
        doc.recompute()


COMMANDS = ["RationalMotion_SphericalCurve"]
FreeCADGui.addCommand("RationalMotion_SphericalCurve", CommandSphericalCurve())
