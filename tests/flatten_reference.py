"""An independent check of a flattening (used by tests/flattening/).

Nothing here calls certify's flattening code. A curve is plain data (control points and weights as
``Fraction``); a polyline is its parameters and vertices. The checks:

* **exact vertices** — every vertex equals P(t_i), computed with ``Fraction`` from the Bernstein form;
* **dense exact sampling** — on every piece, P(t) at ``samples`` evenly spaced rational parameters and its
  squared distance to the segment [P(t_i), P(t_i+1)], all exact (python-flint ``fmpq`` arithmetic) (the nearest point of the segment is
  A + clamp(s, 0, 1)(B - A), s = (X - A).(B - A)/|B - A|^2): the largest is an exact lower bound of the
  piece's deviation;
* **local refinement** — around the best sample of every piece within 5 % of the worst sampled one (and
  next to the vertices when a piece may overshoot one): a float golden-section search for the maximiser,
  then mpmath at 32 digits at it and beside it (parabola vertex): the true largest deviation, to about
  1e-15 relative or better.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import comb

import math

import mpmath
from flint import fmpq

DPS = 32


def as_fraction(x) -> Fraction:
    if hasattr(x, "p") and hasattr(x, "q"):  # python-flint fmpq
        return Fraction(int(x.p), int(x.q))
    return Fraction(x)


def curve_data(curve) -> tuple[list, list]:
    """(points, weights) of a certify.RationalBezier as Fractions (plain data from here on)."""
    pts = [tuple(as_fraction(c) for c in p) for p in curve.points]
    ws = [as_fraction(w) for w in curve.weights]
    return pts, ws


def _q(x: Fraction) -> fmpq:
    return fmpq(x.numerator, x.denominator)


def _f(x: fmpq) -> Fraction:
    return Fraction(int(x.p), int(x.q))


def point(pts, ws, t: Fraction) -> tuple:
    """P(t) exactly, straight from eq (4)."""
    return tuple(_f(x) for x in _point_q([tuple(_q(c) for c in p) for p in pts], [_q(w) for w in ws], _q(Fraction(t))))


def _point_q(pts, ws, t: fmpq) -> tuple:
    n = len(pts) - 1
    s = 1 - t
    basis = [comb(n, i) * t ** i * s ** (n - i) * ws[i] for i in range(n + 1)]
    den = sum(basis, fmpq(0))
    return tuple(sum((b * p[k] for b, p in zip(basis, pts)), fmpq(0)) / den for k in range(len(pts[0])))


def seg_dist2(x, a, b):
    """Squared distance of the point x from the segment [a, b], exactly (fmpq or Fraction in, same out)."""
    v = [q - p for p, q in zip(a, b)]
    r = [q - p for p, q in zip(a, x)]
    vv = sum(c * c for c in v)
    zero = vv * 0
    s = zero if vv == 0 else sum(c * d for c, d in zip(r, v)) / vv
    s = min(max(s, zero), zero + 1)
    return sum((c - s * d) ** 2 for c, d in zip(r, v))


def _mp(x: Fraction):
    return mpmath.mpf(x.numerator) / x.denominator


def _mp_dist(pts, ws, t, a, b):
    """dist(P(t), [a, b]) in mpmath; pts, ws, a, b already mpf."""
    n = len(pts) - 1
    s = 1 - t
    basis = [comb(n, i) * t ** i * s ** (n - i) * ws[i] for i in range(n + 1)]
    den = sum(basis)
    x = [sum(bb * p[k] for bb, p in zip(basis, pts)) / den for k in range(len(pts[0]))]
    v = [q - p for p, q in zip(a, b)]
    r = [q - p for p, q in zip(a, x)]
    vv = sum(c * c for c in v)
    sp = mpmath.mpf(0) if vv == 0 else sum(c * d for c, d in zip(r, v)) / vv
    sp = min(max(sp, mpmath.mpf(0)), mpmath.mpf(1))
    return mpmath.sqrt(sum((c - sp * d) ** 2 for c, d in zip(r, v)))


def _float_dist(pts, ws, t: float, a, b) -> float:
    n = len(pts) - 1
    s = 1 - t
    basis = [comb(n, i) * t ** i * s ** (n - i) * ws[i] for i in range(n + 1)]
    den = sum(basis)
    x = [sum(bb * p[k] for bb, p in zip(basis, pts)) / den for k in range(len(pts[0]))]
    v = [q - p for p, q in zip(a, b)]
    r = [q - p for p, q in zip(a, x)]
    vv = sum(c * c for c in v)
    sp = 0.0 if vv == 0 else sum(c * d for c, d in zip(r, v)) / vv
    sp = min(max(sp, 0.0), 1.0)
    return math.sqrt(sum((c - sp * d) ** 2 for c, d in zip(r, v)))


def _argmax(f, lo: float, hi: float, ends: bool) -> float:
    """Where f is largest on [lo, hi]: a grid (geometric towards both ends with ``ends``: a bump beyond a
    vertex may be very narrow), then golden-section between the neighbours of the best grid point."""
    xs = {lo + (hi - lo) * j / 16 for j in range(17)}
    if ends:
        xs |= {lo + (hi - lo) * 2.0 ** -k for k in range(1, 45)} | {hi - (hi - lo) * 2.0 ** -k for k in range(1, 45)}
    xs = sorted(xs)
    vals = [f(x) for x in xs]
    j = max(range(len(vals)), key=vals.__getitem__)
    a, b = xs[max(j - 1, 0)], xs[min(j + 1, len(xs) - 1)]
    g = (math.sqrt(5) - 1) / 2
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(70):
        if fc > fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    best = max((vals[j], xs[j]), (fc, c), (fd, d))
    return best[1]


def _polish(f, t, lo, hi):
    """f near its maximiser t (a float estimate) in mpmath: the vertex of the parabola through t, t +/- h."""
    best = f(t)
    h = max((hi - lo) * mpmath.mpf(2) ** -30, abs(t) * mpmath.mpf(10) ** -14)
    a, c = f(max(lo, t - h)), f(min(hi, t + h))
    den = a - 2 * best + c
    if den < 0:
        tv = t + (a - c) / (2 * den) * h
        if lo <= tv <= hi:
            best = max(best, f(tv))
    return max(best, a, c)


@dataclass
class Report:
    vertices_exact: bool
    sampled_max2: Fraction  # the largest sampled squared deviation (exact)
    worst_piece: int
    true_max: mpmath.mpf  # the refined largest deviation (50 digits)
    violations: list  # pieces with a sampled squared deviation > eps^2


def check(curve, params, points, eps, samples: int = 16) -> Report:
    """Check a polyline (exact params and points) against the curve (see the module docstring)."""
    pts, ws = curve_data(curve)
    ptsq, wsq = [tuple(_q(c) for c in p) for p in pts], [_q(w) for w in ws]
    ts = [as_fraction(t) for t in params]
    vs = [tuple(as_fraction(c) for c in p) for p in points]
    tq = [_q(t) for t in ts]
    vq = [tuple(_q(c) for c in p) for p in vs]
    eps2 = as_fraction(eps) ** 2
    exact = ts[0] == 0 and ts[-1] == 1 and all(a < b for a, b in zip(ts, ts[1:])) and all(
        _point_q(ptsq, wsq, t) == v for t, v in zip(tq, vq))
    best2, worst, violations, per_piece = Fraction(0), 0, [], []
    for i, (a, b) in enumerate(zip(tq, tq[1:])):
        A, B = vq[i], vq[i + 1]
        top, arg = fmpq(0), a
        for j in range(1, samples):
            t = a + (b - a) * fmpq(j, samples)
            d2 = seg_dist2(_point_q(ptsq, wsq, t), A, B)
            if d2 > top:
                top, arg = d2, t
        top, arg = _f(top), _f(arg)
        per_piece.append((top, i, arg))
        if top > eps2:
            violations.append(i)
        if top > best2:
            best2, worst = top, i
    true_max = mpmath.mpf(0)
    base = pts[0]  # floats relative to a point of the curve: coordinates near 1e6 with sizes near 1e-6
    pf = [tuple(float(c - o) for c, o in zip(p, base)) for p in pts]
    wf = [float(w) for w in ws]
    with mpmath.workdps(DPS):
        pm = [tuple(_mp(c) for c in p) for p in pts]
        wm = [_mp(w) for w in ws]
        for top, i, arg in sorted(per_piece, reverse=True):
            if best2 > 0 and top < best2 * Fraction(90, 100):  # 0.95^2: pieces that may hold the maximum
                break
            a, b = ts[i], ts[i + 1]
            h = (b - a) / samples
            af = tuple(float(c - o) for c, o in zip(vs[i], base))
            bf = tuple(float(c - o) for c, o in zip(vs[i + 1], base))
            am, bm = tuple(_mp(c) for c in vs[i]), tuple(_mp(c) for c in vs[i + 1])
            windows = [(max(a, arg - h), min(b, arg + h))]
            if top == 0 or arg - a <= h or b - arg <= h:  # an overshoot beyond a vertex peaks next to it
                windows += [(a, a + h), (b - h, b)]
            for lo, hi in windows:
                t = _argmax(lambda x: _float_dist(pf, wf, x, af, bf), float(lo), float(hi), len(windows) > 1)
                value = _polish(lambda x: _mp_dist(pm, wm, x, am, bm), mpmath.mpf(t), _mp(lo), _mp(hi))
                true_max = max(true_max, value)
            true_max = max(true_max, mpmath.sqrt(_mp(top)))
    return Report(exact, best2, worst, true_max, violations)


def check_flattening(curve, flat, samples: int = 16) -> Report:
    return check(curve, flat.params, flat.points, flat.eps, samples)
