"""The error ball of a flattening: an Arb enclosure of the largest deviation of an arc from its segment.

Every kept piece carries an exact upper bound of its deviation (its certified test). The lower end comes
from points of the curve: the distance of P(t) from the segment at the estimated maximisers, in Arb.
Pieces whose upper bound exceeds the running lower end by more than the relative tolerance are then
refined with the true deviation (:func:`.deviation.within` at the level that would close the gap, else
:func:`.deviation.enclose`), largest estimate first, so the ball is tight where it matters and cheap where
it does not.
"""
from __future__ import annotations

from flint import arb, fmpq

from . import estimate as E
from .bernstein import evaluate
from .deviation import enclose, within
from .methods import float_fmpq

RTOL = 2.0 ** -10


def _float_lists(hom: list) -> list:
    return [[float(x.mid()) for x in row] for row in hom]


def _lower_at(frame, t: float) -> arb:
    """A ball containing dist(P(t), segment)^2 at the local parameter t of the piece (a curve point)."""
    tb = arb(t)
    vals = [evaluate(row, tb) for row in frame.hom]
    ch = frame.chord
    if frame.w is None:
        point = vals
    else:
        point = [x / vals[-1] for x in vals[:-1]]
    rel = [x - a for x, a in zip(point, ch.Aa)]
    if ch.degenerate:
        return sum((x * x for x in rel), arb(0))
    v = ch.va
    s = sum((x * y for x, y in zip(rel, v)), arb(0)) / ch.vva
    clamp = s.max(arb(0)).min(arb(1))
    return sum(((x - clamp * y) ** 2 for x, y in zip(rel, v)), arb(0))


def error_ball(pieces: list, polynomial: bool, stats: dict, rtol: float = RTOL) -> tuple[fmpq, fmpq]:
    """Exact (lo, hi) with lo <= max_i deviation_i <= hi."""
    if all(p.frame.n == 1 for p in pieces):
        return fmpq(0), fmpq(0)
    est = []
    for p in pieces:
        fp = E.FloatPiece(_float_lists(p.frame.hom), polynomial)
        est.append(E.deviation(fp))
    order = sorted(range(len(pieces)), key=lambda i: -est[i][0])
    lower = arb(0)
    for i in order[:3]:
        d2 = _lower_at(pieces[i].frame, est[i][1])
        lower = lower.max(d2.lower())
    lo = lower.sqrt().lower() if lower > 0 else arb(0)
    uppers = [p.verdict.upper for p in pieces]
    target = None
    for i in order:
        lo_q = _exact(lo)
        goal = lo_q * float_fmpq(1 + rtol)
        if uppers[i] <= goal:
            continue
        stats["error_refined"] += 1
        frame = pieces[i].frame
        value = est[i][0]
        if value < float(goal) * (1 - 2 * rtol):
            ok, boxes = within(frame, arb(goal), None, max_boxes=48)
            stats["error_boxes"] += boxes
            if ok:
                uppers[i] = goal
                continue
        ball, boxes = enclose(frame, rtol, floor=arb(goal))
        stats["error_boxes"] += boxes
        lo = lo.max(ball.lower())
        up = _upper_exact(ball)
        if up < uppers[i]:
            uppers[i] = up
    target = max(uppers)
    return _exact(lo), target


def _exact(x: arb) -> fmpq:
    man, exp = x.lower().man_exp() if x.rad() != 0 else x.man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2 ** exp) if exp >= 0 else fmpq(man, 2 ** -exp)


def _upper_exact(x: arb) -> fmpq:
    man, exp = x.upper().man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2 ** exp) if exp >= 0 else fmpq(man, 2 ** -exp)
