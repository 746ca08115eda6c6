"""OCP/cadquery backend (RationalMotion/ocp.py), run in the cadquery venv:

    .venv-cq/bin/python -m pytest tests/ocp

Surfaces are checked against ``B(t) . p(v)`` computed here from the motion's
polynomials with a quaternion sandwich (MATH.md §1, eqs. 10-12); STEP files go
across to FreeCAD and back through ``freecadcmd`` subprocesses (FreeCAD's Part
and OCP link different OCC versions: never in one process).
"""
import json
import math
import os
import shutil
import subprocess
import sys
import textwrap
import warnings

import numpy as np
import pytest

OCP = pytest.importorskip("OCP", reason="needs OCP: run in .venv-cq (make test-ocp)")
cq = pytest.importorskip("cadquery")

import RationalMotion as rm                                       # noqa: E402
import RationalMotion.ocp as ro                                   # noqa: E402
from OCP.BRep import BRep_Tool                                    # noqa: E402
from OCP.BRepAdaptor import BRepAdaptor_Curve                     # noqa: E402
from OCP.BRepCheck import BRepCheck_Analyzer                      # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TESTS = os.path.join(ROOT, "tests")
if TESTS not in sys.path:
    sys.path.insert(0, TESTS)
from helpers import horner, qmul, moved_point                     # noqa: E402,F401
FREECADCMD = shutil.which("freecadcmd")


# ----------------------------------------------------------------------------- references
# horner, qmul and moved_point (B(t) . p by eqs. 10-12): tests/helpers.py
def ocp_curve_point(edge, u):
    p = BRepAdaptor_Curve(edge).Value(float(u))
    return np.array([p.X(), p.Y(), p.Z()])


def ocp_surface_point(face, u, v):
    p = BRep_Tool.Surface_s(face).Value(float(u), float(v))
    return np.array([p.X(), p.Y(), p.Z()])


# ----------------------------------------------------------------------------- profiles
def circle(cx=3.0, r=1.0, full=False):
    """Exact rational circle in the plane y = 0: (cx + r(1-s^2)/(1+s^2), 0, 2rs/(1+s^2))."""
    polys = [[1, 0, 1], [cx + r, 0, cx - r], [0], [0, 2 * r]]
    return rm.curve_from_homogeneous(polys, full=True) if full else \
        rm.curve_from_homogeneous(polys, (-1, 1))


def ellipse(cx=2.0, cy=1.0, a=1.5, b=0.7):
    polys = [[1, 0, 1], [cx + a, 0, cx - a], [cy, 2 * b, cy], [0]]
    return rm.curve_from_homogeneous(polys, full=True)


def line():
    return rm.NurbsCurve(1, [0, 0, 1, 1], [[1, 0, 0], [2, 1, 0.5]])


def bspline():
    return rm.NurbsCurve(3, [0, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 1],
                         [[1, 0, 0], [2, 1, 0], [2.5, 1, 1], [3, 0, 1], [4, 1, 0.5], [5, 0, 0]],
                         [1, 0.7, 1.2, 1, 0.9, 1])


PROFILES = {"circle_arc": circle, "full_circle": lambda: circle(full=True),
            "ellipse": ellipse, "line": line, "bspline": bspline}


def motions():
    out = [("darboux", rm.motions.darboux(), (-1, 2)),
           ("twin_crank", rm.motions.twin_crank(), (-1, 1)),
           ("roeschel_quartic", rm.motions.roeschel_quartic(), (-1, 1)),
           ("cubic_darboux", rm.motions.cubic_darboux(), (-1, 1))]
    out += [(f"generic({m},{k})", rm.motions.generic(m, k, seed=7 * m + k), (-1, 1))
            for m in (3, 5, 8) for k in range(m // 2 + 1)]
    return out


# ----------------------------------------------------------------------------- tests
@pytest.mark.parametrize("pname", sorted(PROFILES))
@pytest.mark.parametrize("mname,motion,t_range", motions(), ids=[c[0] for c in motions()])
def test_ocp_face_is_the_bewegflaeche(mname, motion, t_range, pname):
    curve = PROFILES[pname]()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")           # the straight-line profile warns
        S = rm.sweep(motion, curve, t_range=t_range)
    face = ro.to_face(S)
    assert BRepCheck_Analyzer(face).IsValid()
    edge = ro.to_edge(curve)
    ts = np.linspace(*map(float, t_range), 7)
    vs = np.linspace(*curve.domain, 7)
    ref = np.array([[moved_point(motion, ocp_curve_point(edge, v), t) for v in vs] for t in ts])
    got = np.array([[ocp_surface_point(face, t, v) for v in vs] for t in ts])
    size = np.ptp(ref.reshape(-1, 3), axis=0).max()
    assert np.abs(got - ref).max() <= 1e-10 * size
    # Folgerung 8 / MATH.md §2: (m + 1) x n poles per t-span
    bs = ro.to_bspline_surface(S)
    m = motion.order
    assert (bs.UDegree(), bs.VDegree()) == (m, curve.degree)
    assert bs.NbUPoles() == m * (bs.NbUKnots() - 1) + 1
    assert bs.NbVPoles() == len(curve.poles)


def test_to_cadquery_face_and_edge():
    S = rm.sweep(rm.motions.darboux(), circle(full=True), full=True)
    f = ro.to_cadquery(S)
    assert isinstance(f, cq.Face) and f.isValid()
    assert f.geomType() == "BSPLINE"
    assert f.Area() > 0
    e = cq.Edge(ro.to_edge(circle(full=True)))
    assert e.IsClosed()
    assert math.isclose(e.Length(), 2 * math.pi, rel_tol=1e-9)      # exact rational circle
    many = ro.to_cadquery([S, S])
    assert len(many) == 2


def test_type_errors():
    with pytest.raises(TypeError):
        ro.to_face("not a surface")
    with pytest.raises(TypeError):
        ro.write_step([object()], "/tmp/never.step")
    with pytest.raises(FileNotFoundError):
        ro.read_step("/nonexistent/x.step")


def test_step_round_trip_within_ocp(tmp_path):
    surfaces = [rm.sweep(rm.motions.twin_crank(), ellipse(), t_range=(-1, 1)),
                rm.sweep(rm.motions.darboux(), circle(full=True), full=True)]   # closed
    path = ro.write_step(surfaces, tmp_path / "two.step")
    back = ro.read_step(path)
    assert len(back) == 2
    for S, B in zip(surfaces, back):
        assert B.poles.shape == S.poles.shape
        assert np.abs(B.poles - S.poles).max() <= 1e-12 * np.abs(S.poles).max()
        assert np.abs(B.weights / S.weights - 1).max() <= 1e-12


# ----------------------------------------------------------------------------- FreeCAD <-> OCP
needs_freecad = pytest.mark.skipif(FREECADCMD is None and not os.environ.get("CI"),
                                   reason="freecadcmd not installed")


def run_freecad(script, tmp_path, **env):
    """Run ``script`` in a freecadcmd subprocess; it writes JSON to $RM_JSON_OUT."""
    assert FREECADCMD, "freecadcmd is not installed (apt-get install freecad-python3)"
    src = tmp_path / "rm_fc_script.py"
    out = tmp_path / "rm_fc_out.json"
    src.write_text(textwrap.dedent(script))
    e = {k: v for k, v in os.environ.items() if not k.startswith("VIRTUAL_ENV")}
    e.update({"RM_ROOT": ROOT, "RM_JSON_OUT": str(out)}, **env)
    proc = subprocess.run([FREECADCMD, str(src)], env=e, capture_output=True, text=True,
                          timeout=300, cwd=str(tmp_path))
    assert out.exists(), f"freecadcmd wrote no result\nstdout:\n{proc.stdout[-3000:]}\n" \
                         f"stderr:\n{proc.stderr[-3000:]}"
    data = json.loads(out.read_text())
    assert "error" not in data, data.get("error")
    return data


FC_PRELUDE = """
import json, os, sys, traceback
sys.path.insert(0, os.environ["RM_ROOT"])
def _dump(obj):
    with open(os.environ["RM_JSON_OUT"], "w") as f:
        json.dump(obj, f)
def _surf(s):
    return {"du": s.degree_u, "dv": s.degree_v, "ku": [float(x) for x in s.knots_u],
            "kv": [float(x) for x in s.knots_v], "poles": s.poles.tolist(),
            "weights": s.weights.tolist()}
"""


def as_surface(d):
    return rm.NurbsSurface(d["du"], d["dv"], d["ku"], d["kv"], np.array(d["poles"]),
                           np.array(d["weights"]))


@needs_freecad
def test_freecad_writes_ocp_reads(tmp_path):
    step = tmp_path / "from_freecad.step"
    data = run_freecad(FC_PRELUDE + """
try:
    import FreeCAD, Part
    import RationalMotion as rm
    from RationalMotion.app import part as P
    V = FreeCAD.Vector
    prof = P.profile_from_shape(Part.Ellipse(V(2, 1, 0), 1.5, 0.7).toShape())
    S1 = rm.sweep(rm.motions.twin_crank(), prof, t_range=(-1, 1))[0]
    S2 = rm.sweep(rm.motions.darboux(), prof, t_range=(-1, 2))[0]
    P.write_step([P.to_face(S1), P.to_face(S2)], os.environ["RM_STEP"])
    back = P.surfaces_from_shape(P.read_step(os.environ["RM_STEP"]))
    _dump({"exact": [_surf(S1), _surf(S2)], "freecad_read": [_surf(b) for b in back],
           "profile": {"poles": prof[0].poles.tolist(), "weights": prof[0].weights.tolist(),
                       "knots": [float(k) for k in prof[0].knots], "degree": prof[0].degree}})
except Exception:
    _dump({"error": traceback.format_exc()})
""", tmp_path, RM_STEP=str(step))
    ours = ro.read_step(step)
    assert len(ours) == 2 == len(data["freecad_read"])
    for B, F, E in zip(ours, map(as_surface, data["freecad_read"]),
                       map(as_surface, data["exact"])):
        # the same file parsed by two OCC versions: identical numbers
        assert np.array_equal(B.poles, F.poles)
        assert np.array_equal(B.weights, F.weights)
        assert np.array_equal(B.knots_u, F.knots_u) and np.array_equal(B.knots_v, F.knots_v)
        # and the exact data up to the file's decimal digits
        assert np.abs(B.poles - E.poles).max() <= 1e-12 * np.abs(E.poles).max()
        assert np.abs(B.weights / E.weights - 1).max() <= 1e-12
    # the surface read by OCP is still B(t) . p(v) (profile data from FreeCAD)
    pr = data["profile"]
    prof = rm.NurbsCurve(pr["degree"], pr["knots"], pr["poles"], pr["weights"])
    M = rm.motions.twin_crank()
    face = ro.to_face(ours[0])
    for t in np.linspace(-1, 1, 5):
        for v in np.linspace(*prof.domain, 5):
            ref = moved_point(M, prof.evaluate(v), t)
            assert np.linalg.norm(ocp_surface_point(face, t, v) - ref) <= 1e-10 * 10


@needs_freecad
def test_cadquery_writes_freecad_reads(tmp_path):
    M = rm.motions.generic(5, 2, seed=3)
    S = rm.sweep(M, bspline(), t_range=(-1, 1))
    Sc = rm.sweep(rm.motions.darboux(), circle(full=True), full=True)     # a closed surface
    step = tmp_path / "from_cadquery.step"
    cq.exporters.export(cq.Workplane().add(ro.to_cadquery(S)).add(ro.to_cadquery(Sc)),
                        str(step))
    assert step.stat().st_size > 0
    data = run_freecad(FC_PRELUDE + """
try:
    import Part
    from RationalMotion.app import part as P
    shape = P.read_step(os.environ["RM_STEP"])
    _dump({"surfaces": [_surf(s) for s in P.surfaces_from_shape(shape)],
           "valid": shape.isValid(), "faces": len(shape.Faces)})
except Exception:
    _dump({"error": traceback.format_exc()})
""", tmp_path, RM_STEP=str(step))
    assert data["valid"] and data["faces"] == 2
    fc = [as_surface(d) for d in data["surfaces"]]
    ours = ro.read_step(step)
    for F, B, E in zip(fc, ours, [S, Sc]):
        assert np.array_equal(F.poles, B.poles) and np.array_equal(F.weights, B.weights)
        assert np.abs(F.poles - E.poles).max() <= 1e-12 * np.abs(E.poles).max()
        assert np.abs(F.weights / E.weights - 1).max() <= 1e-12
    # the open one, evaluated in FreeCAD's numbers, is B(t) . p(v)
    F = fc[0]
    for t in np.linspace(-1, 1, 5):
        for v in np.linspace(0, 1, 5):
            ref = moved_point(M, bspline().evaluate(v), t)
            size = np.ptp(S.poles.reshape(-1, 3), axis=0).max()
            assert np.linalg.norm(F.evaluate(t, v) - ref) <= 1e-10 * size


def test_ocp_module_never_imports_freecad():
    code = "import RationalMotion.ocp as ro, RationalMotion as rm, sys; " \
           "ro.to_face(rm.sweep(rm.motions.darboux(), rm.NurbsCurve(1, [0,0,1,1], " \
           "[[1,0,0],[2,1,0]]), t_range=(0, 1))); print('FreeCAD' in sys.modules, " \
           "'Part' in sys.modules)"
    out = subprocess.run([sys.executable, "-W", "ignore", "-c", code], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert out.stdout.split()[-2:] == ["False", "False"], out.stderr
