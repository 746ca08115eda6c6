"""The Motion document object (App::FeaturePython): one rational motion.

The motion is stored as its normal-form data of seed 000, eq. 22: the
rotation part ``d = d0 + d1 i + d2 j + d3 k`` (properties D0..D3), ``v0*``
(V0) and the translation ``v1, v2, v3`` (V1..V3), each as editable text,
lowest degree first (see :mod:`RationalMotion.app.coefficients`).  ``Family``,
``Order`` and ``Class`` are the recipe: changing them regenerates the
coefficients; editing a coefficient makes the family "custom", and after a
recompute ``Order``/``Class`` always show the true order m and class k.

The object has no shape; the view provider draws a small preview (the moving
frame at ``Time`` and the trajectories of the frame's origin and axis tips).
"""
import functools

import RationalMotion as rm
from . import coefficients as coef
from .preferences import preferences
from .properties import add_property
from .proxy import ProxyBase
from .recompute import set_status, STATUS_OK
from .t_range import require_t_range
from .transforms import placement_to_rt, rt_to_placement

COEFFICIENT_PROPERTIES = ("D0", "D1", "D2", "D3", "V0", "V1", "V2", "V3")
RECIPE_PROPERTIES = ("Family", "Order", "Class")
CUSTOM = "custom"
GENERIC = "generic"
# where the coefficients come from: typed as eq. 22 data, or derived from a 4x4 matrix
# polynomial (Satz 3, Motion.from_matrix) or a dual quaternion (Motion.from_dual_quaternion)
NORMAL_FORM, MATRIX, DUAL_QUATERNION = "normal form", "matrix", "dual quaternion"
INPUTS = [NORMAL_FORM, MATRIX, DUAL_QUATERNION]
SOURCE_PROPERTIES = {MATRIX: "MatrixEntries", DUAL_QUATERNION: "DualQuaternionParts"}
SOURCE_SIZES = {MATRIX: 16, DUAL_QUATERNION: 8}


def family_names():
    """"custom", "generic", then the named families of rm.motions.FAMILIES."""
    names = sorted(n for n in rm.motions.FAMILIES if n != GENERIC)
    return [CUSTOM, GENERIC] + names


@functools.lru_cache(maxsize=128)
def _motion_from_text(texts):
    d = [coef.parse_polynomial(texts[i], f"D{i}") for i in range(4)]
    v0 = coef.parse_polynomial(texts[4], "V0")
    v = [coef.parse_polynomial(texts[5 + i], f"V{i + 1}") for i in range(3)]
    return rm.Motion(d=d, v0=v0, v=v)


def coefficient_texts(obj):
    return tuple(str(getattr(obj, p)) for p in COEFFICIENT_PROPERTIES)


def motion_from_texts(texts):
    """rm.Motion from the 8 coefficient texts (D0..D3, V0, V1..V3); ValueError if bad."""
    return _motion_from_text(tuple(texts))


def core_motion(obj):
    """The rm.Motion of a Motion object (ValueError naming the bad property); for a
    KeyframeMotion its designed motion (an rm.design spline motion or an rm.Motion)."""
    if obj is None:
        raise ValueError("no Motion linked; set the Motion property")
    kind = getattr(getattr(obj, "Proxy", None), "Type", None)
    if kind == "KeyframeMotion":        # a motion through poses (app/keyframe_object.py)
        return obj.Proxy.motion(obj)
    if kind != "Motion":
        raise ValueError(f"'{obj.Label}' is not a Rational Motion (Motion object expected)")
    return motion_from_texts(coefficient_texts(obj))


def matrix_entry_name(i, j):
    return f"B[{i}][{j}]"


def dual_quaternion_part_name(n):
    """Names of the 8 dual-quaternion texts: p0..p3 (primal), q0..q3 (dual part)."""
    return ("p", "q")[n // 4] + str(n % 4)


@functools.lru_cache(maxsize=64)
def _motion_from_source(kind, texts):
    if kind not in SOURCE_SIZES:
        raise ValueError(f"unknown input '{kind}'; choose one of {', '.join(INPUTS)}")
    if len(texts) != SOURCE_SIZES[kind]:
        raise ValueError(f"{kind}: expected {SOURCE_SIZES[kind]} polynomial texts, got "
                         f"{len(texts)}")
    if kind == MATRIX:
        B = [[coef.parse_polynomial(texts[4 * i + j], matrix_entry_name(i, j))
              for j in range(4)] for i in range(4)]
        return rm.Motion.from_matrix(B)
    parts = [coef.parse_polynomial(texts[n], dual_quaternion_part_name(n)) for n in range(8)]
    return rm.Motion.from_dual_quaternion(parts[:4], parts[4:])


def motion_from_source(kind, texts):
    """rm.Motion from the texts of a 4x4 matrix polynomial ``B(t)`` (16 entries, row by
    row; Satz 3, eq. 10) or a dual quaternion ``P + eps Q`` (p0..p3, q0..q3; eq. 4 and 22).

    Each text is a polynomial, lowest degree first.  ValueError names the bad entry.

    >>> motion_from_source("dual quaternion", ["1, 0, 1", "0", "0", "0",
    ...                                        "0", "0", "0", "0, 2"]).order
    2
    """
    return _motion_from_source(kind, tuple(str(x) for x in texts))


def source_texts(motion, kind):
    """The texts of ``motion`` as a 4x4 matrix polynomial or a dual quaternion."""
    if kind == MATRIX:
        return [coef.format_polynomial(p) for row in motion.matrix_polynomials() for p in row]
    if kind == DUAL_QUATERNION:
        P, Q = motion.dual_quaternion()
        return [coef.format_polynomial(p) for p in list(P) + list(Q)]
    raise ValueError(f"unknown input '{kind}'; choose one of {', '.join(INPUTS)}")


def motion_texts(motion):
    """The 8 coefficient texts of an rm.Motion (exact numbers stay exact)."""
    c = motion.coefficients()
    return [coef.format_polynomial(p) for p in c["d"]] + [coef.format_polynomial(c["v0"])] + \
        [coef.format_polynomial(p) for p in c["v"]]


def family_motion(family, order=2, klass=1):
    """The rm.Motion of a family name ("generic" uses order and class)."""
    if family == GENERIC:
        return rm.motions.generic(int(order), int(klass))
    try:
        ctor = rm.motions.FAMILIES[family]
    except KeyError:
        raise ValueError(f"unknown family '{family}'; choose one of "
                         f"{', '.join(family_names())}") from None
    return ctor()


@functools.lru_cache(maxsize=None)
def family_order_class(family):
    """(m, k) of a named family with its default parameters (cached)."""
    M = family_motion(family)
    return M.order, M.klass


def frame(obj):
    """(R, tr) of the fixed frame placement."""
    return placement_to_rt(obj.FixedFrame)


def world_pose(obj, t):
    """The world Placement ``F . B(t) . F^-1`` of the moving body at parameter t."""
    M = core_motion(obj)
    R, tr = M.pose(float(t))
    F = obj.FixedFrame
    return F.multiply(rt_to_placement(R, tr)).multiply(F.inverse())


def describe(info):
    """One line of text from Motion.classify() (the Classification property)."""
    kinds = [k for k in ("spherical", "planar", "schoenflies", "translation") if info.get(k)]
    kinds = [{"schoenflies": "Schönflies"}.get(k, k) for k in kinds]
    n_inf = len(info.get("points_at_infinity", []))
    text = f"order {info['order']}, class {info['klass']}: {info.get('family', '')}"
    if kinds:
        text += "; " + ", ".join(kinds)
    text += f"; {n_inf} point(s) at infinity"
    return text


class MotionProxy(ProxyBase):
    """Proxy of the Motion object (saved files name this class: never rename it)."""
    Type = "Motion"

    def __init__(self, obj, motion=None, family=CUSTOM, t_range=None, order=None, klass=None):
        obj.Proxy = self
        prefs = preferences()
        t0, t1 = t_range if t_range is not None else prefs["t_range"]
        with self.busy():
            self.add_properties(obj)
            obj.TStart, obj.TEnd = float(t0), float(t1)
            obj.PreviewScale = prefs["preview_scale"]
        if motion is not None:
            self.set_motion(obj, motion, family)
        elif family == CUSTOM and order is None and klass is None:
            self.set_recipe(obj, "darboux")           # the default motion
        else:
            if family == CUSTOM:
                family = GENERIC
            self.set_recipe(obj, family, order, klass)

    # -- properties ----------------------------------------------------------
    def add_properties(self, obj):
        add_property(obj, "App::PropertyEnumeration", "Family", "Motion",
                     "Family of the motion; changing it regenerates the coefficients "
                     "('generic' uses Order and Class, 'custom' keeps them)")
        names = family_names()
        if list(obj.getEnumerationsOfProperty("Family") or []) != names:
            old = obj.Family if obj.getEnumerationsOfProperty("Family") else CUSTOM
            with self.busy():
                obj.Family = names
                obj.Family = old if old in names else CUSTOM
        add_property(obj, "App::PropertyInteger", "Order", "Motion",
                     "Order m: the degree of the trajectories (seed 000, Satz 6). Changing "
                     "it makes a generic motion of this order and class", 2)
        add_property(obj, "App::PropertyInteger", "Class", "Motion",
                     "Class k: the degree of the rotation part d, 0 <= k <= floor(m/2)", 1)
        tips = {"D0": "d0", "D1": "d1", "D2": "d2", "D3": "d3"}
        for name, comp in tips.items():
            add_property(obj, "App::PropertyString", name, "Coefficients",
                         f"Rotation part {comp}(t): comma-separated coefficients, lowest degree "
                         "first (3, -1/2, 0.25)", "0")
        add_property(obj, "App::PropertyString", "V0", "Coefficients",
                     "v0*(t): its real roots are where trajectories pass through infinity", "1")
        for i in (1, 2, 3):
            add_property(obj, "App::PropertyString", f"V{i}", "Coefficients",
                         f"Translation part v{i}(t), lowest degree first", "0")
        add_property(obj, "App::PropertyEnumeration", "Input", "Motion",
                     "Where the coefficients come from: the normal form (eq. 22, typed or a "
                     "family), a 4x4 matrix polynomial (Satz 3, MatrixEntries) or a dual "
                     "quaternion P + eps Q (DualQuaternionParts)")
        if list(obj.getEnumerationsOfProperty("Input") or []) != INPUTS:
            with self.busy():
                obj.Input = INPUTS
                obj.Input = NORMAL_FORM
        add_property(obj, "App::PropertyStringList", "MatrixEntries", "Input",
                     "The 16 entries of B(t), row by row, each a polynomial lowest degree "
                     "first; first row (B00, 0, 0, 0), B[1:,1:]/B00 a rotation (Satz 3)")
        add_property(obj, "App::PropertyStringList", "DualQuaternionParts", "Input",
                     "p0..p3 (primal) then q0..q3 (dual part) of P + eps Q, each a "
                     "polynomial lowest degree first; Study condition p0 q0 + p.q = 0")
        add_property(obj, "App::PropertyFloat", "TStart", "Range",
                     "Start of the parameter range (previews, default for sweeps)", -1.0)
        add_property(obj, "App::PropertyFloat", "TEnd", "Range",
                     "End of the parameter range", 1.0)
        add_property(obj, "App::PropertyPlacement", "FixedFrame", "Placement",
                     "Placement of the fixed frame: the world image of p is F.B(t).F^-1.p")
        add_property(obj, "App::PropertyFloat", "Time", "Preview",
                     "Parameter t of the moving frame shown in the preview", 0.0,
                     no_recompute=True)
        add_property(obj, "App::PropertyLength", "PreviewScale", "Preview",
                     "Length of the moving frame's axes in the preview", 10.0,
                     no_recompute=True)
        add_property(obj, "App::PropertyString", "Classification", "Result",
                     "Order, class and type, computed from the coefficients", "",
                     read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the motion is invalid", STATUS_OK, read_only=True,
                     output=True)

    # -- recipe ----------------------------------------------------------------
    def set_motion(self, obj, motion, family=CUSTOM):
        """Store an rm.Motion (its normal form) as coefficient texts."""
        texts = motion_texts(motion)
        with self.busy():
            for name, text in zip(COEFFICIENT_PROPERTIES, texts):
                if getattr(obj, name) != text:
                    setattr(obj, name, text)
            obj.Family = family if family in family_names() else CUSTOM
            obj.Order, obj.Class = motion.order, motion.klass

    def set_source(self, obj, kind, texts=None):
        """Derive the coefficients from a matrix polynomial or a dual quaternion.

        ``texts``: the 16 entries of B(t) (row by row) or p0..p3, q0..q3, as texts or
        coefficient lists; None keeps the stored ones (if none are stored, those of
        the current motion).  ``kind`` "normal form" only
        switches the input back.  Returns True on success; on bad input the
        coefficients are kept and the Status says why (the Report view shows it).
        """
        if kind == NORMAL_FORM:
            with self.busy():
                obj.Input = NORMAL_FORM
            return True
        if kind not in SOURCE_PROPERTIES:
            raise ValueError(f"unknown input '{kind}'; choose one of {', '.join(INPUTS)}")
        prop = SOURCE_PROPERTIES[kind]
        if texts is None:
            texts = list(getattr(obj, prop))
            if len(texts) != SOURCE_SIZES[kind]:
                try:        # nothing typed yet: start from the current motion
                    texts = source_texts(core_motion(obj), kind)
                except ValueError:
                    pass
        else:
            texts = [t if isinstance(t, str) else coef.format_polynomial(list(
                getattr(t, "coeffs", t) if not isinstance(t, (int, float)) else [t]))
                for t in texts]
        with self.busy():
            if list(getattr(obj, prop)) != texts:
                setattr(obj, prop, texts)
            obj.Input = kind
        try:
            motion = motion_from_source(kind, texts)
        except ValueError as e:
            set_status(obj, f"Invalid: {e}; the coefficients were kept", error=True)
            return False
        self.set_motion(obj, motion, CUSTOM)
        with self.busy():
            obj.Input = kind
        obj.touch()
        return True

    def set_recipe(self, obj, family, order=None, klass=None):
        """Regenerate the coefficients from a family (and Order/Class for 'generic').

        Returns True on success; on a bad choice the coefficients are kept, the
        Status says why and the Report view shows it.
        """
        order = obj.Order if order is None else int(order)
        klass = obj.Class if klass is None else int(klass)
        if family == CUSTOM:
            with self.busy():
                obj.Family = CUSTOM
            return True
        with self.busy():
            obj.Input = NORMAL_FORM
        try:
            motion = family_motion(family, order, klass)
        except ValueError as e:
            set_status(obj, f"Invalid: {e}; the coefficients were kept", error=True)
            with self.busy():
                obj.Order, obj.Class = order, klass
            return False
        self.set_motion(obj, motion, family)
        obj.touch()
        return True

    def onChanged(self, obj, prop):
        if self.ignore_change(obj):
            return
        if prop == "Family":
            self.set_recipe(obj, obj.Family)
        elif prop in ("Order", "Class"):
            self.set_recipe(obj, GENERIC)
        elif prop in COEFFICIENT_PROPERTIES:
            with self.busy():
                if obj.Family != CUSTOM:
                    obj.Family = CUSTOM
                if obj.Input != NORMAL_FORM:     # typed coefficients override the source
                    obj.Input = NORMAL_FORM
        elif prop == "Input" and obj.Input != NORMAL_FORM:
            self.set_source(obj, obj.Input)
        elif prop in SOURCE_PROPERTIES.values() and \
                SOURCE_PROPERTIES.get(obj.Input) == prop:
            self.set_source(obj, obj.Input)

    # -- recompute -------------------------------------------------------------
    def execute(self, obj):
        try:
            if obj.Input != NORMAL_FORM:
                # the stored source must still give these coefficients (old files, macros)
                motion = motion_from_source(obj.Input,
                                            list(getattr(obj, SOURCE_PROPERTIES[obj.Input])))
                if motion_texts(motion) != list(coefficient_texts(obj)):
                    self.set_motion(obj, motion, CUSTOM)
            M = core_motion(obj)
            require_t_range(obj)
            text = describe(self.classify(obj))
        except Exception as e:          # no exception may escape a recompute
            set_status(obj, f"Invalid: {e}", error=True)
            return
        with self.busy():
            if (obj.Order, obj.Class) != (M.order, M.klass):
                obj.Order, obj.Class = M.order, M.klass
            if obj.Classification != text:
                obj.Classification = text
        set_status(obj, STATUS_OK)

    # -- console helpers -----------------------------------------------------------
    def motion(self, obj):
        """The rm.Motion (pure core object) of this document object."""
        return core_motion(obj)

    def classify(self, obj):
        """rm.Motion.classify() of this motion (cached per coefficient set)."""
        return _classify_cached(coefficient_texts(obj))

    def pose(self, obj, t):
        """World Placement of the moving body at parameter t."""
        return world_pose(obj, t)


@functools.lru_cache(maxsize=64)
def _classify_cached(texts):
    return motion_from_texts(texts).classify()


def _fmt_number(x):
    try:
        z = complex(x)
    except (TypeError, ValueError):
        return str(x)
    if z.imag == 0 or abs(z.imag) <= 1e-12 * max(1.0, abs(z.real)):
        r = z.real
        return "inf" if r in (float("inf"), float("-inf")) else f"{r:.6g}"
    return f"{z.real:.6g}{z.imag:+.6g}i"


def _fmt_vector(v):
    if v is None:
        return "-"
    return "(" + ", ".join(_fmt_number(c) for c in v) + ")"


def classification_text(info):
    """Readable lines of Motion.classify(): m, k, type and points at infinity."""
    yes = {True: "yes", False: "no"}
    lines = [f"order m = {info['order']}, class k = {info['klass']}"
             f" (Q-motion degree {info.get('degree', info['order'] + info['klass'])})",
             f"family: {info.get('family', '')}",
             f"spherical: {yes[bool(info.get('spherical'))]}"
             + (f", fixed point {_fmt_vector(info.get('centre'))}" if info.get("spherical")
                else ""),
             f"planar: {yes[bool(info.get('planar'))]}"
             + (f", plane normal {_fmt_vector(info.get('plane_normal'))}" if info.get("planar")
                else ""),
             f"Schönflies: {yes[bool(info.get('schoenflies'))]}"
             + (f", axis {_fmt_vector(info.get('axis'))}" if info.get("axis") is not None
                else ""),
             f"translation: {yes[bool(info.get('translation'))]}"]
    pts = info.get("points_at_infinity") or []
    lines.append(f"points at infinity (m - 2k = {info['order'] - 2 * info['klass']}): "
                 f"{len(pts)}")
    for t, direction in pts:
        lines.append(f"  t = {_fmt_number(t)}: direction {_fmt_vector(direction)}")
    return lines
