"""Float estimates that steer the search. They never decide anything: every piece that is kept is
certified afterwards with Arb (:mod:`.criteria`), and a wrong estimate only costs time or a vertex.

A piece is given by float homogeneous coefficient lists ``hom`` = [X_1, .., X_d, W] (W left out for a
polynomial curve); c_j, p_j are its chord-frame quantities (see :mod:`.frame`). Two estimates:

* :func:`optimal` — max over t of R(t) = sum B_j |c_j| / (|v| sum B_j w_j) = sum B_j w_j d_j / sum B_j w_j,
  the right side of (11) (the ``optimal`` bound; ``best`` equals it, as every closed form of the paper
  bounds it);
* :func:`deviation` — the largest distance of the piece from its segment (the ``true`` criterion).

Both sample at t = 1/4, 1/2, 3/4 and refine at the vertex of the parabola through the largest sample and its
neighbours; they return ``(value, t)``, t the estimated maximiser (a local parameter in [0, 1]). A piece
whose chord is a point gets the radius of its control points about that point.
"""
from __future__ import annotations

import math
from functools import lru_cache

from ..kernel.bernstein import float_basis

SAMPLES = (1 / 4, 2 / 4, 3 / 4)
STEP = 1 / 4


@lru_cache(maxsize=None)
def _basis(n: int) -> tuple:
    """B_j^n(t_k) for the sample parameters t_k, as rows."""
    return tuple(float_basis(n, t) for t in SAMPLES)


def _chord(hom: list, dim: int, W) -> tuple:
    n = len(hom[0]) - 1
    if W is None:
        A = [h[0] for h in hom[:dim]]
        B = [h[n] for h in hom[:dim]]
    else:
        w0, wn = W[0], W[n]
        A = [h[0] / w0 for h in hom[:dim]]
        B = [h[n] / wn for h in hom[:dim]]
    return A, [b - a for a, b in zip(A, B)]


def _offsets(hom: list, dim: int, W, A, v) -> list:
    """|c_j| for j = 0..n (c_0 = c_n = 0 exactly)."""
    n = len(hom[0]) - 1
    out = [0.0]
    if dim == 2:
        X, Y = hom[0], hom[1]
        v0, v1 = v
        ka = A[0] * v1 - A[1] * v0
        for j in range(1, n):
            wj = 1.0 if W is None else W[j]
            out.append(abs(X[j] * v1 - Y[j] * v0 - wj * ka))
    else:
        X, Y, Z = hom[0], hom[1], hom[2]
        v0, v1, v2 = v
        k0, k1, k2 = A[1] * v2 - A[2] * v1, A[2] * v0 - A[0] * v2, A[0] * v1 - A[1] * v0
        for j in range(1, n):
            wj = 1.0 if W is None else W[j]
            x, y, z = X[j], Y[j], Z[j]
            a = y * v2 - z * v1 - wj * k0
            b = z * v0 - x * v2 - wj * k1
            c = x * v1 - y * v0 - wj * k2
            out.append(math.sqrt(a * a + b * b + c * c))
    out.append(0.0)
    return out


def _radius(hom: list, dim: int, W, A) -> float:
    n = len(hom[0]) - 1
    best = 0.0
    for j in range(n + 1):
        wj = 1.0 if W is None else W[j]
        best = max(best, math.sqrt(sum((hom[k][j] / wj - A[k]) ** 2 for k in range(dim))))
    return best


def optimal(hom: list, dim: int, polynomial: bool) -> tuple[float, float]:
    """Estimate of max_t R(t) (the right side of (11)) and of its maximiser."""
    n = len(hom[0]) - 1
    W = None if polynomial else hom[dim]
    if dim == 2:
        X, Y = hom[0], hom[1]
        if W is None:
            ax, ay, bx, by = X[0], Y[0], X[n], Y[n]
        else:
            ax, ay, bx, by = X[0] / W[0], Y[0] / W[0], X[n] / W[n], Y[n] / W[n]
        vx, vy = bx - ax, by - ay
        vv = vx * vx + vy * vy
        if not vv > 0:
            return _radius(hom, dim, W, [ax, ay]), 0.5
        inv = 1 / math.sqrt(vv)
        ka = ax * vy - ay * vx
        a = [0.0] * (n + 1)
        if W is None:
            for j in range(1, n):
                a[j] = abs(X[j] * vy - Y[j] * vx - ka) * inv
        else:
            for j in range(1, n):
                a[j] = abs(X[j] * vy - Y[j] * vx - W[j] * ka) * inv
    else:
        A, v = _chord(hom, dim, W)
        vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
        if not vv > 0:
            return _radius(hom, dim, W, A), 0.5
        inv = 1 / math.sqrt(vv)
        a = [x * inv for x in _offsets(hom, dim, W, A, v)]
    if n == 2:  # eq (12): w1 d1 / (w1 + sqrt(w0 w2)) at t = 1 / (1 + sqrt(w2 / w0))
        if W is None:
            return a[1] / 2, 0.5
        return a[1] / (W[1] + math.sqrt(W[0] * W[2])), 1 / (1 + math.sqrt(W[2] / W[0]))
    values = []
    if W is None:
        for row in _basis(n):
            num = 0.0
            for b, x in zip(row, a):
                num += b * x
            values.append(num)
    else:
        for row in _basis(n):
            num = den = 0.0
            for b, x, y in zip(row, a, W):
                num += b * x
                den += b * y
            values.append(num / den)

    def f(t):
        row = float_basis(n, t)
        num = den = 0.0
        for b, x, y in zip(row, a, W or ONES[n]):
            num += b * x
            den += b * y
        return num / den

    return _refine(values, f)


class _Ones(dict):
    def __missing__(self, n):
        self[n] = (1.0,) * (n + 1)
        return self[n]


ONES = _Ones()


def deviation(hom: list, dim: int, polynomial: bool) -> tuple[float, float]:
    """Estimate of the largest distance of the piece from its segment, and of where it is attained."""
    W = None if polynomial else hom[-1]
    n = len(hom[0]) - 1
    A, v = _chord(hom, dim, W)
    vv = sum(x * x for x in v)
    Ws = [1.0] * (n + 1) if W is None else W

    def point(row):
        w = sum(b * y for b, y in zip(row, Ws))
        return [sum(b * x for b, x in zip(row, h)) / w - a for h, a in zip(hom[:dim], A)]

    if not vv > 0:
        def f(row):
            return math.sqrt(sum(x * x for x in point(row)))
    else:
        def f(row):
            r = point(row)
            s = sum(x * y for x, y in zip(r, v)) / vv
            s = 0.0 if s < 0 else (1.0 if s > 1 else s)
            return math.sqrt(sum((x - s * y) ** 2 for x, y in zip(r, v)))

    values = [f(row) for row in _basis(n)]
    return _refine(values, lambda t: f(float_basis(n, t)))


def _refine(values: list, f) -> tuple[float, float]:
    """The largest of the samples and of f at the vertex of the parabola through it and its neighbours."""
    k = max(range(len(values)), key=values.__getitem__)
    best, arg = values[k], SAMPLES[k]
    if 0 < k < len(values) - 1:
        a, b, c = values[k - 1], values[k], values[k + 1]
        den = a - 2 * b + c
        if den < 0:
            t = SAMPLES[k] + (a - c) / (2 * den) * STEP
        else:
            return best, arg
    else:
        t = SAMPLES[0] / 2 if k == 0 else (1 + SAMPLES[-1]) / 2
    value = f(t)
    if value > best:
        best, arg = value, t
    return best, arg
