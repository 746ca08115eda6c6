"""The ``make_*`` functions: one way to create each object, for macros, commands and tests.

>>> import FreeCAD, RationalMotion as rm                       # doctest: +SKIP
>>> from RationalMotion import app                             # doctest: +SKIP
>>> doc = FreeCAD.newDocument()                                # doctest: +SKIP
>>> m = app.make_motion(doc, rm.motions.darboux())             # doctest: +SKIP
>>> s = app.make_sweep(doc, m, sketch, t_range=(0, 1))         # doctest: +SKIP
>>> s.Shape.isValid()                                          # doctest: +SKIP
True

Each function creates the object, recomputes the document and returns the
object.  Outside an open transaction it opens its own, so every creation is
one undo step.  Invalid input never raises from a recompute: the object's
``Status`` says why (and the Report view shows it).  Arguments that cannot be
turned into an object at all (no document, a profile that is not a document
object) raise ValueError.
"""
import contextlib

import FreeCAD

import RationalMotion as rm
from .motion_object import MotionProxy, family_names, CUSTOM
from .surface_object import MotionSurfaceProxy
from .trajectory_object import TrajectoryProxy
from .axodes_object import AxodesProxy
from .proxy import is_motion

__all__ = ["make_motion", "make_sweep", "make_trajectory", "make_axodes",
           "make_keyframe_motion", "make_helical_sweep", "VIEW_PROVIDERS"]

# Filled by the gui modules on import (kind -> callable(view_object)), so that
# app/ never imports gui/.  Headless it stays empty and is never used.
VIEW_PROVIDERS = {}


def _document(doc):
    doc = doc if doc is not None else FreeCAD.ActiveDocument
    if doc is None:
        doc = FreeCAD.newDocument()
    return doc


@contextlib.contextmanager
def transaction(doc, name):
    """One undo step, unless the caller (a command) already opened one."""
    own = not getattr(doc, "HasPendingTransaction", False) and doc.UndoMode
    if own:
        doc.openTransaction(name)
    try:
        yield
    except Exception:
        if own:
            doc.abortTransaction()
        raise
    else:
        if own:
            doc.commitTransaction()


def attach_view_provider(obj, kind):
    """Give ``obj`` its RationalMotion view provider when the GUI is up.

    The gui modules register their view providers in ``VIEW_PROVIDERS`` on
    import.  A macro run in the GUI before the workbench was ever activated
    finds the registry empty; then the gui package is loaded here, on demand
    (as Draft's ``make_*`` functions load their view providers), so app/ still
    has no import-time dependency on gui/.
    """
    if not FreeCAD.GuiUp or obj.ViewObject is None:
        return
    if kind not in VIEW_PROVIDERS:
        import importlib
        try:
            importlib.import_module("RationalMotion.gui")
        except Exception as e:                          # never fail a creation for looks
            FreeCAD.Console.PrintWarning(f"RationalMotion: no view provider ({e})\n")
    factory = VIEW_PROVIDERS.get(kind)
    if factory is not None:
        factory(obj.ViewObject)


_attach_view_provider = attach_view_provider


def _check_motion(motion_obj):
    if not is_motion(motion_obj):
        label = getattr(motion_obj, "Label", repr(motion_obj))
        raise ValueError(f"{label} is not a Rational Motion object; create one with "
                         "make_motion() or the 'New rational motion' command")
    return motion_obj


def _as_motion(motion):
    if motion is None or isinstance(motion, rm.Motion):
        return motion
    if isinstance(motion, dict):
        return rm.Motion(d=motion["d"], v0=motion["v0"], v=motion["v"])
    raise ValueError(f"make_motion: expected an rm.Motion, a dict(d=, v0=, v=) or a family "
                     f"name, got {type(motion).__name__}")


def make_motion(doc=None, motion=None, name="Motion", family=None, order=None, klass=None,
                t_range=None, fixed_frame=None):
    """A Motion object.

    ``motion`` is an ``rm.Motion``, a dict ``(d=, v0=, v=)`` of coefficient lists,
    or a family name (``"darboux"``, ``"generic"`` with ``order``/``klass``, ...);
    by default a Darboux motion.  ``t_range`` (default: preferences) is the
    range of previews and the default of sweeps; ``fixed_frame`` a Placement.
    """
    doc = _document(doc)
    if isinstance(motion, str):
        family, motion = motion, None
    motion = _as_motion(motion)
    if family is not None and family not in family_names():
        raise ValueError(f"make_motion: unknown family '{family}'; choose one of "
                         f"{', '.join(family_names())}")
    with transaction(doc, "Create rational motion"):
        obj = doc.addObject("App::FeaturePython", name)
        MotionProxy(obj, motion=motion, family=family or CUSTOM, t_range=t_range, order=order,
                    klass=klass)
        if fixed_frame is not None:
            obj.FixedFrame = fixed_frame
        _attach_view_provider(obj, "Motion")
        doc.recompute()
    return obj


def make_keyframe_motion(doc=None, objects_or_placements=(), kind="spline", continuity=2,
                         closed=False, parametrization="poses", params=None, degree=0,
                         klass=0, name="KeyframeMotion"):
    """A KeyframeMotion: a motion through the poses of objects (or Placements).

    ``objects_or_placements``: 2 or more document objects with a Placement (LCS,
    datum coordinate systems, links, Part features, sketches; linked, so moving
    one recomputes the motion) or FreeCAD Placements.  ``kind`` "spline"
    (rm.design.spline, ``continuity`` r, ``degree`` k or 0, ``closed``) or
    "polynomial" (rm.design.interpolate, ``klass`` or 0 for the smallest);
    ``parametrization`` "poses", "uniform" or "custom" with ``params``.  Raises
    ValueError for fewer than 2 poses or an object without a Placement.
    """
    from .keyframe_object import KeyframeMotionProxy, placement_of, KINDS, PARAMETRIZATIONS
    doc = _document(doc)
    items = list(objects_or_placements or [])
    if len(items) < 2:
        raise ValueError(f"make_keyframe_motion: a motion through poses needs at least 2 "
                         f"poses, got {len(items)}; pass 2 or more objects with a Placement "
                         "(or Placements)")
    for item in items:
        placement_of(item)                    # ValueError naming an object without one
    if kind not in KINDS:
        raise ValueError(f"make_keyframe_motion: kind '{kind}' unknown; choose one of "
                         f"{', '.join(KINDS)}")
    if params is None and parametrization not in PARAMETRIZATIONS:
        raise ValueError(f"make_keyframe_motion: parametrization '{parametrization}' "
                         f"unknown; choose one of {', '.join(PARAMETRIZATIONS)}")
    with transaction(doc, "Create motion through poses"):
        obj = doc.addObject("App::FeaturePython", name)
        KeyframeMotionProxy(obj, items, kind=kind, continuity=continuity, closed=closed,
                            parametrization=parametrization, params=params, degree=degree,
                            klass=klass)
        _attach_view_provider(obj, "KeyframeMotion")
        doc.recompute()
    return obj


def make_helical_sweep(doc=None, profile=None, pitch=1.0, turns=None, height=None, axis=None,
                       handedness="right", tolerance=1e-7, mode=None, name="HelicalSweep"):
    """A HelicalSweep: the Bewegfläche of ``profile`` under a screw motion (issue 10).

    ``profile``: a sketch, an object with edges or ``(obj, "EdgeN")`` (as for
    :func:`make_sweep`).  ``pitch`` > 0 is the axial rise per turn; ``turns`` or
    ``height`` (axial length) the extent; ``handedness`` "right" or "left";
    ``axis``: None (the sketch's z-axis), "sketch vertical axis", a datum line or
    ``(obj, "EdgeN")``, or ``((x, y, z), (dx, dy, dz))``; ``tolerance``: the certified
    bound of the axial error (absolute length); ``mode`` "faces", "shell" or
    "solid" (a closed profile: a solid with caps).  Bad numbers raise ValueError.
    """
    import math
    from .helical_object import HelicalSweepProxy, check_inputs, HANDS
    doc = _document(doc)
    if profile is None:
        raise ValueError("make_helical_sweep: no profile; pass a sketch or edges")
    links = profile_links(profile)
    if turns is not None and height is not None:
        raise ValueError("make_helical_sweep: give turns or height, not both")
    if handedness not in HANDS:
        raise ValueError(f"make_helical_sweep: handedness '{handedness}'; choose 'right' or "
                         "'left'")
    pitch = float(pitch)
    if pitch < 0:
        raise ValueError(f"make_helical_sweep: pitch {pitch:g} < 0; give the rise per turn "
                         "(> 0) and handedness='left' for a left-handed helix")
    n = (float(height) / pitch if pitch and height is not None and math.isfinite(pitch)
         else float(turns if turns is not None else 1.0))
    if height is not None and not math.isfinite(float(height)):
        n = float("nan")
    check_inputs(pitch, n, float(tolerance))
    with transaction(doc, "Create helical Bewegfläche"):
        obj = doc.addObject("Part::FeaturePython", name)
        HelicalSweepProxy(obj, links, pitch=pitch, turns=turns, height=height, axis=axis,
                          handedness=handedness, tolerance=tolerance, mode=mode)
        _attach_view_provider(obj, "HelicalSweep")
        doc.recompute()
    return obj


def profile_links(profile):
    """A profile argument -> PropertyLinkSubList value ``[(obj, (subs...)), ...]``.

    Accepts a document object, ``(obj, "Edge1")``, ``(obj, ["Edge1", ...])``,
    a Gui selection object (``.Object`` / ``.SubElementNames``), or a list of these.
    """
    def one(item):
        if hasattr(item, "SubElementNames") and hasattr(item, "Object"):
            return (item.Object, tuple(item.SubElementNames))
        if isinstance(item, (tuple, list)) and len(item) == 2 and \
                hasattr(item[0], "TypeId") and isinstance(item[1], (str, list, tuple)):
            subs = (item[1],) if isinstance(item[1], str) else tuple(item[1])
            return (item[0], tuple(s for s in subs if s))
        if hasattr(item, "TypeId"):
            return (item, ())
        raise ValueError(f"profile: expected a document object or (object, 'EdgeN'), got "
                         f"{item!r}")
    if isinstance(profile, (list, tuple)) and not (
            len(profile) == 2 and hasattr(profile[0], "TypeId")
            and isinstance(profile[1], (str, list, tuple))
            and not hasattr(profile[1], "TypeId")):
        items = [one(p) for p in profile]
    else:
        items = [one(profile)]
    if not items:
        raise ValueError("profile: nothing given; pass a sketch or edges")
    # FreeCAD 0.20 drops (obj, ()) from a LinkSubList; (obj, "") keeps the whole object
    return [(o, subs if subs else "") for o, subs in items]


def make_sweep(doc, motion_obj, profile_obj, t_range=None, whole=False, mode=None,
               name="MotionSurface"):
    """A MotionSurface (Bewegfläche) of ``profile_obj`` under ``motion_obj``.

    ``t_range=(t0, t1)`` (default: the motion's TStart/TEnd), ``whole=True`` for
    t in R + {inf}; ``mode`` "faces", "shell" or "solid".  Returns the object,
    recomputed (see its ``Shape`` and ``Status``).
    """
    doc = _document(doc)
    _check_motion(motion_obj)
    links = profile_links(profile_obj)
    with transaction(doc, "Create Bewegfläche"):
        obj = doc.addObject("Part::FeaturePython", name)
        MotionSurfaceProxy(obj, motion_obj, links, t_range, whole, mode)
        _attach_view_provider(obj, "MotionSurface")
        doc.recompute()
    return obj


def make_trajectory(doc, motion_obj, point, t_range=None, whole=False, name="Trajectory"):
    """The Trajectory of ``point`` under ``motion_obj``.

    ``point`` is ``(obj, "VertexN")``, an object with one vertex, or a
    FreeCAD.Vector / 3-tuple (world coordinates).
    """
    doc = _document(doc)
    _check_motion(motion_obj)
    if isinstance(point, (tuple, list)) and len(point) == 3 and \
            all(isinstance(c, (int, float)) for c in point):
        point = FreeCAD.Vector(*point)
    elif isinstance(point, (tuple, list)) and len(point) == 2 and hasattr(point[0], "TypeId"):
        subs = [point[1]] if isinstance(point[1], str) else list(point[1])
        point = (point[0], subs)
    elif hasattr(point, "TypeId"):
        point = (point, "")
    elif not isinstance(point, FreeCAD.Vector):
        raise ValueError(f"make_trajectory: point must be (object, 'VertexN'), an object or a "
                         f"vector, got {point!r}")
    with transaction(doc, "Create trajectory"):
        obj = doc.addObject("Part::FeaturePython", name)
        TrajectoryProxy(obj, motion_obj, point, t_range, whole)
        _attach_view_provider(obj, "Trajectory")
        doc.recompute()
    return obj


def make_axodes(doc, motion_obj, t_range=None, length=None, which="both", name="Axodes"):
    """The fixed and moving Axodes of a spherical ``motion_obj``.

    ``length``: longest ruling of the cones; ``which``: "both", "fixed" or "moving".
    The moving axode is shown at ``obj.Time`` (default: the motion's Time).
    """
    doc = _document(doc)
    _check_motion(motion_obj)
    with transaction(doc, "Create axodes"):
        obj = doc.addObject("Part::FeaturePython", name)
        AxodesProxy(obj, motion_obj, t_range, length)
        obj.Which = which
        _attach_view_provider(obj, "Axodes")
        doc.recompute()
    return obj
