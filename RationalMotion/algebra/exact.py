"""Exact polynomial algebra in plain Python integers and Fractions (no sympy).

What the product needs from computer algebra, written out:

- the gcd over Q (primitive pseudo-remainder sequence on integer polynomials,
  with a modular shortcut that proves coprimality in one pass mod a prime);
- the gcd over Q(i), the Gaussian rationals (Euclid in the field Q(i), for
  Folgerung 9 of seed 000);
- the square-free part and Yun's square-free decomposition;
- real-root counting and isolation on an interval by Sturm sequences, with
  every sign decided exactly (rational points, integer arithmetic), and
  refinement by exact bisection until the root is known to one unit in the
  last place of a float;
- complex roots (numpy's companion-matrix eigenvalues of each square-free
  factor, polished by Newton's method; real roots counted exactly first).

Polynomials here are lists of coefficients, lowest degree first, without
trailing zeros (``[]`` is zero).  Floats are taken at their exact binary value.

>>> gcd_q([-1, 0, 1], [1, 2, 1])                 # (t^2 - 1), (t + 1)^2 -> t + 1
[1, 1]
>>> real_root_count([-2, 0, 1], 0, 2)            # sqrt(2) in [0, 2]
1
>>> [round(r, 12) for r in real_roots([-2, 0, 1], -2, 2)]
[-1.414213562373, 1.414213562373]
"""
from __future__ import annotations

import math
from fractions import Fraction

__all__ = ["gcd_q", "gcd_qi", "squarefree_part", "squarefree_decomposition",
           "real_root_count", "isolate_real_roots", "real_roots", "complex_roots",
           "GaussianRational"]

_PRIME = (1 << 61) - 1          # a Mersenne prime for the coprimality certificate


# ---------------------------------------------------------------------------
# integer polynomials
def _trim(a):
    a = list(a)
    while a and a[-1] == 0:
        a.pop()
    return a


def to_integer(coeffs):
    """The primitive integer polynomial with the roots of ``coeffs`` (lead > 0).

    ``coeffs`` are int, Fraction or float (at their binary value).

    >>> to_integer([Fraction(1, 2), 0.25])
    [2, 1]
    """
    fr = [c if isinstance(c, (int, Fraction)) else Fraction(c) for c in coeffs]
    fr = _trim(fr)
    if not fr:
        return []
    den = 1
    for f in fr:
        if isinstance(f, Fraction) and f.denominator != 1:
            den = den * f.denominator // math.gcd(den, f.denominator)
    ints = [int(f * den) for f in fr]
    return _primitive(ints)


def _primitive(a):
    a = _trim(a)
    if not a:
        return []
    g = 0
    for c in a:
        g = math.gcd(g, c)
        if g == 1:
            break
    if a[-1] < 0:
        g = -g
    return [c // g for c in a] if g not in (1,) else a


def _prem(a, b):
    """Pseudo-remainder ``lc(b)^e a mod b`` with a positive multiplier (b's sign flipped
    if its lead is negative, which leaves the remainder unchanged)."""
    if b[-1] < 0:
        b = [-c for c in b]
    r = list(a)
    db = len(b) - 1
    lb = b[-1]
    while len(r) - 1 >= db and r:
        lr = r[-1]
        k = len(r) - 1 - db
        r = [lb * c for c in r]
        for j in range(db + 1):
            r[k + j] -= lr * b[j]
        r.pop()                      # the leading term cancels exactly
        r = _trim(r)
    return r


def _degree_gcd_mod_p(a, b, p=_PRIME):
    """Degree of gcd(a, b) mod p, or None if p divides a leading coefficient."""
    a = [c % p for c in a]
    b = [c % p for c in b]
    if a[-1] == 0 or b[-1] == 0:
        return None
    a, b = _trim(a), _trim(b)
    while b:
        inv = pow(b[-1], p - 2, p)
        db = len(b) - 1
        while len(a) - 1 >= db and a:
            f = a[-1] * inv % p
            k = len(a) - 1 - db
            for j in range(db + 1):
                a[k + j] = (a[k + j] - f * b[j]) % p
            a = _trim(a)
        a, b = b, a
    return len(a) - 1


def gcd_int(a, b):
    """Primitive gcd (lead > 0) of two integer polynomials (lists, lowest degree first)."""
    a, b = _primitive(a), _primitive(b)
    if not a:
        return b
    if not b:
        return a
    if len(a) < len(b):
        a, b = b, a
    if len(b) == 1:
        return [1]
    if _degree_gcd_mod_p(a, b) == 0:     # coprime mod p => coprime over Q
        return [1]
    while b:
        r = _primitive(_prem(a, b))
        a, b = b, r
    return _primitive(a)


def gcd_q(*polys):
    """Monic gcd over Q of polynomials (coefficient lists: int, Fraction, float).

    Floats are taken at their exact binary value.  Returns ``[]`` if all are zero.
    The coefficients of the result are int or Fraction.

    >>> gcd_q([Fraction(1, 3), 0, Fraction(1, 3)], [1, 1, 1, 1])   # t^2 + 1 | both
    [1, 0, 1]
    """
    g = []
    for p in polys:
        g = gcd_int(g, to_integer(p))
        if len(g) == 1:
            return [1]
    if not g:
        return []
    lead = g[-1]
    return [_norm(Fraction(c, lead)) for c in g]


def _norm(f):
    return int(f) if isinstance(f, Fraction) and f.denominator == 1 else f


def _deriv(a):
    return [i * c for i, c in enumerate(a)][1:]


def _exact_quotient_int(a, b):
    """``a / b`` for integer polynomials with b | a over Q; the quotient's primitive part."""
    q, r = _divmod_q([Fraction(c) for c in a], [Fraction(c) for c in b])
    if r:
        raise ArithmeticError("not a divisor")
    return to_integer(q)


def _divmod_q(a, b):
    """Long division over Q (lists of Fractions)."""
    r = list(a)
    db = len(b) - 1
    lb = b[-1]
    q = [Fraction(0)] * max(len(r) - db, 0)
    while r and len(r) - 1 >= db:
        f = r[-1] / lb
        k = len(r) - 1 - db
        q[k] = f
        for j in range(db + 1):
            r[k + j] -= f * b[j]
        r.pop()
        r = _trim(r)
    return _trim(q), r


def squarefree_part(coeffs):
    """The primitive square-free part ``p / gcd(p, p')`` as an integer polynomial.

    >>> squarefree_part([1, 2, 1])        # (t + 1)^2
    [1, 1]
    """
    a = to_integer(coeffs)
    if len(a) <= 2:
        return a
    g = gcd_int(a, _deriv(a))
    return a if len(g) == 1 else _exact_quotient_int(a, g)


def squarefree_decomposition(coeffs):
    """Yun's algorithm: ``[(f_1, 1), (f_2, 2), ...]`` with ``p = c prod f_i^i``.

    Each ``f_i`` is a primitive square-free integer polynomial of degree >= 1.

    >>> squarefree_decomposition([0, 0, 1, 1])     # t^2 (t + 1)
    [([1, 1], 1), ([0, 1], 2)]
    """
    a = to_integer(coeffs)
    if len(a) <= 1:
        return []
    q = lambda x: [Fraction(c) for c in x]          # noqa: E731
    ap = q(_deriv(a))
    g = q(gcd_int(a, _deriv(a)))
    b = _divmod_q(q(a), g)[0]                        # a / g
    c = _divmod_q(ap, g)[0]                          # a' / g
    out = []
    i = 1
    while len(b) > 1:
        d = _sub(c, _deriv(b))
        h = q(gcd_int(to_integer(b), to_integer(d))) if d else b
        if len(h) > 1:
            out.append((to_integer(h), i))
        b = _divmod_q(b, h)[0]
        c = _divmod_q(d, h)[0] if d else []
        i += 1
    return out


def _sub(a, b):
    n = max(len(a), len(b))
    return _trim([(a[i] if i < len(a) else 0) - (b[i] if i < len(b) else 0)
                  for i in range(n)])


# ---------------------------------------------------------------------------
# Sturm sequences and exact signs
def _sign_at(a, x):
    """Sign of the integer polynomial ``a`` at the rational ``x`` (exact)."""
    if not a:
        return 0
    if isinstance(x, int) or x.denominator == 1:
        v = 0
        xi = int(x)
        for c in reversed(a):
            v = v * xi + c
        return (v > 0) - (v < 0)
    num, den = x.numerator, x.denominator
    n = len(a) - 1
    v = 0
    dp = 1
    # den^n a(num/den) = sum c_i num^i den^(n-i), Horner from the top
    for c in reversed(a):
        v = v * num + c * dp
        dp *= den
    return (v > 0) - (v < 0)


def _sturm(a):
    """Sturm sequence of the square-free integer polynomial ``a`` (positive rescalings)."""
    seq = [a, _divide_content(_deriv(a))]
    while len(seq[-1]) > 1:
        r = _prem(seq[-2], seq[-1])
        if not r:
            break
        seq.append(_divide_content([-c for c in r]))
    return seq


def _divide_content(a):
    """``a`` divided by the positive gcd of its coefficients (signs kept, as Sturm needs)."""
    g = 0
    for c in a:
        g = math.gcd(g, c)
        if g == 1:
            return a
    return [c // g for c in a] if g else a


def _variations(seq, x):
    v, last = 0, 0
    for s in seq:
        sg = _sign_at(s, x)
        if sg:
            if last and sg != last:
                v += 1
            last = sg
    return v


def _frac(x):
    if isinstance(x, (int, Fraction)):
        return Fraction(x)
    return Fraction(float(x))


def _prepare(coeffs):
    a = to_integer(coeffs)
    if not a:
        raise ValueError("the zero polynomial vanishes everywhere")
    return squarefree_part(a)


def real_root_count(coeffs, t0, t1, closed=True):
    """Number of distinct real roots in ``[t0, t1]`` (``(t0, t1)`` if not closed).

    Exact (Sturm's theorem on the square-free part): the count is
    ``V(t0) - V(t1)`` for the half-open ``(t0, t1]``, plus a root at ``t0``.

    >>> real_root_count([0, -1, 0, 1], -1, 1), real_root_count([0, -1, 0, 1], -1, 1, False)
    (3, 1)
    """
    a = _prepare(coeffs)
    lo, hi = _frac(t0), _frac(t1)
    if not lo <= hi:
        raise ValueError(f"real_root_count: t0={t0} must not exceed t1={t1}")
    if len(a) <= 1:
        return 0
    seq = _sturm(a)
    n = _variations(seq, lo) - _variations(seq, hi)
    if _sign_at(a, lo) == 0:
        n += 1
    if not closed:
        n -= (_sign_at(a, lo) == 0) + (_sign_at(a, hi) == 0 and hi != lo)
    return n


def isolate_real_roots(coeffs, t0, t1):
    """Isolating intervals of the distinct real roots in ``[t0, t1]``, exactly.

    Returns a sorted list of ``(a, b)`` (Fractions): ``a == b`` is an exact
    rational root; otherwise exactly one root lies in the open ``(a, b)`` (an
    end may be a different root, listed as its own ``(a, a)``).

    >>> isolate_real_roots([0, -1, 0, 1], -1, 1)[1]
    (Fraction(0, 1), Fraction(0, 1))
    """
    a = _prepare(coeffs)
    lo, hi = _frac(t0), _frac(t1)
    if len(a) <= 1:
        return []
    seq = _sturm(a)
    out = []
    if _sign_at(a, lo) == 0:
        out.append((lo, lo))
    stack = [(lo, hi, _variations(seq, lo), _variations(seq, hi))]
    while stack:
        x, y, vx, vy = stack.pop()
        n = vx - vy                    # roots in (x, y]
        if n <= 0:
            continue
        if n == 1:
            out.append((y, y) if _sign_at(a, y) == 0 else (x, y))
            continue
        m = (x + y) / 2
        vm = _variations(seq, m)
        stack.append((x, m, vx, vm))
        stack.append((m, y, vm, vy))
    out.sort()
    return out


def _refine(a, x, y, max_steps=4000):
    """The float nearest the single root of ``a`` in ``(x, y)`` (exact bisection until
    both ends round to the same float: the root correctly rounded)."""
    if x < 0 < y and a[0] == 0:
        return 0.0
    sy = _sign_at(a, y)
    for _ in range(max_steps):
        if float(x) == float(y):
            break
        m = (x + y) / 2
        sm = _sign_at(a, m)
        if sm == 0:
            return float(m)
        if sm == sy:
            y = m
        else:
            x = m
    return float((x + y) / 2)


def real_roots(coeffs, t0, t1, closed=True):
    """The distinct real roots in the interval as sorted floats (each within one ulp).

    Isolation and refinement are exact; a root exactly at an end is found
    exactly.  ``closed=False`` drops roots at ``t0`` and ``t1``.
    """
    a = _prepare(coeffs)
    lo, hi = _frac(t0), _frac(t1)
    out = []
    for x, y in isolate_real_roots(a, lo, hi):
        if x == y:
            if not closed and (x == lo or x == hi):
                continue
            out.append(float(x))
        else:
            out.append(_refine(a, x, y))
    return sorted(set(out))


def _root_bound(a):
    """Cauchy bound: every root has |t| < 1 + max |a_i / a_n|."""
    lead = abs(a[-1])
    m = max(abs(c) for c in a[:-1]) if len(a) > 1 else 0
    return Fraction(m, lead) + 1


# ---------------------------------------------------------------------------
# complex roots
def _newton_polish(coeffs, z, steps=3):
    """Newton steps on the float polynomial (complex Horner), keep the better iterate."""
    for _ in range(steps):
        p = 0j
        dp = 0j
        for c in reversed(coeffs):
            dp = dp * z + p
            p = p * z + c
        if dp == 0:
            break
        zn = z - p / dp
        if not (abs(zn - z) < 1e-2 * (1 + abs(z))):
            break                       # not in the quadratic region: keep z
        z = zn
    return z


def _eig_roots(fl):
    import numpy as np
    if len(fl) <= 1:
        return []
    lead = fl[-1]
    comp = np.asarray([c / lead for c in fl[::-1]], dtype=complex)
    return list(np.roots(comp))


def complex_roots(coeffs):
    """All complex roots with multiplicity: real ones first (sorted), then the rest.

    Exact coefficients (ints, Fractions): the square-free decomposition is
    exact, the number of real roots of each factor is counted exactly
    (Sturm), the roots of each factor are the eigenvalues of its companion
    matrix (numpy) polished by Newton's method in double precision.  The
    accuracy is about ``1e-15 * condition``: near machine precision for
    simple, well-separated roots of each square-free factor; repeated roots
    come out as accurately as simple ones because each factor is square-free.
    Float coefficients are used as given (no square-free decomposition).
    """
    exact = all(isinstance(c, (int, Fraction)) for c in coeffs)
    if not exact:
        fl = [float(c) for c in _trim(coeffs)]
        zs = [_newton_polish(fl, complex(z)) for z in _eig_roots(fl)]
        return _order(zs, None)
    out_real, out_cplx = [], []
    for f, mult in squarefree_decomposition(coeffs):
        fl = _scaled_float(f)
        zs = [_newton_polish(fl, complex(z)) for z in _eig_roots(fl)]
        nreal = real_root_count(f, -_root_bound(f), _root_bound(f))
        zs.sort(key=lambda z: abs(z.imag))
        reals = sorted(z.real for z in zs[:nreal])
        cplx = zs[nreal:]
        out_real += [complex(r, 0.0) for r in reals for _ in range(mult)]
        out_cplx += [z for z in cplx for _ in range(mult)]
    out_real.sort(key=lambda z: z.real)
    out_cplx.sort(key=lambda z: (z.real, z.imag))
    return out_real + out_cplx


def _scaled_float(a):
    """Float coefficients of the integer polynomial, scaled by a power of 2 (no overflow)."""
    e = max(c.bit_length() for c in a if c) - 60
    if e > 0:
        return [float(Fraction(c, 1 << e)) for c in a]
    return [float(c) for c in a]


def _order(zs, nreal):
    reals = sorted((z for z in zs if z.imag == 0), key=lambda z: z.real)
    rest = sorted((z for z in zs if z.imag != 0), key=lambda z: (z.real, z.imag))
    return reals + rest


# ---------------------------------------------------------------------------
# Gaussian rationals Q(i)
class GaussianRational:
    """An element ``re + i im`` of Q(i), exact (Fractions).

    >>> z = GaussianRational(1, 2)
    >>> z * z.conjugate(), 1 / z
    (GaussianRational(5, 0), GaussianRational(1/5, -2/5))
    """
    __slots__ = ("re", "im")

    def __init__(self, re=0, im=0):
        self.re = Fraction(re)
        self.im = Fraction(im)

    def __repr__(self):
        return f"GaussianRational({self.re}, {self.im})"

    def __eq__(self, other):
        o = _gr(other)
        return self.re == o.re and self.im == o.im

    def __hash__(self):
        return hash((self.re, self.im))

    def __bool__(self):
        return bool(self.re) or bool(self.im)

    def __add__(self, other):
        o = _gr(other)
        return GaussianRational(self.re + o.re, self.im + o.im)

    __radd__ = __add__

    def __neg__(self):
        return GaussianRational(-self.re, -self.im)

    def __sub__(self, other):
        o = _gr(other)
        return GaussianRational(self.re - o.re, self.im - o.im)

    def __rsub__(self, other):
        return _gr(other) - self

    def __mul__(self, other):
        o = _gr(other)
        return GaussianRational(self.re * o.re - self.im * o.im,
                                self.re * o.im + self.im * o.re)

    __rmul__ = __mul__

    def __truediv__(self, other):
        o = _gr(other)
        n = o.re * o.re + o.im * o.im
        if n == 0:
            raise ZeroDivisionError("division by 0 in Q(i)")
        return GaussianRational((self.re * o.re + self.im * o.im) / n,
                                (self.im * o.re - self.re * o.im) / n)

    def __rtruediv__(self, other):
        return _gr(other) / self

    def conjugate(self):
        return GaussianRational(self.re, -self.im)


def _gr(x):
    if isinstance(x, GaussianRational):
        return x
    if isinstance(x, complex):
        return GaussianRational(Fraction(x.real), Fraction(x.imag))
    return GaussianRational(x, 0)


def qi_poly(coeffs):
    """A list of GaussianRational (lowest degree first, trimmed)."""
    return _trim([_gr(c) for c in coeffs])


def qi_mul(a, b):
    if not a or not b:
        return []
    out = [GaussianRational()] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if not x:
            continue
        for j, y in enumerate(b):
            out[i + j] = out[i + j] + x * y
    return _trim(out)


def qi_conj(a):
    return [c.conjugate() for c in a]


def qi_divmod(a, b):
    """Long division in Q(i)[t]."""
    b = qi_poly(b)
    if not b:
        raise ZeroDivisionError("division by the zero polynomial")
    r = qi_poly(a)
    db = len(b) - 1
    inv = 1 / b[-1]
    q = [GaussianRational()] * max(len(r) - db, 0)
    while r and len(r) - 1 >= db:
        f = r[-1] * inv
        k = len(r) - 1 - db
        q[k] = f
        for j in range(db):
            r[k + j] = r[k + j] - f * b[j]
        r.pop()
        r = _trim(r)
    return _trim(q), r


def qi_monic(a):
    a = qi_poly(a)
    if not a:
        return a
    inv = 1 / a[-1]
    return [c * inv for c in a]


def gcd_qi(*polys):
    """Monic gcd over Q(i) (Euclid in the field); coefficients GaussianRational.

    Entries may be int, Fraction, complex (at its binary value) or GaussianRational.

    >>> g = gcd_qi([1, 0, 1], [complex(0, 1), 1])       # t^2 + 1 = (t - i)(t + i), t + i
    >>> [(c.re, c.im) for c in g]
    [(Fraction(0, 1), Fraction(1, 1)), (Fraction(1, 1), Fraction(0, 1))]
    """
    g = []
    for p in polys:
        b = qi_poly(p)
        a = g
        while b:
            a, b = b, qi_divmod(a, b)[1]
        g = qi_monic(a)
        if len(g) == 1:
            return g
    return g
