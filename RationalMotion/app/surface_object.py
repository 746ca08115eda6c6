"""The MotionSurface document object (Part::FeaturePython): a Bewegfläche.

Bewegfläche (motion surface, seed 000 §5, Folgerung 8): the exact NURBS surface
``x(t, v) = F . B(t) . F^-1 . p(v)`` swept by the profile edges ``p`` under the
linked Motion (``F`` its fixed frame).  One face per profile edge (and per
t-piece where the weights had to be split), joined as faces, a shell or a solid.

It recomputes whenever the profile (a sketch, any object with edges, or
selected edges), the motion or one of its coefficients changes: both are links.
A failed recompute keeps the previous shape and says why in ``Status``.
"""
import time
import warnings

import RationalMotion as rm
from .preferences import preferences
from .properties import add_property
from .proxy import ProxyBase
from .recompute import set_status, progress, set_invalid, replace_shape, STATUS_OK
from .t_range import require_t_range, initial_t_range
from .transforms import transform_curve, transform_surface, flatten
from .links import link_sub_items, linked_shape
from .motion_object import core_motion, frame

MODES = ["faces", "shell", "solid"]


def profile_curves(profile_links):
    """Exact NurbsCurves (world coordinates) of a PropertyLinkSubList value."""
    from . import part
    items = link_sub_items(profile_links)
    if not items:
        raise ValueError("no profile; link a sketch, a wire or edges in Profile")
    curves = []
    for obj, subs in items:
        if obj is None:
            raise ValueError("a profile link points to a deleted object; select the profile "
                             "again")
        shape = linked_shape(obj, subs)
        names = subs if subs and all(x.startswith("Edge") for x in subs) else None
        try:
            curves += list(part.profile_from_shape(shape, label=f"profile '{obj.Label}'",
                                                   edge_names=names))
        except ValueError as e:
            raise ValueError(str(e).replace("profile_from_shape: ", "", 1)) from None
    return curves


def sweep_surfaces(motion_obj, curves, t_range=None, whole=False, step=None, chunks=1):
    """The world-coordinate NurbsSurfaces of ``curves`` swept by ``motion_obj``.

    The curves go to rm.sweep in ``chunks`` groups (one group shares the Bernstein
    form of B(t), whose root checks dominate the cost); ``step`` is called per group.
    """
    M = core_motion(motion_obj)
    R, tr = frame(motion_obj)
    Rinv, trinv = R.T, -R.T @ tr
    local = [transform_curve(c, Rinv, trinv) for c in curves]
    size = max(1, -(-len(local) // max(1, chunks)))
    out = []
    notes = set()
    for i in range(0, len(local), size):
        group = local[i:i + size]
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            if whole:
                s = rm.sweep(M, group, full=True)
            else:
                s = rm.sweep(M, group, t_range=t_range)
        for w in caught:
            notes.add(str(w.message).split(":")[0])
        out += [transform_surface(x, R, tr) for x in flatten(s)]
        if step is not None:
            step()
    return out, sorted(notes)


class MotionSurfaceProxy(ProxyBase):
    """Proxy of the MotionSurface object (saved files name this class: never rename it)."""
    Type = "MotionSurface"
    last_execute_seconds = None        # transient, read by bench/bench_recompute.py

    def __init__(self, obj, motion_obj=None, profile=None, t_range=None, whole=False,
                 mode=None):
        obj.Proxy = self
        prefs = preferences()
        with self.busy():
            self.add_properties(obj)
            obj.TStart, obj.TEnd = initial_t_range(t_range, motion_obj)
            obj.WholeMotion = bool(whole)
            obj.Mode = mode or prefs["shape_mode"]
            if motion_obj is not None:
                obj.Motion = motion_obj
            if profile is not None:
                obj.Profile = profile

    def add_properties(self, obj):
        add_property(obj, "App::PropertyLinkGlobal", "Motion", "Bewegflaeche",
                     "The Motion that moves the profile")
        add_property(obj, "App::PropertyLinkSubListGlobal", "Profile", "Bewegflaeche",
                     "Profile: a sketch, any object with edges, or selected edges")
        add_property(obj, "App::PropertyFloat", "TStart", "Bewegflaeche",
                     "Start of the parameter range (the surface's u = t)", -1.0)
        add_property(obj, "App::PropertyFloat", "TEnd", "Bewegflaeche",
                     "End of the parameter range", 1.0)
        add_property(obj, "App::PropertyBool", "WholeMotion", "Bewegflaeche",
                     "Sweep t over R + {inf} (a closed surface); ignores TStart/TEnd", False)
        add_property(obj, "App::PropertyEnumeration", "Mode", "Bewegflaeche",
                     "faces: a compound of faces; shell: sewn faces; solid: a closed "
                     "shell made solid")
        if list(obj.getEnumerationsOfProperty("Mode") or []) != MODES:
            obj.Mode = MODES
        add_property(obj, "App::PropertyString", "Info", "Result",
                     "Degrees and pole counts of the last surface", "", read_only=True,
                     output=True)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the surface could not be built", STATUS_OK,
                     read_only=True, output=True)

    def onChanged(self, obj, prop):
        pass

    def execute(self, obj):
        """Rebuild the shape; every refusal happens before OCC is called (see part.py,
        "What each OCC call is protected from"), every failure keeps the old shape."""
        from . import part
        start = time.perf_counter()
        try:
            if obj.Motion is None:
                raise ValueError("no Motion linked; set the Motion property")
            require_t_range(obj, obj.WholeMotion)
            if not obj.WholeMotion:
                part.check_t_range(obj.TStart, obj.TEnd, "the range TStart..TEnd")
            M = core_motion(obj.Motion)     # a bad motion is named before the profile
            part.check_degree(getattr(M, "order", 0),
                              f"the motion '{obj.Motion.Label}' (its order m is the "
                              "surface's degree in t)")
            curves = profile_curves(obj.Profile)
            for k, c in enumerate(curves):
                part.check_degree(c.degree, f"profile edge {k + 1}")
            chunks = 10 if len(curves) >= preferences()["progress_threshold"] else 1
            with progress(f"Bewegfläche {obj.Label}", chunks) as step:
                surfaces, notes = sweep_surfaces(obj.Motion, curves, (obj.TStart, obj.TEnd),
                                                 obj.WholeMotion, step, chunks)
            shape_notes = []
            shape = part.to_shape(surfaces, mode=obj.Mode, notes=shape_notes)
            notes = list(notes) + shape_notes
            if shape.isNull():
                raise ValueError("the sweep gave an empty shape")
            # shells and solids were checked by to_shape (valid, else sewn and checked)
            if obj.Mode == "faces" and not shape.isValid():
                raise ValueError("OCC reports the swept faces as invalid (check the profile "
                                 "for tiny or overlapping edges)")
        except Exception as e:          # no exception may escape a recompute
            set_invalid(obj, part.own_words(e, "the Bewegflaeche"))
            return
        replace_shape(obj, shape)
        degs = sorted({(s.degree_u, s.degree_v) for s in surfaces})
        poles = sum(s.pole_count for s in surfaces)
        info = (f"{len(surfaces)} patch(es), bidegree {', '.join(map(str, degs))}, "
                f"{poles} poles")
        if notes:
            info += "; note: " + "; ".join(notes)
        with self.busy():
            if obj.Info != info:
                obj.Info = info
        set_status(obj, STATUS_OK)
        self.last_execute_seconds = time.perf_counter() - start

    # -- console helpers -------------------------------------------------------------
    def surfaces(self, obj):
        """The pure-core NurbsSurfaces (world coordinates) of the current inputs."""
        curves = profile_curves(obj.Profile)
        return sweep_surfaces(obj.Motion, curves, (obj.TStart, obj.TEnd), obj.WholeMotion)[0]
