"""An independent check of a flattening (used by tests/test_flatten*.py).

Nothing here calls certify's flattening code. A curve is plain data (control points and weights as
``Fraction``); a polyline is its parameters and vertices. The checks:

* **exact vertices** — every vertex equals P(t_i), computed with ``Fraction`` from the Bernstein form;
* **dense exact sampling** — on every piece, P(t) at ``samples`` evenly spaced rational parameters and its
  squared distance to the segment [P(t_i), P(t_i+1)], all exact (the nearest point of the segment is
  A + clamp(s, 0, 1)(B - A), s = (X - A).(B - A)/|B - A|^2): the largest is an exact lower bound of the
  piece's deviation;
* **local refinement** — mpmath at 50 digits, golden-section search around the best samples of the
  worst pieces: the true largest deviation, to about 1e-30 relative.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import comb

import mpmath

DPS = 50


def as_fraction(x) -> Fraction:
    if hasattr(x, "p") and hasattr(x, "q"):  # python-flint fmpq
        return Fraction(int(x.p), int(x.q))
    return Fraction(x)


def curve_data(curve) -> tuple[list, list]:
    """(points, weights) of a certify.RationalBezier as Fractions (plain data from here on)."""
    pts = [tuple(as_fraction(c) for c in p) for p in curve.points]
    ws = [as_fraction(w) for w in curve.weights]
    return pts, ws


def point(pts, ws, t: Fraction) -> tuple:
    """P(t) exactly, straight from eq (4)."""
    n = len(pts) - 1
    s = 1 - t
    basis = [comb(n, i) * t ** i * s ** (n - i) * ws[i] for i in range(n + 1)]
    den = sum(basis)
    return tuple(sum(b * p[k] for b, p in zip(basis, pts)) / den for k in range(len(pts[0])))


def seg_dist2(x, a, b) -> Fraction:
    """Squared distance of the point x from the segment [a, b], exactly."""
    v = [q - p for p, q in zip(a, b)]
    r = [q - p for p, q in zip(a, x)]
    vv = sum(c * c for c in v)
    s = Fraction(0) if vv == 0 else sum(c * d for c, d in zip(r, v)) / vv
    s = min(max(s, Fraction(0)), Fraction(1))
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


def _max_on(f, lo, hi, grid: int = 64):
    """Max of f on [lo, hi]: the best of a grid, then golden-section between its neighbours."""
    xs = [lo + (hi - lo) * j / grid for j in range(grid + 1)]
    vals = [f(x) for x in xs]
    j = max(range(len(vals)), key=vals.__getitem__)
    return max(vals[j], _golden_max(f, xs[max(j - 1, 0)], xs[min(j + 1, grid)]))


def _golden_max(f, lo, hi, iters: int = 160):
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


def check(curve, params, points, eps, samples: int = 48, refine: int = 4) -> Report:
    """Check a polyline (exact params and points) against the curve (see the module docstring)."""
    pts, ws = curve_data(curve)
    ts = [as_fraction(t) for t in params]
    vs = [tuple(as_fraction(c) for c in p) for p in points]
    eps2 = as_fraction(eps) ** 2
    exact = ts[0] == 0 and ts[-1] == 1 and all(a < b for a, b in zip(ts, ts[1:])) and all(
        point(pts, ws, t) == v for t, v in zip(ts, vs))
    best2, worst, violations, per_piece = Fraction(0), 0, [], []
    for i, (a, b) in enumerate(zip(ts, ts[1:])):
        A, B = vs[i], vs[i + 1]
        top, arg = Fraction(0), a
        for j in range(1, samples):
            t = a + (b - a) * Fraction(j, samples)
            d2 = seg_dist2(point(pts, ws, t), A, B)
            if d2 > top:
                top, arg = d2, t
        per_piece.append((top, i, arg))
        if top > eps2:
            violations.append(i)
        if top > best2:
            best2, worst = top, i
    true_max = mpmath.mpf(0)
    with mpmath.workdps(DPS):
        for top, i, arg in sorted(per_piece, reverse=True)[:refine]:
            a, b = ts[i], ts[i + 1]
            h = (b - a) / samples
            f = lambda t: _mp_dist(pts, ws, t, vs[i], vs[i + 1])  # noqa: E731
            # around the best sample, and next to both ends (where an overshoot beyond a vertex peaks)
            for lo, hi in ((max(a, arg - h), min(b, arg + h)), (a, a + h), (b - h, b)):
                value = _max_on(f, mpmath.mpf(lo.numerator) / lo.denominator,
                                mpmath.mpf(hi.numerator) / hi.denominator)
                true_max = max(true_max, value)
            true_max = max(true_max, mpmath.sqrt(mpmath.mpf(top.numerator) / top.denominator))
    return Report(exact, best2, worst, true_max, violations)


def check_flattening(curve, flat, samples: int = 48, refine: int = 4) -> Report:
    return check(curve, flat.params, flat.points, flat.eps, samples, refine)
