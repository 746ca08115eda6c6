"""The docstring examples of the pure core run (numpy.polynomial style)."""
import doctest
import importlib

import pytest

MODULES = ["RationalMotion.algebra.polynomial", "RationalMotion.algebra.quaternion",
           "RationalMotion.nurbs", "RationalMotion.motion", "RationalMotion.motions",
           "RationalMotion.sweep", "RationalMotion.spherical", "RationalMotion.profiles",
           "RationalMotion.chains", "RationalMotion.equiform"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    try:
        mod = importlib.import_module(name)
    except ModuleNotFoundError:
        pytest.fail(f"module {name} is missing")
    res = doctest.testmod(mod, extraglobs={"np": __import__("numpy"),
                                           "Fraction": __import__("fractions").Fraction})
    assert res.failed == 0
