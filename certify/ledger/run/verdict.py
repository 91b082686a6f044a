"""Verdicts from method results (SCHEMA.md, "Verdicts"), by the same rules for a claim checked to the end
and for one stopped early (at its time limit, by a crash or an interrupt): then only the methods that
finished count, and the claim records why it stopped."""
from __future__ import annotations

from ..language.claims import Claim
from ..results import ClaimResult, MethodResult

#: Why a claim's checks did not run to the end (``evidence["stopped"]["reason"]``, JSON ``reason``).
STOP_REASONS = ("timeout", "worker died", "error", "interrupted", "not run")


def proved_by(methods: list[MethodResult]) -> MethodResult | None:
    """The first method that proved the claim on its whole domain."""
    for m in methods:
        if m.status == "proved" and m.scope == "domain":
            return m
    return None


def refuted_by(methods: list[MethodResult]) -> MethodResult | None:
    """The first method that found a certified counterexample."""
    for m in methods:
        if m.status == "refuted":
            return m
    return None


def decide_sub(sub: Claim, methods: list[MethodResult], seconds: float) -> ClaimResult:
    """A correction / condition: proved, refuted or open."""
    p, r = proved_by(methods), refuted_by(methods)
    verdict = "proved" if p and not r else ("refuted" if r and not p else "open")
    return ClaimResult(sub.id, verdict, "proved", methods, (p or r).name if (p or r) else "", seconds,
                       r.counterexample if r else None, claim=sub)


def decide(claim: Claim, methods: list[MethodResult], correction: ClaimResult | None,
           condition: ClaimResult | None, seconds: float) -> ClaimResult:
    """The verdict of ``claim`` (``refuted``/``erratum``/``conditional``/``proved``/``open``) from its
    methods' results and those of its correction / condition (``None``: not checked)."""
    proved, refuted = proved_by(methods), refuted_by(methods)
    errors = [f"{m.name}: {m.details.get('error')}" for m in methods if m.status == "error"]
    result = ClaimResult(claim.id, "open", claim.expected, methods, claim=claim, errors=errors,
                         correction=correction, condition=condition)
    if proved and refuted:
        errors.append(f"inconsistent: {proved.name} proved it and {refuted.name} refuted it")
    elif refuted:
        result.verdict, result.decided_by = "refuted", refuted.name
        result.counterexample = refuted.counterexample
        if correction is not None and correction.verdict == "proved":
            result.verdict = "erratum"
            result.decided_by = f"{refuted.name} + correction by {correction.decided_by}"
        elif condition is not None and condition.verdict == "proved":
            result.verdict = "conditional"
            result.decided_by = f"{refuted.name} + condition by {condition.decided_by}"
    elif proved:
        result.verdict, result.decided_by = "proved", proved.name
    result.seconds = seconds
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
    old = result.evidence.get("stopped") if result.evidence else None
    if old:
        ev["stopped"] = old
    return ev


def mark_stopped(result: ClaimResult, reason: str, **detail) -> ClaimResult:
    """Record that the checks of ``result`` stopped early (``reason`` in :data:`STOP_REASONS`)."""
    assert reason in STOP_REASONS, reason
    result.evidence["stopped"] = {"reason": reason, **detail}
    return result


def stop_reason(result: ClaimResult) -> str | None:
    """Why the checks of ``result`` stopped early, or ``None`` if they ran to the end."""
    st = (result.evidence or {}).get("stopped")
    return st["reason"] if st else None


def partial(claim: Claim, events: list[tuple[str, object]], running: tuple[str, str] | None, seconds: float,
            reason: str, **detail) -> ClaimResult:
    """The result of a claim whose checks were stopped: ``events`` are the ``(role, MethodResult)`` pairs that
    finished (role ``""`` for the claim, ``"correction"``/``"condition"``), ``running`` the ``(role, method)``
    that was running.  Only finished methods count; the stopped method is recorded as undecided."""
    by_role: dict[str, list[MethodResult]] = {"": [], "correction": [], "condition": []}
    for role, m in events:
        by_role.setdefault(role, []).append(m)
    note = {"timeout": f"stopped at the claim's time limit ({detail.get('limit', '?')} s)",
            "worker died": f"the worker process died ({detail.get('exit', '?')})",
            "error": f"the engine failed ({detail.get('error', '?')})",
            "interrupted": "the run was interrupted", "not run": "the run was interrupted"}[reason]
    if running is not None:
        role, name = running
        by_role.setdefault(role, []).append(MethodResult(name, "undecided", 0.0, {"reason": f"{reason}: {note}"}))
    elif not events:
        by_role[""].append(MethodResult("engine", "undecided", 0.0, {"reason": f"{reason}: {note}"}))
    subs = {}
    for role, sub in (("correction", claim.correction), ("condition", claim.condition)):
        subs[role] = decide_sub(sub, by_role[role], 0.0) if sub is not None and by_role[role] else None
    result = decide(claim, by_role[""], subs["correction"], subs["condition"], seconds)
    return mark_stopped(result, reason, **detail)
