"""Exists-claims checked by the methods that prove "for all" (``sympy``, ``bnb``, ``lemmas``).

``∃x ∈ D: F`` is false exactly when ``∀x ∈ D: ¬F`` holds (D: the domain with the definedness conditions of
everything written).  Such a method is run on that negated claim (:func:`negation`) and its result is read
back by :func:`from_negation`: a proof of ``¬F`` on the whole domain refutes the exists-claim; a certified
counterexample to ``¬F`` is a point of D where F holds, which proves the exists-claim once it passes the
witness check against the claim itself; anything else is undecided.
"""
from __future__ import annotations

import dataclasses

import sympy

from ...errors import InvalidClaimError
from ..language import terms
from .cex import PointEvaluator
from ..language.resolved import Resolved
from ..results import MethodResult


def negation(res: Resolved) -> Resolved:
    """The forall-claim ``∀x ∈ D: ¬F`` of the exists-claim ``res`` (same domain and definedness conditions)."""
    claim = dataclasses.replace(res.claim, kind="forall", witness=None, counterexample=None,
                                correction=None, condition=None)
    return Resolved(claim, terms.logic(sympy.Not, res.formula), list(res.domain), list(res.free),
                    dict(res.definitions), list(res.constraints), list(res.defined))


def from_negation(m: MethodResult, res: Resolved) -> MethodResult:
    """The exists-claim's result from ``m``, the result of the same method on :func:`negation` of ``res``."""
    details = dict(m.details)
    details["checked"] = "the negation (for all points of the domain, not the formula)"
    if m.status == "proved" and m.scope == "domain":
        details["certificate_of_refutation"] = "no point of the domain satisfies the formula"
        return MethodResult(m.name, "refuted", m.seconds, details, scope="domain", smt2=m.smt2)
    if m.status == "proved":
        details["reason"] = "the formula fails on the box only, not shown for the whole domain"
        return MethodResult(m.name, "undecided", m.seconds, details, scope=m.scope, smt2=m.smt2)
    if m.status == "refuted" and m.counterexample:
        try:
            pc = PointEvaluator(res).check(res.point(m.counterexample, "witness"))
        except (InvalidClaimError, ValueError, ZeroDivisionError) as exc:
            details["reason"] = f"the method's point cannot be checked as a witness: {exc}"
            return MethodResult(m.name, "undecided", m.seconds, details, scope="domain", smt2=m.smt2)
        details.update(witness=m.counterexample, domain_holds=pc.domain, formula_holds=pc.formula, bits=pc.bits)
        if pc.witness:
            details.pop("reason", None)
            return MethodResult(m.name, "proved", m.seconds, details, scope="domain", smt2=m.smt2)
        details["reason"] = "the method's point is not confirmed as a witness"
        return MethodResult(m.name, "undecided", m.seconds, details, scope="domain", smt2=m.smt2)
    if m.status == "refuted":
        details["reason"] = "refuted the negation without a point"
        return MethodResult(m.name, "undecided", m.seconds, details, scope=m.scope, smt2=m.smt2)
    return MethodResult(m.name, m.status, m.seconds, details, scope=m.scope, smt2=m.smt2)
