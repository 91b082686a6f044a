"""pow_ball and sqrt_nonnegative: enclosures where python-flint's arb ** int is NaN (a ball with an exact zero
midpoint and a nonzero radius, python-flint issues #8 and #426), and the functions built on them."""
from __future__ import annotations

import dataclasses
import random
from fractions import Fraction

from flint import arb, ctx, fmpq
from hypothesis import given, strategies as st

from certify import RationalBezier
from certify.bounds import curve_data, eq14, eq15, eq16, eq18
from certify.height import height_at
from certify.kernel.balls import pow_ball, sqrt_nonnegative

_dyadic = st.builds(lambda m, e: Fraction(m, 2 ** e), st.integers(-2 ** 20, 2 ** 20), st.integers(0, 30))


def _points_of(lo: Fraction, hi: Fraction, rng: random.Random, count: int = 12):
    yield lo
    yield hi
    if lo <= 0 <= hi:
        yield Fraction(0)
    for _ in range(count):
        yield lo + (hi - lo) * Fraction(rng.randrange(1001), 1000)


@given(mid=st.one_of(st.just(Fraction(0)), _dyadic), rad=_dyadic.map(abs), k=st.integers(0, 9))
def test_pow_ball_contains_every_power(mid, rad, k):
    x = arb(fmpq(mid.numerator, mid.denominator), fmpq(rad.numerator, rad.denominator))
    y = pow_ball(x, k)
    assert y.is_finite(), (x, k, y)
    rng = random.Random(hash((mid, rad, k)))
    with ctx.workprec(2000):  # exact tests: the rationals p**k and the ball's ends are exact at this precision
        for p in _points_of(mid - rad, mid + rad, rng):
            assert y.contains(arb(fmpq(p.numerator, p.denominator) ** k)), (x, k, p, y)
    if k % 2 == 0 and k > 0 and mid - rad <= 0 <= mid + rad:  # the ball may hold 0: the even power from its ends
        assert y.lower() >= -(y.upper() * 2.0 ** -20)


def test_pow_ball_at_zero_midpoint_is_finite_where_flint_is_not():
    x = arb(0, 1)
    assert not (x ** 1).is_finite()  # the python-flint behaviour this works around (fails once it is fixed)
    assert pow_ball(x, 1).contains(arb(-1)) and pow_ball(x, 1).contains(arb(1))
    assert pow_ball(x, 2).contains(arb(1)) and pow_ball(x, 2).lower() > -2.0 ** -20
    assert pow_ball(x, 3).contains(arb(-1))


def test_pow_ball_passes_exact_numbers_and_refuses_negative_exponents():
    assert pow_ball(fmpq(2, 3), 3) == fmpq(8, 27)
    try:
        pow_ball(arb(2), -1)
    except ValueError:
        pass
    else:
        raise AssertionError("a negative exponent must be refused")


def test_sqrt_nonnegative_of_nan_is_nan_not_zero():
    assert not sqrt_nonnegative(arb.nan()).is_finite()
    assert sqrt_nonnegative(arb(0, 4)).contains(2)
    assert sqrt_nonnegative(arb(-1)) == 0


def _exact_height_squared(curve: RationalBezier, t: Fraction) -> Fraction:
    """(distance of P(t) from the chord line)^2, in exact rationals (2-D)."""
    P = [Fraction(int(c.p), int(c.q)) for c in curve.evaluate(fmpq(t.numerator, t.denominator))]
    pts = [[Fraction(int(c.p), int(c.q)) for c in p] for p in curve.points]
    (x0, y0), (x1, y1) = pts[0], pts[-1]
    vx, vy = x1 - x0, y1 - y0
    cross = (P[0] - x0) * vy - (P[1] - y0) * vx
    return cross * cross / (vx * vx + vy * vy)


def test_height_at_a_ball_around_zero_contains_the_heights_in_it():
    rng = random.Random(7)
    for _ in range(30):
        n = rng.choice([2, 3, 4, 5])
        pts = [(Fraction(i), Fraction(rng.randint(-9, 9))) for i in range(n + 1)]
        ws = [Fraction(rng.randint(1, 9), rng.randint(1, 9)) for _ in range(n + 1)]
        curve = RationalBezier([[fmpq(x.numerator, x.denominator) for x in p] for p in pts],
                               [fmpq(w.numerator, w.denominator) for w in ws])
        r = Fraction(1, rng.choice([256, 4096, 2 ** 20]))
        ball = height_at(curve, arb(0, fmpq(r.numerator, r.denominator)))
        assert ball.is_finite()
        for t in (r / 3, r / 2, r):
            h2 = _exact_height_squared(curve, t)
            assert (ball * ball).upper() >= arb(fmpq(h2.numerator, h2.denominator)), (curve, r, t, ball)


def test_bounds_with_distance_balls_around_zero_are_finite_and_cover_the_distances():
    curve = RationalBezier([[0, 0], [1, 1], [2, -1], [3, 0]], [1, 2, 3, 1])
    tiny = arb(0, fmpq(1, 2 ** 30))
    c = curve_data(curve)
    c = dataclasses.replace(c, d=[tiny] * len(c.d))
    for f in (eq14, eq15, eq16):
        value = f(c)
        assert value.is_finite() and value.upper() > 0, (f.__name__, value)
    quartic = curve_data(RationalBezier([[0, 0], [1, 1], [2, -1], [3, 2], [4, 0]], [1, 2, 3, 2, 1]))
    quartic = dataclasses.replace(quartic, d=[tiny] * len(quartic.d))
    assert eq18(quartic).is_finite()
