"""The docstring examples of the pure core run (numpy.polynomial style).

The modules of a package (``RationalMotion.chains``, ``RationalMotion.equiform``) run with
the package's public names in scope, as a user who imports the package has them.
"""
import doctest
import fractions
import importlib
import math

import numpy
import pytest

PACKAGES = {
    "RationalMotion.chains": ["_validate", "chain", "curves", "similarity", "roots"],
    "RationalMotion.equiform": ["geometry", "polynomials", "motion", "plan", "check",
                                "spirals"],
}
MODULES = ["RationalMotion.algebra.polynomial", "RationalMotion.algebra.quaternion",
           "RationalMotion.nurbs", "RationalMotion.motion", "RationalMotion.motions",
           "RationalMotion.sweep", "RationalMotion.spherical", "RationalMotion.profiles",
           "RationalMotion.design", "RationalMotion.screw"]
MODULES += [f"{pkg}.{m}" for pkg, mods in PACKAGES.items() for m in [""] + mods]


def _globals(name):
    g = {"np": numpy, "Fraction": fractions.Fraction, "math": math}
    for pkg in PACKAGES:
        if name.startswith(pkg):
            mod = importlib.import_module(pkg)
            g.update({k: getattr(mod, k) for k in mod.__all__})
    return g


@pytest.mark.parametrize("name", [m.rstrip(".") for m in MODULES])
def test_docstring_examples(name):
    try:
        mod = importlib.import_module(name)
    except ModuleNotFoundError:
        pytest.fail(f"module {name} is missing")
    res = doctest.testmod(mod, extraglobs=_globals(name))
    assert res.failed == 0


def test_every_package_module_is_listed():
    """A new module of a split package must be added here (its examples must run)."""
    import pkgutil
    for pkg, mods in PACKAGES.items():
        found = {m.name for m in pkgutil.iter_modules(importlib.import_module(pkg).__path__)}
        assert found == set(mods), (pkg, found ^ set(mods))
