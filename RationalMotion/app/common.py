"""Helpers shared by the document objects: properties, status, frames, profiles.

No Qt here: everything works in ``freecadcmd``.

The fixed frame.  A Motion carries a placement ``F`` of its fixed frame.  The
motion ``B(t)`` acts in the coordinates of that frame, and a profile drawn in
the document (world coordinates ``p_w``) is read in the same frame, so the
world image is ``F . B(t) . F^-1 . p_w``.  With ``F`` the identity this is the
plain Bewegfläche ``x(t, v) = B(t) . p(v)`` (seed 000 §5).
"""
import contextlib

import numpy as np

import FreeCAD

PARAM_PATH = "User parameter:BaseApp/Preferences/Mod/RationalMotion"

# property attribute bits (App::PropertyType)
PROP_READONLY = 1
PROP_OUTPUT = 8
PROP_NORECOMPUTE = 16

STATUS_OK = "OK"


# ---------------------------------------------------------------------------
# preferences (the page is resources/ui/preferences.ui)
def preferences():
    """The user's defaults from the preferences page (with fallbacks)."""
    p = FreeCAD.ParamGet(PARAM_PATH)
    t0 = p.GetFloat("DefaultTStart", -1.0)
    t1 = p.GetFloat("DefaultTEnd", 1.0)
    if not t0 < t1:
        t0, t1 = -1.0, 1.0
    return {
        "preview_samples": max(4, p.GetInt("PreviewSamples", 64)),
        "t_range": (t0, t1),
        "preview_scale": p.GetFloat("PreviewScale", 10.0) or 10.0,
        "shape_mode": ("faces", "shell", "solid")[min(2, max(0, p.GetInt("ShapeMode", 0)))],
        "progress_threshold": max(1, p.GetInt("ProgressThreshold", 20)),
    }


# ---------------------------------------------------------------------------
# properties
def add_property(obj, type_, name, group, tooltip, default=None, read_only=False,
                 hidden=False, output=False, no_recompute=False):
    """Add ``name`` unless it exists (idempotent, so old files gain new properties).

    Returns True when the property was created (and the default set).
    """
    if name in obj.PropertiesList:
        return False
    attr = (PROP_OUTPUT if output else 0) | (PROP_NORECOMPUTE if no_recompute else 0)
    obj.addProperty(type_, name, group, tooltip, attr)
    if default is not None:
        setattr(obj, name, default)
    mode = (1 if read_only else 0) | (2 if hidden else 0)
    if mode:
        obj.setEditorMode(name, mode)
    return True


def set_status(obj, text, error=False):
    """Write ``obj.Status``; errors also go to the Report view (never raised)."""
    if "Status" in obj.PropertiesList and obj.Status != text:
        obj.Status = text
    if error:
        FreeCAD.Console.PrintError(f"{obj.Label}: {text}\n")


def set_invalid(obj, error, what="shape"):
    """Status 'Invalid: <error>' after a failed recompute (saying that the previous
    shape, or ``what``, stays when there is one); for the ``except`` of ``execute``."""
    kept = f"; keeping the previous {what}" if not obj.Shape.isNull() else ""
    set_status(obj, f"Invalid: {error}{kept}", error=True)


def replace_shape(obj, shape):
    """``obj.Shape = shape`` keeping ``obj.Placement`` (assigning a Shape resets it)."""
    pl = obj.Placement
    obj.Shape = shape
    obj.Placement = pl


def require_t_range(obj, whole=False):
    """Raise ValueError unless obj.TStart < obj.TEnd (not needed for the whole motion)."""
    if not whole and not obj.TStart < obj.TEnd:
        raise ValueError(f"TStart={obj.TStart} must be smaller than TEnd={obj.TEnd}")


def initial_t_range(t_range, motion_obj=None):
    """(t0, t1) as floats: ``t_range``, else the motion's range, else the preference."""
    if t_range is None:
        t_range = ((motion_obj.TStart, motion_obj.TEnd) if motion_obj is not None
                   else preferences()["t_range"])
    return float(t_range[0]), float(t_range[1])


def is_valid(obj):
    """True if the object's last recompute succeeded (its Status is OK)."""
    return getattr(obj, "Status", STATUS_OK) == STATUS_OK


def proxy_type(obj):
    """The ``Type`` tag of a RationalMotion proxy (e.g. "Motion"), or None."""
    return getattr(getattr(obj, "Proxy", None), "Type", None)


# proxies that supply a motion (core_motion, classify, pose): typed or through keyframes
MOTION_TYPES = ("Motion", "KeyframeMotion")


def is_motion(obj):
    return obj is not None and proxy_type(obj) in MOTION_TYPES


class ProxyBase:
    """Persistence common to every proxy: a small JSON-able state.

    FreeCAD 0.20 calls ``__getstate__/__setstate__``, 0.21 and 1.x call
    ``dumps/loads``; both are defined and return the same data.  Nothing but
    the type tag and a version is stored: the geometry lives in properties.
    """
    Type = None
    Version = 1
    _busy = False          # transient: True while the proxy sets its own properties

    def dumps(self):
        return {"Type": self.Type, "Version": self.Version}

    def loads(self, state):
        if isinstance(state, dict):
            self.Version = state.get("Version", 1)
        return None

    def __getstate__(self):
        return self.dumps()

    def __setstate__(self, state):
        return self.loads(state)

    @contextlib.contextmanager
    def busy(self):
        """Property changes made by the proxy itself (not reactions to the user)."""
        old = self._busy
        self._busy = True
        try:
            yield
        finally:
            self._busy = old

    def ignore_change(self, obj):
        """onChanged reactions are off while restoring, undoing or self-updating."""
        if self._busy or "Restore" in obj.State:
            return True
        doc = getattr(obj, "Document", None)
        return bool(doc is not None and getattr(doc, "Transacting", False))

    def onDocumentRestored(self, obj):
        with self.busy():
            self.add_properties(obj)

    def add_properties(self, obj):  # pragma: no cover - overridden
        raise NotImplementedError


# ---------------------------------------------------------------------------
# frames and rigid transforms of NURBS data (numpy only)
def placement_to_rt(placement):
    """``(R, tr)`` of a FreeCAD Placement, ``x -> R x + tr``."""
    m = placement.toMatrix()
    R = np.array([[m.A11, m.A12, m.A13], [m.A21, m.A22, m.A23], [m.A31, m.A32, m.A33]])
    tr = np.array([m.A14, m.A24, m.A34])
    return R, tr


def rt_to_placement(R, tr):
    """The FreeCAD Placement of ``x -> R x + tr`` (R a rotation)."""
    R = np.asarray(R, dtype=float)
    tr = np.asarray(tr, dtype=float)
    m = FreeCAD.Matrix(R[0, 0], R[0, 1], R[0, 2], tr[0],
                       R[1, 0], R[1, 1], R[1, 2], tr[1],
                       R[2, 0], R[2, 1], R[2, 2], tr[2],
                       0, 0, 0, 1)
    return FreeCAD.Placement(m)


def is_identity(R, tr, tol=1e-15):
    return np.allclose(R, np.eye(3), rtol=0, atol=tol) and np.allclose(tr, 0, rtol=0, atol=tol)


def transform_curve(curve, R, tr):
    """A NurbsCurve moved by ``x -> R x + tr`` (exact: weights and knots unchanged)."""
    if is_identity(R, tr):
        return curve
    cls = type(curve)
    return cls(curve.degree, curve.knots, curve.poles @ np.asarray(R).T + tr, curve.weights)


def transform_surface(surface, R, tr):
    """A NurbsSurface moved by ``x -> R x + tr``."""
    if is_identity(R, tr):
        return surface
    cls = type(surface)
    return cls(surface.degree_u, surface.degree_v, surface.knots_u, surface.knots_v,
               surface.poles @ np.asarray(R).T + tr, surface.weights)


def flatten(items):
    """Nested lists/tuples of NURBS objects -> a flat list."""
    out = []
    stack = [items]
    while stack:
        x = stack.pop()
        if isinstance(x, (list, tuple)):
            stack.extend(reversed(x))
        elif x is not None:
            out.append(x)
    return out


# ---------------------------------------------------------------------------
# links
def container_placement(obj):
    """Placement of the containers (Part, Body) around ``obj``: global * local^-1."""
    try:
        glob = obj.getGlobalPlacement()
        local = obj.Placement
    except Exception:           # no Placement: nothing to apply
        return FreeCAD.Placement()
    return glob.multiply(local.inverse())


def linked_shape(obj, subs=()):
    """The shape of ``obj`` (or of its sub-elements), in global coordinates."""
    import Part
    if not hasattr(obj, "Shape"):
        raise ValueError(f"'{obj.Label}' has no shape; select a sketch, a wire or edges")
    shape = obj.Shape
    if shape.isNull():
        raise ValueError(f"'{obj.Label}' has an empty shape: a profile needs edges (lines, "
                         "arcs, circles, B-splines); points and construction geometry do not "
                         "count. Draw curves, or recompute the object")
    subs = [s for s in (subs or ()) if s]
    if subs:
        elements = []
        for s in subs:
            try:
                elements.append(shape.getElement(s))
            except Exception:
                raise ValueError(f"'{obj.Label}' has no sub-element '{s}' any more (the "
                                 "geometry changed?); select the profile again") from None
        shape = elements[0] if len(elements) == 1 else Part.Compound(elements)
    else:
        shape = shape.copy()
    extra = container_placement(obj)
    if not extra.isIdentity():
        shape = shape.copy()
        shape.Placement = extra.multiply(shape.Placement)
    return shape


def link_sub_items(value):
    """Normalize a PropertyLinkSubList value to ``[(obj, [subs...]), ...]``."""
    out = []
    for item in value or []:
        if isinstance(item, (list, tuple)):
            obj = item[0]
            subs = item[1] if len(item) > 1 else ()
            if isinstance(subs, str):
                subs = [subs]
            out.append((obj, [s for s in subs if s]))
        else:
            out.append((item, []))
    return out


@contextlib.contextmanager
def progress(text, steps, threshold=2):
    """FreeCAD's progress indicator (status bar / console) for ``steps >= threshold``."""
    bar = None
    if steps >= threshold:
        try:
            bar = FreeCAD.Base.ProgressIndicator()
            bar.start(text, steps)
        except Exception:
            bar = None

    def step():
        if bar is not None:
            bar.next()
    try:
        yield step
    finally:
        if bar is not None:
            bar.stop()
