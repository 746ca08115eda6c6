"""The Axodes document object (Part::FeaturePython): the rolling cones of a spherical motion.

For a spherical motion (seed 000 §6) the fixed axode is the rational cone
``c + lambda Vec(d' ~d)`` and the moving axode ``c + lambda Vec(~d d')``, of
bidegree ``(1, 2k - 2)``.  The fixed cone is shown in the fixed frame; the
moving cone is carried by the motion to its position at ``Time``, where it
touches the fixed cone along the instantaneous axis.
"""
from .preferences import preferences
from .properties import add_property
from .proxy import ProxyBase
from .recompute import set_status, set_invalid, replace_shape, STATUS_OK
from .t_range import require_t_range, initial_t_range
from .transforms import transform_surface
from .motion_object import core_motion, frame

WHICH = ["both", "fixed", "moving"]


def axode_surfaces(motion_obj, t_range, length, time, which="both"):
    """World-coordinate NurbsSurfaces of the axodes (fixed first)."""
    import RationalMotion as rm
    from RationalMotion import spherical
    M = core_motion(motion_obj)
    if not isinstance(M, rm.Motion):        # a spline KeyframeMotion (rm.design.SplineMotion)
        raise ValueError(f"'{motion_obj.Label}' is a spline keyframe motion: it has no single "
                         "polynomial rotation part, and axodes need a spherical rational "
                         "Motion; set its Kind to 'polynomial' (one spherical motion through "
                         "keyframes about one fixed point) or link a spherical Motion")
    fixed, moving = spherical.axodes(M, t_range, length=float(length))
    R, tr = frame(motion_obj)
    Rt, tt = M.pose(float(time))
    out = []
    if which in ("both", "fixed"):
        out.append(transform_surface(fixed, R, tr))
    if which in ("both", "moving"):
        # moving frame -> fixed frame at `time` -> world
        out.append(transform_surface(transform_surface(moving, Rt, tt), R, tr))
    return out


class AxodesProxy(ProxyBase):
    """Proxy of the Axodes object (saved files name this class: never rename it)."""
    Type = "Axodes"

    def __init__(self, obj, motion_obj=None, t_range=None, length=None):
        obj.Proxy = self
        with self.busy():
            self.add_properties(obj)
            obj.TStart, obj.TEnd = initial_t_range(t_range, motion_obj)
            obj.Length = float(length if length is not None else
                               2 * preferences()["preview_scale"])
            if motion_obj is not None:
                obj.Motion = motion_obj
                obj.Time = float(motion_obj.Time)

    def add_properties(self, obj):
        add_property(obj, "App::PropertyLinkGlobal", "Motion", "Axodes",
                     "A spherical Motion")
        add_property(obj, "App::PropertyFloat", "TStart", "Axodes",
                     "Start of the parameter range", -1.0)
        add_property(obj, "App::PropertyFloat", "TEnd", "Axodes",
                     "End of the parameter range", 1.0)
        add_property(obj, "App::PropertyLength", "Length", "Axodes",
                     "Length of the longest ruling of the cones", 20.0)
        add_property(obj, "App::PropertyFloat", "Time", "Axodes",
                     "Parameter t at which the moving axode is shown", 0.0)
        add_property(obj, "App::PropertyEnumeration", "Which", "Axodes",
                     "Show both axodes, only the fixed or only the moving one")
        if list(obj.getEnumerationsOfProperty("Which") or []) != WHICH:
            obj.Which = WHICH
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the axodes could not be built", STATUS_OK,
                     read_only=True, output=True)

    def onChanged(self, obj, prop):
        pass

    def execute(self, obj):
        from . import part
        try:
            require_t_range(obj)
            part.check_t_range(obj.TStart, obj.TEnd, "the range TStart..TEnd")
            if obj.Length.Value <= 0:
                raise ValueError(f"Length={obj.Length} must be positive")
            surfaces = axode_surfaces(obj.Motion, (obj.TStart, obj.TEnd), obj.Length.Value,
                                      obj.Time, obj.Which)
            shape = part.to_shape(surfaces, mode="faces")
            if shape.isNull() or not shape.isValid():
                raise ValueError("OCC reports the axode faces as invalid")
        except Exception as e:          # no exception may escape a recompute
            set_invalid(obj, part.own_words(e, "the axodes"))
            return
        replace_shape(obj, shape)
        set_status(obj, STATUS_OK)
