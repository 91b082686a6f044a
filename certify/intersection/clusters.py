"""Merging the unresolved parameter rectangles into cluster boxes (connected components)."""
from __future__ import annotations

from dataclasses import dataclass

from flint import arb

from .result import CLUSTER, Intersection


@dataclass
class Rect:
    """A closed parameter rectangle [t0, t1] x [s0, s1] that may hold intersections, with a float box
    [xlo, xhi] x [ylo, yhi] enclosing the common points it may hold."""

    t0: float
    t1: float
    s0: float
    s1: float
    xlo: float
    xhi: float
    ylo: float
    yhi: float
    balls: tuple | None = None  # (t, s, x, y) arb balls, tighter than the floats, when known


def wide(r: Rect, tol: float) -> bool:
    """The rectangle is wider than ``tol`` in t or s (its balls' widths when known)."""
    if r.balls is not None:
        return bool(2 * r.balls[0].rad() > tol or 2 * r.balls[1].rad() > tol)
    return r.t1 - r.t0 > tol or r.s1 - r.s0 > tol


def _span(lo: float, hi: float) -> arb:
    return arb(lo).union(arb(hi))


def _slack(q: Rect, r: Rect) -> float:
    """Rectangles closer than their own size are merged too (a hull of boxes still holds everything)."""
    return max(q.t1 - q.t0, q.s1 - q.s0, r.t1 - r.t0, r.s1 - r.s0)


def merge(rects: list[Rect]) -> list[Intersection]:
    """One cluster Intersection per connected component of touching (or nearly touching) rectangles (t and s hulls; the point
    enclosure is the hull of the components' point boxes)."""
    n = len(rects)
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    order = sorted(range(n), key=lambda i: rects[i].t0)
    active: list[int] = []
    for i in order:
        r = rects[i]
        active = [j for j in active if rects[j].t1 + _slack(rects[j], r) >= r.t0]
        for j in active:
            q = rects[j]
            g = _slack(q, r)
            if q.t0 <= r.t1 + g and r.t0 <= q.t1 + g and q.s0 <= r.s1 + g and r.s0 <= q.s1 + g:
                a, b = find(i), find(j)
                if a != b:
                    parent[a] = b
        active.append(i)
    groups: dict[int, list[Rect]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(rects[i])
    out = []
    for g in groups.values():
        if len(g) == 1 and g[0].balls is not None:
            t, s, x, y = g[0].balls
            out.append(Intersection(t=t, s=s, point=(x, y), status=CLUSTER))
            continue
        t0, t1 = min(r.t0 for r in g), max(r.t1 for r in g)
        s0, s1 = min(r.s0 for r in g), max(r.s1 for r in g)
        xlo, xhi = min(r.xlo for r in g), max(r.xhi for r in g)
        ylo, yhi = min(r.ylo for r in g), max(r.yhi for r in g)
        out.append(Intersection(t=_span(t0, t1), s=_span(s0, s1), point=(_span(xlo, xhi), _span(ylo, yhi)),
                                status=CLUSTER))
    out.sort(key=lambda x: (float(x.t.mid()), float(x.s.mid())))
    return out


def components(rects: list[tuple]) -> list[list[tuple]]:
    """Connected components of closed parameter rectangles (t0, t1, s0, s1) that touch or overlap."""
    n = len(rects)
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    order = sorted(range(n), key=lambda i: rects[i][0])
    active: list[int] = []
    for i in order:
        r = rects[i]
        active = [j for j in active if rects[j][1] >= r[0]]
        for j in active:
            q = rects[j]
            if q[2] <= r[3] and r[2] <= q[3]:
                a, b = find(i), find(j)
                if a != b:
                    parent[a] = b
        active.append(i)
    groups: dict = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(rects[i])
    return list(groups.values())
