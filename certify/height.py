"""The true height of a rational Bezier curve, enclosed rigorously.

h(t) = distance from P(t) to the line through P0 and Pn (eq (3)). With P(t) = X(t)/w(t) and v = Pn - P0,
h(t)^2 = N(t) / (|v|^2 w(t)^2) where N(t) = |(X(t) - w(t) P0) x v|^2 is an exact rational polynomial.
The maximum over [0, 1] is attained at t = 0, 1 (where h = 0) or at a real root of
p = N' w - 2 N w', the numerator of (h^2)'. Those roots are isolated with certified Arb balls by
python-flint (``fmpz_poly.complex_roots``, whose real roots carry an exactly zero imaginary part).

On a root ball h is evaluated in the Bernstein form h(t) = |sum_i B_i(t) w_i c_i| / (|v| sum_i B_i(t) w_i),
c_i = (P_i - P0) x v, with t clipped to [0, 1]: every term of the denominator is >= 0 there, so it cannot
cancel to a ball around 0 (the monomial form did, for weights such as 1e24 and 1e-24, and gave NaN). A ball
that is still not finite never enters the answer: the precision is raised, and the last resort is the
convex hull bound h <= max_i d_i (eq (2)), so the enclosure stays rigorous.
"""
from __future__ import annotations

from dataclasses import dataclass

from flint import arb, ctx, fmpq, fmpq_poly

from .curve import RationalBezier, as_curve
from .errors import CurveTypeError
from .kernel.decimals import ball_repr
from .kernel.balls import pow_ball, sqrt_nonnegative
from .kernel.bernstein import basis_terms


@dataclass(frozen=True)
class HeightEnclosure:
    """``value`` contains max_{0<=t<=1} h(t); ``argmax`` contains a maximising t; ``candidates`` lists
    the (t ball, h ball) pairs examined (critical points of h^2 and the endpoints)."""

    value: arb
    argmax: arb
    candidates: tuple

    def __float__(self) -> float:
        return float(self.value.mid())

    def __repr__(self) -> str:
        return (f"HeightEnclosure(value={ball_repr(self.value)}, argmax={ball_repr(self.argmax)}, "
                f"candidates={len(self.candidates)})")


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
    curve = as_curve(curve)
    return _height(_height_terms(curve), arb(t))


def _height_terms(curve: RationalBezier):
    """(n, [w_i], [c_i], |v|^2): h(t) = |sum B_i w_i c_i| / (|v| sum B_i w_i), c_i = (P_i - P0) x v exactly."""
    v = curve.chord()
    p0 = curve.points[0]
    cs = []
    for p in curve.points:
        r = [a - b for a, b in zip(p, p0)]
        if curve.dimension == 2:
            cs.append((r[0] * v[1] - r[1] * v[0],))
        else:
            cs.append((r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2], r[0] * v[1] - r[1] * v[0]))
    vv = sum((x * x for x in v), fmpq(0))
    return curve.degree, curve.weights, cs, vv


def _height(terms, t: arb) -> arb:
    n, ws, cs, vv = terms
    inside = t.lower() >= 0 and t.upper() <= 1
    s = 1 - t
    if inside:  # a ball for 1 - t may still reach below 0 (a ball is not an interval): clip both
        s = _clip(s)
    basis = [b * arb(w) for b, w in zip(basis_terms(n, t, s, pow_ball), ws)]
    if inside:  # B_i(t) w_i >= 0 on [0, 1], and sum_i B_i(t) w_i >= min_i w_i as sum_i B_i = 1
        basis = [b.nonnegative_part() for b in basis]
    den = sum(basis, arb(0))
    if inside:
        den = den.upper().union(den.lower().max(arb(min(ws))))
    num2 = sum((pow_ball(sum((b * arb(c[k]) for b, c in zip(basis, cs)), arb(0)), 2) for k in range(len(cs[0]))), arb(0))
    return sqrt_nonnegative(num2 / arb(vv)) / abs(den)


def _clip(t: arb) -> arb:
    """The part of the ball ``t`` in [0, 1], as a ball (t must meet [0, 1])."""
    lo, hi = t.lower().max(arb(0)), t.upper().min(arb(1))
    return lo.union(hi)


def max_height(curve: RationalBezier, prec: int = 128) -> HeightEnclosure:
    """Enclose max_{0<=t<=1} h(t) of a 2-D or 3-D rational Bezier curve of any degree.

    Exact method: the critical points are the real roots of an exact rational polynomial, isolated
    rigorously; h is evaluated on each root ball. The result's relative radius is about 2^-prec.
    Raises InvalidCurveError when P0 == Pn, CurveTypeError when ``curve`` is not a curve.
    """
    curve = as_curve(curve)
    prec = check_prec(prec)
    n, w, vv = height_polynomials(curve)
    if n.is_zero():
        with ctx.workprec(prec + 32):
            return HeightEnclosure(arb(0), arb(fmpq(1, 2)).union(arb(1)).union(arb(0)), ())
    p = _strip_endpoints(n.derivative() * w - 2 * n * w.derivative())
    terms = _height_terms(curve)
    hull = max(curve.distances_squared())  # h <= max d_i: the convex hull bound (2), the last resort
    # The evaluation of h on a root ball can lose many bits (e.g. a chord 1e-8 long): raise the working
    # precision until the relative radius is 2^-prec (bounded number of doublings).
    work = prec + 32
    for _ in range(8):
        value, arg, cands = _enclose(terms, p, hull, work)
        if value.is_finite() and value.rad() <= abs(value.mid()) * arb(2) ** -prec:
            break
        work *= 2
    with ctx.workprec(prec):
        return HeightEnclosure(value=value, argmax=arg, candidates=tuple(cands))


def _strip_endpoints(p: fmpq_poly) -> fmpq_poly:
    """``p`` without its exact roots at t = 0 and t = 1: the endpoints are candidates anyway (h = 0 there),
    and a root ball around an endpoint would straddle it."""
    t, one_minus_t = fmpq_poly([0, 1]), fmpq_poly([1, -1])
    while not p.is_zero() and p(0) == 0:
        p = p // t
    while not p.is_zero() and p(1) == 0:
        p = p // one_minus_t
    return p


def check_prec(prec) -> int:
    if isinstance(prec, bool) or not isinstance(prec, int):
        raise CurveTypeError(f"prec must be an integer number of bits, got {type(prec).__name__} {prec!r}")
    if prec < 2:
        raise CurveTypeError(f"prec must be at least 2 bits, got {prec}")
    return prec


def _enclose(terms, p: fmpq_poly, hull: fmpq, work: int):
    with ctx.workprec(work):
        cands = [(arb(0), arb(0)), (arb(1), arb(0))]
        for root, _mult in (p.numer().complex_roots() if p.degree() > 0 else ()):
            if not root.imag.is_zero():
                continue
            t = root.real
            if t.upper() < 0 or t.lower() > 1:
                continue
            t = _clip(t)
            cands.append((t, _height(terms, t)))
        top = arb(hull).sqrt().upper()
        lo = hi = arb(0)  # h >= 0, and h = 0 at the endpoints t = 0, 1
        for _, h in cands:
            if h.is_finite():
                lo = lo.max(h.lower())
                hi = hi.max(h.upper())
            else:  # unknown at this precision: only the hull bound is known
                hi = top
        hi = hi.min(top)
        value = lo.union(hi)
        arg = None
        for t, h in cands:
            if not h.is_finite() or not h.upper() < lo:  # may be a maximiser
                arg = t if arg is None else arg.union(t)
    return value, arg, cands
