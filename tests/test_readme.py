"""The README (and docs/*.md) code blocks run as written.

The blocks are parsed from the Markdown files when the tests run, so a block someone adds
is tested without touching this file.  The convention (the parser is
``doc_blocks`` / ``doc_chains`` / ``run_doc_block`` in tests/helpers.py):

- ```` ```python ```` blocks are run.  Their kind decides where:

  * "core": plain Python - here (pytest; ``tests/freecad/test_fc_core.py`` runs this module
    again inside FreeCAD's Python);
  * "freecad": the block imports FreeCAD, FreeCADGui, Part or Sketcher - in freecadcmd, by
    ``tests/freecad/test_fc_readme.py`` (not here);
  * "ocp": the block imports RationalMotion.ocp, cadquery or OCP - here, in a subprocess of
    the cadquery venv ``.venv-cq`` (skipped when the venv is missing).

- Python blocks of one section (the text between two Markdown headings) of the same kind
  share one namespace and run in order (a block of another kind between them does not
  break that: the plain-Python blocks of a section run apart from its FreeCAD blocks).  An HTML comment in the text before a block changes
  that::

      <!-- test: continue -->      share the namespace of the previous Python block,
                                   even across sections (a remark may follow "continue")
      <!-- test: fresh -->         start a new namespace even inside a section
      <!-- test: skip REASON -->   do not run this block; the reason is required

- Two statement checks make the comments part of the test: ``print(...)  # TEXT`` must
  print TEXT (or a prefix of it followed by ":", ";", ",", " (" or " -"), and
  ``EXPR  # == OTHER`` must equal the value of OTHER to 1e-12.  Other comments are free.

- ```` ```sh ```` blocks (sh, bash, shell, console) are not run (``make demo`` and ``make
  test`` take minutes and install packages): the ``make`` targets they name must exist in
  the Makefile, and the ``tests/...`` / ``bench/...`` paths and ``-t test_...`` modules
  they name must exist.  Blocks without a language are text (the layout tree).
"""
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import RationalMotion as rm
from helpers import doc_blocks, doc_chains, run_doc_block

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
README = os.path.join(ROOT, "README.md")
DOCS = sorted(os.path.join(ROOT, "docs", f) for f in os.listdir(os.path.join(ROOT, "docs"))
              if f.endswith(".md"))
FILES = [README] + DOCS
VENV_PY = os.path.join(ROOT, ".venv-cq", "bin", "python")


def _chains(kind):
    out = []
    for path in FILES:
        for k, blocks in doc_chains(path):
            if k == kind:
                out.append(pytest.param(blocks, id=f"{blocks[0].where} {blocks[0].section}"))
    return out


def run_chain(blocks):
    namespace = {"__name__": "__readme__"}
    for b in blocks:
        run_doc_block(b, namespace)
    return namespace


# ----------------------------------------------------------------------------- the blocks
@pytest.mark.parametrize("blocks", _chains("core"))
def test_core_blocks_run(blocks):
    run_chain(blocks)


@pytest.mark.parametrize("blocks", _chains("ocp"))
def test_ocp_blocks_run(blocks):
    if "FreeCAD" in sys.modules:
        pytest.skip("OCP blocks run from plain pytest only (never OCP and FreeCAD's Part "
                    "in one process tree of a test run)")
    if not os.path.exists(VENV_PY):
        pytest.skip("no cadquery venv .venv-cq (`make test-ocp` creates it)")
    code = ("import sys; sys.path[:0] = [%r, %r]\n"
            "from helpers import doc_chains, run_doc_block\n"
            "chain = [m for k, m in doc_chains(%r) if m[0].line == %d][0]\n"
            "ns = {'__name__': '__readme__'}\n"
            "for b in chain: run_doc_block(b, ns)\n"
            "print('README-OCP-OK')\n"
            % (ROOT, os.path.join(ROOT, "tests"), blocks[0].path, blocks[0].line))
    r = subprocess.run([VENV_PY, "-c", code], capture_output=True, text=True, timeout=300,
                       cwd=ROOT)
    assert r.returncode == 0 and "README-OCP-OK" in r.stdout, r.stdout + r.stderr


def test_readme_has_blocks_of_each_kind():
    kinds = [b.kind for b in doc_blocks(README)]
    for kind in ("core", "freecad", "ocp", "shell"):
        assert kind in kinds, f"README.md has no {kind} block any more: {kinds}"


def test_shell_blocks_name_what_exists():
    with open(os.path.join(ROOT, "Makefile"), encoding="utf-8") as f:
        targets = set(re.findall(r"^([\w-]+):", f.read(), re.M))
    checked = 0
    for path in FILES:
        for b in doc_blocks(path):
            if b.kind != "shell":
                continue
            for line in b.source.split("\n"):
                code = line.split("#")[0]
                for t in re.findall(r"(?:^|;|&&)\s*make\s+([\w-]+)", code):
                    assert t in targets, f"{b.where}: `make {t}` but the Makefile has no {t}"
                    checked += 1
                for p in re.findall(r"\b((?:tests|bench|resources)/[\w./-]+)", code):
                    assert os.path.exists(os.path.join(ROOT, p.rstrip("."))), \
                        f"{b.where}: {p} does not exist"
                    checked += 1
                for m in re.findall(r"-P\s+(\S+)\s+-t\s+(test_\w+)", code):
                    assert os.path.exists(os.path.join(ROOT, m[0], m[1] + ".py")), \
                        f"{b.where}: no test module {m[0]}/{m[1]}.py"
                    checked += 1
    assert checked >= 3


# ----------------------------------------------------------------------------- the checker
def _md(tmp_path, text):
    p = tmp_path / "x.md"
    p.write_text(text, encoding="utf-8")
    return str(p)


def test_checker_print_and_equality_comments(tmp_path):
    good = _md(tmp_path, "## A\n```python\nx = 2\nprint(x + 1, 'ok')     # 3 ok: three\n"
                         "x * 0.5                # == 1.0\n```\n")
    (kind, blocks), = doc_chains(good)
    assert kind == "core"
    run_chain(blocks)
    for wrong in ("print(x + 1)     # 4", "x * 0.5     # == 1.5", "undefined_name"):
        bad = _md(tmp_path, "## A\n```python\nx = 2\n" + wrong + "\n```\n")
        (kind, blocks), = doc_chains(bad)
        with pytest.raises(AssertionError, match=r"x\.md:4"):
            run_chain(blocks)


def test_checker_sections_and_markers(tmp_path):
    path = _md(tmp_path, "\n".join([
        "## One", "```python", "a = 1", "```", "```python", "b = a + 1", "```",
        "## Two", "<!-- test: continue (uses b) -->", "```python", "c = b + 1", "```",
        "<!-- test: fresh -->", "```python", "d = 1", "```",
        "## Three", "```python", "import FreeCAD", "```",
        "<!-- test: skip needs a GUI -->", "```python", "raise SystemExit", "```",
        "```sh", "make demo", "```", "```", "tree", "```", ""]))
    chains = doc_chains(path)
    assert [(k, [b.source.split()[0] for b in m]) for k, m in chains] == [
        ("core", ["a", "b", "c"]), ("core", ["d"]), ("freecad", ["import"])]
    kinds = [(b.kind, b.skip) for b in doc_blocks(path)]
    assert kinds[-3:] == [("core", "needs a GUI"), ("shell", None), ("text", None)]
    assert run_chain(chains[0][1])["c"] == 3
    with pytest.raises(ValueError, match="needs a reason"):
        doc_blocks(_md(tmp_path, "<!-- test: skip -->\n```python\nx = 1\n```\n"))


# ----------------------------------------------------------------------------- issue 13, 4
def test_circle_default_xdir_any_perpendicular_direction():
    """The README's circle with normal (1, 0, 0) (issue 13, item 4): the default xdir is
    a direction perpendicular to the normal, for any normal; an explicit parallel xdir is
    still refused.  Checked by the circle's defining properties, not by its frame."""
    rng = np.random.default_rng(13)
    normals = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, -1), (1, 1e-9, 0),
               (1, 1e-5, 0)] + [tuple(rng.normal(size=3)) for _ in range(20)]
    for n in normals:
        nu = np.asarray(n, float) / np.linalg.norm(n)
        c = np.array([0, 0.3, 0])
        for curve, r in ((rm.profiles.circle(center=c, radius=0.5, normal=n), 0.5),
                         (rm.profiles.arc(center=c, radius=0.5, start=0.2, end=2.0,
                                          normal=n), 0.5)):
            for u in np.linspace(curve.knots[0], curve.knots[-1], 13):
                p = curve.evaluate(u)
                assert abs((p - c) @ nu) < 1e-14, (n, u)                # in the plane
                assert abs(np.linalg.norm(p - c) - r) < 1e-14, (n, u)    # on the circle
        e = rm.profiles.ellipse(center=c, a=2, b=1, normal=n)
        pts = np.array([e.evaluate(u) for u in np.linspace(-1, 3, 17)])
        assert np.max(np.abs((pts - c) @ nu)) < 1e-13
        d = np.linalg.norm(pts - c, axis=1)
        assert abs(d.max() - 2) < 1e-13 and abs(d.min() - 1) < 1e-13
    # the previous default for every normal it accepted: angle 0 on the projected x-axis
    p0 = rm.profiles.circle(radius=2, normal=(0, 1, 1)).evaluate(0.0)
    assert np.allclose(p0, (2, 0, 0), atol=1e-15)
    with pytest.raises(ValueError, match="parallel to the normal"):
        rm.profiles.circle(normal=(1, 0, 0), xdir=(2, 0, 0))
    with pytest.raises(ValueError, match="xdir must be non-zero"):
        rm.profiles.circle(xdir=(0, 0, 0))


def test_readme_sweep_of_that_circle_is_exact():
    """The README's Bewegfläche block: S(u, v) = B(u) p(v) for the circle above."""
    from fractions import Fraction
    M = rm.Motion(d=[[0, 1], [0], [0], [1]], v0=[Fraction(1, 2)], v=[[0], [0], [0, 3]])
    profile = rm.profiles.circle(center=(0, 0.3, 0), radius=0.5, normal=(1, 0, 0))
    S = rm.sweep(M, profile, t_range=(-1, 2))
    from helpers import moved_point
    for t in (-1, -0.2, 0.3, 1.7, 2):
        for v in (-1, 0.1, 1.5, 3):
            assert np.allclose(S.evaluate(t, v), moved_point(M, profile.evaluate(v), t),
                               atol=1e-13)
