# Helical parts: an ISO metric thread M10 x 1.5 cut into a bolt, and a compression spring.
#
#   freecadcmd resources/examples/helical_parts.py          -> resources/examples/helical_parts.FCStd
#   xvfb-run freecad resources/examples/helical_parts.py    -> out/thread.png
#                                                             (docs/img/thread.png with RM_UPDATE_DOCS=1)
#
# Both are HelicalSweep objects (issue 10): the Bewegfläche of a profile sketch under the
# screw motion rm.motions.screw, whose rotation is exact (t = tan(theta/2)) and whose axial
# error is certified below the Tolerance (MATH.md §7).  The thread's groove is the ISO 68-1
# basic profile (flanks at 60 degrees, root flat P/4 at d1 = d - 1.0825 P), reaching out to
# r = 5.1 so that no face of the cut is tangent to the bolt; 8 turns (12 mm) are cut by a
# Part Cut.  The spring is a circle of r = 0.8 at R = 6, pitch 4, 6 turns, as a solid.
#
# FreeCAD imports this file as a module (no `if __name__ == "__main__"`), and freecadcmd
# swallows exceptions and exit codes: check that the file was written.
import math
import os
import sys

import FreeCAD
import Part

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from RationalMotion import app                                   # noqa: E402

V = FreeCAD.Vector
FCSTD = os.path.join(HERE, "helical_parts.FCStd")


def sketch_xz(doc, name, edges):
    """A sketch standing in the xz-plane (sketch x = world x, sketch y = world z)."""
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.Placement = FreeCAD.Placement(V(0, 0, 0), FreeCAD.Rotation(V(1, 0, 0), 90))
    for e in edges:
        sk.addGeometry(e)
    return sk


def polygon(points):
    pts = [V(x, z, 0) for x, z in points]
    return [Part.LineSegment(a, b) for a, b in zip(pts, pts[1:] + pts[:1])]


def build():
    doc = FreeCAD.newDocument("HelicalParts")
    # -- M10 x 1.5 bolt --------------------------------------------------------------
    P, d = 1.5, 10.0
    r1, ro = (d - 1.082532 * P) / 2, 5.1
    half_out = P / 8 + (ro - r1) * math.tan(math.radians(30))
    groove = sketch_xz(doc, "ThreadGroove", polygon([(r1, -P / 8), (ro, -half_out),
                                                     (ro, half_out), (r1, P / 8)]))
    doc.recompute()
    thread = app.make_helical_sweep(doc, groove, pitch=P, turns=8,
                                    axis="sketch vertical axis", tolerance=1e-7,
                                    mode="solid", name="M10Thread")
    shank = doc.addObject("Part::Cylinder", "Shank")
    shank.Radius, shank.Height = d / 2, 16
    shank.Placement.Base = V(0, 0, -2)
    head = doc.addObject("Part::Prism", "Head")
    head.Polygon, head.Circumradius, head.Height = 6, 9.24, 6.4     # M10: s = 16 across flats
    head.Placement.Base = V(0, 0, 14)
    bolt = doc.addObject("Part::MultiFuse", "BoltBlank")
    bolt.Shapes = [shank, head]
    doc.recompute()
    cut = doc.addObject("Part::Cut", "BoltM10")
    cut.Base, cut.Tool = bolt, thread
    for o in (groove, thread, shank, head, bolt):
        if o.ViewObject is not None:
            o.ViewObject.Visibility = False
    # -- compression spring, beside the bolt --------------------------------------------
    wire = sketch_xz(doc, "SpringWire", [Part.Circle(V(26, 0, 0), V(0, 0, 1), 0.8)])
    doc.recompute()
    spring = app.make_helical_sweep(doc, wire, pitch=4, turns=6, tolerance=1e-7,
                                    axis=((20, 0, 0), (0, 0, 1)), mode="solid",
                                    name="Spring")
    doc.recompute()
    print(f"thread: {thread.Status}; {thread.Info}")
    print(f"bolt: valid {cut.Shape.isValid()}, {len(cut.Shape.Solids)} solid(s)")
    print(f"spring: {spring.Status}; {spring.Info}")
    doc.saveAs(FCSTD)
    return doc


def render():
    import FreeCADGui
    from PySide import QtGui
    doc = FreeCAD.openDocument(FCSTD)
    doc.recompute()
    FreeCADGui.activateWorkbench("RationalMotionWorkbench")
    for _ in range(20):
        QtGui.QApplication.processEvents()
    gdoc = FreeCADGui.getDocument(doc.Name)
    for o in doc.Objects:               # the bolt and the spring; their inputs hidden
        gdoc.getObject(o.Name).Visibility = o.Name in ("BoltM10", "Spring")
    gdoc.getObject("BoltM10").ShapeColor = (0.72, 0.74, 0.78)
    gdoc.getObject("Spring").ShapeColor = (0.75, 0.62, 0.35)
    print(f"bolt: valid {doc.getObject('BoltM10').Shape.isValid()}")
    view = gdoc.ActiveView
    view.viewIsometric()
    view.fitAll()
    for _ in range(20):
        QtGui.QApplication.processEvents()
    paths = [os.path.join(ROOT, "out", "thread.png")]
    if os.environ.get("RM_UPDATE_DOCS") == "1":
        paths.append(os.path.join(ROOT, "docs", "img", "thread.png"))
    for path in paths:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        view.saveImage(path, 1200, 900, "White")
        print(f"wrote {path}")
    FreeCADGui.getMainWindow().close()


if FreeCAD.GuiUp:
    if not os.path.exists(FCSTD):
        build()
    render()
else:
    build()
