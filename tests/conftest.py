"""pytest set-up for the pure core.

Plain ``pytest tests`` runs the core suite only: the FreeCAD (``tests/freecad``),
GUI (``tests/gui``) and OCP/cadquery (``tests/ocp``) suites need their own
interpreters and are run by ``make test`` (see the Makefile).  Naming such a
directory explicitly still runs it (``.venv-cq/bin/python -m pytest tests/ocp``).
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:            # `import RationalMotion` from any working directory
    sys.path.insert(0, ROOT)

collect_ignore = ["freecad", "gui", "ocp"]

# CI runs the same hypothesis examples every time (a failure there is reproducible, and
# a landing never depends on luck); developers' runs stay random and explore further.
try:
    from hypothesis import settings as _settings
    _settings.register_profile("ci", derandomize=True)
    if os.environ.get("CI"):
        _settings.load_profile("ci")
except ImportError:                 # hypothesis is a test dependency; deps install it
    pass
