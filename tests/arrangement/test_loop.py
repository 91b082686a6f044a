"""The closed form of a polynomial cubic's self-intersections (certify.arrangement.loop) against sympy's exact
solutions of B(t) = B(s), t != s, and against the exact oracle (certify.oracle) on the curve split in two;
its fallbacks; and certify.arrange with the closed form on and off."""
from __future__ import annotations

import random
from fractions import Fraction

import pytest
import sympy as sp
from flint import arb, ctx, fmpq

from certify import RationalBezier, arrange
from certify.arrangement import selfx
from certify.arrangement.loop import cubic_loop, double_point, power_form
from certify.arrangement.selfx import self_intersections
from certify.kernel.balls import endpoints, state
from certify.oracle import intersect as oracle_intersect

TOL = 2.0 ** -40
TOLQ = fmpq(1, 2 ** 40)
T, S = sp.symbols("t s")


def _q(x) -> fmpq:
    f = Fraction(x)
    return fmpq(f.numerator, f.denominator)


def _sym(q: fmpq) -> sp.Rational:
    return sp.Rational(int(q.p), int(q.q))


def _bezier(c: RationalBezier, u):
    """The curve's Bernstein form as sympy expressions in u (independent of the power form in loop.py)."""
    return [sum(sp.binomial(3, i) * u ** i * (1 - u) ** (3 - i) * _sym(p[k]) for i, p in enumerate(c.points))
            for k in range(2)]


def truth(c: RationalBezier):
    """sympy's exact answer: (double points (t, s) with 0 <= t < s <= 1, the number of cusps in [0, 1]). Each
    double point also says whether the branches cross transversally there (B'(t) x B'(s) != 0)."""
    bt, bs = _bezier(c, T), _bezier(c, S)
    eqs = [sp.cancel((x - y) / (T - S)) for x, y in zip(bt, bs)]
    assert sp.groebner(eqs, T, S, order="lex").is_zero_dimensional, "no finite truth to compare with"
    d = [sp.diff(x, T) for x in bt]
    pairs = []
    for t0, s0 in sp.solve_poly_system(eqs, T, S) or []:
        if not (t0.is_real and s0.is_real) or not (0 <= t0 < s0 <= 1):
            continue
        dt, ds = [x.subs(T, t0) for x in d], [x.subs(T, s0) for x in d]
        pairs.append((t0, s0, sp.expand(dt[0] * ds[1] - dt[1] * ds[0]) != 0))
    g = sp.Poly(sp.gcd(d[0], d[1]), T)
    cusps = g.count_roots(0, 1) if g.degree() > 0 else 0
    return pairs, cusps


def _holds(ball: arb, value) -> bool:
    lo, hi = endpoints(ball)
    return bool(_sym(lo) <= value <= _sym(hi))


def check(c: RationalBezier) -> str:
    """The closed form's answer on c agrees with sympy; returns "fallback", "none" or "loop"."""
    got = cubic_loop(c, TOLQ)
    if got is None:
        return "fallback"
    pairs, cusps = truth(c)
    assert cusps == 0, (c, cusps)
    if not got:
        assert pairs == [], (c, pairs)
        return "none"
    (box,) = got
    assert len(pairs) == 1 and pairs[0][2], (c, pairs)  # one transversal double point
    t0, s0, _ = pairs[0]
    assert box.status == "unique" and not box.tags
    assert _holds(box.t, t0) and _holds(box.s, s0), (c, box, pairs)
    assert box.t.upper() < box.s.lower() and box.t.lower() > 0 and box.s.upper() < 1
    assert 8 * box.t.rad() <= TOLQ and 8 * box.s.rad() <= TOLQ
    point = _bezier(c, T)
    assert all(_holds(box.point[k], point[k].subs(T, t0)) for k in range(2))
    return "loop"


def from_roots(sigma, pi, a=(3, -1), b=(-2, 5), d=(0, 0)) -> RationalBezier:
    """The cubic a t^3 + b t^2 + c t + d whose double point solves z^2 - sigma z + pi = 0: c from (1)."""
    sigma, pi = _q(sigma), _q(pi)
    a, b, d = [tuple(_q(v) for v in w) for w in (a, b, d)]
    c = tuple(-a[k] * (sigma * sigma - pi) - b[k] * sigma for k in range(2))
    pts = [d, tuple(d[k] + c[k] / 3 for k in range(2)), tuple(d[k] + 2 * c[k] / 3 + b[k] / 3 for k in range(2)),
           tuple(a[k] + b[k] + c[k] + d[k] for k in range(2))]
    return RationalBezier([list(p) for p in pts])


# ------------------------------------------------------------------------------------------------
def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def test_power_form_and_lemma_identities_exactly():
    """(1), (2), (3) of loop.py, and 6 (a x b) pi + 3 (a x c) sigma + 2 (b x c) = -(a x b) D there, in exact
    rationals on random data (the lemma's algebra)."""
    rng = random.Random(5)
    for _ in range(30):
        pts = [tuple(fmpq(rng.randint(-9, 9), rng.randint(1, 5)) for _ in range(2)) for _ in range(4)]
        c = RationalBezier([list(p) for p in pts])
        a, b, cc, d = power_form(c.points)
        t, s = fmpq(rng.randint(-9, 9), 7), fmpq(rng.randint(10, 19), 7)
        sig, pi = s + t, s * t
        bt = [((a[k] * t + b[k]) * t + cc[k]) * t + d[k] for k in range(2)]
        bs = [((a[k] * s + b[k]) * s + cc[k]) * s + d[k] for k in range(2)]
        assert tuple(bt) == c.evaluate(t) and tuple(bs) == c.evaluate(s)
        for k in range(2):
            assert (bt[k] - bs[k]) / (t - s) == a[k] * (sig * sig - pi) + b[k] * sig + cc[k]
        dt = [3 * a[k] * t * t + 2 * b[k] * t + cc[k] for k in range(2)]
        ds = [3 * a[k] * s * s + 2 * b[k] * s + cc[k] for k in range(2)]
        bracket = 6 * _cross(a, b) * pi + 3 * _cross(a, cc) * sig + 2 * _cross(b, cc)
        assert _cross(dt, ds) == (t - s) * bracket
        got = double_point((a, b, cc, d))
        if got is not None:
            sig, pi, D = got
            assert all(a[k] * (sig * sig - pi) + b[k] * sig + cc[k] == 0 for k in range(2))
            assert 6 * _cross(a, b) * pi + 3 * _cross(a, cc) * sig + 2 * _cross(b, cc) == -_cross(a, b) * D


@pytest.mark.slow
def test_lemma_symbolically():
    a1, a2, b1, b2, c1, c2, sig, pi = sp.symbols("a1 a2 b1 b2 c1 c2 sigma pi")
    cr = _cross
    a, b, c = (a1, a2), (b1, b2), (c1, c2)
    E = [a[k] * (sig ** 2 - pi) + b[k] * sig + c[k] for k in range(2)]
    s3 = -cr(a, c) / cr(a, b)
    p3 = s3 ** 2 + ((a1 * b1 + a2 * b2) * s3 + a1 * c1 + a2 * c2) / (a1 ** 2 + a2 ** 2)
    assert all(sp.simplify(e.subs({sig: s3, pi: p3})) == 0 for e in E)
    D = s3 ** 2 - 4 * p3
    assert sp.simplify(6 * cr(a, b) * p3 + 3 * cr(a, c) * s3 + 2 * cr(b, c) + cr(a, b) * D) == 0


@pytest.mark.parametrize("seed", range(4))
def test_random_integer_cubics_against_sympy(seed):
    rng = random.Random(seed)
    pts = [[rng.randint(-6, 6), rng.randint(-6, 6)] for _ in range(4)]
    check(RationalBezier(pts))


@pytest.mark.slow
def test_many_random_cubics_against_sympy():
    rng = random.Random(2024)
    seen = {"fallback": 0, "none": 0, "loop": 0}
    for _ in range(200):
        pts = [[rng.randint(-6, 6), rng.randint(-6, 6)] for _ in range(4)]
        seen[check(RationalBezier(pts))] += 1
    assert seen["none"] > 20 and seen["loop"] > 20


@pytest.mark.parametrize("sigma, pi, expect", [
    ("0.6", "0.08", "loop"),  # rational roots 0.2, 0.4
    ("1.1", "0.3", "loop"),  # irrational roots, well inside
    ("0.5", "1e-12", "loop"),  # t0 ~ 2e-12: just inside [0, 1]
    ("0.5", "-1e-12", "none"),  # t0 ~ -2e-12: just outside
    ("1.5", "0.5000000000001", "loop"),  # (1 - t0)(1 - s0) = 1e-13: s0 just below 1
    ("1.5", "0.4999999999999", "none"),  # s0 just above 1
    ("1", "0.2499999999999999999999", "loop"),  # near-cusp: D = 4e-22, a loop of parameter width 2e-11
    ("1", "0.2500000000000000000001", "none"),  # near-cusp with D < 0: turns by about 180 degrees, no loop
    ("0.5", "0.3", "none"),  # D < 0 inside
    ("3", "2.5", "none"),  # D < 0 far away
])
def test_designed_loops_against_sympy(sigma, pi, expect):
    assert check(from_roots(sigma, pi)) == expect


def test_a_cubic_turning_by_more_than_180_degrees_without_loop():
    c = from_roots("1", "0.26")  # D < 0
    res = arrange([c])
    assert res.stats["self_tasks"] == 1 and res.stats["screened"]["injective"] == 0  # not screened as injective
    assert res.stats["self_closed_form"] == 1 and res.self_intersections == [] and res.complete
    assert check(c) == "none"


@pytest.mark.parametrize("curve", [
    RationalBezier([[0, 0], [1, 1], [0, 1], [1, 0]]),  # cusp: D = 0
    from_roots("0.7", "0"),  # root exactly at 0
    from_roots("1.3", "0.3"),  # root exactly at 1: (1 - t0)(1 - s0) = 0
    RationalBezier([[0, 0], [1, 2], [3, 1], [4, 4]], [1, 2, 1, 1]),  # rational
    RationalBezier([[0, 0], [2, 0], [1, 0], [3, 0]]),  # on one line, overlapping itself: a x b = 0
    RationalBezier([[0, 0], [1, 2], [2, 2], [3, 0]]),  # degree drop: a = 0
    RationalBezier([[0, 0], [1, 2], [3, 1]]),  # a quadratic
])
def test_what_the_lemma_leaves_to_the_general_path(curve):
    assert cubic_loop(curve, TOLQ) is None
    counters: dict = {}
    self_intersections(curve, TOL, counters=counters)
    assert "closed_form" not in counters


def test_closed_contours_take_the_general_path():
    c = RationalBezier([[0, 0], [3, 3], [-3, 3], [0, 0]])  # a(0) = a(1)
    counters: dict = {}
    boxes, _, ok = self_intersections(c, TOL, closed=True, counters=counters)
    assert "closed_form" not in counters and ok and any("join" in b.tags for b in boxes)


def test_the_symmetric_loop_and_its_counters():
    c = RationalBezier([[0, 0], [3, 3], [-1, 3], [2, 0]])  # s = 1 - t, the double point (1, 9/7)
    counters: dict = {}
    boxes, overlaps, ok = self_intersections(c, TOL, counters=counters)
    assert counters == {"pieces": 1, "closed_form": 1} and overlaps == [] and ok
    (box,) = boxes
    pairs, _ = truth(c)
    assert _holds(box.t, pairs[0][0]) and _holds(box.s, pairs[0][1])
    assert _holds(box.point[0], 1) and _holds(box.point[1], sp.Rational(9, 7))
    (same,) = cubic_loop(RationalBezier(c.points, [2, 2, 2, 2]), TOLQ)  # equal weights: the same polynomial curve
    assert [state(x) for x in (same.t, same.s, *same.point)] == [state(x) for x in (box.t, box.s, *box.point)]


# ------------------------------------------------------------------------------------------------
SPLITS = (fmpq(1, 4), fmpq(1, 2), fmpq(3, 4))


def oracle_double_points(c: RationalBezier, splits=SPLITS) -> list:
    """The exact oracle's double points t < m < s of c for each split m: the common points of c on [0, m] and
    c on [m, 1] (certify.oracle, resultants) other than their shared end, as whole-curve (t, s) balls with
    the oracle's transversality verdict. Finds every double point that straddles one of the splits."""
    out = []
    for m in splits:
        res = oracle_intersect(c.restrict(0, m), c.restrict(m, 1))
        assert res.complete
        for p in res.points:
            if p.on_overlap:  # the shared end c(m), on the common component t = s of the two pieces
                continue
            u, v = p.ball(200)
            with ctx.workprec(300):
                t, s = arb(m) * u, arb(m) + arb(1 - m) * v
            if not any(t.overlaps(x[0]) and s.overlaps(x[1]) for x in out):
                out.append((t, s, p.transversal))
    return out


def check_oracle(c: RationalBezier) -> str:
    """The closed form's answer on c against the oracle: "fallback", "none", "loop" (found by the oracle
    too) or "loop unseen" (its double point straddles no split: the oracle cannot see it)."""
    got = cubic_loop(c, TOLQ)
    if got is None:
        return "fallback"
    found = oracle_double_points(c)
    if not got:
        assert found == [], (c, found)
        return "none"
    (box,) = got
    assert len(found) <= 1
    if not found:
        assert not any(box.t.upper() < m < box.s.lower() for m in SPLITS)
        return "loop unseen"
    t, s, transversal = found[0]
    assert transversal is True and box.status == "unique"
    assert box.t.contains(t) and box.s.contains(s), (c, box, found)
    return "loop"


@pytest.mark.parametrize("seed", range(12))
def test_random_integer_cubics_against_the_oracle(seed):
    rng = random.Random(100 + seed)
    pts = [[rng.randint(-6, 6), rng.randint(-6, 6)] for _ in range(4)]
    check_oracle(RationalBezier(pts))


@pytest.mark.parametrize("sigma, pi", [("1", "0.2499999999999999999999"), ("1.1", "0.3"), ("0.8", "0.1"),
                                       ("0.5", "-1e-12"), ("1", "0.26")])
def test_designed_loops_against_the_oracle(sigma, pi):
    assert check_oracle(from_roots(sigma, pi)) == ("none" if float(Fraction(pi)) < 0 or pi == "0.26" else "loop")


@pytest.mark.slow
def test_many_random_cubics_against_the_oracle():
    rng = random.Random(77)
    seen = {"fallback": 0, "none": 0, "loop": 0, "loop unseen": 0}
    for _ in range(1000):
        pts = [[rng.randint(-20, 20), rng.randint(-20, 20)] for _ in range(4)]
        seen[check_oracle(RationalBezier(pts))] += 1
    assert seen["none"] > 500 and seen["loop"] > 60, seen


# ------------------------------------------------------------------------------------------------
def short_cubics(n: int, seed: int) -> list:
    """n cubics of extent ~2/sqrt(n) in the unit square (float data read exactly, as bench_arrange)."""
    rnd = random.Random(seed)
    size = 1 / n ** 0.5
    out = []
    for _ in range(n):
        x, y = rnd.random(), rnd.random()
        out.append(RationalBezier([[x + rnd.uniform(-size, size), y + rnd.uniform(-size, size)] for _ in range(4)]))
    return out


def _on_and_off(curves, monkeypatch):
    on = arrange(curves)
    monkeypatch.setattr(selfx, "CLOSED_FORM", False)
    off = arrange(curves)
    monkeypatch.setattr(selfx, "CLOSED_FORM", True)
    return on, off


def _same_records(on, off, with_truth: bool):
    assert on.complete and off.complete
    keys = [[(x.a, x.b, x.status, x.join) for x in r.intersections] for r in (on, off)]
    assert keys[0] == keys[1]
    assert on.overlaps == off.overlaps == []
    seen = 0
    for x, y in zip(on.intersections, off.intersections):
        if x.a != x.b:
            assert x.state() == y.state()  # pair tasks are untouched
            continue
        assert x.t.overlaps(y.t) and x.s.overlaps(y.s) and x.point[0].overlaps(y.point[0])
        if with_truth:  # the oracle's double point, when it straddles a split, lies in both boxes
            found = oracle_double_points(on.curves[x.a])
            assert len(found) <= 1
            seen += len(found)
            for t, s, transversal in found:
                assert transversal is True
                assert all(box.t.contains(t) and box.s.contains(s) for box in (x, y))
    assert not with_truth or seen >= 0.9 * len(on.self_intersections) > 0
    assert on.stats["self_closed_form"] > 0 and off.stats["self_closed_form"] == 0
    assert on.stats["intersect_calls"] < off.stats["intersect_calls"]


def test_arrange_same_records_with_and_without_the_closed_form(monkeypatch):
    on, off = _on_and_off(short_cubics(40, seed=1), monkeypatch)
    assert len(on.self_intersections) >= 3
    _same_records(on, off, with_truth=False)


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(3))
def test_arrange_same_records_with_truth(seed, monkeypatch):
    on, off = _on_and_off(short_cubics(1000, seed=10 + seed), monkeypatch)
    _same_records(on, off, with_truth=True)


# -- the float screen of the closed form (certify.arrangement.screen.no_loop) ---------------------------------
DESIGNED = [("0.6", "0.08"), ("1.1", "0.3"), ("0.5", "1e-12"), ("0.5", "-1e-12"), ("1.5", "0.5000000000001"),
            ("1.5", "0.4999999999999"), ("1", "0.2499999999999999999999"), ("1", "0.2500000000000000000001"),
            ("0.5", "0.3"), ("3", "2.5"), ("0.7", "0"), ("1.3", "0.3"), ("-0.5", "0.01"), ("2.5", "1.4"),
            ("1", "0.26")]


def _screen_cases() -> list:
    rnd = random.Random(17)
    rng = __import__("numpy").random.default_rng(17)
    curves = [from_roots(s, p) for s, p in DESIGNED]
    curves += [RationalBezier([[rnd.randint(-9, 9), rnd.randint(-9, 9)] for _ in range(4)]) for _ in range(150)]
    curves += [RationalBezier(c) for c in rng.random((150, 1, 2)) + rng.uniform(-0.1, 0.1, (150, 4, 2))]
    curves += [RationalBezier([[0, 0], [1, 1], [0, 1], [1, 0]]), RationalBezier([[0, 0], [2, 0], [1, 0], [3, 0]]),
               RationalBezier([[0, 0], [1, 2], [2, 2], [3, 0]]), RationalBezier([[0, 0], [1, 2], [3, 1], [4, 4]],
                                                                                   [1, 2, 1, 1])]
    return curves


def test_the_no_loop_screen_proves_only_what_the_closed_form_says():
    """Every curve no_loop proves gets [] from cubic_loop (no loop, not left to the general path); it proves
    most of the loop-free ones and none of the loops, the cusps, the roots at 0 or 1, the degenerate or
    rational cubics."""
    import numpy as np

    from certify.arrangement.screen import CurveArrays, no_loop

    curves = _screen_cases()
    got = no_loop(CurveArrays(curves), np.arange(len(curves), dtype=np.int64))
    answers = [cubic_loop(c, TOLQ) for c in curves]
    kinds = {"none": 0, "loop": 0, "fallback": 0}
    for c, g, ans in zip(curves, got.tolist(), answers):
        kind = "fallback" if ans is None else ("loop" if ans else "none")
        kinds[kind] += 1
        if g:
            assert ans == [], (c, ans)
    assert kinds["loop"] >= 10 and kinds["fallback"] >= 6, kinds
    assert got.sum() >= 0.9 * kinds["none"], (int(got.sum()), kinds)
    assert not got[:3].any() and got[3]  # designed: two loops, one loop 2e-12 from t = 0; just outside: proved
