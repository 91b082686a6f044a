"""Constructed hard cases for the intersector, each with its truth from a construction and/or the exact
oracle: nine crossings of two cubics, tangencies, crossings 1e-8 apart, a 1e-12 near miss, endpoint hits
(t or s exactly 0 or 1, shared endpoints, T-junction, closed curves), overlaps with subdivided / degree
elevated / reversed copies, exact circular arcs, coordinates scaled by 1e+-6, max_depth caps, every
criterion. No check accepts a missed intersection or a false `unique`."""
from __future__ import annotations

from math import comb

import pytest
from flint import arb, fmpq, fmpq_poly

from certify.curve import RationalBezier
from certify.errors import InvalidCurveError
from certify.oracle import intersect as oracle_intersect

from intersect_helpers import check_result, load_peer, random_pairs, truth_from_oracle

TOL = 2.0 ** -40
CRITERIA = ("lane_riesenfeld", "wang_xu", "zhang_wang", "general_n", "optimal", "best")

try:
    from certify.intersection import intersect
except ImportError:  # pragma: no cover
    intersect = None

pytestmark = pytest.mark.skipif(intersect is None, reason="certify.intersect not available yet")


def Q(p, q=1):
    return fmpq(p, q)


def bezier_graph(xpoly, ypoly, degree):
    """Polynomial curve (x(t), y(t)) given by monomial coefficients (lowest first), as Bezier control
    points of the given degree (exact: b_i = sum_{j<=i} C(i,j)/C(n,j) a_j)."""
    def bern(a):
        a = list(a) + [fmpq(0)] * (degree + 1 - len(a))
        return [sum((fmpq(comb(i, j), comb(degree, j)) * a[j] for j in range(i + 1)), fmpq(0)) for i in range(degree + 1)]

    return RationalBezier(list(zip(bern(xpoly), bern(ypoly))))


def T3_shifted(h):
    """y = 1/2 + h T3(2t - 1), T3(u) = 4u^3 - 3u, as monomial coefficients in t."""
    u = fmpq_poly([-1, 2])
    p = fmpq_poly([Q(1, 2)]) + h * (4 * u ** 3 - 3 * u)
    return [p[i] for i in range(4)]


def check(a, b, *, tol=TOL, name="", require_complete=True, **kw):
    o = oracle_intersect(a, b)
    assert o.complete, o.notes
    res = intersect(a, b, tol=tol, **kw)
    fails = check_result(res, truth_from_oracle(o), tol, name=name, require_complete=require_complete)
    assert not fails, "\n".join(fails)
    return o, res


# -------------------------------------------------------------------------------------------------
# many crossings
# -------------------------------------------------------------------------------------------------

def nine_cubics():
    h = Q(3, 5)  # (h = 1/2 puts two of the nine at the corners; 2/5 has only 7)
    a = bezier_graph([0, 1], T3_shifted(h), 3)  # y = 1/2 + h T3(2x - 1)
    b = bezier_graph(T3_shifted(h), [0, 1], 3)  # x = 1/2 + h T3(2y - 1)
    return a, b


def test_two_cubics_nine_crossings():
    a, b = nine_cubics()
    o = oracle_intersect(a, b)
    assert len(o.points) == 9 and all(p.transversal for p in o.points)  # the Bezout maximum, verified
    o, res = check(a, b, name="nine")
    assert len(res.intersections) >= 9
    assert sum(1 for x in res.intersections if x.status == "unique") == 9  # all transversal: all provable


# -------------------------------------------------------------------------------------------------
# tangency, near-tangency, close crossings, near miss
# -------------------------------------------------------------------------------------------------

PARABOLA = RationalBezier([(0, Q(1, 4)), (Q(1, 2), Q(-1, 4)), (1, Q(1, 4))])  # y = (x - 1/2)^2, x = t


def test_line_tangent_to_parabola():
    line = RationalBezier([(0, 0), (1, 0)])  # touches at x = 1/2
    o, res = check(PARABOLA, line, name="tangent")
    assert len(o.points) == 1 and o.points[0].transversal is False
    boxes = [x for x in res.intersections if x.t.contains(arb(Q(1, 2))) and x.s.contains(arb(Q(1, 2)))]
    assert boxes and all(x.status == "cluster" for x in boxes)
    assert not res.unique


@pytest.mark.parametrize("e", [8, 12, 14, 20])
def test_two_close_crossings(e):
    """Crossings at x = 1/2 -+ d/2, d = 10^-e: two boxes when d > tol; below tol one cluster may hold both."""
    d = Q(1, 10 ** e)
    line = RationalBezier([(0, d * d / 4), (1, d * d / 4)])
    o, res = check(PARABOLA, line, name=f"1e-{e} apart")
    assert len(o.points) == 2 and all(p.transversal for p in o.points)
    assert sorted(p.t.exact for p in o.points) == [Q(1, 2) - d / 2, Q(1, 2) + d / 2]
    if float(d) > 2 * TOL:
        assert len(res.intersections) >= 2  # a single box would be wider than tol


@pytest.mark.parametrize("e", [12, 15, 20])
@pytest.mark.parametrize("past", [False, True])
def test_segment_ending_at_the_curve(e, past):
    """A vertical segment ending 10^-e short of (or past) the parabola: no intersection (or one at s
    within 10^-e of 1). A box for the short one would be a false `unique`; missing the other a miss."""
    d = Q(1, 10 ** e)
    end = Q(1, 16) - d if past else Q(1, 16) + d
    o, res = check(PARABOLA, RationalBezier([(Q(1, 4), 1), (Q(1, 4), end)]), name=f"segment 1e-{e}")
    assert len(o.points) == (1 if past else 0)


def test_near_miss_1e_12():
    line = RationalBezier([(0, Q(-1, 10 ** 12)), (1, Q(-1, 10 ** 12))])
    o, res = check(PARABOLA, line, name="near miss")
    assert o.points == []
    assert not res.unique  # a unique box here would be a false claim (check() enforces it too)
    assert res.complete


def test_near_miss_circles():
    """Unit circle arc (1,0)->(0,1) and the unit circle around (2 + 1e-12, 0), arc (2+e, 1)->(1+e, 0):
    externally near-tangent, missing by 1e-12 at an endpoint of both."""
    b = quarter_arc(2 + Q(1, 10 ** 12), 0, 1, quadrant=2)
    o, res = check(quarter_arc(0, 0, 1, 1), b, name="circles miss")
    assert o.points == [] and not res.unique


def near_coincident(e, contact=False):
    """The polynomial cubic (0,0),(1,2),(2,-1),(3,1) and a copy with control points moved vertically by
    10^-e times the Bernstein coefficients of (2t - 1) (so b(t) - a(t) = (0, 10^-e (2t - 1)): a
    transversal crossing at a small angle at t = s = 1/2), or with ``contact`` by -+10^-e alternately
    (b(t) - a(t) = (0, 10^-e (1 - 2t)^3): a third-order tangential contact at t = s = 1/2). Either way the
    curves stay within 10^-e of each other."""
    eps = Q(1, 10 ** e)
    off = [1, -1, 1, -1] if contact else [-1, Q(-1, 3), Q(1, 3), 1]
    pts = [(0, 0), (1, 2), (2, -1), (3, 1)]
    a = RationalBezier(pts)
    b = RationalBezier([(x, y + eps * k) for (x, y), k in zip(pts, off)])
    return a, b


@pytest.mark.parametrize("contact", [False, True])
@pytest.mark.parametrize("e", [4, 6, 9, 12])
def test_near_coincident_curves(e, contact):
    """Like fixtures 48-50 but closer: the crossing must end in a box of width <= tol (unique or cluster),
    not in a cluster spanning the whole parameter square."""
    a, b = near_coincident(e, contact)
    o, res = check(a, b, name=f"near-coincident 1e-{e}{' contact' if contact else ''}")
    assert len(o.points) == 1 and (o.points[0].t.exact, o.points[0].s.exact) == (Q(1, 2), Q(1, 2))
    assert o.points[0].transversal is (not contact)


# rational quadratic with extreme (but in-range) weights and its tangent line at t0 = 99/100, where the
# curve moves slowly in t: the tangency's cluster must still be a box of width <= tol
_SLOW = RationalBezier([(Q(15, 16), Q(39, 64)), (Q(33, 64), Q(37, 64)), (Q(13, 32), Q(1, 4))], [Q(96, 7), Q(24, 125), Q(1, 617)])


def _tangent_line(c, t0, k=Q(1)):
    (x, y), w = c.polynomials()
    dx, dy = x.derivative() * w - x * w.derivative(), y.derivative() * w - y * w.derivative()
    p, vx, vy = c.evaluate(t0), dx(t0), dy(t0)
    return RationalBezier([(p[0] - vx, p[1] - vy), (p[0] + k * vx, p[1] + k * vy)])


def test_tangent_line_slow_parametrisation():
    b = _tangent_line(_SLOW, Q(99, 100))
    o, res = check(_SLOW, b, name="slow tangent")
    assert len(o.points) == 1 and o.points[0].transversal is False and (o.points[0].t.exact, o.points[0].s.exact) == (Q(99, 100), Q(1, 2))
    assert not res.unique


# -------------------------------------------------------------------------------------------------
# endpoints
# -------------------------------------------------------------------------------------------------

def test_shared_endpoint():
    a = RationalBezier([(0, 0), (Q(1, 2), 1), (1, 1)])
    b = RationalBezier([(1, 1), (Q(3, 2), 0), (2, 0)])
    o, _ = check(a, b, name="shared endpoint")
    assert [(p.t.exact, p.s.exact) for p in o.points] == [(1, 0)]


def test_t_junction():
    a = RationalBezier([(0, 0), (Q(1, 2), 1), (1, 0)], [1, 3, 1])
    p = a.evaluate(Q(1, 3))
    b = RationalBezier([p, (p[0] + 1, p[1] + 2), (p[0], p[1] + 3)])
    o, _ = check(a, b, name="T-junction")
    assert (Q(1, 3), Q(0)) in [(x.t.exact, x.s.exact) for x in o.points]


def test_endpoints_at_zero_and_one():
    a = RationalBezier([(0, 0), (1, 2), (2, 0)])
    b = RationalBezier([(2, 0), (1, -1), (0, 0)])  # same two endpoints, reversed: (0,1) and (1,0)
    o, _ = check(a, b, name="both ends")
    assert sorted((p.t.exact, p.s.exact) for p in o.points) == [(0, 1), (1, 0)]
    c = RationalBezier([(0, 0), (0, 1)])  # starts at a(0), transversal
    o, _ = check(a, c, name="start-start")
    assert [(p.t.exact, p.s.exact) for p in o.points] == [(0, 0)]


def test_closed_curve():
    """P0 == Pn: a(0) = a(1). A line through that point meets the curve there twice in (t, s)."""
    a = RationalBezier([(0, 0), (2, 0), (2, 2), (0, 0)])
    b = RationalBezier([(-1, 1), (1, -1)])  # through (0, 0) at s = 1/2
    o, _ = check(a, b, name="closed")
    ts = sorted((p.t.exact, p.s.exact) for p in o.points if p.t.exact is not None)
    assert (0, Q(1, 2)) in ts and (1, Q(1, 2)) in ts


def test_through_self_crossing_at_irrational_parameter():
    """b is a symmetric cubic loop crossing itself at X = (1/2, 3/10) (s = 1/2 -+ sqrt(15)/10); a passes
    through X at t = 1/sqrt(2): two transversal intersections with the same t."""
    b = RationalBezier([(0, 0), (2, 1), (-1, 1), (1, 0)])
    X, D = (Q(1, 2), Q(3, 10)), (Q(1, 2), Q(1, 2))
    p0 = (X[0] - D[0], X[1] - D[1])
    a = RationalBezier([p0, p0, (X[0] + D[0], X[1] + D[1])])
    o, res = check(a, b, name="self-crossing")
    same_t = [p for p in o.points if abs(p.t_float - 2 ** -0.5) < 1e-12]
    assert len(same_t) == 2 and all(p.transversal for p in same_t)


# -------------------------------------------------------------------------------------------------
# overlaps
# -------------------------------------------------------------------------------------------------

def _elevate(c):
    n = c.degree
    hom = [tuple(w * x for x in p) + (w,) for p, w in zip(c.points, c.weights)]
    new = [hom[0]] + [tuple(fmpq(i, n + 1) * x + (1 - fmpq(i, n + 1)) * y for x, y in zip(hom[i - 1], hom[i]))
                      for i in range(1, n + 1)] + [hom[-1]]
    return RationalBezier([tuple(x / h[-1] for x in h[:-1]) for h in new], [h[-1] for h in new])


CUBIC = RationalBezier([(0, 0), (1, 2), (2, -1), (3, 1)], [1, Q(1, 2), 3, 1])


@pytest.mark.parametrize("kind", ["left", "right", "middle", "elevated", "reversed", "self"])
def test_overlap_with_copy(kind):
    a = CUBIC
    if kind == "left":
        b = a.subdivide(Q(2, 5))[0]
    elif kind == "right":
        b = a.subdivide(Q(2, 5))[1]
    elif kind == "middle":
        b = a.subdivide(Q(1, 4))[1].subdivide(Q(1, 2))[0]
    elif kind == "elevated":
        b = _elevate(a)
    elif kind == "reversed":
        b = RationalBezier(list(reversed(a.points)), list(reversed(a.weights)))
    else:
        b = a
    o, res = check(a, b, name=f"overlap {kind}")
    assert len(o.overlaps) == 1 and res.overlaps
    assert not res.unique  # nothing on an overlap is an isolated transversal intersection


# the peer's curve 42: a cubic whose supporting curve has a node at (-1/4, 11/8), t = (3 -+ sqrt 5)/3
NODAL = RationalBezier([(0, 2), (Q(-1, 2), 1), (Q(-1, 4), Q(3, 4)), (Q(-3, 32), Q(53, 64))])


def restrict(c, lo, hi):
    """The polynomial curve c on [lo, hi] (may reach beyond [0, 1]), reparametrised to [0, 1], exactly."""
    (x, y), _w = c.polynomials()
    sub = fmpq_poly([lo, hi - lo])

    def comp(p):
        acc = fmpq_poly([])
        for k in reversed(p.coeffs()):
            acc = acc * sub + k
        return acc

    xs, ys = comp(x), comp(y)
    n = c.degree
    return bezier_graph([xs[i] for i in range(n + 1)], [ys[i] for i in range(n + 1)], n)


@pytest.mark.parametrize("lo,hi", [(Q(1, 2), Q(2)), (Q(2, 3), Q(5, 2)), (Q(-1), Q(2)), (Q(1, 4), Q(3, 4))])
def test_overlap_plus_node_crossing(lo, hi):
    """b = NODAL on [lo, hi]: b overlaps a = NODAL on [max(lo, 0), min(hi, 1)]; when [lo, hi] also holds
    the node's other parameter 1.745..., b passes through a(0.2546...) a second time, at an s outside the
    overlap's s-range: an isolated transversal intersection (t, s) the answer must contain too."""
    b = restrict(NODAL, lo, hi)
    o, res = check(NODAL, b, name=f"NODAL vs NODAL[{lo}, {hi}]")
    assert len(o.overlaps) == 1 and res.overlaps
    node_other = (3 + 5 ** 0.5) / 3
    assert len(o.isolated) == (1 if float(lo) <= node_other <= float(hi) else 0)


def test_folded_curve_and_its_part():
    """A quadratic with collinear control points (0,0), (2,2), (1,1) runs out to (4/3, 4/3) and folds
    back: a(1/3) = a(1) = (1, 1). Against its part b = a on [0, 1/3]: the overlap t in [0, 1/3], and the
    pair (t, s) = (1, 1), a(1) = b(1), which is *not* in the overlap (t = 1 lies outside its t-range)."""
    fold = RationalBezier([(0, 0), (2, 2), (1, 1)])
    o, res = check(fold, fold.subdivide(Q(1, 3))[0], name="fold vs part")
    assert [(p.t.exact, p.s.exact) for p in o.points] == [(1, 1)]


# the peer's curve 54: the line y = 23/8 with the quadratic parametrisation x(s) = ((s + 30)^2 + 176)/512
BAD_LINE = RationalBezier([(Q(269, 128), Q(23, 8)), (Q(553, 256), Q(23, 8)), (Q(1137, 512), Q(23, 8))])


@pytest.mark.parametrize("x0,x1", [(2, Q(9, 4)), (Q(43, 20), 3), (Q(43, 20), Q(11, 5)), (3, 2), (Q(1137, 512), 3)])
def test_overlap_badly_parametrised_line(x0, x1):
    """Segments on the line y = 23/8 against BAD_LINE: overlaps with rational or irrational ends (the
    common component is linear in t, quadratic in s), or a shared endpoint only."""
    a = RationalBezier([(x0, Q(23, 8)), (x1, Q(23, 8))])
    check(a, BAD_LINE, name=f"bad line [{x0}, {x1}]")


def test_line_and_nonuniform_quadratic_copy():
    a = RationalBezier([(0, 0), (2, 1)])
    b = RationalBezier([(0, 0), (Q(1, 2), Q(1, 4)), (2, 1)])  # the same segment, x(s) = s^2 + s
    o, res = check(a, b, name="nonuniform copy")
    assert len(o.overlaps) == 1 and res.overlaps


def test_touching_pieces_no_overlap():
    left, right = CUBIC.subdivide(Q(1, 3))
    o, res = check(left, right, name="touching pieces")
    assert not o.overlaps
    assert all(float(2 * v.t.rad()) <= TOL for v in res.overlaps)
    assert not res.unique


# -------------------------------------------------------------------------------------------------
# circular arcs (exact rational parametrisations)
# -------------------------------------------------------------------------------------------------

def quarter_arc(cx, cy, r, quadrant=1):
    """An exact quarter circle: t -> ((1-t^2)/(1+t^2), 2t/(1+t^2)) is the rational quadratic with control
    points (1,0), (1,1), (0,1) and weights (1, 1, 2); rotated into the given quadrant, scaled, shifted."""
    rot = {1: lambda x, y: (x, y), 2: lambda x, y: (-y, x), 3: lambda x, y: (-x, -y), 4: lambda x, y: (y, -x)}[quadrant]
    pts = [rot(*p) for p in [(1, 0), (1, 1), (0, 1)]]
    return RationalBezier([(cx + r * x, cy + r * y) for x, y in pts], [1, 1, 2])


def test_arc_is_a_circle():
    arc = quarter_arc(0, 0, 1)
    for k in range(11):
        x, y = arc.evaluate(Q(k, 10))
        assert x * x + y * y == 1


def test_arcs_crossing():
    a = quarter_arc(0, 0, 1, 1)
    b = quarter_arc(1, 0, 1, 2)  # unit circle around (1, 0), second quadrant: meets a at (1/2, sqrt(3)/2)
    o, res = check(a, b, name="arcs")
    assert len(o.points) == 1 and o.points[0].transversal
    (x, y) = a.evaluate_arb(o.points[0].ball(100)[0])
    assert (x - arb(Q(1, 2))).contains(0) and (y * y - arb(Q(3, 4))).contains(0)


def test_arcs_tangent_at_endpoint():
    a = quarter_arc(0, 0, 1, 1)  # starts at (1, 0)
    b = quarter_arc(2, 0, 1, 2)  # circle around (2, 0): ends at (1, 0), tangent there
    o, res = check(a, b, name="tangent arcs")
    assert [(p.t.exact, p.s.exact, p.transversal) for p in o.points] == [(0, 1, False)]
    assert not res.unique


def test_arc_and_reparametrised_copy():
    """The same quarter circle with weights (1, 2, 4) (a Moebius reparametrisation): a full overlap."""
    a = quarter_arc(0, 0, 1, 1)
    b = RationalBezier(a.points, [1, 2, 8])  # w_i -> w_i c^i with c = 2
    o, res = check(a, b, name="arc reparam")
    assert len(o.overlaps) == 1 and res.overlaps


def test_arc_line_two_crossings():
    a = quarter_arc(0, 0, 1, 1)
    b = RationalBezier([(0, Q(1, 5)), (Q(6, 5), Q(7, 5))])  # y = x + 1/5 chord
    o, _ = check(a, b, name="arc chord")
    assert len(o.points) == 1  # the other crossing of the line with the circle lies in another quadrant


# -------------------------------------------------------------------------------------------------
# scaling, caps, criteria, errors
# -------------------------------------------------------------------------------------------------

def _scaled(c, k):
    return RationalBezier([tuple(k * x for x in p) for p in c.points], c.weights)


def _scale_cases():
    out = [nine_cubics(), (PARABOLA, RationalBezier([(0, Q(1, 10)), (1, Q(1, 10))]))]
    out += random_pairs(8, seed=7)
    curves, cases = load_peer()
    for cid in (1, 10, 22, 47, 51):
        c = next(x for x in cases if x["id"] == cid)
        out.append((curves[c["curve1"]], curves[c["curve2"]]))
    return out


@pytest.mark.parametrize("k", [fmpq(10 ** 6), fmpq(1, 10 ** 6)])
@pytest.mark.parametrize("i", range(len(_scale_cases())))
def test_scaled_coordinates(k, i):
    a, b = _scale_cases()[i]
    o = oracle_intersect(a, b)
    res0 = intersect(a, b, tol=TOL)
    a2, b2 = _scaled(a, k), _scaled(b, k)
    o2 = oracle_intersect(a2, b2)
    assert [(p.ball(80)[0].overlaps(q.ball(80)[0])) for p, q in zip(o.points, o2.points)] == [True] * len(o.points)
    res = intersect(a2, b2, tol=TOL)
    fails = check_result(res, truth_from_oracle(o), TOL, name=f"scaled {k}")
    assert not fails, "\n".join(fails)
    # the same parameter boxes up to tol
    inflate = arb(0, TOL)
    for x in res.intersections:
        assert any((x.t + inflate).overlaps(y.t) and (x.s + inflate).overlaps(y.s) for y in res0.intersections)
    assert sum(1 for x in res.intersections if x.status == "unique") == sum(
        1 for x in res0.intersections if x.status == "unique")


@pytest.mark.parametrize("depth", [0, 1, 3, 6])
def test_max_depth_cap_still_complete(depth):
    a, b = nine_cubics()
    o = oracle_intersect(a, b)
    res = intersect(a, b, tol=TOL, max_depth=depth)
    fails = check_result(res, truth_from_oracle(o), TOL, name=f"max_depth={depth}")
    fails = [f for f in fails if "wider than tol" not in f]  # capped clusters may be wide
    assert not fails, "\n".join(fails)


def _criteria_cases():
    out = [nine_cubics(), (PARABOLA, RationalBezier([(0, 0), (1, 0)])),
           (CUBIC, CUBIC.subdivide(Q(2, 5))[0]), (quarter_arc(0, 0, 1, 1), quarter_arc(1, 0, 1, 2))]
    out += random_pairs(6, seed=99)
    return out


@pytest.mark.parametrize("criterion", CRITERIA)
def test_every_criterion_correct(criterion):
    fails = []
    for k, (a, b) in enumerate(_criteria_cases()):
        o = oracle_intersect(a, b)
        res = intersect(a, b, tol=TOL, criterion=criterion)
        fails += check_result(res, truth_from_oracle(o), TOL, name=f"{criterion} case {k}")
    assert not fails, "\n".join(fails)


@pytest.mark.parametrize("tol", [2.0 ** -20, 2.0 ** -30, 2.0 ** -52])
def test_other_tolerances(tol):
    fails = []
    for k, (a, b) in enumerate(_criteria_cases()[:4]):
        o = oracle_intersect(a, b)
        fails += check_result(intersect(a, b, tol=tol), truth_from_oracle(o), tol, name=f"tol {tol} case {k}")
    assert not fails, "\n".join(fails)


def test_bad_inputs():
    line = RationalBezier([(0, 0), (1, 1)])
    with pytest.raises(InvalidCurveError):
        intersect(line, RationalBezier([(0, 0, 0), (1, 1, 1)]))
    with pytest.raises(InvalidCurveError):
        intersect(line, line, criterion="nope")
    with pytest.raises(InvalidCurveError):
        intersect(line, line, tol=0)


# -------------------------------------------------------------------------------------------------
# seeded families of overlaps
# -------------------------------------------------------------------------------------------------

def test_random_restrictions_beyond_the_domain():
    """b = a polynomial curve a on a random [lo, hi] reaching beyond [0, 1] (so b may pass a's points
    twice, through nodes of the extension): overlaps plus isolated crossings, against the oracle."""
    import random

    from intersect_helpers import random_curve

    rng = random.Random(31)
    fails = []
    for k in range(40):
        a = random_curve(rng, rng.randint(2, 5), rational=False)
        lo, hi = Q(rng.randint(-8, 4), 8), Q(rng.randint(5, 16), 8)
        if rng.random() < 0.3:
            lo, hi = hi, lo
        b = restrict(a, lo, hi)
        o = oracle_intersect(a, b)
        assert o.complete
        fails += check_result(intersect(a, b, tol=TOL), truth_from_oracle(o), TOL, name=f"restriction {k}")
    assert not fails, "\n".join(fails)


def test_random_reparametrised_subarcs():
    """b = a Moebius-reparametrised (w_i -> w_i c^i), subdivided, maybe reversed, maybe swapped."""
    import random

    from intersect_helpers import random_curve

    rng = random.Random(32)
    fails = []
    for k in range(40):
        a = random_curve(rng, rng.randint(2, 4))
        c = Q(rng.randint(1, 9), rng.randint(1, 9))
        b = RationalBezier(a.points, [w * c ** i for i, w in enumerate(a.weights)])
        for _ in range(2):
            if rng.random() < 0.6:
                b = b.subdivide(Q(rng.randint(1, 9), 10))[rng.randint(0, 1)]
        if rng.random() < 0.5:
            b = RationalBezier(list(reversed(b.points)), list(reversed(b.weights)))
        if rng.random() < 0.5:
            a, b = b, a
        o = oracle_intersect(a, b)
        assert o.complete and o.overlaps
        fails += check_result(intersect(a, b, tol=TOL), truth_from_oracle(o), TOL, name=f"subarc {k}")
    assert not fails, "\n".join(fails)
