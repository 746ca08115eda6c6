"""Exact linear algebra over Q: Gauss-Jordan elimination in Fractions.

Used for the rank and the solutions of the small linear systems of the
classification (rotation axis, fixed point; seed 000 §4, §6).  Entries are
int, Fraction or float (floats at their exact binary value), so the rank is
exact for the data as given.

>>> rank([[1, 2], [2, 4]])
1
>>> solve([[1, 1], [1, -1]], [3, 1])
[Fraction(2, 1), Fraction(1, 1)]
"""
from __future__ import annotations

from fractions import Fraction

__all__ = ["rref", "rank", "solve"]


def _fr(x):
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int):
        return Fraction(x)
    if hasattr(x, "item"):
        x = x.item()
    return Fraction(x)


def rref(rows, pivot_columns=None):
    """Reduced row echelon form: ``(R, pivots)`` with R a list of Fraction rows.

    ``pivot_columns``: pivot only in the first so many columns (an augmented matrix
    ``[A | B]`` reduced for ``A x = B``); default all.
    """
    A = [[_fr(x) for x in r] for r in rows]
    if not A:
        return A, []
    n_rows = len(A)
    n_cols = len(A[0]) if pivot_columns is None else pivot_columns
    pivots = []
    r = 0
    for c in range(n_cols):
        p = next((i for i in range(r, n_rows) if A[i][c] != 0), None)
        if p is None:
            continue
        A[r], A[p] = A[p], A[r]
        inv = 1 / A[r][c]
        A[r] = [x * inv for x in A[r]]
        for i in range(n_rows):
            if i != r and A[i][c] != 0:
                f = A[i][c]
                A[i] = [x - f * y for x, y in zip(A[i], A[r])]
        pivots.append(c)
        r += 1
        if r == n_rows:
            break
    return A, pivots


def rank(rows):
    """The exact rank of a matrix (nested lists)."""
    return len(rref(rows)[1])


def solve(rows, rhs):
    """A solution of ``A x = b`` with the free unknowns 0, or None if inconsistent.

    Exact (Fractions).
    """
    n = len(rows[0]) if rows else 0
    R, piv = rref([list(r) + [b] for r, b in zip(rows, rhs)])
    if n in piv:
        return None                      # a pivot in the right-hand side column
    x = [Fraction(0)] * n
    for i, c in enumerate(piv):
        x[c] = R[i][n]
    return x
