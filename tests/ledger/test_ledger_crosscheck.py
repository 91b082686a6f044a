"""Cross-check of independent methods on random claims: exact SymPy sign analysis, Z3 and the Arb
branch-and-bound must never contradict each other (one proving what another refutes)."""
from __future__ import annotations

import sympy
from hypothesis import given, settings, strategies as st

from certify.ledger import claim_from_dict, resolve
from certify.ledger.methods.bnb import bnb_prove
from certify.ledger.methods.exact import sympy_prove
from certify.ledger.methods.z3check import z3_prove

coeffs = st.lists(st.integers(-6, 6), min_size=2, max_size=5)
consts = st.fractions(min_value=-2, max_value=2, max_denominator=8)


def poly(cs):
    return " + ".join(f"({c})*t**{k}" for k, c in enumerate(cs))


@settings(max_examples=int(__import__('os').environ.get('LEDGER_HYPOTHESIS_EXAMPLES', '40')), deadline=None)
@given(coeffs, consts, st.sampled_from([">=", ">", "<="]))
def test_methods_agree_on_random_univariate_claims(cs, c, op):
    text = f"{poly(cs)} {op} {c.numerator}/{c.denominator}"
    claim = claim_from_dict({"id": "rnd", "where": "w", "statement": "s", "formula": text,
                             "domain": ["t >= 0", "t <= 1"], "expected": "proved", "methods": ["sympy"],
                             "box": {"t": ["0", "1"]}, "budget": {"boxes": 300, "seconds": 1}}, "test")
    res = resolve(claim)
    results = [sympy_prove(res), z3_prove(res, 5.0), bnb_prove(res)]
    statuses = {r.name: r.status for r in results}
    assert not ({"proved"} <= set(statuses.values()) and {"refuted"} <= set(statuses.values())), (text, statuses)
    # the exact method is complete here, except when the claim fails only at irrational points (no rational
    # counterexample exists); Z3 must then agree with it
    if "irrational root" not in results[0].details.get("reason", ""):
        assert statuses["sympy"] in ("proved", "refuted"), (text, statuses)
        assert statuses["z3"] == statuses["sympy"], (text, statuses)
    else:
        assert statuses["z3"] != "proved" and statuses["bnb"] != "proved", (text, statuses)


def test_z3_refutes_a_strict_claim_whose_first_model_sits_on_an_irrational_boundary():
    # -1 + 2t - t^3 > 0 fails on [0, (sqrt5 - 1)/2]; Z3's first model of the negation is the irrational
    # boundary root, whose rational approximations satisfy the claim. The strict negation finds t = 0.
    claim = claim_from_dict({"id": "boundary", "where": "w", "statement": "s",
                             "formula": "(-3) + 2*t - t**3 > -2", "domain": ["t >= 0", "t <= 1"],
                             "expected": "refuted", "methods": ["z3"]}, "test")
    result = z3_prove(resolve(claim), 5.0)
    assert result.status == "refuted"
    t = sympy.Rational(result.counterexample["t"])
    assert 0 <= t <= 1 and not (-3 + 2 * t - t ** 3 > -2)
