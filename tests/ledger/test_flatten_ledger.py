"""proofs/claims/flatten.toml: the claims that make certify.flatten sound load, the key ones are proved, and
their mutants (the overshoot term dropped, the Peano constant or the Green function changed, the in-range
condition dropped, the count's 8 made 9) are refuted with confirmed counterexamples.
The whole file is also checked with the rest of the ledger by tests/ledger/test_paper_ledger.py."""
from __future__ import annotations

from pathlib import Path

import pytest

from certify.ledger import load_file, verify_claim
from ledger_mutants import FAST, mutant, refuted_with_confirmed_counterexample

FILE = Path(__file__).resolve().parents[2] / "proofs" / "claims" / "flatten.toml"


@pytest.fixture(scope="module")
def claims():
    return {c.id: c for c in load_file(FILE)}


def test_file_covers_the_soundness_argument(claims):
    ids = set(claims)
    for needed in ("flatten.segment.in_range.2d", "flatten.segment.overshoot.2d", "flatten.accept.2d",
                   "flatten.accept.scalar", "flatten.stadium_convex", "flatten.hull.convex",
                   "flatten.optimal.certificate", "flatten.apriori.count"):
        assert needed in ids
    for n in (2, 3, 4):
        assert f"flatten.apriori.peano.n{n}" in ids and f"flatten.apriori.kernel.n{n}" in ids
    for n in range(2, 7):
        assert f"flatten.bernstein.split_left.n{n}" in ids and f"flatten.hull.weights.n{n}" in ids
    assert all(c.expected == "proved" for c in claims.values())


@pytest.mark.parametrize("cid", ["flatten.segment.scalar.overshoot", "flatten.apriori.peano.n3",
                                 "flatten.apriori.kernel.n4", "flatten.bernstein.split_right.n3"])
def test_key_claims_are_proved(claims, cid):
    assert verify_claim(claims[cid], opts=FAST).verdict == "proved"


def test_overshoot_without_its_term_is_refuted(claims):
    c = claims["flatten.segment.scalar.overshoot"]
    refuted_with_confirmed_counterexample(mutant(c, formula=c.raw["formula"].replace(" + o**2", "")))


def test_in_range_without_the_projection_test_is_refuted(claims):
    c = claims["flatten.segment.scalar.in_range"]
    dom = [d for d in c.raw["domain"] if d not in ("0 <= p", "p <= vv")]
    refuted_with_confirmed_counterexample(mutant(c, domain=dom))


def test_a_smaller_peano_constant_is_refuted(claims):
    c = claims["flatten.apriori.kernel.n3"]
    refuted_with_confirmed_counterexample(mutant(c, formula=c.raw["formula"].replace("<= 3/4", "<= 7/10")))


def test_a_wrong_green_function_is_refuted(claims):
    c = claims["flatten.apriori.peano.n3"]
    dom = [d.replace("Eq(g0, ", "Eq(g0, 11/10*") if d.startswith("Eq(g0,") else d for d in c.raw["domain"]]
    r = verify_claim(mutant(c, domain=dom), opts=FAST)
    assert r.verdict == "refuted"


def test_the_count_with_a_weaker_constant_is_refuted(claims):
    c = claims["flatten.apriori.count"]
    refuted_with_confirmed_counterexample(
        mutant(c, domain=[d.replace("8*eps", "9*eps") for d in c.raw["domain"]]))
