"""Intersections of two distinct curves, with the joins of consecutive contour segments.

Without a join the pair is one :func:`certify.intersect` call. A *join* is a shared end point of
consecutive segments of one contour, exactly equal: a(1) = b(0) ("end-start") or a(0) = b(1)
("start-end"). There the curves touch at (1, 0) (or (0, 1)) and, where the contour is smooth, tangentially,
which subdivision cannot resolve. So the join is proved instead: the end piece of one curve (a tail
[1 - h, 1]) and the start piece of the other (a head [0, h]), h = 1, 1/2, 1/4, ..., are searched for an h where
the directions of both hodographs lie in one open half-plane (:mod:`.monotone`): the path tail -> head is
injective, so on [1 - h, 1] x [0, h] the only solution is the join. The rest of the parameter square is
intersected piece by piece (:mod:`.pieces`: ownership at the cuts). A join that cannot be proved (the
contour turns back on itself there, or a cusp sits at the join) is left to intersect and its box is the
join record (a cluster when intersect could not isolate it).
"""
from __future__ import annotations

from flint import arb, fmpq

from .broad import boxes_meet, hulls_disjoint
from .monotone import Hodograph, open_half_plane
from .pieces import CLUSTER, UNIQUE, Box, Piece, merge, solve
from .selfx import tol_fmpq

END_START = "end-start"  # a(1) = b(0)
START_END = "start-end"  # a(0) = b(1)


def _free(hodo: Hodograph, lo: fmpq, hi: fmpq, wmin: fmpq) -> bool:
    """(lo, hi) holds no cusp of the curve."""
    if any(lo < c < hi for c in hodo.cusps):
        return False
    return not any(c_lo < hi and lo < c_hi for c_lo, c_hi in hodo.cusp_intervals(wmin))


def prove_join(a, b, ha: Hodograph, hb: Hodograph, wmin: fmpq) -> fmpq | None:
    """The largest h = 2^-k >= wmin for which the tail [1 - h, 1] of a followed by the head [0, h] of b
    have their directions in one open half-plane (then they meet only at a(1) = b(0)); None if none."""
    h = fmpq(1)
    while h >= wmin:
        lo, hi = 1 - h, h
        if _free(ha, lo, fmpq(1), wmin) and _free(hb, fmpq(0), hi, wmin):
            if open_half_plane(ha.directions(lo, fmpq(1)) + hb.directions(fmpq(0), hi)):
                return h
        h /= 2
    return None


def _pieces(curve, cuts) -> list[Piece]:
    cs = sorted(set(cuts))
    return [Piece(curve, lo, hi) for lo, hi in zip(cs, cs[1:])]


def pair_intersections(a, b, tol: float, joins=(), counters=None, hodographs=None):
    """(boxes, overlaps, complete) for a(t) = b(s), a and b distinct curves. ``joins``: a subset of
    {END_START, START_END}, each already checked to be an exact equality of end points; the box of each
    join carries the tag "join". ``hodographs``: the two curves' :class:`Hodograph`, if already computed."""
    counters = counters if counters is not None else {}
    joins = set(joins)
    if not joins:
        if hulls_disjoint(a.points, b.points):  # the curves lie in disjoint convex hulls
            counters["hulls_disjoint"] = counters.get("hulls_disjoint", 0) + 1
            return [], [], True
        pa, pb = Piece(a, 0, 1), Piece(b, 0, 1)
        boxes, overlaps, ok = solve(pa, pb, tol, last_a=True, last_b=True, counters=counters)
        return merge(boxes), overlaps, ok
    wmin = tol_fmpq(tol) / 4
    ha, hb = hodographs or (Hodograph(a), Hodograph(b))
    one, zero = fmpq(1), fmpq(0)
    cuts_a, cuts_b = {zero, one}, {zero, one}
    proved = {}
    if END_START in joins:
        h = prove_join(a, b, ha, hb, wmin)
        if h is not None:
            proved[END_START] = h
            cuts_a.add(1 - h)
            cuts_b.add(h)
    if START_END in joins:
        h = prove_join(b, a, hb, ha, wmin)
        if h is not None:
            proved[START_END] = h
            cuts_b.add(1 - h)
            cuts_a.add(h)
    pieces_a, pieces_b = _pieces(a, cuts_a), _pieces(b, cuts_b)
    ka, kb = len(pieces_a) - 1, len(pieces_b) - 1
    skip = set()
    boxes: list[Box] = []
    if END_START in proved:
        skip.add((ka, 0))
        boxes.append(Box(arb(1), arb(0), tuple(arb(c) for c in a.points[-1]), UNIQUE, {"join", "proved"}))
    if START_END in proved:
        skip.add((0, kb))
        boxes.append(Box(arb(0), arb(1), tuple(arb(c) for c in a.points[0]), UNIQUE, {"join", "proved"}))
    counters["joins_proved"] = counters.get("joins_proved", 0) + len(proved)
    overlaps, complete = [], True
    for k, pa in enumerate(pieces_a):
        for l, pb in enumerate(pieces_b):
            if (k, l) in skip or not boxes_meet(pa.box(), pb.box()) \
                    or hulls_disjoint(pa.curve().points, pb.curve().points):
                continue
            marks = []
            if END_START in joins and END_START not in proved and k == ka and l == 0:
                marks.append((1, 0, "join"))
            if START_END in joins and START_END not in proved and k == 0 and l == kb:
                marks.append((0, 1, "join"))
            got, ovs, ok = solve(pa, pb, tol, last_a=(k == ka), last_b=(l == kb), marks=marks,
                                 counters=counters)
            boxes += got
            overlaps += ovs
            complete &= ok
    out = merge(boxes)
    for j in joins - set(proved):  # a join on an overlap has no box of its own: give it one
        t, s = (arb(1), arb(0)) if j == END_START else (arb(0), arb(1))
        if not any("join" in x.tags and x.t.contains(t) and x.s.contains(s) for x in out):
            p = a.points[-1] if j == END_START else a.points[0]
            out.append(Box(t, s, tuple(arb(c) for c in p), CLUSTER, {"join"}))
    return out, overlaps, complete
