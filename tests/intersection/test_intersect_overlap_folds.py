"""Overlaps of curves that turn back on their common component (collinear curves, a shared parabola or
circle traced back and forth, reparametrised, reversed and partial copies), checked against sympy
(:mod:`overlap_truth`): every record's ends correspond and its stretches are matched by a monotone map,
and every common pair on a grid lies in a record. Default method, ``certify arrange`` and the exact
method."""
from __future__ import annotations

from fractions import Fraction as F

import pytest
import sympy as sp
from flint import fmpq
from hypothesis import HealthCheck, assume, given, settings, strategies as st

from certify import arrange, intersect
from certify.curve import RationalBezier

from overlap_truth import U, Curve, check_coverage, check_record, check_result, compose, hi, lo, records_of

FOLD = RationalBezier([(0, 0), (3, 0), (1, 0)])  # x = 6t - 5t^2: turns back at t = 3/5
FOLD_B = RationalBezier([(F(1, 2), 0), (-1, 0), (2, 0)])  # x = 1/2 - 3s + 9s^2/2: turns back at s = 1/3
CUBIC = RationalBezier([(1, 0), (5, 0), (-3, 0), (3, 0)])  # right, back left, right again
PARABOLA = RationalBezier([(-1, 1), (0, -1), (1, 1)])  # on y = x^2
QUARTER = RationalBezier([(1, 0), (1, 1), (0, 1)], [1, 1, 2])  # a quarter of the unit circle


def _reversed(c: RationalBezier) -> RationalBezier:
    return RationalBezier(list(reversed(c.points)), list(reversed(c.weights)))


def _elevated(c: RationalBezier) -> RationalBezier:
    """The same curve, same parameter, one degree higher."""
    m = c.degree
    hom = [tuple(w * x for x in p) + (w,) for p, w in zip(c.points, c.weights)]
    new = [hom[0]] + [tuple(fmpq(i, m + 1) * x + (1 - fmpq(i, m + 1)) * y for x, y in zip(hom[i - 1], hom[i]))
                      for i in range(1, m + 1)] + [hom[-1]]
    return RationalBezier([tuple(x / h[-1] for x in h[:-1]) for h in new], [h[-1] for h in new])


def _on_line(c: RationalBezier, slope, offset) -> RationalBezier:
    return RationalBezier([(p[0], slope * p[0] + offset) for p in c.points], c.weights)


CASES = {
    "turns back once each": (FOLD, FOLD_B),
    "turns back once each, rational weights": (RationalBezier(FOLD.points, [1, 3, F(1, 2)]),
                                               RationalBezier(FOLD_B.points, [2, 1, 1])),
    "once against twice, on y = x": (_on_line(FOLD, 1, 0), _on_line(CUBIC, 1, 0)),
    "twice against twice": (CUBIC, RationalBezier([(3, 0), (-1, 0), (4, 0), (F(1, 2), 0)])),
    "twice against twice, other weights": (RationalBezier(CUBIC.points, [1, 2, F(1, 2), 1]), CUBIC),
    "both turn back at one point (branches cross)": (FOLD, RationalBezier([(F(4, 5), 0), (F(14, 5), 0), (F(4, 5), 0)])),
    "branches cross, partial copy": (FOLD, RationalBezier([(F(4, 5), 0), (F(14, 5), 0), (F(4, 5), 0)]).restrict(F(1, 5), 1)),
    "three times against once": (RationalBezier([(0, 0), (4, 0), (-2, 0), (3, 0), (1, 0)]), FOLD),
    "subdivision copy": (CUBIC, CUBIC.restrict(F(1, 5), F(9, 10))),
    "degree-raised subdivision copy": (CUBIC, _elevated(CUBIC.restrict(F(1, 10), F(19, 20)))),
    "Moebius copy": (CUBIC, compose(CUBIC, (1 - U) / 10 + 3 * U * sp.Rational(19, 20), 1 + 2 * U)),
    "reversed subdivision copy": (CUBIC, _reversed(CUBIC.restrict(F(1, 10), F(19, 20)))),
    "partial overlap (shifted copy)": (CUBIC, RationalBezier([(2, 0), (6, 0), (-2, 0), (4, 0)])),
    "two overlapping pieces of one curve": (CUBIC.restrict(0, F(7, 10)), CUBIC.restrict(F(3, 10), 1)),
    "a parabola traced back and forth twice": (compose(PARABOLA, 4 * U * (1 - U)),
                                               compose(PARABOLA, sp.Rational(1, 3) + 2 * U - 2 * U ** 2)),
    "a circle traced back against an arc of it": (compose(QUARTER, 3 * U * (1 - U) + U ** 2 / 2), QUARTER),
}


#: the default run's cases (every case runs under -m slow)
QUICK = ("turns back once each",)


@pytest.mark.parametrize("name", [pytest.param(n, marks=() if n in QUICK else pytest.mark.slow) for n in CASES])
def test_folded_overlaps_against_sympy(name):
    a, b = CASES[name]
    for x, y in ((a, b), (b, a)):
        r = intersect(x, y)
        fails = check_result(x, y, r)
        assert not fails, "\n".join([name] + fails[:10])
        assert r.overlaps and all(o.reversed is not None for o in r.overlaps)


def test_the_instance_records_exactly():
    """a: x = 6t - 5t^2 against b: x = 1/2 - 3s + 9s^2/2 on y = 0. By x-ranges of the monotone passes
    (a: t in [0, 3/5] up to 9/5, t in [3/5, 1] back to 1; b: s in [0, 1/3] down to 0, s in [1/3, 1] up to 2)
    the records are t in [0, t1] with s in [0, 1/3] (reversed; x(t1) = 1/2), t in [0, 3/5] with
    s in [1/3, s2] (x(s2) = 9/5), t in [3/5, 1] with s in [s1, s2] (reversed; x(s1) = 1); and the common
    pair at t = 3/20 lies in the second."""
    t, s = sp.symbols("t s")
    xa, xb = 6 * t - 5 * t ** 2, sp.Rational(1, 2) - 3 * s + sp.Rational(9, 2) * s ** 2

    def root(expr, var, lo_, hi_):
        (r,) = [z for z in sp.Poly(expr, var).real_roots() if lo_ <= z <= hi_]
        return r

    t1 = root(xa - sp.Rational(1, 2), t, 0, 1)
    s1 = root(xb - 1, s, sp.Rational(1, 3), 1)
    s2 = root(xb - sp.Rational(9, 5), s, sp.Rational(1, 3), 1)
    third, tf = sp.Rational(1, 3), sp.Rational(3, 5)
    want = sorted([((0, t1), (0, third), True), ((0, tf), (third, s2), False), ((tf, 1), (s1, s2), True)],
                  key=lambda w: (float(w[0][0]), float(w[1][0])))
    r = intersect(FOLD, FOLD_B)
    assert r.complete and not r.intersections

    def holds(ball, v):
        return lo(ball) <= v <= hi(ball)

    got = sorted(r.overlaps, key=lambda o: (float(o.t.mid()), float(o.s.mid())))
    ends = [(o.t_interval(), o.s_interval()) for o in got]
    assert len(got) == 3 and all(holds(tl, ta) and holds(th, tb) and holds(sl, sa) and holds(sh, sb)
                                 for ((tl, th), (sl, sh)), ((ta, tb), (sa, sb), _r) in zip(ends, want))
    assert [o.reversed for o in got] == [rev for *_e, rev in want]
    t0 = sp.Rational(3, 20)
    s0 = root(xb - xa.subs(t, t0), s, third, 1)  # s0 ~ 0.7517
    assert any(lo(o.t) <= t0 <= hi(o.t) and lo(o.s) <= s0 <= hi(o.s) for o in r.overlaps)


def _arrange_fails(curves) -> list[str]:
    res = arrange(curves)
    fails = [] if res.complete else ["arrange: complete is False"]
    for i in range(len(curves)):
        for j in range(i, len(curves)):
            recs = records_of([o for o in res.overlaps if (o.a, o.b) == (i, j)])
            for rec in recs:
                fails += check_record(curves[i], curves[j], rec, 16)
            boxes = [x for x in res.intersections if (x.a, x.b) == (i, j)]
            fails += check_coverage(curves[i], curves[j], recs, boxes, 40, self_pairs=(i == j))
    return fails


@pytest.mark.parametrize("curves", [[FOLD, FOLD_B], pytest.param([CUBIC], marks=pytest.mark.slow),
                                    pytest.param([CUBIC, FOLD], marks=pytest.mark.slow)],
                         ids=["the instance", "a curve over its own folded pieces", "both"])
def test_arrange_folded_overlaps_against_sympy(curves):
    fails = _arrange_fails(curves)
    assert not fails, "\n".join(fails[:10])


@pytest.mark.parametrize("b", [CUBIC, pytest.param(RationalBezier([(0, 0), (4, 0), (-2, 0), (3, 0), (1, 0)]),
                                                   marks=pytest.mark.slow),
                               pytest.param(RationalBezier(CUBIC.points, [1, 2, F(1, 2), 1]), marks=pytest.mark.slow)],
                         ids=["twice", "three times", "twice, rational weights"])
def test_exact_method_overlaps_are_monotone(b):
    """A segment against a collinear curve that turns back: the exact method's records (a common factor
    linear in t) are monotone passes, each with its direction."""
    a = RationalBezier([(-5, 0), (6, 0)])  # holds b's whole x-range: every turn of b is inside the overlap
    r = intersect(a, b, method="exact")
    fails = check_result(a, b, r)
    assert not fails, "\n".join(fails[:10])
    assert all(o.reversed is not None for o in r.overlaps)


# -------------------------------------------------------------------------------------------------
# properties: random collinear curves that turn back, random reparametrisations
# -------------------------------------------------------------------------------------------------

_coord = st.fractions(min_value=-4, max_value=4, max_denominator=4)
_weight = st.sampled_from([F(1), F(1, 2), F(2), F(3, 4), F(3)])


@st.composite
def _collinear(draw, degree=None):
    n = draw(st.integers(2, 3)) if degree is None else degree
    xs = draw(st.lists(_coord, min_size=n + 1, max_size=n + 1))
    assume(len(set(xs)) > 1)
    ws = draw(st.one_of(st.just([F(1)] * (n + 1)), st.lists(_weight, min_size=n + 1, max_size=n + 1)))
    return xs, ws


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(_collinear(), _collinear(), st.sampled_from([(0, 0), (1, 0), (F(-1, 2), 1)]))
def test_random_collinear_folds(ca, cb, line):
    slope, offset = line
    a = RationalBezier([(x, slope * x + offset) for x in ca[0]], ca[1])
    b = RationalBezier([(x, slope * x + offset) for x in cb[0]], cb[1])
    A, B = Curve(a), Curve(b)
    xa = [A.point(sp.Rational(k, 16))[0] for k in range(17)]
    xb = [B.point(sp.Rational(k, 16))[0] for k in range(17)]
    assume(min(max(xa), max(xb)) > max(min(xa), min(xb)))  # the x-ranges overlap: a common stretch
    fails = check_result(a, b, intersect(a, b), n_record=10, n_grid=24)
    assert not fails, "\n".join(fails[:10])


@st.composite
def _zigzag_cubic(draw):
    """Collinear control points x0, x1, x2, x3 with x1 far above and x2 far below the ends (or the mirror
    image): x(t) turns back twice."""
    ends = draw(st.lists(st.fractions(-1, 1, max_denominator=4), min_size=2, max_size=2))
    up, down = draw(st.fractions(2, 5, max_denominator=4)), draw(st.fractions(2, 5, max_denominator=4))
    sign = draw(st.sampled_from([1, -1]))
    xs = [ends[0], sign * up, -sign * down, ends[1]]
    ws = draw(st.one_of(st.just([F(1)] * 4), st.lists(_weight, min_size=4, max_size=4)))
    return xs, ws


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(_zigzag_cubic(), st.fractions(0, F(2, 5), max_denominator=10), st.fractions(F(3, 5), 1, max_denominator=10),
       st.sampled_from([1, F(1, 3), 3]), st.booleans(), st.booleans())
def test_random_reparametrised_copies(ca, u0, u1, c, flip, raise_degree):
    """b = a o phi: phi a subdivision [u0, u1] composed with a Moebius map fixing 0 and 1 (u -> cu/(cu + 1 - u)),
    optionally reversed, optionally degree-raised."""
    a = RationalBezier([(x, 0) for x in ca[0]], ca[1])
    b = a.restrict(fmpq(u0.numerator, u0.denominator), fmpq(u1.numerator, u1.denominator))
    b = compose(b, c * U, c * U + 1 - U)
    assume(b is not None)
    if flip:
        b = _reversed(b)
    if raise_degree:
        b = _elevated(b)
    fails = check_result(a, b, intersect(a, b), n_record=10, n_grid=24)
    assert not fails, "\n".join(fails[:10])
