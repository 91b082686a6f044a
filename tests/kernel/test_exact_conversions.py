"""Exact conversions of certify.kernel: Arb ends and states as rationals, outward rounding to a number of bits,
floats as rationals, decimal text (nearest, terminating, within a bound), rational polynomials as Arb ones."""
from __future__ import annotations

import math
from fractions import Fraction

from flint import arb, ctx, fmpq, fmpq_poly
from hypothesis import given, strategies as st

from certify.kernel import balls, decimals, numbers

rationals = st.fractions(max_denominator=10 ** 12).filter(lambda f: abs(f) < 10 ** 30)


def q(x: Fraction) -> fmpq:
    return fmpq(x.numerator, x.denominator)


@given(st.integers(-2 ** 80, 2 ** 80), st.integers(-300, 300))
def test_dyadic(m, e):
    assert balls.dyadic(m, e) == q(Fraction(m) * Fraction(2) ** e)


@given(rationals, st.integers(2, 120), st.booleans())
def test_round_to_bits_outward_and_short(x, bits, up):
    r = balls.round_to_bits(q(x), up, bits)
    f = Fraction(int(r.p), int(r.q))
    assert (f >= x) if up else (f <= x)
    assert f.denominator & (f.denominator - 1) == 0  # dyadic
    num = abs(f.numerator)
    while num and num % 2 == 0:
        num //= 2
    assert num.bit_length() <= bits
    if f != x:  # tight: one unit in the last of `bits` places at most
        e = math.floor(math.log2(abs(x))) if x else 0
        assert abs(f - x) <= Fraction(2) ** (e - bits + 2)


@given(st.integers(-2 ** 60, 2 ** 60), st.integers(-200, 0), st.integers(0, 2 ** 29), st.integers(-250, 0))
def test_bits_below_point(m, e, r, f):
    x = arb((m, e), (r, f)) if r else arb((m, e))
    k = balls.bits_below_point(x)
    for part in (x.mid(), x.rad()):
        v = balls.exact(part)
        assert v * 2 ** k == int(v * 2 ** k)  # an integer: no bit below 2^-k
    assert k >= 0


def test_arb_poly_of_contains_each_coefficient():
    p = fmpq_poly([fmpq(1, 3), fmpq(-2, 7), 0, fmpq(5, 11)])
    with ctx.workprec(60):
        a = balls.arb_poly_of(p)
    assert a.degree() == 3
    with ctx.workprec(400):
        for i in range(4):
            assert a[i].contains(arb(p[i]))
        t = fmpq(3, 5)
        assert a(arb(t)).contains(arb(p(t)))


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_exact_float(x):
    assert numbers.exact_float(x) == q(Fraction(x))
    assert numbers.to_fmpq(x) == numbers.exact_float(x)


@given(rationals)
def test_terminates(x):
    d = x.denominator
    for p in (2, 5):
        while d % p == 0:
            d //= p
    assert decimals.terminates(x) == (d == 1)
    if d == 1:
        assert Fraction(decimals.exact_decimal(x)) == x


@given(rationals, st.integers(1, 25))
def test_decimal_nearest(x, digits):
    s = decimals.decimal_nearest(x, digits)
    lo, hi = decimals.decimal_string(x, digits, up=False), decimals.decimal_string(x, digits, up=True)
    assert s in (lo, hi)
    assert abs(Fraction(s) - x) <= min(abs(Fraction(lo) - x), abs(Fraction(hi) - x))


@given(rationals, st.fractions(min_value=0, max_value=1, max_denominator=10 ** 30).filter(bool), st.integers(1, 8))
def test_decimal_up_within(x, gap, digits):
    bound = x + gap
    s = decimals.decimal_up_within(q(x), q(bound), digits)
    assert x <= Fraction(s) <= bound
    assert decimals.decimal_up_within(x, bound, digits) == s  # Fractions too


@given(st.lists(st.tuples(st.integers(-50, 50), st.integers(0, 8)), min_size=1, max_size=6))
def test_ball_min_and_max_contain_every_choice(items):
    xs = [arb(fmpq(m, 4), fmpq(r, 8)) for m, r in items]
    lo, hi = balls.ball_min(xs), balls.ball_max(xs)
    ends = [balls.endpoints(x) for x in xs]
    for pick in (0, 1):  # every ball at its lower, then at its upper end
        vals = [e[pick] for e in ends]
        with ctx.workprec(200):
            assert lo.contains(arb(min(vals))) and hi.contains(arb(max(vals)))
