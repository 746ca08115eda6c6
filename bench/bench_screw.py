"""Screw-motion bench (pure core): poles vs deviation vs tol for the anchor case.

    python3 bench/bench_screw.py

A helix of pitch 2, height 6 (3 turns) and radius 5 swept by a circle of r = 0.5 (the
exact 7-pole rational circle, three 120-degree arcs, in the helix's normal plane).
Deviation: the largest distance of surface samples from the true tube, |dist(x, helix) -
r| (Newton's method on the helix), 40 samples per segment x 24 around the circle.
FreeCAD's Part.makeHelix + makePipeShell gives 210 poles and 2.3e-5 (MATH.md §7); the
FreeCAD-side runs (makePipeShell, PartDesign Helix, boolean cut) live with the
workbench.  Goal 1: <= 525 poles and <= 1.2e-6; goal 2: 1e-9 of r (5e-10) with <= 1000
poles.
"""
import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import math  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import RationalMotion as rm  # noqa: E402
from RationalMotion.nurbs import NurbsCurve  # noqa: E402
from RationalMotion.screw import segment_table  # noqa: E402

PITCH, HEIGHT, RADIUS, R_TUBE = 2.0, 6.0, 5.0, 0.5


def circle7(center, e1, e2, r):
    """The exact rational quadratic circle with 7 poles (three 120-degree arcs)."""
    c, e1, e2 = (np.asarray(x, float) for x in (center, e1, e2))
    P, W = [], []
    for i in range(7):
        a = i * math.pi / 3
        rr = r if i % 2 == 0 else 2 * r                   # r / cos(60 deg)
        P.append(c + rr * (math.cos(a) * e1 + math.sin(a) * e2))
        W.append(1.0 if i % 2 == 0 else 0.5)
    return NurbsCurve(2, [0, 0, 0, 1 / 3, 1 / 3, 2 / 3, 2 / 3, 1, 1, 1], P, W)


def tube_profile():
    T = np.array([0.0, RADIUS, PITCH / (2 * math.pi)])
    T /= np.linalg.norm(T)
    e1 = np.array([1.0, 0, 0])
    return circle7((RADIUS, 0, 0), e1, np.cross(T, e1), R_TUBE)


def helix_distance(X):
    c = PITCH / (2 * math.pi)
    ang = np.arctan2(X[:, 1], X[:, 0])
    th = ang + 2 * math.pi * np.round((X[:, 2] / c - ang) / (2 * math.pi))
    for _ in range(12):
        H = np.stack([RADIUS * np.cos(th), RADIUS * np.sin(th), c * th], 1)
        H1 = np.stack([-RADIUS * np.sin(th), RADIUS * np.cos(th), np.full_like(th, c)], 1)
        H2 = np.stack([-RADIUS * np.cos(th), -RADIUS * np.sin(th), np.zeros_like(th)], 1)
        th = th - ((H - X) * H1).sum(1) / ((H1 * H1).sum(1) + ((H - X) * H2).sum(1))
    H = np.stack([RADIUS * np.cos(th), RADIUS * np.sin(th), c * th], 1)
    return np.linalg.norm(X - H, axis=1)


def deviation(surf, breaks):
    u = np.concatenate([np.linspace(a, b, 42)[1:-1] for a, b in zip(breaks[:-1], breaks[1:])])
    v = np.linspace(0, 1, 24, endpoint=False)
    U, V = np.meshgrid(u, v)
    X = surf.evaluate(U.ravel(), V.ravel())
    return float(np.max(np.abs(helix_distance(X) - R_TUBE)))


def main():
    turns = HEIGHT / PITCH
    prof = tube_profile()
    print("| tol | segments x degree | u-poles | poles | certified bound | deviation | "
          "build (motion + sweep) |")
    print("|---|---|---|---|---|---|---|")
    for tol in (2.3e-5, 1.2e-6, 1e-7, 1e-8, 5e-10, 1e-11, 5e-13):
        t0 = time.perf_counter()
        S = rm.motions.screw(PITCH, turns=turns, tol=tol)
        t1 = time.perf_counter()
        surf = rm.sweep(S, prof)
        t2 = time.perf_counter()
        dev = deviation(surf, [float(b) for b in S.params])
        nu = surf.poles.shape[0]
        print(f"| {tol:.1e} | {S.segments} x {S.segment_degree} "
              f"({math.degrees(S.segment_angle):.1f} deg) | {nu} | {surf.pole_count} | "
              f"{S.max_axial_error:.2e} | {dev:.2e} | {(t1 - t0) * 1e3:.0f} + "
              f"{(t2 - t1) * 1e3:.1f} ms |")
    print()
    for tol in (1.2e-6, 5e-10):
        print(f"segment table for tol = {tol:g} (3 turns, pitch 2; u-poles = segments x degree "
              "+ 1, certified bound):")
        print("| degree | segments | segment angle | u-poles | poles (7-pole circle) | bound |")
        print("|---|---|---|---|---|---|")
        for r in segment_table(PITCH, 2 * math.pi * turns, tol):
            print(f"| {r['degree']} | {r['segments']} | {math.degrees(r['segment_angle']):.1f} "
                  f"deg | {r['u_poles']} | {7 * r['u_poles']} | {r['bound']:.2e} |")
        print()


if __name__ == "__main__":
    main()
