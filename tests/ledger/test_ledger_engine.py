"""Tests of the claim-checking engine (certify/ledger): true claims of Zhang & Wang (2003) are proved, and
mutants of them (a constant changed by 1 %, a condition dropped, an inequality flipped) are refuted with a
counterexample that an independent check (SymPy exact arithmetic / mpmath at 100 digits) confirms."""
from __future__ import annotations

import json

import mpmath
import pytest
import sympy

from certify.errors import InvalidClaimError
from certify.ledger import claim_from_dict, load_claims, resolve, verify_all, verify_claim
from certify.ledger.run.engine import Options
from certify.ledger.language.parsing import parse

H2 = "Eq(h2, 2*w1*d1*t*(1-t)/((1-t)**2 + 2*w1*t*(1-t) + t**2))"
H3 = ("Eq(h3, (3*w1*d1*t*(1-t)**2 + 3*w2*d2*t**2*(1-t))"
      "/((1-t)**3 + 3*w1*t*(1-t)**2 + 3*w2*t**2*(1-t) + t**3))")
H4 = ("Eq(h4, (4*w1*d1*(1-t)**3*t + 6*w2*d2*(1-t)**2*t**2 + 4*w3*d3*(1-t)*t**3)"
      "/((1-t)**4 + 4*w1*(1-t)**3*t + 6*w2*(1-t)**2*t**2 + 4*w3*(1-t)*t**3 + t**4))")
QUAD = ["t >= 0", "t <= 1", "w1 > 0", "d1 >= 0", H2]
CUBIC = ["t >= 0", "t <= 1", "w1 > 0", "w2 > 0", "d1 >= 0", "d2 >= 0", "Eq(m, Min(w1, w2))", H3]
QUARTIC = ["t >= 0", "t <= 1", "w1 > 0", "w2 > 0", "w3 > 0", "d1 >= 0", "d2 >= 0", "d3 >= 0",
           "Eq(m, Min(w1, w2, w3))", H4]
EQ15 = "h3 <= 3/(1 + 3*m)*sqrt(((w1*d1)**2 + (w2*d2)**2)/2)"
FAST = Options(samples=100)


def claim(cid, formula, domain, expected="proved", **kw):
    """A claim dict in the schema format."""
    d = {"id": cid, "where": "test", "statement": cid, "formula": formula, "domain": domain,
         "expected": expected}
    d.update(kw)
    return claim_from_dict(d, "test")


def independent_value(c, point):
    """Evaluate domain and formula of claim ``c`` at ``point`` independently of the engine's Arb code:
    SymPy exact substitution, and mpmath at 100 digits where the values are irrational."""
    res = resolve(c)
    sub = {s: sympy.Rational(point[s.name]) for s in res.free}

    def truth(rel):
        val = rel.xreplace(sub)
        if val in (sympy.true, sympy.false):
            return bool(val)
        # irrational: compare with mpmath at 100 digits (margins far above 10^-90 in these tests)
        lhs, rhs = val.args
        with mpmath.workdps(100):
            a = mpmath.mpf(sympy.N(lhs, 100))
            b = mpmath.mpf(sympy.N(rhs, 100))
        assert abs(a - b) > mpmath.mpf(10) ** -90
        return bool(type(val)(sympy.Float(str(a), 100), sympy.Float(str(b), 100)))

    domain_ok = all(truth(d) for d in res.domain)
    formula = res.formula.xreplace(sub)
    if formula not in (sympy.true, sympy.false):
        formula = sympy.true if truth(res.formula) else sympy.false
    return domain_ok, bool(formula)


def assert_refuted(c, opts=FAST):
    r = verify_claim(c, opts=opts)
    assert r.verdict == "refuted", (r.verdict, [m.to_json() for m in r.methods])
    assert r.counterexample
    domain_ok, formula_ok = independent_value(c, r.counterexample)
    assert domain_ok and not formula_ok, r.counterexample
    return r


# --- true claims of the paper are proved ------------------------------------------------------------------

def test_eq12_proved():
    r = verify_claim(claim("eq12", "h2 <= w1*d1/(1 + w1)", QUAD), opts=FAST)
    assert r.verdict == "proved" and r.decided_by == "z3"


def test_eq13_proved():
    r = verify_claim(claim("eq13", "h3 <= 3/(1 + 3*m)*Max(w1*d1, w2*d2)", CUBIC), opts=FAST)
    assert r.verdict == "proved"


def test_eq17_proved():
    r = verify_claim(claim("eq17", "h4 <= 7/(1 + 7*m)*Max(w1*d1, w2*d2, w3*d3)", QUARTIC), opts=FAST)
    assert r.verdict == "proved"


def eq15_chain(extra_domain=("m <= 7/3",)):
    """(15) through the paper's own chain: Cauchy, the min-weight step, the maximum of f3 at u = 1/4."""
    dom = CUBIC + list(extra_domain)
    S = "sqrt((w1*d1)**2 + (w2*d2)**2)"
    A = f"3*{S}*sqrt((t**2*(1-t)**4 + t**4*(1-t)**2)/((1-t)**3 + 3*w1*t*(1-t)**2 + 3*w2*t**2*(1-t) + t**3)**2)"
    B = f"3*{S}*sqrt(t**2*(1-t)**2*(1 - 2*t*(1-t))/(1 + 3*(m - 1)*t*(1-t))**2)"
    F3 = "t**2*(1-t)**2*(1 - 2*t*(1-t))/(1 + 3*(m - 1)*t*(1-t))**2 <= 1/(2*(1 + 3*m)**2)"
    return [
        claim("L.cauchy", f"h3 <= {A}", CUBIC, methods=["z3"]),
        claim("L.minweight", f"{A} <= {B}", CUBIC, methods=["z3"]),
        claim("L.f3max", F3, dom, methods=["z3"]),
        claim("L.conclude", f"{B} <= 3/(1 + 3*m)*sqrt(((w1*d1)**2 + (w2*d2)**2)/2)", dom,
              methods=["lemmas"], uses=["L.f3max"]),
        claim("eq15", EQ15, dom, methods=["lemmas"], uses=["L.cauchy", "L.minweight", "L.conclude"]),
    ]


def test_eq15_proved_by_lemma_chain():
    results = {r.id: r for r in verify_all(eq15_chain(), FAST)}
    assert all(r.verdict == "proved" for r in results.values()), {k: r.verdict for k, r in results.items()}
    assert results["eq15"].decided_by == "lemmas"


def test_lemmas_need_proved_lemmas():
    chain = eq15_chain()
    # the f3 maximum without m <= 7/3 is false -> the chain must not prove (15)
    chain[2] = claim("L.f3max", chain[2].formula, CUBIC, expected="refuted", methods=["z3"])
    results = {r.id: r for r in verify_all(chain, FAST)}
    assert results["L.f3max"].verdict == "refuted"
    assert results["L.conclude"].verdict != "proved"
    assert results["eq15"].verdict != "proved"


def test_lemma_implication_must_hold():
    # a proved lemma that does not imply the claim
    lem = claim("L.weak", "h2 <= d1", QUAD, methods=["z3"])
    c = claim("C", "h2 <= w1*d1/(2 + w1)", QUAD, methods=["lemmas"], uses=["L.weak"])
    results = {r.id: r for r in verify_all([lem, c], Options(samples=0))}
    assert results["L.weak"].verdict == "proved"
    lm = [m for m in results["C"].methods if m.name == "lemmas"][0]
    assert lm.status == "refuted"  # the concrete implication query has a model: a confirmed counterexample
    assert results["C"].verdict == "refuted"


# --- mutants are refuted, with independently confirmed counterexamples ---------------------------------

def test_constant_changed_by_one_percent_refuted():
    assert_refuted(claim("eq13.mut", "h3 <= 2.97/(1 + 3*m)*Max(w1*d1, w2*d2)", CUBIC, "refuted"))


def test_constant_changed_eq12_refuted_by_z3_without_sampling():
    r = assert_refuted(claim("eq12.mut", "h2 <= 99/100*w1*d1/(1 + w1)", QUAD, "refuted"), Options(samples=0))
    assert r.decided_by == "z3"


def test_condition_dropped_eq15_refuted():
    # (15) genuinely fails for large m (e.g. w1 = w2 = m >= 10, d2 = 0, t small)
    c = claim("eq15.nocond", EQ15, CUBIC, "refuted", methods=["z3", "bnb"],
              box={"t": ["0", "1"], "w1": ["0", "20"], "w2": ["0", "20"], "d1": ["0", "1"], "d2": ["0", "1"]})
    assert_refuted(c)


def test_condition_dropped_specific_counterexample():
    c = claim("eq15.nocond2", EQ15, CUBIC, "refuted", counterexample={"t": "1/10", "w1": "10", "w2": "10",
                                                                       "d1": "1", "d2": "0"})
    r = assert_refuted(c)
    assert r.decided_by == "counterexample"


def test_inequality_flipped_refuted():
    assert_refuted(claim("eq12.flip", "h2 >= w1*d1/(1 + w1)", QUAD, "refuted"))


def test_eq17_constant_mutant_refuted():
    assert_refuted(claim("eq17.mut", "h4 <= 6.93/(1 + 7*m)*Max(w1*d1, w2*d2, w3*d3)", QUARTIC, "refuted"),
                   Options(samples=0))


# --- soundness guards ------------------------------------------------------------------------------------

def test_vacuous_hypotheses_are_an_error_not_a_proof():
    r = verify_claim(claim("vac", "t >= 5", ["t >= 1", "t <= 0"], methods=["z3"]), opts=FAST)
    assert r.verdict == "open"
    z = [m for m in r.methods if m.name == "z3"][0]
    assert z.status == "error" and "vacuous" in z.details["error"]


def test_vacuous_domain_never_proved_by_sympy_or_bnb():
    c = claim("vac2", "t**2 >= 0", ["t >= 1", "t <= 0"], methods=["sympy", "bnb"], box={"t": ["0", "1"]})
    r = verify_claim(c, opts=FAST)
    assert r.verdict == "open"
    assert [m.status for m in r.methods if m.name in ("sympy", "bnb")] == ["error", "error"]


def test_z3_unknown_is_never_proved():
    # (15) directly is hard for nlsat: with a tiny timeout Z3 says unknown -> undecided, verdict open
    c = claim("eq15.direct", EQ15, CUBIC + ["m <= 7/3"], methods=["z3"], timeout=0.05)
    r = verify_claim(c, opts=Options(samples=0))
    z = [m for m in r.methods if m.name == "z3"][0]
    assert z.status == "undecided"
    assert r.verdict == "open"


def test_wrong_witness_fails():
    c = claim("ex.bad", "Eq(h2, w1*d1/(1 + w1))", ["t >= 0", "t <= 1", "w1 > 0", "d1 > 0", H2],
              kind="exists", witness={"t": "1/3", "w1": "3", "d1": "2"})
    r = verify_claim(c, opts=FAST)
    assert r.verdict == "open"
    good = claim("ex.good", c.formula, c.domain, kind="exists", witness={"t": "1/2", "w1": "3", "d1": "2"})
    assert verify_claim(good, opts=FAST).verdict == "proved"


def test_witness_outside_domain_fails():
    c = claim("ex.out", "t >= 2", ["t >= 0", "t <= 1"], kind="exists", witness={"t": "3"})
    assert verify_claim(c, opts=FAST).verdict == "open"


def test_erratum_needs_a_proved_correction():
    bad = claim("err", "h2 <= w1*d1/(2 + w1)", QUAD, "erratum",
                correction={"formula": "h2 <= w1*d1/(3 + w1)"})  # the "correction" is false too
    r = verify_claim(bad, opts=FAST)
    assert r.verdict == "refuted" and r.correction.verdict != "proved"
    good = claim("err2", "h2 <= w1*d1/(2 + w1)", QUAD, "erratum",
                 correction={"formula": "h2 <= w1*d1/(1 + w1)"})
    r2 = verify_claim(good, opts=FAST)
    assert r2.verdict == "erratum" and r2.correction.verdict == "proved"


def test_conditional_verdict():
    c = claim("cond", EQ15.replace("sqrt", "sqrt"), CUBIC, "conditional",
              counterexample={"t": "1/10", "w1": "10", "w2": "10", "d1": "1", "d2": "0"},
              condition={"domain": ["m <= 1"]}, methods=["z3"], timeout=1)
    r = verify_claim(c, opts=FAST)
    # the condition is hard for Z3 directly: the claim is refuted, and conditional only if proved
    assert r.verdict in ("conditional", "refuted")
    assert (r.verdict == "conditional") == (r.condition.verdict == "proved")


def test_exact_sympy_identity_and_univariate():
    ident = claim("id", "Eq(2*w1*d1*t*(1-t)/((1-t)**2 + 2*w1*t*(1-t) + t**2), "
                        "w1*d1*(2*t*(1-t))/(1 + (w1 - 1)*2*t*(1-t)))", ["t >= 0", "t <= 1", "w1 > 0"],
                  kind="identity", methods=["sympy"])
    assert verify_claim(ident, opts=FAST).verdict == "proved"
    uni = claim("uni", "(1-t)**4 + t**4 >= 1/8", ["t >= 0", "t <= 1"], methods=["sympy"])
    r = verify_claim(uni, opts=Options(samples=0))
    assert r.verdict == "proved" and r.decided_by == "sympy"
    # tight at t = 1/2: the constant raised a little is false, found exactly
    uni_bad = claim("uni.bad", "(1-t)**4 + t**4 >= 13/100", ["t >= 0", "t <= 1"], "refuted", methods=["sympy"])
    assert_refuted(uni_bad, Options(samples=0))


def test_bnb_tight_univariate_and_refutation():
    c = claim("cubicden", "t**3 + (1-t)**3 >= 1/4", ["t >= 0", "t <= 1"], methods=["bnb"],
              box={"t": ["0", "1"]})
    r = verify_claim(c, opts=Options(samples=0))
    assert r.verdict == "proved" and r.decided_by == "bnb"  # the box covers the whole domain
    bad = claim("cubicden.bad", "t**3 + (1-t)**3 >= 26/100", ["t >= 0", "t <= 1"], "refuted",
                methods=["bnb"], box={"t": ["0", "1"]})
    assert_refuted(bad, Options(samples=0))


def test_bnb_box_only_is_not_a_proof():
    c = claim("boxonly", "h2 <= d1", QUAD, methods=["bnb"],
              box={"t": ["0", "1"], "w1": ["0", "2"], "d1": ["0", "1"]})
    r = verify_claim(c, opts=Options(samples=0))
    b = [m for m in r.methods if m.name == "bnb"][0]
    assert b.scope == "box"
    assert r.verdict == "open"  # a stated box smaller than the domain is evidence only


def test_exact_parsing_keeps_rationals():
    e = parse("1/2*t + 2.97")
    assert not e.has(sympy.Float)
    assert e == sympy.Rational(1, 2) * sympy.Symbol("t", real=True) + sympy.Rational(297, 100)


# --- malformed claims ------------------------------------------------------------------------------------

@pytest.mark.parametrize("kw, message", [
    ({"formula": "h2 <= zz"}, "unknown variable 'zz'"),
    ({"formula": "h2 <= (w1"}, "cannot parse"),
    ({"formula": "h2 + 1"}, "not a relation"),
    ({"kind": "exists"}, "needs a witness"),
    ({"expected": "erratum"}, "needs a 'correction'"),
    ({"expected": "maybe"}, "expected must be one of"),
    ({"methods": ["magic"]}, "unknown method"),
    ({"colour": "red"}, "unknown field"),
    ({"domain": ["t >= 0", "Eq(a, b + 1)", "Eq(b, a - 1)"]}, "cyclic auxiliary"),
    ({"witness": {"t": 0.5}, "kind": "exists"}, "exact rational"),
    ({"formula": "__import__('os') > 0"}, "formula"),
])
def test_malformed_claims_raise(kw, message):
    base = {"id": "bad", "where": "w", "statement": "s", "formula": "h2 <= d1", "domain": QUAD,
            "expected": "proved"}
    base.update(kw)
    with pytest.raises(InvalidClaimError) as info:
        c = claim_from_dict(base, "test")
        resolve(c)
    assert message in str(info.value) and "bad" in str(info.value)


def test_uses_cycle_and_unknown_are_invalid(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text('''
[[claim]]
id = "a"
where = "w"
statement = "s"
formula = "t >= 0"
domain = ["t >= 0"]
expected = "proved"
methods = ["lemmas"]
uses = ["b"]

[[claim]]
id = "b"
where = "w"
statement = "s"
formula = "t >= 0"
domain = ["t >= 0"]
expected = "proved"
methods = ["lemmas"]
uses = ["a"]
''')
    with pytest.raises(InvalidClaimError, match="cyclic"):
        load_claims([f])
    f.write_text(f.read_text().replace('uses = ["a"]', 'uses = ["zzz"]'))
    with pytest.raises(InvalidClaimError, match="unknown claim 'zzz'"):
        load_claims([f])


def test_counterexample_must_name_every_variable():
    c = claim("cx", "h2 <= d1", QUAD, counterexample={"t": "1/2"})
    with pytest.raises(InvalidClaimError, match="lacks a value"):
        verify_claim(c, opts=FAST)


# --- CLI ------------------------------------------------------------------------------------------------

def run_cli(argv, capsys):
    from certify.cli import main

    code = main(argv)
    out = capsys.readouterr()
    return code, out.out, out.err


EXAMPLES = __import__("pathlib").Path(__file__).resolve().parents[2] / "proofs" / "examples"


def test_cli_user_toml_exit_0_and_json(capsys):
    code, out, err = run_cli(["verify", str(EXAMPLES / "user_claims.toml"), "--json"], capsys)
    assert code == 0, err
    data = json.loads(out)
    assert set(data) == {"claims", "summary"}
    entry = data["claims"][0]
    for key in ("id", "where", "statement", "formula", "domain", "verdict", "expected", "methods", "evidence"):
        assert key in entry
    for m in entry["methods"]:
        assert {"name", "result", "seconds"} <= set(m)
    refuted = [e for e in data["claims"] if e["verdict"] == "refuted"]
    assert refuted and all(isinstance(v, str) for v in refuted[0]["counterexample"].values())
    assert data["summary"]["counts"]["refuted"] == 1 and data["summary"]["mismatches"] == []


def test_cli_user_python_file(capsys):
    code, out, err = run_cli(["verify", str(EXAMPLES / "user_claims.py"), "--json"], capsys)
    assert code == 0, err
    assert len(json.loads(out)["claims"]) >= 3


def test_cli_exit_1_on_mismatch(tmp_path, capsys):
    f = tmp_path / "m.toml"
    f.write_text('[[claim]]\nid = "x"\nwhere = "w"\nstatement = "s"\nformula = "t**2 >= t"\n'
                 'domain = ["t >= 0", "t <= 1"]\nexpected = "proved"\n')
    code, out, err = run_cli(["verify", str(f)], capsys)
    assert code == 1
    assert "x" in out


def test_cli_exit_1_without_expected_when_refuted(tmp_path):
    from certify.ledger.language.loader import load_file

    f = tmp_path / "n.py"
    f.write_text('CLAIMS = [{"id": "y", "where": "w", "statement": "s", "formula": "t**2 >= t", '
                 '"domain": ["t >= 0", "t <= 1"]},\n'
                 '          {"id": "z", "where": "w", "statement": "s", "formula": "t**2 <= t", '
                 '"domain": ["t >= 0", "t <= 1"]}]\n')
    from certify.cli import main

    assert load_file(f)[0].expected is None
    assert main(["verify", str(f)]) == 1  # y is refuted
    f.write_text(f.read_text().replace("t**2 >= t", "t**3 <= t"))
    assert main(["verify", str(f)]) == 0  # both proved, nothing expected


def test_cli_exit_2_on_bad_input(tmp_path, capsys):
    f = tmp_path / "bad.toml"
    f.write_text('[[claim]]\nid = "x"\nwhere = "w"\nstatement = "s"\nformula = "t >= "\n'
                 'domain = []\nexpected = "proved"\n')
    code, out, err = run_cli(["verify", str(f)], capsys)
    assert code == 2
    assert err.count("\n") == 1 and "'x'" in err and "Traceback" not in err
    code, out, err = run_cli(["verify", str(tmp_path / "missing.toml")], capsys)
    assert code == 2
    code, out, err = run_cli(["verify", str(EXAMPLES / "user_claims.toml"), "--only", "nope"], capsys)
    assert code == 2 and "nope" in err


def test_cli_export_and_recheck(tmp_path, capsys):
    code, out, err = run_cli(["verify", str(EXAMPLES / "user_claims.toml"), "--export-smt2", str(tmp_path),
                              "--recheck", "--json"], capsys)
    assert code == 0, err
    files = sorted(p.name for p in tmp_path.iterdir())
    assert "user.quadratic_bound.z3.smt2" in files and "user.quadratic_bound.z3.hyp.smt2" in files
    text = (tmp_path / "user.quadratic_bound.z3.smt2").read_text()
    assert "(check-sat)" in text and "QF_NRA" in text
    rc = json.loads(out)["summary"]["recheck"]
    assert rc["queries"] >= 2 and rc["disagree"] == []


def test_cli_markdown(capsys):
    code, out, err = run_cli(["verify", str(EXAMPLES / "user_claims.toml"), "--markdown"], capsys)
    assert code == 0
    assert "| id |" in out and "## Errata" in out and "user.too_strong" in out


def test_cli_jobs_2_same_verdicts(capsys):
    code, out, _ = run_cli(["verify", str(EXAMPLES / "user_claims.py"), "--json", "--jobs", "2"], capsys)
    assert code == 0
    v2 = {e["id"]: e["verdict"] for e in json.loads(out)["claims"]}
    code, out, _ = run_cli(["verify", str(EXAMPLES / "user_claims.py"), "--json"], capsys)
    assert v2 == {e["id"]: e["verdict"] for e in json.loads(out)["claims"]}


def test_only_pulls_in_used_claims(tmp_path, capsys):
    f = tmp_path / "chain.toml"
    f.write_text('''
[[claim]]
id = "lem"
where = "w"
statement = "s"
formula = "t*(1-t) <= 1/4"
domain = ["t >= 0", "t <= 1"]
expected = "proved"
methods = ["z3"]

[[claim]]
id = "main"
where = "w"
statement = "s"
formula = "2*t*(1-t) <= 1/2"
domain = ["t >= 0", "t <= 1"]
expected = "proved"
methods = ["lemmas"]
uses = ["lem"]
''')
    code, out, err = run_cli(["verify", str(f), "--only", "main", "--json"], capsys)
    assert code == 0, err
    data = json.loads(out)
    assert [e["id"] for e in data["claims"]] == ["lem", "main"]
    assert data["claims"][1]["decided_by"] == "lemmas"


def test_all_methods_runs_everything():
    c = claim("allm", "t**3 + (1-t)**3 >= 1/4", ["t >= 0", "t <= 1"], methods=["z3", "sympy", "bnb"],
              box={"t": ["0", "1"]})
    r = verify_claim(c, opts=Options(samples=0, all_methods=True))
    assert [m.status for m in r.methods] == ["proved", "proved", "proved"]
    r = verify_claim(c, opts=Options(samples=0))
    assert [m.status for m in r.methods] == ["proved", "skipped", "skipped"]
