"""Polynomials of the checker (``{monomial: Fraction}``, see :mod:`certify.check`) as text and as matrices."""
from __future__ import annotations

from fractions import Fraction

from .... import check as C


def pstr(p: dict) -> str:
    """The polynomial as a text of the formula language (read back exactly by the checker)."""
    if not p:
        return "0"
    out = []
    for m, c in sorted(p.items(), key=lambda mc: (-sum(e for _, e in mc[0]), mc[0])):
        mono = "*".join(v if e == 1 else f"{v}**{e}" for v, e in m)
        a = abs(c)
        coef = str(a) if a != 1 or not mono else ""
        body = (coef + ("*" if coef and mono else "") + mono) or "1"
        out.append(("- " if c < 0 else "+ ") + body)
    text = " ".join(out)
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def canon(p: dict) -> tuple:
    """The primitive part of ``p`` (coprime integers, first term positive; ``()`` for 0): equal for
    polynomials that differ by a non-zero constant factor."""
    return C.primitive(p)[1] if p else ()


def degree(p: dict) -> int:
    return max((sum(e for _, e in m) for m in p), default=0)


def var_degrees(p: dict) -> dict:
    out: dict = {}
    for m in p:
        for v, e in m:
            out[v] = max(out.get(v, 0), e)
    return out


def monomials_upto(vars_: list[str], deg: int, bounds: dict | None = None) -> list[tuple]:
    """All monomials in ``vars_`` of total degree <= ``deg`` (each variable's degree <= ``bounds[v]``)."""
    out = [()]
    for v in vars_:
        cap = deg if bounds is None else min(deg, bounds.get(v, deg))
        new = []
        for m in out:
            d = sum(e for _, e in m)
            for e in range(0, min(cap, deg - d) + 1):
                new.append(m + ((v, e),) if e else m)
        out = new
    return [tuple(sorted(m)) for m in out]


def mono_poly(m: tuple) -> dict:
    return {m: Fraction(1)}


def is_zero(p: dict) -> bool:
    return not p


__all__ = ["pstr", "degree", "var_degrees", "monomials_upto", "mono_poly", "is_zero", "C"]


def group_degrees(p: dict, group) -> set:
    """The degrees of ``p``'s terms in the variables of ``group`` (one value: ``p`` is homogeneous in them)."""
    return {sum(e for v, e in m if v in group) for m in p}


def homogeneous_group(polys: list, within=None) -> frozenset:
    """The largest set of variables (of ``within``, default all; at most 10 of them are tried) in which
    every polynomial is homogeneous and some has a positive degree, or the empty set."""
    import itertools

    vs = sorted(within if within is not None else set().union(*(C.pvars(p) for p in polys)))
    if len(vs) > 10:
        return frozenset()
    polys = sorted(polys, key=len)  # small ones reject a set first
    for k in range(len(vs), 0, -1):
        for group in itertools.combinations(vs, k):
            g = set(group)
            if all(len(group_degrees(p, g)) <= 1 for p in polys) and any(group_degrees(p, g) != {0} for p in polys):
                return frozenset(g)
    return frozenset()


def fact_counts(indices) -> tuple:
    """``((index, exponent), ...)`` of a multiset of fact indices."""
    out: dict = {}
    for i in indices:
        out[i] = out.get(i, 0) + 1
    return tuple(sorted(out.items()))


def linear_products(lin, facts, dmax: int, caps: dict, limit: int) -> list:
    """Products of the linear facts ``lin`` (indices, each product a sorted multiset) of total degree <= ``dmax``
    and each variable's degree <= ``caps``: ``[(factors, variable degrees, polynomial)]``, the empty product
    first; grown degree by degree, stopping after the degree at which more than ``limit`` are made."""
    out = [((), {}, C.pconst(1))]
    frontier = list(out)
    lv = {i: var_degrees(facts[i][1]) for i in lin}
    for _ in range(dmax):
        nxt = []
        for fac, vd, poly in frontier:
            last = fac[-1] if fac else -1
            for i in lin:
                if i < last:
                    continue
                nv = dict(vd)
                for v, e in lv[i].items():
                    nv[v] = nv.get(v, 0) + e
                if all(nv[v] <= caps.get(v, 0) for v in lv[i]):
                    nxt.append((fac + (i,), nv, C.pmul(poly, facts[i][1])))
        out.extend(nxt)
        frontier = nxt
        if len(out) > limit:
            break
    return out


def variable_sign_facts(facts, active) -> dict:
    """``{x: [(index, strict), ...]}``: the active facts ``c*x >= 0`` or ``c*x > 0`` (``c > 0``, ``x`` a variable),
    in index order."""
    out: dict = {}
    for i in sorted(active):
        f = facts[i]
        if f[0] == "a" and f[2] in (">=", ">") and len(f[1]) == 1:
            (m, c), = f[1].items()
            if len(m) == 1 and m[0][1] == 1 and c > 0:
                out.setdefault(m[0][0], []).append((i, f[2] == ">"))
    return out
