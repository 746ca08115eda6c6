"""The characteristic roots, systems (6), (8), (9) and the beta solver (seed 001 §1-2).

``g(zeta) = Cbar e^zeta + zeta^n + tau_1 zeta^(n-1) + ... + tau_n`` must vanish
at the chain's roots ``zeta_k`` (eq. 4 and the table) with their
multiplicities; the scheme ``c -> 1/Cbar, tau/Cbar -> tau -> sigma -> beta
-> S`` gives the angles of the evolutoids similar to ``K0``.
"""
from __future__ import annotations

import cmath
import math
import numbers
from typing import NamedTuple

import numpy as np

from ._validate import _real, _angle
from .chain import Chain
from .curves import iterated_evolutoid

__all__ = ["characteristic_root", "characteristic_roots", "system8", "solve_system8",
           "system9", "solve_system9", "special_c_values", "angles_from_sigma",
           "similar_evolutoids", "point_evolutoids", "EvolutoidSimilarity"]

# ---------------------------------------------------------------------------
# the paper's theory
def characteristic_root(lam, lam_prime, c=1.0, *, ratio=None):
    """The root zeta_k (Im >= 0) of a link with polode parameters lambda, lambda' (eq. 4, table).

    Polodes (eq. 1), as radius of curvature against tangent angle phi:
    fixed ``const (lambda/lambda')^(h+1) phi^h e^{lambda phi}``, moving
    ``const phi^h e^{lambda' phi}``.  Use ``math.inf`` for an infinite value.

    Cases (geometry; zeta):

    * lambda, lambda' finite, nonzero, different: spiral-like polodes;
      ``c l l'/(l' - l) + i |c l/(l' - l)|`` (eq. 4).
    * ``lambda = inf``: the fixed polode is a straight line; ``-c lambda' + i|c|``.
    * ``lambda = lambda' = 0`` with ``ratio = lambda'/lambda``: circles (h = 0)
      or ``phi^h`` curves, ``ratio`` = rolling/fixed radius q; ``i |c/(q - 1)|``.
    * ``ratio = 0`` or ``lambda' = 0`` (or ``lambda = inf, lambda' = 0``): a
      circle rolling on a straight line (common cycloids); ``i|c|``.
    * ``ratio = inf`` or ``lambda = 0``: the fixed polode is a point, a rotation
      about it; ``0`` (a real root xi).
    * ``lambda' = inf``: the moving polode is a straight line; ``c lambda`` (real
      root xi); with ``lambda = 0`` a line turning about a fixed point, ``0``.
    * ``lambda = lambda'`` (``ratio = 1``): a rigid link, the polodes coincide
      and cannot roll: ValueError.  ``lambda = lambda' = inf``: two lines, no
      rolling: ValueError.

    >>> characteristic_root(0, 0, ratio=0.5)      # the astroid, q = 1/2: i|1/(q - 1)|
    2j
    >>> characteristic_root(math.inf, 2.0)        # fixed polode a straight line
    (-2+1j)
    """
    def num(v, what):
        if isinstance(v, np.generic):
            v = v.item()
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or math.isnan(float(v)):
            raise ValueError(f"{what} = {v!r} is not a real number (inf allowed, NaN not)")
        return float(v)

    lam = num(lam, "lam")
    lp = num(lam_prime, "lam_prime")
    c = float(_real(c, "c"))
    ac = abs(c)
    if ratio is not None:
        if not (lam == 0 and lp == 0):
            raise ValueError(f"ratio = {ratio!r} is only used for lam = lam_prime = 0 (circles); "
                             f"got lam = {lam}, lam_prime = {lp}")
        num(ratio, "ratio")
        q = ratio.item() if isinstance(ratio, np.generic) else ratio
        if q == 1:
            raise ValueError("ratio = lambda'/lambda = 1: a rigid link (fixed and moving polode "
                             "coincide, no rolling); remove the link or choose ratio != 1")
        if math.isinf(float(q)):
            return 0j
        return complex(0.0, abs(c / (q - 1)))
    if math.isinf(lam) and math.isinf(lp):
        raise ValueError("lam = lam_prime = inf: both polodes are straight lines, the link cannot "
                         "roll (a translation); remove the link")
    if lam == 0 and lp == 0:
        raise ValueError("lam = lam_prime = 0 are circles (or phi^h curves): give their radius "
                         "ratio, ratio=lambda'/lambda (rolling/fixed)")
    if math.isinf(lam):
        return complex(-c * lp, ac)
    if math.isinf(lp):
        return complex(c * lam, 0.0)
    if lam == 0:
        return 0j
    if lam == lp:
        raise ValueError(f"lam = lam_prime = {lam}: lambda'/lambda = 1 is a rigid link (fixed and "
                         "moving polode coincide, no rolling); remove the link")
    if lp == 0:
        return complex(0.0, ac)
    return complex(c * lam * lp / (lp - lam), abs(c * lam / (lp - lam)))


def characteristic_roots(links, c=1.0):
    """Roots ``[(zeta, multiplicity)]`` (Im >= 0) of g for a chain (eq. 4, table, system 6).

    ``links``: a :class:`Chain`, or a list of polode data ``(lam, lam_prime,
    h_max)`` or ``(lam, lam_prime, h_max, ratio)`` (see
    :func:`characteristic_root`).  Equal roots merge with multiplicity
    ``max(h_max) + 1``.

    >>> characteristic_roots([(0, 0, 0, 0.5), (math.inf, 1.0, 1)])
    [(2j, 1), ((-1+1j), 2)]
    """
    if isinstance(links, Chain):
        return links.characteristic_roots(c)
    out = []
    for j, item in enumerate(links):
        try:
            item = tuple(item)
        except TypeError:
            raise ValueError(f"link {j} = {item!r}: expected (lam, lam_prime, h_max[, ratio])") \
                from None
        if len(item) not in (3, 4):
            raise ValueError(f"link {j} = {item!r}: expected (lam, lam_prime, h_max[, ratio])")
        hmax = item[2]
        if isinstance(hmax, bool) or not isinstance(hmax, numbers.Integral) or hmax < 0:
            raise ValueError(f"link {j}: h_max = {hmax!r} must be an integer >= 0")
        z = characteristic_root(item[0], item[1], c, ratio=item[3] if len(item) == 4 else None)
        for i, (r, m) in enumerate(out):
            if abs(r - z) <= 1e-12 * max(1.0, abs(z)):
                out[i] = (r, max(m, int(hmax) + 1))
                break
        else:
            out.append((z, int(hmax) + 1))
    return out


def _all_roots(roots):
    """The roots with their conjugates: [(zeta, m)] for every zeta, conj(zeta)."""
    full = []
    for j, item in enumerate(roots):
        try:
            z, m = item
        except (TypeError, ValueError):
            raise ValueError(f"roots[{j}] = {item!r}: expected (zeta, multiplicity)") from None
        z = complex(z)
        if not (math.isfinite(z.real) and math.isfinite(z.imag)):
            raise ValueError(f"roots[{j}]: zeta = {z} is not finite")
        if isinstance(m, bool) or not isinstance(m, numbers.Integral) or m < 1:
            raise ValueError(f"roots[{j}]: multiplicity {m!r} must be an integer >= 1")
        full.append((z, int(m)))
        if abs(z.imag) > 1e-14 * max(1.0, abs(z)):
            full.append((z.conjugate(), int(m)))
    return full


def _rows(full, n, with_exp):
    """Rows ``[e^z/v!,] C(n-j, v) z^(n-j-v) (j = 0..n)`` for every root and v < m."""
    rows, rhs = [], []
    for z, m in full:
        for v in range(m):
            row = [math.comb(n - j, v) * z ** (n - j - v) if n - j - v >= 0 else 0j
                   for j in range(n + 1)]
            e = cmath.exp(z) / math.factorial(v)
            rows.append(([e] if with_exp else []) + row)
            rhs.append(-e)
    return np.array(rows, dtype=complex), np.array(rhs, dtype=complex)


def system8(roots):
    """Matrix and right side of the linear system (8), ``n = n0 - 1``.

    Unknowns ``(1/Cbar, tau_1/Cbar, ..., tau_n/Cbar)``; for every root zeta
    (and conjugate) of multiplicity m and ``v = 0..m-1``:
    ``-e^zeta/v! = sum_j (tau_j/Cbar) C(n-j, v) zeta^(n-j-v)`` (``tau_0 = 1``).

    >>> M, rhs = system8([(2j, 1)])
    >>> M.shape
    (2, 2)
    """
    full = _all_roots(roots)
    n0 = sum(m for _, m in full)
    if n0 < 1:
        raise ValueError("system (8) needs at least one root")
    return _rows(full, n0 - 1, False)


def solve_system8(roots):
    """Solve (8): ``x = (1/Cbar, tau_1/Cbar, ..., tau_n/Cbar)``, real for real c.

    >>> x = solve_system8([(1j, 1)])     # g = Cbar e^z + z + tau_1, roots +-i
    >>> round(float(x[0].real), 12) == round(-math.sin(1), 12)
    True
    """
    M, rhs = system8(roots)
    try:
        x = np.linalg.solve(M, rhs)
    except np.linalg.LinAlgError:
        raise ValueError("system (8) is singular for these roots (a coincidence of the "
                         "exponentials at this c); choose another c") from None
    if not np.all(np.isfinite(x)):
        raise ValueError("system (8) is singular for these roots; choose another c")
    return x


def system9(roots):
    """Matrix of the homogeneous system (9), ``n = n0 - 2``.

    Unknowns ``(eta_1, ..., eta_{n+2})`` of ``g = eta_1 e^zeta + eta_2 zeta^n + ... +
    eta_{n+2}``: ``0 = eta_1 e^zeta/v! + sum_j eta_{j+2} C(n-j, v) zeta^(n-j-v)``.
    Nontrivially solvable iff its determinant vanishes, i.e. iff ``1/Cbar = 0``
    in (8) (see :func:`special_c_values`).

    >>> system9([(1j, 1), (0j, 1)]).shape
    (3, 3)
    """
    full = _all_roots(roots)
    n0 = sum(m for _, m in full)
    if n0 < 2:
        raise ValueError(f"system (9) needs at least two roots (with multiplicity), got {n0}")
    M, _ = _rows(full, n0 - 2, True)
    return M


def solve_system9(roots, rtol=1e-8):
    """A null vector ``eta`` of (9), normalised to ``eta_2 = 1`` (ValueError if none).

    >>> c = special_c_values(Chain([(1, -1, 0), (0.5, 4, 0)]), c_max=2)[0]
    >>> eta = solve_system9(Chain([(1, -1, 0), (0.5, 4, 0)]).characteristic_roots(c))
    >>> len(eta)                                  # n0 = 4 roots: n = 2
    4
    """
    M = system9(roots)
    _, sv, vh = np.linalg.svd(M)
    if sv[-1] > rtol * sv[0]:
        raise ValueError(f"system (9) has only the trivial solution here (smallest singular "
                         f"value {sv[-1] / sv[0]:.3g} relative): c is not a zero of 1/Cbar; "
                         "use special_c_values()")
    eta = np.conj(vh[-1])
    if abs(eta[1]) <= 1e-14 * np.abs(eta).max():
        raise ValueError("system (9): the leading coefficient eta_2 vanishes (degenerate case)")
    return eta / eta[1]


def _real_if_close(x, tol=1e-9):
    x = np.asarray(x, dtype=complex)
    scale = max(np.abs(x).max(initial=0.0), 1e-300)
    return x.real.astype(complex) if np.abs(x.imag).max(initial=0.0) <= tol * scale else x


def angles_from_sigma(sigma):
    """The angles beta_j of ``zeta^n + sigma_1 zeta^(n-1) + ... + sigma_n = prod(zeta + cot b_j)``

    Step ``sigma -> beta`` of the scheme after (8); paper §2 (``ctg beta``).

    ``cot beta = w`` gives ``beta = -(i/2) log((w + i)/(w - i))`` (mod pi; the
    real part is put into (-pi/2, pi/2]).  Complex ``w`` give complex angles.

    >>> b = angles_from_sigma([0, 4])          # zeta^2 + 4: the astroid's point case
    >>> np.allclose(sorted(b, key=lambda z: z.imag), [-0.5j * math.log(3), 0.5j * math.log(3)])
    True
    """
    sigma = np.asarray(sigma, dtype=complex)
    if sigma.ndim != 1:
        raise ValueError(f"sigma: expected a 1-D sequence, got shape {sigma.shape}")
    if not np.all(np.isfinite(sigma)):
        raise ValueError("sigma contains NaN or inf")
    if len(sigma) == 0:
        return np.zeros(0, complex)
    w = -np.roots(np.concatenate([[1.0], sigma]))
    out = []
    for wk in w:
        wk = complex(wk)
        if abs(wk.imag) <= 1e-13 * max(1.0, abs(wk)):
            b = complex(math.atan2(1.0, wk.real), 0.0)     # arg(w + i) in (0, pi)
        else:
            if min(abs(wk - 1j), abs(wk + 1j)) <= 1e-12 * max(1.0, abs(wk)):
                raise ValueError(f"cot beta = {wk:.6g}: +-i has no finite angle beta (beta -> "
                                 "+-i infinity; e.g. the common cycloid, roots +-i, has no "
                                 "point evolutoid)")
            b = -0.5j * cmath.log((wk + 1j) / (wk - 1j))
        re = b.real % math.pi
        if re > math.pi / 2:
            re -= math.pi
        out.append(complex(re, b.imag))
    return np.array(out, dtype=complex)


class EvolutoidSimilarity(NamedTuple):
    """Result of :func:`similar_evolutoids`.

    ``K_{betas}`` = ``S e^{i angle}`` ``K0`` + translation, ``angle = sum(betas) - c``.
    Quantities are complex (imaginary parts are rounding for real c).  ``roots``
    are the ``(zeta, multiplicity)`` used, ``tau``/``sigma`` the coefficients of
    the polynomial part (``tau_j = c^j sigma_j``), ``C = prod sin beta_j``;
    ``Cbar`` is NaN for the polynomial (c = 0) scheme.

    >>> r = point_evolutoids(Chain([(1, -1, 0)]))
    >>> r.n, r.S, np.allclose(r.sigma, [0, 4])
    (2, 0j, True)
    """
    betas: np.ndarray
    S: complex
    angle: complex
    c: float
    n: int
    roots: list
    Cbar: complex
    C: complex
    tau: np.ndarray
    sigma: np.ndarray

    def evolutoid(self, chain):
        """``K_{beta_1..beta_n}`` of ``chain`` (a real Chain when it is real).

        >>> c = Chain([(1, -1, 0), (0.4, 4, 1.0)])
        >>> similar_evolutoids(c, 1.0).evolutoid(c).is_real
        True
        """
        return iterated_evolutoid(chain, list(self.betas))

    def mismatch(self, chain):
        """Max over the frequencies nu of rho of ``|prod m(beta_j, nu) - S e^{-i nu angle}|``,
        relative to ``max(|S|, 1)`` (0 for an exact solution).

        >>> c = Chain([(1, -1, 0), (0.4, 4, 1.0)])
        >>> similar_evolutoids(c, 1.0).mismatch(c) < 1e-12
        True
        """
        # F(mu) = prod (cos b_j + mu sin b_j) e^{-mu B} - S e^{-mu angle} and its
        # derivatives up to the multiplicity of the term phi^h e^{mu phi} of rho
        P = np.array([1.0 + 0j])
        for b in self.betas:
            P = np.convolve(P, [cmath.cos(b), cmath.sin(b)])     # lowest degree first
        B = complex(np.sum(self.betas))
        worst = 0.0
        for mu, mult in chain._exponents():
            Pk = P
            derivs = []
            for _ in range(mult):
                derivs.append(np.polynomial.polynomial.polyval(mu, Pk) if len(Pk) else 0j)
                Pk = Pk[1:] * np.arange(1, len(Pk))
            for v in range(mult):
                g = sum(math.comb(v, k) * derivs[k] * (-B) ** (v - k) for k in range(v + 1))
                F = g * cmath.exp(-mu * B) \
                    - self.S * (-self.angle) ** v * cmath.exp(-mu * self.angle)
                worst = max(worst, float(abs(F)) / max(abs(self.S), 1.0))
        return worst


def _finish(chain_roots, betas_sigma, Cbar, tau, c, n, S=None):
    sigma = np.asarray(betas_sigma, dtype=complex)
    betas = angles_from_sigma(sigma)
    C = complex(np.prod(np.sin(betas))) if n else 1.0 + 0j
    if S is None:
        S = -Cbar * C / c ** n
    angle = complex(np.sum(betas)) - c
    return EvolutoidSimilarity(betas, complex(S), complex(angle), float(c), int(n),
                               chain_roots, complex(Cbar), C, np.asarray(tau, complex), sigma)


def similar_evolutoids(chain, c=1.0, sigma_n=None, reduced=False):
    """The angles beta_1..beta_n for which K_{beta_1..beta_n} is directly similar to K0 (eqs. 6-9).

    ``c != 0`` (system 8, ``n = n0 - 1``): the roots ``zeta_k(c)`` of
    :meth:`Chain.characteristic_roots`, then
    ``c -> 1/Cbar, tau_j/Cbar -> tau_j -> sigma_j = tau_j/c^j -> beta_j
    (prod (zeta + cot beta_j)) -> S = -Cbar C/c^n``, ``C = prod sin beta_j``;
    the similarity turns by ``sum(beta_j) - c``.  ``reduced=True`` uses system
    (9) (``n = n0 - 2``), valid at the c where ``1/Cbar = 0``
    (:func:`special_c_values`).
    ``c = 0``: ``P(zeta) - S/C = prod (zeta - zeta_k(1))`` (degree n0), the free
    ``sigma_n`` (required) gives ``S = C (sigma_n - sigma_hat_n)``; see
    :func:`point_evolutoids` for ``S = 0``.
    The angles are complex in general, in conjugate pairs: the iterated
    evolutoid is a real curve.  ``K0`` itself must not be a point.

    >>> r = similar_evolutoids(Chain([(1, -1, 0)]), c=1.0)      # one link: n = 1
    >>> r.n, round(abs(r.S), 12) == round(2 * abs(math.sin(r.betas[0].real) / math.sin(2)), 12)
    (1, True)
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain = {chain!r}: expected a Chain")
    if not chain.is_real:
        raise ValueError("similar_evolutoids needs a real chain, not a complexified one")
    c = float(_real(c, "c"))
    if c == 0:
        if reduced:
            raise ValueError("reduced=True (system 9) needs c != 0")
        if sigma_n is None:
            raise ValueError("c = 0: sigma_n is free; pass sigma_n (sigma_n = sigma_hat_n "
                             "gives S = 0, see point_evolutoids)")
        return _similar_c0(chain, complex(_angle(sigma_n, "sigma_n")))
    roots = chain.characteristic_roots(c)
    if not roots:
        raise ValueError("K0 is a single point (only links of rate 0 or 2): nothing to be "
                         "similar to")
    if reduced:
        eta = solve_system9(roots)
        n = len(eta) - 2
        Cbar = eta[0]
        tau = eta[2:]
    else:
        x = solve_system8(roots)
        n = len(x) - 1
        if abs(x[0]) <= 1e-12 * np.abs(x).max():
            raise ValueError(f"1/Cbar = 0 at c = {c}: use reduced=True (system 9, n = n0 - 2)")
        Cbar = 1 / x[0]
        tau = x[1:] / x[0]
    Cbar = complex(_real_if_close([Cbar])[0])
    tau = _real_if_close(tau)
    sigma = np.array([tau[j] / c ** (j + 1) for j in range(n)], dtype=complex)
    return _finish(roots, sigma, Cbar, tau, c, n)


def _root_polynomial(roots):
    """Coefficients (highest first) of prod (zeta - root)^m over roots and conjugates."""
    poly = np.array([1.0 + 0j])
    for z, m in _all_roots(roots):
        for _ in range(m):
            poly = np.convolve(poly, [1.0, -z])
    return _real_if_close(poly)


def _similar_c0(chain, sigma_n):
    roots = chain.characteristic_roots(1.0)
    if not roots:
        raise ValueError("K0 is a single point (only links of rate 0 or 2): nothing to be "
                         "similar to")
    poly = _root_polynomial(roots)
    n = len(poly) - 1
    sigma = poly[1:].copy()
    sigma_hat = sigma[-1]
    if sigma_n is None:
        sigma_n = sigma_hat
    sigma[-1] = sigma_n
    r = _finish(roots, sigma, complex(math.nan), sigma, 0.0, n, S=0.0)
    return r._replace(S=complex(r.C * (sigma_n - sigma_hat)))


def point_evolutoids(chain):
    """The angles for which K_{beta_1..beta_n} degenerates to a point (c = 0, S = 0; paper §2).

    ``prod (zeta + cot beta_j) = prod (zeta - zeta_k(1))`` over all roots and
    conjugates (``sigma_n = sigma_hat_n``).  Epi- and hypocycloids (ratio q):
    ``zeta = +-i|1/(q - 1)|`` and ``beta_{1,2} = +-(i/2) log(q/(2 - q))`` (mod pi).

    >>> b = point_evolutoids(Chain([(1, -1, 0)])).betas       # the astroid: +-(i/2) log 3
    >>> np.allclose(sorted(b.imag), [-0.5 * math.log(3), 0.5 * math.log(3)])
    True
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain = {chain!r}: expected a Chain")
    if not chain.is_real:
        raise ValueError("point_evolutoids needs a real chain, not a complexified one")
    r = _similar_c0(chain, None)
    return r._replace(S=0j)


def special_c_values(chain, c_max=10.0, samples=2000):
    """The c in (0, c_max] where 1/Cbar of system (8) vanishes (system (9) applies there).

    There (9), ``det = 0``, has a nontrivial solution with ``n = n0 - 2``.

    ``1/Cbar(c)`` is real and analytic in c; sign changes on a grid are refined
    by bisection (poles, where |1/Cbar| grows, are skipped).

    >>> cs = special_c_values(Chain([(1, -1, 0), (0.5, 4, 0)]), c_max=2)
    >>> len(cs) > 0
    True
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain = {chain!r}: expected a Chain")
    c_max = float(_real(c_max, "c_max"))
    if not c_max > 0:
        raise ValueError(f"c_max = {c_max}: give a positive bound")

    def f(c):
        try:
            x = solve_system8(chain.characteristic_roots(c))
        except ValueError:
            return math.nan
        return float(x[0].real) / max(float(np.abs(x).max()), 1e-300)

    grid = np.linspace(c_max / samples, c_max, samples)
    vals = np.array([f(c) for c in grid])
    out = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
        if not (math.isfinite(fa) and math.isfinite(fb)) or fa * fb > 0:
            continue
        lo, hi, flo = a, b, fa
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            fm = f(mid)
            if not math.isfinite(fm):
                break
            if (fm > 0) == (flo > 0):
                lo, flo = mid, fm
            else:
                hi = mid
        root = 0.5 * (lo + hi)
        if abs(f(root)) < 1e-8:
            out.append(root)
    return np.array(out)

