"""Files that outlive the workbench (issue 13): shapes survive a FreeCAD without it.

    freecadcmd -P tests/freecad -t test_fc_no_workbench -M .

A document with every RationalMotion object type (Motion, MotionSurface in faces, shell
and solid mode, Trajectory, Axodes, EquiformMotion, PolePlan, ChainEnvelope, Evolutoid,
KeyframeMotion with a MotionSurface on it, HelicalSweep)
is built and saved here, with the workbench.  A second ``freecadcmd`` (a subprocess) then
opens it where RationalMotion cannot be imported: no ``-M``, a clean HOME (so an empty
user Mod folder: ~/.FreeCAD on 0.20, ~/.local/share/FreeCAD on 1.0, XDG_* unset), no
PYTHONPATH, and the script outside the repository.  It proves ``import RationalMotion``
fails there, dumps every shape (B-spline poles, weights and knots of every face and edge,
and points on them) to JSON, recomputes (nothing may be lost) and saves a copy.  The
dumps must equal the originals: the loss is only the parametric behaviour.  Back here
both files (the original and the copy saved without the workbench) are reopened: every
proxy is back, and a forced recompute gives the same shapes again.

Written for FreeCAD 0.20 and 1.x (the user folders of both are under the clean HOME).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import FreeCAD
import Part

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

import RationalMotion as rm          # noqa: E402,F401
from RationalMotion import app       # noqa: E402

V = FreeCAD.Vector

# The dump is self-contained source: it runs here and in the workbench-less subprocess,
# where nothing of the repository may be imported.
DUMP_SRC = r'''
def _num(x):
    return [float(x.x), float(x.y), float(x.z)] if hasattr(x, "x") else float(x)

def _geometry(g):
    out = {"type": type(g).__name__}
    if hasattr(g, "getPoles") and hasattr(g, "getWeights"):
        poles = g.getPoles()
        if poles and isinstance(poles[0], (list, tuple)):
            out["poles"] = [[_num(p) for p in row] for row in poles]
            out["weights"] = [[float(w) for w in row] for row in g.getWeights()]
            out["knots"] = [list(map(float, g.getUKnots())), list(map(float, g.getVKnots()))]
            out["degree"] = [g.UDegree, g.VDegree]
        else:
            out["poles"] = [_num(p) for p in poles]
            out["weights"] = [float(w) for w in g.getWeights()]
            out["knots"] = list(map(float, g.getKnots()))
            out["degree"] = g.Degree
    return out

def dump_shape(shape):
    if shape.isNull():
        return {"null": True}
    out = {"null": False, "type": shape.ShapeType,
           "counts": [len(shape.Solids), len(shape.Shells), len(shape.Faces),
                      len(shape.Edges), len(shape.Vertexes)],
           "faces": [], "edges": [],
           "vertexes": [_num(v.Point) for v in shape.Vertexes]}
    for f in shape.Faces:
        u0, u1, v0, v1 = f.ParameterRange
        d = _geometry(f.Surface)
        d["points"] = [_num(f.valueAt(u0 + (u1 - u0) * a, v0 + (v1 - v0) * b))
                       for a in (0.0, 0.3, 1.0) for b in (0.0, 0.6, 1.0)]
        out["faces"].append(d)
    for e in shape.Edges:
        if getattr(e, "Degenerated", False):
            out["edges"].append({"degenerated": True})
            continue
        a, b = e.ParameterRange
        d = _geometry(e.Curve)
        d["points"] = [_num(e.valueAt(a + (b - a) * s)) for s in (0.0, 0.25, 0.7, 1.0)]
        out["edges"].append(d)
    return out

def _value(v):
    if hasattr(v, "TypeId") and hasattr(v, "Name"):          # a linked object
        return "<" + v.Name + ">"
    if hasattr(v, "ShapeType") and hasattr(v, "isNull"):      # e.g. a sketch's InternalShape
        return "<shape>" if v.isNull() else f"<{v.ShapeType}: {len(v.Edges)} edges>"
    if isinstance(v, (list, tuple)):
        return [_value(x) for x in v]
    if isinstance(v, (bool, int, str)) or v is None:
        return v
    if isinstance(v, float):
        return v
    return str(v)

# FreeCAD's own bookkeeping, not the document's data: FreeCAD 1.0 also re-derives a
# sketch's AttacherEngine ("Engine 3D" -> "Engine Plane") when it opens the file
SKIP = {"Proxy", "Shape", "ExpressionEngine", "Visibility", "Label2", "_ElementMapVersion",
        "AttacherEngine"}

def dump_properties(o):
    out = {}
    for p in o.PropertiesList:
        if p not in SKIP:
            try:
                out[p] = _value(getattr(o, p))
            except Exception as e:
                out[p] = "unreadable: " + type(e).__name__
    return out

def dump_document(doc):
    out = {}
    for o in doc.Objects:
        d = {"type": o.TypeId, "properties": dump_properties(o)}
        if "Shape" in o.PropertiesList:
            d["shape"] = dump_shape(o.Shape)
        out[o.Name] = d
    return out
'''
exec(DUMP_SRC)      # dump_shape, dump_document   # noqa: S102

# The subprocess: open without the workbench, dump, recompute, dump again, save a copy.
CHILD_SRC = DUMP_SRC + r'''
import json, os, sys, importlib.util, traceback
import FreeCAD
res = {"errors": []}
try:
    res["sys_path"] = list(sys.path)
    res["importable"] = importlib.util.find_spec("RationalMotion") is not None
    res["user_dir"] = FreeCAD.getUserAppDataDir()
    res["version"] = FreeCAD.Version()[:3]
    doc = FreeCAD.openDocument(os.environ["RM_NWB_IN"])
    res["types"] = {o.Name: o.TypeId for o in doc.Objects}
    res["proxies"] = {o.Name: type(getattr(o, "Proxy", None)).__name__ for o in doc.Objects}
    res["opened"] = dump_document(doc)
    doc.recompute()
    res["recomputed"] = dump_document(doc)
    doc.saveAs(os.environ["RM_NWB_COPY"])
    FreeCAD.closeDocument(doc.Name)
except Exception:
    res["errors"].append(traceback.format_exc())
with open(os.environ["RM_NWB_OUT"], "w") as f:
    json.dump(res, f)
'''


def build_document(path):
    """Every RationalMotion object type, saved to ``path``; returns (names, dump)."""
    doc = FreeCAD.newDocument("NoWorkbench")
    sk = doc.addObject("Sketcher::SketchObject", "Profile")
    sk.addGeometry(Part.Circle(V(0, 0, 1.2), V(0, 0, 1), 0.35))
    sk.addGeometry(Part.LineSegment(V(0.8, 0, 0), V(1.4, 0.3, 0.2)))
    closed = doc.addObject("Sketcher::SketchObject", "Closed")
    closed.addGeometry(Part.Circle(V(1, 0, 0), V(0, 0, 1), 0.3))
    doc.recompute()
    motion = app.make_motion(doc, rm.motions.twin_crank(), name="Motion")
    faces = app.make_sweep(doc, motion, sk, t_range=(-1, 1), mode="faces", name="Faces")
    shell = app.make_sweep(doc, motion, (sk, "Edge1"), t_range=(-1, 1), mode="shell",
                           name="Shell")
    solid = app.make_sweep(doc, motion, closed, whole=True, mode="solid", name="Solid")
    traj = app.make_trajectory(doc, motion, (sk, "Vertex1"), name="Trajectory")
    sph = app.make_motion(doc, "spherical", name="Spherical")
    axodes = app.make_axodes(doc, sph, name="Axodes")
    m1 = app.make_equiform_motion(doc, a=[1, -1.5 - 1j], b=[-0.5 + 2j, 1 + 2j], name="M1")
    m2 = app.make_equiform_motion(doc, a="1, 0.5j", b="-0.5j, 2+2j", name="M2")
    plan = app.make_pole_plan(doc, [m1, m2], t=0.25, name="PolePlan")
    env = app.make_chain_envelope(doc, [(1, -1, 0)], name="ChainEnvelope")
    evo = app.make_evolutoid(doc, env, 1.2, name="Evolutoid")
    poses = [FreeCAD.Placement(V(0, 0, 0), FreeCAD.Rotation()),
             FreeCAD.Placement(V(3, 0, 1), FreeCAD.Rotation(V(0, 0, 1), 60)),
             FreeCAD.Placement(V(4, 3, 2), FreeCAD.Rotation(V(1, 0, 0), 40))]
    keys = app.make_keyframe_motion(doc, poses, kind="spline", continuity=2,
                                    name="Keyframes")
    keyed = app.make_sweep(doc, keys, closed, mode="faces", name="KeyedSurface")
    helix = app.make_helical_sweep(doc, closed, pitch=1.0, turns=1, tolerance=1e-6,
                                   mode="faces", name="Helical")
    doc.recompute()
    objs = [motion, faces, shell, solid, traj, sph, axodes, m1, m2, plan, env, evo,
            keys, keyed, helix]
    for o in objs:
        status = getattr(o, "Status", "OK")
        assert status.startswith("OK"), f"{o.Name}: {status}"
    names = [o.Name for o in objs]
    dump = dump_document(doc)
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    return names, dump


def clean_env(home):
    env = {k: v for k, v in os.environ.items()
           if not (k.startswith("XDG_") or k.startswith("FREECAD") or k.startswith("PYTHON")
                   or k.startswith("RM_"))}
    env.update(HOME=home, PYTHONNOUSERSITE="1", PYTHONDONTWRITEBYTECODE="1")
    return env


class FilesOutliveTheWorkbench(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="rm_nowb_")
        cls.path = os.path.join(cls.tmp, "with_workbench.FCStd")
        cls.copy = os.path.join(cls.tmp, "saved_without.FCStd")
        cls.names, cls.dump = build_document(cls.path)
        home = os.path.join(cls.tmp, "home")
        work = os.path.join(cls.tmp, "work")
        os.makedirs(home)
        os.makedirs(work)
        script = os.path.join(work, "open_without_workbench.py")
        out = os.path.join(work, "dump.json")
        with open(script, "w") as f:
            f.write(CHILD_SRC)
        env = clean_env(home)
        env.update(RM_NWB_IN=cls.path, RM_NWB_OUT=out, RM_NWB_COPY=cls.copy)
        freecadcmd = shutil.which("freecadcmd") or shutil.which("FreeCADCmd")
        try:
            r = subprocess.run([freecadcmd, script], cwd=work, env=env, capture_output=True,
                               text=True, timeout=300)
            cls.log = r.stdout + r.stderr
        except subprocess.TimeoutExpired as e:
            cls.log = f"freecadcmd without the workbench timed out: {e}"
        cls.child = None
        if os.path.exists(out):
            with open(out) as f:
                cls.child = json.load(f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def child_result(self):
        self.assertIsNotNone(self.child, "the workbench-less freecadcmd wrote no result:\n"
                             + self.log[-3000:])
        self.assertEqual(self.child["errors"], [], self.log[-3000:])
        return self.child

    def test_the_subprocess_has_no_workbench(self):
        c = self.child_result()
        self.assertFalse(c["importable"], f"RationalMotion importable: {c['sys_path']}")
        self.assertFalse(any(p and os.path.realpath(p).startswith(os.path.realpath(ROOT))
                             for p in c["sys_path"]), c["sys_path"])
        self.assertTrue(os.path.realpath(c["user_dir"]).startswith(
            os.path.realpath(os.path.join(self.tmp, "home"))), c["user_dir"])
        for name in self.names:          # the proxies really are missing there
            self.assertNotIn(c["proxies"][name], ("MotionProxy", "MotionSurfaceProxy"), name)

    def assertSameDump(self, got, want, label):
        self.assertEqual(sorted(got), sorted(want), label)
        for name in want:
            self.assertSameShape(got[name], want[name], f"{label}: {name}")

    def assertSameShape(self, got, want, label, tol=1e-12):
        def walk(a, b, where):
            if isinstance(b, dict):
                self.assertIsInstance(a, dict, where)
                self.assertEqual(sorted(a), sorted(b), where)
                for k in b:
                    walk(a[k], b[k], f"{where}.{k}")
            elif isinstance(b, list):
                self.assertIsInstance(a, list, where)
                self.assertEqual(len(a), len(b), where)
                for i, (x, y) in enumerate(zip(a, b)):
                    walk(x, y, f"{where}[{i}]")
            elif isinstance(b, float):
                self.assertLessEqual(abs(a - b), tol * max(1.0, abs(b)), where)
            else:
                self.assertEqual(a, b, where)
        walk(got, want, label)

    def test_every_object_type_has_a_shape(self):
        for name in self.names:
            if self.dump[name]["type"] == "App::FeaturePython":    # data only, no shape
                self.assertIn("Status", self.dump[name]["properties"], name)
                continue
            self.assertFalse(self.dump[name]["shape"]["null"], name)
        self.assertEqual(self.dump["Solid"]["shape"]["counts"][0], 1)      # a solid
        self.assertGreaterEqual(self.dump["Shell"]["shape"]["counts"][1], 1)

    def test_shapes_survive_without_the_workbench(self):
        c = self.child_result()
        for name in self.names:
            self.assertIn(name, c["types"], name)
        self.assertSameDump(c["opened"], self.dump, "opened without the workbench")
        self.assertSameDump(c["recomputed"], self.dump, "recomputed without the workbench")

    def test_the_copy_lost_its_proxies(self):
        """FreeCAD without the workbench writes the proxies as null (no module, no
        class): the reopen below really exercises RationalMotion/app/restore.py."""
        import zipfile
        self.child_result()
        with zipfile.ZipFile(self.copy) as z:
            xml = z.read("Document.xml").decode("utf-8", "replace")
        with zipfile.ZipFile(self.path) as z:
            original = z.read("Document.xml").decode("utf-8", "replace")
        self.assertIn('module="RationalMotion.app.', original)
        self.assertNotIn('module="RationalMotion.app.', xml)

    def test_reopen_with_the_workbench_restores_everything(self):
        self.child_result()
        for path in (self.path, self.copy):
            doc = FreeCAD.openDocument(path)
            try:
                label = os.path.basename(path)
                for name in self.names:
                    o = doc.getObject(name)
                    self.assertIsNotNone(o, f"{label}: {name}")
                    self.assertIsNotNone(getattr(o, "Proxy", None), f"{label}: {name} proxy")
                    self.assertTrue(type(o.Proxy).__module__.startswith("RationalMotion"),
                                    f"{label}: {name}: {type(o.Proxy)}")
                self.assertSameDump(dump_document(doc), self.dump, f"{label} reopened")
                for name in self.names:
                    doc.getObject(name).touch()
                doc.recompute()
                for name in self.names:
                    o = doc.getObject(name)
                    status = getattr(o, "Status", "OK")
                    self.assertTrue(status.startswith("OK"), f"{label}: {name}: {status}")
                self.assertSameDump(dump_document(doc), self.dump, f"{label} recomputed")
                # parametric again: an edit changes the surface
                doc.getObject("Motion").TEnd = 0.5
                doc.recompute()
                self.assertNotEqual(dump_document(doc)["Faces"]["shape"],
                                    self.dump["Faces"]["shape"], label)
            finally:
                FreeCAD.closeDocument(doc.Name)


if __name__ == "__main__":
    unittest.main()
