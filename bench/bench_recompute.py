"""Recompute time of a MotionSurface after a sketch change, against a Part Loft.

    freecadcmd bench/bench_recompute.py            (RM_BENCH_OUT=path.md to save the table)

For profiles of 1, 20 and 200 edges (a zig-zag of lines and arcs, one sketch
datum changed between runs) the document holds:
- a MotionSurface: the exact Bewegfläche of the sketch under a Darboux motion,
  t in [0, 1] (one face per edge);
- a Part Loft of the same sketch through 16 positions of the same motion
  (App::Links to the sketch, LinkPlacement = the pose at t_i), the usual way to
  approximate such a surface in FreeCAD.
After each datum change the sketch is solved once, then each of the two
features is recomputed alone and timed (median of REPEATS runs).
"""
import math
import os
import statistics
import sys
import time

import FreeCAD
import Part
import Sketcher

HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else \
    os.path.join(os.getcwd(), "bench")
ROOT = os.path.dirname(HERE)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

import RationalMotion as rm                       # noqa: E402
from RationalMotion import app                    # noqa: E402

V = FreeCAD.Vector
EDGES = (1, 20, 200)
SECTIONS = 16
REPEATS = 5


def zigzag_sketch(doc, n):
    """n connected edges, lines and arcs alternating; datum "X0" moves the whole profile."""
    sk = doc.addObject("Sketcher::SketchObject", f"Profile{n}")
    r = math.sqrt(0.125)
    for i in range(n):
        x = 2.0 + (i // 2)
        if i % 2 == 0:                                  # (x, 0) -> (x + 0.5, 0.5)
            sk.addGeometry(Part.LineSegment(V(x, 0, 0), V(x + 0.5, 0.5, 0)))
            if i:
                sk.addConstraint(Sketcher.Constraint("Coincident", i, 1, i - 1, 1))
        else:                                           # arc (x + 1, 0) -> (x + 0.5, 0.5)
            c = Part.Circle(V(x + 0.75, 0.25, 0), V(0, 0, 1), r)
            sk.addGeometry(Part.ArcOfCircle(c, -math.pi / 4, 3 * math.pi / 4))
            sk.addConstraint(Sketcher.Constraint("Coincident", i, 2, i - 1, 2))
    c = sk.addConstraint(Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 2.0))
    sk.renameConstraint(c, "X0")
    doc.recompute()
    return sk


def loft_of(doc, sketch, motion_obj, t_range=(0.0, 1.0), solid=False):
    links = []
    for i in range(SECTIONS):
        t = t_range[0] + (t_range[1] - t_range[0]) * i / (SECTIONS - 1)
        ln = doc.addObject("App::Link", f"{sketch.Name}_at{i}")
        ln.LinkedObject = sketch
        ln.LinkPlacement = motion_obj.Proxy.pose(motion_obj, t)
        links.append(ln)
    loft = doc.addObject("Part::Loft", f"Loft{sketch.Name}")
    loft.Sections = links
    loft.Solid = solid
    loft.Ruled = False
    doc.recompute()
    return loft


def timed(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def bench():
    doc = FreeCAD.newDocument("BenchRecompute")
    motion = app.make_motion(doc, rm.motions.darboux())
    rows = []
    for n in EDGES:
        sk = zigzag_sketch(doc, n)
        surf = app.make_sweep(doc, motion, sk, t_range=(0.0, 1.0))
        assert surf.Status == "OK", surf.Status
        loft = loft_of(doc, sk, motion)
        loft_ok = not loft.Shape.isNull() and loft.Shape.isValid()
        ts, tl, tsk = [], [], []
        for r in range(REPEATS):
            sk.setDatum("X0", FreeCAD.Units.Quantity(f"{2.0 + 0.1 * (r % 2 + 1)} mm"))
            tsk.append(timed(sk.recompute))
            ts.append(timed(surf.recompute))
            tl.append(timed(loft.recompute))
            doc.recompute()
        assert surf.Status == "OK" and surf.Shape.isValid()
        faces = len(surf.Shape.Faces)
        lfaces = len(loft.Shape.Faces) if loft_ok else 0
        rows.append((n, statistics.median(tsk), statistics.median(ts), statistics.median(tl),
                     faces, lfaces, loft_ok))
    FreeCAD.closeDocument(doc.Name)
    return rows


def closed_polygon_sketch(doc, n):
    """A closed regular n-gon (issue 11's 200-edge solid case); datum "R" scales it."""
    sk = doc.addObject("Sketcher::SketchObject", f"Polygon{n}")
    pts = [V(3 + math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n), 0)
           for i in range(n)]
    for i in range(n):
        sk.addGeometry(Part.LineSegment(pts[i], pts[(i + 1) % n]))
    for i in range(n):
        sk.addConstraint(Sketcher.Constraint("Coincident", i, 2, (i + 1) % n, 1))
    c = sk.addConstraint(Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 4.0))
    sk.renameConstraint(c, "X0")
    doc.recompute()
    return sk


def bench_solid(n=200):
    """Mode "solid" (caps, one closed shell from shared edges) against a solid Loft."""
    doc = FreeCAD.newDocument("BenchRecomputeSolid")
    motion = app.make_motion(doc, rm.motions.darboux())
    sk = closed_polygon_sketch(doc, n)
    surf = app.make_sweep(doc, motion, sk, t_range=(0.0, 1.0), mode="solid")
    assert surf.Status == "OK", surf.Status
    loft = loft_of(doc, sk, motion, solid=True)
    loft_ok = not loft.Shape.isNull() and loft.Shape.isValid()
    ts, tl, tsk = [], [], []
    for r in range(REPEATS):
        sk.setDatum("X0", FreeCAD.Units.Quantity(f"{4.0 + 0.1 * (r % 2 + 1)} mm"))
        tsk.append(timed(sk.recompute))
        ts.append(timed(surf.recompute))
        tl.append(timed(loft.recompute))
        doc.recompute()
    assert surf.Status == "OK" and surf.Shape.isValid() and len(surf.Shape.Solids) == 1
    row = (f"{n} (closed, solid)", statistics.median(tsk), statistics.median(ts),
           statistics.median(tl), len(surf.Shape.Faces),
           len(loft.Shape.Faces) if loft_ok else 0, loft_ok)
    FreeCAD.closeDocument(doc.Name)
    return [row]


def table(rows):
    lines = ["| profile edges | sketch solve [ms] | MotionSurface recompute [ms] "
             f"| Part Loft, {SECTIONS} sections [ms] | loft / surface | faces (surface, loft) |",
             "|---:|---:|---:|---:|---:|---|"]
    for n, tsk, ts, tl, f, lf, ok in rows:
        lines.append(f"| {n} | {tsk * 1e3:.1f} | {ts * 1e3:.1f} | "
                     f"{tl * 1e3:.1f}{'' if ok else ' (invalid)'} | {tl / ts:.1f}x | {f}, {lf} |")
    lines.append("")
    lines.append(f"FreeCAD {'.'.join(FreeCAD.Version()[:3])}, median of {REPEATS} runs after a "
                 "sketch datum change; the MotionSurface is exact (bidegree (2, 1)/(2, 2) per "
                 "edge), the loft interpolates 16 poses.")
    return "\n".join(lines)


if __name__ in ("__main__", "bench_recompute"):    # freecadcmd names it after the file
    text = table(bench() + bench_solid())
    print(text)
    out = os.environ.get("RM_BENCH_OUT")
    if out:
        with open(out, "w") as fh:
            fh.write("# Recompute after a sketch change\n\n" + text + "\n")
