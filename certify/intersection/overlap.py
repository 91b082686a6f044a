"""Exact detection of coincident stretches (overlaps) of two rational curves.

With g1 = Xa(t) Wb(s) - Xb(s) Wa(t) and g2 = Ya(t) Wb(s) - Yb(s) Wa(t) (exact polynomials in Q[t, s]), the
solutions of a(t) = b(s) in [0, 1]^2 are the common zeros of g1 and g2. The curves can share infinitely many
points only when g1 and g2 have a common factor f(t, s) involving both variables (a gcd computed exactly by
FLINT; factors in one variable only vanish where a weight does, outside [0, 1]). The zero set Z of such an
irreducible factor in [0, 1]^2 is the parameter correspondence of the shared stretches; it can be
multi-valued (a curve that turns back covers a stretch more than once) and it can have isolated points.

Z is cut into monotone branches. The critical parameters t are 0, 1 and the roots in (0, 1) of lc_s(f),
f(t, 0), f(t, 1), Res_s(f, f_s) and Res_s(f, f_t). Over an open interval between two consecutive critical
parameters the s-roots of f(t, .) in (0, 1) are simple, keep their number and order, and satisfy
f_s != 0 and f_t != 0: each is a branch s(t), continuous and strictly monotone (ds/dt = -f_t/f_s has a fixed
sign, read at one rational probe). At a critical parameter tau every point of Z lies in the fiber
{tau} x S, S the roots in [0, 1] of f(tau, s) (of Res_t(m, f) when tau is irrational with minimal
polynomial m: a finite superset). A branch's limit at tau is the element of S in whose strip (between
rationals c separating the elements of S) it lies at a rational t' near tau, once exact root counting
(Descartes' rule) shows that no f(., c) vanishes between tau and t': no branch crosses a separator there.

Branches are joined at a fiber point reached by exactly one branch from each side, both running the same
way (then the joined curve is still strictly monotone); every other limit point ends its branches: there
a parametrisation turns back (f_s = 0 or f_t = 0 with a change of direction), branches cross, or Z meets
the boundary of the square. Each maximal joined branch is reported as an overlap: its ends are exact
algebraic numbers that correspond (a(t_lo) = b(s_lo), or b(s_hi) when reversed), and a restricted to the
t-range and b to the s-range are the same point set, matched by a strictly monotone continuous map. Every
zero of f in [0, 1]^2 lies on such a branch or on a fiber over a critical parameter (the breakpoints,
which :mod:`.resultants` uses). Nothing here uses a tolerance; where a step cannot be decided the factor is
reported as not analysed.
"""
from __future__ import annotations

from dataclasses import dataclass

from flint import arb, arb_poly, ctx, fmpq, fmpq_mpoly_ctx, fmpq_poly

from ..kernel.balls import float_down, float_up
from ..kernel.roots import (AlgebraicReal, sorted_unique, rational_between, real_roots_in_unit_interval, sign_variations)
from .result import Overlap

_CTX = fmpq_mpoly_ctx.get(("t", "s"), "lex")
_APPROACH = 64  # halvings of the distance from a critical parameter before its fiber counts as undecided


def _inner_up(x: arb) -> float:
    f = float(x.mid())
    return f if x.rad() == 0 and arb(f) == x else float_up(x)


def _inner_down(x: arb) -> float:
    f = float(x.mid())
    return f if x.rad() == 0 and arb(f) == x else float_down(x)


def _mpoly(p: fmpq_poly, var: int):
    g = _CTX.gen(var)
    out = _CTX.constant(0)
    for i, c in enumerate(p.coeffs()):
        if c != 0:
            out += fmpq(c) * g ** i
    return out


def _univariate(f, keep: int, fix: fmpq | None) -> fmpq_poly:
    """f as a polynomial in variable ``keep`` with the other variable set to ``fix`` (None: f must not depend on it)."""
    coeffs: dict[int, fmpq] = {}
    for exps, c in f.to_dict().items():
        e_keep, e_other = exps[keep], exps[1 - keep]
        v = fmpq(c) if fix is None else fmpq(c) * fix ** e_other
        coeffs[e_keep] = coeffs.get(e_keep, fmpq(0)) + v
    n = max(coeffs) if coeffs else 0
    return fmpq_poly([coeffs.get(i, fmpq(0)) for i in range(n + 1)])


def _leading(f, keep: int) -> fmpq_poly:
    other = 1 - keep
    deg = f.degrees()[other]
    coeffs: dict[int, fmpq] = {}
    for exps, c in f.to_dict().items():
        if exps[other] == deg:
            coeffs[exps[keep]] = fmpq(c)
    n = max(coeffs)
    return fmpq_poly([coeffs.get(i, fmpq(0)) for i in range(n + 1)])


class Undecided(Exception):
    """A step of the analysis could not be decided; the caller then claims nothing about the factor."""


def _roots01(p: fmpq_poly) -> list[AlgebraicReal]:
    """The distinct real roots of the nonzero p in [0, 1], exactly, in increasing order."""
    if p.is_zero():
        raise Undecided("a polynomial vanished identically")
    if p.degree() <= 0:
        return []
    return sorted_unique([r for r, _m in real_roots_in_unit_interval(p)])


def _sign_at(p: fmpq_poly, y: AlgebraicReal) -> int:
    """The exact sign of p(y)."""
    if y.exact is not None:
        v = p(y.exact)
        return (v > 0) - (v < 0)
    if (p % y.poly).is_zero():  # y.poly is irreducible (a factor over Q)
        return 0
    poly = arb_poly([arb(c) for c in p.coeffs()])
    bits = 64
    while bits <= 1 << 14:
        with ctx.workprec(bits + 30):
            v = poly(y.ball(bits))
        if v > 0:
            return 1
        if v < 0:
            return -1
        bits *= 2
    raise Undecided("sign not decided")


def _critical(f) -> list[AlgebraicReal]:
    """0, 1 and the critical parameters t in (0, 1) (see the module docstring), sorted."""
    ft = f.derivative("t")
    polys = [_leading(f, 0), _univariate(f, 0, fmpq(0)), _univariate(f, 0, fmpq(1)),
             _univariate(f.resultant(ft, "s"), 0, None)]
    if f.degrees()[1] >= 2:
        polys.append(_univariate(f.discriminant("s"), 0, None))
    xs = [AlgebraicReal.rational(0), AlgebraicReal.rational(1)]
    for p in polys:
        xs += _roots01(p)
    return sorted_unique(xs)


def _fiber(f, tau: AlgebraicReal) -> list[AlgebraicReal]:
    """A finite superset of the s in [0, 1] with f(tau, s) = 0, sorted."""
    if tau.exact is not None:
        return _roots01(_univariate(f, 1, tau.exact))
    return _roots01(_univariate(f.resultant(_mpoly(tau.poly, 0), "t"), 1, None))


@dataclass
class _Branch:
    """The k-th s-root of f(t, .) in (0, 1) over the i-th open interval between critical parameters."""

    i: int
    k: int
    up: bool  # s increases with t
    start: int = -1  # index in the fiber at the left critical parameter of the limit there
    end: int = -1  # same at the right one
    next: "_Branch | None" = None
    joined: bool = False  # some branch continues into this one


def _limits(f, tau: AlgebraicReal, fiber: list, t_far: fmpq, side: int, count: int) -> list[int]:
    """For the ``count`` branches over the interval on ``side`` (+1: right, -1: left) of tau, which holds
    the rational t_far: the index in ``fiber`` of each branch's limit at tau."""
    if count == 0:
        return []
    if not fiber:
        raise Undecided("branches without a limit point")
    seps = [rational_between(x, y) for x, y in zip(fiber, fiber[1:])]
    qs = [_univariate(f, 0, c) for c in seps]
    near = t_far
    for _ in range(_APPROACH):
        if tau.exact is not None:
            lo = hi = tau.exact
        else:
            while tau.exact is None and tau.hi - tau.lo > abs(near - (tau.hi if side > 0 else tau.lo)) / 4:
                tau.bisect()
            if tau.exact is not None:
                raise Undecided("an irrational critical parameter came out rational")
            lo, hi = tau.lo, tau.hi
        a, b = (lo, near) if side > 0 else (near, hi)
        if all(q(a) != 0 and q(b) != 0 and sign_variations(q, a, b) == 0 for q in qs):
            ys = _roots01(_univariate(f, 1, near))
            if len(ys) != count:
                raise Undecided("branch count changed inside an interval")
            return [sum(1 for c in seps if y.compare(c) > 0) for y in ys]
        near = (near + (hi if side > 0 else lo)) / 2
    raise Undecided("branches not separated near a critical parameter")


def branches(f) -> tuple[list[tuple], list[AlgebraicReal], list[AlgebraicReal]]:
    """The maximal monotone branches of the zero set of the irreducible f in [0, 1]^2, each as
    (t_lo, t_hi, s_start, s_end, up): exact ends, s_start at t_lo, ``up`` when s increases with t; with
    the critical parameters and the fiber points over them. Raises :class:`Undecided`."""
    taus = _critical(f)
    fibers = [_fiber(f, tau) for tau in taus]
    ft, fs = f.derivative("t"), f.derivative("s")
    rows: list[list[_Branch]] = []
    for i, (u, v) in enumerate(zip(taus, taus[1:])):
        m = rational_between(u, v)
        ys = _roots01(_univariate(f, 1, m))
        pt, ps = _univariate(ft, 1, m), _univariate(fs, 1, m)
        row = []
        for k, y in enumerate(ys):
            d = _sign_at(pt, y) * _sign_at(ps, y)
            if d == 0:
                raise Undecided("a probe lies on a critical point")
            row.append(_Branch(i, k, up=d < 0))
        for br, j in zip(row, _limits(f, u, fibers[i], m, +1, len(row))):
            br.start = j
        for br, j in zip(row, _limits(f, v, fibers[i + 1], m, -1, len(row))):
            br.end = j
        rows.append(row)
    for left, right in zip(rows, rows[1:]):
        for j in {br.end for br in left}:
            ls = [br for br in left if br.end == j]
            rs = [br for br in right if br.start == j]
            if len(ls) == 1 and len(rs) == 1 and ls[0].up == rs[0].up:
                ls[0].next = rs[0]
                rs[0].joined = True
    out = []
    for row in rows:
        for br in row:
            if br.joined:
                continue
            last = br
            while last.next is not None:
                last = last.next
            out.append((taus[br.i], taus[last.i + 1], fibers[br.i][br.start], fibers[last.i + 1][last.end],
                        br.up))
    return out, taus, [x for fib in fibers for x in fib]


@dataclass
class Coincidence:
    """What the exact common-factor analysis found.

    ``overlaps`` (the maximal monotone branches of the common factors, :class:`~.result.Overlap`) and
    ``rects`` (inner float parameter rectangles of the overlaps, safe to skip in the search); ``residual``:
    (g1/G, g2/G), G = gcd(g1, g2), whose common zeros are the solutions off the common factor; ``G``: the
    factors of G in both variables (None when there are none); ``t_breaks``, ``s_breaks``: the critical
    parameters of those factors and the fiber points over them. Every zero of G in [0, 1]^2 lies in the
    parameter rectangle of a reported overlap or in a product of a t-breakpoint and an s-breakpoint.
    ``complete`` is False when some factor could not be analysed (then nothing about its zeros is claimed)."""

    overlaps: list
    rects: list
    residual: tuple
    G: object
    t_breaks: list
    s_breaks: list
    complete: bool


def equations(pa, pb):
    """g1, g2 in Q[t, s] (see the module docstring)."""
    xa, ya, wa = (_mpoly(p, 0) for p in pa.exact)
    xb, yb, wb = (_mpoly(p, 1) for p in pb.exact)
    return xa * wb - xb * wa, ya * wb - yb * wa


def analyse(pa, pb) -> Coincidence:
    """Find the coincident stretches exactly (see :class:`Coincidence`)."""
    g1, g2 = equations(pa, pb)
    g = g1.gcd(g2)
    if g.is_constant():
        return Coincidence([], [], (g1, g2), None, [], [], True)
    both = [f for f, _ in g.factor()[1] if all(d > 0 for d in f.degrees())]
    overlaps, rects, t_breaks, s_breaks, complete = [], [], [], [], True
    G = None
    bits = ctx.prec
    for f in both:
        G = f if G is None else G * f
        try:
            found, taus, points = branches(f)
        except Undecided:
            complete = False
            continue
        t_breaks += [x.ball(bits) for x in taus]
        s_breaks += [x.ball(bits) for x in points]
        for t_lo, t_hi, s0, s1, up in found:
            tl, th, sa, sb = (x.ball(bits) for x in (t_lo, t_hi, s0, s1))
            sl, sh = (sa, sb) if up else (sb, sa)
            overlaps.append(Overlap(t=tl.union(th), s=sl.union(sh), t_range=(tl, th), s_range=(sl, sh),
                                    reversed=not up))
            rects.append((_inner_up(tl), _inner_down(th), _inner_up(sl), _inner_down(sh)))
    return Coincidence(overlaps, rects, (g1 / g, g2 / g), G, t_breaks, s_breaks, complete)
