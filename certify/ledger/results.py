"""Result records: one per method run (:class:`MethodResult`) and one per claim (:class:`ClaimResult`)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

STATUSES = ("proved", "refuted", "undecided", "error", "skipped")


@dataclass
class MethodResult:
    """Outcome of one method on one claim.

    ``status``: ``proved`` (the method certifies the formula on the region in ``scope``), ``refuted`` (it found a
    certified counterexample, in ``counterexample``), ``undecided``, ``error`` (e.g. vacuous hypotheses), or
    ``skipped`` (not run because an earlier method decided the claim).  ``scope`` is ``"domain"`` when the
    method covers the whole domain, ``"box"`` when only the stated compact box.
    """

    name: str
    status: str
    seconds: float = 0.0
    details: dict[str, Any] = field(default_factory=dict)
    counterexample: dict | None = None  # {var: "p/q" | {"root_of": "x**2 - 2", "interval": [lo, hi]}}
    scope: str = "domain"
    smt2: dict[str, str] = field(default_factory=dict)  # label -> SMT-LIB2 text of the queries

    def to_json(self) -> dict:
        """JSON-ready dict (``result`` is the status)."""
        out = {"name": self.name, "result": self.status, "seconds": round(self.seconds, 4), "scope": self.scope}
        out.update(self.details)
        if self.counterexample:
            out["counterexample"] = self.counterexample
        return out


@dataclass
class ClaimResult:
    """Verdict of one claim with every method's result and the evidence."""

    id: str
    verdict: str
    expected: str | None
    methods: list[MethodResult] = field(default_factory=list)
    decided_by: str = ""
    seconds: float = 0.0
    counterexample: dict | None = None
    evidence: dict[str, Any] = field(default_factory=dict)
    correction: "ClaimResult | None" = None
    condition: "ClaimResult | None" = None
    errors: list[str] = field(default_factory=list)
    claim: Any = None

    @property
    def matches(self) -> bool:
        """Whether the verdict equals ``expected`` (True when nothing is expected)."""
        return self.expected is None or self.verdict == self.expected
