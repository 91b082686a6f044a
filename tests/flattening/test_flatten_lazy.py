"""The lazy Flattening (exact vertices, parameters and error ball on first use), its float view, the per-curve
cache, the segment limit and progress, extreme numbers: each checked against independent computations
(the curve's own exact evaluation, Fractions, the reference checker of tests/flatten_reference.py)."""
from __future__ import annotations

import pickle
from fractions import Fraction

import numpy as np
import pytest
from flint import fmpq, fmpz

from certify import RationalBezier, flatten
from certify.flattening import FlattenFailure, SegmentLimit
from certify.flattening.budget import estimate
from certify.flattening.core import check_eps, flatten_curve
from certify.flattening.prepared import prepare

from flatten_reference import check_flattening

CURVES = [
    RationalBezier([[0, 0], [1, 2], [3, -1], [4, 1]]),
    RationalBezier([[0, 0], [1, 2], [3, 1], [4, 0]], [1, 2, 3, "1/2"]),
    RationalBezier([[1, 0], [1, 1], [0, 1]], [1, 1, 2]),
    RationalBezier([[0, 0, 0], [1, 2, 1], [3, 1, 2], [2, -1, 0]]),
    RationalBezier([["0.1", "0.7"], ["1/3", "-2.5"], [2, 2], ["7e-1", 3], [1, 0]], [1, "0.5", 3, 1, "2/7"]),
]


def exact_rounded(points) -> np.ndarray:
    """Each exact coordinate rounded to the nearest float, through Fractions (correctly rounded)."""
    return np.array([[float(Fraction(int(x.p), int(x.q))) for x in p] for p in points], dtype=float)


@pytest.mark.parametrize("curve", CURVES)
@pytest.mark.parametrize("method,criterion", [("greedy", "best"), ("adaptive", "zhang_wang"), ("greedy", "true")])
def test_float_view_is_the_exact_vertices_rounded(curve, method, criterion):
    if criterion == "zhang_wang" and curve.degree > 4:
        criterion = "best"
    f = flatten(curve, "1e-3", method=method, criterion=criterion)
    v = f.to_numpy()  # before the exact vertices exist
    assert v.shape == (f.segments + 1, curve.dimension)
    assert np.array_equal(v, exact_rounded(f.points))
    assert np.array_equal(f.params_numpy(), np.array([float(Fraction(int(t.p), int(t.q))) for t in f.params]))


@pytest.mark.parametrize("curve", CURVES)
def test_lazy_fields_equal_eager_ones_in_any_order(curve):
    a = flatten(curve, "1/500")
    b = flatten(curve, "1/500")
    lo_b, hi_b = b.error_bounds  # the error ball first, then the vertices
    assert a.params == b.params and a.points == b.points  # the vertices first, then the error ball
    assert a.error_bounds == (lo_b, hi_b) and a.segments == b.segments == len(a.params) - 1
    # the vertices are the curve's own exact points P(t_i)
    assert all(curve.evaluate(t) == p for t, p in zip(a.params, a.points))
    assert 0 < lo_b <= hi_b <= fmpq(1, 500)
    c = pickle.loads(pickle.dumps(flatten(curve, "1/500")))
    assert c.params == a.params and c.points == a.points and c.error_bounds == a.error_bounds
    assert np.array_equal(c.to_numpy(), a.to_numpy())
    rep = check_flattening(curve, a)
    assert rep.vertices_exact and not rep.violations


def test_cache_follows_the_curve_data():
    c = RationalBezier([[0, 0], [1, 2], [2, 0]])
    first = flatten(c, "1e-2")
    d = RationalBezier([[0, 0], [1, 5], [2, 0]])
    c.points = d.points  # the same object, new data: the cache must not answer for the old curve
    second = flatten(c, "1e-2")
    assert second.points == flatten(d, "1e-2").points != first.points
    assert all(d.evaluate(t) == p for t, p in zip(second.params, second.points))


def test_segment_estimate_is_close_and_the_limit_holds():
    c = CURVES[1]
    for eps in ("1e-2", "1e-3", "1e-4"):
        f = flatten(c, eps)
        est = estimate(prepare(c, check_eps(eps)), "greedy")
        assert 0.5 * f.segments <= est <= 2 * f.segments
        u = flatten(c, eps, method="uniform")
        assert estimate(prepare(c, check_eps(eps)), "uniform") == u.stats["apriori_count"]
    with pytest.raises(SegmentLimit) as info:
        flatten(c, "1e-12", max_segments=10 ** 6)
    assert info.value.estimate > 10 ** 6 and "1e-12" in str(info.value)
    # a limit the estimate passes but the run exceeds: stopped during the run
    f = flatten(c, "1e-4")
    with pytest.raises(SegmentLimit):
        flatten(c, "1e-4", max_segments=f.segments - 1)
    with pytest.raises(SegmentLimit, match="stopped at t"):  # the count, without the estimate first
        flatten_curve(c, "1e-4", max_segments=f.segments - 1, precheck=False)
    assert flatten(c, "1e-4", max_segments=f.segments).points == f.points
    with pytest.raises(Exception):
        flatten(c, "1e-2", max_segments=0)


def test_progress_is_reported_and_can_interrupt():
    seen = []
    f = flatten(CURVES[0], "1e-8", progress=seen.append)
    assert seen and seen == sorted(seen) and seen[-1] == 1.0 and f.segments > 4096

    def stop(t):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        flatten(CURVES[0], "1e-8", progress=stop)


@pytest.mark.parametrize("big", [1e200, 1e308])
def test_huge_coordinates(big):
    c = RationalBezier([[0, 0], [big, big], [2, 0]])
    with pytest.raises(FlattenFailure) as info:
        flatten(c, "1e-3")
    assert "eps = 1e-3" in str(info.value) and "size" in str(info.value)
    f = flatten(c, big / 1000)
    rep = check_flattening(c, f)
    assert rep.vertices_exact and not rep.violations
    assert f.error_bounds[1] <= f.eps and np.all(np.isfinite(f.to_numpy()))


@pytest.mark.parametrize("scale", [fmpq(1, 2 ** 1000), fmpq(2 ** 900), fmpq(1, fmpz(10) ** 300)])
def test_scaled_curves_give_the_scaled_polyline(scale):
    base = RationalBezier([[0, 0], [1, 2], [3, 1], [4, 0]], [1, 2, 3, "1/2"])
    c = RationalBezier([[x * scale for x in p] for p in base.points], base.weights)
    f = flatten(c, fmpq(1, 100) * scale)
    assert all(c.evaluate(t) == p for t, p in zip(f.params, f.points))
    lo, hi = f.error_bounds
    assert 0 < lo <= hi <= fmpq(1, 100) * scale
    rep = check_flattening(c, f)
    assert rep.vertices_exact and not rep.violations


def test_ten_thousand_digit_integers():
    B = fmpz(10) ** 10000
    c = RationalBezier([[0, 0], [B, B], [2 * B, 0]])
    f = flatten(c, B / 1000)
    assert all(c.evaluate(t) == p for t, p in zip(f.params, f.points))
    assert f.error_bounds[1] <= B / 1000
    assert np.isinf(f.to_numpy()[1]).all()  # beyond the float range: rounded to infinity, as IEEE does
    assert f.to_dict()["points"][0] == ["0", "0"]
    with pytest.raises(FlattenFailure, match="1e-3"):
        flatten(RationalBezier([[0, 0], [B, 1], [2, 0]]), "1e-3")


@pytest.mark.parametrize("weights", [[1e300, 1, 1e-300], [1e-300, 1, 1e300], [1, 1e300, 1], [1, 1e-300, 1],
                                     [1e300, 1e-300, 1e300], [1e-300, 2, 3, 1e300]])
def test_extreme_weights(weights):
    pts = [[0, 0], [1, 1], [2, 0], [3, 2]][:len(weights)]
    c = RationalBezier(pts, weights)
    f = flatten(c, "1e-3")
    assert all(c.evaluate(t) == p for t, p in zip(f.params, f.points))
    assert f.params[0] == 0 and f.params[-1] == 1 and list(f.params) == sorted(f.params)
    assert np.array_equal(f.to_numpy(), exact_rounded(f.points))
    rep = check_flattening(c, f)
    assert rep.vertices_exact and not rep.violations


def test_tiny_eps_says_why_and_quotes_eps():
    c = CURVES[0]
    for eps in ("1e-30", 1e-30):
        with pytest.raises(FlattenFailure) as info:
            flatten(c, eps)
        msg = str(info.value)
        assert "eps = 1e-30" in msg and "noise" in msg and "/" not in msg.split("eps = ")[1].split()[0]


def test_float_view_in_c_equals_the_python_integers(monkeypatch):
    from certify.flattening import prepared

    if prepared._kernel is None:
        pytest.skip("the C kernel is not built")
    for curve in CURVES:
        f = flatten(curve, "1e-4")
        fast = f.to_numpy()
        monkeypatch.setattr(prepared, "_kernel", None)
        slow = flatten(curve, "1e-4").to_numpy()
        monkeypatch.undo()
        assert np.array_equal(fast, slow) and np.array_equal(fast, exact_rounded(f.points))
