"""The broad phase: certified bounding boxes and the pairs of boxes that meet.

A rational Bezier curve with positive weights lies in the convex hull of its control points (each point
of the curve is a convex combination of them, with coefficients w_i B_i(t) / sum_j w_j B_j(t) >= 0), so the
axis-aligned box of the control points contains the curve. The box is computed exactly (min / max of the
rational coordinates) and then rounded *outward* to floats; boxes are closed, so two curves that touch
have boxes that touch, and touching boxes are reported. Two curves whose boxes do not meet cannot meet.

Two ways to find the meeting pairs, both exact on the float boxes:

* :func:`sweep_pairs` (the default): sort the boxes by their left edge and, for each box, take the boxes
  whose left edge lies within its x-range (a binary search in the sorted edges), keeping those whose
  y-ranges meet. Cost O(n log n + k + s), s the number of x-overlapping pairs examined.
* :func:`strtree_pairs`: shapely's STRtree (a packed R-tree) queried with every box (envelope test).

``benchmarks/bench_arrange.py`` measures both; the sweep is the default (see README: it is as fast at the
sizes measured and needs no dependency).
"""
from __future__ import annotations


from ..kernel.fp import float_down, float_up

Box = tuple  # (xlo, ylo, xhi, yhi) floats


def control_box(curve) -> Box:
    """A float box (xlo, ylo, xhi, yhi) containing the planar curve: the box of its control points, rounded
    outward."""
    xs = [p[0] for p in curve.points]
    ys = [p[1] for p in curve.points]
    return float_down(min(xs)), float_down(min(ys)), float_up(max(xs)), float_up(max(ys))


def _axes(pa, pb):
    """Candidate separating directions: the normals of the segments joining two points of one set (the
    hull edges are among them), then, for hulls that are points or segments, the directions of all
    segments joining two points of either set."""
    for pts in (pa, pb):
        for i in range(len(pts)):
            for j in range(i + 1, len(pts)):
                yield pts[j][1] - pts[i][1], pts[i][0] - pts[j][0]
    both = list(pa) + list(pb)
    for i in range(len(both)):
        for j in range(i + 1, len(both)):
            yield both[j][0] - both[i][0], both[j][1] - both[i][1]


def hulls_disjoint(pa, pb) -> bool:
    """True when the convex hulls of the point sets ``pa`` and ``pb`` (exact rationals) are disjoint,
    decided exactly by the separating-axis test: two disjoint convex polygons are separated along the
    normal of one of their edges, and every hull edge joins two of the points (degenerate hulls — points,
    segments — along a direction joining two points). Curves with positive weights lie in the hulls of
    their control points."""
    for nx, ny in _axes(pa, pb):
        if nx == 0 and ny == 0:
            continue
        da = [nx * p[0] + ny * p[1] for p in pa]
        db = [nx * p[0] + ny * p[1] for p in pb]
        if max(da) < min(db) or max(db) < min(da):
            return True
    return False


def boxes_meet(a: Box, b: Box) -> bool:
    """The closed boxes a and b have a common point."""
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


def sweep_chunks(boxes, chunk: int = 1 << 20):
    """The pairs of :func:`sweep_pairs` as a stream of chunks (a, b) of numpy int arrays, a < b, at most
    about ``chunk`` x-overlapping pairs examined per chunk (memory O(n + chunk), whatever the number of
    pairs), in no particular order within a chunk. ``boxes``: a sequence of (xlo, ylo, xhi, yhi) or an
    (n, 4) array.

    After sorting by the left edge, the boxes meeting box k in x and coming after it are the run
    k+1 .. end[k]-1, end[k] found by binary search of its right edge among the left edges; the (k, j) of
    consecutive runs are generated together and kept when their y-ranges meet."""
    import numpy as np

    arr = np.asarray(boxes, dtype=float).reshape(-1, 4)
    n = len(arr)
    if n < 2:
        return
    order = np.argsort(arr[:, 0], kind="stable")
    xlo, ylo, xhi, yhi = (arr[order, k] for k in range(4))
    ends = np.searchsorted(xlo, xhi, side="right")  # boxes j > k with xlo[j] <= xhi[k] meet k in x
    counts = np.maximum(ends - np.arange(1, n + 1), 0)
    csum = np.cumsum(counts)
    k0 = 0
    while k0 < n:
        base = csum[k0 - 1] if k0 else 0
        k1 = max(k0 + 1, int(np.searchsorted(csum, base + chunk, side="right")))
        k1 = min(k1, n)
        c = counts[k0:k1]
        total = int(c.sum())
        if total:
            first = np.repeat(np.arange(k0, k1), c)
            starts = np.repeat(np.cumsum(c) - c, c)
            second = first + 1 + (np.arange(total) - starts)
            keep = (ylo[second] <= yhi[first]) & (ylo[first] <= yhi[second])
            a, b = order[first[keep]], order[second[keep]]
            if len(a):
                yield np.minimum(a, b), np.maximum(a, b)
        k0 = k1


SMALL = 64  # up to this many boxes, :func:`sweep_small` (plain Python) instead of the numpy sweep


def sweep_small(boxes: list) -> list[tuple[int, int]]:
    """The pairs of :func:`sweep_chunks` for a few boxes (a list of (xlo, ylo, xhi, yhi) floats, no NaN), in
    the same order (min, max) as its single chunk, by the same steps in plain Python: a stable sort on the
    left edges, the run k+1 .. end[k]-1 of each box (bisect of its right edge), the y-test."""
    from bisect import bisect_right

    n = len(boxes)
    order = sorted(range(n), key=lambda i: boxes[i][0])  # stable, as numpy's kind="stable"
    srt = [boxes[i] for i in order]
    xlo = [b[0] for b in srt]
    out = []
    for k in range(n - 1):
        _, ylo_k, xhi_k, yhi_k = srt[k]
        for j in range(k + 1, bisect_right(xlo, xhi_k)):
            bj = srt[j]
            if bj[1] <= yhi_k and ylo_k <= bj[3]:
                a, b = order[k], order[j]
                out.append((a, b) if a < b else (b, a))
    return out


def sweep_pairs(boxes, chunk: int = 1 << 22) -> list[tuple[int, int]]:
    """Every pair (i, j), i < j, of closed boxes that meet, sorted (sort and sweep on x, vectorised:
    :func:`sweep_chunks`)."""
    if len(boxes) < 2:
        return []
    import numpy as np

    parts = list(sweep_chunks(boxes, chunk))
    if not parts:
        return []
    a = np.concatenate([p[0] for p in parts])
    b = np.concatenate([p[1] for p in parts])
    idx = np.lexsort((b, a))
    return list(zip(a[idx].tolist(), b[idx].tolist()))


def strtree_pairs(boxes) -> list[tuple[int, int]]:
    """The same pairs as :func:`sweep_pairs`, from shapely's STRtree (envelope queries). Needs shapely."""
    import numpy as np
    import shapely

    n = len(boxes)
    if n < 2:
        return []
    arr = np.asarray(boxes, dtype=float).reshape(n, 4)
    geoms = shapely.box(arr[:, 0], arr[:, 1], arr[:, 2], arr[:, 3])
    tree = shapely.STRtree(geoms)
    src, dst = tree.query(geoms)  # envelope intersection, closed
    keep = src < dst
    out = sorted(zip(src[keep].tolist(), dst[keep].tolist()))
    return out


def brute_pairs(boxes) -> list[tuple[int, int]]:
    """All meeting pairs by testing every pair (the reference for tests and the benchmark)."""
    n = len(boxes)
    return [(i, j) for i in range(n) for j in range(i + 1, n) if boxes_meet(boxes[i], boxes[j])]
