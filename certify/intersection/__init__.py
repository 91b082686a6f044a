"""Certified intersection of two planar rational Bezier curves.

:func:`intersect` returns every common point of two curves inside certified parameter boxes: ``unique``
boxes (a Krawczyk test proved exactly one transversal intersection in the box) and ``cluster`` boxes (may hold
one or more intersections: tangencies, near-tangencies, unresolved regions), plus exact ``overlaps``
(coincident stretches). Subdivision stops on a piece by the height bounds of Zhang & Wang (2003): the
``criterion`` chooses which (see :mod:`certify.intersection.criteria`).

Design: a float64 filter with rigorous rounding-error bounds (numpy, or the same algorithm in C)
prunes pairs of pieces and proposes Krawczyk boxes; Arb proves each box; exact algebra (endpoints,
overlaps, local elimination) and the Arb subdivision run only on what is left (see :mod:`.search`). A pair
of pieces is discarded only when their enclosures are certainly disjoint, when it lies in a proved
Krawczyk box, in the parameter rectangle of an exact overlap, or when exact root isolation shows it holds
no solution. ``method="exact"`` (:mod:`.exact_method`, over :mod:`certify.oracle`) solves by exact algebra alone instead.

Modules: ``result`` (the returned types), ``stats`` (the stats record), ``validate`` (arguments),
``floats`` / ``floatsearch`` / ``floatproof`` (the float filter and its float64 proofs; in C in
``certify.kernel._cintersect``), ``criteria`` (height bounds of ball pieces), ``piece`` (Arb de Casteljau
pieces and their enclosures), ``system`` (the equations F(t, s) = 0), ``krawczyk`` (the uniqueness test),
``endpoints`` (exact endpoint hits), ``overlap`` (exact coincidence), ``resultants`` (exact elimination of
stubborn regions), ``clusters`` (merging unresolved boxes), ``line`` (closed forms for segments),
``exact_method`` (the exact method); ``batch`` (the first float search of many pairs at once, each decided
apart / crossings / undecided, for :func:`certify.arrange`); the search: ``search`` (the coordinator) with its phases ``seeding``,
``proved``, ``ends``, ``elimination``, ``subdivision`` and the shared ``regions``; ``plot`` (the CLI's
picture).
"""
from __future__ import annotations

import time

from flint import ctx

from .criteria import CRITERIA
from .floats import float_curve
from .line import apart_result, boxes_apart, segment_result
from .search import Search
from .result import CLUSTER, UNIQUE, Intersection, IntersectionResult, Overlap
from ..errors import InvalidCurveError
from .validate import check_criterion, check_max_depth, check_tol, planar_curve

__all__ = ["intersect", "IntersectionResult", "Intersection", "Overlap", "CRITERIA", "METHODS", "UNIQUE",
           "CLUSTER"]


METHODS = ("subdivision", "exact")


def intersect(a, b, *, tol: float = 2.0 ** -40, criterion: str = "best", max_depth: int | None = None,
              method: str = "subdivision") -> IntersectionResult:
    """Every intersection of the planar rational Bezier curves ``a`` and ``b`` (any degrees >= 1, exact or
    float data), certified.

    ``tol``: parameter width of the smallest boxes (cluster boxes are about this wide; unique boxes are
    usually far tighter). ``criterion``: the flatness test, one of :data:`CRITERIA` — ``lane_riesenfeld``,
    ``wang_xu``, ``zhang_wang`` (the paper's best of (12)-(18); for degree 1 or >= 5, where the paper has no
    bound, it falls back to ``wang_xu``, recorded in ``stats["criterion_used"]``), ``general_n``, ``optimal``,
    ``best``. ``max_depth``: cap on subdivision depth (default: until pieces are narrower than tol/4); when it
    stops the work the remaining region is returned as cluster boxes, still complete.

    ``method``: ``"subdivision"`` (default: the float filter, Arb certificates, exact algebra only where
    needed) or ``"exact"`` (:mod:`.exact`: resultants and exact root isolation; every t and s also as an
    algebraic number, a minimal polynomial and an isolating interval, in ``Intersection.exact``, and
    overlaps with exact ends; slower, ignores ``criterion`` and ``max_depth``).

    Returns an :class:`IntersectionResult`; ``complete`` is True: every common point lies in a returned box or
    overlap. Raises :class:`certify.InvalidCurveError` on 3-D or degenerate curves, bad tol/criterion/max_depth
    /method (a TypeError-compatible InvalidCurveError for arguments of the wrong type).
    """
    a = planar_curve(a, "a")
    b = planar_curve(b, "b")
    tol = check_tol(tol)
    criterion = check_criterion(criterion)
    leaf, cap = check_max_depth(max_depth, tol)
    if method not in METHODS:
        raise InvalidCurveError(f"unknown method {method!r}; known: {', '.join(METHODS)}")
    if method == "exact":
        from .exact_method import exact_result

        return exact_result(a, b, tol)
    prec = max(128, cap + 80)
    if min(a.degree, b.degree) == 1 and max(a.degree, b.degree) <= 2:
        res = segment_result(a, b, criterion, cap, prec)  # exact closed forms (None: the curves share a line)
        if res is not None:
            return res
    elif a.is_polynomial and b.is_polynomial:
        t_start = time.perf_counter()
        if boxes_apart(float_curve(a), float_curve(b)):  # per-curve data the float search needs anyway
            return apart_result(a, b, criterion, cap, t_start)
    with ctx.workprec(prec):
        return Search(a, b, tol, criterion, leaf, cap).run()
