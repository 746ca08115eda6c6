"""Independent reference routes used by the tests (not the package's own code paths).

Plain numpy, no FreeCAD or OCP: imported by the core suite, the FreeCAD suites
(tests/freecad) and the cadquery suite (tests/ocp) alike.
"""
from fractions import Fraction

import numpy as np


def qmul_np(q, r):
    """Quaternion product written from eq. 3 of seed 000 with numpy vectors."""
    q0, qv = q[0], np.asarray(q[1:])
    r0, rv = r[0], np.asarray(r[1:])
    return np.concatenate([[q0 * r0 - qv @ rv], q0 * rv + r0 * qv + np.cross(qv, rv)])


def polyval(coeffs, t):
    acc = 0.0
    for c in reversed(list(coeffs)):
        acc = acc * t + float(c)
    return acc


horner = polyval
qmul = qmul_np


def motion_polynomials(motion, t):
    """(d, v0*, v) of a normalized motion at t, each evaluated with Horner's rule."""
    d = np.array([horner(c.coeffs, t) for c in motion.d])
    v0 = horner(motion.v0.coeffs, t)
    v = np.array([horner(c.coeffs, t) for c in motion.v])
    return d, v0, v


def moved_point(motion, p, t):
    """B(t) . p by eqs. 10-12: v/(v0* xi) + d p ~d / xi, from the normalized polynomials."""
    d, v0, v = motion_polynomials(motion, t)
    xi = d @ d
    dc = d * np.array([1, -1, -1, -1])
    rot = qmul(qmul(d, np.concatenate([[0.0], p])), dc)[1:]
    return v / (v0 * xi) + rot / xi


def dq_apply(primal, dual, p, t):
    """Image of point p under Q(t) = P + eps D via x -> (|P|^2, 2 Vec(D ~P) + P x ~P)."""
    P = np.array([polyval(c, t) for c in primal])
    D = np.array([polyval(c, t) for c in dual])
    Pc = P * np.array([1, -1, -1, -1])
    x = np.concatenate([[0.0], p])
    rot = qmul_np(qmul_np(P, x), Pc)[1:]
    tr = 2 * qmul_np(D, Pc)[1:]
    return (tr + rot) / (P @ P)


def de_casteljau_rational(hpoles, s):
    """Point of a rational Bézier curve from homogeneous poles (x0 first), at s in [0,1]."""
    pts = [np.array([float(c) for c in h]) for h in hpoles]
    while len(pts) > 1:
        pts = [(1 - s) * a + s * b for a, b in zip(pts[:-1], pts[1:])]
    return pts[0][1:] / pts[0][0]


def bspline_point(degree, knots, poles, weights, u):
    """Scalar Cox-de Boor (recursive definition), for checking the vectorized evaluator."""
    knots = np.asarray(knots, float)
    n = len(poles)

    def N(i, p, u):
        if p == 0:
            if knots[i] <= u < knots[i + 1]:
                return 1.0
            if u == knots[-1] and knots[i] < u == knots[i + 1] and i == n - 1:
                return 1.0
            return 0.0
        a = 0.0
        if knots[i + p] > knots[i]:
            a = (u - knots[i]) / (knots[i + p] - knots[i]) * N(i, p - 1, u)
        b = 0.0
        if knots[i + p + 1] > knots[i + 1]:
            b = (knots[i + p + 1] - u) / (knots[i + p + 1] - knots[i + 1]) * N(i + 1, p - 1, u)
        return a + b

    num = np.zeros(3)
    den = 0.0
    for i in range(n):
        b = N(i, degree, u) * weights[i]
        num += b * np.asarray(poles[i], float)
        den += b
    return num / den


def rational_circle_arc(center, radius, a0, a1, normal_z=True):
    """Exact homogeneous quadratic of a circular arc through angle a0..a1 (< pi), as
    (x0, x1, x2, x3) coefficient lists for t in [0, 1] (independent of the package)."""
    # standard rational quadratic Bezier arc: P0, P1 (weight cos(h)), P2
    h = (a1 - a0) / 2
    c = np.asarray(center, float)
    P0 = c + radius * np.array([np.cos(a0), np.sin(a0), 0])
    P2 = c + radius * np.array([np.cos(a1), np.sin(a1), 0])
    P1 = c + radius / np.cos(h) * np.array([np.cos(a0 + h), np.sin(a0 + h), 0])
    w = np.cos(h)
    return P0, P1, P2, w


def exact_fraction_matrix(B):
    return [[Fraction(x) for x in row] for row in B]


# ---------------------------------------------------------------------------
# planar routes (complex numbers): pole plans (tests/test_equiform.py,
# tests/freecad/test_fc_poleplan.py) and chain envelopes (tests/test_chains.py,
# tests/freecad/test_fc_chains.py)
def circumcircle(z1, z2, z3):
    """Centre and radius of the circle through three points (real linear algebra)."""
    M = np.array([[2 * (z2 - z1).real, 2 * (z2 - z1).imag],
                  [2 * (z3 - z1).real, 2 * (z3 - z1).imag]])
    r = np.array([abs(z2) ** 2 - abs(z1) ** 2, abs(z3) ** 2 - abs(z1) ** 2])
    x, y = np.linalg.solve(M, r)
    m = complex(x, y)
    return m, abs(z1 - m)


def line_intersection(z1, d1, z2, d2):
    """Intersection of z1 + s d1 and z2 + u d2 (one point, by np.linalg.solve)."""
    M = np.array([[d1.real, -d2.real], [d1.imag, -d2.imag]])
    s, _ = np.linalg.solve(M, [(z2 - z1).real, (z2 - z1).imag])
    return z1 + s * d1


def line_T(links, offset, phi):
    """Point and direction of T(phi), straight from the link vectors (phases in radians)."""
    E = sum(float(r) * np.exp(1j * (float(w) * phi + d)) for r, w, d in links)
    return E + offset * 1j * np.exp(1j * phi), np.exp(1j * phi)


def intersect(p1, d1, p2, d2):
    """Intersection of p1 + s d1 and p2 + u d2 by Cramer's rule (works on arrays of phi)."""
    s = ((p2 - p1).real * d2.imag - (p2 - p1).imag * d2.real) / \
        (d1.real * d2.imag - d1.imag * d2.real)
    return p1 + s * d1


def richardson_envelope(links, offset, phi, h=1e-3):
    """lim T(phi - h) ^ T(phi + h), Richardson-extrapolated (error O(h^4)), complex."""
    def X(hh):
        return intersect(*line_T(links, offset, phi - hh), *line_T(links, offset, phi + hh))
    return (4 * X(h / 2) - X(h)) / 3


# ----------------------------------------------------------------------------- README blocks
# The tested-documentation convention (tests/test_readme.py, tests/freecad/test_fc_readme.py):
# every fenced code block of README.md (and docs/*.md) is parsed at test time.
#   ```python   run.  Kind: "ocp" if it imports RationalMotion.ocp / cadquery / OCP,
#               "freecad" if it imports FreeCAD, FreeCADGui, Part or Sketcher, else "core".
#   ```sh       (sh, bash, shell, console) not run; its `make` targets and paths are checked.
#   other       (no language, text, ...) not code.
# Python blocks of one section (text between two headings) with the same kind share one
# namespace and run in order (blocks of another kind between them do not matter).  An HTML comment in the text before a block changes that:
#   <!-- test: continue -->      share the namespace of the previous Python block (any section)
#   <!-- test: fresh -->         start a new namespace even inside a section
#   <!-- test: skip REASON -->   do not run this block (a reason is required)
# A block written as a doctest (its first line starts with ">>>") runs as one, outputs
# checked (NORMALIZE_WHITESPACE, ELLIPSIS).
# Statement checks: `print(...)  # TEXT` must print a prefix of TEXT (up to ":", ";",
# "," or " ("), and `EXPR  # == OTHER` must be numerically equal to OTHER (1e-12).
import re as _re

_PY_LANGS = {"python", "py", "python3", "pycon"}
_SH_LANGS = {"sh", "bash", "shell", "console", "shell-session"}
_MARK = _re.compile(r"<!--\s*test:\s*(continue|fresh|skip)\b\s*(.*?)\s*-->", _re.S)
_OCP = _re.compile(r"^\s*(import|from)\s+(RationalMotion\.ocp|cadquery|OCP)\b", _re.M)
_FC = _re.compile(r"^\s*(import|from)\s+(FreeCAD|FreeCADGui|Part|Sketcher)\b"
                  r"|^\s*import\s+.*\b(FreeCAD|Part)\b", _re.M)


class DocBlock:
    """One fenced block: file, first code line, section heading, language, kind, source."""

    def __init__(self, path, line, section, lang, source, marks):
        self.path, self.line, self.section, self.lang = path, line, section, lang
        self.source, self.marks = source, marks
        if lang in _PY_LANGS:
            self.kind = ("ocp" if _OCP.search(source) else
                         "freecad" if _FC.search(source) else "core")
        elif lang in _SH_LANGS:
            self.kind = "shell"
        else:
            self.kind = "text"
        self.skip = next((why for what, why in marks if what == "skip"), None)

    @property
    def where(self):
        import os
        return f"{os.path.basename(self.path)}:{self.line}"

    def __repr__(self):
        return f"DocBlock({self.where}, {self.kind}, section {self.section!r})"


def doc_blocks(path):
    """Every fenced code block of a Markdown file, in order, with its markers."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    blocks, section, text, i = [], "(top)", [], 0
    while i < len(lines):
        line = lines[i]
        fence = _re.match(r"^(\s*)(`{3,}|~{3,})\s*([\w+-]*)", line)
        if fence:
            indent, tick, lang = len(fence.group(1)), fence.group(2), fence.group(3).lower()
            body, j = [], i + 1
            while j < len(lines) and not lines[j].strip().startswith(tick):
                body.append(lines[j][indent:] if lines[j][:indent].strip() == "" else
                            lines[j].lstrip())
                j += 1
            if j == len(lines):
                raise ValueError(f"{path}:{i + 1}: unclosed code fence")
            marks = [(m.group(1), m.group(2)) for m in _MARK.finditer("\n".join(text))]
            for what, why in marks:
                if what == "skip" and not why:
                    raise ValueError(f"{path}:{i + 1}: '<!-- test: skip -->' needs a reason")
            blocks.append(DocBlock(path, i + 2, section, lang, "\n".join(body) + "\n", marks))
            text, i = [], j + 1
            continue
        heading = _re.match(r"^#{1,6}\s+(.*)", line)
        if heading:
            section, text = heading.group(1).strip(), []
        else:
            text.append(line)
        i += 1
    return blocks


_RANK = {"core": 0, "freecad": 1, "ocp": 1}


def doc_chains(path):
    """Python blocks grouped into chains that share one namespace (see the convention).

    Returns a list of ``(kind, [DocBlock, ...])``; skipped blocks are left out (see
    :func:`doc_blocks`).  Kinds "freecad" and "ocp" never share a namespace.
    """
    chains, last, by_section = [], None, {}
    for b in doc_blocks(path):
        if b.kind not in ("core", "freecad", "ocp") or b.skip is not None:
            continue
        what = {m for m, _ in b.marks}
        join = None
        if "fresh" not in what:
            if "continue" in what:
                join = last
                if join is None:
                    raise ValueError(f"{b.where}: '<!-- test: continue -->' but no Python "
                                     "block before it")
            else:       # the section's chain of this kind (other kinds may come between)
                join = by_section.get((b.section, b.kind))
        if join is None:
            last = [b.kind, [b]]
            chains.append(last)
            by_section[(b.section, b.kind)] = last
            continue
        last = join
        by_section[(b.section, b.kind)] = join
        kind = join[0]
        if {kind, b.kind} == {"freecad", "ocp"}:
            raise ValueError(f"{b.where}: a FreeCAD block and an OCP block cannot share a "
                             "namespace (never load OCP and FreeCAD's Part in one process); "
                             "put '<!-- test: fresh -->' before it")
        if _RANK[b.kind] > _RANK[kind]:
            join[0] = b.kind
        join[1].append(b)
    return [(k, m) for k, m in chains]


def _comments(source):
    """{line number: comment text} of a block (tokenize, so '#' in strings is ignored)."""
    import io
    import tokenize
    out = {}
    try:
        for tok in tokenize.generate_tokens(io.StringIO(source).readline):
            if tok.type == tokenize.COMMENT:
                out[tok.start[0]] = tok.string[1:].strip()
    except (tokenize.TokenError, IndentationError, SyntaxError):
        pass
    return out


def _same_value(a, b):
    try:
        A = np.asarray(a, dtype=complex)
        B = np.asarray(b, dtype=complex)
        scale = max(1.0, float(np.max(np.abs(A), initial=0)), float(np.max(np.abs(B), initial=0)))
        return A.size > 0 and bool(np.all(np.abs(A - B) <= 1e-12 * scale))
    except (TypeError, ValueError):
        return a == b


def run_doc_block(block, namespace):
    """Run one block statement by statement in ``namespace``, with the statement checks.

    Raises AssertionError naming ``file:line`` and the statement on the first failure
    (an exception of the code, a wrong printed output or a wrong ``# ==`` value).
    """
    import ast
    import contextlib
    import io
    import traceback
    src = block.source
    if src.lstrip().startswith(">>>"):
        return _run_doctest_block(block, namespace)
    try:
        tree = ast.parse(src, filename=block.where)
    except SyntaxError as e:
        raise AssertionError(f"{block.path}:{block.line + (e.lineno or 1) - 1}: syntax error "
                             f"in the code block: {e.msg}") from None
    comments = _comments(src)
    lines = src.split("\n")
    for stmt in tree.body:
        first, last = stmt.lineno, stmt.end_lineno
        where = f"{block.path}:{block.line + first - 1}"
        text = "\n".join(lines[first - 1:last])
        comment = comments.get(last, "")
        is_print = (isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Call)
                    and isinstance(stmt.value.func, ast.Name) and stmt.value.func.id == "print")
        buf = io.StringIO()
        try:
            if isinstance(stmt, ast.Expr) and not is_print:
                code = compile(ast.Expression(stmt.value), where, "eval")
                value = eval(code, namespace)
            else:
                code = compile(ast.Module([stmt], type_ignores=[]), where, "exec")
                with contextlib.redirect_stdout(buf):
                    exec(code, namespace)
                value = None
        except Exception:
            raise AssertionError(f"{where}: this code block fails as written:\n    {text}\n"
                                 + traceback.format_exc(limit=-3)) from None
        if is_print and comment:
            out = buf.getvalue().strip()
            ok = comment == out or (comment.startswith(out) and out and
                                    _re.match(r"[:;,]| \(|\s+-", comment[len(out):]))
            if not ok:
                raise AssertionError(f"{where}: printed {out!r}, but the comment says the "
                                     f"output is {comment!r}:\n    {text}\n(fix the code or "
                                     "the comment; a remark goes on its own line)")
        elif isinstance(stmt, ast.Expr) and not is_print and comment.startswith("=="):
            other = comment[2:].split("#")[0].strip()
            try:
                expected = eval(other, namespace)
            except Exception as e:
                raise AssertionError(f"{where}: the comment '# == {other}' does not evaluate: "
                                     f"{type(e).__name__}: {e}") from None
            if not _same_value(value, expected):
                raise AssertionError(f"{where}: {text.strip()} is {value!r}, but the comment "
                                     f"says it equals {other} = {expected!r}")
        if is_print:
            print(buf.getvalue(), end="")


def _run_doctest_block(block, namespace):
    """A ``>>>`` block: run as a doctest in ``namespace``; AssertionError with the report."""
    import doctest
    import io
    parser = doctest.DocTestParser()
    test = parser.get_doctest(block.source, namespace, block.where, block.path, block.line - 1)
    test.globs = namespace               # keep the shared namespace (not a copy)
    out = io.StringIO()
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE |
                                   doctest.ELLIPSIS)
    runner.run(test, out=out.write, clear_globs=False)
    if runner.failures:
        raise AssertionError(f"{block.path}:{block.line}: the doctest block fails as "
                             f"written:\n{out.getvalue()}")


def motion_families(max_generic_order):
    """``[(name, motion, t_range)]``: every named family of seed 000 §4/§6 on a range
    where v0* has no root, and ``generic(m, k)`` for every class of each order
    ``m <= max_generic_order`` (the sweep and recognition suites share them)."""
    import RationalMotion as rm
    mo = rm.motions
    return [
        ("quadratic_translation", mo.quadratic_translation(), (-1, 2)),
        ("cubic_translation", mo.cubic_translation(), (0, 1)),
        ("quartic_translation", mo.quartic_translation(), (-0.5, 1.5)),
        ("darboux", mo.darboux(), (-1, 2)),
        ("cubic_darboux", mo.cubic_darboux(), (-1, 1.5)),
        ("roeschel_quartic", mo.roeschel_quartic(), (-1.5, 1.5)),
        ("twin_crank", mo.twin_crank(), (-2, 2)),
        ("spherical", mo.spherical(k=3, seed=1), (-1, 1)),
        ("planar", mo.planar(), (0, 3)),
        ("schoenflies", mo.schoenflies(), (-1, 1)),
    ] + [(f"generic({m},{k})", mo.generic(m, k, seed=m * 10 + k), (-1, 1))
         for m in range(1, max_generic_order + 1) for k in range(m // 2 + 1)]
