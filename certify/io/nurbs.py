"""NURBS curves as rational Bezier pieces, exactly.

A NURBS curve of degree p with knots u_0 <= ... <= u_{n+p+1}, control points P_0..P_n and weights w_i > 0
is a piecewise rational curve on its domain [u_p, u_{n+1}]. Inserting every knot of the domain until its
multiplicity is p (Boehm's algorithm, on the homogeneous points (w_i P_i, w_i), in exact ``fmpq``
arithmetic) turns it into one rational Bezier piece per non-empty knot span: the piece on [u_k, u_{k+1}] has
the p+1 control points P_{k-p}..P_k of the refined curve, and its t in [0, 1] is u = u_k + t (u_{k+1} - u_k).
Clamped and unclamped knot vectors are both accepted. Nothing is rounded.
"""
from __future__ import annotations

from collections.abc import Sequence

from flint import fmpq

from ..curve import RationalBezier, _rows
from ..errors import CurveTypeError, InvalidCurveError
from ..kernel.numbers import short_repr, to_fmpq
from .drawing import Drawing, PathCurve


def from_nurbs(degree, knots=None, control_points=None, weights=None) -> Drawing:
    """The rational Bezier pieces of a NURBS curve, as a :class:`Drawing` (path 0, segment k = k-th non-empty
    knot span, ``span`` = (u_k, u_{k+1})).

    ``from_nurbs(degree, knots, control_points, weights=None)``: ``knots`` has n + degree + 2 non-decreasing
    numbers for n + 1 control points (2-D or 3-D; lists or numpy arrays); ``weights`` > 0 (default 1: a
    B-spline). Or ``from_nurbs(curve)`` with a geomdl ``NURBS.Curve`` / ``BSpline.Curve``: its stored data
    (the weighted control points ``ctrlptsw`` of a NURBS curve, floats) are taken at their exact binary
    values. Raises InvalidCurveError on an invalid knot vector, weights <= 0, a degree that does not match.
    """
    if knots is None and control_points is None and _is_geomdl(degree):
        degree, knots, control_points, weights = _from_geomdl(degree)
    if isinstance(degree, bool) or not isinstance(degree, int):
        raise CurveTypeError(f"degree must be an integer, got {type(degree).__name__} {short_repr(degree)}")
    if degree < 1:
        raise InvalidCurveError(f"degree must be >= 1, got {degree}")
    if knots is None or control_points is None:
        raise CurveTypeError("from_nurbs(degree, knots, control_points, weights=None): knots and control points "
                             "are needed (or pass a geomdl curve alone)")
    p = degree
    pts = _rows(control_points, "control_points", 2, "control_points must be a list of points")
    ctrl = RationalBezier(pts, weights)  # validates the points and weights (exact, finite, > 0, 2-D/3-D)
    count = len(ctrl.points)
    us = [to_fmpq(u, f"knot {i}") for i, u in enumerate(
        _rows(knots, "knots", 1, "knots must be a list of numbers"))]
    if len(us) != count + p + 1:
        raise InvalidCurveError(f"a degree {p} NURBS with {count} control points needs {count + p + 1} knots "
                                f"(n + degree + 2), got {len(us)}")
    for i in range(len(us) - 1):
        if us[i] > us[i + 1]:
            raise InvalidCurveError(f"knots must be non-decreasing: knot {i} = {us[i]} > knot {i + 1} = {us[i + 1]}")
    if count < p + 1:
        raise InvalidCurveError(f"a degree {p} NURBS needs at least {p + 1} control points, got {count}")
    lo, hi = us[p], us[count]
    if not lo < hi:
        raise InvalidCurveError(f"the domain [u_{p}, u_{count}] = [{lo}, {hi}] is empty")
    for u in set(us):
        if us.count(u) > p + 1:
            raise InvalidCurveError(f"knot {u} has multiplicity {us.count(u)} > degree + 1 = {p + 1}")
    hom = [tuple(w * c for c in pt) + (w,) for pt, w in zip(ctrl.points, ctrl.weights)]
    us, hom = refine(p, us, hom)
    items = []
    for k in range(p, len(hom)):
        if us[k] < us[k + 1] and lo <= us[k] and us[k + 1] <= hi:
            piece = hom[k - p:k + 1]
            curve = RationalBezier([tuple(c / h[-1] for c in h[:-1]) for h in piece], [h[-1] for h in piece])
            items.append(PathCurve(curve, path=0, segment=len(items), span=(us[k], us[k + 1])))
    closed = items[0].curve.points[0] == items[-1].curve.points[-1]
    if closed:
        items = [PathCurve(it.curve, it.path, it.segment, closed=True, span=it.span) for it in items]
    return Drawing(items, source=f"NURBS degree {p}, {count} control points")


def refine(p: int, us: list, hom: list) -> tuple[list, list]:
    """Insert every distinct knot value of the domain [u_p, u_{m-p}] until its multiplicity is at least p."""
    lo, hi = us[p], us[len(us) - 1 - p]
    for u in sorted({u for u in us if lo <= u <= hi}):
        while us.count(u) < p:
            us, hom = insert_knot(p, us, hom, u)
    return us, hom


def insert_knot(p: int, us: list, hom: list, u: fmpq) -> tuple[list, list]:
    """Boehm's algorithm: insert the knot ``u`` once; the homogeneous control points change for i in
    k-p+1..k, Q_i = a_i P_i + (1 - a_i) P_{i-1} with a_i = (u - u_i) / (u_{i+p} - u_i), where u lies in the
    span [u_k, u_{k+1}] (the last span starting at u, or at the right end of the domain the span ending there)."""
    right_end = u == us[len(us) - 1 - p]
    if right_end:
        k = max(i for i in range(len(us) - 1) if us[i] < u <= us[i + 1])
    else:
        k = max(i for i in range(len(us) - 1) if us[i] <= u < us[i + 1])
    new = list(hom[:k - p + 1])
    for i in range(k - p + 1, k + 1):
        a = (u - us[i]) / (us[i + p] - us[i])
        new.append(tuple(a * x + (1 - a) * y for x, y in zip(hom[i], hom[i - 1])))
    new.extend(hom[k:])
    return us[:k + 1] + [u] + us[k + 1:], new


def _is_geomdl(obj) -> bool:
    return type(obj).__module__.startswith("geomdl") and hasattr(obj, "knotvector") and hasattr(obj, "ctrlpts")


def _from_geomdl(curve):
    degree = curve.degree
    knots = list(curve.knotvector)
    weights = getattr(curve, "weights", None)
    if weights:  # NURBS: the stored weighted points (w x, w y[, w z], w), divided exactly
        pw = [[to_fmpq(c, "geomdl ctrlptsw") for c in row] for row in curve.ctrlptsw]
        points = [[c / row[-1] for c in row[:-1]] if row[-1] > 0 else row[:-1] for row in pw]
        weights = [row[-1] for row in pw]
    else:
        points, weights = [list(row) for row in curve.ctrlpts], None
    if isinstance(points, Sequence) and not points:
        raise InvalidCurveError("the geomdl curve has no control points")
    return degree, knots, points, weights
