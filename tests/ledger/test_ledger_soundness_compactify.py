"""Soundness of ``compactify`` (issue 7, defect class 3): coverage is proved, not assumed.

A ``bnb`` proof through ``compactify`` covers the whole domain only when every map sends its *own fresh* box
variable continuously and monotonically onto its variable's range.  Two variables from one box variable, or a
claim variable used as the box variable, check a curve through the domain only (a diagonal), so the result must
keep scope ``box`` and never make a false claim ``proved``.
"""
from __future__ import annotations

from fractions import Fraction

import pytest

from certify.ledger import claim_from_dict, resolve, verify_claim
from certify.ledger.methods.bnb import bnb_prove
from certify.ledger.run.engine import Options


def claim(formula, domain, box, compactify, **kw):
    d = {"id": "c", "where": "test", "statement": "s", "formula": formula, "domain": domain, "methods": ["bnb"],
         "box": box, "compactify": compactify, "variables": ["a", "b", "x", "y", "w"]}
    d.update(kw)
    return claim_from_dict(d, "test", require_expected=False)


# each is false on the domain but true on the set the maps reach
DIAGONALS = [
    # a = b = x/(1 - x): checks a == b only; false at a = 1, b = 0
    ("a <= b", ["a >= 0", "b >= 0"], {"x": ["0", "1"]}, {"a": "x/(1 - x)", "b": "x/(1 - x)"}),
    # the same box variable under two different monotone maps: a curve, not the quadrant
    pytest.param("a <= 2*b", ["a >= 0", "b >= 0"], {"x": ["0", "1"]}, {"a": "x/(1 - x)", "b": "x/(1 - x) + x"},
                 marks=pytest.mark.slow),  # 3 s of bnb before it gives up: the same class as the first
    # a claim variable as the box variable: a = t/(1 - t) couples a with t
    ("a*(1 - t) <= t + 1/1000", ["t >= 0", "t <= 1", "a >= 0"], {"t": ["0", "1"]}, {"a": "t/(1 - t)"}),
    # a variable mapped from itself
    ("w <= 1", ["w >= 0"], {"w": ["0", "1"]}, {"w": "w"}),
]


@pytest.mark.parametrize("formula, domain, box, comp", DIAGONALS)
def test_a_map_that_does_not_cover_the_domain_keeps_scope_box(formula, domain, box, comp):
    c = claim(formula, domain, box, comp)
    r = bnb_prove(resolve(c))
    assert r.scope == "box", r.details
    assert "compactify" in r.details
    assert verify_claim(c, opts=Options(samples=0)).verdict != "proved"


def test_independent_fresh_box_variables_cover_and_find_the_counterexample():
    c = claim("a <= b", ["a >= 0", "b >= 0"], {"x": ["0", "1"], "y": ["0", "1"]},
              {"a": "x/(1 - x)", "b": "y/(1 - y)"})
    r = bnb_prove(resolve(c))
    assert r.scope == "domain" and r.status == "refuted"
    a, b = Fraction(r.counterexample["a"]), Fraction(r.counterexample["b"])
    assert a >= 0 and b >= 0 and a > b


def test_a_covering_map_proves_a_true_claim_on_the_whole_domain():
    c = claim("a/(1 + a) <= 1", ["a >= 0"], {"x": ["0", "1"]}, {"a": "x/(1 - x)"})
    r = verify_claim(c, opts=Options(samples=0))
    assert r.verdict == "proved" and r.decided_by == "bnb"


@pytest.mark.parametrize("comp, why", [
    ({"a": "x**2"}, None),                       # onto [0, 1] only, the domain is [0, oo)
    ({"a": "4*x*(1 - x)"}, "monotone"),          # not monotone
    ({"a": "1/(x - 1/2)"}, "pole"),              # a pole inside the box
    ({"a": "x + y"}, "exactly one box variable"),
])
def test_maps_that_are_not_onto_or_not_monotone_keep_scope_box(comp, why):
    c = claim("a/(1 + a) < 1", ["a >= 0"], {"x": ["0", "1"], "y": ["0", "1"]}, comp)
    r = bnb_prove(resolve(c))
    assert r.scope == "box"
    if why:
        assert any(why in note for note in r.details["compactify"]), r.details
