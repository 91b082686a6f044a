"""``intersect(a, b, method="exact")``: the exact algebraic intersector (and the tests' oracle).

It shares no code with the subdivision intersector (``certify.intersect`` with the default method): the
two are independent computations, which is what lets the tests check one against the other. It is slower
(exact algebra: resultants of degree up to 2 n_a n_b, factored over Q) but answers with algebraic numbers:
each intersection's t and s as a minimal polynomial and an isolating interval, overlaps with exact ends.
:func:`exact_result` turns its answer into an :class:`~certify.intersect.IntersectionResult`.

With a(t) = (Xa, Ya)/Wa and b(s) = (Xb, Yb)/Wb (exact fmpq polynomials, weights > 0 on [0, 1]), the
common points with (t, s) in [0, 1]^2 are exactly the common zeros of

    F1(t, s) = Xa(t) Wb(s) - Xb(s) Wa(t),     F2(t, s) = Ya(t) Wb(s) - Yb(s) Wa(t).

1. R(t) = Res_s(F1, F2) (python-flint ``fmpq_mpoly.resultant``). Every common zero has R(t0) = 0 (a common
   root of F1(t0, .) and F2(t0, .) makes the Sylvester matrix singular whatever the leading coefficients do).
2. R is factored over Q (``fmpq_poly.factor``). Each irreducible factor f has its real roots in [0, 1]
   isolated: linear factors give exact rationals (so roots exactly at 0 or 1 are exact); the roots of a
   factor of degree >= 2 are irrational, isolated by ``complex_roots`` (real roots carry an exactly zero
   imaginary part) and refined by exact bisection on rational endpoints.
3. For each root t0 of f, the common s-roots are the roots of g = gcd(F1(t0, .), F2(t0, .)), computed
   *exactly* in K[s], K = Q[t]/(f) = Q(t0) (Euclid with inverses from xgcd; f is irreducible so K is a
   field). When K = Q, g is factored over Q and its roots in [0, 1] isolated exactly as in step 2. When
   deg f >= 2 and the squarefree part of g is linear, s0 = -c0(t0) is an exact element of K (tests for
   s0 = 0 or 1 are exact); otherwise the roots are isolated with Arb (``acb_poly.roots``) and proved real
   by the conjugate-disjointness argument.
4. Transversality: (t0, s0) is a simple zero of (F1, F2) iff the Jacobian det d(F1, F2)/d(t, s) does not
   vanish there; decided exactly in K (or in Q(s0)) when possible.
5. Degenerate case R == 0: G = gcd(F1, F2) in Q[t, s] is a common component (the curves overlap or touch
   along a shared algebraic piece). Its bilinear irreducible factors (Moebius reparametrisations
   a(t) = b(s(t)), which is what a shared stretch of two proper parametrisations gives) are solved exactly
   on [0, 1]^2: positive-length pieces are overlaps, single points are touching points. Factors linear in
   only one variable (e.g. a line against a badly parametrised copy of it) are solved the same way with
   algebraic breakpoints (outward rational bounds within 2^-150). Any other factor (degree >= 2 in both
   variables) is reported as unresolved (``complete=False``): the oracle says so instead of guessing. The
   isolated solutions come from F1/G, F2/G as above.

Rigour: every statement is exact except the rare case of two or more common s above one irrational t0,
whose s-balls come from Arb root isolation (proved real by conjugate-disjointness). Whether a point lies on
a common component is decided exactly (in a common field, or by splitting a polynomial over Q(t0)); a ball
test may only say no, and a point it leaves undecided is not called transversal. Two points are merged only
when proved equal. Balls are refinable to any precision (``OraclePoint.ball(bits)``); :func:`exact_result`
refines them until no two points' boxes meet (:func:`separate`).
"""
from __future__ import annotations

import functools
from math import comb, isqrt
from dataclasses import dataclass, field
from fractions import Fraction

from flint import acb, acb_poly, arb, ctx, fmpq, fmpq_mpoly_ctx, fmpq_poly

from ..kernel.decimals import _digits10, int_str
from ..kernel.balls import pow_ball, stable

_CTX = fmpq_mpoly_ctx.get(("t", "s"), "lex")
_T, _S = _CTX.gens()


def quadratic_roots(f: fmpq_poly, bits: int) -> list[tuple[fmpq, fmpq]]:
    """The real roots of an irreducible quadratic f, each in a rational interval (lo, hi) of width at most
    2^-bits that holds no other root, from the quadratic formula with exact integer square roots: with
    f = a x^2 + b x + c (integers), D = b^2 - 4ac and s = isqrt(D 4^k), sqrt(D) lies in [s, s + 1] / 2^k.
    (Arb's root finder takes seconds on quadratics whose coefficients have hundreds of digits.)"""
    c, b, a = (int(x) for x in f.numer().coeffs())
    D = b * b - 4 * a * c
    if D <= 0:
        return []
    k = max(bits, 0) + 2
    r = isqrt(D << (2 * k))
    out = []
    for sign in (-1, 1):
        ends = [fmpq(-b * 2 ** k + sign * v, 2 * a * 2 ** k) for v in (r, r + 1)]
        out.append((min(ends), max(ends)))
    return sorted(out)


def tall_quadratic(f: fmpq_poly) -> bool:
    """f is a quadratic whose integer coefficients have more than 512 bits (where :func:`quadratic_roots`
    is used instead of Arb's root finder)."""
    return f.degree() == 2 and max(abs(int(c)) for c in f.numer().coeffs()).bit_length() > 512


class OracleError(Exception):
    """The oracle cannot handle this input (e.g. a curve that is a single point, or a 3-D curve)."""


# ---------------------------------------------------------------------------------------------------
# exact algebraic reals
# ---------------------------------------------------------------------------------------------------

def _sign(f: fmpq_poly, x: fmpq) -> int:
    v = f(x)
    return (v > 0) - (v < 0)


def _arb_between(lo: fmpq, hi: fmpq) -> arb:
    return arb(lo).union(arb(hi))


def arb_endpoints(x: arb) -> tuple[fmpq, fmpq]:
    """The exact rational endpoints mid -/+ rad of a finite ball (independent of ctx.prec)."""
    m = _fmpq_of_arb_endpoint(x.mid())
    r = _fmpq_of_arb_endpoint(x.rad())
    return m - r, m + r


def _fmpq_of_arb_endpoint(x: arb) -> fmpq:
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2 ** exp) if exp >= 0 else fmpq(man, 2 ** -exp)


class AlgebraicReal:
    """A real number: either an exact rational, or the unique root of the squarefree ``poly`` in the open
    rational interval (lo, hi) (f(lo), f(hi) nonzero of opposite signs). ``ball(bits)`` refines by exact
    bisection until the radius is below 2^-bits."""

    __slots__ = ("exact", "poly", "lo", "hi", "_slo")

    def __init__(self, exact: fmpq | None = None, poly: fmpq_poly | None = None, lo: fmpq | None = None,
                 hi: fmpq | None = None):
        self.exact = exact
        self.poly = poly
        self.lo, self.hi = lo, hi
        if exact is None:
            slo, shi = _sign(poly, lo), _sign(poly, hi)
            if slo == 0 or shi == 0 or slo == shi:
                raise ValueError("not an isolating interval")
            self._slo = slo

    @classmethod
    def rational(cls, q) -> "AlgebraicReal":
        return cls(exact=fmpq(q))

    def bisect(self) -> None:
        if self.exact is not None:
            return
        mid = (self.lo + self.hi) / 2
        sm = _sign(self.poly, mid)
        if sm == 0:
            self.exact = mid
        elif sm == self._slo:
            self.lo = mid
        else:
            self.hi = mid

    def refine(self, bits: int) -> None:
        eps = fmpq(1, 2 ** bits)
        if self.exact is None and self.hi - self.lo > eps and bits > 24:
            self._jump(bits)
        while self.exact is None and self.hi - self.lo > eps:
            self.bisect()

    def _jump(self, bits: int) -> None:
        """Shrink the interval with a high-precision root isolation (validated by an exact sign change)."""
        if tall_quadratic(self.poly):
            spans = quadratic_roots(self.poly, bits + 16)
        else:
            spans = [arb_endpoints(z) for z in _real_root_balls(self.poly, bits + 16)]
        for lo, hi in spans:
            lo, hi = max(lo, self.lo), min(hi, self.hi)
            if lo < hi and _sign(self.poly, lo) * _sign(self.poly, hi) < 0:
                self.lo, self.hi = lo, hi
                self._slo = _sign(self.poly, lo)
                return

    def ball(self, bits: int = 200) -> arb:
        """A ball of radius about 2^-bits (computed at precision >= bits + 30 whatever ctx.prec is)."""
        with ctx.workprec(max(ctx.prec, bits + 30)):
            if self.exact is not None:
                return arb(self.exact)
            self.refine(bits)
            if self.exact is not None:
                return arb(self.exact)
            return _arb_between(self.lo, self.hi)

    def compare(self, q: fmpq) -> int:
        """Exact sign of (self - q)."""
        q = fmpq(q)
        if self.exact is not None:
            return (self.exact > q) - (self.exact < q)
        if self.poly(q) == 0:
            # q is a root of poly; is it *our* root?
            if self.lo < q < self.hi:
                return 0
        while self.lo < q < self.hi:
            self.bisect()
            if self.exact is not None:
                return (self.exact > q) - (self.exact < q)
        return 1 if q <= self.lo else -1

    def __float__(self) -> float:
        if self.exact is not None:
            return float(Fraction(int(self.exact.p), int(self.exact.q)))
        return float(self.ball(60).mid())

    def __repr__(self) -> str:
        if self.exact is not None:
            return f"AlgebraicReal({self.exact})"
        return f"AlgebraicReal(root of {self.poly} in [{float(self.lo):.17g}, {float(self.hi):.17g}])"


_ROOT_CACHE: dict = {}


def _real_root_balls(poly: fmpq_poly, prec: int) -> list[arb]:
    """Real roots of a squarefree rational polynomial as Arb balls (exactly zero imaginary part), cached."""
    key = (tuple(int(c) for c in poly.numer().coeffs()), prec)
    hit = _ROOT_CACHE.get(key)
    if hit is None:
        with ctx.workprec(prec):
            hit = [z.real for z, _m in poly.numer().complex_roots() if z.imag.is_zero()]
        if len(_ROOT_CACHE) > 4096:
            _ROOT_CACHE.clear()
        _ROOT_CACHE[key] = hit
    return hit


def real_roots_in_unit_interval(poly: fmpq_poly, prec: int = 64) -> list[tuple[AlgebraicReal, int]]:
    """All real roots of a nonzero rational polynomial in [0, 1], each exactly, with multiplicity."""
    if poly.is_zero():
        raise ValueError("zero polynomial")
    out = []
    _c, factors = poly.factor()
    for f, mult in factors:
        for r in _irreducible_roots_01(f, prec):
            out.append((r, mult))
    out.sort(key=lambda rm: float(rm[0]))
    return out


def _irreducible_roots_01(f: fmpq_poly, prec: int = 64) -> list[AlgebraicReal]:
    """Real roots in [0, 1] of an irreducible rational polynomial f."""
    if f.degree() < 1:
        return []
    if f.degree() == 1:
        r = -f[0] / f[1]
        return [AlgebraicReal.rational(r)] if 0 <= r <= 1 else []
    out = []
    if tall_quadratic(f):
        spans = quadratic_roots(f, 2 * prec)
    else:
        with ctx.workprec(prec):
            spans = [arb_endpoints(z.real) for z, _m in f.numer().complex_roots() if z.imag.is_zero()]
    for lo, hi in spans:
        if hi < 0 or lo > 1:
            continue
        if lo == hi:  # cannot happen for an irrational root; be safe
            raise ArithmeticError("degenerate root ball")
        r = AlgebraicReal(poly=f, lo=lo, hi=hi)
        # f irreducible of degree >= 2: the root is irrational, so it is neither 0 nor 1
        while r.lo < 0 < r.hi or r.lo < 1 < r.hi:
            r.bisect()
        if r.lo >= 0 and r.hi <= 1:
            out.append(r)
    return out


# ---------------------------------------------------------------------------------------------------
# polynomials over K = Q[t]/(f): lists of fmpq_poly (index = power of s)
# ---------------------------------------------------------------------------------------------------

class _Field:
    def __init__(self, f: fmpq_poly):
        self.f = f / f.leading_coefficient() if f.degree() > 0 else f

    def red(self, a: fmpq_poly) -> fmpq_poly:
        return a % self.f

    def inv(self, a: fmpq_poly) -> fmpq_poly:
        g, u, _v = a.xgcd(self.f)
        if g.degree() != 0:
            raise ArithmeticError("non-invertible element (f not irreducible?)")
        return self.red(u / g[0])

    def mul(self, a, b):
        return self.red(a * b)

    def trim(self, p: list) -> list:
        p = [self.red(c) for c in p]
        while p and p[-1].is_zero():
            p.pop()
        return p

    def monic(self, p: list) -> list:
        if not p:
            return p
        i = self.inv(p[-1])
        return [self.mul(c, i) for c in p]

    def divmod(self, a: list, b: list) -> tuple[list, list]:
        a = self.trim(list(a))
        b = self.trim(list(b))
        if not b:
            raise ZeroDivisionError
        ib = self.inv(b[-1])
        q = [fmpq_poly([]) for _ in range(max(len(a) - len(b) + 1, 0))]
        while len(a) >= len(b) and a:
            k = len(a) - len(b)
            c = self.mul(a[-1], ib)
            q[k] = c
            for i, bc in enumerate(b):
                a[i + k] = self.red(a[i + k] - c * bc)
            a = self.trim(a)
        return q, a

    def gcd(self, a: list, b: list) -> list:
        a, b = self.trim(list(a)), self.trim(list(b))
        while b:
            _q, r = self.divmod(a, b)
            a, b = b, r
        return self.monic(a)

    def deriv(self, p: list) -> list:
        return self.trim([c * i for i, c in enumerate(p)][1:])

    def evaluate(self, p: list, x: fmpq_poly) -> fmpq_poly:
        acc = fmpq_poly([])
        for c in reversed(p):
            acc = self.red(acc * x + c)
        return acc


def _s_coeffs(P) -> list[fmpq_poly]:
    """Bivariate fmpq_mpoly in (t, s) -> list over powers of s of fmpq_poly in t."""
    if P.is_zero():
        return []
    ds = P.degrees()[1]
    rows = [[fmpq(0)] * (P.degrees()[0] + 1) for _ in range(ds + 1)]
    for (et, es), c in P.terms():
        rows[es][et] = c
    return [fmpq_poly(r) for r in rows]


def _mpoly_of_t(p: fmpq_poly):
    return _CTX.from_dict({(i, 0): c for i, c in enumerate(p.coeffs()) if c != 0}) if not p.is_zero() else _CTX.from_dict({})


def _mpoly_of_s(p: fmpq_poly):
    return _CTX.from_dict({(0, i): c for i, c in enumerate(p.coeffs()) if c != 0}) if not p.is_zero() else _CTX.from_dict({})


def _univariate_t(P) -> fmpq_poly:
    """An fmpq_mpoly that involves only t, as an fmpq_poly."""
    if P.is_zero():
        return fmpq_poly([])
    d = P.degrees()[0]
    row = [fmpq(0)] * (d + 1)
    for (et, es), c in P.terms():
        if es:
            raise ValueError("polynomial involves s")
        row[et] = c
    return fmpq_poly(row)


def _arb_poly_eval(p: fmpq_poly, x: arb) -> arb:
    acc = arb(0)
    for c in reversed(p.coeffs()):
        acc = acc * x + arb(c)
    return acc


# ---------------------------------------------------------------------------------------------------
# results
# ---------------------------------------------------------------------------------------------------

@dataclass
class OraclePoint:
    """One common point a(t) = b(s) with (t, s) in [0, 1]^2.

    ``t``/``s``: exact descriptions (:class:`AlgebraicReal`, or for s when t is irrational, possibly a
    polynomial in t0, see ``s_in_t``); ``ball(bits)`` gives Arb balls (t, s). ``transversal``: True when the
    Jacobian of (F1, F2) is proved nonzero (a simple, transversal crossing at regular points), False when
    proved zero (tangency, or a singular point of a curve), None when undecided.
    ``resultant_multiplicity``: multiplicity of t's minimal polynomial in Res_s(F1, F2) (sum of the
    intersection multiplicities of all complex solutions above t0). ``on_overlap``: the point lies on a
    common component (an overlap or a touching point of two pieces of the same algebraic curve)."""

    t: AlgebraicReal
    s: AlgebraicReal | None
    s_in_t: fmpq_poly | None = None  # s0 = s_in_t(t0) when s is an irrational element of Q(t0)
    s_ball_fn: object = None  # fallback: callable(bits) -> arb
    transversal: bool | None = None
    resultant_multiplicity: int | None = None
    gcd_multiplicity: int = 1
    on_overlap: bool = False
    s_lazy: object = field(default=None, repr=False)  # callable() -> s_in_t (computed when needed)
    s_roots_of: tuple | None = field(default=None, repr=False)  # (K, sqf): s0 is the root of sqf(t0, .) in its balls
    components: list = field(default_factory=list, repr=False)  # the common components it is proved to lie on

    def s_exact(self) -> fmpq_poly | None:
        """h with s0 = h(t0) exactly (t0 irrational), when s is given that way or can be computed so."""
        if self.s_in_t is None and self.s_lazy is not None:
            self.s_in_t, self.s_lazy = self.s_lazy(), None
        return self.s_in_t

    def ball(self, bits: int = 200) -> tuple[arb, arb]:
        with ctx.workprec(bits + 40):
            tb = self.t.ball(bits)
            if self.s is not None:
                sb = self.s.ball(bits)
            elif self.s_in_t is not None:
                b = bits
                while True:
                    tb = self.t.ball(b)
                    with ctx.workprec(b + 64):
                        sb = _arb_poly_eval(self.s_in_t, tb)
                    if sb.rad() < arb(2) ** (-bits) or b > 4 * bits + 200:
                        break
                    b += bits // 2 + 16
            else:
                sb = self.s_ball_fn(bits)
        return tb, sb

    @property
    def t_float(self) -> float:
        return float(self.t)

    @property
    def s_float(self) -> float:
        return float(self.ball(60)[1].mid())

    def __repr__(self) -> str:
        tr = {True: "transversal", False: "NON-transversal", None: "transversality unknown"}[self.transversal]
        return f"OraclePoint(t={self.t_float:.17g}, s={self.s_float:.17g}, {tr}, mult={self.resultant_multiplicity}{', on overlap' if self.on_overlap else ''})"


@dataclass
class OracleOverlap:
    """A shared stretch: a(t) = b(s) along a monotone piece of the common component (s a strictly
    monotone function of t, decreasing when ``reversed``), whose projections are t in [t_lo, t_hi] and s
    in [s_lo, s_hi]. For a bilinear (Moebius) component the bounds are exact rationals; for a component
    linear in only one variable they are outward rational bounds within 2^-150 of the algebraic endpoints
    (``exact`` False), and a piece ends where the function turns back."""

    t_lo: fmpq
    t_hi: fmpq
    s_lo: fmpq
    s_hi: fmpq
    reversed: bool | None  # s decreases as t increases
    component: str  # the factor, as text
    exact: bool = True
    H: object = field(default=None, compare=False, repr=False)  # the factor (fmpq_mpoly in t, s)

    def __repr__(self) -> str:
        return f"OracleOverlap(t in [{self.t_lo}, {self.t_hi}], s in [{self.s_lo}, {self.s_hi}]{', reversed' if self.reversed else ''})"


@dataclass
class OracleResult:
    points: list[OraclePoint]
    overlaps: list[OracleOverlap]
    complete: bool  # True: points + overlaps are exactly the common set in [0, 1]^2
    degenerate: bool  # Res_s(F1, F2) vanished identically (common component)
    notes: list[str] = field(default_factory=list)
    resultant: fmpq_poly | None = None
    components: list = field(default_factory=list)  # the factors of G = gcd(F1, F2) (fmpq_mpoly), if any

    def as_tuples(self, bits: int = 128) -> list[tuple]:
        """[(t ball, s ball, info)], info = {"transversal", "resultant_multiplicity", "on_overlap"}."""
        out = []
        for p in self.points:
            tb, sb = p.ball(bits)
            out.append((tb, sb, {"transversal": p.transversal, "resultant_multiplicity": p.resultant_multiplicity,
                                 "on_overlap": p.on_overlap}))
        return out

    @property
    def isolated(self) -> list[OraclePoint]:
        """The points not lying on an overlap of positive length (touching points are kept): a point is
        left out only when it is proved to lie on the overlap's component with t and s in its ranges."""
        out = []
        for p in self.points:
            inside = False
            if p.on_overlap:
                for v in self.overlaps:
                    if v.H is not None and not any(v.H == H for H in p.components):
                        continue
                    if p.t.compare(v.t_lo) >= 0 and p.t.compare(v.t_hi) <= 0 and \
                            _s_sign(p, v.s_lo) in (0, 1) and _s_sign(p, v.s_hi) in (0, -1):
                        inside = True
            if not inside:
                out.append(p)
        return out


# ---------------------------------------------------------------------------------------------------
# the oracle
# ---------------------------------------------------------------------------------------------------

def equations(a, b):
    """(F1, F2) in Q[t, s] (t on a, s on b)."""
    if a.dimension != 2 or b.dimension != 2:
        raise OracleError("the oracle handles planar curves only")
    (xa, ya), wa = _polynomials(a)
    (xb, yb), wb = _polynomials(b)
    Xa, Ya, Wa = _mpoly_of_t(xa), _mpoly_of_t(ya), _mpoly_of_t(wa)
    Xb, Yb, Wb = _mpoly_of_s(xb), _mpoly_of_s(yb), _mpoly_of_s(wb)
    return Xa * Wb - Xb * Wa, Ya * Wb - Yb * Wa


def _polynomials(c) -> tuple[list[fmpq_poly], fmpq_poly]:
    """(X, Y), W in the monomial basis with a(t) = (X, Y) / W: sum_i C(n, i) t^i (1 - t)^(n - i) w_i (P_i, 1)."""
    n = c.degree
    t, u = fmpq_poly([0, 1]), fmpq_poly([1, -1])
    basis = [comb(n, i) * t ** i * u ** (n - i) for i in range(n + 1)]
    W = sum((basis[i] * w for i, w in enumerate(c.weights)), fmpq_poly([]))
    XY = [sum((basis[i] * w * p[k] for i, (p, w) in enumerate(zip(c.points, c.weights))), fmpq_poly([]))
          for k in range(2)]
    return XY, W


def _is_point(c) -> bool:
    return all(p == c.points[0] for p in c.points)


def intersect(a, b, prec: int = 64) -> OracleResult:
    """All common points of a([0, 1]) and b([0, 1]), exactly (see the module docstring)."""
    if _is_point(a) or _is_point(b):
        raise OracleError("a curve with all control points equal is a single point; not supported")
    F1, F2 = equations(a, b)
    notes: list[str] = []
    overlaps: list[OracleOverlap] = []
    complete = True
    degenerate = False
    components = []
    touch: list[OraclePoint] = []
    R = F1.resultant(F2, "s") if (F1.degrees()[1] > 0 or F2.degrees()[1] > 0) else None
    if R is None or R.is_zero():
        degenerate = True
        G = F1.gcd(F2)
        if G.is_zero():
            raise OracleError("F1 = F2 = 0 identically (both curves are one point)")
        F1, F2 = F1 / G, F2 / G
        _c, facs = G.factor()
        for H, _m in facs:
            dt, ds = H.degrees()
            if dt == 0 and ds == 0:
                continue
            if dt == 1 and ds == 1:
                components.append(H)
                ov, pts = _bilinear_pieces(H)
                for v in ov:
                    v.H = H
                overlaps.extend(ov)
                notes.append(f"common component {H}: {len(ov)} overlap(s), {len(pts)} touching point(s)")
                for tq, sq in pts:
                    touch.append(OraclePoint(t=AlgebraicReal.rational(tq), s=AlgebraicReal.rational(sq),
                                             transversal=False, on_overlap=True, components=[H]))
            elif (dt, ds) in ((1, 0), (0, 1)):
                # H = t - t0 (or s - s0): F1(t0, s) = F2(t0, s) = 0 for all s: b (or a) would be a point
                components.append(H)
                if _has_points_in_square(H):
                    complete = False
                    notes.append(f"unresolved common component {H} (a straight parameter line)")
                else:
                    notes.append(f"common component {H} has no points in [0,1]^2")
            elif dt == 1 or ds == 1:
                components.append(H)
                ov, pts = _linear_pieces(H, "t" if dt == 1 else "s")
                for v in ov:
                    v.H = H
                overlaps.extend(ov)
                notes.append(f"common component {H}: {len(ov)} overlap(s), {len(pts)} touching point(s)")
                for tp, sp in pts:
                    touch.append(OraclePoint(t=tp, s=sp, transversal=False, on_overlap=True, components=[H]))
            else:
                complete = False
                components.append(H)
                notes.append(f"unresolved common component {H} (degree >= 2 in both t and s): the oracle "
                             f"cannot describe it")
        # after removing G, F1 and F2 are coprime; if neither involves s they have no common zero
        R = F1.resultant(F2, "s") if (F1.degrees()[1] > 0 or F2.degrees()[1] > 0) else None
    points: list[OraclePoint] = touch
    if R is not None:
        if R.is_zero():
            raise ArithmeticError("resultant still zero after removing the gcd")
        Rt = _univariate_t(R)
        points.extend(_solve(F1, F2, Rt, prec))
    else:
        Rt = None
    # flag the points on a component (exactly; a point that cannot be placed is not called transversal)
    for p in points:
        for H in components:
            if any(H == K for K in p.components):
                continue
            on = _on_component(H, p)
            if on:
                p.components.append(H)
                p.on_overlap = True
            elif on is None:
                p.transversal = None
    # merge duplicates (a touching point also found as an isolated solution): proved equal points only;
    # the solutions of the residual system are distinct by construction
    if touch:
        points = _dedupe(points)
    points.sort(key=functools.cmp_to_key(_cmp_points))
    return OracleResult(points=points, overlaps=overlaps, complete=complete, degenerate=degenerate, notes=notes,
                        resultant=Rt, components=components)


def _has_points_in_square(H) -> bool:
    dt, ds = H.degrees()
    if dt == 1 and ds == 0:
        p = _univariate_t(H)
        r = -p[0] / p[1]
    else:
        d = H.degrees()[1]
        row = [fmpq(0)] * (d + 1)
        for (et, es), c in H.terms():
            row[es] = c
        p = fmpq_poly(row)
        r = -p[0] / p[1]
    return 0 <= r <= 1


def _bilinear_pieces(H) -> tuple[list[OracleOverlap], list[tuple[fmpq, fmpq]]]:
    """H = A t s + B t + C s + D irreducible: s(t) = -(B t + D)/(A t + C) on [0, 1]^2."""
    co = {k: v for k, v in H.terms()}
    A, B, C, D = (co.get((1, 1), fmpq(0)), co.get((1, 0), fmpq(0)), co.get((0, 1), fmpq(0)), co.get((0, 0), fmpq(0)))

    def den(t):
        return A * t + C

    def sval(t):
        return -(B * t + D) / den(t)

    brk = {fmpq(0), fmpq(1)}
    if B != 0:
        brk.add(-D / B)  # s = 0
    if A + B != 0:
        brk.add(-(D + C) / (A + B))  # s = 1
    if A != 0:
        brk.add(-C / A)  # pole
    brk = sorted(x for x in brk if 0 <= x <= 1)

    def inside(t):
        return den(t) != 0 and 0 <= sval(t) <= 1

    pieces = []
    for u, v in zip(brk, brk[1:]):
        if inside((u + v) / 2):
            if pieces and pieces[-1][1] == u:
                pieces[-1][1] = v
            else:
                pieces.append([u, v])
    ovs = []
    for u, v in pieces:
        su, sv = sval(u), sval(v)
        ovs.append(OracleOverlap(u, v, min(su, sv), max(su, sv), reversed=su > sv, component=str(H)))
    pts = []
    for x in brk:
        if inside(x) and not any(u <= x <= v for u, v in pieces):
            pts.append((x, sval(x)))
    return ovs, pts


def _alg_lt(x: AlgebraicReal, y: AlgebraicReal) -> bool | None:
    """Exact x < y for distinct values; None when equal."""
    if x.exact is not None and y.exact is not None:
        return None if x.exact == y.exact else x.exact < y.exact
    if x.exact is not None:
        c = y.compare(x.exact)
        return None if c == 0 else c > 0
    if y.exact is not None:
        c = x.compare(y.exact)
        return None if c == 0 else c < 0
    fx, fy = x.poly / x.poly.leading_coefficient(), y.poly / y.poly.leading_coefficient()
    if fx == fy and x.compare(y.lo) > 0 and x.compare(y.hi) < 0:
        return None  # the same root of the same irreducible polynomial
    while True:  # distinct: refine until the isolating intervals separate
        if x.hi < y.lo:
            return True
        if y.hi < x.lo:
            return False
        x.bisect()
        y.bisect()


def _alg_cmp(x: AlgebraicReal, y: AlgebraicReal) -> int:
    lt = _alg_lt(x, y)
    return 0 if lt is None else (-1 if lt else 1)


def _alg_sorted_unique(xs: list[AlgebraicReal]) -> list[AlgebraicReal]:
    """The distinct values of xs in increasing order (exact comparisons: values are merged only when
    proved equal)."""
    out: list[AlgebraicReal] = []
    for x in sorted(xs, key=functools.cmp_to_key(_alg_cmp)):
        if out and _alg_lt(out[-1], x) is None:
            continue
        out.append(x)
    return out


def _rational_between(x: AlgebraicReal, y: AlgebraicReal) -> fmpq:
    """A rational strictly between x < y."""
    while True:
        lo = x.exact if x.exact is not None else x.hi
        hi = y.exact if y.exact is not None else y.lo
        if lo < hi:
            return (lo + hi) / 2
        x.bisect()
        y.bisect()


def _divides_at(x: AlgebraicReal, p: fmpq_poly) -> bool:
    """Exact p(x) == 0."""
    if x.exact is not None:
        return p(x.exact) == 0
    return (p % x.poly).is_zero()


def _value_at(A: fmpq_poly, B: fmpq_poly, x: AlgebraicReal) -> AlgebraicReal:
    """v = -B(x)/A(x) exactly (A(x) != 0), as an AlgebraicReal: minimal polynomial from
    Res_u(f(u), A(u) V + B(u)), root chosen by its ball."""
    if x.exact is not None:
        return AlgebraicReal.rational(-B(x.exact) / A(x.exact))
    f = x.poly
    if (B % f).is_zero():
        return AlgebraicReal.rational(0)
    ctx2 = fmpq_mpoly_ctx.get(("u", "v"), "lex")
    u, v = ctx2.gens()

    def mp(p):
        return sum((c * u ** i for i, c in enumerate(p.coeffs()) if c != 0), ctx2.from_dict({}))

    R = mp(f).resultant(mp(A) * v + mp(B), "u")
    d = R.degrees()[1]
    row = [fmpq(0)] * (d + 1)
    for (_eu, ev), c in R.terms():
        row[ev] = c
    Rv = fmpq_poly(row)
    bits = 64
    while True:
        with ctx.workprec(bits + 40):
            xb = x.ball(bits)
            vb = -_arb_poly_eval(B, xb) / _arb_poly_eval(A, xb)
        cands = []
        _c, facs = Rv.factor()
        for g, _m in facs:
            if g.degree() == 1:
                r = -g[0] / g[1]
                if vb.contains(arb(r)):
                    cands.append(AlgebraicReal.rational(r))
                continue
            with ctx.workprec(bits + 40):
                roots = [z.real for z, _mm in g.numer().complex_roots() if z.imag.is_zero()]
            for z in roots:
                if z.overlaps(vb):
                    lo, hi = arb_endpoints(z)
                    cands.append(AlgebraicReal(poly=g, lo=lo, hi=hi))
        if len(cands) == 1:
            return cands[0]
        bits *= 2
        if bits > 1 << 14:
            raise ArithmeticError("cannot identify the value on the component")


def _linear_pieces(H, linear: str):
    """Pieces in [0, 1]^2 of an irreducible component H that is linear in one variable: H = A(u) v + B(u)
    with v the linear variable ("t" or "s") and u the other. On it v = -B(u)/A(u). Breakpoints in u: roots
    in [0, 1] of A (poles), B (v = 0), A + B (v = 1) and A B' - A' B (v stationary), plus 0 and 1; between
    two breakpoints membership is constant (tested at a rational point) and v is monotone."""
    iv = 0 if linear == "t" else 1  # exponent index of v in the (t, s) monomials
    iu = 1 - iv
    du = H.degrees()[iu]
    Arow, Brow = [fmpq(0)] * (du + 1), [fmpq(0)] * (du + 1)
    for mono, c in H.terms():
        (Arow if mono[iv] == 1 else Brow)[mono[iu]] = c
    A, B = fmpq_poly(Arow), fmpq_poly(Brow)
    crit = A * B.derivative() - A.derivative() * B
    brk = [AlgebraicReal.rational(0), AlgebraicReal.rational(1)]
    for p in (A, B, A + B, crit):
        if p.degree() >= 1:
            brk += [r for r, _m in real_roots_in_unit_interval(p)]
    brk = _alg_sorted_unique(brk)

    def inside_q(q: fmpq) -> bool:
        a = A(q)
        if a == 0:
            return False
        v = -B(q) / a
        return 0 <= v <= 1

    inside = [inside_q(_rational_between(x, y)) for x, y in zip(brk, brk[1:])]
    pieces = []  # lists of breakpoint indices [i0, i1]
    for k, ok in enumerate(inside):
        if ok:
            if pieces and pieces[-1][1] == k:
                pieces[-1][1] = k + 1
            else:
                pieces.append([k, k + 1])

    def value(x):
        return _value_at(A, B, x)

    def outer(x: AlgebraicReal) -> tuple[fmpq, fmpq]:
        if x.exact is not None:
            return x.exact, x.exact
        x.refine(150)
        return x.lo, x.hi

    ovs = []
    for i0, i1 in pieces:
        us = brk[i0:i1 + 1]
        vs = [value(x) for x in us]
        incr = [_alg_lt(p, q) for p, q in zip(vs, vs[1:])]
        # one overlap per monotone run: where v turns back the stretch is traced again
        runs, k0 = [], 0
        for k in range(1, len(incr) + 1):
            if k == len(incr) or incr[k] != incr[k0]:
                runs.append((k0, k))
                k0 = k
        for k0, k1 in runs:
            ru, rv = us[k0:k1 + 1], vs[k0:k1 + 1]
            ulo, uhi = outer(ru[0])[0], outer(ru[-1])[1]
            vb = [outer(v) for v in (rv[0], rv[-1])]
            vlo, vhi = min(b[0] for b in vb), max(b[1] for b in vb)
            # "reversed": s decreases as t increases, either way round of (u, v)
            mono = None if incr[k0] is None else not incr[k0]
            exact = all(x.exact is not None for x in (ru[0], ru[-1], rv[0], rv[-1]))
            if linear == "s":  # u = t, v = s
                ovs.append(OracleOverlap(ulo, uhi, vlo, vhi, reversed=mono, component=str(H), exact=exact))
            else:  # u = s, v = t
                ovs.append(OracleOverlap(vlo, vhi, ulo, uhi, reversed=mono, component=str(H), exact=exact))
    pts = []
    for k, x in enumerate(brk):
        if any(i0 <= k <= i1 for i0, i1 in pieces):
            continue
        if _divides_at(x, A):
            continue
        v = value(x)
        if v.compare(0) >= 0 and v.compare(1) <= 0:
            pts.append((v, x) if linear == "t" else (x, v))
    return ovs, pts


def _eval_K(p: list, t0: AlgebraicReal, x: arb, bits: int) -> arb:
    """A ball of p(t0, x) for p in K[s] (coefficients fmpq_poly in t) at a ball x."""
    with ctx.workprec(bits + 64):
        tb = t0.ball(bits)
        acc = arb(0)
        for c in reversed(p):
            acc = acc * x + _arb_poly_eval(c, tb)
    return acc


def _H_in_K(H, K: _Field) -> list:
    """H(t0, s) as a polynomial in s over K = Q(t0)."""
    ds = H.degrees()[1]
    rows = [fmpq_poly([]) for _ in range(ds + 1)]
    x = fmpq_poly([0, 1])
    for (et, es), c in H.terms():
        rows[es] += c * x ** et
    return K.trim(rows)


_BALL_BITS = (160, 320, 640, 1280, 2560)


def _on_component(H, p: OraclePoint) -> bool | None:
    """Does the point lie on the component H = 0? Exact (t and s in a common field; or s0 one root of a
    polynomial over Q(t0), told from the others by its isolating balls); otherwise a ball test that can
    only say no: None when it stays undecided."""
    t, s = p.t, p.s
    if t.exact is not None and s is not None and s.exact is not None:
        return H.subs({"t": t.exact, "s": s.exact}).is_zero()

    def univariate(expr_in_var, var):  # H with the other variable substituted, as fmpq_poly in var
        P = H.subs(expr_in_var)
        return _univariate_t(P) if var == "t" else _univariate_t(P.compose(_S, _T))

    if t.exact is None and s is not None and s.exact is not None:
        return (univariate({"s": s.exact}, "t") % t.poly).is_zero()
    if t.exact is not None and s is not None and s.exact is None:
        return (univariate({"t": t.exact}, "s") % s.poly).is_zero()
    if t.exact is None and s is None and p.s_exact() is not None:
        K = _Field(t.poly)
        acc = fmpq_poly([])
        for (et, es), c in H.terms():
            acc += c * fmpq_poly([0, 1]) ** et * p.s_in_t ** es
        return K.red(acc).is_zero()
    if t.exact is None and s is None and p.s_roots_of is not None:
        K, sqf = p.s_roots_of
        Hs = _H_in_K(H, K)
        if not Hs:
            return True
        d = K.gcd(sqf, Hs)
        if len(d) <= 1:
            return False
        if len(d) == len(sqf):
            return True
        e, _r = K.divmod(sqf, d)  # s0 is a root of exactly one of d, e (sqf is square-free)
        for bits in _BALL_BITS:
            sb = p.ball(bits)[1]
            if not _eval_K(e, t, sb, bits).contains(0):
                return True
            if not _eval_K(d, t, sb, bits).contains(0):
                return False
        return None
    for bits in _BALL_BITS:
        tb, sb = p.ball(bits)
        with ctx.workprec(bits + 64):
            val = arb(0)
            for (et, es), c in H.terms():
                val += arb(c) * pow_ball(tb, et) * pow_ball(sb, es)
        if not val.contains(0):
            return False
    return None


def _s_sign(p: OraclePoint, q) -> int | None:
    """The exact sign of s0 - q (q rational); None when it could not be decided."""
    q = fmpq(q)
    if p.s is not None:
        return p.s.compare(q)
    t0 = p.t
    if p.s_exact() is not None:
        K = _Field(t0.poly)
        v = K.red(p.s_in_t - q)
        if v.is_zero():
            return 0
        bits = 64
        while True:  # v(t0) != 0 (v is a nonzero element of the field Q(t0))
            with ctx.workprec(bits + 64):
                val = _arb_poly_eval(v, t0.ball(bits))
            if val > 0:
                return 1
            if val < 0:
                return -1
            bits *= 2
    if p.s_roots_of is not None:
        K, sqf = p.s_roots_of
        if not K.trim([K.evaluate(sqf, fmpq_poly([q]))]):  # q is a root of sqf(t0, .): is it s0?
            for bits in _BALL_BITS:
                if not p.ball(bits)[1].contains(arb(q)):
                    break
            else:
                return 0  # the balls isolate s0 among the roots of sqf(t0, .)
    for bits in _BALL_BITS:
        sb = p.ball(bits)[1]
        if sb > q:
            return 1
        if sb < q:
            return -1
    return None


def _same_point(p: OraclePoint, q: OraclePoint) -> bool | None:
    """Are the two points equal? Exact where the representations allow it; None when undecided."""
    if _alg_lt(p.t, q.t) is not None:
        return False
    if p.s is not None and q.s is not None:
        return _alg_lt(p.s, q.s) is None
    if p.s is not None:
        p, q = q, p  # now p.s is None
    if q.s is not None and q.s.exact is not None:
        sign = _s_sign(p, q.s.exact)
        return None if sign is None else sign == 0
    if q.s is not None and p.s_exact() is not None:  # s_q algebraic with minimal polynomial g; s_p = h(t0)
        g, h, K = q.s.poly, p.s_in_t, _Field(p.t.poly)
        acc = fmpq_poly([])
        for c in reversed(g.coeffs()):
            acc = K.red(acc * h + c)
        if not acc.is_zero():
            return False  # h(t0) is not a root of g
        for bits in _BALL_BITS:  # a root of g: inside the isolating interval of s_q or not
            sb = p.ball(bits)[1]
            if sb > arb(q.s.lo) and sb < arb(q.s.hi):
                return True
            if sb < arb(q.s.lo) or sb > arb(q.s.hi):
                return False
        return None
    for bits in _BALL_BITS:
        (ta, sa), (tb, sb) = p.ball(bits), q.ball(bits)
        if not (ta.overlaps(tb) and sa.overlaps(sb)):
            return False
    return None


def _cmp_points(p: OraclePoint, q: OraclePoint) -> int:
    """Order by t exactly, then by s (exactly when both are AlgebraicReal, else by 200-bit balls)."""
    lt = _alg_lt(p.t, q.t)
    if lt is not None:
        return -1 if lt else 1
    if p.s is not None and q.s is not None:
        lt = _alg_lt(p.s, q.s)
        return 0 if lt is None else (-1 if lt else 1)
    a, b = p.ball(200)[1], q.ball(200)[1]
    return -1 if a < b else (1 if a > b else 0)


def _dedupe(points: list[OraclePoint]) -> list[OraclePoint]:
    """One point per solution: a point is merged into another only when they are proved equal (then the
    informative one is kept; a touching point on a component is never transversal). Points whose
    equality stays undecided are both kept, and neither is called transversal."""
    out: list[OraclePoint] = []
    for p in points:
        dup = None
        for q in out:
            same = _same_point(p, q)
            if same:
                dup = q
                break
            if same is None:
                p.transversal = q.transversal = None
        if dup is None:
            out.append(p)
        else:
            dup.on_overlap = dup.on_overlap or p.on_overlap
            dup.components += [H for H in p.components if not any(H == K for K in dup.components)]
            if p.on_overlap:
                dup.transversal = False
    return out


def _jacobian(F1, F2):
    return F1.derivative("t") * F2.derivative("s") - F1.derivative("s") * F2.derivative("t")


def _solve(F1, F2, Rt: fmpq_poly, prec: int) -> list[OraclePoint]:
    J = _jacobian(F1, F2)
    P, Q, Jc = _s_coeffs(F1), _s_coeffs(F2), _s_coeffs(J)
    out = []
    _c, factors = Rt.factor()
    for f, mult in factors:
        troots = _irreducible_roots_01(f, prec)
        if not troots:
            continue
        if f.degree() >= 2 and mult == 1:
            # simple root of R: exactly one (simple, transversal) common point above t0, found numerically
            # and certified by exclusion; exact K-arithmetic is only needed for multiple roots
            fallback = False
            for t0 in troots:
                p = _simple_s_root(f, P, Q, t0)
                if p is _FALLBACK:
                    fallback = True
                    break
                if p is not None:
                    out.append(p)
            if not fallback:
                continue
            out = [p for p in out if p.t not in troots]  # redo these t0 exactly
        K = _Field(f)
        g = K.gcd(P, Q)
        if not K.trim(list(P)) and not K.trim(list(Q)):
            raise OracleError("F1(t0, s) = F2(t0, s) = 0 for all s")
        if len(g) <= 1:
            continue  # no common root above these t0 (e.g. common root at s = infinity)
        sqf, _r = K.divmod(g, K.gcd(g, K.deriv(g)))
        sqf = K.monic(sqf)
        gmult = (len(g) - 1) // (len(sqf) - 1) if len(sqf) > 1 else 1
        Jt = K.trim(list(Jc))
        if f.degree() == 1:
            # K = Q: exact univariate polynomials in s
            t0 = troots[0]
            gs = fmpq_poly([c[0] if not c.is_zero() else fmpq(0) for c in sqf])
            js = fmpq_poly([c[0] if not c.is_zero() else fmpq(0) for c in Jt]) if Jt else fmpq_poly([])
            _cc, sfacs = gs.factor()
            for q, _qm in sfacs:
                for sr in _irreducible_roots_01(q, prec):
                    if sr.exact is not None:
                        tr = js(sr.exact) != 0
                    else:
                        tr = not (js % q).is_zero() if not js.is_zero() else False
                    out.append(OraclePoint(t=t0, s=sr, transversal=tr, resultant_multiplicity=mult,
                                           gcd_multiplicity=gmult))
            continue
        for t0 in troots:
            if len(sqf) == 2:
                h = K.red(-sqf[0])  # s0 = h(t0), exact in K
                jv = K.evaluate(Jt, h) if Jt else fmpq_poly([])
                tr = not jv.is_zero()
                if h.degree() <= 0:
                    s0 = h[0] if not h.is_zero() else fmpq(0)
                    if 0 <= s0 <= 1:
                        out.append(OraclePoint(t=t0, s=AlgebraicReal.rational(s0), transversal=tr,
                                               resultant_multiplicity=mult, gcd_multiplicity=gmult))
                    continue
                # s0 irrational-or-not-0/1 element of K: h - 0 and h - 1 are nonzero in K
                bits = 64
                while True:
                    with ctx.workprec(4 * bits + 64):
                        sb = _arb_poly_eval(h, t0.ball(4 * bits))
                    if sb < 0 or sb > 1:
                        break
                    if sb > 0 and sb < 1:
                        out.append(OraclePoint(t=t0, s=None, s_in_t=h, transversal=tr,
                                               resultant_multiplicity=mult, gcd_multiplicity=gmult))
                        break
                    bits *= 2
                    if bits > 1 << 16:
                        raise ArithmeticError("cannot separate s0 from 0/1")
                continue
            out.extend(_general_s_roots(K, sqf, Jt, t0, mult, gmult))
    return out


def _general_s_roots(K: _Field, sqf: list, Jt: list, t0: AlgebraicReal, mult: int, gmult: int) -> list[OraclePoint]:
    """Roots in [0, 1] of a squarefree monic sqf in K[s] of degree >= 2 (rare: two or more common s above
    one irrational t0). Arb isolation + conjugate-disjointness realness proof."""
    exact0 = K.red(sqf[0]).is_zero()
    exact1 = K.red(sum(sqf, fmpq_poly([]))).is_zero()
    jgcd = K.gcd(sqf, Jt) if Jt else sqf
    all_tangent = len(jgcd) == len(sqf)
    none_tangent = len(jgcd) <= 1

    def roots_at(bits):
        with ctx.workprec(2 * bits + 64):
            tb = t0.ball(2 * bits + 48)
            coeffs = [acb(_arb_poly_eval(c, tb)) for c in sqf]
            return acb_poly(coeffs).roots(tol=arb(2) ** (-bits), maxprec=4 * bits + 256)

    bits = 128
    while True:
        try:
            rts = roots_at(bits)
        except ValueError:
            bits *= 2
            if bits > 1 << 14:
                raise ArithmeticError("cannot isolate the s-roots above t0")
            continue
        ok = True
        res = []
        for i, z in enumerate(rts):
            if not z.imag.contains(0):
                continue
            conj = acb(z.real, -z.imag)
            if any(conj.overlaps(w) for j, w in enumerate(rts) if j != i):
                ok = False
                break
            x = z.real
            if x.contains(0) and not exact0 or x.contains(1) and not exact1:
                ok = False
                break
            res.append(x)
        if ok:
            break
        bits *= 2
        if bits > 1 << 14:
            raise ArithmeticError("cannot isolate the s-roots above t0")
    out = []
    for x in res:
        if x.contains(0) and exact0:
            out.append(OraclePoint(t=t0, s=AlgebraicReal.rational(0), transversal=None if not (all_tangent or none_tangent) else none_tangent,
                                   resultant_multiplicity=mult, gcd_multiplicity=gmult))
        elif x.contains(1) and exact1:
            out.append(OraclePoint(t=t0, s=AlgebraicReal.rational(1), transversal=None if not (all_tangent or none_tangent) else none_tangent,
                                   resultant_multiplicity=mult, gcd_multiplicity=gmult))
        elif x > 0 and x < 1:
            def fn(bits, x0=x):
                hits = [z.real for z in roots_at(max(bits, 128)) if z.real.overlaps(x0)]
                if len(hits) != 1:
                    raise ArithmeticError("lost an s-root")
                return hits[0]

            out.append(OraclePoint(t=t0, s=None, s_ball_fn=fn,
                                   transversal=None if not (all_tangent or none_tangent) else none_tangent,
                                   resultant_multiplicity=mult, gcd_multiplicity=gmult, s_roots_of=(K, sqf)))
    return out


_FALLBACK = object()


def _simple_s_root(f: fmpq_poly, P: list, Q: list, t0: AlgebraicReal) -> OraclePoint | None:
    """t0 an irrational simple root of R = Res_s(F1, F2): there is exactly one complex common root s0 of
    F1(t0, .), F2(t0, .) (intersection multiplicities above t0 sum to ord R = 1), unless it is at
    s = infinity (both leading coefficients vanish at t0, checked exactly). It is real (its conjugate is
    a common root too) and simple. Find it as the only root of one polynomial not excluded by the other."""
    def divides(p):
        return (p % f).is_zero()

    # exact endpoint tests: s0 = 0 iff f | F1(t, 0) and f | F2(t, 0); likewise s0 = 1
    P0, Q0 = (P[0] if P else fmpq_poly([])), (Q[0] if Q else fmpq_poly([]))
    if divides(P0) and divides(Q0):
        return OraclePoint(t=t0, s=AlgebraicReal.rational(0), transversal=True, resultant_multiplicity=1)
    P1, Q1 = sum(P, fmpq_poly([])), sum(Q, fmpq_poly([]))
    if divides(P1) and divides(Q1):
        return OraclePoint(t=t0, s=AlgebraicReal.rational(1), transversal=True, resultant_multiplicity=1)
    if P and Q and divides(P[-1]) and divides(Q[-1]):
        # both leading coefficients vanish at t0: R(t0) = 0 is accounted for by the common root at
        # s = infinity, and ord R = 1 leaves no room for a finite one
        return None
    # which polynomial keeps its degree at t0 (its leading coefficient is not divisible by f)?
    cands = []
    for A, B in ((P, Q), (Q, P)):
        A = list(A)
        while A and divides(A[-1]):
            A.pop()  # leading coefficients vanishing at t0 (exactly): drop them
        if len(A) >= 2:
            cands.append((A, B))
    if not cands:
        return None  # both are constants in s at t0: a common root only at infinity or none

    def solve(bits):
        with ctx.workprec(2 * bits + 64):
            tb = t0.ball(2 * bits + 48)
            for A, B in cands:
                ca = [acb(_arb_poly_eval(c, tb)) for c in A]
                if ca[-1].contains(0):
                    continue
                try:
                    roots = acb_poly(ca).roots(tol=arb(2) ** (-bits), maxprec=4 * bits + 256)
                except ValueError:
                    continue
                cb = acb_poly([acb(_arb_poly_eval(c, tb)) for c in B])
                keep = [z for z in roots if cb(z).contains(0)]
                if len(keep) == 1:
                    return keep[0]
        return None

    bits = 96
    while True:
        z = solve(bits)
        if z is not None:
            x = z.real
            if x < 0 or x > 1:
                return None
            if x > 0 and x < 1:
                break
        bits *= 2
        if bits > 1 << 11:
            return _FALLBACK  # e.g. a multiple root of both polynomials at t0: use exact K-arithmetic
    cache: dict = {}

    def fn(b, _bits0=bits):
        b = max(b, _bits0)
        if b not in cache:
            while True:
                z = solve(b)
                if z is not None:
                    break
                b *= 2
            cache[b] = z.real
        return cache[b]

    def lazy():  # s0 = h(t0) in K = Q(t0): the gcd of F1(t0, .) and F2(t0, .) is s - s0
        K = _Field(f)
        g = K.gcd(P, Q)
        return K.red(-g[0]) if len(g) == 2 else None

    return OraclePoint(t=t0, s=None, s_ball_fn=fn, transversal=True, resultant_multiplicity=1, s_lazy=lazy)


# ---------------------------------------------------------------------------------------------------
# the user-facing form: an IntersectionResult with algebraic numbers attached
# ---------------------------------------------------------------------------------------------------

def sign_variations(p: fmpq_poly, lo: fmpq, hi: fmpq) -> int:
    """Descartes' bound on the number of roots of p in the open interval (lo, hi): the sign variations of
    (1 + y)^d p(lo + (hi - lo) / (1 + y)) (exact; 0 means none, 1 exactly one)."""
    q = p(fmpq_poly([lo, hi - lo]))
    r = fmpq_poly(list(reversed(q.coeffs())))(fmpq_poly([1, 1]))
    signs = [c > 0 for c in r.coeffs() if c != 0]
    return sum(1 for u, v in zip(signs, signs[1:]) if u != v)


def _decimal(q: fmpq, digits: int, up: bool) -> fmpq:
    f = Fraction(int(q.p), int(q.q))
    scale = Fraction(10) ** (digits - 1 - (_digits10(f.numerator) - _digits10(f.denominator)))
    n = f * scale
    k = n.numerator // n.denominator + (1 if up and n.denominator != 1 else 0)
    out = Fraction(k) / scale
    return fmpq(out.numerator, out.denominator)


def algebraic_json(x: AlgebraicReal, digits: int | None = 20, within: tuple | None = None) -> dict:
    """{"root_of": the minimal polynomial (integer coefficients, variable x), "interval": [lo, hi]}: exact
    rational strings, short decimals where possible (``digits``, 2 ``digits`` or 4 ``digits`` significant
    digits; None: the isolating interval itself), between which the polynomial has exactly one root (lo ==
    hi for a rational number, then also "rational": "p/q"). ``within``: rational bounds (lo, hi) around x
    that the isolating interval is refined to lie in first."""
    if x.exact is not None:
        q = x.exact
        return {"root_of": str(fmpq_poly([-q.p, q.q]).numer()), "interval": [str(q), str(q)], "rational": str(q)}
    if within is not None:
        bits = 64
        while x.exact is None and not (within[0] <= x.lo and x.hi <= within[1]):
            x.refine(bits)
            bits *= 2
        if x.exact is not None:
            return algebraic_json(x)
    lo, hi = x.lo, x.hi
    for d in (digits, 2 * digits, 4 * digits) if digits is not None else ():
        a, b = _decimal(x.lo, d, up=False), _decimal(x.hi, d, up=True)
        if x.poly(a) != 0 and x.poly(b) != 0 and sign_variations(x.poly, a, b) == 1:
            lo, hi = a, b
            break

    def text(q):
        f = Fraction(int(q.p), int(q.q))
        d = f.denominator
        e2 = (d & -d).bit_length() - 1  # the power of 2 in d
        d >>= e2
        e5 = 0
        while d % 5 == 0:
            d //= 5
            e5 += 1
        if d == 1:  # a finite decimal
            digits = max(e2, e5)
            n = f * 10 ** digits
            sgn = "-" if n < 0 else ""
            body = int_str(abs(n.numerator)).rjust(digits + 1, "0")
            return sgn + (body[:-digits] + "." + body[-digits:] if digits else body)
        return str(q)

    return {"root_of": str(x.poly.numer()), "interval": [text(lo), text(hi)]}


def _s_algebraic(p: OraclePoint, swapped: list) -> AlgebraicReal | None:
    """The s of a point as an AlgebraicReal: given, or the t of the matching point of intersect(b, a) (the
    only one whose box meets the point's box, at a precision raised until one does)."""
    if p.s is not None:
        return p.s
    for bits in _BALL_BITS:
        tb, sb = p.ball(bits)
        hits = [q for q in swapped if q.ball(bits)[0].overlaps(sb) and q.ball(bits)[1].overlaps(tb)]
        if len(hits) == 1:
            return hits[0].t
        if not hits:
            return None
    return None


def _exact_parts(points: list, s_algs: list, boxes: list) -> list[dict]:
    """Per point {"t_exact", "transversal", "s_exact"} (:func:`algebraic_json`), with digits raised where
    the boxes t_exact x s_exact of two points would meet: then printed exactly, inside the points' certified
    boxes, which are apart."""
    n = len(points)
    digits: list = [20] * n

    def part(k):
        p, s_alg, (tb, sb) = points[k], s_algs[k], boxes[k]
        d = digits[k]
        out = {"t_exact": algebraic_json(p.t, d, None if d else arb_endpoints(tb)), "transversal": p.transversal}
        if s_alg is not None:
            out["s_exact"] = algebraic_json(s_alg, d, None if d else arb_endpoints(sb))
        return out

    def box(k, part):
        sl, sh = arb_endpoints(boxes[k][1])
        tl, th = (Fraction(v) for v in part["t_exact"]["interval"])
        if "s_exact" in part:
            sl, sh = (Fraction(v) for v in part["s_exact"]["interval"])
        else:
            sl, sh = (Fraction(int(v.p), int(v.q)) for v in (sl, sh))
        return tl, th, sl, sh

    parts = [part(k) for k in range(n)]
    while True:
        shown = [box(k, parts[k]) for k in range(n)]
        bump = {k for i in range(n) for j in range(i + 1, n)
                if shown[i][0] <= shown[j][1] and shown[j][0] <= shown[i][1] and shown[i][2] <= shown[j][3]
                and shown[j][2] <= shown[i][3] for k in (i, j) if digits[k] is not None}
        if not bump:
            return parts
        for k in bump:
            digits[k] = digits[k] * 2 if digits[k] < 640 else None
            parts[k] = part(k)


MAX_BITS = 1 << 15  # boxes of points closer than about 2^-MAX_BITS are merged into one cluster box


def _meets(x: tuple, y: tuple) -> bool:
    return bool(x[0].overlaps(y[0]) and x[1].overlaps(y[1]))


def _component_free(H, box: tuple, bits: int) -> bool:
    """H certainly has no zero in the box (t, s)."""
    tb, sb = box
    with ctx.workprec(bits + 64):
        val = arb(0)
        for (et, es), c in H.terms():
            val += arb(c) * pow_ball(tb, et) * pow_ball(sb, es)
    return not val.contains(0)


def separate(points: list, components: list, bits: int) -> tuple[list, list, list, list]:
    """Boxes (t, s) for the points, each refined until it meets no other point's box: (boxes, bits per
    box, free, groups). ``groups``: the points whose boxes still meet at 2^-MAX_BITS, together (one group
    per point otherwise). ``free[k]``: the box of the transversal point k is proved to hold no zero of a
    common component (refined until it does)."""
    def box(p, b):
        t, s = p.ball(b)
        return stable(t), stable(s)

    n = len(points)
    nbits = [bits] * n
    boxes = [box(p, bits) for p in points]
    free = [p.transversal is True and not p.on_overlap for p in points]
    for k, p in enumerate(points):
        if not free[k]:
            continue
        for H in components:
            while not _component_free(H, boxes[k], nbits[k]):
                if nbits[k] >= MAX_BITS:
                    free[k] = False
                    break
                nbits[k] *= 2
                boxes[k] = box(p, nbits[k])
    while True:
        meet = {k for i in range(n) for j in range(i + 1, n) if _meets(boxes[i], boxes[j]) for k in (i, j)}
        grow = [k for k in meet if nbits[k] < MAX_BITS]
        if not grow:
            break
        for k in grow:
            nbits[k] *= 2
            boxes[k] = box(points[k], nbits[k])
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            i = parent[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if _meets(boxes[i], boxes[j]):
                parent[find(i)] = find(j)
    groups: dict = {}
    for k in range(n):
        groups.setdefault(find(k), []).append(k)
    return boxes, nbits, free, sorted(groups.values())
