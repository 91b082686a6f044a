"""Exact elimination as a filter for stubborn regions (tangencies, near-tangencies, clusters of roots,
the ends of overlaps, curves touching along one algebraic curve).

Write g1 = G r1, g2 = G r2 with G = gcd(g1, g2) (:mod:`.overlap`). A solution of a(t) = b(s) in [0, 1]^2 is
a zero of G or a common zero of r1, r2. Every common zero (t0, s0) of r1, r2 satisfies Rt(t0) = 0 and
Rs(s0) = 0, with Rt = Res_s(r1, r2) and Rs = Res_t(r1, r2) (a common root of r1(t0, .) and r2(t0, .) makes
the Sylvester matrix singular, whatever the leading coefficients do); r1, r2 have no common factor, so
Rt, Rs are nonzero. The zeros of G lie in the parameter rectangles of the reported overlaps, or in the
products of the breakpoints found by the overlap analysis. Real roots and breakpoints are isolated exactly
(factorisation over Q, certified Arb balls: :mod:`.roots`). So the solutions in a parameter rectangle lie in
the overlaps or in finitely many tiny product boxes — a rectangle with none of them holds no solution.
The filter is used only when the overlap analysis is complete.

Locality: a rectangle is first tested by Descartes' rule of signs on [t0, t1] (resp. [s0, s1]): the number
of sign variations of (1 + y)^d R(t0 + (t1 - t0) / (1 + y)) bounds the number of roots of R in the open
interval (Descartes 1637; Collins & Akritas 1976). When it is 0 (and R(t0), R(t1) != 0) the rectangle holds
no common zero of r1, r2: no root needs isolating. Only otherwise are the roots in [0, 1] isolated (once,
then reused), at a precision chosen from ``tol``.
"""
from __future__ import annotations

from flint import arb, ctx

from .overlap import _univariate
from ..kernel.balls import float_down, float_up, pow_ball
from ..kernel.numbers import to_fmpq
from ..kernel.roots import descartes_empty, roots_in, unit_roots

ROOT_PREC = 64
MAX_DEGREE_PRODUCT = 25  # elimination only when deg a * deg b <= this (Res has degree <= 2 deg a deg b)


def _balls(bs: list[arb]) -> list[tuple[float, float, arb]]:
    return [(float_down(b), float_up(b), b) for b in bs]


class ResultantFilter:
    """Candidate boxes for the solutions off the overlaps; ``ok`` is False when the filter cannot be used."""

    def __init__(self, coincidence, prec: int = ROOT_PREC):
        self.ok = False
        self.prec = prec
        self.rt = self.rs = None
        self.t_roots: list = []
        self.s_roots: list = []
        self.G = None
        self.t_breaks: list = []
        self.s_breaks: list = []
        if not coincidence.complete:
            return
        r1, r2 = coincidence.residual
        if coincidence.G is not None:
            self.G = list(coincidence.G.to_dict().items())
            self.t_breaks = _balls(coincidence.t_breaks)
            self.s_breaks = _balls(coincidence.s_breaks)
        if (r1.is_constant() and not r1.is_zero()) or (r2.is_constant() and not r2.is_zero()):
            self.ok = True  # a nonzero constant has no zeros: every solution is a zero of G
            return
        if r1.is_zero() or r2.is_zero():
            return  # one equation vanishes identically (e.g. both curves on one line): zeros form curves
        rt = _univariate(r1.resultant(r2, "s"), 0, None)
        rs = _univariate(r1.resultant(r2, "t"), 1, None)
        if rt.is_zero() or rs.is_zero():
            return
        self.rt, self.rs = rt, rs
        self._isolated = None
        self.ok = True

    def _isolate(self) -> bool:
        """Isolate the roots in [0, 1] of Rt and Rs (once); False when some root stays undecided."""
        if self._isolated is None:
            self._isolated = True
            for poly, out in ((self.rt, self.t_roots), (self.rs, self.s_roots)):
                with ctx.workprec(self.prec):  # refined near 0 and 1 if needed
                    roots, undecided = unit_roots(poly)
                if undecided:
                    self._isolated = False
                    break
                out += _balls([b for b, _ in roots])
        return self._isolated

    @staticmethod
    def _within(roots, lo: float, hi: float) -> list[arb]:
        return [b for rlo, rhi, b in roots if rlo <= hi and lo <= rhi]

    def _G_may_vanish(self, t: arb, s: arb) -> bool:
        v = arb(0)
        for (i, j), c in self.G:
            v += arb(c) * pow_ball(t, i) * pow_ball(s, j)
        return bool(v.contains(0))

    def candidates(self, t0: float, t1: float, s0: float, s1: float) -> list[tuple[arb, arb]] | None:
        """Product boxes that hold every solution in [t0, t1] x [s0, s1] off the overlaps (None: the roots
        could not all be isolated; the caller then cannot use the filter)."""
        out = []
        if self.rt is not None and not (descartes_empty(self.rt, t0, t1) or descartes_empty(self.rs, s0, s1)):
            q = [to_fmpq(x) for x in (t0, t1, s0, s1)]
            ts = roots_in(self.rt, q[0], q[1], self.prec)
            ss = roots_in(self.rs, q[2], q[3], self.prec) if ts else []
            if ts is None or ss is None:
                return None
            out = [(rt, rs) for rt in ts for rs in ss]
        if self.G is not None:
            for bt in self._within(self.t_breaks, t0, t1):
                for bs in self._within(self.s_breaks, s0, s1):
                    if self._G_may_vanish(bt, bs):
                        out.append((bt, bs))
        return out
