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
import cmath
import math
import numbers
import re
import warnings
from fractions import Fraction

import numpy as np

import FreeCAD

from .. import chains as ch
from . import coefficients as coef
from .common import (ProxyBase, add_property, set_status, proxy_type, linked_shape,
                     container_placement, transform_curve, set_invalid, replace_shape,
                     STATUS_OK)
from .make import transaction, VIEW_PROVIDERS

__all__ = ["ChainEnvelopeProxy", "EvolutoidProxy", "make_chain_envelope", "make_evolutoid",
           "parse_links", "parse_link", "format_links", "chain_from_texts", "core_chain",
           "evolutoid_source", "EvolutoidSource", "compute_evolutoid", "fit_evolutoid",
           "DegenerateEvolutoid", "jet_evolutoid", "source_link", "is_chain_envelope",
           "is_evolutoid", "phi_interval", "similar_evolutoid_text", "MAX_ITERATIONS_EXACT",
           "MAX_ITERATIONS_NUMERICAL", "DEFAULT_TOLERANCE"]

#: Most iterations of an exact evolutoid (amplitudes grow like (1 + |rate - 1|)^n).
MAX_ITERATIONS_EXACT = 100
#: Most iterations of an approximated one (each needs two more Taylor orders).
MAX_ITERATIONS_NUMERICAL = 12
#: Default Tolerance of an approximated evolutoid, relative to its size.
DEFAULT_TOLERANCE = 1e-9

_INF = re.compile(r"^[+-]?(inf|infinity|\u221e)$", re.IGNORECASE)
_NAN = re.compile(r"^[+-]?nan$", re.IGNORECASE)
_PHASE = re.compile(r"^(.*?)\s*(deg|°|rad)?$", re.IGNORECASE)


def is_chain_envelope(obj):
    return obj is not None and proxy_type(obj) == "ChainEnvelope"


def is_evolutoid(obj):
    return obj is not None and proxy_type(obj) == "Evolutoid"


# ---------------------------------------------------------------------------
# the link table as text
def _number(text, what):
    s = text.strip()
    if not s:
        raise ValueError(f"{what} is empty; write a number")
    if _NAN.match(s):
        raise ValueError(f"{what} = {s} is not a number (NaN); write a finite number")
    return coef.parse_number(s, what)


def parse_link(text, index=1):
    """One line ``"length, rate, phase"`` -> ``(length, rate, phase_in_radians)``.

    Lengths and rates: ``3``, ``-1/2`` (exact), ``0.25`` (float).  The phase is
    in degrees, or in radians with the suffix ``rad``.  ``index`` (1-based)
    names the line in messages.  A rate ``inf`` is the paper's rigid link:
    ValueError says why it cannot roll.

    >>> parse_link("1, -1/2, 90")
    (1, Fraction(-1, 2), 1.5707963267948966)
    >>> parse_link("3/2; 2; 0.5 rad")
    (Fraction(3, 2), 2, 0.5)
    """
    parts = re.split(r"[,;]", str(text))
    where = f"link {index} ('{str(text).strip()}')"
    if len(parts) != 3:
        raise ValueError(f"{where} has {len(parts)} value(s); write three, separated by "
                         "commas: length, rate, phase in degrees (e.g. 1, -1/2, 0)")
    length = _number(parts[0], f"{where}: the length")
    rate_text = parts[1].strip()
    if _INF.match(rate_text):
        raise ValueError(f"{where}: rate = {rate_text} is the paper's rigid link "
                         "(lambda'/lambda = 1: the rolling circle equals the fixed circle, "
                         "centre distance 0), which cannot roll; remove the link or give a "
                         "finite rate")
    rate = _number(rate_text, f"{where}: the rate")
    m = _PHASE.match(parts[2].strip())
    value, unit = m.group(1), (m.group(2) or "deg").lower()
    phase = float(_number(value, f"{where}: the phase"))
    return length, rate, (phase if unit == "rad" else math.radians(phase))


def parse_links(lines):
    """The link table (a list of lines, or one text) -> list of (length, rate, phase).

    Empty lines and ``# comments`` are skipped; phases come back in radians.

    >>> parse_links(["1, -1, 0", "", "0.5, 3, 180  # a second arm"])
    [(1, -1, 0.0), (0.5, 3, 3.141592653589793)]
    """
    if isinstance(lines, str):
        lines = lines.splitlines()
    out = []
    for k, line in enumerate(lines or [], start=1):
        text = str(line).split("#", 1)[0].strip()
        if text:
            out.append(parse_link(text, k))
    return out


def _format_real(x, what):
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        raise ValueError(f"{what} = {x!r} is not a real number; give an int, Fraction or "
                         "float (or the link as a text 'length, rate, phase')")
    if isinstance(x, numbers.Rational):
        return coef.format_polynomial([x])
    return repr(float(x))          # nan/inf are read back as errors the Status shows


def _format_rate(r, what):
    if isinstance(r, float) and math.isfinite(r):
        f = Fraction(r).limit_denominator(ch.MAX_RATE_DENOMINATOR)
        if float(f) == r:          # the core reads this float as p/q anyway: say so
            return coef.format_polynomial([f])
    return _format_real(r, what)


def _format_phase(phase, what):
    if isinstance(phase, bool) or not isinstance(phase, numbers.Real):
        raise ValueError(f"{what} = {phase!r} is not a real number; give the phase in radians")
    x = float(phase)
    if not math.isfinite(x):
        return repr(x)             # read back as an error the Status shows
    if x == 0:
        return "0"
    short = f"{math.degrees(x):.12g}"
    if math.radians(float(short)) == x:
        return short
    return f"{x!r} rad"


def format_links(links):
    """Lines ``"length, rate, phase"`` (phase in degrees) of ``(length, rate, phase)`` triples.

    Phases are given in radians (as in :class:`RationalMotion.chains.Chain`);
    a phase whose degree value does not read back to the same float is
    written in radians (``... rad``), so the text is exact.  Strings are kept.

    >>> format_links([(1, -1, 0), (Fraction(1, 2), 1/3, math.pi / 2), (2, 3, 1.0)])
    ['1, -1, 0', '1/2, 1/3, 90', '2, 3, 1.0 rad']
    """
    if isinstance(links, str):
        return [s for s in links.splitlines()]
    try:
        links = list(links)
    except TypeError:
        raise ValueError(f"links = {links!r} is not a list of (length, rate, phase) triples "
                         "or of lines 'length, rate, phase'") from None
    out = []
    for j, lk in enumerate(links, start=1):
        if isinstance(lk, str):
            out.append(lk.strip())
            continue
        try:
            items = list(lk)
        except TypeError:
            raise ValueError(f"link {j} = {lk!r} is not a (length, rate, phase) triple") \
                from None
        if len(items) != 3:
            raise ValueError(f"link {j} = {lk!r} has {len(items)} values; each link is "
                             "(length, rate, phase)")
        out.append(", ".join([_format_real(items[0], f"link {j} length"),
                              _format_rate(items[1], f"link {j} rate"),
                              _format_phase(items[2], f"link {j} phase")]))
    return out


def chain_from_texts(lines, offset=0.0):
    """The :class:`~RationalMotion.chains.Chain` of a link table; ValueError names the line.

    Checks what the exact curve needs: at least one link, finite numbers,
    no rigid link, rational rates.

    >>> chain_from_texts(["1, -1, 0"]).degree
    6
    """
    links = parse_links(lines)
    if not links:
        raise ValueError("the link table is empty: a chain needs at least one link; add a "
                         "line 'length, rate, phase' (e.g. 1, -1, 0 is the astroid)")
    if isinstance(offset, float) and not math.isfinite(offset):
        raise ValueError(f"Offset = {offset!r} is not finite; give a finite distance")
    for k, (_, rate, _) in enumerate(links, start=1):
        if ch.Chain([(1, rate, 0)]).rates_exact is None:
            raise ValueError(
                f"link {k}: rate = {rate!r} is not rational (no p/q with q <= "
                f"{ch.MAX_RATE_DENOMINATOR} rounds to it), so the envelope is no closed "
                "rational curve; write the rate as a fraction, e.g. 7/5")
    return ch.Chain(links, offset)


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


def _fmt_complex(z, digits=6):
    z = complex(z)
    tiny = 1e-12 * max(1.0, abs(z))
    if abs(z.imag) <= tiny:
        return f"{z.real + 0.0:.{digits}g}"
    if abs(z.real) <= tiny:
        return f"{z.imag:.{digits}g}i"
    return f"{z.real:.{digits}g}{z.imag:+.{digits}g}i"


def similar_evolutoid_text(chain):
    """Lines describing the similar evolutoids of ``chain`` (paper eqs. 6-9, c = 1 and c = 0).

    >>> similar_evolutoid_text(ch.Chain([(1, -1, 0)]))[1]
    'point evolutoids (S = 0): beta_j = 0.549306i, -0.549306i rad'
    """
    lines = []
    try:
        r = chain.similar_evolutoids(1.0)
        betas = ", ".join(_fmt_complex(b) for b in r.betas)
        k = "beta_1" if r.n == 1 else f"beta_1..beta_{r.n}"
        lines.append(f"c = 1: K({k}) = S e^(i a) K0 for beta_j = {betas} rad; "
                     f"S = {_fmt_complex(r.S)}, a = {_fmt_complex(r.angle)} rad")
    except Exception as e:          # informative only: never fails the object
        lines.append(f"c = 1: none ({e})")
    try:
        r = ch.point_evolutoids(chain)
        betas = ", ".join(_fmt_complex(b) for b in r.betas)
        lines.append(f"point evolutoids (S = 0): beta_j = {betas} rad")
    except Exception as e:          # informative only: never fails the object
        lines.append(f"point evolutoids: none ({e})")
    return lines


# ---------------------------------------------------------------------------
# evolutoids of a NURBS curve from Taylor jets (exact derivatives, no differences)
#
# A truncated Taylor series in the span-scaled parameter s is an (N, K+1) array;
# coefficients that are not known (lost to the cancellation at a cusp, or beyond the
# order) are NaN, so the order of every row is tracked by the arithmetic itself.
_ZERO_RTOL = 1e-13      # a leading coefficient this small (relative) is a rounding zero


def _smul(a, b):
    out = np.zeros(np.broadcast_shapes(a.shape, b.shape),
                   dtype=np.result_type(a.dtype, b.dtype))
    for k in range(out.shape[1]):
        out[:, k] = (a[:, :k + 1] * b[:, k::-1]).sum(axis=1)
    return out


def _sderiv(a):
    out = np.full_like(a, np.nan)
    out[:, :-1] = a[:, 1:] * np.arange(1, a.shape[1])
    return out


def _sdiv(a, b):
    """a/b; common leading zeros (a cusp: 0/0) cancel, a zero of b alone gives inf.

    A coefficient counts as zero when it is below ``_ZERO_RTOL`` times the
    largest of the same order over all rows (the samples of one span): the
    rounding level of an exact zero.  Per-row scales would not do: the high
    orders of a rational function can be many decades above the low ones.
    """
    a = np.array(a, dtype=np.result_type(a.dtype, b.dtype, float))
    b = np.array(b, dtype=np.result_type(b.dtype, float))
    K1 = b.shape[1]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)        # all-NaN columns
        sb = np.nan_to_num(np.nanmax(np.abs(b), axis=0), nan=0.0)
        sa = np.nan_to_num(np.nanmax(np.abs(a), axis=0), nan=0.0)
    small_b = np.abs(b) <= _ZERO_RTOL * sb[None, :]
    m = np.cumprod(small_b, axis=1).sum(axis=1)          # leading zeros of b
    pole = np.zeros(len(b), bool)
    for r in np.nonzero(m)[0]:
        k = int(m[r])
        if k >= K1 or np.any(np.abs(a[r, :k]) > 1e3 * _ZERO_RTOL * sa[:k]):
            pole[r] = True
            continue
        a[r, :K1 - k], a[r, K1 - k:] = a[r, k:].copy(), np.nan
        b[r, :K1 - k], b[r, K1 - k:] = b[r, k:].copy(), np.nan
    out = np.empty_like(a)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for k in range(K1):
            acc = a[:, k] - (b[:, 1:k + 1] * out[:, k - 1::-1][:, :k]).sum(axis=1) \
                if k else a[:, 0]
            out[:, k] = acc / b[:, 0]
    out[pole] = np.inf
    return out


def _derivative_poles(curve):
    """Homogeneous control points of the derivatives 0..p (Piegl-Tiller A3.3)."""
    P = curve.homogeneous_poles
    U = np.asarray(curve.knots, float)
    p = curve.degree
    out = [P]
    for k in range(1, p + 1):
        prev = out[-1]
        den = U[np.arange(len(prev) - 1) + p + 1] - U[np.arange(len(prev) - 1) + k]
        with np.errstate(divide="ignore", invalid="ignore"):
            Q = (p - k + 1) * (prev[1:] - prev[:-1]) / den[:, None]
        Q[den == 0] = 0.0
        out.append(Q)
    return out


def _basis_in_span(U, i, q, u):
    """The q+1 nonzero B-splines of degree q on span i at u (Piegl-Tiller A2.2, vectorized).

    ``u`` may be anywhere in the closed span (its polynomial is used at both ends).
    """
    N = [np.ones_like(u)]
    left, right = [None] * (q + 1), [None] * (q + 1)
    for j in range(1, q + 1):
        left[j] = u - U[i + 1 - j]
        right[j] = U[i + j] - u
        saved = np.zeros_like(u)
        for r in range(j):
            temp = N[r] / (right[r + 1] + left[j - r])
            N[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        N.append(saved)
    return N


def _span_jets(curve, dpoles, span, t, order):
    """Taylor coefficients of z(t + L s) (complex x + i y), L the span length, order K."""
    U = np.asarray(curve.knots, float)
    p = curve.degree
    L = U[span + 1] - U[span]
    H = np.zeros((len(t), order + 1, 4))
    for k in range(0, min(p, order) + 1):
        N = _basis_in_span(U[k:len(U) - k], span - k, p - k, t)
        Dk = dpoles[k]
        H[:, k] = sum(N[r][:, None] * Dk[span - p + r] for r in range(p - k + 1)) \
            * (L ** k / math.factorial(k))
    return _sdiv(H[:, :, 1] + 1j * H[:, :, 2], H[:, :, 0])


def _evolutoid_step(z, beta):
    """One evolutoid of a jet: p = z + sin(b) |z'|^2/(z' x z'') e^{i b} z' (chains.evolutoid).

    Returns (p, cross) with cross = z' x z'' at s = 0 (None when sin(beta) = 0: p = z).
    """
    sb = math.sin(beta)
    if sb == 0.0:
        return z, None
    d1 = _sderiv(z)
    d2 = _sderiv(d1)
    c1 = np.conj(d1)
    cross = _smul(c1, d2).imag
    speed2 = _smul(c1, d1).real
    f = _sdiv(speed2, cross)
    return z + sb * cmath.exp(1j * beta) * _smul(f, d1), cross[:, 0]


def jet_evolutoid(curve, betas, t, span):
    """Points and tangents of ``K_{betas}`` of a planar NurbsCurve (z = 0) at ``t`` in ``span``.

    ``p(t) = x + sin(beta) |x'|^2 / (x' x x'') e^{i beta} x'`` (the line through x
    meeting the tangent under beta meets its neighbour there), applied in turn
    to truncated Taylor series of the curve (exact NURBS derivatives, division
    of series), so the values are exact to rounding; a cusp (``x' = 0``) cancels
    as a limit.  ``span`` is the index i of the knot span ``[U_i, U_i+1]``
    (its polynomial is used at both ends).  Returns ``(points (N, 2),
    tangents dp/dt (N, 2), levels)``; ``levels`` lists ``(k, cross, points)``
    for every step with sin(beta) != 0: ``cross = x' x x''`` of the k-th curve
    (k = 0: the given one) at its ``points``; its sign changes at inflections,
    where the evolutoid is at infinity.

    >>> from RationalMotion.nurbs import NurbsCurve
    >>> w = math.sqrt(0.5)                                  # a quarter of the unit circle
    >>> arc = NurbsCurve(2, [0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, w, 1])
    >>> p, _, _ = jet_evolutoid(arc, [math.pi / 2], np.array([0.3]), 2)
    >>> bool(np.abs(p).max() < 1e-14)                       # its evolute: the centre
    True
    """
    betas = [float(b) for b in betas]
    order = 4 * len(betas) + 3          # a step takes 2 orders, a cusp (0/0) 2 more
    levels = []
    # NaN marks the coefficients beyond a row's order: arithmetic on them is expected
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        z = _span_jets(curve, _derivative_poles(curve), span, np.asarray(t, float), order)
        for k, b in enumerate(betas):
            here = np.stack([z[:, 0].real, z[:, 0].imag], axis=-1)
            z, cross = _evolutoid_step(z, b)
            if cross is not None:
                levels.append((k, cross, here))
    L = float(curve.knots[span + 1] - curve.knots[span])
    pts = np.stack([z[:, 0].real, z[:, 0].imag], axis=-1)
    tan = np.stack([z[:, 1].real, z[:, 1].imag], axis=-1) / L
    return pts, tan, levels


def _spans(curve):
    U = np.asarray(curve.knots, float)
    p = curve.degree
    return [i for i in range(p, len(U) - p - 1) if U[i + 1] > U[i]]


def _interpolate(points, tangents, params, tol_abs):
    """Cubic interpolation through points at params with the end tangents (clamped spline)."""
    import Part
    V = FreeCAD.Vector
    pts = [V(float(x), float(y), 0.0) for x, y in points]
    ends = []
    for k, nb in ((0, 1), (-1, -2)):
        d = np.asarray(tangents[k], float)
        n = float(np.hypot(*d)) if np.all(np.isfinite(d)) else 0.0
        if n < 10 * tol_abs:
            # a cusp at the end: the tangent is 0, which OCC refuses; a tiny one is as good
            chord = (points[nb] - points[k]) * (1 if k == 0 else -1)
            d = chord / max(float(np.hypot(*chord)), 1e-300) * 10 * tol_abs
        ends.append(V(float(d[0]), float(d[1]), 0.0))
    bc = Part.BSplineCurve()
    bc.interpolate(Points=pts, Parameters=[float(u) for u in params], Tolerance=tol_abs,
                   InitialTangent=ends[0], FinalTangent=ends[1], Scale=False)
    return bc


def _check_inflections(levels_per_span, n):
    """A sign change of x' x x'' between neighbouring samples: an inflection (a pole)."""
    for level in range(n):
        seq = [(c, p) for levels in levels_per_span for k, c, p in levels if k == level]
        if not seq:
            continue
        c = np.concatenate([x for x, _ in seq])
        w = np.concatenate([p for _, p in seq])
        ok = np.isfinite(c)
        if not np.any(ok):
            continue
        scale = float(np.abs(c[ok]).max())
        s = np.sign(np.where(~ok | (np.abs(c) <= 1e-10 * scale), 0.0, c))
        nz = np.nonzero(s)[0]
        flips = nz[1:][s[nz[1:]] != s[nz[:-1]]]
        if len(flips):
            x, y = w[flips[0]]
            name = "the edge" if level == 0 else f"its evolutoid {level}"
            raise ValueError(f"{name} has an inflection (curvature 0) near ({x:.6g}, {y:.6g}): "
                             "the evolutoid runs off to infinity there; use an edge without "
                             "inflections (a convex arc)")


class DegenerateEvolutoid(ValueError):
    """The evolutoid is a single point (``point``, (2,)): a circle's evolute is its centre."""

    def __init__(self, point):
        super().__init__(f"the evolutoid is the single point ({point[0]:.6g}, {point[1]:.6g})")
        self.point = point


def fit_evolutoid(curve, betas, tolerance=DEFAULT_TOLERANCE, start=16, max_samples=4096):
    """An interpolating cubic ``Part.BSplineCurve`` of ``K_{betas}`` of a NurbsCurve in z = 0.

    One piece per knot span of ``curve`` (the evolutoid is analytic there),
    interpolated (parameters = the source's, end tangents from the jets) and
    joined with C0 knots; per piece the samples are doubled until the
    deviation at the midpoints is ``<= tolerance * size``.  Returns
    ``(bspline, samples, deviation, size)``; ValueError for inflections,
    points at infinity; :class:`DegenerateEvolutoid` for a single point.
    """
    import Part
    betas = [float(b) for b in betas]
    spans = _spans(curve)
    U = np.asarray(curve.knots, float)
    # a first look: finiteness, inflections (of every intermediate curve), size
    probe, levels = [], []
    for sp in spans:
        pts, _, lv = jet_evolutoid(curve, betas, np.linspace(U[sp], U[sp + 1], 65), sp)
        probe.append(pts)
        levels.append(lv)
    _check_inflections(levels, len(betas))
    allp = np.concatenate(probe)
    src = np.asarray(curve.evaluate(np.linspace(U[0], U[-1], 257)))[:, :2]
    if not np.all(np.isfinite(allp)):
        raise ValueError("the evolutoid has a point at infinity (an inflection or a straight "
                         "piece of the edge); use an edge without inflections")
    size = float(np.hypot(*np.ptp(allp, axis=0)))
    if size <= 1e-12 * float(np.hypot(*np.ptp(src, axis=0))):
        raise DegenerateEvolutoid(allp.mean(axis=0))
    tol_abs = 1e-13 * size
    pieces, samples, deviation = [], 0, 0.0
    for sp in spans:
        a, b = U[sp], U[sp + 1]
        n = start
        while True:
            t = np.linspace(a, b, n + 1)
            pts, tans, _ = jet_evolutoid(curve, betas, t, sp)
            tm = 0.5 * (t[1:] + t[:-1])
            ref, _, _ = jet_evolutoid(curve, betas, tm, sp)
            if not (np.all(np.isfinite(pts)) and np.all(np.isfinite(ref))):
                raise ValueError("the evolutoid has a point at infinity between the samples "
                                 "(an inflection of the edge or of an intermediate evolutoid)")
            bc = _interpolate(pts, tans, t, tol_abs)
            got = np.array([[v.x, v.y] for v in (bc.value(float(u)) for u in tm)])
            dev = float(np.abs(got - ref).max())
            if dev <= tolerance * size or n >= max_samples:
                break
            n *= 2
        pieces.append(bc)
        samples += n + 1
        deviation = max(deviation, dev)
    # join the pieces (C0 at the source's knots; the shared end points agree to rounding)
    poles, knots, mults = [], [], []
    for k, bc in enumerate(pieces):
        P = [np.array([v.x, v.y, v.z]) for v in bc.getPoles()]
        kn, mu = list(bc.getKnots()), list(bc.getMultiplicities())
        if k == 0:
            poles, knots, mults = P, kn, mu
        else:
            poles[-1] = 0.5 * (poles[-1] + P[0])
            poles += P[1:]
            mults[-1] = 3
            knots += kn[1:]
            mults += mu[1:]
    out = Part.BSplineCurve()
    out.buildFromPolesMultsKnots([FreeCAD.Vector(*p) for p in poles], mults, knots, False, 3)
    return out, samples, deviation, size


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
    """[beta] * Iterations (radians) of an Evolutoid object; ValueError if unusable."""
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
    B = sum(src.betas)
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
                   tolerance=DEFAULT_TOLERANCE):
    """The Evolutoid ``K_{beta, ..., beta}`` (``iterations`` times) of ``source_obj``.

    ``beta`` in **radians** (as in RationalMotion.chains; the property Beta
    shows degrees).  ``source_obj``: a ChainEnvelope or Evolutoid (exact), an
    object with one planar edge or ``(obj, "EdgeN")`` (approximated to
    ``tolerance``, relative).  Bad values give an object whose Status says why;
    a source that is not a document object raises ValueError.
    """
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
        _attach_view_provider(obj, "Evolutoid")
        doc.recompute()
    return obj
