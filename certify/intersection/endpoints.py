"""Exact endpoint intersections: where an endpoint of one curve (an exact rational point) lies on the
other curve. Solving b(s) = P exactly means finding the common real roots in [0, 1] of the rational
polynomials Xb(s) - x Wb(s) and Yb(s) - y Wb(s), i.e. the roots of their gcd."""
from __future__ import annotations

from dataclasses import dataclass

from flint import arb, fmpq

from ..kernel.bernstein import to_fmpq_poly
from ..kernel.numbers import to_fmpq


@dataclass(frozen=True)
class EndpointHit:
    """a(t) = b(s) with t or s an endpoint (0 or 1): balls for both, the exact rationals when known."""

    t: arb
    s: arb
    t_exact: fmpq | None
    s_exact: fmpq | None

    def key(self):
        if self.t_exact is not None and self.s_exact is not None:
            return (self.t_exact, self.s_exact)
        return (id(self),)


def invert(polys, point) -> tuple[list, bool]:
    """Parameters u in [0, 1] with curve(u) = point exactly (``polys``: the curve's exact (X, Y, W))."""
    from ..kernel.roots import unit_roots

    x, y, w = polys
    f = x - w * point[0]
    g = y - w * point[1]
    if f.is_zero() and g.is_zero():
        raise ValueError("constant curve")
    h = g if f.is_zero() else (f if g.is_zero() else f.gcd(g))
    return unit_roots(h)


UNKNOWN = object()  # :func:`hit_in` could not decide


def hit_in(which: str, end: int, a, b, region: tuple, width: float = 0.0):
    """The exact intersection with ``which`` ("a": t = end; "b": s = end) inside ``region`` = (t_lo, t_hi,
    s_lo, s_hi) (floats), a box that the caller knows to hold *at most one* solution (it lies in a proved
    Krawczyk box): an :class:`EndpointHit`, None when there is certainly none in the region, or
    :data:`UNKNOWN`. No root outside the region is looked at.

    The end point P (exact) is an end point of the other curve (exact comparison), or lies on it at some u
    in [lo, hi] iff the squarefree part q of the gcd of X(u) - P_x W(u) and Y(u) - P_y W(u) has a root
    there. Each such root is a solution in the region, so q has at most one root in [lo, hi]: it has one
    iff q vanishes at an end or changes sign (exact evaluations). The root is then rational when q is
    linear; otherwise its interval is bisected exactly (signs of q) down to ``width``."""
    tlo, thi, slo, shi = region
    if which == "a":
        here, lo, hi, P, other = (tlo <= end <= thi), slo, shi, a.points[-1 if end else 0], b
    else:
        here, lo, hi, P, other = (slo <= end <= shi), tlo, thi, b.points[-1 if end else 0], a
    lo, hi = max(lo, 0.0), min(hi, 1.0)
    if not here or lo > hi:
        return None
    for k, Q in ((0, other.points[0]), (1, other.points[-1])):
        if Q == P and lo <= k <= hi:
            u = fmpq(k)
            return _hit(which, end, arb(u), u)
    pts, ws = other.points, other.weights
    if other.is_polynomial:
        f = to_fmpq_poly([q[0] - P[0] for q in pts])
        g = to_fmpq_poly([q[1] - P[1] for q in pts])
    else:
        f = to_fmpq_poly([w * (q[0] - P[0]) for q, w in zip(pts, ws)])
        g = to_fmpq_poly([w * (q[1] - P[1]) for q, w in zip(pts, ws)])
    if f.is_zero() and g.is_zero():
        return UNKNOWN  # the other curve is the single point P (excluded by validation)
    h = g if f.is_zero() else (f if g.is_zero() else f.gcd(g))
    if h.degree() <= 0:
        return None
    q = h
    d = h.gcd(h.derivative())
    if d.degree() > 0:
        q = h / d
    if q.degree() == 1:
        c0, c1 = q.coeffs()
        u = -fmpq(c0) / fmpq(c1)
        L, H = to_fmpq(lo), to_fmpq(hi)
        return _hit(which, end, arb(u), u) if L <= u <= H else None
    L, H = to_fmpq(lo), to_fmpq(hi)
    qL, qH = q(L), q(H)
    if qL == 0:
        return _hit(which, end, arb(L), L)
    if qH == 0:
        return _hit(which, end, arb(H), H)
    if (qL > 0) == (qH > 0):
        return None  # no sign change: no root (at most one root lies in the region)
    from ..kernel.roots import AlgebraicReal

    root = AlgebraicReal(poly=q, lo=L, hi=H)
    w = to_fmpq(width)
    while root.exact is None and root.hi - root.lo > w:
        root.bisect()
    if root.exact is not None:
        return _hit(which, end, arb(root.exact), root.exact)
    return _hit(which, end, arb(root.lo).union(arb(root.hi)), None)


def _hit(which, end, u: arb, exact):
    e = fmpq(end)
    if which == "a":
        return EndpointHit(arb(e), u, e, exact)
    return EndpointHit(u, arb(e), exact, e)


def end_hits(which: str, end: int, a, b, pa, pb) -> tuple[list[EndpointHit], bool]:
    """The intersections at one end point: ``which`` "a" (t = end, the point a(end) on b) or "b"
    (s = end, b(end) on a); the flag is True when the list is complete."""
    if which == "a":
        us, undecided = invert(pb.exact, a.points[-1 if end else 0])
        return [EndpointHit(arb(end), ball, fmpq(end), q) for ball, q in us], not undecided
    us, undecided = invert(pa.exact, b.points[-1 if end else 0])
    return [EndpointHit(ball, arb(end), q, fmpq(end)) for ball, q in us], not undecided


def endpoint_hits(a, b, pa, pb) -> tuple[list[EndpointHit], bool]:
    """Every intersection with t in {0, 1} or s in {0, 1}; the flag is True when the list is complete
    (no root left undecided next to 0 or 1)."""
    hits, complete, seen = [], True, set()
    for end in (0, 1):
        us, undecided = invert(pb.exact, a.points[-1 if end else 0])
        complete &= not undecided
        for ball, q in us:
            hits.append(EndpointHit(arb(end), ball, fmpq(end), q))
    for end in (0, 1):
        us, undecided = invert(pa.exact, b.points[-1 if end else 0])
        complete &= not undecided
        for ball, q in us:
            hits.append(EndpointHit(ball, arb(end), q, fmpq(end)))
    out = []
    for h in hits:
        k = h.key()
        if k not in seen:
            seen.add(k)
            out.append(h)
    return out, complete
