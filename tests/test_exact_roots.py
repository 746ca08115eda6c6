"""The exact algebra of RationalMotion.algebra.exact/linalg against sympy (the oracle).

gcds over Q and Q(i), Sturm real-root counting and isolation (repeated roots, roots at the
interval ends, degree 24, roots 1e-12 apart, huge and tiny coefficients), complex roots,
exact Gaussian elimination; the float Bernstein path against the exact conversion; and
the package working with sympy made unimportable.
"""
import subprocess
import sys
import textwrap
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
import sympy
from hypothesis import given, settings, strategies as st, HealthCheck

from RationalMotion.algebra import exact, linalg
from RationalMotion.algebra.polynomial import Poly, poly_gcd

T = sympy.Symbol("t")
ROOT = Path(__file__).resolve().parent.parent
small = st.integers(-9, 9)
fracs = st.fractions(min_value=-5, max_value=5, max_denominator=7)


def sym(coeffs):
    return sympy.Poly([sympy.Rational(Fraction(c).numerator, Fraction(c).denominator)
                       for c in reversed(coeffs)], T, domain=sympy.QQ)


def from_roots(roots):
    p = Poly([1])
    for r in roots:
        p = p * Poly([-r, 1])
    return p


def sympy_real_roots(coeffs, lo, hi, closed=True):
    lo, hi = sympy.Rational(str(Fraction(lo))), sympy.Rational(str(Fraction(hi)))
    out = set()
    for r in sym(coeffs).real_roots():
        if (lo <= r <= hi) if closed else (lo < r < hi):
            out.add(float(sympy.N(r, 40)))
    return sorted(out)


# -- gcd over Q ------------------------------------------------------------------------
@settings(max_examples=60, deadline=None)
@given(st.lists(fracs, min_size=1, max_size=4), st.lists(small, min_size=1, max_size=5),
       st.lists(small, min_size=1, max_size=5), st.integers(1, 3))
def test_gcd_q_against_sympy(common, a, b, power):
    g = Poly(common + [1]) ** power
    A, B = Poly(a) * g, Poly(b) * g
    if A.is_zero or B.is_zero:
        return
    ours = poly_gcd(A, B)
    ref = sym(A.coeffs).gcd(sym(B.coeffs)).monic()
    assert ours == Poly([Fraction(int(c.p), int(c.q)) for c in reversed(ref.all_coeffs())])
    assert all(isinstance(c, (int, Fraction)) for c in ours.coeffs)


def test_gcd_of_floats_at_binary_value_and_huge_tiny_scales():
    a = Poly([0.2, 2.0, 0.1, 1.0])        # (t + 0.1)(t^2 + 2), 0.1 as a binary float
    b = Poly([0.0, 0.2, 2.0])              # (t + 0.1) 2t (all products exact in floats)
    assert poly_gcd(a, b) == Poly([Fraction(0.1), 1])
    big = Fraction(10) ** 250
    assert poly_gcd(a.exact() * big, b.exact() * (1 / big)) == Poly([Fraction(0.1), 1])


# -- gcd over Q(i) --------------------------------------------------------------------
gauss = st.tuples(st.integers(-4, 4), st.integers(-4, 4))


@settings(max_examples=40, deadline=None)
@given(st.lists(gauss, min_size=1, max_size=3), st.lists(gauss, min_size=1, max_size=4),
       st.lists(gauss, min_size=1, max_size=4))
def test_gcd_qi_against_sympy(common, a, b):
    I = sympy.I
    toc = lambda l: [complex(x, y) for x, y in l]                       # noqa: E731
    g = exact.qi_poly(toc(common) + [1])
    A = exact.qi_mul(exact.qi_poly(toc(a)), g)
    B = exact.qi_mul(exact.qi_poly(toc(b)), g)
    if not A or not B:
        return
    sp = lambda p: sympy.Poly([c.re + I * c.im for c in reversed(p)], T,  # noqa: E731
                              domain=sympy.QQ_I)
    ref = sp(A).gcd(sp(B)).monic()
    ours = exact.gcd_qi(A, B)
    assert [sympy.nsimplify(c) for c in reversed(ref.all_coeffs())] == \
        [c.re + I * c.im for c in ours]


# -- real roots -----------------------------------------------------------------------
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(fracs, min_size=1, max_size=6), st.lists(small, min_size=1, max_size=4),
       st.integers(0, 5), st.integers(0, 5), st.booleans())
def test_real_roots_against_sympy(roots, extra, i0, i1, closed):
    """Repeated roots (the root list may repeat), ends exactly at roots, closed/open."""
    p = from_roots(roots + roots[:2]) * Poly(extra)
    if p.is_zero:
        return
    lo, hi = sorted([roots[i0 % len(roots)], roots[i1 % len(roots)]])
    if lo == hi:
        hi = lo + 1
    ours = p.real_roots_in(lo, hi, closed=closed)
    assert ours == sympy_real_roots(p.coeffs, lo, hi, closed)
    count = sym(p.coeffs).count_roots(sympy.Rational(str(lo)), sympy.Rational(str(hi)))
    assert p.real_root_count(lo, hi) == count            # sympy counts the closed interval
    assert exact.real_root_count(p.coeffs, lo, hi, closed) == len(ours)


def test_degree_24_roots_1e12_apart_and_scaled_coefficients():
    r = Fraction(1, 3)
    close = [r, r + Fraction(1, 10 ** 12), r - Fraction(1, 10 ** 12)]
    others = [Fraction(k, 7) for k in range(-10, 11)]                     # 21 roots
    p = from_roots(close + others)
    assert p.degree == 24
    ref = sympy_real_roots(p.coeffs, -2, 2)
    assert len(ref) == 24                        # 1/3 is not one of the k/7
    for scale in (Fraction(1), Fraction(10) ** 300, Fraction(1, 10 ** 300)):
        q = p * scale
        assert q.real_roots_in(-2, 2) == ref
        assert q.real_root_count(-2, 2) == 24
    # the three roots near 1/3 are separated (1e-12 apart) and correctly rounded
    near = [x for x in ref if abs(x - 1 / 3) < 1e-9]
    assert len(near) == 3 and near == sorted(near)
    assert p.real_roots_in(Fraction(1, 3), Fraction(1, 3) + Fraction(1, 10 ** 12)) == \
        [float(r), float(r + Fraction(1, 10 ** 12))]


def test_float_coefficients_with_huge_and_tiny_exponents():
    p = Poly([-2e-150, 0.0, 1e150])                  # t^2 = 2e-300: roots +- sqrt(2)*1e-150
    ours = p.real_roots_in(-1, 1)
    ref = sympy_real_roots(p.coeffs, -1, 1)
    assert ours == ref and len(ours) == 2
    q = Poly([1e200, -3e200, 1e200 / 4])              # roots of t^2/4 - 3t + 1
    assert q.real_roots_in(0, 20) == sympy_real_roots(q.coeffs, 0, 20)


def test_root_exactly_at_binary_float_end():
    p = Poly([-0.1, 1.0])                            # root at the binary value of 0.1
    assert p.real_roots_in(0.1, 1) == [0.1]
    assert p.real_roots_in(0.1, 1, closed=False) == []
    assert p.real_roots_in(0, 0.1) == [0.1]


# -- complex roots ----------------------------------------------------------------------
@settings(max_examples=40, deadline=None)
@given(st.lists(small, min_size=2, max_size=9), st.lists(fracs, min_size=0, max_size=3))
def test_complex_roots_against_sympy(coeffs, repeated):
    p = Poly(coeffs) * from_roots(repeated + repeated)
    if p.degree <= 0:
        return
    ours = p.roots()
    # sympy: its square-free factors (exact), their roots numerically (simple roots)
    ref = [complex(z) for f, m in sym(p.coeffs).sqf_list()[1]
           for z in f.nroots(n=30, maxsteps=200) for _ in range(m)]
    assert len(ours) == len(ref) == p.degree
    left = list(ref)
    for z in ours:
        j = int(np.argmin([abs(z - w) for w in left]))
        assert abs(z - left[j]) <= 1e-9 * max(1, abs(z))
        left.pop(j)
    nreal = sum(1 for z in ours if z.imag == 0)
    assert nreal == sum(f.count_roots() * m for f, m in sym(p.coeffs).sqf_list()[1])


# -- exact linear algebra -------------------------------------------------------------
@settings(max_examples=40, deadline=None)
@given(st.integers(1, 5), st.integers(1, 5), st.lists(small, min_size=30, max_size=30),
       st.lists(small, min_size=5, max_size=5))
def test_rank_and_solve_against_sympy(nr, nc, data, rhs):
    A = [data[i * nc:(i + 1) * nc] for i in range(nr)]
    A[-1] = [x + y for x, y in zip(A[0], A[-1])] if nr > 2 else A[-1]
    M = sympy.Matrix(A)
    assert linalg.rank(A) == M.rank()
    b = rhs[:nr]
    x = linalg.solve(A, b)
    consistent = M.row_join(sympy.Matrix(b)).rank() == M.rank()
    assert (x is not None) == consistent
    if x is not None:
        assert [sum(a * xi for a, xi in zip(row, x)) for row in A] == b
        assert all(isinstance(xi, Fraction) for xi in x)


# -- float Bernstein path ------------------------------------------------------------
@settings(max_examples=40, deadline=None)
@given(st.integers(1, 30), st.floats(-3, 3), st.floats(0.01, 4), st.integers(0, 2 ** 31))
def test_float_bernstein_matches_exact_conversion(n, t0, width, seed):
    from RationalMotion.nurbs import _bernstein_exact, bernstein_float, power_to_bernstein
    rng = np.random.default_rng(seed)
    c = rng.normal(size=n + 1) * 10.0 ** rng.integers(-100, 100)
    b, ok = bernstein_float([c.tolist()], t0, t0 + width, n)
    ref = np.array([float(x) for x in _bernstein_exact(Poly(c.tolist()), t0, t0 + width, n)])
    scale = np.abs(ref).max()
    if ok[0]:
        assert np.abs(b[:, 0] - ref).max() <= 1e-12 * scale
    # the public conversion is within 1e-12 of the exact one either way
    pub = np.array(power_to_bernstein(c.tolist(), t0, t0 + width, n))
    assert np.abs(pub - ref).max() <= 1e-12 * scale


def test_fraction_input_gives_fraction_output():
    import RationalMotion as rm
    from RationalMotion.nurbs import power_to_bernstein
    b = power_to_bernstein([Fraction(1, 3), 0, 2], Fraction(-1, 2), 2, 2)
    assert all(isinstance(x, (int, Fraction)) for x in b)
    M = rm.motions.darboux()
    assert M.exact
    arc = rm.curve_from_homogeneous([[1, 0, 1], [1, 0, -1], [0, 2], [0]], (-1, 1))
    S = rm.sweep(M, arc, t_range=(Fraction(-1), Fraction(2)))
    assert S.exact_homogeneous is not None
    assert all(isinstance(x, (int, Fraction)) for row in S.exact_homogeneous
               for h in row for x in h)


def test_float_sweep_equals_exact_sweep():
    """The float path of a float Darboux motion gives the poles of the exact path."""
    import RationalMotion as rm
    Me = rm.motions.darboux()
    c = Me.coefficients()
    fl = lambda p: [float(x) for x in p]                     # noqa: E731
    Mf = rm.Motion(d=[fl(p) for p in c["d"]], v0=fl(c["v0"]), v=[fl(p) for p in c["v"]])
    circle = rm.profiles.circle()
    Se = rm.sweep(Me, circle, t_range=(-1, 2))
    Sf = rm.sweep(Mf, circle, t_range=(-1.0, 2.0))
    assert list(Se.knots_u) == list(Sf.knots_u)
    assert np.allclose(Se.poles, Sf.poles, rtol=1e-15, atol=1e-15)
    assert np.allclose(Se.weights, Sf.weights, rtol=1e-15, atol=0)


# -- Folgerung 9 when gcd(x1 + i x2, x0 + x3) is all of x0 + x3 ------------------------
@pytest.mark.parametrize("d", [[[-1], [0, 1], [-1], [0, 1]],                  # b = conj(a)
                               [[1, 0, 1], [2, 1], [0, 0, 1], [0, 1]],
                               [[0, 2], [1, 0, 1], [-1, 1], [3, 0, 1]]])
def test_folgerung9_special_splits(d):
    import RationalMotion as rm
    from RationalMotion.spherical import motion_from_spherical_curve
    S = rm.Motion(d=d, v0=[Fraction(1, 2)], v=[[0], [0], [0]])
    x = S.trajectory_polynomials((0, 0, 1))
    M = motion_from_spherical_curve(x)
    ts = np.linspace(-2, 2, 9)
    X = np.array([[float(p(float(t))) for p in x] for t in ts])
    assert np.allclose(M.apply(np.tile([0, 0, 1.0], (9, 1)), ts), X[:, 1:] / X[:, :1],
                       atol=1e-12)


# -- no sympy at run time ---------------------------------------------------------------
def test_package_works_with_sympy_unimportable():
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(ROOT)!r})
        class Block:
            def find_spec(self, name, path=None, target=None):
                if name == "sympy" or name.startswith("sympy."):
                    raise ImportError("sympy is blocked for this test")
        sys.meta_path.insert(0, Block())
        from fractions import Fraction
        import RationalMotion as rm
        import RationalMotion.chains
        for exact in (True, False):
            M = rm.motions.darboux()
            if not exact:
                c = M.coefficients()
                fl = lambda p: [float(x) for x in p]
                M = rm.Motion(d=[fl(p) for p in c["d"]], v0=fl(c["v0"]),
                              v=[fl(p) for p in c["v"]])
            S = rm.sweep(M, rm.profiles.circle(), t_range=(-1, 2))
            info = M.classify()
            assert info["order"] == 2 and info["klass"] == 1, info
        G = rm.motions.generic(6, 3, seed=2)
        G.classify()
        rm.sweep(G, rm.profiles.circle(), t_range=(0, 1))
        K = rm.motions.spherical(k=2, seed=1)
        N = rm.spherical.motion_from_spherical_curve(K.trajectory_polynomials((0, 0, 1)))
        assert N.order == 4
        assert K.classify()["spherical"]
        rm.NurbsCurve, rm.NurbsSurface, rm.equiform
        assert "sympy" not in sys.modules, "sympy was imported"
        print("OK")
    """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert r.stdout.strip().endswith("OK")


def test_doctests_of_the_exact_algebra():
    import doctest
    for mod in (exact, linalg):
        assert doctest.testmod(mod, extraglobs={"Fraction": Fraction}).failed == 0
