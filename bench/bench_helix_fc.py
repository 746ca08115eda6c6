"""Helical sweeps in FreeCAD, side by side in one run (issue 10's anchor case).

    freecadcmd bench/bench_helix_fc.py

A helix of pitch 2, height 6 (3 turns) and radius 5, swept by a circle of r = 0.5:

* Part:  ``Part.makeHelix`` + ``makePipeShell`` (Frenet), the circle normal to the helix;
* PartDesign Helix (AdditiveHelix) of the circle in the meridian plane (XZ);
* ours:  ``app.make_helical_sweep`` (rm.motions.screw + rm.sweep), both profiles, at
  several tolerances.

Deviation, measured independently of every construction on a dense grid of the faces'
own points (``Face.valueAt``): for the tube (circle normal to the helix),
``|distance to the helix - r|`` (Newton on the helix parameter); for the meridian
circle, the distance in the meridian section after undoing the screw, ``|dist((rho, z -
h phi / 2 pi), circle) - r|``.  Poles: sum of U x V poles of the B-spline faces (caps
excluded).  Time: the build of the solid (best of 3).  Boolean: ``cylinder(r = 5,
h = 6).cut(solid)`` is valid with closed shells.
"""
import math
import os
import sys
import time

import numpy as np

import FreeCAD
import Part

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from RationalMotion import app                                   # noqa: E402

V = FreeCAD.Vector
PITCH, HEIGHT, R, r = 2.0, 6.0, 5.0, 0.5
TURNS = HEIGHT / PITCH


def vec(v):
    return np.array([v.x, v.y, v.z])


def helix_distance(p):
    c = PITCH / (2 * math.pi)
    th0 = math.atan2(p[1], p[0])
    k = round((p[2] / c - th0) / (2 * math.pi))
    best = math.inf
    for th in (th0 + 2 * math.pi * (k + j) for j in (-1, 0, 1)):
        for _ in range(40):
            x = np.array([R * math.cos(th), R * math.sin(th), c * th])
            dx = np.array([-R * math.sin(th), R * math.cos(th), c])
            ddx = np.array([-R * math.cos(th), -R * math.sin(th), 0.0])
            step = ((x - p) @ dx) / (dx @ dx + (x - p) @ ddx)
            th -= step
            if abs(step) < 1e-16:
                break
        x = np.array([R * math.cos(th), R * math.sin(th), c * th])
        best = min(best, float(np.linalg.norm(x - p)))
    return best


def tube_distance(p):
    return abs(helix_distance(p) - r)


def meridian_distance(p):
    rho = math.hypot(p[0], p[1])
    phi = math.atan2(p[1], p[0])
    z = p[2] - PITCH * phi / (2 * math.pi)
    z -= PITCH * round(z / PITCH)
    return min(abs(math.hypot(rho - R, z - k * PITCH) - r) for k in (-1, 0, 1))


def deviation(shape, measure, nu=240, nv=24):
    worst = 0.0
    for f in shape.Faces:
        if type(f.Surface).__name__ == "Plane":
            continue
        u0, u1, v0, v1 = f.ParameterRange
        for u in np.linspace(u0, u1, nu):
            for v in np.linspace(v0, v1, nv):
                worst = max(worst, measure(vec(f.valueAt(u, v))))
    return worst


def poles(shape):
    n = 0
    for f in shape.Faces:
        s = f.Surface
        if hasattr(s, "NbUPoles"):
            n += s.NbUPoles * s.NbVPoles
    return n


def cut_ok(solid):
    try:
        cyl = Part.makeCylinder(R, HEIGHT + 2, V(0, 0, -1))
        res = cyl.cut(solid)
        return bool(res.isValid() and res.Solids and all(s.isClosed() for s in res.Shells))
    except Exception:
        return False


def best_of(fn, n=3):
    best, out = math.inf, None
    for _ in range(n):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def tangent_rotation():
    return FreeCAD.Rotation(V(0, 0, 1), V(0, R, PITCH / (2 * math.pi)))


def part_frenet():
    helix = Part.makeHelix(PITCH, HEIGHT, R)
    circle = Part.Wire([Part.Circle(V(R, 0, 0), tangent_rotation().multVec(V(0, 0, 1)),
                                    r).toShape()])
    sweep = Part.Wire(helix.Edges).makePipeShell([circle], True, True)
    return sweep


def partdesign_helix(doc):
    body = doc.addObject("PartDesign::Body", "Body")
    sk = body.newObject("Sketcher::SketchObject", "Profile")
    sk.Support = (doc.getObject("XZ_Plane") or body.Origin.OriginFeatures[4], [""])
    sk.MapMode = "FlatFace"
    sk.addGeometry(Part.Circle(V(R, 0, 0), V(0, 0, 1), r))
    doc.recompute()
    hx = body.newObject("PartDesign::AdditiveHelix", "Helix")
    hx.Profile = sk
    hx.ReferenceAxis = (sk, ["V_Axis"])
    hx.Pitch = PITCH
    hx.Height = HEIGHT
    return body, hx


def ours(doc, profile, tol, name):
    h = app.make_helical_sweep(doc, profile, pitch=PITCH, turns=TURNS,
                               axis=((0, 0, 0), (0, 0, 1)), tolerance=tol, mode="solid",
                               name=name)

    def rebuild():
        h.touch()
        doc.recompute()
        return h.Shape
    t, shape = best_of(rebuild)
    return h, t, shape


def main():
    doc = FreeCAD.newDocument("BenchHelix")
    rows = []
    t, s = best_of(part_frenet)
    rows.append(("Part makeHelix + makePipeShell (Frenet), tube", deviation(s, tube_distance),
                 poles(s), t, cut_ok(s), s.isValid()))
    body, hx = partdesign_helix(doc)
    try:
        def rebuild_pd():
            hx.touch()
            doc.recompute()
            return hx.Shape
        t, s = best_of(rebuild_pd)
        rows.append(("PartDesign AdditiveHelix, meridian circle",
                     deviation(s, meridian_distance), poles(s), t, cut_ok(s), s.isValid()))
    except Exception as e:            # report, do not stop the comparison
        rows.append((f"PartDesign AdditiveHelix failed: {e}", float("nan"), 0, 0, False,
                     False))
    tube = doc.addObject("Part::Circle", "Tube")
    tube.Radius = r
    tube.Placement = FreeCAD.Placement(V(R, 0, 0), tangent_rotation())
    merid = doc.addObject("Part::Circle", "Meridian")
    merid.Radius = r
    merid.Placement = FreeCAD.Placement(V(R, 0, 0), FreeCAD.Rotation(V(1, 0, 0), 90))
    doc.recompute()
    for tol in (2e-5, 1e-6, 5e-10):
        h, t, s = ours(doc, tube, tol, f"OursTube{tol:g}")
        rows.append((f"ours, tube, tol {tol:g}", deviation(s, tube_distance), poles(s), t,
                     cut_ok(s), s.isValid() and h.Status == "OK"))
    h, t, s = ours(doc, merid, 1e-6, "OursMeridian")
    rows.append(("ours, meridian circle, tol 1e-06", deviation(s, meridian_distance),
                 poles(s), t, cut_ok(s), s.isValid() and h.Status == "OK"))
    print("\n| construction | deviation | dev / r | poles | build ms | valid | cut ok |")
    print("|---|---|---|---|---|---|---|")
    for name, dev, npol, t, ok, valid in rows:
        print(f"| {name} | {dev:.2g} | {dev / r:.2g} | {npol} | {1e3 * t:.1f} | "
              f"{'yes' if valid else 'no'} | {'yes' if ok else 'no'} |")
    print(f"\nours: {h.Info}")
    FreeCAD.closeDocument(doc.Name)


main()
