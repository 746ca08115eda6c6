# RationalMotion demo: a profile sketch, a rational motion and its exact Bewegfläche.
#
#   make demo
#
# runs this file twice:
#   RM_DEMO_STAGE=build  freecadcmd resources/examples/demo.py -M .   -> out/demo.FCStd, out/demo.step
#   RM_DEMO_STAGE=render xvfb-run freecad resources/examples/demo.py -M . -> out/demo.png
#
# The profile (a circle and a line in a sketch standing in the xz-plane) is swept by the
# Darboux motion (order m = 2, class k = 1, seed 000 §4) over t in [-1, 2].  The surfaces are
# the exact tensor-product NURBS x(t, v) = B(t) . p(v) of Folgerung 8 (MATH.md §2): bidegree
# (2, 2) for the circle, (2, 1) for the line, nothing approximated.
#
# FreeCAD imports this file as a module (so no `if __name__ == "__main__"`), and freecadcmd
# swallows exceptions and exit codes: the Makefile checks that the files were written.
import os
import sys
import time
import traceback

import FreeCAD

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

OUT = os.environ.get("RM_DEMO_OUT", os.path.join(ROOT, "out"))
STAGE = os.environ.get("RM_DEMO_STAGE", "render" if FreeCAD.GuiUp else "build")
FCSTD = os.path.join(OUT, "demo.FCStd")
STEP = os.path.join(OUT, "demo.step")
PNG = os.path.join(OUT, "demo.png")
T_RANGE = (-1, 2)


def say(msg):
    print(msg, flush=True)


def make_profile(doc):
    import Part
    import Sketcher  # noqa: F401
    V = FreeCAD.Vector
    sk = doc.addObject("Sketcher::SketchObject", "Profile")
    # the sketch plane is the world xz-plane, moved 3 units along x
    sk.Placement = FreeCAD.Placement(V(3, 0, 0), FreeCAD.Rotation(V(1, 0, 0), 90))
    sk.addGeometry(Part.Circle(V(0, 0, 0), V(0, 0, 1), 1.0))
    sk.addGeometry(Part.LineSegment(V(1.5, -1, 0), V(2.5, 1, 0)))
    sk.addConstraint(Sketcher.Constraint("Radius", 0, 1.0))
    doc.recompute()
    return sk


def build():
    import numpy as np
    import RationalMotion as rm
    from RationalMotion.app import part

    os.makedirs(OUT, exist_ok=True)
    doc = FreeCAD.newDocument("RationalMotionDemo")
    sk = make_profile(doc)
    M = rm.motions.darboux()
    say(f"motion: Darboux, order m={M.order}, class k={M.klass}, t in {list(T_RANGE)}")
    t0 = time.perf_counter()
    try:
        from RationalMotion.app import make_motion, make_sweep
    except ImportError:                       # workbench objects not available: plain Part
        make_motion = make_sweep = None
    if make_sweep is not None:
        mobj = make_motion(doc, M, name="DarbouxMotion", t_range=T_RANGE)
        surf = make_sweep(doc, mobj, sk, t_range=T_RANGE, mode="faces", name="Bewegflaeche")
        status = str(getattr(surf, "Status", "OK"))
        if surf.Shape.isNull() or not status.startswith("OK"):
            raise RuntimeError(f"the Bewegfläche was not built: {status}")
        shape = surf.Shape
    else:
        shape = part.sweep_shape(M, sk, t_range=T_RANGE, mode="faces")
        surf = doc.addObject("Part::Feature", "Bewegflaeche")
        surf.Shape = shape
    doc.recompute()
    build_time = time.perf_counter() - t0

    # the kinematic net: congruent copies of the profile, the exact iso-curves t = const of
    # the faces (Folgerung 8: the t-lines are the moved profile B(t) . p(v))
    import Part
    ts = np.linspace(T_RANGE[0], T_RANGE[1], 7)
    copies = doc.addObject("Part::Feature", "ProfilePositions")
    copies.Shape = Part.Compound([Part.Edge(f.Surface.uIso(float(t)))
                                  for f in shape.Faces for t in ts])
    doc.recompute()

    # an independent check of what was built: B(t) . p(v) at sample points vs the faces
    prof = part.profile_from_shape(sk)
    worst = 0.0
    for curve in prof:
        v = np.linspace(*curve.domain, 9)
        for t in np.linspace(T_RANGE[0], T_RANGE[1], 9):
            pts = M.apply(curve.evaluate(v), t)
            for p in pts:
                worst = max(worst, shape.distToShape(
                    __import__("Part").Vertex(FreeCAD.Vector(*p)))[0])
    faces = shape.Faces
    say(f"Bewegfläche: {len(faces)} exact B-spline face(s), "
        + ", ".join(f"degree ({f.Surface.UDegree}, {f.Surface.VDegree}) with "
                    f"{f.Surface.NbUPoles} x {f.Surface.NbVPoles} poles" for f in faces)
        + f"; valid: {shape.isValid()}; built in {build_time:.3f} s")
    say(f"largest distance of B(t) . p(v) samples from the faces: {worst:.2e}")

    doc.saveAs(FCSTD)
    part.write_step([shape], STEP)
    say(f"wrote {FCSTD}")
    say(f"wrote {STEP}")
    FreeCAD.closeDocument(doc.Name)


def render():
    import FreeCADGui
    doc = FreeCAD.openDocument(FCSTD)
    gdoc = FreeCADGui.getDocument(doc.Name)
    for obj in doc.Objects:
        vo = getattr(obj, "ViewObject", None)
        if vo is None:
            continue
        if obj.Name.startswith("Bewegflaeche"):
            for prop, value in (("ShapeColor", (0.30, 0.55, 0.85)), ("Transparency", 0),
                                ("LineColor", (0.1, 0.1, 0.2))):
                if hasattr(vo, prop):
                    setattr(vo, prop, value)
            vo.Visibility = True
        elif obj.Name.startswith("ProfilePositions"):
            vo.Visibility = True
            vo.LineColor = (0.85, 0.15, 0.1)
            vo.LineWidth = 3
        elif obj.TypeId.startswith("Sketcher"):
            vo.Visibility = False           # the profile in the world frame: see README
    FreeCADGui.updateGui()
    view = gdoc.ActiveView
    view.viewIsometric()
    view.fitAll()
    FreeCADGui.updateGui()
    view.saveImage(PNG, 1280, 960, "White")
    say(f"wrote {PNG}")


def main():
    if STAGE == "build":
        build()
    elif STAGE == "render":
        if not FreeCAD.GuiUp:
            raise RuntimeError("the render stage needs the FreeCAD GUI (xvfb-run freecad ...)")
        render()
    else:
        raise ValueError(f"RM_DEMO_STAGE={STAGE!r}; use 'build' or 'render'")


_ok = False
try:
    main()
    _ok = True
except Exception:
    FreeCAD.Console.PrintError(traceback.format_exc())
    print(traceback.format_exc(), file=sys.stderr, flush=True)
finally:
    if FreeCAD.GuiUp:
        # leave the GUI at once (nothing to save); the Makefile checks the PNG
        sys.stdout.flush()
        os._exit(0 if _ok else 1)
