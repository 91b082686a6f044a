"""Proof search in one case of a claim (the checker's state: a list of facts): the steps of
``proofs/CERTIFICATES.md`` found by linear programming, sums of squares, Bernstein subdivision, case
splits on disjunctions, denominators' signs and the lemmas a claim uses.

Nothing here is trusted: every proof goes through :mod:`certify.check` before it is written or believed.
"""
from __future__ import annotations

import itertools
import time
from fractions import Fraction

from ... import check as C
from . import lp
from .polys import degree, monomials_upto, pstr


class OutOfTime(Exception):
    pass


def atoms(facts):
    """``(inequalities, equalities)``: ``(index, poly, strict)`` and ``(index, poly)``."""
    ge, eq = [], []
    for i, f in enumerate(facts):
        if f[0] != "a":
            continue
        if f[2] == "=":
            eq.append((i, f[1]))
        else:
            ge.append((i, f[1], f[2] == ">"))
    return ge, eq


def trivial(facts):
    """A one-term contradiction: a false constant fact, or a strict fact that is identically 0."""
    for i, f in enumerate(facts):
        if f[0] == "or" and not f[1]:
            return {"cases": i, "each": []}
        if f[0] != "a":
            continue
        p, op = f[1], f[2]
        if any(m != () for m in p):
            continue
        c = p.get((), Fraction(0))
        if (op == ">" and c <= 0) or (op == ">=" and c < 0):
            return _neg_const(i, c)
        if op == "=" and c != 0:
            return {"psatz": [{"c": "1"}], "ideal": [[i, str(-1 / c)]]}
    return None


def _neg_const(i, c):
    """Fact ``c > 0`` with a constant ``c <= 0``, or ``c >= 0`` with ``c < 0``."""
    if c == 0:
        return {"psatz": [{"f": [[i, 1]]}]}
    return {"psatz": [{"f": [[i, 1]]}, {"c": str(-c)}]}


def psatz_proof(columns, sol):
    terms, ideal = [], {}
    for col, c in zip(columns, sol):
        if not c:
            continue
        kind, data = col.data
        if kind == "term":
            t = {"c": str(c)}
            if data:
                t["f"] = [[i, e] for i, e in data]
            terms.append(t)
        elif kind == "sq":
            terms.append({"c": str(c), **data})
        else:
            idx, mono = data
            ideal[idx] = C.padd(ideal.get(idx, {}), {mono: c})
    out = {"psatz": terms}
    if ideal:
        out["ideal"] = [[i, pstr(q)] for i, q in sorted(ideal.items()) if q]
    return out


def product(facts, factors):
    p = C.pconst(1)
    for i, e in factors:
        p = C.pmul(p, C.ppow(facts[i][1], e))
    return p


def lp_columns(facts, level, dmax=None):
    """Candidate columns: products of inequality facts and multiples of equality facts (see :func:`lp_close`)."""
    ge, eq = atoms(facts)
    degs = {i: degree(p) for i, p, _ in ge}
    deqs = {i: degree(p) for i, p in eq}
    top = max(list(degs.values()) + list(deqs.values()) + [1])
    dmax = dmax or (top if level <= 1 else top + (level - 1))
    cols, seen = [], set()

    def add(factors, strict):
        key = tuple(sorted(factors))
        if key in seen:
            return
        seen.add(key)
        p = product(facts, key)
        if not p:
            if strict:  # a strict fact that is 0: itself a contradiction
                cols.append(lp.Column({(): Fraction(1)}, True, True, ("term", key), 0.0))
            return
        cols.append(lp.Column(p, True, strict, ("term", key), 1.0 + len(key)))

    add((), True)
    for i, p, s in ge:
        add(((i, 1),), s)
    if level >= 2:
        for (i, p, s), (j, q, t) in itertools.combinations_with_replacement(ge, 2):
            if degs[i] + degs[j] <= dmax:
                add(((i, 1), (j, 1)) if i != j else ((i, 2),), s and t)
    if level >= 3:
        lin = [(i, p, s) for i, p, s in ge if degs[i] == 1]
        rest = [(i, p, s) for i, p, s in ge if degs[i] > 1]
        for k in range(2, dmax + 1):
            for combo in itertools.combinations_with_replacement(lin, k):
                fac = {}
                for i, _, _ in combo:
                    fac[i] = fac.get(i, 0) + 1
                strict = all(s for _, _, s in combo)
                add(tuple(fac.items()), strict)
                for j, q, s in rest:
                    if k + degs[j] <= dmax:
                        f2 = dict(fac)
                        f2[j] = f2.get(j, 0) + 1
                        add(tuple(f2.items()), strict and s)
            if len(cols) > 6000:
                break
    vs = sorted({v for f in facts if f[0] == "a" for m in f[1] for v, _ in m})
    for i, h in eq:
        for mono in monomials_upto(vs, max(0, dmax - deqs[i])):
            cols.append(lp.Column(C.pmul(h, {mono: Fraction(1)}), False, False, ("ideal", (i, mono))))
    return cols


def lp_close(facts, level, time_limit=5.0):
    cols = lp_columns(facts, level)
    sol = lp.solve(cols, time_limit)
    if sol is None or not lp.check_identity(cols, sol):
        return None
    return psatz_proof(cols, sol)


class Search:
    """Find a proof that a state is contradictory, within ``seconds`` of CPU time."""

    def __init__(self, seconds: float = 10.0, lemmas=None):
        self.deadline = time.process_time() + seconds
        self.lemmas = lemmas or {}

    def left(self):
        return self.deadline - time.process_time()

    def close(self, state, aux, depth=0):
        if self.left() <= 0:
            raise OutOfTime()
        facts = state.facts
        got = trivial(facts)
        if got:
            return got
        for level in (1, 2):
            got = lp_close(facts, level, min(5.0, max(0.05, self.left())))
            if got:
                return got
        got = sos_close(facts, min(20.0, max(0.05, self.left())))
        if got:
            return got
        ors = [i for i, f in enumerate(facts) if f[0] == "or"]
        if ors and depth < 12:
            i = ors[0]
            each = []
            for alt in facts[i][1]:
                sub = self.close(_without(state.extend(alt), i), aux, depth + 1)
                if sub is None:
                    return None
                each.append(sub)
            return {"cases": i, "each": each}
        for level in (3,):
            got = lp_close(facts, level, min(10.0, max(0.05, self.left())))
            if got:
                return got
        return None


def _without(state, i):
    """The state with disjunction ``i`` replaced by an always-true placeholder (indices unchanged)."""
    facts = list(state.facts)
    facts[i] = ("done",)
    s = C.State(facts, set(state.present))
    return s


def sos_close(facts, time_limit=20.0, max_basis=60):
    """A Positivstellensatz identity with a sum of squares and square-sum multiples of single facts."""
    from . import sdp
    from .polys import var_degrees

    ge, eq = atoms(facts)
    if not ge and not eq:
        return None
    allp = [p for _, p, _ in ge] + [p for _, p in eq]
    top = max(degree(p) for p in allp)
    top += top % 2
    vdeg: dict = {}
    for p in allp:
        for v, e in var_degrees(p).items():
            vdeg[v] = max(vdeg.get(v, 0), e)
    vs = sorted(vdeg)
    half = {v: (e + 1) // 2 for v, e in vdeg.items()}
    blocks = []
    for factors, g in [((), C.pconst(1))] + [(((i, 1),), p) for i, p, _ in ge if degree(p) < top]:
        d = (top - degree(g)) // 2
        basis = monomials_upto(vs, d, half)
        if 0 < len(basis) <= max_basis:
            blocks.append(sdp.Block(g, factors, basis))
    if not blocks:
        return None
    scalars = [lp.Column(C.pconst(1), True, True, ("term", ()))]
    for i, p, s in ge:
        scalars.append(lp.Column(p, True, s, ("term", ((i, 1),))))
    for i, h in eq:
        for mono in monomials_upto(vs, max(0, top - degree(h))):
            scalars.append(lp.Column(C.pmul(h, {mono: Fraction(1)}), False, False, ("ideal", (i, mono))))
    def zero_ok(z):  # every fact holds (non-strictly) at z and some strict scalar term vanishes there
        vals = {i: sdp._value(p, z) for i, p, _ in ge}
        if any(v < 0 for v in vals.values()) or any(sdp._value(h, z) != 0 for _, h in eq):
            return False
        return any(vals[i] == 0 for i, _, s in ge if s)

    got = sdp.solve(blocks, scalars, time_limit, zero_ok)
    if got is None:
        return None
    blocks, grams, sol = got
    proof = psatz_proof(scalars, sol)
    for blk, g in zip(blocks, grams):
        if any(any(r) for r in g):
            term = {"c": "1", "gram": {"basis": [pstr(m if isinstance(m, dict) else {m: Fraction(1)})
                                                 for m in blk.basis],
                                       "matrix": [[str(v) for v in r] for r in g]}}
            if blk.factors:
                term["f"] = [[i, e] for i, e in blk.factors]
            proof["psatz"].append(term)
    return proof
