"""The KeyframeMotion document object (App::FeaturePython): a motion through poses.

Motion design (issue 9, MATH.md §6): the poses are the Placements of linked
document objects (datum coordinate systems, PartDesign/Part LCS, App::Link, Part
features, sketches; their global placements, so containers count) or, when
nothing is linked, the ``Poses`` list.  ``Kind`` chooses

* ``spline``: :func:`RationalMotion.design.spline`, a piecewise rational motion,
  ``C^r`` (``Continuity``) as homogeneous polynomials, of order ``2k`` where
  ``k = Degree`` (0: ``Continuity + 1``); ``Closed`` returns to the first pose;
* ``polynomial``: :func:`RationalMotion.design.interpolate`, one rational
  motion of the smallest class that reaches the poses (``Class`` 0) or the
  given one.

``Parametrization``: ``poses`` (the default of :func:`RationalMotion.design.default_params`:
accumulated rotation angle plus travelled distance over the model size, on
[0, 1] for splines and [-1, 1] for a polynomial motion), ``uniform`` (equal
steps on the same range) or ``custom`` (``Parameters``).  The keyframes are
links, so moving one recomputes this object and everything built on it.

The object is used wherever a Motion is (Bewegfläche, Trajectory, Animate,
Classify): its proxy offers the same ``motion(obj)``, ``classify(obj)`` and
``pose(obj, t)`` as the Motion proxy, and :func:`~RationalMotion.app.motion_object.core_motion`
returns its motion.  Poses are world placements, so ``FixedFrame`` is the
identity.
"""
import functools

import numpy as np

import FreeCAD

import RationalMotion as rm
from .preferences import preferences
from .properties import add_property
from .proxy import ProxyBase
from .recompute import set_status, STATUS_OK
from .transforms import placement_to_rt

KINDS = ["spline", "polynomial"]
PARAMETRIZATIONS = ["poses", "uniform", "custom"]
TYPE = "KeyframeMotion"


def placement_of(obj):
    """The global Placement of a keyframe object; ValueError if it has none."""
    if isinstance(obj, FreeCAD.Placement):
        return obj
    if obj is None:
        raise ValueError("a keyframe link points to a deleted object; pick the keyframes "
                         "again")
    if not hasattr(obj, "Placement") or not isinstance(getattr(obj, "Placement", None),
                                                       FreeCAD.Placement):
        raise ValueError(f"'{obj.Label}' has no Placement, so it gives no pose; pick datum "
                         "coordinate systems (LCS), links, Part features or sketches")
    try:
        return obj.getGlobalPlacement()
    except Exception:
        return obj.Placement


def pose_matrix(placement):
    """The 4x4 Cartesian matrix ``[[R, c], [0, 1]]`` of a Placement (design's pose)."""
    R, tr = placement_to_rt(placement)
    M = np.eye(4)
    M[:3, :3] = R
    M[:3, 3] = tr
    return M


def _key(M):
    return tuple(float(x) for x in np.asarray(M).ravel())


def uniform_params(n, kind, closed):
    """n (n + 1 if closed) equal steps on [0, 1] (spline) or [-1, 1] (polynomial)."""
    count = n + 1 if closed else n
    lo = 0.0 if kind == "spline" else -1.0
    return [lo + (1.0 - lo) * i / (count - 1) for i in range(count)]


@functools.lru_cache(maxsize=64)
def _design(poses, kind, continuity, degree, klass, closed, parametrization, params):
    mats = [np.array(p).reshape(4, 4) for p in poses]
    n = len(mats)
    if n < 2:
        raise ValueError(f"a motion through poses needs at least 2 poses, got {n}; pick 2 "
                         "or more objects with a Placement")
    if kind not in KINDS:
        raise ValueError(f"Kind '{kind}' unknown; choose one of {', '.join(KINDS)}")
    if kind == "polynomial" and closed:
        raise ValueError("a closed motion needs Kind 'spline' (a polynomial motion does not "
                         "return to its first pose); switch Closed off or use a spline")
    if parametrization == "uniform":
        ps = uniform_params(n, kind, closed)
    elif parametrization == "custom":
        ps = list(params)
        want = n + 1 if closed else n
        if len(ps) != want:
            raise ValueError(f"Parameters has {len(ps)} value(s) for {n} poses; give {want} "
                             "increasing values" + (" (the last is the return to the first "
                                                    "pose)" if closed else ""))
    elif parametrization == "poses":
        ps = None
    else:
        raise ValueError(f"Parametrization '{parametrization}' unknown; choose one of "
                         f"{', '.join(PARAMETRIZATIONS)}")
    from RationalMotion import design
    if kind == "spline":
        return design.spline(mats, params=ps, degree=degree or None,
                                continuity=int(continuity), closed=bool(closed))
    return design.interpolate(mats, params=ps, klass=klass or None)


def keyframe_placements(obj):
    """The world Placements of the keyframes (links, else the Poses list)."""
    links = list(obj.Keyframes or [])
    if links:
        return [placement_of(o) for o in links]
    return list(obj.Poses or [])


def design_motion(obj):
    """The rm motion (SplineMotion or Motion) of a KeyframeMotion object."""
    pls = keyframe_placements(obj)
    poses = tuple(_key(pose_matrix(p)) for p in pls)
    return _design(poses, obj.Kind, int(obj.Continuity), int(obj.Degree), int(obj.Klass),
                   bool(obj.Closed), obj.Parametrization,
                   tuple(float(x) for x in obj.Parameters))


def classify_design(motion):
    """A Motion.classify()-like dict for a designed motion (spline: per-piece summary)."""
    if isinstance(motion, rm.Motion):
        return motion.classify()
    pieces = motion.pieces
    return {"order": motion.order, "klass": motion.klass,
            "degree": motion.order + motion.klass,
            "family": f"rational spline motion, {len(pieces)} piece(s), C^{motion.continuity}"
                      + (", closed" if motion.closed else ""),
            "spherical": False, "planar": False, "schoenflies": False, "translation": False,
            "points_at_infinity": []}


def describe_design(motion):
    info = classify_design(motion)
    text = f"order {info['order']}, class {info['klass']}: {info.get('family', '')}"
    if isinstance(motion, rm.Motion):
        text += f"; {len(info.get('points_at_infinity', []))} point(s) at infinity"
    return text


class KeyframeMotionProxy(ProxyBase):
    """Proxy of the KeyframeMotion object (saved files name this class: never rename it)."""
    Type = TYPE

    def __init__(self, obj, keyframes=(), kind="spline", continuity=2, closed=False,
                 parametrization="poses", params=None, degree=0, klass=0):
        obj.Proxy = self
        with self.busy():
            self.add_properties(obj)
            objs = [k for k in keyframes if not isinstance(k, FreeCAD.Placement)]
            pls = [k for k in keyframes if isinstance(k, FreeCAD.Placement)]
            if objs and pls:
                raise ValueError("give either document objects or Placements as keyframes, "
                                 "not both")
            for o in objs:
                placement_of(o)             # a clear error before anything is linked
            obj.Keyframes = objs
            obj.Poses = pls
            obj.Kind = kind
            obj.Continuity = int(continuity)
            obj.Closed = bool(closed)
            obj.Degree = int(degree)
            obj.Klass = int(klass)
            if params is not None:
                obj.Parametrization = "custom"
                obj.Parameters = [float(x) for x in params]
            else:
                obj.Parametrization = parametrization
            obj.PreviewScale = preferences()["preview_scale"]

    def add_properties(self, obj):
        add_property(obj, "App::PropertyLinkListGlobal", "Keyframes", "Keyframes",
                     "Objects whose (global) Placements are the poses, in order: LCS, "
                     "datum coordinate systems, links, Part features, sketches")
        add_property(obj, "App::PropertyPlacementList", "Poses", "Keyframes",
                     "The poses when no Keyframes are linked (world placements)")
        add_property(obj, "App::PropertyEnumeration", "Kind", "Motion",
                     "spline: a C^r rational spline motion through any number of poses; "
                     "polynomial: one rational motion of the smallest class")
        if list(obj.getEnumerationsOfProperty("Kind") or []) != KINDS:
            obj.Kind = KINDS
        add_property(obj, "App::PropertyInteger", "Continuity", "Motion",
                     "Spline continuity r: B(t) is C^r as homogeneous polynomials (knot "
                     "multiplicity m - r in the Bewegfläche)", 2)
        add_property(obj, "App::PropertyInteger", "Degree", "Motion",
                     "Spline degree k of the rotation part (order m = 2k); 0: Continuity + 1",
                     0)
        add_property(obj, "App::PropertyInteger", "Klass", "Motion",
                     "Polynomial kind: class k of the motion; 0: the smallest that reaches "
                     "the poses", 0)
        add_property(obj, "App::PropertyBool", "Closed", "Motion",
                     "Spline: return to the first pose with the same continuity", False)
        add_property(obj, "App::PropertyEnumeration", "Parametrization", "Motion",
                     "poses: accumulated rotation angle plus distance; uniform: equal steps; "
                     "custom: the Parameters list")
        if list(obj.getEnumerationsOfProperty("Parametrization") or []) != PARAMETRIZATIONS:
            obj.Parametrization = PARAMETRIZATIONS
        add_property(obj, "App::PropertyFloatList", "Parameters", "Motion",
                     "Parameter t of each pose (increasing; one more for Closed); computed "
                     "unless Parametrization is custom")
        add_property(obj, "App::PropertyFloat", "TStart", "Range",
                     "Start of the parameter range (the first pose's parameter)", 0.0,
                     read_only=True, output=True)
        add_property(obj, "App::PropertyFloat", "TEnd", "Range",
                     "End of the parameter range (the last pose's parameter)", 1.0,
                     read_only=True, output=True)
        add_property(obj, "App::PropertyPlacement", "FixedFrame", "Placement",
                     "Fixed frame (the identity: the keyframes are world placements)",
                     read_only=True)
        add_property(obj, "App::PropertyFloat", "Time", "Preview",
                     "Parameter t of the moving frame shown in the preview", 0.0,
                     no_recompute=True)
        add_property(obj, "App::PropertyLength", "PreviewScale", "Preview",
                     "Length of the frames' axes in the preview", 10.0, no_recompute=True)
        add_property(obj, "App::PropertyInteger", "Order", "Result",
                     "Order m of the motion: the degree of the trajectories", 0,
                     read_only=True, output=True)
        add_property(obj, "App::PropertyInteger", "Class", "Result",
                     "Class k: the degree of the rotation part", 0, read_only=True,
                     output=True)
        add_property(obj, "App::PropertyString", "Classification", "Result",
                     "Order, class and kind of the motion", "", read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why no motion goes through the poses", STATUS_OK,
                     read_only=True, output=True)

    def onChanged(self, obj, prop):
        pass

    def execute(self, obj):
        try:
            M = design_motion(obj)
        except Exception as e:          # no exception may escape a recompute
            set_status(obj, f"Invalid: {e}", error=True)
            return
        t0, t1 = (float(x) for x in M.t_range)
        params = [float(x) for x in (M.params if hasattr(M, "params") else [t0, t1])]
        text = describe_design(M)
        with self.busy():
            for name, value in (("Order", M.order), ("Class", M.klass), ("TStart", t0),
                                ("TEnd", t1), ("Classification", text)):
                if getattr(obj, name) != value:
                    setattr(obj, name, value)
            if obj.Parametrization != "custom" and list(obj.Parameters) != params:
                obj.Parameters = params
            if not t0 <= obj.Time <= t1:
                obj.Time = t0
        set_status(obj, STATUS_OK)

    # -- the accessors of a Motion proxy -----------------------------------------------
    def motion(self, obj):
        """The rm motion (rm.design SplineMotion or rm.Motion) through the keyframes."""
        return design_motion(obj)

    def classify(self, obj):
        return classify_design(design_motion(obj))

    def pose(self, obj, t):
        from .transforms import rt_to_placement
        R, tr = design_motion(obj).pose(float(t))
        return rt_to_placement(R, tr)
