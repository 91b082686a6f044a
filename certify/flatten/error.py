"""The error ball of a flattening: an Arb enclosure of the largest deviation of an arc from its segment.

Every kept piece carries an exact upper bound of its deviation (its certified test; pieces are tested at
min(eps, estimate (1 + 2^-11)) first, so that bound is usually tight). The lower end comes from points of
the curve: the distance of P(t) from the segment at the estimated maximisers, in Arb. Pieces whose upper
bound exceeds the lower end by more than the relative tolerance are then refined with the true deviation
(:func:`.deviation.within` at the level that closes the gap, else :func:`.deviation.enclose`), largest
estimate first. The float estimates of many pieces are computed at once with numpy when it is installed
(:mod:`.vectorised`).
"""
from __future__ import annotations

from flint import arb, fmpq

from . import estimate as E
from .bernstein import evaluate

try:  # numpy is optional: without it the estimates are computed piece by piece in Python
    from . import vectorised
except ImportError:  # pragma: no cover - exercised by a test that hides numpy
    vectorised = None
from .deviation import enclose, within
from .methods import float_fmpq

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


def error_ball(pieces: list, polynomial: bool, stats: dict, rtol: float = RTOL) -> tuple[fmpq, fmpq]:
    """Exact (lo, hi) with lo <= max over the pieces of their deviation <= hi."""
    if all(p.frame.n == 1 for p in pieces):
        stats["worst_piece"] = 0
        return fmpq(0), fmpq(0)
    dim = pieces[0].frame.dim
    floats = [p.hom_float if p.hom_float is not None else _float_lists(p.frame.hom) for p in pieces]
    value = where = None
    if len(pieces) > SMALL and vectorised is not None:  # below SMALL numpy's fixed cost exceeds Python's
        v, w = vectorised.estimates(floats, dim, polynomial)
        value, where = v.tolist(), w.tolist()
    if value is None:
        pairs = [E.deviation(h, dim, polynomial) for h in floats]
        value, where = [v for v, _ in pairs], [t for _, t in pairs]
    order = sorted(range(len(pieces)), key=lambda i: -value[i])
    stats["worst_piece"] = order[0]
    lower = arb(0)
    for i in order[:3]:
        lower = lower.max(_lower_at(pieces[i].frame, float(where[i])).lower())
    lo = lower.sqrt().lower() if lower > 0 else arb(0)
    uppers = [p.verdict.upper for p in pieces]
    goal = _exact_lower(lo) * float_fmpq(1 + rtol)
    goal_f = float(goal)
    for i in order:
        if float(uppers[i]) < goal_f * (1 - 1e-12) or uppers[i] <= goal:
            continue
        stats["error_refined"] += 1
        frame = pieces[i].frame
        if value[i] < float(goal) * (1 - 4 * rtol):
            ok, boxes = within(frame, arb(goal), _hint(where[i]), max_boxes=48)
            stats["error_boxes"] += boxes
            if ok:
                uppers[i] = goal
                continue
        ball, boxes = enclose(frame, rtol, floor=arb(goal))
        stats["error_boxes"] += boxes
        if not ball.is_finite():
            continue
        if ball.lower() > lo:
            lo = ball.lower()
            goal = _exact_lower(lo) * float_fmpq(1 + rtol)
            goal_f = float(goal)
        up = _exact_upper(ball)
        if up < uppers[i]:
            uppers[i] = up
    top = max(range(len(uppers)), key=lambda i: float(uppers[i]))
    hi = uppers[top]
    for u in uppers:  # exact among the float ties
        if float(u) >= float(hi) * (1 - 1e-12) and u > hi:
            hi = u
    return _exact_lower(lo), hi


def _hint(t: float):
    return (arb(float(t)),) if 0.02 < t < 0.98 else None


def _exact_lower(x: arb) -> fmpq:
    man, exp = x.lower().man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2 ** exp) if exp >= 0 else fmpq(man, 2 ** -exp)


def _exact_upper(x: arb) -> fmpq:
    man, exp = x.upper().man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2 ** exp) if exp >= 0 else fmpq(man, 2 ** -exp)
