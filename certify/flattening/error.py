"""The error ball of a flattening: an Arb enclosure of the largest deviation of an arc from its segment.

Every kept piece carries an exact upper bound of its deviation (its certified test; pieces are tested at
min(eps, estimate (1 + 2^-11)) first, so that bound is usually tight). The lower end comes from points of
the curve: the distance of P(t) from the segment at the estimated maximisers, in Arb. Pieces whose upper
bound exceeds the lower end by more than the relative tolerance are then refined with the true deviation
(:func:`.deviation.within` at the level that closes the gap, else :func:`.deviation.enclose`), largest
estimate first. The float estimates of many pieces are computed at once with numpy
(:mod:`.vectorised`).
"""
from __future__ import annotations

import heapq

from flint import arb, fmpq

from . import estimate as E
from ..kernel.balls import exact
from ..kernel.bernstein import evaluate
from ..kernel.numbers import exact_float
from . import vectorised
from .deviation import enclose, within
from .methods import FloatPiece

RTOL = 2.0 ** -9
SMALL = 24
def _float_lists(hom: list) -> list:
    return [[float(x.mid()) for x in row] for row in hom]


def _lower_at(frame, t: float) -> arb:
    """A ball containing dist(P(t), segment)^2 at the local parameter t of the piece (a curve point)."""
    tb = arb(t)
    vals = [evaluate(row, tb) for row in frame.hom]
    ch = frame.chord
    point = vals if frame.w is None else [x / vals[-1] for x in vals[:-1]]
    rel = [x - a for x, a in zip(point, ch.Aa)]
    if ch.degenerate:
        return sum((x * x for x in rel), arb(0))
    v = ch.va
    s = sum((x * y for x, y in zip(rel, v)), arb(0)) / ch.vva
    clamp = s.max(arb(0)).min(arb(1))
    return sum(((x - clamp * y) * (x - clamp * y) for x, y in zip(rel, v)), arb(0))


def _lower_exact(prep, pieces, i: int, t: float) -> arb:
    """A ball containing dist(P(tau), [P(a), P(b)])^2 for piece i, from the exact vertices (in Arb), at
    tau = a + t (b - a) rounded to a float inside [a, b]: a value the curve attains."""
    piece = pieces[i]
    a, b = piece.a, piece.b
    tau = exact_float(float(a) + t * (float(b) - float(a)))
    if not a <= tau <= b:
        tau = (a + b) / 2
    prev = pieces[i - 1] if i > 0 else None
    scaled = bool(prep.data.scale_exponent)  # then in the scaled frame of the pieces' bounds
    A = prev.P if isinstance(prev, FloatPiece) and prev.P is not None and not scaled else None
    B = None if scaled else piece.P
    pts = prep.vertices([t for t, have in ((a, A), (b, B), (tau, None)) if have is None], translated=scaled)
    it = iter(pts)
    A = A if A is not None else next(it)
    B = B if B is not None else next(it)
    X = next(it)
    A, B, X = ([arb(c) for c in P] for P in (A, B, X))  # balls containing the exact coordinates
    v = [q - p for p, q in zip(A, B)]
    r = [q - p for p, q in zip(A, X)]
    vv = sum((c * c for c in v), arb(0))
    if not vv > 0:
        return arb(0)  # a lower bound all the same (never for the float filter's pieces: their chords are proper)
    s = (sum((c * d for c, d in zip(r, v)), arb(0)) / vv).max(arb(0)).min(arb(1))
    return sum(((c - s * d) * (c - s * d) for c, d in zip(r, v)), arb(0))


def error_ball(pieces: list, polynomial: bool, stats: dict, rtol: float = RTOL, *, degree: int | None = None,
               dim: int | None = None, prep=None) -> tuple[fmpq, fmpq]:
    """Exact (lo, hi) with lo <= max over the pieces of their deviation <= hi. (``degree``, ``dim``: of the
    curve, when known; ``prep``: the prepared curve, for exact lower values on the float filter's pieces:
    then their Arb frames are built only for the pieces refined.)"""
    if (degree == 1) if degree is not None else all(p.frame.n == 1 for p in pieces):
        stats["worst_piece"] = 0
        return fmpq(0), fmpq(0)
    if dim is None:
        dim = pieces[0].frame.dim
    k = len(pieces)
    value, where = [0.0] * k, [0.5] * k
    rest = []
    for i, p in enumerate(pieces):
        dev = getattr(p, "dev", None)  # the float filter's pieces come with their estimate
        if dev is None:
            rest.append(i)
        else:
            value[i], where[i] = dev
    if rest:
        floats = [pieces[i].hom_float if pieces[i].hom_float is not None else _float_lists(pieces[i].frame.hom)
                  for i in rest]
        if len(rest) > SMALL:  # below SMALL numpy's fixed cost exceeds Python's
            v, w = vectorised.estimates(floats, dim, polynomial)
            pairs = zip(v.tolist(), w.tolist())
        else:
            pairs = [E.deviation(h.tolist() if hasattr(h, "tolist") else h, dim, polynomial) for h in floats]
        for i, (v, t) in zip(rest, pairs):
            value[i], where[i] = v, t
    top3 = heapq.nlargest(3, range(k), key=value.__getitem__)
    stats["worst_piece"] = top3[0]
    lower = arb(0)
    for i in top3:
        if prep is not None and isinstance(pieces[i], FloatPiece):
            lower = lower.max(_lower_exact(prep, pieces, i, float(where[i])).lower())
        else:
            lower = lower.max(_lower_at(pieces[i].frame, float(where[i])).lower())
    lo = lower.sqrt().lower() if lower > 0 else arb(0)
    uppers = [None] * k  # exact upper bounds, made when compared

    def upper(i):
        if uppers[i] is None:
            uppers[i] = pieces[i].verdict.upper
        return uppers[i]

    uf = [p.upper_f if isinstance(p, FloatPiece) else float(upper(i)) for i, p in enumerate(pieces)]
    goal = exact(lo.lower()) * exact_float(1 + rtol)
    goal_f = float(goal)
    candidates = sorted((i for i in range(k) if uf[i] >= goal_f * (1 - 1e-12)), key=lambda i: -value[i])
    for i in candidates:
        if uf[i] < goal_f * (1 - 1e-12) or upper(i) <= goal:
            continue
        stats["error_refined"] += 1
        frame = pieces[i].frame
        if value[i] < float(goal) * (1 - 4 * rtol):
            ok, boxes = within(frame, arb(goal), _hint(where[i]), max_boxes=48)
            stats["error_boxes"] += boxes
            if ok:
                uppers[i], uf[i] = goal, float(goal)
                continue
        ball, boxes = enclose(frame, rtol, floor=arb(goal))
        stats["error_boxes"] += boxes
        if not ball.is_finite():
            continue
        if ball.lower() > lo:
            lo = ball.lower()
            goal = exact(lo.lower()) * exact_float(1 + rtol)
            goal_f = float(goal)
        up = exact(ball.upper())
        if up < upper(i):
            uppers[i], uf[i] = up, float(up)
    top = max(range(k), key=uf.__getitem__)
    hi = upper(top)
    for i in range(k):  # exact among the float ties
        if uf[i] >= uf[top] * (1 - 1e-12) and upper(i) > hi:
            hi = upper(i)
    return exact(lo.lower()), hi


def _hint(t: float):
    return (arb(float(t)),) if 0.02 < t < 0.98 else None
