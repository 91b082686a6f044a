"""SMT-LIB export and the cvc5 re-check (certify/ledger/smt.py)."""
from __future__ import annotations

from certify.ledger import claim_from_dict, verify_claim
from certify.ledger.run.engine import Options
from certify.ledger.results import ClaimResult, MethodResult
from certify.ledger.run import smt

H2 = "Eq(h2, 2*w1*d1*t*(1-t)/((1-t)**2 + 2*w1*t*(1-t) + t**2))"


def _claim(formula):
    return claim_from_dict({"id": "s", "where": "w", "statement": "s", "formula": formula,
                            "domain": ["t >= 0", "t <= 1", "w1 > 0", "d1 >= 0", H2], "expected": "proved",
                            "methods": ["z3"]}, "test")


def test_export_writes_negation_and_hypothesis_queries(tmp_path):
    r = verify_claim(_claim("h2 <= w1*d1/(1 + w1)"), opts=Options(samples=0))
    paths = smt.export([r], tmp_path)
    names = sorted(p.name for p in paths)
    assert names == ["s.z3.hyp.smt2", "s.z3.smt2"]
    for p in paths:
        text = p.read_text()
        assert text.startswith("(set-logic QF_NRA)") and "(check-sat)" in text
    assert smt.cvc5_check((tmp_path / "s.z3.smt2").read_text(), 10) == "unsat"
    assert smt.cvc5_check((tmp_path / "s.z3.hyp.smt2").read_text(), 10) == "sat"


def test_recheck_reports_agreement_and_disagreement():
    r = verify_claim(_claim("h2 <= w1*d1/(1 + w1)"), opts=Options(samples=0))
    rep = smt.recheck([r], timeout=10)
    assert {x["status"] for x in rep} == {"agree"}
    # a forged Z3 answer must show up as a disagreement
    m = r.methods[-1]
    m.details["negation"] = "sat"
    rep = smt.recheck([r], timeout=10)
    assert any(x["status"] == "DISAGREE" and x["query"] == "neg" for x in rep)


def test_cvc5_unknown_or_timeout_is_not_a_disagreement():
    text = ("(set-logic QF_NRA)\n(declare-fun x () Real)\n(declare-fun y () Real)\n"
            "(assert (= (* x x x x x x x) (+ (* y y y y y) 3)))\n(assert (> (* x y) 1000000))\n(check-sat)\n")
    res = ClaimResult("hard", "open", None, [MethodResult("z3", "undecided", 0.0, {"negation": "unknown"},
                                                          smt2={"neg": text})])
    rep = smt.recheck([res], timeout=0.2)
    assert rep[0]["status"] in ("z3-unknown", "cvc5-unknown", "agree")
    assert rep[0]["status"] != "DISAGREE"
