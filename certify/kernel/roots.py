"""Real roots of exact rational polynomials and real algebraic numbers: the one home of root isolation in
certify (the exact oracle :mod:`certify.oracle` keeps its own, deliberately, so that each can check the
other).

* :class:`AlgebraicReal` — an exact rational, or the root of a squarefree polynomial in an isolating rational
  interval; exact comparison (:func:`compare`, :func:`less_than`: two numbers are equal only when proved so),
  :func:`sorted_unique`, :func:`rational_between`;
* :func:`real_roots_in_unit_interval` — every root in [0, 1] exactly, with multiplicity (factorisation over
  Q, python-flint's certified complex root isolation, exact sign changes);
* :func:`unit_roots` — the roots in [0, 1] as Arb balls (rational roots exactly);
* :func:`roots_in`, :func:`sign_variations`, :func:`descartes_empty` — isolation inside one interval only, by
  Descartes' rule of signs and exact bisection (Collins & Akritas 1976);
* :func:`quadratic_roots` — irreducible quadratics by the quadratic formula with exact integer square roots
  (Arb's root finder takes seconds on quadratics whose coefficients have hundreds of digits).
"""
from __future__ import annotations

import functools
from fractions import Fraction
from math import isqrt

from flint import arb, ctx, fmpq, fmpq_poly

from .balls import between, endpoints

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


def _sign(f: fmpq_poly, x: fmpq) -> int:
    v = f(x)
    return (v > 0) - (v < 0)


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
            spans = [endpoints(z) for z in _real_root_balls(self.poly, bits + 16)]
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
            return between(self.lo, self.hi)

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
            spans = [endpoints(z.real) for z, _m in f.numer().complex_roots() if z.imag.is_zero()]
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


_REFINE = (1, 2, 4, 8)


def _factor_roots(fac: fmpq_poly) -> tuple[list[arb], bool]:
    """Irrational real roots of an irreducible factor (degree >= 2) lying in (0, 1); flag if undecided."""
    base = ctx.prec
    for scale in _REFINE:
        with ctx.workprec(base * scale):
            if tall_quadratic(fac):
                balls = [arb(lo).union(arb(hi)) for lo, hi in quadratic_roots(fac, ctx.prec)]
            else:
                balls = [z.real for z, _ in fac.complex_roots() if z.imag.is_zero()]
        inside, pending = [], False
        for z in balls:
            if z.lower() > 0 and z.upper() < 1:
                inside.append(+z)
            elif not (z.upper() < 0 or z.lower() > 1):
                pending = True
        if not pending:
            return inside, False
    return inside, True


def unit_roots(p: fmpq_poly, open_interval: bool = False) -> tuple[list[tuple[arb, fmpq | None]], bool]:
    """Roots of ``p`` (nonzero) in [0, 1] (or (0, 1) when ``open_interval``) as (ball, exact rational or None),
    sorted, and a flag: True when some irrational root could not be placed inside or outside (it then lies
    within ~2^-prec of 0 or 1 and is left out). An irrational root is never exactly 0 or 1."""
    if p.is_zero():
        raise ValueError("the zero polynomial has every number as a root")
    out, undecided = [], False
    if p.degree() <= 0:
        return out, undecided
    for fac, _ in p.factor()[1]:
        if fac.degree() == 1:
            c0, c1 = fac.coeffs()
            r = -fmpq(c0) / fmpq(c1)
            if (0 < r < 1) if open_interval else (0 <= r <= 1):
                out.append((arb(r), r))
            continue
        balls, flag = _factor_roots(fac)
        undecided = undecided or flag
        out += [(z, None) for z in balls]
    out.sort(key=lambda r: float(r[0].mid()))
    return out, undecided


def less_than(x: AlgebraicReal, y: AlgebraicReal) -> bool | None:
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


def compare(x: AlgebraicReal, y: AlgebraicReal) -> int:
    lt = less_than(x, y)
    return 0 if lt is None else (-1 if lt else 1)


def sorted_unique(xs: list[AlgebraicReal]) -> list[AlgebraicReal]:
    """The distinct values of xs in increasing order (exact comparisons: values are merged only when
    proved equal)."""
    out: list[AlgebraicReal] = []
    for x in sorted(xs, key=functools.cmp_to_key(compare)):
        if out and less_than(out[-1], x) is None:
            continue
        out.append(x)
    return out


def rational_between(x: AlgebraicReal, y: AlgebraicReal) -> fmpq:
    """A rational strictly between x < y."""
    while True:
        lo = x.exact if x.exact is not None else x.hi
        hi = y.exact if y.exact is not None else y.lo
        if lo < hi:
            return (lo + hi) / 2
        x.bisect()
        y.bisect()


def sign_variations(p: fmpq_poly, lo: fmpq, hi: fmpq) -> int:
    """Descartes' bound on the number of roots of p in the open interval (lo, hi): the sign variations of
    (1 + y)^d p(lo + (hi - lo) / (1 + y)) (exact; 0 means none, 1 exactly one)."""
    q = p(fmpq_poly([lo, hi - lo]))
    r = fmpq_poly(list(reversed(q.coeffs())))(fmpq_poly([1, 1]))
    signs = [c > 0 for c in r.coeffs() if c != 0]
    return sum(1 for u, v in zip(signs, signs[1:]) if u != v)


def roots_in(p: fmpq_poly, lo: fmpq, hi: fmpq, bits: int, max_splits: int = 4000) -> list[arb] | None:
    """Balls of radius <= 2^-bits holding every real root of p (nonzero) in [lo, hi], each ball one root:
    exact isolation inside the interval only (Descartes' rule on the square-free part, bisection at
    rational points, exact sign evaluation; Collins & Akritas 1976), no root elsewhere is looked at.
    None when ``max_splits`` bisections did not suffice."""
    q = p
    g = p.gcd(p.derivative())
    if g.degree() > 0:
        q = p / g  # square-free: Descartes' count 1 then means exactly one root
    eps = fmpq(1, 2 ** bits)
    out, todo, splits = [], [(lo, hi)], 0
    exact = set()
    for x in (lo, hi):
        if q(x) == 0:
            exact.add(x)
    while todo:
        a, b = todo.pop()
        v = sign_variations(q, a, b)
        if v == 0:
            continue
        if v == 1 and q(a) != 0 and q(b) != 0:
            sa = q(a) > 0
            while b - a > eps:  # one simple root in (a, b), none at the ends: bisect on the sign
                m = (a + b) / 2
                qm = q(m)
                if qm == 0:
                    exact.add(m)
                    break
                if (qm > 0) == sa:
                    a = m
                else:
                    b = m
                splits += 1
                if splits > max_splits:
                    return None
            else:
                out.append((a, b))
            continue
        m = (a + b) / 2
        if q(m) == 0:
            exact.add(m)
        todo += [(a, m), (m, b)]
        splits += 1
        if splits > max_splits:
            return None
    with ctx.workprec(bits + 64):
        balls = [arb(x) for x in sorted(exact)] + [arb(a).union(arb(b)) for a, b in out]
    return balls


def descartes_empty(p: fmpq_poly, lo: float, hi: float) -> bool:
    """True when the nonzero polynomial p certainly has no root in the closed interval [lo, hi]
    (exact: Descartes' rule of signs after mapping (lo, hi) onto (0, inf), and the two end values)."""
    a, b = (fmpq(*x.as_integer_ratio()) for x in (lo, hi))
    if p(a) == 0 or p(b) == 0:
        return False
    return sign_variations(p, a, b) == 0
