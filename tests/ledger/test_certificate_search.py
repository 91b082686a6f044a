"""The certificate search's budget and denominator tactics (``certify/ledger/methods/certificates/search.py``):
proofs it finds pass the checker (``certify.check``), a mutated one is rejected, and the orderings that
make lemma chains and sign proofs fit in the budget do what they say."""
from __future__ import annotations

import time

import pytest

from certify import check as C
from certify.ledger.methods.certificates import search as S

# 1 + 3*(w - 1)*t*(1 - t) > 0 on 0 <= t <= 1, w > 0 (a denominator of (13)): 1/4 + 3/4*(1-2t)**2 + 3*w*t*(1-t),
# a square and a Handelman product; the facts in other variables make the multiplied square sums singular.
DEN = C.poly("-3*t**2*w + 3*t*w + 3*t**2 - 3*t + 1")
FACTS = [("a", C.poly(p), op) for p, op in
         [("t", ">="), ("1 - t", ">="), ("w", ">"), ("v - w", ">="), ("v", ">"), ("d1", ">="), ("d2", ">="),
          ("3*w + 1", ">")]]


def state(facts):
    return C.State(list(facts), set())


def refutes(proof, facts):
    try:
        C.psatz(proof, facts)
        return True
    except C.Reject:
        return False


def test_denominator_sign_is_proved_and_the_proof_checks():
    s = S.Search(20.0)
    got = s.sign_of(state(FACTS), DEN, set(range(len(FACTS))))
    assert got is not None and got[0] == 1
    negated = FACTS + [("a", C.pscale(DEN, -1), ">=")]
    assert refutes(got[1], negated)
    assert not refutes(got[1], FACTS + [("a", C.poly("t"), ">=")])  # the negated sign is needed
    bad = dict(got[1], psatz=[dict(t) for t in got[1]["psatz"]])
    first = next(t for t in bad["psatz"] if "c" in t and "gram" not in t)
    first["c"] = str(C.frac(first["c"]) + 1)  # one coefficient changed
    assert not refutes(bad, negated)


@pytest.mark.slow  # two SDPs, about 0.4 s
def test_denominator_sign_needs_the_single_square_sum_first():
    # the facts in the denominator's variables; with every multiplied square sum as well (the only way
    # before), the Gram blocks that must vanish leave the SDP's float solution singular: no certificate
    negated = FACTS + [("a", C.pscale(DEN, -1), ">=")]
    k, own = len(FACTS), [0, 1, 2, 7]
    view = [negated[i] if i in own + [k] else ("done",) for i in range(len(negated))]
    cols = S.handelman(negated, [k], own, 1)
    assert S.lp_try(cols, 5.0) is None  # no Handelman certificate: the square is needed
    assert S.sos_close(view, 10.0, extra=cols, multipliers=False) is None
    one = S.sos_close(view, 10.0, extra=cols, multipliers=False, products=0)
    assert one is not None and refutes(one, negated)


def test_sign_proofs_are_reused_in_another_state_with_the_same_linear_facts():
    s = S.Search(20.0)
    first = s.sign_of(state(FACTS), DEN, set(range(len(FACTS))))
    calls = []
    s._sign_of = lambda *a: calls.append(a)  # a second search would be recorded here
    longer = FACTS + [("a", C.poly("t**2 - 7"), ">="), ("a", C.poly("d1*d2"), ">=")]
    again = s.sign_of(state(longer), DEN, set(range(len(FACTS))))
    assert not calls and again[0] == first[0]
    assert refutes(again[1], longer + [("a", C.pscale(DEN, -1), ">=")])  # the negated sign's index moved
    other = FACTS[:2] + [("a", C.poly("w - 1"), ">")] + FACTS[3:]  # a different linear fact: searched again
    s.sign_of(state(other), DEN, set(range(len(other))))
    assert calls


def test_within_ends_only_its_share_of_the_budget():
    s = S.Search(30.0)

    def spin():
        while True:
            s.tick()

    t0 = time.process_time()
    assert s.within(0.05, spin) is None
    assert time.process_time() - t0 < 5.0  # the share stopped it, not the search's 30 s
    assert s.left() > 20.0
    s.deadline = time.process_time() + 0.05
    with pytest.raises(S.OutOfTime):  # once the whole budget is spent, the search ends
        s.within(10.0, spin)


def test_a_case_with_lemmas_tries_them_before_the_direct_search():
    s = S.Search(30.0)
    order = []
    s.by_lemmas = lambda aux, st, lem: order.append("lemmas") or {"psatz": []}
    s.close = lambda *a, **k: order.append("direct")
    assert s.prove_case(None, state(FACTS), {"L": (None, None)}) == {"psatz": []}
    assert order == ["lemmas"]
    order.clear()
    s.by_lemmas = lambda aux, st, lem: order.append("lemmas")
    s.prove_case(None, state(FACTS), {"L": (None, None)})
    assert order == ["lemmas", "direct"]


def test_a_lemma_hypothesis_is_split_first_and_each_negated_item_refuted_by_single_facts():
    # the claim's facts, plus the negation of a lemma's hypothesis And(t >= 0, 1 - t >= 0, w > 0)
    neg = ("or", [[("a", C.poly("-t"), ">")], [("a", C.poly("t - 1"), ">")], [("a", C.poly("-w"), ">=")]])
    facts = FACTS + [("a", C.poly("t**9*w**7 - 3*d1**5 + v**4"), ">=")] + [neg]
    s = S.Search(20.0)
    s.close = lambda *a, **k: None  # the full search is not needed (nor run)
    proof = s.hypothesis(state(facts), None)
    assert proof is not None and proof["cases"] == len(facts) - 1 and len(proof["each"]) == 3
    for alt, p in zip(neg[1], proof["each"]):
        assert refutes(p, [f if f is not neg else ("done",) for f in facts] + alt)
    consistent = [[("a", C.poly("-t"), ">")], [("a", C.poly("2*t - 1"), ">")]]  # t > 1/2 holds somewhere
    assert s.hypothesis(state(FACTS + [("or", consistent)]), None) is None
    mutated = dict(proof["each"][0], psatz=[dict(t, c="2") for t in proof["each"][0]["psatz"]][:1] +
                   proof["each"][0]["psatz"][1:])
    assert not refutes(mutated, [f if f is not neg else ("done",) for f in facts] + neg[1][0])
