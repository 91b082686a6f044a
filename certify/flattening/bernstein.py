"""Bernstein coefficient lists: de Casteljau splits and a nonpositivity certificate.

A *coefficient list* holds the n + 1 Bernstein coefficients of one polynomial of degree n on [0, 1]
(a coordinate of homogeneous control points, a weight list, ...). The functions work on floats and on Arb
balls alike (only ``+``, ``-``, ``*`` are used), so the same code serves the float search and the
certified checks; on balls every output contains the exact value.

De Casteljau is unrolled per degree (the straight-line code is generated once per degree): in CPython
that is 2-3x faster than the loop, and the split is the inner loop of flattening. Each step is the convex
combination (1 - t) x + t y: on balls its radius is the combination of the radii (x + t (y - x) would
multiply them by 1 + 2t per step, and the radii of a curve split a thousand times would explode).
"""
from __future__ import annotations

from functools import lru_cache


def _split_source(n: int) -> str:
    """Straight-line de Casteljau at t for one list of n + 1 coefficients c0..cn."""
    lines = ["def split_one(c, t):", f"    {', '.join(f'a0_{i}' for i in range(n + 1))}, = c", "    s = 1 - t"]
    for k in range(1, n + 1):
        for i in range(n + 1 - k):
            p, q = f"a{k - 1}_{i}", f"a{k - 1}_{i + 1}"
            lines.append(f"    a{k}_{i} = s * {p} + t * {q}")
    left = ", ".join(f"a{k}_0" for k in range(n + 1))
    right = ", ".join(f"a{n - k}_{k}" for k in range(n + 1))
    lines.append(f"    return [{left}], [{right}]")
    return "\n".join(lines)


@lru_cache(maxsize=None)
def _split_kernel(n: int):
    if n == 0:
        return lambda c, t: (list(c), list(c))
    namespace: dict = {}
    exec(_split_source(n), namespace)  # generated from the fixed template above, never from input
    return namespace["split_one"]


def split(lists, t):
    """De Casteljau at parameter t (float, or an Arb ball in [0, 1]) of each coefficient list:
    ``(lefts, rights)``, the coefficient lists of the restrictions to [0, t] and [t, 1], each
    reparametrised to [0, 1]."""
    kernel = _split_kernel(len(lists[0]) - 1)
    lefts, rights = [], []
    for c in lists:
        left, right = kernel(c, t)
        lefts.append(left)
        rights.append(right)
    return lefts, rights


def evaluate(c, t):
    """The polynomial sum_i c_i B_i^n(t) (de Casteljau; floats or balls)."""
    return _split_kernel(len(c) - 1)(c, t)[0][-1]


def nonpositive(c, half, max_boxes: int = 64, first=None) -> tuple[bool | None, int]:
    """Certify sum_i c_i B_i^n(t) <= 0 for every t in [0, 1], for a list of Arb balls ``c``.

    On a box the polynomial lies in the convex hull of its Bernstein coefficients (they are the control
    values of the restriction), so a box whose coefficients are all certainly <= 0 is done; an endpoint
    coefficient certainly > 0 is a value of the polynomial, a certified failure. Other boxes are split at
    ``half`` (the ball 1/2), or first at the parameters in ``first`` (a sorted tuple of Arb balls in (0, 1),
    e.g. just around the float estimate of the maximiser, where the coefficients converge fastest).

    Returns ``(True, boxes)`` (proved), ``(False, boxes)`` (a certified positive value) or
    ``(None, boxes)`` (the budget ran out: not proved).
    """
    kernel = _split_kernel(len(c) - 1)
    stack = []
    if first:
        rest, prev = c, None
        for u in first:  # split at first[0], then the right part at the image of first[1], ...
            local = u if prev is None else (u - prev) / (1 - prev)
            left, rest = kernel(rest, local)
            stack.append(left)
            prev = u
        stack.append(rest)
    else:
        stack.append(c)
    boxes = 0
    while stack:
        box = stack.pop()
        boxes += 1
        if all(x <= 0 for x in box):
            continue
        if box[0] > 0 or box[-1] > 0:
            return False, boxes
        if boxes >= max_boxes:
            return None, boxes
        left, right = kernel(box, half)
        stack.append(right)
        stack.append(left)
    return True, boxes
