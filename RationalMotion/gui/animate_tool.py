"""Animate: move a selected object's Placement along a rational motion.

The object's shape is carried rigidly: at parameter t its placement is
``F . B(t) . F^-1 . P0`` (``P0`` its placement when the panel opened, ``F`` the
motion's fixed frame), so a profile animated this way runs exactly over its
Bewegfläche.  A slider, play/pause, loop and a speed in t per second.  OK keeps
the current placement (one undo step), Cancel puts the object back.
"""
import time

import FreeCAD
import FreeCADGui
from PySide import QtCore

from RationalMotion.app.motion_object import world_pose
from .resources import icon_path
from .messages import guarded, message
from .selection import split_selection, require_motions
from .motion_choosers import fill_motion_combo, slider_from_t, combo_motion, t_from_slider
from .commands import DocumentCommand
from .task_panels import TaskPanel, show_panel

STEPS = 1000


class AnimatePanel(TaskPanel):
    ui_file = "animate.ui"
    transaction_name = "Animate"

    def __init__(self, objects, motion=None, doc=None):
        super().__init__(doc)
        self.objects = objects
        self.start = [o.Placement for o in objects]
        f = self.form
        fill_motion_combo(f.motionCombo, self.doc, motion)
        f.objectLabel.setText("Object: " + ", ".join(o.Label for o in objects))
        m = self.motion()
        self.t = m.Time if m is not None else 0.0
        if m is not None:
            f.speedSpin.setValue(max(0.001, (m.TEnd - m.TStart) / 4.0))
            f.timeSlider.setValue(slider_from_t(self.t, m.TStart, m.TEnd, STEPS))
        self.timer = QtCore.QTimer()
        self.timer.setInterval(40)
        self.timer.timeout.connect(self.tick)
        self._last = None
        self.open_transaction()
        f.timeSlider.valueChanged.connect(self.on_slider)
        f.playButton.toggled.connect(self.on_play)
        f.motionCombo.currentIndexChanged.connect(lambda *_: self.on_slider(
            f.timeSlider.value()))
        self.set_t(self.t)

    def motion(self):
        return combo_motion(self.form.motionCombo, self.doc)

    def set_t(self, t):
        """Place every object at parameter t (silently skipped for an invalid motion)."""
        m = self.motion()
        if m is None:
            return False
        try:
            pose = world_pose(m, t)
        except ValueError as e:
            self.form.timeLabel.setText(f"Invalid motion: {e}")
            self.timer.stop()
            return False
        self.t = t
        for obj, p0 in zip(self.objects, self.start):
            obj.Placement = pose.multiply(p0)
        m.Time = t
        self.form.timeLabel.setText(f"t = {t:.4g}")
        return True

    @guarded("Animate")
    def on_slider(self, value):
        m = self.motion()
        if m is not None:
            self.set_t(t_from_slider(value, m.TStart, m.TEnd, STEPS))

    @guarded("Animate")
    def on_play(self, playing):
        self.form.playButton.setText("Pause" if playing else "Play")
        if playing:
            self._last = time.monotonic()
            self.timer.start()
        else:
            self.timer.stop()

    @guarded("Animate")
    def tick(self):
        m = self.motion()
        if m is None:
            self.form.playButton.setChecked(False)
            return
        now = time.monotonic()
        dt, self._last = now - (self._last or now), now
        t = self.t + self.form.speedSpin.value() * dt
        if t > m.TEnd:
            if self.form.loopCheck.isChecked():
                t = m.TStart + (t - m.TEnd) % (m.TEnd - m.TStart)
            else:
                t = m.TEnd
                self.form.playButton.setChecked(False)
        slider = self.form.timeSlider
        slider.blockSignals(True)
        slider.setValue(slider_from_t(t, m.TStart, m.TEnd, STEPS))
        slider.blockSignals(False)
        self.set_t(t)
        FreeCADGui.updateGui()

    def do_accept(self):
        self.timer.stop()
        return True

    def do_reject(self):
        self.timer.stop()
        for obj, p0 in zip(self.objects, self.start):
            obj.Placement = p0


class CommandAnimate(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_Animate"),
                "MenuText": "Animate",
                "ToolTip": "Move the selected object's placement along a rational motion "
                           "(slider, play/pause, speed)"}

    @guarded("Animate")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        motions, others = split_selection()
        objects = []
        for sel in others:
            obj = sel.Object
            if "Placement" in obj.PropertiesList and obj not in objects:
                objects.append(obj)
        if not objects:
            message("select the object to animate (anything with a Placement) and "
                    "optionally the Motion", "warning")
            return
        if not motions and not require_motions(doc):
            return
        show_panel(lambda: AnimatePanel(objects, motions[0] if motions else None, doc))


COMMANDS = ["RationalMotion_Animate"]
FreeCADGui.addCommand("RationalMotion_Animate", CommandAnimate())
