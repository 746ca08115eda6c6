"""Classify motion: report order m, class k, the points at infinity and the type.

Seed 000: Satz 6/7 (order and class), eq. 22 (the m - 2k points at infinity,
roots of v0*), §6 (spherical, planar and Schönflies motions).
"""
import html

import FreeCAD
import FreeCADGui

from RationalMotion.app.motion_object import classification_text
from . import common


class ClassifyPanel(common.TaskPanel):
    ui_file = "classify.ui"
    transaction_name = "Classify motion"

    def __init__(self, motion=None, doc=None):
        super().__init__(doc)
        self.lines = []
        common.fill_motion_combo(self.form.motionCombo, self.doc, motion)
        self.form.motionCombo.currentIndexChanged.connect(self.refresh)
        self.refresh()

    def getStandardButtons(self):
        from PySide import QtGui
        return int(QtGui.QDialogButtonBox.Close)

    @common.guarded("Classify motion")
    def refresh(self, *_):
        obj = common.combo_motion(self.form.motionCombo, self.doc)
        if obj is None:
            self.lines = ["no motion"]
        else:
            try:
                self.lines = [obj.Label] + classification_text(obj.Proxy.classify(obj))
            except ValueError as e:
                self.lines = [obj.Label, f"Invalid: {e}"]
                common.message(f"{obj.Label}: {e}", "warning")
        self.form.reportText.setHtml("<br>".join(html.escape(s).replace("  ", "&nbsp;&nbsp;")
                                                 for s in self.lines))
        FreeCAD.Console.PrintMessage("\n".join(self.lines) + "\n")


class CommandClassify(common.DocumentCommand):
    def GetResources(self):
        return {"Pixmap": common.icon_path("RationalMotion_Classify"),
                "MenuText": "Classify motion",
                "ToolTip": "Report order m, class k, points at infinity and whether the motion "
                           "is spherical, planar or Schönflies"}

    @common.guarded("Classify motion")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        motions, _ = common.split_selection()
        if not motions and not common.motions_in(doc):
            common.message("there is no motion to classify; create one with 'New rational "
                           "motion' or select one", "warning")
            return
        common.show_panel(lambda: ClassifyPanel(motions[0] if motions else None, doc))


COMMANDS = ["RationalMotion_Classify"]
FreeCADGui.addCommand("RationalMotion_Classify", CommandClassify())
