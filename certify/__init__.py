"""certify: certified height bounds and intersections of rational Bezier curves.

Built on Zhang & Wang, "Improvement of the termination criterion for subdivision of the rational
Bezier curves", Journal of Software 14(10), 2003.
"""
from .errors import CertifyError, InvalidClaimError, InvalidCurveError

__all__ = ["CertifyError", "InvalidClaimError", "InvalidCurveError"]
__version__ = "0.1.0"
