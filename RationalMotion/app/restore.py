"""Give RationalMotion objects their proxies back after a FreeCAD without the workbench.

A FreeCAD that cannot import RationalMotion opens our documents with every shape and
property intact (the objects are plain Part/App FeaturePython objects), but it cannot
load the proxies - and when it saves the document, the proxies are written as ``None``
with no module or class.  The objects would then stay dead shapes forever.  Every other
piece of data survives, so the type of each object can be recognised by the properties
only that type has (``SIGNATURES``); :func:`restore_proxies` attaches a fresh proxy of
that class (as unpickling would: no ``__init__``, then ``onDocumentRestored``) and, in
the GUI, its view provider.  ``Init.py`` calls it when a document becomes active, so
reopening such a file with the workbench restores the parametric behaviour.

>>> sorted(SIGNATURES)[:3]
['Axodes', 'ChainEnvelope', 'EquiformMotion']
"""
import importlib

# Type -> (module, class, the properties that identify it)
SIGNATURES = {
    "Motion": ("RationalMotion.app.motion_object", "MotionProxy",
               {"D0", "D1", "D2", "D3", "V0", "V1", "V2", "V3", "Family", "FixedFrame"}),
    "MotionSurface": ("RationalMotion.app.surface_object", "MotionSurfaceProxy",
                      {"Motion", "Profile", "TStart", "TEnd", "WholeMotion", "Mode"}),
    "Trajectory": ("RationalMotion.app.trajectory_object", "TrajectoryProxy",
                   {"Motion", "Point", "Position", "TStart", "TEnd", "WholeMotion"}),
    "Axodes": ("RationalMotion.app.axodes_object", "AxodesProxy",
               {"Motion", "Which", "Length", "TStart", "TEnd", "Time"}),
    "EquiformMotion": ("RationalMotion.app.equiform_objects", "EquiformMotionProxy",
                       {"A", "B", "D", "Pole", "SpiralConstant", "Time"}),
    "PolePlan": ("RationalMotion.app.equiform_objects", "PolePlanProxy",
                 {"Motions", "ShowCircles", "ShowApollonius", "ShowTargetLines", "Systems"}),
    "ChainEnvelope": ("RationalMotion.app.chain_objects", "ChainEnvelopeProxy",
                      {"Links", "Offset", "WholeCurve", "PhiStart", "PhiEnd", "Degree"}),
    "Evolutoid": ("RationalMotion.app.chain_objects", "EvolutoidProxy",
                  {"Source", "Beta", "Iterations", "Tolerance", "Exact", "Degree"}),
    "KeyframeMotion": ("RationalMotion.app.keyframe_object", "KeyframeMotionProxy",
                       {"Keyframes", "Poses", "Kind", "Continuity", "Closed",
                        "Parametrization"}),
    "HelicalSweep": ("RationalMotion.app.helical_object", "HelicalSweepProxy",
                     {"Profile", "AxisSource", "Pitch", "Handedness", "Tolerance",
                      "AxialError"}),
}


def recognise(obj):
    """The RationalMotion type of a proxy-less FeaturePython ``obj``, or None."""
    props = set(obj.PropertiesList)
    if "Status" not in props:
        return None
    found = [t for t, (_m, _c, sig) in SIGNATURES.items() if sig <= props]
    # the most specific signature wins (none is a subset of another today)
    found.sort(key=lambda t: -len(SIGNATURES[t][2]))
    return found[0] if found else None


def orphans(doc):
    """FeaturePython objects of ``doc`` without a proxy (cheap: no package import)."""
    return [o for o in doc.Objects
            if o.TypeId in ("App::FeaturePython", "Part::FeaturePython",
                            "Part::Part2DObjectPython")
            and getattr(o, "Proxy", None) is None]


def restore_proxies(doc):
    """Attach the proxy (and in the GUI the view provider) to every recognised object of
    ``doc`` that has none; returns ``{name: type}`` of the restored objects.  Nothing is
    recomputed: the stored shapes stay until an input changes."""
    import FreeCAD
    restored = {}
    for obj in orphans(doc):
        kind = recognise(obj)
        if kind is None:
            continue
        module, cls_name, _sig = SIGNATURES[kind]
        try:
            cls = getattr(importlib.import_module(module), cls_name)
            proxy = cls.__new__(cls)
            proxy.loads({"Type": kind, "Version": getattr(cls, "Version", 1)})
            obj.Proxy = proxy
            proxy.onDocumentRestored(obj)
            if FreeCAD.GuiUp and obj.ViewObject is not None and \
                    getattr(obj.ViewObject, "Proxy", None) is None:
                from .make import attach_view_provider
                attach_view_provider(obj, kind)
            restored[obj.Name] = kind
        except Exception as e:                 # never break opening a document
            FreeCAD.Console.PrintWarning(f"RationalMotion: could not restore {obj.Name} "
                                         f"as {kind}: {e}\n")
    if restored:
        FreeCAD.Console.PrintMessage(
            f"RationalMotion: restored {len(restored)} object(s) of '{doc.Name}' saved "
            f"without the workbench: {', '.join(sorted(restored))}\n")
    return restored
