"""An independent check of a flattening (used by tests/test_flatten*.py).

Nothing here calls certify's flattening code. A curve is plain data (control points and weights as
``Fraction``); a polyline is its parameters and vertices. The checks:

* **exact vertices** — every vertex equals P(t_i), computed with ``Fraction`` from the Bernstein form;
* **dense exact sampling** — on every piece, P(t) at ``samples`` evenly spaced rational parameters and its
  squared distance to the segment [P(t_i), P(t_i+1)], all exact (python-flint ``fmpq`` arithmetic) (the nearest point of the segment is
  A + clamp(s, 0, 1)(B - A), s = (X - A).(B - A)/|B - A|^2): the largest is an exact lower bound of the
  piece's deviation;
* **local refinement** — mpmath at 32 digits, golden-section search around the best sample of every piece
  within 5 % of the worst sampled one (and next to the vertices when a piece may overshoot one): the
  true largest deviation, to about 1e-25 relative.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import comb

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


def _mp_dist(pts, ws, t, a, b):
    n = len(pts) - 1
    s = 1 - t
    basis = [comb(n, i) * t ** i * s ** (n - i) * mpmath.mpf(ws[i].numerator) / ws[i].denominator
             for i in range(n + 1)]
    den = sum(basis)
    x = [sum(bb * mpmath.mpf(p[k].numerator) / p[k].denominator for bb, p in zip(basis, pts)) / den
         for k in range(len(pts[0]))]
    am = [mpmath.mpf(c.numerator) / c.denominator for c in a]
    bm = [mpmath.mpf(c.numerator) / c.denominator for c in b]
    v = [q - p for p, q in zip(am, bm)]
    r = [q - p for p, q in zip(am, x)]
    vv = sum(c * c for c in v)
    sp = mpmath.mpf(0) if vv == 0 else sum(c * d for c, d in zip(r, v)) / vv
    sp = min(max(sp, mpmath.mpf(0)), mpmath.mpf(1))
    return mpmath.sqrt(sum((c - sp * d) ** 2 for c, d in zip(r, v)))


def _max_on(f, lo, hi, grid: int = 24, ends: bool = False):
    """Max of f on [lo, hi]: the best of a grid (uniform, and with ``ends`` geometric towards both ends,
    where a bump beyond a vertex may be very narrow), then golden-section between its neighbours."""
    xs = {lo + (hi - lo) * j / grid for j in range(grid + 1)}
    if ends:
        xs |= {lo + (hi - lo) * mpmath.mpf(2) ** -k for k in range(1, 40)}
        xs |= {hi - (hi - lo) * mpmath.mpf(2) ** -k for k in range(1, 40)}
    xs = sorted(xs)
    grid = len(xs) - 1
    vals = [f(x) for x in xs]
    j = max(range(len(vals)), key=vals.__getitem__)
    return max(vals[j], _golden_max(f, xs[max(j - 1, 0)], xs[min(j + 1, grid)]))


def _golden_max(f, lo, hi, iters: int = 90):
    g = (mpmath.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(iters):
        if fc > fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    return max(fc, fd)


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
    with mpmath.workdps(DPS):
        for top, i, arg in sorted(per_piece, reverse=True):
            if best2 > 0 and top < best2 * Fraction(90, 100):  # 0.95^2: pieces that may hold the maximum
                break
            a, b = ts[i], ts[i + 1]
            h = (b - a) / samples
            f = lambda t: _mp_dist(pts, ws, t, vs[i], vs[i + 1])  # noqa: E731
            windows = [(max(a, arg - h), min(b, arg + h))]
            if top == 0 or arg - a <= h or b - arg <= h:  # an overshoot beyond a vertex peaks next to it
                windows += [(a, a + h), (b - h, b)]
            for lo, hi in windows:
                value = _max_on(f, mpmath.mpf(lo.numerator) / lo.denominator,
                                mpmath.mpf(hi.numerator) / hi.denominator, grid=8, ends=len(windows) > 1)
                true_max = max(true_max, value)
            true_max = max(true_max, mpmath.sqrt(mpmath.mpf(top.numerator) / top.denominator))
    return Report(exact, best2, worst, true_max, violations)


def check_flattening(curve, flat, samples: int = 16) -> Report:
    return check(curve, flat.params, flat.points, flat.eps, samples)
