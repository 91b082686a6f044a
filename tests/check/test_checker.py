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
