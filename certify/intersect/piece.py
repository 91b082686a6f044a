"""Pieces of a curve: the control polygon of the curve restricted to a dyadic parameter interval, as Arb
balls (homogeneous de Casteljau at the working precision, so every ball contains the exact value).

A piece knows its enclosure: the convex hull of its control points intersected with its *fat strip*, the
set of points within distance h of the chord line P0Pn, where h is the height bound of the chosen
criterion (:mod:`.criteria`). A piece whose chord may vanish (a closed piece, P0 = Pn) has no strip: the
convex hull alone encloses it.
"""
from __future__ import annotations

import math

from flint import arb

from .criteria import ball_curve_data, effective_criterion, height_bound

HALF = arb(0.5)
FLAT = 2.0 ** -6  # a piece is flat (treated as its chord) when height <= FLAT * |chord|
_NEG, _POS = -math.inf, math.inf


def down(x: arb) -> float:
    """A float <= every point of the ball x."""
    return math.nextafter(float(x.lower()), _NEG)


def up(x: arb) -> float:
    """A float >= every point of the ball x."""
    return math.nextafter(float(x.upper()), _POS)


class CurveInfo:
    """Per-curve data shared by its pieces: the exact curve, degree, criterion, counters."""

    __slots__ = ("curve", "n", "polynomial", "criterion", "stats")

    def __init__(self, curve, criterion: str, stats: dict):
        self.curve = curve
        self.n = curve.degree
        self.polynomial = curve.is_polynomial
        self.criterion = effective_criterion(criterion, self.n)
        self.stats = stats

    def root(self) -> "Piece":
        c = self.curve
        if self.polynomial:  # equal weights: the curve is the polynomial curve of its points
            xs = [arb(p[0]) for p in c.points]
            ys = [arb(p[1]) for p in c.points]
            return Piece(self, 0.0, 1.0, 0, xs, ys, None)
        xs = [arb(w * p[0]) for p, w in zip(c.points, c.weights)]
        ys = [arb(w * p[1]) for p, w in zip(c.points, c.weights)]
        ws = [arb(w) for w in c.weights]
        return Piece(self, 0.0, 1.0, 0, xs, ys, ws)


def _halves(c: list) -> tuple[list, list]:
    """De Casteljau at t = 1/2 of one coordinate list: (left, right) control values."""
    left, right, row = [c[0]], [c[-1]], c
    for _ in range(len(c) - 1):
        row = [(row[i] + row[i + 1]) * HALF for i in range(len(row) - 1)]
        left.append(row[0])
        right.append(row[-1])
    right.reverse()
    return left, right


class Geometry:
    """Enclosure data of a piece: control points and float bounding box (outward) at once; the chord,
    fat strip and flatness on first use (:meth:`strip_ready`), since most pairs are decided by boxes."""

    __slots__ = ("piece", "xs", "ys", "xlo", "xhi", "ylo", "yhi", "x0", "y0", "vx", "vy", "vlen", "h", "lo",
                 "hi", "strip", "flat", "_ready")

    def __init__(self, piece: "Piece"):
        self.piece = piece
        if piece.W is None:
            xs, ys = piece.X, piece.Y
        else:
            xs = [x / w for x, w in zip(piece.X, piece.W)]
            ys = [y / w for y, w in zip(piece.Y, piece.W)]
        self.xs, self.ys = xs, ys
        xmin = xmax = xs[0]
        ymin = ymax = ys[0]
        for x in xs[1:]:
            xmin, xmax = xmin.min(x), xmax.max(x)
        for y in ys[1:]:
            ymin, ymax = ymin.min(y), ymax.max(y)
        self.xlo, self.xhi, self.ylo, self.yhi = down(xmin), up(xmax), down(ymin), up(ymax)
        self._ready = False

    def strip_ready(self) -> "Geometry":
        """Compute the chord, the height bound h and the strip (once); returns self."""
        if self._ready:
            return self
        self._ready = True
        xs, ys = self.xs, self.ys
        x0, y0 = xs[0], ys[0]
        vx, vy = xs[-1] - x0, ys[-1] - y0
        self.x0, self.y0, self.vx, self.vy = x0, y0, vx, vy
        v2 = vx * vx + vy * vy
        self.strip = self.flat = False
        self.h = None
        if not v2 > 0:  # the chord may vanish: convex hull only
            return self
        vlen = v2.sqrt()
        self.vlen = vlen
        n = len(xs) - 1
        zero = arb(0)
        cross = [zero] + [vx * (ys[i] - y0) - vy * (xs[i] - x0) for i in range(1, n)] + [zero]
        d = [abs(c) / vlen for c in cross]
        piece = self.piece
        h = height_bound(ball_curve_data(n, d, piece.W), piece.info.criterion)
        if h is None or not h.is_finite():
            return self
        self.h = h
        hv = arb(h.upper()) * vlen
        lo, hi = zero, zero
        for c in cross:
            lo, hi = lo.min(c), hi.max(c)
        self.lo, self.hi = lo.max(-hv), hi.min(hv)  # the enclosure's extent across the chord line
        self.strip = True
        self.flat = bool(h.upper() <= FLAT * vlen.lower())
        return self

    def beyond(self, other: "Geometry") -> bool:
        """True when the control polygon of ``other`` lies certainly outside this piece's enclosure
        across this piece's chord line (so the two pieces are disjoint)."""
        self.strip_ready()
        if not self.strip:
            return False
        vx, vy, x0, y0 = self.vx, self.vy, self.x0, self.y0
        cs = [vx * (y - y0) - vy * (x - x0) for x, y in zip(other.xs, other.ys)]
        lo = hi = cs[0]
        for c in cs[1:]:
            lo, hi = lo.min(c), hi.max(c)
        return bool(lo > self.hi or hi < self.lo)


class Piece:
    """The curve on the parameter interval [t0, t1] (dyadic, exact floats) at subdivision ``depth``."""

    __slots__ = ("info", "t0", "t1", "depth", "X", "Y", "W", "_kids", "_geo")

    def __init__(self, info: CurveInfo, t0: float, t1: float, depth: int, X, Y, W):
        self.info, self.t0, self.t1, self.depth = info, t0, t1, depth
        self.X, self.Y, self.W = X, Y, W
        self._kids = None
        self._geo = None

    @property
    def width(self) -> float:
        return self.t1 - self.t0

    def geo(self) -> Geometry:
        if self._geo is None:
            self._geo = Geometry(self)
            self.info.stats["pieces_examined"] += 1
        return self._geo

    def children(self) -> tuple["Piece", "Piece"]:
        """The halves [t0, tm] and [tm, t1] (computed once, shared by every pair using this piece)."""
        if self._kids is None:
            xl, xr = _halves(self.X)
            yl, yr = _halves(self.Y)
            if self.W is None:
                wl = wr = None
            else:
                wl, wr = _halves(self.W)
            tm = (self.t0 + self.t1) * 0.5
            d = self.depth + 1
            self._kids = (Piece(self.info, self.t0, tm, d, xl, yl, wl), Piece(self.info, tm, self.t1, d, xr, yr, wr))
            self.info.stats["subdivisions"] += 1
        return self._kids
