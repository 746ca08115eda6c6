"""FreeCAD tests of the EquiformMotion and PolePlan objects (issue 6, MATH.md §5).

Run: ``freecadcmd -P tests/freecad -t test_fc_poleplan`` (from the repository root).

The drawn plan is checked against RationalMotion.equiform and, by independent
routes, against the geometry in the Shape itself: the drawn three-pole circles
are the circumcircles of the drawn relative poles, the drawn four-poles lie on
the drawn circles, the drawn target points are where the path tangents of
points on the drawn circle meet (velocities by numerical differentiation of
the positions a(t) z' + b(t), evaluated here from the coefficient lists).
"""
import cmath
import itertools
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
TESTS = os.path.dirname(HERE)
if TESTS not in sys.path:
    sys.path.insert(0, TESTS)

import numpy as np                                                   # noqa: E402

import FreeCAD                                                       # noqa: E402

from RationalMotion import equiform as eq                            # noqa: E402
from RationalMotion.app import equiform_objects as eo               # noqa: E402
from helpers import circumcircle, line_intersection as intersect     # noqa: E402

P = np.polynomial.polynomial

# three generic motions z = a(t) z' + b(t) (coefficients lowest degree first)
A1, B1 = [1, 1j], [0, 1]
A2, B2 = [2, 1 + 1j], [1, 0.5 - 1j]
A3, B3 = [1, 0.5 + 1j, 0.25], [1j, 2]
TOL = 1e-9


def pv(coeffs, t):
    return P.polyval(t, np.array([complex(c) for c in coeffs]))


def velocity(a, b, z, t, h=1e-4):
    """Velocity of the point of the moving system (a, b) now at z: central differences."""
    zp = (z - pv(b, t)) / pv(a, t)

    def pos(s):
        return pv(a, s) * zp + pv(b, s)
    return (-pos(t + 2 * h) + 8 * pos(t + h) - 8 * pos(t - h) + pos(t - 2 * h)) / (12 * h)


# circumcircle and intersect (line_intersection): tests/helpers.py
def cz(v):
    return complex(v.x, v.y)


def drawn_points(plan_obj):
    """{label: complex} read from the Shape's vertices (in Labels order)."""
    verts = plan_obj.Shape.Vertexes[:len(plan_obj.Labels)]
    return {label: cz(v.Point) for label, v in zip(plan_obj.Labels, verts)}


def drawn_edges(plan_obj):
    return dict(zip(plan_obj.EdgeLabels, plan_obj.Shape.Edges))


def generic_motions(n, seed=7):
    """n motions a = 1 + c t, b = b0 + b1 t with well separated c and poles at t = 0."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        c = complex(*(rng.uniform(-2, 2, 2))) + 0.3 * (k + 1) * 1j
        b0, b1 = complex(*rng.uniform(-3, 3, 2)), complex(*rng.uniform(-1, 1, 2))
        out.append(([1, c], [b0, b1]))
    return out


class PolePlanObjects(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("PolePlanTest")
        self.tmp = tempfile.mkdtemp(prefix="rm_poleplan_")

    def tearDown(self):
        for d in list(FreeCAD.listDocuments().values()):
            if d.Name.startswith("PolePlanTest") or d.FileName.startswith(self.tmp):
                FreeCAD.closeDocument(d.Name)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def three(self, doc=None):
        doc = doc or self.doc
        return [eo.make_equiform_motion(doc, a, b, name=f"M{k}")
                for k, (a, b) in enumerate([(A1, B1), (A2, B2), (A3, B3)], start=1)]

    def core(self, t, motions=((A1, B1), (A2, B2), (A3, B3))):
        return eq.PolePlan([eq.EquiformMotion(a, b) for a, b in motions], t)

    def assertPlanMatches(self, obj, plan):
        pts = drawn_points(obj)
        for key, z in plan.relative_poles.items():
            self.assertAlmostEqual(abs(pts["P" + "".join(map(str, key))] - z), 0, delta=TOL)
        for key, s in plan.target_points.items():
            if eq.is_finite_point(s) and abs(s - plan_frame_centre(plan)) < obj.DrawnExtent:
                self.assertAlmostEqual(abs(pts["s" + "".join(map(str, key))] - s), 0, delta=TOL)
        for key, v in plan.four_poles.items():
            if eq.is_finite_point(v) and abs(v - plan_frame_centre(plan)) < obj.DrawnExtent:
                self.assertAlmostEqual(abs(pts["V" + "".join(map(str, key))] - v), 0, delta=TOL)

    def test_docstring_examples(self):
        import doctest
        res = doctest.testmod(eo)
        self.assertEqual(eo.PolePlanProxy.__module__, "RationalMotion.app.equiform_objects")
        self.assertEqual(res.failed, 0)
        self.assertGreater(res.attempted, 5)

    # -- the motion object ------------------------------------------------------
    def test_motion_object(self):
        m = eo.make_equiform_motion(self.doc, [1, 0.5 + 1j], "1j, 2", name="M")
        self.assertEqual(m.Status, "OK")
        self.assertEqual(m.A, "1, 0.5+1j")
        self.assertEqual(m.Proxy.__class__.__name__, "EquiformMotionProxy")
        ref = eq.EquiformMotion(A3[:2], B3)
        p, c = ref.pole(0), ref.spiral_constant(0)
        self.assertEqual(m.Pole, eo.format_point(p))
        self.assertIn("rho = 1.11803", m.SpiralConstant)
        m.Time = 1.0
        self.doc.recompute()
        self.assertEqual(m.Pole, eo.format_point(ref.pole(1.0)))
        # complex text forms
        self.assertEqual(eo.parse_complex_polynomial("1+2i, 0.5j, -1/2, 3"),
                         [1 + 2j, 0.5j, -0.5, 3])

    def test_bad_coefficient_text(self):
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [m1, m2, m3], t=0.2)
        self.assertEqual(plan.Status, "OK")
        shape_before = len(plan.Shape.Vertexes)
        m2.B = "1, 0.5-1x"
        self.doc.recompute()
        self.assertTrue(m2.Status.startswith("Invalid"), m2.Status)
        self.assertIn("B, term 2", m2.Status)
        self.assertIn("0.5-1x", m2.Status)
        self.assertTrue(plan.Status.startswith("Invalid"), plan.Status)
        self.assertIn("'M2'", plan.Status)
        self.assertIn("keeping the previous drawing", plan.Status)
        self.assertEqual(len(plan.Shape.Vertexes), shape_before)
        m2.B = "1, 0.5-1j"
        self.doc.recompute()
        self.assertEqual((m2.Status, plan.Status), ("OK", "OK"))
        # a constant a(t): a translation, no pole
        m3.A = "2"
        self.doc.recompute()
        self.assertIn("constant", m3.Status)
        self.assertIn("M3", plan.Status)

    # -- the plan -----------------------------------------------------------------
    def test_plan_shape_and_values(self):
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [m1, m2, m3], t=0.2)
        self.assertEqual(plan.Status, "OK")
        self.assertEqual(plan.Proxy.__class__.__name__, "PolePlanProxy")
        self.assertTrue(plan.Shape.isValid())
        self.assertEqual(plan.Systems, 4)
        self.assertLess(plan.MaxViolation, 1e-9)
        core = self.core(0.2)
        # every label of the plan: 6 poles, 4 target points, 1 four-pole; 4 Q, 1 L
        self.assertEqual(plan.Labels, ["P01", "P02", "P03", "P12", "P13", "P23",
                                       "s012", "s013", "s023", "s123", "V0123"])
        self.assertEqual(plan.EdgeLabels, ["Q012", "Q013", "Q023", "Q123", "L0123"])
        for label, v in zip(plan.Labels, plan.LabelPoints):
            self.assertTrue(any(line.startswith(label) for line in plan.Elements), label)
            self.assertEqual(v.z, 0.0)
        self.assertPlanMatches(plan, core)
        for e in plan.Shape.Edges:
            self.assertLess(abs(e.BoundBox.ZMax) + abs(e.BoundBox.ZMin), 1e-12)

    def test_geometry_by_independent_routes(self):
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [m1, m2, m3], t=0.2)
        pts, edges = drawn_points(plan), drawn_edges(plan)
        L = plan.DrawnExtent
        for tri in itertools.combinations(range(4), 3):
            name = "".join(map(str, tri))
            edge = edges["Q" + name]
            pairs = ["P" + "".join(map(str, pr)) for pr in itertools.combinations(tri, 2)]
            poles = [pts[label] for label in pairs]
            # the drawn circle is the circumcircle of the three drawn relative poles
            centre, radius = circumcircle(*poles)
            self.assertAlmostEqual(abs(cz(edge.Curve.Center) - centre) / L, 0, delta=TOL)
            self.assertAlmostEqual((edge.Curve.Radius - radius) / L, 0, delta=TOL)
            for label in pairs:               # and the pole vertices lie on the edge
                vtx = plan.Shape.Vertexes[plan.Labels.index(label)]
                self.assertLess(edge.distToShape(vtx)[0] / L, TOL)
            # the four-pole lies on the drawn circle
            self.assertLess(abs(abs(pts["V0123"] - centre) - radius) / L, TOL)
            # the target point lies on the drawn circle and on the drawn target line
            s = pts["s" + name]
            self.assertLess(abs(abs(s - centre) - radius) / L, TOL)
            sv = plan.Shape.Vertexes[plan.Labels.index("s" + name)]
            self.assertLess(edges["L0123"].distToShape(sv)[0] / L, TOL)
        # target point s012 = where the path tangents of points on the drawn Q012 meet
        motions = {1: (A1, B1), 2: (A2, B2), 3: (A3, B3)}
        edge = edges["Q012"]
        z1, z2 = (cz(edge.valueAt(u)) for u in (edge.FirstParameter + 0.7,
                                                 edge.FirstParameter + 2.9))
        v1, v2 = (velocity(*motions[1], z, 0.2) for z in (z1, z2))
        # on Q012 the velocities of systems 1 and 2 are parallel (definition of Q, 3.3)
        w1 = velocity(*motions[2], z1, 0.2)
        self.assertLess(abs((v1 * w1.conjugate()).imag) / (abs(v1) * abs(w1)), 1e-7)
        s = intersect(z1, v1, z2, v2)
        self.assertLess(abs(s - pts["s012"]) / L, 1e-7)
        vtx = plan.Shape.Vertexes[plan.Labels.index("V0123")]
        self.assertLess(edges["L0123"].distToShape(vtx)[0] / L, TOL)

    def test_plan_follows_coefficients_and_time(self):
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [m1, m2, m3], t=0.2)
        m1.B = "0, 2, 1j"
        self.doc.recompute()
        self.assertEqual(plan.Status, "OK")
        self.assertPlanMatches(plan, self.core(0.2, [(A1, [0, 2, 1j]), (A2, B2), (A3, B3)]))
        plan.Time = 0.6
        self.doc.recompute()
        self.assertEqual(plan.Status, "OK")
        self.assertPlanMatches(plan, self.core(0.6, [(A1, [0, 2, 1j]), (A2, B2), (A3, B3)]))
        self.assertIn("pole " + eo.format_point(eq.EquiformMotion(A1, [0, 2, 1j]).pole(0.6)),
                      plan.Elements[1])
        # a degenerate instant: a'(t) = 0 for a = 1 + t^2 at t = 0
        m3.A = "1, 0, 1"
        plan.Time = 0.0
        self.doc.recompute()
        self.assertEqual(m3.Status, "OK")
        self.assertIn("a'(t) = 0", plan.Status)
        self.assertIn("3 = 'M3'", plan.Status)

    def test_toggles_and_extent(self):
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [m1, m2, m3], t=0.2, show_apollonius=True)
        self.assertEqual([e for e in plan.EdgeLabels if e[0] == "R"], ["R12", "R13", "R23"])
        pts, edges = drawn_points(plan), drawn_edges(plan)
        core = self.core(0.2)
        for (a, b), R in core.apollonius_circles.items():
            # Apollonius circle (3.6): |z - p_a| : |z - p_b| = rho_b : rho_a on the drawn edge
            e = edges[f"R{a}{b}"]
            ra, rb = abs(core.spiral_constants[a]), abs(core.spiral_constants[b])
            z = cz(e.valueAt(0.5 * (e.FirstParameter + e.LastParameter)))
            self.assertAlmostEqual(abs(z - pts[f"P0{a}"]) * ra, abs(z - pts[f"P0{b}"]) * rb,
                                   delta=1e-9)
        plan.ShowCircles = False
        plan.ShowTargetLines = False
        self.doc.recompute()
        self.assertEqual(plan.EdgeLabels, ["R12", "R13", "R23"])
        self.assertTrue(any("[hidden]" in e for e in plan.Elements))
        plan.ShowCircles = True
        plan.ShowApollonius = False
        plan.Extent = 1.0
        self.doc.recompute()
        self.assertEqual(plan.Status, "OK")
        self.assertEqual(plan.DrawnExtent, 1.0)
        core = self.core(0.2)
        m, R = eo.plan_frame(core, 1.0)
        for e in plan.Shape.Edges:
            for u in np.linspace(e.FirstParameter, e.LastParameter, 7):
                self.assertLessEqual(abs(cz(e.valueAt(u)) - m), R * (1 + 1e-9))
        for v in plan.LabelPoints:
            self.assertLessEqual(abs(cz(v) - m), R * (1 + 1e-9))
        plan.Extent = -1
        self.doc.recompute()
        self.assertIn("negative", plan.Status)

    def test_lines_and_points_at_infinity(self):
        # equal arguments of the spiral constants: Q012 is a line, s012 at infinity
        m1 = eo.make_equiform_motion(self.doc, [1, 1j], [0])        # c = i, pole 0
        m2 = eo.make_equiform_motion(self.doc, [1, 2j], [1])        # c = 2i, pole 1
        plan = eo.make_pole_plan(self.doc, [m1, m2], t=0)
        self.assertEqual(plan.Status, "OK")
        self.assertTrue(plan.Shape.isValid())
        self.assertEqual(plan.EdgeLabels, ["Q012"])
        self.assertEqual(plan.Shape.Edges[0].Curve.TypeId, "Part::GeomLine")
        self.assertNotIn("s012", plan.Labels)
        self.assertTrue(any(e.startswith("s012: infinite") for e in plan.Elements))
        edge = plan.Shape.Edges[0]
        for v in plan.Shape.Vertexes[:len(plan.Labels)]:
            self.assertLess(edge.distToShape(v)[0], 1e-12)

    # -- limits and errors --------------------------------------------------------------
    def test_more_than_eight_systems_is_invalid(self):
        specs = generic_motions(9)
        objs = [eo.make_equiform_motion(self.doc, a, b, name=f"G{k}")
                for k, (a, b) in enumerate(specs)]
        plan = eo.make_pole_plan(self.doc, objs, t=0)       # no exception escapes
        self.assertTrue(plan.Status.startswith("Invalid"), plan.Status)
        self.assertIn("9 equiform motions are linked", plan.Status)
        self.assertIn("at most 8", plan.Status)
        self.assertIn("remove 1", plan.Status)
        self.assertTrue(plan.Shape.isNull())                # nothing half-built
        self.assertEqual(list(plan.Labels), [])
        # 8 motions (9 systems with the fixed frame) are fine
        plan.Motions = objs[:8]
        self.doc.recompute()
        self.assertEqual(plan.Status, "OK")
        self.assertEqual(plan.Systems, 9)
        self.assertEqual(len(plan.EdgeLabels), 84 + 126)   # C(9,3) circles + C(9,4) lines
        self.assertLess(plan.MaxViolation, 1e-8)
        labels, n_vertices = list(plan.Labels), len(plan.Shape.Vertexes)
        # back to 9: invalid, the valid drawing stays as it was
        plan.Motions = objs
        self.doc.recompute()
        self.assertIn("at most 8", plan.Status)
        self.assertIn("keeping the previous drawing", plan.Status)
        self.assertEqual(list(plan.Labels), labels)
        self.assertEqual(len(plan.Shape.Vertexes), n_vertices)

    def test_other_bad_input(self):
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [], t=0)
        self.assertIn("no EquiformMotion linked", plan.Status)
        plan.Motions = [m1, m1]
        self.doc.recompute()
        self.assertIn("linked twice", plan.Status)
        box = self.doc.addObject("Part::Box", "Box")
        with self.assertRaises(ValueError):
            eo.make_pole_plan(self.doc, [m1, box])
        plan.Motions = [m1, box]
        self.doc.recompute()
        self.assertIn("not an EquiformMotion", plan.Status)
        plan.Motions = [m1, m2]
        plan.TStart, plan.TEnd = 1.0, 0.0
        self.doc.recompute()
        self.assertIn("TStart", plan.Status)
        with self.assertRaises(ValueError):
            eo.make_equiform_motion(self.doc, [1, [2]], [0])

    # -- persistence, undo --------------------------------------------------------------
    def test_save_close_reopen(self):
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [m1, m2, m3], t=0.3, show_apollonius=True)
        self.assertEqual(plan.Status, "OK")
        before = ([tuple(v.Point) for v in plan.Shape.Vertexes], list(plan.EdgeLabels),
                  list(plan.Elements), plan.MaxViolation)
        path = os.path.join(self.tmp, "poleplan.FCStd")
        self.doc.saveAs(path)
        name = self.doc.Name
        FreeCAD.closeDocument(name)
        doc = FreeCAD.openDocument(path)
        plan = doc.getObject("PolePlan")
        self.assertEqual(plan.Proxy.__class__.__name__, "PolePlanProxy")
        self.assertEqual(doc.getObject("M1").Proxy.__class__.__name__, "EquiformMotionProxy")
        after = ([tuple(v.Point) for v in plan.Shape.Vertexes], list(plan.EdgeLabels),
                 list(plan.Elements), plan.MaxViolation)
        self.assertEqual(before[1:3], after[1:3])
        self.assertAlmostEqual(before[3], after[3], delta=1e-15)   # floats are saved rounded
        # the BREP in the file keeps 15 significant digits
        np.testing.assert_allclose(after[0], before[0], rtol=0, atol=1e-13)
        self.assertTrue(plan.Shape.isValid())
        # the restored proxies work: recompute gives the same drawing, T still drives it
        plan.touch()
        doc.recompute()
        self.assertEqual(plan.Status, "OK")
        self.assertEqual(len(plan.Shape.Vertexes), len(before[0]))
        for (x, y, z), v in zip(before[0], plan.Shape.Vertexes):
            self.assertLess((FreeCAD.Vector(x, y, z) - v.Point).Length, 1e-12)
        plan.Time = 0.5
        doc.recompute()
        self.assertPlanMatches(plan, self.core(0.5))
        FreeCAD.closeDocument(doc.Name)

    def test_q_points_and_spirals(self):
        """Seed 002 extras drawn: q_ab where the velocities (3.1, written here) are opposite
        (1e-12), and each spiral edge through SpiralPoint lies on the logarithmic spiral
        |z - p| = |z0 - p| e^{rho cos(sigma) s}, arg(z - p) = arg(z0 - p) + rho sin(sigma) s."""
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [m1, m2, m3], t=0.2, extent=50.0)
        self.assertNotIn("q12", plan.Labels)
        self.assertTrue(any(e.startswith("q12") and e.endswith("[hidden]")
                            for e in plan.Elements))
        plan.ShowQPoints = True
        self.doc.recompute()
        self.assertEqual(plan.Status, "OK")
        core = self.core(0.2)
        pts = drawn_points(plan)
        c, p = core.spiral_constants, core.poles
        for a, b in [(1, 2), (1, 3), (2, 3)]:
            q = pts[f"q{a}{b}"]
            va, vb = c[a] * (q - p[a]), c[b] * (q - p[b])
            self.assertLess(abs(va + vb), 1e-12 * max(abs(va), abs(vb)))
        plan.ShowSpirals = True
        plan.SpiralPoint = FreeCAD.Vector(0.5, -0.25, 0)
        self.doc.recompute()
        self.assertEqual(plan.Status, "OK")
        edges = drawn_edges(plan)
        z0 = 0.5 - 0.25j
        for k in (1, 2, 3):
            e = edges[f"Sp{k}"]
            ck, pk = c[k], p[k]
            rho, sigma = abs(ck), cmath.phase(ck)
            for u in np.linspace(e.FirstParameter, e.LastParameter, 23):
                z = cz(e.valueAt(u)) - pk
                # s from the turning, then the radius it must have
                s = (cmath.phase(z / (z0 - pk))) / (rho * math.sin(sigma))
                # the turning is known mod 2 pi: pick the s whose radius fits best
                cands = [s + 2 * math.pi * j / (rho * math.sin(sigma)) for j in range(-3, 4)]
                err = min(abs(abs(z) - abs(z0 - pk) * math.exp(rho * math.cos(sigma) * sc))
                          for sc in cands)
                self.assertLess(err, 1e-6 * abs(z0 - pk), (k, u))
            self.assertTrue(any(t.startswith(f"Sp{k}") and "approximated" in t
                                for t in plan.Elements))
        plan.SpiralTurn = -5
        self.doc.recompute()
        self.assertTrue(plan.Status.startswith("Invalid"), plan.Status)
        self.assertIn("SpiralTurn", plan.Status)

    def test_old_file_gains_new_properties(self):
        m1, m2, m3 = self.three()
        plan = eo.make_pole_plan(self.doc, [m1, m2], t=0.3)
        for name in ("ShowQPoints", "ShowSpirals", "SpiralPoint", "SpiralTurn"):
            plan.removeProperty(name)
        plan.removeProperty("Extent")
        m1.removeProperty("D")
        path = os.path.join(self.tmp, "old.FCStd")
        self.doc.saveAs(path)
        FreeCAD.closeDocument(self.doc.Name)
        doc = FreeCAD.openDocument(path)
        plan, m1 = doc.getObject("PolePlan"), doc.getObject("M1")
        self.assertEqual((plan.Extent, m1.D), (0.0, "1"))
        self.assertEqual((plan.ShowQPoints, plan.ShowSpirals, plan.SpiralTurn),
                         (False, False, 180.0))
        plan.touch()
        doc.recompute()
        self.assertEqual(plan.Status, "OK")
        FreeCAD.closeDocument(doc.Name)

    def test_undo_redo_creation(self):
        self.doc.UndoMode = 1
        m1, m2, m3 = self.three()
        n_undo = self.doc.UndoCount
        plan = eo.make_pole_plan(self.doc, [m1, m2, m3], t=0.2)
        name = plan.Name
        self.assertEqual(self.doc.UndoCount, n_undo + 1)
        self.assertEqual(self.doc.UndoNames[0], "Create pole plan")
        self.doc.undo()
        self.assertIsNone(self.doc.getObject(name))
        self.doc.redo()
        plan = self.doc.getObject(name)
        self.assertIsNotNone(plan)
        self.doc.recompute()
        self.assertEqual(plan.Status, "OK")
        self.assertEqual(len(plan.Motions), 3)
        self.assertPlanMatches(plan, self.core(0.2))
        self.doc.undo()
        self.doc.undo()                     # the creation of M3
        self.assertIsNone(self.doc.getObject("M3"))


def plan_frame_centre(plan):
    return eo.plan_frame(plan)[0]


if __name__ == "__main__":
    unittest.main()
