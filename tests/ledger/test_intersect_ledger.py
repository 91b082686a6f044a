"""proofs/claims/intersect.toml: the float error bounds of certify.intersect load, are in the built-in ledger,
every recorded verdict is "proved" and holds, and their mutants (the underflow term of the strip test dropped,
more de Casteljau levels than MAX_LEVELS, up() without its offset, the interior test without up()) are refuted
with confirmed counterexamples. The whole file is also checked with the rest of the ledger by
tests/ledger/test_paper_ledger.py."""
from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import pytest

from certify.kernel import fp
from certify.ledger import load_claims, load_file, verify_all, verify_claim
from certify.ledger.language.loader import with_dependencies
from ledger_mutants import FAST, mutant, refuted_with_confirmed_counterexample

FILE = Path(__file__).resolve().parents[2] / "proofs" / "claims" / "intersect.toml"


@pytest.fixture(scope="module")
def claims():
    return {c.id: c for c in load_file(FILE)}


def test_file_covers_the_float_arguments(claims):
    ids = set(claims)
    for needed in ("intersect.fp.up.lemma", "intersect.fp.ball.add", "intersect.fp.ball.mul", "intersect.fp.ball.ends",
                   "intersect.fp.ball.of", "intersect.floats.exy.fast", "intersect.floats.exy.fast_rational",
                   "intersect.floats.exy.fast_float_data", "intersect.floatproof.moved", "intersect.screen.no_loop",
                   "intersect.floats.exy.exact", "intersect.floats.bound_rounding", "intersect.floats.rescale",
                   "intersect.floatsearch.casteljau_step", "intersect.floatsearch.levels",
                   "intersect.floatsearch.levels.cap", "intersect.floatsearch.point_error",
                   "intersect.floatsearch.hull", "intersect.floatsearch.strip.rounding",
                   "intersect.floatsearch.strip.move", "intersect.floatsearch.strip.prune",
                   "intersect.floatproof.interior", "intersect.floatproof.weights"):
        assert needed in ids
    assert all(c.expected == "proved" for c in claims.values())


def test_the_built_in_ledger_includes_the_file():
    ids = {c.id for c in load_claims(parse=False)}
    assert {c.id for c in load_file(FILE)} <= ids


# Z3 needs about 30 s CPU for this one (and the lemma on it waits for it): checked under -m slow only
SLOW = {"intersect.floatsearch.casteljau_step.rounding", "intersect.floatsearch.casteljau_step"}


@pytest.mark.slow
def test_every_verdict_as_recorded(claims):
    results = verify_all(list(claims.values()), jobs=2)
    wrong = [(r.id, r.verdict, r.expected) for r in results if r.verdict != r.expected]
    assert not wrong


#: one claim of each kernel the default run checks (with what they use); every claim runs under -m slow
KEY = ("intersect.fp.up.lemma", "intersect.fp.ball.mul", "intersect.floats.exy.fast",
       "intersect.floatsearch.strip.prune", "intersect.screen.crossing")


@pytest.mark.parametrize("which", ["key", pytest.param("all", marks=pytest.mark.slow)])
def test_every_quick_verdict_as_recorded(claims, which):
    quick = [c for c in claims.values() if c.id not in SLOW and not set(c.raw.get("uses", ())) & SLOW]
    assert len(quick) >= len(claims) - len(SLOW)
    if which == "key":
        assert set(KEY) <= {c.id for c in quick}
        quick = with_dependencies(quick, list(KEY))
    results = verify_all(quick, jobs=1)
    wrong = [(r.id, r.verdict, r.expected) for r in results if r.verdict != r.expected]
    assert not wrong


def test_the_cap_is_the_kernel_s_constants(claims):
    dom = claims["intersect.floatsearch.levels.cap"].raw["domain"]
    assert f"Eq(L, {fp.MAX_LEVELS})" in dom
    g2 = [d for d in dom if d.startswith("Eq(g2, ")]
    assert len(g2) == 1 and Fraction(int(g2[0][7:].split("/")[0]), 2 ** 104) == Fraction(fp.GAMMA2)
    assert "Eq(SAFE, 1 + 2**-40)" in dom and Fraction(fp.SAFE) == 1 + Fraction(1, 2 ** 40)


def test_the_strip_rounding_without_its_underflow_term_is_refuted(claims):
    c = claims["intersect.floatsearch.strip.products"]
    refuted_with_confirmed_counterexample(mutant(c, formula="Abs(ch - (P1 - P2)) <= 5/2*u*S"))


def test_more_levels_than_the_cap_are_refuted(claims):
    c = claims["intersect.floatsearch.levels.cap"]
    r = verify_claim(mutant(c, domain=[d.replace("Eq(L, 4000)", "Eq(L, 5000)") for d in c.raw["domain"]]), opts=FAST)
    assert r.verdict == "refuted"


def test_up_without_its_offset_is_refuted(claims):
    c = claims["intersect.fp.up.rounding"]
    refuted_with_confirmed_counterexample(
        mutant(c, domain=[d.replace("Eq(C, 2**-1060)", "Eq(C, 0)") for d in c.raw["domain"]]))


def test_the_interior_test_without_up_is_refuted(claims):
    c = claims["intersect.floatproof.interior"]
    refuted_with_confirmed_counterexample(
        mutant(c, domain=[d.replace("R >= (x + 3*eta)*(1 + 13*u)", "R >= x") for d in c.raw["domain"]]))
