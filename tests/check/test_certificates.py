"""Certificates end to end (issue 16): the shipped certificates of the ledger are accepted by the checker
and in sync with the claims; mutated shipped certificates are rejected; `certify verify --certificates`
writes certificates that `certify check` accepts; the `sos` method proves true claims (AM-GM type, cyclic
rational) with checked certificates and never proves a false one."""
from __future__ import annotations

import copy
import json
import shutil
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from certify import check as C
from certify.ledger.language.claims import claim_from_dict
from certify.ledger.run.engine import verify_claim
from certify.ledger.options import Options

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "proofs" / "certificates"
LEDGER = ROOT / "proofs" / "claims"


def shipped():
    return {p.stem: json.loads(p.read_text()) for p in sorted(SHIPPED.glob("*.json")) if p.stem != "index"}


def index():
    return json.loads((SHIPPED / "index.json").read_text())


SMALL = 16_000  # bytes: the default run checks the certificates below this size (and their lemmas' closure)


def _small_closed() -> set:
    """The shipped certificates under SMALL bytes whose lemmas (transitively) are all such: a directory of
    them checks on its own (most files, a third of the checking time; `-m slow` checks every file)."""
    certs = shipped()
    keep = {k for k in certs if (SHIPPED / f"{k}.json").stat().st_size < SMALL}
    changed = True
    while changed:
        uses = {k: set(certs[k].get("uses", [])) | {u for r in ("correction", "condition")
                                                    for u in certs[k].get(r, {}).get("uses", [])} for k in keep}
        drop = {k for k in keep if not uses[k] <= keep}
        keep -= drop
        changed = bool(drop)
    return keep


@pytest.fixture(scope="module", params=[pytest.param("small"), pytest.param("all", marks=pytest.mark.slow)])
def standalone_check(request, tmp_path_factory):
    """`certify check DIR --ledger proofs/claims --json` run once by the checker alone: a Python without
    site-packages (-S) in which z3, sympy, flint, numpy, scipy and cvxpy cannot be imported. DIR: the shipped
    directory (``all``) or a copy of its small certificates (``small``). Returns (result, the ids in DIR)."""
    if request.param == "all":
        directory, ids = SHIPPED, set(shipped())
    else:
        directory, ids = tmp_path_factory.mktemp("small_certificates"), _small_closed()
        for k in ids:
            shutil.copy(SHIPPED / f"{k}.json", directory / f"{k}.json")
    code = ("import sys\n"
            "for m in ('z3', 'sympy', 'flint', 'numpy', 'scipy', 'cvxpy'):\n"
            "    sys.modules[m] = None\n"
            "from certify.cli import main\n"
            f"sys.exit(main(['check', {str(directory)!r}, '--ledger', 'proofs/claims', '--json']))\n")
    return subprocess.run([sys.executable, "-S", "-c", code], cwd=ROOT, capture_output=True, text=True,
                          env={"PYTHONPATH": str(ROOT)}, timeout=600), ids


def test_shipped_certificates_are_checked_against_the_ledger(standalone_check):
    led = C.load_ledger(str(LEDGER))
    # texts, verdict and sha256 of each file against its entry, by the checker alone
    run, ids = standalone_check
    results = json.loads(run.stdout)["results"]
    bad = {k: v for k, v in results.items() if v != "checked"}
    assert not bad, bad
    assert set(results) == ids
    assert ids <= {k for k, v in index()["claims"].items() if v["status"] == "certified"}
    assert len(ids) > 100  # the small ones are most of them
    for cid, cert in shipped().items():  # refutations ship their counterexample, errata their correction
        if cert["verdict"] in ("refuted", "erratum", "conditional") and cert["claim"]["kind"] != "exists":
            assert "counterexample" in cert, cid
        role = {"erratum": "correction", "conditional": "condition"}.get(cert["verdict"])
        assert role is None or "proof" in cert[role], cid
        assert cert["verdict"] == led[cid]["expected"], cid


def test_index_lists_every_decided_claim_with_its_certificate_or_the_reason():
    led = C.load_ledger(str(LEDGER))
    idx = index()
    decided = {k for k, e in led.items() if e.get("expected") != "open"}
    assert set(idx["claims"]) == decided
    certs = shipped()
    assert {k for k, v in idx["claims"].items() if v["status"] == "certified"} == set(certs)
    assert all(v["reason"] for v in idx["claims"].values() if v["status"] != "certified")
    for k, cert in certs.items():  # in sync: the certificate states the entry as it is now
        assert cert["claim"]["sha256"] == C.entry_hash(led[k]), k


def _find(pred):
    for cid, c in shipped().items():
        for path, step in _steps(c):
            if pred(step):
                return cid, c, path
    pytest.skip("no shipped certificate has such a step")


def _steps(c):
    stack = [((), c)]
    while stack:
        path, x = stack.pop()
        if isinstance(x, dict):
            yield path, x
            stack.extend(((*path, k), v) for k, v in x.items())
        elif isinstance(x, list):
            stack.extend(((*path, i), v) for i, v in enumerate(x))


def _at(c, path):
    for k in path:
        c = c[k]
    return c


def _lemma_texts(cert):
    """The texts of the shipped certificates a certificate may use (they are checked by the test above)."""
    out = {}
    for sec in (cert, cert.get("correction"), cert.get("condition")):
        for u in (sec or {}).get("uses", []):
            claim = shipped()[u]["claim"]
            out[u] = {"formula": claim["formula"], "domain": claim["domain"], "kind": claim.get("kind", "forall")}
    return out


def test_shipped_certificate_with_one_coefficient_changed_is_rejected():
    cid, c, path = _find(lambda s: "psatz" in s and any("c" in t and t["c"] not in ("0",) for t in s["psatz"]))
    C.check_certificate(copy.deepcopy(c), _lemma_texts(c))
    m = copy.deepcopy(c)
    step = _at(m, path)
    t = next(t for t in step["psatz"] if "c" in t and t["c"] != "0")
    t["c"] = str(C.frac(t["c"]) + Fraction(1, 7))
    with pytest.raises(C.Reject):
        C.check_certificate(m, _lemma_texts(c))


def test_shipped_gram_matrix_made_indefinite_is_rejected():
    cid, c, path = _find(lambda s: "gram" in s)
    m = copy.deepcopy(c)
    g = _at(m, path)["gram"]["matrix"]
    g[0][0] = "-1"
    with pytest.raises(C.Reject, match="semidefinite"):
        C.check_certificate(m, _lemma_texts(c))


def test_shipped_sub_box_dropped_is_rejected():
    cid, c, path = _find(lambda s: "bernstein" in s and len(s["boxes"]) > 1)
    m = copy.deepcopy(c)
    boxes = _at(c, path)["boxes"]
    messages = []
    for k in range(len(boxes)):  # an inner box dropped leaves a gap; an outer one also shrinks the hull
        m = copy.deepcopy(c)
        _at(m, path)["boxes"].pop(k)
        with pytest.raises(C.Reject, match="cover|range") as exc:
            C.check_certificate(m, _lemma_texts(c))
        messages.append(str(exc.value))
    assert any("cover" in msg for msg in messages) or len(boxes) == 2


def test_shipped_hypothesis_removed_is_rejected():
    led = C.load_ledger(str(LEDGER))
    c = shipped()["T3.p13.line1"] if "T3.p13.line1" in shipped() else next(
        v for v in shipped().values() if v["verdict"] == "proved" and len(v["claim"]["domain"]) > 2)
    cid = c["claim"]["id"]
    for k in range(len(c["claim"]["domain"])):
        m = copy.deepcopy(c)
        del m["claim"]["domain"][k]
        with pytest.raises(C.Reject):  # against the ledger: the texts differ
            C.check_certificate(m, _lemma_texts(c), {cid: led[cid]})
        with pytest.raises(C.Reject):  # alone: the proof no longer fits the claim's facts
            C.check_certificate(m, _lemma_texts(c))


def test_shipped_wrong_verdict_and_stale_hash_are_rejected():
    led = C.load_ledger(str(LEDGER))
    cid, c = next((k, v) for k, v in shipped().items() if v["verdict"] == "proved")
    m = copy.deepcopy(c)
    m["claim"]["sha256"] = "0" * 64
    with pytest.raises(C.Reject, match="sha256"):
        C.check_certificate(m, _lemma_texts(c), {cid: led[cid]})
    m = copy.deepcopy(c)
    m["claim"]["formula"] = m["claim"]["formula"] + " "
    with pytest.raises(C.Reject, match="texts differ"):
        C.check_certificate(m, _lemma_texts(c), {cid: led[cid]})


def test_certify_check_on_the_shipped_directory_without_third_party_packages(standalone_check):
    r, ids = standalone_check
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    doc = json.loads(r.stdout)
    assert doc["ok"] is True and len(doc["results"]) == len(ids)


def test_verify_writes_certificates_that_check_accepts(tmp_path):
    claims = tmp_path / "c.toml"
    claims.write_text('''
[[claim]]
id = "u.square"
where = "test"
statement = "a square"
formula = "x**2 - 2*x + 1 >= 0"
domain = []
variables = ["x"]
expected = "proved"

[[claim]]
id = "u.false"
where = "test"
statement = "false"
formula = "x**2 >= x"
domain = ["x >= 0", "x <= 1"]
expected = "refuted"

[[claim]]
id = "u.exists"
where = "test"
statement = "a point"
kind = "exists"
formula = "x**2 < 2"
domain = ["x > 1"]
witness = {x = "5/4"}
expected = "proved"
''')
    out = tmp_path / "certs"
    r = subprocess.run([sys.executable, "-m", "certify", "verify", str(claims), "--certificates", str(out),
                        "--quiet", "--certificate-seconds", "20"], cwd=ROOT, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    names = sorted(p.name for p in out.glob("*.json"))
    assert names == ["index.json", "u.exists.json", "u.false.json", "u.square.json"]
    r = subprocess.run([sys.executable, "-m", "certify", "check", str(out), "--ledger", str(claims)],
                       cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "3 checked, 0 rejected" in r.stdout, r.stdout + r.stderr
    assert "u.false: checked" in r.stdout


def test_a_certificate_of_the_same_claim_is_kept_when_the_search_finds_none(tmp_path, monkeypatch):
    """write_all keeps a file that states the claim as it is (found earlier, with more time) when the search now
    finds nothing — as the claim's certificate and its index entry — and removes one of another text."""
    from certify.ledger.methods import certificates as CE
    from certify.ledger.methods.certificates import run

    raw = {"id": "u.kept", "where": "t", "statement": "t", "formula": "x**2 - 2*x + 1 >= 0", "domain": [],
           "variables": ["x"], "expected": "proved"}
    c = claim_from_dict(raw)
    r = verify_claim(c, {}, Options(samples=0))
    cert, _why = CE.build(c.raw, r.verdict, None, None, {}, 20)
    assert cert is not None
    path = CE.write(cert, str(tmp_path))
    monkeypatch.setattr(run, "build", lambda *a: (None, "the search is switched off"))
    done = run.write_all([c], [r], str(tmp_path), seconds=5)
    assert done["u.kept"][0] == "kept" and Path(path).exists()
    assert json.loads((tmp_path / "index.json").read_text())["claims"]["u.kept"]["status"] == "certified"
    assert C.check_dir(str(tmp_path))  # the kept file checks
    other = claim_from_dict(raw | {"formula": "x**2 - 2*x + 2 >= 0"})  # the same id, another text
    done = run.write_all([other], [verify_claim(other, {}, Options(samples=0))], str(tmp_path), seconds=5)
    assert done["u.kept"][0] == "no" and not Path(path).exists()


def _sos(formula, domain, seconds=60.0, variables=None):
    raw = {"id": "s.test", "where": "t", "statement": "t", "formula": formula, "domain": domain,
           "expected": "proved", "methods": ["sos"], "timeout": seconds}
    c = claim_from_dict(raw | ({"variables": variables} if variables else {}))
    return verify_claim(c, {}, Options(samples=0))


SLOW = pytest.mark.slow  # a few CPU seconds each
SOS_TRUE = [
    pytest.param("x0**5 + x1**5 + x2**5 + x3**5 + x4**5 >= 5*x0*x1*x2*x3*x4",
                 ["x0 >= 0", "x1 >= 0", "x2 >= 0", "x3 >= 0", "x4 >= 0"], marks=SLOW),
    pytest.param("x0/(x1 + x2) + x1/(x2 + x3) + x2/(x3 + x0) + x3/(x0 + x1) >= 2",
                 ["x0 > 0", "x1 > 0", "x2 > 0", "x3 > 0"], marks=SLOW),
    ("x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) >= 3/2", ["x0 > 0", "x1 > 0", "x2 > 0"]),
]
SOS_FALSE = [
    pytest.param("x0**5 + x1**5 + x2**5 + x3**5 + x4**5 >= 505/100*x0*x1*x2*x3*x4",
                 ["x0 >= 0", "x1 >= 0", "x2 >= 0", "x3 >= 0", "x4 >= 0"], marks=SLOW),
    pytest.param("x0/(x1 + x2) + x1/(x2 + x3) + x2/(x3 + x0) + x3/(x0 + x1) >= 201/100",
                 ["x0 > 0", "x1 > 0", "x2 > 0", "x3 > 0"], marks=SLOW),
    pytest.param("x0/(x1 + x2) + x1/(x2 + x3) + x2/(x3 + x0) + x3/(x0 + x1) > 2",
                 ["x0 > 0", "x1 > 0", "x2 > 0", "x3 > 0"], marks=SLOW),
    ("x0/(x1 + x2) + x1/(x0 + x2) + x2/(x0 + x1) >= 151/100", ["x0 > 0", "x1 > 0", "x2 > 0"]),
]


@pytest.mark.parametrize("formula, domain", SOS_TRUE)
def test_sos_method_proves_true_claims_with_checked_certificates(formula, domain):
    r = _sos(formula, domain)
    assert r.verdict == "proved" and r.decided_by == "sos", r.methods[-1].details


@pytest.mark.parametrize("formula, domain", SOS_FALSE)
def test_sos_method_never_proves_false_claims(formula, domain):
    r = _sos(formula, domain, 20.0)
    assert r.verdict != "proved"
    assert all(m.status != "proved" for m in r.methods)


@settings(max_examples=25, deadline=None)
@given(st.integers(-3, 3), st.integers(-4, 4), st.integers(-3, 3))
def test_sos_method_on_quadratics_proves_exactly_the_true_ones(a, b, c):
    r = _sos(f"{a}*x**2 + {b}*x + {c} >= 0", [], 10.0, ["x"])
    true = (a > 0 and b * b <= 4 * a * c) or (a == 0 and b == 0 and c >= 0)
    if r.verdict == "proved":
        assert true
    if true and a > 0:
        assert r.verdict == "proved", (a, b, c)


@pytest.mark.slow  # about 2 s of search
def test_domain_point_is_found_where_the_constraints_couple_many_variables():
    from certify.ledger.methods.certificates import domain_point

    text = C.sub_texts(C.load_ledger(str(LEDGER))["intersect.floatproof.interior"])["claim"]
    pt = domain_point(text)  # 8 variables tied by Abs constraints: random points miss, the coordinate search not
    assert pt is not None
    cons, conds, form, _ = C.resolve(text["formula"], text["domain"])
    C.at_point(pt, cons, conds, form, None)


def test_flint_polynomials_come_back_with_python_int_exponents():
    from certify.ledger.methods.certificates.search import from_flint, to_flint

    p = {(("x", 3), ("y", 2)): Fraction(1, 3), (("y", 1),): Fraction(-2)}
    vs, (fp,) = to_flint([p])
    back = from_flint(vs, fp)
    assert back == p and all(type(e) is int for m in back for _, e in m)
    assert C.pmul(back, {(("x", 1),): Fraction(1)})  # usable by the checker's arithmetic (Fraction ** e)


def test_lp_columns_stop_at_their_cpu_deadline():
    import time

    from certify.ledger.methods.certificates.search import OverBudget, lp_close, lp_columns

    text = {"formula": "x*y*z + x**2 >= 0", "domain": ["x >= 0", "y >= 0", "z >= 0", "x + y <= 1"]}
    _, _, _, cases = C.reduce_claim(text)
    facts = cases[0][1].facts
    with pytest.raises(OverBudget):
        lp_columns(facts, 2, deadline=time.process_time() - 1)
    assert lp_columns(facts, 2)  # without a deadline: all the columns
    assert lp_close(facts, 2, 0.0) is None  # no time at all: no proof, no exception


@pytest.mark.parametrize("cid", [pytest.param("split.tight", marks=SLOW), pytest.param("eq5.n2", marks=SLOW)])
def test_search_of_former_crashes_ends_with_a_reason(cid):
    from certify.ledger.methods.certificates import build

    raw = C.load_ledger(str(LEDGER))[cid]
    cert, why = build(raw, raw["expected"], seconds=12.0)  # crashed in the SDP rounding before
    assert cert is not None or why


@pytest.mark.parametrize("cid", ["eq5", pytest.param("eq13", marks=pytest.mark.slow)])
def test_shipped_lemma_chain_with_its_last_step_changed_or_a_lemma_undeclared_is_rejected(cid):
    certs = shipped()
    if cid not in certs:
        pytest.skip(f"{cid} has no shipped certificate")
    c = certs[cid]
    C.check_certificate(copy.deepcopy(c), _lemma_texts(c))
    m = copy.deepcopy(c)
    step = m["proof"]["cases"][0]
    assert "lemma" in json.dumps(step)
    while "psatz" not in step:  # the refutation after the lemmas' formulas (and the denominators' cuts)
        step = step["then"]
    t = step["psatz"][0]
    t["c"] = str(C.frac(t.get("c", "1")) + Fraction(1, 7))
    with pytest.raises(C.Reject):
        C.check_certificate(m, _lemma_texts(c))
    m = copy.deepcopy(c)
    m["uses"] = m["uses"][1:]
    with pytest.raises(C.Reject):
        C.check_certificate(m, _lemma_texts(c))
