"""RationalMotion: rational kinematics and exact Bewegflächen.

The pure core (this package, without ``app``, ``gui`` and ``ocp``) needs numpy
only; its exact algebra (gcds, Sturm root isolation, Gaussian elimination) is
written in plain Python.  It never imports FreeCAD.

``import RationalMotion`` is light: ``Motion``, ``sweep`` and the NURBS classes
load at once, the other submodules (``rm.motions``, ``rm.profiles``,
``rm.spherical``, ``rm.chains``, ``rm.equiform``) on first use, through the
module ``__getattr__`` (PEP 562).
"""
import importlib

__version__ = "0.1.0"

# the small core loads at once (numpy, the algebra, nurbs, motion, sweep); importing the
# submodule ``sweep`` here first keeps ``rm.sweep`` the function (a later
# ``import RationalMotion.sweep`` finds it in sys.modules and does not rebind the name)
from .nurbs import NurbsCurve, NurbsSurface, curve_from_homogeneous  # noqa: F401,E402
from .motion import Motion  # noqa: F401,E402
from .sweep import sweep  # noqa: F401,E402

# public name -> (submodule, attribute or None for the module itself)
_LAZY = {
    "motions": ("motions", None),
    "profiles": ("profiles", None),
    "spherical": ("spherical", None),
    "chains": ("chains", None),
    "equiform": ("equiform", None),
    "design": ("design", None),
    "algebra": ("algebra", None),
    "recognize": ("recognition", "recognize"),
    "recognition": ("recognition", None),
    "decomposition": ("decomposition", None),
}

__all__ = ["NurbsCurve", "NurbsSurface", "curve_from_homogeneous", "Motion", "motions",
           "sweep", "profiles", "spherical", "chains", "equiform", "recognize"]


def __getattr__(name):
    try:
        mod, attr = _LAZY[name]
    except KeyError:
        raise AttributeError(f"module 'RationalMotion' has no attribute {name!r}") from None
    m = importlib.import_module(f".{mod}", __name__)
    value = m if attr is None else getattr(m, attr)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
