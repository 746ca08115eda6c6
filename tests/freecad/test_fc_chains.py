"""FreeCAD tests of the ChainEnvelope and Evolutoid objects (issue 5, MATH.md §4).

Run: ``freecadcmd -P tests/freecad -t test_fc_chains -M .`` (from the repository root).

The drawn edges are checked by routes independent of RationalMotion.chains:
the envelope as the Richardson limit of the intersections T(phi - h) ^ T(phi + h)
of the lines written here from the link vectors; the astroid's evolute as the
astroid scaled by 2 and turned by 45 degrees; the ellipse's evolute as the Lamé
curve (a x)^(2/3) + (b y)^(2/3) = (a^2 - b^2)^(2/3), by the distance of the drawn
points to its parametrization; the iterated evolutoids of an edge against the
exact chain evolutoids and against the support-function formula (sympy).
"""
import doctest
import math
import os
import shutil
import sys
import tempfile
import unittest
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
TESTS = os.path.dirname(HERE)
if TESTS not in sys.path:
    sys.path.insert(0, TESTS)

import numpy as np                                                   # noqa: E402

import FreeCAD                                                       # noqa: E402
import Part                                                          # noqa: E402

from RationalMotion import chains as ch                              # noqa: E402
from RationalMotion.app import chain_objects as co                   # noqa: E402
from helpers import richardson_envelope                              # noqa: E402

V = FreeCAD.Vector
TOL = 1e-9                 # relative to the size of the curve


# ---------------------------------------------------------------------------
# independent routes (richardson_envelope, from line_T and intersect: tests/helpers.py)
def golden_min(f, a, b, steps=70):
    """min of f on [a, b] by golden-section search (f unimodal there)."""
    g = (math.sqrt(5) - 1) / 2
    x1, x2 = b - g * (b - a), a + g * (b - a)
    f1, f2 = f(x1), f(x2)
    for _ in range(steps):
        if f1 < f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - g * (b - a)
            f1 = f(x1)
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + g * (b - a)
            f2 = f(x2)
    return min(f1, f2, f(a), f(b))


def lame_distance(points, a, b):
    """Distance of points (N, 2) to the evolute (c/a cos^3 t, -c/b sin^3 t) of the ellipse."""
    c = a * a - b * b
    ts = np.linspace(0, 2 * math.pi, 4001)
    ref = np.stack([c / a * np.cos(ts) ** 3, -c / b * np.sin(ts) ** 3], axis=-1)
    out = []
    for p in points:
        i = int(np.argmin(np.hypot(*(ref - p).T)))

        def f(t):
            return math.hypot(c / a * math.cos(t) ** 3 - p[0], -c / b * math.sin(t) ** 3 - p[1])
        out.append(golden_min(f, ts[max(i - 1, 0)], ts[min(i + 1, len(ts) - 1)]))
    return np.array(out)


def edge_points(edge, n=100):
    """n points of the edge, uniform in its parameter (world coordinates), list of Vectors.

    (Edge.discretize spaces by arc length and is slow at the cusps of high-degree splines.)
    """
    u0, u1 = edge.ParameterRange
    return [edge.valueAt(float(u)) for u in np.linspace(u0, u1, n)]


def edge_array(obj, n=100):
    return np.array([tuple(v) for v in edge_points(obj.Shape.Edges[0], n)])


def exact_error(obj, K, phi, rng=None):
    """max |edge(u(phi)) - P K(phi)|: the exact edge at the parameters of the angles phi."""
    u = K.curve_parameter(phi, rng)
    c = obj.Shape.Edges[0].Curve                     # carries the object's placement
    got = np.array([tuple(c.value(float(x))) for x in u])
    P = obj.Placement
    ref = np.array([tuple(P.multVec(V(float(x), float(y), 0.0))) for x, y in K.envelope(phi)])
    return float(np.abs(got - ref).max()), size_of(ref[:, :2])


def local_points(obj, n=400):
    """Points of the object's edge in the plane of its Placement (z = 0), (N, 2)."""
    inv = obj.Placement.inverse()
    pts = [inv.multVec(v) for v in edge_points(obj.Shape.Edges[0], n)]
    z = max(abs(v.z) for v in pts)
    assert z < 1e-9 * max(1.0, obj.Shape.BoundBox.DiagonalLength), z
    return np.array([[v.x, v.y] for v in pts])


def same_placement(a, b, tol=1e-14):
    ma, mb = a.toMatrix(), b.toMatrix()
    return all(abs(x - y) <= tol for x, y in zip(ma.A, mb.A))


def size_of(pts):
    return float(np.hypot(*np.ptp(pts, axis=0)))


def distances_to_edge(points, edge, dense=2000, candidates=6):
    """Distance of each point (x, y) (or (x, y, z)) to the edge.

    The ``candidates`` nearest local minima among ``dense`` samples are refined by
    a golden-section search between their neighbours (BRepExtrema's distToShape
    misses the minimum on some high-degree rational B-splines)."""
    c = edge.Curve
    u0, u1 = edge.ParameterRange
    us = np.linspace(u0, u1, dense)
    S = np.array([tuple(c.value(float(u))) for u in us])
    out = []
    for p in points:
        q = np.array([float(p[0]), float(p[1]), float(p[2]) if len(p) > 2 else 0.0])
        d = np.linalg.norm(S - q, axis=1)
        dm, dp = np.roll(d, 1), np.roll(d, -1)
        dm[0], dp[-1] = np.inf, np.inf
        minima = np.nonzero((d <= dm) & (d <= dp))[0]

        def f(u):
            return float(np.linalg.norm(np.array(tuple(c.value(float(u)))) - q))
        out.append(min([float(d.min())] + [
            golden_min(f, us[max(i - 1, 0)], us[min(i + 1, dense - 1)])
            for i in minima[np.argsort(d[minima])][:candidates]]))
    return np.array(out)


def max_distance_to_edge(points, edge):
    return float(distances_to_edge(points, edge).max())


CONVEX = [(0.2, -1, 0.3), (0.05, 3, 1.0)]        # h = 1 + ...: a convex oval, no cusps


class ChainObjects(unittest.TestCase):
    def setUp(self):
        self.doc = FreeCAD.newDocument("ChainTest")
        self.tmp = tempfile.mkdtemp(prefix="rm_chains_")

    def tearDown(self):
        for d in list(FreeCAD.listDocuments().values()):
            if d.Name.startswith("ChainTest") or d.FileName.startswith(self.tmp):
                FreeCAD.closeDocument(d.Name)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def assertOK(self, obj):
        self.assertEqual(obj.Status, "OK", obj.Status)
        self.assertFalse(obj.Shape.isNull())
        self.assertTrue(obj.Shape.isValid())
        self.assertNotIn("Invalid", obj.State)

    def assertInvalid(self, obj, *words):
        self.assertTrue(obj.Status.startswith("Invalid: "), obj.Status)
        for w in words:
            self.assertIn(w, obj.Status)
        self.assertNotIn("Invalid", obj.State)      # execute returned: nothing escaped

    # -- text ---------------------------------------------------------------------------
    def test_docstring_examples(self):
        from RationalMotion.app import chain_links, evolutoid_fit
        attempted = 0
        for mod in (co, chain_links, evolutoid_fit):
            res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS)
            self.assertEqual(res.failed, 0, mod.__name__)
            attempted += res.attempted
        self.assertGreater(attempted, 12)

    def test_split_modules_keep_the_old_names(self):
        """Saved files name RationalMotion.app.chain_objects.<Proxy>; helpers stay importable."""
        from RationalMotion.app import chain_links, evolutoid_fit
        for name in ("ChainEnvelopeProxy", "EvolutoidProxy"):
            self.assertEqual(getattr(co, name).__module__, "RationalMotion.app.chain_objects")
        for name in co.__all__:
            self.assertTrue(hasattr(co, name), name)
        self.assertIs(co.parse_links, chain_links.parse_links)
        self.assertIs(co.fit_evolutoid, evolutoid_fit.fit_evolutoid)
        for name in ("Chain", "Polodes", "similarity", "similar_evolutoids", "PlanarCurve"):
            self.assertTrue(hasattr(ch, name), name)

    def test_link_text_round_trip_is_exact(self):
        links = [(1, -1, 0), (Fraction(3, 2), Fraction(1, 3), math.pi / 2),
                 (0.25, 0.5, 1.0), (2, 3, -math.pi), (0.7, Fraction(-7, 5), 0.1234)]
        lines = co.format_links(links)
        self.assertEqual(lines[0], "1, -1, 0")
        self.assertEqual(lines[1], "3/2, 1/3, 90")
        self.assertEqual(lines[2], "0.25, 1/2, 1.0 rad")
        back = co.parse_links(lines)
        for (r0, w0, d0), (r1, w1, d1) in zip(links, back):
            self.assertEqual((r0, float(w0), float(d0)), (r1, float(w1), d1))
        self.assertIsInstance(back[1][1], Fraction)          # rates stay exact
        self.assertEqual(co.parse_link("1, 2, 45 deg")[2], math.radians(45))
        self.assertEqual(co.parse_link("1, 2, 0.5rad")[2], 0.5)
        self.assertEqual(co.parse_links("1, -1, 0\n# comment\n\n2, 3, 0 # arm"),
                         [(1, -1, 0.0), (2, 3, 0.0)])

    # -- the envelope -------------------------------------------------------------------------
    def test_astroid_object(self):
        obj = co.make_chain_envelope(self.doc, [(1, -1, 0)])
        self.assertOK(obj)
        self.assertEqual(list(obj.Links), ["1, -1, 0"])
        self.assertEqual((obj.Degree, obj.Period), (6, 360.0))
        edges = obj.Shape.Edges
        self.assertEqual(len(edges), 1)
        c = edges[0].Curve
        self.assertEqual((c.TypeId, c.Degree, c.isRational()), ("Part::GeomBSplineCurve", 6,
                                                                True))
        self.assertTrue(edges[0].isClosed())
        pts = local_points(obj)
        lhs = np.abs(pts[:, 0]) ** (2 / 3) + np.abs(pts[:, 1]) ** (2 / 3)
        self.assertLess(np.abs(lhs - 2 ** (2 / 3)).max(), 1e-9)
        self.assertIn("point evolutoids", "\n".join(obj.SimilarEvolutoids))
        point = [t for t in obj.SimilarEvolutoids if t.startswith("point evolutoids")][0]
        got = sorted(b.imag for b in co.parse_angles(point))                 # +-(i/2) log 3
        self.assertLess(max(abs(g - w) for g, w in zip(got, [-0.5 * math.log(3),
                                                           0.5 * math.log(3)])), 1e-14)

    def test_edge_is_the_limit_of_neighbouring_lines(self):
        cases = [([(1, -1, 0)], 0.0, None, None),
                 ([(1, Fraction(4, 3), 0)], 0.0, None, None),
                 ([(Fraction(3, 2), Fraction(1, 2), 0), (1, 3, 0)], 1 / 3, None, None),
                 ([(0.8, Fraction(-2, 3), 0.4), (0.5, Fraction(5, 3), 2.0)], 0.25,
                  None, FreeCAD.Placement(V(1, -2, 0.5), FreeCAD.Rotation(V(1, 2, 3), 40))),
                 ([(1, -1, 0.3), (0.3, 2.5, 1.0)], 0.5, (-1.0, 2.5), None),
                 ([(1, 3, 0)], 0.0, (3.0, 4.5), FreeCAD.Placement(V(0, 0, 2),
                                                                   FreeCAD.Rotation(V(0, 1, 0),
                                                                                    90)))]
        for links, offset, rng, pl in cases:
            with self.subTest(links=links, offset=offset, rng=rng):
                obj = co.make_chain_envelope(self.doc, links, offset, phi_range=rng,
                                             placement=pl)
                self.assertOK(obj)
                chain = ch.Chain(links, offset)
                period = chain.period
                phi = np.linspace(0, period, 97)[:-1] if rng is None else \
                    np.linspace(rng[0], rng[1], 41)
                ref = richardson_envelope(links, offset, phi)
                size = float(np.ptp(np.stack([ref.real, ref.imag]), axis=1).max())
                u = chain.curve_parameter(phi, rng)
                P = obj.Placement
                bc = obj.Shape.Edges[0].Curve
                # Edge.Curve carries the object's placement: world = P * local
                got = np.array([tuple(bc.value(float(x))) for x in u])
                world_ref = np.array([tuple(P.multVec(V(float(z.real), float(z.imag), 0)))
                                      for z in ref])
                err = np.abs(got - world_ref).max()
                self.assertLess(err, TOL * size, f"{links}: {err:.3g}")
                if rng is not None:
                    e = obj.Shape.Edges[0]
                    for end, p in ((e.Vertexes[0].Point, world_ref[0]),
                                   (e.Vertexes[-1].Point, world_ref[-1])):
                        self.assertLess((end - V(*p)).Length, TOL * size)

    # -- exact evolutoids ------------------------------------------------------------------------
    def test_astroid_evolute_is_the_astroid_twice_as_large_turned_45_degrees(self):
        env = co.make_chain_envelope(self.doc, [(1, -1, 0)])
        ev = co.make_evolutoid(self.doc, env, math.pi / 2)
        self.assertOK(ev)
        self.assertTrue(ev.Exact)
        self.assertEqual(ev.Degree, 6)
        self.assertIn("exact", ev.Note)
        self.assertAlmostEqual(ev.Beta.Value, 90.0)
        pts = local_points(ev)
        back = pts @ np.array([[math.cos(-math.pi / 4), math.sin(-math.pi / 4)],
                               [-math.sin(-math.pi / 4), math.cos(-math.pi / 4)]]) / 2
        lhs = np.abs(back[:, 0]) ** (2 / 3) + np.abs(back[:, 1]) ** (2 / 3)
        self.assertLess(np.abs(lhs - 2 ** (2 / 3)).max(), 1e-9)
        # the four cusps 4 e^{i(45 + 90 k) deg} lie on the edge
        edge = ev.Shape.Edges[0]
        cusps = [4 * np.exp(1j * math.radians(45 + 90 * k)) for k in range(4)]
        self.assertLess(max_distance_to_edge([(z.real, z.imag) for z in cusps], edge), 1e-9)

    def test_evolutoid_of_a_placed_arc_and_of_an_evolutoid(self):
        pl = FreeCAD.Placement(V(3, 1, -1), FreeCAD.Rotation(V(1, 0, 1), 25))
        links = [(1, Fraction(-1, 2), 0.2), (0.3, 2, 1.0)]
        env = co.make_chain_envelope(self.doc, links, 0.2, phi_range=(0.5, 3.0), placement=pl)
        b1, b2 = 0.7, -1.2
        ev1 = co.make_evolutoid(self.doc, env, b1)
        ev2 = co.make_evolutoid(self.doc, ev1, b2, iterations=2)
        for ev, betas in ((ev1, [b1]), (ev2, [b1, b2, b2])):
            self.assertOK(ev)
            self.assertTrue(ev.Exact)
            self.assertTrue(same_placement(ev.Placement, pl))
            K = ch.iterated_evolutoid(ch.Chain(links, 0.2), betas)
            B = sum(betas)
            phi = np.linspace(0.5, 3.0, 41) + B
            err, size = exact_error(ev, K, phi, (0.5 + B, 3.0 + B))
            self.assertLess(err, TOL * size)
            edge = ev.Shape.Edges[0]
            world = [pl.multVec(V(x, y, 0)) for x, y in K.envelope(phi)]
            # the arc's ends are K at phi0 + B and phi1 + B
            self.assertLess((edge.Vertexes[0].Point - world[0]).Length, TOL * size)
            self.assertLess((edge.Vertexes[-1].Point - world[-1]).Length, TOL * size)
        self.assertEqual(ev2.Proxy.chain(ev2).links,
                         ch.iterated_evolutoid(ch.Chain(links, 0.2), [b1, b2, b2]).links)

    # -- complex angle sets: similar and point evolutoids ----------------------------------
    def test_astroid_point_evolutoid_draws_a_point(self):
        """The pair +-(i/2) log 3 (paper §2, q = 1/2) makes K_{b1,b2} of the astroid a point:
        by the text of SimilarEvolutoids and by the numbers; the point is the astroid's centre
        (h = sin(-2 phi) times m(b, -2) m(-b, -2) = 0, no frequency +-1 to translate it)."""
        env = co.make_chain_envelope(self.doc, [(1, -1, 0)],
                                     placement=FreeCAD.Placement(V(1, 2, 3), FreeCAD.Rotation()))
        line = [t for t in env.SimilarEvolutoids if t.startswith("point evolutoids")][0]
        b = 0.5j * math.log(3)
        for angles in (line, [b, -b], "0.5493061443340549i, -0.5493061443340549i rad"):
            ev = co.make_evolutoid(self.doc, env, angles=angles)
            self.assertOK(ev)
            self.assertTrue(ev.Exact)
            self.assertEqual((len(ev.Shape.Vertexes), len(ev.Shape.Edges)), (1, 0), ev.Note)
            self.assertLess(ev.Shape.Vertexes[0].Point.distanceToPoint(V(1, 2, 3)), 1e-12)
            self.assertIn("single point", ev.Note)

    def test_similar_evolutoid_angle_set_draws_a_similar_curve(self):
        """The c = 1 line of SimilarEvolutoids (conjugate pairs) gives a real exact curve whose
        length is |S| times the envelope's (Part's length, not the chain's)."""
        env = co.make_chain_envelope(self.doc, [(1, -1, 0), (0.4, 4, 1.0)])
        self.assertOK(env)
        line = [t for t in env.SimilarEvolutoids if t.startswith("c = 1")][0]
        res = ch.similar_evolutoids(co.core_chain(env)[0], 1.0)
        self.assertTrue(any(abs(b.imag) > 1e-3 for b in res.betas))          # complex angles
        ev = co.make_evolutoid(self.doc, env, angles=line)
        self.assertOK(ev)
        self.assertTrue(ev.Exact)
        self.assertEqual(len(ev.Shape.Edges), 1)
        ratio = ev.Shape.Edges[0].Length / env.Shape.Edges[0].Length
        self.assertAlmostEqual(ratio, abs(res.S), delta=1e-7 * abs(res.S))
        # an Evolutoid of it with the conjugate-free angle 90 deg still composes
        ev2 = co.make_evolutoid(self.doc, ev, math.pi / 2)
        self.assertOK(ev2)
        # one angle of a pair alone is no real curve: refused with the reason
        ev.Angles = co.format_angle(res.betas[[abs(b.imag) > 1e-3 for b in res.betas].index(True)])
        self.doc.recompute()
        self.assertInvalid(ev, "conjugat")
        # complex angles on an edge: refused, the edge has no exact evolutoid
        circle = self.doc.addObject("Part::Feature", "C")
        circle.Shape = Part.makeCircle(2.0)
        ev3 = co.make_evolutoid(self.doc, circle, angles="0.3i, -0.3i")
        self.assertInvalid(ev3, "ChainEnvelope source")
        ev4 = co.make_evolutoid(self.doc, env, angles="0.3q")
        self.assertInvalid(ev4, "Angles", "no number")

    def test_evolute_of_a_circle_is_its_centre(self):
        env = co.make_chain_envelope(self.doc, [(1, 0, 0)], offset=2)    # circle r=2 about 1
        self.assertOK(env)
        ev = co.make_evolutoid(self.doc, env, math.pi / 2)
        self.assertOK(ev)
        self.assertEqual(len(ev.Shape.Vertexes), 1)
        self.assertEqual(len(ev.Shape.Edges), 0)
        self.assertLess((ev.Shape.Vertexes[0].Point - V(1, 0, 0)).Length, 1e-12)
        self.assertIn("single point", ev.Note)
        circle = self.doc.addObject("Part::Circle", "Circle")
        circle.Radius = 2
        self.doc.recompute()
        ev2 = co.make_evolutoid(self.doc, circle, math.pi / 2)
        self.assertOK(ev2)
        self.assertLess(ev2.Shape.Vertexes[0].Point.Length, 1e-9)

    # -- approximated evolutoids of edges ---------------------------------------------------------
    def test_ellipse_evolute_is_the_lame_curve(self):
        a, b = 3.0, 2.0
        pl = FreeCAD.Placement(V(1, 2, 3), FreeCAD.Rotation(V(1, 1, 0), 30))
        for placement in (FreeCAD.Placement(), pl):
            with self.subTest(placement=placement):
                el = self.doc.addObject("Part::Ellipse", "Ellipse")
                el.MajorRadius, el.MinorRadius = a, b
                el.Placement = placement
                self.doc.recompute()
                ev = co.make_evolutoid(self.doc, el, math.pi / 2)
                self.assertOK(ev)
                self.assertFalse(ev.Exact)
                self.assertIn("approximated", ev.Note)
                self.assertIn("tolerance 1e-09", ev.Note)
                self.assertGreater(ev.Samples, 100)
                # in the ellipse's own frame the points lie on the Lame curve
                inv = placement.inverse()
                pts = np.array([[q.x, q.y, q.z] for q in
                                (inv.multVec(v) for v in edge_points(ev.Shape.Edges[0], 300))])
                self.assertLess(np.abs(pts[:, 2]).max(), 1e-9)
                c = a * a - b * b
                size = 2 * math.hypot(c / a, c / b)
                self.assertLess(ev.Deviation, ev.Tolerance * size)
                dist = lame_distance(pts[:, :2], a, b)
                self.assertLess(dist.max(), 1e-8 * size)
                F = (a * np.abs(pts[:, 0])) ** (2 / 3) + (b * np.abs(pts[:, 1])) ** (2 / 3)
                self.assertLess(np.abs(F - c ** (2 / 3)).max(), 1e-6)
                cusps = [(c / a, 0), (-c / a, 0), (0, c / b), (0, -c / b)]
                world = [tuple(placement.multVec(V(x, y, 0))) for x, y in cusps]
                d = distances_to_edge(world, ev.Shape.Edges[0])
                self.assertLess(d.max(), 1e-8 * size)

    def test_iterated_evolutoids_of_an_edge_match_the_exact_ones(self):
        env = co.make_chain_envelope(self.doc, CONVEX, offset=1)
        copy = self.doc.addObject("Part::Feature", "Copy")        # the same curve, as an edge
        copy.Shape = env.Shape.copy()
        self.doc.recompute()
        beta = 1.1
        for n in (1, 2, 3):
            with self.subTest(n=n):
                exact = co.make_evolutoid(self.doc, env, beta, iterations=n)
                approx = co.make_evolutoid(self.doc, copy, beta, iterations=n)
                self.assertOK(exact)
                self.assertOK(approx)
                self.assertTrue(exact.Exact)
                self.assertFalse(approx.Exact)
                K = ch.iterated_evolutoid(ch.Chain(CONVEX, 1), [beta] * n)
                phi = np.linspace(0, 2 * math.pi, 121)
                err, size = exact_error(exact, K, phi + n * beta)
                self.assertLess(err, TOL * size)
                # the copy keeps the envelope's parameter u(phi); the evolutoid keeps it too
                u = ch.Chain(CONVEX, 1).curve_parameter(phi)
                c = approx.Shape.Edges[0].Curve
                got = np.array([tuple(c.value(float(x)))[:2] for x in u])
                err = float(np.abs(got - K.envelope(phi + n * beta)).max())
                self.assertLess(err, 1e-8 * size, f"n = {n}: {err:.3g}")
                self.assertLessEqual(approx.Deviation, approx.Tolerance * size * 1.01)

    def test_jets_against_the_core_and_the_support_function(self):
        """n = 1 against chains.evolutoid (finite differences); n = 3 against sympy."""
        import sympy as sp
        from RationalMotion.app import part
        a, b = 3, 2
        curve, _ = part.curve_from_edge(Part.Ellipse(V(0, 0, 0), a, b).toShape())
        num = ch.evolutoid(curve, 0.8)
        phi = sp.symbols("phi", real=True)
        h = -sp.sqrt(a ** 2 * sp.sin(phi) ** 2 + b ** 2 * sp.cos(phi) ** 2)
        H = h
        for _ in range(3):
            H = sp.cos(0.8) * H + sp.sin(0.8) * sp.diff(H, phi)
        fH, fd = sp.lambdify(phi, H), sp.lambdify(phi, sp.diff(H, phi))
        for span in co._spans(curve):
            t = np.linspace(curve.knots[span], curve.knots[span + 1], 13)[1:-1]
            p1, _, _ = co.jet_evolutoid(curve, [0.8], t, span)
            self.assertLess(np.abs(p1 - num(t)).max(), 1e-8)
            p3, _, _ = co.jet_evolutoid(curve, [0.8] * 3, t, span)
            _, tan, _ = co.jet_evolutoid(curve, [0.0], t, span)
            ang = np.arctan2(tan[:, 1], tan[:, 0])
            z = (1j * fH(ang) - fd(ang)) * np.exp(1j * (ang + 3 * 0.8))
            self.assertLess(np.abs(p3 - np.stack([z.real, z.imag], -1)).max(), 1e-11)

    def test_evolutoid_of_an_approximated_evolutoid_is_computed_from_the_base(self):
        el = self.doc.addObject("Part::Ellipse", "Ellipse")
        el.MajorRadius, el.MinorRadius = 3, 2
        self.doc.recompute()
        ev1 = co.make_evolutoid(self.doc, el, math.pi / 2)
        ev11 = co.make_evolutoid(self.doc, ev1, math.pi / 2)
        ev2 = co.make_evolutoid(self.doc, el, math.pi / 2, iterations=2)
        self.assertOK(ev11)
        self.assertIn("2 step(s)", ev11.Note)
        pts = local_points(ev2, 200)
        self.assertLess(max_distance_to_edge(pts, ev11.Shape.Edges[0]), 1e-12 * size_of(pts))

    def test_picked_edge_of_a_compound(self):
        a = Part.Ellipse(V(0, 0, 0), 3, 2).toShape()
        c = Part.Circle(V(10, 0, 0), V(0, 0, 1), 1).toShape()
        comp = self.doc.addObject("Part::Feature", "Two")
        comp.Shape = Part.Compound([a, c])
        self.doc.recompute()
        ev = co.make_evolutoid(self.doc, comp, math.pi / 2)
        self.assertInvalid(ev, "2 edges", "Edge1")
        self.assertTrue(ev.Shape.isNull())                  # nothing half-built
        ev.Source = (comp, ["Edge2"])
        self.doc.recompute()
        self.assertOK(ev)
        self.assertLess((ev.Shape.Vertexes[0].Point - V(10, 0, 0)).Length, 1e-9)
        ev3 = co.make_evolutoid(self.doc, (comp, "Edge1"), math.pi / 2)
        self.assertOK(ev3)

    # -- the objects follow their inputs ---------------------------------------------------------
    def test_recompute_follows_links_beta_and_placement(self):
        env = co.make_chain_envelope(self.doc, [(1, -1, 0)])
        ev = co.make_evolutoid(self.doc, env, math.pi / 2)
        env.Links = ["1, 3, 0", "0.2, -1/2, 30"]
        self.doc.recompute()
        self.assertOK(env)
        self.assertOK(ev)
        chain = ch.Chain([(1, 3, 0), (0.2, Fraction(-1, 2), math.radians(30))])
        self.assertEqual(env.Degree, chain.degree)
        self.assertEqual(env.Period, 720.0)
        phi = np.linspace(0, 4 * math.pi, 101)
        for obj, K, psi in ((env, chain, phi), (ev, chain.evolutoid(math.pi / 2),
                                                phi + math.pi / 2)):
            err, size = exact_error(obj, K, psi)
            self.assertLess(err, TOL * size)
        ev.Beta = 30
        ev.Iterations = 2
        self.doc.recompute()
        self.assertOK(ev)
        err, size = exact_error(ev, ch.iterated_evolutoid(chain, [math.pi / 6] * 2),
                                phi + math.pi / 3)
        self.assertLess(err, TOL * size)
        env.Placement = FreeCAD.Placement(V(5, 0, 0), FreeCAD.Rotation(V(0, 0, 1), 10))
        self.doc.recompute()
        self.assertTrue(same_placement(ev.Placement, env.Placement))
        env.WholeCurve, env.PhiStart, env.PhiEnd = False, -30.0, 200.0
        self.doc.recompute()
        self.assertOK(env)
        self.assertFalse(env.Shape.Edges[0].isClosed())
        # an approximated one follows its edge
        el = self.doc.addObject("Part::Ellipse", "Ellipse")
        el.MajorRadius, el.MinorRadius = 3, 2
        self.doc.recompute()
        ev2 = co.make_evolutoid(self.doc, el, math.pi / 2)
        el.MajorRadius = 4
        self.doc.recompute()
        self.assertOK(ev2)
        self.assertLess(lame_distance(local_points(ev2, 100), 4, 2).max(), 1e-7)

    # -- persistence, undo -------------------------------------------------------------------------
    def test_save_close_reopen(self):
        env = co.make_chain_envelope(self.doc, [(1, -1, 0), (0.25, Fraction(7, 3), 0.5)], 0.1)
        ev = co.make_evolutoid(self.doc, env, 1.0, iterations=2)
        el = self.doc.addObject("Part::Ellipse", "Ellipse")
        el.MajorRadius, el.MinorRadius = 3, 2
        self.doc.recompute()
        ev2 = co.make_evolutoid(self.doc, el, math.pi / 2)
        before = {o.Name: edge_array(o)
                  for o in (env, ev, ev2)}
        props = (list(env.Links), env.Degree, list(env.SimilarEvolutoids), ev.Note, ev2.Note)
        path = os.path.join(self.tmp, "chains.FCStd")
        self.doc.saveAs(path)
        FreeCAD.closeDocument(self.doc.Name)
        doc = FreeCAD.openDocument(path)
        env, ev, ev2 = (doc.getObject(n) for n in ("ChainEnvelope", "Evolutoid", "Evolutoid001"))
        self.assertEqual(env.Proxy.__class__.__name__, "ChainEnvelopeProxy")
        self.assertEqual(ev.Proxy.__class__.__name__, "EvolutoidProxy")
        self.assertEqual(props, (list(env.Links), env.Degree, list(env.SimilarEvolutoids),
                                 ev.Note, ev2.Note))
        for o in (env, ev, ev2):
            got = edge_array(o)
            np.testing.assert_allclose(got, before[o.Name], rtol=0, atol=1e-12)
        for o in (env, ev, ev2):
            o.touch()
        doc.recompute()
        for o in (env, ev, ev2):
            self.assertOK(o)
            got = edge_array(o)
            np.testing.assert_allclose(got, before[o.Name], rtol=0, atol=1e-12)
        env.Links = ["1, -1, 0"]                 # the restored proxies still work
        doc.recompute()
        self.assertEqual(env.Degree, 6)
        self.assertOK(ev)
        FreeCAD.closeDocument(doc.Name)

    def test_old_file_gains_new_properties(self):
        env = co.make_chain_envelope(self.doc, [(1, -1, 0)])
        ev = co.make_evolutoid(self.doc, env, math.pi / 2)
        env.removeProperty("SimilarEvolutoids")
        ev.removeProperty("Tolerance")
        ev.removeProperty("Angles")
        path = os.path.join(self.tmp, "old.FCStd")
        self.doc.saveAs(path)
        FreeCAD.closeDocument(self.doc.Name)
        doc = FreeCAD.openDocument(path)
        env, ev = doc.getObject("ChainEnvelope"), doc.getObject("Evolutoid")
        self.assertEqual(ev.Tolerance, co.DEFAULT_TOLERANCE)
        self.assertEqual(ev.Angles, "")                    # empty: Beta, Iterations as before
        self.assertIn("SimilarEvolutoids", env.PropertiesList)
        env.touch()
        doc.recompute()
        self.assertOK(env)
        self.assertOK(ev)
        self.assertTrue(env.SimilarEvolutoids)
        FreeCAD.closeDocument(doc.Name)

    def test_undo_redo(self):
        self.doc.UndoMode = 1
        n_undo = self.doc.UndoCount
        env = co.make_chain_envelope(self.doc, [(1, -1, 0)])
        ev = co.make_evolutoid(self.doc, env, math.pi / 2)
        names = (env.Name, ev.Name)
        self.assertEqual(self.doc.UndoCount, n_undo + 2)
        self.assertEqual(self.doc.UndoNames[:2], ["Create evolutoid", "Create chain envelope"])
        self.doc.openTransaction("Edit links")
        env.Links = ["1, 4/3, 0"]
        self.doc.commitTransaction()
        self.doc.recompute()
        self.assertEqual(env.Degree, 4)             # a cardioid
        self.doc.undo()
        self.doc.recompute()
        self.assertEqual(list(env.Links), ["1, -1, 0"])
        self.assertEqual(env.Degree, 6)
        self.doc.undo()
        self.assertIsNone(self.doc.getObject(names[1]))
        self.doc.undo()
        self.assertIsNone(self.doc.getObject(names[0]))
        self.doc.redo()
        self.doc.redo()
        env, ev = (self.doc.getObject(n) for n in names)
        self.doc.recompute()
        self.assertOK(env)
        self.assertOK(ev)
        self.assertTrue(ev.Exact)

    # -- bad input -----------------------------------------------------------------------------
    def test_bad_links_mark_the_envelope_invalid_and_keep_its_shape(self):
        env = co.make_chain_envelope(self.doc, [(1, -1, 0)])
        ev = co.make_evolutoid(self.doc, env, math.pi / 2)
        good = edge_array(env, 50).tolist()
        good_ev = edge_array(ev, 50).tolist()
        cases = [([], ["empty", "at least one link"]),
                 (["1, inf, 0"], ["rigid link", "link 1"]),
                 (["1, -1, 0", "1, -inf, 0"], ["rigid link", "link 2"]),
                 (["1, 0.1234567891, 0"], ["not rational", "fraction"]),
                 (["1, nan, 0"], ["NaN"]),
                 (["nan, -1, 0"], ["NaN", "length"]),
                 (["1, -1, nan"], ["NaN", "phase"]),
                 (["1, -1"], ["three"]),
                 (["1, x, 0"], ["rate", "could not read"]),
                 (["1, , 0"], ["rate", "empty"]),
                 (["1, 1/0, 0"], ["divides by zero"]),
                 (["1, 0, 0"], ["single point"]),
                 (["1, 999/1000, 0"], ["degree 2002", "highest B-spline degree"])]
        for links, words in cases:
            with self.subTest(links=links):
                env.Links = links
                self.doc.recompute()
                self.assertInvalid(env, *words)
                self.assertIn("keeping the previous shape", env.Status)
                self.assertEqual(edge_array(env, 50).tolist(), good)
                self.assertEqual(env.Degree, 6)           # the results are kept too
                self.assertInvalid(ev, "source 'ChainEnvelope' is invalid")
                self.assertEqual(edge_array(ev, 50).tolist(), good_ev)
        env.Links = ["1, -1, 0"]
        env.Offset = float("nan")
        self.doc.recompute()
        self.assertInvalid(env, "Offset")
        env.Offset = 0.0
        env.WholeCurve, env.PhiStart, env.PhiEnd = False, 10.0, 5.0
        self.doc.recompute()
        self.assertInvalid(env, "PhiStart", "smaller")
        env.PhiStart, env.PhiEnd = 0.0, 400.0
        self.doc.recompute()
        self.assertInvalid(env, "period", "WholeCurve")
        env.PhiStart, env.PhiEnd = float("nan"), 5.0
        self.doc.recompute()
        self.assertInvalid(env, "finite")
        env.WholeCurve = True
        self.doc.recompute()
        self.assertOK(env)
        self.assertOK(ev)

    def test_bad_new_envelopes_stay_empty(self):
        for links, word in (([], "empty"), ([(1, math.inf, 0)], "rigid link"),
                            ([(1, math.nan, 0)], "NaN"), ([(1, math.sqrt(2), 0)], "not rational"),
                            ([(math.inf, 2, 0)], "finite")):
            with self.subTest(links=links):
                obj = co.make_chain_envelope(self.doc, links)
                self.assertInvalid(obj, word)
                self.assertNotIn("keeping", obj.Status)
                self.assertTrue(obj.Shape.isNull())
        obj = co.make_chain_envelope(self.doc, [(1, -1, 0)], offset=math.nan)
        self.assertInvalid(obj, "Offset")
        for bad in (5, [(1, 2)], [("a", 1, 0)], [(1, None, 0)]):
            with self.assertRaises(ValueError):
                co.make_chain_envelope(self.doc, bad)
        with self.assertRaises(ValueError):
            co.make_chain_envelope(self.doc, [(1, -1, 0)], phi_range=(1, 2, 3))

    def test_bad_evolutoid_input(self):
        env = co.make_chain_envelope(self.doc, [(1, -1, 0)])
        ev = co.make_evolutoid(self.doc, env, math.pi / 2)
        good = edge_array(ev, 50).tolist()
        for prop, value, words in (("Iterations", 0, ["Iterations = 0", "n >= 1"]),
                                   ("Iterations", 101, ["exceed 100"]),
                                   ("Beta", float("nan"), ["Beta", "finite"])):
            with self.subTest(prop=prop, value=value):
                old = getattr(ev, prop)
                setattr(ev, prop, value)
                self.doc.recompute()
                self.assertInvalid(ev, *words)
                self.assertEqual(edge_array(ev, 50).tolist(), good)
                setattr(ev, prop, old)
                self.doc.recompute()
                self.assertOK(ev)
        ev.Source = None
        self.doc.recompute()
        self.assertInvalid(ev, "no Source")
        # sources that have no evolutoid
        box = self.doc.addObject("Part::Box", "Box")
        line = self.doc.addObject("Part::Line", "Line")
        helix = self.doc.addObject("Part::Helix", "Helix")
        helix.Pitch, helix.Height, helix.Radius = 2, 1.5, 1
        s_curve = self.doc.addObject("Part::Feature", "SCurve")
        bs = Part.BSplineCurve()
        bs.interpolate([V(0, 0, 0), V(1, 1, 0), V(2, 0, 0), V(3, -1, 0), V(4, 0, 0)])
        s_curve.Shape = bs.toShape()
        el = self.doc.addObject("Part::Ellipse", "Ellipse")
        self.doc.recompute()
        for src, kw, words in ((box, {}, ["12 edges"]), (line, {}, ["straight"]),
                               (helix, {}, ["not planar"]), (s_curve, {}, ["inflection"]),
                               (el, {"iterations": 13}, ["exceed 12"]),
                               (el, {"tolerance": 0.0}, ["Tolerance"]),
                               (el, {"tolerance": float("nan")}, ["Tolerance"])):
            with self.subTest(source=src.Name, **kw):
                obj = co.make_evolutoid(self.doc, src, math.pi / 2, **kw)
                self.assertInvalid(obj, *words)
                self.assertTrue(obj.Shape.isNull())
        with self.assertRaises(ValueError):
            co.make_evolutoid(self.doc, "not an object")
        with self.assertRaises(ValueError):
            co.make_evolutoid(self.doc, env, iterations=1.5)
        with self.assertRaises(ValueError):
            co.make_evolutoid(self.doc, env, beta="right")

    def test_console_helpers(self):
        env = co.make_chain_envelope(self.doc, [(1, -1, 0)], offset=0.5)
        self.assertEqual(env.Proxy.chain(env).offset, 0.5)
        self.assertEqual(env.Proxy.curve(env).degree, env.Degree)
        self.assertEqual(co.phi_interval(env), (0.0, 2 * math.pi))
        el = self.doc.addObject("Part::Ellipse", "Ellipse")
        self.doc.recompute()
        ev = co.make_evolutoid(self.doc, el, 1.0)
        with self.assertRaises(ValueError):
            ev.Proxy.chain(ev)


if __name__ == "__main__":
    unittest.main()
