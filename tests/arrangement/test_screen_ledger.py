"""The ledger claims of arrange's float screens (proofs/claims/intersect.toml, ``intersect.screen.*``) hold,
and their mutants — the conversion radius without the underflow term, hulls that only touch, a coefficient
allowed to vanish, orientations of one sign, a wrong discriminant — are refuted with confirmed counterexamples."""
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
                           "intersect.screen.crossing", "intersect.screen.no_loop"}
    for c in claims.values():
        assert verify_claim(c, opts=FAST).verdict == "proved", c.id


MUTANTS = [  # (claim, domain text, its replacement)
    ("intersect.screen.point", "r >= u*Abs(m) + eta", "r >= u*Abs(m)"),  # no underflow term
    ("intersect.screen.separated", "H < L", "H <= L"),  # hulls that touch
    ("intersect.screen.monotone", "c1 > 0", "c1 >= 0"),  # a coefficient that may vanish
    ("intersect.screen.crossing", "o2 < 0", "o2 > 0"),  # orientations of one sign
    ("intersect.screen.no_loop", "Eq(D, sigma**2 - 4*p)", "Eq(D, sigma**2 - 3*p)"),  # a wrong discriminant
]


@pytest.mark.parametrize("cid, old, new", MUTANTS, ids=[m[0] for m in MUTANTS])
def test_mutants_are_refuted(claims, cid, old, new):
    c = claims[cid]
    assert old in c.raw["domain"]
    refuted_with_confirmed_counterexample(mutant(c, domain=[new if d == old else d for d in c.raw["domain"]]))
