"""Exact endpoint intersections: where an endpoint of one curve (an exact rational point) lies on the
other curve. Solving b(s) = P exactly means finding the common real roots in [0, 1] of the rational
polynomials Xb(s) - x Wb(s) and Yb(s) - y Wb(s), i.e. the roots of their gcd."""
from __future__ import annotations

from dataclasses import dataclass

from flint import arb, fmpq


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
    from .roots import unit_roots

    x, y, w = polys
    f = x - w * point[0]
    g = y - w * point[1]
    if f.is_zero() and g.is_zero():
        raise ValueError("constant curve")
    h = g if f.is_zero() else (f if g.is_zero() else f.gcd(g))
    return unit_roots(h)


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
