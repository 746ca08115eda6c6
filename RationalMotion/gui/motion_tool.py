"""New rational motion: the command, its task panel and the Motion view provider.

The panel creates the Motion at once (inside one undo transaction) so the
preview draws in the 3D view while the user chooses order m, class k and a
family (or "generic"), and edits the coefficients; the classification (true m
and k after normalization, seed 000 Satz 6/7) is shown live.  "Given as"
switches the input to a 4x4 matrix polynomial B(t) (Satz 3, Motion.from_matrix)
or a dual quaternion P + eps Q (Motion.from_dual_quaternion); the object keeps
those texts (MatrixEntries / DualQuaternionParts) and derives the coefficients.  OK commits,
Cancel removes the object.  Double-clicking a Motion opens the same panel.
"""
import numpy as np

import FreeCAD
import FreeCADGui
from PySide import QtCore

from RationalMotion.app import make
from RationalMotion.app.preferences import preferences
from RationalMotion.app.motion_object import (COEFFICIENT_PROPERTIES, CUSTOM, GENERIC,
                                              family_names, family_order_class,
                                              motion_from_texts, describe, core_motion,
                                              INPUTS, NORMAL_FORM, MATRIX, DUAL_QUATERNION,
                                              SOURCE_PROPERTIES, SOURCE_SIZES,
                                              motion_from_source, source_texts)
from .resources import icon_path
from .messages import guarded, message, status_ok
from .motion_choosers import slider_from_t, t_from_slider
from .commands import DocumentCommand
from .task_panels import TaskPanel, show_panel
from .view_providers import EditableViewProvider

EDITS = ("d0Edit", "d1Edit", "d2Edit", "d3Edit", "v0Edit", "v1Edit", "v2Edit", "v3Edit")
SOURCE_EDITS = {MATRIX: tuple(f"m{i}{j}Edit" for i in range(4) for j in range(4)),
                DUAL_QUATERNION: tuple(f"{c}{n}Edit" for c in "pq" for n in range(4))}
PREVIEW_PROPS = set(COEFFICIENT_PROPERTIES) | {"Time", "TStart", "TEnd", "FixedFrame",
                                              "PreviewScale", "Status"}


def preview_polylines(obj, samples):
    """World polylines of the preview: ([frame axes at Time], [trajectories]).

    Trajectories of the moving frame's origin and axis tips over [TStart, TEnd];
    points at infinity (roots of v0* in the range) break a polyline.
    """
    M = core_motion(obj)
    from RationalMotion.app.motion_object import frame
    R, tr = frame(obj)
    s = float(obj.PreviewScale.Value) or 10.0
    local_pts = np.array([[0, 0, 0], [s, 0, 0], [0, s, 0], [0, 0, s]], dtype=float)

    def world(P):
        return P @ R.T + tr

    ts = np.linspace(obj.TStart, obj.TEnd, samples)
    trajectories = []
    for p in local_pts:
        with np.errstate(all="ignore"):
            X = world(M.apply(np.repeat(p[None], len(ts), axis=0), ts))
        good = np.all(np.isfinite(X), axis=1) & (np.abs(X).max(axis=1) < 1e9)
        run = []
        for ok, x in zip(good, X):
            if ok:
                run.append(x)
            elif run:
                trajectories.append(np.array(run))
                run = []
        if len(run) > 1:
            trajectories.append(np.array(run))
    Rt, tt = M.pose(float(obj.Time))
    moved = world(local_pts @ Rt.T + tt)
    axes = [np.array([moved[0], moved[i]]) for i in (1, 2, 3)]
    return axes, trajectories


class ViewProviderMotion(EditableViewProvider):
    """Draws the moving frame at Time and a few trajectories (saved files name this class)."""
    icon = "RationalMotion_NewMotion"
    _pending = False

    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        self.root = coin.SoSeparator()
        style = coin.SoDrawStyle()
        style.lineWidth = 1.5
        self.root.addChild(style)
        self.traj_sep = coin.SoSeparator()
        self.axes_sep = coin.SoSeparator()
        self.root.addChild(self.traj_sep)
        self.root.addChild(self.axes_sep)
        vobj.addDisplayMode(self.root, "Preview")
        self.schedule_redraw()

    def getDisplayModes(self, vobj):
        return ["Preview"]

    def getDefaultDisplayMode(self):
        return "Preview"

    def setDisplayMode(self, mode):
        return mode

    def updateData(self, obj, prop):
        if prop in PREVIEW_PROPS:
            self.schedule_redraw()

    def schedule_redraw(self):
        # property changes come in bursts (8 coefficients): draw once afterwards
        if not self._pending:
            self._pending = True
            QtCore.QTimer.singleShot(0, self.redraw)

    def redraw(self):
        from pivy import coin
        self._pending = False
        obj = getattr(self, "Object", None)
        if obj is None or not hasattr(self, "root"):
            return
        try:
            if obj.Document is None:
                return
        except Exception:       # the object was deleted
            return
        self.traj_sep.removeAllChildren()
        self.axes_sep.removeAllChildren()
        try:
            axes, trajectories = preview_polylines(obj, preferences()["preview_samples"])
        except Exception:       # invalid motion: no preview; the Status says why
            return
        self._add_lines(self.traj_sep, trajectories, (0.45, 0.45, 0.45))
        for line, color in zip(axes, ((0.85, 0.1, 0.1), (0.1, 0.65, 0.1), (0.1, 0.3, 0.85))):
            sep = coin.SoSeparator()
            st = coin.SoDrawStyle()
            st.lineWidth = 3
            sep.addChild(st)
            self._add_lines(sep, [line], color)
            self.axes_sep.addChild(sep)

    @staticmethod
    def _add_lines(sep, lines, color):
        from pivy import coin
        lines = [ln for ln in lines if len(ln) > 1]
        if not lines:
            return
        col = coin.SoBaseColor()
        col.rgb = color
        coords = coin.SoCoordinate3()
        pts = np.concatenate(lines)
        coords.point.setValues(0, len(pts), pts.tolist())
        ls = coin.SoLineSet()
        ls.numVertices.setValues(0, len(lines), [len(ln) for ln in lines])
        sep.addChild(col)
        sep.addChild(coords)
        sep.addChild(ls)

    def panel(self, obj):
        return lambda: MotionPanel(obj)     # built once an open panel is cancelled


make.VIEW_PROVIDERS["Motion"] = ViewProviderMotion


class MotionPanel(TaskPanel):
    """Order, class, family, coefficients, range and preview time of one Motion."""
    ui_file = "motion.ui"

    def __init__(self, obj=None, doc=None):
        super().__init__(doc or (obj.Document if obj else None))
        obj = self.begin(obj, "rational motion", lambda: make.make_motion(self.doc, "darboux"))
        f = self.form
        self.edits = [getattr(f, n) for n in EDITS]
        self.source_edits = {k: [getattr(f, n) for n in names]
                             for k, names in SOURCE_EDITS.items()}
        self._loading = True
        self.load_from_object()
        self._loading = False
        f.orderSpin.valueChanged.connect(self.on_order_class)
        f.classSpin.valueChanged.connect(self.on_order_class)
        f.familyCombo.activated.connect(self.on_family)
        # typing updates the classification at once; the object (and every surface that
        # depends on it) recomputes when the typing pauses
        self.push_timer = QtCore.QTimer()
        self.push_timer.setSingleShot(True)
        self.push_timer.setInterval(250)
        self.push_timer.timeout.connect(self.push_coefficients)
        for e in self.edits:
            e.textEdited.connect(self.on_coefficients)
        f.inputCombo.activated.connect(self.on_input)
        self.source_timer = QtCore.QTimer()
        self.source_timer.setSingleShot(True)
        self.source_timer.setInterval(250)
        self.source_timer.timeout.connect(self.push_source)
        for edits in self.source_edits.values():
            for e in edits:
                e.textEdited.connect(self.on_source_text)
        f.tStartSpin.valueChanged.connect(self.on_range)
        f.tEndSpin.valueChanged.connect(self.on_range)
        f.timeSlider.valueChanged.connect(self.on_time)
        self.update_classification()

    # -- widgets <-> object ------------------------------------------------------
    def load_from_object(self):
        f, o = self.form, self.obj
        f.orderSpin.setValue(o.Order)
        f.classSpin.setMaximum(max(o.Order // 2, 0))
        f.classSpin.setValue(o.Class)
        self.fill_families(o.Family)
        for e, p in zip(self.edits, COEFFICIENT_PROPERTIES):
            e.setText(getattr(o, p))
        f.tStartSpin.setValue(o.TStart)
        f.tEndSpin.setValue(o.TEnd)
        f.timeSlider.setValue(slider_from_t(o.Time, o.TStart, o.TEnd))
        f.timeLabel.setText(f"t = {o.Time:.4g}")
        self.load_source()

    def input_kind(self):
        return self.form.inputCombo.currentText() or NORMAL_FORM

    def load_source(self):
        """The input combo, the matrix / dual-quaternion texts and which group shows."""
        f, o = self.form, self.obj
        kind = o.Input if o.Input in INPUTS else NORMAL_FORM
        f.inputCombo.setCurrentIndex(INPUTS.index(kind))
        for k, edits in self.source_edits.items():
            texts = list(getattr(o, SOURCE_PROPERTIES[k]))
            if k != kind or len(texts) != SOURCE_SIZES[k]:
                try:        # show the current motion in this form
                    texts = source_texts(core_motion(o), k)
                except ValueError:
                    texts = [""] * SOURCE_SIZES[k]
            for e, t in zip(edits, texts):
                e.setText(t)
        f.matrixGroup.setVisible(kind == MATRIX)
        f.dqGroup.setVisible(kind == DUAL_QUATERNION)
        f.recipeGroup.setEnabled(kind == NORMAL_FORM)
        for e in self.edits:
            e.setReadOnly(kind != NORMAL_FORM)
        self.update_source_status()

    def source_texts_of_panel(self, kind):
        return [e.text() for e in self.source_edits[kind]]

    def update_source_status(self):
        """Live order/class of the typed matrix or dual quaternion, or why it is wrong."""
        lab = self.form.inputStatusLabel
        kind = self.input_kind()
        if kind == NORMAL_FORM:
            lab.setText("")
            lab.setVisible(False)
            return True
        lab.setVisible(True)
        try:
            M = motion_from_source(kind, self.source_texts_of_panel(kind))
        except ValueError as e:
            lab.setText(f"Invalid: {e}")
            lab.setStyleSheet("color: #c00000")
            return False
        lab.setText(f"{kind}: order m = {M.order}, class k = {M.klass}")
        lab.setStyleSheet("")
        return True

    def fill_families(self, current):
        """Families of the chosen (m, k), plus generic and custom."""
        m, k = self.form.orderSpin.value(), self.form.classSpin.value()
        names = [GENERIC, CUSTOM]
        for n in family_names():
            if n in (GENERIC, CUSTOM):
                continue
            try:
                if family_order_class(n) == (m, k):
                    names.insert(-1, n)
            except Exception:
                continue
        combo = self.form.familyCombo
        combo.blockSignals(True)
        combo.clear()
        combo.addItems(names)
        combo.setCurrentIndex(names.index(current) if current in names else 0)
        combo.blockSignals(False)

    def texts(self):
        return [e.text() for e in self.edits]

    def update_classification(self):
        lab = self.form.classificationLabel
        try:
            M = motion_from_texts(self.texts())
            text = f"order m = {M.order}, class k = {M.klass}"
            try:
                if [getattr(self.obj, p) for p in COEFFICIENT_PROPERTIES] == self.texts():
                    text = describe(self.obj.Proxy.classify(self.obj))
            except Exception:
                pass
            lab.setText(text)
            lab.setStyleSheet("")
            return True
        except ValueError as e:
            lab.setText(f"Invalid: {e}")
            lab.setStyleSheet("color: #c00000")
            return False

    # -- reactions -----------------------------------------------------------------
    @guarded("Changing order/class")
    def on_order_class(self, *_):
        if self._loading:
            return
        f = self.form
        m = f.orderSpin.value()
        f.classSpin.setMaximum(m // 2)
        k = f.classSpin.value()
        current = f.familyCombo.currentText()
        self.fill_families(current)
        family = f.familyCombo.currentText()
        if family == CUSTOM:
            family = GENERIC
        self.apply_recipe(family, m, k)

    @guarded("Changing the family")
    def on_family(self, *_):
        self.apply_recipe(self.form.familyCombo.currentText(), self.form.orderSpin.value(),
                          self.form.classSpin.value())

    def do_reject(self):
        self.push_timer.stop()
        self.source_timer.stop()

    @guarded("Changing the input")
    def on_input(self, *_):
        kind = self.input_kind()
        self.push_timer.stop()
        self.source_timer.stop()
        if kind == NORMAL_FORM:
            self.obj.Proxy.set_source(self.obj, NORMAL_FORM)
        else:
            # start from the motion on screen, written in the chosen form
            texts = source_texts(core_motion(self.obj), kind)
            self.obj.Proxy.set_source(self.obj, kind, texts)
            self.doc.recompute()
        self.reload()

    def reload(self):
        self._loading = True
        self.load_from_object()
        self._loading = False
        self.update_classification()

    @guarded("Editing the input")
    def on_source_text(self, *_):
        self.update_source_status()
        self.source_timer.start()

    @guarded("Editing the input")
    def push_source(self):
        """Hand the typed matrix / dual quaternion to the object (kept if invalid)."""
        self.source_timer.stop()
        kind = self.input_kind()
        if kind == NORMAL_FORM:
            return True
        ok = self.obj.Proxy.set_source(self.obj, kind, self.source_texts_of_panel(kind))
        if ok:
            self.doc.recompute()
            for e, p in zip(self.edits, COEFFICIENT_PROPERTIES):
                e.setText(getattr(self.obj, p))
            self._loading = True
            self.form.orderSpin.setValue(self.obj.Order)
            self.form.classSpin.setMaximum(max(self.obj.Order // 2, 0))
            self.form.classSpin.setValue(self.obj.Class)
            self._loading = False
            self.update_classification()
        self.update_source_status()
        return ok

    def apply_recipe(self, family, m, k):
        if family == CUSTOM:
            self.obj.Proxy.set_recipe(self.obj, CUSTOM)
            return
        ok = self.obj.Proxy.set_recipe(self.obj, family, m, k)
        if not ok:
            message(self.obj.Status, "warning")
        self.doc.recompute()
        self._loading = True
        self.load_from_object()
        self._loading = False
        self.update_classification()

    @guarded("Editing coefficients")
    def on_coefficients(self, *_):
        self.update_classification()
        self.push_timer.start()

    @guarded("Editing coefficients")
    def push_coefficients(self):
        self.push_timer.stop()
        for e, p in zip(self.edits, COEFFICIENT_PROPERTIES):
            if getattr(self.obj, p) != e.text():
                setattr(self.obj, p, e.text())
        self.doc.recompute()
        self._loading = True
        self.form.orderSpin.setValue(self.obj.Order)
        self.form.classSpin.setMaximum(max(self.obj.Order // 2, 0))
        self.form.classSpin.setValue(self.obj.Class)
        self.fill_families(self.obj.Family)
        self._loading = False
        self.update_classification()

    @guarded("Changing the range")
    def on_range(self, *_):
        if self._loading:
            return
        t0, t1 = self.form.tStartSpin.value(), self.form.tEndSpin.value()
        self.obj.TStart, self.obj.TEnd = t0, t1
        self.on_time(self.form.timeSlider.value())
        self.doc.recompute()

    @guarded("Moving the preview")
    def on_time(self, value):
        if self._loading:
            return
        t = t_from_slider(value, self.obj.TStart, self.obj.TEnd)
        self.obj.Time = t
        self.form.timeLabel.setText(f"t = {t:.4g}")

    # -- OK / Cancel -------------------------------------------------------------------
    def do_accept(self):
        if self.input_kind() != NORMAL_FORM:
            if not self.push_source():
                message(f"{self.form.inputStatusLabel.text()}; fix the "
                        f"{self.input_kind()} or press Cancel", "warning")
                return False
        else:
            self.push_coefficients()
        if not self.form.tStartSpin.value() < self.form.tEndSpin.value():
            message("the range needs t from < t to; fix the range or Cancel", "warning")
            return False
        return status_ok(self.obj, "Fix the coefficients or press Cancel")


class CommandNewMotion(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_NewMotion"),
                "MenuText": "New rational motion",
                "ToolTip": "Create a rational motion: choose order m and class k, then a "
                           "family or 'generic', and edit its coefficients (live preview)"}

    @guarded("New rational motion")
    def Activated(self):
        show_panel(lambda: MotionPanel(doc=FreeCAD.ActiveDocument))


COMMANDS = ["RationalMotion_NewMotion"]
FreeCADGui.addCommand("RationalMotion_NewMotion", CommandNewMotion())
