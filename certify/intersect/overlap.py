"""Exact detection of coincident stretches (overlaps) of two rational curves.

With g1 = Xa(t) Wb(s) - Xb(s) Wa(t) and g2 = Ya(t) Wb(s) - Yb(s) Wa(t) (exact polynomials in Q[t, s]), the
solutions of a(t) = b(s) in [0, 1]^2 are the common zeros of g1 and g2. The curves can share infinitely many
points only when g1 and g2 have a common factor f(t, s) involving both variables (a gcd computed exactly by
FLINT; factors in one variable only vanish where a weight does, outside [0, 1]). The zero set of such a
factor in [0, 1]^2 is the parameter correspondence of the shared stretches (possibly just points: curves
touching along one algebraic curve).

Its projection on the t axis changes only where the zero curve of f meets s = 0 or s = 1 (roots of f(t, 0),
f(t, 1)), has a vertical tangent or a branch at infinity (roots of the discriminant and of the leading
coefficient of f in s), or at t = 0, 1. Between consecutive such breakpoints, f(t_m, s) is tested exactly at
one rational t_m: if it has a root s in (0, 1), the whole open sub-interval maps into b([0, 1]). So the zeros
of f in [0, 1]^2 lie over covered ranges (the overlaps) or at products of breakpoints (isolated touching
points), which :mod:`.resultants` uses. Nothing here uses a tolerance.
"""
from __future__ import annotations

from dataclasses import dataclass

from flint import arb, fmpq, fmpq_mpoly_ctx, fmpq_poly

from .result import Overlap
from .roots import unit_roots

_CTX = fmpq_mpoly_ctx.get(("t", "s"), "lex")


@dataclass(frozen=True)
class Range:
    """A covered parameter range: endpoints are balls (exact when rational); ``inner`` is a float
    interval inside the range (safe for discarding pieces)."""

    lo: arb
    hi: arb
    probes: tuple  # (t_m, roots of the other parameter at t_m, lo, hi of its elementary interval)

    @property
    def hull(self) -> arb:
        return self.lo.union(self.hi)

    def inner(self) -> tuple[float, float]:
        return _inner_up(self.lo), _inner_down(self.hi)


def _inner_up(x: arb) -> float:
    from .piece import up

    f = float(x.mid())
    return f if x.rad() == 0 and arb(f) == x else up(x)


def _inner_down(x: arb) -> float:
    from .piece import down

    f = float(x.mid())
    return f if x.rad() == 0 and arb(f) == x else down(x)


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
    """A root could not be placed relative to 0 or 1; the caller then claims no overlap."""


def _covered_ranges(f, var: int) -> tuple[list[Range], list[arb]]:
    """Maximal ranges of parameter ``var`` (0: t, 1: s) over which the zero set of f meets [0, 1] in the
    other parameter, and the breakpoints (balls, including 0 and 1). A zero of f in [0, 1]^2 whose ``var``
    coordinate is not a breakpoint lies over the interior of a covered range."""
    other = 1 - var
    polys = [_univariate(f, var, fmpq(0)), _univariate(f, var, fmpq(1)), _leading(f, var)]
    if f.degrees()[other] >= 2:
        polys.append(_univariate(f.discriminant(_CTX.names()[other]), var, None))
    points = [(arb(0), fmpq(0)), (arb(1), fmpq(1))]
    for p in polys:
        if p.is_zero():
            raise Undecided("degenerate correspondence")
        rs, undecided = unit_roots(p, open_interval=True)
        if undecided:
            raise Undecided("root next to 0 or 1")
        points += rs
    points.sort(key=lambda r: float(r[0].mid()))
    merged = [points[0]]
    for r in points[1:]:
        last = merged[-1]
        if last[1] is not None and r[1] is not None and last[1] == r[1]:
            continue
        if last[0].overlaps(r[0]):
            if last[1] is not None and r[1] is not None:
                merged.append(r)
                continue
            merged[-1] = (last[0].union(r[0]), None)  # not separated: one wider breakpoint
            continue
        merged.append(r)
    out: list[Range] = []
    for (lo, _), (hi, _) in zip(merged, merged[1:]):
        m = _between(lo, hi)
        if m is None:
            raise Undecided("breakpoints not separated")
        roots, undecided = unit_roots(_univariate(f, other, m), open_interval=True)
        if undecided:
            raise Undecided("root next to 0 or 1")
        if not roots:
            continue
        probe = (m, tuple(r[0] for r in roots), lo, hi)
        if out and out[-1].hi is lo:  # adjacent to the previous covered range: one range
            prev = out[-1]
            out[-1] = Range(prev.lo, hi, prev.probes + (probe,))
        else:
            out.append(Range(lo, hi, (probe,)))
    return out, [b for b, _ in merged]


def _between(lo: arb, hi: arb) -> fmpq | None:
    """A rational strictly between the balls lo < hi."""
    a, b = lo.upper(), hi.lower()
    if not a < b:
        return None
    m = (a + b) / 2
    q = _to_fmpq(m.mid())
    if a < q and q < b:
        return q
    return None


def _to_fmpq(x: arb) -> fmpq:
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return fmpq(man * 2 ** exp) if exp >= 0 else fmpq(man, 2 ** -exp)


@dataclass
class Coincidence:
    """What the exact common-factor analysis found.

    ``overlaps`` and ``rects`` (inner float parameter rectangles of the overlaps, safe to skip in the search);
    ``residual``: (g1/G, g2/G), G = gcd(g1, g2), whose common zeros are the solutions off the common factor;
    ``G``: the factors of G in both variables (None when there are none); ``t_breaks``, ``s_breaks``: the
    breakpoints of all those factors. Every zero of G in [0, 1]^2 lies in the parameter rectangle of a
    reported overlap or in a product of a t-breakpoint and an s-breakpoint. ``complete`` is False when some
    factor could not be analysed (then nothing about its zeros is claimed)."""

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
    for f in both:
        G = f if G is None else G * f
        try:
            tr, bt = _covered_ranges(f, 0)
            sr, bs = _covered_ranges(f, 1)
        except Undecided:
            complete = False
            continue
        t_breaks += bt
        s_breaks += bs
        # one overlap per connected stretch (issue 9, item 5: a curve that doubles back covers a range
        # more than once; the hull of the passes is not an overlap). Branch pieces: the roots of a probe
        # of an elementary interval (between breakpoints no branch turns back across the probed
        # variable, so each root is one branch, a graph over the whole interval). An interval with a
        # single root holds one branch: every branch piece of the other variable whose root lies in
        # that interval is the same stretch. Stretches are the classes of that relation.
        tp = [(lo, hi, zs) for r in tr for _, zs, lo, hi in r.probes]
        sp = [(lo, hi, zs) for r in sr for _, zs, lo, hi in r.probes]
        nodes = [("t", k, i) for k, (_, _, zs) in enumerate(tp) for i in range(len(zs))]
        nodes += [("s", k, i) for k, (_, _, zs) in enumerate(sp) for i in range(len(zs))]
        parent = {v: v for v in nodes}

        def find(v):
            while parent[v] != v:
                parent[v] = parent[parent[v]]
                v = parent[v]
            return v

        for mine, other, tag, otag in ((tp, sp, "t", "s"), (sp, tp, "s", "t")):
            for k, (lo, hi, zs) in enumerate(mine):
                if len(zs) != 1:
                    continue
                span = lo.union(hi)
                for k2, (_, _, zs2) in enumerate(other):
                    for i2, z in enumerate(zs2):
                        if span.contains(z):
                            parent[find((otag, k2, i2))] = find((tag, k, 0))
        groups: dict = {}
        for v in nodes:
            groups.setdefault(find(v), []).append(v)
        for members in groups.values():
            ts = sorted({k for tag, k, _ in members if tag == "t"})
            ss = sorted({k for tag, k, _ in members if tag == "s"})
            if not ts or not ss:
                complete = False  # a branch not tied to the other variable: claim nothing about it
                continue
            t_lo = min((tp[k][0] for k in ts), key=lambda x: float(x.mid()))
            t_hi = max((tp[k][1] for k in ts), key=lambda x: float(x.mid()))
            s_lo = min((sp[k][0] for k in ss), key=lambda x: float(x.mid()))
            s_hi = max((sp[k][1] for k in ss), key=lambda x: float(x.mid()))
            overlaps.append(Overlap(t=t_lo.union(t_hi), s=s_lo.union(s_hi), t_range=(t_lo, t_hi),
                                    s_range=(s_lo, s_hi)))
            for k in ts:
                for k2 in ss:
                    rects.append((_inner_up(tp[k][0]), _inner_down(tp[k][1]), _inner_up(sp[k2][0]),
                                  _inner_down(sp[k2][1])))
    return Coincidence(overlaps, rects, (g1 / g, g2 / g), G, t_breaks, s_breaks, complete)
