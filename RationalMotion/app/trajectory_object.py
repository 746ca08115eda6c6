"""The Trajectory document object (Part::FeaturePython): the path of one point.

The trajectory of a point ``p`` (world coordinates) under a Motion with fixed
frame ``F`` is ``t -> F . B(t) . F^-1 . p``, an exact rational curve of degree
m, the order of the motion (seed 000, Satz 6).  The point is a linked vertex
(or an object with a single vertex, such as a Draft point) or, if nothing is
linked, the ``Position`` property.
"""
import numpy as np

import FreeCAD

from .properties import add_property
from .proxy import ProxyBase
from .recompute import set_status, set_invalid, replace_shape, STATUS_OK
from .t_range import require_t_range, initial_t_range
from .transforms import transform_curve, flatten
from .links import linked_shape
from .motion_object import core_motion, frame


def point_of(link):
    """World coordinates of a PropertyLinkSub value (obj, [subs]) naming one vertex."""
    obj, subs = link[0], [s for s in (link[1] or ()) if s]
    shape = linked_shape(obj, subs[:1])
    vertices = shape.Vertexes
    if len(vertices) != 1:
        raise ValueError(f"'{obj.Label}{'.' + subs[0] if subs else ''}' has {len(vertices)} "
                         "vertices; select exactly one vertex (or a point object)")
    return vertices[0].Point


def trajectory_curve(motion_obj, point, t_range=None, whole=False):
    """The exact trajectory (rm.NurbsCurve, world coordinates) of a world point."""
    import numpy as np
    M = core_motion(motion_obj)
    R, tr = frame(motion_obj)
    p = np.array([point.x, point.y, point.z]) if hasattr(point, "x") else np.asarray(point)
    local = R.T @ (p - tr)
    curves = flatten(M.trajectory(local, t_range=t_range, full=bool(whole)))
    for c in curves:
        span = np.ptp(c.poles, axis=0).max()
        if span <= 1e-12 * max(1.0, np.abs(c.poles).max()):
            raise ValueError(f"the point ({p[0]:g}, {p[1]:g}, {p[2]:g}) does not move under "
                             "this motion (a fixed point); its trajectory is a single point")
    return [transform_curve(c, R, tr) for c in curves]


class TrajectoryProxy(ProxyBase):
    """Proxy of the Trajectory object (saved files name this class: never rename it)."""
    Type = "Trajectory"

    def __init__(self, obj, motion_obj=None, point=None, t_range=None, whole=False):
        obj.Proxy = self
        with self.busy():
            self.add_properties(obj)
            obj.TStart, obj.TEnd = initial_t_range(t_range, motion_obj)
            obj.WholeMotion = bool(whole)
            if motion_obj is not None:
                obj.Motion = motion_obj
            if isinstance(point, FreeCAD.Vector):
                obj.Position = point
            elif point is not None:
                obj.Point = point

    def add_properties(self, obj):
        add_property(obj, "App::PropertyLinkGlobal", "Motion", "Trajectory", "The Motion")
        add_property(obj, "App::PropertyLinkSubGlobal", "Point", "Trajectory",
                     "The moving point: a vertex, or an object with one vertex")
        add_property(obj, "App::PropertyVector", "Position", "Trajectory",
                     "The moving point when Point is empty (world coordinates)")
        add_property(obj, "App::PropertyFloat", "TStart", "Trajectory",
                     "Start of the parameter range", -1.0)
        add_property(obj, "App::PropertyFloat", "TEnd", "Trajectory",
                     "End of the parameter range", 1.0)
        add_property(obj, "App::PropertyBool", "WholeMotion", "Trajectory",
                     "t over R + {inf} (a closed curve); ignores TStart/TEnd", False)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the trajectory could not be built", STATUS_OK,
                     read_only=True, output=True)

    def onChanged(self, obj, prop):
        pass

    def execute(self, obj):
        from . import part
        import Part
        try:
            require_t_range(obj, obj.WholeMotion)
            if not obj.WholeMotion:       # OCC spins on ranges doubles cannot resolve
                part.check_t_range(obj.TStart, obj.TEnd, "the range TStart..TEnd")
            M = core_motion(obj.Motion)
            part.check_degree(getattr(M, "order", 0),
                              f"the trajectory under '{obj.Motion.Label}' (degree m, the "
                              "motion's order)")
            link = obj.Point
            if link is not None and link[0] is not None:
                point = point_of(link)
            else:
                point = obj.Position
            curves = trajectory_curve(obj.Motion, point, (obj.TStart, obj.TEnd),
                                      obj.WholeMotion)
            for c in curves:
                if np.abs(np.diff(c.poles, axis=0)).sum() < part.OCC_CONFUSION:
                    raise ValueError("the point moves less than OCC's tolerance "
                                     f"{part.OCC_CONFUSION:g} over this t-range (its "
                                     "trajectory would be a degenerate edge); widen the range")
            edges = [part.to_edge(c) for c in curves]
            shape = Part.Wire(edges) if len(edges) > 1 else edges[0]
            if not shape.isValid():
                raise ValueError("OCC reports the trajectory edge as invalid")
        except Exception as e:          # no exception may escape a recompute
            set_invalid(obj, part.own_words(e, "the trajectory"))
            return
        replace_shape(obj, shape)
        set_status(obj, STATUS_OK)
