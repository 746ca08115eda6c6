"""Reopen a saved document the way a user's FreeCAD does (for the FreeCAD and GUI suites).

A user installs the workbench in the Mod folder of FreeCAD's user data directory
(``<FreeCAD.getUserAppDataDir()>/Mod/RationalMotion``: ``~/.local/share/FreeCAD/Mod`` on
Debian's 0.20 and on 1.0; 1.1 may use a versioned directory below it) and opens a saved file
in a new FreeCAD session.  FreeCAD 1.1 restores a Python proxy only from a module that is
loaded already or that lives in FreeCAD's or a user's Mod folder (PropertyPythonObject::Restore:
"blocked import of module ... Only modules from FreeCAD or installed addons are permitted").
A reopen inside the test process proves nothing there - the module is loaded - so
``reopen_as_user`` starts a NEW FreeCAD process:

* with HOME set to a temporary directory whose user Mod folder holds ``RationalMotion``, a
  symbolic link to this repository (the repository root is the Mod folder), found at the
  same place relative to HOME as this FreeCAD's own user data directory;
* without ``-M``, ``-P`` or a ``sys.path`` entry: the workbench is found as an installed addon;
* it checks that no RationalMotion module is loaded before ``openDocument`` (so restoring
  the proxies is what imports them), runs the caller's checks and reports them as JSON.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import textwrap

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

_CHILD = r'''
import importlib.util, json, os, sys, traceback
import FreeCAD
out = {"loaded_before": sorted(m for m in sys.modules if m.split(".")[0] == "RationalMotion"),
       "user_dir": FreeCAD.getUserAppDataDir()}
try:
    spec = importlib.util.find_spec("RationalMotion")
    out["found_at"] = None if spec is None else os.path.normpath(
        os.path.dirname(list(spec.submodule_search_locations)[0]))
    doc = FreeCAD.openDocument(PATH)
    out["loaded_after_open"] = sorted(m for m in sys.modules if m.split(".")[0] == "RationalMotion")
CHECKS
except Exception:
    out["error"] = traceback.format_exc()
with open(OUT, "w") as f:
    json.dump(out, f)
if FreeCAD.GuiUp:
    sys.stdout.flush()
    os._exit(0)
'''


def _executable(gui):
    import FreeCAD
    names = ("freecad", "FreeCAD") if gui else ("freecadcmd", "FreeCADCmd")
    for name in names:
        exe = os.path.join(FreeCAD.getHomePath(), "bin", name)
        if os.path.isfile(exe) and os.access(exe, os.X_OK):
            return exe
    for name in names:
        exe = shutil.which(name)
        if exe:
            return exe
    raise RuntimeError(f"no {names[0]} executable next to FreeCAD or on PATH")


def user_mod_dir(home):
    """The user Mod folder a FreeCAD with HOME=home reads: this FreeCAD's user data
    directory, moved from the current HOME to ``home``."""
    import FreeCAD
    data = os.path.abspath(FreeCAD.getUserAppDataDir())
    rel = os.path.relpath(data, os.path.expanduser("~"))
    if rel.startswith(".."):
        raise RuntimeError(f"the user data directory {data} is not below HOME; "
                           "unset FREECAD_USER_HOME / FREECAD_USER_DATA")
    return os.path.join(home, rel, "Mod")


def reopen_as_user(path, checks, gui=False, timeout=300):
    """Open ``path`` in a new FreeCAD (``gui``: the GUI, on this process' DISPLAY) with the
    workbench installed as a user has it, and run ``checks`` there: Python statements with
    ``doc`` (the reopened document), ``FreeCAD`` and ``out`` (a dict for the results) in
    scope.  Returns ``out`` plus "log" (the process' output) and "mod" (the link used);
    "loaded_before" (RationalMotion modules loaded before the document) and "error" (a
    traceback) tell what went wrong."""
    home = tempfile.mkdtemp(prefix="rm_user_home_")
    try:
        mod = user_mod_dir(home)
        os.makedirs(mod)
        link = os.path.join(mod, "RationalMotion")
        os.symlink(ROOT, link)
        result = os.path.join(home, "result.json")
        script = os.path.join(home, "reopen_check.py")
        body = textwrap.indent(textwrap.dedent(checks).strip() or "pass", "    ")
        with open(script, "w") as f:
            f.write(f"PATH = {path!r}\nOUT = {result!r}\n" + _CHILD.replace("CHECKS", body))
        env = {k: v for k, v in os.environ.items()
               if not k.startswith(("FREECAD_USER", "XDG_", "PYTHONPATH"))}
        env["HOME"] = home
        proc = subprocess.run([_executable(gui), script], cwd=home, env=env, timeout=timeout,
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT)
        log = proc.stdout.decode("utf-8", "replace")
        if not os.path.isfile(result):
            raise AssertionError(f"the user's FreeCAD wrote no result (exit {proc.returncode}):\n"
                                 + log[-3000:])
        with open(result) as f:
            out = json.load(f)
        out["log"], out["mod"] = log, link
        return out
    finally:
        shutil.rmtree(home, ignore_errors=True)


def assert_user_reopen(test, out):
    """The common facts of a user's reopen, for a unittest.TestCase ``test``."""
    test.assertNotIn("error", out, out.get("error", "") + out["log"][-3000:])
    test.assertEqual(out["loaded_before"], [], "RationalMotion was loaded before the file")
    test.assertEqual(out["found_at"], out["mod"],
                     "the workbench did not come from the user's Mod folder")
    test.assertTrue(out["loaded_after_open"], "restoring the proxies imported nothing")
    for bad in ("Traceback", "blocked import", "not permitted"):
        test.assertNotIn(bad, out["log"])


if __name__ == "__main__":
    sys.exit("a helper for tests/freecad and tests/gui; nothing to run")
