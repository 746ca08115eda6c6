"""RationalMotion: rational kinematics and exact Bewegflächen.

The pure core (this package, without ``app``, ``gui`` and ``ocp``) needs numpy
only to import; exact gcds and root isolation use sympy, imported on demand.
It never imports FreeCAD.
"""
from .nurbs import NurbsCurve, NurbsSurface, curve_from_homogeneous  # noqa: F401

__version__ = "0.1.0"
from .motion import Motion  # noqa: F401,E402
from . import motions  # noqa: F401,E402
from .sweep import sweep  # noqa: F401,E402
from . import profiles, spherical, chains, equiform  # noqa: F401,E402
from .recognition import recognize  # noqa: F401,E402
