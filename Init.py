# RationalMotion: FreeCAD start-up (App side).
#
# FreeCAD runs this file with exec() when it loads the Mod folder (the repository root),
# before any document is opened.  It only registers the workbench's unit tests with
# FreeCAD's Test framework ("Test" workbench, `freecadcmd -t 0`, `-t <module>`); it must
# never fail, so everything is guarded and nothing heavy (numpy, the package) is imported.


def _rationalmotion_register_tests():
    import os
    import sys
    import importlib.util

    import FreeCAD

    # Where am I?  FreeCAD 0.20 exec()s this file without __file__ (the variable Dir of
    # its loader is in scope then); FreeCAD 1.x may set __file__.  Fall back to where
    # Python would import the package from.
    root = None
    here = globals().get("__file__")
    if here:
        root = os.path.dirname(os.path.abspath(here))
    if root is None or not os.path.isdir(os.path.join(root, "RationalMotion")):
        spec = importlib.util.find_spec("RationalMotion")
        if spec is not None and spec.submodule_search_locations:
            root = os.path.dirname(os.path.abspath(list(spec.submodule_search_locations)[0]))
    if root is None:
        return
    tests = os.path.join(root, "tests", "freecad")
    if not os.path.isdir(tests):            # an install without tests: nothing to register
        return
    if tests not in sys.path:
        sys.path.append(tests)
    names = sorted(f[:-3] for f in os.listdir(tests)
                   if f.startswith("test_fc_") and f.endswith(".py"))
    registered = getattr(FreeCAD, "__unit_test__", None)
    if registered is None:
        FreeCAD.__unit_test__ = registered = []
    registered += [n for n in names if n not in registered]


try:
    _rationalmotion_register_tests()
except Exception as _exc:                   # never break FreeCAD's start-up
    try:
        import FreeCAD
        FreeCAD.Console.PrintLog(f"RationalMotion Init.py: tests not registered ({_exc})\n")
    except Exception:
        pass


# Documents saved by a FreeCAD without the workbench lose their proxies (written as None);
# every shape and property is kept.  When such a document becomes active, give the objects
# their proxies back (RationalMotion/app/restore.py).  Cheap until an orphan is found.
class _RationalMotionRestoreObserver:
    def slotActivateDocument(self, doc):
        try:
            if any(getattr(o, "Proxy", 1) is None and "Status" in o.PropertiesList
                   for o in doc.Objects):
                from RationalMotion.app.restore import restore_proxies
                restore_proxies(doc)
        except Exception as exc:            # never break opening a document
            import FreeCAD
            FreeCAD.Console.PrintLog(f"RationalMotion: proxies not restored ({exc})\n")


try:
    import FreeCAD as _fc
    _fc.addDocumentObserver(_RationalMotionRestoreObserver())
except Exception:
    pass
