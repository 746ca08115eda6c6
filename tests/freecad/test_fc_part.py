"""FreeCAD Part backend (RationalMotion/app/part.py), run inside freecadcmd.

    freecadcmd -P tests/freecad -t test_fc_part -M .

Every check goes by a second route: profile conversions against the analytic
curve equations and against ``edge.valueAt``; surfaces against ``B(t) . p(v)``
evaluated here from the motion's polynomials ``d, v0*, v`` with a quaternion
sandwich (MATH.md §1, eqs. 10-12), not through the package's matrices; pole
counts against Folgerung 8 / MATH.md §2 (``(m + 1) x n`` per t-span).
"""
import math
import os
import sys
import tempfile
import unittest
import warnings

import numpy as np

import FreeCAD
import Part

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
TESTS = os.path.dirname(HERE)
if TESTS not in sys.path:
    sys.path.insert(0, TESTS)

import RationalMotion as rm                       # noqa: E402
from RationalMotion.app import part as P          # noqa: E402
from helpers import horner, qmul, moved_point     # noqa: E402,F401  (the references)

V = FreeCAD.Vector


# ----------------------------------------------------------------------------- references
# horner, qmul and moved_point (B(t) . p by eqs. 10-12): tests/helpers.py
def vec(p):
    return np.array([p.x, p.y, p.z])


def nearest_param(curve, p):
    """Parameter of ``curve`` (a NurbsCurve) nearest to ``p``: dense samples, then Newton."""
    a, b = curve.domain
    us = np.linspace(a, b, 2001)
    pts = curve.evaluate(us)
    u = us[np.argmin(np.linalg.norm(pts - p, axis=1))]
    h = 1e-7 * (b - a)
    for _ in range(30):
        c = curve.evaluate(u)
        d1 = (curve.evaluate(min(u + h, b)) - curve.evaluate(max(u - h, a))) / \
            (min(u + h, b) - max(u - h, a))
        g = d1 @ (c - p)
        step = g / max(d1 @ d1, 1e-300)
        u = min(max(u - step, a), b)
        if abs(step) < 1e-15 * (b - a):
            break
    return u


def place_local(pl, pts):
    """Points of a local frame under a FreeCAD Placement, via its 4x4 matrix."""
    M = np.array(pl.toMatrix().A).reshape(4, 4)
    return pts @ M[:3, :3].T + M[:3, 3]


def new_doc(name):
    return FreeCAD.newDocument(name)


def close_doc(doc):
    try:
        FreeCAD.closeDocument(doc.Name)
    except Exception:
        pass


# ----------------------------------------------------------------------------- profiles
def make_edges():
    """Test edges with an analytic membership test each (name -> (edge, on_curve(p)))."""
    out = {}
    a, b = V(0.3, -1, 2), V(2.5, 1.5, -0.5)
    line = Part.LineSegment(a, b).toShape()
    d = vec(b - a)

    def on_line(p):
        w = p - vec(a)
        return np.linalg.norm(w - (w @ d) / (d @ d) * d)
    out["line"] = (line, on_line)

    c0, ax, r = V(1, 2, 3), V(0, 1, 1), 2.0
    axn = vec(ax) / np.linalg.norm(vec(ax))

    def on_circle(p):
        w = p - vec(c0)
        return abs(np.linalg.norm(w) - r) + abs(w @ axn)
    circ = Part.Circle(c0, ax, r)
    out["circle"] = (circ.toShape(), on_circle)
    out["arc"] = (Part.ArcOfCircle(circ, 0.4, 2.9).toShape(), on_circle)
    out["arc_big"] = (Part.ArcOfCircle(circ, -1.0, 4.5).toShape(), on_circle)

    el = Part.Ellipse(V(0, 0, 0), 3, 1.25)
    pl = FreeCAD.Placement(V(1, -2, 0.5), FreeCAD.Rotation(V(1, 1, 0), 35))
    el.transform(pl.toMatrix())
    inv = pl.inverse()

    def on_ellipse(p):
        q = vec(inv.multVec(V(*p)))
        return abs(math.hypot(q[0] / 3, q[1] / 1.25) - 1) * 3 + abs(q[2])
    out["ellipse"] = (el.toShape(), on_ellipse)
    out["arc_of_ellipse"] = (Part.ArcOfEllipse(el, 0.7, 2.6).toShape(), on_ellipse)

    pa = Part.Parabola()
    pa.Focal = 0.75                                    # y^2 = 4 f x in its frame

    def on_parabola(p):
        return abs(p[1] ** 2 - 4 * 0.75 * p[0]) + abs(p[2])
    out["parabola"] = (Part.ArcOfParabola(pa, -1.5, 2.0).toShape(), on_parabola)

    hy = Part.Hyperbola()
    hy.MajorRadius, hy.MinorRadius = 2.0, 1.0         # (x/2)^2 - y^2 = 1, x > 0

    def on_hyperbola(p):
        return abs((p[0] / 2) ** 2 - p[1] ** 2 - 1) + abs(p[2]) + (p[0] <= 0)
    out["hyperbola"] = (Part.ArcOfHyperbola(hy, -1.2, 0.9).toShape(), on_hyperbola)

    poles = [V(0, 0, 0), V(1, 2, 0), V(2, 2, 1), V(3, 0, 1), V(4, -1, 0), V(5, 1, 2), V(6, 0, 0)]
    bs = Part.BSplineCurve()
    bs.buildFromPolesMultsKnots(poles, [4, 2, 1, 4], [0, 0.4, 0.7, 1.0], False, 3,
                                [1, 0.8, 1.3, 1, 0.6, 1.1, 1])
    bse = bs.toShape()
    out["bspline_multiknot"] = (bse, lambda p: bse.distToShape(Part.Vertex(V(*p)))[0])

    per = Part.BSplineCurve()
    per.interpolate([V(1, 0, 0), V(0, 1.5, 0.2), V(-1, 0, 0.4), V(0, -1, 0.1), V(0.5, -0.6, 0)],
                    PeriodicFlag=True)
    pere = per.toShape()
    out["bspline_periodic"] = (pere, lambda p: pere.distToShape(Part.Vertex(V(*p)))[0])
    return out


def sweep_profiles():
    """FreeCAD edges used as profiles for the sweep tests."""
    circ = Part.Circle(V(3, 0, 0), V(0, 1, 0), 1.0)
    el = Part.Ellipse(V(2, 1, 0), 1.5, 0.7)
    bs = Part.BSplineCurve()
    bs.buildFromPolesMultsKnots([V(1, 0, 0), V(2, 1, 0), V(2.5, 1, 1), V(3, 0, 1), V(4, 1, 0.5),
                                 V(5, 0, 0)], [4, 2, 4], [0, 0.5, 1], False, 3,
                                [1, 0.7, 1.2, 1, 0.9, 1])
    return {
        "line": Part.LineSegment(V(1, 0, 0), V(2, 1, 0.5)).toShape(),
        "arc": Part.ArcOfCircle(Part.Circle(V(2, 0, 0), V(0, 1, 1), 1.0), 0.2, 2.5).toShape(),
        "circle": circ.toShape(),
        "ellipse": el.toShape(),
        "bspline": bs.toShape(),
    }


def motion_cases():
    """(name, motion, t_range): every family plus generic(m, k) for m <= 8."""
    cases = []
    for name, ctor in sorted(rm.motions.FAMILIES.items()):
        if name == "generic":
            continue
        M = ctor()
        t_range = (-1, 2) if name == "darboux" else (-1, 1)
        cases.append((name, M, t_range))
    for m in range(1, 9):
        for k in range(0, m // 2 + 1):
            cases.append((f"generic({m},{k})", rm.motions.generic(m, k, seed=m * 10 + k),
                          (-1, 1)))
    return cases


# ----------------------------------------------------------------------------- tests
class ProfileConversion(unittest.TestCase):
    """profile_from_shape: exact rational B-splines of every sketch curve type."""

    @classmethod
    def setUpClass(cls):
        cls.edges = make_edges()

    def check_edge(self, name):
        edge, on_curve = self.edges[name]
        prof = P.profile_from_shape(edge)
        self.assertEqual(len(prof), 1)
        self.assertTrue(prof.exact, prof.report)
        curve = prof[0]
        size = edge.BoundBox.DiagonalLength
        # 1) every edge.valueAt point lies on the NURBS (nearest point found by Newton)
        a, b = edge.ParameterRange
        worst = 0.0
        for u in np.linspace(a, b, 23):
            p = vec(edge.valueAt(float(u)))
            worst = max(worst, np.linalg.norm(curve.evaluate(nearest_param(curve, p)) - p))
        self.assertLessEqual(worst, 1e-12 * size, f"{name}: edge.valueAt vs NURBS {worst:.3g}")
        # 2) every NURBS point satisfies the analytic equation of the original curve
        us = np.linspace(*curve.domain, 41)
        dev = max(on_curve(p) for p in curve.evaluate(us))
        self.assertLessEqual(dev, 1e-12 * size, f"{name}: off the analytic curve by {dev:.3g}")
        # 3) same ends and same direction as the edge
        self.assertLessEqual(np.linalg.norm(curve.evaluate(curve.domain[0]) -
                                            vec(edge.valueAt(a))), 1e-12 * size)
        self.assertLessEqual(np.linalg.norm(curve.evaluate(curve.domain[1]) -
                                            vec(edge.valueAt(b))), 1e-12 * size)
        mid = nearest_param(curve, vec(edge.valueAt(0.5 * (a + b))))
        self.assertTrue(curve.domain[0] < mid < curve.domain[1])
        # 4) the curve is clamped and non-periodic (full knot vector, end mults degree+1)
        k = np.asarray(curve.knots)
        self.assertTrue(np.all(k[:curve.degree + 1] == k[0]))
        self.assertTrue(np.all(k[-curve.degree - 1:] == k[-1]))
        return curve

    def test_line(self):
        c = self.check_edge("line")
        self.assertEqual((c.degree, len(c.poles)), (1, 2))

    def test_arc(self):
        c = self.check_edge("arc")
        self.assertEqual(c.degree, 2)
        self.assertTrue(c.is_rational)

    def test_big_arc(self):
        self.check_edge("arc_big")

    def test_circle_is_rational_quadratic_not_polynomial(self):
        # MATH.md §2: toBSpline() would give a polynomial degree-13 spline here
        c = self.check_edge("circle")
        self.assertEqual(c.degree, 2)
        self.assertTrue(c.is_rational)
        self.assertEqual(len(c.poles), 7)
        self.assertTrue(np.allclose(c.evaluate(c.domain[0]), c.evaluate(c.domain[1]),
                                    atol=1e-14))

    def test_ellipse(self):
        c = self.check_edge("ellipse")
        self.assertEqual(c.degree, 2)

    def test_arc_of_ellipse(self):
        self.check_edge("arc_of_ellipse")

    def test_parabola_arc(self):
        c = self.check_edge("parabola")
        self.assertEqual((c.degree, len(c.poles)), (2, 3))
        # a parabola is a polynomial curve: all weights equal
        self.assertFalse(c.is_rational)

    def test_hyperbola_arc(self):
        c = self.check_edge("hyperbola")
        self.assertTrue(c.is_rational)

    def test_multiknot_bspline_keeps_its_data(self):
        c = self.check_edge("bspline_multiknot")
        self.assertEqual(list(c.knots), [0] * 4 + [0.4] * 2 + [0.7] + [1.0] * 4)
        self.assertTrue(np.allclose(c.weights, [1, 0.8, 1.3, 1, 0.6, 1.1, 1], rtol=0,
                                    atol=1e-15))

    def test_periodic_bspline_is_clamped(self):
        edge = self.edges["bspline_periodic"][0]
        self.assertTrue(edge.Curve.isPeriodic())
        c = self.check_edge("bspline_periodic")
        self.assertTrue(np.allclose(c.evaluate(c.domain[0]), c.evaluate(c.domain[1]),
                                    atol=1e-13))

    def test_reversed_edge_runs_backwards(self):
        edge = self.edges["arc"][0].copy()
        edge.reverse()
        c = P.profile_from_shape(edge)[0]
        fwd = P.profile_from_shape(self.edges["arc"][0])[0]
        self.assertTrue(np.allclose(c.evaluate(c.domain[0]), fwd.evaluate(fwd.domain[1]),
                                    atol=1e-13))

    def test_offset_curve_is_flagged(self):
        oc = Part.OffsetCurve(Part.Ellipse(V(0, 0, 0), 3, 1), 0.5, V(0, 0, 1))
        edge = oc.toShape(0, 1.5)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            prof = P.profile_from_shape(edge)
        self.assertFalse(prof.exact)
        self.assertTrue(any(issubclass(w.category, P.InexactConversionWarning)
                            for w in caught))
        self.assertIn("OffsetCurve", prof.warnings[0])
        self.assertIn("approximated", prof.warnings[0])
        with self.assertRaises(ValueError) as ctx:
            P.profile_from_shape(edge, strict=True)
        self.assertIn("OffsetCurve", str(ctx.exception))

    def test_wire_edges_in_order(self):
        pts = [V(0, 0, 0), V(2, 0, 0), V(2, 1, 0)]
        arc = Part.Arc(V(2, 1, 0), V(1, 1.6, 0), V(0, 1, 0)).toShape()
        w = Part.Wire([Part.LineSegment(pts[0], pts[1]).toShape(),
                       Part.LineSegment(pts[1], pts[2]).toShape(), arc,
                       Part.LineSegment(V(0, 1, 0), pts[0]).toShape()])
        prof = P.profile_from_shape(w)
        self.assertEqual(len(prof), 4)
        for c1, c2 in zip(prof, prof[1:] + prof[:1]):     # consecutive curves join
            self.assertLessEqual(np.linalg.norm(c1.evaluate(c1.domain[1]) -
                                                c2.evaluate(c2.domain[0])), 1e-12)


class SketchInput(unittest.TestCase):
    """Document objects: global placement, and bad sketches."""

    def setUp(self):
        self.doc = new_doc("RMSketchInput")

    def tearDown(self):
        close_doc(self.doc)

    def test_sketch_in_placed_body(self):
        import Sketcher  # noqa: F401
        body = self.doc.addObject("PartDesign::Body", "Body")
        body.Placement = FreeCAD.Placement(V(10, -3, 2), FreeCAD.Rotation(V(0, 1, 0), 30))
        sk = body.newObject("Sketcher::SketchObject", "Profile")
        sk.MapMode = "Deactivated"
        sk.Placement = FreeCAD.Placement(V(0, 5, 0), FreeCAD.Rotation(V(1, 0, 0), 45))
        sk.addGeometry(Part.Circle(V(1, 1, 0), V(0, 0, 1), 2.0))
        self.doc.recompute()
        prof = P.profile_from_shape(sk)
        self.assertEqual(len(prof), 1)
        # expected: the local circle through body.Placement * sketch.Placement
        full = body.Placement.multiply(sk.Placement)
        center = place_local(full, np.array([[1.0, 1, 0]]))[0]
        normal = place_local(FreeCAD.Placement(V(), full.Rotation), np.array([[0.0, 0, 1]]))[0]
        pts = prof[0].evaluate(np.linspace(*prof[0].domain, 50))
        self.assertTrue(np.allclose(np.linalg.norm(pts - center, axis=1), 2.0, atol=1e-12))
        self.assertTrue(np.allclose((pts - center) @ normal, 0.0, atol=1e-12))
        # and not the sketch's own placement alone (the Body's must count)
        local = place_local(sk.Placement, np.array([[1.0, 1, 0]]))[0]
        self.assertGreater(np.linalg.norm(local - center), 1.0)

    def test_empty_sketch(self):
        sk = self.doc.addObject("Sketcher::SketchObject", "Empty")
        self.doc.recompute()
        with self.assertRaises(ValueError) as ctx:
            P.profile_from_shape(sk)
        msg = str(ctx.exception)
        self.assertIn("'Empty'", msg)
        self.assertIn("empty", msg)
        self.assertIn("draw", msg)

    def test_point_only_sketch(self):
        sk = self.doc.addObject("Sketcher::SketchObject", "Points")
        sk.addGeometry(Part.Point(V(1, 2, 0)))
        sk.addGeometry(Part.Point(V(3, 2, 0)))
        self.doc.recompute()
        with self.assertRaises(ValueError) as ctx:
            P.profile_from_shape(sk)
        msg = str(ctx.exception)
        self.assertIn("2 point(s)", msg)
        self.assertIn("curves", msg)

    def test_empty_shape_and_vertex(self):
        with self.assertRaises(ValueError):
            P.profile_from_shape(Part.Shape())
        with self.assertRaises(ValueError) as ctx:
            P.profile_from_shape(Part.Vertex(V(1, 2, 3)))
        self.assertIn("no edges", str(ctx.exception))

    def test_degenerate_edge(self):
        w = Part.Compound([Part.LineSegment(V(0, 0, 0), V(1, 0, 0)).toShape(),
                           Part.Edge(Part.LineSegment(V(1, 0, 0), V(1, 0, 1e-14)))])
        with self.assertRaises(ValueError) as ctx:
            P.profile_from_shape(w)
        self.assertIn("degenerate", str(ctx.exception))
        self.assertIn("edge 2", str(ctx.exception))

    def test_not_a_shape(self):
        with self.assertRaises(ValueError):
            P.profile_from_shape(42)


class ExactFaces(unittest.TestCase):
    """to_face(rm.sweep(...)) is B(t) . p(v), with the minimal pole count, for all families."""

    def test_every_family_and_profile(self):
        profiles = {name: P.profile_from_shape(e)[0] for name, e in sweep_profiles().items()}
        worst = (0.0, "")
        count = 0
        for mname, M, t_range in motion_cases():
            m = M.order
            for pname, curve in profiles.items():
                with self.subTest(motion=mname, profile=pname):
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")     # straight-line profile
                        S = rm.sweep(M, curve, t_range=t_range)
                    face = P.to_face(S)
                    bs = face.Surface
                    # Folgerung 8 / MATH.md §2: degree m in t, the profile's data in v,
                    # (m + 1) x n poles per t-span (spans joined with multiplicity m)
                    uk, um = bs.getUKnots(), bs.getUMultiplicities()
                    spans = len(uk) - 1
                    self.assertEqual((bs.UDegree, bs.VDegree), (m, curve.degree))
                    self.assertEqual(bs.NbUPoles, m * spans + 1)
                    self.assertEqual(bs.NbVPoles, len(curve.poles))
                    self.assertTrue(all(x == m for x in um[1:-1]), um)
                    self.assertEqual((uk[0], uk[-1]), tuple(float(x) for x in t_range))
                    self.assertTrue(face.isValid())
                    # the exact surface: OCC's value vs eqs. 10-12 applied to OCC's profile
                    pe = P.to_edge(curve).Curve
                    ts = np.linspace(float(t_range[0]), float(t_range[1]), 7)
                    vs = np.linspace(*curve.domain, 7)
                    ref = np.array([[moved_point(M, vec(pe.value(float(v))), t) for v in vs]
                                    for t in ts])
                    got = np.array([[vec(bs.value(float(t), float(v))) for v in vs]
                                    for t in ts])
                    size = np.ptp(ref.reshape(-1, 3), axis=0).max()
                    err = np.abs(got - ref).max() / size
                    # and the package's own route, motion.apply(profile.evaluate(v), t)
                    app = np.array([M.apply(curve.evaluate(vs), t) for t in ts])
                    err = max(err, np.abs(got - app).max() / size)
                    self.assertLessEqual(err, 1e-10, f"{mname}/{pname}: {err:.3g}")
                    if err > worst[0]:
                        worst = (err, f"{mname}/{pname}")
                    count += 1
        print(f"\n  {count} sweeps; worst relative deviation {worst[0]:.2e} ({worst[1]})")
        self.assertGreaterEqual(count, 5 * 30)

    def test_multi_edge_closed_profile_gives_valid_solid(self):
        w = Part.Wire([Part.LineSegment(V(2, 0, 0), V(3, 0, 0)).toShape(),
                       Part.Arc(V(3, 0, 0), V(2.5, 0, 0.5), V(2, 0, 0)).toShape()])
        M = rm.motions.darboux()
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            solid = P.sweep_shape(M, w, t_range=(-0.5, 0.5), mode="solid")
        # a half disc is no straight line: no Folgerung 8 warning for its straight edge
        self.assertFalse([str(x.message) for x in caught if "Folgerung" in str(x.message)])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            surfaces = rm.sweep(M, P.profile_from_shape(w), t_range=(-0.5, 0.5))
        shell = P.to_shape(surfaces, "shell")
        self.assertEqual(shell.ShapeType, "Shell")
        self.assertFalse(shell.isClosed())             # open at both t-ends
        self.assertEqual(solid.ShapeType, "Solid")
        self.assertTrue(solid.isValid())
        self.assertEqual(len(solid.Faces), 4)          # 2 swept faces + 2 caps
        self.assertGreater(solid.Volume, 0)
        # caps: the profile moved by B(t0) and B(t1), i.e. bounded by the moved profile
        # points and of the profile's area (OCC integrates areas to ~1e-5)
        area = Part.Face(w).Area
        planar = [f for f in solid.Faces if f.Surface.TypeId == "Part::GeomPlane"]
        self.assertEqual(len(planar), 2, [f.Surface.TypeId for f in solid.Faces])
        prof = P.profile_from_shape(w)
        for t in (-0.5, 0.5):
            cap = min(planar, key=lambda f: f.distToShape(Part.Vertex(V(*moved_point(
                M, prof[0].evaluate(prof[0].domain[0]), t))))[0])
            for c in prof:
                for v in np.linspace(*c.domain, 5):
                    x = V(*moved_point(M, c.evaluate(v), t))
                    self.assertLessEqual(cap.OuterWire.distToShape(Part.Vertex(x))[0], 1e-9)
            # OCC's Area integrates with a Gauss order set by the pcurve degree (1e-4 for
            # the exact quadratic arc): the area of the cap's boundary by the shoelace formula
            pts = cap.OuterWire.discretize(8000)
            nrm = cap.Surface.Axis
            shoelace = abs(sum(pts[i - 1].cross(pts[i]).dot(nrm) for i in range(len(pts)))) / 2
            self.assertAlmostEqual(shoelace, area, delta=1e-6 * area)

    def test_open_profile_solid_is_refused(self):
        M = rm.motions.darboux()
        S = rm.sweep(M, P.profile_from_shape(sweep_profiles()["arc"]), t_range=(0, 1))
        with self.assertRaises(ValueError) as ctx:
            P.to_shape(S, "solid")
        self.assertIn("mode='shell'", str(ctx.exception))
        with self.assertRaises(ValueError):
            P.to_shape(S, "volume")

    def test_full_darboux_sweep_of_circle_is_closed(self):
        M = rm.motions.darboux()
        circle = P.profile_from_shape(sweep_profiles()["circle"])
        S = rm.sweep(M, circle, full=True)
        shell = P.to_shape(S, "shell")
        self.assertEqual(shell.ShapeType, "Shell")
        self.assertTrue(shell.isClosed())
        self.assertTrue(shell.isValid())
        solid = P.to_shape(S, "solid")
        self.assertTrue(solid.isValid())
        self.assertGreater(solid.Volume, 0)
        # the whole motion is periodic: the iso-curves t = -1 and t = 3 (u) coincide
        bs = P.to_face(S[0]).Surface
        for v in np.linspace(*circle[0].domain, 9):
            self.assertLessEqual((bs.value(-1.0, float(v)) - bs.value(3.0, float(v))).Length,
                                 1e-12)
        # and u = 2 is t = infinity: the limit pose of B(t)
        far = moved_point(M, circle[0].evaluate(1.0), 1e7)
        self.assertLessEqual(np.linalg.norm(vec(bs.value(2.0, 1.0)) - far), 1e-5)


class BadInput(unittest.TestCase):
    def test_straight_profile_sweeps_with_warning(self):
        line = P.profile_from_shape(sweep_profiles()["line"])
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            shape = P.sweep_shape(rm.motions.darboux(), line, t_range=(0, 1))
        self.assertTrue(any("Folgerung 8" in str(w.message) for w in caught),
                        [str(w.message) for w in caught])
        self.assertTrue(shape.isValid())
        self.assertGreater(shape.Area, 0)

    def test_root_of_v0_in_range_is_named(self):
        M = rm.motions.cubic_darboux(root=2)            # v0* = t - 2
        circle = P.profile_from_shape(sweep_profiles()["circle"])
        with self.assertRaises(ValueError) as ctx:
            P.sweep_shape(M, circle, t_range=(0, 3))
        self.assertIn("t = 2", str(ctx.exception))

    def test_bad_ranges(self):
        circle = P.profile_from_shape(sweep_profiles()["circle"])
        M = rm.motions.darboux()
        for bad in [(1, 1), (2, 1), (float("nan"), 1), (0, float("inf"))]:
            with self.subTest(t_range=bad):
                with self.assertRaises(ValueError) as ctx:
                    P.sweep_shape(M, circle, t_range=bad)
                self.assertTrue(str(bad[0])[:3] in str(ctx.exception) or
                                str(bad[1])[:3] in str(ctx.exception), str(ctx.exception))

    def test_nan_data(self):
        with self.assertRaises(ValueError):
            rm.NurbsSurface(1, 1, [0, 0, 1, 1], [0, 0, 1, 1],
                            [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, float("nan")]]])

    def test_no_half_built_object_on_failure(self):
        doc = new_doc("RMHalfBuilt")
        try:
            n = len(doc.Objects)
            with self.assertRaises(ValueError):
                P.sweep_shape(rm.motions.darboux(), Part.Shape(), t_range=(0, 1))
            self.assertEqual(len(doc.Objects), n)
        finally:
            close_doc(doc)


class StepRoundTrip(unittest.TestCase):
    def test_step_keeps_poles_and_weights(self):
        M = rm.motions.twin_crank()
        ell = P.profile_from_shape(sweep_profiles()["ellipse"])
        S = rm.sweep(M, ell, t_range=(-1, 1))[0]
        with tempfile.TemporaryDirectory() as tmp:
            path = P.write_step(P.to_face(S), os.path.join(tmp, "sweep.step"))
            back = P.surfaces_from_shape(P.read_step(path))
        self.assertEqual(len(back), 1)
        B = back[0]
        self.assertEqual((B.degree_u, B.degree_v), (S.degree_u, S.degree_v))
        self.assertEqual(B.poles.shape, S.poles.shape)
        # OCC writes STEP reals with 13 significant digits (checked on 0.20.2)
        scale = np.abs(S.poles).max()
        self.assertLessEqual(np.abs(B.poles - S.poles).max(), 1e-12 * scale)
        self.assertLessEqual(np.abs(B.weights / S.weights - 1).max(), 1e-12)
        self.assertLessEqual(np.abs(np.asarray(B.knots_u) - S.knots_u).max(), 1e-12)
        self.assertLessEqual(np.abs(np.asarray(B.knots_v) - S.knots_v).max(), 1e-12)

    def test_closed_surface_survives_periodic_reading(self):
        # OCC's STEP reader makes closed B-spline surfaces periodic; reading back clamps
        S = rm.sweep(rm.motions.darboux(), P.profile_from_shape(sweep_profiles()["circle"]),
                     full=True)[0]
        with tempfile.TemporaryDirectory() as tmp:
            path = P.write_step([S], os.path.join(tmp, "closed.step"))
            back = P.surfaces_from_shape(P.read_step(path))[0]
        us, vs = np.meshgrid(np.linspace(-1, 3, 9), np.linspace(*S.domain[1], 9))
        self.assertLessEqual(np.abs(back.evaluate(us, vs) - S.evaluate(us, vs)).max(),
                             1e-10 * np.abs(S.poles).max())

    def test_read_missing_file(self):
        with self.assertRaises(FileNotFoundError):
            P.read_step("/nonexistent/sweep.step")


if __name__ == "__main__":
    unittest.main()
