"""The EquiformMotion and PolePlan document objects (issue 6; MATH.md §5).

Pole plans (Polpläne) of planar equiform (similarity) motions after
W. Wunderlich, *Polkonfigurationen in der äquiformen Kinematik* (1987, seed
``002``); the mathematics is :mod:`RationalMotion.equiform`.

* **EquiformMotion** (App::FeaturePython, no shape): the motion
  ``z = (a(t) z' + b(t)) / d(t)`` (1.1) in complex notation.  The properties
  ``A``, ``B`` and ``D`` hold the coefficients of ``a``, ``b`` and the
  (usually constant) denominator ``d`` as editable text, lowest degree first,
  complex numbers allowed: ``"1, 1j"`` is ``a = 1 + i t``, ``"0.5j, 1+2j"`` is
  ``0.5i + (1 + 2i) t``.  ``Pole`` and ``SpiralConstant`` show ``p`` (2.2) and
  ``c = a'/a`` (2.3) at ``Time``.
* **PolePlan** (Part::FeaturePython): links 1..8 EquiformMotion objects (the
  moving systems ``1 .. n-1``; the fixed frame is system ``0``) and draws, at
  time ``Time``, in the plane z = 0: the relative poles ``Pab`` (3.2) and the
  target points ``sabc`` (3.7) and four-poles ``Vabcd`` (5.4) as vertices, the
  three-pole circles ``Qabc`` (4.7, 4.8), the Apollonius circles ``Rab``
  (3.4-3.6, optional) and the target lines ``Labcd`` (Satz 2) as edges.
  Circles and lines are clipped to a disc of radius ``Extent`` (0: chosen
  from the poles) so that the picture stays finite.  ``Labels``/``LabelPoints``
  name the vertices in the order they come first in the shape, ``EdgeLabels``
  the edges; ``Elements`` is the whole plan as text (also the elements that
  are not finite points, e.g. a target point at infinity), ``MaxViolation``
  the largest residual of :func:`RationalMotion.equiform.check_plan`.

The limit: a pole plan takes at most ``MAX_MOTIONS`` = 8 linked motions (the
issue: "It links up to 8 equiform motions"); with more, the object is marked
invalid and says how many to remove.  As every object of the workbench, a
failed recompute keeps the previous shape and all result properties
unchanged (never a half-built drawing) and says why in ``Status``.

>>> import FreeCAD                                                  # doctest: +SKIP
>>> from RationalMotion.app.equiform_objects import make_equiform_motion, make_pole_plan
>>> m1 = make_equiform_motion(doc, a=[1, 1j], b=[0, 1])             # doctest: +SKIP
>>> m2 = make_equiform_motion(doc, a=[2, 1], b=[1, 1])              # doctest: +SKIP
>>> plan = make_pole_plan(doc, [m1, m2], t=0)                       # doctest: +SKIP
>>> plan.Labels                                                     # doctest: +SKIP
['P01', 'P02', 'P12', 's012']
"""
import cmath
import functools
import itertools
import math
import numbers
import re

import FreeCAD

from .. import equiform as eq
from . import coefficients as coef
from .properties import add_property
from .proxy import ProxyBase, proxy_type
from .recompute import set_status, set_invalid, replace_shape, STATUS_OK
from .t_range import require_t_range
from .make import transaction, attach_view_provider as _attach_view_provider

__all__ = ["EquiformMotionProxy", "PolePlanProxy", "make_equiform_motion", "make_pole_plan",
           "parse_complex_polynomial", "format_complex_polynomial", "core_equiform",
           "core_plan", "is_equiform_motion", "is_pole_plan", "MAX_MOTIONS"]

#: Most EquiformMotion objects one PolePlan links (equiform.MAX_SYSTEMS; the
#: fixed frame comes on top as system 0).
MAX_MOTIONS = eq.MAX_SYSTEMS

COEFFICIENT_PROPERTIES = ("A", "B", "D")

# arcs and chords shorter than this fraction of the drawing radius are not drawn
_TINY = 1e-12


# ---------------------------------------------------------------------------
# coefficient text with complex numbers
def parse_complex_number(text, what="coefficient"):
    """One coefficient: ``3``, ``-1/2`` (exact), ``0.25`` (float), ``1+2j``, ``0.5j``, ``2i``.

    >>> parse_complex_number("1 + 2j"), parse_complex_number("-1/2"), parse_complex_number("3i")
    ((1+2j), Fraction(-1, 2), 3j)
    """
    s = str(text).strip()
    try:
        return coef.parse_number(s, what)
    except ValueError as exc:
        real_error = exc
    compact = s.replace(" ", "").replace("\t", "")
    if re.fullmatch(r"\(?[0-9.eE+\-ij]+\)?", compact) and re.search(r"[ij]", compact):
        try:
            z = complex(compact.replace("i", "j"))
        except ValueError:
            z = None
        if z is not None:
            if not cmath.isfinite(z):
                raise ValueError(f"{what}: '{s}' is not a finite number")
            return z
    if "/" in s and re.search(r"[ij]", s):
        raise ValueError(f"{what}: could not read '{s}'; fractions are exact reals only, "
                         "write a complex coefficient with decimals, e.g. 0.5+0.25j")
    if "could not read" not in str(real_error):     # 1/0, inf: the real parser's message
        raise real_error
    raise ValueError(f"{what}: could not read '{s}' as a number; write numbers like 3, -1/2, "
                     "0.25, 1+2j or 0.5j, separated by commas, lowest degree first") from None


def parse_complex_polynomial(text, what="polynomial"):
    """Comma- (or semicolon-) separated complex coefficients, lowest degree first.

    ``[0]`` for an empty text.  ValueError names the term that could not be read.

    >>> parse_complex_polynomial("1, 1j")
    [1, 1j]
    >>> parse_complex_polynomial("[0.5j; 1+2j, -1/3]")
    [0.5j, (1+2j), Fraction(-1, 3)]
    """
    s = "" if text is None else str(text).strip()
    if s.startswith("[") and s.endswith("]"):
        s = s[1:-1].strip()
    if not s:
        return [0]
    out = []
    for i, part in enumerate(re.split(r"[,;]", s)):
        if not part.strip():
            raise ValueError(f"{what}: term {i + 1} of '{text}' is empty; remove the extra "
                             "comma or write 0")
        out.append(parse_complex_number(part, f"{what}, term {i + 1} (coefficient of t^{i})"))
    return out


def _format_part(x):
    x = float(x)
    return str(int(x)) if x.is_integer() and abs(x) < 1e15 else repr(x)


def _format_coefficient(c):
    if isinstance(c, str):
        parse_complex_number(c)             # ValueError if unreadable
        return c.strip()
    if isinstance(c, bool) or not isinstance(c, numbers.Number):
        raise ValueError(f"coefficient {c!r} is not a number; give int, Fraction, float or "
                         "complex coefficients (or a text like '1, 1j')")
    if isinstance(c, numbers.Complex) and not isinstance(c, numbers.Real):
        z = complex(c)
        if not cmath.isfinite(z):
            raise ValueError(f"coefficient {c!r} is not finite")
        if z.imag == 0:
            return repr(z.real)
        im = _format_part(z.imag) + "j"
        if z.real == 0:
            return im
        return _format_part(z.real) + ("" if im.startswith("-") else "+") + im
    if isinstance(c, numbers.Real) and not math.isfinite(float(c)):
        raise ValueError(f"coefficient {c!r} is not finite")
    return coef.format_polynomial([c])


def format_complex_polynomial(coeffs):
    """Coefficient text of a list of numbers (the inverse of :func:`parse_complex_polynomial`).

    A string is returned as it is (stripped).

    >>> format_complex_polynomial([1, 1j, 0.5 - 2j])
    '1, 1j, 0.5-2j'
    """
    if isinstance(coeffs, str):
        return coeffs.strip()
    try:
        items = list(coeffs)
    except TypeError:
        items = [coeffs]
    if not items:
        return "0"
    return ", ".join(_format_coefficient(c) for c in items)


def format_point(z, digits=6):
    """``(x, y)`` of a complex number, ``digits`` significant digits.

    >>> format_point(0.5 - 2j)
    '(0.5, -2)'
    """
    def f(x):
        s = f"{x:.{digits}g}"
        return "0" if s in ("-0", "0") else s
    return f"({f(z.real)}, {f(z.imag)})"


def format_spiral_constant(c):
    """``c`` with its polar form ``rho e^{i sigma}`` (2.3), sigma in degrees.

    >>> format_spiral_constant(1j)
    '0 + 1i  (rho = 1, sigma = 90 deg)'
    """
    re_, im = f"{c.real:.6g}", f"{abs(c.imag):.6g}"
    re_ = "0" if re_ == "-0" else re_
    return (f"{re_} {'-' if c.imag < 0 else '+'} {im}i  "
            f"(rho = {abs(c):.6g}, sigma = {math.degrees(cmath.phase(c)):.6g} deg)")


# ---------------------------------------------------------------------------
# the EquiformMotion object
@functools.lru_cache(maxsize=256)
def _motion_from_texts(texts):
    a = parse_complex_polynomial(texts[0], "A")
    b = parse_complex_polynomial(texts[1], "B")
    d = parse_complex_polynomial(texts[2], "D")
    return eq.EquiformMotion(a, b, d)


def is_equiform_motion(obj):
    return obj is not None and proxy_type(obj) == "EquiformMotion"


def is_pole_plan(obj):
    return obj is not None and proxy_type(obj) == "PolePlan"


def coefficient_texts(obj):
    return tuple(str(getattr(obj, p)) for p in COEFFICIENT_PROPERTIES)


def motion_from_texts(a, b, d="1"):
    """equiform.EquiformMotion from coefficient texts; ValueError naming the bad property.

    >>> motion_from_texts("1, 1j", "0, 1").pole(0)
    1j
    """
    return _motion_from_texts((str(a), str(b), str(d)))


def core_equiform(obj):
    """The equiform.EquiformMotion of an EquiformMotion document object."""
    if obj is None:
        raise ValueError("no EquiformMotion object (the link points to a deleted object?)")
    if not is_equiform_motion(obj):
        raise ValueError(f"'{obj.Label}' is not an EquiformMotion object; create one with "
                         "make_equiform_motion() or the 'Equiform motion' command")
    return _motion_from_texts(coefficient_texts(obj))


def instant_state(motion, t):
    """(pole text, spiral constant text) of ``motion`` at ``t``; the reason where undefined."""
    try:
        c = motion.spiral_constant(t)
        p = motion.pole(t)
    except ValueError as e:
        text = f"undefined at t = {t:g}: {e}"
        return text, text
    return format_point(p), format_spiral_constant(c)


class EquiformMotionProxy(ProxyBase):
    """Proxy of the EquiformMotion object (saved files name this class: never rename it)."""
    Type = "EquiformMotion"

    def __init__(self, obj, a="1, 1j", b="0, 1", d="1", time=0.0):
        obj.Proxy = self
        with self.busy():
            self.add_properties(obj)
            obj.A = format_complex_polynomial(a)
            obj.B = format_complex_polynomial(b)
            obj.D = format_complex_polynomial(d)
            obj.Time = float(time)

    def add_properties(self, obj):
        add_property(obj, "App::PropertyString", "A", "Coefficients",
                     "a(t) of z = (a(t) z' + b(t))/d(t): comma-separated coefficients, lowest "
                     "degree first; complex numbers allowed (1, 1j means a = 1 + i t)", "1, 1j")
        add_property(obj, "App::PropertyString", "B", "Coefficients",
                     "b(t): comma-separated coefficients, lowest degree first (0, 1+2j, 0.5j)",
                     "0, 1")
        add_property(obj, "App::PropertyString", "D", "Coefficients",
                     "Common denominator d(t) of a and b (1 for a polynomial motion)", "1")
        add_property(obj, "App::PropertyFloat", "Time", "Instant",
                     "Time t at which Pole and SpiralConstant are shown", 0.0)
        add_property(obj, "App::PropertyString", "Pole", "Result",
                     "Pole p = b - b' a/a' (2.2) at Time, fixed-frame coordinates (x, y)", "",
                     read_only=True, output=True)
        add_property(obj, "App::PropertyString", "SpiralConstant", "Result",
                     "Spiral constant c = a'/a = rho e^(i sigma) (2.3) at Time", "",
                     read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the motion is invalid", STATUS_OK, read_only=True, output=True)

    def onChanged(self, obj, prop):
        pass

    def execute(self, obj):
        try:
            motion = core_equiform(obj)
            pole, c = instant_state(motion, float(obj.Time))
        except Exception as e:           # no exception may escape a recompute
            set_status(obj, f"Invalid: {e}", error=True)
            return
        with self.busy():
            if obj.Pole != pole:
                obj.Pole = pole
            if obj.SpiralConstant != c:
                obj.SpiralConstant = c
        set_status(obj, STATUS_OK)

    # -- console helpers -------------------------------------------------------
    def motion(self, obj):
        """The equiform.EquiformMotion (pure core object) of this document object."""
        return core_equiform(obj)


# ---------------------------------------------------------------------------
# the PolePlan object: computation (pure) and drawing (Part)
def core_plan(obj, t=None):
    """The equiform.PolePlan of a PolePlan object at ``t`` (default: its Time).

    ValueError with a clear message for every reason the plan cannot be built:
    nothing linked, more than MAX_MOTIONS motions, a link that is not an
    EquiformMotion, a motion linked twice, bad coefficients, a degenerate instant.
    """
    links = list(obj.Motions)
    if not links:
        raise ValueError("no EquiformMotion linked; link 1 to "
                         f"{MAX_MOTIONS} EquiformMotion objects in Motions")
    if len(links) > MAX_MOTIONS:
        raise ValueError(f"{len(links)} equiform motions are linked ({len(links) + 1} systems "
                         f"with the fixed frame), but a pole plan takes at most {MAX_MOTIONS} "
                         f"motions; remove {len(links) - MAX_MOTIONS} of them from Motions")
    seen = set()
    motions = []
    for k, m in enumerate(links, start=1):
        if m is None:
            raise ValueError(f"link {k} of Motions points to a deleted object; remove it")
        if not is_equiform_motion(m):
            raise ValueError(f"'{m.Label}' (link {k}) is not an EquiformMotion object; link "
                             "only EquiformMotion objects")
        if m.Name in seen:
            raise ValueError(f"'{m.Label}' is linked twice; each system may appear once")
        seen.add(m.Name)
        try:
            motions.append(core_equiform(m))
        except ValueError as e:
            raise ValueError(f"system {k} '{m.Label}' is invalid: {e}") from None
    t = float(obj.Time if t is None else t)
    try:
        return eq.PolePlan(motions, t)
    except ValueError as e:
        legend = ", ".join(f"{k} = '{m.Label}'" for k, m in enumerate(links, start=1))
        raise ValueError(f"at T = {t:g}: {e} (systems: 0 = fixed frame, {legend})") from None


def _key_text(key):
    return "".join(str(k) for k in key)


def _vec(z):
    return FreeCAD.Vector(float(z.real), float(z.imag), 0.0)


def plan_frame(plan, extent=0.0):
    """(centre, radius) of the drawing disc: the given ``extent`` or one chosen from the plan.

    The centre is the middle of the bounding box of the relative poles.  The
    automatic radius covers the poles and the finite target points and
    four-poles within 5 plan sizes (``plan.scale``), with a 20 % margin.
    """
    poles = list(plan.relative_poles.values())
    xs, ys = [z.real for z in poles], [z.imag for z in poles]
    centre = complex((min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2)
    if extent and extent > 0:
        return centre, float(extent)
    L = plan.scale
    reach = max(abs(z - centre) for z in poles)
    others = [z for z in itertools.chain(plan.target_points.values(), plan.four_poles.values())
              if eq.is_finite_point(z)]
    reach = max([reach] + [abs(z - centre) for z in others if abs(z - centre) <= 5 * L])
    return centre, 1.2 * max(reach, 0.5 * L)


def clip_circle(centre, radius, m, R):
    """The part of the circle ``|z - centre| = radius`` inside the disc ``|z - m| <= R``.

    Returns ``"full"``, ``None`` (outside) or the angles ``(u0, u1)`` (radians,
    from the x axis, counter-clockwise) of the arc inside.
    """
    d = abs(centre - m)
    if d + radius <= R:
        return "full"
    if d >= radius + R or radius >= d + R:
        return None
    cos_a = (radius * radius + d * d - R * R) / (2 * radius * d)
    alpha = math.acos(max(-1.0, min(1.0, cos_a)))
    phi = cmath.phase(m - centre)
    return (phi - alpha, phi + alpha)


def clip_line(point, direction, m, R):
    """End points of the chord of the line ``point + s direction`` in ``|z - m| <= R``, or None."""
    u = direction / abs(direction)
    foot = point + u * ((m - point) * u.conjugate()).real
    h = abs(m - foot)
    if h >= R:
        return None
    half = math.sqrt(R * R - h * h)
    return foot - half * u, foot + half * u


def _curve_edge(curve, m, R):
    """A Part edge of an equiform Circle or Line clipped to the disc, or None (outside)."""
    import Part
    if isinstance(curve, eq.Circle):
        if curve.radius <= 0:
            return None
        clip = clip_circle(curve.centre, curve.radius, m, R)
        if clip is None:
            return None
        circle = Part.Circle(_vec(curve.centre), FreeCAD.Vector(0, 0, 1), curve.radius)
        if clip == "full":
            return circle.toShape()
        u0, u1 = clip
        if (u1 - u0) * curve.radius <= _TINY * R:
            return None
        return Part.ArcOfCircle(circle, u0, u1).toShape()
    if curve.point is None:          # the line at infinity
        return None
    ends = clip_line(curve.point, curve.direction, m, R)
    if ends is None or abs(ends[1] - ends[0]) <= _TINY * R:
        return None
    return Part.LineSegment(_vec(ends[0]), _vec(ends[1])).toShape()


def _describe_curve(label, kind, curve):
    if isinstance(curve, eq.Circle):
        return f"{label}: {kind} circle, centre {format_point(curve.centre)}, radius " \
               f"{curve.radius:.6g}"
    if curve.point is None:
        return f"{label}: {kind} line at infinity"
    return f"{label}: {kind} line through {format_point(curve.point)}, direction " \
           f"{format_point(curve.direction)}"


def _describe_point(label, z):
    if eq.is_finite_point(z):
        return f"{label} = {format_point(z)}"
    where = f", direction {format_point(z.direction)}" if z.direction is not None else ""
    return f"{label}: {z.kind}{where} ({z.reason})"


#: Points of a drawn spiral (2.4); the B-spline through them is an approximation.
SPIRAL_SAMPLES = 97


class PlanDrawing:
    """Everything a PolePlan object shows, computed before anything is assigned.

    ``points``: [(label, complex)] drawn as vertices; ``edges``: [(label,
    Part.Edge)]; ``elements``: the text listing; ``shape``: the compound;
    ``centre``, ``radius``: the drawing disc; ``max_violation``: check_plan.
    """

    def __init__(self, plan, labels, show_circles=True, show_apollonius=False,
                 show_target_lines=True, extent=0.0, show_q_points=False, show_spirals=False,
                 spiral_point=None, spiral_turn=180.0):
        import Part
        self.plan = plan
        m, R = plan_frame(plan, extent)
        self.centre, self.radius = m, R
        points, edges = [], []
        lines = ["system 0: fixed frame"]
        for k, label in enumerate(labels, start=1):
            lines.append(f"system {k}: {label}, pole {format_point(plan.poles[k])}, c = "
                         f"{format_spiral_constant(plan.spiral_constants[k])}")
        outside = " [outside the drawing extent]"

        def point(label, z):
            text = _describe_point(label, z)
            if eq.is_finite_point(z):
                if abs(z - m) <= R * (1 + 1e-12):
                    points.append((label, complex(z)))
                else:
                    text += outside
            lines.append(text)

        def curve(label, kind, c, shown):
            text = _describe_curve(label, kind, c)
            if shown:
                edge = _curve_edge(c, m, R)
                if edge is not None:
                    edges.append((label, edge))
                elif not (isinstance(c, eq.Line) and c.point is None):
                    text += outside
            else:
                text += " [hidden]"
            lines.append(text)

        for key, z in plan.relative_poles.items():
            point("P" + _key_text(key), z)
        for key, q in plan.three_pole_circles.items():
            curve("Q" + _key_text(key), "three-pole", q, show_circles)
        for key, r in plan.apollonius_circles.items():
            curve("R" + _key_text(key), "Apollonius", r, show_apollonius)
        for key, s in plan.target_points.items():
            point("s" + _key_text(key), s)
        for key, v in plan.four_poles.items():
            point("V" + _key_text(key), v)
        for key, line in plan.target_lines.items():
            curve("L" + _key_text(key), "target", line, show_target_lines)
        for key, q in plan.q_points.items():
            text = _describe_point("q" + _key_text(key), q) + " (opposite velocities)"
            if not show_q_points:
                lines.append(text + " [hidden]")
            elif eq.is_finite_point(q) and abs(q - m) <= R * (1 + 1e-12):
                points.append(("q" + _key_text(key), complex(q)))
                lines.append(text)
            else:
                lines.append(text + ("" if not eq.is_finite_point(q) else outside))
        if show_spirals:
            z0 = complex(spiral_point) if spiral_point is not None else m
            for k in range(1, plan.n):
                label = f"Sp{k}"
                motion = plan.substitute_spiral_motion(k)
                if abs(z0 - motion.p) <= _TINY * R:
                    lines.append(f"{label}: the spiral point is the pole of system {k}: no spiral")
                    continue
                turn = math.radians(float(spiral_turn))
                zs = motion.spiral(z0, motion.default_range(turn), SPIRAL_SAMPLES)
                bs = Part.BSplineCurve()
                bs.interpolate([_vec(z) for z in zs])
                edges.append((label, bs.toShape()))
                lines.append(f"{label}: logarithmic spiral of the substitute spiral motion "
                             f"(2.4) of system {k} through {format_point(z0)}, pole "
                             f"{format_point(motion.p)}, c = "
                             f"{format_spiral_constant(motion.c)} (drawn: B-spline "
                             f"interpolating {SPIRAL_SAMPLES} exact points, approximated)")
        check = eq.check_plan(plan)
        lines.append(f"check: max violation {check.max_violation:.3g} at {check.worst}")
        self.points, self.edges, self.elements = points, edges, lines
        self.max_violation = float(check.max_violation)
        shapes = [Part.Vertex(_vec(z)) for _, z in points] + [e for _, e in edges]
        self.shape = Part.Compound(shapes)
        if not self.shape.isValid():
            raise ValueError("OCC reports the drawing of the pole plan as invalid")


class PolePlanProxy(ProxyBase):
    """Proxy of the PolePlan object (saved files name this class: never rename it)."""
    Type = "PolePlan"

    def __init__(self, obj, motions=(), t=0.0, t_range=(0.0, 1.0), show_circles=True,
                 show_apollonius=False, show_target_lines=True, extent=0.0):
        obj.Proxy = self
        with self.busy():
            self.add_properties(obj)
            obj.Motions = list(motions)
            obj.Time = float(t)
            obj.TStart, obj.TEnd = float(t_range[0]), float(t_range[1])
            obj.ShowCircles = bool(show_circles)
            obj.ShowApollonius = bool(show_apollonius)
            obj.ShowTargetLines = bool(show_target_lines)
            obj.Extent = float(extent)

    def add_properties(self, obj):
        self._add_extra_properties(obj)
        add_property(obj, "App::PropertyLinkList", "Motions", "Pole plan",
                     f"The moving systems 1..n-1: 1 to {MAX_MOTIONS} EquiformMotion objects "
                     "(system 0 is the fixed frame)")
        add_property(obj, "App::PropertyFloat", "Time", "Pole plan",
                     "Time T of the pole plan", 0.0)
        add_property(obj, "App::PropertyFloat", "TStart", "Animation",
                     "Start of the time range of the animation", 0.0)
        add_property(obj, "App::PropertyFloat", "TEnd", "Animation",
                     "End of the time range of the animation", 1.0)
        add_property(obj, "App::PropertyBool", "ShowCircles", "Display",
                     "Draw the three-pole circles Qabc (3.3, 4.7)", True)
        add_property(obj, "App::PropertyBool", "ShowApollonius", "Display",
                     "Draw the Apollonius circles Rab (3.4-3.6)", False)
        add_property(obj, "App::PropertyBool", "ShowTargetLines", "Display",
                     "Draw the target lines Labcd through four-pole and target points (Satz 2)",
                     True)
        add_property(obj, "App::PropertyFloat", "Extent", "Display",
                     "Radius of the disc (around the poles) that circles and lines are clipped "
                     "to; 0 = automatic", 0.0)
        add_property(obj, "App::PropertyInteger", "Systems", "Result",
                     "Number n of systems, the fixed frame included", 0,
                     read_only=True, output=True)
        add_property(obj, "App::PropertyFloat", "MaxViolation", "Result",
                     "Largest residual of check_plan (Satz 1 and 2), relative to the plan size",
                     0.0, read_only=True, output=True)
        add_property(obj, "App::PropertyFloat", "DrawnExtent", "Result",
                     "Radius of the drawing disc actually used", 0.0,
                     read_only=True, output=True)
        add_property(obj, "App::PropertyStringList", "Elements", "Result",
                     "The pole plan as text: poles P, circles Q and R, target points s, "
                     "four-poles V, target lines L", read_only=True, output=True)
        add_property(obj, "App::PropertyStringList", "Labels", "Result",
                     "Labels of the drawn points, in the order of their vertices in Shape",
                     read_only=True, output=True)
        add_property(obj, "App::PropertyVectorList", "LabelPoints", "Result",
                     "Positions of the drawn points (same order as Labels)",
                     read_only=True, output=True)
        add_property(obj, "App::PropertyStringList", "EdgeLabels", "Result",
                     "Labels of the edges of Shape, in order (Q, R, L)",
                     read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the pole plan could not be drawn", STATUS_OK,
                     read_only=True, output=True)

    @staticmethod
    def _add_extra_properties(obj):
        """Seed 002 extras (q points, spirals of 2.4); old files gain them on load."""
        add_property(obj, "App::PropertyBool", "ShowQPoints", "Display",
                     "Draw the points qab, the second intersections of Q0ab and Rab, where "
                     "the velocities of the two systems are opposite (section 3)", False)
        add_property(obj, "App::PropertyBool", "ShowSpirals", "Display",
                     "Draw, for every moving system, the logarithmic spiral of its substitute "
                     "spiral motion (2.4) through SpiralPoint (it touches the path of the "
                     "point there); drawn as an interpolating B-spline (approximated)", False)
        add_property(obj, "App::PropertyVector", "SpiralPoint", "Display",
                     "Fixed-frame point whose spirals (2.4) are drawn (z = 0 plane)",
                     FreeCAD.Vector(1, 0, 0))
        add_property(obj, "App::PropertyFloat", "SpiralTurn", "Display",
                     "How far each spiral is drawn: this many degrees of turning each way "
                     "(or a growth by 8 for a nearly pure dilation)", 180.0)

    def onChanged(self, obj, prop):
        pass

    def drawing(self, obj, t=None):
        """The PlanDrawing of ``obj`` at ``t`` (default: Time); ValueError if impossible."""
        plan = core_plan(obj, t)
        labels = [m.Label for m in obj.Motions]
        sp = getattr(obj, "SpiralPoint", FreeCAD.Vector(1, 0, 0))
        return PlanDrawing(plan, labels, obj.ShowCircles, obj.ShowApollonius,
                           obj.ShowTargetLines, obj.Extent, getattr(obj, "ShowQPoints", False),
                           getattr(obj, "ShowSpirals", False), complex(sp.x, sp.y),
                           getattr(obj, "SpiralTurn", 180.0))

    def execute(self, obj):
        try:
            require_t_range(obj)
            if obj.Extent < 0:
                raise ValueError(f"Extent={obj.Extent} is negative; give a radius > 0, or 0 "
                                 "for automatic")
            turn = float(getattr(obj, "SpiralTurn", 180.0))
            if not (math.isfinite(turn) and 0 < turn <= 3600):
                raise ValueError(f"SpiralTurn={turn:g} deg: give 0 < SpiralTurn <= 3600")
            d = self.drawing(obj)
        except Exception as e:          # no exception may escape a recompute
            set_invalid(obj, e, what="drawing")
            return
        with self.busy():
            obj.Systems = d.plan.n
            obj.MaxViolation = d.max_violation
            obj.DrawnExtent = d.radius
            obj.Elements = d.elements
            obj.Labels = [label for label, _ in d.points]
            obj.LabelPoints = [_vec(z) for _, z in d.points]
            obj.EdgeLabels = [label for label, _ in d.edges]
            replace_shape(obj, d.shape)
        set_status(obj, STATUS_OK)

    # -- console helpers -------------------------------------------------------
    def plan(self, obj, t=None):
        """The equiform.PolePlan (pure core object) at ``t`` (default: Time)."""
        return core_plan(obj, t)


# ---------------------------------------------------------------------------
# make_* (console, commands, tests)
def _document(doc):
    doc = doc if doc is not None else FreeCAD.ActiveDocument
    return doc if doc is not None else FreeCAD.newDocument()


def make_equiform_motion(doc=None, a=(1, 1j), b=(0, 1), name="EquiformMotion",
                         denominator=(1,), time=0.0):
    """An EquiformMotion object ``z = (a(t) z' + b(t)) / d(t)`` (1.1).

    ``a``, ``b``, ``denominator``: coefficient lists (lowest degree first; int,
    Fraction, float, complex) or texts such as ``"1, 1j"``.  Unreadable text
    makes an invalid object whose ``Status`` says why; a list holding something
    that is not a number raises ValueError.
    """
    doc = _document(doc)
    texts = [format_complex_polynomial(x) for x in (a, b, denominator)]
    with transaction(doc, "Create equiform motion"):
        obj = doc.addObject("App::FeaturePython", name)
        EquiformMotionProxy(obj, *texts, time=time)
        _attach_view_provider(obj, "EquiformMotion")
        doc.recompute()
    return obj


def make_pole_plan(doc=None, motion_objs=(), t=0.0, name="PolePlan", t_range=(0.0, 1.0),
                   show_circles=True, show_apollonius=False, show_target_lines=True,
                   extent=0.0, show_q_points=False, show_spirals=False, spiral_point=None):
    """A PolePlan of the EquiformMotion objects ``motion_objs`` at time ``t``.

    ``t_range`` is the animation range, ``extent`` the radius circles and lines
    are clipped to (0: automatic).  ``show_q_points`` draws the points q_ab
    (opposite velocities), ``show_spirals`` the spirals of the substitute
    spiral motions (2.4) through ``spiral_point`` (complex or (x, y)).
    More than MAX_MOTIONS motions give an
    invalid object (Status says why); objects that are not EquiformMotions
    raise ValueError.
    """
    doc = _document(doc)
    if is_equiform_motion(motion_objs):
        motion_objs = [motion_objs]
    motion_objs = list(motion_objs)
    for m in motion_objs:
        if not is_equiform_motion(m):
            label = getattr(m, "Label", repr(m))
            raise ValueError(f"make_pole_plan: {label} is not an EquiformMotion object; create "
                             "one with make_equiform_motion() or the 'Equiform motion' command")
    t0, t1 = (float(x) for x in t_range)
    with transaction(doc, "Create pole plan"):
        obj = doc.addObject("Part::FeaturePython", name)
        PolePlanProxy(obj, motion_objs, t, (t0, t1), show_circles, show_apollonius,
                      show_target_lines, extent)
        obj.ShowQPoints, obj.ShowSpirals = bool(show_q_points), bool(show_spirals)
        if spiral_point is not None:
            z = complex(spiral_point) if not isinstance(spiral_point, (tuple, list)) else \
                complex(float(spiral_point[0]), float(spiral_point[1]))
            obj.SpiralPoint = FreeCAD.Vector(z.real, z.imag, 0.0)
        _attach_view_provider(obj, "PolePlan")
        doc.recompute()
    return obj
