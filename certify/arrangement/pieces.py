"""Pieces of a curve (exact sub-curves on rational parameter intervals) and the narrow phase on a pair of
pieces: :func:`certify.intersect`, with its boxes mapped back to the parameters of the whole curves.

**Ownership.** When a curve is cut into pieces p_0 < p_1 < ... < p_m, piece k *owns* the parameters
[p_k, p_{k+1}) (the last piece owns [p_{m-1}, 1]). A box of intersect on the piece pair (k, l) that lies
exactly on the right end of piece k (its t is the single number p_{k+1}, radius 0) holds no zero owned by
(k, l); the same zeros are found by the pair that owns them. Such boxes are dropped, so an intersection at
a cut is reported once. Nothing else is ever dropped except by an exact proof (see :mod:`.monotone`).
"""
from __future__ import annotations

from flint import arb, ctx, fmpq

from ..kernel.balls import bits_below_point, endpoints, stable
from .broad import control_box
from .result import CLUSTER, UNIQUE

PREC = 256  # precision of the parameter maps (the boxes stay enclosures; tight boxes stay tight)


class Piece:
    """The curve on [lo, hi]: ``good`` when it is proved injective (``dirs``: the directions of its
    hodograph, see :meth:`certify.arrangement.monotone.Hodograph.directions`)."""

    __slots__ = ("whole", "lo", "hi", "good", "dirs", "_curve", "_box")

    def __init__(self, whole, lo, hi, good: bool = False, dirs=None):
        self.whole, self.lo, self.hi = whole, fmpq(lo), fmpq(hi)
        self.good, self.dirs = good, dirs
        self._curve = self._box = None

    @property
    def width(self) -> fmpq:
        return self.hi - self.lo

    def curve(self):
        if self._curve is None:
            self._curve = self.whole.restrict(self.lo, self.hi)
        return self._curve

    def box(self):
        if self._box is None:
            self._box = control_box(self.curve())
        return self._box

    def global_param(self, u: arb) -> arb:
        """The whole curve's parameter of the piece's parameter u (an enclosure, exact when it can be), at a
        precision that keeps the rounding far below the ball's own radius (or its last bit)."""
        if self.lo == 0 and self.hi == 1:
            return u
        with ctx.workprec(max(PREC, bits_below_point(u) + 64)):
            return arb(self.lo) + arb(self.width) * u

    def __repr__(self) -> str:
        return f"Piece([{self.lo}, {self.hi}], good={self.good})"


class Box:
    """A box found by the narrow phase, in the parameters of the whole curves; ``tags``: the marked
    points (joins, shared ends of consecutive pieces) it contains."""

    __slots__ = ("t", "s", "point", "status", "tags")

    def __init__(self, t, s, point, status, tags=()):
        self.t, self.s = stable(t), stable(s)  # the balls the answer's states rebuild exactly
        self.point, self.status, self.tags = tuple(point), status, set(tags)

    def meets(self, other: "Box") -> bool:
        return bool(self.t.overlaps(other.t) and self.s.overlaps(other.s))

    def __repr__(self) -> str:
        return f"Box(t={self.t}, s={self.s}, {self.status}, tags={self.tags})"


def _exactly(x: arb, v: int) -> bool:
    return bool(x.rad() == 0 and x.mid() == v)


def _exact_ends(x: arb) -> tuple[fmpq, fmpq]:
    """Rationals lo <= x <= hi, clipped to [0, 1]."""
    lo, hi = endpoints(x)
    return max(lo, fmpq(0)), min(hi, fmpq(1))


def _span(lo: float, hi: float) -> arb:
    return arb(lo).union(arb(hi))


def _point_from_pieces(pa: Piece, pb: Piece, t: arb, s: arb) -> tuple:
    """An enclosure of the common point(s) of a box: the control boxes of both curves restricted to
    the box's parameter ranges (each contains its restricted curve), intersected."""
    ta, tb = _exact_ends(t)
    sa, sb = _exact_ends(s)
    boxes = []
    for p, lo, hi in ((pa, ta, tb), (pb, sa, sb)):
        if lo < hi:
            boxes.append(control_box(p.curve().restrict(lo, hi)))
        else:
            boxes.append(control_box(p.curve()))
    (ax0, ay0, ax1, ay1), (bx0, by0, bx1, by1) = boxes
    x0, x1, y0, y1 = max(ax0, bx0), min(ax1, bx1), max(ay0, by0), min(ay1, by1)
    if x0 > x1 or y0 > y1:  # cannot happen for a box holding a zero; keep an honest enclosure
        x0, x1, y0, y1 = min(ax0, bx0), max(ax1, bx1), min(ay0, by0), max(ay1, by1)
    return _span(x0, x1), _span(y0, y1)


def _tighten(pa: Piece, pb: Piece, x, tol: float, counters):
    """A unique box wider than tol (intersect's Krawczyk iteration can stop early, e.g. on two pieces of one
    curve, whose equations share a component): intersect again on the sub-pieces it spans and keep the
    answer when it is one unique box inside it. Returns the (possibly) tighter Intersection."""
    from ..intersection import intersect

    (t0, t1), (s0, s1) = _exact_ends(x.t), _exact_ends(x.s)
    if not (t0 < t1 and s0 < s1):
        return x
    sa, sb = Piece(pa.curve(), t0, t1), Piece(pb.curve(), s0, s1)
    if counters is not None:
        counters["intersect_calls"] = counters.get("intersect_calls", 0) + 1
    res = intersect(sa.curve(), sb.curve(), tol=tol)
    inside = []
    for y in res.intersections:
        t, s = sa.global_param(y.t), sb.global_param(y.s)
        if t.overlaps(x.t) and s.overlaps(x.s):
            inside.append((y, t, s))
    if len(inside) == 1 and inside[0][0].status == UNIQUE and x.t.contains(inside[0][1]) \
            and x.s.contains(inside[0][2]):
        y, t, s = inside[0]
        return type(x)(t=t, s=s, point=y.point, status=UNIQUE)
    return x


def solve(pa: Piece, pb: Piece, tol: float, *, last_a: bool, last_b: bool, marks=(), counters=None):
    """Intersect two pieces; return (boxes, overlaps, complete) in whole-curve parameters.

    ``last_a`` / ``last_b``: the piece is the last of its curve's cut (else boxes exactly on its right end
    are dropped: ownership). ``marks``: (u, v, tag) points of the pieces' own parameter square; a box
    containing (u, v) gets the tag. An overlap is a tuple (t_lo, t_hi, s_lo, s_hi) of balls."""
    from ..intersection import intersect

    if counters is not None:
        counters["intersect_calls"] = counters.get("intersect_calls", 0) + 1
    res = intersect(pa.curve(), pb.curve(), tol=tol)
    boxes = []
    for x in res.intersections:
        if (not last_a and _exactly(x.t, 1)) or (not last_b and _exactly(x.s, 1)):
            continue
        if x.status == UNIQUE and (2 * x.t.rad() > tol or 2 * x.s.rad() > tol):
            x = _tighten(pa, pb, x, tol, counters)
        tags = {tag for u, v, tag in marks if x.t.contains(u) and x.s.contains(v)}
        point = x.point
        if not all(c.is_finite() for c in point):
            point = _point_from_pieces(pa, pb, x.t, x.s)
        boxes.append(Box(pa.global_param(x.t), pb.global_param(x.s), point, x.status, tags))
    overlaps = []
    for o in res.overlaps:
        (tl, th), (sl, sh) = o.t_interval(), o.s_interval()
        overlaps.append((pa.global_param(tl), pa.global_param(th), pb.global_param(sl), pb.global_param(sh)))
    return boxes, overlaps, bool(res.complete)


def merge(boxes: list[Box]) -> list[Box]:
    """Boxes of one curve pair that meet are one component, returned as one box: a single box as it is,
    several as a cluster holding their hulls (which holds every zero any of them holds)."""
    n = len(boxes)
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if boxes[i].meets(boxes[j]):
                a, b = find(i), find(j)
                if a != b:
                    parent[a] = b
    groups: dict[int, list[Box]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(boxes[i])
    out = []
    for g in groups.values():
        if len(g) == 1:
            out.append(g[0])
            continue
        t, s, x, y = g[0].t, g[0].s, g[0].point[0], g[0].point[1]
        tags = set()
        for b in g:
            t, s = t.union(b.t), s.union(b.s)
            x, y = x.union(b.point[0]), y.union(b.point[1])
            tags |= b.tags
        out.append(Box(t, s, (x, y), CLUSTER, tags))
    return out


__all__ = ["Piece", "Box", "solve", "merge", "UNIQUE", "CLUSTER"]
