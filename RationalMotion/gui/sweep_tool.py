"""Bewegfläche from selected profile(s): the command, its task panel, the view provider.

Select one or more profiles (sketches, objects with edges, or edges) and
optionally a Motion; the panel picks the motion, the t-range (or the whole
motion) and faces/shell/solid.  OK creates one MotionSurface per selected
profile object, all in one undo transaction.
"""
import FreeCAD
import FreeCADGui

from RationalMotion.app import make
from RationalMotion.app.recompute import STATUS_OK
from RationalMotion.app.links import linked_shape
from RationalMotion.app.surface_object import MODES
from .resources import icon_path
from .messages import message, guarded
from .selection import is_shape_source, split_selection, require_motions
from .motion_choosers import fill_motion_and_range, chosen_motion, checked_range
from .commands import DocumentCommand
from .task_panels import TaskPanel, show_panel
from .view_providers import ViewProviderBase


class ViewProviderMotionSurface(ViewProviderBase):
    """View provider of a MotionSurface (saved files name this class)."""
    icon = "RationalMotion_Sweep"

    def __init__(self, vobj):
        super().__init__(vobj)
        try:                    # only for new objects: a restored file keeps its colours
            vobj.ShapeColor = (0.36, 0.62, 0.88)
        except Exception:
            pass


make.VIEW_PROVIDERS["MotionSurface"] = ViewProviderMotionSurface


def profiles_from_selection(others):
    """[(obj, [edge names])] of the selection, and the reasons for rejected items."""
    profiles, rejected = [], []
    for sel in others:
        obj = sel.Object
        if not is_shape_source(obj):
            rejected.append(f"'{obj.Label}' has no shape")
            continue
        subs = [s for s in sel.SubElementNames if s.startswith("Edge")]
        if sel.SubElementNames and not subs:
            rejected.append(f"'{obj.Label}': select edges (not {', '.join(sel.SubElementNames)})"
                            " or the whole object")
            continue
        try:
            from RationalMotion.app import part
            part.profile_from_shape(linked_shape(obj, subs))
        except ValueError as e:
            rejected.append(str(e))
            continue
        profiles.append((obj, subs))
    return profiles, rejected


class SweepPanel(TaskPanel):
    ui_file = "sweep.ui"
    transaction_name = "Create Bewegfläche"

    def __init__(self, profiles, motion=None, doc=None):
        super().__init__(doc)
        self.profiles = profiles
        self.created = []
        f = self.form
        fill_motion_and_range(f, self.doc, motion)
        names = [o.Label + (f" ({', '.join(s)})" if s else "") for o, s in profiles]
        f.profileLabel.setText("Profile: " + "; ".join(names))
        from RationalMotion.app.preferences import preferences
        f.modeCombo.setCurrentIndex(MODES.index(preferences()["shape_mode"]))
        f.wholeCheck.toggled.connect(self.on_whole)

    def on_whole(self, whole):
        self.form.tStartSpin.setEnabled(not whole)
        self.form.tEndSpin.setEnabled(not whole)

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
        for obj, subs in self.profiles:
            s = make.make_sweep(self.doc, motion, (obj, subs) if subs else obj, t_range=t_range,
                                whole=whole, mode=f.modeCombo.currentText())
            self.created.append(s)
            if s.Status != STATUS_OK:
                bad.append(f"{s.Label}: {s.Status}")
        if bad:
            message("\n".join(bad), "warning")
        return True


class CommandSweep(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_Sweep"),
                "MenuText": "Bewegfläche",
                "ToolTip": "Sweep the selected profile(s) (sketch, edges) under a rational "
                           "motion: the exact NURBS surface B(t).p(v)"}

    @guarded("Bewegfläche")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        motions, others = split_selection()
        profiles, rejected = profiles_from_selection(others)
        if rejected:
            message("ignored in the selection: " + "; ".join(rejected), "warning")
        if not profiles:
            message("select a profile first: a sketch, a wire or edges (and optionally "
                    "the Motion)", "warning")
            return
        if not require_motions(doc):
            return
        show_panel(lambda: SweepPanel(profiles, motions[0] if motions else None, doc))


COMMANDS = ["RationalMotion_Sweep"]
FreeCADGui.addCommand("RationalMotion_Sweep", CommandSweep())
