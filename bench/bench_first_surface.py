"""The first Bewegfläche in a fresh FreeCAD process, against Part.makeLoft (issue 11).

    freecadcmd bench/bench_first_surface.py       (a fresh process each run)

Darboux motion x circle sketch, t in [-1, 2].  Printed, in one process:
- ``import RationalMotion`` + ``RationalMotion.app`` (numpy was imported before, as
  FreeCAD's own modules do);
- the first ``make_motion`` + ``make_sweep`` + recompute (the user's first surface);
- ``Part.makeLoft`` through 16 copies of the same sketch wire placed by the same motion
  (pose(t_i)), in the same process;
- whether sympy is in ``sys.modules`` afterwards;
- the warm rebuild after a sketch change: MotionSurface recompute vs the 16-section loft
  rebuilt from the changed sketch (median of 7).
"""
import math
import os
import statistics
import sys
import time

import numpy  # noqa: F401  (FreeCAD's Part workbench and many addons load it first)
import FreeCAD
import Part
import Sketcher

HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else \
    os.path.join(os.getcwd(), "bench")
ROOT = os.path.dirname(HERE)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

V = FreeCAD.Vector
SECTIONS = 16
T_RANGE = (-1.0, 2.0)


def circle_sketch(doc):
    sk = doc.addObject("Sketcher::SketchObject", "Circle")
    sk.Placement = FreeCAD.Placement(V(0, 0, 0), FreeCAD.Rotation(V(1, 0, 0), 90))  # xz-plane
    sk.addGeometry(Part.Circle(V(2, 0, 0), V(0, 0, 1), 1.0))
    c = sk.addConstraint(Sketcher.Constraint("Radius", 0, 1.0))
    sk.renameConstraint(c, "R")
    doc.recompute()
    return sk


def loft16(sketch, motion_obj):
    """``Part.makeLoft`` through 16 copies of the sketch's wire placed by the motion."""
    wires = []
    for i in range(SECTIONS):
        t = T_RANGE[0] + (T_RANGE[1] - T_RANGE[0]) * i / (SECTIONS - 1)
        pose = motion_obj.Proxy.pose(motion_obj, t).toMatrix()
        # transformGeometry: the moved circles as new curves (a located copy of the
        # sketch's periodic edge makes BRepFill report "profiles are inconsistent")
        wires.append(Part.Wire(sketch.Shape.copy().transformGeometry(pose).Edges))
    return Part.makeLoft(wires, False, False)


def main():
    had_sympy = "sympy" in sys.modules
    doc = FreeCAD.newDocument("BenchFirstSurface")
    sk = circle_sketch(doc)
    t0 = time.perf_counter()
    import RationalMotion as rm
    from RationalMotion import app
    t_import = time.perf_counter() - t0
    t0 = time.perf_counter()
    motion = app.make_motion(doc, rm.motions.darboux())
    surf = app.make_sweep(doc, motion, sk, t_range=T_RANGE)
    doc.recompute()
    t_first = time.perf_counter() - t0
    assert surf.Status == "OK", surf.Status
    assert surf.Shape.isValid()
    t0 = time.perf_counter()
    loft = loft16(sk, motion)
    t_loft = time.perf_counter() - t0
    assert loft.isValid()
    sympy_after = "sympy" in sys.modules
    warm_s, warm_l = [], []
    for r in range(7):
        sk.setDatum("R", FreeCAD.Units.Quantity(f"{1.0 + 0.1 * (r % 2 + 1)} mm"))
        sk.recompute()
        t0 = time.perf_counter()
        surf.recompute()
        warm_s.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        loft = loft16(sk, motion)
        warm_l.append(time.perf_counter() - t0)
        doc.recompute()
    assert surf.Status == "OK"
    ws, wl = statistics.median(warm_s), statistics.median(warm_l)
    FreeCAD.closeDocument(doc.Name)
    print("| measure | RationalMotion | Part Loft, 16 sections | ratio |")
    print("|---|---:|---:|---:|")
    print(f"| import RationalMotion + app | {t_import * 1e3:.1f} ms | | |")
    print(f"| first make_motion + make_sweep + recompute | {t_first * 1e3:.1f} ms | "
          f"{t_loft * 1e3:.1f} ms | {t_first / t_loft:.1f}x |")
    print(f"| import + first surface | {(t_import + t_first) * 1e3:.1f} ms | "
          f"{t_loft * 1e3:.1f} ms | {(t_import + t_first) / t_loft:.1f}x |")
    print(f"| warm rebuild after a sketch change (median of 7) | {ws * 1e3:.2f} ms | "
          f"{wl * 1e3:.2f} ms | {ws / wl:.2f}x |")
    print(f"| sympy in sys.modules before / after | {had_sympy} / {sympy_after} | | |")
    print(f"FreeCAD {'.'.join(FreeCAD.Version()[:3])}, Python {sys.version.split()[0]}, "
          f"numpy {numpy.__version__}")


if __name__ in ("__main__", "bench_first_surface"):
    main()
