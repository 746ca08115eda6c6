"""Core benchmarks (issue 2): vectorized evaluation and exact vs float construction.

Run: ``python3 bench/bench_core.py`` (plain python, numpy).  Prints markdown tables;
numbers are medians of repeated runs in one process.  Issue 11: the float fast path
(Darboux x circle, generic(12, 6) x circle) against the exact path of the same motion,
and the import time of the package in a fresh interpreter against numpy alone.
"""
import os
import subprocess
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


def best_time(fn, repeat=31):
    """Best of ``repeat`` runs (as timeit reports; the machine's other load only adds)."""
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return min(ts)


def _float_motion(M):
    c = M.coefficients()
    fl = lambda p: [float(x) for x in p]                 # noqa: E731
    return rm.Motion(d=[fl(p) for p in c["d"]], v0=fl(c["v0"]), v=[fl(p) for p in c["v"]])


def bench_fast_path(repeat=31):
    """Core ``rm.sweep`` of a circle: float path vs exact path, fresh (no Bernstein cache)
    and warm (per-motion cache)."""
    circle = rm.profiles.circle()
    rows = []
    for name, M, tr in (("Darboux x circle, t in [-1, 2]", rm.motions.darboux(), (-1, 2)),
                        ("generic(12, 6) x circle, t in [0, 1]", rm.motions.generic(12, 6),
                         (0, 1))):
        Mf = _float_motion(M)
        trf = tuple(float(x) for x in tr)

        def fresh(motion, r):
            motion.__dict__.pop("_bezier_cache", None)
            rm.sweep(motion, circle, t_range=r)
        tf = best_time(lambda: fresh(Mf, trf), repeat)
        tw = best_time(lambda: rm.sweep(Mf, circle, t_range=trf), repeat)
        te = best_time(lambda: fresh(M, tr), max(5, repeat // 4))
        tc = best_time(lambda: _float_motion(M), repeat)
        rows.append((name, tf, tw, te, tc))
    return rows


def bench_import(repeat=7):
    """``python -X importtime``-style: wall time of a fresh interpreter importing numpy,
    and numpy + RationalMotion (with a bytecode cache, as an installed addon has)."""
    env = dict(os.environ, PYTHONPYCACHEPREFIX="/tmp/rm_bench_pycache")
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

    def run(code):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, env=env, cwd=root)
        return time.perf_counter() - t0
    run("import numpy, RationalMotion")                  # fill the bytecode cache
    tn = min(run("import numpy") for _ in range(repeat))
    tr = min(run("import numpy, RationalMotion") for _ in range(repeat))
    out = subprocess.run([sys.executable, "-X", "importtime", "-c",
                          "import numpy; import RationalMotion"], env=env, cwd=root,
                         capture_output=True, text=True).stderr
    own = [ln for ln in out.splitlines() if ln.rstrip().endswith("| RationalMotion")]
    cum = int(own[-1].split("|")[1]) / 1e6 if own else float("nan")
    mods = subprocess.run([sys.executable, "-c", "import sys, numpy; n = set(sys.modules); "
                           "import RationalMotion; print(sorted(set(sys.modules) - n))"],
                          env=env, cwd=root, capture_output=True, text=True).stdout.strip()
    return tn, tr, cum, mods


def main():
    print("## Float fast path (issue 11), core `rm.sweep` of a circle (best of 31)\n")
    print("| case | float, fresh [ms] | float, cached [ms] | exact, fresh [ms] "
          "| float Motion() [ms] |")
    print("|---|---:|---:|---:|---:|")
    for name, tf, tw, te, tc in bench_fast_path():
        print(f"| {name} | {tf * 1e3:.2f} | {tw * 1e3:.2f} | {te * 1e3:.1f} | {tc * 1e3:.2f} |")
    tn, tr, cum, mods = bench_import()
    print("\n## Import time (fresh interpreter, min of 7)\n")
    print("| `import numpy` [ms] | `import numpy, RationalMotion` [ms] | difference [ms] "
          "| `-X importtime` cumulative of RationalMotion [ms] |")
    print("|---:|---:|---:|---:|")
    print(f"| {tn * 1e3:.0f} | {tr * 1e3:.0f} | {(tr - tn) * 1e3:.0f} | {cum * 1e3:.1f} |")
    print(f"\nmodules loaded by `import RationalMotion` after numpy: {mods}\n")
    vec, loop = bench_evaluation()
    print("## Evaluation of 10^6 (t, point) pairs, generic motion m=6, k=2\n")
    print("| method | time [s] | ratio |")
    print("|---|---|---|")
    print(f"| `Motion.apply` vectorized | {vec:.3f} | 1 |")
    print(f"| plain per-point loop (extrapolated from 20000) | {loop:.1f} | {loop / vec:.0f} |")
    print()
    print("## Construction (normal form: exact gcds), exact Fraction vs float coefficients\n")
    print("| m | k | Motion exact [ms] | Motion float [ms] | sweep exact [ms] | sweep float [ms] |")
    print("|---|---|---|---|---|---|")
    for m, k, te, tf, se, sf in bench_construction():
        print(f"| {m} | {k} | {te * 1e3:.1f} | {tf * 1e3:.1f} | {se * 1e3:.1f} | {sf * 1e3:.1f} |")


if __name__ == "__main__":
    main()
