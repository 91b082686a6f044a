"""Soundness of the ledger's parser (issue 7, defect classes 1 and 5, Build 4 limits): parsing never changes
meaning.  Python's ``==``/``!=``/``is``/chained comparisons, unknown functions and constants, ``Integer``/
``Float``/``Symbol`` are refused with a message saying what to write; resource limits are enforced on the
syntax tree before anything is computed (each input below used to hang or be folded by Python)."""
from __future__ import annotations

import time
from fractions import Fraction

import pytest

from certify.errors import InvalidClaimError
from certify.ledger import claim_from_dict, resolve, verify_claim
from certify.ledger.run.engine import Options
from certify.ledger.language.parsing import parse

T01 = ["t >= 0", "t <= 1"]


def claim(formula, domain=T01, **kw):
    d = {"id": "p", "where": "test", "statement": "s", "formula": formula, "domain": domain}
    d.update(kw)
    return claim_from_dict(d, "test", require_expected=False)


def rejected(formula, domain=T01, **kw) -> str:
    """The InvalidClaimError message for a claim with ``formula`` (failing the test if it is accepted)."""
    with pytest.raises(InvalidClaimError) as info:
        resolve(claim(formula, domain, **kw))
    return str(info.value)


# --- class 1: Python comparisons would fold to True/False at parse time ------------------------------------

@pytest.mark.parametrize("formula, hint", [
    ("Or(t != 1/3, t > 2)", "Ne(a, b)"),          # was folded to Or(True, ...): proved
    ("And(t == 1/3, t >= 0)", "Eq(a, b)"),
    ("Implies(t >= 0, t == t + 1)", "Eq(a, b)"),  # t == t + 1 is structurally False
    ("Not(t == t)", "Eq(a, b)"),                  # t == t is structurally True
    ("t**2 != 2", "Ne(a, b)"),
    ("Or(t is t, t > 2)", "is"),
    ("0 <= t <= 1", "two constraints"),
    ("And(0 < t < 1/2, t > 2)", "two constraints"),
])
def test_python_comparisons_are_refused_with_a_hint(formula, hint):
    msg = rejected(formula)
    assert hint in msg and "'p'" in msg


def test_python_comparison_in_the_domain_is_refused_too():
    assert "two constraints" in rejected("t >= 0", ["0 <= t <= 1"])
    assert "Ne(a, b)" in rejected("t >= 0", ["t != 1/2"])


def test_the_same_claims_written_correctly_get_the_right_verdict():
    # Or(t != 1/3, t > 2) on [0, 1] is false at t = 1/3: written with Ne it is refuted there
    r = verify_claim(claim("Or(Ne(t, 1/3), t > 2)"), opts=Options(samples=50))
    assert r.verdict == "refuted" and r.counterexample == {"t": "1/3"}
    r = verify_claim(claim("Or(Ne(t, 1/3), t < 1/2)"), opts=Options(samples=50))
    assert r.verdict == "proved"


@pytest.mark.parametrize("formula, message", [
    ("t and t > 0", "And(...)"),
    ("Or(t > 0, not t > 0)", "Not(...)"),
    ("(t > 0) | (t < 0)", "Or(...)"),
    ("(t > 0) & (t < 1)", "And(...)"),
    ("~(t > 0)", "Not(...)"),
    ("t > 0 if t else t < 0", "not part of the language"),
])
def test_python_logic_is_refused(formula, message):
    assert message in rejected(formula)


# --- unknown functions and constants ----------------------------------------------------------------------

@pytest.mark.parametrize("name", ["exp", "log", "sin", "cos", "atan", "floor", "factorial", "gamma", "Piecewise",
                                  "lambdify", "sympify", "eval", "__import__"])
def test_unknown_functions_are_named(name):
    msg = rejected(f"{name}(t) > 0")
    assert f"unsupported function {name!r}" in msg and "supported: sqrt" in msg


@pytest.mark.parametrize("name", ["pi", "E", "I", "oo", "zoo", "nan"])
def test_constants_are_refused(name):
    assert f"unsupported constant {name!r}" in rejected(f"t <= {name}")


# --- class 5: Integer / Float / Symbol leave the language ----------------------------------------------------

@pytest.mark.parametrize("formula", ["t*Integer(3/2) <= t", "Integer(1/2) > 0", "t <= Float(1/3)",
                                     "Symbol('t') > 0", "t > S(1)/2"])
def test_integer_float_symbol_are_not_in_the_language(formula):
    assert "unsupported function" in rejected(formula)


def test_integer_truncation_no_longer_proves_a_false_claim():
    # t*Integer(3/2) <= t was t*1 <= t (Integer truncates): proved.  Exact: t*3/2 <= t, false for t > 0.
    r = verify_claim(claim("t*Rational(3, 2) <= t"), opts=Options(samples=50))
    assert r.verdict == "refuted"
    t = Fraction(r.counterexample["t"])
    assert 0 < t <= 1 and t * Fraction(3, 2) > t


def test_rational_is_exact():
    assert parse("Rational(3, 2)") == parse("3/2") == parse("1.5")
    assert "division by zero" in rejected("t <= Rational(1, 0)")
    assert "rational constants" in rejected("t <= Rational(t, 2)")


# --- Build 4: limits on the syntax tree, before any computation ----------------------------------------------

@pytest.mark.parametrize("formula, message", [
    ("t**2000 <= 1", "exponent 2000 exceeds the limit"),
    ("t**1000000000 <= 1", "exponent 1000000000 exceeds the limit"),
    ("root(t, 1000000) >= 0", "root index 1000000 exceeds the limit"),
    ("t**(1/1000000) >= 0", "root index 1000000"),
    ("diff(t**100000, t) >= 0", "exponent 100000 exceeds the limit"),
    ("sqrt(" * 150 + "t" + ")" * 150 + " >= 0", "nested too deeply"),
    ("sqrt(" * 400 + "t" + ")" * 400 + " >= 0", "nested too deeply"),
    ("t <= Rational(1, 10**10**8)", "too large"),
    ("t <= 2**10**10", "too large"),
    ("t <= 9**9**9**9", "too large"),
    ("t <= " + "9" * 5000, "numeric literal too large"),
    ("t <= " + "9" * 150, "numeric literal"),
    ("t <= 0." + "1" * 300, "numeric literal"),
    ("t <= 1e400", "numeric literal"),
    ("(t**50)**50 <= 1", "degree"),
    ("+".join(["t"] * 6000) + " >= 0", "too large"),
])
def test_resource_limits_give_a_clear_error_fast(formula, message):
    t0 = time.process_time()
    msg = rejected(formula)
    assert message in msg, msg
    assert time.process_time() - t0 < 5, "a limit must be checked before computing"
    assert len(msg) < 400  # the message quotes the input shortened


def test_accepted_inputs_near_the_limits_are_fast_and_exact():
    assert parse("t**100 <= 1") is not None
    assert parse("root(t, 32) >= 0") is not None
    e = parse("t <= 2**4000")  # 4001-bit constant: allowed, exact
    assert e.rhs == 2 ** 4000
    long_sum = " + ".join(f"{k}*t" for k in range(1, 400)) + " >= 0"
    t0 = time.process_time()
    assert parse(long_sum).lhs == sum(range(1, 400)) * parse("t")
    assert time.process_time() - t0 < 10


def test_decimal_literals_are_exact():
    assert parse("0.1 + 0.2") == parse("3/10")
    assert parse("1e-3") == parse("1/1000")
    assert parse("2.97") == parse("297/100")


def test_messages_say_where():
    msg = rejected("t >= 0", ["t >= 0", "exp(t) < 3"])
    assert msg.startswith("claim 'p': domain[1]:")
