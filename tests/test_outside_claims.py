"""The outside-claims benchmark as a test (issue 7, Build 5): claims from the literature and their false
mutants (benchmarks/outside_claims/), each with its known truth.  No claim may get a wrong verdict (a true
claim refuted, a false claim proved); every recorded falsifying point is checked independently of certify.

Known shortcomings are marked xfail(strict=True) with the defect class of issue 7 they belong to: once the
semantic half of that issue fixes them, these tests pass unexpectedly and turn the suite red, so the mark
is removed.
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from certify.ledger.loader import load_claims
from certify.ledger.options import Options
from certify.ledger.worker import run_claims

ROOT = Path(__file__).resolve().parents[1]
DIR = ROOT / "benchmarks" / "outside_claims"
FILES = sorted(DIR.glob("*.toml"))

CLASS2 = "issue 7 defect class 2 (definedness collected after SymPy's automatic simplification)"
CLASS8 = "issue 7 defect class 8 (a claim false only at an irrational point needs an algebraic counterexample)"
WRONG_NOW = {"def.sqrt_sq": CLASS2, "def.exists_cancel": CLASS2, "def.or_sqrt": CLASS2}
OPEN_NOW = {"irr.sq2": CLASS8, "irr.golden": CLASS8, "irr.tangent": CLASS8, "irr.cbrt": CLASS8}


def _source():
    spec = importlib.util.spec_from_file_location("make_claims", DIR / "make_claims.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def outcome():
    claims = load_claims([str(f) for f in FILES], parse=False)
    results = run_claims(claims, Options(), jobs=2)
    return {r.id: r for r in results}, {c.id: c for c in claims}


def _ids():
    return [c.id for c in load_claims([str(f) for f in FILES], parse=False)]


def test_corpus_size_and_balance():
    claims = load_claims([str(f) for f in FILES], parse=False)
    assert len(claims) >= 100
    truths = [c.expected for c in claims]
    assert truths.count("proved") >= 40 and truths.count("refuted") >= 60
    assert all(c.note.startswith("Source: ") for c in claims)
    assert all("Known false" in c.note for c in claims if c.expected == "refuted")


def test_toml_files_are_generated_from_their_checked_source():
    mod = _source()
    rendered = mod.render()
    assert sorted(rendered) == [f.name for f in FILES]
    for name, text in rendered.items():
        assert (DIR / name).read_text() == text, f"{name} is out of date: run make_claims.py"


def test_recorded_points_falsify_the_false_claims():
    # exact SymPy evaluation, independent of certify's parser and engine
    mod = _source()
    checked = 0
    for d in mod.false_claims():
        if d["_cex"]:
            mod.check(d)
            checked += 1
    assert checked >= 60


def _param(cid, table):
    if cid in table:
        return pytest.param(cid, marks=pytest.mark.xfail(strict=True, reason=table[cid]))
    return cid


@pytest.mark.parametrize("cid", [_param(c, WRONG_NOW) for c in _ids()])
def test_no_wrong_verdict(outcome, cid):
    results, claims = outcome
    r, truth = results[cid], claims[cid].expected
    if truth == "proved":
        assert r.verdict in ("proved", "open"), f"true claim {cid} {r.verdict}: {r.counterexample}"
    else:
        assert r.verdict in ("refuted", "open"), f"false claim {cid} proved by {r.decided_by}"


@pytest.mark.parametrize("cid", [_param(c, {**WRONG_NOW, **OPEN_NOW}) for c in _ids()])
def test_verdict_is_the_truth(outcome, cid):
    results, claims = outcome
    assert results[cid].verdict == claims[cid].expected, (results[cid].verdict, results[cid].decided_by)
