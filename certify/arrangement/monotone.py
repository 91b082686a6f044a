"""A certified sufficient condition for a piece of a curve to be injective (no self-intersection).

For P(t) = N(t) / w(t) (w > 0 on [0, 1]) the hodograph is P'(t) = D(t) / w(t)^2 with the exact polynomial
vector D = N' w - N w' (degree <= 2n - 2). Write D = g E with g = gcd(Dx, Dy) in Q[t]: the components of E
have no common zero, so E(t) != 0 for every real t, and the direction of P' is sign(g(t)) E(t) wherever
g(t) != 0. On an interval where g has no root of odd multiplicity, sign(g) is a constant sigma (g vanishes
there only at isolated points).

**Lemma.** If the Bernstein coefficients of sigma*E on [a, b] all lie in one open half-plane {v : d.v > 0},
then d.P is strictly increasing on [a, b], so P is injective there. (d.E(t) is a positive combination of
the d.c_k, so d.P'(t) = |g(t)| (d.sigma E(t)) / w^2 > 0 except at the finitely many roots of g.)
The same holds for a *path* of several pieces traversed one after the other when the coefficients of all
of them lie in one open half-plane: d.path is continuous and strictly increasing, so the pieces meet only
where they are joined. That is how consecutive pieces of one curve, and consecutive segments of a contour
(the curve before a join and the curve after it), are proved to meet only at their shared end point.

Roots of g of odd multiplicity in (0, 1) are the parameters where the direction of P' flips: cusps. They are
found exactly (``certify.oracle.real_roots_in_unit_interval``: rational roots exactly, irrational ones in
rational isolating intervals), and no piece contains one in its interior.

Everything here is exact rational arithmetic; the only test is :func:`open_half_plane`.
"""
from __future__ import annotations

from flint import fmpq, fmpq_poly

from ..kernel.bernstein import from_power

Vector = tuple  # (fmpq, fmpq)


def open_half_plane(vectors) -> bool:
    """True iff the nonzero vectors among ``vectors`` are not empty and all lie in one open half-plane
    through the origin (exact). Zero vectors are ignored: a Bernstein coefficient that vanishes can only
    make the derivative vanish at an end of the interval.

    The smallest cone [e1, e2] (counterclockwise from e1 to e2) holding the vectors seen so far is kept
    while its angle is < pi; a set lies in an open half-plane iff that cone exists (its bisector is the
    normal of one). A new v inside the cone changes nothing; v counterclockwise of e2 (and within pi of
    e1) becomes e2; v clockwise of e1 (within pi of e2) becomes e1; any other v leaves no half-plane."""
    e1 = e2 = None
    for v in vectors:
        vx, vy = v
        if vx == 0 and vy == 0:
            continue
        if e1 is None:
            e1 = e2 = v
            continue
        c1 = e1[0] * vy - e1[1] * vx  # cross(e1, v)
        c2 = vx * e2[1] - vy * e2[0]  # cross(v, e2)
        if c1 >= 0 and c2 >= 0:
            if c1 == 0 and c2 == 0 and e1[0] * vx + e1[1] * vy < 0:
                return False  # v opposite to a one-ray cone
            continue
        if c1 > 0 > c2:
            e2 = v
        elif c2 > 0 > c1:
            e1 = v
        else:
            return False
    return e1 is not None


def bernstein(p: fmpq_poly, a: fmpq, b: fmpq, m: int) -> list:
    """The degree-m Bernstein coefficients of the polynomial p (degree <= m) on [a, b] (exact)."""
    q = p(fmpq_poly([a, b - a]))  # q(u) = p(a + (b - a) u), u in [0, 1]
    return from_power([q[i] for i in range(m + 1)])


class Hodograph:
    """D = N' w - N w' of a planar curve, split as g E (see the module docstring), and the cusps: the roots
    of g of odd multiplicity in (0, 1), as exact rationals (``cusps``) or rational isolating intervals
    (``cusp_intervals``, refinable with :meth:`cusp_interval`)."""

    __slots__ = ("g", "ex", "ey", "m", "cusps", "_irrational")

    def __init__(self, curve):
        from ..kernel.roots import real_roots_in_unit_interval

        (x, y), w = curve.polynomials()
        if curve.is_polynomial:
            dx, dy = x.derivative(), y.derivative()
        else:
            dx = x.derivative() * w - x * w.derivative()
            dy = y.derivative() * w - y * w.derivative()
        if dx.is_zero() and dy.is_zero():
            raise ValueError("the curve is a single point")
        g = dy if dx.is_zero() else (dx if dy.is_zero() else dx.gcd(dy))
        g = g / g[g.degree()]  # monic
        self.g = g
        self.ex, self.ey = dx / g, dy / g  # exact division (g divides both)
        self.m = max(self.ex.degree(), self.ey.degree(), 0)
        self.cusps: list[fmpq] = []
        self._irrational = []
        if g.degree() > 0:
            for root, mult in real_roots_in_unit_interval(g):
                if mult % 2 == 0:
                    continue
                if root.exact is not None:
                    if 0 < root.exact < 1:
                        self.cusps.append(root.exact)
                elif root.compare(fmpq(0)) > 0 and root.compare(fmpq(1)) < 0:
                    self._irrational.append(root)

    def cusp_intervals(self, width: fmpq) -> list[tuple[fmpq, fmpq]]:
        """Rational intervals (lo, hi) of width <= ``width``, inside (0, 1), each holding exactly one
        irrational cusp in its interior; a cusp found exactly meanwhile joins ``cusps``."""
        out = []
        for r in list(self._irrational):
            while r.exact is None and r.hi - r.lo > width:
                r.bisect()
            if r.exact is not None:
                self.cusps.append(r.exact)
                self._irrational.remove(r)
            else:
                out.append((max(r.lo, fmpq(0)), min(r.hi, fmpq(1))))
        self.cusps.sort()
        return out

    def sign(self, a: fmpq, b: fmpq) -> int:
        """The constant sign of g on (a, b), an interval holding no root of g of odd multiplicity."""
        if self.g.degree() <= 0:
            return 1
        n = self.g.degree() + 2
        for k in range(1, n):
            v = self.g(a + (b - a) * fmpq(k, n))
            if v != 0:
                return 1 if v > 0 else -1
        raise ArithmeticError("g vanishes at more points than its degree")  # impossible

    def directions(self, a: fmpq, b: fmpq, sigma: int | None = None) -> list[Vector]:
        """The Bernstein coefficients of sigma * E on [a, b]: by the lemma, if they lie in an open
        half-plane the curve is injective on [a, b] (and directed into that half-plane)."""
        if sigma is None:
            sigma = self.sign(a, b)
        bx = bernstein(self.ex, a, b, self.m)
        by = bernstein(self.ey, a, b, self.m)
        if sigma < 0:
            return [(-u, -v) for u, v in zip(bx, by)]
        return list(zip(bx, by))
