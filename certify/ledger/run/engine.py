"""Checking claims: run the methods of one claim and decide its verdict (SCHEMA.md), and run a whole ledger
in dependency order.

One time limit bounds all of a claim's checks (its ``timeout``, or ``--timeout``; CPU seconds, see
:class:`~.options.Budget`): the methods share it — each solver call gets what is left (less a reserve for a
``bnb`` after it), a method that finds no time left is undecided — and :func:`.worker.verify_all` runs each claim
in a worker process that is killed once the limit is passed (:mod:`.worker`), so parsing, sampling and
every method are bounded, not only solver calls.
"""
from __future__ import annotations

import time
from typing import Callable

from ...errors import InvalidClaimError
from ..methods.bnb import DEFAULT_SECONDS as BNB_SECONDS, bnb_prove
from ..methods.cex import PointEvaluator, point_to_strings, random_search
from ..language.claims import EXISTS_COUNTEREXAMPLE, Claim
from ..methods.cpuwatch import CpuWatch
from ..methods.exact import sympy_prove
from ..methods.exists import from_negation, negation
from ..methods.nonempty import domain_nonempty
from ..options import WALL_FACTOR, Budget, LemmaInfo, Options, claim_limit
from ..language.resolved import Resolved, resolve
from ..results import ClaimResult, MethodResult
from .verdict import decide, decide_sub, evidence, mark_stopped, proved_by, refuted_by
from ..methods.witness import check_witness
from ..methods.z3check import z3_exists, z3_prove

__all__ = ["Options", "LemmaInfo", "run_methods", "check_subclaim", "verify_claim", "evidence"]

#: ``on_event(role, kind, payload)``: ``("start", method name)`` before a method, ``("method", MethodResult)``
#: after it; role ``""`` for the claim itself, ``"correction"`` / ``"condition"`` for its sub-claims.
EventHook = Callable[[str, str, object], None]

_MARGIN = 0.05  # seconds kept back from a solver call so it ends before the claim's limit


def _skipped(name: str, by: str) -> MethodResult:
    return MethodResult(name, "skipped", 0.0, {"reason": f"claim already decided by {by}"})


def _out_of_time(name: str, limit: float) -> MethodResult:
    return MethodResult(name, "undecided", 0.0,
                        {"reason": f"timeout: the claim's time limit ({limit:g} s) was used up before this method"})


def _bnb_seconds(claim: Claim, opts: Options) -> float:
    return float(claim.budget.get("seconds", opts.bnb_seconds or BNB_SECONDS))


def run_methods(claim: Claim, lemmas: dict[str, LemmaInfo], opts: Options, budget: Budget | None = None,
                on_event: EventHook | None = None, role: str = "") -> tuple[list[MethodResult], Resolved]:
    """Run the counterexample checks and the claim's methods; stop when decided unless ``opts.all_methods``.

    ``budget`` (default: the claim's limit, starting now) is shared by every method."""
    limit = claim_limit(claim, opts)
    if budget is None:
        budget = Budget(limit)
    emit = on_event or (lambda *a: None)
    res = resolve(claim)
    out: list[MethodResult] = []

    def record(m: MethodResult) -> None:
        out.append(m)
        emit(role, "method", m)

    decided = ""
    if claim.counterexample and claim.kind == "exists":
        raise InvalidClaimError(f"claim {claim.id!r}: {EXISTS_COUNTEREXAMPLE}")
    if claim.counterexample:
        emit(role, "start", "counterexample")
        t0 = time.monotonic()
        point = res.point(claim.counterexample, "counterexample")
        try:
            pc = PointEvaluator(res).check(point)
        except ValueError as exc:
            raise InvalidClaimError(f"claim {claim.id!r}: cannot evaluate the counterexample: {exc}") from None
        cex = point_to_strings(point)
        if pc.counterexample:
            record(MethodResult("counterexample", "refuted", time.monotonic() - t0, {"bits": pc.bits},
                                counterexample=cex))
            decided = "counterexample"
        else:
            record(MethodResult("counterexample", "error", time.monotonic() - t0,
                                {"error": "the recorded counterexample is not confirmed",
                                 "domain_holds": pc.domain, "formula_holds": pc.formula}, counterexample=cex))
    if claim.kind != "exists" and opts.samples and not decided:
        emit(role, "start", "sampling")
        t0 = time.monotonic()
        try:
            pt, why = random_search(res, opts.samples), None
        except ValueError as exc:  # an expression the Arb evaluator does not support
            pt, why = None, f"not evaluable with Arb: {exc}"
        if pt is not None:
            record(MethodResult("sampling", "refuted", time.monotonic() - t0, {"samples": opts.samples},
                                counterexample=point_to_strings(pt)))
            decided = "sampling"
        else:
            d = {"samples": opts.samples} if why is None else {"reason": why}
            record(MethodResult("sampling", "undecided", time.monotonic() - t0, d))
    for k, name in enumerate(claim.methods):
        if decided and not opts.all_methods:
            record(_skipped(name, decided))
            continue
        left = budget.left() - _MARGIN
        if left <= 0:
            record(_out_of_time(name, limit))
            continue
        # a bnb after this method keeps (up to half of what is left) its own budget
        reserve = sum(_bnb_seconds(claim, opts) for later in claim.methods[k + 1:] if later == "bnb")
        share = left if name == "bnb" else max(left - reserve, left / 2)
        if name == "sos" and claim.methods[k + 1:]:
            share = min(share, left / 2)  # the certificate search leaves the later methods half
        emit(role, "start", name)
        r = _run_one(name, res, claim, lemmas, share, opts)
        if r.status == "proved" and name in ("sympy", "bnb") and claim.kind != "exists":
            cpu = max(0.01, min(budget.left() - _MARGIN, 2.0))
            with CpuWatch(cpu):
                ok, how = domain_nonempty(res, cpu * WALL_FACTOR)
            r.details["domain_nonempty"] = how
            if ok is False:
                r.status = "error"
                r.details["error"] = f"vacuous: {how}"
            elif ok is None:
                r.status = "undecided"
                r.details["reason"] = f"proved, but the domain could not be shown non-empty ({how})"
        record(r)
        if r.status == "refuted" or (r.status == "proved" and r.scope == "domain"):
            decided = decided or name
    return out, res


def _run_one(name, res, claim, lemmas, timeout, opts) -> MethodResult:
    """Run method ``name`` with ``timeout`` CPU seconds (Z3 queries count CPU time, :mod:`.z3check`; the watch
    here also covers what runs between them)."""
    if name in ("z3", "lemmas"):
        with CpuWatch(timeout) as watch:
            r = _run_one_inner(name, res, claim, lemmas, timeout, opts)
        if watch.fired and r.status == "undecided":
            r.details["reason"] = f"timeout: its share of the claim's limit ({timeout:.3g} CPU s) was used up"
        return r
    return _run_one_inner(name, res, claim, lemmas, timeout, opts)


def _run_one_inner(name, res, claim, lemmas, timeout, opts) -> MethodResult:
    if claim.kind == "exists" and name in ("sympy", "bnb", "lemmas"):
        neg = negation(res)  # these methods prove "for all": they check that no point satisfies the formula
        return from_negation(_run_one_inner(name, neg, neg.claim, lemmas, timeout, opts), res)
    t0 = time.monotonic()
    try:
        if name == "z3":
            if claim.kind == "exists":
                return z3_exists(res, timeout)
            return z3_prove(res, timeout)
        if name == "sympy":
            return sympy_prove(res)
        if name == "bnb":
            return bnb_prove(res, opts.bnb_boxes, min(opts.bnb_seconds or BNB_SECONDS, timeout))
        if name == "witness":
            return check_witness(res)
        if name == "lemmas":
            return _lemmas(res, claim, lemmas, timeout)
        if name == "sos":  # a certificate checked by certify.check (ledger/methods/sos.py)
            from ..methods.sos import sos_prove

            return sos_prove(res, timeout)
    except RecursionError:
        return MethodResult(name, "error", time.monotonic() - t0, {"error": "expression too deep"})
    except InvalidClaimError:
        raise
    except Exception as exc:  # any failure inside a method is that method's error, never a verdict
        return MethodResult(name, "error", time.monotonic() - t0, {"error": f"{type(exc).__name__}: {exc}"})
    raise AssertionError(name)


def _lemmas(res: Resolved, claim: Claim, lemmas: dict[str, LemmaInfo], timeout: float) -> MethodResult:
    """``uses``: every used claim proved in this run, and (domain and used claims) => formula proved by Z3
    (``timeout``: CPU seconds)."""
    t0 = time.monotonic()
    c0 = time.process_time()
    hyps = []
    for u in claim.uses:
        info = lemmas.get(u)
        if info is None or info.verdict != "proved":
            why = "not checked in this run" if info is None else f"verdict {info.verdict}"
            return MethodResult("lemmas", "undecided", time.monotonic() - t0,
                                {"uses": claim.uses, "reason": f"used claim {u!r} is not proved ({why})"})
        if info.claim.kind == "exists":
            return MethodResult("lemmas", "undecided", time.monotonic() - t0,
                                {"uses": claim.uses, "reason": f"used claim {u!r} is an exists-claim, not a lemma"})
        lr = resolve(info.claim)
        hyps.append((lr.domain, lr.formula))
    r = z3_prove(res, max(0.01, timeout - (time.process_time() - c0)), name="lemmas", lemmas=hyps)
    r.details["uses"] = list(claim.uses)
    r.seconds = time.monotonic() - t0
    return r


# kept for callers of the former private helpers
_proved, _refuted = proved_by, refuted_by


def check_subclaim(sub: Claim, lemmas, opts, budget: Budget | None = None, on_event: EventHook | None = None,
                   role: str = "") -> ClaimResult:
    """Check a correction / condition: proved or open (refuted if a counterexample is found)."""
    t0 = time.monotonic()
    methods, _ = run_methods(sub, lemmas, opts, budget, on_event, role or sub.id.rsplit(".", 1)[-1])
    return decide_sub(sub, methods, time.monotonic() - t0)


def verify_claim(claim: Claim, lemmas: dict[str, LemmaInfo] | None = None, opts: Options | None = None,
                 budget: Budget | None = None, on_event: EventHook | None = None) -> ClaimResult:
    """Check one claim in this process and decide its verdict (``refuted``/``erratum``/``conditional``/
    ``proved``/``open``).  The claim's limit (``budget``, default: starting now) is shared cooperatively by
    its checks and its correction / condition; only :func:`.worker.verify_all` (a worker process per claim) also
    stops a check that does not return."""
    lemmas = lemmas or {}
    opts = opts or Options()
    t0 = time.monotonic()
    limit = claim_limit(claim, opts)
    if budget is None:
        budget = Budget(limit)
    methods, _ = run_methods(claim, lemmas, opts, budget, on_event, "")
    correction = condition = None
    if claim.correction is not None:
        correction = check_subclaim(claim.correction, lemmas, opts, budget, on_event, "correction")
    if claim.condition is not None:
        condition = check_subclaim(claim.condition, lemmas, opts, budget, on_event, "condition")
    result = decide(claim, methods, correction, condition, time.monotonic() - t0)
    if result.verdict == "open" and (budget.left() <= 2 * _MARGIN or any(map(_timed_out, methods))):
        mark_stopped(result, "timeout", limit=limit)
    return result


def _timed_out(m: MethodResult) -> bool:
    """A method that gave up because its share of the time limit ran out (Z3: reason ``timeout``/``canceled``)."""
    reason = str(m.details.get("reason", ""))
    return m.status == "undecided" and ("timeout" in reason or "canceled" in reason)
