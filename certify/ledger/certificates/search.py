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
from ...check import canon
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


def handelman(facts, targets, linear, elevate=1, limit=6000, mult=()):
    """LP columns: each target fact (index) alone, the constant 1, and products of the linear facts times
    1, one or two of the ``mult`` facts, up to the targets' degree (+ ``elevate``), each variable's degree
    at most its degree in the targets + ``elevate``."""
    from .polys import var_degrees

    cols, seen = [], set()
    tdeg = max(degree(facts[i][1]) for i in targets) + elevate
    vdeg: dict = {}
    for i in targets:
        for v, e in var_degrees(facts[i][1]).items():
            vdeg[v] = max(vdeg.get(v, 0), e + elevate)
    for i in targets:
        cols.append(lp.Column(facts[i][1], True, facts[i][2] == ">", ("term", ((i, 1),))))
    lin = [i for i in linear if facts[i][0] == "a" and facts[i][2] != "="]
    mult = [i for i in mult if facts[i][0] == "a" and facts[i][2] != "=" and i not in targets]
    bases = [((), {}, 0)]
    for i in mult:
        bases.append((((i, 1),), var_degrees(facts[i][1]), degree(facts[i][1])))
    for i, j in itertools.combinations_with_replacement(mult, 2):
        vd = var_degrees(C.pmul(facts[i][1], facts[j][1]))
        bases.append(((((i, 2),) if i == j else ((i, 1), (j, 1))), vd, degree(facts[i][1]) + degree(facts[j][1])))
    bases = [b for b in bases if b[2] <= tdeg and all(e <= vdeg.get(v, 0) for v, e in b[1].items())]
    lvars = {i: var_degrees(facts[i][1]) for i in lin}
    monos = [((), {})]
    frontier = [((), {})]
    for _ in range(tdeg):
        nxt = []
        for fac, vd in frontier:
            last = fac[-1] if fac else -1
            for i in lin:
                if i < last:
                    continue
                nv = dict(vd)
                if all((nv.__setitem__(v, nv.get(v, 0) + e) or nv[v] <= vdeg.get(v, 0)) for v, e in lvars[i].items()):
                    nxt.append((fac + (i,), nv))
        monos.extend(nxt)
        frontier = nxt
        if len(monos) > limit:
            break
    for base, bvd, bdeg in bases:
        for fac, vd in monos:
            if bdeg + len(fac) > tdeg or any(vd.get(v, 0) + e > vdeg.get(v, 0) for v, e in bvd.items()):
                continue
            counts = dict(base)
            for i in fac:
                counts[i] = counts.get(i, 0) + 1
            fs = tuple(sorted(counts.items()))
            if fs in seen:
                continue
            seen.add(fs)
            strict = all(facts[i][2] == ">" for i, _ in fs)
            cols.append(lp.Column(product(facts, fs), True, strict, ("term", fs)))
            if len(cols) > limit:
                return cols
    return cols


def lp_try(cols, seconds):
    sol = lp.solve(cols, seconds)
    if sol is None or not lp.check_identity(cols, sol):
        return None
    return psatz_proof(cols, sol)


def nest(cuts, final):
    """``cuts``: [(poly text, op, proof of it)] applied in order before ``final``."""
    for q, op, by in reversed(cuts):
        final = {"cut": [q, op], "by": by, "then": final}
    return final


class Search:
    """Find a proof that a state is contradictory, within ``seconds`` of CPU time."""

    def __init__(self, seconds: float = 10.0, lemmas=None, sos=True):
        self.deadline = time.process_time() + seconds
        self.lemmas = lemmas or {}
        self.sos = sos

    def left(self):
        return self.deadline - time.process_time()

    def tick(self):
        if self.left() <= 0:
            raise OutOfTime()

    def prove_case(self, aux, state, lemmas):
        """A proof of one case: directly, else after using (in order) every lemma whose hypothesis is proved."""
        got = self.close(state, aux)
        if got is not None or not lemmas:
            return got
        steps, cur = [], state
        for lid, (hyp, form) in lemmas.items():
            by, then = C.lemma_states(cur, aux, hyp, form)
            p = self.close(by, aux)
            if p is not None:
                steps.append((lid, p))
                cur = then
        if not steps:
            return None
        final = self.close(cur, aux)
        if final is None:
            return None
        for lid, p in reversed(steps):
            final = {"lemma": lid, "by": p, "then": final}
        return final

    # -- signs of denominators -----------------------------------------------------------------------------
    def sign_of(self, state, poly, active):
        """A proof that ``poly > 0`` (``(1, proof)``) or ``< 0`` (``(-1, proof)``) in ``state``, or None."""
        lin = [i for i in active if state.facts[i][0] == "a" and degree(state.facts[i][1]) <= 1]
        for sign in (1, -1):
            p = C.pscale(poly, sign)
            s2 = state.extend([("a", C.pscale(p, -1), ">=")])
            k = len(s2.facts) - 1
            cols = handelman(s2.facts, [k], lin, 1)
            got = trivial([s2.facts[k]]) or lp_try(cols, min(5.0, max(0.1, self.left())))
            if got is None and self.sos and degree(poly) <= 6:
                view = [s2.facts[i] if i in set(lin) | {k} else ("done",) for i in range(len(s2.facts))]
                got = sos_close(view, min(10.0, max(0.1, self.left())), extra=cols, multipliers=False)
            if got is not None:
                return sign, got
            self.tick()
        return None

    def normalize(self, state, active):
        """Cut the sign of every denominator factor that can be proved, then each atom with numerator only.
        Returns ``(cuts, state, active)``: the atoms replaced are no longer active."""
        facts = state.facts
        factors = {}
        for i in active:
            f = facts[i]
            if f[0] == "a" and len(f) > 3 and f[2] != "=":
                for g, e in f[3][2].items():
                    if e % 2:
                        factors.setdefault(g, None)
        cuts, cur, act = [], state, set(active)
        signs = {}
        for g in factors:
            got = self.sign_of(cur, dict(g), act)
            if got is None:
                continue
            sign, proof = got
            q = C.pscale(dict(g), sign)
            cuts.append((pstr(q), ">", proof))
            cur = cur.extend([("a", q, ">")])
            signs[g] = (sign, len(cur.facts) - 1)
            act.add(len(cur.facts) - 1)
        for i in sorted(active):
            f = facts[i]
            if f[0] != "a" or len(f) <= 3:
                continue
            k, n, fac = f[3]
            odd = [g for g, e in fac.items() if e % 2]
            if k == "Ne" and (fac or any(canon(n) == g for g in signs)):
                act.discard(i)  # D != 0 of a denominator whose sign is proved (or of a quotient)
                continue
            if k in ("Eq", "Ne") or not odd or not all(g in signs for g in odd):
                continue
            sigma = 1
            for g in odd:
                sigma *= signs[g][0]
            red = C.pscale(n, sigma * (1 if k in (">=", ">") else -1))
            op = ">=" if k in (">=", "<=") else ">"
            neg_idx = len(cur.facts)  # the cut's negation in its by-branch
            pos = [[signs[g][1], 1] for g in odd]
            by = {"psatz": [{"f": [[i, 1]]}, {"f": [[neg_idx, 1]] + pos}]}
            cuts.append((pstr(red), op, by))
            cur = cur.extend([("a", red, op)])
            act.discard(i)
            act.add(len(cur.facts) - 1)
        return cuts, cur, act

    def close(self, state, aux, depth=0, active=None, normalized=False):
        self.tick()
        facts = state.facts
        got = trivial(facts)
        if got:
            return got
        if active is None:
            active = {i for i, f in enumerate(facts) if f[0] == "a"}
        if not normalized:
            cuts, state, active = self.normalize(state, active)
            got = self.close(state, aux, depth, active, True)
            return None if got is None else nest(cuts, got)
        view = [f if i in active else ("done",) for i, f in enumerate(facts)]
        for level in (1, 2):
            got = lp_close(view, level, min(5.0, max(0.05, self.left())))
            if got:
                return got
        self.tick()
        lin = [i for i in active if facts[i][0] == "a" and degree(facts[i][1]) <= 1]
        nonlin = [i for i in active if facts[i][0] == "a" and facts[i][2] != "=" and degree(facts[i][1]) > 1]
        goals = [i for i in nonlin if len(facts[i]) <= 3 or facts[i][3][0] != "Ne"] or nonlin
        goal = max(goals, key=lambda i: (degree(facts[i][1]), i)) if goals else None
        for elevate in (0, 1, 2):
            if goal is not None:
                cols = handelman(view, [goal], lin, elevate, mult=[i for i in nonlin if i != goal])
                got = lp_try(cols, min(8.0, max(0.05, self.left())))
                if got:
                    return got
            self.tick()
        if self.sos:
            cols = handelman(view, [goal], lin, 0, mult=[i for i in nonlin if i != goal]) if goal is not None else None
            got = sos_close(view, min(20.0, max(0.05, self.left())), extra=cols)
            if got:
                return got
        ors = [i for i, f in enumerate(facts) if f[0] == "or"]
        if ors and depth < 12:
            i = ors[0]
            each = []
            for alt in facts[i][1]:
                base = _without(state, i)
                ext = base.extend(alt)
                new = set(active) | set(range(len(base.facts), len(ext.facts)))
                sub = self.close(ext, aux, depth + 1, {j for j in new if ext.facts[j][0] == "a"}, False)
                if sub is None:
                    return None
                each.append(sub)
            return {"cases": i, "each": each}
        return None


def _without(state, i):
    """The state with disjunction ``i`` replaced by an always-true placeholder (indices unchanged)."""
    facts = list(state.facts)
    facts[i] = ("done",)
    s = C.State(facts, set(state.present))
    return s


def sos_close(facts, time_limit=20.0, max_basis=60, extra=None, multipliers=True):
    """A Positivstellensatz identity with a sum of squares, square-sum multiples of single facts (when
    ``multipliers``), nonnegative multiples of single facts and of the ``extra`` LP columns (e.g. Handelman
    products), and ideal multiples."""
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
    mults = [(((i, 1),), p) for i, p, _ in ge if degree(p) < top] if multipliers else []
    for factors, g in [((), C.pconst(1))] + mults:
        d = (top - degree(g)) // 2
        basis = monomials_upto(vs, d, half)
        if 0 < len(basis) <= max_basis:
            blocks.append(sdp.Block(g, factors, basis))
    if not blocks:
        return None
    scalars = [lp.Column(C.pconst(1), True, True, ("term", ()))]
    for i, p, s in ge:
        scalars.append(lp.Column(p, True, s, ("term", ((i, 1),))))
    seen = {c.data for c in scalars}
    for col in extra or []:
        if col.data not in seen:
            seen.add(col.data)
            scalars.append(col)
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
