"""certify.flatten against an independent check (tests/flatten_reference.py): every piece within eps by
dense exact sampling, exact vertices, the error ball reaching the sampled maximum and containing the
refined true maximum; every method and criterion; degree 1, closed curves, 3-D, tiny eps, big and small
coordinates; bad input."""
from __future__ import annotations

import math
import pickle
from fractions import Fraction

import mpmath
import pytest
from flint import fmpq

from certify import InvalidCurveError, RationalBezier, flatten
from certify.flattening import CRITERIA, METHODS, Flattening

from flatten_reference import check, check_flattening, curve_data, point

CUBIC = RationalBezier([[0, 0], [1, 2], [3, 1], [4, 0]], weights=[1, 2, 3, "1/2"])
QUAD = RationalBezier([[0, 0], [1, 2], [3, 0]], weights=[1, "1/3", 2])
QUARTIC = RationalBezier([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0]], weights=[1, 2, "1/2", 3, 1])
POLY_CUBIC = RationalBezier([[0, 0], [1, 3], [3, -1], [4, 1]])
SPACE = RationalBezier([[0, 0, 0], [1, 2, 1], [3, 1, -1], [4, 0, 2], [5, 1, 0]], weights=[1, 2, 1, 3, 1])
CLOSED = RationalBezier([[0, 0], [2, 3], [-2, 3], [0, 0]], weights=[1, 3, "1/2", 2])


def assert_certified(curve, flat: Flattening, samples: int = 16):
    """The facts the issue asks for, checked independently."""
    rep = check_flattening(curve, flat, samples)
    assert rep.vertices_exact, "vertices must be the exact curve points P(t_i)"
    assert not rep.violations, f"pieces {rep.violations} leave the eps-neighbourhood of their segment"
    lo, hi = flat.error_bounds
    assert hi <= flat.eps
    eps2 = Fraction(int(flat.eps.p), int(flat.eps.q)) ** 2
    assert rep.sampled_max2 <= eps2
    assert rep.sampled_max2 <= Fraction(int(hi.p), int(hi.q)) ** 2, "the error ball must reach the sampled max"
    lo_m = mpmath.mpf(int(lo.p)) / int(lo.q)
    hi_m = mpmath.mpf(int(hi.p)) / int(hi.q)
    tol = mpmath.mpf(10) ** -15 * hi_m
    assert lo_m <= rep.true_max + tol, "the error ball's lower end must not exceed the true maximum"
    assert rep.true_max <= hi_m + tol
    return rep


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("curve", [CUBIC, QUAD, QUARTIC, POLY_CUBIC], ids=["cubic", "quad", "quartic", "poly3"])
def test_methods_with_default_criterion(curve, method):
    f = flatten(curve, "1/200" if method != "uniform" else "1/50", method=method)
    assert_certified(curve, f)
    assert f.method == method and f.criterion == "best"
    assert f.segments == len(f.params) - 1 == len(f.points) - 1 >= 2


def _applicable(curve) -> list:
    n = curve.degree
    out = ["lane_riesenfeld", "wang_xu", "general_n", "optimal", "best", "true"]
    if curve.is_polynomial:
        out.append("eq7")
    out += {2: ["eq12", "zhang_wang"], 3: ["eq13", "eq14", "eq15", "eq16", "zhang_wang"],
            4: ["eq17", "eq18", "zhang_wang"]}.get(n, [])
    return out


CRITERION_CASES = [(c, k) for c, name in ((QUAD, "quad"), (CUBIC, "cubic"), (QUARTIC, "quartic"),
                                         (POLY_CUBIC, "poly3")) for k in _applicable(c)]


@pytest.mark.parametrize("curve,criterion", CRITERION_CASES,
                         ids=[f"{c.degree}{'p' if c.is_polynomial else 'r'}-{k}" for c, k in CRITERION_CASES])
def test_every_criterion_greedy(curve, criterion):
    f = flatten(curve, "1/50", criterion=criterion)
    assert_certified(curve, f, samples=12)


def test_every_criterion_name_is_covered():
    covered = {k for _, k in CRITERION_CASES}
    assert covered == set(CRITERIA)


@pytest.mark.parametrize("criterion", ["lane_riesenfeld", "eq13", "zhang_wang", "true"])
@pytest.mark.parametrize("method", ["adaptive", "uniform"])
def test_criteria_with_other_methods(method, criterion):
    f = flatten(CUBIC, "1/50", method=method, criterion=criterion)
    assert_certified(CUBIC, f, samples=12)


def test_tighter_criteria_never_need_more_segments():
    """Greedy with the true deviation is the floor; best is at most a few percent above it and at or below
    the closed forms of the paper, which are at or below Lane-Riesenfeld."""
    segs = {k: flatten(QUARTIC, "1/1000", criterion=k).segments for k in ("true", "best", "zhang_wang", "lane_riesenfeld")}
    assert segs["true"] <= segs["best"] <= segs["zhang_wang"] <= segs["lane_riesenfeld"]
    assert segs["best"] <= 1.05 * segs["true"]
    assert segs["lane_riesenfeld"] > 1.05 * segs["best"]
    adaptive = flatten(QUARTIC, "1/1000", method="adaptive").segments
    assert adaptive > segs["best"]


def test_degree_one_is_one_segment_with_error_zero():
    for w in (None, [1, 7]):
        line = RationalBezier([[0, 0], [3, 1]], w)
        for method in METHODS:
            for criterion in ("best", "eq12", "true"):
                f = flatten(line, "1e-9", method=method, criterion=criterion)
                assert f.segments == 1 and f.error_bounds == (0, 0)
                assert f.points == ((fmpq(0), fmpq(0)), (fmpq(3), fmpq(1)))
    line3 = RationalBezier([[0, 0, 0], [1, 2, 3]])
    assert flatten(line3, 1).segments == 1


@pytest.mark.parametrize("method", METHODS)
def test_closed_curve(method):
    f = flatten(CLOSED, "1/100" if method != "uniform" else "1/20", method=method)
    assert_certified(CLOSED, f)
    assert f.points[0] == f.points[-1] and f.segments >= 3


def test_closed_curve_that_is_a_point():
    dot = RationalBezier([[1, 1], [1, 1], [1, 1]], weights=[1, 5, 1])
    for method in METHODS:
        for criterion in ("best", "lane_riesenfeld", "true"):
            f = flatten(dot, "1e-6", method=method, criterion=criterion)
            assert f.segments == 1 and f.error_bounds[1] == 0


def test_small_closed_curve_within_eps_of_its_start_is_one_point_segment():
    tiny = RationalBezier([[0, 0], [1, 1], [-1, 1], [0, 0]])
    f = flatten(tiny, 2)
    assert f.segments == 1 and f.points[0] == f.points[1]
    assert_certified(tiny, f)


@pytest.mark.parametrize("method,criterion", [("greedy", "best"), ("greedy", "true"), ("greedy", "general_n"),
                                              ("adaptive", "best"), ("adaptive", "true"), ("uniform", "best")])
def test_space_curve(method, criterion):
    f = flatten(SPACE, "1/100" if method != "uniform" else "1/20", method=method, criterion=criterion)
    assert_certified(SPACE, f, samples=12)
    assert f.dimension == 3 and f.to_numpy().shape == (f.segments + 1, 3)


def test_backtracking_collinear_curve_needs_the_overshoot():
    """All control points on a line, the curve runs out to x = 9/5 and back to 1: the height is 0 but the
    segment [P0, P2] misses the turn, so the projection test (overshoot) must split it."""
    c = RationalBezier([[0, 0], [3, 0], [1, 0]])
    for criterion in ("best", "lane_riesenfeld", "true"):
        f = flatten(c, "1/1000", criterion=criterion)
        assert f.segments >= 2
        assert_certified(c, f)
        assert max(float(p[0]) for p in f.points) > 9 / 5 - 1e-3


def _short_arc(curve, a, b):
    return curve.restrict(a, b)


def test_tiny_eps_relative_to_the_size():
    """eps = 1e-12 of the size, on an arc that turns by ~1e-8 rad (a few dozen segments)."""
    arc = _short_arc(CUBIC, fmpq(1, 4), fmpq(1, 4) + fmpq(1, 2 ** 26))
    pts = [tuple(float(x) for x in p) for p in arc.points]
    size = max(math.dist(pts[0], p) for p in pts)
    eps = fmpq(size.as_integer_ratio()[0], size.as_integer_ratio()[1]) * fmpq(1, 10 ** 12)
    for method in ("greedy", "adaptive"):
        f = flatten(arc, eps, method=method)
        assert 3 <= f.segments <= 400
        assert_certified(arc, f, samples=6)
    assert f.stats["prec"] >= 80


@pytest.mark.parametrize("scale,offset", [(10 ** 6, 10 ** 6), (fmpq(1, 10 ** 6), 10 ** 6), (fmpq(1, 10 ** 6), 0)])
def test_coordinates_near_1e6_and_1e_minus_6(scale, offset):
    pts = [[x * scale + offset, y * scale - offset] for x, y in ([0, 0], [1, 2], [3, 1], [4, 0])]
    c = RationalBezier(pts, weights=[1, 2, 3, "1/2"])
    f = flatten(c, fmpq(1, 300) * scale)
    assert_certified(c, f, samples=12)
    ref = flatten(CUBIC, "1/300")
    assert abs(f.segments - ref.segments) <= 1  # the same shape, scaled


def test_extreme_weights():
    c = RationalBezier([[0, 0], [1, 3], [2, -1], [3, 4], [4, 0], [5, 2], [6, 0]], weights=[1, "0.01", 100, 1, "0.5", 20, 1])
    for method in ("greedy", "adaptive"):
        f = flatten(c, "1/20", method=method)
        assert_certified(c, f, samples=8)


def test_uniform_reports_the_apriori_count():
    f = flatten(POLY_CUBIC, "1/200", method="uniform")
    n = 3
    m = max(math.dist((0, 0), (a - 2 * b + c, d - 2 * e + g)) for (a, d), (b, e), (c, g) in
            zip([(0, 0), (1, 3)], [(1, 3), (3, -1)], [(3, -1), (4, 1)]))
    assert f.stats["apriori_formula"] == "wang"
    assert f.stats["apriori_count"] == math.ceil(math.sqrt(n * (n - 1) / 8 * m / 5e-3)) == f.segments
    assert f.stats["apriori_failures"] == 0
    assert all(t == fmpq(i, f.segments) for i, t in enumerate(f.params))
    g = flatten(QUAD, "1/200", method="uniform")
    assert g.stats["apriori_formula"] == "zheng_sederberg" and g.stats["apriori_failures"] == 0
    h = flatten(QUARTIC, "1/50", method="uniform")
    assert h.stats["apriori_formula"] == "standard_form" and h.stats["apriori_failures"] == 0
    assert_certified(QUARTIC, h, samples=8)


def test_flattening_object():
    f = flatten(CUBIC, "1/300")
    assert isinstance(f.error.upper(), type(f.error)) and f.error.upper() <= f.eps
    g = pickle.loads(pickle.dumps(f))
    assert g.params == f.params and g.points == f.points and g.error_bounds == f.error_bounds
    d = f.to_dict()
    assert list(d) == ["eps", "method", "criterion", "segments", "params", "points", "error", "stats"]
    assert d["eps"] == "1/300" and d["segments"] == f.segments and d["params"][0] == "0" and d["params"][-1] == "1"
    assert Fraction(d["error"][0]) <= Fraction(d["error"][1]) <= Fraction(1, 300)
    assert all(isinstance(x, str) for p in d["points"] for x in p)
    assert Fraction(d["points"][1][0]) == Fraction(int(f.points[1][0].p), int(f.points[1][0].q))
    arr = f.to_numpy()
    assert arr.shape == (f.segments + 1, 2) and abs(arr[-1][0] - 4) < 1e-15
    assert "segments" in repr(f) and "1/300" in repr(f)


@pytest.mark.parametrize("eps", [0, -1, "0", float("nan"), "nan", "abc", None, [1e-3], float("inf")])
def test_bad_eps(eps):
    with pytest.raises(InvalidCurveError):
        flatten(CUBIC, eps)


@pytest.mark.parametrize("curve,criterion", [(QUAD, "eq13"), (CUBIC, "eq12"), (CUBIC, "eq17"), (CUBIC, "eq7"),
                                             (SPACE, "eq16"), (RationalBezier([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0], [5, 2]]), "zhang_wang"),
                                             (CUBIC, "nope"), (CUBIC, 3)])
def test_inapplicable_criterion_is_an_error_up_front(curve, criterion):
    with pytest.raises(InvalidCurveError):
        flatten(curve, "1e-3", criterion=criterion)


def test_bad_method_and_curve():
    with pytest.raises(InvalidCurveError):
        flatten(CUBIC, "1e-3", method="fast")
    with pytest.raises(InvalidCurveError):
        flatten([[0, 0], [1, 1]], "1e-3")


def test_the_checker_catches_a_wrong_polyline():
    """Tests that can fail: a polyline with a vertex dropped, a vertex moved off the curve, and a flattening
    at a larger eps are all caught by the independent check."""
    f = flatten(CUBIC, "1/200")
    params, points = list(f.params), list(f.points)
    drop = check(CUBIC, params[:3] + params[4:], points[:3] + points[4:], f.eps)
    assert drop.violations
    moved = list(points)
    moved[2] = (moved[2][0] + fmpq(1, 10 ** 9), moved[2][1])
    assert not check(CUBIC, params, moved, f.eps).vertices_exact
    coarse = flatten(CUBIC, "1/50")
    assert check(CUBIC, coarse.params, coarse.points, f.eps).violations


def test_reference_point_agrees_with_the_curve():
    pts, ws = curve_data(CUBIC)
    for t in (Fraction(0), Fraction(1, 3), Fraction(1)):
        assert point(pts, ws, t) == tuple(Fraction(int(x.p), int(x.q)) for x in CUBIC.evaluate(fmpq(t.numerator, t.denominator)))


def test_without_numpy_the_error_ball_uses_python_estimates(monkeypatch):
    import sys

    with_numpy = flatten(CUBIC, "1/2000")
    assert with_numpy.segments > 24  # the numpy path is used for this many pieces
    error = sys.modules["certify.flattening.error"]
    monkeypatch.setattr(error, "vectorised", None)  # as when `import numpy` failed at import time
    without = flatten(CUBIC, "1/2000")
    assert without.params == with_numpy.params
    assert_certified(CUBIC, without, samples=8)
