"""The ChainEnvelope and Evolutoid document objects (issue 5; MATH.md §4).

Envelopes of kinematic chains (Gelenkhüllbahnen) and their evolutoids after
E. Müller-Pfeiffer, *Über Hüllbahnen endlicher kinematischer Ketten* (seed
``001``); the mathematics is :mod:`RationalMotion.chains`.

* **ChainEnvelope** (Part::FeaturePython): the envelope ``K0`` of the line
  ``T`` carried by a linkage.  ``Links`` holds one link per line,
  ``"length, rate, phase"``: link ``j`` is the vector
  ``length e^{i(rate phi + phase)}``, ``phi`` the angle of ``T``.  Lengths
  and rates may be fractions (``1/3``, ``-1``) and stay exact; ``phase`` is
  in **degrees** (``90``, ``90 deg``), or radians with the suffix ``rad``
  (``1.2 rad``).  ``Offset`` moves ``T`` along its normal.  ``WholeCurve``
  draws the closed curve, otherwise the arc ``PhiStart <= phi <= PhiEnd``
  (degrees, shorter than a period).  The Shape is the exact rational
  B-spline edge of :meth:`Chain.envelope_curve` (nothing fitted) in the plane
  z = 0 of the object's ``Placement``.  Read-only: ``Degree``, ``Period``
  (degrees) and ``SimilarEvolutoids``, the angles for which an iterated
  evolutoid is directly similar to ``K0`` (paper eqs. 6-9) and those for
  which it is a point.
* **Evolutoid** (Part::FeaturePython): ``K_{beta, ..., beta}`` (``Iterations``
  times) of its ``Source``, the envelope of the lines meeting the tangents
  under the angle ``Beta`` (counter-clockwise from the tangent; 90 deg: the
  evolute).  ``Beta`` is a FreeCAD Angle, so the property editor and the
  task panel show **degrees**; the core (and :func:`make_evolutoid`) take
  **radians**.

  - Source a ChainEnvelope (or an Evolutoid of one): **exact**, the chain
    of :meth:`Chain.evolutoid` iterated, drawn as its exact rational edge
    (``Exact`` True).
  - Source any object with one planar edge (a sketch, an ellipse, an edge
    picked as ``(obj, "Edge3")``): **approximated** (``Exact`` False, said
    in ``Note``).  The edge becomes its exact NURBS (``part.curve_from_edge``,
    as ``profile_from_shape`` does); the evolutoid points are evaluated from
    truncated Taylor series of that NURBS span by span (exact derivatives,
    so the samples are exact to rounding, for any number of iterations; the
    finite differences of :func:`RationalMotion.chains.evolutoid` lose
    about 5 digits per iteration), and a cubic B-spline interpolates them
    (``Part.BSplineCurve.interpolate`` with the parameters and end tangents,
    one piece per knot span of the source, joined).  Samples are doubled
    until the deviation at the midpoints is below ``Tolerance`` times the
    size of the result; ``Deviation`` and ``Samples`` say what was reached.

  An Evolutoid of an Evolutoid is computed from the base curve with all
  the angles, ``K_{b1}(K_{b2}) = K_{b2, b1}``: nothing is approximated twice.
  The result lies in the source's plane; the object's Placement is set to
  that plane's frame on every recompute.

As every object of the workbench, a failed recompute never raises: the
object keeps its previous shape and result properties (never a half-built
edge; a new object stays empty) and ``Status`` says why ("Invalid: ...").

>>> import math, FreeCAD                                              # doctest: +SKIP
>>> from RationalMotion.app.chain_objects import make_chain_envelope, make_evolutoid
>>> astroid = make_chain_envelope(doc, [(1, -1, 0)])                  # doctest: +SKIP
>>> astroid.Degree, astroid.Status                                    # doctest: +SKIP
(6, 'OK')
>>> evolute = make_evolutoid(doc, astroid, math.pi / 2)               # doctest: +SKIP
>>> evolute.Exact, evolute.Shape.BoundBox.XMax                        # doctest: +SKIP
(True, 2.828...)
"""
import math
import numbers

import numpy as np

import FreeCAD

from .. import chains as ch
from .properties import add_property
from .proxy import ProxyBase, proxy_type
from .recompute import set_status, set_invalid, replace_shape, STATUS_OK
from .transforms import transform_curve
from .links import linked_shape, container_placement
from .make import transaction, VIEW_PROVIDERS
# the link table and the jet fit live in their own modules; their names stay importable here
from .chain_links import (parse_link, parse_links, format_links, chain_from_texts,  # noqa: F401
                          similar_evolutoid_text, parse_angles, format_angle)
from .evolutoid_fit import (jet_evolutoid, fit_evolutoid, DegenerateEvolutoid,  # noqa: F401
                            DEFAULT_TOLERANCE, _spans)

__all__ = ["ChainEnvelopeProxy", "EvolutoidProxy", "make_chain_envelope", "make_evolutoid",
           "parse_links", "parse_link", "format_links", "chain_from_texts", "core_chain",
           "evolutoid_source", "EvolutoidSource", "compute_evolutoid", "fit_evolutoid",
           "DegenerateEvolutoid", "jet_evolutoid", "source_link", "is_chain_envelope",
           "parse_angles", "format_angle",
           "is_evolutoid", "phi_interval", "similar_evolutoid_text", "MAX_ITERATIONS_EXACT",
           "MAX_ITERATIONS_NUMERICAL", "DEFAULT_TOLERANCE"]

#: Most iterations of an exact evolutoid (amplitudes grow like (1 + |rate - 1|)^n).
MAX_ITERATIONS_EXACT = 100
#: Most iterations of an approximated one (each needs two more Taylor orders).
MAX_ITERATIONS_NUMERICAL = 12


def is_chain_envelope(obj):
    return obj is not None and proxy_type(obj) == "ChainEnvelope"


def is_evolutoid(obj):
    return obj is not None and proxy_type(obj) == "Evolutoid"



def core_chain(obj):
    """``(Chain, phi_range or None)`` of a ChainEnvelope object (phi_range in radians)."""
    if obj is None:
        raise ValueError("no ChainEnvelope (the link points to a deleted object?)")
    if not is_chain_envelope(obj):
        raise ValueError(f"'{obj.Label}' is not a ChainEnvelope object")
    chain = chain_from_texts(list(obj.Links), float(obj.Offset))
    if obj.WholeCurve:
        return chain, None
    p0, p1 = float(obj.PhiStart), float(obj.PhiEnd)
    if not (math.isfinite(p0) and math.isfinite(p1)):
        raise ValueError(f"PhiStart = {p0}, PhiEnd = {p1}: give finite angles (degrees)")
    if not p0 < p1:
        raise ValueError(f"PhiStart = {p0:g} deg must be smaller than PhiEnd = {p1:g} deg")
    period = chain.period
    if period is not None and math.radians(p1 - p0) >= period:
        raise ValueError(f"the arc PhiStart..PhiEnd = {p0:g}..{p1:g} deg spans "
                         f"{p1 - p0:g} deg >= the period {math.degrees(period):.6g} deg; "
                         "shorten it or set WholeCurve")
    return chain, (math.radians(p0), math.radians(p1))


def phi_interval(obj):
    """The range of phi (radians) the envelope is drawn over: the arc, or one period."""
    chain, rng = core_chain(obj)
    if rng is not None:
        return rng
    return 0.0, float(chain.period)



# ---------------------------------------------------------------------------
# the ChainEnvelope object
def _envelope_edge(chain, phi_range):
    """(Part.Edge, NurbsCurve) of the exact envelope; ValueError with the core's reason."""
    import Part
    from . import part
    top = Part.BSplineCurve().MaxDegree
    if chain.degree > top:
        raise ValueError(f"the exact envelope has degree {chain.degree}, above {top}, the "
                         "highest B-spline degree of OCC (FreeCAD's geometry kernel); lower it "
                         "(degree = 2 N (1 + max|rate - 1|), N the common denominator of the "
                         "rates)")
    curve = chain.envelope_curve(phi_range)
    edge = part.to_edge(curve)
    if not edge.isValid():
        raise ValueError("OCC reports the envelope edge as invalid")
    return edge, curve


class ChainEnvelopeProxy(ProxyBase):
    """Proxy of the ChainEnvelope object (saved files name this class: never rename it)."""
    Type = "ChainEnvelope"

    def __init__(self, obj, links=("1, -1, 0",), offset=0.0, phi_range=None):
        obj.Proxy = self
        with self.busy():
            self.add_properties(obj)
            obj.Links = list(links)
            obj.Offset = float(offset)
            obj.WholeCurve = phi_range is None
            if phi_range is not None:
                obj.PhiStart, obj.PhiEnd = (math.degrees(float(p)) for p in phi_range)

    def add_properties(self, obj):
        add_property(obj, "App::PropertyStringList", "Links", "Chain",
                     "One link per line: length, rate, phase. Link j is the vector "
                     "length*e^(i(rate*phi + phase)), phi the angle of the line T. Lengths "
                     "and rates may be fractions (1/3, -1: exact); the phase is in degrees "
                     "(or radians with the suffix rad). Rate -1: the astroid.", ["1, -1, 0"])
        add_property(obj, "App::PropertyFloat", "Offset", "Chain",
                     "Distance of the line T from the chain's end point, along its normal",
                     0.0)
        add_property(obj, "App::PropertyBool", "WholeCurve", "Chain",
                     "Draw the whole closed envelope (otherwise PhiStart..PhiEnd)", True)
        add_property(obj, "App::PropertyFloat", "PhiStart", "Chain",
                     "Start of the arc: angle of T in degrees (may exceed 360)", -90.0)
        add_property(obj, "App::PropertyFloat", "PhiEnd", "Chain",
                     "End of the arc: angle of T in degrees (less than a period after "
                     "PhiStart)", 90.0)
        add_property(obj, "App::PropertyInteger", "Degree", "Result",
                     "Degree of the exact rational B-spline of the envelope", 0,
                     read_only=True, output=True)
        add_property(obj, "App::PropertyFloat", "Period", "Result",
                     "Period of the envelope in phi, degrees (360 times the common "
                     "denominator of the rates)", 0.0, read_only=True, output=True)
        add_property(obj, "App::PropertyStringList", "SimilarEvolutoids", "Result",
                     "Angles beta_j (radians, complex in general) for which the iterated "
                     "evolutoid is directly similar to the envelope (paper eqs. 6-9, c = 1), "
                     "and those for which it is a point", read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the envelope could not be built", STATUS_OK,
                     read_only=True, output=True)

    def onChanged(self, obj, prop):
        pass

    def execute(self, obj):
        try:
            chain, rng = core_chain(obj)
            edge, curve = _envelope_edge(chain, rng)
            period = math.degrees(chain.period)
            similar = similar_evolutoid_text(chain)
        except Exception as e:          # no exception may escape a recompute
            set_invalid(obj, e)
            return
        with self.busy():
            replace_shape(obj, edge)
            if obj.Degree != curve.degree:
                obj.Degree = curve.degree
            if obj.Period != period:
                obj.Period = period
            if list(obj.SimilarEvolutoids) != similar:
                obj.SimilarEvolutoids = similar
        set_status(obj, STATUS_OK)

    # -- console helpers -------------------------------------------------------
    def chain(self, obj):
        """The pure-core :class:`~RationalMotion.chains.Chain` of this object."""
        return core_chain(obj)[0]

    def curve(self, obj):
        """The exact NurbsCurve of the envelope (local coordinates, z = 0)."""
        chain, rng = core_chain(obj)
        return chain.envelope_curve(rng)


# ---------------------------------------------------------------------------
# the Evolutoid object
class EvolutoidSource:
    """What an Evolutoid is computed from: a chain (exact) or an edge (approximated).

    ``kind`` "chain": ``chain``, ``phi_range`` (radians or None), ``placement``
    (the chain's plane).  ``kind`` "edge": ``edge`` (a Part.Edge in global
    coordinates).  ``betas``: all angles, the base curve's first.
    """

    def __init__(self, kind, betas, label, chain=None, phi_range=None, placement=None,
                 edge=None):
        self.kind, self.betas, self.label = kind, list(betas), label
        self.chain, self.phi_range, self.placement, self.edge = chain, phi_range, placement, \
            edge


def _own_angles(obj):
    """The object's angles (radians): its ``Angles``, else ``[Beta] * Iterations``.

    ``Angles`` may hold complex angles (the solver's conjugate pairs); ValueError
    if unusable.
    """
    text = str(getattr(obj, "Angles", "") or "").strip()
    if text:
        try:
            betas = parse_angles(text)
        except ValueError as e:
            raise ValueError(f"Angles: {e}") from None
        if len(betas) > MAX_ITERATIONS_EXACT:
            raise ValueError(f"Angles: {len(betas)} angles exceed {MAX_ITERATIONS_EXACT}")
        return betas
    beta = math.radians(float(getattr(obj.Beta, "Value", obj.Beta)))
    if not math.isfinite(beta):
        raise ValueError(f"Beta = {obj.Beta} is not finite; give an angle in degrees")
    n = int(obj.Iterations)
    if n < 1:
        raise ValueError(f"Iterations = {n}: give n >= 1 (n evolutoids in a row)")
    return [beta] * n


def evolutoid_source(obj):
    """The :class:`EvolutoidSource` of an Evolutoid object (following Evolutoid sources)."""
    betas = _own_angles(obj)
    link = obj.Source
    seen = {obj.Name}
    while True:
        if link is None or link[0] is None:
            raise ValueError("no Source; link a ChainEnvelope, an Evolutoid or an object "
                             "with one planar edge (or pick an edge, e.g. Sketch.Edge1)")
        src, subs = link[0], [s for s in (link[1] or []) if s]
        if src.Name in seen:
            raise ValueError(f"'{src.Label}' is its own source (a cycle of Evolutoids)")
        seen.add(src.Name)
        if is_evolutoid(src):
            try:
                betas = _own_angles(src) + betas
            except ValueError as e:
                raise ValueError(f"source '{src.Label}': {e}") from None
            link = src.Source
            continue
        break
    if is_chain_envelope(src):
        if src.Status != STATUS_OK:          # recomputed before us: its reason is current
            why = src.Status.split("Invalid: ", 1)[-1].split("; keeping the previous")[0]
            raise ValueError(f"source '{src.Label}' is invalid: {why}")
        try:
            chain, rng = core_chain(src)
            chain.degree            # the envelope must be a curve, not a point
        except ValueError as e:
            raise ValueError(f"source '{src.Label}' is invalid: {e}") from None
        pl = container_placement(src).multiply(src.Placement)
        return EvolutoidSource("chain", betas, src.Label, chain=chain, phi_range=rng,
                               placement=pl)
    shape = linked_shape(src, subs)
    edges = shape.Edges
    if len(edges) != 1:
        what = f"'{src.Label}'" + (f" ({', '.join(subs)})" if subs else "")
        raise ValueError(f"{what} has {len(edges)} edges; an evolutoid needs one planar edge: "
                         "pick one (e.g. Edge1) as the Source")
    return EvolutoidSource("edge", betas, src.Label, edge=edges[0])


def _plane_frame(points):
    """(R, origin) of the plane of ``points`` (N, 3): columns of R = (u, v, normal)."""
    c = points.mean(axis=0)
    size = float(np.ptp(points, axis=0).max())
    _, sv, vt = np.linalg.svd(points - c)
    if sv[1] <= 1e-9 * max(sv[0], 1e-300):
        raise ValueError("the edge is straight: its lines meeting it under beta are parallel, "
                         "there is no evolutoid; pick a curved edge")
    n = vt[2]
    if np.abs((points - c) @ n).max() > 1e-9 * size:
        raise ValueError(f"the edge is not planar (deviation "
                         f"{np.abs((points - c) @ n).max():.3g}); evolutoids are plane curves")
    k = int(np.argmax(np.abs(n)))
    if n[k] < 0:
        n = -n
    if np.allclose(n, [0, 0, 1], rtol=0, atol=1e-12):
        return np.eye(3), np.array([0.0, 0.0, float(points[:, 2].mean())])
    rot = FreeCAD.Rotation(FreeCAD.Vector(0, 0, 1), FreeCAD.Vector(*n))
    m = rot.toMatrix()
    R = np.array([[m.A11, m.A12, m.A13], [m.A21, m.A22, m.A23], [m.A31, m.A32, m.A33]])
    return R, c


def _steps_text(betas):
    if any(isinstance(b, complex) for b in betas):
        return f"{len(betas)} step(s), beta = {', '.join(format_angle(b) for b in betas)} rad"
    angles = sorted({f"{math.degrees(b):.6g}" for b in betas})
    return f"{len(betas)} step(s), beta = {', '.join(angles)} deg"


class EvolutoidResult:
    """Everything an Evolutoid shows, computed before anything is assigned."""

    def __init__(self, shape, placement, degree, exact, note, samples=0, deviation=0.0):
        self.shape, self.placement, self.degree, self.exact = shape, placement, degree, exact
        self.note, self.samples, self.deviation = note, samples, deviation


def _exact_result(src):
    import Part
    if len(src.betas) > MAX_ITERATIONS_EXACT:
        raise ValueError(f"{len(src.betas)} evolutoid steps exceed {MAX_ITERATIONS_EXACT}; "
                         "use fewer iterations")
    K = ch.iterated_evolutoid(src.chain, src.betas)
    if not K.is_real:
        raise ValueError("the angles are not closed under complex conjugation, so "
                         "K(beta_1..beta_n) is no real curve; give each complex angle together "
                         "with its conjugate (as SimilarEvolutoids lists them)")
    B = complex(sum(src.betas)).real
    rng = None if src.phi_range is None else (src.phi_range[0] + B, src.phi_range[1] + B)
    # a chain whose evolutoid is one point (a circle's evolute: its centre) is drawn as a vertex
    base = src.chain.envelope(np.linspace(0, 2 * math.pi * 8, 97))
    here = K.envelope(np.linspace(0, 2 * math.pi * 8, 97))
    ref = float(np.ptp(base, axis=0).max())
    steps = _steps_text(src.betas)
    if float(np.ptp(here, axis=0).max()) <= 1e-12 * max(ref, 1e-300):
        x, y = here[0]
        return EvolutoidResult(Part.Vertex(FreeCAD.Vector(float(x), float(y), 0.0)),
                               src.placement, 0, True,
                               f"exact: the evolutoid of '{src.label}' ({steps}) is the single "
                               f"point ({x:.6g}, {y:.6g})")
    edge, curve = _envelope_edge(K, rng)
    return EvolutoidResult(edge, src.placement, curve.degree, True,
                           f"exact: rational B-spline of degree {curve.degree}, the envelope of "
                           f"the evolutoid chain of '{src.label}' ({steps}; "
                           "RationalMotion.chains, nothing approximated)")


def _numerical_result(src, tolerance):
    import Part
    from . import part
    if any(isinstance(b, complex) for b in src.betas):
        raise ValueError("complex angles need a ChainEnvelope source (its evolutoids are exact; "
                         "an edge's are approximated from real tangent lines)")
    if len(src.betas) > MAX_ITERATIONS_NUMERICAL:
        raise ValueError(f"{len(src.betas)} evolutoid steps of an edge exceed "
                         f"{MAX_ITERATIONS_NUMERICAL}; use fewer iterations (only "
                         "ChainEnvelope sources are exact for more)")
    if not (math.isfinite(tolerance) and tolerance > 0):
        raise ValueError(f"Tolerance = {tolerance!r}: give a positive relative tolerance, "
                         "e.g. 1e-9")
    try:
        curve, rep = part.curve_from_edge(src.edge)
    except ValueError as e:
        raise ValueError(f"source '{src.label}': {e}") from None
    pts = np.asarray(curve.evaluate(np.linspace(*curve.domain, 257)))
    R, o = _plane_frame(pts)
    local = transform_curve(curve, R.T, -R.T @ o)
    size = float(np.ptp(pts, axis=0).max())
    if np.abs(local.poles[:, 2]).max() > 1e-9 * size:
        raise ValueError("the B-spline of the edge has poles off its plane; evolutoids are "
                         "plane curves")
    rot = FreeCAD.Matrix(R[0, 0], R[0, 1], R[0, 2], o[0], R[1, 0], R[1, 1], R[1, 2], o[1],
                         R[2, 0], R[2, 1], R[2, 2], o[2], 0, 0, 0, 1)
    steps = _steps_text(src.betas)
    try:
        bc, samples, dev, esize = fit_evolutoid(local, src.betas, tolerance)
    except DegenerateEvolutoid as d:
        x, y = (float(v) for v in d.point)
        return EvolutoidResult(Part.Vertex(FreeCAD.Vector(x, y, 0.0)), FreeCAD.Placement(rot),
                               0, False, f"approximated: the evolutoid of '{src.label}' "
                               f"({steps}) is the single point ({x:.6g}, {y:.6g}) of its plane")
    edge = Part.Edge(bc)
    if not edge.isValid():
        raise ValueError("OCC reports the interpolated evolutoid edge as invalid")
    reached = "" if dev <= tolerance * esize else \
        f"; TOLERANCE NOT REACHED with {samples} samples"
    inexact = "" if rep["exact"] else \
        f"; the edge itself is only approximated by a B-spline (deviation {rep['deviation']:.3g})"
    note = (f"approximated: cubic B-spline interpolating {samples} samples of the evolutoid of "
            f"'{src.label}' ({steps}); the samples are exact to rounding (Taylor series of the "
            f"edge's NURBS), max deviation between them {dev:.3g} = {dev / esize:.2g} of the "
            f"size (tolerance {tolerance:.3g}){reached}{inexact}")
    return EvolutoidResult(edge, FreeCAD.Placement(rot), 3, False, note, samples, dev)


def compute_evolutoid(obj):
    """The :class:`EvolutoidResult` of an Evolutoid object; ValueError if impossible."""
    src = evolutoid_source(obj)
    if src.kind == "chain":
        return _exact_result(src)
    return _numerical_result(src, float(obj.Tolerance))


class EvolutoidProxy(ProxyBase):
    """Proxy of the Evolutoid object (saved files name this class: never rename it)."""
    Type = "Evolutoid"

    def __init__(self, obj, source=None, beta=math.pi / 2, iterations=1,
                 tolerance=DEFAULT_TOLERANCE):
        obj.Proxy = self
        with self.busy():
            self.add_properties(obj)
            if source is not None:
                obj.Source = source
            obj.Beta = math.degrees(float(beta))
            obj.Iterations = int(iterations)
            obj.Tolerance = float(tolerance)

    def add_properties(self, obj):
        add_property(obj, "App::PropertyLinkSubGlobal", "Source", "Evolutoid",
                     "A ChainEnvelope or Evolutoid (exact), or an object with one planar edge "
                     "or one picked edge (approximated)")
        add_property(obj, "App::PropertyAngle", "Beta", "Evolutoid",
                     "Angle between the tangents and the new lines, counter-clockwise, "
                     "degrees (90: the evolute)", 90.0)
        add_property(obj, "App::PropertyInteger", "Iterations", "Evolutoid",
                     "n: the evolutoid K(beta, ..., beta) taken n times in a row", 1)
        add_property(obj, "App::PropertyString", "Angles", "Evolutoid",
                     "Instead of Beta and Iterations: the angles beta_1..beta_n in radians, "
                     "complex in conjugate pairs allowed (e.g. 0.549306i, -0.549306i), or a "
                     "line copied from a ChainEnvelope's SimilarEvolutoids. Empty: Beta, "
                     "Iterations times", "")
        add_property(obj, "App::PropertyFloat", "Tolerance", "Evolutoid",
                     "Approximated evolutoids only: largest deviation of the interpolating "
                     "B-spline between its samples, relative to the size", DEFAULT_TOLERANCE)
        add_property(obj, "App::PropertyBool", "Exact", "Result",
                     "True: the exact rational curve (a chain source); False: approximated "
                     "(see Note)", False, read_only=True, output=True)
        add_property(obj, "App::PropertyInteger", "Degree", "Result",
                     "Degree of the B-spline", 0, read_only=True, output=True)
        add_property(obj, "App::PropertyInteger", "Samples", "Result",
                     "Approximated evolutoids: number of interpolated samples", 0,
                     read_only=True, output=True)
        add_property(obj, "App::PropertyFloat", "Deviation", "Result",
                     "Approximated evolutoids: largest deviation found between the samples "
                     "(length)", 0.0, read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Note", "Result",
                     "How the curve was made: exact, or approximated with which tolerance", "",
                     read_only=True, output=True)
        add_property(obj, "App::PropertyString", "Status", "Result",
                     "OK, or why the evolutoid could not be built", STATUS_OK,
                     read_only=True, output=True)
        obj.setEditorMode("Placement", 1)       # the source's plane, set on recompute

    def onChanged(self, obj, prop):
        pass

    def execute(self, obj):
        try:
            r = compute_evolutoid(obj)
        except Exception as e:          # no exception may escape a recompute
            set_invalid(obj, e)
            return
        with self.busy():
            obj.Shape = r.shape
            obj.Placement = r.placement
            for prop, value in (("Exact", r.exact), ("Degree", r.degree),
                                ("Samples", r.samples), ("Deviation", r.deviation),
                                ("Note", r.note)):
                if getattr(obj, prop) != value:
                    setattr(obj, prop, value)
        set_status(obj, STATUS_OK)

    # -- console helpers -------------------------------------------------------
    def chain(self, obj):
        """The evolutoid as a pure-core Chain (exact sources only; ValueError otherwise)."""
        src = evolutoid_source(obj)
        if src.kind != "chain":
            raise ValueError(f"'{obj.Label}' is the evolutoid of an edge, not of a chain")
        return ch.iterated_evolutoid(src.chain, src.betas)


# ---------------------------------------------------------------------------
# make_* (console, commands, tests)
def _document(doc):
    doc = doc if doc is not None else FreeCAD.ActiveDocument
    return doc if doc is not None else FreeCAD.newDocument()


def _attach_view_provider(obj, kind):
    if not FreeCAD.GuiUp:
        return
    factory = VIEW_PROVIDERS.get(kind)     # filled by gui/chain_tool.py
    if factory is not None and obj.ViewObject is not None:
        factory(obj.ViewObject)


def make_chain_envelope(doc=None, links=((1, -1, 0),), offset=0.0, phi_range=None,
                        name="ChainEnvelope", placement=None):
    """A ChainEnvelope: the envelope of the line T carried by the chain ``links``.

    ``links``: ``(length, rate, phase)`` triples with the phase in **radians**
    (as :class:`RationalMotion.chains.Chain`), or lines ``"length, rate,
    phase_in_degrees"`` (the property's text).  ``phi_range=(phi0, phi1)``
    (radians) draws an arc, None the whole curve; ``placement`` puts the plane.
    Bad values (no links, a rigid or non-rational rate, NaN) give an object
    whose Status says why; ``links`` that is not a list of triples or lines
    raises ValueError.
    """
    doc = _document(doc)
    lines = format_links(links)
    if phi_range is not None:
        try:
            phi_range = tuple(float(p) for p in phi_range)
        except (TypeError, ValueError):
            raise ValueError(f"phi_range = {phi_range!r}: expected (phi0, phi1) in radians "
                             "or None") from None
        if len(phi_range) != 2:
            raise ValueError(f"phi_range = {phi_range!r}: expected (phi0, phi1)")
    with transaction(doc, "Create chain envelope"):
        obj = doc.addObject("Part::FeaturePython", name)
        ChainEnvelopeProxy(obj, lines, float(offset), phi_range)
        if placement is not None:
            obj.Placement = placement
        _attach_view_provider(obj, "ChainEnvelope")
        doc.recompute()
    return obj


def source_link(source):
    """A source argument -> PropertyLinkSub value ``(obj, [subs])``.

    Accepts a document object, ``(obj, "Edge1")``, ``(obj, ["Edge1"])`` or a
    Gui selection object (``.Object``, ``.SubElementNames``).
    """
    if hasattr(source, "SubElementNames") and hasattr(source, "Object"):
        return (source.Object, [s for s in source.SubElementNames if s])
    if isinstance(source, (tuple, list)) and len(source) == 2 and hasattr(source[0], "TypeId"):
        subs = [source[1]] if isinstance(source[1], str) else list(source[1])
        return (source[0], [s for s in subs if s])
    if hasattr(source, "TypeId"):
        return (source, [])
    raise ValueError(f"source = {source!r}: expected a document object (a ChainEnvelope, an "
                     "Evolutoid or an object with a planar edge) or (object, 'EdgeN')")


def make_evolutoid(doc, source_obj, beta=math.pi / 2, iterations=1, name="Evolutoid",
                   tolerance=DEFAULT_TOLERANCE, angles=None):
    """The Evolutoid ``K_{beta, ..., beta}`` (``iterations`` times) of ``source_obj``.

    ``beta`` in **radians** (as in RationalMotion.chains; the property Beta
    shows degrees).  ``source_obj``: a ChainEnvelope or Evolutoid (exact), an
    object with one planar edge or ``(obj, "EdgeN")`` (approximated to
    ``tolerance``, relative).  ``angles``: a list of angles beta_1..beta_n
    (radians, complex allowed in conjugate pairs, e.g. the solver's
    ``similar_evolutoids(...).betas``) or their text; it replaces ``beta`` and
    ``iterations`` (property ``Angles``).  Bad values give an object whose
    Status says why; a source that is not a document object raises ValueError.
    """
    if angles is not None and not isinstance(angles, str):
        try:
            angles = ", ".join(format_angle(b) for b in angles)
        except (TypeError, ValueError):
            raise ValueError(f"angles = {angles!r}: give a list of numbers (radians) or a "
                             "text like '0.5i, -0.5i'") from None
    doc = _document(doc)
    link = source_link(source_obj)
    try:
        beta = float(beta)
    except (TypeError, ValueError):
        raise ValueError(f"beta = {beta!r}: give a real angle in radians") from None
    if isinstance(iterations, bool) or not isinstance(iterations, numbers.Integral):
        raise ValueError(f"iterations = {iterations!r}: give an integer n >= 1")
    with transaction(doc, "Create evolutoid"):
        obj = doc.addObject("Part::FeaturePython", name)
        EvolutoidProxy(obj, link, beta, int(iterations), tolerance)
        if angles:
            obj.Angles = angles
        _attach_view_provider(obj, "Evolutoid")
        doc.recompute()
    return obj

