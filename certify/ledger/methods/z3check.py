"""The ``z3`` method: prove ``domain => formula`` by checking ``domain and not formula`` unsat (QF_NRA).

Soundness rules: (1) the hypotheses (domain, definedness conditions, guarded definitions, lemma hypotheses)
must first be shown ``sat`` — an unsat hypothesis set is a vacuous proof and is reported as ``error``;
(2) ``unknown`` / timeout is ``undecided``, never ``proved``; (3) a ``sat`` model is only a counterexample after
its values, exact rationals or exact algebraic numbers, pass the counterexample checker (domain, definedness
and the negated formula certainly hold there).

Time limits are CPU seconds of this process (``time.process_time``): each query is interrupted when its CPU
share is used up (:class:`.cpuwatch.CpuWatch`), with Z3's own wall-clock timeout at
:data:`.options.WALL_FACTOR` x the share as a backstop, so a busy machine does not change what is decided.
"""
from __future__ import annotations

import time
from fractions import Fraction

import sympy
import z3

from ..language.algebraic import AlgebraicReal
from .cex import PointEvaluator, point_to_strings
from .cpuwatch import CpuWatch
from ..language.definedness import Knowledge, definedness
from ..options import WALL_FACTOR
from ..results import MethodResult
from ..language.resolved import Resolved
from .z3enc import Encoder, model_value

LOGIC = "QF_NRA"

_cpu = time.process_time  # the clock of every deadline below


def _solver(timeout: float) -> z3.Solver:
    s = z3.SolverFor(LOGIC)
    s.set("timeout", max(1, int(timeout * 1000)))
    return s


def _check(solver: z3.Solver, deadline: float) -> z3.CheckSatResult:
    """``solver.check()`` until ``deadline`` (CPU seconds, :data:`_cpu`)."""
    remaining = deadline - _cpu()
    if remaining <= 0:
        return z3.unknown
    solver.set("timeout", max(1, int(remaining * WALL_FACTOR * 1000)))
    with CpuWatch(remaining):
        return solver.check()


def _needed(items: list, trees: list, facts: list = ()) -> list:
    """``items`` without the definedness conditions implied by ``facts`` (hypotheses encoded anyway) and by
    the definedness conditions of the operations in ``trees`` — the encoder adds those itself when it
    encodes ``trees`` (:attr:`.z3enc.Encoder.defined`), so dropping them changes nothing but the size of
    the query."""
    known = Knowledge(list(facts) + [c for t in trees for c in definedness(t)])
    return [i for i in items if not known.implies(i)]


def _encode(res: Resolved, lemmas, abstract: bool):
    enc = Encoder(abstract=abstract)
    trees = res.constraints + [res.formula]
    extra = [d for d in _needed(res.defined, trees, res.constraints) if d not in res.constraints]
    dom = [enc.hypothesis(d) for d in res.constraints]
    form = enc.formula(res.formula)
    defined = enc.take_defined()
    defined += [enc.hypothesis(d) for d in extra]  # definedness as written beyond the encoder's own
    defined += enc.take_defined()
    lemma_hyps = []
    enc.guarded = True
    for ldom, lform in lemmas or []:
        hard = [d for d in ldom if not Knowledge.can_imply(d)]  # always encoded: a safe source of knowledge
        ld = [enc.hypothesis(d) for d in _needed(ldom, [lform] + hard, hard)]
        lf = enc.formula(lform)
        ldef = enc.take_defined()
        lemma_hyps.append(z3.Implies(z3.And(ld + ldef), lf))
    return enc, dom, form, defined, lemma_hyps


def z3_prove(res: Resolved, timeout: float, name: str = "z3",
             lemmas: list[tuple[list[sympy.Basic], sympy.Basic]] | None = None) -> MethodResult:
    """Run the Z3 proof of ``res`` (optionally with lemma hypotheses ``(domain_L, formula_L)``).

    With lemmas, an *abstract* encoding (relation sides as opaque variables, see :class:`Encoder`) is tried
    first — it decides chains such as ``h <= A, A <= B, B <= C => h <= C`` instantly — then the concrete one.
    The satisfiability check of the hypotheses is always done on the concrete domain and definedness
    conditions (the lemma hypotheses are proved statements and cannot make them unsatisfiable).
    ``timeout``: CPU seconds for all its queries.
    """
    t0 = time.monotonic()
    deadline = _cpu() + timeout
    details: dict = {"logic": LOGIC, "timeout": timeout}
    try:
        enc0, dom0, form0, defined0, _ = _encode(res, None, False)
        attempts = []
        if lemmas:
            attempts.append(("abstract", _encode(res, lemmas, True)))
        attempts.append(("concrete", _encode(res, lemmas, False) if lemmas else (enc0, dom0, form0, defined0, [])))
    except (ValueError, TypeError, z3.Z3Exception) as exc:
        return MethodResult(name, "error", time.monotonic() - t0, {"error": f"encoding failed: {exc}"})
    smt2 = {}
    s_h = _solver(timeout)
    s_h.add(*(dom0 + defined0 + enc0.guards))
    smt2["hyp"] = s_h.to_smt2()
    r_h = _check(s_h, deadline)
    details["hypotheses"] = str(r_h)
    if r_h == z3.unsat:
        details["error"] = "hypotheses unsatisfiable: the domain is empty (vacuous claim)"
        return MethodResult(name, "error", time.monotonic() - t0, details, smt2=smt2)
    if r_h != z3.sat:
        details["reason"] = f"hypothesis check {r_h} ({s_h.reason_unknown()})"
        s = _solver(timeout)
        s.add(*(dom0 + defined0 + enc0.guards))
        s.add(z3.Not(form0))
        smt2["neg"] = s.to_smt2()
        return MethodResult(name, "undecided", time.monotonic() - t0, details, smt2=smt2)
    r = z3.unknown
    for k, (label, (enc, dom, form, defined, lemma_hyps)) in enumerate(attempts):
        s = _solver(timeout)
        s.add(*(dom + defined + enc.guards + lemma_hyps))
        s.add(z3.Not(form))
        smt2["neg" if label == "concrete" else label] = s.to_smt2()
        last = k == len(attempts) - 1
        budget = deadline if last else min(deadline, _cpu() + max(0.5, timeout / 4))
        r = _check(s, budget)
        details["negation" if label == "concrete" else f"negation_{label}"] = str(r)
        if r == z3.unsat:
            details["encoding"] = label
            if label != "concrete":
                smt2["neg"] = smt2.pop(label)
                details["negation"] = "unsat"
            return MethodResult(name, "proved", time.monotonic() - t0, details, smt2=smt2)
        if label != "concrete":
            continue  # a model of the abstraction says nothing about the claim
        if r == z3.sat:
            cex = _counterexample(res, s.model(), enc, dom + defined + enc.guards + lemma_hyps, deadline, details)
            if cex:
                return MethodResult(name, "refuted", time.monotonic() - t0, details, counterexample=cex,
                                    smt2=smt2)
            details["reason"] = "z3 model not confirmed by the Arb counterexample checker"
            return MethodResult(name, "undecided", time.monotonic() - t0, details, smt2=smt2)
        details["reason"] = s.reason_unknown() or "unknown"
    return MethodResult(name, "undecided", time.monotonic() - t0, details, smt2=smt2)


def _counterexample(res: Resolved, model, enc: Encoder, hyps: list, deadline: float, details: dict) -> dict | None:
    """A certified counterexample from a model of the negation: a rational point near the model, else one
    from the strict negation (:func:`_strict_retry`), else the model's exact algebraic point."""
    ev = PointEvaluator(res)
    cands = model_candidates(model, enc, res)
    point = {}
    for point in model_points(cands, res, exact=False):
        if ev.check(point).counterexample:
            details["model"] = point_to_strings(point)
            return details["model"]
    details["model"] = point_to_strings(point)
    cex = _strict_retry(res, enc, hyps, deadline, details)
    if cex:
        return cex
    for point in model_points(cands, res, exact=True):
        if ev.check(point).counterexample:
            details["model"] = point_to_strings(point)
            details["algebraic"] = True
            return details["model"]
    return None


def model_candidates(model: z3.ModelRef, enc: Encoder, res: Resolved) -> list[list]:
    """For each free variable the candidate values of :func:`.z3enc.model_value`."""
    return [model_value(model, enc.var(sym.name)) or [Fraction(0)] for sym in res.free]


def model_points(cands: list[list], res: Resolved, exact: bool):
    """Points from a Z3 model.  ``exact=False``: rational points (successive rational approximations of
    algebraic values, coarse to fine); ``exact=True``: the exact point, algebraic coordinates included (only
    when some coordinate is irrational).  Nothing is trusted yet: each point goes through the checker."""
    if exact:
        if any(isinstance(c[-1], AlgebraicReal) for c in cands):
            yield {sym: _value(c[-1]) for sym, c in zip(res.free, cands)}
        return
    rationals = [[v for v in c if isinstance(v, Fraction)] or [Fraction(0)] for c in cands]
    for k in range(max((len(c) for c in rationals), default=1)):
        yield {sym: _value(c[min(k, len(c) - 1)]) for sym, c in zip(res.free, rationals)}


def _value(v):
    return v if isinstance(v, AlgebraicReal) else sympy.Rational(v.numerator, v.denominator)


def strict_negation(f: sympy.Basic) -> sympy.Basic:
    """A formula whose models all violate ``f`` with room to spare: ``a > b`` becomes ``a < b`` (not ``a <= b``).

    Z3 likes boundary models (where a strict claim fails only by equality, often at an irrational point), and
    their rational approximations then satisfy the claim; models of the strict negation lie in an open set.
    """
    if isinstance(f, sympy.StrictGreaterThan):
        return sympy.StrictLessThan(f.lhs, f.rhs, evaluate=False)
    if isinstance(f, sympy.StrictLessThan):
        return sympy.StrictGreaterThan(f.lhs, f.rhs, evaluate=False)
    if isinstance(f, sympy.And):
        return sympy.Or(*(strict_negation(a) for a in f.args), evaluate=False)
    if isinstance(f, sympy.Or):
        return sympy.And(*(strict_negation(a) for a in f.args), evaluate=False)
    return sympy.Not(f)


def _strict_retry(res: Resolved, enc: Encoder, hyps: list, deadline: float, details: dict) -> dict | None:
    """After an unconfirmed model: look for a model of the strict negation and check it with Arb."""
    if _cpu() >= deadline:
        return None
    try:
        neg = enc.formula(strict_negation(res.formula))
        extra = enc.take_defined()
    except (ValueError, TypeError, z3.Z3Exception):
        return None
    s = _solver(max(0.1, deadline - _cpu()))
    s.add(*(hyps + extra + enc.guards))
    s.add(neg)
    r = _check(s, deadline)
    details["strict_negation"] = str(r)
    if r != z3.sat:
        return None
    ev = PointEvaluator(res)
    for point in model_points(model_candidates(s.model(), enc, res), res, exact=False):
        if ev.check(point).counterexample:
            cex = point_to_strings(point)
            details["model"] = cex
            return cex
    return None


def z3_exists(res: Resolved, timeout: float) -> MethodResult:
    """For ``kind = "exists"``: find a model of domain and formula, and check it as a witness with Arb.

    ``unsat`` (with no lemma hypotheses) means no point of the domain satisfies the formula: ``refuted``.
    ``timeout``: CPU seconds.
    """
    t0 = time.monotonic()
    c0 = _cpu()
    details: dict = {"logic": LOGIC, "timeout": timeout}
    try:
        enc = Encoder()
        dom = [enc.formula(d) for d in res.domain]
        form = enc.formula(res.formula)
        defined = enc.take_defined()
    except (ValueError, TypeError, z3.Z3Exception) as exc:
        return MethodResult("z3", "error", time.monotonic() - t0, {"error": f"encoding failed: {exc}"})
    s = _solver(timeout)
    s.add(*(dom + defined + enc.guards + [form]))
    smt2 = {"neg": s.to_smt2()}
    r = _check(s, c0 + timeout)
    details["query"] = str(r)
    if r == z3.unsat:
        details["reason"] = "no point of the domain satisfies the formula"
        return MethodResult("z3", "refuted", time.monotonic() - t0, details, smt2=smt2)
    if r == z3.sat:
        ev = PointEvaluator(res)
        cands = model_candidates(s.model(), enc, res)
        for exact in (False, True):
            for point in model_points(cands, res, exact):
                if ev.check(point).witness:
                    details["witness"] = point_to_strings(point)
                    return MethodResult("z3", "proved", time.monotonic() - t0, details, smt2=smt2)
        details["reason"] = "z3 model not confirmed as a witness"
    else:
        details["reason"] = s.reason_unknown() or "unknown"
    return MethodResult("z3", "undecided", time.monotonic() - t0, details, smt2=smt2)
