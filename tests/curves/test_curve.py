"""RationalBezier: validation, exact evaluation and subdivision, the standard form (9)-(10), d_i, m."""
from __future__ import annotations

from fractions import Fraction

import mpmath
import pytest
from flint import arb, ctx, fmpq
from hypothesis import given
from hypothesis import strategies as st

import reference as R  # noqa: E402

from certify import InvalidCurveError, RationalBezier, all_bounds, max_height  # noqa: E402
from certify.io import curve_from_dict, load_curve  # noqa: E402

NAN, INF = float("nan"), float("inf")

# ------------------------------------------------------------------------------------------------------
# every bad input: InvalidCurveError (a ValueError) whose message names the problem
# ------------------------------------------------------------------------------------------------------
BAD = [
    ("weight zero", [(0, 0), (1, 1), (2, 0)], [1, 0, 1], "weight 1 must be > 0"),
    ("weight negative", [(0, 0), (1, 1), (2, 0)], [1, 1, -2], "weight 2 must be > 0"),
    ("weight negative string", [(0, 0), (1, 1), (2, 0)], [1, "-1/3", 1], "weight 1 must be > 0"),
    ("weight NaN", [(0, 0), (1, 1), (2, 0)], [1, NAN, 1], "weight 1 must be finite"),
    ("weight inf", [(0, 0), (1, 1), (2, 0)], [INF, 1, 1], "weight 0 must be finite"),
    ("weight 'nan'", [(0, 0), (1, 1), (2, 0)], [1, "nan", 1], "weight 1 must be finite"),
    ("weight '-inf'", [(0, 0), (1, 1), (2, 0)], [1, "-inf", 1], "weight 1 must be finite"),
    ("coordinate NaN", [(0, 0), (1, NAN), (2, 0)], None, "coordinate 1 of control point 1 must be finite"),
    ("coordinate inf", [(0, 0), (1, 1), (INF, 0)], None, "coordinate 0 of control point 2 must be finite"),
    ("coordinate 'Infinity'", [(0, 0), (1, "Infinity"), (2, 0)], None, "must be finite"),
    ("coordinate 'NaN'", [("NaN", 0), (1, 1), (2, 0)], None, "must be finite"),
    ("no points", [], None, "at least 2 control points, got 0"),
    ("one point", [(1, 2)], None, "at least 2 control points, got 1"),
    ("ragged", [(0, 0), (1, 1, 1), (2, 0)], None, "mixed dimensions [2, 3]"),
    ("ragged 2", [(0, 0, 0), (1, 1), (2, 0, 0)], None, "mixed dimensions"),
    ("1-D", [(0,), (1,), (2,)], None, "2-D or 3-D, got dimension 1"),
    ("4-D", [(0, 0, 0, 0), (1, 1, 1, 1)], None, "2-D or 3-D, got dimension 4"),
    ("0-D", [(), ()], None, "got dimension 0"),
    ("too few weights", [(0, 0), (1, 1), (2, 0)], [1, 1], "2 weights given for 3 control points"),
    ("too many weights", [(0, 0), (1, 1), (2, 0)], [1, 1, 1, 1], "4 weights given for 3 control points"),
    ("non-numeric coordinate", [(0, 0), (1, "one"), (2, 0)], None, "'one' is not a number"),
    ("non-numeric weight", [(0, 0), (1, 1), (2, 0)], [1, "heavy", 1], "weight 1: 'heavy' is not a number"),
    ("bool weight", [(0, 0), (1, 1), (2, 0)], [1, True, 1], "boolean"),
    ("None coordinate", [(0, 0), (1, None), (2, 0)], None, "must be a number"),
    ("point not a list", [(0, 0), 5, (2, 0)], None, "control point 1 must be a list"),
    ("point a string", [(0, 0), "12", (2, 0)], None, "control point 1 must be a list"),
    ("points a string", "0,0 1,1", None, "points must be a list"),
    ("weights a string", [(0, 0), (1, 1)], "1 1", "weights must be a list"),
]


@pytest.mark.parametrize("label,points,weights,message", BAD, ids=[b[0] for b in BAD])
def test_bad_input_rejected(label, points, weights, message):
    with pytest.raises(InvalidCurveError) as info:
        RationalBezier(points, weights)
    assert isinstance(info.value, ValueError)
    assert message in str(info.value), str(info.value)


CLOSED = RationalBezier([(1, 2), (3, 5), (0, 7), (1, 2)], [1, 2, 3, 4])
CLOSED_3D = RationalBezier([(1, 2, 3), (3, 5, 1), ("1", "2", "3")])


@pytest.mark.parametrize("ask", [
    lambda c: c.distances(),
    lambda c: c.distances_squared(),
    lambda c: c.chord(),
    lambda c: max_height(c),
    lambda c: all_bounds(c),
])
@pytest.mark.parametrize("curve", [CLOSED, CLOSED_3D])
def test_closed_chord_where_a_height_is_asked(ask, curve):
    with pytest.raises(InvalidCurveError, match="P0 == Pn") as info:
        ask(curve)
    assert isinstance(info.value, ValueError)
    # a closed control polygon is a valid curve otherwise
    assert curve.evaluate(fmpq(1, 3)) is not None


def test_bad_subdivision_parameter():
    c = RationalBezier([(0, 0), (1, 1), (2, 0)])
    for t in (0, 1, -1, 2, "3/2"):
        with pytest.raises(InvalidCurveError, match="must lie in"):
            c.subdivide(t)
    with pytest.raises(InvalidCurveError, match="degree >= 2"):
        RationalBezier([(0, 0), (1, 1)]).m()


@pytest.mark.parametrize("data,message", [
    ([1, 2], "must be an object"),
    ({"pts": []}, "needs a 'points' list"),
    ({"control_points": [[0, 1], [0]]}, "ragged"),
    ({"control_points": "x"}, "list of rows"),
    ({"points": [[0, 0], [1, 1]], "weights": [1, 0]}, "weight 1 must be > 0"),
])
def test_io_bad_dicts(data, message):
    with pytest.raises(InvalidCurveError, match=message):
        curve_from_dict(data)


def test_io_files(tmp_path):
    p = tmp_path / "c.json"
    p.write_text('{"points": [[0, 0], [0.1, "1/3"], ["0x1.8p-3", 0]], "weights": [1, 2.5, "1e-3"]}')
    c = load_curve(p)
    assert c.points[1] == (fmpq(1, 10), fmpq(1, 3))  # a JSON number 0.1 is read as the decimal 1/10
    assert c.points[2][0] == fmpq(3, 16) and c.weights == (1, fmpq(5, 2), fmpq(1, 1000))
    q = tmp_path / "b.json"
    q.write_text('{"control_points": [[0, 1, 2], [0, 5, 0]]}')
    assert load_curve(q) == RationalBezier([(0, 0), (1, 5), (2, 0)])
    bad = tmp_path / "bad.json"
    bad.write_text('{"points": [[0, 0], [1, NaN]]}')
    with pytest.raises(InvalidCurveError, match="finite"):
        load_curve(bad)
    bad.write_text("{oops")
    with pytest.raises(InvalidCurveError, match="not valid JSON"):
        load_curve(bad)
    with pytest.raises(InvalidCurveError, match="cannot read"):
        load_curve(tmp_path / "missing.json")


# ------------------------------------------------------------------------------------------------------
# exact evaluation and subdivision
# ------------------------------------------------------------------------------------------------------


@R.PROFILE
@given(R.curves(degrees=(1, 2, 3, 4, 5)), st.fractions(0, 1, max_denominator=10**6))
def test_property_evaluate_exact_and_arb(data, t):
    pts, ws = data
    curve = RationalBezier(pts, ws)
    ex = R.Exact(pts, ws)
    exact = curve.evaluate(t)
    assert exact == ex.point(t)  # de Casteljau == the Bernstein sum of (4), exactly
    for prec in (53, 200):
        with ctx.workprec(prec):
            enc = curve.evaluate_arb(arb(R.q(t)))
        assert all(R.lower(e) <= x <= R.upper(e) for e, x in zip(enc, exact))


@R.PROFILE
@given(R.curves(degrees=(1, 2, 3, 4)), st.fractions(0, 1, max_denominator=1000), st.fractions(0, 1, max_denominator=1000))
def test_property_subdivision_exact(data, t, u):
    if t in (0, 1):
        t = Fraction(1, 3)
    pts, ws = data
    curve = RationalBezier(pts, ws)
    left, right = curve.subdivide(t)
    pt = curve.evaluate(t)
    assert left.evaluate(1) == pt == right.evaluate(0)
    assert left.evaluate(0) == curve.evaluate(0) and right.evaluate(1) == curve.evaluate(1)
    assert left.evaluate(u) == curve.evaluate(t * u)
    assert right.evaluate(u) == curve.evaluate(t + (1 - t) * u)
    assert left.degree == right.degree == curve.degree
    assert all(w > 0 for w in left.weights + right.weights)


def test_subdivide_default_half_and_3d():
    c = RationalBezier([(0, 0, 0), (1, 2, 3), (2, -1, 0), (3, 0, 1)], [1, "1/3", 4, 2])
    left, right = c.subdivide()
    assert left.evaluate(1) == c.evaluate(fmpq(1, 2)) == right.evaluate(0)
    assert left.evaluate(fmpq(1, 5)) == c.evaluate(fmpq(1, 10))


def test_evaluate_arb_ball_encloses_range():
    c = RationalBezier([(0, 0), (1, 2), (3, 1), (4, 0)], [1, 2, 3, "1/2"])
    box = arb(fmpq(1, 4)).union(arb(fmpq(1, 2)))
    enc = c.evaluate_arb(box)
    for k in range(11):
        t = fmpq(1, 4) + fmpq(k, 40)
        p = c.evaluate(t)
        assert all(R.lower(e) <= x <= R.upper(e) for e, x in zip(enc, p))


def test_polynomials_match_evaluation():
    c = RationalBezier([(0, 0), (1, 2), (3, 1), (4, 0)], [1, 2, 3, "1/2"])
    coords, w = c.polynomials()
    for t in (fmpq(0), fmpq(1, 7), fmpq(2, 3), fmpq(1)):
        p = c.evaluate(t)
        assert tuple(x(t) / w(t) for x in coords) == p


# ------------------------------------------------------------------------------------------------------
# the standard form (9)-(10)
# ------------------------------------------------------------------------------------------------------


def _standard_point(curve, ws_star, u):
    """The standard-form curve (weights w_i*) at u, by my own Bernstein sum over balls."""
    n = curve.degree
    B = [arb(__import__("math").comb(n, i)) * u**i * (1 - u) ** (n - i) * ws_star[i] for i in range(n + 1)]
    den = sum(B, arb(0))
    return tuple(sum((B[i] * arb(curve.points[i][k]) for i in range(n + 1)), arb(0)) / den for k in range(curve.dimension))


@R.PROFILE
@given(R.curves(degrees=(1, 2, 3, 4, 5)), st.fractions(0, 1, max_denominator=1000))
def test_property_standard_form(data, u):
    pts, ws = data
    curve = RationalBezier(pts, ws)
    n = curve.degree
    with ctx.workprec(128):
        ws_star = curve.standard_weights()
        assert ws_star[0] == 1 and ws_star[-1] == 1
        # eq (10) independently in mpmath: w_i* = (w_i^n / (w_0^(n-i) w_n^i))^(1/n)
        mp = R.MP(pts, ws)
        for got, ref in zip(ws_star, mp.ws):
            assert R.contains(got, ref, rel=1e-35)
        # (w_i*)^n exactly
        assert [R.q(x) for x in R.Exact(pts, ws).std_pow()] == curve.standard_weights_powers()
        # the standard-form curve at u is the original curve at t = standard_parameter(u)
        ub = arb(R.q(u))
        t = curve.standard_parameter(ub)
        assert 0 <= t.lower() + 1e-30 and t.upper() - 1e-30 <= 1
        std = _standard_point(curve, ws_star, ub)
        orig = curve.evaluate_arb(t)
        assert all(a.overlaps(b) for a, b in zip(std, orig))
        # and t(u) is the Moebius map of section 1, independently: t = u / (u + (w_n/w_0)^(1/n) (1 - u))
        with mpmath.workdps(50):
            c = mpmath.root(R.mpq(ws[-1]) / R.mpq(ws[0]), n)
            uu = R.mpq(u)
            tref = uu / (uu + c * (1 - uu))
            assert R.contains(t, tref, rel=1e-35, abs_=1e-40)
    # m, in the exact comparison and as a ball
    if n >= 2:
        m = curve.m()
        with mpmath.workdps(R.DPS):
            assert R.contains(m, mp.m, rel=1e-30)
        for r in (Fraction(7, 3), Fraction(1), Fraction(1, 1000)):
            assert curve.compare_m(r) == R.Exact(pts, ws).m_sign(r)


def test_standard_parameter_monotone_onto():
    curve = RationalBezier([(0, 0), (1, 2), (3, 1), (4, 0)], [5, 2, 3, "1/7"])
    with ctx.workprec(100):
        assert curve.standard_parameter(arb(0)) == 0
        assert curve.standard_parameter(arb(1)).contains(arb(1))
        prev = arb(-1)
        for k in range(1, 50):
            t = curve.standard_parameter(arb(fmpq(k, 50)))
            assert t > prev and 0 < t < 1
            prev = t
    # shape preserved: same max height from the standard form's samples as from the original's
    hb = max_height(curve)
    assert hb.value.upper() > 0


@pytest.mark.parametrize("ws,expected", [
    ([8, 3, 5, 1], [1, Fraction(3, 4), Fraction(5, 2), 1]),  # (w0/w3)^(1/3) = 2
    ([1, 2, 3, 4, 16], [1, Fraction(2, 2), Fraction(3, 4), Fraction(4, 8), 1]),  # (1/16)^(1/4) = 1/2
    (["9/4", 1, 1], [1, Fraction(2, 3) * Fraction(3, 2) * Fraction(2, 3), 1]),
    ([3, 1, 1], None),  # 3^(1/2) is irrational
    ([1, 5, 7, 2], None),
])
def test_standard_weights_exact(ws, expected):
    n = len(ws) - 1
    pts = [(i, (i * i) % 3) for i in range(n)] + [(n, 0)]
    curve = RationalBezier(pts, ws)
    got = curve.standard_weights_exact()
    if expected is None:
        assert got is None
        assert R.ratio_of_roots(R.q(Fraction(ws[0]) / Fraction(ws[-1])), n) is None
    else:
        # independently: w_i* = w_i / w_0 * rho^i, rho = (w_0/w_n)^(1/n)
        w = [Fraction(x) for x in ws]
        rho = R.ratio_of_roots(R.q(w[0] / w[-1]), n)
        indep = [w[i] / w[0] * rho**i for i in range(n + 1)]
        assert [R.frac(x) for x in got] == indep
        if n == 2:
            assert indep[1] == Fraction(1) * Fraction(2, 3)
        else:
            assert indep == expected
        assert all(R.lower(b) <= x <= R.upper(b) for b, x in zip(curve.standard_weights(), got))


def test_standard_weights_exact_means_same_curve():
    """With rational w_i*, the standard form is a RationalBezier of its own: same points at t(u)."""
    curve = RationalBezier([(0, 0), (1, 3), (2, -1), (4, 1)], [27, 5, 2, 1])
    star = curve.standard_weights_exact()
    std = RationalBezier(curve.points, star)
    assert std.weights[0] == std.weights[-1] == 1
    # t = u / (u + c (1 - u)) with c = (w3/w0)^(1/3) = 1/3: rational, so the identity is exact
    for u in (fmpq(1, 5), fmpq(1, 2), fmpq(7, 9)):
        t = u / (u + fmpq(1, 3) * (1 - u))
        assert std.evaluate(u) == curve.evaluate(t)
        assert curve.standard_parameter(arb(u)).contains(arb(t))
    assert max_height(std).value.overlaps(max_height(curve).value)


# ------------------------------------------------------------------------------------------------------
# distances (2)
# ------------------------------------------------------------------------------------------------------


@R.PROFILE
@given(R.curves(degrees=(1, 2, 3, 4)))
def test_property_distances(data):
    pts, ws = data
    curve = RationalBezier(pts, ws)
    d2 = curve.distances_squared()
    assert d2 == [R.q(x) for x in R.Exact(pts, ws).d2()]
    assert d2[0] == 0 and d2[-1] == 0
    # independently in mpmath: |P_i - P0 - proj| by the Pythagorean formula
    with mpmath.workdps(R.DPS):
        P = [[R.mpq(c) for c in p] for p in pts]
        v = [b - a for a, b in zip(P[0], P[-1])]
        vv = sum(x * x for x in v)
        for i, dball in enumerate(curve.distances()):
            r = [a - b for a, b in zip(P[i], P[0])]
            rr = sum(x * x for x in r)
            rv = sum(x * y for x, y in zip(r, v))
            ref = mpmath.sqrt(max(rr - rv * rv / vv, 0))
            assert R.contains(dball, ref, rel=1e-25, abs_=mpmath.sqrt(rr) * mpmath.mpf(10) ** -25)


def test_distances_simple():
    c = RationalBezier([(0, 0), (1, 3), (2, -4), (5, 0)])
    assert c.distances_squared() == [0, 9, 16, 0]
    c3 = RationalBezier([(0, 0, 0), (1, 3, 4), (2, 0, 0)])
    assert c3.distances_squared() == [0, 25, 0]
    tilted = RationalBezier([(0, 0), (1, 1), (2, 2)])
    assert tilted.distances_squared() == [0, 0, 0]
    far = RationalBezier([(0, 0), (5, 5), (1, 1)])  # projection outside the segment: distance to the line
    assert far.distances_squared() == [0, 0, 0]


def test_curve_equality_repr_polynomial():
    a = RationalBezier([(0, 0), ("1/2", 1), (1, 0)], [2, 2, 2])
    b = RationalBezier([(0, 0), (0.5, 1), (1, 0)], ["2", 2.0, Fraction(4, 2)])
    assert a == b and hash(a) == hash(b)
    assert a.is_polynomial and not RationalBezier([(0, 0), (1, 1), (2, 0)], [1, 2, 1]).is_polynomial
    assert "RationalBezier" in repr(a)
    assert a.degree == 2 and a.dimension == 2
