"""The certificate checker (certify/check.py, the trusted base of issue 16): it accepts genuine certificates
and rejects mutated ones, reads literals exactly, imports only the standard library, never crashes on bad
input, and runs where z3, SymPy, python-flint and numpy are not installed."""
from __future__ import annotations

import ast
import importlib.util
import copy
import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from certify import check as C

ROOT = Path(__file__).resolve().parents[2]
ALLOWED = {"__future__", "argparse", "ast", "fractions", "hashlib", "io", "json", "math", "os", "sys",
           "tokenize", "tomllib"}


def cert(claim, verdict="proved", **parts):
    out = {"format": C.FORMAT, "version": C.VERSION, "claim": {"id": "test.claim", **claim}, "verdict": verdict}
    out.update(parts)
    return out


def accepts(c, lemmas=None):
    C.check_certificate(json.loads(json.dumps(c)), lemmas or {})
    return True


def rejects(c, lemmas=None) -> str:
    with pytest.raises(C.Reject) as exc:
        C.check_certificate(json.loads(json.dumps(c)), lemmas or {})
    return str(exc.value)


CUBIC = {"formula": "t**3 + (1-t)**3 >= 1/4", "domain": ["0 <= t", "t <= 1"]}
# facts: 0: t >= 0, 1: 1 - t >= 0, 2: -(t^3 + (1-t)^3 - 1/4) > 0 (the negated formula)
CUBIC_SQ = cert(CUBIC, proof={"nonempty": {"t": "0"},
                              "cases": [{"psatz": [{"f": [[2, 1]]}, {"sq": [["3", "t - 1/2"]]}]}]})
CUBIC_GRAM = cert(CUBIC, proof={"nonempty": {"t": "1/3"}, "cases": [{"psatz": [
    {"f": [[2, 1]]}, {"gram": {"basis": ["1", "t"], "matrix": [["3/4", "-3/2"], ["-3/2", "3"]]}}]}]})
POSITIVE = {"formula": "1 + t - t**2 > 0", "domain": ["0 <= t", "t <= 1"]}
POSITIVE_BOXES = cert(POSITIVE, proof={"nonempty": {"t": "1"}, "cases": [
    {"bernstein": 2, "boxes": [{"t": ["0", "1/2"]}, {"t": ["1/2", "3/4"]}, {"t": ["3/4", "1"]}]}]})


def test_genuine_certificates_are_accepted():
    assert accepts(CUBIC_SQ) and accepts(CUBIC_GRAM) and accepts(POSITIVE_BOXES)


def test_one_coefficient_changed_is_rejected():
    c = copy.deepcopy(CUBIC_SQ)
    c["proof"]["cases"][0]["psatz"][1]["sq"][0][0] = "2"
    assert "identity does not hold" in rejects(c)
    c = copy.deepcopy(CUBIC_GRAM)
    c["proof"]["cases"][0]["psatz"][1]["gram"]["matrix"][0][0] = "1"
    assert "identity does not hold" in rejects(c)


def test_gram_matrix_made_indefinite_is_rejected():
    c = copy.deepcopy(CUBIC_GRAM)
    g = c["proof"]["cases"][0]["psatz"][1]["gram"]
    g["matrix"] = [["-1/4", "-3/2"], ["-3/2", "3"]]  # the identity then fails too, but PSD is checked first
    assert "positive semidefinite" in rejects(c)
    # an indefinite matrix that still gives a valid identity is rejected: the negative pivot
    c = cert({"formula": "x**2 - 2*x*y + y**2 >= 0", "domain": []}, proof={"nonempty": {"x": "0", "y": "0"},
             "cases": [{"psatz": [{"f": [[0, 1]]}, {"gram": {"basis": ["x", "y"], "matrix": [["1", "-1"], ["-1", "1"]]}}]}]})
    assert accepts(c)
    c["proof"]["cases"][0]["psatz"][1]["gram"] = {"basis": ["x", "y", "1"],
                                                 "matrix": [["1", "-1", "0"], ["-1", "1", "0"], ["0", "0", "-1"]]}
    c["proof"]["cases"][0]["psatz"].append({"c": "1"})
    assert "positive semidefinite" in rejects(c)  # by its negative pivot


def test_asymmetric_gram_matrix_is_rejected():
    c = copy.deepcopy(CUBIC_GRAM)
    c["proof"]["cases"][0]["psatz"][1]["gram"]["matrix"] = [["3/4", "-1"], ["-2", "3"]]
    assert "symmetric" in rejects(c)


def test_sub_box_dropped_or_a_gap_is_rejected():
    c = copy.deepcopy(POSITIVE_BOXES)
    del c["proof"]["cases"][0]["boxes"][1]
    assert "do not cover" in rejects(c)
    c = copy.deepcopy(POSITIVE_BOXES)
    c["proof"]["cases"][0]["boxes"][1] = {"t": ["1/2", "2/3"]}  # gap (2/3, 3/4)
    assert "do not cover" in rejects(c)
    c = copy.deepcopy(POSITIVE_BOXES)
    c["proof"]["cases"][0]["boxes"] = [{"t": ["0", "1/2"]}, {"t": ["1/4", "3/4"]}, {"t": ["1/2", "1"]}]
    assert "overlap" in rejects(c) or "cover" in rejects(c)


def test_bernstein_hull_must_be_implied_by_the_facts():
    c = copy.deepcopy(POSITIVE_BOXES)
    c["claim"]["domain"] = ["0 <= t", "t <= 2"]  # the domain widened: the boxes no longer reach its bound
    assert "range of t" in rejects(c)


PRODUCT = {"formula": "t*(1-t) >= 0", "domain": ["0 <= t", "t <= 1"]}
PRODUCT_CERT = cert(PRODUCT, proof={"nonempty": {"t": "0"}, "cases": [{"psatz": [{"f": [[2, 1]]}, {"f": [[0, 1], [1, 1]]}]}]})


def test_hypothesis_removed_or_domain_widened_or_formula_altered_is_rejected():
    assert accepts(PRODUCT_CERT)
    for mutate in (lambda c: c["claim"]["domain"].pop(),  # "t <= 1" removed: the claim is false
                   lambda c: c["claim"]["domain"].__setitem__(1, "t <= 2"),  # widened: false
                   lambda c: c["claim"].__setitem__("formula", "t*(1-t) >= 1/100"),
                   lambda c: c["claim"].__setitem__("formula", "t*(2-t) >= 0")):
        c = copy.deepcopy(PRODUCT_CERT)
        mutate(c)
        rejects(c)


def test_strictly_positive_term_is_required():
    c = copy.deepcopy(CUBIC_SQ)
    c["proof"]["cases"][0]["psatz"][0]["c"] = "0"
    rejects(c)
    # t >= 0 is not strict: c * t * (...) can vanish, it proves nothing
    c = cert({"formula": "t > 0", "domain": ["t >= 0"]}, proof={"nonempty": {"t": "1"}, "cases": [
        {"psatz": [{"f": [[0, 1]]}, {"f": [[1, 1]]}]}]})
    assert "strictly positive" in rejects(c)


def test_vacuous_domain_is_never_proved():
    c = cert({"formula": "x > 5", "domain": ["x > 1", "x < 0"]}, proof={"nonempty": {"x": "1/2"}, "cases": [
        {"psatz": [{"f": [[0, 1]]}, {"f": [[1, 1]]}]}]})
    assert "not in the domain" in rejects(c)
    del c["proof"]["nonempty"]
    assert "nonempty" in rejects(c)


MINMAX = {"formula": "Min(x, y) <= Max(x, y)", "domain": []}


def _cancel(facts):
    """A two-term identity: a strict fact that is 0, or two facts summing to 0 (one strict)."""
    for i, f in enumerate(facts):
        if f[2] == ">" and not f[1]:
            return {"psatz": [{"f": [[i, 1]]}]}
        for j, g in enumerate(facts):
            if i != j and f[2] == ">" and g[2] != "=" and not C.padd(f[1], g[1]):
                return {"psatz": [{"f": [[i, 1]]}, {"f": [[j, 1]]}]}
    raise AssertionError("no cancelling pair")


def test_case_split_of_min_max():
    _, _, _, cases = C.reduce_claim(MINMAX)
    assert len(cases) == 4  # (Min, Max) = (x, x), (x, y), (y, x), (y, y)
    c = cert(MINMAX, proof={"nonempty": {"x": "0", "y": "1"},
                            "cases": [_cancel(state.facts) for _, state, _ in cases]})
    assert accepts(c)
    c2 = copy.deepcopy(c)
    c2["proof"]["cases"].pop()
    assert "case(s)" in rejects(c2)
    c3 = copy.deepcopy(c)
    c3["proof"]["cases"][1], c3["proof"]["cases"][2] = c3["proof"]["cases"][2], c3["proof"]["cases"][1]
    c3["proof"]["cases"][1]["psatz"][0]["c"] = "2"
    rejects(c3)


def test_square_root_by_an_auxiliary():
    # sqrt(x**2) >= x: r >= 0, r**2 - x**2 = 0, negated x - r > 0;  f**2 + 2 f r + (r**2 - x**2) = 0
    text = {"formula": "sqrt(x**2) >= x", "domain": []}
    _, _, _, cases = C.reduce_claim(text)
    (aux, state, _), = cases
    r = next(iter(state.present))
    kinds = [(f[2], sorted(C.pvars(f[1]))) for f in state.facts]
    ir, ieq, ineg = kinds.index((">=", [r])), kinds.index(("=", sorted([r, "x"]))), len(kinds) - 1
    good = {"psatz": [{"f": [[ineg, 2]]}, {"c": "2", "f": [[ineg, 1], [ir, 1]]}], "ideal": [[ieq, "1"]]}
    c = cert(text, proof={"nonempty": {"x": "1"}, "cases": [good]})
    assert accepts(c)
    c["proof"]["cases"][0]["ideal"] = [[ieq, "2"]]
    rejects(c)


def test_roots_of_different_arguments_are_different_auxiliaries():
    # sqrt(2) and sqrt(1/2) have arguments that differ by a constant factor: two auxiliaries, so the false
    # Eq(sqrt(2), sqrt(1/2)) has no trivial certificate (its negation is not 0 > 0)
    text = {"formula": "Eq(sqrt(2), sqrt(1/2))", "domain": []}
    (aux, state, _), = C.reduce_claim(text)[3]
    assert len(state.present) == 2
    c = cert(text, proof={"nonempty": {}, "cases": [{"psatz": [{"f": [[len(state.facts) - 1, 1]]}]}]})
    rejects(c)
    assert accepts(cert({"formula": "Eq(sqrt(2), sqrt(2))", "domain": []}, proof={"nonempty": {}, "cases": [
        {"psatz": [{"f": [[2, 1]]}]}]}))


def test_witness_and_counterexample_points():
    ex = {"formula": "And(x > 1, x**2 < 5/2)", "domain": [], "kind": "exists"}
    assert accepts(cert(ex, witness={"x": "3/2"}))
    assert accepts(cert(ex, witness={"x": {"root_of": "x**2 - 2", "interval": ["1", "2"]}}))
    assert "formula is not True" in rejects(cert(ex, witness={"x": "2"}))
    assert "isolate one root" in rejects(cert(ex, witness={"x": {"root_of": "x**2 - 2", "interval": ["-2", "2"]}}))
    outside = {"formula": "x**2 < 5/2", "domain": ["x > 1"], "kind": "exists"}
    assert "not in the domain" in rejects(cert(outside, witness={"x": "1/2"}))
    false = {"formula": "t**2 >= t", "domain": ["0 <= t", "t <= 1"]}
    assert accepts(cert(false, "refuted", counterexample={"t": "1/2"}))
    assert "not in the domain" in rejects(cert(false, "refuted", counterexample={"t": "2"}))
    assert "not False" in rejects(cert(false, "refuted", counterexample={"t": "1"}))
    undefined = {"formula": "1/t >= 1", "domain": ["t <= 1"]}
    rejects(cert(undefined, "refuted", counterexample={"t": "0"}))


def test_algebraic_point_needs_a_sign_change_over_its_interval():
    # x = the double root 1 of (x - 1)**2 in (0, 3): one distinct root, but no sign change, so bisection could
    # not follow it (it would drift to 0, where x < 1/2 holds although it is false at x = 1)
    double = {"x": {"root_of": "x**2 - 2*x + 1", "interval": ["0", "3"]}}
    assert "change sign" in rejects(cert({"formula": "x < 1/2", "domain": [], "kind": "exists"}, witness=double))
    simple = {"x": {"root_of": "x**3 - 2*x**2 + x", "interval": ["1/2", "3"]}}  # x (x - 1)**2: no sign change
    assert "change sign" in rejects(cert({"formula": "x > 1/2", "domain": [], "kind": "exists"}, witness=simple))
    cube = {"x": {"root_of": "x**3 - 3*x**2 + 3*x - 1", "interval": ["0", "3"]}}  # (x - 1)**3: odd, accepted
    assert accepts(cert({"formula": "x > 1/2", "domain": [], "kind": "exists"}, witness=cube))
    assert "formula is not True" in rejects(cert({"formula": "x < 1/2", "domain": [], "kind": "exists"},
                                                 witness=cube))


def test_refuted_exists_claim_needs_a_proof_that_the_formula_fails_everywhere():
    # exists x: x**2 < 0 is false; its facts: 0: -x**2 > 0 (the formula itself, not negated);  -x**2 + x**2 = 0
    claim = {"formula": "x**2 < 0", "domain": [], "kind": "exists"}
    proof = {"cases": [{"psatz": [{"f": [[0, 1]]}, {"sq": [["1", "x"]]}]}]}
    assert accepts(cert(claim, "refuted", proof=proof))
    del proof["cases"][0]["psatz"][1]
    assert "identity does not hold" in rejects(cert(claim, "refuted", proof=proof))
    true = {"formula": "x**2 < 1", "domain": [], "kind": "exists"}  # true: no proof of its falsity is accepted
    assert "identity does not hold" in rejects(cert(true, "refuted", proof={"cases": [
        {"psatz": [{"f": [[0, 1]]}, {"sq": [["1", "x"]]}]}]}))


def test_split_step():
    ok = {"formula": "t >= 0", "domain": ["t >= 1"]}  # facts 0: t - 1 >= 0, 1: -t > 0; the split adds fact 2
    pos = {"psatz": [{"f": [[1, 1]]}, {"f": [[2, 1]]}]}  # fact 2: t >= 0;  (-t) + t = 0
    neg = {"psatz": [{"f": [[2, 1]]}, {"f": [[0, 1]]}, {"c": "1"}]}  # fact 2: -t > 0;  (-t) + (t - 1) + 1 = 0
    c = cert(ok, proof={"nonempty": {"t": "1"}, "cases": [{"split": "t", "pos": pos, "neg": neg}]})
    assert accepts(c)
    swapped = copy.deepcopy(c)
    swapped["proof"]["cases"][0]["split"] = "-t"  # pos would add -t >= 0, neg t > 0
    assert "identity does not hold" in rejects(swapped)
    c["proof"]["cases"][0]["neg"]["psatz"].pop()  # the neg side is checked too
    assert "identity does not hold" in rejects(c)


def test_points_refine_until_decided_and_an_irrational_equality_is_never_decided():
    sqrt2 = {"x": {"root_of": "x**2 - 2", "interval": ["1", "2"]}}
    close = {"formula": "x**2 < 2 + 1/10**40", "domain": [], "kind": "exists"}  # needs more than 64 bits
    assert accepts(cert(close, witness=sqrt2))
    assert "formula is not True" in rejects(cert({**close, "formula": "x**2 < 2 - 1/10**40"}, witness=sqrt2))
    exact = {"formula": "Eq(x**2, 2)", "domain": [], "kind": "exists"}  # true, but intervals never show it
    assert "cannot decide" in rejects(cert(exact, witness=sqrt2))


def test_rational_exponent_is_a_root_auxiliary():
    # x**(3/2) >= 0 for x >= 0: the root r = x**(1/2) has the facts r >= 0, r**2 - x = 0; negated -r**3 > 0
    text = {"formula": "x**(3/2) >= 0", "domain": ["x >= 0"]}
    (_, state, _), = C.reduce_claim(text)[3]
    r, = state.present
    kinds = [(f[2], C.pvars(f[1])) for f in state.facts]
    ir, ineg = kinds.index((">=", {r})), len(kinds) - 1
    assert ("=", {r, "x"}) in kinds
    assert state.facts[ineg][1] == C.pscale(C.ppow(C.pvar(r), 3), -1)
    c = cert(text, proof={"nonempty": {"x": "4"}, "cases": [{"psatz": [{"f": [[ineg, 1]]}, {"f": [[ir, 3]]}]}]})
    assert accepts(c)
    c["proof"]["cases"][0]["psatz"][1]["f"] = [[ir, 2]]
    rejects(c)


def test_formula_connectives_reduce_to_the_same_facts():
    def facts(formula):
        return [f[:3] for _, s, _ in C.reduce_claim({"formula": formula, "domain": []})[3] for f in s.facts]
    assert facts("Implies(x >= 1, x**2 >= 1)") == facts("Or(x < 1, x**2 >= 1)")
    assert facts("Not(x < Rational(1, 3))") == facts("x >= 1/3") == facts("And(True, x >= 1/3)")


def test_erratum_needs_a_proved_correction():
    base = {"formula": "t**2 >= t", "domain": ["0 <= t", "t <= 1"]}
    corr = {"formula": "t >= t**2", "domain": ["0 <= t", "t <= 1"]}
    # corrected: facts 0: t >= 0, 1: 1 - t >= 0, 2: -(t - t^2) > 0;  t - t^2 = t (1 - t)
    good = {**corr, "proof": {"nonempty": {"t": "0"}, "cases": [{"psatz": [{"f": [[2, 1]]}, {"f": [[0, 1], [1, 1]]}]}]}}
    assert accepts(cert(base, "erratum", counterexample={"t": "1/2"}, correction=good))
    bad = copy.deepcopy(good)
    bad["proof"]["cases"][0]["psatz"].pop()
    rejects(cert(base, "erratum", counterexample={"t": "1/2"}, correction=bad))
    rejects(cert(base, "erratum", counterexample={"t": "1/2"}))


def test_lemma_chain():
    lemma = {"formula": "x**2 >= 0", "domain": []}
    # lemma: facts 0: -x^2 > 0;  x^2 is a square
    lcert = cert(lemma, proof={"nonempty": {"x": "0"}, "cases": [{"psatz": [{"f": [[0, 1]]}, {"sq": [["1", "x"]]}]}]})
    assert accepts(lcert)
    claim = {"formula": "x**2 + 1 > 0", "domain": []}
    # claim: fact 0: -(x^2 + 1) >= 0; the lemma's hypothesis is True (to refute: False = an empty
    # disjunction), after it fact 2: x^2 >= 0;  [x^2] + [-(x^2 + 1)] + 1 = 0
    proof = {"lemma": "L", "by": {"cases": 1, "each": []},
             "then": {"psatz": [{"f": [[1, 1]]}, {"f": [[0, 1]]}, {"c": "1"}]}}
    c = cert(claim, proof={"nonempty": {"x": "0"}, "cases": [proof]}, uses=["L"])
    assert accepts(c, {"L": {"formula": lemma["formula"], "domain": [], "kind": "forall"}})
    assert "no checked proof" in rejects(c)  # the lemma's certificate not checked


def test_check_dir_orders_lemmas_and_reports_each_file(tmp_path):
    lemma = cert({"formula": "x**2 >= 0", "domain": []},
                 proof={"nonempty": {"x": "0"}, "cases": [{"psatz": [{"f": [[0, 1]]}, {"sq": [["1", "x"]]}]}]})
    lemma["claim"]["id"] = "a.lemma"
    main = cert({"formula": "x**2 + 1 > 0", "domain": []}, uses=["a.lemma"], proof={"nonempty": {"x": "0"}, "cases": [
        {"lemma": "a.lemma", "by": {"cases": 1, "each": []},
         "then": {"psatz": [{"f": [[1, 1]]}, {"f": [[0, 1]]}, {"c": "1"}]}}]})
    main["claim"]["id"] = "b.main"
    (tmp_path / "a.lemma.json").write_text(json.dumps(lemma))
    (tmp_path / "b.main.json").write_text(json.dumps(main))
    (tmp_path / "c.broken.json").write_text("{not json")
    (tmp_path / "d.wrong.json").write_text(json.dumps({"format": "other"}))
    out = C.check_dir(str(tmp_path))
    assert out["a.lemma"] == "checked" and out["b.main"] == "checked"
    assert out["c.broken"].startswith("rejected: ") and out["d.wrong"].startswith("rejected: ")
    lemma["proof"]["cases"][0]["psatz"][1]["sq"][0][0] = "1/2"
    (tmp_path / "a.lemma.json").write_text(json.dumps(lemma))
    out = C.check_dir(str(tmp_path))
    assert out["a.lemma"].startswith("rejected: ") and "no checked proof" in out["b.main"]


def test_lemmas_that_use_each_other_are_rejected(tmp_path):
    # each proof is valid without its lemma, but a cycle of uses is never a proof order
    for me, other in (("a.one", "b.two"), ("b.two", "a.one")):
        c = cert({"formula": "x**2 >= 0", "domain": []}, uses=[other],
                 proof={"nonempty": {"x": "0"}, "cases": [{"psatz": [{"f": [[0, 1]]}, {"sq": [["1", "x"]]}]}]})
        c["claim"]["id"] = me
        (tmp_path / f"{me}.json").write_text(json.dumps(c))
    out = C.check_dir(str(tmp_path))
    assert set(out) == {"a.one", "b.two"} and all(v.startswith("rejected: ") for v in out.values()), out
    assert "rejected: cyclic uses" in out.values(), out  # the reason is named, not only its consequence


@pytest.mark.parametrize("text, value", [
    ("0x1e3", 483), ("0o17", 15), ("0b101", 5), ("1_000", 1000), ("2.97", Fraction(297, 100)),
    ("1e-3", Fraction(1, 1000)), ("1E3", 1000), ("1_0.5", Fraction(21, 2)), (".5", Fraction(1, 2)),
    ("5.", 5), ("0.1", Fraction(1, 10)), ("123456789012345678901234567890", 123456789012345678901234567890),
])
def test_literals_are_read_exactly(text, value):
    assert C.read(text) == ("n", Fraction(value))


def test_carriage_returns_and_multiline_texts():
    assert C.poly("x + 16") == C.rat(C.read("(x +\r 0x10)"), C.Aux(), C.State([], set()))[0]
    assert C.poly("5/2*x") == C.rat(C.read("(2.5 *\r\n x)\r"), C.Aux(), C.State([], set()))[0]


@pytest.mark.parametrize("bad", ["x == 1", "0 <= t <= 1", "exp(x)", "pi*x", "x and y", "lambda: 1", "x[0]",
                                 "_x + 1", "1j", "x.real", "f(x)", "'a'", "x if y else z"])
def test_reader_refuses_what_is_not_the_language(bad):
    with pytest.raises(C.Reject):
        C.resolve(bad if "<" in bad or "=" in bad else f"{bad} >= 0", [])


def test_definedness_counts_as_written():
    # sqrt(t - 1)**2 >= 0 on [0, 2]: only t >= 1 counts; the defining condition is a fact
    cons, conds, form, _ = C.resolve("sqrt(t - 1)**2 >= 0", ["0 <= t", "t <= 2"])
    assert conds == [(">=", ("-", ("v", "t"), ("n", 1)), C.ZERO)] or len(conds) == 1
    c = cert({"formula": "1/(x - x) >= 0", "domain": []},  # no point counts: x - x != 0 is never true
             proof={"nonempty": {"x": "1"}, "cases": [{"psatz": [{"f": [[0, 1]]}]}]})
    assert "identically 0" in rejects(c)
    with pytest.raises(C.Reject):
        C.resolve("sqrt(-1) >= 0", [])


def test_checker_imports_only_the_standard_library():
    tree = ast.parse((ROOT / "certify" / "check.py").read_text())
    mods = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            mods |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, "the checker imports nothing of certify"
            mods.add(node.module.split(".")[0])
    assert mods <= ALLOWED, mods - ALLOWED
    floats = [n for n in ast.walk(tree) if (isinstance(n, ast.Constant) and isinstance(n.value, float))
              or (isinstance(n, ast.Name) and n.id == "float")]
    assert not floats, "no floating point in the checker"


def test_layer_test_agrees_the_checker_is_standard_library_only():
    spec = importlib.util.spec_from_file_location("layers", ROOT / "tests" / "architecture" / "test_layers.py")
    layers = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(layers)
    assert layers.LAYERS["certify.check"] == 0  # below everything of certify but its errors
    assert layers.imports(ROOT / "certify" / "check.py") == set()  # and it imports none of certify at all


def test_checker_runs_without_any_third_party_package(tmp_path):
    (tmp_path / "test.claim.json").write_text(json.dumps(CUBIC_SQ))
    code = ("import sys\n"
            "for m in ('z3', 'sympy', 'flint', 'numpy', 'scipy', 'cvxpy', 'rich'):\n"
            "    sys.modules[m] = None\n"
            "from certify.cli import main\n"
            "code = main(['check', sys.argv[1]])\n"
            "assert not [m for m in sys.modules if m.startswith('certify') and m not in "
            "('certify', 'certify.check', 'certify.cli', 'certify.cli.output', 'certify.cli.signals', 'certify.errors')], sorted(sys.modules)\n"
            "sys.exit(code)\n")
    r = subprocess.run([sys.executable, "-S", "-c", code, str(tmp_path)], cwd=ROOT, capture_output=True,
                       text=True, env={"PYTHONPATH": str(ROOT)}, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "test.claim: checked" in r.stdout and "1 checked, 0 rejected" in r.stdout
    r = subprocess.run([sys.executable, "-S", "-m", "certify.check", "--json", str(tmp_path)], cwd=ROOT,
                       capture_output=True, text=True, env={"PYTHONPATH": str(ROOT)}, timeout=120)
    assert r.returncode == 0 and json.loads(r.stdout)["ok"] is True


JSON = st.recursive(st.none() | st.booleans() | st.integers(-3, 3) | st.text(max_size=6)
                    | st.sampled_from(["1/2", "t", "x**2", "-1", "0", ">", ">="]),
                    lambda kids: st.lists(kids, max_size=3) | st.dictionaries(st.sampled_from(
                        ["psatz", "f", "c", "sq", "gram", "cases", "each", "cut", "by", "then", "split", "pos",
                         "neg", "bernstein", "boxes", "ideal", "lemma", "basis", "matrix"]), kids, max_size=3),
                    max_leaves=12)


@settings(max_examples=300, deadline=None)
@given(JSON, st.integers(0, 3))
def test_malformed_proofs_are_rejected_never_crash(junk, where):
    c = copy.deepcopy(CUBIC_SQ)
    if where == 0:
        c["proof"]["cases"][0] = junk
    elif where == 1:
        c["proof"]["cases"][0]["psatz"].append(junk)
    elif where == 2:
        c["proof"] = junk
    else:
        c["claim"]["domain"] = junk
    try:
        C.check_certificate(json.loads(json.dumps(c)), {})
    except C.Reject:
        pass


def test_check_dir_never_raises_on_bad_files(tmp_path):
    for i, text in enumerate(["[]", "null", "{}", '{"format": "certify-certificate", "version": 1}',
                              json.dumps({**CUBIC_SQ, "claim": {"id": "x2"}}),
                              json.dumps({**CUBIC_SQ, "claim": {**CUBIC_SQ["claim"], "id": "x3", "formula": 5}}),
                              json.dumps({**CUBIC_SQ, "proof": {"nonempty": {"t": "0"}, "cases": [{"cut": 1}]}})]):
        name = ["x0", "x1", "x2", "x3", "x4", "x5", "x6"][i]
        data = json.loads(text) if text.startswith("{") and "claim" in text else None
        if isinstance(data, dict) and isinstance(data.get("claim"), dict):
            data["claim"]["id"] = name
            text = json.dumps(data)
        (tmp_path / f"{name}.json").write_text(text)
    out = C.check_dir(str(tmp_path))
    assert len(out) == 7 and all(v.startswith("rejected: ") for v in out.values()), out


# Each malformed claim text or proof is rejected by its own check: the reason names that check, so the
# test fails if the check were removed (the text would be accepted or rejected for another reason).
BAD_CLAIMS = [
    ({"formula": "t >= " + "1" * 101, "domain": []}, "unsupported literal"),
    ({"formula": "t >= 1e101", "domain": []}, "too large"),
    ({"formula": "", "domain": []}, "non-empty string"),
    ({"formula": "t >=", "domain": []}, "cannot parse"),
    ({"formula": "t" * 20001 + " >= 0", "domain": []}, "non-empty string"),
    ({"formula": "And(" + ", ".join(["t + t > 0"] * 900) + ")", "domain": []}, "formula too large"),
    ({"formula": "-" * 70 + "t >= 0", "domain": []}, "nested too deeply"),
    ({"formula": "t % 2 >= 0", "domain": []}, "operator Mod not allowed"),
    ({"formula": "sqrt(t, 2) >= 0", "domain": []}, "sqrt takes 1..1 arguments"),
    ({"formula": "Rational(t, 2) >= 0", "domain": []}, "Rational(p, q) needs constants"),
    ({"formula": "diff(t**2, 2) >= 0", "domain": []}, "differentiates by variable names"),
    ({"formula": "Rational(0**-1) >= 0", "domain": []}, "0 to a negative power"),
    ({"formula": "Rational(2**5000) >= 0", "domain": []}, "constant too large"),
    ({"formula": "Rational(1/0) >= 0", "domain": []}, "division by zero"),
    ({"formula": "t + (t > 1) >= 0", "domain": []}, "a number expected"),
    ({"formula": "t + 1", "domain": []}, "a relation expected"),
    ({"formula": "t >= 0", "domain": "t >= 0"}, "domain must be a list"),
    ({"formula": "t >= 0", "domain": [], "kind": "sometimes"}, "unknown kind"),
    ({"formula": "t >= 0", "domain": [], "kind": "identity"}, "needs a formula Eq"),
    ({"formula": "a >= 0", "domain": ["Eq(a, b + 1)", "Eq(b, a + 1)"]}, "cyclic definitions"),
    ({"formula": "diff(a, t) >= 0", "domain": ["Eq(a, t**2)"]}, "diff(...) of a defined"),
    ({"formula": "t**s >= 0", "domain": []}, "non-constant exponent needs a positive rational base"),
    ({"formula": " + ".join(f"Abs(t{i})" for i in range(13)) + " >= 0", "domain": []}, "too many Abs/Min/Max"),
    ({"formula": "t**101 >= 0", "domain": []}, "exponent too large"),
    ({"formula": "t**(1/33) >= 0", "domain": []}, "exponent too large"),
    ({"formula": "root(t, 33) >= 0", "domain": []}, "needs 1 <= k <= 32"),
    ({"formula": "sqrt(t - t - 1) >= 0", "domain": []}, "root of the negative constant"),
    ({"formula": "2**(1/t) >= 0", "domain": []}, "must be a polynomial"),
    ({"formula": "2**(t + 1/2) >= 0", "domain": []}, "needs an integer k"),
    ({"formula": "diff(sqrt(t), t) >= 0", "domain": []}, "diff of roots is not supported"),
]


@pytest.mark.parametrize("claim, reason", BAD_CLAIMS)
def test_each_malformed_claim_text_is_rejected_by_its_check(claim, reason):
    assert reason in rejects(cert(claim, proof={"nonempty": {}, "cases": [{"psatz": [{"c": "1"}]}]}))


BAD_STEPS = [
    ({"split": 5, "pos": {}, "neg": {}}, "a polynomial must be a string"),
    ({"split": "t + * 2", "pos": {}, "neg": {}}, "a term must be numbers and names"),
    ({"split": "t**x", "pos": {}, "neg": {}}, "an exponent must be a number"),
    ({"split": "t**1001", "pos": {}, "neg": {}}, "exponents are integers 0..1000"),
    ({"split": "t**2.5", "pos": {}, "neg": {}}, "exponents are integers 0..1000"),
    ({"split": "2j*t", "pos": {}, "neg": {}}, "unsupported literal"),
    ({"split": "sqrt*t", "pos": {}, "neg": {}}, "name 'sqrt' not allowed"),
    ({"split": "_x*t", "pos": {}, "neg": {}}, "name '_x' not allowed"),
    ({"split": "t/x", "pos": {}, "neg": {}}, "division by numbers only"),
    ({"split": "t/0", "pos": {}, "neg": {}}, "division by zero"),
    ({"split": "t t", "pos": {}, "neg": {}}, "unexpected 't'"),
    ({"psatz": [{"c": True}]}, "expected a rational string"),
    ({"psatz": [{"c": "1/0"}]}, "is not a rational p/q"),
    ({"psatz": [{"c": "1.5"}]}, "is not a rational p/q"),
    ({"psatz": [{"c": "3/"}]}, "is not a rational p/q"),
    ({"psatz": [{"c": "/3"}]}, "is not a rational p/q"),
]


@pytest.mark.parametrize("step, reason", BAD_STEPS)
def test_each_malformed_proof_polynomial_is_rejected_by_its_check(step, reason):
    assert reason in rejects(cert(CUBIC, proof={"nonempty": {"t": "0"}, "cases": [step]}))


@pytest.mark.parametrize("value", [True, 0.5, None])
def test_a_point_coordinate_must_be_an_exact_rational(value):
    assert "expected an exact rational" in rejects(cert(CUBIC, proof={"nonempty": {"t": value}, "cases": [{}]}))


def nested_splits(k):
    step = {"psatz": [{"c": "1"}]}
    for _ in range(k):
        step = {"split": "t", "pos": step, "neg": {"psatz": [{"c": "1"}]}}
    return step


FALSE = {"formula": "t >= 2", "domain": ["0 <= t", "t <= 1"]}  # facts: 0: t >= 0, 1: 1 - t >= 0, 2: 2 - t > 0
ORS = {"formula": "t**2 >= t", "domain": ["Or(t <= 0, t >= 1)"]}  # fact 0: the disjunction
BAD_PROOFS = [
    (FALSE, {"t": "sqrt(2)"}, {}, "is not a rational number"),
    (FALSE, {"t": "0"}, [], "a proof step must be an object"),
    (FALSE, {"t": "0"}, nested_splits(401), "a proof step must be an object"),
    (FALSE, {"t": "0"}, {"cut": "t", "by": {}, "then": {}}, "cut is [poly, op]"),
    (FALSE, {"t": "0"}, {"cut": ["t", "<"], "by": {}, "then": {}}, "cut op must be"),
    (FALSE, {"t": "0"}, {"cases": 2, "each": []}, "cases needs a disjunction"),
    (ORS, {"t": "0"}, {"cases": 0, "each": [{"psatz": [{"c": "1"}]}]}, "cases needs a disjunction"),
    (FALSE, {"t": "0"}, {"lemma": "other", "by": {}, "then": {}}, "not among the checked lemmas"),
    (FALSE, {"t": "0"}, {"psatz": [{"f": [[3, 1]]}]}, "no fact 3"),
    (FALSE, {"t": "0"}, {"psatz": [{"f": [[True, 1]]}]}, "no fact True"),
    (FALSE, {"t": "0"}, {"psatz": {"c": "1"}}, "psatz is a list of terms"),
    (FALSE, {"t": "0"}, {"psatz": [{"c": "1", "x": "1"}]}, "a term has c, f, sq or gram"),
    # with a negative constant, 1 + (-1) = 0 would "prove" the false t >= 2
    (FALSE, {"t": "0"}, {"psatz": [{"c": "1"}, {"c": "-1"}]}, "a term's constant must be >= 0"),
    (FALSE, {"t": "0"}, {"psatz": [{"c": "1"}, {"sq": [["-1", "1"]]}]}, "a square's weight must be >= 0"),
    (FALSE, {"t": "0"}, {"psatz": [{"f": [[2, 0]]}, {"c": "-1"}]}, "exponents >= 1"),
]


@pytest.mark.parametrize("claim, point, step, reason", BAD_PROOFS)
def test_each_malformed_or_unsound_proof_step_is_rejected_by_its_check(claim, point, step, reason):
    assert reason in rejects(cert(claim, proof={"nonempty": point, "cases": [step]}))


ROOTED = {"formula": "x > 1", "domain": [], "kind": "exists"}
SQRT2 = {"root_of": "x**2 - 2", "interval": ["1", "2"]}
ZEROS = {"formula": "t >= 2", "domain": ["0 <= t", "t <= 1", "Eq(t**2 - 1/4, 0)"]}  # fact 2: t**2 - 1/4 = 0
BAD_PARTS = [
    # Bernstein steps (each unsound without its check: FALSE and ZEROS are false claims)
    (ORS, {"proof": {"nonempty": {"t": "0"}, "cases": [{"bernstein": 0, "boxes": [{"t": ["0", "1"]}]}]}},
     "bernstein refutes an atom"),
    (FALSE, {"proof": {"nonempty": {"t": "0"}, "cases": [{"bernstein": 2, "boxes": []}]}}, "boxes is a list"),
    (FALSE, {"proof": {"nonempty": {"t": "0"}, "cases": [{"bernstein": 2, "boxes": [{"s": ["0", "1"]}]}]}},
     "every variable of the fact needs a range"),
    (FALSE, {"proof": {"nonempty": {"t": "0"}, "cases": [{"bernstein": 2, "boxes": [
        {"t": ["0", "1/2"]}, {"t": ["1/2"]}]}]}}, "box ranges differ"),
    (FALSE, {"proof": {"nonempty": {"t": "0"}, "cases": [{"bernstein": 2, "boxes": [{"t": ["1", "0"]}]}]}},
     "lo < hi"),
    (FALSE, {"proof": {"nonempty": {"t": "0"}, "cases": [{"bernstein": 2, "boxes": [
        {"t": ["0", "1/2"]}, {"t": ["1/4", "1/2"]}, {"t": ["3/4", "1"]}]}]}}, "two boxes overlap"),
    (FALSE, {"proof": {"nonempty": {"t": "0"}, "cases": [{"bernstein": 2, "boxes": [{"t": ["0", "1"]}]}]}},
     "wrong sign"),
    (ZEROS, {"proof": {"nonempty": {"t": "1/2"}, "cases": [{"bernstein": 2, "boxes": [{"t": ["0", "1"]}]}]}},
     "both signs"),
    (ZEROS, {"proof": {"nonempty": {"t": "1/2"}, "cases": [{"psatz": [{"c": "1"}], "ideal": [[0, "1"]]}]}},
     "ideal terms multiply equality facts"),
    (FALSE, {"proof": {"nonempty": {"t": "0"}, "cases": [{"psatz": [{"c": "1", "gram": []}]}]}},
     "gram is {basis, matrix}"),
    (FALSE, {"proof": {"nonempty": {"t": "0"}, "cases": [{"psatz": [{"c": "1", "gram": {
        "basis": ["1", "t"], "matrix": [["1"]]}}]}]}}, "must be square"),
    # points
    (ROOTED, {"witness": "x"}, "a point is {var: value}"),
    (ROOTED, {"witness": {"x": {"root_of": "x**2 - 2"}}}, "algebraic: root_of, interval"),
    (ROOTED, {"witness": {"x": {"root_of": "x*y - 2", "interval": ["1", "2"]}}}, "one variable"),
    (ROOTED, {"witness": {"x": {"root_of": "x**2 - 2", "interval": ["2", "1"]}}}, "lo < hi, no root at an end"),
    (ROOTED, {"witness": {"x": {"root_of": "x**2 - 1", "interval": ["1", "2"]}}}, "lo < hi, no root at an end"),
    (ROOTED, {"witness": {}}, "the point gives no value for 'x'"),
    ({"formula": "2**x > 2", "domain": [], "kind": "exists"}, {"witness": {"x": SQRT2}}, "irrational exponent"),
    ({"formula": "x**101 > 1", "domain": [], "kind": "exists"}, {"witness": {"x": SQRT2}}, "exponent too large"),
    ({"formula": "t**s > 0", "domain": [], "kind": "exists"}, {"witness": {"t": "2", "s": "1"}},
     "non-constant exponent needs a positive rational base"),
    # the certificate's structure and verdicts
    (FALSE, {}, "proof needs cases"),
    (FALSE, {"proof": {"cases": [{"psatz": [{"c": "1"}]}]}}, "a proof needs a domain point (nonempty)"),
    (FALSE, {"format": "other"}, "not a certify-certificate version 1 file"),
    (FALSE, {"version": 2}, "not a certify-certificate version 1 file"),
    (FALSE, {"verdict": "maybe"}, "unknown verdict 'maybe'"),
    (FALSE, {"verdict": "erratum", "correction": "t >= 0"}, "correction must be an object"),
    (FALSE, {"uses": "other", "proof": {"nonempty": {"t": "0"}, "cases": [{}]}}, "uses is a list of ids"),
    (ROOTED, {"verdict": "erratum", "counterexample": {"x": "0"}}, "an exists claim is proved or refuted"),
    (ROOTED, {}, "an exists claim is proved by a witness"),
    (FALSE, {"verdict": "refuted"}, "a refutation needs a counterexample"),
    (FALSE, {"verdict": "erratum", "counterexample": {"t": "0"}}, "an erratum needs its correction"),
]


@pytest.mark.parametrize("claim, parts, reason", BAD_PARTS)
def test_each_malformed_or_unsound_certificate_part_is_rejected_by_its_check(claim, parts, reason):
    c = cert(claim, **parts)
    if "format" in parts or "version" in parts:
        c.update(parts)
    assert reason in rejects(c)


def test_claim_without_its_id_and_lemma_with_partial_abs_are_rejected():
    c = cert(FALSE, proof={"nonempty": {"t": "0"}, "cases": [{}]})
    del c["claim"]["id"]
    assert "claim: {id" in rejects(c)
    lemma = {"formula": "Abs(1/t) >= 0", "domain": [], "kind": "forall"}
    c = cert(FALSE, proof={"nonempty": {"t": "0"}, "cases": [{}]}, uses=["lem"])
    assert "partial arguments" in rejects(c, {"lem": lemma})


def test_certificate_against_the_ledger_needs_the_entry_and_its_verdict():
    entry = {"id": "test.claim", "formula": FALSE["formula"], "domain": FALSE["domain"], "expected": "refuted"}
    c = cert(FALSE, "refuted", counterexample={"t": "0"})
    c["claim"]["sha256"] = C.entry_hash(entry)
    C.check_certificate(json.loads(json.dumps(c)), {}, {"test.claim": entry})  # accepted as it stands
    with pytest.raises(C.Reject, match="no claim with this id"):
        C.check_certificate(c, {}, {"other": entry})
    with pytest.raises(C.Reject, match="the ledger expects proved, not refuted"):
        C.check_certificate(c, {}, {"test.claim": entry | {"expected": "proved"}})
