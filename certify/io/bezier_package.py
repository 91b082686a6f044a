"""Curves of the ``bezier`` package (``bezier.Curve``): its ``nodes`` array (dim x (n+1) floats) taken exactly."""
from __future__ import annotations

from ..curve import RationalBezier
from ..errors import CurveTypeError, InvalidCurveError
from ..kernel.numbers import short_repr


def from_bezier(curve) -> RationalBezier:
    """A ``bezier.Curve`` (polynomial, nodes of shape (dim, n+1)) as a :class:`RationalBezier` with weights 1;
    the float nodes are converted at their exact binary values."""
    nodes = getattr(curve, "nodes", None)
    if nodes is None or not hasattr(nodes, "shape") or not hasattr(nodes, "T"):
        raise CurveTypeError(f"a bezier.Curve is needed (an object with a 'nodes' array), got "
                             f"{type(curve).__name__} {short_repr(curve)}")
    if len(nodes.shape) != 2:
        raise InvalidCurveError(f"bezier.Curve nodes must have shape (dim, n+1), got {tuple(nodes.shape)}")
    return RationalBezier(nodes.T)
