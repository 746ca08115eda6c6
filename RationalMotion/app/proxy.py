"""The proxy base class (persistence, self-update guard) and proxy type tags.

Shipped proxy classes live in their own modules (``motion_object.MotionProxy``, ...):
saved files name those, never this module, so the base may move freely.

>>> class P(ProxyBase):
...     Type = "Motion"
>>> P().dumps()
{'Type': 'Motion', 'Version': 1}
"""
import contextlib


def proxy_type(obj):
    """The ``Type`` tag of a RationalMotion proxy (e.g. "Motion"), or None."""
    return getattr(getattr(obj, "Proxy", None), "Type", None)


# proxies that supply a motion (core_motion, classify, pose): typed or through keyframes
MOTION_TYPES = ("Motion", "KeyframeMotion")


def is_motion(obj):
    return obj is not None and proxy_type(obj) in MOTION_TYPES


class ProxyBase:
    """Persistence common to every proxy: a small JSON-able state.

    FreeCAD 0.20 calls ``__getstate__/__setstate__``, 0.21 and 1.x call
    ``dumps/loads``; both are defined and return the same data.  Nothing but
    the type tag and a version is stored: the geometry lives in properties.
    """
    Type = None
    Version = 1
    _busy = False          # transient: True while the proxy sets its own properties

    def dumps(self):
        return {"Type": self.Type, "Version": self.Version}

    def loads(self, state):
        if isinstance(state, dict):
            self.Version = state.get("Version", 1)
        return None

    def __getstate__(self):
        return self.dumps()

    def __setstate__(self, state):
        return self.loads(state)

    @contextlib.contextmanager
    def busy(self):
        """Property changes made by the proxy itself (not reactions to the user)."""
        old = self._busy
        self._busy = True
        try:
            yield
        finally:
            self._busy = old

    def ignore_change(self, obj):
        """onChanged reactions are off while restoring, undoing or self-updating."""
        if self._busy or "Restore" in obj.State:
            return True
        doc = getattr(obj, "Document", None)
        return bool(doc is not None and getattr(doc, "Transacting", False))

    def onDocumentRestored(self, obj):
        with self.busy():
            self.add_properties(obj)

    def add_properties(self, obj):  # pragma: no cover - overridden
        raise NotImplementedError
