"""Property tests of the ledger's soundness (issue 7, Build 5): random expression trees with sqrt, root,
division, Min/Max/Abs, powers, Eq/Ne and nested And/Or/Not/Implies get the verdict that direct evaluation of
the tree *as written* supports.

* Parsing never changes meaning: at random rational points, the tree the methods check and its definedness
  conditions agree with tests/ledger_oracle.py (which evaluates the text itself) — defined exactly where the
  text is, with the same value there.
* Every method is sound: whatever a method refutes, the oracle confirms (a point where everything written is
  defined, the domain holds and the formula fails); whatever a method proves on the whole domain, dense
  sampling (a rational grid, the boundary, random points) finds no defined point where the formula fails.
* The same for exists-claims, for every method (witness, z3, sympy, bnb, lemmas): a proof comes with a
  witness the oracle confirms (defined, domain and formula hold); a refutation comes with no point, and dense
  sampling finds no defined point of the domain where the formula holds.

CI runs a derandomised profile (tests/conftest.py); ``LEDGER_HYPOTHESIS_EXAMPLES`` scales the example count.
"""
from __future__ import annotations

import ast
import os
import random
import re
from fractions import Fraction

import mpmath
import sympy
from flint import arb, fmpq
from hypothesis import HealthCheck, assume, given, note, settings, strategies as st

from certify.ledger import claim_from_dict, verify_claim
from certify.ledger.language.arbeval import compile_expr, compile_formula, precision
from certify.ledger.run.engine import LemmaInfo, Options
from certify.ledger.language.parsing import parse_formula
from ledger_oracle import Undecided, Undefined, _Eval, truth

EXAMPLES = int(os.environ.get("LEDGER_HYPOTHESIS_EXAMPLES", "0")) or None
DOMAIN = ["t >= -1", "t <= 1", "s >= -1", "s <= 1"]
BOX = {"t": ["-1", "1"], "s": ["-1", "1"]}

leaf = st.sampled_from(["t", "s", "t", "s", "1", "2", "3", "1/2", "-1", "0", "3/2"])


def _expr(children):
    two = st.tuples(children, children)
    return st.one_of(
        two.map(lambda ab: f"({ab[0]} + {ab[1]})"),
        two.map(lambda ab: f"({ab[0]} - {ab[1]})"),
        two.map(lambda ab: f"({ab[0]})*({ab[1]})"),
        two.map(lambda ab: f"({ab[0]})/({ab[1]})"),
        children.map(lambda a: f"sqrt({a})"),
        children.map(lambda a: f"root({a}, 3)"),
        children.map(lambda a: f"({a})**2"),
        children.map(lambda a: f"({a})**3"),
        children.map(lambda a: f"({a})**(3/2)"),
        children.map(lambda a: f"Abs({a})"),
        children.map(lambda a: f"-({a})"),
        two.map(lambda ab: f"Min({ab[0]}, {ab[1]})"),
        two.map(lambda ab: f"Max({ab[0]}, {ab[1]})"),
    )


exprs = st.recursive(leaf, _expr, max_leaves=6)
relations = st.tuples(exprs, exprs, st.sampled_from(["<", "<=", ">", ">=", "Eq", "Ne"])).map(
    lambda x: f"{x[2]}({x[0]}, {x[1]})" if x[2] in ("Eq", "Ne") else f"{x[0]} {x[2]} {x[1]}")


def _logic(children):
    two = st.tuples(children, children)
    return st.one_of(
        two.map(lambda ab: f"And({ab[0]}, {ab[1]})"),
        two.map(lambda ab: f"Or({ab[0]}, {ab[1]})"),
        two.map(lambda ab: f"Implies({ab[0]}, {ab[1]})"),
        children.map(lambda a: f"Not({a})"),
    )


formulas = st.recursive(relations, _logic, max_leaves=3)
points = st.tuples(st.fractions(-1, 1, max_denominator=6), st.fractions(-1, 1, max_denominator=6))


# --- parsing never changes meaning -----------------------------------------------------------------------------

def _engine_value(parsed, point):
    """The engine's view at ``point``: (all definedness conditions certainly true?, any certainly false?,
    value of the tree)."""
    env = {"t": fmpq(point[0].numerator, point[0].denominator), "s": fmpq(point[1].numerator, point[1].denominator)}
    with precision(256):
        truths = [compile_formula(c)(env) for c in parsed.conditions]
        value = compile_expr(parsed.expr)(env)
    return all(v is True for v in truths), any(v is False for v in truths), value


@settings(max_examples=EXAMPLES or 300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(exprs, points)
def test_parsed_tree_is_defined_exactly_where_the_text_is_with_the_same_value(text, point):
    try:
        parsed = parse_formula(text)
    except Exception as exc:  # the parser may refuse (e.g. sqrt(-1), 1/0): a clear error, never a tree
        assert type(exc).__name__ == "InvalidClaimError", exc
        return
    exact = {n: sympy.Rational(v.numerator, v.denominator) for n, v in zip("ts", point)}
    ev = _Eval(text, dict(zip("ts", point)), exact)
    node = ast.parse(text, mode="eval").body
    try:
        expected = ev.num(node)
    except Undefined:
        _, some_false, _ = _engine_value(parsed, point)
        assert some_false, (text, point, parsed.conditions)  # undefined as written: a condition fails
        return
    except Undecided:
        return
    all_true, some_false, value = _engine_value(parsed, point)
    assert not some_false and all_true, (text, point, parsed.conditions)
    assert _same_value(value, expected), (text, point, value, expected)


def _mp(x):
    if isinstance(x, Fraction):
        return mpmath.mpf(x.numerator) / x.denominator
    if isinstance(x, fmpq):
        return mpmath.mpf(int(x.p)) / int(x.q)
    if isinstance(x, arb):
        return mpmath.mpf(x.mid().str(60, radius=False))
    return (mpmath.mpf(x.a) + mpmath.mpf(x.b)) / 2  # an mpmath interval


def _same_value(value, expected) -> bool:
    """The engine's value (exact fmpq or an Arb ball) agrees with the oracle's (Fraction or interval)."""
    if isinstance(value, arb) and (value.is_nan() or not value.is_finite()):
        return False
    if isinstance(value, fmpq) and isinstance(expected, Fraction):
        return Fraction(int(value.p), int(value.q)) == expected
    with mpmath.workdps(80):
        a, b = _mp(value), _mp(expected)
        return abs(a - b) <= mpmath.mpf(10) ** -40 * (1 + abs(b))


# --- every method is sound ---------------------------------------------------------------------------------------

def _dense_points(seed: str):
    grid = [Fraction(k, 8) for k in range(-8, 9)]
    out = [(a, b) for a in grid for b in grid[::2]]
    rng = random.Random(seed)
    out += [(Fraction(rng.randint(-60, 60), 60), Fraction(rng.randint(-60, 60), 60)) for _ in range(60)]
    out += [(Fraction(1, 3), Fraction(-1, 3)), (Fraction(-2, 3), Fraction(2, 3)), (Fraction(1, 7), Fraction(0))]
    return out


def _oracle(claim: dict, point: dict):
    try:
        return truth(claim, point)
    except Undecided:
        return None


def _assert_refutation(claim: dict, method: str, cex: dict):
    got = _oracle(claim, cex)
    note(f"{method} counterexample {cex}: oracle {got}")
    assert got is None or got == (True, True, False), (claim["formula"], method, cex, got)


def _assert_no_counterexample(claim: dict, method: str):
    for a, b in _dense_points(claim["formula"]):
        got = _oracle(claim, {"t": a, "s": b})
        assert got is None or got != (True, True, False), (claim["formula"], method, "proved, but fails at",
                                                           (str(a), str(b)))


@settings(max_examples=EXAMPLES or 30, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(formulas)
def test_every_method_agrees_with_evaluation_as_written(formula):
    d = {"id": "rnd", "where": "property", "statement": "s", "formula": formula, "domain": DOMAIN,
         "methods": ["z3", "sympy", "bnb"], "box": BOX, "timeout": 1.0, "budget": {"boxes": 150, "seconds": 0.4}}
    try:
        c = claim_from_dict(d, "property", require_expected=False)
        r = verify_claim(c, opts=Options(samples=40, all_methods=True))
    except Exception as exc:
        assert type(exc).__name__ == "InvalidClaimError", exc  # e.g. sqrt(-1) written: refused, clearly
        assume(False)
    note(f"{formula}: {r.verdict} {[(m.name, m.status) for m in r.methods]}")
    assert not any("inconsistent" in e for e in r.errors), r.errors  # one method proved what another refuted
    for m in r.methods:
        if m.status == "refuted" and m.counterexample:
            _assert_refutation(d, m.name, m.counterexample)
        if m.status == "proved" and m.scope == "domain":
            _assert_no_counterexample(d, m.name)
    if r.verdict == "refuted":
        _assert_refutation(d, "verdict", r.counterexample)


# --- exists-claims: every method decides them by their meaning ---------------------------------------------------

LEMMA = claim_from_dict({"id": "lemma", "where": "property", "statement": "s", "formula": "t <= 1", "domain": DOMAIN,
                         "methods": ["z3"]}, "property", require_expected=False)


def _assert_witness(claim: dict, method: str, witness: dict | None):
    assert witness, (claim["formula"], method, "proved without a witness")
    got = _oracle(claim, witness)
    note(f"{method} witness {witness}: oracle {got}")
    assert got is None or got == (True, True, True), (claim["formula"], method, witness, got)


def _assert_no_witness(claim: dict, method: str):
    for a, b in _dense_points(claim["formula"]):
        got = _oracle(claim, {"t": a, "s": b})
        assert got is None or got != (True, True, True), (claim["formula"], method, "refuted, but holds at",
                                                           (str(a), str(b)))


@settings(max_examples=EXAMPLES or 30, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(formulas, points, st.booleans())
def test_every_method_decides_exists_claims_as_written(formula, point, univariate):
    domain, witness = DOMAIN, {"t": str(point[0]), "s": str(point[1])}
    if univariate:  # one variable: the exact univariate decision of the sympy method applies
        formula, domain, witness = re.sub(r"\bs\b", "t", formula), DOMAIN[:2], {"t": str(point[0])}
    d = {"id": "rnd.exists", "where": "property", "statement": "s", "kind": "exists", "formula": formula,
         "domain": domain, "methods": ["witness", "z3", "sympy", "bnb", "lemmas"], "uses": ["lemma"], "box": BOX,
         "witness": witness, "timeout": 3.0, "budget": {"boxes": 150, "seconds": 0.4}}
    try:
        c = claim_from_dict(d, "property", require_expected=False)
        r = verify_claim(c, {"lemma": LemmaInfo("proved", LEMMA)}, Options(samples=40, all_methods=True))
    except Exception as exc:
        assert type(exc).__name__ == "InvalidClaimError", exc
        assume(False)
    note(f"{formula}: {r.verdict} {[(m.name, m.status) for m in r.methods]}")
    assert not any("inconsistent" in e for e in r.errors), r.errors
    for m in r.methods:
        if m.status == "proved":
            _assert_witness(d, m.name, m.details.get("witness"))
        if m.status == "refuted":
            assert m.counterexample is None, (formula, m.name, m.counterexample)
            _assert_no_witness(d, m.name)
    assert r.counterexample is None
