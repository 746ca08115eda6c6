"""Envelopes of kinematic chains and their evolutoids (issue 5): commands, task panels, views.

* ``RationalMotion_ChainEnvelope``: a task panel with the link table
  (length, rate, phase in degrees; rates like 1/3 or -1 stay exact), the
  offset of the line T and the range of its angle phi; the degree of the
  exact rational curve, the period, the similar-evolutoid angles and any
  error are shown live.
* ``RationalMotion_Evolutoid``: the evolutoid of the selected ChainEnvelope,
  Evolutoid or planar edge, with beta (degrees) and the number of iterations;
  the panel says whether the result is exact or approximated (and to what
  tolerance).
* ``RationalMotion_AnimateChain``: turns the line T of a ChainEnvelope: the
  link vectors as a polyline from the fixed pivot, the line T through the
  chain's end point (offset along the normal), the point where T touches the
  envelope and, optionally, the envelope drawn so far.  Slider, play/pause,
  loop and a speed in degrees per second (a QTimer).  Everything is drawn
  with coin nodes added to the 3D view and removed when the panel closes:
  the document is never changed.

The creating panels make their object at once, inside one undo transaction,
so the 3D view follows every edit; OK commits, Cancel removes a new object
again (or restores an edited one).  Double-clicking an object opens its panel.
"""
import math
import re
import time

import FreeCAD

from RationalMotion.app import make
from RationalMotion.app.recompute import STATUS_OK
from RationalMotion.app.links import container_placement
from RationalMotion.app.chain_objects import (core_chain, is_chain_envelope, is_evolutoid,
                                              make_chain_envelope, make_evolutoid,
                                              phi_interval, source_link)

if FreeCAD.GuiUp:
    import FreeCADGui
    from PySide import QtCore, QtGui
    from .resources import icon_path
    from .messages import guarded, status_ok, message
    from .motion_choosers import slider_from_t, t_from_slider
    from .commands import DocumentCommand
    from .task_panels import TaskPanel, show_panel
    from .view_providers import EditableViewProvider
    _TaskPanel, _ViewProvider, _guarded = TaskPanel, EditableViewProvider, guarded
else:                       # importable headless (nothing is registered then)
    _TaskPanel = _ViewProvider = object

    def _guarded(where):
        return lambda fn: fn

COMMANDS = ["RationalMotion_ChainEnvelope", "RationalMotion_Evolutoid",
            "RationalMotion_AnimateChain"]
STEPS = 1000                # slider resolution
TRACE_SAMPLES = 720         # points of the traced envelope over the whole range

ENVELOPE_COLOUR = (0.12, 0.31, 0.66)
EVOLUTOID_COLOUR = (0.80, 0.08, 0.08)
LINK_COLOUR = (0.18, 0.55, 0.23)
LINE_COLOUR = (0.94, 0.55, 0.05)
TRACE_COLOUR = (0.30, 0.55, 0.95)
DEFAULT_NEW_LINK = ("1/4", "3", "0")


def chain_envelopes_in(doc):
    return [o for o in (doc.Objects if doc else []) if is_chain_envelope(o)]


def _alive(obj):
    try:
        return obj is not None and obj.Document is not None and obj.Name is not None
    except Exception:           # deleted
        return False


def _doc_alive(doc):
    """False once the document was closed (its Python object then raises on access)."""
    try:
        return doc is not None and FreeCAD.listDocuments().get(doc.Name) is doc
    except Exception:
        return False


class _DocumentPanel(_TaskPanel):
    """A creating/editing panel that survives the closing of its document under it."""

    def accept(self):
        if not _doc_alive(self.doc):
            return self._forget()
        return super().accept()

    def reject(self):
        if not _doc_alive(self.doc):
            return self._forget()
        return super().reject()

    def _forget(self):
        self._open = False              # the transaction went with the document
        self.close()
        return True


def _red(label, text, error):
    label.setText(text)
    label.setStyleSheet("color: #c00000" if error else "")


def split_link(line):
    """The three cells of a link line (fewer or more values: padded / kept in the last)."""
    text = str(line).split("#", 1)[0]
    parts = [p.strip() for p in re.split(r"[,;]", text, maxsplit=2)]
    return (parts + ["", "", ""])[:3]


# ---------------------------------------------------------------------------
# view providers
class _ViewProviderCurve(_ViewProvider):
    colour = ENVELOPE_COLOUR

    def __init__(self, vobj):
        super().__init__(vobj)
        try:                            # defaults of a new object (a reopened file keeps its own)
            vobj.LineWidth = 2.5
            vobj.LineColor = self.colour
            vobj.PointColor = self.colour
            vobj.PointSize = 6.0
        except Exception:
            pass


class ViewProviderChainEnvelope(_ViewProviderCurve):
    """The exact envelope edge, blue (saved files name this class: never rename it)."""
    icon = "RationalMotion_ChainEnvelope"
    colour = ENVELOPE_COLOUR

    def panel(self, obj):
        return ChainEnvelopePanel(obj)


class ViewProviderEvolutoid(_ViewProviderCurve):
    """The evolutoid edge (or point), red (saved files name this class: never rename it)."""
    icon = "RationalMotion_Evolutoid"
    colour = EVOLUTOID_COLOUR

    def panel(self, obj):
        return EvolutoidPanel(obj)


if FreeCAD.GuiUp:
    make.VIEW_PROVIDERS["ChainEnvelope"] = ViewProviderChainEnvelope
    make.VIEW_PROVIDERS["Evolutoid"] = ViewProviderEvolutoid


# ---------------------------------------------------------------------------
# task panel: the chain envelope
class ChainEnvelopePanel(_DocumentPanel):
    """The link table, offset and phi range; degree, period, status live."""
    ui_file = "chain_envelope.ui"

    def __init__(self, obj=None, doc=None):
        super().__init__(doc or (obj.Document if obj else None))
        obj = self.begin(obj, "chain envelope",
                         lambda: make_chain_envelope(self.doc, [(1, -1, 0)]))
        self._loading = True
        f = self.form
        t = f.linkTable
        t.horizontalHeader().setSectionResizeMode(QtGui.QHeaderView.Stretch)
        self.set_links(list(obj.Links), update=False)
        f.offsetSpin.setValue(obj.Offset)
        f.wholeCheck.setChecked(obj.WholeCurve)
        f.phiStartSpin.setValue(obj.PhiStart)
        f.phiEndSpin.setValue(obj.PhiEnd)
        self._loading = False
        t.itemChanged.connect(self.on_links)
        f.addButton.clicked.connect(self.on_add)
        f.removeButton.clicked.connect(self.on_remove)
        f.offsetSpin.valueChanged.connect(self.on_range)
        f.wholeCheck.toggled.connect(self.on_range)
        f.phiStartSpin.valueChanged.connect(self.on_range)
        f.phiEndSpin.valueChanged.connect(self.on_range)
        self.update_state()

    # -- the table ----------------------------------------------------------------
    def set_links(self, lines, update=True):
        """Fill the table with link lines ``"length, rate, phase"`` (macros, tests)."""
        t = self.form.linkTable
        t.blockSignals(True)
        t.setRowCount(0)
        for line in lines:
            if not str(line).split("#", 1)[0].strip():
                continue
            row = t.rowCount()
            t.insertRow(row)
            for col, text in enumerate(split_link(line)):
                t.setItem(row, col, QtGui.QTableWidgetItem(text))
        t.blockSignals(False)
        if update:
            self.on_links()

    def table_lines(self):
        """The rows as link lines; empty rows are skipped."""
        t = self.form.linkTable
        out = []
        for row in range(t.rowCount()):
            cells = [(t.item(row, c).text().strip() if t.item(row, c) is not None else "")
                     for c in range(3)]
            if any(cells):
                out.append(", ".join(cells))
        return out

    @_guarded("Editing the links")
    def on_links(self, *_):
        if self._loading or not _doc_alive(self.doc):
            return
        lines = self.table_lines()
        if list(self.obj.Links) != lines:
            self.obj.Links = lines
        self.doc.recompute()
        self.update_state()

    @_guarded("Adding a link")
    def on_add(self, *_):
        t = self.form.linkTable
        t.blockSignals(True)
        row = t.rowCount()
        t.insertRow(row)
        for col, text in enumerate(DEFAULT_NEW_LINK):
            t.setItem(row, col, QtGui.QTableWidgetItem(text))
        t.blockSignals(False)
        self.on_links()

    @_guarded("Removing a link")
    def on_remove(self, *_):
        t = self.form.linkTable
        rows = sorted({i.row() for i in t.selectedIndexes()}, reverse=True) or \
            ([t.rowCount() - 1] if t.rowCount() else [])
        for row in rows:
            t.removeRow(row)
        self.on_links()

    # -- offset and range -------------------------------------------------------------
    @_guarded("Changing the offset or the range")
    def on_range(self, *_):
        if self._loading or not _doc_alive(self.doc):
            return
        f, o = self.form, self.obj
        whole = f.wholeCheck.isChecked()
        f.phiStartSpin.setEnabled(not whole)
        f.phiEndSpin.setEnabled(not whole)
        o.Offset = f.offsetSpin.value()
        o.WholeCurve = whole
        o.PhiStart, o.PhiEnd = f.phiStartSpin.value(), f.phiEndSpin.value()
        self.doc.recompute()
        self.update_state()

    def update_state(self):
        f, o = self.form, self.obj
        whole = f.wholeCheck.isChecked()
        f.phiStartSpin.setEnabled(not whole)
        f.phiEndSpin.setEnabled(not whole)
        ok = o.Status == STATUS_OK
        _red(f.statusLabel, o.Status, not ok)
        if ok:
            n = len(self.table_lines())
            f.degreeLabel.setText(f"{n} link(s): exact rational B-spline of degree {o.Degree}; "
                                  f"period {o.Period:g} deg")
            f.similarText.setPlainText("\n".join(o.SimilarEvolutoids))
        else:
            f.degreeLabel.setText("-")
            f.similarText.setPlainText("")
        return ok

    # -- OK / Cancel -----------------------------------------------------------------------
    def do_accept(self):
        self.on_links()
        return status_ok(self.obj, "Fix the links or press Cancel")


class CommandChainEnvelope(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_ChainEnvelope"),
                "MenuText": "Chain envelope",
                "ToolTip": "The envelope of a line T carried by a chain of links "
                           "(Gelenkhuellbahn): type length, rate and phase of each link; the "
                           "exact rational B-spline is drawn live"}

    @_guarded("Chain envelope")
    def Activated(self):
        show_panel(ChainEnvelopePanel(doc=FreeCAD.ActiveDocument))


# ---------------------------------------------------------------------------
# task panel: the evolutoid
def _source_text(obj):
    link = obj.Source
    if link is None or link[0] is None:
        return "(none)"
    src, subs = link[0], [s for s in (link[1] or []) if s]
    kind = ("ChainEnvelope: exact" if is_chain_envelope(src) else
            "Evolutoid: computed from its source with all angles" if is_evolutoid(src) else
            "planar edge: approximated")
    return f"{src.Label}{'.' + ', '.join(subs) if subs else ''} ({kind})"


class EvolutoidPanel(_DocumentPanel):
    """beta (degrees) and the iterations; exact/approximated and the status live."""
    ui_file = "evolutoid.ui"

    def __init__(self, obj=None, doc=None, source=None):
        super().__init__(doc or (obj.Document if obj else None))
        obj = self.begin(obj, "evolutoid",
                         lambda: make_evolutoid(self.doc, source, math.pi / 2, 1))
        f = self.form
        f.sourceLabel.setText(_source_text(obj))
        f.betaSpin.setValue(obj.Beta.Value)
        f.iterationsSpin.setValue(max(1, obj.Iterations))
        f.betaSpin.valueChanged.connect(self.on_angle)
        f.iterationsSpin.valueChanged.connect(self.on_angle)
        self._add_angles_edit(obj)
        self.update_state()

    def _add_angles_edit(self, obj):
        """A line for an angle set (complex pairs allowed), added below the .ui widgets."""
        f = self.form
        f.anglesEdit = QtGui.QLineEdit()
        f.anglesEdit.setPlaceholderText("empty: Beta, n times")
        f.anglesEdit.setToolTip("Angles beta_1..beta_n in radians, complex in conjugate pairs "
                                "(e.g. 0.549306i, -0.549306i), or a line copied from the "
                                "chain envelope's similar-evolutoid angles")
        f.anglesEdit.setText(str(getattr(obj, "Angles", "") or ""))
        label = QtGui.QLabel("Angles (rad)")
        lay = f.layout()
        if isinstance(lay, QtGui.QFormLayout):
            lay.addRow(label, f.anglesEdit)
        elif isinstance(lay, QtGui.QGridLayout):
            row = lay.rowCount()
            lay.addWidget(label, row, 0)
            lay.addWidget(f.anglesEdit, row, 1, 1, max(1, lay.columnCount() - 1))
        else:
            lay.addWidget(label)
            lay.addWidget(f.anglesEdit)
        f.anglesEdit.textChanged.connect(self.on_angles)
        self._spins_follow_angles()

    def _spins_follow_angles(self):
        f = self.form
        own = not f.anglesEdit.text().strip()
        f.betaSpin.setEnabled(own)
        f.iterationsSpin.setEnabled(own)

    @_guarded("Changing the angles")
    def on_angles(self, *_):
        if not _doc_alive(self.doc):
            return
        if "Angles" in self.obj.PropertiesList:
            self.obj.Angles = self.form.anglesEdit.text()
        self._spins_follow_angles()
        self.doc.recompute()
        self.update_state()

    @_guarded("Changing beta")
    def on_angle(self, *_):
        if not _doc_alive(self.doc):
            return
        f, o = self.form, self.obj
        o.Beta = f.betaSpin.value()
        o.Iterations = f.iterationsSpin.value()
        self.doc.recompute()
        self.update_state()

    def update_state(self):
        f, o = self.form, self.obj
        ok = o.Status == STATUS_OK
        _red(f.statusLabel, o.Status, not ok)
        f.methodLabel.setText(o.Note if ok else "-")
        return ok

    def do_accept(self):
        return status_ok(self.obj, "Change beta or the source, or press Cancel")


class CommandEvolutoid(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_Evolutoid"),
                "MenuText": "Evolutoid",
                "ToolTip": "The evolutoid of the selected chain envelope or planar edge: the "
                           "envelope of the lines meeting its tangents under the angle beta "
                           "(90 deg: the evolute); exact for chain envelopes"}

    @_guarded("Evolutoid")
    def Activated(self):
        sel = FreeCADGui.Selection.getSelectionEx()
        if not sel:
            message("select a chain envelope, an evolutoid or a planar edge (e.g. an "
                    "ellipse of a sketch) first", "warning")
            return
        s = sel[0]
        edges = [n for n in s.SubElementNames if n.startswith("Edge")]
        source = source_link((s.Object, edges[:1]) if edges else s.Object)
        show_panel(EvolutoidPanel(doc=s.Object.Document, source=source))


# ---------------------------------------------------------------------------
# the animation
class ChainDrawing:
    """Coin nodes of the links, the line T, its contact point and the traced envelope.

    Added to a 3D view's scene graph by :meth:`show`, removed by :meth:`remove`;
    nothing is added to the document.
    """

    def __init__(self):
        from pivy import coin
        self.root = coin.SoSeparator()
        self.root.setName("RationalMotionChainAnimation")
        self.transform = coin.SoTransform()
        self.root.addChild(self.transform)
        pick = coin.SoPickStyle()
        pick.style = coin.SoPickStyle.UNPICKABLE
        self.root.addChild(pick)
        top = coin.SoAnnotation()          # drawn on top of the shapes
        self.root.addChild(top)
        self.trace = self._polyline(top, TRACE_COLOUR, 3.0)
        self.offset = self._polyline(top, (0.4, 0.4, 0.4), 1.5, pattern=0x0F0F)
        self.line = self._polyline(top, LINE_COLOUR, 2.5)
        self.links = self._polyline(top, LINK_COLOUR, 5.0, markers=True)
        self.pivot = self._polyline(top, (0.2, 0.2, 0.2), 0.0, markers=True, lines=False,
                                    marker=("SQUARE_FILLED", 9))
        self.contact = self._polyline(top, (0.8, 0.08, 0.08), 0.0, markers=True, lines=False)
        self.view = None

    @staticmethod
    def _polyline(parent, colour, width, markers=False, lines=True, pattern=None,
                  marker=("CIRCLE_FILLED", 9)):
        from pivy import coin
        sep = coin.SoSeparator()
        c = coin.SoBaseColor()
        c.rgb = colour
        sep.addChild(c)
        style = coin.SoDrawStyle()
        style.lineWidth = max(width, 1.0)
        style.pointSize = 8.0
        if pattern is not None:
            style.linePattern = pattern
        sep.addChild(style)
        coords = coin.SoCoordinate3()
        sep.addChild(coords)
        if lines:
            sep.addChild(coin.SoLineSet())
        if markers:
            m = coin.SoMarkerSet()
            try:
                m.markerIndex = FreeCADGui.getMarkerIndex(*marker)
            except Exception:
                m.markerIndex = coin.SoMarkerSet.CIRCLE_FILLED_9_9
            sep.addChild(m)
        parent.addChild(sep)
        return coords

    @staticmethod
    def set_points(coords, pts):
        coords.point.deleteValues(0)
        if pts:
            coords.point.setValues(0, len(pts), [tuple(float(c) for c in p) for p in pts])

    def set_placement(self, placement):
        b, q = placement.Base, placement.Rotation.Q
        self.transform.translation.setValue(b.x, b.y, b.z)
        self.transform.rotation.setValue(q[0], q[1], q[2], q[3])

    def show(self, view):
        from pivy import coin  # noqa: F401  (FreeCAD 1.0: getSceneGraph needs pivy's types)
        self.remove()
        view.getSceneGraph().addChild(self.root)
        self.view = view

    def remove(self):
        if self.view is None:
            return
        from pivy import coin  # noqa: F401  (else FreeCAD 1.0's getSceneGraph raises)
        try:
            sg = self.view.getSceneGraph()
            if sg.findChild(self.root) >= 0:
                sg.removeChild(self.root)
        except Exception:               # the view is gone already: nothing left to remove
            pass
        self.view = None


def chain_pose(chain, phi, size):
    """Points (x, y, 0) to draw at phi: joints, [E, foot], T's two ends, the contact point."""
    import numpy as np
    z = [0j]
    for r, w, d in chain.links:
        z.append(z[-1] + r * complex(math.cos(w * phi + d), math.sin(w * phi + d)))
    e = z[-1]
    n = 1j * complex(math.cos(phi), math.sin(phi))
    foot = e + chain.offset * n
    x = chain.envelope(phi)
    xc = complex(float(x[0]), float(x[1]))
    direction = n / 1j
    half = max(0.9 * size, 1.2 * abs(foot - xc))
    ends = [xc - half * direction, xc + half * direction]

    def p(c):
        return (c.real, c.imag, 0.0)
    return ([p(c) for c in z], [p(e), p(foot)], [p(c) for c in ends], [p(xc)],
            np.array([xc.real, xc.imag]))


class AnimateChainPanel(_TaskPanel):
    """Turn the line T of a ChainEnvelope: links, T and the envelope rolled out so far."""
    ui_file = "animate_chain.ui"
    transaction_name = "Animate chain"

    def __init__(self, envelope=None, doc=None):
        super().__init__(doc or (envelope.Document if envelope else None))
        f = self.form
        self.drawing = ChainDrawing()
        gdoc = FreeCADGui.getDocument(self.doc.Name)
        self.drawing.show(gdoc.ActiveView if gdoc.ActiveView is not None else
                          FreeCADGui.ActiveDocument.ActiveView)
        self.envelopes = chain_envelopes_in(self.doc)
        if envelope in self.envelopes:
            self.envelopes.remove(envelope)
            self.envelopes.insert(0, envelope)
        icon = QtGui.QIcon(icon_path("RationalMotion_ChainEnvelope"))
        for e in self.envelopes:
            f.chainCombo.addItem(icon, e.Label, e.Name)
        self.phi = 0.0
        self.chain = None
        self.range = (0.0, 2 * math.pi)
        self.samples = None
        self.timer = QtCore.QTimer()
        self.timer.setInterval(40)
        self.timer.timeout.connect(self.tick)
        self._last = None
        f.chainCombo.currentIndexChanged.connect(self.on_envelope)
        f.phiSlider.valueChanged.connect(self.on_slider)
        f.playButton.toggled.connect(self.on_play)
        f.traceCheck.toggled.connect(lambda *_: self.set_phi(self.phi))
        self.on_envelope()

    def getStandardButtons(self):
        return int(QtGui.QDialogButtonBox.Close)

    def envelope(self):
        f = self.form
        if not _doc_alive(self.doc):
            return None                 # the document was closed under the panel
        name = f.chainCombo.itemData(f.chainCombo.currentIndex()) if f.chainCombo.count() \
            else None
        return self.doc.getObject(name) if name else None

    @_guarded("Choosing the chain")
    def on_envelope(self, *_):
        import numpy as np
        env = self.envelope()
        self.chain = None
        if not _alive(env):
            self.form.phiLabel.setText("no chain envelope")
            return
        try:
            self.chain = core_chain(env)[0]
            self.range = phi_interval(env)
            phis = np.linspace(self.range[0], self.range[1], TRACE_SAMPLES + 1)
            pts = self.chain.envelope(phis)
        except ValueError as e:
            _red(self.form.phiLabel, f"{env.Label} is invalid: {e}", True)
            self.timer.stop()
            return
        self.samples = (phis, pts)
        self.size = float(np.ptp(pts, axis=0).max()) or 1.0
        self.drawing.set_placement(container_placement(env).multiply(env.Placement))
        self.set_phi(self.range[0])

    def set_phi(self, phi, from_slider=False):
        """Draw the chain at the angle phi (radians) of T; False if there is nothing to draw."""
        if self.chain is None:
            return False
        phi0, phi1 = self.range
        self.phi = phi = min(max(phi, phi0), phi1)
        joints, offset, line, contact, _ = chain_pose(self.chain, phi, self.size)
        d = self.drawing
        d.set_points(d.links, joints)
        d.set_points(d.pivot, joints[:1])
        d.set_points(d.offset, offset if self.chain.offset else [])
        d.set_points(d.line, line)
        d.set_points(d.contact, contact)
        if self.form.traceCheck.isChecked():
            phis, pts = self.samples
            k = int((phis <= phi).sum())
            trace = [(float(x), float(y), 0.0) for x, y in pts[:k]] + contact
            d.set_points(d.trace, trace if len(trace) > 1 else [])
        else:
            d.set_points(d.trace, [])
        if not from_slider:
            s = self.form.phiSlider
            s.blockSignals(True)
            s.setValue(slider_from_t(phi, phi0, phi1, STEPS))
            s.blockSignals(False)
        _red(self.form.phiLabel, f"phi = {math.degrees(phi):.2f} deg  (range "
             f"{math.degrees(phi0):g} .. {math.degrees(phi1):g} deg)", False)
        return True

    @_guarded("Turning T")
    def on_slider(self, value):
        self.set_phi(t_from_slider(value, self.range[0], self.range[1], STEPS),
                     from_slider=True)

    @_guarded("Play")
    def on_play(self, playing):
        self.form.playButton.setText("Pause" if playing else "Play")
        if playing:
            if self.phi >= self.range[1]:
                self.set_phi(self.range[0])
            self._last = time.monotonic()
            self.timer.start()
        else:
            self.timer.stop()

    @_guarded("Animating the chain")
    def tick(self):
        if not _doc_alive(self.doc):    # closed under the panel: stop and go away
            self.stop()
            self.close()
            return
        env = self.envelope()
        if self.chain is None or not _alive(env):
            self.form.playButton.setChecked(False)
            return
        now = time.monotonic()
        dt, self._last = now - (self._last or now), now
        phi0, phi1 = self.range
        phi = self.phi + math.radians(self.form.speedSpin.value()) * dt
        if phi > phi1:
            if self.form.loopCheck.isChecked():
                phi = phi0 + (phi - phi1) % (phi1 - phi0)
            else:
                phi = phi1
                self.form.playButton.setChecked(False)
        self.set_phi(phi)

    def stop(self):
        self.timer.stop()
        self.drawing.remove()

    def do_accept(self):
        self.stop()
        return True

    def do_reject(self):
        self.stop()

    def accept(self):
        self.stop()
        self.close()
        return True

    def reject(self):
        self.stop()
        self.close()
        return True


class CommandAnimateChain(DocumentCommand):
    def GetResources(self):
        return {"Pixmap": icon_path("RationalMotion_AnimateChain"),
                "MenuText": "Animate chain",
                "ToolTip": "Turn the line T of the selected chain envelope: the links, T and "
                           "the envelope it rolls out (slider, play/pause, speed)"}

    @_guarded("Animate chain")
    def Activated(self):
        doc = FreeCAD.ActiveDocument
        chosen = [s.Object for s in FreeCADGui.Selection.getSelectionEx()
                  if is_chain_envelope(s.Object)]
        if not chosen and not chain_envelopes_in(doc):
            message("there is no chain envelope in this document; create one with "
                    "'Chain envelope' first", "warning")
            return
        show_panel(AnimateChainPanel(chosen[0] if chosen else None, doc))


if FreeCAD.GuiUp:
    FreeCADGui.addCommand("RationalMotion_ChainEnvelope", CommandChainEnvelope())
    FreeCADGui.addCommand("RationalMotion_Evolutoid", CommandEvolutoid())
    FreeCADGui.addCommand("RationalMotion_AnimateChain", CommandAnimateChain())
