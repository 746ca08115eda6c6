# The worked examples of RationalMotion (issue 14), one FreeCAD document each:
#
#   cd <repository root> && freecadcmd resources/examples/make_examples.py
#
# writes into resources/examples/ (or $RM_EXAMPLES_OUT):
#   darboux.FCStd      the Darboux motion (seed 000 §4, m = 2, k = 1): a Bewegfläche, the
#                      trajectories of three points (planar conics), and its split into the
#                      spherical part + the origin's path, and into a planar elliptic motion +
#                      a harmonic axial oscillation (RationalMotion.decomposition)
#   twin_crank.FCStd   the spherical twin crank (Röschel's case a without translation,
#                      m = 4, k = 2) with its fixed and moving axodes: two congruent
#                      quadratic cones (seed 000 §6)
#   astroid.FCStd      the astroid as the envelope of a chain (seed 001), its evolute (an
#                      astroid twice as large, turned by 45 degrees) and the chain's links at
#                      phi = 0.6
#   pole_plan5.FCStd   a pole plan of five systems (the fixed frame and four equiform
#                      motions) like Abb. 4 of seed 002, with rho4 = 1 and sigma4 = 225 deg
#                      (the paper's data for Sigma_1..Sigma_3 are not in the OCR)
#
# tests/freecad/test_fc_examples.py opens each file, recomputes it and checks it.  FreeCAD
# imports this file as a module (no `if __name__ == "__main__"`), and freecadcmd swallows
# exit codes: check that the files were written.
import cmath
import math
import os
import sys
import traceback

import FreeCAD

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

OUT = os.environ.get("RM_EXAMPLES_OUT", HERE)
V = FreeCAD.Vector

# the four moving systems of the pole plan: c_k = a'(0)/a(0) = rho_k e^{i sigma_k}
# (seed 002, eq. 2.2) and the poles p_k = b - b' a / a' at t = 0
POLE_PLAN = [  # (rho, sigma in degrees, pole)
    (1.0, 90.0, complex(-2, 0)),
    (0.5, 30.0, complex(1.5, -1)),
    (2.0, 150.0, complex(0.5, 2)),
    (1.0, 225.0, complex(2, 1.5)),          # rho4 = 1, sigma4 = 225 degrees
]
ASTROID = [(1, -1, 0)]                      # chain links (length, rate, phase): the astroid
CHAIN_PHI = 0.6


def say(msg):
    print(msg, flush=True)


def profile_sketch(doc, name="Profile"):
    import Part
    import Sketcher
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.Placement = FreeCAD.Placement(V(3, 0, 0), FreeCAD.Rotation(V(1, 0, 0), 90))
    sk.addGeometry(Part.Circle(V(0, 0, 0), V(0, 0, 1), 1.0))
    sk.addConstraint(Sketcher.Constraint("Radius", 0, 1.0))
    doc.recompute()
    return sk


def edge_feature(doc, name, shape, label=None):
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = shape
    if label:
        obj.Label = label
    return obj


def darboux(doc):
    import RationalMotion as rm
    from RationalMotion import app
    from RationalMotion.app import part
    from RationalMotion.decomposition import darboux_decomposition
    t_range = (-2, 2)
    M = rm.motions.darboux()
    mobj = app.make_motion(doc, M, name="Darboux", t_range=t_range)
    app.make_sweep(doc, mobj, profile_sketch(doc), t_range=t_range, mode="faces",
                   name="Bewegflaeche")
    for i, p in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 1)]):
        app.make_trajectory(doc, mobj, p, t_range=t_range, name=f"Trajectory{i}")
    spherical, translation = M.split(t_range)
    app.make_motion(doc, spherical, name="SphericalPart", t_range=t_range)
    edge_feature(doc, "OriginPath", part.to_edge(translation), "Translation part (origin path)")
    D = darboux_decomposition(M)
    app.make_motion(doc, D.planar, name="EllipticPart", t_range=t_range)
    app.make_motion(doc, D.oscillation, name="AxialOscillation", t_range=t_range)
    say(f"darboux: axis {D.axis.round(6).tolist()}, oscillation amplitude {D.amplitude:.6g}")


def twin_crank(doc):
    import RationalMotion as rm
    from RationalMotion import app
    M = rm.motions.twin_crank(v1=(0,), v2=(0,), v3=(0,))       # the spherical twin crank
    mobj = app.make_motion(doc, M, name="TwinCrank", t_range=(-2, 2))
    mobj.Time = 0.5
    app.make_axodes(doc, mobj, t_range=(-2, 2), name="Axodes")


def astroid(doc):
    import Part
    from RationalMotion.app import chain_objects as co
    env = co.make_chain_envelope(doc, ASTROID, name="Astroid")
    co.make_evolutoid(doc, env, math.pi / 2, name="Evolute")
    # the chain at phi: link vectors r e^{i(w phi + d)} (seed 001) and the line T through
    # the end point, which envelopes the astroid
    z, pts = 0j, [V(0, 0, 0)]
    for r, w, d in ASTROID:
        z += r * cmath.exp(1j * (w * CHAIN_PHI + d))
        pts.append(V(z.real, z.imag, 0))
    edges = [Part.LineSegment(a, b).toShape() for a, b in zip(pts[:-1], pts[1:])]
    t = cmath.exp(1j * (CHAIN_PHI + math.pi / 2))
    edges.append(Part.LineSegment(V(z.real - 2 * t.real, z.imag - 2 * t.imag, 0),
                                  V(z.real + 2 * t.real, z.imag + 2 * t.imag, 0)).toShape())
    edge_feature(doc, "Chain", Part.Compound(edges), f"Chain at phi = {CHAIN_PHI}")


def pole_plan5(doc):
    from RationalMotion.app import equiform_objects as eo
    motions = []
    for k, (rho, sigma, pole) in enumerate(POLE_PLAN, start=1):
        c = cmath.rect(rho, math.radians(sigma))
        # a = 1 + c t, b = b0 + b1 t with p = b0 - b1 / c  ->  b1 = c (b0 - p); b0 = 0
        a = [1, c]
        b = [0, -c * pole]
        motions.append(eo.make_equiform_motion(doc, a, b, name=f"Sigma{k}"))
    eo.make_pole_plan(doc, motions, t=0.0, name="PolePlan", show_apollonius=False)


EXAMPLES = {"darboux": darboux, "twin_crank": twin_crank, "astroid": astroid,
            "pole_plan5": pole_plan5}


def build(name, fill):
    doc = FreeCAD.newDocument(name)
    fill(doc)
    doc.recompute()
    for obj in doc.Objects:
        status = str(getattr(obj, "Status", "OK"))
        if not status.startswith("OK"):
            raise RuntimeError(f"{name}: {obj.Name} was not built: {status}")
        if hasattr(obj, "Shape") and obj.TypeId != "Sketcher::SketchObject" and \
                not obj.Shape.isNull() and not obj.Shape.isValid():
            raise RuntimeError(f"{name}: {obj.Name} has an invalid shape")
    path = os.path.join(OUT, f"{name}.FCStd")
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    say(f"wrote {path}")


try:
    os.makedirs(OUT, exist_ok=True)
    only = os.environ.get("RM_EXAMPLES")
    for _name, _fill in EXAMPLES.items():
        if not only or _name in only.split(","):
            build(_name, _fill)
except Exception:
    FreeCAD.Console.PrintError(traceback.format_exc())
    print(traceback.format_exc(), file=sys.stderr, flush=True)
