"""Mutants of ledger claims and the check that a mutant is refuted by a confirmed counterexample (shared by the
ledger tests of flattening and intersection)."""
from __future__ import annotations

import sympy

from certify.ledger import claim_from_dict, resolve, verify_claim
from certify.ledger.run.engine import Options

FAST = Options(samples=200)


def mutant(c, **changes):
    """The claim ``c`` with some raw fields replaced (its id suffixed ``.mutant``)."""
    d = dict(c.raw)
    d.update(changes)
    d["id"] = c.id + ".mutant"
    return claim_from_dict(d, "test")


def refuted_with_confirmed_counterexample(c):
    """``c`` is refuted, and its counterexample satisfies the domain and falsifies the formula exactly."""
    r = verify_claim(c, opts=FAST)
    assert r.verdict == "refuted", (c.id, r.verdict)
    res = resolve(c)
    point = {s: sympy.Rational(r.counterexample[s.name]) for s in res.free}
    assert all(bool(d.xreplace(point)) for d in res.domain)
    assert not bool(res.formula.xreplace(point))
