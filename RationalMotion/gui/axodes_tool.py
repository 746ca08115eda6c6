"""Axodes of a spherical motion: the command, its task panel, the view provider.

The fixed and moving axodes are rational cones of bidegree (1, 2k - 2)
(seed 000 §6); the moving one is shown at the motion's preview time.
"""
import FreeCAD
import FreeCADGui

from RationalMotion.app import make
from RationalMotion.app.preferences import preferences
from RationalMotion.app.recompute import STATUS_OK
from RationalMotion.app.axodes_object import WHICH
from .resources import icon_path
from .messages import guarded, message
from .selection import split_selection, motions_in
from .motion_choosers import fill_motion_and_range, combo_motion, checked_range
from .commands import DocumentCommand
from .task_panels import TaskPanel, show_panel
from .view_providers import ViewProviderBase


class ViewProviderAxodes(ViewProviderBase):
    """View provider of the Axodes (saved files name this class)."""
    icon = "RationalMotion_Axodes"

    def __init__(self, vobj):
        super().__init__(vobj)
        try:
            vobj.ShapeColor = (0.95, 0.65, 0.35)
            vobj.Transparency = 30
        except Exception:
            pass


make.VIEW_PROVIDERS["Axodes"] = ViewProviderAxodes


def spherical_problem(motion):
    """None if axodes can be built for this Motion object, else the reason."""
    try:
        info = motion.Proxy.classify(motion)
    except ValueError as e:
        return f"'{motion.Label}' is invalid: {e}"
    if not info.get("spherical"):
        return (f"'{motion.Label}' is not spherical (no fixed point); axodes as cones exist "
                "for spherical motions only - choose the family 'spherical' or 'twin_crank'")
    if info["klass"] < 2:
        return (f"'{motion.Label}' has class k = {info['klass']}: a rotation about a fixed axis, "
                "whose axodes are a line; use class k >= 2")
    return None


class AxodesPanel(TaskPanel):
    ui_file = "axodes.ui"
    transaction_name = "Create axodes"

    def __init__(self, motion=None, doc=None):
        super().__init__(doc)
        self.created = None
        f = self.form
        fill_motion_and_range(f, self.doc, motion)
        f.lengthSpin.setValue(2 * preferences()["preview_scale"])
        f.motionCombo.currentIndexChanged.connect(self.refresh)
        self.refresh()

    @guarded("Axodes")
    def refresh(self, *_):
        m = combo_motion(self.form.motionCombo, self.doc)
        problem = spherical_problem(m) if m is not None else "no motion"
        self.form.infoLabel.setText(problem or "spherical: the axodes are two rolling cones")
        self.form.infoLabel.setStyleSheet("color: #c00000" if problem else "")

    def do_accept(self):
        f = self.form
        motion = combo_motion(f.motionCombo, self.doc)
        problem = spherical_problem(motion) if motion is not None else \
            "no motion chosen; create a spherical one with 'New rational motion'"
        if problem:
            message(problem, "warning")
            return False
        t_range = checked_range(f)
        if t_range is None:
            return False
        self.open_transaction()
        ax = make.make_axodes(self.doc, motion, t_range=t_range, length=f.lengthSpin.value(),
                              which=WHICH[f.whichCombo.currentIndex()])
        self.created = ax
        if ax.Status != STATUS_OK:
            message(f"{ax.Label}: {ax.Status}", "warning")
        return True


class CommandAxodes(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_Axodes"),
                "MenuText": "Axodes",
                "ToolTip": "The fixed and moving axodes (rolling cones) of a spherical motion"}

    @guarded("Axodes")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        motions, _ = split_selection()
        candidates = motions or motions_in(doc)
        if not candidates:
            message("there is no motion; create a spherical one with 'New rational "
                    "motion' (family 'spherical')", "warning")
            return
        if motions:
            problem = spherical_problem(motions[0])
            if problem:
                message(problem, "warning")
                return
        show_panel(lambda: AxodesPanel(motions[0] if motions else None, doc))


COMMANDS = ["RationalMotion_Axodes"]
FreeCADGui.addCommand("RationalMotion_Axodes", CommandAxodes())
