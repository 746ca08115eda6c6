"""Classify motion: report order m, class k, the points at infinity and the type.

Seed 000: Satz 6/7 (order and class), eq. 22 (the m - 2k points at infinity,
roots of v0*), §6 (spherical, planar and Schönflies motions).  The split of
§4 (eq. 22): the spherical motion ``x -> U x / xi`` of order 2k and the
translation along the origin's path ``v / (v0* xi)`` (exact, over the motion's
TStart..TEnd; "Draw translation curve" adds it as an edge), and for a Darboux
motion its planar elliptic motion and harmonic axial oscillation
(:mod:`RationalMotion.decomposition`).
"""
import html

import FreeCAD
import FreeCADGui

from RationalMotion.app.motion_object import classification_text, core_motion
from .resources import icon_path
from .messages import guarded, message
from .selection import split_selection, motions_in
from .motion_choosers import fill_motion_combo, combo_motion
from .commands import DocumentCommand
from .task_panels import TaskPanel, show_panel


def _vec(v):
    return "(" + ", ".join(f"{float(x):.6g}" for x in v) + ")"


def translation_curve(M, t_range):
    """The origin's path v / (v0* xi) on t_range: M.split for a Motion, the origin's
    trajectory for a spline motion (exact NURBS either way)."""
    if hasattr(M, "split"):
        return M.split(t_range)[1]
    return M.trajectory((0, 0, 0), t_range)


def split_text(obj):
    """Lines describing the split of the Motion object ``obj`` (seed 000 §4, eq. 22)."""
    from RationalMotion.decomposition import darboux_decomposition
    M = core_motion(obj)
    t0, t1 = float(obj.TStart), float(obj.TEnd)
    piecewise = not hasattr(M, "split")          # a spline motion (KeyframeMotion)
    lines = [f"spherical part x -> U x / xi: order {2 * M.klass}, class {M.klass}, fixes the "
             "origin" + (" (piecewise, like the spline motion)" if piecewise else "")]
    try:
        curve = translation_curve(M, (t0, t1))
        lines.append(f"translation part v / (v0* xi) on t in [{t0:g}, {t1:g}]: exact "
                     f"rational B-spline of degree {curve.degree}, {len(curve.poles)} poles")
    except ValueError as e:
        lines.append(f"translation part on t in [{t0:g}, {t1:g}]: {e}")
    if not piecewise and (M.order, M.klass) == (2, 1):
        D = darboux_decomposition(M)
        lines += [f"Darboux motion = planar elliptic motion about the axis {_vec(D.axis)}",
                  f"  + harmonic axial oscillation z = {D.offset:.6g} + {D.amplitude:.6g} "
                  f"cos(theta - {D.phase:.6g}) along it"]
    return lines


def _html(lines):
    return "<br>".join(html.escape(s).replace("  ", "&nbsp;&nbsp;") for s in lines)


class ClassifyPanel(TaskPanel):
    ui_file = "classify.ui"
    transaction_name = "Classify motion"

    def __init__(self, motion=None, doc=None):
        super().__init__(doc)
        self.lines = []
        fill_motion_combo(self.form.motionCombo, self.doc, motion)
        self.form.motionCombo.currentIndexChanged.connect(self.refresh)
        self.form.drawTranslationButton.clicked.connect(self.draw_translation)
        self.split_lines = []
        self.refresh()

    def getStandardButtons(self):
        from PySide import QtGui
        return int(QtGui.QDialogButtonBox.Close)

    @guarded("Classify motion")
    def refresh(self, *_):
        obj = combo_motion(self.form.motionCombo, self.doc)
        if obj is None:
            self.lines = ["no motion"]
        else:
            try:
                self.lines = [obj.Label] + classification_text(obj.Proxy.classify(obj))
            except ValueError as e:
                self.lines = [obj.Label, f"Invalid: {e}"]
                message(f"{obj.Label}: {e}", "warning")
        self.form.reportText.setHtml(_html(self.lines))
        FreeCAD.Console.PrintMessage("\n".join(self.lines) + "\n")
        self.split_lines = []
        if obj is not None:
            try:
                self.split_lines = split_text(obj)
            except ValueError as e:
                self.split_lines = [f"Invalid: {e}"]
        self.form.splitText.setHtml(_html(self.split_lines))
        self.form.drawTranslationButton.setEnabled(obj is not None)

    @guarded("Draw translation curve")
    def draw_translation(self, *_):
        """The origin's path v / (v0* xi) as an edge (Part::Feature) in the fixed frame."""
        obj = combo_motion(self.form.motionCombo, self.doc)
        if obj is None:
            return None
        from RationalMotion.app import part
        t0, t1 = float(obj.TStart), float(obj.TEnd)
        try:
            curve = translation_curve(core_motion(obj), (t0, t1))
        except ValueError as e:
            message(f"{obj.Label}: {e}", "warning")
            return None
        self.doc.openTransaction("Draw translation curve")
        try:
            feature = self.doc.addObject("Part::Feature", "TranslationCurve")
            feature.Label = f"{obj.Label} translation"
            feature.Shape = part.to_edge(curve)
            feature.Placement = obj.FixedFrame
        except Exception:
            self.doc.abortTransaction()
            raise
        self.doc.commitTransaction()
        self.doc.recompute()
        return feature


class CommandClassify(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_Classify"),
                "MenuText": "Classify motion",
                "ToolTip": "Report order m, class k, points at infinity and whether the motion "
                           "is spherical, planar or Schönflies"}

    @guarded("Classify motion")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        motions, _ = split_selection()
        if not motions and not motions_in(doc):
            message("there is no motion to classify; create one with 'New rational "
                    "motion' or select one", "warning")
            return
        show_panel(lambda: ClassifyPanel(motions[0] if motions else None, doc))


COMMANDS = ["RationalMotion_Classify"]
FreeCADGui.addCommand("RationalMotion_Classify", CommandClassify())
