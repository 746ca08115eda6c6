"""Exact and float algebra: polynomials, quaternions, dual quaternions."""
from .polynomial import Poly, as_poly, poly_gcd  # noqa: F401
