"""Trajectory of the selected vertex: the command, its task panel, the view provider.

Select vertices (or point objects) and optionally a Motion; OK creates one
exact Trajectory per point (degree m, seed 000 Satz 6) in one undo transaction.
"""
import FreeCAD
import FreeCADGui

from RationalMotion.app import make
from RationalMotion.app.recompute import STATUS_OK
from RationalMotion.app.trajectory_object import point_of
from .resources import icon_path
from .messages import message, guarded
from .selection import split_selection, require_motions
from .motion_choosers import fill_motion_and_range, chosen_motion, checked_range
from .commands import DocumentCommand
from .task_panels import TaskPanel, show_panel
from .view_providers import ViewProviderBase


class ViewProviderTrajectory(ViewProviderBase):
    """View provider of a Trajectory (saved files name this class)."""
    icon = "RationalMotion_Trajectory"

    def __init__(self, vobj):
        super().__init__(vobj)
        try:
            vobj.LineColor = (0.18, 0.55, 0.23)
            vobj.LineWidth = 3.0
        except Exception:
            pass


make.VIEW_PROVIDERS["Trajectory"] = ViewProviderTrajectory


def points_from_selection(others):
    """[(obj, "VertexN" or "")] of the selection, and the reasons for rejected items."""
    points, rejected = [], []
    for sel in others:
        obj = sel.Object
        subs = [s for s in sel.SubElementNames if s.startswith("Vertex")]
        if not subs:
            if sel.SubElementNames:
                rejected.append(f"'{obj.Label}.{sel.SubElementNames[0]}' is not a vertex")
                continue
            subs = [""]
        for s in subs:
            try:
                point_of((obj, [s] if s else []))
            except Exception as e:
                rejected.append(str(e))
                continue
            points.append((obj, s))
    return points, rejected


class TrajectoryPanel(TaskPanel):
    ui_file = "trajectory.ui"
    transaction_name = "Create trajectory"

    def __init__(self, points, motion=None, doc=None):
        super().__init__(doc)
        self.points = points
        self.created = []
        f = self.form
        fill_motion_and_range(f, self.doc, motion)
        f.pointLabel.setText("Point: " + "; ".join(
            o.Label + (f".{s}" if s else "") for o, s in points))

    def do_accept(self):
        f = self.form
        motion = chosen_motion(f.motionCombo, self.doc)
        if motion is None:
            return False
        whole = f.wholeCheck.isChecked()
        t_range = checked_range(f, whole)
        if t_range is None:
            return False
        self.open_transaction()
        bad = []
        for obj, sub in self.points:
            tr = make.make_trajectory(self.doc, motion, (obj, sub), t_range=t_range, whole=whole)
            self.created.append(tr)
            if tr.Status != STATUS_OK:
                bad.append(f"{tr.Label}: {tr.Status}")
        if bad:
            message("\n".join(bad), "warning")
        return True


class CommandTrajectory(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_Trajectory"),
                "MenuText": "Trajectory of vertex",
                "ToolTip": "The exact trajectory (a rational curve of degree m) of the selected "
                           "vertex under a rational motion"}

    @guarded("Trajectory")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        motions, others = split_selection()
        points, rejected = points_from_selection(others)
        if rejected:
            message("ignored in the selection: " + "; ".join(rejected), "warning")
        if not points:
            message("select a vertex (or a point object) first, and optionally the "
                    "Motion", "warning")
            return
        if not require_motions(doc):
            return
        show_panel(lambda: TrajectoryPanel(points, motions[0] if motions else None, doc))


COMMANDS = ["RationalMotion_Trajectory"]
FreeCADGui.addCommand("RationalMotion_Trajectory", CommandTrajectory())
