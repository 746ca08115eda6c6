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
import importlib

# name -> submodule; loaded on first use, so `import RationalMotion.app` stays light (the
# chain, pole-plan and design objects cost a few hundred ms nobody needs for a first
# Bewegfläche).  Saved files name the proxies' own modules, which import as before.
_LAZY = {
    "make_motion": "make", "make_sweep": "make", "make_trajectory": "make",
    "make_axodes": "make", "make_keyframe_motion": "make", "make_helical_sweep": "make",
    "to_face": "part", "to_edge": "part", "to_shape": "part", "profile_from_shape": "part",
    "make_equiform_motion": "equiform_objects", "make_pole_plan": "equiform_objects",
    "make_chain_envelope": "chain_objects", "make_evolutoid": "chain_objects",
    "make_recognition": "recognition_object",
}

__all__ = list(_LAZY)


def __getattr__(name):
    if name in _LAZY:
        value = getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
