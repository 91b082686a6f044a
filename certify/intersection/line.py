"""Exact intersection of a segment (a curve of degree 1) with a curve of degree <= 2, by closed forms.

Let the segment be a(t) (end points P0 != P1, weights w0, w1) and the other curve c(s) = (X, Y)/W with
exact homogeneous Bernstein coefficients (X_i, Y_i, W_i), W > 0 on [0, 1]. With d = P1 - P0, the segment's
line is L(x, y) = (x - x0) d_y - (y - y0) d_x = 0, so the intersections are the roots s in [0, 1] of

    p(s) = W(s) L(c(s)) = sum_i ((X_i - x0 W_i) d_y - (Y_i - y0 W_i) d_x) B_i(s),

a polynomial of degree <= 2 with exact rational coefficients, whose point c(s) lies on the segment: its
position lam = (c(s) - P0).d / d.d is in [0, 1], and t = lam w0 / (lam w0 + (1 - lam) w1) (inverting the
Moebius parametrisation of a rational segment; t = lam for equal weights). Roots come from the quadratic
formula: rational when the discriminant is a rational square (then everything is exact), else the
two conjugates (-a1 +- sqrt(D)) / (2 a2) as Arb balls, refined (higher precision) until their position
against 0 and 1 is decided. An irrational root is never 0 or 1; an irrational root's point is an end of
the segment only when the minimal polynomial of s divides both coordinates of c(s) - P0 (or - P1), an
exact test, and then t is exactly 0 (or 1).

Two segments are solved directly, P0 + lam d = Q0 + mu e by Cramer's rule (lam and mu exact rationals,
both in [0, 1] for an intersection; a zero determinant means parallel lines, disjoint or one line).

A float filter runs first (:func:`_separated`): when every control point of the curve lies certainly
on one side of the segment's line (for two segments: or both ends of the segment on one side of the other's
line), or the bounding boxes are certainly disjoint, there is no intersection (the curve lies in the convex
hull of its control points, weights being positive). Coordinates are converted to floats within 4 u of
themselves (:func:`certify.kernel.fp.nearest`, u = 2^-53), magnitudes in [2^-500, 2^500] (else no filter). For the
orientation c = (q_x - x0)(y1 - y0) - (q_y - y0)(x1 - x0) of a point q, each difference of converted floats
is within 5.01 u (|a| + |b|) of the exact one, each product within 11.03 u S1 S2 (S the sums of magnitudes)
and the computed c within 12.1 u (S_A S_B + S_C S_D) of the exact value; the filter uses 16 u times the
computed sum (which covers its own rounding), and a strict comparison.

Transversality: p'(s) = W(s) grad L . c'(s) at a root, so a simple root is a transversal crossing
(status ``unique``: exactly one solution, the exact point) and a double root (zero discriminant) a tangency
or a turning point on the line (status ``cluster``, exact). When p vanishes identically the curve lies on
the segment's line (an overlap): :func:`segment_result` returns None and the general search takes over,
as it does when the roots cannot be placed at the highest precision tried.
"""
from __future__ import annotations

import time
from math import inf, nextafter

from flint import arb, ctx, fmpq

from .criteria import effective_criterion
from .result import CLUSTER, UNIQUE, Intersection, IntersectionResult, boxes_meet
from .stats import SearchStats, criterion_used
from ..kernel.backend import intersect_kernel
from ..kernel.bernstein import evaluate, to_fmpq_poly
from ..kernel.fp import U, nearest

_PRECISIONS = (1, 2, 4, 8)
MAX_PREC = 1 << 16  # boxes of roots closer than about 2^-(MAX_PREC / 2) go to the general search


def _homogeneous(c):
    pts, ws = c.points, c.weights
    if c.is_polynomial:
        one = fmpq(1)
        return [p[0] for p in pts], [p[1] for p in pts], [one] * len(pts)
    return [w * p[0] for p, w in zip(pts, ws)], [w * p[1] for p, w in zip(pts, ws)], list(ws)


_USED: dict = {}


def _used(criterion: str, n: int) -> str:
    got = _USED.get((criterion, n))
    if got is None:
        got = _USED[(criterion, n)] = criterion_used(criterion, effective_criterion(criterion, n), n)
    return got


class _Undecided(Exception):
    pass


def segment_result(a, b, criterion: str, max_depth: int, prec: int = 128) -> IntersectionResult | None:
    """Every intersection of a and b (one of them of degree 1, the other of degree <= 2), exactly, as balls
    at ``prec`` bits; None when this fast path does not apply (the curves share their line, or a root
    stayed undecided)."""
    t_start = time.perf_counter()
    swap = a.degree != 1
    seg, cur = (b, a) if swap else (a, b)
    if cur.degree > 2:
        return None
    if separated(seg, cur):
        return _result([], criterion, a, b, max_depth, t_start, filtered=True)
    with ctx.workprec(prec):
        return _exact(a, b, seg, cur, swap, criterion, max_depth, t_start)


def _exact(a, b, seg, cur, swap, criterion, max_depth, t_start):
    if cur.degree == 1:
        return _two_segments(a, b, criterion, max_depth, t_start)
    prec = ctx.prec
    while True:  # close roots: balls at a higher precision until the boxes are apart
        with ctx.workprec(prec):
            try:
                out = _solve(seg, cur, swap)
            except _Undecided:
                return None
        if out is None:
            return None
        if _apart(out):
            return _result(out, criterion, a, b, max_depth, t_start)
        prec *= 2
        if prec > MAX_PREC:
            return None


def _apart(boxes) -> bool:
    """No two of the boxes (at most two: p has degree <= 2) meet, as they are or as rebuilt from a pickle."""
    return not any(boxes_meet(p, q) for i, p in enumerate(boxes) for q in boxes[i + 1:])


def _solve(seg, cur, swap):
    """The intersections as balls at the current precision (None: the curve lies on the segment's line)."""
    (x0, y0), (x1, y1) = seg.points
    dx, dy = x1 - x0, y1 - y0
    w0, w1 = seg.weights if not seg.is_polynomial else (None, None)
    X, Y, W = _homogeneous(cur)
    cs = [(xi - x0 * wi) * dy - (yi - y0 * wi) * dx for xi, yi, wi in zip(X, Y, W)]
    if all(c == 0 for c in cs):
        return None  # the curve lies on the segment's line: overlaps, for the general search
    found = _roots(cs)
    dd = dx * dx + dy * dy
    out = []
    for s, double, poly in found:
        hit = _on_segment(s, poly, X, Y, W, (x0, y0), (x1, y1), dx, dy, dd, w0, w1)
        if hit is None:
            continue
        t, s, point = hit
        ts, ss = (s, t) if swap else (t, s)
        out.append(Intersection(t=_ball(ts), s=_ball(ss), point=tuple(_ball(v) for v in point),
                                status=CLUSTER if double else UNIQUE))
    return out


def _two_segments(a, b, criterion, max_depth, t_start):
    """Two segments: P0 + lam d = Q0 + mu e, solved by Cramer's rule (exact); parallel segments have no
    intersection unless they share their line (None: overlaps, for the general search)."""
    (x0, y0), (x1, y1) = a.points
    (u0, v0), (u1, v1) = b.points
    dx, dy, ex, ey = x1 - x0, y1 - y0, u1 - u0, v1 - v0
    den = dx * ey - dy * ex
    rx, ry = u0 - x0, v0 - y0
    if den == 0:
        if rx * dy - ry * dx == 0:
            return None  # one line: overlaps
        return _result([], criterion, a, b, max_depth, t_start)
    lam = (rx * ey - ry * ex) / den
    mu = (rx * dy - ry * dx) / den
    out = []
    if 0 <= lam <= 1 and 0 <= mu <= 1:
        t = lam if a.is_polynomial else _t_of(lam, *a.weights)
        s = mu if b.is_polynomial else _t_of(mu, *b.weights)
        out.append(Intersection(t=arb(t), s=arb(s), point=(arb(x0 + lam * dx), arb(y0 + lam * dy)), status=UNIQUE))
    return _result(out, criterion, a, b, max_depth, t_start)


def _result(out, criterion, a, b, max_depth, t_start, filtered=False, path="segment (exact closed form)"):
    if len(out) > 1:
        out.sort(key=lambda x: (float(x.t.mid()), float(x.s.mid())))
    used = {"a": _used(criterion, a.degree), "b": _used(criterion, b.degree)}
    st = SearchStats(criterion=criterion, criterion_used=used, max_depth=max_depth, path=path,
                     float_filtered=True if filtered else None)
    st.summarise(out, 0, CLUSTER)
    st.seconds = time.perf_counter() - t_start
    st.cpu = {"float": 0.0, "krawczyk": 0.0, "exact": st.seconds, "arb_search": 0.0}
    return IntersectionResult(intersections=out, overlaps=[], complete=True, stats=st.to_dict())


_LOW, _HIGH = 2.0 ** -500, 2.0 ** 500
_ORIENT = 16 * U  # the orientation error factor (module docstring)
_BOX = 8 * U  # a converted coordinate is within 4.01 u |v| of the exact one; 8 u covers the rounding


def _floats(points):
    out = []
    for p in points:
        x, y = nearest(p[0]), nearest(p[1])
        for v, q in ((x, p[0]), (y, p[1])):
            if v != 0.0:
                if not _LOW <= (v if v > 0.0 else -v) <= _HIGH:
                    return None
            elif not q == 0:
                return None
        out.append((x, y))
    return out


def _side(P0, P1, qs) -> int:
    """+1 (-1) when every point of qs lies certainly left (right) of the line P0 P1, else 0."""
    x0, y0 = P0
    x1, y1 = P1
    B, D = y1 - y0, x1 - x0
    SB, SD = abs(y1) + abs(y0), abs(x1) + abs(x0)
    side = 0
    for qx, qy in qs:
        c = (qx - x0) * B - (qy - y0) * D
        bound = _ORIENT * ((abs(qx) + abs(x0)) * SB + (abs(qy) + abs(y0)) * SD)
        if c > bound:
            k = 1
        elif -c > bound:
            k = -1
        else:
            return 0
        if side and k != side:
            return 0
        side = k
    return side


def separated(seg, cur, backend: str | None = None) -> bool:
    """True when the float filter proves that the segment and the curve do not meet (module docstring);
    the C kernel's copy of :func:`_separated` unless ``backend == "numpy"`` or it is not built."""
    if _kernel_separated is not None and backend != "numpy":
        return _kernel_separated(seg.points, cur.points)
    return _separated(seg, cur)


_kernel_separated = intersect_kernel.separated if intersect_kernel is not None else None


def _separated(seg, cur) -> bool:
    """True when the float filter proves that the segment and the curve do not meet (module docstring)."""
    try:
        ps, qs = _floats(seg.points), _floats(cur.points)
    except OverflowError:
        return False
    if ps is None or qs is None:
        return False
    for k in (0, 1):  # bounding boxes, each coordinate widened by 8 u |v|
        lo_p = min(p[k] - _BOX * abs(p[k]) for p in ps)
        hi_p = max(p[k] + _BOX * abs(p[k]) for p in ps)
        lo_q = min(q[k] - _BOX * abs(q[k]) for q in qs)
        hi_q = max(q[k] + _BOX * abs(q[k]) for q in qs)
        if hi_p < lo_q or hi_q < lo_p:
            return True
    if _side(ps[0], ps[1], qs):
        return True
    return len(qs) == 2 and _side(qs[0], qs[1], ps) != 0


def _ball(v) -> arb:
    return v if isinstance(v, arb) else arb(v)


def _roots(cs):
    """Roots of p = sum cs_i B_i (not identically 0) in [0, 1]: (s, double root?, minimal polynomial or
    None) with s an fmpq, or a function prec -> arb ball for an irrational root (with its quadratic)."""
    q = to_fmpq_poly(cs)
    co = q.coeffs() + [fmpq(0)] * 3
    a0, a1, a2 = fmpq(co[0]), fmpq(co[1]), fmpq(co[2])
    if a2 == 0:
        if a1 == 0:
            return []  # a nonzero constant
        s = -a0 / a1
        return [(s, False, None)] if 0 <= s <= 1 else []
    D = a1 * a1 - 4 * a2 * a0
    if D < 0:
        return []
    if D == 0:
        s = -a1 / (2 * a2)
        return [(s, True, None)] if 0 <= s <= 1 else []
    try:
        r = D.sqrt()  # exact when D is a rational square
    except Exception:  # noqa: BLE001 - python-flint raises DomainError: irrational roots
        r = None
    if r is not None:
        return [(s, False, None) for s in sorted({(-a1 - r) / (2 * a2), (-a1 + r) / (2 * a2)}) if 0 <= s <= 1]
    out = []
    base = ctx.prec
    for sign in (-1, 1):
        def ball(prec, sign=sign):
            with ctx.workprec(prec):
                return (-arb(a1) + sign * arb(D).sqrt()) / (2 * arb(a2))
        for extra in _PRECISIONS:
            z = ball(base * extra)
            if z.upper() < 0 or z.lower() > 1:
                break
            if z.lower() > 0 and z.upper() < 1:
                out.append((_Irrational(ball, base * extra, z), False, q))
                break
        else:
            raise _Undecided("an irrational root next to 0 or 1")
    return out


class _Irrational:
    """An irrational root: ``fn(prec)`` is its ball at ``prec`` bits, decided inside (0, 1) at ``prec``."""

    __slots__ = ("fn", "prec", "_balls")

    def __init__(self, fn, prec, z=None):
        self.fn, self.prec = fn, prec
        self._balls = {} if z is None else {prec: z}

    def ball(self, prec: int) -> arb:
        got = self._balls.get(prec)
        if got is None:
            got = self._balls[prec] = self.fn(prec)
        return got


def _on_segment(s, poly, X, Y, W, P0, P1, dx, dy, dd, w0, w1):
    """(t, s, point) when c(s) lies on the segment (t in [0, 1]), else None (s: a ball when irrational)."""
    if not isinstance(s, _Irrational):  # everything exact
        w = evaluate(W, s)
        px, py = evaluate(X, s) / w, evaluate(Y, s) / w
        lam = ((px - P0[0]) * dx + (py - P0[1]) * dy) / dd
        if not 0 <= lam <= 1:
            return None
        return _t_of(lam, w0, w1), s, (px, py)
    base = ctx.prec
    tested = set()
    for extra in _PRECISIONS:
        prec = max(base * extra, s.prec)
        with ctx.workprec(prec):
            z = s.ball(prec)
            w = evaluate(W, z)
            px, py = evaluate(X, z) / w, evaluate(Y, z) / w
            lam = ((px - P0[0]) * dx + (py - P0[1]) * dy) / dd
            if lam.upper() < 0 or lam.lower() > 1:
                return None
            if lam.lower() > 0 and lam.upper() < 1:
                return _t_of(lam, w0, w1), z, (px, py)
        for end, P in ((0, P0), (1, P1)):  # lam may be 0 or 1: is that end on the curve at s? (exact)
            if end in tested or not lam.contains(end):
                continue
            tested.add(end)
            h1 = to_fmpq_poly([xi - P[0] * wi for xi, wi in zip(X, W)])
            h2 = to_fmpq_poly([yi - P[1] * wi for yi, wi in zip(Y, W)])
            if h1 % poly == 0 and h2 % poly == 0:
                return fmpq(end), s.ball(s.prec), P
    raise _Undecided("the point of an irrational root next to an end of the segment")


def _t_of(lam, w0, w1):
    if w0 is None:
        return lam
    return lam * w0 / (lam * w0 + (1 - lam) * w1)


def boxes_apart(fa, fb) -> bool:
    """True when the control-point boxes of two polynomial curves are certainly disjoint, from their
    per-curve float data (:class:`.floats.FloatCurve`: every scaled coordinate within ``exy`` of the exact
    one), so the curves do not meet (each lies in the convex hull of its control points). Only for two
    polynomial curves at one point exponent (else False: no claim). Each bound is one rounded sum moved one
    ulp outward, so it bounds the exact coordinates; the comparison is strict."""
    if not (fa.polynomial and fb.polynomial) or fa.e != fb.e:
        return False
    ea, eb = fa.exy, fb.exy
    for ca, cb in ((fa.xl, fb.xl), (fa.yl, fb.yl)):
        if nextafter(max(ca) + ea, inf) < nextafter(min(cb) - eb, -inf) or \
                nextafter(max(cb) + eb, inf) < nextafter(min(ca) - ea, -inf):
            return True
    return False


def apart_result(a, b, criterion: str, max_depth: int, t_start: float) -> IntersectionResult:
    """The (empty, complete) result for curves proved apart by :func:`boxes_apart`."""
    return _result([], criterion, a, b, max_depth, t_start, filtered=True, path="control-point boxes apart")
