"""``intersect(a, b, method="exact")``: the exact oracle's answer as an :class:`IntersectionResult`."""
from __future__ import annotations

import math
import time

from flint import arb, ctx

from ..curve import RationalBezier
from ..errors import InvalidCurveError
from ..kernel.balls import stable
from ..oracle import intersect, separate
from ..oracle.core import _exact_parts, _s_algebraic
from .result import CLUSTER, UNIQUE, Intersection, IntersectionResult, Overlap

EXACT_MAX_PRODUCT = 64  # deg a * deg b: degree 8 x 8 takes about a second (resultant + root isolation)


def exact_result(a: RationalBezier, b: RationalBezier, tol: float):
    """All intersections of a and b by exact algebra, as an IntersectionResult: boxes of radius below
    tol (and 2^-128), status "unique" for a proved transversal crossing and "cluster" otherwise (a
    tangency or a touching point: still exactly one point, given exactly in ``exact``); ``complete``
    is the oracle's (False only when a common component could not be described)."""
    if a.degree * b.degree > EXACT_MAX_PRODUCT:
        raise InvalidCurveError(
            f"method='exact' handles deg a * deg b <= {EXACT_MAX_PRODUCT} (here {a.degree} * {b.degree}): its "
            f"resultant (degree up to {2 * a.degree * b.degree}) would run for minutes in C, beyond the reach "
            f"of Ctrl-C; use the default method")
    t0 = time.perf_counter()
    o = intersect(a, b)
    bits = max(128, math.ceil(-math.log2(tol)) + 24)
    swapped = None
    points = o.isolated
    boxes, nbits, free, groups = separate(points, o.components, bits)
    s_algs = []
    for p in points:
        if p.s is None and swapped is None:
            swapped = intersect(b, a).points
        s_algs.append(_s_algebraic(p, swapped or []))
    exact = _exact_parts(points, s_algs, boxes)
    inters = []
    for group in groups:
        parts = [exact[k] for k in group]
        tb, sb = boxes[group[0]]
        for k in group[1:]:
            tb, sb = tb.union(boxes[k][0]), sb.union(boxes[k][1])
        if len(group) > 1:
            tb, sb = stable(tb), stable(sb)
        with ctx.workprec(max(nbits[k] for k in group) + 64):
            pa, pb = a.evaluate_arb(tb), b.evaluate_arb(sb)
            point = tuple(u.intersection(v) if u.overlaps(v) else u for u, v in zip(pa, pb))
        # one point, a simple zero (transversal), whose box meets no other point's and no common component
        unique = len(group) == 1 and free[group[0]]
        extra = parts[0] if len(group) == 1 else {"cluster_of": parts}
        inters.append(Intersection(t=tb, s=sb, point=point, status=UNIQUE if unique else CLUSTER, exact=extra))
    overlaps = []
    for v in o.overlaps:
        with ctx.workprec(bits + 64):
            # inexact ends are outward rational bounds within 2^-150 of the algebraic ends
            pad = arb(0) if v.exact else arb(0, arb(2) ** -150)
            ends = [arb(q) + pad for q in (v.t_lo, v.t_hi, v.s_lo, v.s_hi)]
        overlaps.append(Overlap(t=ends[0].union(ends[1]), s=ends[2].union(ends[3]), t_range=(ends[0], ends[1]),
                                s_range=(ends[2], ends[3]),
                                exact={"t_exact": [str(v.t_lo), str(v.t_hi)], "s_exact": [str(v.s_lo), str(v.s_hi)],
                                       "exact_ends": bool(v.exact), "reversed": v.reversed},
                                reversed=v.reversed))
    inters.sort(key=lambda x: (float(x.t.mid()), float(x.s.mid())))
    stats = {"method": "exact", "unique": sum(1 for x in inters if x.status == UNIQUE),
             "clusters": sum(1 for x in inters if x.status == CLUSTER), "overlaps": len(overlaps),
             "degenerate": o.degenerate, "notes": list(o.notes),
             "resultant_degree": o.resultant.degree() if o.resultant is not None else None,
             "seconds": time.perf_counter() - t0}
    return IntersectionResult(intersections=inters, overlaps=overlaps, complete=o.complete, stats=stats)
