"""The exact LP of the certificate search (certificates/exactlp.py, used by lp.solve for coefficients finer than
floating point resolves): its points satisfy the system exactly, it answers infeasible systems with None, and
it certifies the float error model's claims (literals ``2**-53``, ``2**-1074``) that the float LP cannot —
each certificate accepted by the trusted checker, a mutated one rejected."""
from __future__ import annotations

import copy
from fractions import Fraction

import pytest

from certify import check as C
from certify.ledger.methods import certificates as CE
from certify.ledger.methods.certificates import lp
from certify.ledger.methods.certificates.exactlp import feasible

ETA = Fraction(1, 2 ** 1074)
U = Fraction(1, 2 ** 53)


def test_feasible_point_satisfies_the_system_exactly():
    # x0 + x1 = 1, x0 - x1 = eta, x2 free with x2 + x0 = 0: x0 = (1 + eta)/2, x1 = (1 - eta)/2, x2 = -x0
    rows = [{0: Fraction(1), 1: Fraction(1)}, {0: Fraction(1), 1: Fraction(-1)}, {2: Fraction(1), 0: Fraction(1)}]
    x = feasible(rows, [1, ETA, 0], {2}, 3)
    assert x == [(1 + ETA) / 2, (1 - ETA) / 2, -(1 + ETA) / 2]
    assert float(ETA / 2) == 0.0  # what a float LP would see of the difference's half


def test_infeasible_systems_give_none():
    # x0 + x1 = -eta with x >= 0; and x0 - x1 = 1, x1 - x0 = eta - 1 (inconsistent by eta only)
    assert feasible([{0: Fraction(1), 1: Fraction(1)}], [-ETA], set(), 2) is None
    assert feasible([{0: Fraction(1), 1: Fraction(-1)}, {0: Fraction(-1), 1: Fraction(1)}], [1, ETA - 1], set(), 2) \
        is None
    # a degenerate system with a feasible point only at a vertex: x0 = 0, x1 = 0 is forced, x2 = 1
    rows = [{0: Fraction(1), 1: Fraction(1)}, {0: Fraction(1), 1: Fraction(1), 2: Fraction(1)}]
    assert feasible(rows, [0, 1], set(), 3) == [0, 0, 1]


def test_wide_detects_the_float_error_models_constants():
    assert lp.wide([lp.Column({(): ETA}, True), lp.Column({(("x", 1),): Fraction(1)}, True)])
    assert lp.wide([lp.Column({(("x", 1),): 1 - U}, True)])  # 53 significant bits
    assert not lp.wide([lp.Column({(): Fraction(3, 7), (("x", 1),): Fraction(-2)}, True)])


def _build(raw):
    return CE.build(raw, "proved", None, None, {}, 20.0)


# intersect.screen.point of proofs/claims/intersect.toml (8 Abs cases, each a combination of single facts
# with the constant eta = 2**-1074, which is 0 in floating point)
POINT = {"id": "intersect.screen.point", "where": "-", "statement": "-", "formula": "Abs(q - m) <= r",
         "domain": ["Eq(u, 2**-53)", "Eq(eta, 2**-1074)", "Abs(m - q) <= u*Abs(m) + eta/2",
                    "r >= u*Abs(m) + eta"], "expected": "proved"}
# intersect.fp.up.margin: one case, a combination whose coefficients are of size u = 2**-53
MARGIN = {"id": "intersect.fp.up.margin", "where": "-", "statement": "-", "formula": "Ev <= (x + 3*eta)*(1 + 13*u)",
          "domain": ["Eq(u, 2**-53)", "Eq(eta, 2**-1074)", "Ev >= 0", "x >= (1 - u)**12*Ev - 3*eta"],
          "expected": "proved"}


@pytest.mark.parametrize("raw", [POINT, MARGIN], ids=lambda r: r["id"])
def test_float_error_model_claims_are_certified_and_checked(raw):
    cert, why = _build(raw)
    assert cert is not None, why
    C.check_certificate(copy.deepcopy(cert), {})  # the trusted checker accepts it
    bad = copy.deepcopy(cert)
    step = bad["proof"]["cases"][0]
    while "psatz" not in step:
        step = step.get("then") or step.get("each", [None])[0]
    term = next(t for t in step["psatz"] if C.frac(t.get("c", "1")) != 1)
    term["c"] = str(C.frac(term["c"]) * (1 + U))  # one coefficient off by a relative 2**-53
    with pytest.raises(C.Reject):
        C.check_certificate(bad, {})


@pytest.mark.parametrize("raw", [pytest.param(POINT, marks=pytest.mark.slow), MARGIN], ids=lambda r: r["id"])
def test_the_float_lp_alone_finds_no_certificate(raw, monkeypatch):
    monkeypatch.setattr(lp, "EXACT_SIZE", 0)  # the LP of before: HiGHS, exact re-solve on its support
    cert, why = _build(raw)
    assert cert is None and why.startswith("no proof found")


def test_a_minimal_claim_with_the_smallest_subnormal():
    raw = {"id": "t.eta", "where": "-", "statement": "-", "formula": "x < y + eta",
           "domain": ["Eq(eta, 2**-1074)", "x <= y + eta/2"], "expected": "proved"}
    cert, why = _build(raw)
    assert cert is not None, why
    C.check_certificate(copy.deepcopy(cert), {})
    false = dict(raw, formula="x < y + eta/4")  # false (x = y + eta/2): no certificate may be found
    assert _build(false)[0] is None
