"""The true deviation of a piece from its segment, certified: the ``true`` criterion and the error ball.

dist(X, [A, B]) is a convex function of X (the distance to a convex set), and a piece lies in the convex
hull of its control points (positive weights). So on any parameter box

    max over the box of dist(P(t), [A, B])  <=  max_j dist(Q_j, [A, B]),

Q_j the control points of the restriction of the piece to the box (ledger ``flatten.stadium_convex``,
``flatten.hull``), and the endpoints of a box are points of the curve, so their distances are attained
values. Subdividing the boxes makes the two meet (the control points of a box of width h lie O(h^2) from
the curve). In the chord frame (:mod:`.frame`) with E_j = max(0, -p_j, p_j - w_j |v|^2):

    dist(Q_j, [A, B])^2 = (|c_j|^2 + E_j^2) / (w_j^2 |v|^2)

(ledger ``flatten.segment.overshoot``: the nearest point of the segment is A + clamp(s_j, 0, 1) v). When the
piece projects into the segment (every E_j = 0) in the plane, the test at level eps is two Bernstein sign
certificates, c_j/|v| -/+ eps w_j <= 0 (:func:`certify.kernel.bernstein.nonpositive`).
"""
from __future__ import annotations

import heapq

from flint import arb

from ..kernel.bernstein import nonpositive, prove_on_boxes, split_lists
from .frame import Frame

HALF = arb(0.5)


def _lists(frame: Frame) -> list:
    """Coefficient lists of the chord-frame coordinates (linear in the homogeneous ones, so they subdivide
    with the piece): [p, c (1 or 3 lists), w] or, for a degenerate chord, [r (d lists), w]."""
    n = frame.n
    w = [arb(1)] * (n + 1) if frame.w is None else list(frame.w)
    if frame.chord.degenerate:
        return [list(col) for col in zip(*frame.r)] + [w]
    if frame.dim == 2:
        return [list(frame.p), list(frame.c), w]
    return [list(frame.p)] + [list(col) for col in zip(*frame.c)] + [w]


def _point_dist2(frame: Frame, lists: list, j: int) -> arb:
    """A ball containing dist(Q_j, [A, B])^2 for control point j of a box given by its lists."""
    w = lists[-1][j]
    if frame.chord.degenerate:
        return sum((col[j] * col[j] for col in lists[:-1]), arb(0)) / (w * w)
    vv = frame.chord.vva
    p = lists[0][j]
    c2 = sum((col[j] * col[j] for col in lists[1:-1]), arb(0))
    e = arb(0).max(-p).max(p - w * vv)
    return (c2 + e * e) / (w * w * vv)


def _box(frame: Frame, lists: list) -> tuple[arb, arb]:
    """(upper, lower) of max dist^2 on a box: the hull bound and the attained endpoint values."""
    n = len(lists[0]) - 1
    lo = _point_dist2(frame, lists, 0).lower().max(_point_dist2(frame, lists, n).lower())
    up = lo
    for j in range(n + 1):
        up = up.max(_point_dist2(frame, lists, j).upper())
    return up, lo


def within(frame: Frame, level: arb, hint=None, max_boxes: int = 96) -> tuple[bool | None, int]:
    """Certify that every point of the piece lies within ``level`` of its segment.

    Returns (True, boxes) when proved, (False, boxes) when a point of the curve is certainly farther, (None,
    boxes) when the budget ran out. ``hint``: optional (t0, t1) Arb balls in (0, 1), split points tried
    first (around the estimated maximiser)."""
    if frame.n == 1:
        return True, 0
    if frame.dim == 2 and not frame.chord.degenerate and frame.in_range():
        inv, w = frame.chord.inv_len, frame.w
        up, down = [], []
        for j, cj in enumerate(frame.c):
            e = level if w is None else level * w[j]
            x = cj * inv
            up.append(x - e)
            down.append(-x - e)
        ok1, b1 = nonpositive(up, HALF, max_boxes, hint)
        if not ok1:
            return ok1, b1
        ok2, b2 = nonpositive(down, HALF, max_boxes, hint)
        return ok2, b1 + b2
    return _within_hull(frame, level * level, hint, max_boxes)


def _within_hull(frame: Frame, level2: arb, hint, max_boxes: int):
    def decide(box):
        up, lo = _box(frame, box)
        return True if up <= level2 else (False if lo > level2 else None)

    return prove_on_boxes(_lists(frame), decide, split_lists, HALF, max_boxes, hint)


def enclose(frame: Frame, rtol: float = 2.0 ** -10, floor: arb | None = None, max_boxes: int = 400
            ) -> tuple[arb, int]:
    """A ball [lo, hi] containing the largest distance of the piece from its segment, by best-first
    subdivision until hi <= lo (1 + rtol) (or until hi <= ``floor``, when the piece cannot hold the overall
    maximum), within ``max_boxes``. Returns (ball, boxes)."""
    if frame.n == 1:
        return arb(0), 0
    lists = _lists(frame)
    up, lo = _box(frame, lists)
    best_lo = lo
    heap = [(-float(up.mid()), 0, up, lists)]
    counter = boxes = 1
    factor = arb((1 + rtol) ** 2)
    floor2 = None if floor is None else floor * floor
    while heap:
        _, _, up, box = heap[0]
        if up <= best_lo * factor or (floor2 is not None and up <= floor2):
            break
        if boxes >= max_boxes:
            break
        heapq.heappop(heap)
        for half in split_lists(box, HALF):
            boxes += 1
            u, lo = _box(frame, half)
            best_lo = best_lo.max(lo)
            counter += 1
            heapq.heappush(heap, (-float(u.mid()), counter, u, half))
    top = best_lo
    for _, _, u, _ in heap:
        top = top.max(u)
    lo2, hi2 = best_lo.max(arb(0)), top
    return lo2.sqrt().union(hi2.sqrt()), boxes
