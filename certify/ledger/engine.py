"""Checking claims: run the methods of one claim, decide its verdict (SCHEMA.md), and run a whole ledger in
dependency order, optionally in several processes."""
from __future__ import annotations

import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass

import multiprocessing

from ..errors import InvalidClaimError
from .bnb import bnb_prove
from .cex import PointEvaluator, point_to_strings, random_search
from .claims import Claim
from .exact import sympy_prove
from .loader import dependencies, dependency_order
from .nonempty import domain_nonempty
from .resolve import Resolved, resolve
from .results import ClaimResult, MethodResult
from .witness import check_witness
from .z3check import z3_exists, z3_prove


@dataclass
class Options:
    """Engine options."""

    all_methods: bool = False  # run every method even after the claim is decided
    samples: int = 200  # random-search sample count (0: off)
    timeout: float | None = None  # override every claim's timeout
    bnb_boxes: int | None = None
    bnb_seconds: float | None = None


@dataclass
class LemmaInfo:
    """What a claim needs to know about a claim it uses."""

    verdict: str
    claim: Claim


def _skipped(name: str, by: str) -> MethodResult:
    return MethodResult(name, "skipped", 0.0, {"reason": f"claim already decided by {by}"})


def run_methods(claim: Claim, lemmas: dict[str, LemmaInfo], opts: Options) -> tuple[list[MethodResult], Resolved]:
    """Run the counterexample checks and the claim's methods; stop when decided unless ``opts.all_methods``."""
    res = resolve(claim)
    timeout = opts.timeout or claim.timeout
    out: list[MethodResult] = []
    decided = ""
    if claim.counterexample:
        t0 = time.monotonic()
        point = res.point(claim.counterexample, "counterexample")
        try:
            pc = PointEvaluator(res).check(point)
        except ValueError as exc:
            raise InvalidClaimError(f"claim {claim.id!r}: cannot evaluate the counterexample: {exc}") from None
        cex = point_to_strings(point)
        if pc.counterexample:
            out.append(MethodResult("counterexample", "refuted", time.monotonic() - t0, {"bits": pc.bits},
                                    counterexample=cex))
            decided = "counterexample"
        else:
            out.append(MethodResult("counterexample", "error", time.monotonic() - t0,
                                    {"error": "the recorded counterexample is not confirmed",
                                     "domain_holds": pc.domain, "formula_holds": pc.formula}, counterexample=cex))
    if claim.kind != "exists" and opts.samples and not decided:
        t0 = time.monotonic()
        try:
            pt, why = random_search(res, opts.samples), None
        except ValueError as exc:  # an expression the Arb evaluator does not support
            pt, why = None, f"not evaluable with Arb: {exc}"
        if pt is not None:
            out.append(MethodResult("sampling", "refuted", time.monotonic() - t0, {"samples": opts.samples},
                                    counterexample=point_to_strings(pt)))
            decided = "sampling"
        else:
            d = {"samples": opts.samples} if why is None else {"reason": why}
            out.append(MethodResult("sampling", "undecided", time.monotonic() - t0, d))
    for name in claim.methods:
        if decided and not opts.all_methods:
            out.append(_skipped(name, decided))
            continue
        r = _run_one(name, res, claim, lemmas, timeout, opts)
        if r.status == "proved" and name in ("sympy", "bnb"):
            ok, how = domain_nonempty(res, min(timeout, 2.0))
            r.details["domain_nonempty"] = how
            if ok is False:
                r.status = "error"
                r.details["error"] = f"vacuous: {how}"
            elif ok is None:
                r.status = "undecided"
                r.details["reason"] = f"proved, but the domain could not be shown non-empty ({how})"
        out.append(r)
        if r.status == "refuted" or (r.status == "proved" and r.scope == "domain"):
            decided = decided or name
    return out, res


def _run_one(name, res, claim, lemmas, timeout, opts) -> MethodResult:
    t0 = time.monotonic()
    try:
        if name == "z3":
            if claim.kind == "exists":
                return z3_exists(res, timeout)
            return z3_prove(res, timeout)
        if name == "sympy":
            return sympy_prove(res)
        if name == "bnb":
            return bnb_prove(res, opts.bnb_boxes, opts.bnb_seconds)
        if name == "witness":
            return check_witness(res)
        if name == "lemmas":
            return _lemmas(res, claim, lemmas, timeout)
    except RecursionError:
        return MethodResult(name, "error", time.monotonic() - t0, {"error": "expression too deep"})
    except InvalidClaimError:
        raise
    except Exception as exc:  # any failure inside a method is that method's error, never a verdict
        return MethodResult(name, "error", time.monotonic() - t0, {"error": f"{type(exc).__name__}: {exc}"})
    raise AssertionError(name)


def _lemmas(res: Resolved, claim: Claim, lemmas: dict[str, LemmaInfo], timeout: float) -> MethodResult:
    """``uses``: every used claim proved in this run, and (domain and used claims) => formula proved by Z3."""
    t0 = time.monotonic()
    hyps = []
    for u in claim.uses:
        info = lemmas.get(u)
        if info is None or info.verdict != "proved":
            why = "not checked in this run" if info is None else f"verdict {info.verdict}"
            return MethodResult("lemmas", "undecided", time.monotonic() - t0,
                                {"uses": claim.uses, "reason": f"used claim {u!r} is not proved ({why})"})
        lr = resolve(info.claim)
        hyps.append((lr.domain, lr.formula))
    r = z3_prove(res, timeout, name="lemmas", lemmas=hyps)
    r.details["uses"] = list(claim.uses)
    r.seconds = time.monotonic() - t0
    return r


def _proved(methods: list[MethodResult]) -> MethodResult | None:
    for m in methods:
        if m.status == "proved" and m.scope == "domain":
            return m
    return None


def _refuted(methods: list[MethodResult]) -> MethodResult | None:
    for m in methods:
        if m.status == "refuted":
            return m
    return None


def check_subclaim(sub: Claim, lemmas, opts) -> ClaimResult:
    """Check a correction / condition: proved or open."""
    t0 = time.monotonic()
    methods, _ = run_methods(sub, lemmas, opts)
    p, r = _proved(methods), _refuted(methods)
    verdict = "proved" if p and not r else ("refuted" if r and not p else "open")
    return ClaimResult(sub.id, verdict, "proved", methods, (p or r).name if (p or r) else "",
                       time.monotonic() - t0, r.counterexample if r else None, claim=sub)


def verify_claim(claim: Claim, lemmas: dict[str, LemmaInfo] | None = None, opts: Options | None = None) -> ClaimResult:
    """Check one claim and decide its verdict (``refuted``/``erratum``/``conditional``/``proved``/``open``)."""
    lemmas = lemmas or {}
    opts = opts or Options()
    t0 = time.monotonic()
    methods, _ = run_methods(claim, lemmas, opts)
    proved, refuted = _proved(methods), _refuted(methods)
    errors = [f"{m.name}: {m.details.get('error')}" for m in methods if m.status == "error"]
    result = ClaimResult(claim.id, "open", claim.expected, methods, claim=claim, errors=errors)
    if proved and refuted:
        errors.append(f"inconsistent: {proved.name} proved it and {refuted.name} refuted it")
        result.verdict, result.decided_by = "open", ""
    elif refuted:
        result.verdict, result.decided_by = "refuted", refuted.name
        result.counterexample = refuted.counterexample
    elif proved:
        result.verdict, result.decided_by = "proved", proved.name
    if claim.correction is not None:
        result.correction = check_subclaim(claim.correction, lemmas, opts)
    if claim.condition is not None:
        result.condition = check_subclaim(claim.condition, lemmas, opts)
    if result.verdict == "refuted":
        if result.correction is not None and result.correction.verdict == "proved":
            result.verdict = "erratum"
            result.decided_by = f"{refuted.name} + correction by {result.correction.decided_by}"
        elif result.condition is not None and result.condition.verdict == "proved":
            result.verdict = "conditional"
            result.decided_by = f"{refuted.name} + condition by {result.condition.decided_by}"
    result.seconds = time.monotonic() - t0
    result.evidence = evidence(result)
    return result


def evidence(result: ClaimResult) -> dict:
    """Timings, box counts, Z3 answers and certificates of a claim's checks."""
    ev: dict = {"seconds": round(result.seconds, 4), "decided_by": result.decided_by}
    for m in result.methods:
        if m.status == "skipped":
            continue
        item = {"result": m.status, "seconds": round(m.seconds, 4)}
        for k in ("boxes", "closed", "discarded", "unresolved", "negation", "hypotheses", "certificate",
                  "certificate_path", "reason", "error", "samples"):
            if k in m.details:
                item[k] = m.details[k]
        ev[m.name] = item
    return ev


def _work(claim: Claim, lemmas: dict[str, LemmaInfo], opts: Options) -> ClaimResult:
    return verify_claim(claim, lemmas, opts)


def verify_all(claims: list[Claim], opts: Options | None = None, jobs: int = 1, progress=None) -> list[ClaimResult]:
    """Check ``claims`` in dependency order; ``jobs > 1`` uses a process pool.  Results keep the input order."""
    opts = opts or Options()
    ordered = dependency_order(claims)
    by_id = {c.id: c for c in claims}
    done: dict[str, ClaimResult] = {}

    def lemma_info(c: Claim) -> dict[str, LemmaInfo]:
        return {u: LemmaInfo(done[u].verdict, by_id[u]) for u in dependencies(c) if u in done}

    if jobs <= 1:
        for c in ordered:
            done[c.id] = verify_claim(c, lemma_info(c), opts)
            if progress:
                progress(done[c.id])
    else:
        # forkserver: workers are forked from a clean single-threaded server that has imported the engine
        # once (plain fork from a process running a progress-bar thread can deadlock)
        try:
            ctx = multiprocessing.get_context("forkserver")
            ctx.set_forkserver_preload(["certify.ledger.engine"])
        except ValueError:
            ctx = multiprocessing.get_context("spawn")
        pending = list(ordered)
        running = {}
        with ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
            while pending or running:
                ready = [c for c in pending if all(u in done or u not in by_id for u in dependencies(c))]
                for c in ready:
                    pending.remove(c)
                    running[pool.submit(_work, c, lemma_info(c), opts)] = c
                if not running:
                    break
                finished, _ = wait(list(running), return_when=FIRST_COMPLETED)
                for fut in finished:
                    c = running.pop(fut)
                    r = fut.result()
                    r.claim = c
                    done[c.id] = r
                    if progress:
                        progress(r)
    return [done[c.id] for c in claims if c.id in done]
