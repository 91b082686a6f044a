"""Soundness of definedness (issue 7, defect class 2): every method checks the formula *as written*.

SymPy simplifies while it builds a tree: ``sqrt(v*t**4)`` becomes ``t**2*sqrt(v)`` (undefined at v < 0, where
the written form is 0 at t = 0), ``sqrt(t - 1)**2`` becomes ``t - 1`` and ``t**5/t**3`` becomes ``t**2``
(both defined where the written form is not).  The semantics (proofs/SCHEMA.md): a point counts only where
everything written is defined; forall is proved iff the formula holds at every such domain point, refuted by
such a point where it fails; exists is proved by such a point where it holds.  Every verdict below is
checked against tests/ledger_oracle.py, which evaluates the text itself.
"""
from __future__ import annotations

import pytest

from certify.ledger import claim_from_dict, resolve, verify_claim
from certify.ledger.methods.bnb import bnb_prove
from certify.ledger.methods.cex import random_search
from certify.ledger.run.engine import Options
from certify.ledger.methods.exact import sympy_prove
from certify.ledger.methods.witness import check_witness
from certify.ledger.methods.z3check import z3_exists, z3_prove
from ledger_oracle import truth

SQUARE = ["t >= -1", "t <= 1", "v >= -1", "v <= 1"]
BOX = {"t": ["-1", "1"], "v": ["-1", "1"]}


def claim_dict(formula, domain, **kw):
    d = {"id": "d", "where": "test", "statement": "s", "formula": formula, "domain": domain,
         "variables": ["v", "s"]}
    d.update(kw)
    return d


def claim(formula, domain, **kw):
    return claim_from_dict(claim_dict(formula, domain, **kw), "test", require_expected=False)


def assert_true_counterexample(d: dict, point: dict):
    """The oracle: at ``point`` everything written is defined, the domain holds and the formula fails."""
    defined, domain, formula = truth(d, point)
    assert defined and domain and formula is False, (d["formula"], point, defined, domain, formula)


# --- SymPy must not ADD a condition: Or(v >= 0, sqrt(v*t**4) > 0) fails at (t, v) = (0, -1) ----------------

ADDED = [
    "Or(v >= 0, sqrt(v*t**4) > 0)",
    "Or(v >= 0, sqrt(4*v*t**2) > 0)",
    "Or(v > 0, root(v*t**6, 3) > 0)",
    "Or(v >= 0, sqrt(v*t**2*(t**2 + 1)) > 0)",
    "Or(v >= 0, (v*t**2)**(3/2) > 0)",
    "Or(v >= 0, Ne(sqrt(v*t**4), 0))",
]


@pytest.mark.parametrize("formula", ADDED)
def test_simplification_that_adds_a_condition_does_not_prove(formula):
    d = claim_dict(formula, SQUARE, box=BOX)
    res = resolve(claim(formula, SQUARE, box=BOX))
    z = z3_prove(res, 5.0)
    assert z.status == "refuted", z.details
    assert_true_counterexample(d, z.counterexample)
    assert bnb_prove(res).status != "proved"
    r = verify_claim(claim(formula, SQUARE, box=BOX), opts=Options(samples=100))
    assert r.verdict == "refuted"
    assert_true_counterexample(d, r.counterexample)


def test_the_written_sqrt_keeps_its_own_condition():
    res = resolve(claim("Or(v >= 0, sqrt(v*t**4) > 0)", SQUARE))
    # the methods see the radical as written (not t**2*sqrt(v)), and its condition as written
    assert any(str(c) == "t**4*v >= 0" for c in res.defined), res.defined


# --- SymPy must not LOSE a condition: sqrt(t - 1)**2 >= 0 is not refuted at t = 0, where it is undefined -----

LOST = [
    ("sqrt(t - 1)**2 >= 0", ["t >= 0", "t <= 2"]),
    ("sqrt(t)**2 >= 0", ["t >= -1", "t <= 1"]),
    ("root(t - 1, 3)**3 >= 0", ["t >= 0", "t <= 2"]),
    ("(t*sqrt(t - 1))**2 >= 0", ["t >= 0", "t <= 2"]),
    ("(1/(t - 1))**(-1)*(t - 1) >= 0", ["t >= 0", "t <= 2"]),
]


@pytest.mark.parametrize("formula, domain", LOST)
def test_simplification_that_loses_a_condition_does_not_refute(formula, domain):
    c = claim(formula, domain, box={"t": [domain[0].split()[-1], domain[1].split()[-1]]})
    r = verify_claim(c, opts=Options(samples=300, all_methods=True))
    assert r.verdict == "proved", [m.to_json() for m in r.methods]
    assert all(m.status != "refuted" for m in r.methods)
    res = resolve(c)
    assert random_search(res, 500) is None


def test_a_recorded_counterexample_where_the_formula_is_undefined_is_not_confirmed():
    c = claim("sqrt(t - 1)**2 >= 0", ["t >= 0", "t <= 2"], counterexample={"t": "0"})
    r = verify_claim(c, opts=Options(samples=0))
    m = [m for m in r.methods if m.name == "counterexample"][0]
    assert m.status == "error" and r.verdict != "refuted"


# --- exists: a witness must be a point where everything written is defined --------------------------------

@pytest.mark.parametrize("formula, domain, bad, good", [
    ("Eq(t**5/t**3, 0)", ["t >= -1", "t <= 1"], "0", None),  # t**2 = 0 only at the undefined t = 0
    ("Eq(t/t, 1)", ["t >= -1", "t <= 1"], "0", "1/2"),
    ("Eq(sqrt(t)**2, t)", ["t >= -1", "t <= 1"], "-1", "1/4"),
    ("Eq(1/(1/t), t)", ["t >= -1", "t <= 1"], "0", "-1"),
])
def test_exists_needs_a_defined_witness(formula, domain, bad, good):
    c = claim(formula, domain, kind="exists", witness={"t": bad})
    assert check_witness(resolve(c)).status != "proved"
    assert verify_claim(c, opts=Options(samples=0)).verdict != "proved"
    z = z3_exists(resolve(c), 5.0)
    if good is None:
        assert z.status == "refuted"  # no point of the domain where the formula is defined and holds
    else:
        assert z.status == "proved"
        assert truth(claim_dict(formula, domain), z.details["witness"]) == (True, True, True)
        ok = claim(formula, domain, kind="exists", witness={"t": good})
        assert verify_claim(ok, opts=Options(samples=0)).verdict == "proved"


# --- the same conditions in every method ------------------------------------------------------------------

def test_every_method_excludes_the_same_points():
    # false at t = 0 only, where 1/t is undefined: true on the admissible domain, for every method
    c = claim("Or(t < 0, t > 0, 1/t > 5)", ["t >= -1", "t <= 1"], box={"t": ["-1", "1"]})
    res = resolve(c)
    assert z3_prove(res, 5.0).status == "proved"
    assert sympy_prove(res).status == "proved"
    assert bnb_prove(res).status != "refuted"
    assert random_search(res, 500) is None


def test_definedness_of_the_domain_counts():
    # the domain item sqrt(t) <= 1 needs t >= 0; then t >= 0 holds: proved, never refuted at t < 0
    c = claim("t >= 0", ["t >= -1", "t <= 1", "sqrt(t) <= 1"], box={"t": ["-1", "1"]})
    r = verify_claim(c, opts=Options(samples=200, all_methods=True))
    assert r.verdict == "proved" and all(m.status != "refuted" for m in r.methods)


def test_a_used_definition_brings_its_conditions_an_unused_one_does_not():
    used = claim("h <= 1", ["t >= -1", "t <= 1", "Eq(h, t**2/t)"])
    assert any("Ne(t" in str(c) for c in resolve(used).defined)
    unused = claim("t <= 1", ["t >= -1", "t <= 1", "Eq(h, 1/t)"])
    assert resolve(unused).defined == []
    assert verify_claim(used, opts=Options(samples=100)).verdict == "proved"  # h = t where t != 0


def test_definitions_are_substituted_without_resimplifying():
    # h = v*t**4 substituted into sqrt(h): must stay sqrt(v*t**4), not become t**2*sqrt(v)
    d = claim_dict("Or(v >= 0, sqrt(h) > 0)", SQUARE + ["Eq(h, v*t**4)"])
    c = claim_from_dict(d, "test", require_expected=False)
    r = verify_claim(c, opts=Options(samples=0))
    assert r.verdict == "refuted"
    assert_true_counterexample(d, r.counterexample)


def test_undefined_everywhere_is_an_error_not_a_verdict():
    from certify.errors import InvalidClaimError

    with pytest.raises(InvalidClaimError, match="undefined for every value"):
        resolve(claim("sqrt(-t**2 - 1) >= 0", ["t >= 0"]))
    with pytest.raises(InvalidClaimError, match="undefined for every value"):
        resolve(claim("h >= 0", ["t >= 0", "Eq(g, 0)", "Eq(h, 1/g)"]))


def test_vacuous_after_definedness_is_not_proved():
    # defined nowhere on the domain: sqrt(t - 2) needs t >= 2, the domain is [0, 1]
    c = claim("sqrt(t - 2) >= 5", ["t >= 0", "t <= 1"], box={"t": ["0", "1"]})
    r = verify_claim(c, opts=Options(samples=100, all_methods=True))
    assert r.verdict == "open"
    assert any(m.status == "error" and "vacuous" in str(m.details.get("error")) for m in r.methods)
