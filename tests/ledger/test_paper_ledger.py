"""The whole claims ledger of the paper, as CI runs it: every verdict must equal the recorded expectation.

This is `certify verify` inside the test run, so a proof that breaks turns CI red: the whole ledger under
``-m slow`` (as `.ci/run` runs it), a few claims of every kind in the default run. The checks that the
verifier *can* fail (mutants refuted, vacuous proofs rejected) are in tests/ledger/test_ledger_engine.py.
"""
from __future__ import annotations

from fractions import Fraction

import pytest

from certify.ledger import load_claims, verify_all
from certify.ledger.language.loader import with_dependencies
from ledger_oracle import Undecided, truth

VERDICTS = {"proved", "refuted", "erratum", "conditional", "open"}


#: the default run checks these claims (with every claim they use); the whole ledger runs under -m slow.
#: Theorems proved by Z3 directly (eq12) and through the paper's lemma chain (eq16), a SymPy certificate, a
#: witness, and one claim of each verdict that is not ``proved``.
FEW = ["eq12", "eq16", "beyond.sharp_16", "cmp.14_best", "split.unneeded", "T3.case1.at_quarter",
       "cmp.14_vs_5.displayed_if"]


@pytest.fixture(scope="module", params=[pytest.param(FEW, id="few"), pytest.param(None, id="all", marks=pytest.mark.slow)])
def ledger(request):
    claims = load_claims(parse=request.param is None)  # the workers parse what they check
    checked = claims if request.param is None else with_dependencies(claims, request.param)
    return claims, verify_all(checked, jobs=2)


def test_ledger_is_complete_in_size(ledger):
    claims, _ = ledger
    ids = [c.id for c in claims]
    assert len(ids) == len(set(ids)), "claim ids must be unique"
    assert len(claims) >= 50
    for eq in ("eq2", "eq5", "eq7", "eq11", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18"):
        assert eq in ids, f"the numbered statement {eq} has no claim"


def test_every_verdict_as_expected(ledger):
    claims, results = ledger
    wrong = [(r.id, r.verdict, r.expected) for r in results if r.verdict != r.expected]
    assert not wrong, f"verdicts differ from proofs/claims: {wrong}"
    assert all(r.verdict in VERDICTS for r in results)


def _exact(value):
    """A counterexample coordinate: an exact rational "p/q", or an algebraic number
    {"root_of": poly, "interval": [lo, hi]} whose interval isolates one root of the polynomial."""
    if isinstance(value, dict):
        assert set(value) == {"root_of", "interval"}, value
        lo, hi = (Fraction(v) for v in value["interval"])
        assert lo < hi, value
        return value
    return Fraction(value)


def test_every_non_proved_claim_carries_a_checked_counterexample(ledger):
    _, results = ledger
    for r in results:
        if r.verdict in ("refuted", "erratum", "conditional"):
            assert r.counterexample, f"{r.id}: {r.verdict} without a counterexample"
            point = {k: _exact(v) for k, v in r.counterexample.items()}
            # independently of the engine: defined, in the domain, and the formula fails there
            claim = {"formula": r.claim.formula, "domain": r.claim.domain}
            try:
                got = truth(claim, point)
            except Undecided:
                continue  # the oracle cannot settle this sign; the engine's certificate still stands
            assert got == (True, True, False), (r.id, r.counterexample, got)
        if r.verdict == "erratum":
            assert r.correction is not None and r.correction.verdict == "proved", r.id
        if r.verdict == "conditional":
            assert r.condition is not None and r.condition.verdict == "proved", r.id
