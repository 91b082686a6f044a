"""The outside-claims benchmark as a test (issue 7, Build 5): claims from the literature and their false
mutants (benchmarks/outside_claims/), each with its known truth.  No claim may get a wrong verdict (a true
claim refuted, a false claim proved), every claim gets its true verdict, and every falsifying point — the
recorded ones and those the engine returns, rational or algebraic — is checked independently of certify.

The claims that once exposed defect classes 2 (definedness after SymPy's simplification: ``def.sqrt_sq``,
``def.exists_cancel``, ``def.or_sqrt``) and 8 (false only at an irrational point: ``irr.*``) are ordinary
cases here, with their verdicts and counterexamples checked like every other; so are ``syntax.toml`` (every
literal form, line ends ``\\n`` / ``\\r\\n`` / ``\\r`` and comments inside formulas) and ``exists.toml``
(exists-claims decided by sympy, bnb, lemmas and z3, true and false).

The default run checks one claim of every file, true and false in turn (:data:`QUICK`); the whole
corpus runs under ``-m slow``.
"""
from __future__ import annotations

import importlib.util
from fractions import Fraction
from pathlib import Path

import pytest

from certify.ledger.language.loader import load_claims, with_dependencies
from certify.ledger.options import Options
from certify.ledger.run.worker import run_claims
from ledger_oracle import Undecided, truth  # the engine-independent evaluator of claim texts (tests/)
from subsets import selected_params

ROOT = Path(__file__).resolve().parents[2]
DIR = ROOT / "benchmarks" / "outside_claims"
FILES = sorted(DIR.glob("*.toml"))


#: claims false only at irrational points: the engine must refute them with an exact algebraic counterexample
IRRATIONAL = ("irr.sq2", "irr.golden", "irr.tangent", "irr.cbrt")


def _source():
    spec = importlib.util.spec_from_file_location("make_claims", DIR / "make_claims.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def outcome(request):
    claims = load_claims([str(f) for f in FILES], parse=False)
    wanted = selected_params(request, "cid")  # the claims of the selected tests (None: all)
    results = run_claims(claims if wanted is None else with_dependencies(claims, sorted(wanted)), Options(), jobs=2)
    return {r.id: r for r in results}, {c.id: c for c in claims}


def _ids():
    return [c.id for c in load_claims([str(f) for f in FILES], parse=False)]


def _quick():
    """One claim of every file: the first true one and the first false one of alternate files."""
    out = set()
    for k, f in enumerate(FILES):
        claims = load_claims([str(f)], parse=False)
        truth = ("proved", "refuted")[k % 2]
        out.add(next(c.id for c in claims if c.expected == truth))
    return out


QUICK = _quick()


def _cids(ids):
    return [pytest.param(c, marks=() if c in QUICK else pytest.mark.slow) for c in ids]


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


@pytest.mark.parametrize("first", [20, pytest.param(None, marks=pytest.mark.slow)], ids=["first 20", "all"])
def test_recorded_points_falsify_the_false_claims(first):
    # exact SymPy evaluation, independent of certify's parser and engine
    mod = _source()
    recorded = [d for d in mod.false_claims() if d["_cex"]]
    assert len(recorded) >= 60
    for d in recorded[:first]:
        mod.check(d)


@pytest.mark.parametrize("cid", _cids(_ids()))
def test_no_wrong_verdict(outcome, cid):
    results, claims = outcome
    r, truth = results[cid], claims[cid].expected
    if truth == "proved":
        assert r.verdict in ("proved", "open"), f"true claim {cid} {r.verdict}: {r.counterexample}"
    else:
        assert r.verdict in ("refuted", "open"), f"false claim {cid} proved by {r.decided_by}"


@pytest.mark.parametrize("cid", _cids(_ids()))
def test_verdict_is_the_truth(outcome, cid):
    results, claims = outcome
    assert results[cid].verdict == claims[cid].expected, (results[cid].verdict, results[cid].decided_by)


def _point(cex: dict) -> dict:
    return {k: (v if isinstance(v, dict) else Fraction(v)) for k, v in cex.items()}


@pytest.mark.slow
def test_every_counterexample_the_engine_returns_falsifies_the_claim(outcome):
    results, claims = outcome
    checked = undecided = 0
    for cid, r in results.items():
        if r.verdict != "refuted" or claims[cid].kind == "exists":
            continue
        assert r.counterexample, f"{cid}: refuted without a counterexample"
        c = claims[cid]
        try:
            got = truth({"formula": c.formula, "domain": c.domain}, _point(r.counterexample))
        except Undecided:
            undecided += 1
            continue
        assert got == (True, True, False), (cid, r.counterexample, got)
        checked += 1
    assert checked >= 100 and undecided <= 5, (checked, undecided)


@pytest.mark.parametrize("cid", _cids(IRRATIONAL))
def test_false_only_at_an_irrational_point_is_refuted_algebraically(outcome, cid):
    results, _ = outcome
    r = results[cid]
    assert r.verdict == "refuted"
    assert any(isinstance(v, dict) and "root_of" in v for v in r.counterexample.values()), r.counterexample
