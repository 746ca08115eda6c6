"""Old files keep opening (issue 14): a document saved before the module split.

Run: ``freecadcmd -P tests/freecad -t test_fc_old_files -M .`` (from the repository root).

``tests/data/all_objects_v1.FCStd`` holds every object type (Motions of several families,
MotionSurfaces in faces/shell/solid mode, a Trajectory, Axodes, EquiformMotions, a
PolePlan, a ChainEnvelope, Evolutoids of a chain and of a planar edge), written by the code
of main before issue 14 moved modules (``tests/data/make_all_objects_v1.py``).
``all_objects_v1.json`` records, from that old code, each object's proxy class, status,
order and class, and its shape (measures, NURBS poles/weights/knots or sample points).
Here today's code opens a copy of the file, recomputes every object, and must give the
same shapes, every one valid.
"""
import json
import math
import os
import shutil
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
DATA = os.path.join(ROOT, "tests", "data")
sys.path.insert(0, DATA)

import FreeCAD                                                       # noqa: E402

from shape_record import shape_record                         # noqa: E402

FCSTD = os.path.join(DATA, "all_objects_v1.FCStd")
JSON = os.path.join(DATA, "all_objects_v1.json")
REL = 1e-9            # relative to the size of the shape


def flatten(x):
    if isinstance(x, (list, tuple)):
        for y in x:
            yield from flatten(y)
    else:
        yield x


class OldFilesCase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(JSON) as f:
            cls.saved = json.load(f)["objects"]
        cls.tmp = tempfile.mkdtemp(prefix="rm_old_files_")
        path = os.path.join(cls.tmp, "old.FCStd")
        shutil.copy(FCSTD, path)                     # never write into tests/data
        cls.doc = FreeCAD.openDocument(path)
        cls.stored = {o.Name: shape_record(o.Shape) for o in cls.doc.Objects
                      if hasattr(o, "Shape")}
        cls.stored_shapes = {o.Name: o.Shape.copy() for o in cls.doc.Objects
                             if hasattr(o, "Shape")}
        for obj in cls.doc.Objects:
            obj.touch()
        cls.doc.recompute()

    @classmethod
    def tearDownClass(cls):
        FreeCAD.closeDocument(cls.doc.Name)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def assertSameShape(self, name, got, want, samples=True):
        self.assertEqual(got["null"], want["null"], name)
        if want["null"]:
            return
        size = max(1.0, max(abs(c) for c in want["bbox"]))
        tol = REL * size
        self.assertTrue(got["valid"], f"{name}: the recomputed shape is invalid")
        self.assertEqual(got["counts"], want["counts"], f"{name}: solids/shells/faces/edges/"
                         "vertices")
        for key, scale in (("area", size ** 2), ("volume", size ** 3), ("length", size)):
            self.assertLessEqual(abs(got[key] - want[key]), REL * scale, f"{name}: {key}")
        for a, b in zip(got["bbox"], want["bbox"]):
            self.assertLessEqual(abs(a - b), tol, f"{name}: bounding box")
        for kind in ("faces", "edges"):
            self.assertEqual(len(got[kind]), len(want[kind]), f"{name}: {kind}")
            for i, (g, w) in enumerate(zip(got[kind], want[kind])):
                self.assertEqual(g["type"], w["type"], f"{name}: {kind}[{i}]")
                for key in w:
                    if key == "type" or (key == "points" and not samples):
                        continue
                    gv, wv = list(flatten(g[key])), list(flatten(w[key]))
                    self.assertEqual(len(gv), len(wv), f"{name}: {kind}[{i}].{key}")
                    err = max((abs(a - b) for a, b in zip(gv, wv)), default=0.0)
                    self.assertLessEqual(err, tol, f"{name}: {kind}[{i}].{key} moved by {err}")
        pts = zip(sorted(map(tuple, got["vertexes"])), sorted(map(tuple, want["vertexes"])))
        for p, q in pts:
            self.assertLessEqual(math.dist(p, q), tol, f"{name}: vertices")

    def test_every_object_is_there_with_its_proxy(self):
        names = {o.Name for o in self.doc.Objects}
        self.assertEqual(names, set(self.saved))
        kinds = {e["proxy"].rsplit(".", 1)[1] for e in self.saved.values() if e["proxy"]}
        self.assertEqual(kinds, {"MotionProxy", "MotionSurfaceProxy", "TrajectoryProxy",
                                 "AxodesProxy", "EquiformMotionProxy", "PolePlanProxy",
                                 "ChainEnvelopeProxy", "EvolutoidProxy"})
        for name, entry in self.saved.items():
            obj = self.doc.getObject(name)
            self.assertEqual(obj.TypeId, entry["type_id"], name)
            if entry["proxy"]:
                proxy = getattr(obj, "Proxy", None)
                self.assertIsNotNone(proxy, f"{name}: its proxy class did not load")
                self.assertNotIsInstance(proxy, str, f"{name}: its proxy class did not load")
                self.assertEqual(type(proxy).__name__, entry["proxy"].rsplit(".", 1)[1], name)

    def test_recompute_is_ok_and_valid(self):
        for obj in self.doc.Objects:
            with self.subTest(obj=obj.Name):
                self.assertNotIn("Invalid", obj.State)
                status = str(getattr(obj, "Status", "OK"))
                self.assertTrue(status.startswith("OK"), f"{obj.Name}: {status}")
                if hasattr(obj, "Shape"):
                    self.assertFalse(obj.Shape.isNull(), obj.Name)
                    self.assertTrue(obj.Shape.isValid(), obj.Name)

    def test_order_and_class(self):
        for name, entry in self.saved.items():
            if "order_class" in entry:
                obj = self.doc.getObject(name)
                self.assertEqual([obj.Order, obj.Class], entry["order_class"], name)

    def test_stored_shapes_load(self):
        for name, entry in self.saved.items():
            if "shape" in entry:
                with self.subTest(obj=name):
                    self.assertSameShape(name, self.stored[name], entry["shape"])

    def test_recomputed_shapes_are_the_saved_ones(self):
        """NURBS data must be the same; lines, circles and points (the pole plan) must lie
        on the saved shape, in any parametrization (FreeCAD 1.0 may start a circle
        elsewhere), checked against the shape stored in the file by the old code."""
        for name, entry in self.saved.items():
            if "shape" in entry:
                with self.subTest(obj=name):
                    shape = self.doc.getObject(name).Shape
                    self.assertSameShape(name, shape_record(shape), entry["shape"],
                                         samples=False)
                    self.assertOnEachOther(name, shape, self.stored_shapes[name],
                                           entry["shape"])

    def assertOnEachOther(self, name, a, b, want):
        """Every non-B-spline edge of a lies on b and vice versa (sampled)."""
        import Part
        if want["null"]:
            return
        tol = REL * max(1.0, max(abs(c) for c in want["bbox"]))
        for x, y in ((a, b), (b, a)):
            if x.Faces:                  # faces: their NURBS data are compared exactly
                continue
            for e in x.Edges:
                if e.Curve.TypeId == "Part::GeomBSplineCurve":
                    continue
                p0, p1 = e.ParameterRange
                for u in [p0 + (p1 - p0) * i / 8 for i in range(9)]:
                    d = y.distToShape(Part.Vertex(e.valueAt(u)))[0]
                    self.assertLessEqual(d, tol, f"{name}: an edge left the saved shape")


if __name__ == "__main__":
    unittest.main()
