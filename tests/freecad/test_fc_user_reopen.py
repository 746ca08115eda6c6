"""A user's saved file reopens in a new FreeCAD session, headless (issue 12).

    freecadcmd -P tests/freecad -t test_fc_user_reopen -M .

One document holds an object of every shipped App proxy class.  It is saved here and opened
by a NEW freecadcmd that has the workbench installed the way a user has it - a link in the
user's Mod folder, no -M, no -P, no sys.path entry - and no RationalMotion module loaded
before the file (tests/fc_user.py).  FreeCAD 1.1 restores proxies only from modules of
FreeCAD or of installed addons, so this is what shows that a user's files reopen.  There
every proxy must be restored (its class, from the installed package), every object must
recompute with Status OK, and each shape must be the one computed here before saving (edge
and face counts, length, area, bounding box; 1e-9 of the model size).
"""
import math
import os
import shutil
import sys
import tempfile
import unittest

import FreeCAD
import Part

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
TESTS = os.path.dirname(HERE)
if TESTS not in sys.path:
    sys.path.insert(0, TESTS)

import RationalMotion as rm                      # noqa: E402
from RationalMotion import app                   # noqa: E402
from fc_user import reopen_as_user, assert_user_reopen  # noqa: E402

V = FreeCAD.Vector
# the App proxy classes saved files name (never renamed or moved)
APP_PROXIES = {"MotionProxy", "MotionSurfaceProxy", "TrajectoryProxy", "AxodesProxy",
               "ChainEnvelopeProxy", "EvolutoidProxy", "EquiformMotionProxy", "PolePlanProxy"}

# in the new process: class and module of each proxy, Status and a fingerprint of each
# shape after recomputing everything from the restored proxies
CHECKS = """
def fingerprint(shape):
    if shape.isNull():
        return None
    b = shape.BoundBox
    return [len(shape.Edges), len(shape.Faces), shape.Length, shape.Area,
            [b.XMin, b.YMin, b.ZMin, b.XMax, b.YMax, b.ZMax]]
for o in doc.Objects:
    o.touch()
doc.recompute()
out["objects"] = {o.Name: {"proxy": None if getattr(o, "Proxy", None) is None else
                           [type(o.Proxy).__module__, type(o.Proxy).__name__],
                           "status": getattr(o, "Status", None),
                           "shape": fingerprint(o.Shape) if hasattr(o, "Shape") else None}
                  for o in doc.Objects}
"""


def fingerprint(shape):
    if shape.isNull():
        return None
    b = shape.BoundBox
    return [len(shape.Edges), len(shape.Faces), shape.Length, shape.Area,
            [b.XMin, b.YMin, b.ZMin, b.XMax, b.YMax, b.ZMax]]


def build_all(d):
    """An object of every App proxy class (the classes saved files name) in document d."""
    m = app.make_motion(d, rm.motions.twin_crank(),
                        fixed_frame=FreeCAD.Placement(V(1, 2, 3), FreeCAD.Rotation(10, 20, 30)))
    sk = d.addObject("Sketcher::SketchObject", "Profile")
    sk.addGeometry(Part.LineSegment(V(2, 0, 0), V(4, 0, 0)))
    sk.addGeometry(Part.ArcOfCircle(Part.Circle(V(5, 0, 0), V(0, 0, 1), 1), 0, math.pi))
    d.recompute()
    app.make_sweep(d, m, sk, t_range=(0, 1))
    app.make_trajectory(d, m, (sk, "Vertex2"))
    app.make_axodes(d, app.make_motion(d, "spherical", name="Sph"))
    env = app.make_chain_envelope(d, [(1, -1, 0), (0.25, 3, 0.5)], offset=0.3)
    app.make_evolutoid(d, env, math.pi / 2)
    e1 = app.make_equiform_motion(d, a=(1, 1j), b=(0, 1))
    e2 = app.make_equiform_motion(d, a=(2, 1 + 1j), b=(1, 0.5 - 1j), name="EquiformMotion2")
    app.make_pole_plan(d, [e1, e2], t=0.25)
    d.recompute()
    return {o.Name: o for o in d.Objects}


class UserReopen(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="rm_user_reopen_")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def setUp(self):
        self.doc = FreeCAD.newDocument("UserReopen")

    def tearDown(self):
        FreeCAD.closeDocument(self.doc.Name)

    def test_every_proxy_reopens_as_a_user_has_it(self):
        objs = build_all(self.doc)
        want = {}
        for name, o in objs.items():
            proxy = getattr(o, "Proxy", None)
            want[name] = {"proxy": None if proxy is None else
                          [type(proxy).__module__, type(proxy).__name__],
                          "status": getattr(o, "Status", None),
                          "shape": fingerprint(o.Shape) if hasattr(o, "Shape") else None}
        classes = {w["proxy"][1] for w in want.values() if w["proxy"]}
        self.assertEqual(classes, APP_PROXIES)
        for name, w in want.items():
            if w["status"] is not None:
                self.assertEqual(w["status"], "OK", f"{name} before saving")
        path = os.path.join(self.tmp, "user_reopen.FCStd")
        self.doc.saveAs(path)
        out = reopen_as_user(path, CHECKS)
        assert_user_reopen(self, out)
        got = out["objects"]
        self.assertEqual(sorted(got), sorted(want))
        for name, w in want.items():
            g = got[name]
            self.assertEqual(g["proxy"], w["proxy"], f"{name}: proxy not restored")
            self.assertEqual(g["status"], w["status"], name)
            if w["shape"] is None:
                self.assertIsNone(g["shape"], name)
                continue
            self.assertEqual(g["shape"][:2], w["shape"][:2], f"{name}: edges, faces")
            size = max(1.0, max(abs(x) for x in w["shape"][4]))
            for a, b in zip(g["shape"][2:4] + g["shape"][4], w["shape"][2:4] + w["shape"][4]):
                self.assertLess(abs(a - b), 1e-9 * size ** 2, f"{name}: {g['shape']} {w['shape']}")


if __name__ == "__main__":
    unittest.main()
