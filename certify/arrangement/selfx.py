"""Self-intersections of one curve: every a(t) = a(s) with t < s (loops, a closed curve's end points), and
clusters around cusps.

0. A polynomial cubic that is not a closed contour is first given to the closed form of :mod:`.loop` (no
   loop, or its one double point as a unique box); the general path below runs on what it leaves.
1. :func:`partition` cuts [0, 1] at exact rational parameters into pieces that are proved injective by
   the half-plane lemma of :mod:`.monotone` (bisection where needed), cutting exactly at the rational
   cusps (roots of odd multiplicity of g = gcd of the hodograph's components) and isolating the irrational
   ones in rational intervals narrower than tol/4 (*bad* pieces: nothing is proved on them).
   Consecutive good pieces are then refined until the directions of both lie in one open half-plane: the
   two together are injective, so they meet only at their shared end point (a trivial solution t = s,
   dropped by that proof). Where the shared point is a cusp this cannot hold; the pair is then
   intersected and what lies at the shared point becomes a ``cluster``.
2. Every other pair of pieces (k < l) whose certified boxes meet is intersected with
   :func:`certify.intersect`; boxes are mapped back to the whole curve's parameters (ownership at the cuts,
   :mod:`.pieces`). A bad piece C gives the cluster C x C.
3. A closed contour of one segment (a(0) = a(1) exactly) has its closing join at t = 0, s = 1: the first
   and last pieces are refined until their directions lie in one half-plane (then they meet only there)
   or the join is left to intersect.
Clusters that meet are merged (hulls), so a cusp comes out as one cluster of width <= tol.
"""
from __future__ import annotations

from collections import deque
from fractions import Fraction
from functools import lru_cache

from flint import arb, fmpq

from ..kernel.balls import stable
from .broad import boxes_meet, hulls_disjoint
from .loop import cubic_loop
from .monotone import Hodograph, open_half_plane
from .pieces import CLUSTER, UNIQUE, Box, Piece, merge, solve

MAX_BISECT = 64  # a free interval is bisected at most this deep before its pieces count as bad
CLOSED_FORM = True  # polynomial cubics first through :func:`.loop.cubic_loop` (False: the general path only)


@lru_cache(maxsize=64)
def tol_fmpq(tol: float) -> fmpq:
    """tol exactly (a float's binary value), converted once per value."""
    f = Fraction(tol)
    return fmpq(f.numerator, f.denominator)


def _good(curve, hodo, lo, hi, sigma) -> Piece:
    dirs = hodo.directions(lo, hi, sigma)
    return Piece(curve, lo, hi, open_half_plane(dirs), dirs)


def _bisect(curve, hodo, lo, hi, wmin, out: list) -> None:
    """Good pieces covering [lo, hi] (an interval without cusps), in order; a piece narrower than wmin
    that still fails the test is kept as bad."""
    sigma = hodo.sign(lo, hi)
    stack = [(lo, hi, 0)]
    while stack:
        a, b, depth = stack.pop()
        p = _good(curve, hodo, a, b, sigma)
        if p.good or b - a <= wmin or depth >= MAX_BISECT:
            out.append(p)
            continue
        m = (a + b) / 2
        stack.append((m, b, depth + 1))
        stack.append((a, m, depth + 1))


def _halves(p: Piece, hodo) -> tuple[Piece, Piece]:
    """A good piece cut in two; both halves are good (their directions are convex combinations of the
    parent's) and, together, injective."""
    m = (p.lo + p.hi) / 2
    sigma = hodo.sign(p.lo, p.hi)
    return (Piece(p.whole, p.lo, m, True, hodo.directions(p.lo, m, sigma)),
            Piece(p.whole, m, p.hi, True, hodo.directions(m, p.hi, sigma)))


def partition(curve, hodo: Hodograph, wmin: fmpq):
    """(pieces, proved) with pieces covering [0, 1] in order and proved[k] True when pieces k and k+1
    are proved to meet only at their shared end point."""
    intervals = hodo.cusp_intervals(wmin)
    cusps = set(hodo.cusps)
    cuts = sorted({fmpq(0), fmpq(1)} | cusps | {x for iv in intervals for x in iv})
    bad = set(intervals)
    raw: list[Piece] = []
    for lo, hi in zip(cuts, cuts[1:]):
        if (lo, hi) in bad:
            raw.append(Piece(curve, lo, hi, False))
        else:
            _bisect(curve, hodo, lo, hi, wmin, raw)
    pieces, proved = [raw[0]], []
    todo = deque(raw[1:])
    while todo:
        nxt = todo.popleft()
        cur = pieces[-1]
        while True:
            if not (cur.good and nxt.good) or cur.hi in cusps:
                proved.append(False)
                break
            if open_half_plane(cur.dirs + nxt.dirs):
                proved.append(True)
                break
            if cur.width <= wmin and nxt.width <= wmin:
                proved.append(False)
                break
            if cur.width > wmin:
                c1, c2 = _halves(cur, hodo)
                pieces[-1] = c1
                pieces.append(c2)
                proved.append(True)
                cur = c2
            if nxt.width > wmin:
                n1, n2 = _halves(nxt, hodo)
                todo.appendleft(n2)  # n1 | n2 passes the test again: halves of one good piece
                nxt = n1
        pieces.append(nxt)
    return pieces, proved


def _close(pieces: list, proved: list, hodo, wmin) -> bool:
    """Refine the first and last pieces until the path last piece -> first piece (through the closing
    join a(1) = a(0)) has its directions in one open half-plane; True when proved."""
    if len(pieces) == 1 and pieces[0].good and pieces[0].width > wmin:
        h1, h2 = _halves(pieces[0], hodo)
        pieces[:] = [h1, h2]
        proved[:] = [True]
    while True:
        head, tail = pieces[0], pieces[-1]
        if len(pieces) < 2 or not (head.good and tail.good):
            return False
        if open_half_plane(tail.dirs + head.dirs):
            return True
        if head.width <= wmin and tail.width <= wmin:
            return False
        if head.width > wmin:
            h1, h2 = _halves(head, hodo)
            pieces[:1] = [h1, h2]
            proved.insert(0, True)
        if tail.width > wmin:
            t1, t2 = _halves(pieces[-1], hodo)
            pieces[-1:] = [t1, t2]
            proved.append(True)


def self_intersections(curve, tol: float, closed: bool = False, counters=None, hodo=None):
    """(boxes, overlaps, complete) for a(t) = a(s), t < s, in the whole curve's parameters (t on the
    earlier piece). ``closed``: a(0) = a(1) is the closing join of a one-segment contour (the box holding
    t = 0, s = 1 is tagged "join"). ``hodo``: a function returning the curve's :class:`Hodograph`, if one
    is at hand (called only if the general path runs).

    A polynomial cubic (not closed) is first given to the closed form of :mod:`.loop` (when
    :data:`CLOSED_FORM`); what it settles counts as one piece and one ``closed_form`` in ``counters``."""
    counters = counters if counters is not None else {}
    if CLOSED_FORM and not closed:
        got = cubic_loop(curve, tol_fmpq(tol))
        if got is not None:
            counters["pieces"] = counters.get("pieces", 0) + 1
            counters["closed_form"] = counters.get("closed_form", 0) + 1
            return got, [], True
    wmin = tol_fmpq(tol) / 4
    hodo = hodo() if hodo is not None else Hodograph(curve)
    pieces, proved = partition(curve, hodo, wmin)
    closing = _close(pieces, proved, hodo, wmin) if closed else False
    group, cusp_boxes = _cusps(curve, hodo, pieces, proved, wmin)
    m = len(pieces)
    reach = _reach(pieces)
    counters["pieces"] = counters.get("pieces", 0) + m
    counters["joins_proved"] = counters.get("joins_proved", 0) + int(closing)
    boxes: list[Box] = []
    overlaps: list = []
    complete = True
    boxes += cusp_boxes
    for p in pieces:
        if not p.good and id(p) not in group:  # nothing is proved on it: it may hold a tiny loop
            x0, y0, x1, y1 = p.box()  # the control box holds the piece
            t = arb(p.lo).union(arb(p.hi))
            boxes.append(Box(t, t, (arb(x0).union(arb(x1)), arb(y0).union(arb(y1))), CLUSTER, {"cusp"}))
    if closing:
        p0 = curve.points[0]
        boxes.append(Box(arb(0), arb(1), (arb(p0[0]), arb(p0[1])), UNIQUE, {"join", "proved"}))
    for k in range(m):
        for l in range(k + 1, m):
            if l <= reach[k] or (l == k + 1 and proved[k]):
                continue  # pieces k..l together are injective
            if closing and k == 0 and l == m - 1:
                continue
            pk, pl = pieces[k], pieces[l]
            if id(pk) in group and group.get(id(pl)) == group[id(pk)]:
                continue  # both in one certified cusp window (:mod:`.cusp`)
            if not boxes_meet(pk.box(), pl.box()) or hulls_disjoint(pk.curve().points, pl.curve().points):
                continue
            marks = []
            if l == k + 1:
                marks.append((1, 0, "shared"))
            if closed and k == 0 and l == m - 1:
                marks.append((0, 1, "join"))
            got, ovs, ok = solve(pk, pl, tol / 4, last_a=False, last_b=(l == m - 1), marks=marks,
                                 counters=counters)
            complete &= ok
            overlaps += ovs
            for b in got:
                if "shared" in b.tags:
                    if b.status == UNIQUE and "join" not in b.tags:
                        continue  # its single zero is the shared end point t = s: not a self-intersection
                    b.tags.add("cusp")
                    b.status = CLUSTER
                boxes.append(b)
    return _finish(merge(boxes)), overlaps, complete


def _split(pieces: list, proved: list, k: int, hodo) -> None:
    """Cut the good piece k in halves (in place)."""
    h1, h2 = _halves(pieces[k], hodo)
    pieces[k:k + 1] = [h1, h2]
    proved.insert(k, True)


def _cusps(curve, hodo, pieces: list, proved: list, wmin):
    """Certify the neighbourhood of each cusp (:mod:`.cusp`): returns ({id(piece): window number} for the
    pieces of each certified window, their cluster boxes). Pieces next to a cusp are halved until the
    window satisfies the lemma (or they are narrower than wmin: then nothing is claimed there)."""
    from .cusp import CuspCertificate

    sites = []
    for k in range(len(pieces)):
        p = pieces[k]
        if not p.good and 0 < k < len(pieces) - 1 and pieces[k - 1].good and pieces[k + 1].good:
            sites.append((k - 1, k + 1, p.lo, p.hi))
        elif p.good and k + 1 < len(pieces) and p.hi in hodo.cusps and pieces[k + 1].good:
            sites.append((k, k + 1, p.hi, p.hi))
    group, boxes = {}, []
    for number, (kl, kr, c_lo, c_hi) in enumerate(reversed(sites)):
        cert = CuspCertificate(curve, hodo, c_lo, c_hi, wmin)
        if not cert.ok:
            continue
        while True:
            got = cert.window(pieces[kl].lo, pieces[kr].hi)
            if got is not None:
                break
            left, right = pieces[kl], pieces[kr]
            if left.width <= wmin and right.width <= wmin:
                break
            if right.width > wmin:
                _split(pieces, proved, kr, hodo)  # keep the left half, next to the cusp
            if left.width > wmin:
                _split(pieces, proved, kl, hodo)
                kl += 1
                kr += 1
        if got is None:
            continue
        a, b = got
        for p in pieces[kl:kr + 1]:
            group[id(p)] = number
        sub = Piece(curve, a, b)
        x0, y0, x1, y1 = sub.box()
        t = arb(a).union(arb(b))
        boxes.append(Box(t, t, (arb(x0).union(arb(x1)), arb(y0).union(arb(y1))), CLUSTER, {"cusp", "proved"}))
    return group, boxes


def _reach(pieces: list) -> list[int]:
    """reach[k]: the largest l such that the directions of pieces k..l all lie in one open half-plane (the
    path of those pieces is injective, so no two of them meet except at shared ends); reach[k] = k for a
    bad piece. Non-decreasing in k, found with two pointers."""
    m = len(pieces)
    reach = [0] * m
    l = 0
    for k in range(m):
        l = max(l, k)
        if not pieces[k].good:
            reach[k] = k
            continue
        dirs = [v for p in pieces[k:l + 1] for v in p.dirs]
        while l + 1 < m and pieces[l + 1].good and open_half_plane(dirs + pieces[l + 1].dirs):
            l += 1
            dirs += pieces[l].dirs
        reach[k] = l
    return reach


def _finish(boxes: list[Box]) -> list[Box]:
    """A cusp cluster covers both parameters: t and s become the same interval (their hull)."""
    for b in boxes:
        if "cusp" in b.tags:
            h = stable(b.t.union(b.s))
            b.t = b.s = h
            b.status = CLUSTER
    return boxes
