"""Inputs a user tries first: numpy arrays, wrong types at every entry point, readable reprs, and the crashes
found (weights 1e24 / 1e-24, 100 000 nested brackets)."""
from __future__ import annotations

import itertools
import json
import math
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest
from flint import arb, ctx, fmpq

from certify import CertifyError, InvalidCurveError, RationalBezier, all_bounds, bound, load_curve, max_height
from certify.errors import CurveTypeError
from certify.height import HeightEnclosure
from certify.kernel.decimals import ball_repr
from certify.kernel.balls import sqrt_nonnegative
from certify.io import read_glyphs, read_json, read_svg, from_nurbs, from_bezier

CUBIC = [[0, 0], [1, 2], [3, 1], [4, 0]]


# ------------------------------------------------------------------------------------------------------
# numpy arrays
# ------------------------------------------------------------------------------------------------------
def test_numpy_float_array_exact():
    pts = np.array([[0.0, 0.0], [0.1, 2.5], [3.0, 1.0]])
    ws = np.array([1.0, 0.3, 2.0])
    c = RationalBezier(pts, ws)
    assert c.points[1] == (fmpq(*Fraction(0.1).as_integer_ratio()), fmpq(5, 2))  # the float's exact value
    assert c.weights[1] == fmpq(*Fraction(0.3).as_integer_ratio())
    assert c == RationalBezier(pts.tolist(), ws.tolist())


@pytest.mark.parametrize("dtype", [np.int8, np.int32, np.int64, np.uint16, np.float16, np.float32, np.float64,
                                   np.longdouble])
def test_numpy_dtypes_exact(dtype):
    pts = np.array(CUBIC, dtype=dtype)
    c = RationalBezier(pts, np.array([1, 2, 3, 4], dtype=dtype))
    assert c == RationalBezier(CUBIC, [1, 2, 3, 4])
    if dtype in (np.float32, np.longdouble):  # values not representable as a double stay exact
        x = dtype(1) / dtype(3)
        c = RationalBezier(np.array([[0, 0], [x, 1], [1, 0]], dtype=dtype))
        assert c.points[1][0] == fmpq(*Fraction(*x.as_integer_ratio()).as_integer_ratio())


def test_numpy_object_fractions_and_rows():
    pts = np.array([[Fraction(1, 3), 0], [1, Fraction(2, 7)], [2, 0]], dtype=object)
    c = RationalBezier(pts)
    assert c.points[0][0] == fmpq(1, 3) and c.points[1][1] == fmpq(2, 7)
    rows = [np.array([0, 0]), np.array([1, 1]), np.array([2, 0])]  # a list of numpy rows
    assert RationalBezier(rows) == RationalBezier([[0, 0], [1, 1], [2, 0]])
    assert RationalBezier(np.zeros((2, 3)) + [[0, 0, 0], [1, 2, 3]]).dimension == 3


@pytest.mark.parametrize("points,weights,message", [
    (np.array([[0.0, 0.0], [np.nan, 1.0]]), None, "finite"),
    (np.array([[0.0, 0.0], [np.inf, 1.0]]), None, "finite"),
    (np.array([[0.0, 0.0], [1.0, 1.0]]), np.array([1.0, np.nan]), "finite"),
    (np.array([[0.0, 0.0], [1.0, 1.0]]), np.array([1.0, -1.0]), "must be > 0"),
    (np.array([0.0, 1.0, 2.0]), None, "shape (n+1, dim)"),
    (np.zeros((2, 2, 2)), None, "shape (n+1, dim)"),
    (np.zeros((3, 4)), None, "dimension 4"),
    (np.zeros((1, 2)), None, "at least 2"),
    (np.array([[0, 0], [1, 1]]), np.array([[1, 1]]), "shape (n+1,)"),
    (np.array([[0, 0], [1, 1]]), np.array([1.0, 1.0, 1.0]), "3 weights given for 2"),
])
def test_numpy_bad_values(points, weights, message):
    with pytest.raises(InvalidCurveError) as info:
        RationalBezier(points, weights)
    assert message in str(info.value)


@pytest.mark.parametrize("points", [
    np.array([[True, False], [False, True]]),
    np.array([[1 + 1j, 0], [0, 1]]),
    np.array([[b"1", b"2"], [b"3", b"4"]]),
    np.array([["2020-01-01", "2020-01-02"], ["2020-01-03", "2020-01-04"]], dtype="datetime64[D]"),
])
def test_numpy_wrong_dtype_is_a_type_error(points):
    with pytest.raises(CurveTypeError) as info:
        RationalBezier(points)
    assert isinstance(info.value, TypeError) and isinstance(info.value, InvalidCurveError)
    assert "dtype" in str(info.value)


# ------------------------------------------------------------------------------------------------------
# wrong types at every entry point: CurveTypeError/InvalidCurveError, never AttributeError
# ------------------------------------------------------------------------------------------------------
WRONG = [None, "0,0 1,1", {"points": CUBIC}, ["a", "b"], [[[0, 0]], [[1, 1]]], [[0, 0], None], 3, 2.5, True,
         1 + 2j, np.zeros(3), np.zeros((2, 2, 2)), np.array([[True, True], [False, False]]),
         [[0, 0], [1, 1 + 1j]], [[0, 0], [1, True]], object(), b"bytes", set(), [[0, 0], {1, 2}]]


def _ids(xs):
    return [type(x).__name__ + str(i) for i, x in enumerate(xs)]


ENTRY_POINTS = {
    "RationalBezier": lambda x: RationalBezier(x),
    "RationalBezier weights": lambda x: RationalBezier(CUBIC, x),
    "max_height": lambda x: max_height(x),
    "bound": lambda x: bound(x, "best"),
    "all_bounds": lambda x: all_bounds(x),
    "load_curve": lambda x: load_curve(x),
    "read_json": lambda x: read_json(x),
    "read_svg": lambda x: read_svg(x),
    "read_glyphs": lambda x: read_glyphs(x, "a"),
    "from_nurbs": lambda x: from_nurbs(x),
    "from_nurbs points": lambda x: from_nurbs(1, [0, 0, 1, 1], x),
    "from_nurbs knots": lambda x: from_nurbs(1, x, [[0, 0], [1, 1]]),
    "from_bezier": lambda x: from_bezier(x),
}


@pytest.mark.parametrize("entry", list(ENTRY_POINTS))
@pytest.mark.parametrize("value", WRONG, ids=_ids(WRONG))
def test_wrong_types_rejected_clearly(entry, value):
    fn = ENTRY_POINTS[entry]
    if entry == "RationalBezier weights" and value is None:
        return  # weights=None is the default (all 1)
    try:
        fn(value)
    except (InvalidCurveError, TypeError) as exc:
        assert not isinstance(exc, AttributeError)
        assert isinstance(exc, CertifyError), f"{entry}({value!r}): untyped {type(exc).__name__}: {exc}"
        assert str(exc)
    else:
        pytest.fail(f"{entry} accepted {value!r}")


@pytest.mark.parametrize("prec", [None, "128", 1.5, True, 1, -5])
def test_bad_prec(prec):
    c = RationalBezier(CUBIC)
    for fn in (max_height, all_bounds, lambda c, p: bound(c, "eq13", p)):
        with pytest.raises(CurveTypeError):
            fn(c, prec)


def test_bound_name_type():
    with pytest.raises(CurveTypeError):
        bound(RationalBezier(CUBIC), 13)
    with pytest.raises(InvalidCurveError, match="unknown bound"):
        bound(RationalBezier(CUBIC), "eq99")


def test_decimal_and_deep_value_messages():
    assert RationalBezier([[Decimal("0.1"), 0], [1, 1]]).points[0][0] == fmpq(1, 10)
    deep = 0
    for _ in range(5000):
        deep = [deep]
    with pytest.raises(CurveTypeError) as info:  # the message's repr is bounded: no RecursionError
        RationalBezier([[0, 0], [1, deep]])
    assert len(str(info.value)) < 300


# ------------------------------------------------------------------------------------------------------
# readable, rigorous reprs
# ------------------------------------------------------------------------------------------------------
def _parse_repr(text):
    if text.startswith("["):
        mid, rad = text[1:-1].split(" ± ")
        return Fraction(mid) - Fraction(rad), Fraction(mid) + Fraction(rad)
    return Fraction(text), Fraction(text)


def _exact(e) -> Fraction:
    man, exp = e.man_exp()
    return Fraction(int(man)) * Fraction(2) ** int(exp)


def _ends(x):
    with ctx.workprec(2000):  # lower()/upper() round to the working precision
        return _exact(x.lower()), _exact(x.upper())


@pytest.mark.parametrize("make", [
    lambda: arb(1) / 3, lambda: arb(-2) / 3, lambda: arb(10) ** 40 / 7, lambda: arb(7) * arb(10) ** -30 / 3,
    lambda: arb(1) / 3 + arb(0, 0.1), lambda: arb(0, 1e-20), lambda: arb(2) ** -100, lambda: arb(2).sqrt(),
    lambda: arb(123456789) / 1000, lambda: arb(5) / 2,
])
@pytest.mark.parametrize("digits", [3, 10, 25])
def test_ball_repr_contains_the_ball(make, digits):
    with ctx.workprec(200):
        x = make()
        text = ball_repr(x, digits)
        lo, hi = _parse_repr(text)
        blo, bhi = _ends(x)
        assert lo <= blo and bhi <= hi, (text, x)
        assert "+/-" not in text
        if text.startswith("["):
            mid = text[1:].split(" ")[0].replace("-", "").split("e")[0]
            assert len(mid.replace(".", "").strip("0")) <= digits


def test_ball_repr_examples():
    with ctx.workprec(128):
        assert ball_repr(arb(1) / 3) == "[0.3333333333 ± 3.4e-11]"
        assert ball_repr(arb(1) / 2) == "0.5"
        assert ball_repr(fmpq(1, 4)) == "0.25"
        assert ball_repr(arb(1) / 3 + arb(0, 0.1)).startswith("[0.33 ± 0.1")  # no digits beyond the accuracy
        assert ball_repr(arb("nan")) == "[nan]"
        h = max_height(RationalBezier(CUBIC))
    r = repr(h)
    assert r.startswith("HeightEnclosure(value=[") and "+/-" not in r and "±" in r


def test_sqrt_nonnegative():
    with ctx.workprec(100):
        assert sqrt_nonnegative(arb(4)).contains(2)
        x = sqrt_nonnegative(arb(0, 1e-30))  # Arb's own sqrt is NaN here
        assert x.is_finite() and x.contains(0) and x.contains(arb(1e-15))
        assert sqrt_nonnegative(arb(-1)) == 0


# ------------------------------------------------------------------------------------------------------
# the crashes: weights 1e24 and 1e-24 (was an IndexError from a NaN candidate)
# ------------------------------------------------------------------------------------------------------
POINTS = {1: [[0, 0], [4, 0]], 2: [[0, 0], [1, 2], [4, 0]], 3: CUBIC, 4: [[0, 0], [1, 2], [2, 3], [3, 1], [4, 0]]}


def _exact_f(q) -> Fraction:
    return Fraction(int(q.p), int(q.q))


def _sampled_height_lower(curve, k=64):
    """max over sample t of h(t), each h(t) exact (a rational point, squared distance exact): a certified
    lower bound of the true max, independent of max_height."""
    p0, pn = curve.points[0], curve.points[-1]
    v = (pn[0] - p0[0], pn[1] - p0[1])
    vv = v[0] ** 2 + v[1] ** 2
    best = fmpq(0)
    # sample in the standard parameter too: the maximiser of extreme weights sits within 1e-12 of an end
    ts = {fmpq(i, k) for i in range(k + 1)} | {1 - fmpq(1, 10 ** e) for e in range(1, 40, 3)} | {
        fmpq(1, 10 ** e) for e in range(1, 40, 3)}
    for t in ts:
        p = curve.evaluate(t)
        c = (p[0] - p0[0]) * v[1] - (p[1] - p0[1]) * v[0]
        best = max(best, c * c / vv)
    return best


@pytest.mark.parametrize("n", [2, 3, pytest.param(4, marks=pytest.mark.slow)])
def test_extreme_weights_certified(n):
    combos = list(itertools.product([1, 1e24, 1e-24], repeat=n + 1))
    for ws in combos[::max(1, len(combos) // 27)]:  # 27 of the 3^(n+1) weight patterns, every kind of extreme
        curve = RationalBezier(POINTS[n], list(ws))
        h = max_height(curve)
        assert h.value.is_finite() and h.argmax.is_finite(), ws
        lo, hi = _ends(h.value)
        low = _sampled_height_lower(curve)  # exact h^2 at sample points: the true max^2 is >= low
        hull = _exact_f(max(curve.distances_squared()))
        assert hi * hi >= _exact_f(low), ws  # the enclosure reaches the sampled heights
        assert lo * lo <= hull and hi * hi <= hull * (1 + Fraction(1, 10 ** 30)), ws  # never above the hull (2)
        assert hi - lo <= hi * Fraction(1, 2 ** 100) or hi == 0, (ws, h)  # and tight
        b = all_bounds(curve)
        for name, value in b.items():
            assert value.is_finite(), (ws, name)
            assert _ends(value)[1] >= lo, (ws, name)  # every bound dominates the true height


def test_extreme_weights_cli(tmp_path):
    from certify.cli import main

    f = tmp_path / "w.json"
    f.write_text(json.dumps({"points": CUBIC, "weights": [1e24, 1e-24, 1e24, 1e-24]}))
    assert main(["bound", str(f), "--json"]) == 0


def test_nested_brackets(tmp_path, capsys):
    from certify.cli import main

    f = tmp_path / "deep.json"
    f.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(InvalidCurveError, match="nested 100000 levels"):
        load_curve(f)
    f.write_text('{"points": ' + "[" * 100_000 + "]" * 100_000 + "}")
    assert main(["bound", str(f)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "nested" in err
    f.write_text('{"points": [[0, 0], [1, 1]], "note": "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["}')
    assert load_curve(f) == RationalBezier([[0, 0], [1, 1]])  # brackets inside strings do not count


def test_hull_bound_is_the_last_resort():
    # a curve whose root balls are fine: max_height agrees with the closed form (12) of a conic
    c = RationalBezier([[0, 0], [1, 2], [4, 0]], [1, "1e24", "1e-24"])
    h = max_height(c)
    w1s = Fraction(10 ** 24) / Fraction(1, 10 ** 12)  # w1* = w1 / sqrt(w0 w2)
    exact12 = w1s * 2 / (1 + w1s)  # d1 = 2: Theorem 2's max, exactly
    lo, hi = _ends(h.value)
    assert lo <= exact12 <= hi and hi - lo < Fraction(1, 10 ** 30)
    assert isinstance(h, HeightEnclosure)
    assert math.isclose(float(h), 2.0)
