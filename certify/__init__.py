"""certify: certified height bounds and intersections of rational Bezier curves.

Built on Zhang & Wang, "Improvement of the termination criterion for subdivision of the rational
Bezier curves", Journal of Software 14(10), 2003.
"""
from .errors import CertifyError, InvalidClaimError, InvalidCurveError

__all__ = ["CertifyError", "InvalidClaimError", "InvalidCurveError"]
__version__ = "0.1.0"

from .curve import RationalBezier  # noqa: E402
from .height import HeightEnclosure, max_height  # noqa: E402
from .bounds import all_bounds, bound  # noqa: E402
from .io import load_curve  # noqa: E402

__all__ += ["RationalBezier", "HeightEnclosure", "max_height", "all_bounds", "bound", "load_curve"]
from .intersect import intersect, IntersectionResult, Intersection, Overlap  # noqa: E402

__all__ += ["intersect", "IntersectionResult", "Intersection", "Overlap"]
from .arrange import arrange, Arrangement  # noqa: E402

__all__ += ["arrange", "Arrangement"]
from .flatten import flatten, Flattening  # noqa: E402

__all__ += ["flatten", "Flattening"]
