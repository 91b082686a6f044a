"""Float64 data of a curve for the fast search, with rigorous error bounds (computed once per curve).

A curve a(t) = (X(t), Y(t)) / W(t) is kept as its homogeneous Bernstein coefficients (X_i, Y_i, W_i) =
(w_i x_i, w_i y_i, w_i), *scaled*: points by 2^-e (e a multiple of 64 chosen so that every scaled
coordinate is below 2^8, :func:`grain`; the same power of two for both curves of a pair, so parameters are
unchanged), weights by 2^-f (a common factor of all weights does not change the curve). Scaling by a power
of two is exact, so coordinates near 1e308 do not overflow. Each float is within a stated bound of the
exact scaled rational (:class:`FloatCurve`: u |v| + 2 eta for one rounding, u = 2^-53, eta = 2^-1074; the
error model is :mod:`certify.kernel.fp`, the bounds are the ledger's claims ``intersect.floats.*``).
"""
from __future__ import annotations

import math

import numpy as np

from ..kernel.backend import intersect_kernel as _kernel
from ..kernel.bernstein import horner_tables
from ..kernel.fp import ETA, GAMMA2, SAFE, U, exact_ratio, exponent, ratio, scaled_nearest
from .percurve import per_curve

_LOW, _HIGH = 2.0 ** -500, 2.0 ** 500  # the fast conversion is used inside this magnitude range (so that
# products w_i x_i stay normal floats)
_EXACT_DEN = 2 ** 62  # the largest denominator of a coordinate held exactly (the C kernel's 64-bit integers)


def _fast_data(curve):
    """The fast path of :class:`FloatCurve` (the C kernel's ``prepare`` does exactly these operations):
    (n, polynomial, e, f, X, Y, W or None, exy, ew), or None when some nonzero value lies outside
    [2^-500, 2^500] in magnitude or converts to 0 (then the exact path is used)."""
    pts, ws = curve.points, curve.weights
    m = len(ws)
    w0 = ws[0]
    poly = all(ws[i] == w0 for i in range(1, m))
    xs, ys, fw = [], [], []
    exact = poly
    for i in range(m):
        p = pts[i]
        for c, out in ((p[0], xs), (p[1], ys)) + (() if poly else ((ws[i], fw),)):
            a, d = ratio(c)
            try:
                v = a / d  # correctly rounded
            except OverflowError:
                return None
            if exact and not exact_ratio(a, d, _EXACT_DEN):
                exact = False
            if v != 0.0:
                if not _LOW <= (v if v > 0.0 else -v) <= _HIGH:
                    return None
            elif not c == 0:
                return None
            out.append(v)
    ldexp = math.ldexp
    top = max(max(xs), -min(xs), max(ys), -min(ys))
    e = grain(math.frexp(top)[1]) if top != 0.0 else 0
    f = 0
    if poly:
        xl = [ldexp(v, -e) for v in xs]
        yl = [ldexp(v, -e) for v in ys]
        rel = 0.0 if exact else 4 * U
    else:
        f = math.frexp(max(fw))[1]
        k = -(e + f)
        xl = [ldexp(w * v, k) for v, w in zip(xs, fw)]
        yl = [ldexp(w * v, k) for v, w in zip(ys, fw)]
        rel = 10 * U
    top = max(max(xl), -min(xl), max(yl), -min(yl))
    exy = (rel * top + 2 * ETA) * SAFE
    n = m - 1
    dxy = n * GAMMA2 * (top + exy) * SAFE + 2 * n * ETA
    wl, ew, dw = None, 0.0, 0.0
    if not poly:
        wl = [ldexp(w, -f) for w in fw]
        wmax = max(wl)
        ew = (4 * U * wmax + 2 * ETA) * SAFE
        dw = n * GAMMA2 * (wmax + ew) * SAFE + 2 * n * ETA
    return n, poly, e, f, xl, yl, wl, exy, ew, dxy, dw


def grain(e: int) -> int:
    """The point exponent used for a curve whose coordinates are below 2^e: the least multiple of 64 that
    is >= e - 8 (scaled coordinates stay below 2^8; curves of similar size share one exponent, so a pair
    needs no rescaling)."""
    return -((8 - e) // 64) * 64


_prepare = _kernel.prepare if _kernel is not None else None  # the same fast path in C, when built


def fast_data(curve, backend: str | None = None):
    """:func:`_fast_data`, by the C kernel unless ``backend == "numpy"`` or it is not built."""
    if _prepare is not None and backend != "numpy":
        pts, ws = curve.points, curve.weights
        if type(pts) is tuple and type(ws) is tuple:
            return _prepare(pts, ws)
    return _fast_data(curve)


class FloatCurve:
    """Per-curve float data, computed once: degree ``n``, ``polynomial``, the point exponent ``e`` (every
    |x_i|, |y_i| < 2^e), the weight exponent ``f``, and the float coefficients at exponent e (lists ``xl``,
    ``yl``, ``wl``; numpy arrays ``X``, ``Y``, ``W`` on demand): W_i = w_i 2^-f, X_i = w_i x_i 2^-(e+f)
    (W is None for a polynomial curve: W = 1 exactly), with error bounds ``exy``, ``ew`` of every entry.

    Two ways, the same guarantee (every float within the bound of the exact scaled rational):
    * fast (magnitudes in [2^-500, 2^500], :func:`_fast_data`, or the same in C): x_i, w_i converted to
      floats (each within 4 u of itself), X_i = fl(w_i x_i) scaled by a power of two (exact, or one more
      rounding below 2^-1022): within (10 u M + 2 eta) SAFE, M the largest |entry|, and W_i within
      (4 u max W + 2 eta) SAFE (for a polynomial curve X_i = x_i 2^-e: (4 u M + 2 eta) SAFE, and
      2 eta SAFE when every coordinate is a float — n / d with |n| <= 2^53, d a power of two <= 2^62 — so
      that the conversion is exact: data read from floats, as SVG, fonts and numpy give them);
    * exact (otherwise): each entry is the exact scaled rational rounded once (integer arithmetic): within
      (u |v| + 2 eta) SAFE."""

    __slots__ = ("n", "polynomial", "e", "f", "xl", "yl", "wl", "exy", "ew", "dxy", "dw", "_arrays", "_tables",
                 "scaled")

    def __init__(self, curve, backend: str | None = None):
        fast = fast_data(curve, backend)
        if fast is not None:
            (self.n, self.polynomial, self.e, self.f, self.xl, self.yl, self.wl, self.exy, self.ew, self.dxy,
             self.dw) = fast
        else:
            self._exact(curve)
        self._arrays = None
        self._tables = None
        self.scaled: dict = {}  # (exponent, criterion) -> floatsearch.Scaled

    def _exact(self, curve) -> None:
        pts, wts = curve.points, curve.weights
        self.n = curve.degree
        self.polynomial = poly = curve.is_polynomial
        coords = [c for p in pts for c in p if c != 0]
        self.e = e = grain(max((exponent(c) for c in coords), default=0))
        if poly:
            self.f = 0
            self.xl = [scaled_nearest(p[0], e) for p in pts]
            self.yl = [scaled_nearest(p[1], e) for p in pts]
        else:
            self.f = f = max(exponent(w) for w in wts)
            self.xl = [scaled_nearest(w * p[0], e + f) for p, w in zip(pts, wts)]
            self.yl = [scaled_nearest(w * p[1], e + f) for p, w in zip(pts, wts)]
        mx = max(max(map(abs, self.xl)), max(map(abs, self.yl)))
        self.exy = (U * mx + 2 * ETA) * SAFE
        if poly:
            self.wl, self.ew = None, 0.0
        else:
            self.wl = [scaled_nearest(w, self.f) for w in wts]
            self.ew = (U * max(self.wl) + 2 * ETA) * SAFE
        self.dxy = self.dw = None  # computed by floatsearch.Scaled

    def _np(self):
        if self._arrays is None:
            self._arrays = (np.array(self.xl), np.array(self.yl), None if self.wl is None else np.array(self.wl))
        return self._arrays

    @property
    def X(self) -> np.ndarray:
        return self._np()[0]

    @property
    def Y(self) -> np.ndarray:
        return self._np()[1]

    @property
    def W(self) -> np.ndarray | None:
        return self._np()[2]

    def lists(self, e: int) -> tuple:
        """(X, Y, W, err_xy, err_w) as lists at the point exponent ``e`` >= self.e: X, Y times
        2^(self.e - e) (exact, or one more rounding in the subnormal range: within u |v| + 2 eta more)."""
        if e == self.e:
            return self.xl, self.yl, self.wl, self.exy, self.ew
        k = self.e - e
        X = [math.ldexp(v, k) for v in self.xl]
        Y = [math.ldexp(v, k) for v in self.yl]
        mx = max(max(map(abs, X)), max(map(abs, Y)))
        return X, Y, self.wl, (math.ldexp(self.exy, k) + (U * mx + 2 * ETA)) * SAFE, self.ew

    def tables(self, e: int) -> tuple:
        """Bernstein tables (:func:`certify.kernel.bernstein.horner_tables`) of X, Y (and W) at the point
        exponent ``e``."""
        X, Y, W, _, _ = self.lists(e)
        return (horner_tables(X), horner_tables(Y), None if W is None else horner_tables(W))

    def arrays(self, e: int) -> tuple:
        """:meth:`lists` as numpy arrays."""
        X, Y, W, exy, ew = self.lists(e)
        return np.array(X), np.array(Y), None if W is None else np.array(W), exy, ew


#: FloatCurve of a curve, cached (LRU keyed by the object; many pairs share a curve).
float_curve = per_curve(FloatCurve)
