"""FreeCAD document objects of RationalMotion (needs FreeCAD; no Qt).

The console API for macros::

    import FreeCAD, RationalMotion as rm
    from RationalMotion import app
    motion = app.make_motion(doc, rm.motions.darboux())
    surface = app.make_sweep(doc, motion, sketch, t_range=(0, 1))
    surface.Shape.isValid()

``to_face``, ``to_edge``, ``to_shape`` and ``profile_from_shape`` (from
:mod:`.part`) convert between the pure-core NURBS and Part shapes.
"""
from .make import make_motion, make_sweep, make_trajectory, make_axodes  # noqa: F401
from .part import to_face, to_edge, to_shape, profile_from_shape  # noqa: F401
from .equiform_objects import make_equiform_motion, make_pole_plan  # noqa: F401
from .chain_objects import make_chain_envelope, make_evolutoid  # noqa: F401
from .recognition_object import make_recognition  # noqa: F401
from .make import make_keyframe_motion, make_helical_sweep  # noqa: F401

__all__ = ["make_motion", "make_sweep", "make_trajectory", "make_axodes",
           "to_face", "to_edge", "to_shape", "profile_from_shape",
           "make_equiform_motion", "make_pole_plan", "make_chain_envelope", "make_evolutoid",
           "make_recognition", "make_keyframe_motion",
           "make_helical_sweep"]
