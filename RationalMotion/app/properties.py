"""Adding properties to document objects (idempotent, so old files gain new ones).

>>> PROP_READONLY | PROP_OUTPUT | PROP_NORECOMPUTE
25
"""

# property attribute bits (App::PropertyType)
PROP_READONLY = 1
PROP_OUTPUT = 8
PROP_NORECOMPUTE = 16


def add_property(obj, type_, name, group, tooltip, default=None, read_only=False,
                 hidden=False, output=False, no_recompute=False):
    """Add ``name`` unless it exists (idempotent, so old files gain new properties).

    Returns True when the property was created (and the default set).
    """
    if name in obj.PropertiesList:
        return False
    attr = (PROP_OUTPUT if output else 0) | (PROP_NORECOMPUTE if no_recompute else 0)
    obj.addProperty(type_, name, group, tooltip, attr)
    if default is not None:
        setattr(obj, name, default)
    mode = (1 if read_only else 0) | (2 if hidden else 0)
    if mode:
        obj.setEditorMode(name, mode)
    return True
