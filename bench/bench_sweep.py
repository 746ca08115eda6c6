# Benchmark: the exact Bewegfläche (rm.sweep + to_face) vs FreeCAD's Part.makeLoft
# through N placed copies of the profile.
#
#   make bench        (= freecadcmd bench/bench_sweep.py; writes bench/results.md)
#
# One freecadcmd run, side by side, on the same motions and profiles:
#   - Darboux motion (m=2, k=1) over t in [-1, 2], circle profile;
#   - twin crank (m=4, k=2, Röschel case a) over t in [-1, 1], circle profile;
#   - generic(6, 2) over t in [-1, 1], circle profile.
# "ours": profile_from_shape + rm.sweep + to_face (MATH.md §2, exact);
# "loft N": N copies of the profile placed by B(t_i) at equally spaced t_i, Part.makeLoft.
# Build time: median of several repeats (time.perf_counter).  Deviation: the largest distance,
# relative to the model size (bounding-box diagonal), between the built surface and
# x(t, v) = B(t) . p(v): for ours on a dense (t, v) grid; for the loft both ways - points of
# the loft (dense in its own (u, v)) projected onto the exact face, and dense exact points
# measured against the loft shape (distToShape) - the larger one counts.
# A loft that fails ("profiles are inconsistent" etc.) is reported as FAILED, not a crash.
# Shells and solids (issue 11): the shell written from shared edges against the old sewing
# route and, for a closed 200-edge polygon in mode "solid", against a solid Loft through 16
# sections; large inputs (issue 13): a 2,000-edge polygon and a generic(24, 12) motion.
# FreeCAD imports this file as a module: no `if __name__ == "__main__"` guard.
import os
import re
import statistics
import sys
import time
import traceback
import warnings

import numpy as np

import FreeCAD
import Part

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

import RationalMotion as rm                       # noqa: E402
from RationalMotion.app import part as P          # noqa: E402

V = FreeCAD.Vector
OUT = os.environ.get("RM_BENCH_OUT", os.path.join(HERE, "results.md"))
REPEATS = int(os.environ.get("RM_BENCH_REPEATS", "5"))
NS = [8, 16, 32, 64]
GRID = int(os.environ.get("RM_BENCH_GRID", "41"))       # dense grid per direction
# RM_BENCH_PARTS=solid,large runs only those parts (core, many, solid, large)
PARTS = os.environ.get("RM_BENCH_PARTS", "core,many,solid,large").split(",")


def progress(msg):
    # freecadcmd buffers sys.stdout until the end; the original stream shows progress now
    print(msg, file=sys.__stdout__, flush=True)


def median_time(fn, repeats=REPEATS):
    times, result = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), result


def pose_placement(M, t):
    R, tr = M.pose(t)
    m = FreeCAD.Matrix()
    m.A11, m.A12, m.A13, m.A14 = R[0, 0], R[0, 1], R[0, 2], tr[0]
    m.A21, m.A22, m.A23, m.A24 = R[1, 0], R[1, 1], R[1, 2], tr[1]
    m.A31, m.A32, m.A33, m.A34 = R[2, 0], R[2, 1], R[2, 2], tr[2]
    return FreeCAD.Placement(m)


def exact_grid(M, curves, t_range, n=GRID):
    """Dense points of x(t, v) = B(t) . p(v), by the motion and the profile curves."""
    ts = np.linspace(float(t_range[0]), float(t_range[1]), n)
    pts = []
    for c in curves:
        P_ = c.evaluate(np.linspace(*c.domain, n))
        pts.append(M.apply_grid(P_, ts).reshape(-1, 3))
    return np.concatenate(pts)


def dist_to_faces(faces, pts, size):
    """Distances of points from a set of faces (untrimmed B-spline surfaces).

    Candidates are the faces whose bounding box, enlarged by 5 % of the model size,
    holds the point; the distance is the smallest projection distance onto their
    surfaces (GeomAPI_ProjectPointOnSurf via Surface.parameter), else distToShape.
    """
    boxes = []
    for f in faces:
        bb = f.BoundBox
        bb.enlarge(0.05 * size)
        boxes.append(bb)
    out = np.empty(len(pts))
    for i, p in enumerate(pts):
        v = V(*p)
        best = np.inf
        for f, bb in zip(faces, boxes):
            if not bb.isInside(v):
                continue
            try:
                s = f.Surface
                best = min(best, (s.value(*s.parameter(v)) - v).Length)
            except Exception:
                best = min(best, f.distToShape(Part.Vertex(v))[0])
        if not np.isfinite(best):
            best = min(f.distToShape(Part.Vertex(v))[0] for f in faces)
        out[i] = best
    return out


def surface_samples(face, n):
    u0, u1, v0, v1 = face.ParameterRange
    return np.array([[q.x, q.y, q.z] for q in
                     (face.Surface.value(u, v) for u in np.linspace(u0, u1, n)
                      for v in np.linspace(v0, v1, n))])


def pole_count(shape):
    n = 0
    for f in shape.Faces:
        s = f.Surface
        n += s.NbUPoles * s.NbVPoles if hasattr(s, "NbUPoles") else 0
    return n


def bench_ours(M, edge, t_range):
    def build():
        curves = P.profile_from_shape(edge)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            S = rm.sweep(M, curves, t_range=t_range)
        return curves, [P.to_face(s) for s in S]
    t, (curves, faces) = median_time(build)
    ref = exact_grid(M, curves, t_range)
    size = np.linalg.norm(np.ptp(ref, axis=0))
    # the face at the same (t, v) grid: u == t, v the profile's parameter
    n = GRID
    dev = 0.0
    ts = np.linspace(float(t_range[0]), float(t_range[1]), n)
    k = 0
    for c, f in zip(curves, faces):
        got = np.array([[q.x, q.y, q.z] for q in
                        (f.Surface.value(float(u), float(v)) for u in ts
                         for v in np.linspace(*c.domain, n))])
        exp = ref[k:k + n * n].reshape(n, n, 3)          # (t, v) order from apply_grid
        dev = max(dev, np.linalg.norm(got.reshape(n, n, 3) - exp, axis=2).max())
        k += n * n
    return {"time": t, "dev": dev / size, "poles": sum(pole_count(f) for f in faces),
            "faces": faces, "ref": ref, "size": size, "curves": curves}


def bench_loft(M, edge, t_range, N, exact):
    ts = np.linspace(float(t_range[0]), float(t_range[1]), N)
    places = [pose_placement(M, t) for t in ts]

    def build():
        wires = []
        for pl in places:
            e = edge.copy()
            e.Placement = pl.multiply(e.Placement)
            wires.append(Part.Wire([e]))
        return Part.makeLoft(wires, False, False, False)
    try:
        t, loft = median_time(build, repeats=max(1, REPEATS // 2))
    except Exception as exc:
        msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        msg = re.sub(r"^\d+(?=[A-Z])", "", msg)          # OCC's mangled class-name prefix
        return {"failed": msg}
    if loft.isNull() or not loft.Faces:
        return {"failed": "empty loft"}
    # loft -> exact: dense points of the loft in its own (u, v); exact -> loft: a
    # sub-grid of the dense exact points (x(t, v) = B(t) . p(v))
    per_face = GRID if len(loft.Faces) == 1 else 3
    lpts = np.concatenate([surface_samples(f, per_face) for f in loft.Faces])
    d1 = dist_to_faces(exact["faces"], lpts, exact["size"])
    sub = exact["ref"][::7] if len(exact["faces"]) == 1 else \
        exact["ref"][::max(1, len(exact["ref"]) // 400)]
    d2 = dist_to_faces(loft.Faces, sub, exact["size"])
    dev = max(d1.max(), d2.max()) / exact["size"]
    return {"time": t, "dev": dev, "poles": pole_count(loft)}


def many_edge_profile(n_edges=200, r=1.0, center=(3, 0, 0)):
    """A closed 200-edge profile in the plane y = 0: alternating arcs and lines (a 'gear')."""
    cx, _, cz = center
    k = n_edges // 2
    edges = []
    ang = np.linspace(0, 2 * np.pi, k + 1)
    pts = []
    for i in range(k):
        a0, a1 = ang[i], ang[i + 1]
        am = a0 + 0.6 * (a1 - a0)
        rr = r * (1.0 + 0.08 * (i % 2))
        p0 = V(cx + rr * np.cos(a0), 0, cz + rr * np.sin(a0))
        pm = V(cx + rr * np.cos(0.5 * (a0 + am)), 0, cz + rr * np.sin(0.5 * (a0 + am)))
        p1 = V(cx + rr * np.cos(am), 0, cz + rr * np.sin(am))
        pts.append((p0, pm, p1))
    for i in range(k):
        p0, pm, p1 = pts[i]
        q0 = pts[(i + 1) % k][0]
        edges.append(Part.Arc(p0, pm, p1).toShape())
        edges.append(Part.LineSegment(p1, q0).toShape())
    return Part.Wire(edges)


def polygon_wire(n, r=1.0, cx=3.0):
    """A closed regular n-gon in the plane y = 0."""
    ang = np.linspace(0, 2 * np.pi, n + 1)[:-1]
    pts = [V(cx + r * np.cos(a), 0, r * np.sin(a)) for a in ang]
    return Part.makePolygon(pts + [pts[0]])


def polygon_solid_rows(n=200, t_range=(-1, 2)):
    """Issue 11: a closed 200-edge polygon, mode="solid" (caps), against a solid Loft
    through 16 sections placed by the same motion, same run.  Ours is the whole chain a
    recompute runs (convert, sweep, shape with its validity check)."""
    name = f"{n}-edge closed polygon, solid, Darboux, t in [{t_range[0]}, {t_range[1]}]"
    M = rm.motions.darboux()
    wire = polygon_wire(n)

    def ours():
        curves = P.profile_from_shape(wire)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            S = rm.sweep(M, curves, t_range=t_range)
        return S, P.to_shape(S, "solid")
    t_ours, (S, solid) = median_time(ours, repeats=3)
    ok = solid.ShapeType == "Solid" and solid.isValid() and solid.Volume > 0
    progress(f"{name}: ours {t_ours:.3f} s, valid solid {ok}")
    faces = [P.to_face(s) for s in S]
    t_sew, _ = median_time(lambda: P._sewn_shape(faces, "solid", 10.0, 1e-7), repeats=1)
    progress(f"{name}: sewing route (shape step only) {t_sew:.3f} s")
    ts = np.linspace(float(t_range[0]), float(t_range[1]), 16)
    places = [pose_placement(M, t) for t in ts]

    def loft():
        wires = []
        for pl in places:
            w = wire.copy()
            w.Placement = pl.multiply(w.Placement)
            wires.append(w)
        return Part.makeLoft(wires, True, False, False)
    try:
        t_loft, lo = median_time(loft, repeats=1)
        loft_txt = f"{t_loft * 1e3:.1f}"
        loft_ok = lo.ShapeType == "Solid" and lo.isValid()
    except Exception as exc:
        t_loft, loft_txt, loft_ok = float("nan"), "FAILED", str(exc).strip()[:60]
    progress(f"{name}: loft-16 solid {loft_txt} ms, valid {loft_ok}")
    ratio = t_ours / t_loft if t_loft == t_loft else float("nan")
    return [(name, f"ours: convert + sweep + solid from shared edges ({ratio:.2f}x loft)",
             f"{t_ours * 1e3:.1f}", f"valid solid: {ok}, {len(solid.Faces)} faces", "-"),
            (name, "old route: sewShape of faces + caps (shape step only)",
             f"{t_sew * 1e3:.1f}", "-", "-"),
            (name, "Part.makeLoft, 16 sections, solid", loft_txt,
             f"valid solid: {loft_ok}", "-")]


def large_input_rows():
    """Issue 13: a 2,000-edge profile and a generic(24, 12) motion finish."""
    rows = []
    n = 2000
    wire = polygon_wire(n)
    M = rm.motions.darboux()
    T = time.perf_counter
    t0 = T()
    curves = P.profile_from_shape(wire)
    t1 = T()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        S = rm.sweep(M, curves, t_range=(-1, 2))
    t2 = T()
    solid = P.to_shape(S, "solid")
    t3 = T()
    ok = solid.ShapeType == "Solid" and solid.isValid()
    progress(f"{n} edges: convert {t1 - t0:.2f} s, sweep {t2 - t1:.2f} s, solid {t3 - t2:.2f} s")
    rows.append((f"{n}-edge closed polygon, solid, Darboux, t in [-1, 2]",
                 f"ours: convert {t1 - t0:.2f} s + sweep {t2 - t1:.2f} s + solid "
                 f"{t3 - t2:.2f} s", f"{(t3 - t0) * 1e3:.0f}",
                 f"valid solid: {ok}, {len(solid.Faces)} faces", "-"))
    t0 = T()
    G = rm.motions.generic(24, 12, seed=1)
    t1 = T()
    circle = P.profile_from_shape(Part.Circle(V(3, 0, 0), V(0, 1, 0), 1.0).toShape())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        S = rm.sweep(G, circle, t_range=(-1, 1))
    t2 = T()
    solid = P.to_shape(S, "solid")
    t3 = T()
    ok = solid.ShapeType == "Solid" and solid.isValid()
    progress(f"generic(24, 12): motion {t1 - t0:.2f} s, sweep {t2 - t1:.2f} s, "
             f"solid {t3 - t2:.2f} s")
    rows.append(("generic(24, 12) (m=24), circle, t in [-1, 1]",
                 f"ours: motion {t1 - t0:.2f} s + sweep {t2 - t1:.2f} s + solid "
                 f"{t3 - t2:.2f} s", f"{(t3 - t0) * 1e3:.0f}",
                 f"valid solid: {ok}, bidegree ({S[0].degree_u}, {S[0].degree_v})",
                 str(sum(s.pole_count for s in S))))
    return rows


def fmt_dev(d):
    return f"{d:.1e}"


def core_rows():
    circle = Part.Circle(V(3, 0, 0), V(0, 1, 0), 1.0).toShape()
    cases = [("Darboux (m=2, k=1), t in [-1, 2]", rm.motions.darboux(), (-1, 2), circle),
             ("twin crank (m=4, k=2), t in [-1, 1]", rm.motions.twin_crank(), (-1, 1), circle),
             ("generic(6, 2), t in [-1, 1]", rm.motions.generic(6, 2, seed=1), (-1, 1), circle)]
    rows = []
    for name, M, t_range, edge in cases:
        ours = bench_ours(M, edge, t_range)
        rows.append((name, "ours: exact sweep", f"{ours['time'] * 1e3:.2f}",
                     fmt_dev(ours["dev"]), str(ours["poles"])))
        progress(f"{name}: ours {ours['time'] * 1e3:.2f} ms, dev {ours['dev']:.2e}")
        for N in NS:
            lo = bench_loft(M, edge, t_range, N, ours)
            if "failed" in lo:
                rows.append((name, f"loft N={N}", "FAILED", lo["failed"], "-"))
            else:
                rows.append((name, f"loft N={N}", f"{lo['time'] * 1e3:.2f}",
                             fmt_dev(lo["dev"]), str(lo["poles"])))
            progress(f"   loft N={N}: {rows[-1][2:]}")
    return rows


def many_edge_rows():
    rows = []
    # a profile with 200 edges: conversion, sweep and faces, then sewing into one shell
    wire = many_edge_profile(200)
    M = rm.motions.darboux()
    t_conv, curves = median_time(lambda: P.profile_from_shape(wire), repeats=3)
    progress(f"200 edges: conversion {t_conv:.3f} s")

    def sweep_faces():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            S = rm.sweep(M, curves, t_range=(-1, 2))
        return S, [P.to_face(s) for s in S]
    t_sweep, (S, faces) = median_time(sweep_faces, repeats=3)
    progress(f"200 edges: sweep + faces {t_sweep:.3f} s")
    t_shell, shell = median_time(lambda: P.to_shape(S, "shell"), repeats=3)
    progress(f"200 edges: shared-edge shell {t_shell:.3f} s")
    t_sew, _ = median_time(lambda: P._sewn_shape(faces, "shell", 10.0, 1e-7), repeats=1)
    progress(f"200 edges: sewing (the old route) {t_sew:.3f} s")
    ref = exact_grid(M, curves, (-1, 2), n=9)
    size = np.linalg.norm(np.ptp(ref, axis=0))
    dev, k = 0.0, 0
    for c, f in zip(curves, faces):
        for t in np.linspace(-1, 2, 9):
            for v in np.linspace(*c.domain, 9):
                q = f.Surface.value(float(t), float(v))
                dev = max(dev, np.linalg.norm(np.array([q.x, q.y, q.z]) - ref[k]))
                k += 1
    rows.append(("200-edge profile, Darboux, t in [-1, 2]",
                 "ours: convert + sweep + 200 faces",
                 f"{(t_conv + t_sweep) * 1e3:.1f}", fmt_dev(dev / size),
                 str(sum(pole_count(f) for f in faces))))
    rows.append(("200-edge profile, Darboux, t in [-1, 2]",
                 "ours: + one shell from shared edges (checked)",
                 f"{(t_conv + t_sweep + t_shell) * 1e3:.1f}",
                 f"{len(shell.Shells) if shell.ShapeType == 'Compound' else 1} shell, "
                 f"{len(shell.Faces)} faces", "-"))
    rows.append(("200-edge profile, Darboux, t in [-1, 2]",
                 "old route: + sewShape into one shell", f"{(t_conv + t_sweep + t_sew) * 1e3:.1f}",
                 "-", "-"))
    lo = bench_loft(M, wire, (-1, 2), 16, {"faces": faces, "ref": ref, "size": size})
    progress(f"200 edges: loft {lo}")
    rows.append(("200-edge profile, Darboux, t in [-1, 2]", "loft N=16",
                 "FAILED" if "failed" in lo else f"{lo['time'] * 1e3:.1f}",
                 lo.get("failed", fmt_dev(lo.get("dev", float("nan")))),
                 "-" if "failed" in lo else str(lo["poles"])))
    return rows


def main():
    rows = []
    for part, fn in (("core", core_rows), ("many", many_edge_rows),
                     ("solid", polygon_solid_rows), ("large", large_input_rows)):
        if part in PARTS:
            rows += fn()

    header = ("| case | method | build time [ms] | max. rel. deviation | poles |\n"
              "|---|---|---:|---:|---:|\n")
    table = header + "".join(f"| {' | '.join(r)} |\n" for r in rows)
    info = (f"FreeCAD {'.'.join(FreeCAD.Version()[:3])}, numpy {np.__version__}, "
            f"{os.cpu_count()} cores; median of {REPEATS} repeats (loft: "
            f"{max(1, REPEATS // 2)}); deviation relative to the bounding-box diagonal, "
            f"dense {GRID} x {GRID} grids.")
    text = ("# Bench: exact Bewegfläche vs Part.makeLoft\n\n"
            "`make bench` (bench/bench_sweep.py, one freecadcmd run).\n\n" + info +
            "\n\n" + table)
    with open(OUT, "w") as f:
        f.write(text)
    print("\n" + table)
    print(f"wrote {OUT}")


try:
    main()
except Exception:
    traceback.print_exc()
    raise
