"""A certificate for the neighbourhood of a cusp: no self-intersection there except inside a tiny interval.

Near a cusp t* (a root of odd multiplicity of g, :mod:`.monotone`) the two branches leave the cusp point
tangentially, in the same direction E(t*), so subdivision cannot tell them apart and the piece test cannot
hold across t*. Instead take a rational direction n perpendicular to E(t*) (to ~100 bits) and
f(t) = n.P(t). Then f' = q / w^2 with the exact polynomial q = n.D (D = N'w - Nw'), and q(t*) = 0.

**Lemma.** Let J = [lo, hi] hold t*, let every root of q in J lie in the rational interval M = [m0, m1],
q(lo) > 0, q(hi) > 0 (so f is strictly increasing on [lo, m0] and on [m1, hi]), and let
[Fmin, Fmax] enclose f(M) (Arb). If a < m0 with f(a) < Fmin and b > m1 with f(b) > Fmax (exact rationals),
then every self-intersection P(t) = P(s), t < s, with t, s in J has a < t and s < b.
Proof: for t <= a and any s in (t, hi], f(s) > f(t) (on [t, m0] f increases; on M f >= Fmin > f(a) >= f(t);
on [m1, hi] f >= f(m1) >= Fmin); symmetrically for s >= b. So f(t) != f(s) and P(t) != P(s).

The interval [a, b] is the cusp's cluster: a few times the distance between the roots of q near t*, far
below tol. When a condition fails (q has another root near t*, n not accurate enough) nothing is claimed.
"""
from __future__ import annotations

from flint import arb, ctx, fmpq

from ..kernel.balls import arb_poly_of, exact

BITS = 110  # accuracy of the direction n


class CuspCertificate:
    """For the cusp in [c_lo, c_hi] (c_lo = c_hi: a rational cusp): the direction n, the polynomial q and
    its roots; :meth:`window` checks the lemma on an interval J."""

    def __init__(self, curve, hodo, c_lo: fmpq, c_hi: fmpq, wmin: fmpq):
        from ..kernel.roots import real_roots_in_unit_interval

        self.curve, self.wmin = curve, wmin
        self.ok = False
        with ctx.workprec(BITS + 60):
            T = arb(c_lo).union(arb(c_hi))
            ex, ey = arb_poly_of(hodo.ex)(T), arb_poly_of(hodo.ey)(T)
            if not (ex.is_finite() and ey.is_finite()):
                return
            self.n = (-exact(ey.mid()), exact(ex.mid()))
        (x, y), w = curve.polynomials()
        self.x, self.y, self.w = x, y, w
        g = hodo.g
        q = (hodo.ex * g) * self.n[0] + (hodo.ey * g) * self.n[1]
        if q.is_zero():
            return
        self.q = q
        near, far_lo, far_hi = [], fmpq(0), fmpq(1)
        eps = max(wmin / 64, c_hi - c_lo)
        for r, _mult in real_roots_in_unit_interval(q):
            if r.exact is None:
                r.refine(BITS)
            lo, hi = (r.exact, r.exact) if r.exact is not None else (r.lo, r.hi)
            if hi >= c_lo - eps and lo <= c_hi + eps:
                near.append((lo, hi))
            elif hi < c_lo:
                far_lo = max(far_lo, hi)
            else:
                far_hi = min(far_hi, lo)
        if not near:
            return
        self.m0 = min(lo for lo, _ in near)
        self.m1 = max(hi for _, hi in near)
        self.far_lo, self.far_hi = far_lo, far_hi  # J must lie strictly between these
        with ctx.workprec(BITS + 60):
            M = arb(self.m0).union(arb(self.m1))
            fx = arb_poly_of(x)(M) / arb_poly_of(w)(M)
            fy = arb_poly_of(y)(M) / arb_poly_of(w)(M)
            fm = fx * arb(self.n[0]) + fy * arb(self.n[1])
            if not fm.is_finite():
                return
            self.fmin = exact(fm.lower()) if fm.lower().rad() == 0 else None
            self.fmax = exact(fm.upper()) if fm.upper().rad() == 0 else None
        if self.fmin is None or self.fmax is None:
            return
        self.ok = True

    def f(self, t: fmpq) -> fmpq:
        wt = self.w(t)
        return (self.x(t) * self.n[0] + self.y(t) * self.n[1]) / wt

    def window(self, lo: fmpq, hi: fmpq) -> tuple[fmpq, fmpq] | None:
        """(a, b) of the lemma for J = [lo, hi], or None when J does not satisfy it (with n or with -n)."""
        if not self.ok or not (self.far_lo < lo < self.m0 and self.m1 < hi < self.far_hi):
            return None
        ql, qh = self.q(lo), self.q(hi)
        if ql > 0 and qh > 0:
            sign, fmin, fmax = 1, self.fmin, self.fmax
        elif ql < 0 and qh < 0:  # the lemma for -n: f -> -f, q -> -q
            sign, fmin, fmax = -1, -self.fmax, -self.fmin
        else:
            return None

        def f(t):
            return sign * self.f(t)

        if not (f(lo) < fmin and f(hi) > fmax):
            return None
        a = self._bisect(f, lo, self.m0, lambda v: v < fmin)
        b = self._bisect(f, self.m1, hi, lambda v: v > fmax, from_right=True)
        return a, b

    def _bisect(self, f, lo: fmpq, hi: fmpq, good, from_right: bool = False) -> fmpq:
        """On [lo, hi] (f increasing): the point nearest the cusp where ``good(f)`` still holds, to within
        wmin / 16 (``from_right``: good at hi, bad at lo)."""
        step = self.wmin / 16
        while hi - lo > step:
            mid = (lo + hi) / 2
            ok = good(f(mid))
            if from_right:
                lo, hi = (lo, mid) if ok else (mid, hi)
            else:
                lo, hi = (mid, hi) if ok else (lo, mid)
        return hi if from_right else lo
