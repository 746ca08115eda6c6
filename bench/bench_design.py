"""Motion design bench: motions through poses, ours vs rational-linkages 3.0.1, one run.

    python3 bench/bench_design.py            (writes nothing; prints a markdown table)

rational-linkages (``MotionInterpolation.interpolate``, 2-4 poses, sympy + scipy) runs in
a throwaway venv in a subprocess, never as a project dependency:

    python3 -m venv /tmp/rl-venv && /tmp/rl-venv/bin/pip install rational-linkages==3.0.1

It is skipped with a message if /tmp/rl-venv is absent (RL_PYTHON overrides the path).
Pose error: the largest deviation of the rotation matrix and of the translation / model
size at the poses.  rational-linkages chooses the pose parameters itself: its error is
the smallest over t (a dense grid in t = tan(a), a in (-pi/2, pi/2), plus t = inf, then
golden-section refinement).  BLAS runs single-threaded (the bench machine is shared;
multi-threaded OpenBLAS made a 200x200 solve take 0.5 s under load).
"""
import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import json  # noqa: E402
import math  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import RationalMotion as rm  # noqa: E402
from RationalMotion import design  # noqa: E402
from RationalMotion.nurbs import NurbsCurve  # noqa: E402

RL_PYTHON = os.environ.get("RL_PYTHON", "/tmp/rl-venv/bin/python")

RL_SCRIPT = r'''
import json, sys, time, math
import numpy as np
from rational_linkages import MotionInterpolation, TransfMatrix
poses = [np.array(p) for p in json.loads(sys.stdin.read())]
T = [TransfMatrix.from_standard(p) for p in poses]
times = []
for _ in range(int(sys.argv[1]) if len(sys.argv) > 1 else 1):
    t0 = time.perf_counter()
    c = MotionInterpolation.interpolate(T)
    times.append(time.perf_counter() - t0)
C = np.array(c.coeffs, dtype=float)          # 8 x (d+1), highest degree first
def mats(tv, rev=False):
    cc = C[:, ::-1] if not rev else C        # lowest first; rev: s^d C(1/s)
    X = np.stack([np.polynomial.polynomial.polyval(tv, cc[i]) for i in range(8)], -1)
    P, D = X[..., :4], -X[..., 4:]           # rational-linkages P + eps D = ours P - eps D
    n2 = (P * P).sum(-1)
    p0, p1, p2, p3 = np.moveaxis(P, -1, 0)
    R = np.empty(P.shape[:-1] + (3, 3))
    R[..., 0, 0] = p0*p0 + p1*p1 - p2*p2 - p3*p3; R[..., 1, 1] = p0*p0 - p1*p1 + p2*p2 - p3*p3
    R[..., 2, 2] = p0*p0 - p1*p1 - p2*p2 + p3*p3
    R[..., 0, 1] = 2*(p1*p2 - p0*p3); R[..., 1, 0] = 2*(p1*p2 + p0*p3)
    R[..., 0, 2] = 2*(p1*p3 + p0*p2); R[..., 2, 0] = 2*(p1*p3 - p0*p2)
    R[..., 1, 2] = 2*(p2*p3 - p0*p1); R[..., 2, 1] = 2*(p2*p3 + p0*p1)
    R /= n2[..., None, None]
    # translation 2 Vec(D ~P) / |P|^2
    d0, d1, d2, d3 = np.moveaxis(D, -1, 0)
    v = np.stack([-d0*p1 + d1*p0 - d2*p3 + d3*p2, -d0*p2 + d1*p3 + d2*p0 - d3*p1,
                  -d0*p3 - d1*p2 + d2*p1 + d3*p0], -1)
    return R, 2 * v / n2[..., None]
size = max(np.linalg.norm(p[:3, 3]) for p in poses) or 1.0
def err(p, tv, rev=False):
    R, c = mats(np.atleast_1d(tv), rev)
    return np.maximum(np.abs(R - p[:3, :3]).max((-1, -2)), np.abs(c - p[:3, 3]).max(-1) / size)
grid = np.tan(np.linspace(-math.pi / 2, math.pi / 2, 40001)[1:-1])
worst = 0.0
for p in poses:
    e = err(p, grid)
    i = int(np.argmin(e))
    best = float(e[i])
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    g = (math.sqrt(5) - 1) / 2
    for _ in range(200):
        x1, x2 = b - g * (b - a), a + g * (b - a)
        if err(p, x1)[0] < err(p, x2)[0]:
            b = x2
        else:
            a = x1
    best = min(best, float(err(p, (a + b) / 2)[0]), float(err(p, 0.0, rev=True)[0]))
    worst = max(worst, best)
print(json.dumps({"time": min(times), "error": worst, "degree": int(C.shape[1] - 1)}))
'''


def rot(axis, ang):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(ang) * K + (1 - math.cos(ang)) * K @ K


def std(R, c):
    M = np.eye(4)
    M[:3, :3] = R
    M[:3, 3] = c
    return M


def random_poses(rng, n, identity_first=False):
    out = []
    R, c = np.eye(3), np.zeros(3)
    for i in range(n):
        if i or not identity_first:
            R = rot(rng.normal(size=3), rng.uniform(0.3, 1.5)) @ R
            c = c + rng.normal(size=3)
        out.append(std(R, c))
    return out


def pose_error(M, poses, params):
    size = max(np.linalg.norm(p[:3, 3]) for p in poses) or 1.0
    e = 0.0
    for p, t in zip(poses, params):
        R, c = M.pose(float(t))
        e = max(e, np.abs(R - p[:3, :3]).max(), np.abs(c - p[:3, 3]).max() / size)
    return e


def timed(f, reps=5):
    best = math.inf
    out = None
    for _ in range(reps):
        t0 = time.perf_counter()
        out = f()
        best = min(best, time.perf_counter() - t0)
    return best, out


def circle(r):
    s = math.sqrt(0.5)
    P = [(r, 0, 0), (r, r, 0), (0, r, 0), (-r, r, 0), (-r, 0, 0), (-r, -r, 0), (0, -r, 0),
         (r, -r, 0), (r, 0, 0)]
    return NurbsCurve(2, [0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1], P,
                      [1, s, 1, s, 1, s, 1, s, 1])


def run_rl(poses, reps=1, timeout=600):
    if not os.path.exists(RL_PYTHON):
        return None, f"skipped: {RL_PYTHON} absent (see the module docstring)"
    try:
        p = subprocess.run([RL_PYTHON, "-c", RL_SCRIPT, str(reps)],
                           input=json.dumps([q.tolist() for q in poses]),
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, f"did not finish in {timeout} s"
    if p.returncode != 0:
        return None, "failed: " + p.stderr.strip().splitlines()[-1]
    return json.loads(p.stdout.strip().splitlines()[-1]), ""


def main():
    rng = np.random.default_rng(42)
    rows = []
    print("| poses | method | time per call | pose error | order / degree |")
    print("|---|---|---|---|---|")
    for n in (3, 4):
        poses = random_poses(rng, n, identity_first=(n == 4))
        res, msg = run_rl(poses, reps=3 if n == 3 else 1)
        if res is None:
            print(f"| {n} | rational-linkages 3.0.1 | {msg} | | |")
        else:
            print(f"| {n} | rational-linkages 3.0.1 `interpolate` | {res['time'] * 1e3:.0f} ms | "
                  f"{res['error']:.1e} | motion polynomial degree {res['degree']} |")
        t, M = timed(lambda: design.interpolate(poses))
        print(f"| {n} | ours `design.interpolate` | {t * 1e3:.1f} ms | "
              f"{pose_error(M, poses, M.params):.1e} | m = {M.order}, k = {M.klass} |")
        rows.append(n)
    for n in (5, 10):
        poses = random_poses(rng, n)
        t, M = timed(lambda: design.interpolate(poses), reps=3)
        print(f"| {n} | ours `design.interpolate` | {t * 1e3:.1f} ms | "
              f"{pose_error(M, poses, M.params):.1e} | m = {M.order}, k = {M.klass} |")
    for n in (5, 10, 20, 50):
        poses = random_poses(rng, n)
        t, S = timed(lambda: design.spline(poses))
        print(f"| {n} | ours `design.spline` (C^2) | {t * 1e3:.1f} ms | "
              f"{pose_error(S, poses, S.params):.1e} | m = {S.order}, k = {S.klass}, "
              f"{n - 1} pieces |")
    poses = random_poses(rng, 20)
    prof = circle(0.3)

    def both():
        S = design.spline(poses)
        return rm.sweep(S, prof)
    t, surf = timed(both, reps=7)
    t_s, S = timed(lambda: design.spline(poses), reps=7)
    t_w, _ = timed(lambda: rm.sweep(S, prof), reps=7)
    print()
    print(f"20-keyframe spline + Bewegfläche of a circle: {t * 1e3:.1f} ms "
          f"(spline {t_s * 1e3:.1f} ms, sweep {t_w * 1e3:.1f} ms; goal <= 50 ms), "
          f"one NURBS surface with {surf.poles.shape[0]} x {surf.poles.shape[1]} poles")


if __name__ == "__main__":
    main()
