"""Every numbered statement of the paper decided by two independent routes (issue 7, Build 7).

The statements and the claims they use are checked with every method (``--all-methods``), and Z3's queries
are re-checked with cvc5 (``--recheck``) where a route needs it.  A route is an *argument* proved by an
*engine*:

* arguments: ``direct`` (the statement itself) or ``chain`` (the paper's proof: a ``lemmas`` method, the
  used claims proved in the same run and their implication proved);
* engines: ``z3``; ``cvc5`` — cvc5 itself answers the queries (hypotheses ``sat``: not vacuous, negation
  ``unsat``), for a chain also every used claim has a route not trusting Z3, so the whole chain is proved
  again without Z3 (a cvc5 re-check of every Z3 query, lemma implications included); ``sympy`` (exact
  certificate); ``arb`` (branch-and-bound over the whole domain); ``witness``.

Two routes are independent when they differ in argument or in engine.  Every statement needs two, and no
method and no cvc5 answer may contradict it.  cvc5 is asked only what a route needs (lazily), which keeps
the test to a few minutes.

The default run checks one statement (:data:`QUICK`); every statement and
the checks over all of them run under ``-m slow``.
"""
from __future__ import annotations

from functools import lru_cache

import pytest

from certify.ledger.language.loader import load_claims, with_dependencies
from certify.ledger.options import Options
from certify.ledger.run.smt import cvc5_check
from certify.ledger.run.worker import run_claims
from subsets import selected_params

#: (2), (5), (7), (8)-(19) as theorems; Theorem A = (5), Theorem 1, Theorem 2 = (12), Theorem 3 = (13)-(16),
#: Theorem 4 = (17), (18), the corollary = (7); (5) and (7) also for n = 2 and n = 4
STATEMENTS = ["eq2", "eq5", "eq5.n2", "eq5.n4", "eq7", "eq7.n2", "eq7.n4", "eq8", "eq9", "eq10", "eq11", "T1",
              "eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18", "eq19"]
CVC5_SECONDS = 10.0

#: Statements with one route today: Z3 proves them (directly, or (15)/(16) only through the paper's chain),
#: cvc5 does not decide their queries (nor the Cauchy step T3.p15.cauchy of the chain for (15)/(16)) within
#: minutes, and the SymPy and Arb methods do not apply (multivariate, tight along whole curves of
#: parameters).  A second route needs new lemma claims that cvc5 can check, or a stronger engine; these
#: marks turn the suite red once that is done, so they are removed then.
ONE_ROUTE = {
    "eq5.n2": "(5), n = 2: direct Z3 only; cvc5 unknown on its query",
    "eq11": "(11): direct Z3 only; cvc5 unknown on its query",
    "eq15": "(15): Z3 lemma chain only (direct Z3 > 150 CPU s); cvc5 unknown on T3.p15.cauchy",
    "eq16": "(16): Z3 lemma chain only (direct Z3 > 150 CPU s); cvc5 unknown on T3.p15.cauchy",
    "eq19": "(19): direct Z3 only; cvc5 unknown on its query",
}
#: checked in the default run (the others under -m slow)
QUICK = ("eq9",)
ENGINE = {"z3": "z3", "lemmas": "z3", "sympy": "sympy", "bnb": "arb", "witness": "witness"}


class Routes:
    """Routes of the claims of one ``--all-methods`` run; cvc5 is asked on demand, each query once."""

    def __init__(self, results):
        self.by_id = {r.id: r for r in results}
        self.asked: dict[tuple[str, str, str], str] = {}

    def cvc5(self, cid: str, m, label: str) -> str:
        key = (cid, m.name, label)
        if key not in self.asked:
            self.asked[key] = cvc5_check(m.smt2[label], CVC5_SECONDS)
        return self.asked[key]

    def contradictions(self) -> list[str]:
        """cvc5 answers that contradict Z3 on a query Z3 decided."""
        bad = []
        for (cid, name, label), ans in self.asked.items():
            m = next(x for x in self.by_id[cid].methods if x.name == name)
            z3 = m.details.get({"neg": "negation", "hyp": "hypotheses"}[label])
            if z3 in ("sat", "unsat") and ans in ("sat", "unsat") and ans != z3:
                bad.append(f"{cid}.{name}.{label}: z3 {z3}, cvc5 {ans}")
        return bad

    def base(self, cid: str) -> set[tuple[str, str]]:
        """Routes that need no cvc5."""
        return {("chain" if m.name == "lemmas" else "direct", ENGINE[m.name]) for m in self.by_id[cid].methods
                if m.status == "proved" and m.scope == "domain" and m.name in ENGINE}

    @lru_cache(maxsize=None)
    def without_z3(self, cid: str) -> bool:
        """Whether ``cid`` has a route that does not trust Z3 (asking cvc5 if needed)."""
        return any(engine != "z3" for _, engine in self.base(cid)) or bool(self.cvc5_routes(cid, 1))

    @lru_cache(maxsize=None)
    def cvc5_routes(self, cid: str, want: int) -> frozenset:
        """Up to ``want`` cvc5 routes of ``cid`` (direct proofs first, then chains)."""
        out = set()
        methods = sorted(self.by_id[cid].methods, key=lambda m: m.name != "z3")
        for m in methods:
            if len(out) >= want:
                break
            if m.name not in ("z3", "lemmas") or "neg" not in m.smt2 or "hyp" not in m.smt2:
                continue
            if m.name == "lemmas" and (m.status != "proved" or
                                       not all(self.without_z3(u) for u in m.details.get("uses", []))):
                continue
            if self.cvc5(cid, m, "neg") == "unsat" and self.cvc5(cid, m, "hyp") == "sat":
                out.add(("chain" if m.name == "lemmas" else "direct", "cvc5"))
        return frozenset(out)

    def of(self, cid: str) -> set[tuple[str, str]]:
        out = self.base(cid)
        if len(out) < 2:
            out |= self.cvc5_routes(cid, 2 - len(out))
        return out


@pytest.fixture(scope="module")
def routes(request):
    wanted = selected_params(request, "cid")  # the statements of the selected tests (None: all)
    statements = [c for c in STATEMENTS if wanted is None or c in wanted]
    claims = with_dependencies(load_claims(parse=False), statements)
    results = run_claims(claims, Options(all_methods=True), jobs=2)
    return Routes(results)


def _marks(c):
    return ([pytest.mark.xfail(strict=True, reason=ONE_ROUTE[c])] if c in ONE_ROUTE else []) + \
        ([] if c in QUICK else [pytest.mark.slow])


@pytest.mark.parametrize("cid", [pytest.param(c, marks=_marks(c)) for c in STATEMENTS])
def test_numbered_statement_has_two_independent_routes(routes, cid):
    assert routes.by_id[cid].verdict == "proved", routes.by_id[cid].verdict
    found = routes.of(cid)
    assert len(found) >= 2, f"{cid}: routes {sorted(found)}"


@pytest.mark.slow
def test_every_numbered_statement_is_proved_by_one_route_at_least(routes):
    for cid in STATEMENTS:
        assert routes.by_id[cid].verdict == "proved" and routes.of(cid), cid


@pytest.mark.slow
def test_no_route_contradicts_a_statement(routes):
    for cid in STATEMENTS:
        routes.of(cid)
    assert routes.contradictions() == []
    for r in routes.by_id.values():
        if r.verdict == "proved":
            assert not [m.name for m in r.methods if m.status == "refuted"], r.id
