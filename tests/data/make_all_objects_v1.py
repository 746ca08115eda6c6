# Build tests/data/all_objects_v1.FCStd: one document holding every RationalMotion object
# type, saved by the code of main before issue 14 moved modules (the "v1" layout), and
# tests/data/all_objects_v1.json: what each object's shape was when it was saved.
#
#   cd /work/main && freecadcmd tests/data/make_all_objects_v1.py
#
# tests/freecad/test_fc_old_files.py opens the saved file with today's code, recomputes it
# and compares every shape with the JSON (old files must keep opening after a split).
# Regenerate only deliberately: the point of the file is that it was written by old code.
#
# FreeCAD imports this file as a module (no `if __name__ == "__main__"`), and freecadcmd
# swallows exit codes: check that both files were written.
import json
import math
import os
import sys
import traceback

import FreeCAD

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

OUT = os.environ.get("RM_OLD_FILES_OUT", HERE)
FCSTD = os.path.join(OUT, "all_objects_v1.FCStd")
JSON = os.path.join(OUT, "all_objects_v1.json")
V = FreeCAD.Vector

sys.path.insert(0, HERE)
from shape_record import shape_record  # noqa: E402


def profile_sketch(doc, name="Profile"):
    """An open profile: a line (2,0)-(4,0) and a half circle of radius 1."""
    import Part
    import Sketcher
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.addGeometry(Part.LineSegment(V(2, 0, 0), V(4, 0, 0)))
    sk.addGeometry(Part.ArcOfCircle(Part.Circle(V(5, 0, 0), V(0, 0, 1), 1), 0, math.pi))
    sk.addConstraint(Sketcher.Constraint("Coincident", 0, 2, 1, 2))
    sk.Placement = FreeCAD.Placement(V(0, 0, 0.5), FreeCAD.Rotation(V(1, 0, 0), 90))
    return sk


def build():
    import Part  # noqa: F401
    import RationalMotion as rm
    from RationalMotion import app
    from RationalMotion.app import chain_objects as co
    from RationalMotion.app import equiform_objects as eo

    doc = FreeCAD.newDocument("AllObjectsV1")
    # Motions: named families, a generic motion by order/class, a custom rm.Motion
    darboux = app.make_motion(doc, "darboux", name="Darboux", t_range=(-1, 2))
    app.make_motion(doc, "twin_crank", name="TwinCrank", t_range=(-1, 1))
    sph = app.make_motion(doc, "spherical", name="Spherical", t_range=(-1, 1))
    app.make_motion(doc, "roeschel_quartic", name="Roeschel")
    app.make_motion(doc, "cubic_translation", name="CubicTranslation")
    app.make_motion(doc, "generic", order=4, klass=1, name="Generic41")
    custom = app.make_motion(doc, rm.motions.cubic_darboux(), name="Custom")
    custom.Time = 0.25

    # MotionSurfaces on a sketch: faces, shell; a closed circle over the whole motion: solid
    import Part
    sk = profile_sketch(doc)
    circ = doc.addObject("Sketcher::SketchObject", "Circle")
    circ.addGeometry(Part.Circle(V(3, 0, 0), V(0, 0, 1), 1))
    doc.recompute()
    app.make_sweep(doc, darboux, sk, t_range=(-1, 2), mode="faces", name="SurfaceFaces")
    app.make_sweep(doc, custom, sk, t_range=(0, 1), mode="shell", name="SurfaceShell")
    app.make_sweep(doc, darboux, circ, whole=True, mode="solid", name="SurfaceSolid")

    app.make_trajectory(doc, darboux, (1, 2, 3), t_range=(-1, 2), name="Trajectory")
    app.make_axodes(doc, sph, t_range=(-1, 1), name="Axodes")

    # equiform kinematics: three EquiformMotions and their pole plan (seed 002)
    m1 = eo.make_equiform_motion(doc, [1, 1j], [0, 1], name="Equiform1")
    m2 = eo.make_equiform_motion(doc, [1, 0.5 + 1j], "1j, 2", name="Equiform2")
    m3 = eo.make_equiform_motion(doc, [2, -1 + 0.5j], [1, 0, 1j], name="Equiform3")
    eo.make_pole_plan(doc, [m1, m2, m3], t=0.2, name="PolePlan")

    # chains (seed 001): the astroid, its evolute; the evolute of a planar edge
    env = co.make_chain_envelope(doc, [(1, -1, 0)], name="ChainEnvelope")
    co.make_evolutoid(doc, env, math.pi / 2, name="EvolutoidOfChain")
    el = doc.addObject("Part::Ellipse", "Ellipse")
    el.MajorRadius, el.MinorRadius = 3, 2
    doc.recompute()
    co.make_evolutoid(doc, el, math.pi / 2, name="EvolutoidOfEdge")
    doc.recompute()

    record = {"freecad": ".".join(FreeCAD.Version()[:3]), "objects": {}}
    for obj in doc.Objects:
        proxy = getattr(obj, "Proxy", None)
        entry = {"type_id": obj.TypeId,
                 "proxy": None if proxy is None else
                 f"{type(proxy).__module__}.{type(proxy).__name__}",
                 "status": str(getattr(obj, "Status", ""))}
        if hasattr(obj, "Order") and hasattr(obj, "Class"):
            entry["order_class"] = [int(obj.Order), int(obj.Class)]
        if hasattr(obj, "Shape"):
            entry["shape"] = shape_record(obj.Shape)
        record["objects"][obj.Name] = entry
        bad = entry["status"] and not entry["status"].startswith("OK")
        if bad or ("shape" in entry and not entry["shape"].get("valid", True)):
            raise RuntimeError(f"{obj.Name} was not built: {entry['status']}")
    doc.saveAs(FCSTD)
    with open(JSON, "w") as f:
        json.dump(record, f, indent=1)
    print(f"wrote {FCSTD} and {JSON} ({len(record['objects'])} objects)", flush=True)
    FreeCAD.closeDocument(doc.Name)


try:
    build()
except Exception:
    FreeCAD.Console.PrintError(traceback.format_exc())
    print(traceback.format_exc(), file=sys.stderr, flush=True)
