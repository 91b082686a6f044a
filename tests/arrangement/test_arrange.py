"""certify.arrange: completeness against independent exact computations, self-intersections (loops, cusps),
joins, the broad phase, pickling, a process pool."""
from __future__ import annotations

import pickle
import random
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction
from math import comb

import pytest
from flint import arb, ctx, fmpq, fmpq_poly
from hypothesis import given, settings
from hypothesis import strategies as st

from certify import Arrangement, InvalidCurveError, RationalBezier, arrange
from certify.arrangement.broad import brute_pairs, control_box, sweep_pairs
from certify.arrangement.monotone import open_half_plane
from certify.oracle import intersect as oracle_intersect

TOL = 2.0 ** -40


def _q(x) -> fmpq:
    f = Fraction(x)
    return fmpq(f.numerator, f.denominator)


def random_curve(rng: random.Random, side: int = 8) -> RationalBezier:
    deg = rng.choice((1, 2, 3))
    while True:
        pts = [[rng.randint(0, side), rng.randint(0, side)] for _ in range(deg + 1)]
        if len({tuple(p) for p in pts}) > 1:
            break
    weights = None
    if deg >= 2 and rng.random() < 0.4:
        weights = [1] + [Fraction(rng.randint(1, 12), 4) for _ in range(deg - 1)] + [rng.choice((1, 2))]
    return RationalBezier(pts, weights)


def _overlapping(box: arb, ball: arb) -> bool:
    return bool(box.overlaps(ball))


def _records(result, a, b):
    return [x for x in result.intersections if (x.a, x.b) == (a, b)]


# ------------------------------------------------------------------------------------------------
# completeness: every pair against the exact oracle
# ------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("seed", range(6))
def test_every_oracle_point_is_found(seed):
    rng = random.Random(1000 + seed)
    curves = [random_curve(rng) for _ in range(5)]
    res = arrange(curves)
    assert res.complete
    for i in range(len(curves)):
        for j in range(i + 1, len(curves)):
            o = oracle_intersect(curves[i], curves[j])
            assert o.complete
            recs = _records(res, i, j)
            ovs = [v for v in res.overlaps if (v.a, v.b) == (i, j)]
            for p in o.points:
                tb, sb = p.ball(200)
                on_overlap = any(v.t_lo.lower() <= tb.upper() and tb.lower() <= v.t_hi.upper() for v in ovs)
                hit = [x for x in recs if _overlapping(x.t, tb) and _overlapping(x.s, sb)]
                assert hit or on_overlap, (seed, i, j, p)
            # no invented crossing: every unique box of the pair holds an exact solution
            for x in recs:
                if x.status == "unique":
                    assert any(_overlapping(x.t, p.ball(200)[0]) and _overlapping(x.s, p.ball(200)[1])
                               for p in o.points), (seed, i, j, x)
            assert len(ovs) == len(o.overlaps)


def test_pairs_without_common_box_are_not_intersected():
    rng = random.Random(7)
    curves = []
    for k in range(40):  # scattered small curves: few boxes meet
        cx, cy = 10 * (k % 8), 10 * (k // 8)
        c = random_curve(rng, side=3)
        curves.append(RationalBezier([[p[0] + cx, p[1] + cy] for p in c.points], c.weights))
    res = arrange(curves)
    assert res.stats["candidate_pairs"] == 0
    assert res.stats["all_pairs"] == 40 * 39 // 2
    assert all(x.a == x.b for x in res.intersections)


# ------------------------------------------------------------------------------------------------
# self-intersections
# ------------------------------------------------------------------------------------------------

def _monomial(c: RationalBezier, k: int) -> list[fmpq]:
    """Coefficients a0..a3 of coordinate k of a polynomial cubic."""
    p = fmpq_poly([])
    for i, pt in enumerate(c.points):
        p += fmpq_poly([comb(3, i)]) * fmpq_poly([0, 1]) ** i * fmpq_poly([1, -1]) ** (3 - i) * pt[k]
    return [p[i] for i in range(4)]


def cubic_double_point(c: RationalBezier):
    """The double point of a polynomial cubic, independently of certify.arrange: with x(t) - x(s) =
    (t - s)(a3 (sigma^2 - pi) + a2 sigma + a1) (sigma = t + s, pi = t s) and the same for y, a double point
    solves a 2x2 linear system in (sigma^2 - pi, sigma); t, s are the roots of z^2 - sigma z + pi.
    Returns None (no real double point with t != s), "cusp" (t = s: a cusp) or (t, s) balls, t < s."""
    a0, a1, a2, a3 = _monomial(c, 0)
    b0, b1, b2, b3 = _monomial(c, 1)
    det = a3 * b2 - a2 * b3
    if det == 0:
        return None
    u = (-a1 * b2 + a2 * b1) / det
    sigma = (-a3 * b1 + a1 * b3) / det
    pi = sigma * sigma - u
    disc = sigma * sigma - 4 * pi
    if disc < 0:
        return None
    if disc == 0:
        return "cusp", sigma / 2
    with ctx.workprec(300):
        r = arb(disc).sqrt()
        t, s = (arb(sigma) - r) / 2, (arb(sigma) + r) / 2
    return t, s


def test_loop_double_point_exact():
    c = RationalBezier([[0, 0], [3, 3], [-1, 3], [2, 0]])  # symmetric loop: s = 1 - t, x(t) = 1
    t, s = cubic_double_point(c)
    res = arrange([c])
    selfs = res.self_intersections
    assert len(selfs) == 1 and selfs[0].status == "unique"
    x = selfs[0]
    assert x.t.overlaps(t) and x.s.overlaps(s) and x.t.upper() < x.s.lower()
    # unique boxes are as tight as tol asks (intersect keeps a float-proved box when <= tol / 16 wide)
    assert 2 * x.t.rad() <= 2.0 ** -44 and 2 * x.s.rad() <= 2.0 ** -44
    tight = arrange([c], tol=2.0 ** -70).self_intersections[0]
    assert tight.status == "unique" and tight.t.overlaps(t) and tight.s.overlaps(s)
    assert tight.t.rad() < 1e-20 and tight.s.rad() < 1e-20
    # the double point is (1, 9/7): inside the point enclosure
    with ctx.workprec(300):
        assert x.point[0].contains(arb(1)) and x.point[1].overlaps(arb(9) / 7)


@pytest.mark.parametrize("seed", range(40))
def test_random_cubic_self_intersections_match_formula(seed):
    rng = random.Random(seed)
    pts = [[rng.randint(-6, 6), rng.randint(-6, 6)] for _ in range(4)]
    c = RationalBezier(pts)
    try:
        truth = cubic_double_point(c)
    except ZeroDivisionError:
        return
    res = arrange([c])
    selfs = res.self_intersections
    inside = truth is not None and truth[0] != "cusp" and truth[0].lower() > 0 and truth[1].upper() < 1
    if inside:
        t, s = truth
        assert any(x.t.overlaps(t) and x.s.overlaps(s) for x in selfs), (pts, truth, selfs)
        assert all(x.status == "unique" for x in selfs)
        assert len(selfs) == 1
    elif truth is not None and truth[0] == "cusp" and 0 < truth[1] < 1:
        assert any(x.status == "cluster" and x.t.contains(arb(truth[1])) for x in selfs)
    elif truth is None or (truth[0] != "cusp" and (truth[0].upper() < 0 or truth[1].lower() > 1
                                                     or truth[1].upper() < 0 or truth[0].lower() > 1)):
        assert selfs == [], (pts, truth, selfs)


def test_cusp_cubic_is_one_narrow_cluster():
    c = RationalBezier([[0, 0], [1, 1], [0, 1], [1, 0]])  # x' = 3(1-2t)^2, y' = 3(1-2t): cusp at t = 1/2
    res = arrange([c])
    (x,) = res.self_intersections
    assert x.status == "cluster" and x.a == x.b == 0
    assert x.t.contains(arb(0.5)) and x.s.contains(arb(0.5))
    assert 2 * float(x.t.rad()) <= TOL
    assert x.point[0].contains(arb(0.5)) and x.point[1].contains(arb(0.75))


def _bernstein_points(xs: fmpq_poly, ys: fmpq_poly, n: int) -> list:
    """Control points of the polynomial curve (xs(t), ys(t)) of degree <= n."""
    pts = []
    for k in range(n + 1):
        row = []
        for p in (xs, ys):
            # b_k = sum_{i<=k} C(k,i)/C(n,i) a_i
            row.append(sum((fmpq(comb(k, i), comb(n, i)) * p[i] for i in range(k + 1)), fmpq(0)))
        pts.append(row)
    return pts


def test_irrational_cusp_is_a_cluster_around_it():
    # x' = t^2 - 1/2, y' = t (t^2 - 1/2): a cusp at t = 1/sqrt(2), an irrational parameter
    q = fmpq_poly([fmpq(-1, 2), 0, 1])
    x = q.integral()
    y = (q * fmpq_poly([0, 1])).integral()
    c = RationalBezier(_bernstein_points(x, y, 4))
    res = arrange([c])
    clusters = [r for r in res.self_intersections if r.status == "cluster"]
    root = arb(2).sqrt() / 2
    assert any(r.t.contains(root) and r.s.contains(root) for r in clusters)
    assert all(2 * float(r.t.rad()) <= TOL for r in clusters)


def test_closed_one_segment_contour():
    c = RationalBezier([[0, 0], [3, 2], [3, -2], [0, 0]])  # a teardrop: a(0) = a(1)
    plain = arrange([c])
    closed = arrange([c], contours=[([0], True)])
    for res, join in ((plain, False), (closed, True)):
        (x,) = res.intersections
        assert (x.a, x.b, x.join, x.status) == (0, 0, join, "unique")
        assert x.t == arb(0) and x.s == arb(1)


# ------------------------------------------------------------------------------------------------
# joins
# ------------------------------------------------------------------------------------------------

def test_joins_of_a_closed_smooth_contour_are_proved():
    # a rounded shape: four cubics with G1 joins (tangent-continuous), the closing one included
    k = fmpq(55, 100)
    segs = [
        RationalBezier([[1, 0], [1, k], [k, 1], [0, 1]]),
        RationalBezier([[0, 1], [-k, 1], [-1, k], [-1, 0]]),
        RationalBezier([[-1, 0], [-1, -k], [-k, -1], [0, -1]]),
        RationalBezier([[0, -1], [k, -1], [1, -k], [1, 0]]),
    ]
    res = arrange(segs, contours=[([0, 1, 2, 3], True)])
    assert res.complete
    joins = res.joins
    assert len(joins) == 4 and all(j.status == "unique" for j in joins)
    assert {(j.a, j.b) for j in joins} == {(0, 1), (1, 2), (2, 3), (0, 3)}
    for j in joins:
        ta, sb = (0, 1) if (j.a, j.b) == (0, 3) else (1, 0)
        assert j.t == arb(ta) and j.s == arb(sb)
    assert res.crossings == []
    # without the contour the same points are ordinary touchings (intersect cannot isolate them)
    plain = arrange(segs)
    assert len(plain.intersections) == 4 and not plain.joins


def test_figure_eight_contour_has_a_crossing_besides_its_joins():
    segs = [RationalBezier([[0, 0], [2, 3], [4, -3], [6, 0]]), RationalBezier([[6, 0], [4, 3], [2, -3], [0, 0]])]
    res = arrange(segs, contours=[([0, 1], True)])
    assert len(res.joins) == 2 and all(j.status == "unique" for j in res.joins)
    assert res.crossings and all(not x.join for x in res.crossings)
    o = oracle_intersect(segs[0], segs[1])
    interior = [p for p in o.points if 0 < float(p.t) < 1]
    assert len(res.crossings) == len(interior)


def test_a_join_that_turns_back_is_left_as_a_cluster():
    a = RationalBezier([[0, 0], [1, 0]])
    b = RationalBezier([[1, 0], [0, 0], [0, 1]])  # b'(0) = -2 a'(1): the contour reverses, tangentially
    res = arrange([a, b], contours=[[0, 1]])
    (j,) = res.joins
    assert j.status == "cluster" and j.t.contains(1) and j.s.contains(0)
    assert res.crossings == []


def test_join_needs_exactly_equal_points():
    a = RationalBezier([[0, 0], [1, 0]])
    b = RationalBezier([["1.0000000001", 0], [2, 1]])
    res = arrange([a, b], contours=[[0, 1]])
    assert res.joins == [] and res.stats["joins_not_exact"] == 1


# ------------------------------------------------------------------------------------------------
# the broad phase and the half-plane test
# ------------------------------------------------------------------------------------------------

coord = st.integers(-4, 4)
box = st.tuples(coord, coord, st.integers(0, 3), st.integers(0, 3)).map(
    lambda b: (float(b[0]), float(b[1]), float(b[0] + b[2]), float(b[1] + b[3])))


@settings(max_examples=200, deadline=None)
@given(st.lists(box, max_size=25))
def test_sweep_finds_every_meeting_pair_including_touching(boxes):

    assert sweep_pairs(boxes) == brute_pairs(boxes) == sweep_pairs(boxes, chunk=3)


@settings(max_examples=100, deadline=None)
@given(st.lists(box, max_size=25))
def test_strtree_agrees(boxes):
    pytest.importorskip("shapely")
    from certify.arrangement.broad import strtree_pairs

    assert strtree_pairs(boxes) == brute_pairs(boxes)


point = st.tuples(st.integers(-20, 20), st.integers(-20, 20))


@settings(max_examples=60, deadline=None)
@given(st.lists(point, min_size=2, max_size=4, unique=True), st.lists(point, min_size=2, max_size=4, unique=True),
       st.integers(0, 6))
def test_broad_phase_never_drops_an_intersecting_pair(pa, pb, shift):
    a = RationalBezier([list(p) for p in pa])
    b = RationalBezier([[p[0] + shift, p[1]] for p in pb])
    o = oracle_intersect(a, b)
    if o.points or o.overlaps:
        assert sweep_pairs([control_box(a), control_box(b)]) == [(0, 1)]


def test_control_box_contains_the_curve():
    rng = random.Random(3)
    for _ in range(20):
        c = random_curve(rng)
        c = RationalBezier([[fmpq(p[0]) / 3, fmpq(p[1]) / 7] for p in c.points], c.weights)
        x0, y0, x1, y1 = control_box(c)
        for k in range(11):
            p = c.evaluate(fmpq(k, 10))
            assert _q(x0) <= p[0] <= _q(x1) and _q(y0) <= p[1] <= _q(y1)


vec = st.tuples(st.integers(-3, 3), st.integers(-3, 3)).map(lambda v: (fmpq(v[0]), fmpq(v[1])))


def _half_plane_reference(vs):
    """Definition: some direction d (tried exhaustively over a fine set) has d.v > 0 for every nonzero v."""
    vs = [v for v in vs if v != (0, 0)]
    if not vs:
        return False
    from math import cos, pi, sin

    for k in range(720):
        d = (cos(2 * pi * k / 720), sin(2 * pi * k / 720))
        if all(d[0] * float(v[0]) + d[1] * float(v[1]) > 1e-12 for v in vs):
            return True
    return False


@settings(max_examples=300, deadline=None)
@given(st.lists(vec, max_size=6))
def test_open_half_plane(vs):
    assert open_half_plane(vs) == _half_plane_reference(vs)


# ------------------------------------------------------------------------------------------------
# API: errors, pickling, executors
# ------------------------------------------------------------------------------------------------

def test_bad_input():
    with pytest.raises(InvalidCurveError):
        arrange("curves")
    with pytest.raises(InvalidCurveError):
        arrange([RationalBezier([[0, 0], [1, 1]]), RationalBezier([[0, 0, 0], [1, 1, 1]])])
    with pytest.raises(InvalidCurveError):
        arrange([RationalBezier([[0, 0], [1, 1]])], tol=2)
    with pytest.raises(InvalidCurveError):
        arrange([RationalBezier([[0, 0], [1, 1]])], contours=[[0, 5]])
    with pytest.raises(InvalidCurveError):
        arrange([RationalBezier([[0, 0], [1, 1]])], broad_phase="nope")
    assert len(arrange([])) == 0


def _sample_set():
    rng = random.Random(99)
    return [random_curve(rng) for _ in range(12)]


def test_pickles_and_to_dict():
    res = arrange(_sample_set())
    back = pickle.loads(pickle.dumps(res))
    assert isinstance(back, Arrangement)
    assert back.to_dict()["intersections"] == res.to_dict()["intersections"]
    assert back.to_dict()["overlaps"] == res.to_dict()["overlaps"]
    x = res.intersections[0]
    y = pickle.loads(pickle.dumps(x))
    assert y.t.mid() == x.t.mid() and y.t.rad() == x.t.rad() and y == y


def test_process_pool_gives_the_sequential_answer():
    curves = _sample_set()
    seq = arrange(curves)
    with ProcessPoolExecutor(2) as ex:
        par = arrange(curves, executor=ex)
    d0, d1 = seq.to_dict(), par.to_dict()
    assert d0["intersections"] == d1["intersections"] and d0["overlaps"] == d1["overlaps"]
    assert d0["curves"] == d1["curves"] and d0["complete"] == d1["complete"]
    assert par.stats["executor"] == "ProcessPoolExecutor" and par.stats["batches"] >= 1


def test_broad_phases_agree():
    curves = _sample_set()
    ref = arrange(curves, broad_phase="all").to_dict()
    for name in ("sweep", "strtree"):
        if name == "strtree":
            pytest.importorskip("shapely")
        got = arrange(curves, broad_phase=name).to_dict()
        assert got["intersections"] == ref["intersections"]


def test_explicit_join_pairs_and_labels():
    segs = [RationalBezier([[0, 0], [2, 0]]), RationalBezier([[2, 0], [1, 2]]), RationalBezier([[1, 2], [0, 0]])]
    by_pairs = arrange(segs, joins=[(0, 1), (1, 2), (2, 0)], labels=[(7, 0), (7, 1), (7, 2)])
    by_contour = arrange(segs, contours=[([0, 1, 2], True)])
    assert by_pairs.to_dict()["intersections"] == by_contour.to_dict()["intersections"]
    assert len(by_pairs.joins) == 3 and by_pairs.crossings == []
    assert [c["path"] for c in by_pairs.to_dict()["curves"]] == [7, 7, 7]
    with pytest.raises(InvalidCurveError):
        arrange(segs, joins=[(0, 1, 2)])


class _Item:
    def __init__(self, curve, path, segment):
        self.curve, self.path, self.segment = curve, path, segment


class _Drawing:
    """The shape of certify.io's Drawing: items with .curve/.path/.segment, .curves, .joins()."""

    def __init__(self, items, joins):
        self.items, self._joins = items, joins

    @property
    def curves(self):
        return [it.curve for it in self.items]

    def joins(self):
        return self._joins


def test_a_drawing_brings_its_joins_and_labels():
    segs = [RationalBezier([[0, 0], [2, 0]]), RationalBezier([[2, 0], [1, 2]]), RationalBezier([[1, 2], [0, 0]]),
            RationalBezier([[1, -1], [1, 3]])]
    d = _Drawing([_Item(c, 0 if k < 3 else 1, k if k < 3 else 0) for k, c in enumerate(segs)],
                 [(0, 1), (1, 2), (2, 0)])
    res = arrange(d)
    assert [(c["path"], c["segment"]) for c in res.to_dict()["curves"]] == [(0, 0), (0, 1), (0, 2), (1, 0)]
    assert len(res.joins) == 3
    # the line x = 1 crosses the base and passes through the apex (1, 2), the end of 1 and the start of 2
    assert sorted((x.a, x.b) for x in res.crossings) == [(0, 3), (1, 3), (2, 3)]


small_point = st.tuples(st.integers(-4, 4), st.integers(-4, 4))


@settings(max_examples=300, deadline=None)
@given(st.lists(small_point, min_size=1, max_size=4), st.lists(small_point, min_size=1, max_size=4))
def test_hulls_disjoint_matches_shapely(pa, pb):
    shapely = pytest.importorskip("shapely")
    from shapely.geometry import MultiPoint

    from certify.arrangement.broad import hulls_disjoint

    qa = [(fmpq(x), fmpq(y)) for x, y in pa]
    qb = [(fmpq(x), fmpq(y)) for x, y in pb]
    expect = MultiPoint(pa).convex_hull.disjoint(MultiPoint(pb).convex_hull)  # closed sets: touching meets
    assert hulls_disjoint(qa, qb) == expect


@settings(max_examples=300, deadline=None)
@given(st.integers(-10 ** 40, 10 ** 40), st.integers(1, 10 ** 40))
def test_control_box_rounds_outward_tightly(p, q):
    import math

    from certify.arrangement.broad import control_box

    r = fmpq(p, q)
    f = Fraction(p, q)
    lo, _, hi, _ = control_box(RationalBezier([(r, 0), (r, 1)]))
    assert Fraction(lo) <= f <= Fraction(hi)
    assert Fraction(lo) == f or Fraction(math.nextafter(lo, math.inf)) > f  # the largest float below
    assert Fraction(hi) == f or Fraction(math.nextafter(hi, -math.inf)) < f
