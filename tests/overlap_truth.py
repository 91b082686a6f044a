"""An independent check of overlap records, with sympy's exact algebra.

For a rational t0 the common s of a(t0) = b(s) are the real roots of gcd(Xb - x0 Wb, Yb - y0 Wb), with
(x0, y0) = a(t0) exactly; sympy isolates them in rational intervals. A record (t-range, s-range, direction)
is checked by (a) its ends: a at each t-end and b at the corresponding s-end enclose a common point (Arb,
256 bits); (b) a dense sample of t inside the t-range has common s inside the s-range that can be chosen
monotone in the record's direction; (c) the same for a sample of s (the map is onto); and a grid over
[0, 1] of t (and of s) has every common pair in some record or intersection box. None of this uses the
library's own algebra.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy as sp
from flint import arb, ctx

_U = sp.Symbol("u")
SLACK = sp.Rational(1, 2 ** 48)  # far below any error a wrong record makes, far above the isolation width
EPS = sp.Rational(1, 2 ** 64)


def _q(x) -> sp.Rational:
    return sp.Rational(int(x.p), int(x.q)) if hasattr(x, "p") else sp.Rational(Fraction(x))


def _dyadic(x: arb) -> sp.Rational:
    m, e = x.man_exp()
    m, e = int(m), int(e)
    return sp.Rational(m * 2 ** e) if e >= 0 else sp.Rational(m, 2 ** -e)


def lo(x: arb) -> sp.Rational:
    return _dyadic(x.lower())


def hi(x: arb) -> sp.Rational:
    return _dyadic(x.upper())


class Curve:
    """X, Y, W of a rational Bezier curve as sympy polynomials in u (exact)."""

    def __init__(self, c):
        n = c.degree
        basis = [sp.binomial(n, i) * _U ** i * (1 - _U) ** (n - i) for i in range(n + 1)]
        ws = [_q(w) for w in c.weights]
        xs = [_q(p[0]) for p in c.points]
        ys = [_q(p[1]) for p in c.points]
        self.X = sp.Poly(sp.expand(sum(b * w * x for b, w, x in zip(basis, ws, xs))), _U, domain="QQ")
        self.Y = sp.Poly(sp.expand(sum(b * w * y for b, w, y in zip(basis, ws, ys))), _U, domain="QQ")
        self.W = sp.Poly(sp.expand(sum(b * w for b, w in zip(basis, ws))), _U, domain="QQ")

    def point(self, u0: sp.Rational) -> tuple:
        w = self.W.eval(u0)
        return self.X.eval(u0) / w, self.Y.eval(u0) / w

    def params_of(self, p: tuple) -> list["Root"]:
        """Every u in [0, 1] with c(u) = p, as isolated roots."""
        g = sp.gcd(self.X - p[0] * self.W, self.Y - p[1] * self.W)
        if g.is_zero:
            raise ValueError("the curve is a single point")
        if g.degree() <= 0:
            return []
        g = g.sqf_part()
        return [Root(g, *iv) for iv, _m in g.intervals(inf=0, sup=1)]


class Root:
    """A real root of g in the isolating rational interval [lo, hi] (lo == hi: exactly that rational),
    narrowed on demand."""

    def __init__(self, g, lo, hi):
        self.g, self.lo, self.hi = g, sp.Rational(lo), sp.Rational(hi)

    def narrow(self) -> bool:
        """Shrink the interval to width EPS; False when it already was that narrow."""
        if self.hi - self.lo <= EPS:
            return False
        self.lo, self.hi = (sp.Rational(x) for x in self.g.refine_root(self.lo, self.hi, eps=EPS))
        return True


def _arb_point(c, x: arb) -> tuple:
    return c.evaluate_arb(x)


@dataclass
class Record:
    t: tuple  # (lo ball, hi ball)
    s: tuple
    reversed: bool | None


def records_of(result) -> list[Record]:
    """The overlap records of an IntersectionResult (or of an Arrangement's CurveOverlaps)."""
    out = []
    for o in result:
        if hasattr(o, "t_interval"):
            out.append(Record(o.t_interval(), o.s_interval(), getattr(o, "reversed", None)))
        else:
            out.append(Record((o.t_lo, o.t_hi), (o.s_lo, o.s_hi), None))
    return out


def _meets(iv: Root, a: sp.Rational, b: sp.Rational) -> bool:
    """The root lies in [a - SLACK, b + SLACK] (decided on an interval narrower than EPS)."""
    while True:
        if iv.lo >= a - SLACK and iv.hi <= b + SLACK:
            return True
        if iv.hi < a - SLACK or iv.lo > b + SLACK:
            return False
        if not iv.narrow():
            return True


def _inside_samples(a: sp.Rational, b: sp.Rational, n: int) -> list[sp.Rational]:
    return [a + (b - a) * sp.Rational(2 * k + 1, 2 * n) for k in range(n)]


def _monotone_choice(columns: list[list[Root]], increasing: bool) -> bool:
    """Can one root be picked per column (in order) so that the picks are monotone (up to SLACK)?"""
    for col in columns:
        for iv in col:
            iv.narrow()
    prev = None
    for col in columns:
        if increasing:
            ok = [iv for iv in col if prev is None or iv.hi >= prev - SLACK]
            if not ok:
                return False
            prev = min(iv.lo for iv in ok)
        else:
            ok = [iv for iv in col if prev is None or iv.lo <= prev + SLACK]
            if not ok:
                return False
            prev = max(iv.hi for iv in ok)
    return True


def check_record(a, b, rec: Record, n: int = 24) -> list[str]:
    """Failures of one record against the truth (see the module docstring)."""
    A, B = Curve(a), Curve(b)
    fails = []
    (tl, th), (sl, sh) = rec.t, rec.s
    t_in, t_out = (hi(tl), lo(th)), (lo(tl), hi(th))
    s_in, s_out = (hi(sl), lo(sh)), (lo(sl), hi(sh))
    tiny = not (t_in[0] < t_in[1] and s_in[0] < s_in[1])  # shorter than its end balls: ends only
    directions = [rec.reversed] if rec.reversed is not None else [False, True]
    good = []
    for rev in directions:
        with ctx.workprec(256):
            pairs = [(tl, sh if rev else sl), (th, sl if rev else sh)]
            ends = all(all(u.overlaps(v) for u, v in zip(_arb_point(a, t), _arb_point(b, s))) for t, s in pairs)
        if not ends:
            continue
        if tiny:
            good.append(rev)
            continue
        cols = []
        for t0 in _inside_samples(*t_in, n):
            cols.append([iv for iv in B.params_of(A.point(t0)) if _meets(iv, *s_out)])
        if all(cols) and _monotone_choice(cols, increasing=not rev):
            good.append(rev)
    if not good:
        fails.append(f"record t=[{float(t_in[0]):.6g}, {float(t_in[1]):.6g}] s=[{float(s_in[0]):.6g}, "
                     f"{float(s_in[1]):.6g}] reversed={rec.reversed}: its ends or its samples do not correspond")
    for s0 in [] if tiny else _inside_samples(*s_in, n):
        if not any(_meets(iv, *t_out) for iv in A.params_of(B.point(s0))):
            fails.append(f"record t=[{float(t_in[0]):.6g}, {float(t_in[1]):.6g}]: b(s={float(s0):.6g}) is not on "
                         f"a over the t-range")
            break
    return fails


def _covered(t0: sp.Rational, iv: tuple, recs: list[Record], boxes: list, swap: bool) -> bool:
    for r in recs:
        (tl, th), (sl, sh) = (r.s, r.t) if swap else (r.t, r.s)
        if lo(tl) <= t0 <= hi(th) and _meets(iv, lo(sl), hi(sh)):
            return True
    for x in boxes:
        tb, sb = (x.s, x.t) if swap else (x.t, x.s)
        if lo(tb) <= t0 <= hi(tb) and _meets(iv, lo(sb), hi(sb)):
            return True
    return False


def check_coverage(a, b, recs: list[Record], boxes: list, n: int = 60, self_pairs: bool = False,
                   box_max: float = 2.0 ** -20) -> list[str]:
    """Every common pair on a grid of t (and of s) lies in a record or in a box at most ``box_max`` wide
    (a stretch of common points is not covered by small boxes; a wide cluster is a failure to resolve it).
    ``self_pairs``: a against itself with t < s (arrange's self-intersections): the pair t = s is not a
    solution, and a pair with s < t is looked up swapped."""
    A, B = Curve(a), Curve(b)
    boxes = [x for x in boxes if 2 * max(x.t.rad(), x.s.rad()) <= box_max]
    fails = []
    grid = [sp.Rational(2 * k + 1, 2 * n) for k in range(n)] + [sp.Rational(3, 20)]
    sides = ((False, (A, B)),) if self_pairs else ((False, (A, B)), (True, (B, A)))
    for swap, (P, Q) in sides:
        for u0 in grid:
            for iv in Q.params_of(P.point(u0)):
                if self_pairs and iv.lo <= u0 <= iv.hi and iv.g.eval(u0) == 0:
                    continue  # the trivial pair t = s (the isolating interval holds one root)
                while self_pairs and iv.lo <= u0 <= iv.hi:
                    iv.narrow()
                # a self pair is stored with t < s: (iv, u0) when iv lies before u0
                ok = _covered(u0, iv, recs, boxes, swap=(iv.hi < u0) if self_pairs else swap)
                if not ok:
                    which = "s" if swap else "t"
                    fails.append(f"common pair {which}={float(u0):.6g}, other={float(iv.lo):.6g} in no record/box")
    return fails


def check_result(a, b, result, *, n_record: int = 24, n_grid: int = 60) -> list[str]:
    """Every failure of an IntersectionResult for (a, b), as text (empty: all checks pass)."""
    recs = records_of(result.overlaps)
    fails = [] if result.complete else ["complete is False"]
    for r in recs:
        fails += check_record(a, b, r, n_record)
    fails += check_coverage(a, b, recs, list(result.intersections), n_grid)
    return fails


def compose(c, num, den=1):
    """The curve c(phi(u)), phi = num/den (sympy expressions in u, den > 0 on [0, 1]), as a RationalBezier
    of degree deg c * max(deg num, deg den): homogeneous coordinates P(num/den) den^n in Bernstein form.
    None when a weight would not be positive."""
    from certify.curve import RationalBezier

    num, den = sp.sympify(num), sp.sympify(den)
    n = c.degree
    k = max(sp.degree(num, _U), sp.degree(den, _U), 1)
    m = n * k
    ws = [_q(w) for w in c.weights]
    hom = [(ws[i] * _q(p[0]), ws[i] * _q(p[1]), ws[i]) for i, p in enumerate(c.points)]
    coords = []
    for j in range(3):
        expr = sum(sp.binomial(n, i) * num ** i * (den - num) ** (n - i) * hom[i][j] for i in range(n + 1))
        expr = sp.expand(expr * den ** (m - n * k)) if m > n * k else sp.expand(expr)
        a = sp.Poly(expr, _U).all_coeffs()[::-1] + [0] * (m + 1)
        coords.append([sum(sp.binomial(i, r) / sp.binomial(m, r) * a[r] for r in range(i + 1)) for i in range(m + 1)])
    X, Y, W = coords
    if any(w <= 0 for w in W):
        return None
    pts = [(Fraction(int(sp.numer(x / w)), int(sp.denom(x / w))), Fraction(int(sp.numer(y / w)), int(sp.denom(y / w))))
           for x, y, w in zip(X, Y, W)]
    return RationalBezier(pts, [Fraction(int(sp.numer(w)), int(sp.denom(w))) for w in W])


U = _U
