"""Float64 data of a curve for the fast search, with rigorous error bounds (computed once per curve).

A curve a(t) = (X(t), Y(t)) / W(t) is kept as its homogeneous Bernstein coefficients (X_i, Y_i, W_i) =
(w_i x_i, w_i y_i, w_i), *scaled* so that every number is at most 1 in magnitude: points by 2^-e (the same
power of two for both curves of a pair, so parameters are unchanged), weights by 2^-f (a common factor of
all weights does not change the curve). Scaling by a power of two is exact, so coordinates near 1e308 do
not overflow. Each float is the exact scaled rational rounded to nearest, so it is within
u |v| + eta of it (u = 2^-53, eta = 2^-1074 for the subnormal range).

:func:`bernstein` evaluates a Bernstein polynomial and its derivative in float (Volk–Schumaker Horner in
t/(1-t) or (1-t)/t, stable for t near [0, 1]); it serves Newton seeds only, never a decision.
"""
from __future__ import annotations

import math
from collections import OrderedDict
from math import comb

import numpy as np
from flint import fmpq

U = 2.0 ** -53  # unit roundoff of float64 (round to nearest)
ETA = 2.0 ** -1074  # smallest subnormal: the absolute error of an operation that underflows
SAFE = 1.0 + 2.0 ** -40  # covers the O(10 u) relative rounding of every computed error bound


def _exponent(q: fmpq) -> int:
    """An integer e with |q| < 2^e (q != 0), from exact integer sizes."""
    p, d = abs(int(q.p)), int(q.q)
    return p.bit_length() - d.bit_length() + 1


def _scaled_float(q: fmpq, e: int) -> float:
    """The float nearest to q * 2^-e (exact integer arithmetic, one rounding)."""
    p, d = int(q.p), int(q.q)
    if e >= 0:
        d <<= e
    else:
        p <<= -e
    return p / d  # Python's int/int division is correctly rounded


class FloatCurve:
    """Per-curve float data, computed once: degree ``n``, ``polynomial``, the point exponent ``e`` (every
    |x_i|, |y_i| < 2^e), the weight exponent ``f``, and the float coefficients at exponent e:
    W_i = w_i 2^-f, X_i = w_i x_i 2^-(e+f) (W is None for a polynomial curve: W = 1 exactly), with error
    bounds ``exy``, ``ew`` of every entry (u max|entry| + 2 eta: one rounding each)."""

    __slots__ = ("n", "polynomial", "e", "f", "X", "Y", "W", "exy", "ew", "_tables", "scaled")

    def __init__(self, curve):
        pts, ws = curve.points, curve.weights
        self.n = curve.degree
        self.polynomial = poly = curve.is_polynomial
        coords = [c for p in pts for c in p if c != 0]
        self.e = e = max((_exponent(c) for c in coords), default=0)
        if poly:
            self.f = f = 0
            xs = [_scaled_float(p[0], e) for p in pts]
            ys = [_scaled_float(p[1], e) for p in pts]
        else:
            self.f = f = max(_exponent(w) for w in ws)
            xs = [_scaled_float(w * p[0], e + f) for p, w in zip(pts, ws)]
            ys = [_scaled_float(w * p[1], e + f) for p, w in zip(pts, ws)]
        self.X, self.Y = np.array(xs), np.array(ys)
        mx = max(max(map(abs, xs)), max(map(abs, ys)))
        self.exy = (U * mx + 2 * ETA) * SAFE
        if poly:
            self.W, self.ew = None, 0.0
        else:
            wl = [_scaled_float(w, f) for w in ws]
            self.W = np.array(wl)
            self.ew = (U * max(wl) + 2 * ETA) * SAFE
        self._tables = None
        self.scaled: dict = {}  # (exponent, criterion) -> floatsearch.Scaled

    def tables(self, e: int) -> tuple:
        """Bernstein tables (:func:`bernstein_tables`) of X, Y (and W) at the point exponent ``e``."""
        if self._tables is None:
            self._tables = (bernstein_tables(self.X), bernstein_tables(self.Y),
                            None if self.W is None else bernstein_tables(self.W))
        tx, ty, tw = self._tables
        if e == self.e:
            return self._tables
        k = self.e - e
        sc = [[math.ldexp(v, k) for v in part] for part in tx + ty]
        return (sc[0], sc[1]), (sc[2], sc[3]), tw

    def arrays(self, e: int) -> tuple:
        """(X, Y, W, err_xy, err_w) at the point exponent ``e`` >= self.e: X, Y times 2^(self.e - e)
        (exact, or one more rounding in the subnormal range: within u |v| + 2 eta all told)."""
        if e == self.e:
            return self.X, self.Y, self.W, self.exy, self.ew
        k = self.e - e
        X, Y = np.ldexp(self.X, k), np.ldexp(self.Y, k)
        mx = max(float(np.max(np.abs(X))), float(np.max(np.abs(Y))))
        return X, Y, self.W, (U * mx + 2 * ETA) * SAFE, self.ew


_CACHE: OrderedDict = OrderedDict()
_CACHE_SIZE = 512


def float_curve(curve) -> FloatCurve:
    """FloatCurve of ``curve``, cached (LRU keyed by the object; many pairs share a curve)."""
    key = id(curve)
    got = _CACHE.get(key)
    if got is not None and got[0] is curve:
        _CACHE.move_to_end(key)
        return got[1]
    fc = FloatCurve(curve)
    _CACHE[key] = (curve, fc)
    if len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)
    return fc


_BINOMIALS: dict = {}


def _binomials(n: int) -> tuple[list, list]:
    got = _BINOMIALS.get(n)
    if got is None:
        got = _BINOMIALS[n] = ([comb(n, i) for i in range(n + 1)], [n * comb(n - 1, i) for i in range(n)])
    return got


def bernstein_tables(c: np.ndarray) -> tuple[list, list]:
    """Coefficients for :func:`bernstein`: C(n, i) c_i and n C(n-1, i) (c_{i+1} - c_i)."""
    c = c.tolist()
    bv, bd = _binomials(len(c) - 1)
    val = [k * v for k, v in zip(bv, c)]
    der = [k * (c[i + 1] - c[i]) for i, k in enumerate(bd)]
    return val, der


def bernstein(coeffs: list, t: float) -> float:
    """sum_i coeffs[i] t^i (1-t)^(m-i), m = len(coeffs) - 1 (coeffs already times the binomials):
    Horner in t/(1-t) times (1-t)^m for t <= 1/2, in (1-t)/t times t^m otherwise (the power by repeated
    multiplication, so that the C kernel computes the very same float)."""
    m = len(coeffs) - 1
    if m == 0:
        return coeffs[0]
    r = 1.0 - t
    if t <= 0.5:
        u = t / r
        acc = coeffs[m]
        for i in range(1, m + 1):
            acc = acc * u + coeffs[m - i]
        base = r
    else:
        u = r / t
        acc = coeffs[0]
        for i in range(1, m + 1):
            acc = acc * u + coeffs[i]
        base = t
    p = base
    for _ in range(m - 1):
        p = p * base
    return acc * p


def isfinite(*xs) -> bool:
    return all(math.isfinite(x) for x in xs)
