"""Extreme numbers (coordinates 1e+-308, weights 1e+-300, 10 000-digit integers) and the numpy / "mid"
views of an intersection result, checked against the exact oracle (certify.oracle, independent of the
intersector)."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from flint import arb, ctx

from certify import RationalBezier, intersect
from certify.kernel.decimals import int_digits_unlimited, interval
from certify.oracle import intersect as oracle_intersect
from intersect_helpers import check_result, truth_from_oracle

BIG = 10 ** 10000 + 7

EXTREME = {
    "weight 1e300": (RationalBezier([[0, 0], [1, 2], [2, 0]], [1, 1e300, 1]), RationalBezier([[0, 0.5], [2, 0.5]])),
    "weight 1e-300": (RationalBezier([[0, 0], [1, 2], [2, 0]], [1, 1e-300, 1]),
                      RationalBezier([[0, 1e-301], [2, 1e-301]])),
    "coordinates 1e308": (RationalBezier([[-1e308, 0], [0, 1e308], [1e308, 0]]),
                          RationalBezier([[-1e308, 1e307], [1e308, 1e307]])),
    "control point 1e308": (RationalBezier([[0, 0], [1e308, 1e308], [2, 0]]), RationalBezier([[0, 1], [2, 1]])),
    "coordinates 1e-308": (RationalBezier([[0, 0], [1e-308, 1e-308], [2e-308, 0]]),
                           RationalBezier([[0, 1e-309], [2e-308, 1e-309]])),
    "10 000-digit coordinates": (RationalBezier([[0, 0], [BIG, BIG], [2 * BIG, 0]]),
                                 RationalBezier([[0, 1], [2 * BIG, 1]])),
    "10 000-digit weight": (RationalBezier([[0, 0], [1, 2], [2, 0]], [1, BIG, 1]),
                            RationalBezier([[0, 0.5], [2, 0.5]])),
}


def _true_points(a, o):
    out = []
    for p in o.points:
        with ctx.workprec(40000):
            t, s = p.ball(20000)
            out.append((t, s, a.evaluate_arb(t)))
    return out


@pytest.mark.parametrize("method", ["subdivision", "exact"])
@pytest.mark.parametrize("name", list(EXTREME))
def test_extreme_inputs_certified_and_printable(name, method):
    a, b = EXTREME[name]
    res = intersect(a, b, method=method)
    o = oracle_intersect(a, b)
    assert not check_result(res, truth_from_oracle(o), 2.0 ** -40, name=name)
    for x in res.intersections:  # finite point enclosures (never nan +- inf)
        assert all(c.is_finite() for c in x.point)
    for t, s, pt in _true_points(a, o):
        boxes = [x for x in res.intersections if x.t.overlaps(t) and x.s.overlaps(s)]
        assert boxes and any(all(c.overlaps(v) for c, v in zip(x.point, pt)) for x in boxes)
    with int_digits_unlimited():
        text = json.dumps(res.to_dict(), allow_nan=False)  # JSON, no NaN / Infinity
    assert "inf" not in text.replace("Infinity", "")
    repr(res)
    arr = res.to_numpy()
    assert arr.shape == (len(res.intersections), 4)


def test_int_digits_unlimited_restores_the_limit():
    import sys

    before = sys.get_int_max_str_digits()
    with int_digits_unlimited():
        assert len(str(BIG)) == 10001
        with int_digits_unlimited():
            pass
        assert sys.get_int_max_str_digits() == 0
    assert sys.get_int_max_str_digits() == before


def test_interval_of_a_non_finite_ball():
    assert interval(arb("nan")) == ["-inf", "inf"]
    assert interval(arb(0, math.inf)) == ["-inf", "inf"]
    assert interval(arb(1)) == ["1", "1"]


def test_to_numpy_and_mid_against_the_oracle():
    a = RationalBezier([[0, 0], [1, 3], [2, -3], [3, 0]])
    b = RationalBezier([[0, 0.1], [3, -0.1]])
    res = intersect(a, b)
    o = oracle_intersect(a, b)
    arr = res.to_numpy()
    assert arr.dtype == np.float64 and arr.shape == (len(o.points), 4) == (3, 4)
    truth = sorted((p.t_float, p.s_float) for p in o.points)
    assert np.allclose(arr[:, :2], truth, atol=1e-12)
    assert np.allclose(arr[:, 2:], a.evaluate(arr[:, 0]), atol=1e-9)  # the float evaluation, independently
    assert res.statuses() == ["unique"] * 3
    d = res.to_dict()
    for row, x in zip(arr, d["intersections"]):
        assert {"t", "s", "point", "status", "mid"} <= set(x)
        m = x["mid"]
        assert [m["t"], m["s"], *m["point"]] == list(row)
        for key, v in (("t", m["t"]), ("s", m["s"])):  # each mid inside its certified interval
            lo, hi = (float(q) for q in x[key])
            assert lo <= v <= hi
    json.dumps(d, allow_nan=False)


def test_overlap_mid():
    a = RationalBezier([[0, 0], [1, 2], [2, 0]])
    b = a.restrict(0.25, 0.75)
    d = intersect(a, b).to_dict()
    (ov,) = d["overlaps"]
    assert {"t", "s", "reversed", "mid"} <= set(ov)
    assert ov["mid"]["t"] == [0.25, 0.75] and ov["mid"]["s"] == [0.0, 1.0]
    assert intersect(a, b).to_numpy().shape == (0, 4)
