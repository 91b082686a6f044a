"""Checking the arguments of :func:`certify.intersect` (clear :class:`InvalidCurveError` on bad input)."""
from __future__ import annotations

import math
from collections.abc import Sequence

from ..curve import RationalBezier
from ..errors import InvalidCurveError
from .criteria import CRITERIA


def planar_curve(c, name: str) -> RationalBezier:
    """``c`` as a planar RationalBezier (a list of points is accepted too); errors name the argument."""
    if not isinstance(c, RationalBezier):
        if isinstance(c, (str, bytes)) or not (isinstance(c, Sequence) or hasattr(c, "__array__")):
            raise InvalidCurveError(f"curve {name} must be a RationalBezier or a list of points, got "
                                    f"{type(c).__name__}")
        try:
            c = RationalBezier(c)
        except InvalidCurveError as exc:
            raise InvalidCurveError(f"curve {name}: {exc}") from None
        except (TypeError, ValueError, AttributeError) as exc:  # e.g. an array RationalBezier refuses
            raise InvalidCurveError(f"curve {name}: {exc}") from None
    if c.dimension != 2:
        raise InvalidCurveError(
            f"curve {name} is {c.dimension}-D; intersect works on planar (2-D) curves only")
    if all(p == c.points[0] for p in c.points):
        raise InvalidCurveError(
            f"curve {name} is degenerate: all its control points coincide, so it is a single point")
    return c


def check_tol(tol) -> float:
    try:
        t = float(tol)
    except (TypeError, ValueError):
        raise InvalidCurveError(f"tol must be a number, got {tol!r}") from None
    if not (math.isfinite(t) and 0 < t < 1):
        raise InvalidCurveError(f"tol must be a parameter width in (0, 1), got {tol!r}")
    return t


def check_criterion(name) -> str:
    if name not in CRITERIA:
        raise InvalidCurveError(f"unknown criterion {name!r}; known: {', '.join(CRITERIA)}")
    return name


def check_max_depth(max_depth, tol: float) -> tuple[int, int]:
    """(leaf depth, max depth): pieces stop splitting at width <= tol/4, or at ``max_depth``."""
    leaf = max(1, math.ceil(-math.log2(tol))) + 2
    if max_depth is None:
        return leaf, leaf
    if isinstance(max_depth, bool) or not isinstance(max_depth, int) or max_depth < 0:
        raise InvalidCurveError(f"max_depth must be a non-negative integer, got {max_depth!r}")
    if max_depth > 200:
        raise InvalidCurveError(f"max_depth must be <= 200, got {max_depth}")
    return min(leaf, max_depth), max_depth
