"""The HelicalSweep document object (Part::FeaturePython): a helical Bewegfläche.

A thread or a spring is the Bewegfläche (seed 000 §5) of a profile under a screw
motion.  A screw motion is not rational, but its rotation is (MATH.md §7): with
``t = tan(theta / 2)`` per segment only the axial shift is approximated, so every
cross-section is an exact copy of the profile and the axial error is certified
below ``Tolerance`` (:func:`RationalMotion.motions.screw`, its ``max_axial_error``).
:func:`RationalMotion.sweep` of that spline motion gives one NURBS surface per
profile edge over all turns.

Inputs: ``Profile`` (a sketch, or edges), the axis (``AxisSource``: the sketch's own
z-axis (its normal through its origin), its vertical axis (V_Axis), a linked datum
line or straight edge (``Axis``), or ``AxisBase`` / ``AxisDirection``), ``Pitch``
(axial rise per turn), ``Extent`` "turns" (``Turns``) or "height" (``Height``),
``Handedness`` ("right": counterclockwise about the axis direction while rising),
``Tolerance`` (an absolute length) and ``Mode`` (faces, shell, or solid: a closed
profile gives a solid with its two caps).  A profile that crosses the axis gives a
self-intersecting surface: a warning in ``Info`` and the Report view.
"""
import math
import time
import warnings

import numpy as np

import FreeCAD

import RationalMotion as rm
from .preferences import preferences
from .properties import add_property
from .proxy import ProxyBase
from .recompute import set_status, set_invalid, replace_shape, STATUS_OK
from .links import linked_shape

MODES = ["faces", "shell", "solid"]
AXIS_SOURCES = ["sketch z-axis", "sketch vertical axis", "linked", "vectors"]
EXTENTS = ["turns", "height"]
HANDS = ["right", "left"]
DEFAULT_TOLERANCE = 1e-7


def _vec(v):
    return np.array([v.x, v.y, v.z], dtype=float)


def _first_profile_object(obj):
    items = list(obj.Profile or [])
    if not items:
        return None
    first = items[0]
    return first[0] if isinstance(first, (tuple, list)) else first


def helix_axis(obj):
    """``(point, unit direction)`` of the screw axis in world coordinates."""
    src = obj.AxisSource
    if src in ("sketch z-axis", "sketch vertical axis"):
        sk = _first_profile_object(obj)
        if sk is None:
            raise ValueError("no profile, so no sketch axis; link a profile sketch")
        try:
            pl = sk.getGlobalPlacement()
        except Exception:
            pl = getattr(sk, "Placement", FreeCAD.Placement())
        local = FreeCAD.Vector(0, 0, 1) if src == "sketch z-axis" else FreeCAD.Vector(0, 1, 0)
        return _vec(pl.Base), _vec(pl.Rotation.multVec(local))
    if src == "linked":
        link = obj.Axis
        if link is None or link[0] is None:
            raise ValueError("AxisSource is 'linked' but no Axis is linked; link a datum "
                             "line or a straight edge, or choose another AxisSource")
        o, subs = link[0], [s for s in (link[1] or ()) if s]
        if o.TypeId in ("PartDesign::Line", "Part::DatumLine", "App::Line"):
            try:
                pl = o.getGlobalPlacement()
            except Exception:
                pl = o.Placement
            d = FreeCAD.Vector(0, 0, 1)          # a datum line runs along its local z
            if o.TypeId == "App::Line":          # an origin axis: X_Axis, Y_Axis, Z_Axis
                role = getattr(o, "Role", "") or o.Name
                d = {"X": FreeCAD.Vector(1, 0, 0), "Y": FreeCAD.Vector(0, 1, 0)}.get(
                    role[:1].upper(), FreeCAD.Vector(0, 0, 1))
            return _vec(pl.Base), _vec(pl.Rotation.multVec(d))
        shape = linked_shape(o, subs[:1])
        edges = shape.Edges
        if len(edges) != 1 or type(edges[0].Curve).__name__ not in ("Line", "LineSegment"):
            raise ValueError(f"the Axis '{o.Label}' is not one straight edge; link a datum "
                             "line or a straight edge")
        e = edges[0]
        a, b = e.ParameterRange
        p0, p1 = _vec(e.valueAt(a)), _vec(e.valueAt(b))
        return p0, p1 - p0
    base, direction = _vec(obj.AxisBase), _vec(obj.AxisDirection)
    return base, direction


def screw_function():
    """rm.motions.screw (the core's screw motion, MATH.md §7)."""
    fn = getattr(rm.motions, "screw", None)
    if fn is None:                       # older layout: the module of its own
        from RationalMotion.screw import screw as fn
    return fn


def check_inputs(pitch, turns, tolerance):
    """ValueError naming the bad property (the core checks again)."""
    for name, x in (("Pitch", pitch), ("Turns", turns), ("Tolerance", tolerance)):
        if not math.isfinite(x):
            raise ValueError(f"{name} is {x}; give a finite number")
    if pitch == 0:
        raise ValueError("Pitch is 0: that is a rotation, not a screw motion; give the axial "
                         "rise per turn (> 0; Handedness chooses right or left)")
    if turns <= 0:
        raise ValueError(f"the sweep has {turns:g} turns; give Turns > 0 (or a Height > 0)")
    if not tolerance > 0:
        raise ValueError(f"Tolerance is {tolerance:g}; give a positive length (e.g. 1e-7)")


def crosses_axis(curves, point, direction, size):
    """True if the profile has points on both sides of the axis (in the meridian sense)."""
    n = direction / np.linalg.norm(direction)
    P = np.concatenate([c.evaluate(np.linspace(*c.domain, 33)) for c in curves])
    Q = P - point
    Q = Q - np.outer(Q @ n, n)                       # radial vectors
    norms = np.linalg.norm(Q, axis=1)
    if norms.min() <= 1e-9 * size:
        return True
    e = Q[np.argmax(norms)] / norms.max()
    s = Q @ e
    return bool(s.min() < -1e-9 * size)


class HelicalSweepProxy(ProxyBase):
    """Proxy of the HelicalSweep object (saved files name this class: never rename it)."""
    Type = "HelicalSweep"
    last_execute_seconds = None

    def __init__(self, obj, profile=None, pitch=1.0, turns=None, height=None, axis=None,
                 handedness="right", tolerance=DEFAULT_TOLERANCE, mode=None):
        obj.Proxy = self
        with self.busy():
            self.add_properties(obj)
            if profile is not None:
                obj.Profile = profile
            obj.Pitch = abs(float(pitch))
            obj.Handedness = handedness
            if height is not None:
                obj.Extent = "height"
                obj.Height = float(height)
            else:
                obj.Extent = "turns"
                obj.Turns = float(turns if turns is not None else 1.0)
            obj.Tolerance = float(tolerance)
            obj.Mode = mode or preferences()["shape_mode"]
            if axis is None:
                obj.AxisSource = "sketch z-axis"
            elif isinstance(axis, str):
                obj.AxisSource = axis
            elif isinstance(axis, (tuple, list)) and len(axis) == 2 and \
                    hasattr(axis[0], "TypeId"):
                obj.AxisSource = "linked"
                obj.Axis = (axis[0], [axis[1]] if isinstance(axis[1], str) else
                            list(axis[1]))
            elif hasattr(axis, "TypeId"):
                obj.AxisSource = "linked"
                obj.Axis = (axis, [""])
            else:
                base, direction = axis
                obj.AxisSource = "vectors"
                obj.AxisBase = FreeCAD.Vector(*base)
                obj.AxisDirection = FreeCAD.Vector(*direction)

    def add_properties(self, obj):
        add_property(obj, "App::PropertyLinkSubListGlobal", "Profile", "Helix",
                     "Profile: a sketch, any object with edges, or selected edges")
        add_property(obj, "App::PropertyEnumeration", "AxisSource", "Helix",
                     "The screw axis: the sketch's z-axis (its normal through its origin), "
                     "its vertical axis, the linked Axis, or AxisBase/AxisDirection")
        if list(obj.getEnumerationsOfProperty("AxisSource") or []) != AXIS_SOURCES:
            obj.AxisSource = AXIS_SOURCES
        add_property(obj, "App::PropertyLinkSubGlobal", "Axis", "Helix",
                     "A datum line or a straight edge (AxisSource 'linked')")
        add_property(obj, "App::PropertyVector", "AxisBase", "Helix",
                     "A point of the axis (AxisSource 'vectors')")
        add_property(obj, "App::PropertyVector", "AxisDirection", "Helix",
                     "The axis direction (AxisSource 'vectors')", FreeCAD.Vector(0, 0, 1))
        add_property(obj, "App::PropertyLength", "Pitch", "Helix",
                     "Axial rise per turn", 1.0)
        add_property(obj, "App::PropertyEnumeration", "Extent", "Helix",
                     "turns: the number of Turns; height: Height / Pitch turns")
        if list(obj.getEnumerationsOfProperty("Extent") or []) != EXTENTS:
            obj.Extent = EXTENTS
        add_property(obj, "App::PropertyFloat", "Turns", "Helix",
                     "Number of turns (Extent 'turns'), counted from the profile", 1.0)
        add_property(obj, "App::PropertyLength", "Height", "Helix",
                     "Axial length of the sweep (Extent 'height')", 1.0)
        add_property(obj, "App::PropertyEnumeration", "Handedness", "Helix",
                     "right: counterclockwise about the axis direction while rising along "
                     "it; left: clockwise")
        if list(obj.getEnumerationsOfProperty("Handedness") or []) != HANDS:
            obj.Handedness = HANDS
        add_property(obj, "App::PropertyFloat", "Tolerance", "Helix",
                     "Certified bound of the axial error (an absolute length; the rotation "
                     "is exact)", DEFAULT_TOLERANCE)
        add_property(obj, "App::PropertyEnumeration", "Mode", "Helix",
                     "faces: a compound of faces; shell; solid: a closed profile with caps")
        if list(obj.getEnumerationsOfProperty("Mode") or []) != MODES:
            obj.Mode = MODES
        add_property(obj, "App::PropertyFloat", "AxialError", "Result",
                     "The certified bound of the axial error of the screw motion", 0.0,
                     read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Info", "Result",
                     "Segments, degrees and pole counts of the last surface", "",
                     read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the surface could not be built", STATUS_OK,
                     read_only=True, output=True)

    def onChanged(self, obj, prop):
        pass

    def turns(self, obj):
        pitch = float(obj.Pitch.Value)
        if obj.Extent == "height":
            if pitch == 0:
                return 0.0
            return float(obj.Height.Value) / pitch
        return float(obj.Turns)

    def screw(self, obj):
        """The screw motion (rm spline motion) and (point, direction) of its axis."""
        pitch = float(obj.Pitch.Value)
        turns = self.turns(obj)
        check_inputs(pitch, turns, float(obj.Tolerance))
        point, direction = helix_axis(obj)
        if not np.linalg.norm(direction) > 0:
            raise ValueError("the axis direction is the zero vector; give a direction")
        signed = pitch if obj.Handedness == "right" else -pitch
        M = screw_function()(signed, turns=turns, axis=(tuple(point), tuple(direction)),
                             tol=float(obj.Tolerance))
        return M, point, direction

    def surfaces(self, obj):
        """(pure-core NurbsSurfaces in world coordinates, notes, the screw motion)."""
        from .surface_object import profile_curves
        M, point, direction = self.screw(obj)
        curves = profile_curves(obj.Profile)
        size = max(float(np.ptp(np.concatenate([c.poles for c in curves]), axis=0).max()),
                   1e-300)
        notes = []
        if crosses_axis(curves, point, direction, size):
            notes.append("the profile crosses the screw axis: the surface intersects itself "
                         "(no valid solid); move the profile off the axis")
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            s = rm.sweep(M, curves, t_range=M.t_range)
        notes += sorted({str(w.message).split(":")[0] for w in caught})
        from .transforms import flatten
        return flatten(s), notes, M

    def execute(self, obj):
        from . import part
        start = time.perf_counter()
        try:
            surfaces, notes, M = self.surfaces(obj)
            for n in notes:
                if "crosses the screw axis" in n:
                    FreeCAD.Console.PrintWarning(f"{obj.Label}: {n}\n")
            shape = part.to_shape(surfaces, mode=obj.Mode)
            if shape.isNull():
                raise ValueError("the sweep gave an empty shape")
        except Exception as e:          # no exception may escape a recompute
            set_invalid(obj, e)
            return
        replace_shape(obj, shape)
        degs = sorted({(s.degree_u, s.degree_v) for s in surfaces})
        poles = sum(s.pole_count for s in surfaces)
        err = float(getattr(M, "max_axial_error", float("nan")))
        info = (f"{len(surfaces)} face(s) over {self.turns(obj):g} turns, "
                f"{len(getattr(M, 'pieces', []))} segments, bidegree "
                f"{', '.join(map(str, degs))}, {poles} poles; axial error <= {err:.2g}")
        if notes:
            info += "; note: " + "; ".join(notes)
        with self.busy():
            if obj.Info != info:
                obj.Info = info
            if obj.AxialError != err:
                obj.AxialError = err
        set_status(obj, STATUS_OK)
        self.last_execute_seconds = time.perf_counter() - start
