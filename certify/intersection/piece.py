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

from ..kernel.balls import float_down as down, float_up as up
from ..kernel.bernstein import halves, restrict, split
from .criteria import ball_curve_data, effective_criterion, height_bound

FLAT = 2.0 ** -6  # a piece is flat (treated as its chord) when height <= FLAT * |chord|


class CurveInfo:
    """Per-curve data shared by its pieces: the exact curve, degree, criterion, counters (``stats``: a
    :class:`.stats.SearchStats`)."""

    __slots__ = ("curve", "n", "_polynomial", "criterion", "stats", "_root", "_pieces")

    def __init__(self, curve, criterion: str, stats: dict):
        self.curve = curve
        self.n = curve.degree
        self._polynomial = None
        self.criterion = effective_criterion(criterion, self.n)
        self.stats = stats
        self._root = None
        self._pieces: dict = {}

    @property
    def polynomial(self) -> bool:
        if self._polynomial is None:
            self._polynomial = self.curve.is_polynomial
        return self._polynomial

    def piece(self, t0: float, t1: float) -> "Piece":
        """The piece on [t0, t1] (0 <= t0 < t1 <= 1, floats): the root restricted by two de Casteljau
        splits in Arb (at t1, then at t0 / t1), so every ball holds the exact control value. Cached."""
        key = (t0, t1)
        got = self._pieces.get(key)
        if got is not None:
            return got
        if self._root is None:
            self._root = self.root()
        r = self._root
        if t0 == 0.0 and t1 == 1.0:
            return r
        a, b = arb(t0), arb(t1)
        X, Y = restrict(r.X, a, b), restrict(r.Y, a, b)
        W = None if r.W is None else restrict(r.W, a, b)
        got = Piece(self, t0, t1, depth_of(t1 - t0), X, Y, W)
        self._pieces[key] = got
        return got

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


SPLITS = (1 / 16, 1 / 8, 1 / 4, 1 / 2, 3 / 4, 7 / 8, 15 / 16)
_LOGODDS = [math.log(x / (1 - x)) for x in SPLITS]


def split_ratio(W) -> float:
    """Where to split a piece (local parameter): 1/2 for a polynomial piece; for a rational one the
    dyadic in :data:`SPLITS` nearest (in log-odds) to 1 / (1 + (W_n/W_0)^(1/n)), the image of the
    midpoint of the standard form (equal end weights), so that very unequal weights, which make the curve
    race through a short parameter range, are resolved in a few splits instead of many halvings."""
    if W is None:
        return 0.5
    w0, wn = float(W[0].mid()), float(W[-1].mid())
    if not (w0 > 0 and wn > 0):
        return 0.5
    lo = -math.log(wn / w0) / (len(W) - 1)  # log-odds of the ideal split
    return SPLITS[min(range(len(SPLITS)), key=lambda i: abs(_LOGODDS[i] - lo))]


def depth_of(width: float) -> int:
    """floor(-log2(width)): the number of binary digits of parameter resolution of a piece."""
    m, e = math.frexp(width)
    return -e + (1 if m == 0.5 else 0)


def _exact_point(t0: float, t1: float, sigma: float) -> float | None:
    """t0 + sigma (t1 - t0) when it is exactly a float, else None (checked in integers)."""
    tm = t0 + sigma * (t1 - t0)
    if not t0 < tm < t1:
        return None
    (a, da), (b, db), (c, dc), (m, dm) = (x.as_integer_ratio() for x in (t0, t1, sigma, tm))
    # all denominators are powers of two: compare tm with t0 + sigma (t1 - t0) over a common denominator
    if m * da * db * dc == dm * (a * db * dc + c * (b * da - a * db)):
        return tm
    return None


class Geometry:
    """Enclosure data of a piece: control points and float bounding box (outward) at once; the chord,
    fat strip and flatness on first use (:meth:`strip_ready`), since most pairs are decided by boxes."""

    __slots__ = ("piece", "xs", "ys", "xlo", "xhi", "ylo", "yhi", "x0", "y0", "vx", "vy", "vlen", "h", "lo",
                 "hi", "strip", "flat", "_ready", "_f", "_fs")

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
        self._f = self._fs = None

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

    def floats(self) -> tuple[list, list]:
        """Float midpoints of the control points (for quick, non-rigorous pre-checks only)."""
        if self._f is None:
            self._f = ([float(x.mid()) for x in self.xs], [float(y.mid()) for y in self.ys])
        return self._f

    def beyond(self, other: "Geometry") -> bool:
        """True when the control polygon of ``other`` lies certainly outside this piece's enclosure
        across this piece's chord line (so the two pieces are disjoint). A float estimate first skips the
        Arb test when the two clearly overlap (not pruning is always safe); the decision itself is Arb."""
        self.strip_ready()
        if not self.strip:
            return False
        if self._fs is None:
            fx, fy = self.floats()
            self._fs = (float(self.vx.mid()), float(self.vy.mid()), fx[0], fy[0], float(self.lo.mid()),
                        float(self.hi.mid()))
        fvx, fvy, fx0, fy0, flo, fhi = self._fs
        ox, oy = other.floats()
        cs = [fvx * (y - fy0) - fvy * (x - fx0) for x, y in zip(ox, oy)]
        clo, chi = min(cs), max(cs)
        margin = 1e-3 * (chi - clo + fhi - flo)
        if clo < fhi - margin and chi > flo + margin:
            return False  # clearly overlapping across the chord line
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
            self.info.stats.pieces_examined += 1
        return self._geo

    def children(self) -> tuple["Piece", "Piece"] | None:
        """The two pieces of a split (computed once, shared by every pair using this piece); None when the
        split point would not be an exact float (the piece is then final)."""
        if self._kids is None:
            sigma = split_ratio(self.W)
            tm = _exact_point(self.t0, self.t1, sigma)
            if tm is None and sigma != 0.5:
                sigma = 0.5
                tm = _exact_point(self.t0, self.t1, sigma)
            if tm is None:
                self._kids = ()
                return None
            if sigma == 0.5:
                cut = halves
            else:
                at = arb(sigma)

                def cut(c):
                    return split(c, at)
            xl, xr = cut(self.X)
            yl, yr = cut(self.Y)
            wl, wr = (None, None) if self.W is None else cut(self.W)
            self._kids = (Piece(self.info, self.t0, tm, depth_of(tm - self.t0), xl, yl, wl),
                          Piece(self.info, tm, self.t1, depth_of(self.t1 - tm), xr, yr, wr))
            self.info.stats.subdivisions += 1
        return self._kids or None
