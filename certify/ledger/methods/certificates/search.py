"""Proof search in one case of a claim (the checker's state: a list of facts): the steps of
``proofs/CERTIFICATES.md`` found by linear programming, sums of squares, Bernstein subdivision, case
splits on disjunctions, denominators' signs and the lemmas a claim uses.

Nothing here is trusted: every proof goes through :mod:`certify.check` before it is written or believed.
"""
from __future__ import annotations

import itertools
import time
from fractions import Fraction

from .... import check as C
from . import lp
from .auxsign import positive_roots
from .binomial import binomial_close
from .chain import chain_close
from .lp import psatz_proof
from .polys import (canon, degree, fact_counts, group_degrees, homogeneous_group, linear_products, monomials_upto,
                    pstr)
from .squares import square_lp_close


class OutOfTime(Exception):
    pass


LEMMA_SHARE = 0.6  # of a case's time left, for the proof by the claim's lemmas before the direct search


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


def product(facts, factors):
    p = C.pconst(1)
    for i, e in factors:
        p = C.pmul(p, C.ppow(facts[i][1], e))
    return p


class OverBudget(Exception):
    """Building the columns of one LP took its whole CPU budget."""


def lp_columns(facts, level, dmax=None, deadline=None):
    """Candidate columns: products of inequality facts and multiples of equality facts (see :func:`lp_close`);
    :class:`OverBudget` once ``deadline`` (CPU seconds, ``time.process_time``) passes while building them."""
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
        if deadline is not None and time.process_time() > deadline:
            raise OverBudget()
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
            if deadline is not None and time.process_time() > deadline:
                raise OverBudget()
            cols.append(lp.Column(C.pmul(h, {mono: Fraction(1)}), False, False, ("ideal", (i, mono))))
    return cols


def lp_close(facts, level, time_limit=5.0):
    t0 = time.process_time()
    try:  # the columns' products count against the same CPU budget as the LP
        cols = lp_columns(facts, level, deadline=t0 + time_limit)
    except OverBudget:
        return None
    sol = lp.solve(cols, max(0.05, time_limit - (time.process_time() - t0)))
    if sol is None or not lp.check_identity(cols, sol):
        return None
    return psatz_proof(cols, sol)


def handelman(facts, targets, linear, elevate=1, limit=2500, mult=(), depth=2):
    """LP columns: each target fact (index) alone, the constant 1, and products of the linear facts times
    1 or products of up to ``depth`` of the ``mult`` facts, up to the targets' degree (+ ``elevate``), each
    variable's degree at most its degree in the targets + ``elevate``."""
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
    bases = [((), {}, 0, C.pconst(1))]
    for i in mult:
        bases.append((((i, 1),), var_degrees(facts[i][1]), degree(facts[i][1]), facts[i][1]))
    for k in range(2, depth + 1):
        for combo in itertools.combinations_with_replacement(mult, k):
            pij = product(facts, fact_counts(combo))
            bases.append((fact_counts(combo), var_degrees(pij), degree(pij), pij))
    bases = [b for b in bases if b[2] <= tdeg and all(e <= vdeg.get(v, 0) for v, e in b[1].items())]
    monos = linear_products(lin, facts, tdeg, vdeg, limit)
    for base, bvd, bdeg, bpoly in bases:
        for fac, vd, poly in monos:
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
            cols.append(lp.Column(poly if not base else C.pmul(bpoly, poly), True, strict, ("term", fs)))
            if len(cols) > limit:
                return cols
    return cols


def lp_try(cols, seconds):
    sol = lp.solve(cols, seconds)
    if sol is None or not lp.check_identity(cols, sol):
        return None
    return psatz_proof(cols, sol)


def quick_close(facts, left):
    """A false constant fact, or a combination of single facts: nonnegative multiples of the inequalities and
    of 1, constant multiples of the equalities (a small LP, at most 2 s)."""
    got = trivial(facts)
    if got is not None:
        return got
    ge, eq = atoms(facts)
    cols = [lp.Column(C.pconst(1), True, True, ("term", ()))]
    cols += [lp.Column(p, True, s, ("term", ((i, 1),))) for i, p, s in ge]
    cols += [lp.Column(h, False, False, ("ideal", (i, ()))) for i, h in eq]
    return lp_try(cols, min(2.0, max(0.05, left)))


def nest(cuts, final):
    """``cuts``: [(poly text, op, proof of it)] applied in order before ``final``."""
    for q, op, by in reversed(cuts):
        final = {"cut": [q, op], "by": by, "then": final}
    return final


def distinct_linear(facts, active):
    """The active facts of degree <= 1, one per polynomial up to a positive factor and relation (the first):
    a lemma's instantiation repeats the claim's domain, and repeated facts only enlarge the LP columns
    (past their cap) and change the key of the sign cache."""
    out, seen = [], set()
    for i in sorted(active):
        f = facts[i]
        if f[0] == "a" and degree(f[1]) <= 1:
            c, q = C.primitive(f[1]) if f[1] else (Fraction(1), ())
            key = (q, c > 0, f[2])
            if key not in seen:
                seen.add(key)
                out.append(i)
    return out


def sign_key(facts, poly, lin):
    """What a proof of :meth:`Search.sign_of` depends on: the polynomial and the linear facts by index (its
    only other fact is the negated sign, the state's next one)."""
    return (tuple(sorted(poly.items())),
            tuple((i, tuple(sorted(facts[i][1].items())), facts[i][2]) for i in sorted(lin)))


class Search:
    """Find a proof that a state is contradictory, within ``seconds`` of CPU time."""

    def __init__(self, seconds: float = 10.0, lemmas=None, sos=True):
        self.deadline = time.process_time() + seconds
        self.lemmas = lemmas or {}
        self.sos = sos
        self.equal_tried: set = set()
        self.signs: dict = {}  # sign_of's answers by the denominator and the linear facts it may use
        self.bern_failed: set = set()  # (fact, box) pairs Bernstein subdivision could not refute

    def left(self):
        return self.deadline - time.process_time()

    def tick(self):
        if self.left() <= 0:
            raise OutOfTime()

    def within(self, seconds, fn, *args):
        """``fn(*args)`` with at most ``seconds`` of the budget: None if that share runs out (the search goes
        on with the rest; :class:`OutOfTime` still ends it once the whole budget is spent)."""
        outer = self.deadline
        self.deadline = min(outer, time.process_time() + seconds)
        try:
            return fn(*args)
        except OutOfTime:
            if time.process_time() >= outer:
                raise
            return None
        finally:
            self.deadline = outer

    def prove_case(self, aux, state, lemmas):
        """A proof of one case: by its lemmas first (at most ``LEMMA_SHARE`` of the time left: a chain of
        lemmas is what such a claim is written for, and the direct search may eat the whole budget), else
        directly."""
        self.equal_tried = set()
        if lemmas:
            got = self.within(LEMMA_SHARE * self.left(), self.by_lemmas, aux, state, lemmas)
            if got is not None:
                return got
            self.equal_tried = set()
        return self.close(state, aux)

    def by_lemmas(self, aux, state, lemmas):
        """Use (in order) every lemma whose hypothesis is proved, then refute the state with their formulas.
        Each hypothesis gets a share of the time (they are usually the claim's own facts)."""
        steps, cur = [], state
        for k, (lid, (hyp, form)) in enumerate(lemmas.items()):
            by, then = C.lemma_states(cur, aux, hyp, form)
            p = self.within(self.left() / (2 * (len(lemmas) - k)), self.hypothesis, by, aux)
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

    def hypothesis(self, state, aux):
        """Refute a lemma's ``by`` state, whose last fact is the negated hypothesis: a disjunction of the
        negated items, split first (the full search splits disjunctions last, after its costly tactics on the
        other facts).  An alternative is mostly the negation of one of the claim's own facts: a nonnegative
        combination of single facts (an LP of level 1) refutes it; the full search takes the others."""
        i = len(state.facts) - 1
        if state.facts[i][0] != "or":
            return quick_close(state.facts, self.left()) or self.quick_normalized(state) or self.close(state, aux)
        each = []
        for alt in state.facts[i][1]:
            ext = _without(state, i).extend(alt)
            got = quick_close(ext.facts, self.left()) or self.quick_normalized(ext) or self.close(ext, aux)
            if got is None:
                return None
            each.append(got)
        return {"cases": i, "each": each}

    def quick_normalized(self, state):
        """:func:`quick_close` after the denominators' signs are cut (e.g. ``D = 0`` against ``D > 0``)."""
        cuts, st, act = self.normalize(state, {i for i, f in enumerate(state.facts) if f[0] == "a"})
        if not cuts:
            return None
        got = quick_close([f if i in act else ("done",) for i, f in enumerate(st.facts)], self.left())
        return None if got is None else nest(cuts, got)

    # -- signs of denominators -----------------------------------------------------------------------------
    def sign_of(self, state, poly, active):
        """A proof that ``poly > 0`` (``(1, proof)``) or ``< 0`` (``(-1, proof)``) in ``state``, or None."""
        lin = distinct_linear(state.facts, active)
        key = sign_key(state.facts, poly, lin)
        if key in self.signs:  # the same question in another state with the same linear facts
            hit = self.signs[key]
            return None if hit is None else (hit[0], _reindex(hit[1], hit[2], len(state.facts)))
        got = self._sign_of(state, poly, lin)
        self.signs[key] = None if got is None else (got[0], got[1], len(state.facts))
        return got

    def _sign_of(self, state, poly, lin):
        """The facts in the polynomial's variables first (a small LP / SDP), then all linear facts."""
        vs = C.pvars(poly)
        own = [i for i in lin if C.pvars(state.facts[i][1]) <= vs]
        for facts in ([own, lin] if own and len(own) < len(lin) else [lin]):
            got = self._sign_with(state, poly, facts)
            if got is not None:
                return got
        return None

    def _sign_with(self, state, poly, lin):
        for sign in (1, -1):
            p = C.pscale(poly, sign)
            s2 = state.extend([("a", C.pscale(p, -1), ">=")])
            k = len(s2.facts) - 1
            cols = handelman(s2.facts, [k], lin, 1)
            got = trivial([s2.facts[k]]) or lp_try(cols, min(5.0, max(0.1, self.left())))
            box = box_linear(s2.facts, lin)
            for elevate in (2, 3, 4) if box and got is None else ():  # Polya: the box's sides, deeper
                other = [i for i in lin if i not in box]
                got = lp_try(handelman(s2.facts, [k], box, elevate, mult=other), min(2.0, max(0.1, self.left())))
                if got is not None:
                    break
            if got is None and self.sos and degree(poly) <= 6:
                view = [s2.facts[i] if i in set(lin) | {k} else ("done",) for i in range(len(s2.facts))]
                for products in (0, None):  # one square sum first: multiplied ones may only be 0 (singular)
                    got = sos_close(view, min(10.0, max(0.1, self.left())), extra=cols, multipliers=False,
                                    products=products)
                    if got is not None:
                        break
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
        for q, op, by in positive_roots(state, act, [dict(g) for g in factors], lp_close):  # r > 0 first
            cuts.append((q, op, by))
            cur = cur.extend([("a", C.poly(q), op)])
            act.add(len(cur.facts) - 1)
        signs, squares = {}, {}
        for D in root_denominators(cur.facts, act):  # D > 0 makes r = sqrt(N/c)/D a root of root_facts
            got = self.sign_of(cur, D, act)
            if got is None:
                continue
            sign, proof = got
            q = C.pscale(D, sign)
            cuts.append((pstr(q), ">", proof))
            cur = cur.extend([("a", q, ">")])
            act.add(len(cur.facts) - 1)
            squares[canon(C.pmul(D, D))] = (q, len(cur.facts) - 1)
        for g in factors:
            got = _square_sign(cur, dict(g), squares) or self.sign_of(cur, dict(g), act)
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
            if k == "Ne" and n and any(canon(n) == g for g in signs):
                act.discard(i)  # D != 0 of a denominator whose sign is proved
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
        eq_cuts = equalities_from_opposites(facts, active)
        if eq_cuts:
            st = state
            for q, op, by in eq_cuts:
                st = st.extend([("a", C.poly(q), "=")])
            new = set(active) | set(range(len(facts), len(st.facts)))
            got = self.close(st, aux, depth, new, True)
            return None if got is None else nest(eq_cuts, got)
        view = [f if i in active else ("done",) for i, f in enumerate(facts)]
        got = chain_close(facts, active, min(2.0, max(0.05, self.left())), pairs=0)  # h <= A, A <= B, h > B
        if got:
            return got
        got = factor_close(facts, active) or bernstein_close(facts, active, deadline=self.deadline, failed=self.bern_failed)
        if got:
            return got
        if depth < 4:
            got = self.factor_split(state, aux, active, depth)
            if got:
                return got
        for i in sorted(active, reverse=True):  # e.g. (1 - x)*(1 + x + x**2) = -(x**3 - 1) for x = u**3 = 1
            if facts[i][0] == "a" and facts[i][2] != "=" and any(v.startswith("_") for v in C.pvars(facts[i][1])):
                got = binomial_close(view, active, i, min(2.0, max(0.05, self.left())))
                if got:
                    return got
        for level in (1, 2):
            got = lp_close(view, level, min(5.0, max(0.05, self.left())))
            if got:
                return got
        self.tick()
        got = chain_close(facts, active, min(5.0, max(0.05, self.left())))  # a lemma chain's last step
        if got:
            return got
        lin = [i for i in active if facts[i][0] == "a" and degree(facts[i][1]) <= 1]
        nonlin = [i for i in active if facts[i][0] == "a" and facts[i][2] != "=" and degree(facts[i][1]) > 1]
        goals = [i for i in nonlin if len(facts[i]) <= 3 or facts[i][3][0] != "Ne"] or nonlin
        goal = max(goals, key=lambda i: (degree(facts[i][1]), i)) if goals else None
        homog = all(len({sum(e for _, e in m) for m in facts[i][1]}) <= 1 for i in active if facts[i][0] == "a")
        if self.sos and homog and goal is not None and degree(facts[goal][1]) >= 3:  # forms: squares first
            got = sos_close(view, min(30.0, max(0.05, self.left())),
                            extra=handelman(view, [goal], lin, 0, mult=[i for i in nonlin if i != goal]))
            if got:
                return got
        box = box_linear(facts, active)
        if goal is not None and box and len(box) < len(lin):  # products of the box's sides only: fewer, deeper
            mult, other = [i for i in nonlin if i != goal], [i for i in lin if i not in box]
            for elevate, ms, dep in ((0, mult, 2), (1, other + mult, 3)):  # times products of up to dep others
                got = lp_try(handelman(view, [goal], box, elevate, mult=ms, depth=dep), min(5.0, max(0.05, self.left())))
                if got:
                    return got
        for elevate in (0, 1, 2):
            if goal is not None:
                cols = handelman(view, [goal], lin, elevate, mult=[i for i in nonlin if i != goal])
                got = lp_try(cols, min(8.0, max(0.05, self.left())))
                if got:
                    return got
            self.tick()
        if goal is not None:  # Handelman products times fixed squares (curves of zeros)
            got = square_lp_close(view, active, goal, min(5.0, max(0.05, self.left())))
            if got:
                return got
        if depth < 6 and any(v.startswith("_") for i in active for v in C.pvars(facts[i][1])):
            got = lp_close(view, 3, min(3.0, max(0.05, self.left())))
            if got:
                return got
            got = self.root_refute(state, aux, active, depth) or self.root_equal(state, aux, active, depth)
            if got:
                return got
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


def sos_close(facts, time_limit=20.0, max_basis=60, extra=None, multipliers=True, products=None, group=None):
    """A Positivstellensatz identity with a sum of squares, square-sum multiples of single facts (when
    ``multipliers``), nonnegative multiples of single facts and of the ``extra`` LP columns (e.g. Handelman
    products), and ideal multiples.  ``products``: at most that many linear facts in a square sum's
    multiplier (default: by their number).  ``group``: variables in which every fact is homogeneous
    (default: the largest such set is tried first, then none); the bases are then forms of the matching
    degree in them."""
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
    homog = all(len({sum(e for _, e in m) for m in p}) <= 1 for p in allp)
    exact = max(degree(p) for p in allp)  # the degree of a homogeneous problem
    if group is None:  # homogeneous in some variables only: bases of forms in them first, then the full ones
        sub = frozenset() if homog else homogeneous_group(allp)
        if sub:
            t0 = time.process_time()
            got = sos_close(facts, time_limit, max_basis, extra, multipliers, products=products, group=sub)
            time_limit -= time.process_time() - t0
            if got is not None or time_limit <= 0.05:
                return got
        group = frozenset()
    gtop = max(max(group_degrees(p, group), default=0) for p in allp) if group else 0
    lin, seen_lin = [], set()
    for i, p, _ in ge:
        if degree(p) == 1 and canon(p) not in seen_lin:
            seen_lin.add(canon(p))
            lin.append((i, p))
    if homog and len(lin) > 5:  # the orthant's coordinates are the multipliers that matter (parity classes)
        single = [(i, p) for i, p in lin if len(C.pvars(p)) == 1]
        lin = single if single else lin
    size = len(lin) if len(lin) <= 6 else (3 if len(lin) <= 8 else 2)
    size = size if products is None else min(size, products)
    mults = []
    for k in range(0, size + 1):
        for combo in itertools.combinations(lin, k):
            g = C.pconst(1)
            for _, p in combo:
                g = C.pmul(g, p)
            mults.append((tuple((i, 1) for i, _ in combo), g))
    if multipliers:
        mults += [(((i, 1),), p) for i, p, _ in ge if 1 < degree(p) < top]
    for factors, g in mults:
        if homog:
            rest = exact - degree(g)
            if rest < 0 or rest % 2:
                continue
            basis = [m for m in monomials_upto(vs, rest // 2, half) if sum(e for _, e in m) == rest // 2]
        else:
            if degree(g) > top:
                continue
            basis = monomials_upto(vs, (top - degree(g)) // 2, half)
            if group:  # parity and degree in the group as for a form
                rest = gtop - max(group_degrees(g, group), default=0)
                if rest < 0 or rest % 2:
                    continue
                basis = [m for m in basis if group_degrees({m: 1}, group) == {rest // 2}]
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


# --- square roots: a goal a + b*r (r >= 0, r**2 = A) by the signs of a, b and b**2*A - a**2 ---------------

def relevant(facts, active, goal):
    """The active facts a sub-goal may need: those in its variables (and the equations of its roots)."""
    vs = C.pvars(facts[goal][1])
    out = {goal}
    for i in active:
        f = facts[i]
        if f[0] == "a" and C.pvars(f[1]) <= vs:
            out.add(i)
    roots = root_facts(facts)
    for r in vs & set(roots):
        out.update(x for x in (roots[r].ir, roots[r].ih, roots[r].iD) if x is not None)
    return out


class Root:
    """A square-root auxiliary ``r`` with facts ``r >= 0`` (index ``ir``) and ``c*D**2*r**2 - N = 0`` (``ih``):
    ``R = r*D`` satisfies ``R**2 = A = N/c``; ``D`` is 1 or a polynomial with a fact ``D > 0`` (``iD``)."""

    def __init__(self, r, A, ir, ih, D, iD, h):
        self.r, self.A, self.ir, self.ih, self.D, self.iD, self.h = r, A, ir, ih, D, iD, h
        self.c = None

    def R(self):
        return C.pmul(C.pvar(self.r), self.D)


def root_facts(facts):
    """``{r: Root}`` for the square-root auxiliaries whose equation is ``c*D**2*r**2 - N`` with ``D`` 1 or a
    polynomial proved positive in ``facts``."""
    out, nonneg, positive = {}, {}, {}
    for i, f in enumerate(facts):
        if f[0] != "a" or f[2] not in (">=", ">") or not f[1]:
            continue
        if f[2] == ">=" and len(f[1]) == 1:
            (m, c), = f[1].items()
            if len(m) == 1 and m[0][1] == 1 and m[0][0].startswith("_") and c > 0:
                nonneg[m[0][0]] = i
        if f[2] == ">":
            cc, key = C.primitive(f[1])
            if cc > 0:
                positive.setdefault(key, i)
    for i, f in enumerate(facts):
        if f[0] != "a" or f[2] != "=":
            continue
        for r in nonneg:
            if r in out:
                continue
            by = {}
            for m, c in f[1].items():
                d = dict(m)
                e = d.pop(r, 0)
                by.setdefault(e, {})[tuple(sorted(d.items()))] = c
            if set(by) != {0, 2} or r in C.pvars(by[0]) or r in C.pvars(by[2]):
                continue
            Q, N = by[2], C.pscale(by[0], -1)
            if all(m == () for m in Q):
                c = Q[()]
                rec = Root(r, C.pscale(N, 1 / c), nonneg[r], i, C.pconst(1), None, f[1])
            else:
                c, key = C.primitive(Q)
                if c < 0:
                    continue
                D = _sqrt_poly(dict(key))
                if D is None:
                    continue
                cd, dkey = C.primitive(D)
                if dkey not in positive:
                    continue
                D = dict(dkey)  # sign fixed: the positive fact's polynomial (up to a positive factor)
                c = c * cd * cd
                rec = Root(r, C.pscale(N, 1 / c), nonneg[r], i, D, positive[dkey], f[1])
            rec.c = c
            out[r] = rec
    return out


def root_denominators(facts, active):
    """The polynomials ``D`` (primitive, non-constant) of the active root equations ``c*D**2*r**2 - N = 0``
    (``r`` an auxiliary with a fact ``r >= 0``) without a fact ``D > 0`` yet: the sign of ``D`` is what
    :func:`root_facts` needs to see ``r*D`` as a square root of ``N/c`` (a root of a quotient)."""
    have = {canon(f[1]) for i, f in enumerate(facts) if f[0] == "a" and f[2] == ">" and f[1]}
    aux = {next(iter(C.pvars(f[1]))) for i, f in enumerate(facts) if i in active and f[0] == "a" and f[2] != "="
           and len(f[1]) == 1 and all(v.startswith("_") for v in C.pvars(f[1])) and len(C.pvars(f[1])) == 1}
    out, seen = [], set()
    for i in sorted(active):
        f = facts[i]
        if f[0] != "a" or f[2] != "=":
            continue
        for r in sorted(aux & C.pvars(f[1])):
            by = _by_power(f[1], r)
            if set(by) != {0, 2} or r in C.pvars(by[2]) or degree(by[2]) == 0:
                continue
            D = _sqrt_poly(dict(C.primitive(by[2])[1]))
            if D is None or degree(D) == 0:
                continue
            key = canon(D)
            if key not in seen and key not in have:
                seen.add(key)
                out.append(dict(key))
    return out


def _square_sign(state, g, squares):
    """``(1, proof)`` of ``g > 0`` for ``g = lam * q**2`` (``lam > 0``) with a fact ``q > 0`` in ``squares``
    (``{canon(q**2): (q, index)}``): the negation ``-g >= 0`` plus ``lam * q**2`` is 0.  Else None."""
    hit = squares.get(canon(g))
    if hit is None:
        return None
    q, k = hit
    q2 = C.pmul(q, q)
    m = next(iter(q2))
    lam = g[m] / q2[m]
    if lam <= 0:
        return None
    neg = len(state.facts)
    return 1, {"psatz": [{"f": [[neg, 1]]}, {"c": str(lam), "f": [[k, 2]]}]}


def _by_power(p, r):
    by = {}
    for m, c in p.items():
        d = dict(m)
        e = d.pop(r, 0)
        by[e] = C.padd(by.get(e, {}), {tuple(sorted(d.items())): c})
    return by


def split_root(p, rec, scale=True):
    """For ``E`` the degree of ``p`` in ``r``: ``D**E * p = a + b*R + q*(R**2 - A)`` with ``a``, ``b`` free of
    ``r``: ``(E, a, b, q)`` (``q`` in terms of ``r``)."""
    by = _by_power(p, rec.r)
    E = max(by) if by else 0
    a, b = {}, {}
    for e, coef in by.items():
        term = C.pmul(C.pmul(coef, C.ppow(rec.D, E - e)), C.ppow(rec.A, e // 2))
        if e % 2:
            b = C.padd(b, term)
        else:
            a = C.padd(a, term)
    lhs = C.pmul(C.ppow(rec.D, E), p)
    rest = C.padd(lhs, C.padd(a, C.pmul(b, rec.R())), -1)
    hh = C.padd(C.ppow(rec.R(), 2), rec.A, -1)
    q = exact_quotient(rest, hh)
    if q is None:
        raise ValueError("not divisible")
    return E, a, b, q


def exact_quotient(p, h):
    """``p / h`` when exact (python-flint), else None; ``{}`` for ``p = 0``."""
    if not p:
        return {}
    vs, (fp, fh) = to_flint([p, h])
    try:
        q, rem = divmod(fp, fh)
    except (ZeroDivisionError, ValueError):
        return None
    if rem != 0:
        return None
    return from_flint(vs, q)


def reduce_roots(p, roots):
    """``p`` with ``R**2`` replaced by ``A`` for the plain roots (``D = 1``), repeatedly."""
    for _ in range(8):
        changed = False
        for r, rec in roots.items():
            if degree(rec.D) == 0 and any(dict(m).get(r, 0) >= 2 for m in p):
                _, a, b, _ = split_root(p, rec)
                p = C.padd(a, C.pmul(b, rec.R()))
                changed = True
        if not changed:
            break
    return p


def _root_refute(self, state, aux, active, depth):
    """Refute a fact ``f = -P`` with a square root in ``P``: ``f > 0`` means ``P >= 0`` is claimed (``f >= 0``:
    ``P > 0``).  ``D**E * P = a + b*R (mod R**2 - A)``; cut the signs of ``a``, ``b``, ``b**2*A - a**2``."""
    facts = state.facts
    roots = root_facts(facts)
    cands = [i for i in sorted(active, reverse=True) if facts[i][0] == "a" and facts[i][2] in (">", ">=")
             and set(C.pvars(facts[i][1])) & set(roots) and not (len(facts[i]) > 3 and facts[i][3][0] == "Ne")]
    for i in cands[:3]:
        g, strict = facts[i][1], facts[i][2] == ">"
        P = C.pscale(g, -1)
        for r in sorted(set(C.pvars(P)) & set(roots), key=lambda v: -max(dict(m).get(v, 0) for m in P)):
            rec = roots[r]
            try:
                E, a, b, q = split_root(P, rec)
            except ValueError:
                continue
            a, b = reduce_roots(a, roots), reduce_roots(b, roots)
            g1 = reduce_roots(C.padd(C.pmul(C.pmul(b, b), rec.A), C.pmul(a, a), -1), roots)
            plans = [("b", [(b, ">="), (g1, ">=" if strict else ">")]),
                     ("a", [(a, ">="), (C.pscale(g1, -1), ">=" if strict else ">")]),
                     ("ab", [(a, ">=" if strict else ">"), (b, ">=")])]
            for name, needs in plans:
                pre, st0, fi = [], state, i
                if E and degree(rec.D) > 0:  # f' = D**E * f first
                    k = len(st0.facts)
                    fp = C.pscale(C.pmul(C.ppow(rec.D, E), P), -1)
                    by = {"psatz": [{"f": [[i, 1], [rec.iD, E]]}, {"f": [[k, 1]]}]}
                    pre = [(pstr(fp), facts[i][2], by)]
                    st0 = st0.extend([("a", fp, facts[i][2])])
                    fi = len(st0.facts) - 1
                got = self.cuts(st0, aux, set(active) | {fi}, needs, depth)
                if got is None:
                    continue
                cuts, st, idx = got
                Rf = [[rec.ir, 1]] + ([[rec.iD, 1]] if degree(rec.D) > 0 else [])
                if name == "b":
                    terms = [{"f": [[fi, 2]]}, {"c": "2", "f": [[fi, 1], [idx[0], 1]] + Rf}, {"f": [[idx[1], 1]]}]
                elif name == "a":
                    terms = [{"f": [[fi, 2]]}, {"c": "2", "f": [[fi, 1], [idx[0], 1]]}, {"f": [[idx[1], 1]]}]
                else:
                    terms = [{"f": [[fi, 1]]}, {"f": [[idx[0], 1]]}, {"f": [[idx[1], 1]] + Rf}]
                final = self.fix_ideal(st, {"psatz": terms}, roots)
                if final is not None:
                    return nest(pre + cuts, final)
    return None


def _cuts(self, state, aux, active, needs, depth):
    """Prove each ``(poly, op)`` in turn (each may use the ones before): ``(cuts, state, indices)`` or None."""
    cuts, cur, act, idx = [], state, set(active), []
    for poly, op in needs:
        if not poly:
            if op == ">":
                return None
            # 0 >= 0: a cut proved by the trivial identity 0 = 0 with the negation 0 > 0 strict
            neg = len(cur.facts)
            by = {"psatz": [{"f": [[neg, 1]]}]}
        else:
            neg_fact = ("a", C.pscale(poly, -1), ">" if op == ">=" else ">=")
            s2 = cur.extend([neg_fact])
            by = self.close(s2, aux, depth + 1, relevant(s2.facts, act, len(s2.facts) - 1), True)
            if by is None:
                return None
        cuts.append((pstr(poly), op, by))
        cur = cur.extend([("a", poly, op)])
        idx.append(len(cur.facts) - 1)
        act.add(len(cur.facts) - 1)
    return cuts, cur, idx


def _fix_ideal(self, state, proof, roots):
    """Complete the ideal part of a psatz step: the sum of its terms must be a combination of the root
    equations ``h`` (found by exact division of the top powers of each root in turn)."""
    total = {}
    facts = state.facts
    for t in proof["psatz"]:
        val = C.pconst(C.frac(t.get("c", "1")))
        for j, e in t.get("f", []):
            val = C.pmul(val, C.ppow(facts[j][1], e))
        total = C.padd(total, val)
    for j, q in proof.get("ideal", []):
        total = C.padd(total, C.pmul(C.poly(q), facts[j][1]))
    ideal: dict = {}
    rest = total
    for _ in range(3):
        for r, rec in roots.items():
            while rest:
                by = _by_power(rest, r)
                top = max(by)
                if top < 2:
                    break
                lead = by[top]  # lead * r**top = (lead / (c D**2)) * r**(top-2) * h + ...
                qd = exact_quotient(lead, C.pscale(C.ppow(rec.D, 2), rec.c))
                if qd is None:
                    break
                mult = C.pmul(qd, C.ppow(C.pvar(r), top - 2))
                rest = C.padd(rest, C.pmul(mult, rec.h), -1)
                ideal[rec.ih] = C.padd(ideal.get(rec.ih, {}), C.pscale(mult, -1))
        if not rest:
            break
    if rest:
        return None
    old = {j: C.poly(q) for j, q in proof.get("ideal", [])}
    for j, q in ideal.items():
        old[j] = C.padd(old.get(j, {}), q)
    out = {"psatz": proof["psatz"]}
    if any(old.values()):
        out["ideal"] = [[j, pstr(q)] for j, q in sorted(old.items()) if q]
    return out


Search.root_refute = _root_refute
Search.cuts = _cuts
Search.fix_ideal = _fix_ideal


# --- exact factorization: a goal c * (facts) * square --------------------------------------------------------

def to_flint(polys):
    from flint import fmpq, fmpq_mpoly_ctx

    vs = sorted(set().union(*(C.pvars(p) for p in polys))) or ["x"]
    ctx = fmpq_mpoly_ctx.get(tuple(vs), "lex")
    out = []
    for p in polys:
        d = {}
        for m, c in p.items():
            dm = dict(m)
            d[tuple(dm.get(v, 0) for v in vs)] = fmpq(c.numerator, c.denominator)
        out.append(ctx.from_dict(d) if d else ctx.from_dict({}))
    return vs, out


def from_flint(vs, q) -> dict:
    out = {}
    for exps, c in q.to_dict().items():
        m = tuple((v, int(e)) for v, e in zip(vs, exps) if e)  # Python ints, never flint's fmpz
        out[m] = Fraction(int(c.p), int(c.q))
    return out


def factor_close(facts, active):
    """Refute a fact ``g`` when ``-g = c * prod(facts) * s**2`` exactly (flint factorization), ``c > 0``."""
    ineq = [i for i in active if facts[i][0] == "a" and facts[i][2] != "="]
    known = {canon(facts[i][1]): i for i in ineq if facts[i][1]}
    for i in sorted(ineq, key=lambda i: -degree(facts[i][1])):
        g = facts[i][1]
        if not g or degree(g) < 2 or len(g) > 4000:
            continue
        vs, (fp,) = to_flint([C.pscale(g, -1)])
        try:
            c, fs = fp.factor()
        except Exception:
            continue
        coef = Fraction(int(c.p), int(c.q))
        use, square = [], C.pconst(1)
        ok = True
        for f, e in fs:
            poly = from_flint(vs, f)
            if e % 2:
                k, sign = known.get(canon(poly)), 1
                if k is None:
                    k, sign = known.get(canon(C.pscale(poly, -1))), -1
                if k is None:
                    ok = False
                    break
                ratio = C.primitive(facts[k][1])[0] / C.primitive(C.pscale(poly, sign))[0]
                coef = coef * sign / ratio
                use.append([k, 1])
                poly_sq = C.ppow(poly, e - 1)
            else:
                poly_sq = C.ppow(poly, e)
            square = C.pmul(square, poly_sq)
        if not ok or coef <= 0:
            continue
        root = _sqrt_poly(square)
        if root is None:
            continue
        strict = facts[i][2] == ">" or (all(facts[k][2] == ">" for k, _ in use) and degree(root) == 0)
        if not strict:
            continue
        term = {"c": str(coef)}
        if use:
            term["f"] = use
        if degree(root) > 0:
            term["sq"] = [["1", pstr(root)]]
        else:
            term["c"] = str(coef * root.get((), Fraction(1)) ** 2)
        proof = {"psatz": [{"f": [[i, 1]]}, term]}
        try:
            C.psatz(proof, facts)
        except C.Reject:
            continue
        return proof
    return None


def _sqrt_poly(p):
    """``s`` with ``s**2 == p`` exactly, or None."""
    if not p:
        return {}
    vs, (fp,) = to_flint([p])
    try:
        c, fs = fp.factor()
    except Exception:
        return None
    if any(e % 2 for _, e in fs):
        return None
    cq = Fraction(int(c.p), int(c.q))
    a, b = C.iroot(cq.numerator, 2), C.iroot(cq.denominator, 2)
    if cq < 0 or a * a != cq.numerator or b * b != cq.denominator:
        return None
    s = C.pconst(Fraction(a, b))
    for f, e in fs:
        s = C.pmul(s, C.ppow(from_flint(vs, f), e // 2))
    return s


def _root_equal(self, state, aux, active, depth):
    """Refute ``N**2 > 0`` (the negation of ``N = 0``) with roots in ``N``: cut ``N >= 0`` and ``-N >= 0``."""
    facts = state.facts
    roots = root_facts(facts)
    for i in sorted(active):
        f = facts[i]
        if f[0] != "a" or f[2] != ">" or len(f) <= 3 or f[3][0] != "Ne" or not (C.pvars(f[3][1]) & set(roots)):
            continue
        n = reduce_roots(f[3][1], roots)
        key = tuple(sorted(n.items()))
        if key in self.equal_tried:
            continue
        self.equal_tried.add(key)
        got = self.cuts(state, aux, active, [(n, ">="), (C.pscale(n, -1), ">=")], depth)
        if got is None:
            continue
        cuts, st, idx = got
        final = {"psatz": [{"f": [[i, 1]]}, {"f": [[idx[0], 1], [idx[1], 1]]}]}
        final = self.fix_ideal(st, final, roots)
        if final is not None:
            return nest(cuts, final)
    return None


Search.root_equal = _root_equal


# --- Bernstein subdivision on a box given by the facts -------------------------------------------------------

def box_of(facts, active, vs):
    """``{x: (lo, hi, lo fact, hi fact)}`` from active facts ``x - lo >= 0`` and ``hi - x >= 0``."""
    lo, hi = {}, {}
    for i in active:
        f = facts[i]
        if f[0] != "a" or f[2] == "=" or degree(f[1]) != 1 or len(C.pvars(f[1])) != 1:
            continue
        (x,) = C.pvars(f[1])
        c = f[1].get(((x, 1),), Fraction(0))
        k = f[1].get((), Fraction(0))
        if c > 0:
            lo[x] = max(lo.get(x, -k / c), -k / c)
        elif c < 0:
            hi[x] = min(hi.get(x, k / -c), k / -c)
    return {x: (lo[x], hi[x]) for x in vs if x in lo and x in hi and lo[x] < hi[x]}


def box_linear(facts, active):
    """The active facts ``x - lo >= 0`` and ``hi - x >= 0`` of the variables bounded on both sides."""
    vs = sorted({v for i in active if facts[i][0] == "a" for v in C.pvars(facts[i][1])})
    box = box_of(facts, active, vs)
    return [i for i in sorted(active) if facts[i][0] == "a" and facts[i][2] != "=" and degree(facts[i][1]) == 1
            and len(C.pvars(facts[i][1])) == 1 and next(iter(C.pvars(facts[i][1]))) in box]


def bernstein_close(facts, active, max_boxes=256, deadline=None, failed=None):
    """Refute an active fact on a box of the facts by Bernstein coefficients, bisecting the widest side.

    :class:`OutOfTime` once ``deadline`` (CPU seconds, ``time.process_time``) passes; ``failed``: a set of
    ``(fact, box)`` keys that ran out of boxes before (skipped, and the new ones added), as the same fact on
    the same box recurs in the sub-searches of cuts."""
    for i in sorted(active, reverse=True):
        f = facts[i]
        if f[0] != "a" or not f[1] or degree(f[1]) < 2:
            continue
        vs = sorted(C.pvars(f[1]))
        if len(vs) > 3:
            continue
        box = box_of(facts, active, vs)
        if len(box) != len(vs):
            continue
        key = (tuple(sorted(f[1].items())), f[2], tuple(sorted(box.items())), max_boxes)
        if failed is not None and key in failed:
            continue
        todo, done = [[box[x] for x in vs]], []
        want = (lambda cs: all(c < 0 for c in cs)) if f[2] == ">=" else \
            (lambda cs: all(c <= 0 for c in cs)) if f[2] == ">" else \
            (lambda cs: all(c > 0 for c in cs) or all(c < 0 for c in cs))
        ok = True
        while todo:
            if deadline is not None and time.process_time() > deadline:
                raise OutOfTime()
            b = todo.pop()
            if want(C.bernstein_coefficients(f[1], vs, b)):
                done.append(b)
                continue
            if len(done) + len(todo) >= max_boxes:
                ok = False
                break
            k = max(range(len(vs)), key=lambda j: b[j][1] - b[j][0])
            mid = (b[k][0] + b[k][1]) / 2
            todo.append(b[:k] + [(b[k][0], mid)] + b[k + 1:])
            todo.append(b[:k] + [(mid, b[k][1])] + b[k + 1:])
        if ok:
            return {"bernstein": i, "boxes": [{x: [str(lo), str(hi)] for x, (lo, hi) in zip(vs, b)} for b in done]}
        if failed is not None:
            failed.add(key)
    return None


def equalities_from_opposites(facts, active):
    """Cuts ``p = 0`` for active facts ``p >= 0`` and ``-p >= 0`` (up to positive factors) not yet equalities."""
    have = {canon(f[1]) for i, f in enumerate(facts) if f[0] == "a" and f[2] == "=" and f[1]}
    by_canon: dict = {}
    cuts, n = [], len(facts)
    for i in sorted(active):
        f = facts[i]
        if f[0] != "a" or f[2] != ">=" or not f[1] or degree(f[1]) > 4:
            continue
        c, key = C.primitive(f[1])
        other = by_canon.get((key, -1 if c > 0 else 1))
        if other is not None and key not in have:
            j, cj = other
            have.add(key)
            neg = n + len(cuts)  # the cut's negation p**2 > 0 in its by-branch
            p = dict(key)
            # p**2 + (1/(c*cj')) * f_i * f_j = 0 with f_i = c p, f_j = cj p (c, cj of opposite signs)
            by = {"psatz": [{"f": [[neg, 1]]}, {"c": str(-1 / (c * cj)), "f": [[i, 1], [j, 1]]}]}
            cuts.append((pstr(p), "=", by))
        by_canon.setdefault((key, 1 if c > 0 else -1), (i, c))
    return cuts


def _factor_split(self, state, aux, active, depth):
    """Refute a fact ``g`` whose negation ``-g`` factors (python-flint) as ``c * prod f_k**e_k``: cut the
    sign of every odd-power factor (each a smaller problem), then one identity."""
    facts = state.facts
    for i in sorted(active, reverse=True):
        f = facts[i]
        if f[0] != "a" or f[2] == "=" or not f[1] or degree(f[1]) < 3 or len(f[1]) > 3000:
            continue
        vs, (fp,) = to_flint([C.pscale(f[1], -1)])
        try:
            c, fs = fp.factor()
        except Exception:
            continue
        odd = [from_flint(vs, q) for q, e in fs if e % 2]
        if len(fs) < 2 and not (len(fs) == 1 and fs[0][1] > 1):
            continue
        if any(degree(q) == degree(f[1]) for q in odd):
            continue
        strict = f[2] == ">"
        needs, signs = [], []
        coef = Fraction(int(c.p), int(c.q))
        even = C.pconst(1)
        for q, e in fs:
            qp = from_flint(vs, q)
            if e % 2:
                even = C.pmul(even, C.ppow(qp, e - 1))
            else:
                even = C.pmul(even, C.ppow(qp, e))
        ok = True
        for k, qp in enumerate(odd):  # a factor's sign: try >= 0, then <= 0 (each a cut)
            got = None
            lead = 1 if coef * _prod(signs) > 0 else -1
            for sign in (1, -1) if k < len(odd) - 1 else (lead,):  # the last sign must make coef > 0
                trial = self.cuts(state, aux, active, [(C.pscale(qp, sign), ">=" if strict else ">")], depth)
                if trial is not None:
                    got = (sign, trial)
                    break
            if got is None:
                ok = False
                break
            signs.append(got[0])
            needs.append(got[1])
        if not ok:
            continue
        for sgn in signs:
            coef *= sgn
        if coef <= 0:
            continue
        root = _sqrt_poly(even)
        if root is None:
            continue
        cuts, cur, idx = [], state, []
        for cl, _, ix in needs:  # replay the cuts in one chain (each was proved in the base state)
            (q, op, by), = cl
            k = len(cur.facts)
            cuts.append((q, op, _reindex(by, len(state.facts), k)))
            cur = cur.extend([("a", C.poly(q), op)])
            idx.append(k)
        term = {"c": str(coef), "f": [[k, 1] for k in idx]} if idx else {"c": str(coef)}
        if degree(root) > 0:
            term["sq"] = [["1", pstr(root)]]
        elif root:
            term["c"] = str(coef * root.get((), Fraction(1)) ** 2)
        final = {"psatz": [{"f": [[i, 1]]}, term]}
        try:
            C.psatz(final, cur.facts)
        except C.Reject:
            continue
        return nest(cuts, final)
    return None


def _prod(signs):
    out = 1
    for s in signs:
        out *= s
    return out


def _reindex(proof, base, new):
    """A proof found with its new facts numbered from ``base``, used where they are numbered from ``new``:
    every fact index >= ``base`` shifts by ``new - base``."""
    return proof if base == new else _shift(proof, base, new - base)


def _shift(p, base, delta):
    move = (lambda i: i + delta if isinstance(i, int) and i >= base else i)  # noqa: E731
    if isinstance(p, dict):
        out = {}
        for k, v in p.items():
            if k == "f":
                out[k] = [[move(i), e] for i, e in v]
            elif k in ("cases", "bernstein") and isinstance(v, int):
                out[k] = move(v)
            elif k == "ideal":
                out[k] = [[move(i), q] for i, q in v]
            else:
                out[k] = _shift(v, base, delta)
        return out
    if isinstance(p, list):
        return [_shift(x, base, delta) for x in p]
    return p


Search.factor_split = _factor_split
