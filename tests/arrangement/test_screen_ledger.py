"""The ledger claims of arrange's float screens (proofs/claims/intersect.toml, ``intersect.screen.*``) hold,
and their mutants — the conversion radius without the underflow term, hulls that only touch, a coefficient
allowed to vanish, orientations of one sign — are refuted with confirmed counterexamples."""
from __future__ import annotations

from pathlib import Path

import pytest

from certify.ledger import load_file, verify_claim
from ledger_mutants import FAST, mutant, refuted_with_confirmed_counterexample

FILE = Path(__file__).resolve().parents[2] / "proofs" / "claims" / "intersect.toml"


@pytest.fixture(scope="module")
def claims():
    return {c.id: c for c in load_file(FILE) if c.id.startswith("intersect.screen.")}


def test_the_screen_claims_are_proved(claims):
    assert set(claims) == {"intersect.screen.point", "intersect.screen.separated", "intersect.screen.monotone",
                           "intersect.screen.crossing"}
    for c in claims.values():
        assert verify_claim(c, opts=FAST).verdict == "proved", c.id


def test_the_conversion_without_the_underflow_term_is_refuted(claims):
    c = claims["intersect.screen.point"]
    refuted_with_confirmed_counterexample(
        mutant(c, domain=[d.replace("r >= u*Abs(m) + eta", "r >= u*Abs(m)") for d in c.raw["domain"]]))


def test_touching_hulls_are_not_separated(claims):
    c = claims["intersect.screen.separated"]
    refuted_with_confirmed_counterexample(mutant(c, domain=[d.replace("H < L", "H <= L") for d in c.raw["domain"]]))


def test_a_vanishing_coefficient_is_refuted(claims):
    c = claims["intersect.screen.monotone"]
    refuted_with_confirmed_counterexample(mutant(c, domain=[d.replace("c1 > 0", "c1 >= 0").replace("c0 > 0", "c0 >= 0")
                                                            .replace("c2 > 0", "c2 >= 0") for d in c.raw["domain"]]))


def test_orientations_of_one_sign_give_no_crossing(claims):
    c = claims["intersect.screen.crossing"]
    refuted_with_confirmed_counterexample(mutant(c, domain=[d.replace("o2 < 0", "o2 > 0") for d in c.raw["domain"]]))
