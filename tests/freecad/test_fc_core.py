"""The pure-core pytest suite, run inside FreeCAD's own Python interpreter.

FreeCAD embeds Debian's /usr/bin/python3 (3.11, numpy 1.24), not the pyenv
interpreter of plain ``pytest``: this module proves the core imports and passes
there too.  It is a unittest module, so FreeCAD's Test framework runs it
(``freecadcmd -P tests/freecad -t test_fc_core``).  A run that collects no
test (pytest exit code 5) is a failure.
"""
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


class _Count:
    """pytest plugin: count outcomes of the test calls."""

    def __init__(self):
        self.passed = self.failed = self.skipped = 0

    def pytest_runtest_logreport(self, report):
        if report.when == "call" or (report.when == "setup" and not report.passed):
            if report.passed:
                self.passed += 1
            elif report.skipped:
                self.skipped += 1
            else:
                self.failed += 1


class CoreSuiteInFreeCAD(unittest.TestCase):
    def test_core_pytest_suite(self):
        try:
            import pytest
        except ImportError:
            if os.environ.get("CI") or os.environ.get("RM_STRICT"):
                self.fail("pytest is not importable in FreeCAD's Python; install "
                          "python3-pytest (apt) - `make test` does this")
            self.skipTest("pytest is not installed for FreeCAD's Python (apt install "
                          "python3-pytest)")
        import FreeCAD  # noqa: F401  (we are inside FreeCAD: the core must coexist)
        if ROOT not in sys.path:
            sys.path.insert(0, ROOT)
        count = _Count()
        args = [os.path.join(ROOT, "tests"), "-q", "-p", "no:cacheprovider",
                "--rootdir", ROOT]
        extra = os.environ.get("RM_CORE_PYTEST_ARGS")
        if extra:
            args += extra.split()
        rc = int(pytest.main(args, plugins=[count]))
        summary = (f"core suite in FreeCAD's Python {sys.version.split()[0]}: "
                   f"{count.passed} passed, {count.failed} failed, {count.skipped} skipped "
                   f"(pytest exit code {rc})")
        print(summary)
        self.assertNotEqual(rc, 5, "pytest collected no core test: " + summary)
        self.assertEqual(rc, 0, summary)
        self.assertGreater(count.passed, 0, summary)


if __name__ == "__main__":
    unittest.main()
