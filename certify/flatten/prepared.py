"""A curve prepared for flattening: translated, weights normalised, as exact, Arb and float coefficient lists.

Translating the control points by the centre C of their bounding box and dividing the weights by their
largest do not change the curve (exact rational operations), and make the Arb and float data well scaled:
distances of size eps are then computed from coordinates of size |P - C|, not |P|, so the working
precision needs log2(size / eps) bits plus a margin, not log2(max |P| / eps).
"""
from __future__ import annotations

import math

from flint import arb, fmpq, fmpz

from ..curve import RationalBezier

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
        self.translated = RationalBezier(pts, None if self.polynomial else ws)
        if self.polynomial:
            exact = [[p[k] for p in pts] for k in range(self.dim)]
        else:
            exact = [[w * p[k] for p, w in zip(pts, ws)] for k in range(self.dim)] + [ws]
        self.hom_exact = exact
        self.size = max(math.sqrt(sum(float(x) ** 2 for x in p)) for p in pts)
        self.extent = max(float(b - a) for a, b in zip(lo, hi))
        ratio = self.size / float(eps) if eps > 0 else 1.0
        self.prec = max(64, GUARD_BITS + max(0, math.ceil(math.log2(max(ratio, 1.0)))))
        self.hom_float = [[float(x) for x in row] for row in exact]
        coords, weight = self.translated.polynomials()
        den = 1
        for poly in coords + [weight]:
            for c in poly.coeffs():
                den = math.lcm(den, int(c.q))
        # integer coefficients (common denominator) of X_k(t) and W(t), lowest degree first, padded to n + 1
        self._int_coords = [_padded([fmpz(int(c * den)) for c in poly.coeffs()], self.n) for poly in coords]
        self._int_weight = _padded([fmpz(int(c * den)) for c in weight.coeffs()], self.n)
        self.hom_arb = None  # set by arb_lists() inside the working precision

    def arb_lists(self) -> list:
        """The homogeneous coefficient lists as Arb balls at the current working precision."""
        self.hom_arb = [[arb(x) for x in row] for row in self.hom_exact]
        return self.hom_arb

    def vertex(self, t: fmpq) -> tuple:
        """The exact point P(t) - C (translated coordinates): X_k(t) / W(t) by a homogeneous Horner scheme in
        integers, t = p/q (cheaper than rational arithmetic on the growing denominators)."""
        p, q = t.p, t.q
        n = self.n
        qp = [fmpz(1)] * (n + 1)
        for i in range(1, n + 1):
            qp[i] = qp[i - 1] * q
        w = _horner(self._int_weight, p, qp)
        return tuple(fmpq(_horner(c, p, qp), w) for c in self._int_coords)

    def untranslate(self, point: tuple) -> tuple:
        return tuple(x + c for x, c in zip(point, self.center))



def _padded(coeffs: list, n: int) -> list:
    return coeffs + [fmpz(0)] * (n + 1 - len(coeffs))


def _horner(c: list, p: int, qp: list) -> int:
    """sum_i c_i p^i q^(n-i) for qp = [1, q, ..., q^n] (fmpz)."""
    n = len(c) - 1
    acc = c[n]
    for i in range(n - 1, -1, -1):
        acc = acc * p + c[i] * qp[n - i]
    return acc
