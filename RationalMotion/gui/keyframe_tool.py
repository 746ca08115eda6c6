"""Motion through poses: the command, its task panel and the KeyframeMotion view provider.

Select 2 or more objects that carry a Placement (LCS, datum coordinate systems,
links, Part features, sketches) and run the command, or pick them in the panel
("Add selected").  The panel creates the KeyframeMotion at once (one undo
transaction), so the preview draws while the user chooses spline or polynomial,
continuity, degree or class, closed, and the parametrization; the resulting
order m and class k are shown live.  OK commits, Cancel removes the object.
Double-clicking a KeyframeMotion opens the same panel.

The preview shows the keyframes (a frame at every pose), the moving frame at
``Time`` and the trajectories of the frame's origin and axis tips over the
whole range.
"""
import numpy as np

import FreeCAD
import FreeCADGui
from PySide import QtCore, QtGui

from RationalMotion.app import make
from RationalMotion.app.keyframe_object import (KeyframeMotionProxy, KINDS, PARAMETRIZATIONS,
                                                placement_of, keyframe_placements)
from RationalMotion.app.transforms import placement_to_rt
from RationalMotion.app.coefficients import parse_number
from RationalMotion.app.recompute import STATUS_OK
from .resources import icon_path
from .messages import guarded, message, status_ok
from .motion_choosers import slider_from_t, t_from_slider
from .commands import DocumentCommand
from .task_panels import TaskPanel, show_panel
from .motion_tool import ViewProviderMotion

ICON = "RationalMotion_Keyframes"


class ViewProviderKeyframeMotion(ViewProviderMotion):
    """The Motion preview plus a frame at every keyframe (saved files name this class)."""
    icon = ICON

    def updateData(self, obj, prop):
        if prop not in ("Label",):
            self.schedule_redraw()

    def redraw(self):
        super().redraw()
        obj = getattr(self, "Object", None)
        if obj is None or not hasattr(self, "axes_sep"):
            return
        try:
            pls = keyframe_placements(obj)
            s = 0.6 * (float(obj.PreviewScale.Value) or 10.0)
        except Exception:       # deleted links: the Status says why
            return
        from pivy import coin
        for pl in pls:
            R, tr = placement_to_rt(pl)
            sep = coin.SoSeparator()
            st = coin.SoDrawStyle()
            st.lineWidth = 2
            sep.addChild(st)
            for axis, color in zip(range(3), ((0.9, 0.45, 0.45), (0.45, 0.8, 0.45),
                                              (0.45, 0.6, 0.95))):
                self._add_lines(sep, [np.array([tr, tr + s * R[:, axis]])], color)
            self.axes_sep.addChild(sep)

    def panel(self, obj):
        return lambda: KeyframePanel(obj)


make.VIEW_PROVIDERS["KeyframeMotion"] = ViewProviderKeyframeMotion


def new_keyframe_object(doc, objects):
    """A KeyframeMotion on ``objects`` (any number, also fewer than 2: the panel adds them)."""
    if len(objects) >= 2:
        return make.make_keyframe_motion(doc, objects)
    obj = doc.addObject("App::FeaturePython", "KeyframeMotion")
    KeyframeMotionProxy(obj, objects)
    make.attach_view_provider(obj, "KeyframeMotion")
    doc.recompute()
    return obj


def split_pose_selection():
    """(objects with a Placement, labels of the others) of the current selection."""
    good, bad = [], []
    for sel in FreeCADGui.Selection.getSelectionEx():
        o = sel.Object
        try:
            placement_of(o)
        except ValueError:
            bad.append(o.Label)
            continue
        if o not in good:
            good.append(o)
    return good, bad


class KeyframePanel(TaskPanel):
    """Keyframes, kind, continuity, degree/class, closed, parametrization, preview time."""
    ui_file = "keyframe.ui"

    def __init__(self, obj=None, doc=None, objects=()):
        super().__init__(doc or (obj.Document if obj else None))
        obj = self.begin(obj, "motion through poses",
                         lambda: new_keyframe_object(self.doc, list(objects)))
        f = self.form
        f.kindCombo.addItems(KINDS)
        f.paramCombo.addItems(PARAMETRIZATIONS)
        self._loading = True
        self.load_from_object()
        self._loading = False
        f.addButton.clicked.connect(self.on_add)
        f.removeButton.clicked.connect(self.on_remove)
        f.upButton.clicked.connect(lambda: self.on_move(-1))
        f.downButton.clicked.connect(lambda: self.on_move(1))
        f.kindCombo.activated.connect(self.on_settings)
        f.continuitySpin.valueChanged.connect(self.on_settings)
        f.degreeSpin.valueChanged.connect(self.on_settings)
        f.classSpin.valueChanged.connect(self.on_settings)
        f.closedCheck.toggled.connect(self.on_settings)
        f.paramCombo.activated.connect(self.on_settings)
        f.paramsEdit.editingFinished.connect(self.on_settings)
        f.timeSlider.valueChanged.connect(self.on_time)
        self.update_result()

    # -- widgets <-> object ------------------------------------------------------
    def load_from_object(self):
        f, o = self.form, self.obj
        f.keyframeList.clear()
        for k in o.Keyframes:
            f.keyframeList.addItem(k.Label)
        if not o.Keyframes and o.Poses:
            for i, _ in enumerate(o.Poses):
                f.keyframeList.addItem(f"Pose {i + 1} (Placement)")
        f.kindCombo.setCurrentIndex(KINDS.index(o.Kind))
        f.continuitySpin.setValue(o.Continuity)
        f.degreeSpin.setValue(o.Degree)
        f.classSpin.setValue(o.Klass)
        f.closedCheck.setChecked(o.Closed)
        f.paramCombo.setCurrentIndex(PARAMETRIZATIONS.index(o.Parametrization))
        f.paramsEdit.setText(", ".join(f"{x:.6g}" for x in o.Parameters))
        self.show_kind()
        f.timeSlider.setValue(slider_from_t(o.Time, o.TStart, o.TEnd))
        f.timeLabel.setText(f"t = {o.Time:.4g}")

    def show_kind(self):
        f = self.form
        spline = f.kindCombo.currentText() == "spline"
        for w in (f.continuitySpin, f.degreeSpin, f.closedCheck):
            w.setEnabled(spline)
        f.classSpin.setEnabled(not spline)
        f.paramsEdit.setReadOnly(f.paramCombo.currentText() != "custom")

    def update_result(self):
        """The live order/class (or why there is no motion)."""
        lab = self.form.resultLabel
        o = self.obj
        n = len(o.Keyframes) or len(o.Poses)
        if o.Status == STATUS_OK:
            lab.setText(f"{n} poses: order m = {o.Order}, class k = {o.Class}; "
                        f"t in [{o.TStart:.4g}, {o.TEnd:.4g}]\n{o.Classification}")
            lab.setStyleSheet("")
        else:
            lab.setText(o.Status)
            lab.setStyleSheet("color: #c00000")
        self._loading = True
        if self.form.paramCombo.currentText() != "custom":
            self.form.paramsEdit.setText(", ".join(f"{x:.6g}" for x in o.Parameters))
        self._loading = False

    def recompute(self):
        self.doc.recompute()
        self.update_result()

    # -- reactions -------------------------------------------------------------------
    @guarded("Adding keyframes")
    def on_add(self, *_):
        good, bad = split_pose_selection()
        if bad:
            message(f"{', '.join(bad)}: no Placement, so no pose; pick LCS, datum "
                    "coordinate systems, links, Part features or sketches", "warning")
        links = list(self.obj.Keyframes)
        new = [o for o in good if o not in links and o is not self.obj]
        if not new and not bad:
            message("select the objects to add (LCS, links, Part features, sketches) "
                    "in the 3D view or the tree first", "warning")
        self.obj.Keyframes = links + new
        self.reload()

    @guarded("Removing a keyframe")
    def on_remove(self, *_):
        row = self.form.keyframeList.currentRow()
        links = list(self.obj.Keyframes)
        if 0 <= row < len(links):
            del links[row]
            self.obj.Keyframes = links
            self.reload()

    @guarded("Reordering keyframes")
    def on_move(self, step):
        row = self.form.keyframeList.currentRow()
        links = list(self.obj.Keyframes)
        to = row + step
        if 0 <= row < len(links) and 0 <= to < len(links):
            links[row], links[to] = links[to], links[row]
            self.obj.Keyframes = links
            self.reload()
            self.form.keyframeList.setCurrentRow(to)

    def reload(self):
        self.recompute()
        self._loading = True
        self.load_from_object()
        self._loading = False
        self.update_result()

    def params_from_text(self):
        text = self.form.paramsEdit.text().strip()
        values = [float(parse_number(x, f"parameter {i + 1}"))
                  for i, x in enumerate(text.replace(";", ",").split(",")) if x.strip()]
        return values

    @guarded("Changing the motion")
    def on_settings(self, *_):
        if self._loading:
            return
        f, o = self.form, self.obj
        o.Kind = f.kindCombo.currentText()
        o.Continuity = f.continuitySpin.value()
        o.Degree = f.degreeSpin.value()
        o.Klass = f.classSpin.value()
        o.Closed = f.closedCheck.isChecked()
        o.Parametrization = f.paramCombo.currentText()
        if o.Parametrization == "custom":
            try:
                o.Parameters = self.params_from_text()
            except ValueError as e:
                message(str(e), "warning")
        self.show_kind()
        self.recompute()

    @guarded("Moving the preview")
    def on_time(self, value):
        if self._loading:
            return
        t = t_from_slider(value, self.obj.TStart, self.obj.TEnd)
        self.obj.Time = t
        self.form.timeLabel.setText(f"t = {t:.4g}")

    # -- OK / Cancel -------------------------------------------------------------------
    def do_accept(self):
        self.doc.recompute()
        return status_ok(self.obj, "Add keyframes, change the settings or press "
                                   "Cancel")


class CommandKeyframeMotion(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path(ICON),
                "MenuText": "Motion through poses",
                "ToolTip": "Select 2 or more objects with a Placement (LCS, links, Part "
                           "features, sketches): a rational spline or polynomial motion "
                           "through their poses, recomputed when they move"}

    @guarded("Motion through poses")
    def Activated(self):
        good, bad = split_pose_selection()
        if bad:
            message(f"{', '.join(bad)}: no Placement, so no pose; left out. Pick LCS, "
                    "datum coordinate systems, links, Part features or sketches",
                    "warning")
        show_panel(lambda: KeyframePanel(doc=FreeCAD.ActiveDocument, objects=good))


COMMANDS = ["RationalMotion_KeyframeMotion"]
FreeCADGui.addCommand("RationalMotion_KeyframeMotion", CommandKeyframeMotion())
