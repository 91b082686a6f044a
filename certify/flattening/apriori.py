"""A priori segment counts: how many pieces of equal parameter length suffice for tolerance eps.

* **Wang's formula** (polynomial curves; as in Skia's ``WangsFormula.h``): k = ceil(sqrt(n(n-1)/8 * M / eps)),
  M = max_i |P_{i+2} - 2 P_{i+1} + P_i|. On [t_i, t_i + 1/k] the curve is within (1/k)^2/8 sup|P''| of the
  linear interpolant of its end points, a point of the segment, and sup|P''| <= n(n-1) M.
* **Zheng-Sederberg** (rational quadratics; J. Zheng, T. W. Sederberg, *Estimating tessellation parameter
  intervals for rational curves and surfaces*, ACM TOG 19(1), 2000, Theorem 3 / Corollary 1, in the form of
  Skia's ``WangsFormula::conic``): for weights (1, w, 1) and control points translated to the centre of
  their bounding box, k = ceil(sqrt((|P0 - 2wP1 + P2| + max(0, r - eps) |2 - 2w|) / (4 min(w, 1) eps))),
  r = max_i |P_i|. Other end weights are first brought to the standard form (w_0 = w_2) by the
  reparametrisation of the paper's section 1; when sqrt(w_2/w_0) is irrational the rational stand-in
  leaves w_0 != w_2 and the expression is evaluated with r in place of max(0, r - eps) and the weights as
  they are — the form :func:`standard_form` proves.
* **this project's count** (rational curves of any degree n >= 2, used for n >= 3): k = ceil(sqrt(n(n-1)
  (M_X + r M_W) / (8 eps min_i w_i))), M_X = max_i |Delta^2 (w_i (P_i - C))|, M_W = max_i |Delta^2 w_i|,
  r = max_i |P_i - C|, after the reparametrisation t = u / (u + c (1 - u)) (weights w_i c^(n-i)) with the
  rational c > 0 that minimises the count, starting from the standard form's c = (w_n/w_0)^(1/n). Why: with
  X = sum B_i w_i (P_i - C), W = sum B_i w_i and X_L, W_L their linear interpolants on a piece of width
  1/k, the point l = X_L / W_L lies on the segment and W (P - l) = (X - X_L) - (W - W_L) l, so
  |P - l| <= (|X - X_L| + r |W - W_L|) / min w_i <= n(n-1)/(8k^2) (M_X + r M_W) / min w_i. Ledger:
  ``flatten.apriori.*`` (the identities behind each step for n = 2..6, and the final inequality).

All counts are certified upper bounds (Arb), so the a priori guarantee holds for the returned k; the
pieces are still certified one by one after the fact (:mod:`.methods`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from flint import arb, fmpq

from ..curve import RationalBezier
from ..kernel.numbers import exact_root


@dataclass(frozen=True)
class Count:
    """``k`` pieces of equal length in the parameter u, where t = u / (u + c (1 - u)) (c = 1: t = u)."""

    k: int
    formula: str
    c: fmpq
    proved: bool = False  # every step of this count proved in proofs/claims/flatten.toml (n = 2..4)

    def params(self) -> list:
        """The exact parameters t_0 = 0 < ... < t_k = 1."""
        out = []
        for i in range(self.k + 1):
            u = fmpq(i, self.k)
            out.append(u if self.c == 1 else u / (u + self.c * (1 - u)))
        return out


def _ceil_sqrt(x: arb) -> int:
    """The smallest integer k >= 1 with k >= sqrt(every point of the ball x), for x >= 0."""
    if not x.is_finite():
        raise ValueError("a priori count: not finite")
    up = x.upper()
    k = max(1, math.isqrt(int(up.ceil().unique_fmpz())) if up > 0 else 1)
    while arb(k) * k < up:
        k += 1
    while k > 1 and arb(k - 1) * (k - 1) >= up:
        k -= 1
    return k


def _norm(v) -> arb:
    return sum((arb(x) * arb(x) for x in v), arb(0)).sqrt()


def _center(points) -> tuple:
    dim = len(points[0])
    return tuple((min(p[k] for p in points) + max(p[k] for p in points)) / 2 for k in range(dim))


def wang(curve: RationalBezier, eps: fmpq) -> Count:
    """Wang's formula (polynomial curves)."""
    n, P = curve.degree, curve.points
    if n < 2:
        return Count(1, "wang", fmpq(1), True)
    m2 = max(sum(((a - 2 * b + c) ** 2 for a, b, c in zip(P[i], P[i + 1], P[i + 2])), fmpq(0))
             for i in range(n - 1))
    # k^2 >= n(n-1)/8 M / eps  <=>  (8 eps k^2 / (n(n-1)))^2 >= M^2: decided exactly
    k = max(1, math.isqrt(math.ceil(float(n * (n - 1)) / 8 * math.sqrt(float(m2)) / float(eps))))
    while (8 * eps * k * k / (n * (n - 1))) ** 2 < m2:
        k += 1
    while k > 1 and (8 * eps * (k - 1) ** 2 / (n * (n - 1))) ** 2 >= m2:
        k -= 1
    return Count(k, "wang", fmpq(1), n <= 4)


def _reparametrised(curve: RationalBezier, c: fmpq) -> list:
    """Weights w_i c^(n-i) of the curve in the parameter u, t = u / (u + c (1 - u)) (same points)."""
    n = curve.degree
    return [w * c ** (n - i) for i, w in enumerate(curve.weights)]


def _dyadic(x: float, bits: int = 16) -> fmpq:
    m, e = math.frexp(x)
    q = round(m * 2 ** bits)
    shift = bits - e
    return fmpq(q, 2 ** shift) if shift >= 0 else fmpq(q * 2 ** (-shift))


def _standard_c(curve: RationalBezier) -> tuple[fmpq, bool]:
    """The standard form's c = (w_n/w_0)^(1/n), exactly when rational, else a dyadic stand-in."""
    n, w = curve.degree, curve.weights
    c = exact_root(w[-1] / w[0], n)
    if c is not None:
        return c, True
    return _dyadic((float(w[-1]) / float(w[0])) ** (1 / n)), False


def _peano_terms(points, weights, center) -> tuple[arb, arb, arb, arb]:
    """(M_X, M_W, r, min w) of this project's count, as balls."""
    n = len(points) - 1
    rel = [tuple(x - c for x, c in zip(p, center)) for p in points]
    hom = [tuple(w * x for x in p) for p, w in zip(rel, weights)]
    mx = arb(0)
    mw = arb(0)
    for i in range(n - 1):
        mx = mx.max(_norm([a - 2 * b + c for a, b, c in zip(hom[i], hom[i + 1], hom[i + 2])]))
        mw = mw.max(abs(arb(weights[i] - 2 * weights[i + 1] + weights[i + 2])))
    r = arb(0)
    for p in rel:
        r = r.max(_norm(p))
    return mx, mw, r, arb(min(weights))


def _float_count(curve: RationalBezier, c: float, center) -> float:
    n = curve.degree
    w = [float(x) * c ** (n - i) for i, x in enumerate(curve.weights)]
    rel = [[float(x - k) for x, k in zip(p, center)] for p in curve.points]
    mx = mw = 0.0
    for i in range(n - 1):
        d = [w[i] * a - 2 * w[i + 1] * b + w[i + 2] * cc for a, b, cc in zip(rel[i], rel[i + 1], rel[i + 2])]
        mx = max(mx, math.sqrt(sum(x * x for x in d)))
        mw = max(mw, abs(w[i] - 2 * w[i + 1] + w[i + 2]))
    r = max(math.sqrt(sum(x * x for x in p)) for p in rel)
    return n * (n - 1) * (mx + r * mw) / (8 * min(w))


def standard_form(curve: RationalBezier, eps: fmpq) -> Count:
    """This project's a priori count for a rational curve (see the module docstring)."""
    n = curve.degree
    if n < 2:
        return Count(1, "standard_form", fmpq(1), True)
    center = _center(curve.points)
    c0, _ = _standard_c(curve)
    best_c, best = c0, _float_count(curve, float(c0), center)
    for j in range(-32, 33):
        c = float(c0) * 2.0 ** (j / 8)
        value = _float_count(curve, c, center)
        if value < best:
            best_c, best = _dyadic(c), value
    mx, mw, r, wmin = _peano_terms(curve.points, _reparametrised(curve, best_c), center)
    k = _ceil_sqrt(n * (n - 1) * (mx + r * mw) / (8 * arb(eps) * wmin))
    return Count(k, "standard_form", best_c, n <= 4)


def zheng_sederberg(curve: RationalBezier, eps: fmpq) -> Count:
    """Zheng-Sederberg (rational quadratics; see the module docstring)."""
    c, exact = _standard_c(curve)
    w = _reparametrised(curve, c)
    center = _center(curve.points)
    rel = [tuple(x - k for x, k in zip(p, center)) for p in curve.points]
    r = arb(0)
    for p in rel:
        r = r.max(_norm(p))
    e = arb(eps)
    if exact:  # weights (1, w, 1): the published expression
        w1 = w[1] / w[0]
        dp = _norm([a - 2 * w1 * b + cc for a, b, cc in zip(*rel)])
        dw = abs(arb(2 - 2 * w1))
        numer = dp + (r - e).max(arb(0)) * dw
        k = _ceil_sqrt(numer / (4 * arb(min(w1, fmpq(1))) * e))
        return Count(k, "zheng_sederberg", c, False)  # as published; max(0, r - eps) is not in the ledger
    dp = _norm([w[0] * a - 2 * w[1] * b + w[2] * cc for a, b, cc in zip(*rel)])
    dw = abs(arb(w[0] - 2 * w[1] + w[2]))
    k = _ceil_sqrt((dp + r * dw) / (4 * arb(min(w)) * e))
    return Count(k, "zheng_sederberg", c, True)  # this project's degree-2 count (flatten.apriori.*)


def count(curve: RationalBezier, eps: fmpq) -> Count:
    """The a priori count the ``uniform`` method uses: Wang for polynomial curves, Zheng-Sederberg for
    rational quadratics, this project's count for rational curves of degree >= 3; one piece for degree 1."""
    if curve.degree == 1:
        return Count(1, "segment", fmpq(1), True)
    if curve.is_polynomial:
        return wang(curve, eps)
    if curve.degree == 2:
        return zheng_sederberg(curve, eps)
    return standard_form(curve, eps)
