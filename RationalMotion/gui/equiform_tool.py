"""Pole plans of equiform motions (issue 6): two commands, their task panels, view providers.

* ``RationalMotion_EquiformMotion``: a task panel for the coefficients of
  ``a(t)``, ``b(t)`` (and the denominator ``d(t)``) of ``z = (a z' + b)/d``,
  complex numbers allowed, with the pole ``p`` (2.2) and the spiral constant
  ``c = a'/a`` (2.3) shown live at a chosen ``t``, and clear errors.
* ``RationalMotion_PolePlan``: pick 1..8 EquiformMotion objects (the selected
  ones, else all of the document), move the time ``T`` with a slider, switch
  circles, Apollonius circles and target lines on and off, and play the plan
  over ``[TStart, TEnd]`` (play/pause, loop, speed; a QTimer).

Both panels create their object at once, inside one undo transaction, so the
3D view follows every edit; OK commits, Cancel removes a new object again (or
restores an edited one).  Double-clicking an object opens its panel.

The PolePlan view provider draws the Part shape (circles blue, Apollonius
circles green, target lines orange) and, on top, coin markers and labels
(SoText2) at the points: relative poles ``Pab`` red, target points ``sabc``
violet, four-poles ``Vabcd`` black.
"""
import time

import FreeCAD

from RationalMotion.app import make
from RationalMotion.app.recompute import STATUS_OK
from RationalMotion.app.equiform_objects import (MAX_MOTIONS, COEFFICIENT_PROPERTIES,
                                                 instant_state, is_equiform_motion,
                                                 make_equiform_motion, make_pole_plan,
                                                 motion_from_texts)

if FreeCAD.GuiUp:
    import FreeCADGui
    from PySide import QtCore, QtGui
    from .resources import icon_path
    from .messages import guarded, status_ok, message
    from .motion_choosers import slider_from_t, t_from_slider
    from .commands import DocumentCommand
    from .task_panels import TaskPanel, show_panel
    from .view_providers import EditableViewProvider
    _TaskPanel, _ViewProvider, _guarded = (TaskPanel, EditableViewProvider,
                                           guarded)
else:                       # importable headless (nothing is registered then)
    _TaskPanel = _ViewProvider = object

    def _guarded(where):
        return lambda fn: fn

COMMANDS = ["RationalMotion_EquiformMotion", "RationalMotion_PolePlan"]
STEPS = 1000                # slider resolution

# colours (r, g, b) of the plan elements, by the first letter of their label
COLOURS = {"P": (0.80, 0.08, 0.08),      # relative poles
           "s": (0.45, 0.15, 0.70),      # target points
           "V": (0.05, 0.05, 0.05),      # four-poles
           "Q": (0.15, 0.35, 0.85),      # three-pole circles
           "R": (0.10, 0.60, 0.25),      # Apollonius circles
           "L": (0.95, 0.55, 0.05),      # target lines
           "q": (0.85, 0.10, 0.60),      # q points (opposite velocities)
           "S": (0.35, 0.35, 0.35)}      # spirals of the substitute motions (Sp1, ...)
EDGE_PROPS = {"Shape", "EdgeLabels", "Labels", "LabelPoints", "DrawnExtent"}


def equiform_motions_in(doc):
    return [o for o in (doc.Objects if doc else []) if is_equiform_motion(o)]


def selected_equiform_motions():
    return [s.Object for s in FreeCADGui.Selection.getSelectionEx()
            if is_equiform_motion(s.Object)]


def _alive(obj):
    try:
        return obj is not None and obj.Document is not None
    except Exception:           # deleted
        return False


def _red(label, text, error):
    label.setText(text)
    label.setStyleSheet("color: #c00000" if error else "")


# ---------------------------------------------------------------------------
# view providers
class ViewProviderEquiformMotion(_ViewProvider):
    """View provider of an EquiformMotion (no geometry; saved files name this class)."""
    icon = "RationalMotion_EquiformMotion"

    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        self.root = coin.SoSeparator()
        vobj.addDisplayMode(self.root, "Default")

    def getDisplayModes(self, vobj):
        return ["Default"]

    def getDefaultDisplayMode(self):
        return "Default"

    def setDisplayMode(self, mode):
        return mode

    def panel(self, obj):
        return EquiformMotionPanel(obj)


class ViewProviderPolePlan(_ViewProvider):
    """Part shape plus labelled point markers (saved files name this class)."""
    icon = "RationalMotion_PolePlan"
    _pending = False

    def __init__(self, vobj):
        super().__init__(vobj)
        try:                            # defaults of a new plan (a reopened file keeps its own)
            vobj.LineWidth = 2.0
            vobj.PointSize = 1.0        # the Part vertices hide under the markers
        except Exception:
            pass

    def attach(self, vobj):
        from pivy import coin
        super().attach(vobj)
        self.add_properties(vobj)
        self.switch = coin.SoSwitch()
        self.labels = coin.SoSeparator()
        pick = coin.SoPickStyle()
        pick.style = coin.SoPickStyle.UNPICKABLE
        self.labels.addChild(pick)
        self.font = coin.SoFont()
        self.font.name = "sans"
        self.labels.addChild(self.font)
        self.content = coin.SoSeparator()
        self.labels.addChild(self.content)
        self.switch.addChild(self.labels)
        vobj.RootNode.addChild(self.switch)
        self.schedule_redraw()

    @staticmethod
    def add_properties(vobj):
        """View properties, added when missing (so older files gain them)."""
        if "ShowLabels" not in vobj.PropertiesList:
            vobj.addProperty("App::PropertyBool", "ShowLabels", "Pole plan",
                             "Show the labels P, s, V of the points")
            vobj.ShowLabels = True
        if "LabelSize" not in vobj.PropertiesList:
            vobj.addProperty("App::PropertyFloat", "LabelSize", "Pole plan",
                             "Font size of the labels (points)")
            vobj.LabelSize = 16.0

    def updateData(self, obj, prop):
        if prop in EDGE_PROPS:
            self.schedule_redraw()

    def onChanged(self, vobj, prop):
        if prop in ("Visibility", "ShowLabels", "LabelSize"):
            self.schedule_redraw()

    def schedule_redraw(self):
        # a recompute sets several properties in a row: draw once afterwards
        if not self._pending:
            self._pending = True
            QtCore.QTimer.singleShot(0, self.redraw)

    def redraw(self):
        self._pending = False
        obj = getattr(self, "Object", None)
        if not _alive(obj) or not hasattr(self, "switch"):
            return
        vobj = obj.ViewObject
        try:
            self._draw_labels(obj, vobj)
            self._colour_edges(obj, vobj)
        except Exception:               # drawing must never raise into FreeCAD
            FreeCAD.Console.PrintLog("RationalMotion: pole plan labels not drawn\n")

    def _draw_labels(self, obj, vobj):
        from pivy import coin
        show = bool(vobj.Visibility) and bool(getattr(vobj, "ShowLabels", True))
        self.switch.whichChild = 0 if show else -1
        self.font.size = float(getattr(vobj, "LabelSize", 14.0) or 14.0)
        self.content.removeAllChildren()
        offset = 0.012 * (obj.DrawnExtent or 1.0)
        groups = {}
        for label, v in zip(obj.Labels, obj.LabelPoints):
            groups.setdefault(label[0], []).append((label, v))
        for kind, items in groups.items():
            sep = coin.SoSeparator()
            colour = coin.SoBaseColor()
            colour.rgb = COLOURS.get(kind, (0, 0, 0))
            sep.addChild(colour)
            coords = coin.SoCoordinate3()
            coords.point.setValues(0, len(items), [(v.x, v.y, v.z) for _, v in items])
            sep.addChild(coords)
            markers = coin.SoMarkerSet()
            markers.markerIndex = _marker_index(kind)
            sep.addChild(markers)
            for label, v in items:
                tsep = coin.SoSeparator()
                tr = coin.SoTranslation()
                tr.translation = (v.x + offset, v.y + offset, v.z)
                text = coin.SoText2()
                text.string = label
                tsep.addChild(tr)
                tsep.addChild(text)
                sep.addChild(tsep)
            self.content.addChild(sep)

    @staticmethod
    def _colour_edges(obj, vobj):
        labels = list(obj.EdgeLabels)
        if len(labels) != len(obj.Shape.Edges) or not labels:
            return
        colours = [COLOURS.get(lab[0], (0.1, 0.1, 0.1)) + (0.0,) for lab in labels]
        if list(vobj.LineColorArray) != colours:
            vobj.LineColorArray = colours

    def panel(self, obj):
        return PolePlanPanel(obj)


def _marker_index(kind):
    from pivy import coin
    name, size = {"P": ("CIRCLE_FILLED", 9), "s": ("SQUARE_FILLED", 7),
                  "V": ("DIAMOND_FILLED", 9)}.get(kind, ("CIRCLE_FILLED", 7))
    try:
        return FreeCADGui.getMarkerIndex(name, size)
    except Exception:
        return coin.SoMarkerSet.CIRCLE_FILLED_7_7


if FreeCAD.GuiUp:
    make.VIEW_PROVIDERS["EquiformMotion"] = ViewProviderEquiformMotion
    make.VIEW_PROVIDERS["PolePlan"] = ViewProviderPolePlan


# ---------------------------------------------------------------------------
# task panel: one equiform motion
class EquiformMotionPanel(_TaskPanel):
    """Coefficients of a(t), b(t), d(t); the pole and spiral constant at t, live."""
    ui_file = "equiform_motion.ui"

    def __init__(self, obj=None, doc=None):
        super().__init__(doc or (obj.Document if obj else None))
        obj = self.begin(obj, "equiform motion",
                         lambda: make_equiform_motion(self.doc, "1, 1j", "0, 1"))
        f = self.form
        self.edits = [f.aEdit, f.bEdit, f.dEdit]
        for e, p in zip(self.edits, COEFFICIENT_PROPERTIES):
            e.setText(getattr(obj, p))
            e.textEdited.connect(self.on_coefficients)
        f.timeSpin.setValue(obj.Time)
        f.timeSpin.valueChanged.connect(self.on_time)
        self.update_state()

    def texts(self):
        return [e.text() for e in self.edits]

    def update_state(self):
        """Pole, spiral constant and status from the texts in the panel; True if valid."""
        f = self.form
        try:
            motion = motion_from_texts(*self.texts())
        except ValueError as e:
            _red(f.statusLabel, f"Invalid: {e}", True)
            f.poleLabel.setText("-")
            f.spiralLabel.setText("-")
            return False
        pole, c = instant_state(motion, f.timeSpin.value())
        undefined = pole.startswith("undefined")
        f.poleLabel.setText(pole if not undefined else "at infinity")
        f.spiralLabel.setText(c if not undefined else "-")
        _red(f.statusLabel, f"OK; {pole}" if undefined else "OK", undefined)
        return True

    @_guarded("Editing the equiform motion")
    def on_coefficients(self, *_):
        for e, p in zip(self.edits, COEFFICIENT_PROPERTIES):
            if getattr(self.obj, p) != e.text():
                setattr(self.obj, p, e.text())
        self.doc.recompute()
        self.update_state()

    @_guarded("Changing t")
    def on_time(self, value):
        self.obj.Time = float(value)
        self.doc.recompute()
        self.update_state()

    def do_accept(self):
        self.on_coefficients()
        return status_ok(self.obj, "Fix the coefficients or press Cancel")


class CommandEquiformMotion(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_EquiformMotion"),
                "MenuText": "Equiform motion",
                "ToolTip": "Create a planar similarity motion z = a(t) z' + b(t): type the "
                           "coefficients of a and b (complex numbers allowed); the pole and "
                           "the spiral constant are shown live"}

    @_guarded("Equiform motion")
    def Activated(self):
        show_panel(EquiformMotionPanel(doc=FreeCAD.ActiveDocument))


# ---------------------------------------------------------------------------
# task panel: the pole plan
class PolePlanPanel(_TaskPanel):
    """Systems, time T (slider, animation), display toggles and the plan as text."""
    ui_file = "pole_plan.ui"

    def __init__(self, obj=None, doc=None, motions=None):
        super().__init__(doc or (obj.Document if obj else None))

        def make_new():
            chosen = list(motions) if motions else equiform_motions_in(self.doc)[:MAX_MOTIONS]
            return make_pole_plan(self.doc, chosen, t=0.0)
        obj = self.begin(obj, "pole plan", make_new)
        self._loading = True
        f = self.form
        self.fill_list()
        f.tStartSpin.setValue(obj.TStart)
        f.tEndSpin.setValue(obj.TEnd)
        f.timeSpin.setValue(obj.Time)
        f.timeSlider.setValue(slider_from_t(obj.Time, obj.TStart, obj.TEnd, STEPS))
        f.circlesCheck.setChecked(obj.ShowCircles)
        f.apolloniusCheck.setChecked(obj.ShowApollonius)
        f.targetLinesCheck.setChecked(obj.ShowTargetLines)
        f.extentSpin.setValue(obj.Extent)
        self._add_extra_toggles(obj)
        f.speedSpin.setValue(max(0.001, (obj.TEnd - obj.TStart) / 4.0))
        self._loading = False
        self.timer = QtCore.QTimer()
        self.timer.setInterval(40)
        self.timer.timeout.connect(self.tick)
        self._last = None
        f.motionList.itemChanged.connect(self.on_systems)
        f.timeSlider.valueChanged.connect(self.on_slider)
        f.timeSpin.valueChanged.connect(self.on_time_spin)
        f.tStartSpin.valueChanged.connect(self.on_range)
        f.tEndSpin.valueChanged.connect(self.on_range)
        for w in (f.circlesCheck, f.apolloniusCheck, f.targetLinesCheck, f.qPointsCheck,
                  f.spiralsCheck):
            w.toggled.connect(self.on_display)
        f.extentSpin.valueChanged.connect(self.on_display)
        f.playButton.toggled.connect(self.on_play)
        self.update_result()

    def _add_extra_toggles(self, obj):
        """Check boxes for the seed 002 extras, added below the other display toggles."""
        f = self.form
        f.qPointsCheck = QtGui.QCheckBox("q points (opposite velocities)")
        f.qPointsCheck.setToolTip("Draw the points qab, the second intersections of Q0ab and "
                                  "Rab, where the two velocities are opposite")
        f.spiralsCheck = QtGui.QCheckBox("Spirals of the substitute motions (2.4)")
        f.spiralsCheck.setToolTip("Draw the logarithmic spiral of each system's substitute "
                                  "spiral motion through the object's SpiralPoint")
        grid = f.apolloniusCheck.parentWidget().layout()
        for w in (f.qPointsCheck, f.spiralsCheck):
            if isinstance(grid, QtGui.QGridLayout):
                grid.addWidget(w, grid.rowCount(), 0, 1, 2)
            else:
                grid.addWidget(w)
        f.qPointsCheck.setChecked(bool(getattr(obj, "ShowQPoints", False)))
        f.spiralsCheck.setChecked(bool(getattr(obj, "ShowSpirals", False)))

    # -- systems -----------------------------------------------------------------
    def fill_list(self):
        """All EquiformMotions of the document, the linked ones first and ticked."""
        lst = self.form.motionList
        lst.blockSignals(True)
        lst.clear()
        linked = [m for m in self.obj.Motions if is_equiform_motion(m)]
        others = [m for m in equiform_motions_in(self.doc) if m not in linked]
        icon = QtGui.QIcon(icon_path("RationalMotion_EquiformMotion"))
        for m in linked + others:
            item = QtGui.QListWidgetItem(icon, m.Label)
            item.setData(QtCore.Qt.UserRole, m.Name)
            item.setFlags(item.flags() | QtCore.Qt.ItemIsUserCheckable)
            item.setCheckState(QtCore.Qt.Checked if m in linked else QtCore.Qt.Unchecked)
            lst.addItem(item)
        lst.blockSignals(False)

    def checked_motions(self):
        lst = self.form.motionList
        out = []
        for i in range(lst.count()):
            item = lst.item(i)
            if item.checkState() == QtCore.Qt.Checked:
                m = self.doc.getObject(item.data(QtCore.Qt.UserRole))
                if m is not None:
                    out.append(m)
        return out

    def set_checked(self, motions):
        """Tick exactly ``motions`` (for macros and tests); updates the plan."""
        names = {m.Name for m in motions}
        lst = self.form.motionList
        lst.blockSignals(True)
        for i in range(lst.count()):
            item = lst.item(i)
            item.setCheckState(QtCore.Qt.Checked if item.data(QtCore.Qt.UserRole) in names
                               else QtCore.Qt.Unchecked)
        lst.blockSignals(False)
        self.on_systems()

    @_guarded("Choosing the systems")
    def on_systems(self, *_):
        motions = self.checked_motions()
        if list(self.obj.Motions) != motions:
            self.obj.Motions = motions
        self.doc.recompute()
        self.update_result()

    # -- time ----------------------------------------------------------------------
    def set_t(self, t, from_slider=False):
        f = self.form
        self.obj.Time = float(t)
        self.doc.recompute()
        f.timeSpin.blockSignals(True)
        f.timeSpin.setValue(t)
        f.timeSpin.blockSignals(False)
        if not from_slider:
            f.timeSlider.blockSignals(True)
            f.timeSlider.setValue(slider_from_t(t, self.obj.TStart, self.obj.TEnd,
                                                STEPS))
            f.timeSlider.blockSignals(False)
        self.update_result()

    @_guarded("Moving T")
    def on_slider(self, value):
        if not self._loading:
            self.set_t(t_from_slider(value, self.obj.TStart, self.obj.TEnd, STEPS),
                       from_slider=True)

    @_guarded("Setting T")
    def on_time_spin(self, value):
        if not self._loading:
            self.set_t(float(value))

    @_guarded("Changing the time range")
    def on_range(self, *_):
        if self._loading:
            return
        self.obj.TStart, self.obj.TEnd = self.form.tStartSpin.value(), self.form.tEndSpin.value()
        self.doc.recompute()
        self.update_result()

    @_guarded("Play")
    def on_play(self, playing):
        self.form.playButton.setText("Pause" if playing else "Play")
        if playing:
            self._last = time.monotonic()
            self.timer.start()
        else:
            self.timer.stop()

    @_guarded("Animating the pole plan")
    def tick(self):
        if not _alive(self.obj):
            self.form.playButton.setChecked(False)
            return
        t0, t1 = self.obj.TStart, self.obj.TEnd
        if not t0 < t1:
            self.form.playButton.setChecked(False)
            return
        now = time.monotonic()
        dt, self._last = now - (self._last or now), now
        t = self.obj.Time + self.form.speedSpin.value() * dt
        if t > t1:
            if self.form.loopCheck.isChecked():
                t = t0 + (t - t1) % (t1 - t0)
            else:
                t = t1
                self.form.playButton.setChecked(False)
        if t < t0:
            t = t0
        self.set_t(t)

    # -- display ---------------------------------------------------------------------
    @_guarded("Changing the display")
    def on_display(self, *_):
        if self._loading:
            return
        f, o = self.form, self.obj
        o.ShowCircles = f.circlesCheck.isChecked()
        o.ShowApollonius = f.apolloniusCheck.isChecked()
        o.ShowTargetLines = f.targetLinesCheck.isChecked()
        if "ShowQPoints" in o.PropertiesList:
            o.ShowQPoints = f.qPointsCheck.isChecked()
            o.ShowSpirals = f.spiralsCheck.isChecked()
        o.Extent = f.extentSpin.value()
        self.doc.recompute()
        self.update_result()

    def update_result(self):
        f, o = self.form, self.obj
        n = len(self.checked_motions())
        too_many = n > MAX_MOTIONS
        text = f"{n} of at most {MAX_MOTIONS} motions ({n + 1} systems with the fixed frame)"
        if too_many:
            text += f": remove {n - MAX_MOTIONS}"
        _red(f.countLabel, text, too_many or n == 0)
        ok = o.Status == STATUS_OK
        _red(f.statusLabel, o.Status, not ok)
        if ok:
            f.violationLabel.setText(f"n = {o.Systems} systems at T = {o.Time:.4g}; check of "
                                     f"Satz 1 and 2: max violation {o.MaxViolation:.3g}")
            f.elementsText.setPlainText("\n".join(o.Elements))
        else:
            f.violationLabel.setText("-")

    # -- OK / Cancel -------------------------------------------------------------------
    def do_accept(self):
        self.timer.stop()
        return status_ok(self.obj, "Fix it or press Cancel")

    def do_reject(self):
        self.timer.stop()


class CommandPolePlan(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_PolePlan"),
                "MenuText": "Pole plan",
                "ToolTip": "The pole plan of up to 8 equiform motions at time T: relative "
                           "poles, three-pole circles, Apollonius circles, target points, "
                           "four-poles and lines (Wunderlich); select the motions first"}

    @_guarded("Pole plan")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        chosen = selected_equiform_motions()
        if not chosen and not equiform_motions_in(doc):
            message("there is no equiform motion in this document; create one with "
                    "'Equiform motion' first", "warning")
            return
        if len(chosen) > MAX_MOTIONS:
            message(f"{len(chosen)} equiform motions are selected, but a pole plan "
                    f"takes at most {MAX_MOTIONS}; the plan stays invalid until you "
                    f"untick {len(chosen) - MAX_MOTIONS} of them", "warning")
        show_panel(PolePlanPanel(doc=doc, motions=chosen))


if FreeCAD.GuiUp:
    FreeCADGui.addCommand("RationalMotion_EquiformMotion", CommandEquiformMotion())
    FreeCADGui.addCommand("RationalMotion_PolePlan", CommandPolePlan())
