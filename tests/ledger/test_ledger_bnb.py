"""Tests of the Arb branch-and-bound (certify/ledger/bnb.py): tight inequalities close, whole-domain scope is
only claimed when justified, and false claims give certified counterexamples."""
from __future__ import annotations

import sympy

from certify.ledger import claim_from_dict, resolve
from certify.ledger.methods.bnb import bnb_prove

H2 = "Eq(h2, 2*w1*d1*t*(1-t)/((1-t)**2 + 2*w1*t*(1-t) + t**2))"


def claim(formula, domain, box, **kw):
    d = {"id": "b", "where": "test", "statement": "s", "formula": formula, "domain": domain,
         "expected": "proved", "methods": ["bnb"], "box": box}
    d.update(kw)
    return resolve(claim_from_dict(d, "test"))


def test_tight_at_corner_closes_on_whole_domain():
    # the maximum of the corrected f3 on [0, 1/4] is at u = 1/4 for every m <= 7/3; f3' vanishes at (1/4, 7/3)
    r = bnb_prove(claim("u**2*(1 - 2*u)/(1 + 3*(m - 1)*u)**2 <= 1/(2*(1 + 3*m)**2)",
                        ["u >= 0", "u <= 1/4", "m >= 0", "m <= 7/3"], {"u": ["0", "1/4"], "m": ["0", "7/3"]},
                        variables=["u"]))
    assert r.status == "proved" and r.scope == "domain"
    assert r.details["unresolved"] == 0


def test_eq12_on_a_box_tight_along_t_half_and_d1_zero():
    r = bnb_prove(claim("h2 <= w1*d1/(1 + w1)", ["t >= 0", "t <= 1", "w1 > 0", "d1 >= 0", H2],
                        {"t": ["0", "1"], "w1": ["1/2", "2"], "d1": ["0", "1"]}, budget={"boxes": 20000,
                                                                                        "seconds": 20}))
    assert r.status == "proved"
    assert r.scope == "box"  # w1 and d1 are unbounded in the domain: evidence, not a proof


def test_refutation_is_certified():
    r = bnb_prove(claim("h2 <= 98/100*w1*d1/(1 + w1)", ["t >= 0", "t <= 1", "w1 > 0", "d1 >= 0", H2],
                        {"t": ["0", "1"], "w1": ["0", "4"], "d1": ["0", "1"]}))
    assert r.status == "refuted"
    p = {k: sympy.Rational(v) for k, v in r.counterexample.items()}
    t, w1, d1 = p["t"], p["w1"], p["d1"]
    h2 = 2 * w1 * d1 * t * (1 - t) / ((1 - t) ** 2 + 2 * w1 * t * (1 - t) + t ** 2)
    assert 0 <= t <= 1 and w1 > 0 and d1 >= 0 and h2 > sympy.Rational(98, 100) * w1 * d1 / (1 + w1)


def test_compactify_covering_domain_gives_domain_scope():
    r = bnb_prove(claim("w/(1 + w) <= 1", ["w >= 0"], {"x": ["0", "1"]}, compactify={"w": "x/(1 - x)"},
                        variables=["w", "x"]))
    assert r.status == "proved" and r.scope == "domain"


def test_compactify_not_covering_is_box_scope():
    r = bnb_prove(claim("w/(1 + w) < 1", ["w >= 0"], {"x": ["0", "1"]}, compactify={"w": "x"},
                        variables=["w", "x"]))
    assert r.status == "proved" and r.scope == "box"


def test_budget_exhaustion_is_undecided_with_counts():
    r = bnb_prove(claim("h2 <= w1*d1/(1 + w1)", ["t >= 0", "t <= 1", "w1 > 0", "d1 >= 0", H2],
                        {"t": ["0", "1"], "w1": ["0", "10"], "d1": ["0", "1"]}, budget={"boxes": 50}))
    assert r.status == "undecided" and r.details["unresolved"] > 0 and r.details["boxes"] == 50


def test_missing_box_variable_is_undecided():
    r = bnb_prove(claim("t*w1 >= 0", ["t >= 0", "w1 >= 0"], {"t": ["0", "1"]}))
    assert r.status == "undecided" and "missing" in r.details["reason"]


def test_nonsmooth_formula_is_never_proved_by_derivatives():
    # false: Max(w1, w2) <= (w1 + w2)/2 + 1/10 fails at w1 = 1, w2 = 0
    r = bnb_prove(claim("Max(w1, w2) <= (w1 + w2)/2 + 1/10", ["w1 >= 0", "w1 <= 1", "w2 >= 0", "w2 <= 1"],
                        {"w1": ["0", "1"], "w2": ["0", "1"]}))
    assert r.status == "refuted"


# --- the budget counts CPU time, not wall time (a busy machine must not change a result) -------------------

def _fake_clock(step: float):
    now = [0.0]

    def clock():
        now[0] += step
        return now[0]
    return clock


def test_seconds_budget_counts_cpu_time(monkeypatch):
    import certify.ledger.methods.bnb as bnb

    monkeypatch.setattr(bnb, "cpu_clock", _fake_clock(1.0))  # every reading: one more CPU second
    r = bnb_prove(claim("h2 <= w1*d1/(1 + w1)", ["t >= 0", "t <= 1", "w1 > 0", "d1 >= 0", H2],
                        {"t": ["0", "1"], "w1": ["0", "10"], "d1": ["0", "1"]}, budget={"seconds": 3.5}))
    assert r.status == "undecided" and "seconds" in r.details["reason"]
    assert 0 < r.details["boxes"] <= 3


def test_wall_time_does_not_stop_the_search(monkeypatch):
    import certify.ledger.methods.bnb as bnb

    monkeypatch.setattr(bnb.time, "monotonic", _fake_clock(1000.0))  # wall clock races (a loaded machine)
    r = bnb_prove(claim("w/(1 + w) <= 1", ["w >= 0"], {"x": ["0", "1"]}, compactify={"w": "x/(1 - x)"},
                        variables=["w", "x"], budget={"seconds": 3}))
    assert r.status == "proved" and r.scope == "domain"
