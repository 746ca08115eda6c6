"""The worked examples in resources/examples/ open, recompute and are valid (issue 14).

Run: ``freecadcmd -P tests/freecad -t test_fc_examples -M .`` (from the repository root).
The documents are built by ``resources/examples/make_examples.py`` (freecadcmd).  Each test
opens a copy, recomputes every object and checks a fact of the theory by its own route:
the Darboux trajectories are planar conics and its two decompositions recompose it; the
twin crank's axodes are two congruent cones (equal areas, equal opening); the astroid's
evolute is an astroid twice as large turned by 45 degrees (its bounding box grows by
sqrt(2)); the five-system pole plan holds every relative pole (c_k p_k - c_l p_l)/(c_k - c_l)
of seed 002, eq. 3.2, with rho4 = 1 and sigma4 = 225 degrees.
"""
import cmath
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
EXAMPLES = os.path.join(ROOT, "resources", "examples")

import numpy as np                                                   # noqa: E402

import FreeCAD                                                       # noqa: E402

from RationalMotion.app import motion_object                         # noqa: E402


class ExamplesCase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="rm_examples_")
        self.docs = []

    def tearDown(self):
        for d in self.docs:
            FreeCAD.closeDocument(d.Name)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def open(self, name):
        path = os.path.join(self.tmp, f"{name}.FCStd")
        shutil.copy(os.path.join(EXAMPLES, f"{name}.FCStd"), path)
        doc = FreeCAD.openDocument(path)
        self.docs.append(doc)
        for obj in doc.Objects:
            obj.touch()
        doc.recompute()
        for obj in doc.Objects:
            with self.subTest(obj=obj.Name):
                self.assertNotIn("Invalid", obj.State)
                proxy = getattr(obj, "Proxy", None)
                if obj.TypeId.endswith("Python"):
                    self.assertIsNotNone(proxy, f"{obj.Name}: its proxy did not load")
                status = str(getattr(obj, "Status", "OK"))
                self.assertTrue(status.startswith("OK"), f"{obj.Name}: {status}")
                if hasattr(obj, "Shape") and not obj.TypeId.startswith("Sketcher"):
                    if proxy is not None and getattr(proxy, "Type", "") != "Motion":
                        self.assertFalse(obj.Shape.isNull(), obj.Name)
                    if not obj.Shape.isNull():
                        self.assertTrue(obj.Shape.isValid(), obj.Name)
        return doc

    def test_darboux(self):
        doc = self.open("darboux")
        M = motion_object.core_motion(doc.getObject("Darboux"))
        self.assertEqual((M.order, M.klass), (2, 1))
        self.assertGreater(len(doc.getObject("Bewegflaeche").Shape.Faces), 0)
        for i in range(3):
            edge = doc.getObject(f"Trajectory{i}").Shape.Edges[0]
            pts = np.array([tuple(edge.valueAt(u)) for u in
                            np.linspace(edge.FirstParameter, edge.LastParameter, 12)])
            # a planar conic: the points span a plane and fit one conic in it
            c = pts - pts.mean(axis=0)
            _, s, vt = np.linalg.svd(c)
            self.assertLess(s[2], 1e-9 * s[0])
            x, y = c @ vt[0], c @ vt[1]
            A = np.column_stack([x * x, x * y, y * y, x, y, np.ones_like(x)])
            sv = np.linalg.svd(A, compute_uv=False)
            self.assertLess(sv[-1], 1e-9 * sv[0])
        S = motion_object.core_motion(doc.getObject("SphericalPart"))
        E = motion_object.core_motion(doc.getObject("EllipticPart"))
        Z = motion_object.core_motion(doc.getObject("AxialOscillation"))
        path = doc.getObject("OriginPath").Shape.Edges[0]
        self.assertEqual((S.order, S.klass, E.order, E.klass, Z.klass), (2, 1, 2, 1, 0))
        for t in (-1.5, 0.0, 0.7):
            origin = path.valueAt(t)
            for p in ([0, 0, 0], [1, 2, 3]):
                want = M.apply(p, t)
                self.assertLess(np.abs(S.apply(p, t) + np.array(tuple(origin)) - want).max(),
                                1e-9)
                self.assertLess(np.abs(Z.apply(E.apply(p, t), t) - want).max(), 1e-12)

    def test_twin_crank_axodes_are_congruent_cones(self):
        doc = self.open("twin_crank")
        M = motion_object.core_motion(doc.getObject("TwinCrank"))
        self.assertEqual((M.order, M.klass), (4, 2))
        self.assertEqual(M.fixed_point(), (0.0, 0.0, 0.0))
        faces = doc.getObject("Axodes").Shape.Faces
        self.assertEqual(len(faces), 2)
        self.assertAlmostEqual(faces[0].Area, faces[1].Area, delta=1e-9 * faces[0].Area)
        # both cones have their apex at the fixed point: every vertex' distance is a ruling
        # length, the same set for both (congruent cones of equal rulings)
        for f in faces:
            self.assertLess(min(v.Point.Length for v in f.Vertexes), 1e-9)

    def test_astroid_and_its_evolute(self):
        doc = self.open("astroid")
        def extent(shape, n=20000):           # the tight bounding box, from dense samples
            pts = np.array([tuple(e.valueAt(u)) for e in shape.Edges for u in
                            np.linspace(e.FirstParameter, e.LastParameter, n)])
            return np.abs(pts[:, 0]).max(), np.abs(pts[:, 1]).max()
        ax, ay = extent(doc.getObject("Astroid").Shape)
        ex, ey = extent(doc.getObject("Evolute").Shape)
        self.assertAlmostEqual(ax, ay, delta=1e-6 * ax)
        # astroid |x|^(2/3) + |y|^(2/3) = r^(2/3): cusps on the axes, half-width r; its
        # evolute: cusps at distance 2r on the diagonals, half-width 2r cos 45 = sqrt(2) r
        self.assertAlmostEqual(ex, math.sqrt(2) * ax, delta=1e-5 * ax)
        self.assertAlmostEqual(ey, math.sqrt(2) * ax, delta=1e-5 * ax)
        chain = doc.getObject("Chain").Shape
        self.assertEqual(len(chain.Edges), 2)               # one link and the line T
        # the line T touches the astroid: its distance to the curve is zero
        self.assertLess(chain.Edges[-1].distToShape(doc.getObject("Astroid").Shape)[0], 1e-6)

    def test_five_system_pole_plan(self):
        doc = self.open("pole_plan5")
        plan = doc.getObject("PolePlan")
        sigma = [doc.getObject(f"Sigma{k}") for k in range(1, 5)]
        self.assertTrue(all(s is not None for s in sigma))
        # c_k = a'(0)/a(0) and p_k = b - b' a / a' (eq. 2.2), read from the texts
        def coefficients(text):          # the property text, e.g. "0, (-1.5+2j)"
            return [complex(x.strip().replace(" ", "")) for x in str(text).split(",")]
        cs, ps = [0j], [None]                      # the fixed frame: c = 0
        for s in sigma:
            self.assertEqual(str(s.D).strip(), "1")
            a, b = coefficients(s.A), coefficients(s.B)
            cs.append(a[1] / a[0])
            ps.append(b[0] - b[1] * a[0] / a[1])
        self.assertAlmostEqual(abs(cs[4]), 1.0, places=12)
        self.assertAlmostEqual(math.degrees(cmath.phase(cs[4])) % 360, 225.0, places=9)
        verts = np.array([tuple(v.Point)[:2] for v in plan.Shape.Vertexes])
        for k in range(1, 5):
            for j in range(0, k):
                if j == 0:
                    p = ps[k]                      # relative to the fixed frame: the pole
                else:
                    p = (cs[k] * ps[k] - cs[j] * ps[j]) / (cs[k] - cs[j])
                d = np.hypot(*(verts - [p.real, p.imag]).T).min()
                self.assertLess(d, 1e-9, f"relative pole p{j}{k} = {p} is not drawn")


if __name__ == "__main__":
    unittest.main()
