"""The exact oracle (certify.oracle) checked against independent facts, and then the intersector checked
against the oracle on a seeded random corpus (>= 200 pairs, degrees 1-5, weights 1e-3 ... 1e3).

Nothing here is a result recorded from our own intersector: truth is the fixture data, constructions
with known answers, or the exact oracle."""
from __future__ import annotations

import math
import os
import random
from fractions import Fraction

import pytest
from flint import arb, ctx, fmpq

from certify.curve import RationalBezier
from certify.oracle import AlgebraicReal, OracleError, intersect as oracle_intersect

from subsets import sizes
from intersect_helpers import (
    DOUBLE_TOL, check_result, expected_pairs, load_peer, random_pairs, truth_from_oracle,
)

N_CORPUS = int(os.environ.get("CERTIFY_INTERSECT_CORPUS", "240"))
assert N_CORPUS >= 200 or os.environ.get("CERTIFY_INTERSECT_CORPUS"), "keep >= 200 pairs"
CHUNK = 24
TOL = 2.0 ** -40

@pytest.fixture(scope="module")
def peer():
    return load_peer()


def _ball_close(x: arb, y: arb) -> bool:
    return bool(x.overlaps(y))


def _same(alg: AlgebraicReal, exp: AlgebraicReal) -> bool:
    """Exact equality of two algebraic reals given as (rational) or (root of irreducible poly, interval)."""
    if alg.exact is not None or exp.exact is not None:
        if alg.exact is not None and exp.exact is not None:
            return alg.exact == exp.exact
        x, q = (exp, alg.exact) if alg.exact is not None else (alg, exp.exact)
        return x.compare(q) == 0
    # both irrational: same root of the same irreducible polynomial (exact test: the root of `alg` lies in
    # exp's isolating interval, which holds exactly one root of exp's polynomial, and alg is a root of it)
    fa = alg.poly / alg.poly.leading_coefficient()
    fe = exp.poly / exp.poly.leading_coefficient()
    if not (fe % fa).is_zero():
        return False
    return alg.compare(exp.lo) > 0 and alg.compare(exp.hi) < 0


# -------------------------------------------------------------------------------------------------
# the oracle against the peer fixtures (independent data: 53 cases, 78 pairs)
# -------------------------------------------------------------------------------------------------

def test_fixture_totals(peer):
    curves, cases = peer
    assert len(cases) == 53
    assert sum(len(c["curve1_params"]) for c in cases) == 78


def _case_ids():
    return [c["id"] for c in load_peer()[1]]


@pytest.mark.parametrize("cid", _case_ids())
def test_oracle_matches_fixture(peer, cid):
    curves, cases = peer
    case = next(c for c in cases if c["id"] == cid)
    a, b = curves[case["curve1"]], curves[case["curve2"]]
    o = oracle_intersect(a, b)
    assert o.complete, o.notes
    exp = expected_pairs(case)
    if cid == 20:
        # curve1([1/4, 1]) == curve24([0, 3/4]): one overlap, exactly
        assert o.degenerate and len(o.overlaps) == 1
        v = o.overlaps[0]
        assert (v.t_lo, v.t_hi, v.s_lo, v.s_hi) == (fmpq(1, 4), fmpq(1), fmpq(0), fmpq(3, 4)) and not v.reversed
        assert not o.isolated
        return
    if cid == 46:
        # The fixture's first pair is the tangency of the *ideal* curve; the given data (a hex double in
        # curve 64) is only tangent "up to machine precision". Exactly, the tangency has split into two
        # transversal crossings ~1.4e-9 apart in t, on either side of the fixture's value.
        t_fix = float(exp[0][0])
        near = [p for p in o.points if abs(p.t_float - t_fix) < 1e-8]
        assert len(near) == 2 and all(p.transversal for p in near)
        assert near[0].t_float < t_fix < near[1].t_float or near[1].t_float < t_fix < near[0].t_float
        exp = exp[1:]
        pts = [p for p in o.points if p not in near]
    else:
        pts = list(o.points)
    assert len(pts) == len(exp), (pts, exp)
    used = set()
    for et, es in exp:
        hits = []
        for i, p in enumerate(pts):
            tb, sb = p.ball(300)
            if et.exact:
                t_ok = _same(p.t, et.alg)
            else:
                t_ok = abs(p.t_float - float(et)) <= DOUBLE_TOL
            if es.exact:
                s_ok = _same(p.s, es.alg) if p.s is not None else _ball_close(sb, es.ball(300))
            else:
                s_ok = abs(p.s_float - float(es)) <= DOUBLE_TOL
            if t_ok and s_ok:
                hits.append(i)
        assert len(hits) == 1, f"expected ({float(et)}, {float(es)}) matched {hits} of {pts}"
        used.add(hits[0])
    if case["type"] == "tangent" and cid != 46:
        assert any(p.transversal is False for p in pts)
    if case["type"] == "standard":
        # the fixture says "standard": all crossings proper
        assert all(p.transversal for p in pts), pts
    if cid in (33, 34, 35):
        assert o.degenerate and not o.overlaps  # same algebraic curve, but no shared stretch in [0,1]^2
        touching = [p for p in pts if p.on_overlap]
        assert len(touching) == 1 and touching[0].transversal is False
        assert (touching[0].t.exact, touching[0].s.exact) == (fmpq(1), fmpq(0))
    if cid == 33:
        cross = [p for p in pts if not p.on_overlap]
        assert len(cross) == 1 and cross[0].transversal  # the self-crossing of the supporting cubic


# -------------------------------------------------------------------------------------------------
# the oracle against constructions with known answers
# -------------------------------------------------------------------------------------------------

def test_lines_cross_at_known_rational():
    a = RationalBezier([(0, 0), (1, 1)])
    b = RationalBezier([(0, 1), (1, 0)])
    o = oracle_intersect(a, b)
    assert len(o.points) == 1 and o.points[0].t.exact == fmpq(1, 2) and o.points[0].s.exact == fmpq(1, 2)
    assert o.points[0].transversal
    [(tb, sb, info)] = o.as_tuples()
    assert tb.contains(arb(fmpq(1, 2))) and sb.contains(arb(fmpq(1, 2))) and info["transversal"]


def test_parabola_line_known_roots_and_tangency():
    parabola = RationalBezier([(0, 0), (fmpq(1, 2), 0), (1, 1)])  # y = x^2, x = t
    chord = RationalBezier([(0, 0), (1, fmpq(1, 2))])  # y = x / 2: meets at x = 0 and 1/2
    o = oracle_intersect(parabola, chord)
    assert [(p.t.exact, p.s.exact) for p in o.points] == [(0, 0), (fmpq(1, 2), fmpq(1, 2))]
    assert all(p.transversal for p in o.points)
    tangent = RationalBezier([(0, fmpq(-1, 4)), (1, fmpq(3, 4))])  # y = x - 1/4 touches y = x^2 at x = 1/2
    o = oracle_intersect(parabola, tangent)
    assert len(o.points) == 1
    p = o.points[0]
    assert (p.t.exact, p.s.exact) == (fmpq(1, 2), fmpq(1, 2)) and p.transversal is False
    assert p.resultant_multiplicity == 2


@pytest.mark.parametrize("seed", range(12))
def test_secant_through_two_known_points(seed):
    """b is the line through a(t1) and a(t2), extended so that b(1/3) = a(t1), b(2/3) = a(t2)."""
    rng = random.Random(seed)
    from intersect_helpers import random_curve

    a = random_curve(rng, rng.randint(2, 5))
    t1, t2 = fmpq(rng.randint(1, 40), 41), fmpq(rng.randint(1, 40), 43)
    p1, p2 = a.evaluate(t1), a.evaluate(t2)
    start = tuple(2 * x - y for x, y in zip(p1, p2))
    end = tuple(2 * y - x for x, y in zip(p1, p2))
    b = RationalBezier([start, end])
    o = oracle_intersect(a, b)
    exact = {(p.t.exact, p.s.exact) for p in o.points if p.s is not None}
    assert (t1, fmpq(1, 3)) in exact and (t2, fmpq(2, 3)) in exact


def _elevate(c: RationalBezier) -> RationalBezier:
    n = c.degree
    hom = [tuple(w * x for x in p) + (w,) for p, w in zip(c.points, c.weights)]
    new = [hom[0]]
    for i in range(1, n + 1):
        al = fmpq(i, n + 1)
        new.append(tuple(al * x + (1 - al) * y for x, y in zip(hom[i - 1], hom[i])))
    new.append(hom[-1])
    return RationalBezier([tuple(x / h[-1] for x in h[:-1]) for h in new], [h[-1] for h in new])


@pytest.mark.parametrize("seed", range(6))
def test_overlaps_subdivision_elevation_reversal(seed):
    rng = random.Random(100 + seed)
    from intersect_helpers import random_curve

    while True:  # a collinear control polygon folds back on itself: a genuine extra self-overlap
        a = random_curve(rng, rng.randint(2, 4))
        p0 = a.points[0]
        if any((p[0] - p0[0]) * (a.points[1][1] - p0[1]) != (p[1] - p0[1]) * (a.points[1][0] - p0[0])
               for p in a.points[2:]):
            break
    left, right = a.subdivide(fmpq(1, 3))
    o = oracle_intersect(a, left)
    assert o.complete and len(o.overlaps) == 1
    v = o.overlaps[0]
    assert (v.t_lo, v.t_hi, v.s_lo, v.s_hi, v.reversed) == (0, fmpq(1, 3), 0, 1, False)
    o = oracle_intersect(a, _elevate(a))
    v = o.overlaps[0]
    assert o.complete and (v.t_lo, v.t_hi, v.s_lo, v.s_hi, v.reversed) == (0, 1, 0, 1, False)
    rev = RationalBezier(list(reversed(a.points)), list(reversed(a.weights)))
    o = oracle_intersect(a, rev)
    v = o.overlaps[0]
    assert o.complete and (v.t_lo, v.t_hi, v.s_lo, v.s_hi, v.reversed) == (0, 1, 0, 1, True)
    o = oracle_intersect(left, right)  # shared endpoint only
    assert o.complete and not o.overlaps
    assert [(p.t.exact, p.s.exact) for p in o.points if p.on_overlap] == [(1, 0)]


def test_folded_curve_self_overlap():
    """Collinear control points: the quadratic runs out along a line and back; the oracle finds both the
    identity overlap with a subdivided copy and the folded one (found by accident, kept as a test)."""
    a = RationalBezier([(fmpq(25, 64), fmpq(29, 64)), (fmpq(25, 32), fmpq(21, 32)), (0, fmpq(1, 4))],
                       [fmpq(346, 5), fmpq(1, 794), fmpq(1, 100)])
    left, _ = a.subdivide(fmpq(1, 3))
    o = oracle_intersect(a, left)
    assert o.complete and len(o.overlaps) == 2
    assert any((v.t_lo, v.t_hi, v.s_lo, v.s_hi, v.reversed) == (0, fmpq(1, 3), 0, 1, False) for v in o.overlaps)
    assert any(v.reversed for v in o.overlaps)


def test_linear_component_path_agrees_with_bilinear():
    """The general 'linear in one variable' component solver on Moebius components gives the exact
    bilinear answers (two independent code paths)."""
    from certify.oracle.core import _bilinear_pieces, _linear_pieces, equations

    rng = random.Random(5)
    from intersect_helpers import random_curve

    for k in range(8):
        a = random_curve(rng, rng.randint(2, 4))
        b = a.subdivide(fmpq(rng.randint(1, 9), 10))[k % 2]
        if k % 3 == 0:
            b = RationalBezier(list(reversed(b.points)), list(reversed(b.weights)))
        F1, F2 = equations(a, b)
        G = F1.gcd(F2)
        for H, _m in G.factor()[1]:
            if H.degrees() != (1, 1):
                continue
            ov1, p1 = _bilinear_pieces(H)
            for lin in ("t", "s"):
                ov2, p2 = _linear_pieces(H, lin)
                assert [(v.t_lo, v.t_hi, v.s_lo, v.s_hi, v.reversed) for v in ov1] == \
                       [(v.t_lo, v.t_hi, v.s_lo, v.s_hi, v.reversed) for v in ov2]
                assert [(t, s) for t, s in p1] == [(t.exact, s.exact) for t, s in p2]


def test_badly_parametrised_line_overlap():
    """The peer's curve 54 is the line y = 23/8 with x(s) = ((s + 30)^2 + 176)/512 (a quadratic
    parametrisation of a line). Against a straight segment on that line the common component is
    linear in t but quadratic in s: solved exactly, with algebraic endpoints where needed."""
    b = RationalBezier([(fmpq(269, 128), fmpq(23, 8)), (fmpq(553, 256), fmpq(23, 8)), (fmpq(1137, 512), fmpq(23, 8))])
    a = RationalBezier([(2, fmpq(23, 8)), (fmpq(9, 4), fmpq(23, 8))])
    o = oracle_intersect(a, b)
    assert o.complete and len(o.overlaps) == 1
    v = o.overlaps[0]
    assert (v.t_lo, v.t_hi, v.s_lo, v.s_hi, v.reversed) == (fmpq(13, 32), fmpq(113, 128), 0, 1, False)
    a2 = RationalBezier([(fmpq(43, 20), fmpq(23, 8)), (3, fmpq(23, 8))])  # starts inside b: x = 2.15
    o = oracle_intersect(a2, b)
    assert o.complete and len(o.overlaps) == 1
    v = o.overlaps[0]
    s_start = (512 * 2.15 - 176) ** 0.5 - 30  # x(s) = 2.15
    assert v.t_lo == 0 and abs(float(v.s_lo) - s_start) < 1e-15 and v.s_hi == 1 and not v.exact
    assert v.s_hi - v.s_lo < 1 and v.t_hi - v.t_lo > 0


def test_point_curve_rejected():
    with pytest.raises(OracleError):
        oracle_intersect(RationalBezier([(0, 0), (0, 0)]), RationalBezier([(0, 0), (1, 1)]))


# -------------------------------------------------------------------------------------------------
# the oracle on the random corpus: self-consistency (equations hold, symmetry, reparametrisation)
# -------------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def corpus():
    pairs = random_pairs(N_CORPUS)
    return pairs, [oracle_intersect(a, b) for a, b in pairs]


def test_corpus_shape(corpus):
    pairs, results = corpus
    assert len(pairs) >= 200
    degs = {(a.degree, b.degree) for a, b in pairs}
    assert {d for d, _ in degs} == {1, 2, 3, 4, 5}
    ws = [float(w.p) / float(w.q) for a, b in pairs for w in a.weights + b.weights]
    assert min(ws) < 0.01 and max(ws) > 100 and min(ws) >= 1e-3 and max(ws) <= 1e3
    assert all(o.complete and not o.degenerate for o in results)
    assert sum(len(o.points) for o in results) >= 200  # enough intersections to test against


def test_oracle_points_satisfy_equations(corpus):
    pairs, results = corpus
    for (a, b), o in zip(pairs, results):
        for p in o.points:
            tb, sb = p.ball(200)
            with ctx.workprec(260):
                pa, pb = a.evaluate_arb(tb), b.evaluate_arb(sb)
                for x, y in zip(pa, pb):
                    d = x - y
                    assert d.contains(0) and d.rad() < arb(2) ** -100


@pytest.mark.parametrize("n", sizes(30, 120))
def test_oracle_swap_symmetry(corpus, n):
    pairs, results = corpus
    for (a, b), o in list(zip(pairs, results))[:n]:
        o2 = oracle_intersect(b, a)
        assert len(o2.points) == len(o.points)
        for p in o.points:
            tb, sb = p.ball(120)
            assert sum(1 for q in o2.points if q.ball(120)[0].overlaps(sb) and q.ball(120)[1].overlaps(tb)) == 1


@pytest.mark.parametrize("n", sizes(20, 80))
def test_oracle_reversal(corpus, n):
    pairs, results = corpus
    for (a, b), o in list(zip(pairs, results))[:n]:
        rev = RationalBezier(list(reversed(a.points)), list(reversed(a.weights)))
        o2 = oracle_intersect(rev, b)
        assert sorted(round(1 - p.t_float, 12) for p in o.points) == sorted(round(q.t_float, 12) for q in o2.points)


def _poly_crossings(a, b, n=300):
    """Float polyline crossings (independent, approximate): list of (t, s)."""
    def samples(c):
        (x, y), w = c.polynomials()
        fx, fy, fw = [[float(Fraction(int(q.p), int(q.q))) for q in p.coeffs()] for p in (x, y, w)]

        def ev(cs, t):
            acc = 0.0
            for cc in reversed(cs):
                acc = acc * t + cc
            return acc

        return [(ev(fx, i / n) / ev(fw, i / n), ev(fy, i / n) / ev(fw, i / n)) for i in range(n + 1)]

    pa, pb = samples(a), samples(b)
    out = []
    for i in range(n):
        (x1, y1), (x2, y2) = pa[i], pa[i + 1]
        for j in range(n):
            (x3, y3), (x4, y4) = pb[j], pb[j + 1]
            den = (x2 - x1) * (y4 - y3) - (y2 - y1) * (x4 - x3)
            if den == 0:
                continue
            u = ((x3 - x1) * (y4 - y3) - (y3 - y1) * (x4 - x3)) / den
            v = ((x3 - x1) * (y2 - y1) - (y3 - y1) * (x2 - x1)) / den
            if 0.05 < u < 0.95 and 0.05 < v < 0.95:  # clear crossings only
                out.append(((i + u) / n, (j + v) / n))
    return out


@pytest.mark.parametrize("n", sizes(15, 60))
def test_oracle_vs_polyline_crossings(corpus, n):
    """Every clear crossing of fine float polylines has an oracle point nearby (nothing missed)."""
    pairs, results = corpus
    for (a, b), o in list(zip(pairs, results))[:n]:
        for t, s in _poly_crossings(a, b):
            assert any(abs(p.t_float - t) < 0.02 and abs(p.s_float - s) < 0.02 for p in o.points), (t, s, o.points)


# -------------------------------------------------------------------------------------------------
# the intersector against the oracle
# -------------------------------------------------------------------------------------------------

def _intersector():
    try:
        from certify import intersect  # noqa: F401
        import certify

        fn = getattr(certify, "intersect")
        if not callable(fn):
            fn = fn.intersect
        return fn
    except (ImportError, AttributeError):
        return None


needs_intersector = pytest.mark.skipif(_intersector() is None, reason="certify.intersect not available yet")


@needs_intersector
@pytest.mark.parametrize("chunk", range(math.ceil(N_CORPUS / CHUNK)))
def test_intersector_vs_oracle_corpus(corpus, chunk):
    pairs, results = corpus
    fn = _intersector()
    fails = []
    for k in range(chunk * CHUNK, min((chunk + 1) * CHUNK, len(pairs))):
        (a, b), o = pairs[k], results[k]
        res = fn(a, b, tol=TOL)
        fails += check_result(res, truth_from_oracle(o), TOL, name=f"pair {k} (deg {a.degree},{b.degree})")
    assert not fails, "\n".join(fails)


# -------------------------------------------------------------------------------------------------
# the checker itself: it must catch every kind of wrong answer
# -------------------------------------------------------------------------------------------------

def test_checker_catches_wrong_answers():
    from types import SimpleNamespace as NS

    parabola = RationalBezier([(0, fmpq(1, 4)), (fmpq(1, 2), fmpq(-1, 4)), (1, fmpq(1, 4))])
    tangent = RationalBezier([(0, 0), (1, 0)])  # touches at t = s = 1/2
    o = oracle_intersect(parabola, tangent)
    truth = truth_from_oracle(o)
    half = arb(fmpq(1, 2))
    tiny = arb(0, 2.0 ** -42)

    def box(t, s, status):
        return NS(t=t, s=s, point=(arb(0), arb(0)), status=status)

    def res(boxes=(), ovs=(), complete=True):
        return NS(intersections=list(boxes), overlaps=list(ovs), complete=complete, stats={})

    good = res([box(half + tiny, half + tiny, "cluster")])
    assert check_result(good, truth, TOL) == []
    assert any("MISSED" in f for f in check_result(res(), truth, TOL))
    assert any("FALSE unique" in f for f in check_result(res([box(half + tiny, half + tiny, "unique")]), truth, TOL))
    wide = arb(0, 1e-6)
    assert any("wider than tol" in f for f in check_result(res([box(half + wide, half + wide, "cluster")]), truth, TOL))
    off = arb(fmpq(1, 3)) + tiny
    assert any("FALSE unique" in f for f in check_result(res([box(half + tiny, half + tiny, "cluster"),
                                                              box(off, off, "unique")]), truth, TOL))
    assert any("not a true overlap" in f for f in check_result(
        res([box(half + tiny, half + tiny, "cluster")], [NS(t=arb(0.5, 0.1), s=arb(0.5, 0.1))]), truth, TOL))
    assert any("complete is False" in f for f in check_result(res([box(half + tiny, half + tiny, "cluster")],
                                                                  complete=False), truth, TOL))
    # a box next to, but not containing, the point is a miss
    assert any("MISSED" in f for f in check_result(res([box(half + 2.0 ** -30 + tiny, half + tiny, "cluster")]),
                                                   truth, TOL))
    # an overlap too short to cover the true one
    a = RationalBezier([(0, 0), (1, 2), (3, 1)])
    o2 = oracle_intersect(a, a)
    short = res([], [NS(t=arb(0.5, 0.4), s=arb(0.5, 0.4))])
    assert any("not covered" in f for f in check_result(short, truth_from_oracle(o2), TOL))
    full = res([], [NS(t=arb(0.5, 0.5), s=arb(0.5, 0.5))])
    assert check_result(full, truth_from_oracle(o2), TOL) == []
