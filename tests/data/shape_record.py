"""shape_record(shape): what identifies a Part shape, as JSON data (tests/data, issue 14).

Used by make_all_objects_v1.py when it saves the old document, and by
tests/freecad/test_fc_old_files.py when it compares the reopened one.
"""


def _vec(p):
    return [float(p.x), float(p.y), float(p.z)]


def shape_record(shape):
    """What identifies a shape: its measures, and per face/edge its NURBS data or samples.

    B-spline faces and edges give poles, weights, degrees and knots; other geometry (the
    pole plan's lines and circles, points) gives points at fixed parameters.
    """
    if shape.isNull():
        return {"null": True}
    bb = shape.BoundBox
    rec = {"null": False, "valid": bool(shape.isValid()),
           "counts": [len(shape.Solids), len(shape.Shells), len(shape.Faces),
                      len(shape.Edges), len(shape.Vertexes)],
           "area": float(shape.Area), "volume": float(shape.Volume),
           "length": float(shape.Length),
           "bbox": [bb.XMin, bb.YMin, bb.ZMin, bb.XMax, bb.YMax, bb.ZMax],
           "faces": [], "edges": [], "vertexes": [_vec(v.Point) for v in shape.Vertexes]}
    for f in shape.Faces:
        s = f.Surface
        if s.TypeId == "Part::GeomBSplineSurface":
            rec["faces"].append({
                "type": "bspline", "degrees": [s.UDegree, s.VDegree],
                "poles": [[_vec(p) for p in row] for row in s.getPoles()],
                "weights": [list(map(float, row)) for row in s.getWeights()],
                "uknots": list(s.getUKnots()), "umults": list(s.getUMultiplicities()),
                "vknots": list(s.getVKnots()), "vmults": list(s.getVMultiplicities())})
        else:
            u0, u1, v0, v1 = f.ParameterRange
            rec["faces"].append({
                "type": s.TypeId, "points": [
                    _vec(f.valueAt(u0 + (u1 - u0) * i / 2, v0 + (v1 - v0) * j / 2))
                    for i in range(3) for j in range(3)]})
    if not shape.Faces:
        for e in shape.Edges:
            c = e.Curve
            if c.TypeId == "Part::GeomBSplineCurve":
                rec["edges"].append({
                    "type": "bspline", "degree": c.Degree,
                    "poles": [_vec(p) for p in c.getPoles()],
                    "weights": list(map(float, c.getWeights())),
                    "knots": list(c.getKnots()), "mults": list(c.getMultiplicities())})
            else:
                a, b = e.ParameterRange
                rec["edges"].append({"type": c.TypeId,
                                     "points": [_vec(e.valueAt(a + (b - a) * i / 4))
                                                for i in range(5)]})
    return rec
