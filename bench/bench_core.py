"""Core benchmarks (issue 2): vectorized evaluation and exact vs float construction.

Run: ``python3 bench/bench_core.py`` (plain python, numpy + sympy).  Prints a
markdown table; numbers are medians of repeated runs in one process.
"""
import os
import sys
import time
from fractions import Fraction

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import RationalMotion as rm  # noqa: E402


def median_time(fn, repeat=5):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def bench_evaluation(n=10 ** 6, loop_n=20000):
    M = rm.motions.generic(6, 2, seed=1)
    rng = np.random.default_rng(0)
    t = rng.uniform(-1, 1, n)
    p = rng.normal(size=(n, 3))
    vec = median_time(lambda: M.apply(p, t), repeat=3)

    def loop():
        for i in range(loop_n):
            M.apply(p[i], float(t[i]))
    per_loop = median_time(loop, repeat=3) / loop_n
    # the plain loop (one apply per pair) extrapolated to n pairs
    return vec, per_loop * n


def _generic_data(m, k, exact, seed=0):
    M = rm.motions.generic(m, k, seed=seed)
    c = M.coefficients()
    conv = (lambda x: Fraction(x) + Fraction(1, 3)) if exact else (lambda x: float(x) + 1 / 3)
    d = [[conv(x) for x in p] for p in c["d"]]
    return d, [conv(x) for x in c["v0"]], [[conv(x) for x in p] for p in c["v"]]


def bench_construction():
    rows = []
    for m in (4, 8, 12):
        k = m // 2
        de, v0e, ve = _generic_data(m, k, True)
        df, v0f, vf = _generic_data(m, k, False)
        te = median_time(lambda: rm.Motion(d=de, v0=v0e, v=ve), repeat=5)
        tf = median_time(lambda: rm.Motion(d=df, v0=v0f, v=vf), repeat=5)
        circle = rm.profiles.circle()
        Me, Mf = rm.Motion(d=de, v0=v0e, v=ve), rm.Motion(d=df, v0=v0f, v=vf)
        def fresh_sweep(M):
            M.__dict__.pop("_bezier_cache", None)     # time the Bernstein conversion too
            rm.sweep(M, circle, t_range=(0, 1))
        se = median_time(lambda: fresh_sweep(Me), repeat=5)
        sf = median_time(lambda: fresh_sweep(Mf), repeat=5)
        rows.append((m, k, te, tf, se, sf))
    return rows


def main():
    vec, loop = bench_evaluation()
    print("## Evaluation of 10^6 (t, point) pairs, generic motion m=6, k=2\n")
    print("| method | time [s] | ratio |")
    print("|---|---|---|")
    print(f"| `Motion.apply` vectorized | {vec:.3f} | 1 |")
    print(f"| plain per-point loop (extrapolated from 20000) | {loop:.1f} | {loop / vec:.0f} |")
    print()
    print("## Construction (normal form: sympy gcds), exact Fraction vs float coefficients\n")
    print("| m | k | Motion exact [ms] | Motion float [ms] | sweep exact [ms] | sweep float [ms] |")
    print("|---|---|---|---|---|---|")
    for m, k, te, tf, se, sf in bench_construction():
        print(f"| {m} | {k} | {te * 1e3:.1f} | {tf * 1e3:.1f} | {se * 1e3:.1f} | {sf * 1e3:.1f} |")


if __name__ == "__main__":
    main()
