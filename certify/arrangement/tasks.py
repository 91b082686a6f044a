"""The narrow phase as picklable tasks, so that any ``concurrent.futures.Executor`` (a process pool, a Dask
cluster's executor) can run it.

A batch is ``(tol, curves, tasks)``: ``curves`` maps a curve number to its exact data (tuples of
``fmpq``, which pickle), ``tasks`` is a list of ``("self", i, closed)`` (the self-intersections of curve i,
:mod:`.selfx`) and ``("pair", i, j, joins[, hulls_meet])`` (curves i < j, :mod:`.pairs`). :func:`run_batch` returns, per
task, ``(records, overlaps, complete, counters)`` with every ball as its exact integer state
(:mod:`.result`), so the answer crosses process boundaries unchanged.
"""
from __future__ import annotations

import time

from flint import arb, ctx

from ..curve import RationalBezier
from ..kernel.balls import bits_below_point, rational_state, stable
from .monotone import Hodograph
from .pairs import END_START, START_END, pair_intersections
from .pieces import Box
from .result import CLUSTER, UNIQUE, ball_state
from .selfx import self_intersections


def curve_state(c: RationalBezier) -> tuple:
    return (c.points, c.weights)


def curve_of(state: tuple) -> RationalBezier:
    points, weights = state
    return RationalBezier(points, weights)


_UNIT = arb((1, -1), (1, -1))  # [1/2 +- 1/2] = [0, 1], exactly


def _clip(x: arb) -> arb:
    """A parameter box cut to the curve's domain [0, 1] (it holds parameters of points of the curve); the
    box itself when the cut ball, rounded outward, would reach beyond it."""
    if x.lower() >= 0 and x.upper() <= 1:
        return x
    with ctx.workprec(max(ctx.prec, 64 + bits_below_point(x))):
        y = stable(x.intersection(_UNIT))
    return y if x.contains(y) else x


def _records(i: int, j: int, boxes, overlaps) -> tuple[list, list]:
    recs = []
    for b in boxes:
        status = b.status if "cusp" not in b.tags else CLUSTER
        recs.append((i, j, ball_state(_clip(b.t)), ball_state(_clip(b.s)), ball_state(b.point[0]),
                     ball_state(b.point[1]), status, "join" in b.tags))
    ovs = [(i, j) + tuple(ball_state(x) for x in o) for o in overlaps]
    return recs, ovs


_JOIN_STATES: dict = {}


def _join_state(key):
    """The states of the t, s balls of a proved join box (Box then _records, at 53 bits), computed once."""
    if key not in _JOIN_STATES:
        with ctx.workprec(53):
            t, s = (arb(1), arb(0)) if key == END_START else (arb(0), arb(1))
            b = Box(t, s, (arb(0), arb(0)), UNIQUE)
            _JOIN_STATES[key] = (ball_state(_clip(b.t)), ball_state(_clip(b.s)))
    return _JOIN_STATES[key]


def join_records(i: int, j: int, kinds: tuple, a, points: dict, ends=None) -> list:
    """The records of joins of curves i < j (``a`` = curve i) proved with h = 1 by a screen: the boxes
    :func:`.pairs.pair_intersections` returns then (the shared point as arb balls at 53 bits, unique,
    tagged join), as states. ``points`` caches the states of each point's balls (by the point object, which
    consecutive segments of a reader share); ``ends``: curve i's end-point states, if known
    (:meth:`.screen.CurveArrays.end_states`)."""
    out = []
    for kind in (END_START, START_END):
        if kind in kinds:
            if ends is not None:
                x, y = (ends[2], ends[3]) if kind == END_START else (ends[0], ends[1])
                ts = _JOIN_STATES.get(kind) or _join_state(kind)
                out.append((i, j, ts[0], ts[1], x, y, UNIQUE, True))
                continue
            p = a.points[-1] if kind == END_START else a.points[0]
            xy = points.get(id(p))
            if xy is None or xy[0] is not p:
                xy = points[id(p)] = (p, rational_state(p[0]), rational_state(p[1]))  # arb(x) at 53 bits
            ts = _JOIN_STATES.get(kind) or _join_state(kind)
            out.append((i, j, ts[0], ts[1], xy[1], xy[2], UNIQUE, True))
    return out


def run_task(tol: float, curves: dict, task: tuple, hodographs: dict | None = None) -> tuple:
    """Run one task; ``hodographs`` caches each curve's Hodograph across the tasks of a batch."""
    counters: dict = {}
    cache = hodographs if hodographs is not None else {}

    def hodo(i):
        if i not in cache:
            cache[i] = Hodograph(curves[i])
        return cache[i]

    t0 = time.thread_time()
    with ctx.workprec(53):  # the same starting precision in every process
        if task[0] == "self":
            _, i, closed = task
            boxes, overlaps, ok = self_intersections(curves[i], tol, closed, counters, lambda: hodo(i))
            recs, ovs = _records(i, i, boxes, overlaps)
        else:
            _, i, j, joins, *meet = task
            hs = (hodo(i), hodo(j)) if joins else None
            boxes, overlaps, ok = pair_intersections(curves[i], curves[j], tol, joins, counters, hs,
                                                     hulls_meet=bool(meet and meet[0]))
            recs, ovs = _records(i, j, boxes, overlaps)
    counters["cpu_seconds"] = time.thread_time() - t0
    return recs, ovs, ok, counters


def run_batch(batch: tuple) -> list[tuple]:
    """Run every task of a batch (in this process); the result pickles."""
    tol, states, tasks = batch
    curves = {i: curve_of(st) for i, st in states.items()}
    cache: dict = {}
    return [run_task(tol, curves, task, cache) for task in tasks]


def _curves_of(task: tuple) -> tuple:
    return (task[1],) if task[0] == "self" else (task[1], task[2])


def make_batches(tol: float, curves: list, tasks: list, size: int) -> list[tuple]:
    out = []
    for k in range(0, len(tasks), size):
        chunk = tasks[k:k + size]
        needed = sorted({i for task in chunk for i in _curves_of(task)})
        out.append((tol, {i: curve_state(curves[i]) for i in needed}, chunk))
    return out
