"""The fast path of the intersector (issue 9): the float filter's soundness, the C kernel against the numpy
version, the exact method, overlaps of curves that double back, high degrees, tol 2^-80 at tangencies,
huge coordinates, bad types, pickling and to_dict. Truth comes from constructions and the exact oracle
(certify.oracle), never from the fast path itself."""
from __future__ import annotations

import json
import pickle
import random

import pytest
from flint import arb, ctx, fmpq

from certify import InvalidCurveError, RationalBezier, intersect
from certify.intersection import floatsearch as F
from certify.oracle import intersect as oracle_intersect
from certify.intersection.floats import FloatCurve

from cli_runner import completed
from intersect_helpers import check_result, load_peer, random_curve, random_pairs, truth_from_oracle

TOL = 2.0 ** -40
needs_kernel = pytest.mark.skipif(F._kernel is None, reason="the C kernel is not built")


def Q(p, q=1):
    return fmpq(p, q)


def _contains(ball: arb, q) -> bool:
    with ctx.workprec(400):
        return bool(ball.contains(arb(fmpq(q))))


# -------------------------------------------------------------------------------------------------
# the float filter: its error bounds are needed, and kept
# -------------------------------------------------------------------------------------------------

# a T-junction: b starts exactly on the segment a (at t = 379/500) and leaves along a's normal. In floats
# b's first point lies on the far side of a's chord by a rounding error, so a strip test without the
# error terms drops the only pair at the first level.
TJ_A = RationalBezier([(Q(653160, 367853), Q(777821, 475951)), (Q(833821, 823985), Q(988231, 982388))])
TJ_T = Q(379, 500)


def _tj_b():
    P0, P1 = TJ_A.points
    X = TJ_A.evaluate(TJ_T)
    nx, ny = -(P1[1] - P0[1]), P1[0] - P0[0]
    return RationalBezier([X, (X[0] + nx, X[1] + ny)])


def test_float_filter_would_prune_a_true_intersection_without_its_error_bounds(monkeypatch):
    b = _tj_b()
    pd = F.pair_data(FloatCurve(TJ_A), FloatCurve(b), "best", "best", 2.0 ** -42, 42)
    # the filter as it is: the pair survives (a claim, or something left for the Arb search)
    out = F.search(pd, "numpy")
    assert out.claims or out.stubborn or out.leftovers
    # the same filter with every rounding-error term removed prunes it: a wrong "no intersection"
    monkeypatch.setattr(F, "U", 0.0)
    monkeypatch.setattr(F, "SAFE", 1.0)
    monkeypatch.setattr(F, "ETA", 0.0)
    naive = F.PairData(pd.n, pd.X, pd.Y, pd.W, (0.0, 0.0), (0.0, 0.0), (0.0, 0.0), (0.0, 0.0), pd.flat,
                       pd.thresholds, pd.bern, pd.leaf_w, pd.cap, [])
    wrong = F.search_numpy(naive)
    assert not (wrong.claims or wrong.stubborn or wrong.leftovers)
    assert wrong.stats["float_pruned_strip"] == 1


def test_t_junction_found_exactly():
    r = intersect(TJ_A, _tj_b())
    assert r.complete and len(r.intersections) == 1
    x = r.intersections[0]
    assert x.status == "unique" and _contains(x.t, TJ_T) and x.s == 0


def _corpus():
    curves, cases = load_peer()
    out = [(curves[c["curve1"]], curves[c["curve2"]]) for c in cases]
    return out + random_pairs(40, seed=4242, rational=False) + random_pairs(40, seed=777)


@needs_kernel
@pytest.mark.parametrize("criterion", ["best", pytest.param("lane_riesenfeld", marks=pytest.mark.slow),
                                       pytest.param("wang_xu", marks=pytest.mark.slow)])
def test_kernel_and_numpy_give_the_same_outcome(criterion):
    bad = []
    for k, (a, b) in enumerate(_corpus()):
        pd = F.pair_data(FloatCurve(a), FloatCurve(b), criterion, criterion, 2.0 ** -42, 42)
        o1, o2 = F.search(pd, "numpy"), F.search(pd, "c")
        if (o1.claims, o1.leftovers, o1.stubborn, o1.budget, o1.stats) != \
                (o2.claims, o2.leftovers, o2.stubborn, o2.budget, o2.stats):
            bad.append(k)
    assert not bad


@pytest.fixture
def numpy_backend(monkeypatch):
    monkeypatch.setattr(F, "BACKEND", "numpy")


def test_numpy_backend_against_the_oracle(numpy_backend):
    """The pure-Python fallback, end to end, on fixtures and random pairs (the same checks as the C path)."""
    fails = []
    curves, cases = load_peer()
    pairs = [(curves[c["curve1"]], curves[c["curve2"]]) for c in cases[::3]] + random_pairs(24, seed=20261212)
    for k, (a, b) in enumerate(pairs):
        o = oracle_intersect(a, b)
        fails += check_result(intersect(a, b, tol=TOL), truth_from_oracle(o), TOL, name=f"numpy pair {k}")
    assert not fails, "\n".join(fails)


@needs_kernel
def test_both_backends_same_answers(monkeypatch):
    for a, b in _corpus()[::5]:
        r1 = intersect(a, b)
        monkeypatch.setattr(F, "BACKEND", "numpy")
        r2 = intersect(a, b)
        monkeypatch.setattr(F, "BACKEND", "c")
        assert r1.to_dict()["intersections"] == r2.to_dict()["intersections"]
        assert r1.to_dict()["overlaps"] == r2.to_dict()["overlaps"]


# -------------------------------------------------------------------------------------------------
# overlaps: one per connected stretch
# -------------------------------------------------------------------------------------------------

def test_overlap_of_a_curve_doubling_back():
    a = RationalBezier([[0, 0], [2, 0]])
    b = RationalBezier([[1, 0], [5, 0], [-3, 0], [3, 0]])  # runs right, back left, right again on y = 0
    o = oracle_intersect(a, b)
    r = intersect(a, b)
    assert not check_result(r, truth_from_oracle(o), TOL, name="doubling back")
    # one overlap per pass of b over a: right to x = 2, back left from x = 2 to its turning point, right again
    assert len(r.overlaps) == 3
    assert [ov.reversed for ov in sorted(r.overlaps, key=lambda v: float(v.s.mid()))] == [False, True, False]
    fifth = arb(fmpq(1, 5))  # b(1/5) = (2.2, 0) is not on a: no overlap may claim s = 1/5
    assert not any(ov.s.contains(fifth) for ov in r.overlaps)
    assert b.evaluate(fmpq(1, 5))[0] > 2


@pytest.mark.parametrize("seed", range(6))
def test_overlaps_of_collinear_curves_against_the_oracle(seed):
    """The class: polynomial curves on one line whose parameters run back and forth, against segments
    and each other (overlaps with non-monotone correspondences)."""
    rng = random.Random(seed)
    xs = [fmpq(rng.randint(-8, 8), 4) for _ in range(rng.randint(3, 5))]
    b = RationalBezier([(x, 0) for x in xs])
    lo, hi = sorted((fmpq(rng.randint(-6, 0), 4), fmpq(rng.randint(1, 6), 4)))
    a = RationalBezier([(lo, 0), (hi, 0)])
    o = oracle_intersect(a, b)
    assert o.complete
    fails = check_result(intersect(a, b), truth_from_oracle(o), TOL, name=f"collinear {seed}")
    assert not fails, "\n".join(fails)


# -------------------------------------------------------------------------------------------------
# high degrees (correct; the time is measured in the benchmark)
# -------------------------------------------------------------------------------------------------

def _elevate_to(c: RationalBezier, n: int) -> RationalBezier:
    while c.degree < n:
        m = c.degree
        hom = [tuple(w * x for x in p) + (w,) for p, w in zip(c.points, c.weights)]
        new = [hom[0]] + [tuple(fmpq(i, m + 1) * x + (1 - fmpq(i, m + 1)) * y for x, y in zip(hom[i - 1], hom[i]))
                          for i in range(1, m + 1)] + [hom[-1]]
        c = RationalBezier([tuple(x / h[-1] for x in h[:-1]) for h in new], [h[-1] for h in new])
    return c


@pytest.mark.parametrize("n", [12, 16, 20])
def test_degree_elevated_pairs_against_the_oracle(n):
    """Random rational pairs of degree 2-4 elevated to degree n: same curves, same parameters, so the
    oracle on the originals is the truth for the degree-n pair."""
    rng = random.Random(n)
    fails = []
    for k in range(4):
        a, b = random_curve(rng, rng.randint(2, 4)), random_curve(rng, rng.randint(2, 4))
        o = oracle_intersect(a, b)
        r = intersect(_elevate_to(a, n), _elevate_to(b, n), tol=TOL)
        fails += check_result(r, truth_from_oracle(o), TOL, name=f"degree {n} pair {k}")
    assert not fails, "\n".join(fails)


@pytest.mark.parametrize("n", [12, 16, 20])
def test_random_high_degree_pairs_are_consistent(n):
    """Genuine random rational pairs of degree n: complete, every unique box's point enclosures on both
    curves agree, and swapping the curves gives the same boxes swapped."""
    rng = random.Random(100 + n)
    for _ in range(2):
        a, b = random_curve(rng, n), random_curve(rng, n)
        r, r2 = intersect(a, b), intersect(b, a)
        assert r.complete and r2.complete and not r.stats["truncated"]
        assert len(r.unique) == len(r2.unique)
        for x in r.unique:
            with ctx.workprec(200):
                pa, pb = a.evaluate_arb(x.t), b.evaluate_arb(x.s)
            assert all(u.overlaps(v) for u, v in zip(pa, pb))
            assert sum(1 for y in r2.unique if y.t.overlaps(x.s) and y.s.overlaps(x.t)) == 1


# -------------------------------------------------------------------------------------------------
# tol down to 2^-80 at tangencies
# -------------------------------------------------------------------------------------------------

PARABOLA = RationalBezier([(0, Q(1, 4)), (Q(1, 2), Q(-1, 4)), (1, Q(1, 4))])  # y = (x - 1/2)^2


@pytest.mark.parametrize("tol", [2.0 ** -60, 2.0 ** -80])
def test_tangency_meets_tol_2_80(tol):
    cases = [(PARABOLA, RationalBezier([(0, 0), (1, 0)])),  # touches at t = s = 1/2
             (RationalBezier([(-1, -1), (Q(-1, 3), 1), (Q(1, 3), -1), (1, 1)]),  # y = x^3: triple contact
              RationalBezier([(-1, 0), (1, 0)]))]
    for a, b in cases:
        o = oracle_intersect(a, b)
        r = intersect(a, b, tol=tol)
        assert not r.stats["truncated"]
        fails = check_result(r, truth_from_oracle(o), tol, name=f"tangent tol {tol}")
        assert not fails, "\n".join(fails)
        (x,) = r.intersections
        assert x.status == "cluster" and 2 * x.t.rad() <= tol and 2 * x.s.rad() <= tol


# -------------------------------------------------------------------------------------------------
# the exact method
# -------------------------------------------------------------------------------------------------

def test_exact_method_gives_algebraic_numbers():
    a = RationalBezier([[1, 0], [1, 1], [0, 1]], weights=[1, 1, 2])  # x^2 + y^2 = 1
    b = RationalBezier([[0, 0], [2, 2]])
    r = intersect(a, b, method="exact")
    assert r.complete and r.stats["method"] == "exact"
    (x,) = r.intersections
    assert x.status == "unique" and x.exact["transversal"] is True
    # t = sqrt(2) - 1 (root of x^2 + 2x - 1), s = sqrt(2)/4 (root of 8x^2 - 1): check the isolating data
    te, se = x.exact["t_exact"], x.exact["s_exact"]
    assert te["root_of"] == "x^2 + 2*x + (-1)" and se["root_of"] == "8*x^2 + (-1)"
    from fractions import Fraction
    lo, hi = (Fraction(v) for v in te["interval"])
    assert lo < Fraction(2 ** 0.5 - 1) + Fraction(1, 10 ** 12) and hi > Fraction(2 ** 0.5 - 1) - Fraction(1, 10 ** 12)
    assert lo * lo + 2 * lo - 1 < 0 < hi * hi + 2 * hi - 1  # a sign change: the root is inside
    assert x.t.overlaps(arb(2).sqrt() - 1) and x.s.overlaps(arb(2).sqrt() / 4)


def test_exact_method_tangency_and_overlap():
    r = intersect(PARABOLA, RationalBezier([(0, 0), (1, 0)]), method="exact")
    (x,) = r.intersections
    assert x.status == "cluster" and x.exact["transversal"] is False
    assert x.exact["t_exact"]["rational"] == "1/2" and x.exact["s_exact"]["rational"] == "1/2"
    a = RationalBezier([(0, 0), (1, 2), (2, -1), (3, 1)], [1, Q(1, 2), 3, 1])
    r = intersect(a, a.subdivide(Q(2, 5))[1], method="exact")
    (ov,) = r.overlaps
    assert ov.exact["t_exact"] == ["2/5", "1"] and ov.exact["s_exact"] == ["0", "1"] and ov.exact["exact_ends"]


def test_exact_method_matches_the_fixtures():
    from intersect_helpers import truth_from_fixture

    curves, cases = load_peer()
    fails = []
    for c in cases:
        if c["id"] in (20, 46):  # 20: an overlap (checked above); 46: idealised fixture data
            continue
        r = intersect(curves[c["curve1"]], curves[c["curve2"]], method="exact")
        fails += check_result(r, truth_from_fixture(c), TOL, name=f"exact case {c['id']}", check_overlaps=False)
    assert not fails, "\n".join(fails)


def test_cli_exact_json(tmp_path):
    pa, pb = tmp_path / "a.json", tmp_path / "b.json"
    pa.write_text(json.dumps({"points": [[1, 0], [1, 1], [0, 1]], "weights": [1, 1, 2]}))
    pb.write_text(json.dumps({"points": [[0, 0], [2, 2]]}))
    out = completed(["intersect", str(pa), str(pb), "--exact", "--json"])
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    (x,) = data["intersections"]
    assert {"t", "s", "point", "status", "t_exact", "s_exact", "transversal"} <= set(x)
    assert len(x["t"]) == 2 and all(isinstance(v, str) for v in x["t"])  # the usual interval, unchanged
    assert set(x["t_exact"]) == {"root_of", "interval"}
    out = completed(["intersect", str(pa), str(pb), "--exact"])
    assert out.returncode == 0 and "root of" in out.stdout


# -------------------------------------------------------------------------------------------------
# inputs: huge coordinates, wrong types
# -------------------------------------------------------------------------------------------------

def test_coordinates_near_1e308():
    big = fmpq(10 ** 308)
    a = RationalBezier([(0, 0), (big * 3 / 2, big * 3 / 2)])
    b = RationalBezier([(0, big), (big, 0)])  # crosses a at (big/2, big/2): t = 1/3, s = 1/2
    r = intersect(a, b)
    assert r.complete and [x.status for x in r.intersections] == ["unique"]
    assert _contains(r.intersections[0].t, Q(1, 3)) and _contains(r.intersections[0].s, Q(1, 2))


def test_cli_coordinates_near_1e308(tmp_path):
    pa, pb = tmp_path / "a.json", tmp_path / "b.json"
    pa.write_text(json.dumps({"points": [[0, 0], ["1.5e308", "1.5e308"]]}))
    pb.write_text(json.dumps({"points": [[0, 1e308], [1e308, 0]]}))
    out = completed(["intersect", str(pa), str(pb), "--json"])
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["intersections"][0]["status"] == "unique"


@pytest.mark.parametrize("bad", [None, 3, "ab", b"x", object(), {"points": 1}, [[0, 0]], [[0, "x"], [1, 1]]])
def test_wrong_types_are_clear_errors(bad):
    line = RationalBezier([[0, 0], [1, 1]])
    for args in ((bad, line), (line, bad)):
        with pytest.raises((InvalidCurveError, TypeError)):
            intersect(*args)
    with pytest.raises((InvalidCurveError, TypeError)):
        intersect(line, line, tol=bad if bad is not None else "x")
    for kw in ({"criterion": [1]}, {"method": {}}, {"max_depth": "3"}):
        with pytest.raises((InvalidCurveError, TypeError)):
            intersect(line, RationalBezier([[0, 1], [1, 0]]), **kw)


# -------------------------------------------------------------------------------------------------
# results travel: pickle and to_dict
# -------------------------------------------------------------------------------------------------

def test_results_pickle_and_match_the_json(tmp_path):
    a = RationalBezier([(0, 0), (1, 3), (2, -2), (3, 1)], [1, Q(1, 2), 3, 1])
    for b, method in ((RationalBezier([(0, 1), (3, 0)]), "subdivision"), (a.subdivide(Q(2, 5))[1], "subdivision"),
                      (RationalBezier([(0, 1), (3, 0)]), "exact")):
        r = intersect(a, b, method=method)
        r2 = pickle.loads(pickle.dumps(r))
        assert r2.to_dict() == r.to_dict()
        for x, y in zip(r.intersections + r.overlaps, r2.intersections + r2.overlaps):
            assert y.t.mid() == x.t.mid() and y.t.contains(x.t) and y.s.contains(x.s)
            assert type(x) is type(y) and x.exact == y.exact
    from certify.cli.intersect import to_json
    assert to_json(r) == r.to_dict()
    pa, pb = tmp_path / "a.json", tmp_path / "b.json"
    pa.write_text(json.dumps({"points": [[0, 0], [3, 3]]}))
    pb.write_text(json.dumps({"points": [[0, 2], [2, 0]]}))
    out = completed(["intersect", str(pa), str(pb), "--json"])
    cli = json.loads(out.stdout)
    api = intersect(RationalBezier([[0, 0], [3, 3]]), RationalBezier([[0, 2], [2, 0]])).to_dict()
    assert cli["intersections"] == api["intersections"] and cli["overlaps"] == api["overlaps"]


def test_local_root_isolation():
    """Elimination isolates roots only inside the region: Descartes' rule and exact bisection."""
    from flint import fmpq_poly

    from certify.kernel.roots import descartes_empty, roots_in

    p = fmpq_poly([-1, 0, 2]) * fmpq_poly([-1, 4]) * fmpq_poly([0, 1])  # roots 0, 1/4, 1/sqrt(2), -1/sqrt(2)
    balls = roots_in(p, fmpq(0), fmpq(1), 80)
    assert len(balls) == 3 and all(b.rad() <= arb(2) ** -80 for b in balls)
    with ctx.workprec(200):
        assert balls[0].contains(0) and balls[1].contains(arb(fmpq(1, 4)))
        assert balls[2].contains(1 / arb(2).sqrt())
    assert len(roots_in(p, fmpq(1, 2), fmpq(1), 80)) == 1  # the other roots are never looked at
    assert descartes_empty(p, 0.3, 0.7) and not descartes_empty(p, 0.7, 0.8)
    assert not descartes_empty(p, 0.25, 0.3)  # a root at an end


# -------------------------------------------------------------------------------------------------
# the exact segment path: a segment's end on a curve at an irrational parameter
# -------------------------------------------------------------------------------------------------

# b runs along a line and turns back (x = 6s - 5s^2 in its own frame, maximum 9/5 at s = 3/5), so it passes
# through the rational point at x = 3/2 twice, at the irrational s = (6 -+ sqrt 6)/10 (roots of
# 10 s^2 - 12 s + 3). The frame is a rational affine map, so nothing is axis-aligned.
def _frame(x, y):
    return (Q(3, 7) + Q(4, 5) * x - Q(3, 5) * y, Q(-2, 9) + Q(3, 5) * x + Q(4, 5) * y)


FOLD = RationalBezier([_frame(0, 0), _frame(3, 0), _frame(1, 0)])
FOLD_S = (arb(6) - arb(6).sqrt()) / 10, (arb(6) + arb(6).sqrt()) / 10


def _segment(y0, y1, weights=None):
    return RationalBezier([_frame(Q(3, 2), y0), _frame(Q(3, 2), y1)], weights)


def _exact_path(a, b):
    r = intersect(a, b)
    assert r.stats["path"] == "segment (exact closed form)", r.stats["path"]
    return r


@pytest.mark.parametrize("reverse", [False, True])
@pytest.mark.parametrize("weights", [None, [Q(1), Q(5, 2)]])
def test_segment_end_on_the_curve_at_an_irrational_parameter(reverse, weights):
    """The segment's end lies on FOLD at both irrational parameters: two intersections with t exactly 0
    (or 1 for the reversed segment), the exact end point, and s enclosing (6 -+ sqrt 6)/10."""
    seg = _segment(1, 0, weights) if reverse else _segment(0, 1, weights)
    end = 1 if reverse else 0
    for a, b, swap in ((seg, FOLD, False), (FOLD, seg, True)):
        r = _exact_path(a, b)
        o = oracle_intersect(a, b)
        assert o.complete and len(o.points) == 2
        assert not check_result(r, truth_from_oracle(o), TOL, name="end on the curve")
        assert r.complete and len(r.intersections) == 2
        for x, s_true in zip(sorted(r.intersections, key=lambda x: float((x.t if swap else x.s).mid())), FOLD_S):
            t, s = (x.s, x.t) if swap else (x.t, x.s)
            assert x.status == "unique" and t == end and s.rad() < 2.0 ** -100 and s.overlaps(s_true)
            assert all(_contains(u, v) and u.rad() < 2.0 ** -100 for u, v in zip(x.point, seg.points[end]))


@pytest.mark.parametrize("side", [-1, 1])
def test_segment_end_just_misses_the_curve(side):
    """The same segment moved by 10^-60 along itself: off the fold (side -1: no intersection) or just across
    it (side +1: two crossings at t ~ 10^-60, never exactly 0). 10^-60 is below the first precision
    (128 bits), so the position lam of the point on the segment first contains 0, the exact end-point test
    must say no, and a higher precision decides."""
    e = Q(1, 10 ** 60)
    seg = _segment(-side * e, 1)
    r = _exact_path(seg, FOLD)
    o = oracle_intersect(seg, FOLD)
    assert not check_result(r, truth_from_oracle(o), TOL, name="just misses")
    if side < 0:
        assert o.points == [] and r.intersections == []
        return
    assert len(o.points) == 2 and len(r.intersections) == 2
    for x in r.intersections:
        assert x.status == "unique" and x.t > 0 and x.t.upper() < 2 * 10.0 ** -60


# -------------------------------------------------------------------------------------------------
# overlap analysis: maximal monotone branches
# -------------------------------------------------------------------------------------------------

def test_branches_split_where_the_correspondence_turns_back():
    """f = s - 4 (t - 1/2)^2: the zero curve comes down from (0, 1), touches s = 0 at t = 1/2 (there s(t)
    turns back) and goes up to (1, 1): two monotone branches meeting at (1/2, 0), not one."""
    from certify.intersection.overlap import _CTX, branches

    t, s = _CTX.gens()
    f = s - 4 * (t - Q(1, 2)) ** 2
    found, taus, _ = branches(f)
    assert any(x.compare(Q(1, 2)) == 0 for x in taus)
    got = sorted((float(a), float(b), float(c), float(d), up) for a, b, c, d, up in found)
    assert got == [(0.0, 0.5, 1.0, 0.0, False), (0.5, 1.0, 0.0, 1.0, True)]


def test_branches_keep_a_gap():
    """f = s - 16 (t - 1/2)^2 + 1/2: in [0, 1]^2 where 1/32 <= (t - 1/2)^2 <= 3/32; between, s < 0 around
    t = 1/2: two branches, each from s = 1 to s = 0 (or back), t = 1/2 in neither."""
    from certify.intersection.overlap import _CTX, branches

    t, s = _CTX.gens()
    f = s - 16 * (t - Q(1, 2)) ** 2 + Q(1, 2)
    found, _, _ = branches(f)
    assert len(found) == 2
    half = arb(Q(1, 2))
    with ctx.workprec(200):
        d1, d3 = (arb(1) / 32).sqrt(), (arb(3) / 32).sqrt()
        want = [(half - d3, half - d1, 1, 0), (half + d1, half + d3, 0, 1)]
        for (a, b, c, d, up), (lo, hi, s0, s1) in zip(sorted(found, key=lambda r: float(r[0])), want):
            assert a.ball(150).overlaps(lo) and b.ball(150).overlaps(hi) and not a.ball(150).union(b.ball(150)).contains(half)
            assert c.compare(s0) == 0 and d.compare(s1) == 0 and up == (s1 > s0)


def test_repr_is_readable_and_rigorous():
    """repr(result) prints each ball as an interval that contains it: t = 1/2 exactly, s = 1/3 inside."""
    import re
    from fractions import Fraction

    r = intersect(RationalBezier([[0, 0], [2, 2]]), RationalBezier([[0, 2], [3, -1]]))
    text = repr(r)
    assert text.startswith("IntersectionResult(intersections=[Intersection(t=0.5, s=[") and "complete=True" in text
    m = re.search(r"s=\[([-0-9.e]+) ± ([0-9.e-]+)\]", text)
    mid, rad = Fraction(m.group(1)), Fraction(m.group(2))
    assert mid - rad <= Fraction(1, 3) <= mid + rad and rad < Fraction(1, 10 ** 18)
    ov = repr(intersect(RationalBezier([[0, 0], [2, 0]]), RationalBezier([[1, 0], [5, 0], [-3, 0], [3, 0]])))
    assert ov.count("Overlap(t=[") == 3


# -------------------------------------------------------------------------------------------------
# property: on a coarse grid (shared end points, collinear pieces, tangencies, overlaps, T-junctions are
# common there) every answer of the default method agrees with the exact oracle
# -------------------------------------------------------------------------------------------------

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_GRID = st.tuples(st.integers(-2, 2), st.integers(-2, 2)).map(lambda p: (Q(p[0], 2), Q(p[1], 2)))
_WEIGHT = st.sampled_from([Q(1), Q(2), Q(1, 3)])


@st.composite
def _grid_curve(draw, degree):
    pts = draw(st.lists(_GRID, min_size=degree + 1, max_size=degree + 1))
    if len(set(pts)) == 1:
        pts[-1] = (pts[0][0] + 1, pts[0][1])  # not a point
    ws = draw(st.one_of(st.none(), st.lists(_WEIGHT, min_size=degree + 1, max_size=degree + 1)))
    return RationalBezier(pts, ws)


@st.composite
def _grid_pair(draw):
    da, db = draw(st.sampled_from([(1, 1), (1, 2), (2, 1), (2, 2), (1, 3), (3, 2), (4, 1)]))
    a = draw(_grid_curve(da))
    b = draw(st.one_of(_grid_curve(db), st.just(None)))
    if b is None:  # a piece of a itself (overlaps with exact ends), or a reversed copy
        k = draw(st.sampled_from([Q(1, 3), Q(1, 2)]))
        left, right = a.subdivide(k)
        b = draw(st.sampled_from([left, right, RationalBezier(a.points[::-1], a.weights[::-1])]))
    return a, b


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_grid_pair())
def test_grid_pairs_against_the_oracle(pair):
    a, b = pair
    o = oracle_intersect(a, b)
    if not o.complete:
        return  # the oracle itself undecided: no truth to compare with
    r = intersect(a, b, tol=TOL)
    fails = check_result(r, truth_from_oracle(o), TOL, name=f"{a.points} {a.weights} / {b.points} {b.weights}")
    assert not fails, "\n".join(fails)


# -------------------------------------------------------------------------------------------------
# tangencies of low degree go to elimination early (a near-singular Jacobian, a small float budget)
# -------------------------------------------------------------------------------------------------

# y = 4 (x - 1/2)^2 against y = 4 (x - 1/2)^2 - 2 (x - 1/2)^4 ... as Bezier data: fixture 42's pair, tangent
# with equal curvature at t = s = 1/2 (a triple root of the resultant), and two parabolas simply tangent.
TRIPLE = (RationalBezier([(12, 4), (-4, -4), (-4, 4)]), RationalBezier([(6, 1), (-2, -1), (-2, 1)]))
SIMPLE = (RationalBezier([(0, 0), (Q(1, 2), 1), (1, 0)]), RationalBezier([(0, 1), (Q(1, 2), 0), (1, 1)]))


@pytest.mark.parametrize("pair", [TRIPLE, SIMPLE], ids=["equal curvature", "simple tangency"])
def test_low_degree_tangency_is_settled_by_elimination(pair):
    a, b = pair
    o = oracle_intersect(a, b)
    assert o.complete and len(o.points) == 1 and not o.points[0].transversal
    r = intersect(a, b, tol=TOL)
    assert not check_result(r, truth_from_oracle(o), TOL, name="tangency")
    (x,) = r.intersections
    assert x.status == "cluster" and 2 * x.t.rad() <= TOL and _contains(x.t, Q(1, 2)) and _contains(x.s, Q(1, 2))
    st = r.stats
    assert st["pairs_eliminated"] >= 1 and not st["truncated"]
    # routed early: the shallow float search's leaf rectangles at nearly parallel tangents, a near-singular
    # failed claim, or the small pair budget
    assert st.get("routed", 0) >= 1 or st.get("near_singular", 0) >= 1 or st.get("float_budget_hit", 0) >= 1
    assert "float_rounds" not in st  # no float rounds with smaller boxes at a singular point


def test_small_float_budget_falls_back_when_elimination_cannot_be_used(monkeypatch):
    """The small float budget counts on elimination; with the resultant filter unusable the floats must
    search on with the full budget and the answer stay right."""
    from certify.intersection import elimination
    from certify.intersection.resultants import ResultantFilter

    class Unusable(ResultantFilter):
        def __init__(self, *args, **kw):
            super().__init__(*args, **kw)
            self.ok = False

    monkeypatch.setattr(elimination, "ResultantFilter", Unusable)
    a, b = TRIPLE
    r = intersect(a, b, tol=TOL)
    assert r.stats["resultant_filter"] is False and r.stats["float_budget_hit"] >= 1 and r.stats["float_rerun"]
    o = oracle_intersect(a, b)
    # sound (the point inside a returned box, no false unique) and honest: without elimination the Arb
    # search stops at its pair budget, and a cluster wider than tol is flagged as truncated
    assert not check_result(r, truth_from_oracle(o), 2.0 ** -10, name="no elimination")
    assert r.complete and all(x.status == "cluster" for x in r.intersections)
    assert r.stats["truncated"] == (r.stats["widest_cluster"] > TOL)


# -------------------------------------------------------------------------------------------------
# control-point boxes apart (polynomial curves): a rigorous early exit
# -------------------------------------------------------------------------------------------------

def test_control_point_boxes_apart():
    a = RationalBezier([(0, 0), (1, 2), (2, -1), (3, 1)])
    far = RationalBezier([(4, 0), (5, 2), (6, -1), (7, 1)])
    r = intersect(a, far)
    assert r.stats["path"] == "control-point boxes apart" and r.complete and not r.intersections
    # boxes 10^-30 apart: floats cannot tell, so no early claim; the search proves it instead
    e = Q(1, 10 ** 30)
    near = RationalBezier([(3 + e, 0), (5, 2), (6, -1), (7, 1)])
    r = intersect(a, near)
    assert r.stats.get("path") != "control-point boxes apart" and r.complete and not r.intersections
    assert oracle_intersect(a, near).points == []
    # boxes that touch at a shared end point: the intersection is found, exactly
    touch = RationalBezier([(3, 1), (5, 2), (6, -1), (7, 1)])
    r = intersect(a, touch)
    assert r.stats.get("path") != "control-point boxes apart"
    (x,) = r.intersections
    assert x.t == 1 and x.s == 0
    # rational curves make no early claim (the box test is for polynomial data only)
    ra = RationalBezier(a.points, [1, 2, 3, 1])
    assert intersect(ra, far).stats.get("path") != "control-point boxes apart"
