"""A curve prepared for flattening: translated, weights normalised, as exact, Arb and float coefficient lists.

Translating the control points by the centre C of their bounding box and dividing the weights by their
largest do not change the curve (exact rational operations), and make the Arb and float data well scaled:
distances of size eps are then computed from coordinates of size |P - C|, not |P|, so the working
precision needs log2(size / eps) bits plus a margin, not log2(max |P| / eps).
"""
from __future__ import annotations

import math

from flint import arb, fmpq, fmpz

from ..curve import RationalBezier  # noqa: F401 (the type prepared)
from ..kernel.bernstein import to_power

GUARD_BITS = 48


class Prepared:
    """``curve`` prepared: ``center`` (exact), ``hom_arb`` / ``hom_float`` the coefficient lists [X_1, ..,
    X_d, W] of the translated homogeneous control points (W left out for a polynomial curve, whose weights
    are then all 1), ``size`` = max |P_i - C| (float), ``prec`` the working precision for tolerance eps."""

    def __init__(self, curve: RationalBezier, eps: fmpq):
        self.curve = curve
        self.n, self.dim = curve.degree, curve.dimension
        self.polynomial = curve.is_polynomial
        lo = [min(p[k] for p in curve.points) for k in range(self.dim)]
        hi = [max(p[k] for p in curve.points) for k in range(self.dim)]
        self.center = tuple((a + b) / 2 for a, b in zip(lo, hi))
        pts = [tuple(x - c for x, c in zip(p, self.center)) for p in curve.points]
        wmax = max(curve.weights)
        ws = [w / wmax for w in curve.weights]
        if self.polynomial:
            exact = [[p[k] for p in pts] for k in range(self.dim)]
        else:
            exact = [[w * p[k] for p, w in zip(pts, ws)] for k in range(self.dim)] + [ws]
        self.hom_exact = exact
        self.translated_points = pts
        self.size = max(math.sqrt(sum(float(x) ** 2 for x in p)) for p in pts)
        ratio = self.size / float(eps) if eps > 0 else 1.0
        self.prec = max(64, GUARD_BITS + max(0, math.ceil(math.log2(max(ratio, 1.0)))))
        self.hom_float = [[float(x) for x in row] for row in exact]
        # integer Bernstein coefficients C(n, i) D X_k,i, C(n, i) D W_i (D a common denominator), for vertex()
        den = 1
        for row in exact:
            for c in row:
                den = math.lcm(den, int(c.q))
        binom = [math.comb(self.n, i) for i in range(self.n + 1)]
        ints = [[fmpz(int(c * den) * b) for c, b in zip(row, binom)] for row in exact]
        self._int_coords = ints[:self.dim]
        self._int_weight = None if self.polynomial else ints[self.dim]
        self._int_one = [fmpz(den * b) for b in binom]
        plain = [[int(c * den) for c in row] for row in exact]  # D X_k,i and D W_i (all D when polynomial)
        if self.polynomial:
            plain.append([den] * (self.n + 1))
        self._power_int = [to_power(row) for row in plain]
        # the same for the untranslated curve: X_k + C_k W (a common denominator for the centre)
        cden = 1
        for c in self.center:
            cden = math.lcm(cden, int(c.q))
        wrow = self._power_int[-1]
        self._power_orig = [[x * cden + int((c * cden).p) * y for x, y in zip(row, wrow)]
                            for row, c in zip(self._power_int[:-1], self.center)] + [[y * cden for y in wrow]]
        self.hom_arb = None  # set by arb_lists() inside the working precision

    def arb_lists(self) -> list:
        """The homogeneous coefficient lists as Arb balls at the current working precision."""
        self.hom_arb = [[arb(x) for x in row] for row in self.hom_exact]
        return self.hom_arb

    def vertex(self, t: fmpq) -> tuple:
        """The exact point P(t) - C (translated coordinates), from the Bernstein form in integers: with
        t = p/q, P_k(t) = sum_i C(n,i) p^i (q-p)^(n-i) X_k,i / sum_i C(n,i) p^i (q-p)^(n-i) W_i (cheaper than
        rational arithmetic on growing denominators)."""
        p, q = t.p, t.q
        r = q - p
        n = self.n
        terms = [fmpz(1)] * (n + 1)
        pp = fmpz(1)
        for i in range(n + 1):  # p^i
            terms[i] = pp
            pp *= p
        rr = fmpz(1)
        for i in range(n, -1, -1):  # (q - p)^(n - i)
            terms[i] *= rr
            rr *= r
        w = _dot(self._int_one if self._int_weight is None else self._int_weight, terms)
        return tuple(fmpq(_dot(c, terms), w) for c in self._int_coords)

    def vertices(self, ts, translated: bool = True) -> list:
        """The exact points P(t) - C for the rationals ``ts`` (``translated=False``: the points P(t)), as
        :meth:`vertex` gives them, all at once: with t = p/q, q^n X_k(t) = sum_m e_km p^m q^(n-m) by Horner on
        the power-basis coefficients e_km, in Python integers held in numpy object arrays (each operation a
        C call on exact integers), then one rational per coordinate."""
        import numpy as np

        if not ts:
            return []
        rows = self._power_int if translated else self._power_orig
        n, k = self.n, len(ts)
        if k < 8:  # numpy's fixed cost exceeds the loop's
            return [self._vertex_power(rows, t) for t in ts]
        p = np.array([int(t.p) for t in ts], dtype=object)
        q = np.array([int(t.q) for t in ts], dtype=object)
        qs = [np.ones(k, dtype=object)]
        for _ in range(n):
            qs.append(qs[-1] * q)
        vals = []
        for e in rows:
            acc = np.full(k, e[n], dtype=object)
            for m in range(n - 1, -1, -1):
                acc = acc * p + qs[n - m] * e[m]
            vals.append(acc.tolist())
        return [tuple(fmpq(x, w) for x in xs) for *xs, w in zip(*vals)]

    def _vertex_power(self, rows, t) -> tuple:
        p, q, n = int(t.p), int(t.q), self.n
        vals = []
        for e in rows:
            acc, qq = e[n], 1
            for m in range(n - 1, -1, -1):
                qq *= q
                acc = acc * p + e[m] * qq
            vals.append(acc)
        return tuple(fmpq(x, vals[-1]) for x in vals[:-1])

    def untranslate(self, point: tuple) -> tuple:
        return tuple(x + c for x, c in zip(point, self.center))



def _dot(a: list, b: list) -> fmpz:
    acc = a[0] * b[0]
    for x, y in zip(a[1:], b[1:]):
        acc += x * y
    return acc
