"""Float estimates that steer the search. They never decide anything: every piece that is kept is
certified afterwards with Arb (:mod:`.criteria`), and a wrong estimate only costs time or a vertex.

A :class:`FloatPiece` is a piece in the frame of its own chord, in floats (see :mod:`.frame` for c_j, p_j).
From it:

* :func:`optimal` — max over t of R(t) = sum B_j w_j d_j / sum B_j w_j, the right side of (11) (the
  ``optimal`` bound; the ``best`` bound equals it, since every closed form of the paper bounds it);
* :func:`deviation` — the largest distance of the piece from its segment (the ``true`` criterion).

Both sample the rational function at t = k/6 and refine at the vertex of the parabola through the largest
sample and its neighbours; they return ``(value, t)``, t the estimated maximiser.
"""
from __future__ import annotations

import math
from functools import lru_cache

from .bernstein import _split_kernel

SAMPLES = tuple(k / 6 for k in range(1, 6))


@lru_cache(maxsize=None)
def _basis(n: int) -> tuple:
    """B_j^n(t_k) for the sample parameters t_k, as rows."""
    out = []
    for t in SAMPLES:
        s = 1 - t
        out.append(tuple(math.comb(n, j) * t ** j * s ** (n - j) for j in range(n + 1)))
    return tuple(out)


class FloatPiece:
    """Float chord-frame data of a piece given by float homogeneous coefficient lists ``hom``
    ([X_1, .., X_d, W], or without W for a polynomial curve)."""

    __slots__ = ("n", "dim", "w", "c", "p", "vv", "degenerate", "hom")

    def __init__(self, hom: list, polynomial: bool):
        self.hom = hom
        dim = len(hom) - (0 if polynomial else 1)
        self.dim = dim
        n = len(hom[0]) - 1
        self.n = n
        W = None if polynomial else hom[-1]
        self.w = W
        if W is None:
            A = [h[0] for h in hom[:dim]]
            B = [h[n] for h in hom[:dim]]
        else:
            A = [h[0] / W[0] for h in hom[:dim]]
            B = [h[n] / W[n] for h in hom[:dim]]
        v = [b - a for a, b in zip(A, B)]
        vv = sum(x * x for x in v)
        self.vv = vv
        self.degenerate = not vv > 0
        one = 1.0
        if dim == 2:
            X, Y = hom[0], hom[1]
            ka = A[0] * v[1] - A[1] * v[0]
            ad = A[0] * v[0] + A[1] * v[1]
            c, p = [], []
            for j in range(n + 1):
                wj = one if W is None else W[j]
                c.append(X[j] * v[1] - Y[j] * v[0] - wj * ka)
                p.append(X[j] * v[0] + Y[j] * v[1] - wj * ad)
        else:
            X, Y, Z = hom[0], hom[1], hom[2]
            ka = (A[1] * v[2] - A[2] * v[1], A[2] * v[0] - A[0] * v[2], A[0] * v[1] - A[1] * v[0])
            ad = A[0] * v[0] + A[1] * v[1] + A[2] * v[2]
            c, p = [], []
            for j in range(n + 1):
                wj = one if W is None else W[j]
                x, y, z = X[j], Y[j], Z[j]
                c.append((y * v[2] - z * v[1] - wj * ka[0], z * v[0] - x * v[2] - wj * ka[1],
                          x * v[1] - y * v[0] - wj * ka[2]))
                p.append(x * v[0] + y * v[1] + z * v[2] - wj * ad)
        self.c, self.p = c, p


def _weights(fp: FloatPiece) -> list:
    return [1.0] * (fp.n + 1) if fp.w is None else fp.w


def _refine(values: list, f) -> tuple[float, float]:
    """The largest of the samples and of f at the vertex of the parabola through it and its neighbours."""
    k = max(range(len(values)), key=values.__getitem__)
    best, arg = values[k], SAMPLES[k]
    if 0 < k < len(values) - 1:
        a, b, c = values[k - 1], values[k], values[k + 1]
        den = a - 2 * b + c
        if den < 0:
            t = SAMPLES[k] + (a - c) / (2 * den) * (1 / 6)
            v = f(t)
            if v > best:
                best, arg = v, t
    elif k == 0:
        v = f(SAMPLES[0] / 2)
        if v > best:
            best, arg = v, SAMPLES[0] / 2
    else:
        t = (1 + SAMPLES[-1]) / 2
        v = f(t)
        if v > best:
            best, arg = v, t
    return best, arg


def optimal(fp: FloatPiece) -> tuple[float, float]:
    """Estimate of max_t R(t), the right side of (11) (see the module docstring), and its maximiser."""
    if fp.degenerate:
        return math.inf, 0.5
    n = fp.n
    inv = 1 / math.sqrt(fp.vv)
    if fp.dim == 2:
        a = [abs(x) * inv for x in fp.c]
    else:
        a = [math.sqrt(x * x + y * y + z * z) * inv for x, y, z in fp.c]
    w = _weights(fp)
    if n == 2:  # eq (12): the maximum is w1 d1 / (w1 + sqrt(w0 w2)), at t = 1 / (1 + sqrt(w2 / w0))
        return a[1] / (w[1] + math.sqrt(w[0] * w[2])), 1 / (1 + math.sqrt(w[2] / w[0]))
    kernel = _split_kernel(n)

    def f(t):
        return kernel(a, t)[0][-1] / kernel(w, t)[0][-1]

    values = []
    for row in _basis(n):
        num = den = 0.0
        for b, x, y in zip(row, a, w):
            num += b * x
            den += b * y
        values.append(num / den)
    return _refine(values, f)


def deviation(fp: FloatPiece) -> tuple[float, float]:
    """Estimate of the largest distance of the piece from its segment, and where it is attained."""
    n, w = fp.n, _weights(fp)
    kernel = _split_kernel(n)
    hom = fp.hom
    if fp.degenerate:
        dim = fp.dim
        A = [h[0] / w[0] for h in hom[:dim]]

        def f(t):
            W = kernel(w, t)[0][-1]
            return math.sqrt(sum((kernel(h, t)[0][-1] / W - a) ** 2 for h, a in zip(hom[:dim], A)))
    else:
        vv = fp.vv
        p = fp.p
        if fp.dim == 2:
            c = fp.c
            cs = None
        else:
            cs = [list(col) for col in zip(*fp.c)]

        def f(t):
            W = kernel(w, t)[0][-1]
            P = kernel(p, t)[0][-1]
            if cs is None:
                C2 = kernel(c, t)[0][-1] ** 2
            else:
                C2 = sum(kernel(col, t)[0][-1] ** 2 for col in cs)
            E = max(0.0, -P, P - W * vv)
            return math.sqrt((C2 + E * E) / vv) / W

    values = [f(t) for t in SAMPLES]
    return _refine(values, f)
