"""An independent exact reference for intersections of rational Bezier curves, for the close-roots tests.

Nothing here calls certify's code. A curve is plain data: control points and weights (Fractions). The
common points of a(t) = (Xa, Ya)/Wa and b(s) = (Xb, Yb)/Wb with (t, s) in [0, 1]^2 are the zeros of

    F1 = Xa Wb - Xb Wa,   F2 = Ya Wb - Yb Wa,   1 - z Wa Wb   (z saturates away Wa Wb = 0)

found with sympy's lexicographic Groebner basis (z > s > t). The tests' curves are chosen so that the
ideal is zero-dimensional, radical and in shape position: the basis is {z - ..., s - h(t), g(t)} with g
square-free. Every solution is then t0 a real root of g (sympy's exact real root isolation: rational
intervals, refined by exact bisection) and s0 = h(t0). Membership of a solution in a box with rational
ends is decided exactly: signs of polynomials at t0 come from the factor of g that t0 is a root of
(zero when the factor divides the polynomial) or, otherwise, from an isolating interval of t0 refined
until the polynomial has no root in it (``count_roots``).
"""
from __future__ import annotations

import pickle
from dataclasses import dataclass
from fractions import Fraction
from math import comb

import sympy as sp

T, S, Z = sp.symbols("t s z")


class NotShape(Exception):
    """The Groebner basis is not in shape position (the reference does not handle this input)."""


def _bernstein(values, x):
    n = len(values) - 1
    return sp.expand(sum(sp.Rational(v) * comb(n, i) * x ** i * (1 - x) ** (n - i) for i, v in enumerate(values)))


def homogeneous(points, weights, x):
    """(X, Y, W) of a curve as sympy expressions in x."""
    weights = weights or [1] * len(points)
    X = _bernstein([Fraction(w) * Fraction(p[0]) for p, w in zip(points, weights)], x)
    Y = _bernstein([Fraction(w) * Fraction(p[1]) for p, w in zip(points, weights)], x)
    W = _bernstein([Fraction(w) for w in weights], x)
    return X, Y, W


def _q(x) -> sp.Rational:
    x = Fraction(x)
    return sp.Rational(x.numerator, x.denominator)


def _sgn(v) -> int:
    return int(bool(v > 0)) - int(bool(v < 0))


@dataclass
class Root:
    """A real root of the irreducible ``factor`` (sympy Poly in t) in the rational interval [lo, hi] (the
    only root of the factor there; lo == hi for a rational root)."""

    factor: sp.Poly
    lo: sp.Rational
    hi: sp.Rational

    def sign(self, p: sp.Poly) -> int:
        """Exact sign of p at the root."""
        if p.is_zero:
            return 0
        if self.lo == self.hi:
            return _sgn(p.eval(self.lo))
        if p.rem(self.factor).is_zero:
            return 0
        while p.count_roots(self.lo, self.hi) > 0:
            self.bisect()
        return _sgn(p.eval(self.lo))

    def bisect(self) -> None:
        m = (self.lo + self.hi) / 2
        f = self.factor
        vm, vl = f.eval(m), f.eval(self.lo)
        if vm == 0:
            self.lo = self.hi = m
        elif (vm > 0) == (vl > 0):
            self.lo = m
        else:
            self.hi = m


@dataclass
class Solution:
    """(t0, s0) with s0 = h(t0)."""

    t: Root
    h: sp.Poly

    def t_cmp(self, q) -> int:
        return self.t.sign(sp.Poly(T - _q(q), T))

    def s_cmp(self, q) -> int:
        return self.t.sign(self.h - _q(q))

    def in_box(self, tlo, thi, slo, shi) -> bool:
        """(t0, s0) lies in the closed box [tlo, thi] x [slo, shi] (rational ends): exact."""
        return (self.t_cmp(tlo) >= 0 and self.t_cmp(thi) <= 0 and self.s_cmp(slo) >= 0
                and self.s_cmp(shi) <= 0)

    def floats(self) -> tuple[float, float]:
        while self.t.hi - self.t.lo > sp.Rational(1, 2 ** 80):
            self.t.bisect()
        t = self.t.lo
        return float(t), float(self.h.eval(t))


def solutions(a: tuple, b: tuple) -> list[Solution]:
    """Every (t, s) in [0, 1]^2 with a(t) = b(s); ``a``, ``b`` are (points, weights or None)."""
    Xa, Ya, Wa = homogeneous(*a, T)
    Xb, Yb, Wb = homogeneous(*b, S)
    F1 = sp.expand(Xa * Wb - Xb * Wa)
    F2 = sp.expand(Ya * Wb - Yb * Wa)
    polynomial = not any(w is not None and any(Fraction(x) != 1 for x in w) for w in (a[1], b[1]))
    gens = (S, T) if polynomial else (Z, S, T)
    eqs = [F1, F2] if polynomial else [F1, F2, sp.expand(1 - Z * Wa * Wb)]
    G = sp.groebner(eqs, *gens, order="lex", domain="QQ")
    polys = [sp.Poly(g, *gens) for g in G.exprs]
    g = [p for p in polys if p.free_symbols <= {T}]
    hs = [p for p in polys if S in p.free_symbols and Z not in p.free_symbols]
    if len(g) != 1 or len(hs) != 1:
        raise NotShape(str(G.exprs))
    gt = sp.Poly(g[0].as_expr(), T)
    hp = sp.Poly(hs[0].as_expr(), S, T)
    if hp.degree(S) != 1 or sp.Poly(hp.coeff_monomial(S), S, T).as_expr() != 1:
        raise NotShape(str(G.exprs))
    h = sp.Poly(S - hp.as_expr(), T)  # s = h(t)
    if sp.gcd(gt, gt.diff(T)).degree() > 0:
        raise NotShape("g is not square-free (a multiple solution)")
    out = []
    for fac, _m in gt.factor_list()[1]:
        if fac.degree() == 1:
            c1, c0 = fac.all_coeffs()
            spans = [(-c0 / c1, -c0 / c1)]
        else:
            spans = fac.intervals(sqf=True)
        for lo, hi in spans:
            r = Root(fac, sp.Rational(lo), sp.Rational(hi))
            if r.lo == r.hi:
                inside = 0 <= r.lo <= 1
            else:
                while r.lo < 0 < r.hi or r.lo < 1 < r.hi:
                    r.bisect()
                inside = 0 <= r.lo and r.hi <= 1
            if not inside:
                continue
            sol = Solution(r, h)
            if sol.s_cmp(0) >= 0 and sol.s_cmp(1) <= 0:
                out.append(sol)
    return out


# ------------------------------------------------------------------------------------------------------
# checking an answer
# ------------------------------------------------------------------------------------------------------

def ball_ends(x) -> tuple[Fraction, Fraction]:
    """The exact rational ends mid -/+ rad of a python-flint arb ball."""
    def exact(v):
        man, exp = v.man_exp()
        man, exp = int(man), int(exp)
        return Fraction(man * 2 ** exp) if exp >= 0 else Fraction(man, 2 ** -exp)

    m, r = exact(x.mid()), exact(x.rad())
    return m - r, m + r


def _disjoint(p, q) -> bool:
    return p[1] < q[0] or q[1] < p[0] or p[3] < q[2] or q[3] < p[2]


def check_boxes(boxes: list[tuple], sols: list[Solution], what: str) -> None:
    """``boxes``: (t_lo, t_hi, s_lo, s_hi, status) with exact rational ends. Every solution lies in exactly
    one box, every ``unique`` box holds exactly one solution, the boxes are pairwise disjoint."""
    inside = [[k for k, bx in enumerate(boxes) if sol.in_box(*bx[:4])] for sol in sols]
    for sol, ks in zip(sols, inside):
        assert len(ks) == 1, f"{what}: the solution (t, s) ~ {sol.floats()} lies in {len(ks)} boxes"
    for k, bx in enumerate(boxes):
        n = sum(1 for ks in inside if k in ks)
        assert n >= 1, f"{what}: box {k} holds no solution"
        if bx[4] == "unique":
            assert n == 1, f"{what}: unique box {k} holds {n} solutions"
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            assert _disjoint(boxes[i], boxes[j]), f"{what}: boxes {i} and {j} meet"


def result_boxes(res) -> list[tuple]:
    """The boxes of an IntersectionResult as arb balls (exact ends)."""
    out = []
    for x in res.intersections:
        (tl, th), (sl, sh) = ball_ends(x.t), ball_ends(x.s)
        out.append((tl, th, sl, sh, x.status))
    return out


def json_boxes(d: dict) -> list[tuple]:
    """The boxes of the ``--json`` object (decimal strings, as printed)."""
    out = []
    for x in d["intersections"]:
        (tl, th), (sl, sh) = x["t"], x["s"]
        out.append((Fraction(tl), Fraction(th), Fraction(sl), Fraction(sh), x["status"]))
    return out


def exact_boxes(d: dict) -> list[tuple]:
    """The boxes t_exact x s_exact of ``method="exact"``'s ``--json`` object (isolating intervals)."""
    out = []
    for x in d["intersections"]:
        (tl, th), (sl, sh) = x["t_exact"]["interval"], x["s_exact"]["interval"]
        out.append((Fraction(tl), Fraction(th), Fraction(sl), Fraction(sh), x["status"]))
    return out


def check_result(res, sols: list[Solution], what: str, *, all_unique: bool = False) -> None:
    """An IntersectionResult against the exact solutions: its balls (also as rebuilt from a pickle), its
    ``to_dict`` intervals and, for the exact method, its t_exact x s_exact intervals."""
    assert res.complete, f"{what}: not complete"
    assert not res.overlaps, f"{what}: overlaps reported"
    check_boxes(result_boxes(res), sols, what)
    check_boxes(result_boxes(pickle.loads(pickle.dumps(res))), sols, what + " (pickled)")
    d = res.to_dict()
    check_boxes(json_boxes(d), sols, what + " (json)")
    if d["intersections"] and all("s_exact" in x for x in d["intersections"]):
        check_boxes(exact_boxes(d), sols, what + " (exact intervals)")
    if all_unique:
        assert [x.status for x in res.intersections] == ["unique"] * len(sols), \
            f"{what}: {[x.status for x in res.intersections]} for {len(sols)} transversal solutions"


def check_arrangement(arr, sols: list[Solution], what: str, *, all_unique: bool = False) -> None:
    """The records of curves 0 and 1 of an Arrangement against the exact solutions (balls, pickled, json)."""
    assert arr.complete, f"{what}: not complete"
    assert not arr.overlaps, f"{what}: overlaps reported"

    def boxes(records):
        out = []
        for x in records:
            if (x.a, x.b) == (0, 1):
                (tl, th), (sl, sh) = ball_ends(x.t), ball_ends(x.s)
                out.append((tl, th, sl, sh, x.status))
        return out

    check_boxes(boxes(arr.intersections), sols, what)
    check_boxes(boxes(pickle.loads(pickle.dumps(arr)).intersections), sols, what + " (pickled)")
    printed = [(Fraction(r["t"][0]), Fraction(r["t"][1]), Fraction(r["s"][0]), Fraction(r["s"][1]), r["status"])
               for r in arr.to_dict()["intersections"] if (r["a"], r["b"]) == (0, 1)]
    check_boxes(printed, sols, what + " (json)")
    if all_unique:
        statuses = [x.status for x in arr.intersections if (x.a, x.b) == (0, 1)]
        assert statuses == ["unique"] * len(sols), f"{what}: {statuses} for {len(sols)} transversal solutions"
