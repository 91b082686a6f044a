"""Soundness of the Z3 route (issue 7, defect classes 4 and 8).

Class 4: the encoder's fresh variables (for inverses, roots, abstract atoms) must be out of reach of user
variable names; ``aux_sqrt1`` used to *be* the encoder's first square root, which made false claims true.

Class 8: a claim false only at an irrational point is refuted with an exact algebraic counterexample
(``{"root_of": "x**2 - 2", "interval": [...]}``) and an ``exists`` claim is proved with an algebraic witness;
every such point is re-checked here by tests/ledger_oracle.py (bisection on exact rationals, mpmath intervals,
SymPy for exact zeros), independently of the engine.
"""
from __future__ import annotations

import json
from fractions import Fraction

import pytest
import sympy

from certify.errors import InvalidClaimError
from certify.ledger import claim_from_dict, resolve, verify_claim
from certify.ledger.run.engine import Options
from certify.ledger.methods.exact import sympy_prove
from certify.ledger.methods.z3check import z3_exists, z3_prove
from ledger_oracle import truth


def claim_dict(formula, domain, **kw):
    d = {"id": "z", "where": "test", "statement": "s", "formula": formula, "domain": domain, "variables": ["x", "y"]}
    d.update(kw)
    return d


def claim(formula, domain, **kw):
    return claim_from_dict(claim_dict(formula, domain, **kw), "test", require_expected=False)


def assert_counterexample(d, point):
    defined, domain, formula = truth(d, point)
    assert defined and domain and formula is False, (d["formula"], point, defined, domain, formula)


# --- class 4: user names cannot reach the encoder's auxiliaries --------------------------------------------

@pytest.mark.parametrize("formula, domain", [
    ("aux_sqrt1 >= sqrt(t)", ["t >= 0", "t <= 4", "aux_sqrt1 >= 0", "aux_sqrt1 <= 1"]),
    ("aux_inv1 <= 1/t", ["t >= 1", "t <= 2", "aux_inv1 >= 0", "aux_inv1 <= 1"]),
    ("aux_root1 <= root(t, 3)", ["t >= 0", "t <= 1", "aux_root1 >= 0", "aux_root1 <= 1"]),
    ("aux_inv2 <= 1/(t + aux_inv1)", ["t >= 1", "t <= 2", "aux_inv1 >= 0", "aux_inv1 <= 1", "aux_inv2 >= 0",
                                      "aux_inv2 <= 1"]),
    ("aux_sqrt >= sqrt(t)", ["t >= 0", "t <= 4", "aux_sqrt >= 0", "aux_sqrt <= 1"]),
])
def test_a_variable_named_like_an_auxiliary_is_a_different_variable(formula, domain):
    d = claim_dict(formula, domain)
    r = z3_prove(resolve(claim(formula, domain)), 5.0)
    assert r.status == "refuted", r.details
    assert_counterexample(d, r.counterexample)


def test_lemma_atoms_do_not_collide_with_user_names():
    from certify.ledger import verify_all

    lem = claim_from_dict(claim_dict("t*(1 - t) <= 1/4", ["t >= 0", "t <= 1"], id="lem", methods=["z3"]), "test",
                          require_expected=False)
    main = claim_from_dict(claim_dict("t*(1 - t) <= aux_atom1", ["t >= 0", "t <= 1", "aux_atom1 >= 0",
                                                                  "aux_atom1 <= 1/8"],
                                      id="main", methods=["lemmas"], uses=["lem"]), "test", require_expected=False)
    results = {r.id: r for r in verify_all([lem, main], Options(samples=0))}
    assert results["lem"].verdict == "proved"
    assert results["main"].verdict == "refuted"  # t = 1/2, aux_atom1 <= 1/8 < 1/4


# --- class 8: algebraic counterexamples and witnesses --------------------------------------------------------

def test_false_only_at_sqrt2_is_refuted_with_an_algebraic_counterexample():
    d = claim_dict("(x**2 - 2)**2 > 0", [])
    r = verify_claim(claim_from_dict(d, "test", require_expected=False), opts=Options(samples=100))
    assert r.verdict == "refuted" and r.decided_by == "z3"
    value = r.counterexample["x"]
    assert set(value) == {"root_of", "interval"} and value["root_of"] == "x**2 - 2"
    lo, hi = (Fraction(v) for v in value["interval"])
    assert lo < hi and (lo < 0) == (hi < 0) and abs(abs(lo) - Fraction(141421, 100000)) < Fraction(1, 10**4)
    assert_counterexample(d, r.counterexample)
    json.dumps(r.counterexample)  # JSON-ready


def test_exists_with_an_irrational_witness_is_proved():
    d = claim_dict("Eq(x**2, 2)", ["x > 0"], kind="exists", witness={"x": "1"}, methods=["z3"])
    r = z3_exists(resolve(claim_from_dict(d, "test", require_expected=False)), 5.0)
    assert r.status == "proved"
    w = r.details["witness"]["x"]
    assert w["root_of"] == "x**2 - 2" and Fraction(w["interval"][0]) > 0
    assert truth(d, r.details["witness"]) == (True, True, True)
    # the rational witness of the claim itself is not one
    assert verify_claim(claim_from_dict({**d, "methods": ["witness"]}, "test", require_expected=False),
                        opts=Options(samples=0)).verdict != "proved"


def test_exists_without_a_witness_is_decided_by_z3():
    d = claim_dict("And(Eq(x**3, 2), Eq(x*y, 1))", [], kind="exists", methods=["z3"])
    r = verify_claim(claim_from_dict(d, "test", require_expected=False), opts=Options(samples=0))
    assert r.verdict == "proved"
    w = [m for m in r.methods if m.name == "z3"][0].details["witness"]
    assert truth(d, w) == (True, True, True)
    none = claim_dict("Eq(x**2, -2)", [], kind="exists", methods=["z3"])
    assert verify_claim(claim_from_dict(none, "test", require_expected=False), opts=Options(samples=0)).verdict \
        == "refuted"
    with pytest.raises(InvalidClaimError, match="needs a witness"):
        claim_from_dict(claim_dict("Eq(x**2, 2)", [], kind="exists"), "test", require_expected=False)


@pytest.mark.parametrize("formula, domain", [
    ("(x**2 - 2)**2 + (y**2 - 3)**2 > 0", []),
    ("Ne(x*y, 2)", ["Eq(x**2, 2)", "Eq(y**2, 2)", "x > 0", "y > 0"]),
    ("Ne(x**3, 2)", ["x >= 1", "x <= 2"]),
    ("Or(x**2 < 2, x**2 > 2)", []),
    ("Abs(x**2 - 3) > 0", []),
    ("sqrt(x**2 - 2) > 0", []),
])
def test_algebraic_counterexamples_in_several_variables_are_exact(formula, domain):
    d = claim_dict(formula, domain)
    r = z3_prove(resolve(claim_from_dict(d, "test", require_expected=False)), 10.0)
    assert r.status == "refuted", r.details
    assert any(isinstance(v, dict) for v in r.counterexample.values())
    assert_counterexample(d, r.counterexample)


def test_sympy_method_refutes_at_an_irrational_root():
    d = claim_dict("(t**2 - 2)**2 > 0", ["t >= 0", "t <= 2"], methods=["sympy"])
    r = sympy_prove(resolve(claim_from_dict(d, "test", require_expected=False)))
    assert r.status == "refuted"
    assert r.counterexample["t"]["root_of"] == "t**2 - 2"
    assert_counterexample(d, r.counterexample)


def test_an_algebraic_counterexample_can_be_recorded_and_is_rechecked():
    good = {"x": {"root_of": "x**2 - 2", "interval": ["1.4", "1.5"]}}
    c = claim("(x**2 - 2)**2 > 0", [], counterexample=good)
    r = verify_claim(c, opts=Options(samples=0))
    assert r.verdict == "refuted" and r.decided_by == "counterexample"
    wrong = {"x": {"root_of": "x**2 - 2", "interval": ["1.4", "1.5"]}}
    r = verify_claim(claim("(x**2 - 3)**2 > 0", [], counterexample=wrong, methods=["sympy"]), opts=Options(samples=0))
    m = [m for m in r.methods if m.name == "counterexample"][0]
    assert m.status == "error"  # sqrt(2) is no counterexample to (x^2 - 3)^2 > 0


@pytest.mark.parametrize("value, message", [
    ({"root_of": "x**2 - 2", "interval": ["-2", "2"]}, "exactly one root"),
    ({"root_of": "x**2 - 2", "interval": ["2", "3"]}, "exactly one root"),
    ({"root_of": "x*y - 2", "interval": ["1", "2"]}, "one variable"),
    ({"root_of": "x**2 - 2"}, "root_of"),
])
def test_malformed_algebraic_values_are_errors(value, message):
    with pytest.raises(InvalidClaimError, match=message):
        resolve(claim("x > 0", [])).point({"x": value}, "counterexample")


def test_z3_unknown_is_still_never_a_proof():
    # a hard nonlinear claim with a tiny timeout: undecided, never proved or refuted
    c = claim("x**7*y**5 + 3*x*y <= 10**6", ["x >= 0", "y >= 0", "x <= 10", "y <= 10"], timeout=0.01,
              methods=["z3"])
    r = z3_prove(resolve(c), 0.01)
    assert r.status in ("undecided", "refuted")
    if r.status == "refuted":
        assert_counterexample(claim_dict(c.formula, c.domain), r.counterexample)


def test_algebraic_points_decide_equalities_exactly():
    from certify.ledger.language.algebraic import AlgebraicReal, sign_at

    a = AlgebraicReal.root([1, 0, -2], 1)  # sqrt(2)
    b = AlgebraicReal.root([1, 0, 0, -2], 0)  # 2**(1/3)
    x, y = sympy.symbols("x y", real=True)
    assert sign_at(x**2 - 2, {"x": a}) == 0
    assert sign_at(x**6 - y**6 * 2, {"x": a, "y": b}) == 0  # 8 - 2*4
    assert sign_at(x - y, {"x": a, "y": b}) == 1  # 1.414 > 1.26
    assert sign_at(x**3 - 2*sympy.sqrt(2), {"x": a}) == 0
