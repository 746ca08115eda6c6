"""The ChainEnvelope's link table as text: parse, format, and the similar-evolutoid lines.

One link per line, ``"length, rate, phase"`` (phase in degrees, or radians
with the suffix ``rad``); see :mod:`RationalMotion.app.chain_objects`.
No FreeCAD needed: the functions work on strings and core chains.
"""
import math
import numbers
import re
from fractions import Fraction

from .. import chains as ch
from . import coefficients as coef

__all__ = ["parse_link", "parse_links", "format_links", "chain_from_texts",
           "similar_evolutoid_text", "parse_angles", "format_angle"]

_INF = re.compile(r"^[+-]?(inf|infinity|\u221e)$", re.IGNORECASE)
_NAN = re.compile(r"^[+-]?nan$", re.IGNORECASE)
_PHASE = re.compile(r"^(.*?)\s*(deg|°|rad)?$", re.IGNORECASE)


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


def _fmt_complex(z, digits=6):
    z = complex(z)
    tiny = 1e-12 * max(1.0, abs(z))
    if abs(z.imag) <= tiny:
        return f"{z.real + 0.0:.{digits}g}"
    if abs(z.real) <= tiny:
        return f"{z.imag:.{digits}g}i"
    return f"{z.real:.{digits}g}{z.imag:+.{digits}g}i"


def format_angle(z):
    """A real or complex angle (radians) as text that reads back to the same float(s).

    An imaginary (real) part below 1e-12 of the angle is rounding and left out.

    >>> format_angle(0.5j * math.log(3)), format_angle(1.25 - 0.5j), format_angle(2 + 1e-17j)
    ('0.5493061443340549i', '1.25-0.5i', '2.0')
    """
    z = complex(z)
    tiny = 1e-12 * max(1.0, abs(z))
    if abs(z.imag) <= tiny:
        return repr(z.real + 0.0)
    if abs(z.real) <= tiny:
        return f"{z.imag!r}i"
    return f"{z.real!r}{'+' if z.imag >= 0 else ''}{z.imag!r}i"


_NUM = r"(\d+\.?\d*|\.\d+)(e[+-]?\d+)?"
_ANGLE = re.compile(rf"^[+-]?({_NUM}|({_NUM})?i|{_NUM}[+-]({_NUM})?i)$", re.IGNORECASE)


def parse_angles(text):
    """The angles beta_1..beta_n (radians, complex allowed: ``0.5i``, ``1-0.2i``) of a text.

    Comma-separated; a trailing ``rad`` is allowed, and so is a whole line of a
    ChainEnvelope's SimilarEvolutoids (the list after ``beta_j =`` is taken).
    Empty text: an empty list.  ValueError names the entry that is no angle.

    >>> parse_angles("0.5i, -0.5i rad")
    [0.5j, -0.5j]
    >>> parse_angles("point evolutoids (S = 0): beta_j = 0.25i, -0.25i rad")
    [0.25j, -0.25j]
    >>> parse_angles("c = 1: K(beta_1) = S e^(i a) K0 for beta_j = 1.5 rad; S = 2, a = 0 rad")
    [1.5]
    """
    s = str(text or "").strip()
    if "beta_j =" in s:
        s = s.split("beta_j =", 1)[1]
    s = s.split(";", 1)[0].strip()
    if s.lower().endswith("rad"):
        s = s[:-3].strip()
    if not s:
        return []
    out = []
    for k, part in enumerate(s.split(","), start=1):
        tok = part.strip().replace(" ", "")
        if not _ANGLE.match(tok):
            raise ValueError(f"angle {k} ('{part.strip()}') is no number; write radians, "
                             "complex as a+bi (e.g. 0.549306i, -0.549306i)")
        z = complex(tok.replace("i", "j").replace("I", "j"))
        if not (math.isfinite(z.real) and math.isfinite(z.imag)):
            raise ValueError(f"angle {k} ('{part.strip()}') is not finite")
        out.append(z.real if z.imag == 0 else z)
    return out


def similar_evolutoid_text(chain):
    """Lines describing the similar evolutoids of ``chain`` (paper eqs. 6-9, c = 1 and c = 0).

    The angles are written to full precision (:func:`format_angle`): a line can
    be copied into an Evolutoid's ``Angles``.

    >>> line = similar_evolutoid_text(ch.Chain([(1, -1, 0)]))[1]      # +-(i/2) log 3
    >>> line[:48], [round(b.imag, 13) for b in parse_angles(line)]
    ('point evolutoids (S = 0): beta_j = 0.54930614433', [0.5493061443341, -0.5493061443341])
    """
    lines = []
    try:
        r = chain.similar_evolutoids(1.0)
        betas = ", ".join(format_angle(b) for b in r.betas)
        k = "beta_1" if r.n == 1 else f"beta_1..beta_{r.n}"
        lines.append(f"c = 1: K({k}) = S e^(i a) K0 for beta_j = {betas} rad; "
                     f"S = {_fmt_complex(r.S)}, a = {_fmt_complex(r.angle)} rad")
    except Exception as e:          # informative only: never fails the object
        lines.append(f"c = 1: none ({e})")
    try:
        r = ch.point_evolutoids(chain)
        betas = ", ".join(format_angle(b) for b in r.betas)
        lines.append(f"point evolutoids (S = 0): beta_j = {betas} rad")
    except Exception as e:          # informative only: never fails the object
        lines.append(f"point evolutoids: none ({e})")
    return lines

