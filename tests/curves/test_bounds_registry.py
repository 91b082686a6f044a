"""The registry of bounds (certify/bounds/registry.py) against the paper's conditions, decided independently
with exact rationals, and against what is produced from it: the criteria lists, the CLI labels, the README
table, the ledger claims it cites."""
from __future__ import annotations

import dataclasses
import random
import re
import tomllib
from fractions import Fraction
from pathlib import Path

import pytest
from flint import arb, fmpq

import certify.bounds as B
from certify.kernel.balls import endpoints, exact as balls_exact
from certify import RationalBezier, all_bounds, bound
from certify.bounds import registry as Reg

ROOT = Path(__file__).resolve().parents[2]
NAMES = ["lane_riesenfeld", "wang_xu", "eq7", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18", "general_n",
         "optimal"]


def test_the_names_are_the_contract():
    assert [b.name for b in Reg.REGISTRY] == NAMES
    assert list(B.BOUNDS) == NAMES
    assert B.PAPER_BOUNDS == ("eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18")
    assert B.PROJECT_BOUNDS == ("general_n", "optimal")
    from certify.bounds.curves import ON_CURVE

    assert set(ON_CURVE) == {f"bound_{name}" for name in NAMES + ["zhang_wang", "best"]}
    for name, fn in ON_CURVE.items():
        assert getattr(B, name) is fn and name in B.__all__


def test_criteria_lists_are_the_contract():
    from certify.flattening.criteria import CRITERIA as FLATTEN
    from certify.intersection.criteria import CRITERIA as INTERSECT

    assert INTERSECT == ("lane_riesenfeld", "wang_xu", "zhang_wang", "general_n", "optimal", "best")
    assert FLATTEN == ("lane_riesenfeld", "wang_xu", "eq7", "eq12", "eq13", "eq14", "eq15", "eq16", "eq17", "eq18",
                       "zhang_wang", "general_n", "optimal", "best", "true")


def test_cli_labels_come_from_the_registry():
    from certify.cli.bound import EQUATIONS, JSON_KEYS

    assert JSON_KEYS == NAMES + ["best"]
    for b in Reg.REGISTRY:
        assert EQUATIONS[b.name] == b.label
        if b.equation.startswith("("):
            assert b.label.startswith(b.equation)
    assert EQUATIONS["eq15"] == "(15) Thm 3c, m<=7/3" and EQUATIONS["eq16"] == "(16) Thm 3c, m>=7/3"


def _claims() -> dict:
    out = {}
    for path in sorted((ROOT / "proofs" / "claims").glob("*.toml")):
        for claim in tomllib.loads(path.read_text())["claim"]:
            out[claim["id"]] = claim
    return out


def test_every_cited_claim_is_in_the_ledger_and_proved():
    claims = _claims()
    for b in Reg.REGISTRY:
        assert b.ledger, b.name
        for cid in b.ledger + b.proved_by:
            assert cid in claims, (b.name, cid)
            assert claims[cid]["expected"] == "proved", (b.name, cid, claims[cid]["expected"])
    # the extension of (16) is the ledger's: for every m > 1/3
    assert "Min(w1, w2) > 1/3" in claims["split.16_all"]["domain"]
    assert Reg.record("eq16").m_proved == Reg.MCondition(">", fmpq(1, 3))


def test_readme_table_is_the_generated_one():
    text = (ROOT / "README.md").read_text()
    match = re.search(r"<!-- bounds table: generated .*?-->\n(.*?)<!-- end of bounds table -->", text, re.S)
    assert match, "the README has no generated table of bounds"
    assert match.group(1) == Reg.markdown_table()


# -- applicability against the paper's conditions, decided exactly ---------------------------------------
def _m_power(weights) -> Fraction:
    """m^n exactly: (w_i*)^n = w_i^n / (w_0^(n-i) w_n^i), eq (10)."""
    n = len(weights) - 1
    w = [Fraction(x) for x in weights]
    return min(w[i] ** n / (w[0] ** (n - i) * w[n] ** i) for i in range(1, n))


def _paper_keys(weights) -> set:
    """The bounds the paper states for a curve with these weights (degree from their count)."""
    n = len(weights) - 1
    keys = {"lane_riesenfeld", "wang_xu", "optimal"}
    if len(set(Fraction(x) for x in weights)) == 1:
        keys.add("eq7")
    if n >= 2:
        keys.add("general_n")
    if n == 2:
        keys.add("eq12")
    if n == 3:
        keys |= {"eq13", "eq14"}
        mn, q = _m_power(weights), Fraction(7, 3) ** 3
        if mn <= q:
            keys.add("eq15")
        if mn >= q:
            keys.add("eq16")
    if n == 4:
        keys |= {"eq17", "eq18"}
    return keys


def _points(n: int, rng: random.Random):
    return [[0, 0]] + [[rng.randint(-9, 9), rng.randint(1, 9)] for _ in range(n - 1)] + [[rng.randint(3, 9), 0]]


CASES = [
    [1, "7/3", "7/3", 1],  # m = 7/3 exactly: both (15) and (16)
    [8, "28/3", 10, 1],  # rho = 2: w1* = 7/3, w2* = 5, m = 7/3 exactly
    [1, "7/3", 5, 1],
    [1, 3, "7/3", 1],
    [2, 3, 3, 1],  # rho = 2^(1/3): m irrational, compared through m^3
    [1, "233/100", 4, 1],  # m = 2.33 just below 7/3
    [1, "2334/1000", 4, 1],  # m = 2.334 just above
    [1, "1/3", 4, 1],
    [1, 1, 1, 1],
    [3, 3, 3, 3],
    [1, 2, 1],
    [1, 5, 3, 2, 1],
    [1, 1, 1, 1, 1, 1],
]


@pytest.mark.parametrize("weights", CASES)
def test_applicable_is_the_papers_condition(weights):
    rng = random.Random(str(weights))
    curve = RationalBezier(_points(len(weights) - 1, rng), weights)
    data = B.curve_data(curve)
    assert set(B.applicable(data)) == _paper_keys(weights)
    assert set(all_bounds(curve, 64)) == _paper_keys(weights) | {"best"} | (
        {"zhang_wang"} if 2 <= curve.degree <= 4 else set())
    for name in NAMES:
        if name not in _paper_keys(weights):
            with pytest.raises(Exception, match="does not apply|applies to"):
                bound(curve, name, 64)


def test_applicable_on_random_cubics_near_the_split():
    rng = random.Random(7)
    for _ in range(200):
        w1 = Fraction(7, 3) + Fraction(rng.randint(-50, 50), 10 ** rng.randint(1, 8))
        w0, w3 = Fraction(rng.randint(1, 9)), Fraction(rng.randint(1, 9))
        weights = [w0, max(w1, Fraction(1, 10)) * w0, Fraction(rng.randint(1, 90), 3), w3]
        curve = RationalBezier(_points(3, rng), weights)
        assert set(B.applicable(B.curve_data(curve))) == _paper_keys(weights), weights


def test_m_at_seven_thirds_gives_both_and_their_values_agree():
    curve = RationalBezier([[0, 0], [1, 2], [3, 2], [4, 0]], [1, "7/3", "7/3", 1])
    got = all_bounds(curve, 128)
    assert "eq15" in got and "eq16" in got
    assert got["eq15"].overlaps(got["eq16"])  # continuity at the split (ledger split.continuity)


# -- ball data: three-valued -------------------------------------------------------------------------------
def _piece(weights):
    return B.piece_data(3, [arb(0), arb(1), arb(2), arb(0)], weights)


def test_three_valued_conditions_on_ball_data():
    eq15, eq16 = Reg.record("eq15"), Reg.record("eq16")
    below = _piece([arb(1), arb(2) + arb(0, fmpq(1, 100)), arb(5), arb(1)])  # m in [1.99, 2.01]
    above = _piece([arb(1), arb(3) + arb(0, fmpq(1, 100)), arb(5), arb(1)])
    across = _piece([arb(1), arb(fmpq(7, 3)) + arb(0, fmpq(1, 100)), arb(5), arb(1)])  # holds 7/3
    assert eq15.applies(below) is True and eq16.applies(below) is False
    assert eq15.applies(above) is False and eq16.applies(above) is True
    assert eq15.applies(across) is None and eq16.applies(across) is None
    # the ledger's condition for (16), m > 1/3, holds for every m of these balls
    for c in (below, above, across):
        assert eq16.applies(c, Reg.PROVED_RULE) is True
    near_third = _piece([arb(1), arb(fmpq(1, 3)) + arb(0, fmpq(1, 100)), arb(5), arb(1)])
    assert eq16.applies(near_third, Reg.PROVED_RULE) is None
    poly = B.piece_data(3, [arb(0), arb(1), arb(2), arb(0)], None)
    assert eq15.applies(poly) is True and eq16.applies(poly) is False and eq16.applies(poly, Reg.PROVED_RULE)


def balls_upper(x):
    return endpoints(x)[1]


def test_ball_decision_is_exact_at_the_ends():
    """A ball whose upper end lies below 7/3 by less than its own rounding of 7/3 is decided: the ends are
    compared with 7/3 exactly."""
    from flint import ctx

    with ctx.workprec(300):
        man, exp = (int(x) for x in arb(fmpq(7, 3)).lower().man_exp())  # a dyadic below 7/3 by < 2^-298
        hi = arb((man, exp))
        ball = arb((man - 2 ** (-10 - exp), exp), (1, -10))  # [hi - 2^-9, hi]: its upper end exactly hi
    assert balls_upper(ball) == balls_exact(hi) < fmpq(7, 3)
    assert not ball.upper() < arb(fmpq(7, 3))  # at 53 bits the balls of hi and 7/3 overlap
    c = dataclasses.replace(_piece(None), w=[arb(1), ball, arb(5), arb(1)], polynomial=False, exact_weights=None)
    assert c.m_at_most(fmpq(7, 3)) is True and c.m_at_least(fmpq(7, 3)) is False


# -- the one "take the smallest" ------------------------------------------------------------------------------
def test_least_upper_keeps_the_first_of_equal_upper_ends():
    a, b = arb((4, -2), (1, -2)), arb((9, -3), (1, -3))  # 1 +- 1/4 and 9/8 +- 1/8: both reach 5/4 exactly
    assert Reg.least_upper({"x": a, "y": b}) == (a, "x")
    assert Reg.least_upper({"x": arb.nan(), "y": b}) == (b, "y")
    assert Reg.least_upper({"x": arb.nan()}) == (None, None)


def test_criteria_take_the_smallest_closed_form():
    """A criterion's best is the applicable closed form with the smallest upper end, from the formulas."""
    from certify.intersection.criteria import height_bound

    rng = random.Random(3)
    for _ in range(100):
        n = rng.choice([2, 3, 4, 5])
        d = [arb(0)] + [arb(fmpq(rng.randint(0, 100), 37)) for _ in range(n - 1)] + [arb(0)]
        w = [arb(fmpq(rng.randint(1, 400), 50)) for _ in range(n + 1)]
        c = B.piece_data(n, d, w)
        forms = [b for b in Reg.REGISTRY if b.name not in ("optimal", "eq7") and b.applies(c) is True]
        want = min(b.formula(c).upper() for b in forms)
        assert height_bound(c, "best").upper() == want
        paper = [b.formula(c).upper() for b in forms if b.source == "paper"]
        zw = height_bound(c, "zhang_wang")
        assert zw.upper() == (min(paper) if paper else B.wang_xu(c).upper())
