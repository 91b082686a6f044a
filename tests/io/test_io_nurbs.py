"""from_nurbs: exact Boehm insertion into rational Bezier pieces, checked against an independent exact de Boor
evaluation (in Fractions) at rational parameters, a rational-weight conic, geomdl, and validation;
from_bezier for bezier.Curve."""
from __future__ import annotations

import random
from fractions import Fraction

import pytest
from flint import fmpq

from certify import InvalidCurveError, RationalBezier
from certify.io import from_bezier, from_nurbs


def de_boor(p, knots, points, weights, u, span):
    """The NURBS point at u, exactly: de Boor's algorithm on homogeneous points, in Fractions, with the
    polynomial piece of the knot span ``span`` = (u_k, u_{k+1}) (its closed ends included: at a knot of
    multiplicity p + 1 the curve may jump, and each piece has its own limit)."""
    k = max(i for i in range(p, len(knots) - 1 - p) if (knots[i], knots[i + 1]) == span)
    d = [tuple(Fraction(w) * Fraction(c) for c in pt) + (Fraction(w),)
         for pt, w in zip(points[k - p:k + 1], weights[k - p:k + 1])]
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = j + k - p
            a = (u - knots[i]) / (knots[i + p + 1 - r] - knots[i])
            d[j] = tuple((1 - a) * x + a * y for x, y in zip(d[j - 1], d[j]))
    return tuple(c / d[p][-1] for c in d[p][:-1])


def _f(q):
    return Fraction(int(q.p), int(q.q))


def _check(p, knots, points, weights):
    d = from_nurbs(p, knots, points, weights)
    assert all(x.curve.degree == p for x in d)
    spans = [x.span for x in d]
    lo, hi = Fraction(knots[p]), Fraction(knots[len(knots) - 1 - p])
    assert _f(spans[0][0]) == lo and _f(spans[-1][1]) == hi
    assert all(a[1] == b[0] for a, b in zip(spans, spans[1:]))
    for x in d:
        a, b = _f(x.span[0]), _f(x.span[1])
        for t in (Fraction(0), Fraction(1, 3), Fraction(1, 2), Fraction(5, 7), Fraction(1)):
            got = tuple(_f(c) for c in x.curve.evaluate(fmpq(t.numerator, t.denominator)))
            assert got == de_boor(p, [Fraction(k) for k in knots], points, weights, a + t * (b - a), (a, b))
    return d


def test_random_nurbs_against_de_boor():
    rng = random.Random(10)
    for trial in range(60):
        p = rng.randint(1, 4)
        n = rng.randint(p, p + 5)  # n + 1 control points
        dim = rng.choice((2, 3))
        points = [[Fraction(rng.randint(-20, 20), rng.randint(1, 5)) for _ in range(dim)] for _ in range(n + 1)]
        weights = [Fraction(rng.randint(1, 30), rng.randint(1, 10)) for _ in range(n + 1)]
        inner = sorted(Fraction(rng.randint(1, 9), 10) for _ in range(n - p))
        if inner and rng.random() < 0.4:  # repeated interior knots
            inner[rng.randrange(len(inner))] = inner[0]
            inner.sort()
        if rng.random() < 0.5:
            knots = [Fraction(0)] * (p + 1) + inner + [Fraction(1)] * (p + 1)  # clamped
        else:  # unclamped (uniform ends)
            knots = [Fraction(-p + i, 1) / 10 for i in range(p + 1)] + inner + [1 + Fraction(i, 10) for i in range(p + 1)]
            knots = sorted(knots)
        if any(knots.count(k) > p + 1 for k in knots):
            continue
        _check(p, knots, points, weights)


def test_rational_conic_is_exact():
    # two quarter circles, C0 at u = 1/2, with the rational weights of certify's circular arcs
    pts = [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0]]
    ws = [Fraction(1, 2), Fraction(1, 2), 1, 1, 2]
    knots = [0, 0, 0, Fraction(1, 2), Fraction(1, 2), 1, 1, 1]
    d = _check(2, knots, pts, ws)
    assert len(d) == 2 and d.joins() == [(0, 1)]
    for x in d:
        for k in range(11):
            px, py = x.curve.evaluate(fmpq(k, 10))
            assert px * px + py * py == 1  # exactly on the unit circle


def test_bspline_and_numpy_inputs():
    np = pytest.importorskip("numpy")
    knots = np.array([0, 0, 0, 1, 2, 3, 3, 3], dtype=float)
    pts = np.array([[0, 0], [1, 2], [2, -1], [3, 3], [4, 0]], dtype=float)
    d = _check(2, knots.tolist(), pts.tolist(), [1] * 5)
    assert len(d) == 3 and from_nurbs(2, knots, pts).curves == d.curves
    assert all(x.curve.is_polynomial for x in d)


@pytest.mark.parametrize("args,message", [
    ((2, [0, 0, 0, 1, 1], [[0, 0], [1, 1], [2, 0]]), "needs 6 knots"),
    ((2, [0, 0, 1, 0, 1, 1], [[0, 0], [1, 1], [2, 0]]), "non-decreasing"),
    ((2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], [1, 0, 1]), "must be > 0"),
    ((2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], [1, -1, 1]), "must be > 0"),
    ((3, [0] * 4 + [1] * 3, [[0, 0], [1, 1], [2, 0]]), "needs 7 knots|at least 4"),
    ((1, [0, 1, 1, 1], [[0, 0], [1, 1]]), "empty|multiplicity"),
    ((2, [0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1], [[0, 0]] * 7), "multiplicity 4"),
    ((0, [0, 1], [[0, 0]]), "degree must be >= 1"),
    ((2, [0, 0, 0, 1, 1, float("nan")], [[0, 0], [1, 1], [2, 0]]), "finite"),
])
def test_validation(args, message):
    with pytest.raises(InvalidCurveError, match=message):
        from_nurbs(*args)


def test_geomdl_curves():
    geomdl = pytest.importorskip("geomdl")
    from geomdl import BSpline, NURBS

    c = NURBS.Curve()
    c.degree = 3
    c.ctrlptsw = [[0, 0, 1], [1.5, 3, 1.5], [2, -2, 0.5], [4.5, 1.5, 1.5], [5, 0, 1], [7, 2, 2]]
    c.knotvector = [0, 0, 0, 0, 0.25, 0.75, 1, 1, 1, 1]
    d = from_nurbs(c)
    assert len(d) == 3
    for x in d:
        a, b = float(x.span[0]), float(x.span[1])
        for t in (0.0, 0.3, 0.8, 1.0):
            ours = [float(v) for v in x.curve.evaluate(fmpq(*Fraction(t).as_integer_ratio()))]
            theirs = c.evaluate_single(a + t * (b - a))
            assert all(abs(u - v) < 1e-12 for u, v in zip(ours, theirs))
    s = BSpline.Curve()
    s.degree = 2
    s.ctrlpts = [[0, 0], [1, 2], [2, 0], [3, 1]]
    s.knotvector = [0, 0, 0, 0.5, 1, 1, 1]
    e = from_nurbs(s)
    assert len(e) == 2 and all(x.curve.is_polynomial for x in e)
    assert [float(v) for v in e[1].curve.points[-1]] == [3.0, 1.0]


def test_from_bezier():
    bezier = pytest.importorskip("bezier")
    np = pytest.importorskip("numpy")
    nodes = np.asfortranarray([[0.0, 0.1, 1.0, 2.0], [0.0, 1.0, -1.0, 0.5]])
    c = from_bezier(bezier.Curve(nodes, degree=3))
    assert c == RationalBezier([[0, 0], [0.1, 1], [1, -1], [2, 0.5]])
    assert c.points[1][0] == fmpq(*Fraction(0.1).as_integer_ratio())
    for s in (0.25, 0.5, 0.9):  # the same curve: evaluations agree with bezier's own
        ref = bezier.Curve(nodes, degree=3).evaluate(s).ravel()
        ours = [float(v) for v in c.evaluate(fmpq(*Fraction(s).as_integer_ratio()))]
        assert all(abs(a - b) < 1e-14 for a, b in zip(ours, ref))
    with pytest.raises(TypeError):
        from_bezier([[0, 0], [1, 1]])
