"""The true height of a rational Bezier curve, enclosed rigorously.

h(t) = distance from P(t) to the line through P0 and Pn (eq (3)). With P(t) = X(t)/w(t) and v = Pn - P0,
h(t)^2 = N(t) / (|v|^2 w(t)^2) where N(t) = |(X(t) - w(t) P0) x v|^2 is an exact rational polynomial.
The maximum over [0, 1] is attained at t = 0, 1 (where h = 0) or at a real root of
p = N' w - 2 N w', the numerator of (h^2)'. Those roots are isolated with certified Arb balls by
python-flint (``fmpz_poly.complex_roots``, whose real roots carry an exactly zero imaginary part).
"""
from __future__ import annotations

from dataclasses import dataclass

from flint import arb, arb_poly, ctx, fmpq, fmpq_poly

from .curve import RationalBezier


@dataclass(frozen=True)
class HeightEnclosure:
    """``value`` contains max_{0<=t<=1} h(t); ``argmax`` contains a maximising t; ``candidates`` lists
    the (t ball, h ball) pairs examined (critical points of h^2 and the endpoints)."""

    value: arb
    argmax: arb
    candidates: tuple

    def __float__(self) -> float:
        return float(self.value.mid())


def height_polynomials(curve: RationalBezier) -> tuple[fmpq_poly, fmpq_poly, fmpq]:
    """Exact (N, w, |v|^2) with h(t)^2 = N(t) / (|v|^2 w(t)^2)."""
    v = curve.chord()
    coords, w = curve.polynomials()
    r = [coords[k] - w * curve.points[0][k] for k in range(curve.dimension)]
    if curve.dimension == 2:
        c = r[0] * v[1] - r[1] * v[0]
        n = c * c
    else:
        cx = r[1] * v[2] - r[2] * v[1]
        cy = r[2] * v[0] - r[0] * v[2]
        cz = r[0] * v[1] - r[1] * v[0]
        n = cx * cx + cy * cy + cz * cz
    vv = sum((x * x for x in v), fmpq(0))
    return n, w, vv


def height_at(curve: RationalBezier, t: arb) -> arb:
    """A ball containing {h(t) : t in the ball ``t``}."""
    n, w, vv = height_polynomials(curve)
    return _height(arb_poly(n), arb_poly(w), arb(vv), arb(t))


def _height(n: arb_poly, w: arb_poly, vv: arb, t: arb) -> arb:
    wt = w(t)
    return (n(t) / vv).nonnegative_part().sqrt() / abs(wt)


def max_height(curve: RationalBezier, prec: int = 128) -> HeightEnclosure:
    """Enclose max_{0<=t<=1} h(t) of a 2-D or 3-D rational Bezier curve of any degree.

    Exact method: the critical points are the real roots of an exact rational polynomial, isolated
    rigorously; h is evaluated on each root ball. The result's relative radius is about 2^-prec.
    Raises InvalidCurveError when P0 == Pn.
    """
    n, w, vv = height_polynomials(curve)
    if n.is_zero():
        with ctx.workprec(prec + 32):
            return HeightEnclosure(arb(0), arb(fmpq(1, 2)).union(arb(1)).union(arb(0)), ())
    p = n.derivative() * w - 2 * n * w.derivative()
    # The evaluation of h on a root ball can lose many bits to cancellation (e.g. a chord 1e-8 long):
    # raise the working precision until the relative radius is 2^-prec (bounded number of doublings).
    work = prec + 32
    for _ in range(8):
        value, arg, cands = _enclose(n, w, vv, p, work)
        if value.rad() <= abs(value.mid()) * arb(2) ** -prec:
            break
        work *= 2
    with ctx.workprec(prec):
        return HeightEnclosure(value=value, argmax=arg, candidates=tuple(cands))


def _enclose(n: fmpq_poly, w: fmpq_poly, vv: fmpq, p: fmpq_poly, work: int):
    with ctx.workprec(work):
        an, aw, avv = arb_poly(n), arb_poly(w), arb(vv)
        cands = [(arb(0), arb(0)), (arb(1), arb(0))]
        for root, _mult in p.numer().complex_roots():
            if not root.imag.is_zero():
                continue
            t = root.real
            if t.upper() < 0 or t.lower() > 1:
                continue
            cands.append((t, _height(an, aw, avv, t)))
        lo = hi = arb(0)  # h >= 0, and h = 0 at the endpoints t = 0, 1
        for _, h in cands:
            lo = lo.max(h.lower())
            hi = hi.max(h.upper())
        value = lo.union(hi)
        args = [t for t, h in cands if h.upper() >= lo]
        arg = args[0]
        for t in args[1:]:
            arg = arg.union(t)
    return value, arg, cands
