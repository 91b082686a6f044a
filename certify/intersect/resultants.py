"""Exact elimination as a filter for stubborn regions (tangencies, near-tangencies, clusters of roots).

Every common zero (t0, s0) of F1, F2 (see :mod:`.system`) satisfies Rt(t0) = 0 and Rs(s0) = 0, where
Rt = Res_s(F1, F2) and Rs = Res_t(F1, F2) (a common root of F1(t0, .) and F2(t0, .) makes the Sylvester
matrix singular, whatever the leading coefficients do). The real roots of Rt, Rs in [0, 1] are isolated
exactly (factorisation over Q, then certified Arb balls: :mod:`.roots`). So a parameter rectangle that
contains no root of Rt (or none of Rs) holds no intersection, and the intersections in a rectangle lie in
the products of the root balls it contains. The filter is available only when F1, F2 have no common
factor (otherwise the resultants vanish identically: overlaps, or curves on one algebraic curve).
"""
from __future__ import annotations

from flint import arb, ctx

from .overlap import _CTX, _mpoly, _univariate
from .piece import down, up
from .roots import unit_roots


ROOT_PREC = 64


class ResultantFilter:
    """Root balls of Rt and Rs in [0, 1]; ``ok`` is False when the filter cannot be used."""

    def __init__(self, pa, pb):
        self.ok = False
        self.t_roots: list[tuple[float, float, arb]] = []
        self.s_roots: list[tuple[float, float, arb]] = []
        xa, ya, wa = (_mpoly(p, 0) for p in pa.exact)
        xb, yb, wb = (_mpoly(p, 1) for p in pb.exact)
        g1 = xa * wb - xb * wa
        g2 = ya * wb - yb * wa
        if g1.is_zero() or g2.is_zero() or not g1.gcd(g2).is_constant():
            return
        rt = _univariate(g1.resultant(g2, "s"), 0, None)
        rs = _univariate(g1.resultant(g2, "t"), 1, None)
        if rt.is_zero() or rs.is_zero():
            return
        for poly, out in ((rt, self.t_roots), (rs, self.s_roots)):
            with ctx.workprec(ROOT_PREC):  # plenty for boxes far below tol; refined near 0 and 1 if needed
                roots, undecided = unit_roots(poly)
            if undecided:
                return
            out += [(down(b), up(b), b) for b, _ in roots]
        self.ok = True

    @staticmethod
    def _within(roots, lo: float, hi: float) -> list[arb]:
        return [b for rlo, rhi, b in roots if rlo <= hi and lo <= rhi]

    def t_in(self, lo: float, hi: float) -> list[arb]:
        """Root balls of Rt meeting [lo, hi]."""
        return self._within(self.t_roots, lo, hi)

    def s_in(self, lo: float, hi: float) -> list[arb]:
        return self._within(self.s_roots, lo, hi)


__all__ = ["ResultantFilter", "_CTX"]
