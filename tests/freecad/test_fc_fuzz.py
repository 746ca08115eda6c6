"""Random documents (issue 13): motions, sketches, t-ranges, modes; edit, save, reopen, undo.

    freecadcmd -P tests/freecad -t test_fc_fuzz -M .
    RM_FUZZ_SEED=7 RM_FUZZ_CASES=500 freecadcmd -P tests/freecad -t test_fc_fuzz -M .

Each case (reproducible alone from the seed and its number: ``random.Random(f"{seed}:{i}")``)
builds a document with

- a motion: a family, ``generic(m, k)`` or a family with random coefficient texts
  (valid polynomials, fractions, garbage, ``nan``, ``1e400``, empty), a random fixed frame;
- a sketch at a random placement with random geometry of every Sketcher edge type (lines,
  arcs, circles, ellipses, arcs of ellipse, hyperbola and parabola, B-splines, construction
  geometry, points, profiles of many edges, tiny edges);
- a MotionSurface with a random t-range (ordinary, reversed, empty, tiny, at large |t|,
  whole motion) and Mode (faces, shell, solid), sometimes a Trajectory;

then applies random operations (edit coefficients / range / mode / sketch / placement,
delete the sketch, save and reopen, undo and redo).  After every step it asserts:

- no exception escapes (make_* may refuse bad arguments with a ValueError only);
- every Status is "OK..." or "Invalid: REASON" with a reason in the project's own words
  (not empty, no raw kernel or Python text such as "NCollection", "Standard_", "Unknown
  exception", "TopoDS", "object has no attribute", "Traceback");
- every valid MotionSurface is exact: each B-spline face satisfies
  ``S(u, v) = F . B(t(u)) . F^-1 . p(v)`` to 1e-10 of the model size, with ``B(t) . p`` by
  ``moved_point`` (tests/helpers.py, eqs. 10-12 from the normalized polynomials);
- a reopened document has the same poles, weights and knots as the saved one;
- no half-built objects: every FeaturePython has its proxy and Status, an undone creation
  leaves no trace.

No hang: the cases run in a child ``freecadcmd`` that reports each case's start and end to
a file; a case that does not end within RM_FUZZ_HANG seconds (default 20) is a hang - the
child is killed, the case recorded, and a new child goes on with the next case.

Environment: RM_FUZZ_SEED (default 13), RM_FUZZ_CASES (default 40), RM_FUZZ_FIRST (0),
RM_FUZZ_HANG (20), RM_FUZZ_REPORT (a file for the JSON summary).  KNOWN_ISSUES below lists
the filters for failures that are known and owned elsewhere; each filtered case is counted
and printed, never silently dropped.
"""
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
import traceback
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TESTS = os.path.dirname(HERE)
for _p in (ROOT, TESTS, HERE):
    if _p not in sys.path:
        sys.path.insert(0, _p)

SEED = int(os.environ.get("RM_FUZZ_SEED", "13"))
CASES = int(os.environ.get("RM_FUZZ_CASES", "40"))
FIRST = int(os.environ.get("RM_FUZZ_FIRST", "0"))
HANG = float(os.environ.get("RM_FUZZ_HANG", "20"))
RTOL = 1e-10

# Text that is not the project's own words: kernel exception texts and Python internals.
RAW_MARKERS = ("NCollection", "Standard_", "Unknown exception", "TopoDS", "BRep_", "Geom_",
               "StdFail", "gp_", "OCCError", "Traceback", "object has no attribute",
               "NoneType", "index out of range", "unsupported operand", "KeyError",
               "not subscriptable", "takes ", "positional argument", "<class", "0x7f",
               "ZeroDivisionError", "division by zero", "OverflowError", "invalid literal")

# Known failures owned by other parts of the project: (name, what, predicate on a failure
# text).  A matching failure is counted as known, printed, and does not fail the test.
KNOWN_ISSUES = []      # (name, what, predicate); none today (whole-float-second-patch is
                       # fixed in sweep.py and covered by tests/test_sweep.py)


def known_issue(text):
    for name, _what, pred in KNOWN_ISSUES:
        if pred(text):
            return name
    return None


# ============================================================================ the child side
def _rand_texts(rng):
    """A random coefficient text: mostly valid, sometimes garbage."""
    r = rng.random()
    if r < 0.8:
        n = rng.randint(1, 4)
        parts = []
        for _ in range(n):
            c = rng.random()
            if c < 0.3:
                parts.append(str(rng.randint(-5, 5)))
            elif c < 0.6:
                parts.append(f"{rng.randint(-9, 9)}/{rng.randint(1, 9)}")
            else:
                parts.append(repr(round(rng.uniform(-3, 3), rng.randint(1, 6))))
        return ", ".join(parts)
    return rng.choice(["", "0", "abc", "1,,2", "nan", "inf", "1e400", "1/0", "1j", "(1, 2)",
                       "1e-300, 1e300", "0, 0, 0", "  ", "1;2", "--1", "1e5, -1e5, 3",
                       "0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8"])


def _geometry(rng, Part, V, n_max):
    """Random sketch geometry (sketch coordinates, z = 0): [(geometry, construction)]."""
    out = []

    def pt(scale=2.0):
        return V(rng.uniform(-scale, scale), rng.uniform(-scale, scale), 0)

    kinds = ["line", "arc", "circle", "ellipse", "arc_ellipse", "arc_hyperbola",
             "arc_parabola", "bspline", "point", "polyline", "tiny"]
    weights = [1, 1, 1, 1, 1, 0.7, 0.7, 1, 0.4, 0.7, 0.25]
    for _ in range(rng.randint(1, n_max)):
        kind = rng.choices(kinds, weights)[0]
        try:
            if kind == "line":
                a = pt()
                g = Part.LineSegment(a, a + V(rng.uniform(0.1, 3), rng.uniform(-2, 2), 0))
            elif kind == "tiny":
                a = pt()
                g = Part.LineSegment(a, a + V(10 ** rng.uniform(-13, -5), 0, 0))
            elif kind == "arc":
                c = Part.Circle(pt(), V(0, 0, 1), rng.uniform(0.05, 2))
                a0 = rng.uniform(-3, 3)
                g = Part.ArcOfCircle(c, a0, a0 + rng.uniform(0.1, 6))
            elif kind == "circle":
                g = Part.Circle(pt(), V(0, 0, 1), rng.uniform(0.05, 2))
            elif kind in ("ellipse", "arc_ellipse"):
                a = rng.uniform(0.2, 2.5)
                b = rng.uniform(0.05, a * 0.95)
                c = pt()
                e = Part.Ellipse(c + V(a, 0, 0), c + V(0, b, 0), c)
                if kind == "ellipse":
                    g = e
                else:
                    a0 = rng.uniform(-3, 3)
                    g = Part.ArcOfEllipse(e, a0, a0 + rng.uniform(0.1, 6))
            elif kind == "arc_hyperbola":
                h = Part.Hyperbola()
                h.MajorRadius = rng.uniform(0.3, 2)
                h.MinorRadius = rng.uniform(0.2, 2)
                h.Center = pt()
                u0 = rng.uniform(-1.5, 1)
                g = Part.ArcOfHyperbola(h, u0, u0 + rng.uniform(0.1, 1.5))
            elif kind == "arc_parabola":
                p = Part.Parabola()
                p.Focal = rng.uniform(0.1, 2)
                p.Center = pt()
                u0 = rng.uniform(-2, 1)
                g = Part.ArcOfParabola(p, u0, u0 + rng.uniform(0.1, 2))
            elif kind == "bspline":
                deg = rng.randint(1, 4)
                npoles = rng.randint(deg + 1, deg + 5)
                periodic = rng.random() < 0.25
                poles = [pt() for _ in range(npoles)]
                g = Part.BSplineCurve()
                g.buildFromPoles(poles, periodic, deg)
                if rng.random() < 0.5:
                    for i in range(1, g.NbPoles + 1):
                        g.setWeight(i, rng.uniform(0.3, 3))
            elif kind == "point":
                g = Part.Point(pt())
            else:                                   # a connected many-edge polyline
                n = rng.choice([5, 20, 40]) if n_max > 2 else 3
                a = pt()
                for _ in range(n):
                    b = a + V(rng.uniform(0.05, 0.4), rng.uniform(-0.3, 0.3), 0)
                    out.append((Part.LineSegment(a, b), False))
                    a = b
                continue
        except Exception as e:                      # a random geometry OCC will not build
            out.append(("skipped", f"{kind}: {type(e).__name__}: {e}"))
            continue
        out.append((g, rng.random() < 0.12))
    return out


def _placement(rng, FreeCAD):
    V = FreeCAD.Vector
    if rng.random() < 0.4:
        return FreeCAD.Placement()
    axis = V(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
    if axis.Length < 1e-3:
        axis = V(0, 0, 1)
    return FreeCAD.Placement(V(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)),
                             FreeCAD.Rotation(axis, rng.uniform(-180, 180)))


def _t_range(rng):
    r = rng.random()
    if r < 0.55:
        return "ordinary", (-1.0, 1.0) if rng.random() < 0.5 else \
            tuple(sorted((rng.uniform(-4, 4), rng.uniform(-4, 4))))
    if r < 0.65:
        return "whole", None
    if r < 0.72:
        a = rng.uniform(-3, 3)
        return "reversed", (a, a - rng.uniform(0, 2))
    if r < 0.82:
        a = rng.choice([0.0, rng.uniform(-5, 5), 1e3, -1e4])
        return "tiny", (a, a + 10 ** rng.uniform(-13, -3))
    if r < 0.9:
        a = rng.choice([1e6, -1e7, 1e9, 1e12])
        return "large", (a, a + 10 ** rng.uniform(-9, 2))
    if r < 0.95:
        return "wide", (-10 ** rng.uniform(0, 4), 10 ** rng.uniform(0, 4))
    return "nonfinite", rng.choice([(float("nan"), 1.0), (0.0, float("inf")),
                                    (-float("inf"), 0.0)])


def run_case(seed, i, workdir):
    """One random document; returns a dict: counts and failures (texts)."""
    import FreeCAD
    import Part
    import Sketcher                                    # noqa: F401
    import numpy as np
    import RationalMotion as rm
    from RationalMotion import app
    from RationalMotion.app.motion_object import COEFFICIENT_PROPERTIES, core_motion
    from RationalMotion.app.surface_object import profile_curves
    from helpers import moved_point
    import test_fc_no_workbench as nwb

    V = FreeCAD.Vector
    rng = random.Random(f"{seed}:{i}")
    res = {"case": i, "log": [], "failures": [], "surfaces_ok": 0, "surfaces_invalid": 0,
           "reasons": [], "kernel_translated": 0, "checked_faces": 0}
    log = res["log"]

    def fail(text):
        res["failures"].append(text)

    doc = FreeCAD.newDocument(f"Fuzz{i}")
    doc.UndoMode = 1
    names = {}

    def get(key):
        n = names.get(key)
        return doc.getObject(n) if n else None

    def check_status(obj, where):
        if obj is None or "Status" not in obj.PropertiesList:
            return
        s = obj.Status
        if s.startswith("OK"):
            return "ok"
        if not s.startswith("Invalid:"):
            fail(f"{where}: {obj.Name}: Status is neither OK nor Invalid: {s!r}")
            return
        reason = s[len("Invalid:"):].strip()
        if len(reason) < 10:
            fail(f"{where}: {obj.Name}: empty or too short reason: {s!r}")
        for m in RAW_MARKERS:
            if m in reason:
                fail(f"{where}: {obj.Name}: raw kernel/Python text {m!r} in the reason: {s!r}")
                break
        if "OCC failed while building" in reason:
            res["kernel_translated"] += 1
            res.setdefault("kernel_cases", []).append(f"{where}: {log[-8:]}")
        res["reasons"].append(reason[:100])
        return "invalid"

    def check_exact(surf, where):
        shape = surf.Shape
        if shape.isNull():
            fail(f"{where}: {surf.Name}: Status OK but the shape is null")
            return
        try:
            curves = profile_curves(surf.Profile)
            M = core_motion(surf.Motion)
        except ValueError as e:
            fail(f"{where}: {surf.Name}: Status OK but its inputs are refused: {e}")
            return
        F = surf.Motion.FixedFrame
        Finv = F.inverse()
        size = max(shape.BoundBox.DiagonalLength, 1e-300)
        whole = surf.WholeMotion
        for k, face in enumerate(shape.Faces):
            S = face.Surface
            if type(S).__name__ != "BSplineSurface":
                continue                                  # a planar cap
            u0, u1, v0, v1 = S.bounds()
            cands = [c for c in curves
                     if abs(c.knots[0] - v0) <= 1e-9 * max(1, abs(v0))
                     and abs(c.knots[-1] - v1) <= 1e-9 * max(1, abs(v1))]
            if not cands:
                fail(f"{where}: {surf.Name}: face {k + 1}: no profile curve has the v-range "
                     f"[{v0}, {v1}]")
                continue
            best, worst = math.inf, None
            us = [u0 + (u1 - u0) * a for a in (0.0, 0.37, 1.0)]
            vs = [v0 + (v1 - v0) * b for b in (0.0, 0.61, 1.0)]
            if whole:
                us = [u for u in us if abs(u - 2.0) > 1e-3] + [-0.5, 2.5]
            for c in cands:
                err, at = 0.0, None
                for u in us:
                    t = u if (not whole or u <= 1) else 1.0 / (2.0 - u)
                    for v in vs:
                        pw = c.evaluate(min(max(v, c.knots[0]), c.knots[-1]))
                        local = Finv.multVec(V(*map(float, pw)))
                        q = moved_point(M, np.array([local.x, local.y, local.z]), t)
                        w = F.multVec(V(*map(float, q)))
                        e = (S.value(u, v) - w).Length
                        if e > err:
                            err, at = e, (u, v)
                if err < best:
                    best, worst = err, at
                if best <= RTOL * size:
                    break
            res["checked_faces"] += 1
            if not best <= RTOL * size:
                fail(f"{where}: {surf.Name}: face {k + 1} deviates from B(t).p(v) by "
                     f"{best:.3g} = {best / size:.3g} of the model size at (u, v) = {worst} "
                     f"(TStart={surf.TStart}, TEnd={surf.TEnd}, whole={whole}, "
                     f"mode={surf.Mode}, motion order {M.order}, exact={M.exact})")

    def check_all(where):
        for o in doc.Objects:
            if o.TypeId in ("Part::FeaturePython", "App::FeaturePython"):
                if getattr(o, "Proxy", None) is None:
                    fail(f"{where}: {o.Name}: a FeaturePython without its proxy (half built)")
                    continue
                if "Status" not in o.PropertiesList:
                    fail(f"{where}: {o.Name}: no Status property (half built)")
                    continue
                st = check_status(o, where)
                if getattr(o.Proxy, "Type", "") == "MotionSurface" or \
                        type(o.Proxy).__name__ == "MotionSurfaceProxy":
                    if st == "ok":
                        check_exact(o, where)

    def step(where, fn):
        log.append(where)
        try:
            fn()
        except ValueError as e:                  # make_* may refuse bad arguments
            msg = str(e)
            if not msg.strip() or any(m in msg for m in RAW_MARKERS):
                fail(f"{where}: ValueError without own words: {msg!r}")
        except Exception:
            fail(f"{where}: exception escaped:\n{traceback.format_exc(limit=6)}")
        try:
            check_all(where)
        except Exception:
            fail(f"{where}: the check itself failed:\n{traceback.format_exc(limit=6)}")

    # -- the motion
    r = rng.random()
    families = [f for f in rm.motions.FAMILIES if f != "generic"]
    if r < 0.4:
        fam = rng.choice(families)
        step(f"motion family {fam}", lambda: names.__setitem__(
            "motion", app.make_motion(doc, fam).Name))
    elif r < 0.7:
        m = rng.randint(1, 6)
        k = rng.randint(0, m // 2)
        step(f"motion generic({m}, {k})", lambda: names.__setitem__(
            "motion", app.make_motion(doc, "generic", order=m, klass=k).Name))
    else:
        fam = rng.choice(families)
        step(f"motion family {fam} + texts", lambda: names.__setitem__(
            "motion", app.make_motion(doc, fam).Name))
        for _ in range(rng.randint(1, 3)):
            prop, text = rng.choice(COEFFICIENT_PROPERTIES), _rand_texts(rng)

            def edit(prop=prop, text=text):
                setattr(get("motion"), prop, text)
                doc.recompute()
            step(f"motion {prop} = {text!r}", edit)
    if get("motion") is None:
        step("fallback motion darboux", lambda: names.__setitem__(
            "motion", app.make_motion(doc, "darboux").Name))
    if rng.random() < 0.3 and get("motion") is not None:
        pl = _placement(rng, FreeCAD)
        step(f"fixed frame {pl}", lambda: (setattr(get("motion"), "FixedFrame", pl),
                                           doc.recompute()))

    # -- the sketch
    sk = doc.addObject("Sketcher::SketchObject", "Profile")
    names["sketch"] = sk.Name
    sk.Placement = _placement(rng, FreeCAD)
    n_max = rng.choice([1, 2, 3, 5, 8])
    geos = _geometry(rng, Part, V, n_max)

    def add_geos():
        for g, constr in geos:
            if g == "skipped":
                log.append("geometry " + constr)
                continue
            get("sketch").addGeometry(g, constr)
        doc.recompute()
    step(f"sketch {len(geos)} geometries: " +
         ", ".join(type(g).__name__ if g != "skipped" else "skipped" for g, _ in geos[:12]),
         add_geos)

    # -- the surface
    kind, tr = _t_range(rng)
    mode = rng.choice(["faces", "shell", "solid"])

    def make_surface():
        o = app.make_sweep(doc, get("motion"), get("sketch"), t_range=tr,
                           whole=(kind == "whole"), mode=mode)
        names["surface"] = o.Name
    step(f"sweep t={kind} {tr} mode={mode}", make_surface)
    if get("surface") is not None:
        st = check_status(get("surface"), "count")
        res["reasons"] = res["reasons"][:-1] if st == "invalid" else res["reasons"]
    if rng.random() < 0.3 and get("sketch") is not None and get("sketch").Shape.Vertexes:
        step("trajectory of Vertex1", lambda: names.__setitem__(
            "trajectory", app.make_trajectory(doc, get("motion"), (get("sketch"),
                                                                    "Vertex1")).Name))

    # -- random operations
    ops = ["coeff", "range", "mode", "whole", "geo", "placement", "save", "undo",
           "delete_sketch", "save"]
    for n in range(rng.randint(2, 5)):
        op = rng.choice(ops)
        surf, motion, sketch = get("surface"), get("motion"), get("sketch")
        if op == "coeff" and motion is not None:
            prop, text = rng.choice(COEFFICIENT_PROPERTIES), _rand_texts(rng)
            step(f"op {n}: {prop} = {text!r}",
                 lambda: (setattr(get("motion"), prop, text), doc.recompute()))
        elif op == "range" and surf is not None:
            _kind, tr2 = _t_range(rng)
            if tr2 is not None:
                step(f"op {n}: range {tr2}",
                     lambda: (setattr(get("surface"), "TStart", tr2[0]),
                              setattr(get("surface"), "TEnd", tr2[1]), doc.recompute()))
        elif op == "mode" and surf is not None:
            md = rng.choice(["faces", "shell", "solid"])
            step(f"op {n}: mode {md}", lambda: (setattr(get("surface"), "Mode", md),
                                                doc.recompute()))
        elif op == "whole" and surf is not None:
            step(f"op {n}: whole toggled", lambda: (
                setattr(get("surface"), "WholeMotion", not get("surface").WholeMotion),
                doc.recompute()))
        elif op == "geo" and sketch is not None:
            extra = _geometry(rng, Part, V, 2)

            def geo_edit(extra=extra):
                s = get("sketch")
                if s.GeometryCount and rng.random() < 0.5:
                    s.delGeometry(rng.randrange(s.GeometryCount))
                for g, constr in extra:
                    if g != "skipped":
                        s.addGeometry(g, constr)
                doc.recompute()
            step(f"op {n}: sketch edit", geo_edit)
        elif op == "placement" and sketch is not None:
            pl = _placement(rng, FreeCAD)
            step(f"op {n}: sketch placement", lambda: (
                setattr(get("sketch"), "Placement", pl), doc.recompute()))
        elif op == "delete_sketch" and sketch is not None:
            def delete():
                doc.removeObject(names.pop("sketch"))
                doc.recompute()
            step(f"op {n}: delete the sketch", delete)
            s2 = get("surface")
            if s2 is not None and s2.Status.startswith("OK"):
                fail(f"op {n}: the sketch is deleted but {s2.Name} says {s2.Status!r}")
        elif op == "save":
            def save_reopen():
                nonlocal doc
                before = _rm_only(nwb.dump_document(doc))
                path = os.path.join(workdir, f"fuzz{i}.FCStd")
                doc.saveAs(path)
                FreeCAD.closeDocument(doc.Name)
                doc = FreeCAD.openDocument(path)
                doc.UndoMode = 1
                after = _rm_only(nwb.dump_document(doc))
                diff = _dump_diff(after, before, tol=1e-13)   # BRep text: ~15 digits
                if diff:
                    fail(f"op {n}: the reopened document differs: {diff}")
            step(f"op {n}: save and reopen", save_reopen)
        elif op == "undo":
            def undo_redo():
                if not doc.UndoCount:
                    return
                before = sorted(o.Name for o in doc.Objects)
                doc.undo()
                doc.recompute()
                check_all("after undo")
                doc.redo()
                doc.recompute()
                after = sorted(o.Name for o in doc.Objects)
                if before != after:
                    fail(f"op {n}: undo + redo changed the objects: {before} -> {after}")
            step(f"op {n}: undo, redo", undo_redo)
    for st in (check_status(get("surface"), "final"),):
        if st == "ok":
            res["surfaces_ok"] += 1
        elif st == "invalid":
            res["surfaces_invalid"] += 1
    FreeCAD.closeDocument(doc.Name)
    return res


def _rm_only(dump):
    """The RationalMotion objects of a document dump (they have a Status); a sketch
    re-solves on opening, which may move its edges by an ulp."""
    return {k: v for k, v in dump.items() if "Status" in v["properties"]}


def _dump_diff(got, want, where="", tol=1e-15):
    if isinstance(want, dict):
        if not isinstance(got, dict) or sorted(got) != sorted(want):
            return f"{where}: keys {sorted(got) if isinstance(got, dict) else got} != " \
                   f"{sorted(want)}"
        for k in want:
            d = _dump_diff(got[k], want[k], f"{where}.{k}", tol)
            if d:
                return d
        return ""
    if isinstance(want, list):
        if not isinstance(got, list) or len(got) != len(want):
            return f"{where}: length {len(got) if isinstance(got, list) else got} != {len(want)}"
        for j, (a, b) in enumerate(zip(got, want)):
            d = _dump_diff(a, b, f"{where}[{j}]", tol)
            if d:
                return d
        return ""
    if isinstance(want, float) and isinstance(got, float):
        if got == want or (math.isnan(want) and math.isnan(got)):
            return ""
        return "" if abs(got - want) <= tol * max(1.0, abs(want)) else f"{where}: {got} != {want}"
    return "" if got == want else f"{where}: {got!r} != {want!r}"


def child_main():
    """The child freecadcmd: run cases FIRST.. and report to RM_FUZZ_CHILD_OUT."""
    out = os.environ["RM_FUZZ_CHILD_OUT"]
    first, last = int(os.environ["RM_FUZZ_CHILD_FIRST"]), int(os.environ["RM_FUZZ_CHILD_LAST"])
    seed = int(os.environ["RM_FUZZ_SEED"])
    workdir = os.environ["RM_FUZZ_CHILD_WORK"]
    import FreeCAD
    FreeCAD.Console.PrintMessage("")       # FreeCAD is up
    with open(out, "a") as f:
        f.write(json.dumps({"ready": True}) + "\n")
    for i in range(first, last):
        with open(out, "a") as f:
            f.write(json.dumps({"start": i}) + "\n")
        try:
            res = run_case(seed, i, workdir)
        except Exception:
            res = {"case": i, "failures": ["the case crashed:\n" + traceback.format_exc()],
                   "log": []}
        for name in list(FreeCAD.listDocuments()):
            try:
                FreeCAD.closeDocument(name)
            except Exception:
                pass
        with open(out, "a") as f:
            f.write(json.dumps({"end": i, "result": res}) + "\n")


# ============================================================================ the parent side
def run_sweep(seed, first, count, hang=HANG):
    """Run cases first..first+count in child freecadcmds; returns the summary dict."""
    work = tempfile.mkdtemp(prefix="rm_fuzz_")
    out = os.path.join(work, "progress.jsonl")
    freecadcmd = shutil.which("freecadcmd") or shutil.which("FreeCADCmd")
    results, hangs, crashes = {}, [], []
    nxt, last = first, first + count
    try:
        while nxt < last:
            if os.path.exists(out):
                os.remove(out)
            env = dict(os.environ, RM_FUZZ_CHILD_OUT=out, RM_FUZZ_CHILD_FIRST=str(nxt),
                       RM_FUZZ_CHILD_LAST=str(last), RM_FUZZ_SEED=str(seed),
                       RM_FUZZ_CHILD_WORK=work)
            log = open(os.path.join(work, "child.log"), "w")
            proc = subprocess.Popen([freecadcmd, os.path.abspath(__file__)], cwd=work, env=env,
                                    stdout=log, stderr=subprocess.STDOUT)
            started, current, seen, killed = time.monotonic(), None, 0, False
            while True:
                time.sleep(0.1)
                done = proc.poll() is not None      # before reading: then nothing is missed
                lines = []
                if os.path.exists(out):
                    with open(out) as f:
                        lines = [ln for ln in f.read().split("\n") if ln.strip()]
                for ln in lines[seen:]:
                    try:
                        msg = json.loads(ln)
                    except ValueError:
                        break
                    seen += 1
                    if "start" in msg:
                        current, started = msg["start"], time.monotonic()
                    elif "end" in msg:
                        results[msg["end"]] = msg["result"]
                        current, nxt = None, msg["end"] + 1
                    elif "ready" in msg:
                        started = time.monotonic()
                if done:
                    break
                limit = hang if current is not None else 180
                if time.monotonic() - started > limit:
                    proc.kill()
                    proc.wait()
                    killed = True
                    if current is not None:
                        hangs.append(current)
                        nxt = current + 1
                    else:
                        crashes.append((nxt, "the child did not start"))
                        nxt = last
                    break
            log.close()
            if killed:
                continue
            if nxt < last:          # the child ended without finishing its cases
                with open(os.path.join(work, "child.log"), errors="replace") as f:
                    tail = f.read()[-2000:]
                at = current if current is not None else nxt
                crashes.append((at, f"the child died (exit {proc.returncode}) in case {at}:"
                                    f"\n{tail}"))
                nxt = at + 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return summarize(seed, first, count, results, hangs, crashes)


def summarize(seed, first, count, results, hangs, crashes):
    failures, known = [], []
    for i in sorted(results):
        for text in results[i].get("failures", []):
            k = known_issue(text)
            (known if k else failures).append((i, k, text))
    for i in hangs:
        text = f"hang: case {i} did not end within {HANG:g} s"
        k = known_issue(text)
        (known if k else failures).append((i, k, text))
    for i, text in crashes:
        failures.append((i, None, text))
    rs = results.values()
    return {
        "seed": seed, "first": first, "cases": count, "finished": len(results),
        "hangs": hangs, "crashes": [c[0] for c in crashes],
        "surfaces_valid": sum(r.get("surfaces_ok", 0) for r in rs),
        "surfaces_invalid_with_reason": sum(r.get("surfaces_invalid", 0) for r in rs),
        "kernel_failures_translated": sum(1 for r in rs if r.get("kernel_translated")),
        "faces_checked_exact": sum(r.get("checked_faces", 0) for r in rs),
        "failures": failures, "known": known,
        "cases_with_failures": sorted({i for i, _, _ in failures}),
        "reasons": sorted({x for r in rs for x in r.get("reasons", [])})[:200],
        "kernel_cases": [(r["case"], k) for r in rs for k in r.get("kernel_cases", [])],
    }


class RandomDocuments(unittest.TestCase):
    def test_random_documents(self):
        s = run_sweep(SEED, FIRST, CASES)
        report = os.environ.get("RM_FUZZ_REPORT")
        if report:
            with open(report, "w") as f:
                json.dump(s, f, indent=1)
        print(f"\nfuzz seed {s['seed']}: {s['cases']} cases, {s['finished']} finished, "
              f"{s['surfaces_valid']} valid surfaces ({s['faces_checked_exact']} faces exact "
              f"to {RTOL:g}), {s['surfaces_invalid_with_reason']} invalid with a reason "
              f"({s['kernel_failures_translated']} cases with a translated kernel failure), "
              f"{len(s['failures'])} failures, {len(s['known'])} known issues, "
              f"hangs {s['hangs']}")
        for i, k, text in s["known"]:
            print(f"  known issue {k} (case {i}): {text[:300]}")
        msg = "\n".join(f"case {i} (RM_FUZZ_SEED={SEED} RM_FUZZ_FIRST={i} RM_FUZZ_CASES=1): "
                        f"{text}" for i, _, text in s["failures"][:15])
        self.assertEqual(s["failures"], [], msg)
        self.assertGreater(s["finished"], 0)
        self.assertGreater(s["surfaces_valid"], 0, "no valid surface in the whole run")


# freecadcmd runs a file as a module named after it, so the child is told by the
# environment: the parent passes RM_FUZZ_CHILD_OUT to the child only (never os.environ).
if os.environ.get("RM_FUZZ_CHILD_OUT"):
    child_main()
elif __name__ == "__main__":
    unittest.main()
