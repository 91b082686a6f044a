"""Rigorous 1-D maximisation by Arb branch-and-bound.

``maximize(f, df, lo, hi)`` encloses max_{lo <= t <= hi} f(t) for a function given as Arb callables
(``f`` and its derivative ``df``, both valid on balls). Used for the ``optimal`` bound and as an
independent check of :func:`certify.height.max_height`.
"""
from __future__ import annotations

import heapq
from collections.abc import Callable
from dataclasses import dataclass

from flint import arb, ctx, fmpq


@dataclass(frozen=True)
class MaxEnclosure:
    """``value`` contains the maximum; ``argmax`` contains at least one maximiser; ``boxes`` examined."""

    value: arb
    argmax: arb
    boxes: int


def ball(a: fmpq, b: fmpq) -> arb:
    """A ball containing the interval [a, b]."""
    return arb(a).union(arb(b))


def maximize(
    f: Callable[[arb], arb],
    df: Callable[[arb], arb],
    lo=fmpq(0),
    hi=fmpq(1),
    *,
    prec: int = 128,
    rel_tol: float | None = None,
    max_boxes: int = 20000,
) -> MaxEnclosure:
    """Enclose max f on [lo, hi].

    Lower bound: the largest certified value f(t) at points examined. Upper bound: the largest upper
    endpoint over the boxes not discarded, where a box's value is enclosed by the intersection of the
    naive and mean-value forms, and a box on which ``df`` has a fixed sign is replaced by its maximising
    endpoint. The result is rigorous whatever the budget; the budget only limits its width.
    """
    lo, hi = fmpq(lo), fmpq(hi)
    tol = arb(2) ** (-(prec - 12)) if rel_tol is None else arb(rel_tol)
    with ctx.workprec(prec + 20):
        best_lo = arb(-1) * arb(10) ** 300
        best_t = arb(lo)
        boxes = 0

        def point(t: fmpq):
            nonlocal best_lo, best_t
            v = f(arb(t))
            if v.lower() > best_lo:
                best_lo, best_t = v.lower(), arb(t)
            return v

        point(lo)
        point(hi)
        heap: list = []
        counter = 0

        def push(a: fmpq, b: fmpq):
            nonlocal boxes, counter
            boxes += 1
            x = ball(a, b)
            d = df(x)
            if d > 0 or d < 0:
                point(b if d > 0 else a)  # monotone box: its maximum is an endpoint, already certified
                return
            mid = (a + b) / 2
            fm = point(mid)
            upper = (fm + d * (x - arb(mid))).upper()
            naive = f(x).upper()
            if not upper.is_finite() or (naive.is_finite() and naive < upper):
                upper = naive  # the tighter of the two forms; a non-finite one never wins
            counter += 1
            key = -float(upper.mid()) if upper.is_finite() else float("-inf")  # unknown boxes first
            heapq.heappush(heap, (key, counter, a, b, upper))

        push(lo, hi)
        while heap:
            neg, _, a, b, upper = heap[0]
            if upper.is_finite() and upper <= best_lo:
                heapq.heappop(heap)
                continue
            if boxes >= max_boxes or (upper.is_finite() and upper - best_lo <= tol * abs(best_lo)):
                break
            heapq.heappop(heap)
            mid = (a + b) / 2
            push(a, mid)
            push(mid, b)
        live = [(item[4], item[2], item[3]) for item in heap if not item[4] <= best_lo]
        top = best_lo
        arg = best_t
        for upper, a, b in live:
            top = top.max(upper) if upper.is_finite() else arb("+inf")
        if live:
            # a maximiser lies either at best_t or in a live box
            arg = arg.union(ball(min(a for _, a, _ in live), max(b for _, _, b in live)))
        value = best_lo.union(top) if top.is_finite() else arb(0, "+inf")
    return MaxEnclosure(value=+value, argmax=arg, boxes=boxes)
