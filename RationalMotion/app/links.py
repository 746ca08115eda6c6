"""Resolving links: the shapes of linked objects in global coordinates.

A linked object inside containers (Part, Body) is read with the containers'
placement applied, so a profile is where the user sees it.

>>> link_sub_items([("obj", "Edge1")])
[('obj', ['Edge1'])]
"""
import FreeCAD


# ---------------------------------------------------------------------------
# links
def container_placement(obj):
    """Placement of the containers (Part, Body) around ``obj``: global * local^-1."""
    try:
        glob = obj.getGlobalPlacement()
        local = obj.Placement
    except Exception:           # no Placement: nothing to apply
        return FreeCAD.Placement()
    return glob.multiply(local.inverse())


def linked_shape(obj, subs=()):
    """The shape of ``obj`` (or of its sub-elements), in global coordinates."""
    import Part
    if not hasattr(obj, "Shape"):
        raise ValueError(f"'{obj.Label}' has no shape; select a sketch, a wire or edges")
    shape = obj.Shape
    if shape.isNull():
        raise ValueError(f"'{obj.Label}' has an empty shape: a profile needs edges (lines, "
                         "arcs, circles, B-splines); points and construction geometry do not "
                         "count. Draw curves, or recompute the object")
    subs = [s for s in (subs or ()) if s]
    if subs:
        elements = []
        for s in subs:
            try:
                elements.append(shape.getElement(s))
            except Exception:
                raise ValueError(f"'{obj.Label}' has no sub-element '{s}' any more (the "
                                 "geometry changed?); select the profile again") from None
        shape = elements[0] if len(elements) == 1 else Part.Compound(elements)
    else:
        shape = shape.copy()
    extra = container_placement(obj)
    if not extra.isIdentity():
        shape = shape.copy()
        shape.Placement = extra.multiply(shape.Placement)
    return shape


def link_sub_items(value):
    """Normalize a PropertyLinkSubList value to ``[(obj, [subs...]), ...]``."""
    out = []
    for item in value or []:
        if isinstance(item, (list, tuple)):
            obj = item[0]
            subs = item[1] if len(item) > 1 else ()
            if isinstance(subs, str):
                subs = [subs]
            out.append((obj, [s for s in subs if s]))
        else:
            out.append((item, []))
    return out
