"""Helical Bewegfläche: the command, its task panel and the HelicalSweep view provider.

Select a profile (a sketch, an object with edges, or edges) and optionally a
datum line or straight edge as the axis, then run the command.  The panel
creates the HelicalSweep at once (one undo transaction) and rebuilds it when
the typing pauses: axis, pitch, turns or height, handedness, the tolerance of
the axial error (certified, MATH.md §7) and faces / shell / solid.  OK commits,
Cancel removes it.  Double-clicking a HelicalSweep opens the same panel.
"""
import FreeCAD
import FreeCADGui
from PySide import QtCore

from RationalMotion.app import make
from RationalMotion.app.preferences import preferences
from RationalMotion.app.recompute import STATUS_OK
from RationalMotion.app.helical_object import (AXIS_SOURCES, EXTENTS, HANDS, MODES,
                                               DEFAULT_TOLERANCE)
from RationalMotion.app.coefficients import parse_number
from .resources import icon_path
from .messages import guarded, message, status_ok
from .selection import split_selection
from .commands import DocumentCommand
from .task_panels import TaskPanel, show_panel
from .view_providers import EditableViewProvider
from .sweep_tool import profiles_from_selection

ICON = "RationalMotion_Helical"


class ViewProviderHelicalSweep(EditableViewProvider):
    """View provider of a HelicalSweep (saved files name this class)."""
    icon = ICON

    def __init__(self, vobj):
        super().__init__(vobj)
        try:                    # only for new objects: a restored file keeps its colours
            vobj.ShapeColor = (0.75, 0.62, 0.35)
        except Exception:
            pass

    def panel(self, obj):
        return lambda: HelicalPanel(obj)


make.VIEW_PROVIDERS["HelicalSweep"] = ViewProviderHelicalSweep


def split_axis_selection(others):
    """(profile SelectionEx entries, (obj, sub) of a selected axis or None)."""
    axis, rest = None, []
    for sel in others:
        o = sel.Object
        if o.TypeId in ("PartDesign::Line", "Part::DatumLine", "App::Line"):
            axis = (o, "")
            continue
        subs = [s for s in sel.SubElementNames if s.startswith("Edge")]
        if len(subs) == 1 and axis is None and rest and \
                type(o.Shape.getElement(subs[0]).Curve).__name__ in ("Line", "LineSegment"):
            axis = (o, subs[0])             # a straight edge after the profile: the axis
            continue
        rest.append(sel)
    return rest, axis


def new_helical_object(doc, profile, axis):
    kw = {}
    if axis is not None:
        kw["axis"] = axis
    return make.make_helical_sweep(doc, profile, pitch=1.0, turns=1.0,
                                   tolerance=DEFAULT_TOLERANCE,
                                   mode=preferences()["shape_mode"], **kw)


class HelicalPanel(TaskPanel):
    """Axis, pitch, turns / height, handedness, tolerance and output of one HelicalSweep."""
    ui_file = "helical.ui"

    def __init__(self, obj=None, doc=None, profile=None, axis=None):
        super().__init__(doc or (obj.Document if obj else None))
        obj = self.begin(obj, "helical Bewegfläche",
                         lambda: new_helical_object(self.doc, profile, axis))
        f = self.form
        f.axisCombo.addItems(AXIS_SOURCES)
        f.extentCombo.addItems(EXTENTS)
        f.handCombo.addItems(HANDS)
        f.modeCombo.addItems(MODES)
        self._loading = True
        self.load_from_object()
        self._loading = False
        self.timer = QtCore.QTimer()
        self.timer.setSingleShot(True)
        self.timer.setInterval(300)
        self.timer.timeout.connect(self.push)
        for w in (f.axisCombo, f.extentCombo, f.handCombo, f.modeCombo):
            w.activated.connect(self.on_change)
        for w in (f.pitchSpin, f.turnsSpin, f.heightSpin):
            w.valueChanged.connect(self.on_change)
        f.tolEdit.textEdited.connect(self.on_change)
        self.update_info()

    def load_from_object(self):
        f, o = self.form, self.obj
        f.axisCombo.setCurrentIndex(AXIS_SOURCES.index(o.AxisSource))
        f.pitchSpin.setValue(float(o.Pitch.Value))
        f.extentCombo.setCurrentIndex(EXTENTS.index(o.Extent))
        f.turnsSpin.setValue(float(o.Turns))
        f.heightSpin.setValue(float(o.Height.Value))
        f.handCombo.setCurrentIndex(HANDS.index(o.Handedness))
        f.tolEdit.setText(f"{o.Tolerance:g}")
        f.modeCombo.setCurrentIndex(MODES.index(o.Mode))
        names = []
        for item in o.Profile:
            ob, subs = (item[0], item[1]) if isinstance(item, (tuple, list)) else (item, ())
            subs = [s for s in ([subs] if isinstance(subs, str) else subs) if s]
            names.append(ob.Label + (f" ({', '.join(subs)})" if subs else ""))
        f.profileLabel.setText("Profile: " + "; ".join(names))
        self.show_extent()

    def show_extent(self):
        f = self.form
        turns = f.extentCombo.currentText() == "turns"
        f.turnsSpin.setEnabled(turns)
        f.heightSpin.setEnabled(not turns)

    def update_info(self):
        lab = self.form.infoLabel
        if self.obj.Status == STATUS_OK:
            lab.setText(self.obj.Info)
            lab.setStyleSheet("")
        else:
            lab.setText(self.obj.Status)
            lab.setStyleSheet("color: #c00000")

    @guarded("Helical Bewegfläche")
    def on_change(self, *_):
        if self._loading:
            return
        self.show_extent()
        self.timer.start()

    @guarded("Helical Bewegfläche")
    def push(self):
        """Write the widgets into the object and rebuild it (False if the input is bad)."""
        self.timer.stop()
        f, o = self.form, self.obj
        try:
            tol = float(parse_number(f.tolEdit.text(), "Tolerance"))
        except ValueError as e:
            self.form.infoLabel.setText(f"Invalid: {e}")
            self.form.infoLabel.setStyleSheet("color: #c00000")
            return False
        o.AxisSource = f.axisCombo.currentText()
        o.Pitch = f.pitchSpin.value()
        o.Extent = f.extentCombo.currentText()
        o.Turns = f.turnsSpin.value()
        o.Height = f.heightSpin.value()
        o.Handedness = f.handCombo.currentText()
        o.Tolerance = tol
        o.Mode = f.modeCombo.currentText()
        self.doc.recompute()
        self.update_info()
        return o.Status == STATUS_OK

    def do_reject(self):
        self.timer.stop()

    def do_accept(self):
        if self.push() is False and self.obj.Status == STATUS_OK:
            message(f"{self.form.infoLabel.text()}; fix it or press Cancel", "warning")
            return False
        return status_ok(self.obj, "Fix the inputs or press Cancel")


class CommandHelical(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path(ICON),
                "MenuText": "Helical Bewegfläche",
                "ToolTip": "Sweep the selected profile (sketch, edges) by a screw motion: "
                           "threads and springs with a certified axial error; optionally "
                           "select a datum line or straight edge as the axis"}

    @guarded("Helical Bewegfläche")
    def Activated(self):
        _, others = split_selection()
        rest, axis = split_axis_selection(others)
        profiles, rejected = profiles_from_selection(rest)
        if rejected:
            message("ignored in the selection: " + "; ".join(rejected), "warning")
        if not profiles:
            message("select a profile first: a sketch, a wire or edges (and optionally "
                    "a datum line or straight edge as the axis)", "warning")
            return
        obj, subs = profiles[0]
        profile = (obj, subs) if subs else obj
        show_panel(lambda: HelicalPanel(doc=FreeCAD.ActiveDocument, profile=profile,
                                        axis=axis))


COMMANDS = ["RationalMotion_Helical"]
FreeCADGui.addCommand("RationalMotion_Helical", CommandHelical())
