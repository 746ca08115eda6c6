"""Recognise a Bewegfläche in a document: a B-spline face -> Motion + profile + MotionSurface.

The converse of Folgerung 8 (seed 000 §5) on a face, e.g. one read from a STEP
file: :func:`make_recognition` runs :func:`RationalMotion.recognize` on the
face's B-spline surface and, when the face is a Bewegfläche, creates

- a Motion object holding the recovered motion (order m, class k of eq. 22;
  its range is the face's parameter range in the motion direction),
- a Part::Feature ``RecognisedProfile`` holding the profile (an exact
  B-spline edge: the face's first iso-curve in that direction) and, in its
  Recognition group, ``Direction``, ``Deviation`` and ``Source``,
- a MotionSurface of that profile under that motion, which reproduces the
  face (``Deviation`` says how well) and is edited through the motion.  A face
  joined from spans that parametrize one motion differently (e.g. a
  whole-motion sweep) is reproduced on its first piece (``Pieces`` says how
  many there are).

The creation is one undo step.  A face that is no Bewegfläche raises
ValueError stating the measured deviation, and nothing is created.

>>> from RationalMotion import app                                  # doctest: +SKIP
>>> motion, profile, surface = app.make_recognition(doc, (imported, "Face1"))  # doctest: +SKIP
>>> motion.Order, motion.Class                                       # doctest: +SKIP
(2, 1)
"""
import FreeCAD
import Part

import RationalMotion as rm
from . import part
from .make import make_motion, make_sweep, transaction, _document

__all__ = ["make_recognition", "recognition_face"]


def recognition_face(source):
    """The one B-spline face meant by ``source``, and a label for messages.

    ``source``: a Part.Face, a document object whose shape has exactly one
    face, ``(obj, "FaceN")``, or a Gui selection object (``.Object``,
    ``.SubElementNames``).
    """
    if isinstance(source, Part.Face):
        return source, "the face"
    obj, subs = None, []
    if hasattr(source, "Object") and hasattr(source, "SubElementNames"):
        obj, subs = source.Object, [s for s in source.SubElementNames if s]
    elif isinstance(source, (tuple, list)) and len(source) == 2 and hasattr(source[0], "Shape"):
        obj = source[0]
        subs = [source[1]] if isinstance(source[1], str) else list(source[1])
    elif hasattr(source, "Shape"):
        obj = source
    else:
        raise ValueError(f"make_recognition: expected a B-spline face, a document object with "
                         f"one face or (object, 'FaceN'), got {source!r}")
    label = getattr(obj, "Label", "the object")
    shape = obj.Shape
    faces = [shape.getElement(s) for s in subs if s.startswith("Face")] if subs else shape.Faces
    if len(faces) != 1:
        raise ValueError(f"make_recognition: {label} has {len(faces)} faces; select one "
                         "B-spline face (e.g. 'Face1')")
    return faces[0], (f"{label}.{subs[0]}" if subs else label)


def make_recognition(doc, source, tol=1e-9, name="Recognised"):
    """Recognise the Bewegfläche ``source`` and create its Motion, profile and MotionSurface.

    ``source``: see :func:`recognition_face`; ``tol``: relative to the face's
    size (:func:`RationalMotion.recognize`).  Returns ``(motion_obj,
    profile_obj, surface_obj)``; the Motion's ``Status`` and the surface's
    ``Status`` are "OK".  Raises ValueError (nothing created) when the face is
    not a B-spline face or not a Bewegfläche within ``tol``, with the measured
    deviation.
    """
    doc = _document(doc)
    face, label = recognition_face(source)
    try:
        surface = part.surface_from_face(face)
    except ValueError as e:
        raise ValueError(f"make_recognition: {label}: {e}; only B-spline faces can be "
                         "recognised (convert with Part > Convert to NURBS)") from None
    try:
        result = rm.recognize(surface, tol=tol)
    except ValueError as e:
        raise ValueError(f"make_recognition: {label} is {e}") from None
    (u0, u1), (v0, v1) = surface.domain
    t_range = (u0, u1) if result.direction == "u" else (v0, v1)
    if len(result.pieces) > 1:
        # spans with different parametrizations of one motion (e.g. a whole-motion sweep):
        # the objects hold the first piece, whose motion parameter is the face's
        t_range = result.pieces[0][0]
    with transaction(doc, "Recognise Bewegfläche"):
        # the profile first: that change makes the transaction pending, so make_motion and
        # make_sweep join it (one undo step) instead of opening their own
        profile_obj = doc.addObject("Part::Feature", f"{name}Profile")
        profile_obj.Shape = part.to_edge(result.profile)
        for prop, kind, doc_text in (
                ("Direction", "App::PropertyString", "the face parameter that is the motion "
                 "parameter t (u or v)"),
                ("Deviation", "App::PropertyFloat", "largest distance between the face and "
                 "the recognised motion's surface, relative to the face's size"),
                ("Source", "App::PropertyString", "the recognised face"),
                ("Pieces", "App::PropertyInteger", "number of parameter pieces of the face "
                 "(one motion, differently parametrized); the objects hold the first")):
            profile_obj.addProperty(kind, prop, "Recognition", doc_text)
            profile_obj.setEditorMode(prop, 1)
        profile_obj.Direction = result.direction
        profile_obj.Deviation = float(result.deviation)
        profile_obj.Source = label
        profile_obj.Pieces = len(result.pieces)
        motion_obj = make_motion(doc, result.motion, name=f"{name}Motion", t_range=t_range)
        surface_obj = make_sweep(doc, motion_obj, profile_obj, t_range=t_range, mode="faces",
                                 name=f"{name}Surface")
        doc.recompute()
    FreeCAD.Console.PrintMessage(
        f"RationalMotion: {label} is a Bewegfläche: order {result.order}, class "
        f"{result.klass}, motion along {result.direction}, deviation "
        f"{result.deviation:.2e}"
        + (f"; the objects hold the first of its {len(result.pieces)} parameter pieces, "
           f"t in [{t_range[0]:g}, {t_range[1]:g}]" if len(result.pieces) > 1 else "") + "\n")
    return motion_obj, profile_obj, surface_obj
