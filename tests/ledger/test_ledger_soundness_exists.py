"""Exists-claims (issue 18, classes 3 and 4): every method decides ``∃x ∈ D: F`` by its own meaning or not at
all.  A proof needs a point that counts where F holds (checked against the claim as a witness); a refutation
needs a proof that no point of the domain satisfies F.  A point where F fails never refutes an exists-claim,
so a recorded ``counterexample`` on one is bad input.

The truth of every claim below is known independently: a witness is checked by hand (exact arithmetic), a
false claim is false because its domain and formula contradict each other on the whole line.
"""
from __future__ import annotations

import pytest

from certify.errors import InvalidClaimError
from certify.ledger import claim_from_dict, verify_claim
from certify.ledger.run.engine import LemmaInfo, Options
from certify.ledger.language.loader import load_claims

T01 = ["t >= 0", "t <= 1"]
BOX = {"t": ["-1", "3"]}


def claim(formula, domain=T01, kind="exists", **kw):
    d = {"id": "ex", "where": "test", "statement": "s", "kind": kind, "formula": formula, "domain": domain}
    d.update(kw)
    return claim_from_dict(d, "test", require_expected=False)


#: a proved claim about [0, 1], usable as a lemma
LEMMA = claim("t <= 1", kind="forall", id="L")
LEMMAS = {"L": LemmaInfo("proved", LEMMA)}


def run(c, **opts):
    return verify_claim(c, LEMMAS, Options(samples=0, **opts))


def with_method(formula, domain, method):
    kw = {"methods": [method], "box": BOX}
    if method == "lemmas":
        kw["uses"] = ["L"]
    return claim(formula, domain, **kw)


# --- the instances of the issue ----------------------------------------------------------------------------

def test_x_squared_equals_2_on_1_2_is_proved_by_sympy():
    r = run(claim("Eq(x0**2, 2)", ["x0 >= 1", "x0 <= 2"], methods=["sympy"]))
    assert r.verdict == "proved", [(m.name, m.status, m.counterexample) for m in r.methods]
    assert r.methods[0].details["witness"] == {"x0": {"root_of": "x0**2 - 2", "interval": ["1.41421", "1.41422"]}}


@pytest.mark.parametrize("method", ["sympy", "bnb", "lemmas"])
def test_some_t_above_one_half_is_proved_not_refuted(method):
    r = run(with_method("t > 1/2", T01, method))
    assert r.verdict == "proved", [(m.name, m.status, m.details) for m in r.methods]
    w = r.methods[0].details["witness"]["t"]
    num, _, den = w.partition("/")
    assert 1 / 2 < int(num) / int(den or 1) <= 1  # a point of [0, 1] where t > 1/2


def test_a_counterexample_field_on_an_exists_claim_is_refused():
    # true claim with a correct witness; t = 0 is a point where the formula fails, which refutes nothing
    with pytest.raises(InvalidClaimError) as info:
        claim("t >= 1/2", witness={"t": "1"}, counterexample={"t": "0"})
    msg = str(info.value)
    assert "'ex'" in msg and "exists" in msg and "counterexample" in msg and "\n" not in msg


def test_a_counterexample_on_an_exists_claim_is_refused_by_the_engine_too():
    c = claim("t >= 1/2", witness={"t": "1"})
    c.counterexample = {"t": "0"}  # a Claim built or changed without claim_from_dict
    with pytest.raises(InvalidClaimError, match="exists"):
        run(c)


def test_a_claims_file_with_a_counterexample_on_an_exists_claim_is_bad_input(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('[[claim]]\nid = "e"\nwhere = "w"\nstatement = "s"\nkind = "exists"\nformula = "t >= 1/2"\n'
                 'domain = ["t >= 0", "t <= 1"]\nwitness = {t = "1"}\ncounterexample = {t = "0"}\n')
    with pytest.raises(InvalidClaimError, match="exists"):
        load_claims([str(f)])


# --- every method, true and false exists-claims -------------------------------------------------------------

#: (formula, domain, true?): each true one has a witness named in the comment
CASES = [
    ("t > 1/2", T01, True),  # t = 1
    ("Eq(t**2, 2)", ["t >= 1", "t <= 2"], True),  # t = sqrt(2)
    ("Eq(3*t, 1)", T01, True),  # t = 1/3
    ("Ne(t, 1/2)", T01, True),  # t = 0
    ("sqrt(t) >= 1/2", T01, True),  # t = 1
    ("t > 2", T01, False),
    ("Eq(t**2, -1)", T01, False),
    ("Eq(t**2/t, 0)", T01, False),  # t = 0 does not count: t**2/t is undefined there
    ("sqrt(t - 2) >= 0", T01, False),  # defined nowhere on [0, 1]
    ("t > 0", ["t >= 0", "t <= -1"], False),  # empty domain
]


def test_every_method_decides_exists_claims_by_their_meaning():
    wrong, decided = [], {}
    for method in ("sympy", "bnb", "lemmas", "z3"):
        for formula, domain, true in CASES:
            r = run(with_method(formula, domain, method))
            if r.verdict == ("refuted" if true else "proved") or r.counterexample is not None:
                wrong.append((method, formula, r.verdict, [(m.status, m.details.get("witness")) for m in r.methods]))
            decided[method] = decided.get(method, 0) + (r.verdict != "open")
    assert not wrong, wrong
    assert all(n >= 6 for n in decided.values()), decided  # declining everything would be sound but useless


def test_refuting_an_exists_claim_gives_no_counterexample():
    for method in ("sympy", "bnb", "lemmas", "z3"):
        r = run(with_method("t > 2", T01, method))
        assert r.verdict == "refuted" and r.counterexample is None, (method, r.methods)


def test_all_methods_agree_on_exists_claims():
    for formula, domain, true in CASES:
        kw = {"witness": {"t": "1"}} if formula == "t > 1/2" else {}
        methods = ["z3", "sympy", "bnb"] + (["witness"] if kw else [])
        r = run(claim(formula, domain, methods=methods, box=BOX, **kw), all_methods=True)
        assert not r.errors, (formula, r.errors)
        assert r.verdict in (("proved", "open") if true else ("refuted", "open")), (formula, r.verdict)


def test_identity_claims_are_for_all_claims():
    r = run(claim("Eq(t**2, t)", kind="identity", methods=["sympy", "bnb", "z3"], box=BOX), all_methods=True)
    assert r.verdict == "refuted" and all(m.status == "refuted" for m in r.methods)
    r = run(claim("Eq((t + 1)**2, t**2 + 2*t + 1)", kind="identity", methods=["sympy", "bnb", "z3"], box=BOX),
            all_methods=True)
    assert r.verdict == "proved" and all(m.status == "proved" for m in r.methods)


# --- corrections and conditions of exists-claims ------------------------------------------------------------

def test_the_correction_of_an_exists_claim_is_an_exists_claim():
    # "some t in [0, 1] exceeds 2" is false; "some t in [0, 1] exceeds 1/2" (the correction) is true
    r = run(claim("t > 2", methods=["sympy"], correction={"formula": "t > 1/2"}))
    assert r.verdict == "erratum" and r.correction.verdict == "proved"
    r = run(claim("t > 2", methods=["bnb"], box=BOX, correction={"formula": "t > 3/2"}))
    assert r.verdict == "refuted" and r.correction.verdict == "refuted"


def test_the_condition_of_an_exists_claim_is_an_exists_claim():
    # some t in [0, 1] exceeds 1/2, none in [0, 1/4] does
    r = run(claim("t > 1/2", methods=["sympy"], condition={"domain": ["t <= 1/4"]}))
    assert r.verdict == "proved" and r.condition.verdict == "refuted"


def test_an_exists_claim_is_not_a_lemma():
    # "some t in [0, 1] has t >= 1" is true, but it does not say that every t does
    e = claim("t >= 1", id="E", witness={"t": "1"})
    assert run(e).verdict == "proved"
    c = claim("t >= 1", kind="forall", id="C", methods=["lemmas"], uses=["E"])
    r = verify_claim(c, {"E": LemmaInfo("proved", e)}, Options(samples=0))
    assert r.verdict == "open" and "exists" in r.methods[0].details["reason"]
